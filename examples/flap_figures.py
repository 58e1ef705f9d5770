"""The figures of the flap (README, "The flap, its servo and gusts" and "Through the flap").

- docs/figures/flap_effectiveness.png: the flap's steady lift per radian against airspeed, the
  wing held rigid (thin-airfoil theory's 2 T10) and free on its springs, whose twist cancels it
  at V_reversal (examples/flap_effectiveness.rs, the library); and the steady pitch per radian
  of flap command.
- docs/figures/flap_closed_loop.png: the Fig. 8 wing at 15 m/s, the limit cycle, then the
  controller's flap laws switched on at t_on = 15 s: pitch, and the flap with its end stops;
  through the three FMUs with the Python master of closed_loop.py (FMI 2.0).

    .venv/bin/python examples/flap_figures.py      # after `cargo build-fmu`
"""

from __future__ import annotations

import io
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import closed_loop as cl  # noqa: E402

FIGURES = cl.ROOT / "docs" / "figures"


def effectiveness() -> tuple[dict, dict[str, float]]:
    """The CSV of examples/flap_effectiveness.rs, and its speeds from the comment lines."""
    out = subprocess.run(wingfmu.cargo_example("flap_effectiveness"),
                         cwd=cl.ROOT, check=True, capture_output=True, text=True).stdout
    speeds = {}
    for line in out.splitlines():
        if line.startswith("# "):
            name, value = line[2:].split(" = ")
            speeds[name] = float(value.split()[0]) if value[0].isdigit() else float("nan")
    table = "\n".join(line for line in out.splitlines() if not line.startswith("#"))
    data = np.genfromtxt(io.StringIO(table), delimiter=",", names=True)
    return {name: np.asarray(data[name]) for name in data.dtype.names}, speeds


def effectiveness_figure(path: Path) -> dict[str, float]:
    data, speeds = effectiveness()
    fig, (lift, pitch) = plt.subplots(2, 1, figsize=(7, 6.5), sharex=True)
    v = data["V_inf"]
    lift.plot(v, data["lift_rigid"], "--", color="grey", label="wing held rigid (2 T10)")
    elastic = np.where(np.abs(data["lift_elastic"]) < 200, data["lift_elastic"], np.nan)
    lift.plot(v, elastic, color="C0", label="wing on its springs")
    lift.axhline(0, color="black", lw=0.6)
    pitch.plot(v, np.where(np.abs(data["pitch_per_flap"]) < 5, data["pitch_per_flap"], np.nan),
               color="C1")
    pitch.axhline(0, color="black", lw=0.6)
    for axis in (lift, pitch):
        for name, style in (("V_reversal", "C3"), ("V_flutter", "C2"), ("V_divergence", "C4")):
            if np.isfinite(speeds[name]):
                axis.axvline(speeds[name], color=style, ls=":", lw=1.2,
                             label=f"{name} = {speeds[name]:.2f} m/s" if axis is lift else None)
    lift.set_ylabel("steady lift per flap angle (N/rad)")
    lift.set_ylim(-60, 120)
    lift.legend(loc="upper left", fontsize=8)
    lift.set_title("Flap effectiveness, c_h = 0.5 (Fig. 8 wing, steady)")
    pitch.set_ylabel("steady pitch per flap angle (rad/rad)")
    pitch.set_ylim(-3, 0.5)
    pitch.set_xlabel("V_inf (m/s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return speeds


def closed_loop_figure(path: Path) -> dict[str, float]:
    system = cl.read_system()
    t_on = system.parameters["controller.t_on"]
    runs = {
        "controller off": cl.run_master(2, controller__enabled=0),
        "flap: LQR state feedback": cl.run_master(2, law="flap_state_feedback"),
        "flap: feedback linearisation": cl.run_master(2, law="flap_feedback_linearisation"),
    }
    fig, (pitch, flap) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    summary = {}
    for (name, run), color in zip(runs.items(), ("grey", "C0", "C1")):
        pitch.plot(run["time"], np.degrees(run["wing.alpha"]), color=color, lw=0.8, label=name)
        flap.plot(run["time"], np.degrees(run["wing.beta"]), color=color, lw=0.8)
        summary[name] = cl.pitch_amplitude(run, system.stop_time - 5, system.stop_time)
    beta_max = np.degrees(0.2618)
    for sign in (1, -1):
        flap.axhline(sign * beta_max, color="C3", ls=":", lw=1)
    for axis in (pitch, flap):
        axis.axvline(t_on, color="black", ls="--", lw=0.8)
    pitch.set_ylabel("alpha (deg)")
    pitch.legend(loc="upper left", fontsize=8)
    pitch.set_title("Fig. 8 wing at 15 m/s: flap laws switched on at t = 15 s")
    flap.set_ylabel("beta (deg), end stops dotted")
    flap.set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return summary


def main() -> int:
    FIGURES.mkdir(parents=True, exist_ok=True)
    speeds = effectiveness_figure(FIGURES / "flap_effectiveness.png")
    print("flap effectiveness:", speeds)
    for name, amplitude in closed_loop_figure(FIGURES / "flap_closed_loop.png").items():
        print(f"{name}: max |alpha| over the last 5 s {amplitude:.4f} deg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
