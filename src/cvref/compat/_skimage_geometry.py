"""``skimage.transform``: ``warp``, ``resize``, ``rescale``, ``rotate`` and the 2-D
homography classes, with scikit-image 0.26's conventions.

- Coordinates are (x, y) = (column, row), pixel centres at integers; the transform
  given to `warp` is the *inverse* map (output -> input).
- order 0 (``scipy.ndimage.map_coordinates`` there) first folds the float64 source
  coordinate into the image with scipy's own arithmetic, then rounds it half up
  (``floor(c + 0.5)``); an integer image's `cval` rounds half away from zero and
  saturates. Orders 1 and
  3 take the fast path of scikit-image: coordinates in the image's float type,
  bilinear with floor/ceil neighbours (the horizontal blends in that type, the
  vertical one in float64), order 3 Catmull-Rom (cubic convolution, a = -0.5).
- Modes: 'constant' (cval), 'edge', 'symmetric' (``dcba|abcd``), 'reflect'
  (``dcb|abcd``), 'wrap'.
- Images other than float32/float64 become float64 in [0, 1] for order > 0 unless
  `preserve_range`; `clip` clips to the input's range, order 0 included (widened
  to include `cval` when ``mode='constant'`` and `cval` lies within the output's
  range).
- `resize` samples ``(d + 0.5) in / out - 0.5`` (the pixel-area convention of
  ``cv2.resize``) with order 0 or 1, after the anti-aliasing Gaussian of
  ``scipy.ndimage.gaussian_filter`` when downsizing; the spline orders 2..5
  (``scipy.ndimage``'s prefiltered B-splines) are not emulated and raise.
"""

from __future__ import annotations

import math
import warnings
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.docs import fill_docs
from cvref._core.errors import ShapeError
from cvref._core.validate import check_array, check_choice, check_real

__all__ = [
    "AffineTransform",
    "EuclideanTransform",
    "ProjectiveTransform",
    "SimilarityTransform",
    "rescale",
    "resize",
    "rotate",
    "warp",
]

_MODES = ("constant", "edge", "symmetric", "reflect", "wrap")
_BAND = 1 << 15
_TWO63 = 2.0**63


class ProjectiveTransform:
    """``skimage.transform.ProjectiveTransform``: a 3x3 homography of (x, y, 1).

    Parameters
    ----------
    matrix : (3, 3) array_like, optional
        Maps source to destination; identity by default.
    dimensionality : int, optional
        Only 2 is supported.
    """

    def __init__(self, matrix: ArrayLike | None = None, *, dimensionality: int = 2) -> None:
        if dimensionality != 2:
            raise NotImplementedError("only 2-D transforms are emulated")
        if matrix is None:
            self.params = np.eye(3)
        else:
            m = check_array(matrix, "matrix", ndim=2)
            if m.shape != (3, 3):
                raise ValueError(f"matrix must be 3x3, got shape {m.shape}")
            self.params = np.array(m, dtype=np.float64)

    @property
    def inverse(self) -> ProjectiveTransform:
        """The inverse transform, of the same class."""
        out = object.__new__(type(self))
        out.params = np.linalg.inv(self.params)
        return out

    def __call__(self, coords: ArrayLike) -> NDArray[np.float64]:
        """Apply to (N, 2) points (x, y), with the homogeneous division."""
        return _apply(self.params, coords)

    def __add__(self, other: ProjectiveTransform) -> ProjectiveTransform:
        """``self`` then ``other``: matrix ``other.params @ self.params``."""
        if not isinstance(other, ProjectiveTransform):
            raise TypeError("can only combine two transforms")
        cls = type(self) if type(self) is type(other) else ProjectiveTransform
        out = object.__new__(cls)
        out.params = other.params @ self.params
        return out

    def __repr__(self) -> str:
        return f"<{type(self).__name__}(matrix={self.params.tolist()})>"


def _apply(matrix: NDArray, coords: ArrayLike) -> NDArray[np.float64]:
    c = np.asarray(coords, dtype=np.float64)
    if c.ndim == 1:
        c = c.reshape(-1, 2)
    if c.ndim != 2 or c.shape[1] != 2:
        raise ShapeError(f"coords must be (N, 2) as (x, y), got shape {np.shape(coords)}")
    src = np.hstack([c, np.ones((c.shape[0], 1))])
    dst = src @ matrix.T
    with np.errstate(divide="ignore", invalid="ignore"):
        dst[dst[:, 2] == 0, 2] = np.finfo(float).eps
        dst[:, :2] /= dst[:, 2:3]
    return dst[:, :2]


