"""CIE XYZ, L*a*b*, L*u*v* and colour difference (Delta E)."""

from __future__ import annotations

from functools import cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.docs import fill_docs
from cvref._core.validate import check_choice
from cvref.color._common import (
    BAND_PIXELS,
    colour_image,
    float_type,
    map_pixels,
    pixel_bands,
    unit_scale,
)

__all__ = [
    "WHITES",
    "delta_e",
    "lab_to_rgb",
    "lab_to_xyz",
    "luv_to_xyz",
    "rgb_to_lab",
    "rgb_to_xyz",
    "xyz_to_lab",
    "xyz_to_luv",
    "xyz_to_rgb",
]

#: CIE 1931 2-degree chromaticities (x, y) of the named whites.
WHITES: dict[str, tuple[float, float]] = {"D65": (0.3127, 0.3290), "D50": (0.3457, 0.3585)}
_SRGB_PRIMARIES = ((0.64, 0.33), (0.30, 0.60), (0.15, 0.06))
_EPSILON = 216 / 24389  # (6/29)**3
_KAPPA = 24389 / 27  # (29/3)**3


def white_xyz(white: str | tuple[float, float, float]) -> NDArray[np.float64]:
    """XYZ (Y = 1) of a named white ("D65", "D50") or an explicit (X, Y, Z)."""
    if isinstance(white, str):
        x, y = WHITES[check_choice(white, "white", WHITES)]
        return np.array([x / y, 1.0, (1 - x - y) / y])
    xyz = np.asarray(white, dtype=np.float64)
    if xyz.shape != (3,) or not np.all(np.isfinite(xyz)) or np.any(xyz <= 0):
        raise ValueError(f"white must be 'D65', 'D50' or three positive numbers, got {white!r}")
    return xyz


@cache
def srgb_matrix() -> NDArray[np.float64]:
    """The linear-sRGB -> XYZ matrix, derived from the primaries and D65 (IEC 61966-2-1)."""
    xy = np.array(_SRGB_PRIMARIES)
    columns = np.stack([xy[:, 0] / xy[:, 1], np.ones(3), (1 - xy[:, 0] - xy[:, 1]) / xy[:, 1]])
    scale = np.linalg.solve(columns, white_xyz("D65"))
    return columns * scale


@cache
def _inverse_srgb_matrix() -> NDArray[np.float64]:
    return np.linalg.inv(srgb_matrix())


def _order(channel_order: str) -> tuple[int, int, int]:
    """Memory channel of R, G and B."""
    check_choice(channel_order, "channel_order", ("rgb", "bgr"))
    return (0, 1, 2) if channel_order == "rgb" else (2, 1, 0)


def _row(matrix: NDArray, i: int, planes: list[NDArray]) -> NDArray:
    """Row `i` of a 3 x 3 product, plane-wise (no threaded BLAS on tiny products)."""
    return matrix[i, 0] * planes[0] + matrix[i, 1] * planes[1] + matrix[i, 2] * planes[2]


@cache
def _decode_table(dtype: np.dtype) -> NDArray[np.float64]:
    """Linear value of every code of an integer dtype (the same formula, tabulated)."""
    top = unit_scale(dtype)
    return _decode(np.arange(int(top) + 1) / top)


def _linear_planes(
    block: NDArray, dtype: np.dtype, decode: bool, order: tuple[int, int, int]
) -> list[NDArray]:
    """(R, G, B) float64 planes of a block, scaled to [0, 1] and decoded if asked."""
    if dtype.kind != "f":
        if decode:
            return [_decode_table(dtype).take(block[:, j]) for j in order]
        return [np.divide(block[:, j], unit_scale(dtype)) for j in order]
    planes = [block[:, j].astype(np.float64) for j in order]
    return [_decode(p) for p in planes] if decode else planes


def _decode(x: NDArray) -> NDArray:
    """sRGB decoding of a float64 array, in place (`srgb_to_linear`'s formula)."""
    low = x <= 0.04045
    linear = x / 12.92
    np.maximum(x, 0.04045, out=x)
    x += 0.055
    x /= 1.055
    with np.errstate(invalid="ignore"):
        np.power(x, 2.4, out=x)
    np.copyto(x, linear, where=low)
    return x


