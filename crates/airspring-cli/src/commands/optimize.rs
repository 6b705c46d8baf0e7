//! `airspring optimize`: the design that minimises a ride metric over a frequency
//! band, or the trade-off front of two (`airspring::analysis::optimize`).

use std::fmt::Write as _;
use std::io::IsTerminal;

use airspring::analysis::optimize::{
    global_samples, optimize, pareto, parse_metric, Constraint, Evaluated, Goal, OptimizeOptions,
    OptimizeProblem, OptimizeResult, ParetoResult, SearchOptions, SearchProgress, Stage, Variable,
    DEFAULT_ROBUST_RADIUS,
};
use airspring::analysis::sweep::{FrequencyGrid, Spacing};
use airspring::error::OptimizeError;
use airspring::io::config::to_commented_toml;
use airspring::params::IntegratorKind;
use airspring::Error;
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::{json, Map, Value};

use crate::cli::OptimizeArgs;
use crate::input::{self, bad, Scenario, Source};
use crate::output::{self, Files, Output};
use crate::road_args;

use super::optimize_report::{
    best_text, metric_of, pareto_report, report, scope_text, warn_unread, warn_untrusted,
};

pub fn run(a: &OptimizeArgs) -> anyhow::Result<()> {
    // Everything that can be wrong with the input is checked before the first run,
    // and nothing is written until the study is done.
    let variables = a
        .vary
        .iter()
        .map(|v| Variable::parse(v).map_err(|e| bad(format!("--vary {v}: {e}"))))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let constraints = a
        .constraints
        .iter()
        .map(|c| Constraint::parse(c).map_err(|e| bad(format!("--constraint {c}: {e}"))))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let goal = match (&a.pareto, a.objective) {
        (Some(p), _) => {
            let (x, y) = p
                .split_once(',')
                .ok_or_else(|| bad(format!("--pareto {p}: expected two metrics, OBJ1,OBJ2")))?;
            let metric = |m: &str| parse_metric(m).map_err(|e| bad(format!("--pareto {p}: {e}")));
            Goal::Pareto(metric(x)?, metric(y)?)
        }
        (None, Some(m)) => Goal::Minimize(m),
        (None, None) => return Err(bad("give --objective METRIC or --pareto OBJ1,OBJ2")),
    };
    let mut files = Files::new();
    files.input_opt("PATH", a.scenario.path.as_ref())?;
    let config_out = files.output_opt("--out", a.out.as_ref())?;
    let omegas = match a.scenario.omega {
        Some(w) => vec![w],
        None => FrequencyGrid::new(a.from, a.to, a.points, Spacing::Log)
            .map_err(|e| {
                bad(format!(
                    "--from {} --to {} --points {}: {e}",
                    a.from, a.to, a.points
                ))
            })?
            .omegas_rad_s(),
    };
    let mut scenario = input::load(&a.scenario)?;
    let changes = road_args::apply(&mut scenario.params, &a.road)?;
    road_args::set_duration(&mut scenario.params, a.road.settings.distance);
    road_args::validate(&scenario.params, &scenario.source.to_string(), &changes)?;
    road_args::register_profile(&mut files, &scenario.params)?;
    let plots = a
        .plot
        .as_ref()
        .map(|dir| files.folder("--plot", dir, &plot_names(&goal, &variables)))
        .transpose()?;
    let profile = road_args::profile(&scenario.params)?;
    if a.scenario.integrator.is_none()
        && matches!(scenario.source, Source::Embedded | Source::ThesisInput(_))
    {
        // As `figures`: converged runs with located switches by default.
        scenario.params.solver.integrator = IntegratorKind::Adaptive;
        scenario.params.solver.pressure_lag = None;
    }
    warn_unread(&variables, scenario.params.control.law);
    let pareto_study = matches!(goal, Goal::Pareto(..));
    let dims = variables.len();
    let samples = global_samples(a.samples, pareto_study, dims)
        .map_err(|e| bad(format!("--samples: {e}")))?;
    let options = OptimizeOptions {
        search: SearchOptions {
            samples,
            ..SearchOptions::default()
        },
        ..OptimizeOptions::default()
    };
    let problem = OptimizeProblem::new(
        scenario.params,
        variables,
        goal,
        omegas,
        constraints,
        options,
    )
    .map_err(|e| problem_error(a, &scenario, e))?
    .with_profile(profile)
    .with_robust_radius(a.robust_radius.unwrap_or(DEFAULT_ROBUST_RADIUS))
    .map_err(|e| {
        bad(format!(
            "--robust-radius {}: {e}",
            a.robust_radius.unwrap_or(DEFAULT_ROBUST_RADIUS)
        ))
    })?;

    let bar = progress_bar(samples);
    let on_progress = |p: &SearchProgress| {
        bar.set_position(p.evaluations as u64);
        bar.set_message(match p.stage {
            Stage::Global => "global stage",
            Stage::Local => "refining",
            Stage::Flatness => "flat range",
            Stage::Robust => "neighbourhoods",
            Stage::Jumps => "locating jumps",
        });
        if p.evaluations as u64 > bar.length().unwrap_or(0) {
            bar.set_length(p.evaluations as u64);
        }
    };
    if pareto_study {
        let r = pareto(&problem, &on_progress);
        bar.finish_and_clear();
        let r = r.map_err(|e| run_error(&scenario, e))?;
        // No non-finite number in the report (exit 1, named), before any file.
        crate::finite::json(&pareto_json(&r), &[])?;
        if let Some(dir) = &plots {
            dir.create()?;
            write_csv(dir.file(EVALUATIONS)?, &problem, &r.samples, Some(&r.front))?;
            super::optimize_plot::front(dir.file(PARETO)?, &problem, &r)?;
        }
        let text = if a.json {
            serde_json::to_string_pretty(&pareto_json(&r))? + "\n"
        } else {
            pareto_report(&problem, &scenario, &r)
        };
        return output::stdout(|w| w.write_all(text.as_bytes()));
    }
    let r = optimize(&problem, &on_progress);
    bar.finish_and_clear();
    let r = r.map_err(|e| run_error(&scenario, e))?;
    crate::finite::json(&result_json(&r), &[])?;
    warn_untrusted(&problem, &r);
    if let Some(out) = &config_out {
        let text = format!(
            "# Written by `airspring optimize` ({} law): {} minimised over {}, at {}.\n{}",
            problem.base.control.law.name(),
            r.metric.name(),
            scope_text(&problem),
            best_text(&r),
            to_commented_toml(&r.best_parameters)
        );
        out.write("the best design as a TOML config", |w| {
            w.write_all(text.as_bytes())
        })?;
    }
    if let Some(dir) = &plots {
        dir.create()?;
        write_csv(dir.file(EVALUATIONS)?, &problem, &r.samples, None)?;
        for (i, v) in r.variables.iter().enumerate() {
            super::optimize_plot::objective(dir.file(&objective_plot(v))?, &problem, &r, i)?;
        }
    }
    let text = if a.json {
        serde_json::to_string_pretty(&result_json(&r))? + "\n"
    } else {
        report(&problem, &scenario, &r)
    };
    output::stdout(|w| w.write_all(text.as_bytes()))
}

