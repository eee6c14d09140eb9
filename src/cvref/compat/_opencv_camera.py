"""OpenCV 5.1 pinhole-camera functions: ``Rodrigues``, ``projectPoints``, ``undistortPoints``,
``initUndistortRectifyMap``, ``undistort``, ``getOptimalNewCameraMatrix``,
``calibrationMatrixValues``.

Written from the behavioural spec ``spec/estimation-camera.md`` (sections 8-13) and
measurements of the installed wheel. What OpenCV does that the core
(:mod:`cvref.camera`) does not:

- only fx = K[0, 0], fy = K[1, 1], cx = K[0, 2], cy = K[1, 2] of a camera matrix are
  used by the distortion model (skew and the third row are ignored);
  ``initUndistortRectifyMap`` uses the full new camera matrix;
- ``Rodrigues`` re-orthogonalises any 3x3 input (``U V^T`` of its SVD), returns exactly 0
  below about 1e-5 rad and zeros for entries outside [-100, 100]; its Jacobians are
  (3, 9) and (9, 3), the latter the derivative of the trace formula;
- ``undistortPoints`` runs exactly 5 fixed-point iterations unless a criteria with
  ``TERM_CRITERIA_EPS`` is given, in which case a step that increases the pixel
  re-projection error is rejected and the step length halved;
- ``initUndistortRectifyMap`` without a new camera matrix moves the principal point to
  ((w - 1) / 2, (h - 1) / 2); ``CV_16SC2`` maps hold 1/32-pixel fixed point.

Points are computed in float64 from the given values and returned in the input's
depth. Errors OpenCV raises as ``cv2.error`` raise ``ShapeError`` / ``ValueError``
here.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import ShapeError
from cvref._core.fma import fma64
from cvref._core.validate import check_array, check_image, check_real
from cvref.camera._distortion import apply_distortion

__all__ = [
    "TERM_CRITERIA_COUNT",
    "TERM_CRITERIA_EPS",
    "TERM_CRITERIA_MAX_ITER",
    "Rodrigues",
    "calibrationMatrixValues",
    "getOptimalNewCameraMatrix",
    "initUndistortRectifyMap",
    "projectPoints",
    "undistort",
    "undistortImagePoints",
    "undistortPoints",
]

TERM_CRITERIA_COUNT = TERM_CRITERIA_MAX_ITER = 1
TERM_CRITERIA_EPS = 2
_CV_16SC2, _CV_32FC1, _CV_32FC2 = 35, 5, 37
_DBL_EPSILON = float(np.finfo(np.float64).eps)
_FLT_EPSILON = float(np.finfo(np.float32).eps)
_FLT_MAX = float(np.finfo(np.float32).max)
_INT_MIN, _INT_MAX = -(2**31), 2**31 - 1
_DEPTHS = (np.dtype(np.float32), np.dtype(np.float64))
_H = 1e-30  # complex-step size
_PAIRS = ((0, 1), (0, 2), (1, 2))
#: OpenCV iterates forever with an EPS-only criteria whose epsilon is never reached.
_EPS_ONLY_LIMIT = 1000


# ---------------------------------------------------------------------------------------
# helpers


def _float_array(value: ArrayLike, name: str) -> NDArray:
    arr = check_array(value, name)
    if arr.dtype not in _DEPTHS:
        raise TypeError(f"{name} must be float32 or float64 (CV_32F / CV_64F), got {arr.dtype}")
    return arr


def _camera(matrix: ArrayLike, name: str = "cameraMatrix") -> NDArray[np.float64]:
    k = check_array(matrix, name, ndim=2)
    if k.shape != (3, 3):
        raise ShapeError(f"{name} must be 3x3, got shape {k.shape}")
    return k.astype(np.float64)


def _dist(coeffs: ArrayLike | None) -> tuple[NDArray[np.float64], int]:
    """The 14 coefficients and the count given (0 for None / empty)."""
    out = np.zeros(14)
    if coeffs is None:
        return out, 0
    arr = np.asarray(coeffs)
    if arr.size == 0:
        return out, 0
    arr = check_array(arr, "distCoeffs")
    if arr.size not in (4, 5, 8, 12, 14) or (arr.ndim == 2 and 1 not in arr.shape):
        raise ShapeError(
            "distCoeffs must hold 4, 5, 8, 12 or 14 numbers "
            f"(k1, k2, p1, p2[, k3[, k4, k5, k6[, s1..s4[, tau_x, tau_y]]]]), got shape {arr.shape}"
        )
    out[: arr.size] = arr.astype(np.float64).reshape(-1)
    return out, arr.size


def _points(value: ArrayLike, name: str, dim: int) -> tuple[NDArray[np.float64], np.dtype]:
    """(N, dim) points from (N, dim), (N, 1, dim), (1, N, dim) or (dim, N) arrays."""
    arr = _float_array(value, name)
    if arr.ndim == 3 and 1 in arr.shape[:2] and arr.shape[2] == dim:
        pts = arr.reshape(-1, dim)
    elif arr.ndim == 2 and arr.shape[1] == dim:
        pts = arr
    elif arr.ndim == 2 and arr.shape[0] == dim:
        pts = arr.T
    elif arr.ndim == 1 and arr.size == dim:
        pts = arr.reshape(1, dim)
    else:
        raise ShapeError(f"{name} must be (N, {dim}), (N, 1, {dim}) or ({dim}, N), got {arr.shape}")
    return pts.astype(np.float64), arr.dtype


# ---------------------------------------------------------------------------------------
# Rodrigues


def _ratios(theta2: Any) -> tuple[Any, Any]:
    """sin(t) / t and (1 - cos t) / t^2 as analytic functions of t^2 (real or complex)."""
    if abs(theta2) < 0.25:
        a = b = 0.0
        term_a, term_b = 1.0, 0.5
        for k in range(12):
            a += term_a
            b += term_b
            term_a *= -theta2 / ((2 * k + 2) * (2 * k + 3))
            term_b *= -theta2 / ((2 * k + 3) * (2 * k + 4))
        return a, b
    t = np.sqrt(theta2)
    return np.sin(t) / t, (1 - np.cos(t)) / theta2


def _rotation(r: NDArray) -> NDArray:
    """Rodrigues' formula ``I + A [r]x + B [r]x^2``, real or complex r."""
    a, b = _ratios(r[0] * r[0] + r[1] * r[1] + r[2] * r[2])
    zero = r[0] * 0
    rx = np.array([[zero, -r[2], r[1]], [r[2], zero, -r[0]], [-r[1], r[0], zero]])
    return np.eye(3) + a * rx + b * (rx @ rx)


