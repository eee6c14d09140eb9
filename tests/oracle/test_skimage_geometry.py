"""What the registry cannot express about `cvref.compat.skimage`'s geometry: errors,
output dtypes, the transform objects' algebra and the cases not emulated."""

from __future__ import annotations

import numpy as np
import pytest

from cvref.compat import skimage as ours

transform = pytest.importorskip("skimage.transform")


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
    with pytest.raises(NotImplementedError, match="anti_aliasing=False"):
        ours.resize(img, (4, 4))
    with pytest.raises(ValueError, match="mode"):
        ours.warp(img, np.eye(3), mode="mirror")


def test_rotate_resize_shape():
    img = np.zeros((120, 160))
    assert ours.rotate(img, 30, resize=True).shape == transform.rotate(img, 30, resize=True).shape


def test_rescale_scales_the_channel_axis_without_channel_axis():
    img = np.zeros((100, 120, 3))
    assert ours.rescale(img, 0.5, anti_aliasing=False).shape == (50, 60, 2)
