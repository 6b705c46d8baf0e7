//! The analysis behind the thesis's figures (`airspring figures`), on the embedded
//! thesis vehicle: which curves are swept as a continuation and which from rest,
//! the refinement of each curve around its peak, law 1's second peak, the thesis's
//! findings checked on the curves, a time history's body frequency, and the
//! catalogue of the figures (which exist, their titles and files, what each
//! draws: [`frequency_figures`], [`HISTORY_FIGURES`], [`file_names`]). Drawing and
//! writing are the caller's; this is what any front end (CLI, Python) shares.

use std::f64::consts::TAU;
use std::fmt;

use rayon::prelude::*;

use crate::analysis::continuation::{sweep_continued_until, Direction};
use crate::analysis::sweep::{
    sweep_until, Curve, FrequencyGrid, GridField, Spacing, SweepCurve, SweepError, SweepPoint,
    SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use crate::measure::spectrum::dominant_frequency_hz;
use crate::params::{Configuration, IntegratorKind, Parameters};
use crate::run::Sample;
use crate::units::M_PER_IN;

/// The sweep's range (rad/s): below the accumulated resonance (~6 rad/s) to well
/// above the closed one (~10 rad/s) and law 1's subharmonic branches.
pub const FROM_RAD_S: f64 = 2.0;
/// See [`FROM_RAD_S`].
pub const TO_RAD_S: f64 = 50.0;
/// The driving frequency of the thesis's sample case (Figs. 8–12): 1.3 Hz.
pub const SAMPLE_HZ: f64 = 1.3;
/// The longest cycle the figures' steady-state test looks for, in driving periods
/// (`solver.max_period_multiple`; 3 elsewhere).
pub const MAX_PERIOD_MULTIPLE: u8 = 12;
/// Frequencies added around each curve's peak.
pub const PEAK_REFINEMENT_POINTS: usize = 12;
/// Where law 1's time history runs when its curve shows no half-frequency point
/// (rad/s).
pub const LAW1_FALLBACK_RAD_S: f64 = 12.5;

/// The curves the figures sweep as a continuation (each frequency from the one
/// above's steady state, [`crate::analysis::continuation`]): those whose steady
/// response is unique at every frequency, so that the warm start changes no value
/// (within the steady-state tolerance; `tests/continuation.rs`), only the transient
/// it takes to reach it. Law 1, whose responses coexist (its half-frequency
/// branch), runs from rest as the thesis did, and so does the default `sweep`.
pub const CONTINUED: [Configuration; 4] = [
    Configuration::Closed,
    Configuration::Accumulated,
    Configuration::Law2,
    Configuration::Law2Cutoff,
];

/// The figures' frequency grid: `points` log-spaced from [`FROM_RAD_S`] to
/// [`TO_RAD_S`]; a curve needs at least 2.
pub fn grid(points: usize) -> Result<FrequencyGrid, SweepError> {
    if points < 2 {
        return Err(SweepError::Grid {
            field: GridField::Points,
            value: points as f64,
            requirement: "a curve needs at least 2 points".to_string(),
        });
    }
    FrequencyGrid::new(FROM_RAD_S, TO_RAD_S, points, Spacing::Log)
}

/// The thesis vehicle as the figures run it, with `integrator`.
pub fn base_parameters(integrator: IntegratorKind) -> Parameters {
    let mut base = Parameters::thesis();
    base.solver.integrator = integrator;
    base.solver.pressure_lag = None;
    // Law 1 from rest settles onto cycles of 4, 5 and 7 driving periods as well as 1–3
    // (MODEL.md "Cycles of several driving periods"): looked for, they end those runs
    // at their first steady cycles instead of the 12 s cap.
    base.solver.max_period_multiple = MAX_PERIOD_MULTIPLE;
    base
}

/// The thesis's six curves; the sensing variants of law 2 (issue 11) have their
/// own figure (docs/GUIDE.md, docs/sensing).
pub fn configurations() -> Vec<SweepCurve> {
    Configuration::ALL
        .iter()
        .filter(|c| !matches!(c, Configuration::Law2Relative | Configuration::Law2Accel))
        .map(|&c| c.into())
        .collect()
}

/// Whether the figures sweep a curve as a continuation (adaptive runs only).
pub fn continued(spec: &SweepSpec<'_>, c: SweepCurve) -> bool {
    spec.base.solver.integrator == IntegratorKind::Adaptive
        && CONTINUED.iter().any(|k| SweepCurve::from(*k) == c)
}

/// Whether a curve of the figures is simulated from rest at every frequency (not
/// continued, not the analytic reference).
pub fn runs_from_rest(spec: &SweepSpec<'_>, c: SweepCurve) -> bool {
    !continued(spec, c) && c.parameters(spec.base, spec.open_diameter_m).is_some()
}

/// The spec's configurations split into those that do not run from rest
/// (continued, or the reference) and those that do ([`runs_from_rest`]), which take
/// the most: two jobs that can run side by side.
pub fn partition(spec: &SweepSpec<'_>) -> (Vec<SweepCurve>, Vec<SweepCurve>) {
    spec.configurations
        .iter()
        .partition(|c| !runs_from_rest(spec, **c))
}

/// The figures' sweeps: the [`CONTINUED`] curves down in frequency as a
/// continuation, the others from rest, both at once; the curves in the spec's
/// order. `progress` is called once per point; `stopped` is checked before each run
/// (once it says stop, the runs not begun are skipped: [`SweepError::Stopped`]).
pub fn sweep_figures(
    spec: &SweepSpec<'_>,
    progress: &(dyn Fn() + Sync),
    stopped: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<Curve>, SweepError> {
    let (warm, cold): (Vec<SweepCurve>, Vec<SweepCurve>) = spec
        .configurations
        .iter()
        .partition(|c| continued(spec, **c));
    let (a, b) = rayon::join(
        || {
            let s = SweepSpec {
                configurations: &warm,
                ..*spec
            };
            if warm.is_empty() {
                Ok(Vec::new())
            } else {
                sweep_continued_until(&s, Direction::Down, progress, stopped)
            }
        },
        || {
            let s = SweepSpec {
                configurations: &cold,
                ..*spec
            };
            if cold.is_empty() {
                Ok(Vec::new())
            } else {
                sweep_until(&s, progress, stopped)
            }
        },
    );
    let all: Vec<Curve> = a?.into_iter().chain(b?).collect();
    Ok(in_order(all, spec.configurations))
}

/// `curves` in the order of `configurations` (those without a curve left out).
pub fn in_order(mut curves: Vec<Curve>, configurations: &[SweepCurve]) -> Vec<Curve> {
    let mut ordered = Vec::with_capacity(curves.len());
    for c in configurations {
        if let Some(i) = curves.iter().position(|k| k.configuration == *c) {
            ordered.push(curves.swap_remove(i));
        }
    }
    ordered
}

/// Adds [`PEAK_REFINEMENT_POINTS`] frequencies around each curve's largest T,
/// log-spaced strictly between the grid neighbours of that point, so the peak is
/// drawn (and located by the summary) smoothly; the points stay sorted by frequency.
/// The curves are refined in parallel (a continued curve's refinement is a chain),
/// with `spec`'s vehicle and open diameter; `progress` is called once per point
/// added (at most [`PEAK_REFINEMENT_POINTS`] a curve); `stopped` as in [`sweep_figures`].
pub fn refine_peaks(
    spec: &SweepSpec<'_>,
    curves: Vec<Curve>,
    progress: &(dyn Fn() + Sync),
    stopped: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<Curve>, SweepError> {
    let omegas: Vec<Vec<f64>> = curves.iter().map(refinement_omegas).collect();
    curves
        .into_par_iter()
        .zip(omegas)
        .map(|(mut curve, omegas)| {
            if omegas.is_empty() {
                return Ok(curve);
            }
            let one = SweepSpec {
                configurations: &[curve.configuration],
                omegas_rad_s: &omegas,
                ..*spec
            };
            let extra = if continued(&one, curve.configuration) {
                sweep_continued_until(&one, Direction::Down, progress, stopped)?
            } else {
                sweep_until(&one, progress, stopped)?
            };
            curve
                .points
                .extend(extra.into_iter().flat_map(|c| c.points));
            curve
                .points
                .sort_by(|a, b| a.omega_rad_s.total_cmp(&b.omega_rad_s));
            Ok(curve)
        })
        .collect()
}

/// The frequencies [`refine_peaks`] adds to a curve: [`PEAK_REFINEMENT_POINTS`]
/// log-spaced strictly between the grid neighbours of its largest T (none if it has
/// no finite T).
pub fn refinement_omegas(curve: &Curve) -> Vec<f64> {
    let pts = &curve.points;
    let Some(i) = (0..pts.len())
        .filter(|&i| pts[i].transmissibility.is_finite())
        .max_by(|&a, &b| pts[a].transmissibility.total_cmp(&pts[b].transmissibility))
    else {
        return Vec::new();
    };
    let lo = pts[i.saturating_sub(1)].omega_rad_s;
    let hi = pts[(i + 1).min(pts.len() - 1)].omega_rad_s;
    if hi <= lo || hi.is_nan() || lo.is_nan() {
        return Vec::new();
    }
    let n = PEAK_REFINEMENT_POINTS;
    (1..=n)
        .map(|k| lo * (hi / lo).powf(k as f64 / (n + 1) as f64))
        .collect()
}

/// Law 1's second peak: the largest T among points whose body moves at about half
/// the driving frequency; `(ω, ratio)`. Falls back to [`LAW1_FALLBACK_RAD_S`] if
/// there is none.
pub fn law1_second_peak(curves: &[Curve]) -> (f64, Option<f64>) {
    curves
        .iter()
        .find(|c| c.configuration == SweepCurve::from(Configuration::Law1))
        .and_then(|c| {
            c.points
                .iter()
                .filter(|p| p.dominant_ratio.is_some_and(|r| (r - 0.5).abs() < 0.05))
                .max_by(|a, b| a.transmissibility.total_cmp(&b.transmissibility))
                .map(|p| (p.omega_rad_s, p.dominant_ratio))
        })
        .unwrap_or((LAW1_FALLBACK_RAD_S, None))
}

/// One of the thesis's findings, checked on the curves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Finding {
    /// Law 2's peak T against both passive springs' peaks.
    Law2Peak {
        /// Law 2's peak T.
        law2: f64,
        /// The non-accumulated spring's.
        closed: f64,
        /// The accumulated spring's.
        accumulated: f64,
    },
    /// Where law 2 with the cut-off is at or below law 2 above 1.5 Hz.
    CutoffAbove {
        /// Grid points above 1.5 Hz where the cut-off's T is at or below law 2's.
        at_or_below: usize,
        /// Grid points above 1.5 Hz both curves have.
        of: usize,
    },
    /// Law 1's second peak ([`law1_second_peak`]).
    Law1SecondPeak {
        /// Its T.
        transmissibility: f64,
        /// Its driving frequency (Hz).
        frequency_hz: f64,
        /// The body's dominant frequency over the driving frequency there.
        ratio: f64,
    },
    /// Law 1's curve has no point where the body moves at about half the drive.
    NoLaw1SecondPeak,
}

impl fmt::Display for Finding {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Finding::Law2Peak {
                law2,
                closed,
                accumulated,
            } => write!(
                f,
                "Law 2's peak T = {law2:.3} against {closed:.3} non-accumulated and {accumulated:.3} accumulated ({:.0}% of the lower passive peak).",
                100.0 * law2 / closed.min(accumulated)
            ),
            Finding::CutoffAbove { at_or_below, of } => write!(
                f,
                "Law 2 with the cut-off is at or below law 2 at {at_or_below} of the {of} grid points above 1.5 Hz."
            ),
            Finding::Law1SecondPeak {
                transmissibility,
                frequency_hz,
                ratio,
            } => write!(
                f,
                "Law 1's second peak: T = {transmissibility:.3} at {frequency_hz:.3} Hz, where the body's dominant frequency is {ratio:.3}× the driving frequency."
            ),
            Finding::NoLaw1SecondPeak => write!(
                f,
                "Law 1 shows no point where the body moves at about half the driving frequency on this grid."
            ),
        }
    }
}

