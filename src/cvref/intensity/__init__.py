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
===================  ==============================================
"""

from cvref.intensity._convert import convert_dtype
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
    "apply_lut",
    "contrast_stretch",
    "convert_dtype",
    "gamma_correct",
    "minmax_stretch",
    "negative",
    "quantize",
    "tint",
]
