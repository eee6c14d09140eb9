"""Camera matrix P = K [R | t], projection models and back-projection."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import DegenerateInputError, ShapeError
from cvref._core.validate import check_array, check_choice, check_points
from cvref.camera._distortion import check_camera_matrix
from cvref.camera._rotation import check_rotation

__all__ = ["PROJECTIONS", "back_project", "camera_matrix", "project_points", "to_camera_frame"]

#: The projection models of `project_points`.
PROJECTIONS = ("perspective", "orthographic", "scaled_orthographic", "para_perspective")


def _points3(points: ArrayLike, name: str = "points") -> NDArray[np.float64]:
    arr = check_array(points, name, allow_empty=True)
    if arr.dtype == np.bool_ or arr.ndim != 2 or arr.shape[1] != 3:
        raise ShapeError(f"{name} must be (N, 3) as (X, Y, Z), got shape {arr.shape}")
    out = arr.astype(np.float64, order="C")
    if not np.all(np.isfinite(out)):
        bad = int(np.flatnonzero(~np.isfinite(out).all(axis=1))[0])
        raise ValueError(f"{name} must be finite, point {bad} is {arr[bad].tolist()}")
    return out


def _pose(rotation: ArrayLike | None, translation: ArrayLike | None) -> tuple[NDArray, NDArray]:
    r = np.eye(3) if rotation is None else check_rotation(rotation, "rotation")
    if translation is None:
        t = np.zeros(3)
    else:
        arr = check_array(translation, "translation")
        if arr.size != 3:
            raise ShapeError(f"translation must hold 3 numbers, got shape {arr.shape}")
        t = arr.astype(np.float64).reshape(3)
        if not np.all(np.isfinite(t)):
            raise ValueError(f"translation must be finite, got {t.tolist()}")
    return r, t


def camera_matrix(
    intrinsics: ArrayLike, rotation: ArrayLike | None = None, translation: ArrayLike | None = None
) -> NDArray[np.float64]:
    """The 3x4 camera matrix ``P = K [R | t]``.

    Parameters
    ----------
    intrinsics : (3, 3) array_like
        K.
    rotation : (3, 3) array_like, optional
        R, world to camera (default I); must be a rotation.
    translation : (3,) array_like, optional
        t, world origin in camera coordinates (default 0).

    Returns
    -------
    (3, 4) ndarray of float64
        ``[u w, v w, w]^T = P [X, Y, Z, 1]^T``.

    Examples
    --------
    >>> camera_matrix(np.eye(3), None, [0, 0, 5]).tolist()
    [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 5.0]]
    """
    k = check_camera_matrix(intrinsics, "intrinsics")
    r, t = _pose(rotation, translation)
    return k @ np.hstack([r, t[:, None]])


def to_camera_frame(
    points: ArrayLike, rotation: ArrayLike | None = None, translation: ArrayLike | None = None
) -> NDArray[np.float64]:
    """World points in camera coordinates: ``X_c = R X + t``.

    Parameters
    ----------
    points : (N, 3) array_like
        World points.
    rotation, translation
        As in `camera_matrix`.

    Returns
    -------
    (N, 3) ndarray of float64

    Examples
    --------
    >>> to_camera_frame([[1.0, 2.0, 3.0]], None, [0, 0, 1]).tolist()
    [[1.0, 2.0, 4.0]]
    """
    p = _points3(points)
    r, t = _pose(rotation, translation)
    return p @ r.T + t


def project_points(
    points: ArrayLike,
    intrinsics: ArrayLike,
    rotation: ArrayLike | None = None,
    translation: ArrayLike | None = None,
    *,
    model: str = "perspective",
    reference: ArrayLike | None = None,
    behind: str = "nan",
) -> NDArray[np.float64]:
    """Image points of 3-D points under one of four camera models.

    Parameters
    ----------
    points : (N, 3) array_like
        World points (X, Y, Z).
    intrinsics : (3, 3) array_like
        K; applied to the normalised coordinates (x, y) of every model as
        ``u = fx x + s y + cx``, ``v = fy y + cy``.
    rotation, translation
        World to camera, as in `camera_matrix`.
    model : {"perspective", "orthographic", "scaled_orthographic", "para_perspective"}
        See Notes.
    reference : (3,) array_like, optional
        The reference point (camera coordinates) of the affine models; default the
        centroid of the points in camera coordinates.
    behind : {"nan", "raise", "keep"}, optional
        Perspective only: points with Z_c <= 0 (behind or on the camera's plane) get
        NaN, raise `cvref.DegenerateInputError` naming them, or are divided anyway
        (mirrored; Z_c = 0 gives inf or NaN).

    Returns
    -------
    (N, 2) ndarray of float64
        (u, v) in pixels.

    Raises
    ------
    DegenerateInputError
        If a point is behind the camera and `behind` is "raise", or the reference
        depth of an affine model is <= 0.

    Notes
    -----
    With camera coordinates ``(X, Y, Z) = R P + t`` and reference ``(X0, Y0, Z0)``:

    ====================  =========================================================
    model                 normalised (x, y)
    ====================  =========================================================
    perspective           ``(X / Z, Y / Z)``
    orthographic          ``(X, Y)`` (K's focal lengths are pixels per world unit)
    scaled_orthographic   ``(X / Z0, Y / Z0)`` (weak perspective: one depth for all)
    para_perspective      ``(X / Z0 - X0 (Z - Z0) / Z0^2, Y / Z0 - Y0 (Z - Z0) / Z0^2)``
                          (parallel projection along the direction of the reference
                          point onto Z = Z0, then perspective)
    ====================  =========================================================

    The affine models are the first-order approximations of the perspective one
    about the reference point: para-perspective agrees with it to first order in
    ``(Z - Z0) / Z0`` and in the offsets from the reference, scaled orthographic
    only at the optical axis.

    Examples
    --------
    >>> K = np.array([[100.0, 0, 50], [0, 100, 40], [0, 0, 1]])
    >>> project_points([[1.0, 0.0, 2.0], [0.0, 0.0, -1.0]], K).tolist()
    [[100.0, 40.0], [nan, nan]]
    """
    k = check_camera_matrix(intrinsics, "intrinsics")
    check_choice(model, "model", PROJECTIONS)
    check_choice(behind, "behind", ("nan", "raise", "keep"))
    pc = to_camera_frame(points, rotation, translation)
    x_c, y_c, z_c = pc[:, 0], pc[:, 1], pc[:, 2]
    if model == "perspective":
        back = z_c <= 0
        if behind == "raise" and back.any():
            idx = np.flatnonzero(back)
            listed = ", ".join(f"{i} (Z_c = {z_c[i]:g})" for i in idx[:5])
            raise DegenerateInputError(
                f"{idx.size} point(s) behind the camera (Z_c <= 0): {listed}; "
                "use behind='nan' to mark them instead"
            )
        with np.errstate(divide="ignore", invalid="ignore"):
            x, y = x_c / z_c, y_c / z_c
        if behind == "nan":
            x, y = np.where(back, np.nan, x), np.where(back, np.nan, y)
    elif model == "orthographic":
        x, y = x_c, y_c
    else:
        if reference is None:
            if pc.shape[0] == 0:
                raise ShapeError("points must not be empty without a reference point")
            ref = pc.mean(axis=0)
        else:
            ref = _points3(np.reshape(check_array(reference, "reference"), (1, -1)), "reference")[0]
        x0, y0, z0 = ref
        if not z0 > 0:
            raise DegenerateInputError(
                f"the reference depth Z0 must be > 0 (in front of the camera), got {z0:g}"
            )
        if model == "scaled_orthographic":
            x, y = x_c / z0, y_c / z0
        else:
            x = x_c / z0 - x0 * (z_c - z0) / z0**2
            y = y_c / z0 - y0 * (z_c - z0) / z0**2
    return np.stack([k[0, 0] * x + k[0, 1] * y + k[0, 2], k[1, 1] * y + k[1, 2]], axis=-1)


def back_project(
    points: ArrayLike,
    depth: ArrayLike,
    intrinsics: ArrayLike,
    rotation: ArrayLike | None = None,
    translation: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """World points seen at image points at known depths (inverse of perspective projection).

    Parameters
    ----------
    points : (N, 2) array_like
        (u, v) in pixels.
    depth : float or (N,) array_like
        Z_c of each point in the camera frame, > 0.
    intrinsics, rotation, translation
        As in `project_points`.

    Returns
    -------
    (N, 3) ndarray of float64
        ``R^T (Z_c K^-1 [u, v, 1] - t)``.

    Examples
    --------
    >>> K = np.array([[100.0, 0, 50], [0, 100, 40], [0, 0, 1]])
    >>> back_project([[100.0, 40.0]], 2.0, K).tolist()
    [[1.0, 0.0, 2.0]]
    """
    p = check_points(points)
    z = check_array(depth, "depth").astype(np.float64)
    z = np.broadcast_to(z.reshape(-1) if z.ndim else z, (p.shape[0],))
    if not np.all(np.isfinite(z)) or np.any(z <= 0):
        raise ValueError(f"depth must be finite and > 0, got {np.asarray(depth).tolist()}")
    k = check_camera_matrix(intrinsics, "intrinsics")
    r, t = _pose(rotation, translation)
    y = (p[:, 1] - k[1, 2]) / k[1, 1]
    x = (p[:, 0] - k[0, 2] - k[0, 1] * y) / k[0, 0]
    pc = np.stack([x * z, y * z, z], axis=-1)
    return (pc - t) @ r
