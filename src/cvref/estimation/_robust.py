"""Robust estimation: RANSAC and least median of squares (LMedS)."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import DegenerateInputError
from cvref._core.validate import check_choice, check_real
from cvref.estimation._common import check_pair, residuals
from cvref.estimation._homography import (
    _NULLITY_RTOL,
    dlt,
    estimate_homography,
    scaled,
)
from cvref.estimation._linear import _umeyama, estimate_affine, estimate_similarity
from cvref.geometry import Transform

__all__ = ["MODELS", "RobustResult", "lmeds", "ransac"]

#: Model name -> (points in a minimal sample, Transform kind).
MODELS: dict[str, tuple[int, str]] = {
    "affine": (3, "affine"),
    "similarity": (2, "similarity"),
    "rigid": (2, "rigid"),
    "homography": (4, "projective"),
}


@dataclass(frozen=True)
class RobustResult:
    """The outcome of a robust estimation.

    Attributes
    ----------
    transform : Transform
        The model (refined on the inliers when asked).
    inliers : (N,) ndarray of bool
        The points the final model explains (residual <= threshold).
    n_trials : int
        Minimal samples drawn.

    ``model, inliers = result`` unpacks the first two.
    """

    transform: Transform
    inliers: NDArray[np.bool_]
    n_trials: int

    def __iter__(self) -> Iterator[object]:
        yield self.transform
        yield self.inliers


def _cross_ok(pts: NDArray[np.float64]) -> bool:
    """No three of the sample's points on one line (relative 1e-10)."""
    xy = pts.tolist()  # Python floats: the same double operations, without numpy scalars
    n = len(xy)
    for i in range(n):
        xi, yi = xy[i]
        for j in range(i + 1, n):
            ax, ay = xy[j][0] - xi, xy[j][1] - yi
            na = math.hypot(ax, ay)
            for k in range(j + 1, n):
                bx, by = xy[k][0] - xi, xy[k][1] - yi
                cross = abs(ax * by - ay * bx)
                if not cross > 1e-10 * na * math.hypot(bx, by):
                    return False
    return True


def _minimal(model: str) -> Callable[[NDArray, NDArray], NDArray | None]:
    """The minimal solver of `model`: (src, dst) sample -> 3x3 matrix or None."""

    def affine(p: NDArray, q: NDArray) -> NDArray | None:
        if not _cross_ok(p):
            return None
        a = np.ones((3, 3))
        a[:, :2] = p
        m = np.eye(3)
        m[:2] = np.linalg.solve(a, q).T
        return m

    def similarity(p: NDArray, q: NDArray) -> NDArray | None:
        if np.all(p[0] == p[1]) or (model == "similarity" and np.all(q[0] == q[1])):
            return None
        return _umeyama(p, q, model == "similarity", model)

    def homography(p: NDArray, q: NDArray) -> NDArray | None:
        if not (_cross_ok(p) and _cross_ok(q)):
            return None
        try:
            return scaled(dlt(p, q))
        except DegenerateInputError:
            return None

    return {"affine": affine, "homography": homography}.get(model, similarity)


#: Minimal samples drawn and solved together (one batched solve and one (B, N)
#: residual array instead of B small calls).
_CHUNK = 64


def _samples(gen: np.random.Generator, n: int, m: int, count: int) -> NDArray[np.intp]:
    """`count` minimal samples as (count, m) indices: m distinct points each, uniform.

    Rows of ``gen.integers(0, n, (count, m))`` with a repeated index are drawn again
    (rejection keeps every ordered m-tuple of distinct indices equally likely); the
    same generator state gives the same samples on every platform.
    """
    out = gen.integers(0, n, (count, m))
    while True:
        srt = np.sort(out, axis=1)
        bad = np.flatnonzero((srt[:, 1:] == srt[:, :-1]).any(axis=1))
        if not bad.size:
            return out.astype(np.intp)
        out[bad] = gen.integers(0, n, (bad.size, m))


