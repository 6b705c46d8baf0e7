//! The adaptive integrator with located events (issue 5): agreement with the
//! thesis integrator where the model is smooth, step-independence where it
//! switches, exact event times, no chattering on the dead band, air conservation
//! through sliding, and the steady-state stop.

use airspring::control::{ControlInput, ControlLaw, MAX_SWITCHING_FUNCTIONS};
use airspring::excitation::SineTerrain;
mod common;

use airspring::integrators::events::locate_sign_change;
use airspring::integrators::{Dopri5, OdeSystem, StepControl};
use airspring::model::HybridCar;
use airspring::params::{IntegratorKind, LawKind};
use airspring::physics::{AnyFlow, DeadBand, QuarterCar};
use airspring::run::{
    simulate, AdaptiveRun, AdaptiveSettings, NoRecording, RunReport, StepOutcome,
};
use airspring::units::M_PER_IN;
use airspring::Parameters;
use common::rel;

fn run(law: LawKind, orifice_in: f64, omega: f64, f: impl FnOnce(&mut Parameters)) -> RunReport {
    let mut p = Parameters::thesis();
    p.control.law = law;
    p.orifice.open_diameter_m = orifice_in * M_PER_IN;
    p.terrain.omega_rad_s = omega;
    p.solver.integrator = IntegratorKind::Adaptive;
    f(&mut p);
    simulate(&p, &mut NoRecording).unwrap()
}

/// Closed spring, passive: no switching, the right-hand side is smooth. The thesis
/// mode (with its pressure lag, 0.25% at resonance) and the adaptive run with its
/// steady-state stop agree within 0.5%.
#[test]
fn adaptive_and_thesis_agree_on_smooth_passive_cases() {
    for omega in [2.0, 4.0, 7.0, 10.0, 15.0, 25.0] {
        let a = run(LawKind::Passive, 0.0, omega, |_| {});
        let t = run(LawKind::Passive, 0.0, omega, |p| {
            p.solver.integrator = IntegratorKind::Thesis
        });
        let (ta, tt) = (
            a.measurement.unwrap_or_default().transmissibility,
            t.measurement.unwrap_or_default().transmissibility,
        );
        assert!(rel(ta, tt, 5e-3), "ω = {omega}: adaptive {ta}, thesis {tt}");
        assert_eq!(a.events.unwrap().total(), 0, "nothing switches");
    }
}

/// Small terrain amplitude, closed spring: the adaptive run's steady T is the
/// analytic linear response of the sprung mass to the tire's motion,
/// |(k + iωc_s) / (k − m_s ω² + iωc_s)| (MODEL.md's linearised stiffness), within 1%.
#[test]
fn small_amplitude_closed_spring_is_the_linear_oscillator() {
    let p0 = Parameters::thesis();
    let lin = airspring::physics::LinearSpring::of(&p0);
    let (k, c, m) = (
        lin.closed_stiffness_n_m,
        p0.vehicle.spring_damping_n_s_m,
        p0.vehicle.sprung_mass_kg,
    );
    for omega in [2.0, 6.0, 9.0, 10.0, 12.0, 20.0] {
        let r = run(LawKind::Passive, 0.0, omega, |p| {
            p.terrain.amplitude_m = 1e-4
        });
        let num = (k * k + (omega * c).powi(2)).sqrt();
        let den = ((k - m * omega * omega).powi(2) + (omega * c).powi(2)).sqrt();
        let t = r.measurement.unwrap_or_default().transmissibility;
        assert!(
            rel(t, num / den, 1e-2),
            "ω = {omega}: {t} vs linear {}",
            num / den
        );
    }
}

