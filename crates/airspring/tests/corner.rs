//! The air-spring corner as a component (issue 20 §1): the quarter car, the
//! stiffness rig and a two-corner assembly sharing one accumulator through pipes,
//! all built from the one corner type. The quarter car and the rig are pinned bit
//! for bit to the runs before the corner existed (fingerprints taken on that code);
//! the two-corner assembly is checked against physics.

use std::f64::consts::TAU;

use airspring::analysis::stiffness::{rig_flow, stiffness_at, StiffnessSettings};
use airspring::error::SimError;
use airspring::integrators::{Integrator, OdeSystem, Rk4};
use airspring::model::corner::{Corner, CornerInput, CornerOutput, SharedAccumulator};
use airspring::model::rig::SpringRig;
use airspring::params::{FlowModelKind, HeatTransferKind, IntegratorKind, LawKind, Parameters};
use airspring::physics::{
    AccumulatorGas, AirRates, AnyFlow, Banded, State, StateLayout, StateVector, STATE_CAPACITY,
};
use airspring::run::{simulate, NoRecording, RunReport};
use airspring::units::M_PER_IN;

/// FNV-1a over the bits of a run's counters and final state: any change of any bit shows.
fn fingerprint(r: &RunReport) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |x: u64| {
        for b in x.to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x100_0000_01b3);
        }
    };
    eat(r.steps);
    eat(r.rhs_evaluations);
    eat(r.end_time_s.to_bits());
    eat(r.air_mass_drift_rel.to_bits());
    for v in r.final_state.0 {
        eat(v.to_bits());
    }
    h
}

fn fingerprint_of(values: &[f64]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for v in values {
        for b in v.to_bits().to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x100_0000_01b3);
        }
    }
    h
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

fn orifice_pipe(mut p: Parameters) -> Parameters {
    p.orifice.open_diameter_m = 0.25 * M_PER_IN;
    p
}

fn with_stops(mut p: Parameters) -> Parameters {
    let h = p.air_spring.design_height_m;
    p.stops.bump_height_m = h - 0.005;
    p.stops.rebound_height_m = h + 0.005;
    p.stops.bump_linear_n_m = 2.0e4;
    p.stops.rebound_linear_n_m = 2.0e4;
    p.stops.bump_cubic_n_m3 = 1.0e8;
    p
}

/// The quarter cars the corner builds, each with its fingerprint before the corner.
fn quarter_cars() -> Vec<(&'static str, Parameters, u64)> {
    use FlowModelKind::*;
    let mut thesis_law2 = Parameters::thesis();
    thesis_law2.control.law = LawKind::Approach;
    thesis_law2.orifice.open_diameter_m = 0.5 * M_PER_IN;
    let mut adaptive_law2 = thesis_law2;
    adaptive_law2.solver.integrator = IntegratorKind::Adaptive;
    vec![
        ("thesis law 2", thesis_law2, 0xec98_ab8e_6e67_4672),
        ("adaptive law 2", adaptive_law2, 0x3d8f_e5f1_ac77_4fcb),
        (
            "network pipe",
            network_case(Pipe, HeatTransferKind::None, LawKind::Approach),
            0xd8e4_0b56_029b_1efa,
        ),
        (
            "network orifice+pipe, thermal",
            orifice_pipe(network_case(
                OrificePipe,
                HeatTransferKind::TimeConstant,
                LawKind::Skyhook,
            )),
            0x158d_d53d_b37c_afc8,
        ),
        (
            "network thesis flow, film, stops",
            with_stops(network_case(
                Thesis,
                HeatTransferKind::Film,
                LawKind::Passive,
            )),
            0x1740_a428_953f_fae7,
        ),
    ]
}

#[test]
fn the_quarter_car_from_the_corner_is_the_quarter_car_bit_for_bit() {
    let mut seen = Vec::new();
    for (what, p, _) in quarter_cars() {
        let r = simulate(&p, &mut NoRecording).unwrap();
        seen.push(format!("{what}: {:#x}", fingerprint(&r)));
    }
    eprintln!("{}", seen.join("\n"));
    for ((what, _, pinned), got) in quarter_cars().into_iter().zip(&seen) {
        assert_eq!(*got, format!("{what}: {pinned:#x}"));
    }
}

