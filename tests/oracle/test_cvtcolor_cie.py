"""cvtColor's XYZ and L*a*b* codes (cvref.compat._opencv_lab) against OpenCV.

8-bit codes (forward and inverse) run on all 2^24 source triples (a 4096 x 4096 image,
in row chunks of 2^21 pixels); 16-bit and float32 codes on random images of many widths,
because OpenCV's float kernels treat a row's last ``W % 4`` (XYZ) or ``W % 8`` (LRGB2Lab)
pixels differently.
"""

from __future__ import annotations

import cv2  # an oracle: part of the test extra, never skipped
import numpy as np
import pytest

from cvref._core.errors import ShapeError
from cvref.compat import _opencv_lab as lab
from tests.oracle._cv2 import cv2_ipp

WIDTHS = (1, 2, 3, 4, 5, 7, 8, 15, 16, 17, 31, 33, 64, 333, 1001)
CHUNK_ROWS = 512  # 2^21 pixels per chunk keeps every process well under 1 GB
FORWARD = [32, 33, 44, 45, 74, 75]
INVERSE_XYZ = [34, 35]
INVERSE_LAB = [56, 57, 78, 79]
NAMES = {
    code: name for name in lab.__all__ if name.startswith("COLOR_") for code in [getattr(lab, name)]
}


def _every_triple(first_row: int) -> np.ndarray:
    v = np.arange(first_row * 4096, (first_row + CHUNK_ROWS) * 4096, dtype=np.uint32)
    rgb = np.stack([(v >> 16) & 255, (v >> 8) & 255, v & 255], axis=-1).astype(np.uint8)
    return rgb.reshape(CHUNK_ROWS, 4096, 3)


def _differences(code: int, chunks) -> tuple[float, float]:
    """(max |d|, fraction of values that differ) of cvt_cie against cv2.cvtColor."""
    worst, differing, total = 0.0, 0, 0
    for src in chunks:
        got, want = lab.cvt_cie(src, code), cv2.cvtColor(src, code)
        assert got.dtype == want.dtype
        assert got.shape == want.shape
        d = np.abs(got.astype(np.float64) - want)
        worst = max(worst, float(d.max()))
        differing += int(np.count_nonzero(d))
        total += d.size
    return worst, differing / total


def _all_chunks():
    return (_every_triple(row) for row in range(0, 4096, CHUNK_ROWS))


def test_code_values_are_opencvs():
    for code, name in NAMES.items():
        assert getattr(cv2, name) == code, name
    assert set(NAMES) == set(lab.CODES)


@pytest.mark.parametrize("code", FORWARD + INVERSE_XYZ + INVERSE_LAB, ids=lambda c: NAMES[c])
def test_8bit_exact_on_every_triple(code):
    assert _differences(code, _all_chunks()) == (0.0, 0.0)


