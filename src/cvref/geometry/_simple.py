"""rotate, translate (warps by a built matrix), flip and rotate90 (exact copies)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.validate import check_choice, check_image, check_real
from cvref.geometry._transforms import rotation, translation
from cvref.geometry._warp import warp_affine

__all__ = ["flip", "rotate", "rotate90", "translate"]


def rotate(
    image: ArrayLike,
    angle: float,
    *,
    output: str = "crop",
    center: Sequence[float] | None = None,
    interpolation: str = "bilinear",
    border: str = "constant",
    border_value: float | Sequence[float] = 0,
) -> NDArray:
    """Rotate an image by `angle` degrees, counter-clockwise on screen.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Source image.
    angle : float
        Degrees; positive turns the picture counter-clockwise as displayed (the
        convention of :func:`cvref.geometry.rotation`, ``skimage.transform.rotate``
        and MATLAB ``imrotate``).
    output : {"crop", "loose"}
        "crop": the result has the input's size (corners are cut); "loose": the
        result is just large enough to hold every rotated pixel centre, as MATLAB
        ``imrotate(..., "loose")``.
    center : (x, y), optional
        Centre of rotation for "crop"; default the image centre
        ((W - 1) / 2, (H - 1) / 2). "loose" always rotates about the centre.
    interpolation, border, border_value
        As in :func:`cvref.geometry.warp_affine`.

    Returns
    -------
    ndarray, dtype of `image`
        (H, W[, C]) for "crop"; for "loose" (H', W'[, C]) with
        W' = ceil(w - 1e-9) + 1, w = |c| (W - 1) + |s| (H - 1) the width spanned by
        the rotated pixel centres (likewise H'); the image centre maps to the
        result's centre.

    Notes
    -----
    ``rotate(img, angle)`` is ``warp_affine(img, rotation(angle, center))``.
    Multiples of 90 degrees use exact cosines, so with "nearest" they equal
    :func:`rotate90` for square images (and "loose" for any size).

    Examples
    --------
    >>> img = np.array([[1, 2], [3, 4]], np.uint8)
    >>> rotate(img, 90, interpolation="nearest").tolist()
    [[2, 4], [1, 3]]
    >>> rotate(np.zeros((10, 20), np.uint8), 90, output="loose").shape
    (20, 10)
    """
    img = check_image(image)
    a = check_real(angle, "angle")
    check_choice(output, "output", ("crop", "loose"))
    h, w = img.shape[:2]
    kw = {"interpolation": interpolation, "border": border, "border_value": border_value}
    if output == "crop":
        c = ((w - 1) / 2, (h - 1) / 2) if center is None else center
        return warp_affine(img, rotation(a, c), **kw)
    r = rotation(a).matrix
    span_w = abs(r[0, 0]) * (w - 1) + abs(r[0, 1]) * (h - 1)
    span_h = abs(r[1, 0]) * (w - 1) + abs(r[1, 1]) * (h - 1)
    out_w, out_h = math.ceil(span_w - 1e-9) + 1, math.ceil(span_h - 1e-9) + 1
    t = (
        translation((out_w - 1) / 2, (out_h - 1) / 2)
        @ rotation(a)
        @ translation(-(w - 1) / 2, -(h - 1) / 2)
    )
    return warp_affine(img, t, output_shape=(out_h, out_w), **kw)


def translate(
    image: ArrayLike,
    tx: float,
    ty: float,
    *,
    output_shape: tuple[int, int] | None = None,
    interpolation: str = "bilinear",
    border: str = "constant",
    border_value: float | Sequence[float] = 0,
) -> NDArray:
    """Shift an image by (tx, ty) pixels: ``dst(x + tx, y + ty) = src(x, y)``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Source image.
    tx, ty : float
        Shift to the right and down; fractional shifts interpolate.
    output_shape, interpolation, border, border_value
        As in :func:`cvref.geometry.warp_affine`.

    Returns
    -------
    ndarray, dtype of `image`
        Integer shifts are exact copies with the uncovered part filled by the
        border rule.

    Examples
    --------
    >>> translate(np.array([[1, 2, 3]], np.uint8), 1, 0).tolist()
    [[0, 1, 2]]
    """
    img = check_image(image)
    return warp_affine(
        img,
        translation(tx, ty),
        output_shape=output_shape,
        interpolation=interpolation,
        border=border,
        border_value=border_value,
    )


def flip(image: ArrayLike, axis: str = "horizontal") -> NDArray:
    """Mirror an image (an exact copy).

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray
        Source image.
    axis : {"horizontal", "vertical", "both"}
        "horizontal" mirrors left-right (reverses the columns, ``cv2.flip(img, 1)``),
        "vertical" upside down (reverses the rows, ``cv2.flip(img, 0)``), "both" is
        a rotation by 180 degrees (``cv2.flip(img, -1)``).

    Returns
    -------
    ndarray, same shape and dtype, a new C-contiguous array

    Examples
    --------
    >>> flip(np.array([[1, 2], [3, 4]], np.uint8)).tolist()
    [[2, 1], [4, 3]]
    """
    img = check_image(image)
    check_choice(axis, "axis", ("horizontal", "vertical", "both"))
    view = {"horizontal": img[:, ::-1], "vertical": img[::-1], "both": img[::-1, ::-1]}[axis]
    return np.array(view, order="C")


def rotate90(image: ArrayLike, k: int = 1) -> NDArray:
    """Rotate an image by k quarter turns counter-clockwise on screen (an exact copy).

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray
        Source image.
    k : int
        Number of quarter turns; negative turns clockwise. k = 1 is
        ``np.rot90(img)`` and ``cv2.rotate(img, cv2.ROTATE_90_COUNTERCLOCKWISE)``;
        k = -1 is ``cv2.ROTATE_90_CLOCKWISE``.

    Returns
    -------
    ndarray, (W, H[, C]) for odd k, (H, W[, C]) for even k; a new array

    Examples
    --------
    >>> rotate90(np.array([[1, 2], [3, 4]], np.uint8)).tolist()
    [[2, 4], [1, 3]]
    """
    img = check_image(image)
    if isinstance(k, (bool, np.bool_)) or not isinstance(k, (int, np.integer)):
        raise TypeError(f"k must be an integer number of quarter turns, got {k!r}")
    return np.array(np.rot90(img, int(k) % 4), order="C")