/// The rigs the corner builds (laminar pipe, thesis orifice behind its dead band,
/// thermal with a bump stop), with their fingerprints before the corner.
fn rigs() -> Vec<(&'static str, Parameters, f64, u64)> {
    let mut pipe = Parameters::thesis();
    pipe.solver.flow_model = FlowModelKind::Pipe;
    pipe.orifice.dead_band = 0.0;
    pipe.orifice.open_diameter_m = 0.5 * M_PER_IN;
    pipe.pipe.length_m = 1.0;
    pipe.pipe.inner_diameter_m = 0.002;
    let mut banded = Parameters::thesis();
    banded.control.law = LawKind::Passive;
    banded.orifice.open_diameter_m = 0.5 * M_PER_IN;
    let mut thermal = pipe;
    thermal.gas.heat_transfer = HeatTransferKind::TimeConstant;
    thermal.stops.bump_height_m = thermal.air_spring.design_height_m + 2.0e-4;
    thermal.stops.bump_linear_n_m = 5000.0;
    vec![
        ("rig pipe 1 Hz", pipe, 1.0, 0x3e08_d645_5819_9cc8),
        ("rig thesis banded 2 Hz", banded, 2.0, 0x3c98_1e86_8775_8ec3),
        (
            "rig thermal, stop 3 Hz",
            thermal,
            3.0,
            0xa4ac_474e_ca7a_8f4d,
        ),
    ]
}

#[test]
fn the_rig_from_the_corner_is_the_rig_bit_for_bit() {
    let mut seen = Vec::new();
    for (what, p, f, pinned) in rigs() {
        let k = stiffness_at(&p, &StiffnessSettings::new(1e-4), f).unwrap();
        let got = fingerprint_of(&[
            k.stiffness_n_m,
            k.loss_angle_deg,
            k.energy_per_cycle_j,
            k.gas_work_per_cycle_j,
            k.stored_energy_change_j,
            k.mean_force_n,
            f64::from(k.cycles),
        ]);
        seen.push(format!("{what}: {got:#x}"));
        assert_eq!(got, pinned, "{what}");
    }
    eprintln!("{}", seen.join("\n"));
}

/// Corners on one accumulator through their pipes, each driven in displacement
/// `h_i(t) = H − X_i sin(ωt)`: the assembly ([`SharedAccumulator`]) holds the shared
/// accumulator's air, `m_a = M − Σ m_i`, so air is conserved by construction; the
/// checks below recompute it from the pressures.
struct OnOneAccumulator<const N: usize> {
    corners: [Corner<Banded<AnyFlow>>; N],
    accumulator: SharedAccumulator,
    layout: StateLayout,
    static_height_m: f64,
    amplitude_m: [f64; N],
    omega_rad_s: f64,
    diameter_m: f64,
}

type TwoCorners = OnOneAccumulator<2>;

impl<const N: usize> OnOneAccumulator<N> {
    /// The corners of `p` on an accumulator of `accumulator_volume_m3`, charged at
    /// their static pressure.
    fn new(p: &Parameters, accumulator_volume_m3: f64, amplitude_m: [f64; N], omega: f64) -> Self {
        let mut layout = StateLayout::empty();
        let weight = p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2;
        let corners = std::array::from_fn(|_| {
            Corner::on_shared_accumulator(p, rig_flow(p), weight, &mut layout).unwrap()
        });
        let accumulator =
            SharedAccumulator::new(&corners, accumulator_volume_m3, &mut layout).unwrap();
        Self {
            corners,
            accumulator,
            layout,
            static_height_m: p.air_spring.design_height_m,
            amplitude_m,
            omega_rad_s: omega,
            diameter_m: p.orifice.open_diameter_m,
        }
    }

    fn total_air_kg(&self) -> f64 {
        self.accumulator.total_air_kg
    }

    fn initial_state(&self) -> State {
        let mut y = State::default();
        for c in &self.corners {
            c.air.set_static_air(&mut y);
        }
        self.accumulator.set_static_air(&mut y);
        y
    }

    fn input(&self, i: usize, t: f64) -> CornerInput {
        let (s, c) = (self.omega_rad_s * t).sin_cos();
        let h = self.static_height_m - self.amplitude_m[i] * s;
        CornerInput {
            height_m: h,
            height_rate_m_s: -self.amplitude_m[i] * self.omega_rad_s * c,
            diameter_m: self.diameter_m,
            stops: self.corners[i].stops_at(h),
        }
    }

