//! A Rust co-simulation master for the closed loop tunnel -> wing -> controller -> wing: loads
//! the four packaged FMUs of `cargo build-fmu` with the `fmi` crate and steps them with a
//! fixed communication step, printing every output after every step as CSV.
//!
//! The system is the one of `examples/closed_loop.ssd`: WindTunnel `V_inf` -> wing `V_inf`;
//! wing `alpha, alpha_dot, y, y_dot, beta, beta_dot` -> PitchController; PitchController `M_cmd`
//! -> wing `M_ext` and `beta_cmd` -> wing `beta_cmd` (the flap, used by the flap laws);
//! WindTunnel `V_inf` -> PitchController `V_inf` (the airspeed of the scheduled flap law) and
//! Gust `V_inf`. The coupling is Jacobi, as in fmpy's `simulate_ssp` and `examples/closed_loop.py`:
//! before the first step every connector is 0; every FMU steps from t to t + H with its inputs
//! set to the values its sources had at t; the outputs are read after all have stepped.
//!
//! ```sh
//! cargo build-fmu
//! cargo run --release --example closed_loop > closed_loop.csv          # the Fig. 8 closed loop
//! cargo run --release --example closed_loop -- --set controller.law=2  # feedback linearisation
//! cargo run --release --example closed_loop -- --scenario envelope \
//!     --set controller.law=3 --set controller.flap_law=4                # the envelope run, scheduled
//! ```
//!
//! Options: `--fmi 2` or `--fmi 3` (the FMI version of the FMUs under `target/fmu/<version>.0/`),
//! `--fmu-dir DIR` (another folder than `target/fmu`, with the same `<version>.0/` layout),
//! `--calculated FILE` (also write the wing's calculated parameters there after the run), `--step H`
//! (s, default 2^-10), `--stop T` (s, default 30, or 60 for the envelope run), `--scenario fig8`
//! (the default: [`FIG8`]) or `--scenario envelope` ([`ENVELOPE`] over [`FIG8`]), `--set
//! component.variable=value` (repeatable; parameters, applied over the scenario's before
//! initialization; numbers only: enumerations and Booleans as numbers, no String parameters).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _, InstanceCS};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::schema::VariableType;
use fmi::fmi3::{CoSimulation as _, Fmi3Model as _, GetSet as _};
use fmi::schema::fmi2::ScalarVariableElement;
use fmi::traits::FmiImport;
use std::error::Error;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// The components: (instance name, model identifier).
pub const COMPONENTS: [(&str, &str); 4] = [
    ("tunnel", "WindTunnel"),
    ("wing", "AeroelasticWing"),
    ("controller", "PitchController"),
    ("gust", "Gust"),
];

/// The connections (source output, destination input), as in `examples/closed_loop.ssd`.
pub const CONNECTIONS: [(&str, &str); 12] = [
    ("tunnel.V_inf", "wing.V_inf"),
    ("controller.M_cmd", "wing.M_ext"),
    ("wing.alpha", "controller.alpha"),
    ("wing.alpha_dot", "controller.alpha_dot"),
    ("wing.y", "controller.y"),
    ("wing.y_dot", "controller.y_dot"),
    ("controller.beta_cmd", "wing.beta_cmd"),
    ("wing.beta", "controller.beta"),
    ("wing.beta_dot", "controller.beta_dot"),
    ("tunnel.V_inf", "controller.V_inf"),
    ("tunnel.V_inf", "gust.V_inf"),
    ("gust.w_gust", "wing.w_gust"),
];

/// The outputs recorded after every step, in the order of the SSD's connectors.
pub const OUTPUTS: [&str; 12] = [
    "tunnel.V_inf",
    "tunnel.V_setpoint",
    "wing.y",
    "wing.alpha",
    "wing.y_dot",
    "wing.alpha_dot",
    "wing.beta",
    "wing.beta_dot",
    "controller.M_cmd",
    "controller.M_demand",
    "controller.beta_cmd",
    "gust.w_gust",
];

