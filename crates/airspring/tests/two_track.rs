//! Physics checks of the two-track roads (issue 21, MODEL.md "Two-track roads"):
//! each track on ISO 8608's Gd(n), the left–right coherence on the isotropic
//! surface's model, and the rear wheels' input the fronts' delayed by L/v.

mod common;

use std::f64::consts::TAU;

use airspring::excitation::iso8608::isotropic_correlation;
use airspring::excitation::{
    AnyTerrain, AnyTwoTrack, Iso8608Spec, Terrain, Track, TwoTrackTerrain,
};
use airspring::io::road::{write_road, write_two_track_road};
use airspring::measure::welch;
use airspring::params::names::{RoadSide, TrackLayout};
use airspring::params::{Parameters, RoadClass, TerrainKind};

const TRACK_M: f64 = 1.5;

fn road_params(length_m: f64, seed: u64) -> Parameters {
    let mut p = Parameters::thesis();
    p.terrain.kind = TerrainKind::Iso8608;
    p.terrain.road_class = RoadClass::C;
    p.terrain.speed_m_s = 20.0;
    p.terrain.length_m = length_m;
    p.terrain.seed = seed;
    p
}

fn spec_of(p: &Parameters) -> Iso8608Spec {
    let t = &p.terrain;
    Iso8608Spec {
        gd_n0_m3: t.gd_n0_used_m3(),
        waviness: t.waviness,
        band_cycles_m: (t.min_frequency_cycles_m, t.max_frequency_cycles_m),
        length_m: t.length_m,
        seed: t.seed,
    }
}

/// The columns `names` of a CSV, as numbers.
fn columns(csv: &[u8], names: &[&str]) -> Vec<Vec<f64>> {
    let mut reader = csv::Reader::from_reader(csv);
    let header = reader.headers().unwrap().clone();
    let index: Vec<usize> = names
        .iter()
        .map(|n| header.iter().position(|h| h == *n).expect(n))
        .collect();
    let mut out = vec![Vec::new(); names.len()];
    for r in reader.records() {
        let r = r.unwrap();
        for (o, &i) in out.iter_mut().zip(&index) {
            o.push(r[i].parse().unwrap());
        }
    }
    out
}

#[test]
fn each_track_lies_on_gd_in_every_octave_and_the_left_is_the_single_track_road() {
    // The single-track test's road (class C, 10 km at 20 m/s, every 1 ms = 0.02 m,
    // Welch with 2 km segments), written by `airspring road --out`'s writer with
    // its tracks 1.5 m apart and read back from the CSV.
    let p = road_params(10_000.0, 42);
    let spec = spec_of(&p);
    let road = AnyTwoTrack::of(&p, TRACK_M).unwrap();
    assert!(!road.is_identical());
    let (dt, dx) = (1e-3, 0.02);
    let duration = spec.length_m / 20.0;
    let mut csv = Vec::new();
    write_two_track_road(&road, duration, dt, &mut csv).unwrap();
    let tracks = columns(&csv, &["left_height_m", "right_height_m"]);
    for (name, z) in ["left", "right"].iter().zip(&tracks) {
        let mut worst: f64 = 0.0;
        for (lo, hi, measured, expected) in common::octaves_against_gd(z, dx, 2000.0, &spec) {
            let rel = measured / expected - 1.0;
            println!("{name} octave {lo:.4}–{hi:.4} cycles/m: {measured:.4e} vs ∫Gd {expected:.4e} m² ({rel:+.3})");
            worst = worst.max(rel.abs());
        }
        assert!(worst < 0.15, "{name}: an octave is {worst} off Gd");
        let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
        let expected = spec.band_variance_m2(0.011, 2.83).sqrt();
        assert!(
            (rms / expected - 1.0).abs() < 0.005,
            "{name}: rms {rms} vs {expected}"
        );
    }
    // The left track is the single-track road of the same spec, bit for bit: a
    // quarter car's results do not move.
    let single = AnyTerrain::of(&p).unwrap();
    assert_eq!(road.road_of(Track::Left), &single);
    let mut one = Vec::new();
    write_road(&single, duration, dt, &mut one).unwrap();
    let single_z = columns(&one, &["height_m"]).remove(0);
    assert!(single_z
        .iter()
        .zip(&tracks[0])
        .all(|(a, b)| a.to_bits() == b.to_bits()));
    // The tracks differ, and by the model's amount: var(z_L − z_R) = 2 ∫ Gd (1 − ρ) dn.
    let diff: f64 = tracks[0]
        .iter()
        .zip(&tracks[1])
        .map(|(l, r)| (l - r) * (l - r))
        .sum::<f64>()
        / tracks[0].len() as f64;
    let expected: f64 = spec
        .harmonics()
        .iter()
        .map(|&(n, a, _)| a * a * (1.0 - isotropic_correlation(2.0, n, TRACK_M)))
        .sum();
    println!("var(z_L − z_R) {diff:.5e} vs Σ A² (1 − ρ) {expected:.5e} m²");
    assert!((diff / expected - 1.0).abs() < 0.005);
}

