"""``cv2.resize`` (`cvref.compat.opencv.resize`) against OpenCV 5.1.

Random size pairs in both forms: ``dsize`` (any output size, integer factors too) and
``fx``/``fy`` (random factors and the simple ones 1/4 .. 4, whose sampling step is
``1 / fx``, not src / dst). With IPP off every interpolation is OpenCV's own kernel;
with IPP on (the default) 8U CUBIC, 32F LINEAR/CUBIC and 64F LINEAR go to Intel IPP.

Float images hold values outside [0, 1], NaN and infinities in every entry but the two
that IPP computes with a tolerance (``cv2-ipp-f32``, ``cv2-ipp-f64``, data in [0, 1]):
their tolerance is measured on [0, 1] and grows with the data, and IPP's bilinear is
``x0 + a (x1 - x0)``, so an infinity next to a finite value gives NaN where OpenCV's own
kernel (``w0 x0 + w1 x1``), and cvref, give the infinity; its float32 CUBIC spreads NaN
otherwise too. cvref does not model IPP's arithmetic.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Close, Lsb
from cvref.conformance.entries._common import CV
from cvref.conformance.strategies import images

_SIMPLE = (0.25, 1 / 3, 0.5, 2.0, 3.0, 4.0)


@st.composite
def _resize_cases(
    draw: st.DrawFn, interpolations: Sequence[int], dtypes: Sequence[str], extreme: bool
) -> Case:
    code = draw(st.sampled_from(list(interpolations)))
    img = draw(images(dtypes=dtypes, channels=(1, 2, 3, 4), overrange=extreme, nonfinite=extreme))
    h, w = img.shape[:2]
    form = draw(st.sampled_from(["dsize", "factor", "simple", "divide"]))
    if form == "dsize":
        dsize = (draw(st.integers(1, 60)), draw(st.integers(1, 60)))
        return Case((img, dsize), {"interpolation": code}, label="dsize")
    if form == "divide":  # integer downscale factors through dsize
        k = draw(st.sampled_from([2, 3, 4]))
        return Case((img, (max(1, w // k), max(1, h // k))), {"interpolation": code}, "divide")
    pick = st.sampled_from(_SIMPLE) if form == "simple" else st.floats(0.2, 3.0)
    fx, fy = draw(pick), draw(pick)
    fx = max(fx, 0.51 / w)  # at least one output pixel
    fy = max(fy, 0.51 / h)
    return Case((img, None), {"fx": fx, "fy": fy, "interpolation": code}, label="fx/fy")


def _cases(interpolations: Sequence[int], dtypes: Sequence[str], *, extreme: bool = True) -> Any:
    """Random cases; with `extreme`, float images hold values outside [0, 1], NaN and infinities."""
    return lambda: _resize_cases(interpolations, dtypes, extreme)


def _no_ipp(src: np.ndarray, dsize: Any, **kwargs: Any) -> np.ndarray:
    from cvref.compat import opencv

    return opencv.resize(src, dsize, ipp=False, **kwargs)


def _resize_entry(cases: Any, variant: str, **kw: Any) -> Entry:
    """``cvref.compat.opencv.resize`` against ``cv2.resize`` (IPP as OpenCV's default)."""
    return Entry("resize", "opencv", CV + "resize", "cv2.resize", cases, variant=variant, **kw)


def _no_ipp_entry(cases: Any, variant: str, **kw: Any) -> Entry:
    """``cvref.compat.opencv.resize`` against ``cv2.resize``, both with IPP off."""
    return Entry("resize", "opencv", _no_ipp, "cv2.resize", cases, variant=variant, ipp=False, **kw)


_ALL = (0, 1, 2, 3, 4, 5, 6)
_U8_F32 = ("uint8", "float32")

register(
    _resize_entry(
        _cases((0, 1, 3, 4, 5, 6), ("uint8",)),
        "cv2",
        compat="resize",
        bench=Bench(lambda i: Case((i, (1280, 720))), dtypes=_U8_F32, channels=(1, 3)),
    ),
    _resize_entry(
        _cases((0, 3, 4, 6), ("float32", "uint16", "float64")),  # LANCZOS4 stays native
        "cv2-float",
    ),
    _resize_entry(_cases((2,), ("float64",)), "cv2-f64-cubic"),  # native with IPP on
    _resize_entry(_cases((5,), ("uint16",)), "cv2-u16-linear-exact"),  # 16.16 then 32.32
    _no_ipp_entry(
        _cases(_ALL, ("uint8",)),
        "cv2-ipp-off",
        examples=(
            Case((np.arange(48, dtype=np.float32).reshape(4, 12), (6, 2)), {"interpolation": 1}),
            Case((np.arange(60, dtype=np.uint8).reshape(5, 12), None), {"fx": 0.5, "fy": 0.5}),
        ),
    ),
    _no_ipp_entry(_cases((0, 1, 2, 3, 5, 6), ("float32",)), "cv2-ipp-off-f32"),
    _no_ipp_entry(_cases((0, 1, 3, 5, 6), ("uint16",)), "cv2-ipp-off-u16"),
    _no_ipp_entry(_cases(_ALL, ("float64",)), "cv2-ipp-off-f64"),
    _resize_entry(
        _cases((2,), ("uint8",)),
        "cv2-ipp-u8-cubic",
        tier=Lsb(1, 0.04),
        reason="with IPP on (OpenCV's default) 8U INTER_CUBIC runs in Intel IPP, whose rounding "
        "is not public; cvref computes OpenCV's own kernel (exact with IPP off). Measured over "
        "100 random size pairs: 2.5% of values differ, by one",
    ),
    _resize_entry(
        _cases((1, 2, 5), ("float32",), extreme=False),  # IPP: see the module notes
        "cv2-ipp-f32",
        tier=Close(rtol=0, atol=4e-6),
        reason="with IPP on (OpenCV's default) 32F INTER_LINEAR (also INTER_LINEAR_EXACT, which "
        "falls back to it) and INTER_CUBIC run in Intel IPP "
        "(its own weights and sums); cvref computes OpenCV's own kernels, exact with IPP off. "
        "Measured on 0..255 data: 38% (linear) / 19% (cubic) of values exact, max 7.6e-4, "
        "i.e. about 3e-6 of the range",
    ),
    _resize_entry(
        _cases((1, 5), ("float64",), extreme=False),
        "cv2-ipp-f64",
        tier=Close(rtol=0, atol=4e-6),
        reason="with IPP on (OpenCV's default) 64F INTER_LINEAR (also INTER_LINEAR_EXACT, which "
        "falls back to it) runs in Intel IPP, whose arithmetic is not public; cvref computes "
        "OpenCV's own kernel, exact with IPP off. IPP's results equal bilinear weights from "
        "double source coordinates to 6e-14, OpenCV's kernel rounds the coordinates to float32, "
        "so |d| <= |f| 2**-24 times the step between neighbours: it grows with the image "
        "(1.6e-5 on [0, 1] noise at 480 columns). Measured on sides <= 40, 600 random size "
        "pairs: about 75% of values differ, max 2.8e-6 on [0, 1] data",
    ),
    _no_ipp_entry(
        _cases((4,), ("float32",)),
        "cv2-lanczos-f32",  # exact since the float32 distances f32(a + 3) - k
    ),
    _no_ipp_entry(
        _cases((2, 4), ("uint16",)),
        "cv2-u16-cubic",  # vertical sums: CUBIC 8 lanes reversed, LANCZOS4 forward
    ),
)
