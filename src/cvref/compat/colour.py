"""colour-science compatibility profile: the same names, signatures and results.

``from cvref.compat import colour`` then ``colour.XYZ_to_Lab(XYZ)`` gives the numbers
of colour-science 0.4.7's ``colour.XYZ_to_Lab(XYZ)``, bit for bit, on the supported
inputs; every function is a conformance entry ``<name>/colour``.

=================  ==========================================================
function           what
=================  ==========================================================
`cctf_encoding`    sRGB inverse EOTF (linear -> encoded), ``function='sRGB'``
`cctf_decoding`    sRGB EOTF (encoded -> linear)
`sRGB_to_XYZ`      sRGB -> CIE XYZ (decodes and adapts to `illuminant`)
`XYZ_to_sRGB`      CIE XYZ -> sRGB
`XYZ_to_Lab`       CIE XYZ -> CIE 1976 L*a*b*; `Lab_to_XYZ`
`XYZ_to_Luv`       CIE XYZ -> CIE 1976 L*u*v*; `Luv_to_XYZ`
`RGB_to_HSV`       hexcone hue, saturation, value in [0, 1]; `HSV_to_RGB`
`RGB_to_HSL`       hue, saturation, lightness in [0, 1]; `HSL_to_RGB`
`RGB_to_YCbCr`     Y'CbCr with `K`, bit depths, legal/full range, int/float;
                   `YCbCr_to_RGB`; the `WEIGHTS_YCBCR` table of K
`RGB_to_CMY`       ``1 - RGB``; `CMY_to_RGB`
`CMY_to_CMYK`      black extraction; `CMYK_to_CMY`
`delta_E`          colour difference, ``'CIE 1976'`` and ``'CIE 2000'``
=================  ==========================================================

Conventions of colour-science that this profile reproduces (each measured by
calling colour-science 0.4.7 as a black box on x86-64, NumPy 2.5):

- Every input is converted to float64 and every float output is float64, whatever
  the input dtype: float32 is widened, integers (uint8 too) are taken as numbers,
  not scaled (``RGB_to_CMY(uint8 [1, 2, 3])`` is ``[0., -1., -2.]``). A 0-d input
  gives a NumPy float64 scalar. ``RGB_to_YCbCr``/``YCbCr_to_RGB`` with
  ``out_int=True`` return int64.
- Values outside the nominal ranges (negative, above 1) are accepted and not
  clipped, except by ``out_int`` with ``clamp_int``.
- Domain-range scale 'reference' (colour-science's default): XYZ with Y of white
  = 1, L* in 0..100, HSV/HSL in 0..1. The scales '1' and '100' of
  ``colour.set_domain_range_scale`` are not supported; this profile never reads
  colour-science's global state.
- Illuminants are CIE xy chromaticities, default D65 (0.3127, 0.3290); the white
  XYZ is ``((1 / y) x, 1, (1 / y) (1 - (x + y)))`` (that grouping; ``x / y``
  differs in the last bit for some xy).
- The sRGB matrices are IEC 61966-2-1's 4-decimal ones (RGB -> XYZ 0.4124, ...;
  XYZ -> RGB 3.2406, ..., not the inverse of the former). Matrix-vector products
  round as ``fma(m2, v2, fma(m0, v0, m1 v1))`` per row (NumPy's product kernel on
  this platform), emulated exactly with :func:`cvref._core.fma.fma64`.
- ``sRGB_to_XYZ``/``XYZ_to_sRGB`` always apply the chromatic adaptation matrix
  when a transform is named, even to the sRGB white itself (a near-identity
  matrix, so the default path differs from a bare matrix product by ~1e-17).
- Divisions that colour-science makes "safe" (Luv's chromaticities, HSV/HSL
  saturation and hue) give 0 wherever the quotient is NaN or infinite: black maps
  to L*u*v* (0, 0, 0) and a NaN in X yields u* = -13 L* u'n, not NaN.

Not emulated (a clear error instead of a different answer): transfer functions
other than sRGB, ``delta_E`` methods other than CIE 1976 / CIE 2000 (and
``textiles=True``), chromatic adaptation transforms other than CAT02, Bradford,
Von Kries and XYZ Scaling, xyY (3-value) illuminants, complex input.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.docs import fill_docs
from cvref._core.errors import ShapeError
from cvref._core.fma import fma64
from cvref._core.validate import check_array
from cvref.color import cmyk_to_cmy, delta_e, linear_to_srgb, rgb_to_cmy

__all__ = [
    "WEIGHTS_YCBCR",
    "CMYK_to_CMY",
    "CMY_to_CMYK",
    "CMY_to_RGB",
    "HSL_to_RGB",
    "HSV_to_RGB",
    "Lab_to_XYZ",
    "Luv_to_XYZ",
    "RGB_to_CMY",
    "RGB_to_HSL",
    "RGB_to_HSV",
    "RGB_to_YCbCr",
    "XYZ_to_Lab",
    "XYZ_to_Luv",
    "XYZ_to_sRGB",
    "YCbCr_to_RGB",
    "cctf_decoding",
    "cctf_encoding",
    "delta_E",
    "sRGB_to_XYZ",
]


def _constant(values: Any) -> NDArray[np.float64]:
    out = np.array(values, dtype=np.float64)
    out.flags.writeable = False
    return out


#: CIE D65, 2-degree observer, as xy (colour's ``CCS_ILLUMINANTS[...]['D65']``).
_D65 = _constant([0.3127, 0.3290])

#: IEC 61966-2-1 sRGB matrices as colour-science 0.4.7 uses them: the standard's
#: 4-decimal RGB -> XYZ matrix and its published 4-decimal inverse (spec section 4;
#: measured: unit RGB vectors give these columns, XYZ_to_sRGB uses the second).
_SRGB_TO_XYZ = _constant(
    [[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]
)
_XYZ_TO_SRGB = _constant(
    [[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]]
)

#: sRGB thresholds: encoding's is the standard's 0.0031308; decoding's is colour's
#: ``12.92 * 0.0031308`` rounded, 0.040449936 (spec section 4 and trap 24; measured:
#: 0.040449936 decodes linearly, 0.04045 by the power law).
_ENCODING_THRESHOLD = 0.0031308
_DECODING_THRESHOLD = 0.040449936

#: CIE constants as colour applies them: ``t > 216/24389`` selects the cube root,
#: else ``(841/108) t + 16/116``; inverse ``f > 6/29`` selects ``f**3``, else
#: ``(f - 16/116) (108/841)`` (black-box measurement: these literal forms are exact;
#: cbrt or ``(kappa t + 16) / 116`` differ by up to 4.6e-13).
_EPSILON = 216 / 24389
_F_SLOPE = 841 / 108
_F_INVERSE_SLOPE = 108 / 841
_F_OFFSET = 16 / 116
_F_KNEE = 6 / 29

#: Cone-response matrices of the chromatic adaptation transforms (spec section 4).
_CAT_MATRICES: dict[str, NDArray[np.float64]] = {
    "CAT02": _constant(
        [[0.7328, 0.4296, -0.1624], [-0.7036, 1.6975, 0.0061], [0.0030, 0.0136, 0.9834]]
    ),
    "Bradford": _constant(
        [[0.8951, 0.2664, -0.1614], [-0.7502, 1.7135, 0.0367], [0.0389, -0.0685, 1.0296]]
    ),
    "Von Kries": _constant(
        [[0.40024, 0.7076, -0.08081], [-0.2263, 1.16532, 0.0457], [0.0, 0.0, 0.91822]]
    ),
    "XYZ Scaling": _constant(np.eye(3)),
}
#: colour-science's other transforms: known there, not emulated here.
_CAT_OTHER = (
    "Bianco 2010",
    "Bianco PC 2010",
    "CAT02 Brill 2008",
    "CAT16",
    "CMCCAT2000",
    "CMCCAT97",
    "Fairchild",
    "Sharp",
)

#: Luma weights (Kr, Kb) of colour's ``WEIGHTS_YCBCR``.
WEIGHTS_YCBCR: dict[str, NDArray[np.float64]] = {
    "ITU-R BT.601": _constant([0.299, 0.114]),
    "ITU-R BT.709": _constant([0.2126, 0.0722]),
    "ITU-R BT.2020": _constant([0.2627, 0.0593]),
    "SMPTE-240M": _constant([0.2122, 0.0865]),
}

_DELTA_E = {"cie 1976": "CIE 1976", "cie1976": "CIE 1976", "cie 2000": "CIE 2000"}
_DELTA_E["cie2000"] = "CIE 2000"
_DELTA_E_OTHER = (
    "CIE 1994",
    "CMC",
    "ITP",
    "CAM02-LCD",
    "CAM02-SCD",
    "CAM02-UCS",
    "CAM16-LCD",
    "CAM16-SCD",
    "CAM16-UCS",
    "DIN99",
    "HyAB",
    "HyCH",
    "cie1994",
)

# --- docstring pieces shared by several functions (filled in at the end of the module) ---

_KWARGS_DOC = """
    **kwargs
        Accepted and ignored, as colour-science ignores keywords the function
        does not take."""

_DOCS = {
    "kwargs": _KWARGS_DOC,
    "cctf": f"""
    function : {{"sRGB"}}, optional
        The transfer function, case-insensitive. Other names raise.{_KWARGS_DOC}

    Returns
    -------
    ndarray of float64, same shape (a float64 scalar for 0-d input)

    Raises
    ------
    NotImplementedError
        If `function` is not 'sRGB'.""",
    "illuminant": """
    illuminant : (2,) array_like, optional
        xy of the reference white. Default D65.""",
    "transform": "chromatic_adaptation_transform : {"
    + ", ".join(f'"{name}"' for name in _CAT_MATRICES)
    + "} or None, optional",
}


# --- helpers --------------------------------------------------------------------------


def _float(value: ArrayLike, name: str, channels: int | None = None) -> NDArray[np.float64]:
    """`value` as a new float64 array (colour's ``as_float_array``), last axis checked."""
    arr = check_array(value, name)
    if channels is not None and (arr.ndim < 1 or arr.shape[-1] != channels):
        raise ShapeError(
            f"{name} must have {channels} values on its last axis, got shape {arr.shape}"
        )
    return arr.astype(np.float64)


def _result(values: NDArray) -> Any:
    """0-d results as a NumPy scalar, as colour-science returns them."""
    return values[()] if values.ndim == 0 else values


def _rows(x: NDArray) -> NDArray:
    """A single (C,) pixel as a (1, C) row: NumPy's power and cube root round
    differently on 0-d values (libm) than on arrays (SIMD), and colour-science
    computes a pixel as an array."""
    return x[None] if x.ndim == 1 else x


def _unrows(out: NDArray, x: NDArray) -> NDArray:
    """Undo `_rows` on an output."""
    return out[0] if x.ndim == 1 else out


def _pixels(value: ArrayLike, name: str, channels: int = 3) -> tuple[NDArray, NDArray]:
    """``(src, rows)``: `value` as `_float` checks it, and that as `_rows` shapes it.
    Compute on ``rows``, then return ``_unrows(out, src)``."""
    src = _float(value, name, channels)
    return src, _rows(src)


def _channels(x: NDArray) -> tuple[NDArray, NDArray, NDArray]:
    """The first three channels of `x` (views)."""
    return x[..., 0], x[..., 1], x[..., 2]


def _core(function: Any, value: ArrayLike, name: str, channels: int) -> NDArray[np.float64]:
    """A `cvref.color` core function on `value` in float64, quiet on non-finite input
    (inf * 0, inf - inf)."""
    with np.errstate(invalid="ignore", over="ignore"):
        return function(_float(value, name, channels))


def _safe_divide(a: ArrayLike, b: ArrayLike) -> NDArray[np.float64]:
    """``a / b`` with NaN and infinite quotients replaced by 0 (colour's safe division)."""
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        q = np.true_divide(a, b)
    return np.where(np.isfinite(q), q, 0.0)


def _dot(matrix: NDArray, v: NDArray) -> NDArray[np.float64]:
    """``matrix @ v`` per pixel, each row rounded as ``fma(m2, v2, fma(m0, v0, m1 v1))``."""
    with np.errstate(invalid="ignore", over="ignore"):  # 0 * inf for non-finite input
        return np.stack(
            [
                fma64(
                    matrix[i, 2],
                    v[..., 2],
                    fma64(matrix[i, 0], v[..., 0], matrix[i, 1] * v[..., 1]),
                )
                for i in range(3)
            ],
            axis=-1,
        )


def _illuminant(value: ArrayLike, name: str = "illuminant") -> NDArray[np.float64]:
    xy = check_array(value, name).astype(np.float64)
    if xy.shape != (2,):
        raise ShapeError(
            f"{name} must be CIE xy chromaticity coordinates of shape (2,), got shape "
            f"{xy.shape} (xyY or XYZ illuminants are not emulated)"
        )
    if not np.all(np.isfinite(xy)) or xy[1] == 0:
        raise ValueError(f"{name} must be finite xy with y != 0, got {xy.tolist()}")
    return xy


def _white(xy: NDArray) -> NDArray[np.float64]:
    """XYZ (Y = 1) of chromaticity `xy`, grouped as colour-science does."""
    x, y = float(xy[0]), float(xy[1])
    return np.array([(1 / y) * x, 1.0, (1 / y) * (1 - (x + y))])


def _transform(value: object) -> str | None:
    if value is None:
        return None
    if not isinstance(value, str):
        raise TypeError(
            f"chromatic_adaptation_transform must be a str or None, got {type(value).__name__}"
        )
    for key in _CAT_MATRICES:
        if value.lower() == key.lower():
            return key
    if value.lower() in (k.lower() for k in _CAT_OTHER):
        raise NotImplementedError(
            f"chromatic_adaptation_transform={value!r} is not emulated; use one of "
            f"{', '.join(repr(k) for k in _CAT_MATRICES)} or None"
        )
    raise ValueError(
        f"chromatic_adaptation_transform must be one of "
        f"{', '.join(repr(k) for k in (*_CAT_MATRICES, *_CAT_OTHER))} or None, got {value!r}"
    )


def _adaptation(source: NDArray, target: NDArray, transform: str) -> NDArray[np.float64]:
    """Von Kries adaptation matrix from white `source` to white `target` (XYZ)."""
    cone = _CAT_MATRICES[transform]
    return np.linalg.inv(cone) @ np.diag((cone @ target) / (cone @ source)) @ cone


def _apply_cctf(curve: Any, value: ArrayLike, function: object) -> Any:
    """`curve` on `value` in float64, after checking that `function` names sRGB."""
    if not isinstance(function, str):
        raise TypeError(f"function must be a str, got {type(function).__name__}")
    if function.lower() != "srgb":
        raise NotImplementedError(
            f"function={function!r} is not emulated: cvref.compat.colour implements only "
            "'sRGB' (colour-science knows many more transfer functions)"
        )
    x = _float(value, "value")
    return _result(curve(np.atleast_1d(x)).reshape(x.shape))


def _decode(x: NDArray) -> NDArray[np.float64]:
    with np.errstate(invalid="ignore"):
        return np.where(x <= _DECODING_THRESHOLD, x / 12.92, ((x + 0.055) / 1.055) ** 2.4)


# --- transfer functions -----------------------------------------------------------------


def cctf_encoding(value: ArrayLike, function: str = "sRGB", **kwargs: Any) -> Any:
    """``colour.cctf_encoding``: encode linear values with the sRGB inverse EOTF.

    Parameters
    ----------
    value : array_like of any real dtype, any shape
        Linear light, nominally in [0, 1]; integers are taken as numbers.%(cctf)s

    Notes
    -----
    ``V = 12.92 L`` for ``L <= 0.0031308`` (negative values too), else
    ``1.055 L**(1/2.4) - 0.055``; `cvref.color.linear_to_srgb` in float64. NaN
    stays NaN.

    Examples
    --------
    >>> cctf_encoding([0.0, 0.0031308, 0.5, 1.0]).round(9).tolist()
    [0.0, 0.040449936, 0.735356983, 1.0]
    """
    return _apply_cctf(linear_to_srgb, value, function)


def cctf_decoding(value: ArrayLike, function: str = "sRGB", **kwargs: Any) -> Any:
    """``colour.cctf_decoding``: decode sRGB values to linear light (the sRGB EOTF).

    Parameters
    ----------
    value : array_like of any real dtype, any shape
        Encoded values, nominally in [0, 1]; integers are taken as numbers.%(cctf)s

    Notes
    -----
    ``L = V / 12.92`` for ``V <= 0.040449936``, else ``((V + 0.055) / 1.055)**2.4``.
    colour's threshold is ``12.92 * 0.0031308`` (IEC 61966-2-1 and the cvref core
    use 0.04045); values in (0.040449936, 0.04045] decode differently (by < 1e-9).

    Examples
    --------
    >>> cctf_decoding([0.0, 0.04045, 0.5, 1.0]).round(9).tolist()
    [0.0, 0.003130807, 0.214041140, 1.0]
    """
    return _apply_cctf(_decode, value, function)


# --- sRGB <-> XYZ -----------------------------------------------------------------------


def sRGB_to_XYZ(
    RGB: ArrayLike,
    illuminant: ArrayLike = _D65,
    chromatic_adaptation_transform: str | None = "CAT02",
    apply_cctf_decoding: bool = True,
) -> NDArray[np.float64]:
    """``colour.sRGB_to_XYZ``: CIE XYZ from sRGB, adapted to `illuminant`.

    Parameters
    ----------
    RGB : (..., 3) array_like of any real dtype
        sRGB values in [0, 1] (integers are taken as numbers, not scaled).
    illuminant : (2,) array_like, optional
        xy of the white the XYZ values are adapted to. Default D65.
    %(transform)s
        The Von Kries-type transform from the sRGB white (D65) to `illuminant`,
        case-insensitive; None skips the adaptation.
    apply_cctf_decoding : bool, optional
        Decode the sRGB transfer function first (default), or take `RGB` as linear.

    Returns
    -------
    (..., 3) ndarray of float64

    Raises
    ------
    NotImplementedError
        For colour-science's other transforms (CAT16, Sharp, ...).
    ShapeError
        If `RGB` has no last axis of 3, or `illuminant` is not (2,).

    Notes
    -----
    ``XYZ = A (M cctf_decoding(RGB))`` with M the 4-decimal IEC matrix and
    ``A = C^-1 diag(C w_t / C w_s) C`` (C the transform's cone matrix). With a
    transform named, A is applied even when `illuminant` is the sRGB white (it is
    then the identity up to 3e-17). The cvref core (`cvref.color.rgb_to_xyz`)
    derives M from the primaries instead (up to 6e-5 apart).

    Examples
    --------
    >>> sRGB_to_XYZ([1.0, 1.0, 1.0]).round(6).tolist()
    [0.9505, 1.0, 1.089]
    """
    src, rgb = _pixels(RGB, "RGB")
    transform = _transform(chromatic_adaptation_transform)
    target = _illuminant(illuminant)
    if apply_cctf_decoding:
        rgb = _decode(rgb)
    xyz = _dot(_SRGB_TO_XYZ, rgb)
    if transform is not None:
        xyz = _dot(_adaptation(_white(_D65), _white(target), transform), xyz)
    return _unrows(xyz, src)


def XYZ_to_sRGB(
    XYZ: ArrayLike,
    illuminant: ArrayLike = _D65,
    chromatic_adaptation_transform: str | None = "CAT02",
    apply_cctf_encoding: bool = True,
) -> NDArray[np.float64]:
    """``colour.XYZ_to_sRGB``: sRGB from CIE XYZ relative to `illuminant`; not clipped.

    Parameters
    ----------
    XYZ : (..., 3) array_like of any real dtype
        XYZ with Y of white = 1.
    illuminant : (2,) array_like, optional
        xy of the white of `XYZ`. Default D65.
    %(transform)s
        The transform from `illuminant` to the sRGB white; None skips it.
    apply_cctf_encoding : bool, optional
        Encode with the sRGB transfer function (default), or return linear RGB.

    Returns
    -------
    (..., 3) ndarray of float64; out-of-gamut values fall outside [0, 1].

    Raises
    ------
    NotImplementedError
        For colour-science's other transforms.
    ShapeError
        If `XYZ` has no last axis of 3, or `illuminant` is not (2,).

    Notes
    -----
    ``RGB = cctf_encoding(M' (A XYZ))`` with M' the published 4-decimal inverse
    (3.2406, -1.5372, ...), which is not the exact inverse of `sRGB_to_XYZ`'s
    matrix: a round trip is off by up to ~1e-4.

    Examples
    --------
    >>> XYZ_to_sRGB([0.9505, 1.0, 1.089]).round(4).tolist()
    [1.0, 1.0, 1.0]
    """
    src, xyz = _pixels(XYZ, "XYZ")
    transform = _transform(chromatic_adaptation_transform)
    source = _illuminant(illuminant)
    if transform is not None:
        xyz = _dot(_adaptation(_white(source), _white(_D65), transform), xyz)
    rgb = _dot(_XYZ_TO_SRGB, xyz)
    return _unrows(linear_to_srgb(rgb) if apply_cctf_encoding else rgb, src)


# --- CIE L*a*b* and L*u*v* -----------------------------------------------------------------


def _f(t: NDArray) -> NDArray[np.float64]:
    with np.errstate(invalid="ignore"):  # the cube root of negatives is not selected
        return np.where(t > _EPSILON, t ** (1 / 3), _F_SLOPE * t + _F_OFFSET)


def _f_inverse(f: NDArray, white: float) -> NDArray[np.float64]:
    return np.where(f > _F_KNEE, white * f**3, white * (f - _F_OFFSET) * _F_INVERSE_SLOPE)


def XYZ_to_Lab(XYZ: ArrayLike, illuminant: ArrayLike = _D65) -> NDArray[np.float64]:
    """``colour.XYZ_to_Lab``: CIE 1976 L*a*b* of XYZ relative to `illuminant`.

    Parameters
    ----------
    XYZ : (..., 3) array_like of any real dtype
        XYZ with Y of white = 1.%(illuminant)s

    Returns
    -------
    (..., 3) ndarray of float64
        L* in 0..100 for Y in [0, 1]; a NaN in one of X, Y, Z gives NaN only in
        the channels that use it.

    Notes
    -----
    ``L = 116 f(Y/Yn) - 16``, ``a = 500 (f(X/Xn) - f(Y/Yn))``,
    ``b = 200 (f(Y/Yn) - f(Z/Zn))`` with ``f(t) = t**(1/3)`` for ``t > 216/24389``,
    else ``(841/108) t + 16/116``: the same CIE constants as `cvref.color.xyz_to_lab`,
    in colour's literal forms (the core's cbrt and ``(kappa t + 16) / 116`` are up
    to 4.6e-13 apart).

    Examples
    --------
    >>> XYZ_to_Lab([0.20654008, 0.12197225, 0.05136952]).round(6).tolist()
    [41.527875, 52.638583, 26.923179]
    """
    src, xyz = _pixels(XYZ, "XYZ")
    t = xyz / _white(_illuminant(illuminant))
    fx, fy, fz = (_f(c) for c in _channels(t))
    with np.errstate(invalid="ignore"):  # inf - inf for infinite input
        lab = np.stack([116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)], axis=-1)
    return _unrows(lab, src)


