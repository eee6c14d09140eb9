"""Transform estimation against OpenCV and scikit-image.

Point sets come from a seeded generator: points uniform over a 640x480 image, a random
well-conditioned transform (a homography from the image corners jittered by up to 60
px, an affine map, a similarity), then exact, noisy (sigma 0.5 px) or noisy with 30%
uniform outliers destinations. Models are compared through the positions they give a
5x5 grid over the image (pixels), together with the inlier mask: a mask that differs
anywhere differs by 1, beyond every tolerance below.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref import estimation as core
from cvref.conformance._registry import Bench, Case, Entry, register
from cvref.conformance._tiers import Close, Exact, Lsb
from cvref.conformance.entries._common import SK, opencv_entry

_GRID = np.stack(np.meshgrid(np.linspace(0, 640, 5), np.linspace(0, 480, 5)), -1).reshape(-1, 2)


def _cv2() -> Any:
    import cv2

    return cv2


def _skt() -> Any:
    import skimage.transform

    return skimage.transform


def _truth(kind: str, rng: np.random.Generator) -> np.ndarray:
    m = np.eye(3)
    if kind == "homography":
        c = np.array([[0, 0], [640, 0], [640, 480], [0, 480]], float)
        return core.homography_from_points(c, c + rng.uniform(-60, 60, (4, 2))).matrix
    if kind == "affine":
        m[:2, :2] = np.eye(2) + rng.normal(0, 0.3, (2, 2))
    else:
        s, a = rng.uniform(0.5, 2), rng.uniform(-np.pi, np.pi)
        m[:2, :2] = s * np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    m[:2, 2] = rng.uniform(-100, 100, 2)
    return m


def _apply(m: np.ndarray | None, pts: np.ndarray) -> np.ndarray:
    if m is None:
        return np.full(pts.shape, np.nan)
    m = np.asarray(m, dtype=np.float64)
    if m.shape == (2, 3):
        m = np.vstack([m, [0.0, 0.0, 1.0]])
    h = pts @ m[:, :2].T + m[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        return h[:, :2] / h[:, 2:]


def scene(kind: str, n: int, family: str, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(src, dst) float64 point sets of one family ("exact", "noisy", "outliers")."""
    rng = np.random.default_rng(seed)
    m = _truth(kind, rng)
    p = rng.uniform(0, 1, (n, 2)) * [640, 480]
    q = _apply(m, p)
    if family != "exact":
        q = q + rng.normal(0, 0.5, q.shape)
    if family == "outliers":
        out = rng.random(n) < 0.3
        q[out] = rng.uniform(0, 1, (int(out.sum()), 2)) * [640, 480]
    return p, q


def _scene_cases(
    kind: str, n_min: int, families: tuple[str, ...], methods: tuple[int, ...], **extra: Any
) -> Any:
    def cases() -> st.SearchStrategy[Case]:
        @st.composite
        def build(draw: st.DrawFn) -> Case:
            family = draw(st.sampled_from(families))
            n = draw(st.integers(n_min, 60) | st.sampled_from([n_min, n_min + 1, 100]))
            p, q = scene(kind, n, family, draw(st.integers(0, 2**32 - 1)))
            if draw(st.booleans()):
                p, q = p.astype(np.float32), q.astype(np.float32)
            if draw(st.booleans()):
                p, q = p.reshape(-1, 1, 2), q.reshape(-1, 1, 2)
            kw = {k: draw(v) for k, v in extra.items()}
            return Case((p, q, draw(st.sampled_from(methods))), kw, label=family)

        return build()

    return cases


def _model_and_mask(fn: Any, *args: Any, **kwargs: Any) -> tuple[np.ndarray, np.ndarray]:
    m, mask = fn(*args, **kwargs)
    if np.count_nonzero(mask) < 8:
        m = None  # fits to fewer than 8 points are not compared (only their masks are)
    return _apply(m, _GRID), np.asarray(mask)


