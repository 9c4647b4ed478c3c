"""The Rust co-simulation master (`cosim study`) against a second master written on fmpy.

`cosim study --duration 10 --cases dfi` runs (d) bilinear H-infinity + adaptive inverse,
(f) clipped-optimal (LQR + clipped on-off) and (i) ideal active (ctrl.f_d -> plant.f_act,
damperModel 0) on the built-in random excitation. The fmpy loop of cosim_fmpy.py loads the same
two FMUs in this process, sets the case's parameters by name (SPEC 3 / SPEC 5), drives the plant
with exactly the master's ag column and follows the order of SPEC 4. Both masters call the same
binaries with the same inputs in the same order, so every recorded column (plant and controller
outputs, and the inputs read back) must agree to rounding: max |diff| / max |value| <= 1e-12 per
column (in practice they are bit-identical).

A negative control shows the comparison is sensitive to the master's order: the same fmpy loop
with the actuation delayed by one communication point (a SPEC 4 violation) differs by far more.
"""

import json
import os
from pathlib import Path

import numpy as np
import pytest

from cosim_fmpy import CASES, column_rel_diffs, read_record, require_fmus, run_study, simulate_like

DURATION = 10.0
TOL = 1e-12
COMPARED = "dfi"
REPORT = Path(os.environ.get("TEST_REPORT_DIR", Path(__file__).resolve().parents[2] / "target" /
                             "test-reports")) / "master_vs_fmpy.json"
_found = {}


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory):
    require_fmus()
    out = tmp_path_factory.mktemp("study_dfi")
    run_study(out, "--duration", str(DURATION), "--cases", COMPARED)
    yield out
    if _found:
        REPORT.parent.mkdir(parents=True, exist_ok=True)
        REPORT.write_text(json.dumps(_found, indent=1))


@pytest.mark.parametrize("case", list(COMPARED))
def test_rust_master_matches_fmpy_master(study_dir, case, tmp_path):
    rec = read_record(study_dir / f"case_{case}.csv")
    n = int(round(DURATION / 1e-3)) + 1
    assert rec.data.shape[0] == n, f"case ({case}): {rec.data.shape[0]} rows, expected {n}"
    # The comparison is not vacuous: the closed loop really acts in these cases.
    assert np.max(np.abs(rec["ctrl.f_d"])) > 0, f"case ({case}): f_d identically 0"
    force = rec["plant.f_act"] if case == "i" else rec["plant.f"]
    assert np.max(np.abs(force)) > 0, f"case ({case}): no force applied"
    if case == "i":
        assert np.max(np.abs(rec["plant.f"])) == 0.0
    else:
        assert np.ptp(rec["plant.v"]) > 0, f"case ({case}): constant voltage"

    rows = simulate_like(rec, CASES[case], tmp_path)
    assert np.array_equal(rows[:, 0], rec["time"]), "time grid differs from t_k = k h"
    rel = column_rel_diffs(rec, rows)
    worst = max(rel, key=rel.get)
    identical = bool(np.array_equal(rows, rec.data))
    _found[case] = {"max_rel_diff": rel[worst], "worst_column": worst, "bit_identical": identical,
                    "columns": len(rel), "rows": int(rows.shape[0])}
    print(f"\ncase ({case}): max rel diff {rel[worst]:.3e} ({worst}), bit-identical: {identical}")
    bad = {k: v for k, v in rel.items() if not v <= TOL}
    assert not bad, (f"case ({case}): Rust master and fmpy master differ (max|diff|/max|value| > "
                     f"{TOL}): " + ", ".join(f"{k}: {v:.3e}" for k, v in sorted(bad.items())))


def test_comparison_detects_a_wrong_master_order(study_dir, tmp_path):
    """Negative control: a one-step actuation delay is far outside the tolerance."""
    rec = read_record(study_dir / "case_d.csv")
    rows = simulate_like(rec, CASES["d"], tmp_path, delay_actuation=True)
    rel = column_rel_diffs(rec, rows)
    for col in ("plant.x[1]", "plant.f", "plant.a[4]", "ctrl.v"):
        assert rel[col] > 1e-6, f"delayed actuation not detected in {col}: {rel[col]:.3e}"
