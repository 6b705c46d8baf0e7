//! Stepping and driving a quarter-car run.
//!
//! [`QuarterCarSystem`] binds the pure model to a control law, a terrain and a
//! flow law (and, in thesis mode, the lagged pressure); [`Simulation::step`]
//! advances it one step and says whether the run is over; [`Simulation::run`]
//! drives it to the end, feeding the thesis measurement and a [`Recorder`].

use crate::analysis::measurement::{Measurement, ThesisMeasurement};
use crate::control::ControlLaw;
use crate::control::{ControlInput, ThesisLaw};
use crate::error::SimError;
use crate::excitation::RoadInput;
use crate::excitation::SineTerrain;
use crate::excitation::Terrain;
use crate::integrators::{Integrator, OdeSystem};
use crate::integrators::{IntegratorKind, Rk4, ThesisIntegrator};
use crate::params::Parameters;
use crate::physics::orifice::AnyFlow;
use crate::physics::orifice::FlowModel;
use crate::physics::quarter_car::{
    AccumulatorMemo, Evaluation, ForcePressure, QuarterCar, State, AIR, XS, XT,
};

/// The quarter car as an ODE system: model + control law + terrain + flow law.
#[derive(Debug, Clone)]
pub struct QuarterCarSystem<C, T, F> {
    /// The model's constants.
    pub car: QuarterCar,
    /// The orifice control law.
    pub control: C,
    /// The road.
    pub terrain: T,
    /// The orifice flow law.
    pub flow: F,
    /// In thesis mode, the spring pressure left by the previous evaluation, which
    /// the next evaluation's force uses (MODEL.md "A lag in the listing"); `None`
    /// uses the current pressure.
    lagged_pressure_pa: Option<f64>,
    /// What the last evaluation found.
    pub last: Evaluation,
    /// Right-hand-side evaluations so far.
    pub evaluations: u64,
    /// The first time the spring left the volume law's stroke, if it did.
    pub stroke_exceeded_at_s: Option<f64>,
    /// The terrain at the last evaluated time: the predictor–corrector evaluates
    /// twice at each step's end, so the second `sin_cos` is saved.
    road_cache: (f64, RoadInput),
    /// The accumulator pressure of the last evaluation (see [`AccumulatorMemo`]).
    accumulator: AccumulatorMemo,
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> QuarterCarSystem<C, T, F> {
    /// A system; `pressure_lag` reproduces the thesis program's lagged force,
    /// starting, as it does, from the static pressure.
    pub fn new(car: QuarterCar, control: C, terrain: T, flow: F, pressure_lag: bool) -> Self {
        Self {
            lagged_pressure_pa: pressure_lag.then_some(car.static_pressure_pa),
            car,
            control,
            terrain,
            flow,
            last: Evaluation::default(),
            evaluations: 0,
            stroke_exceeded_at_s: None,
            road_cache: (f64::NAN, RoadInput::default()),
            accumulator: AccumulatorMemo::new(),
        }
    }

    /// One evaluation that changes nothing (not the lag, not the counters): for
    /// recording the state between steps.
    pub fn evaluate(&self, t: f64, y: &State, dydt: &mut State) -> Result<Evaluation, SimError> {
        self.evaluate_on(t, self.terrain.road(t), y, dydt)
    }

    #[inline]
    fn evaluate_on(
        &self,
        t: f64,
        road: RoadInput,
        y: &State,
        dydt: &mut State,
    ) -> Result<Evaluation, SimError> {
        let d = self
            .control
            .orifice_diameter_m(&ControlInput::of_state(t, y));
        let force = match self.lagged_pressure_pa {
            Some(p) => ForcePressure::Given(p),
            None => ForcePressure::Current,
        };
        self.car
            .derivatives_memo(&self.flow, y, road, d, force, dydt, &self.accumulator)
            .map_err(|e| e.at(t))
    }
}

impl<C: ControlLaw, T: Terrain, F: FlowModel> OdeSystem<5> for QuarterCarSystem<C, T, F> {
    #[inline]
    fn rhs(&mut self, t: f64, y: &State, dydt: &mut State) -> Result<(), SimError> {
        if self.road_cache.0 != t {
            self.road_cache = (t, self.terrain.road(t));
        }
        let ev = self.evaluate_on(t, self.road_cache.1, y, dydt)?;
        self.evaluations += 1;
        if self.lagged_pressure_pa.is_some() {
            self.lagged_pressure_pa = Some(ev.spring_pressure_pa);
        }
        if self.stroke_exceeded_at_s.is_none() && self.car.spring.outside_stroke(ev.height_m) {
            self.stroke_exceeded_at_s = Some(t);
        }
        self.last = ev;
        Ok(())
    }
}

/// A displacement beyond this is no motion of a quarter car but an unstable
/// integration (the stroke is a few tenths of a metre).
pub const DIVERGENCE_LIMIT_M: f64 = 1e3;

/// One recorded instant of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t_s: f64,
    /// State `[x_s, v_s, x_t, v_t, m]`.
    pub state: State,
    /// Its derivative (in thesis mode, the last evaluation's, as the listing prints it).
    pub derivative: State,
    /// Pressures, flow, height, orifice and terrain of that evaluation.
    pub evaluation: Evaluation,
    /// The measurement's max/min transmissibility so far (before this step's update, as
    /// the listing prints it).
    pub transmissibility_so_far: f64,
}

