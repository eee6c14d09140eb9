"""Tolerance tiers: how close a candidate must be to its oracle.

========================  ==============================================================
tier                      passes when
========================  ==============================================================
``Exact()``               same shape, same dtype, identical values (NaN where NaN)
``Lsb(k, frac)``          same shape and dtype, integer values within k everywhere, at
                          most `frac` of the elements (over the whole run) differ
``Close(rtol, atol)``     same shape and dtype, ``|d| <= atol + rtol * |oracle|``
``Divergent(max_abs)``    a documented difference: same shape, ``max |d| <= max_abs``
                          (the measured size, pinned so that a change is noticed)
========================  ==============================================================
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from cvref.conformance._compare import Comparison, flat_values

__all__ = ["Close", "Divergent", "Exact", "Lsb", "Tier"]


class Tier:
    """Base of the tolerance tiers."""

    name: str = "tier"

    def check(self, cmp: Comparison, candidate: Any, oracle: Any) -> str | None:
        """None when one case's `cmp` passes, else the reason it fails."""
        raise NotImplementedError

    def check_fraction(self, n_diff: int, n_elements: int) -> str | None:
        """None when the fraction of differing elements over a whole run is allowed.

        Fractions are judged over all cases of a run, not per case: one differing
        pixel of a 1x1 image is 100% of it.
        """
        frac = getattr(self, "frac", 1.0)
        if n_elements and n_diff / n_elements > frac:
            return (
                f"{100 * n_diff / n_elements:.3g}% of elements differ over the run "
                f"> {100 * frac:.3g}% allowed by {self}"
            )
        return None

    def __str__(self) -> str:
        return self.name

    def _shape_dtype(self, cmp: Comparison, *, dtype: bool = True) -> str | None:
        if not cmp.same_shape:
            return cmp.summary()
        if dtype and not cmp.same_dtype:
            return f"dtype {cmp.dtype} != oracle dtype {cmp.oracle_dtype}"
        return None


@dataclass(frozen=True)
class Exact(Tier):
    """Identical arrays: same shape, same dtype, same values, NaN where NaN."""

    name = "exact"

    def check(self, cmp: Comparison, candidate: Any, oracle: Any) -> str | None:
        bad = self._shape_dtype(cmp)
        if bad:
            return bad
        return None if cmp.n_diff == 0 else cmp.summary()

    def __str__(self) -> str:
        return "exact"


@dataclass(frozen=True)
class Lsb(Tier):
    """Integer outputs within `k` levels everywhere, at most `frac` of them differing."""

    k: int
    frac: float = 1.0
    name = "lsb"

    def check(self, cmp: Comparison, candidate: Any, oracle: Any) -> str | None:
        bad = self._shape_dtype(cmp)
        if bad:
            return bad
        if cmp.max_abs > self.k:
            return f"max |d| {cmp.max_abs:g} > {self.k}: {cmp.summary()}"
        return None

    def __str__(self) -> str:
        return f"lsb({self.k}, {self.frac:g})"


@dataclass(frozen=True)
class Close(Tier):
    """Float outputs with ``|d| <= atol + rtol * |oracle|``, NaN where NaN."""

    rtol: float = 0.0
    atol: float = 0.0
    name = "close"

    def check(self, cmp: Comparison, candidate: Any, oracle: Any) -> str | None:
        bad = self._shape_dtype(cmp)
        if bad:
            return bad
        if cmp.n_diff == 0:
            return None
        ref = np.abs(flat_values(oracle))
        d = cmp.abs_diff.reshape(-1) if cmp.abs_diff is not None else np.zeros(0)
        bound = self.atol + self.rtol * np.where(np.isfinite(ref), ref, 0.0)
        over = d > bound
        if np.any(over):
            return f"{int(np.count_nonzero(over))} element(s) beyond {self}: {cmp.summary()}"
        return None

    def __str__(self) -> str:
        return f"close(rtol={self.rtol:g}, atol={self.atol:g})"


@dataclass(frozen=True)
class Divergent(Tier):
    """A documented difference whose measured size is pinned.

    Parameters
    ----------
    max_abs : float
        The largest |d| measured (over the thorough profile and the entry's
        examples). A run that exceeds it fails: the divergence grew.
    frac : float, optional
        Largest fraction of differing elements measured, 1.0 if not pinned.
    check_dtype : bool, optional
        Whether the dtypes must agree too.
    """

    max_abs: float
    frac: float = 1.0
    check_dtype: bool = True
    name = "divergent"

    def check(self, cmp: Comparison, candidate: Any, oracle: Any) -> str | None:
        bad = self._shape_dtype(cmp, dtype=self.check_dtype)
        if bad:
            return bad
        if cmp.max_abs > self.max_abs:
            return (
                f"divergence grew: max |d| {cmp.max_abs:g} > pinned {self.max_abs:g}: "
                + cmp.summary()
            )
        return None

    def __str__(self) -> str:
        return f"divergent(max_abs={self.max_abs:g})"
