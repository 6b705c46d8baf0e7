//! Inputs the fuzz targets (fuzz/README.md) found, kept as tests: each is refused
//! with a typed error naming the key, before any work is done.

use airspring::io::road_spec::apply;
use airspring::Parameters;

/// `road_spec`: a band to 1183 cycles/m on the default 2 km road asked for a
/// synthesis grid of 2^26 nodes (3 GB, 27 s; the fuzzer's out-of-memory); the
/// band to 166 cycles/m (its slow unit) 2^23 nodes, at the limit. Finite values
/// whose product overflows (`length_m = 1e300`) are refused as well.
#[test]
fn an_iso8608_band_whose_grid_would_not_fit_is_refused_before_it_is_made() {
    for (spec, length_m) in [
        ("iso8608:C,band=0.10:1183", None),
        ("iso8608:C,band=0.011:1e200", Some(1e200)),
        ("iso8608:C", Some(1e300)),
    ] {
        let mut p = Parameters::thesis();
        apply(spec, &mut p.terrain).unwrap();
        if let Some(l) = length_m {
            p.terrain.length_m = l;
        }
        let e = p.validate().unwrap_err().to_string();
        assert!(
            e.contains("terrain.length_m") && e.contains("nodes") && e.contains("at most 8388608"),
            "{spec}: {e}"
        );
    }
    // The slow unit is within the limit (so is a 100 km road in the standard band).
    for (spec, length_m) in [("iso8608:C,band=0.1:0166", 2000.0), ("iso8608:C", 1e5)] {
        let mut p = Parameters::thesis();
        apply(spec, &mut p.terrain).unwrap();
        p.terrain.length_m = length_m;
        p.validate().unwrap();
    }
}
