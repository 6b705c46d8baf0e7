//! Physics checks of the road inputs and ride metrics (issue 9), each against an
//! independent reference: ISO 8608's Gd(n), linear random-vibration theory, the
//! ISO 2631-1 table of Wk, closed forms, convergence.

mod common;

use std::f64::consts::TAU;

use airspring::analysis::linear_ride::LinearQuarterCar;
use airspring::analysis::ride::{comfort, vdv, WkFilter};
use airspring::analysis::road_ride::{ride, RideSpec};
use airspring::analysis::sweep::SweepCurve;
use airspring::excitation::{AnyTerrain, Iso8608Spec};
use airspring::measure::welch;
use airspring::params::{
    Configuration, IntegratorKind, Parameters, RoadClass, TerrainKind, TireContact,
};

fn road_params(class: RoadClass, speed: f64, length: f64) -> Parameters {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.solver.pressure_lag = None;
    p.terrain.kind = TerrainKind::Iso8608;
    p.terrain.road_class = class;
    p.terrain.speed_m_s = speed;
    p.terrain.length_m = length;
    p
}

#[test]
fn the_generated_road_lies_on_gd_in_every_octave_and_its_rms_is_the_integral() {
    // ISO 8608 class C over the standard band, 10 km at 20 m/s: the road the tire
    // sees (the terrain a run reads, FFT-synthesised and interpolated), exported as
    // `airspring road --out` writes it (io::road::write_road) every 1 ms = 0.02 m,
    // read back from the CSV and analysed by Welch with 2 km segments (resolution
    // 5e-4 cycles/m: 22 bins in the lowest octave). Amplitudes are deterministic
    // (random phases only), so band by band the only departures are the window's
    // leakage and the segments' phase interference.
    let spec = Iso8608Spec {
        gd_n0_m3: RoadClass::C.gd_n0_m3(),
        waviness: 2.0,
        band_cycles_m: (0.011, 2.83),
        length_m: 10_000.0,
        seed: 42,
    };
    let mut p = road_params(RoadClass::C, 20.0, spec.length_m);
    p.terrain.seed = spec.seed;
    let terrain = airspring::io::road::load_terrain(&p).unwrap();
    let (dt, dx) = (1e-3, 0.02);
    let mut csv = Vec::new();
    airspring::io::road::write_road(&terrain, spec.length_m / 20.0, dt, &mut csv).unwrap();
    let mut reader = csv::Reader::from_reader(csv.as_slice());
    let column = reader
        .headers()
        .unwrap()
        .iter()
        .position(|h| h == "height_m")
        .unwrap();
    let z: Vec<f64> = reader
        .records()
        .map(|r| r.unwrap()[column].parse().unwrap())
        .collect();
    let mut worst: f64 = 0.0;
    for (lo, hi, measured, expected) in common::octaves_against_gd(&z, dx, 2000.0, &spec) {
        let rel = measured / expected - 1.0;
        println!(
            "octave {lo:.4}–{hi:.4} cycles/m: {measured:.4e} vs ∫Gd {expected:.4e} m² ({rel:+.3})"
        );
        worst = worst.max(rel.abs());
    }
    assert!(worst < 0.15, "an octave is {worst} off Gd");
    let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
    let expected = spec.band_variance_m2(0.011, 2.83).sqrt();
    println!("rms {rms:.5e} m vs sqrt(∫Gd) {expected:.5e} m");
    // The harmonics' Σ A²/2 is the midpoint sum of ∫Gd on Δn = 1e-4: within 0.5%.
    assert!((rms / expected - 1.0).abs() < 0.005);
}

