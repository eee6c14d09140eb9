"""scikit-image colour profile (`cvref.compat.skimage`, ``skimage.color``): exact entries.

Every conversion is drawn in uint8, uint16, float32 and float64 (floats mapped into
the space's natural range, and half of them beyond it: out-of-gamut colours,
negative values, NaN and infinities), as (H, W, 3) images, (N, 3) lists of colours
and single (3,) pixels, with the channel axis moved to every position through
``channel_axis``; the CIE conversions also draw every illuminant/observer pair.
Fixed examples add the other dtypes scikit-image takes (float16, int16, bool).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance.entries._common import SK
from cvref.conformance.strategies import images, make_image

ALL = ("uint8", "uint16", "float32", "float64")

#: Natural float range (low, high) per channel of each space; unit images are mapped
#: onto it (and [-0.5, 1.5] images beyond it).
_RANGES: dict[str, tuple[tuple[float, ...], tuple[float, ...]]] = {
    "rgb": ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0)),
    "hsv": ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0)),
    "xyz": ((0.0, 0.0, 0.0), (0.96, 1.0, 1.09)),
    "lab": ((0.0, -128.0, -128.0), (100.0, 128.0, 128.0)),
    "luv": ((0.0, -134.0, -140.0), (100.0, 220.0, 122.0)),
    "ycbcr": ((16.0, 16.0, 16.0), (235.0, 240.0, 240.0)),
    "yuv": ((0.0, -0.436, -0.615), (1.0, 0.436, 0.615)),
}

#: Every (illuminant, observer) pair scikit-image knows, some in lower case.
_WHITES = st.sampled_from(
    [(i, o) for i in ("A", "B", "C", "D50", "D55", "D65", "D75", "E") for o in ("2", "10", "R")]
    + [("d65", "10"), ("d50", "r"), ("e", "2")]
)


def _to_space(img: np.ndarray, space: str) -> np.ndarray:
    """A float image in [0, 1] (or beyond) mapped onto the space's range; integers as drawn."""
    if img.dtype.kind != "f" or space in ("rgb", "hsv"):
        return img
    lo, hi = (np.array(v) for v in _RANGES[space])
    with np.errstate(invalid="ignore"):
        return (lo + img.astype(np.float64) * (hi - lo)).astype(img.dtype)


@st.composite
def _colours(draw: st.DrawFn, space: str, nonfinite: bool = True) -> tuple[np.ndarray, int | None]:
    """(array, channel_axis): (H, W, 3), (N, 3) or (3,), channels moved to `channel_axis`."""
    img = draw(images(dtypes=ALL, channels=(3,), overrange=True, nonfinite=nonfinite))
    img = _to_space(img, space)
    layout = draw(st.sampled_from(["image", "image", "list", "pixel"]))
    if layout == "list":
        img = img.reshape(-1, 3)
    elif layout == "pixel":
        img = img[0, 0]
    axis = draw(st.sampled_from([None, -1, *range(img.ndim - 1)]))
    if axis is None or axis == -1:
        return img, axis
    return np.moveaxis(img, -1, axis), axis


def _conversion(space: str, *, white: bool = False, nonfinite: bool = True) -> Any:
    def cases() -> st.SearchStrategy[Case]:
        @st.composite
        def build(draw: st.DrawFn) -> Case:
            arr, axis = draw(_colours(space, nonfinite))
            kwargs: dict[str, Any] = {} if axis is None else {"channel_axis": axis}
            if white and draw(st.booleans()):
                kwargs["illuminant"], kwargs["observer"] = draw(_WHITES)
            return Case((arr,), kwargs)

        return build()

    return cases


def _odd_dtypes(space: str) -> tuple[Case, ...]:
    """float16, int16, int8 and bool inputs, which scikit-image converts as well."""
    base = _to_space(make_image((4, 5, 3), "float64", "uniform", 11, overrange=True), space)
    cases = [
        Case((base.astype(np.float16),), label="float16"),
        Case((make_image((4, 5, 3), "uint16", "uniform", 12).view(np.int16),), label="int16"),
        Case((make_image((3, 3), "uint8", "extremes", 13).reshape(3, 3) > 0,), label="bool"),
    ]
    if space != "ycbcr":  # ycbcr2rgb refuses int8 and bool, as scikit-image does
        cases.append(
            Case((make_image((2, 6, 3), "uint8", "uniform", 14).view(np.int8),), label="int8")
        )
    else:
        cases.pop()
    return tuple(cases)


