//! Parameter sweeps: many independent runs of the wing over grids of parameters and initial
//! conditions, each classified by how it ends, run in parallel on all cores (rayon).
//!
//! Each run is a pure function of its [`Case`] and [`RunConfig`]: a fresh [`Wing`] advanced in
//! communication steps of `interval` with constant inputs, whose pitch is sampled after every
//! step. So a parallel sweep returns exactly (bit for bit) what a serial one does, in the
//! order of the cases, whatever the number of threads.
//!
//! The classification is that of `examples/wingfmu.py` (`classify`), which labels the fmpy +
//! Dask map of `examples/lco_map.py`, applied to the same samples (a communication step of the
//! FMU is one [`Wing::integrate`]), so both maps can be compared point by point. With A the pitch
//! amplitude (half peak-to-peak) over the last `window` seconds and A_prev over the window
//! before:
//!
//! - the solution left the floating-point range, or A > 1e3 rad: [`Outcome::Divergence`];
//! - A below `threshold`: the motion died out, [`Outcome::Stick`] when Coulomb friction holds
//!   both degrees of freedom at rest at the end, [`Outcome::Decay`] otherwise;
//! - A > A_prev (1 + `steady_tolerance`): [`Outcome::Divergence`] (still growing when the run
//!   ends: unbounded, or not yet settled on a cycle within the run);
//! - A < A_prev (1 - `steady_tolerance`): [`Outcome::Decay`];
//! - otherwise a steady oscillation of amplitude A: [`Outcome::Lco`].
//!
//! The tolerance decides what "steady" means: a motion that grows by less than
//! `steady_tolerance` per window counts as an LCO, so slow transients need longer runs or a
//! smaller tolerance. A wing that settles statically away from the origin (static divergence
//! onto an equilibrium held by hardening springs) moves less than the threshold and is reported
//! as decay or stick, as the Python classifier does; [`RunResult::center_pitch`] shows where it
//! rests.

use crate::model::friction::Contact;
use crate::model::Inputs;
use crate::params::{ParamError, Params};
use crate::wing::Wing;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};
use thiserror::Error;

/// One run: the wing (parameters and initial conditions) and the constant inputs it flies with.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Case {
    /// Parameters, initial conditions included (y0, alpha0, y_dot0, alpha_dot0).
    pub params: Params,
    /// Inputs held for the whole run (V_inf, F_ext, M_ext).
    pub inputs: Inputs,
}

/// How long each run lasts, how it is sampled and how it is classified.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunConfig {
    /// Simulated time of each run (s).
    pub duration: f64,
    /// Communication step: the pitch is sampled after each (s).
    pub interval: f64,
    /// Length of each of the two windows compared at the end (s).
    pub window: f64,
    /// Pitch amplitude below which the motion counts as died out (rad).
    pub threshold: f64,
    /// Relative change of amplitude between the windows still counted as steady.
    pub steady_tolerance: f64,
}

impl Default for RunConfig {
    /// The Fig. 11 runs: 30 s in 5 ms steps, 2 s windows, 0.5 deg threshold, 15 % tolerance
    /// (the defaults of `wingfmu.classify` and the step of `lco_map.py`).
    fn default() -> Self {
        RunConfig {
            duration: 30.0,
            interval: 0.005,
            window: 2.0,
            threshold: 0.5_f64.to_radians(),
            steady_tolerance: 0.15,
        }
    }
}

impl RunConfig {
    /// Number of communication steps of a run, round(duration / interval).
    #[must_use]
    pub fn steps(&self) -> usize {
        (self.duration / self.interval).round() as usize
    }

