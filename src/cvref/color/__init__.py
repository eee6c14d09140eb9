"""Colour models: gray, Y'CbCr, CMY(K) and the sRGB transfer functions.

===================  ==================================================
function             what
===================  ==================================================
`rgb_to_gray`        luma (BT.601 / BT.709 weights, encoded or linear)
`gray_to_rgb`        replicate gray into 3 (or 4) channels
`rgb_to_hsv`         hue, saturation, value; `hsv_to_rgb`
`rgb_to_hls`         hue, lightness, saturation; `hls_to_rgb`
`rgb_to_ycbcr`       Y'CbCr, BT.601 / 709 / 2020, full or studio range
`ycbcr_to_rgb`       its inverse
`srgb_to_linear`     sRGB decoding (IEC 61966-2-1)
`linear_to_srgb`     sRGB encoding
`rgb_to_cmy`         subtractive primaries
`cmy_to_rgb`         its inverse
`cmy_to_cmyk`        black extraction
`cmyk_to_cmy`        its inverse
`rgb_to_xyz`         CIE XYZ (D65) from sRGB; `xyz_to_rgb`
`xyz_to_lab`         CIE L*a*b*; `lab_to_xyz`, `rgb_to_lab`, `lab_to_rgb`
`xyz_to_luv`         CIE L*u*v*; `luv_to_xyz`
`delta_e`            colour difference, CIE 1976 and CIEDE2000
`white_balance`      gray-world and white-patch gains
`bayer_mosaic`       sample RGB through a Bayer filter; `demosaic` (bilinear)
===================  ==================================================
"""

from cvref.color._balance import white_balance
from cvref.color._bayer import bayer_mosaic, demosaic
from cvref.color._cie import (
    delta_e,
    lab_to_rgb,
    lab_to_xyz,
    luv_to_xyz,
    rgb_to_lab,
    rgb_to_xyz,
    xyz_to_lab,
    xyz_to_luv,
    xyz_to_rgb,
)
from cvref.color._cmyk import cmy_to_cmyk, cmy_to_rgb, cmyk_to_cmy, rgb_to_cmy
from cvref.color._gray import gray_to_rgb, rgb_to_gray
from cvref.color._hsv import hls_to_rgb, hsv_to_rgb, rgb_to_hls, rgb_to_hsv
from cvref.color._transfer import linear_to_srgb, srgb_to_linear
from cvref.color._ycbcr import rgb_to_ycbcr, ycbcr_to_rgb

__all__ = [
    "bayer_mosaic",
    "cmy_to_cmyk",
    "cmy_to_rgb",
    "cmyk_to_cmy",
    "delta_e",
    "demosaic",
    "gray_to_rgb",
    "hls_to_rgb",
    "hsv_to_rgb",
    "lab_to_rgb",
    "lab_to_xyz",
    "linear_to_srgb",
    "luv_to_xyz",
    "rgb_to_cmy",
    "rgb_to_gray",
    "rgb_to_hls",
    "rgb_to_hsv",
    "rgb_to_lab",
    "rgb_to_xyz",
    "rgb_to_ycbcr",
    "srgb_to_linear",
    "white_balance",
    "xyz_to_lab",
    "xyz_to_luv",
    "xyz_to_rgb",
    "ycbcr_to_rgb",
]
