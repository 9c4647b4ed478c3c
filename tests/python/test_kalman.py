"""Kalman estimator (semiactive::kalman, SPEC 7) against SciPy and python-control.

Runs the Rust example `hinf_design` (its "kalman" section) for the four-story lab model, the
ten-story structure and the Dyke et al. (1996) three-story structure, and checks, from the
structure file alone (m, k, c) and SPEC 7:

(a) the estimator model b, e, C, d, R against an independent numpy construction;
(b) the error covariance P and the gain L against scipy.linalg.solve_continuous_are on the dual
    problem (A^T, C^T, e q e^T, R) and against control.lqe, to 1e-8 relative;
(c) one estimator step of length h against scipy.linalg.expm of the augmented matrix
    [[F, G_u], [0, 0]] h with F = A - L C, G_u = [b - L d, L] built from SciPy's L;
(d) the separation principle: the closed loop of the plant with an ideal actuator, f = -K x_hat
    (LQG: the Rust LQR gain on the Rust estimate), and the estimator fed y = C x + d f has the
    eigenvalues of A - b K together with those of A - L C (numpy, SciPy's L);
(e) the packed controller FMU driven by fmpy with feedback = kalman, non-default noise
    intensities and changing step sizes: x_hat, xd_hat at each point equal SciPy's filter fed the
    measurements of the previous point (the timing of SPEC 7: no feedthrough).
"""

import control
import numpy as np
import pytest
import scipy.linalg as sl

from test_hinf_design import STRUCTURES, fro_rel, load_structure, run_design, tridiag

STRUCTURE_NAMES = ["four_story_lab", "ten_story_lab", "dyke_1996"]
H = 1e-3


@pytest.fixture(scope="module", params=STRUCTURE_NAMES)
def case(request):
    name = request.param
    d = run_design("--structure", str(STRUCTURES / f"{name}.toml"), "--h", str(H))
    m, k, c = load_structure(name)
    n = len(m)
    Minv = np.diag(1.0 / m)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ tridiag(k), -Minv @ tridiag(c)]])
    b = np.zeros(2 * n)
    b[n] = -1.0 / m[0]                                    # M^-1 G f, G = [-1, 0..0]
    e = np.concatenate([np.zeros(n), -np.ones(n)])        # ag on every floor's acceleration
    C = np.vstack([A[n:], np.eye(1, 2 * n)])              # a_1..a_N (absolute), x_1
    dd = np.zeros(n + 1)
    dd[0] = -1.0 / m[0]
    kf = d["kalman"]
    q = kf["q"]
    R = np.diag(kf["r"])
    # Whitened outputs (C_w = R^-1/2 C, R_w = I) pose the same equation; SciPy's solver needs
    # them here: with R^-1 ~ 1e13 its own P has a residual ~1e6 times the Rust one.
    Cw = np.diag(1.0 / np.sqrt(np.diag(R))) @ C
    P = sl.solve_continuous_are(A.T, Cw.T, q * np.outer(e, e), np.eye(n + 1))
    L = P @ C.T @ np.linalg.inv(R)
    return dict(name=name, d=d, kf=kf, n=n, A=A, b=b, e=e, C=C, Cw=Cw, dd=dd, q=q, R=R, P=P, L=L)


def test_the_estimator_model_is_the_design_model_with_the_sensors_of_spec_7(case):
    kf, n = case["kf"], case["n"]
    assert np.allclose(kf["b"], case["b"], rtol=1e-13, atol=0)
    assert np.array_equal(kf["e"], case["e"])
    assert fro_rel(kf["C"], case["C"]) < 1e-13
    assert np.allclose(kf["d"], case["dd"], rtol=1e-13, atol=0)
    assert np.allclose(np.diag(case["R"])[:n], 1e-7) and np.isclose(case["R"][n, n], 1e-13)


def test_covariance_and_gain_match_scipy_and_python_control(case):
    kf = case["kf"]
    P, L = np.array(kf["P"]), np.array(kf["L"])
    print(f"{case['name']}: |P - P_scipy| / |P| = {fro_rel(P, case['P']):.1e}, "
          f"|L - L_scipy| / |L| = {fro_rel(L, case['L']):.1e}")
    assert fro_rel(P, case["P"]) < 1e-8, case["name"]
    assert fro_rel(L, case["L"]) < 1e-8, case["name"]
    Lw, Pc, Ec = control.lqe(case["A"], case["e"][:, None], case["Cw"], case["q"],
                             np.eye(case["n"] + 1))
    Lc = Lw @ np.diag(1.0 / np.sqrt(np.diag(case["R"])))     # L = P C_w^T R^-1/2
    assert fro_rel(P, Pc) < 1e-8 and fro_rel(L, Lc) < 1e-8, case["name"]
    assert np.max(np.real(np.linalg.eigvals(case["A"] - L @ case["C"]))) < 0
    assert np.allclose(np.sort_complex(np.linalg.eigvals(case["A"] - L @ case["C"])),
                       np.sort_complex(Ec), rtol=1e-6)
    assert kf["residual_normalized"] < 1e-12


