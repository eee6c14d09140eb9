"""cvtColor's L*u*v* -> RGB codes (cvref.compat._opencv_luv_inverse) against OpenCV.

float32: bit for bit (every width, out of gamut, NaN/inf). uint8: bit for bit on all 2^24
byte triples (OpenCV's fixed-point tables, X and Z identified).
"""

from __future__ import annotations

import cv2  # an oracle: part of the test extra, never skipped
import numpy as np
import pytest

from cvref._core.errors import ShapeError
from cvref.compat import _opencv_luv_inverse as luv

CODES = (luv.COLOR_Luv2BGR, luv.COLOR_Luv2RGB, luv.COLOR_Luv2LBGR, luv.COLOR_Luv2LRGB)
WIDTHS = (1, 7, 15, 17, 33, 333, 1001)
CHUNK_ROWS = 1024  # 1024 x 4096 pixels = 2^22 per chunk
SPECIALS = np.array(
    [np.nan, np.inf, -np.inf, 0, -0.0, 1e30, -1e30, 1e-30, 8, 100, 3e38, -3e38, 1e-45], np.float32
)


def _same(got, want):
    assert got.dtype == want.dtype
    assert got.shape == want.shape
    return np.array_equal(got, want, equal_nan=True)


@pytest.fixture(scope="module")
def every_triple():
    v = np.arange(2**24, dtype=np.uint32)
    luv8 = np.stack([(v >> 16) & 255, (v >> 8) & 255, v & 255], axis=-1).astype(np.uint8)
    return luv8.reshape(4096, 4096, 3)


def test_codes_match_cv2():
    for name in luv.__all__:
        if name.startswith("COLOR_"):
            assert getattr(luv, name) == getattr(cv2, name), name
    assert set(luv.CODES) == set(CODES)


@pytest.mark.parametrize("dtype", [np.uint16, np.float64, np.int8])
def test_rejected_dtypes(dtype):
    img = np.zeros((2, 2, 3), dtype)
    with pytest.raises(cv2.error):
        cv2.cvtColor(img, luv.COLOR_Luv2RGB)
    with pytest.raises(TypeError, match="img"):
        luv.luv_inverse(img, luv.COLOR_Luv2RGB)


@pytest.mark.parametrize("shape", [(2, 2), (2, 2, 4), (0, 2, 3), (2, 2, 3, 1)])
def test_rejected_shapes(shape):
    with pytest.raises(ShapeError, match="img"):
        luv.luv_inverse(np.zeros(shape, np.float32), luv.COLOR_Luv2RGB)


def test_rejected_code():
    with pytest.raises(ValueError, match="code"):
        luv.luv_inverse(np.zeros((1, 1, 3), np.float32), 57)


@pytest.mark.parametrize("dst_cn", [-1, 0, 1, 2, 3, 4, 5])
@pytest.mark.parametrize("dtype", [np.uint8, np.float32])
def test_dst_cn(dst_cn, dtype):
    img = np.random.default_rng(dst_cn + 5).integers(0, 100, (3, 9, 3)).astype(dtype)
    if dst_cn in (1, 2, 5):
        with pytest.raises(cv2.error):
            cv2.cvtColor(img, luv.COLOR_Luv2BGR, dstCn=dst_cn)
        with pytest.raises(ValueError, match="dst_cn"):
            luv.luv_inverse(img, luv.COLOR_Luv2BGR, dst_cn)
        return
    want = cv2.cvtColor(img, luv.COLOR_Luv2BGR, dstCn=dst_cn)
    got = luv.luv_inverse(img, luv.COLOR_Luv2BGR, dst_cn)
    assert _same(got, want)


# 32F: exact. Widths 1..1001 exercise the 8-pixel blocks and the W % 8 tail.
@pytest.mark.parametrize("code", CODES)
@pytest.mark.parametrize(
    ("low", "high"),
    [
        ((0, -134, -140), (100, 220, 122)),  # the 8-bit ranges
        ((-10, -200, -200), (110, 300, 200)),  # out of gamut
        ((-1000, -1e4, -1e4), (1000, 1e4, 1e4)),  # far out
        ((0, -1, -1), (0.5, 1, 1)),  # near black: vp clipped at +-0.25
    ],
    ids=["8bit-range", "out-of-gamut", "huge", "near-black"],
)
def test_float_exact(code, low, high):
    rng = np.random.default_rng(code)
    for width in WIDTHS:
        img = rng.uniform(low, high, (9, width, 3)).astype(np.float32)
        assert _same(luv.luv_inverse(img, code), cv2.cvtColor(img, code)), width


