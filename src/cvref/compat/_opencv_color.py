"""``cv2.cvtColor``: the channel-order, gray, YCrCb, YUV and Bayer codes, and the dispatch.

Integer paths (8U and 16U) are OpenCV's fixed point: gray
``(R 9798 + G 19235 + B 3735 + 2**14) >> 15`` (weights 0.299, 0.587, 0.114 in 15
bits); YCrCb and YUV 14-bit weights with the rounded chroma scales 0.713 / 0.564
(YCrCb) and 0.877 / 0.492 (YUV), a rounded Y' before the differences, and a chroma
offset of 128 (8U) or 32768 (16U); rounding is half up (``(x + 2**(n-1)) >> n``) and
saturating. None of them depends on the row width.

float32 paths are float32 fused multiply-adds, with x0, x1, x2 the channels in
memory order and k0, k1, k2 the weights 0.299f, 0.587f, 0.114f in that order:

- gray, IPP on (OpenCV's default): ``fma(x2, k2, fma(x0, k0, x1 k1))``, except that
  for 3-channel rows whose width W has ``W % 8 >= 4`` the columns ``8 (W // 8)`` and
  ``8 (W // 8) + 2`` take ``fma(x2, k2, fma(x1, k1, x0 k0))``; IPP off: the first
  form for W < 16, the second for W >= 16 (``ipp=False``);
- YCrCb / YUV forward: Y is ``fma(x0, k0, fma(x1, k1, x2 k2))`` for W >= 16 and the
  first gray form below; chroma ``fma(R - Y, 0.713f, 0.5f)``, ``fma(B - Y, 0.564f,
  0.5f)`` (YUV: 0.877f, 0.492f); no clipping;
- inverses: ``B = fma(Cb - 0.5, 1.773f, Y)``, ``R = fma(Cr - 0.5, 1.403f, Y)``,
  ``G = fma(Cr - 0.5, -0.714f, fma(Cb - 0.5, -0.344f, Y))`` (YUV: 2.032f, 1.140f,
  -0.581f, -0.395f).

HSV and HLS, forward and inverse, 8-bit and float32, are in ``_opencv_hsv`` (its
docstring states the column rules); XYZ and Lab in ``_opencv_lab``, Luv in
``_opencv_luv`` (forward) and ``_opencv_luv_inverse``.

Measured on OpenCV 5.1 (AVX-512): every 8-bit colour, and random 16-bit and float
images of widths 1 to 1001 (contiguous and row-ROI views). The codes' values are
OpenCV's own.
"""

from __future__ import annotations

from functools import partial

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.bands import map_rows
from cvref._core.dtypes import SUPPORTED_DTYPES, dtype_max
from cvref._core.errors import ShapeError
from cvref._core.fma import fma32
from cvref._core.validate import check_array
from cvref.color._bayer import _sites
from cvref.color._common import pixel_bands, weighted_sum
from cvref.compat import _opencv_lab, _opencv_luv
from cvref.compat._opencv_hsv import FORWARD, INVERSE, cvt_hexcone
from cvref.compat._opencv_lab import *  # noqa: F403 (the XYZ and Lab codes)
from cvref.compat._opencv_luv import *  # noqa: F403 (the Luv codes)

