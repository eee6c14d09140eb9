"""OpenCV switches for the oracle tests."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import cv2


@contextmanager
def cv2_ipp(on: bool) -> Iterator[None]:
    """cv2 with Intel IPP on or off inside the block; OpenCV's previous state after it."""
    before = cv2.ipp.useIPP()
    cv2.ipp.setUseIPP(on)
    try:
        yield
    finally:
        cv2.ipp.setUseIPP(before)
