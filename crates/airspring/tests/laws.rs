//! The laws beyond the thesis (issue 11): skyhook, groundhook, their hybrid and
//! law 2 on the height sensor, with hysteresis and a dwell time. Their sign
//! conventions on a free oscillation, switches located to a nanosecond, events per
//! cycle bounded (with and without hysteresis, and the same at a tighter
//! tolerance: no numerical chatter), the dwell held, and the fixed-step drivers'
//! per-step memory converging to the located one.

mod common;

use airspring::control::{
    AnyLaw, ControlInput, ControlLaw, SwitchingOptions, SwitchingQuantity, MAX_SWITCHING_FUNCTIONS,
};
use airspring::excitation::FlatTerrain;
use airspring::model::{HybridCar, HybridSystem};
use airspring::params::{IntegratorKind, LawKind};
use airspring::physics::{AnyFlow, DeadBand, QuarterCar, State};
use airspring::run::{
    hybrid_system, simulate, AdaptiveRun, AdaptiveSettings, NoRecording, StepOutcome,
};
use airspring::units::M_PER_IN;
use airspring::Parameters;
use common::rel;
use proptest::prelude::*;

const NEW_LAWS: [LawKind; 4] = [
    LawKind::ApproachRelative,
    LawKind::Skyhook,
    LawKind::Groundhook,
    LawKind::HybridHook,
];

fn params(law: LawKind, omega: f64, f: impl FnOnce(&mut Parameters)) -> Parameters {
    let mut p = Parameters::thesis();
    p.control.law = law;
    p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    p.terrain.omega_rad_s = omega;
    p.solver.integrator = IntegratorKind::Adaptive;
    f(&mut p);
    p
}

/// The product each law's stated rule puts a sign on, closed when it is > 0
/// (MODEL.md "Skyhook, groundhook and their hybrid", "Law 2 on the height sensor").
fn stated_product(law: LawKind, alpha: f64, y: &State) -> f64 {
    let (xs, vs, xt, vt) = (
        y.sprung_displacement_m(),
        y.sprung_velocity_m_s(),
        y.tire_displacement_m(),
        y.tire_velocity_m_s(),
    );
    match law {
        LawKind::Skyhook => vs * (vs - vt),
        LawKind::Groundhook => -vt * (vs - vt),
        LawKind::HybridHook => (alpha * vs - (1.0 - alpha) * vt) * (vs - vt),
        LawKind::ApproachRelative => (xs - xt) * (vs - vt),
        _ => unreachable!(),
    }
}

/// A free oscillation (level ground, the body released at 0.1 m/s, as `airspring
/// impulse`): at the end of every step the orifice is closed exactly when the
/// law's stated product is positive — skyhook's `v_s (v_s − v_t)` above all, whose
/// sign MODEL.md derives. Both states occur, so the check is not vacuous.
#[test]
fn each_law_is_closed_exactly_when_its_stated_product_is_positive() {
    for law in NEW_LAWS {
        let mut p = params(law, 6.0, |p| {
            p.run.initial_sprung_velocity_m_s = 0.1;
            p.run.duration_s = 3.0;
            p.terrain.amplitude_m = 0.0;
        });
        p.control.hybrid_weight = 0.8;
        let sys = HybridCar::new(
            QuarterCar::new(&p),
            AnyLaw::of(&p, None),
            FlatTerrain,
            AnyFlow::new(&p),
            DeadBand::new(p.orifice.dead_band),
        );
        let mut r = AdaptiveRun::start(&p, sys, AdaptiveSettings::of(&p)).unwrap();
        let (mut closed_steps, mut open_steps) = (0, 0);
        loop {
            let o = r.step(&mut NoRecording).unwrap();
            if o == StepOutcome::Stepped {
                let closed = r.system.mode.diameter_m == 0.0;
                let product = stated_product(law, 0.8, r.state());
                assert_eq!(
                    closed,
                    product > 0.0,
                    "{} at t = {}: product {product}, diameter {}",
                    law.name(),
                    r.time_s(),
                    r.system.mode.diameter_m
                );
                if closed {
                    closed_steps += 1;
                } else {
                    open_steps += 1;
                }
            }
            if o.is_final() {
                break;
            }
        }
        eprintln!(
            "{}: {closed_steps} steps closed, {open_steps} open, {} control events",
            law.name(),
            r.events.control
        );
        assert!(
            closed_steps > 5 && open_steps > 5 && r.events.control >= 4,
            "{}",
            law.name()
        );
    }
}

/// The band of each switching function of a law under `options`.
fn bands(law: &AnyLaw, options: &SwitchingOptions) -> [f64; MAX_SWITCHING_FUNCTIONS] {
    let mut q = [SwitchingQuantity::Other; MAX_SWITCHING_FUNCTIONS];
    law.switching_quantities(&mut q);
    q.map(|q| options.band(q))
}

