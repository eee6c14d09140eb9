"""Pull resampling: border rules, interpolation kernels and the banded sampler.

Private to :mod:`cvref.geometry`. Every warp computes, for each destination pixel,
a source position (sx, sy) in float64 (x = column, y = row, pixel centres at
integers) and samples the source there; this module does the sampling.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

import numpy as np
from numpy.typing import NDArray

from cvref._core.dtypes import saturate
from cvref._core.errors import ShapeError
from cvref._core.validate import check_array, check_choice, check_real

INTERPOLATIONS = ("nearest", "bilinear", "bicubic", "lanczos4")
BORDERS = ("constant", "replicate", "reflect", "reflect101", "wrap", "transparent")
_BORDER_ALIASES = {"reflect-101": "reflect101", "reflect_101": "reflect101"}

#: Destination pixels per band: float64 temporaries of a band stay in cache.
BAND_PIXELS = 1 << 15
#: NumPy's ufunc buffer (elements) while a warp or resize runs. With the default 8192,
#: an (n, L) band times an (n, 1) column ran about 3x slower than a scalar multiply for
#: rows of L = 1920..4096 values (numpy 2.5), and 1080p warps 5-20% slower. Element-wise
#: results do not depend on it.
BUFSIZE = 1024


@contextmanager
def small_ufunc_buffer() -> Iterator[None]:
    """Run the block with NumPy's ufunc buffer at `BUFSIZE` (a context variable, so
    local to this thread and call), restored afterwards."""
    old = np.setbufsize(BUFSIZE)
    try:
        yield
    finally:
        np.setbufsize(old)


#: Source coordinates are clamped to +-LIMIT before conversion to integers.
LIMIT = float(2**40)


def check_border(border: object) -> str:
    """The canonical border name ('reflect-101' and 'reflect_101' are aliases)."""
    name = _BORDER_ALIASES.get(border, border) if isinstance(border, str) else border
    return check_choice(name, "border", BORDERS)


def border_values(value: object, channels: int, dtype: np.dtype) -> NDArray:
    """`value` (a number or one per channel) as a (channels,) array of `dtype`,
    rounded half to even and saturated for integer dtypes."""
    arr = check_array(value, "border_value", ndim=(0, 1))
    if arr.ndim == 1 and arr.shape[0] != channels:
        raise ShapeError(
            f"border_value must be a number or one value per channel ({channels}), "
            f"got {arr.shape[0]} values"
        )
    vals = np.array([check_real(v, "border_value") for v in np.atleast_1d(arr)], np.float64)
    return saturate(np.broadcast_to(vals, (channels,)), dtype)


def map_index(p: NDArray[np.intp], n: int, border: str) -> NDArray[np.intp]:
    """Map integer tap positions `p` on an axis of length `n` into [0, n - 1].

    ========== ===================================  ===========================
    border     rule                                 example, n = 4, p = -2..5
    ========== ===================================  ===========================
    replicate  clamp to [0, n - 1]                  0 0 | 0 1 2 3 | 3 3
    reflect    period 2n, mirrored with the edge    1 0 | 0 1 2 3 | 3 2
    reflect101 period 2n - 2, edge not repeated     2 1 | 0 1 2 3 | 2 1
    wrap       p mod n                              2 3 | 0 1 2 3 | 0 1
    ========== ===================================  ===========================

    An axis of length 1 maps everything to 0.
    """
    if n == 1:
        return np.zeros_like(p)
    if border == "replicate":
        return np.clip(p, 0, n - 1)
    if border == "wrap":
        return np.mod(p, n)
    period = 2 * n if border == "reflect" else 2 * n - 2
    q = np.mod(p, period)
    return np.where(q >= n, period - 1 - q if border == "reflect" else period - q, q)


def cubic_weights(t: NDArray[np.float64], a: float) -> NDArray[np.float64]:
    """Keys cubic convolution weights of the taps at offsets -1, 0, 1, 2 for fractions `t`.

    k(d) = (a + 2)|d|^3 - (a + 3)|d|^2 + 1 for |d| <= 1, and
    a|d|^3 - 5a|d|^2 + 8a|d| - 4a for 1 < |d| < 2, evaluated at d = 1 + t, t, 1 - t,
    2 - t. At t = 0 the weights are exactly (0, 1, 0, 0).
    """

    def near(d: NDArray) -> NDArray:
        return ((a + 2) * d - (a + 3)) * d * d + 1

    def far(d: NDArray) -> NDArray:
        return ((a * d - 5 * a) * d + 8 * a) * d - 4 * a

    return np.stack([far(1 + t), near(t), near(1 - t), far(2 - t)], axis=-1)


def lanczos4_weights(t: NDArray[np.float64]) -> NDArray[np.float64]:
    """Lanczos (a = 4) weights of the taps at offsets -3..4 for fractions `t`,
    normalised to sum 1; exactly the unit impulse at offset 0 where t == 0.

    L(d) = sinc(d) sinc(d / 4) for |d| < 4 (sinc(x) = sin(pi x) / (pi x)), at
    d = t - offset.
    """
    d = t[..., None] - np.arange(-3, 5, dtype=np.float64)
    w = np.sinc(d) * np.sinc(d / 4)
    w /= w.sum(axis=-1, keepdims=True)
    zero = t == 0
    if np.any(zero):
        w[zero] = (0, 0, 0, 1, 0, 0, 0, 0)
    return w


class Source:
    """A source image prepared for gathering pixels by flat index, channel by channel.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray
        Copied once if not C-contiguous (so that one flat index addresses a pixel).
    border : str
        Canonical border name.
    border_value : object
        Number or per-channel values (constant border).
    """

    def __init__(self, image: NDArray, border: str, border_value: object) -> None:
        img = np.ascontiguousarray(image)
        self.height, self.width = img.shape[:2]
        self.channels = 1 if img.ndim == 2 else img.shape[2]
        self.dtype = img.dtype
        self.flat = img.reshape(-1)
        # one element a pixel for a single channel, (H, W) or (H, W, 1) alike
        self.pixels = self.flat if self.channels == 1 else img.reshape(-1, self.channels)
        self.border = border
        bv = border_values(border_value, self.channels, img.dtype)
        self.fill = bv if img.ndim == 3 else bv[0]  # in the image dtype
        self.fill64 = bv.astype(np.float64)

    def plane(self, index: NDArray[np.intp], offset: int = 0) -> NDArray[np.float64]:
        """Elements ``flat[index + offset]`` as float64 (indices out of range are
        clipped: callers overwrite those values)."""
        values = np.take(self.flat[offset:], index, mode="clip")
        return values if values.dtype == np.float64 else values.astype(np.float64)

    def tap(
        self, iy: NDArray[np.intp], ix: NDArray[np.intp], dst: list[NDArray] | None
    ) -> list[NDArray[np.float64]]:
        """The planes of the pixels at (iy, ix) with the border rule, as float64 (a tap
        outside the image takes the border value, or the destination's value when
        transparent)."""
        h, w, c = self.height, self.width, self.channels
        if self.border in ("constant", "transparent"):
            valid = (ix >= 0) & (ix < w) & (iy >= 0) & (iy < h)
            index = (np.clip(iy, 0, h - 1) * w + np.clip(ix, 0, w - 1)) * c
            planes = [self.plane(index, k) for k in range(c)]
            if not valid.all():
                bad = ~valid
                for k, p in enumerate(planes):
                    p[bad] = self.fill64[k] if dst is None else dst[k][bad]
            return planes
        index = (map_index(iy, h, self.border) * w + map_index(ix, w, self.border)) * c
        return [self.plane(index, k) for k in range(c)]


class Scratch:
    """Band-sized work buffers, allocated once per call and reused band after band
    (writing into fresh memory costs more than the arithmetic)."""

    def __init__(self) -> None:
        self._bufs: dict[object, NDArray] = {}

    def get(self, key: object, n: int, dtype: type = np.float64) -> NDArray:
        """A buffer of at least `n` elements for `key`, its first `n` returned."""
        buf = self._bufs.get(key)
        if buf is None or buf.size < n or buf.dtype != dtype:
            buf = self._bufs[key] = np.empty(n, dtype)
        return buf[:n]


def _split(s: NDArray[np.float64]) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """floor(s) as integers and the fraction s - floor(s) in [0, 1)."""
    f = np.floor(s)
    i = f.astype(np.intp)
    return i, np.subtract(s, f, out=f)


def _flat_index(
    fy: NDArray[np.float64],
    fx: NDArray[np.float64],
    w: int,
    c: int,
    buf: Scratch,
    key: object = "index",
) -> NDArray[np.intp]:
    """``(fy w + fx) c`` of integer-valued float positions as flat indices (exact
    where the pixel is inside the image; callers clip or overwrite the others),
    in the buffer `key` of `buf`."""
    t = np.multiply(fy, w, out=buf.get("index64", fy.size))
    t += fx
    if c > 1:
        t *= c
    index = buf.get(key, fy.size, np.intp)
    np.copyto(index, t, casting="unsafe")
    return index


def nearest(
    src: Source,
    sx: NDArray,
    sy: NDArray,
    target: NDArray,
    transparent: bool,
    buf: Scratch,
) -> None:
    """Round half to even and write the pixels into `target` ((n,) or (n, C), the
    image dtype); outside pixels get the border value, or keep target's value
    when `transparent`."""
    h, w = src.height, src.width
    n = sx.size
    if src.border in ("constant", "transparent"):
        rx = np.rint(sx, out=buf.get("fx", n))
        ry = np.rint(sy, out=buf.get("fy", n))
        if rx.min() >= 0 and rx.max() <= w - 1 and ry.min() >= 0 and ry.max() <= h - 1:
            np.take(src.pixels, _flat_index(ry, rx, w, 1, buf), axis=0, out=target, mode="clip")
            return
        bad = (rx < 0) | (rx > w - 1) | (ry < 0) | (ry > h - 1)
        np.clip(rx, 0, w - 1, out=rx)
        np.clip(ry, 0, h - 1, out=ry)
        keep = target[bad] if transparent else src.fill
        np.take(src.pixels, _flat_index(ry, rx, w, 1, buf), axis=0, out=target, mode="clip")
        target[bad] = keep
        return
    ix = np.rint(sx).astype(np.intp)
    iy = np.rint(sy).astype(np.intp)
    index = map_index(iy, h, src.border) * w + map_index(ix, w, src.border)
    np.take(src.pixels, index, axis=0, out=target)


def _lerp(
    p00: NDArray, p01: NDArray, p10: NDArray, p11: NDArray, fx: NDArray, fy: NDArray
) -> NDArray[np.float64]:
    """``top + fy (bottom - top)`` with ``top = p00 + fx (p01 - p00)`` and
    ``bottom = p10 + fx (p11 - p10)``; p01 and p11 are overwritten."""
    p01 -= p00
    p01 *= fx
    p01 += p00
    p11 -= p10
    p11 *= fx
    p11 += p10
    p11 -= p01
    p11 *= fy
    p11 += p01
    return p11


def bilinear(
    src: Source,
    sx: NDArray,
    sy: NDArray,
    dst: list[NDArray] | None,
    buf: Scratch | None = None,
) -> list[NDArray]:
    """``top = p00 + fx (p01 - p00)``, ``bottom = p10 + fx (p11 - p10)``,
    ``v = top + fy (bottom - top)`` in float64, taps bordered individually.
    Returns one float64 plane per channel (buffers of `buf`, valid until its
    next use)."""
    buf = Scratch() if buf is None else buf
    n = sx.size
    fsx = np.floor(sx, out=buf.get("fsx", n))
    fsy = np.floor(sy, out=buf.get("fsy", n))
    fx = np.subtract(sx, fsx, out=buf.get("fx", n))
    fy = np.subtract(sy, fsy, out=buf.get("fy", n))
    h, w, c = src.height, src.width, src.channels
    if w >= 2 and h >= 2:
        bad = None
        if not (fsx.min() >= 0 and fsx.max() <= w - 2 and fsy.min() >= 0 and fsy.max() <= h - 2):
            if src.border in _EDGE_BORDERS:
                return _bilinear_edges(src, fsx, fsy, fx, fy, dst, buf)
            outside = (fsx < 0) | (fsx > w - 2) | (fsy < 0) | (fsy > h - 2)
            bad = np.flatnonzero(outside)  # their values are computed again below
        i = _flat_index(fsy, fsx, w, c, buf)
        row = w * c
        flat = src.flat
        p00, p01, p10 = buf.get("p00", n), buf.get("p01", n), buf.get("p10", n)
        raw = None if flat.dtype == np.float64 else buf.get("raw", n, flat.dtype)
        planes = []
        for k in range(c):
            p11 = buf.get(("p11", k), n)
            for p, offset in ((p00, k), (p01, k + c), (p10, k + row), (p11, k + row + c)):
                # take into the source dtype (an `out` of another dtype is cast both ways)
                if raw is None:
                    np.take(flat[offset:], i, out=p, mode="clip")
                else:
                    np.copyto(p, np.take(flat[offset:], i, out=raw, mode="clip"))
            planes.append(_lerp(p00, p01, p10, p11, fx, fy))
        if bad is None or bad.size == 0:
            return planes
    else:
        planes = [buf.get(("p11", k), n) for k in range(c)]
        bad = np.arange(n)
    bx, by = fsx[bad].astype(np.intp), fsy[bad].astype(np.intp)
    if src.border in ("constant", "transparent"):
        # Pixels whose four taps are all outside equal the border (destination) value.
        away = (bx < -1) | (bx >= w) | (by < -1) | (by >= h)
        far = bad[away]
        for k, p in enumerate(planes):
            p[far] = src.fill64[k] if dst is None else dst[k][far]
        near = ~away
        bad, bx, by = bad[near], bx[near], by[near]
    d = None if dst is None else [p[bad] for p in dst]
    taps = [src.tap(by + j, bx + i, d) for j in (0, 1) for i in (0, 1)]
    bfx, bfy = fx[bad], fy[bad]
    for k, p in enumerate(planes):
        p[bad] = _lerp(taps[0][k], taps[1][k], taps[2][k], taps[3][k], bfx, bfy)
    return planes


#: Borders whose taps `_bilinear_edges` fills band-wide (the others go pixel by pixel).
_EDGE_BORDERS = ("constant", "transparent", "replicate")


def _bilinear_edges(
    src: Source,
    fsx: NDArray[np.float64],
    fsy: NDArray[np.float64],
    fx: NDArray[np.float64],
    fy: NDArray[np.float64],
    dst: list[NDArray] | None,
    buf: Scratch,
) -> list[NDArray]:
    """`bilinear` for a band that reaches past the image (w, h >= 2), border constant,
    transparent or replicate: the same four taps and blend for every pixel, with the
    border applied to each tap over the whole band instead of to a list of pixels.

    Replicate clamps each tap's column and row into the image. Constant and
    transparent read every tap at a clipped index and then overwrite the taps that
    lie outside with the border value (or the destination's value).
    """
    n = fsx.size
    h, w, c = src.height, src.width, src.channels
    flat = src.flat
    if src.border == "replicate":
        x1 = np.add(fsx, 1, out=buf.get("x1", n))
        y1 = np.add(fsy, 1, out=buf.get("y1", n))
        xs = [np.clip(x, 0, w - 1, out=x) for x in (fsx, x1)]
        ys = [np.clip(y, 0, h - 1, out=y) for y in (fsy, y1)]
        index = [
            _flat_index(y, x, w, c, buf, key=("tap", j, i))
            for j, y in enumerate(ys)
            for i, x in enumerate(xs)
        ]
        masks = None
    else:
        # tap (fsx + i, fsy + j) is outside when its column or its row is
        cols = [(fsx < 0) | (fsx > w - 1), (fsx < -1) | (fsx > w - 2)]
        rows = [(fsy < 0) | (fsy > h - 1), (fsy < -1) | (fsy > h - 2)]
        masks = [r | q for r in rows for q in cols]
        i00 = _flat_index(fsy, fsx, w, c, buf)
        row = w * c
        index = [i00] + [  # clipped by np.take below
            np.add(i00, d, out=buf.get(("tap", d), n, np.intp)) for d in (c, row, row + c)
        ]
    raw = None if flat.dtype == np.float64 else buf.get("raw", n, flat.dtype)
    planes = []
    for k in range(c):
        taps = [buf.get(name, n) for name in ("p00", "p01", "p10")] + [buf.get(("p11", k), n)]
        for t, (p, i) in enumerate(zip(taps, index, strict=True)):
            if raw is None:
                np.take(flat[k:], i, out=p, mode="clip")
            else:
                np.copyto(p, np.take(flat[k:], i, out=raw, mode="clip"))
            if masks is not None:
                np.copyto(p, src.fill64[k] if dst is None else dst[k], where=masks[t])
        planes.append(_lerp(*taps, fx, fy))
    return planes


def separable(
    weights: Callable[[NDArray[np.float64]], NDArray[np.float64]], first: int
) -> Callable[[Source, NDArray, NDArray, list[NDArray] | None], list[NDArray]]:
    """A K-tap separable kernel: ``v = sum_j wy_j sum_i wx_i p(y0 + first + j, x0 + first + i)``."""

    def sample(src: Source, sx: NDArray, sy: NDArray, dst: list[NDArray] | None) -> list[NDArray]:
        x0, fx = _split(sx)
        y0, fy = _split(sy)
        x0 += first
        y0 += first
        wx, wy = weights(fx), weights(fy)
        k = wx.shape[-1]
        h, w, c = src.height, src.width, src.channels
        inside = bool(x0.min() >= 0 and x0.max() + k <= w and y0.min() >= 0 and y0.max() + k <= h)
        base = (y0 * w + x0) * c if inside else None
        acc: list[NDArray] = [np.zeros(sx.size) for _ in range(c)]
        for j in range(k):
            rows: list[NDArray] = [np.zeros(sx.size) for _ in range(c)]
            for i in range(k):
                if base is not None:
                    planes = [src.plane(base, (j * w + i) * c + ch) for ch in range(c)]
                else:
                    planes = src.tap(y0 + j, x0 + i, dst)
                for r, p in zip(rows, planes, strict=True):
                    p *= wx[:, i]
                    r += p
            for a, r in zip(acc, rows, strict=True):
                r *= wy[:, j]
                a += r
        if dst is not None and not inside:
            away = (x0 + k <= 0) | (x0 >= w) | (y0 + k <= 0) | (y0 >= h)
            for a, d in zip(acc, dst, strict=True):
                a[away] = d[away]
        return acc

    return sample


def kernel(interpolation: str, cubic_a: float) -> Callable[..., object]:
    """The sampler of an interpolation name."""
    if interpolation == "nearest":
        return nearest
    if interpolation == "bilinear":
        return bilinear
    if interpolation == "bicubic":
        return separable(lambda t: cubic_weights(t, cubic_a), -1)
    return separable(lanczos4_weights, -3)


def pull(
    src: Source,
    coords: Callable[[int, int, NDArray[np.float64], NDArray[np.float64]], None],
    out: NDArray,
    sampler: Callable[..., object],
    *,
    checked: bool,
) -> NDArray:
    """Fill `out` band by band: ``out[r] = sampler(src, sx, sy)``.

    `coords(r0, r1, sx, sy)` writes the source positions of destination rows
    r0..r1-1 into the (r1 - r0, W_out) float64 arrays `sx` and `sy`. With
    `checked`, non-finite positions (a point mapped to infinity, NaN in a map)
    are allowed: such pixels get the border value (or keep the destination's
    value when transparent) whatever the border mode, and positions are clamped
    to +-2**40 before conversion to integers.
    """
    with small_ufunc_buffer():
        _pull_bands(src, coords, out, sampler, checked)
    return out


def _pull_bands(
    src: Source, coords: Callable[..., None], out: NDArray, sampler: Callable, checked: bool
) -> None:
    rows, cols = out.shape[:2]
    c = src.channels
    step = max(1, BAND_PIXELS // max(1, cols * c))
    transparent = src.border == "transparent"
    info = np.iinfo(out.dtype) if out.dtype.kind in "ui" else None
    bounded = sampler is bilinear  # convex weights: no saturation needed
    flat_out = out.reshape(rows * cols, c)
    buf = Scratch()
    for r0 in range(0, rows, step):
        r1 = min(rows, r0 + step)
        n = (r1 - r0) * cols
        sx, sy = buf.get("sx", n), buf.get("sy", n)
        coords(r0, r1, sx.reshape(r1 - r0, cols), sy.reshape(r1 - r0, cols))
        bad = None
        if checked and not (  # NaN fails these comparisons too
            sx.min() > -LIMIT and sx.max() < LIMIT and sy.min() > -LIMIT and sy.max() < LIMIT
        ):
            finite = np.isfinite(sx) & np.isfinite(sy)
            if not finite.all():
                bad = ~finite
                sx[bad] = -LIMIT
                sy[bad] = -LIMIT
            np.clip(sx, -LIMIT, LIMIT, out=sx)
            np.clip(sy, -LIMIT, LIMIT, out=sy)
        target = flat_out[r0 * cols : r1 * cols]
        if sampler is nearest:
            nearest(src, sx, sy, target if c > 1 else target[:, 0], transparent, buf)
            if bad is not None and not transparent:
                target[bad] = src.fill
            continue
        planes = [target[:, k].astype(np.float64) for k in range(c)] if transparent else None
        if sampler is bilinear:
            values = bilinear(src, sx, sy, planes, buf)
        else:
            values = sampler(src, sx, sy, planes)
        for k, v in enumerate(values):
            if bad is not None:
                v[bad] = planes[k][bad] if planes is not None else src.fill64[k]
            if info is None:
                target[:, k] = v
            elif bounded:
                np.rint(v, out=target[:, k], casting="unsafe")
            else:
                np.rint(v, out=v)
                np.clip(v, info.min, info.max, out=v)
                target[:, k] = v
