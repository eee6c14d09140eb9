"""``cv2.resize``: OpenCV 5.1's resampling tables and arithmetic, bit for bit.

Every interpolation is separable: a horizontal pass over the source rows it needs,
then a vertical pass, each a weighted sum over a few taps given by a table (source
index, weight) per destination column and per destination row.

- Sizes: a non-empty `dsize` ``(width, height)`` gives ``inv_scale = dsize / src``;
  otherwise ``dsize = (rne(W fx), rne(H fy))`` and ``inv_scale = (fx, fy)`` itself,
  so the two forms sample differently for the same output size. ``dsize`` equal to
  the source size is a copy, whatever the interpolation.
- Coordinates (LINEAR, CUBIC, LANCZOS4): ``f = f32((d + 0.5) / inv_scale - 0.5)``
  (double, stored as float32), tap ``s = floor(f)``, fraction ``f - s``. LINEAR
  clamps the horizontal taps (``s < 0``: ``s = 0``, fraction 0; ``s >= W - 1``:
  ``s = W - 1``, fraction 0); the vertical fractions are not clamped, the rows are
  (edge rows repeat). CUBIC and LANCZOS4 clamp the tap indices only.
- NEAREST: ``min(floor(d / inv_scale), W - 1)``; NEAREST_EXACT (5.1, as Pillow):
  ``f`` starts at ``step / 2`` with ``step = 1 / inv_scale`` and adds ``step`` per
  destination index, index ``min(floor(f), W - 1)``.
- uint8 LINEAR (and AREA upscaling): 11-bit weights ``rne(w 2048)``, integer row
  sums, and ``((b0 (D0 >> 4)) >> 16) + ((b1 (D1 >> 4)) >> 16) + 2) >> 2``. An exact
  2x downscale becomes INTER_AREA.
- uint8 CUBIC: Keys weights with ``A = -0.75`` in float32, ``rne(w 2048)``; the
  vertical pass is float32 (weights ``b 2**-22``, products and sums rounded one by
  one from the last tap down) for whole groups of 8 values of a row and the integer
  ``(sum + 2**21) >> 22`` for the last ``W C mod 8`` values. LANCZOS4: normalised
  Lanczos-4 weights, the integer formula everywhere.
- LINEAR_EXACT: uint8 8-bit weights, 8.8 then 16.16 fixed point; uint16 16-bit
  weights, 16.16 then 32.32; rounded half up. Floats fall back to LINEAR.
- AREA: integer factors average whole cells (2x2 and 1, 3 or 4 channels: ``(sum +
  2) >> 2``; otherwise ``rne(sum * f32(1 / area))``), other downscales weight the
  box overlaps (float32), and upscaling is LINEAR with OpenCV's area coordinates.
  Float 2x2 cells sum ``(p00 + p01) + (p10 + p11)`` for float32 with 1 or 4
  channels (one channel: groups of 4 whole cells, the rest in row order), in row
  order elsewhere; cells cut by the source edge divide the sum by the pixel count
  in float32.
- float32 and uint16: float32 weights and sums (no fused multiply-add), integer
  outputs rounded half to even and saturated. The CUBIC / LANCZOS4 vertical sums run
  from the last tap down over the first ``L - L % n`` values of a row (``L = W C``;
  float32: n = 4; uint16 CUBIC: n = 8), from the first tap up elsewhere and for
  uint16 LANCZOS4. Lanczos distances are float32 (``f32(a + 3) - k``), which differs
  from the double ones for sources ``f < 2``.
- float64: the same float32 tables (coordinates, weights), widened to double; the
  row buffer, the sums and the output are double, every vertical sum from the first
  tap up. The exceptions are float32 too: integer-factor AREA multiplies by
  ``f32(1 / area)`` and its edge cells round the sum to float32 before dividing.
- NaN and infinities: every tap is multiplied by its weight, zero weights too (an
  infinity there gives NaN: vertical LINEAR taps, the left edge's and exact-integer
  positions' second horizontal LINEAR tap, CUBIC and LANCZOS4 taps), as in OpenCV,
  except where OpenCV reads fewer taps: LINEAR (and AREA upscaling) columns clamped at
  the right edge read one, the padding taps of a non-integer AREA shrink and the pixels
  outside the source of integer-factor AREA edge cells add nothing.

With IPP on (OpenCV's default, ``ipp=True``) OpenCV hands 8U CUBIC, 16U/32F LINEAR
and CUBIC and 64F LINEAR (and LINEAR_EXACT, which falls back to it) to Intel IPP,
whose arithmetic is not public; this module computes OpenCV's own kernels there,
which is what ``cv2.ipp.setUseIPP(False)`` gives, and the conformance entries
``resize/cv2-ipp-*`` measure the difference (64F LINEAR: max 1.8e-6 on [0, 1] data).
LANCZOS4 gives the native results with IPP on too (measured for 8U, 16U, 32F and
64F), and so do 64F CUBIC and 16U LINEAR_EXACT. IPP's bilinear ``x0 + a (x1 - x0)``
also spreads NaN differently: an infinity beside a finite value gives NaN there.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.validate import check_real
from cvref.compat._opencv_mat import check_mat

__all__ = ["resize"]  # the INTER_* codes are exported with the warps (_opencv_geometry)

#: resize-only interpolation codes (the shared INTER_* codes come with the warps)
INTER_LINEAR_EXACT = 5
INTER_NEAREST_EXACT = 6
_NEAREST, _LINEAR, _CUBIC, _AREA, _LANCZOS4 = 0, 1, 2, 3, 4
_NAMES = {
    0: "INTER_NEAREST",
    1: "INTER_LINEAR",
    2: "INTER_CUBIC",
    3: "INTER_AREA",
    4: "INTER_LANCZOS4",
    5: "INTER_LINEAR_EXACT",
    6: "INTER_NEAREST_EXACT",
}
_DTYPES = (np.uint8, np.uint16, np.float32, np.float64)
_F32 = np.float32
_DBL_EPSILON = float(np.finfo(np.float64).eps)
#: destination elements per band of the vertical pass
_BAND = 1 << 16
_CUBIC_A = _F32(-0.75)


def _sizes(
    shape: tuple[int, ...], dsize: Any, fx: float, fy: float
) -> tuple[int, int, float, float]:
    """(dst width, dst height, inv_scale_x, inv_scale_y) as OpenCV derives them."""
    sh, sw = shape[:2]
    if dsize is not None:
        try:
            dw, dh = (int(v) for v in dsize)
        except (TypeError, ValueError):
            raise TypeError(f"dsize must be None or (width, height), got {dsize!r}") from None
        if dw < 0 or dh < 0:
            raise ValueError(f"dsize must not be negative, got {dsize!r}")
        if dw > 0 and dh > 0:
            return dw, dh, dw / sw, dh / sh
        if dw or dh:
            raise ValueError(f"dsize must be (0, 0) or positive in both sides, got {dsize!r}")
    fx = check_real(fx, "fx")
    fy = check_real(fy, "fy")
    if not (fx > 0 and fy > 0):
        raise ValueError(
            f"with an empty dsize, fx and fy must be > 0, got fx={fx}, fy={fy}; "
            "pass dsize=(width, height) or both scale factors"
        )
    dw, dh = round(sw * fx), round(sh * fy)  # Python's round: half to even, as cvRound
    if dw <= 0 or dh <= 0:
        raise ValueError(f"fx={fx}, fy={fy} give an empty output for a {sw}x{sh} src ({dw}x{dh})")
    return dw, dh, fx, fy


def _coords(n: int, scale: float) -> tuple[NDArray[np.int64], NDArray[np.float32]]:
    """Tap ``floor(f)`` and fraction of ``f = f32((d + 0.5) scale - 0.5)``."""
    f = ((np.arange(n) + 0.5) * scale - 0.5).astype(_F32)
    s = np.floor(f)
    return s.astype(np.int64), (f - s).astype(_F32)


def _linear_axis(
    n: int, size: int, scale: float, inv_scale: float, *, area: bool, clamp: bool
) -> tuple[NDArray[np.int64], NDArray[np.float32]]:
    """Two taps and their fractions of the LINEAR (or AREA upscaling) table."""
    if area:
        d = np.arange(n)
        s = np.floor(d * scale).astype(np.int64)
        a = ((d + 1) - (s + 1) * inv_scale).astype(_F32)
        a = np.where(a <= 0, _F32(0), (a - np.floor(a)).astype(_F32)).astype(_F32)
    else:
        s, a = _coords(n, scale)
    if clamp:
        a = a.copy()
        low = s < 0
        a[low], s = 0, np.where(low, 0, s)
        high = s >= size - 1
        a[high], s = 0, np.where(high, size - 1, s)
    taps = np.stack([s, s + 1], axis=1)
    return np.clip(taps, 0, size - 1), a


def _cubic_weights(a: NDArray[np.float32]) -> NDArray[np.float32]:
    """Keys cubic convolution weights, A = -0.75, in OpenCV's float32 order."""
    A = _CUBIC_A
    one = _F32(1)
    x = a.astype(_F32)
    x1 = (x + one).astype(_F32)
    c0 = ((A * x1 - _F32(5) * A) * x1 + _F32(8) * A) * x1 - _F32(4) * A
    c1 = ((A + _F32(2)) * x - (A + _F32(3))) * x * x + one
    y = (one - x).astype(_F32)
    c2 = ((A + _F32(2)) * y - (A + _F32(3))) * y * y + one
    c3 = one - c0 - c1 - c2
    return np.stack([c0, c1, c2, c3], axis=1).astype(_F32)


