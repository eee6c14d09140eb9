"""The dtype policy of cvref, written once.

Every op refers here for which dtypes it accepts, what range each dtype means, how
results are rounded and how they are brought back into an integer dtype.

======== ============== ==========================================================
dtype    nominal range  notes
======== ============== ==========================================================
uint8    0 .. 255       integer results are rounded, then saturated (never wrap)
uint16   0 .. 65535     as uint8
float32  0.0 .. 1.0     values outside the range are accepted and kept
float64  0.0 .. 1.0     as float32
======== ============== ==========================================================

Rounding is round half to even (``np.rint``, C ``lrint``, OpenCV ``cvRound``)
unless an op documents another rule. Saturation clips to the integer dtype's range
after rounding, so ``300.0 -> 255`` and ``-3.0 -> 0`` for uint8. Float results are
never clipped unless the op says so. Internal arithmetic is float64 unless the op
documents otherwise.
"""

from __future__ import annotations

from typing import Final

import numpy as np
from numpy.typing import DTypeLike, NDArray

__all__ = [
    "FLOAT_DTYPES",
    "INTEGER_DTYPES",
    "SUPPORTED_DTYPES",
    "dtype_max",
    "dtype_range",
    "is_float",
    "is_integer",
    "round_half_even",
    "saturate",
]

INTEGER_DTYPES: Final = (np.dtype(np.uint8), np.dtype(np.uint16))
FLOAT_DTYPES: Final = (np.dtype(np.float32), np.dtype(np.float64))
SUPPORTED_DTYPES: Final = INTEGER_DTYPES + FLOAT_DTYPES


def is_integer(dtype: DTypeLike) -> bool:
    """Whether `dtype` is one of the supported integer dtypes (uint8, uint16)."""
    return np.dtype(dtype) in INTEGER_DTYPES


def is_float(dtype: DTypeLike) -> bool:
    """Whether `dtype` is one of the supported float dtypes (float32, float64)."""
    return np.dtype(dtype) in FLOAT_DTYPES


def dtype_range(dtype: DTypeLike) -> tuple[float, float]:
    """Nominal (low, high) intensity range of `dtype`: (0, 255), (0, 65535) or (0.0, 1.0).

    >>> dtype_range(np.uint8)
    (0, 255)
    >>> dtype_range(np.float32)
    (0.0, 1.0)
    """
    dt = np.dtype(dtype)
    if dt.kind == "u" or dt.kind == "i":
        info = np.iinfo(dt)
        return int(info.min), int(info.max)
    if dt.kind == "f":
        return 0.0, 1.0
    raise TypeError(f"dtype must be an integer or float dtype, got {dt}")


def dtype_max(dtype: DTypeLike) -> float:
    """The white level of `dtype`: 255, 65535, or 1.0 for floats."""
    return dtype_range(dtype)[1]


def round_half_even(values: NDArray[np.floating]) -> NDArray[np.floating]:
    """Round to the nearest integer, ties to even (``0.5 -> 0``, ``1.5 -> 2``, ``-2.5 -> -2``)."""
    return np.rint(values)


def saturate(values: NDArray, dtype: DTypeLike, *, rounding: str = "half_even") -> NDArray:
    """Bring `values` into `dtype`: round and clip for integers, cast for floats.

    Parameters
    ----------
    values : ndarray
        Values of any real dtype.
    dtype : dtype-like
        Target dtype.
    rounding : {"half_even", "truncate", "none"}
        How non-integral values become integers: round half to even (the default),
        truncate toward zero, or "none" when `values` are already integral.

    Returns
    -------
    ndarray of `dtype`
        For integer `dtype`: rounded, then saturated to the dtype's range (NaN becomes
        0). For float `dtype`: a plain cast, no clipping.
    """
    dt = np.dtype(dtype)
    if dt.kind == "f":
        return np.asarray(values).astype(dt, copy=False)
    arr = np.asarray(values)
    if arr.dtype.kind == "f":
        if rounding == "half_even":
            arr = np.rint(arr)
        elif rounding == "truncate":
            arr = np.trunc(arr)
        elif rounding != "none":
            raise ValueError(
                f"rounding must be 'half_even', 'truncate' or 'none', got {rounding!r}"
            )
        info = np.iinfo(dt)
        arr = np.clip(arr, info.min, info.max)
        arr = np.where(np.isnan(arr), 0, arr) if np.isnan(arr).any() else arr
        return arr.astype(dt)
    info = np.iinfo(dt)
    if arr.dtype == dt:
        return arr
    src = np.iinfo(arr.dtype)
    if src.min >= info.min and src.max <= info.max:
        return arr.astype(dt)
    return np.clip(arr, info.min, info.max).astype(dt)