def _cross_ok_batch(pts: NDArray[np.float64]) -> NDArray[np.bool_]:
    """`_cross_ok` of each sample of (B, k, 2) points, vectorised (the same arithmetic)."""
    ok = np.ones(pts.shape[0], bool)
    k = pts.shape[1]
    for i, j, t in itertools.combinations(range(k), 3):
        a = pts[:, j] - pts[:, i]
        b = pts[:, t] - pts[:, i]
        cross = np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
        ok &= cross > 1e-10 * np.hypot(a[:, 0], a[:, 1]) * np.hypot(b[:, 0], b[:, 1])
    return ok


def _normalise_batch(pts: NDArray[np.float64]) -> tuple[NDArray, NDArray, NDArray[np.bool_]]:
    """Hartley normalisation of each (B, k, 2) sample: (T (B, 3, 3), points, defined)."""
    c = pts.mean(axis=1)
    d = pts - c[:, None]
    mean_dist = np.hypot(d[..., 0], d[..., 1]).mean(axis=1)
    ok = mean_dist > 0
    s = math.sqrt(2.0) / np.where(ok, mean_dist, 1.0)
    t = np.zeros((pts.shape[0], 3, 3))
    t[:, 0, 0] = t[:, 1, 1] = s
    t[:, :2, 2] = -s[:, None] * c
    t[:, 2, 2] = 1.0
    return t, d * s[:, None, None], ok


def _homographies(p: NDArray[np.float64], q: NDArray[np.float64]) -> tuple[NDArray, NDArray]:
    """The normalised DLT of each 4-point sample: (H (B, 3, 3) scaled, valid (B,))."""
    ok = _cross_ok_batch(p) & _cross_ok_batch(q)
    tp, pn, okp = _normalise_batch(p)
    tq, qn, okq = _normalise_batch(q)
    ok &= okp & okq
    vals, vecs = np.linalg.eigh(_normal_matrices(pn, qn))
    ok &= vals[:, 1] > _NULLITY_RTOL * vals[:, -1]
    g = vecs[:, :, 0].reshape(-1, 3, 3)
    tq[~ok] = np.eye(3)  # keeps the batched solve regular; those samples are dropped
    h = np.linalg.solve(tq, g @ tp)
    h[~ok] = np.eye(3)
    # `scaled`, batched: divide by h33, or by the norm (largest entry positive) when h33 ~ 0
    flat = h.reshape(-1, 9)
    big = np.abs(flat).max(axis=1)
    by_h33 = np.abs(flat[:, 8]) > 1e-12 * big
    norm = np.linalg.norm(flat, axis=1)
    lead = flat[np.arange(len(flat)), np.argmax(np.abs(flat), axis=1)]
    div = np.where(by_h33, flat[:, 8], np.where(lead > 0, norm, -norm))
    return (flat / div[:, None]).reshape(-1, 3, 3), ok