    /// The rates into `out`, each corner's output and the accumulator's gas.
    fn outputs(&self, t: f64, y: &State, out: &mut State) -> ([CornerOutput; N], AccumulatorGas) {
        let inputs: [CornerInput; N] = std::array::from_fn(|i| self.input(i, t));
        let mut outputs = [CornerOutput {
            force_n: 0.0,
            air: AirRates::default(),
        }; N];
        let gas = self
            .accumulator
            .evaluate(&self.corners, &inputs, y, out, &mut outputs)
            .unwrap();
        (outputs, gas)
    }

    /// The rates into `out` and each corner's force (N).
    fn evaluate(&self, t: f64, y: &State, out: &mut State) -> [f64; N] {
        self.outputs(t, y, out).0.map(|o| o.force_n)
    }

    /// The total air recomputed from the pressures (and temperatures).
    fn air_from_pressures(&self, t: f64, y: &State) -> f64 {
        let heights: [f64; N] = std::array::from_fn(|i| self.input(i, t).height_m);
        self.accumulator
            .air_mass_from_pressures(&self.corners, &heights, y)
    }
}

impl<const N: usize> OdeSystem<STATE_CAPACITY> for OnOneAccumulator<N> {
    fn rhs(&mut self, t: f64, y: &StateVector, dydt: &mut StateVector) -> Result<(), SimError> {
        let mut out = State::default();
        self.evaluate(t, &State(*y), &mut out);
        *dydt = out.0;
        Ok(())
    }

    fn dimension(&self) -> usize {
        self.layout.dimension()
    }
}

/// A laminar pipe between each spring and the accumulator.
fn piped() -> Parameters {
    let mut p = Parameters::thesis();
    p.solver.flow_model = FlowModelKind::Pipe;
    p.orifice.dead_band = 0.0;
    p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    p.pipe.length_m = 1.0;
    p.pipe.inner_diameter_m = 0.004;
    p
}

/// RK4 over `cycles` periods at `steps` a period; `each` sees every step's end.
fn drive<S: OdeSystem<STATE_CAPACITY>>(
    sys: &mut S,
    y: &mut State,
    period_s: f64,
    steps: usize,
    cycles: usize,
    mut each: impl FnMut(&mut S, f64, &State),
) {
    let mut rk = Rk4::new(period_s / steps as f64);
    let (mut t, mut dydt) = (0.0, [0.0; STATE_CAPACITY]);
    rk.start(sys, t, &y.0, &mut dydt).unwrap();
    for _ in 0..steps * cycles {
        rk.step(sys, &mut t, &mut y.0, &mut dydt).unwrap();
        each(sys, t, y);
    }
}

#[test]
fn two_corners_on_one_accumulator_stay_at_rest_in_static_equilibrium() {
    let p = piped();
    let va = 2.0 * p.air_spring.accumulator_volume_m3;
    let mut pair = TwoCorners::new(&p, va, [0.0, 0.0], TAU);
    assert_eq!(pair.dimension(), 4, "air and pipe flow of each corner");
    let mut y = pair.initial_state();
    let y0 = y;
    let weight = p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2;
    drive(&mut pair, &mut y, 1.0, 200, 2, |sys, t, y| {
        for f in sys.evaluate(t, y, &mut State::default()) {
            assert!(
                (f / weight - 1.0).abs() < 1e-12,
                "force {f} vs weight {weight}"
            );
        }
    });
    for c in &pair.corners {
        let i = c.air.air_slot();
        assert!((y.slot(i) / y0.slot(i) - 1.0).abs() < 1e-13, "air moved");
        let q = y.slot(c.air.column_slot().unwrap());
        assert!(q.abs() < 1e-12 * y0.slot(i), "pipe flow {q} kg/s at rest");
    }
}

