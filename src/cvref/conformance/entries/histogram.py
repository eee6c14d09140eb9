"""Histograms, equalisation and CLAHE against OpenCV and scikit-image."""

from __future__ import annotations

from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref import intensity as core
from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Divergent, Lsb
from cvref.conformance.entries._common import SK, image_cases, one_image, opencv_entry
from cvref.conformance.strategies import images, make_image

U8 = ("uint8",)
INTEGER = ("uint8", "uint16")


def _exposure_entry(name: str, cases: Any, **kw: Any) -> Entry:
    """``cvref.compat.skimage.<name>`` against ``skimage.exposure.<name>``."""
    return Entry(name, "skimage", SK + name, "skimage.exposure." + name, cases, compat=name, **kw)


def _edge_images(dtype: str) -> tuple[Case, ...]:
    """Constant, single-pixel, two-level, 1xN and Nx1 images."""
    top = np.iinfo(dtype).max
    two = np.zeros((6, 7), dtype)
    two[::2] = top // 3
    return (
        Case((np.full((5, 6), 7, dtype),), label="constant"),
        Case((np.array([[top // 2]], dtype),), label="1x1"),
        Case((two,), label="two levels"),
        Case((make_image((1, 1001), dtype, "uniform", 3),), label="1x1001"),
        Case((make_image((301, 1), dtype, "uniform", 4),), label="301x1"),
    )


@st.composite
def _clahe_cases(draw: st.DrawFn, dtypes: tuple[str, ...] = INTEGER) -> Case:
    img = draw(images(dtypes=dtypes, channels=(1,), max_side=48))
    clip = draw(st.sampled_from([0.0, 0.5, 1.0, 2.0, 4.0, 40.0]) | st.floats(0, 50))
    grid = (draw(st.integers(1, 16)), draw(st.integers(1, 16)))  # (cols, rows) as OpenCV
    return Case((img, clip, grid))


def _clahe_examples() -> tuple[Case, ...]:
    return (
        Case((make_image((257, 311), "uint8", "uniform", 5), 2.0, (8, 8)), label="257x311, 8x8"),
        Case((make_image((300, 401), "uint16", "narrow", 6), 4.0, (4, 6)), label="300x401 u16"),
        Case((make_image((64, 70), "uint8", "ramp", 7), 40.0, (8, 8)), label="64x70 ramp"),
        Case((make_image((5, 5), "uint8", "uniform", 8), 2.0, (8, 8)), label="5x5, 8x8 grid"),
        Case((make_image((9, 1001), "uint8", "uniform", 9), 0.0, (16, 16)), label="9x1001"),
    )


def _apply_clahe(factory: Any, image: np.ndarray, clip: float, grid: tuple[int, int]) -> Any:
    return factory(clip, grid).apply(image)


def _core_clahe(image: np.ndarray, clip: float, grid: tuple[int, int]) -> np.ndarray:
    return core.clahe(image, clip_limit=clip, tiles=(grid[1], grid[0]))


def _cv2_clahe(image: np.ndarray, clip: float, grid: tuple[int, int]) -> np.ndarray:
    import cv2

    return cv2.createCLAHE(clip, grid).apply(image)


@st.composite
def _calchist_cases(draw: st.DrawFn) -> Case:
    dtype = draw(st.sampled_from(["uint8", "uint16", "float32"]))
    img = draw(images(dtypes=(dtype,), channels=(1, 3), overrange=True, nonfinite=True))
    imgs = [img]
    if draw(st.booleans()):
        imgs.append(
            draw(images(dtypes=(dtype,), channels=(1,)).map(lambda x: np.resize(x, img.shape[:2])))
        )
    n_planes = sum(1 if i.ndim == 2 else i.shape[2] for i in imgs)
    top = 1.0 if dtype == "float32" else float(np.iinfo(dtype).max) + 1
    dims = draw(st.sampled_from([1, 1, 2]))
    chans = draw(st.lists(st.integers(0, n_planes - 1), min_size=dims, max_size=dims))
    sizes = [draw(st.sampled_from([256, 16, 7, 1, 100, 3])) for _ in range(dims)]
    ranges: list[float] = []
    for _ in range(dims):
        if draw(st.booleans()):
            ranges += [0.0, top]
        else:
            lo = draw(st.floats(-0.2 * top, 0.7 * top))
            ranges += [lo, lo + draw(st.floats(0.05 * top, 1.2 * top))]
    mask = None
    if draw(st.booleans()):
        seed = draw(st.integers(0, 2**32 - 1))
        mask = (np.random.default_rng(seed).random(img.shape[:2]) < 0.5).astype(np.uint8)
    kwargs: dict[str, Any] = {}
    if draw(st.booleans()):
        shape = (sizes[0], 1) if dims == 1 and draw(st.booleans()) else tuple(sizes)
        kwargs = {"hist": np.full(shape, 2.0, np.float32), "accumulate": draw(st.booleans())}
    return Case((imgs, chans, mask, sizes, ranges), kwargs)


register(
    opencv_entry(
        "equalizeHist",
        image_cases(dtypes=U8, channels=(1,)),
        examples=_edge_images("uint8"),
        bench=Bench(one_image, dtypes=U8, channels=(1,)),
    ),
    opencv_entry(
        "createCLAHE",
        lambda: _clahe_cases(),
        call=_apply_clahe,
        examples=_clahe_examples(),
        bench=Bench(lambda i: Case((i, 2.0, (8, 8))), dtypes=U8, channels=(1,)),
    ),
    opencv_entry(
        "calcHist",
        lambda: _calchist_cases(),
        outputs=("hist",),
        bench=Bench(lambda i: Case(([i], [0], None, [256], [0, 256])), dtypes=U8, channels=(1,)),
    ),
    Entry(
        "equalize_hist",
        "opencv",
        core.equalize_hist,
        "cv2.equalizeHist",
        image_cases(dtypes=U8, channels=(1,)),
        examples=_edge_images("uint8"),
        tier=Lsb(1, 1e-3),
        reason="cv2.equalizeHist scales by float32(255) / float32(N - h[v0]) and rounds the "
        "float32 product; cvref rounds the exact ratio. Ties round apart by one level "
        "(measured: 1.1e-4 of pixels of random images)",
        bench=Bench(one_image, dtypes=U8, channels=(1,)),
    ),
    Entry(
        "clahe",
        "opencv",
        _core_clahe,
        _cv2_clahe,
        lambda: _clahe_cases(),
        examples=_clahe_examples(),
        tier=Lsb(1, 0.02),
        reason="OpenCV rounds its tile maps from float32 products and blends the four maps in "
        "float32; cvref rounds the maps exactly and blends in float64. Where float32 rounding "
        "crosses a .5 tie they differ by one level (measured: 0.56% of pixels of random images; "
        "cvref.compat.opencv.createCLAHE is exact)",
        bench=Bench(lambda i: Case((i, 2.0, (8, 8))), dtypes=U8, channels=(1,)),
    ),
)


def _two_level(n: int) -> np.ndarray:
    img = np.zeros((1, n), np.uint8)
    img[0, -1] = 255
    return img


def _skimage_equalize_as_levels(image: np.ndarray) -> np.ndarray:
    from skimage import exposure

    return np.rint(exposure.equalize_hist(image) * 255)


register(
    Entry(
        "equalize_hist",
        "skimage",
        lambda i: core.equalize_hist(i, method="skimage"),
        "skimage.exposure.equalize_hist",
        image_cases(dtypes=INTEGER, channels=(1,)),
        variant="skimage-definition",
        examples=_edge_images("uint8")[1:],
        bench=Bench(one_image, dtypes=U8, channels=(1,)),
    ),
    Entry(
        "equalize_hist",
        "skimage",
        core.equalize_hist,
        _skimage_equalize_as_levels,
        image_cases(dtypes=U8, channels=(1,)),
        variant="skimage-vs-opencv-method",
        tier=Divergent(max_abs=255, check_dtype=False),
        reason="the OpenCV definition maps the darkest level to 0 and rescales by N - h[v0]; "
        "scikit-image maps level v to c(v) / N, so its darkest level lands at h[v0] / N. They "
        "agree when h[v0] is small (camera: 0 levels apart) and differ most when the darkest "
        "level dominates: astronaut-gray 28 levels, a 1000-pixel image with one bright pixel "
        "255 levels (the witness); a constant image stays as it is under OpenCV's rule and "
        "becomes white under scikit-image's",
        witness=Case((_two_level(1000),), label="999 black pixels, one white"),
    ),
)


ALL = ("uint8", "uint16", "float32", "float64")


@st.composite
def _sk_histogram_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=ALL, channels=(1, 3), overrange=True))
    kwargs: dict[str, Any] = {
        "nbins": draw(st.sampled_from([256, 64, 7, 1])),
        "source_range": draw(st.sampled_from(["image", "dtype"])),
        "normalize": draw(st.booleans()),
    }
    if img.ndim == 3 and draw(st.booleans()):
        kwargs["channel_axis"] = -1
    return Case((img,), kwargs)


@st.composite
def _sk_equalize_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=ALL, channels=(1,), overrange=True))
    kwargs: dict[str, Any] = {"nbins": draw(st.sampled_from([256, 64, 7]))}
    if draw(st.booleans()):
        seed = draw(st.integers(0, 2**32 - 1))
        mask = np.random.default_rng(seed).random(img.shape) < 0.7
        mask.flat[0] = True
        kwargs["mask"] = mask
    return Case((img,), kwargs)


register(
    _exposure_entry(
        "histogram",
        lambda: _sk_histogram_cases(),
        bench=Bench(one_image, channels=(1,)),
    ),
    _exposure_entry(
        "cumulative_distribution",
        image_cases(dtypes=ALL, channels=(1,), overrange=True, nbins=st.sampled_from([256, 64, 7])),
    ),
    _exposure_entry(
        "equalize_hist",
        lambda: _sk_equalize_cases(),
        examples=_edge_images("uint16")[1:],
        bench=Bench(one_image, channels=(1,)),
    ),
)


@st.composite
def _sk_clahe_cases(draw: st.DrawFn) -> Case:
    img = draw(images(dtypes=ALL, channels=(1,), max_side=48))
    kwargs: dict[str, Any] = {}
    kind = draw(st.sampled_from(["default", "int", "tuple"]))
    if kind == "int":
        kwargs["kernel_size"] = draw(st.integers(1, 40))
    elif kind == "tuple":
        kwargs["kernel_size"] = (draw(st.integers(1, 30)), draw(st.integers(1, 30)))
    kwargs["clip_limit"] = draw(st.sampled_from([0.01, 0.0, 0.03, 0.5, 1.0]) | st.floats(0, 0.2))
    kwargs["nbins"] = draw(st.sampled_from([256, 128, 64, 7]))
    return Case((img,), kwargs)


register(
    _exposure_entry(
        "equalize_adapthist",
        lambda: _sk_clahe_cases(),
        examples=(
            Case((make_image((64, 70), "uint8", "ramp", 1),), label="64x70 ramp, defaults"),
            Case(
                (np.full((13, 17), 0.37),),
                {"kernel_size": 12, "clip_limit": 0.0},
                label="constant float: 0/1 speckle",
            ),
        ),
        bench=Bench(one_image, dtypes=U8, channels=(1,)),
    ),
)


def _skimage_clahe_as_levels(image: np.ndarray) -> np.ndarray:
    from skimage import exposure

    return np.rint(exposure.equalize_adapthist(image) * 255)


register(
    Entry(
        "clahe",
        "skimage",
        lambda i: core.clahe(i, clip_limit=2.56, tiles=(8, 8)),
        _skimage_clahe_as_levels,
        lambda: (
            images(dtypes=U8, channels=(1,), max_side=48)
            .filter(lambda i: min(i.shape) >= 16)
            .map(lambda i: Case((i,)))
        ),
        tier=Divergent(max_abs=241, check_dtype=False),
        reason="the same nominal settings (8x8 tiles; OpenCV clip 2.56 = scikit-image's default "
        "0.01 x 256 bins) give different images: scikit-image stretches the input to 14 bits "
        "with its own min and max, uses 253 of 256 bins, clips iteratively, truncates its maps "
        "and blend, and stretches the result to [0, 1]. Typical mean difference 11 levels; "
        "largest on flat images, where scikit-image's final stretch turns a constant result "
        "white (the witness: a black 48x48 image, cvref 14, scikit-image 255)",
        witness=Case((np.zeros((48, 48), np.uint8),), label="black 48x48"),
        bench=Bench(one_image, dtypes=U8, channels=(1,)),
    ),
)
