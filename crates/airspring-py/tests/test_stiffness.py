"""Dynamic stiffness from Python equals `airspring stiffness --out` (checked by the
Rust tests against the linear two-volume model), and bad rig settings are named."""

from __future__ import annotations

import signal
import subprocess
import sys

import pandas as pd
import pytest

import airspring
from airspring import Parameters
from conftest import run_cli


def test_a_stiffness_dataframe_equals_the_stiffness_csv(cli, tmp_path):
    out = tmp_path / "k.csv"
    run_cli(cli, "stiffness", "--amplitude", "0.005", "--from", "0.5", "--to", "5", "--points", "3", "--out", out)
    want = pd.read_csv(out)
    got = airspring.stiffness(Parameters.thesis(), want["frequency_hz"].to_numpy(), 0.005)
    assert list(want.columns) == list(airspring.STIFFNESS_COLUMNS)
    pd.testing.assert_frame_equal(got[list(want.columns)], want, check_exact=True, check_dtype=False)
    assert got["steady"].all()
    # The accumulator softens the spring at low frequency: |K| rises with f.
    assert got["stiffness_n_m"].is_monotonic_increasing


@pytest.mark.parametrize(
    "kwargs,exc,text",
    [
        (dict(amplitude_m=-0.01), ValueError, "-0.01"),
        (dict(amplitude_m=0.5), ValueError, "stroke"),
        (dict(amplitude_m="big"), TypeError, "amplitude_m"),
        (dict(frequencies_hz=[1.0, 0.0]), ValueError, "frequencies_hz: frequency 0 Hz"),
        (dict(frequencies_hz=[]), ValueError, "frequencies_hz"),
        (dict(static_height_m=5.0), ValueError, "5"),
        (dict(law="law9"), ValueError, "law9"),
        (dict(open_diameter_m=-1.0), ValueError, "open_diameter_m = -1"),
        # The library's limits, as the CLI's (issue 18).
        (dict(amplitude_m=1e-200), ValueError, "1.0e-6 of the static height"),
        (dict(frequencies_hz=[1e-9]), ValueError, "frequencies_hz: frequency 1e-9 Hz.*3.000e-6 Hz"),
        (dict(frequencies_hz=[1e-5]), ValueError, "orifice.dead_band"),
        (dict(frequencies_hz=[1.0] * 10001), ValueError, "10001 frequencies: give 1 … 10000"),
    ],
)
def test_bad_rig_settings_are_refused(kwargs, exc, text):
    args = {"frequencies_hz": [1.0], "amplitude_m": 0.005, **kwargs}
    with pytest.raises(exc, match=text):
        airspring.stiffness(Parameters.thesis(), **args)


# A rig at 1 Hz with no dead band and a stroke of 0.1 mm: the thesis's flow law
# crawls about Δp = 0, some ten million steps (tens of seconds) to the step cap.
SLOW_POINT = """
import sys
import airspring
p = airspring.Parameters.thesis().replace(**{"orifice.dead_band": 0.0})
print("started", flush=True)
try:
    airspring.stiffness(p, [1.0], 1e-4)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    sys.exit(3)
print("finished", flush=True)
"""


def test_ctrl_c_stops_a_long_stiffness_point():
    # Ctrl-C was only seen between frequencies: one slow point kept the interpreter
    # for its whole run. The rig now polls the stop inside the point.
    proc = subprocess.Popen([sys.executable, "-c", SLOW_POINT], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == "started"
        try:
            proc.wait(timeout=1.0)  # the point is under way (it takes far longer)
        except subprocess.TimeoutExpired:
            pass
        proc.send_signal(signal.SIGINT)
        # A safety bound far below the point's own run, not a timing assertion.
        out, err = proc.communicate(timeout=20)
    finally:
        proc.kill()
    assert proc.returncode == 3, (out, err)
    assert "interrupted" in out and "finished" not in out
