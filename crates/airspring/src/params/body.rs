//! The whole vehicle's body and layout (issue 21; MODEL.md "Vehicle"): which car
//! is built from the corners, the rigid body's mass and inertias, the axles'
//! positions and tracks, and the anti-roll bars.
//!
//! These are plain data. [`crate::params::Parameters`] carries them once the
//! vehicle's configuration is read; the corners' own parameters are the
//! top-level tables with `[corner.*]` overrides.

use serde::{Deserialize, Serialize};

/// Which vehicle the corners are assembled into.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum VehicleKind {
    /// One corner, its share of the body and its wheel: the thesis's rig (default).
    #[default]
    Quarter,
    /// Front and rear corners: heave and pitch of the body, two wheels.
    HalfPitch,
    /// Left and right corners: heave and roll of the body, two wheels.
    HalfRoll,
    /// Four corners: heave, pitch and roll of the body and four wheels (7 DOF).
    Full,
}

impl VehicleKind {
    /// Every kind, in the order `--help` lists them.
    pub const ALL: [VehicleKind; 4] = [
        VehicleKind::Quarter,
        VehicleKind::HalfPitch,
        VehicleKind::HalfRoll,
        VehicleKind::Full,
    ];

    /// Its configuration name.
    pub fn name(self) -> &'static str {
        match self {
            VehicleKind::Quarter => "quarter",
            VehicleKind::HalfPitch => "half-pitch",
            VehicleKind::HalfRoll => "half-roll",
            VehicleKind::Full => "full",
        }
    }

    /// The corners it has, in the order results list them.
    pub fn corners(self) -> &'static [CornerPosition] {
        use CornerPosition::*;
        match self {
            VehicleKind::Quarter => &[Single],
            VehicleKind::HalfPitch => &[Front, Rear],
            VehicleKind::HalfRoll => &[Left, Right],
            VehicleKind::Full => &[FrontLeft, FrontRight, RearLeft, RearRight],
        }
    }
}

/// Where a corner sits on the vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CornerPosition {
    /// The quarter car's one corner.
    Single,
    /// The half-pitch car's front corner.
    Front,
    /// The half-pitch car's rear corner.
    Rear,
    /// The half-roll car's left corner.
    Left,
    /// The half-roll car's right corner.
    Right,
    /// The full car's front left corner.
    FrontLeft,
    /// The full car's front right corner.
    FrontRight,
    /// The full car's rear left corner.
    RearLeft,
    /// The full car's rear right corner.
    RearRight,
}

/// Which axle a corner is on (the half-roll car's corners are on one axle, its
/// "front": its track is `track_front_m`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axle {
    /// Front (and the quarter and half-roll cars' one axle).
    Front,
    /// Rear.
    Rear,
}

/// Which side of the car a corner is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Left (y > 0: the body's y axis points left, ISO 8855).
    Left,
    /// Right.
    Right,
    /// On the centre line (the quarter and half-pitch cars' corners).
    Centre,
}

impl CornerPosition {
    /// Its name in configuration tables (`[corner.front_left.*]`) and results.
    pub fn name(self) -> &'static str {
        match self {
            CornerPosition::Single => "single",
            CornerPosition::Front => "front",
            CornerPosition::Rear => "rear",
            CornerPosition::Left => "left",
            CornerPosition::Right => "right",
            CornerPosition::FrontLeft => "front_left",
            CornerPosition::FrontRight => "front_right",
            CornerPosition::RearLeft => "rear_left",
            CornerPosition::RearRight => "rear_right",
        }
    }

    /// Its axle.
    pub fn axle(self) -> Axle {
        match self {
            CornerPosition::Rear | CornerPosition::RearLeft | CornerPosition::RearRight => {
                Axle::Rear
            }
            _ => Axle::Front,
        }
    }

    /// Its side.
    pub fn side(self) -> Side {
        match self {
            CornerPosition::Left | CornerPosition::FrontLeft | CornerPosition::RearLeft => {
                Side::Left
            }
            CornerPosition::Right | CornerPosition::FrontRight | CornerPosition::RearRight => {
                Side::Right
            }
            _ => Side::Centre,
        }
    }
}

