//! Physics checked against physics: rest, conservation, the linearised natural
//! frequency, the analytic linear transmissibility, and the thesis's own
//! qualitative results.

mod common;

use airspring::integrators::{Rk4, ThesisIntegrator};
use airspring::params::IntegratorKind;
use airspring::params::LawKind;
use airspring::physics::LinearSpring;
use airspring::run::{stagewise_system, FixedStepRun, StepOutcome};
use airspring::Parameters;
use common::*;

/// Zero terrain: static equilibrium must stay at rest under every law, with the
/// orifice open so the laws really switch (|x| < 1e-9 m over 12 s, every step).
#[test]
fn zero_terrain_stays_at_rest_under_every_law() {
    for &law in LawKind::ALL {
        let mut p = thesis_with(law, 0.5, 6.0);
        p.terrain.amplitude_m = 0.0;
        let thesis = FixedStepRun::start(
            &p,
            stagewise_system(&p).unwrap(),
            ThesisIntegrator::new(p.run.step_s),
        )
        .unwrap();
        let worst = max_displacement(thesis);
        assert!(worst < 1e-9, "{law:?} thesis: moved {worst} m");
        let q = with_integrator(&p, IntegratorKind::Rk4);
        let rk4 =
            FixedStepRun::start(&q, stagewise_system(&q).unwrap(), Rk4::new(q.run.step_s)).unwrap();
        let worst = max_displacement(rk4);
        assert!(worst < 1e-9, "{law:?} rk4: moved {worst} m");
    }
}

/// Largest |x_s| or |x_t| over every step of a run.
fn max_displacement<C, T, F, I>(mut sim: FixedStepRun<C, T, F, I>) -> f64
where
    C: airspring::control::ControlLaw,
    T: airspring::excitation::Terrain,
    F: airspring::physics::FlowModel,
    I: airspring::integrators::Integrator<{ airspring::physics::STATE_CAPACITY }>,
{
    let mut worst: f64 = 0.0;
    loop {
        let done = sim.step().unwrap() == StepOutcome::ReachedEnd;
        let y = sim.state();
        worst = worst
            .max(y.sprung_displacement_m().abs())
            .max(y.tire_displacement_m().abs());
        if done {
            return worst;
        }
    }
}

/// Air flows back and forth under law 2, yet spring + accumulator hold the same air:
/// the total recomputed from the two pressures through the gas law stays at its
/// start to round-off.
#[test]
fn air_mass_is_conserved_while_air_flows() {
    let p = thesis_with(LawKind::Approach, 0.5, 6.0);
    let mut rows = Vec::new();
    let r = airspring::run::simulate(&p, &mut rows).unwrap();
    let air: Vec<f64> = rows.iter().map(|s| s.state.spring_air_kg()).collect();
    let (lo, hi) = air
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &m| (a.min(m), b.max(m)));
    assert!((hi - lo) / hi > 0.01, "little air moved: {lo}..{hi} kg");
    assert!(
        r.air_mass_drift_rel.abs() < 1e-13,
        "drift {}",
        r.air_mass_drift_rel
    );
}

/// A small free oscillation of the closed spring has MODEL.md's linearised natural
/// frequency `sqrt(γ p slope A_p / (V m_s))`. The tire is made rigid (ω_t = 5000 rad/s)
/// and the loss removed so the sprung mass oscillates alone on the spring.
#[test]
fn free_oscillation_has_the_linearised_natural_frequency() {
    let mut p = Parameters::thesis();
    p.terrain.amplitude_m = 0.0;
    p.vehicle.spring_damping_n_s_m = 0.0;
    p.vehicle.tire_frequency_rad_s = 5000.0;
    p.run.step_s = 1e-4;
    p.run.initial_sprung_displacement_m = 1e-3;
    p.solver.integrator = IntegratorKind::Rk4;
    let r = run(&p);
    let measured_rad_s = r
        .measurement
        .unwrap_or_default()
        .sprung_response_hz
        .unwrap()
        * std::f64::consts::TAU;
    let predicted = LinearSpring::of(&p).closed_natural_frequency_rad_s;
    eprintln!("free oscillation: {measured_rad_s:.5} rad/s, linearised {predicted:.5} rad/s");
    // The issue asks for 1%; the 1 mm oscillation is linear to 1e-6, so hold it to 0.1%.
    assert!(
        rel(measured_rad_s, predicted, 1e-3),
        "measured {measured_rad_s} rad/s, linearised {predicted} rad/s"
    );
}

