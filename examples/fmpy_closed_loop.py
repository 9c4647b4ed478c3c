"""Run the plant and controller FMUs in closed loop with FMPy and plot the result.

    .venv/bin/python examples/fmpy_closed_loop.py [--duration 20] [--out out/fmpy_closed_loop.png]

Connections (SPEC section 4): plant.x[i] -> ctrl.x[i], plant.xd[i] -> ctrl.xd[i],
plant.f -> ctrl.f_meas, ctrl.v -> plant.v; the ground acceleration goes into plant.ag. At each
communication point: read the plant, set the controller's inputs, read its voltage v, set the
plant's v, then step both FMUs.
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = Path(__file__).resolve().parents[1]


def load(path, name):
    md = read_model_description(str(path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return fmu, vr


def ground_motion(duration, h, seed=1, rms=2.0):
    """Band-limited random acceleration 0-20 Hz (random-phase cosines), `rms` m/s2 RMS."""
    t = np.arange(0.0, duration + h / 2, h)
    rng = np.random.default_rng(seed)
    f = np.arange(1, int(20 * duration) + 1) / duration
    phase = rng.uniform(0, 2 * np.pi, f.size)
    ag = np.cos(2 * np.pi * np.outer(t, f) + phase).sum(axis=1)
    return t, ag * rms / ag.std()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--plant", default=str(REPO / "target/fmu/IsolatedStructure.fmu"))
    ap.add_argument("--controller", default=str(REPO / "target/fmu/MRDamperController.fmu"))
    ap.add_argument("--out", default=str(REPO / "out/fmpy_closed_loop.png"))
    args = ap.parse_args()

    h = 1e-3
    t, ag = ground_motion(args.duration, h)
    plant, pv = load(args.plant, "plant")
    ctrl, cv = load(args.controller, "controller")
    n = sum(1 for k in pv if k.startswith("x["))
    for fmu in (plant, ctrl):
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
    ctrl.setReal([cv["rho"]], [0.1])             # any parameter can be set before initialization
    for fmu in (plant, ctrl):
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()

    p_out = [pv[f"x[{i}]"] for i in range(1, n + 1)] + [pv[f"xd[{i}]"] for i in range(1, n + 1)] + [pv["f"]]
    c_in = [cv[f"x[{i}]"] for i in range(1, n + 1)] + [cv[f"xd[{i}]"] for i in range(1, n + 1)] + [cv["f_meas"]]
    rec = {k: np.empty(t.size) for k in ("a1", "aN", "f", "f_d", "v")}
    for k, tk in enumerate(t):
        plant.setReal([pv["ag"]], [ag[k]])
        ctrl.setReal(c_in, plant.getReal(p_out))
        v, f_d = ctrl.getReal([cv["v"], cv["f_d"]])
        plant.setReal([pv["v"]], [v])
        a1, aN, f = plant.getReal([pv["a[1]"], pv[f"a[{n}]"], pv["f"]])
        for key, val in zip(rec, (a1, aN, f, f_d, v)):
            rec[key][k] = val
        if k + 1 < t.size:
            plant.doStep(tk, h)
            ctrl.doStep(tk, h)
    for fmu in (plant, ctrl):
        fmu.terminate()
        fmu.freeInstance()

    fig, ax = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    ax[0].plot(t, rec["a1"], lw=0.6, label="floor 1")
    ax[0].plot(t, rec["aN"], lw=0.6, label=f"floor {n}")
    ax[0].set_ylabel("absolute acceleration [m/s$^2$]")
    ax[0].legend(loc="upper right")
    ax[1].plot(t, rec["f"], lw=0.6, label="damper force f")
    ax[1].plot(t, rec["f_d"], lw=0.6, label="desired force f_d")
    ax[1].set_ylabel("force [N]")
    ax[1].legend(loc="upper right")
    ax[2].plot(t, rec["v"], lw=0.6)
    ax[2].set_ylabel("voltage v [V]")
    ax[2].set_xlabel("time [s]")
    fig.suptitle("Bilinear H-infinity + adaptive inverse control, closed loop in FMPy")
    fig.tight_layout()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=100)
    print(f"RMS a1 {rec['a1'].std():.3f} m/s2, RMS a{n} {rec['aN'].std():.3f} m/s2, RMS f {rec['f'].std():.2f} N; plot in {args.out}")
    return rec


if __name__ == "__main__":
    main()
