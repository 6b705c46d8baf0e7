use super::*;
use crate::io::config::{parse, to_commented_toml};

fn full(extra: &str) -> Parameters {
    parse(&format!("[vehicle]\nkind = \"full\"\n{extra}")).unwrap()
}

fn accumulator_m3(layout: &VehicleLayout, c: CornerPosition) -> f64 {
    layout
        .corners
        .iter()
        .find(|(p, _)| *p == c)
        .unwrap()
        .1
        .air_spring
        .accumulator_volume_m3
}

#[test]
fn a_corner_beats_its_axle_which_beats_the_top_level() {
    let p = full(
        "[air_spring]\naccumulator_volume_m3 = 0.001\n\
         [corner.rear.air_spring]\naccumulator_volume_m3 = 0.002\n\
         [corner.rear_left.air_spring]\naccumulator_volume_m3 = 0.003\n\
         [corner.rear_left.control]\nlaw = \"approach\"\n",
    );
    let v = p.vehicle_layout().unwrap();
    use CornerPosition::*;
    assert_eq!(
        v.corners.iter().map(|(c, _)| *c).collect::<Vec<_>>(),
        [FrontLeft, FrontRight, RearLeft, RearRight]
    );
    assert_eq!(accumulator_m3(&v, FrontLeft), 0.001);
    assert_eq!(accumulator_m3(&v, FrontRight), 0.001);
    assert_eq!(accumulator_m3(&v, RearLeft), 0.003);
    assert_eq!(accumulator_m3(&v, RearRight), 0.002);
    assert_eq!(v.corners[2].1.control.law, crate::params::LawKind::Approach);
    assert_eq!(v.corners[3].1.control.law, crate::params::LawKind::Passive);
    // A corner's set is the vehicle's in everything else, with no overrides left.
    for (_, c) in &v.corners {
        assert!(c.corner.is_empty());
        assert_eq!((c.run, c.solver, c.body), (p.run, p.solver, p.body));
        assert_eq!(c.vehicle.kind, VehicleKind::Full);
    }
}

#[test]
fn the_quarter_car_is_its_top_level_and_half_cars_name_their_corners() {
    let p = Parameters::thesis();
    assert!(!p.is_vehicle());
    let v = p.vehicle_layout().unwrap();
    assert_eq!(v.corners, vec![(CornerPosition::Single, p)]);
    let p =
        parse("[vehicle]\nkind = \"half-pitch\"\n[corner.front.orifice]\nopen_diameter_m = 0.01\n")
            .unwrap();
    let v = p.vehicle_layout().unwrap();
    assert_eq!(v.corners[0].0, CornerPosition::Front);
    assert_eq!(v.corners[0].1.orifice.open_diameter_m, 0.01);
    assert_eq!(v.corners[1].1.orifice, p.orifice);
    let p = parse("[vehicle]\nkind = \"half-roll\"\n[corner.right.vehicle]\ntire_mass_kg = 40.0\n")
        .unwrap();
    let v = p.vehicle_layout().unwrap();
    assert_eq!(
        (
            v.corners[0].1.vehicle.tire_mass_kg,
            v.corners[1].1.vehicle.tire_mass_kg
        ),
        (p.vehicle.tire_mass_kg, 40.0)
    );
}

#[test]
fn the_vehicles_tables_and_keys_are_refused_under_a_corner_naming_the_key() {
    for (text, named) in [
        ("[corner.rear.run]\nduration_s = 1.0\n", "corner.rear.run"),
        ("[corner.rear.solver]\nrtol = 1e-6\n", "corner.rear.solver"),
        (
            "[corner.rear.terrain]\nkind = \"flat\"\n",
            "corner.rear.terrain",
        ),
        ("[corner.rear.body]\nmass_kg = 1.0\n", "corner.rear.body"),
        (
            "[corner.front.vehicle]\nsprung_mass_kg = 100.0\n",
            "corner.front.vehicle.sprung_mass_kg",
        ),
        (
            "[corner.front.vehicle]\nkind = \"full\"\n",
            "corner.front.vehicle.kind",
        ),
        (
            "[corner.middle.air_spring]\naccumulator_volume_m3 = 0.1\n",
            "corner.middle",
        ),
        (
            "[corner.rear.air_spring]\naccumulator = 0.1\n",
            "corner.rear.air_spring.accumulator",
        ),
        ("[corner.rear.tyres]\nx = 0.1\n", "corner.rear.tyres"),
        (
            "[corner.rear.air_spring]\naccumulator_volume_m3 = \"big\"\n",
            "corner.rear.air_spring.accumulator_volume_m3 = \"big\": expected a number",
        ),
        (
            "[corner.rear.control]\nlaw = \"law2\"\n",
            "corner.rear.control.law = \"law2\"",
        ),
    ] {
        let e = parse(&format!("[vehicle]\nkind = \"full\"\n{text}")).unwrap_err();
        assert!(e.message.contains(named), "{text}: {e}");
    }
}