/// The wing's calculated parameters, from its linear analysis: `--calculated` writes them.
pub const CALCULATED: [&str; 5] = [
    "wing.f_alpha",
    "wing.f_y",
    "wing.V_flutter",
    "wing.f_flutter",
    "wing.V_divergence",
];

/// The communication step of the examples (s): 2^-10, exact in binary, so that t = k H is
/// exact and every master reaches the same communication points.
pub const STEP: f64 = 1.0 / 1024.0;

/// The parameters of the Fig. 8 closed loop that differ from the FMUs' defaults (the
/// controller's defaults are the tuned gains): the wing's hardening springs, the tunnel at
/// 15 m/s, the controller on at 15 s, no gust.
pub const FIG8: [(&str, f64); 6] = [
    ("tunnel.V0", 15.0),
    ("wing.xi", 0.09),
    ("wing.zeta", 50.0),
    ("controller.t_on", 15.0),
    ("controller.law", 1.0),
    ("gust.kind", 1.0),
];

/// The envelope run (issue 22, item 4): the parameter set of `examples/envelope.ssv`, applied
/// over [`FIG8`]. The tunnel's setpoint goes 0 -> 26 m/s in 28 s, holds 4 s and returns to 0 at
/// [`ENVELOPE_STOP`] (through the fan lag of 2 s: 25.8 m/s at the top), Dryden turbulence of
/// sigma_w = 0.3 m/s, L_w = 2.5 m with seed 7 from t = 0, the wing at rest, the controller on
/// from t = 0. The control law is set over it (`controller.law`, `controller.flap_law`).
pub const ENVELOPE: [(&str, f64); 14] = [
    ("tunnel.schedule", 4.0),
    ("tunnel.V0", 0.0),
    ("tunnel.V1", 26.0),
    ("tunnel.t_start", 0.0),
    ("tunnel.t_end", 28.0),
    ("tunnel.t_hold", 4.0),
    ("wing.alpha0", 0.0),
    ("wing.y0", 0.0),
    ("controller.t_on", 0.0),
    ("gust.kind", 4.0),
    ("gust.t_start", 0.0),
    ("gust.sigma_w", 0.3),
    ("gust.L_w", 2.5),
    ("gust.seed", 7.0),
];

/// The envelope run's stop time (s): the tunnel's setpoint is back at 0.
pub const ENVELOPE_STOP: f64 = 60.0;

/// A run: the end time of every step and each output of [`OUTPUTS`] after it.
pub struct Run {
    /// t_1, ..., t_N (s).
    pub times: Vec<f64>,
    /// One row per step, in the order of [`OUTPUTS`].
    pub rows: Vec<[f64; OUTPUTS.len()]>,
}

impl Run {
    /// The column of output `name` (one of [`OUTPUTS`]).
    ///
    /// # Panics
    /// A name that is not recorded.
    #[must_use]
    pub fn column(&self, name: &str) -> Vec<f64> {
        let i = OUTPUTS
            .iter()
            .position(|o| *o == name)
            .unwrap_or_else(|| panic!("{name} is not recorded"));
        self.rows.iter().map(|r| r[i]).collect()
    }
}

/// How a master sets a variable: by its FMI type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    /// fmi2Real / fmi3Float64.
    Real,
    /// fmi2Integer (enumerations) / fmi3Int64.
    Integer,
    /// fmi2Boolean / fmi3Boolean.
    Boolean,
}

/// What the master needs of one FMU instance, whatever its FMI version.
pub trait Slave {
    /// The value reference and type of the variable `name`.
    ///
    /// # Errors
    /// No such variable.
    fn variable(&self, name: &str) -> Result<(u32, Type), Box<dyn Error>>;
    /// Sets one variable of any type (the value as a number).
    ///
    /// # Errors
    /// The FMU refuses the value.
    fn set(&mut self, vr: u32, kind: Type, value: f64) -> Result<(), Box<dyn Error>>;
    /// Sets Real inputs.
    ///
    /// # Errors
    /// The FMU refuses a value.
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Box<dyn Error>>;
    /// Reads Real outputs.
    ///
    /// # Errors
    /// The FMU refuses the call.
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Box<dyn Error>>;
    /// Initializes at t = 0 after `parameters` are set (no stop time, as fmpy's SSP master).
    ///
    /// # Errors
    /// The FMU refuses a parameter or its initialization.
    fn initialize(&mut self, parameters: &[(u32, Type, f64)]) -> Result<(), Box<dyn Error>>;
    /// One communication step.
    ///
    /// # Errors
    /// The step fails.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Box<dyn Error>>;
}

