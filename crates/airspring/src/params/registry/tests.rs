use super::*;
use crate::params::dotted::{keys, KeyValue};
use crate::params::probe::probed_sections;
use crate::units::M_PER_IN;

#[test]
fn every_field_of_the_parameters_has_exactly_one_entry_in_order() {
    // The serde derive's fields, read by the probe, against the registry.
    let registered: Vec<(&str, &str)> = KEYS
        .iter()
        .filter(|k| !matches!(k.access, Access::ConfigOnly))
        .map(|k| (k.section, k.key))
        .collect();
    let probed: Vec<(&str, &str)> = probed_sections()
        .iter()
        .flat_map(|(s, fields)| fields.iter().map(move |f| (*s, *f)))
        .collect();
    assert_eq!(registered, probed);
    for k in KEYS {
        assert_eq!(k.dotted_key, format!("{}.{}", k.section, k.key));
        assert!(!k.doc.is_empty(), "{} has no documentation", k.dotted_key);
    }
    assert_eq!(keys().len(), probed.len());
}

#[test]
fn every_entry_reads_and_writes_its_own_field() {
    let base = Parameters::thesis();
    for k in KEYS {
        match k.access {
            Access::Number { get, set } => {
                let mut p = base;
                let v = get(&p) + 1.25;
                set(&mut p, v);
                // serde names the same field by the entry's key …
                assert_eq!(
                    p.get_key(k.dotted_key),
                    Ok(KeyValue::Number(v)),
                    "{}",
                    k.dotted_key
                );
                // … and no other key moved.
                for o in KEYS.iter().filter(|o| o.dotted_key != k.dotted_key) {
                    assert_eq!(
                        o.number(&p),
                        o.number(&base),
                        "{} moved {}",
                        k.dotted_key,
                        o.dotted_key
                    );
                }
            }
            Access::Optional { get, set } => {
                let mut p = base;
                set(&mut p, Some(1.25));
                assert_eq!(get(&p), Some(1.25));
                assert_eq!(p.get_key(k.dotted_key), Ok(KeyValue::Number(1.25)));
            }
            Access::Other(touch) => {
                touch(&base);
                assert!(
                    !matches!(base.get_key(k.dotted_key), Ok(KeyValue::Number(x)) if x.fract() != 0.0),
                    "{} holds a number: declare it with number!",
                    k.dotted_key
                );
            }
            Access::ConfigOnly => assert!(base.get_key(k.dotted_key).is_err()),
        }
    }
}

#[test]
fn studies_vary_numbers_and_names_resolve_once() {
    for k in optimisable().chain(fittable()) {
        assert!(
            matches!(k.access, Access::Number { .. } | Access::Optional { .. }),
            "{} is varied but holds no number",
            k.dotted_key
        );
    }
    let mut names: Vec<&str> = KEYS
        .iter()
        .flat_map(|k| k.aliases.iter().map(|a| a.name))
        .collect();
    let n = names.len();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), n, "an alias twice");
    for name in &names {
        assert!(
            spec(name).is_none() && KEYS.iter().all(|k| k.key != *name),
            "alias {name} is a key"
        );
    }
    let r = resolve("cs").unwrap();
    assert_eq!(r.spec.dotted_key, "vehicle.spring_damping_n_s_m");
    assert_eq!(r.unit, "N·s/m");
    let r = resolve("orifice_in").unwrap();
    assert_eq!((r.spec.key, r.unit), ("open_diameter_m", "in"));
    assert_eq!(r.to_si(1.0), M_PER_IN);
    assert_eq!(
        resolve("spring_damping_n_s_m").unwrap().spec.short_name(),
        "cs"
    );
    assert_eq!(
        resolve("control.cutoff_rad_s").unwrap().spec.key,
        "cutoff_rad_s"
    );
    let e = resolve("delay_s").unwrap_err();
    assert!(
        e.to_string()
            .contains("`valve.delay_s` or `levelling.delay_s`"),
        "{e}"
    );
    assert!(resolve("no_such_key").is_err());
    // Today's fit names, each one key.
    for (name, key) in [
        ("cs", "vehicle.spring_damping_n_s_m"),
        ("accumulator_volume", "air_spring.accumulator_volume_m3"),
        ("dead_band", "orifice.dead_band"),
        ("discharge_coefficient", "orifice.discharge_coefficient"),
        ("tire_frequency", "vehicle.tire_frequency_rad_s"),
        ("tire_damping_ratio", "vehicle.tire_damping_ratio"),
        ("pipe_diameter", "pipe.inner_diameter_m"),
        ("heat_time_constant", "gas.heat_time_constant_s"),
        ("polytropic_exponent", "gas.polytropic_exponent"),
    ] {
        let r = resolve(name).unwrap();
        assert_eq!(r.spec.dotted_key, key);
        assert!(r.spec.fittable, "{name}");
        assert_eq!(r.spec.short_name(), name);
    }
    assert_eq!(fittable().count(), 9);
    assert_eq!(
        numeric_key("delay_s").map(|k| k.dotted_key),
        Some("valve.delay_s")
    );
}

