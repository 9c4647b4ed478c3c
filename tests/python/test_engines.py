"""The SSP archive in the two open-source co-simulation engines that install from PyPI: ecos 0.7.2
(ecospy, which needs Debian's libtbb12) and OSP libcosim 0.11.2 (libcosimpy 0.0.6), against FMPy
0.3.32 and the Rust master (issue 14).

The archive (`cosim ssp write`) is self-contained: a GroundMotion element (the study's
Kanai-Tajimi excitation, seed 1, 0.5 m/s2 RMS) drives plant.ag, and each component binds its part
of every case's parameter set (component-level `resources/case_X_COMPONENT.ssv`, the SSD's own
case first). What each engine does with it:

* ecos applies the parameter set named at `init(parameter_set="case_c")`;
* libcosim applies each component's first binding (its C API names no parameter set), so it runs
  the SSD's own case: SystemStructure.ssd (d), IdealActive.ssd (i), IdealSemiActive.ssd (j);
  for another SSD the test copies the archive with it as SystemStructure.ssd (as test_ssp.py);
* both are Jacobi masters: every FMU steps on the inputs of the previous communication point.
  FMPy's simulate_ssp too. The Rust master evaluates the controller at t_k (SPEC 4, Gauss-Seidel).

Asserted: the archive loads in both engines; every parameter of a case reaches the FMUs (read
back from the FMUs through each engine); ecos, libcosim and FMPy agree to 1e-9 of peak on
libcosim's grid (integer nanoseconds, 1 ms); case (c), whose voltage does not depend on the loop,
equals the Rust master to 1e-12; case (d) differs from the Rust master by the one-step feedback
delay of Jacobi stepping (measured below) with the feedthrough controller (`ssp write
--controller-variant feedthrough`). With the archive's default controller, the delayed one without direct feedthrough
(issue 14 point 4), ecos, FMPy and the Rust master give bit-identical results, and so do libcosim
and the Rust master on libcosim's grid (`cosim ssp run --time-grid nanoseconds`: t_k = k * 1e6 ns
converted as n / 1e9, doStep t_(k+1) - t_k). On the Rust master's exact grid (t_k = k h, every
step 1e-3) libcosim differs by 1.7e-9 of peak: its step sizes come from integer nanoseconds, and a
Jacobi master written here (FMPy's FMU2Slave) on libcosim's time points equals libcosim bit for
bit.

Measured: ecos and FMPy bit-identical (cases c, d); libcosim vs ecos 2.8e-11 of peak at most
(a[1], case d), the plant's outputs only (libcosim's observer reads the plant's inputs after its
next transfer).
"""

from __future__ import annotations

import zipfile
from xml.etree import ElementTree

import numpy as np
import pytest

import ecospy  # noqa: E402  (requirements.txt; libtbb12 from scripts/setup-system.sh)
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402

from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.ssp.simulation import simulate_ssp  # noqa: E402
from fmpy.ssp.ssd import read_ssv  # noqa: E402

from cosim_fmpy import archive_for, cosim_ssp, write_archive  # noqa: E402

H = 1e-3
H_NS = 1_000_000
DURATION = 5.0  # the Kanai-Tajimi excitation needs > 4 s (2 s ramps)
STEPS = round(DURATION / H)
NS_SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
# What is compared: the plant's outputs and the voltage it gets.
PLANT = ["x[1]", "x[4]", "xd[1]", "a[1]", "a[4]", "f", "base_shear", "ag", "v"]
TOL_JACOBI = 1e-9       # ecos, libcosim and FMPy: the same stepping (measured: bit-identical)
TOL_CASE_C = 1e-12      # v does not depend on the loop: every master the same
# Case (d), Jacobi engines against the Rust master's SPEC 4 order: the one-step delay of the
# voltage. Measured on this motion (5 s): a[1] 2.8e-2 of peak, f 7.3e-3, base_shear 6.4e-3,
# xd[1] 2.5e-3, x[1] 1.4e-4, a[4] 2.0e-5.
TOL_CASE_D = 5e-2
# The delayed controller (no feedthrough): ecos, FMPy and the Rust master measured bit-identical
# (cases d, i), and libcosim and the Rust master with --time-grid nanoseconds bit-identical too
# (cases d, i: 0 in every plant output compared). libcosim passes doStep the step as the
# difference of two time points converted from integer nanoseconds, which differs from 1e-3 in the
# last bits at 4992 of the 5000 steps (libcosim's time.hpp, to_double_duration); against the Rust
# master on its exact grid libcosim is 1.7e-9 of peak off (a[1], case d; xd[1] 6.0e-10, f 4.2e-10,
# x[1] 6.8e-11), 2.6e-14 in case (i): the adaptive voltage law's switching carries the last bits
# further than in the feedthrough archive (2.8e-11 there).
TOL_DELAYED = 1e-9