/// Receives the samples of a run at its output times.
pub trait Recorder {
    /// Takes one sample.
    fn record(&mut self, sample: &Sample);
}

/// Records nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoRecording;

impl Recorder for NoRecording {
    fn record(&mut self, _sample: &Sample) {}
}

impl Recorder for Vec<Sample> {
    fn record(&mut self, sample: &Sample) {
        self.push(*sample);
    }
}

/// Why [`Simulation::step`] returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepOutcome {
    /// One step was taken; the run goes on.
    Stepped,
    /// The step reached the end time: the run is over.
    ReachedEnd,
}

/// What a finished run reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunReport {
    /// The thesis measurement.
    pub measurement: Measurement,
    /// Relative change of the total air mass, recomputed from the two pressures
    /// through the gas law, largest over the output times and the end.
    pub air_mass_drift_rel: f64,
    /// The first time the spring left the volume law's stroke, if it did.
    pub stroke_exceeded_at_s: Option<f64>,
    /// Steps taken.
    pub steps: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Time at the end (s).
    pub end_time_s: f64,
    /// State at the end.
    pub final_state: State,
    /// Located events, by kind (adaptive integrator only).
    pub events: Option<crate::hybrid::EventCounts>,
    /// The steady-state detector's report (adaptive integrator, periodic input).
    pub steady_state: Option<crate::analysis::steady_state::SteadyState>,
}

/// A run in progress: system, integrator, time, state and measurement.
#[derive(Debug, Clone)]
pub struct Simulation<C, T, F, I> {
    /// The system being integrated.
    pub system: QuarterCarSystem<C, T, F>,
    integrator: I,
    t: f64,
    y: State,
    dydt: State,
    end_time_s: f64,
    output_interval_s: f64,
    next_output_s: f64,
    measurement: ThesisMeasurement,
    steps: u64,
    air_drift: f64,
    trans_before_step: f64,
}

impl<C: ControlLaw, T: Terrain, F: FlowModel, I: Integrator<5>> Simulation<C, T, F, I> {
    /// Starts a run of `params` (initial state, time span, measurement): evaluates
    /// the derivative at the start and takes the first measurement (listing `DODE`).
    pub fn start(
        params: &Parameters,
        mut system: QuarterCarSystem<C, T, F>,
        mut integrator: I,
    ) -> Result<Self, SimError> {
        let r = &params.run;
        let y = system.car.initial_state(params);
        let mut dydt = [0.0; 5];
        integrator.start(&mut system, r.start_time_s, &y, &mut dydt)?;
        let mut measurement = ThesisMeasurement::new(r.settle_time_s, r.min_crossing_interval_s);
        measurement.observe(r.start_time_s, y[XS], y[XT]);
        Ok(Self {
            system,
            integrator,
            t: r.start_time_s,
            y,
            dydt,
            end_time_s: r.start_time_s + r.duration_s,
            output_interval_s: r.output_interval_s,
            next_output_s: r.start_time_s + r.output_interval_s,
            measurement,
            steps: 0,
            air_drift: 0.0,
            trans_before_step: 0.0,
        })
    }

