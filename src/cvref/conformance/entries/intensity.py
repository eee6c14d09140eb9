"""Point operations: core functions and compat profiles against OpenCV and scikit-image."""

from __future__ import annotations

from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref import intensity as core
from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Close, Divergent, Lsb
from cvref.conformance.entries import _opencv_cases as oc
from cvref.conformance.entries._common import SK, image_cases, one_image, opencv_entry
from cvref.conformance.strategies import images, make_image

ALL = ("uint8", "uint16", "float32", "float64")
INTEGER = ("uint8", "uint16")
FLOAT = ("float32", "float64")
U8 = ("uint8",)

gammas = st.floats(0.05, 5.0)
gains = st.floats(0.0, 1.0)


def _varied(dtypes: tuple[str, ...]) -> Any:
    """Images that are not constant."""
    return lambda: (
        images(dtypes=dtypes).filter(lambda i: i.min() != i.max()).map(lambda i: Case((i,)))
    )


def _ramp(dtype: str, shape: tuple[int, ...] = (256, 256)) -> np.ndarray:
    return make_image(shape, dtype, "ramp")


# --- scikit-image compat profile: exact -----------------------------------------------


def _skimage_entry(module: str, name: str, cases: Any, **kw: Any) -> Entry:
    """``cvref.compat.skimage.<name>`` against ``skimage.<module>.<name>``."""
    return Entry(name, "skimage", SK + name, f"skimage.{module}.{name}", cases, compat=name, **kw)


register(
    _skimage_entry(
        "util",
        "invert",
        image_cases(dtypes=ALL, overrange=True, nonfinite=True, signed_float=st.booleans()),
        bench=Bench(one_image),
    ),
    _skimage_entry(
        "exposure",
        "adjust_gamma",
        image_cases(dtypes=ALL, gamma=gammas, gain=gains),
        bench=Bench(lambda i: Case((i, 0.45))),
    ),
    _skimage_entry(
        "exposure",
        "adjust_log",
        image_cases(dtypes=ALL, gain=gains, inv=st.booleans()),
    ),
    _skimage_entry(
        "util",
        "img_as_float",
        image_cases(dtypes=ALL, overrange=True, nonfinite=True),
    ),
    _skimage_entry(
        "util",
        "img_as_ubyte",
        image_cases(dtypes=ALL),
        examples=(
            Case((np.array([[0, 17, 255]], np.uint16),), label="uint16 whose max fits in uint8"),
        ),
    ),
    _skimage_entry(
        "util",
        "img_as_uint",
        image_cases(dtypes=ALL),
    ),
)

_range_names = st.sampled_from(
    ["image", "dtype", "uint8", "uint10", "uint12", "uint14", "uint16", "float32", "float64"]
)


@st.composite
def _rescale_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=ALL))
    top = 1.0 if img.dtype.kind == "f" else float(np.iinfo(img.dtype).max)
    pair = st.tuples(st.floats(0, top / 2), st.floats(top / 2, top))
    in_range = draw(st.one_of(st.sampled_from(["image", "dtype"]), pair))
    out_range = draw(st.one_of(_range_names, st.sampled_from([np.uint8, np.float32]), pair))
    return Case((img,), {"in_range": in_range, "out_range": out_range})


register(
    _skimage_entry(
        "exposure",
        "rescale_intensity",
        lambda: _rescale_cases(),
        bench=Bench(one_image),
    ),
)

# --- core vs scikit-image ---------------------------------------------------------------


def _gamma_vs_skimage(dtypes: tuple[str, ...], **kw: Any) -> Entry:
    return Entry(
        "gamma_correct",
        "skimage",
        lambda i, g: core.gamma_correct(i, g),
        lambda i, g: _skimage().exposure.adjust_gamma(i, g),
        image_cases(dtypes=dtypes, g=gammas),
        **kw,
    )