def _vec_to_mat(r: NDArray[np.float64]) -> tuple[NDArray, NDArray]:
    theta = math.sqrt(float(r @ r))
    jac = np.empty((3, 9))
    if theta < _DBL_EPSILON:
        rot = np.eye(3)
        for m in range(3):
            e = np.zeros(3)
            e[m] = 1.0
            jac[m] = np.array([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]]).reshape(9)
        return rot, jac
    rot = _rotation(r)
    for m in range(3):
        rc = r.astype(np.complex128)
        rc[m] += 1j * _H
        jac[m] = (_rotation(rc).imag / _H).reshape(9)
    return rot, jac


def _plain_matmul(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """``a @ b`` summed left to right from 0 without fused multiply-adds (a C triple loop)."""
    out = np.zeros((a.shape[0], b.shape[1]))
    for k in range(a.shape[1]):
        out = out + a[:, k : k + 1] * b[k : k + 1, :]
    return out


def _orthogonalise(m: NDArray[np.float64]) -> NDArray[np.float64]:
    """``U V^T`` of `m` as cv::SVD gives it for (near-)orthogonal columns.

    Probed on cv2.SVDecomp: when every pair of columns is orthogonal to within about
    2.2e-15 relative (``|a.b| / (|a| |b|)``), its Jacobi SVD rotates nothing: V is a
    permutation, the singular values are ``sqrt(m[0]**2 + m[1]**2 + m[2]**2)`` and U is
    the columns times their reciprocal, so ``U V^T = m * (1 / w)`` bit for bit (23,000 of
    23,000 rotations and scaled rotations). Anything less orthogonal goes to LAPACK.
    """
    n2 = m[0] * m[0] + m[1] * m[1] + m[2] * m[2]
    if np.all(n2 > 0):
        cos = [abs(float(m[:, i] @ m[:, j])) / math.sqrt(n2[i] * n2[j]) for i, j in _PAIRS]
        if max(cos) < 2e-15:
            return m * (1.0 / np.sqrt(n2))
    u, _, vt = np.linalg.svd(m)
    return u @ vt


def _mat_to_vec(m: NDArray[np.float64]) -> tuple[NDArray, NDArray]:
    jac = np.zeros((9, 3))
    if not np.all(np.isfinite(m)) or np.any(np.abs(m) > 100):
        return np.zeros(3), jac
    rot = _orthogonalise(m)
    t = np.array([rot[2, 1] - rot[1, 2], rot[0, 2] - rot[2, 0], rot[1, 0] - rot[0, 1]])
    s = math.sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]) * 0.5
    c = min(max((rot[0, 0] + rot[1, 1] + rot[2, 2] - 1.0) * 0.5, -1.0), 1.0)
    theta = math.acos(c)
    if s < 1e-5:
        if c > 0:
            for k, (i, j) in enumerate(((2, 1), (0, 2), (1, 0))):
                jac[3 * i + j, k] = 0.5
                jac[3 * j + i, k] = -0.5
            return np.zeros(3), jac
        ax = np.sqrt(np.maximum((np.diag(rot) + 1.0) * 0.5, 0.0))
        x, y, z = (float(v) for v in ax)
        if rot[0, 1] < 0:
            y = -y
        if rot[0, 2] < 0:
            z = -z
        if abs(x) < abs(y) and abs(x) < abs(z) and (rot[1, 2] > 0) != (y * z > 0):
            z = -z
        v = np.array([x, y, z])
        return v * (theta / math.sqrt(x * x + y * y + z * z)), jac
    vth = 1.0 / (2.0 * s)
    r = t * (vth * theta)
    om = t * vth
    # The chain rule through var = (t, vth, theta), var2 = (om, theta), in this order of
    # products with plain sums: the rounding of cv2's Jacobian bit for bit (probed, 300 of
    # 300 matrices from 1e-4 rad to 3 rad). sin(theta) is s, taken from the vee.
    dtheta_dtr = -1.0 / s
    d1 = 0.5 * (-vth * c / s) * dtheta_dtr
    d2 = 0.5 * dtheta_dtr
    dvar_dr = np.zeros((5, 9))
    for k, (i, j) in enumerate(((2, 1), (0, 2), (1, 0))):
        dvar_dr[k, 3 * i + j] = 1.0
        dvar_dr[k, 3 * j + i] = -1.0
    dvar_dr[3, ::4] = d1
    dvar_dr[4, ::4] = d2
    dvar2_dvar = np.zeros((4, 5))
    dvar2_dvar[:3, :3] = np.eye(3) * vth
    dvar2_dvar[:3, 3] = t
    dvar2_dvar[3, 4] = 1.0
    domega_dvar2 = np.zeros((3, 4))
    domega_dvar2[:, :3] = np.eye(3) * theta
    domega_dvar2[:, 3] = om
    jac = _plain_matmul(_plain_matmul(domega_dvar2, dvar2_dvar), dvar_dr).T
    return r, jac