const EVALUATIONS: &str = "evaluations.csv";
const PARETO: &str = "pareto.png";

/// The plot of the objective against one variable.
fn objective_plot(v: &Variable) -> String {
    format!("objective_vs_{}.png", v.name)
}

/// Every file the study writes into the `--plot` folder, planned before the run.
fn plot_names(goal: &Goal, variables: &[Variable]) -> Vec<String> {
    let mut names = vec![EVALUATIONS.to_string()];
    match goal {
        Goal::Pareto(..) => names.push(PARETO.to_string()),
        _ => names.extend(variables.iter().map(objective_plot)),
    }
    names
}

fn problem_error(a: &OptimizeArgs, s: &Scenario, e: Error) -> anyhow::Error {
    let flag = match &e {
        Error::Optimize(
            OptimizeError::UnknownParameter { name, .. }
            | OptimizeError::DuplicateParameter { name }
            | OptimizeError::SweptParameter { name }
            | OptimizeError::OutOfRange { name, .. },
        ) => {
            let given = a
                .vary
                .iter()
                .find(|v| v.split('=').next().map(str::trim) == Some(name.as_str()));
            given.map_or("--vary".to_string(), |v| format!("--vary {v}"))
        }
        Error::Optimize(OptimizeError::NeedsRoad { role, metric }) => match *role {
            "constraint" => a
                .constraints
                .iter()
                .find(|c| c.contains(metric.as_str()))
                .map_or("--constraint".to_string(), |c| format!("--constraint {c}")),
            _ => match &a.pareto {
                Some(p) => format!("--pareto {p}"),
                None => format!("--objective {metric}"),
            },
        },
        Error::Optimize(OptimizeError::SameMetric { .. }) => {
            format!("--pareto {}", a.pareto.as_deref().unwrap_or(""))
        }
        Error::Optimize(OptimizeError::BadBand) => "the frequency band".to_string(),
        Error::Optimize(OptimizeError::Samples { .. }) => "--samples".to_string(),
        Error::Optimize(OptimizeError::BandPoint { omega_rad_s, .. }) => match a.scenario.omega {
            Some(w) => format!("--omega {w}"),
            None if *omega_rad_s <= a.from => format!("--from {}", a.from),
            None => format!("--to {}", a.to),
        },
        Error::Optimize(OptimizeError::Road(_)) => {
            let road = a.road.road.as_ref().map(|r| format!(" --road {r}"));
            let distance = a.road.settings.distance.map(|d| format!(" --distance {d}"));
            format!(
                "{}{}{}",
                s.source,
                road.unwrap_or_default(),
                distance.unwrap_or_default()
            )
        }
        _ => s.source.to_string(),
    };
    bad(format!("{flag}: {e}"))
}

