"""How good the delay compensation's one-step prediction is per state on a study's trajectories.

Not a test (pytest does not collect it): a measurement for docs/model.md 3.2. Replays, on the
plant's own samples of `cosim study` (OUT/case_*.csv, t_k every 1 ms), the prediction of the
state at t_(k+1) from the state s_k and the measured force f(t_k) held, on the design model of
the structure file (SciPy's expm of [[A, b, e], 0] h), with the ground acceleration taken
  ag = 0:       s(k+1|k) = Phi s_k + gamma_f f_k
  held, 2..N:   ... + gamma_ag ag_hat(k), ag_hat the lstsq solution of gamma_ag ag_hat = e_k,
                e_k = s_k - (Phi s_(k-1) + gamma_f f_(k-1)), in the rows of floors 2..N
                (what the controller does)
  held, all:    the same over all 2N rows alike (ordinary least squares; not built)
and prints per state RMS(prediction error) / RMS(one-step change) (1: as good as no prediction).

    .venv/bin/python tests/python/delay_prediction_quality.py OUT four_story_lab d g i
"""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from test_delay_compensation import design_model, zoh  # noqa: E402


def model(name, h):
    n, A, b, e = design_model(name)
    return (n, *zoh(A, b, e, h))


def quality(path, name):
    data = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
    h = data["time"][1] - data["time"][0]
    n, phi, gf, ga = model(name, h)
    s = np.column_stack([data[f"plant.x[{i + 1}]"] for i in range(n)]
                        + [data[f"plant.xd[{i + 1}]"] for i in range(n)])
    f = data["plant.f"] + data["plant.f_act"]            # f_meas: the total force (ideal cases)
    base = s[:-1] @ phi.T + np.outer(f[:-1], gf)          # prediction of s_(k+1) with ag = 0
    miss = s[1:-1] - base[:-1]                            # e_k for k >= 1
    ag_all = miss @ ga / (ga @ ga)
    upper = [i for i in range(2 * n) if i % n != 0] if n > 1 else list(range(2))
    ag_upper = miss[:, upper] @ ga[upper] / (ga[upper] @ ga[upper])
    change = np.sqrt(np.mean((s[2:] - s[1:-1]) ** 2, axis=0))
    rows = {}
    for label, ag in [("ag = 0", 0.0 * ag_all), ("held, 2..N", ag_upper), ("held, all", ag_all)]:
        pred = base[1:] + np.outer(ag, ga)
        rows[label] = np.sqrt(np.mean((pred - s[2:]) ** 2, axis=0)) / change
    return n, rows


def main():
    out, name, cases = Path(sys.argv[1]), sys.argv[2], sys.argv[3:]
    for case in cases:
        n, rows = quality(out / f"case_{case}.csv", name)
        states = [f"x[{i + 1}]" for i in range(n)] + [f"xd[{i + 1}]" for i in range(n)]
        print(f"({case}) " + " ".join(f"{s:>7}" for s in states))
        for label, r in rows.items():
            print(f"  {label:<11}" + " ".join(f"{v:7.3f}" for v in r))


if __name__ == "__main__":
    main()
