//! The TOML config loader: any text parses or is refused with a typed error; what
//! parses validates or is refused, and writes back (`airspring init`'s format) to
//! text that reads as the same parameters.
#![no_main]

use airspring::io::config::{parse, to_commented_toml};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match parse(text) {
        Ok(p) => {
            let _ = p.validate();
            let back = parse(&to_commented_toml(&p)).expect("a written config reads back");
            // Debug prints every float exactly (and NaN as NaN, which `==` would not match).
            assert_eq!(format!("{p:?}"), format!("{back:?}"));
        }
        Err(e) => {
            let _ = e.to_string();
        }
    }
});
