//! `airspring fit`: the model's parameters fitted to bench data.

use std::io::{self, IsTerminal, Write};
use std::time::{Duration, Instant};

use airspring::analysis::fit::{
    fit, parse_bounds, parse_parameter_list, FitOptions, FitProblem, FitProgress, FitResult,
};
use airspring::io::config::to_commented_toml;
use airspring::io::fit_data::FitData;
use airspring::Error;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::{json, Map, Value};

use crate::cli::{FitArgs, ScenarioArgs};
use crate::input::{self, bad, Scenario};
use crate::output::{self, note, Files};

pub fn run(a: &FitArgs) -> anyhow::Result<()> {
    // Everything that can be wrong with the input is checked before the first run.
    let parameters =
        parse_parameter_list(&a.params).map_err(|e| bad(format!("--params {}: {e}", a.params)))?;
    let bounds = a
        .bounds
        .iter()
        .map(|b| parse_bounds(b).map_err(|e| bad(format!("--bounds {b}: {e}"))))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let mut files = Files::new();
    files.input("DATA", &a.data)?;
    files.input_opt("PATH", a.path.as_ref())?;
    let config_out = files.output_opt("--out", a.out.as_ref())?;
    if let Some(p) = &a.plot {
        super::fit_plot::check_format(p)?;
    }
    let plot_out = files.output_opt("--plot", a.plot.as_ref())?;
    let text = super::measure::read_text(&a.data)?;
    let data =
        FitData::parse(&text).map_err(|e| bad(format!("fit data {}: {e}", a.data.display())))?;
    let scenario = input::load(&ScenarioArgs {
        path: a.path.clone(),
        law: None,
        orifice: Default::default(),
        omega: None,
        integrator: None,
    })?;
    let options = FitOptions {
        max_iterations: a.max_iterations,
        ..FitOptions::default()
    };
    let problem =
        FitProblem::new(scenario.params, data, parameters, &bounds, options).map_err(|e| {
            let what = match &e {
                Error::DataFile(_) | Error::Fit(airspring::error::FitError::BadPoint { .. }) => {
                    format!("fit data {}", a.data.display())
                }
                _ => "fit".to_string(),
            };
            bad(format!("{what}: {e}"))
        })?;

    for ((p, start), (lo, hi)) in problem
        .parameters
        .iter()
        .zip(problem.start())
        .zip(&problem.bounds)
    {
        if start != p.get(&problem.base) {
            note!(
                "warning: {} = {} {} from {} lies outside the bounds [{lo}, {hi}]; starting at their middle, {start}",
                p.name(),
                p.get(&problem.base),
                p.si_unit(),
                scenario.source
            );
        }
    }
    let mut progress = Progress::new(a.max_iterations);
    let result = fit(&problem, &mut |p: &FitProgress| progress.update(p));
    progress.finish();
    let result = result?;

    if let Some(out) = &config_out {
        let text = format!(
            "# Fitted by `airspring fit` to {} ({}; residual RMS {:.6}).\n{}",
            a.data.display(),
            result
                .parameters
                .iter()
                .zip(&result.fitted)
                .map(|(p, v)| format!("{} = {v:.6e}", p.key()))
                .collect::<Vec<_>>()
                .join(", "),
            result.residual_rms,
            to_commented_toml(&result.fitted_parameters)
        );
        out.write("TOML config of the fitted parameters", |w| {
            w.write_all(text.as_bytes())
        })?;
    }
    if let Some(out) = &plot_out {
        super::fit_plot::plot(out, &problem, &result)?;
    }
    if a.json {
        let text = serde_json::to_string_pretty(&to_json(a, &scenario, &problem, &result))?;
        output::stdout(|w| writeln!(w, "{text}"))
    } else {
        output::stdout(|w| print_report(w, a, &scenario, &problem, &result))
    }
}

/// The interval of the progress lines when stderr is not a terminal (s); the
/// environment variable `AIRSPRING_PROGRESS_INTERVAL_S` overrides it.
const PROGRESS_INTERVAL_S: f64 = 5.0;

/// The fit's progress on stderr: a bar on a terminal; otherwise (a log file, a CI
/// job) a line every few seconds, so a long fit is not silent.
enum Progress {
    Bar(ProgressBar),
    Lines {
        started: Instant,
        last: Instant,
        interval: Duration,
    },
}

impl Progress {
    fn new(len: u64) -> Self {
        if std::io::stderr().is_terminal() {
            let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template(
                    "fitting [{bar:30}] iteration {pos} (at most {len}), {msg} ({elapsed})",
                )
                .expect("a valid template")
                .progress_chars("=> "),
            );
            return Progress::Bar(bar);
        }
        let interval_s = std::env::var("AIRSPRING_PROGRESS_INTERVAL_S")
            .ok()
            .and_then(|v| v.parse::<f64>().ok())
            .filter(|v| v.is_finite() && *v >= 0.0)
            .unwrap_or(PROGRESS_INTERVAL_S);
        let now = Instant::now();
        Progress::Lines {
            started: now,
            last: now,
            interval: Duration::from_secs_f64(interval_s),
        }
    }

    fn update(&mut self, p: &FitProgress) {
        match self {
            Progress::Bar(bar) => {
                bar.set_length(p.max_iterations);
                bar.set_position(p.iteration.min(p.max_iterations));
                bar.set_message(format!(
                    "{} evaluations, best residual RMS {:.4}",
                    p.evaluations, p.best_residual_rms
                ));
            }
            Progress::Lines {
                started,
                last,
                interval,
            } => {
                let now = Instant::now();
                if now.duration_since(*last) >= *interval {
                    *last = now;
                    note!(
                        "fit: iteration {} (at most {}), {} evaluations, best residual RMS {:.4e}, {:.1} s",
                        p.iteration,
                        p.max_iterations,
                        p.evaluations,
                        p.best_residual_rms,
                        now.duration_since(*started).as_secs_f64()
                    );
                }
            }
        }
    }

    fn finish(&self) {
        if let Progress::Bar(bar) = self {
            bar.finish_and_clear();
        }
    }
}

