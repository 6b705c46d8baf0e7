"""Parameter studies: case tables, and every case run locally or on a Dask cluster.

A case table is a DataFrame whose columns are dotted parameter keys
(``"orifice.open_diameter_m"``, ``"control.law"``) and whose rows are cases;
:func:`grid`, :func:`latin_hypercube` and :func:`monte_carlo` build them.
:func:`run` runs each case once (the base parameters with the row's keys set)
and returns the table with a column per metric (named as
``airspring simulate --json`` names them: ``transmissibility``, ``steps``, …;
``airspring.METRICS``) and an ``error`` column: ``None``, or why that case could
not run (an invalid value, a run that failed), so one bad case loses nothing
else.

Where it runs:

- ``scheduler=None``: here, in parallel on every core (rayon), in chunks of
  ``chunk_size`` cases, one Rust call each, with a tqdm bar;
- ``scheduler="threads"``: Dask's threaded scheduler on this machine (a
  ``dask.bag`` of chunks);
- ``scheduler=client`` (a ``dask.distributed.Client``): the chunks are mapped on
  the cluster with ``client.map`` (one Rust call per chunk, never per case) and
  gathered in order, with Dask's progress bar. Start a local cluster with
  ``Client(LocalCluster(n_workers=2))``, or connect to one with
  ``Client("tcp://scheduler:8786")``; the ``airspring`` package must be installed
  on every worker (``pip install ./crates/airspring-py`` in the workers'
  environment).

Every case is independent of the others and of where it runs, so the numbers are
identical, bit for bit, for every scheduler and chunk size.
"""

from __future__ import annotations

import itertools
import math
import numbers
import os
from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd

from . import _native
from ._errors import ArgumentTypeError, InputError
from ._parameters import Parameters, UnknownParameterError, _check_key, _is_number, _key_value, _scalar, _whole
from ._run import _NAMES, METRICS, _flag, _params

__all__ = ["grid", "latin_hypercube", "monte_carlo", "run", "METRICS"]

_METRIC_KINDS: dict[str, str] = dict(_NAMES["metric_kinds"])

#: Cases per Rust call when running here (progress and Ctrl-C between calls, and
#: within each call between runs).
LOCAL_CHUNK = 512
#: The most cases one cluster task takes.
MAX_CHUNK = 2000


def _key(name: Any) -> str:
    try:
        return _check_key(name)
    except UnknownParameterError as e:
        raise UnknownParameterError(f"case table: {e}") from None


def _count(n: Any, what: str) -> int:
    n = _whole(n, what)
    if n < 1:
        raise InputError(f"{what} = {n}: must be at least 1")
    if n > 100_000_000:
        raise InputError(f"{what} = {n}: at most 100 000 000 cases")
    return n


def _seed(seed: Any) -> int:
    s = _scalar(seed, "seed")
    if isinstance(s, bool) or not isinstance(s, numbers.Integral) or s < 0:
        raise ArgumentTypeError(f"seed: expected a whole number ≥ 0, not {seed!r}")
    return int(s)


def _number(v: Any, what: str) -> float:
    x = _scalar(v, what)
    if not _is_number(x):
        raise ArgumentTypeError(f"{what}: expected a number, not {type(v).__name__} ({v!r})")
    x = float(x)
    if not math.isfinite(x):
        raise InputError(f"{what} = {x}: must be a finite number")
    return x


def _mapping(spec: Any, what: str) -> Mapping[str, Any]:
    if not isinstance(spec, Mapping) or not spec:
        raise ArgumentTypeError(f"{what}: expected a non-empty dict {{'section.key': …}}, not {spec!r:.80}")
    return spec


def grid(axes: Mapping[str, Sequence[Any]]) -> pd.DataFrame:
    """Every combination of the values of each key (full factorial), the first key
    varying slowest: ``grid({"orifice.open_diameter_m": [0.006, 0.0127],
    "control.law": ["position", "approach"]})`` has 4 rows."""
    axes = _mapping(axes, "grid")
    names, values = [], []
    total = 1
    for k, v in axes.items():
        names.append(_key(k))
        if isinstance(v, (str, bytes)) or not hasattr(v, "__iter__") or (isinstance(v, np.ndarray) and v.ndim == 0):
            raise ArgumentTypeError(f"grid[{k!r}]: expected a sequence of values, not {type(v).__name__} ({v!r:.80})")
        v = list(v.tolist() if isinstance(v, np.ndarray) else v)
        if not v:
            raise InputError(f"grid[{k!r}]: no values")
        values.append(v)
        total *= len(v)
    _count(total, "grid size")
    return pd.DataFrame(list(itertools.product(*values)), columns=names)


