//! What one design gives: the band's transmissibilities (one run per driving
//! frequency, remembered by the exact parameters it simulates), whether each
//! frequency's response is unique, and the road's ride metrics.
//!
//! **Uniqueness.** Where responses coexist (a jump, a subharmonic branch) the one a
//! run from rest lands on can flip with a tiny change of design, and the objective
//! with it: a knife edge. So every band frequency but the lowest is also run
//! warm-started from its lower neighbour's final state, as `sweep --continuation`
//! carries a state up the band ([`Predictor`]: the secant through the two lower
//! neighbours' period-end states where both settled at the driving period, else the
//! nearer one's). A frequency is *ambiguous* when its run from rest is not steady
//! ([`is_unsteady_window`]) or the two starts' T differ by more than
//! [`AMBIGUITY_TOLERANCE`]. The from-rest T stays the objective (the thesis's
//! procedure; results unchanged); the warm run is only the check. The warm runs are
//! remembered by the three parameter sets they depend on, so a cut-off study still
//! repeats none. A fixed-step integrator cannot warm-start: there only the
//! steadiness is checked.

use std::collections::HashMap;
use std::f64::consts::TAU;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

use rayon::prelude::*;
use serde::Serialize;

use crate::analysis::continuation::{Predictor, HYSTERESIS_TOLERANCE};
use crate::analysis::road_ride::{ride, RideSpec};
use crate::analysis::sweep::{is_unsteady_window, SweepCurve};
use crate::control::resolve_cutoff;
use crate::excitation::Profile;
use crate::measure::iso2631::wk_gain;
use crate::measure::SteadyState;
use crate::params::{
    IntegratorKind, LawKind, Metric, Parameters, TerrainKind, DEFAULT_HYBRID_WEIGHT,
    THESIS_CUTOFF_RAD_S,
};
use crate::physics::State;
use crate::run::{simulate, NoRecording};

/// Relative difference of T between the two starts above which a frequency has two
/// responses: 1%, the continuation's hysteresis tolerance (ten times the
/// steady-state test's, so two runs of one steady response never differ by it).
pub const AMBIGUITY_TOLERANCE: f64 = HYSTERESIS_TOLERANCE;

/// Why a design could not be measured.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    /// Its parameters are not valid (what validation said).
    #[error("{0}")]
    Invalid(String),
    /// A band run failed.
    #[error("at ω = {omega_rad_s} rad/s: {message}")]
    Run {
        /// The driving frequency (rad/s).
        omega_rad_s: f64,
        /// What the run said.
        message: String,
    },
    /// The road ride failed.
    #[error("{0}")]
    Ride(String),
    /// The study was asked to stop before this design ran.
    #[error("stopped")]
    Stopped,
}

/// Whether two starts' T differ by more than [`AMBIGUITY_TOLERANCE`] (relative to
/// the larger).
pub fn responses_differ(t_rest: f64, t_warm: f64) -> bool {
    let scale = t_rest.abs().max(t_warm.abs()).max(f64::MIN_POSITIVE);
    let rel = (t_rest - t_warm).abs() / scale;
    rel.is_nan() || rel > AMBIGUITY_TOLERANCE
}

/// What one design gives over the frequency band and, in a road study, over the
/// road. The band's three are NaN in a study that asks for no band metric (no band
/// runs are made then; [`Self::has_band`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BandMetrics {
    /// Mean transmissibility over the band's points.
    pub mean_transmissibility: f64,
    /// Largest transmissibility over the band.
    pub max_transmissibility: f64,
    /// The Wk-weighted mean transmissibility.
    pub wk_transmissibility: f64,
    /// The band's driving frequencies (rad/s, in the band's order) whose response
    /// is not unique ([`responses_differ`]): the objective there depends on where
    /// the run starts. Empty where every response checked unique.
    pub ambiguous_omegas_rad_s: Vec<f64>,
    /// The road's metrics, in a study that asks for one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub road: Option<RoadMetrics>,
}

