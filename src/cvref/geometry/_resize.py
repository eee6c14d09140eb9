"""resize: separable resampling with the pixel-area (half-pixel) convention."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import ShapeError
from cvref._core.validate import (
    check_array,
    check_choice,
    check_image,
    check_image_shape,
    check_real,
)
from cvref.geometry import _sampling as sm

__all__ = ["RESIZE_METHODS", "resize"]

RESIZE_METHODS = ("nearest", "nearest-exact", "bilinear", "area", "bicubic", "lanczos4")
#: Longest side a `scale` may produce (OpenCV's int sizes).
_MAX_SIDE = 2**31 - 1


def _axis(
    n_src: int, n_dst: int, scale: float, method: str, a: float
) -> tuple[NDArray[np.intp], NDArray[np.float64] | None]:
    """Source taps (n_dst, K) and their weights (n_dst, K) along one axis.

    `scale` is source pixels per destination pixel; taps are clamped into the
    source (replicate border).
    """
    d = np.arange(n_dst, dtype=np.float64)
    if method in ("nearest", "nearest-exact"):
        pos = d * scale if method == "nearest" else (d + 0.5) * scale
        return np.minimum(np.floor(pos), n_src - 1).astype(np.intp)[:, None], None
    if method == "area":
        lo, hi = d * scale, (d + 1) * scale
        first = np.floor(lo)
        k = math.ceil(scale) + 1
        j = first[:, None] + np.arange(k)
        overlap = np.minimum(j + 1, hi[:, None]) - np.maximum(j, lo[:, None])
        overlap = np.where((j < n_src) & (overlap > 0), overlap, 0.0)
        w = overlap / overlap.sum(axis=1, keepdims=True)
        return np.minimum(j, n_src - 1).astype(np.intp), w
    f = (d + 0.5) * scale - 0.5
    f0 = np.floor(f)
    t = f - f0
    if method == "bilinear":
        w, first = np.stack([1 - t, t], axis=1), 0
    elif method == "bicubic":
        w, first = sm.cubic_weights(t, a), -1
    else:
        w, first = sm.lanczos4_weights(t), -3
    j = f0[:, None] + first + np.arange(w.shape[1])
    return np.clip(j, 0, n_src - 1).astype(np.intp), w


def _size_and_scale(
    shape: tuple[int, int], output_shape: object, scale: object
) -> tuple[tuple[int, int], tuple[float, float]]:
    rows, cols = shape
    if (output_shape is None) == (scale is None):
        raise ValueError("give exactly one of output_shape and scale")
    if output_shape is not None:
        r, c = check_image_shape(output_shape, "output_shape")
        return (r, c), (rows / r, cols / c)
    arr = check_array(scale, "scale", ndim=(0, 1))
    if arr.ndim == 1 and arr.shape != (2,):
        raise ShapeError(f"scale must be a number or (fy, fx), got shape {arr.shape}")
    fy, fx = (check_real(v, "scale", positive=True) for v in np.broadcast_to(arr, (2,)))
    r, c = max(1, round(rows * fy)), max(1, round(cols * fx))
    if max(r, c) > _MAX_SIDE:
        raise ValueError(
            f"scale {scale!r} gives a {r} x {c} result; a side may be at most {_MAX_SIDE}"
        )
    return (r, c), (1 / fy, 1 / fx)


def resize(
    image: ArrayLike,
    output_shape: tuple[int, int] | None = None,
    *,
    scale: float | tuple[float, float] | None = None,
    interpolation: str = "bilinear",
    cubic_a: float = -0.75,
) -> NDArray:
    """Resample an image to a new size (pixel-area convention, edges replicated).

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Source image; any number of channels.
    output_shape : (rows, cols), optional
        Size of the result. Give this or `scale`.
    scale : float or (fy, fx), optional
        Factors: the result has ``round(H fy)`` x ``round(W fx)`` pixels (half to
        even, at least 1) and is sampled with exactly 1 / fy, 1 / fx source pixels
        per destination pixel. See Notes for the difference from `output_shape`.
    interpolation : {"bilinear", "nearest", "nearest-exact", "area", "bicubic", "lanczos4"}
        See Notes.
    cubic_a : float
        Parameter a of the bicubic kernel (-0.75 OpenCV, -0.5 Catmull-Rom).

    Returns
    -------
    (rows, cols) or (rows, cols, C) ndarray, dtype of `image`
        Integers rounded half to even and saturated.

    Raises
    ------
    ValueError
        If both or neither of `output_shape` and `scale` are given, or an option
        is unknown.
    ShapeError
        If `image` is empty or a size is not positive.

    Notes
    -----
    Convention: the destination pixel d along an axis covers source coordinates
    [d s, (d + 1) s] in the pixel-area model (s = source pixels per destination
    pixel), so its centre is at the source position ``f = (d + 1/2) s - 1/2``
    (pixel centres at integers). Separable: rows first, then columns, in float64.

    ==============  ===========================================================
    interpolation   destination value along one axis
    ==============  ===========================================================
    nearest         ``src[floor(d s)]`` (OpenCV INTER_NEAREST, no half-pixel
                    shift)
    nearest-exact   ``src[floor((d + 1/2) s)]`` (the pixel containing the
                    centre; Pillow, OpenCV INTER_NEAREST_EXACT)
    bilinear        ``(1 - t) src[f0] + t src[f0 + 1]``, f0 = floor(f), t = f - f0
    area            mean of the source over [d s, (d + 1) s], partly covered
                    pixels weighted by the covered length (any s)
    bicubic         Keys' cubic kernel on taps f0 - 1 .. f0 + 2
    lanczos4        Lanczos a = 4 on taps f0 - 3 .. f0 + 4, normalised
    ==============  ===========================================================

    Taps outside the source are clamped to the edge (replicate). No
    anti-aliasing filter is applied when shrinking: use "area" to average. Area
    weights that are zero (a source pixel outside the destination pixel's area)
    contribute nothing, so an infinite pixel reaches only the pixels covering it;
    in the other methods a zero weight times an infinity is NaN, as in OpenCV.

    `output_shape` versus `scale`: with ``output_shape=(r, c)`` the scale is
    s = H / r exactly, so the first and last destination pixels cover the edges
    of the source; with ``scale=f`` the size is rounded but s = 1 / f is kept, so
    the same size can be sampled differently: a width of 10 with ``scale=0.25``
    gives 2 pixels sampled with s = 4 (centres at source 1.5 and 5.5), while
    ``output_shape=(.., 2)`` samples with s = 5 (centres at 2 and 7).
    This is what ``cv2.resize`` does with dsize versus fx, fy.

    Differences: ``cv2.resize`` rounds f to float32 and uses fixed-point weights
    for uint8 bilinear (within one level of this function), turns an exact 2x
    bilinear shrink into INTER_AREA and accumulates nearest-exact positions
    (conformance entries ``resize/opencv-*``). ``skimage.transform.resize``
    anti-aliases by default; with ``anti_aliasing=False, mode="edge", order=1`` it
    matches "bilinear" (entry ``resize/skimage-bilinear``).

    References
    ----------
    .. [1] R. Keys, "Cubic convolution interpolation for digital image
       processing", IEEE Trans. ASSP 29(6), 1981.

    Examples
    --------
    >>> img = np.array([[0, 10, 20, 30]], np.uint8)
    >>> resize(img, (1, 2)).tolist()
    [[5, 25]]
    >>> resize(img, (1, 2), interpolation="nearest").tolist()
    [[0, 20]]
    >>> resize(img, scale=(1, 0.5), interpolation="area").tolist()
    [[5, 25]]
    """
    img = check_image(image)
    method = check_choice(interpolation, "interpolation", RESIZE_METHODS)
    a = check_real(cubic_a, "cubic_a")
    (rows, cols), (sy, sx) = _size_and_scale(img.shape[:2], output_shape, scale)
    iy, wy = _axis(img.shape[0], rows, sy, method, a)
    ix, wx = _axis(img.shape[1], cols, sx, method, a)
    out = np.empty((rows, cols, *img.shape[2:]), img.dtype)
    chans = int(np.prod(img.shape[2:], dtype=np.int64))
    width = img.shape[1]
    step = max(1, sm.BAND_PIXELS // max(1, max(cols, width) * chans))
    # Images as rows of width * chans values, the band as (n, width, chans): destination
    # column j takes the whole pixel ix[j] of a row, with the weight wx[j] for every
    # channel. Per-tap indices and weights as contiguous vectors (np.take copies a
    # strided index on every call); taps are in range, so mode="clip" (no bounds check).
    row_len = width * chans
    dst = out.reshape(rows, cols * chans)
    dst3 = out.reshape(rows, cols, chans)
    ky = [np.ascontiguousarray(iy[:, k]) for k in range(iy.shape[1])]
    kx = [np.ascontiguousarray(ix[:, k]) for k in range(ix.shape[1])]
    wyk = [] if wy is None else [wy[:, k, None].copy() for k in range(wy.shape[1])]
    wxc = [] if wx is None else [np.repeat(wx[:, k], chans) for k in range(wx.shape[1])]
    flat_rows = img.reshape(img.shape[0], row_len) if img.flags.c_contiguous else None

    def pick(index: NDArray[np.intp], into: NDArray) -> None:
        """Source rows `index` as (len(index), row_len) values into `into`."""
        if flat_rows is None:  # np.take would copy a non-contiguous image whole
            np.copyto(into, img[index].reshape(len(index), row_len))
        else:
            np.take(flat_rows, index, axis=0, out=into, mode="clip")

    info = np.iinfo(img.dtype) if img.dtype.kind in "ui" else None
    convex = method in ("bilinear", "area")  # non-negative weights summing to 1
    # "area": a tap outside a pixel's area adds nothing, not even an infinite value
    ynz = [w != 0 for w in wyk] if method == "area" else None
    xnz = [w != 0 for w in wxc] if method == "area" else None
    last = len(wxc) - 1  # weighted methods have at least 2 taps
    n_max = min(step, rows)
    buf = sm.Scratch()  # band buffers, allocated once: fresh memory costs more than maths
    rows_buf = buf.get("rows", n_max * row_len, img.dtype).reshape(n_max, row_len)
    if wy is not None and wx is not None:
        band_buf = buf.get("band", n_max * row_len).reshape(n_max, row_len)
        vterm_buf = buf.get("term", n_max * row_len).reshape(n_max, row_len)
        acc_buf = buf.get("acc", n_max * cols * chans).reshape(n_max, cols * chans)
        hterm_buf = buf.get("hterm", n_max * cols * chans).reshape(n_max, cols * chans)
    # the ufunc buffer: row-weight broadcasts are 3x faster with it; errstate: infinite
    # pixels times zero weights (bicubic, Lanczos) give NaN, as the sums define
    with sm.small_ufunc_buffer(), np.errstate(invalid="ignore", over="ignore"):
        for r0 in range(0, rows, step):
            r1 = min(rows, r0 + step)
            n = r1 - r0
            picked = rows_buf[:n]
            if wy is None or wx is None:  # nearest
                pick(ky[0][r0:r1], picked)
                np.take(
                    picked.reshape(n, width, chans), kx[0], axis=1, out=dst3[r0:r1], mode="clip"
                )
                continue
            band, term = band_buf[:n], vterm_buf[:n]
            for k, (index, weight) in enumerate(zip(ky, wyk, strict=True)):
                pick(index[r0:r1], picked)
                np.multiply(picked, weight[r0:r1], out=band if k == 0 else term)
                if k and ynz is None:
                    band += term
                elif k:
                    np.add(band, term, out=band, where=ynz[k][r0:r1])
            band3 = band.reshape(n, width, chans)
            acc, term = acc_buf[:n], hterm_buf[:n]
            for k, (index, weight) in enumerate(zip(kx, wxc, strict=True)):
                part = acc if k == 0 else term
                np.take(band3, index, axis=1, out=part.reshape(n, cols, chans), mode="clip")
                part *= weight
                if k and xnz is not None:
                    np.add(acc, term, out=acc, where=xnz[k])
                elif k and (k < last or info is not None):
                    acc += term
            if info is None and xnz is not None:
                np.copyto(dst[r0:r1], acc, casting="same_kind")
            elif info is None:  # the last sum in float64 straight into the output
                np.add(acc, term, out=dst[r0:r1], casting="same_kind")
            elif convex:  # within [min, max] of the source up to a few ulps: rint stays in range
                np.rint(acc, out=dst[r0:r1], casting="unsafe")
            else:
                np.rint(acc, out=acc)
                np.clip(acc, info.min, info.max, out=dst[r0:r1], casting="unsafe")
    return out
