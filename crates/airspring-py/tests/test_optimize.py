"""Design studies from Python equal `airspring optimize --json`, and bad studies
are refused naming the value."""

from __future__ import annotations

import dataclasses
import json
import pickle

import numpy as np
import pytest

import airspring
from airspring import Parameters
from conftest import run_cli


def cutoff_base() -> Parameters:
    p = Parameters.thesis()
    p.control.law = "approach-cutoff"
    p.orifice.open_diameter_m = 0.5 * 0.0254
    return p


def test_the_cutoff_study_equals_the_cli(cli):
    j = json.loads(run_cli(cli, "optimize", "--law", "approach-cutoff", "--orifice-in", "0.5", "--vary", "cutoff_rad_s=2:50",
                           "--objective", "mean-transmissibility", "--points", "20", "--json").stdout)
    omegas = airspring.frequency_grid(2, 50, 20, log=True)
    r = airspring.optimize(cutoff_base(), {"cutoff_rad_s": (2, 50)}, "mean-transmissibility", omegas_rad_s=omegas)
    assert r.best == j["best"] and r.objective == j["objective"] and r.evaluations == j["evaluations"]
    assert {k: list(v) for k, v in r.flat_range.items()} == j["flat_range"]
    assert len(r.samples) == r.evaluations and r.samples["mean-transmissibility"].min() == r.objective
    assert r.best_parameters.control.cutoff_rad_s == r.best["cutoff_rad_s"]
    assert pickle.loads(pickle.dumps(r)).best == r.best
    assert dataclasses.is_dataclass(r) and "samples" in {f.name for f in dataclasses.fields(r)}
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.objective = 0.0  # type: ignore[misc]


def test_a_pareto_front_is_non_dominated():
    r = airspring.optimize(cutoff_base(), {"cutoff_rad_s": (2, 50)}, pareto=("mean-transmissibility", "max-transmissibility"),
                           omegas_rad_s=airspring.frequency_grid(2, 50, 12, log=True), samples=9)
    f = r.front_frame()
    assert dataclasses.is_dataclass(r) and isinstance(r, airspring.ParetoResult)
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.front = []  # type: ignore[misc]
    assert len(f) >= 1 and f["feasible"].all()
    a, b = f["mean-transmissibility"].to_numpy(), f["max-transmissibility"].to_numpy()
    for i in range(len(f)):
        assert not np.any((a < a[i]) & (b < b[i])), "a front design is beaten in both metrics"


@pytest.mark.parametrize(
    "kwargs,exc,text",
    [
        (dict(vary={"nope": (1, 2)}), ValueError, "nope"),
        (dict(vary={"cutoff_rad_s": (5, 2)}), ValueError, "LO < HI"),
        (dict(vary={"cutoff_rad_s": (2, float("nan"))}), ValueError, "finite"),
        (dict(vary={"cutoff_rad_s": ("a", 2)}), TypeError, "cutoff_rad_s"),
        (dict(vary={}), TypeError, "non-empty"),
        (dict(vary={"open_diameter_m": (0.0, 0.05)}), ValueError, "open_diameter_m"),
        (dict(objective="comfort"), ValueError, "comfort"),
        (dict(objective="wk-rms"), ValueError, "wk-rms"),
        (dict(constraints=["max-transmissibility<"]), ValueError, "METRIC<=VALUE"),
        (dict(omegas_rad_s=[2.0, -1.0]), ValueError, "frequency band"),
        (dict(samples=1), ValueError, "samples = 1"),
        (dict(integrator="euler"), ValueError, "euler"),
    ],
)
def test_bad_studies_are_refused(kwargs, exc, text):
    args = {"vary": {"cutoff_rad_s": (2, 50)}, "omegas_rad_s": [4.0, 8.0], **kwargs}
    with pytest.raises(exc, match=text):
        airspring.optimize(cutoff_base(), **args)


def test_frequency_grids_are_the_cli_s():
    w = airspring.frequency_grid(2, 32, 5, log=True)
    assert w[0] == 2 and w[-1] == 32 and np.allclose(w, [2, 4, 8, 16, 32], rtol=1e-12)
    with pytest.raises(ValueError, match="from_rad_s = 0"):
        airspring.frequency_grid(0, 3, 3)
    with pytest.raises(ValueError, match="points"):
        airspring.frequency_grid(1, 3, -2)
