//! `airspring study accumulator`: recommendation 3, resonance against
//! accumulator volume for the air paths, beside the full-volume linear prediction.

use airspring::analysis::accumulator::{accumulator_study, StudyRow, PATHS};
use airspring::analysis::stiffness::log_frequencies;
use airspring::io::accumulator_csv;
use airspring::units::M_PER_IN;

use crate::cli::{AccumulatorArgs, ScenarioArgs};
use crate::input::{self, bad};
use crate::output::{self, Files};
use crate::plot::{self, FrequencyPlot, Role, Series};

/// The smallest and largest V_a/V_s of the study.
const RATIO_RANGE: (f64, f64) = (0.25, 32.0);
/// The driving range searched for the resonance (rad/s).
const OMEGA_RANGE: (f64, f64) = (1.0, 16.0);

pub fn accumulator(a: &AccumulatorArgs) -> anyhow::Result<()> {
    let scenario = input::load(&ScenarioArgs {
        path: a.path.clone(),
        law: None,
        orifice: a.orifice,
        omega: None,
        integrator: None,
    })?;
    let mut base = scenario.params;
    if !a.orifice.given() && base.orifice.open_diameter_m == 0.0 {
        base.orifice.open_diameter_m = 0.5 * M_PER_IN;
    }
    if !(2..=200).contains(&a.volumes) {
        return Err(bad(format!("--volumes {}: must lie in 2 … 200", a.volumes)));
    }
    if !(8..=2000).contains(&a.points) {
        return Err(bad(format!("--points {}: must lie in 8 … 2000", a.points)));
    }
    let mut files = Files::new();
    files.input_opt("PATH", a.path.as_ref())?;
    let names = [CSV, PNG, SVG].map(String::from);
    let folder = files.folder("--out", &a.out, &names)?;
    let (csv_out, png_out, svg_out) = (folder.file(CSV)?, folder.file(PNG)?, folder.file(SVG)?);
    let ratios = log_frequencies(RATIO_RANGE.0, RATIO_RANGE.1, a.volumes);
    let omegas = log_frequencies(OMEGA_RANGE.0, OMEGA_RANGE.1, a.points);
    let total = (ratios.len() * PATHS.len() * omegas.len()) as u64;
    let bar = super::progress_bar(total, "accumulator study");
    let rows = accumulator_study(&base, &ratios, &omegas, &|| bar.inc(1)).map_err(|e| match e {
        airspring::Error::InvalidParameters(e) => bad(format!("{}: {e}", scenario.source)),
        other => anyhow::anyhow!("{}: {other}", scenario.source),
    })?;
    bar.finish_and_clear();
    folder.create()?;
    csv_out.write(
        &format!("CSV, {} rows", rows.len() * (PATHS.len() + 3)),
        |w| accumulator_csv::write(&rows, w),
    )?;
    let line = |label: &str, points: Vec<(f64, f64)>, color: usize, role: Role| Series {
        label: label.to_string(),
        points,
        color: Some(color),
        role,
    };
    let mut series = vec![
        line(
            "linear, whole accumulator, with c_s",
            rows.iter()
                .map(|r| (r.volume_ratio, r.linear_full_volume_hz))
                .collect(),
            6,
            Role::Reference,
        ),
        line(
            "linear, closed spring, with c_s",
            rows.iter()
                .map(|r| (r.volume_ratio, r.linear_closed_hz))
                .collect(),
            5,
            Role::Reference,
        ),
    ];
    for (k, path) in PATHS.iter().enumerate() {
        series.push(line(
            path.label,
            rows.iter()
                .filter_map(|r| r.resonance[k].0.map(|f| (r.volume_ratio, f)))
                .collect(),
            k,
            if k == 0 {
                Role::Subject
            } else {
                Role::Compared
            },
        ));
    }
    let figure = FrequencyPlot {
        title: &format!("Resonance against accumulator volume, {}", scenario.source),
        y_desc: "resonance frequency (Hz)",
        reference_y: None,
        series: &series,
        legend_lower_left: true,
    };
    let x_desc = "accumulator volume / spring volume V_a/V_s, log scale";
    for out in [png_out, svg_out] {
        plot::log_x_plot(
            out,
            "plot of resonance against accumulator volume",
            &figure,
            x_desc,
        )?;
    }
    let text = table(&rows);
    output::stdout(|w| w.write_all(text.as_bytes()))
}

/// The files the study writes into its folder.
const CSV: &str = "accumulator.csv";
const PNG: &str = "accumulator.png";
const SVG: &str = "accumulator.svg";

fn table(rows: &[StudyRow]) -> String {
    let mut heads = vec!["V_a/V_s".to_string(), "linear (Hz)".to_string()];
    heads.extend(PATHS.iter().map(|p| format!("{} (Hz)", p.label)));
    let mut starred = false;
    let body: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            let mut cells = vec![
                format!("{:.3}", r.volume_ratio),
                format!("{:.3}", r.linear_full_volume_hz),
            ];
            for (k, (f, _)) in r.resonance.iter().enumerate() {
                // The mark column is kept for every cell, so the numbers align.
                let mark = if r.stroke_exceeded[k] {
                    starred = true;
                    "*"
                } else {
                    " "
                };
                cells.push(format!(
                    "{}{mark}",
                    f.map_or("—".to_string(), |f| format!("{f:.3}"))
                ));
            }
            cells
        })
        .collect();
    let mut s = super::text_table(&heads, &body);
    if starred {
        s.push_str("* a run of that curve left the stroke\n");
    }
    s
}