def Rodrigues(
    src: ArrayLike, dst: NDArray | None = None, jacobian: NDArray | None = None
) -> tuple[NDArray, NDArray]:
    """``cv2.Rodrigues``: axis-angle vector <-> rotation matrix, with the Jacobian.

    Parameters
    ----------
    src : (3, 1), (1, 3), (3,) or (3, 3) ndarray of float32 or float64
        A rotation vector or a 3x3 matrix.
    dst, jacobian : ignored
        OpenCV's output buffers.

    Returns
    -------
    dst : (3, 3) or (3, 1) ndarray, dtype of `src`
    jacobian : (3, 9) or (9, 3) ndarray, dtype of `src`
        Vector -> matrix: row m = ``d vec(R) / d r_m`` (R row-major). Matrix -> vector:
        row k = ``d r / d R_k`` of the trace formula ``r = vee(R - R^T) theta / (2 sin)``.

    Notes
    -----
    Vector -> matrix is `cvref.camera.rotation_from_axis_angle` (``R = I`` and the
    generator pattern below DBL_EPSILON); the Jacobian is taken by complex step, exact to
    rounding. Matrix -> vector: non-finite entries or entries outside [-100, 100] give
    zeros; the matrix is replaced by ``U V^T`` (its SVD), then ``theta = acos((trace -
    1) / 2)``, ``r = vee(R - R^T) theta / (2 s)`` with ``s = |vee| / 2``; below s = 1e-5
    a positive cosine gives exactly 0 and a negative one (theta near pi) the axis
    ``sqrt((diag R + 1) / 2)`` with the signs of R[0, 1], R[0, 2] (and one more fix
    when x is the smallest component), scaled to theta, and a zero Jacobian.

    Matrix -> vector is bit-exact with cv2, near 0 and near pi included, where acos
    and the square roots amplify the last bit of the orthogonalised matrix. Three
    probed facts make it so: cv::SVD rotates nothing when the columns are orthogonal
    to about 2e-15, so ``U V^T`` is the columns times ``1 / |column|`` (LAPACK's
    differs in the last bits and left 2.7e-9 near pi); sums are plain left-to-right
    sums (no BLAS dot, whose FMA changed 7% of vectors); and the Jacobian is the
    chain rule through ``(t, 1 / (2 s), theta)`` multiplied out in OpenCV's order, with
    sin(theta) taken as s from the vee, not from the trace as the spec has it. Below
    0.05 rad the Jacobian's diagonal columns are a cancellation with rounding of
    eps / theta^2 (1e-4 at 1e-5 rad), so only that order reproduces them.
    """
    arr = _float_array(src, "src")
    depth = arr.dtype
    a = arr.astype(np.float64)
    if a.size == 3 and (a.ndim == 1 or 1 in a.shape):
        r = a.reshape(3)
        if not np.all(np.isfinite(r)):
            raise ValueError(f"src must be finite, got {r.tolist()}")
        rot, jac = _vec_to_mat(r)
        return rot.astype(depth), jac.astype(depth)
    if a.shape == (3, 3):
        vec, jac = _mat_to_vec(a)
        return vec.reshape(3, 1).astype(depth), jac.astype(depth)
    raise ShapeError(f"src must be a 3-vector (3x1 or 1x3) or a 3x3 matrix, got shape {a.shape}")


# ---------------------------------------------------------------------------------------
# projectPoints


def _project(
    pts: NDArray, rot: NDArray, t: NDArray, f: tuple[Any, Any], c: tuple[Any, Any], d: NDArray
) -> tuple[NDArray, NDArray]:
    xc = pts @ rot.T + t
    z = xc[:, 2]
    nz = np.real(z) != 0
    safe = np.where(nz, z, 1)
    x = np.where(nz, xc[:, 0] / safe, xc[:, 0])
    y = np.where(nz, xc[:, 1] / safe, xc[:, 1])
    xd, yd = apply_distortion(x, y, d)
    return f[0] * xd + c[0], f[1] * yd + c[1]


