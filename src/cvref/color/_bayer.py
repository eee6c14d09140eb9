"""Colour filter arrays: simulate a Bayer mosaic and demosaic it (bilinear)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from cvref._core.dtypes import is_integer, saturate
from cvref._core.errors import ShapeError
from cvref._core.validate import check_choice, check_image

__all__ = ["PATTERNS", "bayer_mosaic", "demosaic"]

#: The four Bayer layouts, named by the sensor's top-left 2x2 block read row by row.
PATTERNS = ("RGGB", "BGGR", "GRBG", "GBRG")
_CHANNEL = {"R": 0, "G": 1, "B": 2}


def _sites(pattern: str, shape: tuple[int, int]) -> NDArray[np.intp]:
    """The colour index (0 R, 1 G, 2 B) sampled at every pixel."""
    p = check_choice(pattern, "pattern", PATTERNS)
    block = np.array([[_CHANNEL[p[0]], _CHANNEL[p[1]]], [_CHANNEL[p[2]], _CHANNEL[p[3]]]])
    h, w = shape
    return np.tile(block, ((h + 1) // 2, (w + 1) // 2))[:h, :w]


def bayer_mosaic(image: ArrayLike, *, pattern: str = "RGGB") -> NDArray:
    """Sample an RGB image through a Bayer colour filter array.

    Parameters
    ----------
    image : (H, W, 3) ndarray of uint8, uint16, float32 or float64
        RGB image.
    pattern : {"RGGB", "BGGR", "GRBG", "GBRG"}, optional
        The sensor's top-left 2x2 block, row by row.

    Returns
    -------
    (H, W) ndarray, dtype of `image`
        One channel per pixel.

    Notes
    -----
    OpenCV names its Bayer codes by the second row's second and third pixels:
    ``COLOR_BayerBG2BGR`` is an RGGB sensor, ``BayerGB`` GRBG, ``BayerRG`` BGGR and
    ``BayerGR`` GBRG.

    Examples
    --------
    >>> rgb = np.zeros((2, 2, 3), np.uint8); rgb[..., 0] = 10; rgb[..., 1] = 20; rgb[..., 2] = 30
    >>> bayer_mosaic(rgb)
    array([[10, 20],
           [20, 30]], dtype=uint8)
    """
    img = check_image(image, channels=3)
    sites = _sites(pattern, img.shape[:2])
    return np.take_along_axis(img, sites[..., None], axis=2)[..., 0]


def demosaic(mosaic: ArrayLike, *, pattern: str = "RGGB") -> NDArray:
    """Bilinear demosaicing: each missing colour is the mean of its nearest samples.

    Parameters
    ----------
    mosaic : (H, W) ndarray of uint8, uint16, float32 or float64
        Bayer mosaic, H and W >= 2.
    pattern : {"RGGB", "BGGR", "GRBG", "GBRG"}, optional
        The sensor's top-left 2x2 block.

    Returns
    -------
    (H, W, 3) ndarray (RGB), dtype of `mosaic`
        Integers rounded half to even.

    Notes
    -----
    At a red or blue site, green is the mean of the 4 axial neighbours and the other
    chroma the mean of the 4 diagonal ones; at a green site, each chroma is the
    mean of its 2 neighbours (horizontal or vertical, wherever that colour lies).
    Sampled values are kept. Edges: the mosaic is mirrored about its border pixels
    (reflect-101, which keeps the Bayer phase), so border pixels use the same
    formulas. OpenCV instead copies its second row and column into the first and
    its second-last into the last (`cvref.compat.opencv.cvtColor`), and rounds half
    up: the interiors agree to one level (conformance entry ``demosaic/opencv``).

    Examples
    --------
    >>> m = np.array([[10, 20, 10], [20, 30, 20], [10, 20, 10]], np.uint8)
    >>> demosaic(m)[1, 1].tolist()
    [10, 20, 30]
    """
    raw = check_image(mosaic, "mosaic", channels=1)
    if raw.ndim == 3:
        raw = raw[..., 0]
    h, w = raw.shape
    if h < 2 or w < 2:
        raise ShapeError(f"mosaic must be at least 2x2, got shape {raw.shape}")
    sites = _sites(pattern, (h, w))
    padded = np.pad(raw.astype(np.float64), 1, mode="reflect")
    site_pad = np.pad(sites, 1, mode="reflect")

    def shifted(dy: int, dx: int) -> tuple[NDArray, NDArray]:
        return padded[1 + dy : 1 + dy + h, 1 + dx : 1 + dx + w], site_pad[
            1 + dy : 1 + dy + h, 1 + dx : 1 + dx + w
        ]

    axial = [shifted(dy, dx) for dy, dx in ((-1, 0), (1, 0), (0, -1), (0, 1))]
    diagonal = [shifted(dy, dx) for dy, dx in ((-1, -1), (-1, 1), (1, -1), (1, 1))]
    out = np.empty((h, w, 3))
    for c in range(3):
        ax_sum = sum(np.where(where == c, vals, 0.0) for vals, where in axial)
        ax_n = sum((where == c).astype(np.float64) for _, where in axial)
        dg_sum = sum(np.where(where == c, vals, 0.0) for vals, where in diagonal)
        dg_n = sum((where == c).astype(np.float64) for _, where in diagonal)
        # axial samples where there are any (G everywhere, R/B at green sites), else diagonal
        est = np.where(ax_n > 0, ax_sum / np.maximum(ax_n, 1), dg_sum / np.maximum(dg_n, 1))
        out[..., c] = np.where(sites == c, padded[1:-1, 1:-1], est)
    return saturate(out, raw.dtype) if is_integer(raw.dtype) else out.astype(raw.dtype)
