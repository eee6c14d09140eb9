"""``skimage.color`` (0.26): gray, HSV, XYZ, L*a*b*, L*u*v*, YCbCr, YUV and Delta E.

Every function takes scikit-image's arguments (``channel_axis``, ``illuminant``,
``observer``, ``kL``/``kC``/``kH``) and returns its values bit for bit. What
scikit-image does differently from the cvref core (`cvref.color`), and this module
therefore reproduces instead of calling the core:

- dtypes: unsigned integers become float64 ``x * (1 / max)`` (a product with the
  reciprocal, not a division), signed integers ``max(x * (1 / max), -1)``, bool 0/1
  in float64; float16 becomes float32; float32 is computed *in float32* and
  float64 in float64. Float input is never clipped (negative values and values
  above 1 go through the formulas).
- constants: the Rec. 709 matrix rounded to six decimals (0.412453, ...) and its
  numerical inverse, the Lab/Luv thresholds 0.008856 / 7.787 / 903.3 instead of
  216/24389 and 24389/27, and scikit-image's table of whites (``D65`` 2-degree is
  (0.95047, 1, 1.08883), not the white of the sRGB primaries);
- operation order: matrix products are ``x @ M.T`` with M in the data's float type,
  branches are evaluated on the selected elements only;
- clipping: ``xyz2rgb`` (and so ``lab2rgb``, ``luv2rgb``) clips to [0, 1];
  ``lab2xyz`` clips negative Z to 0 with a ``UserWarning``; nothing else clips.

Inputs are never modified.
"""

from __future__ import annotations

import functools
import operator
import warnings
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np
from numpy.exceptions import AxisError
from numpy.typing import ArrayLike, NDArray

from cvref._core.docs import fill_docs
from cvref._core.errors import ShapeError
from cvref._core.validate import check_array

__all__ = [
    "deltaE_cie76",
    "deltaE_ciede2000",
    "gray2rgb",
    "hsv2rgb",
    "lab2rgb",
    "lab2xyz",
    "luv2rgb",
    "luv2xyz",
    "rgb2gray",
    "rgb2hsv",
    "rgb2lab",
    "rgb2luv",
    "rgb2xyz",
    "rgb2ycbcr",
    "rgb2yuv",
    "xyz2lab",
    "xyz2luv",
    "xyz2rgb",
    "ycbcr2rgb",
    "yuv2rgb",
]

# --- constants ----------------------------------------------------------------------------
# Forward matrices: the values in spec/color-intensity.md section 3.2, confirmed on the
# black box by converting the identity (rgb2xyz(eye(3)).T etc. give them back exactly).
_XYZ_FROM_RGB = np.array(
    [
        [0.412453, 0.357580, 0.180423],
        [0.212671, 0.715160, 0.072169],
        [0.019334, 0.119193, 0.950227],
    ]
)
_YUV_FROM_RGB = np.array(
    [
        [0.299, 0.587, 0.114],
        [-0.14714119, -0.28886916, 0.43601035],
        [0.61497538, -0.51496512, -0.10001026],
    ]
)
_YCBCR_FROM_RGB = np.array(
    [
        [65.481, 128.553, 24.966],
        [-37.797, -74.203, 112.0],
        [112.0, -93.786, -18.214],
    ]
)
_YCBCR_OFFSET = (16, 128, 128)

# Inverse matrices: scipy.linalg.inv (LAPACK getrf/getri) of the forward ones above,
# printed with repr (exact). np.linalg.inv differs from them in the last bit of some
# entries, and the black box's inverses equal these (measured: yuv2rgb(eye(3)).T ==
# scipy.linalg.inv(_YUV_FROM_RGB) elementwise; xyz2rgb and ycbcr2rgb likewise).
_RGB_FROM_XYZ = np.array(
    [
        [3.2404813432005266, -1.5371515162713183, -0.4985363261688878],
        [-0.9692549499965682, 1.8759900014898907, 0.04155592655829284],
        [0.055646639135177166, -0.20404133836651123, 1.0573110696453443],
    ]
)
_RGB_FROM_YUV = np.array(
    [
        [1.0000000000000002, -4.182779610884728e-09, 1.1398830297637945],
        [1.0, -0.3946423339441288, -0.5806218496761879],
        [1.0000000000000002, 2.0320618532969705, -1.2232658193378507e-09],
    ]
)
_RGB_FROM_YCBCR = np.array(
    [
        [0.004566210045662101, 1.1808799898470919e-09, 0.006258928969943936],
        [0.004566210045662101, -0.0015363236860449021, -0.003188110949655707],
        [0.004566210045662101, 0.007910716233554741, 1.1977497040200258e-08],
    ]
)

#: rgb2gray's weights, applied to the gamma-encoded values (spec section 3.2).
_GRAY_WEIGHTS = np.array([0.2125, 0.7154, 0.0721])

# Whites (X, Z) with Y = 1, measured from skimage.color.xyz_tristimulus_values for
# every (illuminant, observer) pair it accepts (0.26.0); observer "R" exists for D50,
# D55 and D65 only, the other illuminants give their 2-degree value for it.
_WHITES: dict[tuple[str, str], tuple[float, float]] = {
    ("A", "2"): (1.098466069456375, 0.3558228003436005),
    ("A", "10"): (1.111420406956693, 0.3519978321919493),
    ("B", "2"): (0.9909274480248003, 0.8531327322886154),
    ("B", "10"): (0.9917777147717607, 0.8434930535866175),
    ("C", "2"): (0.980705971659919, 1.1822494939271255),
    ("C", "10"): (0.9728569189782166, 1.1614480488951577),
    ("D50", "2"): (0.9642119944211994, 0.8251882845188288),
    ("D50", "10"): (0.9672062750333777, 0.8142801513128616),
    ("D50", "R"): (0.9639501491621826, 0.8241280285499208),
    ("D55", "2"): (0.956797052643698, 0.9214805860173273),
    ("D55", "10"): (0.9579665682254781, 0.9092525159847462),
    ("D55", "R"): (0.9565317453467969, 0.9202554587037198),
    ("D65", "2"): (0.95047, 1.08883),
    ("D65", "10"): (0.94809667673716, 1.0730513595166162),
    ("D65", "R"): (0.9532057125493769, 1.0853843816469158),
    ("D75", "2"): (0.9497220898840717, 1.226393520724154),
    ("D75", "10"): (0.9441713925645873, 1.2064272211720228),
    ("E", "2"): (1.0, 1.0),
    ("E", "10"): (1.0, 1.0),
}
for _name in ("A", "B", "C", "D75", "E"):
    _WHITES[_name, "R"] = _WHITES[_name, "2"]

