//! The refusals every front end shares (issue 20): the library refuses them itself,
//! so the CLI and Python refuse the same inputs, and the figures' analysis and the
//! ride table are the library's.

use airspring::analysis::continuation::{check_warm_start, sweep_continued, Direction};
use airspring::analysis::impulse::{simulate_impulse, Excitation, ImpulseOptions};
use airspring::analysis::sweep::{sweep, SweepCurve, SweepError, SweepSpec};
use airspring::analysis::thesis_figures;
use airspring::error::{ImpulseError, WarmStartError};
use airspring::params::{Configuration, IntegratorKind, TerrainKind};
use airspring::{Error, Parameters};

fn adaptive() -> Parameters {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.solver.pressure_lag = None;
    p
}

fn spec<'a>(p: &'a Parameters, c: &'a [SweepCurve], w: &'a [f64]) -> SweepSpec<'a> {
    SweepSpec {
        base: p,
        open_diameter_m: 0.0127,
        configurations: c,
        omegas_rad_s: w,
    }
}

#[test]
fn a_warm_start_needs_the_adaptive_integrator_and_a_car_that_does_not_change() {
    assert!(matches!(
        check_warm_start(&Parameters::thesis()),
        Err(WarmStartError::NotAdaptive {
            integrator: "thesis"
        })
    ));
    let mut p = adaptive();
    assert_eq!(check_warm_start(&p), Ok(()));
    p.levelling.enabled = true;
    let e = check_warm_start(&p).unwrap_err();
    assert!(e.to_string().contains("levelling.enabled = true"), "{e}");
    let mut p = adaptive();
    p.vehicle.load_step_kg = 10.0;
    let curves = [SweepCurve::Scenario];
    let e = sweep_continued(&spec(&p, &curves, &[4.0, 5.0]), Direction::Up, &|| {}).unwrap_err();
    assert!(
        matches!(e, SweepError::WarmStart(WarmStartError::Changing(ref s)) if s.key == "vehicle.load_step_kg"),
        "{e}"
    );
}

#[test]
fn a_sweep_refuses_a_road_and_a_configuration_given_twice() {
    let mut p = adaptive();
    p.terrain.kind = TerrainKind::Bump;
    let curves = [SweepCurve::Scenario];
    let e = sweep(&spec(&p, &curves, &[4.0]), &|| {}).unwrap_err();
    assert!(matches!(e, SweepError::NotSine { kind: "bump" }), "{e}");
    let p = adaptive();
    let twice = [
        SweepCurve::from(Configuration::Closed),
        SweepCurve::from(Configuration::Closed),
    ];
    let e = sweep(&spec(&p, &twice, &[4.0]), &|| {}).unwrap_err();
    assert!(e.to_string().contains("`closed` is given twice"), "{e}");
}

#[test]
fn an_impulse_test_refuses_what_the_cli_refused() {
    let p = Parameters::thesis();
    let refused = |opts: ImpulseOptions, p: &Parameters| match simulate_impulse(p, &opts) {
        Err(Error::Impulse(e)) => e,
        other => panic!("{opts:?}: {:?}", other.map(|r| r.response)),
    };
    let base = ImpulseOptions::default();
    assert_eq!(
        refused(ImpulseOptions { cycles: 0, ..base }, &p),
        ImpulseError::NoCycles
    );
    assert_eq!(
        refused(
            ImpulseOptions {
                excitation: Excitation::Velocity(0.0),
                ..base
            },
            &p
        ),
        ImpulseError::Velocity(0.0)
    );
    assert!(matches!(
        refused(
            ImpulseOptions {
                excitation: Excitation::Displacement(f64::NAN),
                ..base
            },
            &p
        ),
        ImpulseError::Displacement(_)
    ));
    assert_eq!(
        refused(
            ImpulseOptions {
                duration_s: -1.0,
                ..base
            },
            &p
        ),
        ImpulseError::Duration(-1.0)
    );
    let mut q = p;
    q.vehicle.load_step_kg = 10.0;
    let e = refused(base, &q);
    assert!(e.to_string().contains("vehicle.load_step_kg = 10"), "{e}");
    assert!(Error::Impulse(e).is_bad_input());
}

#[test]
fn the_figures_grid_needs_two_points_and_refines_strictly_inside_the_peak() {
    assert!(matches!(
        thesis_figures::grid(1),
        Err(SweepError::Grid { value, .. }) if value == 1.0
    ));
    let grid = thesis_figures::grid(5).unwrap();
    let omegas = grid.omegas_rad_s();
    let base = thesis_figures::base_parameters(IntegratorKind::Adaptive);
    let curves = [SweepCurve::from(Configuration::Mechanical)];
    let s = SweepSpec {
        base: &base,
        open_diameter_m: airspring::analysis::sweep::DEFAULT_OPEN_DIAMETER_M,
        configurations: &curves,
        omegas_rad_s: &omegas,
    };
    let swept = thesis_figures::sweep_figures(&s, &|| {}, &|| false).unwrap();
    let extra = thesis_figures::refinement_omegas(&swept[0]);
    assert_eq!(extra.len(), thesis_figures::PEAK_REFINEMENT_POINTS);
    let refined = thesis_figures::refine_peaks(&s, swept, &|| {}, &|| false).unwrap();
    let w: Vec<f64> = refined[0].points.iter().map(|p| p.omega_rad_s).collect();
    assert_eq!(w.len(), 5 + thesis_figures::PEAK_REFINEMENT_POINTS);
    assert!(w.windows(2).all(|p| p[0] < p[1]), "{w:?}");
    // The reference runs from rest nowhere: it is no run.
    let (near, from_rest) = thesis_figures::partition(&s);
    assert_eq!((near.len(), from_rest.len()), (1, 0));
}

#[test]
fn a_stopped_figure_sweep_runs_nothing() {
    // Both sides (continued, from rest) and the refinement check the stop before
    // each run: stopped from the start, not one run is made.
    let grid = thesis_figures::grid(6).unwrap();
    let omegas = grid.omegas_rad_s();
    let base = thesis_figures::base_parameters(IntegratorKind::Adaptive);
    let curves = thesis_figures::configurations();
    let s = SweepSpec {
        base: &base,
        open_diameter_m: airspring::analysis::sweep::DEFAULT_OPEN_DIAMETER_M,
        configurations: &curves,
        omegas_rad_s: &omegas,
    };
    let done = std::sync::atomic::AtomicUsize::new(0);
    let tick = || {
        done.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    };
    let e = thesis_figures::sweep_figures(&s, &tick, &|| true).unwrap_err();
    assert!(matches!(e, SweepError::Stopped), "{e}");
    let swept = thesis_figures::sweep_figures(&s, &|| {}, &|| false).unwrap();
    let e = thesis_figures::refine_peaks(&s, swept, &tick, &|| true).unwrap_err();
    assert!(matches!(e, SweepError::Stopped), "{e}");
    assert_eq!(done.load(std::sync::atomic::Ordering::Relaxed), 0);
}
