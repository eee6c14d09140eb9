"""Properties of the estimators: equivariance, order independence, determinism."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from cvref import estimation
from cvref.conformance.entries.estimation import _apply, scene

seeds = st.integers(0, 2**32 - 1)
FITS = {
    "affine": (estimation.estimate_affine, "affine"),
    "similarity": (estimation.estimate_similarity, "similarity"),
    "homography": (estimation.estimate_homography, "homography"),
}


def _similarity(rng: np.random.Generator) -> np.ndarray:
    a, s = rng.uniform(-np.pi, np.pi), rng.uniform(0.5, 2)
    m = np.eye(3)
    m[:2, :2] = s * np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    m[:2, 2] = rng.uniform(-50, 50, 2)
    return m


@settings(max_examples=25)
@given(seeds, st.sampled_from(sorted(FITS)), st.integers(6, 40))
def test_equivariance(seed, name, n):
    """Estimating from (A src, B dst) gives B M A^-1 (similarities A, B keep LS costs)."""
    fit, kind = FITS[name]
    p, q = scene(kind, n, "noisy", seed)
    rng = np.random.default_rng(seed)
    a, b = _similarity(rng), _similarity(rng)
    m = fit(p, q).matrix
    if name != "homography":
        b[:2, :2] /= np.sqrt(abs(np.linalg.det(b[:2, :2])))  # keep dst distances: a rotation
    m2 = fit(_apply(a, p), _apply(b, q)).matrix
    want = b @ m @ np.linalg.inv(a)
    want /= want[2, 2]
    np.testing.assert_allclose(m2, want, rtol=1e-7, atol=1e-7 * np.abs(want).max())


@settings(max_examples=25)
@given(seeds, st.sampled_from(sorted(FITS)), st.integers(6, 40))
def test_least_squares_does_not_depend_on_point_order(seed, name, n):
    fit, kind = FITS[name]
    p, q = scene(kind, n, "noisy", seed)
    perm = np.random.default_rng(seed).permutation(n)
    m1, m2 = fit(p, q).matrix, fit(p[perm], q[perm]).matrix
    np.testing.assert_allclose(m1, m2, rtol=1e-9, atol=1e-9 * np.abs(m1).max())


@settings(max_examples=25)
@given(seeds, st.sampled_from(sorted(FITS)), st.integers(6, 40))
def test_estimates_do_not_depend_on_memory_layout(seed, name, n):
    # Fortran-ordered and strided points gave results 1.8e-15 apart (BLAS on the layout)
    fit, kind = FITS[name]
    p, q = scene(kind, n, "noisy", seed)
    m = fit(p, q).matrix
    wide = np.repeat(p, 2, axis=1)[:, ::2]  # a strided view of the same values
    for src, dst in ((np.asfortranarray(p), np.asfortranarray(q)), (wide, q)):
        np.testing.assert_array_equal(fit(src, dst).matrix, m)


@settings(max_examples=10)
@given(seeds, st.sampled_from(["affine", "similarity", "rigid", "homography"]), st.integers(0, 9))
def test_robust_same_seed_same_result(seed, model, rng_seed):
    kind = {"rigid": "similarity", "homography": "homography"}.get(model, model)
    p, q = scene(kind, 40, "outliers", seed)
    if model == "rigid":
        q = p + np.array([3.0, -2.0])
    for robust in (estimation.ransac, estimation.lmeds):
        r1 = robust(p, q, model, rng=rng_seed)
        r2 = robust(p, q, model, rng=np.random.default_rng(rng_seed))
        assert r1.transform == r2.transform
        assert np.array_equal(r1.inliers, r2.inliers)


@settings(max_examples=10)
@given(seeds)
def test_ransac_finds_the_outliers(seed):
    p, q = scene("homography", 100, "exact", seed)
    bad = np.random.default_rng(seed).random(100) < 0.3
    q[bad] += 50.0
    result = estimation.ransac(p, q, "homography", threshold=1.0, rng=seed)
    assert np.array_equal(result.inliers, ~bad)
