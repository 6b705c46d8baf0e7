//! Impulse tests against physics (issue 4): the closed spring's free response
//! has MODEL.md's linearised natural frequency, and a linear one-mass reference
//! with a known damping ratio gives that ratio back.

use airspring::analysis::impulse::{
    analyse_free_response, simulate_impulse, Excitation, ImpulseOptions, LinearPrediction,
};
use airspring::physics::LinearSpring;
use airspring::Parameters;

/// The thesis vehicle on a rigid base: a tire mass 10⁴ times heavier with the same
/// tire frequency barely moves, so the sprung mass sees the air spring alone, as
/// MODEL.md's linearisation assumes.
fn on_rigid_base() -> Parameters {
    let mut p = Parameters::thesis();
    p.vehicle.tire_mass_kg *= 1e4;
    p
}

#[test]
fn closed_spring_rings_at_model_md_natural_frequency() {
    let p = on_rigid_base();
    let opts = ImpulseOptions {
        excitation: Excitation::Velocity(0.01), // about 1 mm: linear
        ..ImpulseOptions::default()
    };
    let r = simulate_impulse(&p, &opts).unwrap();
    let want = LinearSpring::of(&p).closed_natural_frequency_rad_s;
    let got = r.response.natural_frequency_rad_s;
    eprintln!(
        "closed spring: ω_n measured {got:.5} rad/s, MODEL.md {want:.5} rad/s ({:+.3}%)",
        100.0 * (got / want - 1.0)
    );
    // 1%: the tolerance; the thesis's one-evaluation pressure lag moves it ~0.25%.
    assert!(
        (got - want).abs() < 0.01 * want,
        "natural frequency {got} rad/s, MODEL.md {want} rad/s ({:?})",
        r.response
    );
    assert_eq!(
        r.prediction.closed_natural_frequency_rad_s,
        LinearPrediction::of(&p).closed_natural_frequency_rad_s
    );
}

#[test]
fn closed_spring_damping_ratio_is_the_linear_one() {
    // The closed spring on a rigid base with the RK4 integrator (no pressure lag) is
    // the linear one-mass oscillator m_s ẍ + c_s ẋ + k x = 0 at small amplitude.
    let mut p = on_rigid_base();
    p.solver.integrator = airspring::params::IntegratorKind::Rk4;
    let opts = ImpulseOptions {
        excitation: Excitation::Displacement(0.001),
        ..ImpulseOptions::default()
    };
    let r = simulate_impulse(&p, &opts).unwrap();
    let want = LinearSpring::of(&p).closed_damping_ratio;
    let got = r.response.damping_ratio;
    eprintln!(
        "closed spring, RK4: ζ measured {got:.5}, linear {want:.5} ({:+.3}%)",
        100.0 * (got / want - 1.0)
    );
    assert!(
        (got - want).abs() < 0.02 * want,
        "damping ratio {got}, linear {want} ({:?})",
        r.response
    );
}

#[test]
fn linear_one_mass_reference_gives_its_damping_ratio() {
    // x'' + 2ζω x' + ω² x = 0 integrated with small RK4 steps (independent of the
    // model), from an initial velocity, for several damping ratios.
    for zeta in [0.02, 0.1, 0.3] {
        let (w, h) = (8.0, 1e-3);
        let (mut x, mut v) = (0.0f64, 0.05f64);
        let f = |x: f64, v: f64| -2.0 * zeta * w * v - w * w * x;
        let (mut t, mut ts, mut xs) = (0.0, vec![0.0], vec![0.0]);
        for _ in 0..6000 {
            let (k1x, k1v) = (v, f(x, v));
            let (k2x, k2v) = (v + 0.5 * h * k1v, f(x + 0.5 * h * k1x, v + 0.5 * h * k1v));
            let (k3x, k3v) = (v + 0.5 * h * k2v, f(x + 0.5 * h * k2x, v + 0.5 * h * k2v));
            let (k4x, k4v) = (v + h * k3v, f(x + h * k3x, v + h * k3v));
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            t += h;
            ts.push(t);
            xs.push(x);
        }
        let r = analyse_free_response(&ts, &xs, 3).unwrap();
        eprintln!(
            "one-mass ζ = {zeta}: measured {:.5} ({:+.3}%), ω_n {:.5}",
            r.damping_ratio,
            100.0 * (r.damping_ratio / zeta - 1.0),
            r.natural_frequency_rad_s
        );
        assert!(
            (r.damping_ratio - zeta).abs() < 0.02 * zeta,
            "ζ = {zeta}: measured {r:?}"
        );
        assert!((r.natural_frequency_rad_s - w).abs() < 0.01 * w, "{r:?}");
    }
}

#[test]
fn open_orifice_lowers_the_impulse_frequency() {
    let closed = simulate_impulse(&Parameters::thesis(), &ImpulseOptions::default()).unwrap();
    let mut p = Parameters::thesis();
    p.orifice.open_diameter_m = 0.75 * airspring::units::M_PER_IN;
    let open = simulate_impulse(&p, &ImpulseOptions::default()).unwrap();
    assert!(
        open.response.damped_frequency_rad_s < closed.response.damped_frequency_rad_s,
        "open {:?} vs closed {:?}",
        open.response,
        closed.response
    );
}

#[test]
fn bad_excitation_is_an_error() {
    let opts = ImpulseOptions {
        excitation: Excitation::Velocity(0.0),
        ..ImpulseOptions::default()
    };
    let e = simulate_impulse(&Parameters::thesis(), &opts).unwrap_err();
    assert!(e.to_string().contains("non-zero"), "{e}");
}
