"""OpenCV warps: every destination width for fixed matrices, measured residuals, errors."""

from __future__ import annotations

import cv2  # an oracle: part of the test extra, never skipped
import numpy as np
import pytest

from cvref.compat import opencv as cvc
from tests.oracle._cv2 import cv2_ipp

WIDTHS = range(1, 71)


def _no_ipp(fn, *args, **kwargs):
    with cv2_ipp(False):
        return fn(*args, **kwargs)


def _source(dtype, channels, rng, shape=(23, 29)):
    full = (*shape, channels) if channels > 1 else shape
    if dtype == "float32":
        return rng.uniform(0, 255, full).astype(np.float32)
    return rng.integers(0, np.iinfo(dtype).max + 1, full).astype(dtype)


@pytest.mark.parametrize("kind", ["affine", "perspective"])
@pytest.mark.parametrize(
    ("dtype", "channels", "flags"),
    [
        ("uint8", 1, cvc.INTER_LINEAR),
        ("uint8", 3, cvc.INTER_NEAREST),
        ("float32", 1, cvc.INTER_LINEAR),
        ("uint16", 4, cvc.INTER_LINEAR),
        ("float32", 3, cvc.INTER_CUBIC),
        ("float32", 1, cvc.INTER_CUBIC),
        ("uint8", 2, cvc.INTER_LINEAR),  # legacy fixed point
    ],
)
def test_every_width_with_ipp_off(kind, dtype, channels, flags):
    """The vector body (16 pixels), the W % 16 scalar tail and cubic's 8-pixel batches."""
    rng = np.random.default_rng(channels + flags)
    img = _source(dtype, channels, rng)
    m = cv2.getRotationMatrix2D((14.0, 11.0), 23.0, 1.1)
    m[:, 2] += (3.3, -2.1)
    if kind == "perspective":
        m = np.vstack([m, [1e-3, -2e-3, 1.0]])
    ours, theirs = (cvc.warpAffine, cv2.warpAffine)
    if kind == "perspective":
        ours, theirs = (cvc.warpPerspective, cv2.warpPerspective)
    for width in WIDTHS:
        for border in (cvc.BORDER_CONSTANT, cvc.BORDER_REFLECT_101):
            kw = {"flags": flags, "borderMode": border, "borderValue": (7, 8, 9, 10)}
            want = _no_ipp(theirs, img, m, (width, 9), **kw)
            got = ours(img, m, (width, 9), ipp=False, **kw)
            assert got.dtype == want.dtype
            assert np.array_equal(got, want), (width, border)


def test_cubic_transparent_takes_the_batch_start_destination_value():
    """Cubic BORDER_TRANSPARENT: outside taps read the destination at the batch's first
    pixel; the W % 8 tail is always written."""
    img = np.full((20, 20), 1000, np.float32)
    for width in (5, 14, 27, 44):
        dst = np.arange(3 * width, dtype=np.float32).reshape(3, width) + 1
        m = np.array([[1.0, 0, -18.5], [0, 1, 0]])
        kw = {"flags": cvc.INTER_CUBIC, "borderMode": cvc.BORDER_TRANSPARENT}
        want = _no_ipp(cv2.warpAffine, img, m, (width, 3), dst=dst.copy(), **kw)
        got = cvc.warpAffine(img, m, (width, 3), dst=dst.copy(), ipp=False, **kw)
        assert np.array_equal(got, want), width


def test_dst_is_filled_and_returned():
    img = np.arange(12, dtype=np.uint8).reshape(3, 4)
    dst = np.zeros((3, 4), np.uint8)
    out = cvc.warpAffine(img, np.eye(2, 3), (4, 3), dst=dst, ipp=False)
    assert out is dst
    assert np.array_equal(dst, img)


_REF_CASES = [("float64", 1), ("float64", 2), ("float64", 3), ("float64", 4)]
_REF_CASES += [("float32", 2), ("uint8", 2), ("uint16", 2)]


def _ref_source(dtype, channels, rng, shape):
    if dtype == "float64":
        full = (*shape, channels) if channels > 1 else shape
        return rng.uniform(-300, 300, full)
    return _source(dtype, channels, rng, shape)


