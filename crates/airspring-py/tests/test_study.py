"""Studies: case tables, every case run once, failed cases kept as rows, and the
same numbers bit for bit whatever the scheduler and chunking."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

import airspring
from airspring import Parameters, study

BOX = {"orifice.open_diameter_m": (0.004, 0.02), "air_spring.accumulator_volume_m3": (0.0008, 0.004)}


def bits(df: pd.DataFrame) -> list:
    """Every cell, floats as their bit patterns (NaN included), for exact comparison."""
    out = []
    for c in df.columns:
        v = df[c].to_numpy()
        if v.dtype == np.float64:
            out.append((c, v.view(np.int64).tolist()))
        else:
            out.append((c, [None if x is pd.NA else x for x in v.tolist()]))
    return out


def test_case_tables():
    g = study.grid({"control.law": ["position", "approach"], "terrain.omega_rad_s": [4.0, 6.0, 8.0]})
    assert list(g.columns) == ["control.law", "terrain.omega_rad_s"] and len(g) == 6
    assert list(g["control.law"]) == ["position"] * 3 + ["approach"] * 3
    lhs = study.latin_hypercube(BOX, 50, seed=7)
    assert len(lhs) == 50
    for k, (lo, hi) in BOX.items():
        # One case in each of the 50 strata of every key.
        strata = np.floor((lhs[k] - lo) / (hi - lo) * 50).astype(int)
        assert sorted(strata) == list(range(50))
    assert bits(lhs) == bits(study.latin_hypercube(BOX, 50, seed=7))
    assert bits(lhs) != bits(study.latin_hypercube(BOX, 50, seed=8))
    mc = study.monte_carlo(
        {"orifice.open_diameter_m": (0.004, 0.02), "vehicle.spring_damping_n_s_m": ("normal", 160.0, 10.0), "control.law": ["position", "approach"]},
        20,
        seed=1,
    )
    assert len(mc) == 20 and set(mc["control.law"]) <= {"position", "approach"}


@pytest.mark.parametrize(
    "call,exc,text",
    [
        (lambda: study.grid({"orifice.open_diam": [1.0]}), ValueError, "orifice.open_diam"),
        (lambda: study.grid({}), TypeError, "non-empty"),
        (lambda: study.grid({"orifice.open_diameter_m": []}), ValueError, "no values"),
        (lambda: study.grid({"orifice.open_diameter_m": 0.01}), TypeError, "sequence"),
        (lambda: study.latin_hypercube(BOX, -5), ValueError, "n = -5"),
        (lambda: study.latin_hypercube(BOX, 2.5), TypeError, "whole number"),
        (lambda: study.latin_hypercube(BOX, True), TypeError, "whole number"),
        (lambda: study.latin_hypercube({"orifice.open_diameter_m": (0.02, 0.01)}, 5), ValueError, "lo must be below hi"),
        (lambda: study.latin_hypercube({"orifice.open_diameter_m": (math.nan, 0.01)}, 5), ValueError, "nan"),
        (lambda: study.latin_hypercube({"orifice.open_diameter_m": ("a", 0.01)}, 5), TypeError, "number"),
        (lambda: study.latin_hypercube(BOX, 5, seed=-1), TypeError, "seed"),
        (lambda: study.monte_carlo({"orifice.open_diameter_m": ("beta", 1, 2)}, 5), ValueError, "beta"),
        (lambda: study.monte_carlo({"orifice.open_diameter_m": "wide"}, 5), TypeError, "orifice.open_diameter_m"),
    ],
)
def test_bad_case_tables_are_refused(call, exc, text):
    with pytest.raises(exc, match=text):
        call()


def test_a_case_is_the_run_of_its_parameters():
    cases = study.grid({"orifice.open_diameter_m": [0.0127], "control.law": ["approach"], "terrain.omega_rad_s": [6.0]})
    out = study.run(cases, ["transmissibility", "steps", "steady_state", "sprung_response_hz"], progress=False)
    base = Parameters.from_toml("")
    r = airspring.simulate(base.replace(**{"orifice.open_diameter_m": 0.0127, "control.law": "approach", "terrain.omega_rad_s": 6.0}), record=False)
    row = out.iloc[0]
    assert row["transmissibility"] == r.transmissibility
    assert row["steps"] == r.steps and row["steady_state"] == r.steady_state
    assert row["sprung_response_hz"] == r.sprung_response_hz
    assert row["error"] is None
    assert str(out["steps"].dtype) == "Int64" and str(out["steady_state"].dtype) == "boolean"


def test_a_failed_case_is_a_row_with_its_error():
    cases = pd.DataFrame({"orifice.open_diameter_m": [0.0127, -1.0, math.nan, 0.05], "control.law": ["approach"] * 4})
    out = study.run(cases, ["transmissibility", "steps"], progress=False)
    assert out["error"].iloc[0] is None and out["transmissibility"].iloc[0] > 0
    assert "orifice.open_diameter_m = -1" in out["error"].iloc[1]
    assert "orifice.open_diameter_m = NaN" in out["error"].iloc[2]
    assert "β = d/D < 1" in out["error"].iloc[3]
    assert out["transmissibility"].iloc[1:].isna().all() and out["steps"].iloc[1:].isna().all()
    assert out.attrs["failed"] == 3


def test_the_numbers_are_identical_for_every_scheduler_and_chunking():
    cases = study.latin_hypercube({**BOX, "terrain.omega_rad_s": (3.0, 12.0)}, 60, seed=3)
    cases["control.law"] = ["position", "approach", "approach-cutoff"] * 20
    cases.loc[7, "orifice.open_diameter_m"] = -0.01  # a failed case on the way
    metrics = list(airspring.METRICS)
    reference = bits(study.run(cases, metrics, progress=False))
    for kwargs in [dict(chunk_size=1), dict(chunk_size=7), dict(chunk_size=1000), dict(scheduler="threads", chunk_size=9), dict(scheduler="threads")]:
        assert bits(study.run(cases, metrics, progress=False, **kwargs)) == reference, kwargs


@pytest.mark.parametrize(
    "kwargs,exc,text",
    [
        (dict(scheduler="processes"), ValueError, "scheduler = 'processes'"),
        (dict(scheduler=42), TypeError, "scheduler = 42"),
        (dict(scheduler=object()), TypeError, "dask.distributed.Client"),
        (dict(metrics=["transmisibility"]), ValueError, "transmisibility"),
        (dict(metrics=[]), TypeError, "metrics"),
        (dict(metrics=["steps", "steps"]), ValueError, "twice"),
        (dict(chunk_size=0), ValueError, "chunk_size = 0"),
        (dict(chunk_size=-3), ValueError, "chunk_size = -3"),
        (dict(base="thesis"), TypeError, "base"),
        (dict(progress="no"), TypeError, "progress"),
    ],
)
def test_bad_run_arguments_are_refused_before_anything_runs(kwargs, exc, text):
    cases = study.grid({"terrain.omega_rad_s": [4.0]})
    with pytest.raises(exc, match=text):
        study.run(cases, **{"metrics": ["transmissibility"], **kwargs})


def test_bad_case_columns_are_refused_naming_column_and_row():
    with pytest.raises(ValueError, match="orifice.open_diam"):
        study.run(pd.DataFrame({"orifice.open_diam": [0.01]}), progress=False)
    with pytest.raises(TypeError, match=r"column 'orifice.open_diameter_m', row 1: 'wide'"):
        study.run(pd.DataFrame({"orifice.open_diameter_m": [0.01, "wide"]}), progress=False)
    with pytest.raises(TypeError, match="control.law"):
        study.run(pd.DataFrame({"control.law": [2.0]}), progress=False)
    with pytest.raises(ValueError, match="result column"):
        study.run(pd.DataFrame({"terrain.omega_rad_s": [4.0], "transmissibility": [1.0]}), progress=False)
    with pytest.raises(TypeError, match="DataFrame"):
        study.run([1, 2, 3])
    with pytest.raises(ValueError, match="no columns"):
        study.run(pd.DataFrame())
    empty = study.run(pd.DataFrame({"terrain.omega_rad_s": []}), progress=False)
    assert len(empty) == 0 and "transmissibility" in empty.columns


def test_a_study_result_pickles():
    import pickle

    out = study.run(study.grid({"terrain.omega_rad_s": [4.0, 6.0]}), progress=False)
    back = pickle.loads(pickle.dumps(out))
    assert bits(back) == bits(out)
