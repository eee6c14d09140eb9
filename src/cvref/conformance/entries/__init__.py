"""Registry entries, one module per topic. Importing this package registers them all."""

from cvref.conformance.entries import intensity, quality

__all__ = ["intensity", "quality"]
