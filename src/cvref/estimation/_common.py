"""Validation and degeneracy tests shared by the estimators."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import DegenerateInputError, ShapeError
from cvref._core.validate import check_array

__all__ = ["check_pair", "collinear", "first_duplicate", "reprojection_residuals", "residuals"]

#: Relative size below which a singular value counts as zero (points on a line).
COLLINEAR_RTOL = 1e-10


def _points(points: ArrayLike, name: str) -> NDArray[np.float64]:
    arr = check_array(points, name, ndim=2, allow_empty=True)
    if arr.dtype == np.bool_:
        raise TypeError(f"{name} must hold numbers, got bool")
    if arr.shape[1:] not in ((2,), (3,)):
        raise ShapeError(
            f"{name} must be (N, 2) as (x, y) or (N, 3) homogeneous (x, y, w), got shape "
            f"{arr.shape}"
        )
    pts = arr.astype(np.float64, order="C")
    if not np.all(np.isfinite(pts)):
        k = int(np.flatnonzero(~np.isfinite(pts).all(axis=1))[0])
        raise ValueError(f"{name} must be finite, point {k} is {arr[k].tolist()}")
    if pts.shape[1] == 3:
        w = pts[:, 2]
        if np.any(w == 0):
            k = int(np.flatnonzero(w == 0)[0])
            raise DegenerateInputError(
                f"{name}[{k}] = {pts[k].tolist()} is a point at infinity (w = 0); a finite "
                "correspondence is needed: drop it or give its image-plane position"
            )
        pts = pts[:, :2] / w[:, None]
    return pts


def check_pair(
    src: ArrayLike, dst: ArrayLike, need: int, what: str, *, exactly: bool = False
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(N, 2) float64 copies of `src` and `dst` after the checks every estimator makes.

    Raises
    ------
    ShapeError
        If the shapes are wrong or the counts differ.
    DegenerateInputError
        If there are fewer than `need` pairs (or not exactly `need` with `exactly`),
        or a point is at infinity.
    """
    p, q = _points(src, "src"), _points(dst, "dst")
    if p.shape[0] != q.shape[0]:
        raise ShapeError(
            f"src and dst must hold the same number of points, got {p.shape[0]} and {q.shape[0]}"
        )
    n = p.shape[0]
    if (exactly and n != need) or n < need:
        want = f"exactly {need}" if exactly else f"at least {need}"
        raise DegenerateInputError(
            f"{what} needs {want} point correspondences, got {n}"
            + ("" if exactly else f"; add {need - n} more")
        )
    return p, q


def first_duplicate(points: NDArray[np.float64]) -> tuple[int, int] | None:
    """Indices (i, j), i < j, of a pair of identical points, or None."""
    order = np.lexsort((points[:, 1], points[:, 0]))
    s = points[order]
    same = np.flatnonzero(np.all(s[1:] == s[:-1], axis=1))
    if same.size == 0:
        return None
    k = int(same[0])
    i, j = sorted((int(order[k]), int(order[k + 1])))
    return i, j


def collinear(points: NDArray[np.float64]) -> bool:
    """Whether all points lie on one line (or coincide), to a relative 1e-10."""
    c = points - points.mean(axis=0)
    s = np.sqrt(np.maximum(np.linalg.eigvalsh(c.T @ c), 0.0))  # singular values of c
    return bool(s[-1] == 0 or s[0] <= COLLINEAR_RTOL * s[-1])


def require_spread(points: NDArray[np.float64], name: str, what: str) -> None:
    """Raise DegenerateInputError naming duplicates or a common line."""
    dup = first_duplicate(points) if points.shape[0] <= 4 else None
    if dup is not None:
        i, j = dup
        raise DegenerateInputError(
            f"{name}[{i}] and {name}[{j}] are the same point {points[i].tolist()}; {what} needs "
            "distinct points"
        )
    if collinear(points):
        detail = (
            f"all {points.shape[0]} {name} points coincide at {points[0].tolist()}"
            if np.all(points == points[0])
            else f"the {points.shape[0]} {name} points lie on one line"
        )
        raise DegenerateInputError(
            f"{detail}; {what} is not determined by collinear points: add a point off the line"
        )


def reprojection_residuals(matrix: ArrayLike, src: ArrayLike, dst: ArrayLike) -> NDArray:
    """Euclidean distances ``|M(src_i) - dst_i|`` (inf for a point mapped to infinity).

    Parameters
    ----------
    matrix : (2, 3), (3, 3) or (B, 3, 3) array_like
        Maps src to dst (a 2x3 is affine); a stack gives one row of residuals per
        matrix.
    src, dst : (N, 2) array_like
        Corresponding points (or (N, 3) homogeneous).

    Returns
    -------
    (N,) or (B, N) ndarray of float64

    Raises
    ------
    ShapeError
        If `matrix` or the points have the wrong shape, or their counts differ.
    ValueError
        If a matrix entry or a point is not finite.

    Examples
    --------
    >>> reprojection_residuals([[1, 0, 1], [0, 1, 0]], [[0, 0], [2, 2]], [[1, 0], [3, 5]]).tolist()
    [0.0, 3.0]
    """
    p, q = check_pair(src, dst, 0, "reprojection_residuals")
    m = check_array(matrix, "matrix", ndim=(2, 3))
    if m.shape == (2, 3):
        m = np.vstack([m, [0.0, 0.0, 1.0]])
    if m.shape[-2:] != (3, 3):
        raise ShapeError(f"matrix must be (2, 3), (3, 3) or (B, 3, 3), got shape {m.shape}")
    if not np.all(np.isfinite(m)):
        raise ValueError("matrix must be finite, got an entry that is NaN or infinite")
    return residuals(m, p, q)


def residuals(
    matrix: NDArray[np.float64], p: NDArray[np.float64], q: NDArray[np.float64]
) -> NDArray[np.float64]:
    """`reprojection_residuals` of checked (3, 3) or (B, 3, 3) matrices and (N, 2) points."""
    m = np.asarray(matrix, dtype=np.float64)[..., None]  # each entry against all points
    x, y = p[:, 0], p[:, 1]
    u = m[..., 0, 0, :] * x + m[..., 0, 1, :] * y + m[..., 0, 2, :]
    v = m[..., 1, 0, :] * x + m[..., 1, 1, :] * y + m[..., 1, 2, :]
    w = m[..., 2, 0, :] * x + m[..., 2, 1, :] * y + m[..., 2, 2, :]
    far = w == 0
    safe = np.where(far, 1.0, w)
    out = np.hypot(u / safe - q[:, 0], v / safe - q[:, 1])
    out[far] = np.inf
    return out