/// Law 1 and law 2, open orifice: tightening the tolerance 10× moves T by far less
/// than 0.2%; the thesis integrator's T drifts as its step is halved (printed beside).
#[test]
fn switching_laws_are_step_independent() {
    for law in [LawKind::Position, LawKind::Approach] {
        for omega in [4.0, 6.0, 10.0] {
            let at = |rtol: f64| {
                run(law, 0.5, omega, |p| {
                    p.solver.rtol = rtol;
                    p.solver.atol = rtol * 1e-3;
                    p.solver.steady_state_tolerance = 0.0;
                })
                .measurement
                .unwrap_or_default()
                .transmissibility
            };
            let (t5, t6) = (at(1e-5), at(1e-6));
            let thesis = |h: f64| {
                run(law, 0.5, omega, |p| {
                    p.solver.integrator = IntegratorKind::Thesis;
                    p.run.step_s = h;
                })
                .measurement
                .unwrap_or_default()
                .transmissibility
            };
            let (h1, h2) = (thesis(0.0002), thesis(0.0001));
            eprintln!(
                "{} ω = {omega}: adaptive rtol 1e-5 {t5:.6}, 1e-6 {t6:.6} (change {:.1e}); thesis h 0.0002 {h1:.6}, 0.0001 {h2:.6} (change {:.1e})",
                law.name(),
                (t5 / t6 - 1.0).abs(),
                (h1 / h2 - 1.0).abs()
            );
            assert!(
                rel(t5, t6, 2e-3),
                "{} ω = {omega}: {t5} vs {t6}",
                law.name()
            );
            assert!(rel(t5, t6, 1e-4), "far better than required: {t5} vs {t6}");
        }
    }
}

/// A law that opens the orifice at a known time: `g = t − t_open`.
struct OpensAt(f64);

impl ControlLaw for OpensAt {
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        if s.t_s > self.0 {
            0.5 * M_PER_IN
        } else {
            0.0
        }
    }
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        g[0] = s.t_s - self.0;
        1
    }
}

/// Through the whole hybrid machinery, a switch at a known time is located to 1e-9 s.
#[test]
fn an_event_is_located_at_its_known_time() {
    let t_open = 0.123_456_789_012;
    let mut p = Parameters::thesis();
    p.terrain.omega_rad_s = 6.0;
    p.solver.integrator = IntegratorKind::Adaptive;
    let terrain = SineTerrain {
        amplitude_m: p.terrain.amplitude_m,
        omega_rad_s: 6.0,
    };
    let sys = HybridCar::new(
        QuarterCar::new(&p),
        OpensAt(t_open),
        terrain,
        AnyFlow::new(&p),
        DeadBand::new(p.orifice.dead_band),
    );
    let mut r = AdaptiveRun::start(&p, sys, AdaptiveSettings::of(&p)).unwrap();
    loop {
        match r.step(&mut NoRecording).unwrap() {
            StepOutcome::Event => break,
            StepOutcome::Stepped => assert!(r.time_s() < t_open),
            o => panic!("no event before {o:?}"),
        }
    }
    assert!(
        (r.time_s() - t_open).abs() < 1e-9,
        "located at {}",
        r.time_s()
    );
    assert_eq!(r.events.control, 1);
    assert!(r.system.mode.diameter_m > 0.0, "open after the event");
}

/// Law 1 on the real problem: at every located control event the sprung mass is
/// at equilibrium, `|x_s| ≤ |v_s| · 1e-12 s` (plus round-off), and the orifice is
/// closed exactly when the motion goes up through it.
#[test]
fn law_1_switches_exactly_at_equilibrium() {
    let mut p = Parameters::thesis();
    p.control.law = LawKind::Position;
    p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    p.terrain.omega_rad_s = 6.0;
    p.solver.integrator = IntegratorKind::Adaptive;
    let sys = airspring::run::hybrid_system(&p).unwrap();
    let mut r = AdaptiveRun::start(&p, sys, AdaptiveSettings::of(&p)).unwrap();
    let mut control = 0;
    loop {
        match r.step(&mut NoRecording).unwrap() {
            StepOutcome::Event if r.events.control > control => {
                control = r.events.control;
                let (x, v) = (
                    r.state().sprung_displacement_m(),
                    r.state().sprung_velocity_m_s(),
                );
                assert!(
                    x.abs() <= v.abs() * 1e-12 + 1e-15,
                    "t = {}: x_s = {x}, v_s = {v}",
                    r.time_s()
                );
                let closed = r.system.mode.diameter_m == 0.0;
                assert_eq!(closed, x > 0.0, "t = {}: x_s = {x}", r.time_s());
            }
            StepOutcome::SteadyState | StepOutcome::ReachedEnd => break,
            _ => {}
        }
    }
    assert!(control >= 8, "{control} control events");
}

