//! Memory for a switching law: a hysteresis band on each switching function and
//! a minimum dwell time of the orifice (MODEL.md "Hysteresis and dwell";
//! `[control] hysteresis_m`, `hysteresis_m_s`, `min_dwell_s`).
//!
//! Each switching function `g_i` gets a comparator with hysteresis: it is held on
//! a side, the positive one flipping to the other only when `g_i ≤ −b_i` and the
//! other to the positive only when `g_i > b_i` (`b_i` the band of its quantity; at
//! `b = 0` the side is `g > 0`, the laws' own convention). The law's rule on the
//! sides ([`ControlLaw::orifice_diameter_on_sides_m`]) gives the diameter. After
//! each change of the diameter the output is locked for the dwell time: the
//! comparators go on tracking, and when the lock ends the diameter follows
//! whatever sides they then hold (a relay with a lockout timer).
//!
//! The memory is a discrete state beside the continuous one, changed only at
//! states a run has accepted, never at an integrator's trial stage:
//!
//! - the adaptive driver locates, as events, the sign changes of the shifted
//!   functions `g_i ± b_i` ([`LawMemory::event_functions`]) and the lock's end
//!   `t − t_lock`, and updates the memory there ([`LawMemory::observe_event`]);
//! - the fixed-step drivers update it from each accepted step's end state
//!   ([`LawMemory::observe`]): a controller sampled at the step rate, whose
//!   switches and lock ends are resolved to one step.
//!
//! With no band and no dwell the laws run without memory, exactly as before.

use super::{ControlInput, ControlLaw, SwitchingQuantity, MAX_SWITCHING_FUNCTIONS};
use crate::params::Parameters;

/// The most event functions a memory gives: the law's, and the lock's end.
pub const MAX_MEMORY_FUNCTIONS: usize = MAX_SWITCHING_FUNCTIONS + 1;

/// Hysteresis bands and dwell time, options on every switching law.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SwitchingOptions {
    /// Band on displacement functions (x_s, x_s − x_t), m (`control.hysteresis_m`).
    pub hysteresis_m: f64,
    /// Band on velocity functions (v_s, v_t, v_s − v_t, the hybrid's blend), m/s
    /// (`control.hysteresis_m_s`).
    pub hysteresis_m_s: f64,
    /// Least time between two changes of the orifice, s (`control.min_dwell_s`).
    pub min_dwell_s: f64,
}

impl SwitchingOptions {
    /// The options a parameter set names.
    pub fn of(p: &Parameters) -> Self {
        Self {
            hysteresis_m: p.control.hysteresis_m,
            hysteresis_m_s: p.control.hysteresis_m_s,
            min_dwell_s: p.control.min_dwell_s,
        }
    }

    /// The band of a function measuring `q`.
    pub fn band(&self, q: SwitchingQuantity) -> f64 {
        match q {
            SwitchingQuantity::Displacement => self.hysteresis_m,
            SwitchingQuantity::Velocity => self.hysteresis_m_s,
            SwitchingQuantity::Other => 0.0,
        }
    }

    /// Whether the options ask for no memory at all (no band, no dwell).
    pub fn is_memoryless(&self) -> bool {
        self.hysteresis_m == 0.0 && self.hysteresis_m_s == 0.0 && self.min_dwell_s == 0.0
    }
}

/// The discrete state of a switching law run with memory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawMemory {
    n: usize,
    band: [f64; MAX_SWITCHING_FUNCTIONS],
    positive: [bool; MAX_SWITCHING_FUNCTIONS],
    diameter_m: f64,
    min_dwell_s: f64,
    /// Whether the output is locked, and until when.
    locked: bool,
    lock_end_s: f64,
}

