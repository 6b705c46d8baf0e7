//! The levelling valve and the load step (issue 11; MODEL.md "Levelling";
//! `[levelling]`, `[vehicle] load_step_kg`).
//!
//! A slow outer loop holds the suspension at its design deflection `x_s − x_t = 0`
//! (the static equilibrium at the initial load) when the load changes. It watches
//! the height error `e`, the deflection through a first-order low-pass of time
//! constant τ_f (`τ_f ė = (x_s − x_t) − e`, a state; τ_f = 0: the deflection itself),
//! and acts only after `e` has stayed outside the dead band `|e| ≤ b` for the delay τ
//! (so ride motion, which crosses back within a cycle, does not move it): then the
//! supply opens (body low, `e < −b`) or the exhaust (body high, `e > b`) until `e` is
//! back inside the band. Through them
//!
//! ```text
//! ṁ_sup = max(0, ṁ(p_sup, ρ_sup → p_s; d_sup)),   ρ_sup = p_sup/(R T_wall)
//! ṁ_exh = max(0, −ṁ(p_s, ρ_s → p0; d_exh))
//! ```
//!
//! with ṁ the compressible nozzle law ([`CompressibleFlow`], the orifice's discharge
//! coefficient; no backflow: a check valve in the supply line, and the exhaust only
//! vents). The spring's air gains `ṁ_sup − ṁ_exh`; the air added `∫ṁ_sup dt` and
//! vented `∫ṁ_exh dt` are two state slots, and the accumulator holds the rest of the
//! total `m₀ + added − vented`, so the balance
//! `m(t) − m₀ − added + vented = 0` is what the report checks.
//!
//! The valve's state (closed, supplying, exhausting) and the time the error left the
//! band are discrete: changed at located events in the adaptive driver (the band's
//! edges `e ∓ b`, the delay's end `t − t_out − τ`, the design height `e = 0` where an
//! open valve closes) and once per step in the fixed-step
//! drivers. The load step is a known-time event: the body's mass is
//! `m_s + Δm` from `t_step` on; the tire's reference still carries the initial
//! weight (`x_t = z` at the initial load), so the extra weight compresses the tire too.

use crate::params::Parameters;
use crate::physics::flow::{CompressibleFlow, FlowModel, OrificeState};
use crate::physics::state::{State, StateLayout, CORE_DIM, STATE_CAPACITY};

// The core five, the accelerometer filter's three, the two levelling slots and the
// height filter's.
const MOST_SLOTS: usize = CORE_DIM + 3 + LEVELLING_SLOTS.len() + 1;
const _: () = assert!(MOST_SLOTS <= STATE_CAPACITY);

/// The names of the levelling slots.
pub const LEVELLING_SLOTS: [&str; 2] = ["air added (kg)", "air vented (kg)"];

/// The name of the height filter's slot.
pub const FILTER_SLOT: &str = "filtered height error (m)";

/// The load put on the sprung mass at a known time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadStep {
    /// The mass added (kg; negative: taken off).
    pub mass_kg: f64,
    /// When (s).
    pub time_s: f64,
}

/// The levelling valve's constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevellingValve {
    /// τ (s).
    pub delay_s: f64,
    /// τ_f (s; 0: no filter).
    pub height_filter_s: f64,
    /// b (m).
    pub dead_band_m: f64,
    /// Supply pressure (Pa, absolute) and density (kg/m³).
    pub supply_pressure_pa: f64,
    /// ρ_sup = p_sup/(R T_wall).
    pub supply_density_kg_m3: f64,
    /// Supply restriction (m).
    pub supply_diameter_m: f64,
    /// Exhaust restriction (m).
    pub exhaust_diameter_m: f64,
    /// The atmosphere the exhaust vents to: pressure (Pa) and density (kg/m³).
    pub ambient_pressure_pa: f64,
    /// ρ0.
    pub ambient_density_kg_m3: f64,
    /// The restrictions' flow law.
    pub flow: CompressibleFlow,
}

