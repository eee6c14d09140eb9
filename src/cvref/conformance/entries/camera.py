"""Pinhole-camera functions (`cvref.compat.opencv` and `cvref.camera`) against OpenCV 5.1.

Inputs are built from a seed with NumPy: random poses, points in front of the camera
(normalised coordinates within about +-0.7), camera matrices of 40..640 pixel images and
distortion vectors of every legal length (4, 5, 8, 12, 14) with moderate coefficients.
"""

from __future__ import annotations

from functools import partial
from typing import Any

import numpy as np
from hypothesis import strategies as st

from cvref import camera as core
from cvref.conformance._registry import Case, Entry, register
from cvref.conformance._tiers import Close, Exact
from cvref.conformance.entries._common import opencv_entry

_LENGTHS = (0, 4, 5, 8, 12, 14)
_SEEDS = st.integers(0, 2**32 - 1)


def _dist(rng: np.random.Generator, n: int) -> np.ndarray | None:
    if n == 0:
        return None
    d = np.zeros(n)
    d[:2] = rng.uniform(-0.3, 0.3, 2)
    d[2:4] = rng.uniform(-0.01, 0.01, 2)
    if n >= 5:
        d[4] = rng.uniform(-0.1, 0.1)
    if n >= 8:
        d[5:8] = rng.uniform(-0.1, 0.1, 3)
    if n >= 12:
        d[8:12] = rng.uniform(-0.01, 0.01, 4)
    if n >= 14:
        d[12:14] = rng.uniform(-0.05, 0.05, 2)
    return d


def _camera(rng: np.random.Generator) -> tuple[np.ndarray, tuple[int, int]]:
    w, h = (int(v) for v in rng.integers(40, 641, 2))
    f = rng.uniform(0.7, 1.6) * max(w, h)
    k = np.array(
        [
            [f, rng.choice([0.0, rng.uniform(-2, 2)]), w / 2 + rng.uniform(-0.05, 0.05) * w],
            [0.0, f * rng.uniform(0.9, 1.1), h / 2 + rng.uniform(-0.05, 0.05) * h],
            [0.0, 0.0, 1.0],
        ]
    )
    return k, (w, h)


def _axis(rng: np.random.Generator) -> np.ndarray:
    k = rng.normal(size=3)
    return k / np.linalg.norm(k)


# ---------------------------------------------------------------------------------------
# Rodrigues


def _rodrigues_case(kind: str, seed: int) -> Case:
    rng = np.random.default_rng(seed)
    if kind == "vector":
        theta = 10 ** rng.uniform(-4, 1)
        return Case((_axis(rng) * theta,), label=f"vector {theta:.3g} rad")
    if kind == "matrix":
        theta = rng.uniform(0.05, np.pi - 0.05)
    elif kind == "small":
        theta = 10 ** rng.uniform(-4, -1.3)
    else:  # near pi
        theta = np.pi - 10 ** rng.uniform(-7, -3)
    rot = core.rotation_from_axis_angle(_axis(rng) * theta)
    if kind == "matrix" and rng.uniform() < 0.3:
        rot = rot * rng.uniform(0.5, 2.0)  # cv2 re-orthogonalises scaled rotations
    return Case((rot,), label=f"matrix {theta:.6g} rad")


def _rodrigues(*kinds: str) -> Any:
    return lambda: st.one_of(*(_SEEDS.map(partial(_rodrigues_case, k)) for k in kinds))


_RODRIGUES_EXAMPLES = (
    Case((np.zeros(3),), label="zero vector"),
    Case((np.array([[0.0], [0.0], [np.pi]]),), label="pi about z"),
    Case((np.diag([1.0, -1.0, -1.0]),), label="pi about x"),
    Case((np.eye(3) * 2.0,), label="scaled identity"),
    Case((np.eye(3) * 200.0,), label="entries beyond 100"),
    Case((np.array([0.1, -0.2, 0.3], np.float32),), label="float32"),
)

# ---------------------------------------------------------------------------------------
# projectPoints, undistortPoints