__all__ = [
    "COLOR_BGR2BGRA",
    "COLOR_BGR2GRAY",
    "COLOR_BGR2HLS",
    "COLOR_BGR2HLS_FULL",
    "COLOR_BGR2HSV",
    "COLOR_BGR2HSV_FULL",
    "COLOR_BGR2RGB",
    "COLOR_BGR2RGBA",
    "COLOR_BGR2YUV",
    "COLOR_BGRA2BGR",
    "COLOR_BGRA2GRAY",
    "COLOR_BGRA2RGB",
    "COLOR_BGRA2RGBA",
    "COLOR_GRAY2BGR",
    "COLOR_GRAY2BGRA",
    "COLOR_GRAY2RGB",
    "COLOR_GRAY2RGBA",
    "COLOR_HLS2BGR",
    "COLOR_HLS2BGR_FULL",
    "COLOR_HLS2RGB",
    "COLOR_HLS2RGB_FULL",
    "COLOR_HSV2BGR",
    "COLOR_HSV2BGR_FULL",
    "COLOR_HSV2RGB",
    "COLOR_HSV2RGB_FULL",
    "COLOR_RGB2BGR",
    "COLOR_RGB2BGRA",
    "COLOR_RGB2GRAY",
    "COLOR_RGB2HLS",
    "COLOR_RGB2HLS_FULL",
    "COLOR_RGB2HSV",
    "COLOR_RGB2HSV_FULL",
    "COLOR_RGB2RGBA",
    "COLOR_RGB2YUV",
    "COLOR_RGBA2BGR",
    "COLOR_RGBA2BGRA",
    "COLOR_RGBA2GRAY",
    "COLOR_RGBA2RGB",
    "COLOR_YUV2BGR",
    "COLOR_YUV2RGB",
    "COLOR_BGR2YCrCb",
    "COLOR_BayerBG2BGR",
    "COLOR_BayerBG2BGRA",
    "COLOR_BayerBG2GRAY",
    "COLOR_BayerBG2RGB",
    "COLOR_BayerGB2BGR",
    "COLOR_BayerGB2BGRA",
    "COLOR_BayerGB2GRAY",
    "COLOR_BayerGB2RGB",
    "COLOR_BayerGR2BGR",
    "COLOR_BayerGR2BGRA",
    "COLOR_BayerGR2GRAY",
    "COLOR_BayerGR2RGB",
    "COLOR_BayerRG2BGR",
    "COLOR_BayerRG2BGRA",
    "COLOR_BayerRG2GRAY",
    "COLOR_BayerRG2RGB",
    "COLOR_RGB2YCrCb",
    "COLOR_YCrCb2BGR",
    "COLOR_YCrCb2RGB",
    "cvtColor",
    *(n for n in _opencv_lab.__all__ if n.startswith("COLOR_")),
    *(n for n in _opencv_luv.__all__ if n.startswith("COLOR_")),
]

COLOR_BGR2BGRA = COLOR_RGB2RGBA = 0
COLOR_BGRA2BGR = COLOR_RGBA2RGB = 1
COLOR_BGR2RGBA = COLOR_RGB2BGRA = 2
COLOR_BGRA2RGB = COLOR_RGBA2BGR = 3
COLOR_BGR2RGB = COLOR_RGB2BGR = 4
COLOR_BGRA2RGBA = COLOR_RGBA2BGRA = 5
COLOR_BGR2GRAY, COLOR_RGB2GRAY, COLOR_BGRA2GRAY, COLOR_RGBA2GRAY = 6, 7, 10, 11
COLOR_GRAY2BGR = COLOR_GRAY2RGB = 8
COLOR_GRAY2BGRA = COLOR_GRAY2RGBA = 9
COLOR_BGR2YCrCb, COLOR_RGB2YCrCb, COLOR_YCrCb2BGR, COLOR_YCrCb2RGB = 36, 37, 38, 39
COLOR_BGR2YUV, COLOR_RGB2YUV, COLOR_YUV2BGR, COLOR_YUV2RGB = 82, 83, 84, 85

# Bayer codes are named by the second row's second and third pixels:
# BG = an RGGB sensor, GB = GRBG, RG = BGGR, GR = GBRG.
COLOR_BayerBG2BGR, COLOR_BayerGB2BGR, COLOR_BayerRG2BGR, COLOR_BayerGR2BGR = 46, 47, 48, 49
COLOR_BayerBG2RGB, COLOR_BayerGB2RGB, COLOR_BayerRG2RGB, COLOR_BayerGR2RGB = 48, 49, 46, 47
COLOR_BayerBG2BGRA, COLOR_BayerGB2BGRA, COLOR_BayerRG2BGRA, COLOR_BayerGR2BGRA = 139, 140, 141, 142
COLOR_BayerBG2GRAY, COLOR_BayerGB2GRAY, COLOR_BayerRG2GRAY, COLOR_BayerGR2GRAY = 86, 87, 88, 89
_BAYER_SENSOR = {46: "RGGB", 47: "GRBG", 48: "BGGR", 49: "GBRG"}
_BAYER_BGRA = {139: 46, 140: 47, 141: 48, 142: 49}
_BAYER_GRAY = {86: 46, 87: 47, 88: 48, 89: 49}

COLOR_BGR2HSV, COLOR_RGB2HSV, COLOR_BGR2HLS, COLOR_RGB2HLS = 40, 41, 52, 53
COLOR_BGR2HSV_FULL, COLOR_RGB2HSV_FULL, COLOR_BGR2HLS_FULL, COLOR_RGB2HLS_FULL = 66, 67, 68, 69
COLOR_HSV2BGR, COLOR_HSV2RGB, COLOR_HLS2BGR, COLOR_HLS2RGB = 54, 55, 60, 61
COLOR_HSV2BGR_FULL, COLOR_HSV2RGB_FULL, COLOR_HLS2BGR_FULL, COLOR_HLS2RGB_FULL = 70, 71, 72, 73

