"""The divergence atlas: cvref's default colour conversions against each oracle's defaults.

Each entry calls the cvref core with its defaults and the oracle with its own, on
8-bit sRGB images, and maps the oracle's output to cvref's units only where that is
a pure change of scale (scikit-image's [0, 1] hue to 0..180, an [0, 1] gray to
0..255, OpenCV's 8-bit Lab bytes to L*a*b*). What remains is the difference in
convention, measured on every 8-bit colour: the pinned maximum is the largest over
all 2^24 colours, and the witness is the colour where it occurs.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from cvref import color as core
from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Divergent
from cvref.conformance.strategies import images

__all__: list[str] = []


_TIMED = ("uint8", "float32")


def _one(image: np.ndarray) -> Case:
    return Case((image,))


def _rgb8() -> Any:
    return images(dtypes=("uint8",), channels=(3,)).map(lambda i: Case((i,)))


def _colour_case(rgb: tuple[int, int, int], label: str) -> Case:
    return Case((np.array([[rgb]], np.uint8),), label=label)


def _cv2() -> Any:
    import cv2

    return cv2


def _skimage_color() -> Any:
    from skimage import color

    return color


def _colour() -> Any:
    import colour

    return colour


def _quiet(fn: Any) -> Any:
    def call(*args: Any) -> Any:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return fn(*args)

    return call


def _sk_gray(i: np.ndarray) -> np.ndarray:
    return _skimage_color().rgb2gray(i) * 255


def _colour_luminance(i: np.ndarray) -> np.ndarray:
    return _colour().sRGB_to_XYZ(i / 255)[..., 1] * 255


def _hsv_units(hsv: np.ndarray) -> np.ndarray:
    return hsv * np.array([180.0, 255.0, 255.0])


def _sk_hsv(i: np.ndarray) -> np.ndarray:
    return _hsv_units(_skimage_color().rgb2hsv(i))


def _colour_hsv(i: np.ndarray) -> np.ndarray:
    return _hsv_units(_colour().RGB_to_HSV(i / 255))


def _cv2_lab(i: np.ndarray) -> np.ndarray:
    lab = _cv2().cvtColor(i, _cv2().COLOR_RGB2Lab).astype(np.float64)
    return lab * np.array([100 / 255, 1, 1]) - np.array([0, 128, 128])


def _colour_lab(i: np.ndarray) -> np.ndarray:
    return _colour().XYZ_to_Lab(_colour().sRGB_to_XYZ(i / 255))


def _colour_ycbcr(i: np.ndarray) -> np.ndarray:
    return _colour().RGB_to_YCbCr(i / 255) * 255


def _atlas(
    op: str,
    oracle: str,
    candidate: Any,
    reference: Any,
    max_abs: float,
    witness: tuple[int, int, int],
    reason: str,
    periodic: tuple[int, float] | None = None,
    bench: Any = None,
) -> Entry:
    return Entry(
        op,
        oracle,
        candidate,
        _quiet(reference),
        _rgb8,
        variant=f"{oracle}-defaults",
        tier=Divergent(max_abs=max_abs, check_dtype=False),
        reason=reason,
        witness=_colour_case(witness, f"the largest difference over all 2^24 colours {witness}"),
        periodic=periodic,
        bench=None if bench is None else Bench(_one, dtypes=_TIMED, channels=(3,), reference=bench),
    )


register(
    _atlas(
        "rgb_to_gray",
        "skimage",
        core.rgb_to_gray,
        _sk_gray,
        max_abs=32.931700000000006,
        witness=(0, 255, 7),
        bench="skimage.color.rgb2gray",
        reason="cvref's default luma uses the BT.601 weights (0.299, 0.587, 0.114) and returns "
        "uint8; scikit-image's rgb2gray uses (0.2125, 0.7154, 0.0721), also on the encoded "
        "values, and returns float in [0, 1] (x 255 here). Green weighs most: up to 32.9 "
        "levels apart, 99.999% of colours differ",
    ),
    _atlas(
        "rgb_to_gray",
        "colour",
        core.rgb_to_gray,
        _colour_luminance,
        max_abs=78.0055159561771,
        witness=(178, 115, 191),
        bench="colour.sRGB_to_XYZ",
        reason="colour-science has no gray conversion; its nearest quantity is the luminance "
        "Y of sRGB_to_XYZ, which decodes to linear light (Y x 255 here). cvref's default is "
        "luma on the encoded values (BT.601, as OpenCV and MATLAB). Up to 78 levels apart, "
        "mid-tones most (linear Y is darker)",
    ),
    _atlas(
        "rgb_to_hsv",
        "skimage",
        core.rgb_to_hsv,
        _sk_hsv,
        max_abs=0.500000000000071,
        witness=(133, 132, 144),
        periodic=(0, 180),
        bench="skimage.color.rgb2hsv",
        reason="same hexcone; scikit-image returns float H, S, V in [0, 1] (scaled here to "
        "cvref's 8-bit units: H x 180, S and V x 255), cvref rounds to uint8 with OpenCV's "
        "0..179 hue. Only the rounding remains: at most half a level (plus float64 error), "
        "67% of values",
    ),
    _atlas(
        "rgb_to_hsv",
        "colour",
        core.rgb_to_hsv,
        _colour_hsv,
        max_abs=0.5000000000000853,
        witness=(132, 129, 133),
        periodic=(0, 180),
        bench="colour.RGB_to_HSV",
        reason="as rgb_to_hsv/skimage-defaults: colour's RGB_to_HSV is float in [0, 1] on "
        "x / 255; only cvref's rounding to 8-bit units remains, half a level at most",
    ),
    _atlas(
        "rgb_to_lab",
        "opencv",
        core.rgb_to_lab,
        _cv2_lab,
        max_abs=2.669692093117007,
        witness=(28, 17, 26),
        bench=lambda i: _cv2().cvtColor(i, _cv2().COLOR_RGB2Lab),
        reason="OpenCV's 8-bit Lab stores L* x 255/100 and a*, b* + 128 as bytes (decoded "
        "here) through fixed-point tables, with the rounded matrix (0.412453, ...) and white "
        "(0.950456, 1, 1.088754); cvref returns float64 L*a*b* from the exact sRGB matrix. "
        "Quantisation (L* step 0.39, a*, b* step 1) dominates: up to 2.67 in one channel, "
        "darkest colours most",
    ),
    _atlas(
        "rgb_to_lab",
        "skimage",
        core.rgb_to_lab,
        lambda i: _skimage_color().rgb2lab(i),
        max_abs=0.014887325544169272,
        witness=(0, 127, 255),
        bench="skimage.color.rgb2lab",
        reason="scikit-image uses the rounded Rec. 709 matrix (0.412453, ...), the white "
        "(0.95047, 1, 1.08883) and the rounded CIE constants 0.008856 and 7.787; cvref "
        "derives the matrix from the sRGB primaries and D65's chromaticity and uses 216/24389 "
        "and 24389/27. Up to 0.015 in one channel",
    ),
    _atlas(
        "rgb_to_lab",
        "colour",
        core.rgb_to_lab,
        _colour_lab,
        max_abs=0.021064220035668768,
        witness=(255, 0, 0),
        bench=lambda i: _colour().XYZ_to_Lab(_colour().sRGB_to_XYZ(i)),
        reason="colour-science's sRGB_to_XYZ uses the 4-decimal IEC matrix (0.4124, ...) and "
        "a near-identity CAT02 adaptation; cvref the matrix derived to full precision. Same "
        "white and CIE constants. Up to 0.021, saturated red most",
    ),
    _atlas(
        "rgb_to_ycbcr",
        "skimage",
        core.rgb_to_ycbcr,
        lambda i: _skimage_color().rgb2ycbcr(i),
        max_abs=20.39162352941176,
        witness=(255, 255, 251),
        bench="skimage.color.rgb2ycbcr",
        reason="cvref's default is BT.601 full range (Y 0..255, chroma centred on 128, as "
        "JPEG and OpenCV) in uint8; scikit-image's rgb2ycbcr is BT.601 studio range (Y "
        "16..235, chroma 16..240) in float. Up to 20.4 levels, near white most",
    ),
    _atlas(
        "rgb_to_ycbcr",
        "colour",
        core.rgb_to_ycbcr,
        _colour_ycbcr,
        max_abs=27.23388470588236,
        witness=(255, 4, 254),
        bench="colour.RGB_to_YCbCr",
        reason="colour-science's RGB_to_YCbCr defaults to BT.709 weights and legal (studio) "
        "range, float normalised to [0, 1] (x 255 here); cvref's default is BT.601 full "
        "range uint8. Up to 27.2 levels, saturated magenta most",
    ),
)
