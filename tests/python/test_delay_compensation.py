"""The delayed controller's delay compensation (issue 14, `delayCompensation`) against SciPy.

fmpy drives two instances of the packed delayed controller (four- and ten-story, full-state and
Kalman feedback, LQR, changing step sizes) with the same made-up measurements: one without the
compensation, whose x_hat, xd_hat published at t_(k+1) are the states its laws used at t_k (the
inputs x, xd, or the Kalman estimate x(k|k)), one with it, whose x_hat, xd_hat at t_(k+1) must
be those states predicted over the step h_k by the design model (m, k, c of the structure file)
with the damper force held at f_meas(t_k) and ag = 0: [x; 1] -> expm([[A, b], [0, 0]] h_k)
(SciPy's exponential of the augmented matrix, not the Rust one), to 1e-10 relative (x and xd each).
"""

import numpy as np
import pytest
import scipy.linalg as sl

from test_controller_fmu import REPO, Controller
from test_hinf_design import load_structure, tridiag


def zoh_prediction(A, b, h, state, f):
    nx = len(state)
    aug = np.zeros((nx + 1, nx + 1))
    aug[:nx, :nx] = A * h
    aug[:nx, nx] = b * h
    return (sl.expm(aug) @ np.concatenate([state, [f]]))[:nx]


@pytest.mark.parametrize("feedback", [0, 1], ids=["fullState", "kalman"])
@pytest.mark.parametrize("name,fmu", [("four_story_lab", "MRDamperControllerDelayed.fmu"),
                                      ("ten_story_lab", "MRDamperController10Delayed.fmu")])
def test_the_compensated_states_are_the_scipy_zero_order_hold_prediction(name, fmu, feedback):
    m, k, c = load_structure(name)
    n = len(m)
    Minv = np.diag(1.0 / m)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ tridiag(k), -Minv @ tridiag(c)]])
    b = np.zeros(2 * n)
    b[n] = -1.0 / m[0]                                    # the damper force on floor 1, G = -1
    params = {"feedback": feedback, "forceLaw": 2}
    path = REPO / "target/fmu" / fmu
    late = Controller(path, params)
    compensated = Controller(path, {**params, "delayCompensation": True})
    names = [f"x_hat[{i + 1}]" for i in range(n)] + [f"xd_hat[{i + 1}]" for i in range(n)]
    rng = np.random.default_rng(5)
    t, previous, worst, moved = 0.0, None, 0.0, 0.0
    try:
        for step in range(60):
            h = 1e-3 if step < 40 else 2.5e-4 * (1 + step % 3)   # the step size may change
            x, xd = 1e-3 * rng.standard_normal(n), 1e-2 * rng.standard_normal(n)
            a, f = rng.standard_normal(n), 5 * rng.standard_normal()
            values = {"f_meas": f, **{f"x[{i + 1}]": x[i] for i in range(n)},
                      **{f"xd[{i + 1}]": xd[i] for i in range(n)},
                      **{f"a[{i + 1}]": a[i] for i in range(n)}}
            for ctrl in (late, compensated):
                ctrl.set(**values)
            if previous is not None:
                f_used, h_used, inputs = previous
                states = np.array(late.get(*names))          # what the laws used at t_(k-1)
                if feedback == 0:
                    assert np.array_equal(states, inputs)
                want = zoh_prediction(A, b, h_used, states, f_used)
                got = np.array(compensated.get(*names))
                for part in (slice(0, n), slice(n, 2 * n)):        # x and xd, each relative
                    err = np.linalg.norm(got[part] - want[part]) / np.linalg.norm(want[part])
                    worst = max(worst, err)
                moved = max(moved, np.linalg.norm(want - states) / np.linalg.norm(want))
            for ctrl in (late, compensated):
                ctrl.fmu.doStep(t, h)
            previous = (f, h, np.concatenate([x, xd]))
            t += h
    finally:
        late.close()
        compensated.close()
    print(f"{name}, feedback {feedback}: prediction against SciPy {worst:.1e} "
          f"(one step moves the state by {moved:.1e})")
    assert worst < 1e-10, worst
    assert moved > 1e-3                                   # the check can tell a prediction from none
