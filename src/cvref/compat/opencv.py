"""OpenCV compatibility profile: the same names, signatures, constants and results.

``from cvref.compat import opencv as cv2`` then ``cv2.LUT(img, lut)`` gives the
pixels of OpenCV 5.1's ``cv2.LUT``, bit for bit, on the supported inputs; every
function is a conformance entry ``<name>/opencv``.

Supported depths: uint8, uint16, float32 and float64 arrays (OpenCV's 8U, 16U,
32F, 64F), channels last. Outputs are returned; a `dst` of the output's shape and
dtype is filled in place and returned (pixels outside a `mask` keep its values),
as OpenCV does.

What OpenCV 5.1 does differently from the cvref core, and this profile reproduces
(each fact measured on the installed wheel, x86-64 with AVX-512 and FMA):

- Conversions (``convertScaleAbs``, ``normalize``, ``addWeighted``) work in float32
  with fused multiply-adds (:mod:`cvref._core.fma`); a few paths switch to float64
  or to an unfused order for rows shorter than the SIMD width (16 or 32 elements).
  A C-contiguous array, or a view OpenCV has to copy (``x[:, ::2]``), is one row;
  a view of whole contiguous rows (``x[:, :w]``) is processed row by row.
- Integer results are rounded half to even and saturated; NaN becomes the dtype's
  maximum (255 for uint8), not 0.
- A Python number as the second operand of ``add``/``subtract``/``multiply``
  applies to every channel; a tuple gives one value per channel, missing ones 0.
- ``PSNR`` adds ``DBL_EPSILON`` to the root of the MSE: identical images give
  361.20 dB, not infinity.

Not emulated (a clear error instead of a different answer): integer types other
than uint8/uint16, NaN in ``normalize`` (OpenCV's result depends on its position),
a (1, 1) array combined with a scalar (OpenCV 5.1 returns a (4, 1) array).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.bands import map_bands
from cvref._core.dtypes import SUPPORTED_DTYPES
from cvref._core.errors import ShapeError
from cvref._core.fma import fma32, fma64
from cvref._core.validate import check_array, check_image, check_real
from cvref.compat._opencv_camera import *  # noqa: F403 (Rodrigues, projectPoints, undistort)
from cvref.compat._opencv_camera import __all__ as _camera_all
from cvref.compat._opencv_color import *  # noqa: F403 (cvtColor and the COLOR_* codes)
from cvref.compat._opencv_color import __all__ as _color_all
from cvref.compat._opencv_estimation import *  # noqa: F403 (estimateAffine2D, findHomography)
from cvref.compat._opencv_estimation import __all__ as _estimation_all
from cvref.compat._opencv_geometry import *  # noqa: F403 (warps, maps, INTER_*/BORDER_* codes)
from cvref.compat._opencv_geometry import __all__ as _geometry_all
from cvref.compat._opencv_mat import check_mat
from cvref.compat._opencv_resize import *  # noqa: F403 (resize)
from cvref.compat._opencv_resize import __all__ as _resize_all
from cvref.intensity import apply_lut
from cvref.intensity._clahe import _tiles, clip_histograms, interpolate_tiles, tile_histograms
from cvref.intensity._histogram import count_levels

__all__ = [
    "CLAHE",
    "CV_8U",
    "CV_16U",
    "CV_32F",
    "CV_64F",
    "LUT",
    "NORM_INF",
    "NORM_L1",
    "NORM_L2",
    "NORM_MINMAX",
    "PSNR",
    "add",
    "addWeighted",
    "bitwise_not",
    "calcHist",
    "convertScaleAbs",
    "createCLAHE",
    "equalizeHist",
    "multiply",
    "normalize",
    "subtract",
    *_camera_all,
    *_color_all,
    *_estimation_all,
    *_geometry_all,
    *_resize_all,
]

# OpenCV's constants, same values.
NORM_INF = 1
NORM_L1 = 2
NORM_L2 = 4
NORM_MINMAX = 32
CV_8U = 0
CV_16U = 2
CV_32F = 5
CV_64F = 6

_DEPTHS = {
    CV_8U: np.dtype(np.uint8),
    CV_16U: np.dtype(np.uint16),
    CV_32F: np.dtype(np.float32),
    CV_64F: np.dtype(np.float64),
}
_DBL_EPSILON = float(np.finfo(np.float64).eps)
_F32, _F64 = np.dtype(np.float32), np.dtype(np.float64)
#: Rows shorter than this take OpenCV's scalar loop (AVX-512 build: 16 doubles).
_SIMD_F64 = 16
_SIMD_F32 = 32


def _image(src: ArrayLike, name: str = "src") -> NDArray:
    return check_mat(src, name)


def _depth(dtype: int | None, default: np.dtype) -> np.dtype:
    if dtype is None or dtype < 0:
        return default
    depth = dtype & 7  # CV_8UC3 and friends: only the depth counts
    if depth not in _DEPTHS:
        raise TypeError(f"dtype must be -1, CV_8U, CV_16U, CV_32F or CV_64F, got {dtype}")
    return _DEPTHS[depth]


def _row_length(x: NDArray) -> int:
    """Elements per row as OpenCV's kernels see them."""
    per_row = x.shape[1] * (x.shape[2] if x.ndim == 3 else 1)
    packed = x.strides[-1] == x.itemsize and (
        x.ndim == 2 or x.strides[1] == x.itemsize * x.shape[2]
    )
    # cv2 copies arrays it cannot wrap (negative strides): those are continuous too
    if x.flags.c_contiguous or not packed or x.shape[0] == 1 or x.strides[0] < 0:
        return x.size
    return per_row


