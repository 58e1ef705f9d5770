"""Plotting for the validation suite: analogues of the seed's Figs. 4-8, 10 and 11.

The functions here only draw; the runs come from ``validate.py`` and ``lco_map.py``.
Run ``python examples/validate.py`` to regenerate every figure in ``docs/figures/``.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import wingfmu  # noqa: E402

DPI = 110


def _save(fig, path):
    """Save at ~110 dpi, quantised to a 128-colour palette to keep the PNGs small."""
    import io

    from PIL import Image

    buf = io.BytesIO()
    fig.savefig(buf, dpi=DPI, format="png")
    plt.close(fig)
    buf.seek(0)
    img = Image.open(buf).convert("RGB").quantize(colors=128, method=Image.Quantize.MEDIANCUT)
    img.save(path, optimize=True)


def response(run, title, path, fft_window=(None, None), fft_fmax=6.0):
    """Plunge and pitch time histories, their FFTs and phase-plane portraits (2 x 3 panels)."""
    t = run.t
    y_mm, ydot = run["y"] * 1e3, run["y_dot"] * 1e3
    al, aldot = np.degrees(run["alpha"]), np.degrees(run["alpha_dot"])
    t0, t1 = fft_window
    fig, ax = plt.subplots(2, 3, figsize=(12, 6.4), gridspec_kw={"width_ratios": [1.6, 1, 1]})
    rows = [
        ("plunge y (mm, + down)", "dy/dt (mm/s)", y_mm, ydot, run["y"], "C0"),
        ("pitch alpha (deg, + nose up)", "d alpha/dt (deg/s)", al, aldot, run["alpha"], "C3"),
    ]
    for i, (label, rlabel, x, xd, raw, c) in enumerate(rows):
        ax[i, 0].plot(t, x, c, lw=0.8)
        ax[i, 0].set_xlabel("time t (s)")
        ax[i, 0].set_ylabel(label)
        ax[i, 0].grid(alpha=0.3)
        f, X = wingfmu.spectrum(t, x, t0, t1)
        m = f <= fft_fmax
        ax[i, 1].plot(f[m], X[m], c, lw=1.0)
        peaks = sorted(wingfmu.fft_peaks(t, raw, t0, t1, n=2, fmax=fft_fmax, min_rel=0.05))
        for p in peaks:
            ax[i, 1].axvline(p, color="k", ls=":", lw=0.8)
        ax[i, 1].text(0.97, 0.95, "peaks: " + ", ".join(f"{p:.2f}" for p in peaks) + " Hz",
                      transform=ax[i, 1].transAxes, ha="right", va="top", fontsize=8,
                      bbox=dict(fc="w", ec="0.7", alpha=0.9))
        win = f"{t0 if t0 is not None else t[0]:g}-{t1 if t1 is not None else t[-1]:g} s"
        ax[i, 1].set_xlabel("frequency (Hz)")
        ax[i, 1].set_ylabel("FFT amplitude (" + ("mm" if i == 0 else "deg") + ")")
        ax[i, 1].set_title(f"FFT, window {win}", fontsize=9)
        ax[i, 1].grid(alpha=0.3)
        ax[i, 2].plot(x, xd, c, lw=0.5)
        ax[i, 2].plot(x[0], xd[0], "ko", ms=4, label="start")
        ax[i, 2].plot(x[-1], xd[-1], "ks", ms=4, mfc="w", label="end")
        ax[i, 2].set_xlabel(label.split(" (")[0] + (" (mm)" if i == 0 else " (deg)"))
        ax[i, 2].set_ylabel(rlabel)
        ax[i, 2].set_title("phase plane", fontsize=9)
        ax[i, 2].legend(fontsize=8, loc="upper right")
        ax[i, 2].grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    _save(fig, path)


def ea_sweep(x_ea, v_f, f_f, vg, path, seed_points=None, v_flutter_ref=None, v_div=None):
    """Fig. 6 analogue (flutter and divergence speed, flutter frequency vs elastic axis) with the V-g diagram.

    ``v_div`` are the FMU's V_divergence values (0 = none); without them (an FMU that reported
    divergence as V_flutter with f_flutter = 0) those points are drawn as divergence instead.
    """
    fig, ax = plt.subplots(2, 2, figsize=(11, 7))
    x_ea = np.asarray(x_ea) * 100
    v_f = np.asarray(v_f, dtype=float)
    f_f = np.asarray(f_f, dtype=float)
    has = (v_f > 0) & (f_f > 0)
    if v_div is not None:
        v_d = np.asarray(v_div, dtype=float)
    else:
        v_d = np.where((v_f > 0) & (f_f == 0), v_f, np.nan)
    div = np.isfinite(v_d) & (v_d > 0)
    ax[0, 0].plot(x_ea[has], v_f[has], "o-", color="C0", label="FMU V_flutter (oscillatory mode, f_flutter > 0)")
    if div.any():
        ax[0, 0].plot(x_ea[div], v_d[div], "v--", color="C2", label="FMU V_divergence (static, real eigenvalue)")
    # the linearly stable region: below the lower of the two speeds where either exists
    top = np.fmin(np.where(has, v_f, np.nan), np.where(div, v_d, np.nan))
    ok = np.isfinite(top)
    if ok.any():
        ax[0, 0].fill_between(x_ea[ok], 0, top[ok], color="0.85", alpha=0.6, lw=0, label="linearly stable")
    none = ~has
    if none.any():
        ax[0, 0].plot(x_ea[none], np.zeros(none.sum()), "x", color="k", label="no flutter found (V_flutter = 0)")
    if seed_points:
        ax[0, 0].plot(*zip(*[(100 * x, v) for x, v, _ in seed_points]), "r*", ms=10,
                      label="seed (Fig. 5 / text)")
        ax[0, 1].plot(*zip(*[(100 * x, f) for x, _, f in seed_points]), "r*", ms=10, label="seed")
    ax[0, 0].axvline(100 * wingfmu.X_CG_OVER_C, color="gray", ls="--", lw=0.8, label="c.g. (41 % chord)")
    ax[0, 0].set_xlabel("elastic axis x_ea / c (% chord)")
    ax[0, 0].set_ylabel("critical speed (m/s)")
    finite = np.concatenate([v_f[has], v_d[div]])
    if finite.size:
        ax[0, 0].set_ylim(0, min(1.15 * finite.max(), 3 * np.median(finite)))
    ax[0, 0].set_title("flutter and divergence speed vs elastic-axis position")
    ax[0, 0].legend(fontsize=7, loc="upper right")
    ax[0, 0].grid(alpha=0.3)
    ax[0, 1].plot(x_ea[has], f_f[has], "s-", color="C1", label="FMU f_flutter (flutter points)")
    ax[0, 1].set_xlabel("elastic axis x_ea / c (% chord)")
    ax[0, 1].set_ylabel("flutter frequency (Hz)")
    ax[0, 1].set_title("flutter frequency vs elastic-axis position")
    ax[0, 1].legend(fontsize=8)
    ax[0, 1].grid(alpha=0.3)
    V = vg["V"]
    for key, lab, c in (("pitch", "pitch-dominated mode", "C3"), ("plunge", "plunge-dominated mode", "C0")):
        ax[1, 0].plot(V, 100 * np.asarray(vg[key + "_zeta"]), "o-", ms=3, color=c, label=lab)
        ax[1, 1].plot(V, vg[key + "_f"], "o-", ms=3, color=c, label=lab)
    ax[1, 0].axhline(0, color="k", lw=0.8)
    for a in (ax[1, 0], ax[1, 1]):
        if v_flutter_ref:
            a.axvline(v_flutter_ref, color="gray", ls="--", lw=0.8,
                      label=f"FMU V_flutter = {v_flutter_ref:.2f} m/s")
        a.set_xlabel("freestream velocity V (m/s)")
        a.legend(fontsize=8)
        a.grid(alpha=0.3)
    ax[1, 0].set_ylabel("damping ratio (%)")
    ax[1, 0].set_title("V-g: damping (estimated from FMU free responses)", fontsize=10)
    ax[1, 1].set_ylabel("frequency (Hz)")
    ax[1, 1].set_title("V-g: frequency (estimated from FMU free responses)", fontsize=10)
    fig.suptitle("Fig. 6 analogue: linear springs, c.g. at 41 % chord (default EA 27.5 %)")
    fig.tight_layout()
    _save(fig, path)


def lco_map(V, alpha0, labels, amps, path, title, v_flutter=None):
    """Fig. 11 analogue: which (V, alpha0) end in an LCO (shaded, coloured by amplitude)."""
    V, a0 = np.asarray(V), np.degrees(np.asarray(alpha0))
    lco = labels == "lco"
    fig, ax = plt.subplots(figsize=(8.5, 5.2))
    dv = (V[1] - V[0]) / 2 if len(V) > 1 else 0.5
    da = (a0[1] - a0[0]) / 2 if len(a0) > 1 else 0.5
    amp = np.where(lco, np.degrees(amps), np.nan)
    im = ax.imshow(amp.T, origin="lower", aspect="auto", cmap="viridis",
                   extent=(V[0] - dv, V[-1] + dv, a0[0] - da, a0[-1] + da))
    cb = fig.colorbar(im, ax=ax)
    cb.set_label("LCO pitch amplitude (deg)")
    other = labels == "growth"
    if other.any():
        iv, ia = np.nonzero(other)
        ax.plot(V[iv], a0[ia], "r^", ms=3, label="growing at end of run")
    iv, ia = np.nonzero(labels == "decay")
    ax.plot(V[iv], a0[ia], ".", color="0.6", ms=2.5, label="decays / sticks (no LCO)")
    if v_flutter:
        ax.axvline(v_flutter, color="r", ls="--", lw=1, label=f"linear V_flutter = {v_flutter:.2f} m/s")
    ax.set_xlabel("freestream velocity V (m/s)")
    ax.set_ylabel("initial pitch angle alpha0 (deg)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8, loc="upper left", framealpha=0.9)
    fig.tight_layout()
    _save(fig, path)


def amplitude_trends(zetas, amp_zeta, speeds, amp_speed, path, v_fix):
    """LCO amplitude vs zeta (at fixed V) and vs V (zeta = 50)."""
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].semilogx(zetas, np.degrees(amp_zeta), "o-")
    ax[0].set_xlabel("cubic pitch stiffness zeta (1/rad^2)")
    ax[0].set_ylabel("LCO pitch amplitude (deg)")
    ax[0].set_title(f"xi = 0.09, V = {v_fix:.2f} m/s", fontsize=10)
    ax[0].grid(alpha=0.3, which="both")
    ax[1].plot(speeds, np.degrees(amp_speed), "o-", color="C1")
    ax[1].set_xlabel("freestream velocity V (m/s)")
    ax[1].set_ylabel("LCO pitch amplitude (deg)")
    ax[1].set_title("xi = 0.09, zeta = 50", fontsize=10)
    ax[1].grid(alpha=0.3)
    fig.suptitle("LCO pitch amplitude vs cubic pitch stiffness zeta (left) and vs V (right)")
    fig.tight_layout()
    _save(fig, path)


def deg(x):
    return math.degrees(x)