#[test]
fn a_small_ride_on_the_closed_spring_agrees_with_linear_random_vibration_theory() {
    // Class A at 20 m/s on the thesis vehicle's closed spring: travel rms ~4 mm of
    // a 0.27 m spring, where the isentropic spring is linear to ~1%. Reference: ∫|H|² Gd(f/v)/v df with
    // MODEL.md's linearised closed stiffness (analysis::linear_ride).
    let p = road_params(RoadClass::A, 20.0, 2000.0);
    let rides = ride(
        &RideSpec {
            base: &p,
            profile: None,
            distance_m: Some(2000.0),
            open_diameter_m: 0.0,
            settle_s: None,
        },
        &[SweepCurve::Named(Configuration::Closed)],
    )
    .unwrap();
    let m = rides[0].metrics;
    let AnyTerrain::Iso8608(road) = AnyTerrain::of(&p).unwrap() else {
        unreachable!()
    };
    let theory = LinearQuarterCar::closed(&p).random_road_rms(&road.spec, 20.0, 4000);
    for (what, sim, lin) in [
        (
            "body acceleration (m/s²)",
            m.comfort.body_accel_rms_m_s2,
            theory.body_accel_m_s2,
        ),
        (
            "Wk acceleration (m/s²)",
            m.comfort.body_accel_wk_rms_m_s2,
            theory.body_accel_wk_m_s2,
        ),
        ("travel (m)", m.travel_rms_m, theory.travel_m),
        (
            "dynamic tire force (N)",
            m.tire_force_dynamic_rms_n,
            theory.tire_force_n,
        ),
    ] {
        let rel = sim / lin - 1.0;
        println!("{what}: simulated {sim:.5e}, linear theory {lin:.5e} ({rel:+.4})");
        assert!(rel.abs() < 0.05, "{what}: {sim} vs {lin}");
    }
}

#[test]
fn wk_of_single_sines_reproduces_the_standards_table() {
    // ISO 2631-1 table of |Wk| (docs/STANDARDS.md). The tolerance, 1% (the
    // issue's): the table is the transfer functions rounded to three digits (up to
    // 0.38% at 80 Hz, 0.132 ± 0.0005), and the digital filter departs from the
    // analog Wk by frequency warping (tan(πf/fs) vs πf/fs); the rms of 20 s of a
    // sine after the filter's 0.4 Hz transient adds < 0.1%. At the rate rides
    // sample (1 kHz, `ride`'s samples and metrics) and at 2 kHz.
    let table = airspring::analysis::ride::WK_TABLE;
    for fs in [
        1.0 / airspring::analysis::road_ride::RIDE_OUTPUT_INTERVAL_S,
        2000.0,
    ] {
        for (f, w) in table {
            // Whole periods after a 20 s settle of the 0.4 Hz high-pass.
            let periods = (20.0 * f).ceil();
            let n = (periods / f * fs).round() as usize;
            let settle = (20.0 * fs) as usize;
            let x: Vec<f64> = (0..settle + n)
                .map(|i| (TAU * f * i as f64 / fs).sin())
                .collect();
            let y = WkFilter::apply(&x, fs);
            let tail = &y[settle..];
            let gain = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt()
                * std::f64::consts::SQRT_2;
            let rel = gain / w - 1.0;
            assert!(
                rel.abs() < 0.01,
                "{f} Hz at {fs} Hz: {gain:.4} vs the table's {w} ({rel:+.4})"
            );
        }
    }
}

#[test]
fn vdv_of_a_sine_is_its_closed_form() {
    // VDV = a (3T/8)^(1/4) for a sine of amplitude a over whole periods
    // (docs/STANDARDS.md): ∫ sin⁴ = 3T/8.
    let (a, f, fs, t) = (1.7, 3.0, 1000.0, 10.0);
    let x: Vec<f64> = (0..(t * fs) as usize)
        .map(|i| a * (TAU * f * i as f64 / fs).sin())
        .collect();
    let expected = a * (3.0 * t / 8.0).powf(0.25);
    assert!((vdv(&x, 1.0 / fs) / expected - 1.0).abs() < 1e-9);
    // Through comfort(), after the filter's 0.4 Hz transient: the weighted sine
    // has amplitude |Wk(3 Hz)| a (the filter at 1 kHz is within 0.1% there).
    let long: Vec<f64> = (0..(40.0 * fs) as usize)
        .map(|i| a * (TAU * f * i as f64 / fs).sin())
        .collect();
    let lt: Vec<f64> = (0..long.len()).map(|i| i as f64 / fs).collect();
    let c = comfort(&lt, &long, 30.0).unwrap();
    let aw = airspring::analysis::ride::wk_gain(f) * a;
    let expected = aw * (3.0 * c.duration_s / 8.0).powf(0.25);
    assert!(
        (c.vdv_wk_m_s1_75 / expected - 1.0).abs() < 0.01,
        "{} vs {expected}",
        c.vdv_wk_m_s1_75
    );
    assert!((c.crest_factor - std::f64::consts::SQRT_2).abs() < 0.02);
}

