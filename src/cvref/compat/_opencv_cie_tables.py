"""OpenCV's CIE tables, splines and fixed-point helpers, shared by the XYZ/Lab and Luv codes.

Everything here was measured by calling OpenCV as a black box (the oracle notes
``docs/oracle-notes/opencv-xyz-lab.md``, ``opencv-luv.md`` and ``opencv-luv-inverse.md``
hold the probes): the sRGB matrices and D65 white OpenCV uses, the 33**3 table of the
float32 sRGB -> Lab path with the entries where OpenCV's SoftFloat rounds differently,
the natural cubic splines (cube root, sRGB encoding) solved in float32, and CV_DESCALE.
The kernels that use them are `cvref.compat._opencv_lab` (XYZ, Lab),
`cvref.compat._opencv_luv` and `cvref.compat._opencv_luv_inverse` (Luv).
"""

from __future__ import annotations

import functools

import numpy as np
from numpy.typing import NDArray

from cvref._core.fma import fma32

_F32 = np.float32

# sRGB (D65) matrices and white point of OpenCV's XYZ, Lab and Luv codes
_M = np.array(
    [[0.412453, 0.357580, 0.180423], [0.212671, 0.715160, 0.072169], [0.019334, 0.119193, 0.950227]]
)
_M_INV = np.array(
    [
        [3.240479, -1.53715, -0.498535],
        [-0.969256, 1.875991, 0.041556],
        [0.055648, -0.204043, 1.057311],
    ]
)
_WHITE = np.array([0.950456, 1.0, 1.088754])
_LAB_THRESHOLD = 216 / 24389  # (6/29)**3
_LAB_SLOPE = 841 / 108  # (29/6)**2 / 3
_LAB_KAPPA = 24389 / 27

# (blue, green, red, channel, OpenCV value) of the 33**3 table entries where OpenCV's
# SoftFloat pow/cbrt rounds differently from the float32 formula (each by 1).
_LUT_FIXES = (
    (1, 12, 25, 2, 11996),
    (1, 23, 1, 1, 3924),
    (1, 24, 16, 0, 11604),
    (2, 21, 21, 0, 10905),
    (2, 25, 7, 2, 12542),
    (4, 21, 2, 0, 9808),
    (4, 26, 21, 1, 5986),
    (5, 6, 7, 1, 8323),
    (5, 29, 31, 2, 13574),
    (7, 6, 25, 0, 7376),
    (8, 8, 23, 2, 9890),
    (8, 14, 0, 1, 5666),
    (9, 16, 22, 2, 10572),
    (9, 22, 29, 2, 11963),
    (9, 30, 26, 0, 14686),
    (10, 18, 5, 1, 5372),
    (11, 8, 28, 1, 12188),
    (12, 14, 7, 0, 7046),
    (12, 22, 30, 1, 9153),
    (13, 32, 21, 1, 4936),
    (14, 9, 27, 1, 11959),
    (14, 11, 31, 1, 12181),
    (14, 28, 15, 2, 11086),
    (15, 4, 22, 1, 12155),
    (15, 26, 12, 1, 4954),
    (15, 30, 29, 0, 15030),
    (16, 14, 17, 0, 8154),
    (16, 29, 31, 1, 7681),
    (17, 3, 32, 1, 13515),
    (17, 18, 12, 1, 7040),
    (17, 23, 11, 0, 11120),
    (17, 25, 20, 1, 6603),
    (18, 32, 27, 1, 6263),
    (19, 8, 28, 0, 8781),
    (19, 17, 26, 1, 10085),
    (20, 13, 32, 1, 12192),
    (20, 17, 17, 1, 8516),
    (20, 31, 6, 0, 14227),
    (21, 2, 19, 1, 12485),
    (21, 13, 29, 2, 7553),
    (22, 25, 25, 1, 7927),
    (22, 27, 4, 1, 4867),
    (23, 20, 15, 0, 10420),
    (23, 20, 27, 0, 11704),
    (24, 8, 2, 2, 3702),
    (24, 15, 2, 1, 8175),
    (24, 15, 15, 0, 8684),
    (24, 23, 8, 0, 11244),
    (24, 27, 9, 1, 5405),
    (25, 18, 25, 2, 6880),
    (25, 22, 28, 2, 7843),
    (25, 30, 17, 1, 5684),
    (26, 12, 8, 0, 7221),
    (27, 16, 28, 2, 6315),
    (27, 23, 14, 0, 11646),
    (28, 5, 23, 2, 4155),
    (28, 30, 21, 1, 6558),
    (29, 3, 9, 1, 12699),
    (29, 3, 13, 1, 12837),
    (29, 7, 10, 1, 11954),
    (29, 25, 19, 2, 6859),
    (30, 8, 1, 1, 11583),
    (30, 24, 11, 0, 12013),
    (30, 26, 28, 2, 7318),
    (31, 3, 31, 2, 4454),
    (31, 7, 16, 1, 12588),
    (31, 18, 0, 0, 9584),
    (31, 22, 0, 1, 7419),
    (31, 28, 20, 1, 7272),
    (32, 1, 15, 1, 13420),
)


