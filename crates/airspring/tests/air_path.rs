//! The physical air path (issue 10) against its derivations (MODEL.md "Dynamic
//! stiffness", "Pipe", "ISO 6358", "Gas and heat"): the linear two-volume model,
//! the closed spring's linearisation, choking, energy per cycle, conservation,
//! cooling to the wall.

use airspring::analysis::stiffness::{linear_two_volume, stiffness_at, StiffnessSettings};
use airspring::params::{FlowModelKind, HeatTransferKind, IntegratorKind, LawKind, Parameters};
use airspring::physics::flow::iso6358::{ISO_REFERENCE_DENSITY_KG_M3, ISO_REFERENCE_TEMPERATURE_K};
use airspring::physics::{AirSpring, CompressibleFlow, FlowModel, Iso6358Flow, OrificeState};
use airspring::run::{simulate, NoRecording};
use airspring::units::M_PER_IN;

/// A thin pipe whose laminar corner (≈1 Hz) and inertial range lie inside 0.01–100 Hz.
fn laminar_pipe() -> Parameters {
    let mut p = Parameters::thesis();
    p.solver.flow_model = FlowModelKind::Pipe;
    p.solver.integrator = IntegratorKind::Adaptive;
    p.orifice.dead_band = 0.0;
    p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    p.pipe.length_m = 1.0;
    p.pipe.inner_diameter_m = 0.002;
    p
}

#[test]
fn small_amplitude_laminar_pipe_is_the_linear_two_volume_model() {
    // MODEL.md "Dynamic stiffness": |K| within 2% and the loss angle within 0.5° of
    // the linear model over four decades, with K(0) the combined volume's stiffness
    // and K(∞) the spring's alone.
    let p = laminar_pipe();
    let s = StiffnessSettings::new(1e-4);
    let h = p.air_spring.design_height_m;
    let (mut worst_k, mut worst_phi) = (0.0f64, 0.0f64);
    for f in [0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0] {
        let sim = stiffness_at(&p, &s, f).unwrap();
        assert!(sim.steady, "{f} Hz not steady after {} cycles", sim.cycles);
        let lin = linear_two_volume(&p, h, f);
        let (k, phi) = (lin.norm(), lin.arg().to_degrees());
        let ek = sim.stiffness_n_m / k - 1.0;
        let ephi = sim.loss_angle_deg - phi;
        eprintln!(
            "{f:7} Hz: |K| {:.2} vs {k:.2} N/m ({ek:+.2e}), phi {:.3} vs {phi:.3} deg, {} cycles",
            sim.stiffness_n_m, sim.loss_angle_deg, sim.cycles
        );
        worst_k = worst_k.max(ek.abs());
        worst_phi = worst_phi.max(ephi.abs());
    }
    assert!(worst_k < 0.02 && worst_phi < 0.5, "{worst_k} {worst_phi}");
    // The limits, from the closed-form compliances.
    let spring = AirSpring::new(&p);
    let st = spring.static_state(p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2);
    let v = spring.volume_m3(h);
    let k_combined = spring.linear_stiffness_n_m(st.pressure_pa, v + spring.accumulator_volume_m3);
    let k_spring = spring.linear_stiffness_n_m(st.pressure_pa, v);
    assert!((linear_two_volume(&p, h, 1e-5).norm() / k_combined - 1.0).abs() < 1e-6);
    assert!((linear_two_volume(&p, h, 1e5).norm() / k_spring - 1.0).abs() < 1e-6);
    let low = stiffness_at(&p, &s, 0.001).unwrap();
    assert!(
        (low.stiffness_n_m / k_combined - 1.0).abs() < 0.01,
        "{low:?} vs {k_combined}"
    );
}

