"""Parameter sets: the Rust library's ``Parameters`` (SI, the unit in every
key), read and changed by section attribute (``p.orifice.open_diameter_m``) or
by dotted config key (``p["orifice.open_diameter_m"]``, ``p.replace(...)``).

A ``Parameters`` object is always valid: every change is validated by the
library at once, and a refused change (an unknown key, a wrong type, NaN, a
value out of range) raises with the library's message and leaves it as it was.
"""

from __future__ import annotations

import numbers
import os
from typing import Any, Callable, Iterator, Mapping

import numpy as np

from . import _native
from ._errors import (
    ArgumentTypeError,
    InputError,
    MissingFileError,
    NotAFileError,
    ReadOnlyAttributeError,
    UnknownParameterError,
    with_source,
)

Value = float | bool | str | None

_SECTIONS: dict[str, tuple[str, ...]] = {
    section: tuple(fields) for section, fields in _native.NativeParameters.sections()
}
_DOCS: dict[str, str] = dict(_native.NativeParameters.key_docs())


def keys() -> list[str]:
    """Every dotted parameter key (``"orifice.open_diameter_m"``), in config order."""
    return list(_native.NativeParameters.keys())


def key_doc(key: str) -> str:
    """The one-line documentation of a key (with its unit and thesis source)."""
    _check_key(key)
    return _DOCS.get(key, "")


def _check_key(key: Any) -> str:
    if not isinstance(key, str):
        raise ArgumentTypeError(f"a parameter key is a str such as 'orifice.open_diameter_m', not {type(key).__name__} ({key!r})")
    try:
        _native.NativeParameters.thesis().get(key)
    except UnknownParameterError as e:
        raise UnknownParameterError(str(e)) from None
    return key


# ------------------------------------------------------------ numbers
#
# One conversion for every value the package takes (a key's value, a function's
# argument, a study's column): numpy's scalars and 0-d arrays are the Python
# values they hold, so `np.float32(0.01)` and `np.int64(5)` work wherever 0.01
# and 5 do.


def _scalar(value: Any, what: str) -> Any:
    """A numpy scalar or 0-d array as the Python value it holds (``np.int64(5)`` → 5,
    ``np.float32(0.01)`` → its exact value as a float, ``np.bool_`` → bool);
    anything else as it is. An array of one or more dimensions is refused: even
    with one element it is a list of values, not a value."""
    if isinstance(value, np.ndarray):
        if value.ndim != 0:
            raise ArgumentTypeError(
                f"{what}: expected a single value, not a numpy array of shape {value.shape} (take one element: a[0])"
            )
        value = value[()]
    if isinstance(value, (np.number, np.bool_)):
        item = value.item()
        # np.longdouble's item() is itself: a float keeps what a float can.
        return float(item) if isinstance(item, np.floating) else item
    return value


def _key_value(key: str, value: Any) -> Any:
    """A value for a key as the library takes it: a bool, an int, a float, a str or
    None. Other real numbers (numpy's, ``fractions.Fraction``) become a float, other
    integers an int; what is none of these goes on for the library to name."""
    v = _scalar(value, key)
    if isinstance(v, (bool, int, float, str)) or v is None:
        return v
    if isinstance(v, numbers.Integral):
        return int(v)
    if isinstance(v, numbers.Real):
        return float(v)
    return v


def _is_number(v: Any) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool)


def _number(value: Any, what: str, unit: str | None = None) -> float:
    """A real number argument (a Python or numpy number, a 0-d array; not a bool)
    as a float; the library checks its range."""
    v = _scalar(value, what)
    if not _is_number(v):
        u = f" ({unit})" if unit else ""
        raise ArgumentTypeError(f"{what}: expected a number{u}, not {type(value).__name__} ({value!r:.80})")
    return float(v)


def _whole(value: Any, what: str) -> int:
    """A whole-number argument (a Python or numpy integer, a 0-d integer array; not a
    bool, not a float even if integral: a count is given as a count)."""
    v = _scalar(value, what)
    if isinstance(v, bool) or not isinstance(v, numbers.Integral):
        raise ArgumentTypeError(f"{what}: expected a whole number, not {type(value).__name__} ({value!r:.80})")
    return int(v)


def _flag(value: Any, what: str) -> bool:
    """True or False (Python's, numpy's, a 0-d bool array)."""
    v = _scalar(value, what)
    if not isinstance(v, bool):
        raise ArgumentTypeError(f"{what}: expected True or False, not {type(value).__name__} ({value!r:.80})")
    return v


def _read_text(path: str | os.PathLike[str], what: str) -> str:
    if not isinstance(path, (str, os.PathLike)):
        raise ArgumentTypeError(f"{what}: expected a path (str or os.PathLike), not {type(path).__name__} ({path!r})")
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except FileNotFoundError:
        raise MissingFileError(f"{what}: no such file: {os.fspath(path)}") from None
    except IsADirectoryError:
        raise NotAFileError(f"{what}: {os.fspath(path)} is a folder, not a file") from None
    except UnicodeDecodeError as e:
        raise InputError(f"{what}: {os.fspath(path)} is not UTF-8 text ({e})") from None


