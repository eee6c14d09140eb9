"""The exceptions cvref raises for bad input.

Every validation error names the parameter, what was expected, what was given and,
where there is one, the fix. Wrong kinds of argument raise :class:`TypeError`; wrong
shapes and values raise :class:`ValueError` or one of the subclasses below.
"""

from __future__ import annotations

__all__ = ["DegenerateInputError", "ShapeError"]


class ShapeError(ValueError):
    """An array has the wrong number of dimensions, the wrong shape or no elements."""


class DegenerateInputError(ValueError):
    """The input is well-formed but degenerate: collinear points, a singular matrix."""
