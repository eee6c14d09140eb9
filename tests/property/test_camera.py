"""Invariants of the camera core: round trips and consistency of the models."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cvref import camera

SEEDS = st.integers(0, 2**32 - 1)


def _axis(rng):
    k = rng.normal(size=3)
    return k / np.linalg.norm(k)


def _pose(rng):
    return camera.rotation_from_axis_angle(_axis(rng) * rng.uniform(0, np.pi)), rng.normal(size=3)


@given(SEEDS)
def test_projection_then_back_projection_returns_the_point(seed):
    rng = np.random.default_rng(seed)
    rot, t = _pose(rng)
    k = camera.intrinsic_matrix(
        rng.uniform(200, 2000),
        rng.uniform(200, 2000),
        cx=rng.uniform(0, 640),
        cy=rng.uniform(0, 480),
        skew=rng.uniform(-3, 3),
    )
    cam = np.column_stack([rng.uniform(-2, 2, (20, 2)), rng.uniform(0.5, 20, 20)])
    world = (cam - t) @ rot
    uv = camera.project_points(world, k, rot, t)
    back = camera.back_project(uv, cam[:, 2], k, rot, t)
    np.testing.assert_allclose(back, world, rtol=0, atol=1e-9 * (1 + np.abs(world).max()))


@given(SEEDS)
def test_affine_models_agree_with_perspective_to_first_order(seed):
    rng = np.random.default_rng(seed)
    k = camera.intrinsic_matrix(800.0, cx=320.0, cy=240.0)
    ref = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), 50.0])
    eps = 1e-3
    pts = ref + rng.uniform(-1, 1, (10, 3)) * eps * 50
    persp = camera.project_points(pts, k)
    para = camera.project_points(pts, k, model="para_perspective", reference=ref)
    weak = camera.project_points(pts, k, model="scaled_orthographic", reference=ref)
    assert np.abs(para - persp).max() < 800 * 10 * eps**2  # second order in the offsets
    assert np.abs(weak - persp).max() <= np.abs(para - persp).max() + 800 * 0.05 * eps
    ortho = camera.project_points(pts, k, model="orthographic")
    np.testing.assert_allclose(ortho, pts[:, :2] * 800 + [320, 240])


@given(SEEDS, st.sampled_from([4, 5, 8, 12, 14]))
def test_distort_then_undistort_returns_the_point(seed, n):
    rng = np.random.default_rng(seed)
    d = np.zeros(n)
    d[:2] = rng.uniform(-0.2, 0.2, 2)
    d[2:4] = rng.uniform(-0.01, 0.01, 2)
    if n >= 5:
        d[4] = rng.uniform(-0.05, 0.05)
    if n >= 8:
        d[5:8] = rng.uniform(-0.05, 0.05, 3)
    if n >= 12:
        d[8:12] = rng.uniform(-0.005, 0.005, 4)
    if n >= 14:
        d[12:] = rng.uniform(-0.05, 0.05, 2)
    pts = rng.uniform(-0.6, 0.6, (50, 2))
    dist = camera.distort_points(pts, d)
    back = camera.undistort_points(dist, d, tolerance=1e-13)
    np.testing.assert_allclose(back, pts, rtol=0, atol=1e-11)


@given(
    SEEDS,
    st.sampled_from([0.0, 1e-14, 1e-9, 1e-5, 0.3, 1.0, 2.0, 2.1, 3.0]),
    st.sampled_from([0.0, 1e-12, 1e-8, 1e-5]),
)
def test_rodrigues_round_trips_near_zero_and_pi(seed, base, near_pi):
    rng = np.random.default_rng(seed)
    theta = np.pi - near_pi if base == 3.0 else base
    r = _axis(rng) * theta
    rot = camera.rotation_from_axis_angle(r)
    assert camera.is_rotation(rot, tol=1e-14)
    back = camera.axis_angle_from_rotation(rot)
    np.testing.assert_allclose(camera.rotation_from_axis_angle(back), rot, rtol=0, atol=4e-16 * 8)
    if theta < np.pi - 1e-6:
        np.testing.assert_allclose(back, r, rtol=1e-12, atol=1e-14 * max(theta, 1e-300) + 1e-300)


@given(SEEDS)
def test_rodrigues_jacobians_match_finite_differences(seed):
    rng = np.random.default_rng(seed)
    r = _axis(rng) * rng.uniform(0, 3.0)
    rot, jac = camera.rotation_from_axis_angle(r, jacobian=True)
    h = 1e-6
    fd = np.stack(
        [
            (
                camera.rotation_from_axis_angle(r + h * e)
                - camera.rotation_from_axis_angle(r - h * e)
            ).reshape(9)
            / (2 * h)
            for e in np.eye(3)
        ],
        axis=1,
    )
    np.testing.assert_allclose(jac, fd, rtol=0, atol=1e-8)
    # along rotations the matrix -> vector Jacobian inverts the vector -> matrix one
    if np.linalg.norm(r) < 3.0:
        _, jinv = camera.axis_angle_from_rotation(rot, jacobian=True)
        np.testing.assert_allclose(jinv @ jac, np.eye(3), rtol=0, atol=1e-8)


@given(SEEDS)
def test_intrinsics_from_physical_round_trip(seed):
    rng = np.random.default_rng(seed)
    f = rng.uniform(4, 100)
    sensor = (rng.uniform(2, 36), rng.uniform(2, 24))
    res = (int(rng.integers(64, 4000)), int(rng.integers(64, 3000)))
    k = camera.intrinsics_from_physical(f, sensor, res)
    phys = camera.physical_from_intrinsics(k, sensor, res)
    np.testing.assert_allclose(phys.focal_length, (f, f), rtol=1e-12)
    np.testing.assert_allclose(phys.principal_point, (sensor[0] / 2, sensor[1] / 2), rtol=1e-12)
    np.testing.assert_allclose(phys.field_of_view, camera.lens_field_of_view(f, sensor), rtol=1e-12)


def test_vignetting_is_cos4_and_one_at_the_principal_point():
    k = camera.intrinsic_matrix(100.0, cx=2.0, cy=1.0)
    v = camera.vignetting_factor(k, (3, 5))
    assert v[1, 2] == 1.0
    assert v[1, 4] == pytest.approx((1 / np.sqrt(1 + 0.02**2)) ** 4, rel=1e-15)
    img = np.full((3, 5), 200, np.uint8)
    assert camera.apply_vignetting(img, k)[1, 2] == 200


def test_undistortion_maps_invert_the_distortion():
    k = camera.intrinsic_matrix(300.0, cx=31.5, cy=23.5)
    d = [-0.2, 0.05, 0.001, -0.001]
    mx, my = camera.undistortion_maps(k, d, (48, 64))
    ideal = np.column_stack([np.tile(np.arange(64.0), 48), np.repeat(np.arange(48.0), 64)])
    src = camera.distort_points(ideal, d, camera_matrix=k)
    np.testing.assert_allclose(np.column_stack([mx.ravel(), my.ravel()]), src, rtol=0, atol=1e-12)
    img = (np.arange(48 * 64) % 251).astype(np.uint8).reshape(48, 64)
    assert camera.undistort_image(img, k, None).tolist() == img.tolist()