class Section:
    """One section of a parameter set (``p.orifice``): its keys as attributes.

    Reading gives the value (SI); setting validates the whole set and raises
    ``ValueError``/``TypeError`` with the library's message, changing nothing.
    """

    __slots__ = ("_params", "_name")

    def __init__(self, params: Parameters, name: str) -> None:
        object.__setattr__(self, "_params", params)
        object.__setattr__(self, "_name", name)

    def _key(self, field: str) -> str:
        if field not in _SECTIONS[self._name]:
            fields = ", ".join(_SECTIONS[self._name])
            raise UnknownParameterError(
                f"unknown parameter `{self._name}.{field}` (section `{self._name}` has {fields})"
            )
        return f"{self._name}.{field}"

    def __getattr__(self, field: str) -> Value:
        if field.startswith("__"):
            raise AttributeError(field)
        return self._params[self._key(field)]

    def __setattr__(self, field: str, value: Value) -> None:
        self._params[self._key(field)] = value

    def __dir__(self) -> list[str]:
        return list(_SECTIONS[self._name])

    def keys(self) -> tuple[str, ...]:
        """The section's keys (without the section)."""
        return _SECTIONS[self._name]

    def to_dict(self) -> dict[str, Value]:
        """``{key: value}`` of the section."""
        return {f: self._params[f"{self._name}.{f}"] for f in _SECTIONS[self._name]}

    def __repr__(self) -> str:
        inner = ", ".join(f"{k}={v!r}" for k, v in self.to_dict().items())
        return f"{self._name}({inner})"