def Lab_to_XYZ(Lab: ArrayLike, illuminant: ArrayLike = _D65) -> NDArray[np.float64]:
    """``colour.Lab_to_XYZ``: CIE XYZ from L*a*b* relative to `illuminant`.

    Parameters
    ----------
    Lab : (..., 3) array_like of any real dtype
        L* in 0..100.%(illuminant)s

    Returns
    -------
    (..., 3) ndarray of float64; not clipped (negative values where f < 16/116).

    Notes
    -----
    ``fy = (L + 16) / 116``, ``fx = a / 500 + fy``, ``fz = fy - b / 200``; each
    ``X = Xn f**3`` for ``f > 6/29``, else ``Xn (f - 16/116) (108/841)``.

    Examples
    --------
    >>> Lab_to_XYZ([100.0, 0.0, 0.0]).round(6).tolist()
    [0.950456, 1.0, 1.089058]
    """
    src, lab = _pixels(Lab, "Lab")
    white = _white(_illuminant(illuminant))
    with np.errstate(invalid="ignore"):  # inf - inf for infinite input
        fy = (lab[..., 0] + 16) / 116
        fx = lab[..., 1] / 500 + fy
        fz = fy - lab[..., 2] / 200
        out = np.stack(
            [_f_inverse(f, w) for f, w in zip((fx, fy, fz), white, strict=True)], axis=-1
        )
    return _unrows(out, src)