def _descale(x: NDArray, n: int) -> NDArray:
    """``(x + 2**(n-1)) >> n`` with a flooring shift: OpenCV's CV_DESCALE."""
    return (x + (1 << (n - 1))) >> n


def _clip01(x: NDArray[np.float32]) -> NDArray[np.float32]:
    """Clip to [0, 1] as OpenCV's float Lab kernels do: NaN becomes 1."""
    return np.where(np.isnan(x), _F32(1), np.clip(x, _F32(0), _F32(1)))


def _srgb_decode(x: NDArray) -> NDArray[np.float64]:
    x = np.asarray(x, np.float64)
    return np.where(x <= 0.04045, x / 12.92, ((x + 0.055) / 1.055) ** 2.4)


def _srgb_encode(x: NDArray) -> NDArray[np.float64]:
    x = np.asarray(x, np.float64)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.abs(x) ** (1 / 2.4) - 0.055)


def lab_f32(t: NDArray[np.float32]) -> NDArray[np.float32]:
    """OpenCV's float32 Lab f: the float32-rounded cube root above (6/29)**3, the linear
    piece ``t f32(841/108) + f32(16/116)`` (unfused) at and below it."""
    return np.where(
        t > _F32(_LAB_THRESHOLD),
        np.cbrt(t.astype(np.float64)).astype(_F32),
        t * _F32(_LAB_SLOPE) + _F32(16 / 116),
    )


@functools.cache
def _lab_lut33() -> NDArray[np.int32]:
    """The (blue, green, red, channel) 33**3 x 3 table of the float32 sRGB -> Lab path."""
    k = np.arange(33, dtype=_F32) / _F32(32)
    blue, green, red = np.meshgrid(k, k, k, indexing="ij")
    v = [_srgb_decode(c).astype(_F32) for c in (red, green, blue)]
    m = (_M / _WHITE[:, None]).astype(_F32)
    xyz = [(v[2] * m[i, 2] + v[1] * m[i, 1]) + v[0] * m[i, 0] for i in range(3)]
    threshold = _F32(_LAB_THRESHOLD)
    f = [lab_f32(t) for t in xyz]
    lightness = np.where(xyz[1] > threshold, _F32(116) * f[1] - _F32(16), _F32(_LAB_KAPPA) * xyz[1])
    a = _F32(500) * (f[0] - f[1])
    b = _F32(200) * (f[1] - f[2])
    planes = [lightness * _F32(16384 / 100), (a + _F32(128)) * _F32(64), (b + _F32(128)) * _F32(64)]
    lut = np.rint(np.stack(planes, -1)).astype(np.int32)
    for ib, ig, ir, channel, value in _LUT_FIXES:
        lut[ib, ig, ir, channel] = value
    return lut.reshape(-1, 3)


# OpenCV's cube-root spline nodes 7..691 (x_i = 1.5 i / 1024) relative to the correctly rounded
# float32 cube root: "0" equal, "-" one ulp below. Probed black-box (see the oracle notes):
# nodes 7..682 from inputs whose Y and Z (or Y and X) are exactly x_i and x_(i+1) (u = 0, so
# the b (a) output is 200 (500) times the node difference, exact in float32, and L gives the
# node itself), solved as one chain; nodes 683..691 fitted to near-white inputs.
_CBRT_NODE_OFFSETS = (
    "0--0---00----0-000000----0---------0-000000-000-00--0-------0-----0---0000000---"
    "--0-0--0-------00-000-00-000000000--0-0----000--0--0-0------00------00---0----00"
    "---00--0000--0000000000-000-0-0-000000000000000000-0-0-00-000000--0--000---0---0"
    "--0--0-0-0--------0-------0-0---0-------------00-------0-----000--0-------0-0---"
    "--0-00-0-00-0-0-0--0000-000--0-0000-000000000000-00000000000000000000000--00000-"
    "0000000-0000-000000000000-0-000--0--0000-000-0000---00000-0-----00---00-0-------"
    "----00--------------0-----------0----------------0------------------------------"
    "------00---00--0-0-000-00--000000--0-0000---0000000-0-000000-0000000000000000000"
    "000000000000000000000-000-----------0-000--00"
)


