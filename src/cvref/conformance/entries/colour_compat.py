"""The colour-science profile (`cvref.compat.colour`) against colour-science 0.4.7."""

from __future__ import annotations

import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref.conformance._registry import Case, Entry, register
from cvref.conformance.strategies import FILLS, images, make_image

CO = "cvref.compat.colour."
_DTYPES = ("float64", "float64", "float32", "uint8")
_UNIT = ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
_LAB = ((0.0, -120.0, -120.0), (100.0, 120.0, 120.0))
_XY = {
    "D65": (0.3127, 0.3290),
    "D50": (0.3457, 0.3585),
    "A": (0.44757, 0.40745),
    "near D65": (0.31271, 0.32902),
}


def _oracle(name: str, **fixed: Any) -> Callable[..., Any]:
    """``colour.<name>`` called with its warnings silenced (ColourUsageWarning etc.)."""

    def call(*args: Any, **kwargs: Any) -> Any:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            import colour

            return getattr(colour, name)(*args, **fixed, **kwargs)

    return call


def _scaled(x: np.ndarray, span: tuple[tuple[float, ...], tuple[float, ...]]) -> np.ndarray:
    """Float arrays mapped from the unit range onto `span` (NaN and views kept for the
    unit range); integers left as numbers."""
    if x.dtype.kind != "f" or span == _UNIT:
        return x
    lo, hi = (np.array(v[: x.shape[-1]]) for v in span)
    return (lo + (hi - lo) * x).astype(x.dtype)


@st.composite
def _array(
    draw: st.DrawFn,
    span: tuple[tuple[float, ...], tuple[float, ...]] = _UNIT,
    *,
    channels: int = 3,
    dtypes: tuple[str, ...] = _DTYPES,
    nonfinite: bool = True,
) -> np.ndarray:
    """A (3,) triple, an (N, 3) list or an (H, W, 3) image (views included); floats in
    the range, out of it (negative too) and, where asked, NaN/inf."""
    dtype = draw(st.sampled_from(dtypes))
    form = draw(st.sampled_from(["pixel", "rows", "image", "image"]))
    if form == "image":
        x = draw(images(dtypes=(dtype,), channels=(channels,), overrange=True, nonfinite=nonfinite))
    else:
        shape = (channels,) if form == "pixel" else (draw(st.integers(1, 300)), channels)
        x = make_image(
            shape,
            dtype,
            draw(st.sampled_from(FILLS)),
            draw(st.integers(0, 2**32 - 1)),
            overrange=draw(st.booleans()),
            nonfinite=nonfinite and form == "rows" and draw(st.booleans()),
        )
    return _scaled(x, span)


def _cases(span: Any = _UNIT, **options: Any) -> Callable[[], st.SearchStrategy[Case]]:
    def cases() -> st.SearchStrategy[Case]:
        return _array(span, **options).map(lambda x: Case((x,)))

    return cases


def _illuminant_cases(
    span: Any, transforms: tuple[str | None, ...] = ()
) -> Callable[[], st.SearchStrategy[Case]]:
    """Arrays with an `illuminant` (and a chromatic adaptation transform) drawn too."""

    @st.composite
    def build(draw: st.DrawFn) -> Case:
        x = draw(_array(span))
        kwargs: dict[str, Any] = {
            "illuminant": np.array(draw(st.sampled_from(sorted(_XY.values()))))
        }
        if transforms:
            kwargs["chromatic_adaptation_transform"] = draw(st.sampled_from(transforms))
        return Case((x,), kwargs)

    return lambda: build()


_KS = ((0.2126, 0.0722), (0.299, 0.114), (0.2627, 0.0593), (0.2122, 0.0865))


@st.composite
def _ycbcr_cases(draw: st.DrawFn) -> Case:
    """Every combination of K, bit depths, legal/full range, int/float and clamping;
    integer input as code values (rounded, or not, and out of range)."""
    kw: dict[str, Any] = {
        "K": np.array(draw(st.sampled_from(_KS))),
        "in_bits": draw(st.sampled_from([8, 10, 12, 16])),
        "in_legal": draw(st.booleans()),
        "in_int": draw(st.booleans()),
        "out_bits": draw(st.sampled_from([8, 10, 12, 16])),
        "out_legal": draw(st.booleans()),
        "out_int": draw(st.booleans()),
        "clamp_int": draw(st.booleans()),
    }
    x = draw(_array(dtypes=("float64", "float64", "float32")))
    if kw["in_int"]:
        x = x.astype(np.float64) * (2 ** kw["in_bits"] - 1)
        if draw(st.booleans()):
            with np.errstate(invalid="ignore"):
                x = np.rint(x)
    return Case((x,), kw)


