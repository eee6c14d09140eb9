"""Conversion between integer and float images (MATLAB ``im2double``/``im2uint8``)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, DTypeLike, NDArray

from cvref._core.dtypes import SUPPORTED_DTYPES, dtype_max, is_integer, saturate
from cvref._core.validate import check_image, dtype_names

__all__ = ["convert_dtype"]


def convert_dtype(image: ArrayLike, dtype: DTypeLike) -> NDArray:
    """Convert an image to another dtype, rescaling white to the new dtype's white.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    dtype : {uint8, uint16, float32, float64}
        Target dtype.

    Returns
    -------
    ndarray, same shape as `image`, of `dtype` (always a new array)

    Notes
    -----
    ==================  ==================================================
    conversion          rule
    ==================  ==================================================
    integer -> float    ``I / max`` (exact division in float64, then cast)
    float -> integer    ``round_half_even(clip(I, 0, 1) * max)``; NaN -> 0
    uint8 -> uint16     ``I * 257`` (exact: 65535 = 255 * 257)
    uint16 -> uint8     ``round_half_even(I / 257)``
    float -> float      a cast (float64 -> float32 rounds to nearest)
    ==================  ==================================================

    MATLAB's ``im2double`` is the same; ``im2uint8`` rounds half away from zero,
    which differs only on exact ties (none occur for uint16 -> uint8, since
    ``I / 257`` never ends in .5). scikit-image differs: ``img_as_float`` multiplies
    by ``1/255`` (last-ulp differences), ``img_as_ubyte`` raises for floats outside
    [-1, 1] and takes the top byte of uint16 (``I >> 8``, up to 1 level lower);
    see `cvref.compat.skimage` and conformance entry ``convert_dtype/skimage``.

    Examples
    --------
    >>> convert_dtype(np.array([[0, 51, 255]], np.uint8), np.float64).tolist()
    [[0.0, 0.2, 1.0]]
    >>> convert_dtype(np.array([[0.0, 0.5, 1.2]]), np.uint8)
    array([[  0, 128, 255]], dtype=uint8)
    """
    img = check_image(image)
    target = np.dtype(dtype)
    if target not in SUPPORTED_DTYPES:
        raise TypeError(f"dtype must be {dtype_names(SUPPORTED_DTYPES)}, got {target}")
    if img.dtype == target:
        return img.copy()
    src_max = float(dtype_max(img.dtype))
    dst_max = float(dtype_max(target))
    if is_integer(img.dtype) and is_integer(target):
        if dst_max > src_max:
            return img.astype(target) * target.type(dst_max // src_max)
        return saturate(img / (src_max / dst_max), target)
    if is_integer(img.dtype):
        return (img / src_max).astype(target)
    if is_integer(target):
        return saturate(np.clip(img, 0.0, 1.0) * dst_max, target)
    return img.astype(target)
