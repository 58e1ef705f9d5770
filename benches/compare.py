"""Benchmarks side by side (issue 10): the same case and simulated time, every way we can run it.

    python benches/compare.py                 # everything, about 10 minutes on 2 cores
    python benches/compare.py --quick         # fewer repeats, RK45 only, 15 s map runs, no criterion
    options: --fmu PATH  --t-end S  --map-t-end S  --skip-dask  --skip-criterion  --json PATH

Case: the seed's Fig. 8 wing (xi = 0.09, zeta = 50, V = 15 m/s, y0 = 0.0254 m, alpha0 = 0.175
rad), simulated for --t-end seconds (30) with the communication step equal to the internal step
h = 1/256 of the shorter period at V = 0 (one RK4 substep per call):

1. the library, ``Wing::advance(h)`` in a loop (examples/bench_case.rs), and ``Wing::advance(16 h)``
   (outputs every 16 steps: the samples the accuracy is measured on, which scipy is asked for);
2. the packaged FMU's binary over its C ABI, ``fmi2DoStep`` + ``fmi2GetReal`` per step, loaded
   with libloading (examples/bench_case.rs, benches/support/fmu_ffi.rs);
3. the FMU in fmpy's ``FMU2Slave`` loop (examples/wingfmu.py) and in ``fmpy.simulate_fmu``;
4. the same equations in numpy + ``scipy.integrate.solve_ivp`` (benches/scipy_wing.py, written
   from docs/spec.md; Coulomb friction as sign(velocity)), at the loosest tolerance that is at
   least as accurate as our RK4 run. Accuracy is the largest pitch error over the run against a
   reference: the library with 64 substeps per step, itself checked against solve_ivp's DOP853
   at rtol 1e-12. Tolerances are scanned in quarter decades (atol = 1e-3 rtol: y is ~1e-2 m), for
   RK45, DOP853 and LSODA; the fastest method that reaches the accuracy is the baseline;
5. the Fig. 11 sweep (40 x 20 runs of --map-t-end seconds): the Rust sweep serial and with rayon
   (examples/lco_map.rs), and fmpy + Dask (examples/lco_map.py, a LocalCluster of 2 workers),
   and whether their outcomes agree run for run;
6. criterion medians (unless --skip-criterion): one RK4 step, the naive loop of the same
   equations (benches/stepping.rs), one fmi2DoStep substep (benches/fmu_step.rs), and the sweep
   benchmark with its cost in runs and in simulated time (benches/sweep.rs); with the ratios of
   alternating blocks those benches print (robust when the machine is shared).

Prints a table with ratios and the issue's targets, and writes everything to target/compare.json.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "examples"))
sys.path.insert(0, str(ROOT / "benches"))
import scipy_wing  # noqa: E402
import wingfmu  # noqa: E402

BIN = ROOT / "target" / "release" / "examples"
FIG8 = {"xi": 0.09, "zeta": 50.0}
V = 15.0


def say(msg):
    print(f"[compare] {msg}", file=sys.stderr, flush=True)


def sh(cmd, **kw):
    say(" ".join(str(c) for c in cmd))
    return subprocess.run([str(c) for c in cmd], cwd=ROOT, check=True, text=True, capture_output=True, **kw).stdout


def bench_case(*args):
    return json.loads(sh([BIN / "bench_case", *args]).strip().splitlines()[-1])


def load_samples(path):
    return np.loadtxt(path, delimiter=",", skiprows=1)


def timed(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)), out


def fmpy_loop(path, h, n, repeat):
    """wingfmu's FMU2Slave loop: doStep + getReal(y, alpha) every step."""
    with wingfmu.WingFMU(path) as fmu:
        return timed(lambda: fmu.run(FIG8, V_inf=V, t_end=n * h, dt=h, outputs=("y", "alpha")), repeat)


def fmpy_simulate(path, h, n, repeat):
    from fmpy import simulate_fmu

    def once():
        return simulate_fmu(str(path), fmi_type="CoSimulation", start_values={**FIG8, "V_inf": V},
                            step_size=h, output_interval=h, stop_time=n * h, output=["y", "alpha"])
    return timed(once, repeat)


