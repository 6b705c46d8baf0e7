//! `airspring optimize`: the design that minimises a ride metric over a frequency
//! band, or the trade-off front of two (`airspring::analysis::optimize`).

use std::f64::consts::TAU;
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
use airspring::params::{IntegratorKind, LawKind, Metric};
use airspring::units::M_PER_IN;
use airspring::Error;
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::{json, Map, Value};

use crate::cli::OptimizeArgs;
use crate::input::{self, bad, Scenario, Source};
use crate::output::{self, note, Files, Output};
use crate::road_args;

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

/// Warns of a varied law parameter the chosen law does not read (its objective is flat).
fn warn_unread(variables: &[Variable], law: LawKind) {
    for v in variables {
        // A `[control]` key is read only by the laws that name it (their KEYS_READ).
        let key = v.key();
        let reads = key.section != "control"
            || airspring::control::keys_read(law).contains(&key.dotted_key);
        if !reads {
            note!(
                "warning: --vary {}: the {} law does not read {}; the objective will not change with it",
                v.name,
                law.name(),
                v.key().dotted()
            );
        }
    }
}

/// A study that cannot be set up, named by the flag it came from (exit 2).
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

/// What the study measures over: the band, the road, or both.
fn scope_text(problem: &OptimizeProblem) -> String {
    let t = &problem.base.terrain;
    let road = format!("the {} road at {} m/s", t.kind.name(), t.speed_m_s);
    match problem.needs() {
        (true, false) => band_text(&problem.omegas_rad_s),
        (false, _) => road,
        (true, true) => format!("{} and {road}", band_text(&problem.omegas_rad_s)),
    }
}

fn band_text(omegas: &[f64]) -> String {
    match omegas {
        [w] => format!("ω = {w} rad/s"),
        _ => format!(
            "{}–{} rad/s ({} log-spaced points)",
            omegas[0],
            omegas[omegas.len() - 1],
            omegas.len()
        ),
    }
}

fn best_text(r: &OptimizeResult) -> String {
    r.variables
        .iter()
        .zip(&r.best)
        .map(|(v, x)| format!("{} = {x:.6e}", v.name))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The thesis-unit form of a value, with Hz beside rad/s (the thesis quotes both).
fn thesis_text(v: &Variable, x: f64) -> String {
    let t = v.to_thesis(x);
    let unit = v.key().thesis_unit;
    if unit == "rad/s" {
        format!("{t:.6} rad/s ({:.4} Hz)", t / TAU)
    } else if unit == "1" {
        format!("{t:.6}")
    } else {
        format!("{t:.6} {unit}")
    }
}

fn report(problem: &OptimizeProblem, s: &Scenario, r: &OptimizeResult) -> String {
    let mut out = String::new();
    let orifice = if r.variables.iter().any(|v| v.key().key == "open_diameter_m") {
        "orifice varied".to_string()
    } else {
        format!(
            "orifice open {} in",
            problem.base.orifice.open_diameter_m / M_PER_IN
        )
    };
    let _ = writeln!(
        out,
        "optimize: {} law, {orifice}, {} minimised over {}; {} ({} integrator)",
        problem.base.control.law.name(),
        r.metric.name(),
        scope_text(problem),
        s.source,
        problem.base.solver.integrator.name()
    );
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "  {:<24} {:>16} {:<8} {:>28} {:>32}",
        "parameter", "best", "unit", "thesis units", "flat within 0.1%"
    );
    for (i, v) in r.variables.iter().enumerate() {
        let (lo, hi) = r.flat_range[i];
        // An end within a jump's width of a jump is the edge of a response, not flatness.
        let width = 1e-3 * (v.hi - v.lo);
        let edged =
            r.robust.discontinuities.iter().any(|d| {
                d.variable == i && ((d.at - lo).abs() <= width || (d.at - hi).abs() <= width)
            });
        let flat = if r.flat_resolved[i] && edged {
            format!("{lo:.6} – {hi:.6}, at a jump")
        } else if r.flat_resolved[i] {
            format!("{lo:.6} – {hi:.6} {}", v.unit)
        } else {
            // Narrower than the designs around it: only bracketed.
            format!("not resolved, in {lo:.6} – {hi:.6}")
        };
        let _ = writeln!(
            out,
            "  {:<24} {:>16.6} {:<8} {:>28} {:>32}",
            v.name,
            r.best[i],
            v.unit,
            thesis_text(v, r.best[i]),
            flat,
        );
        if v.unit != v.key().si_unit {
            let _ = writeln!(
                out,
                "  {:<24} {:>16.6e} {:<8}",
                format!("  = {}", v.key().key),
                v.to_si(r.best[i]),
                v.key().si_unit
            );
        }
    }
    let _ = writeln!(out);
    let m = &r.metrics;
    let mut also = Vec::new();
    if m.has_band() {
        also.push(format!(
            "mean T {:.6}, max T {:.6}, Wk-weighted T {:.6}",
            m.mean_transmissibility, m.max_transmissibility, m.wk_transmissibility
        ));
    }
    if let Some(q) = &m.road {
        also.push(format!(
            "on the road: a_w {:.6} m/s², VDV {:.6} m/s^1.75, travel rms {:.6} m, max {:.6} m, tire load rms/static {:.6}",
            q.wk_rms_m_s2, q.vdv_m_s1_75, q.travel_rms_m, q.travel_max_m, q.tire_load_ratio_rms
        ));
    }
    let _ = writeln!(
        out,
        "  {} = {:.6}{}   ({})",
        r.metric.name(),
        r.objective,
        if r.feasible {
            ""
        } else {
            "  — no design met the constraints; this one violates them least"
        },
        also.join("; ")
    );
    let _ = writeln!(
        out,
        "  robust best (least worst case within ±{}% of each range): {}; the best's worst case there {:.6}",
        r.robust_radius * 100.0,
        robust_text(r),
        r.robust.best.worst.objective
    );
    let _ = writeln!(
        out,
        "  ambiguous frequencies (two responses, or none steady): {} of {} at the best, {} within ±{}% of it{}",
        r.metrics.ambiguous_frequencies(),
        problem.omegas_rad_s.len(),
        r.ambiguous_near_best.len(),
        r.robust_radius * 100.0,
        if r.ambiguous_near_best.is_empty() {
            String::new()
        } else {
            format!(" (ω = {} rad/s)", omega_list(&r.ambiguous_near_best))
        }
    );
    let jumps = &r.robust.discontinuities;
    if jumps.is_empty() {
        let _ = writeln!(out, "  no jump of the objective found near the best");
    } else {
        let _ = writeln!(
            out,
            "  {} jumps of the objective (over 1% within 1e-3 of the range):",
            jumps.len()
        );
        const SHOWN: usize = 8;
        for d in jumps.iter().take(SHOWN) {
            let v = &r.variables[d.variable];
            let _ = writeln!(
                out,
                "    {} = {:.6} {}: {:+.6}",
                v.name, d.at, v.unit, d.jump
            );
        }
        if jumps.len() > SHOWN {
            let _ = writeln!(out, "    … and {} more (--json)", jumps.len() - SHOWN);
        }
    }
    let failed = r.samples.iter().filter(|s| s.outcome.is_err()).count();
    let _ = writeln!(
        out,
        "  {} designs evaluated ({} runs simulated, {} warm-started to check uniqueness{})",
        r.evaluations,
        r.runs,
        r.check_runs,
        if failed > 0 {
            format!("; {failed} designs failed to run and were ranked last")
        } else {
            String::new()
        }
    );
    out
}