/// The thesis's findings, checked on these curves (those whose curves are there).
pub fn findings(curves: &[Curve]) -> Vec<Finding> {
    let get = |c: Configuration| {
        curves
            .iter()
            .find(|k| k.configuration == SweepCurve::from(c))
    };
    let peak = |c: &Curve| c.summary().peak_transmissibility;
    let mut out = Vec::new();
    if let (Some(l2), Some(cl), Some(ac)) = (
        get(Configuration::Law2),
        get(Configuration::Closed),
        get(Configuration::Accumulated),
    ) {
        if let (Some(law2), Some(closed), Some(accumulated)) = (peak(l2), peak(cl), peak(ac)) {
            out.push(Finding::Law2Peak {
                law2,
                closed,
                accumulated,
            });
        }
    }
    if let (Some(l2), Some(cut)) = (get(Configuration::Law2), get(Configuration::Law2Cutoff)) {
        // At the frequencies both curves have (the grid; each curve's refinement
        // around its own peak is its own).
        let above: Vec<(f64, f64)> = l2
            .points
            .iter()
            .filter(|p| p.frequency_hz > 1.5)
            .filter_map(|p| {
                cut.points
                    .iter()
                    .find(|q| q.omega_rad_s == p.omega_rad_s)
                    .map(|q| (p.transmissibility, q.transmissibility))
            })
            .collect();
        let at_or_below = above.iter().filter(|(l, c)| c <= l).count();
        out.push(Finding::CutoffAbove {
            at_or_below,
            of: above.len(),
        });
    }
    if let Some(l1) = get(Configuration::Law1) {
        let (w, r) = law1_second_peak(curves);
        if let (Some(ratio), Some(p)) = (r, l1.points.iter().find(|p| p.omega_rad_s == w)) {
            out.push(Finding::Law1SecondPeak {
                transmissibility: p.transmissibility,
                frequency_hz: p.frequency_hz,
                ratio,
            });
        } else {
            out.push(Finding::NoLaw1SecondPeak);
        }
    }
    out
}

