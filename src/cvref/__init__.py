"""cvref: a clean-room NumPy reference for classical image formation and processing.

Every operation is cross-checked against OpenCV, scikit-image and colour-science by
the conformance registry (:mod:`cvref.conformance`, ``cvref conform``).

Subpackages
-----------
intensity
    Point operations: negative, tint, brightness, contrast, gamma, LUT, quantisation.
color
    Colour models: gray, HSV/HLS, Y'CbCr, CMY(K), sRGB, XYZ, Lab, Luv, Delta E, Bayer.
geometry
    Transform matrices, warp_affine, warp_perspective, remap, resize, rotate, flip.
estimation
    Affine, similarity, rigid and homography estimation; RANSAC and LMedS.
camera
    Pinhole camera: intrinsics, projection models, Rodrigues, lens distortion.
quality
    MSE, RMSE, PSNR.
compat
    Drop-in emulations of OpenCV (``compat.opencv``) and scikit-image (``compat.skimage``).
conformance
    The registry of (op, oracle, inputs, tolerance), its runner, reports and benchmarks.

``import cvref`` needs NumPy only; no oracle is imported.
"""

from cvref import camera, color, estimation, geometry, intensity, quality
from cvref._core.errors import DegenerateInputError, ShapeError

__all__ = [
    "DegenerateInputError",
    "ShapeError",
    "__version__",
    "camera",
    "color",
    "estimation",
    "geometry",
    "intensity",
    "quality",
]

__version__ = "0.1.0"
