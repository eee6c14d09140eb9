"""RGB <-> gray."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.bands import map_rows
from cvref._core.dtypes import SUPPORTED_DTYPES, dtype_max
from cvref._core.errors import ShapeError
from cvref._core.validate import check_array, check_choice
from cvref.color._common import (
    colour_image,
    pixel_bands,
    rgb_planes,
    to_dtype,
    unit_scale,
    weighted_sum,
)
from cvref.color._transfer import linear_to_srgb, srgb_to_linear

__all__ = ["GRAY_WEIGHTS", "gray_to_rgb", "rgb_to_gray"]

#: Luma weights (R, G, B) by name.
GRAY_WEIGHTS: dict[str, tuple[float, float, float]] = {
    "bt601": (0.299, 0.587, 0.114),
    "bt709": (0.2126, 0.7152, 0.0722),
}


def rgb_to_gray(
    image: ArrayLike,
    *,
    weights: str | tuple[float, float, float] = "bt601",
    transfer: str | None = None,
    channel_order: str = "rgb",
) -> NDArray:
    """Weighted sum of the colour channels: ``Y = wR R + wG G + wB B``.

    Parameters
    ----------
    image : (..., 3) or (..., 4) ndarray of uint8, uint16, float32 or float64
        Colour image; a fourth (alpha) channel is ignored.
    weights : {"bt601", "bt709"} or (wR, wG, wB), optional
        BT.601 (0.299, 0.587, 0.114), the weights of OpenCV, MATLAB and JPEG; or
        BT.709 (0.2126, 0.7152, 0.0722), the luminance of sRGB primaries.
    transfer : {None, "srgb"}, optional
        None weights the values as given (gamma-encoded: *luma*, what OpenCV and
        MATLAB compute); "srgb" decodes to linear light first and encodes the
        result again (relative *luminance* shown as an sRGB gray).
    channel_order : {"rgb", "bgr"}, optional
        Memory order of the colour channels.

    Returns
    -------
    (...) ndarray, dtype of `image`
        Integers rounded half to even.

    Notes
    -----
    ==========  =============================================
    domain      [0, max]
    range       [0, max] when the weights sum to 1
    ==========  =============================================

    For integer images whose weights are short decimals (the named ones, or e.g.
    scikit-image's 0.2125, 0.7154, 0.0721) the result is the exact weighted sum
    rounded half to even, computed as an integer sum and one division. Otherwise
    the sum is taken in float64 and rounded once; for weights summing to 1 it is
    evaluated as ``G + wR (R - G) + wB (B - G)``, so gray pixels stay exactly gray.
    OpenCV's ``cvtColor`` uses 15-bit fixed-point weights (9798, 19235, 3735)/2^15
    and rounds half up (`cvref.compat.opencv.cvtColor`), so 8-bit results can differ by one level
    (conformance entry ``rgb_to_gray/opencv``). scikit-image's ``rgb2gray`` uses
    (0.2125, 0.7154, 0.0721) on the encoded values and returns float.

    Examples
    --------
    >>> rgb_to_gray(np.array([[[255, 0, 0], [0, 255, 0]]], np.uint8))
    array([[ 76, 150]], dtype=uint8)
    """
    img = colour_image(image)
    w = (
        GRAY_WEIGHTS[check_choice(weights, "weights", GRAY_WEIGHTS)]
        if isinstance(weights, str)
        else weights
    )
    if len(w) != 3 or not all(np.isfinite(w)):
        raise ValueError(
            f"weights must be 'bt601', 'bt709' or three finite numbers, got {weights!r}"
        )
    if transfer is not None:
        check_choice(transfer, "transfer", ("srgb",))
        scale = unit_scale(img.dtype)
        r, g, b = (p / scale for p in rgb_planes(img, channel_order))
        lin = w[0] * srgb_to_linear(r) + w[1] * srgb_to_linear(g) + w[2] * srgb_to_linear(b)
        return to_dtype(linear_to_srgb(lin) * scale, img.dtype)
    check_choice(channel_order, "channel_order", ("rgb", "bgr"))
    ri, bi = (0, 2) if channel_order == "rgb" else (2, 0)
    unit = abs(sum(w) - 1.0) < 1e-12
    exact = _decimal_weights(w, img.dtype)
    if exact is not None:
        memory = [0.0, 0.0, 0.0]
        memory[ri], memory[1], memory[bi] = exact[0]
        return _exact_luma(img, np.array(memory), exact[1])

    if img.dtype == np.float32:
        # float64 products summed in float64 and rounded once to float32; a gray
        # pixel x gives x (1 + O(1e-16)), which rounds back to x
        memory = [0.0, 0.0, 0.0]
        memory[ri], memory[1], memory[bi] = w
        weights = np.array(memory)

        def kernel(block: NDArray, out: NDArray) -> None:
            out[:, 0] = weighted_sum(block[:, :3].astype(np.float64), weights)

        if img.ndim == 1:
            return pixel_bands(img[None], kernel, img.dtype, channels=1)[0, 0]
        return pixel_bands(img, kernel, img.dtype, channels=1)[..., 0]

    def luma(block: NDArray[np.float64]) -> NDArray:
        r, g, b = block[..., ri], block[..., 1], block[..., bi]
        # for unit weights G + wR (R - G) + wB (B - G): the same sum, and gray stays gray
        y = g + w[0] * (r - g) + w[2] * (b - g) if unit else w[0] * r + w[1] * g + w[2] * b
        return to_dtype(y, img.dtype)

    if img.ndim < 2:
        return luma(img.astype(np.float64))
    rows = img.reshape(-1, img.shape[-2], img.shape[-1])  # (..., W, C) -> (rows, W, C)
    out = map_rows(rows, luma, img.dtype, shape=rows.shape[:2])
    return out.reshape(img.shape[:-1])


def _decimal_weights(
    w: tuple[float, float, float], dtype: np.dtype
) -> tuple[tuple[int, int, int], int] | None:
    """Integer weights and their divisor 10^k when `w` are short decimals, for integers.

    Then ``sum(k_i x_i) / 10^k`` is exact in float32 (uint8, k <= 4) or float64
    (uint16, k <= 6), and one correctly rounded division rounds it exactly: a tie
    of the exact value is representable, and other values are at least 10^-k away
    from one, far more than the division's error.
    """
    if dtype.kind != "u":
        return None
    for k in range(5 if dtype == np.uint8 else 7):
        scaled = [round(x * 10**k) for x in w]
        if all(abs(x * 10**k - n) < 1e-9 * 10**k for x, n in zip(w, scaled, strict=True)):
            if min(scaled) < 0:
                return None
            return (scaled[0], scaled[1], scaled[2]), 10**k
    return None


def _exact_luma(img: NDArray, memory_weights: NDArray, divisor: int) -> NDArray:
    """Integer luma rounded exactly: an integer weighted sum, one division, rounding."""
    ct = np.float32 if img.dtype == np.uint8 else np.float64
    weights = memory_weights.astype(ct)
    top = dtype_max(img.dtype)

    def kernel(block: NDArray, out: NDArray) -> None:
        y = weighted_sum(block[:, :3].astype(ct), weights)  # exact: integers below 2^24
        y /= ct(divisor)
        np.rint(y, out=y)
        np.minimum(y, top, out=y)
        out[:, 0] = y

    if img.ndim == 1:
        return pixel_bands(img[None], kernel, img.dtype, channels=1)[0, 0]
    return pixel_bands(img, kernel, img.dtype, channels=1)[..., 0]


def gray_to_rgb(image: ArrayLike, *, alpha: bool = False) -> NDArray:
    """Replicate a gray image into three channels (and an opaque alpha if asked).

    Parameters
    ----------
    image : (H, W) ndarray of uint8, uint16, float32 or float64
        Gray image.
    alpha : bool, optional
        Add a fourth channel at the dtype's white (255, 65535 or 1.0).

    Returns
    -------
    (H, W, 3) or (H, W, 4) ndarray, dtype of `image`

    Examples
    --------
    >>> gray_to_rgb(np.array([[7]], np.uint8), alpha=True)
    array([[[  7,   7,   7, 255]]], dtype=uint8)
    """
    img = check_array(image, "image", dtypes=SUPPORTED_DTYPES, ndim=2)
    if img.size == 0:
        raise ShapeError(f"image must not be empty, got shape {img.shape}")
    out = np.repeat(img[..., None], 4 if alpha else 3, axis=-1)
    if alpha:
        out[..., 3] = dtype_max(img.dtype)
    return out