def _sk_color() -> Any:
    from skimage import color

    return color


def _sk_rgb2hsv(rgb: Any, **kwargs: Any) -> np.ndarray:
    """scikit-image's rgb2hsv with the hue of NaN pixels set to 0.

    scikit-image leaves that hue uninitialised (it differs from run to run), so it
    cannot be compared; cvref returns 0 there (S and V are 0 in both).
    """
    out = _sk_color().rgb2hsv(rgb, **kwargs)
    axis = kwargs.get("channel_axis", -1)
    axis = -1 if axis is None else axis
    nan_pixel = np.isnan(np.moveaxis(np.asarray(rgb, np.float64), axis, -1)).any(axis=-1)
    np.moveaxis(out, axis, -1)[..., 0][nan_pixel] = 0
    return out


# (name, input space, takes illuminant/observer)
_CONVERSIONS: tuple[tuple[str, str, bool], ...] = (
    ("rgb2gray", "rgb", False),
    ("hsv2rgb", "hsv", False),
    ("rgb2xyz", "rgb", False),
    ("xyz2rgb", "xyz", False),
    ("xyz2lab", "xyz", True),
    ("lab2xyz", "lab", True),
    ("rgb2lab", "rgb", True),
    ("lab2rgb", "lab", True),
    ("xyz2luv", "xyz", True),
    ("luv2xyz", "luv", True),
    ("rgb2luv", "rgb", False),
    ("luv2rgb", "luv", False),
    ("rgb2ycbcr", "rgb", False),
    ("ycbcr2rgb", "ycbcr", False),
    ("rgb2yuv", "rgb", False),
    ("yuv2rgb", "yuv", False),
)

_BENCHED = {"rgb2gray", "rgb2lab", "lab2rgb", "rgb2ycbcr"}

register(
    *(
        Entry(
            name,
            "skimage",
            SK + name,
            "skimage.color." + name,
            _conversion(space, white=white),
            compat=name,
            examples=_odd_dtypes(space),
            bench=Bench(lambda i: Case((i,)), dtypes=("uint8", "float32"), channels=(3,))
            if name in _BENCHED
            else None,
        )
        for name, space, white in _CONVERSIONS
    ),
    Entry(
        "rgb2hsv",
        "skimage",
        SK + "rgb2hsv",
        _sk_rgb2hsv,
        _conversion("rgb"),
        compat="rgb2hsv",
        examples=_odd_dtypes("rgb"),
        bench=Bench(lambda i: Case((i,)), dtypes=("uint8", "float32"), channels=(3,)),
    ),
)


# --- gray2rgb -----------------------------------------------------------------------------


@st.composite
def _gray_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=ALL, channels=(1,), overrange=True, nonfinite=True))
    if draw(st.booleans()):
        img = img[0]  # 1-D
    axis = draw(st.sampled_from([None, *range(-img.ndim - 1, img.ndim + 1)]))
    return Case((img,), {} if axis is None else {"channel_axis": axis})


register(
    Entry(
        "gray2rgb",
        "skimage",
        SK + "gray2rgb",
        "skimage.color.gray2rgb",
        lambda: _gray_cases(),
        compat="gray2rgb",
        examples=(
            Case((np.array([[True, False]]),), label="bool"),
            Case((np.float64(0.5),), label="0-d"),
            Case((np.arange(6, dtype=np.int16).reshape(2, 3),), label="int16"),
        ),
    ),
)


# --- colour difference ----------------------------------------------------------------------


