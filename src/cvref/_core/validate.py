"""Input validators shared by every op.

Each validator names the parameter it checks, says what was expected and what was
given, and suggests the fix. None of them modifies its input.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable, Sequence

import numpy as np
from numpy.typing import ArrayLike, DTypeLike, NDArray

from cvref._core.dtypes import SUPPORTED_DTYPES
from cvref._core.errors import DegenerateInputError, ShapeError

__all__ = [
    "check_array",
    "check_choice",
    "check_image",
    "check_matrix",
    "check_points",
    "check_real",
    "check_same_shape",
    "dtype_names",
]


def dtype_names(dtypes: Iterable[DTypeLike]) -> str:
    """'uint8, uint16, float32 or float64' for a message."""
    names = [np.dtype(d).name for d in dtypes]
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]


def check_array(
    value: ArrayLike,
    name: str,
    *,
    dtypes: Sequence[DTypeLike] | None = None,
    ndim: int | Sequence[int] | None = None,
    allow_empty: bool = False,
) -> NDArray:
    """Return `value` as an ndarray after checking its kind, dtype, ndim and size.

    Raises
    ------
    TypeError
        If `value` is not numeric, or its dtype is not among `dtypes`.
    ShapeError
        If its number of dimensions is not `ndim`, or it is empty and `allow_empty` is False.
    """
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a numeric array, got a {type(value).__name__}")
    arr = np.asarray(value)
    if arr.dtype.kind not in "biuf":
        raise TypeError(
            f"{name} must be a real numeric array, got dtype {arr.dtype}"
            + (" (complex values have no intensity)" if arr.dtype.kind == "c" else "")
        )
    if dtypes is not None and arr.dtype not in [np.dtype(d) for d in dtypes]:
        raise TypeError(
            f"{name} must have dtype {dtype_names(dtypes)}, got {arr.dtype}; "
            f"convert it first, e.g. with cvref.intensity.convert_dtype({name}, "
            f"np.{np.dtype(dtypes[0]).name})"
        )
    if ndim is not None:
        allowed = (ndim,) if isinstance(ndim, int) else tuple(ndim)
        if arr.ndim not in allowed:
            want = " or ".join(f"{n}-D" for n in allowed)
            raise ShapeError(f"{name} must be {want}, got shape {arr.shape}")
    if not allow_empty and arr.size == 0:
        raise ShapeError(f"{name} must not be empty, got shape {arr.shape}")
    return arr


def check_image(
    image: ArrayLike,
    name: str = "image",
    *,
    dtypes: Sequence[DTypeLike] = SUPPORTED_DTYPES,
    channels: int | Sequence[int] | None = None,
) -> NDArray:
    """Check an image: (H, W) or (H, W, C), non-empty, of one of `dtypes`.

    Parameters
    ----------
    image : array_like
        The image to check.
    name : str
        The parameter name used in error messages.
    dtypes : sequence of dtype-like
        Accepted dtypes. Default: uint8, uint16, float32, float64.
    channels : int or sequence of int, optional
        Accepted channel counts; a 2-D image counts as 1 channel.

    Returns
    -------
    ndarray
        `image` itself when it is already an ndarray (never a copy, never modified).

    Raises
    ------
    TypeError
        If the dtype is not accepted.
    ShapeError
        If the image is not 2-D or 3-D, has no pixels, or has the wrong channel count.

    Examples
    --------
    >>> check_image(np.zeros((2, 2, 2, 2), np.uint8))
    Traceback (most recent call last):
    ...
    cvref._core.errors.ShapeError: image must be (H, W) or (H, W, C), got shape (2, 2, 2, 2)
    """
    if isinstance(image, (str, bytes)):
        raise TypeError(f"{name} must be an ndarray, got a {type(image).__name__}")
    arr = np.asarray(image)
    if arr.dtype == np.bool_:
        raise TypeError(
            f"{name} must have dtype {dtype_names(dtypes)}, got bool; "
            f"use {name}.astype(np.uint8) * 255 for a binary image"
        )
    arr = check_array(arr, name, dtypes=dtypes, allow_empty=True)
    if arr.ndim not in (2, 3):
        raise ShapeError(f"{name} must be (H, W) or (H, W, C), got shape {arr.shape}")
    if arr.size == 0:
        raise ShapeError(f"{name} must have at least one pixel, got shape {arr.shape}")
    if channels is not None:
        allowed = (channels,) if isinstance(channels, int) else tuple(channels)
        n = 1 if arr.ndim == 2 else arr.shape[2]
        if n not in allowed:
            want = " or ".join(str(c) for c in allowed)
            raise ShapeError(f"{name} must have {want} channel(s), got shape {arr.shape}")
    return arr


def check_image_shape(shape: object, name: str) -> tuple[int, int]:
    """`shape` as (rows, cols) of positive integers; a ShapeError naming `name` otherwise."""
    arr = check_array(shape, name, ndim=1)
    if arr.shape != (2,) or arr.dtype.kind not in "iu" or np.any(arr < 1):
        raise ShapeError(f"{name} must be (rows, cols) of positive integers, got {shape!r}")
    return int(arr[0]), int(arr[1])


def check_same_shape(a: NDArray, b: NDArray, names: tuple[str, str]) -> None:
    """Raise ShapeError unless `a` and `b` have the same shape."""
    if a.shape != b.shape:
        raise ShapeError(
            f"{names[0]} and {names[1]} must have the same shape, got {a.shape} and {b.shape}"
        )


def check_real(
    value: object,
    name: str,
    *,
    finite: bool = True,
    positive: bool = False,
    nonnegative: bool = False,
) -> float:
    """Return `value` as a Python float after checking it is a real number.

    Raises
    ------
    TypeError
        If `value` is not a real number (a bool, a string, an array of more than one element).
    ValueError
        If it is NaN or infinite while `finite`, or not > 0 / >= 0 when asked.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.generic)):
        if isinstance(value, np.ndarray) and value.size == 1 and value.dtype.kind in "iuf":
            value = value.item()
        else:
            raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    out = float(value)  # type: ignore[arg-type]
    if finite and not math.isfinite(out):
        raise ValueError(f"{name} must be finite, got {out}")
    if positive and not out > 0:
        raise ValueError(f"{name} must be > 0, got {out}")
    if nonnegative and not out >= 0:
        raise ValueError(f"{name} must be >= 0, got {out}")
    return out


