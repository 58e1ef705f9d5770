"""The closed loop tunnel -> wing -> controller -> wing, run by three masters.

The system is ``examples/closed_loop.ssd`` (SSP 1.0): the WindTunnel FMU's ``V_inf`` drives the
wing's, the Gust FMU's and the PitchController's ``V_inf`` (the airspeed of its scheduled flap
law), the gust's ``w_gust`` the wing's, the wing's states ``alpha,
alpha_dot, y, y_dot, beta, beta_dot`` go to the PitchController, whose actuator moment ``M_cmd``
is the wing's ``M_ext`` and whose flap command ``beta_cmd`` is the wing's. The parameters are the SSD's system
parameter binding (the Fig. 8 wing at 15 m/s, controller on at 15 s), the fixed communication
step H = 2^-10 s is in its DefaultExperiment annotation.

Coupling, the same in all three masters: Jacobi. Before the first step every connector is 0
(so during the first step the wing sees V_inf = 0 and M_ext = 0); then every FMU steps from t
to t + H with its inputs set to the values its sources had at t, and the outputs are read after
all have stepped. This is what fmpy's ``simulate_ssp`` does, so the other two masters copy it.

1. ``run_ssp``: fmpy's ``simulate_ssp`` on ``examples/closed_loop.ssp`` (FMI 2.0 only: fmpy's
   SSP module instantiates FMU1Slave or FMU2Slave). fmpy 0.3.32 reads the SSD's parameter
   bindings but does not apply them, so they are passed to it as its ``parameter_set``.
2. ``run_master``: this module's own loop over fmpy's ``FMU2Slave`` / ``FMU3Slave`` (the FMUs
   of target/fmu/2.0/ or 3.0/).
3. ``run_rust``: ``examples/closed_loop.rs`` (the ``fmi`` crate, FMI 2.0 or 3.0), through cargo.

Every run returns a dict of numpy arrays: ``time`` (the end of each step, t_1 .. t_N) and each
output connector ``"component.variable"`` after that step.

Usage, from the repository root after ``cargo build-fmu``:

    .venv/bin/python examples/closed_loop.py ssp            # writes examples/closed_loop.ssp
    .venv/bin/python examples/closed_loop.py compare        # the masters, both laws, FMI 2.0 and 3.0
    .venv/bin/python examples/closed_loop.py envelope       # the envelope run, every flap law, three masters

The envelope run (``run_envelope``, issue 22 item 4) is the parameter set examples/envelope.ssv
over the SSD's: the tunnel 0 -> 26 -> 0 m/s in 60 s, Dryden turbulence, the wing from rest, with
each law of ENVELOPE_LAWS; ``envelope_metrics`` measures it.
"""

from __future__ import annotations

import argparse
import io
import shutil
import subprocess
import sys
import zipfile
from dataclasses import dataclass
from pathlib import Path
from xml.etree import ElementTree

import numpy as np

import wingfmu

ROOT = Path(__file__).resolve().parent.parent
SSD = ROOT / "examples" / "closed_loop.ssd"
SSP = ROOT / "examples" / "closed_loop.ssp"
FMU_DIR = ROOT / "target" / "fmu"

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "m": "urn:aeroelastic-wing:master",
}

#: The control laws a scenario can choose: the controller's ``law`` (moment) and ``flap_law``
#: enumerations. The flap laws close the loop through the flap alone (no moment); the
#: scheduled one reads its gains from the FMU's default table at the tunnel's V_inf.
LAW = {
    "linear": {"controller.law": 1},
    "feedback_linearisation": {"controller.law": 2},
    "flap_state_feedback": {"controller.law": 3, "controller.flap_law": 2},
    "flap_feedback_linearisation": {"controller.law": 3, "controller.flap_law": 3},
    "flap_scheduled": {"controller.law": 3, "controller.flap_law": 4},
}
#: The gust scenarios (``gust_scenario``): the wing at rest at 8 m/s (no fan lag), the gust on
#: the way: a 1-cosine gust (U_ds = 0.5 m/s, H = 3 m) from t = 2 s, or Dryden turbulence
#: (sigma_w = 0.3 m/s, L_w = 2 m) from t = 0. With the controller, the flap's state feedback
#: with the gust preset (control::GUST_FLAP_GAINS) from t = 0.
GUST_KINDS = {
    "one_minus_cosine": {"gust.kind": 3, "gust.t_start": 2.0, "gust.U_ds": 0.5, "gust.H": 3.0},
    "dryden": {"gust.kind": 4, "gust.t_start": 0.0, "gust.sigma_w": 0.3, "gust.L_w": 2.0, "gust.seed": 7},
}
GUST_SPEED = 8.0

