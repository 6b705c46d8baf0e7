"""Parameters: construction, access by section attribute and dotted key, exact
round trips (TOML, pickle), and every bad input refused with the key named,
nothing changed, the interpreter alive."""

from __future__ import annotations

import copy
import math
import pickle

import pytest

import airspring
from airspring import Parameters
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