# OpenCV takes 3 or 4 source channels for every code from BGR(A)/RGB(A), whatever the
# code's name says (a fourth channel is alpha: ignored, or copied to a 4-channel result)
_COLOUR_SRC = (3, 4)
# code -> whether the source is BGR-ordered
_TO_GRAY = {6: True, 7: False, 10: True, 11: False}
_SWAPS = {  # code -> (order of the first three channels, output channels)
    0: ((0, 1, 2), 4),
    1: ((0, 1, 2), 3),
    2: ((2, 1, 0), 4),
    3: ((2, 1, 0), 3),
    4: ((2, 1, 0), 3),
    5: ((2, 1, 0), 4),
}
_FORWARD = {36: ("ycrcb", True), 37: ("ycrcb", False), 82: ("yuv", True), 83: ("yuv", False)}
_INVERSE = {38: ("ycrcb", True), 39: ("ycrcb", False), 84: ("yuv", True), 85: ("yuv", False)}
# 14-bit chroma scales: (to the R-difference channel, to the B-difference channel)
_CHROMA = {"ycrcb": (11682, 9241), "yuv": (14369, 8061)}
_INVERSE_WEIGHTS = {  # (Cr/V->R, Cb/U->G, Cr/V->G, Cb/U->B), 14 bits
    "ycrcb": (22987, -5636, -11698, 29049),
    "yuv": (18678, -6472, -9519, 33292),
}


def _descale(x: NDArray[np.int64], n: int) -> NDArray[np.int64]:
    """``(x + 2**(n-1)) >> n`` with a flooring shift: OpenCV's CV_DESCALE."""
    return (x + (1 << (n - 1))) >> n


def _sat(x: NDArray[np.int64], dtype: np.dtype) -> NDArray:
    info = np.iinfo(dtype)
    return np.clip(x, info.min, info.max).astype(dtype)


def _channels(img: NDArray, want: int | tuple[int, ...], code: int) -> None:
    allowed = (want,) if isinstance(want, int) else want
    n = 1 if img.ndim == 2 else img.shape[-1]
    if n not in allowed:
        need = " or ".join(str(c) for c in allowed)
        raise ShapeError(f"cvtColor code {code} needs a {need}-channel src, got shape {img.shape}")


def _fma_a(x0: NDArray, x1: NDArray, x2: NDArray, k: tuple[np.float32, ...]) -> NDArray:
    return fma32(x2, k[2], fma32(x0, k[0], x1 * k[1]))


def _fma_b(x0: NDArray, x1: NDArray, x2: NDArray, k: tuple[np.float32, ...]) -> NDArray:
    return fma32(x2, k[2], fma32(x1, k[1], x0 * k[0]))


def _weights32(bgr: bool) -> tuple[np.float32, np.float32, np.float32]:
    k = (np.float32(0.299), np.float32(0.587), np.float32(0.114))
    return (k[2], k[1], k[0]) if bgr else k


