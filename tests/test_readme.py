"""The README's Python examples run as written."""

from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_examples_run(capsys):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S)
    assert len(blocks) >= 2
    exec(compile("\n".join(blocks), str(README), "exec"), {})
    assert capsys.readouterr().out.strip()


def test_readme_states_the_two_commands():
    text = README.read_text(encoding="utf-8")
    assert '.venv/bin/pip install -e ".[test]" && .venv/bin/cvref conform' in text
    assert '.venv/bin/pip install -e ".[test]" && .venv/bin/python -m pytest' in text