/// The parameters of a time history: `configuration` of `base` (orifice open to
/// `open_diameter_m`) driven at `omega_rad_s` for its whole run, steady or not;
/// `None` for the analytic reference, which has no run.
pub fn history_parameters(
    base: &Parameters,
    configuration: Configuration,
    open_diameter_m: f64,
    omega_rad_s: f64,
) -> Option<Parameters> {
    let mut p = SweepCurve::from(configuration).parameters(base, open_diameter_m)?;
    p.terrain.omega_rad_s = omega_rad_s;
    // A time history runs its whole length, steady or not.
    p.solver.steady_state_tolerance = 0.0;
    Some(p)
}

/// The body's response frequency of a time history, measured two ways.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyFrequency {
    /// The driving frequency (Hz).
    pub driving_hz: f64,
    /// The peak of the sprung mass's spectrum over the settled part (Hz): what
    /// dominates the motion.
    pub spectrum_hz: Option<f64>,
    /// The thesis measurement's last two upward zero crossings (Hz), which a
    /// subharmonic's extra crossings shorten.
    pub zero_crossings_hz: Option<f64>,
}

impl BodyFrequency {
    /// The body frequency of a run driven at `omega_rad_s`: the spectrum of its
    /// `samples` from `settle_time_s` on, and the measurement's `zero_crossings_hz`.
    pub fn of(
        samples: &[Sample],
        settle_time_s: f64,
        omega_rad_s: f64,
        zero_crossings_hz: Option<f64>,
    ) -> Self {
        let settled = samples.iter().filter(|s| s.t_s >= settle_time_s);
        let t: Vec<f64> = settled.clone().map(|s| s.t_s).collect();
        let x: Vec<f64> = settled.map(|s| s.state.sprung_displacement_m()).collect();
        Self {
            driving_hz: omega_rad_s / TAU,
            spectrum_hz: dominant_frequency_hz(&t, &x),
            zero_crossings_hz,
        }
    }

