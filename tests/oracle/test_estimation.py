"""Estimation against cv2 / scikit-image beyond the registry: the course's example, exact
recovery, identical RANSAC/LMEDS masks on the issue's 30%-outlier scenes, degenerate input."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from cvref import DegenerateInputError, estimation
from cvref.compat import opencv as ocv
from cvref.conformance.entries.estimation import _GRID, _apply, scene


def test_course_affine_example_matches_cv2():
    src = np.array([[18, 47], [15, 100], [178, 6]], np.float32)
    dst = np.array([[48, 50], [48, 100], [212, 50]], np.float32)
    want = cv2.getAffineTransform(src, dst)
    got = estimation.affine_from_points(src, dst).matrix
    np.testing.assert_allclose(got[:2], want, rtol=0, atol=1e-12)
    np.testing.assert_allclose(got[:2] @ [18, 47, 1], [48, 50], atol=1e-12)


@pytest.mark.parametrize("seed", range(20))
def test_exact_correspondences_recover_the_truth(seed):
    rng = np.random.default_rng(seed)
    p = rng.uniform(0, 1, (50, 2)) * [640, 480]
    corners = np.array([[0, 0], [640, 0], [640, 480], [0, 480]], float)
    for kind, fit, n in (
        ("homography", estimation.estimate_homography, 50),
        ("homography4", estimation.homography_from_points, 4),
        ("affine", estimation.estimate_affine, 50),
        ("affine3", estimation.affine_from_points, 3),
        ("similarity", estimation.estimate_similarity, 50),
        ("rigid", estimation.estimate_rigid, 50),
    ):
        m = np.eye(3)
        pts = corners if kind == "homography4" else p[:n]
        if kind.startswith("homography"):
            m = estimation.homography_from_points(
                corners, corners + rng.uniform(-60, 60, (4, 2))
            ).matrix.copy()
        elif kind.startswith("affine"):
            m[:2, :2] += rng.normal(0, 0.3, (2, 2))
        else:
            a = rng.uniform(-np.pi, np.pi)
            s = 1.0 if kind == "rigid" else rng.uniform(0.5, 2)
            m[:2, :2] = s * np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
        m[:2, 2] += rng.uniform(-100, 100, 2)
        got = fit(pts, _apply(m, pts)).matrix
        assert np.abs(got - m).max() <= 1e-10 * np.abs(m).max(), kind


@pytest.mark.parametrize(
    ("fn", "kind", "method"),
    [
        (("estimateAffine2D",), "affine", 8),
        (("estimateAffine2D",), "affine", 4),
        (("estimateAffinePartial2D",), "similarity", 8),
        (("estimateAffinePartial2D",), "similarity", 4),
        (("findHomography",), "homography", 8),
        (("findHomography",), "homography", 4),
    ],
)
def test_outlier_masks_identical_to_cv2(fn, kind, method):
    name = fn[0]
    for trial in range(25):
        p, q = scene(kind, 100, "outliers", 1000 + trial)
        p, q = p.astype(np.float32), q.astype(np.float32)
        args = (p, q, method) if name == "findHomography" else (p, q)
        kw = {} if name == "findHomography" else {"method": method}
        m1, k1 = getattr(ocv, name)(*args, **kw)
        m2, k2 = getattr(cv2, name)(*args, **kw)
        assert np.array_equal(k1, k2), (name, method, trial)
        assert k1.dtype == np.uint8
        assert k1.shape == (100, 1)
        assert np.abs(_apply(m1, _GRID) - _apply(m2, _GRID)).max() < 3e-5  # measured 9.5e-6


@pytest.mark.parametrize("name", ["estimateAffine2D", "estimateAffinePartial2D"])
@pytest.mark.parametrize("iters", [1, 2, 3])
def test_affine_refine_iters_replay_cv2_steps(name, iters):
    # 1 step of OpenCV's LevMarq stops ~7e-4 px short of the least-squares fit; the
    # replay matches it to OpenCV's own finite-difference noise (measured 7.9e-6 px)
    kind = "affine" if name == "estimateAffine2D" else "similarity"
    for trial in range(20):
        p, q = scene(kind, 10 + 3 * trial, ("noisy", "outliers")[trial % 2], 300 + trial)
        p, q = p.astype(np.float32), q.astype(np.float32)
        m1, k1 = getattr(ocv, name)(p, q, refineIters=iters)
        m2, k2 = getattr(cv2, name)(p, q, refineIters=iters)
        assert np.array_equal(k1, k2), (name, trial)
        assert np.abs(_apply(m1, _GRID) - _apply(m2, _GRID)).max() < 3e-5, (name, trial)


def test_homography_refinement_replays_cv2_steps_on_few_points():
    # 6-9 points, sigma 2 px: OpenCV's 10 LevMarq iterations end short of the optimum;
    # the replay follows them (p90 3.6e-5 px; the converged fit was 4.1e-4 px)
    d = []
    for trial in range(40):
        p, q = scene("homography", 6 + trial % 4, "exact", 500 + trial)
        q = q + np.random.default_rng(trial).normal(0, 2.0, q.shape)
        p, q = p.astype(np.float32), q.astype(np.float32)
        for method in (0, ocv.RANSAC):
            h1, k1 = ocv.findHomography(p, q, method, 10.0)
            h2, k2 = cv2.findHomography(p, q, method, 10.0)
            assert np.array_equal(k1, k2), (trial, method)
            d.append(np.abs(_apply(h1, _GRID) - _apply(h2, _GRID)).max())
    assert np.median(d) < 3e-5
    assert np.percentile(d, 90) < 1e-4


def test_degenerate_input_cv2_conventions():
    line = np.stack([np.arange(10.0), 2 * np.arange(10.0)], 1).astype(np.float32)
    same = np.ones((10, 2), np.float32)
    for pts in (line, same):
        h1, k1 = ocv.findHomography(pts, pts, ocv.RANSAC)
        h2, k2 = cv2.findHomography(pts, pts, cv2.RANSAC)
        assert h1 is None
        assert h2 is None
        assert np.array_equal(k1, k2)
    m1, k1 = ocv.estimateAffine2D(line, line)
    m2, k2 = cv2.estimateAffine2D(line, line)
    assert m1 is None
    assert m2 is None
    assert np.array_equal(k1, k2)
    with pytest.raises(ValueError, match="at least 4"):
        ocv.findHomography(line[:3], line[:3])


def test_degenerate_input_core_raises_naming_points():
    line = np.stack([np.arange(10.0), 2 * np.arange(10.0)], 1)
    with pytest.raises(DegenerateInputError, match="one line"):
        estimation.estimate_affine(line, line)
    with pytest.raises(DegenerateInputError, match="one line"):
        estimation.estimate_homography(line, line)
    with pytest.raises(DegenerateInputError, match=r"src\[0\] and src\[2\] are the same"):
        estimation.affine_from_points([[0, 0], [1, 0], [0, 0]], [[0, 0], [1, 0], [0, 1]])
    quad = [[0, 0], [1, 1], [2, 2], [0, 1]]
    with pytest.raises(DegenerateInputError, match=r"src\[0\], src\[1\] and src\[2\]"):
        estimation.homography_from_points(quad, [[0, 0], [1, 0], [1, 1], [0, 1]])
    with pytest.raises(DegenerateInputError, match="at least 4"):
        estimation.estimate_homography(line[:3], line[:3])
    with pytest.raises(DegenerateInputError, match="infinity"):
        estimation.estimate_affine([[0, 0, 1], [1, 0, 1], [0, 1, 0]], [[0, 0], [1, 0], [0, 1]])
    with pytest.raises(DegenerateInputError, match="coincide"):
        estimation.estimate_similarity(np.ones((5, 2)), line[:5])
    with pytest.raises(DegenerateInputError, match="minimal samples"):
        estimation.ransac(line, line, "homography", rng=0)
