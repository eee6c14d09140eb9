"""RGB <-> CMY and CMY <-> CMYK (subtractive primaries, naive black extraction)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import dtype_max
from cvref.color._common import colour_image, to_dtype, unit_scale

__all__ = ["cmy_to_cmyk", "cmy_to_rgb", "cmyk_to_cmy", "rgb_to_cmy"]


def _fractions(image: ArrayLike, channels: int) -> tuple[NDArray, float, NDArray]:
    """The checked image, its white level and its values as float64 fractions of white."""
    img = colour_image(image, channels=(channels,))
    scale = unit_scale(img.dtype)
    return img, scale, img.astype(np.float64) / scale


def rgb_to_cmy(image: ArrayLike) -> NDArray:
    """Cyan, magenta, yellow: ``(C, M, Y) = max - (R, G, B)``.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        RGB image.

    Returns
    -------
    (..., 3) ndarray, dtype of `image` (exact; its own inverse)

    Examples
    --------
    >>> rgb_to_cmy(np.array([[[255, 128, 0]]], np.uint8))
    array([[[  0, 127, 255]]], dtype=uint8)
    """
    img = colour_image(image, channels=(3,))
    return np.subtract(img.dtype.type(dtype_max(img.dtype)), img, dtype=img.dtype)


def cmy_to_rgb(image: ArrayLike) -> NDArray:
    """RGB from CMY: ``(R, G, B) = max - (C, M, Y)``.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        CMY image.

    Returns
    -------
    (..., 3) ndarray, dtype of `image`

    Examples
    --------
    >>> cmy_to_rgb(np.array([[[0, 127, 255]]], np.uint8))
    array([[[255, 128,   0]]], dtype=uint8)
    """
    return rgb_to_cmy(image)


def cmy_to_cmyk(image: ArrayLike) -> NDArray:
    """Extract black: ``K = min(C, M, Y)``, ``X' = (X - K) / (1 - K)`` (0 where K = 1).

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        CMY image (fractions of the dtype's white).

    Returns
    -------
    (..., 4) ndarray, dtype of `image`
        (C', M', Y', K); integers rounded half to even.

    Notes
    -----
    The textbook (and colour-science ``CMY_to_CMYK``) black extraction, with full
    under-colour removal; no ink limits or grey-component replacement.

    Examples
    --------
    >>> cmy_to_cmyk(np.array([[[0.2, 0.5, 0.6]]])).round(6).tolist()
    [[[0.0, 0.375, 0.5, 0.2]]]
    """
    img, scale, cmy = _fractions(image, 3)
    k = np.min(cmy, axis=-1, keepdims=True)
    rest = np.divide(cmy - k, 1 - k, out=np.zeros_like(cmy), where=k < 1)
    return to_dtype(np.concatenate([rest, k], axis=-1) * scale, img.dtype)


def cmyk_to_cmy(image: ArrayLike) -> NDArray:
    """Put black back: ``X = X' (1 - K) + K``.

    Parameters
    ----------
    image : (..., 4) ndarray of uint8, uint16, float32 or float64
        (C', M', Y', K).

    Returns
    -------
    (..., 3) ndarray, dtype of `image`

    Examples
    --------
    >>> cmyk_to_cmy(np.array([[[0.0, 0.375, 0.5, 0.2]]])).round(6).tolist()
    [[[0.2, 0.5, 0.6]]]
    """
    img, scale, x = _fractions(image, 4)
    k = x[..., 3:]
    return to_dtype((x[..., :3] * (1 - k) + k) * scale, img.dtype)