_S45 = math.sqrt(0.5)
#: sin(y0 + k pi/4) = cos-part * sin(y0) + sin-part * cos(y0), for y0 = -(x + 3) pi / 4
_LANCZOS_PHASES = np.array(
    [(1, 0), (-_S45, -_S45), (0, 1), (_S45, -_S45), (-1, 0), (_S45, _S45), (0, -1), (-_S45, _S45)]
)


def _lanczos4_weights(a: NDArray[np.float32]) -> NDArray[np.float32]:
    """Lanczos-4 weights of taps -3..+4 for fractions `a`, in OpenCV's order:
    float32 values of ``sin(pi d) sin(pi d / 4) / (pi d / 4)**2`` from a phase table,
    a float32 running sum, and a multiplication by its float32 reciprocal.

    The distances are float32: ``r = f32(a + 3)`` and ``d = r - k`` (OpenCV adds the
    int 3 to the float fraction before going to double). ``r`` rounds only when `a`
    is finer than ``2**-22``, i.e. for sources ``f < 2`` (taps ``s <= 1``); elsewhere
    it equals the double sum."""
    r = (a.astype(_F32) + _F32(3)).astype(_F32)[:, None]
    y0 = -r.astype(np.float64) * (math.pi / 4)
    d = (r - np.arange(8, dtype=_F32)[None, :]).astype(_F32).astype(np.float64)
    y = -d * (math.pi / 4)
    num = _LANCZOS_PHASES[:, 0] * np.sin(y0) + _LANCZOS_PHASES[:, 1] * np.cos(y0)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = (num / (y * y)).astype(_F32)
    c = np.where(np.abs(d) < 1e-6, _F32(1e30), c).astype(_F32)
    total = c[:, 0]
    for k in range(1, 8):
        total = (total + c[:, k]).astype(_F32)
    return (c * (_F32(1) / total)[:, None]).astype(_F32)


