"""The shared rules: validators, the dtype policy, rounding and saturation."""

from __future__ import annotations

import numpy as np
import pytest

import cvref
from cvref._core.dtypes import dtype_range, round_half_even, saturate
from cvref._core.validate import check_image, check_real


def test_round_half_even_ties():
    np.testing.assert_array_equal(
        round_half_even(np.array([0.5, 1.5, 2.5, -0.5, -1.5, -2.5])), [0, 2, 2, -0, -2, -2]
    )


def test_saturate_clips_never_wraps():
    np.testing.assert_array_equal(
        saturate(np.array([-3.0, 255.4, 255.6, 300.0, np.nan]), np.uint8), [0, 255, 255, 255, 0]
    )
    np.testing.assert_array_equal(saturate(np.array([-1, 70000]), np.uint16), [0, 65535])
    np.testing.assert_array_equal(
        saturate(np.array([1.7, -2.7]), np.uint8, rounding="truncate"), [1, 0]
    )
    assert saturate(np.array([1.5]), np.float32).dtype == np.float32


def test_dtype_ranges():
    assert dtype_range(np.uint8) == (0, 255)
    assert dtype_range(np.uint16) == (0, 65535)
    assert dtype_range(np.float64) == (0.0, 1.0)
    with pytest.raises(TypeError, match="dtype must be"):
        dtype_range(np.complex64)


def test_check_image_names_the_parameter_and_the_fix():
    with pytest.raises(
        TypeError, match=r"src must have dtype uint8 or uint16, got float32; convert"
    ):
        check_image(np.zeros((2, 2), np.float32), "src", dtypes=(np.uint8, np.uint16))
    with pytest.raises(cvref.ShapeError, match=r"src must have 3 channel\(s\), got shape \(2, 2\)"):
        check_image(np.zeros((2, 2), np.uint8), "src", channels=3)
    with pytest.raises(cvref.ShapeError, match="at least one pixel"):
        check_image(np.zeros((3, 0, 3), np.uint8))


def test_check_image_returns_the_same_array():
    img = np.zeros((2, 2), np.uint8)
    assert check_image(img) is img


@pytest.mark.parametrize(
    ("value", "error"),
    [
        (True, TypeError),
        ("1", TypeError),
        (float("inf"), ValueError),
        (np.array([1.0, 2.0]), TypeError),
    ],
)
def test_check_real_rejects(value, error):
    with pytest.raises(error, match="gamma"):
        check_real(value, "gamma")


def test_check_real_accepts_numpy_scalars_and_one_element_arrays():
    assert check_real(np.float32(0.5), "x") == 0.5
    assert check_real(np.array([2]), "x") == 2.0
    with pytest.raises(ValueError, match="x must be > 0"):
        check_real(0, "x", positive=True)


def test_errors_are_value_errors():
    assert issubclass(cvref.ShapeError, ValueError)
    assert issubclass(cvref.DegenerateInputError, ValueError)


def test_check_points():
    from cvref._core.validate import check_points

    pts = np.array([[1, 2], [3, 4]], np.int32)
    out = check_points(pts, "src_points", min_count=2)
    assert out.dtype == np.float64
    assert out is not pts
    with pytest.raises(cvref.ShapeError, match=r"src_points needs at least 3 point\(s\), got 2"):
        check_points(pts, "src_points", min_count=3)
    with pytest.raises(ValueError, match="point 1 is"):
        check_points([[0, 0], [np.nan, 1]])
    with pytest.raises(cvref.ShapeError, match=r"\(N, 2\)"):
        check_points(np.zeros((4, 3)))


def test_check_matrix():
    from cvref._core.validate import check_matrix

    assert check_matrix(np.eye(3), invertible=True).shape == (3, 3)
    with pytest.raises(cvref.ShapeError, match="M must be 2x3 or 3x3"):
        check_matrix(np.eye(4), "M", shapes=((2, 3), (3, 3)))
    with pytest.raises(cvref.DegenerateInputError, match="singular"):
        check_matrix([[1, 2, 0], [2, 4, 0]], "M", shapes=((2, 3),), invertible=True)
    with pytest.raises(ValueError, match="finite"):
        check_matrix(np.full((3, 3), np.inf))
