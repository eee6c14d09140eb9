"""RGB <-> HSV and RGB <-> HLS (hexcone models), hue units explicit."""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import is_integer
from cvref._core.validate import check_choice, check_real
from cvref.color._common import colour_image, map_pixels, pixel_bands, unit_scale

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
    """Hue in degrees [0, 360); 0 for gray pixels. Ties: red first, then green.

    The sector is chosen by multiplying with 0/1 masks (masked copies run at a few ns
    an element on random masks); for finite values that picks the candidate exactly.
    Blocks where that meets a non-finite value take masked selection instead.
    """
    grey = (delta <= 0).astype(np.float64)
    safe = delta + grey
    blue = r - g
    blue /= safe
    blue += 4
    green = b - r
    green /= safe
    green += 2
    red = g - b
    red /= safe
    red += 6.0 * (red < 0)  # red % 6 for red in [-1, 1]
    at_red = vmax == r
    at_green = ((vmax == g) & ~at_red).astype(np.float64)
    at_red = at_red.astype(np.float64)
    h = red * at_red
    h += green * at_green
    h += blue * (1 - at_red - at_green)
    h *= 60.0
    h *= 1 - grey
    if np.isfinite(h).all():
        return h
    return _hue_masked(r, g, b, vmax, delta)


def _hue_masked(r: NDArray, g: NDArray, b: NDArray, vmax: NDArray, delta: NDArray) -> NDArray:
    """`_hue` by masked selection: the reference form, also right for NaN and infinity."""
    chroma = delta > 0
    safe = np.where(chroma, delta, 1.0)
    h = np.where(
        vmax == r, ((g - b) / safe) % 6, np.where(vmax == g, (b - r) / safe + 2, (r - g) / safe + 4)
    )
    return np.where(chroma, 60.0 * h, 0.0)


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
        (H, S, V): H in [0, hue_scale), S and V in [0, max]; integer outputs are
        the exact values rounded half to even (a hue rounding up to a full turn
        wraps to 0), computed through exact tables for uint8.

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
    return _forward(img, _scale(img, hue_scale), channel_order, hls=False)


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
    return _forward(img, _scale(img, hue_scale), channel_order, hls=True)


def _forward(img: NDArray, scale: float, channel_order: str, hls: bool) -> NDArray:
    """RGB -> (H, S, V) or (H, L, S), band by band of pixels."""
    check_choice(channel_order, "channel_order", ("rgb", "bgr"))
    order = (0, 1, 2) if channel_order == "rgb" else (2, 1, 0)
    if img.dtype == np.uint8 and float(scale).is_integer():
        return pixel_bands(img, _tables_kernel(order, int(scale), hls), img.dtype)
    if is_integer(img.dtype) and float(scale).is_integer():
        # integers: the exact values rounded half to even. Every quotient below is of
        # two integers held exactly (float32 for 8 bits, float64 for 16), so a
        # correctly rounded division lands exactly on the ties and nowhere near them.
        ct = np.float32 if img.dtype == np.uint8 else np.float64

        def kernel(block: NDArray, out: NDArray) -> None:
            planes = [block[:, j].astype(ct) for j in order]
            _exact(planes, out, ct(unit_scale(img.dtype)), ct(scale), hls)

        return pixel_bands(img, kernel, img.dtype)
    top = unit_scale(img.dtype)

    def convert(block: NDArray, out: NDArray) -> None:
        if top == 1:
            r, g, b = (block[:, j].astype(np.float64) for j in order)
        else:
            r, g, b = (np.divide(block[:, j], top, dtype=np.float64) for j in order)
        vmax = np.maximum(r, g)
        np.maximum(vmax, b, out=vmax)
        vmin = np.minimum(r, g)
        np.minimum(vmin, b, out=vmin)
        delta = vmax - vmin
        if hls:
            total = vmax + vmin
            light = total / 2
            lower = (light < 0.5).astype(np.float64)
            denom = 2 - vmax
            denom -= vmin
            denom *= 1 - lower
            denom += total * lower
            if not np.isfinite(denom).all():
                denom = np.where(light < 0.5, total, 2 - vmax - vmin)
            chroma = (delta > 0) & (denom > 0)
            x, y = light, np.divide(delta, denom, out=np.zeros_like(delta), where=chroma)
        else:
            x, y = np.divide(delta, vmax, out=np.zeros_like(vmax), where=vmax > 0), vmax
        h = _hue(r, g, b, vmax, delta)
        if is_integer(img.dtype):
            out[:] = _store(h, x, y, img, scale)
            return
        h /= 360.0
        h *= scale
        out[:, 0], out[:, 1], out[:, 2] = h, x, y

    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):  # NaN, inf pass
        return pixel_bands(img, convert, img.dtype)


def _rhe(p: NDArray[np.int64], q: NDArray[np.int64]) -> NDArray[np.int64]:
    """p / q rounded half to even, in integers (q > 0)."""
    quot, rem = np.divmod(p, q)
    up = (2 * rem > q) | ((2 * rem == q) & (quot % 2 == 1))
    return quot + up


