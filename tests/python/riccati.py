"""Checks of an LQR design that use neither the design's code nor its Riccati solver.

A gain K is the continuous LQR gain of (A, B, Q, R) iff its cost matrix P_K, the solution of the
closed loop's Lyapunov equation (A - B K)' P_K + P_K (A - B K) + Q + K' R K = 0, satisfies the
Riccati equation A' P + P A - P B R^-1 B' P + Q = 0 and K = R^-1 B' P_K (Kleinman 1968: the
fixed point of his iteration is the stabilising solution).
"""

import numpy as np
import scipy.linalg


def cost_matrix(a, b, q, r, k):
    """P_K of the gain K (one row or a matrix), by scipy's Lyapunov solver."""
    k = np.atleast_2d(k)
    closed = a - b @ k
    return scipy.linalg.solve_continuous_lyapunov(closed.T, -(q + k.T @ r @ k))


def riccati_residuals(a, b, q, r, k):
    """(Riccati residual, gain residual) of K, each relative to the size of P_K."""
    k = np.atleast_2d(k)
    p = cost_matrix(a, b, q, r, k)
    riccati = a.T @ p + p @ a - p @ b @ np.linalg.solve(r, b.T @ p) + q
    gain = k - np.linalg.solve(r, b.T @ p)
    size = np.max(np.abs(p))
    return np.max(np.abs(riccati)) / size, np.max(np.abs(gain)) / np.max(np.abs(k))
