"""``cv2.cvtColor`` for the CIE XYZ and L*a*b* codes (OpenCV 5.1, black-box emulation).

x0, x1, x2 are the source channels in memory order (``BGR*`` codes: x0 = B), M the
sRGB/D65 matrix [[0.412453, 0.357580, 0.180423], [0.212671, 0.715160, 0.072169],
[0.019334, 0.119193, 0.950227]], M^-1 = [[3.240479, -1.53715, -0.498535],
[-0.969256, 1.875991, 0.041556], [0.055648, -0.204043, 1.057311]], white
(0.950456, 1, 1.088754); ``DESC(x, n) = (x + 2**(n-1)) >> n`` (flooring shift); all
integer results saturate. 4-channel sources are accepted by the forward codes (alpha
ignored); outputs have 3 channels (4 with ``dst_cn=4`` on the inverse codes). 16U and
float64 raise TypeError for Lab, float64 for XYZ. IPP is not used by any of these codes
(results are identical with ``cv2.ipp.setUseIPP(False)``).

**Exact** (bit for bit on every test of ``tests/oracle/test_cvtcolor_cie.py``):

- XYZ 8U/16U forward: ``X = DESC(R 1689 + G 1465 + B 739, 12)``, Y (871, 2929, 296),
  Z (79, 488, 3892); inverse ``R = DESC(X 13273 - Y 6296 - Z 2042, 12)``,
  G (-3970, 7684, 170), B (228, -836, 4331). No gamma, no width dependence.
- XYZ 32F, both directions, with float32 coefficients k (M or M^-1, columns in memory
  order), unfused: columns ``j < 4 (W // 4)`` of each row take
  ``(x2 k2 + x1 k1) + x0 k0``, the last ``W % 4`` columns ``(x0 k0 + x1 k1) + x2 k2``.
  No clipping.
- Lab 8U forward (sRGB and linear codes): gamma table ``G[i] = RHE(2040 f32(dec(i/255)))``
  (linear codes ``8 i``), coefficients ``RHE(4096 M / white)``, cube-root table ``F`` of
  3072 entries in 2**15 units (``F[324] = 17745``), then
  ``L = DESC(296 fY - 1336934, 15)``, ``a = DESC(500 (fX - fY) + 2**22, 15)``,
  ``b = DESC(200 (fY - fZ) + 2**22, 15)`` with ``fX = F[DESC(sum G C, 12)]``.
- Lab 32F forward, sRGB codes: inputs clipped to [0, 1], ``ci = RHE(16384 c)``, a
  33**3 int16 table at (b, g, r) = k/32 holding ``RHE(16384 L/100)``,
  ``RHE(64 (a + 128))``, ``RHE(64 (b + 128))``, trilinear weights from 4 bits
  ``(ci >> 5) & 15`` of cell ``ci >> 9``, ``DESC(sum, 12)``; output ``i/16384*100`` and
  ``i/16384*256 - 128`` in float32. The table is the float32 formula (decoding in
  double rounded to float32, ``(v2 m2 + v1 m1) + v0 m0`` with m = M/white in float32,
  cube root in double rounded to float32) except 70 entries that OpenCV's SoftFloat
  rounds the other way; those are listed in ``_LUT_FIXES``. A NaN input channel counts as
  0 in the 8-pixel vector blocks of a row and as 1 in its ``W % 8`` tail.
- Lab 8U inverse (all 2^24 byte triples, every code), integer tables in 2**14 units:
  ``Y = RHE(2**14 y(L))`` and ``fY = RHE(2**14 (L* + 16) / 116)`` with ``L* = 100 L / 255``
  (y linear at L* <= 8); ``fX = fY + (a 2**14) // 500 - 4194`` (one exception: a = 69
  gives one more), ``fZ = fY - ((b 2**14) // 200 - 10484)``; f^-1(v) is ``trunc(108 v / 841) - 290``
  for v <= 3390 (C's truncating division) else ``((v v >> 14) v) >> 14``; then
  ``i = clip(DESC(sum RHE(4096 M^-1 white) (X, Y, Z), 14), 0, 4095)`` and the 4096-entry
  output table ``RHE(255 enc(i / 4096))`` (sRGB) or ``(255 i) >> 12`` (linear).
- Lab 32F inverse, every code and width: rows in blocks of 8 pixels and a ``W % 8`` tail.
  ``y = L / 903.3``, ``fy = 7.787 y + 16/116`` at ``L <= 8``, else ``fy = (L + 16) / 116``,
  ``y = fy**3``; ``fx = a / 500 + fy``, ``fz = fy - b / 200``; f^-1 ``f**3`` above
  f32(6/29), else ``(f - 16/116) / 7.787``; ``k = f32(M^-1 white)``; the blocks multiply by
  float32 reciprocals and sum ``(z k2 + y k1) + x k0``, the tail divides and sums
  ``(x k0 + y k1) + z k2`` (nothing fused); clip to [0, 1] (NaN gives 1); the sRGB codes
  then evaluate a float32 natural cubic spline of the encoding over 1024 intervals of
  [0, 1] (`_srgb_spline`).
- Lab 32F forward, linear codes, in the 8-pixel blocks: inputs clipped to [0, 1],
  ``(x2 m2 + x1 m1) + x0 m0``, f of every value from a natural cubic spline over 1024
  intervals of [0, 1.5] (`_cbrt_spline`: nodes 0..6 ``fma(x, 841/108, 16/116)``, nodes
  7..691 probed black-box, ``_CBRT_NODE_OFFSETS``), ``L = 903.3 Y`` at or below 0.008856.

**Not exact** (measured in ``tests/oracle/test_cvtcolor_cie.py``):

- Lab 32F forward, linear codes, the last ``W % 8`` pixels of a row: ``(x0 m0 + x1 m1) +
  x2 m2`` and the exact constants, exact except the cube root: OpenCV takes
  ``cv::cubeRoot``, which is not correctly rounded (it agrees with the correctly rounded
  cube root the model uses on 73-76% of arguments). Random images of widths 1..1001 in
  [-0.5, 1.5] (the test set): 84.4-84.9% of the values exact, max |d| 1.68e-4; widths
  divisible by 8: exact.

The inverse codes take ``dst_cn=4`` (OpenCV's ``dstCn``) and append an opaque alpha; the
forward codes ignore it, as OpenCV does.
"""

