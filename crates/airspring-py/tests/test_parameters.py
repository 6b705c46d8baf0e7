"""Parameters: construction, access by section attribute and dotted key, exact
round trips (TOML, pickle), and every bad input refused with the key named,
nothing changed, the interpreter alive."""

from __future__ import annotations

import copy
import math
import pickle
from fractions import Fraction

import numpy as np
import pandas as pd
import pytest

import airspring
from airspring import Parameters, study
from conftest import GOLDEN, ROOT

THESIS_INPUT = ROOT / "examples" / "data" / "input.dat"


def test_sections_and_keys_come_from_the_library():
    p = Parameters.thesis()
    sections = Parameters.sections()
    for s in ["vehicle", "air_spring", "orifice", "terrain", "run", "control", "solver"]:
        assert s in sections
    assert "orifice.open_diameter_m" in airspring.keys()
    assert "solver.pressure_lag" in airspring.keys()
    assert set(dir(p.orifice)) == set(sections["orifice"])
    assert "orifice" in dir(p)
    # The thesis input: ms = 4.6 slug, dh = 10.5 in.
    assert p.vehicle.sprung_mass_kg == pytest.approx(4.6 * 14.593902937, rel=1e-15)  # units.rs: 1 slug = 14.593902937 kg
    assert p.air_spring.design_height_m == pytest.approx(10.5 * 0.0254, rel=1e-15)
    assert p.solver.integrator == "thesis"
    assert p.solver.pressure_lag is None
    assert "Thesis bo = 0 in" in airspring.key_doc("orifice.open_diameter_m")


def test_attribute_and_item_access_set_and_validate():
    p = Parameters.thesis()
    p.orifice.open_diameter_m = 0.0127
    assert p["orifice.open_diameter_m"] == 0.0127
    p["control.law"] = "approach"
    assert p.control.law == "approach"
    p.solver.pressure_lag = False
    assert p.solver.pressure_lag is False
    p.solver.pressure_lag = None
    assert p.solver.pressure_lag is None
    p.terrain.omega_rad_s = 6  # an int is a number
    assert p.terrain.omega_rad_s == 6.0


def test_replace_sets_keys_together_and_leaves_the_original():
    p = Parameters.thesis()
    # The stroke moved in two steps would pass through an invalid set; together it is valid.
    q = p.replace(**{"air_spring.stroke_min_m": 0.25, "air_spring.stroke_max_m": 0.40, "air_spring.design_height_m": 0.3})
    assert q.air_spring.stroke_min_m == 0.25 and p.air_spring.stroke_min_m != 0.25
    r = p.replace(open_diameter_m=0.0127, law="approach")
    assert (r.orifice.open_diameter_m, r.control.law) == (0.0127, "approach")


def test_toml_and_pickle_round_trip_exactly(tmp_path):
    p = Parameters.thesis().replace(**{"orifice.open_diameter_m": 0.1 + 0.2 - 0.3 + 0.0127, "control.law": "position"})
    text = p.to_toml()
    q = Parameters.from_toml(text)
    # A TOML config without an integrator runs adaptive; this one names it.
    assert q == p
    f = tmp_path / "c.toml"
    f.write_text(text)
    assert Parameters.from_toml(f) == p
    assert Parameters.from_toml(str(f)) == p
    assert Parameters.load(f) == p
    for other in (pickle.loads(pickle.dumps(p)), copy.deepcopy(p), p.copy()):
        assert other == p and other is not p
        assert other.orifice.open_diameter_m == p.orifice.open_diameter_m  # bit for bit
    assert Parameters.from_toml("").solver.integrator == "adaptive"


def test_thesis_input_reads_the_thesis_file():
    p = Parameters.from_thesis_input(THESIS_INPUT)
    assert p == Parameters.load(THESIS_INPUT)
    assert p.solver.integrator == "thesis"
    assert "input.dat" in p.source


# ---------------------------------------------------------------- bad input