def _pair(value: Any, name: str) -> tuple[float, float]:
    if np.ndim(value) == 0:
        v = check_real(value, name)
        return v, v
    vals = [check_real(v, name) for v in np.asarray(value).reshape(-1)]
    if len(vals) != 2:
        raise ValueError(f"{name} must be a number or a pair, got {value!r}")
    return vals[0], vals[1]


def _no_params_with_matrix(matrix: Any, **params: Any) -> None:
    if matrix is not None and any(v is not None for v in params.values()):
        raise ValueError("You cannot specify the transformation matrix and the implicit parameters")


class AffineTransform(ProjectiveTransform):
    """``skimage.transform.AffineTransform`` from a matrix or from parameters.

    Parameters
    ----------
    matrix : (3, 3) array_like, optional
    scale : float or (sx, sy), optional
    rotation : float, optional
        Radians; (1, 0) turns towards (0, 1), clockwise on screen (y down).
    shear : float or (shear_x, shear_y), optional
        Shear angles in radians (tangent form, a scalar is (shear, 0)).
    translation : (tx, ty), optional
    """

    def __init__(
        self,
        matrix: ArrayLike | None = None,
        *,
        scale: Any = None,
        shear: Any = None,
        rotation: float | None = None,
        translation: Any = None,
        dimensionality: int = 2,
    ) -> None:
        _no_params_with_matrix(
            matrix, scale=scale, shear=shear, rotation=rotation, translation=translation
        )
        if matrix is not None:
            super().__init__(matrix, dimensionality=dimensionality)
            if not np.array_equal(self.params[2], [0, 0, 1]):
                raise ValueError("an affine matrix has the last row (0, 0, 1)")
            return
        super().__init__(dimensionality=dimensionality)
        sx, sy = _pair(1 if scale is None else scale, "scale")
        if shear is None:
            shx = shy = 0.0
        elif np.ndim(shear) == 0:
            shx, shy = check_real(shear, "shear"), 0.0
        else:
            shx, shy = _pair(shear, "shear")
        r = 0.0 if rotation is None else check_real(rotation, "rotation")
        tx, ty = _pair(0 if translation is None else translation, "translation")
        c, s = math.cos(r), math.sin(r)
        tx_, ty_ = math.tan(shx), math.tan(shy)
        self.params = np.array(
            [
                [sx * (c + ty_ * s), -sy * (tx_ * c + s), tx],
                [sx * (s - ty_ * c), -sy * (tx_ * s - c), ty],
                [0.0, 0.0, 1.0],
            ]
        )


class EuclideanTransform(ProjectiveTransform):
    """``skimage.transform.EuclideanTransform``: rotation (radians) then translation.

    ``[[cos r, -sin r, tx], [sin r, cos r, ty], [0, 0, 1]]``.
    """

    _scaled = False

    def __init__(
        self,
        matrix: ArrayLike | None = None,
        *,
        rotation: float | None = None,
        translation: Any = None,
        dimensionality: int = 2,
        scale: float | None = None,
    ) -> None:
        _no_params_with_matrix(matrix, rotation=rotation, translation=translation, scale=scale)
        if matrix is not None:
            super().__init__(matrix, dimensionality=dimensionality)
            return
        super().__init__(dimensionality=dimensionality)
        r = 0.0 if rotation is None else check_real(rotation, "rotation")
        tx, ty = _pair(0 if translation is None else translation, "translation")
        k = 1.0 if scale is None else check_real(scale, "scale")
        c, s = math.cos(r), math.sin(r)
        self.params = np.array([[c, -s, tx], [s, c, ty], [0.0, 0.0, 1.0]])
        if self._scaled:
            self.params[:2, :2] *= k


class SimilarityTransform(EuclideanTransform):
    """``skimage.transform.SimilarityTransform``: scale, rotation, translation."""

    _scaled = True

    def __init__(
        self,
        matrix: ArrayLike | None = None,
        *,
        scale: float | None = None,
        rotation: float | None = None,
        translation: Any = None,
        dimensionality: int = 2,
    ) -> None:
        super().__init__(
            matrix,
            rotation=rotation,
            translation=translation,
            dimensionality=dimensionality,
            scale=scale,
        )


# ----------------------------------------------------------------------------- warp


