//! The columns of a ride's metrics as CSV (`airspring ride --out`): one row per
//! configuration and speed, units in every name (ISO 2631-1 comfort, travel, tire
//! load; [`crate::analysis::ride::RideMetrics`]).

/// The columns, in order.
pub const COLUMNS: [&str; 17] = [
    "configuration",
    "speed_m_s",
    "body_accel_rms_m_s2",
    "body_accel_wk_rms_m_s2",
    "vdv_wk_m_s1_75",
    "crest_factor",
    "mtvv_wk_m_s2",
    "travel_rms_m",
    "travel_min_m",
    "travel_max_m",
    "stroke_limit_contacts",
    "tire_force_dynamic_rms_n",
    "tire_load_ratio_rms",
    "liftoff_fraction",
    "duration_s",
    "rhs_evaluations",
    "events",
];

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
