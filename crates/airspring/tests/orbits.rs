//! Periodic orbits by shooting (issue 13, items 2 and 3): the variational Jacobian
//! against central differences of the flow map, the closed spring against linear
//! theory and a long brute-force run, law 1's period doubling against the
//! brute-force sweep's `dominant_ratio`.

use std::f64::consts::TAU;

use airspring::analysis::continuation::{sweep_continued, Direction};
use airspring::analysis::linear_ride::LinearQuarterCar;
use airspring::analysis::orbits::{
    follow_orbits, settle, shoot, BifurcationKind, Orbit, ShootingOptions,
};
use airspring::analysis::sweep::{SweepCurve, SweepSpec};
use airspring::model::HybridCar;
use airspring::params::{Configuration, IntegratorKind, LawKind, Parameters};
use airspring::physics::State;
use airspring::run::variational::{flow_map, FlowMapOptions};
use airspring::run::{simulate, NoRecording};
use nalgebra::DMatrix;

/// The thesis vehicle, adaptive, under `law` with the 0.5 in orifice at `omega`.
fn car(law: LawKind, diameter_m: f64, omega: f64) -> Parameters {
    let mut p = Parameters::thesis();
    p.control.law = law;
    p.orifice.open_diameter_m = diameter_m;
    p.terrain.omega_rad_s = omega;
    p.solver.integrator = IntegratorKind::Adaptive;
    p
}

fn closed(omega: f64) -> Parameters {
    car(LawKind::Passive, 0.0, omega)
}

fn law1(omega: f64) -> Parameters {
    car(LawKind::Position, 0.0127, omega)
}

fn phi(
    p: &Parameters,
    x: &State,
    tau: f64,
    jacobian: bool,
) -> airspring::run::variational::FlowMap {
    let options = FlowMapOptions {
        jacobian,
        ..FlowMapOptions::default()
    };
    flow_map(p, HybridCar::of(p).unwrap(), x, tau, &options).unwrap()
}

/// The largest difference between the variational Jacobian and central differences
/// of the flow map, each entry scaled by the sizes of its components
/// (`J_ij s_j / s_i`), over the largest scaled entry.
fn jacobian_error(p: &Parameters, x: &State, tau: f64) -> (f64, u64) {
    let f = phi(p, x, tau, true);
    let m = f.jacobian.unwrap();
    let n = m.nrows();
    // Sizes: the drive's amplitude, amplitude × ω, the spring's air.
    let a = p.terrain.amplitude_m;
    let s: Vec<f64> = (0..n)
        .map(|j| match j {
            0 | 2 => a,
            1 | 3 => a * p.terrain.omega_rad_s,
            _ => x.0[j].abs(),
        })
        .collect();
    let mut fd = DMatrix::zeros(n, n);
    for j in 0..n {
        // 1e-5 of the component's size: well above the flow map's own error
        // (rtol 1e-10), small enough that the sequence of events does not change.
        let e = 1e-5 * s[j];
        let (mut xp, mut xm) = (*x, *x);
        xp.0[j] += e;
        xm.0[j] -= e;
        let (fp, fm) = (phi(p, &xp, tau, false), phi(p, &xm, tau, false));
        assert_eq!((fp.events, fm.events), (f.events, f.events));
        for i in 0..n {
            fd[(i, j)] = (fp.state.0[i] - fm.state.0[i]) / (2.0 * e);
        }
    }
    let (mut worst, mut big) = (0.0f64, 0.0f64);
    for i in 0..n {
        for j in 0..n {
            let scale = s[j] / s[i];
            worst = worst.max((m[(i, j)] - fd[(i, j)]).abs() * scale);
            big = big.max(fd[(i, j)].abs() * scale);
        }
    }
    if std::env::var("ORB_DEBUG").is_ok() {
        println!("var {m:.6e}\nfd {fd:.6e}");
    }
    (worst / big, f.events)
}

#[test]
fn jacobian_of_the_closed_spring_matches_finite_differences() {
    let p = closed(6.0);
    let (x, _) = settle(&p, 6.0).unwrap();
    let (err, _) = jacobian_error(&p, &x, TAU / 6.0);
    assert!(err < 1e-5, "relative error {err:e}");
}