#[test]
fn two_corners_moved_differently_conserve_the_air_of_the_network() {
    // Opposite motions push air from one spring through the accumulator into the other.
    let p = piped();
    let va = 2.0 * p.air_spring.accumulator_volume_m3;
    let mut pair = TwoCorners::new(&p, va, [0.01, -0.006], 2.0 * TAU);
    let total = pair.total_air_kg();
    let mut y = pair.initial_state();
    let mut moved = 0.0_f64;
    drive(&mut pair, &mut y, 0.5, 400, 3, |sys, t, y| {
        let m = sys.air_from_pressures(t, y);
        assert!(
            (m / total - 1.0).abs() < 1e-12,
            "air {m} vs {total} at t = {t}"
        );
        let q = y.slot(sys.corners[0].air.column_slot().unwrap());
        moved = moved.max(q.abs());
    });
    assert!(moved > 1e-4, "air flowed: {moved} kg/s");
}

#[test]
fn two_identical_corners_moved_alike_are_each_one_corner_on_half_the_accumulator() {
    // By symmetry m_1 = m_2 = m, so m_a = M − 2m and ρ_a = (M/2 − m)/(V_a/2): each
    // corner sees the accumulator of one corner of volume V_a/2 holding its share of
    // the air, M/2 − m. So the pair moved alike is the rig on half the accumulator,
    // to round-off (the sums are associated differently), and its two corners are
    // one another bit for bit.
    let p = piped();
    let va = 2.0 * p.air_spring.accumulator_volume_m3;
    let (x, omega) = (0.008, 1.5 * TAU);
    let mut pair = TwoCorners::new(&p, va, [x, x], omega);
    let mut half = p;
    half.air_spring.accumulator_volume_m3 = 0.5 * va;
    let h = p.air_spring.design_height_m;
    let mut rig = SpringRig::new(
        &half,
        rig_flow(&half),
        h,
        x,
        omega,
        p.orifice.open_diameter_m,
    )
    .unwrap();
    let period = TAU / omega;
    let (steps, cycles) = (400, 3);
    let mut forces = Vec::new();
    let mut y = pair.initial_state();
    drive(&mut pair, &mut y, period, steps, cycles, |sys, t, y| {
        let [a, b] = sys.evaluate(t, y, &mut State::default());
        assert_eq!(a.to_bits(), b.to_bits(), "the two corners at t = {t}");
        forces.push(a);
    });
    let mut yr = rig.initial_state();
    let mut k = 0;
    let mut worst = 0.0_f64;
    drive(&mut rig, &mut yr, period, steps, cycles, |rig, t, yr| {
        let (_, f) = rig.evaluate(t, yr, &mut State::default()).unwrap();
        worst = worst.max((forces[k] / f - 1.0).abs());
        k += 1;
    });
    assert!(
        worst < 1e-10,
        "pair vs rig on half the accumulator: {worst:e}"
    );
}

/// [`piped`] with a thermal gas: Newton cooling with time constant `tau_s`
/// (∞: adiabatic).
fn piped_thermal(tau_s: f64) -> Parameters {
    let mut p = piped();
    p.gas.heat_transfer = HeatTransferKind::TimeConstant;
    p.gas.heat_time_constant_s = tau_s;
    p
}

#[test]
fn two_thermal_corners_on_one_accumulator_conserve_its_air() {
    // Opposite motions push warm air from one spring through the accumulator into
    // the other; the total recomputed from p V/(R T) of the three volumes holds.
    let p = piped_thermal(3.0);
    let va = 2.0 * p.air_spring.accumulator_volume_m3;
    let mut pair = TwoCorners::new(&p, va, [0.01, -0.006], 2.0 * TAU);
    assert_eq!(
        pair.dimension(),
        7,
        "air, temperature, pipe flow of each corner; the accumulator's temperature"
    );
    let total = pair.total_air_kg();
    let mut y = pair.initial_state();
    let (mut worst, mut moved) = (0.0_f64, 0.0_f64);
    let slot = pair.accumulator.temperature_slot().unwrap();
    let wall = p.gas.wall_temperature_k;
    let mut warmed = 0.0_f64;
    drive(&mut pair, &mut y, 0.5, 400, 3, |sys, t, y| {
        worst = worst.max((sys.air_from_pressures(t, y) / total - 1.0).abs());
        moved = moved.max(y.slot(sys.corners[0].air.column_slot().unwrap()).abs());
        warmed = warmed.max((y.slot(slot) - wall).abs());
    });
    assert!(worst < 1e-9, "air drift {worst:e}");
    assert!(moved > 1e-4, "air flowed: {moved} kg/s");
    assert!(
        warmed > 0.01,
        "the accumulator's gas changed temperature: {warmed} K"
    );
}