def _encode(x: NDArray) -> NDArray:
    """sRGB encoding of a float64 array, in place (`linear_to_srgb`'s formula)."""
    low = x <= 0.0031308
    linear = 12.92 * x
    np.maximum(x, 0.0031308, out=x)
    np.power(x, 1 / 2.4, out=x)
    x *= 1.055
    x -= 0.055
    np.copyto(x, linear, where=low)
    return x


def rgb_to_xyz(
    image: ArrayLike, *, transfer: str | None = "srgb", channel_order: str = "rgb"
) -> NDArray:
    """CIE XYZ (D65, Y of white = 1) from sRGB.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
        sRGB image; integers are scaled to [0, 1].
    transfer : {"srgb", None}, optional
        Decode the sRGB transfer function first (default) or treat the values as
        linear already.
    channel_order : {"rgb", "bgr"}, optional

    Returns
    -------
    (..., 3) ndarray of float64 (float32 for float32 input)

    Notes
    -----
    The matrix is derived from the sRGB primaries and the D65 white (x, y) =
    (0.3127, 0.3290), as colour-science does; OpenCV and scikit-image use the
    rounded Rec. 709 matrix (0.412453, 0.357580, ...) and OpenCV does not linearise.

    Examples
    --------
    >>> rgb_to_xyz(np.array([1.0, 1.0, 1.0])).round(6).tolist()
    [0.950456, 1.0, 1.089058]
    """
    img = colour_image(image, channels=(3,))
    order = _order(channel_order)
    if transfer is not None:
        check_choice(transfer, "transfer", ("srgb",))
    out_type = float_type(img.dtype)
    matrix = srgb_matrix()

    def kernel(block: NDArray, out: NDArray) -> None:
        planes = _linear_planes(block, img.dtype, transfer is not None, order)
        for i in range(3):
            out[:, i] = _row(matrix, i, planes)

    return pixel_bands(img, kernel, out_type)


def xyz_to_rgb(
    xyz: ArrayLike, *, transfer: str | None = "srgb", channel_order: str = "rgb"
) -> NDArray:
    """sRGB from CIE XYZ (D65), the inverse of `rgb_to_xyz`; not clipped.

    Parameters
    ----------
    xyz : (..., 3) ndarray of float32 or float64
    transfer : {"srgb", None}, optional
    channel_order : {"rgb", "bgr"}, optional

    Returns
    -------
    (..., 3) ndarray, float dtype of `xyz`; values outside [0, 1] are out of gamut.

    Examples
    --------
    >>> xyz_to_rgb(np.array([0.950456, 1.0, 1.089058])).round(5).tolist()
    [1.0, 1.0, 1.0]
    """
    v = colour_image(xyz, "xyz", channels=(3,))
    if transfer is not None:
        check_choice(transfer, "transfer", ("srgb",))
    order = _order(channel_order)
    inverse = _inverse_srgb_matrix()

    def kernel(block: NDArray, out: NDArray) -> None:
        planes = [block[:, i].astype(np.float64) for i in range(3)]
        for i, j in enumerate(order):
            rgb = _row(inverse, j, planes)
            out[:, i] = _encode(rgb) if transfer is not None else rgb

    return pixel_bands(v, kernel, float_type(v.dtype))


_WHITE = """white : {"D65", "D50"} or (Xn, Yn, Zn), optional
        Reference white (2-degree observer, from its chromaticity)."""


def _white_input(
    values: ArrayLike, name: str, white: str | tuple[float, float, float]
) -> tuple[NDArray, NDArray, np.dtype]:
    """The checked (..., 3) input `name`, the XYZ of `white` and the float dtype of the result."""
    arr = colour_image(values, name, channels=(3,))
    return arr, white_xyz(white), float_type(arr.dtype)


def _f(t: NDArray) -> NDArray:
    """The CIE f of a float64 array, in place: cbrt above epsilon, linear below."""
    t = np.asarray(t, dtype=np.float64)
    low = np.logical_not(t > _EPSILON)
    linear = _KAPPA * t
    linear += 16
    linear /= 116
    np.cbrt(t, out=t)
    np.copyto(t, linear, where=low)
    return t


