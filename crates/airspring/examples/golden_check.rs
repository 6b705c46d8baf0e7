//! Compares thesis mode with the golden runs (development aid).
use airspring::control::LawKind;
use airspring::io::{
    thesis_input,
    thesis_output::{parse_row, ThesisOutput},
};
use airspring::simulation::{simulate, Sample};

fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or("../shared/data/golden".into());
    for (name, law) in [
        ("thesis-closed-omega4", LawKind::Passive),
        ("law2-orifice0.5in-omega6", LawKind::Approach),
    ] {
        let text = std::fs::read_to_string(format!("{dir}/{name}.input.dat")).unwrap();
        let mut p = thesis_input::parse(&text).unwrap().to_parameters();
        p.control.law = law;
        let mut rows: Vec<Sample> = Vec::new();
        let rep = simulate(&p, &mut rows).unwrap();
        let gold = std::fs::read_to_string(format!("{dir}/{name}.output.dat")).unwrap();
        let gold: Vec<[f64; 9]> = gold.lines().map(|l| parse_row(l).unwrap()).collect();
        println!("{name}: rows {} vs gold {}", rows.len(), gold.len());
        let mut worst = [0.0f64; 9];
        for (k, (s, g)) in rows.iter().zip(gold.iter()).enumerate() {
            let r = ThesisOutput::row(s);
            if std::env::var("SHOW").is_ok()
                && ((r[5] - g[5]).abs() > 1e-7
                    || (r[8] - g[8]).abs() > 1e-7
                    || (r[2] - g[2]).abs() > 1e-6)
            {
                println!("row {k}: mine {:?}\n        gold {:?}", r, g);
            }
            for i in 0..9 {
                let scale = gold
                    .iter()
                    .map(|g| g[i].abs())
                    .fold(0.0, f64::max)
                    .max(1e-30);
                worst[i] = worst[i].max((r[i] - g[i]).abs() / scale);
            }
        }
        println!(
            "  worst rel-to-max errors per column: {:?}",
            worst.iter().map(|w| format!("{w:.1e}")).collect::<Vec<_>>()
        );
        println!(
            "  {:?} maxmin {:.15} T {:.15}",
            rep.measurement.sprung_response_hz,
            rep.measurement.transmissibility_maxmin,
            rep.measurement.transmissibility
        );
        println!(
            "{}",
            std::fs::read_to_string(format!("{dir}/{name}.stdout.txt")).unwrap()
        );
    }
}
#[allow(dead_code)]
fn unused() {}
