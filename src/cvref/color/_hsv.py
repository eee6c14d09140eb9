"""RGB <-> HSV and RGB <-> HLS (hexcone models), hue units explicit."""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.docs import fill_docs
from cvref._core.dtypes import is_integer
from cvref._core.validate import check_choice, check_real
from cvref.color._common import BAND_PIXELS, colour_image, pixel_bands, unit_scale

__all__ = ["hls_to_rgb", "hsv_to_rgb", "rgb_to_hls", "rgb_to_hsv"]

_PARAMS = """
    hue_scale : float, optional
        The hue value of a full turn: 360 (degrees; the default for floats and
        uint16), 180 (OpenCV's 8-bit HSV, the default for uint8), 256 (OpenCV's
        ``_FULL`` codes) or 1 (fractions of a turn, scikit-image and MATLAB).
    channel_order : {"rgb", "bgr"}, optional
        Memory order of the RGB channels.
"""


def _checked(
    image: ArrayLike, hue_scale: float | None, channel_order: str
) -> tuple[NDArray, float, tuple[int, int, int]]:
    """The image, its hue scale and the memory channels of R, G and B, checked in that order."""
    img = colour_image(image, channels=(3,))
    scale = _scale(img, hue_scale)
    check_choice(channel_order, "channel_order", ("rgb", "bgr"))
    return img, scale, (0, 1, 2) if channel_order == "rgb" else (2, 1, 0)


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
    return _forward(image, hue_scale, channel_order, hls=False)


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
    return _forward(image, hue_scale, channel_order, hls=True)


def _forward(image: ArrayLike, hue_scale: float | None, channel_order: str, hls: bool) -> NDArray:
    """RGB -> (H, S, V) or (H, L, S), band by band of pixels.

    With a whole hue scale, uint8 goes through exact tables (`_tables_kernel`) and
    uint16 through `_exact`; floats go through `_float_kernel`, which gives the bits
    of `convert` in fewer passes. `convert` is the reference: it serves integers with
    a fractional hue scale and float bands with a non-finite value.
    """
    img, scale, order = _checked(image, hue_scale, channel_order)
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

    kernel = _float_kernel(order, scale, hls, convert) if top == 1 else convert
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):  # NaN, inf pass
        return pixel_bands(img, kernel, img.dtype)


@cache
def _columns(row: int = 0) -> NDArray[np.intp]:
    """The flat index of each band pixel in row `row` of a (k, BAND_PIXELS) stack."""
    return _frozen(np.arange(BAND_PIXELS) + row * BAND_PIXELS)


@cache
def _pixel_columns() -> NDArray[np.intp]:
    """0, 0, 0, 1, 1, 1, ...: the column of each value of a (BAND_PIXELS, 3) band."""
    return _frozen(np.repeat(np.arange(BAND_PIXELS), 3))


def _frozen(table: NDArray) -> NDArray:
    """`table`, read-only: the cached tables are shared by every call."""
    table.setflags(write=False)
    return table


#: ``t = q + _SECTOR_START[2 k + (q < 0)]`` for the quotient q of the maximal channel k
#: (red, green, blue): the hue in sixths of a turn, as `_hue` adds it.
_SECTOR_START = np.array([0.0, 6.0, 2.0, 2.0, 4.0, 4.0])
_TINY = float(np.nextafter(0.0, 1.0))


