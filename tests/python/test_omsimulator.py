"""The closed loop's SSP in OMSimulator (OpenModelica's SSP master), a master we did not write.

OMSimulator reads a system's type and master algorithm only from its own ``org.openmodelica``
annotation, which examples/closed_loop.ssd carries. Skipped unless OMSimulator is found:
$OMSIMULATOR, ``OMSimulator`` on the PATH, or ~/.cache/omsimulator-3.0.0/bin/OMSimulator
(what scripts/build-omsimulator.sh builds).
"""

import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import closed_loop as cl


def omsimulator():
    candidates = [os.environ.get("OMSIMULATOR"), shutil.which("OMSimulator"),
                  str(Path.home() / ".cache" / "omsimulator-3.0.0" / "bin" / "OMSimulator")]
    for candidate in candidates:
        if candidate and Path(candidate).is_file():
            return candidate
    pytest.skip("OMSimulator not found (scripts/build-omsimulator.sh builds it)")


def run_omsimulator(tmp_path: Path, extra_parameters: str = "", stop_time: float = 30.0,
                    ssd: str | None = None) -> dict:
    """OMSimulator on the SSP of the SSD (or of the SSD text ``ssd``), with extra ssv:Parameter
    lines: the result as {"component.variable": array} plus "time"."""
    executable = omsimulator()
    ssd = cl.SSD.read_text() if ssd is None else ssd
    anchor = '              <ssv:Parameter name="gust.kind">'
    assert anchor in ssd
    ssd_path = tmp_path / "closed_loop.ssd"
    ssd_path.write_text(ssd.replace(anchor, extra_parameters + anchor))
    ssp = cl.make_ssp(tmp_path / "closed_loop.ssp", ssd_path)
    result = tmp_path / "result.csv"
    done = subprocess.run([executable, str(ssp), f"--resultFile={result}", f"--stopTime={stop_time:g}"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0 and "0 errors" in done.stdout, done.stdout + done.stderr
    data = np.genfromtxt(result, delimiter=",", names=True, deletechars="")
    prefix = "closed_loop.closed_loop."
    return {name.removeprefix(prefix): np.asarray(data[name]) for name in data.dtype.names}


def amplitude(run: dict, start: float, end: float) -> float:
    t = run["time"]
    return float(np.degrees(np.max(np.abs(run["wing.alpha"][(t > start) & (t <= end)]))))


@pytest.mark.parametrize("law, parameters", [
    ("linear", ""),
    ("flap_state_feedback",
     '              <ssv:Parameter name="controller.law"><ssv:Integer value="3"/></ssv:Parameter>\n'
     '              <ssv:Parameter name="controller.flap_law"><ssv:Integer value="2"/></ssv:Parameter>\n'),
])
def test_omsimulator_runs_the_closed_loop_and_suppresses_the_lco(tmp_path, law, parameters):
    run = run_omsimulator(tmp_path, parameters)
    # OMSimulator's fixed-step master on the SSD's communication step.
    assert np.allclose(np.diff(np.unique(run["time"])), cl.read_system().step)
    ours = cl.run_master(2, law=law)
    lco, last = amplitude(run, 10, 15), amplitude(run, 25, 30)
    our_last = cl.pitch_amplitude(ours, 25, 30)
    print(f"{law}: OMSimulator LCO {lco:.3f} deg, last 5 s {last:.4f} deg; ours {our_last:.4f} deg")
    assert lco > 12.0
    assert last <= 0.1 * lco
    # OMSimulator initialises the connections from the start values, where ours start at 0:
    # the runs differ in detail, not in what the controller achieves.
    assert abs(last - our_last) <= 0.1 * our_last


def envelope_ssd(law: str) -> str:
    """The SSD with its parameter binding overridden by the envelope run's (examples/envelope.ssv)
    and the law's: each ssv:Parameter replaced where the SSD has it, added where it has not."""
    _, overrides = cl.envelope_scenario(law)
    values = {key.replace("__", ".", 1): value for key, value in overrides.items()}
    values.update(cl.LAW[cl.ENVELOPE_LAWS[law][0]])
    ssd = cl.SSD.read_text()
    anchor = '              <ssv:Parameter name="gust.kind">'
    integers = ("tunnel.schedule", "gust.kind", "gust.seed", "controller.law", "controller.flap_law")
    for name, value in values.items():
        kind = "Integer" if name in integers else "Real"
        text = f"{int(value)}" if kind == "Integer" else f"{value!r}"
        line = f'              <ssv:Parameter name="{name}"><ssv:{kind} value="{text}"/></ssv:Parameter>\n'
        existing = re.search(rf'              <ssv:Parameter name="{re.escape(name)}">.*?</ssv:Parameter>\n', ssd)
        if existing:
            ssd = ssd.replace(existing.group(0), line)
        else:
            ssd = ssd.replace(anchor, line + anchor)
    return ssd


@pytest.mark.parametrize("law", ["flap_state_feedback", "flap_scheduled"])
def test_omsimulator_runs_the_envelope_run(tmp_path, law):
    # The envelope run (test_envelope.py) in a master we did not write: the same run within the
    # tolerance of a different coupling order (test_envelope.COUPLING_TOLERANCE, measured there
    # between our Jacobi and Gauss-Seidel masters), the flap within its limits.
    from test_envelope import COUPLING_TOLERANCE

    run = run_omsimulator(tmp_path, stop_time=cl.ENVELOPE_STOP, ssd=envelope_ssd(law))
    ours = cl.run_envelope(law)
    limits = cl.servo_limits()
    theirs, mine = cl.envelope_metrics(run, limits), cl.envelope_metrics(ours, limits)
    print(f"{law}: OMSimulator {theirs}; ours {mine}")
    for key in ("peak_pitch", "rms_pitch"):
        assert abs(theirs[key] / mine[key] - 1) <= COUPLING_TOLERANCE[key], key
    assert theirs["within_limits"] >= 95.0