from __future__ import annotations

import functools

import numpy as np
from numpy.typing import NDArray

from cvref._core.errors import ShapeError
from cvref._core.fma import fma32
from cvref.compat._opencv_cie_tables import (
    _F32,
    _LAB_KAPPA,
    _LAB_SLOPE,
    _LAB_THRESHOLD,
    _M,
    _M_INV,
    _WHITE,
    _cbrt_spline,
    _clip01,
    _descale,
    _lab_lut33,
    _spline_eval,
    _srgb_decode,
    _srgb_encode,
    _srgb_spline,
    lab_f32,
)

__all__ = [
    "CODES",
    "COLOR_BGR2XYZ",
    "COLOR_RGB2XYZ",
    "COLOR_XYZ2BGR",
    "COLOR_XYZ2RGB",
    "FOUR_CHANNEL_CODES",
    "COLOR_BGR2Lab",
    "COLOR_LBGR2Lab",
    "COLOR_LRGB2Lab",
    "COLOR_Lab2BGR",
    "COLOR_Lab2LBGR",
    "COLOR_Lab2LRGB",
    "COLOR_Lab2RGB",
    "COLOR_RGB2Lab",
    "cvt_cie",
]

COLOR_BGR2XYZ, COLOR_RGB2XYZ, COLOR_XYZ2BGR, COLOR_XYZ2RGB = 32, 33, 34, 35
COLOR_BGR2Lab, COLOR_RGB2Lab, COLOR_Lab2BGR, COLOR_Lab2RGB = 44, 45, 56, 57
COLOR_LBGR2Lab, COLOR_LRGB2Lab, COLOR_Lab2LBGR, COLOR_Lab2LRGB = 74, 75, 78, 79

