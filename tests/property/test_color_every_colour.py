"""8-bit round trips through the core colour models, on every one of the 2^24 colours.

The bounds are the measured maxima (2026-12-13); a change that loosens them fails.
"""

from __future__ import annotations

import numpy as np
import pytest

from cvref.color import hls_to_rgb, hsv_to_rgb, rgb_to_hls, rgb_to_hsv, rgb_to_ycbcr, ycbcr_to_rgb


@pytest.fixture(scope="module")
def every_colour():
    v = np.arange(2**24, dtype=np.uint32)
    rgb = np.stack([(v >> 16) & 255, (v >> 8) & 255, v & 255], axis=-1).astype(np.uint8)
    return rgb.reshape(4096, 4096, 3)


# (name, RGB -> X -> RGB, largest error in levels, share of colours returned exactly)
TRIPS = [
    # hue in 2-degree steps: a step moves a saturated channel by up to 255 * 2/60 / 2
    ("hsv", lambda x: hsv_to_rgb(rgb_to_hsv(x)), 4, 0.3106),
    ("hsv_full", lambda x: hsv_to_rgb(rgb_to_hsv(x, hue_scale=256), hue_scale=256), 3, 0.4182),
    ("hls", lambda x: hls_to_rgb(rgb_to_hls(x)), 5, 0.1558),
    ("ycbcr_bt601", lambda x: ycbcr_to_rgb(rgb_to_ycbcr(x)), 1, 0.2384),
    (
        "ycbcr_bt709",
        lambda x: ycbcr_to_rgb(rgb_to_ycbcr(x, standard="bt709"), standard="bt709"),
        1,
        0.2468,
    ),
    (
        "ycbcr_studio",
        lambda x: ycbcr_to_rgb(rgb_to_ycbcr(x, full_range=False), full_range=False),
        2,
        0.1586,
    ),
]


@pytest.mark.parametrize(("name", "trip", "bound", "exact"), TRIPS, ids=[t[0] for t in TRIPS])
def test_round_trip_bound_on_every_colour(every_colour, name, trip, bound, exact):
    err = np.abs(trip(every_colour).astype(np.int16) - every_colour).max(axis=-1)
    assert err.max() == bound  # equality: a tighter result should update the bound
    assert abs(np.mean(err == 0) - exact) < 5e-5


def test_every_gray_keeps_its_level_and_has_no_hue(every_colour):
    gray = np.repeat(np.arange(256, dtype=np.uint8)[:, None], 3, axis=1)[None]
    hsv = rgb_to_hsv(gray)
    np.testing.assert_array_equal(hsv[..., :2], 0)
    np.testing.assert_array_equal(hsv_to_rgb(hsv), gray)
    np.testing.assert_array_equal(hls_to_rgb(rgb_to_hls(gray)), gray)
    np.testing.assert_array_equal(ycbcr_to_rgb(rgb_to_ycbcr(gray)), gray)
