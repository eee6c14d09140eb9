"""Registry entries, one module per topic. Importing this package registers them all."""

from cvref.conformance.entries import (
    atlas,
    color,
    colour_compat,
    geometry_core,
    geometry_opencv,
    geometry_resize,
    geometry_skimage,
    histogram,
    intensity,
    quality,
    skimage_color,
)

__all__ = [
    "atlas",
    "color",
    "colour_compat",
    "geometry_core",
    "geometry_opencv",
    "geometry_resize",
    "geometry_skimage",
    "histogram",
    "intensity",
    "quality",
    "skimage_color",
]
