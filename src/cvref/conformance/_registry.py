"""The conformance registry: one declaration per (op, oracle).

An :class:`Entry` names an op, a candidate callable (a cvref function under a
convention, or a compat function), an oracle callable (the real library, imported
lazily), a hypothesis strategy of inputs, a tolerance tier with its reason, and
fixed examples (edge cases and the witness of a divergence). ``tests/oracle``, the
``cvref conform`` report and ``cvref bench`` all read the same entries.
"""

from __future__ import annotations

import fnmatch
import importlib
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

from cvref.conformance._tiers import Divergent, Exact, Tier

__all__ = ["Bench", "Case", "Entry", "OracleMissing", "register", "registered", "resolve"]

#: oracle library -> (import name, pip distribution)
ORACLES: dict[str, tuple[str, str]] = {
    "opencv": ("cv2", "opencv-contrib-python-headless"),
    "skimage": ("skimage", "scikit-image"),
    "colour": ("colour", "colour-science"),
}


class OracleMissing(ImportError):
    """An oracle library is not installed."""


@dataclass(frozen=True)
class Case:
    """Positional and keyword arguments of one call, with a short label."""

    args: tuple[Any, ...] = ()
    kwargs: dict[str, Any] = field(default_factory=dict)
    label: str = ""

    def describe(self) -> str:
        """Shapes and dtypes of the array arguments, values of the others."""

        def one(v: Any) -> str:
            if hasattr(v, "shape") and hasattr(v, "dtype"):
                contiguous = (
                    "" if getattr(v, "flags", None) is None or v.flags.c_contiguous else " view"
                )
                return f"{v.dtype}{list(v.shape)}{contiguous}"
            text = repr(v)
            return text if len(text) <= 40 else text[:37] + "..."

        parts = [one(a) for a in self.args] + [f"{k}={one(v)}" for k, v in self.kwargs.items()]
        return (self.label + ": " if self.label else "") + "(" + ", ".join(parts) + ")"


@dataclass(frozen=True)
class Bench:
    """How to time an entry: build a call from a generated image.

    Parameters
    ----------
    make : callable
        ``make(image) -> Case``; `image` is a random (H, W) or (H, W, C) array.
    dtypes : tuple of str
        Image dtypes to time.
    channels : tuple of int
        Channel counts to time (1 means a 2-D image).
    reference : str or callable, optional
        The oracle call to time, when the entry's reference does more than call the
        oracle (a change of units, a reordering) that would distort the timing.
    """

    make: Callable[[Any], Case]
    dtypes: tuple[str, ...] = ("uint8", "float32")
    channels: tuple[int, ...] = (1, 3)
    reference: str | Callable[..., Any] | None = None


def resolve(target: str | Callable[..., Any]) -> Callable[..., Any]:
    """Import ``"package.module.attr"`` lazily; callables pass through.

    Raises
    ------
    OracleMissing
        If the module of an oracle is not installed, naming the extra to install.
    """
    if callable(target):
        return target
    parts = target.split(".")
    for cut in range(len(parts) - 1, 0, -1):
        module_name = ".".join(parts[:cut])
        try:
            obj: Any = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:
            top = parts[0]
            if exc.name is not None and exc.name.split(".")[0] == top and cut == 1:
                dist = {imp: dist for imp, dist in ORACLES.values()}.get(top, top)
                raise OracleMissing(
                    f"{target} needs {dist}; install the oracles with pip install 'cvref[test]'"
                ) from exc
            continue
        for attr in parts[cut:]:
            obj = getattr(obj, attr)
        return obj
    raise ImportError(f"cannot resolve {target!r}")


def bound(entry: Entry, fn: Callable[..., Any]) -> Callable[..., Any]:
    """`fn` as the entry calls it (through ``entry.call`` when there is one)."""
    if entry.call is None:
        return fn
    call = entry.call
    return lambda *args, **kwargs: call(fn, *args, **kwargs)