impl LevellingValve {
    /// The valve a parameter set names (`None`: levelling off).
    pub fn of(p: &Parameters) -> Option<Self> {
        let l = &p.levelling;
        l.enabled.then(|| Self {
            delay_s: l.delay_s,
            height_filter_s: l.height_filter_s,
            dead_band_m: l.dead_band_m,
            supply_pressure_pa: l.supply_pressure_pa,
            supply_density_kg_m3: l.supply_pressure_pa
                / (p.gas.gas_constant_j_kg_k * p.gas.wall_temperature_k),
            supply_diameter_m: l.supply_diameter_m,
            exhaust_diameter_m: l.exhaust_diameter_m,
            ambient_pressure_pa: p.air_spring.ambient_pressure_pa,
            ambient_density_kg_m3: p.air_spring.ambient_density_kg_m3,
            flow: CompressibleFlow::new(p),
        })
    }

    /// The supply's flow into a spring at `(p_s, ρ_s)` (kg/s, ≥ 0).
    #[inline]
    pub fn supply_kg_s(&self, spring_pressure_pa: f64, spring_density_kg_m3: f64) -> f64 {
        self.flow
            .mass_flow_kg_s(&OrificeState {
                spring_pressure_pa,
                accumulator_pressure_pa: self.supply_pressure_pa,
                spring_density_kg_m3,
                accumulator_density_kg_m3: self.supply_density_kg_m3,
                diameter_m: self.supply_diameter_m,
            })
            .map_or(0.0, |m| m.max(0.0))
    }

    /// The exhaust's flow out of a spring at `(p_s, ρ_s)` (kg/s, ≥ 0).
    #[inline]
    pub fn exhaust_kg_s(&self, spring_pressure_pa: f64, spring_density_kg_m3: f64) -> f64 {
        self.flow
            .mass_flow_kg_s(&OrificeState {
                spring_pressure_pa,
                accumulator_pressure_pa: self.ambient_pressure_pa,
                spring_density_kg_m3,
                accumulator_density_kg_m3: self.ambient_density_kg_m3,
                diameter_m: self.exhaust_diameter_m,
            })
            .map_or(0.0, |m| (-m).max(0.0))
    }
}

/// What the levelling valve does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ValvePosition {
    /// Closed.
    #[default]
    Closed,
    /// Supplying air (the body sat low).
    Supply,
    /// Venting air (the body sat high).
    Exhaust,
}

impl ValvePosition {
    /// `+1` supplying, `−1` exhausting, `0` closed: the recorder's column.
    pub fn signum(self) -> f64 {
        match self {
            ValvePosition::Closed => 0.0,
            ValvePosition::Supply => 1.0,
            ValvePosition::Exhaust => -1.0,
        }
    }
}

/// What a recorded row shows of the levelling valve (all 0 and closed without it).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LevellingReading {
    /// The height error the valve sees (m; the filtered deflection).
    pub error_m: f64,
    /// The valve's position.
    pub valve: ValvePosition,
    /// Its net flow into the spring, supply − exhaust (kg/s).
    pub flow_kg_s: f64,
    /// Air added so far (kg).
    pub air_added_kg: f64,
    /// Air vented so far (kg).
    pub air_vented_kg: f64,
}

/// The levelling loop's discrete state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LevellingState {
    /// The valve.
    pub valve: ValvePosition,
    /// With the valve closed and the error outside the band: since when, and
    /// whether low (`e < −b`).
    pub outside_since: Option<(f64, bool)>,
    /// Whether the load step has happened.
    pub loaded: bool,
}

/// What a levelling event changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LevellingEvent {
    /// The error left or re-entered the band with the valve closed.
    Band,
    /// The valve opened or closed.
    Valve,
    /// The load step.
    Load,
}

/// The levelling loop and the load step of a run: constants and the slots of the
/// air added and vented.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Levelling {
    /// The load step, if there is one.
    pub load: Option<LoadStep>,
    /// The valve, if levelling is on.
    pub valve: Option<LevellingValve>,
    /// The first of the two slots (air added, air vented), with the valve.
    pub slots: Option<usize>,
    /// The height filter's slot, with a filter.
    pub filter_slot: Option<usize>,
}

