"""The exceptions airspring raises: every one an :class:`AirspringError`, and each
also the builtin exception it has always been (``ValueError``, ``TypeError``,
``FileNotFoundError``, ``RuntimeError``), so ``except ValueError`` keeps working.

The native module raises these classes too (``import_exception!`` in
``src/errors.rs``): this file imports nothing of the package, so it loads first.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Iterable


class AirspringError(Exception):
    """The base class of every exception airspring raises."""


class InputError(AirspringError, ValueError):
    """Bad input the caller can fix (a value, a name, a file's content): the message
    names the value and where it came from."""


class ArgumentTypeError(AirspringError, TypeError):
    """A value of the wrong kind (a ``str`` where a number goes, …)."""


class UnknownParameterError(InputError, AttributeError):
    """A parameter name that is no key of the parameter set (a ``ValueError``, and an
    ``AttributeError`` so that ``hasattr`` and ``getattr(..., default)`` work)."""


class ReadOnlyAttributeError(AirspringError, AttributeError):
    """An attribute that is not set this way (a whole section of a parameter set)."""


class MissingFileError(AirspringError, FileNotFoundError):
    """An input file that does not exist."""


class NotAFileError(AirspringError, IsADirectoryError):
    """An input path that is a folder."""


class SimulationError(AirspringError, RuntimeError):
    """A run that could not go on (it went non-finite, its step collapsed, …): the
    message names the time and the quantity."""


class InternalError(AirspringError, RuntimeError):
    """A failure that is no input's fault (a bug: please report it with its parameters)."""


Value = float | bool | str | None


@dataclasses.dataclass(frozen=True)
class ParameterProblem:
    """One refused parameter value: its dotted ``key``, the ``value`` given (SI) and
    the ``message`` saying what it must be."""

    key: str
    value: Value
    message: str


class InvalidParametersError(InputError):
    """Parameters the library refused. ``problems`` lists every problem found (a
    :class:`ParameterProblem` each: key, value, message), as pydantic's
    ``ValidationError.errors()``; ``errors()`` gives them as dicts."""

    problems: list[ParameterProblem]

    def __init__(self, message: str, problems: Iterable[ParameterProblem | tuple[str, Value, str]] = ()) -> None:
        super().__init__(message)
        self.problems = [p if isinstance(p, ParameterProblem) else ParameterProblem(*p) for p in problems]

    def errors(self) -> list[dict[str, Any]]:
        """``[{"key": …, "value": …, "message": …}, …]``, one per problem."""
        return [dataclasses.asdict(p) for p in self.problems]


def with_source(e: BaseException, source: str) -> BaseException:
    """The same exception (class and data) with its message prefixed by where the
    input came from (``"config base.toml: …"``)."""
    out = type(e)(f"{source}: {e}")
    out.__dict__.update(e.__dict__)
    return out