ATTEMPT_LIMIT_S = 60.0


def _attempt(t_end, t_eval, ref_alpha, rtol, method, queue):
    t0 = time.perf_counter()
    r = scipy_wing.simulate(t_end, t_eval=t_eval, rtol=rtol, atol=1e-3 * rtol, method=method)
    wall = time.perf_counter() - t0
    err = float(np.abs(r.y[1] - ref_alpha).max()) if r.success else float("inf")
    queue.put((err, int(r.nfev), wall))


def _attempt_in_child(t_end, t_eval, ref_alpha, rtol, method):
    """One solve_ivp run in a child process, given up after ATTEMPT_LIMIT_S (LSODA can crawl in
    its stiff mode on the sign() discontinuities); (error, evaluations, wall time)."""
    import multiprocessing as mp

    queue = mp.Queue()
    child = mp.Process(target=_attempt, args=(t_end, t_eval, ref_alpha, rtol, method, queue))
    child.start()
    child.join(ATTEMPT_LIMIT_S)
    if child.is_alive():
        child.kill()
        child.join()
        return float("inf"), -1, float("inf")
    return queue.get()


def scipy_scan(t_end, t_eval, ref_alpha, target, methods, repeat):
    """For each method, the loosest rtol (atol = 1e-3 rtol) whose largest pitch error against the
    reference is <= target: whole decades from 1e-5 down, then quarter decades between the last
    decade that missed and the first that made it. Returns its error, evaluations and median wall
    time (each run with output at the reference's sample times, as the accuracy needs)."""

    def attempt(rtol, method):
        err, nfev, wall = _attempt_in_child(t_end, t_eval, ref_alpha, rtol, method)
        say(f"  {method} rtol {rtol:.2e}: error {err:.2e} rad, {nfev} evaluations, {wall:.2f} s")
        return err, nfev, wall

    found = {}
    for method in methods:
        passed = None
        for k in range(5, 13):  # decades 1e-5 ... 1e-12
            result = attempt(10.0 ** -k, method)
            if result[0] <= target:
                passed = (k * 4, result)
                break
        if passed is None:
            say(f"  {method}: not as accurate as RK4 even at rtol 1e-12")
            continue
        q, result = passed
        for quarter in range(q - 3, q):  # looser quarter decades, loosest first
            if quarter < 20:
                continue
            trial = attempt(10.0 ** (-quarter / 4), method)
            if trial[0] <= target:
                q, result = quarter, trial
                break
        rtol = 10.0 ** (-q / 4)
        times = [result[2]] + [attempt(rtol, method)[2] for _ in range(repeat - 1)]
        found[method] = {"rtol": rtol, "atol": 1e-3 * rtol, "error": result[0], "nfev": result[1],
                         "wall_s": float(np.median(times))}
    return found


def read_map_csv(path):
    rows = list(csv.DictReader(open(path, newline="")))
    return [(float(r["V_inf_m_s"]), float(r["alpha0_rad"]), r["label"], float(r["amplitude_rad"])) for r in rows]


def compare_maps(rust_rows, py_json):
    """Run-for-run agreement of a Rust map (CSV rows) and a Python map (lco_map.py JSON)."""
    labels = np.array(py_json["labels"]).ravel()
    amps = np.array(py_json["amplitude"]).ravel()
    V = np.repeat(py_json["V"], len(py_json["alpha0"]))
    A = np.tile(py_json["alpha0"], len(py_json["V"]))
    grid = all(r[0] == v and r[1] == a for r, v, a in zip(rust_rows, V, A))
    same_label = sum(r[2] == lab for r, lab in zip(rust_rows, labels))
    same_amp = sum(r[3] == amp for r, amp in zip(rust_rows, amps))
    return {"runs": len(rust_rows), "same_grid": bool(grid), "same_label": int(same_label),
            "same_amplitude_bits": int(same_amp)}


def criterion_median(*parts):
    path = ROOT.joinpath("target", "criterion", *parts, "new", "estimates.json")
    return json.loads(path.read_text())["median"]["point_estimate"] * 1e-9  # seconds


