//! The tunnel's physics: a piecewise-linear setpoint schedule for the test-section speed and
//! the fan's first-order lag tau V' = r(t) - V, integrated in closed form.
//!
//! On a piece of the schedule where the setpoint is linear, r(t) = r0 + s (t - t0), the lag
//! has the exact solution
//!
//! V(t0 + h) = r0 + s h - s tau + (V(t0) - r0 + s tau) exp(-h / tau)
//!
//! (the particular solution r(t) - s tau plus the decaying homogeneous one), so a step is
//! integrated exactly by cutting it at the schedule's breakpoints.

use serde::{Deserialize, Serialize};

/// The shape of the setpoint schedule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Shape {
    /// r = V0 throughout.
    #[default]
    Constant,
    /// V0 until t_start, linear to V1 at t_end, then V1.
    Ramp,
    /// V0 until t_start, then steps of step_height towards V1 every step_period (the first at
    /// t_start), the last one clipped to V1.
    Steps,
    /// V0 until t_start, linear to V1 at t_end, V1 for t_hold, linear back to V0 at the same
    /// rate (reached at t_end + t_hold + (t_end - t_start)), then V0. With V1 < V0 the ramp goes
    /// down first.
    UpAndDown,
}

/// Everything that defines the tunnel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TunnelParams {
    /// The schedule's shape.
    pub shape: Shape,
    /// V0: the setpoint at the start (m/s).
    pub initial_speed: f64,
    /// V1: the setpoint the ramps and steps go to (m/s).
    pub final_speed: f64,
    /// t_start: when the ramp or the first step starts (s from the start of the run).
    pub ramp_start: f64,
    /// t_end: when the ramp reaches V1 (s).
    pub ramp_end: f64,
    /// t_hold: how long the up-and-down ramp stays at V1 (s).
    pub hold: f64,
    /// The height of one step (m/s).
    pub step_height: f64,
    /// The time between steps (s).
    pub step_period: f64,
    /// tau_fan: the fan's first-order time constant (s); 0 = the speed is the setpoint.
    pub fan_time_constant: f64,
}

impl Default for TunnelParams {
    /// A constant 15 m/s (the paper's Fig. 8 speed); the ramp parameters describe a slow
    /// sweep from 15 to 18 m/s over 100 s, the steps go by 1 m/s every 10 s; a 2 s fan lag.
    fn default() -> Self {
        TunnelParams {
            shape: Shape::Constant,
            initial_speed: 15.0,
            final_speed: 18.0,
            ramp_start: 10.0,
            ramp_end: 110.0,
            hold: 0.0,
            step_height: 1.0,
            step_period: 10.0,
            fan_time_constant: 2.0,
        }
    }
}

/// The setpoint on one linear piece of the schedule: r(t') = value + slope (t' - t) for
/// t <= t' < end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// The setpoint at the piece's start (its right limit at a jump) (m/s).
    pub value: f64,
    /// Its rate of change (m/s^2).
    pub slope: f64,
    /// The next breakpoint after the piece's start (s); infinite on the last piece.
    pub end: f64,
}

impl TunnelParams {
    /// Checks that the parameters describe a schedule.
    ///
    /// # Errors
    /// A message naming the first parameter (by its FMU name) that cannot be used.
    pub fn validate(&self) -> Result<(), String> {
        let values = [
            ("V0", self.initial_speed),
            ("V1", self.final_speed),
            ("t_start", self.ramp_start),
            ("t_end", self.ramp_end),
            ("t_hold", self.hold),
            ("step_height", self.step_height),
            ("step_period", self.step_period),
            ("tau_fan", self.fan_time_constant),
        ];
        if let Some((name, value)) = values.iter().find(|(_, v)| !v.is_finite()) {
            return Err(format!("parameter {name} = {value} is not a finite number"));
        }
        for (name, value) in [
            ("V0", self.initial_speed),
            ("V1", self.final_speed),
            ("t_hold", self.hold),
            ("tau_fan", self.fan_time_constant),
        ] {
            if value < 0.0 {
                return Err(format!("parameter {name} = {value} must be >= 0"));
            }
        }
        match self.shape {
            Shape::Constant => Ok(()),
            Shape::Ramp | Shape::UpAndDown if self.ramp_end <= self.ramp_start => Err(format!(
                "parameter t_end = {} must be after t_start = {}",
                self.ramp_end, self.ramp_start
            )),
            Shape::Steps if self.step_height <= 0.0 => Err(format!(
                "parameter step_height = {} must be > 0",
                self.step_height
            )),
            Shape::Steps if self.step_period <= 0.0 => Err(format!(
                "parameter step_period = {} must be > 0",
                self.step_period
            )),
            Shape::Ramp | Shape::UpAndDown | Shape::Steps => Ok(()),
        }
    }