def _lab_pairs() -> st.SearchStrategy[Case]:
    @st.composite
    def build(draw: st.DrawFn) -> Case:
        a = draw(_array(_LAB, dtypes=("float64", "float64", "float32")))
        kind = draw(st.sampled_from(["independent", "identical", "near", "gray", "broadcast"]))
        rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
        if kind == "identical":
            b = a.copy()
        elif kind == "near":
            b = (a + rng.normal(0, 2, a.shape)).astype(a.dtype)
        elif kind == "gray":
            a = a.copy()
            a[..., 1:] = 0
            b = a.copy()
            b[..., 0] = rng.uniform(0, 100, b.shape[:-1])
        elif kind == "broadcast":
            b = rng.uniform(_LAB[0], _LAB[1], (3,))
        else:
            b = _scaled(make_image(a.shape, "float64", "uniform", int(rng.integers(2**31))), _LAB)
        method = draw(st.sampled_from(["CIE 2000", "CIE 1976"]))
        return Case((a, b), {"method": method})

    return build()


def _entry(name: str, cases: Callable[[], Any], *, variant: str = "", **fixed: Any) -> Entry:
    return Entry(
        name,
        "colour",
        CO + name if not fixed else _bound(name, fixed),
        _oracle(name, **fixed),
        cases,
        compat=name,
        variant=variant,
    )


def _bound(name: str, fixed: dict[str, Any]) -> Callable[..., Any]:
    def call(*args: Any, **kwargs: Any) -> Any:
        from cvref.compat import colour

        return getattr(colour, name)(*args, **fixed, **kwargs)

    return call


register(
    _entry("cctf_encoding", _cases()),
    _entry("cctf_decoding", _cases()),
    _entry("sRGB_to_XYZ", _cases()),
    _entry(
        "sRGB_to_XYZ",
        _illuminant_cases(_UNIT, ("CAT02", "Bradford", "Von Kries", "XYZ Scaling", None)),
        variant="colour-adaptation",
    ),
    _entry("sRGB_to_XYZ", _cases(), variant="colour-linear", apply_cctf_decoding=False),
    _entry("XYZ_to_sRGB", _cases()),
    _entry(
        "XYZ_to_sRGB",
        _illuminant_cases(_UNIT, ("CAT02", "Bradford", "Von Kries", "XYZ Scaling", None)),
        variant="colour-adaptation",
    ),
    _entry("XYZ_to_sRGB", _cases(), variant="colour-linear", apply_cctf_encoding=False),
    _entry("XYZ_to_Lab", _cases()),
    _entry("XYZ_to_Lab", _illuminant_cases(_UNIT), variant="colour-illuminant"),
    _entry("Lab_to_XYZ", _cases(_LAB)),
    _entry("Lab_to_XYZ", _illuminant_cases(_LAB), variant="colour-illuminant"),
    _entry("XYZ_to_Luv", _cases()),
    _entry("XYZ_to_Luv", _illuminant_cases(_UNIT), variant="colour-illuminant"),
    _entry("Luv_to_XYZ", _cases(_LAB)),
    _entry("Luv_to_XYZ", _illuminant_cases(_LAB), variant="colour-illuminant"),
    _entry("RGB_to_HSV", _cases()),
    _entry("HSV_to_RGB", _cases()),
    _entry("RGB_to_HSL", _cases()),
    # Infinite H or L are left out: colour-science's channel selection for them is
    # not modelled (documented in HSL_to_RGB); NaN is included.
    Entry(
        "HSL_to_RGB",
        "colour",
        CO + "HSL_to_RGB",
        _oracle("HSL_to_RGB"),
        lambda: _array().filter(lambda x: not np.isinf(x).any()).map(lambda x: Case((x,))),
        compat="HSL_to_RGB",
    ),
    _entry("RGB_to_YCbCr", _cases()),
    _entry("RGB_to_YCbCr", lambda: _ycbcr_cases(), variant="colour-parameters"),
    _entry("YCbCr_to_RGB", _cases()),
    _entry("YCbCr_to_RGB", lambda: _ycbcr_cases(), variant="colour-parameters"),
    _entry("RGB_to_CMY", _cases()),
    _entry("CMY_to_RGB", _cases()),
    _entry("CMY_to_CMYK", _cases()),
    _entry("CMYK_to_CMY", _cases(channels=4)),
    Entry(
        "delta_E",
        "colour",
        CO + "delta_E",
        _oracle("delta_E"),
        _lab_pairs,
        compat="delta_E",
    ),
    _entry(
        "delta_E",
        lambda: _lab_pairs().map(lambda c: Case(c.args)),
        variant="colour-default",
    ),
    _entry(
        "delta_E",
        lambda: _lab_pairs().map(lambda c: Case(c.args)),
        variant="colour-cie2000-alias",
        method="cie2000",
    ),
    _entry(
        "delta_E",
        lambda: _lab_pairs().map(lambda c: Case(c.args)),
        variant="colour-cie1976-alias",
        method="CIE1976",
    ),
)