/// The rigid body (`[body]`). Small angles: pitch and roll enter linearly, which is
/// what ride models do (MODEL.md "Vehicle").
///
/// The defaults are the thesis corner four times over: the body's mass is four
/// thesis sprung masses, its inertias are those of four point masses at the
/// corners (`I_pitch = M·a·b`, `I_roll = M·(t/2)²`), so on inputs without warp
/// (identical tracks) the default full car is four uncoupled thesis quarter cars; the lengths are round figures of a compact
/// car (2.5 m wheelbase, 1.5 m track, 0.5 m CG height), to be replaced by the
/// user's own.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BodyParams {
    /// The body's (sprung) mass M (kg).
    pub mass_kg: f64,
    /// Its moment of inertia about the lateral axis through the CG (kg·m²).
    pub pitch_inertia_kg_m2: f64,
    /// Its moment of inertia about the longitudinal axis through the CG (kg·m²).
    pub roll_inertia_kg_m2: f64,
    /// CG to the front axle, a (m).
    pub cg_to_front_axle_m: f64,
    /// CG to the rear axle, b (m).
    pub cg_to_rear_axle_m: f64,
    /// Front track t_f (m): the left and right springs' lateral distance.
    pub track_front_m: f64,
    /// Rear track t_r (m).
    pub track_rear_m: f64,
    /// CG height above the ground (m): for load transfer and the seat point.
    pub cg_height_m: f64,
}

impl BodyParams {
    /// The body whose corners each carry `corner_sprung_mass_kg` and are uncoupled.
    pub fn of_corner_mass(corner_sprung_mass_kg: f64) -> Self {
        let (a, b, t) = (
            DEFAULT_HALF_WHEELBASE_M,
            DEFAULT_HALF_WHEELBASE_M,
            DEFAULT_TRACK_M,
        );
        let m = 4.0 * corner_sprung_mass_kg;
        Self {
            mass_kg: m,
            pitch_inertia_kg_m2: m * a * b,
            roll_inertia_kg_m2: m * (t / 2.0) * (t / 2.0),
            cg_to_front_axle_m: a,
            cg_to_rear_axle_m: b,
            track_front_m: t,
            track_rear_m: t,
            cg_height_m: DEFAULT_CG_HEIGHT_M,
        }
    }

    /// The wheelbase L = a + b (m).
    pub fn wheelbase_m(&self) -> f64 {
        self.cg_to_front_axle_m + self.cg_to_rear_axle_m
    }
}

/// Half the default wheelbase (m): a 2.5 m wheelbase, the CG midway.
pub const DEFAULT_HALF_WHEELBASE_M: f64 = 1.25;
/// The default track (m).
pub const DEFAULT_TRACK_M: f64 = 1.5;
/// The default CG height (m).
pub const DEFAULT_CG_HEIGHT_M: f64 = 0.5;

impl Default for BodyParams {
    fn default() -> Self {
        Self::of_corner_mass(crate::params::VehicleParams::default().sprung_mass_kg)
    }
}

/// The anti-roll bars (`[anti_roll_bar]`): roll stiffness per axle, as a torque on
/// the body per radian of the axle's roll relative to it (N·m/rad; 0: none, the
/// default). A bar of stiffness k_φ between wheels a track t apart acts as a
/// spring k_φ/t² between them (MODEL.md "Vehicle").
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AntiRollBarParams {
    /// Front bar (N·m/rad).
    pub front_n_m_rad: f64,
    /// Rear bar (N·m/rad).
    pub rear_n_m_rad: f64,
}

/// A vehicle as its parts: which kind, the body, the bars and each corner's own
/// parameters (the top-level tables with that corner's `[corner.*]` overrides
/// applied), in [`VehicleKind::corners`] order. The road, run and solver tables are
/// the vehicle's: every corner's copy holds the same.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleLayout {
    /// Which vehicle.
    pub kind: VehicleKind,
    /// The rigid body.
    pub body: BodyParams,
    /// The anti-roll bars.
    pub anti_roll_bar: AntiRollBarParams,
    /// Each corner with its parameters.
    pub corners: Vec<(CornerPosition, crate::params::Parameters)>,
}

impl VehicleLayout {
    /// Every corner the same (`p`), on the body `body` with no bars.
    pub fn uniform(kind: VehicleKind, body: BodyParams, p: &crate::params::Parameters) -> Self {
        Self {
            kind,
            body,
            anti_roll_bar: AntiRollBarParams::default(),
            corners: kind.corners().iter().map(|&c| (c, *p)).collect(),
        }
    }

