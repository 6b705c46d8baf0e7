//! The thesis program's `output.dat` (listing `compt`, format `9(e14.7,2x)`):
//! t (s), x_s (in), a_s (ft/s²), x_t (in), a_t (ft/s²), T so far, z (ft),
//! ṁ (slug/s), p_a/p_s.

use std::io::Write;

use super::Exporter;
use crate::run::Sample;
use crate::units::{KG_PER_SLUG, M_PER_FT, M_PER_IN};

/// Writes samples as the listing's `output.dat` rows.
#[derive(Debug, Clone, Copy, Default)]
pub struct ThesisOutput;

impl ThesisOutput {
    /// One row's nine values in thesis units.
    pub fn values(s: &Sample) -> [f64; 9] {
        let ev = &s.evaluation;
        [
            s.t_s,
            s.state.sprung_displacement_m() / M_PER_IN,
            s.derivative.sprung_velocity_m_s() / M_PER_FT,
            s.state.tire_displacement_m() / M_PER_IN,
            s.derivative.tire_velocity_m_s() / M_PER_FT,
            s.transmissibility_so_far,
            ev.z_m / M_PER_FT,
            ev.mass_flow_kg_s / KG_PER_SLUG,
            ev.accumulator_pressure_pa / ev.spring_pressure_pa,
        ]
    }
}

impl Exporter for ThesisOutput {
    fn row(&self, s: &Sample, out: &mut dyn Write) -> std::io::Result<()> {
        let mut line = String::with_capacity(9 * 16 + 1);
        for (i, v) in Self::values(s).iter().enumerate() {
            if i > 0 {
                line.push_str("  ");
            }
            line.push_str(&fortran_e(*v, 7));
        }
        line.push('\n');
        out.write_all(line.as_bytes())
    }
}

/// Fortran `E(d+7).d` editing: ` 0.1234567E-01`, sign of zero kept (`-0.0000000E+00`).
pub fn fortran_e(v: f64, digits: usize) -> String {
    let width = digits + 7;
    if !v.is_finite() {
        return format!(
            "{:>width$}",
            if v.is_nan() {
                "NaN"
            } else if v > 0.0 {
                "Infinity"
            } else {
                "-Infinity"
            }
        );
    }
    let sign = if v.is_sign_negative() { "-" } else { "" };
    let a = v.abs();
    let (mantissa, exp) = if a == 0.0 {
        ("0".repeat(digits), 0)
    } else {
        // d.ddddd e X  →  0.dddddd E X+1
        let s = format!("{:.*e}", digits - 1, a);
        let (m, e) = s.split_once('e').expect("exponent form");
        (m.replace('.', ""), e.parse::<i32>().expect("exponent") + 1)
    };
    let exp_txt = if exp.abs() <= 99 {
        format!("E{}{:02}", if exp < 0 { '-' } else { '+' }, exp.abs())
    } else {
        format!("{}{:03}", if exp < 0 { '-' } else { '+' }, exp.abs())
    };
    format!("{:>width$}", format!("{sign}0.{mantissa}{exp_txt}"))
}

/// Parses one `output.dat` row back into nine values.
pub fn parse_row(line: &str) -> Option<[f64; 9]> {
    let mut out = [0.0; 9];
    let mut it = line.split_whitespace();
    for o in out.iter_mut() {
        *o = it.next()?.parse().ok()?;
    }
    it.next().is_none().then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_gfortran_e14_7() {
        assert_eq!(fortran_e(0.01, 7), " 0.1000000E-01");
        assert_eq!(fortran_e(-0.4285140, 7), "-0.4285140E+00");
        assert_eq!(fortran_e(12.28791, 7), " 0.1228791E+02");
        assert_eq!(fortran_e(0.0, 7), " 0.0000000E+00");
        assert_eq!(fortran_e(-0.0, 7), "-0.0000000E+00");
        assert_eq!(fortran_e(0.99999999, 7), " 0.1000000E+01");
        assert_eq!(fortran_e(3.0e-120, 7), " 0.3000000-119");
    }

    #[test]
    fn rows_parse_back() {
        let r = parse_row(" 0.1000000E-01   0.2631957E-04  -0.0000000E+00   1   2   3   4   5   6")
            .unwrap();
        assert_eq!(r[0], 0.01);
        assert_eq!(r[8], 6.0);
    }
}