def _normal_matrices(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
    """`normal_matrix` of each (B, k, 2) sample pair, as (B, 9, 9)."""
    pp = np.concatenate([p, np.ones((*p.shape[:2], 1))], axis=2)
    u, v = q[..., 0:1], q[..., 1:2]
    cols = np.concatenate([pp, pp * u, pp * v, pp * (u * u + v * v)], axis=2)
    g = pp.transpose(0, 2, 1) @ cols  # (B, 3, 12)
    m = np.zeros((p.shape[0], 9, 9))
    m[:, 0:3, 0:3] = m[:, 3:6, 3:6] = g[:, :, 0:3]
    m[:, 0:3, 6:9] = -g[:, :, 3:6]
    m[:, 3:6, 6:9] = -g[:, :, 6:9]
    m[:, 6:9, 0:3] = m[:, 0:3, 6:9].transpose(0, 2, 1)
    m[:, 6:9, 3:6] = m[:, 3:6, 6:9].transpose(0, 2, 1)
    m[:, 6:9, 6:9] = g[:, :, 9:12]
    return m


def _affines(p: NDArray[np.float64], q: NDArray[np.float64]) -> tuple[NDArray, NDArray]:
    """The affine map of each 3-point sample (the 3x3 system solved), and valid (B,)."""
    ok = _cross_ok_batch(p)
    a = np.ones((p.shape[0], 3, 3))
    a[:, :, :2] = p
    a[~ok] = np.eye(3)
    m = np.zeros((p.shape[0], 3, 3))
    m[:, :2] = np.linalg.solve(a, q).transpose(0, 2, 1)
    m[:, 2, 2] = 1.0
    return m, ok


def _candidates(model: str, p: NDArray, q: NDArray) -> tuple[NDArray, NDArray[np.bool_]]:
    """The minimal-sample models of (B, m, 2) samples: (B, 3, 3) matrices, valid (B,)."""
    if model == "homography":
        return _homographies(p, q)
    if model == "affine":
        return _affines(p, q)
    solve = _minimal(model)
    found = [solve(a, b) for a, b in zip(p, q, strict=True)]
    ok = np.array([h is not None for h in found])
    return np.stack([np.eye(3) if h is None else h for h in found]), ok


def _inlier_bounds(
    h: NDArray[np.float64], p: NDArray[np.float64], q: NDArray[np.float64], thr: float
) -> NDArray[np.intp]:
    """Upper bounds of the inlier counts of (B, 3, 3) models: points with
    ``|u - x' w|^2 + |v - y' w|^2 <= thr^2 w^2 (1 + 1e-9)``, from one batched product.

    The slack covers the rounding of this form against ``|M(p) - q| <= thr``, so a
    model whose bound is below the best count cannot beat it; the others are scored
    exactly with `reprojection_residuals`.
    """
    ph = np.concatenate([p.T, np.ones((1, p.shape[0]))])
    uvw = h @ ph  # (B, 3, N)
    u, v, w = uvw[:, 0], uvw[:, 1], uvw[:, 2]
    du = u - q[:, 0] * w
    dv = v - q[:, 1] * w
    du *= du
    dv *= dv
    du += dv
    w *= w
    w *= thr * thr * (1 + 1e-9)
    return np.count_nonzero(du <= w, axis=1)


def _refit(model: str, p: NDArray, q: NDArray) -> NDArray:
    if model == "affine":
        return estimate_affine(p, q).matrix  # type: ignore[union-attr]
    if model == "homography":
        return estimate_homography(p, q).matrix  # type: ignore[union-attr]
    return estimate_similarity(p, q, scale=model == "similarity").matrix  # type: ignore[union-attr]


def _setup(
    src: ArrayLike, dst: ArrayLike, model: str, confidence: float, max_iters: int
) -> tuple[NDArray, NDArray, int, float]:
    check_choice(model, "model", tuple(MODELS))
    m = MODELS[model][0]
    p, q = check_pair(src, dst, m, f"a robust {model} estimate")
    conf = check_real(confidence, "confidence")
    if not 0 < conf < 1:
        raise ValueError(f"confidence must be in (0, 1), got {conf}")
    if isinstance(max_iters, bool) or not isinstance(max_iters, (int, np.integer)):
        raise TypeError(f"max_iters must be an int, got {type(max_iters).__name__}")
    if max_iters < 1:
        raise ValueError(f"max_iters must be >= 1, got {max_iters}")
    return p, q, m, conf


def _trials_needed(confidence: float, inlier_ratio: float, m: int, cap: int) -> int:
    """``ceil(log(1 - p) / log(1 - w^m))``, at most `cap` (0 when every point is an inlier)."""
    good = inlier_ratio**m
    if good >= 1:
        return 0
    if good <= 0:
        return cap
    return min(cap, math.ceil(math.log(1 - confidence) / math.log1p(-good)))


def _finish(
    model: str,
    p: NDArray,
    q: NDArray,
    best: NDArray,
    inliers: NDArray,
    threshold: float,
    refine: bool,
    trials: int,
) -> RobustResult:
    m = MODELS[model][0]
    if refine:
        for _ in range(10):
            if np.count_nonzero(inliers) < m:
                break
            try:
                fit = _refit(model, p[inliers], q[inliers])
            except DegenerateInputError:
                break
            again = residuals(fit, p, q) <= threshold
            if np.count_nonzero(again) < np.count_nonzero(inliers):
                break  # the refit explains fewer points: keep the sample's model
            best, settled, inliers = fit, bool(np.array_equal(again, inliers)), again
            if settled:
                break
    return RobustResult(Transform(best, MODELS[model][1]), inliers, trials)


def _generator(rng: int | np.random.Generator | None) -> np.random.Generator:
    if isinstance(rng, np.random.Generator):
        return rng
    if rng is not None and (isinstance(rng, bool) or not isinstance(rng, (int, np.integer))):
        raise TypeError(f"rng must be None, an int seed or a numpy Generator, got {rng!r}")
    return np.random.default_rng(rng)


def _no_model(model: str, n: int, trials: int) -> DegenerateInputError:
    return DegenerateInputError(
        f"none of the {trials} minimal samples of the {n} correspondences gave a {model} "
        "(every sample was collinear or had repeated points): the points are degenerate"
    )


def ransac(
    src: ArrayLike,
    dst: ArrayLike,
    model: str = "homography",
    *,
    threshold: float = 3.0,
    confidence: float = 0.99,
    max_iters: int = 2000,
    rng: int | np.random.Generator | None = None,
    refine: bool = True,
) -> RobustResult:
    """RANSAC: the model with the most inliers over random minimal samples.

    Parameters
    ----------
    src, dst : (N, 2) array_like
        Corresponding points (x, y), N at least the minimal sample size.
    model : {"affine", "similarity", "rigid", "homography"}
        What to fit; minimal samples of 3, 2, 2 and 4 pairs.
    threshold : float
        A pair is an inlier when ``|M(p) - q| <= threshold`` (pixels).
    confidence : float
        In (0, 1): the trial count adapts to ``ceil(log(1 - c) / log(1 - w^m))`` for
        the best inlier ratio w so far.
    max_iters : int
        At most this many minimal samples.
    rng : int, numpy.random.Generator or None
        The sampler (``numpy.random.default_rng(rng)``); an int seed gives the same
        result on every platform.
    refine : bool
        Re-fit the model by least squares on its inliers (then re-classify, until the
        inlier set is stable).

    Returns
    -------
    RobustResult
        ``.transform``, ``.inliers`` ((N,) bool), ``.n_trials``.

    Raises
    ------
    DegenerateInputError
        If no sample gives a model (all points collinear or repeated), or too few pairs.

    Notes
    -----
    Samples are m distinct indices drawn with ``rng.integers`` (rows with a repeat
    drawn again), in chunks of 8, 8, 16, 32 and then 64 samples that are solved
    together; the count adapts within a chunk. Samples with three collinear
    points (or repeated points for the 2-point models) are skipped but counted. A
    model replaces the best one when it has more inliers, or as many with a smaller
    sum of squared inlier residuals. ``cv2.findHomography`` / ``estimateAffine2D``
    use their own fixed-seed generator and float32 arithmetic
    (:mod:`cvref.compat.opencv` reproduces them); ``skimage.measure.ransac`` counts
    ``residual < threshold`` (strict).

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> src = rng.uniform(0, 100, (20, 2))
    >>> dst = src + [5, -3]
    >>> dst[0] += 40
    >>> model, inliers = ransac(src, dst, "affine", rng=1)
    >>> np.round(model.matrix, 9).tolist(), int(inliers.sum()), bool(inliers[0])
    ([[1.0, 0.0, 5.0], [0.0, 1.0, -3.0], [0.0, 0.0, 1.0]], 19, False)
    """
    p, q, m, conf = _setup(src, dst, model, confidence, max_iters)
    thr = check_real(threshold, "threshold", nonnegative=True)
    gen = _generator(rng)
    n = p.shape[0]
    best: NDArray | None = None
    best_in = np.zeros(n, bool)
    best_count, best_score = -1, math.inf
    needed, trials = max_iters, 0
    while trials < needed:
        # chunks of 8, 8, 16, 32, 64, 64, ...: few wasted samples once the count adapts
        idx = _samples(gen, n, m, min(_CHUNK, max(8, trials), needed - trials))
        hs, valid = _candidates(model, p[idx], q[idx])
        good = np.flatnonzero(valid)
        bounds = _inlier_bounds(hs[good], p, q, thr) if thr > 0 else None
        for row, b in enumerate(good.tolist()):
            if trials + b >= needed:
                break
            if bounds is not None and bounds[row] < best_count:
                continue
            r = residuals(hs[b], p, q)
            inl = r <= thr
            count = int(np.count_nonzero(inl))
            if count < best_count:
                continue  # (the score decides ties only)
            score = float(np.sum(r[inl] ** 2))
            if count > best_count or score < best_score:
                best, best_in, best_count, best_score = hs[b], inl, count, score
                done = trials + b + 1
                needed = min(needed, max(done, _trials_needed(conf, count / n, m, max_iters)))
        trials = min(needed, trials + len(idx))
    if best is None:
        raise _no_model(model, n, trials)
    return _finish(model, p, q, best, best_in, thr, refine, trials)


def lmeds(
    src: ArrayLike,
    dst: ArrayLike,
    model: str = "homography",
    *,
    confidence: float = 0.99,
    max_iters: int = 2000,
    rng: int | np.random.Generator | None = None,
    refine: bool = True,
) -> RobustResult:
    """Least median of squares: the minimal-sample model with the smallest median residual.

    Parameters
    ----------
    src, dst : (N, 2) array_like
        Corresponding points (x, y).
    model : {"affine", "similarity", "rigid", "homography"}
        What to fit.
    confidence : float
        In (0, 1): ``ceil(log(1 - c) / log(1 - 0.5^m))`` samples are drawn (enough
        for half the points being outliers), at most `max_iters`.
    max_iters : int
        Upper bound on the samples.
    rng : int, numpy.random.Generator or None
        The sampler.
    refine : bool
        Re-fit by least squares on the inliers.

    Returns
    -------
    RobustResult
        Inliers are the pairs with residual <= 2.5 sigma, where
        ``sigma = 1.4826 (1 + 5 / (N - m)) sqrt(median r^2)`` (Rousseeuw and Leroy),
        at least 1e-3.

    Raises
    ------
    DegenerateInputError
        If no sample gives a model.

    Notes
    -----
    LMedS needs no threshold but breaks down beyond 50% outliers.
    ``cv2.findHomography(..., cv2.LMEDS)`` uses the same sigma rule with the upper
    median and its own fixed-seed sampler (see :mod:`cvref.compat.opencv`).

    Examples
    --------
    >>> src = np.random.default_rng(0).uniform(0, 100, (20, 2))
    >>> dst = 2 * src
    >>> dst[:3] += 50
    >>> model, inliers = lmeds(src, dst, "similarity", rng=0)
    >>> np.round(model.matrix, 9).tolist(), int(inliers.sum())
    ([[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]], 17)
    """
    p, q, m, conf = _setup(src, dst, model, confidence, max_iters)
    gen = _generator(rng)
    n = p.shape[0]
    needed = min(max_iters, max(3, _trials_needed(conf, 0.5, m, max_iters)))
    best: NDArray | None = None
    best_med = math.inf
    for start in range(0, needed, _CHUNK):
        idx = _samples(gen, n, m, min(_CHUNK, needed - start))
        hs, valid = _candidates(model, p[idx], q[idx])
        meds = np.median(residuals(hs[valid], p, q) ** 2, axis=1)
        for h, med in zip(hs[valid], meds.tolist(), strict=True):
            if med < best_med:
                best, best_med = h, med
    if best is None:
        raise _no_model(model, n, needed)
    extra = 1 + 5 / (n - m) if n > m else 1.0
    thr = max(1e-3, 2.5 * 1.4826 * extra * math.sqrt(best_med))
    inl = residuals(best, p, q) <= thr
    return _finish(model, p, q, best, inl, thr, refine, needed)
