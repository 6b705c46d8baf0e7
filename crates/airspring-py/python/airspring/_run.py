"""Runs, sweeps and fits: the library's ``simulate``, ``sweep`` and ``fit`` with
results as numpy arrays and pandas DataFrames."""

from __future__ import annotations

import dataclasses
import os
from typing import Any, Callable, ClassVar, Sequence

import numpy as np
import pandas as pd

from . import _native
from ._errors import ArgumentTypeError, InputError, SimulationError, with_source
from ._parameters import Parameters, _flag, _is_number, _number, _read_text, _scalar, _whole

_NAMES = _native.names()
LAWS: tuple[str, ...] = tuple(n for n, _ in _NAMES["laws"])
INTEGRATORS: tuple[str, ...] = tuple(n for n, _ in _NAMES["integrators"])
CONFIGURATIONS: tuple[str, ...] = tuple(n for n, _ in _NAMES["configurations"])
METRICS: tuple[str, ...] = tuple(n for n, _ in _NAMES["metrics"])
OBJECTIVES: tuple[str, ...] = tuple(n for n, _ in _NAMES["objectives"])
FIT_PARAMETERS: tuple[str, ...] = tuple(n for n, _ in _NAMES["fit_parameters"])
RUN_COLUMNS: tuple[str, ...] = tuple(_NAMES["run_columns"])
#: The columns a run with levelling or a load step adds after ``RUN_COLUMNS``
#: (``simulate --out`` adds them too).
LEVELLING_COLUMNS: tuple[str, ...] = tuple(_NAMES["levelling_columns"])
SWEEP_COLUMNS: tuple[str, ...] = tuple(_NAMES["sweep_columns"])
RIDE_COLUMNS: tuple[str, ...] = tuple(_NAMES["ride_columns"])
STIFFNESS_COLUMNS: tuple[str, ...] = tuple(_NAMES["stiffness_columns"])
#: What ``stiffness()`` adds after ``STIFFNESS_COLUMNS`` (the library's table).
_STIFFNESS_EXTRA: tuple[str, ...] = tuple(_NAMES["stiffness_detail_columns"])



def describe(what: str) -> dict[str, str]:
    """``{name: description}`` of ``"laws"``, ``"integrators"``, ``"configurations"``,
    ``"metrics"`` (a study's run metrics) or ``"objectives"`` (a design study's)
    (the library's lists of names)."""
    if what not in ("laws", "integrators", "configurations", "metrics", "objectives"):
        raise InputError(f"describe({what!r}): expected 'laws', 'integrators', 'configurations', 'metrics' or 'objectives'")
    return dict(_NAMES[what])


@dataclasses.dataclass(frozen=True)
class Figure:
    """One of the thesis's figures ``airspring figures`` draws (a frozen dataclass; the
    library's catalogue): ``stem`` (its files' name), ``kind`` (``"frequency"``: curves
    against driving frequency; ``"time-history"``: one 12 s run), ``title``, ``about``,
    ``configurations`` (the curves, ``airspring.CONFIGURATIONS`` names), ``subject``
    (the one it is about, or None), ``quantity`` (the ``SWEEP_COLUMNS`` column a
    frequency figure draws), ``drive`` (where a time history is driven) and ``files``
    (what ``figures --out`` writes for it)."""

    stem: str
    kind: str
    title: str
    about: str
    configurations: tuple[str, ...]
    subject: str | None
    quantity: str | None
    drive: str | None
    files: tuple[str, ...]


def figures() -> tuple[Figure, ...]:
    """The figures ``airspring figures`` draws, in its order: a frequency figure's data
    are the rows of :func:`sweep` of the thesis vehicle whose ``configuration`` is one
    of its ``configurations``, its ``quantity`` against ``frequency_hz``."""
    return tuple(
        Figure(**{**f, "configurations": tuple(f["configurations"]), "files": tuple(f["files"])})
        for f in _native.figures()
    )


