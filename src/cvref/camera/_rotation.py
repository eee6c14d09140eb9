"""Rotations: axis-angle <-> matrix (Rodrigues) with Jacobians, validity checks."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import DegenerateInputError, ShapeError
from cvref._core.validate import check_array, check_real

__all__ = [
    "axis_angle_from_rotation",
    "check_rotation",
    "is_rotation",
    "rotation_from_axis_angle",
]

#: Below this angle the trigonometric ratios are evaluated by their Taylor series.
_SERIES = 0.5
_TERMS = 12


def _series(theta2: float, first: int, coefficient) -> float:  # type: ignore[no-untyped-def]
    return math.fsum(coefficient(k) * theta2 ** (k - first) for k in range(first, first + _TERMS))


def _ratios(theta: float) -> tuple[float, float, float, float]:
    """A = sin t / t, B = (1 - cos t) / t^2 and their derivatives over t: C = A'/t, D = B'/t."""
    if theta < _SERIES:
        t2 = theta * theta
        f = math.factorial
        a = _series(t2, 0, lambda k: (-1) ** k / f(2 * k + 1))
        b = _series(t2, 0, lambda k: (-1) ** k / f(2 * k + 2))
        c = _series(t2, 1, lambda k: (-1) ** k * 2 * k / f(2 * k + 1))
        d = _series(t2, 1, lambda k: (-1) ** k * 2 * k / f(2 * k + 2))
        return a, b, c, d
    s, co = math.sin(theta), math.cos(theta)
    return (
        s / theta,
        (1 - co) / theta**2,
        (theta * co - s) / theta**3,
        (theta * s - 2 * (1 - co)) / theta**4,
    )


#: Largest rotation angle (rad) accepted: theta**4 must stay finite in float64.
_MAX_ANGLE = 1e75


def _skew(v: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def _vector(rvec: ArrayLike, name: str) -> NDArray[np.float64]:
    arr = check_array(rvec, name)
    if arr.size != 3 or arr.dtype == np.bool_:
        raise ShapeError(f"{name} must hold 3 numbers (axis times angle), got shape {arr.shape}")
    out = arr.astype(np.float64).reshape(3)
    if not np.all(np.isfinite(out)):
        raise ValueError(f"{name} must be finite, got {out.tolist()}")
    return out


def rotation_from_axis_angle(
    rvec: ArrayLike, *, jacobian: bool = False
) -> NDArray[np.float64] | tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Rotation matrix of an axis-angle vector (Rodrigues' formula).

    Parameters
    ----------
    rvec : (3,) array_like
        ``r = theta * k``: unit axis k, angle theta = |r| in radians (right-hand rule).
    jacobian : bool, optional
        Also return the derivative of the matrix entries with respect to r.

    Returns
    -------
    R : (3, 3) ndarray of float64
        The rotation, ``R = I + A [r]x + B [r]x^2``.
    J : (9, 3) ndarray of float64
        Only with `jacobian`: ``J[3 i + j, m] = dR[i, j] / dr[m]``.

    Notes
    -----
    With ``A = sin(theta) / theta`` and ``B = (1 - cos(theta)) / theta^2``, ``[r]x`` the
    cross-product matrix; equivalently ``R = cos(theta) I + (1 - cos(theta)) k k^T +
    sin(theta) [k]x``. The ratios (and the derivatives ``dA/dtheta / theta``,
    ``dB/dtheta / theta`` the Jacobian needs) are evaluated by their Taylor series
    below theta = 0.5, so the matrix and its derivative stay accurate down to (and at)
    r = 0, where ``dR/dr_m = [e_m]x``. Angles beyond 2 pi are used as given (the map
    is periodic).

    Differences: ``cv2.Rodrigues`` (`cvref.compat.opencv.Rodrigues`) returns the
    Jacobian transposed, (3, 9).

    Examples
    --------
    >>> R = rotation_from_axis_angle([0.0, 0.0, np.pi / 2])
    >>> np.round(R, 12).tolist()
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    """
    r = _vector(rvec, "rvec")
    if math.hypot(*r) > _MAX_ANGLE:  # the ratios below divide by theta**4
        raise ValueError(
            f"rvec's angle {math.hypot(*r):.3g} rad is beyond {_MAX_ANGLE:g}; "
            "reduce it modulo 2 pi first"
        )
    theta = math.sqrt(float(r @ r))
    a, b, c, d = _ratios(theta)
    rx = _skew(r)
    rx2 = rx @ rx
    rot = np.eye(3) + a * rx + b * rx2
    if not jacobian:
        return rot
    jac = np.empty((9, 3))
    for m in range(3):
        em = _skew(np.eye(3)[m])
        dm = a * em + b * (em @ rx + rx @ em) + r[m] * (c * rx + d * rx2)
        jac[:, m] = dm.reshape(9)
    return rot, jac


