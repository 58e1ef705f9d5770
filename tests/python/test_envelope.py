"""The envelope run (issue 22, item 4; examples/envelope.ssv over examples/closed_loop.ssd): the
tunnel 0 -> 26 -> 0 m/s in 60 s, Dryden turbulence, the Fig. 8 wing from rest, with the
controller off, each fixed-gain flap law and the airspeed-scheduled one. The schedule must
leave at most 0.6 of the peak and 0.5 of the RMS pitch of the best fixed law, with the flap off
its end stops and below its rate limit 95 % of the time; the masters agree; and at a 5 ms
sample period (issue 22, item 5b) the scheduled loop stays stable over the envelope.

Cost: seven 60 s runs through fmpy at 2^-10 s (the Python master; the SSP for two laws), five
through the Rust master, one at 5 ms; about a minute and a half.
"""

import numpy as np
import pytest

import closed_loop as cl

#: The Python master, fmpy's SSP master and the Rust master couple alike (Jacobi: every FMU steps
#: with its inputs from the outputs at the start of the step) and make the same FMI calls with the
#: same numbers on the same binaries, so they agree to the last bit; 1e-9 as in
#: test_closed_loop.py.
AGREEMENT = 1e-9
#: A master that couples in another order (Gauss-Seidel: each FMU's outputs passed on within the
#: step, as OMSimulator may) sees the wing one step sooner: the runs differ by 0.006 deg of pitch
#: at most with the flap laws, and the measures of the run by 0.6 % (peak pitch), 0.07 % (RMS
#: pitch) and 2.2 % (peak flap). Masters of different coupling must agree on these within:
COUPLING_TOLERANCE = {"peak_pitch": 0.05, "rms_pitch": 0.05, "max_alpha_deg": 0.05}
#: The issue's targets for the scheduled law against the best fixed-gain flap law.
PEAK_RATIO, RMS_RATIO, WITHIN_LIMITS = 0.6, 0.5, 95.0
#: The controller's sample period of issue 22 item 5b (s): the master's communication step,
#: since the flap law samples its inputs once a step (docs/control.md).
SLOW_STEP = 0.005


@pytest.fixture(scope="module")
def limits():
    return cl.servo_limits()


@pytest.fixture(scope="module")
def runs():
    """Every law of the envelope run through the Python master, FMI 2.0."""
    return {name: cl.run_envelope(name) for name in cl.ENVELOPE_LAWS}


@pytest.fixture(scope="module")
def metrics(runs, limits):
    table = {name: cl.envelope_metrics(run, limits) for name, run in runs.items()}
    print("\n" + cl.envelope_table(table))
    return table


def setpoint(t):
    """The tunnel's up_and_down setpoint of the envelope run, written out here: 0 -> 26 m/s in
    28 s, 4 s at 26 m/s, back to 0 at 60 s."""
    return np.where(t <= 28, 26 * t / 28, np.where(t <= 32, 26.0, np.maximum(0.0, 26 * (60 - t) / 28)))


def test_the_run_is_the_one_asked_for(runs):
    run = runs["flap_scheduled"]
    t = run["time"]
    assert len(t) == round(cl.ENVELOPE_STOP / cl.read_system().step)
    assert np.max(np.abs(run["tunnel.V_setpoint"] - setpoint(t))) < 1e-9
    # Through the fan lag (2 s): within 2 s x 26/28 m/s per s of the setpoint on the ramps.
    assert 25.5 < np.max(run["tunnel.V_inf"]) < 26.0
    assert np.max(np.abs(run["tunnel.V_inf"] - setpoint(t))) < 2 * 26 / 28
    # The same turbulence in every run (the seed, and the gust does not depend on the wing), of
    # the intensity asked for while the tunnel blows.
    for other in runs.values():
        assert np.array_equal(other["gust.w_gust"], run["gust.w_gust"])
    blowing = (t > 5) & (t < 55)
    assert 0.2 < np.std(run["gust.w_gust"][blowing]) < 0.4
    # The wing starts at rest: after the first step it has barely moved.
    assert abs(run["wing.alpha"][0]) < 1e-6 and abs(run["wing.y"][0]) < 1e-6


def test_the_open_loop_flutters_into_its_limit_cycle_and_keeps_it_on_the_way_down(runs, metrics):
    run = runs["open_loop"]
    t, v = run["time"], run["tunnel.V_inf"]
    alpha = np.degrees(np.abs(run["wing.alpha"]))
    assert metrics["open_loop"]["peak_pitch"] > 15.0
    # Below the flutter speed (13.58 m/s) on the way down the limit cycle is still there.
    down = (t > 32) & (v < cl.wing_flutter_speed() - 1) & (v > 10)
    assert np.max(alpha[down]) > 5.0
    assert metrics["open_loop"]["peak_flap"] == 0.0


def test_the_measures_see_a_flap_on_its_stops(metrics):
    # Not every law is within the servo's limits: the ratios below are not trivially met, and a
    # flap on its stops is counted. The gust preset's large pitch gains and feedback
    # linearisation's fixed 15 m/s flap moment reach the 15 deg stops.
    for name in ("flap_state_feedback_gust_preset", "flap_feedback_linearisation"):
        assert metrics[name]["peak_flap"] >= 0.999 * np.degrees(cl.servo_limits()[0]), name
        assert metrics[name]["off_stops"] < 100.0, name


