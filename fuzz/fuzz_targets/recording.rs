//! The bench-recording reader: any text parses or is refused with a typed error;
//! a parsed recording is finite with strictly increasing time, and its free
//! response is analysed or refused with a typed error.
#![no_main]

use airspring::analysis::impulse::analyse_free_response;
use airspring::io::recording::Recording;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Recording::parse(text) {
        Ok(r) => {
            assert!(!r.is_empty());
            assert_eq!(r.time_s.len(), r.sprung_abs_m.len());
            assert_eq!(r.time_s.len(), r.relative_m.len());
            assert!(r.time_s.windows(2).all(|w| w[1] > w[0]));
            assert!(r.time_s.iter().chain(&r.sprung_abs_m).all(|v| v.is_finite()));
            let _ = analyse_free_response(&r.time_s, &r.sprung_abs_m, 3);
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});