/// y'' = −y from (1, 0): x = cos t crosses zero at π/2; located on the dense output.
#[test]
fn a_state_crossing_is_located_on_the_dense_output() {
    struct Oscillator;
    impl OdeSystem<2> for Oscillator {
        fn rhs(
            &mut self,
            _t: f64,
            y: &[f64; 2],
            d: &mut [f64; 2],
        ) -> Result<(), airspring::error::SimError> {
            d[0] = y[1];
            d[1] = -y[0];
            Ok(())
        }
    }
    let mut s = Dopri5::<2>::new(StepControl {
        rtol: 1e-10,
        atol: 1e-12,
        max_step_s: 1.0,
        ..StepControl::default()
    });
    let (mut t, mut y) = (0.0, [1.0, 0.0]);
    loop {
        let mut y1 = [0.0; 2];
        let h = s.step_from(&mut Oscillator, t, &y, 10.0, &mut y1).unwrap();
        if y1[0] <= 0.0 {
            let b = locate_sign_change(
                |t| s.interpolate_component(t, 0),
                t,
                y[0],
                t + h,
                y1[0],
                1e-12,
            );
            let root = std::f64::consts::FRAC_PI_2;
            assert!((b.after_s - root).abs() < 1e-9, "{} vs {root}", b.after_s);
            return;
        }
        t += h;
        y = y1;
    }
}

/// Open orifice under each of the thesis's laws, across the frequency range: the dead
/// band's sliding is taken whole, so events per driving cycle stay few (no chattering,
/// no Zeno), and the total air mass stays the same to round-off. (The laws on the
/// relative motion switch on the wheel's ring too; `tests/laws.rs` bounds theirs.)
#[test]
fn open_orifice_runs_take_few_events_and_conserve_air() {
    for law in [
        LawKind::Passive,
        LawKind::Position,
        LawKind::Approach,
        LawKind::ApproachCutoff,
    ] {
        for omega in [3.0, 6.0, 10.0, 20.0] {
            let r = run(law, 0.5, omega, |p| p.solver.steady_state_tolerance = 0.0);
            let e = r.events.unwrap();
            let cycles = r.end_time_s * omega / std::f64::consts::TAU;
            let per_cycle = e.total() as f64 / cycles;
            assert!(
                per_cycle < 12.0,
                "{} ω = {omega}: {e:?} over {cycles:.1} cycles",
                law.name()
            );
            assert!(
                r.air_mass_drift_rel.abs() < 1e-13,
                "{} ω = {omega}: drift {}",
                law.name(),
                r.air_mass_drift_rel
            );
            if law == LawKind::Passive {
                assert!(
                    e.sliding_entries > 0,
                    "ω = {omega}: the open passive spring slides"
                );
            }
            assert!(e.sliding_exits + 1 >= e.sliding_entries);
        }
    }
}

/// A narrow dead band makes the free flow just outside it stiff; leaving sliding
/// there used to flicker across the edge (≈100 events per cycle at 17 rad/s) until
/// the crossing margin (`HybridCar::margin`). Regression guard.
#[test]
fn a_narrow_band_does_not_flicker_after_sliding() {
    for omega in [11.0, 15.0, 17.0] {
        for law in [LawKind::Passive, LawKind::Position] {
            let r = run(law, 0.5, omega, |p| p.orifice.dead_band = 0.001);
            let e = r.events.unwrap();
            let cycles = r.end_time_s * omega / std::f64::consts::TAU;
            assert!(
                e.total() as f64 / cycles < 12.0,
                "{} ω = {omega}: {e:?} in {cycles:.1} cycles",
                law.name()
            );
        }
    }
}

/// On the edge the pressure ratio is held at the band's edge: samples taken while
/// air flows sit on `|1 − p_s/p_a| = band` or outside it, never inside.
#[test]
fn flow_happens_only_on_or_outside_the_band() {
    let mut p = Parameters::thesis();
    p.control.law = LawKind::Passive;
    p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    p.terrain.omega_rad_s = 6.0;
    p.solver.integrator = IntegratorKind::Adaptive;
    let mut rows: Vec<airspring::run::Sample> = Vec::new();
    simulate(&p, &mut rows).unwrap();
    let band = p.orifice.dead_band;
    let mut on_edge = 0;
    for s in &rows {
        let ev = &s.evaluation;
        let u = (1.0 - ev.spring_pressure_pa / ev.accumulator_pressure_pa).abs();
        if ev.mass_flow_kg_s != 0.0 {
            assert!(
                u >= band * (1.0 - 1e-9),
                "flow {} inside the band at u = {u}",
                ev.mass_flow_kg_s
            );
            if (u - band).abs() < 1e-9 * band {
                on_edge += 1;
            }
        }
    }
    assert!(
        on_edge > rows.len() / 4,
        "most of the flowing time is sliding: {on_edge} of {}",
        rows.len()
    );
}

