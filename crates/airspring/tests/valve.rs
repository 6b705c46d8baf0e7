//! The valve between the law's command and the orifice (issue 11 §2; MODEL.md "The
//! valve"): with no delay and no time constant the run is today's bit for bit, and
//! on a commanded step the opening the flow sees follows the closed forms of a pure
//! delay and a first-order (or rate-limited) response.

use std::f64::consts::PI;

use airspring::control::{ControlInput, ControlLaw, MAX_SWITCHING_FUNCTIONS};
use airspring::excitation::FlatTerrain;
use airspring::model::{HybridCar, HybridSystem};
use airspring::params::{IntegratorKind, LawKind};
use airspring::physics::{AnyFlow, DeadBand, QuarterCar, State, Valve};
use airspring::run::{hybrid_system, AdaptiveRun, AdaptiveSettings, NoRecording, StepOutcome};
use airspring::units::M_PER_IN;
use airspring::Parameters;

const D_OPEN: f64 = 0.5 * M_PER_IN;

fn area(d: f64) -> f64 {
    PI * d * d / 4.0
}

/// The valve code path with a zero delay, time constants and rate (forced on: the
/// parameters alone would give no valve at all) gives the run without a valve bit
/// for bit: the same steps, events and transmissibility, for law 2 and skyhook.
#[test]
fn a_zero_valve_is_the_run_without_one_bit_for_bit() {
    for law in [LawKind::Approach, LawKind::Skyhook] {
        let mut p = Parameters::thesis();
        p.control.law = law;
        p.orifice.open_diameter_m = D_OPEN;
        p.terrain.omega_rad_s = 6.0;
        p.solver.integrator = IntegratorKind::Adaptive;
        assert!(Valve::of(&p.valve).is_none(), "all-zero [valve]: no valve");
        let zero = Valve {
            delay_s: 0.0,
            opening_time_constant_s: 0.0,
            closing_time_constant_s: 0.0,
            area_rate_limit_m2_s: 0.0,
        };
        let run = |valve: Option<Valve>| {
            let sys = hybrid_system(&p).unwrap().with_valve(valve);
            AdaptiveRun::start(&p, sys, AdaptiveSettings::of(&p))
                .unwrap()
                .run(&mut NoRecording)
                .unwrap()
        };
        let (without, with) = (run(None), run(Some(zero)));
        let m = |r: &airspring::run::RunReport| r.measurement.unwrap().transmissibility;
        assert_eq!(m(&without).to_bits(), m(&with).to_bits(), "{}", law.name());
        assert_eq!(
            (without.steps, without.rhs_evaluations, without.events),
            (with.steps, with.rhs_evaluations, with.events)
        );
    }
}

/// A law that commands the open orifice from `t_on` to `t_off` (two time functions,
/// located like any law's).
#[derive(Debug, Clone, Copy)]
struct CommandedStep {
    t_on: f64,
    t_off: f64,
}

impl ControlLaw for CommandedStep {
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        if s.t_s > self.t_on && s.t_s < self.t_off {
            D_OPEN
        } else {
            0.0
        }
    }
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        g[0] = s.t_s - self.t_on;
        g[1] = self.t_off - s.t_s;
        2
    }
    fn orifice_diameter_on_sides_m(&self, positive: &[bool]) -> Option<f64> {
        Some(if positive[0] && positive[1] {
            D_OPEN
        } else {
            0.0
        })
    }
}

/// The body released at 0.1 m/s on level ground, the commanded step through the
/// valve; at every accepted step end the area the flow sees (the evaluation's
/// `orifice_diameter_m`) against `area_of(t)`, and the command against the step.
/// Returns the worst relative error, and whether an accepted time landed on each
/// delayed arrival (the valve's events are located).
fn run_step(valve: Valve, area_of: impl Fn(f64) -> f64, law: CommandedStep) -> (f64, usize) {
    let mut p = Parameters::thesis();
    p.orifice.open_diameter_m = D_OPEN;
    p.solver.integrator = IntegratorKind::Adaptive;
    p.run.initial_sprung_velocity_m_s = 0.1;
    p.run.duration_s = 3.0;
    p.solver.steady_state_tolerance = 0.0;
    let sys = HybridCar::new(
        QuarterCar::new(&p),
        law,
        FlatTerrain,
        AnyFlow::new(&p),
        DeadBand::new(p.orifice.dead_band),
    )
    .with_valve(Some(valve));
    let mut r = AdaptiveRun::start(&p, sys, AdaptiveSettings::of(&p)).unwrap();
    let arrivals = [law.t_on + valve.delay_s, law.t_off + valve.delay_s];
    let (mut worst, mut landed) = (0.0f64, 0);
    loop {
        let o = r.step(&mut NoRecording).unwrap();
        let (t, y) = (r.time_s(), *r.state());
        if o == StepOutcome::Stepped || o.is_final() {
            let mut d = State::default();
            let ev = r.system.evaluate(t, &y, &mut d).unwrap();
            let (want, got) = (area_of(t), area(ev.orifice_diameter_m));
            worst = worst.max((got - want).abs() / area(D_OPEN));
            let commanded = if t >= law.t_on && t < law.t_off {
                D_OPEN
            } else {
                0.0
            };
            // At the switching instants themselves either side is the command.
            if (t - law.t_on).abs() > 1e-9 && (t - law.t_off).abs() > 1e-9 {
                assert_eq!(ev.orifice_command_diameter_m, commanded, "t = {t}");
            }
        }
        landed += arrivals.iter().filter(|a| (t - *a).abs() < 1e-9).count();
        if o.is_final() {
            break;
        }
    }
    (worst, landed)
}