/// A study that failed while running (exit 1, unless the library says it is the input's).
fn run_error(s: &Scenario, e: Error) -> anyhow::Error {
    if e.is_bad_input() {
        bad(format!("{}: {e}", s.source))
    } else {
        anyhow::anyhow!("{}: {e}", s.source)
    }
}

fn progress_bar(samples: usize) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::new(samples as u64);
    b.set_style(
        ProgressStyle::with_template("optimizing [{bar:30}] {pos} designs ({msg}), {elapsed}")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    b
}

fn result_json(r: &OptimizeResult) -> Value {
    let mut best = Map::new();
    let mut flat = Map::new();
    for (i, v) in r.variables.iter().enumerate() {
        best.insert(v.name.clone(), json!(r.best[i]));
        flat.insert(
            v.name.clone(),
            json!([r.flat_range[i].0, r.flat_range[i].1]),
        );
    }
    let rb = &r.robust.robust_best;
    let mut at = Map::new();
    for (v, x) in r.variables.iter().zip(&rb.x) {
        at.insert(v.name.clone(), json!(x));
    }
    let jumps: Vec<Value> = r
        .robust
        .discontinuities
        .iter()
        .map(|d| json!({"variable": r.variables[d.variable].name, "at": d.at, "jump": d.jump}))
        .collect();
    let resolved: Map<String, Value> = r
        .variables
        .iter()
        .zip(&r.flat_resolved)
        .map(|(v, ok)| (v.name.clone(), json!(ok)))
        .collect();
    json!({
        "best": best,
        "objective": r.objective,
        // With constraints the best may be only the least violating design.
        "feasible": r.feasible,
        "evaluations": r.evaluations,
        "flat_range": flat,
        // false: the flat set is narrower than the designs around it, and
        // flat_range is only the nearest designs outside it.
        "flat_range_resolved": resolved,
        // The best's band frequencies with two responses (or none steady), and
        // those of any design within the robust radius of it.
        "ambiguous_frequencies": r.metrics.ambiguous_frequencies(),
        "ambiguous_omegas_rad_s": r.metrics.ambiguous_omegas_rad_s,
        "ambiguous_near_best": {
            "frequencies": r.ambiguous_near_best.len(),
            "omegas_rad_s": r.ambiguous_near_best,
        },
        // The worst objective within ± robust_radius of each range around the best.
        "worst_objective": r.robust.best.worst.objective,
        "robust_radius": r.robust_radius,
        "robust_best": {
            "at": at,
            "objective": rb.score.objective,
            "worst_objective": rb.worst.objective,
        },
        "discontinuities": jumps,
    })
}