@st.composite
def _project_cases(draw: st.DrawFn) -> Case:
    rng = np.random.default_rng(draw(_SEEDS))
    n_dist = int(rng.choice(_LENGTHS))
    k, _ = _camera(rng)
    n = int(rng.integers(1, 31))
    depth = rng.uniform(2.0, 8.0, n)
    xy = rng.uniform(-0.7, 0.7, (n, 2)) * depth[:, None]
    cam = np.column_stack([xy, depth])
    rv = _axis(rng) * rng.uniform(0, 1.0)
    rot = core.rotation_from_axis_angle(rv)
    t = rng.normal(size=3)
    world = (cam - t) @ rot  # R^T (X_c - t): projects back to the same camera points
    r_arg: Any = rot if rng.uniform() < 0.2 else rv
    if rng.uniform() < 0.3:
        world = world.reshape(n, 1, 3)
    kwargs = {"aspectRatio": float(rng.uniform(0.8, 1.2))} if rng.uniform() < 0.2 else {}
    return Case((world, r_arg, t, k, _dist(rng, n_dist)), kwargs, label=f"{n_dist} coefficients")


@st.composite
def _undistort_cases(draw: st.DrawFn, converge: bool) -> Case:
    rng = np.random.default_rng(draw(_SEEDS))
    n_dist = int(rng.choice(_LENGTHS[1:]))
    k, (w, h) = _camera(rng)
    n = int(rng.integers(1, 41))
    pts = rng.uniform(0, 1, (n, 2)) * [w - 1, h - 1]
    kwargs: dict[str, Any] = {}
    if rng.uniform() < 0.3:
        kwargs["R"] = core.rotation_from_axis_angle(_axis(rng) * rng.uniform(0, 0.1))
    if rng.uniform() < 0.5:
        kwargs["P"] = k if rng.uniform() < 0.5 else np.hstack([k, np.ones((3, 1))])
    if converge:
        # COUNT | EPS: with EPS alone OpenCV loops until epsilon is reached, maybe forever
        kwargs["criteria"] = (3, int(rng.integers(5, 60)), float(10 ** rng.uniform(-10, -2)))
    if rng.uniform() < 0.3:
        pts = pts.reshape(n, 1, 2)
    return Case((pts, k, _dist(rng, n_dist)), kwargs, label=f"{n_dist} coefficients")


# ---------------------------------------------------------------------------------------
# maps, images, new camera matrix, calibration values