fn fail(what: &str, e: impl std::fmt::Debug) -> Box<dyn Error> {
    format!("{what}: {e:?}").into()
}

/// An FMI 2.0 instance through the `fmi` crate.
pub struct Fmi2Slave {
    import: Fmi2Import,
    instance: InstanceCS,
}

impl Fmi2Slave {
    /// Loads `fmu` and instantiates it as `name`.
    ///
    /// # Errors
    /// The FMU does not load or instantiate.
    pub fn new(fmu: &Path, name: &str) -> Result<Self, Box<dyn Error>> {
        let import: Fmi2Import = fmi::import::from_path(fmu).map_err(|e| fail("import", e))?;
        let instance = import
            .instantiate_cs(name, false, true)
            .map_err(|e| fail("instantiate", e))?;
        Ok(Fmi2Slave { import, instance })
    }
}

impl Slave for Fmi2Slave {
    fn variable(&self, name: &str) -> Result<(u32, Type), Box<dyn Error>> {
        let v = self
            .import
            .model_description()
            .model_variable_by_name(name)
            .map_err(|e| fail(name, e))?;
        let kind = match v.elem {
            ScalarVariableElement::Real(_) => Type::Real,
            ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => Type::Integer,
            ScalarVariableElement::Boolean(_) => Type::Boolean,
            ScalarVariableElement::String => return Err(format!("{name} is a String").into()),
        };
        Ok((v.value_reference, kind))
    }

    fn set(&mut self, vr: u32, kind: Type, value: f64) -> Result<(), Box<dyn Error>> {
        let i = &mut self.instance;
        match kind {
            Type::Real => i.set_real(&[vr], &[value]).map(drop),
            Type::Integer => i.set_integer(&[vr], &[value as i32]).map(drop),
            Type::Boolean => i.set_boolean(&[vr], &[i32::from(value != 0.0)]).map(drop),
        }
        .map_err(|e| fail("set", e))
    }

    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Box<dyn Error>> {
        self.instance
            .set_real(vrs, values)
            .map(drop)
            .map_err(|e| fail("fmi2SetReal", e))
    }

    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Box<dyn Error>> {
        self.instance
            .get_real(vrs, values)
            .map(drop)
            .map_err(|e| fail("fmi2GetReal", e))
    }

    fn initialize(&mut self, parameters: &[(u32, Type, f64)]) -> Result<(), Box<dyn Error>> {
        use fmi::fmi2::instance::Common;
        Common::setup_experiment(&mut self.instance, None, 0.0, None)
            .map_err(|e| fail("fmi2SetupExperiment", e))?;
        for &(vr, kind, value) in parameters {
            self.set(vr, kind, value)?;
        }
        Common::enter_initialization_mode(&mut self.instance)
            .map_err(|e| fail("fmi2EnterInitializationMode", e))?;
        Common::exit_initialization_mode(&mut self.instance)
            .map_err(|e| fail("fmi2ExitInitializationMode", e))?;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Box<dyn Error>> {
        self.instance
            .do_step(t, h, true)
            .map(drop)
            .map_err(|e| fail(&format!("fmi2DoStep at t = {t}"), e))
    }
}

/// An FMI 3.0 instance through the `fmi` crate.
pub struct Fmi3Slave {
    import: Fmi3Import,
    instance: fmi::fmi3::instance::InstanceCS,
    /// The modelDescription.xml, for the Enumeration variables the crate's schema (0.8) does
    /// not read.
    xml: String,
}

impl Fmi3Slave {
    /// Loads `fmu` and instantiates it as `name` (no event mode, no early return).
    ///
    /// # Errors
    /// The FMU does not load or instantiate.
    pub fn new(fmu: &Path, name: &str) -> Result<Self, Box<dyn Error>> {
        let import: Fmi3Import = fmi::import::from_path(fmu).map_err(|e| fail("import", e))?;
        let instance = import
            .instantiate_cs(name, false, true, false, false, &[])
            .map_err(|e| fail("instantiate", e))?;
        let xml = std::fs::read_to_string(import.archive_path().join("modelDescription.xml"))?;
        Ok(Fmi3Slave {
            import,
            instance,
            xml,
        })
    }

