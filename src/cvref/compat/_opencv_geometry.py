"""OpenCV 5.1 warps: ``warpAffine``, ``warpPerspective``, ``remap``, ``convertMaps`` and helpers.

Every kernel is an emulation of the arithmetic OpenCV 5.1.0 runs on x86-64 with AVX2
(the warp kernels are dispatched up to AVX2 even on AVX-512 machines), written from the
behavioural spec ``spec/geometry-warps.md`` and measurements of the installed wheel:

- NEAREST and LINEAR on uint8, uint16, float32 with 1, 3 or 4 channels (float maps for
  ``remap``): float32 source coordinates from the float32-rounded inverse matrix with
  fused multiply-adds, evaluated differently in the first ``16 (W // 16)`` columns of a
  row (vector body) and the last ``W % 16`` (scalar tail); nearest rounds half to even,
  bilinear blends the four taps with three float32 FMAs; every tap meets the border on
  its own.
- INTER_CUBIC on uint8, uint16, float32 with 1, 3 or 4 channels: OpenCV 5's table-free
  kernel, float32 Keys weights with ``A = -0.75`` and FMA accumulation; a batch of 8
  pixels whose 4x4 windows all lie outside the image gets the exact border value;
  positions are clamped to [-max(side, 16), 2 max(side, 16)] by the vector min/max, which
  turns NaN into the lower bound. 2-channel images
  and float64 run the scalar reference routine instead (`_cubic_ref`): the same
  unquantised float32 fractions, float32 weights grouped differently, per-row FMA
  chains (float64 work for float64) whose first fusion depends, for windows that leave
  the image, on the depth, channel count, border, channel and row (a measured table),
  and the outside-window rule applied pixel by pixel.
- Everything else (2 or more than 4 channels, float64, INTER_LANCZOS4, fixed-point
  maps): the legacy fixed-point path, coordinates in 1/32 pixel (nearest: 1/1024,
  half up) and interpolation tables (15-bit integers for uint8).
- With ``ipp=True`` (OpenCV's default) the cases OpenCV hands to Intel IPP (warpAffine
  NEAREST/LINEAR, warpPerspective LINEAR, 32F C1 NEAREST, on 1, 3, 4 channels of
  uint8/uint16/float32, BORDER_CONSTANT or BORDER_REPLICATE) follow a measured model
  of IPP (float64 coordinates, half-up nearest); IPP is closed source, so those cases
  are not bit-exact (conformance entries ``*/opencv-ipp``). ``ipp=False`` gives
  ``cv2.ipp.setUseIPP(False)``'s pixels.

Images are processed in bands of output rows, so temporaries stay bounded whatever the
image size.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import ShapeError
from cvref._core.fma import fma32, fma64
from cvref._core.validate import check_array, check_image, check_real
from cvref.compat._opencv_mat import check_mat

__all__ = [
    "BORDER_CONSTANT",
    "BORDER_DEFAULT",
    "BORDER_ISOLATED",
    "BORDER_REFLECT",
    "BORDER_REFLECT101",
    "BORDER_REFLECT_101",
    "BORDER_REPLICATE",
    "BORDER_TRANSPARENT",
    "BORDER_WRAP",
    "CV_16SC2",
    "CV_16UC1",
    "CV_32FC1",
    "CV_32FC2",
    "DECOMP_LU",
    "INTER_AREA",
    "INTER_BITS",
    "INTER_BITS2",
    "INTER_CUBIC",
    "INTER_LANCZOS4",
    "INTER_LINEAR",
    "INTER_LINEAR_EXACT",
    "INTER_MAX",
    "INTER_NEAREST",
    "INTER_NEAREST_EXACT",
    "INTER_TAB_SIZE",
    "INTER_TAB_SIZE2",
    "ROTATE_90_CLOCKWISE",
    "ROTATE_90_COUNTERCLOCKWISE",
    "ROTATE_180",
    "WARP_FILL_OUTLIERS",
    "WARP_INVERSE_MAP",
    "WARP_RELATIVE_MAP",
    "convertMaps",
    "flip",
    "getAffineTransform",
    "getPerspectiveTransform",
    "getRotationMatrix2D",
    "invertAffineTransform",
    "remap",
    "rotate",
    "warpAffine",
    "warpPerspective",
]

INTER_NEAREST, INTER_LINEAR, INTER_CUBIC, INTER_AREA, INTER_LANCZOS4 = 0, 1, 2, 3, 4
INTER_LINEAR_EXACT, INTER_NEAREST_EXACT, INTER_MAX = 5, 6, 7
INTER_BITS, INTER_BITS2, INTER_TAB_SIZE, INTER_TAB_SIZE2 = 5, 10, 32, 1024
WARP_FILL_OUTLIERS, WARP_INVERSE_MAP, WARP_RELATIVE_MAP = 8, 16, 32
BORDER_CONSTANT, BORDER_REPLICATE, BORDER_REFLECT, BORDER_WRAP = 0, 1, 2, 3
BORDER_REFLECT_101 = BORDER_REFLECT101 = BORDER_DEFAULT = 4
BORDER_TRANSPARENT, BORDER_ISOLATED = 5, 16
ROTATE_90_CLOCKWISE, ROTATE_180, ROTATE_90_COUNTERCLOCKWISE = 0, 1, 2
CV_16SC2, CV_16UC1, CV_32FC1, CV_32FC2 = 35, 2, 5, 37  # OpenCV 5: channels << 5
DECOMP_LU = 0

_F32 = np.float32
_DTYPES = (np.uint8, np.uint16, np.float32, np.float64)
_NEW_DTYPES = (np.dtype(np.uint8), np.dtype(np.uint16), np.dtype(np.float32))
#: Pixels per row chunk of OpenCV's AVX2 warp kernels; the rest of a row is scalar code.
_VECTOR = 16
#: Output elements per band (bounded temporaries).
_BAND = 1 << 17
_INT_MIN = -(2**31)
_CUBIC_A = _F32(-0.75)


# ---------------------------------------------------------------------------------------
# arguments


def _interpolation(flags: object, name: str = "flags") -> int:
    if isinstance(flags, (bool, np.bool_)) or not isinstance(flags, (int, np.integer)):
        raise TypeError(f"{name} must be an int (INTER_* | WARP_* flags), got {flags!r}")
    inter = int(flags) & 7
    if inter in (INTER_LINEAR_EXACT, INTER_NEAREST_EXACT, INTER_MAX):
        raise ValueError(
            f"{name}: interpolation {inter} is for resize only; use INTER_NEAREST, "
            "INTER_LINEAR, INTER_CUBIC or INTER_LANCZOS4"
        )
    return INTER_LINEAR if inter == INTER_AREA else inter


def _border_mode(mode: object) -> int:
    if isinstance(mode, (bool, np.bool_)) or not isinstance(mode, (int, np.integer)):
        raise TypeError(f"borderMode must be an int (BORDER_*), got {mode!r}")
    m = int(mode) & ~BORDER_ISOLATED
    if m not in range(6):
        raise ValueError(
            "borderMode must be BORDER_CONSTANT, BORDER_REPLICATE, BORDER_REFLECT, "
            f"BORDER_WRAP, BORDER_REFLECT_101 or BORDER_TRANSPARENT, got {mode}"
        )
    return m


def _border_vector(value: object) -> tuple[float, float, float, float]:
    """OpenCV's Scalar: a number v is (v, 0, 0, 0); a sequence is padded with zeros."""
    if value is None:
        return (0.0, 0.0, 0.0, 0.0)
    if isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool):
        return (float(value), 0.0, 0.0, 0.0)
    vals = [check_real(v, "borderValue", finite=False) for v in np.asarray(value).reshape(-1)]
    if len(vals) > 4:
        raise ValueError(f"borderValue holds at most 4 values, got {len(vals)}")
    return tuple(vals + [0.0] * (4 - len(vals)))  # type: ignore[return-value]


def _border_values(value: object, dtype: np.dtype, channels: int) -> NDArray:
    """One border value per channel (channel k takes element k & 3), in the image type
    (rounded half to even and saturated for integers)."""
    vec = np.asarray(_border_vector(value), np.float64)
    per = vec[np.arange(channels) & 3]
    if dtype.kind == "f":
        return per.astype(dtype)
    info = np.iinfo(dtype)
    return np.clip(np.rint(per), info.min, info.max).astype(dtype)


def _source(src: ArrayLike) -> tuple[NDArray, bool]:
    """(H, W, C) contiguous view of `src`, and whether the output is 2-D."""
    img = check_image(src, "src", dtypes=_DTYPES)
    flat = img.ndim == 2 or img.shape[2] == 1
    img3 = img.reshape(img.shape[0], img.shape[1], -1)
    return np.ascontiguousarray(img3), flat


def _dsize(dsize: object, src: NDArray) -> tuple[int, int]:
    """(width, height); None or (0, 0) means the size of src."""
    if dsize is None:
        return src.shape[1], src.shape[0]
    try:
        w, h = (int(v) for v in dsize)  # type: ignore[union-attr]
    except (TypeError, ValueError):
        raise TypeError(f"dsize must be (width, height), got {dsize!r}") from None
    if w == 0 and h == 0:
        return src.shape[1], src.shape[0]
    if w <= 0 or h <= 0:
        raise ValueError(f"dsize must be positive (width, height) or (0, 0), got {dsize!r}")
    return w, h


