"""White balance by per-channel gains (the course's tinting formula J_c = s_c I_c)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.validate import check_choice, check_image, check_real
from cvref.intensity import tint

__all__ = ["white_balance"]

_METHODS = ("gray-world", "white-patch")


def white_balance(
    image: ArrayLike, *, method: str = "gray-world", percentile: float = 100.0
) -> NDArray:
    """Balance the colour channels with one gain each: ``J_c = s_c I_c``.

    Parameters
    ----------
    image : (H, W, 3) or (H, W, 4) ndarray of uint8, uint16, float32 or float64
        Colour image; a fourth (alpha) channel is kept as it is.
    method : {"gray-world", "white-patch"}, optional
        "gray-world": the scene averages to gray, ``s_c = mean(I) / mean(I_c)``
        (the mean over all colour channels stays). "white-patch" (max-RGB): the
        brightest patch is white, ``s_c = white / p_c`` with ``p_c`` the channel's
        `percentile`.
    percentile : float, optional
        White-patch only: the percentile taken as the channel's white, in (0, 100];
        100 is the maximum, 99 ignores the brightest 1% (specular highlights).

    Returns
    -------
    ndarray, shape and dtype of `image`
        Integers rounded half to even and saturated (see `cvref.intensity.tint`).

    Raises
    ------
    ValueError
        If a channel is all zero (its gain would be infinite) or holds NaN.

    References
    ----------
    .. [1] G. Buchsbaum, "A spatial processor model for object colour perception",
       J. Franklin Inst. 310(1), 1980 (gray world).
    .. [2] E. H. Land and J. J. McCann, "Lightness and retinex theory", JOSA 61(1),
       1971 (white patch).

    Examples
    --------
    >>> img = np.array([[[200, 100, 50], [120, 60, 30]]], np.uint8)
    >>> white_balance(img, method="white-patch")
    array([[[255, 255, 255],
            [153, 153, 153]]], dtype=uint8)
    """
    img = check_image(image, channels=(3, 4))
    m = check_choice(method, "method", _METHODS)
    colour = img[..., :3].astype(np.float64)
    if np.isnan(colour).any():
        raise ValueError("image holds NaN; white balance needs finite channel statistics")
    if m == "gray-world":
        means = colour.reshape(-1, 3).mean(axis=0)
        ref = means.mean()
    else:
        p = check_real(percentile, "percentile")
        if not 0 < p <= 100:
            raise ValueError(f"percentile must be in (0, 100], got {p}")
        means = np.percentile(colour.reshape(-1, 3), p, axis=0)
        ref = float(np.iinfo(img.dtype).max) if img.dtype.kind == "u" else 1.0
    if np.any(means <= 0):
        raise ValueError(
            f"a channel of image is all zero (statistics {means.tolist()}); no gain fits"
        )
    gains = ref / means
    if img.shape[2] == 4:
        gains = np.append(gains, 1.0)
    return tint(img, gains)
