//! Transmissibility sweeps: many runs of one vehicle over a grid of driving
//! frequencies, for several configurations side by side, in parallel.
//!
//! Each point is an independent run ([`crate::run::simulate_from`]) of the base parameters with
//! the configuration's law and orifice and the point's driving frequency; its
//! transmissibility and response frequencies are the thesis measurement's
//! ([`crate::measure::transmissibility`]), and its dominant response frequency is the
//! peak of the sprung mass's spectrum after the settle time
//! ([`crate::measure::spectrum`]). The mechanical reference is the analytic
//! curve of [`MechanicalReference`].
//!
//! Points are computed with rayon and collected in input order. No point depends
//! on another or on the schedule, so the numbers are identical for any number of
//! threads.

use std::f64::consts::TAU;

use rayon::prelude::*;
use serde::Serialize;

pub use crate::analysis::sweep_grid::{FrequencyGrid, GridField, Spacing, SweepError};
pub use crate::measure::settled::{
    SettledSprung, MAX_HARMONIC, MAX_SUBHARMONIC_ORDER, MIN_SETTLED_S,
};

use crate::analysis::reference::MechanicalReference;
use crate::analysis::summary::{summarize_response, CurveSummary};
use crate::error::InvalidParameters;
use crate::measure::settled::dominant_response_hz;
use crate::measure::spectrum::{dominant_harmonic_hz, dominant_ratio};
use crate::measure::transmissibility::Window;
use crate::measure::SteadyState;
use crate::params::{Configuration, Parameters, TerrainKind};
use crate::physics::State;
use crate::run::{simulate_from, Needs, Recorder, RunOptions, Sample};
use crate::units::M_PER_IN;

/// The open diameter the orifice-opening configurations use unless told
/// otherwise: 0.5 in, the diameter of the law-2 golden run
/// (`tests/data/golden/law2-orifice0.5in-omega6.*`).
pub const DEFAULT_OPEN_DIAMETER_M: f64 = 0.5 * M_PER_IN;

/// One curve of a sweep: the scenario as given, or a named configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(untagged)]
pub enum SweepCurve {
    /// The base parameters as given (their own law and orifice).
    Scenario,
    /// A named configuration ([`Configuration`]: closed, law2, …).
    Named(Configuration),
}

impl From<Configuration> for SweepCurve {
    fn from(c: Configuration) -> Self {
        SweepCurve::Named(c)
    }
}

impl SweepCurve {
    /// The CSV label: the configuration's name, or for the scenario its law's name.
    pub fn label(self, base: &Parameters) -> String {
        match self {
            SweepCurve::Scenario => base.control.law.name().to_string(),
            SweepCurve::Named(c) => c.name().to_string(),
        }
    }

    /// A description for legends and reports.
    pub fn describe(self, base: &Parameters, open_diameter_m: f64) -> String {
        let d_in = open_diameter_m / M_PER_IN;
        let c = match self {
            SweepCurve::Scenario => {
                return format!(
                    "{} law, {:.3} in orifice",
                    base.control.law.name(),
                    base.orifice.open_diameter_m / M_PER_IN
                )
            }
            SweepCurve::Named(c) => c,
        };
        match c {
            Configuration::Closed => "non-accumulated (orifice closed)".to_string(),
            Configuration::Accumulated => format!("accumulated ({d_in} in orifice open)"),
            Configuration::Law1 => format!("law 1: closed above equilibrium ({d_in} in)"),
            Configuration::Law2 => format!("law 2: closed moving away ({d_in} in)"),
            Configuration::Law2Cutoff => format!(
                "law 2, passive above {} rad/s ({d_in} in)",
                base.control.cutoff_rad_s
            ),
            Configuration::Law2Relative => format!("law 2 on the height sensor ({d_in} in)"),
            Configuration::Law2Accel => format!(
                "law 2 on the accelerometer, ω_f = {} rad/s ({d_in} in)",
                base.control.accel_filter_rad_s
            ),
            Configuration::Mechanical => {
                let r = MechanicalReference::of(base);
                format!(
                    "mechanical spring + dashpot (ω_n = {:.2} rad/s, ζ = {:.3})",
                    r.natural_frequency_rad_s(),
                    r.damping_ratio()
                )
            }
        }
    }

    /// The parameters this curve runs (driving frequency still the base's);
    /// `None` for the analytic mechanical reference.
    pub fn parameters(self, base: &Parameters, open_diameter_m: f64) -> Option<Parameters> {
        let mut p = *base;
        if let SweepCurve::Named(c) = self {
            let (law, d) = c.law_and_diameter(open_diameter_m)?;
            p.control.law = law;
            p.orifice.open_diameter_m = d;
        }
        Some(p)
    }
}

