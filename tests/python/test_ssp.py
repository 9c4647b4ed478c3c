"""The SSP 1.0 archive of the coupled system (docs/ssp.md), run by FMPy and by the Rust master.

The archive is written by `cosim ssp write` from the packed
FMUs in target/fmu. The same archive is then run

* by the Rust master (`cosim ssp run --cases X`, SPEC 4 order through master::ssp::run_archive),
  on the archive's own ground motion (its GroundMotion element as the case binds it: Kanai-Tajimi,
  seed 1, 0.5 m/s2 RMS over the stop time; it starts at ag(0) = 0), and
* by `fmpy.ssp.simulation.simulate_ssp`, whose GroundMotion element drives plant.ag.

What FMPy 0.3.32's simulate_ssp does, and how the comparison accounts for it:

1. Parameter bindings in the SSD are parsed (and validated) but not applied: the parameter set
   must be passed as `parameter_set=`. We pass the archive's own .ssv, read with fmpy's read_ssv.
2. Boolean parameters are set as `value != 0.0` with `value` the string from the .ssv, so
   "false" becomes true (isolationLocked would lock the isolation layer). The test converts the
   Boolean values of the parameter set to 1.0 / 0.0 before passing it.
3. Jacobi stepping: at each t_k every FMU gets its inputs from the connector values, steps, and
   its outputs are read; only then are the connections applied. So a value crosses a connection
   one step late, and FMPy's row "t_k" holds the values after the step, at t_(k+1).
   - ground.ag reaches plant.ag as every connection does: after the step from t_k the plant gets
     ag(t_(k+1)), the sample it needs there; over the first step plant.ag is its start value 0.0
     in FMPy, hence a motion that starts at ag(0) = 0 (Kanai-Tajimi's envelope).
   - FMPy row k is compared with Rust row k + 1.
   - In the loop, the controller's v applied over [t_k, t_(k+1)] was computed from the plant's
     outputs at t_(k-1), not t_k as in SPEC 4: a one-step delay in the feedback that no
     component order or input shift can remove. Where the controller output is constant
     (case (c), v = 0) the two runs are bit-identical; where it feeds back, they differ by what
     one step of delay does, and the tolerances below are the measured difference with margin.
   - The controller outputs that depend on its inputs (f_hat, z_hat, eps, ...) are read by FMPy
     after doStep, before the new inputs are set, so they are not compared in case (c).
4. Only SystemStructure.ssd is read; for the variant IdealActive.ssd (case (i)) the test copies
   the archive with that SSD as SystemStructure.ssd.

Also checked: every .ssd and .ssv of the archive against the SSP 1.0 XSDs that FMPy ships
(fmpy/ssp/schema).
"""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
import pytest

import fmpy.ssp
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd, read_ssv

from cosim_fmpy import archive_for, cosim_ssp, write_archive
H = 1e-3
DURATION = 5.0
SCHEMA = Path(fmpy.ssp.__file__).parent / "schema"

# Case (c): no feedback through the controller, so plant and controller-input columns must agree
# to rounding (measured: bit-identical).
TOL_EXACT = 1e-12
# Case (d): max |FMPy - Rust| / max |Rust| per plant output. Measured on the archive's
# Kanai-Tajimi motion (5 s): a[1] 2.8e-2, f 7.3e-3, base_shear 6.4e-3, xd[1] 2.5e-3,
# x[1] 1.4e-4, upper floors < 2e-5.
TOL_D_PEAK = 5e-2
# ... the SPEC 5 figures (RMS floor accelerations, peak/RMS x1, peak base shear); the RMS of the
# applied voltage: measured 4.6 % (0.072 vs 0.075 V RMS: on this motion the command is small and
# switches often, so the delayed command shows).
TOL_D_FIGURE = 1e-4
TOL_D_RMS_V = 1e-1
# Case (i), ideal active force f_d fed back one step late: max/peak measured up to 2.7e-2
# (a[1]), 0.4-1.3e-2 elsewhere; figures within 5.3e-3; RMS of f_act within 0.09 %.
TOL_I_PEAK = 6e-2
TOL_I_FIGURE = 2e-2
INPUTS = ("plant.ag", "plant.v", "plant.f_act")