def _saturate(values: NDArray, depth: np.dtype) -> NDArray:
    """OpenCV's ``saturate_cast``: round half to even, clip, NaN to the maximum."""
    if depth.kind == "f":
        return np.asarray(values).astype(depth)
    info = np.iinfo(depth)
    v = np.rint(values)
    v = np.where(np.isnan(v), info.max, np.clip(v, info.min, info.max))
    return v.astype(depth)


def _mask(mask: ArrayLike | None, img: NDArray) -> NDArray | None:
    if mask is None:
        return None
    m = check_array(mask, "mask", dtypes=(np.uint8, np.bool_), ndim=2)
    if m.shape != img.shape[:2]:
        raise ShapeError(
            f"mask must have shape {img.shape[:2]} (the image's rows and columns), got {m.shape}"
        )
    return m.astype(bool)


def _finish(out: NDArray, dst: Any, mask: NDArray | None) -> NDArray:
    """Return `out`, written into `dst` when it matches, honouring `mask`."""
    reuse = isinstance(dst, np.ndarray) and dst.shape == out.shape and dst.dtype == out.dtype
    if mask is None:
        if reuse:
            dst[...] = out
            return dst
        return out
    sel = mask if out.ndim == 2 else mask[..., None]
    if reuse:
        np.copyto(dst, out, where=np.broadcast_to(sel, out.shape))
        return dst
    return np.where(sel, out, out.dtype.type(0))


def LUT(src: ArrayLike, lut: ArrayLike, dst: NDArray | None = None) -> NDArray:
    """``cv2.LUT``: ``dst = lut[src]``.

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray of uint8 (or uint16 with a 65536-entry table)
        Indices.
    lut : ndarray of uint8, uint16, float32 or float64
        256 (or 65536) elements in any 1- or 2-D shape, e.g. (256,), (1, 256),
        (16, 16); or (1, 256, C) / (256, 1, C) for one table per channel.
    dst : ndarray, optional
        Filled when it has the output's shape and dtype.

    Returns
    -------
    ndarray, shape of `src` ((H, W, 1) gives (H, W)), dtype of `lut`
    """
    img = check_mat(src, "src", dtypes=(np.uint8, np.uint16))
    table = check_array(lut, "lut", dtypes=SUPPORTED_DTYPES)
    channels = 1 if img.ndim == 2 else img.shape[2]
    lut_channels = table.shape[2] if table.ndim == 3 else 1
    levels = 256 if img.dtype == np.uint8 else 65536
    if table.size != levels * lut_channels or lut_channels not in (1, channels):
        raise ShapeError(
            f"lut must hold {levels} entries, one channel or {channels} (shape (1, {levels}, "
            f"{channels})), for a {img.dtype} src with {channels} channel(s); "
            f"got shape {table.shape}"
        )
    table = table.reshape(levels) if lut_channels == 1 else table.reshape(levels, channels)
    return _finish(apply_lut(img, table), dst, None)