#[test]
fn a_bumps_travel_peak_converges_as_the_tolerance_shrinks() {
    // A 5 cm, 0.5 m half-cosine bump at 10 m/s on the closed spring: the peak travel
    // at rtol 1e-5, 1e-7, 1e-9 must settle (differences shrinking, the last < 1e-6 m).
    let mut peaks = Vec::new();
    for rtol in [1e-5, 1e-7, 1e-9] {
        let mut p = Parameters::thesis();
        p.solver.integrator = IntegratorKind::Adaptive;
        p.solver.rtol = rtol;
        p.solver.atol = rtol * 1e-3;
        p.terrain.kind = TerrainKind::Bump;
        p.terrain.speed_m_s = 10.0;
        let r = ride(
            &RideSpec {
                base: &p,
                profile: None,
                distance_m: Some(20.0),
                open_diameter_m: 0.0,
                settle_s: None,
            },
            &[SweepCurve::Named(Configuration::Closed)],
        )
        .unwrap();
        let m = r[0].metrics;
        peaks.push(m.travel_max_m.max(-m.travel_min_m));
    }
    let (d1, d2) = ((peaks[1] - peaks[0]).abs(), (peaks[2] - peaks[1]).abs());
    println!("bump travel peak {peaks:?}: differences {d1:.2e}, {d2:.2e}");
    assert!(peaks[2] > 0.005 && peaks[2] < 0.1, "{peaks:?}");
    assert!(d2 <= d1 && d2 < 1e-6, "{peaks:?}");
}

#[test]
fn a_unilateral_tire_on_a_class_e_road_lifts_off_and_never_pulls() {
    let mut p = road_params(RoadClass::E, 30.0, 600.0);
    p.vehicle.tire_contact = TireContact::Unilateral;
    let spec = RideSpec {
        base: &p,
        profile: None,
        distance_m: Some(600.0),
        open_diameter_m: 0.0,
        settle_s: None,
    };
    let r = &ride(&spec, &[SweepCurve::Named(Configuration::Closed)]).unwrap()[0];
    let events = r.report.events.unwrap();
    let min_force = r
        .samples
        .iter()
        .map(|s| s.tire_force_n)
        .fold(f64::INFINITY, f64::min);
    println!(
        "lift-off fraction {:.4}, {} lift-offs / {} touch-downs, least contact force {min_force:.3e} N",
        r.metrics.liftoff_fraction, events.liftoffs, events.touchdowns
    );
    assert!(r.metrics.liftoff_fraction > 0.0 && events.liftoffs > 0);
    assert!(events.touchdowns + 1 >= events.liftoffs);
    // Events are located to 1e-12 s: the force at a sample right at one is 0 to round-off.
    assert!(
        min_force >= -1e-6,
        "the road pulled the tire: {min_force} N"
    );
    // The same ride with the thesis's bilateral tire is pulled where this one flies.
    let mut b = p;
    b.vehicle.tire_contact = TireContact::Bilateral;
    let rb = &ride(
        &RideSpec { base: &b, ..spec },
        &[SweepCurve::Named(Configuration::Closed)],
    )
    .unwrap()[0];
    let pulled = rb.samples.iter().any(|s| s.tire_force_n < 0.0);
    assert!(
        pulled,
        "the bilateral tire should be pulled somewhere on this road"
    );
}

#[test]
fn the_fixed_step_model_decides_contact_at_every_evaluation_and_agrees_with_the_events() {
    // The same class-E ride with the thesis's fixed-step integrator (h = 0.2 ms),
    // where the stagewise model decides the contact at each evaluation: no pull
    // ever, and a lift-off fraction within 3% of the adaptive run's located events
    // (the fixed step resolves each flight to ±h of its ~10–50 ms).
    let mut p = road_params(RoadClass::E, 30.0, 300.0);
    p.vehicle.tire_contact = TireContact::Unilateral;
    let spec = RideSpec {
        base: &p,
        profile: None,
        distance_m: Some(300.0),
        open_diameter_m: 0.0,
        settle_s: None,
    };
    let closed = [SweepCurve::Named(Configuration::Closed)];
    let adaptive = ride(&spec, &closed).unwrap().remove(0);
    let mut f = p;
    f.solver.integrator = IntegratorKind::Thesis;
    f.solver.pressure_lag = Some(false);
    let fixed = ride(&RideSpec { base: &f, ..spec }, &closed)
        .unwrap()
        .remove(0);
    let least = fixed
        .samples
        .iter()
        .map(|s| s.tire_force_n)
        .fold(f64::INFINITY, f64::min);
    let (a, b) = (
        adaptive.metrics.liftoff_fraction,
        fixed.metrics.liftoff_fraction,
    );
    println!(
        "lift-off fraction: adaptive {a:.5} ({} evaluations), fixed step {b:.5} ({} evaluations); least force {least} N",
        adaptive.rhs_evaluations, fixed.rhs_evaluations
    );
    assert!(least >= 0.0);
    assert!(a > 0.05 && (b / a - 1.0).abs() < 0.03, "{a} vs {b}");
}

