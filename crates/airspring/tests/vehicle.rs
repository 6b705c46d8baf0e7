//! The vehicle model against physics (issue 21): a car at rest stays at rest; a
//! decoupled car is four (or two) quarter cars; its air is conserved; a one-sided
//! road excites roll; what a vehicle cannot run is refused by name.

use airspring::control::{AnyLaw, ControlLaw, Passive};
use airspring::excitation::{
    FlatTerrain, IdenticalTracks, RoadInput, SineTerrain, Terrain, Track, TwoTrackTerrain,
};
use airspring::model::vehicle::{
    check_layout, CornerReading, VehicleCar, MAX_CORNERS, VEHICLE_CAPACITY,
};
use airspring::params::{
    AntiRollBarParams, BodyParams, CornerPosition, LawKind, VehicleKind, VehicleLayout,
};
use airspring::physics::AnyFlow;
use airspring::run::vehicle::{simulate_vehicle_with, VehicleReport, VehicleRow};
use airspring::run::{network_system, AdaptiveRun, AdaptiveSettings, RunReport, Sample};
use airspring::Parameters;

/// The thesis corner as a vehicle runs it: on the air network (no dead band),
/// adaptive.
fn corner() -> Parameters {
    let mut p = Parameters::thesis();
    p.orifice.dead_band = 0.0;
    p.solver.integrator = airspring::params::IntegratorKind::Adaptive;
    p
}

/// A body with its CG off the middle (a ≠ b) and the uncoupling inertias.
fn decoupled_body() -> BodyParams {
    let (m, a, b, t) = (1600.0, 1.1, 1.4, 1.5);
    BodyParams {
        mass_kg: m,
        pitch_inertia_kg_m2: m * a * b,
        roll_inertia_kg_m2: m * (t / 2.0) * (t / 2.0),
        cg_to_front_axle_m: a,
        cg_to_rear_axle_m: b,
        track_front_m: t,
        track_rear_m: t,
        cg_height_m: 0.5,
    }
}

/// A coupled body: a ≠ b, inertias of no point-mass layout, different tracks.
fn coupled_body() -> BodyParams {
    BodyParams {
        mass_kg: 1450.0,
        pitch_inertia_kg_m2: 2100.0,
        roll_inertia_kg_m2: 520.0,
        cg_to_front_axle_m: 1.05,
        cg_to_rear_axle_m: 1.55,
        track_front_m: 1.52,
        track_rear_m: 1.48,
        cg_height_m: 0.55,
    }
}

fn thesis_sine(p: &Parameters) -> SineTerrain {
    SineTerrain {
        amplitude_m: p.terrain.amplitude_m,
        omega_rad_s: p.terrain.omega_rad_s,
    }
}

/// The quarter car of `p` on the air network under `law`, run to the end (no
/// steady-state stop, so it measures over the settle time to the end as the vehicle does).
fn quarter_car(p: &Parameters, law: AnyLaw) -> (RunReport, Vec<Sample>) {
    let system = network_system(p, law, thesis_sine(p), AnyFlow::new(p)).unwrap();
    let mut settings = AdaptiveSettings::of(p);
    settings.steady_state_tolerance = 0.0;
    let mut samples = Vec::new();
    let report = AdaptiveRun::start(p, system, settings)
        .unwrap()
        .run(&mut samples)
        .unwrap();
    (report, samples)
}

/// The quarter car of `p` on the two volumes (no dead band: the network's physics)
/// with its elements: the accelerometer law's filter, which the network car has not.
fn quarter_car_with_filter(p: &Parameters) -> (RunReport, Vec<Sample>) {
    let system = airspring::run::hybrid_system(p).unwrap();
    let mut settings = AdaptiveSettings::of(p);
    settings.steady_state_tolerance = 0.0;
    let mut samples = Vec::new();
    let report = AdaptiveRun::start(p, system, settings)
        .unwrap()
        .run(&mut samples)
        .unwrap();
    (report, samples)
}

fn law(kind: LawKind, p: &Parameters) -> AnyLaw {
    match kind {
        // "Closed": the orifice shut for the whole run.
        LawKind::Passive => AnyLaw::Passive(Passive { diameter_m: 0.0 }),
        k => {
            let mut q = *p;
            q.control.law = k;
            AnyLaw::of(&q, Some(p.terrain.omega_rad_s))
        }
    }
}

fn vehicle_on<T: TwoTrackTerrain>(
    layout: &VehicleLayout,
    terrain: T,
    kind: LawKind,
) -> (VehicleReport, Vec<VehicleRow>) {
    let mut rows = Vec::new();
    let report =
        simulate_vehicle_with(layout, terrain, |p| law(kind, p), AnyFlow::new, &mut rows).unwrap();
    (report, rows)
}

