//! The valve between the control law's command and the orifice (issue 11;
//! MODEL.md "The valve"; `[valve]`).
//!
//! The law commands an orifice area `A_c = π d_c²/4` (0 or the open one). The valve
//! passes it on after a pure delay τ_d, and its area `A` then follows the delayed
//! command `A_t(t) = A_c(t − τ_d)` either to first order, with one time constant
//! opening and another closing,
//!
//! ```text
//! τ_o Ȧ = A_t − A  (A_t > A),     τ_c Ȧ = A_t − A  (A_t < A)
//! A(t) = A_t + (A(t₀) − A_t) e^{−(t − t₀)/τ}            (A_t constant since t₀)
//! ```
//!
//! or at a limited rate, `Ȧ = ±r` until it reaches `A_t`:
//! `A(t) = A(t₀) + sign(A_t − A(t₀)) min(r (t − t₀), |A_t − A(t₀)|)`.
//! (A time constant of 0 is an instant response in that direction; no rate limit is
//! r = ∞.)
//!
//! The command is piecewise constant (the laws give 0 or the open diameter and
//! switch at located events), so between its changes the valve is a linear element
//! with a constant input and the closed forms above are its exact solution: the valve
//! holds the last change of its target (time, area, target) and evaluates them,
//! rather than integrating a state that would only add error. What it remembers is
//! discrete, changed only at accepted points of a run: at the law's located events
//! (adaptive driver) or once per step (fixed-step drivers, a controller sampled at
//! the step rate). The delayed commands wait in a queue; their arrivals, and the
//! instant a rate-limited area reaches its target (a kink), are the valve's own
//! events ([`ValveState::next_change_s`]), which the adaptive driver meets exactly.
//!
//! With no delay, no time constant and no rate limit there is no valve: the models
//! use the command itself, bit for bit as before.

use std::f64::consts::PI;

use crate::error::SimError;
use crate::params::ValveParams;

/// How many delayed commands the valve holds at once.
pub const DELAY_CAPACITY: usize = 32;

/// Area of a circular opening of diameter `d` (m²).
#[inline]
pub fn area_of_diameter_m2(d: f64) -> f64 {
    PI * d * d / 4.0
}

/// The diameter of a circular opening of area `a` (m).
#[inline]
pub fn diameter_of_area_m(a: f64) -> f64 {
    (4.0 * a.max(0.0) / PI).sqrt()
}

/// A valve's constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Valve {
    /// Pure delay τ_d (s).
    pub delay_s: f64,
    /// Opening time constant τ_o (s; 0: instant).
    pub opening_time_constant_s: f64,
    /// Closing time constant τ_c (s; 0: instant).
    pub closing_time_constant_s: f64,
    /// Rate limit r on the area (m²/s; 0: none, the time constants apply).
    pub area_rate_limit_m2_s: f64,
}

impl Valve {
    /// The valve a parameter set names; `None` when it does nothing.
    pub fn of(p: &ValveParams) -> Option<Self> {
        p.active().then_some(Self {
            delay_s: p.delay_s,
            opening_time_constant_s: p.opening_time_constant_s,
            closing_time_constant_s: p.closing_time_constant_s,
            area_rate_limit_m2_s: p.area_rate_limit_m2_s,
        })
    }

    /// The area at `t` of a valve at `from_m2` at `from_s` heading for `target_m2`.
    #[inline]
    fn area_m2(&self, from_m2: f64, from_s: f64, target_m2: f64, t: f64) -> f64 {
        let dt = (t - from_s).max(0.0);
        let gap = target_m2 - from_m2;
        if gap == 0.0 {
            return target_m2;
        }
        if self.area_rate_limit_m2_s > 0.0 {
            let moved = self.area_rate_limit_m2_s * dt;
            if moved >= gap.abs() {
                target_m2
            } else {
                from_m2 + moved.copysign(gap)
            }
        } else {
            let tau = if gap > 0.0 {
                self.opening_time_constant_s
            } else {
                self.closing_time_constant_s
            };
            if tau == 0.0 {
                target_m2
            } else {
                target_m2 - gap * (-dt / tau).exp()
            }
        }
    }
}