#[test]
fn jacobian_through_law_1s_switches_and_dead_band_matches_finite_differences() {
    // Law 1 opens and closes the orifice at x_s = 0 and the flow meets the dead
    // band's edges: the saltation matrices carry the Jacobian through each event.
    for (omega, k) in [(8.0, 1.0), (14.0, 2.0)] {
        let p = law1(omega);
        let (mut x, _) = settle(&p, omega).unwrap();
        // The settled state slides on a dead-band edge at phase 0, where the flow map
        // is not differentiable in the air (MODEL.md): start 2e-4 of the air inside
        // the band instead.
        let u = HybridCar::of(&p).unwrap().pressure_offset(&x);
        x.0[4] *= 1.0 + 2e-4 * u.signum();
        let (err, events) = jacobian_error(&p, &x, k * TAU / omega);
        assert!(events >= 4, "{events} events at {omega} rad/s");
        assert!(
            err < 1e-4,
            "relative error {err:e} at {omega} rad/s ({events} events)"
        );
    }
}

#[test]
fn small_closed_spring_orbit_converges_to_the_linear_two_mass_transmissibility() {
    // The air spring is nonlinear in the stroke: the orbit's |X_s|/|X_t| tends to the
    // linearised quarter car's (analysis::linear_ride, Eqs. 18–19 linearised) as the
    // road amplitude goes to 0, the error in proportion to it.
    let omega = 8.0;
    let lin = LinearQuarterCar::closed(&closed(omega)).responses(omega / TAU);
    let expected = lin.body.norm() / lin.tire.norm();
    let mut errors = Vec::new();
    for a in [1e-3, 1e-4] {
        let mut p = closed(omega);
        p.terrain.amplitude_m = a;
        let (x, _) = settle(&p, omega).unwrap();
        let o = shoot(&p, omega, 1, &x, &ShootingOptions::default()).unwrap();
        assert!(o.air_conserved && o.stable, "{o:?}");
        errors.push((o.transmissibility - expected).abs() / expected);
    }
    assert!(errors[1] < 2e-4, "{errors:?} (linear T {expected})");
    assert!(
        errors[1] < 0.2 * errors[0],
        "error not shrinking with amplitude: {errors:?}"
    );
}

/// The linearised closed car's eigenvalues (state x_s, v_s, x_t, v_t).
fn linear_eigenvalues(p: &Parameters) -> Vec<num_complex::Complex64> {
    let c = LinearQuarterCar::closed(p);
    let (ms, mt) = (c.sprung_mass_kg, c.tire_mass_kg);
    let (ks, cs, kt, ct) = (
        c.spring_stiffness_n_m,
        c.spring_damping_n_s_m,
        c.tire_stiffness_n_m,
        c.tire_damping_n_s_m,
    );
    #[rustfmt::skip]
    let a = DMatrix::from_row_slice(4, 4, &[
        0.0, 1.0, 0.0, 0.0,
        -ks / ms, -cs / ms, ks / ms, cs / ms,
        0.0, 0.0, 0.0, 1.0,
        ks / mt, cs / mt, -(ks + kt) / mt, -(cs + ct) / mt,
    ]);
    a.complex_eigenvalues().iter().copied().collect()
}

#[test]
fn closed_spring_multipliers_are_exp_lambda_t_of_the_linear_system() {
    let omega = 8.0;
    let mut p = closed(omega);
    p.terrain.amplitude_m = 1e-4;
    let (x, _) = settle(&p, omega).unwrap();
    let o = shoot(&p, omega, 1, &x, &ShootingOptions::default()).unwrap();
    // The constant air charge's trivial multiplier is left out: four remain.
    assert!(o.air_conserved);
    assert_eq!(o.multipliers.len(), 4);
    let t = TAU / omega;
    for lambda in linear_eigenvalues(&p) {
        let mu = (lambda * t).exp();
        let nearest = o
            .multipliers
            .iter()
            .map(|m| (num_complex::Complex64::new(m.re, m.im) - mu).norm())
            .fold(f64::INFINITY, f64::min);
        // The body pair has |μ| ≈ 0.6; the tire pair ≈ 1e-6: 1e-4 of the body's is
        // the nonlinearity at 0.1 mm.
        assert!(
            nearest < 1e-3 * mu.norm().max(0.1),
            "exp(λT) = {mu}, multipliers {:?}",
            o.multipliers
        );
    }
}

#[test]
fn closed_spring_orbit_has_the_long_run_transmissibility() {
    let omega = 6.0;
    let mut p = closed(omega);
    let (x, _) = settle(&p, omega).unwrap();
    let o = shoot(&p, omega, 1, &x, &ShootingOptions::default()).unwrap();
    // The brute force: 200 s from rest at tight tolerances, measured on the steady
    // cycle's located extremes.
    p.solver.rtol = 1e-11;
    p.solver.atol = 1e-14;
    p.solver.steady_state_tolerance = 1e-10;
    p.run.duration_s = 200.0;
    let r = simulate(&p, &mut NoRecording).unwrap();
    let brute = r.transmissibility().unwrap();
    assert!(
        (o.transmissibility - brute).abs() < 1e-6,
        "shooting {} brute force {brute}",
        o.transmissibility
    );
}

