"""The flap law's airspeed gain schedule (fmus/pitch-controller/resources/flap_schedule.csv,
made by examples/flap_schedule.py; docs/control.md) against computations of its own: the table's
rows are the LQR designs of the library's linear model at their speeds, its interpolated gains
keep the wing stable between them, the script's margins are those of a direct frequency sweep,
and they meet the targets from 1 to 28 m/s.

The linear models come from one run of examples/linear_model.rs (--speeds) per session.
"""

import json
import subprocess

import numpy as np
import pytest
import scipy.linalg

import flap_schedule
import riccati
import wingfmu

TABLE = flap_schedule.ROOT / "fmus" / "pitch-controller" / "resources" / "flap_schedule.csv"
#: h_controller's default (s); the command acts one sample late (docs/control.md).
H = 1e-3
#: The design's weights, written out again: Bryson's 20 mm, 3 deg and 15 deg.
Q = np.diag([1 / 0.02**2, 1 / np.radians(3.0) ** 2, 0, 0, 0, 0])
R = np.array([[1 / np.radians(15.0) ** 2]])


def read_table():
    """The table by the format's rules: '#' comments and blank lines skipped, seven numbers a
    row, speeds strictly increasing."""
    rows = []
    for line in TABLE.read_text().splitlines():
        if line.strip() and not line.lstrip().startswith("#"):
            rows.append([float(v) for v in line.split(",")])
    table = np.array(rows)
    assert table.shape[1] == 7
    assert np.all(np.diff(table[:, 0]) > 0)
    return table


TABLE_ROWS = read_table()
GRID = TABLE_ROWS[:, 0]
#: Halfway between rows, where linear interpolation is furthest from the designs.
MIDPOINTS = 0.5 * (GRID[1:] + GRID[:-1])
FINE = np.round(np.arange(0.5, 30.0 + 1e-9, 0.1), 10)


@pytest.fixture(scope="module")
def models():
    """{speed: (A, B)} of the Fig. 8 wing, quasi-steady, B the beta_cmd column."""
    speeds = np.union1d(np.union1d(GRID, MIDPOINTS), FINE)
    args = ["--speeds", ",".join(repr(float(v)) for v in speeds),
            "--set", "plunge_hardening=0.09", "--set", "pitch_hardening=50"]
    out = subprocess.run(wingfmu.cargo_example("linear_model", *args), cwd=flap_schedule.ROOT,
                         check=True, capture_output=True, text=True).stdout
    plants = {}
    for model in json.loads(out):
        # The whole state is measured: quasi-steady aerodynamics has no lag states.
        assert model["states"] == ["y", "alpha", "y_dot", "alpha_dot", "beta", "beta_dot"]
        plants[model["airspeed"]] = (np.array(model["A"]), np.array(model["B"])[:, [0]])
    return plants


def interpolated(speed):
    """The FMU's rule: linear between rows, end rows held."""
    return np.array([np.interp(speed, GRID, TABLE_ROWS[:, j]) for j in range(1, 7)])


def sampled(a, b, h=H):
    """Ad, Bd of the zero-order hold, from the exponential of [[A, B], [0, 0]] h."""
    n = a.shape[0]
    block = np.zeros((n + 1, n + 1))
    block[:n, :n], block[:n, n:] = a, b
    exponential = scipy.linalg.expm(block * h)
    return exponential[:n, :n], exponential[:n, n:]


def sweep(ad, bd, k, points=50_000):
    """L(e^{jwh}) = K (zI - Ad)^-1 Bd / z on a grid 0.02 % apart from 0.1 rad/s to pi/h, from
    the modes of Ad; the gain margins (dB, at each crossing of the negative real axis) and the
    phase margins (deg, at each |L| = 1), with their frequencies, by linear interpolation."""
    w = np.geomspace(0.1, np.pi / H, points)
    z = np.exp(1j * w * H)
    modes, vectors = np.linalg.eig(ad)
    residues = (np.atleast_2d(k) @ vectors)[0] * np.linalg.solve(vectors, bd)[:, 0]
    loop = (residues / (z[:, None] - modes)).sum(axis=1) / z
    gains, phases = [], []
    for i in np.flatnonzero(np.sign(loop.imag[1:]) != np.sign(loop.imag[:-1])):
        f = loop.imag[i] / (loop.imag[i] - loop.imag[i + 1])
        at = loop[i] + f * (loop[i + 1] - loop[i])
        if at.real < 0:
            gains.append((w[i] + f * (w[i + 1] - w[i]), -20 * np.log10(abs(at.real))))
    magnitude = np.abs(loop) - 1
    for i in np.flatnonzero(np.sign(magnitude[1:]) != np.sign(magnitude[:-1])):
        f = magnitude[i] / (magnitude[i] - magnitude[i + 1])
        at = loop[i] + f * (loop[i + 1] - loop[i])
        # The phase margin: how far the phase is from -180 deg, in [-180, 180).
        phases.append((w[i] + f * (w[i + 1] - w[i]), np.degrees(np.angle(at)) % 360 - 180))
    return gains, phases