def _f_inv(f: NDArray) -> NDArray:
    """The inverse of `_f`, in place."""
    f = np.asarray(f, dtype=np.float64)
    cube = f**3
    high = cube > _EPSILON
    f *= 116
    f -= 16
    f /= _KAPPA
    np.copyto(f, cube, where=high)
    return f


def _lab_planes(t: list[NDArray], out: NDArray) -> None:
    """L*, a*, b* from the white-relative X/Xn, Y/Yn, Z/Zn planes (consumed)."""
    fx, fy, fz = (_f(p) for p in t)
    out[:, 0] = 116 * fy - 16
    fx -= fy
    fx *= 500
    out[:, 1] = fx
    fz -= fy
    fz *= -200
    out[:, 2] = fz


def _xyz_planes(lab: NDArray, white: NDArray) -> list[NDArray]:
    """X, Y, Z float64 planes from a block of L*a*b*."""
    lum, a, b = (lab[:, i].astype(np.float64) for i in range(3))
    fy = lum
    fy += 16
    fy /= 116
    fx = a / 500 + fy
    fz = fy - b / 200
    planes = [_f_inv(fx), _f_inv(fy), _f_inv(fz)]
    for p, w in zip(planes, white, strict=True):
        p *= w
    return planes


def xyz_to_lab(xyz: ArrayLike, *, white: str | tuple[float, float, float] = "D65") -> NDArray:
    """CIE 1976 L*a*b* from XYZ: ``L = 116 f(Y/Yn) - 16``, ``a = 500 (f(X/Xn) - f(Y/Yn))``,
    ``b = 200 (f(Y/Yn) - f(Z/Zn))``.

    Parameters
    ----------
    xyz : (..., 3) ndarray of float32 or float64
        XYZ with Y of white = 1.
    %(white)s

    Returns
    -------
    (..., 3) ndarray, float dtype of `xyz`; L* in 0..100 for Y in [0, 1].

    Notes
    -----
    ``f(t) = cbrt(t)`` above ``epsilon = 216/24389``, else ``(kappa t + 16) / 116`` with
    ``kappa = 24389/27`` (the exact CIE constants, as OpenCV and colour-science;
    scikit-image uses 0.008856 and 7.787, conformance entry ``xyz_to_lab/skimage``).

    References
    ----------
    .. [1] CIE 015:2018, Colorimetry, 4th ed., section 8.2.1.

    Examples
    --------
    >>> xyz_to_lab(np.array([0.950456, 1.0, 1.089058])).round(4).tolist()
    [100.0, 0.0, -0.0]
    """
    v, wn, out_type = _white_input(xyz, "xyz", white)

    def kernel(block: NDArray, out: NDArray) -> None:
        _lab_planes([block[:, i] / wn[i] for i in range(3)], out)

    return pixel_bands(v, kernel, out_type)


def lab_to_xyz(lab: ArrayLike, *, white: str | tuple[float, float, float] = "D65") -> NDArray:
    """XYZ from CIE L*a*b*, the exact inverse of `xyz_to_lab`.

    Parameters
    ----------
    lab : (..., 3) ndarray of float32 or float64
    %(white)s

    Returns
    -------
    (..., 3) ndarray, float dtype of `lab`

    Examples
    --------
    >>> lab_to_xyz(np.array([100.0, 0.0, 0.0])).round(6).tolist()
    [0.950456, 1.0, 1.089058]
    """
    v, wn, out_type = _white_input(lab, "lab", white)

    def kernel(block: NDArray, out: NDArray) -> None:
        for i, p in enumerate(_xyz_planes(block, wn)):
            out[:, i] = p

    return pixel_bands(v, kernel, out_type)


def _uv(xyz: NDArray) -> tuple[NDArray, NDArray]:
    d = xyz[..., 0] + 15 * xyz[..., 1] + 3 * xyz[..., 2]
    safe = np.where(d > 0, d, 1.0)
    return (
        np.where(d > 0, 4 * xyz[..., 0] / safe, 0.0),
        np.where(d > 0, 9 * xyz[..., 1] / safe, 0.0),
    )


