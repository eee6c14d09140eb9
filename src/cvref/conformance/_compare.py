"""Element-wise comparison of a candidate's output with an oracle's.

Every comparison reports the four numbers the OpenVX conformance suite reports
(max |d|, mean |d|, the fraction of elements that differ, the worst location), not
only pass or fail.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["Comparison", "compare"]


@dataclass(frozen=True)
class Comparison:
    """What differs between a candidate output and an oracle output.

    Attributes
    ----------
    shape, oracle_shape : tuple of int
        Shapes of the candidate and oracle outputs.
    dtype, oracle_dtype : str
        Their dtypes.
    size : int
        Number of elements compared (0 when the shapes differ).
    max_abs, mean_abs : float
        Largest and mean absolute difference, in float64 (inf where one side is
        NaN or infinite and the other is not).
    n_diff : int
        Number of elements that differ at all (NaN against NaN counts as equal).
    n_over_1 : int
        Number of elements with ``|d| > 1``.
    worst : tuple of int
        Index of the largest difference (``()`` for scalars).
    worst_values : (candidate, oracle)
        The two values there.
    abs_diff : ndarray or None
        The element-wise ``|d|`` (not part of reports).
    """

    shape: tuple[int, ...]
    oracle_shape: tuple[int, ...]
    dtype: str
    oracle_dtype: str
    size: int
    max_abs: float
    mean_abs: float
    n_diff: int
    n_over_1: int
    worst: tuple[int, ...] = ()
    worst_values: tuple[Any, Any] = (None, None)
    abs_diff: np.ndarray | None = field(default=None, repr=False, compare=False)

    @property
    def same_shape(self) -> bool:
        return self.shape == self.oracle_shape

    @property
    def same_dtype(self) -> bool:
        return self.dtype == self.oracle_dtype

    @property
    def frac_diff(self) -> float:
        """Fraction of elements that differ at all."""
        return self.n_diff / self.size if self.size else (0.0 if self.same_shape else 1.0)

    def summary(self) -> str:
        """One line for a failure message or a report."""
        if not self.same_shape:
            return f"shape {self.shape} != oracle shape {self.oracle_shape}"
        cand, orac = self.worst_values
        where = f" at {self.worst} (candidate {cand!r}, oracle {orac!r})"
        dtypes = "" if self.same_dtype else f"; dtype {self.dtype} != oracle {self.oracle_dtype}"
        return (
            f"max |d| = {self.max_abs:.6g}, mean |d| = {self.mean_abs:.3g}, "
            f"{self.n_diff}/{self.size} differ ({100 * self.frac_diff:.3g}%)"
            + (where if self.n_diff else "")
            + dtypes
        )


def _as_array(value: Any) -> np.ndarray:
    if isinstance(value, np.ndarray):
        return value
    if isinstance(value, (tuple, list)):
        return np.asarray(value)
    if isinstance(value, (bool, np.bool_)):
        return np.asarray(value)
    if isinstance(value, (int, np.integer)):
        return np.asarray(value, dtype=np.int64) if isinstance(value, int) else np.asarray(value)
    return np.asarray(value)


def _is_parts(value: Any) -> bool:
    """A tuple of several outputs, e.g. (counts, bin_centres)."""
    return isinstance(value, tuple) and any(isinstance(v, (np.ndarray, tuple, list)) for v in value)


def flat_values(value: Any) -> np.ndarray:
    """All elements of an output (or of a tuple of outputs) as one float64 vector."""
    if _is_parts(value):
        return np.concatenate([flat_values(v) for v in value]) if value else np.zeros(0)
    return _as_array(value).astype(np.float64).reshape(-1)


def _combine(parts: list[Comparison]) -> Comparison:
    shape = tuple(p.shape for p in parts)
    oracle_shape = tuple(p.oracle_shape for p in parts)
    size = sum(p.size for p in parts)
    worst_part = max(range(len(parts)), key=lambda i: parts[i].max_abs) if parts else 0
    w = parts[worst_part] if parts else None
    diffs = [p.abs_diff.reshape(-1) for p in parts if p.abs_diff is not None]
    return Comparison(
        shape=shape,  # type: ignore[arg-type]
        oracle_shape=oracle_shape,  # type: ignore[arg-type]
        dtype=",".join(p.dtype for p in parts),
        oracle_dtype=",".join(p.oracle_dtype for p in parts),
        size=size if all(p.same_shape for p in parts) else 0,
        max_abs=max((p.max_abs for p in parts), default=0.0),
        mean_abs=(sum(p.mean_abs * p.size for p in parts) / size) if size else 0.0,
        n_diff=sum(p.n_diff for p in parts),
        n_over_1=sum(p.n_over_1 for p in parts),
        worst=(worst_part, *w.worst) if w is not None and w.n_diff else (),
        worst_values=w.worst_values if w is not None else (None, None),
        abs_diff=np.concatenate(diffs) if diffs else None,
    )


def compare(candidate: Any, oracle: Any, periodic: tuple[int, float] | None = None) -> Comparison:
    """Compare two outputs (arrays, scalars or sequences) element by element.

    A tuple of outputs (``(counts, bin_centres)``) is compared part by part; the
    worst location then starts with the part's index. ``periodic = (channel,
    period)`` measures that last-axis channel around a circle (a hue of 179 and one
    of 0 are 1 apart with period 180).

    Examples
    --------
    >>> c = compare(np.array([1, 2, 3], np.uint8), np.array([1, 2, 5], np.uint8))
    >>> c.max_abs, c.n_diff, c.worst
    (2.0, 1, (2,))
    """
    if _is_parts(candidate) or _is_parts(oracle):
        if not (_is_parts(candidate) and _is_parts(oracle)) or len(candidate) != len(oracle):
            return Comparison(
                shape=(len(candidate) if isinstance(candidate, tuple) else -1,),
                oracle_shape=(len(oracle) if isinstance(oracle, tuple) else -1,),
                dtype="tuple",
                oracle_dtype="tuple",
                size=0,
                max_abs=np.inf,
                mean_abs=np.inf,
                n_diff=0,
                n_over_1=0,
            )
        return _combine([compare(c, o) for c, o in zip(candidate, oracle, strict=True)])
    a = _as_array(candidate)
    b = _as_array(oracle)
    base = dict(shape=a.shape, oracle_shape=b.shape, dtype=str(a.dtype), oracle_dtype=str(b.dtype))
    if a.shape != b.shape:
        return Comparison(**base, size=0, max_abs=np.inf, mean_abs=np.inf, n_diff=0, n_over_1=0)
    if a.size == 0:
        return Comparison(**base, size=0, max_abs=0.0, mean_abs=0.0, n_diff=0, n_over_1=0)
    af = a.astype(np.float64)
    bf = b.astype(np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        d = np.asarray(np.abs(af - bf))
    same = np.asarray((af == bf) | (np.isnan(af) & np.isnan(bf)))
    d[same] = 0.0
    d[np.isnan(d)] = np.inf  # NaN against a number, or inf - inf of opposite signs
    if periodic is not None and d.ndim and d.shape[-1] > periodic[0]:
        ch, period = periodic
        around = np.minimum(d[..., ch], np.abs(period - d[..., ch]))
        d[..., ch] = around
        same[..., ch] |= around == 0
    n_diff = int(np.count_nonzero(~same))
    flat = int(np.argmax(d))
    worst = tuple(int(i) for i in np.unravel_index(flat, d.shape)) if d.ndim else ()
    return Comparison(
        **base,
        size=int(a.size),
        max_abs=float(d.flat[flat]),
        mean_abs=float(np.mean(d)) if np.all(np.isfinite(d)) else float("inf"),
        n_diff=n_diff,
        n_over_1=int(np.count_nonzero(d > 1)),
        worst=worst if n_diff else (),
        worst_values=(a.flat[flat].item(), b.flat[flat].item()) if n_diff else (None, None),
        abs_diff=d,
    )
