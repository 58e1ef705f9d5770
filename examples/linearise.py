"""Linearise the wing through its FMU: A, B, C, D from the exact directional derivatives of the
Model Exchange interface (fmi2GetDirectionalDerivative, through fmpy), and the flutter speed
from the eigenvalues of A.

    python examples/linearise.py                  # A, B, C, D at 12 m/s as JSON, and V_flutter
    python examples/linearise.py --speed 14 --unsteady
    python examples/linearise.py --fmu path/to/AeroelasticWing.fmu

This is what a tool that linearises an FMU plant does (Simulink's linmod, Dymola's
linearizeModel, OMSimulator): put the FMU at an operating point in Continuous-Time Mode and ask
for one column of the Jacobian per state and input. The point here is rest (all states zero)
at the airspeed V_inf; Coulomb friction has no linearisation and is set to zero, as the
library's linear model and flutter analysis leave it out.

States (the FMU's continuous states, in its order): y, alpha, y_dot, alpha_dot, the two Wagner
lags, beta, beta_dot, the two Küssner lags. Inputs: the columns of the library's linear model
(beta_cmd, M_ext, F_ext, w_gust). Outputs: y, alpha, y_dot, alpha_dot, beta, beta_dot.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model

sys.path.insert(0, str(Path(__file__).resolve().parent))
import wingfmu  # noqa: E402

INPUTS = ["beta_cmd", "M_ext", "F_ext", "w_gust"]
OUTPUTS = ["y", "alpha", "y_dot", "alpha_dot", "beta", "beta_dot"]


class Linearisation:
    """One Model Exchange instance of the FMU, put at rest for each airspeed asked for."""

    def __init__(self, path, params: dict | None = None):
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        # fmpy's Derivatives: each the derivative variable, whose `derivative` is its state.
        self.states = [d.variable.derivative.name for d in self.md.derivatives]
        self.derivatives = [d.variable.valueReference for d in self.md.derivatives]
        self.unzipped = extract(str(path))
        self.fmu = FMU2Model(
            guid=self.md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=self.md.modelExchange.modelIdentifier,
            instanceName="linearise",
        )
        self.fmu.instantiate()
        settings = {"mu_y": 0.0, "mu_alpha": 0.0, **(params or {})}
        enumerations = {"aero_model": wingfmu.AERO_MODEL, "solver": wingfmu.SOLVER}
        for name, value in settings.items():
            if name in enumerations:
                self.fmu.setInteger([self.vr[name]], [enumerations[name][value]])
            else:
                self.fmu.setReal([self.vr[name]], [float(value)])
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()
        self.v_flutter = self.fmu.getReal([self.vr["V_flutter"]])[0]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)

    def at_rest(self, speed: float):
        """Puts the wing at rest at `speed`."""
        self.fmu.setReal([self.vr["V_inf"]], [speed])
        x = np.zeros(len(self.states))
        self.fmu.setContinuousStates(_array(x), len(x))

    def column(self, unknowns, known):
        return np.array(self.fmu.getDirectionalDerivative(unknowns, [self.vr[known]], [1.0]))

    def matrices(self, speed: float):
        """(A, B, C, D) at rest at `speed`, one directional derivative per column."""
        self.at_rest(speed)
        outputs = [self.vr[o] for o in OUTPUTS]
        a = np.column_stack([self.column(self.derivatives, s) for s in self.states])
        b = np.column_stack([self.column(self.derivatives, u) for u in INPUTS])
        c = np.column_stack([self.column(outputs, s) for s in self.states])
        d = np.column_stack([self.column(outputs, u) for u in INPUTS])
        return a, b, c, d

    def growth_rate(self, speed: float) -> float:
        """The largest real part of A's oscillatory eigenvalues (complex pairs) at `speed`."""
        eig = np.linalg.eigvals(self.matrices(speed)[0])
        return max(e.real for e in eig if abs(e.imag) > 1e-6)

    def flutter_speed(self, low=1.0, high=60.0, tolerance=1e-7) -> float:
        """The speed where an oscillatory mode of A crosses to positive real part: the first
        sign change of the growth rate on a grid, then bisection."""
        grid = np.linspace(low, high, 60)
        rates = [self.growth_rate(v) for v in grid]
        k = next(i for i in range(1, len(grid)) if rates[i - 1] < 0.0 <= rates[i])
        lo, hi = grid[k - 1], grid[k]
        while hi - lo > tolerance * hi:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if self.growth_rate(mid) < 0.0 else (lo, mid)
        return 0.5 * (lo + hi)


def _array(x):
    from ctypes import c_double

    return (c_double * len(x))(*x)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", help="the FMI 2.0 FMU (default: target/fmu/2.0/AeroelasticWing.fmu)")
    parser.add_argument("--speed", type=float, default=12.0, help="airspeed V_inf (m/s)")
    parser.add_argument("--unsteady", action="store_true", help="Wagner/Küssner aerodynamics")
    args = parser.parse_args(argv)
    params = {"aero_model": "unsteady"} if args.unsteady else {}
    lin = Linearisation(wingfmu.fmu_path(args.fmu), params)
    try:
        a, b, c, d = lin.matrices(args.speed)
        flutter = lin.flutter_speed()
        report = {
            "speed": args.speed,
            "states": lin.states,
            "inputs": INPUTS,
            "outputs": OUTPUTS,
            "A": a.tolist(),
            "B": b.tolist(),
            "C": c.tolist(),
            "D": d.tolist(),
            "eigenvalues": [[e.real, e.imag] for e in np.linalg.eigvals(a)],
            "V_flutter_from_A": flutter,
            "V_flutter_of_the_FMU": lin.v_flutter,
        }
    finally:
        lin.close()
    json.dump(report, sys.stdout, indent=1)
    print()
    print(
        f"V_flutter from the eigenvalues of A: {flutter:.6f} m/s; the FMU's V_flutter: "
        f"{report['V_flutter_of_the_FMU']:.6f} m/s",
        file=sys.stderr,
    )


if __name__ == "__main__":
    main()