#[test]
fn the_estimated_coherence_matches_the_isotropic_model_within_the_estimators_confidence() {
    // Welch's γ² of the two tracks (200 m segments, half overlapping: 99 averages
    // over 10 km) against ρ(n)² of MODEL.md's model, from 0.02 to 1 cycles/m, in
    // bands of 20 neighbouring bins. For a Gaussian process the estimator is biased
    // up by (1 − γ²)²/n_d (Bendat & Piersol 2010, Eq. 9.72; n_d the independent
    // averages); harmonics of fixed amplitude scatter less, so the bias lies
    // between 0 and that. Each band's mean of γ̂² − ρ² must lie in [0, bias] within
    // 4 standard errors (the bins' own scatter over √20); and the co-spectrum
    // ratio Re G_LR / sqrt(G_LL G_RR), unbiased, on ρ within 4 standard errors.
    let p = road_params(10_000.0, 7);
    let road = AnyTwoTrack::of(&p, TRACK_M).unwrap();
    let dx = 0.05;
    let samples = (10_000.0 / dx) as usize;
    let (left, right): (Vec<f64>, Vec<f64>) = (0..samples)
        .map(|i| {
            let t = i as f64 * dx / 20.0;
            (
                road.track(Track::Left, t).z_m,
                road.track(Track::Right, t).z_m,
            )
        })
        .unzip();
    let s = welch::cross_spectra(&left, &right, 1.0 / dx, (200.0 / dx) as usize).unwrap();
    // Welch 1967: half-overlapping Hann segments correlate by 1/6, so K of them
    // average like K/(1 + 2/36) independent ones.
    let n_d = s.segments as f64 / (1.0 + 2.0 / 36.0);
    // (n, γ̂² − ρ², the bias bound, Re ratio − ρ) bin by bin.
    let residuals: Vec<[f64; 4]> = (0..s.frequency_hz.len())
        .filter(|&k| (0.02..=1.0).contains(&s.frequency_hz[k]))
        .map(|k| {
            let n = s.frequency_hz[k];
            let norm = (s.gxx[k] * s.gyy[k]).sqrt();
            let measured = s.gxy[k].norm_sqr() / (norm * norm);
            let rho = isotropic_correlation(2.0, n, TRACK_M);
            let g2 = rho * rho;
            assert!(
                (measured - g2).abs() < 0.2,
                "n = {n:.3} cycles/m: γ² = {measured:.4} vs the model's {g2:.4}"
            );
            [
                n,
                measured - g2,
                (1.0 - g2).powi(2) / n_d,
                s.gxy[k].re / norm - rho,
            ]
        })
        .collect();
    assert!(residuals.len() >= 190, "{}", residuals.len());
    let mean_and_error = |band: &[[f64; 4]], i: usize| {
        let m = band.len() as f64;
        let mean = band.iter().map(|r| r[i]).sum::<f64>() / m;
        let sd = (band.iter().map(|r| (r[i] - mean).powi(2)).sum::<f64>() / (m - 1.0)).sqrt();
        (mean, sd / m.sqrt())
    };
    for band in residuals.chunks_exact(20) {
        let (lo, hi) = (band[0][0], band[band.len() - 1][0]);
        let (g, g_se) = mean_and_error(band, 1);
        let (bias, _) = mean_and_error(band, 2);
        let (c, c_se) = mean_and_error(band, 3);
        println!("{lo:.3}–{hi:.3} cycles/m: γ̂² − ρ² {g:+.4} ± {g_se:.4} (bias ≤ {bias:.4}); Re ratio − ρ {c:+.4} ± {c_se:.4}");
        assert!(
            g > -4.0 * g_se && g < bias + 4.0 * g_se,
            "{lo:.3}–{hi:.3} cycles/m: γ̂² is {g} off the model"
        );
        assert!(
            c.abs() < 4.0 * c_se,
            "{lo:.3}–{hi:.3} cycles/m: the co-spectrum is {c} off ρ"
        );
    }
    // At the longest wavelengths the tracks are one, at the shortest independent.
    let at = |n: f64| {
        let k = s.frequency_hz.iter().position(|f| *f >= n).unwrap();
        s.gxy[k].norm_sqr() / (s.gxx[k] * s.gyy[k])
    };
    assert!(
        at(0.015) > 0.9 && at(2.0) < 0.1,
        "{} {}",
        at(0.015),
        at(2.0)
    );
}

