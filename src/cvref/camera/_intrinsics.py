"""The intrinsic matrix K, physical camera quantities, field of view, vignetting."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import saturate
from cvref._core.errors import ShapeError
from cvref._core.validate import check_array, check_image, check_real
from cvref.camera._distortion import check_camera_matrix

__all__ = [
    "PhysicalCamera",
    "apply_vignetting",
    "field_of_view",
    "field_of_view_at_distance",
    "intrinsic_matrix",
    "intrinsics_from_physical",
    "lens_field_of_view",
    "physical_from_intrinsics",
    "pixels_per_mm",
    "vignetting_factor",
]


def _pair(value: object, name: str, *, positive: bool = True) -> tuple[float, float]:
    arr = check_array(value, name, ndim=1)
    if arr.shape != (2,):
        raise ShapeError(f"{name} must be a pair (x, y) / (width, height), got shape {arr.shape}")
    a, b = (check_real(v, name, positive=positive) for v in arr.tolist())
    return a, b


def intrinsic_matrix(
    fx: float, fy: float | None = None, *, cx: float = 0.0, cy: float = 0.0, skew: float = 0.0
) -> NDArray[np.float64]:
    """``K = [[fx, skew, cx], [0, fy, cy], [0, 0, 1]]``.

    Parameters
    ----------
    fx : float
        Focal length in pixels along x (columns), non-zero.
    fy : float, optional
        Along y (rows); default `fx` (square pixels).
    cx, cy : float, optional
        Principal point in pixels (x = column, y = row, pixel centres at integers).
    skew : float, optional
        ``fx * tan(angle between the pixel axes - 90 deg)``; 0 for rectangular pixels.

    Returns
    -------
    (3, 3) ndarray of float64
        Maps normalised coordinates ``(X / Z, Y / Z, 1)`` to pixels ``(u, v, 1)``.

    Examples
    --------
    >>> intrinsic_matrix(800.0, cx=320.0, cy=240.0).tolist()
    [[800.0, 0.0, 320.0], [0.0, 800.0, 240.0], [0.0, 0.0, 1.0]]
    """
    fxv = check_real(fx, "fx")
    fyv = fxv if fy is None else check_real(fy, "fy")
    if fxv == 0 or fyv == 0:
        raise ValueError(f"focal lengths must be non-zero, got fx = {fxv}, fy = {fyv}")
    return np.array(
        [
            [fxv, check_real(skew, "skew"), check_real(cx, "cx")],
            [0.0, fyv, check_real(cy, "cy")],
            [0.0, 0.0, 1.0],
        ]
    )


def pixels_per_mm(sensor_size: ArrayLike, resolution: ArrayLike) -> tuple[float, float]:
    """Pixel density of a sensor: ``(width_px / width_mm, height_px / height_mm)``.

    Parameters
    ----------
    sensor_size : (2,) array_like
        (width, height) of the sensor in mm.
    resolution : (2,) array_like
        (width, height) in pixels.

    Returns
    -------
    (mx, my) : tuple of float
        Pixels per mm along x and y.

    Examples
    --------
    >>> [round(v, 4) for v in pixels_per_mm((8.8, 6.6), (512, 485))]
    [58.1818, 73.4848]
    """
    sw, sh = _pair(sensor_size, "sensor_size")
    w, h = _pair(resolution, "resolution")
    return w / sw, h / sh


def intrinsics_from_physical(
    focal_length: float,
    sensor_size: ArrayLike,
    resolution: ArrayLike,
    *,
    principal_point: ArrayLike | None = None,
    skew: float = 0.0,
) -> NDArray[np.float64]:
    """K from a lens focal length and a sensor: ``fx = f mx``, ``fy = f my``.

    Parameters
    ----------
    focal_length : float
        f in mm, > 0.
    sensor_size : (2,) array_like
        (width, height) in mm.
    resolution : (2,) array_like
        (width, height) in pixels.
    principal_point : (2,) array_like, optional
        (cx, cy) in pixels; default the image centre ``((w - 1) / 2, (h - 1) / 2)``
        (pixel centres at integers).
    skew : float, optional
        K[0, 1].

    Returns
    -------
    (3, 3) ndarray of float64

    Notes
    -----
    ``mx, my`` are the pixel densities of `pixels_per_mm`. Differences: OpenCV's
    ``calibrationMatrixValues`` measures the principal point in mm from pixel
    coordinate 0 (``cx / mx``), cvref from the sensor's edge (``(cx + 0.5) / mx``);
    with a centred principal point both give the sensor centre.

    Examples
    --------
    >>> K = intrinsics_from_physical(16.0, (8.8, 6.6), (512, 485))
    >>> np.round(K, 3).tolist()
    [[930.909, 0.0, 255.5], [0.0, 1175.758, 242.0], [0.0, 0.0, 1.0]]
    """
    f = check_real(focal_length, "focal_length", positive=True)
    mx, my = pixels_per_mm(sensor_size, resolution)
    w, h = _pair(resolution, "resolution")
    if principal_point is None:
        cx, cy = (w - 1) / 2, (h - 1) / 2
    else:
        cx, cy = _pair(principal_point, "principal_point", positive=False)
    return intrinsic_matrix(f * mx, f * my, cx=cx, cy=cy, skew=skew)


class PhysicalCamera(NamedTuple):
    """What `physical_from_intrinsics` returns (lengths in mm, angles in degrees)."""

    focal_length: tuple[float, float]
    principal_point: tuple[float, float]
    field_of_view: tuple[float, float]
    pixels_per_mm: tuple[float, float]
    aspect_ratio: float


def physical_from_intrinsics(
    camera_matrix: ArrayLike, sensor_size: ArrayLike, resolution: ArrayLike
) -> PhysicalCamera:
    """Physical quantities of K on a sensor (the inverse of `intrinsics_from_physical`).

    Parameters
    ----------
    camera_matrix : (3, 3) array_like
        K.
    sensor_size : (2,) array_like
        (width, height) in mm.
    resolution : (2,) array_like
        (width, height) in pixels.

    Returns
    -------
    PhysicalCamera
        ``focal_length = (fx / mx, fy / my)`` (equal for a consistent K),
        ``principal_point = ((cx + 0.5) / mx, (cy + 0.5) / my)`` from the sensor's
        top-left corner, ``field_of_view`` of `field_of_view`, ``pixels_per_mm =
        (mx, my)``, ``aspect_ratio = fy / fx``.

    Examples
    --------
    >>> K = intrinsics_from_physical(25.0, (8.8, 6.6), (512, 485))
    >>> cam = physical_from_intrinsics(K, (8.8, 6.6), (512, 485))
    >>> [round(v, 9) for v in cam.focal_length + cam.principal_point]
    [25.0, 25.0, 4.4, 3.3]
    """
    k = check_camera_matrix(camera_matrix)
    mx, my = pixels_per_mm(sensor_size, resolution)
    fx, fy, cx, cy = (float(k[i, j]) for i, j in ((0, 0), (1, 1), (0, 2), (1, 2)))
    return PhysicalCamera(
        focal_length=(fx / mx, fy / my),
        principal_point=((cx + 0.5) / mx, (cy + 0.5) / my),
        field_of_view=field_of_view(k, resolution),
        pixels_per_mm=(mx, my),
        aspect_ratio=fy / fx,
    )


def lens_field_of_view(focal_length: float, sensor_size: ArrayLike) -> tuple[float, float]:
    """Angles of view of a lens on a sensor, centred: ``2 atan(size / (2 f))`` in degrees.

    Parameters
    ----------
    focal_length : float
        f, > 0, in the unit of `sensor_size` (mm).
    sensor_size : (2,) array_like
        (width, height).

    Returns
    -------
    (horizontal, vertical) : tuple of float
        Degrees.

    Examples
    --------
    >>> [round(v, 5) for v in lens_field_of_view(16.0, (8.8, 6.6))]
    [30.7525, 23.30768]
    """
    f = check_real(focal_length, "focal_length", positive=True)
    sw, sh = _pair(sensor_size, "sensor_size")
    return math.degrees(2 * math.atan(sw / (2 * f))), math.degrees(2 * math.atan(sh / (2 * f)))


def field_of_view(camera_matrix: ArrayLike, resolution: ArrayLike) -> tuple[float, float]:
    """Angles of view of K over an image, exact for an off-centre principal point.

    Parameters
    ----------
    camera_matrix : (3, 3) array_like
        K (skew ignored).
    resolution : (2,) array_like
        (width, height) in pixels.

    Returns
    -------
    (horizontal, vertical) : tuple of float
        Degrees: ``atan((cx + 0.5) / fx) + atan((w - 0.5 - cx) / fx)``, likewise y;
        the image spans [-0.5, w - 0.5] (pixel centres at integers).

    Notes
    -----
    Differences: ``cv2.calibrationMatrixValues`` takes the image as [0, w]
    (``atan(cx / fx) + atan((w - cx) / fx)``): the same angle for a centred
    principal point (cx = (w - 1) / 2 here, w / 2 there).

    Examples
    --------
    >>> K = intrinsics_from_physical(55.0, (8.8, 6.6), (512, 485))
    >>> [round(v, 5) for v in field_of_view(K, (512, 485))]
    [9.14784, 6.86726]
    """
    k = check_camera_matrix(camera_matrix)
    w, h = _pair(resolution, "resolution")
    fx, fy = abs(float(k[0, 0])), abs(float(k[1, 1]))
    cx, cy = float(k[0, 2]), float(k[1, 2])
    fovx = math.atan((cx + 0.5) / fx) + math.atan((w - 0.5 - cx) / fx)
    fovy = math.atan((cy + 0.5) / fy) + math.atan((h - 0.5 - cy) / fy)
    return math.degrees(fovx), math.degrees(fovy)


def field_of_view_at_distance(
    focal_length: float, sensor_size: ArrayLike, distance: float
) -> tuple[float, float]:
    """Size of the scene area a lens images at a distance: ``size * Z / f`` (thin lens, Z >> f).

    Parameters
    ----------
    focal_length : float
        f in mm, > 0.
    sensor_size : (2,) array_like
        (width, height) in mm.
    distance : float
        Z, > 0, any unit: the result is in that unit.

    Returns
    -------
    (width, height) : tuple of float
        Divide by the resolution for the size of one pixel on the object.

    Examples
    --------
    >>> field_of_view_at_distance(16.0, (8.8, 6.6), 500.0)
    (275.0, 206.25)
    """
    f = check_real(focal_length, "focal_length", positive=True)
    sw, sh = _pair(sensor_size, "sensor_size")
    z = check_real(distance, "distance", positive=True)
    return sw * z / f, sh * z / f


def vignetting_factor(camera_matrix: ArrayLike, shape: ArrayLike) -> NDArray[np.float64]:
    """Natural vignetting ``cos^4(alpha)`` of every pixel (alpha the angle to the optical axis).

    Parameters
    ----------
    camera_matrix : (3, 3) array_like
        K.
    shape : (rows, cols)
        Image size.

    Returns
    -------
    (rows, cols) ndarray of float64
        In (0, 1], 1 at the principal point: ``cos(alpha) = 1 / sqrt(1 + x^2 + y^2)``,
        (x, y) the normalised coordinates ``K^-1 [u, v, 1]``.

    Notes
    -----
    The irradiance of a Lambertian scene on the sensor falls off as ``cos^4``: one
    cosine for the foreshortened aperture, one for the tilted sensor element, two for
    the inverse square of the longer oblique distance. Real lenses add mechanical
    vignetting, not modelled.

    Examples
    --------
    >>> vignetting_factor(np.eye(3), (1, 2)).tolist()
    [[1.0, 0.25]]
    """
    k = check_camera_matrix(camera_matrix)
    arr = check_array(shape, "shape", ndim=1)
    if arr.shape != (2,) or arr.dtype.kind not in "iu" or np.any(arr < 1):
        raise ShapeError(f"shape must be (rows, cols) of positive integers, got {shape!r}")
    rows, cols = int(arr[0]), int(arr[1])
    y = (np.arange(rows, dtype=np.float64)[:, None] - k[1, 2]) / k[1, 1]
    x = (np.arange(cols, dtype=np.float64) - k[0, 2] - k[0, 1] * y) / k[0, 0]
    c2 = 1.0 / (1.0 + x * x + y * y)
    return c2 * c2


def apply_vignetting(image: ArrayLike, camera_matrix: ArrayLike) -> NDArray:
    """Darken an image by `vignetting_factor` (an image-formation model).

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        The image a vignetting-free camera would record.
    camera_matrix : (3, 3) array_like
        K.

    Returns
    -------
    ndarray, shape and dtype of `image`
        Integers rounded half to even (the factor is <= 1, so no saturation is needed).

    Examples
    --------
    >>> apply_vignetting(np.array([[200, 200]], np.uint8), np.eye(3)).tolist()
    [[200, 50]]
    """
    img = check_image(image)
    factor = vignetting_factor(camera_matrix, img.shape[:2])
    if img.ndim == 3:
        factor = factor[..., None]
    return saturate(img * factor, img.dtype)
