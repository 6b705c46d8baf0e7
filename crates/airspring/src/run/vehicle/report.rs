//! What a vehicle run hands out: its rows, and its report per corner and for the
//! body, with what each corner's watch collects on the way.

use crate::measure::{Crossings, Measurement, SpanExtremes, Window};
use crate::params::{CornerPosition, VehicleKind};

/// One corner's part of an output row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerRow {
    /// Which corner.
    pub position: CornerPosition,
    /// The body point's displacement over the corner (m, up).
    pub body_displacement_m: f64,
    /// The wheel's displacement (m, up).
    pub wheel_displacement_m: f64,
    /// Suspension travel h − h_d (m, extension +).
    pub travel_m: f64,
    /// The road's push on the tire, static load included (N).
    pub tire_force_n: f64,
    /// Absolute spring pressure (Pa).
    pub spring_pressure_pa: f64,
    /// Absolute accumulator pressure (Pa).
    pub accumulator_pressure_pa: f64,
    /// Mass flow into the spring (kg/s).
    pub mass_flow_kg_s: f64,
    /// The orifice's opening (diameter, m; 0 closed).
    pub opening_m: f64,
}

impl Default for CornerRow {
    fn default() -> Self {
        Self {
            position: CornerPosition::Single,
            body_displacement_m: 0.0,
            wheel_displacement_m: 0.0,
            travel_m: 0.0,
            tire_force_n: 0.0,
            spring_pressure_pa: 0.0,
            accumulator_pressure_pa: 0.0,
            mass_flow_kg_s: 0.0,
            opening_m: 0.0,
        }
    }
}

/// One output row of a vehicle run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleRow {
    /// Time (s).
    pub t_s: f64,
    /// Body heave at the CG (m, up).
    pub heave_m: f64,
    /// Body pitch (rad, nose down +).
    pub pitch_rad: f64,
    /// Body roll (rad, left up +).
    pub roll_rad: f64,
    /// Heave acceleration (m/s²).
    pub heave_acceleration_m_s2: f64,
    /// Pitch acceleration (rad/s²).
    pub pitch_acceleration_rad_s2: f64,
    /// Roll acceleration (rad/s²).
    pub roll_acceleration_rad_s2: f64,
    /// The corners, the first `corner_count` in use.
    pub corners: [CornerRow; crate::model::vehicle::MAX_CORNERS],
    /// How many corners the vehicle has.
    pub corner_count: usize,
}

impl VehicleRow {
    /// The corners in use.
    pub fn corners(&self) -> &[CornerRow] {
        &self.corners[..self.corner_count]
    }
}

/// Takes a vehicle run's output rows.
pub trait VehicleRecorder {
    /// Takes one row.
    fn record(&mut self, row: &VehicleRow);
}

/// Keeps no rows.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoVehicleRecording;

impl VehicleRecorder for NoVehicleRecording {
    fn record(&mut self, _row: &VehicleRow) {}
}

impl VehicleRecorder for Vec<VehicleRow> {
    fn record(&mut self, row: &VehicleRow) {
        self.push(*row);
    }
}

/// What a run found at one corner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerReport {
    /// Which corner.
    pub position: CornerPosition,
    /// On a periodic input: the body point's range over the wheel's (the quarter
    /// car's transmissibility, [`Measurement`]), from the settle time to the end,
    /// extremes located at the roots of the velocities on the dense output.
    pub measurement: Option<Measurement>,
    /// On a sine road: the body point's amplitude over the road's.
    pub body_over_road: Option<f64>,
    /// Least travel h − h_d seen (m; at the output rows and step ends).
    pub travel_min_m: f64,
    /// Largest travel (m).
    pub travel_max_m: f64,
    /// Least tire load (N; at the output rows and step ends).
    pub tire_force_min_n: f64,
    /// Largest tire load (N).
    pub tire_force_max_n: f64,
    /// Whether the tire load went below 0 (the road would have had to pull).
    pub lift_off: bool,
    /// Relative change of the corner's air from the gas law, largest seen.
    pub air_mass_drift_rel: f64,
    /// The first step end at which the spring lay outside its stroke.
    pub stroke_exceeded_at_s: Option<f64>,
    /// Located switches of its law.
    pub law_switches: u64,
    /// Located touches and releases of its stops.
    pub stop_events: u64,
}

/// What a run found of the body.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyReport {
    /// Heave at the CG, least and largest (m; at the output rows).
    pub heave_range_m: (f64, f64),
    /// Pitch, least and largest (rad).
    pub pitch_range_rad: (f64, f64),
    /// Roll, least and largest (rad).
    pub roll_range_rad: (f64, f64),
    /// RMS heave acceleration from the settle time on (m/s²; output rows).
    pub heave_acceleration_rms_m_s2: f64,
    /// RMS pitch acceleration (rad/s²).
    pub pitch_acceleration_rms_rad_s2: f64,
    /// RMS roll acceleration (rad/s²).
    pub roll_acceleration_rms_rad_s2: f64,
}

/// What a finished vehicle run reports.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleReport {
    /// Which vehicle.
    pub kind: VehicleKind,
    /// Each corner, in the layout's order.
    pub corners: Vec<CornerReport>,
    /// The body.
    pub body: BodyReport,
    /// Accepted steps.
    pub steps: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Time at the end (s).
    pub end_time_s: f64,
    /// The state at the end (its used slots).
    pub final_state: Vec<f64>,
}

