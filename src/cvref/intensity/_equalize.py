"""Histogram equalisation in three definitions, and percentile contrast stretching."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import is_integer
from cvref._core.validate import check_choice, check_image, check_real
from cvref.intensity._histogram import _bin_index, histogram
from cvref.intensity._lut import apply_lut

__all__ = ["adjust_intensity", "equalize_hist", "stretch_limits"]

_METHODS = ("opencv", "textbook", "skimage")


def round_ratio(num: NDArray[np.int64], den: int) -> NDArray[np.int64]:
    """``round_half_even(num / den)`` for non-negative integers, exactly."""
    q, r = np.divmod(num, den)
    twice = 2 * r
    up = (twice > den) | ((twice == den) & (q % 2 == 1))
    return q + up


def equalization_lut(counts: NDArray[np.int64], method: str) -> NDArray:
    """The level map of histogram equalisation for a histogram of L bins.

    Returns
    -------
    (L,) ndarray
        int64 levels in 0 .. L - 1 for "opencv" and "textbook"; float64 in (0, 1]
        for "skimage".
    """
    levels = counts.size
    total = int(counts.sum())
    cum = np.cumsum(counts)
    if method == "skimage":
        return cum / total
    if method == "textbook":
        return round_ratio(cum * (levels - 1), total)
    first = int(np.flatnonzero(counts)[0])
    h0 = int(counts[first])
    if h0 == total:  # constant image: the identity, so the image comes back unchanged
        return np.arange(levels, dtype=np.int64)
    lut = round_ratio(np.maximum(cum - h0, 0) * (levels - 1), total - h0)
    lut[:first] = 0
    return lut


def equalize_hist(image: ArrayLike, *, method: str = "opencv", bins: int = 256) -> NDArray:
    """Histogram equalisation: map each level through the (scaled) cumulative histogram.

    With h the histogram of L levels, N pixels, ``c(v) = h[0] + ... + h[v]``:

    ============  ===========================================  ===================
    method        mapping                                      output
    ============  ===========================================  ===================
    "opencv"      ``round((c(v) - h[v0]) * (L-1) / (N - h[v0]))``  image's dtype
                  with v0 the lowest occurring level
    "textbook"    ``round((L-1) * c(v) / N)``                  image's dtype
    "skimage"     ``c(v) / N``                                 float64 in (0, 1]
    ============  ===========================================  ===================

    Parameters
    ----------
    image : (H, W) ndarray of uint8, uint16, float32 or float64
        Gray image.
    method : {"opencv", "textbook", "skimage"}, optional
        The definition; see the table.
    bins : int, optional
        Float images only: the number of equal bins over [0, 1] (default 256). A float
        image maps bin k to ``lut[k] / (bins - 1)`` ("opencv", "textbook") or is
        interpolated between bin centres ("skimage"), in its own dtype.

    Returns
    -------
    ndarray, shape of `image`
        Integer methods: the image's dtype. "skimage": float64 for integer input.

    Raises
    ------
    ValueError
        If `method` is unknown.

    Notes
    -----
    Rounding is exact (rational arithmetic, half to even). "opencv" maps the lowest
    level to 0 and the highest to L - 1; a constant image is returned unchanged, as
    ``cv2.equalizeHist`` does (no division by zero). "textbook" is the course's
    ``J = round(255 * cdf(I))``: the lowest level maps to ``255 h[v0] / N``, not 0, so
    an image using two levels maps them to ``255 h[v0] / N`` and 255. "skimage" is
    ``skimage.exposure.equalize_hist`` for integer images.

    OpenCV computes its scale in float32, so ``cv2.equalizeHist`` can round a tie the
    other way (conformance entry ``equalize_hist/opencv``; the exact emulation is
    `cvref.compat.opencv.equalizeHist`). OpenCV and scikit-image differ by up to tens
    of levels where the darkest level is frequent (entry ``equalize_hist/skimage-vs-opencv``).

    References
    ----------
    .. [1] R. C. Gonzalez and R. E. Woods, *Digital Image Processing*, 4th ed.,
       section 3.3, "histogram equalization".

    Examples
    --------
    >>> img = np.array([[0, 0, 1, 2]], np.uint8)
    >>> equalize_hist(img)
    array([[  0,   0, 128, 255]], dtype=uint8)
    >>> equalize_hist(img, method="textbook")
    array([[128, 128, 191, 255]], dtype=uint8)
    """
    img = check_image(image, channels=1)
    m = check_choice(method, "method", _METHODS)
    if is_integer(img.dtype):
        lut = equalization_lut(histogram(img), m)
        return apply_lut(img, lut if m == "skimage" else lut.astype(img.dtype))
    if isinstance(bins, (bool, np.bool_)) or not isinstance(bins, (int, np.integer)) or bins < 2:
        raise ValueError(f"bins must be an int >= 2, got {bins!r}")
    counts = histogram(img, int(bins), (0.0, 1.0))
    if counts.sum() == 0:
        raise ValueError("image has no value in [0, 1] to equalise")
    lut = equalization_lut(counts, m)
    if m == "skimage":
        centres = (np.arange(bins) + 0.5) / bins
        return np.interp(img, centres, lut).astype(img.dtype)
    idx, inside = _bin_index(img, int(bins), 0.0, 1.0)
    out = (lut / (bins - 1))[idx]
    return np.where(inside | np.isnan(img), out, img).astype(img.dtype)


def stretch_limits(
    image: ArrayLike, tol: tuple[float, float] = (0.01, 0.99)
) -> tuple[float, float]:
    """The intensities below which fractions ``tol[0]`` and ``tol[1]`` of the pixels lie
    (MATLAB ``stretchlim``).

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image (all channels pooled).
    tol : (low, high), optional
        Fractions in [0, 1], low <= high. Default (0.01, 0.99): 1% saturates at each end.

    Returns
    -------
    (low, high) : tuple of float
        In the image's units, low < high; (min, max) for ``tol = (0, 1)``; the full
        dtype range when the image is too flat for the fractions.

    Examples
    --------
    >>> stretch_limits(np.arange(100, dtype=np.uint8).reshape(10, 10), (0.1, 0.9))
    (9.0, 89.0)
    """
    img = check_image(image)
    lo_t = check_real(tol[0], "tol[0]")
    hi_t = check_real(tol[1], "tol[1]")
    if not 0 <= lo_t <= hi_t <= 1:
        raise ValueError(f"tol must satisfy 0 <= low <= high <= 1, got {tol!r}")
    values = np.sort(img.reshape(-1).astype(np.float64))
    values = values[~np.isnan(values)]
    if values.size == 0:
        raise ValueError("image holds only NaN")
    n = values.size
    low = values[min(n - 1, max(0, int(np.ceil(lo_t * n)) - 1))]
    high = values[min(n - 1, max(0, int(np.ceil(hi_t * n)) - 1))]
    if low >= high:
        top = float(np.iinfo(img.dtype).max) if is_integer(img.dtype) else 1.0
        return 0.0, top
    return float(low), float(high)


def adjust_intensity(
    image: ArrayLike,
    in_range: tuple[float, float] | None = None,
    out_range: tuple[float, float] | None = None,
    *,
    gamma: float = 1.0,
) -> NDArray:
    """Map ``in_range`` onto ``out_range`` through a power law (MATLAB ``imadjust``).

    ``J = lo_out + (hi_out - lo_out) * t ** gamma`` with
    ``t = (clip(I, lo_in, hi_in) - lo_in) / (hi_in - lo_in)``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    in_range : (lo_in, hi_in), optional
        Input limits, lo_in < hi_in; default ``stretch_limits(image)`` (1% saturated at
        each end). Values outside saturate to the ends.
    out_range : (lo_out, hi_out), optional
        Output limits, default the dtype's range. lo_out > hi_out inverts.
    gamma : float, optional
        > 0; < 1 brightens, > 1 darkens. Default 1 (linear).

    Returns
    -------
    ndarray, same shape and dtype as `image`
        Integers rounded half to even.

    Examples
    --------
    >>> adjust_intensity(np.array([[10, 20, 30]], np.uint8), (10, 30))
    array([[  0, 128, 255]], dtype=uint8)
    """
    from cvref._core.bands import map_rows
    from cvref._core.dtypes import dtype_range, saturate

    img = check_image(image)
    lo_in, hi_in = stretch_limits(img) if in_range is None else in_range
    lo_in, hi_in = check_real(lo_in, "in_range[0]"), check_real(hi_in, "in_range[1]")
    if not hi_in > lo_in:
        raise ValueError(f"in_range must have lo < hi, got {(lo_in, hi_in)!r}")
    lo_out, hi_out = (float(v) for v in dtype_range(img.dtype)) if out_range is None else out_range
    lo_out, hi_out = check_real(lo_out, "out_range[0]"), check_real(hi_out, "out_range[1]")
    g = check_real(gamma, "gamma", positive=True)

    def law(x: NDArray[np.float64]) -> NDArray:
        t = (np.clip(x, lo_in, hi_in) - lo_in) / (hi_in - lo_in)
        y = lo_out + (hi_out - lo_out) * t**g
        return saturate(y, img.dtype) if is_integer(img.dtype) else y

    if is_integer(img.dtype):
        levels = np.arange(1 << (8 * img.dtype.itemsize), dtype=np.float64)
        return apply_lut(img, law(levels))
    return map_rows(img, law)