#[test]
fn closed_orifice_is_the_thesis_linearisation_and_isothermal_one_over_gamma() {
    // K = γ p̄ A_p A_v / V̄ (MODEL.md "Air spring", Eq. 17 generalised), loss angle 0;
    // with n = 1 the same over γ.
    let mut p = Parameters::thesis();
    let s = StiffnessSettings::new(1e-4);
    let spring = AirSpring::new(&p);
    let st = spring.static_state(p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2);
    let k = spring.linear_stiffness_n_m(st.pressure_pa, spring.volume_m3(spring.design_height_m));
    let sim = stiffness_at(&p, &s, 2.0).unwrap();
    eprintln!(
        "closed: {} vs {k} N/m, phi {}",
        sim.stiffness_n_m, sim.loss_angle_deg
    );
    assert!((sim.stiffness_n_m / k - 1.0).abs() < 1e-4);
    assert!(sim.loss_angle_deg.abs() < 1e-6);
    p.gas.polytropic_exponent = Some(1.0);
    let iso = stiffness_at(&p, &s, 2.0).unwrap();
    assert!(
        (iso.stiffness_n_m / (k / 1.4) - 1.0).abs() < 1e-4,
        "{iso:?}"
    );
}

fn nozzle(gamma: f64, cd_area: f64, p1: f64, t1: f64, p2: f64) -> f64 {
    // STANDARDS.md "Ideal-gas nozzle", written out apart from the code.
    let r_gas = 287.05;
    let r = (p2 / p1).max((2.0 / (gamma + 1.0)).powf(gamma / (gamma - 1.0)));
    cd_area
        * p1
        * (2.0 * gamma / ((gamma - 1.0) * r_gas * t1)
            * (r.powf(2.0 / gamma) - r.powf((gamma + 1.0) / gamma)))
        .sqrt()
}

#[test]
fn compressible_is_the_isentropic_nozzle_and_chokes_at_0_528() {
    let p = Parameters::thesis();
    let f = CompressibleFlow::new(&p);
    let (p1, t1, d) = (4.0e5, 300.0, 0.005);
    let rho1 = p1 / (287.05 * t1);
    let cd_area = 0.6 * std::f64::consts::PI * d * d / 4.0;
    let at = |p2: f64| {
        f.mass_flow_kg_s(&OrificeState {
            spring_pressure_pa: p2,
            accumulator_pressure_pa: p1,
            spring_density_kg_m3: 1.0,
            accumulator_density_kg_m3: rho1,
            diameter_m: d,
        })
        .unwrap()
    };
    for r in [0.95, 0.8, 0.6, 0.53, 0.5, 0.3, 0.1] {
        let expected = nozzle(1.4, cd_area, p1, t1, r * p1);
        assert!((at(r * p1) / expected - 1.0).abs() < 1e-12, "r = {r}");
    }
    // Below the critical ratio the flow no longer depends on the downstream pressure,
    // and equals the choked closed form C_d A p1 sqrt(γ/(R T1)) (2/(γ+1))^((γ+1)/(2(γ−1))).
    assert!((f.critical_ratio() - 0.5283).abs() < 1e-4);
    let choked = cd_area * p1 * (1.4 / (287.05 * t1)).sqrt() * (2.0f64 / 2.4).powf(2.4 / 0.8);
    for r in [0.52, 0.4, 0.2, 0.01] {
        assert!((at(r * p1) / choked - 1.0).abs() < 1e-12, "r = {r}");
    }
    assert!(at(0.6 * p1) < choked);
}

#[test]
fn iso6358_chokes_below_b_whatever_b_is() {
    let mut p = Parameters::thesis();
    p.orifice.open_diameter_m = 0.01;
    for b in [0.2, 0.528, 0.7] {
        p.iso6358.critical_pressure_ratio = b;
        let f = Iso6358Flow::new(&p);
        let (p1, t1) = (5.0e5, 320.0);
        let choked = p.iso6358.sonic_conductance_m3_s_pa
            * ISO_REFERENCE_DENSITY_KG_M3
            * p1
            * (ISO_REFERENCE_TEMPERATURE_K / t1).sqrt();
        for r in [0.01, 0.5 * b, 0.999 * b] {
            assert!((f.forward_kg_s(p1, t1, r * p1) / choked - 1.0).abs() < 1e-14);
        }
        assert!(f.forward_kg_s(p1, t1, (b + 0.5 * (1.0 - b)) * p1) < choked);
    }
}

