"""Registry entries, one module per topic. Importing this package registers them all."""

from cvref.conformance.entries import histogram, intensity, quality

__all__ = ["histogram", "intensity", "quality"]