def figure_curves(points: int = 100, integrator: str | None = None, *, progress: bool = False) -> tuple[pd.DataFrame, tuple[str, ...]]:
    """The curves of ``airspring figures --points --integrator`` as it computes them
    (the thesis vehicle's configurations swept, peaks refined): the rows of its
    ``transmissibility.csv`` (the columns of :func:`sweep`) and the findings of its
    summary. Runs in parallel with the GIL released; Ctrl-C interrupts it."""
    if isinstance(points, bool) or not isinstance(points, int):
        raise ArgumentTypeError(f"points: expected an int, not {type(points).__name__} ({points!r:.80})")
    integrator = _name(integrator, "integrator", INTEGRATORS)
    callback, b = _progress_callback(_flag(progress, "progress"), None, "run", "figures")
    try:
        out = _native.figure_curves(points, integrator, callback)
    finally:
        if b is not None:
            b.close()
    return _frame(out["curves"], SWEEP_COLUMNS), tuple(out["findings"])


def _params(params: Any, what: str = "params") -> Parameters:
    if params is None:
        return Parameters.thesis()
    if not isinstance(params, Parameters):
        raise ArgumentTypeError(f"{what}: expected airspring.Parameters, not {type(params).__name__} ({params!r:.80})")
    return params


def _name(value: Any, what: str, known: Sequence[str]) -> str | None:
    if value is None:
        return None
    if not isinstance(value, str):
        raise ArgumentTypeError(f"{what}: expected a name (one of {', '.join(known)}), not {type(value).__name__} ({value!r})")
    if value not in known:
        raise InputError(f"{what} = {value!r}: unknown (known: {', '.join(known)})")
    return value


def _progress_callback(progress: bool, total: int | None, unit: str, desc: str) -> tuple[Callable[[int], None] | None, Any]:
    if not progress:
        return None, None
    from tqdm.auto import tqdm

    bar = tqdm(total=total, unit=unit, desc=desc, leave=False)
    state = {"n": 0}

    def update(done: int) -> None:
        # The count first: a Ctrl-C raised inside the bar leaves it right.
        step, state["n"] = done - state["n"], done
        bar.update(step)

    return update, bar


@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class SimulationResult:
    """One run's report (a frozen dataclass), with the fields ``airspring simulate --json`` names
    (``terrain``, ``transmissibility``, ``transmissibility_maxmin``,
    ``transmissibility_body_road``, ``sprung_response_hz``,
    ``tire_response_hz``, ``sprung_amplitude_m``, ``tire_amplitude_m``,
    ``measurement_window``, ``air_mass_drift_rel``, ``stroke_exceeded``,
    ``stroke_exceeded_at_s``, ``steps``, ``rhs_evaluations``, ``events``,
    ``event_counts``, ``cycles``, ``steady_state``, ``subharmonic``, ``end_time_s``,
    ``source``, ``law``, ``integrator``, ``pressure_lag``, ``levelling``,
    ``air_added_kg``, ``air_vented_kg``, ``air_balance_relative``, ``parameters``), and, if
    recorded, the time history (on a road, which has no driving frequency, the
    transmissibility fields are ``None``): ``history`` (``{column: numpy array}``, the columns
    of ``simulate --out``, SI, pressures absolute; with levelling or a load step also
    ``LEVELLING_COLUMNS``) and ``to_pandas()``.
    """

    terrain: str
    transmissibility: float | None
    transmissibility_maxmin: float | None
    transmissibility_body_road: float | None
    sprung_response_hz: float | None
    tire_response_hz: float | None
    sprung_amplitude_m: float | None
    tire_amplitude_m: float | None
    measurement_window: str | None
    air_mass_drift_rel: float
    stroke_exceeded: bool
    stroke_exceeded_at_s: float | None
    steps: int
    rhs_evaluations: int
    events: int | None
    event_counts: dict[str, int] | None
    cycles: int
    steady_state: bool | None
    subharmonic: bool | None
    end_time_s: float
    source: str
    law: str
    integrator: str
    pressure_lag: bool
    levelling: bool
    air_added_kg: float | None
    air_vented_kg: float | None
    air_balance_relative: float | None
    parameters: Parameters
    history: dict[str, np.ndarray] | None

    #: The report's fields, in ``simulate --json``'s order (all but ``history``).
    FIELDS: ClassVar[tuple[str, ...]]

    @classmethod
    def _of(cls, fields: dict[str, Any], history: dict[str, np.ndarray] | None, parameters: Parameters) -> SimulationResult:
        return cls(**fields, source=parameters.source, parameters=parameters, history=history)

    def to_dict(self) -> dict[str, Any]:
        """The fields as ``simulate --json`` prints them (``parameters`` as
        ``{section: {key: value}}``; an optional key or section left unset is left
        out, as there)."""
        out = {k: getattr(self, k) for k in self.FIELDS}
        sections = {s: {k: v for k, v in keys.items() if v is not None} for s, keys in self.parameters.to_dict().items()}
        out["parameters"] = {s: keys for s, keys in sections.items() if keys}
        return out

    def to_pandas(self) -> pd.DataFrame:
        """The time history, a row per output time (``simulate(..., record=True)``)."""
        if self.history is None:
            raise InputError("this run was not recorded: simulate(..., record=True) keeps its time history")
        return pd.DataFrame(self.history)

    def __repr__(self) -> str:
        t = self.transmissibility
        head = f"T = {t:.6g}" if t is not None else f"{self.terrain} road"
        rows = "" if self.history is None else f", {len(self.history['t_s'])} samples"
        return f"<airspring.SimulationResult: {head}, law {self.law}, {self.integrator} integrator, {self.steps} steps{rows}>"