def is_rotation(matrix: ArrayLike, *, tol: float = 1e-9) -> bool:
    """Whether `matrix` is a 3x3 rotation: ``R^T R = I`` within `tol` and ``det R = +1``.

    Parameters
    ----------
    matrix : array_like
        Any array; False unless it is a finite 3x3 matrix.
    tol : float, optional
        Largest allowed entry of ``|R^T R - I|`` and of ``|det R - 1|``.

    Returns
    -------
    bool

    Examples
    --------
    >>> is_rotation(np.eye(3)), is_rotation(np.diag([1.0, 1.0, -1.0])), is_rotation(2 * np.eye(3))
    (True, False, False)
    """
    m = np.asarray(matrix)
    if m.shape != (3, 3) or m.dtype.kind not in "iuf" or not np.all(np.isfinite(m)):
        return False
    m = m.astype(np.float64)
    ortho = float(np.max(np.abs(m.T @ m - np.eye(3))))
    return ortho <= tol and abs(float(np.linalg.det(m)) - 1.0) <= tol


def check_rotation(matrix: ArrayLike, name: str = "R", *, tol: float = 1e-9) -> NDArray[np.float64]:
    """Return `matrix` as float64 after checking it is a rotation (see `is_rotation`).

    Parameters
    ----------
    matrix : (3, 3) array_like
        The matrix to check.
    name : str, optional
        Parameter name for messages.
    tol : float, optional
        Tolerance of the orthonormality and determinant tests.

    Returns
    -------
    (3, 3) ndarray of float64, a new array

    Raises
    ------
    ShapeError
        If it is not 3x3.
    ValueError
        If it is not finite, not orthonormal, or a reflection (det = -1).

    Examples
    --------
    >>> check_rotation(np.diag([1.0, -1.0, 1.0]))
    Traceback (most recent call last):
    ...
    ValueError: R is a reflection (det = -1), not a rotation; flip the sign of one axis
    """
    arr = check_array(matrix, name, ndim=2)
    if arr.shape != (3, 3):
        raise ShapeError(f"{name} must be 3x3, got shape {arr.shape}")
    m = arr.astype(np.float64)
    if not np.all(np.isfinite(m)):
        raise ValueError(f"{name} must be finite, got {m.tolist()}")
    tol = check_real(tol, "tol", nonnegative=True)
    ortho = float(np.max(np.abs(m.T @ m - np.eye(3))))
    if ortho > tol:
        raise ValueError(
            f"{name} is not orthonormal (max |R^T R - I| = {ortho:.3g} > {tol:g}); "
            "re-orthogonalise it, e.g. U @ Vt from its SVD"
        )
    det = float(np.linalg.det(m))
    if abs(det - 1.0) > tol:
        raise ValueError(
            f"{name} is a reflection (det = {det:.3g}), not a rotation; flip the sign of one axis"
        )
    return m


def _log_jacobian(m: NDArray[np.float64], theta: float) -> NDArray[np.float64]:
    """d r / d R of ``r = vee(R - R^T) / 2 * f(c)``, ``c = (trace R - 1) / 2``, f = acos c / sin."""
    c = (float(np.trace(m)) - 1.0) / 2.0
    s2 = 1.0 - c * c
    if theta < _SERIES:
        # f(c) = theta / sin(theta); f'(c) = (c f - 1) / (1 - c^2), by its series in theta
        a, _, ca, _ = _ratios(theta)
        f = 1.0 / a
        # df/dc = d(1/A)/dtheta / (dc/dtheta) = (-A'/A^2) / (-sin theta) = C / (A^3)
        df = ca / a**3
    else:
        f = theta / math.sin(theta)
        df = (c * f - 1.0) / s2
    half = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]]) / 2.0
    jac = np.zeros((3, 9))
    for k, (i, j) in enumerate(((2, 1), (0, 2), (1, 0))):
        jac[k, 3 * i + j] += f / 2.0
        jac[k, 3 * j + i] -= f / 2.0
    for d in range(3):  # dc / dR_dd = 1/2
        jac[:, 4 * d] += half * df / 2.0
    return jac


