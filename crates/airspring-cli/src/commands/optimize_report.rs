//! The text `airspring optimize` prints: the report of the best design or the
//! front, and the warnings on stderr about a result not to trust.

use std::f64::consts::TAU;
use std::fmt::Write as _;

use airspring::analysis::optimize::{
    Evaluated, OptimizeProblem, OptimizeResult, ParetoResult, Variable,
};
use airspring::params::{LawKind, Metric};
use airspring::units::M_PER_IN;

use crate::input::Scenario;
use crate::output::note;

/// Warns of a varied law parameter the chosen law does not read (its objective is flat).
pub fn warn_unread(variables: &[Variable], law: LawKind) {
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

/// What the study measures over: the band, the road, or both.
pub fn scope_text(problem: &OptimizeProblem) -> String {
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

pub fn best_text(r: &OptimizeResult) -> String {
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

pub fn report(problem: &OptimizeProblem, s: &Scenario, r: &OptimizeResult) -> String {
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

/// Warns on stderr when the best sits next to a jump of the objective or its
/// responses are not unique at some frequency of the band near it.
pub fn warn_untrusted(problem: &OptimizeProblem, r: &OptimizeResult) {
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

pub fn metric_of(e: &Evaluated, m: Metric) -> Option<f64> {
    e.outcome.as_ref().ok().and_then(|b| b.get(m))
}

pub fn pareto_report(problem: &OptimizeProblem, s: &Scenario, r: &ParetoResult) -> String {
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
