"""MRDamperController.fmu (4 and 10 stories) through fmpy, against SciPy / python-control.

At t = 0 the W1 filter state is zero, so for any inputs x, xd set at the first communication point
the controller's c_d must equal eq. (27) with (29)-(30) evaluated with SciPy's Riccati solution at
x_s = [x; xd; 0]; gamma_min must equal python-control's H-infinity norm; and the adaptive inverse
(31) with the Table I initial estimates (z_hat = 0 at the start) must give the voltage computed
here. The reference matrices are built from m, k, c alone (test_hinf_design.reference_plant).
"""

from pathlib import Path

import control
import numpy as np
import pytest
import scipy.linalg as sl
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from test_hinf_design import load_structure, reference_plant

REPO = Path(__file__).resolve().parents[2]
FMUS = {"four_story_lab": REPO / "target/fmu/MRDamperController.fmu",
        "ten_story_lab": REPO / "target/fmu/MRDamperController10.fmu"}
RHO, M0 = 0.3, 0.5


class Controller:
    def __init__(self, path, params):
        if not path.is_file():
            pytest.fail(f"{path} is missing: run `cargo run --release -p packer`", pytrace=False)
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.dir = extract(str(path))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="ctrl")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for name, value in params.items():
            if isinstance(value, bool):
                self.fmu.setBoolean([self.vr[name]], [value])
            elif isinstance(value, int):
                self.fmu.setInteger([self.vr[name]], [value])
            else:
                self.fmu.setReal([self.vr[name]], [value])
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set(self, **values):
        names = list(values)
        self.fmu.setReal([self.vr[n] for n in names], [values[n] for n in names])

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.fixture(params=list(FMUS))
def structure(request):
    return request.param


def test_gamma_min_and_c_d_match_scipy(structure):
    m, k, c = load_structure(structure)
    n = len(m)
    ctrl = Controller(FMUS[structure], {"rho": RHO, "m0": M0, "forceLaw": 1, "voltageLaw": 1})
    gamma_min, gamma = ctrl.get("gamma_min", "gamma_used")
    ref = reference_plant(m, k, c, 20.0)
    A, b1, C11 = ref["A"], ref["b1"][:, None], ref["C11"]
    eps = 1e-6 * np.linalg.norm(C11.T @ C11, 2)
    Ce = np.vstack([C11, np.sqrt(eps) * np.eye(len(A))])
    p = Ce.shape[0]
    G = control.ss(A, np.hstack([b1, np.zeros((len(A), p - 1))]), Ce, np.zeros((p, p)))
    g_ref = control.system_norm(G, p="inf", tol=1e-10, method="scipy")
    print(f"\n{structure}: gamma_min FMU {gamma_min:.10g}, python-control {g_ref:.10g}")
    assert gamma_min == pytest.approx(g_ref, rel=1e-4)
    assert gamma == pytest.approx(1.2 * gamma_min, rel=1e-12)
    P = sl.solve_continuous_are(A, b1, C11.T @ C11 + eps * np.eye(len(A)), np.array([[-gamma**2]]))

    rng = np.random.default_rng(3)
    worst = 0.0
    for _ in range(20):
        x = rng.normal(0, 2e-3, n)
        xd = rng.normal(0, 2e-2, n)
        ctrl.set(**{f"x[{i + 1}]": x[i] for i in range(n)}, **{f"xd[{i + 1}]": xd[i] for i in range(n)})
        c_d, f_d, f_sa = ctrl.get("c_d", "f_d", "f_sa")
        xs = np.concatenate([x, xd, np.zeros(ref["nw"])])
        b2 = np.zeros(len(xs))
        b2[n] = -xd[0] / m[0]
        z = C11 @ xs
        c_ref = -(1 / RHO**2) * (1 + M0 * z @ z) * (b2 @ P @ xs)
        worst = max(worst, abs(c_d - c_ref) / abs(c_ref))
        assert f_d == pytest.approx(c_d * xd[0], rel=1e-14)
        assert f_sa == (f_d if f_d * xd[0] >= 0 else 0.0)
    print(f"{structure}: max relative |c_d(FMU) - c_d(SciPy P)| over 20 random states: {worst:.2e}")
    assert worst < 1e-8
    ctrl.close()


def test_adaptive_inverse_voltage_at_the_start_matches_eq_31():
    ctrl = Controller(FMUS["four_story_lab"], {"rho": RHO, "forceLaw": 1, "voltageLaw": 1})
    s1, s2a, s2b, vmax, delta = 36.2, 10.2, 5.95, 1.25, 0.1   # Table I initial values, defaults
    rng = np.random.default_rng(5)
    hits = {"inside": 0, "clipped": 0}
    for _ in range(40):
        xd = rng.normal(0, 3e-2, 4)
        ctrl.set(**{f"xd[{i + 1}]": xd[i] for i in range(4)}, **{f"x[{i + 1}]": 1e-3 * rng.normal() for i in range(4)})
        f_d, v, z_hat = ctrl.get("f_d", "v", "z_hat")
        assert z_hat == 0.0                        # no sample taken yet
        rho1 = s2b * xd[0]                         # s0b z_hat + s2b x1', z_hat = 0
        rho2 = rho1 if abs(rho1) > delta else delta
        v_ref = min(max((f_d - (s1 + s2a) * xd[0]) / rho2, 0.0), vmax)
        assert v == pytest.approx(v_ref, rel=1e-12, abs=1e-15)
        hits["inside" if 0 < v_ref < vmax else "clipped"] += 1
    assert hits["inside"] > 0 and hits["clipped"] > 0, hits
    ctrl.close()