    /// The value reference of the Enumeration variable `name`, read from the XML text.
    fn enumeration(&self, name: &str) -> Option<u32> {
        let tag = self
            .xml
            .split("<Enumeration ")
            .skip(1)
            .map(|rest| rest.split('>').next().unwrap_or(""))
            .find(|tag| {
                tag.contains(&format!(" name=\"{name}\""))
                    || tag.starts_with(&format!("name=\"{name}\""))
            })?;
        let after = tag.split("valueReference=\"").nth(1)?;
        after.split('"').next()?.parse().ok()
    }
}

impl Slave for Fmi3Slave {
    fn variable(&self, name: &str) -> Result<(u32, Type), Box<dyn Error>> {
        let found = self
            .import
            .model_description()
            .model_variables
            .find_by_name(name);
        let Some(v) = found else {
            return self
                .enumeration(name)
                .map(|vr| (vr, Type::Integer))
                .ok_or_else(|| format!("no variable {name}").into());
        };
        let kind = match v.data_type() {
            VariableType::FmiFloat64 => Type::Real,
            VariableType::FmiInt64 => Type::Integer,
            VariableType::FmiBoolean => Type::Boolean,
            other => return Err(format!("{name} is of type {other:?}").into()),
        };
        Ok((v.value_reference(), kind))
    }

    fn set(&mut self, vr: u32, kind: Type, value: f64) -> Result<(), Box<dyn Error>> {
        let i = &mut self.instance;
        match kind {
            Type::Real => i.set_float64(&[vr], &[value]).map(drop),
            Type::Integer => i.set_int64(&[vr], &[value as i64]).map(drop),
            Type::Boolean => i.set_boolean(&[vr], &[value != 0.0]).map(drop),
        }
        .map_err(|e| fail("set", e))
    }

    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Box<dyn Error>> {
        self.instance
            .set_float64(vrs, values)
            .map(drop)
            .map_err(|e| fail("fmi3SetFloat64", e))
    }

    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Box<dyn Error>> {
        self.instance
            .get_float64(vrs, values)
            .map(drop)
            .map_err(|e| fail("fmi3GetFloat64", e))
    }

