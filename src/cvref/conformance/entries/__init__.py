"""Registry entries, one module per topic. Importing this package registers them all."""

from cvref.conformance.entries import (
    atlas,
    color,
    colour_compat,
    histogram,
    intensity,
    quality,
    skimage_color,
)

__all__ = ["atlas", "color", "colour_compat", "histogram", "intensity", "quality", "skimage_color"]
