"""Affine, similarity and rigid transforms from point correspondences."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import DegenerateInputError, ShapeError
from cvref._core.validate import check_array
from cvref.estimation._common import check_pair, require_spread, residuals
from cvref.geometry import Transform

__all__ = ["affine_from_points", "estimate_affine", "estimate_rigid", "estimate_similarity"]


def _result(
    matrix: NDArray[np.float64],
    kind: str,
    src: NDArray[np.float64],
    dst: NDArray[np.float64],
    return_residuals: bool,
) -> Transform | tuple[Transform, NDArray[np.float64]]:
    t = Transform(matrix, kind)
    if return_residuals:
        return t, residuals(t.matrix, src, dst)
    return t


def affine_from_points(src: ArrayLike, dst: ArrayLike) -> Transform:
    """The affine transform mapping exactly 3 points onto 3 points.

    Solves the course's 6x6 linear system: for each pair
    ``[x y 1 0 0 0] a = u`` and ``[0 0 0 x y 1] a = v`` with
    ``a = (a11, a12, b1, a21, a22, b2)``.

    Parameters
    ----------
    src, dst : (3, 2) array_like
        Corresponding points (x, y); (3, 3) homogeneous rows are accepted too.

    Returns
    -------
    Transform
        Kind "affine": ``u = a11 x + a12 y + b1``, ``v = a21 x + a22 y + b2``.

    Raises
    ------
    DegenerateInputError
        If there are not exactly 3 pairs, or the source points are collinear or
        repeated (the system is singular): the message names the points.

    Notes
    -----
    Convention: x is the column and y the row; the matrix maps src to dst and acts
    on (x, y, 1)^T. Destination points on a line are allowed (the map is then a
    projection onto that line). ``cv2.getAffineTransform`` solves the same system
    from float32 points and returns zeros, not an error, for collinear points.

    Examples
    --------
    The course's worked example:

    >>> t = affine_from_points([[18, 47], [15, 100], [178, 6]], [[48, 50], [48, 100], [212, 50]])
    >>> np.round(t.matrix, 6).tolist()
    [[1.040086, 0.058873, 26.511428], [0.245303, 0.957281, 0.592318], [0.0, 0.0, 1.0]]
    """
    p, q = check_pair(src, dst, 3, "an affine transform from points", exactly=True)
    require_spread(p, "src", "an affine transform")
    a = np.zeros((6, 6))
    b = np.empty(6)
    a[0::2, 0:2] = p
    a[0::2, 2] = 1.0
    a[1::2, 3:5] = p
    a[1::2, 5] = 1.0
    b[0::2], b[1::2] = q[:, 0], q[:, 1]
    sol = np.linalg.solve(a, b)
    return Transform(np.vstack([sol.reshape(2, 3), [0.0, 0.0, 1.0]]), "affine")


def _weights(weights: ArrayLike | None, n: int) -> NDArray[np.float64] | None:
    if weights is None:
        return None
    w = check_array(weights, "weights", ndim=1).astype(np.float64)
    if w.shape != (n,):
        raise ShapeError(f"weights must have one value per point, shape ({n},), got {w.shape}")
    if not np.all(np.isfinite(w)) or np.any(w < 0) or not np.any(w > 0):
        raise ValueError("weights must be finite, >= 0 and not all 0")
    return w


def estimate_affine(
    src: ArrayLike,
    dst: ArrayLike,
    *,
    weights: ArrayLike | None = None,
    return_residuals: bool = False,
) -> Transform | tuple[Transform, NDArray[np.float64]]:
    """The least-squares affine transform from N >= 3 correspondences.

    Minimises ``sum_i w_i |A p_i + b - q_i|^2`` (ordinary least squares on the
    destination coordinates).

    Parameters
    ----------
    src, dst : (N, 2) array_like
        Corresponding points (x, y), N >= 3; (N, 3) homogeneous rows are accepted.
    weights : (N,) array_like, optional
        Non-negative weight of each pair (a zero weight drops the pair).
    return_residuals : bool
        Also return the distances ``|M p_i - q_i|``.

    Returns
    -------
    Transform or (Transform, (N,) ndarray of float64)
        Kind "affine".

    Raises
    ------
    DegenerateInputError
        If N < 3 or the (weighted) source points are collinear.

    Notes
    -----
    The solution is computed on centred coordinates by an SVD-based least-squares
    solve; it does not depend on the order of the points. ``cv2.estimateAffine2D``
    refines to this solution on its RANSAC inliers (from float32 points);
    ``skimage.transform.AffineTransform`` minimises a total-least-squares criterion
    instead (differences of about 1e-3 px on noisy data).

    Examples
    --------
    >>> src = [[0, 0], [1, 0], [0, 1], [1, 1]]
    >>> dst = [[1, 1], [3, 1], [1, 2], [3, 2]]
    >>> estimate_affine(src, dst).matrix.tolist()
    [[2.0, 0.0, 1.0], [0.0, 1.0, 1.0], [0.0, 0.0, 1.0]]
    """
    p, q = check_pair(src, dst, 3, "an affine transform")
    w = _weights(weights, p.shape[0])
    keep = slice(None) if w is None else w > 0
    require_spread(p[keep], "src", "an affine transform")
    sw = np.ones(p.shape[0]) if w is None else np.sqrt(w)
    mp = np.average(p, axis=0, weights=None if w is None else w)
    mq = np.average(q, axis=0, weights=None if w is None else w)
    pc = (p - mp) * sw[:, None]
    qc = (q - mq) * sw[:, None]
    lin = np.linalg.lstsq(pc, qc, rcond=None)[0].T
    m = np.eye(3)
    m[:2, :2] = lin
    m[:2, 2] = mq - lin @ mp
    return _result(m, "affine", p, q, return_residuals)


def _umeyama(
    p: NDArray[np.float64], q: NDArray[np.float64], with_scale: bool, what: str
) -> NDArray[np.float64]:
    mp, mq = p.mean(axis=0), q.mean(axis=0)
    pc, qc = p - mp, q - mq
    var = float(np.sum(pc * pc)) / p.shape[0]
    if var == 0:
        raise DegenerateInputError(
            f"all {p.shape[0]} src points coincide at {p[0].tolist()}; a {what} needs at least "
            "two distinct source points"
        )
    a = qc.T @ pc / p.shape[0]
    u, s, vt = np.linalg.svd(a)
    d = np.ones(2)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        d[1] = -1.0
    r = (u * d) @ vt
    k = float(s @ d) / var if with_scale else 1.0
    if with_scale and not k > 1e-12 * max(1.0, float(np.abs(q).max())):
        raise DegenerateInputError(
            f"the dst points coincide at {q[0].tolist()} (or do not correlate with src): "
            "the similarity would have scale 0"
        )
    m = np.eye(3)
    m[:2, :2] = k * r
    m[:2, 2] = mq - k * r @ mp
    return m


def estimate_similarity(
    src: ArrayLike,
    dst: ArrayLike,
    *,
    scale: bool = True,
    return_residuals: bool = False,
) -> Transform | tuple[Transform, NDArray[np.float64]]:
    """The least-squares similarity (or, with ``scale=False``, rigid) transform.

    Umeyama's closed form: minimises ``sum_i |s R p_i + t - q_i|^2`` over rotations
    R (never reflections), the scale s > 0 and the translation t.

    Parameters
    ----------
    src, dst : (N, 2) array_like
        Corresponding points (x, y), N >= 2.
    scale : bool
        Estimate the scale (similarity, 4 degrees of freedom); False fixes s = 1
        (rigid, 3 degrees of freedom).
    return_residuals : bool
        Also return the distances ``|M p_i - q_i|``.

    Returns
    -------
    Transform or (Transform, (N,) ndarray of float64)
        Kind "similarity" or "rigid": ``[[s c, -s n, tx], [s n, s c, ty], [0, 0, 1]]``
        with c = cos(theta), n = sin(theta).

    Raises
    ------
    DegenerateInputError
        If N < 2, the source points coincide, or (similarity) the destination points
        coincide.

    Notes
    -----
    Equals ``skimage.transform.SimilarityTransform`` / ``EuclideanTransform``
    estimation (same closed form) and the 4-parameter least squares that
    ``cv2.estimateAffinePartial2D`` refines to on its inliers (from float32 points).
    The scale is ``trace(S D) / var(src)`` (Umeyama 1991, eq. 42).

    References
    ----------
    .. [1] S. Umeyama, "Least-squares estimation of transformation parameters between
       two point patterns", IEEE TPAMI 13(4), 1991.

    Examples
    --------
    >>> t = estimate_similarity([[0, 0], [1, 0]], [[1, 1], [1, 3]])
    >>> np.round(t.matrix, 12).tolist()
    [[0.0, -2.0, 1.0], [2.0, 0.0, 1.0], [0.0, 0.0, 1.0]]
    """
    what = "similarity" if scale else "rigid transform"
    p, q = check_pair(src, dst, 2, f"a {what}")
    m = _umeyama(p, q, scale, what)
    return _result(m, "similarity" if scale else "rigid", p, q, return_residuals)


def estimate_rigid(
    src: ArrayLike, dst: ArrayLike, *, return_residuals: bool = False
) -> Transform | tuple[Transform, NDArray[np.float64]]:
    """The least-squares rigid (Euclidean) transform: rotation and translation.

    Same as ``estimate_similarity(src, dst, scale=False)``.

    Parameters
    ----------
    src, dst : (N, 2) array_like
        Corresponding points (x, y), N >= 2.
    return_residuals : bool
        Also return the distances ``|M p_i - q_i|``.

    Returns
    -------
    Transform or (Transform, (N,) ndarray of float64)
        Kind "rigid".

    Raises
    ------
    DegenerateInputError
        If N < 2 or the source points coincide.

    Examples
    --------
    >>> t = estimate_rigid([[0, 0], [2, 0]], [[5, 5], [5, 7]])
    >>> np.round(t.matrix, 12).tolist()
    [[0.0, -1.0, 5.0], [1.0, 0.0, 5.0], [0.0, 0.0, 1.0]]
    """
    return estimate_similarity(src, dst, scale=False, return_residuals=return_residuals)