def xyz_to_luv(xyz: ArrayLike, *, white: str | tuple[float, float, float] = "D65") -> NDArray:
    """CIE 1976 L*u*v*: ``L = 116 f(Y/Yn) - 16``, ``u = 13 L (u' - u'n)``, ``v = 13 L (v' - v'n)``.

    Parameters
    ----------
    xyz : (..., 3) ndarray of float32 or float64
    %(white)s

    Returns
    -------
    (..., 3) ndarray, float dtype of `xyz`; black (X + 15Y + 3Z = 0) maps to (0, 0, 0).

    Examples
    --------
    >>> xyz_to_luv(np.array([0.950456, 1.0, 1.089058])).round(4).tolist()
    [100.0, 0.0, 0.0]
    """
    v, wn, out_type = _white_input(xyz, "xyz", white)
    un, vn = _uv(wn)

    def formula(block: NDArray) -> NDArray:
        x = block.astype(np.float64)
        up, vp = _uv(x)
        lum = 116 * _f(x[..., 1] / wn[1]) - 16
        return np.stack([lum, 13 * lum * (up - un), 13 * lum * (vp - vn)], axis=-1)

    return map_pixels(v, formula, out_type)


def luv_to_xyz(luv: ArrayLike, *, white: str | tuple[float, float, float] = "D65") -> NDArray:
    """XYZ from CIE L*u*v*, the inverse of `xyz_to_luv` (L* = 0 gives black).

    Parameters
    ----------
    luv : (..., 3) ndarray of float32 or float64
    %(white)s

    Returns
    -------
    (..., 3) ndarray, float dtype of `luv`

    Examples
    --------
    >>> luv_to_xyz(np.array([100.0, 0.0, 0.0])).round(6).tolist()
    [0.950456, 1.0, 1.089058]
    """
    src, wn, out_type = _white_input(luv, "luv", white)
    un, vn = _uv(wn)

    def formula(block: NDArray) -> NDArray:
        v = block.astype(np.float64)
        lum = v[..., 0]
        y = _f_inv((lum + 16) / 116) * wn[1]
        safe = np.where(lum != 0, 13 * lum, 1.0)
        up = np.where(lum != 0, v[..., 1] / safe + un, un)
        vp = np.where(lum != 0, v[..., 2] / safe + vn, vn)
        x = y * 9 * up / (4 * vp)
        z = y * (12 - 3 * up - 20 * vp) / (4 * vp)
        out = np.stack([x, y, z], axis=-1)
        out[lum == 0] = 0.0
        return out

    return map_pixels(src, formula, out_type)


def rgb_to_lab(image: ArrayLike, *, white: str | tuple[float, float, float] = "D65") -> NDArray:
    """L*a*b* of an sRGB image: ``xyz_to_lab(rgb_to_xyz(image), white=white)``.

    Parameters
    ----------
    image : (..., 3) ndarray of uint8, uint16, float32 or float64
    %(white)s
        It is the L*a*b* white; the sRGB white stays D65 (no chromatic adaptation).

    Returns
    -------
    (..., 3) ndarray of float64 (float32 for float32 input)

    Examples
    --------
    >>> rgb_to_lab(np.array([[[255, 255, 255]]], np.uint8)).round(4).tolist()
    [[[100.0, 0.0, 0.0]]]
    """
    img, wn, out_type = _white_input(image, "image", white)
    matrix = srgb_matrix()

    def kernel(block: NDArray, out: NDArray) -> None:
        rgb = _linear_planes(block, img.dtype, True, (0, 1, 2))
        t = []
        for i in range(3):
            x = _row(matrix, i, rgb)
            if out_type != np.float64:  # XYZ is rounded to the output type in between
                x = x.astype(out_type).astype(np.float64)
            x /= wn[i]
            t.append(x)
        _lab_planes(t, out)

    return pixel_bands(img, kernel, out_type)


