"""Checks of the Python plant reference itself (no FMU needed).

The reference (plant_reference.py) is what the plant FMU is measured against, so it is verified
here against closed-form / independent solutions: the exact zero-order-hold solution of the linear
model (scipy.signal.lsim with interp=False, and a matrix-exponential recursion), closed-form damper
responses, the bounds of SPEC section 1 and an integrator cross-check.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm
from scipy.signal import lsim, StateSpace

import plant_reference as pr

H = 1e-3


def rel_rms(a, b):
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    r = math.sqrt(float(np.mean(b ** 2)))
    assert r > 0
    return math.sqrt(float(np.mean((a - b) ** 2))) / r


def linear_model(m, k, c, locked=False):
    """Continuous state space of the damper-free building, written out again independently:
    state [x; xd] of the moving floors, inputs u = [ag, f_act], outputs [x; xd; a_abs]."""
    m = np.asarray(m, float)
    k = np.asarray(k, float)
    c = np.asarray(c, float)
    n = m.size
    # stiffness / damping by assembling story elements (floor 0 = ground)
    K = np.zeros((n + 1, n + 1))
    C = np.zeros((n + 1, n + 1))
    for i in range(n):
        e = np.array([[1.0, -1.0], [-1.0, 1.0]])
        K[i:i + 2, i:i + 2] += k[i] * e
        C[i:i + 2, i:i + 2] += c[i] * e
    K = K[1:, 1:]
    C = C[1:, 1:]
    first = 1 if locked else 0
    K = K[first:, first:]
    C = C[first:, first:]
    mm = m[first:]
    nf = mm.size
    Minv = np.diag(1.0 / mm)
    g = np.zeros(nf)
    if not locked:
        g[0] = -1.0
    A = np.block([[np.zeros((nf, nf)), np.eye(nf)], [-Minv @ K, -Minv @ C]])
    B = np.zeros((2 * nf, 2))
    B[nf:, 0] = -1.0
    B[nf:, 1] = Minv @ g
    # absolute acceleration a = xdd + ag = -Minv K x - Minv C xd + Minv g f_act
    Cout = np.vstack([np.eye(2 * nf), A[nf:, :]])
    Dout = np.zeros((3 * nf, 2))
    Dout[2 * nf:, 1] = Minv @ g
    return A, B, Cout, Dout, nf


def zoh_recursion(A, B, u, h, n_steps):
    """x[k+1] = Ad x[k] + Bd u[k] with Ad, Bd from the augmented matrix exponential."""
    ns, ni = B.shape
    aug = np.zeros((ns + ni, ns + ni))
    aug[:ns, :ns] = A
    aug[:ns, ns:] = B
    E = expm(aug * h)
    Ad, Bd = E[:ns, :ns], E[:ns, ns:]
    x = np.zeros((n_steps + 1, ns))
    for kk in range(n_steps):
        x[kk + 1] = Ad @ x[kk] + Bd @ u[kk]
    return x


def inputs(stop, seed=0, f_act_amp=0.0):
    t = pr.time_grid(stop, H)
    ag = pr.band_limited_noise(t, rms=0.5, seed=seed)
    v = pr.random_stepwise(t, 0.0, 1.25, seed=seed + 100)
    fa = pr.random_stepwise(t, -f_act_amp, f_act_amp, seed=seed + 200) if f_act_amp else np.zeros_like(t)
    return t, ag, v, fa


def test_default_structure_matches_spec():
    s = pr.DEFAULT_STRUCTURE
    M, K, C = pr.shear_building_matrices(s["m"], s["k"], s["c"])
    assert K[0, 0] == pytest.approx(0.89e3 + 1.32e3)
    assert K[0, 1] == pytest.approx(-1.32e3)
    assert K[3, 3] == pytest.approx(1.17e3)
    assert C[0, 0] == pytest.approx(7.585 + 0.875)
    f = pr.modal_frequencies_hz(s["m"], s["k"])
    assert np.allclose(f, [1.62, 4.55, 7.43, 9.35], atol=0.006)
    # the TOML file describes the same structure
    toml = pr.load_structure("four_story_lab")
    for key in ("m", "k", "c"):
        assert np.array_equal(toml[key], s[key])


@pytest.mark.parametrize("locked", [False, True])
def test_linear_reference_matches_exact_zoh_solution(locked):
    """damperModel 0: reference ODE vs lsim(interp=False) and the expm recursion; outputs vs the
    output equation evaluated with the input held over the previous step."""
    s = pr.DEFAULT_STRUCTURE
    t, ag, v, fa = inputs(3.0, seed=11, f_act_amp=2.0)
    params = pr.default_params(s, damper_model=pr.DAMPER_NONE, isolation_locked=locked)
    ref = pr.simulate(params, t, ag, v, fa)

    A, B, Cout, Dout, nf = linear_model(s["m"], s["k"], s["c"], locked=locked)
    u = np.column_stack([ag, fa])
    # lsim: states at t_k with u[k] held over [t_k, t_k+1]
    _, _, xs = lsim(StateSpace(A, B, np.eye(2 * nf), np.zeros((2 * nf, 2))), u, t, interp=False)
    xs_expm = zoh_recursion(A, B, u, H, t.size - 1)
    assert np.max(np.abs(xs - xs_expm)) <= 1e-9 * np.max(np.abs(xs_expm))

    # outputs at t_k use the input held over [t_k-1, t_k]; at t_0 the start inputs (0)
    u_prev = np.vstack([np.zeros(2), u[:-1]])
    y = xs_expm @ Cout.T + u_prev @ Dout.T
    first = 1 if locked else 0
    n = len(s["m"])
    for j in range(nf):
        i = j + first + 1
        assert rel_rms(ref[f"x[{i}]"], y[:, j]) < 1e-8
        assert rel_rms(ref[f"xd[{i}]"], y[:, nf + j]) < 1e-8
        assert rel_rms(ref[f"a[{i}]"], y[:, 2 * nf + j]) < 1e-8
    if locked:
        assert np.all(ref["x[1]"] == 0.0) and np.all(ref["xd[1]"] == 0.0)
        assert np.array_equal(ref["a[1]"][1:], ag[:-1])
    # drift and base shear from their definitions
    x = np.column_stack([ref[f"x[{i}]"] for i in range(1, n + 1)])
    a = np.column_stack([ref[f"a[{i}]"] for i in range(1, n + 1)])
    drift = np.diff(np.hstack([np.zeros((t.size, 1)), x]), axis=1)
    for i in range(1, n + 1):
        assert np.allclose(ref[f"drift[{i}]"], drift[:, i - 1], rtol=0, atol=1e-15)
    assert np.allclose(ref["base_shear"], a @ np.asarray(s["m"]), rtol=1e-12, atol=1e-12)
    assert np.all(ref["f"] == 0.0) and np.all(ref["z"] == 0.0)
    if not locked:
        # equilibrium of the whole building: sum m a = -(f + f_act) - c1 xd1 - k1 x1
        bs = -u_prev[:, 1] - s["c"][0] * ref["xd[1]"] - s["k"][0] * ref["x[1]"]
        assert np.allclose(ref["base_shear"], bs, rtol=0, atol=1e-10)


def test_lugre_steady_sliding_and_closed_form_z():
    """Damper alone at constant velocity: z(t) = (1 - exp(-a0 |xd| t)) sgn(xd)/a0, and the force
    tends to eq. (8): f = (s0a + s0b v) Fc/s0a sgn(xd) + (s2a + s2b v) xd."""
    p = pr.Plant(pr.default_params(damper_model=pr.DAMPER_LUGRE))
    a0 = p.s0a / p.Fc
    for xd, v in [(0.01, 0.0), (-0.02, 0.8), (0.005, 1.25)]:
        sol = solve_ivp(lambda t, d: [p.damper(0.0, xd, d, v)[1][0]], (0, 3.0), [0.0],
                        method="DOP853", rtol=1e-12, atol=1e-16, dense_output=True)
        for tt in (0.001, 0.01, 0.1):
            z_exact = (1 - math.exp(-a0 * abs(xd) * tt)) * math.copysign(1, xd) / a0
            assert sol.sol(tt)[0] == pytest.approx(z_exact, rel=1e-9)
        z_end = sol.y[0, -1]
        f_end, _ = p.damper(0.0, xd, [z_end], v)
        f8 = (p.s0a + p.s0b * v) * p.Fc / p.s0a * math.copysign(1, xd) + (p.s2a + p.s2b * v) * xd
        assert f_end == pytest.approx(f8, rel=1e-9)


def test_lugre_z_bound_in_building():
    """Eq. (7): |z(0)| <= Fc/s0a keeps |z| <= Fc/s0a."""
    t, ag, v, _ = inputs(3.0, seed=5)
    params = pr.default_params(damper_model=pr.DAMPER_LUGRE)
    ref = pr.simulate(params, t, 3.0 * ag, v)
    bound = params["Fc"] / params["sigma0a"]
    assert np.max(np.abs(ref["z"])) <= bound * (1 + 1e-9)
    assert np.max(np.abs(ref["z"])) > 0.3 * bound   # the test did exercise the damper


def test_boucwen_filter_and_bounds():
    """Bouc-Wen: u follows the first-order filter exactly (closed form under ZOH), z stays within
    (A/(gamma+beta))^(1/n), and f = c1 y' + k1 (x1 - x0) at rest = -k1 x0."""
    t, ag, v, _ = inputs(1.0, seed=7)
    v = pr.random_stepwise(t, -0.5, 3.0, seed=8)   # also exercises the clipping to [0, 2.25]
    params = pr.default_params(damper_model=pr.DAMPER_BOUCWEN)
    p = pr.Plant(params)
    s = p.initial_state()
    u = [0.0]
    zs = []
    for kk in range(t.size - 1):
        held = (ag[kk], p.clip_voltage(v[kk]), 0.0)
        sol = solve_ivp(p.rhs, (t[kk], t[kk + 1]), s, method="DOP853", rtol=1e-10, atol=1e-14, args=held)
        s = sol.y[:, -1]
        u.append(s[-1])
        zs.append(s[-2])
    vc = np.clip(v, 0.0, params["vMax"])
    u_exact = [0.0]
    e = math.exp(-params["bw_eta"] * H)
    for kk in range(t.size - 1):
        u_exact.append(vc[kk] + (u_exact[-1] - vc[kk]) * e)
    assert np.allclose(u, u_exact, rtol=1e-8, atol=1e-12)
    zmax = (params["bw_A"] / (params["bw_gamma"] + params["bw_beta"])) ** (1 / params["bw_n"])
    assert np.max(np.abs(zs)) <= zmax * (1 + 1e-8)
    f0, _ = p.damper(0.0, 0.0, [0.0, 0.0, 0.0], 0.0)
    assert f0 == pytest.approx(-params["bw_k1"] * params["bw_x0"])


