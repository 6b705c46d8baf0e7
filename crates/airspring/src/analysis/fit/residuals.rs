//! One data point's configuration and what the model says there: the
//! residuals the fit's misfit sums.

use serde::Serialize;

use crate::analysis::fit_points::{DataPoint, Observation};
use crate::analysis::impulse::{simulate_impulse, Excitation, ImpulseOptions};
use crate::params::Parameters;
use crate::run::{simulate, NoRecording};

/// The parameters of one data point's configuration.
pub(super) fn point_parameters(base: &Parameters, point: &DataPoint) -> Parameters {
    let mut p = *base;
    p.control.law = point.config.law;
    let d = point.config.orifice_diameter_m;
    if !d.is_nan() {
        p.orifice.open_diameter_m = d;
    }
    match point.observation {
        Observation::Transmissibility { omega_rad_s, .. } => p.terrain.omega_rad_s = omega_rad_s,
        Observation::Stiffness { .. } => {
            // As `airspring stiffness`: the rig integrates adaptively, and opens a
            // closed scenario to 0.5 in unless the row names the orifice.
            p.solver.integrator = crate::params::IntegratorKind::Adaptive;
            p.solver.pressure_lag = None;
            if d.is_nan() && p.orifice.open_diameter_m == 0.0 {
                p.orifice.open_diameter_m = 0.5 * crate::units::M_PER_IN;
            }
        }
        Observation::Impulse { .. } => {}
    }
    p
}

/// What the model says for one data point, and how far that is from the data.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Residual {
    /// 1-based data row.
    pub row: usize,
    /// `transmissibility`, `damped_frequency_rad_s` or `damping_ratio`.
    pub quantity: &'static str,
    /// The measured value.
    pub measured: f64,
    /// The simulated value.
    pub simulated: f64,
    /// `(simulated − measured) / measured`.
    pub relative: f64,
}

fn residual(row: usize, quantity: &'static str, measured: f64, simulated: f64) -> Residual {
    Residual {
        row,
        quantity,
        measured,
        simulated,
        relative: (simulated - measured) / measured,
    }
}

pub(super) fn point_residuals(
    params: &Parameters,
    point: &DataPoint,
    impulse: &ImpulseOptions,
) -> crate::Result<Vec<Residual>> {
    let p = point_parameters(params, point);
    match point.observation {
        Observation::Transmissibility { value, .. } => {
            let report = simulate(&p, &mut NoRecording)?;
            Ok(vec![residual(
                point.row,
                "transmissibility",
                value,
                report
                    .measurement
                    .unwrap_or_default()
                    .transmissibility_maxmin,
            )])
        }
        Observation::Impulse {
            velocity_m_s,
            damped_frequency_rad_s,
            damping_ratio,
        } => {
            let opts = ImpulseOptions {
                excitation: Excitation::Velocity(velocity_m_s),
                ..*impulse
            };
            let r = simulate_impulse(&p, &opts)?.response;
            let mut out = Vec::new();
            if let Some(wd) = damped_frequency_rad_s {
                out.push(residual(
                    point.row,
                    "damped_frequency_rad_s",
                    wd,
                    r.damped_frequency_rad_s,
                ));
            }
            if let Some(z) = damping_ratio {
                out.push(residual(point.row, "damping_ratio", z, r.damping_ratio));
            }
            Ok(out)
        }
        Observation::Stiffness {
            frequency_hz,
            amplitude_m,
            stiffness_n_m,
            loss_angle_deg,
        } => {
            let settings = crate::analysis::stiffness::StiffnessSettings::new(amplitude_m);
            let k = crate::analysis::stiffness::stiffness_at(&p, &settings, frequency_hz)?;
            let mut out = vec![residual(
                point.row,
                "stiffness_n_m",
                stiffness_n_m,
                k.stiffness_n_m,
            )];
            if let Some(phi) = loss_angle_deg {
                // An angle near 0 has no scale of its own: its residual is relative to
                // max(|φ|, 1°).
                let mut r = residual(point.row, "loss_angle_deg", phi, k.loss_angle_deg);
                r.relative = (k.loss_angle_deg - phi) / phi.abs().max(1.0);
                out.push(r);
            }
            Ok(out)
        }
    }
}

/// RMS of the relative residuals.
pub(super) fn rms(r: &[Residual]) -> f64 {
    (sum_of_squares(r) / r.len() as f64).sqrt()
}

/// The misfit: the sum of the squared relative residuals.
pub(super) fn sum_of_squares(r: &[Residual]) -> f64 {
    r.iter().map(|r| r.relative * r.relative).sum()
}

/// A data point for messages: its row, configuration and what it measured.
pub(super) fn describe(p: &DataPoint) -> String {
    match p.observation {
        Observation::Transmissibility { omega_rad_s, .. } => format!(
            "data row {} ({}, ω = {omega_rad_s} rad/s)",
            p.row,
            p.config.label()
        ),
        Observation::Impulse { velocity_m_s, .. } => format!(
            "data row {} ({}, impulse {velocity_m_s} m/s)",
            p.row,
            p.config.label()
        ),
        Observation::Stiffness {
            frequency_hz,
            amplitude_m,
            ..
        } => format!(
            "data row {} ({}, rig {frequency_hz} Hz, X = {amplitude_m} m)",
            p.row,
            p.config.label()
        ),
    }
}
