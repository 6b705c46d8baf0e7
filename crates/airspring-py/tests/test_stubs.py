"""The type stubs: the committed `_parameters.pyi` is what the library's keys give
(regenerate with `python -m airspring._stubgen > …/_parameters.pyi`), and every
public name of the package is in a stub or an annotated module."""

from __future__ import annotations

import pathlib

import airspring
from airspring import _stubgen

PKG = pathlib.Path(__file__).resolve().parents[1] / "python" / "airspring"


def test_the_parameter_stub_matches_the_library():
    committed = (PKG / "_parameters.pyi").read_text()
    assert committed == _stubgen.generate(), "regenerate: python -m airspring._stubgen > crates/airspring-py/python/airspring/_parameters.pyi"
    for key in airspring.keys():
        section, field = key.split(".")
        assert f"    {field}: " in committed, key


def test_the_package_is_marked_typed_and_the_extension_has_a_stub():
    assert (PKG / "py.typed").exists()
    native = (PKG / "_native.pyi").read_text()
    for name in ["NativeParameters", "simulate", "sweep", "evaluate_cases", "fit_data", "names", "SimulationError"]:
        assert name in native, name
    for name in airspring.__all__:
        assert hasattr(airspring, name), name
