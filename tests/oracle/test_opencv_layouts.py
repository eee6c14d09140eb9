"""The OpenCV profile on arrays that are not plain (H, W[, C]) C-ordered images: an
(H, W, 1) array is a one-channel Mat, and views give what cv2 gives on them."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from cvref.compat import opencv as cvc
from tests.oracle._cv2 import cv2_ipp

A = np.arange(48, dtype=np.uint8).reshape(6, 8, 1) * 5
B = A[::-1].copy()
TABLE = (255 - np.arange(256)).astype(np.uint8)

CALLS = {
    "add": lambda m: m.add(A, B),
    "add plane": lambda m: m.add(A, B[..., 0]),
    "subtract scalar": lambda m: m.subtract(A, 3),
    "multiply": lambda m: m.multiply(A, B, scale=0.01),
    "addWeighted": lambda m: m.addWeighted(A, 0.3, B, 0.7, 1),
    "bitwise_not": lambda m: m.bitwise_not(A),
    "normalize": lambda m: m.normalize(A, None, 0, 200, m.NORM_MINMAX),
    "convertScaleAbs": lambda m: m.convertScaleAbs(A, alpha=1.5, beta=-20),
    "LUT": lambda m: m.LUT(A, TABLE),
    "flip": lambda m: m.flip(A, -1),
    "rotate": lambda m: m.rotate(A, m.ROTATE_90_CLOCKWISE),
    "resize": lambda m: m.resize(A, (5, 3), interpolation=m.INTER_LINEAR),
    "resize nearest": lambda m: m.resize(A, (11, 9), interpolation=m.INTER_NEAREST),
    "equalizeHist": lambda m: m.equalizeHist(A),
    "warpAffine": lambda m: m.warpAffine(A, np.array([[1, 0.1, 0.5], [0, 1, 0.25]]), (8, 6)),
}


@pytest.mark.parametrize("name", CALLS)
def test_one_channel_axis_gives_cv2s_shape_and_values(name):
    with cv2_ipp(False):
        want = CALLS[name](cv2)
        got = CALLS[name](cvc)
    assert got.shape == want.shape
    np.testing.assert_array_equal(got, want)


def _views(a: np.ndarray) -> dict[str, np.ndarray]:
    return {
        "reversed rows": a[::-1].copy()[::-1],  # cv2 copies it: one continuous row
        "column step": np.repeat(a, 2, axis=1)[:, ::2],
        "region of interest": np.pad(a, ((0, 0), (0, 5)))[:, : a.shape[1]],  # row by row
    }


@pytest.mark.parametrize("dtype", ["uint8", "float32", "float64"])
@pytest.mark.parametrize("view", ["reversed rows", "column step", "region of interest"])
def test_views_give_cv2s_values(dtype, view):
    # reversed views used to be treated as separate rows (a 1-ulp difference in addWeighted)
    rng = np.random.default_rng(7)
    a = (rng.random((6, 13)) * 200).astype(dtype)
    v = _views(a)[view]
    for name, call in {
        "addWeighted": lambda m: m.addWeighted(v, 0.3, v, 0.7, 1),
        "convertScaleAbs": lambda m: m.convertScaleAbs(v, alpha=1.3, beta=-7),
        "multiply": lambda m: m.multiply(v, v, scale=0.01),
    }.items():
        np.testing.assert_array_equal(call(cvc), call(cv2), err_msg=name)


@pytest.mark.parametrize("code", [0, 1, 2, 3, 4, 5, 6, 7, 10, 11, 36, 37, 82, 83])
@pytest.mark.parametrize("channels", [3, 4])
def test_cvtcolor_takes_three_or_four_source_channels_like_cv2(code, channels):
    # OpenCV accepts BGR or BGRA for every code from BGR(A)/RGB(A), whatever its name
    rng = np.random.default_rng(code)
    for dtype, top in (("uint8", 256), ("uint16", 65536), ("float32", 1.2)):
        for width in (3, 8, 17, 65):
            x = (rng.random((5, width, channels)) * top).astype(dtype)
            for ipp in (True, False):
                with cv2_ipp(ipp):
                    want = cv2.cvtColor(x, code)
                got = cvc.cvtColor(x, code, ipp=ipp)
                assert got.shape == want.shape
                np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("code", [0, 4, 5, 8, 9])
def test_cvtcolor_rejects_float64_swaps_like_cv2(code):
    x = np.zeros((4, 4) if code in (8, 9) else (4, 4, 3))
    with pytest.raises(cv2.error):
        cv2.cvtColor(x, code)
    with pytest.raises(TypeError, match="float64"):
        cvc.cvtColor(x, code)


def test_point_maps_take_any_grid_and_channel_count_like_cv2():
    rng = np.random.default_rng(11)
    grid = rng.random((4, 6, 2)).astype(np.float32)  # (H, W, 2), not only (N, 1, 2)
    h = np.array([[1, 0.1, 2], [0.05, 1, 3], [0.001, 0.002, 1]])
    np.testing.assert_array_equal(
        cvc.perspectiveTransform(grid, h), cv2.perspectiveTransform(grid, h)
    )
    x = (rng.random((3, 5, 6)) * 255).astype(np.uint8)  # 6 channels to 8
    m = rng.random((8, 7)) * 0.3
    want, got = cv2.transform(x, m), cvc.transform(x, m)
    assert got.shape == want.shape == (3, 5, 8)
    assert np.abs(got.astype(int) - want.astype(int)).max() <= 1  # the uint8 entry's tier


@pytest.mark.parametrize("code", [0, 1, 2, 3, 4, 5])
def test_channel_order_codes_replicate_a_gray_src_like_cv2(code):
    # OpenCV takes a one-channel src for BGR2RGB and friends and replicates it
    rng = np.random.default_rng(code)
    for dtype, top in (("uint8", 256), ("uint16", 65536), ("float32", 1.5)):
        for shape in ((5, 7), (5, 7, 1)):
            x = (rng.random(shape) * top).astype(dtype)
            want = cv2.cvtColor(x, code)
            got = cvc.cvtColor(x, code)
            assert got.shape == want.shape
            np.testing.assert_array_equal(got, want)
