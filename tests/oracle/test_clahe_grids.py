"""CLAHE against OpenCV on every tile grid from 1x1 to 16x16 (cols x rows), on image
sizes that no grid divides evenly and on 1xN / Nx1 images, uint8 and uint16.

The registry entry ``createCLAHE/opencv`` draws grids at random; this test walks all
256 of them so that no padding or edge-tile case is left to chance.
"""

from __future__ import annotations

import cv2  # an oracle: part of the test extra, never skipped
import numpy as np
import pytest

from cvref.compat import opencv as cvc
from cvref.conformance.strategies import make_image

GRIDS = [(tx, ty) for tx in range(1, 17) for ty in range(1, 17)]


@pytest.mark.parametrize("dtype", ["uint8", "uint16"])
def test_every_grid_is_exact(dtype):
    img = make_image((37, 53), dtype, "uniform", seed=11)
    mismatched = []
    for grid in GRIDS:
        clip = 2.0 + (grid[0] * 16 + grid[1]) % 5
        want = cv2.createCLAHE(clip, grid).apply(img)
        got = cvc.createCLAHE(clip, grid).apply(img)
        if got.dtype != want.dtype or not np.array_equal(got, want):
            mismatched.append(grid)
    assert not mismatched, f"{dtype}: grids differing from cv2: {mismatched}"


@pytest.mark.parametrize("shape", [(1, 257), (257, 1), (3, 1001)])
def test_thin_images_are_exact(shape):
    img = make_image(shape, "uint8", "ramp", seed=2)
    for grid in [(1, 1), (8, 8), (16, 3), (3, 16)]:
        np.testing.assert_array_equal(
            cvc.createCLAHE(40.0, grid).apply(img), cv2.createCLAHE(40.0, grid).apply(img)
        )


def test_accessors():
    c = cvc.createCLAHE(3.0, (4, 6))
    assert c.getClipLimit() == 3.0
    assert c.getTilesGridSize() == (4, 6)
    c.setClipLimit(5.5)
    c.setTilesGridSize((2, 3))
    assert (c.getClipLimit(), c.getTilesGridSize()) == (5.5, (2, 3))
    with pytest.raises(ValueError, match="tiles"):
        c.setTilesGridSize((0, 3))  # OpenCV dies with SIGFPE here
