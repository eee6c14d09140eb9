"""OpenCV 5.1 transform estimation: ``estimateAffine2D``, ``estimateAffinePartial2D``,
``findHomography`` (0, RANSAC, LMEDS), ``perspectiveTransform`` and ``transform``.

Reproduces OpenCV's classic robust framework (spec ``estimation-camera.md`` §3-5,
§14), so that the inlier masks are OpenCV's:

- points are converted to float32 first; sampling checks and inlier tests use the
  float32 values, errors are evaluated in float32 with the model cast to float32 and
  a point is an inlier when ``err^2 <= float32(thr^2)``;
- a fresh multiply-with-carry generator seeded with ``2^64 - 1`` in every call (so
  results are deterministic but depend on the point order); samples redraw repeated
  indices, then the whole sample is checked (the last point against every pair of the
  others for collinearity; for homographies also the orientation of 4 triples);
- the best model changes only on strictly more inliers; the trial count is OpenCV's
  ``RANSACUpdateNumIters``; LMEDS keeps the smallest upper median of the squared
  errors and classifies with ``sigma = 2.5 * 1.4826 * (1 + 5 / (N - m)) sqrt(median)``;
- minimal solvers: 3-point Cramer affine, 2-point similarity, the homography DLT with
  per-axis mean-absolute-deviation normalisation and the eigenvector of ``L^T L``.

Refinement (OpenCV's LevMarq, replayed; black-box probes, see
``docs/oracle-notes/opencv-levmarq.md``): on the inliers, starting from the RANSAC/LMEDS
model (affine; probed with ``refineIters = 0, 1``) or from the DLT of the inliers (H,
all 9 entries, h33 not fixed), on the forward reprojection residuals:

- step ``v = -(J^T J + lam diag(J^T J))^-1 J^T r`` with ``lam = 1e-4`` at the start
  (refineIters = 1 matches to the noise floor below; the closed-form least squares is
  7e-4 px typical, 7e-3 px at most away there); after an accepted step (the cost lower)
  ``lam * max(1/3, 1 - (2 rho - 1)^3)`` (Nielsen; ``lam / 3`` for the ``rho > 0.94`` of
  nearly every step seen, closer to OpenCV than ``lam / 3`` in the one case with
  ``rho ~ 0.87``), ``lam * 2, 4, 8...`` after a rejected one (not probed);
- geodesic acceleration: ``a = -(J^T J + lam D)^-1 J^T c`` with ``c`` half the second
  directional derivative of ``r`` along ``v``, and the step ``v + a / 2`` (a quarter of
  Transtrum's correction: OpenCV's finite difference with step 1e-4 gives this weight on
  the affine models, where its only content is rounding noise, fitted to 1e-3). The
  derivative is analytic here: OpenCV's difference amplifies rounding by 1e8, so its
  models carry ~1e-7 relative noise (up to ~1e-5 px typical, at the grid corners)
  that no replay without its exact rounding reproduces. The acceleration is dropped
  when ``2 |a| > 0.75 |v|`` (never reached here; OpenCV's test and ratio not probed);
- stop after an accepted step lowering the cost by less than 1e-6 relative (1e-6 fits
  best; 3e-7 or 3e-6 raise the 90th percentile 1.1-5x), or after 10 iterations
  (``refineIters``), rejected ones counted; then ``H /= h33``.

Remaining differences (findHomography; grid positions over the image): median 7e-6 px,
up to 1e-4 to 8e-4 px with 8-12 points, where OpenCV stops one step before the replay
(a last, tiny step it does not take; its finite-difference noise, deciding the
acceleration test, is the likely cause). estimateAffine2D returns the pre-refinement mask;
findHomography (5.x) recomputes the mask on all points with the final matrix (method 0 too).

Not emulated (an error instead): RHO and the USAC methods, ``UsacParams``.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import ShapeError
from cvref._core.validate import check_array, check_real
from cvref.estimation._homography import normal_matrix

__all__ = [
    "LMEDS",
    "RANSAC",
    "estimateAffine2D",
    "estimateAffinePartial2D",
    "findHomography",
    "perspectiveTransform",
    "transform",
]

LMEDS = 4
RANSAC = 8
_RHO = 16
_F32 = np.float32
_FLT_EPSILON = float(np.finfo(np.float32).eps)
_DBL_EPSILON = float(np.finfo(np.float64).eps)
_DBL_MIN = float(np.finfo(np.float64).tiny)
_MASK64 = (1 << 64) - 1
_REL_ENERGY = 1e-6  # LevMarq stops after an accepted step lowering the cost by less
_GEO_RATIO = 0.75  # geodesic acceleration kept while 2 |a| <= this * |v| (not probed)


class _MWC:
    """cv::RNG: multiply-with-carry, ``state = lo32(state) * 4164903690 + hi32(state)``."""

    def __init__(self) -> None:
        self.state = _MASK64

    def uniform(self, a: int, b: int) -> int:
        s = self.state
        s = ((s & 0xFFFFFFFF) * 4164903690 + (s >> 32)) & _MASK64
        self.state = s
        return a + (s & 0xFFFFFFFF) % (b - a)


def _points(points: ArrayLike, name: str, homogeneous: bool = False) -> NDArray[np.float32]:
    arr = check_array(points, name, allow_empty=True)
    if arr.dtype == np.bool_:
        raise TypeError(f"{name} must hold numbers, got bool")
    shape = arr.shape
    if arr.ndim == 3 and shape[1] == 1:
        arr = arr[:, 0]
    elif arr.ndim == 3 and shape[0] == 1:
        arr = arr[0]
    if arr.ndim != 2 or arr.shape[1] not in ((2, 3) if homogeneous else (2,)):
        want = "(N, 2), (N, 1, 2) or (N, 3)" if homogeneous else "(N, 2) or (N, 1, 2)"
        raise ShapeError(f"{name} must be {want} (points need to be 2-D), got shape {shape}")
    if arr.shape[1] == 3:
        with np.errstate(divide="ignore", invalid="ignore"):
            w = arr[:, 2].astype(np.float64)
            arr = arr[:, :2] / np.where(w == 0, 1.0, w)[:, None]
    return np.ascontiguousarray(arr, dtype=_F32)


def _pair(
    src: ArrayLike, dst: ArrayLike, names: tuple[str, str], homogeneous: bool = False
) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    p, q = _points(src, names[0], homogeneous), _points(dst, names[1], homogeneous)
    if p.shape[0] != q.shape[0]:
        raise ShapeError(
            f"{names[0]} and {names[1]} must hold the same number of points, got "
            f"{p.shape[0]} and {q.shape[0]}"
        )
    return p, q


# --------------------------------------------------------------------------- checks


_F32_STRUCT = struct.Struct("f")


def _r32(x: float) -> float:
    """Round a Python float to float32 (exact for the sums and products used here)."""
    return _F32_STRUCT.unpack(_F32_STRUCT.pack(x))[0]


def _collinear_last(pts: list[list[float]]) -> bool:
    """OpenCV's test: the last point against every pair of earlier ones, in float32.

    The inputs are float32 values; every operation is rounded back to float32 (a
    product of two float32 values is exact in a Python float, so one rounding each).
    """
    k = len(pts) - 1
    xk, yk = pts[k]
    for j in range(k):
        e1x, e1y = pts[j][0] - xk, pts[j][1] - yk
        for i in range(j):
            e2x, e2y = pts[i][0] - xk, pts[i][1] - yk
            # in double first: only a near tie needs the float32 rounding of every step
            p1, p2 = e2x * e1y, e2y * e1x
            cross = abs(p1 - p2)
            bound = _FLT_EPSILON * (abs(e1x) + abs(e1y) + abs(e2x) + abs(e2y))
            slack = 4e-7 * (abs(p1) + abs(p2)) + 0.5 * bound  # > every float32 rounding
            if cross > bound + slack:
                continue
            if cross < bound - slack:
                return True
            d1x, d1y, d2x, d2y = _r32(e1x), _r32(e1y), _r32(e2x), _r32(e2y)
            c32 = abs(_r32(_r32(d2x * d1y) - _r32(d2y * d1x)))
            b32 = _r32(_r32(_r32(abs(d1x) + abs(d1y)) + abs(d2x)) + abs(d2y))
            if c32 <= _r32(_FLT_EPSILON * b32):
                return True
    return False


def _det3(a: list[list[float]]) -> float:
    (x0, y0), (x1, y1), (x2, y2) = a
    return x0 * (y1 - y2) - y0 * (x1 - x2) + (x1 * y2 - y1 * x2)


def _orientation_ok(p: list[list[float]], q: list[list[float]]) -> bool:
    negative = 0
    for i, j, k in ((0, 1, 2), (1, 2, 3), (0, 2, 3), (0, 1, 3)):
        negative += _det3([p[i], p[j], p[k]]) * _det3([q[i], q[j], q[k]]) < 0
    return negative in (0, 4)


# --------------------------------------------------------------------------- kernels


def _affine3(p: NDArray[np.float32], q: NDArray[np.float32]) -> NDArray[np.float64]:
    """3-point affine by Cramer's rule (no singularity test: collinear gives inf/NaN)."""
    (x1, y1), (x2, y2), (x3, y3) = p.astype(np.float64)
    d = x1 * (y2 - y3) + x2 * (y3 - y1) + x3 * (y1 - y2)
    m = np.empty((2, 3))
    with np.errstate(divide="ignore", invalid="ignore"):
        for r in range(2):
            u1, u2, u3 = q[:, r].astype(np.float64)
            ra = u1 * (y2 - y3) + u2 * (y3 - y1) + u3 * (y1 - y2)
            rb = x1 * (u2 - u3) + x2 * (u3 - u1) + x3 * (u1 - u2)
            rc = x1 * (y2 * u3 - y3 * u2) + x2 * (y3 * u1 - y1 * u3) + x3 * (y1 * u2 - y2 * u1)
            m[r] = np.float64(ra) / d, np.float64(rb) / d, np.float64(rc) / d
    return m


