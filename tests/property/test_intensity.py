"""Invariants of the point operations, on generated images of every supported dtype."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cvref
from cvref.conformance.strategies import images
from cvref.intensity import (
    adjust_brightness,
    apply_lut,
    contrast_stretch,
    convert_dtype,
    gamma_correct,
    minmax_stretch,
    negative,
    quantize,
    tint,
)

INTEGER = ("uint8", "uint16")
FLOAT = ("float32", "float64")


@given(images(dtypes=INTEGER))
def test_negative_is_an_involution(img):
    out = negative(negative(img))
    assert out.dtype == img.dtype
    np.testing.assert_array_equal(out, img)


@given(images(dtypes=FLOAT, overrange=True, nonfinite=True))
def test_negative_of_floats_is_an_involution_to_half_an_ulp_of_one(img):
    # 1 - x is exact for x in [0.5, 2] (Sterbenz); elsewhere it rounds once, by at
    # most eps/2, and the second negation is exact again.
    out = negative(negative(img))
    assert out.dtype == img.dtype
    np.testing.assert_array_equal(np.isnan(out), np.isnan(img))
    finite = np.isfinite(img)
    assert np.all(
        np.abs(out[finite].astype(np.float64) - img[finite]) <= np.finfo(img.dtype).eps / 2
    )
    np.testing.assert_array_equal(out[np.isinf(img)], img[np.isinf(img)])


@given(images(dtypes=INTEGER))
def test_negative_of_integers_is_max_minus_value(img):
    top = np.iinfo(img.dtype).max
    np.testing.assert_array_equal(negative(img).astype(np.int64), top - img.astype(np.int64))


@given(images(dtypes=("uint8",)), st.floats(0.2, 5.0))
def test_gamma_then_inverse_gamma_within_one_level_where_invertible(img, g):
    # Where the forward law is locally expanding (slope >= 1) no two levels merge, so
    # the inverse recovers every level to within one rounding step.
    back = gamma_correct(gamma_correct(img, g), 1.0 / g)
    x = img.astype(np.float64) / 255
    with np.errstate(divide="ignore"):
        slope = g * np.where(x > 0, x, 1e-300) ** (g - 1)
    keep = (slope >= 1) & (x > 0)
    d = np.abs(back.astype(np.int64) - img.astype(np.int64))
    assert np.all(d[keep] <= 1)


@given(images(dtypes=FLOAT), st.floats(0.2, 5.0))
def test_gamma_then_inverse_gamma_round_trips_floats(img, g):
    back = gamma_correct(gamma_correct(img, g), 1.0 / g)
    tol = 1e-4 if img.dtype == np.float32 else 1e-12
    np.testing.assert_allclose(back, img, rtol=tol, atol=tol)


@given(images(dtypes=("float32",), nonfinite=True), st.floats(0.1, 10.0))
def test_float32_gamma_is_within_two_ulp(img, g):
    img = np.abs(img)  # +inf and NaN stay; negative values are refused
    got = gamma_correct(img, g)
    exact = img.astype(np.float64) ** g
    want = exact.astype(np.float32)
    ulp = np.spacing(np.maximum(np.abs(want), np.float32(np.finfo(np.float32).tiny)))
    finite = np.isfinite(exact)
    with np.errstate(invalid="ignore"):
        err = np.abs(got.astype(np.float64) - exact)
    assert np.all(err[finite] <= 2 * ulp[finite])
    np.testing.assert_array_equal(got[~finite], want[~finite])


@given(images(dtypes=INTEGER))
def test_lut_of_identity_is_identity(img):
    identity = np.arange(1 << (8 * img.dtype.itemsize)).astype(img.dtype)
    np.testing.assert_array_equal(apply_lut(img, identity), img)


@given(images(dtypes=("uint8",), channels=(3,)), st.integers(0, 2**32 - 1))
def test_per_channel_lut_maps_each_channel_with_its_column(img, seed):
    table = np.random.default_rng(seed).integers(0, 65536, (256, 3)).astype(np.uint16)
    out = apply_lut(img, table)
    for c in range(3):
        np.testing.assert_array_equal(out[..., c], table[img[..., c], c])


@given(
    images(dtypes=("uint8",), max_side=600, views=False, channels=(1, 3)), st.integers(0, 2**32 - 1)
)
def test_large_uint8_lut_pair_path_equals_plain_gather(img, seed):
    table = np.random.default_rng(seed).random(256).astype(np.float32)
    np.testing.assert_array_equal(apply_lut(img, table), table[img])


@given(images(), st.data())
def test_minmax_stretch_maps_extremes_to_the_target(img, data):
    lo = data.draw(st.integers(0, 100))
    hi = data.draw(st.integers(150, 255))
    if img.dtype.kind == "f":
        lo, hi = lo / 255, hi / 255
    out = minmax_stretch(img, (lo, hi))
    if img.min() == img.max():
        assert np.all(out == out.dtype.type(lo))
    else:
        assert out.min() == out.dtype.type(lo)
        assert out.max() == out.dtype.type(hi)


@given(images(dtypes=INTEGER), st.integers(1, 8), st.sampled_from(["floor", "midpoint", "spread"]))
def test_quantize_is_idempotent_and_has_at_most_2_to_the_bits_levels(img, bits, mode):
    once = quantize(img, bits, reconstruct=mode)
    np.testing.assert_array_equal(quantize(once, bits, reconstruct=mode), once)
    assert np.unique(once).size <= 2**bits


@given(
    images(dtypes=FLOAT, overrange=True),
    st.integers(1, 12),
    st.sampled_from(["floor", "midpoint", "spread"]),
)
def test_quantize_floats_is_idempotent(img, bits, mode):
    once = quantize(img, bits, reconstruct=mode)
    np.testing.assert_array_equal(quantize(once, bits, reconstruct=mode), once)


@given(images(dtypes=("uint8",)))
def test_quantize_floor_drops_low_bits(img):
    np.testing.assert_array_equal(quantize(img, 4), img & 0xF0)
    np.testing.assert_array_equal(
        np.unique(quantize(img, 1, reconstruct="spread")),
        np.intersect1d([0, 255], quantize(img, 1, reconstruct="spread")),
    )


@given(images(dtypes=INTEGER), st.floats(-300, 300))
def test_brightness_saturates_never_wraps(img, b):
    out = adjust_brightness(img, b).astype(np.float64)
    top = np.iinfo(img.dtype).max
    want = np.clip(np.rint(img.astype(np.float64) + b), 0, top)
    np.testing.assert_array_equal(out, want)


@given(images(dtypes=INTEGER), st.floats(-4, 4), st.floats(-300, 300))
def test_contrast_stretch_is_the_rounded_saturated_formula(img, a, b):
    top = np.iinfo(img.dtype).max
    want = np.clip(np.rint(a * img.astype(np.float64) + b), 0, top)
    np.testing.assert_array_equal(contrast_stretch(img, a, b), want)


@given(images(channels=(3,)), st.tuples(*[st.floats(0, 3)] * 3))
def test_tint_scales_each_channel(img, gains):
    out = tint(img, gains)
    for c, s in enumerate(gains):
        want = img[..., c].astype(np.float64) * s
        if img.dtype.kind == "u":
            want = np.clip(np.rint(want), 0, np.iinfo(img.dtype).max)
        np.testing.assert_array_equal(out[..., c], want.astype(img.dtype))


@given(images(dtypes=INTEGER))
def test_convert_to_float_and_back_is_lossless(img):
    for f in FLOAT:
        np.testing.assert_array_equal(convert_dtype(convert_dtype(img, f), img.dtype), img)


@given(images(dtypes=("uint8",)))
def test_uint8_to_uint16_and_back_is_lossless(img):
    wide = convert_dtype(img, np.uint16)
    np.testing.assert_array_equal(wide, img.astype(np.uint16) * 257)
    np.testing.assert_array_equal(convert_dtype(wide, np.uint8), img)


def test_reference_values():
    # Hand-computed: 255 * (64/255)**0.5 = 127.75 -> 128; 255 - 100 = 155.
    img = np.array([[0, 64, 100, 255]], np.uint8)
    np.testing.assert_array_equal(gamma_correct(img, 0.5), [[0, 128, 160, 255]])
    np.testing.assert_array_equal(negative(img), [[255, 191, 155, 0]])
    # Ties round half to even: 0.5 * 1 = 0.5 -> 0, 0.5 * 3 = 1.5 -> 2, 0.5 * 5 = 2.5 -> 2.
    np.testing.assert_array_equal(
        contrast_stretch(np.array([[1, 3, 5]], np.uint8), 0.5), [[0, 2, 2]]
    )


@pytest.mark.parametrize(
    "op",
    [
        negative,
        lambda i: gamma_correct(i, 0.7),
        lambda i: quantize(i, 3),
        lambda i: tint(i, 1.5),
        lambda i: adjust_brightness(i, 0.1),
    ],
)
def test_nan_stays_nan(op):
    img = np.array([[0.2, np.nan, 0.8]], np.float64)
    out = op(img)
    assert np.isnan(out[0, 1])
    assert np.isfinite(out[0, [0, 2]]).all()


def test_nd_channels_agree_with_planes():
    img = np.random.default_rng(3).integers(0, 256, (9, 11, 3), dtype=np.uint8)
    for op in (negative, lambda i: gamma_correct(i, 2.2), lambda i: quantize(i, 2)):
        whole = op(img)
        for c in range(3):
            np.testing.assert_array_equal(whole[..., c], op(np.ascontiguousarray(img[..., c])))


@pytest.mark.parametrize(
    ("call", "error", "fragment"),
    [
        (lambda: negative(np.zeros((2, 2), np.int16)), TypeError, "image must have dtype"),
        (lambda: negative(np.zeros((2, 2), bool)), TypeError, "binary image"),
        (lambda: negative(np.zeros((0, 3), np.uint8)), cvref.ShapeError, "at least one pixel"),
        (lambda: negative(np.zeros(5, np.uint8)), cvref.ShapeError, "(H, W) or (H, W, C)"),
        (lambda: negative(np.zeros((2, 2), complex)), TypeError, "complex"),
        (lambda: negative("abc"), TypeError, "ndarray"),
        (lambda: gamma_correct(np.zeros((2, 2), np.uint8), 0), ValueError, "gamma must be > 0"),
        (
            lambda: gamma_correct(np.zeros((2, 2), np.uint8), float("nan")),
            ValueError,
            "gamma must be finite",
        ),
        (lambda: gamma_correct(np.full((2, 2), -0.5), 2.0), ValueError, "image must be >= 0"),
        (
            lambda: apply_lut(np.zeros((2, 2), np.float32), np.arange(256)),
            TypeError,
            "image must have dtype",
        ),
        (
            lambda: apply_lut(np.zeros((2, 2), np.uint8), np.arange(255, dtype=np.uint8)),
            cvref.ShapeError,
            "256 entries",
        ),
        (
            lambda: apply_lut(np.zeros((2, 2, 3), np.uint8), np.zeros((256, 2), np.uint8)),
            cvref.ShapeError,
            "columns",
        ),
        (lambda: tint(np.zeros((2, 2, 3), np.uint8), (1, 2)), ValueError, "scale must be"),
        (lambda: tint(np.zeros((2, 2, 3), np.uint8), (1, -2, 1)), ValueError, ">= 0"),
        (lambda: quantize(np.zeros((2, 2), np.uint8), 9), ValueError, "bits must be in 1 .. 8"),
        (lambda: quantize(np.zeros((2, 2), np.uint8), 2.0), TypeError, "bits must be an int"),
        (
            lambda: quantize(np.zeros((2, 2), np.uint8), 2, reconstruct="round"),
            ValueError,
            "reconstruct",
        ),
        (lambda: minmax_stretch(np.array([[0.0, np.nan]])), ValueError, "finite"),
        (
            lambda: adjust_brightness(np.zeros((2, 2), np.uint8), "5"),
            TypeError,
            "offset must be a real",
        ),
        (lambda: convert_dtype(np.zeros((2, 2), np.uint8), np.int32), TypeError, "dtype must be"),
    ],
)
def test_bad_input_raises_naming_the_parameter(call, error, fragment):
    with pytest.raises(error, match=None) as info:
        call()
    assert fragment in str(info.value)


@given(images(dtypes=FLOAT))
def test_exact_gamma_shortcuts_equal_the_general_law(img):
    for g, exact in ((0.5, np.sqrt), (2.0, np.square)):
        got = gamma_correct(img, g)
        np.testing.assert_array_equal(got, exact(img))
        np.testing.assert_array_equal(got, (img.astype(np.float64) ** g).astype(img.dtype))