impl VehicleReport {
    /// The corner at `position`, if the vehicle has it.
    pub fn corner(&self, position: CornerPosition) -> Option<&CornerReport> {
        self.corners.iter().find(|c| c.position == position)
    }
}

/// What the driver collects at one corner along the run.
#[derive(Debug, Clone, Copy)]
pub(super) struct CornerWatch {
    pub settled: SpanExtremes,
    pub crossings: [Crossings; 2],
    pub travel: (f64, f64),
    pub tire: (f64, f64),
    pub air_drift_rel: f64,
    pub stroke_exceeded_at_s: Option<f64>,
    pub law_switches: u64,
    pub stop_events: u64,
}

impl CornerWatch {
    pub fn new(settle_from_s: f64) -> Self {
        Self {
            settled: SpanExtremes::new(settle_from_s),
            crossings: [Crossings::default(); 2],
            travel: (f64::INFINITY, f64::NEG_INFINITY),
            tire: (f64::INFINITY, f64::NEG_INFINITY),
            air_drift_rel: 0.0,
            stroke_exceeded_at_s: None,
            law_switches: 0,
            stop_events: 0,
        }
    }

    pub fn observe(&mut self, travel_m: f64, tire_force_n: f64) {
        self.travel = (self.travel.0.min(travel_m), self.travel.1.max(travel_m));
        self.tire = (self.tire.0.min(tire_force_n), self.tire.1.max(tire_force_n));
    }

    pub fn observe_drift(&mut self, drift: f64) {
        if drift.abs() > self.air_drift_rel.abs() {
            self.air_drift_rel = drift;
        }
    }

    /// The measurement over the settled span, as the quarter car's adaptive run
    /// takes it when its response does not settle into a cycle before the end.
    fn measurement(&self) -> Option<Measurement> {
        let (rs, rt) = self.settled.ranges_m()?;
        let t = if rt > 0.0 { rs / rt } else { 0.0 };
        Some(Measurement {
            transmissibility: t,
            transmissibility_maxmin: t,
            tran1: t,
            tran2: t,
            sprung_response_hz: self.crossings[0].frequency_hz(),
            tire_response_hz: self.crossings[1].frequency_hz(),
            sprung_amplitude_m: rs / 2.0,
            tire_amplitude_m: rt / 2.0,
            window: Window::SettleToEnd,
        })
    }

    pub fn report(
        &self,
        position: CornerPosition,
        periodic: bool,
        road_amplitude_m: Option<f64>,
    ) -> CornerReport {
        let measurement = self.measurement().filter(|_| periodic);
        let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
        CornerReport {
            position,
            measurement,
            body_over_road: measurement
                .zip(road_amplitude_m)
                .and_then(|(m, a)| m.body_over_road(a)),
            travel_min_m: finite(self.travel.0),
            travel_max_m: finite(self.travel.1),
            tire_force_min_n: finite(self.tire.0),
            tire_force_max_n: finite(self.tire.1),
            lift_off: self.tire.0 < 0.0,
            air_mass_drift_rel: self.air_drift_rel,
            stroke_exceeded_at_s: self.stroke_exceeded_at_s,
            law_switches: self.law_switches,
            stop_events: self.stop_events,
        }
    }
}

/// What the driver collects of the body at the output rows.
#[derive(Debug, Clone, Copy)]
pub(super) struct BodyWatch {
    pub settle_from_s: f64,
    pub ranges: [(f64, f64); 3],
    pub squares: [f64; 3],
    pub rows: u64,
}

impl BodyWatch {
    pub fn new(settle_from_s: f64) -> Self {
        Self {
            settle_from_s,
            ranges: [(f64::INFINITY, f64::NEG_INFINITY); 3],
            squares: [0.0; 3],
            rows: 0,
        }
    }

    pub fn observe(&mut self, row: &VehicleRow) {
        let at = [row.heave_m, row.pitch_rad, row.roll_rad];
        let acc = [
            row.heave_acceleration_m_s2,
            row.pitch_acceleration_rad_s2,
            row.roll_acceleration_rad_s2,
        ];
        for (r, v) in self.ranges.iter_mut().zip(at) {
            *r = (r.0.min(v), r.1.max(v));
        }
        if row.t_s >= self.settle_from_s {
            for (s, a) in self.squares.iter_mut().zip(acc) {
                *s += a * a;
            }
            self.rows += 1;
        }
    }

    pub fn report(&self) -> BodyReport {
        let range = |r: (f64, f64)| if r.0.is_finite() { r } else { (0.0, 0.0) };
        let rms = |s: f64| {
            if self.rows > 0 {
                (s / self.rows as f64).sqrt()
            } else {
                0.0
            }
        };
        BodyReport {
            heave_range_m: range(self.ranges[0]),
            pitch_range_rad: range(self.ranges[1]),
            roll_range_rad: range(self.ranges[2]),
            heave_acceleration_rms_m_s2: rms(self.squares[0]),
            pitch_acceleration_rms_rad_s2: rms(self.squares[1]),
            roll_acceleration_rms_rad_s2: rms(self.squares[2]),
        }
    }
}
