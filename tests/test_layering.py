"""The layering of DESIGN.md, checked on the source:

- the core (everything outside ``compat`` and ``conformance``) imports neither
  ``cvref.compat``, ``cvref.conformance`` nor any oracle;
- ``cvref.compat`` imports neither ``cvref.conformance`` nor any oracle;
- ``cvref.conformance`` imports oracles only inside functions (lazily);
- ``import cvref`` (and the compat profiles) work with no oracle installed.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "cvref"
ORACLES = {"cv2", "skimage", "colour"}


def _imports(path: Path) -> list[tuple[str, bool]]:
    """(module imported, at module top level?) for every import in `path`."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    top_level = {id(n) for n in tree.body}
    for node in tree.body:  # imports under a top-level if/try still run at import time
        if isinstance(node, (ast.If, ast.Try)):
            top_level |= {id(n) for n in ast.walk(node)}
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(a.name, id(node) in top_level) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.append((node.module, id(node) in top_level))
    return found


def _layer(path: Path) -> str:
    part = path.relative_to(SRC).parts[0]
    return part if part in ("compat", "conformance") else "core"


FILES = sorted(SRC.rglob("*.py"))


@pytest.mark.parametrize("path", FILES, ids=[str(p.relative_to(SRC)) for p in FILES])
def test_layer_imports(path):
    layer = _layer(path)
    for module, top in _imports(path):
        root = module.split(".")[0]
        if layer == "core":
            assert not module.startswith(("cvref.compat", "cvref.conformance")), (path, module)
            assert root not in ORACLES, (path, module)
        elif layer == "compat":
            assert not module.startswith("cvref.conformance"), (path, module)
            assert root not in ORACLES, (path, module)
        else:
            assert not (top and root in ORACLES), f"{path}: top-level import of {module}"


def test_import_without_oracles():
    code = (
        "import sys\n"
        "for m in ('cv2', 'skimage', 'colour'): sys.modules[m] = None\n"
        "import cvref, cvref.intensity, cvref.quality, cvref.compat.opencv, cvref.compat.skimage\n"
        "import cvref.conformance\n"
        "from cvref.conformance import registered, resolve, OracleMissing\n"
        "assert len(registered()) > 0\n"
        "try:\n"
        "    resolve('cv2.LUT')\n"
        "except OracleMissing as e:\n"
        "    assert 'opencv-contrib-python-headless' in str(e)\n"
        "else:\n"
        "    raise SystemExit('resolve did not report the missing oracle')\n"
        "print('ok')\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_import_cvref_loads_no_oracle():
    code = (
        "import sys, cvref, cvref.compat.opencv, cvref.compat.skimage\n"
        "print(sorted(m for m in ('cv2', 'skimage', 'colour') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