#[test]
fn an_override_for_a_corner_the_kind_lacks_is_refused() {
    for (kind, scope) in [
        ("half-pitch", "front_left"),
        ("half-pitch", "left"),
        ("half-roll", "front"),
        ("full", "left"),
        ("quarter", "rear"),
    ] {
        let p = parse(&format!(
            "[vehicle]\nkind = \"{kind}\"\n[corner.{scope}.air_spring]\naccumulator_volume_m3 = 0.002\n"
        ))
        .unwrap();
        let e = p.vehicle_layout().unwrap_err();
        assert_eq!(e.problems.len(), 1, "{e}");
        assert_eq!(e.problems[0].key, format!("corner.{scope}"), "{e}");
        assert!(
            e.to_string().contains(if kind == "quarter" {
                "a quarter car has one corner"
            } else {
                "has no"
            }),
            "{e}"
        );
        assert_eq!(p.validate().unwrap_err().to_string(), e.to_string());
    }
}

#[test]
fn a_bad_override_is_named_by_the_corners_key_once() {
    let p = full("[corner.rear.air_spring]\naccumulator_volume_m3 = -0.003\n");
    let e = p.vehicle_layout().unwrap_err();
    assert_eq!(e.problems.len(), 1, "{e}");
    assert_eq!(
        e.problems[0].key,
        "corner.rear.air_spring.accumulator_volume_m3"
    );
    assert_eq!(e.problems[0].value, -0.003);
    // An override that makes a top-level key wrong at that corner names the scope.
    let p = full("[corner.front_right.air_spring]\nstroke_max_m = 0.2\n");
    let e = p.validate().unwrap_err();
    assert!(
        e.problems
            .iter()
            .all(|q| q.key.starts_with("corner.front_right.air_spring.")),
        "{e}"
    );
    // A top-level problem is named once, by its own key.
    let p = full("[air_spring]\naccumulator_volume_m3 = -1.0\n[corner.rear.orifice]\nopen_diameter_m = 0.01\n");
    let e = p.validate().unwrap_err();
    assert_eq!(e.problems.len(), 1, "{e}");
    assert_eq!(e.problems[0].key, "air_spring.accumulator_volume_m3");
}

#[test]
fn the_body_must_have_mass_inertias_and_lengths() {
    for key in [
        "body.mass_kg",
        "body.pitch_inertia_kg_m2",
        "body.roll_inertia_kg_m2",
        "body.cg_to_front_axle_m",
        "body.cg_to_rear_axle_m",
        "body.track_front_m",
        "body.track_rear_m",
    ] {
        for bad in [0.0, -1.0, f64::NAN] {
            let mut p = full("");
            p.set_key(key, KeyValue::Number(bad)).unwrap();
            let e = p.vehicle_layout().unwrap_err();
            assert_eq!(e.problems[0].key, key, "{e}");
        }
    }
    let mut p = full("");
    p.set_key("anti_roll_bar.front_n_m_rad", KeyValue::Number(-5.0))
        .unwrap();
    assert_eq!(
        p.validate().unwrap_err().problems[0].key,
        "anti_roll_bar.front_n_m_rad"
    );
}