@st.composite
def _lab_pairs(draw: st.DrawFn, ciede2000: bool) -> Case:
    """Two L*a*b* arrays: independent, near each other, gray (C = 0), opposite hues or with
    special values; broadcast shapes and moved channel axes."""
    dtype = draw(st.sampled_from(["float64", "float64", "float32", "uint8"]))
    n = draw(st.integers(1, 200))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    wide = draw(st.booleans())
    lo, hi = ((-20, -300, -300), (150, 300, 300)) if wide else ((0, -110, -110), (100, 110, 110))
    first = rng.uniform(lo, hi, (n, 3))
    kind = draw(st.sampled_from(["independent", "near", "gray", "opposite", "special"]))
    if kind == "independent":
        second = rng.uniform(lo, hi, (n, 3))
    elif kind == "near":
        second = first + rng.normal(0, draw(st.sampled_from([1e-6, 0.01, 1.0])), (n, 3))
    elif kind == "gray":
        first[: n // 2 + 1, 1:] = 0
        second = rng.uniform(lo, hi, (n, 3))
        second[n // 3 :, 1:] = 0
    elif kind == "opposite":
        second = first * np.array([1.0, -1.0, -1.0])
    else:
        values = np.array([0.0, 1.0, -1.0, np.nan, np.inf, -np.inf, 1e-300, 1e300, 100.0])
        first = rng.choice(values, (n, 3))
        second = rng.choice(values, (n, 3))
    if dtype == "uint8":
        first, second = (
            np.clip(np.nan_to_num(x), 0, 255).astype(np.uint8) for x in (first, second)
        )
    else:
        with np.errstate(over="ignore"):  # 1e300 becomes inf in float32
            first, second = first.astype(dtype), second.astype(dtype)
    layout = draw(st.sampled_from(["list", "image", "broadcast", "pixel"]))
    if layout == "image" and n >= 4:
        rows = n // 2
        first, second = (
            first[: 2 * rows].reshape(rows, 2, 3),
            second[: 2 * rows].reshape(rows, 2, 3),
        )
    elif layout == "broadcast":
        first, second = first[:, None, :], second[None, : max(1, n // 3), :]
    elif layout == "pixel":
        first, second = first[0], second[0]
    kwargs: dict[str, Any] = {}
    if first.ndim > 1 and draw(st.booleans()):
        axis = draw(st.integers(0, first.ndim - 1))
        first, second = np.moveaxis(first, -1, axis), np.moveaxis(second, -1, axis)
        kwargs["channel_axis"] = axis
    if ciede2000:
        for k in ("kL", "kC", "kH"):
            if draw(st.booleans()):
                kwargs[k] = draw(st.sampled_from([1, 2, 0.5]) | st.floats(0.1, 5.0))
    return Case((first, second), kwargs)


register(
    Entry(
        "deltaE_cie76",
        "skimage",
        SK + "deltaE_cie76",
        "skimage.color.deltaE_cie76",
        lambda: _lab_pairs(False),
        compat="deltaE_cie76",
        examples=(
            Case(
                (np.ones((4, 1, 3), np.float16), np.zeros((5, 3), np.float16)),
                label="float16, broadcast across ndim",
            ),
            Case((np.ones((3, 4)), np.zeros((3, 4))), {"channel_axis": 0}, "4 channels, axis 0"),
        ),
    ),
    Entry(
        "deltaE_ciede2000",
        "skimage",
        SK + "deltaE_ciede2000",
        "skimage.color.deltaE_ciede2000",
        lambda: _lab_pairs(True),
        compat="deltaE_ciede2000",
        examples=(
            Case(
                (np.array([50.0, 2.6772, -79.7751]), np.array([50.0, 0.0, -82.7485])),
                label="Sharma's pair 1",
            ),
            Case(
                (np.array([50.0, 2.5, 0.0], np.float32), np.array([73.0, 25.0, -18.0], np.float32)),
                {"kL": np.float64(2.0)},
                label="float32 with a numpy float64 weight",
            ),
            Case(
                (make_image((6, 5, 3), "float64", "uniform", 21) * 100,) * 2,
                {"channel_axis": 5},
                label="channel_axis taken modulo ndim",
            ),
        ),
        bench=Bench(
            lambda i: Case((i.astype(np.float64) * 100, i[::-1].astype(np.float64) * 100)),
            dtypes=("float64",),
            channels=(3,),
        ),
    ),
)
