"""A notebook-style study: how the accumulated spring's resonance peak depends on
the orifice and the accumulator volume.

1000 cases: 50 designs (a Latin hypercube over the orifice diameter and the
accumulator volume) × 20 driving frequencies, each an adaptive run of the thesis
vehicle on its sine terrain with the orifice open (the passive law). The peak
transmissibility of each design over the frequencies is its T peak; the figure
maps it over the two parameters and draws the curves of the best and the worst
design beside the closed spring's.

It plots with matplotlib, which the package's ``[plot]`` extra installs
(``[plot,dask]`` for ``--scheduler threads|cluster``); from the repository's root:

    pip install "./crates/airspring-py[plot]"
    python examples/python/study.py [--out study.png] [--scheduler local|threads|cluster]

(``cluster`` starts ``LocalCluster(n_workers=2)``; on a real cluster pass
``Client("tcp://scheduler:8786")`` as ``scheduler=`` instead.)
"""

from __future__ import annotations

import argparse

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt
import matplotlib.ticker
import numpy as np

import airspring
from airspring import study

IN = 0.0254  # m per inch
FT3 = 0.3048**3  # m³ per cubic foot

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--out", default="study.png")
ap.add_argument("--scheduler", choices=["local", "threads", "cluster"], default="local")
args = ap.parse_args()

# %% The cases: 50 designs × 20 driving frequencies = 1000 runs.
designs = study.latin_hypercube(
    {"orifice.open_diameter_m": (0.1 * IN, 0.8 * IN), "air_spring.accumulator_volume_m3": (0.02 * FT3, 0.2 * FT3)},
    n=50,
    seed=2026,
)
designs["design"] = np.arange(len(designs))
omegas = np.geomspace(3.0, 20.0, 20)  # rad/s, around the body resonance (~1 Hz)
cases = designs.merge(study.grid({"terrain.omega_rad_s": omegas}), how="cross")

# %% Run them (the thesis vehicle, adaptive integrator, passive law: orifice open).
base = airspring.Parameters.from_toml("")
scheduler = None
if args.scheduler == "threads":
    scheduler = "threads"
elif args.scheduler == "cluster":
    from distributed import Client, LocalCluster

    scheduler = Client(LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None))
runs = study.run(cases.drop(columns="design"), ["transmissibility", "steady_state"], base=base, scheduler=scheduler, progress=True)
runs["design"] = cases["design"]
assert runs["error"].isna().all(), runs.loc[runs["error"].notna(), "error"].head()
print(f"{len(runs)} runs, {int(runs['steady_state'].sum())} reached a steady state")

# %% T peak of each design over the frequency band.
peak = runs.loc[runs.groupby("design")["transmissibility"].idxmax()]
peak = peak.rename(columns={"transmissibility": "t_peak", "terrain.omega_rad_s": "omega_peak_rad_s"})
peak = peak.sort_values("t_peak")
print(peak[["orifice.open_diameter_m", "air_spring.accumulator_volume_m3", "omega_peak_rad_s", "t_peak"]].head().to_string(index=False))
closed = airspring.sweep(base, omegas, configurations=["closed"])
print(f"closed spring: T peak {closed['transmissibility'].max():.3f}; best design {peak['t_peak'].iloc[0]:.3f}, worst {peak['t_peak'].iloc[-1]:.3f}")

# %% The figure.
fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
sc = ax.scatter(peak["orifice.open_diameter_m"] / IN, peak["air_spring.accumulator_volume_m3"] / FT3 * 28.3168, c=peak["t_peak"], cmap="viridis", s=45)
fig.colorbar(sc, ax=ax, label="T peak over 3–20 rad/s (–)")
ax.set_xlabel("orifice diameter (in)")
ax.set_ylabel("accumulator volume (L)")
ax.set_title("Accumulated spring: peak transmissibility")
for label, d in [("best", peak["design"].iloc[0]), ("worst", peak["design"].iloc[-1])]:
    curve = runs[runs["design"] == d]
    bx.plot(curve["terrain.omega_rad_s"] / (2 * np.pi), curve["transmissibility"], marker="o", ms=3, label=f"{label} design")
bx.plot(closed["frequency_hz"], closed["transmissibility"], "k--", label="closed spring")
bx.axhline(1.0, color="grey", lw=0.8)
bx.set_xscale("log")
bx.set_xticks([0.5, 1, 2, 3])
bx.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
bx.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
bx.set_xlabel("driving frequency (Hz)")
bx.set_ylabel("transmissibility T (–)")
bx.legend()
fig.savefig(args.out, dpi=110)
print(f"wrote {args.out}")
