"""The README's Python block runs as written (from the repository's root)."""

from __future__ import annotations

import os
import re

from conftest import ROOT


def test_the_readme_python_block_runs(monkeypatch):
    text = (ROOT / "README.md").read_text()
    section = text.split("## Python", 1)[1]
    block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(ROOT)
    env: dict = {}
    exec(compile(block, "README.md", "exec"), env)
    assert len(env["out"]) == 1000 and env["out"]["error"].isna().all()
    assert os.path.exists("examples/data/fit-points.csv")