@pytest.mark.parametrize("code", CODES)
def test_float_special_values(code):
    """NaN (0 in the blocks, 1 in the tail), +-inf, signed zeros, huge and tiny values."""
    rng = np.random.default_rng(200 + code)
    for width in (*WIDTHS, 8, 16):
        img = rng.uniform((-10, -200, -200), (110, 300, 200), (20, width, 3)).astype(np.float32)
        mask = rng.random(img.shape) < 0.3
        img[mask] = rng.choice(SPECIALS, int(mask.sum()))
        assert _same(luv.luv_inverse(img, code), cv2.cvtColor(img, code)), width
    grid = np.stack(np.meshgrid(SPECIALS, SPECIALS, SPECIALS, indexing="ij"), -1).reshape(-1, 3)
    for img in (grid[: len(grid) // 8 * 8].reshape(1, -1, 3), grid.reshape(-1, 1, 3)):
        assert _same(luv.luv_inverse(img, code), cv2.cvtColor(img, code))


def test_float_roi_view():
    """The block/tail split follows the width of a column-sliced view."""
    img = np.random.default_rng(3).uniform((0, -134, -140), (100, 220, 122), (5, 64, 3))
    view = img.astype(np.float32)[:, 3:44]
    for code in CODES:
        assert _same(luv.luv_inverse(view, code), cv2.cvtColor(view, code))


# 8U: OpenCV's fixed point, bit for bit. Tables Y = RHE(2**14 Y) (by L8, double), up =
# RHE(144 (u + 13 L u'n)) (by L8, u8) and vp = RHE(2**24 clip(0.25 / (v + 13 L v'n), +-0.25))
# (by L8, v8), both in float32; X = (Y ((up vp) >> 14)) >> 14; Z computed 255 times too
# large, zp = (15600 L8 16 vp - 85 up vp) >> 14, zm = (Y (zp - 5 255 2**14)) >> 14,
# Z = (zm >> 8) + (zm >> 16); X and Z clipped to [0, 32768]. Exact on all 2^24 byte triples
# for every code (OpenCV 5.1.0; the previous model with a fitted Z reached 99.41 / 99.59%).
@pytest.mark.parametrize("code", CODES)
def test_uint8_every_triple(every_triple, code):
    for start in range(0, every_triple.shape[0], CHUNK_ROWS):
        chunk = every_triple[start : start + CHUNK_ROWS]
        got, want = luv.luv_inverse(chunk, code), cv2.cvtColor(chunk, code)
        assert got.dtype == want.dtype == np.uint8
        assert got.shape == want.shape
        bad = np.argwhere((got != want).any(axis=-1))
        assert bad.size == 0, (
            len(bad),
            chunk[tuple(bad[0])],
            got[tuple(bad[0])],
            want[tuple(bad[0])],
        )


def test_uint8_white_black_and_width():
    """Exact on the grey end points; no row-width dependence (same pixels, any width)."""
    ends = np.array([[[255, 96, 136], [0, 96, 136], [0, 0, 0], [255, 255, 255]]], np.uint8)
    for code in CODES:
        assert np.array_equal(luv.luv_inverse(ends, code), cv2.cvtColor(ends, code))
    row = np.random.default_rng(9).integers(0, 256, (1, 64, 3)).astype(np.uint8)
    full = cv2.cvtColor(row, luv.COLOR_Luv2RGB)
    for width in WIDTHS[:5]:
        part = row[:, :width].copy()
        assert np.array_equal(cv2.cvtColor(part, luv.COLOR_Luv2RGB), full[:, :width])
        assert np.array_equal(
            luv.luv_inverse(part, luv.COLOR_Luv2RGB),
            luv.luv_inverse(row, luv.COLOR_Luv2RGB)[:, :width],
        )


def test_uint8_roi_view_and_alpha():
    """Column-sliced (non-contiguous) 8-bit views and dstCn=4, every code."""
    img = np.random.default_rng(11).integers(0, 256, (5, 50, 3)).astype(np.uint8)
    view = img[:, 3:44]
    for code in CODES:
        assert _same(luv.luv_inverse(view, code), cv2.cvtColor(view, code))
        assert _same(luv.luv_inverse(view, code, 4), cv2.cvtColor(view, code, dstCn=4))