_XYZ_DTYPES = ("uint8", "uint16", "float32")
_LAB_DTYPES = ("uint8", "float32")
#: code -> (source channel count, accepted source dtype names)
CODES: dict[int, tuple[int, tuple[str, ...]]] = {
    **{c: (3, _XYZ_DTYPES) for c in (32, 33, 34, 35)},
    **{c: (3, _LAB_DTYPES) for c in (44, 45, 56, 57, 74, 75, 78, 79)},
}
#: codes that also take a 4-channel source (the alpha channel is ignored)
FOUR_CHANNEL_CODES = frozenset({32, 33, 44, 45, 74, 75})

# code -> (BGR memory order, sRGB gamma)
_XYZ_FORWARD = {32: True, 33: False}
_XYZ_INVERSE = {34: True, 35: False}
_LAB_FORWARD = {44: (True, True), 45: (False, True), 74: (True, False), 75: (False, False)}
_LAB_INVERSE = {56: (True, True), 57: (False, True), 78: (True, False), 79: (False, False)}

_XYZ_INT = np.array([[1689, 1465, 739], [871, 2929, 296], [79, 488, 3892]], np.int32)
_XYZ_INV_INT = np.array([[13273, -6296, -2042], [-3970, 7684, 170], [228, -836, 4331]], np.int32)
_LAB_THRESHOLD_OLD = 0.008856  # with 7.787 and 903.3: the float32 vector body of LRGB2Lab
# range of fX = fY + a offset and fZ = fY - b offset (2**14 units) on 8-bit input
_XZ_LOW, _XZ_HIGH = -8145, 26868


@functools.cache
def _lab8_tables() -> tuple[NDArray[np.int32], NDArray[np.int32], NDArray[np.int32]]:
    """(sRGB gamma table x 2040, Lab coefficients x 4096 (rows X, Y, Z; columns R, G, B),
    cube-root table x 2**15) of the 8-bit forward path."""
    x = np.arange(256, dtype=_F32) / _F32(255)
    gamma = np.rint(_F32(2040) * _srgb_decode(x).astype(_F32)).astype(np.int32)
    coeffs = np.rint(4096 * _M / _WHITE[:, None]).astype(np.int32)
    j = np.arange(3072, dtype=_F32)
    t = (_F32(1 / 2040) * j).astype(_F32)
    linear = fma32(t, _F32(_LAB_SLOPE), _F32(16 / 116))  # one fused multiply-add
    cube_root = np.cbrt(t.astype(np.float64)).astype(_F32)
    f = np.where(t < _F32(_LAB_THRESHOLD), linear, cube_root)
    cbrt_tab = np.rint(np.float64(32768) * f).astype(np.int32)
    cbrt_tab[324] = 17745  # OpenCV's SoftFloat cbrt is 1 ulp low here
    return gamma, coeffs, cbrt_tab


def _rgb(img: NDArray, bgr: bool) -> tuple[NDArray, NDArray, NDArray]:
    """(R, G, B) planes of a 3- or 4-channel source."""
    return (
        (img[..., 2], img[..., 1], img[..., 0]) if bgr else (img[..., 0], img[..., 1], img[..., 2])
    )


def _xyz_int(img: NDArray, bgr: bool) -> NDArray:
    r, g, b = (p.astype(np.int32) for p in _rgb(img, bgr))
    c = _XYZ_INT
    planes = [_descale(r * c[i, 0] + g * c[i, 1] + b * c[i, 2], 12) for i in range(3)]
    return np.clip(np.stack(planes, -1), 0, np.iinfo(img.dtype).max).astype(img.dtype)