    /// The position of a corner relative to the CG (x forward, y left; m; ISO 8855).
    pub fn corner_xy_m(&self, position: CornerPosition) -> (f64, f64) {
        let b = &self.body;
        let x = match position.axle() {
            Axle::Front => b.cg_to_front_axle_m,
            Axle::Rear => -b.cg_to_rear_axle_m,
        };
        let x = if matches!(
            position,
            CornerPosition::Single | CornerPosition::Left | CornerPosition::Right
        ) {
            0.0
        } else {
            x
        };
        let half_track = match position.axle() {
            Axle::Front => b.track_front_m / 2.0,
            Axle::Rear => b.track_rear_m / 2.0,
        };
        let y = match position.side() {
            Side::Left => half_track,
            Side::Right => -half_track,
            Side::Centre => 0.0,
        };
        (x, y)
    }
}

/// A mechanical coordinate of a vehicle model, for naming its modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coordinate {
    /// Body heave at the CG (m, up).
    Heave,
    /// Body pitch (rad, nose down positive: ISO 8855, y to the left).
    Pitch,
    /// Body roll (rad, left side up positive: ISO 8855, x forward).
    Roll,
    /// A wheel's vertical displacement (m, up).
    Wheel(CornerPosition),
}

// The names of corner scopes and tables (`[corner.<scope>.<table>]`), here with the
// vehicle's vocabulary so that both the config reader (`corner`) and the dotted keys
// (`dotted`) take them from below.

/// The tables a corner may override whole or key by key.
pub const CORNER_TABLES: [&str; 10] = [
    "air_spring",
    "orifice",
    "control",
    "pipe",
    "gas",
    "iso6358",
    "stops",
    "valve",
    "levelling",
    "spring_table",
];

/// The keys of `[vehicle]` that are a corner's (its wheel and its spring's loss);
/// the others (the kind, the sprung mass, gravity, the load step) are the vehicle's.
pub const CORNER_VEHICLE_KEYS: [&str; 5] = [
    "tire_mass_kg",
    "tire_frequency_rad_s",
    "tire_damping_ratio",
    "spring_damping_n_s_m",
    "tire_contact",
];

/// Every scope name `[corner.<scope>.*]` takes (which ones a vehicle has:
/// `corner::scopes_of`).
pub const SCOPES: [&str; 8] = [
    "front",
    "rear",
    "left",
    "right",
    "front_left",
    "front_right",
    "rear_left",
    "rear_right",
];

/// Whether `section.field` may be overridden per corner.
pub fn is_corner_key(section: &str, field: &str) -> bool {
    CORNER_TABLES.contains(&section)
        || (section == "vehicle" && CORNER_VEHICLE_KEYS.contains(&field))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_body_is_four_uncoupled_thesis_corners() {
        let b = BodyParams::default();
        let m = crate::params::VehicleParams::default().sprung_mass_kg;
        assert_eq!(b.mass_kg, 4.0 * m);
        // The uncoupling conditions of MODEL.md "Vehicle".
        assert_eq!(
            b.pitch_inertia_kg_m2,
            b.mass_kg * b.cg_to_front_axle_m * b.cg_to_rear_axle_m
        );
        assert_eq!(
            b.roll_inertia_kg_m2,
            b.mass_kg * (b.track_front_m / 2.0).powi(2)
        );
    }

    #[test]
    fn corners_know_their_axle_and_side() {
        assert_eq!(VehicleKind::Full.corners().len(), 4);
        assert_eq!(CornerPosition::RearLeft.axle(), Axle::Rear);
        assert_eq!(CornerPosition::RearLeft.side(), Side::Left);
        assert_eq!(CornerPosition::Left.axle(), Axle::Front);
        assert_eq!(CornerPosition::Front.side(), Side::Centre);
    }

    #[test]
    fn corners_sit_where_iso_8855_puts_them() {
        let v = VehicleLayout::uniform(
            VehicleKind::Full,
            BodyParams::default(),
            &crate::params::Parameters::thesis(),
        );
        let (a, b, t) = (1.25, 1.25, 1.5);
        assert_eq!(v.corner_xy_m(CornerPosition::FrontLeft), (a, t / 2.0));
        assert_eq!(v.corner_xy_m(CornerPosition::RearRight), (-b, -t / 2.0));
        assert_eq!(v.corner_xy_m(CornerPosition::Left), (0.0, t / 2.0));
        assert_eq!(v.corner_xy_m(CornerPosition::Rear), (-b, 0.0));
    }
}