def _luv_white(illuminant: ArrayLike) -> tuple[NDArray[np.float64], float, float]:
    """The white XYZ of `illuminant` and its chromaticity (u'n, v'n)."""
    white = _white(_illuminant(illuminant))
    d = white[0] + 15 * white[1] + 3 * white[2]
    return white, 4 * (white[0] / d), 9 * (white[1] / d)


def XYZ_to_Luv(XYZ: ArrayLike, illuminant: ArrayLike = _D65) -> NDArray[np.float64]:
    """``colour.XYZ_to_Luv``: CIE 1976 L*u*v* of XYZ relative to `illuminant`.

    Parameters
    ----------
    XYZ : (..., 3) array_like of any real dtype
        XYZ with Y of white = 1.%(illuminant)s

    Returns
    -------
    (..., 3) ndarray of float64

    Notes
    -----
    ``L = 116 f(Y/Yn) - 16`` as in `XYZ_to_Lab`; ``u = 13 L (u' - u'n)``,
    ``v = 13 L (v' - v'n)`` with ``u' = 4 (X / d)``, ``v' = 9 (Y / d)``,
    ``d = X + 15 Y + 3 Z``. The quotients are colour's safe divisions: 0 where
    they are NaN or infinite, so black gives (0, -0, -0) and a NaN in X or Z does
    not reach u*, v* (they become ``-13 L u'n``, ``-13 L v'n``).

    Examples
    --------
    >>> XYZ_to_Luv([0.20654008, 0.12197225, 0.05136952]).round(6).tolist()
    [41.527875, 96.836261, 17.752101]
    """
    src, xyz = _pixels(XYZ, "XYZ")
    white, un, vn = _luv_white(illuminant)
    x, y, z = _channels(xyz)
    with np.errstate(invalid="ignore"):  # inf - inf and inf * 0 for non-finite input
        lightness = 116 * _f(y / white[1]) - 16
        d = x + 15 * y + 3 * z
        u = 13 * lightness * (4 * _safe_divide(x, d) - un)
        v = 13 * lightness * (9 * _safe_divide(y, d) - vn)
    return _unrows(np.stack([lightness, u, v], axis=-1), src)