    fn initialize(&mut self, parameters: &[(u32, Type, f64)]) -> Result<(), Box<dyn Error>> {
        use fmi::fmi3::Common;
        for &(vr, kind, value) in parameters {
            self.set(vr, kind, value)?;
        }
        Common::enter_initialization_mode(&mut self.instance, None, 0.0, None)
            .map_err(|e| fail("fmi3EnterInitializationMode", e))?;
        Common::exit_initialization_mode(&mut self.instance)
            .map_err(|e| fail("fmi3ExitInitializationMode", e))?;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Box<dyn Error>> {
        let (mut event, mut terminate, mut early, mut reached) = (false, false, false, 0.0);
        self.instance
            .do_step(
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut reached,
            )
            .map_err(|e| fail(&format!("fmi3DoStep at t = {t}"), e))?;
        if terminate || early {
            return Err(format!("fmi3DoStep at t = {t} ended early at {reached}").into());
        }
        Ok(())
    }
}

/// The packaged FMU of `identifier` for FMI `version` under `fmu_dir` (`target/fmu`).
#[must_use]
pub fn fmu_path(fmu_dir: &Path, version: u32, identifier: &str) -> PathBuf {
    fmu_dir
        .join(format!("{version}.0"))
        .join(format!("{identifier}.fmu"))
}

/// Loads the four FMUs of FMI `version` from `fmu_dir`.
///
/// # Errors
/// An FMU is missing or does not load, or the version is not supported.
pub fn load(fmu_dir: &Path, version: u32) -> Result<Vec<Box<dyn Slave>>, Box<dyn Error>> {
    COMPONENTS
        .iter()
        .map(|&(name, identifier)| {
            let path = fmu_path(fmu_dir, version, identifier);
            let slave: Box<dyn Slave> = match version {
                2 => Box::new(Fmi2Slave::new(&path, name)?),
                3 => Box::new(Fmi3Slave::new(&path, name)?),
                _ => return Err(format!("FMI {version} is not supported").into()),
            };
            Ok(slave)
        })
        .collect()
}

/// Splits "component.variable" into the component's index and the variable's name.
fn locate(connector: &str) -> Result<(usize, &str), Box<dyn Error>> {
    let (component, variable) = connector
        .split_once('.')
        .ok_or_else(|| format!("{connector} is not component.variable"))?;
    let index = COMPONENTS
        .iter()
        .position(|(name, _)| *name == component)
        .ok_or_else(|| format!("no component {component}"))?;
    Ok((index, variable))
}

/// Runs the closed loop with `slaves` (in the order of [`COMPONENTS`]) from t = 0 while
/// t < `stop` (fmpy's loop, t accumulated by t += h), with `parameters` set before
/// initialization.
///
/// # Errors
/// An unknown variable, or an FMU call that fails.
pub fn run(
    slaves: &mut [Box<dyn Slave>],
    step: f64,
    stop: f64,
    parameters: &[(String, f64)],
) -> Result<Run, Box<dyn Error>> {
    for (index, slave) in slaves.iter_mut().enumerate() {
        let mut own = Vec::new();
        for (name, value) in parameters {
            let (i, variable) = locate(name)?;
            if i == index {
                let (vr, kind) = slave.variable(variable)?;
                own.push((vr, kind, *value));
            }
        }
        slave.initialize(&own)?;
    }
    // Per component: its inputs' value references and sources, its outputs' references.
    let mut inputs: Vec<(Vec<u32>, Vec<usize>)> = vec![(Vec::new(), Vec::new()); slaves.len()];
    for (source, destination) in CONNECTIONS {
        let (i, variable) = locate(destination)?;
        let source = OUTPUTS
            .iter()
            .position(|o| *o == source)
            .ok_or_else(|| format!("{source} is not recorded"))?;
        inputs[i].0.push(slaves[i].variable(variable)?.0);
        inputs[i].1.push(source);
    }
    let mut outputs: Vec<(Vec<u32>, Vec<usize>)> = vec![(Vec::new(), Vec::new()); slaves.len()];
    for (k, output) in OUTPUTS.iter().enumerate() {
        let (i, variable) = locate(output)?;
        outputs[i].0.push(slaves[i].variable(variable)?.0);
        outputs[i].1.push(k);
    }
    let mut values = [0.0; OUTPUTS.len()]; // every connector is 0 before the first step
    let mut run = Run {
        times: Vec::new(),
        rows: Vec::new(),
    };
    let mut buffer = Vec::new();
    let mut t = 0.0;
    while t < stop {
        for (slave, (vrs, sources)) in slaves.iter_mut().zip(&inputs) {
            if !vrs.is_empty() {
                buffer.clear();
                buffer.extend(sources.iter().map(|&s| values[s]));
                slave.set_reals(vrs, &buffer)?;
            }
            slave.do_step(t, step)?;
        }
        for (slave, (vrs, slots)) in slaves.iter_mut().zip(&outputs) {
            buffer.clear();
            buffer.resize(vrs.len(), 0.0);
            slave.get_reals(vrs, &mut buffer)?;
            for (&slot, &value) in slots.iter().zip(&buffer) {
                values[slot] = value;
            }
        }
        run.times.push(t + step);
        run.rows.push(values);
        t += step;
    }
    Ok(run)
}

/// The FIG8 parameters with `overrides` (same names) applied.
#[must_use]
pub fn fig8_with(overrides: &[(String, f64)]) -> Vec<(String, f64)> {
    let mut parameters: Vec<(String, f64)> = FIG8.iter().map(|&(n, v)| (n.to_owned(), v)).collect();
    for (name, value) in overrides {
        match parameters.iter_mut().find(|(n, _)| n == name) {
            Some(p) => p.1 = *value,
            None => parameters.push((name.clone(), *value)),
        }
    }
    parameters
}

/// The envelope run's parameters: [`FIG8`] with [`ENVELOPE`] and then `overrides` applied.
#[must_use]
pub fn envelope_with(overrides: &[(String, f64)]) -> Vec<(String, f64)> {
    let mut all: Vec<(String, f64)> = ENVELOPE.iter().map(|&(n, v)| (n.to_owned(), v)).collect();
    all.extend_from_slice(overrides);
    fig8_with(&all)
}

/// The workspace's `target/fmu`.
#[must_use]
pub fn default_fmu_dir() -> PathBuf {
    // Built as the root crate's example or as masters/'s binary: the workspace's target/fmu.
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let root = if manifest.ends_with("masters") {
        manifest.parent().unwrap_or(manifest)
    } else {
        manifest
    };
    root.join("target/fmu")
}

struct Options {
    version: u32,
    fmu_dir: PathBuf,
    calculated: Option<PathBuf>,
    step: f64,
    stop: Option<f64>,
    envelope: bool,
    overrides: Vec<(String, f64)>,
}

fn options() -> Result<Options, Box<dyn Error>> {
    let mut o = Options {
        version: 2,
        fmu_dir: default_fmu_dir(),
        calculated: None,
        step: STEP,
        stop: None,
        envelope: false,
        overrides: Vec::new(),
    };
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args.next().ok_or_else(|| format!("{flag} needs a value"))?;
        match flag.as_str() {
            "--fmi" => o.version = value.parse()?,
            "--fmu-dir" => o.fmu_dir = PathBuf::from(value),
            "--calculated" => o.calculated = Some(PathBuf::from(value)),
            "--step" => o.step = value.parse()?,
            "--stop" => o.stop = Some(value.parse()?),
            "--scenario" => {
                o.envelope = match value.as_str() {
                    "fig8" => false,
                    "envelope" => true,
                    _ => return Err(format!("--scenario {value}: fig8 or envelope").into()),
                }
            }
            "--set" => {
                let (name, number) = value
                    .split_once('=')
                    .ok_or_else(|| format!("--set {value}: expected component.variable=value"))?;
                o.overrides.push((name.to_owned(), number.parse()?));
            }
            _ => return Err(format!("unknown option {flag}").into()),
        }
    }
    Ok(o)
}

fn main() -> Result<(), Box<dyn Error>> {
    let o = options()?;
    let mut slaves = load(&o.fmu_dir, o.version)?;
    let (parameters, stop) = if o.envelope {
        (envelope_with(&o.overrides), o.stop.unwrap_or(ENVELOPE_STOP))
    } else {
        (fig8_with(&o.overrides), o.stop.unwrap_or(30.0))
    };
    let result = run(&mut slaves, o.step, stop, &parameters)?;
    let mut out = BufWriter::new(std::io::stdout().lock());
    writeln!(out, "time,{}", OUTPUTS.join(","))?;
    for (t, row) in result.times.iter().zip(&result.rows) {
        write!(out, "{t:e}")?;
        for value in row {
            // `{:e}` prints the shortest text that reads back as the same f64.
            write!(out, ",{value:e}")?;
        }
        writeln!(out)?;
    }
    if let Some(path) = &o.calculated {
        let mut file = BufWriter::new(std::fs::File::create(path)?);
        for name in CALCULATED {
            let (index, variable) = locate(name)?;
            let (vr, _) = slaves[index].variable(variable)?;
            let mut value = [0.0];
            slaves[index].get_reals(&[vr], &mut value)?;
            writeln!(file, "{name},{:e}", value[0])?;
        }
    }
    Ok(())
}
