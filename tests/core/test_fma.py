"""The fused multiply-add emulations against exact rational arithmetic.

Every expected value is ``a * b + c`` computed with `fractions.Fraction` and rounded
once to the nearest float (ties to even), so these tests need no oracle. The cases
are built to be hard: sums landing on or next to a midpoint between two floats of
the result type (where rounding twice goes wrong), cancellations, tiny and subnormal
results, zeros of both signs and non-finite operands.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

from cvref._core.fma import fma32, fma64


def _round(x: Fraction, dtype: type) -> float:
    """`x` rounded once to the nearest `dtype` value, ties to the even mantissa."""
    guess = dtype(float(x))  # within an ulp of the answer
    below = np.nextafter(guess, dtype(-np.inf))
    above = np.nextafter(guess, dtype(np.inf))
    cands = [v for v in (below, guess, above) if np.isfinite(v)]
    best = min(abs(Fraction(float(v)) - x) for v in cands)
    ties = [v for v in cands if abs(Fraction(float(v)) - x) == best]
    if len(ties) == 1:
        return ties[0]
    bits = np.array(ties).view(np.uint32 if dtype is np.float32 else np.uint64)
    return ties[int(np.flatnonzero((bits & 1) == 0)[0])]


def _hard_cases(dtype: type, n: int, seed: int) -> tuple[np.ndarray, ...]:
    rng = np.random.default_rng(seed)
    info = np.finfo(dtype)
    bits = info.nmant + 1
    a = (rng.uniform(1, 2, n) * 2.0 ** rng.integers(-20, 20, n)).astype(dtype)
    b = (rng.uniform(1, 2, n) * 2.0 ** rng.integers(-20, 20, n)).astype(dtype)
    a[rng.uniform(size=n) < 0.5] *= -1
    p = [Fraction(float(x)) * Fraction(float(y)) for x, y in zip(a, b, strict=True)]
    c = np.empty(n, dtype)
    for i, pi in enumerate(p):
        kind = i % 4
        r = dtype(float(pi))  # the product rounded once
        ulp = Fraction(float(np.spacing(abs(r))))
        if kind == 0:  # c moves the sum onto a midpoint of the result type
            c[i] = dtype(float(-(pi - Fraction(float(r))) + ulp / 2))
        elif kind == 1:  # ... or just next to it, by far less than an ulp
            off = ulp / 2 + ulp * Fraction(1, 2 ** int(rng.integers(2, bits)))
            c[i] = dtype(float(-(pi - Fraction(float(r))) + off))
        elif kind == 2:  # cancellation: c is minus the rounded product
            c[i] = -r
        else:  # a random addend of another magnitude
            c[i] = dtype(rng.uniform(-1, 1) * 2.0 ** int(rng.integers(-40, 40)))
    return a, b, c


def _double_rounding_cases(n: int, seed: int) -> tuple[np.ndarray, ...]:
    """float32 cases that rounding the float64 sum to float32 gets wrong: c has an odd
    mantissa and ``a b = +-2**k (1 - 2**-46)`` sits just inside half an ulp of c, so the
    float64 sum rounds onto the midpoint and the float32 tie goes to the even (wrong)
    neighbour."""
    rng = np.random.default_rng(seed)
    c = (rng.uniform(1, 2, n) * 2.0 ** rng.integers(-30, 30, n)).astype(np.float32)
    c = (c.view(np.uint32) | 1).view(np.float32)  # odd mantissa
    c[rng.uniform(size=n) < 0.5] *= -1
    k = np.log2(np.spacing(np.abs(c)).astype(np.float64)).astype(int) - 1  # half an ulp
    split = rng.integers(-10, 10, n)
    sign = np.where(rng.uniform(size=n) < 0.5, 1.0, -1.0)
    a = (sign * (1 + 2.0**-23) * 2.0**split).astype(np.float32)
    b = ((1 - 2.0**-23) * 2.0 ** (k - split)).astype(np.float32)
    return a, b, c


def _subnormal_traps(n: int, seed: int) -> tuple[np.ndarray, ...]:
    """The same trap where the result is a float32 subnormal (spacing 2**-149): c an
    odd multiple of 2**-149 and ``a b = +-2**-150 (1 - 2**-46)``."""
    rng = np.random.default_rng(seed)
    c = (2 * rng.integers(1, 2**22, n) + 1) * 2.0**-149
    c[rng.uniform(size=n) < 0.5] *= -1
    sign = np.where(rng.uniform(size=n) < 0.5, 1.0, -1.0)
    split = rng.integers(-20, 20, n)
    a = (sign * (1 + 2.0**-23) * 2.0 ** (split - 75)).astype(np.float32)
    b = ((1 - 2.0**-23) * 2.0 ** (-75 - split)).astype(np.float32)
    return a, b, c.astype(np.float32)


@pytest.mark.parametrize("traps", [_double_rounding_cases, _subnormal_traps])
def test_fma32_where_rounding_twice_fails(traps):
    a, b, c = traps(2000, 3)
    twice = (a.astype(np.float64) * b + c).astype(np.float32)
    want = [
        _round(Fraction(float(x)) * Fraction(float(y)) + Fraction(float(z)), np.float32)
        for x, y, z in zip(a, b, c, strict=True)
    ]
    want = np.array(want, np.float32)
    assert (twice != want).all()  # the construction works: every case is a trap
    np.testing.assert_array_equal(fma32(a, b, c), want)


@pytest.mark.parametrize(("fma", "dtype"), [(fma32, np.float32), (fma64, np.float64)])
def test_fma_is_correctly_rounded_on_hard_cases(fma, dtype):
    a, b, c = _hard_cases(dtype, 4000, 11)
    got = fma(a, b, c)
    assert got.dtype == dtype
    want = [
        _round(Fraction(float(x)) * Fraction(float(y)) + Fraction(float(z)), dtype)
        for x, y, z in zip(a, b, c, strict=True)
    ]
    np.testing.assert_array_equal(got, np.array(want, dtype))


def test_fma32_tiny_subnormal_and_zero_results():
    rng = np.random.default_rng(5)
    n = 3000
    a = (rng.uniform(1, 2, n) * 2.0 ** rng.integers(-80, -60, n)).astype(np.float32)
    b = (rng.uniform(1, 2, n) * 2.0 ** rng.integers(-80, -60, n)).astype(np.float32)
    c = (rng.uniform(-1, 1, n) * 2.0 ** rng.integers(-150, -120, n)).astype(np.float32)
    c[::7] = 0.0
    a[::11] = 0.0
    c[::13] = -(a[::13].astype(np.float64) * b[::13]).astype(np.float32)
    got = fma32(a, b, c)
    want = [
        _round(Fraction(float(x)) * Fraction(float(y)) + Fraction(float(z)), np.float32)
        for x, y, z in zip(a, b, c, strict=True)
    ]
    np.testing.assert_array_equal(got, np.array(want, np.float32))


def test_fma32_non_finite_and_signed_zero():
    inf, nan = np.float32(np.inf), np.float32(np.nan)
    a = np.array([inf, 1, nan, 0, -0.0, 3e38], np.float32)
    b = np.array([2, inf, 1, 5, 5, 10], np.float32)
    c = np.array([1, -inf, 0, -0.0, -0.0, 0], np.float32)
    got = fma32(a, b, c)
    assert got[0] == np.inf
    assert np.isnan(got[1])
    assert np.isnan(got[2])
    assert got[3] == 0
    assert not np.signbit(got[3])
    assert got[4] == 0
    assert np.signbit(got[4])
    assert got[5] == np.inf  # beyond float32's range: overflow as the fused op does


def test_fma_broadcasts_and_keeps_inputs():
    a = np.linspace(-3, 3, 12, dtype=np.float32).reshape(3, 4)
    keep = a.copy()
    out = fma32(a, np.float32(1.5), np.float32(0.25))
    assert out.shape == (3, 4)
    np.testing.assert_array_equal(a, keep)
    np.testing.assert_array_equal(out, (a.astype(np.float64) * 1.5 + 0.25).astype(np.float32))