def _gray32(img: NDArray, bgr: bool, ipp: bool) -> NDArray:
    x0, x1, x2 = (img[..., i] for i in range(3))
    k = _weights32(bgr)
    width = img.shape[1]
    if not ipp:
        return (_fma_a if width < 16 else _fma_b)(x0, x1, x2, k)
    out = _fma_a(x0, x1, x2, k)
    if img.shape[2] == 3 and width % 8 >= 4:
        cols = [8 * (width // 8), 8 * (width // 8) + 2]
        out[:, cols] = _fma_b(x0[:, cols], x1[:, cols], x2[:, cols], k)
    return out


def _forward32(img: NDArray, kind: str, bgr: bool) -> NDArray:
    x0, x1, x2 = (img[..., i] for i in range(3))
    k = _weights32(bgr)
    y = fma32(x0, k[0], fma32(x1, k[1], x2 * k[2])) if img.shape[1] >= 16 else _fma_a(x0, x1, x2, k)
    r, b = (x2, x0) if bgr else (x0, x2)
    half = np.float32(0.5)
    kr, kb = (0.713, 0.564) if kind == "ycrcb" else (0.877, 0.492)
    dr = fma32(r - y, np.float32(kr), half)
    db = fma32(b - y, np.float32(kb), half)
    return np.stack((y, dr, db) if kind == "ycrcb" else (y, db, dr), axis=-1)


def _inverse32(img: NDArray, kind: str, bgr: bool) -> NDArray:
    half = np.float32(0.5)
    y = img[..., 0]
    if kind == "ycrcb":
        dr, db = img[..., 1] - half, img[..., 2] - half
        to_r, g_from_r, g_from_b, to_b = 1.403, -0.714, -0.344, 1.773
    else:
        db, dr = img[..., 1] - half, img[..., 2] - half
        to_r, g_from_r, g_from_b, to_b = 1.140, -0.581, -0.395, 2.032
    f = np.float32
    b = fma32(db, f(to_b), y)
    r = fma32(dr, f(to_r), y)
    g = fma32(dr, f(g_from_r), fma32(db, f(g_from_b), y))
    return np.stack((b, g, r) if bgr else (r, g, b), axis=-1)


def cvtColor(
    src: ArrayLike,
    code: int,
    dst: NDArray | None = None,
    dstCn: int = 0,
    *,
    ipp: bool = True,
) -> NDArray:
    """``cv2.cvtColor``, bit-exact with OpenCV's own kernels.

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    code : int
        One of the ``COLOR_*`` codes of this module.
    dst : ndarray, optional
        Filled when it has the output's shape and dtype.
    dstCn : int, optional
        Accepted for compatibility; the channel count follows from `code`.
    ipp : bool, optional
        Emulate OpenCV with Intel IPP enabled (its default, ``cv2.ipp.useIPP()``) or
        disabled; it matters for float32 gray and for the 8-bit HLS_FULL and HSV/HLS
        FULL inverses, which IPP computes (cvref approximates those within one level).
        Not an OpenCV argument.

    Returns
    -------
    ndarray
        (H, W) for gray outputs, (H, W, 3) or (H, W, 4) otherwise, dtype of `src`.

    Raises
    ------
    TypeError
        For float64 with the gray, channel-order, GRAY2BGR(A), YCrCb or YUV codes
        (OpenCV takes 8U, 16U, 32F there).
    ShapeError
        For a src with a channel count OpenCV refuses: every code from BGR(A)/RGB(A)
        takes 3 or 4 channels (a fourth is alpha: ignored, or copied to a 4-channel
        result; BGR2BGRA of a 3-channel src adds an opaque alpha), and the six
        channel-order codes take a one-channel src too, which OpenCV replicates as
        GRAY2BGR(A) does.
    NotImplementedError
        For codes not emulated yet.
    """
    img = check_array(src, "src", dtypes=SUPPORTED_DTYPES, ndim=(2, 3))
    if img.size == 0:
        raise ShapeError(f"src must not be empty, got shape {img.shape}")
    code = int(code)
    if img.dtype == np.float64 and (code in _SWAPS or code in (COLOR_GRAY2BGR, COLOR_GRAY2BGRA)):
        raise TypeError(f"cvtColor code {code} takes uint8, uint16 or float32, got float64")
    if code in _SWAPS:
        order, dcn = _SWAPS[code]
        _channels(img, (1, *_COLOUR_SRC), code)
        if img.ndim == 2 or img.shape[2] == 1:  # OpenCV takes gray here: GRAY2BGR(A)
            img = np.repeat(img.reshape(*img.shape[:2], 1), 3, axis=-1)
        out = img[..., list(order)]
        if dcn == 4:  # alpha: the source's, or opaque
            alpha = (
                img[..., 3:]
                if img.shape[2] == 4
                else np.full((*img.shape[:2], 1), dtype_max(img.dtype), img.dtype)
            )
            out = np.concatenate([out, alpha], axis=-1)
        return _into(dst, np.ascontiguousarray(out))
    if code in (COLOR_GRAY2BGR, COLOR_GRAY2BGRA):
        _channels(img, 1, code)
        plane = img if img.ndim == 2 else img[..., 0]
        out = np.repeat(plane[..., None], 3 if code == COLOR_GRAY2BGR else 4, axis=-1)
        if code == COLOR_GRAY2BGRA:
            out[..., 3] = dtype_max(img.dtype)
        return _into(dst, out)
    if img.dtype == np.float64 and (code in _TO_GRAY or code in _FORWARD or code in _INVERSE):
        raise TypeError(f"cvtColor code {code} takes uint8, uint16 or float32, got float64")
    if img.dtype == np.float32 and (code in _TO_GRAY or code in _FORWARD or code in _INVERSE):
        _channels(img, 3 if code in _INVERSE else _COLOUR_SRC, code)
        with np.errstate(invalid="ignore", over="ignore"):  # inf and NaN pass through
            # in row bands: the kernels' column rules depend on the width only
            if code in _TO_GRAY:
                kernel = partial(_gray32, bgr=_TO_GRAY[code], ipp=ipp)
            elif code in _FORWARD:
                kernel = partial(_forward32, kind=_FORWARD[code][0], bgr=_FORWARD[code][1])
            else:
                kernel = partial(_inverse32, kind=_INVERSE[code][0], bgr=_INVERSE[code][1])
            shape = img.shape[:2] if code in _TO_GRAY else (*img.shape[:2], 3)
            out = map_rows(img, kernel, np.float32, shape, raw=True)
            return _into(dst, out)
    if code in _TO_GRAY:
        _channels(img, _COLOUR_SRC, code)
        return _into(dst, _gray_fixed(img, _TO_GRAY[code]))
    half_range = 128 if img.dtype == np.uint8 else 32768
    if code in _FORWARD:
        kind, bgr = _FORWARD[code]
        _channels(img, _COLOUR_SRC, code)
        c = img.astype(np.int64)
        r, g, b = (c[..., 2], c[..., 1], c[..., 0]) if bgr else (c[..., 0], c[..., 1], c[..., 2])
        y = _descale(r * 4899 + g * 9617 + b * 1868, 14)
        kr, kb = _CHROMA[kind]
        delta = half_range << 14
        dr = _descale((r - y) * kr + delta, 14)
        db = _descale((b - y) * kb + delta, 14)
        planes = (y, dr, db) if kind == "ycrcb" else (y, db, dr)
        return _into(dst, _sat(np.stack(planes, axis=-1), img.dtype))
    if code in _INVERSE:
        kind, bgr = _INVERSE[code]
        _channels(img, 3, code)
        c = img.astype(np.int64)
        y = c[..., 0]
        dr, db = (c[..., 1], c[..., 2]) if kind == "ycrcb" else (c[..., 2], c[..., 1])
        dr, db = dr - half_range, db - half_range
        to_r, g_from_b, g_from_r, to_b = _INVERSE_WEIGHTS[kind]
        r = y + _descale(dr * to_r, 14)
        g = y + _descale(db * g_from_b + dr * g_from_r, 14)
        b = y + _descale(db * to_b, 14)
        planes = (b, g, r) if bgr else (r, g, b)
        return _into(dst, _sat(np.stack(planes, axis=-1), img.dtype))
    if code in FORWARD or code in INVERSE:
        return _into(dst, cvt_hexcone(img, code, int(dstCn), ipp))
    if code in _opencv_lab.CODES:
        return _into(dst, _opencv_lab.cvt_cie(img, code, dst_cn=int(dstCn)))
    if code in _opencv_luv.CODES:
        return _into(dst, _opencv_luv.cvt_luv(img, code, dst_cn=int(dstCn)))
    if code in _BAYER_SENSOR or code in _BAYER_BGRA or code in _BAYER_GRAY:
        _channels(img, 1, code)
        if img.dtype.kind == "f":
            raise TypeError(f"Bayer codes take uint8 or uint16 mosaics, got {img.dtype}")
        raw = img if img.ndim == 2 else img[..., 0]
        if code in _BAYER_GRAY:
            return _into(dst, _bayer_gray(raw, _BAYER_SENSOR[_BAYER_GRAY[code]]))
        bgr = _bayer_bgr(raw, _BAYER_SENSOR[_BAYER_BGRA.get(code, code)])
        if code in _BAYER_BGRA:
            # OpenCV: colours are 0 for mosaics under 3 pixels either way; the alpha is
            # 0 only when there are fewer than 3 rows (measured)
            thin = raw.shape[0] < 3
            alpha = np.full((*raw.shape, 1), 0 if thin else dtype_max(raw.dtype), raw.dtype)
            bgr = np.concatenate([bgr, alpha], axis=-1)
        return _into(dst, bgr)
    raise NotImplementedError(f"cvtColor code {code} is not emulated yet")


def _bayer_neighbours(raw: NDArray) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray, NDArray]:
    """Interior (centre, north+south, west+east, diagonal sum, axial sum, sites) as int64."""
    x = raw.astype(np.int64)
    c = x[1:-1, 1:-1]
    ns = x[:-2, 1:-1] + x[2:, 1:-1]
    we = x[1:-1, :-2] + x[1:-1, 2:]
    diag = x[:-2, :-2] + x[:-2, 2:] + x[2:, :-2] + x[2:, 2:]
    return c, ns, we, diag, ns + we, x


def _copy_borders(out: NDArray) -> NDArray:
    out[0], out[-1] = out[1], out[-2]
    out[:, 0], out[:, -1] = out[:, 1], out[:, -2]
    return out


def _bayer_bgr(raw: NDArray, sensor: str) -> NDArray:
    """OpenCV's bilinear demosaicing to BGR: half-up integer means, copied borders."""
    h, w = raw.shape
    out = np.zeros((h, w, 3), raw.dtype)
    if h < 3 or w < 3:
        return out  # OpenCV returns zeros for mosaics thinner than 3 pixels
    c, ns, we, diag, axial, _ = _bayer_neighbours(raw)
    sites = _sites(sensor, (h, w))[1:-1, 1:-1]  # 0 R, 1 G, 2 B
    row_colour = _sites(sensor, (h, w))[1:-1, :-2]  # the colour west of each pixel
    planes = np.zeros((h - 2, w - 2, 3), np.int64)  # R, G, B
    for colour in (0, 2):
        other = 2 - colour
        at = sites == colour
        planes[..., colour] = np.where(at, c, planes[..., colour])
        planes[..., 1] = np.where(at, (axial + 2) >> 2, planes[..., 1])
        planes[..., other] = np.where(at, (diag + 2) >> 2, planes[..., other])
    green = sites == 1
    planes[..., 1] = np.where(green, c, planes[..., 1])
    for colour in (0, 2):
        in_row = green & (row_colour == colour)
        planes[..., colour] = np.where(in_row, (we + 1) >> 1, planes[..., colour])
        in_col = green & (row_colour != colour)
        planes[..., colour] = np.where(in_col, (ns + 1) >> 1, planes[..., colour])
    out[1:-1, 1:-1] = planes[..., ::-1].astype(raw.dtype)
    return _copy_borders(out)


def _bayer_gray(raw: NDArray, sensor: str) -> NDArray:
    """OpenCV's Bayer to gray: luma from the raw neighbour sums, one rounding (16 bits)."""
    h, w = raw.shape
    out = np.zeros((h, w), raw.dtype)
    if h < 3 or w < 3:
        return out
    c, ns, we, diag, axial, _ = _bayer_neighbours(raw)
    sites = _sites(sensor, (h, w))[1:-1, 1:-1]
    row_colour = _sites(sensor, (h, w))[1:-1, :-2]
    weight = {0: 4899, 1: 9617, 2: 1868}
    t = np.zeros(c.shape, np.int64)
    for colour in (0, 2):
        at = sites == colour
        t = np.where(at, 4 * weight[colour] * c + weight[1] * axial + weight[2 - colour] * diag, t)
    green = sites == 1
    k_row = np.where(row_colour == 0, weight[0], weight[2])
    k_other = np.where(row_colour == 0, weight[2], weight[0])
    t = np.where(green, 4 * weight[1] * c + 2 * k_row * we + 2 * k_other * ns, t)
    out[1:-1, 1:-1] = ((t + (1 << 15)) >> 16).astype(raw.dtype)
    return _copy_borders(out)


def _gray_fixed(img: NDArray, bgr: bool) -> NDArray:
    """``(R 9798 + G 19235 + B 3735 + 2**14) >> 15``, by exact float arithmetic.

    The sum is an integer below 2^24 (8 bits) or 2^53 (16 bits), held exactly in
    float32 / float64; scaling by 2^-15 and adding 0.5 are exact too, so the floor is
    OpenCV's rounding shift. The weights sum to 2^15: no saturation is needed.
    """
    ct = np.float32 if img.dtype == np.uint8 else np.float64
    weights = np.array([3735, 19235, 9798] if bgr else [9798, 19235, 3735], ct)

    def kernel(block: NDArray, out: NDArray) -> None:
        y = weighted_sum(block[:, :3].astype(ct), weights)
        y *= ct(2.0**-15)
        y += ct(0.5)
        out[:, 0] = np.floor(y, out=y)

    return pixel_bands(img, kernel, img.dtype, channels=1)[..., 0]


def _into(dst: NDArray | None, out: NDArray) -> NDArray:
    if isinstance(dst, np.ndarray) and dst.shape == out.shape and dst.dtype == out.dtype:
        dst[...] = out
        return dst
    return out