def _output(dst: Any, shape: tuple[int, int, int], dtype: np.dtype, flat: bool) -> NDArray:
    """The (H, W, C) buffer to write: `dst` itself when it matches, else zeros."""
    if _matches(dst, shape, dtype, flat):
        return dst.reshape(shape)
    return np.zeros(shape, dtype)


def _matches(dst: Any, shape: tuple[int, ...], dtype: np.dtype, flat: bool) -> bool:
    """Whether `dst` is a usable destination: the output's shape and dtype, where a
    single channel may come as (H, W) or (H, W, 1) (both are one-channel Mats)."""
    if not isinstance(dst, np.ndarray) or dst.dtype != dtype:
        return False
    return dst.shape == tuple(shape) or (flat and dst.shape in (shape[:2], (*shape[:2], 1)))


def _finish(out: NDArray, dst: Any, flat: bool) -> NDArray:
    result = out[..., 0] if flat else out
    if _matches(dst, out.shape, out.dtype, flat):
        if not np.shares_memory(dst, result):
            dst[...] = result.reshape(dst.shape)
        return dst
    return result


def _store(values: NDArray, dtype: np.dtype) -> NDArray:
    """saturate_cast: round half to even and clip for integers, cast for floats."""
    if dtype.kind == "f":
        return values.astype(dtype)
    info = np.iinfo(dtype)
    with np.errstate(invalid="ignore"):
        v = np.clip(np.rint(values), info.min, info.max)
        v = np.where(np.isnan(v), 0, v)
    return v.astype(dtype)


def _to_int(v: NDArray) -> NDArray[np.int64]:
    """float -> int32 as the SIMD conversions do: out of range and NaN give INT_MIN."""
    if v.size and v.min() > -(2.0**31) and v.max() < 2.0**31:  # NaN fails both
        return v.astype(np.int64)
    with np.errstate(invalid="ignore"):
        ok = np.isfinite(v) & (np.abs(v) < 2.0**31)
        return np.where(ok, np.where(ok, v, 0).astype(np.int64), _INT_MIN)


def _axis(p: NDArray[np.int64], n: int, mode: int) -> tuple[NDArray[np.int64], NDArray | None]:
    """Border index mapping (OpenCV's borderInterpolate) on an axis of length n.

    Returns the index into [0, n) and, for CONSTANT / TRANSPARENT, where p is inside.
    """
    if mode in (BORDER_CONSTANT, BORDER_TRANSPARENT):
        inside = (p >= 0) & (p < n)
        return np.clip(p, 0, n - 1), inside
    if n == 1 or mode == BORDER_REPLICATE:
        return np.clip(p, 0, n - 1), None
    if mode == BORDER_WRAP:
        return p % n, None
    if mode == BORDER_REFLECT:
        q = p % (2 * n)
        return np.where(q >= n, 2 * n - 1 - q, q), None
    q = p % (2 * n - 2)  # REFLECT_101
    return np.where(q >= n, 2 * n - 2 - q, q), None


def _both(a: NDArray | None, b: NDArray | None) -> NDArray | None:
    if a is None:
        return b
    return a if b is None else a & b


class _Taps:
    """Fetch source pixels at integer positions with the border rule, per tap."""

    def __init__(self, src: NDArray, mode: int, border: NDArray, work: type) -> None:
        self.h, self.w, self.c = src.shape
        self.flat = src.reshape(-1, self.c)
        self.mode = mode
        self.raw_border = border
        self.border = border.astype(work)
        self.work = work

    def index(self, ix: NDArray, iy: NDArray) -> tuple[NDArray, NDArray | None]:
        x, vx = _axis(ix, self.w, self.mode)
        y, vy = _axis(iy, self.h, self.mode)
        return y * self.w + x, _both(vx, vy)

    def inside(self, ix: NDArray, iy: NDArray, reach: int) -> bool:
        """Whether every window ``[ix, ix + reach] x [iy, iy + reach]`` lies in the
        image (then no border rule applies and taps can be fetched directly)."""
        return bool(
            ix.size
            and ix.min() >= 0
            and ix.max() + reach < self.w
            and iy.min() >= 0
            and iy.max() + reach < self.h
        )

    def fetch(self, ix: NDArray, iy: NDArray, old: NDArray | None = None) -> NDArray:
        """(n, C) values in the work type; outside taps give the border value
        (CONSTANT) or `old` (TRANSPARENT)."""
        idx, inside = self.index(ix, iy)
        vals = self.flat[idx].astype(self.work)
        if inside is not None and not inside.all():
            fill = self.border if self.mode == BORDER_CONSTANT or old is None else old
            vals = np.where(inside[:, None], vals, fill)
        return vals


# ---------------------------------------------------------------------------------------
# OpenCV 5 float kernels: NEAREST and LINEAR on 8U/16U/32F with 1, 3, 4 channels


def _affine_coords_f32(m: NDArray, y: NDArray, x: NDArray, width: int) -> tuple[NDArray, ...]:
    """Source coordinates of the AVX2 kernel: `m` the float32 inverse, (rows, cols) grids."""
    m0, m1, m2, m3, m4, m5 = (_F32(v) for v in m.reshape(-1)[:6])
    # x and y are full (rows, width) grids: y constant along a row, x = 0..width-1
    yf, xf = y[:, :1].astype(_F32), x[:1].astype(_F32)
    nb = width - width % _VECTOR  # the vector body; the last columns are the tail
    sx, sy = np.empty(x.shape, _F32), np.empty(x.shape, _F32)
    with np.errstate(over="ignore", invalid="ignore"):
        ym1, ym4 = yf * m1, yf * m4
        sx[:, :nb] = fma32(m0, xf[:, :nb], ym1 + m2)
        sy[:, :nb] = fma32(m3, xf[:, :nb], ym4 + m5)
        sx[:, nb:] = fma32(xf[:, nb:], m0, ym1) + m2
        sy[:, nb:] = fma32(xf[:, nb:], m3, ym4) + m5
    return sx, sy


def _perspective_coords_f32(m: NDArray, y: NDArray, x: NDArray, width: int) -> tuple[NDArray, ...]:
    m0, m1, m2, m3, m4, m5, m6, m7, m8 = (_F32(v) for v in m.reshape(-1))
    yf, xf = y[:, :1].astype(_F32), x[:1].astype(_F32)  # full grids, as for affine
    nb = width - width % _VECTOR
    nx, ny, nw = (np.empty(x.shape, _F32) for _ in range(3))
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        rows = ((m0, m1, m2), (m3, m4, m5), (m6, m7, m8))
        for out, (ma, mb, mc) in zip((nx, ny, nw), rows, strict=True):
            ym = yf * mb
            out[:, :nb] = fma32(ma, xf[:, :nb], ym + mc)
            out[:, nb:] = fma32(xf[:, nb:], ma, ym) + mc
        return nx / nw, ny / nw


def _nearest(taps: _Taps, sx: NDArray, sy: NDArray, old: NDArray | None, half_up: bool = False):
    """Values (n, C) and the written mask (None: all) of nearest sampling."""
    if half_up:
        with np.errstate(invalid="ignore", over="ignore"):
            ix, iy = _to_int(np.floor(sx + 0.5)), _to_int(np.floor(sy + 0.5))
            # IPP: a coordinate of exactly n - 0.5 still picks the last pixel
            ix = np.where(sx == taps.w - 0.5, taps.w - 1, ix)
            iy = np.where(sy == taps.h - 0.5, taps.h - 1, iy)
    else:
        ix, iy = _to_int(np.rint(sx)), _to_int(np.rint(sy))
    idx, inside = taps.index(ix, iy)
    vals = taps.flat[idx]
    if inside is None or inside.all():
        return vals, None
    if taps.mode == BORDER_CONSTANT:
        return np.where(inside[:, None], vals, taps.raw_border), None
    return vals, inside


def _bilinear_taps(
    taps: _Taps, ix: NDArray, iy: NDArray, old: NDArray | None
) -> tuple[NDArray, ...]:
    """The four (n, C) float32 taps at (ix, iy) .. (ix + 1, iy + 1): fetched directly
    where the 2x2 window is inside the image, with the border rule elsewhere."""
    w = taps.w
    steps = ((0, 0), (0, 1), (1, 0), (1, 1))
    if taps.inside(ix, iy, 1):
        i = iy * w + ix
        return tuple(taps.flat[i + (dy * w + dx)].astype(_F32) for dy, dx in steps)
    # a band that reaches past the image: every tap through the border rule, band-wide
    # (cheaper than fixing a list of pixels afterwards, and the same values)
    return tuple(taps.fetch(ix + dx, iy + dy, old) for dy, dx in steps)


def _bilinear_f32(
    taps: _Taps, sx: NDArray, sy: NDArray, old: NDArray | None, dtype: np.dtype
) -> tuple[NDArray, NDArray | None]:
    with np.errstate(invalid="ignore", over="ignore"):
        fx, fy = np.floor(sx), np.floor(sy)
        ix, iy = _to_int(fx), _to_int(fy)
        a = (sx - ix.astype(_F32)).astype(_F32)[:, None]
        b = (sy - iy.astype(_F32)).astype(_F32)[:, None]
    oldw = None if old is None else old.astype(_F32)
    p00, p01, p10, p11 = _bilinear_taps(taps, ix, iy, oldw)
    with np.errstate(invalid="ignore", over="ignore"):
        v0 = fma32(a, p01 - p00, p00)
        v1 = fma32(a, p11 - p10, p10)
        v = fma32(b, v1 - v0, v0)
    written = None
    if taps.mode == BORDER_TRANSPARENT:
        written = ~((ix < -1) | (ix >= taps.w) | (iy < -1) | (iy >= taps.h))
    return _store(v, dtype), written