def _partial2(p: NDArray[np.float32], q: NDArray[np.float32]) -> NDArray[np.float64]:
    """2-point ``[[a, -b, tx], [b, a, ty]]`` (coincident points give NaN)."""
    (x1, y1), (x2, y2) = p.astype(np.float64)
    (u1, v1), (u2, v2) = q.astype(np.float64)
    dx, dy, du, dv = x1 - x2, y1 - y2, u1 - u2, v1 - v2
    with np.errstate(divide="ignore", invalid="ignore"):
        n = np.float64(dx * dx + dy * dy)
        a = (du * dx + dv * dy) / n
        b = (dv * dx - du * dy) / n
    return np.array([[a, -b, u1 - (a * x1 - b * y1)], [b, a, v1 - (b * x1 + a * y1)]])


def _homography_kernel(p: NDArray[np.float32], q: NDArray[np.float32]) -> NDArray | None:
    """OpenCV's DLT: per-axis mean-absolute-deviation scaling, eigenvector of L^T L."""
    pd, qd = p.astype(np.float64), q.astype(np.float64)
    cp, cq = pd.mean(axis=0), qd.mean(axis=0)
    sp, sq = np.abs(pd - cp).mean(axis=0), np.abs(qd - cq).mean(axis=0)
    if min(sp.min(), sq.min()) < _DBL_EPSILON:
        return None
    pn, qn = (pd - cp) / sp, (qd - cq) / sq
    if pn.shape[0] <= 16:  # a minimal sample: the 2N x 9 system itself is cheaper
        n = pn.shape[0]
        a = np.zeros((2 * n, 9))
        a[:n, 0:2] = a[n:, 3:5] = pn
        a[:n, 2] = a[n:, 5] = 1.0
        a[:n, 6:8] = -pn * qn[:, :1]
        a[:n, 8] = -qn[:, 0]
        a[n:, 6:8] = -pn * qn[:, 1:]
        a[n:, 8] = -qn[:, 1]
        lhs = a.T @ a
    else:
        lhs = normal_matrix(pn, qn)
    _, vecs = np.linalg.eigh(lhs)
    hn = vecs[:, 0].reshape(3, 3)
    tp = np.array([[1 / sp[0], 0, -cp[0] / sp[0]], [0, 1 / sp[1], -cp[1] / sp[1]], [0, 0, 1]])
    inv_tq = np.array([[sq[0], 0, cq[0]], [0, sq[1], cq[1]], [0, 0, 1]])
    h = inv_tq @ hn @ tp
    return _unit_h33(h)


def _unit_h33(h: NDArray[np.float64]) -> NDArray[np.float64]:
    return h / h[2, 2] if abs(h[2, 2]) > _FLT_EPSILON else h


def _affine_error(m: NDArray, p: NDArray[np.float32], q: NDArray[np.float32]) -> NDArray:
    f = m.astype(_F32)
    x, y = p[:, 0], p[:, 1]
    a = f[0, 0] * x + f[0, 1] * y + f[0, 2] - q[:, 0]
    b = f[1, 0] * x + f[1, 1] * y + f[1, 2] - q[:, 1]
    return a * a + b * b


def _homography_error(h: NDArray, p: NDArray[np.float32], q: NDArray[np.float32]) -> NDArray:
    f = h.astype(_F32).reshape(-1)
    x, y = p[:, 0], p[:, 1]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ww = _F32(1) / (f[6] * x + f[7] * y + f[8])
        dx = (f[0] * x + f[1] * y + f[2]) * ww - q[:, 0]
        dy = (f[3] * x + f[4] * y + f[5]) * ww - q[:, 1]
        return dx * dx + dy * dy


def _check_affine(p: list[list[float]], q: list[list[float]]) -> bool:
    return not (_collinear_last(p) or _collinear_last(q))


def _check_homography(p: list[list[float]], q: list[list[float]]) -> bool:
    return _check_affine(p, q) and _orientation_ok(p, q)