    /// The rate of the ramps (m/s^2), (V1 - V0) / (t_end - t_start).
    fn ramp_rate(&self) -> f64 {
        (self.final_speed - self.initial_speed) / (self.ramp_end - self.ramp_start)
    }

    /// The linear piece of the schedule that starts at `t` (at a breakpoint, the one after it).
    #[must_use]
    pub fn piece(&self, t: f64) -> Piece {
        let (v0, v1) = (self.initial_speed, self.final_speed);
        let hold = |value: f64, end: f64| Piece {
            value,
            slope: 0.0,
            end,
        };
        let (start, top) = (self.ramp_start, self.ramp_end);
        match self.shape {
            Shape::Constant => hold(v0, f64::INFINITY),
            _ if t < start => hold(v0, start),
            Shape::Ramp | Shape::UpAndDown if t < top => Piece {
                value: v0 + self.ramp_rate() * (t - start),
                slope: self.ramp_rate(),
                end: top,
            },
            Shape::Ramp => hold(v1, f64::INFINITY),
            Shape::UpAndDown => {
                let down = top + self.hold;
                let bottom = down + (top - start);
                if t < down {
                    hold(v1, down)
                } else if t < bottom {
                    Piece {
                        value: v1 - self.ramp_rate() * (t - down),
                        slope: -self.ramp_rate(),
                        end: bottom,
                    }
                } else {
                    hold(v0, f64::INFINITY)
                }
            }
            Shape::Steps => self.step_piece(t),
        }
    }

    /// The piece of the staircase at `t >= t_start`.
    fn step_piece(&self, t: f64) -> Piece {
        let (v0, v1) = (self.initial_speed, self.final_speed);
        let (start, period) = (self.ramp_start, self.step_period);
        // Steps taken by t: k + 1, the (k + 1)-th at start + k period. Rounding of the
        // division is corrected so that a breakpoint always belongs to the piece after it.
        let mut k = ((t - start) / period).floor();
        if start + (k + 1.0) * period <= t {
            k += 1.0;
        }
        if start + k * period > t {
            k -= 1.0;
        }
        let rise = (k + 1.0) * self.step_height;
        let (value, reached) = if v1 >= v0 {
            ((v0 + rise).min(v1), v0 + rise >= v1)
        } else {
            ((v0 - rise).max(v1), v0 - rise <= v1)
        };
        Piece {
            value,
            slope: 0.0,
            end: if reached {
                f64::INFINITY
            } else {
                start + (k + 1.0) * period
            },
        }
    }

    /// The setpoint at `t` (s from the start of the run), the right limit at a step (m/s).
    #[must_use]
    pub fn setpoint(&self, t: f64) -> f64 {
        self.piece(t).value
    }
}

/// The speed after `interval` s of lag tau V' = r - V on a linear piece of setpoint that starts
/// at `value` with `slope`, from `speed` (the closed form of the module's documentation).
#[must_use]
pub fn lag_on_piece(speed: f64, value: f64, slope: f64, interval: f64, time_constant: f64) -> f64 {
    if time_constant == 0.0 {
        return value + slope * interval;
    }
    let lagging = slope * time_constant;
    value + slope * interval - lagging
        // libm::exp, not f64::exp: the same bits on every platform (README, "Platforms").
        + (speed - value + lagging) * libm::exp(-interval / time_constant)
}

/// The tunnel: its parameters, its clock and the test-section speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tunnel {
    params: TunnelParams,
    /// Time since the start of the run (s).
    time: f64,
    /// The test-section speed V_inf (m/s).
    speed: f64,
}

impl Tunnel {
    /// The tunnel at the start of a run, the fan settled on the first setpoint: V = r(0).
    ///
    /// # Errors
    /// As [`TunnelParams::validate`].
    pub fn new(params: TunnelParams) -> Result<Self, String> {
        params.validate()?;
        Ok(Tunnel {
            params,
            time: 0.0,
            speed: params.setpoint(0.0),
        })
    }

    /// The parameters.
    #[must_use]
    pub fn params(&self) -> &TunnelParams {
        &self.params
    }

