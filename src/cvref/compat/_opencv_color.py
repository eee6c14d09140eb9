"""``cv2.cvtColor`` for the channel-order, gray, YCrCb and YUV codes.

Integer paths are OpenCV's fixed point: gray ``(R 9798 + G 19235 + B 3735 + 2**14) >> 15``
(weights 0.299, 0.587, 0.114 in 15 bits); YCrCb and YUV 14-bit weights with the
rounded chroma scales 0.713 / 0.564 (YCrCb) and 0.877 / 0.492 (YUV) and a rounded
Y' before the differences; rounding is half up (``(x + 2**(n-1)) >> n``) and
saturating. The codes' values are OpenCV's own.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import SUPPORTED_DTYPES, dtype_max
from cvref._core.errors import ShapeError
from cvref._core.validate import check_array

__all__ = [
    "COLOR_BGR2BGRA",
    "COLOR_BGR2GRAY",
    "COLOR_BGR2RGB",
    "COLOR_BGR2RGBA",
    "COLOR_BGR2YUV",
    "COLOR_BGRA2BGR",
    "COLOR_BGRA2GRAY",
    "COLOR_BGRA2RGB",
    "COLOR_BGRA2RGBA",
    "COLOR_GRAY2BGR",
    "COLOR_GRAY2BGRA",
    "COLOR_GRAY2RGB",
    "COLOR_GRAY2RGBA",
    "COLOR_RGB2BGR",
    "COLOR_RGB2BGRA",
    "COLOR_RGB2GRAY",
    "COLOR_RGB2RGBA",
    "COLOR_RGB2YUV",
    "COLOR_RGBA2BGR",
    "COLOR_RGBA2BGRA",
    "COLOR_RGBA2GRAY",
    "COLOR_RGBA2RGB",
    "COLOR_YUV2BGR",
    "COLOR_YUV2RGB",
    "COLOR_BGR2YCrCb",
    "COLOR_RGB2YCrCb",
    "COLOR_YCrCb2BGR",
    "COLOR_YCrCb2RGB",
    "cvtColor",
]

COLOR_BGR2BGRA = COLOR_RGB2RGBA = 0
COLOR_BGRA2BGR = COLOR_RGBA2RGB = 1
COLOR_BGR2RGBA = COLOR_RGB2BGRA = 2
COLOR_BGRA2RGB = COLOR_RGBA2BGR = 3
COLOR_BGR2RGB = COLOR_RGB2BGR = 4
COLOR_BGRA2RGBA = COLOR_RGBA2BGRA = 5
COLOR_BGR2GRAY, COLOR_RGB2GRAY, COLOR_BGRA2GRAY, COLOR_RGBA2GRAY = 6, 7, 10, 11
COLOR_GRAY2BGR = COLOR_GRAY2RGB = 8
COLOR_GRAY2BGRA = COLOR_GRAY2RGBA = 9
COLOR_BGR2YCrCb, COLOR_RGB2YCrCb, COLOR_YCrCb2BGR, COLOR_YCrCb2RGB = 36, 37, 38, 39
COLOR_BGR2YUV, COLOR_RGB2YUV, COLOR_YUV2BGR, COLOR_YUV2RGB = 82, 83, 84, 85

# code -> (source channels, whether the source is BGR-ordered)
_TO_GRAY = {6: (3, True), 7: (3, False), 10: (4, True), 11: (4, False)}
_SWAPS = {  # code -> (source channels, output channel indices, add alpha)
    0: (3, (0, 1, 2), True),
    1: (4, (0, 1, 2), False),
    2: (3, (2, 1, 0), True),
    3: (4, (2, 1, 0), False),
    4: (3, (2, 1, 0), False),
    5: (4, (2, 1, 0, 3), False),
}
_FORWARD = {36: ("ycrcb", True), 37: ("ycrcb", False), 82: ("yuv", True), 83: ("yuv", False)}
_INVERSE = {38: ("ycrcb", True), 39: ("ycrcb", False), 84: ("yuv", True), 85: ("yuv", False)}
# 14-bit chroma scales: (to the R-difference channel, to the B-difference channel)
_CHROMA = {"ycrcb": (11682, 9241), "yuv": (14369, 8061)}
_INVERSE_WEIGHTS = {  # (Cr/V->R, Cb/U->G, Cr/V->G, Cb/U->B), 14 bits
    "ycrcb": (22987, -5636, -11698, 29049),
    "yuv": (18678, -6472, -9519, 33292),
}


def _descale(x: NDArray[np.int64], n: int) -> NDArray[np.int64]:
    """``(x + 2**(n-1)) >> n`` with a flooring shift: OpenCV's CV_DESCALE."""
    return (x + (1 << (n - 1))) >> n


def _sat(x: NDArray[np.int64], dtype: np.dtype) -> NDArray:
    info = np.iinfo(dtype)
    return np.clip(x, info.min, info.max).astype(dtype)


