"""The PitchController's default flap gains are what examples/flap_lqr.py designs on the
wing's linear model (examples/linear_model.rs), and that design stabilises the model."""

import json
import subprocess
import xml.etree.ElementTree as ET

import numpy as np

import closed_loop as cl
import flap_lqr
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


def test_the_riccati_solution_satisfies_its_equation():
    model = linear_model(flap_lqr.DESIGNS["flutter"]["speed"])
    a = np.array(model["A"])
    b = np.array(model["B"])[:, [0]]
    q = np.diag([1.0, 2.0, 0.0, 0.5, 0.0, 0.0])
    r = np.array([[3.0]])
    p = flap_lqr.care(a, b, q, r)
    residual = a.T @ p + p @ a - p @ b @ np.linalg.inv(r) @ b.T @ p + q
    assert np.max(np.abs(residual)) < 1e-8 * np.max(np.abs(p))
    assert np.all(np.linalg.eigvalsh(p) > 0)
