"""Geometry core (float64 definition) against cv2 and scikit-image under matching conventions.

The core computes source positions and blends in float64; OpenCV's 5.x kernels use a
float32-rounded inverse matrix, float32 positions and float32 FMA blends (spec
geometry-warps.md §3), so the core differs from cv2 (IPP off) by one level on a small
fraction of integer pixels and by float32 rounding on float images; these entries
measure and pin that size. cv2 runs with IPP off (IPP's arithmetic is not public).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref import geometry as core
from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Close, Divergent, Lsb
from cvref.conformance.strategies import images, make_image

CV_INTER = {"nearest": 0, "bilinear": 1, "bicubic": 2, "lanczos4": 4}
CV_RESIZE = {"nearest": 0, "bilinear": 1, "bicubic": 2, "area": 3, "lanczos4": 4}
CV_BORDER = {
    "constant": 0,
    "replicate": 1,
    "reflect": 2,
    "wrap": 3,
    "reflect101": 4,
    "transparent": 5,
}
SK_MODE = {
    "constant": "constant",
    "replicate": "edge",
    "reflect": "symmetric",
    "reflect101": "reflect",
    "wrap": "wrap",
}
CV_DTYPES = ("uint8", "uint16", "float32")
FAMILIES = ("random", "rotation", "quarter", "int_translation", "scale0.5", "scale2")
NEAR = ("constant", "replicate", "reflect", "reflect101", "wrap", "transparent")


def _matrix(family: str, w: int, h: int, rng: np.random.Generator) -> np.ndarray:
    """A 3x3 source -> destination matrix of one family, about the image centre."""
    c = ((w - 1) / 2, (h - 1) / 2)
    if family == "random":
        t = (
            core.translation(*rng.uniform(-5, 5, 2))
            @ core.rotation(rng.uniform(-180, 180), c)
            @ core.scaling(rng.uniform(0.6, 1.7), center=c)
            @ core.shear(rng.uniform(-0.25, 0.25), center=c)
        )
    elif family == "rotation":
        t = core.rotation(rng.uniform(-180, 180), c)
    elif family == "quarter":
        t = core.rotation(float(rng.choice([90, 180, -90, 45, 30])), c)
    elif family == "int_translation":
        t = core.translation(*rng.integers(-8, 9, 2).tolist())
    else:
        t = core.scaling(0.5 if family == "scale0.5" else 2.0, center=c)
    return t.matrix


def _border_value(img: np.ndarray, draw: st.DrawFn) -> Any:
    c = 1 if img.ndim == 2 else img.shape[2]
    top = 1.0 if img.dtype.kind == "f" else float(np.iinfo(img.dtype).max)
    value = st.sampled_from([0.0, top, top / 3]) | st.floats(0, top)
    if c == 1 or draw(st.booleans()):
        return draw(value)
    return tuple(draw(value) for _ in range(c))


@st.composite
def _warp_cases(
    draw: st.DrawFn,
    *,
    dtypes: tuple[str, ...],
    interpolations: tuple[str, ...],
    borders: tuple[str, ...],
    perspective: bool = False,
    families: tuple[str, ...] = FAMILIES,
    channels: tuple[int, ...] = (1, 3, 4),
) -> Case:
    img = draw(images(dtypes=dtypes, channels=channels))
    h, w = img.shape[:2]
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    m = _matrix(draw(st.sampled_from(families)), w, h, rng)
    if perspective:
        m = m.copy()
        m[2, :2] = rng.uniform(-0.3, 0.3, 2) / 64  # w within 1 +- 0.4 over 40 x 40 pixels
    else:
        m = m[:2]
    same = draw(st.booleans())
    shape = (h, w) if same else (draw(st.integers(1, 40)), draw(st.integers(1, 40)))
    border = draw(st.sampled_from(borders))
    kwargs: dict[str, Any] = {
        "output_shape": shape,
        "interpolation": draw(st.sampled_from(interpolations)),
        "border": border,
        "border_value": _border_value(img, draw),
    }
    if border == "transparent":
        seed = draw(st.integers(0, 2**32 - 1))
        kwargs["out"] = make_image((*shape, *img.shape[2:]), img.dtype, "uniform", seed)
    return Case((img, m), kwargs)


def _cv_value(value: Any, channels: int) -> tuple[float, ...]:
    vals = (value,) * channels if np.ndim(value) == 0 else tuple(value)
    return (*vals, *(0.0,) * (4 - len(vals)))[:4]


def _core(fn: Any) -> Any:
    def call(img: np.ndarray, m: np.ndarray, **kw: Any) -> np.ndarray:
        if "out" in kw:
            kw = {**kw, "out": kw["out"].copy()}
        return fn(img, m, **kw)

    return call


def _cv(name: str) -> Any:
    def call(img: np.ndarray, m: np.ndarray, **kw: Any) -> np.ndarray:
        import cv2

        rows, cols = kw["output_shape"]
        c = 1 if img.ndim == 2 else img.shape[2]
        extra = {"dst": kw["out"].copy()} if "out" in kw else {}
        return getattr(cv2, name)(
            img,
            m,
            (cols, rows),
            flags=CV_INTER[kw["interpolation"]],
            borderMode=CV_BORDER[kw["border"]],
            borderValue=_cv_value(kw["border_value"], c),
            **extra,
        )

    return call


def _bench_warp(perspective: bool = False, interpolation: str = "bilinear") -> Bench:
    def make(img: np.ndarray) -> Case:
        h, w = img.shape[:2]
        t = core.rotation(17, ((w - 1) / 2, (h - 1) / 2)) @ core.scaling(1.1, center=(w / 2, h / 2))
        m = t.matrix.copy()
        if perspective:
            m[2, :2] = (1e-5, 2e-5)
        else:
            m = m[:2]
        return Case(
            (img, m),
            {
                "output_shape": (h, w),
                "interpolation": interpolation,
                "border": "constant",
                "border_value": 0.0,
            },
        )

    name = "warpPerspective" if perspective else "warpAffine"

    def reference(img: np.ndarray, m: np.ndarray, **kw: Any) -> np.ndarray:
        import cv2

        h, w = img.shape[:2]
        return getattr(cv2, name)(img, m, (w, h), flags=CV_INTER[interpolation])

    return Bench(make, ("uint8", "float32"), (1, 3), reference=reference)


def _bench_warp_skimage(perspective: bool = False) -> Bench:
    bench = _bench_warp(perspective)

    def reference(img: np.ndarray, m: np.ndarray, **kw: Any) -> np.ndarray:
        from skimage.transform import warp

        m3 = m if m.shape == (3, 3) else np.vstack([m, [0, 0, 1]])
        return warp(img, np.linalg.inv(m3), order=1, preserve_range=True)

    return Bench(bench.make, bench.dtypes, bench.channels, reference=reference)


def _warp_entry(op: str, variant: str, cases: Any, tier: Any = None, **kw: Any) -> Entry:
    fn = core.warp_affine if op == "warp_affine" else core.warp_perspective
    name = "warpAffine" if op == "warp_affine" else "warpPerspective"
    extra = {} if tier is None else {"tier": tier}
    return Entry(
        op, "opencv", _core(fn), _cv(name), cases, variant=variant, ipp=False, **extra, **kw
    )


def _cases(**kw: Any) -> Any:
    return lambda: _warp_cases(**kw)


FLOAT32_REASON = (
    "cv2 rounds the inverse matrix to float32, computes positions in float32 (FMA) and "
    "blends in float32; the core does all of it in float64. On float images (values in "
    "[0, 1]) the difference is the float32 position error times the local gradient plus "
    "float32 blend rounding"
)
INT_REASON = (
    "cv2 computes positions and the blend in float32 (spec §3.1, §3.5), the core in "
    "float64: a value whose exact blend lies within float32 error of a .5 boundary "
    "rounds the other way (one level)"
)

register(
    _warp_entry(
        "warp_affine",
        "opencv-nearest",
        _cases(dtypes=CV_DTYPES, interpolations=("nearest",), borders=NEAR),
        Lsb(65535, 0.001),
        reason="exact except where the source position of a pixel is an exact .5 tie: cv2's "
        "float32 position and the core's float64 one can then round to different neighbours, "
        "so the difference is a whole pixel value. Measured over thorough runs: 2e-5 to 5e-5 "
        "of all values (single pixels of 2x enlargements), up to 255 levels",
        bench=_bench_warp(interpolation="nearest"),
    ),
    _warp_entry(
        "warp_affine",
        "opencv-bilinear",
        _cases(dtypes=("uint8", "uint16"), interpolations=("bilinear",), borders=NEAR),
        Lsb(1, 0.002),
        reason=INT_REASON,
        bench=_bench_warp(),
    ),
    _warp_entry(
        "warp_affine",
        "opencv-bilinear-float32",
        _cases(dtypes=("float32",), interpolations=("bilinear",), borders=NEAR),
        Close(atol=1e-5),
        reason=FLOAT32_REASON,
    ),
    _warp_entry(
        "warp_affine",
        "opencv-bicubic",
        _cases(
            dtypes=("uint8", "uint16"),
            interpolations=("bicubic",),
            borders=("constant", "replicate"),
        ),
        Lsb(1, 0.002),
        reason=INT_REASON + "; the bicubic weights are float32 with FMA in cv2. Only "
        "constant/replicate: cv2 clamps positions to [-max(W, 16), 2 max(W, 16)] before "
        "reflect/wrap, which changes far-outside taps (a cv2 artefact, not a convention)",
    ),
    _warp_entry(
        "warp_affine",
        "opencv-bicubic-float32",
        _cases(dtypes=("float32",), interpolations=("bicubic",), borders=("constant", "replicate")),
        Close(atol=1e-5),
        reason=FLOAT32_REASON + "; bicubic weights in float32",
    ),
    _warp_entry(
        "warp_affine",
        "opencv-lanczos4",
        _cases(dtypes=("uint8",), interpolations=("lanczos4",), borders=NEAR[:5]),
        Divergent(max_abs=12),
        reason="cv2's Lanczos-4 is the legacy fixed-point path: positions rounded to 1/32 "
        "pixel and 15-bit table weights (spec §6, §7); the core evaluates the kernel at the "
        "exact float64 position (measured 9-10 levels at most, 8-9% of values)",
    ),
    _warp_entry(
        "warp_perspective",
        "opencv-nearest",
        _cases(
            dtypes=CV_DTYPES,
            interpolations=("nearest",),
            borders=NEAR[:5],
            perspective=True,
            families=("random", "rotation"),
        ),
        bench=_bench_warp(True, "nearest"),
    ),
    _warp_entry(
        "warp_perspective",
        "opencv-bilinear",
        _cases(
            dtypes=("uint8", "uint16"),
            interpolations=("bilinear",),
            borders=NEAR,
            perspective=True,
        ),
        Lsb(1, 0.01),
        reason=INT_REASON + "; cv2 divides in float32 (spec §3.2). Measured (thorough): "
        "0.66% of values differ, by one",
        bench=_bench_warp(True),
    ),
    _warp_entry(
        "warp_perspective",
        "opencv-bilinear-float32",
        _cases(dtypes=("float32",), interpolations=("bilinear",), borders=NEAR, perspective=True),
        Close(atol=2e-5),
        reason=FLOAT32_REASON + "; cv2 divides in float32 (measured max 1.06e-5: the "
        "division adds about two float32 ulps of the position)",
    ),
)

# --- remap: the positions are the same float32 maps on both sides --------------------


@st.composite
def _remap_cases(draw: st.DrawFn, dtypes: tuple[str, ...]) -> Case:
    img = draw(images(dtypes=dtypes, channels=(1, 3, 4)))
    h, w = img.shape[:2]
    rows, cols = draw(st.integers(1, 40)), draw(st.integers(1, 40))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    mx = rng.uniform(-3, w + 2, (rows, cols)).astype(np.float32)
    my = rng.uniform(-3, h + 2, (rows, cols)).astype(np.float32)
    kwargs = {
        "interpolation": draw(st.sampled_from(["nearest", "bilinear"])),
        "border": draw(st.sampled_from(NEAR[:5])),
        "border_value": _border_value(img, draw),
    }
    return Case((img, mx, my), kwargs)


def _cv_remap(img: np.ndarray, mx: np.ndarray, my: np.ndarray, **kw: Any) -> np.ndarray:
    import cv2

    c = 1 if img.ndim == 2 else img.shape[2]
    return cv2.remap(
        img,
        mx,
        my,
        CV_INTER[kw["interpolation"]],
        borderMode=CV_BORDER[kw["border"]],
        borderValue=_cv_value(kw["border_value"], c),
    )


register(
    Entry(
        "remap",
        "opencv",
        core.remap,
        _cv_remap,
        lambda: _remap_cases(("uint8", "uint16")),
        variant="core-opencv",
        ipp=False,
        tier=Lsb(1, 0.002),
        reason="same float32 positions on both sides; cv2 blends in float32 with FMA, the "
        "core in float64: one level where the blend is within float32 error of a .5 boundary",
    ),
    Entry(
        "remap",
        "opencv",
        core.remap,
        _cv_remap,
        lambda: _remap_cases(("float32",)),
        variant="core-opencv-float32",
        ipp=False,
        tier=Close(atol=1e-6),
        reason="same float32 positions; cv2's float32 FMA blend vs the core's float64 blend "
        "rounded once to float32",
    ),
)

# --- resize ---------------------------------------------------------------------------


@st.composite
def _resize_cases(
    draw: st.DrawFn, dtypes: tuple[str, ...], methods: tuple[str, ...], scales: bool = True
) -> Case:
    img = draw(images(dtypes=dtypes, channels=(1, 3, 4)))
    h, w = img.shape[:2]
    method = draw(st.sampled_from(methods))
    if method == "area":  # cv2 treats a mixed shrink/enlarge as its bilinear-like upscale
        up = draw(st.booleans())
        rows = draw(st.integers(h, 60) if up else st.integers(1, h))
        cols = draw(st.integers(w, 60) if up else st.integers(1, w))
        return Case((img,), {"output_shape": (rows, cols), "interpolation": method})
    if not scales or draw(st.booleans()):
        kw: dict[str, Any] = {"output_shape": (draw(st.integers(1, 60)), draw(st.integers(1, 60)))}
    else:
        f = st.sampled_from([0.5, 2.0, 1 / 3, 3.0]) | st.floats(0.2, 4.0)
        fy, fx = draw(f), draw(f)
        if round(h * fy) < 1 or round(w * fx) < 1:
            fy, fx = 1.0, 1.0
        kw = {"scale": (fy, fx)}
    return Case((img,), {**kw, "interpolation": method})


def _cv_resize(img: np.ndarray, **kw: Any) -> np.ndarray:
    import cv2

    flag = CV_RESIZE.get(kw["interpolation"], 6)  # nearest-exact: INTER_NEAREST_EXACT
    if "output_shape" in kw:
        rows, cols = kw["output_shape"]
        return cv2.resize(img, (cols, rows), interpolation=flag)
    fy, fx = kw["scale"]
    return cv2.resize(img, None, fx=fx, fy=fy, interpolation=flag)


def _resize_entry(
    variant: str, dtypes: tuple[str, ...], methods: tuple[str, ...], scales: bool = True, **kw: Any
) -> Entry:
    return Entry(
        "resize",
        "opencv",
        core.resize,
        _cv_resize,
        lambda: _resize_cases(dtypes, methods, scales),
        variant=variant,
        ipp=False,
        **kw,
    )


def _bench_resize(reference: Any) -> Bench:
    def make(img: np.ndarray) -> Case:
        h, w = img.shape[:2]
        return Case((img,), {"output_shape": (h * 2 // 3, w * 2 // 3), "interpolation": "bilinear"})

    return Bench(make, ("uint8", "float32"), (1, 3), reference=reference)


def _cv_resize_bare(img: np.ndarray, **kw: Any) -> np.ndarray:
    import cv2

    rows, cols = kw["output_shape"]
    return cv2.resize(img, (cols, rows))


def _sk_resize(img: np.ndarray, **kw: Any) -> np.ndarray:
    from skimage.transform import resize

    shape = kw["output_shape"]
    out = resize(img, shape, order=1, mode="edge", anti_aliasing=False, preserve_range=True)
    return out.astype(img.dtype) if img.dtype.kind == "f" else out


register(
    _resize_entry(
        "opencv-bilinear",
        ("uint8",),
        ("bilinear",),
        tier=Lsb(1, 0.1),
        reason="cv2's uint8 INTER_LINEAR uses 11-bit fixed-point weights and float32 source "
        "positions (spec §9.4); the core blends exact float64 weights: one level apart on a "
        "fraction of pixels (measured 6.8% thorough, 8.0% ci)",
        bench=_bench_resize(_cv_resize_bare),
    ),
    _resize_entry(
        "opencv-bilinear-float32",
        ("float32",),
        ("bilinear",),
        tier=Close(atol=4e-6),
        reason="cv2 rounds the source position to float32 and blends in float32: the "
        "position error is up to |f| 2**-24 <= 60 * 6e-8 = 3.6e-6 pixel for the drawn sizes, "
        "times a gradient of at most 1 per pixel (measured max 3.3e-6 on values in [0, 1])",
    ),
    _resize_entry(
        "opencv-nearest",
        ("uint8", "uint16", "float32"),
        ("nearest", "nearest-exact"),
        scales=False,
        tier=Divergent(max_abs=65535, frac=0.004),
        reason="the core computes floor(d s) and floor((d + 1/2) s) directly with s = src/dst "
        "(or 1/f); cv2 multiplies by 1/(dst/src) and accumulates the nearest-exact position "
        "(spec §9.3): where (d + 1/2) s is an integer, cv2's accumulated sum can fall just below "
        "it (20 -> 18 pixels, d = 13: 15 exactly, cv2 takes 14), so a neighbouring pixel is "
        "picked (any value apart). Measured 0.31% of values. With fx/fy cv2's nearest-exact "
        "steps by src/dst instead of 1/fx, so only the output_shape form is compared",
    ),
    _resize_entry(
        "opencv-area",
        ("uint8", "float32"),
        ("area",),
        tier=Divergent(max_abs=1),
        reason="cv2 INTER_AREA: float32 box weights (partial pieces under 1e-3 dropped), 2x2 "
        "integer factors rounded half up (spec §9.5); the core averages in float64, rounded "
        "half to even",
    ),
    _resize_entry(
        "opencv-cubic",
        ("uint8", "float32"),
        ("bicubic", "lanczos4"),
        tier=Divergent(max_abs=1),
        reason="cv2's uint8 cubic/Lanczos resize uses 11-bit fixed-point weights and a float32 "
        "vertical pass (spec §9.6), float images float32 weights; the core uses float64 weights",
    ),
    Entry(
        "resize",
        "skimage",
        core.resize,
        _sk_resize,
        lambda: _resize_cases(("float64",), ("bilinear",)).filter(
            lambda c: "output_shape" in c.kwargs
        ),
        variant="skimage-bilinear",
        tier=Close(atol=1e-12),
        reason="skimage.transform.resize(order=1, mode='edge', anti_aliasing=False) samples the "
        "same positions (grid_mode) through scipy.ndimage.zoom; float64 rounding differs",
        bench=_bench_resize(_sk_resize),
    ),
)

# --- scikit-image warp ------------------------------------------------------------------


def _sk_warp(img: np.ndarray, m: np.ndarray, **kw: Any) -> np.ndarray:
    from skimage.transform import warp

    m3 = m if m.shape == (3, 3) else np.vstack([m, [0, 0, 1]])
    order = {"nearest": 0, "bilinear": 1, "bicubic": 3}[kw["interpolation"]]
    return warp(
        img,
        np.linalg.inv(m3),
        output_shape=kw["output_shape"],
        order=order,
        mode=SK_MODE[kw["border"]],
        cval=kw["border_value"],
        preserve_range=True,
        clip=False,
    )


@st.composite
def _sk_cases(draw: st.DrawFn, interpolation: str, perspective: bool = False) -> Case:
    case = draw(
        _warp_cases(
            dtypes=("float64",),
            interpolations=(interpolation,),
            borders=tuple(SK_MODE),
            families=("random", "rotation"),
            perspective=perspective,
        )
    )
    kw = dict(case.kwargs)
    if np.ndim(kw["border_value"]):
        kw["border_value"] = kw["border_value"][0]
    if interpolation == "bicubic":
        kw["cubic_a"] = -0.5
    return Case(case.args, kw)


def _sk_entry(op: str, interpolation: str, **kw: Any) -> Entry:
    fn = core.warp_affine if op == "warp_affine" else core.warp_perspective
    persp = op == "warp_perspective"
    return Entry(
        op,
        "skimage",
        _core(fn),
        lambda img, m, **k: _sk_warp(img, m, **{a: b for a, b in k.items() if a != "cubic_a"}),
        lambda: _sk_cases(interpolation, persp),
        variant=f"skimage-{interpolation}",
        **kw,
    )


register(
    _sk_entry(
        "warp_affine",
        "nearest",
        reason="exact for generic matrices (the drawn families): scikit-image order 0 "
        "(scipy.ndimage.map_coordinates) rounds half up, the core half to even, so only a "
        "source position at an exact .5 (integer-scaled or quarter-turn maps) picks the other "
        "neighbour",
    ),
    _sk_entry(
        "warp_affine",
        "bilinear",
        tier=Close(atol=1e-12),
        reason="scikit-image blends (1 - dx) TL + dx TR with floor/ceil neighbours, the core "
        "p00 + dx (p01 - p00): the same value up to float64 rounding",
        bench=_bench_warp_skimage(),
    ),
    _sk_entry(
        "warp_affine",
        "bicubic",
        tier=Close(atol=1e-12),
        reason="core bicubic with cubic_a=-0.5 is scikit-image's order 3 (Catmull-Rom, x then "
        "y); float64 rounding differs",
    ),
    _sk_entry(
        "warp_perspective",
        "bilinear",
        tier=Close(atol=1e-12),
        reason="same positions (homogeneous division in float64) and blend up to float64 rounding",
        bench=_bench_warp_skimage(True),
    ),
)
