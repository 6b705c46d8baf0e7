//! The thesis's recommendation 3, quantitatively: the resonance frequency of the
//! quarter car against accumulator volume, for air paths of increasing physics,
//! beside the linear prediction with the whole accumulator connected
//! (MODEL.md "Does the spring see the accumulator?").
//!
//! For each accumulator volume and path the passive (open) car is swept in
//! driving frequency and its resonance read off the transmissibility peak
//! ([`crate::analysis::summary`]); the linear prediction is the peak of the
//! linear transmissibility with the whole volume, the sprung mass on `k` and the
//! spring's viscous `c_s` over the tire mass,
//!
//! ```text
//! T(ω) = |(k + iωc_s)/(k − m_s ω² + iωc_s)|,   peak at r = ω/ω_n = sqrt(sqrt(1 + 8ζ²) − 1)/(2ζ)
//! ```
//!
//! (the base-excitation transmissibility, e.g. Rao, *Mechanical Vibrations*, §3.6),
//! with `k(V) = n p̄ A_p A_v / V`, `ω_n = sqrt(k/m_s)`, `ζ = c_s/(2 sqrt(k m_s))`.

use std::f64::consts::TAU;

use rayon::prelude::*;

use crate::analysis::summary::summarize;
use crate::params::{FlowModelKind, HeatTransferKind, IntegratorKind, LawKind, Parameters};
use crate::physics::AirSpring;
use crate::run::{simulate, NoRecording};

/// An air path the study compares.
#[derive(Debug, Clone, Copy)]
pub struct StudyPath {
    /// Legend and CSV label.
    pub label: &'static str,
    /// The parameters that make it (from the base).
    pub make: fn(&Parameters) -> Parameters,
}

fn adaptive(p: &Parameters) -> Parameters {
    let mut q = *p;
    q.solver.integrator = IntegratorKind::Adaptive;
    q.solver.pressure_lag = None;
    q.control.law = LawKind::Passive;
    q
}

/// The paths of the study: the thesis's orifice with and without its dead band,
/// the base's pipe, and the pipe with the base's heat exchange (time-constant
/// cooling unless the base names film cooling).
pub const PATHS: [StudyPath; 4] = [
    StudyPath {
        label: "thesis orifice, dead band",
        make: |p| {
            let mut q = adaptive(p);
            q.solver.flow_model = FlowModelKind::Thesis;
            q.gas.heat_transfer = HeatTransferKind::None;
            q
        },
    },
    StudyPath {
        label: "thesis orifice, no dead band",
        make: |p| {
            let mut q = adaptive(p);
            q.solver.flow_model = FlowModelKind::Thesis;
            q.gas.heat_transfer = HeatTransferKind::None;
            q.orifice.dead_band = 0.0;
            q
        },
    },
    StudyPath {
        label: "pipe",
        make: |p| {
            let mut q = adaptive(p);
            q.solver.flow_model = FlowModelKind::Pipe;
            q.gas.heat_transfer = HeatTransferKind::None;
            q.orifice.dead_band = 0.0;
            q
        },
    },
    StudyPath {
        label: "pipe, heat exchange",
        make: |p| {
            let mut q = adaptive(p);
            q.solver.flow_model = FlowModelKind::Pipe;
            if q.gas.heat_transfer == HeatTransferKind::None {
                q.gas.heat_transfer = HeatTransferKind::TimeConstant;
            }
            q.gas.polytropic_exponent = None;
            q.orifice.dead_band = 0.0;
            q
        },
    },
];

/// One accumulator volume of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyRow {
    /// V_a/V_s at the design height.
    pub volume_ratio: f64,
    /// V_a (m³).
    pub accumulator_volume_m3: f64,
    /// The linear transmissibility peak with the whole accumulator and c_s (Hz).
    pub linear_full_volume_hz: f64,
    /// The undamped natural frequency with the whole accumulator, sqrt(k/m_s)/(2π) (Hz).
    pub linear_full_volume_undamped_hz: f64,
    /// The closed spring's linear transmissibility peak with c_s (Hz).
    pub linear_closed_hz: f64,
    /// Per path (in [`PATHS`] order): the resonance (Hz) and the peak transmissibility,
    /// `None` where the grid shows no interior peak.
    pub resonance: Vec<(Option<f64>, Option<f64>)>,
    /// Per path: whether any run left the stroke.
    pub stroke_exceeded: Vec<bool>,
}