def test_boucwen_locked_sees_no_motion():
    t, ag, v, _ = inputs(0.5, seed=9)
    params = pr.default_params(damper_model=pr.DAMPER_BOUCWEN, isolation_locked=True)
    ref = pr.simulate(params, t, ag, v)
    assert np.all(ref["x[1]"] == 0.0) and np.all(ref["z"] == 0.0)
    assert np.all(ref["f"] == -params["bw_k1"] * params["bw_x0"])


def test_voltage_is_clipped():
    t, ag, _, _ = inputs(1.0, seed=3)
    v = pr.random_stepwise(t, -1.0, 2.5, seed=4)
    params = pr.default_params(damper_model=pr.DAMPER_LUGRE)
    a = pr.simulate(params, t, ag, v)
    b = pr.simulate(params, t, ag, np.clip(v, 0.0, params["vMax"]))
    for name in pr.output_names(4):
        assert np.array_equal(a[name], b[name])


@pytest.mark.parametrize("model", [pr.DAMPER_LUGRE, pr.DAMPER_BOUCWEN])
def test_integrator_cross_check(model):
    """DOP853 at rtol 1e-10 against Radau at rtol 1e-12: the reference is converged far below the
    1e-6 acceptance level of the FMU comparison."""
    t, ag, v, _ = inputs(0.4, seed=21)
    ag = 4.0 * ag   # strong motion early on (the taper is short)
    params = pr.default_params(damper_model=model)
    a = pr.simulate(params, t, ag, v)
    b = pr.simulate(params, t, ag, v, method="Radau", rtol=1e-12, atol=1e-15)
    for name in pr.output_names(4):
        if np.any(b[name] != 0):
            err = rel_rms(a[name], b[name])
            print(f"{name}: {err:.2e}")
            assert err < 1e-8, name