    /// `1.0346 Hz = 0.50× driving by its spectrum's peak, 1.2868 Hz = 0.61× by its
    /// zero crossings (the thesis measurement)`, with `digits` decimals of Hz.
    pub fn describe(&self, digits: usize) -> String {
        let one = |f: Option<f64>, how: &str| match f {
            Some(f) => format!(
                "{f:.digits$} Hz = {:.2}× driving by {how}",
                f / self.driving_hz
            ),
            None => format!("none found by {how}"),
        };
        format!(
            "{}, {}",
            one(self.spectrum_hz, "its spectrum's peak"),
            one(
                self.zero_crossings_hz,
                "its zero crossings (the thesis measurement)"
            )
        )
    }
}

/// What a frequency figure draws against the driving frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// The thesis's reported transmissibility.
    Transmissibility,
    /// The body's dominant response frequency over the driving frequency.
    DominantRatio,
}

impl Quantity {
    /// Its column of the sweep table.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Transmissibility => "transmissibility",
            Quantity::DominantRatio => "dominant_ratio",
        }
    }

    /// Its axis, in words.
    pub fn axis(self) -> &'static str {
        match self {
            Quantity::Transmissibility => "transmissibility T = x_s / x_t amplitude (–)",
            Quantity::DominantRatio => "dominant response / driving frequency (–)",
        }
    }

    /// Its value at a point (none where the point has none).
    pub fn of(self, p: &SweepPoint) -> Option<f64> {
        match self {
            Quantity::Transmissibility => Some(p.transmissibility),
            Quantity::DominantRatio => p.dominant_ratio,
        }
    }
}