def _natural_spline(f: NDArray[np.float32]) -> NDArray[np.float32]:
    """(n, 4) float32 coefficients (c0..c3, in u = cell fraction) of the natural cubic spline
    through the n + 1 equally spaced values `f`, solved in float32 as OpenCV does.

    ``c2`` (= f''/2) from ``c2[i-1] + 4 c2[i] + c2[i+1] = 3 (f[i+1] - 2 f[i] + f[i-1])`` with
    ``c2[0] = c2[n] = 0`` (forward elimination with pivots ``1 / (4 - p)``, back substitution),
    ``c1 = f[i+1] - f[i] - (c2[i+1] + 2 c2[i]) / 3``, ``c3 = (c2[i+1] - c2[i]) / 3`` (divisions,
    not products with f32(1/3): those leave about 1e-4 of the LRGB2Lab values 1 ulp off).
    """
    n = f.size - 1
    pivot, rhs = np.zeros(n, _F32), np.zeros(n, _F32)
    for i in range(1, n):
        second = _F32(3) * (f[i + 1] - _F32(2) * f[i] + f[i - 1])
        pivot[i] = _F32(1) / (_F32(4) - pivot[i - 1])
        rhs[i] = (second - rhs[i - 1]) * pivot[i]
    tab = np.zeros((n, 4), _F32)
    c_next = _F32(0)
    for i in range(n - 1, -1, -1):
        c = rhs[i] - pivot[i] * c_next if i else _F32(0)
        b = f[i + 1] - f[i] - (c_next + c * _F32(2)) / _F32(3)
        tab[i] = (f[i], b, c, (c_next - c) / _F32(3))
        c_next = c
    return tab


def _spline_eval(x: NDArray[np.float32], tab: NDArray[np.float32], scale: float) -> NDArray:
    """The spline `tab` at ``u = x f32(scale)`` (cell ``floor(u)`` clamped to the table,
    unfused Horner in the fraction)."""
    scaled = x * _F32(scale)
    cell = np.clip(np.floor(scaled), 0, len(tab) - 1).astype(np.intp)
    frac = scaled - cell.astype(_F32)
    c = tab[cell]
    return ((c[..., 3] * frac + c[..., 2]) * frac + c[..., 1]) * frac + c[..., 0]


@functools.cache
def _cbrt_spline() -> NDArray[np.float32]:
    """(1024, 4) spline of the Lab f function at x_i = 1.5 i / 1024 (LRGB2Lab vector body).

    Nodes 0..6 (below 0.008856): ``fma(x_i, f32(841/108), f32(16/116))`` (the exact slope,
    fused); nodes 7..691: the float32 cube root with the probed offsets of
    `_CBRT_NODE_OFFSETS`; nodes 692..1024 (above every reachable value; they change the
    spline at x <= 1 by far less than an ulp): the cube root rounded toward zero.
    """
    x = np.arange(1025) * (1.5 / 1024)
    root = np.cbrt(x)
    nearest = root.astype(_F32)
    f = np.where(nearest > root, np.nextafter(nearest, _F32(0)), nearest)
    probed = nearest[7:692]
    below = np.frombuffer(_CBRT_NODE_OFFSETS.encode(), np.uint8) == ord("-")
    f[7:692] = np.where(below, np.nextafter(probed, _F32(0)), probed)
    f[:7] = fma32(x[:7].astype(_F32), _F32(_LAB_SLOPE), _F32(16 / 116))
    return _natural_spline(f)


@functools.cache
def _srgb_spline() -> NDArray[np.float32]:
    """(1024, 4) spline of the sRGB encoding at i / 1024 (the float Lab -> RGB output):
    nodes ``f32(enc(i / 1024))`` with the encoding in double."""
    return _natural_spline(_srgb_encode(np.arange(1025) / 1024).astype(_F32))
