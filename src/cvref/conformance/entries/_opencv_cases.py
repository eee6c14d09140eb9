"""Case strategies for the OpenCV compat entries (the arguments cv2 takes)."""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from cvref.conformance._registry import Case
from cvref.conformance.strategies import image_pairs, images

ALL = ("uint8", "uint16", "float32", "float64")
DEPTHS = [-1, 0, 2, 5, 6]  # -1, CV_8U, CV_16U, CV_32F, CV_64F


@st.composite
def lut_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=("uint8",)))
    channels = 1 if img.ndim == 2 else img.shape[2]
    dtype = draw(st.sampled_from(ALL))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    if dtype in ("uint8", "uint16"):
        values = rng.integers(0, np.iinfo(dtype).max, 256 * channels, endpoint=True)
    else:
        values = rng.uniform(-2, 2, 256 * channels)
    values = values.astype(dtype)
    layout = draw(st.sampled_from(["flat", "row", "column", "per-channel"]))
    if layout == "per-channel":
        lut = values.reshape(1, 256, channels)
    else:
        lut = values[:256].reshape({"flat": (256,), "row": (1, 256), "column": (256, 1)}[layout])
    return Case((img, lut))


def _scale_for(img: np.ndarray) -> st.SearchStrategy[float]:
    big = 300.0 if img.dtype.kind == "f" else 4.0
    return st.floats(-big, big)


@st.composite
def convert_scale_abs_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=ALL, overrange=True))
    return Case((img,), {"alpha": draw(_scale_for(img)), "beta": draw(st.floats(-300, 300))})


@st.composite
def normalize_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=ALL, overrange=True))
    norm = draw(st.sampled_from([1, 2, 4, 32]))
    alpha = draw(st.floats(-300, 300))
    beta = draw(st.floats(-300, 300))
    mask = None
    if draw(st.booleans()) and (norm != 32 or img.ndim == 2):
        mask = draw(_masks(img))
    return Case((img, None, alpha, beta, norm, draw(st.sampled_from(DEPTHS)), mask))


@st.composite
def normalize_integer_norm_cases(draw: st.DrawFn) -> Case:
    """L1/L2 norms of integer images, INF and MINMAX of any (their norms are exact)."""
    case = draw(normalize_cases())
    img, norm = case.args[0], case.args[4]
    if img.dtype.kind == "f" and norm in (2, 4):
        args = list(case.args)
        args[4] = draw(st.sampled_from([1, 32]))
        if args[4] == 32 and img.ndim == 3:
            args[6] = None
        return Case(tuple(args))
    return case


@st.composite
def normalize_float_norm_cases(draw: st.DrawFn) -> Case:
    """L1/L2 norms of float images, to float outputs."""
    img = draw(images(dtypes=("float32", "float64"), overrange=True))
    mask = draw(_masks(img)) if draw(st.booleans()) else None
    return Case(
        (
            img,
            None,
            draw(st.floats(-300, 300)),
            0.0,
            draw(st.sampled_from([2, 4])),
            draw(st.sampled_from([-1, 5, 6])),
            mask,
        )
    )


def _scalar(draw: st.DrawFn) -> float:
    return draw(st.sampled_from([0.0, 1.0, -3.0, 2.5, 255.0, 1e6]) | st.floats(-300, 300))


@st.composite
def arithmetic_cases(draw: st.DrawFn) -> Case:
    """src1, then an array of the same or another dtype, a number or a tuple; a mask,
    a dtype."""
    a, b = draw(image_pairs(dtypes=ALL, overrange=True))
    kinds = ["array", "other dtype", "plane", "number", "tuple"]
    if a.shape == (1, 1):
        kinds = ["array", "other dtype"]  # cv2 returns (4, 1) for a (1, 1) array and a scalar
    kind = draw(st.sampled_from(kinds))
    kwargs: dict[str, object] = {}
    if kind == "number":
        b = _scalar(draw)
    elif kind == "tuple":
        b = tuple(_scalar(draw) for _ in range(draw(st.integers(1, 4))))
    elif kind == "other dtype":
        b = draw(
            images(dtypes=ALL, channels=(1,), overrange=True)
            .filter(lambda x: x.size > 0)
            .map(lambda x: np.resize(x, a.shape).astype(x.dtype))
        )
        kwargs["dtype"] = draw(st.sampled_from(DEPTHS))
    elif kind == "plane" and a.ndim == 3:
        b = np.ascontiguousarray(b[..., 0])
    if draw(st.booleans()):
        kwargs["mask"] = draw(_masks(a))
    if "dtype" not in kwargs and draw(st.booleans()):
        kwargs["dtype"] = draw(st.sampled_from(DEPTHS))
    return Case((a, b), kwargs)


def _masks(img: np.ndarray) -> st.SearchStrategy[np.ndarray]:
    return st.integers(0, 2**32 - 1).map(
        lambda s: (np.random.default_rng(s).random(img.shape[:2]) < 0.5).astype(np.uint8)
    )


@st.composite
def multiply_cases(draw: st.DrawFn) -> Case:
    a, b = draw(image_pairs(dtypes=ALL, overrange=True))
    scale = draw(st.sampled_from([1.0, 0.5, 1 / 255, 3.0]) | st.floats(-2, 2))
    return Case((a, b), {"scale": scale})


@st.composite
def add_weighted_cases(draw: st.DrawFn) -> Case:
    a, b = draw(image_pairs(dtypes=ALL, overrange=True))
    alpha, beta = draw(st.floats(-2, 2)), draw(st.floats(-2, 2))
    gamma = draw(st.floats(-300, 300))
    return Case((a, alpha, b, beta, gamma))


def psnr_cases(dtypes: tuple[str, ...] = ("uint8", "uint16")) -> st.SearchStrategy[Case]:
    return st.tuples(
        image_pairs(dtypes=dtypes), st.sampled_from([255.0, 1.0, 65535.0]) | st.floats(0.5, 1e4)
    ).map(lambda t: Case((*t[0], t[1])))