_MASK_REASON = (
    "the inlier mask must be identical (a differing label differs by 1); the model is "
    "compared by the positions it gives a 5x5 grid over the 640x480 image. OpenCV refines "
    "with {what}; cvref replays those Levenberg-Marquardt steps on the same float32 points "
    "(lambda 1e-4 times diag(J^T J), divided by up to 3 per accepted step, stop below a "
    "1e-6 relative cost decrease), but not the rounding noise of OpenCV's finite-difference "
    "geodesic term (amplified 1e8-fold): measured {size} px apart at most over the thorough "
    "profile"
)


def _refined_entry(
    name: str, cases: Any, atol: float, what: str, size: str, more: str = "", **kw: Any
) -> Entry:
    """A robust estimator compared through its model and inlier mask (see `_MASK_REASON`)."""
    reason = _MASK_REASON.format(what=what, size=size) + more
    return opencv_entry(
        name, cases, call=_model_and_mask, tier=Close(atol=atol), reason=reason, **kw
    )


def _points_bench(make: Any, reference: Any = None) -> Bench:
    """Timing on float32 point sets built by `make` (the generated image is ignored)."""
    return Bench(make, dtypes=("float32",), channels=(1,), reference=reference)


_THRESHOLDS = st.sampled_from([3.0, 1.0, 5.0])

register(
    _refined_entry(
        "estimateAffine2D",
        _scene_cases(
            "affine", 3, ("exact", "noisy", "outliers"), (8, 4), ransacReprojThreshold=_THRESHOLDS
        ),
        atol=2e-5,
        what="10 Levenberg-Marquardt iterations (a linear least-squares problem)",
        size="9.9e-6 (1.1e-5 in 1500 further cases)",
    ),
    _refined_entry(
        "estimateAffinePartial2D",
        _scene_cases(
            "similarity",
            2,
            ("exact", "noisy", "outliers"),
            (8, 4),
            ransacReprojThreshold=_THRESHOLDS,
        ),
        atol=2e-5,
        what="10 Levenberg-Marquardt iterations on 4 parameters (linear least squares)",
        size="6.8e-6 (1.1e-5 in 1500 further cases)",
    ),
    _refined_entry(
        "findHomography",
        _scene_cases("homography", 15, ("exact", "noisy", "outliers"), (8, 4)),
        atol=1e-4,
        what="at most 10 Levenberg-Marquardt iterations on the inliers' reprojection error",
        size="2.9e-5 (N >= 15; 7.8e-5 in 2250 further cases with N = 15-100, where OpenCV "
        "stops one tiny step before the replay)",
        more=". A final mask of fewer than 8 points leaves the model out of the comparison (a fit "
        "to garbage: both libraries' matrices are meaningless and differ). N >= 15 here (no mask "
        "differs in those 2250 cases): with 8-12 points grid positions differ by up to 7e-4 px "
        "(OpenCV stopping a step early), and 0-4 LMEDS masks in 600 differ per N, each a "
        "garbage fit whose recomputed mask keeps at most 1 point; LMEDS with 5-7 points can "
        "also pick a different sample (1 in 600 at N = 7; its medians are float32 rounding "
        "noise of exact 4-point fits)",
        bench=_points_bench(lambda _: Case((*_ransac_bench(), 8))),
    ),
    _refined_entry(
        "findHomography",
        _scene_cases("homography", 10, ("exact", "noisy"), (0,)),
        atol=2e-4,
        what="at most 10 Levenberg-Marquardt iterations on all points (method 0)",
        size="1.2e-4 at the grid corners, in one N = 10 case where OpenCV stops one step "
        "(a 5e-10 relative cost decrease) before the replay, 2.7e-5 otherwise",
        more="; N >= 10 (see findHomography/opencv for fewer points). Such early stops reach "
        "8e-4 px in 1200 further cases with N = 10-12 (as with the converged fit before), "
        "4.5e-5 px for N >= 15",
        variant="opencv-least-squares",
    ),
)


def _ransac_bench() -> tuple[np.ndarray, np.ndarray]:
    p, q = scene("homography", 1000, "outliers", 7)
    return p.astype(np.float32), q.astype(np.float32)


def _ls_bench(n: int = 10000) -> tuple[np.ndarray, np.ndarray]:
    p, q = scene("homography", n, "noisy", 8)
    return p.astype(np.float32), q.astype(np.float32)


