//! Whether the car changes during a run (a load step, the levelling valve adding
//! air): a free decay and a warm-started sweep need one that does not.

use crate::error::ChangingSetting;
use crate::params::Parameters;

/// The first setting of `p` that changes the car during a run, if any: the load
/// step, then the levelling valve.
pub fn changing_setting(p: &Parameters) -> Option<ChangingSetting> {
    if p.vehicle.has_load_step() {
        Some(ChangingSetting {
            key: "vehicle.load_step_kg",
            shown: p.vehicle.load_step_kg.to_string(),
        })
    } else if p.levelling.enabled {
        Some(ChangingSetting {
            key: "levelling.enabled",
            shown: "true".to_string(),
        })
    } else {
        None
    }
}
