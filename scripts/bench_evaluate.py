#!/usr/bin/env python3
"""Throughput of `cosim evaluate` and its overhead against the bare closed loop (docs/performance.md).

    .venv/bin/python scripts/bench_evaluate.py [--repeat 3]     # after cargo build --release

Measures, each the median of --repeat runs on this machine:
1. `cosim run` of the lab model for 1 s and 60 s of motion (the command's fixed cost);
2. the fixed cost and the per-step cost of an evaluation run: the Dyke benchmark's 9 cases on 20
   synthetic records of 0.2 s and of 20 s (one thread): fixed = (t_short - steps_short x per_step)
   / runs, per_step = (t_long - t_short) / (steps_long - steps_short);
3. `cosim evaluate --benchmark dyke1996 --records fema-p695-far-field` on 1 and 2 threads, and
   through scripts/dask_evaluate.py on a LocalCluster of 2 workers: runs per second, per core, and
   the share of the wall time that is the bare closed loop (runs x mean steps x per_step / cores).
"""

import argparse
import csv
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
COSIM = REPO / "target/release/cosim"


def timed(cmd, **kw) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=REPO, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, **kw)
    return time.perf_counter() - t0


def median_of(n, f) -> float:
    return statistics.median(f() for _ in range(n))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    if not COSIM.is_file():
        raise SystemExit("build first: cargo build --release -p master --bin cosim")
    tmp = Path(tempfile.mkdtemp(prefix="bench-evaluate-"))
    try:
        return measure(a.repeat, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def measure(repeat: int, tmp: Path) -> int:
    """The timings, each the median of `repeat` runs, with the scratch files in `tmp`."""
    fmu = REPO / "target/fmu"
    out = lambda name: str(tmp / name)

    def run(duration):
        return timed([str(COSIM), "run", "--plant", str(fmu / "IsolatedStructure.fmu"), "--controller",
                      str(fmu / "MRDamperController.fmu"), "--duration", str(duration), "--out", out("run.csv")])
    r1, r60 = median_of(repeat, lambda: run(1)), median_of(repeat, lambda: run(60))
    print(f"cosim run, lab model: 1 s of motion {r1:.3f} s, 60 s {r60:.3f} s (median of {repeat})")

    # synthetic records: 20 of 0.2 s and 20 of 20 s at 0.01 s
    steps = {}
    for name, T in (("short", 0.2), ("long", 20.0)):
        d = tmp / name
        d.mkdir()
        t = np.arange(0, T + 1e-9, 0.01)
        for k in range(20):
            np.savetxt(d / f"r{k:02d}.csv", np.c_[t, 0.3 * (1 + 0.01 * k) * np.sin(2 * np.pi * 1.5 * t)],
                       delimiter=",", header="time,ag_g", comments="")
        steps[name] = round(T / 1e-3) + 1

    def ev(records, threads, tag, *extra):
        o = tmp / f"ev-{tag}-{time.perf_counter_ns()}"
        return timed([str(COSIM), "evaluate", "--benchmark", "dyke1996", "--records", str(records),
                      "--threads", str(threads), "--out", str(o), *extra])
    cases = 9
    runs_syn = 20 * cases
    ts = median_of(repeat, lambda: ev(tmp / "short", 1, "s", "--unit", "g", "--time-scale", "1"))
    tl = median_of(repeat, lambda: ev(tmp / "long", 1, "l", "--unit", "g", "--time-scale", "1"))
    per_step = (tl - ts) / (runs_syn * (steps["long"] - steps["short"]))
    fixed = (ts - runs_syn * steps["short"] * per_step) / runs_syn
    print(f"evaluation run (benchmark, 1 thread): per step {per_step * 1e6:.2f} us, fixed cost "
          f"{fixed * 1e3:.2f} ms per run (20 records x {cases} cases of 0.2 s: {ts:.2f} s, of 20 s: {tl:.2f} s)")

    index = list(csv.DictReader(open(REPO / ".venv/records/fema-p695/far-field/index.csv")))
    mean_steps = np.mean([(int(r["samples"]) - 1) * float(r["dt"]) * 0.2 / 1e-3 + 1 for r in index])
    runs = len(index) * cases
    rows = []
    for threads in (1, 2):
        t = median_of(repeat, lambda: ev("fema-p695-far-field", threads, f"ff{threads}"))
        rows.append((f"{threads} thread{'s' if threads > 1 else ''}", threads, t))
    def dask():
        o = tmp / f"dask-{time.perf_counter_ns()}"
        return timed([sys.executable, str(REPO / "scripts/dask_evaluate.py"), "--workers", "2", "--",
                      "--benchmark", "dyke1996", "--records", "fema-p695-far-field", "--out", str(o)])
    rows.append(("Dask LocalCluster, 2 workers", 2, median_of(repeat, dask)))
    bare = runs * mean_steps * per_step
    print(f"\nFEMA P695 far-field, dyke1996: {runs} runs of {mean_steps:.0f} steps on average; "
          f"bare closed loop {bare:.1f} core-s")
    print(f"{'how':<32}{'wall [s]':>10}{'runs/s':>10}{'runs/s/core':>13}{'bare / (wall x cores)':>24}")
    for how, cores, t in rows:
        print(f"{how:<32}{t:>10.2f}{runs / t:>10.1f}{runs / t / cores:>13.1f}{bare / (t * cores):>24.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