# ----------------------------------------------------------------------------- core vs cv2


def _core_homography(p: np.ndarray, q: np.ndarray, method: int = 0) -> np.ndarray:
    return _apply(core.estimate_homography(p, q).matrix, _GRID)  # type: ignore[union-attr]


def _cv2_homography(p: np.ndarray, q: np.ndarray, method: int = 0) -> np.ndarray:
    return _apply(_cv2().findHomography(p, q, 0)[0], _GRID)


def _f32_scene(kind: str, families: tuple[str, ...], dtype: Any = np.float32) -> Any:
    def cases() -> st.SearchStrategy[Case]:
        return st.tuples(
            st.sampled_from(families), st.integers(10, 80), st.integers(0, 2**32 - 1)
        ).map(
            lambda t: Case(
                tuple(a.astype(dtype) for a in scene(kind, t[1], t[0], t[2])), label=t[0]
            )
        )

    return cases


def _core_ransac(p: np.ndarray, q: np.ndarray, threshold: float = 3.0) -> np.ndarray:
    """The inlier mask of core RANSAC (homography) as uint8."""
    fit = core.ransac(p, q, "homography", threshold=threshold, rng=0)
    return fit.inliers.astype(np.uint8)


def _cv2_ransac(p: np.ndarray, q: np.ndarray, threshold: float = 3.0) -> np.ndarray:
    return _cv2().findHomography(p, q, _cv2().RANSAC, threshold)[1].ravel()


register(
    Entry(
        "ransac",
        "opencv",
        _core_ransac,
        _cv2_ransac,
        lambda: st.tuples(st.integers(50, 300), st.integers(0, 2**32 - 1)).map(
            lambda t: Case(
                tuple(a.astype(np.float32) for a in scene("homography", t[0], "outliers", t[1])),
                label=f"N={t[0]}, 30% outliers",
            )
        ),
        variant="opencv-homography",
        tier=Exact(),
        reason="inlier masks on the issue's scenes (N = 50..300, 30% outliers, noise): core "
        "RANSAC (its own sampler, the float64 test |H p - q| <= 3, least-squares re-fits on "
        "the inliers until they are stable) and cv2.findHomography(RANSAC) (fixed-seed "
        "sampler, float32 errors, mask recomputed after 10 LevMarq steps) keep the same points "
        "in 400 of 400 scenes. The models are not compared: cv2 fits the minimal model's "
        "consensus set and then recomputes the mask, so its matrix is the fit of a slightly "
        "different set (up to 1.2 px apart at the 640x480 grid corners at N = 50); the core's "
        "is the least-squares fit of exactly its returned inliers",
        bench=_points_bench(
            lambda _: Case(_ransac_bench()),
            reference=lambda p, q: _cv2().findHomography(p, q, _cv2().RANSAC, 3.0),
        ),
    ),
    Entry(
        "estimate_homography",
        "opencv",
        _core_homography,
        _cv2_homography,
        _f32_scene("homography", ("exact", "noisy")),
        tier=Close(atol=2e-4),
        reason="the same optimum of the forward reprojection error (grid positions, px) from "
        "the same float32 points: cvref converges Levenberg-Marquardt from a Hartley-normalised "
        "DLT, OpenCV stops short of it (its float64 cost is the higher one) from its "
        "mean-absolute-deviation DLT (measured 1.2e-4 px at most for N >= 10, at the grid "
        "corners, where a 1-ulp float32 change of the input moves either model by ~5e-5 px)",
        bench=_points_bench(
            lambda _: Case(_ls_bench()), reference=lambda p, q: _cv2().findHomography(p, q, 0)
        ),
    ),
    Entry(
        "estimate_homography",
        "skimage",
        _core_homography,
        lambda p, q: _apply(_skt().ProjectiveTransform.from_estimate(p, q).params, _GRID),
        _f32_scene("homography", ("exact",), np.float64),
        tier=Close(atol=1e-7),
        reason="exact correspondences: both recover the true homography, cvref to ~1e-12, "
        "scikit-image's total least squares to ~1e-11 relative (grid positions in px)",
        bench=_points_bench(
            lambda _: Case(_ls_bench(1000)),
            reference=lambda p, q: _skt().ProjectiveTransform.from_estimate(p, q),
        ),
    ),
)