def latin_hypercube(bounds: Mapping[str, tuple[float, float]], n: int, seed: int = 0) -> pd.DataFrame:
    """``n`` cases in the box ``{key: (lo, hi)}``, a Latin hypercube: each key's range
    cut into ``n`` equal strata, one case in each, the strata paired at random
    (numpy's PCG64 with ``seed``, so the same arguments give the same table)."""
    bounds = _mapping(bounds, "latin_hypercube")
    n = _count(n, "n")
    rng = np.random.default_rng(_seed(seed))
    cols = {}
    for k, pair in bounds.items():
        key = _key(k)
        if not (isinstance(pair, (tuple, list)) and len(pair) == 2):
            raise ArgumentTypeError(f"latin_hypercube[{k!r}]: expected (lo, hi), not {pair!r}")
        lo, hi = _number(pair[0], f"latin_hypercube[{k!r}] lo"), _number(pair[1], f"latin_hypercube[{k!r}] hi")
        if not lo < hi:
            raise InputError(f"latin_hypercube[{k!r}] = ({lo}, {hi}): lo must be below hi")
        u = (rng.permutation(n) + rng.random(n)) / n
        cols[key] = lo + (hi - lo) * u
    return pd.DataFrame(cols)


def monte_carlo(distributions: Mapping[str, Any], n: int, seed: int = 0) -> pd.DataFrame:
    """``n`` random cases, each key drawn independently (numpy's PCG64 with ``seed``):

    - ``(lo, hi)`` or ``("uniform", lo, hi)``: uniform;
    - ``("normal", mean, sd)``; ``("lognormal", median, sigma)`` (``ln x`` normal);
    - a list of values (``["position", "approach"]``): one of them, equally likely;
    - any object with ``rvs(size=, random_state=)`` (a frozen ``scipy.stats``
      distribution).
    """
    distributions = _mapping(distributions, "monte_carlo")
    n = _count(n, "n")
    rng = np.random.default_rng(_seed(seed))
    cols: dict[str, Any] = {}
    for k, spec in distributions.items():
        key = _key(k)
        what = f"monte_carlo[{k!r}]"
        if hasattr(spec, "rvs"):
            cols[key] = np.asarray(spec.rvs(size=n, random_state=rng), dtype=float)
        elif isinstance(spec, list):
            if not spec:
                raise InputError(f"{what}: no values to choose from")
            idx = rng.integers(0, len(spec), size=n)
            cols[key] = [spec[i] for i in idx]
        elif isinstance(spec, tuple) and len(spec) == 2:
            lo, hi = _number(spec[0], f"{what} lo"), _number(spec[1], f"{what} hi")
            if not lo < hi:
                raise InputError(f"{what} = ({lo}, {hi}): lo must be below hi")
            cols[key] = rng.uniform(lo, hi, size=n)
        elif isinstance(spec, tuple) and len(spec) == 3 and isinstance(spec[0], str):
            kind, a, b = spec[0], _number(spec[1], f"{what}[1]"), _number(spec[2], f"{what}[2]")
            if kind == "uniform":
                if not a < b:
                    raise InputError(f"{what} = {spec}: lo must be below hi")
                cols[key] = rng.uniform(a, b, size=n)
            elif kind == "normal":
                if b < 0:
                    raise InputError(f"{what} = {spec}: the standard deviation must be ≥ 0")
                cols[key] = rng.normal(a, b, size=n)
            elif kind == "lognormal":
                if a <= 0 or b < 0:
                    raise InputError(f"{what} = {spec}: the median must be > 0 and sigma ≥ 0")
                cols[key] = a * np.exp(rng.normal(0.0, b, size=n))
            else:
                raise InputError(f"{what}: unknown distribution {kind!r} (uniform, normal, lognormal)")
        else:
            raise ArgumentTypeError(
                f"{what}: expected (lo, hi), ('uniform'|'normal'|'lognormal', a, b), a list of values or a distribution with .rvs, not {spec!r:.80}"
            )
    return pd.DataFrame(cols)


# ------------------------------------------------------------------ running


