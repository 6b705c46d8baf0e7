//! The vehicle's adaptive driver: Dormand–Prince 5(4) over a [`VehicleCar`] with
//! every corner's switch located as an event (as [`crate::run::AdaptiveRun`]
//! locates the quarter car's), the road's breakpoints met (the rear's too, later by
//! L/v), each corner's air balance checked, the step budget kept, and the output
//! rows handed to a [`VehicleRecorder`]. It runs to the end of `run.duration_s`:
//! the quarter car's steady-state stop is not made (a vehicle's corners settle at
//! different times).

mod report;

pub use report::{
    BodyReport, CornerReport, CornerRow, NoVehicleRecording, VehicleRecorder, VehicleReport,
    VehicleRow,
};

use report::{BodyWatch, CornerWatch};

use super::adaptive::{
    check_step_budget, far_side_of_sign_change, name_the_cause, AIR_CHECK_INTERVAL_S,
    EVENT_TOLERANCE_S,
};
use crate::control::{AnyLaw, ControlLaw};
use crate::error::SimError;
use crate::excitation::{AnyTerrain, IdenticalTracks, Terrain, TwoTrackTerrain};
use crate::integrators::events::locate_sign_change;
use crate::integrators::{Dopri5, StepControl};
use crate::limits::{MAX_ADAPTIVE_STEPS, MAX_EVENTS as MAX_EVENT_COUNT};
use crate::model::vehicle::{
    CornerReading, VehicleCar, VehicleEvent, VehicleVector, HEAVE, HEAVE_RATE, MAX_CORNERS, PITCH,
    PITCH_RATE, ROLL, ROLL_RATE, VEHICLE_CAPACITY, VEHICLE_MAX_EVENTS,
};
use crate::params::{Parameters, TerrainKind, VehicleLayout};
use crate::physics::time_scales::{fastest_rate, Rate};
use crate::physics::{AnyFlow, FlowModel};

/// A displacement and its velocity on the dense output, as functions of time.
type Motion<'a> = (&'a dyn Fn(f64) -> f64, &'a dyn Fn(f64) -> f64);

/// The settings of a vehicle run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleSettings {
    /// Tolerances and step bounds.
    pub control: StepControl,
    /// Accepted steps at most.
    pub max_steps: u64,
    /// The sine road's amplitude (m), for each corner's body-over-road ratio.
    pub road_amplitude_m: Option<f64>,
}

impl VehicleSettings {
    /// The settings a parameter set (the vehicle's run and solver tables) names.
    pub fn of(p: &Parameters) -> Self {
        Self {
            control: StepControl {
                rtol: p.solver.rtol,
                atol: p.solver.atol,
                ..StepControl::default()
            },
            max_steps: MAX_ADAPTIVE_STEPS,
            road_amplitude_m: (p.terrain.kind == TerrainKind::Sine)
                .then_some(p.terrain.amplitude_m),
        }
    }
}

/// A vehicle run in progress.
#[derive(Debug, Clone)]
pub struct VehicleRun<C, T, F> {
    /// The vehicle.
    pub car: VehicleCar<C, T, F>,
    /// The integrator.
    pub integrator: Dopri5<VEHICLE_CAPACITY>,
    t: f64,
    y: VehicleVector,
    start_s: f64,
    end_s: f64,
    output_interval_s: f64,
    next_output: u64,
    next_air_check_s: f64,
    min_crossing_interval_s: f64,
    sides: [bool; VEHICLE_MAX_EVENTS],
    /// The switching functions at the current point, from the last step's end.
    g_cache: Option<(
        usize,
        [f64; VEHICLE_MAX_EVENTS],
        [VehicleEvent; VEHICLE_MAX_EVENTS],
    )>,
    watches: [CornerWatch; MAX_CORNERS],
    body: BodyWatch,
    events: u64,
    stalled: u32,
    fastest: Rate,
    max_steps: u64,
    road_amplitude_m: Option<f64>,
    /// Whether the road has a driving frequency: only then are the corners' extremes
    /// and crossings measured (as the quarter car's driver measures them).
    periodic: bool,
}

