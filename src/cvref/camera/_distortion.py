"""Lens distortion (radial, tangential, thin prism, tilt), its inverse, undistortion maps."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import DegenerateInputError, ShapeError
from cvref._core.validate import (
    check_array,
    check_image,
    check_image_shape,
    check_matrix,
    check_points,
    check_real,
)
from cvref.camera._rotation import check_rotation
from cvref.geometry._warp import remap

__all__ = [
    "DISTORTION_ORDER",
    "NotConvergedError",
    "distort_points",
    "distortion_coefficients",
    "undistort_image",
    "undistort_points",
    "undistortion_maps",
]

#: The coefficient order of OpenCV (and of every cvref function taking a vector).
DISTORTION_ORDER = (
    "k1",
    "k2",
    "p1",
    "p2",
    "k3",
    "k4",
    "k5",
    "k6",
    "s1",
    "s2",
    "s3",
    "s4",
    "tau_x",
    "tau_y",
)
_LENGTHS = (0, 4, 5, 8, 12, 14)


class NotConvergedError(DegenerateInputError):
    """An iteration did not reach its tolerance (e.g. a point beyond the fold of a lens model)."""


def distortion_coefficients(coefficients: ArrayLike | None = None, **named: float) -> NDArray:
    """All 14 coefficients in OpenCV's order, from a vector and/or by name.

    Parameters
    ----------
    coefficients : array_like of 0, 4, 5, 8, 12 or 14 numbers, optional
        A vector in the order of `DISTORTION_ORDER`,
        ``(k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4, tau_x, tau_y)``; the
        missing trailing ones are 0. None means no distortion.
    **named : float
        Coefficients by name (``k1=-0.2, p2=1e-3``), overriding the vector.

    Returns
    -------
    (14,) ndarray of float64

    Raises
    ------
    ShapeError
        If the vector has another length (OpenCV accepts only these lengths; note k3
        is the 5th entry, after the tangential p1, p2).
    ValueError
        If a name is unknown or a value is not finite.

    Examples
    --------
    >>> distortion_coefficients([-0.1, 0.01, 0, 0], k3=0.5)[:6].tolist()
    [-0.1, 0.01, 0.0, 0.0, 0.5, 0.0]
    """
    out = np.zeros(14)
    if coefficients is not None:
        arr = check_array(coefficients, "coefficients", allow_empty=True)
        if arr.size not in _LENGTHS:
            raise ShapeError(
                f"coefficients must hold 4, 5, 8, 12 or 14 numbers in the order {DISTORTION_ORDER},"
                f" got {arr.size}"
            )
        out[: arr.size] = arr.astype(np.float64).reshape(-1)
    for key, value in named.items():
        if key not in DISTORTION_ORDER:
            raise ValueError(f"unknown distortion coefficient {key!r}; known: {DISTORTION_ORDER}")
        out[DISTORTION_ORDER.index(key)] = check_real(value, key)
    if not np.all(np.isfinite(out)):
        raise ValueError(f"coefficients must be finite, got {out.tolist()}")
    return out


def _tilt_parts(tau_x: Any, tau_y: Any) -> tuple[NDArray, NDArray]:
    """R = R_y(tau_y) R_x(tau_x) and the projection [[R33, 0, -R13], [0, R33, -R23], [0, 0, 1]]."""
    cx, sx, cy, sy = np.cos(tau_x), np.sin(tau_x), np.cos(tau_y), np.sin(tau_y)
    one, zero = cx * 0 + 1, cx * 0
    rx = np.array([[one, zero, zero], [zero, cx, sx], [zero, -sx, cx]])
    ry = np.array([[cy, zero, -sy], [zero, one, zero], [sy, zero, cy]])
    r = ry @ rx
    proj = np.array([[r[2, 2], zero, -r[0, 2]], [zero, r[2, 2], -r[1, 2]], [zero, zero, one]])
    return r, proj


def tilt_matrix(tau_x: Any, tau_y: Any) -> NDArray:
    """OpenCV's sensor-tilt homography ``T = [[R33, 0, -R13], [0, R33, -R23], [0, 0, 1]] R``.

    ``R = R_y(tau_y) R_x(tau_x)``; works on complex values too (complex-step derivatives).
    """
    r, proj = _tilt_parts(tau_x, tau_y)
    return proj @ r


def inverse_tilt_matrix(tau_x: float, tau_y: float) -> NDArray:
    """``T^-1 = R^T P^-1`` in closed form, ``P^-1 = [[1, 0, R13], [0, 1, R23], [0, 0, R33]] / R33``
    (last row [0, 0, 1])."""
    r, _ = _tilt_parts(tau_x, tau_y)
    i33 = 1.0 / r[2, 2]
    pinv = np.array([[i33, 0.0, r[0, 2] * i33], [0.0, i33, r[1, 2] * i33], [0.0, 0.0, 1.0]])
    return r.T @ pinv


def apply_distortion(x: NDArray, y: NDArray, d: NDArray) -> tuple[NDArray, NDArray]:
    """The forward model on normalised coordinates; `d` holds the 14 coefficients.

    Real or complex arrays (for complex-step derivatives); a tilt division whose
    denominator is exactly 0 is skipped, as OpenCV does.
    """
    k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4, tx, ty = d
    r2 = x * x + y * y
    r4 = r2 * r2
    r6 = r4 * r2
    ratio = (1 + k1 * r2 + k2 * r4 + k3 * r6) / (1 + k4 * r2 + k5 * r4 + k6 * r6)
    xd = x * ratio + 2 * p1 * x * y + p2 * (r2 + 2 * x * x) + s1 * r2 + s2 * r4
    yd = y * ratio + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y + s3 * r2 + s4 * r4
    if np.any(tx != 0) or np.any(ty != 0):
        t = tilt_matrix(tx, ty)
        u = t[0, 0] * xd + t[0, 1] * yd + t[0, 2]
        v = t[1, 0] * xd + t[1, 1] * yd + t[1, 2]
        w = t[2, 0] * xd + t[2, 1] * yd + t[2, 2]
        nz = np.real(w) != 0
        inv = 1 / np.where(nz, w, 1)
        xd, yd = u * inv, v * inv
    return xd, yd


def _untilt(xd: NDArray, yd: NDArray, d: NDArray) -> tuple[NDArray, NDArray]:
    if d[12] == 0 and d[13] == 0:
        return xd, yd
    t = inverse_tilt_matrix(d[12], d[13])
    u = t[0, 0] * xd + t[0, 1] * yd + t[0, 2]
    v = t[1, 0] * xd + t[1, 1] * yd + t[1, 2]
    w = t[2, 0] * xd + t[2, 1] * yd + t[2, 2]
    inv = 1.0 / w
    return u * inv, v * inv


def _lens_jacobian(x: NDArray, y: NDArray, d: NDArray) -> tuple[NDArray, ...]:
    """Partial derivatives of the untilted model: (dxd/dx, dxd/dy, dyd/dx, dyd/dy)."""
    k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4 = d[:12]
    r2 = x * x + y * y
    num = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
    den = 1 + r2 * (k4 + r2 * (k5 + r2 * k6))
    dnum = k1 + r2 * (2 * k2 + 3 * k3 * r2)
    dden = k4 + r2 * (2 * k5 + 3 * k6 * r2)
    g = num / den
    dg = (dnum * den - num * dden) / (den * den)  # d ratio / d r2
    sx = s1 + 2 * s2 * r2
    sy = s3 + 2 * s4 * r2
    a = g + 2 * x * x * dg + 2 * p1 * y + 6 * p2 * x + 2 * x * sx
    b = 2 * x * y * dg + 2 * p1 * x + 2 * p2 * y + 2 * y * sx
    c = 2 * x * y * dg + 2 * p1 * x + 2 * p2 * y + 2 * x * sy
    e = g + 2 * y * y * dg + 6 * p1 * y + 2 * p2 * x + 2 * y * sy
    return a, b, c, e


def _pixels_to_normalised(points: NDArray, k: NDArray) -> tuple[NDArray, NDArray]:
    # K^-1 [u, v, 1] for an upper-triangular K: y = (v - cy) / fy, x = (u - cx - s y) / fx
    y = (points[:, 1] - k[1, 2]) / k[1, 1]
    x = (points[:, 0] - k[0, 2] - k[0, 1] * y) / k[0, 0]
    return x, y


def _normalised_to_pixels(x: NDArray, y: NDArray, k: NDArray) -> NDArray:
    return np.stack([k[0, 0] * x + k[0, 1] * y + k[0, 2], k[1, 1] * y + k[1, 2]], axis=-1)


def check_camera_matrix(matrix: ArrayLike, name: str = "camera_matrix") -> NDArray:
    """A 3x3 ``[[fx, s, cx], [0, fy, cy], [0, 0, 1]]`` with fx, fy non-zero."""
    k = check_matrix(matrix, name)
    if k[1, 0] != 0 or k[2, 0] != 0 or k[2, 1] != 0 or k[2, 2] != 1:
        raise ValueError(
            f"{name} must be upper triangular with K[2, 2] = 1 "
            f"([[fx, s, cx], [0, fy, cy], [0, 0, 1]]), got {k.tolist()}"
        )
    if k[0, 0] == 0 or k[1, 1] == 0:
        raise DegenerateInputError(
            f"{name} has a zero focal length: fx = {k[0, 0]}, fy = {k[1, 1]}"
        )
    return k


def distort_points(
    points: ArrayLike, coefficients: ArrayLike | None, *, camera_matrix: ArrayLike | None = None
) -> NDArray[np.float64]:
    """Apply lens distortion to ideal (pinhole) image points.

    Parameters
    ----------
    points : (N, 2) array_like
        Undistorted points: normalised coordinates ``(X / Z, Y / Z)``, or pixels when
        `camera_matrix` is given.
    coefficients : array_like of 0, 4, 5, 8, 12 or 14 numbers, or None
        In OpenCV's order ``(k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4, tau_x,
        tau_y)`` (see `distortion_coefficients`).
    camera_matrix : (3, 3) array_like, optional
        ``K = [[fx, s, cx], [0, fy, cy], [0, 0, 1]]``: points are pixels, normalised
        with ``K^-1`` before and mapped with K after (skew included).

    Returns
    -------
    (N, 2) ndarray of float64
        Distorted points, in the units of `points`.

    Notes
    -----
    With ``r^2 = x^2 + y^2``::

        x'' = x (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6)
              + 2 p1 x y + p2 (r^2 + 2 x^2) + s1 r^2 + s2 r^4
        y'' = y (same ratio) + p1 (r^2 + 2 y^2) + 2 p2 x y + s3 r^2 + s4 r^4

    then the sensor tilt ``[x''', y''', 1] ~ T(tau_x, tau_y) [x'', y'', 1]``,
    ``T = [[R33, 0, -R13], [0, R33, -R23], [0, 0, 1]] R``, ``R = R_y(tau_y) R_x(tau_x)``.
    Radial (k), tangential / decentring (p), thin prism (s) and tilt (tau) terms are
    those of OpenCV's model; MATLAB keeps radial (k1, k2, k3) and tangential (p1, p2)
    in separate vectors.

    Differences: ``cv2.projectPoints`` ignores the skew of K (`cvref.compat.opencv`).

    Examples
    --------
    >>> distort_points([[0.5, 0.0]], [-0.2, 0.0, 0.0, 0.0]).tolist()
    [[0.475, 0.0]]
    """
    p = check_points(points)
    d = distortion_coefficients(coefficients)
    if camera_matrix is None:
        xd, yd = apply_distortion(p[:, 0], p[:, 1], d)
        return np.stack([xd, yd], axis=-1)
    k = check_camera_matrix(camera_matrix)
    x, y = _pixels_to_normalised(p, k)
    xd, yd = apply_distortion(x, y, d)
    return _normalised_to_pixels(xd, yd, k)


def _solve_undistortion(
    xd: NDArray, yd: NDArray, d: NDArray, tol: float, max_iterations: int
) -> tuple[NDArray, NDArray, NDArray]:
    """Damped Newton on ``distort(x) = xd``; returns x, y and the converged mask."""
    xt, yt = _untilt(xd, yd, d)
    lens = d.copy()
    lens[12:] = 0
    x, y = xt.copy(), yt.copy()
    with np.errstate(all="ignore"):
        fx, fy = apply_distortion(x, y, lens)
        err = np.hypot(fx - xt, fy - yt)
        done = err <= tol
        for _ in range(max_iterations):
            act = ~done & np.isfinite(err)
            if not act.any():
                break
            xa, ya = x[act], y[act]
            rx, ry = fx[act] - xt[act], fy[act] - yt[act]
            a, b, c, e = _lens_jacobian(xa, ya, lens)
            det = a * e - b * c
            sx = -(e * rx - b * ry) / det
            sy = -(-c * rx + a * ry) / det
            step = np.ones_like(xa)
            ea = err[act]
            nx, ny = xa + sx, ya + sy
            gx, gy = apply_distortion(nx, ny, lens)
            ne = np.hypot(gx - xt[act], gy - yt[act])
            for _ in range(40):  # halve the step until the residual decreases
                worse = ~(ne < ea) & (ne > tol)
                if not worse.any():
                    break
                step[worse] /= 2
                nx[worse], ny[worse] = (
                    xa[worse] + step[worse] * sx[worse],
                    ya[worse] + step[worse] * sy[worse],
                )
                gx[worse], gy[worse] = apply_distortion(nx[worse], ny[worse], lens)
                ne[worse] = np.hypot(gx[worse] - xt[act][worse], gy[worse] - yt[act][worse])
            x[act], y[act], fx[act], fy[act], err[act] = nx, ny, gx, gy, ne
            done |= err <= tol
        a, b, c, e = _lens_jacobian(x, y, lens)
        done &= a * e - b * c > 0  # on the sheet that contains the centre, not beyond a fold
    return x, y, done


def undistort_points(
    points: ArrayLike,
    coefficients: ArrayLike | None,
    *,
    camera_matrix: ArrayLike | None = None,
    tolerance: float = 1e-12,
    max_iterations: int = 100,
    on_failure: str = "raise",
) -> NDArray[np.float64]:
    """Invert the lens distortion of `distort_points` by iteration, to a stated tolerance.

    Parameters
    ----------
    points : (N, 2) array_like
        Distorted points: normalised coordinates, or pixels when `camera_matrix` is given.
    coefficients : array_like of 0, 4, 5, 8, 12 or 14 numbers, or None
        OpenCV's order (see `distortion_coefficients`).
    camera_matrix : (3, 3) array_like, optional
        K, as in `distort_points` (the result is then in pixels of the same K).
    tolerance : float, optional
        Convergence test: ``|distort(x) - x_d| <= tolerance`` in normalised units
        (the z = 1 plane; multiply by the focal length for pixels).
    max_iterations : int, optional
        Newton iterations allowed per point.
    on_failure : {"raise", "nan"}, optional
        What to do with points that do not converge: raise `NotConvergedError`
        naming them, or return NaN for them.

    Returns
    -------
    (N, 2) ndarray of float64

    Raises
    ------
    NotConvergedError
        If a point has no inverse within the tolerance (it lies beyond the fold where
        the radial model turns back, or the iteration stalled) and `on_failure` is
        "raise".

    Notes
    -----
    The tilt is a homography and is inverted exactly; the rest is solved by Newton's
    method with the analytic 2x2 Jacobian, starting at the distorted point and halving
    a step that does not reduce the residual. A solution is accepted only where the
    Jacobian determinant is positive, i.e. on the same sheet of the model as the
    image centre (a second, spurious pre-image beyond the fold is rejected).

    Differences: ``cv2.undistortPoints`` (`cvref.compat.opencv.undistortPoints`) runs
    a fixed-point iteration for exactly 5 steps by default (residuals up to ~1e-3 px
    for strong distortion) and returns the unconverged point without a warning.

    Examples
    --------
    >>> undistort_points([[0.475, 0.0]], [-0.2, 0.0, 0.0, 0.0]).round(12).tolist()
    [[0.5, 0.0]]
    """
    p = check_points(points)
    d = distortion_coefficients(coefficients)
    tol = check_real(tolerance, "tolerance", positive=True)
    if isinstance(max_iterations, bool) or not isinstance(max_iterations, (int, np.integer)):
        raise TypeError(f"max_iterations must be an int, got {type(max_iterations).__name__}")
    if on_failure not in ("raise", "nan"):
        raise ValueError(f"on_failure must be 'raise' or 'nan', got {on_failure!r}")
    k = None if camera_matrix is None else check_camera_matrix(camera_matrix)
    xd, yd = (p[:, 0], p[:, 1]) if k is None else _pixels_to_normalised(p, k)
    x, y, ok = _solve_undistortion(xd, yd, d, tol, int(max_iterations))
    if not ok.all():
        bad = np.flatnonzero(~ok)
        if on_failure == "raise":
            listed = ", ".join(f"{i} {p[i].tolist()}" for i in bad[:5])
            more = f" and {bad.size - 5} more" if bad.size > 5 else ""
            raise NotConvergedError(
                f"undistortion did not converge to {tol:g} for point(s) {listed}{more}: they "
                "have no pre-image on the lens model's central sheet (beyond the fold of the "
                "radial polynomial) or need more than max_iterations; use on_failure='nan'"
            )
        x, y = x.copy(), y.copy()
        x[bad] = np.nan
        y[bad] = np.nan
    return np.stack([x, y], axis=-1) if k is None else _normalised_to_pixels(x, y, k)


def undistortion_maps(
    camera_matrix: ArrayLike,
    coefficients: ArrayLike | None,
    shape: Sequence[int],
    *,
    new_camera_matrix: ArrayLike | None = None,
    rotation: ArrayLike | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Source positions in the distorted image for every pixel of the undistorted one.

    Parameters
    ----------
    camera_matrix : (3, 3) array_like
        K of the distorted (real) camera.
    coefficients : array_like or None
        Its distortion, OpenCV's order.
    shape : (rows, cols)
        Size of the undistorted image.
    new_camera_matrix : (3, 3) array_like, optional
        K' of the undistorted image (default: K).
    rotation : (3, 3) array_like, optional
        Rectifying rotation R from the camera frame to the new one (default I).

    Returns
    -------
    map_x, map_y : (rows, cols) ndarray of float64
        For `cvref.geometry.remap`: pixel (u, v) of the output samples the source at
        ``K distort(pi(R^T K'^-1 [u, v, 1]))``, pi the division by the third coordinate.

    Notes
    -----
    Convention: pixel centres at integer coordinates, x the column. Rays pointing
    backwards (third coordinate <= 0, possible with a strong rotation) get NaN,
    which `remap` treats as "no source".

    Differences: ``cv2.initUndistortRectifyMap`` (`cvref.compat.opencv`) ignores
    the skew of K, stores float32 or 1/32-pixel fixed-point maps and, without a new
    matrix, moves the principal point to the image centre.

    Examples
    --------
    >>> mx, my = undistortion_maps(np.eye(3), None, (1, 2))
    >>> mx.tolist(), my.tolist()
    ([[0.0, 1.0]], [[0.0, 0.0]])
    """
    k = check_camera_matrix(camera_matrix)
    d = distortion_coefficients(coefficients)
    rows, cols = check_image_shape(shape, "shape")
    kn = k
    if new_camera_matrix is not None:
        kn = check_camera_matrix(new_camera_matrix, "new_camera_matrix")
    r = np.eye(3) if rotation is None else check_rotation(rotation, "rotation")
    inv = r.T @ np.linalg.inv(kn)
    u = np.arange(cols, dtype=np.float64)
    v = np.arange(rows, dtype=np.float64)[:, None]
    xw = inv[0, 0] * u + inv[0, 1] * v + inv[0, 2]
    yw = inv[1, 0] * u + inv[1, 1] * v + inv[1, 2]
    ww = inv[2, 0] * u + inv[2, 1] * v + inv[2, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        front = ww > 0
        x = np.where(front, xw / np.where(front, ww, 1), np.nan)
        y = np.where(front, yw / np.where(front, ww, 1), np.nan)
        xd, yd = apply_distortion(x, y, d)
    map_x = k[0, 0] * xd + k[0, 1] * yd + k[0, 2]
    map_y = k[1, 1] * yd + k[1, 2]
    return map_x, map_y


def undistort_image(
    image: ArrayLike,
    camera_matrix: ArrayLike,
    coefficients: ArrayLike | None,
    *,
    new_camera_matrix: ArrayLike | None = None,
    interpolation: str = "bilinear",
    border: str = "constant",
    border_value: float | Sequence[float] = 0,
) -> NDArray:
    """Remove lens distortion from an image: `undistortion_maps` then `cvref.geometry.remap`.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        The distorted image.
    camera_matrix, coefficients, new_camera_matrix
        As in `undistortion_maps`.
    interpolation, border, border_value
        As in `cvref.geometry.remap`.

    Returns
    -------
    ndarray, shape and dtype of `image`

    Examples
    --------
    >>> img = np.arange(6, dtype=np.uint8).reshape(2, 3)
    >>> undistort_image(img, np.eye(3), None).tolist()
    [[0, 1, 2], [3, 4, 5]]
    """
    img = check_image(image)
    map_x, map_y = undistortion_maps(
        camera_matrix, coefficients, img.shape[:2], new_camera_matrix=new_camera_matrix
    )
    return remap(
        img, map_x, map_y, interpolation=interpolation, border=border, border_value=border_value
    )
