//! `airspring stiffness`: the spring's dynamic stiffness on a displacement-driven
//! rig, |K|, loss angle and energy per cycle against frequency.

use std::path::{Path, PathBuf};

use airspring::analysis::stiffness::{
    check_frequency, check_setup, stiffness_curve_with, stiffness_frequencies, StiffnessPoint,
    StiffnessSettings,
};
use airspring::io::stiffness_csv;
use airspring::table::{Cell, ResultTable};
use airspring::units::M_PER_IN;
use airspring::Error;
use serde_json::json;

use crate::cli::StiffnessArgs;
use crate::input::{self, bad};
use crate::output::{self, note, Files};
use crate::plot::{self, FrequencyPlot, Role, Series};

pub fn run(a: &StiffnessArgs) -> anyhow::Result<()> {
    // The rig integrates adaptively whatever the scenario's integrator.
    let scenario = input::load_adaptive(a.path.as_ref(), a.law, a.orifice)?;
    let mut p = scenario.params;
    if !a.orifice.given() && p.orifice.open_diameter_m == 0.0 {
        p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    }
    for (flag, v) in [("--from", a.from), ("--to", a.to)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(bad(format!(
                "{flag} {v}: the frequency must be a number > 0 (Hz)"
            )));
        }
    }
    if a.to < a.from {
        return Err(bad(format!(
            "--to {}: must not be below --from {}",
            a.to, a.from
        )));
    }
    let mut settings = StiffnessSettings::new(a.amplitude);
    settings.static_height_m = a.static_height;
    let height =
        check_setup(&p, &settings).map_err(|e| bad(format!("{}: {e}", scenario.source)))?;
    // The lowest frequency is the slowest; the highest is checked too (it may be
    // the only one).
    for (flag, v) in [("--from", a.from), ("--to", a.to)] {
        check_frequency(&p, &settings, v).map_err(|e| bad(format!("{flag} {v}: {e}")))?;
    }
    let freqs = stiffness_frequencies(a.from, a.to, a.points)
        .map_err(|e| bad(format!("--points {}: {e}", a.points)))?;
    let mut files = Files::new();
    files.input_opt("PATH", a.path.as_ref())?;
    let csv_out = files.output_opt("--out", a.out.as_ref())?;
    if let Some(pl) = &a.plot {
        plot::format_of("--plot", pl)?;
    }
    let plot_out = files.output_opt("--plot", a.plot.as_ref())?;
    let loss_out = match &a.plot {
        Some(pl) => Some(files.output("--plot", &sibling(pl, "-loss-angle"))?),
        None => None,
    };
    let bar = super::progress_bar(freqs.len() as u64, "dynamic stiffness");
    let points = stiffness_curve_with(&p, &settings, &freqs, &|| bar.inc(1));
    bar.finish_and_clear();
    let points = points.map_err(|e| match e {
        Error::Stiffness(e) => bad(format!("{}: {e}", scenario.source)),
        other => anyhow::anyhow!("{}: {other}", scenario.source),
    })?;
    for pt in points.iter().filter(|p| !p.steady) {
        note!(
            "warning: at {} Hz the response was not steady after {} cycles; its numbers are the last cycle's",
            pt.frequency_hz,
            pt.cycles
        );
    }
    // Files first: a closed stdout (`| head`) must not cost the user a file.
    if let Some(out) = &csv_out {
        out.write(&format!("CSV, {} rows", points.len()), |w| {
            stiffness_csv::write(&points, w)
        })?;
    }
    if let (Some(k_out), Some(phi_out)) = (&plot_out, &loss_out) {
        let label = format!(
            "{} ({}), X = {} m",
            p.solver.flow_model.name(),
            p.control.law.name(),
            a.amplitude
        );
        // The line through the computed points, and the points themselves: a log grid
        // of few points draws straight segments across a resonance.
        let series = |f: fn(&StiffnessPoint) -> f64| {
            let xy: Vec<(f64, f64)> = points.iter().map(|p| (p.frequency_hz, f(p))).collect();
            vec![
                Series {
                    label: label.clone(),
                    points: xy.clone(),
                    color: Some(0),
                    role: Role::Subject,
                },
                Series {
                    label: String::new(),
                    points: xy,
                    color: Some(0),
                    role: Role::Points,
                },
            ]
        };
        let k = series(|p| p.stiffness_n_m);
        plot::log_x_plot(
            k_out,
            "plot of dynamic stiffness against frequency",
            &FrequencyPlot {
                title: &format!("Dynamic stiffness, {}", scenario.source),
                y_desc: "dynamic stiffness |K| (N/m)",
                reference_y: None,
                series: &k,
                legend_lower_left: false,
            },
            "frequency f (Hz), log scale",
        )?;
        let mut phi = series(|p| p.loss_angle_deg);
        if points.iter().any(|p| p.loss_angle_deg > 90.0) {
            phi.push(Series {
                label: "90°: above, the path's air column is past its resonance (|K| cos φ < 0)"
                    .to_string(),
                points: vec![(a.from, 90.0), (a.to, 90.0)],
                color: Some(3),
                role: Role::Reference,
            });
        }
        plot::log_x_plot(
            phi_out,
            "plot of loss angle against frequency",
            &FrequencyPlot {
                title: &format!("Loss angle, {}", scenario.source),
                y_desc: "loss angle (degrees)",
                reference_y: None,
                series: &phi,
                legend_lower_left: false,
            },
            "frequency f (Hz), log scale",
        )?;
    }
    let table = stiffness_csv::stiffness_table(&points);
    if a.json {
        // The CSV's columns as arrays, then the curve's settings; the amplitude is
        // one for the curve, so it is a setting, not an array.
        let mut o = serde_json::Map::new();
        for (j, c) in table.columns.iter().enumerate() {
            if c.name != "amplitude_m" {
                let cells: Vec<&Cell> = table.rows.iter().map(|r| &r[j]).collect();
                o.insert(c.name.to_string(), json!(cells));
            }
        }
        let settings = json!({
            "amplitude_m": a.amplitude,
            "static_height_m": height,
            "flow_model": p.solver.flow_model.name(),
            "law": p.control.law.name(),
            "open_diameter_m": p.orifice.open_diameter_m,
            "viscous_damping": "excluded: the car's c_s acts on the masses, not in the rig's force",
        });
        if let serde_json::Value::Object(s) = settings {
            o.extend(s);
        }
        let v = serde_json::Value::Object(o);
        crate::finite::json(&v, &[])?;
        let text = serde_json::to_string_pretty(&v)?;
        output::stdout(|w| writeln!(w, "{text}"))
    } else {
        // A person reads this; the CSV (full precision) goes to --out.
        let text = text_table(&table, &p, a.amplitude, height, &scenario.source);
        output::stdout(|w| write!(w, "{text}"))
    }
}