log_output_level(CosimLogLevel.WARNING)


cosim = cosim_ssp


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    # The feedthrough controller (SPEC 4 order): what the tests below up to the delayed ones
    # measured.
    return write_archive(tmp_path_factory, "engines",
                         ("IsolatedStructure.fmu", "MRDamperController.fmu", "GroundMotion.fmu"),
                         "--controller-variant", "feedthrough", "--stop-time", str(DURATION))


@pytest.fixture(scope="module")
def delayed(tmp_path_factory):
    """The archive as `cosim ssp write` writes it by default: the delayed controller
    (MRDamperControllerDelayed.fmu, no direct feedthrough; issue 14 point 4)."""
    archive = write_archive(tmp_path_factory, "engines-delayed", (), "--stop-time", str(DURATION))
    with zipfile.ZipFile(archive["ssp"]) as z, z.open("resources/MRDamperController.fmu") as f:
        with zipfile.ZipFile(f) as ctrl:
            assert "resources/computation_delay.txt" in ctrl.namelist()
    return archive


def case_ssd(case: str) -> str:
    return {"i": "IdealActive.ssd", "j": "IdealSemiActive.ssd"}.get(case, "SystemStructure.ssd")


def case_parameters(work, case: str) -> dict:
    """(component, name) -> (type, value) of the case's component-level parameter sets."""
    out = {}
    with zipfile.ZipFile(work["ssp"]) as z:
        for comp in ("ground", "plant", "ctrl"):
            root = ElementTree.fromstring(z.read(f"resources/case_{case}_{comp}.ssv"))
            assert root.get("name") == f"case_{case}"
            for p in root.iter(f"{NS_SSV}Parameter"):
                (v,) = list(p)
                out[(comp, p.get("name"))] = (v.tag.replace(NS_SSV, ""), v.get("value"))
    return out


def expected(ty: str, text: str):
    return {"Real": float, "Integer": int, "Boolean": lambda s: s in ("true", "1")}[ty](text)


# ---------------------------------------------------------------------------------------------
# The engines, driven step by step on the 1 ms grid; row k holds the values at t_k = k h.
# ---------------------------------------------------------------------------------------------

def ecos_run(work, case: str, steps: int = STEPS):
    sim = ecospy.EcosSimulation(ssp_path=str(archive_for(work, case_ssd(case))), step_size=H)
    sim.init(parameter_set=f"case_{case}")
    params = {k: (sim.get_real if t == "Real" else sim.get_integer if t == "Integer" else sim.get_bool)(
        f"{k[0]}::{k[1]}") for k, (t, _) in case_parameters(work, case).items()}
    rows = []
    for _ in range(steps + 1):
        rows.append([sim.get_real(f"plant::{n}") for n in PLANT])
        if len(rows) <= steps:
            sim.step(1)
    sim.terminate()
    return params, np.array(rows)


def libcosim_run(work, case: str, steps: int = STEPS):
    ex = CosimExecution.from_ssp_file(str(archive_for(work, case_ssd(case))), step_size=H_NS)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    idx = {s.name.decode(): s.index for s in ex.slave_infos()}
    vrs = {c: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for c, i in idx.items()}
    plant = [vrs["plant"][n] for n in PLANT]
    rows = []
    ex.step(1)  # initializes; the values observed are those at t_1
    params = {}
    for (comp, name), (ty, _) in case_parameters(work, case).items():
        get = {"Real": obs.last_real_values, "Integer": obs.last_integer_values,
               "Boolean": obs.last_boolean_values}[ty]
        params[(comp, name)] = get(idx[comp], [vrs[comp][name]])[0]
    rows.append(obs.last_real_values(idx["plant"], plant))
    for _ in range(steps - 1):
        ex.step(1)
        rows.append(obs.last_real_values(idx["plant"], plant))
    return params, np.vstack([np.full(len(PLANT), np.nan), np.array(rows)])