def _xyz_inverse_int(img: NDArray, bgr: bool) -> NDArray:
    x, y, z = (img[..., i].astype(np.int32) for i in range(3))
    c = _XYZ_INV_INT
    planes = [_descale(x * c[i, 0] + y * c[i, 1] + z * c[i, 2], 12) for i in range(3)]
    out = np.stack(planes[::-1] if bgr else planes, -1)
    return np.clip(out, 0, np.iinfo(img.dtype).max).astype(img.dtype)


def _matrix32(img: NDArray, k: NDArray[np.float32]) -> NDArray[np.float32]:
    """``k @ x`` per pixel in float32 with OpenCV's vector-body / row-tail summation order."""
    x0, x1, x2 = img[..., 0], img[..., 1], img[..., 2]
    body = [(x2 * k[i, 2] + x1 * k[i, 1]) + x0 * k[i, 0] for i in range(3)]
    out = np.stack(body, -1)
    tail = 4 * (img.shape[1] // 4)
    if tail < img.shape[1]:
        t0, t1, t2 = x0[:, tail:], x1[:, tail:], x2[:, tail:]
        out[:, tail:] = np.stack(
            [(t0 * k[i, 0] + t1 * k[i, 1]) + t2 * k[i, 2] for i in range(3)], -1
        )
    return out


def _lab8(img: NDArray, bgr: bool, srgb: bool) -> NDArray[np.uint8]:
    gamma, c, cbrt_tab = _lab8_tables()
    lin = gamma if srgb else np.arange(256, dtype=np.int32) * 8
    r, g, b = (lin[p] for p in _rgb(img, bgr))
    fx, fy, fz = (cbrt_tab[_descale(r * c[i, 0] + g * c[i, 1] + b * c[i, 2], 12)] for i in range(3))
    lightness = _descale(296 * fy - 1336934, 15)
    a = _descale(500 * (fx - fy) + (128 << 15), 15)
    bb = _descale(200 * (fy - fz) + (128 << 15), 15)
    return np.clip(np.stack([lightness, a, bb], -1), 0, 255).astype(np.uint8)


def _lab32_interpolated(img: NDArray, bgr: bool) -> NDArray[np.float32]:
    lut = _lab_lut33()
    r, g, b = _rgb(img, bgr)
    # NaN: 1 in the row tail (W % 8 pixels), 0 in the 8-pixel vector blocks
    nan_value = np.where(np.arange(img.shape[1]) < 8 * (img.shape[1] // 8), _F32(0), _F32(1))
    with np.errstate(invalid="ignore"):
        ci = [
            np.rint(np.where(np.isnan(p), nan_value, _clip01(p)) * _F32(16384)).astype(np.int32)
            for p in (b, g, r)
        ]
    cell = [c >> 9 for c in ci]
    frac = [(c >> 5) & 15 for c in ci]
    acc = np.zeros((*r.shape, 3), np.int32)
    for db in (0, 1):
        wb = frac[0] if db else 16 - frac[0]
        ib = np.minimum(cell[0] + db, 32) * 1089
        for dg in (0, 1):
            wg = wb * (frac[1] if dg else 16 - frac[1])
            ig = ib + np.minimum(cell[1] + dg, 32) * 33
            for dr in (0, 1):
                w = wg * (frac[2] if dr else 16 - frac[2])
                acc += w[..., None] * lut[ig + np.minimum(cell[2] + dr, 32)]
    i = _descale(acc, 12).astype(_F32) / _F32(16384)
    return np.stack(
        [
            i[..., 0] * _F32(100),
            i[..., 1] * _F32(256) - _F32(128),
            i[..., 2] * _F32(256) - _F32(128),
        ],
        -1,
    )


def _lab32_direct(img: NDArray, bgr: bool) -> NDArray[np.float32]:
    """Linear RGB (clipped to [0, 1]) -> Lab in float32.

    Blocks of 8 pixels (columns ``j < 8 (W // 8)``): ``(x2 m2 + x1 m1) + x0 m0``, then f from
    the cubic spline of `_cbrt_spline` for every value and ``L = 903.3 Y`` at or below
    0.008856. The last ``W % 8`` pixels: ``(x0 m0 + x1 m1) + x2 m2``, the correctly rounded cube
    root (OpenCV's cv::cubeRoot is not) and the exact constants.
    """
    m = (_M / _WHITE[:, None]).astype(_F32)
    if bgr:
        m = m[:, ::-1]
    with np.errstate(invalid="ignore", over="ignore"):
        clipped = _clip01(img[..., :3])  # OpenCV clips here too
        x0, x1, x2 = clipped[..., 0], clipped[..., 1], clipped[..., 2]
        xyz = [(x0 * m[i, 0] + x1 * m[i, 1]) + x2 * m[i, 2] for i in range(3)]
        threshold = _F32(_LAB_THRESHOLD)
        f = [lab_f32(t) for t in xyz]
        lightness = np.where(
            xyz[1] > threshold, _F32(116) * f[1] - _F32(16), _F32(_LAB_KAPPA) * xyz[1]
        )
        out = np.stack([lightness, _F32(500) * (f[0] - f[1]), _F32(200) * (f[1] - f[2])], -1)
        body = 8 * (img.shape[1] // 8)
        if body:
            c0, c1, c2 = x0[:, :body], x1[:, :body], x2[:, :body]
            xyz = [(c2 * m[i, 2] + c1 * m[i, 1]) + c0 * m[i, 0] for i in range(3)]
            tab = _cbrt_spline()
            f = [_spline_eval(t, tab, 1024 / 1.5) for t in xyz]
            old = _F32(_LAB_THRESHOLD_OLD)
            lightness = np.where(xyz[1] > old, _F32(116) * f[1] - _F32(16), _F32(903.3) * xyz[1])
            out[:, :body] = np.stack(
                [lightness, _F32(500) * (f[0] - f[1]), _F32(200) * (f[1] - f[2])], -1
            )
        return out


def _lab_to_xyz(
    lightness: NDArray[np.float32], a: NDArray[np.float32], b: NDArray[np.float32], *, body: bool
) -> tuple[NDArray, NDArray, NDArray]:
    """(X/Xn, Y, Z/Zn) in float32 as OpenCV's float Lab -> RGB kernel computes them.

    Vector body (``body=True``) multiplies by the float32 reciprocals 1/116, 1/500, 1/200,
    1/903.3 and 1/7.787, the row tail divides by 116, 500, 200, 903.3 and 7.787. Both: at
    ``L <= 8`` ``y = L / 903.3`` and ``fy = y 7.787 + 16/116``, else ``fy = (L + 16) / 116``
    and ``y = fy fy fy``; ``fx = a / 500 + fy``, ``fz = fy - b / 200``; f^-1 is ``f f f``
    above f32(6/29), else ``(f - 16/116) / 7.787``. Nothing is fused.
    """
    if body:

        def divide(x: NDArray, d: float) -> NDArray:
            return x * _F32(1 / d)
    else:

        def divide(x: NDArray, d: float) -> NDArray:
            return x / _F32(d)

    y_low = divide(lightness, 903.3)
    fy_high = divide(lightness + _F32(16), 116)
    high = lightness > _F32(8)
    fy = np.where(high, fy_high, y_low * _F32(7.787) + _F32(16 / 116))
    y = np.where(high, fy_high * fy_high * fy_high, y_low)

    def finv(f: NDArray) -> NDArray:
        return np.where(f > _F32(6 / 29), f * f * f, divide(f - _F32(16 / 116), 7.787))

    return finv(divide(a, 500) + fy), y, finv(fy - divide(b, 200))


def _lab32_inverse(img: NDArray, bgr: bool, srgb: bool) -> NDArray[np.float32]:
    """Float32 Lab -> (linear or sRGB) RGB: 8-pixel vector blocks and a ``W % 8`` row tail.

    ``k = f32(M^-1 white)``; body ``(z k2 + y k1) + x k0``, tail ``(x k0 + y k1) + z k2``;
    clipped to [0, 1]; sRGB output from the 1024-interval spline `_srgb_spline`.
    """
    k = (_M_INV * _WHITE[None, :]).astype(_F32)
    lightness, a, b = img[..., 0], img[..., 1], img[..., 2]
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        x, y, z = _lab_to_xyz(lightness, a, b, body=False)
        rgb = np.stack([(x * k[i, 0] + y * k[i, 1]) + z * k[i, 2] for i in range(3)], -1)
        body = 8 * (img.shape[1] // 8)
        if body:
            x, y, z = _lab_to_xyz(lightness[:, :body], a[:, :body], b[:, :body], body=True)
            planes = [(z * k[i, 2] + y * k[i, 1]) + x * k[i, 0] for i in range(3)]
            rgb[:, :body] = np.stack(planes, -1)
        rgb = _clip01(rgb)
        if srgb:
            rgb = _spline_eval(rgb, _srgb_spline(), 1024)
        return rgb[..., ::-1] if bgr else rgb


@functools.cache
def _lab8_inverse_tables() -> tuple[NDArray[np.int64], ...]:
    """The integer tables of the 8-bit Lab -> RGB path (all in 2**14 units).

    (Y by L8, fY by L8, a8 -> fX offset, b8 -> fZ offset, f^-1 on the f range
    ``_XZ_LOW..`` with the linear segment at or below 3390, the 12-bit matrix with the
    white folded in, the sRGB and linear output tables on the 12-bit index).
    """
    lightness = np.arange(256) * (100 / 255)
    fy = (lightness + 16) / 116
    y = np.where(lightness <= 8, lightness / _LAB_KAPPA, fy**3)
    y_tab, fy_tab = (np.rint(t * 16384).astype(np.int64) for t in (y, fy))
    code = np.arange(256, dtype=np.int64)
    a_tab = (code << 14) // 500 - 4194
    a_tab[69] += 1  # measured: OpenCV's entry is one above the rest of the pattern
    b_tab = (code << 14) // 200 - 10484
    f = np.arange(_XZ_LOW, _XZ_HIGH + 1, dtype=np.int64)
    # (f - 16/116) 108/841 with C's truncating division, and f**3 truncated twice
    truncated = np.abs(f * 108) // 841
    linear = np.where(f < 0, -truncated, truncated) - 290
    xz_tab = np.where(f <= 3390, linear, ((f * f) >> 14) * f >> 14)
    coeffs = np.rint(_M_INV * _WHITE[None, :] * 4096).astype(np.int64)
    index = np.arange(4096)
    srgb = np.rint(255 * _srgb_encode(index / 4096)).astype(np.uint8)
    return y_tab, fy_tab, a_tab, b_tab, xz_tab, coeffs, srgb, ((index * 255) >> 12).astype(np.uint8)


def _lab8_inverse(img: NDArray, bgr: bool, srgb: bool) -> NDArray[np.uint8]:
    y_tab, fy_tab, a_tab, b_tab, xz_tab, coeffs, srgb_tab, lin_tab = _lab8_inverse_tables()
    lightness, a, b = img[..., 0], img[..., 1], img[..., 2]
    fy = fy_tab[lightness]
    x, y, z = xz_tab[fy + a_tab[a] - _XZ_LOW], y_tab[lightness], xz_tab[fy - b_tab[b] - _XZ_LOW]
    planes = [np.clip(_descale(x * c[0] + y * c[1] + z * c[2], 14), 0, 4095) for c in coeffs]
    tab = srgb_tab if srgb else lin_tab
    return tab[np.stack(planes[::-1] if bgr else planes, -1)]


def cvt_cie(img: NDArray, code: int, *, dst_cn: int = 0) -> NDArray:
    """``cv2.cvtColor(img, code, dstCn=dst_cn)`` for the XYZ and Lab codes.

    Parameters
    ----------
    img : (H, W, C) ndarray of uint8, uint16 or float32
        Non-empty source; C = 3, or 4 for the codes in `FOUR_CHANNEL_CODES`.
    code : int
        One of the keys of `CODES`.
    dst_cn : int, optional
        Output channels of the inverse codes (XYZ2*, Lab2*): 0 (or negative) or 3 give 3,
        4 appends an opaque alpha (255, 65535 or 1.0). Ignored by the forward codes, as
        OpenCV ignores it.

    Returns
    -------
    (H, W, 3) or (H, W, 4) ndarray, dtype of `img`

    Raises
    ------
    TypeError
        If the dtype is not one OpenCV accepts for `code` (16U for Lab, float64).
    ShapeError
        If the channel count does not fit `code`.
    ValueError
        If `code` is not an XYZ or Lab code, or `dst_cn` is not 0, 3 or 4 for an inverse code.

    Examples
    --------
    >>> white = np.full((1, 1, 3), 255, np.uint8)
    >>> cvt_cie(white, COLOR_RGB2Lab).tolist()
    [[[255, 128, 128]]]
    >>> cvt_cie(white, COLOR_RGB2XYZ).tolist()
    [[[242, 255, 255]]]
    >>> cvt_cie(np.array([[[255, 128, 128]]], np.uint8), COLOR_Lab2RGB, dst_cn=4).tolist()
    [[[255, 255, 255, 255]]]
    """
    code = int(code)
    if code not in CODES:
        raise ValueError(f"code must be an XYZ or Lab cvtColor code ({sorted(CODES)}), got {code}")
    channels, dtypes = CODES[code]
    if img.dtype.name not in dtypes:
        raise TypeError(f"cvtColor code {code} takes {' or '.join(dtypes)}, got {img.dtype}")
    allowed = (3, 4) if code in FOUR_CHANNEL_CODES else (channels,)
    if img.ndim != 3 or img.shape[2] not in allowed:
        want = " or ".join(str(n) for n in allowed)
        raise ShapeError(f"cvtColor code {code} needs a {want}-channel src, got shape {img.shape}")
    inverse = code in _XYZ_INVERSE or code in _LAB_INVERSE
    dst_cn = int(dst_cn)
    if inverse and dst_cn not in (3, 4) and dst_cn > 0:
        raise ValueError(f"dst_cn must be 0, 3 or 4 for cvtColor code {code}, got {dst_cn}")
    out = _convert(img, code)
    if inverse and dst_cn == 4:
        top = 1 if out.dtype == np.float32 else np.iinfo(out.dtype).max
        out = np.concatenate([out, np.full((*out.shape[:2], 1), top, out.dtype)], -1)
    return out


def _convert(img: NDArray, code: int) -> NDArray:
    floating = img.dtype == np.float32
    if code in _XYZ_FORWARD:
        bgr = _XYZ_FORWARD[code]
        if not floating:
            return _xyz_int(img, bgr)
        k = _M.astype(_F32)
        with np.errstate(invalid="ignore", over="ignore"):
            return _matrix32(img, k[:, ::-1] if bgr else k)
    if code in _XYZ_INVERSE:
        bgr = _XYZ_INVERSE[code]
        if not floating:
            return _xyz_inverse_int(img, bgr)
        k = _M_INV.astype(_F32)
        with np.errstate(invalid="ignore", over="ignore"):
            return _matrix32(img, k[::-1] if bgr else k)
    if code in _LAB_FORWARD:
        bgr, srgb = _LAB_FORWARD[code]
        if not floating:
            return _lab8(img, bgr, srgb)
        return _lab32_interpolated(img, bgr) if srgb else _lab32_direct(img, bgr)
    bgr, srgb = _LAB_INVERSE[code]
    return _lab32_inverse(img, bgr, srgb) if floating else _lab8_inverse(img, bgr, srgb)
