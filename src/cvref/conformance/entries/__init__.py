"""Registry entries, one module per topic. Importing this package registers them all."""

from cvref.conformance.entries import color, histogram, intensity, quality

__all__ = ["color", "histogram", "intensity", "quality"]