/// Every rate of the car's state at rest is 0 to 1e-9 of its scale: accelerations
/// against g, the air's flows against the static air per second.
fn assert_at_rest<C: ControlLaw, T: TwoTrackTerrain>(car: &VehicleCar<C, T, AnyFlow>) {
    let y = car.initial_state();
    let mut out = [0.0; VEHICLE_CAPACITY];
    let mut readings = [CornerReading::default(); MAX_CORNERS];
    car.evaluate(0.0, &y, &mut out, &mut readings).unwrap();
    for i in 0..car.dimension() {
        let scale = match y[i].abs() {
            // A displacement's or velocity's rate: against g (a velocity's is 0 exactly).
            v if v < 1e-6 => car.gravity_m_s2,
            v => v,
        };
        assert!(
            out[i].abs() <= 1e-9 * scale,
            "{:?} slot {i} ({}): rate {} against scale {scale}",
            car.kind,
            car.slot_name(i),
            out[i]
        );
    }
    // Each tire carries its corner's share of the body and its own weight.
    let body = &car.body;
    let total: f64 = readings[..car.corners.len()]
        .iter()
        .zip(&car.corners)
        .map(|(r, c)| r.tire_force_n - c.wheel.mass_kg * car.gravity_m_s2)
        .sum();
    assert!((total - body.mass_kg * car.gravity_m_s2).abs() < 1e-9 * total);
}

#[test]
fn a_car_at_rest_on_a_flat_road_stays_at_rest() {
    for kind in [
        VehicleKind::HalfPitch,
        VehicleKind::HalfRoll,
        VehicleKind::Full,
    ] {
        let mut layout = VehicleLayout::uniform(kind, coupled_body(), &corner());
        if kind != VehicleKind::HalfPitch {
            layout.anti_roll_bar = AntiRollBarParams {
                front_n_m_rad: 25_000.0,
                rear_n_m_rad: if kind == VehicleKind::Full {
                    12_000.0
                } else {
                    0.0
                },
            };
        }
        // Corners unlike each other: a pipe on one, a bigger accumulator on another.
        layout.corners[0].1.solver.flow_model = airspring::params::FlowModelKind::Pipe;
        layout.corners[1].1.air_spring.accumulator_volume_m3 *= 1.5;
        let car = VehicleCar::new(
            &layout,
            IdenticalTracks(FlatTerrain),
            |p| AnyLaw::of(p, None),
            AnyFlow::new,
        )
        .unwrap();
        assert_at_rest(&car);
        // Front corners carry M g b/L between them, rear M g a/L.
        let b = &layout.body;
        let g = car.gravity_m_s2;
        if kind == VehicleKind::Full {
            let front = car.corner(CornerPosition::FrontLeft).unwrap().static_load_n;
            let rear = car.corner(CornerPosition::RearRight).unwrap().static_load_n;
            let l = b.wheelbase_m();
            assert!((2.0 * front - b.mass_kg * g * b.cg_to_rear_axle_m / l).abs() < 1e-9);
            assert!((2.0 * rear - b.mass_kg * g * b.cg_to_front_axle_m / l).abs() < 1e-9);
        }
        // And it stays there: a second on the flat road moves nothing.
        let mut p = layout.corners[0].1;
        p.run.duration_s = 1.0;
        for c in &mut layout.corners {
            c.1.run = p.run;
        }
        let (report, rows) = vehicle_on(&layout, IdenticalTracks(FlatTerrain), LawKind::Approach);
        let moved = rows
            .iter()
            .flat_map(|r| r.corners().iter().map(|c| c.travel_m.abs()))
            .fold(0.0, f64::max);
        // A car at rest to 1e-9 of g drifts by less than g·1e-9·t²/2 in a second.
        assert!(moved < 1e-8, "{kind:?}: travel {moved} m at rest");
        for c in &report.corners {
            assert!(c.air_mass_drift_rel.abs() < 1e-12, "{kind:?}: {c:?}");
        }
    }
}

