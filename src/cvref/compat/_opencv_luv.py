"""``cv2.cvtColor`` for the CIE L*u*v* codes (8U and 32F): models measured black-box.

Constants (shared with OpenCV's XYZ and Lab codes): sRGB matrix M, rows X, Y, Z =
(0.412453, 0.357580, 0.180423), (0.212671, 0.715160, 0.072169), (0.019334, 0.119193,
0.950227); white D65 = (0.950456, 1, 1.088754); sRGB decoding threshold 0.04045, slope
12.92, exponent 2.4, offset 0.055; L* = 116 Y^(1/3) - 16 above Y = 216/24389, otherwise
(24389/27) Y; u' = 4X / (X + 15Y + 3Z), v' = 9Y / (X + 15Y + 3Z), u* = 13 L* (u' - u'n),
v* = 13 L* (v' - v'n). The ``LRGB``/``LBGR`` codes skip the sRGB transfer function.
8-bit Luv is L8 = L*·255/100, u8 = (u* + 134)·255/354, v8 = (v* + 140)·255/262.
x0, x1, x2 are the source channels in memory order and m the float32 matrix with its
columns in that order; ``un = f32(13 u'n)``, ``vn = f32(13 v'n)`` (from the double
white point); ``DESC(x, n) = (x + 2**(n-1)) >> n``.

**Exact** (bit for bit; measured on OpenCV 5.1.0, x86-64 AVX-512, see
``docs/oracle-notes/opencv-luv.md`` and ``tests/oracle/test_cvtcolor_luv.py``):

- **32F forward, all four codes**, every row width: inputs clipped to [0, 1] (NaN counts
  as 0 in the 8-pixel blocks of a row and as 1 in its ``W % 8`` tail); the sRGB codes
  decode with a float32 natural cubic spline over 1024 intervals of [0, 1] through
  ``f32(dec(i / 1024))``; ``L = 116 f(Y) - 16`` for every Y, f the cube-root spline of
  the LRGB2Lab code (1024 intervals of [0, 1.5], linear piece included);
  ``r = 52 / max(d, FLT_EPSILON)``, ``u = L (X r - un)``, ``v = L ((2.25 Y) r - vn)``.
  Blocks of 8 pixels: ``XYZ = (x2 m2 + x1 m1) + x0 m0``, ``d = (X + 3Z) + 15Y``; the
  last ``W % 8`` pixels: ``XYZ = (x0 m0 + x1 m1) + x2 m2``, ``d = (X + 15Y) + 3Z``.
  Nothing fused.
- **8U forward, sRGB codes** (RGB/BGR2Luv), all 2^24 colours: a 33^3 int16 table at
  (b, g, r) = k/32 in the encoded domain holding ``RHE(16384 L/100)``,
  ``RHE(16384 (u + 134)/354)``, ``RHE(16384 (v + 140)/262)``, built in float32 like
  the 32F Lab table (its L plane is the Lab table's, with the Lab fixes), u and v as
  in the 32F formula above with ``d = (X + 15Y) + 3Z``, except 4 entries
  (``_LUT_FIXES``: near-ties that OpenCV's SoftFloat rounds the other way). A byte c
  sits at ``c/256`` of the grid: cell ``c >> 3``, 4-bit fraction ``2 (c & 7)``,
  trilinear weights out of 4096, ``DESC(sum, 12) >> 6`` (so 8-bit u and v are scaled by
  256/354 and 256/262, not 255/354 and 255/262), saturated.
- **8U forward, linear codes** (LRGB/LBGR2Luv), all 2^24 colours and every width: the
  32F path on ``c * f32(1/255)``, then ``RHE(L f32(2.55))``, ``RHE(u f32(255/354) +
  f32(134·255/354))``, ``RHE(v f32(255/262) + f32(140·255/262))``, saturated.

The forward codes also take a 4-channel source (alpha ignored), as OpenCV does.

**Not exact** (the inverse codes, routed elsewhere by the dispatcher; kept here as they
were measured by the previous owner):

- **32F inverse** (Luv2RGB/BGR/LRGB/LBGR): Y from L*, X and Z from u*, v*; the linear
  RGB is clipped to [0, 1] before encoding (OpenCV clips it: its float output is never
  outside [0, 1]). Measured on random Luv (8-bit range and out of gamut, widths 1 to
  1001): >= 99.97% of values within 1e-4, max |d| 0.724 near the gamut boundary.
- **8U inverse**: bytes scaled back to L*, u*, v*; X and Z clipped at 0; linear RGB
  clipped to [0, 1]; encoded, ``round(255 x)``. OpenCV's 8-bit inverse is its own
  code, not identified: on all 2^24 byte triples 90.39% of pixels agree in all three
  channels for Luv2RGB/BGR, only 18.95% for Luv2LRGB/LBGR, and out-of-gamut inputs
  differ by up to 255 levels. A rough model only.

16U and float64 raise TypeError, as OpenCV does.
"""

