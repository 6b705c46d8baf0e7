"""The type stubs: the committed `_parameters.pyi` is what the library's keys give
and `_native.pyi` what the built module declares (regenerate both with
`python -m airspring._stubgen [native] > …`); both ship in the package, which is
marked typed."""

from __future__ import annotations

import ast
import inspect
import pathlib

import pytest

import airspring
from airspring import _stubgen

PKG = pathlib.Path(__file__).resolve().parents[1] / "python" / "airspring"


def test_the_parameter_stub_matches_the_library():
    committed = (PKG / "_parameters.pyi").read_text()
    assert committed == _stubgen.generate(), "regenerate: python -m airspring._stubgen > crates/airspring-py/python/airspring/_parameters.pyi"
    for key in airspring.keys():
        section, field = key.split(".")
        assert f"    {field}: " in committed, key


def test_the_native_stub_is_what_the_built_module_declares():
    committed = (PKG / "_native.pyi").read_text()
    assert committed == _stubgen.native(), "regenerate: python -m airspring._stubgen native > crates/airspring-py/python/airspring/_native.pyi"
    tree = ast.parse(committed)
    declared = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    declared |= {a.asname for n in tree.body if isinstance(n, ast.ImportFrom) and n.level == 1 for a in n.names}
    public = {n for n in vars(airspring._native) if not n.startswith("_")}
    assert declared == public
    # Every parameter with its name, in order, as the module takes it.
    sig = {n.name: [a.arg for a in n.args.args] for n in tree.body if isinstance(n, ast.FunctionDef)}
    assert sig["simulate"] == list(inspect.signature(airspring._native.simulate).parameters)


def test_the_generator_refuses_a_parameter_it_has_no_type_for(monkeypatch):
    monkeypatch.delitem(_stubgen.NATIVE_TYPES, "settle_s")
    with pytest.raises(KeyError, match=r"ride\(settle_s\)"):
        _stubgen.native()


def test_the_installed_package_ships_its_stubs_and_is_marked_typed():
    installed = pathlib.Path(airspring.__file__).parent
    for name in ["py.typed", "_native.pyi", "_parameters.pyi"]:
        assert (installed / name).exists(), name
        assert (PKG / name).exists(), name
    for name in airspring.__all__:
        assert hasattr(airspring, name), name