def _to_float(image: NDArray, preserve_range: bool) -> NDArray:
    """scikit-image's ``convert_to_float``: float32/float64 kept, others float64
    (divided by the integer dtype's maximum unless `preserve_range`)."""
    if image.dtype in (np.float32, np.float64):
        return image
    if image.dtype == np.float16:
        return image.astype(np.float32)
    if preserve_range or image.dtype == np.bool_:
        return image.astype(np.float64)
    info = np.iinfo(image.dtype)
    if info.min < 0:
        return image.astype(np.float64) / info.max  # signed: [-1, 1]
    return image.astype(np.float64) * (1.0 / info.max)


def _index(p: NDArray, n: int, mode: str) -> tuple[NDArray, NDArray]:
    """Source indices of taps `p` on an axis of `n`, and which are outside (constant)."""
    if mode == "constant":
        return np.clip(p, 0, n - 1), (p < 0) | (p > n - 1)
    if mode == "edge":
        q = np.clip(p, 0, n - 1)
    elif mode == "wrap":
        q = np.mod(p, n)
    elif mode == "symmetric":
        q = np.mod(p, 2 * n)
        q = np.where(q >= n, 2 * n - 1 - q, q)
    elif n == 1:
        q = np.zeros_like(p)
    else:  # reflect
        q = np.mod(p, 2 * n - 2)
        q = np.where(q >= n, 2 * n - 2 - q, q)
    return q, np.zeros(p.shape, bool)


def _coords(matrix: NDArray, rows: NDArray, cols: NDArray, dtype: Any) -> tuple[NDArray, NDArray]:
    """Source (x, y) of output pixels (rows x cols grid) in `dtype` (the fast path)."""
    m = matrix.astype(dtype)
    x = cols.astype(dtype)[None, :]
    y = rows.astype(dtype)[:, None]
    if m[0, 1] == 0 and m[1, 0] == 0 and m[2, 0] == 0 and m[2, 1] == 0 and m[2, 2] == 1:
        xs = np.broadcast_to(m[0, 0] * x + m[0, 2], (len(rows), len(cols)))
        ys = np.broadcast_to(m[1, 1] * y + m[1, 2], (len(rows), len(cols)))
        return xs, ys
    with np.errstate(divide="ignore", invalid="ignore"):
        w = m[2, 0] * x + m[2, 1] * y + m[2, 2]
        xs = (m[0, 0] * x + m[0, 1] * y + m[0, 2]) / w
        ys = (m[1, 0] * x + m[1, 1] * y + m[1, 2]) / w
    return xs, ys


def _fetch(plane: NDArray, yi: NDArray, xi: NDArray, mode: str, cval: float, dtype: Any) -> NDArray:
    h, w = plane.shape
    qy, oy = _index(yi, h, mode)
    qx, ox = _index(xi, w, mode)
    v = plane[qy, qx].astype(dtype)
    if mode == "constant":
        v = np.where(oy | ox, dtype(cval), v)
    return v


def _catmull(f0: NDArray, f1: NDArray, f2: NDArray, f3: NDArray, x: NDArray) -> NDArray:
    return f1 + 0.5 * x * (
        f2 - f0 + x * (2.0 * f0 - 5.0 * f1 + 4.0 * f2 - f3 + x * (3.0 * (f1 - f2) + f3 - f0))
    )