# --------------------------------------------------------------------------- batched trials
#
# The sampler never depends on the models: the candidate subsets (and which of them pass
# the checks) are the same whatever the trials find. So the samples are drawn, checked,
# solved and scored a chunk at a time with array operations, and OpenCV's sequential
# decisions (best so far, adaptive trial count) are then replayed over the chunk in order.
# Every value is computed with the same floating-point operations as the per-sample
# functions above (batched matmul and eigh run the same kernels per matrix), so models and
# masks are the same bit for bit; inputs that the per-sample code would reject in odd ways
# (non-finite or huge coordinates) take the per-sample path.

_MAX_CHUNK = 4096  # trials solved at once
_BLOCK_ELEMENTS = 1 << 15  # (trial, point) errors evaluated at once (cache-sized)
_TAME = 2.0**60  # smaller coordinates cannot overflow the float32 sampling checks
_FIRST_CHUNK = 8  # trials in the first chunk per sample point beyond one (24 for homographies)


def _draw(rng: _MWC, n: int, m: int, count: int) -> NDArray[np.intp]:
    """`count` candidate subsets of `m` distinct indices (repeats redrawn), in order."""
    s = rng.state
    out: list[int] = []
    for _ in range(count):
        idx: list[int] = []
        while len(idx) < m:
            s = (s & 0xFFFFFFFF) * 4164903690 + (s >> 32)  # < 2^64: no wrap-around
            k = (s & 0xFFFFFFFF) % n
            if k not in idx:
                idx.append(k)
        out += idx
    rng.state = s
    return np.array(out, dtype=np.intp).reshape(count, m)


def _collinear_last_batch(pts: NDArray[np.float64]) -> NDArray[np.bool_]:
    """:func:`_collinear_last` over a (k, m, 2) stack (float32 values held in float64)."""
    m = pts.shape[1]
    pairs = [(j, i) for j in range(m - 1) for i in range(j)]
    if not pairs:
        return np.zeros(pts.shape[0], bool)
    last = pts[:, m - 1 : m]
    e1 = pts[:, [j for j, _ in pairs]] - last  # (k, pairs, 2)
    e2 = pts[:, [i for _, i in pairs]] - last
    e1x, e1y, e2x, e2y = e1[..., 0], e1[..., 1], e2[..., 0], e2[..., 1]
    p1, p2 = e2x * e1y, e2y * e1x
    cross = np.abs(p1 - p2)
    a1x, a1y, a2x, a2y = np.abs(e1x), np.abs(e1y), np.abs(e2x), np.abs(e2y)
    bound = _FLT_EPSILON * (((a1x + a1y) + a2x) + a2y)
    slack = 4e-7 * (np.abs(p1) + np.abs(p2)) + 0.5 * bound
    low = cross < bound - slack
    out = low.any(axis=1)
    amb = np.nonzero(~(cross > bound + slack) & ~low)
    if amb[0].size:  # the near ties: every step rounded to float32
        d1x, d1y = e1x[amb].astype(_F32), e1y[amb].astype(_F32)
        d2x, d2y = e2x[amb].astype(_F32), e2y[amb].astype(_F32)
        c32 = np.abs(d2x * d1y - d2y * d1x)
        b32 = ((np.abs(d1x) + np.abs(d1y)) + np.abs(d2x)) + np.abs(d2y)
        out[amb[0][c32 <= _F32(_FLT_EPSILON) * b32]] = True
    return out


_TRIPLES = np.array([(0, 1, 2), (1, 2, 3), (0, 2, 3), (0, 1, 3)])


def _check_affine_batch(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.bool_]:
    k = p.shape[0]
    return ~_collinear_last_batch(np.concatenate([p, q])).reshape(2, k).any(axis=0)


def _check_homography_batch(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.bool_]:
    k = p.shape[0]
    t = np.concatenate([p, q])[:, _TRIPLES]  # (2k, 4, 3, 2): the triples of _orientation_ok
    x0, y0, x1, y1, x2, y2 = (t[..., i, c] for i in range(3) for c in range(2))
    det = x0 * (y1 - y2) - y0 * (x1 - x2) + (x1 * y2 - y1 * x2)
    negative = np.count_nonzero(det[:k] * det[k:] < 0, axis=1)
    return _check_affine_batch(p, q) & ((negative == 0) | (negative == 4))