def Luv_to_XYZ(Luv: ArrayLike, illuminant: ArrayLike = _D65) -> NDArray[np.float64]:
    """``colour.Luv_to_XYZ``: CIE XYZ from L*u*v* relative to `illuminant`.

    Parameters
    ----------
    Luv : (..., 3) array_like of any real dtype
        L* in 0..100.%(illuminant)s

    Returns
    -------
    (..., 3) ndarray of float64

    Notes
    -----
    Y as in `Lab_to_XYZ`; then with ``a = (52 (L / (u + 13 L u'n)) - 1) / 3``,
    ``b = -5 Y``, ``d = Y (39 (L / (v + 13 L v'n)) - 5)``: ``X = (d - b) / (a + 1/3)``
    and ``Z = X a + b``. Quotients are safe divisions (0 where NaN or infinite), so
    L* = 0 gives (0, 0, -0) and a NaN in u* or v* gives X = 0 and Z = -5 Y.

    Examples
    --------
    >>> Luv_to_XYZ([41.52787, 96.836256, 17.758823]).round(6).tolist()
    [0.206535, 0.121972, 0.051353]
    """
    src, luv = _pixels(Luv, "Luv")
    white, un, vn = _luv_white(illuminant)
    lightness, u, v = _channels(luv)
    y = _f_inverse((lightness + 16) / 116, white[1])
    with np.errstate(invalid="ignore"):  # inf - inf for non-finite input
        a = (1 / 3) * (52 * _safe_divide(lightness, u + 13 * lightness * un) - 1)
        b = -5 * y
        d = y * (39 * _safe_divide(lightness, v + 13 * lightness * vn) - 5)
        x = _safe_divide(d - b, a + 1 / 3)
        z = x * a + b
    return _unrows(np.stack([x, y, z], axis=-1), src)