def projectPoints(
    objectPoints: ArrayLike,
    rvec: ArrayLike,
    tvec: ArrayLike,
    cameraMatrix: ArrayLike,
    distCoeffs: ArrayLike | None,
    imagePoints: NDArray | None = None,
    jacobian: NDArray | None = None,
    aspectRatio: float = 0,
) -> tuple[NDArray, NDArray[np.float64]]:
    """``cv2.projectPoints``: image points of 3-D points and their Jacobian.

    Parameters
    ----------
    objectPoints : (N, 3), (N, 1, 3), (1, N, 3) or (3, N) ndarray of float32 or float64
        World points.
    rvec : (3,) array_like or (3, 3) rotation matrix
        World-to-camera rotation.
    tvec : (3,) array_like
        Translation.
    cameraMatrix : (3, 3) array_like
        Only fx, fy, cx, cy are used.
    distCoeffs : array_like of 4, 5, 8, 12 or 14 numbers, or None
        OpenCV's order (None: 5 zeros).
    imagePoints, jacobian : ignored
        OpenCV's output buffers.
    aspectRatio : float, optional
        When ``|aspectRatio| > FLT_EPSILON``, fx is replaced by ``fy * aspectRatio``.

    Returns
    -------
    imagePoints : (N, 1, 2) ndarray, dtype of `objectPoints`
    jacobian : (2N, 10 + n_dist) ndarray of float64
        Columns: rvec (3), tvec (3), fx, fy, cx, cy, the distortion coefficients (5 when
        none are given); rows (u_0, v_0, u_1, ...).

    Notes
    -----
    ``X_c = R X + t``, divided by Z_c unless Z_c = 0, distorted as in
    `cvref.camera.distort_points`, then ``u = fx x''' + cx``, ``v = fy y''' + cy``. The
    Jacobian is taken by complex step (analytic, exact to rounding). A matrix `rvec` is
    used as given for the points; its Jacobian columns refer to ``Rodrigues(rvec)``.
    """
    pts, depth = _points(objectPoints, "objectPoints", 3)
    r_arr = check_array(rvec, "rvec").astype(np.float64)
    if r_arr.shape == (3, 3):
        rot = r_arr
        rv = Rodrigues(r_arr)[0].reshape(3)
    elif r_arr.size == 3:
        rv = r_arr.reshape(3)
        rot = _rotation(rv)
    else:
        raise ShapeError(f"rvec must be a 3-vector or a 3x3 matrix, got shape {r_arr.shape}")
    t_arr = check_array(tvec, "tvec").astype(np.float64)
    if t_arr.size != 3:
        raise ShapeError(f"tvec must be a 3-vector, got shape {t_arr.shape}")
    t = t_arr.reshape(3)
    k = _camera(cameraMatrix)
    d, n = _dist(distCoeffs)
    n_cols = n if n else 5
    aspect = check_real(aspectRatio, "aspectRatio")
    use_aspect = abs(aspect) > _FLT_EPSILON
    params = np.concatenate([rv, t, [k[0, 0], k[1, 1], k[0, 2], k[1, 2]], d[:n_cols]])

    def run(p: NDArray, rotation: NDArray | None = None) -> tuple[NDArray, NDArray]:
        rr = _rotation(p[0:3]) if rotation is None else rotation
        dd = np.zeros(14, dtype=p.dtype)
        dd[:n_cols] = p[10:]
        fx = p[7] * aspect if use_aspect else p[6]
        return _project(pts, rr, p[3:6], (fx, p[7]), (p[8], p[9]), dd)

    u, v = run(params, rot)
    jac = np.empty((2 * pts.shape[0], 10 + n_cols))
    for col in range(10 + n_cols):
        pc = params.astype(np.complex128)
        pc[col] += 1j * _H
        du, dv = run(pc)
        jac[0::2, col] = np.imag(du) / _H
        jac[1::2, col] = np.imag(dv) / _H
    out = np.stack([u, v], axis=-1).reshape(-1, 1, 2).astype(depth)
    return out, jac


# ---------------------------------------------------------------------------------------
# undistortPoints


def _criteria(criteria: Any) -> tuple[int, int, float]:
    if criteria is None:
        return TERM_CRITERIA_COUNT, 5, 0.01
    try:
        kind, count, eps = criteria
    except (TypeError, ValueError):
        raise ValueError(f"criteria must be (type, maxCount, epsilon), got {criteria!r}") from None
    return int(kind), int(count), float(eps)


def _undistort_normalised(
    u: NDArray, v: NDArray, k: NDArray, d: NDArray, n: int, criteria: Any
) -> tuple[NDArray, NDArray]:
    """OpenCV's fixed-point undistortion, vectorised over the points."""
    fx, fy, cx, cy = k[0, 0], k[1, 1], k[0, 2], k[1, 2]
    x = (u - cx) * (1.0 / fx)
    y = (v - cy) * (1.0 / fy)
    if n == 0:
        return x, y
    kind, count, eps = _criteria(criteria)
    use_count = bool(kind & TERM_CRITERIA_COUNT)
    use_eps = bool(kind & TERM_CRITERIA_EPS)
    plain_x, plain_y = x, y
    x0, y0 = _untilt_cv(x, y, d)
    x, y = x0.copy(), y0.copy()
    k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4 = d[:12]
    alpha = np.ones_like(x)
    err = np.full_like(x, np.inf)  # the first step is always taken
    active = np.full(x.shape, use_count or use_eps)
    j = 0
    with np.errstate(all="ignore"):
        while active.any():
            if (use_count and j >= count) or j >= _EPS_ONLY_LIMIT:
                break
            if use_eps:
                active &= ~(err < eps)
                if not active.any():
                    break
            xa, ya = x[active], y[active]
            r2 = xa * xa + ya * ya
            icdist = (1 + ((k6 * r2 + k5) * r2 + k4) * r2) / (1 + ((k3 * r2 + k2) * r2 + k1) * r2)
            neg = icdist < 0
            dx = 2 * p1 * xa * ya + p2 * (r2 + 2 * xa * xa) + s1 * r2 + s2 * r2 * r2
            dy = p1 * (r2 + 2 * ya * ya) + 2 * p2 * xa * ya + s3 * r2 + s4 * r2 * r2
            al = alpha[active]
            nx = (1 - al) * xa + al * ((x0[active] - dx) * icdist)
            ny = (1 - al) * ya + al * ((y0[active] - dy) * icdist)
            idx = np.flatnonzero(active)
            if use_eps:
                new_err = _pixel_error(nx, ny, u[idx], v[idx], k, d)
                worse = new_err > err[idx]
                alpha[idx[worse]] *= 0.5
                take = ~worse & ~neg
                x[idx[take]], y[idx[take]] = nx[take], ny[take]
                err[idx] = new_err  # the rejected step's error becomes the new baseline
            else:
                x[idx[~neg]], y[idx[~neg]] = nx[~neg], ny[~neg]
            # a negative inverse radial factor abandons the point: plain normalised value
            x[idx[neg]], y[idx[neg]] = plain_x[idx[neg]], plain_y[idx[neg]]
            active[idx[neg]] = False
            j += 1
    return x, y


