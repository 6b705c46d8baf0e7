//! The whole vehicle (issue 21; MODEL.md "Vehicle"): a rigid body in heave, pitch
//! and roll on air-spring corners, each with its wheel on its track of a two-track
//! road, as a switched system for the vehicle's adaptive driver
//! ([`crate::run::vehicle`]).
//!
//! ```text
//! z_i = z − x_i θ + y_i φ                      body point over corner i (small angles)
//! F_i = F_air,i(h_i) − c_s (ż_i − ż_wi)        h_i = h_d + z_i − z_wi
//! M z̈ = Σ F_i − M g,   I_θ θ̈ = −Σ x_i F_i,   I_φ φ̈ = Σ y_i F_i − Σ T_bar
//! m_t z̈_wi = W_i − F_i ± T_bar/t − c_t (ż_wi − ż_r) − k_t (z_wi − z_r)
//! T_bar = k_φ (φ − (z_wL − z_wR)/t)
//! ```
//!
//! `W_i` is the corner's static load from the body's mass and CG (front pair
//! `M g b/L`, rear `M g a/L`, split evenly left and right); each corner's air is
//! charged to carry it at its design height, so the car at rest on a flat road
//! stays at rest, the bars carrying nothing with the body level. As in the quarter
//! car the tire's reference carries the static load (and the wheel's own weight).
//! A rear tire meets the road `L/v` after the front (v = `terrain.speed_m_s` on a
//! road; a bench sine in time has no speed and no delay).
//!
//! Every corner runs on the air network (any flow model, pipe, heat, tables,
//! stops). Its modes are its law's diameter and its stops' contact; its switching
//! functions are its law's and its stops', each with a typed [`VehicleEvent`]
//! naming the corner. The thesis's dead band, the valve and levelling are not part
//! of the network and are refused on a vehicle ([`VehicleCar::new`]).

mod corner;
mod events;
mod linear;
mod rhs;
mod state;

pub use corner::{VehicleCorner, Wheel};
pub use events::{VehicleEvent, VEHICLE_MAX_EVENTS};
pub use linear::StateMatrix;
pub use rhs::CornerReading;
pub use state::{
    VehicleVector, BODY_DIM, BODY_NAMES, HEAVE, HEAVE_RATE, PITCH, PITCH_RATE, ROLL, ROLL_RATE,
    VEHICLE_CAPACITY,
};

use crate::control::{AccelFilter, ControlLaw};
use crate::error::{InvalidParameters, Problem};
use crate::excitation::{Track, TwoTrackTerrain};
use crate::model::corner::Corner;
use crate::params::{
    Axle, BodyParams, CornerPosition, IntegratorKind, Parameters, TireContact, VehicleKind,
    VehicleLayout,
};
use crate::physics::state::AIR;
use crate::physics::{FlowModel, StopContact};

/// The most corners a vehicle has.
pub const MAX_CORNERS: usize = 4;

/// An anti-roll bar between an axle's left and right wheels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bar {
    /// The left corner's index in [`VehicleCar::corners`].
    pub left: usize,
    /// The right corner's.
    pub right: usize,
    /// k_φ (N·m/rad).
    pub stiffness_n_m_rad: f64,
    /// The axle's track t (m).
    pub track_m: f64,
}