/// The study over `volume_ratios` (V_a/V_s) on the driving grid `omegas_rad_s`.
pub fn accumulator_study(
    base: &Parameters,
    volume_ratios: &[f64],
    omegas_rad_s: &[f64],
    progress: &(dyn Fn() + Sync),
) -> crate::Result<Vec<StudyRow>> {
    let spring = AirSpring::new(base);
    let v_s = spring.volume_m3(spring.design_height_m);
    let jobs: Vec<(usize, usize, usize)> = (0..volume_ratios.len())
        .flat_map(|v| {
            (0..PATHS.len()).flat_map(move |k| (0..omegas_rad_s.len()).map(move |w| (v, k, w)))
        })
        .collect();
    let results: Vec<(f64, bool)> = jobs
        .par_iter()
        .map(|&(v, k, w)| {
            let mut p = (PATHS[k].make)(base);
            p.air_spring.accumulator_volume_m3 = volume_ratios[v] * v_s;
            p.terrain.omega_rad_s = omegas_rad_s[w];
            // The thesis's 12 s run sees under three periods below 0.25 Hz: give every
            // run 40 periods to reach its steady cycle (the adaptive run stops there).
            let period = TAU / omegas_rad_s[w];
            p.run.duration_s = p.run.duration_s.max(40.0 * period);
            p.run.settle_time_s = p.run.settle_time_s.max(20.0 * period);
            p.validate()?;
            let r = simulate(&p, &mut NoRecording)?;
            progress();
            Ok((
                r.transmissibility().unwrap_or(0.0),
                r.stroke_exceeded_at_s.is_some(),
            ))
        })
        .collect::<crate::Result<_>>()?;
    let m_s = base.vehicle.sprung_mass_kg;
    let st = spring.static_state(m_s * base.vehicle.gravity_m_s2);
    let c = base.vehicle.spring_damping_n_s_m;
    let f_n = |k: f64| (k / m_s).sqrt() / TAU;
    let f_of = |k: f64| f_n(k) * linear_peak_ratio(c / (2.0 * (k * m_s).sqrt()));
    let freqs: Vec<f64> = omegas_rad_s.iter().map(|w| w / TAU).collect();
    let n_w = omegas_rad_s.len();
    Ok(volume_ratios
        .iter()
        .enumerate()
        .map(|(v, &ratio)| {
            let v_a = ratio * v_s;
            let mut resonance = Vec::new();
            let mut stroke = Vec::new();
            for k in 0..PATHS.len() {
                let first = (v * PATHS.len() + k) * n_w;
                let curve = &results[first..first + n_w];
                let t: Vec<f64> = curve.iter().map(|c| c.0).collect();
                let s = summarize(&freqs, &t);
                resonance.push((s.resonance_hz, s.peak_transmissibility));
                stroke.push(curve.iter().any(|c| c.1));
            }
            StudyRow {
                volume_ratio: ratio,
                accumulator_volume_m3: v_a,
                linear_full_volume_hz: f_of(spring.linear_stiffness_n_m(st.pressure_pa, v_s + v_a)),
                linear_full_volume_undamped_hz: f_n(
                    spring.linear_stiffness_n_m(st.pressure_pa, v_s + v_a)
                ),
                linear_closed_hz: f_of(spring.linear_stiffness_n_m(st.pressure_pa, v_s)),
                resonance,
                stroke_exceeded: stroke,
            }
        })
        .collect())
}

/// Where the base-excitation transmissibility of damping ratio ζ peaks, as a
/// fraction of the undamped natural frequency: `sqrt(sqrt(1 + 8ζ²) − 1)/(2ζ)`.
pub fn linear_peak_ratio(zeta: f64) -> f64 {
    if zeta <= 0.0 {
        return 1.0;
    }
    ((1.0 + 8.0 * zeta * zeta).sqrt() - 1.0).sqrt() / (2.0 * zeta)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_peak_ratio_is_where_the_linear_transmissibility_peaks() {
        for zeta in [0.05, 0.3, 0.67, 1.2] {
            let t = |r: f64| {
                let num = 1.0 + (2.0 * zeta * r).powi(2);
                (num / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2))).sqrt()
            };
            let r = linear_peak_ratio(zeta);
            assert!(t(r) > t(r * 1.001) && t(r) > t(r * 0.999), "ζ = {zeta}");
        }
        assert_eq!(linear_peak_ratio(0.0), 1.0);
    }
}