def test_the_rows_are_the_lqr_designs_at_their_speeds(models):
    for speed, *table_gains in TABLE_ROWS:
        a, b = models[speed]
        k = np.array(table_gains)
        # K is optimal for the weights: the Riccati equation holds for its own cost matrix.
        riccati_residual, gain_residual = riccati.riccati_residuals(a, b, Q, R, k)
        assert riccati_residual < 1e-7 and gain_residual < 1e-7, (speed, riccati_residual, gain_residual)
        # And it is the fresh design's (scipy's solver), closed-loop poles and all.
        p = scipy.linalg.solve_continuous_are(a, b, Q, R)
        fresh = np.linalg.solve(R, b.T @ p)[0]
        np.testing.assert_allclose(k, fresh, rtol=1e-8, atol=0, err_msg=f"{speed} m/s")
        poles = np.sort_complex(np.linalg.eigvals(a - np.outer(b, k)))
        fresh_poles = np.sort_complex(np.linalg.eigvals(a - np.outer(b, fresh)))
        np.testing.assert_allclose(poles, fresh_poles, rtol=1e-7, err_msg=f"{speed} m/s")


def test_the_interpolated_gains_keep_every_speed_stable(models):
    for speed in FINE:
        a, b = models[speed]
        k = interpolated(speed)
        assert np.max(np.linalg.eigvals(a - np.outer(b, k)).real) < 0, speed
        # The sampled loop, the command one sample late: (x, w) -> (Ad x + Bd w, -K x).
        ad, bd = sampled(a, b)
        phi = np.block([[ad, bd], [-k[None, :], np.zeros((1, 1))]])
        assert np.max(np.abs(np.linalg.eigvals(phi))) < 1, speed


def test_at_a_5_ms_sample_period_the_interpolated_gains_keep_every_speed_stable(models):
    """Issue 22 item 5b: a master stepping the loop at 5 ms samples the flap law at 5 ms, with the
    command one sample late (docs/control.md); the frozen-speed loops stay stable from 0.5 to
    30 m/s (the nonlinear envelope run at 5 ms: test_envelope.py)."""
    for speed in FINE:
        a, b = models[speed]
        ad, bd = sampled(a, b, 0.005)
        phi = np.block([[ad, bd], [-interpolated(speed)[None, :], np.zeros((1, 1))]])
        assert np.max(np.abs(np.linalg.eigvals(phi))) < 1, speed


def test_halfway_between_rows_the_interpolated_gains_are_the_design_within_half_a_percent(models):
    """Of each gain's largest |value| in the table: the grid is fine enough where the gains bend."""
    full_scale = np.max(np.abs(TABLE_ROWS[:, 1:]), axis=0)
    for speed in MIDPOINTS:
        a, b = models[speed]
        fresh = np.linalg.solve(R, b.T @ scipy.linalg.solve_continuous_are(a, b, Q, R))[0]
        error = np.abs(interpolated(speed) - fresh) / full_scale
        assert np.all(error < 5e-3), (speed, error)


def test_the_margins_are_those_of_a_frequency_sweep(models):
    for speed in GRID:
        a, b = models[speed]
        ad, bd = sampled(a, b)
        k = interpolated(speed)
        script = flap_schedule.margins(ad, bd, k, speed)
        gains, phases = sweep(ad, bd, k)
        up = [(w, g) for w, g in gains if g > 0]
        down = [(w, g) for w, g in gains if g < 0]
        w_up, gain_up = min(up, key=lambda c: c[1]) if up else (np.nan, np.inf)
        w_down, gain_down = max(down, key=lambda c: c[1]) if down else (np.nan, -np.inf)
        assert script.gain_up_db == pytest.approx(gain_up, abs=0.02), speed
        assert script.gain_down_db == pytest.approx(gain_down, abs=0.02), speed
        np.testing.assert_allclose([script.w_up, script.w_down], [w_up, w_down], rtol=1e-3)
        if phases:
            w_phase, phase = min(phases, key=lambda c: abs(c[1]))
            delay = min(np.radians(p % 360) / w for w, p in phases)
            assert script.phase_deg == pytest.approx(phase, abs=0.02), speed
            assert script.w_phase == pytest.approx(w_phase, rel=1e-3), speed
            assert script.delay == pytest.approx(delay, rel=1e-3), speed
        else:
            assert np.isinf(script.phase_deg) and np.isinf(script.delay), speed


def test_the_margins_meet_the_targets_from_1_to_28_m_s(models):
    """>= 6 dB of gain either way and >= 45 deg of phase, at the design speeds and halfway
    between them (the interpolated gains), by the sweep."""
    speeds = np.union1d(GRID, MIDPOINTS)
    for speed in speeds[(speeds >= 1) & (speeds <= 28)]:
        a, b = models[speed]
        gains, phases = sweep(*sampled(a, b), interpolated(speed))
        assert all(abs(g) >= 6 for _, g in gains), (speed, gains)
        assert all(abs(p) >= 45 for _, p in phases), (speed, phases)
