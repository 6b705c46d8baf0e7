"""simulate, sweep and fit from Python: results, pickling, and bad arguments
refused with the value named (never an interpreter crash)."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import pickle
import threading
import _thread

import numpy as np
import pandas as pd
import pytest

import airspring
from airspring import Parameters
from conftest import ROOT, run_cli

FIT_POINTS = ROOT / "examples" / "data" / "fit-points.csv"


def law2() -> Parameters:
    return Parameters.from_toml("[control]\nlaw = \"approach\"\n[orifice]\nopen_diameter_m = 0.0127\n")


def test_a_recorded_run_has_its_history_as_numpy_arrays():
    r = airspring.simulate(law2())
    assert r.integrator == "adaptive" and r.steady_state is True
    assert set(r.history) == set(airspring.RUN_COLUMNS)
    t = r.history["t_s"]
    assert isinstance(t, np.ndarray) and t.dtype == np.float64
    assert t.flags.writeable  # a notebook may scale or clean it in place
    assert len(t) == len(r.to_pandas())
    # The run stopped at steady state, and its last sample is at or before the end.
    assert t[-1] <= r.end_time_s < 12.0
    # Below the body's resonance (about 8 rad/s closed) the body moves more than the road.
    assert r.transmissibility > 1.0
    assert r.event_counts["control"] > 0 and r.events == sum(r.event_counts.values())


def test_results_pickle_with_their_parameters_and_history():
    r = airspring.simulate(law2())
    s = pickle.loads(pickle.dumps(r))
    assert s.parameters == r.parameters and s.source == r.source
    assert s.to_dict() == r.to_dict()
    pd.testing.assert_frame_equal(s.to_pandas(), r.to_pandas())
    u = airspring.simulate(law2(), record=False)
    assert u.history is None
    with pytest.raises(ValueError, match="record=True"):
        u.to_pandas()
    assert pickle.loads(pickle.dumps(u)).transmissibility == u.transmissibility


def test_results_are_frozen_dataclasses_of_the_report_fields():
    r = airspring.simulate(law2(), record=False)
    assert dataclasses.is_dataclass(r)
    assert {f.name for f in dataclasses.fields(r)} == {*r.FIELDS, "history"} and "transmissibility" in r.FIELDS
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.transmissibility = 0.0  # type: ignore[misc]
    # One run is one report: results compare by identity, not by their arrays.
    assert r == r and r != airspring.simulate(law2(), record=False)


def test_the_law_and_integrator_override_the_parameters():
    p = Parameters.thesis()
    r = airspring.simulate(p, law="approach", integrator="adaptive", record=False)
    assert (r.law, r.integrator, r.pressure_lag) == ("approach", "adaptive", False)
    assert (r.parameters.control.law, p.control.law) == ("approach", "passive")
    assert set(airspring.LAWS) >= {"passive", "position", "approach", "approach-cutoff"}
    assert airspring.describe("laws")["approach"].startswith("Law 2")


@pytest.mark.parametrize(
    "kwargs,exc,text",
    [
        (dict(law="law2"), ValueError, "law = 'law2'"),
        (dict(law=2), TypeError, "law"),
        (dict(integrator="euler"), ValueError, "integrator = 'euler'"),
        (dict(record="yes"), TypeError, "record"),
    ],
)
def test_bad_simulate_arguments_name_the_value(kwargs, exc, text):
    with pytest.raises(exc, match=text):
        airspring.simulate(Parameters.thesis(), **kwargs)


def test_bad_run_inputs_are_refused():
    with pytest.raises(TypeError, match="airspring.Parameters"):
        airspring.simulate("thesis")
    still = Parameters.thesis()
    still.terrain.amplitude_m = 0.0
    with pytest.raises(ValueError, match="terrain.amplitude_m"):
        airspring.simulate(still)


def test_sweep_columns_and_bad_grids():
    df = airspring.sweep(None, np.array([2.0, 6.0]), configurations="law2", open_diameter_m=0.0127)
    assert list(df.columns) == list(airspring.SWEEP_COLUMNS)
    assert list(df["configuration"]) == ["law2", "law2"]
    assert df["stroke_exceeded"].dtype == bool
    for omegas, exc, text in [
        ([], ValueError, "empty"),
        ([2.0, -1.0], ValueError, "-1"),
        ([2.0, math.nan], ValueError, "NaN"),
        ("2,4", TypeError, "sequence"),
        ([2.0, "4"], TypeError, r"omegas_rad_s\[1\]"),
        (5.0, TypeError, "sequence"),
    ]:
        with pytest.raises(exc, match=text):
            airspring.sweep(None, omegas)
    with pytest.raises(ValueError, match="law3"):
        airspring.sweep(None, [2.0], configurations=["law3"])
    with pytest.raises(ValueError, match="twice"):
        airspring.sweep(None, [2.0], configurations=["law2", "law2"])
    with pytest.raises(ValueError, match="open_diameter_m = -1"):
        airspring.sweep(None, [2.0], configurations=["law2"], open_diameter_m=-1.0)
    # The thesis integrator's 20 steps a period: the grid's end named.
    with pytest.raises(ValueError, match="terrain.omega_rad_s"):
        airspring.sweep(None, [2.0, 5000.0])


def test_long_calls_release_the_gil():
    """While a sweep runs in another thread, this thread keeps running Python."""
    p = Parameters.thesis()  # thesis integrator: ~7 ms a run
    done = []
    t = threading.Thread(target=lambda: done.append(airspring.sweep(p, np.linspace(2, 20, 40))))
    spins = 0
    t.start()
    while t.is_alive():
        spins += 1
    t.join()
    assert len(done[0]) == 40
    assert spins > 10_000, f"the main thread ran only {spins} loops while the sweep ran"


class InterruptingBar:
    """A stand-in for tqdm's bar that presses Ctrl-C once the work has made
    progress, and keeps the counts it was given: the count when it pressed, and the
    last one (after the stop: what ran in all). Counters, not seconds."""

    def __init__(self, total=None, **_):
        self.total, self.n, self.at_interrupt, self.reports = total, 0, None, 0

    def update(self, k):
        self.n += k
        self.reports += 1
        if self.at_interrupt is None and self.n > 0:
            self.at_interrupt = self.n
            _thread.interrupt_main()

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *_):
        return False


@pytest.fixture
def bar(monkeypatch):
    bars = []

    def make(*args, **kwargs):
        bars.append(InterruptingBar(*args, **kwargs))
        return bars[-1]

    monkeypatch.setattr("tqdm.auto.tqdm", make)
    return bars


# After Ctrl-C each worker finishes the run (or design) it is in, and no other
# starts: a few more than the cores, never the rest of the work.
SLACK = 4 * (os.cpu_count() or 1) + 8


def test_ctrl_c_interrupts_a_long_sweep_and_the_interpreter_goes_on(bar):
    p = Parameters.thesis()  # 2000 thesis-mode runs
    with pytest.raises(KeyboardInterrupt):
        airspring.sweep(p, np.linspace(2, 40, 1000), configurations=["closed", "law2"], progress=True)
    (b,) = bar
    assert b.total == 2000 and b.at_interrupt is not None
    # Stopped at the next run, not at the end of 2000 runs.
    assert b.n <= b.at_interrupt + SLACK < 2000, (b.at_interrupt, b.n)
    assert airspring.simulate(None, record=False).transmissibility > 1.0


def test_ctrl_c_interrupts_a_study(bar):
    cases = airspring.study.grid({"terrain.omega_rad_s": list(np.linspace(2, 40, 3000))})
    with pytest.raises(KeyboardInterrupt):
        airspring.study.run(cases, base=Parameters.thesis(), progress=True)
    (b,) = bar
    assert b.total == 3000 and b.at_interrupt is not None
    assert b.n <= b.at_interrupt + SLACK < 3000, (b.at_interrupt, b.n)


def test_ctrl_c_stops_an_optimize_search_at_its_next_design(bar):
    # 400 designs × 100 frequencies; stopped at the next design.
    p = Parameters.thesis().replace(**{"control.law": "approach-cutoff", "orifice.open_diameter_m": 0.0127})
    with pytest.raises(KeyboardInterrupt):
        airspring.optimize(p, {"cutoff_rad_s": (2.0, 50.0)}, objective="mean-transmissibility", samples=400, progress=True)
    (b,) = bar
    assert b.at_interrupt is not None
    assert b.n <= b.at_interrupt + SLACK < 400, (b.at_interrupt, b.n)
    # The last count came after the search stopped: nothing runs behind the
    # interpreter, so a run right after reports nothing more to the bar.
    reports, n = b.reports, b.n
    airspring.simulate(None, record=False)
    assert (b.reports, b.n) == (reports, n)


def test_fit_recovers_the_damping_its_data_were_made_with_as_the_cli_does(cli, tmp_path):
    # Noise-free data made here: the closed spring's settled max/min T (what a fit
    # compares) at c_s = 14 lbf·s/ft; the fit starts from the thesis's 11.
    lbf_s_ft = 14.593902937 / 0.3048  # N·s/m per lbf·s/ft (units.rs)
    truth = Parameters.from_toml("").replace(**{"vehicle.spring_damping_n_s_m": 14 * lbf_s_ft})
    omegas = [3.0, 5.0, 7.0, 9.0, 12.0, 16.0]
    measured = [airspring.simulate(truth.replace(omega_rad_s=w), record=False).transmissibility_maxmin for w in omegas]
    data = pd.DataFrame({"law": "passive", "orifice_in": 0.0, "omega_rad_s": omegas, "transmissibility": measured})
    r = airspring.fit(Parameters.from_toml(""), data, ["cs"])
    # The optimiser stops when the misfit's spread over its simplex is below 1e-5 of
    # the start's (FitOptions); on this flat misfit that leaves a few tenths of a
    # percent, against the 21 % the start is off.
    assert r.values()["spring_damping_n_s_m"] / lbf_s_ft == pytest.approx(14.0, rel=5e-3)
    assert r.residual_rms < 1e-3 < r.start_residual_rms
    # The command line's fit of the same data and config: the same value, bit for bit.
    data.to_csv(tmp_path / "points.csv", index=False)
    (tmp_path / "base.toml").write_text("[solver]\nintegrator = \"adaptive\"\n")
    run_cli(cli, "fit", tmp_path / "points.csv", tmp_path / "base.toml", "--params", "cs", "--out", tmp_path / "fitted.toml")
    assert Parameters.from_toml(tmp_path / "fitted.toml").vehicle.spring_damping_n_s_m == r.values()["spring_damping_n_s_m"]
    assert isinstance(r.fitted_parameters, Parameters)
    assert r.fitted_parameters.vehicle.spring_damping_n_s_m == r.fitted[0]
    assert list(r.residuals.columns) == ["row", "quantity", "measured", "simulated", "relative"]
    assert pickle.loads(pickle.dumps(r)).values() == r.values()
    assert dataclasses.is_dataclass(r)
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.fitted = []  # type: ignore[misc]
    # A fit-data file reads as the DataFrame does.
    assert airspring.fit(None, FIT_POINTS, ["cs"], max_iterations=5, restarts=0).evaluations > 0


def test_fit_takes_global_samples_as_the_cli_does(cli, tmp_path):
    # Data with two basins' worth of doubt; the points are counted, not timed.
    data = pd.DataFrame({"law": "passive", "orifice_in": 0.0, "omega_rad_s": [4.0, 6.0, 8.0], "transmissibility": [1.2, 1.5, 2.0]})
    base = Parameters.from_toml("")
    r = airspring.fit(base, data, ["cs"], max_iterations=3, global_samples=5)
    plain = airspring.fit(base, data, ["cs"], max_iterations=3)
    assert r.evaluations >= 5 and r.evaluations != plain.evaluations
    # The command line's --global-samples: the same search, evaluation for evaluation.
    data.to_csv(tmp_path / "points.csv", index=False)
    (tmp_path / "base.toml").write_text("[solver]\nintegrator = \"adaptive\"\n")
    out = run_cli(cli, "fit", tmp_path / "points.csv", tmp_path / "base.toml", "--params", "cs", "--max-iterations", "3", "--global-samples", "5", "--json")
    cli_fit = json.loads(out.stdout)
    assert cli_fit["evaluations"] == r.evaluations
    assert cli_fit["fitted"]["spring_damping_n_s_m"] == r.values()["spring_damping_n_s_m"]
    for bad, match in ((-1, "global_samples = -1"), (10**7, "global_samples = 10000000"), (1.5, "global_samples")):
        with pytest.raises((ValueError, TypeError), match=match):
            airspring.fit(base, data, ["cs"], global_samples=bad)


def test_bad_fits_are_refused(tmp_path):
    with pytest.raises(ValueError, match="volume"):
        airspring.fit(None, FIT_POINTS, ["cs", "volume"])
    with pytest.raises(FileNotFoundError):
        airspring.fit(None, tmp_path / "none.csv", ["cs"])
    with pytest.raises(ValueError, match="LO < HI"):
        airspring.fit(None, FIT_POINTS, ["cs"], bounds={"cs": (100.0, 10.0)})
    with pytest.raises(ValueError, match="max_iterations = -3"):
        airspring.fit(None, FIT_POINTS, ["cs"], max_iterations=-3)
    bad = pd.DataFrame({"law": ["passive"], "orifice_in": [0.0], "omega_rad_s": [-4.0], "transmissibility": [1.2]})
    with pytest.raises(ValueError, match="omega"):
        airspring.fit(None, bad, ["cs"])