# --- HSV and HSL -----------------------------------------------------------------------


def _wrap(h: NDArray) -> NDArray[np.float64]:
    """`h` wrapped once into [0, 1]."""
    h = np.where(h < 0, h + 1, h)
    return np.where(h > 1, h - 1, h)


def _hue(rgb: NDArray, vmax: NDArray, delta: NDArray) -> NDArray[np.float64]:
    """Hue in [0, 1]: where channels tie for the maximum, blue wins, then green."""
    r, g, b = _channels(rgb)
    with np.errstate(invalid="ignore"):
        half = delta / 2
        dr, dg, db = (_safe_divide((vmax - c) / 6 + half, delta) for c in (r, g, b))
    h = np.where(
        b == vmax,
        (2 / 3) + dg - dr,
        np.where(g == vmax, (1 / 3) + dr - db, np.where(r == vmax, db - dg, 0.0)),
    )
    return np.where(delta == 0, 0.0, _wrap(h))


def _extremes(rgb: NDArray) -> tuple[NDArray, NDArray, NDArray]:
    vmax = np.max(rgb, axis=-1)
    vmin = np.min(rgb, axis=-1)
    with np.errstate(invalid="ignore"):
        return vmax, vmin, vmax - vmin


def RGB_to_HSV(RGB: ArrayLike) -> NDArray[np.float64]:
    """``colour.RGB_to_HSV``: hue, saturation, value, all in [0, 1] for RGB in [0, 1].

    Parameters
    ----------
    RGB : (..., 3) array_like of any real dtype

    Returns
    -------
    (..., 3) ndarray of float64
        (H, S, V); H = 0 and S = +-0 where max = min.

    Notes
    -----
    ``V = max``, ``S = (max - min) / max``; the hue from ``dX = ((max - X)/6 +
    delta/2) / delta``: ``dB - dG`` where R is the maximum, ``1/3 + dR - dB``
    where G is, ``2/3 + dG - dR`` where B is (blue wins ties, then green), wrapped
    into [0, 1]. Divisions are safe (0 where NaN or infinite). The cvref core
    (`cvref.color.rgb_to_hsv` with ``hue_scale=1``) agrees to ~1e-16 but breaks
    ties the other way round.

    Examples
    --------
    >>> RGB_to_HSV([0.45620519, 0.03081071, 0.04091952]).round(6).tolist()
    [0.996039, 0.932463, 0.456205]
    """
    src, rgb = _pixels(RGB, "RGB")
    vmax, _, delta = _extremes(rgb)
    out = np.stack([_hue(rgb, vmax, delta), _safe_divide(delta, vmax), vmax], axis=-1)
    return _unrows(out, src)


def RGB_to_HSL(RGB: ArrayLike) -> NDArray[np.float64]:
    """``colour.RGB_to_HSL``: hue, saturation, lightness, in [0, 1] for RGB in [0, 1].

    Parameters
    ----------
    RGB : (..., 3) array_like of any real dtype

    Returns
    -------
    (..., 3) ndarray of float64
        (H, S, L), in that order.

    Notes
    -----
    ``L = (max + min) / 2``; ``S = delta / (max + min)`` for L < 0.5, else
    ``delta / (2 - max - min)``; the hue as in `RGB_to_HSV`.

    Examples
    --------
    >>> RGB_to_HSL([0.45620519, 0.03081071, 0.04091952]).round(6).tolist()
    [0.996039, 0.873471, 0.243508]
    """
    src, rgb = _pixels(RGB, "RGB")
    vmax, vmin, delta = _extremes(rgb)
    with np.errstate(invalid="ignore"):
        light = (vmax + vmin) / 2
        s = np.where(
            light < 0.5, _safe_divide(delta, vmax + vmin), _safe_divide(delta, 2 - vmax - vmin)
        )
    return _unrows(np.stack([_hue(rgb, vmax, delta), s, light], axis=-1), src)


