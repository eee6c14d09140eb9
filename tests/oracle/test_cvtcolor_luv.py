"""cvtColor's L*u*v* codes (cvref.compat._opencv_luv) against OpenCV.

The forward codes are bit-exact (8U on every colour, 32F at every width tested, NaN and
infinities included). The inverse codes are tested in ``test_cvtcolor_luv_inverse.py``.
"""

from __future__ import annotations

import cv2  # an oracle: part of the test extra, never skipped
import numpy as np
import pytest

from cvref._core.errors import ShapeError
from cvref.compat import _opencv_luv as luv

WIDTHS = (1, 7, 15, 17, 33, 333, 1001)
CHUNK_ROWS = 1024  # 1024 x 4096 pixels = 2^22 per chunk


@pytest.fixture(scope="module")
def every_triple():
    v = np.arange(2**24, dtype=np.uint32)
    rgb = np.stack([(v >> 16) & 255, (v >> 8) & 255, v & 255], axis=-1).astype(np.uint8)
    return rgb.reshape(4096, 4096, 3)


def _compare_all(triples, code):
    """(fraction of exact values per channel, fraction of exact pixels, max |d|)."""
    exact = np.zeros(3)
    pixels = 0
    worst = 0
    for start in range(0, triples.shape[0], CHUNK_ROWS):
        chunk = triples[start : start + CHUNK_ROWS]
        got, want = luv.cvt_luv(chunk, code), cv2.cvtColor(chunk, code)
        assert got.dtype == want.dtype
        assert got.shape == want.shape
        d = np.abs(got.astype(np.int16) - want)
        exact += (d == 0).sum(axis=(0, 1))
        pixels += int((d.max(axis=-1) == 0).sum())
        worst = max(worst, int(d.max()))
    return exact / 2**24, pixels / 2**24, worst


def test_codes_match_cv2():
    for name in luv.__all__:
        if name.startswith("COLOR_"):
            assert getattr(luv, name) == getattr(cv2, name), name
    assert set(luv.CODES) == {50, 51, 58, 59, 76, 77, 80, 81}


@pytest.mark.parametrize("dtype", [np.uint16, np.float64, np.int8])
@pytest.mark.parametrize("code", [50, 59])
def test_rejected_dtypes(dtype, code):
    img = np.zeros((2, 2, 3), dtype)
    with pytest.raises(cv2.error):
        cv2.cvtColor(img, code)
    with pytest.raises(TypeError):
        luv.cvt_luv(img, code)


@pytest.mark.parametrize("code", [50, 77])
def test_rejected_channels(code):
    img = np.zeros((2, 2, 2), np.uint8)
    with pytest.raises(cv2.error):
        cv2.cvtColor(img, code)
    with pytest.raises(ShapeError):
        luv.cvt_luv(img, code)


# 8U forward, sRGB codes: the 33^3 k/32 table (L plane = Lab's, u/v float32 + 4 fixes),
# byte c at c/256 of the grid; linear codes: the 32F path on c/255, scaled and rounded.
@pytest.mark.parametrize("code", [50, 51, 76, 77])
def test_forward8_every_colour(every_triple, code):
    exact, pixels, worst = _compare_all(every_triple, code)
    assert worst == 0, (exact, pixels)


@pytest.mark.parametrize("code", [50, 51, 76, 77])
@pytest.mark.parametrize("channels", [3, 4])
def test_forward8_widths(code, channels):
    rng = np.random.default_rng(code + channels)
    for width in WIDTHS:
        img = rng.integers(0, 256, (31, width, channels), dtype=np.uint8)
        np.testing.assert_array_equal(luv.cvt_luv(img, code), cv2.cvtColor(img, code))
    roi = rng.integers(0, 256, (20, 50, channels), dtype=np.uint8)[2:-2, 3:-4]
    np.testing.assert_array_equal(luv.cvt_luv(roi, code), cv2.cvtColor(roi, code))


@pytest.mark.parametrize("code", [50, 51, 76, 77])
@pytest.mark.parametrize(
    ("low", "high"), [(0.0, 1.0), (-0.5, 1.5), (0.0, 0.03), (0.95, 1.05)], ids=str
)
@pytest.mark.parametrize("channels", [3, 4])
def test_forward32(code, low, high, channels):
    rng = np.random.default_rng(code)
    for width in (*WIDTHS, 2, 3, 4, 5, 6, 8, 9, 16):
        img = rng.uniform(low, high, (9, width, channels)).astype(np.float32)
        got, want = luv.cvt_luv(img, code), cv2.cvtColor(img, code)
        assert got.dtype == want.dtype == np.float32
        np.testing.assert_array_equal(got, want)
    roi = rng.uniform(low, high, (20, 50, channels)).astype(np.float32)[2:-2, 3:-4]
    np.testing.assert_array_equal(luv.cvt_luv(roi, code), cv2.cvtColor(roi, code))


@pytest.mark.parametrize("code", [50, 51, 76, 77])
def test_forward32_non_finite(code):
    rng = np.random.default_rng(200 + code)
    for width in (5, 13, 64):
        img = rng.uniform(0, 1, (40, width, 3)).astype(np.float32)
        mask = rng.random(img.shape) < 0.2
        img[mask] = rng.choice(np.array([np.nan, np.inf, -np.inf], np.float32), mask.sum())
        np.testing.assert_array_equal(luv.cvt_luv(img, code), cv2.cvtColor(img, code))
