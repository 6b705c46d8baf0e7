//! `airspring orbits`: the periodic orbit followed in driving frequency, with its
//! Floquet multipliers, period doublings and folds ([`airspring::analysis::orbits`]).

use airspring::analysis::orbits::{follow_orbits, Branch, Diagram, OrbitError, ShootingOptions};
use airspring::limits::MAX_GRID_POINTS;
use airspring::params::TerrainKind;
use airspring::units::M_PER_IN;

use crate::cli::OrbitsArgs;
use crate::input::{self, bad};
use crate::output::{self, Files};
use crate::plot::{self, FrequencyPlot, Role, Series};
use crate::road_args;

pub fn run(a: &OrbitsArgs) -> anyhow::Result<()> {
    // Orbits are of the adaptive hybrid model, whatever the scenario integrates with.
    let mut scenario = input::load_adaptive(a.path.as_ref(), a.law, a.orifice)?;
    let changes = road_args::apply(&mut scenario.params, &a.road)?;
    let mut p = scenario.params;
    if !a.orifice.given() && p.orifice.open_diameter_m == 0.0 {
        p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    }
    if p.terrain.kind != TerrainKind::Sine {
        let from = match &a.road.road {
            Some(spec) => format!("--road {spec}"),
            None => format!(
                "{}: terrain.kind = {}",
                scenario.source,
                p.terrain.kind.name()
            ),
        };
        return Err(bad(format!(
            "{from}: periodic orbits need a periodic input (the sine road); this road has no driving period"
        )));
    }
    if !(a.from.is_finite() && a.from > 0.0) {
        return Err(bad(format!(
            "--from {}: the lowest driving frequency must be a number > 0 (rad/s)",
            a.from
        )));
    }
    if !(a.to.is_finite() && a.to > a.from) {
        return Err(bad(format!(
            "--to {}: the highest driving frequency must be a number above --from {} (rad/s)",
            a.to, a.from
        )));
    }
    if a.points < 2 || a.points > MAX_GRID_POINTS {
        return Err(bad(format!(
            "--points {}: must lie in 2 … {MAX_GRID_POINTS}",
            a.points
        )));
    }
    p.terrain.omega_rad_s = a.to;
    road_args::validate(&p, &scenario.source.to_string(), &changes)?;
    let mut files = Files::new();
    files.input_opt("PATH", a.path.as_ref())?;
    if let Some(pl) = &a.plot {
        plot::format_of("--plot", pl)?;
    }
    let plot_out = files.output_opt("--plot", a.plot.as_ref())?;
    let omegas: Vec<f64> = (0..a.points)
        .map(|i| a.from + (a.to - a.from) * i as f64 / (a.points - 1) as f64)
        .collect();
    let bar = super::progress_bar(a.points as u64, "orbits");
    let diagram = follow_orbits(&p, &omegas, &ShootingOptions::default(), &|_| bar.inc(1))
        .map_err(|e: OrbitError| {
            if e.is_bad_input() {
                bad(format!("{}: {e}", scenario.source))
            } else {
                anyhow::anyhow!("{}: {e}", scenario.source)
            }
        })?;
    bar.finish_and_clear();
    // No non-finite number in the report (exit 1, named), before any file.
    crate::finite::json(&serde_json::to_value(&diagram)?, &[])?;
    if let Some(out) = &plot_out {
        let law = p.control.law.name();
        let d_in = p.orifice.open_diameter_m / M_PER_IN;
        let title = |what: &str| format!("{what}, {law} law, {d_in:.3} in");
        let t = series(&diagram.branches, |o| o.transmissibility);
        let amp = series(&diagram.branches, |o| o.sprung_amplitude_m * 1e3);
        plot::stacked_log_x_plot(
            out,
            "bifurcation diagram",
            &[
                FrequencyPlot {
                    title: &title("Periodic orbits"),
                    y_desc: "T = range x_s / range x_t",
                    reference_y: Some(1.0),
                    series: &t,
                    legend_lower_left: false,
                },
                FrequencyPlot {
                    title: &title("Body amplitude; stable solid, unstable dashed"),
                    y_desc: "body amplitude (mm)",
                    reference_y: None,
                    series: &amp,
                    legend_lower_left: false,
                },
            ],
            "driving frequency f (Hz), log scale",
        )?;
    }
    if a.json {
        let text = serde_json::to_string_pretty(&diagram)?;
        output::stdout(|w| writeln!(w, "{text}"))
    } else {
        let text = table(&diagram);
        output::stdout(|w| write!(w, "{text}"))
    }
}

/// One line per run of equal stability along each branch (sharing its end points,
/// so the branch is drawn unbroken): stable solid, unstable dashed, one colour a branch.
fn series(branches: &[Branch], y: fn(&airspring::analysis::orbits::Orbit) -> f64) -> Vec<Series> {
    let mut out = Vec::new();
    for (bi, b) in branches.iter().enumerate() {
        let mut start = 0;
        while start < b.points.len() {
            let stable = b.points[start].stable;
            let mut end = start;
            while end + 1 < b.points.len() && b.points[end + 1].stable == stable {
                end += 1;
            }
            let last = (end + 1).min(b.points.len() - 1);
            out.push(Series {
                label: format!(
                    "period {} branch {}, {}",
                    b.period_multiple,
                    bi + 1,
                    if stable { "stable" } else { "unstable" }
                ),
                points: b.points[start..=last]
                    .iter()
                    .map(|o| (o.frequency_hz, y(o)))
                    .collect(),
                color: Some(bi),
                role: if stable {
                    Role::Compared
                } else {
                    Role::Reference
                },
            });
            start = end + 1;
        }
    }
    out
}

fn table(d: &Diagram) -> String {
    let heads: Vec<String> = [
        "branch",
        "period_multiple",
        "omega_rad_s",
        "period_s",
        "transmissibility",
        "sprung_amplitude_m",
        "largest_multiplier_modulus",
        "stable",
    ]
    .map(String::from)
    .to_vec();
    let mut rows = Vec::new();
    for (bi, b) in d.branches.iter().enumerate() {
        for o in &b.points {
            rows.push(vec![
                (bi + 1).to_string(),
                b.period_multiple.to_string(),
                format!("{:.4}", o.omega_rad_s),
                format!("{:.5}", o.period_s),
                format!("{:.4}", o.transmissibility),
                format!("{:.5}", o.sprung_amplitude_m),
                format!("{:.4}", o.multipliers.first().map_or(0.0, |m| m.modulus)),
                o.stable.to_string(),
            ]);
        }
    }
    let mut s = super::text_table(&heads, &rows);
    if d.bifurcations.is_empty() {
        s.push_str("\nno period doubling or fold in the range\n");
    }
    for b in &d.bifurcations {
        let kind = serde_json::to_value(b.kind)
            .ok()
            .and_then(|v| v.as_str().map(String::from))
            .unwrap_or_default();
        s.push_str(&format!(
            "\n{kind} at ω = {:.4} rad/s (multiplier {:.4})",
            b.omega_rad_s, b.multiplier
        ));
    }
    if !d.bifurcations.is_empty() {
        s.push('\n');
    }
    s
}