/// One point of a curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Driving frequency (rad/s).
    pub omega_rad_s: f64,
    /// Driving frequency (Hz).
    pub frequency_hz: f64,
    /// The thesis's reported transmissibility `(tran1 + tran2)/2`.
    pub transmissibility: f64,
    /// The max/min amplitude ratio after the settle time.
    pub transmissibility_maxmin: f64,
    /// Body over road ([`crate::measure::transmissibility::Measurement::body_over_road`]).
    pub transmissibility_body_road: Option<f64>,
    /// Sprung-mass response frequency from its last two upward zero crossings (Hz).
    pub sprung_response_hz: Option<f64>,
    /// Tire-mass response frequency from its zero crossings (Hz).
    pub tire_response_hz: Option<f64>,
    /// Peak of the sprung mass's spectrum after the settle time (Hz).
    pub dominant_hz: Option<f64>,
    /// `dominant_hz` over the driving frequency in Hz (0.5: a half-frequency subharmonic).
    pub dominant_ratio: Option<f64>,
    /// Whether the spring left the volume law's stroke (where the thesis clamps it).
    pub stroke_exceeded: bool,
    /// Over which part of the run the amplitudes were taken (`settle-to-end` or
    /// `last-periods`: the response did not become periodic).
    pub window: Window,
}

impl SweepPoint {
    /// Whether the run ended without a periodic response, so that its T depends on
    /// the window it was measured over.
    pub fn is_unsteady(&self) -> bool {
        is_unsteady_window(self.window)
    }
}

/// Whether a measurement over this window comes from a run that did not become
/// periodic ([`SweepPoint::is_unsteady`]).
pub fn is_unsteady_window(window: Window) -> bool {
    matches!(window, Window::SettleToEnd | Window::LastPeriods)
}

/// One configuration's points, in grid order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Curve {
    /// Which curve.
    pub configuration: SweepCurve,
    /// Its CSV label ([`SweepCurve::label`]).
    pub label: String,
    /// Its description ([`SweepCurve::describe`]).
    pub description: String,
    /// The points.
    pub points: Vec<SweepPoint>,
}

impl Curve {
    /// The curve's summary on the thesis's reported transmissibility: the
    /// resonance of the driving-frequency response, the subharmonic bands apart.
    pub fn summary(&self) -> CurveSummary {
        let f: Vec<f64> = self.points.iter().map(|p| p.frequency_hz).collect();
        let t: Vec<f64> = self.points.iter().map(|p| p.transmissibility).collect();
        let r: Vec<Option<f64>> = self.points.iter().map(|p| p.dominant_ratio).collect();
        summarize_response(&f, &t, &r)
    }
}

/// What to sweep.
#[derive(Debug, Clone, Copy)]
pub struct SweepSpec<'a> {
    /// The vehicle, run and solver (a thesis input keeps the thesis integrator and
    /// measurement); its driving frequency is replaced by each point's.
    pub base: &'a Parameters,
    /// The open diameter of the orifice-opening configurations (m).
    pub open_diameter_m: f64,
    /// The curves, in output order.
    pub configurations: &'a [SweepCurve],
    /// The driving frequencies (rad/s), in output order.
    pub omegas_rad_s: &'a [f64],
}

impl Recorder for SettledSprung {
    fn record(&mut self, sample: &Sample) {
        self.times_s.push(sample.t_s);
        self.sprung_displacement_m
            .push(sample.state.sprung_displacement_m());
    }

    fn needs(&self) -> Needs {
        Needs::State
    }
}

/// One run at one driving frequency.
pub fn run_point(params: &Parameters, omega_rad_s: f64) -> crate::Result<SweepPoint> {
    run_point_from(params, omega_rad_s, None).map(|(p, _)| p)
}

/// One run at one driving frequency from the state `start` (`None`: from rest, the
/// thesis's procedure), and the state at its last driving-period end
/// ([`crate::run::RunReport::period_state`]), where the next frequency's warm start begins.
pub fn run_point_from(
    params: &Parameters,
    omega_rad_s: f64,
    start: Option<&State>,
) -> crate::Result<(SweepPoint, Option<State>)> {
    run_point_warm(params, omega_rad_s, start).map(|r| (r.point, r.period_state))
}