/// A damped passive case stops well before the 12 s cap, at the 12 s answer.
#[test]
fn steady_state_stops_early_on_a_damped_case() {
    let r = run(LawKind::Passive, 0.5, 10.0, |_| {});
    let s = r.steady_state.unwrap();
    assert!(s.converged && !s.subharmonic, "{s:?}");
    assert!(r.end_time_s < 8.0, "stopped at {}", r.end_time_s);
    let full = run(LawKind::Passive, 0.5, 10.0, |p| {
        p.solver.steady_state_tolerance = 0.0
    });
    let (a, b) = (
        r.measurement.unwrap_or_default().transmissibility,
        full.measurement.unwrap_or_default().transmissibility,
    );
    assert!(rel(a, b, 1e-3), "{a} vs {b}");
    assert!(3 * r.rhs_evaluations < 2 * full.rhs_evaluations);
}

/// Law 1 at 20 rad/s with an open orifice answers at half the driving frequency.
/// The one-period windows then never repeat period to period, so the detector
/// waits for the period-2 cycle to settle (past the 12 s of the thesis) and
/// measures it over two periods.
#[test]
fn steady_state_waits_for_a_subharmonic() {
    let omega = 20.0;
    let capped = run(LawKind::Position, 0.5, omega, |p| p.run.duration_s = 30.0);
    let s = capped.steady_state.unwrap();
    assert!(
        s.converged && s.subharmonic && s.period_multiple == 2,
        "{s:?}"
    );
    assert!(
        capped.end_time_s > 10.0,
        "stopped early at {}",
        capped.end_time_s
    );
    let hz = capped
        .measurement
        .unwrap_or_default()
        .sprung_response_hz
        .unwrap();
    let half = omega / 2.0 / std::f64::consts::TAU;
    assert!(
        rel(hz, half, 0.01),
        "sprung response {hz} Hz, half the drive {half} Hz"
    );
    // The full 30 s run, not stopped, measured over 20–30 s (its settle window),
    // long after the period-2 cycle has settled.
    let full = run(LawKind::Position, 0.5, omega, |p| {
        p.run.duration_s = 30.0;
        p.run.settle_time_s = 20.0;
        p.solver.steady_state_tolerance = 0.0;
    });
    let (a, b) = (
        capped.measurement.unwrap_or_default().transmissibility,
        full.measurement.unwrap_or_default().transmissibility,
    );
    assert!(
        rel(a, b, 5e-3),
        "{a} at {} s vs {b} at 30 s",
        capped.end_time_s
    );
}

/// Law 1 from rest settles onto cycles of 4 and 5 driving periods near 38 and
/// 47.6 rad/s (points of `figures`' 200-point grid). A test up to 3 periods never
/// finds them steady and runs to the 12 s cap; looking up to 12 finds the cycle
/// within the cap, with the cycle's T equal to the full run's over 7–12 s (a window
/// of 46 and 57 driving periods, so whole cycles bar a part of one) within 0.1%, and
/// its dominant frequency the cycle's exact harmonic.
#[test]
fn a_cycle_of_several_periods_is_found_when_looked_for() {
    for (omega, m, ratio) in [(37.979390738124, 4, 0.25), (47.63163966293389, 5, 0.2)] {
        let capped = run(LawKind::Position, 0.5, omega, |_| {});
        let s = capped.steady_state.unwrap();
        assert!(!s.converged && capped.end_time_s == 12.0, "{s:?}");
        let looked = run(LawKind::Position, 0.5, omega, |p| {
            p.solver.max_period_multiple = 12;
        });
        let s = looked.steady_state.unwrap();
        assert!(
            s.converged && s.subharmonic && usize::from(s.period_multiple) == m,
            "{omega} rad/s: {s:?}"
        );
        assert!(looked.end_time_s < 10.0, "{}", looked.end_time_s);
        let (a, b) = (
            looked.measurement.unwrap_or_default().transmissibility,
            capped.measurement.unwrap_or_default().transmissibility,
        );
        assert!(
            rel(a, b, 1e-3),
            "{omega} rad/s: {a} on the cycle, {b} over 7–12 s"
        );
        let point = airspring::analysis::sweep::run_point(
            &{
                let mut p = Parameters::thesis();
                p.control.law = LawKind::Position;
                p.orifice.open_diameter_m = 0.5 * M_PER_IN;
                p.solver.integrator = IntegratorKind::Adaptive;
                p.solver.max_period_multiple = 12;
                p
            },
            omega,
        )
        .unwrap();
        let r = point.dominant_ratio.unwrap();
        assert!(
            (r - ratio).abs() < 1e-12,
            "{omega} rad/s: dominant ratio {r}"
        );
    }
}