# ----------------------------------------------------------------------------- point maps


def _homography_points(draw: st.DrawFn, dim: int, dtype: Any) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    n = draw(st.integers(1, 40))
    if dim == 2:
        m = _truth("homography", rng)
        pts = rng.uniform(0, 1, (n, 2)) * [640, 480]
    else:
        m = np.eye(4) + rng.normal(0, 0.2, (4, 4))
        m[3] = [*rng.normal(0, 1e-3, 3), 1.0]
        pts = rng.uniform(-100, 100, (n, 3))
    shape = (n, 1, dim) if draw(st.booleans()) else (1, n, dim)
    return pts.astype(dtype).reshape(shape), m


def _perspective_cases(dtype: Any) -> Any:
    def cases() -> st.SearchStrategy[Case]:
        @st.composite
        def build(draw: st.DrawFn) -> Case:
            pts, m = _homography_points(draw, draw(st.sampled_from([2, 3])), dtype)
            return Case((pts, m))

        return build()

    return cases


_W0 = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])


def _transform_cases(dtypes: tuple[str, ...], exact_path: bool) -> Any:
    def cases() -> st.SearchStrategy[Case]:
        @st.composite
        def build(draw: st.DrawFn) -> Case:
            rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
            dt = np.dtype(draw(st.sampled_from(dtypes)))
            n = draw(st.integers(1, 40))
            if exact_path:
                c, rows, cols = 2, 2, 3
            else:
                c = draw(st.integers(1, 6))  # OpenCV takes any channel count
                rows = draw(st.integers(1, 6))
                cols = c + draw(st.integers(0, 1))
                if dt == np.float32 and (c, rows, cols) == (2, 2, 3):
                    cols = 2
            hi = 255 if dt == np.uint8 else 1000
            pts = rng.uniform(0 if dt.kind == "u" else -hi, hi, (n, 1, c)).astype(dt)
            m = rng.normal(0, 1, (rows, cols))
            return Case((pts, m))

        return build()

    return cases


register(
    opencv_entry(
        "perspectiveTransform",
        _perspective_cases(np.float32),
        examples=(Case((np.array([[[0.0, 5.0]], [[2.0, 1.0]]], np.float32), _W0), label="w=0"),),
    ),
    opencv_entry(
        "perspectiveTransform",
        _perspective_cases(np.float64),
        variant="opencv-float64",
        tier=Close(rtol=1e-13, atol=1e-12),
        reason="float64 points: OpenCV's order of the multiply-adds (not reproduced) changes "
        "the last bits of w and of the numerators (measured 5e-15 relative with w away from 0)",
    ),
    opencv_entry(
        "transform",
        _transform_cases(("float32",), exact_path=True),
    ),
    opencv_entry(
        "transform",
        _transform_cases(("float32",), exact_path=False),
        variant="opencv-float32",
        tier=Close(atol=1e-3),
        reason="float32 with other channel counts and matrix shapes: OpenCV's float32 "
        "multiply-add order is not reproduced; cvref computes in float64 and rounds once. "
        "Points up to 1000, entries ~N(0, 1): within 2 float32 ulps of the largest product "
        "term (ulp 4.9e-4 at 4096..8192); measured 4.9e-4",
    ),
    opencv_entry(
        "transform",
        _transform_cases(("float64",), exact_path=False),
        variant="opencv-float64",
        tier=Close(rtol=1e-14, atol=1e-11),
        reason="float64: OpenCV's order of the multiply-adds is not reproduced (last bits; "
        "measured 1.8e-12 absolute for outputs up to ~6000 with up to 6 channels)",
    ),
    opencv_entry(
        "transform",
        _transform_cases(("uint8",), exact_path=False),
        variant="opencv-uint8",
        tier=Lsb(1, 0.05),
        reason="integer points: OpenCV accumulates in float32 before rounding for some channel "
        "counts; cvref rounds the float64 value: one level on ties of the float32 rounding",
    ),
)


