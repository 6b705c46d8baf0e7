"""Type stub of airspring._native, the Rust extension (crates/airspring-py/src/lib.rs)."""

from typing import Any, Callable

class SimulationError(RuntimeError):
    """A run that could not go on: the message names the time and the quantity."""

class NativeParameters:
    @staticmethod
    def thesis() -> NativeParameters: ...
    @staticmethod
    def from_toml(text: str) -> NativeParameters: ...
    @staticmethod
    def from_thesis_input(text: str) -> NativeParameters: ...
    @staticmethod
    def looks_like_thesis_input(text: str) -> bool: ...
    @staticmethod
    def keys() -> list[str]: ...
    @staticmethod
    def sections() -> list[tuple[str, list[str]]]: ...
    @staticmethod
    def key_docs() -> list[tuple[str, str]]: ...
    @staticmethod
    def from_state(state: str) -> NativeParameters: ...
    def get(self, key: str) -> float | bool | str | None: ...
    def set(self, items: list[tuple[str, float | bool | str | None]]) -> None: ...
    def to_toml(self) -> str: ...
    def state(self) -> str: ...
    def copy(self) -> NativeParameters: ...
    def measurement_warnings(self) -> list[str]: ...

def names() -> dict[str, Any]: ...
def simulate(
    params: NativeParameters, law: str | None = None, integrator: str | None = None, record: bool = True
) -> tuple[dict[str, Any], dict[str, bytearray] | None, NativeParameters]: ...
def sweep(
    params: NativeParameters,
    omegas_rad_s: list[float],
    configurations: list[str] | None = None,
    open_diameter_m: float | None = None,
    progress: Callable[[int], None] | None = None,
) -> dict[str, Any]: ...
def evaluate_cases(
    params: NativeParameters,
    keys: list[str],
    columns: list[list[Any]],
    metrics: list[str],
    threads: int | None = None,
    progress: Callable[[int], None] | None = None,
) -> tuple[bytearray, list[str | None]]: ...
def fit_data(
    params: NativeParameters,
    data: str,
    parameters: list[str],
    bounds: list[tuple[str, float, float]] | None = None,
    max_iterations: int | None = None,
    restarts: int | None = None,
    progress: Callable[[int], None] | None = None,
) -> dict[str, Any]: ...
def bench_simulate(params: NativeParameters, n: int, record: bool = False) -> float: ...
def ride(
    params: NativeParameters,
    configurations: list[str] | None = None,
    speeds_m_s: list[float] | None = None,
    distance_m: float | None = None,
    open_diameter_m: float | None = None,
    settle_s: float | None = None,
    integrator: str | None = None,
    progress: Callable[[int], None] | None = None,
) -> dict[str, Any]: ...
def optimize(
    params: NativeParameters,
    variables: list[tuple[str, float, float]],
    objective: str | None = None,
    pareto: tuple[str, str] | None = None,
    omegas_rad_s: list[float] | None = None,
    constraints: list[str] | None = None,
    samples: int | None = None,
    integrator: str | None = None,
    robust_radius: float | None = None,
    progress: Callable[[int], None] | None = None,
) -> dict[str, Any]: ...
def frequency_grid(from_rad_s: float, to_rad_s: float, points: int, log: bool = False) -> list[float]: ...
def stiffness(
    params: NativeParameters,
    frequencies_hz: list[float],
    amplitude_m: float,
    static_height_m: float | None = None,
    law: str | None = None,
    open_diameter_m: float | None = None,
    progress: Callable[[int], None] | None = None,
) -> dict[str, Any]: ...