def convertScaleAbs(
    src: ArrayLike, dst: NDArray | None = None, alpha: float = 1, beta: float = 0
) -> NDArray:
    """``cv2.convertScaleAbs``: ``saturate_uint8(|round(src * alpha + beta)|)``.

    `alpha` and `beta` are rounded to float32; the multiply-add is fused, in float32
    (float64 rows shorter than 16 elements: in float64). Rounding (half to even)
    comes before the absolute value; NaN gives 255.
    """
    img = _image(src)
    fa = np.float32(check_real(alpha, "alpha", finite=False))
    fb = np.float32(check_real(beta, "beta", finite=False))
    short64 = img.dtype == np.float64 and _row_length(img) < _SIMD_F64

    def convert(x: NDArray) -> NDArray:
        y = fma64(x, float(fa), float(fb)) if short64 else fma32(x.astype(np.float32), fa, fb)
        return _saturate(np.abs(np.rint(y)), np.dtype(np.uint8))

    return _finish(map_bands(convert, (img,), img.shape, np.uint8), dst, None)


def _norm(x: NDArray, norm_type: int, mask: NDArray | None) -> float:
    v = x if mask is None else x[mask]
    v = v.astype(np.float64)
    if norm_type == NORM_INF:
        return float(np.max(np.abs(v))) if v.size else 0.0
    if norm_type == NORM_L1:
        return math.fsum(np.abs(v).ravel())
    return math.sqrt(math.fsum((v * v).ravel()))


def normalize(
    src: ArrayLike,
    dst: NDArray | None = None,
    alpha: float = 1,
    beta: float = 0,
    norm_type: int = NORM_L2,
    dtype: int = -1,
    mask: ArrayLike | None = None,
) -> NDArray:
    """``cv2.normalize``: scale to a norm, or stretch [min, max] onto a range.

    ``NORM_MINMAX`` maps the global (all-channel) [min, max] of `src` onto
    [min(alpha, beta), max(alpha, beta)]; a constant image maps to the low end.
    ``NORM_INF``, ``NORM_L1``, ``NORM_L2`` scale so that the norm becomes `alpha`
    (`beta` is ignored). Scale and shift are computed in float64 and applied with
    ``convertTo`` semantics: fused multiply-add in float32 for float32 and integer
    outputs, in float64 for float64 outputs.

    Notes
    -----
    OpenCV sums float L1/L2 norms in an order of its own (SIMD blocks); this profile
    sums exactly (``math.fsum``), so float sources with those norms can differ in
    the last bits (conformance entry ``normalize/opencv-float-norms``).
    """
    img = _image(src)
    a = check_real(alpha, "alpha")
    b = check_real(beta, "beta")
    depth = _depth(dtype, img.dtype)
    m = _mask(mask, img)
    if img.dtype.kind == "f" and np.isnan(img).any():
        raise ValueError(
            "src holds NaN: OpenCV's normalize skips or propagates NaN depending on where it "
            "is, which is not emulated; replace NaN first"
        )
    if norm_type == NORM_MINMAX:
        if m is not None and img.ndim == 3 and img.shape[2] > 1:
            raise ValueError("normalize with NORM_MINMAX and a mask needs a single-channel src")
        sel = img if m is None else img[m]
        if sel.size == 0:
            return _finish(np.zeros(img.shape, depth), dst, m)
        lo, hi = min(a, b), max(a, b)
        smin, smax = float(np.min(sel)), float(np.max(sel))
        scale = (hi - lo) * (1.0 / (smax - smin)) if smax - smin > _DBL_EPSILON else 0.0
        shift = lo - smin * scale
    elif norm_type in (NORM_INF, NORM_L1, NORM_L2):
        n = _norm(img, norm_type, m)
        scale = a / n if n > _DBL_EPSILON else 0.0
        shift = 0.0
        lo = 0.0
    else:
        raise ValueError(
            f"norm_type must be NORM_INF, NORM_L1, NORM_L2 or NORM_MINMAX, got {norm_type}"
        )
    minmax = norm_type == NORM_MINMAX
    s32 = np.float32(scale)
    t32 = np.float32(np.float32(lo) - np.float32(smin * float(s32))) if minmax else np.float32(0)
    short64 = img.dtype == np.float64 and _row_length(img) < _SIMD_F64

    def convert(x: NDArray) -> NDArray:
        if depth == _F64:
            return fma64(x, scale, shift)
        if depth == _F32 and x.dtype == np.float64:
            y = fma64(x, float(s32), float(t32)) if minmax else x * scale + 0.0
            return y.astype(np.float32)
        if depth == _F32:
            return fma32(x.astype(np.float32), s32, t32)
        if short64:
            return _saturate(fma64(x, scale, shift), depth)
        return _saturate(fma32(x.astype(np.float32), s32, np.float32(shift)), depth)

    return _finish(map_bands(convert, (img,), img.shape, depth), dst, m)