def _kernel_axis(
    n: int, size: int, scale: float, kind: int
) -> tuple[NDArray[np.int64], NDArray[np.float32]]:
    s, a = _coords(n, scale)
    if kind == _CUBIC:
        offsets, w = np.arange(-1, 3), _cubic_weights(a)
    else:
        offsets, w = np.arange(-3, 5), _lanczos4_weights(a)
    return np.clip(s[:, None] + offsets[None, :], 0, size - 1), w


def _area_axis(n: int, size: int, scale: float) -> tuple[NDArray[np.int64], NDArray[np.float32]]:
    """Box-overlap taps and float32 weights for a non-integer downscale."""
    rows: list[list[tuple[int, float]]] = []
    for d in range(n):
        fs1 = d * scale
        fs2 = fs1 + scale
        cell = min(scale, size - fs1)
        s1 = math.ceil(fs1)
        s2 = min(math.floor(fs2), size - 1)
        s1 = min(s1, s2)
        taps: list[tuple[int, float]] = []
        if s1 - fs1 > 1e-3:
            taps.append((s1 - 1, (s1 - fs1) / cell))
        taps.extend((s, 1.0 / cell) for s in range(s1, s2))
        if fs2 - s2 > 1e-3:
            taps.append((s2, min(min(fs2 - s2, 1.0), cell) / cell))
        rows.append(taps)
    k = max(len(t) for t in rows)
    idx = np.zeros((n, k), np.int64)
    w = np.zeros((n, k), _F32)
    for d, taps in enumerate(rows):
        for j, (s, v) in enumerate(taps):
            idx[d, j], w[d, j] = s, v
        idx[d, len(taps) :] = taps[-1][0]
    return idx, w