SimulationResult.FIELDS = tuple(f.name for f in dataclasses.fields(SimulationResult) if f.name != "history")


def simulate(
    params: Parameters | None = None,
    *,
    law: str | None = None,
    integrator: str | None = None,
    record: bool = True,
) -> SimulationResult:
    """One run of a parameter set (``None``: the thesis vehicle).

    ``law`` (``"passive"``, ``"position"``, ``"approach"``, …; see ``airspring.LAWS``)
    and ``integrator`` (``"thesis"``, ``"rk4"``, ``"adaptive"``) override the
    parameters' as ``simulate --law/--integrator`` do (choosing an integrator
    chooses its pressure lag). ``record=True`` keeps the time history at the
    output times (``run.output_interval_s``). The run releases the GIL.

    Raises ``airspring.InvalidParametersError`` (a ``ValueError``; ``.problems``
    names each key) for parameters that cannot run or be measured,
    ``airspring.SimulationError`` for a run that fails (non-finite, step collapse).
    """
    p = _params(params)
    law = _name(law, "law", LAWS)
    integrator = _name(integrator, "integrator", INTEGRATORS)
    record = _flag(record, "record")
    try:
        fields, columns, ran = _native.simulate(p._native, law, integrator, record)
    except InputError as e:
        raise with_source(e, p.source) from None
    history = None
    if columns is not None:
        history = {name: np.frombuffer(columns[name], dtype="<f8") for name in RUN_COLUMNS + LEVELLING_COLUMNS if name in columns}
    return SimulationResult._of(fields, history, Parameters._wrap(ran, p.source))


def frequency_grid(from_rad_s: float, to_rad_s: float, points: int, *, log: bool = False) -> np.ndarray:
    """The driving frequencies (rad/s) of ``airspring sweep --from --to --points
    [--log]``: both ends exact, evenly spaced in ω or in ln ω."""
    lo, hi = _number(from_rad_s, "from_rad_s", "rad/s"), _number(to_rad_s, "to_rad_s", "rad/s")
    points = _whole(points, "points")
    if points < 0:
        raise InputError(f"points = {points}: must be at least 1")
    return np.array(_native.frequency_grid(lo, hi, points, _flag(log, "log")))


def _omegas(omegas: Any, what: str = "omegas_rad_s", unit: str = "rad/s") -> list[float]:
    if isinstance(omegas, (str, bytes)) or not hasattr(omegas, "__len__") or (isinstance(omegas, np.ndarray) and omegas.ndim == 0):
        raise ArgumentTypeError(f"{what}: expected a sequence of numbers ({unit}), not {type(omegas).__name__} ({omegas!r:.80})")
    out = []
    for i, w in enumerate(omegas):
        x = _scalar(w, f"{what}[{i}]")
        if not _is_number(x):
            raise ArgumentTypeError(f"{what}[{i}] = {w!r}: expected a number ({unit}), not {type(w).__name__}")
        out.append(float(x))
    return out


