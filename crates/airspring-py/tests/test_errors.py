"""The exceptions: every one an AirspringError and the builtin it always was, and
refused parameters carry every problem as data (key, value, message)."""

from __future__ import annotations

import pathlib
import pickle
import re

import pytest

import airspring
from airspring import AirspringError, InvalidParametersError, ParameterProblem, Parameters

PKG = pathlib.Path(__file__).resolve().parents[1]


def test_two_bad_keys_give_two_problems_naming_both_keys_and_values():
    p = Parameters.thesis()
    with pytest.raises(InvalidParametersError) as info:
        p.replace(**{"vehicle.sprung_mass_kg": -3.0, "air_spring.accumulator_volume_m3": -0.5})
    e = info.value
    assert isinstance(e, AirspringError) and isinstance(e, ValueError)
    by_key = {q.key: q for q in e.problems}
    assert set(by_key) == {"vehicle.sprung_mass_kg", "air_spring.accumulator_volume_m3"}
    assert by_key["vehicle.sprung_mass_kg"].value == -3.0
    assert by_key["air_spring.accumulator_volume_m3"].value == -0.5
    assert all(isinstance(q, ParameterProblem) and q.message for q in e.problems)
    # As pydantic's errors(): dicts with the same three fields.
    assert {d["key"]: d["value"] for d in e.errors()} == {q.key: q.value for q in e.problems}
    assert set(e.errors()[0]) == {"key", "value", "message"}
    # The message is as before: where the parameters came from, then each problem.
    assert str(e).startswith("the embedded thesis vehicle: invalid parameters:")
    assert "vehicle.sprung_mass_kg = -3" in str(e) and "accumulator_volume_m3 = -0.5" in str(e)
    # Nothing changed, and a problem is frozen.
    assert p.vehicle.sprung_mass_kg > 0
    with pytest.raises(AttributeError):
        e.problems[0].value = 1.0  # type: ignore[misc]


def test_a_config_with_bad_values_lists_each_and_pickles_with_them():
    with pytest.raises(InvalidParametersError) as info:
        Parameters.from_toml("[vehicle]\nsprung_mass_kg = -1.0\ntire_mass_kg = 0.0\n")
    e = info.value
    assert [q.key for q in e.problems] == ["vehicle.sprung_mass_kg", "vehicle.tire_mass_kg"]
    assert [q.value for q in e.problems] == [-1.0, 0.0]
    assert str(e).startswith("TOML text: ")
    back = pickle.loads(pickle.dumps(e))
    assert type(back) is InvalidParametersError and back.problems == e.problems and str(back) == str(e)


def test_a_name_not_on_its_list_is_a_problem_with_the_name_as_its_value():
    with pytest.raises(InvalidParametersError) as info:
        Parameters.thesis()["control.law"] = "law9"
    (q,) = info.value.problems
    assert (q.key, q.value) == ("control.law", "law9")
    assert "approach" in q.message  # the names it takes


def test_a_run_refused_for_its_measurement_names_the_key():
    p = Parameters.thesis()
    p.terrain.amplitude_m = 0.0
    with pytest.raises(InvalidParametersError) as info:
        airspring.simulate(p)
    assert [(q.key, q.value) for q in info.value.problems] == [("terrain.amplitude_m", 0.0)]


@pytest.mark.parametrize(
    "call,builtin,cls",
    [
        (lambda: Parameters.thesis().orifice.no_such_key, AttributeError, airspring.UnknownParameterError),
        (lambda: Parameters.thesis()["orifice.no_such_key"], ValueError, airspring.UnknownParameterError),
        (lambda: Parameters.thesis().replace(**{"orifice.open_diameter_m": "wide"}), TypeError, airspring.ArgumentTypeError),
        (lambda: Parameters.from_toml("/no/such/config.toml"), FileNotFoundError, airspring.MissingFileError),
        (lambda: Parameters.from_toml(pathlib.Path("/")), IsADirectoryError, airspring.NotAFileError),
        (lambda: Parameters.from_toml("[vehicle\n"), ValueError, airspring.InputError),
        (lambda: setattr(Parameters.thesis(), "orifice", 1), AttributeError, airspring.ReadOnlyAttributeError),
        (lambda: airspring.simulate(None, law="law9"), ValueError, airspring.InputError),
        (lambda: airspring.simulate("thesis"), TypeError, airspring.ArgumentTypeError),
        (lambda: airspring.sweep(None, []), ValueError, airspring.InputError),
        (lambda: airspring.describe("roads"), ValueError, airspring.InputError),
        (lambda: airspring.study.grid({"orifice.nope": [1.0]}), ValueError, airspring.UnknownParameterError),
        (lambda: airspring.study.run({"orifice.open_diameter_m": [0.01]}, metrics=["nope"]), ValueError, airspring.InputError),
        (lambda: airspring.frequency_grid(2.0, 1.0, 3), ValueError, airspring.InputError),
    ],
)
def test_every_refusal_is_an_airspring_error_and_its_builtin(call, builtin, cls):
    with pytest.raises(cls) as info:
        call()
    assert isinstance(info.value, AirspringError) and isinstance(info.value, builtin)


def test_the_run_errors_are_airspring_errors_and_runtime_errors():
    for cls in (airspring.SimulationError, airspring.InternalError):
        assert issubclass(cls, AirspringError) and issubclass(cls, RuntimeError)
    # The native module raises the package's class (one class, not two).
    assert airspring._native.SimulationError is airspring.SimulationError


def test_no_exception_is_raised_but_the_packages():
    """The one rule in code: the package's sources raise only its own classes (a
    bare AttributeError only for the dunder protocol), the native module none of
    pyo3's builtins."""
    # _stubgen is a developer's tool, not the package's API.
    python = [f for f in (PKG / "python" / "airspring").glob("*.py") if f.name != "_stubgen.py"]
    builtin = re.compile(r"raise (ValueError|TypeError|RuntimeError|FileNotFoundError|IsADirectoryError|KeyError)\(")
    for f in python:
        for n, line in enumerate(f.read_text().splitlines(), 1):
            assert not builtin.search(line), f"{f.name}:{n}: {line.strip()}"
            if "raise AttributeError(" in line:
                assert line.strip() in ("raise AttributeError(field)", "raise AttributeError(name)"), f"{f.name}:{n}"
    for f in (PKG / "src").glob("*.rs"):
        text = f.read_text()
        assert not re.search(r"Py(ValueError|TypeError|RuntimeError|FileNotFoundError|Exception)::new_err", text), f.name
        assert "create_exception!" not in text, f.name


def test_a_thesis_input_with_a_bad_value_gives_its_problem_as_data(tmp_path):
    from conftest import GOLDEN

    lines = (GOLDEN / "thesis-closed-omega4.input.dat").read_text().splitlines()
    ta = next(i for i, l in enumerate(lines) if " ta " in f" {l} " or "ta -" in l)
    lines[ta] = "-1.0      ta - terrain amplitude"
    bad = tmp_path / "bad.dat"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(InvalidParametersError) as info:
        Parameters.from_thesis_input(bad)
    (q,) = info.value.problems
    assert q.key == "terrain.amplitude_m" and q.value < 0 and q.message
    # The message still names the thesis field and its line.
    assert "`ta`" in str(info.value) and f"line {ta + 1}" in str(info.value)