fn pareto_json(r: &ParetoResult) -> Value {
    let (a, b) = r.metrics;
    let front: Vec<Value> = r
        .front
        .iter()
        .map(|&i| {
            let s = &r.samples[i];
            let mut m = Map::new();
            for (v, x) in r.variables.iter().zip(&s.x) {
                m.insert(v.name.clone(), json!(x));
            }
            m.insert(a.name().to_string(), json!(metric_of(s, a)));
            m.insert(b.name().to_string(), json!(metric_of(s, b)));
            Value::Object(m)
        })
        .collect();
    json!({ "front": front, "evaluations": r.evaluations })
}

/// metrics, whether it is feasible (and on the front), and which stage evaluated it.
/// The road metrics' columns of `evaluations.csv`, in a road study.
const ROAD_COLUMNS: &str = "wk_rms_m_s2,vdv_m_s1_75,travel_rms_m,travel_max_m,tire_load_ratio_rms,";

fn write_csv(
    out: &Output,
    problem: &OptimizeProblem,
    samples: &[Evaluated],
    front: Option<&[usize]>,
) -> anyhow::Result<()> {
    let mut text = String::new();
    // The variables' names carry their units (cutoff_rad_s, orifice_in).
    for v in &problem.variables {
        let _ = write!(text, "{},", v.name);
    }
    text.push_str(
        "mean_transmissibility,max_transmissibility,wk_transmissibility,ambiguous_frequencies,",
    );
    let road = samples
        .iter()
        .any(|s| s.outcome.as_ref().is_ok_and(|m| m.road.is_some()));
    if road {
        text.push_str(ROAD_COLUMNS);
    }
    text.push_str("feasible,");
    if front.is_some() {
        text.push_str("on_front,");
    }
    text.push_str("stage,error\n");
    for (i, s) in samples.iter().enumerate() {
        for x in &s.x {
            let _ = write!(text, "{x},");
        }
        match &s.outcome {
            Ok(m) => {
                for v in [
                    m.mean_transmissibility,
                    m.max_transmissibility,
                    m.wk_transmissibility,
                ] {
                    // Not measured in a road-only study: an empty cell.
                    if !v.is_nan() {
                        let _ = write!(text, "{v}");
                    }
                    text.push(',');
                }
                if m.has_band() {
                    let _ = write!(text, "{}", m.ambiguous_frequencies());
                }
                text.push(',');
                if let Some(q) = m.road {
                    let _ = write!(
                        text,
                        "{},{},{},{},{},",
                        q.wk_rms_m_s2,
                        q.vdv_m_s1_75,
                        q.travel_rms_m,
                        q.travel_max_m,
                        q.tire_load_ratio_rms
                    );
                } else if road {
                    text.push_str(",,,,,");
                }
            }
            Err(_) => text.push_str(if road { ",,,,,,,,," } else { ",,,," }),
        }
        let _ = write!(text, "{},", s.feasible);
        if let Some(f) = front {
            let _ = write!(text, "{},", f.contains(&i));
        }
        let error = s.outcome.as_ref().err().map_or(String::new(), |e| {
            format!("\"{}\"", e.to_string().replace('"', "'"))
        });
        let _ = writeln!(text, "{},{error}", s.stage.name());
    }
    out.write("every evaluated design, CSV", |w| {
        w.write_all(text.as_bytes())
    })
}