BAD_SETS = [
    # (key, value, exception, text the message must hold)
    ("orifice.open_diameter_m", -1.0, ValueError, "orifice.open_diameter_m = -1"),
    ("orifice.open_diameter_m", math.nan, ValueError, "orifice.open_diameter_m = NaN"),
    ("vehicle.sprung_mass_kg", math.inf, ValueError, "vehicle.sprung_mass_kg = inf"),
    ("orifice.discharge_coefficient", 1.5, ValueError, "must lie in (0, 1]"),
    ("orifice.open_diameter_m", 0.03, ValueError, "β = d/D < 1"),
    ("orifice.open_diameter_m", "wide", TypeError, "expected a number"),
    ("orifice.open_diameter_m", None, TypeError, "not optional"),
    ("orifice.open_diameter_m", [1.0], TypeError, "list"),
    ("orifice.open_diameter_m", 10**400, ValueError, "not representable"),
    ("control.law", "law2", ValueError, "passive"),
    ("control.law", 2, TypeError, "expected a name"),
    ("solver.pressure_lag", 1.0, TypeError, "expected a boolean"),
    ("solver.integrator", "euler", ValueError, "adaptive"),
    ("orifice.open_diam", 1.0, ValueError, "section `orifice` has open_diameter_m"),
    ("vehicles.sprung_mass_kg", 1.0, ValueError, "did you mean `vehicle.sprung_mass_kg`"),
    ("orifice", 1.0, ValueError, "is a section"),
]


@pytest.mark.parametrize("key,value,exc,text", BAD_SETS)
def test_a_bad_value_is_refused_naming_it_and_nothing_changes(key, value, exc, text):
    p = Parameters.thesis()
    before = p.copy()
    with pytest.raises(exc) as e:
        p[key] = value
    assert text in str(e.value)
    assert p == before
    with pytest.raises(exc):
        p.replace(**{key: value})
    section, _, field = key.partition(".")
    if field and section in Parameters.sections():
        with pytest.raises(exc):
            setattr(getattr(p, section), field, value)
    assert p == before


def test_attribute_errors_are_also_value_errors():
    p = Parameters.thesis()
    assert not hasattr(p.orifice, "open_diam")
    assert not hasattr(p, "orifices")
    with pytest.raises(ValueError, match="orifices"):
        p.orifices
    with pytest.raises(AttributeError, match="set a key of the section"):
        p.orifice = 1
    with pytest.raises(TypeError):
        p[3] = 1.0
    with pytest.raises(ValueError, match="several sections|unknown"):
        p.replace(nonsense=1.0)


def test_bad_files_and_texts_name_the_file_and_the_problem(tmp_path):
    with pytest.raises(FileNotFoundError, match="missing.toml"):
        Parameters.from_toml("missing.toml")
    with pytest.raises(FileNotFoundError, match="nope.dat"):
        Parameters.from_thesis_input(tmp_path / "nope.dat")
    with pytest.raises(IsADirectoryError):
        Parameters.from_thesis_input(tmp_path)
    with pytest.raises(ValueError, match="sprung_mass"):
        Parameters.from_toml("[vehicle]\nsprung_mass = 60.0\n")
    with pytest.raises(ValueError, match="orifice.open_diameter_m = -1"):
        Parameters.from_toml("[orifice]\nopen_diameter_m = -1.0\n")
    with pytest.raises(ValueError):
        Parameters.from_toml("[vehicle\n")
    with pytest.raises(TypeError):
        Parameters.from_toml(42)
    binary = tmp_path / "b.toml"
    binary.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(ValueError, match="UTF-8"):
        Parameters.from_toml(binary)
    # A thesis input with a zero amplitude: named by the thesis field and its line.
    lines = (GOLDEN / "thesis-closed-omega4.input.dat").read_text().splitlines()
    ta = next(i for i, l in enumerate(lines) if " ta " in f" {l} " or "ta -" in l)
    lines[ta] = "-1.0      ta - terrain amplitude"
    bad = tmp_path / "bad.dat"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(ValueError) as e:
        Parameters.from_thesis_input(bad)
    assert "terrain.amplitude_m" in str(e.value) and "`ta`" in str(e.value) and f"line {ta + 1}" in str(e.value)


# ---------------------------------------------------------------- numpy values


NUMPY_SETS = [
    # (key, numpy value, what the key then holds)
    ("orifice.open_diameter_m", np.float32(0.01), float(np.float32(0.01))),
    ("orifice.open_diameter_m", np.float64(0.01), 0.01),
    ("orifice.open_diameter_m", np.array(0.0127), 0.0127),
    ("orifice.open_diameter_m", np.array(0.01, dtype=np.float32), float(np.float32(0.01))),
    ("orifice.open_diameter_m", np.float16(0.01), float(np.float16(0.01))),
    ("orifice.open_diameter_m", np.longdouble(0.01), 0.01),
    ("terrain.omega_rad_s", np.int32(6), 6.0),
    ("terrain.omega_rad_s", np.int64(6), 6.0),
    ("terrain.omega_rad_s", np.uint8(6), 6.0),
    ("terrain.omega_rad_s", np.array(6), 6.0),
    ("terrain.omega_rad_s", Fraction(13, 2), 6.5),
    ("terrain.seed", np.int64(5), 5),
    ("terrain.seed", np.int32(5), 5),
    ("terrain.seed", np.uint64(7), 7),
    ("terrain.seed", np.array(9, dtype=np.int16), 9),
    ("terrain.seed", np.float64(3.0), 3),
    ("solver.pressure_lag", np.bool_(False), False),
    ("solver.pressure_lag", np.array(True), True),
    ("levelling.enabled", np.bool_(False), False),
    ("control.law", np.str_("approach"), "approach"),
    ("control.law", np.array("position"), "position"),
]


