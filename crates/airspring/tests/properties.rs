//! Invariants over random designs and inputs (proptest).

use airspring::integrators::ThesisIntegrator;
use airspring::measure::ThesisMeasurement;
use airspring::params::LawKind;
use airspring::run::{simulate, stagewise_system, FixedStepRun, NoRecording, StepOutcome};
use airspring::Parameters;
use proptest::prelude::*;

fn law() -> impl Strategy<Value = LawKind> {
    prop::sample::select(LawKind::ALL.to_vec())
}

fn design(sprung_kg: f64, accumulator_l: f64, orifice_m: f64, law: LawKind) -> Parameters {
    let mut p = Parameters::thesis();
    p.vehicle.sprung_mass_kg = sprung_kg;
    p.air_spring.accumulator_volume_m3 = accumulator_l * 1e-3;
    p.orifice.open_diameter_m = orifice_m;
    p.control.law = law;
    p.run.duration_s = 3.0;
    p
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Any design at static equilibrium on level ground stays there (every step).
    #[test]
    fn static_equilibrium_stays_at_rest(
        sprung_kg in 30.0..120.0f64, accumulator_l in 0.5..4.0f64, orifice_m in 0.0..0.02f64, law in law(),
    ) {
        let mut p = design(sprung_kg, accumulator_l, orifice_m, law);
        p.terrain.amplitude_m = 0.0;
        let mut sim = FixedStepRun::start(&p, stagewise_system(&p).unwrap(), ThesisIntegrator::new(p.run.step_s)).unwrap();
        loop {
            let done = sim.step().unwrap() == StepOutcome::ReachedEnd;
            let y = sim.state();
            prop_assert!(y.sprung_displacement_m().abs() < 1e-9 && y.tire_displacement_m().abs() < 1e-9, "moved to {:?}", y);
            if done { break; }
        }
    }

    /// Whatever flows through the orifice, spring + accumulator keep their air.
    #[test]
    fn air_mass_is_conserved(
        accumulator_l in 0.5..4.0f64, orifice_m in 0.003..0.02f64, law in law(),
        omega in 2.0..20.0f64, amplitude_m in 0.002..0.02f64,
    ) {
        let mut p = design(Parameters::thesis().vehicle.sprung_mass_kg, accumulator_l, orifice_m, law);
        p.terrain.omega_rad_s = omega;
        p.terrain.amplitude_m = amplitude_m;
        let r = simulate(&p, &mut NoRecording).unwrap();
        prop_assert!(r.air_mass_drift_rel.abs() < 1e-12, "drift {}", r.air_mass_drift_rel);
    }

    /// The thesis measurement of two in-phase sines is their amplitude ratio.
    #[test]
    fn measurement_of_sines_is_their_ratio(ratio in 0.05..5.0f64, omega in 2.0..40.0f64) {
        let mut m = ThesisMeasurement::new(7.0, 0.05);
        let h = 2e-4;
        m.observe(0.0, 0.0, 0.0);
        for i in 1..=60_000 {
            let t = i as f64 * h;
            let x = 0.01 * (omega * t).sin();
            m.observe(t, ratio * x, x);
        }
        // Sampling a sine every h can miss its crest by at most 1 − cos(ωh/2).
        let tol = 1.0 - (omega * h / 2.0).cos() + 1e-12;
        let r = m.result();
        prop_assert!((r.transmissibility_maxmin / ratio - 1.0).abs() < 2.0 * tol, "{:?}", r);
    }
}