/// At every located control event one of the law's functions stands at its switching
/// value (0, or ±band with hysteresis): its distance from it over its rate, the time
/// to the true crossing, is below 1e-9 s. The functions are linear in the state, so
/// their rate is the same function of the state's derivative.
#[test]
fn switches_are_located_to_a_nanosecond() {
    for law in NEW_LAWS {
        for hysteresis in [false, true] {
            let p = params(law, 6.0, |p| {
                if hysteresis {
                    p.control.hysteresis_m_s = 0.02;
                    p.control.hysteresis_m = 0.002;
                }
            });
            let options = SwitchingOptions::of(&p);
            let sys = hybrid_system(&p).unwrap();
            let band = bands(&sys.control, &options);
            let mut r = AdaptiveRun::start(&p, sys, AdaptiveSettings::of(&p)).unwrap();
            let (mut control, mut worst) = (0, 0.0f64);
            loop {
                let o = r.step(&mut NoRecording).unwrap();
                if r.events.control > control {
                    control = r.events.control;
                    let (t, y) = (r.time_s(), *r.state());
                    let mut d = State::default();
                    r.system.evaluate(t, &y, &mut d).unwrap();
                    let (mut g, mut gdot) = ([0.0; 4], [0.0; 4]);
                    let n = r
                        .system
                        .control
                        .switching_functions(&ControlInput::of_state(t, &y), &mut g);
                    r.system
                        .control
                        .switching_functions(&ControlInput::of_state(t, &d), &mut gdot);
                    let offset = (0..n)
                        .map(|i| (g[i].abs() - band[i]).abs() / gdot[i].abs())
                        .fold(f64::INFINITY, f64::min);
                    worst = worst.max(offset);
                    assert!(
                        offset < 1e-9,
                        "{} (hysteresis {hysteresis}) t = {t}: g = {:?}, nearest switch {offset:e} s away",
                        law.name(),
                        &g[..n]
                    );
                }
                if o.is_final() {
                    break;
                }
            }
            eprintln!(
                "{} hysteresis {hysteresis}: {control} control events, worst {worst:.1e} s",
                law.name()
            );
            assert!(control >= 8, "{} switched {control} times", law.name());
        }
    }
}

/// Control events per driving cycle stay bounded across the frequency range: at most
/// 20 without hysteresis (each of two functions crossing twice a cycle, plus the
/// crossings of the relative velocity riding the wheel's ring after a switch, up to
/// 16 at 6 rad/s), at most 8 with a 0.02 m/s band (four crossings of each function a
/// cycle); and the count does not grow when the tolerance tightens 100× (chatter
/// made by the integrator would).
#[test]
fn events_per_cycle_are_bounded_with_and_without_hysteresis() {
    for law in NEW_LAWS {
        for omega in [3.0, 6.0, 10.0, 20.0] {
            for band_m_s in [0.0, 0.02] {
                let per_cycle = |rtol: f64| {
                    let p = params(law, omega, |p| {
                        p.solver.steady_state_tolerance = 0.0;
                        p.solver.rtol = rtol;
                        p.solver.atol = rtol * 1e-3;
                        p.control.hysteresis_m_s = band_m_s;
                    });
                    let r = simulate(&p, &mut NoRecording).unwrap();
                    let cycles = r.end_time_s * omega / std::f64::consts::TAU;
                    let e = r.events.unwrap();
                    (e.control as f64 / cycles, e.total() as f64 / cycles)
                };
                let ((c5, all5), (c7, _)) = (per_cycle(1e-5), per_cycle(1e-7));
                eprintln!(
                    "{} ω = {omega} band {band_m_s}: {c5:.1} control events a cycle ({c7:.1} at rtol 1e-7), {all5:.1} in all",
                    law.name()
                );
                let bound = if band_m_s > 0.0 { 8.0 } else { 20.0 };
                assert!(c5 <= bound, "{} ω = {omega}: {c5:.1} a cycle", law.name());
                assert!(
                    (c7 - c5).abs() <= 0.1 * c5 + 0.2,
                    "{} ω = {omega}: {c5:.2} vs {c7:.2} a cycle",
                    law.name()
                );
            }
        }
    }
}

/// A dwell time: no two changes of the orifice closer than `min_dwell_s`, and a change
/// held back by the lock happens exactly at the lock's end (a located time event).
/// Law 2 on the height sensor at 6 rad/s switches on the wheel's ring every ~10 ms
/// without it.
#[test]
fn the_dwell_time_holds_the_orifice() {
    let dwell = 0.2;
    let p = params(LawKind::ApproachRelative, 6.0, |p| {
        p.control.min_dwell_s = dwell;
        p.solver.steady_state_tolerance = 0.0;
    });
    let mut r =
        AdaptiveRun::start(&p, hybrid_system(&p).unwrap(), AdaptiveSettings::of(&p)).unwrap();
    let mut changes = Vec::new();
    let mut d = r.system.mode.diameter_m;
    loop {
        let o = r.step(&mut NoRecording).unwrap();
        let d_now = r.system.law_memory().unwrap().diameter_m();
        if d_now != d {
            changes.push(r.time_s());
            d = d_now;
        }
        if o.is_final() {
            break;
        }
    }
    let gaps: Vec<f64> = changes.windows(2).map(|w| w[1] - w[0]).collect();
    let min_gap = gaps.iter().copied().fold(f64::INFINITY, f64::min);
    let at_lock_end = gaps.iter().filter(|g| (*g - dwell).abs() < 1e-9).count();
    eprintln!(
        "{} changes; shortest gap {min_gap} s; {at_lock_end} exactly at a lock's end",
        changes.len()
    );
    assert!(changes.len() > 20 && min_gap >= dwell - 1e-9, "{gaps:?}");
    assert!(
        at_lock_end >= 3,
        "no change waited for a lock's end: {gaps:?}"
    );
}

