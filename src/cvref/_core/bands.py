"""Evaluate float maths in cache-sized row bands.

Processing an image in bands of about 64k elements keeps float64 temporaries in
cache; on the project's machines that was 2-2.5x faster than whole-image
temporaries, and it bounds peak memory at a few hundred KiB whatever the image size
(see the performance notes). Results are identical to the whole-image evaluation.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import DTypeLike, NDArray

__all__ = ["BAND_ELEMENTS", "map_rows"]

BAND_ELEMENTS = 1 << 16


def map_rows(
    image: NDArray,
    formula: Callable[[NDArray[np.float64]], NDArray],
    dtype: DTypeLike | None = None,
    shape: tuple[int, ...] | None = None,
    *,
    raw: bool = False,
) -> NDArray:
    """``formula(image.astype(float64)).astype(dtype)``, band by band of rows.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray
        Input; never modified.
    formula : callable
        Maps a float64 block of whole rows, (h, W) or (h, W, C), to values of the
        same shape; it may work in place on its argument (a private copy).
    dtype : dtype-like, optional
        Output dtype (default: the dtype of `image`). Values are cast, not rounded:
        round inside `formula` for integer outputs.
    shape : tuple of int, optional
        Output shape, with the same rows as `image` (default: the shape of `image`),
        e.g. (H, W) for a formula that reduces the channels.
    raw : bool, optional
        Pass the bands in the image's own dtype instead of float64.
    """
    out = np.empty(image.shape if shape is None else shape, image.dtype if dtype is None else dtype)
    per_row = max(1, int(np.prod(image.shape[1:])))
    rows = max(1, BAND_ELEMENTS // per_row)
    scratch = np.empty((min(rows, image.shape[0]), *image.shape[1:]), np.float64)
    for start in range(0, image.shape[0], rows):
        if raw:
            out[start : start + rows] = formula(image[start : start + rows])
            continue
        block = scratch[: min(rows, image.shape[0] - start)]
        np.copyto(block, image[start : start + rows])  # reused buffer: no fresh pages
        out[start : start + rows] = formula(block)
    return out


def map_bands(
    formula: Callable[..., NDArray],
    arrays: tuple[NDArray, ...],
    shape: tuple[int, ...],
    dtype: DTypeLike,
) -> NDArray:
    """``formula(*arrays)`` evaluated on bands of rows, for element-wise formulas.

    Parameters
    ----------
    formula : callable
        Element-wise: ``formula(*blocks)`` with each block ``array[r0:r1]`` of the
        arrays whose first axis has ``shape[0]`` rows (others, such as scalars or
        per-channel vectors, are passed whole) returns the output rows r0:r1.
    arrays : tuple of ndarray
        The operands.
    shape, dtype
        Shape and dtype of the output.
    """
    out = np.empty(shape, dtype)
    rows = shape[0]
    per_row = max(1, int(np.prod(shape[1:])))
    step = max(1, BAND_ELEMENTS // per_row)

    def part(a: NDArray, start: int) -> NDArray:
        return a[start : start + step] if np.ndim(a) >= 2 and a.shape[0] == rows else a

    for start in range(0, rows, step):
        out[start : start + step] = formula(*(part(a, start) for a in arrays))
    return out
