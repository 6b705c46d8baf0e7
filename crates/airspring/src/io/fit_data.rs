//! Fit data: measured points to tune the model to, one a row.
//!
//! ```text
//! law,orifice_in,omega_rad_s,transmissibility
//! passive,0,4.0,1.21
//! passive,0.5,4.0,1.65
//! ```
//!
//! Required columns:
//! - `law`: the control law, as `--law` names it (`passive`, `position`, `approach`,
//!   `approach-cutoff`);
//! - `orifice_in` (inches, as the thesis gives it) or `orifice_diameter_m`: the
//!   big-orifice diameter, 0 = closed;
//! - `omega_rad_s`: the driving frequency (> 0);
//! - `transmissibility`: the settled amplitude ratio of sprung to tire mass (> 0).
//!
//! Optional columns for impulse results (a row whose `transmissibility` cell is
//! empty and which gives one or both of these is an impulse row; its
//! `omega_rad_s` is ignored and may be empty):
//! - `damped_frequency_rad_s`: the damped natural frequency of the free response;
//! - `damping_ratio`: its damping ratio from the logarithmic decrement;
//! - `impulse_velocity_m_s`: the initial sprung-mass velocity of the test
//!   (default [`DEFAULT_IMPULSE_VELOCITY_M_S`]).
//!
//! Dynamic-stiffness data (`airspring stiffness` measured on a rig) is a file
//! whose header has `stiffness_n_m`:
//!
//! ```text
//! frequency_hz,stiffness_n_m,loss_angle_deg
//! 0.5,2450,12.1
//! ```
//!
//! - `frequency_hz` (> 0), `stiffness_n_m` (|K| > 0), `loss_angle_deg` (optional
//!   cell: a row may give |K| alone);
//! - optional `amplitude_m` (default [`DEFAULT_STIFFNESS_AMPLITUDE_M`]), `law`
//!   (default passive) and `orifice_in`/`orifice_diameter_m` (default: the base
//!   parameters' open diameter, or 0.5 in if that is closed, as `airspring
//!   stiffness` opens it).
//!
//! Every error names the row (1-based, the header is not a row), the line and
//! the column.

use crate::analysis::impulse::DEFAULT_IMPULSE_VELOCITY_M_S;
use crate::error::DataError;
use crate::io::table::{bad_cell, cell, optional_number, ColumnSpec, Table};
use crate::params::LawKind;
use crate::units::M_PER_IN;

const LAW: ColumnSpec = ColumnSpec {
    quantity: "law",
    names: &[("law", 1.0)],
};
const ORIFICE: ColumnSpec = ColumnSpec {
    quantity: "orifice diameter",
    names: &[("orifice_in", M_PER_IN), ("orifice_diameter_m", 1.0)],
};
const OMEGA: ColumnSpec = ColumnSpec {
    quantity: "driving frequency",
    names: &[("omega_rad_s", 1.0)],
};
const TRANSMISSIBILITY: ColumnSpec = ColumnSpec {
    quantity: "transmissibility",
    names: &[("transmissibility", 1.0)],
};
const DAMPED_FREQUENCY: ColumnSpec = ColumnSpec {
    quantity: "damped natural frequency",
    names: &[("damped_frequency_rad_s", 1.0)],
};
const DAMPING_RATIO: ColumnSpec = ColumnSpec {
    quantity: "damping ratio",
    names: &[("damping_ratio", 1.0)],
};
const IMPULSE_VELOCITY: ColumnSpec = ColumnSpec {
    quantity: "impulse velocity",
    names: &[("impulse_velocity_m_s", 1.0)],
};

const FREQUENCY: ColumnSpec = ColumnSpec {
    quantity: "frequency",
    names: &[("frequency_hz", 1.0)],
};
const STIFFNESS: ColumnSpec = ColumnSpec {
    quantity: "dynamic stiffness",
    names: &[("stiffness_n_m", 1.0)],
};
const LOSS_ANGLE: ColumnSpec = ColumnSpec {
    quantity: "loss angle",
    names: &[("loss_angle_deg", 1.0)],
};
const AMPLITUDE: ColumnSpec = ColumnSpec {
    quantity: "amplitude",
    names: &[("amplitude_m", 1.0)],
};

/// The rig amplitude of stiffness rows without an `amplitude_m` (m).
pub const DEFAULT_STIFFNESS_AMPLITUDE_M: f64 = 0.001;

/// The columns fit data needs, for messages.
pub const FIT_DATA_COLUMNS: &str =
    "law, orifice_in|orifice_diameter_m, omega_rad_s, transmissibility";

pub use crate::analysis::fit_points::{Configuration, DataPoint, FitData, Observation};

