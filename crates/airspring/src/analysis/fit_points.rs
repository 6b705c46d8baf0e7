//! What a fit is fitted to: measured points of the rig, each a configuration
//! (control law and orifice) and what was measured there (a transmissibility, an
//! impulse test's results, a dynamic stiffness). [`crate::io::fit_data`] reads
//! them from CSV; [`crate::analysis::fit`] fits to them.

use crate::params::LawKind;
use crate::units::M_PER_IN;

/// One configuration of the rig: a control law and a big-orifice diameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Configuration {
    /// The control law.
    pub law: LawKind,
    /// Big-orifice diameter (m), 0 = closed; NaN: the base parameters' (stiffness
    /// rows without an orifice column).
    pub orifice_diameter_m: f64,
}

impl Configuration {
    /// `passive, orifice 0.500 in`, for reports and legends.
    pub fn label(&self) -> String {
        if self.orifice_diameter_m.is_nan() {
            format!("{}, the config's orifice", self.law.name())
        } else if self.orifice_diameter_m == 0.0 {
            format!("{}, closed", self.law.name())
        } else {
            format!(
                "{}, orifice {:.3} in",
                self.law.name(),
                self.orifice_diameter_m / M_PER_IN
            )
        }
    }
}

/// What a row measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Observation {
    /// A settled transmissibility at a driving frequency.
    Transmissibility {
        /// Driving frequency (rad/s).
        omega_rad_s: f64,
        /// Settled amplitude ratio.
        value: f64,
    },
    /// An impulse test's results.
    Impulse {
        /// Initial sprung-mass velocity of the test (m/s).
        velocity_m_s: f64,
        /// Damped natural frequency (rad/s), if measured.
        damped_frequency_rad_s: Option<f64>,
        /// Damping ratio, if measured.
        damping_ratio: Option<f64>,
    },
    /// A rig's dynamic stiffness at one frequency.
    Stiffness {
        /// f (Hz).
        frequency_hz: f64,
        /// The rig's amplitude X (m).
        amplitude_m: f64,
        /// |K| (N/m).
        stiffness_n_m: f64,
        /// Loss angle (degrees), if measured.
        loss_angle_deg: Option<f64>,
    },
}

/// One row of fit data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DataPoint {
    /// 1-based data row.
    pub row: usize,
    /// 1-based line in the file.
    pub line: usize,
    /// The rig's configuration.
    pub config: Configuration,
    /// What was measured.
    pub observation: Observation,
}

/// Fit data: the rows in file order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FitData {
    /// The rows.
    pub points: Vec<DataPoint>,
}

impl FitData {
    /// The configurations, in order of first appearance.
    pub fn configurations(&self) -> Vec<Configuration> {
        let mut out: Vec<Configuration> = Vec::new();
        for p in &self.points {
            if !out.contains(&p.config) {
                out.push(p.config);
            }
        }
        out
    }

    /// Number of measured values (a transmissibility counts one, an impulse row one
    /// for each result it gives).
    pub fn values(&self) -> usize {
        self.points
            .iter()
            .map(|p| match p.observation {
                Observation::Transmissibility { .. } => 1,
                Observation::Impulse {
                    damped_frequency_rad_s,
                    damping_ratio,
                    ..
                } => {
                    usize::from(damped_frequency_rad_s.is_some())
                        + usize::from(damping_ratio.is_some())
                }
                Observation::Stiffness { loss_angle_deg, .. } => {
                    1 + usize::from(loss_angle_deg.is_some())
                }
            })
            .sum()
    }
}
