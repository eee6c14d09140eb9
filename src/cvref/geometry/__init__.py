"""Geometric transforms and warps: transform matrices, warp_affine, warp_perspective,
remap, resize, rotate, translate, flip, rotate90.

Convention: x is the column and y the row, pixel centres at integer coordinates,
y pointing down; matrices are 3x3 acting on (x, y, 1)^T and map source to
destination (``inverse=True`` where a function takes the destination-to-source
map). Warps "pull": every destination pixel is mapped back to the source and
interpolated there, in float64.

====================  ==========================================================
function              what
====================  ==========================================================
`Transform`           immutable 3x3 transform: ``A @ B``, ``.inverse``, ``t(points)``
`translation`         ``x' = x + tx, y' = y + ty``
`rotation`            by an angle in degrees, counter-clockwise on screen, about a centre
`scaling`             ``x' = cx + sx (x - cx)``, likewise y
`shear`               ``x' = x + shx y, y' = y + shy x``
`rigid`               rotation then translation (Euclidean)
`similarity`          uniform scale, rotation, translation
`affine`              any 2x3 / 3x3 affine matrix
`projective`          any 3x3 homography
`apply_matrix`        map (N, 2) points with the homogeneous division
`warp_affine`         ``dst(M p) = src(p)``, M affine
`warp_perspective`    ``dst(H p) = src(p)``, H projective
`remap`               ``dst(x, y) = src(map_x[y, x], map_y[y, x])``
`resize`              to a size or by factors (pixel-area convention)
`rotate`              by any angle, output "crop" or "loose"
`translate`           by (tx, ty) pixels
`flip`                mirror left-right, upside down or both
`rotate90`            quarter turns, exact
====================  ==========================================================

Interpolation: "nearest", "bilinear", "bicubic" (Keys, parameter a: -0.75 as
OpenCV, -0.5 Catmull-Rom), "lanczos4"; resize adds "nearest-exact" and "area".
Borders: "constant" (per-channel value), "replicate", "reflect", "reflect101",
"wrap", "transparent". Supported dtypes: uint8, uint16, float32, float64, any
number of channels; integer results are rounded half to even and saturated.
"""

from cvref.geometry._resize import RESIZE_METHODS, resize
from cvref.geometry._sampling import BORDERS, INTERPOLATIONS
from cvref.geometry._simple import flip, rotate, rotate90, translate
from cvref.geometry._transforms import (
    Transform,
    affine,
    apply_matrix,
    projective,
    rigid,
    rotation,
    scaling,
    shear,
    similarity,
    translation,
)
from cvref.geometry._warp import remap, warp_affine, warp_perspective

__all__ = [
    "BORDERS",
    "INTERPOLATIONS",
    "RESIZE_METHODS",
    "Transform",
    "affine",
    "apply_matrix",
    "flip",
    "projective",
    "remap",
    "resize",
    "rigid",
    "rotate",
    "rotate90",
    "rotation",
    "scaling",
    "shear",
    "similarity",
    "translate",
    "translation",
    "warp_affine",
    "warp_perspective",
]
