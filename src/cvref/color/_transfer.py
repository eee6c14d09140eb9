"""The sRGB transfer functions (IEC 61966-2-1)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref.color._common import float_type

__all__ = ["linear_to_srgb", "srgb_to_linear"]


def srgb_to_linear(values: ArrayLike) -> NDArray[np.floating]:
    """Decode sRGB values to linear light (the EOTF of IEC 61966-2-1).

    ``L = V / 12.92`` for ``V <= 0.04045``, else ``((V + 0.055) / 1.055) ** 2.4``.

    Parameters
    ----------
    values : ndarray of float32 or float64 (or any real array)
        Encoded values, nominally in [0, 1]. Integers are taken as numbers; convert
        them with `cvref.intensity.convert_dtype` first.

    Returns
    -------
    ndarray of float64 (float32 for float32 input)
        Values below the threshold (including negative ones) use the linear segment.

    Notes
    -----
    colour-science puts the threshold at 0.040449936 (= 0.0031308 * 12.92), which
    differs only for inputs in (0.0404499, 0.04045]; scikit-image and OpenCV use 0.04045.

    References
    ----------
    .. [1] IEC 61966-2-1:1999, Multimedia systems and equipment - Colour measurement
       and management - Part 2-1: Default RGB colour space - sRGB.

    Examples
    --------
    >>> round(float(srgb_to_linear(0.5)), 6)
    0.214041
    """
    v = np.asarray(values)
    ft = float_type(v.dtype)
    x = v.astype(np.float64)
    with np.errstate(invalid="ignore"):
        out = np.where(x <= 0.04045, x / 12.92, ((np.maximum(x, 0.04045) + 0.055) / 1.055) ** 2.4)
    return out.astype(ft)


def linear_to_srgb(values: ArrayLike) -> NDArray[np.floating]:
    """Encode linear light as sRGB (the inverse EOTF of IEC 61966-2-1).

    ``V = 12.92 L`` for ``L <= 0.0031308``, else ``1.055 L ** (1 / 2.4) - 0.055``.

    Parameters
    ----------
    values : ndarray of float32 or float64 (or any real array)
        Linear values, nominally in [0, 1].

    Returns
    -------
    ndarray of float64 (float32 for float32 input)

    Examples
    --------
    >>> round(float(linear_to_srgb(0.214041)), 6)
    0.5
    """
    v = np.asarray(values)
    ft = float_type(v.dtype)
    x = v.astype(np.float64)
    out = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.maximum(x, 0.0031308) ** (1 / 2.4) - 0.055)
    return out.astype(ft)
