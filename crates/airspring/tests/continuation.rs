//! Sweeps as a continuation (issue 13, item 1 and the warm starts of item 4): on a
//! branch that is unique the steady state does not depend on where the run started,
//! so a continuation — each frequency started from the previous frequencies'
//! steady states, extrapolated by the secant predictor — must give the values of
//! independent runs from rest.

use airspring::analysis::continuation::{sweep_continued, Direction};
use airspring::analysis::sweep::{
    sweep, FrequencyGrid, Spacing, SweepCurve, SweepSpec, DEFAULT_OPEN_DIAMETER_M,
};
use airspring::params::{Configuration, IntegratorKind};
use airspring::Parameters;

/// The check's bound on the relative difference of T. Each run is found steady when
/// every max and min of both masses repeats to `steady_state_tolerance` (1e-3) of its
/// range, so each of the two ranges in T = range_s / range_t can sit up to 2e-3 of
/// itself from the steady one; two runs, each that far off in opposite directions,
/// differ by at most 4 × 2e-3 of T. The integration error (rtol 1e-5) is far below.
const BOUND: f64 = 8e-3;

#[test]
fn a_continuation_gives_the_passive_curves_of_independent_runs() {
    let mut base = Parameters::thesis();
    base.solver.integrator = IntegratorKind::Adaptive;
    base.solver.pressure_lag = None;
    let omegas = FrequencyGrid::new(3.0, 40.0, 24, Spacing::Log)
        .unwrap()
        .omegas_rad_s();
    let configurations: Vec<SweepCurve> = [Configuration::Closed, Configuration::Accumulated]
        .iter()
        .map(|&c| c.into())
        .collect();
    let spec = SweepSpec {
        base: &base,
        open_diameter_m: DEFAULT_OPEN_DIAMETER_M,
        configurations: &configurations,
        omegas_rad_s: &omegas,
    };
    let cold = sweep(&spec, &|| {}).unwrap();
    for direction in [Direction::Down, Direction::Up] {
        let warm = sweep_continued(&spec, direction, &|| {}).unwrap();
        for (c, w) in cold.iter().zip(&warm) {
            assert_eq!(c.configuration, w.configuration);
            for (a, b) in c.points.iter().zip(&w.points) {
                assert_eq!(a.omega_rad_s, b.omega_rad_s);
                let rel = (b.transmissibility / a.transmissibility - 1.0).abs();
                assert!(
                    rel < BOUND,
                    "{} {direction:?} at {:.3} rad/s: T {} continued, {} from rest ({rel:.2e})",
                    c.label,
                    a.omega_rad_s,
                    b.transmissibility,
                    a.transmissibility
                );
            }
        }
    }
}
