//! The fixed-step driver: a [`StagewiseCar`] under a fixed-step integrator (the
//! thesis's predictor–corrector or RK4), measured after every step by the
//! listing's `compt` and sampled at the thesis's output rule.

use super::checks::{check_divergence, check_finite, AirDrift, StrokeWatch};
use super::record::{Recorder, RunReport, Sample, StepOutcome};
use crate::control::{ControlInput, ControlLaw};
use crate::error::SimError;
use crate::excitation::Terrain;
use crate::integrators::Integrator;
use crate::measure::{Measurement, ThesisMeasurement};
use crate::model::StagewiseCar;
use crate::params::Parameters;
use crate::physics::{FlowModel, State, STATE_CAPACITY};

/// A fixed-step run in progress: system, integrator, time, state and measurement.
#[derive(Debug, Clone)]
pub struct FixedStepRun<C, T, F, I> {
    /// The system being integrated.
    pub system: StagewiseCar<C, T, F>,
    integrator: I,
    t: f64,
    y: State,
    dydt: State,
    end_time_s: f64,
    output_interval_s: f64,
    next_output_s: f64,
    measurement: ThesisMeasurement,
    steps: u64,
    air: AirDrift,
    stroke: StrokeWatch,
    trans_before_step: f64,
}

impl<C: ControlLaw, T: Terrain, F: FlowModel, I: Integrator<STATE_CAPACITY>>
    FixedStepRun<C, T, F, I>
{
    /// Starts a run of `params` (initial state, time span, measurement): evaluates
    /// the derivative at the start and takes the first measurement (listing `DODE`).
    pub fn start(
        params: &Parameters,
        mut system: StagewiseCar<C, T, F>,
        mut integrator: I,
    ) -> Result<Self, SimError> {
        let r = &params.run;
        let y = system.initial_state(params);
        system.start_law(r.start_time_s, &y);
        let mut dydt = State::default();
        integrator.start(&mut system, r.start_time_s, &y.0, &mut dydt.0)?;
        let mut measurement = ThesisMeasurement::new(r.settle_time_s, r.min_crossing_interval_s);
        measurement.observe(
            r.start_time_s,
            y.sprung_displacement_m(),
            y.tire_displacement_m(),
        );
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
            air: AirDrift::default(),
            stroke: StrokeWatch::default(),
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

    /// The thesis measurement so far.
    pub fn measurement(&self) -> Measurement {
        self.measurement.result()
    }

    /// Takes one step, then measures (listing `compt`: the measurement sees every
    /// step); says whether the run is over.
    pub fn step(&mut self) -> Result<StepOutcome, SimError> {
        self.integrator.step(
            &mut self.system,
            &mut self.t,
            &mut self.y.0,
            &mut self.dydt.0,
        )?;
        self.steps += 1;
        self.system
            .control
            .observe(&ControlInput::of_state(self.t, &self.y));
        check_finite(&self.system.layout, self.t, &self.y)?;
        check_divergence(self.t, &self.y)?;
        self.system.accept_step(self.t, &self.y)?;
        self.stroke.observe(&self.system.car, self.t, &self.y);
        self.trans_before_step = self.measurement.transmissibility_so_far();
        self.measurement.observe(
            self.t,
            self.y.sprung_displacement_m(),
            self.y.tire_displacement_m(),
        );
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
            let mut d = State::default();
            let ev = self.system.evaluate(self.t, &self.y, &mut d)?;
            (d, ev)
        };
        Ok(Sample {
            t_s: self.t,
            state: self.y,
            derivative,
            evaluation,
            transmissibility_so_far: self.trans_before_step,
            levelling: self.system.levelling_reading(&self.y).unwrap_or_default(),
        })
    }

    /// Runs to the end time; `recorder` gets a sample at each output time (thesis
    /// rule: when `t ≥ t_next`, then `t_next = t + interval`).
    pub fn run(mut self, recorder: &mut dyn Recorder) -> Result<RunReport, SimError> {
        loop {
            let outcome = self.step()?;
            if self.t >= self.next_output_s {
                recorder.record(&self.sample()?);
                self.next_output_s = self.t + self.output_interval_s;
                self.air
                    .observe_drift(self.system.air_mass_drift_rel(&self.y));
            }
            if outcome.is_final() {
                break;
            }
        }
        self.air
            .observe_drift(self.system.air_mass_drift_rel(&self.y));
        let periodic = self.system.terrain.driving_frequency_rad_s().is_some();
        Ok(RunReport {
            measurement: periodic.then(|| self.measurement.result()),
            air_mass_drift_rel: self.air.largest_rel,
            stroke_exceeded_at_s: self.stroke.exceeded_at_s,
            steps: self.steps,
            rhs_evaluations: self.system.evaluations,
            end_time_s: self.t,
            final_state: self.y,
            events: None,
            steady_state: None,
            period_state: None,
            air_ledger: self.system.air_ledger(&self.y),
        })
    }
}