impl LawMemory {
    /// The memory of `law` under `options`, starting at `s` (each side from the sign
    /// of its function there, `g > 0`). `None` when there is nothing to remember: no
    /// band and no dwell, no switching function, or no rule on the sides.
    pub fn start<L: ControlLaw>(
        law: &L,
        options: SwitchingOptions,
        s: &ControlInput,
    ) -> Option<Self> {
        if options.is_memoryless() {
            return None;
        }
        let mut g = [0.0; MAX_SWITCHING_FUNCTIONS];
        let n = law.switching_functions(s, &mut g);
        if n == 0 {
            return None;
        }
        let mut q = [SwitchingQuantity::Other; MAX_SWITCHING_FUNCTIONS];
        law.switching_quantities(&mut q);
        let mut memory = Self {
            n,
            band: q.map(|q| options.band(q)),
            positive: g.map(|g| g > 0.0),
            diameter_m: 0.0,
            min_dwell_s: options.min_dwell_s,
            locked: false,
            lock_end_s: f64::NEG_INFINITY,
        };
        memory.diameter_m = law.orifice_diameter_on_sides_m(memory.sides())?;
        Some(memory)
    }

    /// The diameter the memory holds (m).
    #[inline]
    pub fn diameter_m(&self) -> f64 {
        self.diameter_m
    }

    /// The side each switching function is held on (`true`: positive).
    pub fn sides(&self) -> &[bool] {
        &self.positive[..self.n]
    }

    /// The end of the current lock, if the output is locked.
    pub fn lock_end_s(&self) -> Option<f64> {
        self.locked.then_some(self.lock_end_s)
    }

    /// The functions whose sign changes the adaptive driver locates, written into
    /// `h` with the side each is on now (`side[i]`: `h_i > 0`): `g_i + b_i` for a
    /// function on its positive side (it flips when that falls to ≤ 0), `g_i − b_i`
    /// on the other (it flips when that rises above 0); and while locked, last,
    /// `t − t_lock` (≤ 0 until the lock ends). Returns how many.
    pub fn event_functions<L: ControlLaw>(
        &self,
        law: &L,
        s: &ControlInput,
        h: &mut [f64],
        side: &mut [bool],
    ) -> usize {
        let mut g = [0.0; MAX_SWITCHING_FUNCTIONS];
        law.switching_functions(s, &mut g);
        for i in 0..self.n {
            let b = if self.positive[i] {
                self.band[i]
            } else {
                -self.band[i]
            };
            h[i] = g[i] + b;
            side[i] = self.positive[i];
        }
        if self.locked {
            h[self.n] = s.t_s - self.lock_end_s;
            side[self.n] = false;
            self.n + 1
        } else {
            self.n
        }
    }

    /// Updates the memory from a state the run has accepted (a fixed step's end):
    /// each side flips where its function lies beyond its band on the other side;
    /// then the diameter follows the sides unless the output is locked. Says whether
    /// the diameter changed.
    pub fn observe<L: ControlLaw>(&mut self, law: &L, s: &ControlInput) -> bool {
        self.read_sides(law, s, None);
        self.decide(law, s.t_s)
    }

    /// Updates the memory at a located event of function `index` (in
    /// [`Self::event_functions`]'s order): that function's side flips (it crossed),
    /// the others are read as in [`Self::observe`]. Says whether the diameter changed.
    pub fn observe_event<L: ControlLaw>(
        &mut self,
        law: &L,
        s: &ControlInput,
        index: usize,
    ) -> bool {
        self.read_sides(law, s, Some(index));
        self.decide(law, s.t_s)
    }

    fn read_sides<L: ControlLaw>(&mut self, law: &L, s: &ControlInput, crossed: Option<usize>) {
        let mut g = [0.0; MAX_SWITCHING_FUNCTIONS];
        law.switching_functions(s, &mut g);
        let n = self.n;
        for (i, ((side, g), b)) in self.positive[..n]
            .iter_mut()
            .zip(&g)
            .zip(&self.band)
            .enumerate()
        {
            if crossed == Some(i) {
                *side = !*side;
            } else if *g > *b {
                *side = true;
            } else if *g <= -*b {
                *side = false;
            }
        }
    }