def sweep(
    params: Parameters | None,
    omegas_rad_s: Sequence[float],
    configurations: Sequence[str] | None = None,
    *,
    open_diameter_m: float | None = None,
    progress: bool = False,
) -> pd.DataFrame:
    """Transmissibility against driving frequency, as ``airspring sweep --out`` writes it:
    one row per point, the columns of its CSV (``configuration``, ``omega_rad_s``,
    ``frequency_hz``, ``transmissibility``, ``transmissibility_maxmin``,
    ``sprung_response_hz``, ``tire_response_hz``, ``dominant_response_hz``,
    ``dominant_ratio``, ``stroke_exceeded``; NaN where the CSV has an empty cell).

    ``configurations`` (``"closed"``, ``"accumulated"``, ``"law1"``, ``"law2"``,
    ``"law2-cutoff"``, ``"mechanical"``, ``"law2-relative"``, ``"law2-accel"``;
    ``airspring.CONFIGURATIONS``) are the curves
    side by side; ``None`` sweeps the parameters as given. ``open_diameter_m`` is the
    orifice of the opening configurations (default: the parameters' if open, else
    0.5 in). Runs in parallel with the GIL released; Ctrl-C interrupts it.
    """
    p = _params(params)
    omegas = _omegas(omegas_rad_s)
    configurations = _configurations(configurations)
    if open_diameter_m is not None:
        open_diameter_m = _number(open_diameter_m, "open_diameter_m", "m")
    total = len(omegas) * (1 if configurations is None else len(configurations))
    bar = (_flag(progress, "progress"), total, "run", "sweep")
    columns = _call(p, bar, _native.sweep, omegas, configurations, open_diameter_m)
    return _frame(columns, SWEEP_COLUMNS)


def _configurations(configurations: Any) -> list[str] | None:
    if configurations is None:
        return None
    if isinstance(configurations, str):
        configurations = [configurations]
    return [_name(c, "configurations", CONFIGURATIONS) for c in configurations]  # type: ignore[misc]


def _call(p: Parameters, bar: tuple[bool, int | None, str, str], f: Callable[..., Any], *args: Any) -> Any:
    """A native long call with a progress bar (its callback the last argument); a
    ValueError names where the parameters came from."""
    callback, b = _progress_callback(*bar)
    try:
        return f(p._native, *args, callback)
    except InputError as e:
        raise with_source(e, p.source) from None
    finally:
        if b is not None:
            b.close()


def _frame(columns: dict[str, Any], names: Sequence[str]) -> pd.DataFrame:
    """A DataFrame of native columns (f64 bytearrays as numpy arrays), in ``names`` order."""
    return pd.DataFrame({n: (np.frombuffer(columns[n], dtype="<f8") if isinstance(columns[n], bytearray) else columns[n]) for n in names})




def _real(v: Any, what: str) -> float | None:
    return None if v is None else _number(v, what)


def ride(
    params: Parameters | None,
    configurations: Sequence[str] | None = None,
    *,
    speeds_m_s: Sequence[float] | None = None,
    distance_m: float | None = None,
    open_diameter_m: float | None = None,
    settle_s: float | None = None,
    integrator: str | None = None,
    progress: bool = False,
) -> pd.DataFrame:
    """Configurations driven over the road the parameters name (``terrain.kind``:
    ``iso8608``, ``profile``, ``bump``, ``step``, ``chirp`` or ``sine``), as
    ``airspring ride --out`` writes them: a row per speed and configuration, the
    columns of its CSV (ISO 2631-1 Wk-weighted comfort, travel, tire load; SI).

    ``configurations`` as for :func:`sweep` (not ``"mechanical"``); ``None`` rides the
    parameters as given. ``speeds_m_s``: several speeds over the same road;
    ``distance_m``: how far to drive (needed for a profile, bump or step);
    ``settle_s``: the time before the metrics (default: three body periods).
    Adaptive integrator unless ``integrator`` says otherwise. Runs in parallel with
    the GIL released; Ctrl-C stops it between speeds.
    """
    p = _params(params)
    configurations = _configurations(configurations)
    speeds = None if speeds_m_s is None else _omegas(speeds_m_s, "speeds_m_s", "m/s")
    integrator = _name(integrator, "integrator", INTEGRATORS)
    bar = (_flag(progress, "progress"), None if speeds is None else len(speeds), "speed", "ride")
    columns = _call(
        p,
        bar,
        _native.ride,
        configurations,
        speeds,
        _real(distance_m, "distance_m"),
        _real(open_diameter_m, "open_diameter_m"),
        _real(settle_s, "settle_s"),
        integrator,
    )
    return _frame(columns, RIDE_COLUMNS)