    fn validate(&self) -> Result<(), SweepError> {
        let positive = [
            ("duration", self.duration),
            ("interval", self.interval),
            ("window", self.window),
            ("threshold", self.threshold),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(SweepError::Config {
                    name,
                    value,
                    rule: "a finite number > 0",
                });
            }
        }
        if !(self.steady_tolerance.is_finite() && (0.0..1.0).contains(&self.steady_tolerance)) {
            return Err(SweepError::Config {
                name: "steady_tolerance",
                value: self.steady_tolerance,
                rule: "in [0, 1)",
            });
        }
        // Both windows must hold samples after the start.
        let span = self.steps() as f64 * self.interval;
        if span < 2.0 * self.window + self.interval {
            return Err(SweepError::Config {
                name: "duration",
                value: self.duration,
                rule: "longer than two windows plus one interval",
            });
        }
        Ok(())
    }
}

/// How a run ends (see the module documentation for the rules).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Outcome {
    /// The oscillation dies out (and the wing is still moving at the end).
    Decay,
    /// The oscillation died out and Coulomb friction holds the wing at rest.
    Stick,
    /// A steady oscillation: a limit-cycle oscillation (LCO).
    Lco,
    /// The motion grows: unbounded, or still growing when the run ends.
    Divergence,
}

impl Outcome {
    /// Lower-case name: `decay`, `stick`, `lco` or `divergence`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Decay => "decay",
            Outcome::Stick => "stick",
            Outcome::Lco => "lco",
            Outcome::Divergence => "divergence",
        }
    }

    /// The label `wingfmu.classify` gives the same run: `decay` (decay and stick), `lco` or
    /// `growth` (divergence).
    #[must_use]
    pub fn fmpy_label(self) -> &'static str {
        match self {
            Outcome::Decay | Outcome::Stick => "decay",
            Outcome::Lco => "lco",
            Outcome::Divergence => "growth",
        }
    }
}

/// The result of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunResult {
    /// How it ends.
    pub outcome: Outcome,
    /// Pitch amplitude, half peak-to-peak over the last window (rad); NaN when the solution
    /// left the floating-point range.
    pub amplitude: f64,
    /// Amplitude over the window before the last (rad).
    pub previous_amplitude: f64,
    /// Pitch frequency over the last window (Hz), from its upward crossings of the window's
    /// mid-level; 0 when it crosses fewer than twice.
    pub frequency_hz: f64,
    /// Mid-level of the pitch over the last window, (max + min) / 2 (rad): what the wing
    /// oscillates about, or where it rests.
    pub center_pitch: f64,
}

/// Why a sweep could not start.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SweepError {
    /// A case's parameters do not describe a wing.
    #[error("case {index}: {source}")]
    Case {
        /// Position of the case in the sweep.
        index: usize,
        /// What is wrong with it.
        source: ParamError,
    },
    /// A case's inputs are not finite, or its airspeed is negative.
    #[error("case {index}: inputs {inputs:?} must be finite with V_inf >= 0")]
    Inputs {
        /// Position of the case in the sweep.
        index: usize,
        /// The inputs.
        inputs: Inputs,
    },
    /// A setting of the run configuration is out of range.
    #[error("run configuration: {name} = {value} must be {rule}")]
    Config {
        /// The setting.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The rule it breaks.
        rule: &'static str,
    },
}

/// One axis of a [`Grid`]: a name, its values, and how a value is put into a case.
#[derive(Debug, Clone)]
pub struct Axis {
    /// Name of the swept quantity (the FMU variable name where there is one).
    pub name: &'static str,
    /// The values, in the order they are swept.
    pub values: Vec<f64>,
    apply: fn(&mut Case, f64),
}

impl Axis {
    /// An axis that sets a value with `apply`, e.g. `|c, v| c.params.pitch_hardening = v`.
    #[must_use]
    pub fn new(name: &'static str, values: Vec<f64>, apply: fn(&mut Case, f64)) -> Self {
        Axis {
            name,
            values,
            apply,
        }
    }

    /// Freestream velocity V_inf (m/s).
    #[must_use]
    pub fn airspeed(values: Vec<f64>) -> Self {
        Axis::new("V_inf", values, |c, v| c.inputs.airspeed = v)
    }

    /// Initial pitch angle alpha0 (rad).
    #[must_use]
    pub fn initial_pitch(values: Vec<f64>) -> Self {
        Axis::new("alpha0", values, |c, v| c.params.initial_pitch = v)
    }

