"""Invariants of the colour conversions."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cvref
from cvref.color import (
    cmy_to_cmyk,
    cmy_to_rgb,
    cmyk_to_cmy,
    gray_to_rgb,
    linear_to_srgb,
    rgb_to_cmy,
    rgb_to_gray,
    rgb_to_ycbcr,
    srgb_to_linear,
    ycbcr_to_rgb,
)
from cvref.conformance.strategies import images

RGB = images(channels=(3,))
STANDARDS = st.sampled_from(["bt601", "bt709", "bt2020"])


@given(images(dtypes=("float64",), channels=(3,), overrange=True), STANDARDS, st.booleans())
def test_ycbcr_round_trip_floats(img, standard, full):
    back = ycbcr_to_rgb(
        rgb_to_ycbcr(img, standard=standard, full_range=full), standard=standard, full_range=full
    )
    np.testing.assert_allclose(back, img, rtol=0, atol=1e-12)


@given(images(dtypes=("uint8",), channels=(3,)), STANDARDS)
def test_ycbcr_round_trip_uint8_full_range_within_two_levels(img, standard):
    back = ycbcr_to_rgb(rgb_to_ycbcr(img, standard=standard), standard=standard)
    assert np.abs(back.astype(int) - img).max() <= 2


@given(images(channels=(1,)), st.sampled_from(["bt601", "bt709"]))
def test_gray_stays_gray(gray, weights):
    rgb = gray_to_rgb(gray)
    np.testing.assert_array_equal(rgb_to_gray(rgb, weights=weights), gray)
    ycc = rgb_to_ycbcr(rgb)
    if gray.dtype == np.uint8:
        assert np.all(ycc[..., 1:] == 128)
    elif gray.dtype.kind == "f":
        np.testing.assert_allclose(ycc[..., 1:], 0.5, atol=1e-6)


@given(RGB)
def test_cmy_is_an_involution_and_cmyk_round_trips(img):
    twice = cmy_to_rgb(rgb_to_cmy(img))
    if img.dtype.kind == "u":
        np.testing.assert_array_equal(twice, img)
    else:  # 1 - (1 - x) rounds once, by at most eps / 2
        assert np.all(np.abs(twice.astype(np.float64) - img) <= np.finfo(img.dtype).eps / 2)
    cmy = rgb_to_cmy(img)
    back = cmyk_to_cmy(cmy_to_cmyk(cmy))
    if img.dtype.kind == "u":
        assert np.abs(back.astype(np.int64) - cmy).max() <= 1
    else:
        np.testing.assert_allclose(back, cmy, atol=1e-6 if img.dtype == np.float32 else 1e-12)


@given(images(dtypes=("float64",), channels=(1, 3)))
def test_srgb_round_trip(img):
    np.testing.assert_allclose(linear_to_srgb(srgb_to_linear(img)), img, atol=1e-12)


def test_reference_values():
    # IEC 61966-2-1: 0.5 decodes to ((0.555) / 1.055) ** 2.4 = 0.21404114
    assert abs(float(srgb_to_linear(0.5)) - 0.214041140) < 1e-9
    # BT.601 luma of pure red: 0.299 * 255 = 76.245 -> 76
    assert int(rgb_to_gray(np.array([[[255, 0, 0]]], np.uint8))[0, 0]) == 76
    # BT.709 studio range: white -> (235, 128, 128), black -> (16, 128, 128)
    wb = np.array([[[255, 255, 255], [0, 0, 0]]], np.uint8)
    np.testing.assert_array_equal(
        rgb_to_ycbcr(wb, standard="bt709", full_range=False), [[[235, 128, 128], [16, 128, 128]]]
    )
    # CMYK of a pure dark red (R=0.5): C=0.5, M=Y=1 -> K=0.5, C'=0, M'=Y'=1
    np.testing.assert_allclose(
        cmy_to_cmyk(rgb_to_cmy(np.array([[[0.5, 0.0, 0.0]]]))), [[[0.0, 1.0, 1.0, 0.5]]]
    )
    # luminance of mid-gray under linear weighting is unchanged (weights sum to 1)
    g = np.full((1, 1, 3), 0.5)
    np.testing.assert_allclose(rgb_to_gray(g, weights="bt709", transfer="srgb"), 0.5, atol=1e-12)


def test_bgr_order_swaps_the_outer_channels():
    img = np.random.default_rng(0).integers(0, 256, (4, 5, 3), dtype=np.uint8)
    np.testing.assert_array_equal(
        rgb_to_gray(img[..., ::-1], channel_order="bgr"), rgb_to_gray(img)
    )
    np.testing.assert_array_equal(
        ycbcr_to_rgb(rgb_to_ycbcr(img), channel_order="bgr"),
        ycbcr_to_rgb(rgb_to_ycbcr(img))[..., ::-1],
    )


@pytest.mark.parametrize(
    ("call", "error", "fragment"),
    [
        (lambda: rgb_to_gray(np.zeros((2, 2), np.uint8)), cvref.ShapeError, "3 or 4 channels"),
        (lambda: rgb_to_gray(np.zeros((2, 2, 3), np.int16)), TypeError, "dtype"),
        (lambda: rgb_to_gray(np.zeros((2, 2, 3)), weights="bt2100"), ValueError, "weights"),
        (lambda: rgb_to_ycbcr(np.zeros((2, 2, 3)), standard="smpte"), ValueError, "standard"),
        (lambda: rgb_to_ycbcr(np.zeros((2, 2, 4))), cvref.ShapeError, "3 channels"),
        (lambda: cmyk_to_cmy(np.zeros((2, 2, 3))), cvref.ShapeError, "4 channels"),
        (lambda: gray_to_rgb(np.zeros((2, 2, 3))), cvref.ShapeError, "2-D"),
        (
            lambda: rgb_to_gray(np.zeros((2, 2, 3)), channel_order="grb"),
            ValueError,
            "channel_order",
        ),
    ],
)
def test_bad_input(call, error, fragment):
    with pytest.raises(error) as info:
        call()
    assert fragment in str(info.value)


@given(images(dtypes=("float64",), channels=(3,)))
def test_cie_round_trips(img):
    from cvref.color import (
        lab_to_rgb,
        lab_to_xyz,
        luv_to_xyz,
        rgb_to_lab,
        rgb_to_xyz,
        xyz_to_lab,
        xyz_to_luv,
        xyz_to_rgb,
    )

    xyz = rgb_to_xyz(img)
    np.testing.assert_allclose(xyz_to_rgb(xyz), img, atol=1e-12)
    np.testing.assert_allclose(lab_to_xyz(xyz_to_lab(xyz)), xyz, atol=1e-12)
    np.testing.assert_allclose(luv_to_xyz(xyz_to_luv(xyz)), xyz, atol=1e-12)
    np.testing.assert_allclose(lab_to_rgb(rgb_to_lab(img)), img, atol=1e-10)


@given(st.sampled_from(["D65", "D50"]))
def test_white_maps_to_l100_a0_b0(white):
    from cvref.color import xyz_to_lab, xyz_to_luv
    from cvref.color._cie import white_xyz

    w = white_xyz(white)
    np.testing.assert_allclose(xyz_to_lab(w, white=white), [100, 0, 0], atol=1e-12)
    np.testing.assert_allclose(xyz_to_luv(w, white=white), [100, 0, 0], atol=1e-12)


@given(st.integers(0, 2**32 - 1), st.sampled_from(["CIE 1976", "CIE 2000"]))
def test_delta_e_is_zero_on_identical_colours_and_symmetric(seed, method):
    from cvref.color import delta_e

    rng = np.random.default_rng(seed)
    a = rng.uniform([0, -100, -100], [100, 100, 100], (50, 3))
    b = rng.uniform([0, -100, -100], [100, 100, 100], (50, 3))
    np.testing.assert_array_equal(delta_e(a, a, method=method), 0.0)
    d_ab, d_ba = delta_e(a, b, method=method), delta_e(b, a, method=method)
    assert np.all(d_ab >= 0)
    np.testing.assert_allclose(d_ab, d_ba, rtol=1e-12, atol=1e-12)


@given(images(dtypes=("float64",), channels=(3,)), st.sampled_from([360.0, 1.0, 180.0, 256.0]))
def test_hsv_and_hls_round_trip_floats(img, turn):
    from cvref.color import hls_to_rgb, hsv_to_rgb, rgb_to_hls, rgb_to_hsv

    np.testing.assert_allclose(
        hsv_to_rgb(rgb_to_hsv(img, hue_scale=turn), hue_scale=turn), img, atol=1e-12
    )
    np.testing.assert_allclose(
        hls_to_rgb(rgb_to_hls(img, hue_scale=turn), hue_scale=turn), img, atol=1e-12
    )


@given(images(dtypes=("uint8",), channels=(1,)))
def test_gray_has_no_hue_or_saturation(gray):
    from cvref.color import rgb_to_hls, rgb_to_hsv

    hsv = rgb_to_hsv(gray_to_rgb(gray))
    np.testing.assert_array_equal(hsv[..., 0], 0)
    np.testing.assert_array_equal(hsv[..., 1], 0)
    np.testing.assert_array_equal(hsv[..., 2], gray)
    np.testing.assert_array_equal(rgb_to_hls(gray_to_rgb(gray))[..., 2], 0)


def test_hue_wraps_to_zero_not_a_full_turn():
    from cvref.color import rgb_to_hsv

    # pure red with a touch of blue: hue 359.x degrees rounds to 360 -> wraps to 0
    px = np.array([[[255, 0, 1]]], np.uint8)
    assert int(rgb_to_hsv(px)[0, 0, 0]) in (0, 179)
    h = rgb_to_hsv(np.array([[[1.0, 0.0, 1e-9]]]))[0, 0, 0]
    assert 0 <= h < 360


@given(
    images(dtypes=("uint8", "float64"), channels=(3,)).filter(lambda i: min(i.shape[:2]) >= 2),
    st.sampled_from(["RGGB", "BGGR", "GRBG", "GBRG"]),
)
def test_demosaic_keeps_samples_and_recovers_flat_colour(img, pattern):
    from cvref.color import bayer_mosaic, demosaic

    mosaic = bayer_mosaic(img, pattern=pattern)
    out = demosaic(mosaic, pattern=pattern)
    assert out.shape == img.shape
    assert out.dtype == img.dtype
    np.testing.assert_array_equal(bayer_mosaic(out, pattern=pattern), mosaic)  # samples kept
    flat = np.broadcast_to(img[:1, :1], img.shape).copy()
    np.testing.assert_array_equal(
        demosaic(bayer_mosaic(flat, pattern=pattern), pattern=pattern), flat
    )


@given(images(dtypes=("uint8", "float64"), channels=(3,)))
def test_white_balance_of_a_neutral_scene_is_the_identity(img):
    from cvref.color import white_balance

    gray = np.repeat(img[..., 1:2], 3, axis=-1)
    if gray.max() > 0:
        out = white_balance(gray, method="gray-world")
        if img.dtype == np.uint8:
            np.testing.assert_array_equal(out, gray)
        else:  # the gains are 1 to the last bit
            np.testing.assert_allclose(out, gray, rtol=4.5e-16, atol=0)
    if np.all(img.reshape(-1, 3).max(axis=0) > 0):
        # white patch: every channel's maximum becomes white
        top = 255 if img.dtype == np.uint8 else 1.0
        wp = white_balance(img, method="white-patch")
        np.testing.assert_allclose(wp.reshape(-1, 3).max(axis=0), top, rtol=1e-15)
