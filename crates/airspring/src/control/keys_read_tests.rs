//! Each law's `KEYS_READ` names real keys, and what the optimiser and the CLI
//! hard-coded before it (the cut-off for the cut-off law, the weight for the hybrid,
//! the comparators' memory for every switching law).

use super::keys_read;
use crate::params::registry::spec;
use crate::params::LawKind;

#[test]
fn every_law_reads_real_keys_and_its_own_options() {
    let memory = [
        "control.hysteresis_m",
        "control.hysteresis_m_s",
        "control.min_dwell_s",
    ];
    for &law in LawKind::ALL {
        let keys = keys_read(law);
        for k in keys {
            assert!(spec(k).is_some(), "{law}: {k} is no key");
        }
        assert!(keys.contains(&"orifice.open_diameter_m"), "{law}");
        for m in memory {
            assert_eq!(keys.contains(&m), law != LawKind::Passive, "{law}: {m}");
        }
        let own =
            |key: &str, only: LawKind| assert_eq!(keys.contains(&key), law == only, "{law}: {key}");
        own("control.cutoff_rad_s", LawKind::ApproachCutoff);
        own("control.cutoff_source", LawKind::ApproachCutoff);
        own("control.hybrid_weight", LawKind::HybridHook);
        own("control.accel_filter_rad_s", LawKind::ApproachAccel);
    }
}
