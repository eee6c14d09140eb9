"""Homographies: exact from 4 pairs, normalised DLT from N, reprojection refinement."""

from __future__ import annotations

import itertools
import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import DegenerateInputError
from cvref.estimation._common import check_pair, reprojection_residuals, require_spread
from cvref.geometry import Transform

__all__ = ["estimate_homography", "homography_from_points"]

#: Relative size of the second-smallest eigenvalue of the DLT normal matrix below
#: which the homography is not determined by the points.
_NULLITY_RTOL = 1e-13


def normalise(points: NDArray[np.float64], name: str) -> tuple[NDArray, NDArray]:
    """Hartley's isotropic normalisation: (T, T(points)), mean distance sqrt(2)."""
    c = points.mean(axis=0)
    d = points - c
    mean_dist = float(np.mean(np.hypot(d[:, 0], d[:, 1])))
    if not mean_dist > 0:
        raise DegenerateInputError(
            f"all {name} points coincide at {points[0].tolist()}: the normalisation is singular"
        )
    s = math.sqrt(2.0) / mean_dist
    t = np.array([[s, 0.0, -s * c[0]], [0.0, s, -s * c[1]], [0.0, 0.0, 1.0]])
    return t, d * s


def normal_matrix(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
    """``A^T A`` of the DLT rows ``[x y 1 0 0 0 -ux -uy -u]``, ``[0 0 0 x y 1 -vx -vy -v]``."""
    pp = np.empty((p.shape[0], 3))
    pp[:, :2] = p
    pp[:, 2] = 1.0
    u, v = q[:, 0], q[:, 1]
    cols = np.concatenate([pp, pp * u[:, None], pp * v[:, None], pp * (u * u + v * v)[:, None]], 1)
    g = pp.T @ cols  # (3, 12): P^T P, P^T u P, P^T v P, P^T (u^2 + v^2) P
    m = np.zeros((9, 9))
    m[0:3, 0:3] = m[3:6, 3:6] = g[:, 0:3]
    m[0:3, 6:9] = -g[:, 3:6]
    m[3:6, 6:9] = -g[:, 6:9]
    m[6:9, 0:3] = m[0:3, 6:9].T
    m[6:9, 3:6] = m[3:6, 6:9].T
    m[6:9, 6:9] = g[:, 9:12]
    return m


def scaled(h: NDArray[np.float64]) -> NDArray[np.float64]:
    """`h` divided by h33, or by its Frobenius norm (largest entry positive) if h33 ~ 0."""
    if abs(h[2, 2]) > 1e-12 * np.abs(h).max():
        return h / h[2, 2]
    h = h / np.linalg.norm(h)
    return h if h.flat[np.argmax(np.abs(h))] > 0 else -h


def dlt_normalised(pn: NDArray[np.float64], qn: NDArray[np.float64]) -> NDArray[np.float64]:
    """The DLT solution (smallest eigenvector of A^T A) of normalised points, unscaled."""
    vals, vecs = np.linalg.eigh(normal_matrix(pn, qn))
    if vals[1] <= _NULLITY_RTOL * vals[-1]:
        raise DegenerateInputError(
            f"the {pn.shape[0]} correspondences do not determine a homography (a whole family "
            "fits them): too many points on one line, or repeated points"
        )
    return vecs[:, 0].reshape(3, 3)


def dlt(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
    """Normalised DLT (Hartley normalisation, smallest eigenvector of A^T A), unscaled."""
    tp, pn = normalise(p, "src")
    tq, qn = normalise(q, "dst")
    return np.linalg.solve(tq, dlt_normalised(pn, qn) @ tp)


def refine(
    h: NDArray[np.float64],
    p: NDArray[np.float64],
    q: NDArray[np.float64],
    *,
    max_iters: int = 50,
) -> tuple[NDArray[np.float64], bool]:
    """Levenberg-Marquardt on the forward reprojection error ``sum |H(p_i) - q_i|^2``.

    Works in Hartley-normalised coordinates (the destination scaling is isotropic,
    so the minimiser is the pixel-space one). Returns (H, converged).
    """
    tp, pn = normalise(p, "src")
    tq, qn = normalise(q, "dst")
    g, ok = refine_normalised(tq @ h @ np.linalg.inv(tp), pn, qn, max_iters=max_iters)
    return np.linalg.solve(tq, g @ tp), ok


def refine_normalised(
    g: NDArray[np.float64], pn: NDArray[np.float64], qn: NDArray[np.float64], *, max_iters: int
) -> tuple[NDArray[np.float64], bool]:
    """:func:`refine` on normalised points, with ``h33 = 1`` as the gauge."""
    if abs(g[2, 2]) < 1e-8 * np.abs(g).max():
        return g, False  # the centroid maps near infinity: leave the DLT alone
    x = (g / g[2, 2]).reshape(-1)[:8].copy()
    px, py = pn[:, 0], pn[:, 1]
    n = px.shape[0]
    cols = np.empty((n, 12))

    def residuals(x: NDArray) -> tuple[NDArray, NDArray, NDArray, NDArray, NDArray]:
        w = x[6] * px + x[7] * py + 1.0
        with np.errstate(divide="ignore", invalid="ignore"):
            iw = 1.0 / w
            xp = (x[0] * px + x[1] * py + x[2]) * iw
            yp = (x[3] * px + x[4] * py + x[5]) * iw
        return xp, yp, xp - qn[:, 0], yp - qn[:, 1], iw

    def cost(rx: NDArray, ry: NDArray) -> float:
        c = float(rx @ rx + ry @ ry)
        return c if math.isfinite(c) else math.inf

    xp, yp, rx, ry, iw = residuals(x)
    c0 = cost(rx, ry)
    lam = 1e-3
    converged = False
    for _ in range(max_iters):
        if c0 == 0:
            converged = True
            break
        qv = cols[:, 0:3]
        np.multiply(px, iw, out=cols[:, 0])
        np.multiply(py, iw, out=cols[:, 1])
        cols[:, 2] = iw
        q2 = cols[:, 0:2]
        np.multiply(q2, xp[:, None], out=cols[:, 3:5])
        np.multiply(q2, yp[:, None], out=cols[:, 5:7])
        np.multiply(q2, (xp * xp + yp * yp)[:, None], out=cols[:, 7:9])
        cols[:, 9] = rx
        cols[:, 10] = ry
        cols[:, 11] = xp * rx + yp * ry
        gm = qv.T @ cols  # (3, 12)
        jtj = np.zeros((8, 8))
        jtj[0:3, 0:3] = jtj[3:6, 3:6] = gm[:, 0:3]
        jtj[0:3, 6:8] = -gm[:, 3:5]
        jtj[3:6, 6:8] = -gm[:, 5:7]
        jtj[6:8, 0:3] = jtj[0:3, 6:8].T
        jtj[6:8, 3:6] = jtj[3:6, 6:8].T
        jtj[6:8, 6:8] = gm[:2, 7:9]
        jtr = np.concatenate([gm[:, 9], gm[:, 10], -gm[:2, 11]])
        improved = False
        for _ in range(20):
            a = jtj + lam * np.diag(np.diag(jtj))
            try:
                step = np.linalg.solve(a, -jtr)
            except np.linalg.LinAlgError:
                lam *= 10
                continue
            xn = x + step
            xpn, ypn, rxn, ryn, iwn = residuals(xn)
            c1 = cost(rxn, ryn)
            if c1 <= c0:
                improved = True
                break
            lam *= 10
        if not improved:
            converged = True  # no step lowers the cost: at the minimum to rounding
            break
        small = float(np.abs(step).max()) <= 1e-13 * max(1.0, float(np.abs(x).max()))
        done = small or c0 - c1 <= 1e-15 * c0
        x, xp, yp, rx, ry, iw, c0 = xn, xpn, ypn, rxn, ryn, iwn, c1
        lam = max(lam / 10, 1e-12)
        if done:
            converged = True
            break
    return np.append(x, 1.0).reshape(3, 3), converged


def homography_from_points(src: ArrayLike, dst: ArrayLike) -> Transform:
    """The homography mapping exactly 4 points onto 4 points.

    Parameters
    ----------
    src, dst : (4, 2) array_like
        Corresponding points (x, y), no three of either set on one line.

    Returns
    -------
    Transform
        Kind "projective", scaled so that ``H[2, 2] = 1`` (or to unit Frobenius norm
        when H[2, 2] is 0, i.e. the origin maps to infinity).

    Raises
    ------
    DegenerateInputError
        If there are not exactly 4 pairs, or three points of src or of dst are
        collinear (the message names them).

    Notes
    -----
    The 8x9 DLT system (rows ``[x y 1 0 0 0 -ux -uy -u]``, ``[0 0 0 x y 1 -vx -vy
    -v]``) on Hartley-normalised points; its null vector is H. The course's 8x8
    system with ``h33 = 1`` gives the same matrix when h33 is not 0.
    ``cv2.getPerspectiveTransform`` solves that 8x8 system from float32 points.

    Examples
    --------
    >>> s = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> t = homography_from_points(s, [[0, 0], [2, 0], [2, 2], [0, 2]])
    >>> np.round(t.matrix, 12).tolist()
    [[2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]]
    """
    p, q = check_pair(src, dst, 4, "a homography from points", exactly=True)
    for pts, name in ((p, "src"), (q, "dst")):
        require_spread(pts, name, "a homography")
        for tri in itertools.combinations(range(4), 3):
            a, b, c = pts[list(tri)]
            d1, d2 = b - a, c - a
            cross = abs(d1[0] * d2[1] - d1[1] * d2[0])
            if cross <= 1e-10 * float(np.hypot(*d1) * np.hypot(*d2)):
                i, j, k = tri
                raise DegenerateInputError(
                    f"{name}[{i}], {name}[{j}] and {name}[{k}] are collinear "
                    f"({pts[list(tri)].tolist()}): a homography needs 4 points, no 3 on a line"
                )
    return Transform(scaled(dlt(p, q)), "projective")


def estimate_homography(
    src: ArrayLike,
    dst: ArrayLike,
    *,
    refine_error: bool = True,
    return_residuals: bool = False,
) -> Transform | tuple[Transform, NDArray[np.float64]]:
    """The homography from N >= 4 correspondences: normalised DLT, then refinement.

    Parameters
    ----------
    src, dst : (N, 2) array_like
        Corresponding points (x, y), N >= 4; (N, 3) homogeneous rows are accepted.
    refine_error : bool
        After the DLT, minimise the sum of squared forward reprojection errors
        ``sum |H(p_i) - q_i|^2`` by Levenberg-Marquardt (the one-image "gold
        standard"). False returns the algebraic (DLT) solution.
    return_residuals : bool
        Also return the distances ``|H(p_i) - q_i|``.

    Returns
    -------
    Transform or (Transform, (N,) ndarray of float64)
        Kind "projective", ``H[2, 2] = 1`` unless it is 0 (then unit Frobenius norm).

    Raises
    ------
    DegenerateInputError
        If N < 4, a point set is collinear or coincident (singular normalisation),
        or the points leave a family of homographies (nullity above 1).

    Notes
    -----
    The DLT is Hartley's: each point set is centred and scaled isotropically to a
    mean distance of sqrt(2); H is the eigenvector of the smallest eigenvalue of
    the 9x9 ``A^T A``, de-normalised. ``cv2.findHomography`` scales each axis by its
    mean absolute deviation instead and always refines (10 Levenberg-Marquardt
    iterations from float32 points); both reach the same refined optimum (measured
    within 1.4e-5 px). ``skimage.transform.ProjectiveTransform`` returns an
    (RMS-normalised) algebraic solution without refinement, up to 0.25 px away on
    noisy data. The result does not depend on the order of the points.

    Examples
    --------
    >>> src = [[0, 0], [4, 0], [4, 4], [0, 4], [2, 2]]
    >>> dst = [[p[0] / (1 + p[0] / 8), p[1] / (1 + p[0] / 8)] for p in src]
    >>> t = estimate_homography(src, dst)
    >>> np.round(t.matrix, 9).tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.125, 0.0, 1.0]]
    """
    p, q = check_pair(src, dst, 4, "a homography")
    require_spread(p, "src", "a homography")
    require_spread(q, "dst", "a homography")
    tp, pn = normalise(p, "src")
    tq, qn = normalise(q, "dst")
    g = dlt_normalised(pn, qn)
    if refine_error and p.shape[0] > 4:
        g, _ = refine_normalised(g, pn, qn, max_iters=50)
    t = Transform(scaled(np.linalg.solve(tq, g @ tp)), "projective")
    if return_residuals:
        return t, reprojection_residuals(t.matrix, p, q)
    return t
