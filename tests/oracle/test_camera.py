"""Camera facts checked against OpenCV beyond the registry entries: the course's worked
examples, undistortPoints against the true inverse, Rodrigues at its special angles."""

from __future__ import annotations

import cv2  # an oracle: part of the test extra, never skipped
import numpy as np
import pytest

from cvref import camera
from cvref.compat import opencv as cv

SENSOR, RESOLUTION = (8.8, 6.6), (512, 485)
# f [mm] -> (fovx, fovy) in degrees, spec estimation-camera.md section 13
COURSE_FOV = {16.0: (30.75250, 23.30768), 25.0: (19.96366, 15.03914), 55.0: (9.14784, 6.86726)}


@pytest.mark.parametrize("f", sorted(COURSE_FOV))
def test_course_fields_of_view(f):
    fovx, fovy = COURSE_FOV[f]
    assert camera.lens_field_of_view(f, SENSOR) == pytest.approx((fovx, fovy), abs=5e-6)
    k = camera.intrinsics_from_physical(f, SENSOR, RESOLUTION)
    assert camera.field_of_view(k, RESOLUTION) == pytest.approx((fovx, fovy), abs=5e-6)
    # OpenCV's convention puts the centred principal point at (w / 2, h / 2)
    kc = k.copy()
    kc[0, 2], kc[1, 2] = 256.0, 242.5
    got = cv.calibrationMatrixValues(kc, RESOLUTION, *SENSOR)
    assert got == cv2.calibrationMatrixValues(kc, RESOLUTION, *SENSOR)
    assert got[:2] == pytest.approx((fovx, fovy), abs=5e-6)
    assert got[2] == pytest.approx(f, rel=1e-12)
    assert got[3] == pytest.approx((4.4, 3.3), rel=1e-12)
    back = camera.physical_from_intrinsics(k, SENSOR, RESOLUTION)
    assert back.focal_length == pytest.approx((f, f), rel=1e-12)
    assert back.principal_point == pytest.approx((4.4, 3.3), rel=1e-12)


@pytest.mark.parametrize("f", sorted(COURSE_FOV))
@pytest.mark.parametrize("distance", [500.0, 1000.0, 2000.0])
def test_course_object_field_and_pixel_footprint(f, distance):
    width, height = camera.field_of_view_at_distance(f, SENSOR, distance)
    assert (width, height) == pytest.approx((8.8 * distance / f, 6.6 * distance / f))
    # one pixel covers width / 512 on the object, i.e. Z / (f * mx)
    mx, _ = camera.pixels_per_mm(SENSOR, RESOLUTION)
    assert width / 512 == pytest.approx(distance / (f * mx), rel=1e-12)


def _strong_case():
    rng = np.random.default_rng(4)
    k = np.array([[600.0, 0, 320], [0, 600, 240], [0, 0, 1]])
    d = np.array([-0.3, 0.1, 0.002, -0.001, -0.02])
    pts = rng.uniform([0, 0], [639, 479], (300, 2))
    return k, d, pts


def test_undistort_points_default_vs_converged_vs_true_inverse():
    k, d, pts = _strong_case()
    truth = camera.undistort_points(pts, d, camera_matrix=k)  # converged to 1e-12
    redistorted = camera.distort_points(truth, d, camera_matrix=k)
    assert np.abs(redistorted - pts).max() < 1e-8  # pixels
    default = cv2.undistortPoints(pts, k, d, P=k).reshape(-1, 2)
    np.testing.assert_allclose(cv.undistortPoints(pts, k, d, P=k).reshape(-1, 2), default, 0, 1e-9)
    # 5 fixed-point steps leave a visible residual for this lens; a converged criteria does not
    assert np.abs(default - truth).max() > 1e-3
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 200, 1e-12)
    converged = cv2.undistortPoints(pts, k, d, P=k, criteria=crit).reshape(-1, 2)
    np.testing.assert_allclose(converged, truth, 0, 1e-8)
    np.testing.assert_allclose(
        cv.undistortPoints(pts, k, d, P=k, criteria=crit).reshape(-1, 2), converged, 0, 1e-10
    )


def test_undistort_beyond_the_fold_is_reported():
    d = np.array([-0.5, 0.0, 0.0, 0.0])  # radius r (1 - 0.5 r^2) peaks at 0.544
    with pytest.raises(camera.NotConvergedError, match="point"):
        camera.undistort_points([[0.1, 0.0], [0.7, 0.0]], d)
    out = camera.undistort_points([[0.1, 0.0], [0.7, 0.0]], d, on_failure="nan")
    assert np.isnan(out[1]).all()
    assert camera.distort_points(out[:1], d)[0] == pytest.approx([0.1, 0.0], abs=1e-12)