# ----------------------------------------------------------------------------- scikit-image

_SK_KINDS = {
    "euclidean": ("EuclideanTransform", "similarity", 2),
    "similarity": ("SimilarityTransform", "similarity", 2),
    "affine": ("AffineTransform", "affine", 3),
    "projective": ("ProjectiveTransform", "homography", 4),
}


def _params(tf: Any) -> np.ndarray:
    return tf.params if tf else np.full((3, 3), np.nan)


def _sk_cases(weights: bool) -> Any:
    def cases() -> st.SearchStrategy[Case]:
        @st.composite
        def build(draw: st.DrawFn) -> Case:
            ttype = draw(st.sampled_from(["affine", "projective"] if weights else list(_SK_KINDS)))
            _, kind, m = _SK_KINDS[ttype]
            n = draw(st.integers(m, 50))
            family = draw(st.sampled_from(["exact", "noisy"]))
            p, q = scene(kind, n, family, draw(st.integers(0, 2**32 - 1)))
            if not weights:
                return Case((ttype, p, q), label=family)
            w = np.random.default_rng(n).uniform(0, 1, n)
            return Case((ttype, p, q, w), label=family)

        return build()

    return cases


def _estimate_call(fn: Any, ttype: str, *args: Any) -> np.ndarray:
    return _params(fn(ttype, *args))


def _class_estimate(module: Any) -> Any:
    def run(ttype: str, p: np.ndarray, q: np.ndarray, w: np.ndarray) -> Any:
        return getattr(module(), _SK_KINDS[ttype][0]).from_estimate(p, q, weights=w)

    return run


def _sk_compat() -> Any:
    import cvref.compat.skimage as sk

    return sk


def _ransac_cases() -> st.SearchStrategy[Case]:
    @st.composite
    def build(draw: st.DrawFn) -> Case:
        ttype = draw(st.sampled_from(list(_SK_KINDS)))
        _, kind, m = _SK_KINDS[ttype]
        p, q = scene(kind, draw(st.integers(m + 2, 80)), "outliers", draw(st.integers(0, 2**32)))
        return Case(
            ((p, q), ttype, m, draw(st.sampled_from([1.0, 3.0]))),
            {"max_trials": draw(st.sampled_from([20, 100, 300])), "rng": draw(st.integers(0, 99))},
        )

    return build()


def _ransac_call(fn: Any, data: Any, ttype: str, m: int, thr: float, **kw: Any) -> Any:
    module = _sk_compat() if fn.__module__.startswith("cvref") else _skt()
    model, inliers = fn(data, getattr(module, _SK_KINDS[ttype][0]), m, thr, **kw)
    return _params(model), np.zeros(len(data[0]), bool) if inliers is None else inliers


_SK_REASON = (
    "the same recipe ({what}) in a different order of floating-point operations (economy SVD "
    "for N >= 5, row scaling): measured 2.5e-13 relative on the matrix entries at most"
)

register(
    Entry(
        "estimate_transform",
        "skimage",
        SK + "estimate_transform",
        "skimage.transform.estimate_transform",
        _sk_cases(weights=False),
        compat="estimate_transform",
        call=_estimate_call,
        tier=Close(rtol=1e-9, atol=1e-9),
        reason=_SK_REASON.format(what="normalised total least squares, Umeyama"),
    ),
    Entry(
        "from_estimate",
        "skimage",
        _class_estimate(_sk_compat),
        _class_estimate(_skt),
        _sk_cases(weights=True),
        variant="skimage-weights",
        call=_estimate_call,
        tier=Close(rtol=1e-9, atol=1e-9),
        reason=_SK_REASON.format(what="weighted total least squares"),
    ),
    Entry(
        "ransac",
        "skimage",
        SK + "ransac",
        "skimage.measure.ransac",
        lambda: _ransac_cases(),
        compat="ransac",
        call=_ransac_call,
        tier=Close(rtol=1e-9, atol=1e-9),
        reason="inliers identical with the same rng (a differing label differs by 1); the final "
        "model as estimate_transform/skimage",
    ),
)

__all__ = ["scene"]