# CIE constants as scikit-image rounds them (spec section 3.2, trap 9).
_LAB_EPSILON = 0.008856  # (6/29)**3 = 0.0088564...
_LAB_SLOPE = 7.787  # (29/6)**2 / 3 = 7.7870...
_LAB_F_EPSILON = 0.2068966  # 6/29, the inverse's threshold on f
_LUV_KAPPA = 903.3  # (29/3)**3 = 903.296...
_LUV_L_EPSILON = 7.999625  # the inverse's threshold on L*

_NEGATIVE_Z = (
    "Conversion from CIE-LAB{via} to {to} color space resulted in {n} negative Z values "
    "that have been clipped to zero"
)

# Text shared by several docstrings, written once: the public functions' docstrings are
# %-formatted with this dict at the end of the module (so a literal % is written %%).
_DOCS = {
    "channel_axis": """channel_axis : int, optional
        The axis of the channels.""",
    "white": """illuminant : {"A", "B", "C", "D50", "D55", "D65", "D75", "E"}, optional
        The reference white (case-insensitive).
    observer : {"2", "10", "R"}, optional
        CIE 1931 2-degree, CIE 1964 10-degree, or "R" (scikit-image's alternative
        white for D50, D55, D65; the 2-degree value for the others).""",
    # the result's dtype (the module docstring gives the rule)
    "float": "float64 (float32 for float16/float32 input)",
}


# --- input handling -----------------------------------------------------------------------

_F = TypeVar("_F", bound=Callable[..., Any])


def _quiet(fn: _F) -> _F:
    """Run `fn` with numpy's floating-point warnings off: NaN and infinities go through
    the formulas as values (scikit-image lets numpy warn about them)."""

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        with np.errstate(all="ignore"):
            return fn(*args, **kwargs)

    return wrapper  # type: ignore[return-value]


def _array(value: ArrayLike, name: str) -> NDArray:
    """`value` as a real ndarray (complex raises ValueError, as in scikit-image)."""
    arr = np.asarray(value)
    if arr.dtype.kind == "c":
        raise ValueError(f"{name} must be real; complex input is not supported, got {arr.dtype}")
    if arr.dtype.kind == "O":
        raise ValueError(f"{name} must be a numeric array, got dtype object")
    return check_array(arr, name, allow_empty=True)


def _index(channel_axis: Any) -> int:
    """`channel_axis` as a Python int (TypeError for anything that is not an integer)."""
    try:
        return operator.index(channel_axis)
    except TypeError:
        raise TypeError(
            f"channel_axis must be an int, got {type(channel_axis).__name__} {channel_axis!r}"
        ) from None


def _axis(channel_axis: Any, ndim: int, name: str, *, none_is_last: bool = True) -> int:
    """`channel_axis` normalised to 0 .. ndim - 1 (None means -1 in the conversions, as in
    scikit-image, but not in gray2rgb)."""
    if channel_axis is None and none_is_last:
        channel_axis = -1
    axis = _index(channel_axis)
    if not -ndim <= axis < ndim:
        raise AxisError(
            f"channel_axis={axis} is out of bounds for {name} with {ndim} dimension(s); "
            f"use an axis in [{-ndim}, {ndim - 1}]"
        )
    return axis % ndim


def _float_type(dtype: np.dtype) -> np.dtype:
    """The float dtype scikit-image's colour functions compute in."""
    if dtype.kind == "f":
        if dtype.itemsize > 8:
            raise ValueError(f"dtype {dtype} is not supported; use float64 or float32")
        return np.dtype(np.float32) if dtype.itemsize <= 4 else np.dtype(np.float64)
    return np.dtype(np.float64)


def _as_float(arr: NDArray) -> NDArray:
    """scikit-image's ``img_as_float`` followed by its float16 -> float32 rule.

    Float32/float64 arrays come back as they are (not copied).
    """
    ft = _float_type(arr.dtype)
    if arr.dtype.kind == "f":
        return arr.astype(ft, copy=False)
    if arr.dtype.kind == "b":
        return arr.astype(np.float64)
    scaled = arr.astype(np.float64) * (1.0 / np.iinfo(arr.dtype).max)
    return np.maximum(scaled, -1.0) if arr.dtype.kind == "i" else scaled


def _channels_last(value: ArrayLike, name: str, channel_axis: Any) -> tuple[NDArray, int]:
    """`value` with its channel axis moved last, checked to hold 3 channels, and the axis."""
    arr = _array(value, name)
    axis = _axis(channel_axis, arr.ndim, name)
    moved = np.moveaxis(arr, axis, -1)
    if moved.shape[-1] != 3:
        raise ShapeError(
            f"{name} must have 3 channels along channel_axis={channel_axis}, got shape "
            f"{arr.shape} ({arr.shape[axis]} there)"
        )
    return moved, axis


def _prepare(value: ArrayLike, name: str, channel_axis: Any) -> tuple[NDArray, int]:
    """(..., 3) float array (a view of the input where no conversion is needed) and the axis."""
    moved, axis = _channels_last(value, name, channel_axis)
    return _as_float(moved), axis


def _back(out: NDArray, axis: int) -> NDArray:
    return np.moveaxis(out, -1, axis)


def _product(arr: NDArray, matrix: NDArray) -> NDArray:
    """``arr @ matrix.T`` with the matrix in the data's float type (scikit-image's order)."""
    return arr @ matrix.T.astype(arr.dtype)


