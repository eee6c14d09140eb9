"""Contrast-limited adaptive histogram equalisation (CLAHE), OpenCV's definition."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import INTEGER_DTYPES
from cvref._core.validate import check_image, check_real
from cvref.intensity._equalize import round_ratio

__all__ = ["clahe"]


def _tiles(value: object) -> tuple[int, int]:
    if (
        not isinstance(value, (tuple, list))
        or len(value) != 2
        or not all(isinstance(v, (int, np.integer)) and not isinstance(v, bool) for v in value)
        or min(value) < 1
    ):
        raise ValueError(f"tiles must be (rows, cols) of ints >= 1, got {value!r}")
    return int(value[0]), int(value[1])


def tile_histograms(img: NDArray, tiles: tuple[int, int]) -> tuple[NDArray[np.int64], int, int]:
    """Histograms of the tiles of `img`, padded as OpenCV pads it.

    Returns
    -------
    counts : (rows * cols, L) ndarray of int64
    tile_h, tile_w : int
        Tile size in pixels.

    Notes
    -----
    When either side is not a multiple of its tile count, OpenCV pads the bottom by
    ``rows - H % rows`` and the right by ``cols - W % cols`` rows and columns,
    mirrored without repeating the edge (BORDER_REFLECT_101) -- so a side that *is*
    divisible still gets a whole extra tile count of padding. Padding only feeds the
    histograms; the output keeps the input's size.
    """
    rows, cols = tiles
    h, w = img.shape
    if h % rows or w % cols:
        img = np.pad(img, ((0, rows - h % rows), (0, cols - w % cols)), mode="reflect")
    th, tw = img.shape[0] // rows, img.shape[1] // cols
    levels = 1 << (8 * img.dtype.itemsize)
    blocks = img[: rows * th, : cols * tw].reshape(rows, th, cols, tw)
    tile = np.arange(rows)[:, None, None, None] * cols + np.arange(cols)[None, None, :, None]
    index = tile * levels + blocks
    counts = np.bincount(index.reshape(-1), minlength=rows * cols * levels)
    return counts.reshape(rows * cols, levels), th, tw


def clip_histograms(counts: NDArray[np.int64], clip_limit: float, area: int) -> NDArray[np.int64]:
    """Clip each histogram and hand the excess back, OpenCV's way (one pass).

    The clip height is ``max(int(clip_limit * area / L), 1)`` (a multiple of the
    mean bin height); the counts above it are summed, ``excess // L`` is added to
    every bin, and the remaining ``r`` counts go one each to bins 0, s, 2s, ... with
    ``s = max(L // r, 1)``. Bins may end above the clip height. ``clip_limit <= 0``
    disables clipping.
    """
    if not clip_limit > 0:  # 0, negative and NaN: no clipping, as OpenCV
        return counts
    levels = counts.shape[1]
    ratio = clip_limit * area / levels
    clip = max(int(ratio), 1) if ratio < 2**31 else 1  # OpenCV's int cast overflows to 1
    out = np.empty_like(counts)
    for t, row in enumerate(counts):  # one tile at a time: rows of 65536 stay in cache
        excess = int(np.maximum(row - clip, 0).sum())
        out_row = out[t]
        np.minimum(row, clip, out=out_row)
        out_row += excess // levels
        residual = excess % levels
        if residual:
            out_row[:: max(levels // residual, 1)][:residual] += 1
    return out


def interpolate_tiles(
    img: NDArray,
    luts: NDArray,
    tiles: tuple[int, int],
    tile_size: tuple[int, int],
    dtype: type[np.floating],
) -> NDArray:
    """Blend the four nearest tile maps bilinearly, in arithmetic `dtype`.

    For pixel column x, ``t = x / tile_w - 0.5`` (tile centres at ``tile_w / 2``);
    the left tile is ``floor(t)`` clamped to 0, the right one ``left + 1`` clamped to
    the last tile, and the weight ``t - floor(t)``; likewise for rows. The value is
    ``(L11 (1-a) + L12 a) (1-b) + (L21 (1-a) + L22 a) b``, evaluated in `dtype` with
    that association and rounded half to even. Pixels in the outer half tile use the
    edge tiles only.
    """
    rows, cols = tiles
    th, tw = tile_size
    ft = np.dtype(dtype).type

    def axis(n: int, size: int, count: int) -> tuple[NDArray, NDArray, NDArray, NDArray]:
        t = np.arange(n).astype(ft) * ft(1.0 / size) - ft(0.5)
        first = np.floor(t)
        weight = t - first
        lo = np.maximum(first.astype(np.intp), 0)
        hi = np.minimum(first.astype(np.intp) + 1, count - 1)
        return lo, hi, weight, ft(1) - weight

    y1, y2, ya, ya1 = axis(img.shape[0], th, rows)
    x1, x2, xa, xa1 = axis(img.shape[1], tw, cols)
    table = luts.astype(ft)
    out = np.empty(img.shape, img.dtype)
    top = np.iinfo(img.dtype).max
    # Cells of constant (y1, y2) x (x1, x2): four fixed tables each.
    row_cuts = np.flatnonzero(np.diff(y1 * rows + y2)) + 1
    col_cuts = np.flatnonzero(np.diff(x1 * cols + x2)) + 1
    for r0, r1 in zip(np.r_[0, row_cuts], np.r_[row_cuts, img.shape[0]], strict=True):
        for c0, c1 in zip(np.r_[0, col_cuts], np.r_[col_cuts, img.shape[1]], strict=True):
            v = img[r0:r1, c0:c1].astype(np.intp)  # one conversion, four gathers
            a, a1 = xa[None, c0:c1], xa1[None, c0:c1]
            b, b1 = ya[r0:r1, None], ya1[r0:r1, None]
            # (t11 a1 + t12 a) b1 + (t21 a1 + t22 a) b, in place, association kept
            up = np.take(table[y1[r0] * cols + x1[c0]], v)
            up *= a1
            tmp = np.take(table[y1[r0] * cols + x2[c0]], v)
            tmp *= a
            up += tmp
            up *= b1
            down = np.take(table[y2[r0] * cols + x1[c0]], v)
            down *= a1
            np.take(table[y2[r0] * cols + x2[c0]], v, out=tmp)
            tmp *= a
            down += tmp
            down *= b
            up += down
            np.rint(up, out=up)
            out[r0:r1, c0:c1] = np.clip(up, 0, top, out=up)
    return out


def clahe(
    image: ArrayLike,
    *,
    clip_limit: float = 2.0,
    tiles: tuple[int, int] = (8, 8),
) -> NDArray:
    """Contrast-limited adaptive histogram equalisation, OpenCV's definition.

    The image is cut into ``tiles`` = (rows, cols) tiles; each tile's histogram is
    clipped at ``clip_limit`` times its mean bin height, the clipped counts are
    spread back over all bins, and the tile's map is the scaled cumulative
    histogram ``round((L - 1) * c(v) / area)``. Each pixel blends the maps of its
    four nearest tile centres bilinearly.

    Parameters
    ----------
    image : (H, W) or (H, W, 1) ndarray of uint8 or uint16
        Gray image; the result has its shape.
    clip_limit : float, optional
        Clip height as a multiple of the mean bin count ``area / L`` (OpenCV's
        ``clipLimit``); <= 0 disables clipping (plain tiled equalisation). Default 2.
    tiles : (rows, cols), optional
        Tile grid. Note the order: OpenCV's ``tileGridSize`` is (cols, rows).
        Default (8, 8).

    Returns
    -------
    ndarray, same shape and dtype as `image`

    Raises
    ------
    ValueError
        If `tiles` is not two ints >= 1 or `clip_limit` is not finite.

    Notes
    -----
    Follows ``cv2.createCLAHE`` step by step (padding rule, one-pass redistribution,
    tile-centre convention), see `tile_histograms`, `clip_histograms` and
    `interpolate_tiles`; the maps are rounded exactly and the blend is evaluated in
    float64, where OpenCV uses float32 (`cvref.compat.opencv.createCLAHE` reproduces
    that, bit for bit). The two can differ by one level where float32 rounding
    crosses a tie (conformance entry ``clahe/opencv``).

    Parameter conventions: scikit-image's ``equalize_adapthist`` takes the tile
    *size* in pixels (``kernel_size``) and a clip limit as a fraction of the tile's
    pixels, so ``clip_limit_opencv = clip_limit_skimage * nbins`` (e.g. skimage's
    default 0.01 with 256 bins is OpenCV's 2.56). Its results still differ: it
    rescales the image to 14 bits, offsets tiles by half a tile, clips iteratively and
    truncates (`cvref.compat.skimage.equalize_adapthist`).

    With ``tiles = (1, 1)`` and no clipping this is
    ``equalize_hist(image, method="textbook")``.

    References
    ----------
    .. [1] K. Zuiderveld, "Contrast limited adaptive histogram equalization",
       Graphics Gems IV, 1994, pp. 474-485.

    Examples
    --------
    >>> img = np.tile(np.arange(0, 64, dtype=np.uint8), (64, 1))
    >>> out = clahe(img, clip_limit=0, tiles=(1, 1))
    >>> int(out[0, 0]), int(out[0, 63])
    (4, 255)
    """
    img = check_image(image, dtypes=INTEGER_DTYPES, channels=1)
    grid = _tiles(tiles)
    limit = check_real(clip_limit, "clip_limit")
    if img.ndim == 3:  # (H, W, 1): the plane's result, in the image's shape
        return clahe(img[..., 0], clip_limit=limit, tiles=grid)[..., None]
    counts, th, tw = tile_histograms(img, grid)
    counts = clip_histograms(counts, limit, th * tw)
    levels = counts.shape[1]
    luts = round_ratio(np.cumsum(counts, axis=1) * (levels - 1), th * tw)
    luts = np.minimum(luts, levels - 1)
    return interpolate_tiles(img, luts, grid, (th, tw), np.float64)