/// The vehicle: body, corners, bars and road.
#[derive(Debug, Clone)]
pub struct VehicleCar<C, T, F> {
    /// Which vehicle.
    pub kind: VehicleKind,
    /// The rigid body.
    pub body: BodyParams,
    /// The corners, in [`VehicleKind::corners`] order (built once: the right-hand
    /// side only reads them).
    pub corners: Vec<VehicleCorner<C, F>>,
    /// The anti-roll bars.
    pub bars: [Option<Bar>; 2],
    /// The road.
    pub terrain: T,
    /// g (m/s²).
    pub gravity_m_s2: f64,
    /// Whether the body pitches (has front and rear axles).
    pub pitches: bool,
    /// Whether it rolls (has left and right sides).
    pub rolls: bool,
    /// Right-hand-side evaluations so far.
    pub evaluations: u64,
    /// The terrain's breakpoint the current step ends at (∞: none): evaluations
    /// there see the road's left limit.
    pub breakpoint_s: f64,
    dimension: usize,
    names: [&'static str; VEHICLE_CAPACITY],
    initial: VehicleVector,
}

/// A list of problems that names, once, every corner a problem is found on.
#[derive(Default)]
struct Problems(Vec<(Problem, Vec<&'static str>)>);

impl Problems {
    fn vehicle(&mut self, p: Problem) {
        self.0.push((p, Vec::new()));
    }

    fn corner(&mut self, corner: CornerPosition, p: Problem) {
        let same = |q: &Problem| {
            q.key == p.key
                && q.value.to_bits() == p.value.to_bits()
                && q.shown == p.shown
                && q.requirement == p.requirement
        };
        match self.0.iter_mut().find(|(q, c)| !c.is_empty() && same(q)) {
            Some((_, corners)) => corners.push(corner.name()),
            None => self.0.push((p, vec![corner.name()])),
        }
    }

    fn finish(self) -> Result<(), InvalidParameters> {
        if self.0.is_empty() {
            return Ok(());
        }
        let problems = self
            .0
            .into_iter()
            .map(|(mut p, corners)| {
                if !corners.is_empty() {
                    let s = if corners.len() > 1 { "s" } else { "" };
                    p.requirement = format!("{} (corner{s} {})", p.requirement, corners.join(", "));
                }
                p
            })
            .collect();
        Err(InvalidParameters { problems })
    }
}

/// What the vehicle asks of a corner's parameters beyond their own validation:
/// the elements the air network has not (MODEL.md "Vehicle").
fn check_corner(p: &Parameters, mut bad: impl FnMut(Problem)) {
    let why = "the vehicle's corners run on the air network";
    if p.orifice.dead_band != 0.0 {
        bad(Problem::number(
            "orifice.dead_band",
            p.orifice.dead_band,
            format!("must be 0 on a vehicle: {why}, and the thesis's dead band belongs to its two-volume orifice model (MODEL.md \"The air network\")"),
        ));
    }
    if p.valve.active() {
        bad(Problem::number(
            "valve.delay_s",
            p.valve.delay_s,
            format!(
                "the [valve] is not built on a vehicle yet ({why}): leave the [valve] keys at 0"
            ),
        ));
    }
    if p.levelling.enabled {
        bad(Problem::text(
            "levelling.enabled",
            "true",
            format!("levelling is not built on a vehicle yet ({why}): set it false"),
        ));
    }
    if p.vehicle.has_load_step() {
        bad(Problem::number(
            "vehicle.load_step_kg",
            p.vehicle.load_step_kg,
            format!("a load step is not built on a vehicle yet ({why}): leave it 0"),
        ));
    }
    if p.vehicle.tire_contact != TireContact::Bilateral {
        bad(Problem::text(
            "vehicle.tire_contact",
            format!("\"{}\"", p.vehicle.tire_contact.name()),
            "must be \"bilateral\" on a vehicle: its tires stay on the road (lift-off is reported as a negative tire load)",
        ));
    }
    if p.solver.integrator != IntegratorKind::Adaptive {
        bad(Problem::text(
            "solver.integrator",
            format!("\"{}\"", p.solver.integrator.name()),
            "must be \"adaptive\" on a vehicle: its driver is Dormand–Prince with located switches",
        ));
    }
}

fn positive(v: f64) -> bool {
    v.is_finite() && v > 0.0
}

/// The body's and bars' values the model divides by or needs, for this kind.
fn check_body(layout: &VehicleLayout, problems: &mut Problems) {
    let (b, k) = (&layout.body, layout.kind);
    let pitches = matches!(k, VehicleKind::HalfPitch | VehicleKind::Full);
    let rolls = matches!(k, VehicleKind::HalfRoll | VehicleKind::Full);
    let mut need = |key: &'static str, v: f64, why: &str| {
        if !positive(v) {
            problems.vehicle(Problem::number(
                key,
                v,
                format!("must be > 0 (and finite) on a {} car: {why}", k.name()),
            ));
        }
    };
    need("body.mass_kg", b.mass_kg, "the body's mass");
    if pitches {
        need(
            "body.pitch_inertia_kg_m2",
            b.pitch_inertia_kg_m2,
            "the body pitches",
        );
        need(
            "body.cg_to_front_axle_m",
            b.cg_to_front_axle_m,
            "the axles' loads are M·g·b/L and M·g·a/L",
        );
        need(
            "body.cg_to_rear_axle_m",
            b.cg_to_rear_axle_m,
            "the axles' loads are M·g·b/L and M·g·a/L",
        );
    }
    if rolls {
        need(
            "body.roll_inertia_kg_m2",
            b.roll_inertia_kg_m2,
            "the body rolls",
        );
        need(
            "body.track_front_m",
            b.track_front_m,
            "the front springs sit ± t/2 from the centre line",
        );
        if k == VehicleKind::Full {
            need(
                "body.track_rear_m",
                b.track_rear_m,
                "the rear springs sit ± t/2 from the centre line",
            );
        }
    }
    let bars = layout.anti_roll_bar;
    for (key, v, axle_has_bar) in [
        ("anti_roll_bar.front_n_m_rad", bars.front_n_m_rad, rolls),
        (
            "anti_roll_bar.rear_n_m_rad",
            bars.rear_n_m_rad,
            k == VehicleKind::Full,
        ),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            problems.vehicle(Problem::number(
                key,
                v,
                "must be ≥ 0 (and finite): a bar's roll stiffness",
            ));
        } else if v != 0.0 && !axle_has_bar {
            problems.vehicle(Problem::number(
                key,
                v,
                format!(
                    "a {} car has no such left–right pair for a bar: leave it 0",
                    k.name()
                ),
            ));
        }
    }
}

/// Refuses what the vehicle cannot run, naming the key, its value and the
/// corners: each corner's own validation, the dead band, valve, levelling, load
/// step, a unilateral tire, a fixed-step integrator, a body it cannot move,
/// corners that are not its kind's.
pub fn check_layout(layout: &VehicleLayout) -> Result<(), InvalidParameters> {
    let kind = layout.kind;
    let mut problems = Problems::default();
    let positions: Vec<CornerPosition> = layout.corners.iter().map(|(c, _)| *c).collect();
    if positions != kind.corners() {
        let names: Vec<&str> = positions.iter().map(|c| c.name()).collect();
        problems.vehicle(Problem::text(
            "vehicle.kind",
            format!("\"{}\"", kind.name()),
            format!(
                "its corners are {:?}, the layout has {:?}",
                kind.corners().iter().map(|c| c.name()).collect::<Vec<_>>(),
                names
            ),
        ));
        return problems.finish();
    }
    check_body(layout, &mut problems);
    for (position, p) in &layout.corners {
        if let Err(e) = p.validate() {
            for q in e.problems {
                problems.corner(*position, q);
            }
        }
        check_corner(p, |q| problems.corner(*position, q));
    }
    problems.finish()
}

impl<C: ControlLaw, T: TwoTrackTerrain, F: FlowModel> VehicleCar<C, T, F> {
    /// The vehicle `layout` describes on `terrain`, each corner's law and restriction
    /// made from its parameters by `law_of` and `flow_of`; refuses what
    /// [`check_layout`] refuses.
    pub fn new(
        layout: &VehicleLayout,
        terrain: T,
        mut law_of: impl FnMut(&Parameters) -> C,
        mut flow_of: impl FnMut(&Parameters) -> F,
    ) -> Result<Self, InvalidParameters> {
        check_layout(layout)?;
        let kind = layout.kind;
        let body = layout.body;
        let first = &layout.corners[0].1;
        let gravity = first.vehicle.gravity_m_s2;
        let pitches = matches!(kind, VehicleKind::HalfPitch | VehicleKind::Full);
        let rolls = matches!(kind, VehicleKind::HalfRoll | VehicleKind::Full);
        let wheelbase = body.wheelbase_m();
        let rear_delay_s = if first.terrain.is_road() && pitches {
            wheelbase / first.terrain.speed_m_s
        } else {
            0.0
        };
        let mut names = [""; VEHICLE_CAPACITY];
        names[..BODY_DIM].copy_from_slice(&BODY_NAMES);
        let mut next = BODY_DIM;
        let mut corners = Vec::with_capacity(layout.corners.len());
        let mut problems = Problems::default();
        for (position, p) in &layout.corners {
            let axle_share = match (pitches, position.axle()) {
                (false, _) => 1.0,
                (true, Axle::Front) => body.cg_to_rear_axle_m / wheelbase,
                (true, Axle::Rear) => body.cg_to_front_axle_m / wheelbase,
            };
            let side_share = if rolls { 0.5 } else { 1.0 };
            let load = body.mass_kg * gravity * axle_share * side_share;
            let law = law_of(p);
            let built = Corner::new(p, flow_of(p), load).and_then(|corner| {
                let mut local = corner.air.layout;
                let filter = law
                    .accelerometer_filter_rad_s()
                    .map(|w| AccelFilter::allocate(w, &mut local))
                    .transpose()?;
                Ok((corner, filter, local))
            });
            let (corner, filter, local) = match built {
                Ok(b) => b,
                Err(full) => {
                    problems.corner(
                        *position,
                        Problem::text(
                            "solver.flow_model",
                            format!("\"{}\"", p.solver.flow_model.name()),
                            format!(
                                "the corner's elements do not fit its {} slots ({} did not)",
                                crate::physics::STATE_CAPACITY,
                                full.element
                            ),
                        ),
                    );
                    continue;
                }
            };
            let air_len = local.dimension() - AIR;
            let (wheel_slot, air_slot) = (next, next + 2);
            next = air_slot + air_len;
            if next > VEHICLE_CAPACITY {
                problems.vehicle(Problem::text(
                    "vehicle.kind",
                    format!("\"{}\"", kind.name()),
                    format!(
                        "its corners' states do not fit the vehicle's {VEHICLE_CAPACITY} slots"
                    ),
                ));
                break;
            }
            names[wheel_slot] = "wheel displacement (m)";
            names[wheel_slot + 1] = "wheel velocity (m/s)";
            for k in 0..air_len {
                names[air_slot + k] = local.name(AIR + k);
            }
            let (x_m, y_m) = layout.corner_xy_m(*position);
            let v = &p.vehicle;
            corners.push(VehicleCorner {
                position: *position,
                x_m,
                y_m,
                corner,
                law,
                filter,
                wheel: Wheel {
                    mass_kg: v.tire_mass_kg,
                    tire_frequency_rad_s: v.tire_frequency_rad_s,
                    tire_damping_ratio: v.tire_damping_ratio,
                    spring_damping_n_s_m: v.spring_damping_n_s_m,
                },
                static_load_n: load,
                track: Track::of_side(position.side()),
                delay_s: if position.axle() == Axle::Rear {
                    rear_delay_s
                } else {
                    0.0
                },
                open_diameter_m: p.orifice.open_diameter_m,
                wheel_slot,
                air_slot,
                air_len,
                diameter_m: 0.0,
                contact: StopContact::default(),
            });
        }
        problems.finish()?;
        let index = |c: CornerPosition| corners.iter().position(|k| k.position == c);
        let bar = |l, r, k: f64, t: f64| match (index(l), index(r)) {
            (Some(left), Some(right)) if k > 0.0 => Some(Bar {
                left,
                right,
                stiffness_n_m_rad: k,
                track_m: t,
            }),
            _ => None,
        };
        let arb = layout.anti_roll_bar;
        use CornerPosition::*;
        let bars = match kind {
            VehicleKind::Full => [
                bar(FrontLeft, FrontRight, arb.front_n_m_rad, body.track_front_m),
                bar(RearLeft, RearRight, arb.rear_n_m_rad, body.track_rear_m),
            ],
            VehicleKind::HalfRoll => [
                bar(Left, Right, arb.front_n_m_rad, body.track_front_m),
                None,
            ],
            _ => [None, None],
        };
        let mut car = Self {
            kind,
            body,
            corners,
            bars,
            terrain,
            gravity_m_s2: gravity,
            pitches,
            rolls,
            evaluations: 0,
            breakpoint_s: f64::INFINITY,
            dimension: next,
            names,
            initial: [0.0; VEHICLE_CAPACITY],
        };
        car.initial = car.static_state(first);
        Ok(car)
    }