/// Each corner of a decoupled car on identical tracks of a sine road against the
/// quarter car with its share of the body.
fn assert_decoupled(kind: VehicleKind, law_kind: LawKind) {
    let body = decoupled_body();
    let p = corner();
    let layout = VehicleLayout::uniform(kind, body, &p);
    let (vehicle, rows) = vehicle_on(&layout, IdenticalTracks(thesis_sine(&p)), law_kind);
    let l = body.wheelbase_m();
    for (k, (position, _)) in layout.corners.iter().enumerate() {
        let share = match (kind, position.axle()) {
            (VehicleKind::HalfRoll, _) => 0.5,
            (_, airspring::params::Axle::Front) => body.cg_to_rear_axle_m / l,
            (_, airspring::params::Axle::Rear) => body.cg_to_front_axle_m / l,
        };
        let per_side = if kind == VehicleKind::Full { 0.5 } else { 1.0 };
        let mut q = p;
        q.vehicle.sprung_mass_kg = body.mass_kg * share * per_side;
        if kind == VehicleKind::HalfRoll {
            q.vehicle.sprung_mass_kg = body.mass_kg * 0.5;
        }
        let (quarter, samples) = if law_kind == LawKind::ApproachAccel {
            let mut q = q;
            q.control.law = law_kind;
            quarter_car_with_filter(&q)
        } else {
            quarter_car(&q, law(law_kind, &q))
        };
        let (qm, vm) = (
            quarter.measurement.unwrap(),
            vehicle.corners[k].measurement.unwrap(),
        );
        let rel = (vm.transmissibility - qm.transmissibility).abs() / qm.transmissibility;
        assert!(
            rel < 1e-4,
            "{kind:?} {law_kind:?} {position:?}: T {} against the quarter car's {} ({rel:.2e})",
            vm.transmissibility,
            qm.transmissibility
        );
        // Time histories: the body point and the wheel against the quarter car's
        // masses at every output row.
        let amplitude = qm.sprung_amplitude_m.max(qm.tire_amplitude_m);
        let mut worst = 0.0f64;
        for (row, s) in rows.iter().zip(&samples) {
            assert!((row.t_s - s.t_s).abs() < 1e-9);
            let c = &row.corners[k];
            worst = worst
                .max((c.body_displacement_m - s.state.sprung_displacement_m()).abs())
                .max((c.wheel_displacement_m - s.state.tire_displacement_m()).abs());
        }
        assert!(
            worst < 1e-4 * amplitude,
            "{kind:?} {law_kind:?} {position:?}: histories differ by {worst:.3e} m (amplitude {amplitude:.3e} m)"
        );
        assert_eq!(rows.len(), samples.len());
        assert!(vehicle.corners[k].air_mass_drift_rel.abs() < 1e-9);
        // Switches happen at the same instants: as many as the quarter car's.
        if law_kind != LawKind::Passive {
            let q_switches = quarter.events.unwrap().control;
            let v_switches = vehicle.corners[k].law_switches;
            assert!(
                (q_switches as i64 - v_switches as i64).abs() <= 2,
                "{kind:?} {law_kind:?} {position:?}: {v_switches} switches against {q_switches}"
            );
        }
    }
    // No pitch or roll: the corners move as the body heaves (identical tracks, a
    // bench sine, no delay), so the body's angles stay 0 to the round-off.
    let (p0, p1) = vehicle.body.pitch_range_rad;
    let (r0, r1) = vehicle.body.roll_range_rad;
    assert!(
        p1 - p0 < 1e-3 * vehicle.corners[0].measurement.unwrap().sprung_amplitude_m
            || kind != VehicleKind::HalfRoll
    );
    assert_eq!(
        (r0, r1),
        (0.0, 0.0),
        "{kind:?}: a symmetric car on identical tracks rolls"
    );
}

#[test]
fn a_decoupled_full_car_is_four_quarter_cars() {
    for law_kind in [LawKind::Passive, LawKind::Approach, LawKind::Skyhook] {
        assert_decoupled(VehicleKind::Full, law_kind);
    }
    // Each corner's accelerometer filter reads its own body point.
    assert_decoupled(VehicleKind::Full, LawKind::ApproachAccel);
}

#[test]
fn decoupled_half_cars_are_two_quarter_cars() {
    for kind in [VehicleKind::HalfPitch, VehicleKind::HalfRoll] {
        for law_kind in [LawKind::Passive, LawKind::Approach, LawKind::Skyhook] {
            assert_decoupled(kind, law_kind);
        }
    }
}

/// A sine on the left track only.
struct LeftSine(SineTerrain);

impl TwoTrackTerrain for LeftSine {
    fn track(&self, track: Track, t_s: f64) -> RoadInput {
        match track {
            Track::Left => self.0.road(t_s),
            Track::Right => RoadInput::default(),
        }
    }

    fn driving_frequency_rad_s(&self) -> Option<f64> {
        self.0.driving_frequency_rad_s()
    }
}

#[test]
fn a_one_sided_road_rolls_the_body_and_the_air_stays_put() {
    let p = corner();
    let mut layout = VehicleLayout::uniform(VehicleKind::Full, coupled_body(), &p);
    layout.anti_roll_bar.front_n_m_rad = 20_000.0;
    let (report, rows) = vehicle_on(&layout, LeftSine(thesis_sine(&p)), LawKind::Approach);
    let (r0, r1) = report.body.roll_range_rad;
    // The left side rises and falls with its track: a roll of order amplitude/track.
    let expected = p.terrain.amplitude_m / coupled_body().track_front_m;
    assert!(r1 - r0 > 0.2 * expected, "roll range {} rad", r1 - r0);
    assert!(report.body.roll_acceleration_rms_rad_s2 > 0.0);
    let left = report.corner(CornerPosition::FrontLeft).unwrap();
    let right = report.corner(CornerPosition::FrontRight).unwrap();
    assert!(left.travel_max_m - left.travel_min_m > right.travel_max_m - right.travel_min_m);
    for c in &report.corners {
        assert!(c.air_mass_drift_rel.abs() < 1e-9, "{c:?}");
    }
    assert!(rows.iter().all(|r| r.roll_rad.is_finite()));
    // The right-hand side's roll acceleration is the rows' (the recorder's).
    assert!(rows.iter().any(|r| r.roll_acceleration_rad_s2 != 0.0));
}