fn by_name(r: &FitResult, values: impl Fn(usize) -> Value) -> Value {
    let mut m = Map::new();
    for (i, p) in r.parameters.iter().enumerate() {
        m.insert(p.name().to_string(), values(i));
    }
    Value::Object(m)
}

fn to_json(a: &FitArgs, s: &Scenario, problem: &FitProblem, r: &FitResult) -> Value {
    json!({
        "fitted": by_name(r, |i| json!(r.fitted[i])),
        "std_error": by_name(r, |i| json!(r.std_error[i])),
        "residual_rms": r.residual_rms,
        "start": by_name(r, |i| json!(r.start[i])),
        "start_residual_rms": r.start_residual_rms,
        "bounds": by_name(r, |i| json!([r.bounds[i].0, r.bounds[i].1])),
        "at_bound": by_name(r, |i| json!(r.at_bound[i])),
        "si_unit": by_name(r, |i| json!(r.parameters[i].si_unit())),
        "config_key": by_name(r, |i| json!(r.parameters[i].key())),
        "fitted_thesis_units": by_name(r, |i| json!(r.parameters[i].to_thesis(r.fitted[i]))),
        "std_error_thesis_units": by_name(r, |i| json!(r.std_error[i].map(|e| r.parameters[i].to_thesis(e)))),
        "thesis_unit": by_name(r, |i| json!(r.parameters[i].thesis_unit())),
        "correlation": r.correlation.as_ref().map(|c| {
            by_name(r, |i| by_name(r, |j| json!(c[i][j])))
        }),
        "residuals": r.residuals,
        "data_values": r.residuals.len(),
        "configurations": problem.data.configurations().iter().map(|c| c.label()).collect::<Vec<_>>(),
        "iterations": r.iterations,
        "evaluations": r.evaluations,
        "termination": r.termination,
        "data": a.data.display().to_string(),
        "source": s.source.to_string(),
    })
}

fn print_report(
    w: &mut dyn Write,
    a: &FitArgs,
    s: &Scenario,
    problem: &FitProblem,
    r: &FitResult,
) -> io::Result<()> {
    let configs = problem.data.configurations();
    writeln!(
        w,
        "fit of {} parameter(s) to {} value(s) in {} ({} configuration(s): {}); starting from {}",
        r.parameters.len(),
        r.residuals.len(),
        a.data.display(),
        configs.len(),
        configs
            .iter()
            .map(|c| c.label())
            .collect::<Vec<_>>()
            .join("; "),
        s.source
    )?;
    writeln!(
        w,
        "  Nelder–Mead: {} iterations, {} evaluations ({})",
        r.iterations, r.evaluations, r.termination
    )?;
    writeln!(
        w,
        "  residual RMS (relative): start {:.5}, fitted {:.5}",
        r.start_residual_rms, r.residual_rms
    )?;
    writeln!(w)?;
    writeln!(
        w,
        "  {:<22} {:>14} {:>14} {:>12} {:<9} {:>12} {:>12} {:<9} bounds (SI)",
        "parameter", "start", "fitted", "± std error", "SI unit", "fitted", "± std error", "thesis",
    )?;
    for (i, p) in r.parameters.iter().enumerate() {
        let se = |conv: &dyn Fn(f64) -> f64| {
            r.std_error[i].map_or("—".to_string(), |e| format!("{:.4e}", conv(e)))
        };
        writeln!(
            w,
            "  {:<22} {:>14.6e} {:>14.6e} {:>12} {:<9} {:>12.6} {:>12} {:<9} [{:.4e}, {:.4e}]{}",
            p.name(),
            r.start[i],
            r.fitted[i],
            se(&|e| e),
            p.si_unit(),
            p.to_thesis(r.fitted[i]),
            se(&|e| p.to_thesis(e)),
            p.thesis_unit(),
            r.bounds[i].0,
            r.bounds[i].1,
            if r.at_bound[i] { "  at a bound!" } else { "" }
        )?;
    }
    match &r.correlation {
        Some(c) if r.parameters.len() > 1 => {
            writeln!(w)?;
            writeln!(w, "  correlation (approximate, from the Jacobian at the optimum):")?;
            // Widths from the longest name: a head is never cut ("accumulato").
            let rows_w = r.parameters.iter().map(|p| p.name().chars().count()).max();
            let rows_w = rows_w.unwrap_or(0).max(22);
            write!(w, "  {:<rows_w$}", "")?;
            let widths: Vec<usize> = r
                .parameters
                .iter()
                .map(|p| p.name().chars().count().max(6))
                .collect();
            for (p, cw) in r.parameters.iter().zip(&widths) {
                write!(w, "  {:>cw$}", p.name())?;
            }
            writeln!(w)?;
            for (i, p) in r.parameters.iter().enumerate() {
                write!(w, "  {:<rows_w$}", p.name())?;
                for (v, cw) in c[i].iter().zip(&widths) {
                    write!(w, "  {v:>cw$.3}")?;
                }
                writeln!(w)?;
            }
        }
        Some(_) => {}
        None => writeln!(
            w,
            "  (no standard errors: the data do not determine every parameter, or no degrees of freedom are left)"
        )?,
    }
    Ok(())
}
