"""Physics checks of the packaged FMI 2.0 FMU through fmpy (the validation suite in quick mode).

The FMU comes from $AEROELASTIC_FMU or target/fmu/2.0/AeroelasticWing.fmu (`cargo build-fmu`).
Run: /path/to/python -m pytest tests/python -q
"""

import ctypes
import gc
import math
import sys
from pathlib import Path

import numpy as np
import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
sys.path.insert(0, str(EXAMPLES))

import lco_map  # noqa: E402
import validate  # noqa: E402
import wingfmu  # noqa: E402

FMU = wingfmu.fmu_path()

MAP_CFG = dict(v=(10.0, 16.0, 4), alpha0_deg=(2.0, 17.0, 3), t_end=12.0, dt=0.01)


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    out = tmp_path_factory.mktemp("validation")
    return validate.main(["--quick", "--fmu", str(FMU), "--out", str(out), "--map", "serial"])


def test_v0_fft_peaks_match_the_seed_within_5_percent(results):
    f_alpha, f_y = results["fig4"]["peaks_alpha"]
    assert f_alpha == pytest.approx(1.9, rel=0.05)
    assert f_y == pytest.approx(2.7, rel=0.05)


def test_v0_response_decays(results):
    r = results["fig4"]
    assert r["label"] == "decay"
    assert r["amp_last_2s"] < 0.1 * r["amp_first_s"]


def test_calculated_frequencies_agree_with_the_fft(results):
    lin, (fa, fy) = results["linear"], results["fig4"]["peaks_alpha"]
    assert lin["f_alpha"] == pytest.approx(fa, rel=0.05)
    assert lin["f_y"] == pytest.approx(fy, rel=0.05)


def test_growth_above_and_decay_below_the_fmus_own_flutter_speed(results):
    r = results["fig5"]
    assert results["linear"]["V_flutter"] > 0
    assert r["rate_up"] > 0 and r["amp_up_last"] > r["amp_up_first"]
    assert r["rate_dn"] < 0 and r["amp_dn_last"] < r["amp_dn_first"]
    assert r["label_up"] == "growth"


def test_flutter_frequency_is_the_growing_motions_frequency(results):
    assert results["fig5"]["f_up_alpha"] == pytest.approx(results["linear"]["f_flutter"], rel=0.05)


def test_vg_zero_crossing_matches_the_fmus_flutter_speed(results):
    assert results["fig6"]["vg_zero_crossing"] == pytest.approx(results["linear"]["V_flutter"], rel=0.03)


def test_zeta_50_lco_matches_the_seed(results):
    r = results["fig8"]
    assert r["label"] == "lco"
    assert math.degrees(r["amp"]) == pytest.approx(14.0, rel=0.15)
    assert r["f"] == pytest.approx(3.1, rel=0.05)


def test_zeta_1_33_lco_is_far_beyond_stall(results):
    assert math.degrees(results["fig7"]["amp"]) > 2 * 15.0


def test_lco_amplitude_falls_with_zeta_and_grows_with_speed(results):
    tr = results["trends"]
    assert np.all(np.diff(tr["amp_zeta"]) < 0)
    assert np.all(np.diff(tr["amp_V"]) > 0)


def test_flutter_speed_rises_as_the_elastic_axis_moves_toward_the_cg(results):
    f6 = results["fig6"]
    v = [x for x, f in zip(f6["V_flutter"], f6["f_flutter"]) if x > 0 and f > 0]  # f = 0: divergence
    assert len(v) >= 3 and np.all(np.diff(v) > 0)


def test_map_has_lco_and_decay_regions(results):
    labels = np.array(results["fig11"]["labels"])
    assert (labels == "lco").any() and (labels == "decay").any()


def test_reset_restores_the_default_parameters():
    with wingfmu.WingFMU(FMU) as fmu:
        fmu.run({"zeta": 500.0, "alpha0": 0.05}, V_inf=5.0, t_end=0.1)
        fmu.initialize({})  # fmi2Reset, nothing set, initialize
        got = fmu.get(["zeta", "alpha0", "alpha"])
        assert got["zeta"] == pytest.approx(fmu.defaults["zeta"])
        assert got["alpha0"] == pytest.approx(fmu.defaults["alpha0"])
        assert got["alpha"] == pytest.approx(fmu.defaults["alpha0"])


def test_a_reused_instance_reproduces_a_fresh_one():
    params = {"xi": 0.09, "zeta": 50.0}
    with wingfmu.WingFMU(FMU) as fresh:
        ref = fresh.run(params, V_inf=15.0, t_end=3.0)["alpha"]
    with wingfmu.WingFMU(FMU) as reused:
        reused.run({"zeta": 500.0, "alpha0": 0.3}, V_inf=12.0, t_end=2.0)
        again = reused.run(params, V_inf=15.0, t_end=3.0)["alpha"]
    np.testing.assert_array_equal(ref, again)


_FMPY_DEFAULT_LOGGER = []


def _point_fmpys_proxy_back_at_its_default_logger():
    """simulate_fmu(logger=...) leaves fmpy's proxy pointing at that run's freed logger; later
    instances on fmpy's default callbacks would log through it. Point it at fmpy's printer again,
    held here for the process's life."""
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
    from fmpy.logging import addLoggerProxy

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(printLogMessage)
    addLoggerProxy(ctypes.byref(callbacks))
    _FMPY_DEFAULT_LOGGER.append(callbacks)


def test_each_instance_keeps_its_own_messages_whatever_is_made_and_freed_after_it():
    """fmpy's logger proxy forwards every message through one process-wide pointer that each
    instantiation re-points. A long-lived instance's warning once went to the logger of an
    instance made and freed after it: lost, or a segfault when that memory was reused (CI,
    in the serial sweep). It must reach its own instance's list, after fmpy's own callbacks
    have been made and dropped too."""
    import fmpy

    past_stall = {"alpha0": math.radians(17.0)}  # above alpha_stall: one warning per initialization
    first = wingfmu.WingFMU(FMU)
    try:
        first.initialize(past_stall)
        with wingfmu.WingFMU(FMU) as second:
            second.initialize(past_stall)
            second_messages = second.messages
        del second
        try:  # fmpy's own proxy re-pointed at a logger that is freed when the run returns
            fmpy.simulate_fmu(
                str(FMU), stop_time=0.01, output_interval=0.01, start_values=past_stall,
                logger=lambda *args: None,
            )
        finally:
            _point_fmpys_proxy_back_at_its_default_logger()
        gc.collect()
        first.initialize(past_stall)
        warnings = [m for s, m in first.messages if s == 1 and "alpha_stall" in m]
        assert len(warnings) == 2, first.messages
        assert len(second_messages) == 1 and "alpha_stall" in second_messages[0][1]
        assert all("%s" not in m for _, m in first.messages)  # formatted by the proxy
    finally:
        first.close()


def test_dask_sweep_equals_a_serial_run_of_the_same_grid():
    V, a0, lab_s, amp_s = lco_map.run_serial(FMU, MAP_CFG, lco_map.BASE, progress=False)
    V2, a02, lab_d, amp_d, _ = lco_map.run_dask(FMU, MAP_CFG, lco_map.BASE, n_workers=2, progress=False)
    np.testing.assert_array_equal(V, V2)
    np.testing.assert_array_equal(lab_s, lab_d)
    np.testing.assert_array_equal(amp_s, amp_d)
    assert (lab_s == "lco").any() and (lab_s == "decay").any()