def _metrics(metrics: Any) -> list[str]:
    if isinstance(metrics, str):
        metrics = [metrics]
    if not isinstance(metrics, (list, tuple)) or not metrics:
        raise ArgumentTypeError(f"metrics: expected a list of metric names ({', '.join(METRICS)}), not {metrics!r:.80}")
    out = []
    for m in metrics:
        if not isinstance(m, str):
            raise ArgumentTypeError(f"metrics: {m!r} is not a name (known: {', '.join(METRICS)})")
        if m not in METRICS:
            raise InputError(f"metrics: unknown metric {m!r} (known: {', '.join(METRICS)})")
        if m in out:
            raise InputError(f"metrics: {m!r} is given twice")
        out.append(m)
    return out


def _columns(cases: pd.DataFrame, base: Parameters) -> tuple[list[str], list[list[Any]]]:
    """The case table's keys and values, each column checked for the kind its key
    takes (numbers for a number, names for a name, True/False for a flag)."""
    keys, columns = [], []
    reserved = set(METRICS) | {"error"}
    for col in cases.columns:
        if col in reserved:
            raise InputError(f"case table: column {col!r} is a result column (drop the results before running again)")
        key = _key(col)
        if key in keys:
            raise InputError(f"case table: column {key!r} is given twice")
        values = cases[col].tolist()
        for i, v in enumerate(values):
            # numpy values in an object column: as the Python values they hold.
            if not (isinstance(v, (bool, int, float, str)) or v is None):
                values[i] = _key_value(f"case table: column {key!r}, row {cases.index[i]!r}", v)
        current = base[key]
        for i, v in enumerate(values):
            if isinstance(current, bool) or current is None:
                ok = v is None or isinstance(v, bool)
                expected = "True or False"
            elif isinstance(current, float):
                ok = _is_number(v)
                expected = "a number"
            else:
                ok = isinstance(v, str)
                expected = "a name"
            if not ok:
                raise ArgumentTypeError(
                    f"case table: column {key!r}, row {cases.index[i]!r}: {v!r} is not {expected} (the key takes {expected})"
                )
        values = [float(v) if _is_number(v) else v for v in values]
        keys.append(key)
        columns.append(values)
    return keys, columns


def _evaluate_chunk(payload: tuple[str, list[str], list[list[Any]], list[str], int | None]) -> tuple[bytearray, list[str | None]]:
    """One Rust call: a chunk of cases (what a Dask task runs; importable on workers)."""
    state, keys, columns, metrics, threads = payload
    base = _native.NativeParameters.from_state(state)
    return _native.evaluate_cases(base, keys, columns, metrics, threads)


def _chunks(n: int, size: int) -> list[tuple[int, int]]:
    return [(i, min(i + size, n)) for i in range(0, n, size)]


def _is_client(scheduler: Any) -> bool:
    try:
        from distributed import Client
    except ImportError:  # pragma: no cover - dask is an optional dependency
        return False
    return isinstance(scheduler, Client)


def run(
    cases: pd.DataFrame | Mapping[str, Sequence[Any]],
    metrics: Sequence[str] = ("transmissibility",),
    *,
    base: Parameters | None = None,
    scheduler: Any = None,
    chunk_size: int | None = None,
    progress: bool = True,
) -> pd.DataFrame:
    """Runs every case and returns the case table with a column per metric and an
    ``error`` column (``None`` where the case ran).

    ``cases``: a DataFrame (or dict of columns) whose columns are dotted keys.
    ``metrics``: names from ``airspring.METRICS`` (real numbers as float, NaN where
    the report has none; counts as ``Int64``; flags as ``boolean``; ``<NA>`` on a
    failed case). ``base``: the parameters every case starts from (default: a TOML
    config without keys, ``Parameters.from_toml("")`` — the thesis vehicle on the
    adaptive integrator, about 1 ms a run). ``scheduler``: ``None`` (here, rayon),
    ``"threads"`` (Dask's threaded scheduler) or a ``dask.distributed.Client``.
    ``chunk_size``: cases per Rust call (default: 512 here; on Dask about four
    chunks per worker thread). ``progress``: a tqdm bar here, Dask's progress bar on
    a cluster.

    Raises before running anything for what no case could run with: an unknown key
    or metric, a column of the wrong kind, a scheduler that is not one of the three.
    """
    if isinstance(cases, Mapping) and not isinstance(cases, pd.DataFrame):
        cases = pd.DataFrame(dict(cases))
    if not isinstance(cases, pd.DataFrame):
        raise ArgumentTypeError(f"cases: expected a DataFrame of cases (columns: dotted keys), not {type(cases).__name__}")
    if len(cases.columns) == 0:
        raise InputError("cases: the table has no columns (each column is a parameter key)")
    metric_names = _metrics(metrics)
    base_p = Parameters.from_toml("") if base is None else _params(base, "base")
    progress = _flag(progress, "progress")
    if scheduler is not None and not (scheduler == "threads" if isinstance(scheduler, str) else _is_client(scheduler)):
        if isinstance(scheduler, str):
            raise InputError(f"scheduler = {scheduler!r}: expected None, 'threads' or a dask.distributed.Client")
        raise ArgumentTypeError(
            f"scheduler = {scheduler!r:.80} ({type(scheduler).__name__}): expected None, 'threads' or a dask.distributed.Client"
        )
    if chunk_size is not None:
        chunk_size = _count(chunk_size, "chunk_size")
    keys, columns = _columns(cases, base_p)
    n = len(cases)
    state = base_p._native.state()
    if n == 0:
        raw = np.empty((0, len(metric_names)))
        errors: list[str | None] = []
    elif scheduler is None:
        raw, errors = _run_here(base_p, keys, columns, metric_names, n, chunk_size or LOCAL_CHUNK, progress)
    else:
        raw, errors = _run_dask(state, keys, columns, metric_names, n, chunk_size, scheduler, progress)
    return _table(cases, metric_names, raw, errors)