def test_input_generators_and_csv(tmp_path):
    t = pr.time_grid(4.0, H)
    assert t[1000] == 1.0 and t.size == 4001
    ag = pr.band_limited_noise(t, f_max=20.0, rms=0.5, seed=1, taper=0.0)
    assert math.sqrt(np.mean(ag ** 2)) == pytest.approx(0.5, rel=1e-12)
    spec = np.abs(np.fft.rfft(ag)) ** 2
    freqs = np.fft.rfftfreq(t.size, H)
    assert spec[freqs > 20.0].sum() <= 1e-20 * spec.sum()
    ag2 = pr.band_limited_noise(t, rms=0.5, seed=1)
    assert ag2[0] == 0.0 and math.sqrt(np.mean(ag2 ** 2)) == pytest.approx(0.5, rel=1e-12)
    v = pr.random_stepwise(t, 0.0, 1.25, seed=2)
    assert v[0] == 0.0 and v.min() >= 0.0 and v.max() <= 1.25 and np.unique(v).size > 5
    sig = pr.make_input(t, ag2, v, f_act=np.zeros_like(t))
    path = pr.write_input_csv(tmp_path / "in.csv", sig)
    from fmpy.util import read_csv
    back = read_csv(path)
    assert back.dtype.names == ("time", "ag", "v", "f_act")
    for name in back.dtype.names:
        assert np.array_equal(back[name], sig[name])
