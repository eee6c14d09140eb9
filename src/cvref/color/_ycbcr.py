"""RGB <-> Y'CbCr (BT.601, BT.709, BT.2020; full or studio range)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import is_integer
from cvref._core.validate import check_choice
from cvref.color._common import colour_image, pixel_bands, store, unit_scale

__all__ = ["YCBCR_STANDARDS", "rgb_to_ycbcr", "ycbcr_to_rgb"]

#: (Kr, Kb) of each standard; Kg = 1 - Kr - Kb.
YCBCR_STANDARDS: dict[str, tuple[float, float]] = {
    "bt601": (0.299, 0.114),
    "bt709": (0.2126, 0.0722),
    "bt2020": (0.2627, 0.0593),
}

_PARAMS = """
    standard : {"bt601", "bt709", "bt2020"}, optional
        The luma coefficients (Kr, Kb): (0.299, 0.114), (0.2126, 0.0722) or
        (0.2627, 0.0593).
    full_range : bool, optional
        True (default): Y' spans [0, max] and the chroma is centred on
        ``(max + 1) / 2`` (128 for uint8; 0.5 for floats). False: studio ("legal")
        range, Y' in 16..235 and chroma in 16..240 for 8 bits, scaled by
        ``2**(n - 8)`` for n-bit integers and divided by 255 for floats.
    channel_order : {"rgb", "bgr"}, optional
        Memory order of the RGB channels.
"""


def _coefficients(standard: str) -> tuple[float, float, float]:
    kr, kb = YCBCR_STANDARDS[check_choice(standard, "standard", YCBCR_STANDARDS)]
    return kr, 1.0 - kr - kb, kb


def _levels(dtype: np.dtype, full_range: bool) -> tuple[float, float, float, float]:
    """(y_offset, y_span, c_offset, c_span) in the dtype's units."""
    top = unit_scale(dtype)
    if full_range:
        return 0.0, top, (top + 1) / 2 if is_integer(dtype) else 0.5, top
    unit = 2.0 ** (8 * dtype.itemsize - 8) if is_integer(dtype) else 1 / 255
    return 16 * unit, 219 * unit, 128 * unit, 224 * unit


def rgb_to_ycbcr(
    image: ArrayLike,
    *,
    standard: str = "bt601",
    full_range: bool = True,
    channel_order: str = "rgb",
) -> NDArray:
    """Y'CbCr from gamma-encoded R'G'B'.

    ``Y' = Kr R + Kg G + Kb B``, ``Pb = (B - Y') / (2 (1 - Kb))``,
    ``Pr = (R - Y') / (2 (1 - Kr))`` on [0, 1] values, then offset and scaled to the
    output range.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        R'G'B' image.%(params)s
    Returns
    -------
    (..., 3) ndarray, dtype of `image`
        Channels in the order (Y', Cb, Cr); integers rounded half to even and
        saturated.

    Notes
    -----
    OpenCV's ``COLOR_RGB2YCrCb`` is BT.601 full range with the chroma scales
    rounded to 0.713 and 0.564, 14-bit fixed point and the order (Y, Cr, Cb)
    (`cvref.compat.opencv.cvtColor`, conformance entry ``rgb_to_ycbcr/opencv``).
    scikit-image's ``rgb2ycbcr`` is BT.601 studio range with rounded coefficients,
    as float on the 0..255 scale.

    References
    ----------
    .. [1] ITU-R BT.601-7 (2011); ITU-R BT.709-6 (2015); ITU-R BT.2020-2 (2015).

    Examples
    --------
    >>> rgb_to_ycbcr(np.array([[[255, 0, 0]]], np.uint8))
    array([[[ 76,  85, 255]]], dtype=uint8)
    """
    img = colour_image(image, channels=(3,))
    kr, kg, kb = _coefficients(standard)
    scale = unit_scale(img.dtype)
    y0, ys, c0, cs = _levels(img.dtype, full_range)
    check_choice(channel_order, "channel_order", ("rgb", "bgr"))

    order = (0, 1, 2) if channel_order == "rgb" else (2, 1, 0)

    def kernel(block: NDArray, out: NDArray) -> None:
        r, g, b = (np.divide(block[:, j], scale, dtype=np.float64) for j in order)
        y = kr * r
        g *= kg
        y += g
        np.multiply(b, kb, out=g)
        y += g
        b -= y  # Pb = (B - Y') / (2 (1 - Kb)), Pr likewise
        b /= 2 * (1 - kb)
        r -= y
        r /= 2 * (1 - kr)
        for i, (plane, offset, span) in enumerate(((y, y0, ys), (b, c0, cs), (r, c0, cs))):
            plane *= span
            plane += offset
            store(out, i, plane)

    return pixel_bands(img, kernel, img.dtype)


def ycbcr_to_rgb(
    image: ArrayLike,
    *,
    standard: str = "bt601",
    full_range: bool = True,
    channel_order: str = "rgb",
) -> NDArray:
    """R'G'B' from Y'CbCr, the exact inverse of `rgb_to_ycbcr`.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        Y'CbCr image, channels (Y', Cb, Cr).%(params)s
    Returns
    -------
    (..., 3) ndarray, dtype of `image`
        Integers rounded half to even and saturated; floats not clipped.

    Examples
    --------
    >>> ycbcr_to_rgb(np.array([[[76, 85, 255]]], np.uint8))
    array([[[254,   0,   0]]], dtype=uint8)
    """
    img = colour_image(image, channels=(3,))
    kr, kg, kb = _coefficients(standard)
    y0, ys, c0, cs = _levels(img.dtype, full_range)
    scale = unit_scale(img.dtype)
    check_choice(channel_order, "channel_order", ("rgb", "bgr"))

    def kernel(block: NDArray, out: NDArray) -> None:
        y, pb, pr = (block[:, i].astype(np.float64) for i in range(3))
        y -= y0
        y /= ys
        pb -= c0
        pb /= cs
        pr -= c0
        pr /= cs
        r = 2 * (1 - kr) * pr
        r += y
        b = 2 * (1 - kb) * pb
        b += y
        g = kr * r  # G = (Y' - Kr R - Kb B) / Kg
        np.subtract(y, g, out=g)
        pb = kb * b
        g -= pb
        g /= kg
        for i, plane in enumerate((r, g, b) if channel_order == "rgb" else (b, g, r)):
            plane *= scale
            store(out, i, plane)

    return pixel_bands(img, kernel, img.dtype)


for _f in (rgb_to_ycbcr, ycbcr_to_rgb):
    _f.__doc__ = _f.__doc__ % {"params": _PARAMS}  # type: ignore[operator]