/// What one run of a continuation hands on: its point, the state at its last
/// driving-period end and what the steady-state test found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointRun {
    /// The point.
    pub point: SweepPoint,
    /// The state at the run's last driving-period end (phase 0 of the drive).
    pub period_state: Option<State>,
    /// The steady-state detector's report.
    pub steady_state: Option<SteadyState>,
}

/// [`run_point_from`], with the steady-state report.
pub fn run_point_warm(
    params: &Parameters,
    omega_rad_s: f64,
    start: Option<&State>,
) -> crate::Result<PointRun> {
    let mut p = *params;
    p.terrain.omega_rad_s = omega_rad_s;
    let mut rec = SettledSprung {
        settle_time_s: p.run.settle_time_s,
        ..SettledSprung::default()
    };
    // A point reports no air balance: checked at the run's end only.
    let options = RunOptions {
        warm_start: start.copied(),
        air_check_at_rows: false,
    };
    let report = simulate_from(&p, &options, &mut rec)?;
    // A sine input always has its measurement.
    let m = report.measurement.unwrap_or_default();
    let dominant_hz = match report.steady_state {
        // A periodic response's whole last cycle: its harmonics alone.
        Some(s) if s.converged && s.period_multiple > 0 => {
            let period_s = TAU / omega_rad_s;
            let cycle_s = f64::from(s.period_multiple) * period_s;
            let end = p.run.start_time_s + s.cycles as f64 * period_s;
            let (times_s, sprung_m) = rec.between(end - cycle_s, end);
            let f = omega_rad_s / TAU;
            dominant_harmonic_hz(
                times_s,
                sprung_m,
                1.0 / cycle_s,
                f / MAX_SUBHARMONIC_ORDER,
                MAX_HARMONIC * f,
            )
            .or(m.sprung_response_hz)
        }
        _ => {
            let (times_s, sprung_m) = rec.settled();
            dominant_response_hz(times_s, sprung_m, omega_rad_s, m.sprung_response_hz)
        }
    };
    let point = SweepPoint {
        omega_rad_s,
        frequency_hz: omega_rad_s / TAU,
        transmissibility: m.transmissibility,
        transmissibility_maxmin: m.transmissibility_maxmin,
        transmissibility_body_road: m.body_over_road(p.terrain.amplitude_m),
        sprung_response_hz: m.sprung_response_hz,
        tire_response_hz: m.tire_response_hz,
        dominant_hz,
        dominant_ratio: dominant_hz.and_then(|f| dominant_ratio(f, omega_rad_s)),
        stroke_exceeded: report.stroke_exceeded_at_s.is_some(),
        window: m.window,
    };
    Ok(PointRun {
        point,
        period_state: report.period_state,
        steady_state: report.steady_state,
    })
}

/// The mechanical reference's point: its steady response is at the driving frequency.
pub fn reference_point(reference: &MechanicalReference, omega_rad_s: f64) -> SweepPoint {
    let t = reference.transmissibility(omega_rad_s);
    let f = omega_rad_s / TAU;
    SweepPoint {
        omega_rad_s,
        frequency_hz: f,
        transmissibility: t,
        transmissibility_maxmin: t,
        // One degree of freedom on the tire mass's motion: there is no road under it.
        transmissibility_body_road: None,
        sprung_response_hz: Some(f),
        tire_response_hz: Some(f),
        dominant_hz: Some(f),
        dominant_ratio: Some(1.0),
        stroke_exceeded: false,
        window: Window::SteadyCycle,
    }
}

/// Runs a sweep; `progress` is called once per finished point (from any thread).
/// The curves come back in `spec.configurations` order, their points in
/// `spec.omegas_rad_s` order; the first failure in that order is the error.
///
/// Every run is its own task (`with_max_len(1)`): rayon otherwise cuts the jobs into
/// as many chunks as there are threads and splits a chunk again only once it has
/// been stolen, so a thread that comes free late (from a sweep beside this one, as
/// `figures` runs them) finds nothing left to take and the other thread runs the
/// rest alone — half of law 1's 200 runs in `figures`. A run is ≥ 0.1 ms; a task
/// costs microseconds.
pub fn sweep(spec: &SweepSpec<'_>, progress: &(dyn Fn() + Sync)) -> Result<Vec<Curve>, SweepError> {
    sweep_until(spec, progress, &|| false)
}

