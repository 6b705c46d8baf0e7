//! Warm-started sweeps (issue 13 item 1): on a branch that is unique the steady
//! state does not depend on where the run started, so the up-, the down- and the
//! independent sweep agree to the steady-state tolerance (the passive curves).

use airspring::analysis::continuation::{hysteresis_bands, sweep_continued, Direction};
use airspring::analysis::sweep::{sweep, SweepCurve, SweepSpec};
use airspring::params::{Configuration, IntegratorKind, Parameters};

#[test]
fn warm_start_changes_no_steady_value_on_the_passive_curves() {
    let mut base = Parameters::thesis();
    base.solver.integrator = IntegratorKind::Adaptive;
    let omegas = [4.0, 6.0, 8.0, 10.0, 14.0];
    let configurations = [
        SweepCurve::Named(Configuration::Closed),
        SweepCurve::Named(Configuration::Accumulated),
    ];
    let spec = SweepSpec {
        base: &base,
        open_diameter_m: 0.0127,
        configurations: &configurations,
        omegas_rad_s: &omegas,
    };
    let cold = sweep(&spec, &|| {}).unwrap();
    let up = sweep_continued(&spec, Direction::Up, &|| {}).unwrap();
    let down = sweep_continued(&spec, Direction::Down, &|| {}).unwrap();
    for ((c, u), d) in cold.iter().zip(&up).zip(&down) {
        for ((pc, pu), pd) in c.points.iter().zip(&u.points).zip(&d.points) {
            for p in [pu, pd] {
                // The steady test's tolerance (solver.steady_state_tolerance, 1e-3 of
                // the range) bounds how far two runs of one steady response differ.
                let rel = (p.transmissibility - pc.transmissibility).abs() / pc.transmissibility;
                assert!(
                    rel < 3e-3,
                    "{} at {}: {} vs {}",
                    c.label,
                    pc.omega_rad_s,
                    p.transmissibility,
                    pc.transmissibility
                );
            }
        }
        assert!(hysteresis_bands(u, d).is_empty(), "{}", c.label);
    }
}