/// The fixed-step drivers update the memory once per accepted step (a controller
/// sampled at the step rate): as the step halves, RK4's transmissibility approaches
/// the adaptive run's, whose switches are located. The thesis integrator with the
/// same memory lands within 1% of it too.
#[test]
fn the_fixed_step_memory_converges_to_the_located_one() {
    for law in [LawKind::Skyhook, LawKind::Groundhook] {
        let t = |integrator: IntegratorKind, step_s: f64| {
            let p = params(law, 6.0, |p| {
                p.solver.integrator = integrator;
                p.solver.steady_state_tolerance = 0.0;
                p.run.step_s = step_s;
                p.control.hysteresis_m_s = 0.02;
            });
            simulate(&p, &mut NoRecording)
                .unwrap()
                .measurement
                .unwrap()
                .transmissibility_maxmin
        };
        let located = t(IntegratorKind::Adaptive, 2e-4);
        let (coarse, fine) = (t(IntegratorKind::Rk4, 2e-4), t(IntegratorKind::Rk4, 1e-4));
        let thesis = t(IntegratorKind::Thesis, 2e-4);
        let deviation = |a: f64| (a / located - 1.0).abs();
        eprintln!(
            "{}: adaptive {located:.5}; RK4 h 2e-4 {coarse:.5} ({:.1e}), 1e-4 {fine:.5} ({:.1e}); thesis {thesis:.5} ({:.1e})",
            law.name(),
            deviation(coarse),
            deviation(fine),
            deviation(thesis)
        );
        assert!(
            deviation(fine) < deviation(coarse) && rel(fine, located, 5e-3),
            "{}",
            law.name()
        );
        assert!(rel(thesis, located, 1e-2), "{}", law.name());
    }
}

/// A large band swallows the law's switching: with the orifice starting closed and
/// the skyhook's velocities never past ±10 m/s, it never opens; the run equals the
/// closed spring's.
#[test]
fn a_band_wider_than_the_motion_freezes_the_law() {
    let frozen = simulate(
        &params(LawKind::Skyhook, 6.0, |p| p.control.hysteresis_m_s = 10.0),
        &mut NoRecording,
    )
    .unwrap();
    let closed = simulate(
        &params(LawKind::Passive, 6.0, |p| p.orifice.open_diameter_m = 0.0),
        &mut NoRecording,
    )
    .unwrap();
    let (a, b) = (
        frozen.transmissibility().unwrap(),
        closed.transmissibility().unwrap(),
    );
    assert_eq!(frozen.events.unwrap().control, 0);
    assert!((a / b - 1.0).abs() < 1e-6, "{a} vs closed {b}");
}

proptest! {
    /// Each law's rule on its functions' sides (what it runs with memory) is its own
    /// test on the state wherever no function is 0.
    #[test]
    fn the_rule_on_the_sides_is_the_law(
        xs in -0.05..0.05f64, vs in -0.5..0.5f64, xt in -0.05..0.05f64, vt in -0.5..0.5f64,
        alpha in 0.0..1.0f64, law in prop::sample::select(LawKind::ALL.to_vec()),
    ) {
        let mut p = Parameters::thesis();
        p.control.law = law;
        p.control.hybrid_weight = alpha;
        p.orifice.open_diameter_m = 0.0127;
        let l = AnyLaw::of(&p, Some(6.0));
        let s = ControlInput {
            t_s: 0.0,
            sprung_displacement_m: xs,
            sprung_velocity_m_s: vs,
            tire_displacement_m: xt,
            tire_velocity_m_s: vt,
            ..ControlInput::default()
        };
        let mut g = [0.0; MAX_SWITCHING_FUNCTIONS];
        let n = l.switching_functions(&s, &mut g);
        prop_assume!(g[..n].iter().all(|g| *g != 0.0));
        let sides: Vec<bool> = g[..n].iter().map(|g| *g > 0.0).collect();
        match l.orifice_diameter_on_sides_m(&sides) {
            Some(d) => prop_assert_eq!(d, l.orifice_diameter_m(&s)),
            None => prop_assert_eq!(n, 0, "{} switches but has no rule", law.name()),
        }
    }
}
