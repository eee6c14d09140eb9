"""cvtColor's 8-bit gray, YCrCb, YUV, HSV and HLS codes against OpenCV on all 2^24 colours."""

from __future__ import annotations

import cv2  # an oracle: part of the test extra, never skipped
import numpy as np
import pytest

from cvref.compat import opencv as cvc
from tests.oracle._cv2 import cv2_ipp


@pytest.fixture(scope="module")
def every_colour():
    v = np.arange(2**24, dtype=np.uint32)
    rgb = np.stack([(v >> 16) & 255, (v >> 8) & 255, v & 255], axis=-1).astype(np.uint8)
    return rgb.reshape(4096, 4096, 3)


@pytest.mark.parametrize(
    "code",
    [6, 7, 36, 37, 38, 39, 82, 83, 84, 85, 40, 41, 66, 67, 52, 53],
    ids=[
        "BGR2GRAY",
        "RGB2GRAY",
        "BGR2YCrCb",
        "RGB2YCrCb",
        "YCrCb2BGR",
        "YCrCb2RGB",
        "BGR2YUV",
        "RGB2YUV",
        "YUV2BGR",
        "YUV2RGB",
        "BGR2HSV",
        "RGB2HSV",
        "BGR2HSV_FULL",
        "RGB2HSV_FULL",
        "BGR2HLS",
        "RGB2HLS",
    ],
)
def test_exact_on_every_colour(every_colour, code):
    got = cvc.cvtColor(every_colour, code)
    want = cv2.cvtColor(every_colour, code)
    assert got.dtype == want.dtype
    assert got.shape == want.shape
    assert np.array_equal(got, want), f"{int(np.count_nonzero(got != want))} values differ"


# (code, IPP on, number of the 2^24 inputs allowed to differ by one level). OpenCV runs
# the 8-bit *_FULL HLS codes and HSV2*_FULL through IPP when IPP is on; cvref's models of
# those kernels are approximate (counts measured, see the oracle notes on HSV/HLS).
HEXCONE = [
    (54, True, 0),
    (55, True, 0),
    (60, True, 0),
    (61, True, 0),
    (68, False, 0),
    (69, False, 0),
    (70, False, 0),
    (71, False, 0),
    (72, False, 0),
    (73, False, 0),
    (69, True, 1398),
    (71, True, 89),
    (73, True, 21),
]


@pytest.mark.parametrize(("code", "ipp", "allowed"), HEXCONE)
def test_hsv_hls_on_every_input(every_colour, code, ipp, allowed):
    """Inverses take every byte triple, hues past 180 included (they wrap round)."""
    with cv2_ipp(ipp):
        want = cv2.cvtColor(every_colour, code)
    got = cvc.cvtColor(every_colour, code, ipp=ipp)
    assert got.dtype == want.dtype
    assert got.shape == want.shape
    diff = np.abs(got.astype(np.int16) - want)
    assert diff.max() <= (1 if allowed else 0)
    assert np.count_nonzero(diff.any(axis=-1)) <= allowed


def test_round_trip_through_opencv_ycrcb_loses_at_most_one_level(every_colour):
    back = cvc.cvtColor(cvc.cvtColor(every_colour, cvc.COLOR_RGB2YCrCb), cvc.COLOR_YCrCb2RGB)
    err = np.abs(back.astype(np.int16) - every_colour)
    # Measured: 1 level at most, the bound OpenCV's own tests use for 8-bit YCrCb is 2.
    assert err.max() <= 1


@pytest.mark.parametrize("dtype", ["uint8", "uint16"])
def test_bayer_every_small_size_and_code(dtype):
    """Bilinear demosaicing, every size from 1x1 to 13x13 (borders, thin mosaics)."""
    rng = np.random.default_rng(5)
    top = np.iinfo(dtype).max
    codes = [46, 47, 48, 49, 139, 140, 141, 142, 86, 87, 88, 89]
    failures = []
    for h in range(1, 14):
        for w in range(1, 14):
            mosaic = rng.integers(0, top, (h, w), endpoint=True).astype(dtype)
            for code in codes:
                got, want = cvc.cvtColor(mosaic, code), cv2.cvtColor(mosaic, code)
                if got.shape != want.shape or not np.array_equal(got, want):
                    failures.append((h, w, code))
    assert not failures, failures[:10]