def _float_kernel(
    order: tuple[int, int, int], scale: float, hls: bool, reference: Callable
) -> Callable:
    """Float HSV/HLS by the float64 operations of `reference` (`_forward`'s band kernel).

    The hue numerator of the maximal channel is gathered from a stack of G - B,
    B - R and R - G and divided once (`_hue` divides all three and keeps one by 0/1
    products), and its sector start is gathered by (channel, sign); the HLS
    denominator is gathered likewise. Gathers are exact, so every value goes
    through the same roundings and the results are the same bits, in fewer passes.
    Work buffers are allocated once per image. Bands with a non-finite value, or
    whose chroma or lightness sum overflows, take `reference`.
    """
    stack = np.empty((4, BAND_PIXELS))  # R, G, B; then R, G - B, B - R, R - G
    pair = np.empty((2, BAND_PIXELS))  # HLS denominators: 2 - max - min, max + min
    vmax_b, vmin_b, delta_b, work_b = (np.empty(BAND_PIXELS) for _ in range(4))
    index_b = np.empty(BAND_PIXELS, np.intp)
    first_b, second_b, code_b = (np.empty(BAND_PIXELS, np.uint8) for _ in range(3))
    column, row_one = _columns(), _columns(1)

    def kernel(block: NDArray, out: NDArray) -> None:
        n = block.shape[0]
        r, g, b, spare = stack[:, :n]
        for plane, j in zip((r, g, b), order, strict=True):
            np.copyto(plane, block[:, j])
        vmax, vmin, delta, work = vmax_b[:n], vmin_b[:n], delta_b[:n], work_b[:n]
        index, code, first8, second8 = index_b[:n], code_b[:n], first_b[:n], second_b[:n]
        first, second = first8.view(bool), second8.view(bool)
        np.maximum(r, g, out=vmax)
        np.maximum(vmax, b, out=vmax)
        np.minimum(r, g, out=vmin)
        np.minimum(vmin, b, out=vmin)
        np.subtract(vmax, vmin, out=delta)
        finite = np.isfinite(delta.max())  # delta >= 0 unless NaN; max propagates NaN
        if hls and finite:
            upper, total = pair[:, :n]
            np.add(vmax, vmin, out=total)
            np.subtract(2, vmax, out=upper)
            upper -= vmin
            finite = np.isfinite(np.add.reduce(total) + np.add.reduce(upper))  # all terms
        if not finite:
            reference(block, out)
            return
        if hls:  # L = (max + min) / 2; S = delta / (L < 0.5 ? max + min : 2 - max - min)
            np.divide(total, 2, out=work)
            out[:, 1] = work
            np.less(work, 0.5, out=first)
            np.copyto(index, first)
            index *= BAND_PIXELS
            index += column[:n]
            pair.take(index, out=work, mode="clip")
            denominator, s_out = work, out[:, 2]
        else:  # V = max; S = delta / V
            out[:, 2] = vmax
            denominator, s_out = vmax, out[:, 1]
        if denominator.min() > 0:
            np.divide(delta, denominator, out=work)
            if hls:
                work += 0.0  # -0 / d -> 0
        else:  # S = 0 where the denominator is <= 0
            np.greater(denominator, 0, out=first)
            np.logical_not(first, out=second)
            np.maximum(denominator, second, out=work)  # the denominator, or 1
            np.divide(delta, work, out=work)
            work *= first
            work += 0.0  # -0 -> 0
        s_out[:] = work
        # the maximal channel, red first, then green: code 0, 1, 2
        np.not_equal(vmax, r, out=first)
        np.not_equal(vmax, g, out=second)
        second &= first
        np.add(first8, second8, out=code)
        np.subtract(r, g, out=spare)  # rows 1-3 now hold G - B, B - R, R - G
        np.subtract(g, b, out=g)
        np.subtract(b, r, out=b)
        np.copyto(index, code)
        index *= BAND_PIXELS
        index += row_one[:n]
        stack.take(index, out=work, mode="clip")
        np.maximum(delta, _TINY, out=vmin)  # delta, or a stand-in for 0 (grey: numerator 0)
        work /= vmin
        np.less(work, 0, out=first)
        code += code
        code += first8
        np.copyto(index, code)
        _SECTOR_START.take(index, out=vmin, mode="clip")
        work += vmin
        work *= 60.0
        work /= 360.0
        work *= scale
        out[:, 0] = work

    return kernel


def _rhe(p: NDArray[np.int64], q: NDArray[np.int64]) -> NDArray[np.int64]:
    """p / q rounded half to even, in integers (q > 0)."""
    quot, rem = np.divmod(p, q)
    up = (2 * rem > q) | ((2 * rem == q) & (quot % 2 == 1))
    return quot + up


#: Index of the 8-bit hue table: ``(R - G + 255) << 9 | (G - B + 255)``; the hue, the
#: chroma and how far the maximum lies above G are functions of the two differences.
_DIFF_SHIFT = 9
_DIFF_BIAS = (255 << _DIFF_SHIFT) + 255