def _untilt_cv(x: NDArray, y: NDArray, d: NDArray) -> tuple[NDArray, NDArray]:
    """``T^-1 [x, y, 1]`` with OpenCV's rounding (no tilt: unchanged).

    ``R = R_y(tau_y) R_x(tau_x)`` and ``T^-1 = R^T P^-1`` (``P^-1`` as in
    `inverse_tilt_matrix`) are multiplied out left to right without fused multiply-adds
    and the trigonometry is libm's. numpy's matmul gave a different last bit in 1 of 4
    inverse tilt matrices, moving undistorted points by about 1e-17 (with a tilt alone
    0 of 6000 probed points now differ from cv2, 361 did).
    """
    tx, ty = float(d[12]), float(d[13])
    if tx == 0 and ty == 0:
        return x, y
    cx, sx, cy, sy = math.cos(tx), math.sin(tx), math.cos(ty), math.sin(ty)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cx, sx], [0.0, -sx, cx]])
    ry = np.array([[cy, 0.0, -sy], [0.0, 1.0, 0.0], [sy, 0.0, cy]])
    r = _plain_matmul(ry, rx)
    i33 = 1.0 / r[2, 2]
    pinv = np.array([[i33, 0.0, r[0, 2] * i33], [0.0, i33, r[1, 2] * i33], [0.0, 0.0, 1.0]])
    t = _plain_matmul(r.T.copy(), pinv)
    u = t[0, 0] * x + t[0, 1] * y + t[0, 2]
    v = t[1, 0] * x + t[1, 1] * y + t[1, 2]
    w = t[2, 0] * x + t[2, 1] * y + t[2, 2]
    inv = 1.0 / w
    return u * inv, v * inv


def _pixel_error(x: NDArray, y: NDArray, u: NDArray, v: NDArray, k: NDArray, d: NDArray) -> NDArray:
    xd, yd = apply_distortion(x, y, d)
    pu = k[0, 0] * xd + k[0, 2]
    pv = k[1, 1] * yd + k[1, 2]
    return np.sqrt((pu - u) ** 2 + (pv - v) ** 2)