def lab_to_rgb(lab: ArrayLike, *, white: str | tuple[float, float, float] = "D65") -> NDArray:
    """sRGB (float, not clipped) from L*a*b*: ``xyz_to_rgb(lab_to_xyz(lab))``.

    Parameters
    ----------
    lab : (..., 3) ndarray of float32 or float64
    %(white)s

    Returns
    -------
    (..., 3) ndarray, float dtype of `lab`

    Examples
    --------
    >>> lab_to_rgb(np.array([100.0, 0.0, 0.0])).round(5).tolist()
    [1.0, 1.0, 1.0]
    """
    v, wn, out_type = _white_input(lab, "lab", white)
    inverse = _inverse_srgb_matrix()

    def kernel(block: NDArray, out: NDArray) -> None:
        xyz = _xyz_planes(block, wn)
        if out_type != np.float64:  # XYZ is rounded to the output type in between
            xyz = [p.astype(out_type).astype(np.float64) for p in xyz]
        for i in range(3):
            out[:, i] = _encode(_row(inverse, i, xyz))

    return pixel_bands(v, kernel, out_type)


fill_docs({"white": _WHITE}, xyz_to_lab, lab_to_xyz, xyz_to_luv, luv_to_xyz, rgb_to_lab, lab_to_rgb)

_METHODS = ("CIE 1976", "CIE 2000")


def delta_e(lab1: ArrayLike, lab2: ArrayLike, *, method: str = "CIE 2000") -> NDArray:
    """Colour difference between two L*a*b* colours.

    Parameters
    ----------
    lab1, lab2 : (..., 3) ndarray of float32 or float64
        L*a*b* colours, broadcast against each other.
    method : {"CIE 1976", "CIE 2000"}, optional
        Euclidean distance (Delta E*ab), or CIEDE2000 with kL = kC = kH = 1.

    Returns
    -------
    (...) ndarray of float64

    Notes
    -----
    CIEDE2000 follows Sharma, Wu and Dalal's implementation notes: the a* axis is
    rescaled by ``1 + G`` with ``G = 0.5 (1 - sqrt(C^7 / (C^7 + 25^7)))`` of the mean
    chroma, hue angles in degrees in [0, 360), the mean hue taken across the 0/360
    seam, and a hue difference of 0 where either chroma is 0.

    References
    ----------
    .. [1] G. Sharma, W. Wu, E. N. Dalal, "The CIEDE2000 color-difference formula:
       implementation notes, supplementary test data, and mathematical
       observations", Color Research & Application 30(1), 2005, pp. 21-30.

    Examples
    --------
    >>> round(float(delta_e([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485])), 4)
    2.0425
    """
    m = check_choice(method, "method", _METHODS)
    a = np.asarray(colour_image(lab1, "lab1", channels=(3,)), dtype=np.float64)
    b = np.asarray(colour_image(lab2, "lab2", channels=(3,)), dtype=np.float64)
    if m == "CIE 1976":
        return np.sqrt(np.sum((a - b) ** 2, axis=-1))
    if a.shape == b.shape and a.ndim > 1:  # element-wise: in cache-sized bands of pairs
        first, second = a.reshape(-1, 3), b.reshape(-1, 3)
        n = first.shape[0]
        out = np.empty(n)
        work = np.empty((13, min(n, BAND_PIXELS)))
        masks = np.empty((3, min(n, BAND_PIXELS)), bool)
        for start in range(0, n, BAND_PIXELS):
            band = slice(start, start + BAND_PIXELS)
            _ciede2000_band(first[band], second[band], out[band], work, masks)
        return out.reshape(a.shape[:-1])
    return _ciede2000(a, b)