#[test]
fn h1_from_one_random_road_run_matches_the_sine_sweep_of_the_closed_spring() {
    // One 400 s class-A ride at 20 m/s on the closed spring (linear: travel ~4 mm);
    // H1 of body/tire by Welch (32.8 s segments, Δf = 0.031 Hz: resolution bias at the
    // resonance (B_r ≈ 2ζf ≈ 0.37 Hz) ≈ (1.5Δf/B_r)²/3 ≈ 0.5%; 23 averages) against
    // the adaptive sine sweep's transmissibility x_s/x_t (range ratio over a steady
    // cycle, at 1 mm: linear too) at five frequencies around the body resonance.
    // Tolerance 3%: H1's random error at coherence γ² ≥ 0.95 over 23 averages is
    // sqrt((1 − γ²)/(2 n γ²)) ≤ 3.4% at one standard deviation, and far less where
    // γ² ≈ 1 (Bendat & Piersol, Random Data, Table 9.6).
    let p = road_params(RoadClass::A, 20.0, 8000.0);
    let r = &ride(
        &RideSpec {
            base: &p,
            profile: None,
            distance_m: Some(8000.0),
            open_diameter_m: 0.0,
            settle_s: Some(0.0),
        },
        &[SweepCurve::Named(Configuration::Closed)],
    )
    .unwrap()[0];
    let fs = 1000.0;
    let tire: Vec<f64> = r.samples.iter().map(|s| s.tire_m).collect();
    let body: Vec<f64> = r.samples.iter().map(|s| s.body_m).collect();
    let road: Vec<f64> = r.samples.iter().map(|s| s.road_m).collect();
    let h = welch::frequency_response(&tire, &body, fs, 32768).unwrap();
    let hr = welch::frequency_response(&road, &body, fs, 32768).unwrap();
    let linear = LinearQuarterCar::closed(&p);
    for f in [0.8, 1.2, 1.5, 2.0, 3.0] {
        let k = (f / h[1].frequency_hz).round() as usize;
        let fk = h[k].frequency_hz;
        let mut q = Parameters::thesis();
        q.solver.integrator = IntegratorKind::Adaptive;
        q.terrain.amplitude_m = 1e-3;
        q.terrain.omega_rad_s = TAU * fk;
        q.run.duration_s = 40.0;
        let t = airspring::run::simulate(&q, &mut airspring::run::NoRecording)
            .unwrap()
            .transmissibility()
            .unwrap();
        let got = h[k].h1.norm();
        let body_road = linear.responses(fk).body.norm();
        println!(
            "{fk:.3} Hz: |H1 body/tire| {got:.4} (γ² {:.4}) vs sine sweep {t:.4}; |H1 body/road| {:.4} (γ² {:.4}) vs linear {body_road:.4}",
            h[k].coherence,
            hr[k].h1.norm(),
            hr[k].coherence
        );
        assert!(h[k].coherence > 0.95, "coherence {}", h[k].coherence);
        assert!((got / t - 1.0).abs() < 0.03, "{fk} Hz: {got} vs {t}");
        assert!((hr[k].h1.norm() / body_road - 1.0).abs() < 0.05);
    }
}