/// Small terrain amplitude, closed spring: T (against the tire mass) is the sprung
/// mass's linear response to the tire's motion, `|(k + iωc)/(k − mω² + iωc)|`, within
/// 2% from 1 to 30 rad/s, in thesis mode and with RK4.
#[test]
fn small_amplitude_closed_spring_matches_linear_transmissibility() {
    for integrator in [IntegratorKind::Thesis, IntegratorKind::Rk4] {
        let mut worst: (f64, f64) = (0.0, 0.0);
        for omega in [
            1.0, 2.0, 4.0, 7.0, 9.0, 10.0, 11.0, 13.0, 16.0, 20.0, 25.0, 30.0,
        ] {
            let mut p = with_integrator(&thesis_with(LawKind::Passive, 0.0, omega), integrator);
            p.terrain.amplitude_m = 1e-4;
            // At least three driving periods after the settle time.
            p.run.duration_s = p.run.settle_time_s + (3.0 * std::f64::consts::TAU / omega).max(5.0);
            let t = run(&p)
                .measurement
                .unwrap_or_default()
                .transmissibility_maxmin;
            let expected = closed_linear_transmissibility(&p, omega);
            // The issue asks for 2%; the lag and the thesis measurement's sampling leave
            // 0.3% at resonance, so hold it to 1%.
            assert!(
                rel(t, expected, 0.01),
                "{integrator:?} ω = {omega}: T = {t}, linear {expected}"
            );
            // The deviation, for the report of the worst one.
            let err = t / expected - 1.0;
            if err.abs() > worst.1.abs() {
                worst = (omega, err);
            }
        }
        eprintln!(
            "{integrator:?}: worst deviation from the linear T: {:+.2e} at {} rad/s",
            worst.1, worst.0
        );
    }
}

/// Small road amplitude, closed spring: the body over the *road*
/// (`transmissibility_body_road`, beside the thesis's body over tire mass) is the
/// two-mass car's `|X_s/Z|`, written out here from Eqs. 18-19 linearised:
/// `X_s/Z = C·T / (A·B − C²)` (A, B the body's and wheel's dynamic stiffnesses, C
/// the spring's, T the tire's), within 1% from
/// 1 to 30 rad/s, in thesis mode and with RK4.
#[test]
fn small_amplitude_closed_spring_body_over_road_matches_the_two_mass_theory() {
    use num_complex::Complex64;
    for integrator in [IntegratorKind::Thesis, IntegratorKind::Rk4] {
        for omega in [1.0, 4.0, 7.0, 9.0, 10.0, 13.0, 20.0, 30.0] {
            let mut p = with_integrator(&thesis_with(LawKind::Passive, 0.0, omega), integrator);
            p.terrain.amplitude_m = 1e-4;
            p.run.duration_s = p.run.settle_time_s + (3.0 * std::f64::consts::TAU / omega).max(5.0);
            let m = run(&p).measurement.unwrap_or_default();
            let got = m.body_over_road(p.terrain.amplitude_m).unwrap();
            let v = &p.vehicle;
            let (ms, mt) = (v.sprung_mass_kg, v.tire_mass_kg);
            let (k, c) = (
                LinearSpring::of(&p).closed_stiffness_n_m,
                v.spring_damping_n_s_m,
            );
            let kt = mt * v.tire_frequency_rad_s.powi(2);
            let ct = 2.0 * v.tire_damping_ratio * v.tire_frequency_rad_s * mt;
            let s = Complex64::new(0.0, omega);
            // Body: ms s² Xs = -(c s + k)(Xs - Xt); wheel: mt s² Xt = (c s + k)(Xs - Xt) - (ct s + kt)(Xt - Z).
            let a = ms * s * s + c * s + k;
            let b = mt * s * s + (c + ct) * s + k + kt;
            let coupling = c * s + k;
            let tire = ct * s + kt;
            let expected = (coupling * tire / (a * b - coupling * coupling)).norm();
            assert!(
                rel(got, expected, 0.01),
                "{integrator:?} ω = {omega}: x_s/z = {got}, two-mass theory {expected}"
            );
            // Body over road is the thesis's T times the tire mass's motion over the road.
            let tire_over_road = m.tire_amplitude_m / p.terrain.amplitude_m;
            assert!(rel(got, m.transmissibility_maxmin * tire_over_road, 1e-12));
        }
    }
}

