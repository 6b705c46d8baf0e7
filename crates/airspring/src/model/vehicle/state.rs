//! The vehicle's state vector: the body's six slots, then each corner's wheel (two)
//! and its air slots, in the layout's corner order.

/// Slots in a vehicle's state: four corners on the air network with every element
/// (air, gas temperatures, a pipe's column, a filter) need 6 + 4 · (2 + 7) = 42;
/// the rest is room for elements shared between corners (interconnected air).
pub const VEHICLE_CAPACITY: usize = 64;

/// What the vehicle's integrator advances.
pub type VehicleVector = [f64; VEHICLE_CAPACITY];

/// Body heave at the CG (m, up).
pub const HEAVE: usize = 0;
/// Body pitch (rad, nose down +).
pub const PITCH: usize = 1;
/// Body roll (rad, left side up +).
pub const ROLL: usize = 2;
/// Heave rate (m/s).
pub const HEAVE_RATE: usize = 3;
/// Pitch rate (rad/s).
pub const PITCH_RATE: usize = 4;
/// Roll rate (rad/s).
pub const ROLL_RATE: usize = 5;
/// The body's slots.
pub const BODY_DIM: usize = 6;

/// The body's slots' names, for messages.
pub const BODY_NAMES: [&str; BODY_DIM] = [
    "body heave (m)",
    "body pitch (rad)",
    "body roll (rad)",
    "body heave rate (m/s)",
    "body pitch rate (rad/s)",
    "body roll rate (rad/s)",
];
