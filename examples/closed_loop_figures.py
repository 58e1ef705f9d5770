"""The figures of the closed loop (README, "Coupling the wing with your own controller").

- docs/figures/closed_loop.png: the Fig. 8 wing (xi = 0.09, zeta = 50) at 15 m/s, the limit
  cycle, then the controller switched on at t_on = 15 s (both laws): pitch and actuator moment,
  with the saturation +-M_max.
- docs/figures/tunnel_sweep.png: the tunnel's up-and-down schedule run from V0 = 18 m/s down to
  V1 = 4 m/s and back (the wing released at 10 deg at the top, so it starts in its LCO), then
  held at 18 m/s; controller off. Pitch amplitude against V_inf on the way down and on the way
  up, with the seed's Coulomb friction and without it.

- docs/figures/envelope.png: the envelope run (closed_loop.py ENVELOPE_LAWS, examples/envelope.ssv):
  0 -> 26 -> 0 m/s in 60 s in Dryden turbulence, the wing from rest; pitch and flap amplitude
  against V_inf, on the way up and on the way down, for the controller off, each fixed-gain flap
  law and the schedule, and the pitch against time.

All runs go through the FMUs with the Python master of closed_loop.py (FMI 2.0).

    .venv/bin/python examples/closed_loop_figures.py            # after `cargo build-fmu`
    .venv/bin/python examples/closed_loop_figures.py envelope   # docs/figures/envelope.png only
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import closed_loop as cl  # noqa: E402

FIGURES = cl.ROOT / "docs" / "figures"

#: The sweep: 18 -> 4 m/s from 10 to 110 s, back to 18 m/s at 210 s, held to 300 s.
SWEEP = dict(tunnel__schedule=cl.SCHEDULE["up_and_down"], tunnel__V0=18.0, tunnel__V1=4.0,
             tunnel__t_start=10.0, tunnel__t_end=110.0, tunnel__t_hold=0.0, controller__enabled=0)
SWEEP_STOP = 300.0
#: The pitch amplitude (deg) above which the wing counts as in its LCO.
LCO_THRESHOLD = 2.0
#: Colours and labels of the laws of closed_loop.LAW and closed_loop.ENVELOPE_LAWS.
LAW_COLOURS = {"linear": "tab:blue", "feedback_linearisation": "tab:red", "open_loop": "0.6",
               "flap_state_feedback": "tab:green", "flap_state_feedback_gust_preset": "tab:orange",
               "flap_feedback_linearisation": "tab:purple", "flap_scheduled": "tab:blue"}
LAW_LABELS = {"linear": "linear state feedback", "feedback_linearisation": "feedback linearisation",
              "open_loop": "controller off",
              "flap_state_feedback": "flap state feedback (15 m/s defaults)",
              "flap_state_feedback_gust_preset": "flap state feedback (gust preset, 8 m/s)",
              "flap_feedback_linearisation": "flap feedback linearisation (M_beta at 15 m/s)",
              "flap_scheduled": "flap scheduled in V_inf"}


def envelope(run: dict, window: float = 1.0):
    """Per window of `window` s (3 LCO periods): end time, mean V_inf, max |alpha| (deg)."""
    h = run["time"][1] - run["time"][0]
    n = int(round(window / h))
    count = len(run["time"]) // n
    shape = (count, n)
    t = run["time"][: count * n].reshape(shape)[:, -1]
    v = run["tunnel.V_inf"][: count * n].reshape(shape).mean(axis=1)
    a = np.degrees(np.abs(run["wing.alpha"][: count * n].reshape(shape)).max(axis=1))
    return t, v, a


def crossings(t, v, a, turn: float):
    """The speeds where the amplitude falls below the threshold before the turn (way down) and
    rises above it after the turn (way up, hold included); None where it does not."""
    down = [(vi, ti) for ti, vi, ai in zip(t, v, a) if ti <= turn and ai < LCO_THRESHOLD]
    up = [(vi, ti) for ti, vi, ai in zip(t, v, a) if ti > turn and ai > LCO_THRESHOLD]
    return (down[0] if down else None), (up[0] if up else None)


def closed_loop_figure(path: Path) -> dict:
    system = cl.read_system()
    t_on = system.parameters["controller.t_on"]
    m_max = system.parameters["controller.M_max"]
    off = cl.run_master(2, controller__enabled=0)
    runs = {law: cl.run_master(2, law=law) for law in cl.LAW}
    fig, (ax_a, ax_m, ax_z) = plt.subplots(3, 1, figsize=(9, 9), constrained_layout=True)
    t = off["time"]
    ax_a.plot(t, np.degrees(off["wing.alpha"]), color="0.75", lw=0.8, label="controller off")
    colours, labels = LAW_COLOURS, LAW_LABELS
    for law, run in runs.items():
        ax_a.plot(t, np.degrees(run["wing.alpha"]), color=colours[law], lw=0.8, label=labels[law])
        ax_m.plot(t, run["controller.M_cmd"], color=colours[law], lw=0.8, label=labels[law])
        zoom = (t > t_on - 0.2) & (t < t_on + 2.5)
        ax_z.plot(t[zoom], run["controller.M_demand"][zoom], color=colours[law], lw=0.6, ls=":",
                  label=f"{labels[law]}: law's command M_demand")
        ax_z.plot(t[zoom], run["controller.M_cmd"][zoom], color=colours[law], lw=1.2,
                  label=f"{labels[law]}: actuator M_cmd")
    for ax in (ax_a, ax_m):
        ax.axvline(t_on, color="k", lw=0.8, ls="--")
    for ax in (ax_m, ax_z):
        for s in (m_max, -m_max):
            ax.axhline(s, color="k", lw=0.6, ls="-.")
        ax.set_ylabel("moment (N.m)")
    ax_a.set_ylabel("pitch alpha (deg)")
    ax_a.set_title("Fig. 8 wing (xi = 0.09, zeta = 50) at 15 m/s: LCO, controller on at "
                   f"t_on = {t_on:g} s")
    ax_a.legend(loc="upper right", fontsize=8)
    ax_m.set_title(f"Actuator moment M_cmd (wing's M_ext); dash-dot: saturation +-M_max = {m_max:g} N.m")
    ax_z.set_ylim(-3 * m_max, 3 * m_max)
    ax_z.set_title("The first 2.5 s after switch-on: the law's command is clipped to +-M_max and lagged")
    ax_z.legend(loc="lower right", fontsize=7, ncol=2)
    ax_z.set_xlabel("time (s)")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    stop = system.stop_time
    summary = {"lco": cl.pitch_amplitude(off, stop - 5, stop)}
    for law, run in runs.items():
        summary[law] = (cl.pitch_amplitude(run, stop - 5, stop), float(np.max(np.abs(run["controller.M_cmd"]))))
    return summary


def sweep_figure(path: Path) -> dict:
    cases = {
        "seed's Coulomb friction": {},
        "no friction (mu_y = mu_alpha = 0)": dict(wing__mu_y=0.0, wing__mu_alpha=0.0),
    }
    turn = SWEEP["tunnel__t_end"] + SWEEP["tunnel__t_hold"]
    back = turn + (SWEEP["tunnel__t_end"] - SWEEP["tunnel__t_start"])
    v_flutter = cl.wing_flutter_speed()
    fig, axes = plt.subplots(2, 2, figsize=(11, 8), constrained_layout=True)
    summary = {}
    for row, (name, friction) in zip(axes, cases.items()):
        run = cl.run_master(2, stop_time=SWEEP_STOP, **SWEEP, **friction)
        t, v, a = envelope(run)
        down, up = crossings(t, v, a, turn)
        summary[name] = (down, up)
        ax_t, ax_v = row
        ax_t.plot(run["time"], np.degrees(run["wing.alpha"]), lw=0.3, color="tab:gray")
        ax_t.set_ylabel("pitch alpha (deg)")
        ax_t.set_title(name)
        twin = ax_t.twinx()
        twin.plot(run["time"], run["tunnel.V_inf"], color="tab:green")
        twin.set_ylabel("V_inf (m/s)", color="tab:green")
        going_down = t <= turn
        ax_v.plot(v[going_down], a[going_down], color="tab:red", marker=".", ms=3, lw=0.8,
                  label="way down (from the LCO at 18 m/s)")
        ax_v.plot(v[~going_down & (t <= back)], a[~going_down & (t <= back)], color="tab:blue",
                  marker=".", ms=3, lw=0.8, label="way up")
        held = t > back
        ax_v.plot(v[held], a[held], color="tab:purple", marker="x", ms=4, lw=0,
                  label=f"held at 18 m/s for {SWEEP_STOP - back:g} s")
        ax_v.axvline(v_flutter, color="k", lw=0.7, ls="--")
        ax_v.text(v_flutter + 0.1, 0.9 * max(a.max(), 1.0), f"V_flutter\n{v_flutter:.2f} m/s", fontsize=8)
        ax_v.axhline(LCO_THRESHOLD, color="0.6", lw=0.6, ls=":")
        ax_v.set_ylabel("pitch amplitude, max |alpha| per 1 s (deg)")
        ax_v.set_title(name)
        ax_v.legend(fontsize=8, loc="upper left")
    axes[1][0].set_xlabel("time (s)")
    axes[1][1].set_xlabel("V_inf (m/s)")
    fig.suptitle("Slow down-and-up tunnel ramp 18 -> 4 -> 18 m/s (0.14 m/s per s, fan lag 2 s), controller off")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return summary


def envelope_figure(path: Path) -> dict:
    """The envelope run with every law of closed_loop.ENVELOPE_LAWS; returns their measures."""
    limits = cl.servo_limits()
    runs = {name: cl.run_envelope(name) for name in cl.ENVELOPE_LAWS}
    turn = 30.0  # the middle of the 4 s hold at the top
    fig, (ax_a, ax_b, ax_t) = plt.subplots(3, 1, figsize=(9, 11), constrained_layout=True)
    for name, run in runs.items():
        colour, label = LAW_COLOURS[name], LAW_LABELS[name]
        t, v, a = envelope(run, window=0.5)
        _, _, b = envelope({**run, "wing.alpha": run["wing.beta"]}, window=0.5)
        up = t <= turn
        ax_a.plot(v[up], a[up], color=colour, lw=1.0, label=f"{label}, way up")
        ax_a.plot(v[~up], a[~up], color=colour, lw=1.0, ls="--", label="way down")
        if name != "open_loop":
            ax_b.plot(v[up], b[up], color=colour, lw=1.0, label=f"{label}, way up")
            ax_b.plot(v[~up], b[~up], color=colour, lw=1.0, ls="--", label="way down")
        ax_t.plot(run["time"], np.degrees(run["wing.alpha"]), color=colour, lw=0.5, label=label)
    v_flutter = cl.wing_flutter_speed()
    for ax in (ax_a, ax_b):
        ax.axvline(v_flutter, color="k", lw=0.7, ls=":")
        ax.text(v_flutter + 0.1, 0.02, f"V_flutter {v_flutter:.2f} m/s", transform=ax.get_xaxis_transform(),
                fontsize=8)
        ax.set_xlabel("V_inf (m/s)")
        ax.grid(True, lw=0.3)
    ax_a.set_yscale("log")
    ax_a.set_ylim(0.01, 40)
    ax_a.set_ylabel("pitch amplitude, max |alpha| per 0.5 s (deg)")
    # The legend of both panels in the flap panel's empty middle, where it hides no curve.
    handles, labels = ax_a.get_legend_handles_labels()
    ax_b.legend(handles, labels, fontsize=7, ncol=2, loc="center left", title="pitch and flap panels",
                title_fontsize=7)
    ax_a.set_title("Envelope run: tunnel 0 -> 26 -> 0 m/s in 60 s (fan lag 2 s), Dryden turbulence "
                   "sigma_w = 0.3 m/s, L_w = 2.5 m, the Fig. 8 wing from rest", fontsize=9)
    ax_b.axhline(np.degrees(limits[0]), color="k", lw=0.7, ls="-.")
    ax_b.text(0.3, np.degrees(limits[0]) * 1.02, "end stops beta_max", fontsize=8)
    ax_b.set_ylabel("flap amplitude, max |beta| per 0.5 s (deg)")
    ax_b.set_ylim(0, 17)
    ax_t.set_xlabel("time (s)")
    ax_t.set_ylabel("pitch alpha (deg)")
    ax_t.set_ylim(-4, 4)
    ax_t.set_title("Pitch against time (the open loop's limit cycle runs off the axis, to 20 deg)", fontsize=9)
    twin = ax_t.twinx()
    twin.plot(runs["open_loop"]["time"], runs["open_loop"]["tunnel.V_inf"], color="k", lw=0.8)
    twin.set_ylabel("V_inf (m/s), black")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return {name: cl.envelope_metrics(run, limits) for name, run in runs.items()}


def main() -> int:
    FIGURES.mkdir(parents=True, exist_ok=True)
    if sys.argv[1:] == ["envelope"]:
        print(cl.envelope_table(envelope_figure(FIGURES / "envelope.png")))
        return 0
    s = closed_loop_figure(FIGURES / "closed_loop.png")
    print(f"open-loop LCO over the last 5 s: {s['lco']:.3f} deg")
    for law in cl.LAW:
        amp, peak = s[law]
        print(f"{law}: last 5 s {amp:.4f} deg ({100 * (1 - amp / s['lco']):.2f} % less), peak M_cmd {peak:.4f} N.m")
    for name, (down, up) in sweep_figure(FIGURES / "tunnel_sweep.png").items():
        text_down = f"{down[0]:.2f} m/s (t = {down[1]:.0f} s)" if down else "never"
        text_up = f"{up[0]:.2f} m/s (t = {up[1]:.0f} s)" if up else "never (up to 18 m/s and the hold)"
        print(f"{name}: LCO disappears on the way down at {text_down}; appears on the way up at {text_up}")
    print(cl.envelope_table(envelope_figure(FIGURES / "envelope.png")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