/// A pure delay and first-order opening and closing with their own time constants:
/// `A = A_o (1 − e^{−(t − t_on − τ_d)/τ_o})` after the delayed opening, and from the
/// area reached at the delayed closing `A₁ e^{−(t − t_off − τ_d)/τ_c}`.
#[test]
fn delay_and_first_order_response_follow_their_closed_forms() {
    let (td, to, tc) = (0.05, 0.03, 0.08);
    let law = CommandedStep {
        t_on: 0.4,
        t_off: 0.9,
    };
    let a_o = area(D_OPEN);
    let opening = move |t: f64| a_o * (1.0 - (-(t - law.t_on - td) / to).exp());
    let closed_form = move |t: f64| {
        if t < law.t_on + td {
            0.0
        } else if t < law.t_off + td {
            opening(t)
        } else {
            opening(law.t_off + td) * (-(t - law.t_off - td) / tc).exp()
        }
    };
    let valve = Valve {
        delay_s: td,
        opening_time_constant_s: to,
        closing_time_constant_s: tc,
        area_rate_limit_m2_s: 0.0,
    };
    let (worst, landed) = run_step(valve, closed_form, law);
    eprintln!("first order: worst area error {worst:e} of the open area, {landed} arrivals met");
    // The command's switch is a located event (to 1e-9 s, as every law's); an error
    // δt in its time moves the area by at most δt/τ of the open area.
    assert!(worst < 1e-9 / to.min(tc), "{worst:e}");
    assert_eq!(
        landed, 2,
        "both delayed commands arrive at an accepted time"
    );
}

/// A pure delay alone: the opening is the command shifted by τ_d.
#[test]
fn a_pure_delay_shifts_the_command() {
    let td = 0.1;
    let law = CommandedStep {
        t_on: 0.4,
        t_off: 0.9,
    };
    let a_o = area(D_OPEN);
    let shifted = move |t: f64| {
        if t >= law.t_on + td && t < law.t_off + td {
            a_o
        } else {
            0.0
        }
    };
    let valve = Valve {
        delay_s: td,
        opening_time_constant_s: 0.0,
        closing_time_constant_s: 0.0,
        area_rate_limit_m2_s: 0.0,
    };
    let (worst, landed) = run_step(valve, shifted, law);
    assert_eq!(worst, 0.0);
    assert_eq!(landed, 2);
}

/// A rate limit: the area ramps at `r` to the open area and back,
/// `A = min(r (t − t_on), A_o)`, reaching it at `t_on + A_o/r` (a located kink).
#[test]
fn a_rate_limited_area_ramps() {
    let a_o = area(D_OPEN);
    let rate = a_o / 0.2;
    let law = CommandedStep {
        t_on: 0.4,
        t_off: 0.9,
    };
    let ramp = move |t: f64| {
        if t < law.t_off {
            (rate * (t - law.t_on)).clamp(0.0, a_o)
        } else {
            (a_o - rate * (t - law.t_off)).clamp(0.0, a_o)
        }
    };
    let valve = Valve {
        delay_s: 0.0,
        opening_time_constant_s: 0.0,
        closing_time_constant_s: 0.0,
        area_rate_limit_m2_s: rate,
    };
    let (worst, _) = run_step(valve, ramp, law);
    // As above: a switch located to 1e-9 s moves the ramp by 1e-9 r.
    assert!(worst < 1e-9 * rate / a_o, "{worst:e}");
}