def bitwise_not(
    src: ArrayLike, dst: NDArray | None = None, mask: ArrayLike | None = None
) -> NDArray:
    """``cv2.bitwise_not``: every bit inverted (``255 - x`` for uint8; float bit patterns too)."""
    img = _image(src)
    m = _mask(mask, img)
    bits = np.dtype(f"u{img.dtype.itemsize}")
    out = np.invert(np.ascontiguousarray(img).view(bits)).view(img.dtype)
    return _finish(out, dst, m)


def _operand(value: Any, like: NDArray, name: str) -> tuple[NDArray, bool]:
    """(the operand as an array broadcastable to `like`, whether it was a scalar)."""
    if isinstance(value, np.ndarray):
        arr = check_mat(value, name)
        if arr.shape == like.shape:
            return arr, False
        if arr.ndim == 2 and like.ndim == 3 and arr.shape == like.shape[:2]:
            return arr[..., None], False  # a plane applies to every channel
        raise ShapeError(
            f"{name} must have src1's shape {like.shape} (or its rows and columns), got {arr.shape}"
        )
    if isinstance(value, (bool, np.generic)) and not isinstance(value, np.float64):
        raise TypeError(
            f"{name} must be an array, a Python number or a tuple, got {type(value).__name__}"
        )
    if isinstance(value, tuple):
        values = [check_real(v, name, finite=False) for v in value]
        if len(values) > 4:
            raise ShapeError(f"{name} as a tuple holds at most 4 values, got {len(values)}")
        values += [0.0] * (4 - len(values))
    else:
        values = [check_real(value, name, finite=False)] * 4
    if like.ndim == 2 and like.shape == (1, 1):
        raise ShapeError(
            "a (1, 1) src1 with a scalar makes OpenCV 5.1 return a (4, 1) array; "
            "not emulated, pass the scalar as an array of src1's shape"
        )
    channels = 1 if like.ndim == 2 else like.shape[2]
    if channels > 4:
        raise ShapeError(f"a scalar covers at most 4 channels, src1 has {channels}")
    return np.asarray(values[0] if like.ndim == 2 else values[:channels], dtype=np.float64), True