_cache: dict = {}


def cached(name, fn, *args):
    if (name, args[1:]) not in _cache:
        _cache[(name, args[1:])] = fn(*args)
    return _cache[(name, args[1:])]


def fmpy_run(work, case: str) -> np.ndarray:
    """FMPy's simulate_ssp with the system-level set (it applies no bindings); its row k is after
    the step from t_k, so it is returned shifted to the grid (row k + 1 = t_(k+1))."""
    ssp = archive_for(work, case_ssd(case))
    ps = read_ssv(str(ssp), resource=f"resources/case_{case}.ssv")
    for p in ps.parameters:  # FMPy sets a Boolean as (string != 0.0): give it numbers
        if p.type == "Boolean":
            p.value = {"true": 1.0, "1": 1.0, "false": 0.0, "0": 0.0}[p.value.strip()]
    r = simulate_ssp(str(ssp), start_time=0.0, stop_time=DURATION, step_size=H, parameter_set=ps)
    rows = np.array([[r[f"plant.{n}"][k] for n in PLANT] for k in range(len(r))])
    return np.vstack([np.full(len(PLANT), np.nan), rows])


def rust_run(work, case: str, time_grid: str = "exact") -> np.ndarray:
    """`cosim ssp run` of the case; time_grid "nanoseconds" steps on libcosim's time points."""
    out = work["dir"] / f"rust_{case}_{time_grid}.csv"
    # The archive as it is: its GroundMotion element gives the motion, at its sampleStep H.
    cosim("run", str(work["ssp"]), "--cases", case, "--time-grid", time_grid, "--out", str(out))
    r = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    # The voltage the plant gets is the controller's v (the record has it as ctrl.v).
    cols = [r[f"plant.{n}"] if f"plant.{n}" in r.dtype.names else r[f"ctrl.{n}"] for n in PLANT]
    return np.array(cols).T


def rel_peak(a: np.ndarray, b: np.ndarray, first: int) -> dict:
    """max |a - b| / max |b| per column of PLANT, over the rows both have from row `first` on."""
    n = min(len(a), len(b))
    a, b = a[first:n], b[first:n]
    return {n: float(np.max(np.abs(a[:, i] - b[:, i])) / max(np.max(np.abs(b[:, i])), 1e-300))
            for i, n in enumerate(PLANT)}


# ---------------------------------------------------------------------------------------------

def test_the_archive_loads_in_both_engines(work):
    sim = ecospy.EcosSimulation(ssp_path=str(work["ssp"]), step_size=H)
    sim.init(parameter_set="case_d")
    sim.step(10)
    assert abs(sim.get_time() - 10 * H) < 1e-12
    sim.terminate()
    ex = CosimExecution.from_ssp_file(str(work["ssp"]), step_size=H_NS)
    assert sorted(s.name.decode() for s in ex.slave_infos()) == ["ctrl", "ground", "plant"]
    assert ex.step(10)


@pytest.mark.parametrize("case", list("abcdefghij"))
def test_each_case_reaches_the_fmus_in_ecos(work, case):
    params, rows = cached("ecos", ecos_run, work, case, 50)
    want = case_parameters(work, case)
    assert ("ctrl", "forceLaw") in want and ("ground", "motion") in want
    wrong = {k: (params[k], v) for k, (t, v) in want.items() if params[k] != expected(t, v)}
    assert not wrong, wrong
    assert np.max(np.abs(rows[:, PLANT.index("ag")])) > 0  # GroundMotion drives the plant


