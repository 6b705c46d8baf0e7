//! Runs: a model under an integrator, driven from start to end.
//!
//! - [`record`]: what a run hands out (samples, step outcomes, its report);
//! - [`checks`]: what both drivers check after every step;
//! - [`fixed_step`]: the thesis's predictor–corrector or RK4 over the
//!   [`StagewiseCar`], measured by the listing's `compt`;
//! - [`adaptive`]: Dormand–Prince over the [`HybridCar`] with located events;
//! - [`vehicle`]: Dormand–Prince over the half and full cars' [`crate::model::vehicle::VehicleCar`].
//!
//! [`simulate_with`] runs any control law, terrain and flow law under the
//! integrator a parameter set names; [`simulate`] is it with the law, terrain and
//! flow the parameter set names itself.

pub mod adaptive;
pub mod checks;
pub mod fixed_step;
pub mod record;
pub mod variational;
pub mod vehicle;

pub use adaptive::{AdaptiveRun, AdaptiveSettings};
pub use fixed_step::FixedStepRun;
pub use record::{EventCounts, Needs, NoRecording, Recorder, RunReport, Sample, StepOutcome};

use crate::control::{AnyLaw, ControlLaw};
use crate::error::TerrainError;
use crate::excitation::{AnyTerrain, Terrain};
use crate::integrators::{Rk4, ThesisIntegrator};
use crate::model::HybridSystem;
use crate::model::{HybridCar, NetworkCar, StagewiseCar};
use crate::params::{IntegratorKind, Parameters};
use crate::physics::{AnyFlow, DeadBand, FlowModel, QuarterCar, State};

/// Runs the vehicle of `params` with the given control law, terrain and flow law,
/// under the integrator `params` names; `recorder` gets the output rows. Checks
/// nothing about `params` (see [`Parameters::validate`]).
///
/// The air system is chosen here, once: the thesis's two volumes
/// ([`HybridCar`], [`StagewiseCar`]) unless `params` names an element with states
/// of its own (a pipe, heat exchange), which runs on the air network
/// ([`NetworkCar`], adaptive only; `flow` is then its restriction, unused by a pipe).
pub fn simulate_with<C: ControlLaw, T: Terrain, F: FlowModel>(
    params: &Parameters,
    law: C,
    terrain: T,
    flow: F,
    recorder: &mut dyn Recorder,
) -> crate::Result<RunReport> {
    simulate_with_start(params, law, terrain, flow, &RunOptions::default(), recorder)
}

/// How a run starts and what it checks on the way ([`simulate_with_start`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOptions {
    /// The state to start from instead of the parameters' initial state (a warm
    /// start; adaptive runs only).
    pub warm_start: Option<State>,
    /// Whether an adaptive run checks its air balance along the way
    /// ([`AdaptiveSettings::air_check_at_rows`]) or only at the end.
    pub air_check_at_rows: bool,
}

impl Default for RunOptions {
    /// From the initial state, every check made.
    fn default() -> Self {
        Self {
            warm_start: None,
            air_check_at_rows: true,
        }
    }
}

/// [`simulate_with`] from the state `start` instead of the parameters' initial state
/// (`None`: from it): a warm start, as a sweep run as a continuation makes from the
/// previous frequency's [`RunReport::period_state`]. A warm start is adaptive (the
/// fixed-step drivers start from rest, as the thesis program does: asking one for a
/// warm start is invalid), and its steady-state test needs only the periods its
/// comparison takes ([`WARM_START_MIN_CYCLES`]).
pub fn simulate_with_start<C: ControlLaw, T: Terrain, F: FlowModel>(
    params: &Parameters,
    law: C,
    terrain: T,
    flow: F,
    options: &RunOptions,
    recorder: &mut dyn Recorder,
) -> crate::Result<RunReport> {
    let start = options.warm_start.as_ref();
    if params.uses_air_network() {
        let system = network_system(params, law, terrain, flow)?;
        return run_adaptive(params, system, options, recorder);
    }
    let car = QuarterCar::new(params);
    let band = DeadBand::new(params.orifice.dead_band);
    let h = params.run.step_s;
    let report = match params.solver.integrator {
        IntegratorKind::Thesis | IntegratorKind::Rk4 => {
            if start.is_some() {
                return Err(crate::error::InvalidParameters {
                    problems: vec![crate::error::Problem::text(
                        "solver.integrator",
                        format!("\"{}\"", params.solver.integrator.name()),
                        format!(
                            "a warm start needs the adaptive integrator (the {} integrator starts from rest, as the thesis program does)",
                            params.solver.integrator.name()
                        ),
                    )],
                }
                .into());
            }
            let lag = params.solver.uses_pressure_lag();
            let system =
                StagewiseCar::new(car, law, terrain, flow, band, lag).with_elements(params);
            if params.solver.integrator == IntegratorKind::Thesis {
                FixedStepRun::start(params, system, ThesisIntegrator::new(h))?.run(recorder)?
            } else {
                FixedStepRun::start(params, system, Rk4::new(h))?.run(recorder)?
            }
        }
        IntegratorKind::Adaptive => {
            let system = HybridCar::new(car, law, terrain, flow, band).with_elements(params);
            return run_adaptive(params, system, options, recorder);
        }
    };
    Ok(report)
}