fn first_half(points: &[airspring::analysis::sweep::SweepPoint]) -> Option<f64> {
    points
        .iter()
        .find(|p| p.dominant_ratio.is_some_and(|r| (r - 0.5).abs() < 0.05))
        .map(|p| p.omega_rad_s)
}

#[test]
fn law_1_period_doubles_where_the_swept_rig_first_shows_half_the_driving_frequency() {
    let omegas: Vec<f64> = (0..=6).map(|i| 12.0 + 0.4 * f64::from(i)).collect();
    let p = law1(omegas[0]);
    let d = follow_orbits(&p, &omegas, &ShootingOptions::default(), &|_| {}).unwrap();
    let pd = d
        .bifurcations
        .iter()
        .find(|b| b.kind == BifurcationKind::PeriodDoubling)
        .copied()
        .unwrap_or_else(|| panic!("no period doubling: {:?}", d.bifurcations));
    assert!(pd.multiplier < -1.0);
    // The period-1 branch is stable below it and unstable above.
    let b1 = &d.branches[0];
    assert_eq!(b1.period_multiple, 1);
    let stable = |o: &Orbit| o.stable;
    assert!(b1
        .points
        .iter()
        .filter(|o| o.omega_rad_s < pd.omega_rad_s)
        .all(stable));
    assert!(!b1
        .points
        .iter()
        .filter(|o| o.omega_rad_s > pd.omega_rad_s)
        .any(stable));
    // A doubled branch was switched to.
    assert!(d
        .branches
        .iter()
        .any(|b| b.period_multiple == 2 && b.points.iter().any(stable)));
    // The brute force swept up as a rig is (each frequency from the last one's
    // steady state) stays on the period-1 orbit while it is stable and first shows
    // dominant_ratio 0.5 within one step after the period doubling.
    let mut base = Parameters::thesis();
    base.solver.integrator = IntegratorKind::Adaptive;
    // Long enough for the rig to settle on the half-frequency orbit after it leaves
    // the period-1 one (the 12 s default ends in that transient at 14 rad/s).
    base.run.duration_s = 40.0;
    let spec = SweepSpec {
        base: &base,
        open_diameter_m: 0.0127,
        configurations: &[SweepCurve::Named(Configuration::Law1)],
        omegas_rad_s: &omegas,
    };
    let up = sweep_continued(&spec, Direction::Up, &|| {}).unwrap();
    let w_up = first_half(&up[0].points).expect("the up-sweep reaches the half-frequency branch");
    let step = omegas[1] - omegas[0];
    // The shot half-frequency branch is stable from 13.7 rad/s (its own multiplier
    // through −1 there); the up-sweep first shows 1/2 at the first grid frequency
    // where it is, one grid step after the first frequency past the period doubling
    // (at 13.6 rad/s the rig lands on another, coexisting period-1 orbit: T 0.76, not
    // the followed branch's 0.54).
    let half: Vec<&Orbit> = d
        .branches
        .iter()
        .filter(|b| b.period_multiple == 2)
        .flat_map(|b| &b.points)
        .collect();
    let first_stable_half = half
        .iter()
        .filter(|o| o.stable)
        .map(|o| o.omega_rad_s)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(w_up, first_stable_half);
    assert!(
        w_up > pd.omega_rad_s && w_up - pd.omega_rad_s <= 2.0 * step,
        "period doubling at {} rad/s, up-sweep's first 1/2 at {w_up}",
        pd.omega_rad_s
    );
    // Where both are on the half-frequency orbit, the brute force measures its
    // transmissibility (to its steady-state tolerance, 1e-3).
    for o in half.iter().filter(|o| o.stable) {
        let q = up[0]
            .points
            .iter()
            .find(|q| q.omega_rad_s == o.omega_rad_s)
            .unwrap();
        assert!(
            (q.transmissibility - o.transmissibility).abs() < 2e-3 * o.transmissibility,
            "at {} rad/s: sweep {} orbit {}",
            o.omega_rad_s,
            q.transmissibility,
            o.transmissibility
        );
    }
}