@pytest.mark.parametrize("key,value,held", NUMPY_SETS, ids=[f"{k}={v!r}" for k, v, _ in NUMPY_SETS])
def test_numpy_scalars_and_0d_arrays_are_the_values_they_hold(key, value, held):
    p = Parameters.thesis()
    section, field = key.split(".")
    setattr(getattr(p, section), field, value)
    # What the key holds is a plain Python value (a seed reads back as a float, as every number).
    assert p[key] == held and type(p[key]) in (float, bool, str) and not isinstance(p[key], np.generic)
    # The same through every way of setting a key, and the same as the Python value.
    q, r = p.copy(), p.copy()
    q[key] = value
    assert q == p == p.replace(**{key: value}) == r.replace(**{key: held})


NUMPY_BAD_SETS = [
    # (key, value, exception, texts the message must hold)
    ("orifice.open_diameter_m", np.float32("nan"), ValueError, ["orifice.open_diameter_m = NaN"]),
    ("orifice.open_diameter_m", np.array(np.nan), ValueError, ["orifice.open_diameter_m = NaN"]),
    ("vehicle.sprung_mass_kg", np.float64("inf"), ValueError, ["vehicle.sprung_mass_kg = inf"]),
    ("vehicle.sprung_mass_kg", np.float32("-inf"), ValueError, ["vehicle.sprung_mass_kg = -inf"]),
    ("terrain.seed", np.float64(5.5), TypeError, ["terrain.seed = 5.5", "whole number"]),
    ("terrain.seed", np.float32(2.5), TypeError, ["terrain.seed = 2.5", "whole number"]),
    ("terrain.seed", np.int64(-1), ValueError, ["terrain.seed"]),
    ("orifice.open_diameter_m", np.bool_(True), TypeError, ["orifice.open_diameter_m", "expected a number"]),
    ("solver.pressure_lag", np.float64(1.0), TypeError, ["solver.pressure_lag", "expected a boolean"]),
    ("control.law", np.int64(2), TypeError, ["control.law", "expected a name"]),
    ("orifice.open_diameter_m", np.complex128(0.01), TypeError, ["orifice.open_diameter_m", "complex"]),
    ("orifice.open_diameter_m", np.datetime64("2026-01-01"), TypeError, ["orifice.open_diameter_m", "datetime64"]),
    # An array is several values even with one element: refused, not unwrapped.
    ("orifice.open_diameter_m", np.array([0.01]), TypeError, ["orifice.open_diameter_m", "shape (1,)"]),
    ("terrain.seed", np.array([[5]]), TypeError, ["terrain.seed", "shape (1, 1)"]),
    ("solver.pressure_lag", np.array([True]), TypeError, ["solver.pressure_lag", "shape (1,)"]),
]


@pytest.mark.parametrize("key,value,exc,texts", NUMPY_BAD_SETS, ids=[f"{k}={v!r}" for k, v, _, _ in NUMPY_BAD_SETS])
def test_a_bad_numpy_value_is_refused_naming_the_key_and_nothing_changes(key, value, exc, texts):
    p = Parameters.thesis()
    before = p.copy()
    section, field = key.split(".")
    for set_it in (
        lambda: p.__setitem__(key, value),
        lambda: setattr(getattr(p, section), field, value),
        lambda: p.replace(**{key: value}),
    ):
        with pytest.raises(exc) as e:
            set_it()
        for text in texts:
            assert text in str(e.value)
        assert p == before