def _sector(h6: NDArray) -> NDArray[np.int64]:
    """The hexcone sector of ``floor(6 H)`` as colour selects it: the integer part
    modulo 256 (0 for NaN and infinities), and sector 5 for every value from 5 to 255
    (black-box measurement over 6H in [-600, 600) and huge values)."""
    with np.errstate(invalid="ignore"):
        i = np.floor(h6)
        k = np.where(np.isfinite(i), np.mod(np.where(np.isfinite(i), i, 0.0), 256), 0.0)
    return np.minimum(k, 5).astype(np.int64)


def HSV_to_RGB(HSV: ArrayLike) -> NDArray[np.float64]:
    """``colour.HSV_to_RGB``: RGB from (H, S, V), the inverse of `RGB_to_HSV`.

    Parameters
    ----------
    HSV : (..., 3) array_like of any real dtype
        H in [0, 1] (one turn), S and V.

    Returns
    -------
    (..., 3) ndarray of float64; not clipped.

    Notes
    -----
    ``h = 6 H`` (6 becomes 0), ``i = floor(h)``, ``j = V (1 - S)``,
    ``k = V (1 - S (h - i))``, ``l = V (1 - S (1 - (h - i)))``; sectors 0..5 give
    (V, l, j), (k, V, j), (j, V, l), (j, k, V), (l, j, V), (V, j, k). Hues outside
    [0, 1) are not wrapped: the sector is ``i mod 256`` with 5..255 all taking
    sector 5 (so H = -0.1 uses sector 5 with a negative fraction), NaN hues use
    sector 0.

    Examples
    --------
    >>> HSV_to_RGB([0.99603944, 0.93246304, 0.45620519]).round(6).tolist()
    [0.456205, 0.030811, 0.04092]
    """
    src, hsv = _pixels(HSV, "HSV")
    hue, s, v = _channels(hsv)
    with np.errstate(invalid="ignore"):
        h = hue * 6
        h = np.where(h == 6, 0.0, h)
        frac = h - np.floor(h)
        j = v * (1 - s)
        k = v * (1 - s * frac)
        low = v * (1 - s * (1 - frac))
    sector = _sector(h)
    r = np.choose(sector, [v, k, j, j, low, v])
    g = np.choose(sector, [low, v, v, k, j, j])
    b = np.choose(sector, [j, j, low, v, v, k])
    return _unrows(np.stack([r, g, b], axis=-1), src)


def HSL_to_RGB(HSL: ArrayLike) -> NDArray[np.float64]:
    """``colour.HSL_to_RGB``: RGB from (H, S, L), the inverse of `RGB_to_HSL`.

    Parameters
    ----------
    HSL : (..., 3) array_like of any real dtype
        H in [0, 1], S, L.

    Returns
    -------
    (..., 3) ndarray of float64; not clipped. S = 0 gives R = G = B = L.

    Notes
    -----
    ``v2 = L (1 + S)`` for L < 0.5, else ``(L + S) - S L``; ``v1 = 2 L - v2``; each
    channel is ``v1 + (v2 - v1) 6 t`` for 6t < 1, v2 for 2t < 1,
    ``v1 + (v2 - v1) (2/3 - t) 6`` for 3t < 2, else v1, with t = H + 1/3, H and
    H - 1/3 wrapped once into [0, 1]. colour-science wraps H itself for green
    before it forms blue's H - 1/3 for arrays of pixels, so blue's t is
    ``(H - 1) - 1/3`` for H > 1 there, but ``(H - 1/3) - 1`` for a single (3,)
    pixel (both reproduced; they differ in the last bit). Infinite H or L are not
    emulated (colour-science's results for them differ from these formulas).

    Examples
    --------
    >>> HSL_to_RGB([0.99603944, 0.87347118, 0.24350795]).round(6).tolist()
    [0.456205, 0.030811, 0.04092]
    """
    src, hsl = _pixels(HSL, "HSL")
    hue, s, light = _channels(hsl)
    with np.errstate(invalid="ignore"):
        v2 = np.where(light < 0.5, light * (1 + s), (light + s) - (s * light))
        v1 = 2 * light - v2

        def channel(t: NDArray) -> NDArray:
            return np.where(
                6 * t < 1,
                v1 + (v2 - v1) * 6 * t,
                np.where(
                    2 * t < 1, v2, np.where(3 * t < 2, v1 + (v2 - v1) * ((2 / 3) - t) * 6, v1)
                ),
            )

        green_hue = _wrap(hue)
        blue_base = hue if src.ndim == 1 else green_hue  # a single pixel is not wrapped first
        rgb = np.stack(
            [channel(_wrap(hue + 1 / 3)), channel(green_hue), channel(_wrap(blue_base - 1 / 3))],
            axis=-1,
        )
    return _unrows(np.where((s == 0)[..., None], light[..., None], rgb), src)


# --- Y'CbCr ----------------------------------------------------------------------------


def _bits(value: object, name: str) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an int, got {type(value).__name__}")
    if not 1 <= int(value) <= 52:
        raise ValueError(f"{name} must be in 1..52, got {value}")
    return int(value)


def _ranges(bits: int, legal: bool, integer: bool) -> tuple[float, float, float, float]:
    """(Y min, Y max, C min, C max) of colour's ``ranges_YCbCr``: legal 16..235 and
    16..240 times 2**(bits - 8) (divided by 2**bits - 1 for floats); full range
    0..2**bits - 1 with C over [0.5, 2**bits - 0.5] for integers, Y 0..1 and C
    -0.5..0.5 for floats (spec section 4, verified black-box on all combinations)."""
    if legal:
        unit = 2 ** (bits - 8)
        y0, y1, c0, c1 = 16 * unit, 235 * unit, 16 * unit, 240 * unit
        if not integer:
            top = 2**bits - 1
            y0, y1, c0, c1 = y0 / top, y1 / top, c0 / top, c1 / top
        return y0, y1, c0, c1
    if integer:
        return 0.0, 2**bits - 1.0, 0.5, 2**bits - 0.5
    return 0.0, 1.0, -0.5, 0.5


def _weights(K: ArrayLike) -> tuple[float, float]:
    k = check_array(K, "K").astype(np.float64)
    if k.shape != (2,):
        raise ShapeError(f"K must be the two luma weights (Kr, Kb), got shape {k.shape}")
    return float(k[0]), float(k[1])


