"""``skimage.transform`` (`cvref.compat.skimage`): warp, resize, rescale, rotate and
the homography classes, against scikit-image 0.26.

Inverse maps are random well-conditioned affine and mild projective 3x3 matrices
(rotation, scale 0.6..1.7, shear, translation about the image). Order 0 is exact;
orders 1 and 3 agree within 1e-6 of the [0, 1] range: float32 images keep their
float32 coordinates and horizontal blends, the rest is float64.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Close
from cvref.conformance.entries._common import SK
from cvref.conformance.strategies import images

_MODES = ("constant", "edge", "symmetric", "reflect", "wrap")
_DTYPES = ("uint8", "uint16", "float32", "float64")


@st.composite
def _matrix(draw: st.DrawFn, h: int, w: int, projective: bool = True) -> np.ndarray:
    angle = draw(st.floats(-math.pi, math.pi))
    scale = draw(st.floats(0.6, 1.7))
    shear = draw(st.floats(-0.25, 0.25))
    tx, ty = draw(st.floats(-w / 2, w / 2)), draw(st.floats(-h / 2, h / 2))
    c, s = math.cos(angle) * scale, math.sin(angle) * scale
    m = np.array([[c, -s + shear, tx], [s, c, ty], [0.0, 0.0, 1.0]])
    if projective and draw(st.booleans()):
        m[2, :2] = [draw(st.floats(-2e-3, 2e-3)), draw(st.floats(-2e-3, 2e-3))]
    return m


@st.composite
def _warp_cases(draw: st.DrawFn, orders: tuple[int, ...]) -> Case:
    img = draw(images(dtypes=_DTYPES, channels=(1, 3)))
    h, w = img.shape[:2]
    kwargs: dict[str, Any] = {
        "order": draw(st.sampled_from(orders)),
        "mode": draw(st.sampled_from(_MODES)),
        "cval": draw(st.sampled_from([0.0, 0.25, 1.0])),
        "clip": draw(st.booleans()),
    }
    if draw(st.booleans()):
        kwargs["output_shape"] = (draw(st.integers(1, 40)), draw(st.integers(1, 40)))
    if kwargs["order"] == 0:
        kwargs["preserve_range"] = draw(st.booleans())
    return Case((img, draw(_matrix(h, w))), kwargs)


@st.composite
def _resize_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=_DTYPES, channels=(1, 3)))
    shape = (draw(st.integers(1, 50)), draw(st.integers(1, 50)))
    kwargs = {
        "order": draw(st.sampled_from([0, 1])),
        "mode": draw(st.sampled_from(_MODES)),
        "cval": draw(st.sampled_from([0.0, 0.5])),
        "anti_aliasing": False,
    }
    return Case((img, shape), kwargs)


@st.composite
def _rescale_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=_DTYPES, channels=(1, 3)))
    kwargs: dict[str, Any] = {
        "order": draw(st.sampled_from([0, 1])),
        "mode": draw(st.sampled_from(_MODES)),
        "anti_aliasing": False,
    }
    if img.ndim == 3 and draw(st.booleans()):
        kwargs["channel_axis"] = -1
    return Case((img, draw(st.sampled_from([0.5, 0.7, 1.3, 2.0]))), kwargs)


def _sigma(draw: st.DrawFn, ndim: int) -> Any:
    """None (the default per axis), one sigma for every axis, or one per axis (some 0)."""
    kind = draw(st.sampled_from(["default", "default", "scalar", "per-axis"]))
    if kind == "default":
        return None
    if kind == "scalar":
        return draw(st.floats(0, 3))
    return tuple(draw(st.sampled_from([0.0, 0.3, 1.0, 2.2])) for _ in range(ndim))


@st.composite
def _antialias_cases(draw: st.DrawFn, rescale: bool) -> Case:
    """Downsizing with the default ``anti_aliasing=None`` (the Gaussian is on unless the
    image is integer with order 0) or ``True``, and default or explicit sigmas."""
    img = draw(images(dtypes=_DTYPES, channels=(1, 3)))
    kwargs: dict[str, Any] = {
        "order": draw(st.sampled_from([0, 1])),
        "mode": draw(st.sampled_from(_MODES)),
        "cval": draw(st.sampled_from([0.0, 0.3, 1.0])),
        "clip": draw(st.booleans()),
        "preserve_range": draw(st.booleans()),
        "anti_aliasing": draw(st.sampled_from([None, True])),
    }
    if rescale:
        if img.ndim == 3 and draw(st.booleans()):
            kwargs["channel_axis"] = -1
        kwargs["anti_aliasing_sigma"] = _sigma(draw, img.ndim)
        return Case((img, draw(st.floats(0.1, 1.0))), kwargs)
    h, w = img.shape[:2]
    if draw(st.booleans()):  # the rows downsized (unless h == 1), the columns either way
        shape = (draw(st.integers(1, max(1, h - 1))), draw(st.integers(1, w + 2)))
    else:
        shape = (draw(st.integers(1, h + 2)), draw(st.integers(1, max(1, w - 1))))
    kwargs["anti_aliasing_sigma"] = _sigma(draw, img.ndim)
    return Case((img, shape), kwargs)


@st.composite
def _rotate_cases(draw: st.DrawFn, orders: tuple[int, ...]) -> Case:
    img = draw(images(dtypes=_DTYPES, channels=(1, 3)))
    kwargs: dict[str, Any] = {
        "resize": draw(st.booleans()),
        "order": draw(st.sampled_from(orders)),
        "mode": draw(st.sampled_from(_MODES)),
    }
    if draw(st.booleans()):
        kwargs["center"] = (draw(st.floats(0, 20)), draw(st.floats(0, 20)))
    angle = draw(st.one_of(st.floats(-180, 180), st.sampled_from([90.0, -90.0, 180.0, 30.0])))
    return Case((img, angle), kwargs)


@st.composite
def _affine_params(draw: st.DrawFn) -> Case:
    kwargs: dict[str, Any] = {"rotation": draw(st.floats(-math.pi, math.pi))}
    kwargs["translation"] = (draw(st.floats(-50, 50)), draw(st.floats(-50, 50)))
    kwargs["scale"] = (draw(st.floats(0.1, 5)), draw(st.floats(0.1, 5)))
    shear = draw(st.one_of(st.floats(-1, 1), st.tuples(st.floats(-1, 1), st.floats(-1, 1))))
    kwargs["shear"] = shear
    return Case((), kwargs)


@st.composite
def _similar_params(draw: st.DrawFn, scaled: bool) -> Case:
    kwargs: dict[str, Any] = {"rotation": draw(st.floats(-math.pi, math.pi))}
    kwargs["translation"] = (draw(st.floats(-50, 50)), draw(st.floats(-50, 50)))
    if scaled:
        kwargs["scale"] = draw(st.floats(0.1, 5))
    return Case((), kwargs)


@st.composite
def _projective(draw: st.DrawFn) -> Case:
    m = draw(_matrix(40, 40))
    pts = np.array(
        draw(st.lists(st.tuples(st.floats(-100, 100), st.floats(-100, 100)), min_size=1))
    )
    return Case((m, pts))


def _params(fn: Any, *args: Any, **kwargs: Any) -> np.ndarray:
    return fn(*args, **kwargs).params


def _inverse_and_points(fn: Any, matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    t = fn(matrix)
    return np.concatenate([t.inverse.params.ravel(), t(points).ravel(), t.inverse(points).ravel()])


def _transform_entry(name: str, cases: Any, **kw: Any) -> Entry:
    """``cvref.compat.skimage.<name>`` against ``skimage.transform.<name>``."""
    return Entry(name, "skimage", SK + name, "skimage.transform." + name, cases, **kw)


_CLOSE = Close(rtol=0, atol=1e-6)
_CLOSE_REASON = (
    "orders 1 and 3 sum in a different order than scikit-image's Cython loop (float32 "
    "images: float32 coordinates and horizontal blends as there); measured over 400 cases: "
    "max |d| about 3e-7 of the [0, 1] range"
)

_ANTIALIAS_REASON = (
    "the Gaussian (scipy.ndimage.gaussian_filter's kernel and summation order) is "
    "bit-exact and order 0 exact, integer order-0 passes truncated as scipy does; order 1 "
    "blends as resize/skimage: measured over 3,000 random cases max |d| 6e-8 of the [0, 1] "
    "range (float32, 1 ulp), 2.3e-15 (float64, uint8, uint16); thorough profile: 1.5e-11 "
    "absolute on uint16 values kept by preserve_range"
)
_ANTIALIAS_EXAMPLES = (
    Case((np.eye(9)[:, :7], (3, 2))),
    Case((np.arange(60, dtype=np.uint8).reshape(6, 10), (2, 3)), {"order": 0}),
    Case(
        (np.arange(36, dtype=np.uint8).reshape(3, 4, 3), (1, 1)),
        {"order": 0, "mode": "constant", "cval": 1.0, "anti_aliasing": True},
    ),
    Case((np.ones((1, 5)), (1, 2)), {"mode": "wrap", "anti_aliasing_sigma": (0.0, 3.0)}),
)

register(
    _transform_entry(
        "warp",
        lambda: _warp_cases((0,)),
        compat="warp",
        bench=Bench(
            lambda i: Case(
                (i, np.array([[0.95, -0.3, 160.0], [0.3, 0.95, -280.0], [0.0, 0.0, 1.0]])),
                {"order": 0},
            ),
            dtypes=("uint8", "float32"),
            channels=(1,),
        ),
    ),
    _transform_entry(
        "warp",
        lambda: _warp_cases((1, 3)),
        variant="skimage-order13",
        tier=_CLOSE,
        reason=_CLOSE_REASON,
    ),
    _transform_entry(
        "resize",
        _resize_cases,
        variant="skimage",
        compat="resize",
        tier=_CLOSE,
        reason="order 1 blends in float64 like scipy.ndimage.zoom but in another order: "
        "measured max |d| 7e-8 of the range (float32), 3e-16 (float64); order 0 exact",
    ),
    _transform_entry(
        "rescale",
        _rescale_cases,
        compat="rescale",
        tier=_CLOSE,
        reason="as resize/skimage: order 1 within 1e-7 of the range, order 0 exact",
    ),
    _transform_entry(
        "resize",
        lambda: _antialias_cases(False),
        variant="skimage-antialias",
        tier=_CLOSE,
        reason=_ANTIALIAS_REASON,
        examples=_ANTIALIAS_EXAMPLES,
    ),
    _transform_entry(
        "rescale",
        lambda: _antialias_cases(True),
        variant="skimage-antialias",
        tier=_CLOSE,
        reason=_ANTIALIAS_REASON,
    ),
    _transform_entry(
        "rotate",
        lambda: _rotate_cases((0,)),
        compat="rotate",
    ),
    _transform_entry(
        "rotate",
        lambda: _rotate_cases((1, 3)),
        variant="skimage-order13",
        tier=_CLOSE,
        reason=_CLOSE_REASON,
    ),
    _transform_entry(
        "AffineTransform",
        _affine_params,
        call=_params,
    ),
    _transform_entry(
        "EuclideanTransform",
        lambda: _similar_params(False),
        call=_params,
    ),
    _transform_entry(
        "SimilarityTransform",
        lambda: _similar_params(True),
        call=_params,
    ),
    _transform_entry(
        "ProjectiveTransform",
        _projective,
        call=_inverse_and_points,
    ),
)
