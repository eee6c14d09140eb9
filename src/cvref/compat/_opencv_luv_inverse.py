"""``cv2.cvtColor`` for the L*u*v* -> RGB codes (8U and 32F): models measured black-box.

Codes: Luv2BGR 58, Luv2RGB 59, Luv2LBGR 80, Luv2LRGB 81 (``L`` = linear RGB, no sRGB
transfer function). Constants are OpenCV's (shared with its XYZ and Lab codes): M^-1 =
[[3.240479, -1.53715, -0.498535], [-0.969256, 1.875991, 0.041556], [0.055648, -0.204043,
1.057311]], white (0.950456, 1, 1.088754), u'n = 4 Xn / (Xn + 15 + 3 Zn), v'n = 9 / (Xn +
15 + 3 Zn). With ``up = 3 (u + 13 L u'n)`` and ``vp = 0.25 / (v + 13 L v'n)`` (clipped to
[-0.25, 0.25]) the textbook inverse is ``X = 3 Y up vp``, ``Z = Y ((156 L - up) vp - 5)``.

**32F: exact** (bit for bit on every test of ``tests/oracle/test_cvtcolor_luv_inverse.py``:
widths 1 to 1001, 8-bit range, out of gamut, huge values, NaN and +-inf). Float32
throughout, nothing fused, ``k = f32(M^-1)``, ``f32(13 u'n)`` and ``f32(13 v'n)`` rounded
from double. Rows are split into blocks of 8 pixels (columns ``j < 8 (W // 8)``) and a
``W % 8`` tail that compute differently:

- tail: ``Y = L f32(1/903.3)`` for ``L < 8``, else ``t t t`` with ``t = (L + 16) f32(1/116)``;
  ``X = ((3 Y) up) vp``, ``Z = Y ((156 L - up) vp - 5)``; ``(X k0 + Y k1) + Z k2``;
- blocks: ``Y = L f32(1 / f32(24389/27))`` for ``L < 8`` (the exact CIE kappa, not 903.3),
  else as in the tail; Y is factored out: ``x = (3 up) vp``, ``z = (156 L - up) vp - 5``,
  ``Y ((x k0 + k1) + z k2)``;
- then clipped to [0, 1]; NaN gives 0 in the blocks and 1 in the tail; the sRGB codes
  evaluate OpenCV's 1024-interval natural cubic spline of the encoding (the one the Lab
  inverse uses, `cvref.compat._opencv_cie_tables._srgb_spline`).

**8U: exact** (OpenCV's own fixed-point code, bit for bit on all 2^24 byte triples, every
code; no row-width dependence). Integer tables: ``Yi = RHE(2**14 Y)`` by L8 (built in double;
Y linear, ``L 27/24389``, at L <= 8); ``up = RHE(144 (u + 13 L u'n))`` by (L8, u8) (48 times
the ``up`` above) and ``vp = RHE(2**24 vp)`` by (L8, v8), both evaluated in float32 with
``L = (L8 100) / 255``, ``u = (u8 354) / 255 - 134``, ``v = (v8 262) / 255 - 140`` and
``f32(13 u'n)``, ``f32(13 v'n)`` (``up = RHE((u + L f32(13 u'n)) 144)``; double tables miss
near-ties). Then, in 2**-14 units with flooring shifts, ``X = (Yi ((up vp) >> 14)) >> 14``
and Z is computed 255 times too large, so that ``156 L = 15600 L8 / 255`` is an integer:
``zp = (15600 L8 (16 vp) - 85 up vp) >> 14`` (85 = 255 / 3: the ``up`` table is 3 x 16
times ``up``), ``zm = (Yi (zp - 5 255 2**14)) >> 14`` and ``Z = (zm >> 8) + (zm >> 16)``
(``zm / 255`` approximated as ``zm 257 / 2**16``, two separate floors). X and Z clip to
[0, 32768], ``i = clip(DESC(C (X, Yi, Z), 14), 0, 4095)`` with ``C = RHE(4096 M^-1)``,
``DESC(x, n) = (x + 2**(n-1)) >> n``; output table ``RHE(255 enc(i / 4096))`` (sRGB) or
``(255 i) >> 12`` (linear, so white gives 254).

16U and float64 raise TypeError, as OpenCV does; ``dst_cn=4`` appends an opaque alpha.
"""

from __future__ import annotations

import functools

import numpy as np
from numpy.typing import NDArray

from cvref._core.errors import ShapeError
from cvref._core.validate import check_array
from cvref.compat._opencv_cie_tables import _descale, _spline_eval, _srgb_encode, _srgb_spline

__all__ = [
    "CODES",
    "COLOR_Luv2BGR",
    "COLOR_Luv2LBGR",
    "COLOR_Luv2LRGB",
    "COLOR_Luv2RGB",
    "luv_inverse",
]

COLOR_Luv2BGR, COLOR_Luv2RGB = 58, 59
COLOR_Luv2LBGR, COLOR_Luv2LRGB = 80, 81