#[test]
fn the_rear_input_is_the_fronts_delayed_by_wheelbase_over_speed() {
    // A rear wheel asks its track for t − L/v (MODEL.md "Two-track roads"): it
    // meets the front's road L behind, exactly, so the front–rear cross-spectrum
    // is a pure delay, phase −2π n L (conj(front)·rear), coherence 1 up to the
    // window's bias for a delay of L/v against 200 m segments.
    let p = road_params(2_000.0, 3);
    let road = AnyTwoTrack::of(&p, TRACK_M).unwrap();
    let AnyTerrain::Iso8608(left) = road.road_of(Track::Left) else {
        unreachable!()
    };
    let AnyTerrain::Iso8608(right) = road.road_of(Track::Right) else {
        unreachable!()
    };
    let (v, wheelbase) = (20.0, 2.5);
    let delay = wheelbase / v;
    let rms = spec_of(&p).band_variance_m2(0.011, 2.83).sqrt();
    let dt = 1e-3;
    let mut front = Vec::new();
    let mut rear = Vec::new();
    for k in 0..(2_000.0 / v / dt) as usize {
        let t = k as f64 * dt;
        for (track, grid) in [(Track::Left, left), (Track::Right, right)] {
            let r = road.track(track, t - delay);
            // The road L behind the front wheel's point, to the interpolation's round-off.
            let (z, dz) = grid.at_distance(v * t - wheelbase);
            assert!((r.z_m - z).abs() < 1e-12 * rms, "{track:?} at {t}");
            assert!((r.zdot_m_s - v * dz).abs() < 1e-9 * v * rms * TAU * 2.83);
        }
        front.push(road.track(Track::Left, t).z_m);
        rear.push(road.track(Track::Left, t - delay).z_m);
    }
    let s = welch::cross_spectra(&front, &rear, 1.0 / dt, 10_000).unwrap();
    let mut checked = 0;
    for k in 0..s.frequency_hz.len() {
        let n = s.frequency_hz[k] / v;
        if !(0.05..=2.0).contains(&n) {
            continue;
        }
        let g = s.gxy[k];
        let coherence = g.norm_sqr() / (s.gxx[k] * s.gyy[k]);
        let expected = -TAU * n * wheelbase;
        let off = (g.arg() - expected).rem_euclid(TAU);
        let off = off.min(TAU - off);
        assert!(off < 0.02, "n = {n:.3}: phase off by {off} rad");
        assert!(coherence > 0.98, "n = {n:.3}: γ² = {coherence}");
        checked += 1;
    }
    assert!(checked > 50, "{checked}");
}