/// The valve's discrete state: the last change of its target and the delayed
/// commands still on their way.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValveState {
    valve: Valve,
    /// The latest command (m²), delayed or not, and its diameter (m).
    command_m2: f64,
    command_d: f64,
    /// The target in force since `from_s` (m²), and its diameter (m): an area at its
    /// target reports the commanded diameter itself, not √(4A/π) of it (bit for bit).
    target_m2: f64,
    target_d: f64,
    /// The area at `from_s` (m²).
    from_m2: f64,
    from_s: f64,
    /// Delayed commands `(arrival time, area, diameter)`, a ring in arrival order.
    pending: [(f64, f64, f64); DELAY_CAPACITY],
    head: usize,
    len: usize,
}

impl ValveState {
    /// A valve at rest at the command `diameter_m` at `t`.
    pub fn start(valve: Valve, t: f64, diameter_m: f64) -> Self {
        let a = area_of_diameter_m2(diameter_m);
        Self {
            valve,
            command_m2: a,
            command_d: diameter_m,
            target_m2: a,
            target_d: diameter_m,
            from_m2: a,
            from_s: t,
            pending: [(0.0, 0.0, 0.0); DELAY_CAPACITY],
            head: 0,
            len: 0,
        }
    }

    /// The latest commanded diameter (m).
    pub fn command_diameter_m(&self) -> f64 {
        self.command_d
    }

    /// A new command at `t` (a time the run has accepted, not before the last one).
    pub fn command(&mut self, t: f64, diameter_m: f64) -> Result<(), SimError> {
        let a = area_of_diameter_m2(diameter_m);
        if a == self.command_m2 {
            return Ok(());
        }
        self.command_m2 = a;
        self.command_d = diameter_m;
        if self.valve.delay_s == 0.0 {
            self.retarget(t, a, diameter_m);
            return Ok(());
        }
        if self.len == DELAY_CAPACITY {
            return Err(SimError::ValveDelayFull {
                time_s: t,
                delay_s: self.valve.delay_s,
                capacity: DELAY_CAPACITY,
                per_switch_s: self.valve.delay_s / DELAY_CAPACITY as f64,
            });
        }
        self.pending[(self.head + self.len) % DELAY_CAPACITY] =
            (t + self.valve.delay_s, a, diameter_m);
        self.len += 1;
        Ok(())
    }

    fn retarget(&mut self, t: f64, target_m2: f64, target_d: f64) {
        self.from_m2 = self
            .valve
            .area_m2(self.from_m2, self.from_s, self.target_m2, t);
        self.from_s = t;
        self.target_m2 = target_m2;
        self.target_d = target_d;
    }

    /// The area at `t` (m²) and the target's `(area, diameter)` then, counting
    /// delayed commands that have arrived by then but are not yet applied (a fixed
    /// step's stages run ahead of its end).
    #[inline]
    fn at(&self, t: f64) -> (f64, f64, f64) {
        let (mut from, mut from_s) = (self.from_m2, self.from_s);
        let (mut target, mut target_d) = (self.target_m2, self.target_d);
        for k in 0..self.len {
            let (due, a, d) = self.pending[(self.head + k) % DELAY_CAPACITY];
            if due > t {
                break;
            }
            from = self.valve.area_m2(from, from_s, target, due);
            from_s = due;
            (target, target_d) = (a, d);
        }
        (
            self.valve.area_m2(from, from_s, target, t),
            target,
            target_d,
        )
    }

    /// The area at `t` (m²).
    #[inline(never)]
    pub fn area_m2(&self, t: f64) -> f64 {
        self.at(t).0
    }

    /// The opening at `t` as a diameter (m): the diameter of [`Self::area_m2`] (the
    /// commanded diameter itself once the area has reached it).
    #[inline(never)]
    pub fn diameter_m(&self, t: f64) -> f64 {
        let (a, target, d) = self.at(t);
        if a == target {
            d
        } else {
            diameter_of_area_m(a)
        }
    }

