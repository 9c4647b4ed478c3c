"""Shared helpers of the Python checks of the Rust co-simulation master (`cosim study`).

* `run_study` runs `cosim study` (through `cargo run`, or the binary named by $COSIM_BIN) on the
  FMUs in target/fmu and returns its output folder.
* `read_record` reads a case CSV written by the master exactly: every value goes through Python's
  float(), and the master prints f64 with Rust's shortest round-trip `Display`, so the values read
  back are the master's own bits.
* `FmpyLoop` is a second, independent co-simulation master written on fmpy's FMU2Slave: both
  FMUs in this process, the order of SPEC section 4 (set ag; plant outputs -> controller inputs;
  controller output -> plant input; record; doStep plant; doStep controller).
* `CASES` is the study of SPEC section 5 written down again from the SPEC (section 3 parameter
  names), not imported from the Rust code.

A missing FMU is a test FAILURE that says to run the packer, never a skip.
"""

from __future__ import annotations

import os
import shlex
import shutil
import subprocess
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("PLANT_FMU_DIR", REPO / "target" / "fmu"))
PLANT_FMU = FMU_DIR / "IsolatedStructure.fmu"
CTRL_FMU = FMU_DIR / "MRDamperController.fmu"
N_STORIES = 4
H = 1e-3
V_MAX = 1.25  # SPEC 1: the LuGre damper's vMax (controller and plant default)


def require_fmus() -> None:
    missing = [str(p) for p in (PLANT_FMU, CTRL_FMU) if not p.is_file()]
    if missing:
        pytest.fail(f"FMU not found: {', '.join(missing)} (build them with "
                    "`cargo run --release -q -p packer`)", pytrace=False)


# ---------------------------------------------------------------------------------------------
# The study cases (SPEC 5), configured only through the FMU parameters of SPEC 3.

@dataclass(frozen=True)
class CaseDef:
    plant: dict            # name -> value (int: Integer/Enumeration, bool: Boolean, float: Real)
    ctrl: dict
    to_plant: str = "v"    # controller output -> plant input: "v" -> v, else "f_d"/"f_sa" -> f_act


def _iso(damper: int) -> dict:
    return {"damperModel": damper, "isolationLocked": False}


CASES = {
    "a": CaseDef({"damperModel": 0, "isolationLocked": True}, {"forceLaw": 0, "voltageLaw": 0}),
    "b": CaseDef(_iso(0), {"forceLaw": 0, "voltageLaw": 0}),
    "c": CaseDef(_iso(1), {"forceLaw": 0, "voltageLaw": 0, "vConst": 0.0}),
    "d": CaseDef(_iso(1), {"forceLaw": 1, "voltageLaw": 1}),
    "e": CaseDef(_iso(1), {"forceLaw": 0, "voltageLaw": 0, "vConst": V_MAX}),
    "f": CaseDef(_iso(1), {"forceLaw": 2, "voltageLaw": 3}),
    "g": CaseDef(_iso(1), {"forceLaw": 2, "voltageLaw": 1}),
    "h": CaseDef(_iso(1), {"forceLaw": 1, "voltageLaw": 2}),
    "i": CaseDef(_iso(0), {"forceLaw": 1, "voltageLaw": 1}, to_plant="f_d"),
    "j": CaseDef(_iso(0), {"forceLaw": 1, "voltageLaw": 1}, to_plant="f_sa"),
}


# ---------------------------------------------------------------------------------------------
# Running the Rust master.

def cosim_command() -> list[str]:
    exe = os.environ.get("COSIM_BIN")
    if exe:
        return shlex.split(exe)
    cargo = shutil.which("cargo") or str(Path.home() / ".cargo" / "bin" / "cargo")
    return [cargo, "run", "--release", "-q", "-p", "master", "--bin", "cosim", "--"]


def ssp_command() -> list[str]:
    """`cosim ssp` (through `cargo run`, or $COSIM_BIN), or the command in $SSP_EXAMPLE_BIN."""
    exe = os.environ.get("SSP_EXAMPLE_BIN")
    if exe:
        return shlex.split(exe)
    return cosim_command() + ["ssp"]