#: The tunnel's ``schedule`` enumeration.
SCHEDULE = {"constant": 1, "ramp": 2, "steps": 3, "up_and_down": 4}

#: The envelope run's parameter set (SSP 1.0 SSV), applied over the SSD's binding.
ENVELOPE_SSV = ROOT / "examples" / "envelope.ssv"
#: The envelope run's stop time (s): the tunnel's setpoint is back at 0 then.
ENVELOPE_STOP = 60.0
#: The laws of the envelope run: name -> (key of LAW, extra overrides). "open_loop" is the
#: controller off; the fixed-gain flap laws are the flap's state feedback with its 15 m/s
#: defaults (DEFAULT_FLAP_GAINS) and with the gust preset (GUST_FLAP_GAINS, 8 m/s), and feedback
#: linearisation through the flap (its M_beta at 15 m/s); "flap_scheduled" interpolates the
#: FMU's default table in V_inf. The gust preset's gains are read from the controller's source
#: when the scenario is made (``envelope_scenario``).
ENVELOPE_LAWS = {
    "open_loop": ("linear", {"controller.enabled": 0}),
    "flap_state_feedback": ("flap_state_feedback", {}),
    "flap_state_feedback_gust_preset": ("flap_state_feedback", "GUST_FLAP_GAINS"),
    "flap_feedback_linearisation": ("flap_feedback_linearisation", {}),
    "flap_scheduled": ("flap_scheduled", {}),
}
#: The fixed-gain flap laws among ENVELOPE_LAWS (the schedule's targets compare with the best).
FIXED_FLAP_LAWS = ["flap_state_feedback", "flap_state_feedback_gust_preset", "flap_feedback_linearisation"]
#: The flap counts as on an end stop when |beta| >= (1 - LIMIT_MARGIN) beta_max, at its rate
#: limit when |beta_dot| >= (1 - LIMIT_MARGIN) beta_dot_max (the servo reaches them exactly; the
#: margin, 0.015 deg and 0.57 deg/s at the defaults, only keeps rounding from deciding).
LIMIT_MARGIN = 1e-3


@dataclass
class System:
    """What the SSD says: components, connections, parameters, experiment."""

    #: component name -> FMU file name (``resources/<file>`` in the SSP).
    components: dict[str, str]
    #: (source "component.output", destination "component.input").
    connections: list[tuple[str, str]]
    #: output connectors "component.variable", in document order.
    outputs: list[str]
    #: "component.variable" -> value, from the system's parameter binding.
    parameters: dict[str, float]
    stop_time: float
    step: float


def read_system(ssd: Path = SSD) -> System:
    """Parses the SSD (plain XML: the master does not need fmpy's SSP reader for it)."""
    root = ElementTree.parse(ssd).getroot()
    system = root.find("ssd:System", NS)
    components, outputs = {}, []
    for c in system.findall("ssd:Elements/ssd:Component", NS):
        components[c.get("name")] = Path(c.get("source")).name
        for k in c.findall("ssd:Connectors/ssd:Connector", NS):
            if k.get("kind") == "output":
                outputs.append(f"{c.get('name')}.{k.get('name')}")
    connections = [
        (f"{c.get('startElement')}.{c.get('startConnector')}", f"{c.get('endElement')}.{c.get('endConnector')}")
        for c in system.findall("ssd:Connections/ssd:Connection", NS)
    ]
    parameter_set = system.find("ssd:ParameterBindings/ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet", NS)
    parameters = parameter_values(parameter_set)
    experiment = root.find("ssd:DefaultExperiment", NS)
    master = experiment.find("ssd:Annotations/ssc:Annotation/m:Master", NS)
    assert master.get("coupling") == "jacobi", "the masters implement Jacobi coupling only"
    return System(components, connections, outputs, parameters,
                  float(experiment.get("stopTime")), float(master.get("stepSize")))


