"""Histograms, probability density (pdf) and cumulative distribution (cdf)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.docs import fill_docs
from cvref._core.dtypes import is_integer
from cvref._core.validate import check_image, check_real

__all__ = ["cdf", "histogram", "pdf"]

# Shared parameter text (numpydoc), written once.
_PARAMS = """
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    bins : int, optional
        Number of equal-width bins. Default: one per level for integer images
        (256 or 65536), 256 for float images.
    value_range : (lo, hi), optional
        Range covered by the bins. Default: the dtype's range, (0, 255),
        (0, 65535) or (0.0, 1.0). Both edges are inclusive: a value equal to `hi`
        falls in the last bin (NumPy's convention; OpenCV's ``calcHist`` excludes
        `hi`). Values outside the range and NaN are not counted.
    per_channel : bool, optional
        One histogram per channel, shape (C, bins), instead of one over every value
        of every channel.
"""


_CHUNK = 1 << 20


def count_levels(values: NDArray) -> NDArray[np.int64]:
    """Exact counts of every level of a uint8 or uint16 array (256 or 65536 bins).

    uint8 data is counted two pixels at a time through a uint16 view (half the
    elements for ``np.bincount``), in chunks that bound the index scratch to a few MiB.
    """
    flat = np.ascontiguousarray(values).reshape(-1)
    levels = 1 << (8 * flat.dtype.itemsize)
    counts = np.zeros(levels, np.int64)
    if flat.dtype == np.uint8 and flat.size >= 2:
        even = flat.size - (flat.size & 1)
        pairs = np.zeros(65536, np.int64)
        for start in range(0, even, 2 * _CHUNK):
            pairs += np.bincount(
                flat[start : min(start + 2 * _CHUNK, even)].view(np.uint16), minlength=65536
            )
        grid = pairs.reshape(256, 256)  # [second pixel, first pixel] on little-endian
        counts += grid.sum(axis=0) + grid.sum(axis=1)
        if even != flat.size:
            counts[flat[-1]] += 1
        return counts
    for start in range(0, flat.size, _CHUNK):
        counts += np.bincount(flat[start : start + _CHUNK], minlength=levels)
    return counts


def _bin_index(img: NDArray, bins: int, lo: float, hi: float) -> tuple[NDArray, NDArray]:
    """(bin index of each value that is counted, mask of counted values)."""
    x = img.astype(np.float64) if img.dtype != np.float64 else img
    inside = (x >= lo) & (x <= hi)
    idx = np.floor((x - lo) * (bins / (hi - lo)))
    idx = np.clip(np.where(inside, idx, 0), 0, bins - 1).astype(np.intp)
    return idx, inside


def histogram(
    image: ArrayLike,
    bins: int | None = None,
    value_range: tuple[float, float] | None = None,
    *,
    per_channel: bool = False,
) -> NDArray[np.int64]:
    """Count the pixels in each of `bins` equal bins of `value_range`.

    Parameters
    ----------%(params)s
    Returns
    -------
    (bins,) or (C, bins) ndarray of int64
        Counts. Bin k covers ``[lo + k w, lo + (k + 1) w)`` with ``w = (hi - lo) / bins``,
        the last bin ``[hi - w, hi]``.

    Raises
    ------
    ValueError
        If `bins` < 1 or `value_range` is empty or not finite.

    Notes
    -----
    Integer images with the default bins and range are counted exactly, one bin per
    level (``np.bincount``). A value v is put in bin ``floor((v - lo) * bins / (hi - lo))``
    computed in float64.

    Differences: ``cv2.calcHist`` excludes the upper edge (``[0, 255)`` drops 255) and
    returns float32 (`cvref.compat.opencv.calcHist`); ``skimage.exposure.histogram``
    ignores `nbins` for integer images and spans the image's own [min, max]
    (`cvref.compat.skimage.histogram`).

    Examples
    --------
    >>> histogram(np.array([[0, 1, 1, 255]], np.uint8))[[0, 1, 2, 255]]
    array([1, 2, 0, 1])
    >>> histogram(np.array([[0.0, 0.5, 1.0]]), bins=2)
    array([1, 2])
    """
    img = check_image(image)
    n_bins, lo, hi = _resolve_bins(img, bins, value_range)
    channels = img.shape[2] if (per_channel and img.ndim == 3) else 0
    planes = [img[..., c] for c in range(channels)] if channels else [img]
    out = np.empty((len(planes), n_bins), np.int64)
    levels = 1 << (8 * img.dtype.itemsize)
    exact = is_integer(img.dtype) and lo == 0 and hi == levels - 1 and n_bins == levels
    for k, plane in enumerate(planes):
        if exact:
            out[k] = count_levels(plane)
        else:
            idx, inside = _bin_index(plane, n_bins, lo, hi)
            out[k] = np.bincount(idx[inside], minlength=n_bins)
    return out if channels else out[0]


def _resolve_bins(
    img: NDArray, bins: int | None, value_range: tuple[float, float] | None
) -> tuple[int, float, float]:
    if bins is None:
        bins = 1 << (8 * img.dtype.itemsize) if is_integer(img.dtype) else 256
    if isinstance(bins, (bool, np.bool_)) or not isinstance(bins, (int, np.integer)) or bins < 1:
        raise ValueError(f"bins must be an int >= 1, got {bins!r}")
    if value_range is None:
        hi = float(np.iinfo(img.dtype).max) if is_integer(img.dtype) else 1.0
        lo = 0.0
    else:
        if len(value_range) != 2:
            raise ValueError(f"value_range must be (lo, hi), got {value_range!r}")
        lo = check_real(value_range[0], "value_range[0]")
        hi = check_real(value_range[1], "value_range[1]")
        if not hi > lo:
            raise ValueError(f"value_range must have lo < hi, got {value_range!r}")
    return int(bins), lo, hi


def pdf(
    image: ArrayLike,
    bins: int | None = None,
    value_range: tuple[float, float] | None = None,
    *,
    per_channel: bool = False,
) -> NDArray[np.float64]:
    """Normalised histogram: the fraction of counted pixels in each bin (sums to 1).

    Parameters
    ----------%(params)s
    Returns
    -------
    (bins,) or (C, bins) ndarray of float64
        ``histogram / total``; all zeros if no value falls in the range.

    Examples
    --------
    >>> pdf(np.array([[0, 0, 1, 3]], np.uint8), bins=4, value_range=(0, 3)).tolist()
    [0.5, 0.25, 0.0, 0.25]
    """
    counts = histogram(image, bins, value_range, per_channel=per_channel).astype(np.float64)
    total = counts.sum(axis=-1, keepdims=True)
    return np.divide(counts, total, out=np.zeros_like(counts), where=total > 0)


def cdf(
    image: ArrayLike,
    bins: int | None = None,
    value_range: tuple[float, float] | None = None,
    *,
    per_channel: bool = False,
) -> NDArray[np.float64]:
    """Cumulative distribution: ``cdf[k]`` is the fraction of pixels in bins 0 .. k.

    Parameters
    ----------%(params)s
    Returns
    -------
    (bins,) or (C, bins) ndarray of float64
        Non-decreasing, ending at exactly 1.0 (0 if no value is counted).

    Examples
    --------
    >>> cdf(np.array([[0, 0, 1, 3]], np.uint8), bins=4, value_range=(0, 3)).tolist()
    [0.5, 0.75, 0.75, 1.0]
    """
    counts = histogram(image, bins, value_range, per_channel=per_channel)
    cum = np.cumsum(counts, axis=-1)
    total = cum[..., -1:].astype(np.float64)
    return np.divide(cum, total, out=np.zeros(cum.shape), where=total > 0)


fill_docs({"params": _PARAMS}, histogram, pdf, cdf)