def _work_type(a: NDArray, b: NDArray, b_scalar: bool, op: str, out: np.dtype) -> np.dtype | None:
    """The arithmetic type OpenCV uses; None for exact integer arithmetic."""
    kinds = {a.dtype} if b_scalar else {a.dtype, b.dtype}
    if _F64 in kinds:
        return _F64
    if _F32 in kinds:
        return _F32
    fractional = b_scalar and bool(np.any(b != np.rint(b)))
    if op in ("add", "subtract"):
        if fractional:
            return _F64 if out == _F64 else _F32
        return None
    # multiply of integers: same-type pairs (and integral scalars) in float32,
    # mixed widths and fractional scalars in float64
    if fractional or len(kinds) > 1:
        return _F64
    return _F32


def _arith(op: str, src1: ArrayLike, src2: Any, dtype: int, scale: float = 1.0) -> NDArray:
    a = _image(src1, "src1")
    b, is_scalar = _operand(src2, a, "src2")
    depth = _depth(dtype, a.dtype)
    wt = _work_type(a, b, is_scalar, op, depth)
    shape = np.broadcast_shapes(a.shape, b.shape)

    def compute(x: NDArray, y: NDArray) -> NDArray:
        if wt is None:  # exact integer arithmetic (int64 holds every uint16 result)
            xi, yi = x.astype(np.int64), y.astype(np.int64)
            r = xi + yi if op == "add" else xi - yi
            if depth.kind == "f":
                return r.astype(depth)
            info = np.iinfo(depth)
            return np.clip(r, info.min, info.max).astype(depth)
        xw, yw = x.astype(wt), y.astype(wt)
        if op == "add":
            r = xw + yw
        elif op == "subtract":
            r = xw - yw
        elif is_scalar:
            r = xw * (yw * wt.type(scale))
        else:
            r = (xw * wt.type(scale)) * yw
        return _saturate(r, depth)

    return map_bands(compute, (a, b), shape, depth)


def add(
    src1: ArrayLike,
    src2: Any,
    dst: NDArray | None = None,
    mask: ArrayLike | None = None,
    dtype: int = -1,
) -> NDArray:
    """``cv2.add``: saturating ``src1 + src2``.

    Integer operands add exactly; a float32 operand or a fractional scalar makes it
    float32 arithmetic, a float64 operand float64. The result has `dtype` or src1's
    dtype; pixels outside `mask` are 0 (or keep `dst`'s values).
    """
    a = _image(src1, "src1")
    return _finish(_arith("add", a, src2, dtype), dst, _mask(mask, a))


def subtract(
    src1: ArrayLike,
    src2: Any,
    dst: NDArray | None = None,
    mask: ArrayLike | None = None,
    dtype: int = -1,
) -> NDArray:
    """``cv2.subtract``: saturating ``src1 - src2`` (uint8 results below 0 become 0).

    Same arithmetic types as `add`.
    """
    a = _image(src1, "src1")
    return _finish(_arith("subtract", a, src2, dtype), dst, _mask(mask, a))


def multiply(
    src1: ArrayLike, src2: Any, dst: NDArray | None = None, scale: float = 1, dtype: int = -1
) -> NDArray:
    """``cv2.multiply``: saturating ``(src1 * scale) * src2``, or ``src1 * (s * scale)``.

    Same-type integer pairs and float32 work in float32; a float64 operand, mixed
    integer widths or a fractional scalar in float64.
    """
    return _finish(_arith("multiply", src1, src2, dtype, check_real(scale, "scale")), dst, None)


