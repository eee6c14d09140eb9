"""Point operations: negative, tint, brightness, contrast, gamma, look-up tables,
quantisation and dtype conversion.

===================  ==============================================
function             formula
===================  ==============================================
`negative`           ``J = max - I``
`tint`               ``J_c = s_c * I_c``
`adjust_brightness`  ``J = I + b``
`contrast_stretch`   ``J = alpha * I + beta``
`minmax_stretch`     ``[min, max] -> [lo, hi]`` linearly
`gamma_correct`      ``J = A * I**gamma``
`apply_lut`          ``J = lut[I]``
`quantize`           ``2**bits`` levels
`convert_dtype`      rescale white between dtypes
`histogram`          counts per bin; `pdf`, `cdf` normalised and cumulative
`equalize_hist`      map through the cumulative histogram (3 definitions)
`clahe`              contrast-limited adaptive equalisation
`stretch_limits`     percentile limits (MATLAB ``stretchlim``)
`adjust_intensity`   limits + gamma (MATLAB ``imadjust``)
===================  ==============================================
"""

from cvref.intensity._clahe import clahe
from cvref.intensity._convert import convert_dtype
from cvref.intensity._equalize import adjust_intensity, equalize_hist, stretch_limits
from cvref.intensity._histogram import cdf, histogram, pdf
from cvref.intensity._lut import apply_lut
from cvref.intensity._point import (
    adjust_brightness,
    contrast_stretch,
    gamma_correct,
    minmax_stretch,
    negative,
    quantize,
    tint,
)

__all__ = [
    "adjust_brightness",
    "adjust_intensity",
    "apply_lut",
    "cdf",
    "clahe",
    "contrast_stretch",
    "convert_dtype",
    "equalize_hist",
    "gamma_correct",
    "histogram",
    "minmax_stretch",
    "negative",
    "pdf",
    "quantize",
    "stretch_limits",
    "tint",
]