from __future__ import annotations

import functools

import numpy as np
from numpy.typing import NDArray

from cvref._core.errors import ShapeError

# private helpers of the Lab module, shared on purpose (same OpenCV table builder, splines
# and clipping); see the report that asks for them to be made public
from cvref.compat._opencv_cie_tables import (
    _cbrt_spline,
    _clip01,
    _descale,
    _lab_lut33,
    _natural_spline,
    _spline_eval,
    _srgb_decode,
)
from cvref.compat._opencv_luv_inverse import luv_inverse

__all__ = [
    "CODES",
    "FOUR_CHANNEL_CODES",
    "COLOR_BGR2Luv",
    "COLOR_LBGR2Luv",
    "COLOR_LRGB2Luv",
    "COLOR_Luv2BGR",
    "COLOR_Luv2LBGR",
    "COLOR_Luv2LRGB",
    "COLOR_Luv2RGB",
    "COLOR_RGB2Luv",
    "cvt_luv",
]

COLOR_BGR2Luv, COLOR_RGB2Luv = 50, 51
COLOR_LBGR2Luv, COLOR_LRGB2Luv = 76, 77
COLOR_Luv2BGR, COLOR_Luv2RGB = 58, 59
COLOR_Luv2LBGR, COLOR_Luv2LRGB = 80, 81

_DTYPES = ("uint8", "float32")
# code -> (forward, BGR channel order, sRGB transfer function)
_KIND = {
    COLOR_BGR2Luv: (True, True, True),
    COLOR_RGB2Luv: (True, False, True),
    COLOR_LBGR2Luv: (True, True, False),
    COLOR_LRGB2Luv: (True, False, False),
    COLOR_Luv2BGR: (False, True, True),
    COLOR_Luv2RGB: (False, False, True),
    COLOR_Luv2LBGR: (False, True, False),
    COLOR_Luv2LRGB: (False, False, False),
}
#: code -> (source channel count, accepted source dtype names)
CODES: dict[int, tuple[int, tuple[str, ...]]] = {code: (3, _DTYPES) for code in _KIND}
#: codes that also take a 4-channel source (the alpha channel is ignored)
FOUR_CHANNEL_CODES = frozenset(code for code, kind in _KIND.items() if kind[0])

_F32 = np.float32
_M = np.array(
    [[0.412453, 0.357580, 0.180423], [0.212671, 0.715160, 0.072169], [0.019334, 0.119193, 0.950227]]
)
_WHITE_X, _WHITE_Z = 0.950456, 1.088754
_DEN = _WHITE_X + 15 + 3 * _WHITE_Z
_UN, _VN = 4 * _WHITE_X / _DEN, 9 / _DEN
_EPS, _KAPPA = 216 / 24389, 24389 / 27
# 13 u'n and 13 v'n as OpenCV's float kernels hold them
_UN13, _VN13 = _F32(13 * _UN), _F32(13 * _VN)
# 8-bit ranges: L* 0..100, u* -134..220, v* -140..122

# (blue, green, red, channel, OpenCV value) of the 33**3 u/v table entries where OpenCV
# rounds differently from the float32 formula (each by 1; all are within an ulp of a
# tie: SoftFloat's pow/cbrt differ from the float32 formula there)
_LUT_FIXES = (
    (1, 12, 26, 2, 11720),
    (5, 13, 2, 1, 4681),
    (12, 28, 25, 2, 13526),
    (28, 32, 5, 1, 2905),
)