impl<C: ControlLaw, T: TwoTrackTerrain, F: FlowModel> VehicleRun<C, T, F> {
    /// Starts a run of `car` from its static state; `p` is the vehicle's run table
    /// (start, duration, output interval, settle time) and the fastest rate's source.
    pub fn start(
        p: &Parameters,
        mut car: VehicleCar<C, T, F>,
        settings: VehicleSettings,
    ) -> Result<Self, SimError> {
        let r = &p.run;
        let y = car.initial_state();
        car.choose_initial_mode(r.start_time_s, &y);
        let settle_from = r.start_time_s + r.settle_time_s;
        let mut run = Self {
            car,
            integrator: Dopri5::new(settings.control),
            t: r.start_time_s,
            y,
            start_s: r.start_time_s,
            end_s: r.start_time_s + r.duration_s,
            output_interval_s: r.output_interval_s,
            next_output: 1,
            next_air_check_s: f64::NEG_INFINITY,
            min_crossing_interval_s: r.min_crossing_interval_s,
            sides: [false; VEHICLE_MAX_EVENTS],
            g_cache: None,
            watches: [CornerWatch::new(settle_from); MAX_CORNERS],
            body: BodyWatch::new(settle_from),
            events: 0,
            stalled: 0,
            fastest: fastest_rate(p),
            max_steps: settings.max_steps,
            road_amplitude_m: settings.road_amplitude_m,
            periodic: false,
        };
        run.periodic = run
            .car
            .terrain
            .driving_frequency_rad_s()
            .is_some_and(|w| w > 0.0);
        run.refresh_sides();
        Ok(run)
    }

    /// Time (s).
    pub fn time_s(&self) -> f64 {
        self.t
    }

    /// State.
    pub fn state(&self) -> &VehicleVector {
        &self.y
    }

    fn refresh_sides(&mut self) {
        let mut g = [0.0; VEHICLE_MAX_EVENTS];
        let mut ev = [VehicleEvent::Law(crate::params::CornerPosition::Single); VEHICLE_MAX_EVENTS];
        let n = self.car.switching(self.t, &self.y, &mut g, &mut ev);
        for (side, g) in self.sides.iter_mut().zip(&g[..n]) {
            *side = *g > 0.0;
        }
    }

    /// Switching function `i` on the dense output at `t`.
    fn g_at(&self, t: f64, i: usize) -> f64 {
        let mut y = [0.0; VEHICLE_CAPACITY];
        self.integrator.interpolate(t, &mut y);
        let mut g = [0.0; VEHICLE_MAX_EVENTS];
        let mut ev = [VehicleEvent::Law(crate::params::CornerPosition::Single); VEHICLE_MAX_EVENTS];
        self.car.switching(t, &y, &mut g, &mut ev);
        g[i]
    }

    /// The next time after `t` at which any corner's road is not smooth (the rear's
    /// breakpoints are the front's, later by its delay).
    fn next_breakpoint_s(&self, t: f64) -> Option<f64> {
        let mut next: Option<f64> = None;
        for c in &self.car.corners {
            if let Some(b) = self.car.terrain.next_breakpoint_s(t - c.delay_s) {
                let b = b + c.delay_s;
                next = Some(next.map_or(b, |n| n.min(b)));
            }
        }
        next
    }