/// [`sweep`] that checks `stopped` before each run and skips the runs not begun
/// once it says stop ([`SweepError::Stopped`]): for a caller that can be interrupted.
pub fn sweep_until(
    spec: &SweepSpec<'_>,
    progress: &(dyn Fn() + Sync),
    stopped: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<Curve>, SweepError> {
    let plan = SweepPlan::new(spec)?;
    let results: Option<Vec<crate::Result<SweepPoint>>> = (0..plan.len())
        .into_par_iter()
        .with_max_len(1)
        .map(|i| {
            if stopped() {
                return None;
            }
            let r = plan.run_job(i);
            progress();
            Some(r)
        })
        .collect();
    plan.assemble(results.ok_or(SweepError::Stopped)?)
}

/// Whether a transmissibility can be measured from `p` at every driving frequency
/// of a band: the set valid there ([`Parameters::validate`]) and measurable
/// ([`Parameters::check_measurable`]: a moving terrain, one whole period in the run).
/// The limits on ω (steps per period, one period in the run) are monotone in ω, so
/// the band's ends decide for every point; the failing end and why. What `sweep`
/// and `optimize` refuse before they run.
pub fn check_band(p: &Parameters, omegas_rad_s: &[f64]) -> Result<(), (f64, InvalidParameters)> {
    let (lo, hi) = omegas_rad_s
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &w| (a.min(w), b.max(w)));
    for w in [lo, hi].into_iter().filter(|w| w.is_finite()) {
        let mut q = *p;
        q.terrain.omega_rad_s = w;
        q.validate()
            .and_then(|_| q.check_measurable())
            .map_err(|error| (w, error))?;
    }
    Ok(())
}

/// Whether `p` drives with the sine, which a transmissibility needs (a road, a bump
/// or a chirp has no steady response to measure).
pub fn check_sine_drive(p: &Parameters) -> Result<(), SweepError> {
    if p.terrain.kind == TerrainKind::Sine {
        Ok(())
    } else {
        Err(SweepError::NotSine {
            kind: p.terrain.kind.name(),
        })
    }
}

/// Whether every configuration is given once: each is one curve.
pub fn check_configurations(
    configurations: &[SweepCurve],
    base: &Parameters,
) -> Result<(), SweepError> {
    match configurations
        .iter()
        .enumerate()
        .find(|(i, c)| configurations[..*i].contains(c))
    {
        Some((_, c)) => Err(SweepError::Duplicate {
            configuration: c.label(base),
        }),
        None => Ok(()),
    }
}

/// A validated sweep, cut into its independent runs (a configuration at a driving
/// frequency each): for a caller that schedules the runs itself (in chunks that it
/// can interrupt, or elsewhere) and gathers them with [`SweepPlan::assemble`].
/// [`sweep`] is this with every job run in parallel.
pub struct SweepPlan<'a> {
    spec: SweepSpec<'a>,
    pub(crate) plans: Vec<(SweepCurve, String, Plan)>,
    /// (index into `plans`, ω) of every job, curve by curve.
    jobs: Vec<(usize, f64)>,
}

impl<'a> SweepPlan<'a> {
    /// Checks the sweep (every configuration validated at the grid's ends) before
    /// anything runs.
    pub fn new(spec: &SweepSpec<'a>) -> Result<Self, SweepError> {
        if spec.configurations.is_empty() {
            return Err(SweepError::NoConfiguration);
        }
        check_configurations(spec.configurations, spec.base)?;
        check_sine_drive(spec.base)?;
        if let Some(&w) = spec
            .omegas_rad_s
            .iter()
            .find(|w| !(w.is_finite() && **w > 0.0))
        {
            return Err(SweepError::Grid {
                field: GridField::From,
                value: w,
                requirement: "every driving frequency must be a number > 0 (rad/s)".to_string(),
            });
        }
        // Validate every configuration before running any.
        let mut plans = Vec::with_capacity(spec.configurations.len());
        for &c in spec.configurations {
            let label = c.label(spec.base);
            let plan = match c.parameters(spec.base, spec.open_diameter_m) {
                Some(p) => {
                    p.validate().map_err(|error| SweepError::Parameters {
                        configuration: label.clone(),
                        error,
                    })?;
                    check_band(&p, spec.omegas_rad_s).map_err(|(w, error)| SweepError::Point {
                        configuration: label.clone(),
                        omega_rad_s: w,
                        error,
                    })?;
                    Plan::Run(Box::new(p))
                }
                None => {
                    spec.base
                        .validate()
                        .map_err(|error| SweepError::Parameters {
                            configuration: label.clone(),
                            error,
                        })?;
                    Plan::Reference(MechanicalReference::of(spec.base))
                }
            };
            plans.push((c, label, plan));
        }
        let jobs: Vec<(usize, f64)> = (0..plans.len())
            .flat_map(|ci| spec.omegas_rad_s.iter().map(move |&w| (ci, w)))
            .collect();
        Ok(Self {
            spec: *spec,
            plans,
            jobs,
        })
    }