/// The points (the stiffness table) as an aligned table with units in the heads,
/// as `ride` prints; a loss angle above 90° is starred and explained below.
fn text_table(
    table: &ResultTable,
    p: &airspring::Parameters,
    amplitude_m: f64,
    height_m: f64,
    source: &input::Source,
) -> String {
    let heads = [
        "frequency (Hz)",
        "|K| (N/m)",
        "loss angle (deg)",
        "energy per cycle (J)",
    ]
    .map(String::from);
    let mut past_resonance = false;
    let rows: Vec<Vec<String>> = (0..table.rows.len())
        .map(|i| {
            let n = |name: &str| table.number(i, name).unwrap_or(f64::NAN);
            let (frequency_hz, stiffness_n_m) = (n("frequency_hz"), n("stiffness_n_m"));
            let (loss_angle_deg, energy_per_cycle_j) =
                (n("loss_angle_deg"), n("energy_per_cycle_j"));
            let star = if loss_angle_deg > 90.0 {
                past_resonance = true;
                "*"
            } else {
                " "
            };
            // Rounding noise of a lossless spring reads as 0, not -0.00 or -4.7e-16.
            let scale_j = std::f64::consts::PI * amplitude_m * amplitude_m * stiffness_n_m;
            let energy_j = if energy_per_cycle_j.abs() < 1e-9 * scale_j.abs() {
                0.0
            } else {
                energy_per_cycle_j
            };
            let loss_deg = if loss_angle_deg.abs() < 0.005 {
                0.0
            } else {
                loss_angle_deg
            };
            vec![
                significant(frequency_hz, 4),
                format!("{stiffness_n_m:.0}"),
                format!("{loss_deg:.2}{star}"),
                significant(energy_j, 4),
            ]
        })
        .collect();
    let mut out = format!(
        "dynamic stiffness: {source}; {} ({}), orifice {:.3} in, X = {amplitude_m} m at H = {height_m:.4} m\n",
        p.solver.flow_model.name(),
        p.control.law.name(),
        p.orifice.open_diameter_m / M_PER_IN,
    );
    out.push_str(&super::text_table(&heads, &rows));
    if past_resonance {
        out.push_str(
            "* loss angle above 90°: past the resonance of the air column in the path (its \
             mass on the two volumes' air), the in-phase stiffness |K| cos(loss angle) is negative\n",
        );
    }
    out
}

/// `v` with `digits` significant digits (0.01234, 12.34, 1234; 1.234e-5 below 0.001).
fn significant(v: f64, digits: i32) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    if v.abs() < 1e-3 {
        return format!("{v:.*e}", (digits - 1) as usize);
    }
    let decimals = (digits - 1 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.decimals$}")
}

/// `k.png` → `k-loss-angle.png`.
fn sibling(path: &Path, suffix: &str) -> PathBuf {
    let stem = path.file_stem().unwrap_or_default().to_string_lossy();
    let name = match path.extension() {
        Some(e) => format!("{stem}{suffix}.{}", e.to_string_lossy()),
        None => format!("{stem}{suffix}"),
    };
    path.with_file_name(name)
}