/// Evaluations per 12 s run: at least 10× fewer than the thesis integrator's 120 000,
/// with no steady-state stop to help.
#[test]
fn adaptive_needs_a_tenth_of_the_thesis_evaluations() {
    for (law, d, omega) in [
        (LawKind::Passive, 0.0, 4.0),
        (LawKind::Passive, 0.5, 6.0),
        (LawKind::Position, 0.5, 6.0),
        (LawKind::Approach, 0.5, 6.0),
    ] {
        let r = run(law, d, omega, |p| p.solver.steady_state_tolerance = 0.0);
        assert!(
            r.rhs_evaluations <= 12_000,
            "{} {d} in ω {omega}: {}",
            law.name(),
            r.rhs_evaluations
        );
    }
}

/// Solver statistics pinned, so a silent change in the step control or the event
/// logic shows (update deliberately).
#[test]
fn solver_statistics_are_pinned() {
    let r = run(LawKind::Approach, 0.5, 6.0, |_| {});
    let e = r.events.unwrap();
    let got = (
        r.steps,
        r.rhs_evaluations,
        e.control,
        e.sliding_entries,
        r.steady_state.unwrap().cycles,
    );
    eprintln!("pinned statistics: {got:?}");
    assert_eq!(got, PINNED);
}

const PINNED: (u64, u64, u64, u64, u64) = (761, 4893, 25, 13, 6);

/// Issue 8, item 7: a run that does not become periodic is measured over
/// `[run.settle_time_s, end]`, as the config key says, not over its last periods.
/// Law 1 with a 0.5 in orifice is not periodic within 12 s at 12 and 20 rad/s; its
/// max/min ratio over 7–12 s must be the one a fine fixed-step run measures there
/// (RK4 at h = 2e-5 s, a tenth of the thesis step: its dead-band switching error,
/// ~0.7% at the thesis step and first order in h, is then below 0.1%).
#[test]
fn an_unsteady_run_is_measured_over_its_settle_window() {
    use airspring::measure::Window;
    for omega in [12.0, 20.0] {
        let a = run(LawKind::Position, 0.5, omega, |_| {});
        let steady = a.steady_state.unwrap();
        let m = a.measurement.unwrap();
        assert!(!steady.converged, "ω {omega}: {steady:?}");
        assert_eq!(m.window, Window::SettleToEnd, "ω {omega}");
        let fine = run(LawKind::Position, 0.5, omega, |p| {
            p.solver.integrator = IntegratorKind::Rk4;
            p.run.step_s = 2e-5;
        });
        let reference = fine.measurement.unwrap().transmissibility_maxmin;
        assert!(
            rel(m.transmissibility, reference, 2e-3),
            "ω {omega}: adaptive {} vs RK4 h = 2e-5 s {reference} over 7–12 s",
            m.transmissibility
        );
    }
}

/// Issue 8, item 6: an adaptive run that would take more steps than its cap is
/// stopped early, naming the model's fastest motion and the parameter behind it
/// (here a cap of 200 steps against the ~1000 a 12 s thesis run takes; the thesis
/// vehicle's fastest motion is the tire on its spring, ω_t = 70 rad/s).
#[test]
fn a_run_past_its_step_cap_is_stopped_naming_the_likely_cause() {
    use airspring::error::SimError;
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.solver.steady_state_tolerance = 0.0;
    let settings = AdaptiveSettings {
        max_steps: 200,
        ..AdaptiveSettings::of(&p)
    };
    let r = AdaptiveRun::start(&p, airspring::run::hybrid_system(&p).unwrap(), settings).unwrap();
    match r.run(&mut NoRecording) {
        Err(e @ SimError::TooManySteps { .. }) => {
            let SimError::TooManySteps {
                steps,
                cause_key,
                rate_per_s,
                time_s,
                ..
            } = e
            else {
                unreachable!()
            };
            assert!((200..=512).contains(&steps), "stopped after {steps} steps");
            assert!(time_s < 12.0);
            assert_eq!(
                (cause_key, rate_per_s),
                ("vehicle.tire_frequency_rad_s", 70.0)
            );
            assert!(
                e.to_string().contains("vehicle.tire_frequency_rad_s"),
                "{e}"
            );
        }
        other => panic!("expected TooManySteps, got {other:?}"),
    }
}