def cosim_ssp(*args: str) -> None:
    """`cosim ssp ARGS...`; fails the test on a non-zero exit, with the command's output."""
    p = subprocess.run(ssp_command() + list(args), cwd=REPO, capture_output=True, text=True,
                       timeout=900)
    assert p.returncode == 0, f"cosim ssp {' '.join(args)} failed:\n{p.stdout}\n{p.stderr}"


def write_archive(tmp_path_factory, folder: str, fmus, *write_args: str) -> dict:
    """`cosim ssp write --out <new folder>/IsolatedBuilding.ssp WRITE_ARGS...` once the FMUs named
    in `fmus` are in FMU_DIR (else a failure saying to run the packer); returns {"dir", "ssp"}."""
    for name in fmus:
        if not (FMU_DIR / name).is_file():
            pytest.fail(f"{FMU_DIR / name} not found: build the FMUs with "
                        "`cargo run --release -p packer`", pytrace=False)
    d = tmp_path_factory.mktemp(folder)
    ssp = d / "IsolatedBuilding.ssp"
    cosim_ssp("write", "--out", str(ssp), *write_args)
    return {"dir": d, "ssp": ssp}


def archive_for(work, ssd: str) -> Path:
    """The archive of `write_archive`, or a copy with `ssd` as its SystemStructure.ssd (FMPy and
    the engines load only that)."""
    if ssd == "SystemStructure.ssd":
        return work["ssp"]
    dst = work["dir"] / f"as_default_{ssd}.ssp"
    if not dst.exists():
        with zipfile.ZipFile(work["ssp"]) as zi, zipfile.ZipFile(dst, "w") as zo:
            for info in zi.infolist():
                if info.filename != "SystemStructure.ssd":
                    zo.writestr(info.filename, zi.read(info.filename), compress_type=info.compress_type)
            zo.writestr("SystemStructure.ssd", zi.read(ssd), compress_type=zipfile.ZIP_DEFLATED)
    return dst


def run_study(out: Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    """`cosim study --out OUT ARGS...` on the FMUs of FMU_DIR; fails the test on a non-zero exit."""
    require_fmus()
    cmd = cosim_command() + ["study", "--out", str(out), "--plant", str(PLANT_FMU),
                             "--controller", str(CTRL_FMU), *args]
    p = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0:
        pytest.fail(f"`{' '.join(cmd)}` exited with {p.returncode}:\n{p.stdout[-3000:]}\n"
                    f"{p.stderr[-3000:]}", pytrace=False)
    return p


@dataclass
class Record:
    columns: list[str]
    data: np.ndarray                  # rows x columns, float64, the master's exact values
    index: dict = field(init=False)

    def __post_init__(self):
        self.index = {c: j for j, c in enumerate(self.columns)}

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self.index[name]]
        except KeyError:
            raise KeyError(f"no column {name!r}; have {self.columns}") from None

    def __contains__(self, name: str) -> bool:
        return name in self.index


def read_record(path: Path) -> Record:
    """Read a case CSV of the master exactly (float() of every field)."""
    with open(path) as fh:
        header = fh.readline().rstrip("\n").split(",")
        rows = [[float(s) for s in line.rstrip("\n").split(",")] for line in fh if line.strip()]
    data = np.array(rows, dtype=np.float64)
    assert data.ndim == 2 and data.shape[1] == len(header), f"{path}: ragged CSV"
    return Record(header, data)


# ---------------------------------------------------------------------------------------------
# The independent master on fmpy.

class _Slave:
    def __init__(self, path: Path, name: str, workdir: Path):
        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        unzip = extract(str(path), unzipdir=str(workdir / name))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=unzip,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate(visible=False, loggingOn=False)

    def vr(self, name: str, causalities=None) -> int:
        v = self.vars.get(name)
        if v is None:
            raise KeyError(f"{self.md.modelName}: no variable {name!r}")
        if causalities is not None and v.causality not in causalities:
            raise AssertionError(f"{self.md.modelName}: {name} has causality {v.causality}, "
                                 f"expected {causalities}")
        return v.valueReference

    def set_parameter(self, name: str, value) -> None:
        v = self.vars[name]
        assert v.causality == "parameter", f"{name} is {v.causality}, not a parameter"
        if v.type == "Boolean":
            assert isinstance(value, bool)
            self.fmu.setBoolean([v.valueReference], [value])
        elif v.type in ("Integer", "Enumeration"):
            assert isinstance(value, int) and not isinstance(value, bool)
            self.fmu.setInteger([v.valueReference], [value])
        elif v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        else:
            raise TypeError(f"{name}: type {v.type}")

    def initialize(self) -> None:
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def close(self) -> None:
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