def _white(illuminant: Any, observer: Any, dtype: np.dtype | type = np.float64) -> NDArray:
    """The reference white (X, 1, Z) of scikit-image's table, in `dtype`."""
    for value, pname in ((illuminant, "illuminant"), (observer, "observer")):
        if not isinstance(value, str):
            # scikit-image fails on value.upper(): an AttributeError, kept for its callers
            raise _NotAStringError(
                f"{pname} must be a str such as 'D65' or '2', got {type(value).__name__} {value!r}"
            )
    key = (illuminant.upper(), observer.upper())
    if key not in _WHITES:
        names = sorted({i for i, _ in _WHITES})
        raise ValueError(
            f"unknown illuminant/observer combination ({illuminant!r}, {observer!r}); "
            f"illuminant is one of {names}, observer one of '2', '10', 'R'"
        )
    x, z = _WHITES[key]
    return np.array([x, 1.0, z], dtype=dtype)


class _NotAStringError(TypeError, AttributeError):
    """An illuminant or observer that is not a string (AttributeError in scikit-image)."""


# --- gray -----------------------------------------------------------------------------------


@_quiet
def rgb2gray(rgb: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.rgb2gray``: ``0.2125 R + 0.7154 G + 0.0721 B`` on the encoded values.

    Parameters
    ----------
    rgb : (..., 3, ...) array_like
        RGB image, 3 channels along `channel_axis`; any real dtype.
    %(channel_axis)s

    Returns
    -------
    (...) ndarray of %(float)s
        The channel axis removed; a single pixel (3,) gives a 0-d value.

    Raises
    ------
    ValueError
        If there are not 3 channels along `channel_axis` (a ShapeError) or `rgb` is
        complex; numpy.exceptions.AxisError if `channel_axis` is out of bounds.

    Notes
    -----
    The weights are Rec. 709 luminance weights, but applied without linearising:
    the result is a luma, not the luminance. The core's `cvref.color.rgb_to_gray`
    with ``weights=(0.2125, 0.7154, 0.0721)`` sums in another order (last-bit
    differences) and keeps the input dtype.

    Examples
    --------
    >>> rgb2gray(np.array([[[255, 0, 0], [255, 255, 255]]], np.uint8)).tolist()
    [[0.2125, 1.0]]
    """
    arr, _ = _prepare(rgb, "rgb", channel_axis)
    return arr @ _GRAY_WEIGHTS.astype(arr.dtype)


@_quiet
def gray2rgb(image: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.gray2rgb``: three copies of `image` stacked along a new axis.

    Parameters
    ----------
    image : array_like of any shape and dtype
        Gray values; not scaled and not converted (uint8 stays uint8).
    channel_axis : int, optional
        Where the new axis of 3 goes, in -(ndim + 1) .. ndim.

    Returns
    -------
    ndarray of `image`'s dtype, with one more axis (of length 3)

    Examples
    --------
    >>> gray2rgb(np.array([[7, 9]], np.uint8)).tolist()
    [[[7, 7, 7], [9, 9, 9]]]
    """
    img = np.asarray(image)
    axis = _axis(channel_axis, img.ndim + 1, "the output", none_is_last=False)
    return np.stack((img, img, img), axis=axis)


# --- HSV --------------------------------------------------------------------------------------


@_quiet
def rgb2hsv(rgb: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.rgb2hsv``: hue, saturation and value, each in [0, 1] for [0, 1] input.

    Parameters
    ----------
    rgb : (..., 3, ...) array_like
        RGB image, 3 channels along `channel_axis`.
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `rgb`, %(float)s

    Notes
    -----
    ``V = max``, ``S = (max - min) / max``, and the hue ``(G - B) / d``,
    ``2 + (B - R) / d`` or ``4 + (R - G) / d`` (d = max - min) for the maximal channel
    (blue wins ties, then green), divided by 6 modulo 1. Gray pixels get H = S = 0,
    and every NaN of the result becomes 0. Out-of-range input is not clipped: S may
    leave [0, 1] and V is the maximum.

    Differences: for a pixel holding NaN, scikit-image's hue is uninitialised memory
    (it changes from run to run); here it is 0.

    Examples
    --------
    >>> rgb2hsv(np.array([[[255, 0, 0], [0, 0, 255]]], np.uint8)).tolist()
    [[[0.0, 1.0, 1.0], [0.6666666666666666, 1.0, 1.0]]]
    """
    arr, axis = _prepare(rgb, "rgb", channel_axis)
    if arr.ndim == 1:  # one pixel: computed as a 1 x 3 image
        return rgb2hsv(arr[None])[0]
    r, g, b = arr[..., 0], arr[..., 1], arr[..., 2]
    v = arr.max(axis=-1)
    delta = np.ptp(arr, axis=-1)
    s = delta / v
    s[delta == 0] = 0
    h = np.zeros_like(v)
    for offset, top, first, second in ((0, r, g, b), (2, g, b, r), (4, b, r, g)):
        sel = top == v
        quotient = (first[sel] - second[sel]) / delta[sel]
        h[sel] = quotient if offset == 0 else offset + quotient
    h = (h / 6.0) % 1.0
    h[delta == 0] = 0
    out = np.stack((h, s, v), axis=-1)
    out[np.isnan(out)] = 0
    return _back(out, axis)


@_quiet
def hsv2rgb(hsv: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.hsv2rgb``: the inverse hexcone, H, S, V in [0, 1].

    Parameters
    ----------
    hsv : (..., 3, ...) array_like
        HSV image, 3 channels along `channel_axis`.
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `hsv`, %(float)s; not clipped

    Notes
    -----
    ``i = floor(6 H)``, ``f = 6 H - i``, ``p = V (1 - S)``, ``q = V (1 - f S)``,
    ``t = V (1 - (1 - f) S)``; the sector is ``uint8(i) %% 6`` with numpy's cast of
    the float to uint8 (so a negative or large hue picks the sector of ``i`` modulo
    256, not modulo 6: H = -0.5 gives sector 1), then (V, t, p), (q, V, p), (p, V, t),
    (p, q, V), (t, p, V), (V, p, q). A NaN hue takes sector 0 (the x86 cast; scikit-
    image also warns about the cast there, this function does not).

    Examples
    --------
    >>> hsv2rgb(np.array([[[0.5, 1.0, 1.0]]])).tolist()
    [[[0.0, 1.0, 1.0]]]
    """
    arr, axis = _prepare(hsv, "hsv", channel_axis)
    h, s, v = arr[..., 0], arr[..., 1], arr[..., 2]
    i = np.floor(h * 6)
    f = h * 6 - i
    p = v * (1 - s)
    q = v * (1 - f * s)
    t = v * (1 - (1 - f) * s)
    sector = i.astype(np.uint8) % 6
    sectors = ((v, t, p), (q, v, p), (p, v, t), (p, q, v), (t, p, v), (v, p, q))
    out = np.empty(arr.shape, arr.dtype)
    for k, planes in enumerate(sectors):
        sel = sector == k
        for c in range(3):
            out[..., c][sel] = planes[c][sel]
    return _back(out, axis)


# --- XYZ --------------------------------------------------------------------------------------


def _decode_srgb(arr: NDArray) -> NDArray:
    """sRGB decoding on a copy, branch by branch (negative values take the linear part)."""
    x = arr.copy()
    mask = x > 0.04045
    x[mask] = np.power((x[mask] + 0.055) / 1.055, 2.4)
    x[~mask] /= 12.92
    return x


def _rgb2xyz(arr: NDArray) -> NDArray:
    return _product(_decode_srgb(arr), _XYZ_FROM_RGB)


def _encode_srgb_clipped(arr: NDArray) -> NDArray:
    """sRGB encoding in place on `arr` (a fresh array), then clipped to [0, 1]."""
    mask = arr > 0.0031308
    arr[mask] = 1.055 * np.power(arr[mask], 1 / 2.4) - 0.055
    arr[~mask] *= 12.92
    np.clip(arr, 0, 1, out=arr)
    return arr


@_quiet
def rgb2xyz(rgb: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.rgb2xyz``: sRGB decoding, then the rounded Rec. 709 matrix (D65).

    Parameters
    ----------
    rgb : (..., 3, ...) array_like
        sRGB image, 3 channels along `channel_axis`; floats are not clipped.
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `rgb`, %(float)s

    Notes
    -----
    Decoding: ``((x + 0.055) / 1.055) ** 2.4`` above 0.04045, else ``x / 12.92``
    (negative values stay on the linear segment). Matrix rows (0.412453, 0.357580,
    0.180423), (0.212671, 0.715160, 0.072169), (0.019334, 0.119193, 0.950227), so
    white is (0.950456, 1.0, 1.088754); the core's `cvref.color.rgb_to_xyz` derives
    the matrix from the primaries instead.

    Examples
    --------
    >>> rgb2xyz(np.array([255, 255, 255], np.uint8)).round(6).tolist()
    [0.950456, 1.0, 1.088754]
    """
    arr, axis = _prepare(rgb, "rgb", channel_axis)
    return _back(_rgb2xyz(arr), axis)


def _xyz2rgb(arr: NDArray) -> NDArray:
    return _encode_srgb_clipped(_product(arr, _RGB_FROM_XYZ))


@_quiet
def xyz2rgb(xyz: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.xyz2rgb``: the inverse matrix, sRGB encoding, clipped to [0, 1].

    Parameters
    ----------
    xyz : (..., 3, ...) array_like
        CIE XYZ (D65, Y of white = 1), 3 channels along `channel_axis`.
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `xyz`, %(float)s, in [0, 1]
        Out-of-gamut colours are clipped without a warning; NaN stays NaN.

    Notes
    -----
    The matrix is the numerical inverse (``scipy.linalg.inv``) of `rgb2xyz`'s;
    encoding ``1.055 x ** (1 / 2.4) - 0.055`` above 0.0031308, else ``12.92 x``.
    The core's `cvref.color.xyz_to_rgb` does not clip.

    Examples
    --------
    >>> xyz2rgb(np.array([0.950456, 1.0, 1.088754])).round(6).tolist()
    [1.0, 1.0, 1.0]
    """
    arr, axis = _prepare(xyz, "xyz", channel_axis)
    return _back(_xyz2rgb(arr), axis)


# --- L*a*b* -----------------------------------------------------------------------------------


def _xyz2lab(arr: NDArray, illuminant: Any, observer: Any) -> NDArray:
    t = arr / _white(illuminant, observer, arr.dtype)
    mask = t > _LAB_EPSILON
    t[mask] = np.cbrt(t[mask])
    t[~mask] = _LAB_SLOPE * t[~mask] + 16.0 / 116.0
    fx, fy, fz = t[..., 0], t[..., 1], t[..., 2]
    return np.stack((116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)), axis=-1)


def _lab2xyz(arr: NDArray, illuminant: Any, observer: Any, via: str, to: str) -> NDArray:
    white = _white(illuminant, observer)  # float64 even for float32 data (scikit-image)
    lum, a, b = arr[..., 0], arr[..., 1], arr[..., 2]
    fy = (lum + 16.0) / 116.0
    fx = a / 500.0 + fy
    fz = fy - b / 200.0
    negative = fz < 0
    n = int(np.count_nonzero(negative))
    if n:
        warnings.warn(_NEGATIVE_Z.format(via=via, to=to, n=n), UserWarning, stacklevel=4)
        if arr.ndim == 1:
            # scikit-image's single-pixel path: the clipped Z is the Python int 0, which
            # np.stack promotes with the float32 X and Y to a float64 pixel
            fx, fy, fz = (np.float64(fx), np.float64(fy), np.float64(0.0))
        else:
            fz = fz.copy()
            fz[negative] = 0
    out = np.stack((fx, fy, fz), axis=-1)
    mask = out > _LAB_F_EPSILON
    out[mask] = np.power(out[mask], 3.0)
    out[~mask] = (out[~mask] - 16.0 / 116.0) / _LAB_SLOPE
    out *= white
    return out


@_quiet
def xyz2lab(
    xyz: ArrayLike, illuminant: str = "D65", observer: str = "2", *, channel_axis: int = -1
) -> NDArray:
    """``skimage.color.xyz2lab``: CIE 1976 L*a*b* with scikit-image's rounded constants.

    Parameters
    ----------
    xyz : (..., 3, ...) array_like
        CIE XYZ, Y of white = 1, 3 channels along `channel_axis`.
    %(white)s
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `xyz`, %(float)s

    Raises
    ------
    ValueError
        For an unknown illuminant/observer pair.
    TypeError
        If `illuminant` or `observer` is not a str (the exception is also an
        AttributeError, which is what scikit-image raises).

    Notes
    -----
    ``t = XYZ / white`` (the white in the data's float type), ``f = cbrt(t)`` above
    0.008856, else ``7.787 t + 16/116``; ``L = 116 f_y - 16``, ``a = 500 (f_x - f_y)``,
    ``b = 200 (f_y - f_z)``. The core's `cvref.color.xyz_to_lab` uses the exact
    216/24389 and 24389/27 (conformance entry ``xyz_to_lab/skimage``). Negative XYZ
    take the linear segment.

    Examples
    --------
    >>> xyz2lab(np.array([0.95047, 1.0, 1.08883])).tolist()
    [100.0, 0.0, 0.0]
    """
    arr, axis = _prepare(xyz, "xyz", channel_axis)
    return _back(_xyz2lab(arr, illuminant, observer), axis)


@_quiet
def lab2xyz(
    lab: ArrayLike, illuminant: str = "D65", observer: str = "2", *, channel_axis: int = -1
) -> NDArray:
    """``skimage.color.lab2xyz``: the inverse of `xyz2lab`, negative Z clipped with a warning.

    Parameters
    ----------
    lab : (..., 3, ...) array_like
        L*a*b*, 3 channels along `channel_axis`.
    %(white)s
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `lab`, %(float)s

    Warns
    -----
    UserWarning
        When some ``f_z = (L + 16) / 116 - b / 200`` are negative: they are set to 0
        and the warning gives their number.

    Notes
    -----
    ``f_y = (L + 16) / 116``, ``f_x = f_y + a / 500``, ``f_z = f_y - b / 200``; a
    negative ``f_z`` becomes 0 before the inverse, which then gives
    ``(0 - 16/116) / 7.787 < 0``: Z itself is *not* clipped to 0, and X and Y may be
    negative too. The inverse is ``f ** 3`` above 0.2068966, else
    ``(f - 16/116) / 7.787``, times the white in float64 (a float32 result is
    rounded from the float64 product). A single float32 pixel (shape (3,)) whose
    ``f_z`` is clipped comes back as float64, as in scikit-image.

    Examples
    --------
    >>> lab2xyz(np.array([100.0, 0.0, 0.0])).tolist()
    [0.95047, 1.0, 1.08883]
    """
    arr, axis = _prepare(lab, "lab", channel_axis)
    return _back(_lab2xyz(arr, illuminant, observer, "", "XYZ"), axis)


@_quiet
def rgb2lab(
    rgb: ArrayLike, illuminant: str = "D65", observer: str = "2", *, channel_axis: int = -1
) -> NDArray:
    """``skimage.color.rgb2lab``: ``xyz2lab(rgb2xyz(rgb), illuminant, observer)``.

    Parameters
    ----------
    rgb : (..., 3, ...) array_like
        sRGB image, 3 channels along `channel_axis`.
    %(white)s
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `rgb`, %(float)s

    Notes
    -----
    No chromatic adaptation: the D65 XYZ of `rgb2xyz` is divided by the chosen white.

    Examples
    --------
    >>> rgb2lab(np.array([0, 0, 0], np.uint8)).tolist()
    [0.0, 0.0, 0.0]
    """
    arr, axis = _prepare(rgb, "rgb", channel_axis)
    return _back(_xyz2lab(_rgb2xyz(arr), illuminant, observer), axis)


@_quiet
def lab2rgb(
    lab: ArrayLike, illuminant: str = "D65", observer: str = "2", *, channel_axis: int = -1
) -> NDArray:
    """``skimage.color.lab2rgb``: ``xyz2rgb(lab2xyz(lab, illuminant, observer))``, in [0, 1].

    Parameters
    ----------
    lab : (..., 3, ...) array_like
        L*a*b*, 3 channels along `channel_axis`.
    %(white)s
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `lab`, %(float)s, clipped to [0, 1]

    Warns
    -----
    UserWarning
        As `lab2xyz`, for negative ``f_z`` (worded "via XYZ to sRGB").

    Examples
    --------
    >>> lab2rgb(np.array([100.0, 0.0, 0.0])).round(6).tolist()
    [1.0, 1.0, 1.0]
    """
    arr, axis = _prepare(lab, "lab", channel_axis)
    xyz = _lab2xyz(arr, illuminant, observer, ", via XYZ", "sRGB")
    return _back(_xyz2rgb(xyz), axis)


# --- L*u*v* -----------------------------------------------------------------------------------


def _white_uv(white: NDArray) -> tuple[NDArray, NDArray]:
    """u'0 and v'0 of the white, in the white's dtype."""
    weights = np.array([1, 15, 3], dtype=white.dtype)
    denominator = weights @ white
    return 4 * white[0] / denominator, 9 * white[1] / denominator


def _xyz2luv(arr: NDArray, illuminant: Any, observer: Any) -> NDArray:
    if arr.ndim == 1:  # one pixel: computed as a 1 x 3 image
        return _xyz2luv(arr[None], illuminant, observer)[0]
    white = _white(illuminant, observer, arr.dtype)
    x, y, z = arr[..., 0], arr[..., 1], arr[..., 2]
    eps = np.finfo(arr.dtype).eps
    lum = y / white[1]
    mask = lum > _LAB_EPSILON
    lum[mask] = 116.0 * np.cbrt(lum[mask]) - 16.0
    lum[~mask] = _LUV_KAPPA * lum[~mask]
    u0, v0 = _white_uv(white)
    denominator = x + 15.0 * y + 3.0 * z + eps
    u = 4.0 * x / denominator
    v = 9.0 * y / denominator
    u = 13.0 * lum * (u - u0)
    v = 13.0 * lum * (v - v0)
    return np.stack((lum, u, v), axis=-1)


def _luv2xyz(arr: NDArray, illuminant: Any, observer: Any) -> NDArray:
    white = _white(illuminant, observer, arr.dtype)
    lum, u, v = arr[..., 0], arr[..., 1], arr[..., 2]
    eps = np.finfo(arr.dtype).eps
    y = lum.copy()
    mask = y > _LUV_L_EPSILON
    y[mask] = np.power((y[mask] + 16.0) / 116.0, 3.0)
    y[~mask] = y[~mask] / _LUV_KAPPA
    y *= white[1]
    u0, v0 = _white_uv(white)
    a = u0 + u / (13.0 * lum + eps)
    b = v0 + v / (13.0 * lum + eps)
    c = 3 * y * (5 * b - 3)
    z = ((a - 4) * c - 15 * a * b * y) / (12 * b)
    x = -(c / b + 3 * z)
    return np.stack((x, y, z), axis=-1)


@_quiet
def xyz2luv(
    xyz: ArrayLike, illuminant: str = "D65", observer: str = "2", *, channel_axis: int = -1
) -> NDArray:
    """``skimage.color.xyz2luv``: CIE 1976 L*u*v* with scikit-image's constants.

    Parameters
    ----------
    xyz : (..., 3, ...) array_like
        CIE XYZ, Y of white = 1, 3 channels along `channel_axis`.
    %(white)s
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `xyz`, %(float)s

    Notes
    -----
    ``L = 116 cbrt(Y / Yn) - 16`` above 0.008856, else ``903.3 Y / Yn``;
    ``u' = 4 X / (X + 15 Y + 3 Z + eps)``, ``v' = 9 Y / (X + 15 Y + 3 Z + eps)`` with
    eps the machine epsilon of the float type (so black gives (0, 0, 0) without a
    division by zero); ``u = 13 L (u' - u'n)``, ``v = 13 L (v' - v'n)``.

    Examples
    --------
    >>> xyz2luv(np.array([0.0, 0.0, 0.0])).tolist()
    [0.0, 0.0, 0.0]
    """
    arr, axis = _prepare(xyz, "xyz", channel_axis)
    return _back(_xyz2luv(arr, illuminant, observer), axis)


@_quiet
def luv2xyz(
    luv: ArrayLike, illuminant: str = "D65", observer: str = "2", *, channel_axis: int = -1
) -> NDArray:
    """``skimage.color.luv2xyz``: the inverse of `xyz2luv`; no clipping, no warning.

    Parameters
    ----------
    luv : (..., 3, ...) array_like
        L*u*v*, 3 channels along `channel_axis`.
    %(white)s
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `luv`, %(float)s

    Notes
    -----
    ``Y = ((L + 16) / 116) ** 3`` above L = 7.999625, else ``L / 903.3``, times Yn;
    ``a = u'n + u / (13 L + eps)``, ``b = v'n + v / (13 L + eps)``,
    ``c = 3 Y (5 b - 3)``, ``Z = ((a - 4) c - 15 a b Y) / (12 b)``, ``X = -(c / b + 3 Z)``.

    Examples
    --------
    >>> luv2xyz(np.array([0.0, 0.0, 0.0])).tolist()
    [0.0, 0.0, 0.0]
    """
    arr, axis = _prepare(luv, "luv", channel_axis)
    return _back(_luv2xyz(arr, illuminant, observer), axis)


@_quiet
def rgb2luv(rgb: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.rgb2luv``: ``xyz2luv(rgb2xyz(rgb))``, D65 2-degree only.

    Parameters
    ----------
    rgb : (..., 3, ...) array_like
        sRGB image, 3 channels along `channel_axis`.
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `rgb`, %(float)s

    Examples
    --------
    >>> rgb2luv(np.array([255, 255, 255], np.uint8)).round(2).tolist()
    [100.0, 0.0, -0.0]
    """
    arr, axis = _prepare(rgb, "rgb", channel_axis)
    return _back(_xyz2luv(_rgb2xyz(arr), "D65", "2"), axis)


@_quiet
def luv2rgb(luv: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.luv2rgb``: ``xyz2rgb(luv2xyz(luv))``, D65 2-degree, clipped to [0, 1].

    Parameters
    ----------
    luv : (..., 3, ...) array_like
        L*u*v*, 3 channels along `channel_axis`.
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `luv`, %(float)s, in [0, 1]

    Examples
    --------
    >>> luv2rgb(np.array([0.0, 0.0, 0.0])).tolist()
    [0.0, 0.0, 0.0]
    """
    arr, axis = _prepare(luv, "luv", channel_axis)
    return _back(_xyz2rgb(_luv2xyz(arr, "D65", "2")), axis)


# --- YCbCr, YUV -------------------------------------------------------------------------------


@_quiet
def rgb2ycbcr(rgb: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.rgb2ycbcr``: BT.601 studio-range Y'CbCr as floats (Y 16..235).

    Parameters
    ----------
    rgb : (..., 3, ...) array_like
        RGB image, 3 channels along `channel_axis`.
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `rgb`, %(float)s
        Channels (Y, Cb, Cr); Y in 16..235 and Cb, Cr in 16..240 for [0, 1] input,
        not rounded or clipped.

    Notes
    -----
    ``rgb @ M.T + (16, 128, 128)`` with M rows (65.481, 128.553, 24.966),
    (-37.797, -74.203, 112.0), (112.0, -93.786, -18.214). OpenCV's YCrCb is full range
    and ordered (Y, Cr, Cb).

    Examples
    --------
    >>> rgb2ycbcr(np.array([0, 0, 0], np.uint8)).tolist()
    [16.0, 128.0, 128.0]
    """
    arr, axis = _prepare(rgb, "rgb", channel_axis)
    out = _product(arr, _YCBCR_FROM_RGB)
    for c, offset in enumerate(_YCBCR_OFFSET):
        out[..., c] += offset
    return _back(out, axis)


@_quiet
def ycbcr2rgb(ycbcr: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.ycbcr2rgb``: the inverse of `rgb2ycbcr`, not clipped.

    Parameters
    ----------
    ycbcr : (..., 3, ...) array_like
        (Y, Cb, Cr), 3 channels along `channel_axis`; floats in the studio range
        (Y 16..235, C 16..240).
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `ycbcr`, %(float)s

    Raises
    ------
    TypeError
        For bool input (scikit-image cannot subtract the offsets from it).
    OverflowError
        For int8 input (128 does not fit in it).

    Notes
    -----
    The offsets (16, 128, 128) are subtracted *in the input dtype*, before the float
    conversion, as scikit-image does: for uint8 and uint16 that wraps around (0 - 16
    = 240 in uint8) and the result of integer input is not a meaningful colour,
    but it is scikit-image's, bit for bit. The matrix is the numerical inverse
    (``scipy.linalg.inv``) of `rgb2ycbcr`'s.

    Examples
    --------
    >>> ycbcr2rgb(np.array([235.0, 128.0, 128.0])).round(12).tolist()
    [1.0, 1.0, 1.0]
    """
    raw, axis = _channels_last(ycbcr, "ycbcr", channel_axis)
    if raw.dtype.kind == "b":
        raise TypeError("ycbcr must be numeric; bool values cannot be offset by (16, 128, 128)")
    if raw.dtype == np.int8:
        raise OverflowError("ycbcr of dtype int8 cannot hold the offset 128; use int16 or float")
    shifted = raw.copy()
    for c, offset in enumerate(_YCBCR_OFFSET):
        shifted[..., c] -= offset  # in the input dtype: integers wrap around
    return _back(_product(_as_float(shifted), _RGB_FROM_YCBCR), axis)


@_quiet
def rgb2yuv(rgb: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.rgb2yuv``: analogue YUV (BT.601 weights), no offsets, no clipping.

    Parameters
    ----------
    rgb : (..., 3, ...) array_like
        RGB image, 3 channels along `channel_axis`.
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `rgb`, %(float)s
        (Y, U, V), Y in [0, 1], U in +-0.436, V in +-0.615 for [0, 1] input.

    Notes
    -----
    Matrix rows (0.299, 0.587, 0.114), (-0.14714119, -0.28886916, 0.43601035),
    (0.61497538, -0.51496512, -0.10001026).

    Examples
    --------
    >>> rgb2yuv(np.array([255, 255, 255], np.uint8)).round(6).tolist()
    [1.0, 0.0, 0.0]
    """
    arr, axis = _prepare(rgb, "rgb", channel_axis)
    return _back(_product(arr, _YUV_FROM_RGB), axis)


@_quiet
def yuv2rgb(yuv: ArrayLike, *, channel_axis: int = -1) -> NDArray:
    """``skimage.color.yuv2rgb``: the inverse of `rgb2yuv` (numerically inverted matrix).

    Parameters
    ----------
    yuv : (..., 3, ...) array_like
        (Y, U, V), 3 channels along `channel_axis`.
    %(channel_axis)s

    Returns
    -------
    ndarray, the shape of `yuv`, %(float)s; not clipped

    Examples
    --------
    >>> yuv2rgb(np.array([1.0, 0.0, 0.0])).tolist()
    [1.0000000000000002, 1.0, 1.0000000000000002]
    """
    arr, axis = _prepare(yuv, "yuv", channel_axis)
    return _back(_product(arr, _RGB_FROM_YUV), axis)


# --- colour difference ------------------------------------------------------------------------


def _lab_pair(
    lab1: ArrayLike, lab2: ArrayLike
) -> tuple[NDArray, NDArray]:  # both in their common float type
    a = _array(lab1, "lab1")
    b = _array(lab2, "lab2")
    ft = np.result_type(_float_type(a.dtype), _float_type(b.dtype))
    return a.astype(ft, copy=False), b.astype(ft, copy=False)


def _planes(lab: NDArray, axis: int, name: str) -> tuple[NDArray, NDArray, NDArray]:
    """L, a, b: the first three entries along `axis`."""
    moved = np.moveaxis(lab, axis, 0)
    if moved.shape[0] < 3:
        raise ShapeError(
            f"{name} must have at least 3 channels (L, a, b) along channel_axis, got shape "
            f"{lab.shape}"
        )
    return moved[0], moved[1], moved[2]


@_quiet
def deltaE_cie76(lab1: ArrayLike, lab2: ArrayLike, channel_axis: int = -1) -> NDArray:
    """``skimage.color.deltaE_cie76``: the Euclidean distance in L*a*b*.

    Parameters
    ----------
    lab1, lab2 : (..., 3, ...) array_like
        L*a*b* colours with (at least) 3 channels along `channel_axis`; further
        channels are ignored. The two broadcast against each other (channel axis
        removed), whatever their numbers of dimensions.
    %(channel_axis)s

    Returns
    -------
    ndarray of float64 (float32 when both are float16/float32)
        Integers are taken as numbers (not scaled); a single pair gives a 0-d value.

    Examples
    --------
    >>> float(deltaE_cie76([50.0, 0.0, 0.0], [53.0, 4.0, 0.0]))
    5.0
    """
    a, b = _lab_pair(lab1, lab2)
    l1, a1, b1 = _planes(a, _axis(channel_axis, a.ndim, "lab1"), "lab1")
    l2, a2, b2 = _planes(b, _axis(channel_axis, b.ndim, "lab2"), "lab2")
    return np.sqrt((l2 - l1) ** 2 + (a2 - a1) ** 2 + (b2 - b1) ** 2)


@_quiet
def deltaE_ciede2000(
    lab1: ArrayLike,
    lab2: ArrayLike,
    kL: float = 1,
    kC: float = 1,
    kH: float = 1,
    *,
    channel_axis: int = -1,
) -> NDArray:
    """``skimage.color.deltaE_ciede2000``: the CIEDE2000 colour difference.

    Parameters
    ----------
    lab1, lab2 : (..., 3, ...) array_like
        L*a*b* colours with (at least) 3 channels along `channel_axis`, of the same
        number of dimensions (they broadcast against each other).
    kL, kC, kH : float, optional
        Weights of lightness, chroma and hue (1 for the reference conditions). A
        NumPy float64 weight makes a float32 computation float64, as in
        scikit-image.
    channel_axis : int, optional
        Taken modulo the number of dimensions (so it is never out of bounds), and
        ignored for a single pair of shape (3,), as in scikit-image.

    Returns
    -------
    ndarray of float64 (float32 when both are float16/float32)

    Raises
    ------
    ValueError
        If the two have different numbers of dimensions (a ShapeError; scikit-image
        fails with one ValueError or another there), or fewer than 3 channels.

    Notes
    -----
    Sharma, Wu and Dalal's formula in radians: ``G = 0.5 (1 - sqrt(C7 / (C7 + 25^7)))``
    of the mean chroma, a' = (1 + G) a, hue angles in [0, 2 pi); a hue difference
    beyond +-pi (strictly) is wrapped and is 0 where ``C'1 C'2 = 0``; the mean hue is
    shifted by 2 pi across the seam and is ``h'1 + h'2`` (not halved) where
    ``C'1 C'2 = 0``. The squared sum is clamped at 0 before the square root.
    kL = 0 (and the like) gives inf/NaN; scikit-image also warns there, this
    function does not. The core's `cvref.color.delta_e` computes the same formula
    in degrees (conformance entry ``delta_e/skimage``).

    References
    ----------
    .. [1] G. Sharma, W. Wu, E. N. Dalal, "The CIEDE2000 color-difference formula:
       implementation notes, supplementary test data, and mathematical
       observations", Color Research & Application 30(1), 2005, pp. 21-30.

    Examples
    --------
    >>> round(float(deltaE_ciede2000([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485])), 4)
    2.0425
    """
    first, second = _lab_pair(lab1, lab2)
    if first.ndim != second.ndim:
        raise ShapeError(
            f"lab1 and lab2 must have the same number of dimensions, got shapes {first.shape} "
            f"and {second.shape}"
        )
    if first.ndim == 0:
        raise ShapeError("lab1 and lab2 must have a channel axis, got 0-d arrays")
    axis = _index(channel_axis) % first.ndim
    single = first.ndim == 1
    if single:  # one pair: the channel axis is the only one, whatever channel_axis says
        first, second, axis = first[None], second[None], 1
    l1, a1, b1 = _planes(first, axis, "lab1")
    l2, a2, b2 = _planes(second, axis, "lab2")
    result = _ciede2000(l1, a1, b1, l2, a2, b2, kL, kC, kH)
    return result[0] if single else result


def _ciede2000(
    l1: NDArray,
    a1: NDArray,
    b1: NDArray,
    l2: NDArray,
    a2: NDArray,
    b2: NDArray,
    kL: Any,
    kC: Any,
    kH: Any,
) -> NDArray:
    two_pi = 2 * np.pi
    c_mean = 0.5 * (np.hypot(a1, b1) + np.hypot(a2, b2))
    c7 = c_mean**7
    g = 0.5 * (1 - np.sqrt(c7 / (c7 + 25**7)))
    scale = 1 + g
    c1, h1 = np.hypot(a1 * scale, b1), np.arctan2(b1, a1 * scale)
    c2, h2 = np.hypot(a2 * scale, b2), np.arctan2(b2, a2 * scale)
    # in place, with a float64 addend: float32 angles get the sum rounded once
    h1 += (h1 < 0) * two_pi
    h2 += (h2 < 0) * two_pi

    l_mean = 0.5 * (l1 + l2)
    tmp = (l_mean - 50) ** 2
    sl = 1 + 0.015 * tmp / np.sqrt(20 + tmp)
    l_term = (l2 - l1) / (kL * sl)

    c_mean = 0.5 * (c1 + c2)
    sc = 1 + 0.045 * c_mean
    c_term = (c2 - c1) / (kC * sc)

    h_diff = h2 - h1
    h_sum = h1 + h2
    cc = c1 * c2
    dh = h_diff.copy()
    dh[h_diff > np.pi] -= two_pi
    dh[h_diff < -np.pi] += two_pi
    dh[cc == 0.0] = 0.0
    dh_term = 2 * np.sqrt(cc) * np.sin(dh / 2)

    h_mean = h_sum.copy()
    across = (cc != 0.0) & (np.abs(h_diff) > np.pi)
    h_mean[across & (h_sum < two_pi)] += two_pi
    h_mean[across & (h_sum >= two_pi)] -= two_pi
    h_mean[cc == 0.0] *= 2
    h_mean *= 0.5

    t = (
        1
        - 0.17 * np.cos(h_mean - np.deg2rad(30))
        + 0.24 * np.cos(2 * h_mean)
        + 0.32 * np.cos(3 * h_mean + np.deg2rad(6))
        - 0.20 * np.cos(4 * h_mean - np.deg2rad(63))
    )
    sh = 1 + 0.015 * c_mean * t
    h_term = dh_term / (kH * sh)

    c7 = c_mean**7
    rc = 2 * np.sqrt(c7 / (c7 + 25**7))
    d_theta = np.deg2rad(30) * np.exp(-(((np.rad2deg(h_mean) - 275) / 25) ** 2))
    r_term = -np.sin(2 * d_theta) * rc * c_term * h_term

    de2 = l_term**2
    de2 += c_term**2
    de2 += h_term**2
    de2 += r_term
    return np.sqrt(np.maximum(de2, 0))


fill_docs(_DOCS, *(globals()[_name] for _name in __all__))
