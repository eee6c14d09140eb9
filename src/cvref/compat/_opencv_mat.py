"""How the OpenCV profile takes an image: as the Mat that cv2 would make of it."""

from __future__ import annotations

from collections.abc import Sequence

from numpy.typing import ArrayLike, DTypeLike, NDArray

from cvref._core.dtypes import SUPPORTED_DTYPES
from cvref._core.validate import check_image

__all__ = ["check_mat"]


def check_mat(
    src: ArrayLike, name: str = "src", dtypes: Sequence[DTypeLike] = SUPPORTED_DTYPES
) -> NDArray:
    """`src` checked as an image; an (H, W, 1) array becomes the one-channel (H, W).

    cv2 turns an (H, W, 1) array into a one-channel Mat and returns one-channel
    results as (H, W) arrays, so the profile's functions see (and return) (H, W).
    """
    img = check_image(src, name, dtypes=dtypes)
    return img[..., 0] if img.ndim == 3 and img.shape[2] == 1 else img