/// The robust best's values and objectives, for a line of text.
fn robust_text(r: &OptimizeResult) -> String {
    let rb = &r.robust.robust_best;
    let at = r
        .variables
        .iter()
        .zip(&rb.x)
        .map(|(v, x)| format!("{} = {x:.6} {}", v.name, v.unit))
        .collect::<Vec<_>>()
        .join(", ");
    format!(
        "{at}, {} {:.6}, worst case {:.6}",
        r.metric.name(),
        rb.score.objective,
        rb.worst.objective
    )
}

fn omega_list(omegas: &[f64]) -> String {
    omegas
        .iter()
        .map(|w| format!("{w:.4}"))
        .collect::<Vec<_>>()
        .join(", ")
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

/// Warns on stderr when the best sits next to a jump of the objective or its
/// responses are not unique at some frequency of the band near it.
fn warn_untrusted(problem: &OptimizeProblem, r: &OptimizeResult) {
    let near = r.jumps_near_best();
    if let Some(d) = near.iter().min_by(|a, b| {
        let gap =
            |d: &&&airspring::analysis::optimize::Discontinuity| (d.at - r.best[d.variable]).abs();
        gap(a).total_cmp(&gap(b))
    }) {
        let v = &r.variables[d.variable];
        note!(
            "warning: the best design sits next to {} jump(s) of the objective within ±{}% of the range (the nearest: {:+.4} at {} = {:.6} {}, {:.2e} {} from the best): built a little off, it lands on the other side. The robust best, {}, has the least worst case there",
            near.len(),
            r.robust_radius * 100.0,
            d.jump,
            v.name,
            d.at,
            v.unit,
            (d.at - r.best[d.variable]).abs(),
            v.unit,
            robust_text(r),
        );
    }
    if !r.ambiguous_near_best.is_empty() {
        note!(
            "warning: near the best design (within ±{}% of the range) {} of the band's {} frequencies have more than one response (runs from rest and warm-started from the lower frequency differ by over 1%, or do not settle): ω = {} rad/s; at the best itself {}",
            r.robust_radius * 100.0,
            r.ambiguous_near_best.len(),
            problem.omegas_rad_s.len(),
            omega_list(&r.ambiguous_near_best),
            r.metrics.ambiguous_frequencies()
        );
    }
}

fn metric_of(e: &Evaluated, m: Metric) -> Option<f64> {
    e.outcome.as_ref().ok().and_then(|b| b.get(m))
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

fn pareto_report(problem: &OptimizeProblem, s: &Scenario, r: &ParetoResult) -> String {
    let (a, b) = r.metrics;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "optimize --pareto: {} law, {} against {} over {}; {} ({} integrator)",
        problem.base.control.law.name(),
        a.name(),
        b.name(),
        scope_text(problem),
        s.source,
        problem.base.solver.integrator.name()
    );
    let _ = writeln!(
        out,
        "  {} designs evaluated ({} runs simulated); {} on the front:",
        r.evaluations,
        r.runs,
        r.front.len()
    );
    let _ = write!(out, "\n ");
    for v in &r.variables {
        let _ = write!(out, " {:>22}", format!("{} ({})", v.name, v.unit));
    }
    let _ = writeln!(out, " {:>24} {:>24}", a.name(), b.name());
    for &i in &r.front {
        let e = &r.samples[i];
        let _ = write!(out, " ");
        for x in &e.x {
            let _ = write!(out, " {x:>22.6}");
        }
        let _ = writeln!(
            out,
            " {:>24.6} {:>24.6}",
            metric_of(e, a).unwrap_or(f64::NAN),
            metric_of(e, b).unwrap_or(f64::NAN)
        );
    }
    out
}

/// Every evaluated design: its values (each in its unit, named with it), its band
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
