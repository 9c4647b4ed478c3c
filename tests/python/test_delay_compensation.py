"""The delayed controller's delay compensation (issue 14, `delayCompensation`) against SciPy.

fmpy drives two instances of the packed delayed controller (four- and ten-story, full-state and
Kalman feedback, LQR, changing step sizes) with the same made-up measurements: one without the
compensation, whose x_hat, xd_hat published at t_(k+1) are the states its laws used at t_k (the
inputs x, xd, or the Kalman estimate x(k|k)), one with it, whose x_hat, xd_hat at t_(k+1) must
be those states predicted over the step h_k by the design model (m, k, c of the structure file)
with the force held at f_meas(t_k) (predictionForce = measured; desired / semiActive: the f_d /
f_sa the compensated controller published for the step) and the ground acceleration at ag_hat(k):
[s_k; f; ag_hat] -> expm([[A, b, e], [0, 0, 0], [0, 0, 0]] h_k) (SciPy's exponential of the
augmented matrix, not the Rust one; e = -1 in every velocity row), where ag_hat(k) is NumPy's
lstsq solution of gamma_ag ag_hat = s_k - (Phi s_(k-1) + gamma_f f_(k-1)) over the previous step
in the rows of floors 2..N (not x[1], xd[1], where the damper force acts; 0 at the first step and
after a step-size change), to 1e-10 relative (x and xd each).
"""

import numpy as np
import pytest
import scipy.linalg as sl

from test_controller_fmu import REPO, Controller
from test_hinf_design import load_structure, tridiag


def design_model(name):
    """n, A, b (the damper force), e (the ground acceleration) of the structure file's model."""
    m, k, c = load_structure(name)
    n = len(m)
    Minv = np.diag(1.0 / m)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ tridiag(k), -Minv @ tridiag(c)]])
    b = np.zeros(2 * n)
    b[n] = -1.0 / m[0]                                    # the damper force on floor 1, G = -1
    e = np.concatenate([np.zeros(n), -np.ones(n)])        # -m_i ag on every floor, over m_i
    return n, A, b, e


def zoh(A, b, e, h):
    """Phi, gamma_f, gamma_ag of the model sampled over h with f and ag held."""
    nx = len(b)
    aug = np.zeros((nx + 2, nx + 2))
    aug[:nx, :nx] = A * h
    aug[:nx, nx] = b * h
    aug[:nx, nx + 1] = e * h
    z = sl.expm(aug)
    return z[:nx, :nx], z[:nx, nx], z[:nx, nx + 1]


def held_ag(A, b, e, before, state):
    """ag_hat from the miss of the prediction made at the sample `before` = (s, f, h), or 0."""
    if before is None:
        return 0.0
    s_prev, f_prev, h_prev = before
    phi, gamma_f, gamma_ag = zoh(A, b, e, h_prev)
    miss = state - (phi @ s_prev + gamma_f * f_prev)
    n = len(state) // 2
    rows = [i for i in range(2 * n) if i % n != 0]         # floors 2..N: not x[1], xd[1]
    return np.linalg.lstsq(gamma_ag[rows, None], miss[rows], rcond=None)[0][0]


# predictionForce: the force held over [t_k, t_k+1] is f_meas(t_k) (0), or the f_d (2) / f_sa (3)
# the compensated controller published for that step (read at t_k before doStep). (1, identified,
# adds the damper model's voltage effect: controller-fmu/tests/compensation.rs and
# semiactive/tests/voltage.rs.)
HELD_OUTPUT = {2: "f_d", 3: "f_sa"}


@pytest.mark.parametrize("prediction_force", [0, 2, 3], ids=["measured", "desired", "semiActive"])
@pytest.mark.parametrize("feedback", [0, 1], ids=["fullState", "kalman"])
@pytest.mark.parametrize("name,fmu", [("four_story_lab", "MRDamperControllerDelayed.fmu"),
                                      ("ten_story_lab", "MRDamperController10Delayed.fmu")])
def test_the_compensated_states_are_the_scipy_zero_order_hold_prediction(name, fmu, feedback,
                                                                          prediction_force):
    n, A, b, e = design_model(name)
    params = {"feedback": feedback, "forceLaw": 2}
    path = REPO / "target/fmu" / fmu
    late = Controller(path, params)
    compensated = Controller(path, {**params, "delayCompensation": True,
                                    "predictionForce": prediction_force})
    names = [f"x_hat[{i + 1}]" for i in range(n)] + [f"xd_hat[{i + 1}]" for i in range(n)]
    rng = np.random.default_rng(5)
    t, previous, before, worst, moved, by_ag, held = 0.0, None, None, 0.0, 0.0, 0.0, 0
    try:
        for step in range(70):
            # the step size may change (runs of 5 equal steps: ag_hat held within, 0 after a change)
            h = 1e-3 if step < 40 else 2.5e-4 * (1 + (step // 5) % 3)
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
                if before is not None and before[2] != h_used:
                    before = None                          # a step-size change: ag_hat = 0
                ag_hat = held_ag(A, b, e, before, states)
                phi, gamma_f, gamma_ag = zoh(A, b, e, h_used)
                want = phi @ states + gamma_f * f_used + gamma_ag * ag_hat
                held += ag_hat != 0.0
                by_ag = max(by_ag, np.linalg.norm(gamma_ag * ag_hat) / np.linalg.norm(want))
                got = np.array(compensated.get(*names))
                for part in (slice(0, n), slice(n, 2 * n)):        # x and xd, each relative
                    err = np.linalg.norm(got[part] - want[part]) / np.linalg.norm(want[part])
                    worst = max(worst, err)
                moved = max(moved, np.linalg.norm(want - states) / np.linalg.norm(want))
            held_force = f
            if prediction_force:
                held_force = compensated.get(HELD_OUTPUT[prediction_force])[0]
            for ctrl in (late, compensated):
                ctrl.fmu.doStep(t, h)
            if previous is not None:
                before = (states, previous[0], previous[1])
            previous = (held_force, h, np.concatenate([x, xd]))
            t += h
    finally:
        late.close()
        compensated.close()
    print(f"{name}, feedback {feedback}, predictionForce {prediction_force}: "
          f"prediction against SciPy {worst:.1e} "
          f"(one step moves the state by {moved:.1e}, the held ag by {by_ag:.1e}, {held} steps)")
    assert worst < 1e-10, worst
    assert moved > 1e-3                                   # the check can tell a prediction from none
    assert by_ag > 1e-3 and held >= 50                    # and the held ag_hat from ag = 0
