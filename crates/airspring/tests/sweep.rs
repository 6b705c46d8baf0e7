//! Transmissibility sweeps on the thesis vehicle: the machinery (thread-count
//! independence, the shape of a passive sweep) and the thesis's findings (law 2's
//! peak, the cut-off, law 1's half-frequency second peak). Few points each, so
//! the file runs in about a second in release.

use std::f64::consts::TAU;

use airspring::analysis::reference::MechanicalReference;
use airspring::analysis::summary::summarize;
use airspring::analysis::sweep::{
    sweep, Curve, FrequencyGrid, Spacing, SweepCurve, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::params::Configuration;
use airspring::Parameters;

fn run(configs: &[Configuration], omegas: &[f64]) -> Vec<Curve> {
    let configs: Vec<SweepCurve> = configs.iter().map(|&c| c.into()).collect();
    let base = Parameters::thesis();
    sweep(
        &SweepSpec {
            base: &base,
            open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
            configurations: &configs,
            omegas_rad_s: omegas,
        },
        &|| {},
    )
    .unwrap()
}

fn peak(c: &Curve) -> f64 {
    c.points
        .iter()
        .map(|p| p.transmissibility)
        .fold(f64::MIN, f64::max)
}

#[test]
fn numbers_are_identical_for_one_and_two_threads() {
    let configs = [
        Configuration::Closed,
        Configuration::Law1,
        Configuration::Law2,
        Configuration::Mechanical,
    ];
    let omegas = [4.0, 9.0, 13.0];
    let in_pool = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| run(&configs, &omegas))
    };
    let one = in_pool(1);
    let two = in_pool(2);
    // Exact equality, field by field (no NaN can occur: PartialEq would fail on it).
    assert_eq!(one, two);
    assert_eq!(one.len(), configs.len());
    for (c, name) in one.iter().zip(["closed", "law1", "law2", "mechanical"]) {
        assert_eq!(c.label, name);
        let w: Vec<f64> = c.points.iter().map(|p| p.omega_rad_s).collect();
        assert_eq!(w, omegas, "points come back in input order");
    }
}

#[test]
fn passive_sweep_goes_to_one_at_low_and_below_one_well_above_resonance() {
    // Closed-spring resonance near 10 rad/s (MODEL.md); T → 1 as ω → 0 for any spring,
    // and T < 1 above √2 ω_n for a lightly damped one.
    let curves = run(
        &[Configuration::Closed, Configuration::Accumulated],
        &[1.5, 2.0, 10.0, 30.0, 40.0],
    );
    for c in &curves {
        let t: Vec<f64> = c.points.iter().map(|p| p.transmissibility).collect();
        assert!(
            (t[0] - 1.0).abs() < 0.05,
            "{}: T(1.5 rad/s) = {}",
            c.label,
            t[0]
        );
        assert!(
            (t[1] - 1.0).abs() < 0.06,
            "{}: T(2 rad/s) = {}",
            c.label,
            t[1]
        );
        assert!(
            t[0] <= t[1],
            "{}: T rises towards resonance: {t:?}",
            c.label
        );
        assert!(t[3] < 0.5 && t[4] < t[3], "{}: isolation: {t:?}", c.label);
        for p in &c.points {
            // Below resonance and well above it, the body follows the road's frequency.
            if let Some(r) = p.dominant_ratio {
                assert!(
                    (r - 1.0).abs() < 0.05 || p.omega_rad_s < 2.5,
                    "{}: {p:?}",
                    c.label
                );
            }
        }
    }
    assert!(
        curves[0].points[2].transmissibility > 3.0,
        "closed resonance"
    );
}

#[test]
fn law_2_peak_is_clearly_below_both_passive_peaks() {
    let omegas = FrequencyGrid::new(4.0, 16.0, 15, Spacing::Log)
        .unwrap()
        .omegas_rad_s();
    let curves = run(
        &[
            Configuration::Closed,
            Configuration::Accumulated,
            Configuration::Law2,
        ],
        &omegas,
    );
    let (closed, acc, law2) = (peak(&curves[0]), peak(&curves[1]), peak(&curves[2]));
    // Thesis mode: about 4.3, 1.9 and 1.3.
    assert!(
        law2 < 0.8 * closed.min(acc),
        "law 2 peak {law2}, closed {closed}, accumulated {acc}"
    );
}

