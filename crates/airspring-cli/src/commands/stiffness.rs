//! `airspring stiffness`: the spring's dynamic stiffness on a displacement-driven
//! rig, |K|, loss angle and energy per cycle against frequency.

use std::path::{Path, PathBuf};

use airspring::analysis::stiffness::{
    check_frequency, check_setup, stiffness_curve_with, stiffness_frequencies, StiffnessPoint,
    StiffnessSettings,
};
use airspring::io::stiffness_csv;
use airspring::units::M_PER_IN;
use airspring::Error;
use serde_json::json;

use crate::cli::StiffnessArgs;
use crate::input::{self, bad};
use crate::output::{self, note, Files};
use crate::plot::{self, FrequencyPlot, Role, Series};

pub fn run(a: &StiffnessArgs) -> anyhow::Result<()> {
    // The rig integrates adaptively whatever the scenario's integrator.
    let scenario = input::load_adaptive(a.path.as_ref(), a.law, a.orifice_in)?;
    let mut p = scenario.params;
    if a.orifice_in.is_none() && p.orifice.open_diameter_m == 0.0 {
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
        let series = |f: fn(&StiffnessPoint) -> f64| {
            [Series {
                label: label.clone(),
                points: points.iter().map(|p| (p.frequency_hz, f(p))).collect(),
                color: None,
                role: Role::Subject,
            }]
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
        let phi = series(|p| p.loss_angle_deg);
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
    if a.json {
        let col = |f: fn(&StiffnessPoint) -> f64| points.iter().map(f).collect::<Vec<_>>();
        let v = json!({
            "frequency_hz": col(|p| p.frequency_hz),
            "stiffness_n_m": col(|p| p.stiffness_n_m),
            "loss_angle_deg": col(|p| p.loss_angle_deg),
            "energy_per_cycle_j": col(|p| p.energy_per_cycle_j),
            "amplitude_m": a.amplitude,
            "static_height_m": height,
            "flow_model": p.solver.flow_model.name(),
            "law": p.control.law.name(),
            "open_diameter_m": p.orifice.open_diameter_m,
            "viscous_damping": "excluded: the car's c_s acts on the masses, not in the rig's force",
        });
        crate::finite::json(&v, &[])?;
        let text = serde_json::to_string_pretty(&v)?;
        output::stdout(|w| writeln!(w, "{text}"))
    } else if csv_out.is_none() {
        output::stdout(|w| stiffness_csv::write(&points, w))
    } else {
        Ok(())
    }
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