    /// Time (s).
    pub fn time_s(&self) -> f64 {
        self.t
    }

    /// State.
    pub fn state(&self) -> &State {
        &self.y
    }

    /// The measurement so far.
    pub fn measurement(&self) -> Measurement {
        self.measurement.result()
    }

    /// Takes one step, then measures (listing `compt`: the measurement sees every
    /// step); says whether the run is over.
    pub fn step(&mut self) -> Result<StepOutcome, SimError> {
        self.integrator
            .step(&mut self.system, &mut self.t, &mut self.y, &mut self.dydt)?;
        self.steps += 1;
        for (i, v) in self.y.iter().enumerate() {
            if !v.is_finite() {
                const NAMES: [&str; 5] = [
                    "sprung displacement (m)",
                    "sprung velocity (m/s)",
                    "tire displacement (m)",
                    "tire velocity (m/s)",
                    "spring air mass (kg)",
                ];
                return Err(SimError::NonFinite {
                    time_s: self.t,
                    quantity: NAMES[i],
                    value: *v,
                });
            }
        }
        for (i, quantity) in [
            (XS, "sprung displacement (m)"),
            (XT, "tire displacement (m)"),
        ] {
            if self.y[i].abs() > DIVERGENCE_LIMIT_M {
                return Err(SimError::Diverged {
                    time_s: self.t,
                    quantity,
                    value: self.y[i],
                    limit: DIVERGENCE_LIMIT_M,
                });
            }
        }
        self.trans_before_step = self.measurement.transmissibility_so_far();
        self.measurement.observe(self.t, self.y[XS], self.y[XT]);
        Ok(if self.t >= self.end_time_s {
            StepOutcome::ReachedEnd
        } else {
            StepOutcome::Stepped
        })
    }

    /// The current instant as a [`Sample`]; its transmissibility is the one before the
    /// last step's update, as the listing's output row shows it.
    pub fn sample(&self) -> Result<Sample, SimError> {
        let (derivative, evaluation) = if self.integrator.last_evaluation_at_end() {
            (self.dydt, self.system.last)
        } else {
            let mut d = [0.0; 5];
            let ev = self.system.evaluate(self.t, &self.y, &mut d)?;
            (d, ev)
        };
        Ok(Sample {
            t_s: self.t,
            state: self.y,
            derivative,
            evaluation,
            transmissibility_so_far: self.trans_before_step,
        })
    }

    fn track_air(&mut self) {
        let total = self.system.car.total_air_kg;
        let drift = (self.system.car.air_mass_from_pressures(&self.y) - total) / total;
        if drift.abs() > self.air_drift.abs() {
            self.air_drift = drift;
        }
    }

    /// Runs to the end time; `recorder` gets a sample at each output time (thesis
    /// rule: when `t ≥ t_next`, then `t_next = t + interval`).
    pub fn run(mut self, recorder: &mut dyn Recorder) -> Result<RunReport, SimError> {
        loop {
            let outcome = self.step()?;
            if self.t >= self.next_output_s {
                recorder.record(&self.sample()?);
                self.next_output_s = self.t + self.output_interval_s;
                self.track_air();
            }
            if outcome == StepOutcome::ReachedEnd {
                break;
            }
        }
        self.track_air();
        Ok(RunReport {
            measurement: self.measurement.result(),
            air_mass_drift_rel: self.air_drift,
            stroke_exceeded_at_s: self.system.stroke_exceeded_at_s,
            steps: self.steps,
            rhs_evaluations: self.system.evaluations,
            end_time_s: self.t,
            final_state: self.y,
            events: None,
            steady_state: None,
        })
    }

    /// The spring's air mass now (kg).
    pub fn spring_air_kg(&self) -> f64 {
        self.y[AIR]
    }
}