    /// Takes one step (cut back to the first event in it), measures it; returns
    /// whether the run has reached its end.
    pub fn step(&mut self, recorder: &mut dyn VehicleRecorder) -> Result<bool, SimError> {
        let t0 = self.t;
        let y0 = self.y;
        let mut y1 = [0.0; VEHICLE_CAPACITY];
        let stop_s = match self.next_breakpoint_s(t0) {
            Some(tb) if tb < self.end_s => tb,
            _ => self.end_s,
        };
        self.car.breakpoint_s = if stop_s < self.end_s {
            stop_s
        } else {
            f64::INFINITY
        };
        let h = self
            .integrator
            .step_from(&mut self.car, t0, &y0, stop_s - t0, &mut y1)
            .map_err(|e| name_the_cause(e, &self.fastest))?;
        let t1 = if stop_s - (t0 + h) < 1e-12 {
            stop_s
        } else {
            t0 + h
        };
        let (n, g_start, events) = match self.g_cache {
            Some(c) => c,
            None => {
                let mut g = [0.0; VEHICLE_MAX_EVENTS];
                let mut ev =
                    [VehicleEvent::Law(crate::params::CornerPosition::Single); VEHICLE_MAX_EVENTS];
                let n = self.car.switching(t0, &y0, &mut g, &mut ev);
                (n, g, ev)
            }
        };
        // Sign changes at the step's middle or its end, as the quarter car's driver
        // looks for them; the earliest root wins.
        let mut g_end = [0.0; VEHICLE_MAX_EVENTS];
        let mut scratch = events;
        let mut best: Option<(f64, usize)> = None;
        for j in 1..=2 {
            let (tc, yc) = if j == 2 {
                (t1, y1)
            } else {
                let tc = 0.5 * (t0 + t1);
                let mut yc = [0.0; VEHICLE_CAPACITY];
                self.integrator.interpolate(tc, &mut yc);
                (tc, yc)
            };
            let mut gc = [0.0; VEHICLE_MAX_EVENTS];
            self.car.switching(tc, &yc, &mut gc, &mut scratch);
            g_end = gc;
            for i in 0..n {
                let side = self.sides[i];
                if (gc[i] > 0.0) == side {
                    continue;
                }
                let after_s =
                    far_side_of_sign_change(|t| self.g_at(t, i), t0, g_start[i], side, tc, gc[i]);
                match best {
                    Some((tb, _)) if tb <= after_s => {}
                    _ => best = Some((after_s, i)),
                }
            }
            if best.is_some() {
                break;
            }
        }
        let (t_end, event) = match best {
            Some((te, i)) => {
                self.integrator.interpolate(te, &mut y1);
                (te, Some(i))
            }
            None => (t1, None),
        };
        self.measure(t0, t_end, &y1, recorder)?;
        self.t = t_end;
        self.y = y1;
        self.car.accept_step(t_end, &y1);
        for k in 0..self.car.corners.len() {
            let w = &mut self.watches[k];
            if w.stroke_exceeded_at_s.is_none() && self.car.outside_stroke(&y1, k) {
                w.stroke_exceeded_at_s = Some(t_end);
            }
        }
        if let Some((quantity, value)) = self.car.first_non_finite(&self.y) {
            return Err(SimError::NonFinite {
                time_s: self.t,
                quantity,
                value,
            });
        }
        if let Some(located) = event {
            // Every function on its far side at the event switches there, not only the
            // located one: identical corners on identical tracks cross together.
            let mut g = [0.0; VEHICLE_MAX_EVENTS];
            self.car.switching(self.t, &self.y, &mut g, &mut scratch);
            let mut decided = [None; MAX_CORNERS];
            for i in 0..n {
                if i != located && (g[i] > 0.0) == self.sides[i] {
                    continue;
                }
                let e = events[i];
                if let VehicleEvent::Law(c) = e {
                    // A law re-decides its orifice once, whichever of its functions crossed.
                    if decided.contains(&Some(c)) {
                        continue;
                    }
                    if let Some(slot) = decided.iter_mut().find(|d| d.is_none()) {
                        *slot = Some(c);
                    }
                }
                self.car.switch_at_event(self.t, &mut self.y, e);
                self.tally(e);
            }
            self.integrator.restart();
            self.g_cache = None;
            self.refresh_sides();
            self.stalled = if t_end - t0 <= 10.0 * EVENT_TOLERANCE_S {
                self.stalled + 1
            } else {
                0
            };
            if self.stalled > 100 {
                // Events with no time between them: a Zeno point the modes do not resolve.
                return Err(SimError::StepSizeTooSmall {
                    time_s: self.t,
                    step_s: t_end - t0,
                });
            }
        } else {
            self.g_cache = Some((n, g_end, scratch));
            self.stalled = 0;
            if t_end == stop_s && stop_s < self.end_s {
                // A breakpoint of a road: the derivative jumps there.
                self.car.breakpoint_s = f64::INFINITY;
                self.integrator.restart();
                self.g_cache = None;
                self.refresh_sides();
            }
        }
        self.check_budget()?;
        Ok(self.t >= self.end_s)
    }

    fn tally(&mut self, e: VehicleEvent) {
        self.events += 1;
        if let Some(k) = self
            .car
            .corners
            .iter()
            .position(|c| c.position == e.corner())
        {
            match e {
                VehicleEvent::Law(_) => self.watches[k].law_switches += 1,
                VehicleEvent::Corner(..) => self.watches[k].stop_events += 1,
            }
        }
    }