def fmt_time(s):
    if s != s:
        return "n/a"
    for unit, scale in (("s", 1), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if s >= scale:
            return f"{s / scale:.3g} {unit}"
    return f"{s / 1e-9:.3g} ns"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu", help="AeroelasticWing.fmu (default: $AEROELASTIC_FMU or target/fmu/2.0/, built if missing)")
    p.add_argument("--t-end", type=float, default=30.0, help="simulated time of the Fig. 8 case (s)")
    p.add_argument("--map-t-end", type=float, help="simulated time of each Fig. 11 run (default 30 s, --quick 15 s)")
    p.add_argument("--quick", action="store_true")
    p.add_argument("--skip-dask", action="store_true")
    p.add_argument("--skip-criterion", action="store_true")
    p.add_argument("--json", default=str(ROOT / "target" / "compare.json"))
    args = p.parse_args(argv)
    quick = args.quick
    repeat_native, repeat_py = (5, 1) if quick else (21, 3)
    map_t_end = args.map_t_end or (15.0 if quick else 30.0)
    R = {"load_average_start": os.getloadavg(), "t_end": args.t_end, "map_t_end": map_t_end, "quick": quick}

    fmu = wingfmu.fmu_path(args.fmu)
    if not fmu.is_file():
        if args.fmu or os.environ.get(wingfmu.FMU_ENV):
            raise SystemExit(f"FMU not found: {fmu}")
        sh(["cargo", "build-fmu"])
    sh(["cargo", "build", "--release", "--example", "bench_case", "--example", "lco_map"])
    work = Path(tempfile.mkdtemp(prefix="aeroelastic-compare-"))

    # 1-2. library and C ABI
    lib = bench_case("library", "--t-end", args.t_end, "--repeat", repeat_native, "--samples", work / "lib.csv")
    cabi = bench_case("fmu", "--fmu", fmu, "--t-end", args.t_end, "--repeat", repeat_native,
                      "--samples", work / "fmu.csv")
    h, n = lib["h"], lib["steps"]
    R["library"], R["fmu_c_abi"] = lib, cabi
    R["library_every_16"] = bench_case("library", "--t-end", args.t_end, "--repeat", repeat_native,
                                       "--interval", 16)
    R["fmu_c_abi_same_trajectory"] = (work / "lib.csv").read_bytes() == (work / "fmu.csv").read_bytes()

    # 3. fmpy
    say("fmpy FMU2Slave loop")
    wall, run = fmpy_loop(fmu, h, n, repeat_py)
    R["fmpy_loop"] = {"median_s": wall, "final_alpha": float(run["alpha"][-1])}
    say("fmpy simulate_fmu")
    wall, res = fmpy_simulate(fmu, h, n, repeat_py)
    R["fmpy_simulate"] = {"median_s": wall, "final_alpha": float(res["alpha"][-1])}

    # 4. accuracy and scipy
    say("reference runs")
    bench_case("library", "--t-end", args.t_end, "--repeat", 1, "--substeps", 64, "--samples", work / "ref.csv")
    lib_s, ref_s = load_samples(work / "lib.csv"), load_samples(work / "ref.csv")
    t_eval = ref_s[:, 0]
    rk4_error = float(np.abs(lib_s[:, 2] - ref_s[:, 2]).max())
    fine = scipy_wing.simulate(args.t_end, t_eval=t_eval, rtol=1e-12, atol=1e-15, method="DOP853")
    refs_agree = float(np.abs(fine.y[1] - ref_s[:, 2]).max())
    R["accuracy"] = {"rk4_max_pitch_error": rk4_error, "references_agree_to": refs_agree,
                     "pitch_amplitude": float(np.abs(ref_s[:, 2]).max()), "samples": len(t_eval)}
    say(f"RK4 largest pitch error {rk4_error:.2e} rad; references agree to {refs_agree:.1e} rad")
    methods = ["RK45"] if quick else ["RK45", "DOP853", "LSODA"]
    R["scipy"] = scipy_scan(args.t_end, t_eval, ref_s[:, 2], rk4_error, methods, repeat_py)

    # 5. Fig. 11 sweeps
    runs = {}
    for mode in ("serial", "rayon"):
        out, js = work / f"map_{mode}.csv", work / f"map_{mode}.json"
        sh([BIN / "lco_map", *(["--serial"] if mode == "serial" else []), "--no-progress", "--t-end", map_t_end,
            "--out", out, "--json", js])
        runs[mode] = json.loads(js.read_text())
    R["map_serial"], R["map_rayon"] = runs["serial"], runs["rayon"]
    R["map_serial_equals_rayon"] = (work / "map_serial.csv").read_bytes() == (work / "map_rayon.csv").read_bytes()
    sh([BIN / "lco_map", "--quick", "--no-progress", "--out", work / "quick.csv"])
    sh([sys.executable, ROOT / "examples" / "lco_map.py", "--quick", "--serial", "--fmu", fmu,
        "--out", work / "quick.png", "--json", work / "quick.json"], env={**os.environ})
    R["quick_map_agreement"] = compare_maps(read_map_csv(work / "quick.csv"), json.loads((work / "quick.json").read_text()))
    if not args.skip_dask:
        say("Dask + fmpy map")
        t0 = time.perf_counter()
        sh([sys.executable, ROOT / "examples" / "lco_map.py", "--t-end", map_t_end, "--fmu", fmu,
            "--out", work / "dask.png", "--json", work / "dask.json"])
        total = time.perf_counter() - t0
        dask = json.loads((work / "dask.json").read_text())
        R["map_dask"] = {"wall_s": dask["wall_s"], "process_s": total,
                         "agreement": compare_maps(read_map_csv(work / "map_rayon.csv"), dask)}

    # 6. criterion
    if not args.skip_criterion:
        env = {**os.environ, "AEROELASTIC_FMU": str(fmu)}
        printed = sh(["cargo", "bench", "--bench", "stepping", "--", "rk4_step|naive_rk4_step"], env=env)
        printed += sh(["cargo", "bench", "--bench", "fmu_step"], env=env)
        sh(["cargo", "bench", "--bench", "sweep"], env=env)
        R["paired"] = [line.strip() for line in printed.splitlines() if line.startswith("paired blocks")]
        R["criterion"] = {
            "rk4_step": criterion_median("rk4_step"),
            "naive_rk4_step": criterion_median("naive_rk4_step"),
            "substep_rk4_native": criterion_median("substep", "rk4_step_native"),
            "substep_wing_advance": criterion_median("substep", "wing_advance_one_substep"),
            "substep_wing_integrate": criterion_median("substep", "wing_integrate_one_substep"),
            "substep_fmi2DoStep": criterion_median("substep", "fmi2DoStep_one_substep"),
            "map_rayon_800x30s": criterion_median("fig11_map", "rayon_800x30s"),
            "map_serial_800x30s": criterion_median("fig11_map", "serial_800x30s"),
            "cost_in_runs": {k: criterion_median("fig11_cost_in_runs", k) for k in ("200", "400", "800")},
            "cost_in_time": {k: criterion_median("fig11_cost_in_simulated_time", k) for k in ("7.5", "15", "30")},
        }
    R["load_average_end"] = os.getloadavg()
    Path(args.json).write_text(json.dumps(R, indent=1, default=float))
    report(R, h, n)
    say(f"all numbers in {args.json}")
    return R


def report(R, h, n):
    lib = R["library"]["median_s"]
    lib16 = R["library_every_16"]["median_s"] * n / R["library_every_16"]["steps"]
    rows = [
        ("library: Wing::advance(h) loop", lib),
        ("library: Wing::advance(16 h) loop (outputs as sampled for scipy)", lib16),
        ("FMU over the C ABI: fmi2DoStep + fmi2GetReal (libloading)", R["fmu_c_abi"]["median_s"]),
        ("FMU in fmpy's FMU2Slave loop (doStep + getReal)", R["fmpy_loop"]["median_s"]),
        ("FMU in fmpy.simulate_fmu", R["fmpy_simulate"]["median_s"]),
    ]
    for method, s in R["scipy"].items():
        rows.append((f"numpy + solve_ivp {method}, rtol {s['rtol']:.1e} ({s['nfev']} evaluations)", s["wall_s"]))
    print(f"\nFig. 8 case (xi 0.09, zeta 50, V {V:g} m/s), {R['t_end']:g} s simulated, {n} steps of h = {h * 1e3:.4f} ms"
          f" (load average {R['load_average_start'][0]:.1f} at start, {R['load_average_end'][0]:.1f} at end)")
    print(f"{'':62} {'wall (median)':>14} {'per step':>10} {'x library':>10}")
    for name, s in rows:
        print(f"{name:62} {fmt_time(s):>14} {fmt_time(s / n):>10} {s / lib:>10.1f}")
    a = R["accuracy"]
    print(f"\naccuracy (largest pitch error over the run, {a['samples']} samples, pitch amplitude "
          f"{a['pitch_amplitude']:.3f} rad): RK4 {a['rk4_max_pitch_error']:.2e} rad; references (RK4 x64, "
          f"DOP853 1e-12) agree to {a['references_agree_to']:.1e} rad")
    for method, s in R["scipy"].items():
        print(f"  solve_ivp {method} at rtol {s['rtol']:.2e}, atol {s['atol']:.2e}: {s['error']:.2e} rad")
    print(f"  same trajectory library / FMU C ABI: {R['fmu_c_abi_same_trajectory']}; final alpha library "
          f"{R['library']['final_alpha']:.15g}, fmpy loop {R['fmpy_loop']['final_alpha']:.15g}, simulate_fmu "
          f"{R['fmpy_simulate']['final_alpha']:.15g}")

    print(f"\nFig. 11 map: 800 runs of {R['map_t_end']:g} s")
    ser, ray = R["map_serial"]["wall_s"], R["map_rayon"]["wall_s"]
    print(f"  Rust serial {ser:.3f} s, rayon ({R['map_rayon']['threads']} threads) {ray:.3f} s "
          f"({ser / ray:.2f}x); identical results: {R['map_serial_equals_rayon']}")
    if "map_dask" in R:
        d = R["map_dask"]
        print(f"  fmpy + Dask: {d['wall_s']:.2f} s sweep ({d['process_s']:.1f} s with cluster start-up), "
              f"{d['wall_s'] / ray:.0f}x the rayon sweep; agreement with Rust: {d['agreement']}")
    print(f"  --quick grid, Rust vs fmpy serial: {R['quick_map_agreement']}")

    best = min(R["scipy"].values(), key=lambda s: s["wall_s"]) if R["scipy"] else None
    print("\ntargets")
    if best:
        print(f"  library >= 1000x faster than scipy at equal accuracy: {best['wall_s'] / lib16:.0f}x with outputs at "
              f"the same 16-step samples ({best['wall_s'] / lib:.0f}x with outputs at every step)")
    c = R.get("criterion")
    if c:
        print(f"  one fmi2DoStep substep within 1.3x of a native RK4 step: {fmt_time(c['substep_fmi2DoStep'])} / "
              f"{fmt_time(c['substep_rk4_native'])} = {c['substep_fmi2DoStep'] / c['substep_rk4_native']:.2f}x "
              f"(Wing::advance over one substep {fmt_time(c['substep_wing_advance'])}, Wing::integrate "
              f"{fmt_time(c['substep_wing_integrate'])})")
        print(f"  one RK4 step no slower than the naive loop: {fmt_time(c['rk4_step'])} / {fmt_time(c['naive_rk4_step'])}"
              f" = {c['rk4_step'] / c['naive_rk4_step']:.2f}x")
        for line in R.get("paired", []):
            print(f"  {line}")
        print(f"  800-run map with rayon < 2 s: {c['map_rayon_800x30s']:.3f} s (serial {c['map_serial_800x30s']:.3f} s)")
        runs = c["cost_in_runs"]
        print("  cost per run at 200 / 400 / 800 runs: " + " / ".join(f"{fmt_time(runs[k] / int(k))}" for k in runs))
        tm = c["cost_in_time"]
        print("  cost per simulated second at 7.5 / 15 / 30 s: "
              + " / ".join(f"{fmt_time(tm[k] / float(k))}" for k in tm) + " (800 runs)")


if __name__ == "__main__":
    main()