impl Levelling {
    /// The levelling and load step a parameter set names (`None`: neither, the
    /// thesis's model bit for bit); allocates the valve's slots in `layout` (after the
    /// core five and at most the accelerometer filter's three: they always fit).
    pub fn of(p: &Parameters, layout: &mut StateLayout) -> Option<Self> {
        let v = &p.vehicle;
        let load = v.has_load_step().then_some(LoadStep {
            mass_kg: v.load_step_kg,
            time_s: v.load_step_time_s,
        });
        let valve = LevellingValve::of(p);
        if load.is_none() && valve.is_none() {
            return None;
        }
        let fits = "the two-volume model's slots fit: checked at compile time";
        let slots = valve.map(|_| layout.allocate(&LEVELLING_SLOTS).expect(fits));
        let filter_slot = valve
            .filter(|v| v.height_filter_s > 0.0)
            .map(|_| layout.allocate(&[FILTER_SLOT]).expect(fits));
        Some(Self {
            load,
            valve,
            slots,
            filter_slot,
        })
    }

    /// The height error the valve sees (m): the filtered deflection, or with no filter
    /// the deflection `x_s − x_t` from the design one itself.
    #[inline]
    pub fn error_m(&self, y: &State) -> f64 {
        match self.filter_slot {
            Some(i) => y.slot(i),
            None => y.deflection_m(),
        }
    }

    /// Puts the filter at rest on the state's deflection (a run's start).
    pub fn init_filter(&self, y: &mut State) {
        if let Some(i) = self.filter_slot {
            y.set_slot(i, y.deflection_m());
        }
    }

    /// `(added, vented)` of a state (kg; 0 without the valve).
    #[inline]
    pub fn ledger_kg(&self, y: &State) -> (f64, f64) {
        self.slots
            .map_or((0.0, 0.0), |i| (y.slot(i), y.slot(i + 1)))
    }

    /// What the car of the moment differs by at `y`: the body's extra mass after the
    /// load step (kg) and the air added less vented (kg), for
    /// [`QuarterCar::adjusted`](crate::physics::QuarterCar::adjusted).
    #[inline]
    pub fn adjustments(&self, loaded: bool, y: &State) -> (f64, f64) {
        let mass = match (loaded, self.load) {
            (true, Some(l)) => l.mass_kg,
            _ => 0.0,
        };
        let (added, vented) = self.ledger_kg(y);
        (mass, added - vented)
    }

    /// The valve's flows `(supply, exhaust)` (kg/s, ≥ 0) into and out of a spring at
    /// `(p_s, ρ_s)` with the valve in `position`.
    #[inline]
    pub fn flows_kg_s(&self, position: ValvePosition, ps: f64, rho_s: f64) -> (f64, f64) {
        match (self.valve, position) {
            (Some(v), ValvePosition::Supply) => (v.supply_kg_s(ps, rho_s), 0.0),
            (Some(v), ValvePosition::Exhaust) => (0.0, v.exhaust_kg_s(ps, rho_s)),
            _ => (0.0, 0.0),
        }
    }

    /// Writes the valve's flows into the derivative at `y`: the spring's air gains
    /// `supply − exhaust`, the slots their rates, the filter its. Returns the net flow
    /// (kg/s).
    #[inline]
    pub fn add_flows(
        &self,
        position: ValvePosition,
        ps: f64,
        rho_s: f64,
        y: &State,
        out: &mut State,
    ) -> f64 {
        let Some(i) = self.slots else {
            return 0.0;
        };
        if let (Some(f), Some(v)) = (self.filter_slot, &self.valve) {
            out.set_slot(f, (y.deflection_m() - y.slot(f)) / v.height_filter_s);
        }
        let (sup, exh) = self.flows_kg_s(position, ps, rho_s);
        out.set_spring_air_kg(out.spring_air_kg() + (sup - exh));
        out.set_slot(i, sup);
        out.set_slot(i + 1, exh);
        sup - exh
    }