    /// Stops a run that would take more steps than its cap or has located more events
    /// than [`crate::limits::MAX_EVENTS`] (looked at every 256 steps).
    fn check_budget(&self) -> Result<(), SimError> {
        let steps = self.integrator.stats.accepted_steps;
        if steps % 256 != 0 || steps == 0 {
            return Ok(());
        }
        if self.events > MAX_EVENT_COUNT {
            return Err(SimError::TooManyEvents {
                time_s: self.t,
                events: self.events,
                limit: MAX_EVENT_COUNT,
            });
        }
        check_step_budget(
            steps,
            self.t,
            self.end_s,
            self.integrator.proposed_step_s(),
            self.max_steps,
            &self.fastest,
        )
    }

    /// Feeds `[t0, t1]` of the last step's dense output to each corner's measurement
    /// (extremes at the roots of its body point's and wheel's velocities, upward
    /// zero crossings, as the quarter car's driver takes them) and writes the output
    /// rows in it.
    fn measure(
        &mut self,
        t0: f64,
        t1: f64,
        y1: &VehicleVector,
        recorder: &mut dyn VehicleRecorder,
    ) -> Result<(), SimError> {
        const SUB: usize = 4;
        let dense = &self.integrator;
        let at = |t: f64, i: usize| dense.interpolate_component(t, i);
        let dt = (t1 - t0) / SUB as f64;
        let corners = if self.periodic {
            self.car.corners.as_slice()
        } else {
            &[]
        };
        for (k, c) in corners.iter().enumerate() {
            let (x, y) = (c.x_m, c.y_m);
            let body = |t: f64| at(t, HEAVE) - x * at(t, PITCH) + y * at(t, ROLL);
            let body_v = |t: f64| at(t, HEAVE_RATE) - x * at(t, PITCH_RATE) + y * at(t, ROLL_RATE);
            let wheel = |t: f64| at(t, c.wheel_slot);
            let wheel_v = |t: f64| at(t, c.wheel_slot + 1);
            let w = &mut self.watches[k];
            for s in 0..SUB {
                let a = t0 + s as f64 * dt;
                let b = if s + 1 == SUB { t1 } else { a + dt };
                let from = w.settled.from_s;
                if a < from && from <= b {
                    w.settled.observe(from, body(from), wheel(from));
                }
                let motions: [Motion; 2] = [(&body, &body_v), (&wheel, &wheel_v)];
                for (mass, (xf, vf)) in motions.into_iter().enumerate() {
                    let (va, vb) = (vf(a), vf(b));
                    if (va > 0.0) != (vb > 0.0) {
                        let br = locate_sign_change(vf, a, va, b, vb, 1e-10);
                        let tx = br.after_s;
                        w.settled.observe(tx, body(tx), wheel(tx));
                    }
                    let (xa, xb) = (xf(a), xf(b));
                    if xa < 0.0 && xb >= 0.0 {
                        let br = locate_sign_change(xf, a, xa, b, xb, 1e-10);
                        w.crossings[mass].at(br.after_s, self.min_crossing_interval_s);
                    }
                }
                w.settled.observe(b, body(b), wheel(b));
            }
        }
        // Travel and tire load at the step's end.
        let mut out = [0.0; VEHICLE_CAPACITY];
        let mut readings = [CornerReading::default(); MAX_CORNERS];
        for (k, c) in self.car.corners.iter().enumerate() {
            let road = self.car.road_at(t1, k);
            let travel = c.height_m(y1) - c.corner.air.spring.design_height_m;
            self.watches[k].observe(travel, c.tire_force_n(y1, road, self.car.gravity_m_s2));
        }
        loop {
            let to = self.start_s + self.next_output as f64 * self.output_interval_s;
            if to > t1 + 1e-12 {
                break;
            }
            let mut y = [0.0; VEHICLE_CAPACITY];
            self.integrator.interpolate(to.min(t1), &mut y);
            self.car.evaluate(to, &y, &mut out, &mut readings)?;
            let mut row = VehicleRow {
                t_s: to,
                heave_m: y[HEAVE],
                pitch_rad: y[PITCH],
                roll_rad: y[ROLL],
                heave_acceleration_m_s2: out[HEAVE_RATE],
                pitch_acceleration_rad_s2: out[PITCH_RATE],
                roll_acceleration_rad_s2: out[ROLL_RATE],
                corner_count: self.car.corners.len(),
                ..VehicleRow::default()
            };
            for (k, c) in self.car.corners.iter().enumerate() {
                let r = &readings[k];
                row.corners[k] = CornerRow {
                    position: c.position,
                    body_displacement_m: c.body_displacement_m(&y),
                    wheel_displacement_m: y[c.wheel_slot],
                    travel_m: r.height_m - c.corner.air.spring.design_height_m,
                    tire_force_n: r.tire_force_n,
                    spring_pressure_pa: r.air.spring_pressure_pa,
                    accumulator_pressure_pa: r.air.accumulator_pressure_pa,
                    mass_flow_kg_s: r.air.mass_flow_kg_s,
                    opening_m: r.diameter_m,
                };
                self.watches[k].observe(row.corners[k].travel_m, r.tire_force_n);
            }
            if to >= self.next_air_check_s {
                self.check_air(&y);
                self.next_air_check_s = to + AIR_CHECK_INTERVAL_S - 1e-12;
            }
            self.body.observe(&row);
            recorder.record(&row);
            self.next_output += 1;
        }
        Ok(())
    }

