"""LQR design of the PitchController's flap law on the wing's linear model.

The plant is `aeroelastic_wing::linear::StateSpace` of the Fig. 8 wing (xi = 0.09, zeta = 50;
the cubic terms vanish at rest) at a design speed, quasi-steady, as written by
`examples/linear_model.rs`: states x = (y, alpha, y_dot, alpha_dot, beta, beta_dot), the input
beta_cmd. The law is full state feedback beta_cmd = -K x, K minimising

    J = integral of x' Q x + R beta_cmd^2 dt,

with Bryson's weights: Q = diag(1/y_m^2, 1/alpha_m^2, 0, 0, 0, 0) and R = 1/beta_m^2, where
y_m, alpha_m and beta_m are the plunge, pitch and flap deflection one is prepared to see
(DESIGNS below). The Riccati equation is solved by python-control (`control.lqr`). Two
designs:

- "flutter" (the controller's defaults): at 15 m/s, 20 mm, 5 deg, 15 deg. It suppresses the
  Fig. 8 limit cycle and keeps the linear wing stable from 0.5 to 28 m/s, but does little
  against gusts.
- "gust" (`control::GUST_FLAP_GAINS`): at 8 m/s, 20 mm, 0.5 deg, 15 deg. It halves the pitch
  in gusts from 6 to 20 m/s, but the linear wing with it is unstable below 6 m/s, where the
  flap's lift has the other sign from the one it was designed on, and past 25 m/s.

    cargo run --release --example linear_model -- --speed 15 \\
        --set plunge_hardening=0.09 --set pitch_hardening=50 > linear_15.json
    python examples/flap_lqr.py linear_15.json [--design flutter|gust] [--json]

prints the gains in the controller's parameter names (Kb_y, Kb_alpha, Kb_ydot, Kb_alphadot,
Kb_beta, Kb_betadot) and the closed loop's eigenvalues; with `--json` the gains as JSON. The
linear model must be at the design's speed. The same design at every speed of a grid is the
controller's gain schedule, `flap_schedule.py`.
"""

import json
import re
import sys
from pathlib import Path

import control
import numpy as np

#: The designs: airspeed of the linear model (m/s) and Bryson's largest acceptable plunge (m),
#: pitch (rad) and flap deflection (rad: the servo's end stops).
DESIGNS = {
    "flutter": {"speed": 15.0, "y_m": 0.02, "alpha_m": np.radians(5.0), "beta_m": np.radians(15.0)},
    "gust": {"speed": 8.0, "y_m": 0.02, "alpha_m": np.radians(0.5), "beta_m": np.radians(15.0)},
}

GAIN_NAMES = ["Kb_y", "Kb_alpha", "Kb_ydot", "Kb_alphadot", "Kb_beta", "Kb_betadot"]
#: The fields of the controller's FlapGains, in the order of GAIN_NAMES.
GAIN_FIELDS = ["plunge", "pitch", "plunge_rate", "pitch_rate", "flap", "flap_rate"]
CONTROL_RS = Path(__file__).resolve().parent.parent / "fmus" / "pitch-controller" / "src" / "control.rs"


def controller_gains(constant: str) -> dict[str, float]:
    """A FlapGains constant of the controller's source (DEFAULT_FLAP_GAINS, GUST_FLAP_GAINS) as
    {Kb_name: value}."""
    block = re.search(rf"pub const {constant}: FlapGains = FlapGains \{{(.*?)\}};",
                      CONTROL_RS.read_text(), re.S).group(1)
    fields = dict(re.findall(r"(\w+): (-?[0-9.e-]+),", block))
    return {name: float(fields[field]) for name, field in zip(GAIN_NAMES, GAIN_FIELDS)}


def design(model, weights=DESIGNS["flutter"]):
    """The LQR gains K (one row) and the closed loop's eigenvalues for a linear-model dict."""
    states = model["states"]
    expected = ["y", "alpha", "y_dot", "alpha_dot", "beta", "beta_dot"]
    if states != expected:
        raise ValueError(f"the design expects the quasi-steady states {expected}, got {states}")
    a = np.array(model["A"])
    b = np.array(model["B"])[:, [model["inputs"].index("beta_cmd")]]
    if abs(model["airspeed"] - weights["speed"]) > 1e-9:
        raise ValueError(f"the linear model is at {model['airspeed']} m/s, the design at {weights['speed']}")
    q = np.diag([1 / weights["y_m"] ** 2, 1 / weights["alpha_m"] ** 2, 0, 0, 0, 0])
    r = np.array([[1 / weights["beta_m"] ** 2]])
    k, _, closed = control.lqr(a, b, q, r)
    return np.asarray(k)[0], closed


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    model = json.load(open(argv[1]))
    name = argv[argv.index("--design") + 1] if "--design" in argv else "flutter"
    weights = DESIGNS[name]
    gains, closed = design(model, weights)
    if "--json" in argv:
        print(json.dumps(dict(zip(GAIN_NAMES, gains.tolist()))))
        return 0
    print(f"design {name}: {weights}")
    for name, value in zip(GAIN_NAMES, gains):
        print(f"{name} = {value:.6g}")
    print("closed-loop eigenvalues:", np.sort_complex(closed))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