@pytest.mark.parametrize("case", ["d", "i", "j"])
def test_the_bound_cases_reach_the_fmus_in_libcosim(work, case):
    params, rows = cached("libcosim", libcosim_run, work, case, 50)
    want = case_parameters(work, case)
    wrong = {k: (params[k], v) for k, (t, v) in want.items() if params[k] != expected(t, v)}
    assert not wrong, wrong
    assert np.nanmax(np.abs(rows[:, PLANT.index("ag")])) > 0


@pytest.mark.parametrize("case", ["d", "i"])
def test_ecos_libcosim_and_fmpy_agree_on_the_grid(work, case):
    """The three Jacobi masters (FMPy on case (d) only: it steps in Python, slowly)."""
    _, e = cached("ecos", ecos_run, work, case)
    if case == "d":
        f = cached("fmpy", fmpy_run, work, case)
        d = rel_peak(f, e, 1)
        print(f"case ({case}), FMPy vs ecos, max|diff|/peak:", {k: f"{v:.1e}" for k, v in d.items()})
        assert max(d.values()) <= TOL_JACOBI, d
    if case in "dij":
        _, lc = cached("libcosim", libcosim_run, work, case)
        d = rel_peak(lc, e, 1)
        # libcosim's observer reads the plant's inputs after its next transfer (one row late).
        d.pop("ag"), d.pop("v")
        print(f"case ({case}), libcosim vs ecos, max|diff|/peak:", {k: f"{v:.1e}" for k, v in d.items()})
        assert max(d.values()) <= TOL_JACOBI, d


def test_case_c_every_engine_equals_the_rust_master(work):
    r = rust_run(work, "c")
    _, e = cached("ecos", ecos_run, work, "c")
    n = min(len(r), len(e))
    assert np.array_equal(e[:n, PLANT.index("ag")], r[:n, PLANT.index("ag")])  # the same motion
    assert np.max(np.abs(r[:, PLANT.index("x[1]")])) > 1e-4
    d = rel_peak(e, r, 0)
    d.pop("v")  # 0 in both (passive-off)
    assert max(d.values()) <= TOL_CASE_C, d


def test_case_d_the_jacobi_engines_lag_the_rust_master_by_one_step_of_feedback(work):
    r = rust_run(work, "d")
    _, e = cached("ecos", ecos_run, work, "d")
    d = rel_peak(e, r, 0)
    print("case (d), ecos vs Rust master, max|diff|/peak:", {k: f"{v:.2e}" for k, v in d.items()})
    assert d["ag"] == 0.0
    # The delay is there (else the docstring is stale): pointwise, v differs by a third of its
    # peak where the command switches; the plant's outputs by a few percent at most.
    assert d.pop("v") > 1e-2
    assert max(d.values()) <= TOL_CASE_D, d


@pytest.mark.parametrize("case", ["d", "i"])
def test_with_the_delayed_controller_every_engine_gives_the_same_answer(delayed, case):
    """Issue 14 points 4-5: no feedthrough, so the Jacobi engines and the Rust master's SPEC 4
    order give the controller the same inputs at every point; libcosim on the same time grid
    (the Rust master with --time-grid nanoseconds)."""
    r = rust_run(delayed, case)
    _, e = cached("ecos-delayed", ecos_run, delayed, case)
    d = rel_peak(e, r, 0)
    print(f"case ({case}), delayed, ecos vs Rust master, max|diff|/peak:",
          {k: f"{v:.1e}" for k, v in d.items()})
    assert np.max(np.abs(r[:, PLANT.index("x[1]")])) > 1e-4
    assert max(d.values()) <= TOL_DELAYED, d
    if case == "d":
        f = cached("fmpy-delayed", fmpy_run, delayed, case)
        d = rel_peak(f, r, 1)
        print(f"case ({case}), delayed, FMPy vs Rust master:", {k: f"{v:.1e}" for k, v in d.items()})
        assert max(d.values()) <= TOL_DELAYED, d
    # libcosim against the Rust master on libcosim's grid (integer nanoseconds).
    rn = rust_run(delayed, case, "nanoseconds")
    _, lc = cached("libcosim-delayed", libcosim_run, delayed, case)
    d = rel_peak(lc, rn, 1)
    d.pop("ag"), d.pop("v")  # libcosim's observer reads the plant's inputs one row late
    print(f"case ({case}), delayed, libcosim vs Rust master --time-grid nanoseconds:",
          {k: f"{v:.1e}" for k, v in d.items()})
    assert max(d.values()) <= TOL_DELAYED, d
    # The grid is what closes the gap: on the exact grid libcosim differs (else the option and
    # the docstring are stale).
    d = rel_peak(lc, r, 1)
    d.pop("ag"), d.pop("v")
    print(f"case ({case}), delayed, libcosim vs Rust master on its exact grid:",
          {k: f"{v:.1e}" for k, v in d.items()})
    assert max(d.values()) > 0.0, d


