//! Law 2 on the accelerometer (`approach-accel`, issue 11; MODEL.md "Law 2 on the
//! accelerometer"): the law closes exactly when the product of the filter's
//! estimates is positive, its switches are located to a nanosecond on the filter's
//! states, and it tends to the ideal law 2 as the filter's corner goes to 0 (the
//! estimates' phase lead `3 atan(ω_f/ω)` and gain error vanish).

use airspring::control::{ControlInput, ControlLaw};
use airspring::model::HybridSystem;
use airspring::params::{IntegratorKind, LawKind};
use airspring::physics::State;
use airspring::run::{hybrid_system, simulate, AdaptiveRun, AdaptiveSettings, NoRecording};
use airspring::units::M_PER_IN;
use airspring::Parameters;

fn params(omega: f64, corner: f64) -> Parameters {
    let mut p = Parameters::thesis();
    p.control.law = LawKind::ApproachAccel;
    p.control.accel_filter_rad_s = corner;
    p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    p.terrain.omega_rad_s = omega;
    p.solver.integrator = IntegratorKind::Adaptive;
    p
}

/// At the end of every step the orifice is closed exactly when `x̂ v̂ > 0`, read off
/// the filter's own state slots; at every located control event one estimate stands
/// at 0 to within 1e-9 s of its rate (the estimates are linear in the state, so their
/// rate is the same map applied to the state's derivative).
#[test]
fn the_law_switches_on_the_estimates_located_to_a_nanosecond() {
    let p = params(6.0, 0.5);
    let sys = hybrid_system(&p).unwrap();
    let filter = sys.sensor.expect("approach-accel carries the filter");
    assert_eq!(filter.slot(), 5, "right after the core five");
    let mut r = AdaptiveRun::start(&p, sys, AdaptiveSettings::of(&p)).unwrap();
    let (mut control, mut worst, mut closed, mut open) = (0, 0.0f64, 0, 0);
    loop {
        let o = r.step(&mut NoRecording).unwrap();
        let (t, y) = (r.time_s(), *r.state());
        let (x, v) = filter.estimates(&y);
        if r.events.control > control {
            control = r.events.control;
            let mut d = State::default();
            r.system.evaluate(t, &y, &mut d).unwrap();
            let (xd, vd) = filter.estimates(&d);
            let offset = (x.abs() / xd.abs()).min(v.abs() / vd.abs());
            worst = worst.max(offset);
            assert!(offset < 1e-9, "t = {t}: x̂ = {x}, v̂ = {v}, {offset:e} s");
        } else if x * v != 0.0 {
            let is_closed = r.system.mode.diameter_m == 0.0;
            assert_eq!(is_closed, x * v > 0.0, "t = {t}: x̂ v̂ = {}", x * v);
            if is_closed {
                closed += 1;
            } else {
                open += 1;
            }
            // The law reads the same estimates through its input.
            let mut g = [0.0; 4];
            let n = r
                .system
                .control
                .switching_functions(&ControlInput::sensed(t, &y, Some(&filter)), &mut g);
            assert_eq!(&g[..n], &[x, v]);
        }
        if o.is_final() {
            break;
        }
    }
    eprintln!("{control} control events, worst {worst:.1e} s; {closed} steps closed, {open} open");
    assert!(control >= 8 && closed > 5 && open > 5);
}

/// As ω_f → 0 the estimates tend to the true x_s, v_s (the filter's gain error
/// `1 − (1 + ω_f²/ω²)^(−3/2)` and phase lead `3 atan(ω_f/ω)` vanish): the gap between
/// approach-accel's T and the ideal law 2's shrinks with the corner, and is small
/// (below 0.1 % at a corner 80× below the driving frequency; 0.03 % measured).
#[test]
fn the_accelerometer_law_tends_to_the_ideal_law_2() {
    let omega = 4.0;
    let mut ideal = params(omega, 0.5);
    ideal.control.law = LawKind::Approach;
    let t_ideal = simulate(&ideal, &mut NoRecording)
        .unwrap()
        .measurement
        .unwrap()
        .transmissibility;
    let gaps: Vec<f64> = [0.5, 0.2, 0.05]
        .iter()
        .map(|&wf| {
            let t = simulate(&params(omega, wf), &mut NoRecording)
                .unwrap()
                .measurement
                .unwrap()
                .transmissibility;
            (t - t_ideal).abs() / t_ideal
        })
        .collect();
    eprintln!("T law 2 {t_ideal}; relative gaps at ω_f = 0.5, 0.2, 0.05: {gaps:?}");
    assert!(gaps[0] > gaps[1] && gaps[1] > gaps[2], "{gaps:?}");
    assert!(gaps[2] < 1e-3, "{gaps:?}");
}

/// `control.cutoff_source = "online"` on a sine: the cut-off law decides on its
/// online estimate of the body's frequency instead of the fixed driving frequency.
/// In the steady state the body moves at the driving frequency, so the estimate
/// makes the fixed decision: law 2 at 4 rad/s (below the 9.5 rad/s cut-off; the
/// estimate never crosses it, so the run is law 2's), the open orifice at 20 rad/s
/// (after a start on law 2 until the estimate exists). Each against its fixed
/// counterpart.
#[test]
fn the_online_cutoff_makes_the_fixed_decision_on_a_sine() {
    use airspring::params::CutoffSource;
    let t_of = |omega: f64, law: LawKind, source: CutoffSource| {
        let mut p = params(omega, 0.5);
        p.control.law = law;
        p.control.cutoff_source = source;
        simulate(&p, &mut NoRecording)
            .unwrap()
            .measurement
            .unwrap()
            .transmissibility
    };
    let law2 = t_of(4.0, LawKind::Approach, CutoffSource::Fixed);
    let online = t_of(4.0, LawKind::ApproachCutoff, CutoffSource::Online);
    assert!(
        (online - law2).abs() < 1e-9 * law2,
        "{online} vs law 2 {law2}"
    );
    let open = t_of(20.0, LawKind::Passive, CutoffSource::Fixed);
    let fixed = t_of(20.0, LawKind::ApproachCutoff, CutoffSource::Fixed);
    let online = t_of(20.0, LawKind::ApproachCutoff, CutoffSource::Online);
    assert_eq!(
        fixed, open,
        "the fixed decision at 20 rad/s is the open orifice"
    );
    let law2 = t_of(20.0, LawKind::Approach, CutoffSource::Fixed);
    eprintln!("20 rad/s: open {open}, online {online}, law 2 {law2}");
    assert!(
        (online - open).abs() < 1e-3 * open && (law2 - open).abs() > 0.05 * open,
        "online {online}, open {open}, law 2 {law2}"
    );
}
