"""What the registry cannot express about `cvref.compat.opencv.resize`: errors, the
copy rule, the fx/fy sampling step, and the `dst` argument, each compared with cv2."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from cvref.compat import opencv as ours
from tests.oracle._cv2 import cv2_ipp


@pytest.fixture(autouse=True)
def _no_ipp():
    with cv2_ipp(False):  # tests that turn IPP on leave it to this fixture to restore
        yield


def _img(shape=(7, 100), dtype=np.uint8, seed=0):
    rng = np.random.default_rng(seed)
    if np.dtype(dtype).kind == "f":
        return rng.uniform(0, 1, shape).astype(dtype)
    return rng.integers(0, 256, shape).astype(dtype)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"dsize": None},  # neither dsize nor factors
        {"dsize": None, "fx": 0.001, "fy": 1.0},  # empty output
        {"dsize": (0, 5)},
        {"dsize": (10, 10), "interpolation": 9},
        {"dsize": (7, 12), "interpolation": 3, "src": np.zeros((12, 12, 5), np.uint8)},
    ],
)
def test_invalid_arguments_raise_where_cv2_does(kwargs):
    kwargs = dict(kwargs)
    img = kwargs.pop("src", _img())
    with pytest.raises(cv2.error):
        cv2.resize(img, **kwargs)
    with pytest.raises((ValueError, TypeError)):
        ours.resize(img, **kwargs)


def test_unsupported_dtype_names_the_parameter():
    with pytest.raises(TypeError, match="src"):
        ours.resize(np.zeros((4, 4), np.int32), (2, 2))


def test_same_size_is_a_copy_even_with_a_factor():
    img = _img()
    out = ours.resize(img, None, fx=1.004, fy=1.0, interpolation=3)
    assert np.array_equal(out, cv2.resize(img, None, fx=1.004, fy=1.0, interpolation=3))
    assert np.array_equal(out, img)
    assert out is not img


@pytest.mark.parametrize("interpolation", [0, 1, 2, 3, 4, 5, 6])
def test_fx_form_samples_with_one_over_fx(interpolation):
    img = _img((100, 100))
    by_factor = ours.resize(img, None, fx=0.333, fy=0.333, interpolation=interpolation)
    by_size = ours.resize(img, (33, 33), interpolation=interpolation)
    ref = cv2.resize(img, None, fx=0.333, fy=0.333, interpolation=interpolation)
    assert np.array_equal(by_factor, ref)
    assert np.array_equal(by_size, cv2.resize(img, (33, 33), interpolation=interpolation))


def test_dst_is_filled_in_place():
    img = _img((10, 12, 3))
    dst = np.zeros((5, 6, 3), np.uint8)
    out = ours.resize(img, (6, 5), dst)
    assert out is dst
    assert np.array_equal(dst, cv2.resize(img, (6, 5)))


@pytest.mark.parametrize("dtype", [np.uint8, np.float32])
def test_full_hd_bilinear_is_exact(dtype):
    img = _img((270, 480, 3), dtype)
    for size in [(320, 180), (960, 540), (1001, 37)]:
        assert np.array_equal(ours.resize(img, size), cv2.resize(img, size))


def test_lanczos_float32_border_weights_are_exact():
    """Impulse columns read each output column's 8 weights; those of sources f < 2
    (taps left of the image) come from the float32 distances f32(a + 3) - k."""
    w = 40
    for dw in (920, 23, 57):
        for j in range(6):
            img = np.zeros((3, w), np.float32)
            img[:, j] = 1
            ref = cv2.resize(img, (dw, 3), interpolation=cv2.INTER_LANCZOS4)
            assert np.array_equal(ours.resize(img, (dw, 3), interpolation=4), ref)
    img = _img((30, 31, 3), np.float32)
    for size in [(97, 5), (5, 97), (250, 250)]:
        ref = cv2.resize(img, size, interpolation=cv2.INTER_LANCZOS4)
        assert np.array_equal(ours.resize(img, size, interpolation=4), ref)


@pytest.mark.parametrize("interpolation", [2, 4])
@pytest.mark.parametrize("width", [8, 13, 21])
def test_uint16_kernel_vertical_order(interpolation, width):
    """uint16 CUBIC sums from the last tap down over whole groups of 8 values of a
    row (from the first tap up for the rest); uint16 LANCZOS4 from the first tap up."""
    rng = np.random.default_rng(0)
    img = rng.integers(0, 65536, (29, width, 3)).astype(np.uint16)
    for size in [(width, 83), (width + 5, 17), (3 * width, 61)]:
        ref = cv2.resize(img, size, interpolation=interpolation)
        assert np.array_equal(ours.resize(img, size, interpolation=interpolation), ref)


def _size_form(rng, h, w, most):
    """(dsize, fx, fy): a random dsize up to `most` a side, or factors (simple ones
    half of the time), drawn as the two forms cv2.resize takes."""
    if rng.random() < 0.5:
        return (int(rng.integers(1, most)), int(rng.integers(1, most))), 0, 0
    simple = [0.25, 1 / 3, 0.5, 2, 3]
    fx, fy = (float(rng.choice([*simple, rng.uniform(0.2, 3)])) for _ in "xy")
    return None, max(fx, 0.51 / w), max(fy, 0.51 / h)


def _random_cases(dtype, n, seed):
    """`n` random (image, dsize, fx, fy) of 1 to 8 channels, both size forms."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        h, w = (int(v) for v in rng.integers(1, 40, 2))
        cn = int(rng.integers(1, 9))
        img = _img((h, w) if cn == 1 else (h, w, cn), dtype, int(rng.integers(1 << 30)))
        yield img, *_size_form(rng, h, w, 70)