    /// The state a run of `p` starts from: each corner's static air, the body and
    /// the wheels displaced and moving as `run.initial_*` says (in heave; the body
    /// level).
    fn static_state(&self, p: &Parameters) -> VehicleVector {
        let r = &p.run;
        let mut y = [0.0; VEHICLE_CAPACITY];
        y[HEAVE] = r.initial_sprung_displacement_m;
        y[HEAVE_RATE] = r.initial_sprung_velocity_m_s;
        for c in &self.corners {
            y[c.wheel_slot] = r.initial_tire_displacement_m;
            y[c.wheel_slot + 1] = r.initial_tire_velocity_m_s;
            let mut local = c.gather(&y);
            c.corner.air.set_static_air(&mut local);
            c.scatter(&local, &mut y);
        }
        y
    }

    /// The state a run starts from.
    pub fn initial_state(&self) -> VehicleVector {
        self.initial
    }

    /// Slots in use.
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// The name (with unit) of slot `i`.
    pub fn slot_name(&self, i: usize) -> &'static str {
        self.names[i]
    }

    /// The first used slot of `y` that is not finite, with its name and value.
    pub fn first_non_finite(&self, y: &VehicleVector) -> Option<(&'static str, f64)> {
        (0..self.dimension)
            .find(|&i| !y[i].is_finite())
            .map(|i| (self.names[i], y[i]))
    }

    /// The corner at `position`, if the vehicle has it.
    pub fn corner(&self, position: CornerPosition) -> Option<&VehicleCorner<C, F>> {
        self.corners.iter().find(|c| c.position == position)
    }

    /// Each corner's relative change of its air, recomputed from the gas law.
    pub fn air_mass_drift_rel(&self, y: &VehicleVector, out: &mut [f64; MAX_CORNERS]) {
        for (k, c) in self.corners.iter().enumerate() {
            let local = c.gather(y);
            out[k] = c.corner.air_mass_drift_rel(&local, c.height_m(y));
        }
    }

    /// Whether a corner's spring lies outside its stroke.
    pub fn outside_stroke(&self, y: &VehicleVector, k: usize) -> bool {
        let c = &self.corners[k];
        c.corner.outside_stroke(c.height_m(y))
    }

    /// After an accepted step (or event) ending at `(t, y)`: what each corner's law
    /// with memory learns.
    pub fn accept_step(&mut self, t: f64, y: &VehicleVector) {
        for c in &mut self.corners {
            let local = c.gather(y);
            let s = c.sensed(t, y, &local);
            c.law.observe(&s);
        }
    }
}