#[test]
fn a_complex_pair_that_splits_past_minus_one_still_switches_to_the_doubled_branch() {
    // On a 1 rad/s grid law 1's complex pair (|μ| 0.84 at 13 rad/s) has met on the
    // negative axis and split by 14 rad/s into −1.53 and −0.51: the one nearest −1
    // is the one that stayed inside. The crossing is the one past −1.
    let omegas: Vec<f64> = (8..=16).map(f64::from).collect();
    let d = follow_orbits(&law1(8.0), &omegas, &ShootingOptions::default(), &|_| {}).unwrap();
    let pd = d
        .bifurcations
        .iter()
        .find(|b| b.kind == BifurcationKind::PeriodDoubling)
        .unwrap_or_else(|| panic!("no period doubling: {:?}", d.bifurcations));
    assert!(pd.multiplier < -1.0, "reported {}", pd.multiplier);
    let at_14 = d.branches[0]
        .points
        .iter()
        .find(|o| o.omega_rad_s == 14.0)
        .unwrap();
    assert_eq!(at_14.multipliers[0].re, pd.multiplier);
    assert!(d
        .branches
        .iter()
        .any(|b| b.period_multiple == 2 && b.points.iter().any(|o| o.stable)));
}

#[test]
fn closed_spring_jump_at_large_amplitude_matches_the_folds() {
    // At 3 cm of road (the body moves ±12 cm) the closed spring's resonance bends
    // over to higher frequency, as a hardening spring's does: the
    // low-amplitude branch ends between 8.1 and 8.2 rad/s and the high one turns back
    // at a fold near 8.15 rad/s (shot on a 0.05 rad/s grid: its real multiplier
    // 0.68 at 8.20, 0.86 at 8.15, no orbit at 8.10). The rig swept up and down jumps
    // on either side: its hysteresis band lies within one grid step of the fold.
    let mut p = closed(7.8);
    p.terrain.amplitude_m = 0.03;
    let omegas: Vec<f64> = (0..=7).map(|i| 7.8 + 0.1 * f64::from(i)).collect();
    let d = follow_orbits(&p, &omegas, &ShootingOptions::default(), &|_| {}).unwrap();
    let fold = d
        .bifurcations
        .iter()
        .find(|b| b.kind == BifurcationKind::Fold)
        .copied()
        .unwrap_or_else(|| panic!("no fold: {:?}", d.bifurcations));
    assert!((8.1..=8.2).contains(&fold.omega_rad_s), "{fold:?}");
    assert!(fold.multiplier > 0.5 && fold.multiplier < 1.0, "{fold:?}");
    // Two period-1 branches: the low one up to the jump, the high one from it.
    assert_eq!(d.branches.len(), 2, "{:?}", d.branches);
    let low_end = d.branches[0].points.last().unwrap();
    let high_start = &d.branches[1].points[0];
    assert!(high_start.transmissibility > 1.3 * low_end.transmissibility);
    let spec = SweepSpec {
        base: &p,
        open_diameter_m: 0.0,
        configurations: &[SweepCurve::Named(Configuration::Closed)],
        omegas_rad_s: &omegas,
    };
    let c = airspring::analysis::continuation::sweep_directions(
        &spec,
        &[Direction::Up, Direction::Down],
        &|| {},
    )
    .unwrap();
    let bands = airspring::analysis::continuation::hysteresis_bands(&c[0][0], &c[1][0]);
    assert_eq!(bands.len(), 1, "{bands:?}");
    let step = 0.1 + 1e-9;
    assert!(
        (bands[0].from_rad_s - fold.omega_rad_s).abs() <= step
            && (bands[0].to_rad_s - fold.omega_rad_s).abs() <= step,
        "band {:?}, fold {fold:?}",
        bands[0]
    );
}

#[test]
fn bad_orders_and_a_newton_that_fails_are_reported_not_returned() {
    use airspring::analysis::orbits::OrbitError;
    let p = law1(8.0);
    let (x, _) = settle(&p, 8.0).unwrap();
    for k in [0, 9] {
        let e = shoot(&p, 8.0, k, &x, &ShootingOptions::default()).unwrap_err();
        assert!(
            matches!(e, OrbitError::Order { order } if order == k),
            "{e}"
        );
    }
    // One iteration from a state far from the orbit: not converged, with its residual.
    let mut far = x;
    far.0[0] += 0.02;
    let options = ShootingOptions {
        max_iterations: 1,
        ..ShootingOptions::default()
    };
    match shoot(&p, 8.0, 1, &far, &options) {
        Err(OrbitError::NotConverged { residual, .. }) => assert!(residual > options.tolerance),
        other => panic!("{other:?}"),
    }
    // A road without a period.
    let mut bump = law1(8.0);
    bump.terrain.kind = airspring::params::TerrainKind::Bump;
    assert!(matches!(
        shoot(&bump, 8.0, 1, &x, &ShootingOptions::default()),
        Err(OrbitError::NotPeriodic { .. })
    ));
}