/// Fewest driving periods a warm-started run takes before its response may be found
/// steady: 1, so the comparison's own periods decide (three for a response at the
/// driving period: one period against the one before it, twice; one when the state
/// at the period end repeats the start's, the state test warm starts run with,
/// [`AdaptiveSettings::state_test`]).
pub const WARM_START_MIN_CYCLES: u64 = 1;

fn run_adaptive<S: HybridSystem>(
    params: &Parameters,
    system: S,
    options: &RunOptions,
    recorder: &mut dyn Recorder,
) -> crate::Result<RunReport> {
    let mut settings = AdaptiveSettings::of(params);
    settings.air_check_at_rows = options.air_check_at_rows;
    let run = match &options.warm_start {
        None => AdaptiveRun::start(params, system, settings)?,
        Some(y) => {
            settings.min_cycles = WARM_START_MIN_CYCLES;
            settings.state_test = true;
            AdaptiveRun::start_from(params, system, settings, *y)?
        }
    };
    Ok(run.run(recorder)?)
}

/// Runs one simulation of a parameter set with its own terrain, control law, flow
/// law and integrator, after validating it; `recorder` gets the output rows.
pub fn simulate(params: &Parameters, recorder: &mut dyn Recorder) -> crate::Result<RunReport> {
    simulate_from(params, &RunOptions::default(), recorder)
}

/// [`simulate`] with these options (a warm start, fewer checks); see
/// [`simulate_with_start`].
pub fn simulate_from(
    params: &Parameters,
    options: &RunOptions,
    recorder: &mut dyn Recorder,
) -> crate::Result<RunReport> {
    params.validate()?;
    let terrain = AnyTerrain::of(params)?;
    let law = AnyLaw::of(params, terrain.driving_frequency_rad_s());
    simulate_with_start(
        params,
        law,
        terrain,
        AnyFlow::new(params),
        options,
        recorder,
    )
}

/// The car of `params` on the air network, with this law, road and restriction.
pub fn network_system<C: ControlLaw, T: Terrain, F: FlowModel>(
    params: &Parameters,
    law: C,
    terrain: T,
    flow: F,
) -> crate::Result<NetworkCar<C, T, F>> {
    NetworkCar::new(params, law, terrain, flow).map_err(|full| {
        crate::error::InvalidParameters {
            problems: vec![crate::error::Problem::text(
                "solver.flow_model",
                format!("\"{}\"", params.solver.flow_model.name()),
                format!(
                    "the elements' states do not fit the state's {} slots ({} did not)",
                    crate::physics::STATE_CAPACITY,
                    full.element
                ),
            )],
        }
        .into()
    })
}

/// The stagewise system a parameter set describes, for driving by hand with a
/// fixed-step integrator ([`StagewiseCar::of`]). Fails only for a terrain that
/// needs data the parameters do not hold (a profile).
pub fn stagewise_system(
    params: &Parameters,
) -> Result<StagewiseCar<AnyLaw, AnyTerrain, AnyFlow>, TerrainError> {
    StagewiseCar::of(params)
}

/// The hybrid system a parameter set describes, for driving by hand with
/// [`AdaptiveRun`] ([`HybridCar::of`]). Fails only for a terrain that needs data
/// the parameters do not hold (a profile).
pub fn hybrid_system(
    params: &Parameters,
) -> Result<HybridCar<AnyLaw, AnyTerrain, AnyFlow>, TerrainError> {
    HybridCar::of(params)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::SimError;

    #[test]
    fn an_unstable_step_is_stopped_as_divergence() {
        // Validation refuses this step; driven directly, the run must still stop with
        // the time and the quantity instead of reporting numbers of 1e186 m.
        let mut p = Parameters::thesis();
        p.run.step_s = 0.02;
        assert!(p.validate().is_err());
        let sim = FixedStepRun::start(
            &p,
            stagewise_system(&p).unwrap(),
            ThesisIntegrator::new(p.run.step_s),
        )
        .unwrap();
        match sim.run(&mut NoRecording) {
            Err(SimError::Diverged {
                time_s, quantity, ..
            }) => {
                assert!(time_s > 0.0 && time_s < 12.0 && quantity.contains("displacement"));
            }
            other => panic!("expected divergence, got {other:?}"),
        }
    }
}