    fn check_air(&mut self, y: &VehicleVector) {
        let mut drift = [0.0; MAX_CORNERS];
        self.car.air_mass_drift_rel(y, &mut drift);
        for (k, d) in drift.iter().enumerate().take(self.car.corners.len()) {
            self.watches[k].observe_drift(*d);
        }
    }

    /// Runs to the end.
    pub fn run(mut self, recorder: &mut dyn VehicleRecorder) -> Result<VehicleReport, SimError> {
        let y = self.y;
        self.check_air(&y);
        while !self.step(recorder)? {}
        let y = self.y;
        self.check_air(&y);
        let periodic = self.periodic;
        Ok(VehicleReport {
            kind: self.car.kind,
            corners: self
                .car
                .corners
                .iter()
                .enumerate()
                .map(|(k, c)| self.watches[k].report(c.position, periodic, self.road_amplitude_m))
                .collect(),
            body: self.body.report(),
            steps: self.integrator.stats.accepted_steps,
            rhs_evaluations: self.car.evaluations,
            end_time_s: self.t,
            final_state: self.y[..self.car.dimension()].to_vec(),
        })
    }
}

/// Runs the vehicle `layout` describes on its road (the vehicle's terrain, run and
/// solver tables are its corners': the first's) with each corner's own law and flow
/// model; `recorder` gets the output rows. The road is a single-track one on both
/// tracks ([`IdenticalTracks`]). Refuses what the vehicle cannot run
/// ([`crate::model::vehicle::check_layout`]).
pub fn simulate_vehicle(
    layout: &VehicleLayout,
    recorder: &mut dyn VehicleRecorder,
) -> crate::Result<VehicleReport> {
    crate::model::vehicle::check_layout(layout)?;
    // `check_layout` holds the kind's corners, never none.
    let p = &layout.corners[0].1;
    let terrain = AnyTerrain::of(p)?;
    let driving = terrain.driving_frequency_rad_s();
    simulate_vehicle_with(
        layout,
        IdenticalTracks(terrain),
        |q| AnyLaw::of(q, driving),
        AnyFlow::new,
        recorder,
    )
}

/// [`simulate_vehicle`] on the road `terrain`, each corner's law and restriction
/// made from its parameters by `law_of` and `flow_of`.
pub fn simulate_vehicle_with<C: ControlLaw, T: TwoTrackTerrain, F: FlowModel>(
    layout: &VehicleLayout,
    terrain: T,
    law_of: impl FnMut(&Parameters) -> C,
    flow_of: impl FnMut(&Parameters) -> F,
    recorder: &mut dyn VehicleRecorder,
) -> crate::Result<VehicleReport> {
    let car = VehicleCar::new(layout, terrain, law_of, flow_of)?;
    let p = &layout.corners[0].1;
    let run = VehicleRun::start(p, car, VehicleSettings::of(p))?;
    Ok(run.run(recorder)?)
}
