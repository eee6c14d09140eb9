"""Invariants of MSE and PSNR."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given

import cvref
from cvref.conformance.strategies import image_pairs, images
from cvref.quality import mse, psnr, rmse


@given(image_pairs())
def test_psnr_and_mse_are_symmetric(pair):
    a, b = pair
    assert mse(a, b) == mse(b, a)
    assert psnr(a, b) == psnr(b, a)


@given(images())
def test_identical_images_give_infinite_psnr_and_zero_error(img):
    assert psnr(img, img.copy()) == math.inf
    assert mse(img, img) == 0.0


@given(image_pairs(dtypes=("uint8",)))
def test_uint8_difference_never_wraps(pair):
    a, b = pair
    want = np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)
    assert math.isclose(mse(a, b), want, rel_tol=1e-12, abs_tol=0)
    assert math.isclose(rmse(a, b), math.sqrt(want), rel_tol=1e-12)


def test_reference_value():
    # One pixel off by 255 out of four: MSE = 255**2 / 4, PSNR = 10 log10(4) = 6.0206 dB.
    a = np.zeros((2, 2), np.uint8)
    b = a.copy()
    b[0, 0] = 255
    assert mse(a, b) == 255**2 / 4
    assert math.isclose(psnr(a, b), 10 * math.log10(4), rel_tol=1e-15)
    assert math.isclose(psnr(a, b, data_range=510), 10 * math.log10(16), rel_tol=1e-15)


def test_errors():
    a = np.zeros((2, 2), np.uint8)
    with pytest.raises(cvref.ShapeError, match="same shape"):
        mse(a, np.zeros((2, 3), np.uint8))
    with pytest.raises(TypeError, match="pass data_range"):
        psnr(a, np.zeros((2, 2), np.float32))
    with pytest.raises(ValueError, match="data_range must be > 0"):
        psnr(a, a, data_range=0)
    with pytest.raises(cvref.ShapeError, match="empty"):
        mse(np.zeros((0,), np.uint8), np.zeros((0,), np.uint8))


def test_nan_gives_nan():
    a = np.array([[0.0, np.nan]])
    assert math.isnan(mse(a, np.zeros((1, 2))))
