//! Thesis mode against the golden runs of the reconstructed thesis program
//! (`data/golden/`, copied from `shared/data/golden`; its README says what they are).
//!
//! Every `output.dat` value must agree to the file's print precision (7
//! significant digits; we allow 2 units of the last digit for rounding of
//! differently-ordered sums), and the printed transmissibilities and response
//! frequencies to 1e-9 relative.

mod common;

use airspring::io::thesis_input;
use airspring::io::thesis_output::{parse_row, ThesisOutput};
use airspring::params::LawKind;
use airspring::run::{simulate, Sample};
use common::rel;

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/golden");

struct Golden {
    rows: Vec<[f64; 9]>,
    trans_final: f64,
    trans_maxmin: f64,
    last_mass_freq_hz: f64,
    last_tire_freq_hz: f64,
}

fn read(name: &str) -> Golden {
    let out = std::fs::read_to_string(format!("{DIR}/{name}.output.dat")).unwrap();
    let rows = out
        .lines()
        .map(|l| parse_row(l).expect("golden row"))
        .collect();
    let stdout = std::fs::read_to_string(format!("{DIR}/{name}.stdout.txt")).unwrap();
    let value = |key: &str| -> f64 {
        let line = stdout.lines().rev().find(|l| l.contains(key)).expect(key);
        let after = line.split('=').nth(1).unwrap();
        after.split_whitespace().next().unwrap().parse().unwrap()
    };
    Golden {
        rows,
        trans_final: value("TRANS_FINAL"),
        trans_maxmin: value("TRANS_MAXMIN"),
        last_mass_freq_hz: value("mass freq"),
        last_tire_freq_hz: value("tire freq"),
    }
}

fn check(name: &str, law: LawKind) {
    let gold = read(name);
    let text = std::fs::read_to_string(format!("{DIR}/{name}.input.dat")).unwrap();
    let mut p = thesis_input::parse(&text).unwrap().to_parameters();
    p.control.law = law;
    let mut samples: Vec<Sample> = Vec::new();
    let r = simulate(&p, &mut samples).unwrap();
    assert_eq!(samples.len(), gold.rows.len(), "{name}: row count");
    for (k, (s, g)) in samples.iter().zip(&gold.rows).enumerate() {
        let mine = ThesisOutput::values(s);
        for c in 0..9 {
            // Two units in the 7th significant digit of the printed value; a printed 0
            // (no flow, T before 7 s) must be 0 to round-off.
            let tol = if g[c] == 0.0 {
                1e-12
            } else {
                2.0 * 10f64.powf(g[c].abs().log10().floor() + 1.0 - 7.0)
            };
            assert!(
                (mine[c] - g[c]).abs() <= tol,
                "{name} row {k} column {c}: {} vs golden {} (tolerance {tol:e})",
                mine[c],
                g[c]
            );
        }
    }
    let m = r.measurement.expect("a sine input is measured");
    assert!(
        rel(m.transmissibility, gold.trans_final, 1e-9),
        "{name}: T {} vs {}",
        m.transmissibility,
        gold.trans_final
    );
    assert!(
        rel(m.transmissibility_maxmin, gold.trans_maxmin, 1e-9),
        "{name}: maxmin"
    );
    assert!(
        rel(m.sprung_response_hz.unwrap(), gold.last_mass_freq_hz, 1e-9),
        "{name}: mass freq"
    );
    assert!(
        rel(m.tire_response_hz.unwrap(), gold.last_tire_freq_hz, 1e-9),
        "{name}: tire freq"
    );
}

#[test]
fn closed_spring_at_4_rad_s_matches_the_thesis_program() {
    check("thesis-closed-omega4", LawKind::Passive);
}

#[test]
fn law2_with_half_inch_orifice_at_6_rad_s_matches_the_thesis_program() {
    check("law2-orifice0.5in-omega6", LawKind::Approach);
}

/// The thesis output writer prints the thesis program's text, line for line.
fn identical_lines(name: &str, law: LawKind) -> (usize, usize) {
    use airspring::io::Exporter;
    let text = std::fs::read_to_string(format!("{DIR}/{name}.input.dat")).unwrap();
    let mut p = thesis_input::parse(&text).unwrap().to_parameters();
    p.control.law = law;
    let mut samples: Vec<Sample> = Vec::new();
    simulate(&p, &mut samples).unwrap();
    let mut out = Vec::new();
    ThesisOutput.write(&samples, &mut out).unwrap();
    let mine = String::from_utf8(out).unwrap();
    let gold = std::fs::read_to_string(format!("{DIR}/{name}.output.dat")).unwrap();
    assert_eq!(mine.lines().count(), gold.lines().count());
    let same = mine
        .lines()
        .zip(gold.lines())
        .filter(|(a, b)| a == b)
        .count();
    (same, gold.lines().count())
}

#[test]
fn thesis_output_text_matches_line_by_line() {
    let (same, total) = identical_lines("thesis-closed-omega4", LawKind::Passive);
    assert_eq!(
        same, total,
        "closed spring: {same} of {total} lines identical"
    );
    // Law 2 switches at the step rate; a last-digit rounding may differ on a few rows.
    let (same, total) = identical_lines("law2-orifice0.5in-omega6", LawKind::Approach);
    eprintln!("law 2: {same} of {total} lines identical");
    assert!(
        same * 100 >= total * 99,
        "law 2: only {same} of {total} lines identical"
    );
}
