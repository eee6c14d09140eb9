"""Table look-up: the kernel behind every integer point operation.

Integer point operations (negative, tint, gamma, quantisation, ...) are evaluated
once per input level into a table and then applied with :func:`apply_lut`, so that
the result equals the formula rounded once, whatever the image size.
"""

from __future__ import annotations

import sys

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import INTEGER_DTYPES, SUPPORTED_DTYPES
from cvref._core.errors import ShapeError
from cvref._core.validate import check_array, check_image

__all__ = ["apply_lut"]

#: Elements per chunk: keeps the intp index scratch (8 bytes each) inside L2.
_CHUNK = 65536
#: Below this many elements a plain gather beats building the pair table.
_PAIR_MIN = 1 << 17
_PAIR_VIEW = {1: np.uint16, 2: np.uint32, 4: np.uint64}


def apply_lut(image: ArrayLike, lut: ArrayLike) -> NDArray:
    """Map every pixel through a look-up table: ``J = lut[I]``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8 or uint16
        Indices into the table.
    lut : (L,) or (L, C) ndarray of uint8, uint16, float32 or float64
        The table, with ``L = 256`` for uint8 and ``L = 65536`` for uint16 images.
        A (L,) table applies to every channel; a (L, C) table holds one column per
        channel.

    Returns
    -------
    ndarray, shape of `image`, dtype of `lut`

    Raises
    ------
    TypeError
        If `image` is not uint8 or uint16, or `lut` has an unsupported dtype.
    ShapeError
        If `lut` has the wrong length or channel count.

    Notes
    -----
    Same results as ``cv2.LUT`` for uint8 images (conformance entry ``LUT/opencv``),
    which has no uint16 form. Large uint8 images are mapped two pixels at a time
    through a 65536-entry table of pixel pairs, which halves the number of gathers.

    Examples
    --------
    >>> apply_lut(np.array([[0, 1, 255]], np.uint8), 255 - np.arange(256, dtype=np.uint8))
    array([[255, 254,   0]], dtype=uint8)
    """
    img = check_image(image, dtypes=INTEGER_DTYPES)
    table = check_array(lut, "lut", dtypes=SUPPORTED_DTYPES, ndim=(1, 2))
    levels = 1 << (8 * img.dtype.itemsize)
    if table.shape[0] != levels:
        raise ShapeError(
            f"lut must have {levels} entries for a {img.dtype} image, got shape {table.shape}"
        )
    if table.ndim == 2:
        channels = 1 if img.ndim == 2 else img.shape[2]
        if table.shape[1] != channels:
            raise ShapeError(
                f"lut of shape {table.shape} has {table.shape[1]} columns but image has "
                f"{channels} channel(s); pass a ({levels},) table to map every channel alike"
            )
        if channels == 1:
            table = table[:, 0]
    if table.ndim == 1:
        return _take(table, img)
    out = np.empty(img.shape, table.dtype)
    for c in range(img.shape[2]):
        out[..., c] = _take(np.ascontiguousarray(table[:, c]), img[..., c])
    return out


def _take(table: NDArray, img: NDArray) -> NDArray:
    """``table[img]`` in cache-sized chunks, pixel pairs for large uint8 images."""
    src = np.ascontiguousarray(img).reshape(-1)
    out = np.empty(src.size, table.dtype)
    if (
        src.dtype == np.uint8
        and table.dtype.itemsize in _PAIR_VIEW
        and src.size >= _PAIR_MIN
        and sys.byteorder == "little"
    ):
        pairs = np.empty((256, 256, 2), table.dtype)
        pairs[..., 0] = table[None, :]  # first pixel of a pair is the low byte
        pairs[..., 1] = table[:, None]
        even = src.size - (src.size & 1)
        _gather(
            pairs.reshape(-1).view(_PAIR_VIEW[table.dtype.itemsize]),
            src[:even].view(np.uint16),
            out[:even].view(_PAIR_VIEW[table.dtype.itemsize]),
        )
        if even != src.size:
            out[-1] = table[src[-1]]
    else:
        _gather(table, src, out)
    return out.reshape(img.shape)


def _gather(table: NDArray, index: NDArray, out: NDArray) -> None:
    for start in range(0, index.size, _CHUNK):
        stop = start + _CHUNK
        np.take(table, index[start:stop], out=out[start:stop])