def check_choice(value: object, name: str, choices: Iterable[str]) -> str:
    """Raise ValueError unless `value` is one of `choices`."""
    options = tuple(choices)
    if not isinstance(value, str) or value not in options:
        listed = ", ".join(repr(c) for c in options)
        raise ValueError(f"{name} must be one of {listed}, got {value!r}")
    return value


def check_points(
    points: ArrayLike, name: str = "points", *, min_count: int = 1
) -> NDArray[np.float64]:
    """Check 2-D points: an (N, 2) array of finite (x, y), N >= `min_count`.

    Returns
    -------
    (N, 2) ndarray of float64
        A new array; x is the column, y the row.

    Raises
    ------
    TypeError
        If `points` is not numeric.
    ShapeError
        If it is not (N, 2), or has fewer than `min_count` points.
    ValueError
        If a coordinate is NaN or infinite.

    Examples
    --------
    >>> check_points([[0, 0], [1, 2]]).shape
    (2, 2)
    >>> check_points([[0, 0, 1]])
    Traceback (most recent call last):
    ...
    cvref._core.errors.ShapeError: points must be (N, 2) as (x, y), got shape (1, 3)
    """
    arr = check_array(points, name, allow_empty=True)
    if arr.dtype == np.bool_:
        raise TypeError(f"{name} must hold numbers, got bool")
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ShapeError(f"{name} must be (N, 2) as (x, y), got shape {arr.shape}")
    if arr.shape[0] < min_count:
        raise ShapeError(f"{name} needs at least {min_count} point(s), got {arr.shape[0]}")
    out = arr.astype(np.float64, order="C")
    if not np.all(np.isfinite(out)):
        bad = int(np.flatnonzero(~np.isfinite(out).all(axis=1))[0])
        raise ValueError(f"{name} must be finite, point {bad} is {arr[bad].tolist()}")
    return out


def check_matrix(
    matrix: ArrayLike,
    name: str = "matrix",
    *,
    shapes: Sequence[tuple[int, int]] = ((3, 3),),
    invertible: bool = False,
) -> NDArray[np.float64]:
    """Check a transform matrix: one of `shapes`, finite, optionally invertible.

    Parameters
    ----------
    matrix : array_like
        The matrix.
    name : str
        Parameter name for messages.
    shapes : sequence of (rows, cols)
        Accepted shapes, e.g. ((2, 3), (3, 3)) for an affine or projective matrix.
    invertible : bool
        Require a non-singular matrix (its square part for 2 x 3).

    Returns
    -------
    ndarray of float64, a new array

    Raises
    ------
    ShapeError
        If the shape is not accepted.
    ValueError
        If an entry is NaN or infinite.
    DegenerateInputError
        If `invertible` and the matrix is singular (condition number above 1e12).

    Examples
    --------
    >>> check_matrix(np.zeros((3, 3)), "M", invertible=True)
    Traceback (most recent call last):
    ...
    cvref._core.errors.DegenerateInputError: M is singular (condition number inf); ...
    """
    arr = check_array(matrix, name, ndim=2)
    if tuple(arr.shape) not in [tuple(s) for s in shapes]:
        want = " or ".join(f"{r}x{c}" for r, c in shapes)
        raise ShapeError(f"{name} must be {want}, got shape {arr.shape}")
    out = arr.astype(np.float64, order="C")
    if not np.all(np.isfinite(out)):
        raise ValueError(f"{name} must be finite, got {arr.tolist()}")
    if invertible:
        square = out[:, :2] if out.shape == (2, 3) else out
        with np.errstate(divide="ignore", invalid="ignore"):
            cond = float(np.linalg.cond(square)) if np.any(square) else np.inf
        if not cond < 1e12:
            raise DegenerateInputError(
                f"{name} is singular (condition number {cond:.3g}); a transform must be "
                "invertible: check for collinear or repeated points"
            )
    return out
