//! Writing a config and reading it back is the identity (issue 8, item 18):
//! `io::config::to_commented_toml` (what `airspring init` and `fit --out` write)
//! then `io::config::parse` gives the same parameters, bit for bit, over random
//! valid parameter sets and over arbitrary finite values.

use airspring::io::config::{parse, to_commented_toml};
use airspring::params::FlowModelKind;
use airspring::params::IntegratorKind;
use airspring::params::LawKind;
use airspring::Parameters;
use proptest::prelude::*;
use serde_json::Value;

/// Every number of the parameter set in serialisation order, replaced by `f(old, i)`.
fn map_numbers(p: &Parameters, f: &mut dyn FnMut(f64, usize) -> f64) -> Parameters {
    fn walk(v: &mut Value, f: &mut dyn FnMut(f64, usize) -> f64, i: &mut usize) {
        match v {
            Value::Object(m) => m.values_mut().for_each(|v| walk(v, f, i)),
            // Floating-point values only (an integer such as the road's seed stays).
            Value::Number(n) if n.is_f64() => {
                let x = f(n.as_f64().unwrap(), *i);
                *i += 1;
                *v = serde_json::json!(x);
            }
            _ => {}
        }
    }
    let mut v = serde_json::to_value(p).unwrap();
    walk(&mut v, f, &mut 0);
    serde_json::from_value(v).unwrap()
}

/// The parameters' numbers: every f64 field (the walk test counts them; 12 of
/// them the road's keys, 4 the laws' weight, bands and dwell, 20 the air path's:
/// gas 7, pipe 4, ISO 6358 3, stops 6; the accelerometer filter's corner and the
/// valve's 4; the load step's 2 and the levelling valve's 6; the vehicle's body 8
/// and anti-roll bars 2).
const NUMBERS: usize = 95;

fn choices() -> impl Strategy<Value = (LawKind, IntegratorKind, FlowModelKind, Option<bool>)> {
    (
        prop::sample::select(LawKind::ALL.to_vec()),
        prop::sample::select(IntegratorKind::ALL.to_vec()),
        prop::sample::select(FlowModelKind::ALL.to_vec()),
        prop::sample::select(vec![None, Some(true), Some(false)]),
    )
}

fn with_choices(
    mut p: Parameters,
    (law, integrator, flow, lag): (LawKind, IntegratorKind, FlowModelKind, Option<bool>),
) -> Parameters {
    p.control.law = law;
    p.solver.integrator = integrator;
    p.solver.flow_model = flow;
    p.solver.pressure_lag = lag;
    p
}

#[test]
fn the_walk_reaches_every_number() {
    let mut n = 0;
    map_numbers(&Parameters::thesis(), &mut |x, _| {
        n += 1;
        x
    });
    assert_eq!(n, NUMBERS);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Valid parameter sets near the thesis vehicle: every number scaled by its own
    /// factor in [0.8, 1.25] (zeros moved to small positive values), with full
    /// mantissas, so the text form must carry every bit.
    #[test]
    fn a_written_valid_config_reads_back_the_same(
        factors in prop::collection::vec(0.8..1.25f64, NUMBERS),
        choice in choices(),
    ) {
        let p = map_numbers(&Parameters::thesis(), &mut |x, i| {
            // Zeros to small positive values: several zero defaults must stay ≥ 0
            // (the orifice, the laws' hysteresis bands and dwell time).
            if x == 0.0 { (factors[i] - 0.79) * 1e-3 } else { x * factors[i] }
        });
        let mut p = with_choices(p, choice);
        // The stops stay off (a stop's coefficients are ≥ 0 and switch the air network
        // on, which the thesis's dead band and fixed-step integrators refuse), and the
        // pipe's loss coefficient stays ≥ 0.
        for k in [
            &mut p.stops.bump_linear_n_m,
            &mut p.stops.bump_cubic_n_m3,
            &mut p.stops.rebound_linear_n_m,
            &mut p.stops.rebound_cubic_n_m3,
        ] {
            *k = 0.0;
        }
        p.pipe.minor_loss_coefficient = p.pipe.minor_loss_coefficient.abs();
        // The valve takes time constants or a rate limit, not both.
        p.valve.area_rate_limit_m2_s = 0.0;
        prop_assume!(p.validate().is_ok());
        let text = to_commented_toml(&p);
        prop_assert_eq!(parse(&text).unwrap(), p, "{}", text);
    }

    /// Any finite numbers (valid or not: the config format does not validate) round-trip
    /// too, 1e-300 and 1e300 included.
    #[test]
    fn any_finite_numbers_read_back_the_same(
        values in prop::collection::vec(
            any::<f64>().prop_filter("finite", |v| v.is_finite()), NUMBERS),
        choice in choices(),
    ) {
        let p = with_choices(map_numbers(&Parameters::thesis(), &mut |_, i| values[i]), choice);
        let text = to_commented_toml(&p);
        let back = parse(&text).unwrap();
        for ((k, a), (_, b)) in p.named_values().iter().zip(back.named_values().iter()) {
            prop_assert_eq!(a.to_bits(), b.to_bits(), "{}: {} read back as {}", k, a, b);
        }
        prop_assert_eq!(back, p);
    }
}
