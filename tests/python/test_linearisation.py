"""Linearisation through the FMU (issue 16): A, B, C, D from the exact directional derivatives
of the Model Exchange interface, through fmpy (``examples/linearise.py``), against the library's
own linear model (``examples/linear_model.rs``, ``aeroelastic_wing::linear``), and the flutter
speed from the eigenvalues of A against the FMU's V_flutter (the library's eigenvalue analysis).
"""

import json
import subprocess

import numpy as np
import pytest

import linearise
import wingfmu
from conftest import ROOT

#: The library's names of the states its linear model has, and the FMU's.
STATE_NAMES = {"y": "y", "alpha": "alpha", "y_dot": "y_dot", "alpha_dot": "alpha_dot",
               "z1": "z_wagner_1", "z2": "z_wagner_2", "beta": "beta", "beta_dot": "beta_dot",
               "z_gust1": "z_kussner_1", "z_gust2": "z_kussner_2"}


def library_model(speed, unsteady):
    command = wingfmu.cargo_example("linear_model", "--speed", str(speed),
                                    *(["--unsteady"] if unsteady else []))
    out = subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.fixture(params=[False, True], ids=["quasi_steady", "unsteady"])
def unsteady(request):
    return request.param


def test_the_matrices_are_the_library_linear_models(fmu, unsteady):
    speed = 12.0
    lib = library_model(speed, unsteady)
    lin = linearise.Linearisation(fmu, {"aero_model": "unsteady"} if unsteady else {})
    try:
        a, b, c, d = lin.matrices(speed)
        states = lin.states
    finally:
        lin.close()
    rows = [states.index(STATE_NAMES[s]) for s in lib["states"]]
    cols = [linearise.INPUTS.index(u) for u in lib["inputs"]]
    outs = [linearise.OUTPUTS.index(o) for o in lib["outputs"]]
    pairs = [
        (a[np.ix_(rows, rows)], np.array(lib["A"]), "A"),
        (b[np.ix_(rows, cols)], np.array(lib["B"]), "B"),
        (c[np.ix_(outs, rows)], np.array(lib["C"]), "C"),
        (d[np.ix_(outs, cols)], np.array(lib["D"]), "D"),
    ]
    for ours, theirs, name in pairs:
        scale = np.maximum(np.abs(theirs).max(axis=0, keepdims=True), 1e-12)
        error = (np.abs(ours - theirs) / scale).max()
        print(f"{name}: largest difference per column scale {error:.2e}")
        assert error < 1e-8, name
    # The states the library's model leaves out (lags of quasi-steady aerodynamics) do not move.
    others = [k for k in range(len(states)) if k not in rows]
    assert np.all(a[np.ix_(others, others)] == 0.0)


def test_the_eigenvalues_of_a_flutter_at_v_flutter(fmu, unsteady):
    lin = linearise.Linearisation(fmu, {"aero_model": "unsteady"} if unsteady else {})
    try:
        from_a = lin.flutter_speed()
        v_flutter = lin.v_flutter
        below, above = lin.growth_rate(0.99 * v_flutter), lin.growth_rate(1.01 * v_flutter)
    finally:
        lin.close()
    print(f"V_flutter from A: {from_a:.7f} m/s, the FMU's: {v_flutter:.7f} m/s "
          f"({from_a / v_flutter - 1:.1e})")
    assert from_a == pytest.approx(v_flutter, rel=1e-5)
    assert below < 0.0 < above