class Parameters:
    """The physical and run parameters of a simulation, all SI, the unit in every key.

    ``Parameters()`` and ``Parameters.thesis()`` are the thesis vehicle and run
    with the thesis integrator; ``Parameters.from_toml("")`` is a config without
    keys (the thesis vehicle, adaptive integrator). Sections: ``vehicle``,
    ``air_spring``, ``orifice``, ``terrain``, ``run``, ``control``, ``solver``
    (``Parameters.sections()`` lists them all).

    >>> p = Parameters.thesis()
    >>> p.orifice.open_diameter_m = 0.0127          # 0.5 in, in metres
    >>> q = p.replace(**{"control.law": "approach", "terrain.omega_rad_s": 6.0})
    """

    __slots__ = ("_native", "source")

    _native: _native.NativeParameters
    source: str

    def __init__(self) -> None:
        object.__setattr__(self, "_native", _native.NativeParameters.thesis())
        object.__setattr__(self, "source", "the embedded thesis vehicle")

    @classmethod
    def _wrap(cls, native: _native.NativeParameters, source: str) -> Parameters:
        p = cls.__new__(cls)
        object.__setattr__(p, "_native", native)
        object.__setattr__(p, "source", source)
        return p

    # ------------------------------------------------------------ constructors

    @classmethod
    def _parse(cls, read: Callable[[str], _native.NativeParameters], text: str, source: str) -> Parameters:
        """The library's reading of a text; its error prefixed with where the text came from."""
        try:
            return cls._wrap(read(text), source)
        except InputError as e:
            raise with_source(e, source) from None

    @classmethod
    def thesis(cls) -> Parameters:
        """The thesis vehicle and run (the embedded default), thesis integrator."""
        return cls()

    @classmethod
    def from_toml(cls, path_or_text: str | os.PathLike[str]) -> Parameters:
        """A TOML config, from a path or from its text (a ``str`` with a newline, ``=``
        or ``[`` in it, or the empty string, is text; any other ``str`` a path).
        Missing keys take the thesis's values; a config that names no integrator
        runs ``adaptive``. Raises ``ValueError`` for an unknown key or a bad value
        (with the library's message; bad values an ``InvalidParametersError`` with
        each in ``.problems``) and ``FileNotFoundError`` for a missing file."""
        if isinstance(path_or_text, os.PathLike) or (
            isinstance(path_or_text, str)
            and path_or_text != ""
            and not any(c in path_or_text for c in "\n=[")
        ):
            text = _read_text(path_or_text, "from_toml")
            source = f"config {os.fspath(path_or_text)}"
        elif isinstance(path_or_text, str):
            text, source = path_or_text, "TOML text"
        else:
            raise ArgumentTypeError(
                f"from_toml: expected a path or TOML text, not {type(path_or_text).__name__} ({path_or_text!r})"
            )
        return cls._parse(_native.NativeParameters.from_toml, text, source)

    @classmethod
    def from_thesis_input(cls, path: str | os.PathLike[str]) -> Parameters:
        """A thesis input file (``input.dat``: one value a line, thesis units), in SI,
        with the thesis integrator. A bad value is named with its thesis field and
        line (``ValueError``)."""
        text = _read_text(path, "from_thesis_input")
        return cls._parse(_native.NativeParameters.from_thesis_input, text, f"thesis input {os.fspath(path)}")

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Parameters:
        """A TOML config or a thesis input file, told apart by content (as the
        command line's ``PATH``)."""
        text = _read_text(path, "load")
        if _native.NativeParameters.looks_like_thesis_input(text):
            return cls.from_thesis_input(path)
        return cls.from_toml(os.fspath(path) if isinstance(path, os.PathLike) else path)

    @staticmethod
    def sections() -> dict[str, tuple[str, ...]]:
        """``{section: its keys}``."""
        return dict(_SECTIONS)

    # ------------------------------------------------------------ access

    def __getattr__(self, name: str) -> Section:
        if name in _SECTIONS:
            return Section(self, name)
        if name.startswith("__"):
            raise AttributeError(name)
        raise UnknownParameterError(
            f"Parameters has no section `{name}` (the sections are {', '.join(_SECTIONS)})"
        )

    def __setattr__(self, name: str, value: Any) -> None:
        if name in _SECTIONS:
            raise ReadOnlyAttributeError(
                f"set a key of the section, such as `p.{name}.{_SECTIONS[name][0]} = …`, not the section `{name}`"
            )
        if name == "source":
            if not isinstance(value, str):
                raise ArgumentTypeError(f"source: expected a str, not {type(value).__name__}")
            object.__setattr__(self, name, value)
            return
        raise UnknownParameterError(
            f"Parameters has no section `{name}` (the sections are {', '.join(_SECTIONS)})"
        )

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | set(_SECTIONS))

    def __getitem__(self, key: str) -> Value:
        """The value of a dotted key, ``p["orifice.open_diameter_m"]`` (SI)."""
        _check_key(key)
        return self._native.get(key)

    def __setitem__(self, key: str, value: Value) -> None:
        self._set({key: value})

    def _set(self, changes: Mapping[str, Value]) -> None:
        for k in changes:
            _check_key(k)
        items = [(k, _key_value(k, v)) for k, v in changes.items()]
        try:
            self._native.set(items)
        except InputError as e:
            raise with_source(e, self.source) from None

    def replace(self, **changes: Value) -> Parameters:
        """A copy with dotted keys changed, validated together:
        ``p.replace(**{"orifice.open_diameter_m": 0.0127, "control.law": "approach"})``.
        Plain keyword names that are unique across sections work too
        (``p.replace(open_diameter_m=0.0127)``)."""
        resolved: dict[str, Value] = {}
        for name, value in changes.items():
            resolved[_resolve(name)] = value
        q = self.copy()
        q._set(resolved)
        return q

    def keys(self) -> list[str]:
        """Every dotted key."""
        return keys()

    def items(self) -> Iterator[tuple[str, Value]]:
        """``(dotted key, value)`` of every key."""
        for k in keys():
            yield k, self._native.get(k)

    def to_dict(self) -> dict[str, dict[str, Value]]:
        """``{section: {key: value}}`` (``None`` for an optional key left unset)."""
        return {s: Section(self, s).to_dict() for s in _SECTIONS}

    def to_toml(self) -> str:
        """The commented TOML config ``airspring init`` writes (reads back exactly)."""
        return self._native.to_toml()

    def measurement_warnings(self) -> list[str]:
        """Why a transmissibility measured from this set may mean little (``[]``: none)."""
        return list(self._native.measurement_warnings())

    # ------------------------------------------------------------ protocol

    def copy(self) -> Parameters:
        return Parameters._wrap(self._native.copy(), self.source)

    __copy__ = copy

    def __deepcopy__(self, memo: dict[int, Any]) -> Parameters:
        return self.copy()

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Parameters):
            return NotImplemented
        return self._native == other._native

    __hash__ = None  # type: ignore[assignment]  # mutable

    def __reduce__(self) -> tuple[Any, tuple[str, str]]:
        return (_restore, (self._native.state(), self.source))

    def __repr__(self) -> str:
        return f"<airspring.Parameters from {self.source}: law {self['control.law']}, orifice {self['orifice.open_diameter_m']} m, ω {self['terrain.omega_rad_s']} rad/s, {self['solver.integrator']} integrator>"


def _restore(state: str, source: str) -> Parameters:
    return Parameters._wrap(_native.NativeParameters.from_state(state), source)


def _resolve(name: str) -> str:
    """A dotted key, or a field name unique across the sections, as its dotted key."""
    if not isinstance(name, str):
        raise ArgumentTypeError(f"a parameter key is a str, not {type(name).__name__}")
    if "." in name:
        return _check_key(name)
    matches = [f"{s}.{name}" for s, fields in _SECTIONS.items() if name in fields]
    if len(matches) == 1:
        return matches[0]
    if matches:
        raise UnknownParameterError(f"`{name}` is a key of several sections: name one of {', '.join(matches)}")
    return _check_key(name)