def addWeighted(
    src1: ArrayLike,
    alpha: float,
    src2: ArrayLike,
    beta: float,
    gamma: float,
    dst: NDArray | None = None,
    dtype: int = -1,
) -> NDArray:
    """``cv2.addWeighted``: saturating ``src1 * alpha + src2 * beta + gamma``.

    Works in float64 if either source is float64, else float32, with the weights
    rounded to that type. Rows of at least 32 (float64: 16) elements are computed
    as ``fma(src1, alpha, fma(src2, beta, gamma))``, shorter rows as
    ``fma(src1, alpha, src2 * beta) + gamma``.
    """
    a = _image(src1, "src1")
    b = _image(src2, "src2")
    if b.shape != a.shape:
        raise ShapeError(f"src1 and src2 must have the same shape, got {a.shape} and {b.shape}")
    depth = _depth(dtype, a.dtype)
    al, be, ga = (
        check_real(v, n, finite=False)
        for v, n in ((alpha, "alpha"), (beta, "beta"), (gamma, "gamma"))
    )
    wt = _F64 if _F64 in (a.dtype, b.dtype) else _F32
    fma = fma64 if wt == _F64 else fma32
    al, be, ga = wt.type(al), wt.type(be), wt.type(ga)
    short = _row_length(a) < (_SIMD_F64 if wt == _F64 else _SIMD_F32)

    def blend(x: NDArray, y: NDArray) -> NDArray:
        x, y = x.astype(wt), y.astype(wt)
        r = fma(x, al, y * be) + ga if short else fma(x, al, fma(y, be, ga))
        return _saturate(r, depth)

    return _finish(map_bands(blend, (a, b), a.shape, depth), dst, None)


def PSNR(src1: ArrayLike, src2: ArrayLike, R: float = 255.0) -> float:
    """``cv2.PSNR``: ``20 log10(R / (sqrt(MSE) + DBL_EPSILON))`` over every element.

    Identical images give ``20 log10(R / DBL_EPSILON)`` (361.20 dB for R = 255).

    Notes
    -----
    The squared error sum S is taken exactly; OpenCV reports it as ``sqrt(S)**2``
    for uint8, uint16 and float32, which this reproduces. For float images OpenCV
    sums in SIMD blocks of its own, so results differ in the last bits there
    (entry ``PSNR/opencv-float``); integer images are exact.
    """
    a = _image(src1, "src1")
    b = _image(src2, "src2")
    if a.shape != b.shape:
        raise ShapeError(f"src1 and src2 must have the same shape, got {a.shape} and {b.shape}")
    if a.dtype != b.dtype:
        raise TypeError(f"src1 and src2 must have the same dtype, got {a.dtype} and {b.dtype}")
    r = check_real(R, "R", finite=False)
    if a.dtype.kind == "u":
        d = np.subtract(a, b, dtype=np.int64)
        total = float(np.sum(d * d))
    else:
        d = np.subtract(a, b, dtype=np.float64)
        total = math.fsum((d * d).ravel())
    if a.dtype != np.float64:
        total = math.sqrt(total) ** 2
    return 20.0 * math.log10(r / (math.sqrt(total / a.size) + _DBL_EPSILON))


def equalizeHist(src: ArrayLike, dst: NDArray | None = None) -> NDArray:
    """``cv2.equalizeHist``: histogram equalisation of a uint8 gray image.

    With v0 the lowest occurring level, ``scale = float32(255) / float32(N - h[v0])``
    and ``lut[v] = round(float32(c(v) - h[v0]) * scale)`` (float32, half to even),
    ``lut[v0] = 0``; a constant image is returned unchanged.
    """
    img = check_image(src, "src", dtypes=(np.uint8,), channels=1)
    if img.ndim == 3:
        img = img[..., 0]
    counts = count_levels(img)
    first = int(np.flatnonzero(counts)[0])
    h0 = int(counts[first])
    if h0 == img.size:
        return _finish(img.copy(), dst, None)
    scale = np.float32(255) / np.float32(img.size - h0)
    cum = (np.cumsum(counts) - h0).astype(np.float32)
    lut = _saturate(cum * scale, np.dtype(np.uint8))
    lut[: first + 1] = 0
    return _finish(apply_lut(img, lut), dst, None)