/// Runs one simulation of a parameter set on its sine terrain with its control
/// law, flow law and integrator; `recorder` gets the output rows.
pub fn simulate(params: &Parameters, recorder: &mut dyn Recorder) -> crate::Result<RunReport> {
    params.validate()?;
    let system = system_for(params);
    let h = params.run.step_s;
    let report = match params.solver.integrator {
        IntegratorKind::Thesis => {
            Simulation::start(params, system, ThesisIntegrator::new(h))?.run(recorder)?
        }
        IntegratorKind::Rk4 => Simulation::start(params, system, Rk4::new(h))?.run(recorder)?,
        IntegratorKind::Adaptive => {
            let s = system;
            let hybrid = crate::hybrid::HybridQuarterCar::new(s.car, s.control, s.terrain, s.flow);
            crate::hybrid::AdaptiveRun::start(
                params,
                hybrid,
                crate::hybrid::AdaptiveSettings::of(params),
            )?
            .run(recorder)?
        }
    };
    Ok(report)
}

/// The system a parameter set describes: its sine terrain, its thesis law, its flow law.
pub fn system_for(params: &Parameters) -> QuarterCarSystem<ThesisLaw, SineTerrain, AnyFlow> {
    let terrain = SineTerrain {
        amplitude_m: params.terrain.amplitude_m,
        omega_rad_s: params.terrain.omega_rad_s,
    };
    let law = ThesisLaw::new(
        params.control.law,
        params.orifice.open_diameter_m,
        params.control.cutoff_rad_s,
        terrain.driving_frequency_rad_s(),
    );
    QuarterCarSystem::new(
        QuarterCar::new(params),
        law,
        terrain,
        AnyFlow::new(params),
        params.solver.uses_pressure_lag(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::quarter_car::AIR;

    #[test]
    fn an_empty_spring_is_an_error_that_names_time_and_quantity() {
        let p = Parameters::thesis();
        let mut sys = system_for(&p);
        let mut y = sys.car.initial_state(&p);
        let mut f = [0.0; 5];
        y[AIR] = 0.0;
        match sys.rhs(1.25, &y, &mut f) {
            Err(SimError::NonPositive {
                time_s,
                quantity,
                value,
            }) => {
                assert_eq!((time_s, value), (1.25, 0.0));
                assert!(quantity.contains("spring air"), "{quantity}");
            }
            other => panic!("expected NonPositive, got {other:?}"),
        }
        y[AIR] = sys.car.total_air_kg * 1.5;
        let e = sys.rhs(2.0, &y, &mut f).unwrap_err();
        assert!(
            e.to_string().contains("accumulator air") && e.to_string().contains("t = 2 s"),
            "{e}"
        );
        y[AIR] = f64::NAN;
        assert!(
            matches!(sys.rhs(3.0, &y, &mut f), Err(SimError::NonFinite { time_s, .. }) if time_s == 3.0)
        );
    }

    #[test]
    fn an_unstable_step_is_stopped_as_divergence() {
        // Validation refuses this step; driven directly, the run must still stop with
        // the time and the quantity instead of reporting numbers of 1e186 m.
        let mut p = Parameters::thesis();
        p.run.step_s = 0.02;
        assert!(p.validate().is_err());
        let sim =
            Simulation::start(&p, system_for(&p), ThesisIntegrator::new(p.run.step_s)).unwrap();
        match sim.run(&mut NoRecording) {
            Err(SimError::Diverged {
                time_s, quantity, ..
            }) => {
                assert!(time_s > 0.0 && time_s < 12.0 && quantity.contains("displacement"));
            }
            other => panic!("expected divergence, got {other:?}"),
        }
    }

    #[test]
    fn the_thesis_lag_uses_the_previous_pressure() {
        // Two evaluations at a compressed state: the first still pushes with the static
        // pressure (MODEL.md "A lag in the listing"), the second with the compressed one.
        let p = Parameters::thesis();
        let mut sys = system_for(&p);
        let mut y = sys.car.initial_state(&p);
        y[XS] = -0.01;
        let (mut f1, mut f2) = ([0.0; 5], [0.0; 5]);
        sys.rhs(0.0, &y, &mut f1).unwrap();
        sys.rhs(0.0, &y, &mut f2).unwrap();
        assert!(
            f1[1].abs() < 1e-9,
            "first evaluation: static force, a_s = {}",
            f1[1]
        );
        assert!(
            f2[1] > 1.0,
            "second evaluation: compressed spring pushes up, a_s = {}",
            f2[1]
        );
    }
}
