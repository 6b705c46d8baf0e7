"""Wall and CPU time of `airspring` commands on a shared machine: the binaries run
in turn, and a run counts only when the rest of the machine used less than 3% of
the cores during it (the busy time in /proc/stat less the run's own CPU time), so
other engineers' builds do not enter the medians. Linux only.

    python3 crates/airspring-cli/bench/quiet_wall.py N "figures --points 200" BIN [BIN ...]

N quiet runs of each binary (each with `--out` a folder of its own under /tmp);
BUDGET=seconds bounds the wait (default 600). Criterion
(`cargo bench -p airspring-cli --bench figures`) is the benchmark; this is for
when the machine is not quiet long enough for it.
"""

import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time


def busy_s():
    fields = list(map(int, open("/proc/stat").readline().split()[1:]))
    idle = fields[3] + fields[4]
    return (sum(fields) - idle) / os.sysconf("SC_CLK_TCK")


def quiet(span_s=0.3):
    b = busy_s()
    time.sleep(span_s)
    return (busy_s() - b) / span_s < 0.05


def main():
    want, args, bins = int(sys.argv[1]), sys.argv[2].split(), sys.argv[3:]
    cores = os.cpu_count() or 1
    wall = {b: [] for b in bins}
    cpu = {b: [] for b in bins}
    deadline = time.time() + float(os.environ.get("BUDGET", "600"))
    out = tempfile.mkdtemp(prefix="quiet_wall.")
    while min(len(wall[b]) for b in bins) < want and time.time() < deadline:
        for i, b in enumerate(bins):
            if len(wall[b]) >= want:
                continue
            while not quiet() and time.time() < deadline:
                pass
            r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
            b0, t0 = busy_s(), time.perf_counter()
            subprocess.run(
                [b, *args, "--out", os.path.join(out, str(i))],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                check=True,
            )
            w = time.perf_counter() - t0
            b1, r1 = busy_s(), resource.getrusage(resource.RUSAGE_CHILDREN)
            mine = r1.ru_utime + r1.ru_stime - r0.ru_utime - r0.ru_stime
            if (b1 - b0) - mine < 0.03 * cores * w:
                wall[b].append(w)
                cpu[b].append(mine)
    for b in bins:
        if wall[b]:
            print(
                f"{b}: wall median {1e3 * statistics.median(wall[b]):.1f} ms "
                f"(min {1e3 * min(wall[b]):.1f}, max {1e3 * max(wall[b]):.1f}), "
                f"CPU median {1e3 * statistics.median(cpu[b]):.1f} ms, {len(wall[b])} quiet runs"
            )
        else:
            print(f"{b}: no quiet run within the budget")


if __name__ == "__main__":
    main()