def _area_cells(n: int, size: int, factor: int) -> tuple[NDArray[np.int64], NDArray[np.bool_]]:
    """Taps of integer-factor cells and which of them lie inside the source."""
    idx = np.arange(n)[:, None] * factor + np.arange(factor)[None, :]
    return np.minimum(idx, size - 1), idx < size


def _work(dtype: np.dtype, *, integer: bool) -> type:
    """Row-buffer type: integer for the fixed-point kernels (uint16's 16.16 needs int64),
    float64 for float64, float32 otherwise."""
    if integer:
        return np.int64 if dtype == np.uint16 else np.int32
    return np.float64 if dtype == np.float64 else _F32


def _horizontal(
    rows: NDArray, idx: NDArray, w: NDArray, integer: bool, live: NDArray | None = None
) -> NDArray:
    """Sum over taps of ``rows[:, idx[:, k]] * w[:, k]``, tap by tap; taps where the
    boolean `live` (same shape as `idx`) is False add nothing, not even inf * 0."""
    acc: NDArray | None = None
    for k in range(idx.shape[1]):
        wk = w[:, k].reshape(1, -1, *([1] * (rows.ndim - 2)))
        term = rows[:, idx[:, k]].astype(_work(rows.dtype, integer=integer)) * wk
        if acc is None:
            acc = term
        elif live is not None:
            np.add(acc, term, out=acc, where=live[:, k].reshape(wk.shape))
        else:
            acc = acc + term
    assert acc is not None
    return acc


