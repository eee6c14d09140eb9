"""Colour conversions against OpenCV and scikit-image (gray, YCrCb/YUV, channel orders)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref import color as core
from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Close, Lsb
from cvref.conformance.entries._common import CV
from cvref.conformance.strategies import images

# code -> (source channel counts, source dtypes): every code from BGR(A)/RGB(A) takes 3
# or 4 channels in OpenCV, whatever its name says
_DEPTHS = ("uint8", "uint16", "float32")
_CODES: dict[int, tuple[tuple[int, ...], tuple[str, ...]]] = {
    **{c: ((1, 3, 4), _DEPTHS) for c in (0, 1, 2, 3, 4, 5)},  # orders; gray replicated
    **{c: ((3, 4), _DEPTHS) for c in (6, 7, 10, 11)},  # BGR2GRAY, RGB2GRAY, BGRA/RGBA2GRAY
    **{c: ((1,), _DEPTHS) for c in (8, 9)},  # GRAY2BGR, GRAY2BGRA
    **{c: ((3, 4), _DEPTHS) for c in (36, 37, 82, 83)},  # to YCrCb / YUV
    **{c: ((3,), _DEPTHS) for c in (38, 39, 84, 85)},  # from YCrCb / YUV
    **{
        code: ((1,), ("uint8", "uint16"))
        for code in (46, 47, 48, 49, 139, 140, 141, 142, 86, 87, 88, 89)
    },
}
# HSV and HLS: forward codes take 3 or 4 channels, inverses 3 (and dstCn 0, 3 or 4)
_HEXCONE_FORWARD = (40, 41, 66, 67, 52, 53, 68, 69)
_HEXCONE_INVERSE = (54, 55, 70, 71, 60, 61, 72, 73)
# 8-bit codes that IPP computes when it is on (OpenCV's default): not bit-exact
_IPP_HEXCONE = (68, 69, 70, 71, 72, 73)


# XYZ and Lab: code -> (source channels, dtypes cvref matches exactly); the forward
# codes take 4 channels too
_CIE_EXACT: dict[int, tuple[tuple[int, ...], tuple[str, ...]]] = {
    **{c: ((3, 4), ("uint8", "uint16", "float32")) for c in (32, 33)},
    **{c: ((3,), ("uint8", "uint16", "float32")) for c in (34, 35)},
    **{c: ((3, 4), ("uint8", "float32")) for c in (44, 45)},
    **{c: ((3, 4), ("uint8",)) for c in (74, 75)},
    **{c: ((3,), ("uint8", "float32")) for c in (56, 57, 78, 79)},
    **{c: ((3, 4), ("uint8", "float32")) for c in (50, 51, 76, 77)},  # Luv
    **{c: ((3,), ("float32",)) for c in (58, 59, 80, 81)},
}
# paths with an entry of their own: float32 LRGB2Lab (opencv-lrgb32, close: OpenCV's
# cv::cubeRoot in the row tail) and the 8-bit Luv inverse (opencv-luv8-inverse, exact)
_CIE_APPROX: dict[str, dict[int, tuple[tuple[int, ...], tuple[str, ...]]]] = {
    "lrgb32": {c: ((3, 4), ("float32",)) for c in (74, 75)},
    "luv8-inverse": {c: ((3,), ("uint8",)) for c in (58, 59, 80, 81)},
}


@st.composite
def _cie_cases(draw: st.DrawFn, codes: dict[int, tuple[tuple[int, ...], tuple[str, ...]]]):
    code = draw(st.sampled_from(sorted(codes)))
    channels, dtypes = codes[code]
    finite_only = code in (74, 75)  # the W % 8 tail of LRGB2Lab is not exact
    img = draw(images(dtypes=dtypes, channels=channels, overrange=True, nonfinite=not finite_only))
    if img.dtype == np.float32 and code in (56, 57, 78, 79):  # L*a*b*, out of gamut too
        img = img * np.array([100, 254, 254], np.float32) - np.array([0, 127, 127], np.float32)
    if img.dtype == np.float32 and code in (58, 59, 80, 81):  # L*u*v*, out of gamut too
        img = img * np.array([100, 400, 400], np.float32) - np.array([0, 200, 200], np.float32)
    if code in (34, 35, 56, 57, 78, 79, 58, 59, 80, 81):  # dstCn=4 adds an opaque alpha
        return Case((img, code), {"dstCn": draw(st.sampled_from([0, 3, 4]))})
    return Case((img, code))


@st.composite
def _cvtcolor_cases(draw: st.DrawFn, paths: str = "default") -> Case:
    """A cvtColor call.

    `paths` is "default" (OpenCV's own kernels with IPP on: the 8-bit codes IPP takes
    are left out), "all" (for IPP off) or "ipp" (only the 8-bit codes IPP takes).
    """
    codes = sorted(_CODES) + list(_HEXCONE_FORWARD + _HEXCONE_INVERSE) + sorted(_CIE_EXACT)
    code = draw(st.sampled_from(_IPP_HEXCONE if paths == "ipp" else codes))
    if code in _CIE_EXACT:
        return draw(_cie_cases({code: _CIE_EXACT[code]}))
    if code in _CODES:
        channels, dtypes = _CODES[code]
        img = draw(images(dtypes=dtypes, channels=channels, overrange=True, nonfinite=True))
        return Case((img, code))
    dtypes: tuple[str, ...] = ("uint8", "float32")
    if paths == "ipp":
        dtypes = ("uint8",)
    elif paths == "default" and code in _IPP_HEXCONE:
        dtypes = ("float32",)
    if code in _HEXCONE_FORWARD:
        img = draw(images(dtypes=dtypes, channels=(3, 4), overrange=True))
        return Case((img, code))
    img = draw(images(dtypes=dtypes, channels=(3,), overrange=True))
    if img.dtype == np.float32:  # hue in degrees, over several turns and negative
        img = img * np.array([720, 1, 1], np.float32) + np.array([-180, 0, 0], np.float32)
    elif code < 70:  # 8-bit hue below 180
        img = img.copy()
        img[..., 0] %= 180
    return Case((img, code), {"dstCn": draw(st.sampled_from([0, 3, 4]))})


def _cvt_no_ipp(image: np.ndarray, code: int, **kwargs: Any) -> np.ndarray:
    from cvref.compat import opencv

    return opencv.cvtColor(image, code, ipp=False, **kwargs)


def _rgb(dtypes: tuple[str, ...]) -> Any:
    return lambda: images(dtypes=dtypes, channels=(3,)).map(lambda i: Case((i,)))


_RGB8 = _rgb(("uint8",))
_RGB64 = _rgb(("float64",))
#: float64 results that differ in the last bit (another order of the same operations)
_LAST_BIT = Close(rtol=0, atol=4.5e-16)
_RGB_BENCH = Bench(lambda i: Case((i,)), dtypes=("uint8", "float32"), channels=(3,))
_FLOAT_BENCH = Bench(lambda i: Case((i,)), dtypes=("float32", "float64"), channels=(3,))


def _cv2_ycbcr(image: np.ndarray) -> np.ndarray:
    import cv2

    return cv2.cvtColor(image, cv2.COLOR_RGB2YCrCb)[..., [0, 2, 1]]


def _sk_gray(image: np.ndarray) -> np.ndarray:
    from skimage import color

    return color.rgb2gray(image)


register(
    Entry(
        "cvtColor",
        "opencv",
        CV + "cvtColor",
        "cv2.cvtColor",
        lambda: _cvtcolor_cases(),
        compat="cvtColor",
        bench=Bench(lambda i: Case((i, 6)), dtypes=("uint8", "float32"), channels=(3,)),
    ),
    Entry(
        "cvtColor",
        "opencv",
        _cvt_no_ipp,
        "cv2.cvtColor",
        lambda: _cvtcolor_cases("all"),
        variant="opencv-ipp-off",
        ipp=False,
        reason="",
    ),
    Entry(
        "cvtColor",
        "opencv",
        CV + "cvtColor",
        "cv2.cvtColor",
        lambda: _cvtcolor_cases("ipp"),
        variant="opencv-ipp-full",
        tier=Lsb(1, 0.002),
        reason="with IPP on, OpenCV hands 8-bit RGB->HLS_FULL, HSV_FULL->RGB and HLS_FULL->RGB "
        "to IPP, whose rounding is not public. cvref: HLS_FULL lightness and saturation are "
        "exact, its hue is off by one on 0.0083% of the 2^24 colours; HSV_FULL->RGB rounds "
        "(89 of 2^24 inputs differ by one); HLS_FULL->RGB rounds in the first 8 (W // 8) "
        "columns and truncates after, where IPP truncates about 99.4% of the time. Measured over "
        "400 cases: 7.7e-5 of values differ, by one",
    ),
    Entry(
        "cvtColor",
        "opencv",
        CV + "cvtColor",
        "cv2.cvtColor",
        lambda: _cie_cases(_CIE_APPROX["lrgb32"]),
        variant="opencv-lrgb32",
        tier=Close(rtol=0, atol=1.7e-4),
        reason="float32 linear RGB -> Lab is exact in OpenCV's 8-pixel blocks (a natural cubic "
        "spline of f over 1024 intervals, with probed node values); the last W % 8 pixels of "
        "a row use cv::cubeRoot, which is not correctly rounded and agrees with the correctly "
        "rounded cube root cvref uses on 73-76% of arguments. Measured: 84-85% of values "
        "exact, max 1.68e-4; widths divisible by 8 are exact",
    ),
    Entry(
        "cvtColor",
        "opencv",
        CV + "cvtColor",
        "cv2.cvtColor",
        lambda: _cie_cases(_CIE_APPROX["luv8-inverse"]),
        variant="opencv-luv8-inverse",
        reason="8-bit Luv -> RGB: OpenCV's fixed point (Y, float32 up and vp tables, X, Z "
        "computed 255 times too large and divided as (z >> 8) + (z >> 16), clips, integer "
        "matrix, output tables) reproduced; exact on all 2^24 inputs, every code",
    ),
    Entry(
        "rgb_to_gray",
        "opencv",
        core.rgb_to_gray,
        lambda i: _cv2().cvtColor(i, _cv2().COLOR_RGB2GRAY),
        _RGB8,
        tier=Lsb(1, 0.005),
        reason="OpenCV weights with 15-bit fixed point (9798, 19235, 3735) / 2^15 and rounds half "
        "up; cvref uses the exact BT.601 weights in float64 and rounds half to even. Measured on "
        "all 2^24 8-bit colours: 0.137% differ, by one level",
        bench=_RGB_BENCH,
    ),
    Entry(
        "rgb_to_gray",
        "opencv",
        core.rgb_to_gray,
        lambda i: _cv2().cvtColor(i, _cv2().COLOR_RGB2GRAY),
        _rgb(("uint16",)),
        variant="opencv-uint16",
        tier=Lsb(2, 0.4),
        reason="OpenCV applies its 15-bit weights to 16-bit values too: the weights' rounding "
        "(up to 1.5e-5 each) times 65535 moves results by up to 2 levels. Measured on 10^6 random "
        "colours: 33% differ, max 2",
    ),
    Entry(
        "rgb_to_ycbcr",
        "opencv",
        core.rgb_to_ycbcr,
        _cv2_ycbcr,
        _RGB8,
        tier=Lsb(1, 0.2),
        reason="OpenCV's YCrCb uses chroma scales truncated to 0.713 and 0.564 (exact BT.601: "
        "0.71327, 0.56433), 14-bit fixed point and a rounded Y' inside the differences; cvref "
        "uses the exact coefficients in float64. Measured on all 2^24 colours: Y 0.19%, Cb 14%, "
        "Cr 18% of values differ, never by more than one level",
        bench=replace(_RGB_BENCH, reference=lambda i: _cv2().cvtColor(i, _cv2().COLOR_RGB2YCrCb)),
    ),
    Entry(
        "rgb_to_gray",
        "skimage",
        lambda i: core.rgb_to_gray(i, weights=(0.2125, 0.7154, 0.0721)),
        _sk_gray,
        _RGB64,
        tier=_LAST_BIT,
        reason="scikit-image's rgb2gray is a matrix product (0.2125, 0.7154, 0.0721) on the "
        "encoded values; cvref sums the three products in another order: last-bit differences "
        "(measured 2.2e-16)",
    ),
)


def _cv2() -> Any:
    import cv2

    return cv2


# --- CIE spaces and colour difference -------------------------------------------------


def _triples(lo: tuple[float, ...], hi: tuple[float, ...], count: int = 1) -> Any:
    """(N, 3) float64 arrays of colours drawn uniformly in [lo, hi], `count` of them."""

    def cases() -> st.SearchStrategy[Case]:
        def build(seed: int, n: int) -> Case:
            rng = np.random.default_rng(seed)
            return Case(tuple(rng.uniform(lo, hi, (n, 3)) for _ in range(count)))

        return st.builds(build, st.integers(0, 2**32 - 1), st.integers(1, 300))

    return cases


_XYZ = _triples((0.0, 0.0, 0.0), (1.0, 1.05, 1.15))
_LAB_PAIRS = _triples((0.0, -110.0, -110.0), (100.0, 110.0, 110.0), count=2)
_D65_XY = np.array([0.3127, 0.3290])
_PAIRS_BENCH = Bench(
    lambda i: Case((i.reshape(-1, 3)[:100000], i.reshape(-1, 3)[::-1][:100000])),
    dtypes=("float64",),
    channels=(3,),
)


def _colour() -> Any:
    import colour

    return colour


def _skimage_color() -> Any:
    from skimage import color

    return color


register(
    Entry(
        "xyz_to_lab",
        "colour",
        core.xyz_to_lab,
        lambda x: _colour().XYZ_to_Lab(x, illuminant=_D65_XY),
        _XYZ,
        tier=Close(rtol=0, atol=1e-12),
        reason="the same CIE formula and constants (216/24389, 24389/27) and the same white "
        "from (0.3127, 0.3290); operation order differs: measured 1.7e-13",
        bench=_FLOAT_BENCH,
    ),
    Entry(
        "xyz_to_luv",
        "colour",
        core.xyz_to_luv,
        lambda x: _colour().XYZ_to_Luv(x, illuminant=_D65_XY),
        _XYZ,
        tier=Close(rtol=0, atol=1e-12),
        reason="same formula and white; operation order differs: measured 2.3e-13",
        bench=_FLOAT_BENCH,
    ),
    Entry(
        "xyz_to_lab",
        "skimage",
        lambda x: core.xyz_to_lab(x, white=(0.95047, 1.0, 1.08883)),
        lambda x: _skimage_color().xyz2lab(x),
        _XYZ,
        tier=Close(rtol=0, atol=2e-4),
        reason="scikit-image's white is (0.95047, 1, 1.08883) (given here too) but it uses the "
        "rounded constants 0.008856 and 7.787 instead of 216/24389 and 24389/27 / 116: a jump "
        "of up to 1.8e-4 in L*a*b* near the linear segment",
        bench=_FLOAT_BENCH,
    ),
    Entry(
        "delta_e",
        "colour",
        core.delta_e,
        lambda a, b: _colour().delta_E(a, b, method="CIE 2000"),
        _LAB_PAIRS,
        bench=_PAIRS_BENCH,
    ),
    Entry(
        "delta_e",
        "colour",
        lambda a, b: core.delta_e(a, b, method="CIE 1976"),
        lambda a, b: _colour().delta_E(a, b, method="CIE 1976"),
        _LAB_PAIRS,
        variant="colour-cie1976",
    ),
    Entry(
        "delta_e",
        "skimage",
        core.delta_e,
        lambda a, b: _skimage_color().deltaE_ciede2000(a, b),
        _LAB_PAIRS,
        tier=Close(rtol=0, atol=1e-12),
        reason="CIEDE2000 in both, different operation order: measured 2.1e-13 (thorough profile)",
        bench=_PAIRS_BENCH,
    ),
    Entry(
        "rgb_to_xyz",
        "colour",
        core.rgb_to_xyz,
        lambda x: _colour().sRGB_to_XYZ(x),
        _triples((0.0, 0.0, 0.0), (1.0, 1.0, 1.0)),
        tier=Close(rtol=0, atol=1.5e-4),
        reason="colour's sRGB_to_XYZ uses the 4-decimal IEC 61966-2-1 matrix (0.4124, 0.3576, "
        "...); cvref derives the matrix from the primaries and D65 to full precision. Bound: "
        "three entries rounded at the 4th decimal, 3 x 5e-5; measured 6.2e-5",
        bench=_FLOAT_BENCH,
    ),
)


# --- HSV and HLS (core) -------------------------------------------------------------------


def _cv2_code(name: str) -> Any:
    return lambda i: _cv2().cvtColor(i, getattr(_cv2(), name))


def _hexcone_entry(
    op: str, candidate: Any, code: str, frac: float, turn: int, reason: str, **kw: Any
) -> Entry:
    """8-bit HSV or HLS against ``cv2.cvtColor(..., code)``: off by one level on `frac` of
    the values, hue compared around a circle of `turn` levels."""
    return Entry(
        op,
        "opencv",
        candidate,
        _cv2_code(code),
        _RGB8,
        tier=Lsb(1, frac),
        periodic=(0, turn),
        reason=reason,
        **kw,
    )


register(
    _hexcone_entry(
        "rgb_to_hsv",
        core.rgb_to_hsv,
        "COLOR_RGB2HSV",
        frac=0.02,
        turn=180,
        reason="OpenCV's 8-bit HSV divides through fixed-point reciprocal tables; cvref rounds "
        "the exact hexcone values half to even (hue compared around its 180 circle). "
        "Measured on all 2^24 colours: 1.13% of values differ, by one level",
        bench=_RGB_BENCH,
    ),
    _hexcone_entry(
        "rgb_to_hsv",
        lambda i: core.rgb_to_hsv(i, hue_scale=256),
        "COLOR_RGB2HSV_FULL",
        frac=0.02,
        turn=256,
        variant="opencv-full",
        reason="as rgb_to_hsv/opencv with OpenCV's 0..255 hue (256 to a turn); measured 0.94% "
        "of values differ, by one level",
    ),
    _hexcone_entry(
        "rgb_to_hls",
        core.rgb_to_hls,
        "COLOR_RGB2HLS",
        frac=0.1,
        turn=180,
        reason="OpenCV's 8-bit HLS rounds float32 values (x * (1/255) through its float "
        "kernel), so exact ties such as an odd max + min fall either way; cvref rounds the "
        "exact values half to even. Measured on all 2^24 colours: 5.7% of values differ "
        "(lightness 16.5%), by one level",
    ),
    _hexcone_entry(
        "rgb_to_hls",
        lambda i: core.rgb_to_hls(i, hue_scale=256),
        "COLOR_RGB2HLS_FULL",
        frac=0.3,
        turn=256,
        variant="opencv-full",
        reason="OpenCV routes 8-bit HLS_FULL through IPP, which rounds the lightness half up "
        "((max + min + 1) >> 1) where cvref rounds half to even: measured on all 2^24 "
        "colours, 24.9% of values differ (lightness 49%), never by more than one level",
    ),
    Entry(
        "rgb_to_hsv",
        "skimage",
        lambda i: core.rgb_to_hsv(i, hue_scale=1),
        lambda i: _skimage_color().rgb2hsv(i),
        _RGB64,
        periodic=(0, 1.0),
        tier=_LAST_BIT,
        reason="the same hexcone in float64 with another operation order: measured 2.2e-16",
    ),
    Entry(
        "hsv_to_rgb",
        "skimage",
        lambda i: core.hsv_to_rgb(i, hue_scale=1),
        lambda i: _skimage_color().hsv2rgb(i),
        _RGB64,
        tier=_LAST_BIT,
        reason="the same sector formula in float64, another operation order: measured 2.2e-16",
        bench=_FLOAT_BENCH,
    ),
    Entry(
        "rgb_to_hls",
        "colour",
        lambda i: core.rgb_to_hls(i, hue_scale=1)[..., [0, 2, 1]],
        lambda i: _colour().RGB_to_HSL(i),
        _RGB64,
        periodic=(0, 1.0),
        tier=_LAST_BIT,
        reason="colour's RGB_to_HSL is (H, S, L), compared after reordering ours; another "
        "operation order in float64: measured 3.3e-16",
        bench=_FLOAT_BENCH,
    ),
)


# --- Bayer ------------------------------------------------------------------------------

_BAYER = {
    "RGGB": "COLOR_BayerBG2RGB",
    "GRBG": "COLOR_BayerGB2RGB",
    "BGGR": "COLOR_BayerRG2RGB",
    "GBRG": "COLOR_BayerGR2RGB",
}


@st.composite
def _mosaic_cases(draw: st.DrawFn) -> Case:
    img = draw(
        images(dtypes=("uint8", "uint16"), channels=(1,), views=False).filter(
            lambda i: min(i.shape) >= 3
        )
    )
    return Case((img, draw(st.sampled_from(sorted(_BAYER)))))


def _interior(a: np.ndarray) -> np.ndarray:
    return a[1:-1, 1:-1]


register(
    Entry(
        "demosaic",
        "opencv",
        lambda m, p: _interior(core.demosaic(m, pattern=p)),
        lambda m, p: _interior(_cv2().cvtColor(m, getattr(_cv2(), _BAYER[p]))),
        lambda: _mosaic_cases(),
        tier=Lsb(1, 0.2),
        reason="bilinear in both, on the interior (borders differ by design: cvref mirrors the "
        "mosaic, OpenCV copies its second row/column outwards). OpenCV rounds the 2- and "
        "4-sample means half up in integers, cvref half to even: measured 12.5% of values "
        "differ, by one level. OpenCV's BayerBG is the RGGB sensor, BayerGB GRBG, BayerRG "
        "BGGR, BayerGR GBRG",
    ),
)
