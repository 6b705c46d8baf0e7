//! Parameter studies over case tables: every case is the base parameter set
//! with some keys changed (by their dotted config keys, [`crate::params::dotted`]),
//! run once; a study records chosen quantities of each run's report
//! ([`RunMetric`], named as `airspring simulate --json` names them).
//!
//! A case that cannot run (a key refused, an invalid parameter set, a run that
//! fails) is not a lost study: its error is that case's result. Cases are
//! independent of one another and of the schedule, so a study's numbers are
//! identical, bit for bit, however its cases are split into chunks or spread over
//! threads and machines.

use std::f64::consts::TAU;
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

use crate::error::InvalidParameters;
use crate::params::{KeyError, KeyValue, Named, Parameters, TerrainKind};
use crate::run::{simulate, NoRecording, RunReport};

/// What kind of number a metric is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MetricKind {
    /// A real number (a NaN where the report has no value).
    Real,
    /// A count.
    Count,
    /// A flag (1 or 0).
    Flag,
}

macro_rules! metrics {
    ($( $(#[doc = $doc:literal])+ $variant:ident = $name:literal, $kind:ident; )+) => {
        /// A quantity of one run's report, named as `airspring simulate --json` names it.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum RunMetric {
            $( $(#[doc = $doc])+ $variant, )+
        }

        impl Named for RunMetric {
            const ALL: &'static [Self] = &[$(RunMetric::$variant),+];
            const WHAT: &'static str = "run metric";

            fn name(self) -> &'static str {
                match self { $(RunMetric::$variant => $name,)+ }
            }

            fn description(self) -> &'static str {
                match self { $(RunMetric::$variant => concat!($($doc),+).trim_ascii(),)+ }
            }
        }

        impl RunMetric {
            /// What kind of number it is.
            pub fn kind(self) -> MetricKind {
                match self { $(RunMetric::$variant => MetricKind::$kind,)+ }
            }
        }
    };
}

metrics! {
    /// The thesis's reported transmissibility (tran1+tran2)/2 (fixed step), or the max/min ratio over the steady cycle (adaptive).
    Transmissibility = "transmissibility", Real;
    /// The max/min amplitude ratio after the settle time.
    TransmissibilityMaxmin = "transmissibility_maxmin", Real;
    /// Body over road: half the sprung mass's range over the sine road's amplitude (the thesis's T is body over tire mass).
    TransmissibilityBodyRoad = "transmissibility_body_road", Real;
    /// Sprung-mass response frequency from its last upward zero crossings (Hz).
    SprungResponseHz = "sprung_response_hz", Real;
    /// Tire-mass response frequency from its zero crossings (Hz).
    TireResponseHz = "tire_response_hz", Real;
    /// Half the sprung mass's range over the measurement window (m).
    SprungAmplitudeM = "sprung_amplitude_m", Real;
    /// Half the tire mass's range over the measurement window (m).
    TireAmplitudeM = "tire_amplitude_m", Real;
    /// Largest relative change of the total air mass.
    AirMassDriftRel = "air_mass_drift_rel", Real;
    /// Whether the spring left the volume law's stroke (where the thesis clamps it).
    StrokeExceeded = "stroke_exceeded", Flag;
    /// When the spring first left the stroke (s).
    StrokeExceededAtS = "stroke_exceeded_at_s", Real;
    /// Steps taken.
    Steps = "steps", Count;
    /// Right-hand-side evaluations.
    RhsEvaluations = "rhs_evaluations", Count;
    /// Located events (adaptive integrator).
    Events = "events", Count;
    /// Driving periods simulated.
    Cycles = "cycles", Count;
    /// Whether the response became periodic (adaptive integrator).
    SteadyState = "steady_state", Flag;
    /// Whether the steady response repeats only every second or third period (adaptive).
    Subharmonic = "subharmonic", Flag;
    /// Time at the end of the run (s).
    EndTimeS = "end_time_s", Real;
}

impl RunMetric {
    /// Its value in a run's report, `None` where the report has none (a response
    /// frequency without crossings, events of a fixed-step run).
    pub fn value(self, params: &Parameters, r: &RunReport) -> Option<f64> {
        let m = r.measurement;
        let flag = |b: bool| if b { 1.0 } else { 0.0 };
        match self {
            RunMetric::Transmissibility => m.map(|m| m.transmissibility),
            RunMetric::TransmissibilityMaxmin => m.map(|m| m.transmissibility_maxmin),
            RunMetric::TransmissibilityBodyRoad => {
                m.and_then(|m| m.body_over_road(params.terrain.amplitude_m))
            }
            RunMetric::SprungResponseHz => m.and_then(|m| m.sprung_response_hz),
            RunMetric::TireResponseHz => m.and_then(|m| m.tire_response_hz),
            RunMetric::SprungAmplitudeM => m.map(|m| m.sprung_amplitude_m),
            RunMetric::TireAmplitudeM => m.map(|m| m.tire_amplitude_m),
            RunMetric::AirMassDriftRel => Some(r.air_mass_drift_rel),
            RunMetric::StrokeExceeded => Some(flag(r.stroke_exceeded_at_s.is_some())),
            RunMetric::StrokeExceededAtS => r.stroke_exceeded_at_s,
            RunMetric::Steps => Some(r.steps as f64),
            RunMetric::RhsEvaluations => Some(r.rhs_evaluations as f64),
            RunMetric::Events => r.events.map(|e| e.total() as f64),
            RunMetric::Cycles => Some(cycles(params, r) as f64),
            RunMetric::SteadyState => r.steady_state.map(|s| flag(s.converged)),
            RunMetric::Subharmonic => r.steady_state.map(|s| flag(s.subharmonic)),
            RunMetric::EndTimeS => Some(r.end_time_s),
        }
    }

    /// Whether the metric comes from the transmissibility measurement (a case on the
    /// sine terrain must then be measurable: a moving terrain, a driving period within
    /// the run; a road has no measurement, and these metrics are NaN there).
    pub fn is_measurement(self) -> bool {
        matches!(
            self,
            RunMetric::Transmissibility
                | RunMetric::TransmissibilityMaxmin
                | RunMetric::TransmissibilityBodyRoad
                | RunMetric::SprungResponseHz
                | RunMetric::TireResponseHz
                | RunMetric::SprungAmplitudeM
                | RunMetric::TireAmplitudeM
        )
    }
}

/// Driving periods a run simulated: the steady-state detector's count, or the run's
/// length over the driving period (as `airspring simulate --json` reports `cycles`).
pub fn cycles(params: &Parameters, r: &RunReport) -> u64 {
    match r.steady_state {
        Some(st) => st.cycles,
        None => {
            let run_s = r.end_time_s - params.run.start_time_s;
            (run_s * params.terrain.omega_rad_s / TAU).floor() as u64
        }
    }
}

/// Why a case has no result.
#[derive(Debug, thiserror::Error)]
pub enum CaseError {
    /// A key or value of the case was refused.
    #[error(transparent)]
    Key(#[from] KeyError),
    /// The case's parameter set is invalid (or cannot be measured).
    #[error(transparent)]
    Parameters(#[from] InvalidParameters),
    /// The run failed.
    #[error(transparent)]
    Run(#[from] crate::Error),
}

/// A study: the base parameters, the keys each case sets, and what to record.
#[derive(Debug, Clone)]
pub struct Study<'a> {
    /// Every case starts from this set.
    pub base: &'a Parameters,
    /// The keys the cases set, in column order.
    pub keys: &'a [String],
    /// What each case records, in column order.
    pub metrics: &'a [RunMetric],
}

impl Study<'_> {
    /// The parameter set of a case (`values` in `keys` order), validated.
    pub fn case_parameters(&self, values: &[KeyValue]) -> Result<Parameters, CaseError> {
        let pairs: Vec<(&str, KeyValue)> = self
            .keys
            .iter()
            .map(String::as_str)
            .zip(values.iter().cloned())
            .collect();
        let p = self.base.with_keys(&pairs)?;
        p.validate()?;
        if p.terrain.kind == TerrainKind::Sine && self.metrics.iter().any(|m| m.is_measurement()) {
            p.check_measurable()?;
        }
        Ok(p)
    }

    /// Runs one case: its metrics in `metrics` order (NaN where the report has none).
    pub fn run_case(&self, values: &[KeyValue]) -> Result<Vec<f64>, CaseError> {
        let p = self.case_parameters(values)?;
        let report = simulate(&p, &mut NoRecording)?;
        Ok(self
            .metrics
            .iter()
            .map(|m| m.value(&p, &report).unwrap_or(f64::NAN))
            .collect())
    }

    /// Runs every case in parallel (rayon), in case order; `progress` hears of each
    /// finished case (from any thread). Once `stop` is set, the cases not yet begun
    /// are skipped (`None`).
    pub fn run(
        &self,
        cases: &[Vec<KeyValue>],
        stop: &AtomicBool,
        progress: &(dyn Fn() + Sync),
    ) -> Vec<Option<Result<Vec<f64>, CaseError>>> {
        cases
            .par_iter()
            .map(|values| {
                if stop.load(Ordering::Relaxed) {
                    return None;
                }
                let r = self.run_case(values);
                progress();
                Some(r)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::IntegratorKind;

    fn base() -> Parameters {
        let mut p = Parameters::thesis();
        p.solver.integrator = IntegratorKind::Adaptive;
        p
    }

    #[test]
    fn a_case_is_the_run_of_its_parameters() {
        let base = base();
        let keys = ["orifice.open_diameter_m".to_string(), "control.law".into()];
        let study = Study {
            base: &base,
            keys: &keys,
            metrics: RunMetric::ALL,
        };
        let values = [KeyValue::Number(0.0127), KeyValue::Text("approach".into())];
        let got = study.run_case(&values).unwrap();
        // The same run by hand.
        let mut p = base;
        p.orifice.open_diameter_m = 0.0127;
        p.control.law = crate::params::LawKind::Approach;
        let r = simulate(&p, &mut NoRecording).unwrap();
        let m = r.measurement.unwrap();
        let name = |n: &str| RunMetric::from_name(n).unwrap();
        let at = |n: &str| got[RunMetric::ALL.iter().position(|m| *m == name(n)).unwrap()];
        assert_eq!(
            at("transmissibility").to_bits(),
            m.transmissibility.to_bits()
        );
        assert_eq!(at("steps"), r.steps as f64);
        assert_eq!(at("steady_state"), 1.0);
        assert_eq!(at("cycles"), r.steady_state.unwrap().cycles as f64);
        assert!(at("stroke_exceeded_at_s").is_nan(), "the stroke is kept");
    }

    #[test]
    fn failed_cases_carry_their_error_and_the_others_run() {
        let base = base();
        let keys = ["orifice.open_diameter_m".to_string()];
        let study = Study {
            base: &base,
            keys: &keys,
            metrics: &[RunMetric::Transmissibility],
        };
        let cases = vec![
            vec![KeyValue::Number(0.0127)],
            vec![KeyValue::Number(-1.0)],
            vec![KeyValue::Text("wide".into())],
            vec![KeyValue::Number(f64::NAN)],
        ];
        let out = study.run(&cases, &AtomicBool::new(false), &|| {});
        assert!(out[0].as_ref().unwrap().is_ok());
        let msg = |i: usize| out[i].as_ref().unwrap().as_ref().unwrap_err().to_string();
        assert!(
            msg(1).contains("orifice.open_diameter_m = -1"),
            "{}",
            msg(1)
        );
        assert!(msg(2).contains("expected a number"), "{}", msg(2));
        assert!(msg(3).contains("NaN"), "{}", msg(3));
        // A stopped study runs nothing more.
        let out = study.run(&cases, &AtomicBool::new(true), &|| {});
        assert!(out.iter().all(Option::is_none));
    }

    #[test]
    fn metric_names_are_unique_and_described() {
        for (i, m) in RunMetric::ALL.iter().enumerate() {
            assert_eq!(RunMetric::from_name(m.name()), Some(*m));
            assert!(!m.description().is_empty());
            assert!(RunMetric::ALL[..i].iter().all(|o| o.name() != m.name()));
        }
    }
}
