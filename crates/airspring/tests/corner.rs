//! The air-spring corner as a component (issue 20 §1): the quarter car, the
//! stiffness rig and a two-corner assembly sharing one accumulator through pipes,
//! all built from the one corner type. The quarter car and the rig are pinned bit
//! for bit to the runs before the corner existed (fingerprints taken on that code);
//! the two-corner assembly is checked against physics.

use std::f64::consts::TAU;

use airspring::analysis::stiffness::{rig_flow, stiffness_at, StiffnessSettings};
use airspring::error::SimError;
use airspring::integrators::{Integrator, OdeSystem, Rk4};
use airspring::model::corner::{Corner, CornerInput};
use airspring::model::rig::SpringRig;
use airspring::params::{FlowModelKind, HeatTransferKind, IntegratorKind, LawKind, Parameters};
use airspring::physics::{
    AnyFlow, Banded, SpringGeometry, State, StateLayout, StateVector, STATE_CAPACITY,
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

/// Two corners on one accumulator through their pipes, each driven in displacement
/// `h_i(t) = H − X_i sin(ωt)`: the assembly holds the shared accumulator's air,
/// `m_a = M − m_1 − m_2`, so air is conserved by construction; the check below
/// recomputes it from the pressures.
struct TwoCorners {
    corners: [Corner<Banded<AnyFlow>>; 2],
    layout: StateLayout,
    accumulator_volume_m3: f64,
    total_air_kg: f64,
    static_height_m: f64,
    amplitude_m: [f64; 2],
    omega_rad_s: f64,
    diameter_m: f64,
}

impl TwoCorners {
    /// Both corners of `p` on an accumulator of `accumulator_volume_m3`, charged at
    /// their static pressure.
    fn new(p: &Parameters, accumulator_volume_m3: f64, amplitude_m: [f64; 2], omega: f64) -> Self {
        let mut layout = StateLayout::empty();
        let weight = p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2;
        let mut corner =
            || Corner::on_shared_accumulator(p, rig_flow(p), weight, &mut layout).unwrap();
        let corners = [corner(), corner()];
        let a = &corners[0].air;
        let density = a.spring.density_kg_m3(a.static_pressure_pa);
        let total_air_kg = corners
            .iter()
            .map(|c| c.air.static_spring_air_kg())
            .sum::<f64>()
            + density * accumulator_volume_m3;
        Self {
            corners,
            layout,
            accumulator_volume_m3,
            total_air_kg,
            static_height_m: p.air_spring.design_height_m,
            amplitude_m,
            omega_rad_s: omega,
            diameter_m: p.orifice.open_diameter_m,
        }
    }

    fn initial_state(&self) -> State {
        let mut y = State::default();
        for c in &self.corners {
            c.air.set_static_air(&mut y);
        }
        y
    }

    /// The shared accumulator's air, pressure and density at `y`.
    fn accumulator(&self, y: &State) -> (f64, f64, f64) {
        let air = self.total_air_kg
            - self
                .corners
                .iter()
                .map(|c| y.slot(c.air.air_slot()))
                .sum::<f64>();
        let rho = air / self.accumulator_volume_m3;
        (air, self.corners[0].air.spring.pressure_pa(rho), rho)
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

    /// The rates into `out` and each corner's force (N).
    fn evaluate(&self, t: f64, y: &State, out: &mut State) -> [f64; 2] {
        let acc = self.accumulator(y);
        let mut force = [0.0; 2];
        for (i, c) in self.corners.iter().enumerate() {
            force[i] = c
                .evaluate_on_accumulator(y, &self.input(i, t), acc, out)
                .unwrap()
                .force_n;
        }
        force
    }

    /// Σ ρ(p_i) V_i + ρ(p_a) V_a: the total air recomputed from the pressures.
    fn air_from_pressures(&self, t: f64, y: &State) -> f64 {
        let mut out = State::default();
        let (_, pa, _) = self.accumulator(y);
        let s = &self.corners[0].air.spring;
        let mut m = s.density_kg_m3(pa) * self.accumulator_volume_m3;
        for (i, c) in self.corners.iter().enumerate() {
            let h = self.input(i, t).height_m;
            let acc = self.accumulator(y);
            let r = c
                .evaluate_on_accumulator(y, &self.input(i, t), acc, &mut out)
                .unwrap();
            m += s.density_kg_m3(r.air.spring_pressure_pa) * c.air.geometry.shape(h).volume_m3;
        }
        m
    }
}

impl OdeSystem<STATE_CAPACITY> for TwoCorners {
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
    let total = pair.total_air_kg;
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
