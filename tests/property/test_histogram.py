"""Invariants of histograms, equalisation and CLAHE."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cvref
from cvref.conformance.strategies import images
from cvref.intensity import (
    adjust_intensity,
    cdf,
    clahe,
    equalize_hist,
    histogram,
    pdf,
    stretch_limits,
)

GRAY = images(dtypes=("uint8", "uint16"), channels=(1,))
METHODS = ("opencv", "textbook", "skimage")


@given(images())
def test_histogram_counts_every_pixel_once(img):
    h = histogram(img)  # the default range is the dtype's: every value falls in it
    assert h.sum() == img.size
    np.testing.assert_allclose(pdf(img).sum(), 1.0)
    c = cdf(img)
    assert np.all(np.diff(c) >= 0)


@given(images(dtypes=("uint8",), channels=(3,)))
def test_per_channel_histograms_add_up_to_the_pooled_one(img):
    np.testing.assert_array_equal(histogram(img, per_channel=True).sum(axis=0), histogram(img))


@given(images(dtypes=("float64",)), st.integers(1, 50))
def test_upper_edge_is_inclusive(img, bins):
    one = np.ones((1, 1))
    assert histogram(one, bins)[-1] == 1
    assert histogram(img, bins).sum() == img.size


@given(GRAY, st.sampled_from(METHODS))
def test_equalisation_mapping_is_monotone(img, method):
    out = equalize_hist(img, method=method)
    order = np.argsort(img.reshape(-1), kind="stable")
    assert np.all(np.diff(out.reshape(-1)[order].astype(np.float64)) >= 0)


@given(GRAY, st.sampled_from(["opencv", "textbook"]))
def test_equalised_cdf_is_near_linear(img, method):
    out = equalize_hist(img, method=method)
    levels = 1 << (8 * img.dtype.itemsize)
    counts = histogram(img)
    if np.count_nonzero(counts) == 1:
        return  # a constant image is returned unchanged by the opencv rule
    f_out = np.cumsum(histogram(out)) / img.size
    k = np.arange(levels) / (levels - 1)
    bound = counts.max() / img.size + 1.0 / (levels - 1)
    assert np.all(np.abs(f_out - k)[np.unique(out)] <= bound + 1e-12)


@given(
    images(dtypes=("uint8",), channels=(1,)), st.sampled_from(METHODS), st.integers(0, 2**32 - 1)
)
def test_equalisation_ignores_a_strictly_increasing_relabelling(img, method, seed):
    levels = np.unique(img)
    targets = np.sort(np.random.default_rng(seed).choice(256, levels.size, replace=False))
    relabel = np.zeros(256, np.uint8)
    relabel[levels] = targets
    moved = relabel[img]
    a, b = equalize_hist(img, method=method), equalize_hist(moved, method=method)
    if method == "opencv" and levels.size == 1:
        return  # a constant image keeps its own value
    np.testing.assert_array_equal(a, b)


@given(GRAY)
def test_clahe_without_clipping_on_one_tile_is_textbook_equalisation(img):
    want = equalize_hist(img, method="textbook")
    np.testing.assert_array_equal(clahe(img, clip_limit=0, tiles=(1, 1)), want)
    levels = 1 << (8 * img.dtype.itemsize)
    # a clip height of at least the tile area never clips
    np.testing.assert_array_equal(clahe(img, clip_limit=levels, tiles=(1, 1)), want)


@given(GRAY, st.integers(1, 9), st.integers(1, 9), st.floats(0, 10))
def test_clahe_keeps_shape_and_dtype(img, ty, tx, c):
    out = clahe(img, clip_limit=c, tiles=(ty, tx))
    assert out.shape == img.shape
    assert out.dtype == img.dtype
    # (H, W, 1) is the same gray image (it failed to unpack its shape)
    again = clahe(img[..., None], clip_limit=c, tiles=(ty, tx))
    np.testing.assert_array_equal(again, out[..., None])


def test_equalisation_reference_values():
    # Hand-computed. N = 4, h = [2, 1, 1]. opencv: (c - h0) * 255 / (N - h0) = 0, 127.5 -> 128, 255.
    img = np.array([[0, 0, 1, 2]], np.uint8)
    np.testing.assert_array_equal(equalize_hist(img), [[0, 0, 128, 255]])
    # textbook: 255 c / N = 127.5 -> 128, 191.25 -> 191, 255
    np.testing.assert_array_equal(equalize_hist(img, method="textbook"), [[128, 128, 191, 255]])
    np.testing.assert_array_equal(equalize_hist(img, method="skimage"), [[0.5, 0.5, 0.75, 1.0]])
    # constant image: unchanged (opencv), all white (textbook)
    const = np.full((3, 3), 9, np.uint8)
    np.testing.assert_array_equal(equalize_hist(const), const)
    np.testing.assert_array_equal(equalize_hist(const, method="textbook"), np.full((3, 3), 255))


def test_stretch_limits_and_adjust_intensity():
    img = np.arange(100, dtype=np.uint8).reshape(10, 10)
    assert stretch_limits(img, (0, 1)) == (0.0, 99.0)
    assert stretch_limits(np.full((3, 3), 4, np.uint8)) == (0.0, 255.0)
    out = adjust_intensity(img, (10, 89))
    assert out.min() == 0
    assert out.max() == 255
    np.testing.assert_array_equal(adjust_intensity(img, (0, 99), (255, 0))[0, 0], 255)
    # gamma < 1 brightens the mid-tones
    assert adjust_intensity(img, (0, 99), gamma=0.5)[5, 0] > adjust_intensity(img, (0, 99))[5, 0]


@pytest.mark.parametrize(
    ("call", "error", "fragment"),
    [
        (lambda: histogram(np.zeros((2, 2), np.uint8), 0), ValueError, "bins must be"),
        (lambda: histogram(np.zeros((2, 2), np.uint8), 4, (5, 5)), ValueError, "lo < hi"),
        (lambda: equalize_hist(np.zeros((2, 2, 3), np.uint8)), cvref.ShapeError, "1 channel"),
        (lambda: equalize_hist(np.zeros((2, 2), np.uint8), method="matlab"), ValueError, "method"),
        (lambda: clahe(np.zeros((2, 2), np.float32)), TypeError, "uint8 or uint16"),
        (lambda: clahe(np.zeros((2, 2), np.uint8), tiles=(0, 2)), ValueError, "tiles"),
        (lambda: clahe(np.zeros((2, 2), np.uint8), clip_limit=np.nan), ValueError, "clip_limit"),
        (lambda: stretch_limits(np.zeros((2, 2), np.uint8), (0.9, 0.1)), ValueError, "tol"),
        (lambda: adjust_intensity(np.zeros((2, 2), np.uint8), (5, 5)), ValueError, "in_range"),
    ],
)
def test_bad_input(call, error, fragment):
    with pytest.raises(error) as info:
        call()
    assert fragment in str(info.value)


@given(images(dtypes=("float32", "float64"), channels=(1,)), st.sampled_from(METHODS))
def test_float_equalisation_is_monotone_and_keeps_the_dtype(img, method):
    out = equalize_hist(img, method=method)
    assert out.dtype == img.dtype
    assert np.all((out >= 0) & (out <= 1))
    order = np.argsort(img.reshape(-1), kind="stable")
    assert np.all(np.diff(out.reshape(-1)[order].astype(np.float64)) >= 0)
