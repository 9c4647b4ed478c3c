"""The README's FMPy example runs as documented and gives a sensible closed loop."""

import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]


def test_fmpy_closed_loop_example_runs_and_plots(tmp_path):
    out = tmp_path / "loop.png"
    for f in ("IsolatedStructure.fmu", "MRDamperController.fmu"):
        assert (REPO / "target/fmu" / f).is_file(), f"target/fmu/{f} is missing: run `cargo run --release -p packer`"
    p = subprocess.run([sys.executable, str(REPO / "examples/fmpy_closed_loop.py"), "--duration", "3", "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert out.is_file() and out.stat().st_size > 20_000, "the plot was not written"
    sys.path.insert(0, str(REPO / "examples"))
    import fmpy_closed_loop as ex
    sys.argv = ["x", "--duration", "3", "--out", str(tmp_path / "again.png")]
    rec = ex.main()
    assert all(np.all(np.isfinite(v)) for v in rec.values())
    assert np.all((rec["v"] >= 0) & (rec["v"] <= 1.25))
    assert rec["f"].std() > 0.5, "the damper acts"