def _ciede2000(a: NDArray, b: NDArray) -> NDArray:
    """CIEDE2000 of float64 L*a*b* arrays (kL = kC = kH = 1)."""
    l1, a1, b1 = a[..., 0], a[..., 1], a[..., 2]
    l2, a2, b2 = b[..., 0], b[..., 1], b[..., 2]
    c_mean = (np.hypot(a1, b1) + np.hypot(a2, b2)) / 2
    g = 0.5 * (1 - np.sqrt(c_mean**7 / (c_mean**7 + 25.0**7)))
    a1p, a2p = (1 + g) * a1, (1 + g) * a2
    c1p, c2p = np.hypot(a1p, b1), np.hypot(a2p, b2)
    # selections below are 0/1 multiples (exact here) rather than masked copies, which
    # cost a few ns an element on random masks; x + 360 (x < 0) is x % 360 on (-180, 180]
    # (out of place, so that a single pair stays in NumPy's scalar arithmetic, which
    # rounds some functions differently from the array loops, as colour-science does)
    h1p = np.degrees(np.arctan2(b1, a1p))
    h1p = h1p + 360.0 * (h1p < 0)
    h2p = np.degrees(np.arctan2(b2, a2p))
    h2p = h2p + 360.0 * (h2p < 0)
    dl = l2 - l1
    dc = c2p - c1p
    zero = (c1p * c2p) == 0
    dh = h2p - h1p
    dh = dh - 360.0 * (dh > 180) + 360.0 * (dh < -180)
    dh = np.where(zero, 0.0, dh)
    dhh = 2 * np.sqrt(c1p * c2p) * np.sin(np.radians(dh / 2))
    l_mean = (l1 + l2) / 2
    cp_mean = (c1p + c2p) / 2
    hsum = h1p + h2p
    # the mean hue: hsum / 2, moved by 180 degrees across the seam ((hsum +- 360) / 2
    # rounds like hsum / 2 +- 180: halving is exact)
    seam = np.logical_not(np.abs(h1p - h2p) <= 180) * (1.0 - 2.0 * (hsum >= 360))
    h_mean = np.where(zero, hsum, hsum * 0.5 + 180.0 * seam)
    t = (
        1
        - 0.17 * np.cos(np.radians(h_mean - 30))
        + 0.24 * np.cos(np.radians(2 * h_mean))
        + 0.32 * np.cos(np.radians(3 * h_mean + 6))
        - 0.20 * np.cos(np.radians(4 * h_mean - 63))
    )
    d_theta = 30 * np.exp(-(((h_mean - 275) / 25) ** 2))
    rc = 2 * np.sqrt(cp_mean**7 / (cp_mean**7 + 25.0**7))
    sl = 1 + 0.015 * (l_mean - 50) ** 2 / np.sqrt(20 + (l_mean - 50) ** 2)
    sc = 1 + 0.045 * cp_mean
    sh = 1 + 0.015 * cp_mean * t
    rt = -np.sin(np.radians(2 * d_theta)) * rc
    return np.sqrt((dl / sl) ** 2 + (dc / sc) ** 2 + (dhh / sh) ** 2 + rt * (dc / sc) * (dhh / sh))


_POW25_7 = 25.0**7
#: np.radians and np.degrees are these multiplications (the same values, checked), in
#: NumPy's faster multiply loop.
_RADIANS = np.pi / 180
_DEGREES = 180 / np.pi


