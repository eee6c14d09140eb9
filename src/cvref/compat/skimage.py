"""scikit-image compatibility profile: the same names, signatures and results.

``from cvref.compat import skimage as ski`` then ``ski.adjust_gamma(image, 0.5)``
gives the pixels of ``skimage.exposure.adjust_gamma(image, 0.5)`` (0.26.0), bit for
bit, on the supported inputs; every function is a conformance entry
``<name>/skimage``.

Supported dtypes: uint8, uint16, float32, float64 (and bool where scikit-image
takes it). Where scikit-image's integer arithmetic would wrap around (a negative
gain, a log gain above 1), this profile raises ``ValueError`` instead of returning
wrapped values.

What scikit-image does differently from the cvref core, and this profile
reproduces: ``img_as_float`` multiplies by ``1/max`` instead of dividing; float to
integer conversions round in the input's float dtype; uint16 to uint8 takes the top
byte; ``adjust_gamma`` and ``adjust_log`` truncate for every dtype but uint8 and
work in float32 for float32 images; ``rescale_intensity`` truncates integer
outputs; ``mean_squared_error`` squares float32 differences in float32.

Colour (``skimage.color``, in `cvref.compat._skimage_color`): ``rgb2gray``,
``gray2rgb``, ``rgb2hsv``, ``hsv2rgb``, ``rgb2xyz``, ``xyz2rgb``, ``xyz2lab``,
``lab2xyz``, ``rgb2lab``, ``lab2rgb``, ``xyz2luv``, ``luv2xyz``, ``rgb2luv``,
``luv2rgb``, ``rgb2ycbcr``, ``ycbcr2rgb``, ``rgb2yuv``, ``yuv2rgb``,
``deltaE_cie76``, ``deltaE_ciede2000``: scikit-image's rounded constants
(0.008856, 7.787, its white table and matrices with their numerical inverses),
float32 arithmetic for float32 input, its clipping (``xyz2rgb`` to [0, 1], negative
Z in ``lab2xyz`` with a warning) and its ``channel_axis``, ``illuminant`` and
``observer`` arguments.
"""

from __future__ import annotations

import itertools
import math
import warnings
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import SUPPORTED_DTYPES
from cvref._core.errors import ShapeError
from cvref._core.validate import check_array, check_real
from cvref.compat._skimage_color import *  # noqa: F403 (skimage.color)
from cvref.compat._skimage_color import __all__ as _color_all
from cvref.compat._skimage_geometry import *  # noqa: F403 (skimage.transform)
from cvref.compat._skimage_geometry import __all__ as _geometry_all
from cvref.intensity import apply_lut, negative

# isort: split
# after _skimage_geometry: its transform classes, with scikit-image's estimation added
from cvref.compat._skimage_estimation import *  # noqa: F403 (estimation, ransac)
from cvref.compat._skimage_estimation import __all__ as _estimation_all

__all__ = [
    "adjust_gamma",
    "adjust_log",
    "cumulative_distribution",
    "equalize_adapthist",
    "equalize_hist",
    "histogram",
    "img_as_float",
    "img_as_ubyte",
    "img_as_uint",
    "invert",
    "mean_squared_error",
    "peak_signal_noise_ratio",
    "rescale_intensity",
    *_color_all,
    *_geometry_all,
    *(n for n in _estimation_all if n not in _geometry_all),
]

_DTYPES = (*SUPPORTED_DTYPES, np.dtype(bool))

#: scikit-image's nominal range per dtype name: integers their full range, floats
#: (-1, 1), plus the 10/12/14-bit names that map to uint16.
_NAMED_RANGES: dict[str, tuple[float, float]] = {
    "bool": (0, 1),
    "uint8": (0, 255),
    "uint16": (0, 65535),
    "uint10": (0, 1023),
    "uint12": (0, 4095),
    "uint14": (0, 16383),
    "int8": (-128, 127),
    "int16": (-32768, 32767),
    "float16": (-1.0, 1.0),
    "float32": (-1.0, 1.0),
    "float64": (-1.0, 1.0),
    "float": (-1.0, 1.0),
}
_NAMED_DTYPES = {"uint10": np.uint16, "uint12": np.uint16, "uint14": np.uint16, "float": np.float64}
_NEGATIVE = (
    "Image Correction methods work correctly only on images with non-negative values. "
    "Use skimage.exposure.rescale_intensity."
)