@cache
def _difference_table(scale: int) -> NDArray[np.uint32]:
    """Exact 8-bit hue by ``(R - G, G - B)``, packed with the chroma and the maximum.

    Entry ``(R - G + 255) << 9 | (G - B + 255)`` holds ``hue | (max - G) << 8 | d << 16``
    with d = max - min; differences no colour has stay 0. The hue is
    ``scale (num + 2 k d) / (6 d)`` rounded half to even for the maximal channel k
    (red first, then green) and its numerator num = G - B, B - R or R - G (plus
    ``6 d`` for a negative red one); a hue rounding up to a full turn is 0.
    """
    rg, gb = np.meshgrid(np.arange(-255, 256), np.arange(-255, 256), indexing="ij")
    r, g, b = rg + gb, gb, np.zeros_like(rg)  # the colour with B = 0, shifted below
    low = np.minimum(np.minimum(r, g), b)
    r, g, b = r - low, g - low, b - low
    vmax = np.maximum(np.maximum(r, g), b)
    d = vmax - np.minimum(np.minimum(r, g), b)
    k = np.where(vmax == r, 0, np.where(vmax == g, 1, 2))
    num = np.choose(k, [g - b, b - r, r - g])
    turn = num + 2 * k * d + np.where((k == 0) & (num < 0), 6 * d, 0)
    hue = _rhe(scale * turn, np.maximum(6 * d, 1))
    hue[(d == 0) | (hue >= scale)] = 0
    entry = np.where(vmax <= 255, hue | (vmax - g) << 8 | d << 16, 0)
    table = np.zeros(1 << (2 * _DIFF_SHIFT), "<u4")  # little-endian: byte 0 is the hue
    table[((rg + 255) << _DIFF_SHIFT) | (gb + 255)] = entry
    return _frozen(table)


@cache
def _chroma_table(hls: bool) -> NDArray[np.uint16]:
    """Exact 8-bit (S, V) for HSV or (L, S) for HLS as ``first | second << 8``, by
    ``d << 8 | V`` with d = max - min and V = max."""
    d, vmax = np.meshgrid(np.arange(256), np.arange(256), indexing="ij")
    vmin = vmax - d
    if hls:
        total = vmax + vmin
        den = np.where(total < 255, total, 510 - total)
        first = _rhe(total, np.full_like(total, 2))  # lightness
        second = np.where((d > 0) & (den > 0), _rhe(255 * d, np.maximum(den, 1)), 0)
    else:
        first = np.where(d > 0, _rhe(255 * d, np.maximum(vmax, 1)), 0)
        second = vmax
    table = np.clip(first, 0, 255) | np.clip(second, 0, 255) << 8
    return _frozen(np.where(vmin >= 0, table, 0).astype(np.uint16).ravel())


def _tables_kernel(order: tuple[int, int, int], scale: int, hls: bool) -> Callable:
    """8-bit HSV/HLS through two exact tables, in a dozen passes over a band of pixels.

    The first table, indexed by the channel differences, gives the hue, the chroma
    d and ``max - G``; the second, indexed by ``d << 8 | max``, gives the two other
    outputs as one 16-bit word. The band is first widened to int16 in one
    contiguous pass (strided passes on int16 are cheaper than mixed uint8 ones).
    Work buffers are allocated once per image: fresh band-sized allocations cost
    more than the passes.
    """
    hue_table, pair_table = _difference_table(scale), _chroma_table(hls)
    wide = np.empty((BAND_PIXELS, 3), np.int16)
    difference = np.empty(BAND_PIXELS, np.int16)
    index = np.empty(BAND_PIXELS, np.intp)
    packed = np.empty(BAND_PIXELS, "<u4")
    key = np.empty(BAND_PIXELS, np.intp)
    pair = np.empty(BAND_PIXELS, np.uint16)

    def kernel(block: NDArray, out: NDArray) -> None:
        n = block.shape[0]
        w, d, i, e, k, p = wide[:n], difference[:n], index[:n], packed[:n], key[:n], pair[:n]
        np.copyto(w, block)
        r, g, b = (w[:, j] for j in order)
        np.subtract(r, g, out=d)
        np.copyto(i, d)
        i <<= _DIFF_SHIFT
        np.subtract(g, b, out=d)
        i += d
        i += _DIFF_BIAS
        hue_table.take(i, out=e, mode="clip")  # clip: no bounds branch; i is in range
        out[:, 0] = e.view(np.uint8)[::4]
        np.right_shift(e, 8, out=k)  # (max - G) | d << 8
        k += g  # max | d << 8: no carry, max <= 255
        pair_table.take(k, out=p, mode="clip")
        out[:, 1:3].view("<u2")[:, 0] = p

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


#: Sector positions handled by the fast inverse: h6 = 6 H / hue_scale in [0, 6 * 256).
_SECTORS = 6 * 256
#: For each hue sector, the row of (C, X, 0) that R, G and B take (`_sector`).
_SECTOR_ROWS = np.array([[0, 1, 2], [1, 0, 2], [2, 0, 1], [2, 1, 0], [1, 2, 0], [0, 2, 1]])


