"""Every public module has an explicit ``__all__`` naming objects that exist, each documented."""

from __future__ import annotations

import importlib
import subprocess
import sys

import pytest

MODULES = [
    "cvref",
    "cvref.camera",
    "cvref.color",
    "cvref.estimation",
    "cvref.geometry",
    "cvref.intensity",
    "cvref.quality",
    "cvref.compat.opencv",
    "cvref.compat.skimage",
    "cvref.compat.colour",
    "cvref.conformance",
    "cvref.conformance.strategies",
]


@pytest.mark.parametrize("name", MODULES)
def test_all_is_explicit_and_documented(name):
    module = importlib.import_module(name)
    assert module.__doc__
    exported = module.__all__
    assert len(exported) == len(set(exported))
    for attr in exported:
        obj = getattr(module, attr)
        if callable(obj) and not isinstance(obj, int):
            assert obj.__doc__, f"{name}.{attr} has no docstring"


@pytest.mark.parametrize("name", ["cvref.color", "cvref.intensity", "cvref.quality"])
def test_public_functions_document_parameters_returns_and_examples(name):
    module = importlib.import_module(name)
    for attr in module.__all__:
        doc = getattr(module, attr).__doc__
        for section in ("Parameters", "Returns", "Examples"):
            assert section in doc, f"{name}.{attr} lacks {section}"


def test_every_module_imports_without_docstrings():
    # shared docstring pieces are filled in at import time (cvref._core.docs); under
    # python -OO the docstrings are None and the imports must still work
    code = "import " + ", ".join(MODULES)
    run = subprocess.run([sys.executable, "-OO", "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr


def test_shared_docstring_pieces_are_filled_in():
    for name in MODULES:
        module = importlib.import_module(name)
        for attr in module.__all__:
            doc = getattr(module, attr).__doc__ or ""
            assert "%(" not in doc, f"{name}.{attr} has an unfilled docstring field"
