//! The columns of a ride's frequency response as CSV (`airspring ride
//! --response`). The ride's metrics (`ride --out`) are the library's ride table,
//! [`crate::analysis::road_ride::RIDE_COLUMNS`].

/// The columns of a ride's frequency response (`airspring ride --response`;
/// [`crate::analysis::road_ride::RideResponse`]): one row per configuration, speed
/// and frequency; gains in m/m, phases in degrees, coherence γ² in [0, 1].
pub const RESPONSE_COLUMNS: [&str; 9] = [
    "configuration",
    "speed_m_s",
    "frequency_hz",
    "body_road_gain",
    "body_road_phase_deg",
    "body_road_coherence",
    "body_tire_gain",
    "body_tire_phase_deg",
    "body_tire_coherence",
];