register(
    Entry(
        "negative",
        "skimage",
        core.negative,
        "skimage.util.invert",
        image_cases(dtypes=ALL, overrange=True, nonfinite=True),
        bench=Bench(one_image),
    ),
    _gamma_vs_skimage(("uint8", "float64"), bench=Bench(lambda i: Case((i, 0.45)))),
    _gamma_vs_skimage(
        ("uint16",),
        variant="skimage-uint16",
        tier=Divergent(max_abs=1),
        reason="scikit-image truncates uint16 results toward zero, cvref rounds half to even: "
        "results differ by one level where the fraction is >= 0.5",
        witness=Case((_ramp("uint16"), 0.5), label="every uint16 level"),
    ),
    _gamma_vs_skimage(
        ("float32",),
        variant="skimage-float32",
        tier=Close(rtol=2e-6, atol=1.2e-7),
        reason="scikit-image evaluates float32 ** gamma in float32 with gamma rounded to float32 "
        "(up to about 30-60 ulp off for small values and large gamma); cvref corrects for that "
        "rounding (within 2 ulp). Measured: max |d| 6e-8 near 1, relative 1.3e-6 near 0",
    ),
    Entry(
        "convert_dtype",
        "skimage",
        lambda i: core.convert_dtype(i, np.float64),
        lambda i: _skimage().util.img_as_float(i),
        image_cases(dtypes=INTEGER),
        variant="skimage-float",
        tier=Close(rtol=2.5e-16),
        reason="scikit-image multiplies by 1/max, cvref divides by max (correctly rounded): "
        "they differ by at most one ulp (measured 2.15e-16 relative over every uint8 and "
        "uint16 level)",
    ),
    Entry(
        "convert_dtype",
        "skimage",
        lambda i: core.convert_dtype(i, np.uint8),
        lambda i: _skimage().util.img_as_ubyte(i),
        image_cases(dtypes=FLOAT),
        variant="skimage-ubyte",
    ),
    Entry(
        "convert_dtype",
        "skimage",
        lambda i: core.convert_dtype(i, np.uint8),
        lambda i: _skimage().util.img_as_ubyte(i),
        image_cases(dtypes=("uint16",)),
        variant="skimage-uint16-to-uint8",
        tier=Divergent(max_abs=1),
        reason="scikit-image keeps the top byte of uint16 (x >> 8, a floor of x / 256); cvref "
        "rounds x / 257 to nearest, as MATLAB im2uint8 does: up to one level apart",
        witness=Case((_ramp("uint16"),), label="every uint16 level"),
    ),
    Entry(
        "minmax_stretch",
        "skimage",
        lambda i: core.minmax_stretch(i),
        lambda i: _skimage().exposure.rescale_intensity(i),
        _varied(INTEGER),
        variant="skimage-integer",
        tier=Divergent(max_abs=1),
        reason="rescale_intensity truncates integer results toward zero; cvref rounds half "
        "to even. "
        "Constant images are left out: cvref maps them to the low end as cv2.normalize does, "
        "rescale_intensity returns them unchanged",
        witness=Case((np.array([[0, 1, 2]], np.uint8),), label="0..2 -> 0, 127.5, 255"),
    ),
    Entry(
        "minmax_stretch",
        "skimage",
        lambda i: core.minmax_stretch(i, (0.0, 1.0)),
        lambda i: _skimage().exposure.rescale_intensity(i, out_range=(0.0, 1.0)),
        _varied(FLOAT),
        variant="skimage-float",
        tier=Close(rtol=0, atol=1.2e-7),
        reason="rescale_intensity computes float32 images in float32; cvref in float64, "
        "rounded once "
        "(float64 images agree to about 1e-16). Constant images are left out (see "
        "minmax_stretch/skimage-integer)",
    ),
)


def _skimage() -> Any:
    import skimage.exposure
    import skimage.util

    return skimage


# --- OpenCV compat profile: exact -------------------------------------------------------


def _gamma_lut(image: np.ndarray) -> Case:
    table = np.rint(255 * (np.arange(256) / 255) ** 0.5).astype(np.uint8)
    return Case((image, table))


register(
    opencv_entry("LUT", lambda: oc.lut_cases(), bench=Bench(_gamma_lut, dtypes=U8)),
    opencv_entry(
        "convertScaleAbs",
        lambda: oc.convert_scale_abs_cases(),
        bench=Bench(lambda i: Case((i,), {"alpha": 1.5, "beta": 10.0})),
    ),
    opencv_entry(
        "normalize",
        lambda: oc.normalize_integer_norm_cases(),
        bench=Bench(lambda i: Case((i, None, 0, 255, 32))),
    ),
    opencv_entry(
        "normalize",
        lambda: oc.normalize_float_norm_cases(),
        variant="opencv-float-norms",
        tier=Close(rtol=2.4e-7),
        reason="OpenCV sums float L1/L2 norms in SIMD blocks in an order not reproduced; cvref "
        "sums exactly (math.fsum). The norms differ by ~1e-15 relative, so the scale does too; "
        "float32 outputs then differ by at most 2 ulp, float64 outputs by ~1e-15",
    ),
    opencv_entry(
        "bitwise_not",
        image_cases(dtypes=ALL, overrange=True, nonfinite=True),
        bench=Bench(one_image),
    ),
    opencv_entry("add", lambda: oc.arithmetic_cases()),
    opencv_entry("subtract", lambda: oc.arithmetic_cases()),
    opencv_entry("multiply", lambda: oc.multiply_cases()),
    opencv_entry("addWeighted", lambda: oc.add_weighted_cases()),
)


# --- core vs OpenCV ---------------------------------------------------------------------


def _cv2() -> Any:
    import cv2

    return cv2


def _lut_recipe(table: np.ndarray) -> Any:
    """The OpenCV recipe for a point op: ``cv2.LUT`` with a precomputed uint8 table."""
    return lambda image, *_: _cv2().LUT(image, table)


_NEGATIVE_TABLE = (255 - np.arange(256)).astype(np.uint8)


def _gamma_table(g: float) -> np.ndarray:
    return np.rint(255 * (np.arange(256) / 255) ** g).astype(np.uint8)


