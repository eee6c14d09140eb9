"""RGB <-> HSV and RGB <-> HLS (hexcone models), hue units explicit."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.bands import map_rows
from cvref._core.dtypes import is_integer
from cvref._core.validate import check_real
from cvref.color._common import colour_image, rgb_planes, unit_scale

__all__ = ["hls_to_rgb", "hsv_to_rgb", "rgb_to_hls", "rgb_to_hsv"]

_PARAMS = """
    hue_scale : float, optional
        The hue value of a full turn: 360 (degrees; the default for floats and
        uint16), 180 (OpenCV's 8-bit HSV, the default for uint8), 256 (OpenCV's
        ``_FULL`` codes) or 1 (fractions of a turn, scikit-image and MATLAB).
    channel_order : {"rgb", "bgr"}, optional
        Memory order of the RGB channels.
"""


def _scale(img: NDArray, hue_scale: float | None) -> float:
    if hue_scale is None:
        return 180.0 if img.dtype == np.uint8 else 360.0
    s = check_real(hue_scale, "hue_scale", positive=True)
    if is_integer(img.dtype) and s > unit_scale(img.dtype) + 1:
        raise ValueError(f"hue_scale {s:g} does not fit a {img.dtype} image; use a float image")
    return s


def _hue(r: NDArray, g: NDArray, b: NDArray, vmax: NDArray, delta: NDArray) -> NDArray:
    """Hue in degrees [0, 360); 0 for gray pixels. Ties: red first, then green."""
    safe = np.where(delta > 0, delta, 1.0)
    h = np.where(
        vmax == r, ((g - b) / safe) % 6, np.where(vmax == g, (b - r) / safe + 2, (r - g) / safe + 4)
    )
    return np.where(delta > 0, 60.0 * h, 0.0)


def _store(h: NDArray, x: NDArray, y: NDArray, img: NDArray, hue_scale: float) -> NDArray:
    top = unit_scale(img.dtype)
    hue = h / 360.0 * hue_scale
    if is_integer(img.dtype):
        hue = np.rint(hue) % hue_scale
        out = np.stack([hue, np.rint(x * top), np.rint(y * top)], axis=-1)
        return np.clip(out, 0, top).astype(img.dtype)
    return np.stack([hue, x, y], axis=-1).astype(img.dtype)


def rgb_to_hsv(
    image: ArrayLike, *, hue_scale: float | None = None, channel_order: str = "rgb"
) -> NDArray:
    """Hue, saturation, value: ``V = max``, ``S = (max - min) / max``, hue from the hexcone.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        RGB image (floats nominally in [0, 1]).%(params)s
    Returns
    -------
    (..., 3) ndarray, dtype of `image`
        (H, S, V): H in [0, hue_scale), S and V in [0, max]; integers rounded half
        to even (a hue rounding up to a full turn wraps to 0).

    Notes
    -----
    Gray pixels get H = 0 and S = 0; black gets S = 0. Where two channels tie for
    the maximum, red wins over green and green over blue (OpenCV's order; the
    hue is the same either way). OpenCV's 8-bit path divides with fixed-point
    tables (`cvref.compat.opencv.cvtColor`); its float path adds FLT_EPSILON to
    the denominator of S, so S never reaches 1 there.

    Examples
    --------
    >>> rgb_to_hsv(np.array([[[255, 0, 0], [0, 0, 255]]], np.uint8))
    array([[[  0, 255, 255],
            [120, 255, 255]]], dtype=uint8)
    """
    img = colour_image(image, channels=(3,))
    scale = _scale(img, hue_scale)
    top = unit_scale(img.dtype)

    def convert(block: NDArray) -> NDArray:
        r, g, b = (p / top for p in rgb_planes(block, channel_order))
        vmax = np.maximum(np.maximum(r, g), b)
        delta = vmax - np.minimum(np.minimum(r, g), b)
        s = np.divide(delta, vmax, out=np.zeros_like(vmax), where=vmax > 0)
        return _store(_hue(r, g, b, vmax, delta), s, vmax, img, scale)

    return _banded(img, convert)


def rgb_to_hls(
    image: ArrayLike, *, hue_scale: float | None = None, channel_order: str = "rgb"
) -> NDArray:
    """Hue, lightness, saturation: ``L = (max + min) / 2``, ``S = (max - min) / (1 - |2L - 1|)``.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        RGB image.%(params)s
    Returns
    -------
    (..., 3) ndarray, dtype of `image`
        (H, L, S), OpenCV's channel order; S = 0 for gray, black and white.

    Examples
    --------
    >>> rgb_to_hls(np.array([[[255, 0, 0]]], np.uint8))
    array([[[  0, 128, 255]]], dtype=uint8)
    """
    img = colour_image(image, channels=(3,))
    scale = _scale(img, hue_scale)
    top = unit_scale(img.dtype)

    def convert(block: NDArray) -> NDArray:
        r, g, b = (p / top for p in rgb_planes(block, channel_order))
        vmax = np.maximum(np.maximum(r, g), b)
        vmin = np.minimum(np.minimum(r, g), b)
        delta = vmax - vmin
        light = (vmax + vmin) / 2
        denom = np.where(light < 0.5, vmax + vmin, 2 - vmax - vmin)
        s = np.divide(delta, denom, out=np.zeros_like(delta), where=(delta > 0) & (denom > 0))
        return _store(_hue(r, g, b, vmax, delta), light, s, img, scale)

    return _banded(img, convert)


def _banded(img: NDArray, convert: object) -> NDArray:
    """`convert` applied to row bands of `img` (any leading shape; channels last)."""
    if img.ndim < 3:
        return convert(img)  # type: ignore[operator]
    rows = img.reshape(-1, img.shape[-2], 3)
    return map_rows(rows, convert, img.dtype, raw=True).reshape(img.shape)  # type: ignore[arg-type]


def _unpack(img: NDArray, hue_scale: float, dtype: np.dtype) -> tuple[NDArray, NDArray, NDArray]:
    top = unit_scale(dtype)
    x = img.astype(np.float64)
    return (x[..., 0] / hue_scale * 6.0) % 6.0, x[..., 1] / top, x[..., 2] / top


def _emit(r: NDArray, g: NDArray, b: NDArray, img: NDArray, channel_order: str) -> NDArray:
    top = unit_scale(img.dtype)
    planes = (r, g, b) if channel_order == "rgb" else (b, g, r)
    out = np.stack(planes, axis=-1) * top
    if is_integer(img.dtype):
        return np.clip(np.rint(out), 0, top).astype(img.dtype)
    return out.astype(img.dtype)


def _sector(h6: NDArray, c: NDArray, m: NDArray) -> tuple[NDArray, NDArray, NDArray]:
    """RGB from hue sector position h6 in [0, 6), chroma c and offset m."""
    x = c * (1 - np.abs(h6 % 2 - 1))
    k = np.floor(h6).astype(np.int64) % 6
    zero = np.zeros_like(c)
    r = np.choose(k, [c, x, zero, zero, x, c])
    g = np.choose(k, [x, c, c, x, zero, zero])
    b = np.choose(k, [zero, zero, x, c, c, x])
    return r + m, g + m, b + m


def hsv_to_rgb(
    image: ArrayLike, *, hue_scale: float | None = None, channel_order: str = "rgb"
) -> NDArray:
    """RGB from (H, S, V), the inverse of `rgb_to_hsv`.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        (H, S, V).%(params)s
    Returns
    -------
    (..., 3) ndarray, dtype of `image`

    Examples
    --------
    >>> hsv_to_rgb(np.array([[[120, 255, 255]]], np.uint8))
    array([[[  0,   0, 255]]], dtype=uint8)
    """
    img = colour_image(image, channels=(3,))
    scale = _scale(img, hue_scale)

    def convert(block: NDArray) -> NDArray:
        h6, s, v = _unpack(block, scale, img.dtype)
        c = v * s
        return _emit(*_sector(h6, c, v - c), img, channel_order)

    return _banded(img, convert)


def hls_to_rgb(
    image: ArrayLike, *, hue_scale: float | None = None, channel_order: str = "rgb"
) -> NDArray:
    """RGB from (H, L, S), the inverse of `rgb_to_hls`.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        (H, L, S).%(params)s
    Returns
    -------
    (..., 3) ndarray, dtype of `image`

    Examples
    --------
    >>> hls_to_rgb(np.array([[[0, 128, 255]]], np.uint8))
    array([[[255,   1,   1]]], dtype=uint8)
    """
    img = colour_image(image, channels=(3,))
    scale = _scale(img, hue_scale)

    def convert(block: NDArray) -> NDArray:
        h6, light, s = _unpack(block, scale, img.dtype)
        c = (1 - np.abs(2 * light - 1)) * s
        return _emit(*_sector(h6, c, light - c / 2), img, channel_order)

    return _banded(img, convert)


for _f in (rgb_to_hsv, rgb_to_hls, hsv_to_rgb, hls_to_rgb):
    _f.__doc__ = _f.__doc__ % {"params": _PARAMS}  # type: ignore[operator]