def _run_here(
    base: Parameters, keys: list[str], columns: list[list[Any]], metrics: list[str], n: int, size: int, progress: bool
) -> tuple[np.ndarray, list[str | None]]:
    from tqdm.auto import tqdm

    parts, errors = [], []
    with tqdm(total=n, unit="case", desc="study", disable=not progress, leave=False) as bar:
        for a, b in _chunks(n, size):
            state = {"n": 0}

            def update(done: int, state: dict[str, int] = state) -> None:
                # The count first: a Ctrl-C raised inside the bar leaves it right.
                step, state["n"] = done - state["n"], done
                bar.update(step)

            values, errs = _native.evaluate_cases(base._native, keys, [c[a:b] for c in columns], metrics, None, update)
            update(b - a)
            parts.append(np.frombuffer(values, dtype="<f8").reshape(b - a, len(metrics)))
            errors.extend(errs)
    return np.concatenate(parts), errors


def _run_dask(
    state: str,
    keys: list[str],
    columns: list[list[Any]],
    metrics: list[str],
    n: int,
    size: int | None,
    scheduler: Any,
    progress: bool,
) -> tuple[np.ndarray, list[str | None]]:
    if scheduler == "threads":
        import dask.bag as db

        workers = os.cpu_count() or 1
    else:
        workers = max(1, sum(scheduler.nthreads().values()))
    if size is None:
        size = min(MAX_CHUNK, max(1, math.ceil(n / (4 * workers))))
    # One Rust call per chunk, single-threaded: Dask runs the chunks side by side.
    payloads = [(state, keys, [c[a:b] for c in columns], metrics, 1) for a, b in _chunks(n, size)]
    if scheduler == "threads":
        bag = db.from_sequence(payloads, npartitions=len(payloads)).map(_evaluate_chunk)
        if progress:
            from dask.diagnostics import ProgressBar

            with ProgressBar():
                results = bag.compute(scheduler="threads")
        else:
            results = bag.compute(scheduler="threads")
    else:
        futures = scheduler.map(_evaluate_chunk, payloads, pure=False)
        if progress:
            from distributed import progress as dask_progress

            dask_progress(futures)
        results = scheduler.gather(futures)
    parts, errors = [], []
    for values, errs in results:
        parts.append(np.frombuffer(values, dtype="<f8").reshape(len(errs), len(metrics)))
        errors.extend(errs)
    return np.concatenate(parts), errors


def _table(cases: pd.DataFrame, metrics: list[str], raw: np.ndarray, errors: list[str | None]) -> pd.DataFrame:
    out = cases.copy()
    failed = np.array([e is not None for e in errors], dtype=bool)
    for j, m in enumerate(metrics):
        col = raw[:, j]
        kind = _METRIC_KINDS[m]
        if kind == "real":
            out[m] = col
        elif kind == "count":
            s = pd.array(np.where(np.isnan(col), 0, col).astype(np.int64), dtype="Int64")
            s[np.isnan(col)] = pd.NA
            out[m] = s
        else:
            s = pd.array(col == 1.0, dtype="boolean")
            s[np.isnan(col)] = pd.NA
            out[m] = s
    out["error"] = pd.Series(errors, index=cases.index, dtype=object)
    out.attrs["failed"] = int(failed.sum())
    return out


def metric_kind(metric: str) -> str:
    """``"real"``, ``"count"`` or ``"flag"``."""
    return _METRIC_KINDS[_metrics([metric])[0]]

