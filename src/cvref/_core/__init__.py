"""Shared rules of cvref: validation, the dtype policy, rounding and errors.

Private: the public names are re-exported where they belong (``cvref.ShapeError``).
"""
