"""The wing's equations as a researcher would write them in Python: numpy + scipy's solve_ivp.

Written from docs/spec.md section 2 (seed Eqs. 6-7 and 10-11, corrected), not from the Rust
code: state x = (y, alpha, y', alpha'), quasi-steady aerodynamics (C = 1), the apparent mass in
the mass matrix, a 2x2 solve per evaluation. Coulomb friction is mu N sign(velocity) with
numpy's sign (0 at 0): no stick/slip model, no events, as in a first script. Used by
benches/compare.py as the baseline the library is timed against.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

#: The seed's wing (SPEC section 3) with the Fig. 8 springs.
FIG8 = dict(
    m_T=10.3, m_w=1.662, I_e=0.0174, r=0.0287, b=0.1064, span=0.6, a=-0.45, K_y=2860.0, K_alpha=2.57,
    xi=0.09, zeta=50.0, C_y=7.30, C_alpha=0.008, mu_y=0.0125, mu_alpha=0.0252, r_b=0.0127, rho=1.225,
    g=9.81, theta=0.0, y0=0.0254, alpha0=0.175,
)


def make_rhs(p: dict, V: float):
    """dx/dt of SPEC section 2 at constant airspeed V."""
    m_T, m_w, I_e, r, b, s, a = p["m_T"], p["m_w"], p["I_e"], p["r"], p["b"], p["span"], p["a"]
    rho, theta = p["rho"], p["theta"]
    pi = math.pi

    def rhs(t, x):
        y, al, yd, ald = x
        # mass matrix: structure plus apparent mass (the acceleration terms of L and M)
        M = np.array([
            [m_T + s * pi * rho * b**2, m_w * r * np.cos(al + theta) - s * pi * rho * b**3 * a],
            [m_w * r * np.cos(al + theta) - s * pi * rho * b**3 * a, I_e + s * pi * rho * b**4 * (1 / 8 + a**2)],
        ])
        # downwash at the three-quarter chord and the loads without their acceleration terms
        w = yd + V * (al + theta) + b * (0.5 - a) * ald
        L = pi * rho * b**2 * V * ald + 2 * pi * rho * V * b * w
        Mo = -pi * rho * b**2 * V * b * (0.5 - a) * ald + 2 * pi * rho * V * b**2 * (0.5 + a) * w
        f = np.array([
            m_w * r * np.sin(al + theta) * ald**2 - p["C_y"] * yd - p["mu_y"] * m_T * p["g"] * np.sign(yd)
            - p["K_y"] * (y + p["xi"] * y**3) - s * L,
            -p["C_alpha"] * ald - p["mu_alpha"] * m_w * p["g"] * p["r_b"] * np.sign(ald)
            - p["K_alpha"] * (al + p["zeta"] * al**3) + s * Mo,
        ])
        ydd, aldd = np.linalg.solve(M, f)
        return [yd, ald, ydd, aldd]

    return rhs


def simulate(t_end: float, t_eval=None, rtol=1e-6, atol=1e-9, method="RK45", V=15.0, params=FIG8):
    """solve_ivp from the seed's initial condition; returns the OdeResult."""
    x0 = [params["y0"], params["alpha0"], 0.0, 0.0]
    return solve_ivp(make_rhs(params, V), (0.0, t_end), x0, method=method, rtol=rtol, atol=atol, t_eval=t_eval)