_DTYPES = ("uint8", "float32")
#: code -> (BGR output order, sRGB transfer function)
_KIND = {
    COLOR_Luv2BGR: (True, True),
    COLOR_Luv2RGB: (False, True),
    COLOR_Luv2LBGR: (True, False),
    COLOR_Luv2LRGB: (False, False),
}
#: code -> (source channel count, accepted source dtype names)
CODES: dict[int, tuple[int, tuple[str, ...]]] = {code: (3, _DTYPES) for code in _KIND}

_F32 = np.float32
_M_INV = np.array(
    [
        [3.240479, -1.53715, -0.498535],
        [-0.969256, 1.875991, 0.041556],
        [0.055648, -0.204043, 1.057311],
    ]
)
_WHITE_X, _WHITE_Z = 0.950456, 1.088754
_DEN = _WHITE_X + 15 + 3 * _WHITE_Z
_UN, _VN = 4 * _WHITE_X / _DEN, 9 / _DEN
_KAPPA = 24389 / 27
_XZ_MAX = 32768  # the 8-bit path saturates X and Z at 2 (2**-14 units)


def _up_vp(
    lightness: NDArray[np.float32], u: NDArray[np.float32], v: NDArray[np.float32]
) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    """``3 (u + 13 L u'n)`` and ``0.25 / (v + 13 L v'n)`` clipped to [-0.25, 0.25], float32."""
    up = _F32(3) * (u + lightness * _F32(13 * _UN))
    vp = _F32(0.25) / (v + lightness * _F32(13 * _VN))
    return up, np.clip(vp, _F32(-0.25), _F32(0.25))