def _cv2_lut_of(image: np.ndarray, lut: np.ndarray) -> np.ndarray:
    return _cv2().LUT(image, lut if lut.ndim == 1 else lut[None])


@st.composite
def _apply_lut_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=INTEGER))
    channels = 1 if img.ndim == 2 else img.shape[2]
    levels = 256 if img.dtype == np.uint8 else 65536
    dtype = draw(st.sampled_from(ALL))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    shape = (levels,) if draw(st.booleans()) or channels == 1 else (levels, channels)
    table = rng.uniform(-2, 2, shape) if dtype in FLOAT else rng.integers(0, 256, shape)
    return Case((img, table.astype(dtype)))


@st.composite
def _tint_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=INTEGER, channels=(3, 4)))
    return Case((img, tuple(draw(st.floats(0, 3)) for _ in range(img.shape[2]))))


@st.composite
def _brightness_cases(draw: st.DrawFn) -> Case:
    # cv2.add returns a (4, 1) array for a (1, 1) image and a scalar: not compared.
    img = draw(images(dtypes=INTEGER, channels=(1, 3)).filter(lambda i: i.shape != (1, 1)))
    return Case((img, float(draw(st.integers(-300, 300)))))


register(
    Entry(
        "negative",
        "opencv",
        core.negative,
        "cv2.bitwise_not",
        image_cases(dtypes=INTEGER),
    ),
    Entry(
        "negative",
        "opencv",
        core.negative,
        _lut_recipe(_NEGATIVE_TABLE),
        image_cases(dtypes=U8),
        variant="opencv-lut",
        bench=Bench(one_image, dtypes=U8),
    ),
    Entry(
        "gamma_correct",
        "opencv",
        lambda i: core.gamma_correct(i, 0.45),
        _lut_recipe(_gamma_table(0.45)),
        image_cases(dtypes=U8),
        variant="opencv-lut",
        bench=Bench(one_image, dtypes=U8),
    ),
    Entry(
        "apply_lut",
        "opencv",
        core.apply_lut,
        _cv2_lut_of,
        lambda: _apply_lut_cases(),
        bench=Bench(lambda i: Case((i, _gamma_table(0.45))), dtypes=U8),
    ),
    Entry(
        "tint",
        "opencv",
        lambda i, s: core.tint(i, s),
        lambda i, s: _cv2().multiply(i, s),
        lambda: _tint_cases(),
        examples=(Case((np.full((2, 2, 3), 100, np.uint8), (1.2, 1.0, 0.5)), label="warm tint"),),
    ),
    Entry(
        "adjust_brightness",
        "opencv",
        lambda i, b: core.adjust_brightness(i, b),
        lambda i, b: _cv2().add(i, b),
        lambda: _brightness_cases(),
        examples=(Case((np.array([[10, 250]], np.uint8), 10.0), label="saturates at 255"),),
    ),
)


@st.composite
def _contrast_cases(draw: st.DrawFn) -> Case:
    # alpha, beta >= 0: convertScaleAbs takes |.|, which contrast_stretch does not.
    img = draw(images(dtypes=U8))
    return Case((img, draw(st.floats(0, 4)), draw(st.floats(0, 100))))


@st.composite
def _minmax_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=U8, channels=(1, 3)))
    return Case((img, (draw(st.floats(0, 100)), draw(st.floats(150, 255)))))


_LEVELS = np.arange(256, dtype=np.uint8)[None]

register(
    Entry(
        "contrast_stretch",
        "opencv",
        core.contrast_stretch,
        lambda i, a, b: _cv2().convertScaleAbs(i, alpha=a, beta=b),
        lambda: _contrast_cases(),
        tier=Lsb(1, 1e-3),
        reason="convertScaleAbs evaluates alpha*I + beta as a float32 fused multiply-add with "
        "alpha and beta rounded to float32; cvref evaluates it in float64. Where the exact value "
        "is within float32 rounding of a .5 tie they round apart by one level (measured: 1.7e-6 "
        "of random pixels, 3.6% of (level, alpha, beta) triples near ties never exceed 1)",
        examples=(Case((_LEVELS[:, 109:110], 1.18, 76.88), label="109*1.18+76.88 = 205.5"),),
        bench=Bench(lambda i: Case((i, 1.5, 10.0)), dtypes=U8),
    ),
    Entry(
        "minmax_stretch",
        "opencv",
        lambda i, r: core.minmax_stretch(i, r),
        lambda i, r: _cv2().normalize(i, None, r[0], r[1], _cv2().NORM_MINMAX),
        lambda: _minmax_cases(),
        tier=Lsb(1, 1e-3),
        reason="cv2.normalize applies scale and shift as a float32 fused multiply-add; cvref "
        "evaluates the map in float64 with exact end points. Ties round apart by one level "
        "(measured: 1.2e-5 of random pixels); constant images map to the low end in both",
        examples=(
            Case((np.array([[0, 222, 255]], np.uint8), (36.04, 220.5)), label="max -> 220.5"),
        ),
        bench=Bench(lambda i: Case((i, (0.0, 255.0))), dtypes=U8),
    ),
)
