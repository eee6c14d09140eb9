"""Full-reference image quality: mean squared error and peak signal-to-noise ratio."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.docs import fill_docs
from cvref._core.dtypes import SUPPORTED_DTYPES, dtype_max
from cvref._core.validate import check_array, check_real, check_same_shape

__all__ = ["mse", "psnr", "rmse"]

# Shared parameter text (numpydoc), written once.
_PAIR_DOC = """
    image0, image1 : ndarray of uint8, uint16, float32 or float64, same shape
        The reference and the test image, any number of dimensions (all pixels and
        channels count alike).
"""


def _pair(image0: ArrayLike, image1: ArrayLike) -> tuple[NDArray, NDArray]:
    a = check_array(image0, "image0", dtypes=SUPPORTED_DTYPES)
    b = check_array(image1, "image1", dtypes=SUPPORTED_DTYPES)
    check_same_shape(a, b, ("image0", "image1"))
    return a, b


def _mse(a: NDArray, b: NDArray) -> float:
    # float64 difference first: uint8 differences would wrap around.
    diff = np.subtract(a, b, dtype=np.float64)
    return float(np.mean(np.square(diff, out=diff)))


def mse(image0: ArrayLike, image1: ArrayLike) -> float:
    """Mean squared error ``mean((image0 - image1)**2)``.

    Parameters
    ----------%(pair)s
    Returns
    -------
    float
        In squared intensity units of the dtype (levels² for integers).

    Raises
    ------
    ShapeError
        If the shapes differ or the images are empty.

    Notes
    -----
    The difference is taken in float64, so integer images never wrap around. NaN in
    either image gives NaN. Mixed dtypes are compared as numbers, without rescaling.

    Examples
    --------
    >>> mse(np.array([[0, 10]], np.uint8), np.array([[10, 0]], np.uint8))
    100.0
    """
    return _mse(*_pair(image0, image1))


def rmse(image0: ArrayLike, image1: ArrayLike) -> float:
    """Root mean squared error ``sqrt(mse(image0, image1))``.

    Parameters
    ----------%(pair)s
    Returns
    -------
    float

    Examples
    --------
    >>> rmse(np.array([[0, 10]], np.uint8), np.array([[10, 0]], np.uint8))
    10.0
    """
    return math.sqrt(_mse(*_pair(image0, image1)))


def psnr(image0: ArrayLike, image1: ArrayLike, *, data_range: float | None = None) -> float:
    """Peak signal-to-noise ratio ``10 * log10(R**2 / mse)`` in decibels.

    Parameters
    ----------%(pair)s    data_range : float, optional
        R, the peak value. Default: the dtype's white (255, 65535 or 1.0), which
        requires both images to have the same dtype.

    Returns
    -------
    float
        PSNR in dB; ``+inf`` for identical images.

    Raises
    ------
    TypeError
        If `data_range` is omitted and the dtypes differ.
    ValueError
        If `data_range` is not a finite number > 0.

    Notes
    -----
    ``cv2.PSNR`` adds ``DBL_EPSILON`` to the root of the MSE, so identical images give
    361.20 dB instead of infinity (`cvref.compat.opencv.PSNR`);
    ``skimage.metrics.peak_signal_noise_ratio`` returns inf, and takes the default
    range of a float image from its sign (conformance entry ``psnr/skimage``).

    Examples
    --------
    >>> round(psnr(np.array([[0, 10]], np.uint8), np.array([[10, 0]], np.uint8)), 4)
    28.1308
    >>> psnr(np.zeros((2, 2)), np.zeros((2, 2)))
    inf
    """
    a, b = _pair(image0, image1)
    if data_range is None:
        if a.dtype != b.dtype:
            raise TypeError(
                f"image0 and image1 have dtypes {a.dtype} and {b.dtype}; "
                "pass data_range explicitly to compare them"
            )
        peak = float(dtype_max(a.dtype))
    else:
        peak = check_real(data_range, "data_range", positive=True)
    err = _mse(a, b)
    if err == 0.0:
        return math.inf
    return float(10.0 * np.log10(peak * peak / err))


fill_docs({"pair": _PAIR_DOC}, mse, rmse, psnr)