    /// Initial plunge displacement y0 (m).
    #[must_use]
    pub fn initial_plunge(values: Vec<f64>) -> Self {
        Axis::new("y0", values, |c, v| c.params.initial_plunge = v)
    }

    /// Initial pitch rate alpha_dot0 (rad/s).
    #[must_use]
    pub fn initial_pitch_rate(values: Vec<f64>) -> Self {
        Axis::new("alpha_dot0", values, |c, v| c.params.initial_pitch_rate = v)
    }

    /// Initial plunge rate y_dot0 (m/s).
    #[must_use]
    pub fn initial_plunge_rate(values: Vec<f64>) -> Self {
        Axis::new("y_dot0", values, |c, v| c.params.initial_plunge_rate = v)
    }

    /// The value at `index`; `None` past the end.
    #[must_use]
    pub fn value(&self, index: usize) -> Option<f64> {
        self.values.get(index).copied()
    }
}

/// `n` evenly spaced values from `start` to `stop` inclusive, computed as numpy's `linspace`
/// does (start + i (stop - start) / (n - 1), the last one exactly `stop`), so that a grid here
/// and one in Python hold the same numbers.
#[must_use]
pub fn linspace(start: f64, stop: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![start],
        _ => {
            let step = (stop - start) / (n - 1) as f64;
            let mut values: Vec<f64> = (0..n).map(|i| i as f64 * step + start).collect();
            values[n - 1] = stop;
            values
        }
    }
}

/// The cartesian product of some axes applied to a base case, in row-major order (the last
/// axis varies fastest).
#[derive(Debug, Clone)]
pub struct Grid {
    base: Case,
    axes: Vec<Axis>,
}

impl Grid {
    /// A grid of one case, `base`, until axes are added.
    #[must_use]
    pub fn new(base: Case) -> Self {
        Grid {
            base,
            axes: Vec::new(),
        }
    }

    /// Adds an axis (it varies faster than the ones added before).
    #[must_use]
    pub fn axis(mut self, axis: Axis) -> Self {
        self.axes.push(axis);
        self
    }