def _image(image: ArrayLike, name: str = "image") -> NDArray:
    return check_array(image, name, dtypes=_DTYPES)


def _scale(dt: np.dtype) -> float:
    return float(np.iinfo(dt).max) if dt.kind in "ui" else 1.0


def invert(image: ArrayLike, signed_float: bool = False) -> NDArray:
    """``skimage.util.invert``: ``max - x`` for unsigned, ``1 - x`` (or ``-x``) for floats."""
    img = _image(image)
    if img.dtype == bool:
        return ~img
    if signed_float and img.dtype.kind == "f":
        return -img
    return (
        negative(img) if img.ndim in (2, 3) else np.subtract(img.dtype.type(_scale(img.dtype)), img)
    )


def adjust_gamma(image: ArrayLike, gamma: float = 1, gain: float = 1) -> NDArray:
    """``skimage.exposure.adjust_gamma``: ``gain * max * (x / max) ** gamma``.

    uint8 goes through a table rounded half to even (clipped at 255); every other
    dtype is computed in its own float type (float64 for integers) and truncated.
    """
    img = _image(image)
    g = check_real(gamma, "gamma")
    k = check_real(gain, "gain")
    if g < 0:
        raise ValueError("Gamma should be a non-negative real number.")
    if k < 0:
        raise ValueError(f"gain must be >= 0 (scikit-image would wrap around), got {k}")
    if img.dtype == np.uint8:
        table = (np.arange(256) * (1 / 255)) ** g * (255 * k)
        return apply_lut(img, np.minimum(np.rint(table), 255).astype(np.uint8))
    if np.any(img < 0):
        raise ValueError(_NEGATIVE)
    scale = _scale(img.dtype)
    out = (img / scale) ** g * scale * k
    return _truncate(out, img.dtype)


def _truncate(values: NDArray, dtype: np.dtype) -> NDArray:
    """``values.astype(dtype)``: truncation toward zero, refusing to wrap around."""
    if dtype.kind in "ui":
        top = np.iinfo(dtype).max
        if np.any(values >= top + 1):
            raise ValueError(
                f"result exceeds {top}; scikit-image would wrap around here, lower the gain"
            )
        with np.errstate(invalid="ignore"):
            return np.where(np.isnan(values), 0, values).astype(dtype)
    return values.astype(dtype)


def adjust_log(image: ArrayLike, gain: float = 1, inv: bool = False) -> NDArray:
    """``skimage.exposure.adjust_log``: ``gain * max * log2(1 + x / max)`` (or its inverse),
    truncated to the input dtype."""
    img = _image(image)
    k = check_real(gain, "gain")
    if np.any(img < 0):
        raise ValueError(_NEGATIVE)
    scale = _scale(img.dtype)
    x = img / scale
    out = (2**x - 1) * scale * k if inv else np.log2(1 + x) * scale * k
    return _truncate(out, img.dtype)


def _float_type(dt: np.dtype) -> type:
    if dt == np.float16:
        return np.float32
    return dt.type if dt in (np.float32, np.float64) else np.float64


def _range_key(r: Any) -> str | None:
    if isinstance(r, str):
        return r if r in _NAMED_RANGES else None
    if isinstance(r, type) and r is not bool and issubclass(r, np.generic | float | int):
        name = np.dtype(r).name
        return name if name in _NAMED_RANGES else None
    if r is bool:
        return "bool"
    return None