#[test]
fn the_defaults_lie_in_their_ranges_and_the_ranges_are_finite() {
    let p = Parameters::thesis();
    for k in KEYS {
        let Some(r) = k.range else { continue };
        assert!(
            r.lo <= r.hi && r.lo.is_finite() && r.hi.is_finite(),
            "{}",
            k.dotted_key
        );
        let v = k.get(&p);
        assert!(r.admits(v), "{} = {v}", k.dotted_key);
        assert!(
            k.number(&p).is_some(),
            "{} has a range but no number",
            k.dotted_key
        );
    }
}

#[test]
fn every_number_is_bounded_here_or_in_code() {
    // The road's own fields are bounded with the road (`excitation::bounds`).
    let p = Parameters::thesis();
    for k in KEYS
        .iter()
        .filter(|k| k.number(&p).is_some() || matches!(k.access, Access::Optional { .. }))
    {
        let bounded = k.range.is_some()
            || k.in_code
            || k.section == "terrain"
            || ["run.step_s", "run.duration_s", "run.output_interval_s"].contains(&k.dotted_key);
        assert!(bounded, "{} has no range", k.dotted_key);
    }
}

#[test]
fn thesis_units_match_the_thesis_input() {
    // Thesis input: ms = 4.6 slug, cs = 11 lbf·s/ft, av = 0.08 ft³, dh = 10.5 in.
    let p = Parameters::thesis();
    for (key, thesis) in [
        ("sprung_mass_kg", 4.6),
        ("spring_damping_n_s_m", 11.0),
        ("accumulator_volume_m3", 0.08),
        ("design_height_m", 10.5),
        ("piston_diameter_m", 2.35),
    ] {
        let k = resolve(key).unwrap().spec;
        assert!(
            (k.to_thesis(k.get(&p)) / thesis - 1.0).abs() < 1e-12,
            "{key}"
        );
    }
}

#[test]
fn a_value_beyond_its_range_is_refused_naming_the_key_and_the_range() {
    for (key, value) in [
        ("air_spring.accumulator_volume_m3", 1e300),
        ("control.accel_filter_rad_s", 1e9),
        ("pipe.minor_loss_coefficient", 1e300),
        ("gas.heat_time_constant_s", 1e-9),
        ("gas.film_coefficient_w_m2_k", 1e12),
        ("pipe.length_m", 1e-9),
        ("levelling.supply_diameter_m", 0.5),
        ("levelling.exhaust_diameter_m", 0.5),
        ("run.initial_sprung_velocity_m_s", 1e300),
    ] {
        let mut p = Parameters::thesis();
        p.set_key(key, KeyValue::Number(value)).unwrap();
        let e = p.validate().unwrap_err();
        let q = e
            .problems
            .iter()
            .find(|q| q.key == key)
            .unwrap_or_else(|| panic!("{key} = {value} not named: {e}"));
        assert!(q.requirement.contains("must lie in"), "{e}");
        assert_eq!(q.value, value);
    }
    // 0 is a valve lag's "off", below its range.
    // (adaptive: the fixed step would name the lag as too fast for its step first)
    let mut p = Parameters::thesis();
    p.solver.integrator = crate::params::IntegratorKind::Adaptive;
    p.valve.opening_time_constant_s = 5e-7;
    let e = p.validate().unwrap_err();
    assert!(e.to_string().contains("must be 0 (off) or lie in"), "{e}");
    // Open bounds are shown open.
    let mut p = Parameters::thesis();
    p.orifice.discharge_coefficient = 1.5;
    p.iso6358.critical_pressure_ratio = 1.0;
    let e = p.validate().unwrap_err().to_string();
    assert!(e.contains("must lie in (0, 1]"), "{e}");
    assert!(e.contains("must lie in (0, 1): ISO 6358-3"), "{e}");
}

#[test]
fn the_docs_of_named_keys_list_every_name_of_their_list() {
    use crate::params::names::{
        CutoffSource, FlowModelKind, HeatTransferKind, IntegratorKind, Interpolation, LawKind,
        Named, RoadClass, RoadSide, SweepKind, TerrainKind, TireContact, TrackLayout,
    };
    fn all<T: Named>(key: &str) {
        let k = spec(key).unwrap();
        let choices = k.choices().expect("a name key lists its choices");
        let names: Vec<&str> = T::ALL.iter().map(|v| v.name()).collect();
        assert_eq!(
            choices.iter().map(|c| c.0).collect::<Vec<_>>(),
            names,
            "{key}"
        );
        let doc = k.documentation();
        for v in T::ALL {
            let line = format!("\n  \"{}\": {}", v.name(), v.description());
            assert!(doc.contains(&line), "{key}'s doc lacks {line}: {doc}");
        }
    }
    all::<LawKind>("control.law");
    all::<CutoffSource>("control.cutoff_source");
    all::<TerrainKind>("terrain.kind");
    all::<Interpolation>("terrain.interpolation");
    all::<SweepKind>("terrain.sweep");
    all::<IntegratorKind>("solver.integrator");
    all::<FlowModelKind>("solver.flow_model");
    all::<HeatTransferKind>("gas.heat_transfer");
    all::<TireContact>("vehicle.tire_contact");
    all::<RoadClass>("terrain.road_class");
    all::<TrackLayout>("terrain.tracks");
    all::<RoadSide>("terrain.side");
    // Only the name keys list choices.
    assert_eq!(KEYS.iter().filter(|k| k.choices().is_some()).count(), 12);
}