#[test]
fn energy_per_cycle_is_the_work_on_the_gas() {
    // E = π X² |K| sin φ from the harmonic; independently the work −∮ p_s dV less the
    // stored-energy change, times A_p/A_v (the thesis's force area is not its volume
    // slope: MODEL.md "Dynamic stiffness").
    for (name, p) in [
        ("thesis orifice 0.5 in", {
            let mut p = Parameters::thesis();
            p.orifice.open_diameter_m = 0.5 * M_PER_IN;
            p.orifice.dead_band = 0.0;
            p
        }),
        ("pipe", laminar_pipe()),
        ("pipe, heat exchange", {
            let mut p = laminar_pipe();
            p.gas.heat_transfer = HeatTransferKind::TimeConstant;
            p
        }),
    ] {
        let s = StiffnessSettings::new(0.005);
        let pt = stiffness_at(&p, &s, 1.5).unwrap();
        let spring = AirSpring::new(&p);
        let ratio = spring.piston_area_m2 / spring.slope_m2;
        let work = ratio * (pt.gas_work_per_cycle_j - pt.stored_energy_change_j);
        eprintln!(
            "{name}: E = {} J, work = {work} J, {pt:?}",
            pt.energy_per_cycle_j
        );
        assert!(pt.energy_per_cycle_j > 0.0);
        assert!((pt.energy_per_cycle_j / work - 1.0).abs() < 1e-3, "{name}");
    }
}

fn network_case(flow: FlowModelKind, heat: HeatTransferKind, law: LawKind) -> Parameters {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.solver.flow_model = flow;
    p.gas.heat_transfer = heat;
    p.orifice.dead_band = 0.0;
    p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    p.control.law = law;
    p.terrain.omega_rad_s = 6.0;
    p
}

#[test]
fn air_mass_is_conserved_through_every_element() {
    use FlowModelKind::*;
    for (flow, heat) in [
        (Pipe, HeatTransferKind::None),
        (OrificePipe, HeatTransferKind::None),
        (Thesis, HeatTransferKind::Film),
        (Iso6358, HeatTransferKind::TimeConstant),
        (Pipe, HeatTransferKind::TimeConstant),
    ] {
        let mut p = network_case(flow, heat, LawKind::Approach);
        if flow == OrificePipe {
            p.orifice.open_diameter_m = 0.25 * M_PER_IN;
        }
        let r = simulate(&p, &mut NoRecording).unwrap();
        eprintln!(
            "{flow} {heat}: drift {:e}, T = {:?}",
            r.air_mass_drift_rel,
            r.transmissibility()
        );
        assert!(
            r.air_mass_drift_rel.abs() < 1e-13,
            "{flow} {heat}: {}",
            r.air_mass_drift_rel
        );
    }
}

#[test]
fn gas_temperature_returns_to_the_wall_at_rest() {
    let mut p = network_case(
        FlowModelKind::Pipe,
        HeatTransferKind::TimeConstant,
        LawKind::Passive,
    );
    p.terrain.amplitude_m = 0.0;
    p.run.initial_sprung_displacement_m = -0.02;
    p.run.duration_s = 40.0;
    p.solver.steady_state_tolerance = 0.0;
    let r = simulate(&p, &mut NoRecording).unwrap();
    let (ts, ta) = (r.final_state.slot(5), r.final_state.slot(6));
    // Cooling with τ = 3 s for 40 s: the offset decays by e^(−40/3) ≈ 2e-6.
    eprintln!("T_s = {ts} K, T_a = {ta} K");
    for t in [ts, ta] {
        assert!((t - p.gas.wall_temperature_k).abs() < 1e-3, "{t}");
    }
}