def _round_int(values: NDArray, bits: int, clamp: bool) -> NDArray[np.int64]:
    """Round half away from zero, optionally clip to [0, 2**bits - 1], as int64."""
    with np.errstate(invalid="ignore"):
        out = np.sign(values) * np.floor(np.abs(values) + 0.5)
        if clamp:
            out = np.clip(out, 0, 2**bits - 1)
        return out.astype(np.int64)


def RGB_to_YCbCr(
    RGB: ArrayLike,
    K: ArrayLike = WEIGHTS_YCBCR["ITU-R BT.709"],
    in_bits: int = 10,
    in_legal: bool = False,
    in_int: bool = False,
    out_bits: int = 8,
    out_legal: bool = True,
    out_int: bool = False,
    clamp_int: bool = True,
    **kwargs: Any,
) -> NDArray:
    """``colour.RGB_to_YCbCr``: Y'CbCr from R'G'B' with luma weights `K`.

    Parameters
    ----------
    RGB : (..., 3) array_like of any real dtype
        R'G'B', in [0, 1] for float input (``in_int=False``) or code values.
    K : (2,) array_like, optional
        (Kr, Kb); `WEIGHTS_YCBCR` holds the standard ones. Default BT.709.
    in_bits : int, optional
        Bit depth of the input (used for integer or legal-range input). Default 10.
    in_legal : bool, optional
        The input uses legal (studio) range.
    in_int : bool, optional
        The input holds integer code values (0 .. 2**in_bits - 1).
    out_bits : int, optional
        Bit depth of the output. Default 8.
    out_legal : bool, optional
        Legal range output (default): Y' 16..235, C 16..240 (scaled by
        2**(out_bits - 8), divided by 2**out_bits - 1 unless `out_int`).
    out_int : bool, optional
        Integer code values, rounded half away from zero, as int64.
    clamp_int : bool, optional
        With `out_int`, clip to [0, 2**out_bits - 1] (default).%(kwargs)s

    Returns
    -------
    (..., 3) ndarray of float64 (int64 with `out_int`)
        Channels (Y', Cb, Cr). Full-range float output has the chroma centred on 0.

    Notes
    -----
    ``RGB' = (RGB - Ymin) * (1 / (Ymax - Ymin))`` with the input range; then
    ``Y = Kr R + (1 - Kr - Kb) G + Kb B``, ``Cb = 0.5 (B - Y) / (1 - Kb)``,
    ``Cr = 0.5 (R - Y) / (1 - Kr)``; out ``Y (Ymax - Ymin) + Ymin`` and
    ``C (Cmax - Cmin) + (Cmax + Cmin) / 2``. Defaults (BT.709, 10-bit float input,
    8-bit legal float output) differ from the cvref core's (`cvref.color.rgb_to_ycbcr`:
    BT.601 full range in the input's dtype) and from OpenCV's and scikit-image's.

    Examples
    --------
    >>> RGB_to_YCbCr([1.0, 1.0, 1.0]).round(6).tolist()
    [0.921569, 0.501961, 0.501961]
    >>> RGB_to_YCbCr([1.0, 0.0, 0.0], out_int=True).tolist()
    [63, 102, 240]
    """
    src, rgb = _pixels(RGB, "RGB")
    kr, kb = _weights(K)
    y0, y1, _, _ = _ranges(_bits(in_bits, "in_bits"), bool(in_legal), bool(in_int))
    bits = _bits(out_bits, "out_bits")
    o_y0, o_y1, o_c0, o_c1 = _ranges(bits, bool(out_legal), bool(out_int))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        x = (rgb - y0) * (1 / (y1 - y0))
        r, g, b = _channels(x)
        y = kr * r + (1 - kr - kb) * g + kb * b
        cb = 0.5 * (b - y) / (1 - kb)
        cr = 0.5 * (r - y) / (1 - kr)
        mid = (o_c1 + o_c0) / 2
        out = np.stack(
            [y * (o_y1 - o_y0) + o_y0, cb * (o_c1 - o_c0) + mid, cr * (o_c1 - o_c0) + mid],
            axis=-1,
        )
    return _unrows(_round_int(out, bits, bool(clamp_int)) if out_int else out, src)


def YCbCr_to_RGB(
    YCbCr: ArrayLike,
    K: ArrayLike = WEIGHTS_YCBCR["ITU-R BT.709"],
    in_bits: int = 8,
    in_legal: bool = True,
    in_int: bool = False,
    out_bits: int = 10,
    out_legal: bool = False,
    out_int: bool = False,
    clamp_int: bool = True,
    **kwargs: Any,
) -> NDArray:
    """``colour.YCbCr_to_RGB``: R'G'B' from Y'CbCr, the inverse of `RGB_to_YCbCr`.

    Parameters
    ----------
    YCbCr : (..., 3) array_like of any real dtype
        (Y', Cb, Cr), float (``in_int=False``) or code values.
    K : (2,) array_like, optional
        (Kr, Kb). Default BT.709.
    in_bits, in_legal, in_int : int, bool, bool, optional
        Encoding of the input; default 8-bit legal range, float.
    out_bits, out_legal, out_int : int, bool, bool, optional
        Encoding of the output; default 10-bit full range, float.
    clamp_int : bool, optional
        With `out_int`, clip to [0, 2**out_bits - 1].%(kwargs)s

    Returns
    -------
    (..., 3) ndarray of float64 (int64 with `out_int`); floats not clipped.

    Notes
    -----
    ``Y = (Y' - Ymin) * (1 / (Ymax - Ymin))``, ``C = (C' - mid) * (1 / (Cmax - Cmin))``;
    ``R = Y + (2 - 2 Kr) Cr``, ``B = Y + (2 - 2 Kb) Cb``, ``G = (Y - Kr R - Kb B) /
    (1 - Kr - Kb)``; then scaled to the output range.

    Examples
    --------
    >>> YCbCr_to_RGB([0.921569, 0.501961, 0.501961]).round(4).tolist()
    [1.0, 1.0, 1.0]
    >>> YCbCr_to_RGB([63, 102, 240], in_int=True, out_bits=8, out_int=True).tolist()
    [255, 1, 0]
    """
    src, ycc = _pixels(YCbCr, "YCbCr")
    kr, kb = _weights(K)
    i_y0, i_y1, i_c0, i_c1 = _ranges(_bits(in_bits, "in_bits"), bool(in_legal), bool(in_int))
    bits = _bits(out_bits, "out_bits")
    y0, y1, _, _ = _ranges(bits, bool(out_legal), bool(out_int))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        mid = (i_c1 + i_c0) / 2
        y = (ycc[..., 0] - i_y0) * (1 / (i_y1 - i_y0))
        cb = (ycc[..., 1] - mid) * (1 / (i_c1 - i_c0))
        cr = (ycc[..., 2] - mid) * (1 / (i_c1 - i_c0))
        r = y + (2 - 2 * kr) * cr
        b = y + (2 - 2 * kb) * cb
        g = (y - kr * r - kb * b) / (1 - kr - kb)
        out = np.stack([r, g, b], axis=-1) * (y1 - y0) + y0
    return _unrows(_round_int(out, bits, bool(clamp_int)) if out_int else out, src)