#[test]
fn identical_tracks_one_sided_bumps_twists_and_two_track_profiles_give_their_tracks() {
    // tracks=identical: both tracks the single-track road (no roll input).
    let mut p = road_params(500.0, 11);
    p.terrain.tracks = TrackLayout::Identical;
    let road = AnyTwoTrack::of(&p, TRACK_M).unwrap();
    assert!(road.is_identical());
    let single = AnyTerrain::of(&p).unwrap();
    for k in 0..1000 {
        let t = k as f64 * 0.0237;
        assert_eq!(road.track(Track::Left, t), single.road(t));
        assert_eq!(road.track(Track::Right, t), single.road(t));
    }
    // A bump on the left track: the right is level; the breakpoints are the bump's.
    let mut b = Parameters::thesis();
    b.terrain.kind = TerrainKind::Bump;
    b.terrain.side = RoadSide::Left;
    b.terrain.speed_m_s = 10.0;
    let road = AnyTwoTrack::of(&b, TRACK_M).unwrap();
    let top = (b.terrain.start_distance_m + b.terrain.bump_length_m / 2.0) / 10.0;
    assert!((road.track(Track::Left, top).z_m - b.terrain.height_m).abs() < 1e-15);
    assert_eq!(road.track(Track::Right, top).z_m, 0.0);
    assert_eq!(road.next_breakpoint_s(0.0), Some(0.5));
    // A quarter car (the left track) on a right-side bump sees level road.
    b.terrain.side = RoadSide::Right;
    assert_eq!(AnyTerrain::of(&b).unwrap().road(top).z_m, 0.0);
    // A twist: opposite sines, the left the sine of the same settings.
    let mut w = Parameters::thesis();
    w.terrain.kind = TerrainKind::Twist;
    let road = AnyTwoTrack::of(&w, TRACK_M).unwrap();
    let mut sine = w;
    sine.terrain.kind = TerrainKind::Sine;
    let sine = AnyTerrain::of(&sine).unwrap();
    for k in 0..100 {
        let t = k as f64 * 0.0731;
        let (l, r) = (road.track(Track::Left, t), road.track(Track::Right, t));
        assert_eq!(l, sine.road(t));
        assert_eq!((r.z_m, r.zdot_m_s), (-l.z_m, -l.zdot_m_s));
    }
    assert_eq!(road.driving_frequency_rad_s(), Some(w.terrain.omega_rad_s));
    // A profile of two tracks gives each its own; of one, both the same.
    let two = airspring::io::road::parse_profile(
        "distance_m,left_height_m,right_height_m\n0,0,0\n10,0.01,-0.02\n",
    )
    .unwrap();
    let mut pr = Parameters::thesis();
    pr.terrain.kind = TerrainKind::Profile;
    pr.terrain.speed_m_s = 10.0;
    let road = AnyTwoTrack::with_profile(&pr, Some(&two), TRACK_M).unwrap();
    assert!((road.track(Track::Left, 0.5).z_m - 0.005).abs() < 1e-15);
    assert!((road.track(Track::Right, 0.5).z_m + 0.01).abs() < 1e-15);
    let one = airspring::io::road::parse_profile("distance_m,height_m\n0,0\n10,0.01\n").unwrap();
    assert!(AnyTwoTrack::with_profile(&pr, Some(&one), TRACK_M)
        .unwrap()
        .is_identical());
    // A track width that is none is refused, naming it.
    for bad in [-1.0, f64::NAN, 1e9] {
        let e = AnyTwoTrack::of(&p, bad).unwrap_err().to_string();
        assert!(e.contains("two tracks' distance"), "{e}");
    }
}
