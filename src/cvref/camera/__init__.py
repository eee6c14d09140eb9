"""The pinhole camera: intrinsics, projection models, rotations, lens distortion.

Convention: pixel coordinates (u, v) have x = u the column and y = v the row, pixel
centres at integers starting at 0, y pointing down; camera coordinates (X, Y, Z) have
Z along the optical axis (in front of the camera: Z > 0), X to the right, Y down.
``K = [[fx, s, cx], [0, fy, cy], [0, 0, 1]]`` maps normalised coordinates
``(X / Z, Y / Z, 1)`` to pixels; a pose (R, t) maps world points to the camera,
``X_c = R X_w + t``, and ``P = K [R | t]``.

===========================  =======================================================
function                     what
===========================  =======================================================
`intrinsic_matrix`           K from focal lengths, skew and principal point
`intrinsics_from_physical`   K from f in mm, sensor size in mm, resolution
`physical_from_intrinsics`   back: f in mm, principal point in mm, field of view
`pixels_per_mm`              pixel density of a sensor
`lens_field_of_view`         ``2 atan(size / 2f)`` for a lens on a sensor
`field_of_view`              angles of view of K (off-centre principal point exact)
`field_of_view_at_distance`  the scene area imaged at a distance
`camera_matrix`              ``P = K [R | t]``
`to_camera_frame`            ``R X + t``
`project_points`             perspective, orthographic, scaled orthographic,
                             para-perspective; points behind the camera explicit
`back_project`               image point and depth -> 3-D point
`rotation_from_axis_angle`   Rodrigues' formula (with its Jacobian)
`axis_angle_from_rotation`   its inverse, stable near 0 and pi (with a Jacobian)
`is_rotation`                ``R^T R = I`` and ``det R = 1``?
`check_rotation`             the same, raising with the reason
`distortion_coefficients`    the 14 coefficients in OpenCV's order
`distort_points`             radial, tangential, thin-prism and tilt distortion
`undistort_points`           its inverse, to a stated tolerance (or an error)
`undistortion_maps`          maps for `cvref.geometry.remap`
`undistort_image`            those maps applied
`vignetting_factor`          natural ``cos^4`` fall-off
`apply_vignetting`           an image darkened by it
===========================  =======================================================

Distortion coefficient order (OpenCV's): ``k1, k2, p1, p2, k3, k4, k5, k6, s1, s2,
s3, s4, tau_x, tau_y`` -- k3 is the 5th, after the tangential terms; vectors of 4,
5, 8, 12 or 14 numbers are accepted, the missing ones 0.
"""

from cvref.camera._distortion import (
    DISTORTION_ORDER,
    NotConvergedError,
    distort_points,
    distortion_coefficients,
    undistort_image,
    undistort_points,
    undistortion_maps,
)
from cvref.camera._intrinsics import (
    PhysicalCamera,
    apply_vignetting,
    field_of_view,
    field_of_view_at_distance,
    intrinsic_matrix,
    intrinsics_from_physical,
    lens_field_of_view,
    physical_from_intrinsics,
    pixels_per_mm,
    vignetting_factor,
)
from cvref.camera._projection import (
    PROJECTIONS,
    back_project,
    camera_matrix,
    project_points,
    to_camera_frame,
)
from cvref.camera._rotation import (
    axis_angle_from_rotation,
    check_rotation,
    is_rotation,
    rotation_from_axis_angle,
)

__all__ = [
    "DISTORTION_ORDER",
    "PROJECTIONS",
    "NotConvergedError",
    "PhysicalCamera",
    "apply_vignetting",
    "axis_angle_from_rotation",
    "back_project",
    "camera_matrix",
    "check_rotation",
    "distort_points",
    "distortion_coefficients",
    "field_of_view",
    "field_of_view_at_distance",
    "intrinsic_matrix",
    "intrinsics_from_physical",
    "is_rotation",
    "lens_field_of_view",
    "physical_from_intrinsics",
    "pixels_per_mm",
    "project_points",
    "rotation_from_axis_angle",
    "to_camera_frame",
    "undistort_image",
    "undistort_points",
    "undistortion_maps",
    "vignetting_factor",
]