# --- CMY and CMYK ----------------------------------------------------------------------


def RGB_to_CMY(RGB: ArrayLike) -> NDArray[np.float64]:
    """``colour.RGB_to_CMY``: ``CMY = 1 - RGB``.

    Parameters
    ----------
    RGB : (..., 3) array_like of any real dtype
        Integers are taken as numbers (``1 - 255 = -254``), as colour-science does.

    Returns
    -------
    (..., 3) ndarray of float64

    Examples
    --------
    >>> RGB_to_CMY([0.45620519, 0.03081071, 0.04091952]).round(8).tolist()
    [0.54379481, 0.96918929, 0.95908048]
    """
    return _core(rgb_to_cmy, RGB, "RGB", 3)


def CMY_to_RGB(CMY: ArrayLike) -> NDArray[np.float64]:
    """``colour.CMY_to_RGB``: ``RGB = 1 - CMY``.

    Parameters
    ----------
    CMY : (..., 3) array_like of any real dtype

    Returns
    -------
    (..., 3) ndarray of float64

    Examples
    --------
    >>> CMY_to_RGB([0.54379481, 0.96918929, 0.95908048]).round(8).tolist()
    [0.45620519, 0.03081071, 0.04091952]
    """
    return _core(rgb_to_cmy, CMY, "CMY", 3)


def CMY_to_CMYK(CMY: ArrayLike) -> NDArray[np.float64]:
    """``colour.CMY_to_CMYK``: extract black, ``K = min(1, C, M, Y)``.

    Parameters
    ----------
    CMY : (..., 3) array_like of any real dtype

    Returns
    -------
    (..., 4) ndarray of float64
        (C', M', Y', K) with ``X' = (X - K) / (1 - K)``, and C' = M' = Y' = 0
        where K = 1.

    Notes
    -----
    K starts at 1 and takes each channel that is smaller, so values above 1 give
    K = 1 and a NaN channel is skipped (its own X' is NaN). The cvref core's
    `cvref.color.cmy_to_cmyk` takes ``min(C, M, Y)`` instead.

    Examples
    --------
    >>> CMY_to_CMYK([0.5, 0.75, 0.9]).round(6).tolist()
    [0.0, 0.5, 0.8, 0.5]
    """
    src, cmy = _pixels(CMY, "CMY")
    k = np.ones(cmy.shape[:-1])
    for channel in _channels(cmy):
        k = np.where(channel < k, channel, k)
    with np.errstate(divide="ignore", invalid="ignore"):
        rest = (cmy - k[..., None]) / (1 - k[..., None])
    rest = np.where((k == 1)[..., None], 0.0, rest)
    return _unrows(np.concatenate([rest, k[..., None]], axis=-1), src)


def CMYK_to_CMY(CMYK: ArrayLike) -> NDArray[np.float64]:
    """``colour.CMYK_to_CMY``: ``X = X' (1 - K) + K``.

    Parameters
    ----------
    CMYK : (..., 4) array_like of any real dtype

    Returns
    -------
    (..., 3) ndarray of float64

    Examples
    --------
    >>> CMYK_to_CMY([0.0, 0.5, 0.8, 0.5]).round(6).tolist()
    [0.5, 0.75, 0.9]
    """
    return _core(cmyk_to_cmy, CMYK, "CMYK", 4)


# --- colour difference -----------------------------------------------------------------


def delta_E(a: ArrayLike, b: ArrayLike, method: str = "CIE 2000", **kwargs: Any) -> Any:
    """``colour.delta_E``: colour difference of two L*a*b* arrays.

    Parameters
    ----------
    a, b : (..., 3) array_like of any real dtype
        L*a*b* colours, broadcast against each other.
    method : {"CIE 2000", "CIE 1976", "cie2000", "cie1976"}, optional
        Case-insensitive. Default CIEDE2000.
    **kwargs
        ``textiles=False`` is accepted (True raises); other keywords are ignored,
        as colour-science ignores keywords the method does not take.

    Returns
    -------
    (...) ndarray of float64 (a float64 scalar for two single colours)

    Raises
    ------
    NotImplementedError
        For colour-science's other methods (CIE 1994, CMC, DIN99, CAM02/CAM16, ITP,
        HyAB, HyCH) and for ``textiles=True``.

    Notes
    -----
    `cvref.color.delta_e` in float64: Euclidean distance, or CIEDE2000 with
    kL = kC = kH = 1.

    Examples
    --------
    >>> round(float(delta_E([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485])), 10)
    2.0424596802
    >>> round(float(delta_E([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], "CIE 1976")), 10)
    4.0010632837
    """
    if not isinstance(method, str):
        raise TypeError(f"method must be a str, got {type(method).__name__}")
    canonical = _DELTA_E.get(method.lower())
    if canonical is None:
        if method.lower() in (m.lower() for m in _DELTA_E_OTHER):
            raise NotImplementedError(
                f"method={method!r} is not emulated; use 'CIE 1976' or 'CIE 2000'"
            )
        raise ValueError(
            f"method must be one of 'CIE 1976', 'CIE 2000', 'cie1976', 'cie2000' or another "
            f"colour-science method name, got {method!r}"
        )
    if canonical == "CIE 2000" and kwargs.get("textiles", False):
        raise NotImplementedError("textiles=True (kL = 2) is not emulated")
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # NaN/inf input
        out = delta_e(_float(a, "a", 3), _float(b, "b", 3), method=canonical)
    return _result(np.asarray(out))


fill_docs(
    _DOCS,
    cctf_encoding,
    cctf_decoding,
    sRGB_to_XYZ,
    XYZ_to_sRGB,
    XYZ_to_Lab,
    Lab_to_XYZ,
    XYZ_to_Luv,
    Luv_to_XYZ,
    RGB_to_YCbCr,
    YCbCr_to_RGB,
)