@dataclass(frozen=True)
class Entry:
    """One (op, oracle) pair of the registry.

    Parameters
    ----------
    op : str
        Operation name, the benchmark row name (``"LUT"``, ``"gamma_correct"``).
    oracle : {"opencv", "skimage", "colour"}
        The library checked against.
    candidate : str or callable
        The cvref side, a dotted path (``"cvref.compat.opencv.LUT"``) or a callable.
    reference : str or callable
        The oracle side, a dotted path (``"cv2.LUT"``) or a callable that imports the
        oracle itself, lazily.
    cases : callable
        ``cases() -> SearchStrategy[Case]``.
    tier : Tier
        The tolerance tier; anything looser than exact needs a `reason`.
    reason : str
        Why this tier (and, for a divergence, what differs and why).
    variant : str, optional
        Distinguishes several entries of one (op, oracle); the name is
        ``op/variant`` instead of ``op/oracle``.
    examples : tuple of Case
        Fixed cases always run before the generated ones (edge cases).
    witness : Case, optional
        For a divergent tier: a case whose max |d| equals the pinned size, so that a
        shrinking divergence is noticed too.
    compat : str, optional
        The oracle's own function name when `candidate` is a compat function; used by
        ``cvref conform --candidate MODULE``.
    ipp : bool, optional
        For OpenCV: run the oracle with IPP on or off (None: the library default).
    bench : Bench, optional
        How to time it.
    periodic : (int, float), optional
        A last-axis channel compared around a circle of that period (hue).
    outputs : tuple of str
        Keyword arguments that are output buffers the op writes into (``dst``,
        ``hist``), left out of the "inputs are never modified" check.
    call : callable, optional
        ``call(fn, *args, **kwargs)`` turns a resolved side into a result when the
        op is not a plain call, e.g. ``lambda f, img, c, g: f(c, g).apply(img)`` for a
        factory such as ``createCLAHE``. Applied to both sides.
    """

    op: str
    oracle: str
    candidate: str | Callable[..., Any]
    reference: str | Callable[..., Any]
    cases: Callable[[], Any]
    tier: Tier = field(default_factory=Exact)
    reason: str = ""
    variant: str = ""
    examples: tuple[Case, ...] = ()
    witness: Case | None = None
    compat: str | None = None
    ipp: bool | None = None
    bench: Bench | None = None
    call: Callable[..., Any] | None = None
    outputs: tuple[str, ...] = ()
    periodic: tuple[int, float] | None = None

    def __post_init__(self) -> None:
        if self.oracle not in ORACLES:
            raise ValueError(f"oracle must be one of {sorted(ORACLES)}, got {self.oracle!r}")
        if not isinstance(self.tier, Exact) and not self.reason:
            raise ValueError(f"{self.name}: a {self.tier} tier needs a reason")
        if self.witness is not None and not isinstance(self.tier, Divergent):
            raise ValueError(f"{self.name}: a witness belongs to a divergent tier")

    @property
    def name(self) -> str:
        return f"{self.op}/{self.variant or self.oracle}"


_REGISTRY: dict[str, Entry] = {}


def register(*new: Entry) -> None:
    """Add entries; a name may be registered once."""
    for entry in new:
        if entry.name in _REGISTRY:
            raise ValueError(f"entry {entry.name!r} is registered twice")
        _REGISTRY[entry.name] = entry


def _load() -> None:
    importlib.import_module("cvref.conformance.entries")


def registered(patterns: str | Iterable[str] | None = None) -> list[Entry]:
    """Registered entries whose name matches any of the glob `patterns` (all by default).

    A pattern without ``/`` or wildcard matches an op name and everything under it
    (``"LUT"`` selects ``LUT/opencv``).
    """
    _load()
    if patterns is None:
        return list(_REGISTRY.values())
    pats = [patterns] if isinstance(patterns, str) else list(patterns)
    pats = [p for chunk in pats for p in chunk.split(",") if p]

    def match(name: str) -> bool:
        return any(
            fnmatch.fnmatchcase(name, p) or fnmatch.fnmatchcase(name, p + "/*") for p in pats
        )

    return [e for e in _REGISTRY.values() if match(e.name)]


def iter_ops(selected: Iterable[Entry]) -> Iterator[tuple[str, list[Entry]]]:
    """Group entries by op, in registration order."""
    groups: dict[str, list[Entry]] = {}
    for e in selected:
        groups.setdefault(e.op, []).append(e)
    yield from groups.items()