def calcHist(
    images: Any,
    channels: Any,
    mask: ArrayLike | None,
    histSize: Any,
    ranges: Any,
    hist: NDArray | None = None,
    accumulate: bool = False,
) -> NDArray:
    """``cv2.calcHist``: a histogram of uniform bins, float32.

    Parameters
    ----------
    images : sequence of (H, W) or (H, W, C) ndarray of uint8, uint16 or float32
        Images of one size and dtype; their channels are numbered consecutively.
    channels : sequence of int
        One channel index per histogram dimension.
    mask : (H, W) ndarray of uint8 or bool, or None
        Only pixels where it is non-zero count.
    histSize : sequence of int
        Bins per dimension.
    ranges : sequence of float
        ``[lo0, hi0, lo1, hi1, ...]`` (``[]`` means [0, 256) for uint8). The upper
        edge is excluded.
    hist : ndarray, optional
        Overwritten (or, with `accumulate`, added to) and returned when it is float32
        of the output's shape; otherwise a new array is returned.
    accumulate : bool, optional
        Add to `hist` instead of overwriting it.

    Returns
    -------
    (histSize[0],) or tuple(histSize) ndarray of float32
        (OpenCV 5.1 returns a 1-D array for one dimension; 4.x returned (n, 1).)

    Notes
    -----
    Measured on OpenCV 5.1: the range ends are rounded to float32; with
    ``a = n / (hi - lo)`` and ``b = -a * lo`` a value x goes to bin
    ``floor(x * a + b)`` in float64, clamped to [0, n - 1], and counts unless
    ``x < lo or x >= hi``. A one-dimensional histogram of a single-channel uint16
    image without a mask takes a float32 path instead,
    ``floor(float32(float32(x) * float32(a)) + float32(b))``. NaN passes the range
    test and lands in the last bin, except on OpenCV's IPP path (one dimension, no
    mask, single-channel float32 source, integral lo >= 0, hi - lo = n), which drops it.
    """
    if isinstance(images, np.ndarray):
        images = [images]
    imgs = [check_image(im, "images", dtypes=(np.uint8, np.uint16, np.float32)) for im in images]
    if not imgs or any(
        im.shape[:2] != imgs[0].shape[:2] or im.dtype != imgs[0].dtype for im in imgs
    ):
        raise ShapeError("images must be a non-empty sequence of images of one size and dtype")
    planes: list[tuple[NDArray, bool]] = []  # (plane, whether its image has one channel)
    for im in imgs:
        n = 1 if im.ndim == 2 else im.shape[2]
        planes += [(im if im.ndim == 2 else im[..., c], n == 1) for c in range(n)]
    chans = [int(c) for c in channels]
    sizes = [int(n) for n in histSize]
    bounds = [float(r) for r in ranges]
    if not bounds and imgs[0].dtype == np.uint8:
        bounds = [0.0, 256.0] * len(chans)
    dims = len(chans)
    if dims < 1 or len(sizes) != dims or len(bounds) != 2 * dims:
        raise ValueError(
            "channels, histSize and ranges must have d, d and 2d entries, "
            f"got {chans}, {sizes}, {bounds}"
        )
    if any(c < 0 or c >= len(planes) for c in chans):
        raise ValueError(f"channels must index the {len(planes)} channel(s) of images, got {chans}")
    if any(n < 1 for n in sizes):
        raise ValueError(f"histSize must be >= 1, got {sizes}")
    m = _mask(mask, planes[0][0])
    keep = np.ones(planes[0][0].shape, bool) if m is None else m.copy()
    index = np.zeros(planes[0][0].shape, np.intp)
    for d, (c, n) in enumerate(zip(chans, sizes, strict=True)):
        lo32, hi32 = np.float32(bounds[2 * d]), np.float32(bounds[2 * d + 1])
        if not lo32 < hi32:
            raise ValueError(f"ranges must have lo < hi in every dimension, got {bounds}")
        x, single = planes[c]
        a = n / (float(hi32) - float(lo32))
        b = -a * float(lo32)
        f32_path = x.dtype == np.uint16 and dims == 1 and m is None and single
        # Integer images: the bin of every level once, then a table look-up.
        v = np.arange(1 << (8 * x.dtype.itemsize)).astype(x.dtype) if x.dtype.kind == "u" else x
        if f32_path:
            t = (v.astype(np.float32) * np.float32(a)) + np.float32(b)
        else:
            t = v.astype(np.float64) * a + b
        with np.errstate(invalid="ignore"):
            bins = np.where(np.isnan(t), n - 1, np.clip(np.floor(np.nan_to_num(t)), 0, n - 1))
            inside = ~((v < lo32) | (v >= hi32))
        if x.dtype == np.float32 and dims == 1 and m is None and single:
            ipp = float(lo32) == np.floor(lo32) and lo32 >= 0 and float(hi32) - float(lo32) == n
            if ipp:
                inside &= ~np.isnan(x)
        if x.dtype.kind == "u":
            every = bool(inside.all())
            bins = apply_lut(x, bins.astype(np.uint16 if n <= 65536 else np.float64))
            inside = np.True_ if every else apply_lut(x, inside.astype(np.uint8)).astype(bool)
        keep &= inside
        index = bins if dims == 1 else index * n + bins.astype(np.intp)
    picked = index.reshape(-1) if keep.all() else index[keep]
    counts = np.bincount(picked.astype(np.intp, copy=False), minlength=int(np.prod(sizes)))
    counts = counts.astype(np.float32)
    out = counts.reshape(sizes)
    shapes = [tuple(sizes)] + ([(sizes[0], 1)] if dims == 1 else [])
    if isinstance(hist, np.ndarray) and hist.dtype == np.float32 and hist.shape in shapes:
        if accumulate:
            hist += out.reshape(hist.shape)
        else:
            hist[...] = out.reshape(hist.shape)
        return hist
    return out