impl FitData {
    /// Parses fit data (see the module documentation).
    pub fn parse(text: &str) -> Result<Self, DataError> {
        let table = Table::parse(text, FIT_DATA_COLUMNS)?;
        if table.find(&STIFFNESS)?.is_some() {
            return Self::parse_stiffness(&table);
        }
        let law_col = table.column(&LAW)?;
        let orifice_col = table.column(&ORIFICE)?;
        let omega_col = table.column(&OMEGA)?;
        let t_col = table.column(&TRANSMISSIBILITY)?;
        let wd_col = table.find(&DAMPED_FREQUENCY)?;
        let zeta_col = table.find(&DAMPING_RATIO)?;
        let v_col = table.find(&IMPULSE_VELOCITY)?;
        let mut points = Vec::with_capacity(table.rows.len());
        for (i, (line, cells)) in table.rows.iter().enumerate() {
            let (row, line) = (i + 1, *line);
            let law_text = cell(cells, &law_col);
            let law = LawKind::from_name(law_text).ok_or_else(|| {
                bad_cell(
                    row,
                    line,
                    &law_col,
                    law_text,
                    "unknown law (passive, position, approach, approach-cutoff)",
                )
            })?;
            let orifice = optional_number(row, line, cells, &orifice_col)?.ok_or_else(|| {
                bad_cell(
                    row,
                    line,
                    &orifice_col,
                    "",
                    "empty cell, a diameter ≥ 0 is needed (0 = closed)",
                )
            })?;
            if orifice < 0.0 {
                return Err(bad_cell(
                    row,
                    line,
                    &orifice_col,
                    cell(cells, &orifice_col),
                    "the orifice diameter must be ≥ 0 (0 = closed)",
                ));
            }
            let config = Configuration {
                law,
                orifice_diameter_m: orifice,
            };
            let positive =
                |col: &crate::io::table::Column, what: &str| -> Result<Option<f64>, DataError> {
                    match optional_number(row, line, cells, col)? {
                        Some(v) if v <= 0.0 => Err(bad_cell(
                            row,
                            line,
                            col,
                            cell(cells, col),
                            &format!("{what} must be > 0"),
                        )),
                        other => Ok(other),
                    }
                };
            let value = positive(&t_col, "the transmissibility")?;
            let observation = if let Some(value) = value {
                let omega = positive(&omega_col, "the driving frequency")?.ok_or_else(|| {
                    bad_cell(
                        row,
                        line,
                        &omega_col,
                        "",
                        "empty cell, a driving frequency > 0 is needed",
                    )
                })?;
                Observation::Transmissibility {
                    omega_rad_s: omega,
                    value,
                }
            } else {
                let wd = match &wd_col {
                    Some(c) => positive(c, "the damped frequency")?,
                    None => None,
                };
                let zeta = match &zeta_col {
                    Some(c) => positive(c, "the damping ratio")?,
                    None => None,
                };
                if let (Some(z), Some(c)) = (zeta, &zeta_col) {
                    if z >= 1.0 {
                        return Err(bad_cell(
                            row,
                            line,
                            c,
                            cell(cells, c),
                            "an oscillating free response has a damping ratio < 1",
                        ));
                    }
                }
                if wd.is_none() && zeta.is_none() {
                    return Err(bad_cell(
                        row,
                        line,
                        &t_col,
                        "",
                        "empty cell: a row needs a transmissibility, or impulse results (damped_frequency_rad_s, damping_ratio)",
                    ));
                }
                let velocity = match &v_col {
                    Some(c) => optional_number(row, line, cells, c)?,
                    None => None,
                }
                .unwrap_or(DEFAULT_IMPULSE_VELOCITY_M_S);
                if velocity == 0.0 {
                    let c = v_col
                        .as_ref()
                        .expect("a zero velocity came from the column");
                    return Err(bad_cell(
                        row,
                        line,
                        c,
                        cell(cells, c),
                        "the impulse velocity must not be 0",
                    ));
                }
                Observation::Impulse {
                    velocity_m_s: velocity,
                    damped_frequency_rad_s: wd,
                    damping_ratio: zeta,
                }
            };
            points.push(DataPoint {
                row,
                line,
                config,
                observation,
            });
        }
        Ok(Self { points })
    }

