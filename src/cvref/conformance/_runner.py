"""Run registry entries: candidate against oracle on generated and fixed inputs."""

from __future__ import annotations

import contextlib
import copy
import time
import warnings
import zlib
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from hypothesis import HealthCheck, given, seed, settings

from cvref.conformance._compare import Comparison, compare
from cvref.conformance._registry import Case, Entry, bound, resolve
from cvref.conformance._tiers import Divergent

__all__ = ["PROFILES", "EntryResult", "check_entry", "same_inputs"]

#: Examples per entry, per hypothesis profile (fixed examples come on top).
PROFILES: dict[str, int] = {"ci": 30, "thorough": 400}


@dataclass
class EntryResult:
    """The outcome of one entry: pass/fail and the measured differences."""

    name: str
    op: str
    oracle: str
    tier: str
    reason: str
    passed: bool = True
    status: str = "pass"  # pass | fail | error | not covered
    n_cases: int = 0
    max_abs: float = 0.0
    mean_abs: float = 0.0
    n_diff: int = 0
    n_elements: int = 0
    worst: tuple[int, ...] = ()
    worst_values: tuple[Any, Any] = (None, None)
    worst_case: str = ""
    message: str = ""
    seconds: float = 0.0
    mean_sum: float = field(default=0.0, repr=False)

    @property
    def frac_diff(self) -> float:
        return self.n_diff / self.n_elements if self.n_elements else 0.0

    def add(self, cmp: Comparison, case: Case) -> None:
        self.n_cases += 1
        self.n_diff += cmp.n_diff
        self.n_elements += cmp.size
        self.mean_sum += cmp.mean_abs * cmp.size
        self.mean_abs = self.mean_sum / self.n_elements if self.n_elements else 0.0
        if cmp.max_abs > self.max_abs or not self.worst_case:
            self.max_abs = max(self.max_abs, cmp.max_abs)
            self.worst = cmp.worst
            self.worst_values = cmp.worst_values
            self.worst_case = case.describe()

    def as_dict(self) -> dict[str, Any]:
        out = {k: v for k, v in self.__dict__.items() if k != "mean_sum"}
        out["frac_diff"] = self.frac_diff
        out["worst"] = list(self.worst)
        out["worst_values"] = [_jsonable(v) for v in self.worst_values]
        out["max_abs"] = _jsonable(self.max_abs)
        return out


def _jsonable(v: Any) -> Any:
    if isinstance(v, float) and not np.isfinite(v):
        return str(v)
    return v


class TierViolation(AssertionError):
    """A case on which the candidate left its tier."""


def same_inputs(a: Any, b: Any) -> bool:
    """Whether two argument structures hold identical values (arrays bit for bit)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (
            isinstance(a, np.ndarray)
            and isinstance(b, np.ndarray)
            and a.shape == b.shape
            and a.dtype == b.dtype
            and np.array_equal(a, b, equal_nan=a.dtype.kind in "fc")
        )
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return len(a) == len(b) and all(same_inputs(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same_inputs(a[k], b[k]) for k in a)
    try:
        return bool(a == b) or (a != a and b != b)
    except Exception:
        return a is b


@contextlib.contextmanager
def _ipp(entry: Entry) -> Iterator[None]:
    if entry.oracle != "opencv" or entry.ipp is None:
        yield
        return
    import cv2

    before = cv2.ipp.useIPP()
    cv2.ipp.setUseIPP(entry.ipp)
    try:
        yield
    finally:
        cv2.ipp.setUseIPP(before)


def _call(fn: Callable[..., Any], case: Case) -> Any:
    args, kwargs = copy.deepcopy(case.args), copy.deepcopy(case.kwargs)
    with warnings.catch_warnings():
        # The oracles' own warnings (a divide by zero for identical images, a
        # downcast note) are part of what is emulated, not failures of the run.
        warnings.simplefilter("ignore")
        return fn(*args, **kwargs)


def run_case(
    entry: Entry, case: Case, candidate: Callable[..., Any], oracle: Callable[..., Any]
) -> tuple[Comparison, str | None]:
    """Call both sides on `case`; return the comparison and the tier's verdict."""
    args = copy.deepcopy(case.args)
    kwargs = copy.deepcopy(case.kwargs)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        got = candidate(*args, **kwargs)
    inputs = {k: v for k, v in kwargs.items() if k not in entry.outputs}
    originals = {k: v for k, v in case.kwargs.items() if k not in entry.outputs}
    if not same_inputs((args, inputs), (case.args, originals)):
        return compare(0, 0), "the candidate modified its input"
    with _ipp(entry):
        want = _call(oracle, case)
    cmp = compare(got, want, entry.periodic)
    return cmp, entry.tier.check(cmp, got, want)


def check_entry(
    entry: Entry,
    *,
    profile: str = "ci",
    candidate: Callable[..., Any] | None = None,
    max_examples: int | None = None,
) -> EntryResult:
    """Run one entry: its fixed examples, its witness, then generated cases.

    Parameters
    ----------
    entry : Entry
        The registry entry.
    profile : {"ci", "thorough"}
        Number of generated cases (see `PROFILES`).
    candidate : callable, optional
        Replaces the entry's candidate (``cvref conform --candidate``).
    max_examples : int, optional
        Overrides the profile's number of generated cases.

    Returns
    -------
    EntryResult
        Pass/fail plus max |d|, mean |d|, fraction differing and worst location over
        all cases run. Generated inputs are derandomised by the entry's name, so a
        failure is reproducible.
    """
    result = EntryResult(entry.name, entry.op, entry.oracle, str(entry.tier), entry.reason)
    start = time.perf_counter()
    try:
        cand = bound(entry, candidate if candidate is not None else resolve(entry.candidate))
        ref = bound(entry, resolve(entry.reference))
        for case in entry.examples:
            cmp, verdict = run_case(entry, case, cand, ref)
            result.add(cmp, case)
            if verdict:
                raise TierViolation(f"example {case.describe()}: {verdict}")
        if entry.witness is not None:
            cmp, verdict = run_case(entry, entry.witness, cand, ref)
            result.add(cmp, entry.witness)
            assert isinstance(entry.tier, Divergent)
            if verdict:
                raise TierViolation(f"witness {entry.witness.describe()}: {verdict}")
            if cmp.max_abs != entry.tier.max_abs:
                raise TierViolation(
                    f"divergence changed: witness {entry.witness.describe()} now differs by "
                    f"{cmp.max_abs:g}, pinned {entry.tier.max_abs:g}"
                )

        n = PROFILES[profile] if max_examples is None else max_examples

        @settings(
            max_examples=n,
            deadline=None,
            database=None,
            derandomize=False,
            suppress_health_check=list(HealthCheck),
            print_blob=False,
        )
        @seed(zlib.crc32(entry.name.encode()))
        @given(entry.cases())
        def generated(case: Case) -> None:
            cmp, verdict = run_case(entry, case, cand, ref)
            result.add(cmp, case)
            if verdict:
                raise TierViolation(f"{case.describe()}: {verdict}")

        if n > 0:
            generated()
        spread = entry.tier.check_fraction(result.n_diff, result.n_elements)
        if spread:
            raise TierViolation(spread)
    except TierViolation as exc:
        result.passed, result.status, result.message = False, "fail", str(exc)
    except Exception as exc:  # an oracle or candidate crashed: report it, keep going
        result.passed, result.status = False, "error"
        result.message = f"{type(exc).__name__}: {exc}"
    result.seconds = time.perf_counter() - start
    return result