/// The adaptive run at its defaults (rtol 1e-5, steady-state stop) against the same
/// model at rtol 1e-10 over the full 12 s (what `airspring converge` prints): T within
/// 0.5%, and events bounded — the events are the motion's (law 2: x_s and v_s each
/// cross zero twice a cycle, 4; a law on the relative motion also sees the tire's
/// ripple), the same at the default tolerance as at 1e-10, not a chatter that grows
/// as the tolerance loosens.
fn converges_with_bounded_events(what: &str, p: &Parameters) {
    p.validate().unwrap();
    let r = simulate(p, &mut NoRecording).unwrap();
    let mut q = *p;
    q.solver.rtol = 1e-10;
    q.solver.atol = 1e-13;
    q.solver.steady_state_tolerance = 0.0;
    let reference = simulate(&q, &mut NoRecording).unwrap();
    let (t, t_ref) = (
        r.transmissibility().unwrap(),
        reference.transmissibility().unwrap(),
    );
    let rate = |r: &airspring::run::RunReport| {
        let cycles = r.end_time_s * p.terrain.omega_rad_s / std::f64::consts::TAU;
        r.events.unwrap().total() as f64 / cycles
    };
    let (per_cycle, per_cycle_ref) = (rate(&r), rate(&reference));
    eprintln!(
        "{what}: T {t:.6} vs {t_ref:.6} ({:+.1e}), {per_cycle:.2} events/cycle ({per_cycle_ref:.2} at rtol 1e-10), {} evals",
        t / t_ref - 1.0,
        r.rhs_evaluations
    );
    assert!((t / t_ref - 1.0).abs() < 0.005, "{what}");
    assert!(
        (per_cycle - per_cycle_ref).abs() <= 0.1 * per_cycle_ref + 0.5 && per_cycle < 40.0,
        "{what}: {per_cycle} events a cycle against {per_cycle_ref}"
    );
}

#[test]
fn every_element_under_every_law_converges_with_bounded_events() {
    use FlowModelKind::*;
    let cases = [
        (Compressible, HeatTransferKind::None),
        (Iso6358, HeatTransferKind::None),
        (Pipe, HeatTransferKind::None),
        (OrificePipe, HeatTransferKind::None),
        (Thesis, HeatTransferKind::TimeConstant),
        (Thesis, HeatTransferKind::Film),
        (Pipe, HeatTransferKind::Film),
    ];
    for (flow, heat) in cases {
        // approach-accel is refused on the air network (its filter lives in the two-volume model).
        for law in LawKind::ALL
            .iter()
            .copied()
            .filter(|&l| l != LawKind::ApproachAccel)
        {
            let mut p = network_case(flow, heat, law);
            if flow == OrificePipe {
                p.orifice.open_diameter_m = 0.25 * M_PER_IN;
            }
            converges_with_bounded_events(&format!("{flow} {heat} {law}"), &p);
        }
    }
}

/// A spring table with V(h) = V(H) + A_v (h − H) and A_eff(h) = A_p + c (h − H)
/// over the thesis's stroke: linear data, which the monotone cubic reproduces exactly.
fn linear_table(p: &Parameters, area_slope_m: f64) -> airspring::params::SpringTable {
    let s = AirSpring::new(p);
    let h0 = s.design_height_m;
    let heights: Vec<f64> = (0..8)
        .map(|i| s.stroke_min_m + (s.stroke_max_m - s.stroke_min_m) * i as f64 / 7.0)
        .collect();
    airspring::params::SpringTable::try_from(airspring::params::spring_table::SpringTableRows {
        volume_m3: heights.iter().map(|h| s.volume_m3(*h)).collect(),
        effective_area_m2: heights
            .iter()
            .map(|h| s.piston_area_m2 + area_slope_m * (h - h0))
            .collect(),
        height_m: heights,
    })
    .unwrap()
}

#[test]
fn a_table_of_the_linear_law_is_the_linear_law_and_da_dh_adds_its_term() {
    // Closed, small amplitude: with F = P A(h), P = p − p0 and p V^n fixed,
    // K = −dF/dh = n p̄ A(H) V'(H)/V(H) − P̄ A'(H)  (MODEL.md "Spring characteristics").
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.orifice.dead_band = 0.0;
    let s = StiffnessSettings::new(1e-4);
    let linear = stiffness_at(&p, &s, 2.0).unwrap().stiffness_n_m;
    p.spring_table = linear_table(&p, 0.0);
    p.validate().unwrap();
    let table = stiffness_at(&p, &s, 2.0).unwrap().stiffness_n_m;
    assert!((table / linear - 1.0).abs() < 1e-9, "{table} vs {linear}");
    let c = 0.01;
    p.spring_table = linear_table(&p, c);
    let spring = AirSpring::new(&p);
    let w = p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2;
    let (a, v) = (
        spring.piston_area_m2,
        spring.volume_m3(spring.design_height_m),
    );
    let p_gauge = w / a;
    let p_abs = p_gauge + spring.ambient_pressure_pa;
    let expected = 1.4 * p_abs * a * spring.slope_m2 / v - p_gauge * c;
    let sim = stiffness_at(&p, &s, 2.0).unwrap();
    eprintln!("dA/dh = {c} m: K = {} vs {expected} N/m", sim.stiffness_n_m);
    assert!((sim.stiffness_n_m / expected - 1.0).abs() < 1e-4);
}

