//! The thesis input reader: any text is recognised or not, parsed or refused with
//! a typed error; what parses converts to parameters that validate or are refused.
#![no_main]

use airspring::io::thesis_input::{looks_like_thesis_input, parse};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let _ = looks_like_thesis_input(text);
    match parse(text) {
        Ok(input) => {
            let p = input.to_parameters();
            if let Err(e) = p.validate() {
                assert!(!e.problems.is_empty(), "an empty list of problems");
            }
        }
        Err(e) => {
            assert!(e.line >= 1, "line 0 in {e}");
            let _ = e.to_string();
        }
    }
});
