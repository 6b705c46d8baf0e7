"""The notebook-style example runs as written: a 1000-case study and its figure."""

from __future__ import annotations

import subprocess
import sys

from conftest import ROOT


def test_the_study_example_runs_and_writes_its_figure(tmp_path):
    out = tmp_path / "study.png"
    r = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "study.py"), "--out", str(out)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env={"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin", "HOME": str(tmp_path)},
    )
    assert r.returncode == 0, r.stderr
    assert "1000 runs" in r.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