#[test]
fn cutoff_is_at_or_below_law_2_above_one_and_a_half_hertz() {
    let omegas = [9.6, 12.0, 16.0, 24.0, 36.0, 50.0];
    let curves = run(&[Configuration::Law2, Configuration::Law2Cutoff], &omegas);
    for (l2, cut) in curves[0].points.iter().zip(&curves[1].points) {
        assert!(l2.frequency_hz > 1.5);
        assert!(
            cut.transmissibility <= l2.transmissibility,
            "at {} rad/s: cut-off {} > law 2 {}",
            l2.omega_rad_s,
            cut.transmissibility,
            l2.transmissibility
        );
    }
}

#[test]
fn law_1_has_a_second_peak_at_half_the_driving_frequency() {
    let omegas = FrequencyGrid::new(8.0, 20.0, 16, Spacing::Log)
        .unwrap()
        .omegas_rad_s();
    let c = &run(&[Configuration::Law1], &omegas)[0];
    let t: Vec<f64> = c.points.iter().map(|p| p.transmissibility).collect();
    // The valley after the main peak, then the second peak above it.
    let valley = (1..t.len() - 1)
        .find(|&i| t[i] < t[i - 1] && t[i] <= t[i + 1])
        .expect("a valley after the main peak");
    let second = (valley..t.len())
        .max_by(|&a, &b| t[a].total_cmp(&t[b]))
        .unwrap();
    let p = &c.points[second];
    assert!(second > valley, "{t:?}");
    assert!(
        t[second] > 1.5 * t[valley] && t[second] > 1.0,
        "second peak {} over valley {}: {t:?}",
        t[second],
        t[valley]
    );
    let r = p.dominant_ratio.expect("a dominant frequency");
    assert!((r - 0.5).abs() < 0.03, "dominant ratio {r} at {p:?}");
    // (The measurement's own `sprung_response_hz` is one period between the last two
    // upward crossings; at the onset of the subharmonic it wanders (1.31 Hz at
    // 12.5 rad/s where the spectrum says 0.99 Hz), which is why the spectrum is used.)
}

#[test]
fn summary_of_a_synthetic_curve_matches_its_analytic_values() {
    // m = 1 kg, k = (2π·1.5 Hz)² N/m, ζ = 0.1: the base-excitation curve, 100 log points.
    let wn = TAU * 1.5;
    let zeta = 0.1;
    let r = MechanicalReference {
        mass_kg: 1.0,
        stiffness_n_m: wn * wn,
        damping_n_s_m: 2.0 * zeta * wn,
    };
    let f: Vec<f64> = (0..100)
        .map(|i| 0.2 * (10.0f64 / 0.2).powf(i as f64 / 99.0))
        .collect();
    let t: Vec<f64> = f.iter().map(|&f| r.transmissibility(TAU * f)).collect();
    let s = summarize(&f, &t);
    // Peak of |(k + icω)/(k − mω² + icω)|: r_peak² = (sqrt(1 + 8ζ²) − 1)/(4ζ²).
    let r_peak = (((1.0 + 8.0 * zeta * zeta).sqrt() - 1.0) / (4.0 * zeta * zeta)).sqrt();
    let f_peak = 1.5 * r_peak;
    let t_peak = r.transmissibility(TAU * f_peak);
    let res = s.resonance_hz.unwrap();
    let pk = s.peak_transmissibility.unwrap();
    assert!(
        (res - f_peak).abs() / f_peak < 0.005,
        "resonance {res} vs {f_peak}"
    );
    assert!((pk - t_peak).abs() / t_peak < 0.01, "peak {pk} vs {t_peak}");
    for (got, at) in [
        (s.transmissibility_at_1hz, 1.0),
        (s.transmissibility_at_2hz, 2.0),
        (s.transmissibility_at_4hz, 4.0),
    ] {
        let want = r.transmissibility(TAU * at);
        let got = got.unwrap();
        assert!(
            (got - want).abs() / want < 0.01,
            "T({at} Hz) {got} vs {want}"
        );
    }
    // T = 1 at f = √2 f_n for any damping; below 1 from there to the grid's end.
    assert_eq!(s.below_one.len(), 1);
    let b = s.below_one[0];
    let cross = 1.5 * 2f64.sqrt();
    assert!((b.from_hz - cross).abs() / cross < 0.005, "{b:?}");
    assert!(b.to_is_grid_end && !b.from_is_grid_start, "{b:?}");
    assert_eq!(b.to_hz, 10.0);
}