run_example = cosim_ssp


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    # The feedthrough controller: this file measures what Jacobi stepping does to the SPEC 4 loop
    # (the default archive's delayed controller gives every master the same answer:
    # test_engines.py).
    return write_archive(tmp_path_factory, "ssp", ("IsolatedStructure.fmu", "MRDamperController.fmu"),
                         "--controller-variant", "feedthrough", "--stop-time", str(DURATION))


_rust: dict = {}
_fmpy: dict = {}


def rust_run(work, case: str) -> np.ndarray:
    if case not in _rust:
        out = work["dir"] / f"rust_{case}.csv"
        # The archive as it is: its GroundMotion element gives the motion, at its sampleStep H.
        run_example("run", str(work["ssp"]), "--cases", case, "--out", str(out))
        _rust[case] = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    return _rust[case]


def fmpy_run(work, case: str, ssd: str = "SystemStructure.ssd") -> np.ndarray:
    if case not in _fmpy:
        ssp = archive_for(work, ssd)
        ps = read_ssv(str(ssp), resource=f"resources/case_{case}.ssv")  # validates against the XSD
        for p in ps.parameters:  # FMPy sets a Boolean as (string != 0.0): give it numbers
            if p.type == "Boolean":
                p.value = {"true": 1.0, "1": 1.0, "false": 0.0, "0": 0.0}[p.value.strip()]
        _fmpy[case] = simulate_ssp(str(ssp), start_time=0.0, stop_time=DURATION, step_size=H,
                                   parameter_set=ps)
    return _fmpy[case]


def aligned(work, case: str, ssd: str = "SystemStructure.ssd"):
    r, f = rust_run(work, case), fmpy_run(work, case, ssd)
    n = min(len(f), len(r) - 1)
    assert n >= round(DURATION / H) - 1, (len(f), len(r))
    # FMPy row k holds the values after the step from t_k: Rust row k + 1.
    assert np.allclose(f["time"][:n] + H, r["time"][1:n + 1], atol=1e-9)
    return r[1:n + 1], f[:n]


def rel_peak(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))


def plant_columns(f: np.ndarray, r: np.ndarray) -> list[str]:
    return [c for c in f.dtype.names if c.startswith("plant.") and c in r.dtype.names]


def plant_outputs(f: np.ndarray, r: np.ndarray) -> list[str]:
    cols = [c for c in plant_columns(f, r) if c not in INPUTS and np.max(np.abs(r[c])) > 0]
    assert {"plant.x[1]", "plant.a[4]", "plant.base_shear"} <= set(cols)
    assert np.array_equal(f["plant.ag"], r["plant.ag"])  # the same ground motion
    return cols


def figures(rec: np.ndarray, n: int = 4) -> dict:
    rms = lambda x: float(np.sqrt(np.mean(x ** 2)))  # noqa: E731
    fig = {f"rms_a{i}": rms(rec[f"plant.a[{i}]"]) for i in range(1, n + 1)}
    fig.update(peak_x1=float(np.max(np.abs(rec["plant.x[1]"]))), rms_x1=rms(rec["plant.x[1]"]),
               peak_base_shear=float(np.max(np.abs(rec["plant.base_shear"]))))
    return fig


def test_archive_validates_against_the_ssp_schemas(work):
    from lxml import etree
    ssd_schema = etree.XMLSchema(file=str(SCHEMA / "SystemStructureDescription.xsd"))
    ssv_schema = etree.XMLSchema(file=str(SCHEMA / "SystemStructureParameterValues.xsd"))
    with zipfile.ZipFile(work["ssp"]) as z:
        names = z.namelist()
        assert {"SystemStructure.ssd", "IdealActive.ssd", "IdealSemiActive.ssd",
                "resources/IsolatedStructure.fmu", "resources/MRDamperController.fmu",
                "resources/GroundMotion.fmu"} <= set(names)
        assert {f"resources/case_{c}.ssv" for c in "abcdefghij"} <= set(names)
        for name in names:
            schema = ssd_schema if name.endswith(".ssd") else ssv_schema if name.endswith(".ssv") else None
            if schema is not None:
                doc = etree.fromstring(z.read(name))
                assert schema.validate(doc), f"{name}: {schema.error_log}"