def stiffness(
    params: Parameters | None,
    frequencies_hz: Sequence[float],
    amplitude_m: float,
    *,
    static_height_m: float | None = None,
    law: str | None = None,
    open_diameter_m: float | None = None,
    progress: bool = False,
) -> pd.DataFrame:
    """The spring's dynamic stiffness on a displacement-driven rig, as ``airspring
    stiffness`` measures it: compressed by ``x = X sin(2πft)`` about its static height
    (default: the design height), no masses, the first harmonic of the air's force
    over the steady cycle. A row per frequency (Hz): the columns of ``stiffness
    --out`` (``frequency_hz``, ``amplitude_m``, ``stiffness_n_m`` |K|,
    ``loss_angle_deg``, ``energy_per_cycle_j``), then ``gas_work_per_cycle_j``,
    ``stored_energy_change_j``, ``mean_force_n``, ``cycles`` and ``steady``.

    The path opens and closes by ``law`` (default: the parameters'); a closed orifice
    is opened to 0.5 in unless ``open_diameter_m`` is given; the rig always runs
    adaptive. In parallel over the frequencies; Ctrl-C stops it between them.
    """
    p = _params(params)
    freqs = _omegas(frequencies_hz, "frequencies_hz", "Hz")
    law = _name(law, "law", LAWS)
    bar = (_flag(progress, "progress"), len(freqs), "frequency", "stiffness")
    columns = _call(
        p,
        bar,
        _native.stiffness,
        freqs,
        _real(amplitude_m, "amplitude_m"),
        _real(static_height_m, "static_height_m"),
        law,
        _real(open_diameter_m, "open_diameter_m"),
    )
    return _frame(columns, STIFFNESS_COLUMNS + _STIFFNESS_EXTRA)


@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class FitResult:
    """A finished fit (a frozen dataclass): ``parameters`` (fit names) with their config ``keys`` and SI
    ``units``; ``fitted``, ``start``, ``std_error`` (None where the data do not
    determine it), ``bounds`` (SI), ``correlation`` (matrix or None),
    ``start_residual_rms`` and ``residual_rms`` (RMS of the relative residuals),
    ``iterations``, ``evaluations``, ``termination``, ``at_bound``,
    ``fitted_parameters`` (the base set with the fitted values: a ``Parameters``),
    and the residuals (``residuals``, a DataFrame: row, quantity, measured,
    simulated, relative)."""

    parameters: list[str]
    keys: list[str]
    units: list[str]
    fitted: list[float]
    start: list[float]
    std_error: list[float | None]
    bounds: list[tuple[float, float]]
    correlation: list[list[float]] | None
    start_residual_rms: float
    residual_rms: float
    iterations: int
    evaluations: int
    termination: str
    at_bound: list[bool]
    fitted_parameters: Parameters
    residuals: pd.DataFrame

    @classmethod
    def _of(cls, fields: dict[str, Any], source: str) -> FitResult:
        fields = dict(fields)
        fields["fitted_parameters"] = Parameters._wrap(fields["fitted_parameters"], f"fit of {source}")
        fields["residuals"] = pd.DataFrame(fields["residuals"], columns=["row", "quantity", "measured", "simulated", "relative"])
        return cls(**fields)

    def values(self) -> dict[str, float]:
        """``{fit name: fitted value (SI)}``."""
        return dict(zip(self.parameters, self.fitted))

    def __repr__(self) -> str:
        vals = ", ".join(f"{n} = {v:.6g} {u}" for n, v, u in zip(self.parameters, self.fitted, self.units))
        return f"<airspring.FitResult: {vals}; residual rms {self.residual_rms:.3g} (from {self.start_residual_rms:.3g})>"


