"""OpenCV warps: every destination width for fixed matrices, measured residuals, errors."""

from __future__ import annotations

import cv2  # an oracle: part of the test extra, never skipped
import numpy as np
import pytest

from cvref.compat import opencv as cvc

WIDTHS = range(1, 71)


def _no_ipp(fn, *args, **kwargs):
    cv2.ipp.setUseIPP(False)
    try:
        return fn(*args, **kwargs)
    finally:
        cv2.ipp.setUseIPP(True)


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


@pytest.mark.parametrize(("dtype", "channels"), [("float64", 1), ("float64", 3), ("uint8", 2)])
def test_cubic_reference_routine_measured(dtype, channels):
    """2-channel and float64 INTER_CUBIC run OpenCV's scalar reference routine, whose
    float evaluation order is not reproduced: pinned at the measured size."""
    rng = np.random.default_rng(3)
    if dtype == "float64":
        img = rng.uniform(0, 255, (25, 31, channels) if channels > 1 else (25, 31))
    else:
        img = _source(dtype, channels, rng, (25, 31))
    m = cv2.getRotationMatrix2D((15.0, 12.0), 31.0, 0.9)
    want = _no_ipp(cv2.warpAffine, img, m, (37, 21), flags=cv2.INTER_CUBIC)
    got = cvc.warpAffine(img, m, (37, 21), flags=cvc.INTER_CUBIC, ipp=False)
    d = np.abs(got.astype(np.float64) - want)
    assert d.max() <= (4e-5 if dtype == "float64" else 1)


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