def test_one_estimator_step_is_the_exact_zero_order_hold_solution(case):
    A, C, L = case["A"], case["C"], case["L"]
    F = A - L @ C
    G = np.column_stack([case["b"] - L @ case["dd"], L])
    nx, nu = G.shape
    M = np.zeros((nx + nu, nx + nu))
    M[:nx, :nx], M[:nx, nx:] = F * H, G * H
    E = sl.expm(M)
    step = case["kf"]["step"]
    want = E[:nx, :nx] @ step["x_hat"] + E[:nx, nx:] @ step["u"]
    assert fro_rel(step["x_hat_next"], want) < 1e-8, case["name"]


def test_lqg_closed_loop_poles_are_the_regulator_and_estimator_poles(case):
    A, b, C, dd = case["A"], case["b"], case["C"], case["dd"]
    K = np.array(case["d"]["lqr"]["K"])
    L = np.array(case["kf"]["L"])
    # x' = A x + b f, f = -K x_hat; x_hat' = A x_hat + b f + L (y - C x_hat - d f), y = C x + d f
    nx = len(A)
    top = np.hstack([A, -np.outer(b, K)])
    bottom = np.hstack([L @ C, A - np.outer(b, K) - L @ C])
    closed = np.vstack([top, bottom])
    assert closed.shape == (2 * nx, 2 * nx)
    got = np.linalg.eigvals(closed)
    want = np.concatenate([np.linalg.eigvals(A - np.outer(b, K)),
                           np.linalg.eigvals(A - case["L"] @ C)])
    # Match each wanted pole to its nearest computed one (both sets have 4N entries).
    unmatched = list(got)
    for lam in want:
        j = int(np.argmin([abs(z - lam) for z in unmatched]))
        assert abs(unmatched[j] - lam) <= 1e-6 * max(abs(lam), 1.0), (case["name"], lam)
        unmatched.pop(j)
    assert np.max(got.real) < 0


@pytest.mark.parametrize("name,fmu", [("four_story_lab", "MRDamperController.fmu"),
                                      ("ten_story_lab", "MRDamperController10.fmu")])
def test_the_fmu_estimate_is_the_scipy_filter_advanced_over_each_step(name, fmu):
    """fmpy drives the packed controller with feedback = kalman and changing step sizes; its
    x_hat, xd_hat at every point equal SciPy's filter (L from solve_continuous_are, exact
    zero-order-hold step by expm) fed the measurements of the previous point."""
    from test_controller_fmu import REPO, Controller
    m, k, c = load_structure(name)
    n = len(m)
    Minv = np.diag(1.0 / m)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ tridiag(k), -Minv @ tridiag(c)]])
    b = np.zeros(2 * n)
    b[n] = -1.0 / m[0]
    e = np.concatenate([np.zeros(n), -np.ones(n)])
    C = np.vstack([A[n:], np.eye(1, 2 * n)])
    dd = np.zeros(n + 1)
    dd[0] = -1.0 / m[0]
    q, ra, rx = 2e-2, 1e-6, 1e-12                         # not the defaults: set through fmpy
    r = np.array([ra] * n + [rx])
    Cw = C / np.sqrt(r)[:, None]
    P = sl.solve_continuous_are(A.T, Cw.T, q * np.outer(e, e), np.eye(n + 1))
    L = P @ C.T / r
    F, G = A - L @ C, np.column_stack([b - L @ dd, L])
    nx, nu = G.shape
    ctrl = Controller(REPO / "target/fmu" / fmu, {"feedback": 1, "forceLaw": 2,
                                                  "kfQ": q, "kfRa": ra, "kfRx": rx})
    rng = np.random.default_rng(3)
    x_hat, t = np.zeros(nx), 0.0
    worst = 0.0
    try:
        for step in range(60):
            h = 1e-3 if step < 40 else 2.5e-4 * (1 + step % 3)   # the step size may change
            f, a, x1 = 5 * rng.standard_normal(), rng.standard_normal(n), 1e-3 * rng.standard_normal()
            values = {"f_meas": f, "x[1]": x1, **{f"a[{i + 1}]": a[i] for i in range(n)}}
            ctrl.set(**values)
            got = np.array(ctrl.get(*[f"x_hat[{i + 1}]" for i in range(n)],
                                    *[f"xd_hat[{i + 1}]" for i in range(n)]))
            worst = max(worst, np.linalg.norm(got - x_hat) / max(np.linalg.norm(x_hat), 1e-300))
            assert np.all(np.isfinite(got))
            ctrl.fmu.doStep(t, h)
            t += h
            M = np.zeros((nx + nu, nx + nu))
            M[:nx, :nx], M[:nx, nx:] = F * h, G * h
            E = sl.expm(M)
            x_hat = E[:nx, :nx] @ x_hat + E[:nx, nx:] @ np.concatenate([[f], a, [x1]])
    finally:
        ctrl.close()
    print(f"{name}: largest relative difference of x_hat from SciPy {worst:.1e}")
    assert worst < 1e-8, worst