fn peak_rad_s(orifice_in: f64) -> f64 {
    let grid: Vec<f64> = (0..=32).map(|i| 3.0 + 0.375 * i as f64).collect();
    let t: Vec<f64> = grid
        .iter()
        .map(|&w| {
            run(&thesis_with(LawKind::Passive, orifice_in, w))
                .measurement
                .unwrap_or_default()
                .transmissibility_maxmin
        })
        .collect();
    let i = (0..t.len()).max_by(|&a, &b| t[a].total_cmp(&t[b])).unwrap();
    grid[i]
}

/// The thesis input's closed spring resonates near its 10 rad/s natural frequency;
/// opening the orifice onto the accumulator moves the resonance lower.
#[test]
fn thesis_resonance_is_near_10_rad_s_and_opening_lowers_it() {
    let closed = peak_rad_s(0.0);
    assert!(
        (9.0..=11.0).contains(&closed),
        "closed resonance at {closed} rad/s"
    );
    let open = peak_rad_s(0.5);
    assert!(open < closed - 0.5, "open {open} vs closed {closed} rad/s");
}

/// Closed spring: halving the thesis step moves T by < 0.5%; thesis and RK4 agree
/// within 0.5%. (With the orifice open the dead band makes the right-hand side
/// discontinuous; `cargo run --release --example integrator_comparison` reports that
/// difference.)
#[test]
fn closed_spring_converges_in_the_step_and_across_integrators() {
    for omega in [4.0, 8.0, 10.0, 12.0, 20.0] {
        let p = thesis_with(LawKind::Passive, 0.0, omega);
        let base = run(&p).measurement.unwrap_or_default().transmissibility;
        let mut half = p;
        half.run.step_s /= 2.0;
        let halved = run(&half).measurement.unwrap_or_default().transmissibility;
        assert!(
            rel(halved, base, 0.005),
            "ω = {omega}: {base} vs {halved} at h/2"
        );
        let rk4 = run(&with_integrator(&p, IntegratorKind::Rk4))
            .measurement
            .unwrap_or_default()
            .transmissibility;
        assert!(
            rel(rk4, base, 0.005),
            "ω = {omega}: thesis {base} vs rk4 {rk4}"
        );
    }
}

/// Air flows from the higher to the lower pressure, never the other way, and only
/// outside the dead band through an open orifice. (A sign error in ṁ would leave the
/// conservation check above intact; this one catches it.)
#[test]
fn air_flows_down_the_pressure_difference() {
    let mut p = thesis_with(LawKind::Approach, 0.5, 6.0);
    p.run.output_interval_s = p.run.step_s;
    let mut rows: Vec<airspring::run::Sample> = Vec::new();
    airspring::run::simulate(&p, &mut rows).unwrap();
    let (mut inflow, mut outflow) = (0, 0);
    for pair in rows.windows(2) {
        let e = &pair[0].evaluation;
        let (ps, pa, mdot) = (
            e.spring_pressure_pa,
            e.accumulator_pressure_pa,
            e.mass_flow_kg_s,
        );
        if (1.0 - ps / pa).abs() < p.orifice.dead_band || e.orifice_diameter_m == 0.0 {
            assert_eq!(
                mdot, 0.0,
                "flow inside the dead band or through a closed orifice at t = {}",
                pair[0].t_s
            );
            continue;
        }
        assert_eq!(
            mdot > 0.0,
            pa > ps,
            "flow against the pressure difference at t = {}",
            pair[0].t_s
        );
        if mdot > 0.0 {
            inflow += 1
        } else {
            outflow += 1
        }
    }
    // Both directions occur under law 2, so the check is not vacuous.
    assert!(
        inflow > 100 && outflow > 100,
        "inflow {inflow}, outflow {outflow} samples"
    );
}
