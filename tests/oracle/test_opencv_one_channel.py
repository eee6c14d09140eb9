"""An (H, W, 1) array is a one-channel Mat: the OpenCV profile returns what cv2 returns."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from cvref.compat import opencv as cvc

A = np.arange(48, dtype=np.uint8).reshape(6, 8, 1) * 5
B = A[::-1].copy()
TABLE = (255 - np.arange(256)).astype(np.uint8)

CALLS = {
    "add": lambda m: m.add(A, B),
    "add plane": lambda m: m.add(A, B[..., 0]),
    "subtract scalar": lambda m: m.subtract(A, 3),
    "multiply": lambda m: m.multiply(A, B, scale=0.01),
    "addWeighted": lambda m: m.addWeighted(A, 0.3, B, 0.7, 1),
    "bitwise_not": lambda m: m.bitwise_not(A),
    "normalize": lambda m: m.normalize(A, None, 0, 200, m.NORM_MINMAX),
    "convertScaleAbs": lambda m: m.convertScaleAbs(A, alpha=1.5, beta=-20),
    "LUT": lambda m: m.LUT(A, TABLE),
    "flip": lambda m: m.flip(A, -1),
    "rotate": lambda m: m.rotate(A, m.ROTATE_90_CLOCKWISE),
    "resize": lambda m: m.resize(A, (5, 3), interpolation=m.INTER_LINEAR),
    "resize nearest": lambda m: m.resize(A, (11, 9), interpolation=m.INTER_NEAREST),
    "equalizeHist": lambda m: m.equalizeHist(A),
    "warpAffine": lambda m: m.warpAffine(A, np.array([[1, 0.1, 0.5], [0, 1, 0.25]]), (8, 6)),
}


@pytest.mark.parametrize("name", CALLS)
def test_one_channel_axis_gives_cv2s_shape_and_values(name):
    cv2.ipp.setUseIPP(False)
    try:
        want = CALLS[name](cv2)
        got = CALLS[name](cvc)
    finally:
        cv2.ipp.setUseIPP(True)
    assert got.shape == want.shape
    np.testing.assert_array_equal(got, want)