def test_fmpy_reads_the_system(work):
    ssd = read_ssd(str(work["ssp"]))  # validates SystemStructure.ssd and the bound .ssv
    comps = {c.name: c.source for c in ssd.system.elements}
    assert comps == {"plant": "resources/IsolatedStructure.fmu", "ctrl": "resources/MRDamperController.fmu",
                     "ground": "resources/GroundMotion.fmu"}
    assert not ssd.system.parameterBindings  # component-level only (issue 14)
    for c in ssd.system.elements:  # each binds its part of every case, case (d) first
        sources = [b.source for b in c.parameterBindings]
        assert sources[0] == f"resources/case_d_{c.name}.ssv" and len(sources) == 8, sources
    got = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections}
    want = {("ground", "ag", "plant", "ag"), ("ctrl", "v", "plant", "v"), ("plant", "f", "ctrl", "f_meas")}
    # x[i], xd[i] (full-state feedback) and a[i] (the Kalman filter's measurements, SPEC 7)
    want |= {("plant", f"{s}[{i}]", "ctrl", f"{s}[{i}]") for s in ("x", "xd", "a") for i in range(1, 5)}
    assert got == want  # SPEC 4


def test_case_c_fmpy_equals_rust_master(work):
    r, f = aligned(work, "c")
    cols = plant_columns(f, r) + [c for c in f.dtype.names if c.startswith("ctrl.") and c in r.dtype.names
                                  and c.split(".", 1)[1].split("[")[0] in ("x", "xd", "f_meas", "v", "f_d", "f_sa", "c_d")]
    assert "plant.a[4]" in cols and "ctrl.f_meas" in cols and "ctrl.v" in cols
    assert np.max(np.abs(r["plant.x[1]"])) > 1e-4  # the isolation layer moves (not locked)
    bad = {c: rel_peak(f[c], r[c]) for c in cols if np.max(np.abs(f[c] - r[c])) > TOL_EXACT * max(np.max(np.abs(r[c])), 1e-300)}
    assert not bad, f"case (c) differs beyond rounding: {bad}"


def test_case_d_fmpy_within_tolerance(work):
    r, f = aligned(work, "d")
    diffs = {c: rel_peak(f[c], r[c]) for c in plant_outputs(f, r)}
    assert max(diffs.values()) <= TOL_D_PEAK, diffs
    rms = lambda x: float(np.sqrt(np.mean(x ** 2)))  # noqa: E731
    assert abs(rms(f["plant.v"]) - rms(r["plant.v"])) <= TOL_D_RMS_V * rms(r["plant.v"])
    # The one-step feedback delay of FMPy's Jacobi stepping is there (else the doc is stale).
    assert rel_peak(f["plant.v"], r["plant.v"]) > 1e-3
    fr, ff = figures(r), figures(f)
    for k in fr:
        assert abs(ff[k] - fr[k]) <= TOL_D_FIGURE * abs(fr[k]), (k, ff[k], fr[k])


def test_case_i_variant_ssd_fmpy_within_tolerance(work):
    r, f = aligned(work, "i", "IdealActive.ssd")
    assert np.max(np.abs(r["plant.f_act"])) > 1.0 and np.max(np.abs(r["plant.f"])) == 0.0
    diffs = {c: rel_peak(f[c], r[c]) for c in plant_outputs(f, r) + ["plant.f_act"]}
    assert max(diffs.values()) <= TOL_I_PEAK, diffs
    fr, ff = figures(r), figures(f)
    for k in fr:
        assert abs(ff[k] - fr[k]) <= TOL_I_FIGURE * abs(fr[k]), (k, ff[k], fr[k])
