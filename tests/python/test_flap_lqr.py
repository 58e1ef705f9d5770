"""The PitchController's default flap gains are what examples/flap_lqr.py designs on the
wing's linear model (examples/linear_model.rs), and that design stabilises the model."""

import json
import subprocess
import xml.etree.ElementTree as ET

import numpy as np

import closed_loop as cl
import flap_lqr
import riccati
import wingfmu


def linear_model(speed: float) -> dict:
    args = ["--speed", repr(speed), "--set", "plunge_hardening=0.09", "--set", "pitch_hardening=50"]
    out = subprocess.run(wingfmu.cargo_example("linear_model", *args),
                         cwd=cl.ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def test_the_default_flap_gains_are_the_lqr_design():
    weights = flap_lqr.DESIGNS["flutter"]
    gains, closed = flap_lqr.design(linear_model(weights["speed"]), weights)
    assert max(closed.real) < 0
    root = ET.parse(cl.ROOT / "modelDescription" / "PitchController" / "FMI2.xml").getroot()
    start = {v.get("name"): float(v.find("Real").get("start"))
             for v in root.iter("ScalarVariable") if v.get("name", "").startswith("Kb_")}
    for name, designed in zip(flap_lqr.GAIN_NAMES, gains):
        # The defaults are the design rounded to four significant figures, in the source too.
        assert abs(start[name] - designed) <= 1e-3 * abs(designed), (name, start[name], designed)
        assert start[name] == flap_lqr.controller_gains("DEFAULT_FLAP_GAINS")[name]


def test_the_gust_gains_are_the_gust_design():
    weights = flap_lqr.DESIGNS["gust"]
    gains, closed = flap_lqr.design(linear_model(weights["speed"]), weights)
    assert max(closed.real) < 0
    preset = flap_lqr.controller_gains("GUST_FLAP_GAINS")
    for name, designed in zip(flap_lqr.GAIN_NAMES, gains):
        assert abs(preset[name] - designed) <= 1e-3 * abs(designed), (name, preset[name], designed)


def test_the_design_is_the_optimal_gain_of_its_weights():
    """The library's Riccati solution (control.lqr) against the Kleinman check of riccati.py,
    and a gain off by 1 % against the same check, which must see it."""
    weights = flap_lqr.DESIGNS["flutter"]
    model = linear_model(weights["speed"])
    a = np.array(model["A"])
    b = np.array(model["B"])[:, [0]]
    q = np.diag([1 / weights["y_m"] ** 2, 1 / weights["alpha_m"] ** 2, 0, 0, 0, 0])
    r = np.array([[1 / weights["beta_m"] ** 2]])
    gains, _ = flap_lqr.design(model, weights)
    assert max(riccati.riccati_residuals(a, b, q, r, gains)) < 1e-8
    assert np.all(np.linalg.eigvalsh(riccati.cost_matrix(a, b, q, r, gains)) > 0)
    assert max(riccati.riccati_residuals(a, b, q, r, 1.01 * gains)) > 1e-3
