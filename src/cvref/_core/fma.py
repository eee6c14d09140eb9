"""Fused multiply-add ``a * b + c`` with a single rounding, vectorised in NumPy.

OpenCV's kernels fuse multiply-adds on CPUs that have FMA; reproducing them bit for
bit needs the fused result, which NumPy has no ufunc for. Both functions are exact
emulations built from error-free transformations and rounding to odd [1]_:

- :func:`fma32` for float32 operands: the product of two float32 is exact in
  float64; the sum is rounded to odd in float64 and then to nearest in float32,
  which is the correctly rounded float32 result because 53 >= 24 + 2.
- :func:`fma64` for float64 operands: the exact product as a pair (Veltkamp/Dekker
  split), a TwoSum with `c`, the low parts added with rounding to odd, and one final
  rounding to nearest (Boldo and Melquiond's algorithm).

Valid away from overflow and underflow of the intermediate products (|a*b| below
about 1e300 for fma64); non-finite results are those of the unfused expression.

References
----------
.. [1] S. Boldo and G. Melquiond, "Emulation of FMA and correctly rounded sums:
   proved algorithms using rounding to odd", IEEE Trans. Computers 57(4), 2008.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["fma32", "fma64"]

_SPLIT = 134217729.0  # 2**27 + 1
# float64 bit patterns (sign cleared) of 0 < |x| < 2**-125, minus one: float32's
# subnormal range with a binade of margin
_FLT_SUBNORMAL_BITS = np.uint64((1023 - 125) << 52) - np.uint64(1)


def _two_sum(a: NDArray, b: NDArray) -> tuple[NDArray, NDArray]:
    s = a + b
    bb = s - a
    return s, (a - (s - bb)) + (b - bb)


def _add_round_to_odd(x: NDArray, y: NDArray) -> NDArray:
    """``x + y`` in float64 rounded to odd: exact sums stay, inexact ones take the
    neighbouring float whose last mantissa bit is 1."""
    s, e = _two_sum(x, y)
    bits = np.ascontiguousarray(s).view(np.int64)
    fix = (e != 0) & ((bits & 1) == 0) & np.isfinite(s)
    if np.any(fix):
        step = np.where((e > 0) == (s > 0), 1, -1)
        bits = np.where(fix, bits + step, bits)
    return bits.view(np.float64).reshape(np.shape(s))


def _split(a: NDArray) -> tuple[NDArray, NDArray]:
    t = _SPLIT * a
    hi = t - (t - a)
    return hi, a - hi


def fma64(a: ArrayLike, b: ArrayLike, c: ArrayLike) -> NDArray[np.float64]:
    """``a * b + c`` in float64 with one rounding (to nearest, ties to even).

    Examples
    --------
    >>> a = 1 + 2.0**-30
    >>> float(fma64(a, a, -1.0)) == 2.0**-29 + 2.0**-60   # a*a - 1 rounded first loses 2**-60
    True
    """
    a, b, c = (np.asarray(v, dtype=np.float64) for v in (a, b, c))
    a, b, c = np.broadcast_arrays(a, b, c)
    with np.errstate(invalid="ignore", over="ignore"):  # non-finite lanes: the plain result
        uh = a * b
        ah, al = _split(a)
        bh, bl = _split(b)
        ul = ((ah * bh - uh) + ah * bl + al * bh) + al * bl
        th, tl = _two_sum(c, uh)
        v = _add_round_to_odd(tl, ul)
        out = th + v
        plain = uh + c
    return np.where(np.isfinite(plain) & np.isfinite(out), out, plain)


def fma32(a: ArrayLike, b: ArrayLike, c: ArrayLike) -> NDArray[np.float32]:
    """``a * b + c`` for float32 operands, rounded once to float32.

    Examples
    --------
    >>> x = np.float32(1 + 2.0**-12)
    >>> bool(fma32(x, x, np.float32(-1)) == np.float32(2.0**-11 + 2.0**-24))
    True
    """
    a, b, c = (np.asarray(v, dtype=np.float32).astype(np.float64) for v in (a, b, c))
    with np.errstate(invalid="ignore", over="ignore"):  # inf - inf in the error terms
        p = a * b
        s = np.asarray(p + c)
        # Rounding the float64 sum s to float32 can differ from rounding the exact sum
        # only if s is a float32 rounding boundary: a midpoint between two float32
        # (low 29 mantissa bits 1 << 28) or a value in float32's subnormal range, where
        # the boundaries lie elsewhere (RN64 is monotone, so the exact sum and s are
        # on the same side of every boundary that s is not). Only those go through
        # rounding to odd.
        bits = s.view(np.int64) & 0x7FFFFFFFFFFFFFFF
        suspect = (bits & 0x1FFFFFFF) == 0x10000000
        suspect |= (bits - 1).view(np.uint64) < _FLT_SUBNORMAL_BITS
        if suspect.any():
            p, c = np.broadcast_arrays(p, c)
            s[suspect] = _add_round_to_odd(p[suspect], c[suspect])
        return s.astype(np.float32)