def _uv(light: NDArray, x: NDArray, y: NDArray, d: NDArray) -> tuple[NDArray, NDArray]:
    """u*, v* in float32 from L*, X, Y and the denominator ``d = X + 15Y + 3Z``."""
    r = _F32(52) / np.maximum(d, np.finfo(_F32).eps)
    return light * (x * r - _UN13), light * ((_F32(2.25) * y) * r - _VN13)


@functools.cache
def _srgb_decode_spline() -> NDArray[np.float32]:
    """(1024, 4) spline of the sRGB decoding at i / 1024 (the float Luv input):
    nodes ``f32(dec(i / 1024))`` with the decoding in double."""
    return _natural_spline(_srgb_decode(np.arange(1025) / 1024).astype(_F32))


def _luv32_part(x0: NDArray, x1: NDArray, x2: NDArray, m: NDArray, tail: bool) -> NDArray:
    if tail:
        x, y, z = ((x0 * m[i, 0] + x1 * m[i, 1]) + x2 * m[i, 2] for i in range(3))
        d = (x + _F32(15) * y) + _F32(3) * z
    else:
        x, y, z = ((x2 * m[i, 2] + x1 * m[i, 1]) + x0 * m[i, 0] for i in range(3))
        d = (x + _F32(3) * z) + _F32(15) * y
    light = _F32(116) * _spline_eval(y, _cbrt_spline(), 1024 / 1.5) - _F32(16)
    return np.stack([light, *_uv(light, x, y, d)], -1)