@pytest.mark.parametrize(("dtype", "channels"), _REF_CASES)
@pytest.mark.parametrize("border", [0, 1, 2, 3, 4, 5])
def test_cubic_reference_routine_exact(dtype, channels, border):
    """2-channel and float64 INTER_CUBIC run OpenCV's scalar reference routine: float32
    weights, per-row FMA chains whose first fusion depends on (dtype, channels, border,
    channel, row) for windows that leave the image, float64 work for float64."""
    rng = np.random.default_rng(channels * 7 + border)
    img = _ref_source(dtype, channels, rng, (13, 9))
    m = cv2.getRotationMatrix2D((4.0, 6.0), 31.0, 0.9)
    m[:, 2] += (1.7, -2.3)
    dst = _ref_source(dtype, channels, rng, (21, 23))
    kw = {"flags": cvc.INTER_CUBIC, "borderMode": border, "borderValue": (7.25, 8.5, 9.1, 10)}
    for ours, theirs, mat in (
        (cvc.warpAffine, cv2.warpAffine, m),
        (cvc.warpPerspective, cv2.warpPerspective, np.vstack([m, [2e-3, -3e-3, 1.0]])),
    ):
        want = _no_ipp(theirs, img, mat, (23, 21), dst=dst.copy(), **kw)
        got = ours(img, mat, (23, 21), dst=dst.copy(), ipp=False, **kw)
        assert np.array_equal(got, want), ours.__name__
    mx = rng.uniform(-5, 14, (21, 23)).astype(np.float32)
    my = rng.uniform(-5, 18, (21, 23)).astype(np.float32)
    kw = {"borderMode": border, "borderValue": (7.25, 8.5, 9.1, 10)}
    want = cv2.remap(img, mx, my, cv2.INTER_CUBIC, dst=dst.copy(), **kw)
    got = cvc.remap(img, mx, my, cvc.INTER_CUBIC, dst=dst.copy(), **kw)
    assert np.array_equal(got, want), "remap"


@pytest.mark.parametrize("border", [2, 3, 4])
def test_cubic_reference_routine_uint8_row_order(border):
    """uint8 2-channel, REFLECT / WRAP / REFLECT_101, a window leaving the image: rows 0
    and 1 fuse p1 w1 (not p0 w0) first. A crafted pixel whose sum lands within a float32
    ulp of 69.5 tells the orders apart (random data almost never does)."""
    row = {cvc.BORDER_REFLECT: 2, cvc.BORDER_WRAP: 9, cvc.BORDER_REFLECT_101: 3}[border]
    img = np.zeros((12, 12, 2), np.uint8)  # window rows -4..-1: `row` is the second
    img[row, 3, 1], img[row, 4, 1] = 175, 137
    mx = np.array([[4.1455364]], np.float32)
    my = np.array([[-2.5]], np.float32)
    want = cv2.remap(img, mx, my, cv2.INTER_CUBIC, borderMode=border)
    got = cvc.remap(img, mx, my, cvc.INTER_CUBIC, borderMode=border)
    assert np.array_equal(got, want)


@pytest.mark.parametrize("dtype", ["uint8", "uint16"])
def test_cubic_reference_routine_nan_coordinates_saturate(dtype):
    """Integer 2-channel cubic: a NaN map position gives the type's maximum (measured),
    except BORDER_CONSTANT (border value) and BORDER_TRANSPARENT (untouched)."""
    img = np.full((9, 11, 2), 100, dtype)
    mx = np.array([[np.nan, 5, np.nan]], np.float32)
    my = np.array([[5, np.nan, np.nan]], np.float32)
    for border in range(6):
        dst = np.full((1, 3, 2), 7, dtype)
        kw = {"borderMode": border, "borderValue": (3, 4)}
        want = cv2.remap(img, mx, my, cv2.INTER_CUBIC, dst=dst.copy(), **kw)
        got = cvc.remap(img, mx, my, cvc.INTER_CUBIC, dst=dst.copy(), **kw)
        assert np.array_equal(got, want), border


@pytest.mark.parametrize("border", range(6))
@pytest.mark.parametrize(("dtype", "channels"), [("uint8", 1), ("uint16", 3), ("float32", 4)])
def test_cubic_nan_map_positions_sample_like_minus_lim(dtype, channels, border):
    # the vector kernel's min/max clamp turns a NaN position into -max(side, 16)
    rng = np.random.default_rng(border)
    img = _source(dtype, channels, rng)
    mx = rng.uniform(-4, 33, (6, 9)).astype(np.float32)
    my = rng.uniform(-4, 27, (6, 9)).astype(np.float32)
    mx[rng.uniform(size=mx.shape) < 0.25] = np.nan
    my[rng.uniform(size=my.shape) < 0.25] = np.nan
    dst = _source(dtype, channels, rng, (6, 9))
    kw = {"borderMode": border, "borderValue": (9, 8, 7, 6)}
    if border == cv2.BORDER_TRANSPARENT:
        kw["dst"] = dst
    want = _no_ipp(cv2.remap, img, mx, my, cv2.INTER_CUBIC, **{**kw, "dst": dst.copy()})
    got = cvc.remap(img, mx, my, cvc.INTER_CUBIC, **{**kw, "dst": dst.copy()})
    np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("border", [cv2.BORDER_CONSTANT, cv2.BORDER_TRANSPARENT])
