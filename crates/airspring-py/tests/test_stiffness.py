"""Dynamic stiffness from Python equals `airspring stiffness --out` (checked by the
Rust tests against the linear two-volume model), and bad rig settings are named."""

from __future__ import annotations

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
        (dict(frequencies_hz=[1.0, 0.0]), ValueError, "frequencies_hz: 0"),
        (dict(frequencies_hz=[]), ValueError, "frequencies_hz"),
        (dict(static_height_m=5.0), ValueError, "5"),
        (dict(law="law9"), ValueError, "law9"),
        (dict(open_diameter_m=-1.0), ValueError, "open_diameter_m = -1"),
    ],
)
def test_bad_rig_settings_are_refused(kwargs, exc, text):
    args = {"frequencies_hz": [1.0], "amplitude_m": 0.005, **kwargs}
    with pytest.raises(exc, match=text):
        airspring.stiffness(Parameters.thesis(), **args)
