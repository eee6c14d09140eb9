"""RGB <-> Y'CbCr (BT.601, BT.709, BT.2020; full or studio range)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.docs import fill_docs
from cvref._core.dtypes import dtype_max, is_integer
from cvref._core.validate import check_choice
from cvref.color._common import BAND_PIXELS, colour_image, pixel_bands, unit_scale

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


def _setup(image: ArrayLike, standard: str, full_range: bool, channel_order: str) -> tuple:
    """The checked image and the constants of both directions' kernels.

    In order: the image, its `unit_scale`, (Kr, Kg, Kb), the `_levels`, the memory
    channels of R and B, the integer maximum (None for floats), the chroma divisors
    ``2 (1 - Kb)`` and ``2 (1 - Kr)`` as a (2, 1) column, the spans of (Y', Cb, Cr)
    as a (3, 1) column, and four float64 planes of one band, reused by every band.
    """
    img = colour_image(image, channels=(3,))
    kr, kg, kb = _coefficients(standard)
    y0, ys, c0, cs = _levels(img.dtype, full_range)
    check_choice(channel_order, "channel_order", ("rgb", "bgr"))
    channels = (0, 2) if channel_order == "rgb" else (2, 0)
    top = float(dtype_max(img.dtype)) if is_integer(img.dtype) else None
    # Pb = (B - Y') / (2 (1 - Kb)), Pr = (R - Y') / (2 (1 - Kr)), in one call
    halves = np.array([[2 * (1 - kb)], [2 * (1 - kr)]])
    spans = np.array([[ys], [cs], [cs]])
    work = np.empty((4, max(1, min(BAND_PIXELS, img.size // 3))))
    scale = unit_scale(img.dtype)
    return img, scale, (kr, kg, kb), (y0, ys, c0, cs), channels, top, halves, spans, work


# The kernels below work on contiguous float64 planes of a band and combine the two
# chroma planes in single (2, n) calls (a length-3 channel axis is slow in NumPy).
# They keep every rounding of the plain formulas: the only operations left out are
# exact identities (x * 1.0, x / 1.0, x - 0.0), and for integer results also x + 0.0
# (it only turns -0.0 into +0.0, which rounds to the same integer). Checked bit for bit
# against the per-plane formulas on all 2^24 uint8 triples, random uint16, and float32 /
# float64 with out-of-range values, NaN and infinities, for every standard, range and order.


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
    img, scale, (kr, kg, kb), (y0, ys, c0, cs), (jr, jb), top, halves, spans, work = _setup(
        image, standard, full_range, channel_order
    )

    def kernel(block: NDArray, out: NDArray) -> None:
        planes = work[:, : block.shape[0]]
        y, b, r, g = planes
        chroma = planes[1:3]
        np.copyto(b, block[:, jb])
        np.copyto(r, block[:, jr])
        np.copyto(g, block[:, 1])
        if top is not None:
            np.divide(planes[1:], scale, planes[1:])
        np.multiply(r, kr, y)  # Y' = (Kr R + Kg G) + Kb B
        np.multiply(g, kg, g)
        np.add(y, g, y)
        np.multiply(b, kb, g)
        np.add(y, g, y)
        np.subtract(chroma, y, chroma)
        np.divide(chroma, halves, chroma)
        if top is None:
            if ys != 1.0 or cs != 1.0:
                np.multiply(planes[:3], spans, planes[:3])
            np.add(y, y0, out[:, 0])  # cast to the output dtype on the way
            np.add(b, c0, out[:, 1])
            np.add(r, c0, out[:, 2])
            return
        np.multiply(planes[:3], spans, planes[:3])
        if y0 != 0.0:
            np.add(y, y0, y)
        np.add(chroma, c0, chroma)
        np.rint(planes[:3], planes[:3])
        # Y' needs no clipping: Kr R + Kg G + Kb B of values in [0, 1] stays within a few
        # ulp of [0, 1], and so y0 + ys Y' of [0, max]. The chroma reaches max + 1/2.
        np.clip(chroma, 0.0, top, chroma)
        out[:, 0] = y
        out[:, 1] = b
        out[:, 2] = r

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
    img, scale, (kr, kg, kb), (y0, ys, c0, cs), (jr, jb), top, halves, spans, work = _setup(
        image, standard, full_range, channel_order
    )

    def kernel(block: NDArray, out: NDArray) -> None:
        planes = work[:, : block.shape[0]]
        y, b, r, g = planes  # b and r hold Pb and Pr first
        chroma = planes[1:3]
        for i in range(3):
            np.copyto(planes[i], block[:, i])
        if y0 != 0.0:
            np.subtract(y, y0, y)
        np.subtract(chroma, c0, chroma)
        if ys != 1.0 or cs != 1.0:
            np.divide(planes[:3], spans, planes[:3])
        np.multiply(chroma, halves, chroma)  # B = 2 (1 - Kb) Pb + Y', R likewise
        np.add(chroma, y, chroma)
        np.multiply(r, kr, g)  # G = (Y' - Kr R - Kb B) / Kg
        np.subtract(y, g, g)
        np.multiply(b, kb, y)
        np.subtract(g, y, g)
        np.divide(g, kg, g)
        rgb = planes[1:]
        if top is not None:
            np.multiply(rgb, scale, rgb)
            np.rint(rgb, rgb)
            np.clip(rgb, 0.0, top, rgb)
        out[:, jr] = r
        out[:, 1] = g
        out[:, jb] = b

    return pixel_bands(img, kernel, img.dtype)


fill_docs({"params": _PARAMS}, rgb_to_ycbcr, ycbcr_to_rgb)