def test_single_channel_dst_may_carry_a_unit_channel_axis(border):
    rng = np.random.default_rng(1)
    img = rng.integers(0, 256, (10, 12, 1)).astype(np.uint8)
    m = np.array([[1.1, 0.1, -2.0], [0.05, 0.9, 1.0]])
    dst = np.full((3, 4, 1), 77, np.uint8)
    want = _no_ipp(cv2.warpAffine, img, m, (4, 3), dst=dst.copy(), borderMode=border)
    mine = dst.copy()
    got = cvc.warpAffine(img, m, (4, 3), dst=mine, borderMode=border, ipp=False)
    assert got is mine
    assert got.shape == (3, 4, 1)
    np.testing.assert_array_equal(got, want)


def test_remap_fixed_maps_equal_float_maps_on_the_legacy_path():
    rng = np.random.default_rng(5)
    img = _source("uint8", 2, rng)
    mx = rng.uniform(-3, 32, (9, 40)).astype(np.float32)
    my = rng.uniform(-3, 26, (9, 40)).astype(np.float32)
    m1, m2 = cvc.convertMaps(mx, my, cvc.CV_16SC2)
    for inter in (cvc.INTER_LINEAR, cvc.INTER_LANCZOS4, cvc.INTER_NEAREST):
        a = cvc.remap(img, mx, my, inter, borderMode=cvc.BORDER_REFLECT)
        b = cvc.remap(img, m1, m2, inter, borderMode=cvc.BORDER_REFLECT)
        assert np.array_equal(a, cv2.remap(img, mx, my, inter, borderMode=cv2.BORDER_REFLECT))
        assert np.array_equal(b, cv2.remap(img, m1, m2, inter, borderMode=cv2.BORDER_REFLECT))
        # nearest: float maps round half to even, fixed maps half up at 1/32 pixel
        assert np.array_equal(a, b) or inter == cvc.INTER_NEAREST


def test_constants_match_cv2():
    for name in cvc.__all__:
        if name.startswith(("INTER_", "BORDER_", "WARP_", "ROTATE_")) or name in (
            "CV_16SC2",
            "CV_32FC2",
        ):
            assert getattr(cvc, name) == getattr(cv2, name), name


def test_errors_name_the_parameter():
    img = np.zeros((4, 5), np.uint8)
    with pytest.raises(cvc.ShapeError if hasattr(cvc, "ShapeError") else ValueError, match="M"):
        cvc.warpAffine(img, np.eye(3), (5, 4))
    with pytest.raises(ValueError, match="flags"):
        cvc.warpAffine(img, np.eye(2, 3), (5, 4), flags=cvc.INTER_LINEAR_EXACT)
    with pytest.raises(cv2.error):
        cv2.warpAffine(img, np.eye(2, 3), (5, 4), flags=cv2.INTER_LINEAR_EXACT)
    with pytest.raises(ValueError, match="borderMode"):
        cvc.warpAffine(img, np.eye(2, 3), (5, 4), borderMode=7)
    with pytest.raises(ValueError, match="channels"):
        cvc.warpAffine(np.zeros((4, 5, 5), np.uint8), np.eye(2, 3), (5, 4), flags=2)
    with pytest.raises(ValueError, match="dsize"):
        cvc.warpAffine(img, np.eye(2, 3), (-1, 4))
    m1 = np.zeros((2, 2, 2), np.int16)
    with pytest.raises(ValueError, match="map2"):
        cvc.remap(img, m1, None, cvc.INTER_LINEAR)
    with pytest.raises(ValueError, match="map2"):
        cvc.remap(img, np.zeros((2, 2), np.float32), None, cvc.INTER_LINEAR)
    with pytest.raises(ValueError, match="dstmap1type"):
        cvc.convertMaps(np.zeros((2, 2, 2), np.float32), None, 99)
    with pytest.raises(ValueError, match="rotateCode"):
        cvc.rotate(img, 3)
    with pytest.raises(ValueError, match="src"):
        cvc.getAffineTransform(np.zeros((2, 2), np.float32), np.zeros((3, 2), np.float32))
    with pytest.raises(TypeError, match="src"):
        cvc.warpAffine(np.zeros((4, 5), np.int8), np.eye(2, 3), (5, 4))


def test_singular_affine_matrix_samples_the_origin_like_opencv():
    img = np.arange(20, dtype=np.uint8).reshape(4, 5)
    m = np.zeros((2, 3))
    want = _no_ipp(cv2.warpAffine, img, m, (5, 4))
    assert np.array_equal(cvc.warpAffine(img, m, (5, 4), ipp=False), want)
    assert np.array_equal(cvc.invertAffineTransform(m), cv2.invertAffineTransform(m))