/// One of the figures against frequency: which curves, what of them, its files'
/// stem (`STEM.csv`, `.png`, `.svg`).
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyFigure {
    /// The files' stem.
    pub stem: &'static str,
    /// The plot's title.
    pub title: String,
    /// Its curves, in the legend's order.
    pub configurations: Vec<Configuration>,
    /// The configuration it is about, drawn as its subject.
    pub subject: Option<Configuration>,
    /// What it draws.
    pub quantity: Quantity,
    /// One line on what it shows.
    pub about: &'static str,
}

impl FrequencyFigure {
    /// Whether every configuration of the figure is among `curves`.
    pub fn covered_by(&self, curves: &[Curve]) -> bool {
        self.configurations.iter().all(|c| {
            curves
                .iter()
                .any(|k| k.configuration == SweepCurve::from(*c))
        })
    }

    /// The figure's curves among `curves`, in its order.
    pub fn curves(&self, curves: &[Curve]) -> Vec<Curve> {
        self.configurations
            .iter()
            .filter_map(|c| {
                curves
                    .iter()
                    .find(|k| k.configuration == SweepCurve::from(*c))
                    .cloned()
            })
            .collect()
    }
}

/// The figures against frequency, on `base` ([`base_parameters`]; the cut-off's
/// title names its frequency).
pub fn frequency_figures(base: &Parameters) -> Vec<FrequencyFigure> {
    use Configuration::{Accumulated, Closed, Law1, Law2, Law2Cutoff, Mechanical};
    let d_in = DEFAULT_OPEN_DIAMETER_M / M_PER_IN;
    let figure =
        |stem, title: String, configurations: &[Configuration], subject, quantity, about| {
            FrequencyFigure {
                stem,
                title,
                configurations: configurations.to_vec(),
                subject,
                quantity,
                about,
            }
        };
    vec![
        figure(
            "fig13-16-accumulated-vs-closed",
            format!("Figs. 13/16: accumulated ({d_in} in orifice) vs non-accumulated spring"),
            &[Closed, Accumulated],
            None,
            Quantity::Transmissibility,
            "transmissibility, accumulated vs non-accumulated (Figs. 13/16)",
        ),
        figure(
            "fig18-law1",
            "Fig. 18: control law 1 (closed above equilibrium) vs passive".into(),
            &[Law1, Closed, Accumulated],
            Some(Law1),
            Quantity::Transmissibility,
            "law 1 against both passive cases (Fig. 18)",
        ),
        figure(
            "fig18-law1-dominant-ratio",
            "Law 1: dominant response frequency / driving frequency".into(),
            &[Law1, Closed],
            Some(Law1),
            Quantity::DominantRatio,
            "law 1's subharmonics: dominant_ratio against frequency",
        ),
        figure(
            "fig22-law2",
            "Fig. 22: control law 2 (closed moving away from equilibrium) vs passive".into(),
            &[Law2, Closed, Accumulated],
            Some(Law2),
            Quantity::Transmissibility,
            "law 2 against both passive cases (Fig. 22)",
        ),
        figure(
            "law2-cutoff",
            format!(
                "Conclusions: law 2 with control cut off above {} rad/s (1.5 Hz)",
                base.control.cutoff_rad_s
            ),
            &[Law2Cutoff, Law2, Closed, Accumulated],
            Some(Law2Cutoff),
            Quantity::Transmissibility,
            "law 2 with the cut-off, the conclusions' proposal",
        ),
        figure(
            "fig23-air-vs-mechanical",
            "Fig. 23: air spring vs mechanical spring and dashpot".into(),
            &[Closed, Mechanical],
            None,
            Quantity::Transmissibility,
            "the closed air spring against the linear reference (Fig. 23)",
        ),
    ]
}