def fit(
    params: Parameters | None,
    data: str | os.PathLike[str] | pd.DataFrame,
    parameters: Sequence[str],
    *,
    bounds: dict[str, tuple[float, float]] | None = None,
    max_iterations: int | None = None,
    restarts: int | None = None,
    global_samples: int | None = None,
    progress: bool = False,
) -> FitResult:
    """Fits parameters to measured transmissibilities and impulse results, as
    ``airspring fit`` does (Nelder–Mead within bounds, standard errors from the
    Jacobian).

    ``data``: a fit-data CSV path, or a DataFrame with its columns (``law``,
    ``orifice_in``, ``omega_rad_s``, ``transmissibility``; see ``io/fit_data.rs``).
    ``parameters``: fit names from ``airspring.FIT_PARAMETERS`` (``"cs"``,
    ``"accumulator_volume"``, ``"dead_band"``, …); ``bounds``: ``{name: (lo, hi)}`` in
    SI. ``global_samples``: Latin-hypercube points in the bounds tried beside the
    start before the local search (``airspring fit --global-samples``; 0, the
    default, starts from ``params`` alone). Runs with the GIL released; Ctrl-C
    interrupts it.
    """
    p = _params(params)
    if isinstance(data, pd.DataFrame):
        text = data.to_csv(index=False)
    else:
        text = _read_text(data, "fit data")
    if isinstance(parameters, str):
        parameters = [parameters]
    names = [_name(n, "parameters", FIT_PARAMETERS) for n in parameters]
    b = []
    for name, pair in (bounds or {}).items():
        _name(name, "bounds", FIT_PARAMETERS)
        if not (isinstance(pair, (tuple, list)) and len(pair) == 2):
            raise ArgumentTypeError(f"bounds[{name!r}]: expected (lo, hi), not {pair!r}")
        lo, hi = (_number(v, f"bounds[{name!r}]") for v in pair)
        b.append((name, lo, hi))
    max_iterations = None if max_iterations is None else _whole(max_iterations, "max_iterations")
    restarts = None if restarts is None else _whole(restarts, "restarts")
    global_samples = None if global_samples is None else _whole(global_samples, "global_samples")
    for what, v in (("max_iterations", max_iterations), ("restarts", restarts), ("global_samples", global_samples)):
        if v is not None and v < 0:
            raise InputError(f"{what} = {v}: must be ≥ 0")
    bar = (_flag(progress, "progress"), None, "evaluation", "fit")
    result = _call(p, bar, _native.fit_data, text, names, b, max_iterations, restarts, global_samples)
    return FitResult._of(result, p.source)



def _samples_frame(d: dict[str, Any]) -> pd.DataFrame:
    return _frame(d, list(d))


@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class OptimizeResult:
    """A finished design study (a frozen dataclass; ``airspring optimize --json``'s fields): ``best``
    (``{variable: value}`` in the variable's unit), ``objective`` (its value there),
    ``metric``, ``metrics`` (mean, max and Wk-weighted transmissibility there),
    ``feasible``, ``flat_range`` (``{variable: (lo, hi)}`` within 0.1 % of the best),
    ``evaluations`` (designs), ``runs`` (simulations), ``variables``, ``units``,
    ``best_parameters`` (a ``Parameters``) and ``samples`` (every design evaluated, a
    DataFrame); and whether the best can be built: ``robust_best`` (``{"at",
    "objective", "worst_objective"}``), ``worst_objective`` (the best's worst case
    within ``robust_radius``), ``discontinuities`` (``[{"variable", "at", "jump"}]``),
    ``flat_range_resolved``, ``ambiguous_frequencies`` and ``ambiguous_omegas_rad_s``
    (at the best) and ``ambiguous_near_best`` (``{"frequencies", "omegas_rad_s"}``
    within the radius)."""

    best: dict[str, float]
    objective: float
    metric: str
    metrics: dict[str, float]
    feasible: bool
    flat_range: dict[str, tuple[float, float]]
    evaluations: int
    runs: int
    variables: list[str]
    units: list[str]
    best_parameters: Parameters
    samples: pd.DataFrame
    robust_best: dict[str, Any]
    worst_objective: float
    robust_radius: float
    discontinuities: list[dict[str, Any]]
    flat_range_resolved: dict[str, bool]
    ambiguous_frequencies: int
    ambiguous_omegas_rad_s: list[float]
    ambiguous_near_best: dict[str, Any]

    @classmethod
    def _of(cls, fields: dict[str, Any], source: str) -> OptimizeResult:
        fields = dict(fields)
        fields["best_parameters"] = Parameters._wrap(fields["best_parameters"], f"optimum of {source}")
        fields["samples"] = _samples_frame(fields["samples"])
        return cls(**fields)

    def __repr__(self) -> str:
        best = ", ".join(f"{k} = {v:.6g} {u}" for (k, v), u in zip(self.best.items(), self.units))
        return f"<airspring.OptimizeResult: {best}; {self.metric} {self.objective:.6g} ({self.evaluations} designs)>"


