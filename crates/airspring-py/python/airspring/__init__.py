"""airspring: an active air-spring quarter-vehicle suspension, from Python.

The Rust library ``airspring`` (a sprung mass on an air spring switched onto an
accumulator through a controlled orifice, a tire mass on a tire spring and
damper, driven by a road (the thesis's sine, a chirp, a bump or step, an ISO 8608
random road or a measured profile), control laws; the thesis model reproduced
exactly, with better numerics as options) for notebooks: SI throughout, the unit
in every name.

>>> import airspring
>>> p = airspring.Parameters.thesis()
>>> p.orifice.open_diameter_m = 0.0127
>>> r = airspring.simulate(p, law="approach")
>>> r.transmissibility, r.to_pandas()                                # doctest: +SKIP
>>> airspring.sweep(p, [2, 4, 6, 8], configurations=["closed", "law2"])  # doctest: +SKIP

Parameter studies, here or on a Dask cluster: :mod:`airspring.study`.
"""

from . import study
from ._errors import (
    AirspringError,
    ArgumentTypeError,
    InputError,
    InternalError,
    InvalidParametersError,
    MissingFileError,
    NotAFileError,
    ParameterProblem,
    ReadOnlyAttributeError,
    SimulationError,
    UnknownParameterError,
)
from ._native import NativeParameters as _NativeParameters  # noqa: F401
from ._parameters import Parameters, Section, key_doc, keys
from ._run import (
    CONFIGURATIONS,
    FIT_PARAMETERS,
    INTEGRATORS,
    LEVELLING_COLUMNS,
    LAWS,
    METRICS,
    OBJECTIVES,
    RIDE_COLUMNS,
    RUN_COLUMNS,
    STIFFNESS_COLUMNS,
    SWEEP_COLUMNS,
    Figure,
    FitResult,
    OptimizeResult,
    ParetoResult,
    SimulationResult,
    describe,
    figure_curves,
    figures,
    fit,
    frequency_grid,
    optimize,
    ride,
    simulate,
    stiffness,
    sweep,
)

__version__ = "0.1.0"

__all__ = [
    "AirspringError",
    "ArgumentTypeError",
    "InputError",
    "InternalError",
    "InvalidParametersError",
    "MissingFileError",
    "NotAFileError",
    "ParameterProblem",
    "ReadOnlyAttributeError",
    "CONFIGURATIONS",
    "FIT_PARAMETERS",
    "INTEGRATORS",
    "LAWS",
    "LEVELLING_COLUMNS",
    "METRICS",
    "OBJECTIVES",
    "OptimizeResult",
    "ParetoResult",
    "RIDE_COLUMNS",
    "RUN_COLUMNS",
    "STIFFNESS_COLUMNS",
    "SWEEP_COLUMNS",
    "Figure",
    "FitResult",
    "Parameters",
    "Section",
    "SimulationError",
    "SimulationResult",
    "UnknownParameterError",
    "describe",
    "figure_curves",
    "figures",
    "fit",
    "frequency_grid",
    "key_doc",
    "keys",
    "optimize",
    "ride",
    "simulate",
    "stiffness",
    "study",
    "sweep",
]
