"""Colour models: gray, Y'CbCr, CMY(K) and the sRGB transfer functions.

===================  ==================================================
function             what
===================  ==================================================
`rgb_to_gray`        luma (BT.601 / BT.709 weights, encoded or linear)
`gray_to_rgb`        replicate gray into 3 (or 4) channels
`rgb_to_ycbcr`       Y'CbCr, BT.601 / 709 / 2020, full or studio range
`ycbcr_to_rgb`       its inverse
`srgb_to_linear`     sRGB decoding (IEC 61966-2-1)
`linear_to_srgb`     sRGB encoding
`rgb_to_cmy`         subtractive primaries
`cmy_to_rgb`         its inverse
`cmy_to_cmyk`        black extraction
`cmyk_to_cmy`        its inverse
===================  ==================================================
"""

from cvref.color._cmyk import cmy_to_cmyk, cmy_to_rgb, cmyk_to_cmy, rgb_to_cmy
from cvref.color._gray import gray_to_rgb, rgb_to_gray
from cvref.color._transfer import linear_to_srgb, srgb_to_linear
from cvref.color._ycbcr import rgb_to_ycbcr, ycbcr_to_rgb

__all__ = [
    "cmy_to_cmyk",
    "cmy_to_rgb",
    "cmyk_to_cmy",
    "gray_to_rgb",
    "linear_to_srgb",
    "rgb_to_cmy",
    "rgb_to_gray",
    "rgb_to_ycbcr",
    "srgb_to_linear",
    "ycbcr_to_rgb",
]