@dataclasses.dataclass(frozen=True, eq=False, repr=False)
class ParetoResult:
    """A finished two-metric study (a frozen dataclass): ``metrics`` (the pair, both minimised),
    ``front`` (the non-dominated feasible designs, rows of ``samples``, by the first
    metric), ``samples``, ``evaluations``, ``runs``, ``variables``, ``units``."""

    metrics: tuple[str, str]
    front: list[int]
    samples: pd.DataFrame
    evaluations: int
    runs: int
    variables: list[str]
    units: list[str]

    @classmethod
    def _of(cls, fields: dict[str, Any]) -> ParetoResult:
        fields = dict(fields)
        fields["samples"] = _samples_frame(fields["samples"])
        return cls(**fields)

    def front_frame(self) -> pd.DataFrame:
        """The front's designs, in its order."""
        return self.samples.iloc[self.front]

    def __repr__(self) -> str:
        return f"<airspring.ParetoResult: {len(self.front)} designs on the {self.metrics[0]}/{self.metrics[1]} front of {self.evaluations}>"


def optimize(
    params: Parameters | None,
    vary: dict[str, tuple[float, float]],
    objective: str | None = "mean-transmissibility",
    *,
    pareto: tuple[str, str] | None = None,
    omegas_rad_s: Sequence[float] | None = None,
    constraints: Sequence[str] = (),
    samples: int | None = None,
    integrator: str | None = None,
    robust_radius: float | None = None,
    progress: bool = False,
) -> OptimizeResult | ParetoResult:
    """A design study, as ``airspring optimize`` runs it: the parameters in ``vary``
    (``{name: (lo, hi)}``: a numeric key without its section, such as
    ``"cutoff_rad_s"`` or ``"accumulator_volume_m3"``, or ``"orifice_in"``; bounds in
    the name's unit, checked against the valid range) chosen to minimise
    ``objective`` (``airspring.OBJECTIVES``: ``"mean-transmissibility"``,
    ``"max-transmissibility"``, ``"wk-transmissibility"``) over the band
    ``omegas_rad_s`` (default: 2–50 rad/s, 100 log-spaced points), subject to
    ``constraints`` (``"max-transmissibility<=2"``). ``pareto=(m1, m2)`` returns the
    non-dominated designs instead. A global stage (grid or Latin hypercube of
    ``samples`` points) in parallel, then golden section or Nelder–Mead. Adaptive
    integrator unless ``integrator`` says otherwise. Ctrl-C stops the search at
    its next design. ``robust_radius`` (default 0.02): the neighbourhood, a fraction
    of each range, that ``robust_best`` is judged over.
    """
    p = _params(params)
    if not isinstance(vary, dict) or not vary:
        raise ArgumentTypeError(f"vary: expected a non-empty dict {{name: (lo, hi)}}, not {vary!r:.80}")
    variables = []
    for name, pair in vary.items():
        if not isinstance(name, str):
            raise ArgumentTypeError(f"vary: {name!r} is not a parameter name")
        if not (isinstance(pair, (tuple, list)) and len(pair) == 2):
            raise ArgumentTypeError(f"vary[{name!r}]: expected (lo, hi), not {pair!r}")
        lo, hi = (_real(v, f"vary[{name!r}]") for v in pair)
        variables.append((name, lo, hi))
    if pareto is not None:
        if not (isinstance(pareto, (tuple, list)) and len(pareto) == 2 and all(isinstance(m, str) for m in pareto)):
            raise ArgumentTypeError(f"pareto: expected two metric names, not {pareto!r}")
        objective = None
        pareto = (pareto[0], pareto[1])
    elif objective is not None and not isinstance(objective, str):
        raise ArgumentTypeError(f"objective: expected a metric name ({', '.join(OBJECTIVES)}), not {objective!r}")
    if isinstance(constraints, str):
        constraints = [constraints]
    constraints = list(constraints)
    for c in constraints:
        if not isinstance(c, str):
            raise ArgumentTypeError(f"constraints: {c!r} is not 'METRIC<=VALUE'")
    omegas = None if omegas_rad_s is None else _omegas(omegas_rad_s)
    samples = None if samples is None else _whole(samples, "samples")
    if samples is not None and samples < 2:
        raise InputError(f"samples = {samples}: the global stage needs at least 2 points")
    integrator = _name(integrator, "integrator", INTEGRATORS)
    bar = (_flag(progress, "progress"), None, "design", "optimize")
    robust_radius = _real(robust_radius, "robust_radius")
    fields = _call(p, bar, _native.optimize, variables, objective, pareto, omegas, constraints, samples, integrator, robust_radius)
    if pareto is not None:
        return ParetoResult._of(fields)
    return OptimizeResult._of(fields, p.source)