def _random_sources(code: int, dtype: str, channels: int, seed: int):
    rng = np.random.default_rng(seed)
    for width in WIDTHS:
        shape = (max(2, 2000 // width), width)
        if dtype != "float32":
            top = np.iinfo(dtype).max
            yield rng.integers(0, top, (*shape, channels), endpoint=True).astype(dtype)
        elif code in INVERSE_LAB:  # L, a, b well outside the gamut
            planes = [rng.uniform(-20, 120, shape), rng.uniform(-160, 160, shape)]
            planes.append(rng.uniform(-160, 160, shape))
            yield np.stack(planes, -1).astype(np.float32)
        else:
            yield rng.uniform(-0.5, 1.5, (*shape, channels)).astype(np.float32)


CASES = [
    (code, dtype, channels)
    for code, (_, dtypes) in sorted(lab.CODES.items())
    for dtype in dtypes
    for channels in ((3, 4) if code in lab.FOUR_CHANNEL_CODES else (3,))
]
# Measured (max |d|, fraction differing) on these inputs where the model is not exact:
# LRGB2Lab's row tail (the last W % 8 pixels) takes cv::cubeRoot, which is not correctly
# rounded; the model takes the correctly rounded cube root (measured max 1.68e-4, 15.1-15.6%
# of the values; widths divisible by 8 are exact). Everything else is exact, the float
# Lab -> RGB codes included.
FLOAT_BOUNDS = {
    74: (1.7e-4, 0.16),
    75: (1.7e-4, 0.16),
}


@pytest.mark.parametrize(
    ("code", "dtype", "channels"),
    CASES,
    ids=[f"{NAMES[c]}-{d}-{n}ch" for c, d, n in CASES],
)
def test_random_images_of_many_widths(code, dtype, channels):
    worst, fraction = _differences(code, _random_sources(code, dtype, channels, seed=code))
    if dtype == "float32" and code in FLOAT_BOUNDS:
        max_d, max_fraction = FLOAT_BOUNDS[code]
        assert worst <= max_d
        assert fraction <= max_fraction
    else:
        assert (worst, fraction) == (0.0, 0.0)


@pytest.mark.parametrize("code", [74, 75, *INVERSE_LAB], ids=lambda c: NAMES[c])
def test_float_lab_vector_blocks_are_exact(code):
    """Rows of a multiple of 8 pixels are all vector blocks (cube-root and sRGB splines):
    exact on random values, near black (the linear segment and its kink), near white."""
    rng = np.random.default_rng(7)
    if code in INVERSE_LAB:
        planes = [rng.uniform(-20, 120, (64, 512)), rng.uniform(-160, 160, (2, 64, 512))]
        sources = [np.stack([planes[0], *planes[1]], -1)]
        near_black = [rng.uniform(0, 12, (64, 512)), *rng.uniform(-3, 3, (2, 64, 512))]
        sources.append(np.stack(near_black, -1))
    else:
        ranges = ((-0.2, 1.2), (0, 0.05), (0.97, 1.01))
        sources = [rng.uniform(lo, hi, (64, 512, 3)) for lo, hi in ranges]
    for src in sources:
        src = src.astype(np.float32)
        assert np.array_equal(lab.cvt_cie(src, code), cv2.cvtColor(src, code))


@pytest.mark.parametrize("code", [45, 57, 79], ids=lambda c: NAMES[c])
def test_float_nan_and_infinity_as_opencv(code):
    """NaN clips to 1 (0 in the vector blocks of the sRGB forward LUT path); W = 12 has
    one 8-pixel block and a 4-pixel tail."""
    values = [np.nan, np.inf, -np.inf, 0.0, -0.0, 0.5, 50.0, 1e30]
    grid = np.array(np.meshgrid(values, values, values), np.float32).reshape(3, -1).T
    src = np.concatenate([grid, grid[:88]]).reshape(-1, 12, 3)
    if code == 45:
        src = src / np.float32(100)
    with np.errstate(invalid="ignore", over="ignore"):
        got, want = lab.cvt_cie(src, code), cv2.cvtColor(src, code)
    assert np.array_equal(got, want, equal_nan=True)


@pytest.mark.parametrize("code", INVERSE_XYZ + INVERSE_LAB, ids=lambda c: NAMES[c])
def test_dst_cn_appends_opaque_alpha(code):
    rng = np.random.default_rng(8)
    for src in (
        rng.integers(0, 256, (3, 9, 3)).astype(np.uint8),
        rng.uniform(0, 1, (3, 9, 3)).astype(np.float32),
    ):
        for dst_cn in (-1, 0, 3, 4):
            got = lab.cvt_cie(src, code, dst_cn=dst_cn)
            want = cv2.cvtColor(src, code, dstCn=dst_cn)
            assert got.shape == want.shape
            assert np.array_equal(got[..., 3:], want[..., 3:])
            assert np.abs(got[..., :3].astype(np.float64) - want[..., :3]).max() <= 1e-4
        for dst_cn in (1, 2, 5):
            with pytest.raises(cv2.error):
                cv2.cvtColor(src, code, dstCn=dst_cn)
            with pytest.raises(ValueError, match="dst_cn"):
                lab.cvt_cie(src, code, dst_cn=dst_cn)


def test_dst_cn_is_ignored_by_forward_codes():
    src = np.full((2, 3, 3), 100, np.uint8)
    for code in FORWARD:
        assert cv2.cvtColor(src, code, dstCn=4).shape == (2, 3, 3)
        assert np.array_equal(lab.cvt_cie(src, code, dst_cn=4), cv2.cvtColor(src, code, dstCn=4))


@pytest.mark.parametrize("code", [33, 35, 45], ids=lambda c: NAMES[c])
def test_row_roi_views_follow_the_roi_width(code):
    rng = np.random.default_rng(4)
    wide = rng.uniform(-0.5, 1.5, (40, 60, 3)).astype(np.float32)
    for width in (1, 7, 15, 17, 33):
        view = wide[:, 3 : 3 + width]
        assert np.array_equal(lab.cvt_cie(view, code), cv2.cvtColor(view, code))


def test_ipp_switch_changes_nothing():
    """IPP is not used for these codes: OpenCV gives the same pixels with it off."""
    rng = np.random.default_rng(6)
    x8 = rng.integers(0, 256, (64, 333, 3)).astype(np.uint8)
    x32 = rng.uniform(-0.5, 1.5, (64, 333, 3)).astype(np.float32)
    for code in FORWARD + INVERSE_XYZ + INVERSE_LAB:
        for src in (x8, x32):
            with_ipp = cv2.cvtColor(src, code)
            with cv2_ipp(False):
                without_ipp = cv2.cvtColor(src, code)
            assert np.array_equal(with_ipp, without_ipp), code
    assert cv2.ipp.useIPP()


@pytest.mark.parametrize("code", sorted(lab.CODES), ids=lambda c: NAMES[c])
def test_rejects_what_opencv_rejects(code):
    _, dtypes = lab.CODES[code]
    for dtype in ("uint8", "uint16", "float32", "float64"):
        src = np.zeros((2, 5, 3), dtype)
        try:
            cv2.cvtColor(src, code)
        except cv2.error:
            assert dtype not in dtypes
            with pytest.raises(TypeError, match=str(code)):
                lab.cvt_cie(src, code)
        else:
            assert dtype in dtypes
    four = np.zeros((2, 5, 4), np.uint8)
    if code in lab.FOUR_CHANNEL_CODES:
        assert lab.cvt_cie(four, code).shape == cv2.cvtColor(four, code).shape == (2, 5, 3)
    else:
        with pytest.raises(cv2.error):
            cv2.cvtColor(four, code)
        with pytest.raises(ShapeError, match="3-channel"):
            lab.cvt_cie(four, code)