def parameter_values(parameter_set: ElementTree.Element) -> dict[str, float]:
    """An ssv:ParameterSet's parameters, "component.variable" -> value (Real or Integer)."""
    parameters = {}
    for p in parameter_set.findall("ssv:Parameters/ssv:Parameter", NS):
        value = p.find("ssv:Real", NS)
        if value is None:
            value = p.find("ssv:Integer", NS)
        parameters[p.get("name")] = float(value.get("value"))
    return parameters


def read_parameter_set(ssv: Path = ENVELOPE_SSV) -> dict[str, float]:
    """The parameters of an SSV file (an ssv:ParameterSet document)."""
    return parameter_values(ElementTree.parse(ssv).getroot())


def fmu_file(name: str, fmi_version: int = 2) -> Path:
    """The packaged FMU ``name`` (e.g. ``AeroelasticWing.fmu``) of FMI ``fmi_version``."""
    return FMU_DIR / f"{fmi_version}.0" / name


def make_ssp(ssp: Path = SSP, ssd: Path = SSD) -> Path:
    """Packs the SSD and the three FMI 2.0 FMUs into ``ssp`` (SSP 1.0: a zip with
    SystemStructure.ssd at its root and the FMUs under resources/)."""
    system = read_system(ssd)
    with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(ssd, "SystemStructure.ssd")
        for fmu in sorted(set(system.components.values())):
            path = fmu_file(fmu)
            if not path.is_file():
                raise FileNotFoundError(f"{path}: run `cargo build-fmu` first")
            z.write(path, f"resources/{fmu}")
    return ssp


def scenario(system: System, law: str = "linear", **overrides: float) -> dict[str, float]:
    """The SSD's parameters with the control law and any ``component__variable=value``."""
    parameters = dict(system.parameters)
    parameters.update(LAW[law])
    for key, value in overrides.items():
        parameters[key.replace("__", ".", 1)] = value
    return parameters


def gust_scenario(kind: str, controlled: bool) -> dict[str, float]:
    """The overrides (``component__variable``) of a gust scenario, open or closed loop."""
    import flap_lqr

    overrides = {"tunnel.V0": GUST_SPEED, "tunnel.tau_fan": 0.0, "wing.alpha0": 0.0, "wing.y0": 0.0,
                 "controller.t_on": 0.0, **GUST_KINDS[kind]}
    if controlled:
        gains = flap_lqr.controller_gains("GUST_FLAP_GAINS")
        overrides.update({f"controller.{name}": value for name, value in gains.items()})
    else:
        overrides["controller.enabled"] = 0
    return {key.replace(".", "__", 1): value for key, value in overrides.items()}


