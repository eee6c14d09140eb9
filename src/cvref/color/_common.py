"""Shared helpers of the colour conversions: channel checks and float evaluation."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import SUPPORTED_DTYPES, dtype_max, is_integer, saturate
from cvref._core.errors import ShapeError
from cvref._core.validate import check_array, check_choice

ORDERS = ("rgb", "bgr")


def colour_image(
    image: ArrayLike, name: str = "image", channels: tuple[int, ...] = (3, 4)
) -> NDArray:
    """An (..., C) array of a supported dtype with C in `channels`."""
    arr = check_array(image, name, dtypes=SUPPORTED_DTYPES)
    if arr.ndim < 1 or arr.shape[-1] not in channels:
        want = " or ".join(str(c) for c in channels)
        raise ShapeError(
            f"{name} must have {want} channels on its last axis, got shape {arr.shape}"
        )
    return arr


def rgb_planes(img: NDArray, order: str) -> tuple[NDArray, NDArray, NDArray]:
    """(R, G, B) as float64 views/copies, whatever the memory order."""
    check_choice(order, "channel_order", ORDERS)
    first, second, third = (img[..., i].astype(np.float64) for i in range(3))
    return (first, second, third) if order == "rgb" else (third, second, first)


def unit_scale(dtype: np.dtype) -> float:
    """The white level used to bring `dtype` to [0, 1]."""
    return float(dtype_max(dtype))


def float_type(dtype: np.dtype) -> np.dtype:
    """The float dtype a conversion returns: float dtypes stay, integers give float64."""
    return dtype if dtype.kind == "f" else np.dtype(np.float64)


def to_dtype(values: NDArray, dtype: np.dtype) -> NDArray:
    """Round half to even and saturate for integers; cast for floats."""
    return saturate(values, dtype) if is_integer(dtype) else values.astype(dtype)


#: Pixels per band of the colour kernels: their float64 planes and temporaries stay
#: in cache (see the performance notes: whole-image temporaries were 2-3x slower).
BAND_PIXELS = 1 << 14


def pixel_bands(
    img: NDArray,
    kernel: Callable[[NDArray, NDArray], None],
    dtype: np.dtype | type,
    channels: int = 3,
) -> NDArray:
    """Run ``kernel(block, out)`` on bands of pixels and return the (..., channels) result.

    `block` is an (n, C) view of the input's pixels, `out` the (n, channels) view of
    the output that the kernel fills. Element-wise kernels give the same values as
    a whole-image evaluation.
    """
    flat = img.reshape(-1, img.shape[-1])
    out = np.empty((flat.shape[0], channels), dtype)
    for start in range(0, flat.shape[0], BAND_PIXELS):
        kernel(flat[start : start + BAND_PIXELS], out[start : start + BAND_PIXELS])
    return out.reshape(*img.shape[:-1], channels)


def map_pixels(
    img: NDArray, formula: Callable[[NDArray], NDArray], dtype: np.dtype | type, channels: int = 3
) -> NDArray:
    """``formula(pixels)`` for an element-wise formula of (n, C) pixel blocks, in bands."""

    def kernel(block: NDArray, out: NDArray) -> None:
        out[:] = formula(block)

    return pixel_bands(img, kernel, dtype, channels)


def store(out: NDArray, i: int, plane: NDArray) -> None:
    """Write a float64 plane to channel `i` of `out`, rounded and saturated for integers."""
    if is_integer(out.dtype):
        np.rint(plane, out=plane)
        np.clip(plane, 0, dtype_max(out.dtype), out=plane)
    out[:, i] = plane


#: Pixels per BLAS call of `weighted_sum`: OpenBLAS runs a matrix-vector product
#: single-threaded below 9216 elements (2048 x 3 here). Threaded BLAS on such tiny
#: products is slow and erratic (see the performance notes).
BLAS_PIXELS = 2048


def weighted_sum(colour: NDArray, weights: NDArray) -> NDArray:
    """``colour @ weights`` for an (n, 3) float block, in single-threaded BLAS calls."""
    n = colour.shape[0]
    body = n - n % BLAS_PIXELS
    out = np.empty(n, np.result_type(colour, weights))
    if body:
        np.matmul(
            colour[:body].reshape(-1, BLAS_PIXELS, colour.shape[1]),
            weights,
            out=out[:body].reshape(-1, BLAS_PIXELS),
        )
    if body < n:
        np.matmul(colour[body:], weights, out=out[body:])
    return out
