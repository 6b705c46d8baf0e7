//! `airspring sweep`: transmissibility against driving frequency, for one
//! scenario or several configurations side by side, as CSV and a plot.

use airspring::analysis::continuation::{
    check_integrator, check_warm_start, hysteresis_bands, sweep_directions, Direction,
    HysteresisBand,
};
use airspring::analysis::summary::{Band, CurveSummary, SubharmonicBand};
use airspring::analysis::sweep::{
    check_configurations, sweep, Curve, FrequencyGrid, GridField, Spacing, SweepCurve, SweepError,
    SweepPoint, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::error::WarmStartError;
use airspring::io::sweep_csv;
use airspring::params::{Configuration, IntegratorKind};

use crate::cli::{ScenarioArgs, SweepArgs};
use crate::input::{self, bad, Source};
use crate::output::{self, note, Files};
use crate::plot::{self, FrequencyPlot, Role, Series};

pub fn run(a: &SweepArgs) -> anyhow::Result<()> {
    let directions: Vec<Direction> = match a.continuation.as_deref() {
        None => Vec::new(),
        Some("up") => vec![Direction::Up],
        Some("down") => vec![Direction::Down],
        _ => vec![Direction::Up, Direction::Down],
    };
    if let (Some(d), Some(i)) = (&a.continuation, a.integrator) {
        check_integrator(i).map_err(|e| warm_start_error(&e, d, None))?;
    }
    let mut scenario = input::load(&ScenarioArgs {
        path: a.path.clone(),
        law: a.law,
        orifice: a.orifice,
        omega: None,
        integrator: a.integrator,
    })?;
    if !directions.is_empty() {
        // A warm start is adaptive (the fixed-step drivers start from rest).
        scenario.params.solver.integrator = IntegratorKind::Adaptive;
        scenario.params.solver.pressure_lag = None;
    }
    if let (Some(d), true) = (&a.continuation, !directions.is_empty()) {
        check_warm_start(&scenario.params)
            .map_err(|e| warm_start_error(&e, d, Some(&scenario.source)))?;
    }
    let mut slowest = scenario.params;
    slowest.terrain.omega_rad_s = a.from;
    for w in slowest
        .check_measurable()
        .map_or(Vec::new(), |_| slowest.measurement_warnings())
    {
        eprintln!("warning: {}: at --from {}: {w}", scenario.source, a.from);
    }
    let spacing = if a.log { Spacing::Log } else { Spacing::Linear };
    let grid = FrequencyGrid::new(a.from, a.to, a.points, spacing).map_err(|e| grid_error(&e))?;
    let mut files = Files::new();
    files.input_opt("PATH", a.path.as_ref())?;
    let csv_out = files.output_opt("--out", a.out.as_ref())?;
    if let Some(p) = &a.plot {
        plot::format_of("--plot", p)?;
    }
    let plot_out = files.output_opt("--plot", a.plot.as_ref())?;
    let configurations: Vec<SweepCurve> = if a.configs.is_empty() {
        vec![SweepCurve::Scenario]
    } else {
        a.configs.iter().map(|&c| c.into()).collect()
    };
    if let Err(SweepError::Duplicate { configuration }) =
        check_configurations(&configurations, &scenario.params)
    {
        return Err(bad(format!(
            "--config {configuration} is given twice: each configuration is one curve"
        )));
    }
    let open_diameter_m = match a.orifice.open_diameter_m()? {
        Some(d_m) => d_m,
        None if scenario.params.orifice.open_diameter_m > 0.0 => {
            scenario.params.orifice.open_diameter_m
        }
        None => DEFAULT_OPEN_DIAMETER_M,
    };
    let omegas = grid.omegas_rad_s();
    let spec = SweepSpec {
        base: &scenario.params,
        open_diameter_m,
        configurations: &configurations,
        omegas_rad_s: &omegas,
    };
    let ends = [("--from", a.from), ("--to", a.to)];
    let source = scenario.source.to_string();
    let (curves, hysteresis) = if directions.is_empty() {
        (run_with_progress(&spec, &source, &ends)?, None)
    } else {
        let mut by_direction = with_progress(&spec, directions.len(), &source, &ends, |s, p| {
            sweep_directions(s, &directions, p)
        })?;
        let bands: Option<Vec<(String, Vec<HysteresisBand>)>> =
            (by_direction.len() == 2).then(|| {
                by_direction[0]
                    .iter()
                    .zip(&by_direction[1])
                    .map(|(u, d)| (u.label.clone(), hysteresis_bands(u, d)))
                    .collect()
            });
        for (curves, d) in by_direction.iter_mut().zip(&directions) {
            for c in curves.iter_mut() {
                c.label = format!("{}-{}", c.label, d.name());
                c.description = format!("{}, swept {}", c.description, d.name());
            }
        }
        (by_direction.into_iter().flatten().collect(), bands)
    };

    // Files first: a closed stdout (`| head`) must not cost the user a file.
    if let Some(out) = &csv_out {
        out.write(
            &format!(
                "CSV, {} rows",
                curves.iter().map(|c| c.points.len()).sum::<usize>()
            ),
            |w| sweep_csv::write(&curves, w),
        )?;
    }
    if let Some(out) = &plot_out {
        let mut series = transmissibility_series(&curves, None);
        if directions.len() == 2 {
            // The down-sweeps dashed; the up-sweep's points inside a hysteresis band
            // marked wide, where the two differ.
            let half = series.len() / 2;
            for s in &mut series[half..] {
                s.role = Role::Reference;
            }
            for (c, (label, bands)) in curves.iter().zip(hysteresis.iter().flatten()) {
                let inside: Vec<(f64, f64)> = c
                    .points
                    .iter()
                    .filter(|p| {
                        bands
                            .iter()
                            .any(|b| (b.from_rad_s..=b.to_rad_s).contains(&p.omega_rad_s))
                    })
                    .map(|p| (p.frequency_hz, p.transmissibility))
                    .collect();
                if !inside.is_empty() {
                    series.push(Series {
                        label: format!("{label}: up and down differ (hysteresis)"),
                        points: inside,
                        color: Some(configuration_color(c.configuration)),
                        role: Role::Subject,
                    });
                }
            }
        }
        plot::frequency_plot(
            out,
            "plot of transmissibility against frequency",
            &FrequencyPlot {
                title: &format!("Transmissibility, {}", scenario.source),
                y_desc: "transmissibility T = x_s / x_t amplitude (–)",
                reference_y: Some(1.0),
                series: &series,
                legend_lower_left: false,
            },
        )?;
    }
    for w in point_warnings(&curves) {
        eprintln!("warning: {}: {w}", scenario.source);
    }
    // The summary goes where it does not mix with the CSV.
    let mut table = summary_table(&curves);
    if let Some(h) = &hysteresis {
        table.push_str(&hysteresis_text(h));
    }
    if csv_out.is_none() {
        note!("{}", table.trim_end());
        output::stdout(|w| sweep_csv::write(&curves, w))
    } else {
        output::stdout(|w| w.write_all(table.as_bytes()))
    }
}

/// The hysteresis bands of each configuration, one line each.
fn hysteresis_text(h: &[(String, Vec<HysteresisBand>)]) -> String {
    use std::f64::consts::TAU;
    let mut s = String::new();
    for (label, bands) in h {
        if bands.is_empty() {
            s.push_str(&format!(
                "{label}: up- and down-sweep agree (no hysteresis band)\n"
            ));
        }
        for b in bands {
            s.push_str(&format!(
                "{label}: hysteresis band {:.4}–{:.4} rad/s ({:.3}–{:.3} Hz): up and down differ, T by up to {:.1} %\n",
                b.from_rad_s,
                b.to_rad_s,
                b.from_rad_s / TAU,
                b.to_rad_s / TAU,
                100.0 * b.largest_difference
            ));
        }
    }
    s
}

/// A refused warm start as the user typed it: `--continuation` and the flag or the
/// scenario's key behind the refusal.
fn warm_start_error(e: &WarmStartError, direction: &str, source: Option<&Source>) -> anyhow::Error {
    match (e, source) {
        (WarmStartError::NotAdaptive { integrator }, _) => bad(format!(
            "--continuation {direction}: a warm start needs the adaptive integrator, not --integrator {integrator}"
        )),
        (e, Some(source)) => bad(format!(
            "--continuation {direction}: {source}: {e}; sweep without --continuation"
        )),
        (e, None) => bad(format!("--continuation {direction}: {e}")),
    }
}

/// A grid error as the user typed it: the flag and the value.
fn grid_error(e: &SweepError) -> anyhow::Error {
    match e {
        SweepError::Grid {
            field,
            value,
            requirement,
        } => {
            let flag = match field {
                GridField::From => "--from",
                GridField::To => "--to",
                GridField::Points => "--points",
            };
            bad(format!("{flag} {value}: {requirement}"))
        }
        other => bad(other.to_string()),
    }
}

/// Runs a sweep with a progress bar on stderr when stderr is a terminal. Invalid
/// configurations are bad input (exit 2); a failed run is not. `ends` names the
/// flags behind the grid's ends, for a point that cannot run.
pub fn run_with_progress(
    spec: &SweepSpec<'_>,
    source: &str,
    ends: &[(&str, f64)],
) -> anyhow::Result<Vec<Curve>> {
    with_progress(spec, 1, source, ends, |s, p| sweep(s, p))
}

/// Runs `job` (a sweep of `spec`, `chains` passes over it) with the progress bar and
/// the error mapping of [`run_with_progress`].
pub fn with_progress<R>(
    spec: &SweepSpec<'_>,
    chains: usize,
    source: &str,
    ends: &[(&str, f64)],
    job: impl FnOnce(&SweepSpec<'_>, &(dyn Fn() + Sync)) -> Result<R, SweepError>,
) -> anyhow::Result<R> {
    let total = (chains * spec.configurations.len() * spec.omegas_rad_s.len()) as u64;
    let bar = super::progress_bar(total, "sweeping");
    let result = job(spec, &|| bar.inc(1));
    bar.finish_and_clear();
    result.map_err(|e| sweep_error(e, source, ends))
}

/// A sweep's error as the commands report it: bad input (exit 2) naming the flag
/// of the frequency (`ends`: flag and value of each given end) and the source, or a
/// run's failure (exit 1).
pub fn sweep_error(e: SweepError, source: &str, ends: &[(&str, f64)]) -> anyhow::Error {
    match e {
        SweepError::Point { omega_rad_s, .. } => {
            let flag = ends
                .iter()
                .find(|(_, w)| *w == omega_rad_s)
                .map_or(String::new(), |(f, w)| format!("{f} {w}: "));
            bad(format!("{flag}{source}: {e}"))
        }
        SweepError::Grid { .. }
        | SweepError::Parameters { .. }
        | SweepError::NoConfiguration
        | SweepError::Duplicate { .. }
        | SweepError::NotSine { .. }
        | SweepError::WarmStart(_) => bad(format!("{source}: {e}")),
        SweepError::Run { .. } | SweepError::Stopped => anyhow::anyhow!("{source}: {e}"),
    }
}

/// What a configuration's line is in a plot whose subject is `subject`: the
/// mechanical reference is always a reference.
pub fn role_of(c: SweepCurve, subject: Option<Configuration>) -> Role {
    if subject.is_some_and(|s| SweepCurve::from(s) == c) {
        Role::Subject
    } else if c == SweepCurve::from(Configuration::Mechanical) {
        Role::Reference
    } else {
        Role::Compared
    }
}

/// Each curve's thesis transmissibility against frequency (Hz), `subject` drawn as
/// the figure's subject.
pub fn transmissibility_series(curves: &[Curve], subject: Option<Configuration>) -> Vec<Series> {
    series_of(curves, subject, |p| Some(p.transmissibility))
}

/// Each curve's `value` of its points against frequency (Hz), the points without
/// one left out; `subject` drawn as the figure's subject.
pub fn series_of(
    curves: &[Curve],
    subject: Option<Configuration>,
    value: impl Fn(&SweepPoint) -> Option<f64>,
) -> Vec<Series> {
    curves
        .iter()
        .map(|c| Series {
            label: c.description.clone(),
            points: c
                .points
                .iter()
                .filter_map(|p| value(p).map(|v| (p.frequency_hz, v)))
                .collect(),
            color: Some(configuration_color(c.configuration)),
            role: role_of(c.configuration, subject),
        })
        .collect()
}

/// The palette index of a configuration: its place among the named ones, so that it
/// has one colour in every plot.
pub fn configuration_color(c: SweepCurve) -> usize {
    match c {
        SweepCurve::Named(c) => Configuration::ALL
            .iter()
            .position(|n| *n == c)
            .unwrap_or(Configuration::ALL.len()),
        SweepCurve::Scenario => Configuration::ALL.len(),
    }
}

fn num(v: Option<f64>, digits: usize) -> String {
    v.filter(|v| v.is_finite())
        .map_or("—".to_string(), |v| format!("{v:.digits$}"))
}

/// The bands where T < 1, as `1.36–8.0+` (a `+` where the band reaches the grid's end,
/// a leading `≤` where it starts at the grid's start).
pub fn bands(b: &[Band]) -> String {
    if b.is_empty() {
        return "—".to_string();
    }
    b.iter()
        .map(|b| {
            format!(
                "{}{:.2}–{:.2}{}",
                if b.from_is_grid_start { "≤" } else { "" },
                b.from_hz,
                b.to_hz,
                if b.to_is_grid_end { "+" } else { "" }
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// A dominant ratio as a person reads it: `1/3` when it is one within 2%.
fn ratio_text(r: f64) -> String {
    let n = (1.0 / r).round();
    if n >= 2.0 && (r * n - 1.0).abs() < 0.02 {
        format!("1/{n}")
    } else {
        format!("{r:.3}")
    }
}

/// The subharmonic bands as text (`—` when none).
fn subharmonic_bands(b: &[SubharmonicBand]) -> String {
    if b.is_empty() {
        return "—".to_string();
    }
    b.iter()
        .map(|b| {
            let (lo, hi) = (ratio_text(b.ratio_min), ratio_text(b.ratio_max));
            let ratio = if lo == hi { lo } else { format!("{lo}…{hi}") };
            format!(
                "{:.2}–{:.2} ({ratio}, T ≤ {:.3})",
                b.from_hz, b.to_hz, b.peak_transmissibility
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The summary row cells of a curve.
pub fn summary_cells(label: &str, s: &CurveSummary) -> [String; 8] {
    [
        label.to_string(),
        num(s.resonance_hz, 3),
        num(s.peak_transmissibility, 3),
        num(s.transmissibility_at_1hz, 3),
        num(s.transmissibility_at_2hz, 3),
        num(s.transmissibility_at_4hz, 3),
        bands(&s.below_one),
        subharmonic_bands(&s.subharmonic),
    ]
}

/// The column heads of the summary: the resonance and peak are the
/// driving-frequency response's; the subharmonic bands (response below the drive,
/// with its ratio and largest T) are apart.
pub const SUMMARY_HEADS: [&str; 8] = [
    "configuration",
    "resonance (Hz)",
    "peak T",
    "T at 1 Hz",
    "T at 2 Hz",
    "T at 4 Hz",
    "T < 1 (Hz)",
    "subharmonic (Hz)",
];

/// One warning line per curve that has points that left the spring's stroke or
/// did not become periodic, naming every such point's frequency.
pub fn point_warnings(curves: &[Curve]) -> Vec<String> {
    let list = |pts: Vec<&SweepPoint>| {
        pts.iter()
            .map(|p| format!("{:.4}", p.omega_rad_s))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut out = Vec::new();
    for c in curves {
        let stroke: Vec<&SweepPoint> = c.points.iter().filter(|p| p.stroke_exceeded).collect();
        if !stroke.is_empty() {
            out.push(format!(
                "{}: {} point(s) left the spring's stroke (the volume law is clamped there, so T is not the spring's): {} rad/s",
                c.label,
                stroke.len(),
                list(stroke)
            ));
        }
        let unsteady: Vec<&SweepPoint> = c.points.iter().filter(|p| p.is_unsteady()).collect();
        if !unsteady.is_empty() {
            out.push(format!(
                "{}: {} point(s) did not become periodic within the run (T is measured over the window and depends on it): {} rad/s",
                c.label,
                unsteady.len(),
                list(unsteady)
            ));
        }
    }
    out
}

/// A plain-text table of the curves' summaries.
pub fn summary_table(curves: &[Curve]) -> String {
    let rows: Vec<Vec<String>> = curves
        .iter()
        .map(|c| summary_cells(&c.label, &c.summary()).to_vec())
        .collect();
    super::text_table(&SUMMARY_HEADS.map(String::from), &rows)
}