#[test]
fn an_adiabatic_shared_accumulator_expands_on_the_isentrope() {
    // Both springs opened alike (in phase) draw air out of the accumulator: while
    // every flow leaves it, its gas expands isentropically, T_a/T_0 = (p_a/p_0)^((γ−1)/γ),
    // and the three volumes' energy Σ m c_v T changes only by the springs' work.
    let p = piped_thermal(f64::INFINITY);
    let va = 2.0 * p.air_spring.accumulator_volume_m3;
    let omega = 1.5 * TAU;
    let mut pair = TwoCorners::new(&p, va, [-0.01, -0.01], omega);
    let mut y = pair.initial_state();
    let (_, gas0) = pair.outputs(0.0, &y, &mut State::default());
    let (t0, p0) = (gas0.temperature_k, gas0.pressure_pa);
    let g = p.air_spring.heat_capacity_ratio;
    let (mut checked, mut leaving, mut worst) = (0, true, 0.0_f64);
    let mut cooled = 0.0_f64;
    drive(&mut pair, &mut y, TAU / omega, 2000, 1, |sys, t, y| {
        let flows = sys
            .corners
            .each_ref()
            .map(|c| y.slot(c.air.column_slot().unwrap()));
        leaving &= flows.iter().all(|&q| q > 0.0);
        if leaving {
            let (_, gas) = sys.outputs(t, y, &mut State::default());
            let isentrope = t0 * (gas.pressure_pa / p0).powf((g - 1.0) / g);
            worst = worst.max((gas.temperature_k / isentrope - 1.0).abs());
            cooled = cooled.max(t0 - gas.temperature_k);
            checked += 1;
        }
    });
    assert!(
        checked > 100,
        "{checked} steps with air leaving the accumulator"
    );
    assert!(cooled > 0.1, "the accumulator's gas cooled by {cooled} K");
    assert!(worst < 1e-9, "off the isentrope by {worst:e}");
}

#[test]
fn one_thermal_corner_on_a_shared_accumulator_is_the_corner_on_its_own() {
    // The assembly of one corner holds the same air, pressures and temperatures as
    // the rig's corner on its own accumulator: the balance summed over one corner
    // is the single corner's, step by step.
    let mut p = piped_thermal(3.0);
    p.gas.heat_transfer = HeatTransferKind::Film;
    let (x, omega) = (0.008, 1.5 * TAU);
    let mut one = OnOneAccumulator::new(&p, p.air_spring.accumulator_volume_m3, [x], omega);
    let h = p.air_spring.design_height_m;
    let mut rig = SpringRig::new(&p, rig_flow(&p), h, x, omega, p.orifice.open_diameter_m).unwrap();
    let period = TAU / omega;
    let (steps, cycles) = (400, 2);
    let c = &one.corners[0].air;
    let shared_slots = [
        c.air_slot(),
        c.temperature_slot().unwrap(),
        one.accumulator.temperature_slot().unwrap(),
        c.column_slot().unwrap(),
    ];
    let r = &rig.corner.air;
    let ts = r.temperature_slot().unwrap();
    let own_slots = [r.air_slot(), ts, ts + 1, r.column_slot().unwrap()];
    let mut shared = Vec::new();
    let mut y = one.initial_state();
    drive(&mut one, &mut y, period, steps, cycles, |sys, t, y| {
        let [f] = sys.evaluate(t, y, &mut State::default());
        shared.push((f, shared_slots.map(|i| y.slot(i))));
    });
    let mut yr = rig.initial_state();
    let (mut k, mut worst) = (0, 0.0_f64);
    drive(&mut rig, &mut yr, period, steps, cycles, |rig, t, yr| {
        let (_, f) = rig.evaluate(t, yr, &mut State::default()).unwrap();
        let (fs, vs) = shared[k];
        worst = worst.max((fs / f - 1.0).abs());
        for (a, i) in vs.iter().zip(own_slots) {
            let b = yr.slot(i);
            worst = worst.max((a - b).abs() / b.abs().max(f64::MIN_POSITIVE));
        }
        k += 1;
    });
    assert_eq!(k, shared.len());
    assert!(worst < 1e-12, "shared vs own accumulator: {worst:e}");
}