def _luv_to_rgb32(img: NDArray[np.float32], srgb: bool) -> NDArray[np.float32]:
    """Float32 L*u*v* -> RGB (R, G, B order): ``W % 8`` tail first, then the 8-pixel blocks."""
    k = _M_INV.astype(_F32)
    lightness, u, v = img[..., 0], img[..., 1], img[..., 2]
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        t = (lightness + _F32(16)) * _F32(1 / 116)
        cube = t * t * t
        y = np.where(lightness < _F32(8), lightness * _F32(1 / 903.3), cube)
        up, vp = _up_vp(lightness, u, v)
        x = ((_F32(3) * y) * up) * vp
        z = y * ((_F32(156) * lightness - up) * vp - _F32(5))
        rgb = np.stack([(x * k[i, 0] + y * k[i, 1]) + z * k[i, 2] for i in range(3)], -1)
        body = 8 * (img.shape[1] // 8)
        if body:
            lb, ub, vb = lightness[:, :body], u[:, :body], v[:, :body]
            yb = np.where(lb < _F32(8), lb * (_F32(1) / _F32(_KAPPA)), cube[:, :body])
            up, vp = _up_vp(lb, ub, vb)
            xr = (_F32(3) * up) * vp
            zr = (_F32(156) * lb - up) * vp - _F32(5)
            rgb[:, :body] = np.stack(
                [yb * ((xr * k[i, 0] + k[i, 1]) + zr * k[i, 2]) for i in range(3)], -1
            )
        nan_value = np.where(np.arange(img.shape[1]) < body, _F32(0), _F32(1))[:, None]
        rgb = np.where(np.isnan(rgb), nan_value, np.clip(rgb, _F32(0), _F32(1)))
        if srgb:
            rgb = _spline_eval(rgb, _srgb_spline(), 1024)
    return rgb


@functools.cache
def _luv8_tables() -> tuple[NDArray, ...]:
    """8-bit tables: Y (2**-14), up (1/48), vp (2**-24), matrix, sRGB and linear outputs.

    Y is indexed by L8, ``up`` by ``(L8, u8)``, ``vp`` by ``(L8, v8)``; C = RHE(4096 M^-1);
    the output tables are indexed by the 12-bit linear value. Y is built in double, ``up``
    and ``vp`` in float32 in OpenCV's order of operations (near-ties decide a few entries).
    """
    lightness = np.arange(256) * (100 / 255)
    y = np.where(lightness <= 8, lightness / _KAPPA, ((lightness + 16) / 116) ** 3)
    byte = np.arange(256, dtype=_F32)
    light32 = (byte * _F32(100) / _F32(255))[:, None]
    u = (byte * _F32(354) / _F32(255) - _F32(134))[None, :]
    v = (byte * _F32(262) / _F32(255) - _F32(140))[None, :]
    up = np.rint((u + light32 * _F32(13 * _UN)) * _F32(144))
    with np.errstate(divide="ignore"):
        vp = np.clip(_F32(0.25) / (v + light32 * _F32(13 * _VN)), _F32(-0.25), _F32(0.25))
    index = np.arange(4096)
    srgb = np.rint(255 * _srgb_encode(index / 4096)).astype(np.uint8)
    linear = ((index * 255) >> 12).astype(np.uint8)
    coeffs = np.rint(4096 * _M_INV).astype(np.int64)
    y_tab = np.rint(y * 16384).astype(np.int64)
    vp_tab = np.rint(vp * _F32(2**24)).astype(np.int64)
    return y_tab, up.astype(np.int64), vp_tab, coeffs, srgb, linear


def _luv_to_rgb8(img: NDArray[np.uint8], srgb: bool) -> NDArray[np.uint8]:
    """8-bit L*u*v* -> RGB (R, G, B order): OpenCV's fixed point (module docstring)."""
    y_tab, up_tab, vp_tab, c, srgb_tab, linear_tab = _luv8_tables()
    l8, u8, v8 = (img[..., k].astype(np.int64) for k in range(3))
    yi, up, vp = y_tab[l8], up_tab[l8, u8], vp_tab[l8, v8]
    xv = up * vp  # 3 up vp in units of 2**-28 (int64: |xv| < 2**39)
    xi = (yi * (xv >> 14)) >> 14
    # Z times 255: 156 L = 15600 L8 / 255, 85 = 255 / 3 (up is 3 x 16 times up), then
    # zm / 255 as (zm >> 8) + (zm >> 16); every product stays below 2**49
    zp = (l8 * 15600 * (vp << 4) - xv * 85) >> 14
    zm = (yi * (zp - 5 * 255 * (1 << 14))) >> 14
    zi = (zm >> 8) + (zm >> 16)
    xi, zi = np.clip(xi, 0, _XZ_MAX), np.clip(zi, 0, _XZ_MAX)
    planes = [np.clip(_descale(xi * r[0] + yi * r[1] + zi * r[2], 14), 0, 4095) for r in c]
    return (srgb_tab if srgb else linear_tab)[np.stack(planes, -1)]


def luv_inverse(img: NDArray, code: int, dst_cn: int = 0) -> NDArray:
    """``cv2.cvtColor(img, code, dstCn=dst_cn)`` for the four L*u*v* -> RGB codes.

    Parameters
    ----------
    img : (H, W, 3) ndarray of uint8 or float32
        Non-empty L*, u*, v* source: float in reference units (L* 0..100), or 8-bit
        ``L8 = 255 L*/100``, ``u8 = 255 (u* + 134)/354``, ``v8 = 255 (v* + 140)/262``.
    code : int
        `COLOR_Luv2BGR`, `COLOR_Luv2RGB`, `COLOR_Luv2LBGR` or `COLOR_Luv2LRGB`.
    dst_cn : int, optional
        Output channels: 0 (or negative, as OpenCV) or 3 give 3; 4 appends an opaque alpha
        (255 or 1.0).

    Returns
    -------
    (H, W, 3) or (H, W, 4) ndarray, dtype of `img`
        RGB or BGR (linear light for the ``L`` codes), float in [0, 1] or 0..255.

    Raises
    ------
    TypeError
        If `img` is not uint8 or float32 (OpenCV rejects 16U and 64F here).
    ShapeError
        If `img` is not a non-empty (H, W, 3) array.
    ValueError
        If `code` is not one of the four codes, or `dst_cn` is 1, 2 or above 4.

    Notes
    -----
    Both float32 and uint8 are bit-exact with OpenCV 5.1 (uint8 on all 2^24 byte
    triples; module docstring). Float rows
    are split into 8-pixel blocks and a ``W % 8`` tail as OpenCV does, so the result of a
    float pixel depends on its column.

    Examples
    --------
    >>> white = np.array([[[255, 96, 136]]], np.uint8)
    >>> luv_inverse(white, COLOR_Luv2RGB).tolist()
    [[[254, 255, 255]]]
    >>> luv_inverse(white, COLOR_Luv2LRGB, dst_cn=4).tolist()
    [[[252, 254, 254, 255]]]
    >>> luv_inverse(np.array([[[100, 0, 0]]], np.float32), COLOR_Luv2BGR).tolist()
    [[[0.9999998807907104, 1.0, 1.0]]]
    """
    code = int(code)
    if code not in _KIND:
        raise ValueError(f"code must be one of the Luv -> RGB codes {sorted(_KIND)}, got {code}")
    img = check_array(img, "img", dtypes=_DTYPES, ndim=3)
    if img.shape[2] != 3:
        raise ShapeError(f"img must have 3 channels (L*, u*, v*), got shape {img.shape}")
    dst_cn = int(dst_cn)
    if dst_cn > 0 and dst_cn not in (3, 4):
        raise ValueError(f"dst_cn must be 0, 3 or 4 for cvtColor code {code}, got {dst_cn}")
    bgr, srgb = _KIND[code]
    out = _luv_to_rgb8(img, srgb) if img.dtype == np.uint8 else _luv_to_rgb32(img, srgb)
    if bgr:
        out = out[..., ::-1]
    if dst_cn == 4:
        top = 255 if out.dtype == np.uint8 else 1
        out = np.concatenate([out, np.full((*out.shape[:2], 1), top, out.dtype)], -1)
    return np.ascontiguousarray(out)