def _separable(
    img: NDArray,
    xtab: tuple[NDArray, NDArray],
    ytab: tuple[NDArray, NDArray],
    vertical: Any,
    out_dtype: np.dtype,
    *,
    integer: bool,
    live: NDArray | None = None,
) -> NDArray:
    """Horizontal pass on the source rows a band needs, then `vertical` per band
    (`live`: the horizontal taps that count, see `_horizontal`)."""
    xidx, xw = xtab
    yidx, yw = ytab
    dh, dw = yidx.shape[0], xidx.shape[0]
    out = np.empty((dh, dw, *img.shape[2:]), out_dtype)
    per_row = dw * (img.shape[2] if img.ndim == 3 else 1)
    step = max(1, _BAND // per_row)
    for r0 in range(0, dh, step):
        yi = yidx[r0 : r0 + step]
        lo, hi = int(yi.min()), int(yi.max()) + 1
        src = img[lo:hi]
        h = _horizontal(src, xidx, xw, integer, live)
        taps = [h[yi[:, k] - lo] for k in range(yi.shape[1])]
        out[r0 : r0 + step] = vertical(taps, yw[r0 : r0 + step], r0)
    return out


def _column(w: NDArray, ndim: int) -> NDArray:
    return w.reshape(-1, *([1] * (ndim - 1)))


def _finish_float(acc: NDArray, dtype: np.dtype) -> NDArray:
    if dtype.kind == "f":
        return acc.astype(dtype)
    info = np.iinfo(dtype)
    return np.clip(np.rint(acc), info.min, info.max).astype(dtype)


def _float_vertical(dtype: np.dtype, *, reversed_lanes: int = 0, padded: bool = False) -> Any:
    """Vertical pass in float32, tap by tap; with `reversed_lanes` = n > 0 the first
    ``L - L % n`` values of each row (L = W C) sum from the last tap down, as OpenCV's
    n-lane loop does, the rest from the first tap up (float32 CUBIC and LANCZOS4:
    n = 4; uint16 CUBIC: n = 8; uint16 LANCZOS4 sums from the first tap up)."""

    def vertical(taps: list[NDArray], w: NDArray, _r0: int) -> NDArray:
        acc = taps[0] * _column(w[:, 0], taps[0].ndim)
        for k in range(1, len(taps)):
            wk = _column(w[:, k], taps[k].ndim)
            if padded:  # zero-weight taps are padding: they add nothing, not even inf * 0
                np.add(acc, taps[k] * wk, out=acc, where=wk != 0)
            else:
                acc = acc + taps[k] * wk
        if reversed_lanes:
            shape = acc.shape
            flat = acc.reshape(len(w), -1)
            vec = flat.shape[1] - flat.shape[1] % reversed_lanes
            n = len(taps)
            rev = taps[n - 1].reshape(len(w), -1)[:, :vec] * w[:, n - 1 : n]
            for k in range(n - 2, -1, -1):
                rev = rev + taps[k].reshape(len(w), -1)[:, :vec] * w[:, k : k + 1]
            flat[:, :vec] = rev
            acc = flat.reshape(shape)
        return _finish_float(acc, dtype)

    return vertical


def _u8_weights(w: NDArray[np.float32]) -> NDArray[np.int32]:
    return np.rint(w * _F32(2048)).astype(np.int32)


def _linear_u8(img: NDArray, xtab: tuple, ytab: tuple) -> NDArray:
    def vertical(taps: list[NDArray], w: NDArray, _r0: int) -> NDArray:
        d0, d1 = taps
        b0 = _column(w[:, 0], d0.ndim)
        b1 = _column(w[:, 1], d1.ndim)
        v = ((b0 * (d0 >> 4)) >> 16) + ((b1 * (d1 >> 4)) >> 16) + 2
        return np.clip(v >> 2, 0, 255).astype(np.uint8)

    return _separable(img, xtab, ytab, vertical, np.dtype(np.uint8), integer=True)


def _cubic_u8(img: NDArray, xtab: tuple, ytab: tuple, kind: int) -> NDArray:
    channels = img.shape[2] if img.ndim == 3 else 1
    row = xtab[0].shape[0] * channels
    vec = row - row % 8 if kind == _CUBIC else 0

    def vertical(taps: list[NDArray], w: NDArray, _r0: int) -> NDArray:
        n = len(taps)
        wi = w.astype(np.int64)
        acc = sum(taps[k].astype(np.int64) * _column(wi[:, k], taps[k].ndim) for k in range(n))
        exact = (acc + (1 << 21)) >> 22
        out = np.clip(exact, 0, 255).reshape(len(w), row)
        if vec:
            bf = (w.astype(_F32) * _F32(2.0**-22)).astype(_F32)
            f = None
            for k in range(n - 1, -1, -1):
                term = taps[k].reshape(len(w), row)[:, :vec].astype(_F32) * bf[:, k : k + 1]
                f = term if f is None else (f + term).astype(_F32)
            assert f is not None
            out[:, :vec] = np.clip(np.rint(f), 0, 255)
        return out.astype(np.uint8).reshape(taps[0].shape)

    xidx, xw = xtab
    yidx, yw = ytab
    return _separable(
        img,
        (xidx, _u8_weights(xw)),
        (yidx, _u8_weights(yw)),
        vertical,
        np.dtype(np.uint8),
        integer=True,
    )


def _linear_exact_axis(
    n: int, size: int, scale: float, *, clamp: bool, one: int = 256
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Two taps and the fixed-point weights ``(one - c1, c1)``, ``c1 = rne(frac one)``."""
    f = (np.arange(n) + 0.5) * scale - 0.5
    s = np.floor(f).astype(np.int64)
    c1 = np.rint((f - s) * one).astype(np.int64)
    s = np.where(c1 == one, s + 1, s)
    c1 = np.where(c1 == one, 0, c1)
    low, high = s < 0, s >= size - 1
    if clamp:
        c1 = np.where(low | high, 0, c1)
        s = np.where(low, 0, np.where(high, size - 1, s))
    else:
        c1 = np.where(low, 0, np.where(high, 0, c1))
        s = np.where(low, 0, np.where(high, size - 1, s))
    taps = np.clip(np.stack([s, s + 1], axis=1), 0, size - 1)
    return taps, np.stack([one - c1, c1], axis=1)


def _linear_exact(img: NDArray, dw: int, dh: int, sx: float, sy: float) -> NDArray:
    sh, sw = img.shape[:2]
    bits = 8 * img.dtype.itemsize  # uint8: 8.8 then 16.16; uint16: 16.16 then 32.32
    xtab = _linear_exact_axis(dw, sw, sx, clamp=True, one=1 << bits)
    ytab = _linear_exact_axis(dh, sh, sy, clamp=True, one=1 << bits)
    top = np.iinfo(img.dtype).max

    def vertical(taps: list[NDArray], w: NDArray, _r0: int) -> NDArray:
        # the uint8 row buffer is a saturated uint16
        d0, d1 = (np.minimum(t, 65535) if bits == 8 else t for t in taps)
        v = d0 * _column(w[:, 0], d0.ndim) + d1 * _column(w[:, 1], d1.ndim)
        return np.clip((v + (1 << (2 * bits - 1))) >> (2 * bits), 0, top).astype(img.dtype)

    return _separable(img, xtab, ytab, vertical, img.dtype, integer=True)


def _area_fast(img: NDArray, dw: int, dh: int, kx: int, ky: int) -> NDArray:
    """Integer factors: each cell summed pixel by pixel in row-major order."""
    sh, sw = img.shape[:2]
    xidx, xin = _area_cells(dw, sw, kx)
    yidx, yin = _area_cells(dh, sh, ky)
    channels = img.shape[2] if img.ndim == 3 else 1
    count = np.sum(yin, axis=1)[:, None] * np.sum(xin, axis=1)[None, :]
    if img.ndim == 3:
        count = count[..., None]
    integer = img.dtype.kind != "f"
    half_up = kx == 2 and ky == 2 and channels in (1, 3, 4)
    work = np.int64 if integer else _work(img.dtype, integer=False)
    inv_area = _F32(1.0 / (kx * ky))
    out = np.empty((dh, dw, *img.shape[2:]), img.dtype)
    step = max(1, _BAND // (dw * channels))
    for r0 in range(0, dh, step):
        rows = slice(r0, r0 + step)
        terms, inside = [], []
        for i in range(ky):
            band = img[yidx[rows, i]]
            yok = _column(yin[rows, i], band.ndim)
            for j in range(kx):
                ok = yok & _column(xin[:, j], band.ndim - 1)[None]
                terms.append(band[:, xidx[:, j]].astype(work) * ok.astype(work))
                inside.append(ok)
        if integer:
            acc = sum(terms[1:], terms[0])
        elif img.dtype == np.float32 and kx == ky == 2 and channels in (1, 4):
            # float32 2x2 SIMD: (p00 + p01) + (p10 + p11)
            acc = (terms[0] + terms[1]) + (terms[2] + terms[3])
            vec = sw // 2 - sw // 2 % 4  # one channel: groups of 4 whole cells, then scalar
            if channels == 1 and vec < dw:
                tail = ((terms[0] + terms[1]) + terms[2]) + terms[3]
                acc[:, vec:] = tail[:, vec:]
        else:  # OpenCV's loop unrolled by 4: acc += ((t0 + t1) + t2) + t3, then one by one
            acc = np.zeros_like(terms[0])
            k = 0
            while k + 4 <= len(terms):
                acc = acc + (((terms[k] + terms[k + 1]) + terms[k + 2]) + terms[k + 3])
                k += 4
            for t in terms[k:]:
                acc = acc + t
        n = count[rows]
        full = n == kx * ky
        if integer:
            v = (acc + 2) >> 2 if half_up and integer else np.rint(acc.astype(_F32) * inv_area)
            v = np.where(full, v, np.rint(acc / n))
            info = np.iinfo(img.dtype)
            out[rows] = np.clip(v, info.min, info.max)
        else:
            v = (acc * inv_area).astype(img.dtype)
            if not np.all(full):  # edge cells: a plain running sum over the pixels there
                # (those outside add nothing, not even inf * 0), divided in float32
                run = terms[0]  # (float64: the sum rounded to float32)
                for t, ok in zip(terms[1:], inside[1:], strict=True):
                    run = np.where(ok, run + t, run)
                v = np.where(full, v, run.astype(_F32) / n.astype(_F32))
            out[rows] = v
    return out


def _check_interpolation(interpolation: Any) -> int:
    if isinstance(interpolation, bool) or not isinstance(interpolation, (int, np.integer)):
        raise TypeError(f"interpolation must be an INTER_* code, got {interpolation!r}")
    code = int(interpolation)
    if code not in _NAMES:
        raise ValueError(
            f"interpolation must be one of {', '.join(f'{v} ({k})' for k, v in _NAMES.items())}, "
            f"got {code}"
        )
    return code


def resize(
    src: ArrayLike,
    dsize: tuple[int, int] | None,
    dst: NDArray | None = None,
    fx: float = 0,
    fy: float = 0,
    interpolation: int = _LINEAR,
    *,
    ipp: bool = True,
) -> NDArray:
    """``cv2.resize``: resample `src` to `dsize`, or by the factors `fx`, `fy`.

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    dsize : (width, height) or None
        Output size; None or (0, 0) to derive it from `fx` and `fy`.
    dst : ndarray, optional
        Filled when it has the output's shape and dtype.
    fx, fy : float, optional
        Scale factors, used when `dsize` is empty: the output is
        ``(rne(W fx), rne(H fy))`` and the sampling step ``1 / fx`` (not W / width).
    interpolation : int, optional
        INTER_NEAREST (0), INTER_LINEAR (1, default), INTER_CUBIC (2), INTER_AREA (3),
        INTER_LANCZOS4 (4), INTER_LINEAR_EXACT (5) or INTER_NEAREST_EXACT (6).
    ipp : bool, optional
        Whether the emulated OpenCV has IPP on (its default). Not an OpenCV argument;
        both settings compute OpenCV's own kernels (see the module notes), so the
        results equal ``cv2.ipp.setUseIPP(False)`` and differ from IPP's on the cases
        IPP takes (8U CUBIC, 16U/32F LINEAR and CUBIC, 64F LINEAR).

    Returns
    -------
    (height, width) or (height, width, C) ndarray, dtype of `src`

    Raises
    ------
    ValueError
        If the output would be empty, `fx`/`fy` are not positive with an empty
        `dsize`, `interpolation` is unknown, or INTER_AREA downscales a source of more
        than 4 channels by a non-integer factor (OpenCV has no kernel for it).
    TypeError
        If `src` is not uint8, uint16, float32 or float64 (INTER_LINEAR_EXACT on
        float32 or float64 falls back to INTER_LINEAR, as in OpenCV).

    Notes
    -----
    Pixel-area convention: destination index d samples ``(d + 0.5) / inv_scale - 0.5``
    (LINEAR, CUBIC, LANCZOS4), unlike the warps' pixel-centre convention.
    INTER_NEAREST is ``floor(d / inv_scale)``, with no half-pixel shift.

    Examples
    --------
    >>> img = np.array([[0, 100, 200, 250]], np.uint8)
    >>> resize(img, (2, 1)).tolist()
    [[50, 225]]
    >>> resize(img, (8, 1), interpolation=0).tolist()
    [[0, 0, 100, 100, 200, 200, 250, 250]]
    """
    del ipp  # OpenCV's own kernels either way
    img = check_mat(src, "src", dtypes=_DTYPES)
    code = _check_interpolation(interpolation)
    sh, sw = img.shape[:2]
    dw, dh, isx, isy = _sizes(img.shape, dsize, fx, fy)
    with np.errstate(invalid="ignore", over="ignore"):  # inf and NaN pixels pass through
        out = img.copy() if (dw, dh) == (sw, sh) else _resize(img, code, dw, dh, isx, isy)
    if isinstance(dst, np.ndarray) and dst.shape == out.shape and dst.dtype == out.dtype:
        dst[...] = out
        return dst
    return out


def _resize(img: NDArray, code: int, dw: int, dh: int, isx: float, isy: float) -> NDArray:
    sh, sw = img.shape[:2]
    sx, sy = 1.0 / isx, 1.0 / isy
    kx, ky = round(sx), round(sy)
    area_fast = abs(sx - kx) < _DBL_EPSILON and abs(sy - ky) < _DBL_EPSILON
    channels = img.shape[2] if img.ndim == 3 else 1
    if code == _NEAREST:
        xi = np.minimum(np.floor(np.arange(dw) * sx).astype(np.int64), sw - 1)
        yi = np.minimum(np.floor(np.arange(dh) * sy).astype(np.int64), sh - 1)
        return np.ascontiguousarray(img[yi[:, None], xi[None, :]])
    if code == INTER_NEAREST_EXACT:
        ex, ey = sw / dw, sh / dh  # src / dst even for the fx, fy form
        xi = np.minimum(np.floor(np.cumsum(np.r_[ex / 2, np.full(dw - 1, ex)])), sw - 1)
        yi = np.minimum(np.floor(np.cumsum(np.r_[ey / 2, np.full(dh - 1, ey)])), sh - 1)
        return np.ascontiguousarray(img[yi.astype(np.int64)[:, None], xi.astype(np.int64)])
    if code == INTER_LINEAR_EXACT and img.dtype.kind == "f":
        code = _LINEAR
    exact_half = area_fast and kx == 2 and ky == 2
    if exact_half and (code == _LINEAR or (code == INTER_LINEAR_EXACT and channels != 2)):
        code = _AREA
    if code == INTER_LINEAR_EXACT:
        return _linear_exact(img, dw, dh, sx, sy)
    if code == _AREA and sx >= 1 and sy >= 1:
        if area_fast:
            return _area_fast(img, dw, dh, kx, ky)
        if channels > 4:
            raise ValueError(
                f"INTER_AREA downscaling by a non-integer factor takes at most 4 channels, as in "
                f"OpenCV; got {channels}: split the channels or use an integer factor"
            )
        xtab, ytab = _area_axis(dw, sw, sx), _area_axis(dh, sh, sy)
        vertical = _float_vertical(img.dtype, padded=True)
        return _separable(img, xtab, ytab, vertical, img.dtype, integer=False, live=xtab[1] != 0)
    if code in (_LINEAR, _AREA):
        area = code == _AREA
        xidx, xa = _linear_axis(dw, sw, sx, isx, area=area, clamp=True)
        yidx, ya = _linear_axis(dh, sh, sy, isy, area=area, clamp=False)
        xw = np.stack([(_F32(1) - xa).astype(_F32), xa], axis=1)
        yw = np.stack([(_F32(1) - ya).astype(_F32), ya], axis=1)
        if img.dtype == np.uint8:
            return _linear_u8(img, (xidx, _u8_weights(xw)), (yidx, _u8_weights(yw)))
        # columns clamped at the right edge read one tap: the other adds nothing, not even inf * 0
        live = np.stack([np.ones(dw, bool), xidx[:, 0] < sw - 1], axis=1)
        vertical = _float_vertical(img.dtype)
        return _separable(
            img, (xidx, xw), (yidx, yw), vertical, img.dtype, integer=False, live=live
        )
    xtab = _kernel_axis(dw, sw, sx, code)
    ytab = _kernel_axis(dh, sh, sy, code)
    if img.dtype == np.uint8:
        return _cubic_u8(img, xtab, ytab, code)
    # reversed lanes: float32 4; uint16 CUBIC 8; uint16 LANCZOS4 and float64 none (first tap up)
    lanes = {np.float32: 4, np.uint16: 8 if code == _CUBIC else 0}.get(img.dtype.type, 0)
    vertical = _float_vertical(img.dtype, reversed_lanes=lanes)
    return _separable(img, xtab, ytab, vertical, img.dtype, integer=False)