    /// The row a recorder shows at `y` in state `s`, the spring at `(p_s, ρ_s)`.
    pub fn reading(&self, s: &LevellingState, y: &State, ps: f64, rho_s: f64) -> LevellingReading {
        let (sup, exh) = self.flows_kg_s(s.valve, ps, rho_s);
        let (air_added_kg, air_vented_kg) = self.ledger_kg(y);
        LevellingReading {
            error_m: self.error_m(y),
            valve: s.valve,
            flow_kg_s: sup - exh,
            air_added_kg,
            air_vented_kg,
        }
    }

    /// The loop's state at the start of a run at `(t, y)`: closed, the timer running
    /// if the error already lies outside the band.
    pub fn start(&self, t: f64, y: &State) -> LevellingState {
        let mut s = LevellingState {
            loaded: self.load.is_some_and(|l| l.time_s <= t),
            ..LevellingState::default()
        };
        if let Some(v) = &self.valve {
            let e = self.error_m(y);
            if e.abs() > v.dead_band_m {
                s.outside_since = Some((t, e < 0.0));
                if v.delay_s == 0.0 {
                    s.valve = position_for(e < 0.0);
                    s.outside_since = None;
                }
            }
        }
        s
    }

    /// The loop's switching functions in state `s` at `(t, y)` and the side (`g > 0`)
    /// each is on while the state holds; returns how many (at most
    /// [`MAX_LEVELLING_FUNCTIONS`]). With the valve closed: the band's edges (inside),
    /// or the edge crossed and the delay's end `t − t_out − τ` (outside); open, the
    /// design height e = 0 it closes at; before the load step, `t − t_step`.
    pub fn functions(
        &self,
        s: &LevellingState,
        t: f64,
        y: &State,
        g: &mut [f64],
        side: &mut [Option<bool>],
    ) -> usize {
        let mut n = 0;
        let mut push = |v: f64, above: bool| {
            g[n] = v;
            side[n] = Some(above);
            n += 1;
        };
        if let Some(v) = &self.valve {
            let (e, b) = (self.error_m(y), v.dead_band_m);
            match (s.valve, s.outside_since) {
                (ValvePosition::Closed, None) => {
                    push(e - b, false);
                    push(e + b, true);
                }
                (ValvePosition::Closed, Some((since, low))) => {
                    if low {
                        push(e + b, false);
                    } else {
                        push(e - b, true);
                    }
                    push(t - (since + v.delay_s), false);
                }
                // Open, it closes at the design height (e = 0), not at the band's
                // edge: the fill's end leaves an oscillation (≈ ė/ω_n) larger than
                // the body's lag behind it, so a valve closed at the edge can leave
                // the body at rest just outside and fill again a delay later.
                (ValvePosition::Supply, _) => push(e, false),
                (ValvePosition::Exhaust, _) => push(e, true),
            }
        }
        if let Some(l) = self.load.filter(|_| !s.loaded) {
            push(t - l.time_s, false);
        }
        n
    }

    /// The switch at the crossing of function `index` of [`Self::functions`] at `t`.
    pub fn switch(&self, s: &mut LevellingState, t: f64, index: usize) -> LevellingEvent {
        let Some(v) = &self.valve else {
            s.loaded = true;
            return LevellingEvent::Load;
        };
        match (s.valve, s.outside_since, index) {
            (ValvePosition::Closed, None, 0 | 1) => {
                // Out through the upper (0) or lower (1) edge.
                let low = index == 1;
                if v.delay_s == 0.0 {
                    s.valve = position_for(low);
                    LevellingEvent::Valve
                } else {
                    s.outside_since = Some((t, low));
                    LevellingEvent::Band
                }
            }
            (ValvePosition::Closed, Some(_), 0) => {
                s.outside_since = None;
                LevellingEvent::Band
            }
            (ValvePosition::Closed, Some((_, low)), 1) => {
                s.valve = position_for(low);
                s.outside_since = None;
                LevellingEvent::Valve
            }
            (ValvePosition::Supply | ValvePosition::Exhaust, _, 0) => {
                s.valve = ValvePosition::Closed;
                LevellingEvent::Valve
            }
            _ => {
                s.loaded = true;
                LevellingEvent::Load
            }
        }
    }