/// A design's ride over the scenario's road (the metrics of `airspring ride`, MODEL.md
/// "Ride metrics").
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RoadMetrics {
    /// Wk-weighted rms body acceleration a_w (m/s²): `wk-rms`.
    pub wk_rms_m_s2: f64,
    /// Vibration dose value of the weighted acceleration (m/s^1.75): `vdv`.
    pub vdv_m_s1_75: f64,
    /// rms suspension travel x_s − x_t (m).
    pub travel_rms_m: f64,
    /// Highest suspension travel (m; extension positive), as `ride` reports it.
    pub travel_max_m: f64,
    /// rms of the dynamic tire load over the static one.
    pub tire_load_ratio_rms: f64,
}

impl BandMetrics {
    /// The metrics of a curve `T(ω)`.
    pub fn of(omegas_rad_s: &[f64], transmissibility: &[f64]) -> Self {
        let n = transmissibility.len() as f64;
        let (mut sw, mut swt) = (0.0, 0.0);
        for (w, t) in omegas_rad_s.iter().zip(transmissibility) {
            let wk = wk_gain(w / TAU);
            sw += wk;
            swt += wk * t;
        }
        Self {
            mean_transmissibility: transmissibility.iter().sum::<f64>() / n,
            max_transmissibility: transmissibility
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max),
            wk_transmissibility: swt / sw,
            ambiguous_omegas_rad_s: Vec::new(),
            road: None,
        }
    }

    /// No band measured (a road-only study): the band's three NaN.
    pub fn road_only() -> Self {
        Self {
            mean_transmissibility: f64::NAN,
            max_transmissibility: f64::NAN,
            wk_transmissibility: f64::NAN,
            ambiguous_omegas_rad_s: Vec::new(),
            road: None,
        }
    }

    /// How many of the band's frequencies have more than one response.
    pub fn ambiguous_frequencies(&self) -> usize {
        self.ambiguous_omegas_rad_s.len()
    }

    /// Whether the band's metrics were measured (not NaN).
    pub fn has_band(&self) -> bool {
        !self.mean_transmissibility.is_nan()
    }

    /// A metric's value; `None` where it was not measured (a road metric without a
    /// road, a band metric in a road-only study).
    pub fn get(&self, m: Metric) -> Option<f64> {
        let band = |v: f64| self.has_band().then_some(v);
        let road = self.road;
        match m {
            Metric::MeanTransmissibility => band(self.mean_transmissibility),
            Metric::MaxTransmissibility => band(self.max_transmissibility),
            Metric::WkTransmissibility => band(self.wk_transmissibility),
            Metric::WkRms => road.map(|r| r.wk_rms_m_s2),
            Metric::Vdv => road.map(|r| r.vdv_m_s1_75),
            Metric::TravelRms => road.map(|r| r.travel_rms_m),
            Metric::TravelMax => road.map(|r| r.travel_max_m),
            Metric::TireLoadRatioRms => road.map(|r| r.tire_load_ratio_rms),
        }
    }
}

/// The parameters a run at `omega_rad_s` actually simulates, with what no law reads
/// there set to its default: the cut-off resolved to law 2 or the open orifice
/// ([`resolve_cutoff`], as [`crate::control::AnyLaw::new`] does), the hybrid's weight
/// kept only for the hybrid. Simulating them gives the same run as the original.
pub fn run_parameters(p: &Parameters, omega_rad_s: f64) -> Parameters {
    let mut q = *p;
    // A band run drives the bench's sine, whatever road a road study names.
    q.terrain.kind = TerrainKind::Sine;
    q.terrain.omega_rad_s = omega_rad_s;
    q.control.law = resolve_cutoff(q.control.law, q.control.cutoff_rad_s, Some(omega_rad_s));
    q.control.cutoff_rad_s = THESIS_CUTOFF_RAD_S;
    if q.control.law != LawKind::HybridHook {
        q.control.hybrid_weight = DEFAULT_HYBRID_WEIGHT;
    }
    q
}

/// What a band run from rest hands on: its T, whether it became steady, and what a
/// warm start from it needs.
#[derive(Debug, Clone, Copy, PartialEq)]
struct RestRun {
    transmissibility: f64,
    unsteady: bool,
    period_state: Option<State>,
    steady_state: Option<SteadyState>,
}

/// A warm-started check run: its T and whether it became steady (`None`: it failed,
/// which says nothing about uniqueness).
type WarmRun = Option<(f64, bool)>;

/// Runs remembered by the exact parameters they simulate; each filled once, by
/// whichever thread asks first (the others wait).
type Memo<T> = Mutex<HashMap<String, Arc<OnceLock<T>>>>;