/// Where a time history is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drive {
    /// At the thesis's sample case, [`SAMPLE_HZ`].
    SampleHz,
    /// At law 1's second peak on its curve ([`law1_second_peak`]).
    Law1SecondPeak,
}

/// A time history the figures draw: a whole 12 s run of one configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HistoryFigure {
    /// The files' stem (`STEM.csv`, `.png`, `.svg`).
    pub stem: &'static str,
    /// The plot's heading (its title adds the frequency and T).
    pub heading: &'static str,
    /// The configuration run.
    pub configuration: Configuration,
    /// Where it is driven.
    pub drive: Drive,
}

/// The time histories: the non-accumulated spring at 1.3 Hz (Figs. 11/12), law 1
/// at its second peak (Figs. 19/20).
pub const HISTORY_FIGURES: [HistoryFigure; 2] = [
    HistoryFigure {
        stem: "fig11-12-time-history-1.3hz",
        heading: "Figs. 11/12: non-accumulated spring",
        configuration: Configuration::Closed,
        drive: Drive::SampleHz,
    },
    HistoryFigure {
        stem: "fig19-20-law1-high-frequency",
        heading: "Figs. 19/20: law 1",
        configuration: Configuration::Law1,
        drive: Drive::Law1SecondPeak,
    },
];

impl HistoryFigure {
    /// Its driving frequency (rad/s): law 1's second peak is on `curves`; the sample
    /// case needs none.
    pub fn omega_rad_s(&self, curves: &[Curve]) -> f64 {
        match self.drive {
            Drive::SampleHz => TAU * SAMPLE_HZ,
            Drive::Law1SecondPeak => law1_second_peak(curves).0,
        }
    }

    /// One line on what it shows, driven at `omega_rad_s` (`None`: not yet known).
    pub fn about(&self, omega_rad_s: Option<f64>) -> String {
        match (self.drive, omega_rad_s) {
            (Drive::SampleHz, _) => {
                "x_s, x_t and z of the non-accumulated spring at 1.3 Hz (Figs. 11/12)".to_string()
            }
            (Drive::Law1SecondPeak, Some(w)) => {
                format!("law 1 at its second peak, {:.3} Hz (Figs. 19/20)", w / TAU)
            }
            (Drive::Law1SecondPeak, None) => "law 1 at its second peak (Figs. 19/20)".to_string(),
        }
    }
}

/// The CSV of every curve the figures sweep.
pub const CURVES_FILE: &str = "transmissibility.csv";
/// The figures' summary, Markdown.
pub const SUMMARY_FILE: &str = "summary.md";

/// Every file the figures write: [`CURVES_FILE`], each figure's and time history's
/// CSV, PNG and SVG, [`SUMMARY_FILE`].
pub fn file_names(figures: &[FrequencyFigure]) -> Vec<String> {
    let mut names = vec![CURVES_FILE.to_string()];
    let stems = figures.iter().map(|f| f.stem);
    for stem in stems.chain(HISTORY_FIGURES.iter().map(|h| h.stem)) {
        for ext in ["csv", "png", "svg"] {
            names.push(format!("{stem}.{ext}"));
        }
    }
    names.push(SUMMARY_FILE.to_string());
    names
}
