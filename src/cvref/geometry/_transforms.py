"""Transform matrices and small immutable transform objects.

Convention (every function here)
--------------------------------
Points are (x, y) with x the column and y the row, pixel centres at integer
coordinates, y pointing down. Matrices are 3x3 and act on column vectors
(x, y, 1)^T, mapping source to destination. ``A @ B`` applies B first, then A.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.errors import DegenerateInputError, ShapeError
from cvref._core.validate import check_array, check_choice, check_matrix, check_real

__all__ = [
    "Transform",
    "affine",
    "apply_matrix",
    "projective",
    "rigid",
    "rotation",
    "scaling",
    "shear",
    "similarity",
    "translation",
]

_KINDS = ("identity", "translation", "rigid", "similarity", "affine", "projective")


def _point(value: object, name: str) -> tuple[float, float]:
    arr = check_array(value, name, ndim=1)
    if arr.shape != (2,):
        raise ShapeError(f"{name} must be (x, y), got shape {arr.shape}")
    return check_real(arr[0], f"{name}[0]"), check_real(arr[1], f"{name}[1]")


def _about(matrix: NDArray[np.float64], center: object) -> NDArray[np.float64]:
    """``T(c) @ matrix @ T(-c)``: the same map with `center` as its fixed point."""
    if center is None:
        return matrix
    cx, cy = _point(center, "center")
    out = matrix.copy()
    out[:2, 2] += np.array([cx, cy]) - matrix[:2, :2] @ np.array([cx, cy])
    return out


def apply_matrix(
    matrix: ArrayLike, points: ArrayLike, *, at_infinity: str = "inf"
) -> NDArray[np.float64]:
    """Map points through a 3x3 (or 2x3) matrix with the homogeneous division.

    Parameters
    ----------
    matrix : (3, 3) or (2, 3) array_like
        Acts on (x, y, 1)^T; a 2x3 matrix is affine (last row 0, 0, 1).
    points : (N, 2) array_like
        (x, y) per row; a single (2,) point is accepted and returned as (2,).
    at_infinity : {"inf", "raise"}
        What a point whose homogeneous coordinate w = m20 x + m21 y + m22 is 0 (a
        point mapped to infinity) becomes: ``"inf"`` returns (inf, inf) for it;
        ``"raise"`` raises DegenerateInputError naming the first such point. It is
        never silently mapped to 0 or to a finite point.

    Returns
    -------
    (N, 2) ndarray of float64
        ``(x', y') = (u / w, v / w)`` with ``(u, v, w) = M (x, y, 1)``.

    Raises
    ------
    DegenerateInputError
        With ``at_infinity="raise"``, if a point maps to infinity.

    Examples
    --------
    >>> apply_matrix([[1, 0, 2], [0, 1, 3], [0, 0, 1]], [[0, 0], [1, 1]]).tolist()
    [[2.0, 3.0], [3.0, 4.0]]
    >>> apply_matrix([[1, 0, 0], [0, 1, 0], [1, 0, 0]], [[0, 1], [2, 1]]).tolist()
    [[inf, inf], [1.0, 0.5]]
    """
    m = check_matrix(matrix, "matrix", shapes=((3, 3), (2, 3)))
    if m.shape == (2, 3):
        m = np.vstack([m, [0.0, 0.0, 1.0]])
    check_choice(at_infinity, "at_infinity", ("inf", "raise"))
    arr = check_array(points, "points", ndim=(1, 2), allow_empty=True)
    single = arr.ndim == 1
    pts = arr.reshape(1, -1) if single else arr
    if pts.shape[1] != 2:
        raise ShapeError(f"points must be (N, 2) as (x, y), got shape {arr.shape}")
    pts = pts.astype(np.float64)
    u = m[0, 0] * pts[:, 0] + m[0, 1] * pts[:, 1] + m[0, 2]
    v = m[1, 0] * pts[:, 0] + m[1, 1] * pts[:, 1] + m[1, 2]
    w = m[2, 0] * pts[:, 0] + m[2, 1] * pts[:, 1] + m[2, 2]
    far = w == 0
    if np.any(far) and at_infinity == "raise":
        k = int(np.flatnonzero(far)[0])
        raise DegenerateInputError(
            f"points[{k}] = {pts[k].tolist()} maps to infinity (w = 0); pass "
            "at_infinity='inf' to get (inf, inf) for it"
        )
    safe = np.where(far, 1.0, w)
    out = np.stack([u / safe, v / safe], axis=1)
    out[far] = np.inf
    return out[0] if single else out


class Transform:
    """An immutable 2-D transform: a 3x3 matrix mapping source to destination.

    Build one with :func:`translation`, :func:`rotation`, :func:`scaling`,
    :func:`shear`, :func:`rigid`, :func:`similarity`, :func:`affine` or
    :func:`projective`, or directly from a matrix.

    Parameters
    ----------
    matrix : (3, 3) or (2, 3) array_like
        Finite; acts on (x, y, 1)^T (x = column, y = row). A 2x3 matrix gets the
        last row (0, 0, 1).
    kind : {"identity", "translation", "rigid", "similarity", "affine", "projective"}, optional
        What the matrix is known to be; default "affine" when the last row is
        (0, 0, 1), else "projective". Composition keeps the most general kind.

    Attributes
    ----------
    matrix : (3, 3) ndarray of float64, read-only
    kind : str

    Notes
    -----
    ``A @ B`` is the transform that applies B first, then A (matrix product
    ``A.matrix @ B.matrix``). ``t.inverse`` is the inverse transform; a singular
    matrix raises DegenerateInputError there, not at construction (a projection
    onto a line is a valid transform of points). ``t(points)`` and
    ``t.apply(points)`` map (N, 2) points with the homogeneous division
    (:func:`apply_matrix`). ``np.asarray(t)`` is the matrix.

    Examples
    --------
    >>> t = translation(2, 3) @ scaling(2)
    >>> t([[1, 1]]).tolist()
    [[4.0, 5.0]]
    >>> t.inverse([[4, 5]]).tolist()
    [[1.0, 1.0]]
    >>> t.kind
    'similarity'
    """

    __slots__ = ("_matrix", "kind")

    def __init__(self, matrix: ArrayLike, kind: str | None = None) -> None:
        m = check_matrix(matrix, "matrix", shapes=((3, 3), (2, 3)))
        if m.shape == (2, 3):
            m = np.vstack([m, [0.0, 0.0, 1.0]])
        is_affine = bool(np.all(m[2] == (0.0, 0.0, 1.0)))
        if kind is None:
            kind = "affine" if is_affine else "projective"
        check_choice(kind, "kind", _KINDS)
        if kind != "projective" and not is_affine:
            raise ValueError(
                f"a {kind} transform needs the last row (0, 0, 1), got {m[2].tolist()}"
            )
        m.setflags(write=False)
        object.__setattr__(self, "_matrix", m)
        object.__setattr__(self, "kind", kind)

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("Transform is immutable")

    @property
    def matrix(self) -> NDArray[np.float64]:
        """The 3x3 matrix (read-only)."""
        return self._matrix

    @property
    def inverse(self) -> Transform:
        """The inverse transform (destination to source).

        Raises
        ------
        DegenerateInputError
            If the matrix is singular.
        """
        m = check_matrix(self._matrix, "transform matrix", invertible=True)
        return Transform(np.linalg.inv(m), self.kind)

    def apply(self, points: ArrayLike, *, at_infinity: str = "inf") -> NDArray[np.float64]:
        """Map (N, 2) points (x, y); see :func:`apply_matrix`."""
        return apply_matrix(self._matrix, points, at_infinity=at_infinity)

    __call__ = apply

    def __matmul__(self, other: object) -> Transform:
        if not isinstance(other, Transform):
            return NotImplemented
        rank = max(_KINDS.index(self.kind), _KINDS.index(other.kind))
        return Transform(self._matrix @ other._matrix, _KINDS[rank])

    def __array__(self, dtype: object = None, copy: object = None) -> NDArray:
        return np.array(self._matrix, dtype=dtype)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Transform) and bool(np.array_equal(self._matrix, other._matrix))

    def __hash__(self) -> int:
        return hash(self._matrix.tobytes())

    def __repr__(self) -> str:
        return f"Transform({self._matrix.tolist()}, kind={self.kind!r})"


def translation(tx: float, ty: float) -> Transform:
    """Shift by (tx, ty): ``x' = x + tx, y' = y + ty``.

    Parameters
    ----------
    tx, ty : float
        Shift along x (columns, to the right) and y (rows, down), in pixels.

    Returns
    -------
    Transform
        ``[[1, 0, tx], [0, 1, ty], [0, 0, 1]]``, kind "translation".

    Examples
    --------
    >>> translation(2, -1)([[0, 0]]).tolist()
    [[2.0, -1.0]]
    """
    m = np.eye(3)
    m[0, 2], m[1, 2] = check_real(tx, "tx"), check_real(ty, "ty")
    return Transform(m, "translation")


def rotation(angle: float, center: Sequence[float] | None = None) -> Transform:
    """Rotate by `angle` degrees, counter-clockwise on screen, about `center`.

    Parameters
    ----------
    angle : float
        Degrees. Positive = counter-clockwise as displayed (y pointing down), the
        convention of ``cv2.getRotationMatrix2D``, ``skimage.transform.rotate``
        and MATLAB ``imrotate``.
    center : (x, y), optional
        Fixed point of the rotation; default the origin (0, 0), the centre of the
        top-left pixel. The centre of a W x H image is ((W - 1) / 2, (H - 1) / 2).

    Returns
    -------
    Transform
        With c = cos(angle), s = sin(angle): ``[[c, s, tx], [-s, c, ty], [0, 0, 1]]``
        where (tx, ty) keeps `center` fixed. Kind "rigid".

    Notes
    -----
    On the y-down pixel grid the matrix ``[[c, s], [-s, c]]`` turns the x axis
    towards -y (up), i.e. counter-clockwise on screen; it equals
    ``cv2.getRotationMatrix2D(center, angle, 1)`` (which rounds `center` to float32
    first) and is the transpose of the textbook y-up matrix. Multiples of 90
    degrees use exact cosines and sines (0, 1, -1).

    Examples
    --------
    >>> rotation(90)([[1, 0]]).tolist()
    [[0.0, -1.0]]
    >>> rotation(180, center=(1, 1))([[0, 0]]).tolist()
    [[2.0, 2.0]]
    """
    a = check_real(angle, "angle")
    quarter = a / 90.0
    if quarter == round(quarter):
        c, s = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[round(quarter) % 4]
    else:
        c, s = math.cos(math.radians(a)), math.sin(math.radians(a))
    m = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    return Transform(_about(m, center), "rigid")


def scaling(sx: float, sy: float | None = None, center: Sequence[float] | None = None) -> Transform:
    """Scale by (sx, sy) about `center`: ``x' = cx + sx (x - cx)``, likewise y.

    Parameters
    ----------
    sx : float
        Factor along x; non-zero.
    sy : float, optional
        Factor along y (default `sx`: uniform scaling).
    center : (x, y), optional
        Fixed point, default (0, 0).

    Returns
    -------
    Transform
        Kind "similarity" when sx == sy, else "affine".

    Raises
    ------
    DegenerateInputError
        If a factor is 0.

    Examples
    --------
    >>> scaling(2, 3)([[1, 1]]).tolist()
    [[2.0, 3.0]]
    """
    fx = check_real(sx, "sx")
    fy = fx if sy is None else check_real(sy, "sy")
    if fx == 0 or fy == 0:
        raise DegenerateInputError(f"scale factors must be non-zero, got sx={fx}, sy={fy}")
    m = np.diag([fx, fy, 1.0])
    return Transform(_about(m, center), "similarity" if fx == fy else "affine")


def shear(shx: float, shy: float = 0.0, center: Sequence[float] | None = None) -> Transform:
    """Shear: ``x' = x + shx * y``, ``y' = y + shy * x`` (about `center`).

    Parameters
    ----------
    shx : float
        Horizontal shear factor (the tangent of the shear angle): each row moves
        right by ``shx * y``.
    shy : float, optional
        Vertical shear factor: each column moves down by ``shy * x``.
    center : (x, y), optional
        Fixed point, default (0, 0).

    Returns
    -------
    Transform
        ``[[1, shx, 0], [shy, 1, 0], [0, 0, 1]]`` (about the origin), kind "affine".

    Raises
    ------
    DegenerateInputError
        If ``shx * shy == 1`` (the matrix is singular).

    Examples
    --------
    >>> shear(0.5)([[0, 2]]).tolist()
    [[1.0, 2.0]]
    """
    a, b = check_real(shx, "shx"), check_real(shy, "shy")
    if a * b == 1:
        raise DegenerateInputError(f"shx * shy must not be 1 (singular shear), got {a} and {b}")
    m = np.array([[1.0, a, 0.0], [b, 1.0, 0.0], [0.0, 0.0, 1.0]])
    return Transform(_about(m, center), "affine")


def rigid(angle: float, translation: Sequence[float] = (0.0, 0.0)) -> Transform:
    """Rotation by `angle` degrees (counter-clockwise on screen) about the origin,
    then a shift by `translation` (a Euclidean motion).

    Parameters
    ----------
    angle : float
        Degrees, sign as in :func:`rotation`.
    translation : (tx, ty)
        Shift applied after the rotation.

    Returns
    -------
    Transform
        Kind "rigid".

    Examples
    --------
    >>> rigid(0, (1, 2))([[0, 0]]).tolist()
    [[1.0, 2.0]]
    """
    tx, ty = _point(translation, "translation")
    m = rotation(angle).matrix.copy()
    m[:2, 2] = tx, ty
    return Transform(m, "rigid")


def similarity(
    scale: float, angle: float = 0.0, translation: Sequence[float] = (0.0, 0.0)
) -> Transform:
    """Uniform scaling by `scale`, rotation by `angle` degrees, then a shift.

    Parameters
    ----------
    scale : float
        Non-zero factor.
    angle : float
        Degrees, counter-clockwise on screen as in :func:`rotation`.
    translation : (tx, ty)
        Shift applied last.

    Returns
    -------
    Transform
        ``[[k c, k s, tx], [-k s, k c, ty], [0, 0, 1]]`` with k = scale, kind "similarity".

    Examples
    --------
    >>> similarity(2, 0, (1, 0))([[1, 1]]).tolist()
    [[3.0, 2.0]]
    """
    k = check_real(scale, "scale")
    if k == 0:
        raise DegenerateInputError("scale must be non-zero, got 0")
    tx, ty = _point(translation, "translation")
    m = rotation(angle).matrix.copy()
    m[:2, :2] *= k
    m[:2, 2] = tx, ty
    return Transform(m, "similarity")


def affine(matrix: ArrayLike) -> Transform:
    """A general affine transform from a 2x3 or 3x3 matrix (last row 0, 0, 1).

    Parameters
    ----------
    matrix : (2, 3) or (3, 3) array_like
        Maps source (x, y, 1)^T to destination.

    Returns
    -------
    Transform
        Kind "affine".

    Raises
    ------
    ValueError
        If a 3x3 matrix's last row is not (0, 0, 1), or an entry is not finite.

    Examples
    --------
    >>> affine([[1, 0, 5], [0, 1, 0]])([[0, 0]]).tolist()
    [[5.0, 0.0]]
    """
    return Transform(matrix, "affine")


def projective(matrix: ArrayLike) -> Transform:
    """A projective transform (homography) from a 3x3 matrix.

    Parameters
    ----------
    matrix : (3, 3) array_like
        Maps source (x, y, 1)^T to destination, up to scale; finite.

    Returns
    -------
    Transform
        Kind "projective".

    Examples
    --------
    >>> projective([[2, 0, 0], [0, 2, 0], [0, 0, 2]])([[3, 4]]).tolist()
    [[3.0, 4.0]]
    """
    m = check_matrix(matrix, "matrix", shapes=((3, 3),))
    return Transform(m, "projective")
