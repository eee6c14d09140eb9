"""Registry entries, one module per topic. Importing this package registers them all."""

from cvref.conformance.entries import (
    atlas,
    camera,
    color,
    colour_compat,
    estimation,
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
    "camera",
    "color",
    "colour_compat",
    "estimation",
    "geometry_core",
    "geometry_opencv",
    "geometry_resize",
    "geometry_skimage",
    "histogram",
    "intensity",
    "quality",
    "skimage_color",
]