@pytest.mark.parametrize("theta", [0.0, 1e-12, 1e-7, 1e-3, np.pi - 1e-9, np.pi])
def test_rodrigues_special_angles_against_cv2(theta):
    r = np.array([2.0, -1.0, 0.5]) / np.linalg.norm([2.0, -1.0, 0.5]) * theta
    rot = camera.rotation_from_axis_angle(r)
    np.testing.assert_allclose(rot, cv2.Rodrigues(r)[0], 0, 1e-15)
    back = camera.axis_angle_from_rotation(rot)
    np.testing.assert_allclose(camera.rotation_from_axis_angle(back), rot, 0, 1e-15)
    # cv2's own inverse: exact zero below 1e-5 rad, about 2 (pi - theta) accuracy near pi
    cvr = cv2.Rodrigues(rot)[0].ravel()
    err = np.abs(cv2.Rodrigues(cvr)[0] - rot).max()
    assert err <= max(2.5 * min(theta, np.pi - theta), 1e-7) or theta == 0.0
    # the compat reproduces cv2's matrix -> vector bit for bit, Jacobian included
    got, want = cv.Rodrigues(rot), cv2.Rodrigues(rot)
    np.testing.assert_array_equal(got[0], want[0])
    np.testing.assert_array_equal(got[1], want[1])


def test_project_points_every_distortion_length_and_behind_camera():
    k = np.array([[700.0, 0, 320], [0, 650, 240], [0, 0, 1]])
    pts = np.array([[0.1, -0.2, 2.0], [0.3, 0.1, 3.0], [0.0, 0.0, -1.0]])
    for n in (4, 5, 8, 12, 14):
        d = np.linspace(-0.05, 0.05, n)
        got = cv.projectPoints(pts[:2], np.zeros(3), np.zeros(3), k, d)
        want = cv2.projectPoints(pts[:2], np.zeros(3), np.zeros(3), k, d)
        np.testing.assert_allclose(got[0], want[0], 0, 1e-10)
        np.testing.assert_allclose(got[1], want[1], 1e-9, 1e-9)
    with pytest.raises(cvref_degenerate()):
        camera.project_points(pts, k, behind="raise")
    assert np.isnan(camera.project_points(pts, k)[2]).all()


def cvref_degenerate():
    import cvref

    return cvref.DegenerateInputError


def test_distortion_vector_lengths():
    k = np.eye(3)
    with pytest.raises(cv2.error):
        cv2.projectPoints(np.ones((1, 3)), np.zeros(3), np.zeros(3), k, np.zeros(6))
    with pytest.raises(ValueError, match="4, 5, 8, 12 or 14"):
        cv.projectPoints(np.ones((1, 3)), np.zeros(3), np.zeros(3), k, np.zeros(6))
    with pytest.raises(ValueError, match="4, 5, 8, 12 or 14"):
        camera.distortion_coefficients(np.zeros(6))
    assert camera.DISTORTION_ORDER[4] == "k3"


def test_optimal_new_camera_matrix_outer_rectangle_is_the_border_only():
    # strong barrel distortion: the 5 default steps throw interior grid points past the fold
    k = np.array([[6 * 512 / 8.8, 0.0, 256.0], [0.0, 6 * 485 / 6.6, 242.5], [0.0, 0.0, 1.0]])
    d = np.array([-0.3, -0.3, 0.0, 0.0])
    w, h = 512, 485
    gx, gy = np.meshgrid(np.arange(9) * (w - 1) / 8, np.arange(9) * (h - 1) / 8)
    grid = cv2.undistortPoints(np.stack([gx, gy], -1).reshape(-1, 1, 2), k, d).reshape(9, 9, 2)
    rim = np.ones((9, 9), bool)
    rim[1:-1, 1:-1] = False
    new_k, _ = cv2.getOptimalNewCameraMatrix(k, d, (w, h), 1.0)
    # alpha = 1 maps the outer rectangle onto the whole image, so it can be read back
    lo = -new_k[[0, 1], 2] / new_k[[0, 1], [0, 1]]
    hi = lo + np.array([w - 1, h - 1]) / new_k[[0, 1], [0, 1]]
    np.testing.assert_allclose(lo, grid[rim].min(0), 0, 1e-12)
    np.testing.assert_allclose(hi, grid[rim].max(0), 0, 1e-12)
    assert (grid[~rim].min(0) < lo - 0.1).any() or (grid[~rim].max(0) > hi + 0.1).any()
    for centred in (False, True):
        got = cv.getOptimalNewCameraMatrix(k, d, (w, h), 1.0, None, centred)
        want = cv2.getOptimalNewCameraMatrix(k, d, (w, h), 1.0, None, centred)
        np.testing.assert_array_equal(got[0], want[0])
        assert got[1] == tuple(want[1])


def test_undistort_points_with_a_tilt_is_bit_exact():
    rng = np.random.default_rng(3)
    k = np.array([[500.0, 0.0, 300.0], [0.0, 520.0, 200.0], [0.0, 0.0, 1.0]])
    pts = rng.uniform(0, 600, (200, 1, 2))
    for tau in rng.uniform(-0.15, 0.15, (10, 2)):
        d = np.zeros(14)
        d[:2], d[12:] = (-0.2, 0.05), tau
        np.testing.assert_array_equal(cv.undistortPoints(pts, k, d), cv2.undistortPoints(pts, k, d))