    /// When the valve's motion next changes on its own: the arrival of a delayed
    /// command, or a rate-limited area reaching its target. `None`: not before the
    /// next command.
    pub fn next_change_s(&self) -> Option<f64> {
        let arrival = (self.len > 0).then(|| self.pending[self.head].0);
        let gap = self.target_m2 - self.from_m2;
        let reach = (self.valve.area_rate_limit_m2_s > 0.0 && gap != 0.0)
            .then(|| self.from_s + gap.abs() / self.valve.area_rate_limit_m2_s);
        match (arrival, reach) {
            (Some(a), Some(r)) => Some(a.min(r)),
            (a, r) => a.or(r),
        }
    }

    /// Applies every change due at or before `t`: arrived commands become the target,
    /// a rate-limited area that has reached its target rests there.
    pub fn advance(&mut self, t: f64) {
        while let Some(next) = self.next_change_s().filter(|n| *n <= t) {
            if self.len > 0 && self.pending[self.head].0 == next {
                let (due, a, d) = self.pending[self.head];
                self.head = (self.head + 1) % DELAY_CAPACITY;
                self.len -= 1;
                self.retarget(due, a, d);
            } else {
                self.from_m2 = self.target_m2;
                self.from_s = next;
            }
        }
    }

    /// Whether air can pass from `t` on until the valve's next change or command: the
    /// area is open, or opening from 0 now.
    pub fn passes_flow(&self, t: f64) -> bool {
        self.area_m2(t) > 0.0 || self.target_m2 > 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn valve(delay: f64, open: f64, close: f64, rate: f64) -> Valve {
        Valve {
            delay_s: delay,
            opening_time_constant_s: open,
            closing_time_constant_s: close,
            area_rate_limit_m2_s: rate,
        }
    }

    #[test]
    fn no_valve_without_a_delay_time_constant_or_rate() {
        assert!(Valve::of(&ValveParams::default()).is_none());
        let p = ValveParams {
            closing_time_constant_s: 0.01,
            ..ValveParams::default()
        };
        assert!(Valve::of(&p).is_some());
    }

    #[test]
    fn delayed_commands_arrive_in_order_and_the_queue_is_bounded() {
        let d = 0.0127;
        let a = area_of_diameter_m2(d);
        let mut v = ValveState::start(valve(0.1, 0.0, 0.0, 0.0), 0.0, 0.0);
        v.command(1.0, d).unwrap();
        v.command(1.05, 0.0).unwrap();
        assert_eq!(v.next_change_s(), Some(1.1));
        assert_eq!(
            (v.area_m2(1.0999), v.area_m2(1.1), v.area_m2(1.16)),
            (0.0, a, 0.0)
        );
        v.advance(1.1);
        // 1.05 + 0.1 in floating point.
        assert_eq!(v.next_change_s(), Some(1.05 + 0.1));
        v.advance(2.0);
        assert_eq!(v.next_change_s(), None);
        for k in 0..DELAY_CAPACITY {
            v.command(3.0 + k as f64 * 1e-3, if k % 2 == 0 { d } else { 0.0 })
                .unwrap();
        }
        assert!(matches!(
            v.command(4.0, d),
            Err(SimError::ValveDelayFull { .. })
        ));
    }

    #[test]
    fn a_rate_limited_area_reaches_its_target_at_the_announced_time() {
        let d = 0.0127;
        let a = area_of_diameter_m2(d);
        let r = a / 0.2;
        let mut v = ValveState::start(valve(0.0, 0.0, 0.0, r), 0.0, 0.0);
        v.command(1.0, d).unwrap();
        let reach = v.next_change_s().unwrap();
        assert!((reach - 1.2).abs() < 1e-15);
        assert!((v.area_m2(1.1) - a / 2.0).abs() < 1e-18);
        v.advance(reach);
        assert_eq!((v.next_change_s(), v.area_m2(5.0)), (None, a));
    }
}