    /// The fixed-step drivers' update at an accepted step's end `(t, y)` (a valve
    /// sampled at the step rate): the same rules as the events, decided on the state.
    pub fn sample(&self, s: &mut LevellingState, t: f64, y: &State) {
        s.loaded = self.load.is_some_and(|l| t >= l.time_s);
        let Some(v) = &self.valve else {
            return;
        };
        let (e, b) = (self.error_m(y), v.dead_band_m);
        match s.valve {
            ValvePosition::Supply if e >= 0.0 => s.valve = ValvePosition::Closed,
            ValvePosition::Exhaust if e <= 0.0 => s.valve = ValvePosition::Closed,
            ValvePosition::Supply | ValvePosition::Exhaust => {}
            ValvePosition::Closed => {
                if e.abs() <= b {
                    s.outside_since = None;
                    return;
                }
                let low = e < 0.0;
                let since = match s.outside_since {
                    Some((since, l)) if l == low => since,
                    _ => t,
                };
                if t - since >= v.delay_s {
                    s.valve = position_for(low);
                    s.outside_since = None;
                } else {
                    s.outside_since = Some((since, low));
                }
            }
        }
    }

    /// Whether the sprung mass has its step at `t` (the fixed-step drivers decide it
    /// per evaluation).
    #[inline]
    pub fn loaded_at(&self, t: f64) -> bool {
        self.load.is_some_and(|l| t >= l.time_s)
    }
}

/// The most switching functions [`Levelling::functions`] gives.
pub const MAX_LEVELLING_FUNCTIONS: usize = 3;

fn position_for(low: bool) -> ValvePosition {
    if low {
        ValvePosition::Supply
    } else {
        ValvePosition::Exhaust
    }
}

/// The air a run added and vented and how well its balance closes.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct AirLedger {
    /// Air the supply added (kg).
    pub air_added_kg: f64,
    /// Air the exhaust vented (kg).
    pub air_vented_kg: f64,
    /// `|m − m₀ − added + vented| / m₀`, with `m` the air of spring and accumulator
    /// recomputed from their pressures through the gas law.
    pub air_balance_relative: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_supply_chokes_and_never_flows_back() {
        let mut p = Parameters::thesis();
        p.levelling.enabled = true;
        let v = LevellingValve::of(&p).unwrap();
        // Choked below the critical ratio: the same flow at 2 and 3 bar downstream.
        let a = v.supply_kg_s(2.0e5, 2.4);
        assert!(a > 0.0 && (a - v.supply_kg_s(3.0e5, 3.6)).abs() < 1e-15);
        // Above the supply pressure a check valve holds: no flow.
        assert_eq!(v.supply_kg_s(1.2e6, 14.0), 0.0);
        assert!(v.exhaust_kg_s(3.0e5, 3.6) > 0.0);
        assert_eq!(v.exhaust_kg_s(0.9e5, 1.0), 0.0);
    }

    #[test]
    fn the_delay_runs_only_while_the_error_stays_outside() {
        let mut p = Parameters::thesis();
        p.levelling.enabled = true;
        p.levelling.delay_s = 2.0;
        p.levelling.height_filter_s = 0.0;
        let l = Levelling::of(&p, &mut StateLayout::core()).unwrap();
        let b = p.levelling.dead_band_m;
        let at = |e: f64| State::new(e, 0.0, 0.0, 0.0, 1.0);
        let mut s = l.start(0.0, &at(0.0));
        l.sample(&mut s, 1.0, &at(-2.0 * b));
        l.sample(&mut s, 2.0, &at(0.0)); // back inside: the timer resets
        l.sample(&mut s, 3.0, &at(-2.0 * b));
        l.sample(&mut s, 4.9, &at(-2.0 * b));
        assert_eq!(s.valve, ValvePosition::Closed);
        l.sample(&mut s, 5.0, &at(-2.0 * b));
        assert_eq!(s.valve, ValvePosition::Supply);
        // Back inside the band it stays open: it closes at the design height.
        l.sample(&mut s, 6.0, &at(-0.5 * b));
        assert_eq!(s.valve, ValvePosition::Supply);
        l.sample(&mut s, 7.0, &at(0.0));
        assert_eq!(s.valve, ValvePosition::Closed);
    }
}