def rescale_intensity(
    image: ArrayLike,
    in_range: str | tuple[float, float] | type = "image",
    out_range: str | tuple[float, float] | type = "dtype",
) -> NDArray:
    """``skimage.exposure.rescale_intensity``: clip to `in_range`, map linearly onto `out_range`.

    Ranges are 'image' (its min and max), 'dtype' (the dtype's nominal range, with
    the negative half dropped when the input range is >= 0), a dtype name ('uint8',
    'uint10', 'float32', ...) or type, or a (min, max) pair. A pair as `out_range`
    gives a float output; a name or type gives that dtype. Integer outputs are
    truncated, not rounded.
    """
    img = _image(image)
    if isinstance(out_range, str) and out_range in ("dtype", "image"):
        out_dtype: type = img.dtype.type
    elif isinstance(out_range, (tuple, list)):
        out_dtype = _float_type(img.dtype)
    else:
        key = _range_key(out_range)
        if key is None:
            raise ValueError(
                "Incorrect value for out_range, should be a valid image data type or a pair "
                f"of values, got {out_range}."
            )
        out_dtype = _NAMED_DTYPES[key] if key in _NAMED_DTYPES else np.dtype(key).type

    def limits(r: Any, clip_negative: bool = False) -> tuple[float, float]:
        if isinstance(r, str) and r == "dtype":
            r = img.dtype.name
        if isinstance(r, str) and r == "image":
            return float(np.min(img)), float(np.max(img))
        key = _range_key(r)
        if key is not None:
            lo, hi = _NAMED_RANGES[key]
            return (0.0 if clip_negative else float(lo)), float(hi)
        if not isinstance(r, (tuple, list)) or len(r) != 2:
            raise ValueError(
                f"a range must be 'image', 'dtype', a dtype name or (min, max), got {r!r}"
            )
        return float(r[0]), float(r[1])

    imin, imax = limits(in_range)
    omin, omax = limits(out_range, clip_negative=imin >= 0)
    if np.isnan([imin, imax, omin, omax]).any():
        warnings.warn(
            "One or more intensity levels are NaN. Rescaling will broadcast NaN to the full "
            "image. Provide intensity levels yourself to avoid this. E.g. with np.nanmin(image), "
            "np.nanmax(image).",
            stacklevel=2,
        )
    x = np.clip(img, imin, imax)
    if imin != imax:
        x = (x - imin) / (imax - imin)
        out = x * (omax - omin) + omin
    else:
        out = np.clip(x, omin, omax)
    dt = np.dtype(out_dtype)
    if dt.kind in "ui":
        with np.errstate(invalid="ignore"):
            return np.asarray(np.where(np.isnan(out), 0, out)).astype(dt)
    return np.asarray(out, dtype=dt)


def img_as_float(image: ArrayLike, force_copy: bool = False) -> NDArray:
    """``skimage.util.img_as_float``: integers times ``1/max`` in float64; floats unchanged."""
    img = _image(image)
    if img.dtype.kind == "f":
        return img.copy() if force_copy else img
    if img.dtype == bool:
        return img.astype(np.float64)
    return img.astype(np.float64) * (1.0 / np.iinfo(img.dtype).max)


def _float_to_int(img: NDArray, dtype: type) -> NDArray:
    if np.min(img) < -1 or np.max(img) > 1:
        raise ValueError("Images of type float must be between -1 and 1.")
    ft = img.dtype.type
    out = np.rint(np.clip(img, 0, 1) * ft(np.iinfo(dtype).max))
    with np.errstate(invalid="ignore"):
        return np.where(np.isnan(out), 0, out).astype(dtype)


def img_as_ubyte(image: ArrayLike, force_copy: bool = False) -> NDArray:
    """``skimage.util.img_as_ubyte``: floats in [-1, 1] rounded (negatives to 0); uint16 by
    its top byte (``x >> 8``), or unscaled with a warning when its maximum fits in uint8."""
    img = _image(image)
    if img.dtype == np.uint8:
        return img.copy() if force_copy else img
    if img.dtype == bool:
        return img.astype(np.uint8) * np.uint8(255)
    if img.dtype.kind == "f":
        return _float_to_int(img, np.uint8)
    if img.max() <= 255:
        warnings.warn(
            f"Downcasting {img.dtype} to uint8 without scaling because max value {img.max()} "
            "fits in uint8",
            stacklevel=2,
        )
        return img.astype(np.uint8)
    return (img >> 8).astype(np.uint8)


def img_as_uint(image: ArrayLike, force_copy: bool = False) -> NDArray:
    """``skimage.util.img_as_uint``: floats in [-1, 1] rounded (negatives to 0); uint8 times 257."""
    img = _image(image)
    if img.dtype == np.uint16:
        return img.copy() if force_copy else img
    if img.dtype == bool:
        return img.astype(np.uint16) * np.uint16(65535)
    if img.dtype.kind == "f":
        return _float_to_int(img, np.uint16)
    return img.astype(np.uint16) * np.uint16(257)