def _channels(img: NDArray, want: int, code: int) -> None:
    n = 1 if img.ndim == 2 else img.shape[-1]
    if n != want:
        raise ShapeError(f"cvtColor code {code} needs a {want}-channel src, got shape {img.shape}")


def cvtColor(src: ArrayLike, code: int, dst: NDArray | None = None, dstCn: int = 0) -> NDArray:
    """``cv2.cvtColor`` for channel swaps, gray, YCrCb and YUV (8-bit so far).

    Parameters
    ----------
    src : (H, W) or (H, W, C) ndarray of uint8, uint16, float32 or float64
        Input image.
    code : int
        One of the ``COLOR_*`` codes of this module.
    dst : ndarray, optional
        Filled when it has the output's shape and dtype.
    dstCn : int, optional
        Accepted for compatibility; the channel count follows from `code`.

    Returns
    -------
    ndarray
        (H, W) for gray outputs, (H, W, 3) or (H, W, 4) otherwise, dtype of `src`.

    Raises
    ------
    NotImplementedError
        For codes or depths not emulated yet (16-bit and float YCrCb/YUV, float gray).
    """
    img = check_array(src, "src", dtypes=SUPPORTED_DTYPES, ndim=(2, 3))
    if img.size == 0:
        raise ShapeError(f"src must not be empty, got shape {img.shape}")
    code = int(code)
    if code in _SWAPS:
        n, order, alpha = _SWAPS[code]
        _channels(img, n, code)
        out = img[..., list(order)]
        if alpha:
            out = np.concatenate(
                [out, np.full((*img.shape[:2], 1), dtype_max(img.dtype), img.dtype)], axis=-1
            )
        return _into(dst, np.ascontiguousarray(out))
    if code in (COLOR_GRAY2BGR, COLOR_GRAY2BGRA):
        _channels(img, 1, code)
        plane = img if img.ndim == 2 else img[..., 0]
        out = np.repeat(plane[..., None], 3 if code == COLOR_GRAY2BGR else 4, axis=-1)
        if code == COLOR_GRAY2BGRA:
            out[..., 3] = dtype_max(img.dtype)
        return _into(dst, out)
    if img.dtype.kind == "f" and (code in _TO_GRAY or code in _FORWARD or code in _INVERSE):
        raise NotImplementedError(f"cvtColor code {code} on {img.dtype} is not emulated yet")
    if code in _TO_GRAY:
        n, bgr = _TO_GRAY[code]
        _channels(img, n, code)
        c = img.astype(np.int64)
        r, g, b = (c[..., 2], c[..., 1], c[..., 0]) if bgr else (c[..., 0], c[..., 1], c[..., 2])
        return _into(dst, _sat(_descale(r * 9798 + g * 19235 + b * 3735, 15), img.dtype))
    if img.dtype != np.uint8 and (code in _FORWARD or code in _INVERSE):
        raise NotImplementedError(f"cvtColor code {code} on {img.dtype} is not emulated yet")
    if code in _FORWARD:
        kind, bgr = _FORWARD[code]
        _channels(img, 3, code)
        c = img.astype(np.int64)
        r, g, b = (c[..., 2], c[..., 1], c[..., 0]) if bgr else (c[..., 0], c[..., 1], c[..., 2])
        y = _descale(r * 4899 + g * 9617 + b * 1868, 14)
        kr, kb = _CHROMA[kind]
        delta = 128 << 14
        dr = _descale((r - y) * kr + delta, 14)
        db = _descale((b - y) * kb + delta, 14)
        planes = (y, dr, db) if kind == "ycrcb" else (y, db, dr)
        return _into(dst, _sat(np.stack(planes, axis=-1), img.dtype))
    if code in _INVERSE:
        kind, bgr = _INVERSE[code]
        _channels(img, 3, code)
        c = img.astype(np.int64)
        y = c[..., 0]
        dr, db = (
            (c[..., 1] - 128, c[..., 2] - 128)
            if kind == "ycrcb"
            else (c[..., 2] - 128, c[..., 1] - 128)
        )
        to_r, g_from_b, g_from_r, to_b = _INVERSE_WEIGHTS[kind]
        r = y + _descale(dr * to_r, 14)
        g = y + _descale(db * g_from_b + dr * g_from_r, 14)
        b = y + _descale(db * to_b, 14)
        planes = (b, g, r) if bgr else (r, g, b)
        return _into(dst, _sat(np.stack(planes, axis=-1), img.dtype))
    raise NotImplementedError(f"cvtColor code {code} is not emulated yet")


def _into(dst: NDArray | None, out: NDArray) -> NDArray:
    if isinstance(dst, np.ndarray) and dst.shape == out.shape and dst.dtype == out.dtype:
        dst[...] = out
        return dst
    return out
