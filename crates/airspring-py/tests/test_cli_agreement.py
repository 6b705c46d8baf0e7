"""The Python results equal the command line's, which the Rust tests check against
the thesis program's golden runs: simulate T for the two golden cases, every
field of `simulate --json`, a sweep's CSV, a run's CSV."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

import airspring
from conftest import GOLDEN, ROOT, cli_json, run_cli

CASES = [
    ("thesis-closed-omega4", None),
    ("law2-orifice0.5in-omega6", "approach"),
]


def golden_stdout_value(name: str, key: str) -> float:
    """A value the reconstructed thesis program printed (`TRANS_FINAL = …`)."""
    text = (GOLDEN / f"{name}.stdout.txt").read_text()
    line = [l for l in text.splitlines() if key in l][-1]
    return float(line.split("=")[1].split()[0])


@pytest.mark.parametrize("name,law", CASES)
def test_simulate_transmissibility_equals_the_cli_and_the_thesis_program(cli, name, law):
    path = GOLDEN / f"{name}.input.dat"
    p = airspring.Parameters.from_thesis_input(path)
    r = airspring.simulate(p, law=law, record=False)
    args = [path] + (["--law", law] if law else [])
    j = cli_json(cli, *args)
    assert abs(r.transmissibility - j["transmissibility"]) <= 1e-12
    assert abs(r.transmissibility_maxmin - j["transmissibility_maxmin"]) <= 1e-12
    # The thesis program printed T to 7 digits (tests/golden.rs: 1e-9 relative of its print).
    thesis = golden_stdout_value(name, "TRANS_FINAL")
    assert abs(r.transmissibility / thesis - 1) < 1e-6


@pytest.mark.parametrize(
    "args",
    [
        [],
        ["--law", "approach", "--orifice-in", "0.5", "--omega", "6"],
        [str(GOLDEN / "law2-orifice0.5in-omega6.input.dat"), "--law", "position", "--integrator", "adaptive"],
    ],
)
def test_every_field_of_simulate_json_is_a_result_field_with_the_same_value(cli, args, tmp_path):
    j = cli_json(cli, *args)
    # The same scenario in Python.
    if args and not args[0].startswith("--"):
        p = airspring.Parameters.from_thesis_input(args[0])
        flags = args[1:]
    else:
        p = airspring.Parameters.thesis()
        flags = args
    opts = dict(zip(flags[::2], flags[1::2]))
    if "--orifice-in" in opts:
        p.orifice.open_diameter_m = float(opts["--orifice-in"]) * 0.0254
    if "--omega" in opts:
        p.terrain.omega_rad_s = float(opts["--omega"])
    r = airspring.simulate(p, law=opts.get("--law"), integrator=opts.get("--integrator"), record=False)
    mine = r.to_dict()
    assert set(mine) == set(j), f"names differ: {set(mine) ^ set(j)}"
    for key, want in j.items():
        if key == "source":
            continue  # the CLI names its file or the embedded vehicle; Python says where its Parameters came from
        got = mine[key]
        if isinstance(want, float):
            assert got == want or (math.isnan(got) and math.isnan(want)), key
        else:
            assert got == want, key


def test_a_sweep_dataframe_equals_the_sweep_csv(cli, tmp_path):
    out = tmp_path / "t.csv"
    run_cli(cli, "sweep", "--from", "2", "--to", "20", "--points", "6", "--log",
            "--config", "closed", "--config", "law2", "--config", "mechanical", "--out", out)
    # Rust writes shortest round-trip decimals; pandas 3 reads them back exactly.
    want = pd.read_csv(out)
    omegas = want["omega_rad_s"].iloc[:6].to_numpy()
    got = airspring.sweep(airspring.Parameters.thesis(), omegas, configurations=["closed", "law2", "mechanical"])
    assert list(got.columns) == list(want.columns) == list(airspring.SWEEP_COLUMNS)
    pd.testing.assert_frame_equal(got, want, check_exact=True, check_dtype=False)


def test_a_recorded_run_equals_the_run_csv(cli, tmp_path):
    out = tmp_path / "run.csv"
    config = tmp_path / "c.toml"
    config.write_text("[control]\nlaw = \"approach\"\n[orifice]\nopen_diameter_m = 0.0127\n")
    run_cli(cli, "simulate", config, "--out", out)
    want = pd.read_csv(out)
    got = airspring.simulate(airspring.Parameters.from_toml(config)).to_pandas()
    assert list(got.columns) == list(airspring.RUN_COLUMNS)
    pd.testing.assert_frame_equal(got, want, check_exact=True, check_dtype=False)
    assert np.all(np.diff(got["t_s"]) > 0)


def test_a_levelled_run_equals_the_run_csv_with_its_levelling_columns(cli, tmp_path):
    # The README's levelling example: a 20% load step and the valve (MODEL.md "Levelling").
    config = ROOT / "examples" / "data" / "levelling.toml"
    out = tmp_path / "run.csv"
    run_cli(cli, "simulate", config, "--out", out)
    want = pd.read_csv(out)
    r = airspring.simulate(airspring.Parameters.from_toml(config))
    got = r.to_pandas()
    assert list(got.columns) == list(airspring.RUN_COLUMNS + airspring.LEVELLING_COLUMNS)
    pd.testing.assert_frame_equal(got, want, check_exact=True, check_dtype=False)
    assert got["air_added_kg"].iloc[-1] == r.air_added_kg