    /// Time since the start of the run (s).
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The test-section speed V_inf now (m/s).
    #[must_use]
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// The setpoint now (m/s).
    #[must_use]
    pub fn setpoint(&self) -> f64 {
        self.params.setpoint(self.time)
    }

    /// Advances by `interval`, exactly: the step is cut at the schedule's breakpoints and the
    /// lag solved in closed form on each piece. Allocates nothing.
    ///
    /// # Errors
    /// A step that is not finite and > 0; the tunnel is then left as it was.
    pub fn advance(&mut self, interval: f64) -> Result<(), String> {
        if !(interval.is_finite() && interval > 0.0) {
            return Err(format!(
                "communication step {interval} s must be a finite number > 0"
            ));
        }
        let target = self.time + interval;
        let mut t = self.time;
        let mut speed = self.speed;
        // Every pass either reaches the target or moves t to a breakpoint after it, and a
        // schedule has at most a few breakpoints per step, so the loop ends.
        loop {
            let piece = self.params.piece(t);
            let stop = piece.end.min(target);
            speed = lag_on_piece(
                speed,
                piece.value,
                piece.slope,
                stop - t,
                self.params.fan_time_constant,
            );
            t = stop;
            if stop >= target {
                break;
            }
        }
        self.time = target;
        self.speed = speed;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The schedule as a sum of elementary changes, written down from its definition: a jump
    /// of J at time c (J H(t - c)) or a change of slope by S at time c (S (t - c) H(t - c)).
    enum Change {
        Jump(f64),
        Slope(f64),
    }

    /// The first-order response to the schedule by superposition, independent of the
    /// piecewise stepping: with V(0) = r(0), each jump J at c adds J (1 - e^-(t-c)/tau) and each
    /// change of slope S at c adds S ((t - c) - tau (1 - e^-(t-c)/tau)) for t > c.
    fn superposed(r0: f64, changes: &[(f64, Change)], tau: f64, t: f64) -> f64 {
        changes
            .iter()
            .filter(|(c, _)| t > *c)
            .map(|(c, change)| {
                let decay = 1.0 - (-(t - c) / tau).exp();
                match change {
                    Change::Jump(j) => j * decay,
                    Change::Slope(s) => s * ((t - c) - tau * decay),
                }
            })
            .sum::<f64>()
            + r0
    }

    /// Runs `tunnel` in steps of `h` to `end` and returns the worst difference from `exact`.
    fn worst_difference(mut tunnel: Tunnel, h: f64, end: f64, exact: impl Fn(f64) -> f64) -> f64 {
        let steps = (end / h).round() as usize;
        let mut worst: f64 = (tunnel.speed() - exact(0.0)).abs();
        for k in 1..=steps {
            tunnel.advance(h).unwrap();
            worst = worst.max((tunnel.speed() - exact(k as f64 * h)).abs());
        }
        worst
    }

    fn params(shape: Shape) -> TunnelParams {
        TunnelParams {
            shape,
            initial_speed: 10.0,
            final_speed: 16.0,
            ramp_start: 1.3,
            ramp_end: 4.3,
            hold: 0.7,
            step_height: 2.5,
            step_period: 1.1,
            fan_time_constant: 0.6,
        }
    }

    #[test]
    fn constant_setpoint_holds_the_speed() {
        let p = params(Shape::Constant);
        let worst = worst_difference(Tunnel::new(p).unwrap(), 0.01, 5.0, |_| 10.0);
        assert_eq!(worst, 0.0);
    }

    #[test]
    fn ramp_follows_the_analytic_first_order_response() {
        let p = params(Shape::Ramp);
        let rate = 6.0 / 3.0;
        let changes = [(1.3, Change::Slope(rate)), (4.3, Change::Slope(-rate))];
        // 7 ms steps do not land on the breakpoints 1.3 and 4.3.
        let exact = |t| superposed(10.0, &changes, 0.6, t);
        let worst = worst_difference(Tunnel::new(p).unwrap(), 0.007, 9.0, exact);
        assert!(worst < 1e-9, "ramp off by {worst}");
    }

    #[test]
    fn up_and_down_ramp_follows_the_analytic_first_order_response() {
        let p = params(Shape::UpAndDown);
        let rate = 2.0;
        // Up at 1.3, top at 4.3, held until 5.0, down until 8.0.
        let changes = [
            (1.3, Change::Slope(rate)),
            (4.3, Change::Slope(-rate)),
            (5.0, Change::Slope(-rate)),
            (8.0, Change::Slope(rate)),
        ];
        let exact = |t| superposed(10.0, &changes, 0.6, t);
        let worst = worst_difference(Tunnel::new(p).unwrap(), 0.013, 12.0, exact);
        assert!(worst < 1e-9, "up-and-down ramp off by {worst}");
        let mut tunnel = Tunnel::new(p).unwrap();
        tunnel.advance(12.0).unwrap();
        assert!((tunnel.speed() - 10.0).abs() < 1e-2);
    }

    #[test]
    fn down_and_up_ramp_follows_the_analytic_first_order_response() {
        // V1 < V0: 18 -> 4 m/s from 0.5 to 2.5 s, held 1 s, back to 18 at 5.5 s.
        let p = TunnelParams {
            initial_speed: 18.0,
            final_speed: 4.0,
            ramp_start: 0.5,
            ramp_end: 2.5,
            hold: 1.0,
            ..params(Shape::UpAndDown)
        };
        let rate = -7.0;
        let changes = [
            (0.5, Change::Slope(rate)),
            (2.5, Change::Slope(-rate)),
            (3.5, Change::Slope(-rate)),
            (5.5, Change::Slope(rate)),
        ];
        let exact = |t| superposed(18.0, &changes, 0.6, t);
        let worst = worst_difference(Tunnel::new(p).unwrap(), 0.011, 9.0, exact);
        assert!(worst < 1e-9, "down-and-up ramp off by {worst}");
    }

    #[test]
    fn steps_follow_the_analytic_first_order_response() {
        let p = params(Shape::Steps);
        // 10 -> 12.5 at 1.3, -> 15 at 2.4, -> 16 (clipped) at 3.5, then no more.
        let changes = [
            (1.3, Change::Jump(2.5)),
            (2.4, Change::Jump(2.5)),
            (3.5, Change::Jump(1.0)),
        ];
        let exact = |t| superposed(10.0, &changes, 0.6, t);
        let worst = worst_difference(Tunnel::new(p).unwrap(), 0.009, 8.0, exact);
        assert!(worst < 1e-9, "steps off by {worst}");
        assert_eq!(p.setpoint(100.0), 16.0);
    }

    #[test]
    fn steps_down_and_steps_on_communication_points() {
        let p = TunnelParams {
            initial_speed: 16.0,
            final_speed: 10.0,
            ramp_start: 0.5,
            step_period: 0.25,
            step_height: 2.0,
            ..params(Shape::Steps)
        };
        let changes = [
            (0.5, Change::Jump(-2.0)),
            (0.75, Change::Jump(-2.0)),
            (1.0, Change::Jump(-2.0)),
        ];
        let exact = |t| superposed(16.0, &changes, 0.6, t);
        // 1/64 s steps land exactly on every breakpoint.
        let worst = worst_difference(Tunnel::new(p).unwrap(), 1.0 / 64.0, 4.0, exact);
        assert!(worst < 1e-9, "steps down off by {worst}");
    }

    #[test]
    fn no_fan_lag_gives_the_setpoint() {
        let p = TunnelParams {
            fan_time_constant: 0.0,
            ..params(Shape::Ramp)
        };
        let mut tunnel = Tunnel::new(p).unwrap();
        tunnel.advance(2.8).unwrap();
        assert!((tunnel.speed() - 13.0).abs() < 1e-12);
    }

    #[test]
    fn one_long_step_equals_many_short_ones() {
        let p = params(Shape::UpAndDown);
        let mut long = Tunnel::new(p).unwrap();
        long.advance(6.5).unwrap();
        let mut short = Tunnel::new(p).unwrap();
        for _ in 0..650 {
            short.advance(0.01).unwrap();
        }
        assert!((long.speed() - short.speed()).abs() < 1e-9);
    }

    #[test]
    fn bad_parameters_are_refused_by_name() {
        let bad = TunnelParams {
            ramp_end: 1.0,
            ..params(Shape::Ramp)
        };
        assert!(Tunnel::new(bad).unwrap_err().contains("t_end"));
        let bad = TunnelParams {
            step_period: 0.0,
            ..params(Shape::Steps)
        };
        assert!(Tunnel::new(bad).unwrap_err().contains("step_period"));
        let bad = TunnelParams {
            fan_time_constant: f64::NAN,
            ..params(Shape::Constant)
        };
        assert!(Tunnel::new(bad).unwrap_err().contains("tau_fan"));
        let mut t = Tunnel::new(params(Shape::Ramp)).unwrap();
        assert!(t.advance(0.0).is_err());
        assert_eq!(t.time(), 0.0);
    }
}
