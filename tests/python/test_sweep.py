"""The native Rust sweep (examples/lco_map.rs, aeroelastic_wing::sweep) against the fmpy + Dask
map of examples/lco_map.py on its --quick grid: the same grid values, the same label for every
run and the same pitch amplitude to the last bit (both drive the same equations through the
same communication steps and classify with the same rule).
"""

import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))

import lco_map  # noqa: E402
import wingfmu  # noqa: E402


def test_rust_sweep_equals_the_fmpy_dask_map(fmu, tmp_path):
    out = tmp_path / "quick.csv"
    subprocess.run(
        wingfmu.cargo_example("lco_map", "--quick", "--no-progress", "--out", str(out)),
        cwd=ROOT, check=True, capture_output=True, text=True,
    )
    V_r, a0_r, labels_r, amps_r = lco_map.read_rust_csv(out)
    V, a0, labels, amps, _ = lco_map.run_dask(fmu, lco_map.QUICK, lco_map.BASE, n_workers=2, progress=False)
    np.testing.assert_array_equal(V_r, V)
    np.testing.assert_array_equal(a0_r, a0)
    np.testing.assert_array_equal(labels_r, labels)
    np.testing.assert_array_equal(amps_r, amps)
    assert (labels == "lco").any() and (labels == "decay").any()