def axis_angle_from_rotation(
    matrix: ArrayLike, *, jacobian: bool = False, tol: float = 1e-9
) -> NDArray[np.float64] | tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Axis-angle vector of a rotation matrix (the inverse of `rotation_from_axis_angle`).

    Parameters
    ----------
    matrix : (3, 3) array_like
        A rotation (checked by `check_rotation` with `tol`).
    jacobian : bool, optional
        Also return ``dr / dR`` (see Notes).
    tol : float, optional
        Tolerance of the rotation check.

    Returns
    -------
    r : (3,) ndarray of float64
        ``theta * k`` with theta in [0, pi]. At theta = pi exactly (r and -r are the
        same rotation) the representative whose first non-zero component is positive.
    J : (3, 9) ndarray of float64
        Only with `jacobian`: ``J[m, 3 i + j] = dr[m] / dR[i, j]``.

    Raises
    ------
    ValueError
        If `matrix` is not a rotation.
    DegenerateInputError
        With `jacobian`, when theta is within 1e-6 of pi: the derivative is unbounded
        there.

    Notes
    -----
    ``theta = atan2(|v| / 2, (trace R - 1) / 2)`` with ``v = vee(R - R^T)`` (accurate
    at every angle, unlike ``acos`` of the trace near 0 and pi). For theta up to
    2 pi / 3, ``r = v / 2 * theta / sin(theta)`` (series near 0, so tiny rotations keep
    their full relative accuracy). Beyond, where v vanishes, the axis comes from the
    symmetric part: ``k k^T = ((R + R^T) / 2 - cos(theta) I) / (1 - cos(theta))``, the
    column of its largest diagonal entry normalised, its sign chosen so that
    ``k . v >= 0``.

    The Jacobian is the derivative of the trace formula
    ``r = vee(R - R^T) / 2 * acos(c) / sqrt(1 - c^2)``, ``c = (trace R - 1) / 2``, with
    respect to the nine entries taken as independent (OpenCV's choice); along
    rotations it is the derivative of the logarithm map.

    Differences: ``cv2.Rodrigues`` (`cvref.compat.opencv.Rodrigues`) returns exactly
    0 below 1e-5 rad, loses accuracy within about 1e-5 of pi, re-orthogonalises any
    matrix instead of rejecting it and returns a (3, 1) vector.

    Examples
    --------
    >>> axis_angle_from_rotation([[0, -1, 0], [1, 0, 0], [0, 0, 1]]).tolist()
    [0.0, 0.0, 1.5707963267948966]
    """
    m = check_rotation(matrix, "matrix", tol=tol)
    v = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])
    s = float(np.linalg.norm(v)) / 2.0
    c = (float(np.trace(m)) - 1.0) / 2.0
    theta = math.atan2(s, c)
    if theta <= 2.0 * math.pi / 3.0:
        factor = 1.0 / _ratios(theta)[0]
        r = v / 2.0 * factor
    else:
        kk = ((m + m.T) / 2.0 - c * np.eye(3)) / (1.0 - c)
        col = int(np.argmax(np.diag(kk)))
        k = kk[:, col] / math.sqrt(kk[col, col])
        k /= np.linalg.norm(k)
        dot = float(k @ v)
        if dot < 0 or (dot == 0 and k[np.flatnonzero(np.abs(k) > 0)[0]] < 0):
            k = -k
        r = theta * k
    if not jacobian:
        return r
    if math.pi - theta < 1e-6:
        raise DegenerateInputError(
            f"the axis-angle derivative is unbounded at theta = pi (theta = {theta!r}); "
            "ask for jacobian=False there"
        )
    return r, _log_jacobian(m, theta)