def _pair(image0: ArrayLike, image1: ArrayLike, names: tuple[str, str]) -> tuple[NDArray, NDArray]:
    a = _image(image0, names[0])
    b = _image(image1, names[1])
    if a.shape != b.shape:
        raise ShapeError("Input images must have the same dimensions.")
    return a, b


def mean_squared_error(image0: ArrayLike, image1: ArrayLike) -> np.float64:
    """``skimage.metrics.mean_squared_error``: the difference and its square in the
    inputs' float type (float32 stays float32), the mean accumulated in float64."""
    a, b = _pair(image0, image1, ("image0", "image1"))
    ft = np.result_type(_float_type(a.dtype), _float_type(b.dtype))
    d = a.astype(ft) - b.astype(ft)
    return np.mean(d * d, dtype=np.float64)


def peak_signal_noise_ratio(
    image_true: ArrayLike, image_test: ArrayLike, *, data_range: float | None = None
) -> np.float64:
    """``skimage.metrics.peak_signal_noise_ratio``: ``10 log10(R**2 / mse)``.

    With no `data_range`, R comes from `image_true`'s dtype: 255, 65535, or for
    floats 1 (2 when `image_true` has negative values); values outside (-1, 1) then
    raise. Identical images give inf.
    """
    a, b = _pair(image_true, image_test, ("image_true", "image_test"))
    if data_range is None:
        if a.dtype != b.dtype:
            warnings.warn(
                "Inputs have mismatched dtype.  Setting data_range based on image_true.",
                stacklevel=2,
            )
        dmin, dmax = (-1.0, 1.0) if a.dtype.kind == "f" else (0.0, _scale(a.dtype))
        tmin, tmax = np.min(a), np.max(a)
        if tmax > dmax or tmin < dmin:
            raise ValueError(
                "image_true has intensity values outside the range expected for its data "
                "type. Please manually specify the data_range."
            )
        data_range = dmax if tmin >= 0 else dmax - dmin
    err = mean_squared_error(a, b)
    with np.errstate(divide="ignore"):
        return np.float64(10 * np.log10(float(data_range) ** 2 / err))


def _one_histogram(img: NDArray, nbins: int, source_range: str) -> tuple[NDArray, NDArray]:
    if img.dtype.kind in "ui":
        if source_range == "image":
            lo, hi = int(np.min(img)), int(np.max(img))
        else:
            info = np.iinfo(img.dtype)
            lo, hi = int(info.min), int(info.max)
        counts = np.bincount((img.reshape(-1).astype(np.int64) - lo), minlength=hi - lo + 1)
        return counts, np.arange(lo, hi + 1)
    value_range = None if source_range == "image" else (-1, 1)
    counts, edges = np.histogram(img, bins=nbins, range=value_range)
    return counts, (edges[:-1] + edges[1:]) / 2.0


def histogram(
    image: ArrayLike,
    nbins: int = 256,
    source_range: str = "image",
    normalize: bool = False,
    *,
    channel_axis: int | None = None,
) -> tuple[NDArray, NDArray]:
    """``skimage.exposure.histogram``: (counts, bin centres).

    Integer images get one bin per integer from their min to max ('image') or over
    the dtype's range ('dtype'), whatever `nbins` says; float images `nbins` equal
    bins over [min, max] ('image') or [-1, 1] ('dtype'). With `channel_axis`, one row
    of counts per channel over a common range.
    """
    img = _image(image)
    if source_range not in ("image", "dtype"):
        raise ValueError(f"source_range must be 'image' or 'dtype', got {source_range!r}")
    if channel_axis is None:
        counts, centres = _one_histogram(img, nbins, source_range)
    else:
        planes = np.moveaxis(img, channel_axis, -1)
        if img.dtype.kind in "ui" and source_range == "image":
            lo, hi = int(np.min(img)), int(np.max(img))
            rows = [
                np.bincount(planes[..., c].reshape(-1).astype(np.int64) - lo, minlength=hi - lo + 1)
                for c in range(planes.shape[-1])
            ]
            counts, centres = np.stack(rows), np.arange(lo, hi + 1)
        elif img.dtype.kind in "ui":
            rows = [
                _one_histogram(planes[..., c], nbins, "dtype")[0] for c in range(planes.shape[-1])
            ]
            counts, centres = np.stack(rows), _one_histogram(planes[..., 0], nbins, "dtype")[1]
        else:
            value_range = (np.min(img), np.max(img)) if source_range == "image" else (-1, 1)
            rows = []
            for c in range(planes.shape[-1]):
                row, edges = np.histogram(planes[..., c], bins=nbins, range=value_range)
                rows.append(row)
            counts, centres = np.stack(rows), (edges[:-1] + edges[1:]) / 2.0
    if normalize:
        with np.errstate(invalid="ignore", divide="ignore"):  # no value in range: NaN, as skimage
            counts = counts / np.sum(counts, axis=-1, keepdims=counts.ndim > 1)
    return counts, centres