def test_numpy_numbers_work_as_function_arguments():
    grid = airspring.frequency_grid(np.float64(2), np.float32(10), np.int64(5), log=np.bool_(True))
    assert grid.tolist() == airspring.frequency_grid(2.0, 10.0, 5, log=True).tolist()
    assert airspring.frequency_grid(np.array(2), np.array(10.0), np.array(3)).tolist() == [2.0, 6.0, 10.0]
    p = Parameters.from_toml("[orifice]\nopen_diameter_m = 0.0127\n")
    for omegas, d in [
        (np.array([4.0, 6.0]), np.float32(0.01)),  # its float32 value, not 0.01
        (np.array([4, 6], dtype=np.int32), np.array(0.01)),
        ([np.float32(4), np.int64(6)], np.float64(0.01)),
    ]:
        got = airspring.sweep(p, omegas, ["closed", "law2"], open_diameter_m=d)
        want = airspring.sweep(p, [4.0, 6.0], ["closed", "law2"], open_diameter_m=float(d))
        pd.testing.assert_frame_equal(got, want, check_exact=True)
    r = airspring.simulate(p, record=np.bool_(False))
    assert r.history is None and r.transmissibility == airspring.simulate(p, record=False).transmissibility
    # Counts, seeds and bounds of the studies.
    box = {"orifice.open_diameter_m": (np.float32(0.004), np.array(0.02))}
    a = study.latin_hypercube(box, np.int64(4), seed=np.int32(3))
    b = study.latin_hypercube({"orifice.open_diameter_m": (float(np.float32(0.004)), 0.02)}, 4, seed=3)
    pd.testing.assert_frame_equal(a, b, check_exact=True)


def test_a_case_table_of_numpy_values_runs_as_the_python_values():
    cases = pd.DataFrame(
        {
            "orifice.open_diameter_m": pd.Series([np.float32(0.01), np.array(0.0127)], dtype=object),
            "terrain.seed": pd.Series([np.int64(1), np.int32(2)], dtype=object),
            "solver.pressure_lag": pd.Series([np.bool_(False), np.array(True)], dtype=object),
        }
    )
    plain = pd.DataFrame(
        {
            "orifice.open_diameter_m": [float(np.float32(0.01)), 0.0127],
            "terrain.seed": [1.0, 2.0],
            "solver.pressure_lag": [False, True],
        }
    )
    # The thesis integrator: the one a pressure lag belongs to.
    base = Parameters.thesis()
    got = study.run(cases, ["transmissibility", "steps"], base=base, progress=False)
    want = study.run(plain, ["transmissibility", "steps"], base=base, progress=False)
    assert got["error"].isna().all(), got["error"].tolist()
    for m in ["transmissibility", "steps"]:
        assert got[m].tolist() == want[m].tolist()
    bad = pd.DataFrame({"orifice.open_diameter_m": pd.Series([np.float32(0.01), np.array([0.01])], dtype=object)})
    with pytest.raises(TypeError, match=r"column 'orifice.open_diameter_m', row 1.*shape \(1,\)"):
        study.run(bad, progress=False)


@pytest.mark.parametrize(
    "call,text",
    [
        (lambda: airspring.frequency_grid(2, 10, np.array([5])), r"points: expected a single value.*shape \(1,\)"),
        (lambda: airspring.frequency_grid(np.array([2.0]), 10, 5), r"from_rad_s: expected a single value"),
        (lambda: airspring.frequency_grid(2, 10, np.float64(5.0)), r"points: expected a whole number"),
        (lambda: airspring.frequency_grid(2, 10, np.bool_(True)), r"points: expected a whole number"),
        (lambda: airspring.sweep(None, [4.0], open_diameter_m=np.array([0.01])), r"open_diameter_m: expected a single value"),
        (lambda: airspring.sweep(None, np.array(4.0)), r"omegas_rad_s: expected a sequence"),
        (lambda: airspring.sweep(None, [np.array([4.0])]), r"omegas_rad_s\[0\]: expected a single value"),
        (lambda: airspring.sweep(None, [np.bool_(True)]), r"omegas_rad_s\[0\]"),
        (lambda: airspring.simulate(None, record=np.array([True])), r"record: expected a single value"),
        (lambda: airspring.stiffness(None, [1.0], np.array([0.005])), r"amplitude_m: expected a single value"),
        (lambda: study.latin_hypercube(BOX_NP, np.array([4])), r"n: expected a single value"),
        (lambda: study.grid({"terrain.seed": np.array(5)}), r"expected a sequence"),
    ],
)
def test_a_numpy_array_where_one_number_goes_is_refused_naming_the_argument(call, text):
    with pytest.raises(TypeError, match=text):
        call()


BOX_NP = {"orifice.open_diameter_m": (0.004, 0.02)}