def _warp_plane(
    plane: NDArray,
    matrix: NDArray,
    shape: tuple[int, int],
    order: int,
    mode: str,
    cval: float,
) -> NDArray:
    ftype = np.float32 if plane.dtype == np.float32 else np.float64
    out = np.empty(shape, np.float64 if order else plane.dtype)
    rows_per = max(1, _BAND // max(shape[1], 1))
    cols = np.arange(shape[1])
    for r0 in range(0, shape[0], rows_per):
        rows = np.arange(r0, min(r0 + rows_per, shape[0]))
        if order == 0:
            xs, ys = _slow_coords(matrix, rows, cols)
            with np.errstate(invalid="ignore"):
                xi = np.floor(_fold(xs, plane.shape[1], mode) + 0.5)
                yi = np.floor(_fold(ys, plane.shape[0], mode) + 0.5)
            bad = ~(np.isfinite(xi) & np.isfinite(yi))
            if mode in ("symmetric", "reflect"):  # scipy: |c| >= 2**63 gives cval
                bad |= (np.abs(xs) >= _TWO63) | (np.abs(ys) >= _TWO63)
            xi = np.where(bad, -1, xi).astype(np.int64)
            yi = np.where(bad, -1, yi).astype(np.int64)
            c0 = _cval_as(cval, plane.dtype)
            v = _fetch(plane, yi, xi, mode, c0, plane.dtype.type)
            if mode != "constant":
                v = np.where(bad, c0, v)
            out[rows] = v
            continue
        xs, ys = _coords(matrix, rows, cols, ftype)
        with np.errstate(invalid="ignore"):
            finite = np.isfinite(xs) & np.isfinite(ys)
            xs = np.where(finite, xs, -10).astype(ftype)
            ys = np.where(finite, ys, -10).astype(ftype)
            x0 = np.floor(xs)
            y0 = np.floor(ys)
        if order == 1:
            x1, y1 = np.ceil(xs), np.ceil(ys)
            dx = (xs - x0).astype(ftype)
            dy = (ys - y0).astype(np.float64)
            xi0, xi1, yi0, yi1 = (a.astype(np.int64) for a in (x0, x1, y0, y1))
            f = plane.dtype.type if plane.dtype == ftype else ftype
            tl = _fetch(plane, yi0, xi0, mode, cval, f)
            tr = _fetch(plane, yi0, xi1, mode, cval, f)
            bl = _fetch(plane, yi1, xi0, mode, cval, f)
            br = _fetch(plane, yi1, xi1, mode, cval, f)
            one = ftype(1)
            top = ((one - dx) * tl + dx * tr).astype(np.float64)
            bottom = ((one - dx) * bl + dx * br).astype(np.float64)
            v = (1.0 - dy) * top + dy * bottom
        else:
            dx = (xs - x0).astype(np.float64)
            dy = (ys - y0).astype(np.float64)
            xi, yi = x0.astype(np.int64), y0.astype(np.int64)
            f = np.float64
            rows_v = []
            for j in range(-1, 3):
                t = [_fetch(plane, yi + j, xi + i, mode, cval, f) for i in range(-1, 3)]
                rows_v.append(_catmull(*t, dx))
            v = _catmull(*rows_v, dy)
        v = np.where(finite, v, cval)
        out[rows] = v
    return out


def _fold(c: NDArray, n: int, mode: str) -> NDArray:
    """``scipy.ndimage``'s order-0 boundary rule: the coordinate itself is mapped
    into the image before it is rounded half up (so -1.5 'symmetric' becomes 0.5).

    'symmetric' and 'reflect' reproduce scipy's float64 arithmetic step by step
    (measured bit-exact, ties and their neighbouring floats included): a negative
    coordinate is first brought above ``-P`` by adding a whole number of periods
    ``P`` (``2n`` for 'symmetric', ``2n - 2`` for 'reflect'), then reflected
    (``-c - 1``, resp. ``-c``) or shifted by one period; a coordinate ``>= n`` loses
    whole periods and, if still ``>= n``, is reflected (``P - c - 1``, resp.
    ``P - c``). The 'reflect' rules are asymmetric: ``-(n - 0.5)`` folds onto
    ``n - 1.5`` (rounds to ``n - 1``) but ``n - 0.5`` is kept and rounds to ``n``,
    which the index rule of `_index` maps to ``n - 2``.
    """
    if mode == "constant":
        return c
    if mode == "edge":
        return np.clip(c, 0, n - 1)
    if mode == "wrap":
        return np.mod(c + 0.5, n) - 0.5
    if mode == "reflect" and n == 1:
        return np.zeros_like(c)
    sym = mode == "symmetric"
    period = float(2 * n if sym else 2 * n - 2)
    with np.errstate(invalid="ignore", over="ignore"):
        outside = ~((c >= 0) & (c < n))
        if not outside.any():
            return c
        v = c[outside]
        v = np.where(v < -period, v + period * np.trunc(-v / period), v)
        flip = -v - 1 if sym else -v
        v = np.where(v < 0, np.where(v < (-n if sym else 1 - n), v + period, flip), v)
        big = v >= n
        v = np.where(big, v - period * np.trunc(v / period), v)
        back = period - v - 1 if sym else period - v
        c = c.copy()
        c[outside] = np.where(big & (v >= n), back, v)
    return c


def _slow_coords(matrix: NDArray, rows: NDArray, cols: NDArray) -> tuple[NDArray, NDArray]:
    """Coordinates of the ``map_coordinates`` path: float64, ``(x, y, 1) @ H.T``."""
    xx, yy = np.meshgrid(cols.astype(np.float64), rows.astype(np.float64))
    pts = _apply(matrix, np.column_stack([xx.ravel(), yy.ravel()]))
    return pts[:, 0].reshape(xx.shape), pts[:, 1].reshape(xx.shape)


def _matrix_of(inverse_map: Any) -> NDArray:
    params = getattr(inverse_map, "params", None)  # ours, or scikit-image's own objects
    if isinstance(params, np.ndarray) and params.shape == (3, 3):
        return params.astype(np.float64)
    if isinstance(inverse_map, np.ndarray) and inverse_map.shape == (3, 3):
        return inverse_map.astype(np.float64)
    raise NotImplementedError(
        "inverse_map must be a 3x3 matrix or a transform object of this module; "
        "callables and coordinate arrays are not emulated"
    )


def _clip(out: NDArray, image: NDArray, mode: str, cval: float) -> NDArray:
    """Clip to the input's range; with 'constant' the range is widened to `cval`
    when `cval` lies outside it but inside ``[out.min(), out.max()]`` (it need not
    occur exactly: a Catmull-Rom undershoot across it counts, a rounded integer cval
    above it counts too). Integer and bool outputs (order 0) are clipped to these
    float bounds and cast back, truncating (127.5 -> 127)."""
    lo, hi = float(np.min(image)), float(np.max(image))
    out_lo, out_hi = np.min(out), np.max(out)
    if mode == "constant" and not lo <= cval <= hi and out_lo <= cval <= out_hi:
        lo, hi = min(lo, cval), max(hi, cval)
    if lo <= out_lo and out_hi <= hi:
        return out  # nothing to clip
    if out.dtype.kind == "f":
        return np.clip(out, lo, hi, out=out)
    return np.clip(out, lo, hi).astype(out.dtype)


def _cval_as(cval: float, dtype: np.dtype) -> np.generic:
    """`cval` in an order-0 output's dtype as scipy.ndimage stores it (measured):
    integers round half away from zero in float arithmetic (``trunc(cval + 0.5)``,
    so 0.49999999999999994 gives 1) and saturate; bool takes the low byte of
    ``trunc(cval)`` as a 32-bit integer (out of range: 0), so 0.7 and 256 are False."""
    if dtype.kind == "b":
        t = math.trunc(cval)
        return np.bool_((t if -(2**31) <= t < 2**31 else 0) & 0xFF != 0)
    if dtype.kind in "iu":
        info = np.iinfo(dtype)
        r = math.trunc(cval + 0.5) if cval >= 0 else math.trunc(cval - 0.5)
        return dtype.type(min(max(r, int(info.min)), int(info.max)))
    return dtype.type(cval)


def warp(
    image: ArrayLike,
    inverse_map: Any,
    map_args: dict | None = None,
    output_shape: tuple[int, ...] | None = None,
    order: int | None = None,
    mode: str = "constant",
    cval: float = 0.0,
    clip: bool = True,
    preserve_range: bool = False,
) -> NDArray:
    """``skimage.transform.warp`` for a matrix or transform-object `inverse_map`.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray
        Input image.
    inverse_map : (3, 3) ndarray or ProjectiveTransform
        Output (x, y) -> input (x, y).
    map_args : None
        Not emulated (must be None).
    output_shape : (rows, cols), optional
        Default: the input's.
    order : {None, 0, 1, 3}
        Interpolation: 0 nearest (half up), 1 bilinear, 3 Catmull-Rom; None: 1
        (0 for bool images).
    mode : {'constant', 'edge', 'symmetric', 'reflect', 'wrap'}
    cval : float
        Value outside the image for 'constant' (and for source coordinates of
        magnitude >= 2**63 with order 0, 'symmetric' and 'reflect'); integer images
        (order 0) get it rounded half away from zero and saturated.
    clip : bool
        Clip to the input's range (order 0 too), widened to `cval` for 'constant'
        when `cval` lies within the output's range.
    preserve_range : bool
        Keep integer images' values instead of scaling to [0, 1].

    Returns
    -------
    ndarray
        float64 (float32 for float32 input) for order > 0; the input dtype for order 0.
    """
    img = check_array(image, "image", ndim=(2, 3))
    if map_args:
        raise NotImplementedError("map_args is not emulated")
    order = (0 if img.dtype == np.bool_ else 1) if order is None else int(order)
    if order not in (0, 1, 3):
        raise NotImplementedError(
            f"order {order} (scipy.ndimage's prefiltered spline) is not emulated; use 0, 1 or 3"
        )
    check_choice(mode, "mode", _MODES)
    cval = check_real(cval, "cval")
    matrix = _matrix_of(inverse_map)
    work = img if order == 0 else _to_float(img, preserve_range)
    shape = tuple(img.shape[:2] if output_shape is None else output_shape[:2])
    planes = [work] if work.ndim == 2 else [work[..., c] for c in range(work.shape[2])]
    outs = [_warp_plane(p, matrix, shape, order, mode, cval) for p in planes]
    out = outs[0] if work.ndim == 2 else np.stack(outs, axis=-1)
    if order and work.dtype == np.float32:
        out = out.astype(np.float32)
    if clip:
        out = _clip(out, work, mode, cval)
    return out


def rotate(
    image: ArrayLike,
    angle: float,
    resize: bool = False,
    center: Any = None,
    order: int | None = None,
    mode: str = "constant",
    cval: float = 0,
    clip: bool = True,
    preserve_range: bool = False,
) -> NDArray:
    """``skimage.transform.rotate``: counter-clockwise on screen by `angle` degrees
    about `center` ((x, y), default ``((W - 1) / 2, (H - 1) / 2)``); with `resize`
    the output holds the whole rotated image."""
    img = check_array(image, "image", ndim=(2, 3))
    rows, cols = img.shape[:2]
    if center is None:
        c = np.array((cols, rows)) / 2.0 - 0.5
    else:
        c = np.asarray(center, dtype=np.float64)
    tform1 = SimilarityTransform(translation=c)
    tform2 = SimilarityTransform(rotation=np.deg2rad(check_real(angle, "angle")))
    tform3 = SimilarityTransform(translation=-c)
    tform = tform3 + tform2 + tform1
    output_shape = None
    if resize:
        corners = np.array([[0, 0], [0, rows - 1], [cols - 1, rows - 1], [cols - 1, 0]])
        corners = tform.inverse(corners)
        minc, minr = corners[:, 0].min(), corners[:, 1].min()
        maxc, maxr = corners[:, 0].max(), corners[:, 1].max()
        out_rows = maxr - minr + 1
        out_cols = maxc - minc + 1
        output_shape = np.around((out_rows, out_cols)).astype(int)
        translation = SimilarityTransform(translation=(minc, minr))
        tform = translation + tform
        output_shape = (int(output_shape[0]), int(output_shape[1]))
    return warp(
        img,
        tform,
        output_shape=output_shape,
        order=order,
        mode=mode,
        cval=cval,
        clip=clip,
        preserve_range=preserve_range,
    )


# --------------------------------------------------------------------------- resize


def _zoom_axis(x: NDArray, axis: int, out_n: int, order: int, mode: str, cval: float) -> NDArray:
    n = x.shape[axis]
    coord = (np.arange(out_n) + 0.5) * (n / out_n) - 0.5
    moved = np.moveaxis(x, axis, 0)
    if order == 0:
        p = np.floor(coord + 0.5).astype(np.int64)
        q, outside = _index(p, n, mode)
        v = moved[q].astype(np.float64)
        if mode == "constant":
            v[outside] = cval
        return np.moveaxis(v, 0, axis)
    p0 = np.floor(coord).astype(np.int64)
    t = (coord - p0).reshape(-1, *([1] * (moved.ndim - 1)))
    q0, o0 = _index(p0, n, mode)
    q1, o1 = _index(p0 + 1, n, mode)
    v0 = moved[q0].astype(np.float64)
    v1 = moved[q1].astype(np.float64)
    if mode == "constant":
        v0[o0] = cval
        v1[o1] = cval
    return np.moveaxis((1 - t) * v0 + t * v1, 0, axis)


def _gaussian_kernel(sigma: float) -> NDArray[np.float64]:
    """``scipy.ndimage``'s 1-D Gaussian: ``exp(-0.5 / sigma**2 * x**2)`` on the integers
    ``|x| <= int(4 sigma + 0.5)``, divided by its sum."""
    radius = int(4.0 * sigma + 0.5)
    x = np.arange(-radius, radius + 1, dtype=np.float64)
    w = np.exp(-0.5 / (sigma * sigma) * x**2)
    return w / w.sum()


def _gaussian_axis(x: NDArray, axis: int, sigma: float, mode: str, cval: float) -> NDArray:
    """One pass of ``scipy.ndimage.gaussian_filter`` along `axis`, in `x`'s dtype.

    Sums in float64 as scipy does (bit-exact, measured): the centre tap times its
    weight, then the mirrored pairs ``(x[i - j] + x[i + j]) * w[j]`` from the outermost
    ``j`` inwards; the result is cast to the dtype (integers truncate towards zero)."""
    w = _gaussian_kernel(sigma)
    r = len(w) // 2
    moved = np.moveaxis(x, axis, 0)
    n = moved.shape[0]

    def tap(j: int) -> NDArray:
        q, outside = _index(np.arange(n) + j, n, mode)
        v = moved[q].astype(np.float64)
        if mode == "constant":
            v[outside] = cval
        return v

    acc = tap(0) * w[r]
    for j in range(r, 0, -1):
        acc += (tap(-j) + tap(j)) * w[r + j]
    return np.moveaxis(acc.astype(x.dtype), 0, axis)


def _anti_alias_sigmas(
    sigma: Any, in_shape: tuple[int, ...], out_shape: tuple[int, ...]
) -> NDArray[np.float64]:
    """Per-axis sigmas: `sigma` broadcast to every axis (the channel axis included), or
    ``max(0, (in / out - 1) / 2)`` by default; warns as scikit-image does when a sigma
    > 0 falls on an axis that is not downsized."""
    factors = np.array(in_shape, np.float64) / np.array(out_shape, np.float64)
    if sigma is None:
        return np.maximum(0.0, (factors - 1) / 2)
    sigmas = np.atleast_1d(np.asarray(sigma, dtype=np.float64))
    if sigmas.ndim != 1 or sigmas.size not in (1, len(in_shape)):
        raise ValueError(
            f"anti_aliasing_sigma must be a number or one per axis ({len(in_shape)}), got {sigma!r}"
        )
    if np.any(sigmas < 0):
        raise ValueError("Anti-aliasing standard deviation must be greater than or equal to zero")
    sigmas = np.broadcast_to(sigmas, factors.shape)
    if np.any((sigmas > 0) & (factors <= 1)):
        warnings.warn(
            "Anti-aliasing standard deviation greater than zero but not down-sampling "
            "along all axes",
            UserWarning,
            stacklevel=3,
        )
    return sigmas


_RESIZE_PARAMS = """order : {None, 0, 1}
        0 nearest (half up), 1 linear; None: 1 (0 for bool images).
    mode : {'constant', 'edge', 'symmetric', 'reflect', 'wrap'}
        Border rule of both the interpolation and the anti-aliasing filter.
    cval : float
        Value outside the image for 'constant'.
    clip : bool
        Clip to the input's range (widened to `cval` for 'constant' when `cval`
        lies within the output's range); order 0 too, where only anti-aliasing
        with 'constant' can leave the range.
    preserve_range : bool
        Keep integer images' values instead of scaling to [0, 1] (orders > 0).
    anti_aliasing : bool, optional
        Gaussian-filter before interpolating. None: True unless the image is bool,
        or integer with order 0, or no axis is downsized.
    anti_aliasing_sigma : float or sequence of float, optional
        Standard deviation of the Gaussian, a number for every axis (the channel
        axis included) or one per axis, >= 0. Default: ``max(0, (in / out - 1) / 2)``
        per axis (0 on the channel axis, which is not resized)."""

_RESIZE_NOTES = """The anti-aliasing filter is ``scipy.ndimage.gaussian_filter(image, sigma,
    mode=m, cval=cval)`` with the truncation 4: per axis with sigma > 0, the kernel
    ``w(x) = exp(-x**2 / (2 sigma**2)) / sum`` on the integers
    ``|x| <= int(4 sigma + 0.5)``, applied axis after axis and each pass cast to the
    working dtype (float32 stays float32). It runs on the float image of the
    interpolation (``image / max`` unless `preserve_range`), or for integer images
    with order 0 on the integers themselves (each pass truncated towards zero).
    The border modes become scipy.ndimage's:

    ===========  ==================
    `mode`       ``scipy.ndimage``
    ===========  ==================
    'constant'   'constant'
    'edge'       'nearest'
    'symmetric'  'reflect'
    'reflect'    'mirror'
    'wrap'       'wrap'
    ===========  =================="""


def resize(
    image: ArrayLike,
    output_shape: tuple[int, ...],
    order: int | None = None,
    mode: str = "reflect",
    cval: float = 0,
    clip: bool = True,
    preserve_range: bool = False,
    anti_aliasing: bool | None = None,
    anti_aliasing_sigma: Any = None,
) -> NDArray:
    """``skimage.transform.resize`` for order 0 or 1, with its anti-aliasing.

    Samples ``(d + 0.5) in / out - 0.5`` along each axis (``scipy.ndimage.zoom``
    with ``grid_mode=True``), separably, after a Gaussian filter when anti-aliasing.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray
        Input image.
    output_shape : (rows, cols) or (rows, cols, channels)
        A missing channel axis is kept.
    %(params)s

    Returns
    -------
    ndarray
        float64 (float32 for float32 input) for order > 0; the input dtype for order 0.

    Raises
    ------
    NotImplementedError
        For orders above 1 (scipy.ndimage's prefiltered splines).
    ValueError
        For anti-aliasing a bool image, or a negative `anti_aliasing_sigma`.

    Warns
    -----
    UserWarning
        When `anti_aliasing_sigma` is > 0 on an axis that is not downsized.

    Notes
    -----
    %(notes)s

    Examples
    --------
    >>> import numpy as np
    >>> img = np.zeros((4, 4))
    >>> img[1:3, 1:3] = 1.0
    >>> resize(img, (2, 2)).round(8).tolist()  # sigma 0.5 per axis; 'reflect' is 'mirror'
    [[0.30620432, 0.30620432], [0.30620432, 0.30620432]]
    >>> resize(img, (2, 2), anti_aliasing=False).tolist()
    [[0.25, 0.25], [0.25, 0.25]]
    """
    img = check_array(image, "image", ndim=(2, 3))
    shape = tuple(int(s) for s in output_shape)
    if len(shape) == img.ndim - 1:
        shape = (*shape, img.shape[-1])
    if len(shape) != img.ndim or min(shape) < 1:
        raise ValueError(f"output_shape must give {img.ndim} positive sides, got {output_shape}")
    order = (0 if img.dtype == np.bool_ else 1) if order is None else int(order)
    if order not in (0, 1):
        raise NotImplementedError(f"order {order} (a prefiltered spline) is not emulated")
    check_choice(mode, "mode", _MODES)
    cval = check_real(cval, "cval")
    if anti_aliasing is None:
        anti_aliasing = not (
            img.dtype == np.bool_
            or (img.dtype.kind in "ui" and order == 0)
            or all(o >= i for o, i in zip(shape, img.shape, strict=True))
        )
    if anti_aliasing and img.dtype == np.bool_:
        raise ValueError("anti_aliasing must be False for boolean images")
    work = img if order == 0 else _to_float(img, preserve_range)
    filtered = work
    if anti_aliasing:
        sigmas = _anti_alias_sigmas(anti_aliasing_sigma, img.shape, shape)
        for axis, sigma in enumerate(sigmas):
            if sigma > 1e-15:  # NaN too is skipped, as by scipy
                filtered = _gaussian_axis(filtered, axis, float(sigma), mode, cval)
    out = filtered.astype(np.float64)
    for axis in range(img.ndim):
        if shape[axis] != img.shape[axis]:
            out = _zoom_axis(out, axis, shape[axis], order, mode, cval)
    out = out.astype(work.dtype) if work.dtype != np.float64 else out
    if clip:
        out = _clip(out, work, mode, cval)
    return out


fill_docs({"params": _RESIZE_PARAMS, "notes": _RESIZE_NOTES}, resize)


def rescale(
    image: ArrayLike,
    scale: Any,
    order: int | None = None,
    mode: str = "reflect",
    cval: float = 0,
    clip: bool = True,
    preserve_range: bool = False,
    anti_aliasing: bool | None = None,
    anti_aliasing_sigma: Any = None,
    *,
    channel_axis: int | None = None,
) -> NDArray:
    """``skimage.transform.rescale``: `resize` to ``max(round(scale * shape), 1)``
    (half to even) per axis; without ``channel_axis`` the colour axis scales too.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray
        Input image.
    scale : float or sequence of float
        Factor per spatial axis (every axis without `channel_axis`).
    %(params)s
    channel_axis : int, optional
        The axis that is not scaled (nor, by default, filtered).

    Returns
    -------
    ndarray
        As `resize`.

    Notes
    -----
    %(notes)s
    """
    img = check_array(image, "image", ndim=(2, 3))
    spatial = img.ndim - (channel_axis is not None)
    scales = np.broadcast_to(np.asarray(scale, dtype=np.float64), (spatial,))
    if channel_axis is not None:
        scales = np.insert(scales, channel_axis % img.ndim, 1.0)
    shape = np.maximum(np.round(scales * np.array(img.shape)), 1).astype(int)
    return resize(
        img,
        tuple(int(s) for s in shape),
        order=order,
        mode=mode,
        cval=cval,
        clip=clip,
        preserve_range=preserve_range,
        anti_aliasing=anti_aliasing,
        anti_aliasing_sigma=anti_aliasing_sigma,
    )


fill_docs({"params": _RESIZE_PARAMS, "notes": _RESIZE_NOTES}, rescale)