/// Band runs by the exact parameters simulated.
pub(super) struct RunCache {
    enabled: bool,
    rest: Memo<Result<RestRun, DesignError>>,
    warm: Memo<WarmRun>,
    /// Runs from rest simulated.
    pub(super) runs: AtomicUsize,
    /// Warm-started check runs simulated.
    pub(super) check_runs: AtomicUsize,
}

impl RunCache {
    pub(super) fn new(enabled: bool) -> Self {
        Self {
            enabled,
            rest: Mutex::default(),
            warm: Mutex::default(),
            runs: AtomicUsize::new(0),
            check_runs: AtomicUsize::new(0),
        }
    }

    fn remembered<T: Clone>(&self, memo: &Memo<T>, key: String, run: impl FnOnce() -> T) -> T {
        if !self.enabled {
            return run();
        }
        let cell = memo
            .lock()
            .expect("never poisoned")
            .entry(key)
            .or_default()
            .clone();
        cell.get_or_init(run).clone()
    }

    /// The run of `q` from rest.
    fn run_from_rest(&self, q: &Parameters) -> Result<RestRun, DesignError> {
        // `{:?}` prints every f64 so that it reads back exactly: a faithful key.
        self.remembered(&self.rest, format!("{q:?}"), || {
            self.runs.fetch_add(1, Ordering::Relaxed);
            let failed = |message: String| DesignError::Run {
                omega_rad_s: q.terrain.omega_rad_s,
                message,
            };
            let r = simulate(q, &mut NoRecording).map_err(|e| failed(e.to_string()))?;
            // `new` refused a band without a measurable period; never a 0.
            let m = r
                .measurement
                .ok_or_else(|| failed("the run measured no transmissibility".to_string()))?;
            Ok(RestRun {
                transmissibility: m.transmissibility,
                unsteady: is_unsteady_window(m.window),
                period_state: r.period_state,
                steady_state: r.steady_state,
            })
        })
    }

    /// The run of `q` warm-started from its lower neighbours' runs from rest
    /// (`lower`: the nearer first).
    fn warm(&self, q: &Parameters, lower: &[(&Parameters, &RestRun)]) -> WarmRun {
        let mut key = format!("{q:?}");
        for (p, _) in lower {
            key.push_str(&format!("|{p:?}"));
        }
        self.remembered(&self.warm, key, || {
            self.check_runs.fetch_add(1, Ordering::Relaxed);
            let mut predictor = Predictor::default();
            for (p, r) in lower.iter().rev() {
                predictor.took(p.terrain.omega_rad_s, r.period_state, r.steady_state);
            }
            let run = predictor.run(q, q.terrain.omega_rad_s).ok()?;
            Some((run.point.transmissibility, run.point.is_unsteady()))
        })
    }
}

/// Whether a run of `q` can start from a state other than rest.
fn warm_starts(q: &Parameters) -> bool {
    q.solver.integrator == IntegratorKind::Adaptive || q.uses_air_network()
}

/// The band's metrics of the design `p`, with its ambiguous frequencies, or why a
/// run failed (the first in the band's order).
fn band_metrics(
    p: &Parameters,
    omegas: &[f64],
    cache: &RunCache,
) -> Result<BandMetrics, DesignError> {
    p.validate()
        .map_err(|e| DesignError::Invalid(e.to_string()))?;
    let qs: Vec<Parameters> = omegas.iter().map(|&w| run_parameters(p, w)).collect();
    let rest: Vec<Result<RestRun, DesignError>> =
        qs.par_iter().map(|q| cache.run_from_rest(q)).collect();
    let rest: Vec<RestRun> = rest.into_iter().collect::<Result<_, _>>()?;
    let t: Vec<f64> = rest.iter().map(|r| r.transmissibility).collect();
    let mut m = BandMetrics::of(omegas, &t);
    // The lower neighbours of each frequency: the next lower distinct ones.
    let mut up: Vec<usize> = (0..omegas.len()).collect();
    up.sort_by(|&a, &b| omegas[a].total_cmp(&omegas[b]));
    let lower = |i: usize| -> Vec<usize> {
        let mut below: Vec<usize> = up
            .iter()
            .copied()
            .filter(|&k| omegas[k] < omegas[i])
            .collect();
        below.dedup_by(|a, b| omegas[*a] == omegas[*b]);
        below.into_iter().rev().take(2).collect()
    };
    let ambiguous: Vec<bool> = (0..omegas.len())
        .into_par_iter()
        .map(|i| {
            if rest[i].unsteady {
                return true;
            }
            let below = lower(i);
            if below.is_empty() || !warm_starts(&qs[i]) {
                return false;
            }
            let from: Vec<(&Parameters, &RestRun)> =
                below.iter().map(|&k| (&qs[k], &rest[k])).collect();
            match cache.warm(&qs[i], &from) {
                Some((t_warm, unsteady)) => unsteady || responses_differ(t[i], t_warm),
                None => false,
            }
        })
        .collect();
    m.ambiguous_omegas_rad_s = omegas
        .iter()
        .zip(ambiguous)
        .filter_map(|(w, a)| a.then_some(*w))
        .collect();
    Ok(m)
}

