"""warp_affine, warp_perspective and remap: pull resampling in float64."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.docs import fill_docs
from cvref._core.errors import ShapeError
from cvref._core.validate import (
    check_array,
    check_choice,
    check_image,
    check_image_shape,
    check_matrix,
    check_real,
)
from cvref.geometry import _sampling as sm
from cvref.geometry._transforms import Transform

__all__ = ["remap", "warp_affine", "warp_perspective"]

_NOTES = """
    Convention: x is the column, y the row, pixel centres at integer coordinates
    (with ``half_pixel=True``: at half-integers, pixel (r, c) covering
    [c, c + 1] x [r, r + 1]). For every destination pixel the source position is
    computed in float64 and the source is sampled there ("pull"):

    ==============  ============================================================
    interpolation   value at (sx, sy); x0 = floor(sx), fx = sx - x0 (same for y)
    ==============  ============================================================
    nearest         the pixel at (rint(sx), rint(sy)), rounded half to even
    bilinear        top = p00 + fx (p01 - p00), bottom = p10 + fx (p11 - p10),
                    v = top + fy (bottom - top)
    bicubic         sum over the 4x4 taps x0-1..x0+2 of k(dx) k(dy) p, Keys'
                    kernel with parameter `cubic_a` (-0.75 OpenCV, -0.5
                    Catmull-Rom / scikit-image order 3)
    lanczos4        sum over the 8x8 taps x0-3..x0+4 of L(dx) L(dy) p,
                    L(d) = sinc(d) sinc(d / 4), weights normalised to sum 1
    ==============  ============================================================

    Borders are applied per tap (a neighbourhood partly outside the image mixes
    image and border pixels): "constant" (`border_value`, one number or one per
    channel), "replicate" (aaa|abcd|ddd), "reflect" (cba|abcd|dcb), "reflect101"
    (dcb|abcd|cba), "wrap" (bcd|abcd|abc), "transparent" (a tap outside takes the
    destination's current value, from `out`; a pixel whose taps are all outside
    is left as it is). Integer results are rounded half to even and saturated;
    float results are rounded once from float64. The output is computed in bands
    of about 16k pixels, so the extra memory is bounded whatever the image size."""


_SAMPLING = """
    interpolation : {"bilinear", "nearest", "bicubic", "lanczos4"}
        See Notes.
    border : {"constant", "replicate", "reflect", "reflect101", "wrap", "transparent"}
        How taps outside the source are filled ("reflect-101" is an alias).
    border_value : float or sequence of float
        Constant border: one number for every channel, or one per channel (in
        the image's units, rounded half to even and saturated for integers).
    cubic_a : float
        The parameter a of the bicubic kernel: -0.75 (OpenCV), -0.5 (Catmull-Rom)."""

_OUT = """
    out : ndarray, optional
        Destination (shape (rows, cols[, C]), dtype of `image`), written and
        returned; with ``border="transparent"`` its pixels are kept where the
        source does not reach. Default: a new zero-filled array."""

_OUTPUT_SHAPE = """
    output_shape : (rows, cols), optional
        Size of the result; default the size of `out`, else of `image`."""

_MATRIX_CONVENTIONS = """
    half_pixel : bool
        Whether `matrix` uses the half-pixel convention (pixel centres at
        (c + 1/2, r + 1/2), as in the pixel-area model) instead of integer centres.
    inverse : bool
        Whether `matrix` maps destination to source."""

#: Docs shared by the three docstrings below, filled in at the end of the module.
_PARAMS = {
    "warp_options": _OUTPUT_SHAPE + _SAMPLING + _MATRIX_CONVENTIONS + _OUT,
    "sampling": _SAMPLING,
    "out": _OUT,
    "returns": "(rows, cols) or (rows, cols, C) ndarray, dtype of `image`",
    "notes": _NOTES,
}


def _output(image: NDArray, output_shape: object, out: NDArray | None) -> NDArray:
    if out is not None and not isinstance(out, np.ndarray):
        raise TypeError(f"out must be an ndarray or None, got {type(out).__name__}")
    if out is not None and not out.flags.writeable:
        raise ValueError("out must be writeable, got a read-only array")
    if output_shape is None:
        shape = image.shape[:2] if out is None else out.shape[:2]
    else:
        shape = check_image_shape(output_shape, "output_shape")
    full = (*shape, *image.shape[2:])
    if out is None:
        return np.zeros(full, image.dtype)
    if out.shape != full or out.dtype != image.dtype:
        got = f"{out.dtype}{list(out.shape)}"
        raise ShapeError(f"out must be a {image.dtype} array of shape {full}, got {got}")
    return out


def _set_up(
    image: ArrayLike, interpolation: str, border: object, cubic_a: float
) -> tuple[NDArray, str, Callable[..., object]]:
    """The checked image, the canonical border name and the sampler of the options."""
    img = check_image(image)
    interp = check_choice(interpolation, "interpolation", sm.INTERPOLATIONS)
    bord = sm.check_border(border)
    return img, bord, sm.kernel(interp, check_real(cubic_a, "cubic_a"))


def _half_pixel(m: NDArray[np.float64]) -> NDArray[np.float64]:
    """The same map for integer pixel centres: T(-1/2) M T(+1/2)."""
    shift = np.array([[1.0, 0, 0.5], [0, 1.0, 0.5], [0, 0, 1.0]])
    back = np.array([[1.0, 0, -0.5], [0, 1.0, -0.5], [0, 0, 1.0]])
    return back @ m @ shift


def _source_map(
    matrix: object,
    shapes: Sequence[tuple[int, int]],
    *,
    affine: bool,
    half_pixel: bool,
    inverse: bool,
) -> NDArray[np.float64]:
    """The checked 3x3 map from destination to source pixels (integer pixel centres)."""
    if isinstance(matrix, Transform):
        matrix = matrix.matrix
    m = check_matrix(matrix, "matrix", shapes=shapes)  # type: ignore[arg-type]
    if m.shape == (2, 3):
        m = np.vstack([m, [0.0, 0.0, 1.0]])
    if affine and not np.all(m[2] == (0.0, 0.0, 1.0)):
        raise ValueError(
            f"matrix must be affine (last row 0, 0, 1), got last row {m[2].tolist()}; "
            "use warp_perspective for a projective matrix"
        )
    if half_pixel:
        m = _half_pixel(m)
    if inverse:
        return m
    check_matrix(m, "matrix", invertible=True)
    return np.linalg.inv(m)


def _row_terms(
    inv: NDArray[np.float64], shape: tuple[int, ...]
) -> tuple[list[NDArray], list[NDArray]]:
    """Per row i of `inv`: ``a_i0 x`` (over the columns) and ``a_i1 y + a_i2`` (over the rows)."""
    rows, cols = shape[:2]
    xs = np.arange(cols, dtype=np.float64)
    ys = np.arange(rows, dtype=np.float64)[:, None]
    return [row[0] * xs for row in inv], [row[1] * ys + row[2] for row in inv]


def warp_affine(
    image: ArrayLike,
    matrix: ArrayLike | Transform,
    *,
    output_shape: tuple[int, int] | None = None,
    interpolation: str = "bilinear",
    border: str = "constant",
    border_value: float | Sequence[float] = 0,
    cubic_a: float = -0.75,
    half_pixel: bool = False,
    inverse: bool = False,
    out: NDArray | None = None,
) -> NDArray:
    """Warp an image by an affine map: ``dst(M (x, y)) = src(x, y)``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Source image; any number of channels.
    matrix : (2, 3) or (3, 3) array_like, or Transform
        Maps source (x, y, 1)^T to destination; a 3x3 must have the last row
        (0, 0, 1) (use :func:`warp_perspective` otherwise). With ``inverse=True``
        it maps destination to source instead and is used as given.%(warp_options)s

    Returns
    -------
    %(returns)s

    Raises
    ------
    ShapeError
        If `image` is empty or not 2-D/3-D, `matrix` or `output_shape` has the wrong
        shape, or `out` does not match.
    ValueError
        If `matrix` has NaN or infinite entries or a 3x3 is not affine, or an
        option is unknown.
    DegenerateInputError
        If `matrix` is singular (and must be inverted).

    Notes
    -----
    The source position of destination pixel (x, y) is ``(sx, sy) = A (x, y, 1)^T``
    with A = M^-1 (float64 ``numpy.linalg.inv``), evaluated as
    ``sx = a00 x + (a01 y + a02)``, ``sy = a10 x + (a11 y + a12)``.%(notes)s
    Differences: ``cv2.warpAffine`` (`cvref.compat.opencv.warpAffine`) computes
    the positions in float32 from a float32-rounded inverse and blends in float32,
    and by default runs Intel IPP; with IPP off, uint8 bilinear results agree to
    within one level on a small fraction of pixels (conformance entries
    ``warp_affine/opencv-*``). ``skimage.transform.warp`` takes the inverse map,
    rounds nearest half-up and blends with floor/ceil neighbours (entries
    ``warp_affine/skimage-*``).

    References
    ----------
    .. [1] R. Szeliski, *Computer Vision: Algorithms and Applications*, 2nd ed.,
       2022, section 3.6 (geometric transformations, inverse warping).
    .. [2] R. Keys, "Cubic convolution interpolation for digital image
       processing", IEEE Trans. ASSP 29(6), 1981.

    Examples
    --------
    >>> img = np.arange(12, dtype=np.uint8).reshape(3, 4)
    >>> warp_affine(img, [[1, 0, 1], [0, 1, 0]]).tolist()
    [[0, 0, 1, 2], [0, 4, 5, 6], [0, 8, 9, 10]]
    >>> warp_affine(img, [[1, 0, 0.5], [0, 1, 0]], border="replicate").tolist()
    [[0, 0, 2, 2], [4, 4, 6, 6], [8, 8, 10, 10]]
    """
    img, bord, sampler = _set_up(image, interpolation, border, cubic_a)
    inv = _source_map(matrix, ((2, 3), (3, 3)), affine=True, half_pixel=half_pixel, inverse=inverse)
    dst = _output(img, output_shape, out)
    (ax, ay), (bx, by) = _row_terms(inv[:2], dst.shape)

    def coords(r0: int, r1: int, sx: NDArray, sy: NDArray) -> None:
        np.add(ax, bx[r0:r1], out=sx)
        np.add(ay, by[r0:r1], out=sy)

    rows, cols = dst.shape[:2]
    corners = np.abs(inv[:2, :2]) @ np.array([cols, rows]) + np.abs(inv[:2, 2])
    checked = not bool(np.all(corners < sm.LIMIT))
    return sm.pull(sm.Source(img, bord, border_value), coords, dst, sampler, checked=checked)


def warp_perspective(
    image: ArrayLike,
    matrix: ArrayLike | Transform,
    *,
    output_shape: tuple[int, int] | None = None,
    interpolation: str = "bilinear",
    border: str = "constant",
    border_value: float | Sequence[float] = 0,
    cubic_a: float = -0.75,
    half_pixel: bool = False,
    inverse: bool = False,
    out: NDArray | None = None,
) -> NDArray:
    """Warp an image by a projective map (homography): ``dst(H (x, y)) = src(x, y)``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Source image; any number of channels.
    matrix : (3, 3) array_like or Transform
        Maps source (x, y, 1)^T to destination, up to scale; with
        ``inverse=True`` destination to source.%(warp_options)s

    Returns
    -------
    %(returns)s

    Raises
    ------
    ShapeError, ValueError, DegenerateInputError
        As in :func:`warp_affine`.

    Notes
    -----
    With A = H^-1: ``(u, v, w) = A (x, y, 1)^T``, each evaluated as
    ``a_i0 x + (a_i1 y + a_i2)``, and ``(sx, sy) = (u / w, v / w)``. A destination
    pixel whose source point is at infinity (w = 0) samples nothing: it gets
    `border_value` (or is left unchanged with "transparent") whatever the border
    mode; it is never mapped to 0.%(notes)s
    Differences: ``cv2.warpPerspective`` divides in float32 (and runs IPP for
    bilinear by default); entry ``warp_perspective/opencv-*`` measures the size.

    Examples
    --------
    >>> img = np.arange(12, dtype=np.uint8).reshape(3, 4)
    >>> warp_perspective(img, [[2, 0, 0], [0, 2, 0], [0, 0, 2]]).tolist()
    [[0, 1, 2, 3], [4, 5, 6, 7], [8, 9, 10, 11]]
    """
    img, bord, sampler = _set_up(image, interpolation, border, cubic_a)
    inv = _source_map(matrix, ((3, 3),), affine=False, half_pixel=half_pixel, inverse=inverse)
    dst = _output(img, output_shape, out)
    (ax, ay, aw), (bx, by, bw) = _row_terms(inv, dst.shape)
    buf = sm.Scratch()

    def coords(r0: int, r1: int, sx: NDArray, sy: NDArray) -> None:
        w = buf.get("w", sx.size).reshape(sx.shape)
        np.add(ax, bx[r0:r1], out=sx)
        np.add(ay, by[r0:r1], out=sy)
        np.add(aw, bw[r0:r1], out=w)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            np.divide(sx, w, out=sx)
            np.divide(sy, w, out=sy)

    return sm.pull(sm.Source(img, bord, border_value), coords, dst, sampler, checked=True)


def remap(
    image: ArrayLike,
    map_x: ArrayLike,
    map_y: ArrayLike,
    *,
    interpolation: str = "bilinear",
    border: str = "constant",
    border_value: float | Sequence[float] = 0,
    cubic_a: float = -0.75,
    half_pixel: bool = False,
    out: NDArray | None = None,
) -> NDArray:
    """Sample an image at given source positions: ``dst(x, y) = src(map_x[y, x], map_y[y, x])``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Source image; any number of channels.
    map_x, map_y : (rows, cols) array_like of float
        Source x (column) and y (row) of every destination pixel, used in float64.
        NaN or infinite entries mean "no source": the pixel gets `border_value`
        (or is left unchanged with "transparent").%(sampling)s
    half_pixel : bool
        Whether the maps use the half-pixel convention (0.5 is subtracted).%(out)s

    Returns
    -------
    %(returns)s

    Raises
    ------
    ShapeError
        If the maps are not 2-D of one shape, or `image` is empty.

    Notes
    -----
    This is the pull resampling that warp_affine and warp_perspective do with
    positions computed from a matrix; any distortion (lens undistortion, a
    polar unwrap) is a pair of maps.%(notes)s
    Differences: ``cv2.remap`` takes float32 maps (float64 maps are refused) and
    blends in float32; fixed-point maps (``cv2.convertMaps``) quantise positions
    to 1/32 pixel (`cvref.compat.opencv.remap`).

    Examples
    --------
    >>> img = np.array([[0, 10], [20, 30]], np.uint8)
    >>> remap(img, [[0.5, 1.0]], [[0.5, 0.0]]).tolist()
    [[15, 10]]
    """
    img, bord, sampler = _set_up(image, interpolation, border, cubic_a)
    mx = check_array(map_x, "map_x", ndim=2)
    my = check_array(map_y, "map_y", ndim=2)
    if mx.shape != my.shape:
        raise ShapeError(f"map_x and map_y must have the same shape, got {mx.shape} and {my.shape}")
    dst = _output(img, mx.shape, out)
    shift = 0.5 if half_pixel else 0.0

    def coords(r0: int, r1: int, sx: NDArray, sy: NDArray) -> None:
        np.copyto(sx, mx[r0:r1], casting="unsafe")
        np.copyto(sy, my[r0:r1], casting="unsafe")
        if shift:
            np.subtract(sx, shift, out=sx)
            np.subtract(sy, shift, out=sy)

    return sm.pull(sm.Source(img, bord, border_value), coords, dst, sampler, checked=True)


fill_docs(_PARAMS, warp_affine, warp_perspective, remap)
