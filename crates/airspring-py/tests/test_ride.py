"""Rides from Python equal `airspring ride --out` (the CLI's CSV, ISO 2631-1
metrics checked against their references by the Rust tests), and bad ride
arguments are refused naming the value."""

from __future__ import annotations

import pandas as pd
import pytest

import airspring
from airspring import Parameters
from conftest import run_cli


def road(speed: float = 20.0) -> Parameters:
    p = Parameters.thesis()
    p.terrain.kind = "iso8608"
    p.terrain.road_class = "C"
    p.terrain.speed_m_s = speed
    p.terrain.seed = 3
    return p


def test_a_ride_dataframe_equals_the_ride_csv(cli, tmp_path):
    out = tmp_path / "ride.csv"
    run_cli(cli, "ride", "--road", "iso8608:C", "--speeds", "10:20:2", "--distance", "150", "--seed", "3",
            "--config", "closed", "--config", "law2", "--out", out)
    want = pd.read_csv(out)
    got = airspring.ride(road(10.0), ["closed", "law2"], speeds_m_s=[10.0, 20.0], distance_m=150.0)
    assert list(got.columns) == list(want.columns) == list(airspring.RIDE_COLUMNS)
    pd.testing.assert_frame_equal(got, want, check_exact=True, check_dtype=False)
    # On the road, the accumulated law-2 spring rides softer than the closed one.
    assert got["body_accel_wk_rms_m_s2"].iloc[1] < got["body_accel_wk_rms_m_s2"].iloc[0]


def test_a_road_run_has_no_transmissibility():
    p = road()
    p.run.duration_s = 2.0
    r = airspring.simulate(p, integrator="adaptive")
    assert r.terrain == "iso8608" and r.transmissibility is None
    assert len(r.to_pandas()) > 100


@pytest.mark.parametrize(
    "kwargs,exc,text",
    [
        (dict(configurations=["mechanical"]), ValueError, "mechanical"),
        (dict(speeds_m_s=[10.0, -5.0]), ValueError, "-5"),
        (dict(speeds_m_s=[]), ValueError, "empty"),
        (dict(speeds_m_s="fast"), TypeError, "speeds_m_s"),
        (dict(distance_m=-1.0), ValueError, "distance_m = -1"),
        (dict(distance_m="far"), TypeError, "distance_m"),
        (dict(settle_s=float("nan")), ValueError, "settle_s = NaN"),
        (dict(integrator="euler"), ValueError, "euler"),
    ],
)
def test_bad_ride_arguments_are_refused(kwargs, exc, text):
    with pytest.raises(exc, match=text):
        airspring.ride(road(), **{"distance_m": 50.0, **kwargs})


def test_a_bump_needs_its_distance_and_a_missing_profile_is_named(tmp_path):
    p = Parameters.thesis()
    p.terrain.kind = "bump"
    with pytest.raises(ValueError, match="distance_m"):
        airspring.ride(p)
    q = Parameters.thesis()
    q["terrain.profile_file"] = str(tmp_path / "none.csv")
    q.terrain.kind = "profile"
    with pytest.raises(FileNotFoundError, match="none.csv"):
        airspring.ride(q, distance_m=10.0)