def cumulative_distribution(image: ArrayLike, nbins: int = 256) -> tuple[NDArray, NDArray]:
    """``skimage.exposure.cumulative_distribution``: (cdf, bin centres), the cdf in the
    image's float type (float64 for integers)."""
    img = _image(image)
    counts, centres = histogram(img, nbins)
    cum = np.cumsum(counts)
    return (cum / cum[-1]).astype(_float_type(img.dtype)), centres


def equalize_hist(image: ArrayLike, nbins: int = 256, mask: ArrayLike | None = None) -> NDArray:
    """``skimage.exposure.equalize_hist``: the cdf interpolated at every pixel (float,
    in (0, 1]); with `mask`, the cdf of the masked pixels only."""
    img = _image(image)
    if mask is not None:
        sel = np.asarray(mask, dtype=bool)
        cdf, centres = cumulative_distribution(img[sel], nbins)
    else:
        cdf, centres = cumulative_distribution(img, nbins)
    out = np.interp(img.reshape(-1), centres, cdf).reshape(img.shape)
    return out.astype(_float_type(img.dtype))


_AHE_LEVELS = 16384  # equalize_adapthist works on 14-bit data


def _ahe_kernel(kernel_size: Any, shape: tuple[int, ...]) -> list[int]:
    if kernel_size is None:
        return [max(s // 8, 1) for s in shape]
    if isinstance(kernel_size, (int, float, np.integer, np.floating)):
        return [int(kernel_size)] * len(shape)
    sizes = [int(k) for k in kernel_size]
    if len(sizes) != len(shape):
        raise ValueError(f"Incorrect value of `kernel_size`: {kernel_size}")
    if min(sizes) < 1:
        raise ValueError(f"kernel_size must be >= 1 along every axis, got {kernel_size}")
    return sizes


def _ahe_clip(h: NDArray[np.int64], clim: int) -> None:
    """scikit-image's clipping of one tile histogram, in place (never above `clim`)."""
    nbins = h.size
    over = h > clim
    n_excess = int(h[over].sum()) - int(over.sum()) * clim
    h[over] = clim
    bin_incr = n_excess // nbins
    upper = clim - bin_incr
    low = h < upper
    n_excess -= int(low.sum()) * bin_incr
    h[low] += bin_incr
    mid = (h >= upper) & (h < clim)
    n_excess += int(h[mid].sum()) - int(mid.sum()) * clim
    h[mid] = clim
    while n_excess > 0:
        before = n_excess
        for index in range(nbins):
            under = h < clim
            step = max(1, int(under.sum()) // n_excess)
            chosen = under[index::step]
            part = h[index::step]
            part[chosen] += 1
            n_excess -= int(chosen.sum())
            if n_excess <= 0:
                break
        if before == n_excess:
            break


def equalize_adapthist(
    image: ArrayLike, kernel_size: Any = None, clip_limit: float = 0.01, nbins: int = 256
) -> NDArray:
    """``skimage.exposure.equalize_adapthist`` for gray images: scikit-image's CLAHE.

    Steps (each measured on scikit-image 0.26 to be bit-exact): ``img_as_uint``, then
    a stretch of the image's own [min, max] to 0 .. 16383 (rounded half to even; a
    constant image is only clipped to 16383); ``nbins`` bins of width
    ``1 + 16384 // nbins``; ``ceil(s / k)`` tiles of ``kernel_size`` k pixels per axis
    (default ``s // 8``) aligned to the image, the last one reaching into the
    mirrored padding; clipping at ``max(int(clip_limit * tile_pixels), 1)`` with
    scikit-image's iterative redistribution; maps ``floor(c * 16383 / tile_pixels)``;
    bilinear blending between the tiles whose centres surround the pixel, summed in
    float32 and truncated to integers; and a final stretch of the result to [0, 1].

    Returns
    -------
    ndarray of float64 (float32 for float32 input), in [0, 1]

    Notes
    -----
    Colour (H, W, 3/4) input, which scikit-image equalises on the HSV value
    channel, is not emulated yet; it raises.
    """
    img = _image(image)
    if img.ndim != 2:
        raise ShapeError(
            f"image must be a 2-D gray image, got shape {img.shape} (colour images are "
            "equalised on their HSV value, which this profile does not emulate yet)"
        )
    limit = check_real(clip_limit, "clip_limit")
    if isinstance(nbins, bool) or not isinstance(nbins, (int, np.integer)) or nbins < 1:
        raise ValueError(f"nbins must be an int >= 1, got {nbins!r}")
    u = img_as_uint(img)
    lo, hi = int(u.min()), int(u.max())
    if hi > lo:
        v = np.rint((u.astype(np.float64) - lo) / (hi - lo) * (_AHE_LEVELS - 1)).astype(np.int64)
    else:
        v = np.minimum(u.astype(np.int64), _AHE_LEVELS - 1)
    ks = _ahe_kernel(kernel_size, img.shape)
    tile_pixels = math.prod(ks)
    bins = np.pad(
        v,
        [(k // 2, (k - s % k) % k + math.ceil(k / 2)) for k, s in zip(ks, img.shape, strict=True)],
        mode="reflect",
    ) // (1 + _AHE_LEVELS // nbins)
    ns = [math.ceil(s / k) for k, s in zip(ks, img.shape, strict=True)]
    (k0, k1), (n0, n1) = ks, ns
    blocks = bins[k0 // 2 : k0 // 2 + n0 * k0, k1 // 2 : k1 // 2 + n1 * k1].reshape(n0, k0, n1, k1)
    tile = np.arange(n0)[:, None, None, None] * n1 + np.arange(n1)[None, None, :, None]
    hist = np.bincount((tile * nbins + blocks).reshape(-1), minlength=n0 * n1 * nbins)
    hist = hist.reshape(n0 * n1, nbins)
    if limit > 0:
        clim = max(int(limit * tile_pixels), 1)
        for row in hist:
            _ahe_clip(row, clim)
    maps = np.minimum(
        np.floor(np.cumsum(hist, axis=1) * ((_AHE_LEVELS - 1) / tile_pixels)), _AHE_LEVELS - 1
    )
    maps = np.pad(maps.reshape(n0, n1, nbins), ((1, 1), (1, 1), (0, 0)), mode="edge")
    pixel_bins = bins[k0 // 2 : k0 // 2 + img.shape[0], k1 // 2 : k1 // 2 + img.shape[1]]

    def axis(n: int, k: int) -> tuple[NDArray, NDArray]:
        q = np.arange(n) + k // 2
        return q // k, (q % k) / k

    b0, w0 = axis(img.shape[0], k0)
    b1, w1 = axis(img.shape[1], k1)
    res = np.zeros(img.shape, np.float32)
    for c0, c1 in itertools.product([0, 1], repeat=2):
        f0 = (w0 if c0 else 1 - w0)[:, None]
        f1 = (w1 if c1 else 1 - w1)[None, :]
        weight = 1.0 * f0 * f1
        values = maps[(b0 + c0)[:, None], (b1 + c1)[None, :], pixel_bins]
        res += (values * weight).astype(np.float32)
    r = res.astype(np.uint16)
    rmin, rmax = int(r.min()), int(r.max())
    out = (r - rmin) / (rmax - rmin) if rmax > rmin else np.clip(r, 0, 1).astype(np.float64)
    return out.astype(_float_type(img.dtype))
