"""Fig. 11 analogue: map of LCO vs freestream velocity and initial pitch angle, run on Dask.

    python examples/lco_map.py                       # 40 x 20 grid on a LocalCluster (2 workers)
    python examples/lco_map.py --scheduler tcp://host:8786   # the same sweep on an existing cluster
    python examples/lco_map.py --quick               # 8 x 5 grid, short runs
    python examples/lco_map.py --serial              # no Dask, one process (reference)
    python examples/lco_map.py --t-end 30            # longer runs (the Rust example's default)
    python examples/lco_map.py --from-csv target/lco_map.csv   # draw the map the Rust sweep wrote

The native sweep (``cargo run --release --example lco_map``) runs the same grid with the same
classification on all cores and writes it as CSV; ``--from-csv`` draws that file instead of
running the FMU.

Every grid point is one FMU run (xi = 0.09, zeta = 500 by default, y0 = seed's 0.0254 m,
alpha0 varied) classified by ``wingfmu.classify`` on pitch: LCO when the pitch amplitude over the
last 2 s is at least 0.5 deg and within 15 % of the amplitude over the 2 s before; decay otherwise
(growth if it is still growing by more than 15 %).

The FMU's bytes are broadcast to the workers once; each worker thread writes them to a
temporary file, loads the FMU once (``wingfmu.WingFMU``) and reuses its instance with fmi2Reset.
Workers return (label, amplitude) only; one task is one V column of the grid.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import wingfmu  # noqa: E402

FULL = dict(v=(9.0, 17.0, 40), alpha0_deg=(1.0, 20.0, 20), t_end=15.0, dt=0.005)
QUICK = dict(v=(10.0, 16.0, 6), alpha0_deg=(2.0, 17.0, 4), t_end=12.0, dt=0.01)
BASE = {"xi": 0.09, "zeta": 500.0}

_local = threading.local()


def _worker_fmu(fmu_bytes: bytes, digest: str) -> wingfmu.WingFMU:
    """One WingFMU per worker thread and FMU digest, created on first use."""
    cache = getattr(_local, "cache", None)
    if cache is None:
        cache = _local.cache = {}
    if digest not in cache:
        path = Path(tempfile.gettempdir()) / f"AeroelasticWing-{digest[:16]}-{os.getpid()}-{threading.get_ident()}.fmu"
        if not path.exists():
            path.write_bytes(fmu_bytes)
        cache[digest] = wingfmu.WingFMU(path)
        path.unlink(missing_ok=True)  # extracted by WingFMU; the archive is no longer needed
    return cache[digest]


def map_point(fmu_bytes, digest, V, alpha0, params, t_end, dt):
    """Run one grid point; returns (label, pitch amplitude in rad)."""
    fmu = _worker_fmu(fmu_bytes, digest)
    run = fmu.run({**params, "alpha0": alpha0}, V_inf=V, t_end=t_end, dt=dt, outputs=("alpha",))
    label, amp = wingfmu.classify(run.t, run["alpha"])
    return label, float(amp)


def map_column(fmu_bytes, digest, V, alpha0s, params, t_end, dt):
    """All alpha0 of one V (one Dask task: fewer, larger tasks keep the scheduler out of the way)."""
    return [map_point(fmu_bytes, digest, V, a, params, t_end, dt) for a in alpha0s]


def grid(cfg):
    V = np.linspace(*cfg["v"])
    a0 = np.radians(np.linspace(*cfg["alpha0_deg"]))
    return V, a0


def _text_bar(done, total, t0, width=40):
    frac = done / total
    bar = "#" * int(width * frac) + "-" * (width - int(width * frac))
    sys.stderr.write(f"\r[{bar}] {done}/{total} runs, {time.time() - t0:5.1f} s")
    sys.stderr.flush()


def run_serial(fmu_path, cfg, params=BASE, progress=True):
    V, a0 = grid(cfg)
    data = Path(fmu_path).read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    labels = np.empty((len(V), len(a0)), dtype=object)
    amps = np.zeros((len(V), len(a0)))
    t0, n = time.time(), 0
    for i, v in enumerate(V):
        for j, a in enumerate(a0):
            labels[i, j], amps[i, j] = map_point(data, digest, v, a, params, cfg["t_end"], cfg["dt"])
            n += 1
            if progress:
                _text_bar(n, labels.size, t0)
    if progress:
        sys.stderr.write("\n")
    return V, a0, labels.astype(str), amps


def run_dask(fmu_path, cfg, params=BASE, scheduler=None, n_workers=None, progress=True):
    """The same sweep on dask.distributed; returns (V, alpha0, labels, amplitudes, wall_time)."""
    from dask.distributed import Client, LocalCluster, as_completed

    V, a0 = grid(cfg)
    data = Path(fmu_path).read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=n_workers or os.cpu_count() or 2, threads_per_worker=1,
                               processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        # load=False: the scheduler of a LocalCluster runs in this process, and loading would
        # swap this process's modules for copies in its scratch directory, which is deleted with
        # the cluster (a second sweep in the same process then cannot find them).
        client.upload_file(str(Path(wingfmu.__file__)), load=False)
        client.upload_file(str(Path(__file__)), load=False)
        import lco_map as this  # by module name, so workers unpickle it from the uploaded file

        t_start = time.time()
        fut_bytes = client.scatter(data, broadcast=True)
        futures, where = [], {}
        for i, v in enumerate(V):
            f = client.submit(this.map_column, fut_bytes, digest, float(v), [float(a) for a in a0], params,
                              cfg["t_end"], cfg["dt"], pure=False)
            futures.append(f)
            where[f.key] = i
        labels = np.empty((len(V), len(a0)), dtype=object)
        amps = np.zeros((len(V), len(a0)))
        done = 0
        for f in as_completed(futures):
            i = where[f.key]
            for j, (lab, amp) in enumerate(f.result()):
                labels[i, j], amps[i, j] = lab, amp
            done += len(a0)
            if progress:
                _text_bar(done, labels.size, t_start)
        if progress:
            sys.stderr.write("\n")
        wall = time.time() - t_start
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return V, a0, labels.astype(str), amps, wall


def read_rust_csv(path):
    """(V, alpha0, labels, amplitudes) of a map written by ``cargo run --example lco_map``."""
    import csv

    rows = list(csv.DictReader(open(path, newline="")))
    V = np.array(sorted({float(r["V_inf_m_s"]) for r in rows}))
    a0 = np.array(sorted({float(r["alpha0_rad"]) for r in rows}))
    labels = np.empty((len(V), len(a0)), dtype=object)
    amps = np.zeros((len(V), len(a0)))
    iv = {v: i for i, v in enumerate(V)}
    ia = {a: j for j, a in enumerate(a0)}
    for r in rows:
        i, j = iv[float(r["V_inf_m_s"])], ia[float(r["alpha0_rad"])]
        labels[i, j], amps[i, j] = r["label"], float(r["amplitude_rad"])
    return V, a0, labels.astype(str), amps


def boundary(V, a0, labels):
    """Smallest alpha0 (rad) giving an LCO at each V (nan when none)."""
    out = []
    for i in range(len(V)):
        j = np.nonzero(labels[i] == "lco")[0]
        out.append(float(a0[j[0]]) if len(j) else float("nan"))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu", help="path to AeroelasticWing.fmu (default: $AEROELASTIC_FMU or target/fmu/2.0/)")
    p.add_argument("--scheduler", help="address of an existing Dask scheduler (default: LocalCluster)")
    p.add_argument("--workers", type=int, help="LocalCluster workers (default: all cores)")
    p.add_argument("--serial", action="store_true", help="run without Dask")
    p.add_argument("--quick", action="store_true", help="small grid, short runs (tests)")
    p.add_argument("--t-end", type=float, help="simulated time of each run (default: 15 s, --quick 12 s)")
    p.add_argument("--from-csv", help="draw the map written by the Rust example instead of running the FMU")
    p.add_argument("--zeta", type=float, default=BASE["zeta"])
    p.add_argument("--xi", type=float, default=BASE["xi"])
    p.add_argument("--out", default=str(wingfmu.REPO_ROOT / "docs" / "figures" / "fig11_lco_map.png"))
    p.add_argument("--json", help="also write the map as JSON here")
    args = p.parse_args(argv)

    cfg = dict(QUICK if args.quick else FULL)
    if args.t_end:
        cfg["t_end"] = args.t_end
    params = {"xi": args.xi, "zeta": args.zeta}
    path = wingfmu.fmu_path(args.fmu)
    if path.is_file():
        with wingfmu.WingFMU(path) as fmu:
            v_f = fmu.linear_analysis(params)["V_flutter"]
    else:
        v_f = None
        if not args.from_csv:
            raise SystemExit(f"FMU not found: {path} (build it with `cargo build-fmu`, or pass --fmu)")
    t0 = time.time()
    if args.from_csv:
        V, a0, labels, amps = read_rust_csv(args.from_csv)
        wall = float("nan")
    elif args.serial:
        V, a0, labels, amps = run_serial(path, cfg, params)
        wall = time.time() - t0
    else:
        V, a0, labels, amps, wall = run_dask(path, cfg, params, args.scheduler, args.workers)
    n = labels.size
    how = (f"read from {args.from_csv})" if args.from_csv else
           f"t_end {cfg['t_end']} s, step {cfg['dt']} s) in {wall:.1f} s wall")
    print(f"{n} runs ({len(V)} V x {len(a0)} alpha0, {how}; LCO {int((labels == 'lco').sum())}, decay {int((labels == 'decay').sum())}, "
          f"growth {int((labels == 'growth').sum())}")
    import figures

    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    source = "runs of the Rust sweep" if args.from_csv else "FMU runs"
    figures.lco_map(V, a0, labels, amps, args.out,
                    f"Fig. 11 analogue: LCO map, xi = {args.xi:g}, zeta = {args.zeta:g}, y0 = 0.0254 m "
                    f"({len(V)} x {len(a0)} {source})", v_flutter=v_f)
    result = {"V": V.tolist(), "alpha0": a0.tolist(), "labels": labels.tolist(), "amplitude": amps.tolist(),
              "wall_s": wall, "runs": n, "V_flutter": v_f, "boundary": boundary(V, a0, labels),
              "cfg": cfg, "params": params}
    if args.json:
        Path(args.json).write_text(json.dumps(result))
    print(f"figure written to {args.out}")
    return result


if __name__ == "__main__":
    main()