    fn decide<L: ControlLaw>(&mut self, law: &L, t_s: f64) -> bool {
        if self.locked {
            if t_s < self.lock_end_s {
                return false;
            }
            self.locked = false;
        }
        let d = law
            .orifice_diameter_on_sides_m(self.sides())
            .unwrap_or(self.diameter_m);
        if d == self.diameter_m {
            return false;
        }
        self.diameter_m = d;
        if self.min_dwell_s > 0.0 {
            self.locked = true;
            self.lock_end_s = t_s + self.min_dwell_s;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::{Approach, Position};

    fn at(t: f64, x: f64, v: f64) -> ControlInput {
        ControlInput {
            t_s: t,
            sprung_displacement_m: x,
            sprung_velocity_m_s: v,
            ..ControlInput::default()
        }
    }

    #[test]
    fn no_band_and_no_dwell_need_no_memory() {
        let law = Approach {
            open_diameter_m: 0.01,
        };
        let none = SwitchingOptions::default();
        assert!(LawMemory::start(&law, none, &at(0.0, 0.1, 0.1)).is_none());
        struct NoRule;
        impl ControlLaw for NoRule {
            fn orifice_diameter_m(&self, _s: &ControlInput) -> f64 {
                0.0
            }
        }
        let some = SwitchingOptions {
            hysteresis_m: 0.001,
            ..none
        };
        assert!(LawMemory::start(&NoRule, some, &at(0.0, 0.1, 0.1)).is_none());
    }

    #[test]
    fn a_side_flips_only_past_its_band() {
        let law = Position {
            open_diameter_m: 0.01,
        };
        let opts = SwitchingOptions {
            hysteresis_m: 0.002,
            ..SwitchingOptions::default()
        };
        let mut m = LawMemory::start(&law, opts, &at(0.0, -0.01, 0.0)).unwrap();
        assert_eq!(m.diameter_m(), 0.01, "below equilibrium: open");
        // Up through 0 and into the band: still open.
        assert!(!m.observe(&law, &at(0.1, 0.0015, 0.0)));
        assert_eq!(m.sides(), &[false]);
        // Past +band: closed.
        assert!(m.observe(&law, &at(0.2, 0.0021, 0.0)));
        assert_eq!(m.diameter_m(), 0.0);
        // Back down into the band: still closed; past −band: open.
        assert!(!m.observe(&law, &at(0.3, -0.0019, 0.0)));
        assert!(m.observe(&law, &at(0.4, -0.002, 0.0)));
        assert_eq!(m.diameter_m(), 0.01);
        // The shifted function the event locator sees is g − b on the negative side.
        let (mut h, mut side) = ([0.0; MAX_MEMORY_FUNCTIONS], [true; MAX_MEMORY_FUNCTIONS]);
        let n = m.event_functions(&law, &at(0.5, 0.001, 0.0), &mut h, &mut side);
        assert_eq!(n, 1);
        assert!((h[0] - (0.001 - 0.002)).abs() < 1e-18 && !side[0]);
    }

    #[test]
    fn the_dwell_locks_the_output_and_then_follows_the_sides() {
        let law = Position {
            open_diameter_m: 0.01,
        };
        let opts = SwitchingOptions {
            min_dwell_s: 0.05,
            ..SwitchingOptions::default()
        };
        let mut m = LawMemory::start(&law, opts, &at(0.0, -0.01, 0.0)).unwrap();
        assert!(m.observe(&law, &at(0.10, 0.001, 0.0)), "closes at 0.10 s");
        assert_eq!(m.lock_end_s(), Some(0.15000000000000002));
        // Below again at 0.12 s: the comparator follows, the output is locked.
        assert!(!m.observe(&law, &at(0.12, -0.001, 0.0)));
        assert_eq!((m.sides(), m.diameter_m()), (&[false][..], 0.0));
        // The lock's end is an event function, ≤ 0 until then.
        let (mut h, mut side) = ([0.0; MAX_MEMORY_FUNCTIONS], [true; MAX_MEMORY_FUNCTIONS]);
        assert_eq!(
            m.event_functions(&law, &at(0.14, -0.001, 0.0), &mut h, &mut side),
            2
        );
        assert!(h[1] < 0.0 && !side[1]);
        // At the lock's end the output follows the comparator: open.
        assert!(m.observe_event(&law, &at(0.1500001, -0.001, 0.0), 1));
        assert_eq!(m.diameter_m(), 0.01);
    }
}