#[test]
fn law2_with_its_cutoff_on_a_road_follows_the_bodys_estimated_frequency() {
    // No driving frequency: the cut-off decides on the body's zero-crossing
    // frequency. With the cut-off far above any body frequency the law is law 2
    // exactly (same events, same metrics); far below, it is passive-open from the
    // second upward crossing on, so its ride is the accumulated spring's but for the
    // first second or so.
    let mut p = road_params(RoadClass::C, 20.0, 400.0);
    p.orifice.open_diameter_m = airspring::analysis::sweep::DEFAULT_OPEN_DIAMETER_M;
    let run = |p: &Parameters, c: Configuration| {
        ride(
            &RideSpec {
                base: p,
                profile: None,
                distance_m: Some(400.0),
                open_diameter_m: p.orifice.open_diameter_m,
                settle_s: Some(4.0),
            },
            &[SweepCurve::Named(c)],
        )
        .unwrap()
        .remove(0)
    };
    p.control.cutoff_rad_s = 1e3;
    let (high, law2) = (
        run(&p, Configuration::Law2Cutoff),
        run(&p, Configuration::Law2),
    );
    assert_eq!(high.metrics, law2.metrics);
    assert_eq!(high.report.events, law2.report.events);
    p.control.cutoff_rad_s = 0.1;
    let (low, acc) = (
        run(&p, Configuration::Law2Cutoff),
        run(&p, Configuration::Accumulated),
    );
    let (a, b) = (
        low.metrics.comfort.body_accel_wk_rms_m_s2,
        acc.metrics.comfort.body_accel_wk_rms_m_s2,
    );
    println!(
        "cut-off 0.1 rad/s: Wk rms {a:.5} vs accumulated {b:.5}; law 2: {:.5}",
        law2.metrics.comfort.body_accel_wk_rms_m_s2
    );
    assert!((a / b - 1.0).abs() < 0.01, "{a} vs {b}");
    assert!((a / law2.metrics.comfort.body_accel_wk_rms_m_s2 - 1.0).abs() > 0.02);
}

#[test]
fn one_chirp_run_gives_the_closed_springs_frequency_response() {
    // A 1 mm logarithmic chirp 0.5–20 Hz over 300 s on the closed spring (linear
    // at this amplitude): H1 of body/road from the one run (ride_response: Welch,
    // 32.8 s segments) against linear theory's |x_s/z| (LinearQuarterCar, the
    // linearised spring of MODEL.md), and body/tire against x_s/x_t of the same
    // theory, at frequencies across the body resonance and the wheel hop's flank.
    // Tolerance 5%: a chirp is not stationary, so near the resonance H1 is biased
    // by the sweep (the response lags the input by its ring-down while the
    // frequency moves; the log sweep passes 1.6 Hz at ≈ 0.02 Hz/s) and by the
    // 0.031 Hz resolution; observed: 3.0% at 1.62 Hz, ≤ 0.5% away from it.
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.solver.pressure_lag = None;
    p.terrain.kind = TerrainKind::Chirp;
    p.terrain.amplitude_m = 1e-3;
    p.terrain.start_frequency_hz = 0.5;
    p.terrain.end_frequency_hz = 20.0;
    p.terrain.sweep_duration_s = 300.0;
    p.terrain.sweep = airspring::params::SweepKind::Log;
    let r = &ride(
        &RideSpec {
            base: &p,
            profile: None,
            distance_m: None,
            open_diameter_m: 0.0,
            settle_s: Some(0.0),
        },
        &[SweepCurve::Named(Configuration::Closed)],
    )
    .unwrap()[0];
    let h = airspring::analysis::road_ride::ride_response(r).unwrap();
    assert_eq!(h.segment_len, 32_768);
    let linear = LinearQuarterCar::closed(&p);
    let mut worst = 0.0f64;
    for f in [0.8, 1.0, 1.3, 1.6, 2.0, 3.0, 5.0] {
        let k = h
            .body_road
            .partition_point(|q| q.frequency_hz < f)
            .min(h.body_road.len() - 1);
        let (road, tire) = (h.body_road[k], h.body_tire[k]);
        let lin = linear.responses(road.frequency_hz);
        let want_road = lin.body.norm();
        let want_tire = (lin.body / lin.tire).norm();
        let (er, et) = (
            road.h1.norm() / want_road - 1.0,
            tire.h1.norm() / want_tire - 1.0,
        );
        println!(
            "{:.3} Hz: |x_s/z| {:.4} vs {want_road:.4} ({er:+.4}, γ² {:.4}); |x_s/x_t| {:.4} vs {want_tire:.4} ({et:+.4})",
            road.frequency_hz,
            road.h1.norm(),
            road.coherence,
            tire.h1.norm()
        );
        worst = worst.max(er.abs()).max(et.abs());
        assert!(road.coherence > 0.9, "γ² {} at {f} Hz", road.coherence);
    }
    assert!(worst < 0.05, "worst {worst}");
}