    /// The axes, slowest first.
    #[must_use]
    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    /// Number of cases.
    #[must_use]
    pub fn len(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// True when an axis has no values.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The index along each axis of case number `index` (row-major).
    #[must_use]
    pub fn indices(&self, mut index: usize) -> Vec<usize> {
        let mut out = vec![0; self.axes.len()];
        for (slot, axis) in out.iter_mut().zip(&self.axes).rev() {
            let n = axis.values.len().max(1);
            *slot = index % n;
            index /= n;
        }
        out
    }

    /// Every case, in row-major order.
    #[must_use]
    pub fn cases(&self) -> Vec<Case> {
        (0..self.len())
            .map(|index| {
                let mut case = self.base;
                for (axis, i) in self.axes.iter().zip(self.indices(index)) {
                    (axis.apply)(&mut case, axis.values[i]);
                }
                case
            })
            .collect()
    }
}

fn validate_cases(cases: &[Case], config: &RunConfig) -> Result<(), SweepError> {
    config.validate()?;
    for (index, case) in cases.iter().enumerate() {
        case.params
            .validate()
            .map_err(|source| SweepError::Case { index, source })?;
        if !case.inputs.is_finite() || case.inputs.airspeed < 0.0 {
            return Err(SweepError::Inputs {
                index,
                inputs: case.inputs,
            });
        }
    }
    Ok(())
}

/// Runs and classifies one case.
///
/// # Errors
/// Parameters, inputs or configuration out of range.
pub fn run(case: &Case, config: &RunConfig) -> Result<RunResult, SweepError> {
    validate_cases(std::slice::from_ref(case), config)?;
    Ok(run_validated(case, config, &mut Vec::new()))
}

/// Runs every case on all cores and returns their results in the order of `cases`, identical
/// to [`sweep_serial`]. `progress` is called after each run with the number finished so far
/// (from whichever thread finished it).
///
/// # Errors
/// The first case or setting out of range; nothing is run then.
pub fn sweep(
    cases: &[Case],
    config: &RunConfig,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<RunResult>, SweepError> {
    validate_cases(cases, config)?;
    let done = AtomicUsize::new(0);
    Ok(cases
        .par_iter()
        .map_init(Vec::new, |samples, case| {
            let result = run_validated(case, config, samples);
            progress(done.fetch_add(1, Ordering::Relaxed) + 1);
            result
        })
        .collect())
}

/// Runs every case one after the other on the calling thread (the reference for [`sweep`]).
///
/// # Errors
/// The first case or setting out of range; nothing is run then.
pub fn sweep_serial(
    cases: &[Case],
    config: &RunConfig,
    progress: &dyn Fn(usize),
) -> Result<Vec<RunResult>, SweepError> {
    validate_cases(cases, config)?;
    let mut samples = Vec::new();
    Ok(cases
        .iter()
        .enumerate()
        .map(|(i, case)| {
            let result = run_validated(case, config, &mut samples);
            progress(i + 1);
            result
        })
        .collect())
}

/// Half peak-to-peak and mid-level of a running range.
#[derive(Debug, Clone, Copy)]
struct Range {
    min: f64,
    max: f64,
}

impl Range {
    const EMPTY: Range = Range {
        min: f64::INFINITY,
        max: f64::NEG_INFINITY,
    };

    fn add(&mut self, x: f64) {
        self.min = self.min.min(x);
        self.max = self.max.max(x);
    }

    fn amplitude(&self) -> f64 {
        0.5 * (self.max - self.min)
    }
}

/// One run of a validated case; `samples` is scratch space for the last window's pitch.
fn run_validated(case: &Case, config: &RunConfig, samples: &mut Vec<f64>) -> RunResult {
    let diverged = RunResult {
        outcome: Outcome::Divergence,
        amplitude: f64::NAN,
        previous_amplitude: f64::NAN,
        frequency_hz: 0.0,
        center_pitch: f64::NAN,
    };
    let Ok(mut wing) = Wing::new(case.params) else {
        return diverged;
    };
    let steps = config.steps();
    let dt = config.interval;
    // The sample times and window edges of wingfmu.py: t_k = k dt, windows closed at both ends.
    let end = steps as f64 * dt;
    let (last_from, previous_from) = (end - config.window, end - 2.0 * config.window);
    let (mut last, mut previous) = (Range::EMPTY, Range::EMPTY);
    samples.clear();
    // Room for the whole last window up front: the stepping loop below never allocates.
    samples.reserve((config.window / dt) as usize + 2);
    let mut record = |k: usize, pitch: f64, samples: &mut Vec<f64>| {
        let t = k as f64 * dt;
        if t >= previous_from && t <= last_from {
            previous.add(pitch);
        }
        if t >= last_from {
            last.add(pitch);
            samples.push(pitch);
        }
    };
    record(0, wing.state().pitch(), samples);
    for k in 1..=steps {
        // Only the pitch is sampled: the outputs (accelerations, loads) are not needed.
        match wing.integrate(dt, &case.inputs) {
            Ok(()) => record(k, wing.state().pitch(), samples),
            Err(_) => return diverged,
        }
    }
    let amplitude = last.amplitude();
    let previous_amplitude = previous.amplitude();
    let mid = 0.5 * (last.max + last.min);
    let stuck = wing.contacts().iter().all(Contact::is_stuck);
    let outcome = if !amplitude.is_finite() || amplitude > 1e3 {
        Outcome::Divergence
    } else if amplitude < config.threshold {
        if stuck {
            Outcome::Stick
        } else {
            Outcome::Decay
        }
    } else if amplitude > previous_amplitude * (1.0 + config.steady_tolerance) {
        Outcome::Divergence
    } else if amplitude < previous_amplitude * (1.0 - config.steady_tolerance) {
        Outcome::Decay
    } else {
        Outcome::Lco
    };
    RunResult {
        outcome,
        amplitude,
        previous_amplitude,
        frequency_hz: crossing_frequency(samples, dt, mid),
        center_pitch: mid,
    }
}

/// Frequency (Hz) of a uniformly sampled signal from its upward crossings of `level`, each
/// placed by linear interpolation; 0 with fewer than two crossings.
fn crossing_frequency(samples: &[f64], dt: f64, level: f64) -> f64 {
    let mut first: Option<f64> = None;
    let mut latest = 0.0;
    let mut count = 0_usize;
    for (k, pair) in samples.windows(2).enumerate() {
        let (a, b) = (pair[0] - level, pair[1] - level);
        if a < 0.0 && b >= 0.0 {
            let t = (k as f64 + a / (a - b)) * dt;
            first.get_or_insert(t);
            latest = t;
            count += 1;
        }
    }
    match first {
        Some(t0) if count >= 2 && latest > t0 => (count - 1) as f64 / (latest - t0),
        _ => 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linspace_matches_numpy() {
        // numpy computes i * step + start and sets the last value to stop.
        let v = linspace(9.0, 17.0, 40);
        assert_eq!(v.len(), 40);
        assert_eq!(v[0], 9.0);
        assert_eq!(v[39], 17.0);
        assert_eq!(v[1], 9.0 + 8.0 / 39.0);
        assert_eq!(linspace(1.0, 2.0, 1), vec![1.0]);
        assert!(linspace(1.0, 2.0, 0).is_empty());
    }

    #[test]
    fn grid_is_row_major_with_the_last_axis_fastest() {
        let grid = Grid::new(Case::default())
            .axis(Axis::airspeed(vec![1.0, 2.0]))
            .axis(Axis::initial_pitch(vec![0.1, 0.2, 0.3]));
        assert_eq!(grid.len(), 6);
        let cases = grid.cases();
        let pairs: Vec<(f64, f64)> = cases
            .iter()
            .map(|c| (c.inputs.airspeed, c.params.initial_pitch))
            .collect();
        assert_eq!(
            pairs,
            [
                (1.0, 0.1),
                (1.0, 0.2),
                (1.0, 0.3),
                (2.0, 0.1),
                (2.0, 0.2),
                (2.0, 0.3)
            ]
        );
        assert_eq!(grid.indices(4), vec![1, 1]);
    }

    #[test]
    fn crossing_frequency_of_a_sampled_sine() {
        let dt = 0.005;
        let f = 3.1;
        let samples: Vec<f64> = (0..401)
            .map(|k| 0.2 + (2.0 * std::f64::consts::PI * f * k as f64 * dt + 0.3).sin())
            .collect();
        let found = crossing_frequency(&samples, dt, 0.2);
        assert!((found - f).abs() < 1e-3 * f, "{found}");
        assert_eq!(crossing_frequency(&[0.0, 1.0, 2.0], dt, 0.5), 0.0);
    }

    #[test]
    fn bad_configuration_and_cases_are_refused_by_name() {
        let short = RunConfig {
            duration: 3.0,
            ..RunConfig::default()
        };
        let err = run(&Case::default(), &short).unwrap_err();
        assert!(err.to_string().contains("duration = 3"), "{err}");
        let bad = Case {
            params: Params {
                plunge_mass: -1.0,
                ..Params::default()
            },
            ..Case::default()
        };
        let cases = [Case::default(), bad];
        let err = sweep(&cases, &RunConfig::default(), &|_| {}).unwrap_err();
        assert!(
            err.to_string().starts_with("case 1: parameter m_T"),
            "{err}"
        );
        let backwards = Case {
            inputs: Inputs::with_airspeed(-1.0),
            ..Case::default()
        };
        assert!(matches!(
            sweep_serial(&[backwards], &RunConfig::default(), &|_| {}),
            Err(SweepError::Inputs { index: 0, .. })
        ));
    }
}
