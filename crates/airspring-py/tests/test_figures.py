"""`airspring.figures()`: the library's catalogue of the thesis's figures, the same
the CLI's `figures` draws (its files, each figure's curves)."""

from __future__ import annotations

import csv
import dataclasses
import pathlib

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