/// The metrics of the design `p` the study asks for: the band's runs (two per
/// frequency, in parallel) and the road's ride (one run), or why one failed.
pub(super) fn design_metrics(
    (band, road): (bool, bool),
    omegas: &[f64],
    profile: Option<&Profile>,
    p: &Parameters,
    cache: &RunCache,
) -> Result<BandMetrics, DesignError> {
    let mut m = if band {
        band_metrics(p, omegas, cache)?
    } else {
        BandMetrics::road_only()
    };
    if road {
        m.road = Some(road_metrics(p, profile, cache)?);
    }
    Ok(m)
}

/// The ride of the design `p` over its road, as `airspring ride` runs it.
pub(super) fn ride_spec<'a>(p: &'a Parameters, profile: Option<&'a Profile>) -> RideSpec<'a> {
    RideSpec {
        base: p,
        profile,
        distance_m: None,
        open_diameter_m: p.orifice.open_diameter_m,
        settle_s: None,
    }
}

/// The ride of the design `p` over its road, as `airspring ride` runs it (the
/// road's distance, samples at 1 kHz, the default settle time).
fn road_metrics(
    p: &Parameters,
    profile: Option<&Profile>,
    cache: &RunCache,
) -> Result<RoadMetrics, DesignError> {
    p.validate()
        .map_err(|e| DesignError::Invalid(e.to_string()))?;
    cache.runs.fetch_add(1, Ordering::Relaxed);
    let r = ride(&ride_spec(p, profile), &[SweepCurve::Scenario])
        .map_err(|e| DesignError::Ride(e.to_string()))?;
    let m = &r[0].metrics;
    Ok(RoadMetrics {
        wk_rms_m_s2: m.comfort.body_accel_wk_rms_m_s2,
        vdv_m_s1_75: m.comfort.vdv_wk_m_s1_75,
        travel_rms_m: m.travel_rms_m,
        travel_max_m: m.travel_max_m,
        tire_load_ratio_rms: m.tire_load_ratio_rms,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wk_weighted_mean_of_a_flat_curve_is_the_curve() {
        let w = [2.0, 6.0, 20.0, 50.0];
        let m = BandMetrics::of(&w, &[0.7; 4]);
        assert!((m.wk_transmissibility - 0.7).abs() < 1e-15);
        assert_eq!(
            (m.mean_transmissibility, m.max_transmissibility),
            (0.7, 0.7)
        );
    }

    #[test]
    fn run_parameters_resolve_the_cutoff_and_simulate_the_same_run() {
        let mut p = Parameters::thesis();
        p.control.law = LawKind::ApproachCutoff;
        p.orifice.open_diameter_m = 0.0127;
        p.control.cutoff_rad_s = 8.0;
        let below = run_parameters(&p, 6.0);
        let above = run_parameters(&p, 12.0);
        assert_eq!(
            (below.control.law, above.control.law),
            (LawKind::Approach, LawKind::Passive)
        );
        let mut other = p;
        other.control.cutoff_rad_s = 7.0;
        assert_eq!(
            run_parameters(&other, 6.0),
            below,
            "one run serves both cut-offs"
        );
        let t = |q: &Parameters| simulate(q, &mut NoRecording).unwrap().transmissibility();
        let mut direct = p;
        direct.terrain.omega_rad_s = 6.0;
        assert_eq!(t(&below), t(&direct));
    }
}