def _affine3_batch(
    p: NDArray[np.float32], q: NDArray[np.float32]
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """:func:`_affine3` over (k, 3, 2) stacks: (k, 2, 3) models, all valid."""
    pd, qd = p.astype(np.float64), q.astype(np.float64)
    x1, y1, x2, y2, x3, y3 = (pd[:, i, c] for i in range(3) for c in range(2))
    d = x1 * (y2 - y3) + x2 * (y3 - y1) + x3 * (y1 - y2)
    m = np.empty((p.shape[0], 2, 3))
    with np.errstate(divide="ignore", invalid="ignore"):
        for r in range(2):
            u1, u2, u3 = qd[:, 0, r], qd[:, 1, r], qd[:, 2, r]
            ra = u1 * (y2 - y3) + u2 * (y3 - y1) + u3 * (y1 - y2)
            rb = x1 * (u2 - u3) + x2 * (u3 - u1) + x3 * (u1 - u2)
            rc = x1 * (y2 * u3 - y3 * u2) + x2 * (y3 * u1 - y1 * u3) + x3 * (y1 * u2 - y2 * u1)
            m[:, r, 0], m[:, r, 1], m[:, r, 2] = ra / d, rb / d, rc / d
    return m, np.ones(p.shape[0], bool)


def _partial2_batch(
    p: NDArray[np.float32], q: NDArray[np.float32]
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """:func:`_partial2` over (k, 2, 2) stacks: (k, 2, 3) models, all valid."""
    pd, qd = p.astype(np.float64), q.astype(np.float64)
    x1, y1, x2, y2 = pd[:, 0, 0], pd[:, 0, 1], pd[:, 1, 0], pd[:, 1, 1]
    u1, v1, u2, v2 = qd[:, 0, 0], qd[:, 0, 1], qd[:, 1, 0], qd[:, 1, 1]
    dx, dy, du, dv = x1 - x2, y1 - y2, u1 - u2, v1 - v2
    with np.errstate(divide="ignore", invalid="ignore"):
        n = dx * dx + dy * dy
        a = (du * dx + dv * dy) / n
        b = (dv * dx - du * dy) / n
        m = np.empty((p.shape[0], 2, 3))
        m[:, 0, 0], m[:, 0, 1], m[:, 0, 2] = a, -b, u1 - (a * x1 - b * y1)
        m[:, 1, 0], m[:, 1, 1], m[:, 1, 2] = b, a, v1 - (b * x1 + a * y1)
    return m, np.ones(p.shape[0], bool)


def _homography_batch(
    p: NDArray[np.float32], q: NDArray[np.float32]
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """:func:`_homography_kernel` over (k, 4, 2) stacks: (k, 3, 3) models and validity."""
    k = p.shape[0]
    pd, qd = p.astype(np.float64), q.astype(np.float64)
    cp, cq = pd.mean(axis=1), qd.mean(axis=1)
    sp = np.abs(pd - cp[:, None]).mean(axis=1)
    sq = np.abs(qd - cq[:, None]).mean(axis=1)
    ok = np.minimum(sp.min(axis=1), sq.min(axis=1)) >= _DBL_EPSILON
    sp[~ok], sq[~ok] = 1.0, 1.0  # placeholders: these samples give no model
    pn, qn = (pd - cp[:, None]) / sp[:, None], (qd - cq[:, None]) / sq[:, None]
    a = np.zeros((k, 8, 9))
    a[:, :4, 0:2] = a[:, 4:, 3:5] = pn
    a[:, :4, 2] = a[:, 4:, 5] = 1.0
    a[:, :4, 6:8] = -pn * qn[:, :, :1]
    a[:, :4, 8] = -qn[:, :, 0]
    a[:, 4:, 6:8] = -pn * qn[:, :, 1:]
    a[:, 4:, 8] = -qn[:, :, 1]
    _, vecs = np.linalg.eigh(a.transpose(0, 2, 1) @ a)
    hn = vecs[:, :, 0].reshape(k, 3, 3)
    tp = np.zeros((k, 3, 3))
    tp[:, 0, 0], tp[:, 0, 2] = 1 / sp[:, 0], -cp[:, 0] / sp[:, 0]
    tp[:, 1, 1], tp[:, 1, 2] = 1 / sp[:, 1], -cp[:, 1] / sp[:, 1]
    tp[:, 2, 2] = 1.0
    inv_tq = np.zeros((k, 3, 3))
    inv_tq[:, 0, 0], inv_tq[:, 0, 2] = sq[:, 0], cq[:, 0]
    inv_tq[:, 1, 1], inv_tq[:, 1, 2] = sq[:, 1], cq[:, 1]
    inv_tq[:, 2, 2] = 1.0
    h = inv_tq @ hn @ tp
    unit = np.abs(h[:, 2, 2]) > _FLT_EPSILON
    h[unit] = h[unit] / h[unit, 2:3, 2:3]
    return h, ok


def _affine_error_batch(m: NDArray, p: NDArray[np.float32], q: NDArray[np.float32]) -> NDArray:
    """:func:`_affine_error` of (k, 2, 3) models: (k, N) (in place, the same operations)."""
    f = m.astype(_F32).reshape(-1, 6, 1)
    x, y = p[:, 0], p[:, 1]
    with np.errstate(invalid="ignore", over="ignore"):
        a = f[:, 0] * x
        a += f[:, 1] * y
        a += f[:, 2]
        a -= q[:, 0]
        b = f[:, 3] * x
        b += f[:, 4] * y
        b += f[:, 5]
        b -= q[:, 1]
        a *= a
        b *= b
        a += b
    return a


def _homography_error_batch(h: NDArray, p: NDArray[np.float32], q: NDArray[np.float32]) -> NDArray:
    """:func:`_homography_error` of (k, 3, 3) models: (k, N) (in place, the same operations)."""
    f = h.astype(_F32).reshape(-1, 9, 1)
    x, y = p[:, 0], p[:, 1]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ww = f[:, 6] * x
        ww += f[:, 7] * y
        ww += f[:, 8]
        np.divide(_F32(1), ww, out=ww)
        dx = f[:, 0] * x
        dx += f[:, 1] * y
        dx += f[:, 2]
        dx *= ww
        dx -= q[:, 0]
        dy = f[:, 3] * x
        dy += f[:, 4] * y
        dy += f[:, 5]
        dy *= ww
        dy -= q[:, 1]
        dx *= dx
        dy *= dy
        dx += dy
    return dx


_Batch = Callable[[NDArray, NDArray], tuple[NDArray, NDArray[np.bool_]]]


class _Model:
    """A minimal-sample model: the per-sample functions and their batched twins."""

    def __init__(
        self,
        m: int,
        kernel: Callable[[NDArray, NDArray], NDArray | None],
        error: Callable[[NDArray, NDArray, NDArray], NDArray],
        check: Callable[[list[list[float]], list[list[float]]], bool],
        kernels: _Batch,
        errors: Callable[[NDArray, NDArray, NDArray], NDArray],
        checks: Callable[[NDArray, NDArray], NDArray[np.bool_]],
    ) -> None:
        self.m, self.kernel, self.error, self.check = m, kernel, error, check
        self.kernels, self.errors, self.checks = kernels, errors, checks


_AFFINE = _Model(
    3,
    _affine3,
    _affine_error,
    _check_affine,
    _affine3_batch,
    _affine_error_batch,
    _check_affine_batch,
)
_PARTIAL = _Model(
    2,
    _partial2,
    _affine_error,
    _check_affine,
    _partial2_batch,
    _affine_error_batch,
    _check_affine_batch,
)
_HOMOGRAPHY = _Model(
    4,
    _homography_kernel,
    _homography_error,
    _check_homography,
    _homography_batch,
    _homography_error_batch,
    _check_homography_batch,
)


# --------------------------------------------------------------------------- framework


def _update_num_iters(p: float, ep: float, m: int, max_iters: int) -> int:
    """OpenCV's ``RANSACUpdateNumIters``."""
    p = min(max(p, 0.0), 1.0)
    ep = min(max(ep, 0.0), 1.0)
    num = max(1.0 - p, _DBL_MIN)
    denom = 1.0 - math.pow(1.0 - ep, m)
    if denom < _DBL_MIN:
        return 0
    num, denom = math.log(num), math.log(denom)
    if denom >= 0 or -num >= max_iters * (-denom):
        return max_iters
    return round(num / denom)


def _subset(
    rng: _MWC, model: _Model, p: list[list[float]], q: list[list[float]], attempts: int
) -> NDArray[np.intp] | None:
    n = len(p)
    for _ in range(attempts):
        idx: list[int] = []
        for _ in range(model.m):
            while True:
                k = rng.uniform(0, n)
                if k not in idx:
                    break
            idx.append(k)
        if model.check([p[i] for i in idx], [q[i] for i in idx]):
            return np.array(idx, dtype=np.intp)
    return None


def _ransac_each(
    model: _Model, p: NDArray, q: NDArray, thr: float, confidence: float, max_iters: int
) -> tuple[NDArray | None, NDArray[np.bool_]]:
    """RANSAC one sample at a time (the reference for :func:`_ransac`)."""
    n = p.shape[0]
    if n < model.m:
        return None, np.zeros(n, bool)
    if n == model.m:
        h = model.kernel(p, q)
        return (None, np.zeros(n, bool)) if h is None else (h, np.ones(n, bool))
    t = _F32(thr * thr)
    rng = _MWC()
    pl, ql = p.tolist(), q.tolist()
    niters = max(max_iters, 1)
    best, best_mask, best_count = None, np.zeros(n, bool), 0
    it = 0
    while it < niters:
        sel = _subset(rng, model, pl, ql, 10000)
        if sel is None:
            if it == 0:
                return None, np.zeros(n, bool)
            break
        it += 1
        h = model.kernel(p[sel], q[sel])
        if h is None:
            continue
        mask = model.error(h, p, q) <= t
        count = int(np.count_nonzero(mask))
        if count > max(best_count, model.m - 1):
            best, best_mask, best_count = h, mask, count
            niters = _update_num_iters(confidence, (n - count) / n, model.m, niters)
    if best is None:
        return None, np.zeros(n, bool)
    return best, best_mask


def _lmeds_each(
    model: _Model, p: NDArray, q: NDArray, confidence: float, max_iters: int
) -> tuple[NDArray | None, NDArray[np.bool_]]:
    """LMEDS one sample at a time (the reference for :func:`_lmeds`)."""
    n = p.shape[0]
    if n < model.m:
        return None, np.zeros(n, bool)
    if n == model.m:
        h = model.kernel(p, q)
        return (None, np.zeros(n, bool)) if h is None else (h, np.ones(n, bool))
    rng = _MWC()
    pl, ql = p.tolist(), q.tolist()
    niters = max(3, _update_num_iters(confidence, 0.45, model.m, max_iters))
    best, best_median = None, math.inf
    for it in range(niters):
        sel = _subset(rng, model, pl, ql, 1000)
        if sel is None:
            if it == 0:
                return None, np.zeros(n, bool)
            break
        h = model.kernel(p[sel], q[sel])
        if h is None:
            continue
        err = model.error(h, p, q)
        with np.errstate(invalid="ignore"):
            med = float(np.partition(err, n // 2)[n // 2])
        if med < best_median:
            best, best_median = h, med
    return _lmeds_result(model, best, best_median, p, q)


def _lmeds_result(
    model: _Model, best: NDArray | None, best_median: float, p: NDArray, q: NDArray
) -> tuple[NDArray | None, NDArray[np.bool_]]:
    """The LMEDS mask of the best model (classified with the robust sigma)."""
    n = p.shape[0]
    if best is None:
        return None, np.zeros(n, bool)
    sigma = 2.5 * 1.4826 * (1 + 5.0 / (n - model.m)) * math.sqrt(best_median)
    sigma = max(sigma, 0.001)
    mask = model.error(best, p, q) <= _F32(sigma * sigma)
    if np.count_nonzero(mask) < model.m:
        return None, np.zeros(n, bool)
    return best, mask


class _Samples:
    """The sampler's checked candidate subsets, handed out in order.

    ``take(k)`` gives the next `k` subsets that pass the model's checks, as
    :func:`_subset` would return them one call after another, and whether the stream
    ended first (`attempts` candidates in a row failed: :func:`_subset` gives None).
    """

    def __init__(self, model: _Model, p: NDArray, q: NDArray, attempts: int) -> None:
        self.model, self.attempts, self.n = model, attempts, p.shape[0]
        self.p64, self.q64 = p.astype(np.float64), q.astype(np.float64)
        self.rng = _MWC()
        self.idx = np.empty((0, model.m), np.intp)
        self.ok = np.empty(0, bool)
        self.pos = 0  # next unread candidate in idx / ok
        self.fails = 0  # failed candidates since the last subset handed out
        self.block = self.seen = self.passed = 0

    def _refill(self, want: int) -> None:
        # read ahead by the pass rate seen so far (x 1.25), at least 16, growing 4x at a
        # time while nothing passes (a degenerate set), at most `attempts` + `want`
        rate = (self.passed + 1) / (self.seen + self.model.m // 2)  # homographies: 1/2 first
        count = min(max(16, self.block, int(want * 1.25 / rate) + 1), self.attempts + want)
        idx = _draw(self.rng, self.n, self.model.m, count)
        ok = self.model.checks(self.p64[idx], self.q64[idx])
        hits = int(np.count_nonzero(ok))
        self.seen, self.passed = self.seen + count, self.passed + hits
        self.block = 4 * count if hits == 0 else 16
        self.idx, self.ok, self.pos = idx, ok, 0

    def take(self, k: int) -> tuple[NDArray[np.intp], bool]:
        parts: list[NDArray[np.intp]] = []
        got = 0
        while got < k:
            if self.pos >= self.ok.size:
                self._refill(k - got)
            base = self.pos
            hits = np.flatnonzero(self.ok[base:])[: k - got].tolist()
            last, ended = -1, False
            for i, h in enumerate(hits):
                if self.fails + h - last - 1 >= self.attempts:
                    hits, ended = hits[:i], True
                    break
                self.fails, last = 0, h
            parts.append(self.idx[[base + h for h in hits]])
            if ended:
                return self._join(parts), True
            got += len(hits)
            if got < k:  # the whole buffer was read
                self.fails += self.ok.size - base - last - 1
                self.pos = self.ok.size
                if self.fails >= self.attempts:
                    return self._join(parts), True
            else:
                self.pos = base + last + 1
        return self._join(parts), False

    def _join(self, parts: list[NDArray[np.intp]]) -> NDArray[np.intp]:
        return np.concatenate(parts) if parts else np.empty((0, self.model.m), np.intp)


def _tame(p: NDArray[np.float32], q: NDArray[np.float32]) -> bool:
    """Finite coordinates small enough that no float32 check overflows (else per sample)."""
    with np.errstate(invalid="ignore"):
        return bool(np.all(np.abs(p) < _TAME) and np.all(np.abs(q) < _TAME))


def _trials(
    model: _Model,
    p: NDArray,
    q: NDArray,
    sel: NDArray[np.intp],
    score: Callable[[NDArray], NDArray],
) -> tuple[NDArray | None, NDArray[np.bool_] | None, list]:
    """Models, validity and ``score(errors)`` of the samples `sel`, by blocks of rows.

    The models are None when the batched kernel raises (the samples are then solved one
    by one, so that the error comes where the sequential order meets it).
    """
    if not sel.shape[0]:
        return None, None, []
    try:
        models, ok = model.kernels(p[sel], q[sel])
    except np.linalg.LinAlgError:
        return None, None, []
    step = max(1, _BLOCK_ELEMENTS // p.shape[0])
    scores: list = []
    for a in range(0, models.shape[0], step):
        scores += score(model.errors(models[a : a + step], p, q)).tolist()
    return models, ok, scores


def _ransac(
    model: _Model, p: NDArray, q: NDArray, thr: float, confidence: float, max_iters: int
) -> tuple[NDArray | None, NDArray[np.bool_]]:
    n = p.shape[0]
    if n <= model.m or not _tame(p, q):
        return _ransac_each(model, p, q, thr, confidence, max_iters)
    t = _F32(thr * thr)

    def count(err: NDArray) -> NDArray:
        return np.count_nonzero(err <= t, axis=1)

    stream = _Samples(model, p, q, 10000)
    first = _FIRST_CHUNK * (model.m - 1)
    niters = max(max_iters, 1)
    best, best_count = None, 0
    it = 0
    while it < niters:
        sel, ended = stream.take(min(niters - it, max(first, it), _MAX_CHUNK))
        models, ok, counts = _trials(model, p, q, sel, count)
        for j in range(sel.shape[0]):
            if it >= niters:
                break
            it += 1
            if models is None:
                h = model.kernel(p[sel[j]], q[sel[j]])
                if h is None:
                    continue
                c = int(np.count_nonzero(model.error(h, p, q) <= t))
            elif ok[j]:
                h, c = models[j], counts[j]
            else:
                continue
            if c > max(best_count, model.m - 1):
                best, best_count = h.copy(), c
                niters = _update_num_iters(confidence, (n - c) / n, model.m, niters)
        if ended and it < niters:
            if it == 0:
                return None, np.zeros(n, bool)
            break
    if best is None:
        return None, np.zeros(n, bool)
    return best, model.errors(best[None], p, q)[0] <= t


def _lmeds(
    model: _Model, p: NDArray, q: NDArray, confidence: float, max_iters: int
) -> tuple[NDArray | None, NDArray[np.bool_]]:
    n = p.shape[0]
    if n <= model.m or not _tame(p, q):
        return _lmeds_each(model, p, q, confidence, max_iters)
    half = n // 2

    def median(err: NDArray) -> NDArray:
        with np.errstate(invalid="ignore"):
            return np.partition(err, half, axis=1)[:, half]

    stream = _Samples(model, p, q, 1000)
    niters = max(3, _update_num_iters(confidence, 0.45, model.m, max_iters))
    best, best_median = None, math.inf
    it = 0
    while it < niters:
        sel, ended = stream.take(min(niters - it, _MAX_CHUNK))
        models, ok, meds = _trials(model, p, q, sel, median)
        for j in range(sel.shape[0]):
            it += 1
            if models is None:
                h = model.kernel(p[sel[j]], q[sel[j]])
                if h is None:
                    continue
                with np.errstate(invalid="ignore"):
                    med = float(np.partition(model.error(h, p, q), n // 2)[n // 2])
            elif ok[j]:
                h, med = models[j], meds[j]
            else:
                continue
            if med < best_median:
                best, best_median = h.copy(), med
        if ended:
            if it == 0:
                return None, np.zeros(n, bool)
            break
    return _lmeds_result(model, best, best_median, p, q)


def _mask(mask: NDArray[np.bool_]) -> NDArray[np.uint8]:
    return mask.astype(np.uint8).reshape(-1, 1)


def _robust_args(method: int, confidence: float, max_iters: int) -> tuple[float, int]:
    conf = check_real(confidence, "confidence")
    if not 0 < conf < 1:
        raise ValueError(f"confidence must be in (0, 1), got {conf}")
    if isinstance(max_iters, bool) or not isinstance(max_iters, (int, np.integer)):
        raise TypeError(f"maxIters must be an int, got {type(max_iters).__name__}")
    return conf, int(max_iters)


# --------------------------------------------------------------------------- affine


# --------------------------------------------------------------------------- refinement

_Evaluate = Callable[[NDArray[np.float64]], tuple[NDArray[np.float64], NDArray[np.float64]]]
_Geodesic = Callable[[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]], NDArray]


def _levmarq(
    x: NDArray[np.float64], evaluate: _Evaluate, iters: int, geodesic: _Geodesic | None = None
) -> NDArray[np.float64]:
    """OpenCV's ``LevMarq`` as probed through its callers (the module docstring has the facts).

    `evaluate(x)` gives (residuals, Jacobian); `geodesic(x, v, J)` gives half the second
    directional derivative of the residuals along the step `v` (None for linear models).
    """
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return _levmarq_loop(x, evaluate, iters, geodesic)


def _levmarq_loop(
    x: NDArray[np.float64], evaluate: _Evaluate, iters: int, geodesic: _Geodesic | None
) -> NDArray[np.float64]:
    r, jac = evaluate(x)
    e = float(r @ r)
    lam, up = 1e-4, 2.0
    for _ in range(iters):
        jtj = jac.T @ jac
        a = jtj + lam * np.diag(np.diag(jtj))
        try:
            v = np.linalg.solve(a, -(jac.T @ r))
        except np.linalg.LinAlgError:
            break
        dx = v
        if geodesic is not None:
            acc = np.linalg.solve(a, -(jac.T @ geodesic(x, v, jac)))
            if 2 * np.linalg.norm(acc) <= _GEO_RATIO * np.linalg.norm(v):
                dx = v + 0.5 * acc
        rn, jn = evaluate(x + dx)
        en = float(rn @ rn)
        if en < e:  # False for NaN
            lin = r + jac @ dx
            pred = e - float(lin @ lin)
            rho = min((e - en) / pred, 1.0) if pred > 0 else 1.0
            small = e - en < _REL_ENERGY * e
            x, r, jac, e = x + dx, rn, jn, en
            lam, up = lam * max(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) ** 3), 2.0
            if small:
                break
        else:
            lam *= up
            up *= 2.0
    return x


def _linear(design: NDArray[np.float64], y: NDArray[np.float64]) -> _Evaluate:
    def evaluate(x: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        return design @ x - y, design

    return evaluate


def _affine_refine(
    m: NDArray[np.float64], p: NDArray[np.float64], q: NDArray[np.float64], iters: int
) -> NDArray[np.float64]:
    n = p.shape[0]
    design = np.zeros((2 * n, 6))
    design[:n, 0:2] = design[n:, 3:5] = p
    design[:n, 2] = design[n:, 5] = 1.0
    x = _levmarq(m.reshape(-1).astype(np.float64), _linear(design, q.T.reshape(-1)), iters)
    return x.reshape(2, 3)


def _partial_refine(
    m: NDArray[np.float64], p: NDArray[np.float64], q: NDArray[np.float64], iters: int
) -> NDArray[np.float64]:
    n = p.shape[0]
    design = np.zeros((2 * n, 4))  # x = (a, b, tx, ty), M = [[a, -b, tx], [b, a, ty]]
    design[:n, 0], design[:n, 1], design[:n, 2] = p[:, 0], -p[:, 1], 1.0
    design[n:, 0], design[n:, 1], design[n:, 3] = p[:, 1], p[:, 0], 1.0
    x0 = np.array([m[0, 0], m[1, 0], m[0, 2], m[1, 2]], dtype=np.float64)
    a, b, tx, ty = _levmarq(x0, _linear(design, q.T.reshape(-1)), iters)
    return np.array([[a, -b, tx], [b, a, ty]])


def _homography_refine(
    h: NDArray[np.float64], p: NDArray[np.float64], q: NDArray[np.float64]
) -> NDArray[np.float64]:
    """The 9 entries of H against the forward reprojection error, 10 iterations at most."""
    px, py = p[:, 0], p[:, 1]
    n = px.shape[0]

    def evaluate(x: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        iw = 1.0 / (x[6] * px + x[7] * py + x[8])  # (warnings off in _levmarq)
        u, v = (x[0] * px + x[1] * py + x[2]) * iw, (x[3] * px + x[4] * py + x[5]) * iw
        jac = np.zeros((2 * n, 9))
        jac[:n, 0], jac[:n, 1], jac[:n, 2] = px * iw, py * iw, iw
        jac[n:, 3:6] = jac[:n, 0:3]
        jac[:n, 6:9] = jac[:n, 0:3] * -u[:, None]
        jac[n:, 6:9] = jac[:n, 0:3] * -v[:, None]
        return np.concatenate([u - q[:, 0], v - q[:, 1]]), jac

    def geodesic(x: NDArray, step: NDArray, jac: NDArray) -> NDArray:
        # d2u/dt2 = -2 (dw / w) du/dt along the step; half of it, as OpenCV's difference gives
        ratio = (step[6] * px + step[7] * py + step[8]) / (x[6] * px + x[7] * py + x[8])
        return -np.tile(ratio, 2) * (jac @ step)

    return _levmarq(h.reshape(-1).astype(np.float64), evaluate, 10, geodesic).reshape(3, 3)


def _estimate_affine(
    model: _Model,
    fit: Callable[[NDArray, NDArray, NDArray, int], NDArray],
    from_: ArrayLike,
    to: ArrayLike,
    method: int,
    thr: float,
    max_iters: int,
    confidence: float,
    refine_iters: int,
) -> tuple[NDArray[np.float64] | None, NDArray[np.uint8]]:
    p, q = _pair(from_, to, ("from", "to"))
    n = p.shape[0]
    if n < 2:
        raise ShapeError(f"from and to need at least 2 points, got {n}")
    if method not in (RANSAC, LMEDS):
        raise ValueError(
            f"method must be RANSAC (8) or LMEDS (4), got {method}: unknown or unsupported "
            "robust estimation method (USAC is not emulated)"
        )
    conf, iters = _robust_args(method, confidence, max_iters)
    threshold = check_real(thr, "ransacReprojThreshold")
    if method == RANSAC:
        m, mask = _ransac(model, p, q, threshold, conf, iters)
    else:
        m, mask = _lmeds(model, p, q, conf, iters)
    if m is None:
        return None, _mask(mask)
    if refine_iters > 0 and n > model.m:
        m = fit(m, p[mask].astype(np.float64), q[mask].astype(np.float64), refine_iters)
    return m, _mask(mask)


def estimateAffine2D(
    from_: ArrayLike,
    to: ArrayLike,
    inliers: NDArray | None = None,
    method: int = RANSAC,
    ransacReprojThreshold: float = 3.0,
    maxIters: int = 2000,
    confidence: float = 0.99,
    refineIters: int = 10,
) -> tuple[NDArray[np.float64] | None, NDArray[np.uint8]]:
    """``cv2.estimateAffine2D``: a robust 6-parameter affine fit (RANSAC or LMEDS).

    Parameters
    ----------
    from_, to : (N, 2) or (N, 1, 2) array_like
        Corresponding points, converted to float32 (``from`` in OpenCV).
    inliers : ignored
        OpenCV's output argument; the mask is returned.
    method : {RANSAC, LMEDS}
    ransacReprojThreshold : float
        Inlier when the squared float32 reprojection error is <= its square (0 is used
        literally). LMEDS ignores it.
    maxIters, confidence, refineIters : int, float, int
        OpenCV's defaults 2000, 0.99, 10; ``refineIters > 0`` Levenberg-Marquardt steps
        on the inliers (2 reach the least-squares fit to ~1e-6 px).

    Returns
    -------
    (M, mask)
        M: (2, 3) float64 or None on failure; mask: (N, 1) uint8, 1 = inlier, the
        RANSAC/LMEDS consensus set (not recomputed after refinement), zeros on failure.

    Examples
    --------
    >>> src = np.array([[0, 0], [10, 0], [0, 10], [10, 10], [5, 5]], np.float32)
    >>> m, mask = estimateAffine2D(src, src * 2 + 1)
    >>> np.round(m, 6).tolist(), mask.ravel().tolist()
    ([[2.0, 0.0, 1.0], [0.0, 2.0, 1.0]], [1, 1, 1, 1, 1])
    """
    return _estimate_affine(
        _AFFINE,
        _affine_refine,
        from_,
        to,
        method,
        ransacReprojThreshold,
        maxIters,
        confidence,
        refineIters,
    )


def estimateAffinePartial2D(
    from_: ArrayLike,
    to: ArrayLike,
    inliers: NDArray | None = None,
    method: int = RANSAC,
    ransacReprojThreshold: float = 3.0,
    maxIters: int = 2000,
    confidence: float = 0.99,
    refineIters: int = 10,
) -> tuple[NDArray[np.float64] | None, NDArray[np.uint8]]:
    """``cv2.estimateAffinePartial2D``: a robust 4-parameter similarity fit.

    The model is ``[[a, -b, tx], [b, a, ty]]`` (scale, rotation, translation), from
    2-point minimal samples; otherwise as :func:`estimateAffine2D`.

    Returns
    -------
    (M, mask)
        M: (2, 3) float64 or None; mask: (N, 1) uint8.

    Examples
    --------
    >>> src = np.array([[0, 0], [10, 0], [0, 10], [10, 10]], np.float32)
    >>> dst = src[:, ::-1] * [1, -1] + [0, 20]
    >>> m, mask = estimateAffinePartial2D(src, dst)
    >>> np.round(m, 6).tolist()
    [[0.0, 1.0, 0.0], [-1.0, 0.0, 20.0]]
    """
    return _estimate_affine(
        _PARTIAL,
        _partial_refine,
        from_,
        to,
        method,
        ransacReprojThreshold,
        maxIters,
        confidence,
        refineIters,
    )


# --------------------------------------------------------------------------- homography


def findHomography(
    srcPoints: ArrayLike,
    dstPoints: ArrayLike,
    method: int = 0,
    ransacReprojThreshold: float = 3.0,
    mask: NDArray | None = None,
    maxIters: int = 2000,
    confidence: float = 0.995,
) -> tuple[NDArray[np.float64] | None, NDArray[np.uint8]]:
    """``cv2.findHomography``: least squares (0), RANSAC or LMEDS, then refinement.

    Parameters
    ----------
    srcPoints, dstPoints : (N, 2), (N, 1, 2) or (N, 3) array_like
        Corresponding points (homogeneous rows divided by their third coordinate),
        converted to float32; N >= 4.
    method : {0, RANSAC, LMEDS}
    ransacReprojThreshold : float
        <= 0 means 3. Also decides the returned mask for method 0.
    mask : ignored
        OpenCV's output argument.
    maxIters, confidence : int, float

    Returns
    -------
    (H, mask)
        H: (3, 3) float64 with ``H[2, 2] = 1`` (None on failure); mask: (N, 1) uint8,
        recomputed on all points with the final H (``err^2 <= thr^2`` in float32).

    Examples
    --------
    >>> src = np.array([[0, 0], [4, 0], [4, 4], [0, 4], [2, 2]], np.float32)
    >>> h, m = findHomography(src, src * 3)
    >>> np.round(h, 6).tolist(), m.ravel().tolist()
    ([[3.0, 0.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, 1.0]], [1, 1, 1, 1, 1])
    """
    p, q = _pair(srcPoints, dstPoints, ("srcPoints", "dstPoints"), homogeneous=True)
    n = p.shape[0]
    if n < 4:
        raise ShapeError(f"srcPoints needs at least 4 points (npoints >= 4), got {n}")
    thr = check_real(ransacReprojThreshold, "ransacReprojThreshold")
    if thr <= 0:
        thr = 3.0
    if method == 0:
        h = _homography_kernel(p, q)
        inl = np.ones(n, bool)
    elif method in (RANSAC, LMEDS):
        conf, iters = _robust_args(method, confidence, maxIters)
        if method == RANSAC:
            h, inl = _ransac(_HOMOGRAPHY, p, q, thr, conf, iters)
        else:
            h, inl = _lmeds(_HOMOGRAPHY, p, q, conf, iters)
    else:
        raise ValueError(
            f"method must be 0, RANSAC (8) or LMEDS (4), got {method} (RHO and USAC are not "
            "emulated)"
        )
    if h is None:
        return None, _mask(np.zeros(n, bool))
    if n > 4:
        sp, sq = p[inl], q[inl]
        if method != 0:
            h2 = _homography_kernel(sp, sq)
            h = h if h2 is None else h2
        if abs(h[2, 2]) > _FLT_EPSILON:
            h = _homography_refine(h, sp.astype(np.float64), sq.astype(np.float64))
        h = _unit_h33(h)
        with np.errstate(invalid="ignore"):
            inl = _homography_error(h, p, q) <= _F32(thr * thr)
    return h, _mask(inl)


# --------------------------------------------------------------------------- mapping points


def _channels(src: ArrayLike, name: str) -> tuple[NDArray, int]:
    arr = check_array(src, name, ndim=(2, 3), allow_empty=True)
    if arr.ndim != 3:
        raise ShapeError(
            f"{name} must be a multi-channel point array (N, 1, C), (1, N, C) or (H, W, C), "
            f"got shape {arr.shape}; reshape (N, C) points with {name}.reshape(-1, 1, C)"
        )
    return arr, arr.shape[2]


def perspectiveTransform(src: ArrayLike, m: ArrayLike, dst: NDArray | None = None) -> NDArray:
    """``cv2.perspectiveTransform``: ``p' = (M [p, 1])[:-1] / w`` per point.

    Parameters
    ----------
    src : (N, 1, 2), (1, N, 2) or (H, W, 2) ndarray of float32 or float64 (or 3 channels)
        Points as a multi-channel array (a plain (N, 2) array raises, as in OpenCV).
    m : (3, 3) or (4, 4) array_like
        The matrix for 2-D or 3-D points.
    dst : ignored

    Returns
    -------
    ndarray, shape and dtype of `src`
        Computed in float64; a point with ``|w| <= FLT_EPSILON`` gives 0 (OpenCV's
        rule, not infinity).

    Examples
    --------
    >>> p = np.array([[[1, 1]], [[2, 0]]], np.float32)
    >>> perspectiveTransform(p, [[1, 0, 0], [0, 1, 0], [1, 0, 0]]).tolist()
    [[[1.0, 1.0]], [[1.0, 0.0]]]
    """
    arr, c = _channels(src, "src")
    if arr.dtype not in (np.float32, np.float64):
        raise TypeError(f"src must be float32 or float64, got {arr.dtype}")
    mat = check_array(m, "m", ndim=2).astype(np.float64)
    if c not in (2, 3) or mat.shape != (c + 1, c + 1):
        raise ShapeError(f"m must be {c + 1}x{c + 1} for {c}-channel points, got {mat.shape}")
    pts = arr.reshape(-1, c).astype(np.float64)
    out = pts @ mat[:c, :c].T + mat[:c, c]
    w = pts @ mat[c, :c] + mat[c, c]
    with np.errstate(invalid="ignore"):
        ok = np.abs(w) > _FLT_EPSILON
    iw = np.where(ok, 1.0 / np.where(ok, w, 1.0), 0.0)
    with np.errstate(invalid="ignore"):
        res = np.where(ok[:, None], out * iw[:, None], 0.0)
    return res.reshape(arr.shape).astype(arr.dtype)


def transform(src: ArrayLike, m: ArrayLike, dst: NDArray | None = None) -> NDArray:
    """``cv2.transform``: every point (pixel) times a matrix, ``M [p]`` or ``M [p, 1]``.

    Parameters
    ----------
    src : (N, 1, C), (1, N, C) or (H, W, C) ndarray
        A C-channel array (any C); uint8, uint16, float32 or float64.
    m : (M, C) or (M, C + 1) array_like (any M)
        The matrix (the last column is an offset when it has C + 1 columns).
    dst : ignored

    Returns
    -------
    ndarray of `src`'s dtype with M channels
        Integers rounded half to even and saturated. float32 with a 2x3 matrix on 2
        channels uses OpenCV's float32 ``fma(m0, x, m1 y) + m2`` (bit-exact); other
        float32 cases are computed in float64 and rounded (within 2 float32 ulps of
        OpenCV's SIMD order).

    Examples
    --------
    >>> p = np.array([[[1, 2]]], np.float32)
    >>> transform(p, [[1, 0, 5], [0, 2, 0]]).tolist()
    [[[6.0, 4.0]]]
    """
    arr = check_array(src, "src", ndim=(2, 3))
    if arr.ndim == 2:
        arr = arr[:, :, None]
    c = arr.shape[2]
    mat = check_array(m, "m", ndim=2).astype(np.float64)
    if mat.shape[1] not in (c, c + 1) or mat.shape[0] < 1:
        raise ShapeError(f"m must be (M, {c}) or (M, {c + 1}) for {c}-channel src, got {mat.shape}")
    rows = mat.shape[0]
    pts = arr.reshape(-1, c)
    if arr.dtype == np.float32 and c == 2 and mat.shape == (2, 3):
        from cvref._core.fma import fma32

        f = mat.astype(_F32)
        x, y = pts[:, 0], pts[:, 1]
        out = np.stack([fma32(f[r, 0], x, f[r, 1] * y) + f[r, 2] for r in range(2)], axis=1).astype(
            _F32
        )
        return out.reshape(*arr.shape[:2], rows)
    vals = pts.astype(np.float64) @ mat[:, :c].T
    if mat.shape[1] == c + 1:
        vals = vals + mat[:, c]
    if arr.dtype.kind in "ui":
        info = np.iinfo(arr.dtype)
        vals = np.clip(np.rint(vals), info.min, info.max)
    return (
        vals.astype(arr.dtype).reshape(*arr.shape[:2], rows).squeeze(axis=2)
        if rows == 1
        else (vals.astype(arr.dtype).reshape(*arr.shape[:2], rows))
    )