    /// The number of runs (configurations × driving frequencies).
    pub fn len(&self) -> usize {
        self.jobs.len()
    }

    /// Whether there is nothing to run (no driving frequency).
    pub fn is_empty(&self) -> bool {
        self.jobs.is_empty()
    }

    /// Runs job `i` (`0 ≤ i < len()`); jobs are independent of one another.
    pub fn run_job(&self, i: usize) -> crate::Result<SweepPoint> {
        let (ci, w) = self.jobs[i];
        match &self.plans[ci].2 {
            Plan::Run(p) => run_point(p, w),
            Plan::Reference(r) => Ok(reference_point(r, w)),
        }
    }

    /// The curves from every job's result, in job order; the first failure in that
    /// order is the error.
    pub fn assemble(
        &self,
        results: Vec<crate::Result<SweepPoint>>,
    ) -> Result<Vec<Curve>, SweepError> {
        let n = self.spec.omegas_rad_s.len();
        let mut curves: Vec<Curve> = self
            .plans
            .iter()
            .map(|(c, label, _)| Curve {
                configuration: *c,
                label: label.clone(),
                description: c.describe(self.spec.base, self.spec.open_diameter_m),
                points: Vec::with_capacity(n),
            })
            .collect();
        for (&(ci, w), r) in self.jobs.iter().zip(results) {
            match r {
                Ok(point) => curves[ci].points.push(point),
                Err(error) => {
                    return Err(SweepError::Run {
                        configuration: curves[ci].label.clone(),
                        omega_rad_s: w,
                        error: Box::new(error),
                    })
                }
            }
        }
        Ok(curves)
    }
}

/// What a curve's points are.
pub(crate) enum Plan {
    /// Runs of these parameters.
    Run(Box<Parameters>),
    /// The analytic mechanical reference.
    Reference(MechanicalReference),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_hit_their_ends_and_space_as_asked() {
        let g = FrequencyGrid::new(2.0, 32.0, 5, Spacing::Log).unwrap();
        let w = g.omegas_rad_s();
        assert_eq!(w.first(), Some(&2.0));
        assert_eq!(w.last(), Some(&32.0));
        for (a, b) in w.iter().zip([2.0, 4.0, 8.0, 16.0, 32.0]) {
            assert!((a - b).abs() < 1e-12, "{w:?}");
        }
        let l = FrequencyGrid::new(1.0, 3.0, 3, Spacing::Linear).unwrap();
        assert_eq!(l.omegas_rad_s(), vec![1.0, 2.0, 3.0]);
        assert_eq!(
            FrequencyGrid::new(5.0, 5.0, 1, Spacing::Log)
                .unwrap()
                .omegas_rad_s(),
            vec![5.0]
        );
    }

    #[test]
    fn bad_grids_name_the_value() {
        let e = FrequencyGrid::new(0.0, 3.0, 3, Spacing::Linear).unwrap_err();
        assert!(
            matches!(
                e,
                SweepError::Grid {
                    field: GridField::From,
                    ..
                }
            ),
            "{e}"
        );
        let e = FrequencyGrid::new(4.0, 3.0, 3, Spacing::Linear).unwrap_err();
        assert!(e.to_string().starts_with("to_rad_s = 3"), "{e}");
        let e = FrequencyGrid::new(1.0, 3.0, 0, Spacing::Linear).unwrap_err();
        assert!(
            matches!(
                e,
                SweepError::Grid {
                    field: GridField::Points,
                    ..
                }
            ),
            "{e}"
        );
        assert!(FrequencyGrid::new(1.0, 3.0, 1, Spacing::Linear).is_err());
        assert!(FrequencyGrid::new(1.0, f64::NAN, 3, Spacing::Linear).is_err());
    }

    #[test]
    fn a_named_curve_runs_its_law_and_the_scenario_its_own() {
        let base = Parameters::thesis();
        let d = DEFAULT_OPEN_DIAMETER_M;
        let p = SweepCurve::from(Configuration::Law2)
            .parameters(&base, d)
            .unwrap();
        assert_eq!(
            (p.control.law, p.orifice.open_diameter_m),
            (crate::params::LawKind::Approach, d)
        );
        assert_eq!(SweepCurve::Scenario.parameters(&base, d), Some(base));
        assert_eq!(
            SweepCurve::from(Configuration::Mechanical).parameters(&base, d),
            None
        );
        for &c in Configuration::ALL {
            assert_eq!(SweepCurve::from(c).label(&base), c.name());
        }
    }
}