    fn parse_stiffness(table: &Table) -> Result<Self, DataError> {
        let f_col = table.column(&FREQUENCY)?;
        let k_col = table.column(&STIFFNESS)?;
        let phi_col = table.find(&LOSS_ANGLE)?;
        let x_col = table.find(&AMPLITUDE)?;
        let law_col = table.find(&LAW)?;
        let orifice_col = table.find(&ORIFICE)?;
        let mut points = Vec::with_capacity(table.rows.len());
        for (i, (line, cells)) in table.rows.iter().enumerate() {
            let (row, line) = (i + 1, *line);
            let positive = |col: &crate::io::table::Column, what: &str| -> Result<f64, DataError> {
                match optional_number(row, line, cells, col)? {
                    Some(v) if v > 0.0 => Ok(v),
                    _ => Err(bad_cell(
                        row,
                        line,
                        col,
                        cell(cells, col),
                        &format!("{what} must be a number > 0"),
                    )),
                }
            };
            let frequency_hz = positive(&f_col, "the frequency")?;
            let stiffness_n_m = positive(&k_col, "the dynamic stiffness")?;
            let loss_angle_deg = match &phi_col {
                Some(c) => optional_number(row, line, cells, c)?,
                None => None,
            };
            let amplitude_m = match &x_col {
                Some(c) => positive(c, "the amplitude")?,
                None => DEFAULT_STIFFNESS_AMPLITUDE_M,
            };
            let law = match &law_col {
                Some(c) => {
                    let t = cell(cells, c);
                    LawKind::from_name(t).ok_or_else(|| {
                        bad_cell(
                            row,
                            line,
                            c,
                            t,
                            "unknown law (passive, position, approach, approach-cutoff)",
                        )
                    })?
                }
                None => LawKind::Passive,
            };
            let orifice_diameter_m = match &orifice_col {
                Some(c) => match optional_number(row, line, cells, c)? {
                    Some(d) if d >= 0.0 => d,
                    _ => {
                        return Err(bad_cell(
                            row,
                            line,
                            c,
                            cell(cells, c),
                            "the orifice diameter must be a number ≥ 0 (0 = closed)",
                        ))
                    }
                },
                None => f64::NAN,
            };
            points.push(DataPoint {
                row,
                line,
                config: Configuration {
                    law,
                    orifice_diameter_m,
                },
                observation: Observation::Stiffness {
                    frequency_hz,
                    amplitude_m,
                    stiffness_n_m,
                    loss_angle_deg,
                },
            });
        }
        Ok(Self { points })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "law,orifice_in,omega_rad_s,transmissibility\n";

    #[test]
    fn rows_in_inches_and_metres() {
        let d = FitData::parse(&format!("{HEADER}passive,0,4,1.2\npassive,0.5,6,1.5\n")).unwrap();
        assert_eq!(d.points.len(), 2);
        assert_eq!(d.configurations().len(), 2);
        assert!((d.points[1].config.orifice_diameter_m - 0.0127).abs() < 1e-15);
        let d = FitData::parse(
            "law,orifice_diameter_m,omega_rad_s,transmissibility\napproach,0.01,4,1.2\n",
        )
        .unwrap();
        assert_eq!(d.points[0].config.law, LawKind::Approach);
    }

    #[test]
    fn impulse_rows() {
        let text =
            "law,orifice_in,omega_rad_s,transmissibility,damped_frequency_rad_s,damping_ratio\n\
                    passive,0,,,9.8,0.12\npassive,0,4,1.2,,\n";
        let d = FitData::parse(text).unwrap();
        assert!(
            matches!(d.points[0].observation, Observation::Impulse { damping_ratio: Some(z), .. } if z == 0.12)
        );
        assert_eq!(d.values(), 3);
    }

    #[test]
    fn stiffness_rows() {
        let d =
            FitData::parse("frequency_hz,stiffness_n_m,loss_angle_deg\n0.5,2450,12.1\n2,4000,\n")
                .unwrap();
        assert_eq!(d.values(), 3);
        assert!(matches!(
            d.points[0].observation,
            Observation::Stiffness { frequency_hz, stiffness_n_m, loss_angle_deg: Some(a), amplitude_m }
                if frequency_hz == 0.5 && stiffness_n_m == 2450.0 && a == 12.1 && amplitude_m == DEFAULT_STIFFNESS_AMPLITUDE_M
        ));
        assert!(d.points[0].config.orifice_diameter_m.is_nan());
        let e = FitData::parse("frequency_hz,stiffness_n_m\n0.5,-1\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("stiffness_n_m") && e.contains("> 0"), "{e}");
        let e = FitData::parse("stiffness_n_m,loss_angle_deg\n1,1\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("frequency_hz"), "{e}");
    }

    #[test]
    fn every_bad_value_is_named() {
        let cases = [
            ("", "empty"),
            (
                "law,orifice_in,transmissibility\npassive,0,1\n",
                "missing column `omega_rad_s`",
            ),
            (
                "law,omega_rad_s,transmissibility\npassive,1,1\n",
                "orifice_in|orifice_diameter_m",
            ),
            (
                &format!("{HEADER}passive,0,4,1\npassive,0,abc,1\n"),
                "row 2 (line 3), column `omega_rad_s`: not a number: \"abc\"",
            ),
            (
                &format!("{HEADER}passive,0,-4,1\n"),
                "row 1 (line 2), column `omega_rad_s`: the driving frequency must be > 0",
            ),
            (&format!("{HEADER}passive,0,0,1\n"), "must be > 0"),
            (
                &format!("{HEADER}passive,0,4,0\n"),
                "the transmissibility must be > 0",
            ),
            (&format!("{HEADER}lawful,0,4,1\n"), "unknown law"),
            (&format!("{HEADER}passive,-1,4,1\n"), "must be ≥ 0"),
            (
                &format!("{HEADER}passive,0,4,\n"),
                "needs a transmissibility",
            ),
            (HEADER, "no data rows"),
        ];
        for (text, want) in cases {
            let e = FitData::parse(text).unwrap_err().to_string();
            assert!(e.contains(want), "{text:?}: {e}");
        }
    }
}
