"""What the registry cannot express about `cvref.compat.skimage`'s geometry: errors,
output dtypes, the transform objects' algebra and the cases not emulated."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from skimage import transform

from cvref.compat import skimage as ours


def test_transform_algebra_matches():
    a = dict(scale=(1.2, 0.8), rotation=0.3, shear=(0.2, 0.1), translation=(3, -4))
    t1, t2 = ours.AffineTransform(**a), ours.EuclideanTransform(rotation=-0.7, translation=(1, 2))
    s1, s2 = (
        transform.AffineTransform(**a),
        transform.EuclideanTransform(rotation=-0.7, translation=(1, 2)),
    )
    assert np.array_equal((t1 + t2).params, (s1 + s2).params)
    assert np.array_equal(t1.inverse.params, s1.inverse.params)
    pts = np.array([[0.0, 0.0], [10.0, -3.5]])
    assert np.array_equal(t1(pts), s1(pts))
    assert isinstance(t1.inverse, ours.AffineTransform)


def test_matrix_and_parameters_together_raise():
    with pytest.raises(ValueError):
        transform.AffineTransform(np.eye(3), rotation=0.1)
    with pytest.raises(ValueError):
        ours.AffineTransform(np.eye(3), rotation=0.1)


def test_point_at_infinity_is_not_zero():
    m = np.array([[1.0, 0, 0], [0, 1, 0], [1, 0, 0]])
    pts = np.array([[0.0, 3.0]])
    np.testing.assert_array_equal(
        ours.ProjectiveTransform(m)(pts), transform.ProjectiveTransform(m)(pts)
    )


@pytest.mark.parametrize("order", [0, 1, 3])
@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.float32, np.float64])
def test_warp_output_dtype(order, dtype):
    img = (np.arange(48).reshape(6, 8) % 7).astype(dtype)
    m = np.array([[1.0, 0.1, 0.5], [0.0, 0.9, -0.3], [0, 0, 1]])
    want = transform.warp(img, m, order=order)
    got = ours.warp(img, m, order=order)
    assert got.dtype == want.dtype
    assert got.shape == want.shape


def test_warp_accepts_scikit_image_transforms():
    img = np.linspace(0, 1, 64).reshape(8, 8)
    tf = transform.SimilarityTransform(scale=1.1, rotation=0.2, translation=(1, 2))
    np.testing.assert_allclose(ours.warp(img, tf), transform.warp(img, tf), atol=1e-12)


def test_not_emulated_cases_raise_clearly():
    img = np.zeros((8, 8))
    with pytest.raises(NotImplementedError, match="callable"):
        ours.warp(img, lambda xy: xy)
    with pytest.raises(NotImplementedError, match="order 2"):
        ours.warp(img, np.eye(3), order=2)
    with pytest.raises(NotImplementedError, match="order 3"):
        ours.resize(img, (4, 4), order=3)
    with pytest.raises(ValueError, match="mode"):
        ours.warp(img, np.eye(3), mode="mirror")


def test_rotate_resize_shape():
    img = np.zeros((120, 160))
    assert ours.rotate(img, 30, resize=True).shape == transform.rotate(img, 30, resize=True).shape


def test_rescale_scales_the_channel_axis_without_channel_axis():
    img = np.zeros((100, 120, 3))
    assert ours.rescale(img, 0.5, anti_aliasing=False).shape == (50, 60, 2)


@pytest.mark.parametrize("mode", ["symmetric", "reflect"])
@pytest.mark.parametrize("n", [1, 2, 3, 4, 7])
def test_order0_folds_half_integers_like_scipy(mode, n):
    # A 1-row image sampled at every half-integer (and its neighbouring floats) near
    # both borders, folded once, twice and far out: scipy.ndimage folds the float
    # coordinate with its own arithmetic before rounding half up.
    img = (np.arange(n) * 10 + 5).astype(np.uint8)[None, :]
    ties = np.concatenate([np.arange(-6 * n - 3, 7 * n + 3) + 0.5, [-4000.5, 4001.5]])
    xs = np.concatenate([ties, np.nextafter(ties, -np.inf), np.nextafter(ties, np.inf)])
    for x in xs:
        m = np.array([[0.0, 0.0, x], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        want = transform.warp(img, m, order=0, mode=mode, output_shape=(1, 1))
        got = ours.warp(img, m, order=0, mode=mode, output_shape=(1, 1))
        assert got[0, 0] == want[0, 0], x


@pytest.mark.parametrize("dtype", [np.bool_, np.uint8, np.int8, np.uint16, np.int32, np.float32])
@pytest.mark.parametrize("cval", [-1.5, -0.7, 0.25, 0.49999999999999994, 2.5, 127.5, 300.0])
@pytest.mark.parametrize("clip", [False, True])
def test_order0_cval_cast_and_clip(dtype, cval, clip):
    # integer outputs round cval half away from zero and saturate; clip=True clips
    # order 0 too, widening to cval only when it lies within the output's range.
    img = (np.arange(25).reshape(5, 5) % 7 + 10).astype(dtype)
    m = np.array([[0.9, 0.3, -2.0], [-0.3, 0.9, 1.5], [0, 0, 1]])
    for matrix in (m, np.array([[1.0, 0, 100], [0, 1, 0], [0, 0, 1]])):
        want = transform.warp(img, matrix, order=0, cval=cval, clip=clip)
        got = ours.warp(img, matrix, order=0, cval=cval, clip=clip)
        assert got.dtype == want.dtype
        np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("mode", ["symmetric", "reflect"])
def test_order0_huge_coordinates_give_cval(mode):
    img = np.arange(1, 26, dtype=np.float64).reshape(5, 5)
    m = np.array([[1e20, 0, 0], [0, 1, 0], [0, 0, 1]])
    for clip in (False, True):
        want = transform.warp(img, m, order=0, mode=mode, cval=-3, clip=clip)
        np.testing.assert_array_equal(
            ours.warp(img, m, order=0, mode=mode, cval=-3, clip=clip), want
        )


def test_clip_widens_to_cval_inside_the_output_range():
    # Catmull-Rom undershoots below cval=0 without any pixel equal to it.
    img = np.full((6, 6), 10.0)
    m = np.array([[1.0, 0, -1.5], [0, 1, 0], [0, 0, 1]])
    want = transform.warp(img, m, order=3, cval=0, clip=True)
    np.testing.assert_array_equal(ours.warp(img, m, order=3, cval=0, clip=True), want)


_MODES = ["constant", "edge", "symmetric", "reflect", "wrap"]


@pytest.mark.parametrize("mode", _MODES)
@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.float32, np.float64])
def test_resize_and_rescale_default_anti_aliasing(mode, dtype):
    rng = np.random.default_rng(5)
    img = (rng.random((23, 31, 3)) * (255 if dtype == np.uint8 else 1)).astype(dtype)
    for out in (transform.resize(img, (7, 12), mode=mode), transform.resize(img, (9, 40))):
        assert out.dtype == (np.float32 if dtype == np.float32 else np.float64)
    for args in (((7, 12),), ((9, 40),), ((1, 1),)):
        want = transform.resize(img, *args, mode=mode, cval=0.3)
        got = ours.resize(img, *args, mode=mode, cval=0.3)
        assert got.dtype == want.dtype
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-6)
    for channel_axis in (None, -1):
        want = transform.rescale(img, 0.37, mode=mode, channel_axis=channel_axis)
        got = ours.rescale(img, 0.37, mode=mode, channel_axis=channel_axis)
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-6)


@pytest.mark.parametrize("mode", _MODES)
@pytest.mark.parametrize("n", [1, 2, 3, 9])
def test_anti_aliasing_gaussian_is_scipy_bit_for_bit(mode, n):
    # impulses and random rows, kernels wider than the image included: the Gaussian
    # pass, then order 0 (which picks samples unchanged), equals scikit-image exactly.
    rng = np.random.default_rng(n)
    for img in (np.eye(n, 2 * n + 1), rng.random((n, 3 * n + 2))):
        for sigma in (0.0, 0.124, 0.126, 0.7, 1.1251, 3.3, (0.0, 2.0), (1.5, 0.3)):
            kw = dict(order=0, mode=mode, cval=0.25, anti_aliasing=True)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                want = transform.resize(img, img.shape, anti_aliasing_sigma=sigma, **kw)
                got = ours.resize(img, img.shape, anti_aliasing_sigma=sigma, **kw)
            np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("dtype", [np.uint8, np.int16, np.uint16])
def test_integer_order0_anti_aliasing_truncates_each_pass(dtype):
    rng = np.random.default_rng(9)
    img = rng.integers(0, 200, (17, 23, 3)).astype(dtype)
    for mode in _MODES:
        for sigma in (None, 0.9, (1.2, 0.0, 0.0)):
            kw = dict(order=0, mode=mode, cval=0.3, anti_aliasing=True, anti_aliasing_sigma=sigma)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                want = transform.resize(img, (5, 9), **kw)
                got = ours.resize(img, (5, 9), **kw)
            assert got.dtype == want.dtype
            np.testing.assert_array_equal(got, want)


def test_anti_aliasing_errors_and_warning_match():
    img = np.random.default_rng(1).random((20, 30))
    for kw, exc in (
        (dict(anti_aliasing_sigma=-1.0), ValueError),
        (dict(anti_aliasing_sigma=(1.0, -0.5)), ValueError),
        (dict(anti_aliasing_sigma=np.inf), OverflowError),
    ):
        with pytest.raises(exc) as want:
            transform.resize(img, (10, 15), anti_aliasing=True, **kw)
        with pytest.raises(exc) as got:
            ours.resize(img, (10, 15), anti_aliasing=True, **kw)
        assert str(got.value) == str(want.value)
    with pytest.raises(ValueError, match="boolean"):
        ours.resize(img > 0.5, (10, 15), anti_aliasing=True)
    # a negative sigma is not looked at without anti-aliasing; NaN filters nothing
    assert ours.resize(img, (10, 15), anti_aliasing=False, anti_aliasing_sigma=-1).shape == (10, 15)
    np.testing.assert_array_equal(
        ours.resize(img, (10, 15), anti_aliasing_sigma=np.nan),
        ours.resize(img, (10, 15), anti_aliasing=False),
    )
    for shape, warns in (((10, 30), True), ((10, 29), False), ((10, 31), True)):
        with warnings.catch_warnings(record=True) as want:
            warnings.simplefilter("always")
            transform.resize(img, shape, anti_aliasing=True, anti_aliasing_sigma=(1.0, 1.0))
        with warnings.catch_warnings(record=True) as got:
            warnings.simplefilter("always")
            ours.resize(img, shape, anti_aliasing=True, anti_aliasing_sigma=(1.0, 1.0))
        assert [str(w.message) for w in got] == [str(w.message) for w in want]
        assert bool(got) == warns


def test_anti_aliasing_is_off_when_nothing_is_downsized():
    img = np.random.default_rng(2).random((6, 8))
    np.testing.assert_array_equal(
        ours.resize(img, (12, 8), anti_aliasing_sigma=2.0),
        ours.resize(img, (12, 8), anti_aliasing=False),
    )
