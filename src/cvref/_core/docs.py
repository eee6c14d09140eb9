"""Shared docstring pieces: one text, filled into the functions that share it."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any


def fill_docs(pieces: Mapping[str, str], *functions: Callable[..., Any]) -> None:
    """Fill the ``%(name)s`` fields of each function's docstring from `pieces`.

    Docstrings are None under ``python -OO``; those functions are left as they are.
    """
    for fn in functions:
        if fn.__doc__ is not None:
            fn.__doc__ = fn.__doc__ % pieces