NS_SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"


def libcosim_grid(steps: int = STEPS) -> list[float]:
    """libcosim's communication points as the FMUs see them: integer nanoseconds converted to
    seconds (n / 1e9, libcosim's to_double_time_point); its step is the difference of two."""
    return [float(k * H_NS) / 1e9 for k in range(steps + 1)]


def jacobi_run(work, case: str, grid: list[float]) -> np.ndarray:
    """A Jacobi master written here on FMPy's FMU2Slave: at each point every input from the
    outputs there, then every FMU steps from grid[k] by grid[k+1] - grid[k]; rows at grid[k]."""
    d = work["dir"] / f"jacobi_{case}"
    with zipfile.ZipFile(archive_for(work, case_ssd(case))) as z:
        z.extractall(d)
    ssd = ElementTree.parse(d / "SystemStructure.ssd").getroot()
    fmus = {}
    for c in ssd.iter(NS_SSD + "Component"):
        md = read_model_description(str(d / c.get("source")))
        slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(d / c.get("source"))),
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=c.get("name"))
        fmus[c.get("name")] = (slave, {v.name: v.valueReference for v in md.modelVariables})
    conns = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
             for c in ssd.iter(NS_SSD + "Connection")]
    for comp, (slave, vr) in fmus.items():
        slave.instantiate()
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
    for (comp, name), (ty, text) in case_parameters(work, case).items():
        slave, vr = fmus[comp]
        set_value = {"Real": slave.setReal, "Integer": slave.setInteger, "Boolean": slave.setBoolean}[ty]
        set_value([vr[name]], [expected(ty, text)])
    for slave, _ in fmus.values():
        slave.exitInitializationMode()
    plant, pvr = fmus["plant"]
    rows = []
    for k, t in enumerate(grid):
        rows.append(plant.getReal([pvr[n] for n in PLANT]))
        if k + 1 == len(grid):
            break
        values = [(e, ec, fmus[s][0].getReal([fmus[s][1][sc]])[0]) for s, sc, e, ec in conns]
        for e, ec, x in values:
            fmus[e][0].setReal([fmus[e][1][ec]], [x])
        for slave, _ in fmus.values():
            slave.doStep(currentCommunicationPoint=t, communicationStepSize=grid[k + 1] - t)
    for slave, _ in fmus.values():
        slave.terminate()
        slave.freeInstance()
    return np.array(rows)


def test_on_libcosims_grid_a_jacobi_master_equals_libcosim(delayed):
    """What libcosim's 1.7e-9 against the Rust master's exact grid is: its grid. A Jacobi master
    stepping the delayed archive's FMUs on libcosim's time points equals libcosim bit for bit
    (measured: 0 in every plant output), as the Rust master with --time-grid nanoseconds does."""
    b = jacobi_run(delayed, "d", libcosim_grid())
    _, lc = cached("libcosim-delayed", libcosim_run, delayed, "d")
    d = rel_peak(b, lc, 1)
    d.pop("ag"), d.pop("v")  # libcosim's observer reads the plant's inputs one row late
    print("case (d), delayed, Jacobi on libcosim's grid vs libcosim:", {k: f"{v:.1e}" for k, v in d.items()})
    assert max(d.values()) <= 1e-12, d
    steps = np.diff(libcosim_grid())
    assert np.count_nonzero(steps != H) > STEPS // 2  # the steps are not all 1e-3 in the last bits