@cache
def _hue_table(scale: int) -> NDArray[np.uint8]:
    """Exact 8-bit hue by (maximal channel, numerator + 255, delta): index
    ``((511 k + num + 255) << 8) | d`` with num = G - B, B - R, R - G for k = 0, 1, 2."""
    k, num, d = np.meshgrid(np.arange(3), np.arange(-255, 256), np.arange(256), indexing="ij")
    turn = num + 2 * k * d + np.where((k == 0) & (num < 0), 6 * d, 0)
    hue = _rhe(scale * turn, np.maximum(6 * d, 1))
    hue[(d == 0) | (hue >= scale)] = 0
    return np.clip(hue, 0, 255).astype(np.uint8).ravel()


@cache
def _saturation_table(hls: bool) -> NDArray[np.uint8]:
    """Exact 8-bit saturation: by ``(V << 8) | d`` (HSV) or ``(max + min) << 8 | d`` (HLS)."""
    key, d = np.meshgrid(np.arange(511 if hls else 256), np.arange(256), indexing="ij")
    den = np.where(key < 255, key, 510 - key) if hls else key
    s = np.where((d > 0) & (den > 0), _rhe(255 * d, np.maximum(den, 1)), 0)
    return np.clip(s, 0, 255).astype(np.uint8).ravel()


@cache
def _lightness_table() -> NDArray[np.uint8]:
    """Exact 8-bit lightness (max + min) / 2 by max + min."""
    total = np.arange(511)
    return _rhe(total, np.full_like(total, 2)).astype(np.uint8)


def _tables_kernel(order: tuple[int, int, int], scale: int, hls: bool) -> Callable:
    """8-bit HSV/HLS through exact tables: a few byte operations and gathers a pixel."""
    hue_table, sat_table = _hue_table(scale), _saturation_table(hls)

    def kernel(block: NDArray, out: NDArray) -> None:
        r, g, b = (block[:, j] for j in order)
        vmax = np.maximum(r, g)
        np.maximum(vmax, b, out=vmax)
        vmin = np.minimum(r, g)
        np.minimum(vmin, b, out=vmin)
        d = vmax - vmin
        # the row of the maximal channel, chosen by 0/1 multiples (exact in integers;
        # masked copies cost a few ns an element on random masks)
        i16 = np.int16
        num = np.subtract(r, g, dtype=i16)
        num += 2 * 511 + 255
        other = np.subtract(b, r, dtype=i16)
        other += 511 + 255
        other -= num
        other *= vmax == g
        num += other
        np.subtract(g, b, out=other, dtype=i16)
        other += 255
        other -= num
        other *= vmax == r
        num += other
        index = num.astype(np.int32)
        index <<= 8
        index |= d
        out[:, 0] = hue_table.take(index)
        key = vmax.astype(np.int32)
        if hls:
            key += vmin
            out[:, 1] = _lightness_table().take(key)
        key <<= 8
        key |= d
        out[:, 2 if hls else 1] = sat_table.take(key)
        if not hls:
            out[:, 2] = vmax

    return kernel


def _exact(planes: list[NDArray], out: NDArray, top: np.floating, scale: np.floating, hls: bool):
    """HSV/HLS of integer-valued planes, each result the exact value rounded."""
    r, g, b = planes
    vmax = np.maximum(np.maximum(r, g), b)
    vmin = np.minimum(np.minimum(r, g), b)
    d = vmax - vmin
    chroma = d > 0
    # hue = scale (num + offset d) / (6 d) for the maximal channel, red first
    num = r - g
    num += 4 * d
    np.copyto(num, b - r + 2 * d, where=vmax == g)
    red = g - b
    red += np.where(g < b, 6 * d, 0).astype(red.dtype)
    np.copyto(num, red, where=vmax == r)
    num *= scale
    hue = np.divide(num, 6 * d, out=np.zeros_like(num), where=chroma)
    np.rint(hue, out=hue)
    hue[hue >= scale] = 0  # a hue rounding up to a full turn is 0
    out[:, 0] = hue
    if hls:
        total = vmax + vmin
        denom = np.where(total < top, total, 2 * top - total).astype(total.dtype)
        d *= top
        s = np.divide(d, denom, out=np.zeros_like(d), where=chroma & (denom > 0))
        total *= 0.5
        out[:, 1] = np.rint(total, out=total)
        out[:, 2] = np.rint(s, out=s)
    else:
        d *= top
        s = np.divide(d, vmax, out=np.zeros_like(d), where=vmax > 0)
        out[:, 1] = np.rint(s, out=s)
        out[:, 2] = vmax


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

    return map_pixels(img, convert, img.dtype)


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

    return map_pixels(img, convert, img.dtype)


for _f in (rgb_to_hsv, rgb_to_hls, hsv_to_rgb, hls_to_rgb):
    _f.__doc__ = _f.__doc__ % {"params": _PARAMS}  # type: ignore[operator]
