"""Run every test, doctests included, with NumPy's default print options.

colour-science switches NumPy to ``legacy="1.13"`` printing when it is imported (the
oracle tests import it lazily), which would make the doctests that print arrays
depend on the order the tests run in.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pytest


@pytest.fixture(autouse=True)
def _default_print_options() -> Iterator[None]:
    with np.printoptions(legacy=False):
        yield