@st.composite
def _map_cases(draw: st.DrawFn) -> Case:
    rng = np.random.default_rng(draw(_SEEDS))
    k, (w, h) = _camera(rng)
    w, h = max(2, w // 8), max(2, h // 8)  # small maps keep CI fast
    k = k * [[1 / 8], [1 / 8], [1.0]]
    d = _dist(rng, int(rng.choice(_LENGTHS)))
    r = None
    if rng.uniform() < 0.3:
        r = core.rotation_from_axis_angle(_axis(rng) * rng.uniform(0, 0.1))
    new = None if rng.uniform() < 0.4 else k * [[rng.uniform(0.8, 1.2)], [1.0], [1.0]]
    m1type = int(rng.choice([5, 37, 35, -1]))
    return Case((k, d, r, new, (w, h), m1type), label=f"m1type {m1type}")


@st.composite
def _image_cases(draw: st.DrawFn) -> Case:
    rng = np.random.default_rng(draw(_SEEDS))
    k, (w, h) = _camera(rng)
    w, h = max(2, w // 8), max(2, h // 8)
    k = k * [[1 / 8], [1 / 8], [1.0]]
    dtype = rng.choice(["uint8", "uint16", "float32"])
    c = int(rng.choice([1, 3, 4]))
    shape = (h, w) if c == 1 else (h, w, c)
    if dtype == "float32":
        img = rng.uniform(0, 1, shape).astype(np.float32)
    else:
        img = rng.integers(0, np.iinfo(dtype).max, shape, endpoint=True).astype(dtype)
    new = None if rng.uniform() < 0.5 else k * [[rng.uniform(0.8, 1.2)], [1.0], [1.0]]
    return Case((img, k, _dist(rng, int(rng.choice(_LENGTHS)))), {"newCameraMatrix": new})


@st.composite
def _optimal_cases(draw: st.DrawFn) -> Case:
    rng = np.random.default_rng(draw(_SEEDS))
    k, size = _camera(rng)
    # The full coefficient range: with strong barrel distortion (k1, k2 near -0.3) the
    # 5-step undistortion throws grid points past the fold; OpenCV's outer rectangle
    # ignores the interior ones (measured: 0 of 25,000 differ, coefficients up to 50x).
    d = _dist(rng, int(rng.choice(_LENGTHS)))
    alpha = float(rng.choice([0.0, 1.0, rng.uniform(-0.2, 1.5)]))
    new = None if rng.uniform() < 0.6 else tuple(int(v) for v in rng.integers(40, 641, 2))
    return Case((k, d, size, alpha, new, bool(rng.uniform() < 0.5)), label=f"alpha {alpha:.3g}")


@st.composite
def _calibration_cases(draw: st.DrawFn) -> Case:
    rng = np.random.default_rng(draw(_SEEDS))
    k, size = _camera(rng)
    aw, ah = rng.uniform(1, 36), rng.uniform(1, 24)
    pick = rng.uniform()
    if pick < 0.15:
        aw = 0.0
    elif pick < 0.3:
        ah = 0.0
    return Case((k, size, aw, ah))


def _course_k(f: float) -> np.ndarray:
    return np.array([[f * 512 / 8.8, 0, 256], [0, f * 485 / 6.6, 242.5], [0, 0, 1]])


# ---------------------------------------------------------------------------------------
# core functions under OpenCV's conventions


def _core_project(world: Any, rvec: Any, tvec: Any, k: Any, d: Any) -> np.ndarray:
    """`cvref.camera` projection + distortion, laid out as cv2.projectPoints' points."""
    w = np.asarray(world).reshape(-1, 3)
    r = np.asarray(rvec, np.float64)
    rot = r if r.shape == (3, 3) else core.rotation_from_axis_angle(r)
    cam = core.to_camera_frame(w, rot, tvec)
    xn = cam[:, :2] / cam[:, 2:]
    kk = np.asarray(k, np.float64).copy()
    kk[0, 1] = 0.0  # OpenCV ignores the skew
    pts = core.distort_points(xn, d)
    pix = pts * [kk[0, 0], kk[1, 1]] + [kk[0, 2], kk[1, 2]]
    return pix.reshape(-1, 1, 2)


def _cv_project_points(world: Any, rvec: Any, tvec: Any, k: Any, d: Any) -> np.ndarray:
    import cv2

    return cv2.projectPoints(world, rvec, tvec, k, d)[0]


register(
    opencv_entry(
        "Rodrigues",
        _rodrigues("vector", "matrix"),
        tier=Close(rtol=1e-10, atol=1e-10),
        reason="vectors with angles 1e-4..10 rad and (scaled) rotation matrices 0.05..pi-0.05: "
        "matrix -> vector is bit-exact (cv::SVD's untouched-columns orthogonalisation, plain "
        "sums, the Jacobian's chain of products in OpenCV's order); vector -> matrix takes "
        "its Jacobian by complex step, exact to rounding, where OpenCV differentiates "
        "analytically: measured max |d| 2e-12",
        examples=_RODRIGUES_EXAMPLES,
    ),
    opencv_entry(
        "Rodrigues",
        _rodrigues("small"),
        variant="opencv-small-angle",
        tier=Exact(),
        reason="matrix -> vector below 0.05 rad, Jacobian included: its diagonal columns are "
        "a cancellation whose rounding grows as eps / theta^2, so they match only with "
        "OpenCV's exact operation order, which the compat follows (probed: the chain rule "
        "through (t, 1 / (2 s), theta) with s from |vee(R - R^T)| / 2, products summed left "
        "to right without FMA); 0 of 3000 probes differed",
        compat=None,
    ),
    opencv_entry(
        "Rodrigues",
        _rodrigues("pi"),
        variant="opencv-near-pi",
        tier=Exact(),
        reason="matrix -> vector within 1e-3 of pi, Jacobian included: acos near -1 and the "
        "diagonal's square roots amplify the last bit of the re-orthogonalised matrix, so "
        "this needs cv::SVD's result bit for bit; for columns orthogonal to 2e-15 that is "
        "the columns times 1 / |column| (probed on cv2.SVDecomp), which the compat uses "
        "(LAPACK's U V^T had left 2.7e-9 here, the spec's replica 2.4e-8)",
        compat=None,
    ),
    opencv_entry(
        "projectPoints",
        _project_cases,
        tier=Close(rtol=1e-10, atol=1e-10),
        reason="same model in float64 (every distortion length, matrix or vector rvec, "
        "aspectRatio); the Jacobian is taken by complex step, OpenCV's analytically, so "
        "entries agree to about 1e-12 relative; points measured within 3e-13 px",
    ),
    Entry(
        "project_points",
        "opencv",
        _core_project,
        _cv_project_points,
        lambda: _project_cases().map(lambda c: Case(c.args, label=c.label)),
        variant="opencv-core",
        tier=Close(rtol=1e-10, atol=1e-10),
        reason="the core's to_camera_frame + distort_points with K's skew set to 0 (OpenCV "
        "ignores it) against cv2.projectPoints' points: float64 rounding only",
    ),
    opencv_entry(
        "undistortPoints",
        lambda: _undistort_cases(False),
        tier=Exact(),
        reason="OpenCV's 5-step fixed-point iteration with its operation order: reciprocal "
        "focal lengths, the inverse tilt as R^T P^-1 multiplied left to right, P R with "
        "plain sums (NumPy's matmul rounds otherwise in the last bit)",
    ),
    opencv_entry(
        "undistortPoints",
        lambda: _undistort_cases(True),
        variant="opencv-criteria",
        tier=Exact(),
        reason="criteria with TERM_CRITERIA_EPS: the stop and the step-halving decisions "
        "compare a pixel re-projection error, so they need the last bits of every step; "
        "with OpenCV's evaluation order (see undistortPoints/opencv) they agree",
        compat=None,
    ),
    opencv_entry(
        "undistortImagePoints",
        lambda: _undistort_cases(False).map(lambda c: Case(c.args[:3], label=c.label)),
        tier=Exact(),
        reason="undistortPoints with P = K (see undistortPoints/opencv)",
    ),
    opencv_entry(
        "initUndistortRectifyMap",
        _map_cases,
        tier=Close(rtol=0, atol=1e-14),
        reason="integer (CV_16SC2) maps and every float32 map value away from 0 are "
        "identical (the last step is OpenCV's fused multiply-add); float32 values within "
        "1e-14 of 0 (a pixel mapped onto the origin) differ in the last bits of the "
        "inverse (K' R)^-1, whose evaluation order is not reproduced. Measured: 0.012% of "
        "values, max |d| 6e-15, all without distortion and with a new camera matrix",
    ),
    opencv_entry(
        "undistort",
        _image_cases,
    ),
    opencv_entry(
        "getOptimalNewCameraMatrix",
        _optimal_cases,
        examples=(
            *(
                Case(
                    (_course_k(6.0), np.array([-0.3, -0.3, 0.0, 0.0]), (512, 485), 1.0, None, c),
                    label=f"interior points past the fold, centred {c}",
                )
                for c in (False, True)
            ),
            Case(
                (_course_k(6.0), np.array([-0.1, 0.0, 0.0, 0.0]), (1, 1), 0.5, None, False),
                label="1x1 image: NaN matrix",
            ),
            Case(
                (
                    np.array([[538.8, -1.3, 314.7], [0.0, 540.5, 171.7], [0.0, 0.0, 1.0]]),
                    np.array([-4.64, -2.94, -0.06, 0.15, 0.57]),
                    (607, 318),
                    0.11,
                    (215, 338),
                    True,
                ),
                label="ROI beyond int32",
            ),
        ),
    ),
    opencv_entry(
        "calibrationMatrixValues",
        _calibration_cases,
        examples=tuple(
            Case((_course_k(f), (512, 485), 8.8, 6.6), label=f"course {f:g} mm")
            for f in (16.0, 25.0, 55.0)
        ),
    ),
)
