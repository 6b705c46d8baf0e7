//! The fit-data reader: any text parses or is refused with a typed error; parsed
//! data have finite values.
#![no_main]

use airspring::io::fit_data::{FitData, Observation};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match FitData::parse(text) {
        Ok(d) => {
            for p in &d.points {
                assert!(p.config.orifice_diameter_m.is_finite());
                match p.observation {
                    Observation::Transmissibility { omega_rad_s, value } => {
                        assert!(omega_rad_s.is_finite() && value.is_finite());
                    }
                    Observation::Impulse { velocity_m_s, .. } => {
                        assert!(velocity_m_s.is_finite());
                    }
                }
            }
            let _ = d.configurations();
            let _ = d.values();
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});
