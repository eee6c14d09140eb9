"""Transform estimation from point correspondences: exact, least squares, robust.

Convention: points are (x, y) with x the column and y the row; every estimate is a
:class:`cvref.geometry.Transform` whose 3x3 matrix maps src to dst acting on
(x, y, 1)^T. Degenerate input (too few pairs, repeated or collinear points, points
at infinity, a singular normalisation) raises :class:`cvref.DegenerateInputError`
naming the points; no estimator returns a silently wrong matrix.

========================  ==============================================================
function                  what
========================  ==============================================================
`affine_from_points`      exactly 3 pairs: the course's 6x6 linear system
`estimate_affine`         N >= 3: ordinary least squares (optional weights)
`estimate_similarity`     N >= 2: Umeyama, scale + rotation + translation
`estimate_rigid`          N >= 2: Umeyama without scale
`homography_from_points`  exactly 4 pairs: null vector of the 8x9 DLT system
`estimate_homography`     N >= 4: normalised DLT, then reprojection-error refinement
`ransac`                  robust, most inliers over random minimal samples
`lmeds`                   robust, least median of squared residuals
`reprojection_residuals`  ``|M(p_i) - q_i|`` for any 3x3 matrix
========================  ==============================================================

The OpenCV and scikit-image estimators, with their own float32 arithmetic,
normalisations and fixed-seed samplers, are in :mod:`cvref.compat.opencv` and
:mod:`cvref.compat.skimage`.
"""

from cvref.estimation._common import reprojection_residuals
from cvref.estimation._homography import estimate_homography, homography_from_points
from cvref.estimation._linear import (
    affine_from_points,
    estimate_affine,
    estimate_rigid,
    estimate_similarity,
)
from cvref.estimation._robust import MODELS, RobustResult, lmeds, ransac

__all__ = [
    "MODELS",
    "RobustResult",
    "affine_from_points",
    "estimate_affine",
    "estimate_homography",
    "estimate_rigid",
    "estimate_similarity",
    "homography_from_points",
    "lmeds",
    "ransac",
    "reprojection_residuals",
]