@cache
def _sector_tables(order: tuple[int, int, int]) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """By k = floor(h6): flat offsets of R, G, B (in `order`) into a (3, BAND_PIXELS)
    stack of (C, X, 0) + m, and ``6 floor(k / 6) + 2 floor((k % 6) / 2) + 1``.

    ``h6 - offset[k]`` is ``(h6 % 6) % 2 - 1`` as `_sector` computes it: for h6 >= 0
    both remainders are exact (fmod), so only the subtraction of 1 rounds, and here
    it is the one subtraction, of the same real number.
    """
    k = np.arange(_SECTORS)
    j = k % 6
    rows = (_SECTOR_ROWS[j][:, list(order)] * BAND_PIXELS).astype(np.intp)
    return _frozen(rows), _frozen((k - j + 2 * (j // 2) + 1).astype(np.float64))


def _backward(image: ArrayLike, hue_scale: float | None, channel_order: str, hls: bool) -> NDArray:
    """(H, S, V) or (H, L, S) -> RGB, band by band of pixels.

    The fast kernel evaluates the reference formula (`_sector` and `_emit`) with the
    same floating-point operations: m is added to C, X and 0 before each channel
    picks one of the three sums by a gather (instead of `np.choose` and adding after),
    and the hue is reduced modulo 6 and 2 exactly by table. Bands with a
    non-finite or negative hue, or one beyond `_SECTORS`, take the reference.
    """
    img, scale, order = _checked(image, hue_scale, channel_order)
    rows, offset = _sector_tables(order)
    columns = _pixel_columns()
    top = unit_scale(img.dtype)
    pixels = np.empty((BAND_PIXELS, 3))
    h6_b, s_b, t_b, m_b = (np.empty(BAND_PIXELS) for _ in range(4))
    sector_b = np.empty(BAND_PIXELS, np.intp)
    index_b = np.empty((BAND_PIXELS, 3), np.intp)
    stack = np.empty((3, BAND_PIXELS))  # C + m, X + m, 0 + m

    def reference(block: NDArray) -> NDArray:
        h6, a, b = _unpack(block, scale, img.dtype)  # (S, V) or (L, S)
        if hls:
            c = (1 - np.abs(2 * a - 1)) * b
            return _emit(*_sector(h6, c, a - c / 2), img, channel_order)
        c = b * a
        return _emit(*_sector(h6, c, b - c), img, channel_order)

    def kernel(block: NDArray, out: NDArray) -> None:
        n = block.shape[0]
        x, h6, t, m, k, index = pixels[:n], h6_b[:n], t_b[:n], m_b[:n], sector_b[:n], index_b[:n]
        np.copyto(x, block)
        np.divide(x[:, 0], scale, out=h6)
        h6 *= 6.0
        if not (h6.min() >= 0 and h6.max() < _SECTORS):  # NaN fails too
            out[:] = reference(block)
            return
        if top == 1:
            a, b = x[:, 1], x[:, 2]  # (S, V) or (L, S)
        else:
            a = np.divide(x[:, 1], top, out=s_b[:n])
            b = np.divide(x[:, 2], top, out=x[:, 2])
        c, chroma_x, zero = stack[:, :n]
        np.copyto(k, h6, casting="unsafe")  # floor, h6 >= 0
        offset.take(k, out=t, mode="clip")
        np.subtract(h6, t, out=t)  # (h6 % 6) % 2 - 1
        np.abs(t, out=t)
        np.subtract(1, t, out=t)
        if hls:  # a = L, b = S
            np.multiply(a, 2, out=m)
            m -= 1
            np.abs(m, out=m)
            np.subtract(1, m, out=c)
            c *= b
            np.divide(c, 2, out=m)
            np.subtract(a, m, out=m)
        else:  # a = S, b = V
            np.multiply(b, a, out=c)
            np.subtract(b, c, out=m)
        np.multiply(c, t, out=chroma_x)
        c += m
        chroma_x += m
        np.add(0.0, m, out=zero)
        rows.take(k, axis=0, out=index, mode="clip")
        flat = index.reshape(-1)
        np.add(flat, columns[: 3 * n], out=flat)  # flat: cheaper than a broadcast over 3
        stack.take(index, out=x, mode="clip")  # rows are < _SECTORS: k is in range
        if top != 1:
            x *= top
            np.rint(x, out=x)
            np.clip(x, 0, top, out=x)
        out[:] = x

    with np.errstate(invalid="ignore", over="ignore"):  # out-of-range input may overflow
        return pixel_bands(img, kernel, img.dtype)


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
    return _backward(image, hue_scale, channel_order, hls=False)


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
    return _backward(image, hue_scale, channel_order, hls=True)


fill_docs({"params": _PARAMS}, rgb_to_hsv, rgb_to_hls, hsv_to_rgb, hls_to_rgb)