#[test]
fn a_bump_stop_in_contact_adds_its_stiffness() {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.orifice.dead_band = 0.0;
    let x = 1e-4;
    let s = StiffnessSettings::new(x);
    let closed = stiffness_at(&p, &s, 2.0).unwrap().stiffness_n_m;
    // Touching over the whole cycle (contact height above H + X): F = k₁ (h_b − h) adds k₁.
    p.stops.bump_height_m = p.air_spring.design_height_m + 2.0 * x;
    p.stops.bump_linear_n_m = 5000.0;
    let with = stiffness_at(&p, &s, 2.0).unwrap().stiffness_n_m;
    assert!(
        (with - closed - 5000.0).abs() < 1e-3 * closed,
        "{with} vs {closed} + 5000"
    );
}

#[test]
fn stops_are_met_as_events_and_converge() {
    let mut p = network_case(
        FlowModelKind::Pipe,
        HeatTransferKind::None,
        LawKind::Passive,
    );
    let h = p.air_spring.design_height_m;
    p.stops.bump_height_m = h - 0.005;
    p.stops.rebound_height_m = h + 0.005;
    for k in [
        &mut p.stops.bump_linear_n_m,
        &mut p.stops.rebound_linear_n_m,
    ] {
        *k = 2.0e4;
    }
    p.stops.bump_cubic_n_m3 = 1.0e8;
    p.validate().unwrap();
    let r = simulate(&p, &mut NoRecording).unwrap();
    let mut q = p;
    q.solver.rtol = 1e-10;
    q.solver.atol = 1e-13;
    q.solver.steady_state_tolerance = 0.0;
    let reference = simulate(&q, &mut NoRecording).unwrap();
    let events = r.events.unwrap();
    let cycles = r.end_time_s * p.terrain.omega_rad_s / std::f64::consts::TAU;
    let (t, t_ref) = (
        r.transmissibility().unwrap(),
        reference.transmissibility().unwrap(),
    );
    eprintln!(
        "stops: T {t} vs {t_ref}, {} contacts in {cycles:.1} cycles",
        events.stop_contacts
    );
    // Each stop is touched and left once a cycle: 4 contact events.
    assert!(
        events.stop_contacts as f64 / cycles > 3.0 && events.stop_contacts as f64 / cycles <= 4.5
    );
    assert!((t / t_ref - 1.0).abs() < 0.005);
    assert!(r.air_mass_drift_rel.abs() < 1e-13);
}

#[test]
fn a_spring_table_and_the_stops_under_every_law_converge_with_bounded_events() {
    // The remaining elements of issue 10 under every law, as
    // every_element_under_every_law_converges_with_bounded_events runs the flows: a
    // spring table with a dA/dh term (0.002 m²/m: at 0.01 the spring softens onto
    // the 6 rad/s drive, T ≈ 42) on the thesis orifice, and bump and rebound
    // stops (5 mm from the design height, met every cycle) on the pipe; the default
    // run (rtol 1e-5, steady-state stop) against rtol 1e-10 over the full 12 s.
    // approach-accel is refused on the air network (its filter lives in the two-volume model).
    for law in LawKind::ALL
        .iter()
        .copied()
        .filter(|&l| l != LawKind::ApproachAccel)
    {
        let mut table = network_case(FlowModelKind::Thesis, HeatTransferKind::None, law);
        table.spring_table = linear_table(&table, 0.002);
        let mut stops = network_case(FlowModelKind::Pipe, HeatTransferKind::None, law);
        let h = stops.air_spring.design_height_m;
        stops.stops.bump_height_m = h - 0.005;
        stops.stops.rebound_height_m = h + 0.005;
        stops.stops.bump_linear_n_m = 2.0e4;
        stops.stops.rebound_linear_n_m = 2.0e4;
        stops.stops.bump_cubic_n_m3 = 1.0e8;
        converges_with_bounded_events(&format!("table {law}"), &table);
        converges_with_bounded_events(&format!("stops {law}"), &stops);
    }
}