# ---------------------------------------------------------------------------------------
# INTER_CUBIC: OpenCV 5's genericWarp


def _cubic_weights(t: NDArray) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Keys weights of the four taps for fractions t (float32), vector-path order."""
    one = _F32(1)
    om = (one - t).astype(_F32)
    w0 = _CUBIC_A * (t * (om * om).astype(_F32)).astype(_F32)
    t2 = (t * t).astype(_F32)
    w3 = _CUBIC_A * (t2 * om).astype(_F32)
    w1 = fma32(t2, fma32(_CUBIC_A + 2, t, -(_CUBIC_A + 3)), one)
    w2 = ((one - w0) - w1) - w3
    return w0.astype(_F32), w1, w2.astype(_F32), w3.astype(_F32)


def _cubic_coords_affine(m: NDArray, y: NDArray, x: NDArray) -> tuple[NDArray, NDArray]:
    m0, m1, m2, m3, m4, m5 = (_F32(v) for v in m.reshape(-1)[:6])
    yf, xf = y.astype(_F32), x.astype(_F32)
    with np.errstate(over="ignore", invalid="ignore"):
        sx = (yf * m1 + m2) + xf * m0
        sy = (yf * m4 + m5) + xf * m3
    return sx.astype(_F32), sy.astype(_F32)


def _cubic_coords_perspective(m: NDArray, y: NDArray, x: NDArray) -> tuple[NDArray, NDArray]:
    """Row terms in float32, then ``f32((rowX + m0 x) / (rowW + m6 x))`` in double."""
    m0, m1, m2, m3, m4, m5, m6, m7, m8 = (_F32(v) for v in m.reshape(-1))
    yf, xd = y.astype(_F32), x.astype(np.float64)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        rx, ry, rw = ((yf * a + b).astype(np.float64) for a, b in ((m1, m2), (m4, m5), (m7, m8)))
        inv = 1.0 / (rw + xd * float(m6))
        sx = (rx + xd * float(m0)) * inv
        sy = (ry + xd * float(m3)) * inv
    return sx.astype(_F32), sy.astype(_F32)


def _cubic_batches(outside: NDArray, transparent: bool) -> tuple[NDArray, NDArray]:
    """Per pixel of a (rows, W) band: whether its 8-pixel batch lies wholly outside, and
    the column whose destination value BORDER_TRANSPARENT's outside taps take.

    Batches start at multiples of 8. BORDER_CONSTANT: a last batch of the row's last 8
    pixels decides for all of them (rows narrower than 8: each pixel alone);
    BORDER_TRANSPARENT: the last ``W % 8`` pixels are always computed, with the
    destination value of their first pixel.
    """
    width = outside.shape[1]
    result = np.zeros_like(outside)
    first = np.zeros(outside.shape, np.int64)
    body = width - width % 8
    for s in range(0, body, 8):
        result[:, s : s + 8] = outside[:, s : s + 8].all(axis=1, keepdims=True)
        first[:, s : s + 8] = s
    if body < width:
        first[:, body:] = body
        if not transparent and width >= 8:  # the last batch, shifted left, wins
            result[:, width - 8 :] = outside[:, width - 8 :].all(axis=1, keepdims=True)
        elif not transparent:  # rows narrower than a batch: pixel by pixel
            result[:, :] = outside
    return result, first


def _bicubic(
    taps: _Taps,
    sx: NDArray,
    sy: NDArray,
    old: NDArray | None,
    dtype: np.dtype,
    batch_out: NDArray,
) -> tuple[NDArray, NDArray | None]:
    """Values (n, C) of INTER_CUBIC; `batch_out` marks pixels of all-outside batches."""
    sx, sy = _cubic_clamp(taps, sx, sy)
    ix, iy = _to_int(np.floor(sx)), _to_int(np.floor(sy))
    wx = _cubic_weights((sx - ix.astype(_F32)).astype(_F32))
    wy = _cubic_weights((sy - iy.astype(_F32)).astype(_F32))
    oldw = None if old is None else old.astype(_F32)
    acc = np.zeros((sx.size, taps.c), _F32)
    for r in range(4):
        s = None
        for k in range(4):
            p = taps.fetch(ix - 1 + k, iy - 1 + r, oldw)
            s = (p * wx[k][:, None]).astype(_F32) if s is None else fma32(p, wx[k][:, None], s)
        acc = fma32(s, wy[r][:, None], acc)
    out = _store(acc, dtype)
    if taps.mode == BORDER_CONSTANT:
        out = np.where(batch_out[:, None], taps.border.astype(dtype), out)
        return out, None
    if taps.mode == BORDER_TRANSPARENT:
        return out, ~batch_out
    return out, None


def _cubic_clamp(taps: _Taps, sx: NDArray, sy: NDArray) -> tuple[NDArray, NDArray]:
    """Coordinates clamped to [-lim, 2 lim] (lim = max(side, 16)) with the vector min/max,
    which turn NaN into -lim (probed: a NaN map position samples like -lim under every
    border, so CONSTANT gives the border value and TRANSPARENT leaves the pixel)."""
    lim_x, lim_y = max(taps.w, 16), max(taps.h, 16)
    cx = np.fmin(np.fmax(sx, _F32(-lim_x)), _F32(2 * lim_x)).astype(_F32)
    cy = np.fmin(np.fmax(sy, _F32(-lim_y)), _F32(2 * lim_y)).astype(_F32)
    return cx, cy


def _cubic_window_outside(taps: _Taps, sx: NDArray, sy: NDArray) -> NDArray:
    cx, cy = _cubic_clamp(taps, sx, sy)
    ix, iy = _to_int(np.floor(cx)), _to_int(np.floor(cy))
    # measured: a window ending at -1 still counts as inside
    return (ix + 3 < 0) | (ix - 1 >= taps.w) | (iy + 3 < 0) | (iy - 1 >= taps.h)


def _cubic_band(
    taps: _Taps, sx2: NDArray, sy2: NDArray, old: NDArray | None, dtype: np.dtype, vector: bool
) -> tuple[NDArray, NDArray | None]:
    """INTER_CUBIC on a (rows, W) band of coordinates.

    The vector kernel works in batches of 8 pixels; with BORDER_TRANSPARENT its outside
    taps take the destination value of the batch's first pixel.
    """
    sx, sy = sx2.reshape(-1), sy2.reshape(-1)
    if not vector:
        return _cubic_ref(taps, sx, sy, old, dtype)
    outside = _cubic_window_outside(taps, sx, sy).reshape(sx2.shape)
    batch, first = _cubic_batches(outside, old is not None)
    if old is not None:
        rows = np.arange(sx2.shape[0])[:, None]
        old = old.reshape(*sx2.shape, -1)[rows, first].reshape(old.shape)
    return _bicubic(taps, sx, sy, old, dtype, batch.reshape(-1))


#: INTER_CUBIC scalar reference routine, windows not inside the image:
#: (dtype, channels, border) -> (channels, window rows) whose row sum starts with
#: ``fma(p1, w1, p0 w0)`` instead of ``fma(p0, w0, p1 w1)``. Measured on the 5.1 wheel
#: (the compiled variants of the routine contract differently); never for uint16 and
#: float32, nor for windows inside the image.
_REF_P0_FIRST: dict[tuple[str, int, int], tuple[tuple[int, ...], tuple[int, ...]]] = {
    **{("uint8", 2, m): ((0, 1), (0, 1)) for m in (BORDER_REFLECT, BORDER_WRAP, BORDER_REFLECT101)},
    **{("float64", 1, m): ((0,), (0, 1)) for m in (BORDER_REFLECT, BORDER_WRAP, BORDER_REFLECT101)},
    **{
        ("float64", c, m): ((0,), (0, 1, 2, 3))
        for c in (2, 3, 4)
        for m in (BORDER_CONSTANT, BORDER_TRANSPARENT)
    },
    ("float64", 2, BORDER_REPLICATE): ((1,), (0, 1, 2, 3)),
    ("float64", 3, BORDER_REPLICATE): ((1,), (0, 1, 2, 3)),
    ("float64", 4, BORDER_REPLICATE): ((1, 2, 3), (0, 1, 2, 3)),
}


def _cubic_ref_weights(t: NDArray) -> tuple[NDArray, NDArray, NDArray, NDArray]:
    """Keys weights of the scalar reference routine for float32 fractions `t`.

    float32 throughout (also for float64 images): ``w0 = (A t)((1 - t)^2)``,
    ``w3 = (A t^2)(1 - t)``, ``w1 = fma(t^2, fma(A + 2, t, -(A + 3)), 1)``,
    ``w2 = ((1 - w0) - w1) - w3``.
    """
    one = _F32(1)
    om = (one - t).astype(_F32)
    t2 = (t * t).astype(_F32)
    w0 = ((_CUBIC_A * t).astype(_F32) * (om * om).astype(_F32)).astype(_F32)
    w3 = ((_CUBIC_A * t2).astype(_F32) * om).astype(_F32)
    w1 = fma32(t2, fma32(_CUBIC_A + 2, t, -(_CUBIC_A + 3)), one)
    w2 = (((one - w0).astype(_F32) - w1).astype(_F32) - w3).astype(_F32)
    return w0, w1, w2, w3


def _cubic_ref(
    taps: _Taps, sx: NDArray, sy: NDArray, old: NDArray | None, dtype: np.dtype
) -> tuple[NDArray, NDArray | None]:
    """INTER_CUBIC by OpenCV's scalar reference routine (2 channels, float64).

    Values (n, C) and the written mask (None: all) for float32 source coordinates.

    Notes
    -----
    Black-box facts measured on cv2 5.1.0 (IPP off; impulse images, images that are
    zero but for one or two taps, border-value images, random float64/float32 data
    and crafted uint8 sums within an ulp of a rounding tie), bit-exact for warpAffine,
    warpPerspective and remap (float, fixed-point and relative maps):

    - coordinates as for the vector kernel, clamped to ``[-max(W, 16), 2 max(W, 16)]``;
      ``ix = floor(sx)`` and the fraction ``t = f32(sx - ix)`` is used as is (no 1/32
      quantisation);
    - float32 weights for every depth (`_cubic_ref_weights`: ``w0 = (A t)(1 - t)^2``,
      ``w3 = (A t^2)(1 - t)``, unlike the vector kernel's ``A (t (1 - t)^2)``),
      widened to float64 for float64 images;
    - work type float64 for float64 images (taps, border value and destination values
      of TRANSPARENT unrounded), float32 otherwise;
    - rows first: ``s = fma(p3, w3, fma(p2, w2, fma(p0, w0, p1 w1)))`` (GCC's
      contraction of ``p0 w0 + p1 w1 + p2 w2 + p3 w3``), then ``acc = fma(s, wy_r,
      acc)`` top to bottom from 0; columns first, 2-D weights and unfused sums miss
      on 18-90 % of float pixels;
    - for windows not inside ``[0, W) x [0, H)`` some rows start with
      ``fma(p1, w1, p0 w0)`` instead (`_REF_P0_FIRST`: uint8 2-channel and float64
      1-channel under REFLECT/WRAP/REFLECT_101 rows 0-1, float64 2-4 channels channel 0
      under CONSTANT/TRANSPARENT and channel 1 (1-3 for 4 channels) under REPLICATE;
      every other case, uint16 and float32 always, as above);
    - CONSTANT / TRANSPARENT: a window wholly outside the image, where a window ending
      at column or row -1 still counts as inside, gives the exact border value or
      leaves the destination (pixel by pixel); others sum border values and
      destination values per tap;
    - integer depths: a NaN coordinate (NaN sum) stores the type's maximum.

    Not reproduced: the sign and payload of NaN results (the float64 FMA is emulated).
    """
    work = np.float64 if dtype == np.float64 else _F32
    fma = fma64 if work is np.float64 else fma32
    lim_x, lim_y = max(taps.w, 16), max(taps.h, 16)
    with np.errstate(invalid="ignore"):
        sx = np.clip(sx, -lim_x, 2 * lim_x).astype(_F32)
        sy = np.clip(sy, -lim_y, 2 * lim_y).astype(_F32)
    ix, iy = _to_int(np.floor(sx)), _to_int(np.floor(sy))
    wx = [w.astype(work)[:, None] for w in _cubic_ref_weights((sx - ix.astype(_F32)).astype(_F32))]
    wy = [w.astype(work)[:, None] for w in _cubic_ref_weights((sy - iy.astype(_F32)).astype(_F32))]
    oldw = None if old is None else old.astype(work)
    taps.work = work
    taps.border = taps.raw_border.astype(work)  # not via the float32 copy
    # windows that leave the image: some (dtype, channels, border, channel, row) start
    # the row with p0 w0 instead (measured; another compiled variant)
    swap: NDArray | None = None
    swap_rows: tuple[int, ...] = ()
    first = _REF_P0_FIRST.get((dtype.name, taps.c, taps.mode))
    if first is not None:
        inner = (ix >= 1) & (ix + 2 < taps.w) & (iy >= 1) & (iy + 2 < taps.h)
        if not inner.all():
            swap = ~inner[:, None] & np.isin(np.arange(taps.c), first[0])[None, :]
            swap_rows = first[1]
    acc = np.zeros((sx.size, taps.c), work)
    with np.errstate(invalid="ignore", over="ignore"):
        for r in range(4):
            p = [taps.fetch(ix - 1 + k, iy - 1 + r, oldw) for k in range(4)]
            s = fma(p[0], wx[0], (p[1] * wx[1]).astype(work))
            if swap is not None and r in swap_rows:
                s = np.where(swap, fma(p[1], wx[1], (p[0] * wx[0]).astype(work)), s)
            s = fma(p[3], wx[3], fma(p[2], wx[2], s))
            acc = fma(s, wy[r], acc)
    out = _store(acc, dtype)
    if dtype.kind == "u":  # NaN coordinates: measured, the saturated maximum
        out = np.where(np.isnan(acc), np.iinfo(dtype).max, out).astype(dtype)
    # measured: a window ending at column (row) -1 still counts as inside, as in the
    # vector kernel
    outside = (ix + 3 < 0) | (ix - 1 >= taps.w) | (iy + 3 < 0) | (iy - 1 >= taps.h)
    if taps.mode == BORDER_CONSTANT:
        return np.where(outside[:, None], taps.border.astype(dtype), out), None
    if taps.mode == BORDER_TRANSPARENT:
        return out, ~outside
    return out, None


# ---------------------------------------------------------------------------------------
# the legacy fixed-point path


def _bilinear_table() -> NDArray[np.float32]:
    t = np.arange(32, dtype=_F32) / _F32(32)
    return np.stack([_F32(1) - t, t], axis=1)


def _lanczos4_table() -> NDArray[np.float32]:
    """(32, 8) Lanczos-4 weights for fractions i/32, taps at offsets -3..+4."""
    s45 = math.sqrt(2.0) / 2.0
    phase = [(1, 0), (-s45, -s45), (0, 1), (s45, -s45), (-1, 0), (s45, s45), (0, -1), (-s45, s45)]
    out = np.zeros((32, 8), _F32)
    for i in range(32):
        t = float(_F32(i / 32))
        if t < float(np.finfo(_F32).eps):
            out[i, 3] = 1
            continue
        y0 = -(t + 3) * math.pi * 0.25
        s0, c0 = math.sin(y0), math.cos(y0)
        total = _F32(0)
        for k in range(8):
            y = -(t + 3 - k) * math.pi * 0.25
            out[i, k] = _F32((phase[k][0] * s0 + phase[k][1] * c0) / (y * y))
            total = _F32(total + out[i, k])
        out[i] = out[i] * (_F32(1) / total)
    return out


def _table_2d(one_d: NDArray[np.float32], integer: bool) -> NDArray:
    """(1024, k, k) weights: outer products; for 8U rounded to 15 bits summing to 32768."""
    k = one_d.shape[1]
    tab = (one_d[:, None, :, None] * one_d[None, :, None, :]).astype(_F32)  # [fy, fx, ky, kx]
    tab = tab.reshape(1024, k, k)
    if not integer:
        return tab
    itab = np.rint(tab.astype(np.float64) * 32768).astype(np.int64)
    lo = min(k // 2, k - 2)  # taps at offsets +1, +2 (bilinear sums never need it)
    for i in range(1024):
        diff = int(itab[i].sum()) - 32768
        if diff:
            block = itab[i, lo : lo + 2, lo : lo + 2]
            pos = np.unravel_index(np.argmax(block) if diff < 0 else np.argmin(block), (2, 2))
            block[pos] -= diff
    return itab


_TABLES: dict[tuple[int, bool], NDArray] = {}


def _table(interp: int, integer: bool) -> NDArray:
    key = (interp, integer)
    if key not in _TABLES:
        one = _bilinear_table() if interp == INTER_LINEAR else _lanczos4_table()
        _TABLES[key] = _table_2d(one, integer)
    return _TABLES[key]


def _sat16(v: NDArray) -> NDArray[np.int64]:
    return np.clip(v, -32768, 32767)


def _legacy_affine(m: NDArray, y: NDArray, x: NDArray, interp: int) -> tuple[NDArray, ...]:
    """Fixed-point positions of the legacy warpAffine: (ix, iy[, frac index])."""
    m = m.reshape(-1)
    xd, yd = x.astype(np.float64), y.astype(np.float64)
    adelta = np.rint(m[0] * xd * 1024).astype(np.int64)
    bdelta = np.rint(m[3] * xd * 1024).astype(np.int64)
    rd = 512 if interp == INTER_NEAREST else 16
    x0 = np.rint((m[1] * yd + m[2]) * 1024 + rd).astype(np.int64)
    y0 = np.rint((m[4] * yd + m[5]) * 1024 + rd).astype(np.int64)
    if interp == INTER_NEAREST:
        return _sat16((x0 + adelta) >> 10), _sat16((y0 + bdelta) >> 10)
    X = (x0 + adelta) >> 5
    Y = (y0 + bdelta) >> 5
    return _sat16(X >> 5), _sat16(Y >> 5), (Y & 31) * 32 + (X & 31)


def _legacy_perspective(m: NDArray, y: NDArray, x: NDArray, interp: int) -> tuple[NDArray, ...]:
    m = m.reshape(-1)
    xd, yd = x.astype(np.float64), y.astype(np.float64)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        # the row terms first: (m1 y + m2) + m0 x
        w = (m[7] * yd + m[8]) + m[6] * xd
        scale = 1.0 if interp == INTER_NEAREST else 32.0
        w = np.where(w != 0, scale / np.where(w != 0, w, 1), 0.0)
        fx = np.clip(((m[1] * yd + m[2]) + m[0] * xd) * w, _INT_MIN, 2**31 - 1)
        fy = np.clip(((m[4] * yd + m[5]) + m[3] * xd) * w, _INT_MIN, 2**31 - 1)
        X, Y = np.rint(fx).astype(np.int64), np.rint(fy).astype(np.int64)
    if interp == INTER_NEAREST:
        return _sat16(X), _sat16(Y)
    return _sat16(X >> 5), _sat16(Y >> 5), (Y & 31) * 32 + (X & 31)


def _legacy_nearest(taps: _Taps, ix: NDArray, iy: NDArray) -> tuple[NDArray, NDArray | None]:
    idx, inside = taps.index(ix, iy)
    vals = taps.flat[idx]
    if inside is None or inside.all():
        return vals, None
    if taps.mode == BORDER_CONSTANT:
        return np.where(inside[:, None], vals, taps.raw_border), None
    return vals, inside


def _legacy_interp(
    taps: _Taps,
    ix: NDArray,
    iy: NDArray,
    frac: NDArray,
    interp: int,
    dtype: np.dtype,
) -> tuple[NDArray, NDArray | None]:
    """Table interpolation (bilinear 2x2 or Lanczos-4 8x8) with the legacy borders.

    uint8 sums integers (15-bit weights); other depths sum float32 (float64 for
    float64) products left to right, except a Lanczos-4 window wholly inside the image,
    which sums each row first and then the row sums.
    """
    k = 2 if interp == INTER_LINEAR else 8
    lo = 0 if k == 2 else 3
    integer = dtype == np.uint8
    work = np.int64 if integer else (np.float64 if dtype == np.float64 else _F32)
    tab = _table(interp, integer)[frac]  # (n, k, k)
    n, c = ix.size, taps.c
    mode = taps.mode
    bvw = taps.raw_border.astype(work)
    xs = ix[:, None] - lo + np.arange(k)  # (n, k)
    ys = iy[:, None] - lo + np.arange(k)
    xin = (xs >= 0) & (xs < taps.w)
    yin = (ys >= 0) & (ys < taps.h)
    inside = yin[:, :, None] & xin[:, None, :]  # (n, k, k)
    whole = inside.reshape(n, -1).all(axis=1)
    if mode == BORDER_TRANSPARENT and k == 8:
        xm, _ = _axis(xs, taps.w, BORDER_REFLECT_101)
        ym, _ = _axis(ys, taps.h, BORDER_REFLECT_101)
    else:
        xm, _ = _axis(xs, taps.w, mode)
        ym, _ = _axis(ys, taps.h, mode)
    idx = ym[:, :, None] * taps.w + xm[:, None, :]  # (n, k, k)
    p = taps.flat[idx.reshape(-1)].reshape(n, k, k, c).astype(work)
    w = tab.astype(work)[..., None]  # (n, k, k, 1)
    one = work(32768) if integer else work(1)
    written = None
    if mode == BORDER_CONSTANT:
        if k == 2:
            out = _legacy_sum(np.where(inside[..., None], p, bvw), w, integer, work)
        else:
            d = np.where(inside[..., None], p - bvw, work(0))
            out = _legacy_sum(d, w, integer, work, base=bvw * one)
            if whole.any():
                out = np.where(whole[:, None], _legacy_sum(p, w, integer, work, rows=True), out)
        res = _legacy_store(out, dtype, integer)
        outside = ~(xin.any(axis=1) & yin.any(axis=1))
        return np.where(outside[:, None], taps.raw_border, res), None
    if mode == BORDER_TRANSPARENT:
        written = (ix >= 0) & (ix < taps.w) & (iy >= 0) & (iy < taps.h)
        if k == 2:
            out = _legacy_sum(np.where(inside[..., None], p, work(0)), w, integer, work)
            wsum = np.where(inside, tab, 0).reshape(n, -1).sum(axis=1).astype(work)
            wsum = np.where(wsum == 0, one, wsum)[:, None]
            scaled = (out * 32768) // wsum if integer else out / wsum
            out = np.where(whole[:, None], out, scaled)
            return _legacy_store(out, dtype, integer), written
    if k == 8:  # measured: the border sum runs on differences from borderValue in every mode
        out = _legacy_sum(p - bvw, w, integer, work, base=bvw * one)
    else:
        out = _legacy_sum(p, w, integer, work)
    if k == 8 and not integer and whole.any():
        out = np.where(whole[:, None], _legacy_sum(p, w, integer, work, rows=True), out)
    return _legacy_store(out, dtype, integer), written


def _legacy_sum(
    p: NDArray, w: NDArray, integer: bool, work: type, base: Any = None, rows: bool = False
) -> NDArray:
    """Sum of p * w over the (k, k) window: exact for integers; in `work` precision left
    to right, or each row first when `rows`."""
    if integer:
        total = (p * w).reshape(p.shape[0], -1, p.shape[-1]).sum(axis=1)
        return total if base is None else total + base
    k = p.shape[1]
    acc = None if base is None else np.broadcast_to(base, (p.shape[0], p.shape[-1])).astype(work)
    with np.errstate(invalid="ignore", over="ignore"):  # NaN and inf pixels pass through
        for r in range(k):
            row = acc if not rows else None
            for c in range(k):
                term = (p[:, r, c] * w[:, r, c]).astype(work)
                row = term if row is None else (row + term).astype(work)
            acc = row if not rows or acc is None else (acc + row).astype(work)
    return acc


def _legacy_store(v: NDArray, dtype: np.dtype, integer: bool) -> NDArray:
    if integer:
        return np.clip((v + 16384) >> 15, 0, 255).astype(dtype)
    return _store(v, dtype)


# ---------------------------------------------------------------------------------------
# IPP model (measured; IPP is closed source)


def _ipp_linear_f64(taps: _Taps, sx: NDArray, sy: NDArray, dtype: np.dtype):
    """float32 IPP bilinear model: float64 coordinates and weights, one final rounding."""
    fx, fy = np.floor(sx), np.floor(sy)
    ix, iy = _to_int(fx), _to_int(fy)
    a = (sx - fx)[:, None]
    b = (sy - fy)[:, None]
    taps.work = np.float64
    taps.border = taps.border.astype(np.float64)
    p00, p01 = taps.fetch(ix, iy), taps.fetch(ix + 1, iy)
    p10, p11 = taps.fetch(ix, iy + 1), taps.fetch(ix + 1, iy + 1)
    v = (1 - b) * ((1 - a) * p00 + a * p01) + b * ((1 - a) * p10 + a * p11)
    return _store(v, dtype), None


def _ipp_takes(kind: str, interp: int, mode: int, dtype: np.dtype, channels: int) -> bool:
    if mode not in (BORDER_CONSTANT, BORDER_REPLICATE) or channels not in (1, 3, 4):
        return False
    if dtype not in _NEW_DTYPES:
        return False
    if kind == "affine":
        return interp in (INTER_NEAREST, INTER_LINEAR)
    return interp == INTER_LINEAR or (
        interp == INTER_NEAREST and dtype == np.float32 and channels == 1
    )


# ---------------------------------------------------------------------------------------
# drivers


def _band_rows(width: int, channels: int, taps: int) -> int:
    return max(1, _BAND // max(1, width * channels * taps))


def _write(out: NDArray, r0: int, r1: int, vals: NDArray, written: NDArray | None) -> None:
    band = out[r0:r1].reshape(-1, out.shape[2])
    if written is None:
        band[...] = vals
    else:
        band[written] = vals[written]
    out[r0:r1] = band.reshape(r1 - r0, out.shape[2], -1).reshape(out[r0:r1].shape)


def _warp(
    src: ArrayLike,
    M: ArrayLike,
    dsize: object,
    dst: Any,
    flags: int,
    borderMode: int,
    borderValue: object,
    ipp: bool,
    kind: str,
) -> NDArray:
    img, flat = _source(src)
    shape = (2, 3) if kind == "affine" else (3, 3)
    m = check_array(M, "M", ndim=2).astype(np.float64)
    if m.shape != shape:
        raise ShapeError(f"M must be {shape[0]}x{shape[1]}, got shape {m.shape}")
    interp = _interpolation(flags)
    mode = _border_mode(borderMode)
    channels = img.shape[2]
    if interp in (INTER_CUBIC, INTER_LANCZOS4) and channels > 4:
        raise ShapeError(f"INTER_CUBIC and INTER_LANCZOS4 need at most 4 channels, got {channels}")
    w_d, h_d = _dsize(dsize, img)
    if not int(flags) & WARP_INVERSE_MAP:
        m = _invert_affine(m) if kind == "affine" else _invert_3x3(m)
    dtype = img.dtype
    border = _border_values(borderValue, dtype, channels)
    out = _output(dst, (h_d, w_d, channels), dtype, flat)
    new = dtype in _NEW_DTYPES and channels in (1, 3, 4)
    if interp == INTER_CUBIC:
        path = "cubic" if new else "cubic-ref"
    elif ipp and _ipp_takes(kind, interp, mode, dtype, channels):
        path = "ipp"
    elif interp in (INTER_NEAREST, INTER_LINEAR) and new:
        path = "float"
    else:
        path = "legacy"
    ntaps = {"cubic": 16, "cubic-ref": 16, "legacy": 4 if interp != INTER_LANCZOS4 else 64}
    rows = _band_rows(w_d, channels, ntaps.get(path, 4))
    m32 = m.astype(_F32)
    axis_aligned = m[0, 1] == 0 and m[1, 0] == 0
    x1 = np.arange(w_d)
    for r0 in range(0, h_d, rows):
        r1 = min(r0 + rows, h_d)
        y, x = np.broadcast_arrays(np.arange(r0, r1)[:, None], x1[None, :])
        taps = _Taps(img, mode, border, _F32)
        old = out[r0:r1].reshape(-1, channels) if mode == BORDER_TRANSPARENT else None
        if path == "float":
            coords = _affine_coords_f32 if kind == "affine" else _perspective_coords_f32
            sx, sy = (c.reshape(-1) for c in coords(m32, y, x, w_d))
            if interp == INTER_NEAREST:
                vals, written = _nearest(taps, sx, sy, old)
            else:
                vals, written = _bilinear_f32(taps, sx, sy, old, dtype)
        elif path == "cubic" or path == "cubic-ref":
            coords = _cubic_coords_affine if kind == "affine" else _cubic_coords_perspective
            sx2, sy2 = coords(m32, y, x)
            sx, sy = sx2.reshape(-1), sy2.reshape(-1)
            vals, written = _cubic_band(taps, sx2, sy2, old, dtype, path == "cubic")
        elif path == "ipp":
            xd, yd = x.astype(np.float64), y.astype(np.float64)
            if kind == "affine":
                sx = (m[0, 0] * xd + m[0, 1] * yd + m[0, 2]).reshape(-1)
                sy = (m[1, 0] * xd + m[1, 1] * yd + m[1, 2]).reshape(-1)
            else:
                with np.errstate(divide="ignore", invalid="ignore"):
                    ww = m[2, 0] * xd + m[2, 1] * yd + m[2, 2]
                    sx = ((m[0, 0] * xd + m[0, 1] * yd + m[0, 2]) / ww).reshape(-1)
                    sy = ((m[1, 0] * xd + m[1, 1] * yd + m[1, 2]) / ww).reshape(-1)
            if interp == INTER_NEAREST:
                vals, written = _nearest(taps, sx, sy, None, half_up=True)
            elif dtype == np.float32:
                vals, written = _ipp_linear_f64(taps, sx, sy, dtype)
            else:
                half_up = mode == BORDER_REPLICATE and axis_aligned
                vals, written = _ipp_bilinear_int(
                    taps, sx.astype(_F32), sy.astype(_F32), dtype, half_up
                )
        else:
            legacy = _legacy_affine if kind == "affine" else _legacy_perspective
            pos = [c.reshape(-1) for c in legacy(m, y, x, interp)]
            if interp == INTER_NEAREST:
                vals, written = _legacy_nearest(taps, pos[0], pos[1])
            else:
                vals, written = _legacy_interp(taps, pos[0], pos[1], pos[2], interp, dtype)
        _write(out, r0, r1, vals, written)
    return _finish(out, dst, flat)


def _ipp_bilinear_int(taps: _Taps, sx: NDArray, sy: NDArray, dtype: np.dtype, half_up: bool):
    vals, written = _bilinear_f32(taps, sx, sy, None, np.dtype(np.float32))
    if half_up:
        info = np.iinfo(dtype)
        return np.clip(np.floor(vals + _F32(0.5)), info.min, info.max).astype(dtype), written
    return _store(vals, dtype), written


def _invert_affine(m: NDArray) -> NDArray:
    d = m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]
    d = 1.0 / d if d != 0 else 0.0
    a11, a22, a12, a21 = m[1, 1] * d, m[0, 0] * d, -m[0, 1] * d, -m[1, 0] * d
    b1 = -a11 * m[0, 2] - a12 * m[1, 2]
    b2 = -a21 * m[0, 2] - a22 * m[1, 2]
    return np.array([[a11, a12, b1], [a21, a22, b2]])


def _invert_3x3(m: NDArray) -> NDArray:
    try:
        return np.linalg.inv(m)
    except np.linalg.LinAlgError:
        return np.zeros((3, 3))


def warpAffine(
    src: ArrayLike,
    M: ArrayLike,
    dsize: tuple[int, int] | None,
    dst: NDArray | None = None,
    flags: int = INTER_LINEAR,
    borderMode: int = BORDER_CONSTANT,
    borderValue: object = 0,
    hint: int = 0,
    *,
    ipp: bool = True,
) -> NDArray:
    """``cv2.warpAffine``: ``dst(x, y) = src(Minv (x, y, 1))``.

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Source image.
    M : (2, 3) array_like
        Affine matrix mapping source to destination (x = column, y = row); with
        ``flags | WARP_INVERSE_MAP`` it maps destination to source.
    dsize : (width, height) or None
        Output size; None or (0, 0) for the size of `src`.
    dst : ndarray, optional
        Filled and returned when it has the output's shape and dtype; its old values
        are what BORDER_TRANSPARENT leaves (zeros without it).
    flags : int
        INTER_NEAREST, INTER_LINEAR (INTER_AREA means it too), INTER_CUBIC or
        INTER_LANCZOS4, optionally ``| WARP_INVERSE_MAP``.
    borderMode : int
        BORDER_CONSTANT, REPLICATE, REFLECT, WRAP, REFLECT_101 or TRANSPARENT.
    borderValue : float or sequence of up to 4 floats
        BORDER_CONSTANT's value; a number v means (v, 0, 0, 0).
    hint : int
        OpenCV's AlgorithmHint; no effect on x86 (accepted and ignored).
    ipp : bool, optional
        Emulate OpenCV's default IPP dispatch (True) or ``cv2.ipp.setUseIPP(False)``.

    Returns
    -------
    ndarray of `src`'s dtype, (height, width[, C])

    Notes
    -----
    Convention: pixel centres at integer coordinates, no half-pixel offset; the
    inverse of `M` is computed in double (a singular `M` silently becomes the zero
    map) and rounded to float32 for the NEAREST/LINEAR/CUBIC kernels. See the module
    docstring for the code paths; conformance entries ``warpAffine/opencv-ipp-off``
    (exact) and ``warpAffine/opencv`` (IPP on, measured).

    Examples
    --------
    >>> img = np.arange(12, dtype=np.uint8).reshape(3, 4)
    >>> warpAffine(img, [[1, 0, 1], [0, 1, 0]], (4, 3), ipp=False).tolist()
    [[0, 0, 1, 2], [0, 4, 5, 6], [0, 8, 9, 10]]
    """
    return _warp(src, M, dsize, dst, flags, borderMode, borderValue, ipp, "affine")


def warpPerspective(
    src: ArrayLike,
    M: ArrayLike,
    dsize: tuple[int, int] | None,
    dst: NDArray | None = None,
    flags: int = INTER_LINEAR,
    borderMode: int = BORDER_CONSTANT,
    borderValue: object = 0,
    hint: int = 0,
    *,
    ipp: bool = True,
) -> NDArray:
    """``cv2.warpPerspective``: ``dst(x, y) = src(Minv (x, y, 1))`` with the division.

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Source image.
    M : (3, 3) array_like
        Homography mapping source to destination (destination to source with
        ``WARP_INVERSE_MAP``); inverted in double (a singular M becomes zeros).
    dsize, dst, flags, borderMode, borderValue, hint, ipp
        As for `warpAffine`.

    Returns
    -------
    ndarray of `src`'s dtype, (height, width[, C])

    Examples
    --------
    >>> img = np.arange(12, dtype=np.uint8).reshape(3, 4)
    >>> warpPerspective(img, np.eye(3), (4, 3), ipp=False).tolist()
    [[0, 1, 2, 3], [4, 5, 6, 7], [8, 9, 10, 11]]
    """
    return _warp(src, M, dsize, dst, flags, borderMode, borderValue, ipp, "perspective")


# ---------------------------------------------------------------------------------------
# remap and convertMaps


def _maps(map1: ArrayLike, map2: ArrayLike | None) -> tuple[str, NDArray, NDArray | None]:
    """("float", (H, W, 2) float32 xy, None) or ("fixed", (H, W, 2) int16 xy, frac|None)."""
    m1 = check_array(map1, "map1", dtypes=(np.float32, np.int16), ndim=(2, 3))
    m2 = None if map2 is None else np.asarray(map2)
    if m2 is not None and m2.size == 0:
        m2 = None
    if m1.dtype == np.float32:
        if m1.ndim == 3:
            if m1.shape[2] != 2:
                raise ShapeError(f"map1 must be (H, W, 2) or (H, W), got shape {m1.shape}")
            return "float", m1, None
        if m2 is None or m2.dtype != np.float32 or m2.shape != m1.shape:
            raise ShapeError("a (H, W) float32 map1 needs a float32 map2 of the same shape (y)")
        return "float", np.stack([m1, m2], axis=-1), None
    if m1.ndim != 3 or m1.shape[2] != 2:
        raise ShapeError(f"an int16 map1 must be (H, W, 2), got shape {m1.shape}")
    if m2 is not None:
        if m2.dtype not in (np.uint16, np.int16) or m2.shape != m1.shape[:2]:
            raise ShapeError(
                f"map2 of an int16 map1 must be (H, W) uint16 or int16, got {m2.dtype} {m2.shape}"
            )
        m2 = m2.astype(np.int64) & 1023
    return "fixed", m1, m2


def remap(
    src: ArrayLike,
    map1: ArrayLike,
    map2: ArrayLike | None,
    interpolation: int,
    dst: NDArray | None = None,
    borderMode: int = BORDER_CONSTANT,
    borderValue: object = 0,
    hint: int = 0,
) -> NDArray:
    """``cv2.remap``: ``dst(x, y) = src(map_x(x, y), map_y(x, y))``.

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Source image, both sides below 32767.
    map1 : ndarray
        (H', W', 2) float32 (x, y); or (H', W') float32 x with `map2` the y; or
        (H', W', 2) int16 integer parts from `convertMaps`.
    map2 : ndarray or None
        The float32 y map, or the uint16 fraction indices of fixed-point maps (None:
        integer positions).
    interpolation : int
        INTER_NEAREST, INTER_LINEAR, INTER_CUBIC or INTER_LANCZOS4, optionally
        ``| WARP_RELATIVE_MAP`` (the map holds offsets from the destination pixel).
    dst, borderMode, borderValue, hint
        As for `warpAffine`.

    Returns
    -------
    ndarray of `src`'s dtype, (H', W'[, C])

    Notes
    -----
    OpenCV's remap has no IPP path in 5.1. Float maps on uint8/uint16/float32 with 1,
    3 or 4 channels and NEAREST/LINEAR take the float kernels; other cases (fixed-point
    maps, 2 or > 4 channels, float64, LANCZOS4) round positions to 1/32 pixel.

    Examples
    --------
    >>> img = np.arange(6, dtype=np.float32).reshape(2, 3)
    >>> mx = np.full((1, 2), 0.5, np.float32)
    >>> remap(img, mx, np.zeros((1, 2), np.float32), INTER_LINEAR).tolist()
    [[0.5, 0.5]]
    """
    img, flat = _source(src)
    if max(img.shape[:2]) >= 32767:
        raise ShapeError(f"src sides must be below 32767, got {img.shape[:2]}")
    if isinstance(interpolation, (bool, np.bool_)) or not isinstance(
        interpolation, (int, np.integer)
    ):
        raise TypeError(f"interpolation must be an int (INTER_*), got {interpolation!r}")
    relative = bool(int(interpolation) & WARP_RELATIVE_MAP)
    interp = _interpolation(int(interpolation) & 7, "interpolation")
    mode = _border_mode(borderMode)
    kind, xy, frac = _maps(map1, map2)
    if kind == "fixed" and frac is None and interp != INTER_NEAREST:
        # OpenCV reads garbage fractions here (different pixels from run to run)
        raise ValueError(
            "an int16 map1 without map2 holds whole pixels: use INTER_NEAREST, or pass the "
            "fraction map from convertMaps(..., nninterpolation=False)"
        )
    channels = img.shape[2]
    if interp in (INTER_CUBIC, INTER_LANCZOS4) and channels > 4:
        raise ShapeError(f"INTER_CUBIC and INTER_LANCZOS4 need at most 4 channels, got {channels}")
    h_d, w_d = xy.shape[:2]
    if max(h_d, w_d) >= 32767:
        raise ShapeError(f"map sides must be below 32767, got {(h_d, w_d)}")
    dtype = img.dtype
    border = _border_values(borderValue, dtype, channels)
    out = _output(dst, (h_d, w_d, channels), dtype, flat)
    new = dtype in _NEW_DTYPES and channels in (1, 3, 4)
    rows = _band_rows(w_d, channels, 64 if interp == INTER_LANCZOS4 else 16)
    x1 = np.arange(w_d)
    for r0 in range(0, h_d, rows):
        r1 = min(r0 + rows, h_d)
        y, x = np.broadcast_arrays(np.arange(r0, r1)[:, None], x1[None, :])
        band = xy[r0:r1]
        taps = _Taps(img, mode, border, _F32)
        old = out[r0:r1].reshape(-1, channels) if mode == BORDER_TRANSPARENT else None
        fb = None if frac is None else frac[r0:r1]
        if kind == "float":
            sx2, sy2 = band[..., 0], band[..., 1]
            if relative:
                sx2 = (sx2 + x.astype(_F32)).astype(_F32)
                sy2 = (sy2 + y.astype(_F32)).astype(_F32)
        else:
            ixm = band[..., 0].astype(np.int64)
            iym = band[..., 1].astype(np.int64)
            if relative:
                ixm, iym = ixm + x, iym + y
        if interp == INTER_CUBIC:
            if kind == "fixed":
                fxm = np.zeros_like(ixm) if fb is None else fb & 31
                fym = np.zeros_like(iym) if fb is None else fb >> 5
                sx2 = (ixm.astype(_F32) + fxm.astype(_F32) / _F32(32)).astype(_F32)
                sy2 = (iym.astype(_F32) + fym.astype(_F32) / _F32(32)).astype(_F32)
            vals, written = _cubic_band(taps, sx2, sy2, old, dtype, new)
        elif kind == "float" and new and interp != INTER_LANCZOS4:
            sx, sy = sx2.reshape(-1), sy2.reshape(-1)
            if interp == INTER_NEAREST:
                vals, written = _nearest(taps, sx, sy, old)
            else:
                vals, written = _bilinear_f32(taps, sx, sy, old, dtype)
        else:
            if kind == "float":
                if interp == INTER_NEAREST:
                    ixm = _sat16(_to_int(np.rint(sx2)))
                    iym = _sat16(_to_int(np.rint(sy2)))
                    fb = None
                else:
                    X = _to_int(np.rint(sx2 * _F32(32)))
                    Y = _to_int(np.rint(sy2 * _F32(32)))
                    ixm, iym = _sat16(X >> 5), _sat16(Y >> 5)
                    fb = (Y & 31) * 32 + (X & 31)
            if interp == INTER_NEAREST:
                if fb is not None:
                    ixm = ixm + ((fb & 31) >= 16)
                    iym = iym + ((fb >> 5) >= 16)
                vals, written = _legacy_nearest(taps, ixm.reshape(-1), iym.reshape(-1))
            else:
                fr = np.zeros(ixm.size, np.int64) if fb is None else fb.reshape(-1)
                vals, written = _legacy_interp(
                    taps, ixm.reshape(-1), iym.reshape(-1), fr, interp, dtype
                )
        _write(out, r0, r1, vals, written)
    return _finish(out, dst, flat)


def convertMaps(
    map1: ArrayLike,
    map2: ArrayLike | None,
    dstmap1type: int,
    dstmap1: NDArray | None = None,
    dstmap2: NDArray | None = None,
    nninterpolation: bool = False,
) -> tuple[NDArray, NDArray | None]:
    """``cv2.convertMaps``: float maps to OpenCV's fixed-point format and back.

    Parameters
    ----------
    map1, map2 : ndarray
        Float maps ((H, W, 2) float32, or (H, W) x and y float32) or fixed-point maps
        ((H, W, 2) int16 and (H, W) uint16 or None).
    dstmap1type : int
        CV_16SC2 (fixed point), CV_32FC1 (two float maps) or CV_32FC2 (one (H, W, 2)).
    nninterpolation : bool
        For CV_16SC2: round to whole pixels, no fraction map.

    Returns
    -------
    (map1, map2)
        CV_16SC2: (H, W, 2) int16 ``round(32 v) >> 5`` and (H, W) uint16
        ``(iy & 31) * 32 + (ix & 31)`` (None with `nninterpolation`); float targets:
        ``int + frac / 32`` in float32.

    Examples
    --------
    >>> xy, frac = convertMaps(np.full((1, 1), 2.25, np.float32),
    ...                        np.full((1, 1), 0.5, np.float32), CV_16SC2)
    >>> xy.tolist(), frac.tolist()
    ([[[2, 0]]], [[520]])
    """
    kind, xy, frac = _maps(map1, map2)
    if dstmap1type not in (CV_16SC2, CV_32FC1, CV_32FC2):
        raise ValueError(f"dstmap1type must be CV_16SC2, CV_32FC1 or CV_32FC2, got {dstmap1type}")
    if kind == "float":
        if dstmap1type != CV_16SC2:
            if dstmap1type == CV_32FC2:
                return xy.copy(), None
            if nninterpolation:  # measured: OpenCV then drops the y map
                return xy[..., 0].copy(), None
            return xy[..., 0].copy(), xy[..., 1].copy()
        if nninterpolation:
            ints = _sat16(_to_int(np.rint(xy)))
            return ints.astype(np.int16), None
        fixed = _to_int(np.rint(xy * _F32(32)))
        ints = _sat16(fixed >> 5).astype(np.int16)
        fr = ((fixed[..., 1] & 31) * 32 + (fixed[..., 0] & 31)).astype(np.uint16)
        return ints, fr
    if dstmap1type == CV_16SC2:
        return xy.copy(), None if frac is None else frac.astype(np.uint16)
    f = np.zeros(xy.shape[:2], np.int64) if frac is None else frac
    scale = _F32(1 / 32)
    fx = xy[..., 0].astype(_F32) + (f & 31).astype(_F32) * scale
    fy = xy[..., 1].astype(_F32) + (f >> 5).astype(_F32) * scale
    if dstmap1type == CV_32FC2:
        return np.stack([fx, fy], axis=-1).astype(_F32), None
    return fx.astype(_F32), fy.astype(_F32)


# ---------------------------------------------------------------------------------------
# matrices, rotate and flip


def _points(pts: ArrayLike, name: str, n: int) -> NDArray[np.float64]:
    arr = check_array(pts, name, dtypes=(np.float32, np.float64))
    arr = arr.reshape(-1, 2) if arr.size == 2 * n else arr
    if arr.shape != (n, 2):
        raise ShapeError(f"{name} must hold {n} points (x, y) as ({n}, 2), got {np.shape(pts)}")
    return arr.astype(_F32).astype(np.float64)


def _solve_lu(a: NDArray, b: NDArray) -> NDArray | None:
    """Gaussian elimination with partial pivoting (OpenCV's DECOMP_LU); None if singular."""
    a, b = a.copy(), b.copy()
    n = a.shape[0]
    for i in range(n):
        k = i + int(np.argmax(np.abs(a[i:, i])))
        if abs(a[k, i]) < np.finfo(np.float64).eps * 10:
            return None
        if k != i:
            a[[i, k]] = a[[k, i]]
            b[[i, k]] = b[[k, i]]
        d = -1.0 / a[i, i]
        for j in range(i + 1, n):
            alpha = a[j, i] * d
            a[j, i + 1 :] += alpha * a[i, i + 1 :]
            b[j] += alpha * b[i]
    x = np.zeros(n)
    for i in range(n - 1, -1, -1):
        s = b[i]
        for k in range(i + 1, n):
            s -= a[i, k] * x[k]
        x[i] = s / a[i, i]
    return x


def getAffineTransform(src: ArrayLike, dst: ArrayLike) -> NDArray[np.float64]:
    """``cv2.getAffineTransform``: the 2x3 matrix mapping 3 points onto 3 points.

    Parameters
    ----------
    src, dst : (3, 2) ndarray of float32 (or float64, rounded to float32 as OpenCV does)
        Corresponding points (x, y).

    Returns
    -------
    (2, 3) ndarray of float64
        Zeros when the points are collinear (OpenCV's solve fails silently).

    Examples
    --------
    >>> s = np.array([[0, 0], [1, 0], [0, 1]], np.float32)
    >>> getAffineTransform(s, s + 2).tolist()
    [[1.0, 0.0, 2.0], [0.0, 1.0, 2.0]]
    """
    p, q = _points(src, "src", 3), _points(dst, "dst", 3)
    a = np.zeros((6, 6))
    b = np.zeros(6)
    for i in range(3):
        a[2 * i, 0:3] = a[2 * i + 1, 3:6] = (p[i, 0], p[i, 1], 1.0)
        b[2 * i], b[2 * i + 1] = q[i]
    x = _solve_lu(a, b)
    return np.zeros((2, 3)) if x is None else x.reshape(2, 3)


def getPerspectiveTransform(
    src: ArrayLike, dst: ArrayLike, solveMethod: int = DECOMP_LU
) -> NDArray[np.float64]:
    """``cv2.getPerspectiveTransform``: the 3x3 homography mapping 4 points onto 4.

    Parameters
    ----------
    src, dst : (4, 2) ndarray of float32 (or float64, rounded to float32)
        Corresponding points (x, y).
    solveMethod : int
        DECOMP_LU (the only one emulated).

    Returns
    -------
    (3, 3) ndarray of float64 with ``M[2, 2] = 1`` (zeros if degenerate)

    Examples
    --------
    >>> s = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
    >>> getPerspectiveTransform(s, 2 * s).tolist()
    [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]]
    """
    if solveMethod != DECOMP_LU:
        raise ValueError(f"solveMethod: only DECOMP_LU (0) is emulated, got {solveMethod}")
    p, q = _points(src, "src", 4), _points(dst, "dst", 4)
    a = np.zeros((8, 8))
    b = np.zeros(8)
    for i in range(4):
        x, y = p[i]
        u, v = q[i]
        # measured: the products of the last two columns are rounded to float32
        xu, yu, xv, yv = (
            float(_F32(_F32(s) * _F32(t))) for s, t in ((x, u), (y, u), (x, v), (y, v))
        )
        a[i] = (x, y, 1, 0, 0, 0, -xu, -yu)
        a[i + 4] = (0, 0, 0, x, y, 1, -xv, -yv)
        b[i], b[i + 4] = u, v
    sol = _solve_lu(a, b)
    if sol is None:
        return np.zeros((3, 3))
    return np.append(sol, 1.0).reshape(3, 3)


def getRotationMatrix2D(center: ArrayLike, angle: float, scale: float) -> NDArray[np.float64]:
    """``cv2.getRotationMatrix2D``: rotation by `angle` degrees about `center`, scaled.

    Parameters
    ----------
    center : (x, y)
        Rounded to float32 first (OpenCV's Point2f); the centre of a W x H image is
        ((W - 1) / 2, (H - 1) / 2).
    angle : float
        Degrees, positive = counter-clockwise on screen (y down).
    scale : float
        Isotropic scale.

    Returns
    -------
    (2, 3) ndarray of float64
        ``[[a, b, (1 - a) cx - b cy], [-b, a, b cx + (1 - a) cy]]`` with
        ``a = scale cos``, ``b = scale sin``; maps source to destination.

    Examples
    --------
    >>> getRotationMatrix2D((0, 0), 0, 2).tolist()
    [[2.0, 0.0, 0.0], [-0.0, 2.0, 0.0]]
    """
    c = check_array(center, "center").reshape(-1)
    if c.size != 2:
        raise ShapeError(f"center must be (x, y), got {np.shape(center)}")
    cx, cy = (float(_F32(v)) for v in c)
    theta = check_real(angle, "angle") * (math.pi / 180)
    s = check_real(scale, "scale")
    alpha, beta = math.cos(theta) * s, math.sin(theta) * s
    return np.array(
        [
            [alpha, beta, (1 - alpha) * cx - beta * cy],
            [-beta, alpha, beta * cx + (1 - alpha) * cy],
        ]
    )


def invertAffineTransform(M: ArrayLike, iM: NDArray | None = None) -> NDArray:
    """``cv2.invertAffineTransform``: the inverse of a 2x3 affine matrix.

    Parameters
    ----------
    M : (2, 3) ndarray of float32 or float64
        The matrix; a singular one gives zeros (no error).
    iM : ndarray, optional
        Filled when it has the output's shape and dtype.

    Returns
    -------
    (2, 3) ndarray of M's dtype

    Examples
    --------
    >>> invertAffineTransform(np.array([[2.0, 0, 4], [0, 2, 0]])).tolist()
    [[0.5, 0.0, -2.0], [0.0, 0.5, -0.0]]
    """
    m = check_array(M, "M", dtypes=(np.float32, np.float64), ndim=2)
    if m.shape != (2, 3):
        raise ShapeError(f"M must be 2x3, got shape {m.shape}")
    out = _invert_affine(m.astype(np.float64)).astype(m.dtype)
    if isinstance(iM, np.ndarray) and iM.shape == out.shape and iM.dtype == out.dtype:
        iM[...] = out
        return iM
    return out


def rotate(src: ArrayLike, rotateCode: int, dst: NDArray | None = None) -> NDArray:
    """``cv2.rotate``: rotation by a multiple of 90 degrees (a copy).

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray
        Image.
    rotateCode : int
        ROTATE_90_CLOCKWISE, ROTATE_180 or ROTATE_90_COUNTERCLOCKWISE.
    dst : ndarray, optional
        Filled when it has the output's shape and dtype.

    Returns
    -------
    ndarray, (W, H[, C]) or (H, W[, C])

    Examples
    --------
    >>> rotate(np.array([[1, 2], [3, 4]], np.uint8), ROTATE_90_CLOCKWISE).tolist()
    [[3, 1], [4, 2]]
    """
    img = check_mat(src, "src", dtypes=_DTYPES)
    if rotateCode not in (0, 1, 2) or isinstance(rotateCode, bool):
        raise ValueError(
            "rotateCode must be ROTATE_90_CLOCKWISE, ROTATE_180 or ROTATE_90_COUNTERCLOCKWISE, "
            f"got {rotateCode!r}"
        )
    out = np.ascontiguousarray(np.rot90(img, {0: -1, 1: 2, 2: 1}[rotateCode]))
    return _copy_into(out, dst)


def flip(src: ArrayLike, flipCode: int, dst: NDArray | None = None) -> NDArray:
    """``cv2.flip``: 0 flips rows (upside down), > 0 columns, < 0 both.

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray
        Image.
    flipCode : int
        Which axes to flip.
    dst : ndarray, optional
        Filled when it has the output's shape and dtype.

    Returns
    -------
    ndarray, shape and dtype of `src`

    Examples
    --------
    >>> flip(np.array([[1, 2], [3, 4]], np.uint8), 1).tolist()
    [[2, 1], [4, 3]]
    """
    img = check_mat(src, "src", dtypes=_DTYPES)
    if isinstance(flipCode, (bool, np.bool_)) or not isinstance(flipCode, (int, np.integer)):
        raise TypeError(f"flipCode must be an int, got {flipCode!r}")
    if flipCode == 0:
        out = img[::-1]
    elif flipCode > 0:
        out = img[:, ::-1]
    else:
        out = img[::-1, ::-1]
    return _copy_into(np.ascontiguousarray(out), dst)


def _copy_into(out: NDArray, dst: Any) -> NDArray:
    if isinstance(dst, np.ndarray) and dst.shape == out.shape and dst.dtype == out.dtype:
        dst[...] = out
        return dst
    return out
