//! Any parameter set that validation accepts either runs to a report of finite
//! numbers or fails with a typed error — never a panic, a hang or a NaN in the
//! report (issue 8, item 18). The sets are the thesis vehicle with every number
//! scaled at random by up to ×/÷ 30, and random law, integrator and flow law;
//! most are refused, and each accepted one is run (at most 3 s, so the property
//! stays quick).

use airspring::params::{FlowModelKind, IntegratorKind, LawKind};
use airspring::run::{simulate, NoRecording};
use airspring::Parameters;
use proptest::prelude::*;
use serde_json::Value;

/// Every number of the parameter set scaled by `10^u` where a `Some(u)` is drawn.
fn scaled(p: &Parameters, factors: &[Option<f64>]) -> Parameters {
    fn walk(v: &mut Value, f: &[Option<f64>], i: &mut usize) {
        match v {
            Value::Object(m) => m.values_mut().for_each(|v| walk(v, f, i)),
            Value::Number(n) => {
                // Floating-point values only (an integer such as the road's seed stays).
                if let (Some(Some(u)), true) = (f.get(*i), n.is_f64()) {
                    *v = serde_json::json!(n.as_f64().unwrap() * 10f64.powf(*u));
                }
                *i += 1;
            }
            _ => {}
        }
    }
    let mut v = serde_json::to_value(p).unwrap();
    walk(&mut v, factors, &mut 0);
    serde_json::from_value(v).unwrap()
}

static ACCEPTED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

fn accepted() {
    ACCEPTED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
}

/// The property is worth something only if many sets are accepted and run.
#[test]
fn many_random_sets_are_accepted_and_run() {
    an_accepted_set_runs_or_fails_with_a_typed_error();
    let n = ACCEPTED.load(std::sync::atomic::Ordering::Relaxed);
    assert!(n >= 20, "only {n} of 96 random sets were accepted");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    fn an_accepted_set_runs_or_fails_with_a_typed_error(
        factors in prop::collection::vec(prop::option::weighted(0.08, -1.5..1.5f64), 64),
        law in prop::sample::select(LawKind::ALL.to_vec()),
        integrator in prop::sample::select(IntegratorKind::ALL.to_vec()),
        flow in prop::sample::select(FlowModelKind::ALL.to_vec()),
        orifice_in in 0.0..0.9f64,
    ) {
        let mut p = Parameters::thesis();
        p.control.law = law;
        p.solver.integrator = integrator;
        p.solver.flow_model = flow;
        p.orifice.open_diameter_m = orifice_in * 0.0254;
        let mut p = scaled(&p, &factors);
        p.run.duration_s = p.run.duration_s.min(3.0);
        p.run.step_s = p.run.step_s.max(5e-5);
        if p.validate().is_err() {
            return Ok(());
        }
        accepted();
        match simulate(&p, &mut NoRecording) {
            Ok(r) => {
                let mut numbers = vec![r.air_mass_drift_rel, r.end_time_s];
                numbers.extend(&r.final_state.0);
                if let Some(m) = r.measurement {
                    numbers.extend([
                        m.transmissibility,
                        m.transmissibility_maxmin,
                        m.sprung_amplitude_m,
                        m.tire_amplitude_m,
                    ]);
                }
                prop_assert!(numbers.iter().all(|v| v.is_finite()), "{r:?} from {p:?}");
            }
            // A typed error, with its message: a run that cannot go on.
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }
}