#[test]
fn what_a_vehicle_cannot_run_is_refused_by_key_and_corner() {
    // The thesis's default keeps its dead band, which the air network has not.
    let layout = VehicleLayout::uniform(VehicleKind::Full, coupled_body(), &Parameters::thesis());
    let e = check_layout(&layout).unwrap_err();
    let text = e.to_string();
    assert!(text.contains("orifice.dead_band = 0.015"), "{text}");
    assert!(
        text.contains("corners front_left, front_right, rear_left, rear_right"),
        "{text}"
    );
    assert!(text.contains("solver.integrator = \"thesis\""), "{text}");
    assert_eq!(e.problems.len(), 2, "{text}");
    // One corner's own key, named with that corner only.
    let mut layout = VehicleLayout::uniform(VehicleKind::Full, coupled_body(), &corner());
    layout.corners[2].1.levelling.enabled = true;
    layout.corners[2].1.levelling.dead_band_m = 0.01;
    let text = check_layout(&layout).unwrap_err().to_string();
    assert!(text.contains("levelling.enabled = true"), "{text}");
    assert!(text.contains("(corner rear_left)"), "{text}");
    // The body it cannot move, and a bar a half-pitch car has no pair for.
    let mut layout = VehicleLayout::uniform(VehicleKind::HalfPitch, coupled_body(), &corner());
    layout.body.pitch_inertia_kg_m2 = 0.0;
    layout.anti_roll_bar.front_n_m_rad = 1000.0;
    let text = check_layout(&layout).unwrap_err().to_string();
    assert!(text.contains("body.pitch_inertia_kg_m2 = 0"), "{text}");
    assert!(
        text.contains("anti_roll_bar.front_n_m_rad = 1000"),
        "{text}"
    );
    // Corners that are not the kind's.
    let mut layout = VehicleLayout::uniform(VehicleKind::Full, coupled_body(), &corner());
    layout.corners.pop();
    let text = check_layout(&layout).unwrap_err().to_string();
    assert!(text.contains("vehicle.kind = \"full\""), "{text}");
}

#[test]
fn the_state_matrix_holds_each_closed_spring_s_stiffness() {
    // Closed orifices: each spring's stiffness n·p·slope·A/V at its static pressure;
    // the body's heave and pitch rows are their sums over the corners.
    let body = coupled_body();
    let layout = VehicleLayout::uniform(VehicleKind::Full, body, &corner());
    let mut car = VehicleCar::new(
        &layout,
        IdenticalTracks(FlatTerrain),
        |p| AnyLaw::of(p, None),
        AnyFlow::new,
    )
    .unwrap();
    let y0 = car.initial_state();
    car.set_orifices(false, &y0);
    let (j, coordinates) = car.state_matrix(&y0).unwrap();
    let n = coordinates.len();
    assert_eq!(n, 7);
    let index =
        |c: airspring::params::Coordinate| coordinates.iter().find(|(k, _)| *k == c).unwrap().1;
    let (heave, pitch) = (
        index(airspring::params::Coordinate::Heave),
        index(airspring::params::Coordinate::Pitch),
    );
    let k = |c: &airspring::model::vehicle::VehicleCorner<AnyLaw, AnyFlow>| {
        let air = &c.corner.air;
        let v = air.spring.volume_m3(air.spring.design_height_m);
        air.spring.linear_stiffness_n_m(air.static_pressure_pa, v)
    };
    let k_heave: f64 = car.corners.iter().map(k).sum();
    let k_pitch: f64 = car.corners.iter().map(|c| k(c) * c.x_m * c.x_m).sum();
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let heave_row = j[(n + heave, heave)];
    assert!(
        rel(heave_row, -k_heave / body.mass_kg) < 1e-6,
        "{heave_row}"
    );
    let pitch_row = j[(n + pitch, pitch)];
    assert!(
        rel(pitch_row, -k_pitch / body.pitch_inertia_kg_m2) < 1e-6,
        "{pitch_row}"
    );
    // A displacement's rate is its velocity.
    assert!(rel(j[(heave, n + heave)], 1.0) < 1e-9);
}
