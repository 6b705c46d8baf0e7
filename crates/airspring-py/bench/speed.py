"""Speed of the Python layer (a benchmark, run by hand; not a test).

    python crates/airspring-py/bench/speed.py [--cases 10000] [--no-cluster]

1. Per-run overhead of ``airspring.simulate`` over the same run timed inside Rust
   (medians over many runs; the adaptive law-2 run of the README's bench table),
   without and with the time history (recorded into columns in both).
2. A study of ``--cases`` adaptive sine runs here (rayon on every core).
3. The same study on ``LocalCluster(n_workers=2, threads_per_worker=1)``, and its
   ratio to 2 (the cluster's start is timed apart).
Each figure is printed with what it is; README "Python" quotes them.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import airspring
from airspring import _native, study


def median_time(f, n: int) -> float:
    times = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=10_000)
    ap.add_argument("--runs", type=int, default=400)
    ap.add_argument("--no-cluster", action="store_true")
    a = ap.parse_args()
    print(f"cores: {os.cpu_count()}")

    law2 = airspring.Parameters.from_toml('[control]\nlaw = "approach"\n[orifice]\nopen_diameter_m = 0.0127\n[terrain]\nomega_rad_s = 6.0\n')
    thesis = airspring.Parameters.thesis()
    for name, p in [("adaptive law 2, 6 rad/s, to steady state", law2), ("thesis mode, closed, 12 s", thesis)]:
        n = a.runs if p is law2 else max(20, a.runs // 10)
        rust = min(_native.bench_simulate(p._native, n) for _ in range(3))
        rust_rec = min(_native.bench_simulate(p._native, n, True) for _ in range(3))
        py = min(median_time(lambda: airspring.simulate(p, record=False), n) for _ in range(3))
        rec = min(median_time(lambda: airspring.simulate(p, record=True), n) for _ in range(3))
        print(f"{name}: Rust {rust * 1e3:.3f} ms a run; simulate(record=False) {py * 1e3:.3f} ms "
              f"(overhead {100 * (py - rust) / rust:+.1f} %); recording in Rust {rust_rec * 1e3:.3f} ms, "
              f"simulate(record=True) {rec * 1e3:.3f} ms (overhead {100 * (rec - rust_rec) / rust_rec:+.1f} %)")

    cases = study.latin_hypercube(
        {"orifice.open_diameter_m": (0.004, 0.02), "air_spring.accumulator_volume_m3": (0.0008, 0.004), "terrain.omega_rad_s": (3.0, 20.0)},
        a.cases,
        seed=1,
    )
    cases["control.law"] = "approach"
    t = time.perf_counter()
    here = study.run(cases, ["transmissibility"], progress=False)
    local = time.perf_counter() - t
    print(f"study of {a.cases} adaptive sine cases (law 2, LHS over orifice, accumulator, ω) here: {local:.2f} s "
          f"({1e3 * local / a.cases:.3f} ms a case; {int(here['error'].notna().sum())} failed)")
    if a.no_cluster:
        return
    from distributed import Client, LocalCluster

    t = time.perf_counter()
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, Client(cluster) as client:
        start = time.perf_counter() - t
        study.run(cases.iloc[:200], ["transmissibility"], scheduler=client, progress=False)  # workers import airspring
        t = time.perf_counter()
        there = study.run(cases, ["transmissibility"], scheduler=client, progress=False)
        remote = time.perf_counter() - t
    same = there["transmissibility"].equals(here["transmissibility"])
    print(f"the same study on LocalCluster(n_workers=2): {remote:.2f} s ({remote / local:.2f} x here; cluster start {start:.1f} s); identical: {same}")


if __name__ == "__main__":
    main()
