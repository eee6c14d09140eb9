"""Hypothesis strategies for images, shared by every registry entry.

Images are drawn as a recipe (shape, dtype, fill, seed) and built with NumPy, which
is fast for realistic sizes and still covers what matters: odd sizes (1x1, 1xN,
non-multiples of 16), all supported dtypes, 1/3/4 channels, extreme values,
constant images, NaN/inf for floats where asked, and non-contiguous views.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from hypothesis import strategies as st

from cvref._core.dtypes import SUPPORTED_DTYPES

__all__ = ["FILLS", "image_pairs", "images", "make_image", "shapes"]

#: Ways of filling an image: full-range noise, a narrow band, one value, only the
#: extremes of the range, a smooth ramp.
FILLS = ("uniform", "narrow", "constant", "extremes", "ramp")


def shapes(
    *, channels: Sequence[int] = (1, 3, 4), max_side: int = 40
) -> st.SearchStrategy[tuple[int, ...]]:
    """(H, W) or (H, W, C) with sides from 1 (1x1, 1xN, Nx1 included) to `max_side`."""
    side = st.one_of(st.just(1), st.integers(1, max_side), st.sampled_from([16, 17, 31, 33]))
    chan = st.sampled_from(list(channels))
    return st.tuples(side, side, chan).map(lambda t: t[:2] if t[2] == 1 else t)


def make_image(
    shape: tuple[int, ...],
    dtype: str | np.dtype,
    fill: str = "uniform",
    seed: int = 0,
    *,
    overrange: bool = False,
    nonfinite: bool = False,
) -> np.ndarray:
    """A reproducible test image.

    Parameters
    ----------
    shape : tuple of int
        Its shape.
    dtype : dtype-like
        uint8, uint16, float32 or float64 (other integer dtypes work too).
    fill : {"uniform", "narrow", "constant", "extremes", "ramp"}
        The content.
    seed : int
        Seed of the generator.
    overrange : bool
        Floats: draw from [-0.5, 1.5] instead of [0, 1].
    nonfinite : bool
        Floats: put NaN, +inf and -inf at a few random places.
    """
    dt = np.dtype(dtype)
    rng = np.random.default_rng(seed)
    if dt.kind in "ui":
        info = np.iinfo(dt)
        lo, hi = int(info.min), int(info.max)
    else:
        lo, hi = (-0.5, 1.5) if overrange else (0.0, 1.0)
    if fill == "uniform":
        x = (
            rng.uniform(lo, hi, shape)
            if dt.kind == "f"
            else rng.integers(lo, hi, shape, endpoint=True)
        )
    elif fill == "narrow":
        span = (hi - lo) / 16
        base = rng.uniform(lo, hi - span)
        x = rng.uniform(base, base + span, shape)
        if dt.kind != "f":
            x = np.rint(x)
    elif fill == "constant":
        x = np.full(
            shape, rng.uniform(lo, hi) if dt.kind == "f" else rng.integers(lo, hi, endpoint=True)
        )
    elif fill == "extremes":
        x = np.where(rng.random(shape) < 0.5, lo, hi)
    elif fill == "ramp":
        n = int(np.prod(shape))
        x = np.linspace(lo, hi, n).reshape(shape)
        if dt.kind != "f":
            x = np.rint(x)
    else:
        raise ValueError(f"fill must be one of {FILLS}, got {fill!r}")
    img = np.asarray(x).astype(dt)
    if nonfinite and dt.kind == "f" and img.size >= 3:
        flat = img.reshape(-1)
        where = rng.choice(flat.size, size=3, replace=False)
        flat[where] = (np.nan, np.inf, -np.inf)
    return img


@st.composite
def _images(
    draw: st.DrawFn,
    dtypes: tuple[np.dtype, ...],
    channels: tuple[int, ...],
    max_side: int,
    fills: tuple[str, ...],
    overrange: bool,
    nonfinite: bool,
    views: bool,
    shape: tuple[int, ...] | None = None,
) -> np.ndarray:
    dtype = draw(st.sampled_from(dtypes))
    shp = shape if shape is not None else draw(shapes(channels=channels, max_side=max_side))
    fill = draw(st.sampled_from(fills))
    seed = draw(st.integers(0, 2**32 - 1))
    over = overrange and dtype.kind == "f" and draw(st.booleans())
    bad = nonfinite and dtype.kind == "f" and draw(st.booleans())
    view = draw(st.sampled_from(["none", "none", "step", "roi"])) if views else "none"
    if view == "none":
        return make_image(shp, dtype, fill, seed, overrange=over, nonfinite=bad)
    # Non-contiguous views: every other column of a wider image ("step"), or the
    # left part of each row of a wider image ("roi": contiguous rows, strided).
    wide = (shp[0], 2 * shp[1] + 3, *shp[2:])
    big = make_image(wide, dtype, fill, seed, overrange=over, nonfinite=bad)
    return big[:, : 2 * shp[1] : 2] if view == "step" else big[:, : shp[1]]


def images(
    *,
    dtypes: Sequence[str | np.dtype] = SUPPORTED_DTYPES,
    channels: Sequence[int] = (1, 3, 4),
    max_side: int = 40,
    fills: Sequence[str] = FILLS,
    overrange: bool = False,
    nonfinite: bool = False,
    views: bool = True,
) -> st.SearchStrategy[np.ndarray]:
    """Images of the given dtypes and channel counts (1 means 2-D).

    Parameters
    ----------
    overrange : bool
        Floats may hold values outside [0, 1].
    nonfinite : bool
        Floats may hold NaN and infinities.
    views : bool
        Half of the images are non-contiguous views: a column step (``x[:, ::2]``)
        or a region of interest of whole rows (``x[:, :w]``).
    """
    return _images(
        tuple(np.dtype(d) for d in dtypes),
        tuple(channels),
        max_side,
        tuple(fills),
        overrange,
        nonfinite,
        views,
    )


@st.composite
def image_pairs(
    draw: st.DrawFn,
    *,
    dtypes: Sequence[str | np.dtype] = SUPPORTED_DTYPES,
    channels: Sequence[int] = (1, 3, 4),
    max_side: int = 40,
    overrange: bool = False,
    views: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """Two images of the same shape and dtype: independent, identical or one a
    perturbation of the other."""
    a = draw(
        images(
            dtypes=dtypes, channels=channels, max_side=max_side, overrange=overrange, views=views
        )
    )
    kind = draw(st.sampled_from(["independent", "identical", "perturbed"]))
    if kind == "identical":
        return a, a.copy()
    if kind == "perturbed":
        rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
        if a.dtype.kind == "f":
            b = (a + rng.normal(0, 0.02, a.shape)).astype(a.dtype)
        else:
            top = np.iinfo(a.dtype).max
            b = np.clip(a.astype(np.int64) + rng.integers(-3, 4, a.shape), 0, top).astype(a.dtype)
        return a, b
    b = draw(_images((a.dtype,), (1,), max_side, FILLS, overrange, False, views, shape=a.shape))
    return a, b