def undistortPoints(
    src: ArrayLike,
    cameraMatrix: ArrayLike,
    distCoeffs: ArrayLike | None,
    dst: NDArray | None = None,
    R: ArrayLike | None = None,
    P: ArrayLike | None = None,
    criteria: tuple[int, int, float] | None = None,
) -> NDArray:
    """``cv2.undistortPoints``: normalised (or, with P, re-projected) undistorted points.

    Parameters
    ----------
    src : (N, 2), (N, 1, 2), (1, N, 2) or (2, N) ndarray of float32 or float64
        Distorted pixels.
    cameraMatrix : (3, 3) array_like
        Only fx, fy, cx, cy are used.
    distCoeffs : array_like of 4, 5, 8, 12 or 14 numbers, or None
        OpenCV's order.
    dst : ignored
    R : (3, 3) array_like, optional
        Rectifying rotation (default I).
    P : (3, 3) or (3, 4) array_like, optional
        New camera matrix (default I: normalised coordinates); a 4th column is ignored.
    criteria : (type, maxCount, epsilon), optional
        Default ``(TERM_CRITERIA_COUNT, 5, 0.01)``: exactly 5 iterations. With
        ``TERM_CRITERIA_EPS`` alone OpenCV ignores maxCount and never returns if epsilon
        is not reached; this stops after 1000 iterations instead.

    Returns
    -------
    (N, 1, 2) ndarray, dtype of `src`

    Notes
    -----
    Fixed point ``x <- (x0 - delta(x)) / radial(x)`` from the un-tilted normalised point
    x0 (a negative inverse radial factor stops with the plain normalised point). With
    ``TERM_CRITERIA_EPS`` the iteration also stops when the pixel re-projection error
    is below epsilon, and a step that increases it is rejected and the next one
    halved (5.1's damping). Then ``[X, Y, W] = P R [x, y, 1]``, output (X / W, Y / W).
    Bit-exact with cv2 (probed): ``P R`` summed left to right without FMA, each
    coordinate ``(m0 x + m1 y) + m2``, and ``X (1 / W)``.
    """
    pts, depth = _points(src, "src", 2)
    k = _camera(cameraMatrix)
    d, n = _dist(distCoeffs)
    x, y = _undistort_normalised(pts[:, 0], pts[:, 1], k, d, n, criteria)
    m = np.eye(3) if R is None or np.asarray(R).size == 0 else _camera(R, "R")
    if P is not None and np.asarray(P).size:
        p = check_array(P, "P", ndim=2).astype(np.float64)
        if p.shape not in ((3, 3), (3, 4)):
            raise ShapeError(f"P must be 3x3 or 3x4, got shape {p.shape}")
        m = _plain_matmul(p[:, :3], m)  # plain sums, as cv2 (numpy's matmul: 55% of cases differ)
    xw = m[0, 0] * x + m[0, 1] * y + m[0, 2]
    yw = m[1, 0] * x + m[1, 1] * y + m[1, 2]
    ww = m[2, 0] * x + m[2, 1] * y + m[2, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        iw = 1.0 / ww
        out = np.stack([xw * iw, yw * iw], axis=-1)
    return out.reshape(-1, 1, 2).astype(depth)


def undistortImagePoints(
    src: ArrayLike,
    cameraMatrix: ArrayLike,
    distCoeffs: ArrayLike | None,
    dst: NDArray | None = None,
    criteria: tuple[int, int, float] | None = None,
) -> NDArray:
    """``cv2.undistortImagePoints``: ``undistortPoints(src, K, D, P=K)`` (pixels in, pixels out).

    `criteria` as in `undistortPoints`.
    """
    return undistortPoints(src, cameraMatrix, distCoeffs, P=cameraMatrix, criteria=criteria)


# ---------------------------------------------------------------------------------------
# undistortion maps and images


def _size(size: Any, name: str = "size") -> tuple[int, int]:
    try:
        w, h = (int(v) for v in size)
    except (TypeError, ValueError):
        raise ShapeError(f"{name} must be (width, height), got {size!r}") from None
    return w, h


def initUndistortRectifyMap(
    cameraMatrix: ArrayLike,
    distCoeffs: ArrayLike | None,
    R: ArrayLike | None,
    newCameraMatrix: ArrayLike | None,
    size: tuple[int, int],
    m1type: int,
    map1: NDArray | None = None,
    map2: NDArray | None = None,
) -> tuple[NDArray, NDArray | None]:
    """``cv2.initUndistortRectifyMap``: remap maps from undistorted pixels to distorted ones.

    Parameters
    ----------
    cameraMatrix : (3, 3) array_like
        K (fx, fy, cx, cy used).
    distCoeffs : array_like or None
        OpenCV's order.
    R : (3, 3) array_like or None
        Rectifying rotation (None: I).
    newCameraMatrix : (3, 3) or (3, 4) array_like or None
        K' (its full left 3x3, skew included); None: K with the principal point at
        ((w - 1) / 2, (h - 1) / 2).
    size : (width, height)
        Size of the maps.
    m1type : int
        CV_32FC1 (two float32 maps), CV_32FC2 (one (h, w, 2) map, None) or CV_16SC2
        (also any value <= 0): int16 (h, w, 2) integer parts and uint16 (h, w)
        indices ``(Y & 31) * 32 + (X & 31)`` of ``X = round(32 map_x)``,
        ``Y = round(32 map_y)``.
    map1, map2 : ignored

    Returns
    -------
    map1, map2 : ndarray

    Notes
    -----
    Pixel (u, v) maps to ``[X, Y, W] = (K' R)^-1 [u, v, 1]``, ``(x, y) = (X / W, Y / W)``,
    distorted and mapped with K: ``(fx x''' + cx, fy y''' + cy)``, in float64, the
    last step a fused multiply-add as in OpenCV's loop (visible in float32 maps near 0).
    """
    k = _camera(cameraMatrix)
    d, _ = _dist(distCoeffs)
    w, h = _size(size)
    if newCameraMatrix is None or np.asarray(newCameraMatrix).size == 0:
        a = k.copy()
        a[0, 2], a[1, 2] = (w - 1) * 0.5, (h - 1) * 0.5
    else:
        a = check_array(newCameraMatrix, "newCameraMatrix", ndim=2).astype(np.float64)
        if a.shape not in ((3, 3), (3, 4)):
            raise ShapeError(f"newCameraMatrix must be 3x3 or 3x4, got shape {a.shape}")
        a = a[:, :3]
    rot = np.eye(3) if R is None or np.asarray(R).size == 0 else _camera(R, "R")
    inv = np.linalg.inv(a @ rot)
    uu = np.arange(w, dtype=np.float64)
    vv = np.arange(h, dtype=np.float64)[:, None]
    xw = vv * inv[0, 1] + inv[0, 2] + uu * inv[0, 0]
    yw = vv * inv[1, 1] + inv[1, 2] + uu * inv[1, 0]
    ww = vv * inv[2, 1] + inv[2, 2] + uu * inv[2, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        iw = np.where(ww != 0, 1.0 / ww, 1.0)
        xd, yd = apply_distortion(xw * iw, yw * iw, d)
    # OpenCV's vectorised loop contracts the last step to a fused multiply-add
    mx = fma64(np.full_like(xd, k[0, 0]), xd, np.full_like(xd, k[0, 2]))
    my = fma64(np.full_like(yd, k[1, 1]), yd, np.full_like(yd, k[1, 2]))
    kind = int(m1type)
    if kind == _CV_32FC1:
        return mx.astype(np.float32), my.astype(np.float32)
    if kind == _CV_32FC2:
        return np.stack([mx, my], axis=-1).astype(np.float32), None
    if kind <= 0 or kind == _CV_16SC2:
        with np.errstate(invalid="ignore"):
            ix = np.clip(np.rint(mx * 32), -(2**31), 2**31 - 1).astype(np.int64)
            iy = np.clip(np.rint(my * 32), -(2**31), 2**31 - 1).astype(np.int64)
        m1 = np.stack([np.clip(ix >> 5, -32768, 32767), np.clip(iy >> 5, -32768, 32767)], -1)
        m2 = ((iy & 31) * 32 + (ix & 31)).astype(np.uint16)
        return m1.astype(np.int16), m2
    raise ValueError(f"m1type must be CV_16SC2, CV_32FC1 or CV_32FC2, got {m1type}")


def undistort(
    src: ArrayLike,
    cameraMatrix: ArrayLike,
    distCoeffs: ArrayLike | None,
    dst: NDArray | None = None,
    newCameraMatrix: ArrayLike | None = None,
) -> NDArray:
    """``cv2.undistort``: `initUndistortRectifyMap` (CV_16SC2) then bilinear ``remap``.

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        The distorted image.
    cameraMatrix, distCoeffs
        As in `initUndistortRectifyMap`.
    dst : ignored
    newCameraMatrix : (3, 3) array_like, optional
        Default: `cameraMatrix` itself (unlike `initUndistortRectifyMap`).

    Returns
    -------
    ndarray, shape and dtype of `src`
        Pixels mapped from outside the source are 0 (BORDER_CONSTANT).
    """
    from cvref.compat._opencv_geometry import remap

    img = check_image(src, "src")
    k = _camera(cameraMatrix)
    new = k if newCameraMatrix is None or np.asarray(newCameraMatrix).size == 0 else newCameraMatrix
    m1, m2 = initUndistortRectifyMap(k, distCoeffs, None, new, (img.shape[1], img.shape[0]), 0)
    return remap(img, m1, m2, 1, borderMode=0, borderValue=0)


# ---------------------------------------------------------------------------------------
# getOptimalNewCameraMatrix, calibrationMatrixValues


def _rectangles(
    k: NDArray, d: NDArray, n: int, size: tuple[int, int], p: NDArray | None
) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Inner and outer (x, y, w, h) of the undistorted border of a 9x9 grid of pixel centres.

    Only the 32 border points count, for the outer rectangle too (see
    `getOptimalNewCameraMatrix`). The values are float64 scalars, so that degenerate
    grids give inf and NaN instead of raising.
    """
    w, h = size
    steps = 9
    gx = np.array([j * (w - 1) / (steps - 1) for j in range(steps)])
    gy = np.array([i * (h - 1) / (steps - 1) for i in range(steps)])
    px = np.tile(gx, steps)
    py = np.repeat(gy, steps)
    x, y = _undistort_normalised(px, py, k, d, n, None)
    if p is not None:
        xw = p[0, 0] * x + p[0, 1] * y + p[0, 2]
        yw = p[1, 0] * x + p[1, 1] * y + p[1, 2]
        ww = p[2, 0] * x + p[2, 1] * y + p[2, 2]
        x, y = xw / ww, yw / ww
    gxs, gys = x.reshape(steps, steps), y.reshape(steps, steps)
    left, right = _extreme(gxs[:, 0], max), _extreme(gxs[:, -1], min)
    top, bottom = _extreme(gys[0, :], max), _extreme(gys[-1, :], min)
    rim = np.zeros((steps, steps), bool)
    rim[[0, -1], :] = rim[:, [0, -1]] = True
    ox0, ox1 = _extreme(gxs[rim], min), _extreme(gxs[rim], max)
    oy0, oy1 = _extreme(gys[rim], min), _extreme(gys[rim], max)
    return (left, top, right - left, bottom - top), (ox0, oy0, ox1 - ox0, oy1 - oy0)


def _extreme(values: NDArray, pick: Any) -> np.float64:
    """`pick` (min or max) of the non-NaN `values` and the start value +FLT_MAX (min) or
    -FLT_MAX (max)."""
    start = _FLT_MAX if pick is min else -_FLT_MAX
    kept = values[~np.isnan(values)]
    return np.float64(pick(start, pick(kept)) if kept.size else start)


def _saturate(v: float) -> int:
    """A whole-valued double to int32 as cv::saturate_cast: clamped, NaN to INT_MIN."""
    if math.isnan(v):
        return _INT_MIN
    return int(min(max(v, _INT_MIN), _INT_MAX))


def _intersect(
    x: int, y: int, w: int, h: int, width: int, height: int
) -> tuple[int, int, int, int]:
    """``Rect(x, y, w, h) & Rect(0, 0, width, height)`` without int32 overflow."""
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + w, width), min(y + h, height)
    if x1 <= x0 or y1 <= y0:
        return (0, 0, 0, 0)
    return (x0, y0, x1 - x0, y1 - y0)


def getOptimalNewCameraMatrix(
    cameraMatrix: ArrayLike,
    distCoeffs: ArrayLike | None,
    imageSize: tuple[int, int],
    alpha: float,
    newImgSize: tuple[int, int] | None = None,
    centerPrincipalPoint: bool = False,
) -> tuple[NDArray[np.float64], tuple[int, int, int, int]]:
    """``cv2.getOptimalNewCameraMatrix``: a new K keeping all (alpha = 1) or only valid
    (alpha = 0) pixels after undistortion, and the valid-pixel rectangle.

    Parameters
    ----------
    cameraMatrix : (3, 3) array_like
        K.
    distCoeffs : array_like or None
        OpenCV's order.
    imageSize : (width, height)
        Size of the distorted image.
    alpha : float
        Blend between the inner (0) and outer (1) rectangle; not clamped.
    newImgSize : (width, height), optional
        Size of the undistorted image (default `imageSize`, also when its area is 0).
    centerPrincipalPoint : bool, optional
        Put the principal point at the image centre and scale fx, fy alike.

    Returns
    -------
    newCameraMatrix : (3, 3) ndarray of float64
        K with fx, fy, cx, cy replaced (skew and third row copied).
    validPixROI : (x, y, width, height) tuple of int

    Notes
    -----
    A 9x9 grid over the pixel centres is undistorted with the default 5-iteration
    `undistortPoints`; the inner rectangle is bounded by the innermost points of the
    border rows and columns, the outer one is the bounding box of the 32 border points
    (the interior points do not count). Without centring:
    ``fx0 = (W' - 1) / inner_w``, ``cx0 = -fx0 inner_x`` (likewise y and the outer
    rectangle), blended ``(1 - alpha) inner + alpha outer``; the ROI is the inner
    rectangle under the new matrix, rounded. With centring the scale is the blend of
    the largest (inner) and smallest (outer) ratio of the half-sizes, and the ROI is
    the scaled inner rectangle, ceil for its origin and floor for its size.

    Measured against cv2 (black box): with strong barrel distortion (k1, k2 near -0.3)
    the 5 steps throw some grid points past the fold, far outside the image (cv2's own
    `undistortPoints` returns the same values); OpenCV's outer rectangle ignores such a
    point when it is interior. The bounding box of all 81 points differed in 8 of 5000
    cases of the registry's generator and in 74 of 5000 with k1, k2 in [-0.3, -0.2].
    The running extremes skip NaN points and start at -+FLT_MAX, so a border side whose
    points all lie beyond 3.4e38 counts as FLT_MAX (seen for the inner rectangle; the
    outer one is assumed alike). The ROI's doubles are converted to
    int32 with saturation (NaN to INT_MIN) before the intersection with the image. With
    these, 0 of 25,000 generated cases with the coefficients scaled 1x to 50x differ.
    """
    k = _camera(cameraMatrix)
    d, n = _dist(distCoeffs)
    w, h = _size(imageSize, "imageSize")
    nw, nh = (w, h) if newImgSize is None else _size(newImgSize, "newImgSize")
    if nw * nh == 0:
        nw, nh = w, h
    a = np.float64(check_real(alpha, "alpha"))
    out = k.copy()
    with np.errstate(all="ignore"):  # a degenerate grid gives inf and NaN, as in OpenCV
        if centerPrincipalPoint:
            roi = _centred(k, d, n, (w, h), (nw, nh), a, out)
        else:
            inner, outer = _rectangles(k, d, n, (w, h), None)
            fx0, fy0 = (nw - 1) / inner[2], (nh - 1) / inner[3]
            cx0, cy0 = -fx0 * inner[0], -fy0 * inner[1]
            fx1, fy1 = (nw - 1) / outer[2], (nh - 1) / outer[3]
            cx1, cy1 = -fx1 * outer[0], -fy1 * outer[1]
            out[0, 0] = fx0 * (1 - a) + fx1 * a
            out[1, 1] = fy0 * (1 - a) + fy1 * a
            out[0, 2] = cx0 * (1 - a) + cx1 * a
            out[1, 2] = cy0 * (1 - a) + cy1 * a
            inner2, _ = _rectangles(k, d, n, (w, h), out)
            roi = tuple(_saturate(np.rint(v)) for v in inner2)
    return out, _intersect(*roi, nw, nh)


def _centred(
    k: NDArray,
    d: NDArray,
    n: int,
    size: tuple[int, int],
    new_size: tuple[int, int],
    a: np.float64,
    out: NDArray,
) -> tuple[int, ...]:
    """centerPrincipalPoint: fill `out` and return the unclipped ROI."""
    cx0, cy0 = k[0, 2], k[1, 2]
    cx, cy = np.float64((new_size[0] - 1) * 0.5), np.float64((new_size[1] - 1) * 0.5)
    inner, outer = _rectangles(k, d, n, size, k)

    def ratios(rc: tuple[np.float64, ...], pick: Any) -> np.float64:
        x, y, rw, rh = rc
        return pick(
            pick(pick(cx / (cx0 - x), cy / (cy0 - y)), cx / (x + rw - cx0)), cy / (y + rh - cy0)
        )

    s0, s1 = ratios(inner, max), ratios(outer, min)
    s = s0 * (1 - a) + s1 * a
    out[0, 0] = k[0, 0] * s
    out[1, 1] = k[1, 1] * s
    out[0, 2], out[1, 2] = cx, cy
    x, y, rw, rh = inner
    return (
        _saturate(np.ceil((x - cx0) * s + cx)),
        _saturate(np.ceil((y - cy0) * s + cy)),
        _saturate(np.floor(rw * s)),
        _saturate(np.floor(rh * s)),
    )


def calibrationMatrixValues(
    cameraMatrix: ArrayLike, imageSize: tuple[int, int], apertureWidth: float, apertureHeight: float
) -> tuple[float, float, float, tuple[float, float], float]:
    """``cv2.calibrationMatrixValues``: field of view, focal length and principal point in mm.

    Parameters
    ----------
    cameraMatrix : (3, 3) array_like
        K (skew ignored).
    imageSize : (width, height)
        Pixels.
    apertureWidth, apertureHeight : float
        Sensor size in mm; if either is 0, lengths are in x-pixels instead.

    Returns
    -------
    fovx, fovy : float
        Degrees, ``atan(cx / fx) + atan((w - cx) / fx)`` (likewise y).
    focalLength : float
        ``fx / mx`` with ``mx = w / apertureWidth``.
    principalPoint : (float, float)
        ``(cx / mx, cy / my)``.
    aspectRatio : float
        ``fy / fx``.
    """
    k = _camera(cameraMatrix)
    w, h = _size(imageSize, "imageSize")
    aw = check_real(apertureWidth, "apertureWidth")
    ah = check_real(apertureHeight, "apertureHeight")
    fx, fy, cx, cy = (float(k[i, j]) for i, j in ((0, 0), (1, 1), (0, 2), (1, 2)))
    aspect = fy / fx
    if aw != 0 and ah != 0:
        mx, my = w / aw, h / ah
    else:
        mx, my = 1.0, aspect
    fovx = math.degrees(math.atan2(cx, fx) + math.atan2(w - cx, fx))
    fovy = math.degrees(math.atan2(cy, fy) + math.atan2(h - cy, fy))
    return fovx, fovy, fx / mx, (cx / mx, cy / my), aspect