@pytest.mark.parametrize("interpolation", [0, 1, 2, 3, 4, 5, 6])
def test_float64_is_exact_for_every_interpolation(interpolation):
    """float64 uses the float32 tables widened to double, double sums (first tap up)."""
    for img, dsize, fx, fy in _random_cases(np.float64, 60, interpolation):
        kw = {"fx": fx, "fy": fy, "interpolation": interpolation}
        try:
            ref = cv2.resize(img, dsize, **kw)
        except cv2.error:  # INTER_AREA: a non-integer downscale of more than 4 channels
            with pytest.raises(ValueError, match="at most 4 channels"):
                ours.resize(img, dsize, **kw)
            continue
        assert np.array_equal(ours.resize(img, dsize, **kw), ref)


@pytest.mark.parametrize("interpolation", [0, 2, 3, 4, 6])
def test_float64_is_native_with_ipp_on_except_linear(interpolation):
    cv2.ipp.setUseIPP(True)
    for img, dsize, fx, fy in _random_cases(np.float64, 30, 10 + interpolation):
        kw = {"fx": fx, "fy": fy, "interpolation": interpolation}
        assert np.array_equal(ours.resize(img, dsize, **kw), cv2.resize(img, dsize, **kw))


@pytest.mark.parametrize("ipp", [False, True])
def test_uint16_linear_exact_is_16_16_fixed_point(ipp):
    """uint16 INTER_LINEAR_EXACT: 16-bit weights, 16.16 then 32.32, half up; never IPP."""
    cv2.ipp.setUseIPP(ipp)
    rng = np.random.default_rng(1)
    for img, dsize, fx, fy in _random_cases(np.uint16, 60, 2):
        img = rng.integers(0, 65536, img.shape).astype(np.uint16)  # the full range
        kw = {"fx": fx, "fy": fy, "interpolation": 5}
        assert np.array_equal(ours.resize(img, dsize, **kw), cv2.resize(img, dsize, **kw))


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.float32, np.float64])
@pytest.mark.parametrize("shape", [(12, 14, 5), (10, 7), (9, 15), (8, 6, 2), (6, 10, 4)])
def test_area_2x2_rounding_and_sum_order(dtype, shape):
    """2x2 cells: half up for 1, 3 or 4 channels (half even otherwise); float32 with 1
    or 4 channels pairs the rows, one channel in groups of 4 whole cells only."""
    img = _img(shape, dtype)
    ref = cv2.resize(img, None, fx=0.5, fy=0.5, interpolation=cv2.INTER_AREA)
    assert np.array_equal(ours.resize(img, None, fx=0.5, fy=0.5, interpolation=3), ref)


@pytest.mark.parametrize("dtype", ["float32", "float64"])
def test_area_shrink_keeps_infinities_where_cv2_does(dtype):
    # the zero-weight padding taps of a non-integer AREA shrink multiplied inf by 0 (NaN)
    rng = np.random.default_rng(3)
    for _ in range(60):  # IPP off (the module's fixture)
        h, w = (int(v) for v in rng.integers(3, 30, 2))
        x = rng.random((h, w)).astype(dtype)
        x.reshape(-1)[rng.integers(0, x.size, 2)] = [np.inf, -np.inf]
        size = (int(rng.integers(1, w + 1)), int(rng.integers(1, h + 1)))
        want = cv2.resize(x, size, interpolation=cv2.INTER_AREA)
        got = ours.resize(x, size, interpolation=cv2.INTER_AREA)
        np.testing.assert_array_equal(got, want)


def _nonfinite_cases(dtype, n, seed):
    """`n` random float images with one or many NaN / +-inf pixels, sides 1 to 12 (one
    side 1 in a third of them), and random sizes in both forms."""
    rng = np.random.default_rng(seed)
    for i in range(n):
        h, w = (int(v) for v in rng.integers(1, 13, 2))
        if i % 3 == 0:
            h, w = (1, w) if i % 2 else (h, 1)
        cn = int(rng.integers(1, 5))
        img = rng.uniform(-1, 2, (h, w) if cn == 1 else (h, w, cn)).astype(dtype)
        flat = img.reshape(-1)
        k = 1 if i % 2 else max(1, flat.size // 4)
        flat[rng.integers(0, flat.size, k)] = rng.choice([np.inf, -np.inf, np.nan], k)
        yield img, *_size_form(rng, h, w, 25)


def _ipp_computes(dtype: type, interpolation: int) -> bool:
    """Intel IPP's own kernel (a tolerance entry in the registry, not bit-exact)."""
    return interpolation in (1, 5) or (interpolation == 2 and dtype == np.float32)


@pytest.mark.parametrize(
    ("dtype", "interpolation", "ipp"),
    [
        (d, i, ipp)
        for d in (np.float32, np.float64)
        for i in range(7)
        for ipp in (False, True)
        if not (ipp and _ipp_computes(d, i))
    ],
)
def test_nonfinite_pixels_spread_as_in_cv2(dtype, interpolation, ipp):
    """NaN and infinities: zero weights multiply too (inf * 0 is NaN), except the one-tap
    LINEAR columns clamped at the right edge, AREA's padding taps and the pixels outside
    integer-factor AREA edge cells. With IPP on only where cvref matches IPP exactly."""
    cv2.ipp.setUseIPP(ipp)  # restored by the module's fixture
    for img, dsize, fx, fy in _nonfinite_cases(dtype, 150, interpolation):
        kw = {"fx": fx, "fy": fy, "interpolation": interpolation}
        want = cv2.resize(img, dsize, **kw)
        np.testing.assert_array_equal(ours.resize(img, dsize, **kw), want)