def _ciede2000_band(
    lab1: NDArray, lab2: NDArray, out: NDArray, work: NDArray, masks: NDArray
) -> None:
    """`_ciede2000` of two (n, 3) float64 blocks into `out`, on reused planes.

    The same operations on the same operands as `_ciede2000`, so the same roundings
    (checked bit for bit), computed in place: ``work`` holds 13 float64 planes and
    ``masks`` 3 boolean planes of at least n elements. Repeated subexpressions
    (C^7, C1' C2', (L - 50)^2, dC / S_C, dH / S_H) are computed once; halving is a
    multiplication by 0.5, and degrees <-> radians a multiplication (the same values).
    """
    n = out.shape[0]
    l1, a1, b1, l2, a2, b2, c1, c2, h1, h2, p, q, r = work[:, :n]
    zero, m1, m2 = masks[:, :n]
    for j, plane in enumerate((l1, a1, b1)):
        np.copyto(plane, lab1[:, j])
    for j, plane in enumerate((l2, a2, b2)):
        np.copyto(plane, lab2[:, j])
    # 1 + G of the mean chroma rescales a*: a1, a2 become a1', a2'
    np.hypot(a1, b1, p)
    np.hypot(a2, b2, q)
    np.add(p, q, p)
    np.multiply(p, 0.5, p)
    np.power(p, 7.0, q)
    np.add(q, _POW25_7, r)
    np.divide(q, r, q)
    np.sqrt(q, q)
    np.subtract(1, q, q)
    np.multiply(0.5, q, q)
    np.add(1, q, q)
    np.multiply(q, a1, a1)
    np.multiply(q, a2, a2)
    np.hypot(a1, b1, c1)  # C1', C2'
    np.hypot(a2, b2, c2)
    for h, a_, b_ in ((h1, a1, b1), (h2, a2, b2)):  # hue angles h1', h2' in [0, 360)
        np.arctan2(b_, a_, h)
        np.multiply(h, _DEGREES, h)
        np.less(h, 0, m1)
        np.multiply(360.0, m1, p)
        np.add(h, p, h)
    np.subtract(l2, l1, a1)  # dL'
    np.subtract(c2, c1, a2)  # dC'
    np.multiply(c1, c2, b1)  # C1' C2'
    np.equal(b1, 0, zero)
    np.subtract(h2, h1, p)  # dh'
    np.greater(p, 180, m1)
    np.less(p, -180, m2)
    np.multiply(360.0, m1, q)
    np.subtract(p, q, p)
    np.multiply(360.0, m2, q)
    np.add(p, q, p)
    np.copyto(p, 0.0, where=zero)
    np.multiply(p, 0.5, p)  # dH' = 2 sqrt(C1' C2') sin(dh' / 2), into b1
    np.multiply(p, _RADIANS, p)
    np.sin(p, p)
    np.sqrt(b1, b1)
    np.multiply(2, b1, b1)
    np.multiply(b1, p, b1)
    np.add(l1, l2, l1)  # mean L' (l1), mean C' (l2), hue sum (q)
    np.multiply(l1, 0.5, l1)
    np.add(c1, c2, l2)
    np.multiply(l2, 0.5, l2)
    np.add(h1, h2, q)
    np.subtract(h1, h2, p)  # the seam term, then the mean hue (h1)
    np.abs(p, p)
    np.less_equal(p, 180, m1)
    np.logical_not(m1, m1)
    np.greater_equal(q, 360, m2)
    np.multiply(2.0, m2, p)
    np.subtract(1.0, p, p)
    np.multiply(m1, p, p)
    np.multiply(q, 0.5, h1)
    np.multiply(180.0, p, p)
    np.add(h1, p, h1)
    np.copyto(h1, q, where=zero)
    np.subtract(h1, 30, p)  # T (h2)
    np.multiply(p, _RADIANS, p)
    np.cos(p, p)
    np.multiply(0.17, p, p)
    np.subtract(1, p, h2)
    # + 0.24 cos(2 h) + 0.32 cos(3 h + 6) - 0.20 cos(4 h - 63)
    for k, shift, weight, combine in (
        (2, 0, 0.24, np.add),
        (3, 6, 0.32, np.add),
        (4, -63, 0.20, np.subtract),
    ):
        np.multiply(k, h1, p)
        if shift:
            np.add(p, shift, p)  # x + (-63) is x - 63 exactly
        np.multiply(p, _RADIANS, p)
        np.cos(p, p)
        np.multiply(weight, p, p)
        combine(h2, p, h2)
    np.subtract(h1, 275, p)  # d theta (p)
    np.divide(p, 25, p)
    np.square(p, p)
    np.negative(p, p)
    np.exp(p, p)
    np.multiply(30, p, p)
    np.power(l2, 7.0, q)  # R_C (q)
    np.add(q, _POW25_7, r)
    np.divide(q, r, q)
    np.sqrt(q, q)
    np.multiply(2, q, q)
    np.subtract(l1, 50, l1)  # S_L (l1)
    np.square(l1, l1)
    np.add(20, l1, r)
    np.sqrt(r, r)
    np.multiply(0.015, l1, l1)
    np.divide(l1, r, l1)
    np.add(1, l1, l1)
    np.multiply(0.045, l2, c1)  # S_C (c1), S_H (c2)
    np.add(1, c1, c1)
    np.multiply(0.015, l2, c2)
    np.multiply(c2, h2, c2)
    np.add(1, c2, c2)
    np.multiply(2, p, p)  # R_T (p)
    np.multiply(p, _RADIANS, p)
    np.sin(p, p)
    np.negative(p, p)
    np.multiply(p, q, p)
    np.divide(a1, l1, a1)  # the three ratios and the rotation term
    np.divide(a2, c1, a2)
    np.divide(b1, c2, b1)
    np.square(a1, q)
    np.square(a2, r)
    np.add(q, r, q)
    np.square(b1, r)
    np.add(q, r, q)
    np.multiply(p, a2, p)
    np.multiply(p, b1, p)
    np.add(q, p, q)
    np.sqrt(q, out)