def test_the_schedule_beats_the_best_fixed_gain_flap_law(metrics):
    best_peak = min(metrics[name]["peak_pitch"] for name in cl.FIXED_FLAP_LAWS)
    best_rms = min(metrics[name]["rms_pitch"] for name in cl.FIXED_FLAP_LAWS)
    scheduled = metrics["flap_scheduled"]
    print(f"scheduled / best fixed: peak {scheduled['peak_pitch'] / best_peak:.3f}, "
          f"RMS {scheduled['rms_pitch'] / best_rms:.3f}")
    assert scheduled["peak_pitch"] <= PEAK_RATIO * best_peak
    assert scheduled["rms_pitch"] <= RMS_RATIO * best_rms


def test_the_scheduled_flap_stays_off_its_stops_and_below_its_rate_limit(metrics):
    assert metrics["flap_scheduled"]["within_limits"] >= WITHIN_LIMITS


@pytest.fixture(scope="module")
def ssp(tmp_path_factory):
    return cl.make_ssp(tmp_path_factory.mktemp("ssp") / "closed_loop.ssp")


@pytest.mark.parametrize("name", list(cl.ENVELOPE_LAWS))
def test_the_rust_master_agrees(runs, name):
    difference = cl.max_difference(cl.run_envelope(name, "rust"), runs[name])
    print(f"{name}: max |rust - python| = {difference:.3e}")
    assert difference <= AGREEMENT


@pytest.mark.parametrize("name", ["flap_state_feedback", "flap_scheduled"])
def test_fmpys_ssp_master_agrees(runs, ssp, name):
    # fmpy's simulate_ssp is the slowest of the three (15 s a run): the best fixed law and the
    # schedule only.
    difference = cl.max_difference(cl.run_envelope(name, "ssp", ssp=ssp), runs[name])
    print(f"{name}: max |ssp - python| = {difference:.3e}")
    assert difference <= AGREEMENT


def test_a_master_of_another_coupling_order_agrees_within_the_coupling_tolerance(runs, metrics, limits):
    jacobi = runs["flap_scheduled"]
    gauss_seidel = cl.run_envelope("flap_scheduled", coupling="gauss_seidel")
    other = cl.envelope_metrics(gauss_seidel, limits)
    difference = np.degrees(np.max(np.abs(gauss_seidel["wing.alpha"] - jacobi["wing.alpha"])))
    print(f"Gauss-Seidel - Jacobi: max |alpha| difference {difference:.4f} deg; "
          + ", ".join(f"{k} {other[k] / metrics['flap_scheduled'][k] - 1:+.2%}" for k in ("peak_pitch", "rms_pitch")))
    # A different coupling: not the same bits (the comparisons above would see it) ...
    assert cl.max_difference(gauss_seidel, jacobi) > 1e-6
    # ... but the same run within the tolerance the coupling order allows.
    assert difference <= COUPLING_TOLERANCE["max_alpha_deg"]
    for key in ("peak_pitch", "rms_pitch"):
        assert abs(other[key] / metrics["flap_scheduled"][key] - 1) <= COUPLING_TOLERANCE[key], key


def test_the_rust_constants_are_the_ssv():
    # The Rust master's --scenario envelope is examples/envelope.ssv, parameter for parameter.
    import re

    source = (cl.ROOT / "examples" / "closed_loop.rs").read_text()
    block = re.search(r"pub const ENVELOPE: \[\(&str, f64\); \d+\] = \[(.*?)\];", source, re.S).group(1)
    rust = {name: float(value) for name, value in re.findall(r'\("([\w.]+)", (-?[0-9.e-]+)\)', block)}
    assert rust == cl.read_parameter_set()
    assert re.search(r"pub const ENVELOPE_STOP: f64 = 60\.0;", source) and cl.ENVELOPE_STOP == 60.0


def test_the_schedule_stays_stable_at_a_5_ms_sample_period(runs, metrics, limits):
    run = cl.run_envelope("flap_scheduled", step=SLOW_STEP)
    slow = cl.envelope_metrics(run, limits)
    print(f"at {SLOW_STEP * 1e3:g} ms: " + ", ".join(f"{k} {v:.4g}" for k, v in slow.items()))
    t = run["time"]
    assert abs(t[-1] - cl.ENVELOPE_STOP) < SLOW_STEP
    # Stable over the envelope: bounded as at 1 ms (an unstable frozen-speed loop would grow
    # into the open loop's limit cycle or the flap's stops), at rest at the end, the flap within
    # its limits; and still ahead of the best fixed-gain law run at 1 ms.
    assert np.all(np.isfinite(run["wing.alpha"]))
    assert slow["peak_pitch"] <= 1.5 * metrics["flap_scheduled"]["peak_pitch"]
    assert slow["rms_pitch"] <= 1.5 * metrics["flap_scheduled"]["rms_pitch"]
    assert np.degrees(np.max(np.abs(run["wing.alpha"][t > 55]))) < 0.2
    assert slow["within_limits"] >= WITHIN_LIMITS
    best_peak = min(metrics[name]["peak_pitch"] for name in cl.FIXED_FLAP_LAWS)
    assert slow["peak_pitch"] <= PEAK_RATIO * best_peak