class FmpyLoop:
    """Plant + controller on fmpy, SPEC 4 order, recording what the Rust master records.

    `plant_rec` / `ctrl_rec` are variable names (the CSV columns without the `plant.` / `ctrl.`
    prefix). `delay_actuation=True` deliberately breaks SPEC 4 (the plant gets the controller
    output of the previous communication point): only for showing that the comparison can fail.
    """

    def __init__(self, case: CaseDef, workdir: Path, n: int = N_STORIES):
        require_fmus()
        self.case = case
        self.n = n
        self.plant = _Slave(PLANT_FMU, "plant", workdir)
        try:
            self.ctrl = _Slave(CTRL_FMU, "ctrl", workdir)
        except Exception:
            self.plant.close()
            raise
        for k, v in case.plant.items():
            self.plant.set_parameter(k, v)
        for k, v in case.ctrl.items():
            self.ctrl.set_parameter(k, v)

    def run(self, ag, plant_rec, ctrl_rec, delay_actuation=False) -> np.ndarray:
        p, c = self.plant, self.ctrl
        out, inp = ("output",), ("input",)
        names = [f"x[{i}]" for i in range(1, self.n + 1)] + [f"xd[{i}]" for i in range(1, self.n + 1)]
        # The measured force (SPEC 4): the damper's f, with the ideal actuator the total f_total.
        force = "f" if self.case.to_plant == "v" else "f_total"
        p_meas = [p.vr(s, out) for s in names] + [p.vr(force, out)]
        c_meas = [c.vr(s, inp) for s in names] + [c.vr("f_meas", inp)]
        if self.case.to_plant == "v":
            c_act, p_act = [c.vr("v", out)], [p.vr("v", inp)]
        else:
            c_act, p_act = [c.vr(self.case.to_plant, out)], [p.vr("f_act", inp)]
        ag_vr = [p.vr("ag", inp)]
        p_rec = [p.vr(s) for s in plant_rec]
        c_rec = [c.vr(s) for s in ctrl_rec]
        pf, cf = p.fmu, c.fmu
        p.initialize()
        c.initialize()
        rows = np.empty((len(ag), 2 + len(p_rec) + len(c_rec)))
        held = [0.0]
        try:
            for k, a in enumerate(ag):
                t = k * H
                pf.setReal(ag_vr, [a])
                cf.setReal(c_meas, pf.getReal(p_meas))
                u = cf.getReal(c_act)
                pf.setReal(p_act, held if delay_actuation else u)
                held = u
                rows[k, 0] = t
                rows[k, 1] = a
                rows[k, 2:2 + len(p_rec)] = pf.getReal(p_rec)
                rows[k, 2 + len(p_rec):] = cf.getReal(c_rec)
                if k + 1 == len(ag):
                    break
                pf.doStep(currentCommunicationPoint=t, communicationStepSize=H)
                cf.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        finally:
            p.close()
            c.close()
        return rows


def simulate_like(record: Record, case: CaseDef, workdir: Path, **kw) -> np.ndarray:
    """Run the fmpy master on the ag column of `record`, recording the same columns."""
    plant_rec = [c[len("plant."):] for c in record.columns if c.startswith("plant.")]
    ctrl_rec = [c[len("ctrl."):] for c in record.columns if c.startswith("ctrl.")]
    assert record.columns == ["time", "ag"] + [f"plant.{s}" for s in plant_rec] + \
        [f"ctrl.{s}" for s in ctrl_rec], f"unexpected column order {record.columns}"
    return FmpyLoop(case, workdir).run(record["ag"], plant_rec, ctrl_rec, **kw)


def column_rel_diffs(record: Record, rows: np.ndarray) -> dict:
    """Per column: max |rust - fmpy| / max |rust| (max |rust - fmpy| if the column is all 0)."""
    assert rows.shape == record.data.shape, f"shape {rows.shape} vs Rust {record.data.shape}"
    out = {}
    for j, name in enumerate(record.columns):
        d = np.max(np.abs(record.data[:, j] - rows[:, j]))
        s = np.max(np.abs(record.data[:, j]))
        out[name] = d / s if s > 0 else d
    return out