def run_ssp(ssp: Path = SSP, law: str = "linear", stop_time: float | None = None, step: float | None = None,
            **overrides: float):
    """fmpy's ``simulate_ssp`` on the SSP, with the SSD's parameters (and ``overrides``), on the
    SSD's communication step or ``step``."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    system = read_system()
    parameter_set = ParameterSet(name="closed_loop")
    for name, value in scenario(system, law, **overrides).items():
        # Numbers, not the SSV's text: fmpy converts by the FMU variable's type (float(), int(),
        # value != 0.0 for a Boolean, which is true for any text, even "false").
        parameter_set.parameters.append(Parameter(name=name, value=value))
    stop = system.stop_time if stop_time is None else stop_time
    h = system.step if step is None else step
    result = simulate_ssp(str(ssp), stop_time=stop, step_size=h, parameter_set=parameter_set)
    # fmpy labels each row with the start of its step; its values are those after the step.
    run = {"time": result["time"] + h}
    for name in system.outputs:
        run[name] = np.asarray(result[name], dtype=float)
    return run


class Slave:
    """One FMU of the loop under fmpy's low-level API, FMI 2.0 or 3.0."""

    def __init__(self, name: str, fmu: Path, fmi_version: int):
        from fmpy import extract, read_model_description

        self.description = read_model_description(str(fmu))
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.unzipped = extract(str(fmu))
        kwargs = dict(guid=self.description.guid, unzipDirectory=self.unzipped,
                      modelIdentifier=self.description.coSimulation.modelIdentifier, instanceName=name)
        if fmi_version == 2:
            from fmpy.fmi2 import FMU2Slave

            self.fmu = FMU2Slave(**kwargs)
        else:
            from fmpy.fmi3 import FMU3Slave

            self.fmu = FMU3Slave(**kwargs)
        self.fmi_version = fmi_version
        self.fmu.instantiate()

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def set(self, name: str, value: float | str) -> None:
        v = self.variables[name]
        vr = [v.valueReference]
        if v.type in ("Real", "Float64"):
            (self.fmu.setReal if self.fmi_version == 2 else self.fmu.setFloat64)(vr, [float(value)])
        elif v.type in ("Integer", "Enumeration", "Int64"):
            (self.fmu.setInteger if self.fmi_version == 2 else self.fmu.setInt64)(vr, [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean(vr, [bool(value)])
        elif v.type == "String":  # e.g. the controller's flap_schedule, a file name
            self.fmu.setString(vr, [str(value)])
        else:
            raise TypeError(f"{name}: unsupported type {v.type}")

    def start(self, parameters: dict[str, float]) -> None:
        """Parameters, then initialization at t = 0 (no stop time, as fmpy's SSP master)."""
        if self.fmi_version == 2:
            self.fmu.setupExperiment(startTime=0.0)
            for name, value in parameters.items():
                self.set(name, value)
            self.fmu.enterInitializationMode()
        else:
            for name, value in parameters.items():
                self.set(name, value)
            self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()

    def get_reals(self, vrs: list[int]) -> list[float]:
        return (self.fmu.getReal if self.fmi_version == 2 else self.fmu.getFloat64)(vrs)

    def set_reals(self, vrs: list[int], values: list[float]) -> None:
        (self.fmu.setReal if self.fmi_version == 2 else self.fmu.setFloat64)(vrs, values)

    def do_step(self, t: float, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


def read_outputs(slave: Slave, outputs: list[tuple[int, str]], values: dict[str, float]) -> None:
    """Reads the outputs of one FMU into the connector values."""
    read = slave.get_reals([vr for vr, _ in outputs])
    for (_, connector), value in zip(outputs, read):
        values[connector] = value


def run_master(fmi_version: int = 2, law: str = "linear", stop_time: float | None = None,
               coupling: str = "jacobi", step: float | None = None, **overrides: float):
    """The Python master: fmpy's FMU2Slave / FMU3Slave stepped by this loop, on the SSD's
    communication step or ``step``.

    ``coupling="jacobi"`` is the coupling of the examples; ``"gauss_seidel"`` (each FMU's
    outputs read right after its step, so that the FMUs after it in the SSD's order get them
    within the same step) exists to show that the comparison of masters sees the difference.
    """
    system = read_system()
    parameters = scenario(system, law, **overrides)
    slaves = {name: Slave(name, fmu_file(fmu, fmi_version), fmi_version) for name, fmu in system.components.items()}
    try:
        for name, slave in slaves.items():
            own = {k.split(".", 1)[1]: v for k, v in parameters.items() if k.split(".", 1)[0] == name}
            slave.start(own)
        # Per component: the value references of its inputs (with their sources) and outputs.
        inputs = {name: [] for name in slaves}
        for source, destination in system.connections:
            component, variable = destination.split(".", 1)
            inputs[component].append((slaves[component].vr(variable), source))
        outputs = {name: [] for name in slaves}
        for connector in system.outputs:
            component, variable = connector.split(".", 1)
            outputs[component].append((slaves[component].vr(variable), connector))
        values = {connector: 0.0 for connector in system.outputs}  # every connector 0 at first
        stop = system.stop_time if stop_time is None else stop_time
        h = system.step if step is None else step
        times, rows = [], []
        t = 0.0
        while t < stop:  # fmpy's loop condition, with the same accumulated t
            stepped = []
            for name, slave in slaves.items():
                if inputs[name]:
                    slave.set_reals([vr for vr, _ in inputs[name]], [values[s] for _, s in inputs[name]])
                slave.do_step(t, h)
                stepped.append(name)
                if coupling == "gauss_seidel":
                    read_outputs(slaves[name], outputs[name], values)
            if coupling == "jacobi":
                for name in stepped:
                    read_outputs(slaves[name], outputs[name], values)
            times.append(t + h)
            rows.append([values[c] for c in system.outputs])
            t += h
    finally:
        for slave in slaves.values():
            slave.close()
    table = np.array(rows)
    run = {"time": np.array(times)}
    for i, connector in enumerate(system.outputs):
        run[connector] = table[:, i]
    return run


def run_rust(fmi_version: int = 2, law: str = "linear", stop_time: float | None = None, step: float | None = None,
             **overrides: float):
    """``cargo run --release --example closed_loop`` with the SSD's parameters, read back."""
    system = read_system()
    args = ["--fmi", str(fmi_version), "--step", repr(system.step if step is None else step),
            "--stop", repr(system.stop_time if stop_time is None else stop_time)]
    for name, value in scenario(system, law, **overrides).items():
        args += ["--set", f"{name}={value!r}"]
    csv = subprocess.run(wingfmu.cargo_example("closed_loop", *args),
                         cwd=ROOT, check=True, capture_output=True, text=True).stdout
    data = np.genfromtxt(io.StringIO(csv), delimiter=",", names=True, deletechars="")
    return {name: np.asarray(data[name], dtype=float) for name in data.dtype.names}


def wing_flutter_speed(fmi_version: int = 2) -> float:
    """The wing's calculated parameter V_flutter (m/s) with the SSD's wing parameters."""
    system = read_system()
    wing = Slave("wing", fmu_file(system.components["wing"], fmi_version), fmi_version)
    try:
        wing.start({k.split(".", 1)[1]: v for k, v in system.parameters.items() if k.startswith("wing.")})
        return float(wing.get_reals([wing.vr("V_flutter")])[0])
    finally:
        wing.close()


def max_difference(a: dict, b: dict) -> float:
    """The largest |a - b| over every column and step (the runs must have the same columns
    and be as long)."""
    assert sorted(a) == sorted(b), (sorted(a), sorted(b))
    assert len(a["time"]) == len(b["time"]), (len(a["time"]), len(b["time"]))
    return max(float(np.max(np.abs(a[k] - b[k]))) for k in a)


def pitch_amplitude(run: dict, start: float, end: float) -> float:
    """max |alpha| (deg) over start < t <= end."""
    window = (run["time"] > start) & (run["time"] <= end)
    return float(np.degrees(np.max(np.abs(run["wing.alpha"][window]))))


def envelope_scenario(name: str) -> tuple[str, dict[str, float]]:
    """The envelope run with the law ``name`` of ENVELOPE_LAWS: (key of LAW, overrides as
    ``component__variable``), the SSV's parameters included."""
    law, extra = ENVELOPE_LAWS[name]
    overrides = read_parameter_set()
    if isinstance(extra, str):  # a FlapGains constant of the controller's source
        import flap_lqr

        extra = {f"controller.{gain}": value for gain, value in flap_lqr.controller_gains(extra).items()}
    overrides.update(extra)
    return law, {key.replace(".", "__", 1): value for key, value in overrides.items()}


def run_envelope(name: str, master: str = "python", fmi_version: int = 2, step: float | None = None,
                 ssp: Path = SSP, coupling: str = "jacobi"):
    """The envelope run with the law ``name`` by ``master``: "python" (run_master), "rust"
    (run_rust) or "ssp" (run_ssp on ``ssp``, FMI 2.0)."""
    law, overrides = envelope_scenario(name)
    if master == "python":
        return run_master(fmi_version, law=law, stop_time=ENVELOPE_STOP, coupling=coupling, step=step, **overrides)
    if master == "rust":
        return run_rust(fmi_version, law=law, stop_time=ENVELOPE_STOP, step=step, **overrides)
    if master == "ssp":
        return run_ssp(ssp, law=law, stop_time=ENVELOPE_STOP, step=step, **overrides)
    raise ValueError(f"unknown master {master}")


def servo_limits(fmi_version: int = 2) -> tuple[float, float]:
    """The wing's flap end stop beta_max (rad) and rate limit beta_dot_max (rad/s): their start
    values in its model description (the envelope run keeps them)."""
    from fmpy import read_model_description

    wing = read_model_description(str(fmu_file(read_system().components["wing"], fmi_version)))
    start = {v.name: float(v.start) for v in wing.modelVariables if v.name in ("beta_max", "beta_dot_max")}
    return start["beta_max"], start["beta_dot_max"]


def envelope_metrics(run: dict, limits: tuple[float, float]) -> dict[str, float]:
    """What the envelope run is judged by, over the whole run: peak and RMS pitch (deg), peak
    flap (deg), and the percentage of the steps with the flap off its end stops, below its rate
    limit, and both (``limits``: beta_max, beta_dot_max; LIMIT_MARGIN)."""
    beta_max, rate_max = limits
    alpha = np.degrees(run["wing.alpha"])
    off_stops = np.abs(run["wing.beta"]) < (1 - LIMIT_MARGIN) * beta_max
    below_rate = np.abs(run["wing.beta_dot"]) < (1 - LIMIT_MARGIN) * rate_max
    return {
        "peak_pitch": float(np.max(np.abs(alpha))),
        "rms_pitch": float(np.sqrt(np.mean(alpha ** 2))),
        "peak_flap": float(np.degrees(np.max(np.abs(run["wing.beta"])))),
        "off_stops": 100 * float(np.mean(off_stops)),
        "below_rate": 100 * float(np.mean(below_rate)),
        "within_limits": 100 * float(np.mean(off_stops & below_rate)),
    }


def envelope_table(metrics: dict[str, dict[str, float]]) -> str:
    """A markdown table of envelope_metrics per run name."""
    lines = ["| run | peak pitch (deg) | RMS pitch (deg) | peak flap (deg) | off the stops (%) "
             "| below the rate limit (%) | both (%) |", "|---|---|---|---|---|---|---|"]
    for name, m in metrics.items():
        lines.append(f"| {name} | {m['peak_pitch']:.3f} | {m['rms_pitch']:.4f} | {m['peak_flap']:.2f} "
                     f"| {m['off_stops']:.2f} | {m['below_rate']:.2f} | {m['within_limits']:.2f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("command", choices=["ssp", "compare", "envelope"])
    args = parser.parse_args(argv)
    if args.command == "ssp":
        print(make_ssp())
        return 0
    make_ssp()
    if args.command == "envelope":
        limits = servo_limits()
        metrics = {}
        for name in ENVELOPE_LAWS:
            runs = {master: run_envelope(name, master) for master in ("python", "ssp", "rust")}
            for master, run in runs.items():
                metrics[f"{name} ({master})"] = envelope_metrics(run, limits)
            print(f"{name}: " + ", ".join(f"{k} {v:.4g}" for k, v in metrics[f"{name} (python)"].items())
                  + "".join(f"; max |{m} - python| = {max_difference(runs[m], runs['python']):.3e}"
                            for m in ("ssp", "rust")), flush=True)
        print(envelope_table(metrics))
        return 0
    system = read_system()
    t_on = system.parameters["controller.t_on"]
    off = run_master(2, controller__enabled=0)
    lco = pitch_amplitude(off, system.stop_time - 5, system.stop_time)
    print(f"controller off: pitch amplitude over the last 5 s {lco:.3f} deg")
    for law in LAW:
        runs = {"ssp": run_ssp(law=law), "python": run_master(2, law=law), "rust": run_rust(2, law=law)}
        on = runs["python"]
        last = pitch_amplitude(on, system.stop_time - 5, system.stop_time)
        peak = float(np.max(np.abs(on["controller.M_cmd"])))
        flap = float(np.degrees(np.max(np.abs(on["wing.beta"]))))
        print(f"{law}: before t_on {pitch_amplitude(on, t_on - 5, t_on):.3f} deg, last 5 s {last:.4f} deg "
              f"({100 * (1 - last / lco):.2f} % less), peak M_cmd {peak:.4f} N.m, peak beta {flap:.2f} deg")
        runs["python FMI 3.0"] = run_master(3, law=law)
        runs["rust FMI 3.0"] = run_rust(3, law=law)
        for name, run in runs.items():
            if name != "python":
                print(f"  max |{name} - python FMI 2.0| = {max_difference(run, on):.3e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