#[test]
fn corner_keys_are_set_read_and_unset_by_their_dotted_names() {
    let mut p = full("");
    let key = "corner.rear.air_spring.accumulator_volume_m3";
    assert_eq!(p.get_key(key), Ok(KeyValue::Unset));
    p.set_key(key, KeyValue::Number(0.004)).unwrap();
    assert_eq!(p.get_key(key), Ok(KeyValue::Number(0.004)));
    assert_eq!(
        accumulator_m3(&p.vehicle_layout().unwrap(), CornerPosition::RearLeft),
        0.004
    );
    p.set_key(
        "corner.front_left.control.law",
        KeyValue::Text("skyhook".into()),
    )
    .unwrap();
    assert_eq!(
        p.corner_parameters(CornerPosition::FrontLeft).control.law,
        crate::params::LawKind::Skyhook
    );
    for (bad, value, says) in [
        (
            "corner.rear.run.duration_s",
            KeyValue::Number(1.0),
            "the vehicle's",
        ),
        (
            "corner.rear.vehicle.gravity_m_s2",
            KeyValue::Number(1.0),
            "the vehicle's",
        ),
        (
            "corner.back.air_spring.accumulator_volume_m3",
            KeyValue::Number(1.0),
            "the scopes are",
        ),
        (
            "corner.rear.air_spring.volume",
            KeyValue::Number(1.0),
            "accumulator_volume_m3",
        ),
        (key, KeyValue::Text("big".into()), "expected a number"),
    ] {
        let before = p;
        let e = p.set_key(bad, value).unwrap_err();
        assert!(e.to_string().contains(bad), "{e}");
        assert!(e.to_string().contains(says), "{e}");
        assert_eq!(p, before);
    }
    p.set_key(key, KeyValue::Unset).unwrap();
    p.set_key("corner.front_left.control.law", KeyValue::Unset)
        .unwrap();
    assert!(p.corner.is_empty(), "{:?}", p.corner);
    assert_eq!(p, full(""));
}

#[test]
fn overrides_survive_the_commented_config_and_a_spring_table_is_replaced_whole() {
    let p = full(
        "[spring_table]\nheight_m = [0.19, 0.27, 0.33]\nvolume_m3 = [0.0006, 0.0011, 0.0014]\neffective_area_m2 = [0.0029, 0.0028, 0.0026]\n\
         [corner.front.spring_table]\nheight_m = [0.2, 0.3]\nvolume_m3 = [0.001, 0.0015]\neffective_area_m2 = [0.003, 0.003]\n\
         [corner.rear_right.stops]\nbump_linear_n_m = 1e5\n",
    );
    assert_eq!(parse(&to_commented_toml(&p)).unwrap(), p);
    let front = p.corner_parameters(CornerPosition::FrontRight);
    assert_eq!(front.spring_table.heights(), &[0.2, 0.3]);
    assert_eq!(
        p.corner_parameters(CornerPosition::RearLeft).spring_table,
        p.spring_table
    );
    assert_eq!(
        p.corner_parameters(CornerPosition::RearRight)
            .stops
            .bump_linear_n_m,
        1e5
    );
    let e = parse(
        "[corner.front.spring_table]\nheight_m = [0.2, 0.3]\nvolume_m3 = [0.001]\neffective_area_m2 = [0.003, 0.003]\n",
    )
    .unwrap_err();
    assert!(e.message.contains("corner.front.spring_table"), "{e}");
}

#[test]
fn the_quarter_cars_parameters_are_unchanged_by_the_vehicles_keys() {
    // The thesis set has no overrides and writes none.
    let p = Parameters::thesis();
    assert_eq!(p.vehicle.kind, VehicleKind::Quarter);
    assert!(!toml::Table::try_from(p).unwrap().contains_key("corner"));
    assert_eq!(p.corner_parameters(CornerPosition::Single), p);
}

#[test]
fn the_kind_key_documents_every_kind() {
    let doc = crate::params::registry::spec("vehicle.kind").unwrap().doc;
    for k in VehicleKind::ALL {
        assert!(doc.contains(&format!("\"{}\"", k.name())), "{doc}");
        let p = parse(&format!("[vehicle]\nkind = \"{}\"\n", k.name())).unwrap();
        assert_eq!(p.vehicle.kind, k);
    }
}
