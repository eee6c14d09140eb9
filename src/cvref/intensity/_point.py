"""Point (brightness) operations: each output pixel depends on its input pixel only.

Shared conventions (see :mod:`cvref._core.dtypes`): integer images are evaluated as
the formula in float64 on every level, rounded half to even and saturated, through
a look-up table, so results equal the formula rounded once. Float images are
evaluated in float64 and cast back, values outside [0, 1] are kept, NaN stays NaN.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.bands import BAND_ELEMENTS, map_rows
from cvref._core.dtypes import dtype_max, dtype_range, is_integer, saturate
from cvref._core.validate import check_choice, check_image, check_real
from cvref.intensity._lut import apply_lut

__all__ = [
    "adjust_brightness",
    "contrast_stretch",
    "gamma_correct",
    "minmax_stretch",
    "negative",
    "quantize",
    "tint",
]


def _levels(dtype: np.dtype) -> NDArray[np.float64]:
    return np.arange(1 << (8 * dtype.itemsize), dtype=np.float64)


def _pointwise(img: NDArray, formula: Callable[[NDArray[np.float64]], NDArray]) -> NDArray:
    """Apply `formula` (float64 in, float64 out) through a table or directly."""
    if is_integer(img.dtype):
        return apply_lut(img, saturate(formula(_levels(img.dtype)), img.dtype))
    return map_rows(img, formula)


def _channel_values(
    values: float | Sequence[float] | ArrayLike, img: NDArray, name: str
) -> NDArray:
    channels = 1 if img.ndim == 2 else img.shape[2]
    arr = np.asarray(values, dtype=np.float64) if not isinstance(values, str) else None
    if arr is None or arr.ndim > 1 or (arr.ndim == 1 and arr.size not in (1, channels)):
        raise ValueError(
            f"{name} must be a number or a sequence of {channels} numbers (one per channel), "
            f"got {values!r}"
        )
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {values!r}")
    return np.broadcast_to(arr.reshape(-1), (channels,)).copy()


def negative(image: ArrayLike) -> NDArray:
    """Photographic negative: ``J = max - I``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image; max is 255, 65535 or 1.0.

    Returns
    -------
    ndarray, same shape and dtype as `image`

    Notes
    -----
    ======  ======================================
    domain  [0, max]; floats outside are accepted
    range   [0, max]; floats map ``x -> 1 - x``
    ======  ======================================

    Exact for every dtype (integers never wrap: ``max - I`` stays in range). Equals
    ``cv2.bitwise_not`` for unsigned integers and ``skimage.util.invert`` for every
    supported dtype (conformance entries ``negative/opencv``, ``negative/skimage``).

    Examples
    --------
    >>> negative(np.array([[0, 100, 255]], np.uint8))
    array([[255, 155,   0]], dtype=uint8)
    """
    img = check_image(image)
    return np.subtract(img.dtype.type(dtype_max(img.dtype)), img, dtype=img.dtype)


def tint(image: ArrayLike, scale: float | Sequence[float]) -> NDArray:
    """Per-channel gain (colour balance, tint): ``J_c = s_c * I_c``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    scale : float or sequence of C floats
        Gains s_c >= 0, one per channel or one for all.

    Returns
    -------
    ndarray, same shape and dtype as `image`

    Raises
    ------
    ValueError
        If `scale` has the wrong length, a negative or a non-finite gain.

    Notes
    -----
    ======  ==============================================================
    domain  [0, max]
    range   [0, max] for integers (rounded half to even, saturated); floats
            are not clipped
    ======  ==============================================================

    Examples
    --------
    >>> tint(np.array([[[100, 100, 100]]], np.uint8), (1.2, 1.0, 0.5))
    array([[[120, 100,  50]]], dtype=uint8)
    """
    img = check_image(image)
    gains = _channel_values(scale, img, "scale")
    if np.any(gains < 0):
        raise ValueError(f"scale must be >= 0 in every channel, got {scale!r}")
    if is_integer(img.dtype):
        if img.ndim == 2 or np.all(gains == gains[0]):
            table = saturate(_levels(img.dtype) * gains[0], img.dtype)
        else:
            table = saturate(_levels(img.dtype)[:, None] * gains[None, :], img.dtype)
        return apply_lut(img, table)
    factor = gains[0] if img.ndim == 2 else gains
    return map_rows(img, lambda x: np.multiply(x, factor, out=x))


def adjust_brightness(image: ArrayLike, offset: float) -> NDArray:
    """Brightness offset: ``J = I + b``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    offset : float
        b, in the image's units: levels for integer images (e.g. 40), a fraction of
        white for float images (e.g. 0.15).

    Returns
    -------
    ndarray, same shape and dtype as `image`

    Notes
    -----
    Integers are rounded half to even and saturated (``250 + 10 -> 255``, never
    ``4``); floats are not clipped. Equals ``cv2.add(image, offset)`` for a gray
    uint8 image and an integral offset.

    Examples
    --------
    >>> adjust_brightness(np.array([[10, 250]], np.uint8), 10)
    array([[ 20, 255]], dtype=uint8)
    """
    img = check_image(image)
    b = check_real(offset, "offset")
    return _pointwise(img, lambda x: x + b)


def contrast_stretch(image: ArrayLike, alpha: float, beta: float = 0.0) -> NDArray:
    """Linear contrast stretch: ``J = alpha * I + beta``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    alpha : float
        Gain (contrast); > 1 stretches, between 0 and 1 compresses, < 0 inverts.
    beta : float, optional
        Offset (brightness) in the image's units. Default 0.

    Returns
    -------
    ndarray, same shape and dtype as `image`

    Notes
    -----
    Integers: ``saturate(round_half_even(alpha * I + beta))`` evaluated in float64.
    OpenCV's ``convertScaleAbs`` and ``convertTo`` compute the same map in float32
    (see `cvref.compat.opencv.convertScaleAbs`); the float64 result here can differ
    from them by one level where float32 rounding crosses a tie.

    Examples
    --------
    >>> contrast_stretch(np.array([[50, 100, 200]], np.uint8), 2.0, -50)
    array([[ 50, 150, 255]], dtype=uint8)
    """
    img = check_image(image)
    a = check_real(alpha, "alpha")
    b = check_real(beta, "beta")
    return _pointwise(img, lambda x: a * x + b)


def minmax_stretch(
    image: ArrayLike,
    out_range: tuple[float, float] | None = None,
    *,
    per_channel: bool = False,
) -> NDArray:
    """Stretch the image's own [min, max] linearly onto `out_range`.

    ``J = lo + (I - min) * (hi - lo) / (max - min)``

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image; must be finite.
    out_range : (lo, hi), optional
        Target range; default the dtype's range (0..255, 0..65535, 0..1). ``lo > hi``
        inverts.
    per_channel : bool, optional
        Use each channel's own min and max instead of the global ones.

    Returns
    -------
    ndarray, same shape and dtype as `image`

    Raises
    ------
    ValueError
        If `image` holds NaN or infinity, or `out_range` is not two finite numbers.

    Notes
    -----
    A constant image (or channel) maps to ``lo``, as ``cv2.normalize`` with
    ``NORM_MINMAX`` does. Integers are rounded half to even and saturated; OpenCV
    evaluates the same map in float32 (`cvref.compat.opencv.normalize`).
    ``skimage.exposure.rescale_intensity`` truncates instead of rounding.

    Examples
    --------
    >>> minmax_stretch(np.array([[10, 20, 30]], np.uint8))
    array([[  0, 128, 255]], dtype=uint8)
    """
    img = check_image(image)
    if out_range is None:
        lo, hi = (float(v) for v in dtype_range(img.dtype))
    else:
        if len(out_range) != 2:
            raise ValueError(f"out_range must be (lo, hi), got {out_range!r}")
        lo = check_real(out_range[0], "out_range[0]")
        hi = check_real(out_range[1], "out_range[1]")
    if img.dtype.kind == "f" and not np.all(np.isfinite(img)):
        raise ValueError("image must be finite for minmax_stretch (it holds NaN or inf)")
    axis = (0, 1) if per_channel and img.ndim == 3 else None
    vmin = np.min(img, axis=axis).astype(np.float64)
    vmax = np.max(img, axis=axis).astype(np.float64)
    span = vmax - vmin
    safe = np.where(span > 0, span, np.inf)  # a constant image maps to lo
    width = hi - lo

    def stretch(x: NDArray[np.float64]) -> NDArray[np.float64]:
        t = (x - vmin) / safe  # exactly 0 at min and 1 at max
        # Two-sided lerp: exact at both ends (lo + width * 1 may miss hi by an ulp).
        out = np.where(t < 0.5, lo + width * t, hi - width * (1.0 - t))
        return saturate(out, img.dtype) if is_integer(img.dtype) else out

    return map_rows(img, stretch)


def gamma_correct(image: ArrayLike, gamma: float, *, gain: float | None = None) -> NDArray:
    """Power law (gamma correction): ``J = A * I**gamma``.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image, >= 0. Float images are nominally in [0, 1].
    gamma : float
        Exponent, > 0. Values below 1 brighten, above 1 darken.
    gain : float, optional
        A. Default ``max ** (1 - gamma)`` so that [0, max] maps onto itself
        (``J = max * (I / max) ** gamma``).

    Returns
    -------
    ndarray, same shape and dtype as `image`

    Raises
    ------
    ValueError
        If `gamma` <= 0 or is not finite, or `image` has negative values.

    Notes
    -----
    ========  ===============================================================
    domain    [0, max] (max = 255, 65535 or 1)
    range     [0, max] with the default gain; integers rounded half to even
              and saturated
    ========  ===============================================================

    Integer input goes through a table of ``max + 1`` entries evaluated in float64,
    so the result equals the formula rounded once. float64 input is evaluated with
    ``np.power`` in float64. float32 input is evaluated in float32 in cache-sized
    bands: ``np.power`` with `gamma` rounded to float32, corrected to first order
    for that rounding (``y += y * (gamma - float32(gamma)) * ln(I)``, with ``ln(I)``
    read off the float's bits), within 2 ulp of the exact value (measured: at most
    1.55 ulp, and about 75% of pixels are the correctly rounded value). ``gamma``
    of 0.5, 1 and 2 take the exactly rounded ``sqrt``, copy and square. NaN stays
    NaN. ``np.power`` in float32 alone, which scikit-image uses, is up to about
    30-60 ulp off for small I and large gamma.

    Differences: ``skimage.exposure.adjust_gamma`` (`cvref.compat.skimage.adjust_gamma`)
    takes its gain as a multiplier of the normalised law and truncates instead of
    rounding for uint16 (conformance entry ``gamma_correct/skimage``). OpenCV has no
    gamma function; ``cv2.LUT`` with a table rounded half to even equals this
    function for uint8 (entry ``gamma_correct/opencv-lut``).

    References
    ----------
    .. [1] R. C. Gonzalez and R. E. Woods, *Digital Image Processing*, 4th ed.,
       section 3.2, "power-law (gamma) transformations".

    Examples
    --------
    >>> gamma_correct(np.array([[0, 64, 255]], np.uint8), 0.5)
    array([[  0, 128, 255]], dtype=uint8)
    """
    img = check_image(image)
    g = check_real(gamma, "gamma", positive=True)
    top = float(dtype_max(img.dtype))
    a = top ** (1.0 - g) if gain is None else check_real(gain, "gain")
    if img.dtype.kind == "f":
        if a == 1.0 and g in (0.5, 1.0, 2.0):  # correctly rounded in the image's dtype
            _check_nonnegative(img)
            return {0.5: np.sqrt, 1.0: np.copy, 2.0: np.square}[g](img)
        return _float_power(img, g, a)
    if gain is None:
        return _pointwise(img, lambda x: top * (x / top) ** g)
    return _pointwise(img, lambda x: a * x**g)


def _check_nonnegative(values: NDArray) -> None:
    if values.size and np.min(values) < 0:  # NaN is let through (and stays NaN)
        raise ValueError(
            "image must be >= 0 for gamma_correct, got negative values; "
            "clip it first, e.g. np.clip(image, 0, None)"
        )


def _float_power(img: NDArray, g: float, a: float) -> NDArray:
    """``a * img ** g`` band by band.

    float64: ``np.power`` in float64. float32: ``np.power`` in float32 with the
    exponent rounded to float32 (``g32``), then corrected to first order for that
    rounding, ``y += y * (g - g32) * ln(x)``. Since ``|g - g32| <= 2**-25 g``, the
    correction needs ``ln(x)`` to about 1e-2 only: it is read off the float's bits
    (``(bits(x) - bits(1)) * ln 2 / 2**23``, error < 0.06), which costs far less
    than a logarithm. Together: within 2 ulp (measured 1.55), where ``np.power``
    alone is up to ~60 ulp off.
    """
    src = np.ascontiguousarray(img).reshape(-1)
    out = np.empty(src.size, img.dtype)
    band = BAND_ELEMENTS // 2
    g32 = np.float32(g)
    scale = np.float32((g - float(g32)) * math.log(2) / 2**23)
    one = np.int32(0x3F800000)  # the bits of 1.0f
    scratch = np.empty(min(band, src.size), np.float32)
    tiny = np.finfo(np.float32).tiny
    for start in range(0, src.size, band):
        part = src[start : start + band]
        _check_nonnegative(part)  # on data already in cache
        y = out[start : start + part.size]
        if img.dtype == np.float64:
            np.power(part, g, out=y)
        else:
            np.power(part, g32, out=y)
            if scale == 0:
                pass
            elif np.min(part) >= tiny and np.isfinite(np.max(part)):  # normal numbers
                t = scratch[: part.size]
                np.subtract(part.view(np.int32), one, out=t, casting="unsafe")
                t *= scale
                t *= y
                y += t
            else:  # zeros, subnormals, inf, NaN: the true logarithm, non-finite terms dropped
                with np.errstate(divide="ignore", invalid="ignore"):
                    t = np.log(part) * np.float32(g - float(g32)) * y
                t[~np.isfinite(t)] = 0
                y += t
        if a != 1.0:
            y *= img.dtype.type(a)
    return out.reshape(img.shape)


_RECONSTRUCT = ("floor", "midpoint", "spread")


def quantize(image: ArrayLike, bits: int, *, reconstruct: str = "floor") -> NDArray:
    """Reduce the bit depth to `bits`: ``2**bits`` levels, stored in the same dtype.

    Parameters
    ----------
    image : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    bits : int
        Bits kept, 1 .. 8 for uint8, 1 .. 16 for uint16, 1 .. 24 for floats.
    reconstruct : {"floor", "midpoint", "spread"}, optional
        The value each level is stored as. With step ``s = 2**(depth - bits)`` and
        level ``q = floor(I / s)``:

        - "floor": ``q * s``, the lower edge (drop the low bits: ``I & ~(s - 1)``);
        - "midpoint": ``q * s + s / 2`` (integers: rounded down), the bin centre;
        - "spread": ``round(q * max / (2**bits - 1))``, so that the levels span
          [0, max] (1 bit gives 0 and 255).

    Returns
    -------
    ndarray, same shape and dtype as `image`

    Notes
    -----
    Floats use ``q = clip(floor(I * 2**bits), 0, 2**bits - 1)`` on [0, 1] and the
    same three reconstructions (``q / 2**bits``, ``(q + 0.5) / 2**bits``,
    ``q / (2**bits - 1)``); NaN stays NaN. Every mode is idempotent.

    Examples
    --------
    >>> quantize(np.array([[0, 100, 255]], np.uint8), 1, reconstruct="spread")
    array([[  0,   0, 255]], dtype=uint8)
    >>> quantize(np.array([[0, 100, 255]], np.uint8), 4)
    array([[  0,  96, 240]], dtype=uint8)
    """
    img = check_image(image)
    mode = check_choice(reconstruct, "reconstruct", _RECONSTRUCT)
    depth = 8 * img.dtype.itemsize if is_integer(img.dtype) else 24
    if isinstance(bits, (bool, np.bool_)) or not isinstance(bits, (int, np.integer)):
        raise TypeError(f"bits must be an int, got {type(bits).__name__}")
    if not 1 <= bits <= depth:
        raise ValueError(f"bits must be in 1 .. {depth} for a {img.dtype} image, got {bits}")
    n = 1 << int(bits)
    if is_integer(img.dtype):
        step = 1 << (depth - int(bits))
        top = float(dtype_max(img.dtype))

        def formula(x: NDArray[np.float64]) -> NDArray[np.float64]:
            q = np.floor(x / step)
            if mode == "floor":
                return q * step
            if mode == "midpoint":
                return q * step + step // 2
            return q * top / (n - 1)

        return _pointwise(img, formula)
    q = np.clip(np.floor(img.astype(np.float64) * n), 0, n - 1)
    if mode == "floor":
        out = q / n
    elif mode == "midpoint":
        out = (q + 0.5) / n
    else:
        out = q / (n - 1)
    return out.astype(img.dtype)
