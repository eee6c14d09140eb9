"""cvtColor HSV/HLS: the column rules at every width, float32, and the errors."""

from __future__ import annotations

import cv2  # an oracle: part of the test extra, never skipped
import numpy as np
import pytest

from cvref.compat import opencv as cvc
from tests.oracle._cv2 import cv2_ipp

FORWARD = [40, 41, 66, 67, 52, 53, 68, 69]
INVERSE = [54, 55, 70, 71, 60, 61, 72, 73]
WIDTHS = [1, 7, 15, 16, 17, 33, 63, 64, 65, 333]


def _oracle(img, code, ipp, **kw):
    with cv2_ipp(ipp):
        return cv2.cvtColor(img, code, **kw)


def _source(code, dtype, width, channels, rng):
    if code in FORWARD:
        if dtype == "uint8":
            return rng.integers(0, 256, (9, width, channels), np.uint8)
        return rng.uniform(-0.5, 1.5, (9, width, channels)).astype(np.float32)
    if dtype == "uint8":
        return rng.integers(0, 256, (9, width, 3), np.uint8)
    hue = rng.uniform(-720, 1440, (9, width))
    return np.stack([hue, *rng.uniform(-1, 2, (2, 9, width))], axis=-1).astype(np.float32)


@pytest.mark.parametrize("dtype", ["uint8", "float32"])
@pytest.mark.parametrize("code", FORWARD + INVERSE)
def test_exact_at_every_width_with_ipp_off(code, dtype):
    """OpenCV's own kernels (vector body and scalar tail) at widths around 16 and 64."""
    rng = np.random.default_rng(code)
    for width in WIDTHS:
        for channels in (3, 4) if code in FORWARD else (3,):
            img = _source(code, dtype, width, channels, rng)
            kw = {} if code in FORWARD else {"dstCn": 4 if width % 2 else 0}
            want = _oracle(img, code, False, **kw)
            got = cvc.cvtColor(img, code, ipp=False, **kw)
            assert got.shape == want.shape
            assert got.dtype == want.dtype
            assert np.array_equal(got, want), (width, channels)


@pytest.mark.parametrize("code", FORWARD + INVERSE)
def test_float32_does_not_depend_on_ipp(code):
    rng = np.random.default_rng(1)
    img = _source(code, "float32", 40, 3, rng)
    assert np.array_equal(cvc.cvtColor(img, code), _oracle(img, code, True))


def test_float32_nan_is_rejected_not_guessed():
    img = np.full((2, 2, 3), 0.5, np.float32)
    img[0, 0, 1] = np.nan
    with pytest.raises(ValueError, match="src"):
        cvc.cvtColor(img, cvc.COLOR_RGB2HSV)


def test_errors_name_the_parameter():
    img = np.zeros((2, 2, 3), np.uint16)
    with pytest.raises(TypeError, match="uint8 or float32"):
        cvc.cvtColor(img, cvc.COLOR_RGB2HSV)
    with pytest.raises(cv2.error):
        cv2.cvtColor(img, cv2.COLOR_RGB2HSV)  # OpenCV rejects 16 bits too
    with pytest.raises(ValueError, match="dstCn"):
        cvc.cvtColor(np.zeros((2, 2, 3), np.uint8), cvc.COLOR_HSV2RGB, dstCn=2)
    with pytest.raises(ValueError, match="channel"):
        cvc.cvtColor(np.zeros((2, 2, 4), np.uint8), cvc.COLOR_HSV2RGB)
