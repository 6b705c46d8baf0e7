"""`airspring.figures()`: the library's catalogue of the thesis's figures, the same
the CLI's `figures` draws (its files, each figure's curves)."""

from __future__ import annotations

import csv
import dataclasses
import pathlib
import signal
import subprocess
import sys

import pytest

import airspring

from conftest import run_cli


def test_the_catalogue_is_what_the_cli_writes(cli, tmp_path: pathlib.Path):
    figs = airspring.figures()
    run_cli(cli, "figures", "--points", "3", "--out", tmp_path / "figs")
    written = {p.name for p in (tmp_path / "figs").iterdir()}
    listed = {name for f in figs for name in f.files}
    # Besides each figure's files, only every curve's CSV and the summary.
    assert written - listed == {"transmissibility.csv", "summary.md"}
    assert listed <= written
    for f in figs:
        assert set(f.configurations) <= set(airspring.CONFIGURATIONS), f
        assert f.subject is None or f.subject in f.configurations, f
        with open(tmp_path / "figs" / f"{f.stem}.csv", newline="") as fh:
            rows = list(csv.DictReader(fh))
        if f.kind == "frequency":
            assert f.quantity in airspring.SWEEP_COLUMNS, f
            # The figure's CSV holds its curves, in its order.
            seen = list(dict.fromkeys(r["configuration"] for r in rows))
            assert seen == list(f.configurations), f
        else:
            assert f.kind == "time-history" and f.drive and f.quantity is None, f
            assert rows, f
    frequency = [f for f in figs if f.kind == "frequency"]
    assert [f.stem for f in frequency][:2] == ["fig13-16-accumulated-vs-closed", "fig18-law1"]
    assert any("cut off above" in f.title for f in frequency)


def test_a_figure_is_frozen():
    f = airspring.figures()[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        f.stem = "other"  # type: ignore[misc]


def test_the_curves_are_the_clis(cli, tmp_path: pathlib.Path):
    # The figures' curves from Python: the rows of the CLI's transmissibility.csv,
    # the same numbers, and the summary's findings.
    frame, findings = airspring.figure_curves(points=4)
    run_cli(cli, "figures", "--points", "4", "--out", tmp_path / "figs")
    with open(tmp_path / "figs" / "transmissibility.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert list(frame.columns) == list(rows[0].keys())
    assert len(frame) == len(rows)
    for got, want in zip(frame.to_dict("records"), rows):
        for k, v in want.items():
            g = got[k]
            if isinstance(g, str):
                assert g == v, (k, g, v)
            elif isinstance(g, (bool,)) or k == "stroke_exceeded":
                assert str(g).lower() == v.lower(), (k, g, v)
            elif v == "":
                assert g != g, (k, g)  # NaN for an empty cell
            else:
                assert g == float(v), (k, g, v)
    summary = (tmp_path / "figs" / "summary.md").read_text()
    assert findings and all(f in summary for f in findings)


def test_bad_points_are_refused():
    with pytest.raises(airspring.InputError, match="points = 1"):
        airspring.figure_curves(points=1)
    with pytest.raises(airspring.InputError, match="integrator"):
        airspring.figure_curves(points=4, integrator="euler")


SLOW_FIGURES = """
import sys
import airspring
print("started", flush=True)
try:
    airspring.figure_curves(points=400, integrator="thesis")
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(3)
print("finished", flush=True)
"""


def test_ctrl_c_stops_the_figures():
    # The sweeps check the stop before each run: Ctrl-C ends the call long before
    # the 400-point figures would. On the thesis's fixed-step integrator (each point
    # 12 s at 0.2 ms): the adaptive 400-point figures finish in under a second.
    proc = subprocess.Popen([sys.executable, "-c", SLOW_FIGURES], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == "started"
        try:
            proc.wait(timeout=1.0)  # under way (the figures take far longer)
        except subprocess.TimeoutExpired:
            pass
        proc.send_signal(signal.SIGINT)
        # A safety bound far below the figures' own run, not a timing assertion.
        out, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 3, (out, err)
    assert "interrupted" in out and "finished" not in out