class CLAHE:
    """The object ``cv2.createCLAHE`` returns: ``apply``, clip limit and tile grid accessors.

    ``apply`` follows `cvref.intensity.clahe` with OpenCV's float32 arithmetic: the
    tile maps are ``round(float32(c(v)) * (float32(L - 1) / float32(area)))`` and the
    bilinear blend is evaluated in float32.
    """

    def __init__(self, clipLimit: float = 40.0, tileGridSize: tuple[int, int] = (8, 8)) -> None:
        self.setClipLimit(clipLimit)
        self.setTilesGridSize(tileGridSize)

    def getClipLimit(self) -> float:
        """The clip limit, a multiple of the mean bin count."""
        return self._clip

    def setClipLimit(self, clipLimit: float) -> None:
        """Set the clip limit; <= 0 disables clipping."""
        self._clip = check_real(clipLimit, "clipLimit", finite=False)

    def getTilesGridSize(self) -> tuple[int, int]:
        """The grid as (cols, rows), OpenCV's order."""
        return self._grid

    def setTilesGridSize(self, tileGridSize: tuple[int, int]) -> None:
        """Set the grid, given as (cols, rows)."""
        cols, rows = _tiles(tuple(tileGridSize))
        self._grid = (cols, rows)

    def collectGarbage(self) -> None:
        """Nothing to release (OpenCV frees its buffers here)."""

    def apply(self, src: ArrayLike, dst: NDArray | None = None) -> NDArray:
        """Equalise `src`, a (H, W) uint8 or uint16 image."""
        img = check_image(src, "src", dtypes=(np.uint8, np.uint16), channels=1)
        if img.ndim == 3:
            img = img[..., 0]
        tiles = (self._grid[1], self._grid[0])
        counts, th, tw = tile_histograms(img, tiles)
        area = th * tw
        counts = clip_histograms(counts, self._clip, area)
        levels = counts.shape[1]
        scale = np.float32(levels - 1) / np.float32(area)
        luts = _saturate(np.cumsum(counts, axis=1).astype(np.float32) * scale, img.dtype)
        out = interpolate_tiles(img, luts, tiles, (th, tw), np.float32)
        return _finish(out, dst, None)


def createCLAHE(clipLimit: float = 40.0, tileGridSize: tuple[int, int] = (8, 8)) -> CLAHE:
    """``cv2.createCLAHE``: a `CLAHE` object (tileGridSize is (cols, rows))."""
    return CLAHE(clipLimit, tileGridSize)