def _luv32(img: NDArray[np.float32], bgr: bool, srgb: bool) -> NDArray[np.float32]:
    """Float32 (linear or sRGB) RGB -> L*u*v*: 8-pixel vector blocks and a ``W % 8`` tail."""
    m = _M.astype(_F32)
    if bgr:
        m = m[:, ::-1]
    body = 8 * (img.shape[1] // 8)
    src = img[..., :3]
    # NaN: 0 in the 8-pixel vector blocks, 1 in the row tail
    nan_value = np.where(np.arange(img.shape[1]) < body, _F32(0), _F32(1))[:, None]
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        x = np.where(np.isnan(src), nan_value, _clip01(src))
        if srgb:
            x = _spline_eval(x, _srgb_decode_spline(), 1024)
        x0, x1, x2 = x[..., 0], x[..., 1], x[..., 2]
        out = _luv32_part(x0, x1, x2, m, tail=True)
        if body:
            out[:, :body] = _luv32_part(x0[:, :body], x1[:, :body], x2[:, :body], m, tail=False)
    return out


@functools.cache
def _lut33() -> NDArray[np.int32]:
    """The (blue, green, red, channel) 33**3 x 3 table of the 8-bit sRGB -> Luv path."""
    k = np.arange(33, dtype=_F32) / _F32(32)
    blue, green, red = np.meshgrid(k, k, k, indexing="ij")
    lin = [_srgb_decode(c).astype(_F32) for c in (red, green, blue)]
    m = _M.astype(_F32)
    x, y, z = ((lin[2] * m[i, 2] + lin[1] * m[i, 1]) + lin[0] * m[i, 0] for i in range(3))
    threshold = _F32(_EPS)
    root = np.cbrt(y.astype(np.float64)).astype(_F32)
    light = np.where(y > threshold, _F32(116) * root - _F32(16), _F32(_KAPPA) * y)
    u, v = _uv(light, x, y, (x + _F32(15) * y) + _F32(3) * z)
    planes = [(u + _F32(134)) * _F32(16384 / 354), (v + _F32(140)) * _F32(16384 / 262)]
    lut = np.rint(np.stack(planes, -1)).astype(np.int32)
    for ib, ig, ir, channel, value in _LUT_FIXES:
        lut[ib, ig, ir, channel - 1] = value
    # the L plane is the Lab table's (same Y, same cube root and the same SoftFloat fixes)
    return np.concatenate([_lab_lut33()[:, :1], lut.reshape(-1, 2)], -1)


@functools.cache
def _lut_rg() -> NDArray[np.int32]:
    """(256 * 256 * 33, 3): the table interpolated along R and G at every byte pair.

    Trilinear weights are separable and the sum is integer, so interpolating the R and
    G axes once for all bytes leaves one interpolation along B per pixel.
    """
    table = _lut33().reshape(33, 33, 33, 3)  # blue, green, red
    byte = np.arange(256)
    cell, frac = byte >> 3, (2 * (byte & 7))[:, None]
    along_r = table[:, :, cell] * (16 - frac) + table[:, :, cell + 1] * frac  # (b, g, R, 3)
    along_rg = along_r[:, cell] * (16 - frac[:, None]) + along_r[:, cell + 1] * frac[:, None]
    # (blue, G byte, R byte, channel) -> (R byte, G byte, blue, channel)
    out = np.ascontiguousarray(along_rg.transpose(2, 1, 0, 3), np.int32).reshape(-1, 3)
    out.setflags(write=False)
    return out


def _luv8_srgb(img: NDArray[np.uint8], bgr: bool) -> NDArray[np.uint8]:
    r, g, b = (img[..., i].astype(np.intp) for i in ((2, 1, 0) if bgr else (0, 1, 2)))
    row = (r * 256 + g) * 33 + (b >> 3)
    frac = (2 * (b & 7))[..., None]
    table = _lut_rg()
    acc = table[row] * (16 - frac) + table[row + 1] * frac
    return np.clip(_descale(acc, 12) >> 6, 0, 255).astype(np.uint8)


def _luv8_linear(img: NDArray[np.uint8], bgr: bool) -> NDArray[np.uint8]:
    luv = _luv32(img[..., :3].astype(_F32) * _F32(1 / 255), bgr, srgb=False)
    scale = np.array([255 / 100, 255 / 354, 255 / 262], _F32)
    offset = np.array([0, 134 * 255 / 354, 140 * 255 / 262], _F32)
    return np.clip(np.rint(luv * scale + offset), 0, 255).astype(np.uint8)


def cvt_luv(img: NDArray, code: int, *, dst_cn: int = 0) -> NDArray:
    """``cv2.cvtColor(img, code)`` for the eight L*u*v* codes.

    Parameters
    ----------
    img : (H, W, C) ndarray of uint8 or float32
        Validated, non-empty source; C = 3, or 4 for the forward codes (alpha ignored).
        Forward codes read RGB (or BGR) in memory order, inverse codes read L*, u*, v*
        (8-bit: L8, u8, v8).
    code : int
        One of the ``COLOR_*`` codes of this module.
    dst_cn : int, optional
        ``dstCn`` of the inverse codes: 4 appends an opaque alpha.

    Returns
    -------
    (H, W, 3) ndarray, dtype of `img`
        Float L*u*v* in reference units, or 8-bit as in the module docstring; inverse
        codes give RGB/BGR (linear for ``LRGB``/``LBGR``) in [0, 1] or 0..255.

    Raises
    ------
    TypeError
        For dtypes other than uint8 and float32 (OpenCV rejects 16U and 64F here).
    ShapeError
        If a forward code's source does not have 3 or 4 channels.
    ValueError
        For a code that is not a Luv code.

    Notes
    -----
    The forward codes are bit-exact (module docstring); the inverse codes are
    `cvref.compat._opencv_luv_inverse.luv_inverse` (bit-exact too, 8-bit and float32).

    Examples
    --------
    >>> white = np.full((1, 1, 3), 255, np.uint8)
    >>> cvt_luv(white, COLOR_RGB2Luv).tolist()
    [[[255, 96, 136]]]
    >>> cvt_luv(np.zeros((1, 1, 3), np.uint8), COLOR_RGB2Luv).tolist()
    [[[0, 96, 136]]]
    >>> cvt_luv(np.ones((1, 1, 3), np.float32), COLOR_LRGB2Luv).tolist()
    [[[100.0, 2.384185791015625e-05, 9.5367431640625e-05]]]
    """
    if code not in _KIND:
        raise ValueError(f"code must be one of the Luv codes {sorted(_KIND)}, got {code}")
    if img.dtype.name not in _DTYPES:
        raise TypeError(f"cvtColor code {code} takes uint8 or float32 src, got {img.dtype}")
    forward, bgr, gamma = _KIND[code]
    if forward:
        if img.ndim != 3 or img.shape[2] not in (3, 4):
            raise ShapeError(f"cvtColor code {code} needs a 3- or 4-channel img, got {img.shape}")
        if img.dtype == np.float32:
            return _luv32(img, bgr, gamma)
        return _luv8_srgb(img, bgr) if gamma else _luv8_linear(img, bgr)
    return luv_inverse(img, code, dst_cn)
