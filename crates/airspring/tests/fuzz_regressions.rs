//! Inputs the fuzz targets (fuzz/README.md) found, kept as tests: each is refused
//! with a typed error naming the key, before any work is done.

use airspring::io::road_spec::apply;
use airspring::Parameters;

/// `road_spec`: a band to 1183 cycles/m on the default 2 km road asked for a
/// synthesis grid of 2^26 nodes (3 GB, 27 s; the fuzzer's out-of-memory). Such a
/// band is now beyond the road's physical band (100 cycles/m, `excitation::bounds`),
/// and a grid too large for the memory limit is refused by its node count naming
/// the length and the band: the finest band on a 100 km road, and finite values
/// whose product overflows (`length_m = 1e300`).
#[test]
fn an_iso8608_band_whose_grid_would_not_fit_is_refused_before_it_is_made() {
    let refused = |spec: &str, length_m: Option<f64>| {
        let mut p = Parameters::thesis();
        apply(spec, &mut p.terrain).unwrap();
        if let Some(l) = length_m {
            p.terrain.length_m = l;
        }
        p.validate().unwrap_err().to_string()
    };
    let e = refused("iso8608:C,band=0.10:1183", None);
    assert!(e.contains("terrain.max_frequency_cycles_m"), "{e}");
    for (spec, length_m) in [
        ("iso8608:C,band=0.1:100", Some(1e5)),
        ("iso8608:C", Some(1e300)),
    ] {
        let e = refused(spec, length_m);
        assert!(
            e.contains("terrain.length_m") && e.contains("nodes") && e.contains("at most 8388608"),
            "{spec}: {e}"
        );
    }
    // The finest band on the default road is within the limit, and so is a 100 km
    // road in the standard band.
    for (spec, length_m) in [("iso8608:C,band=0.1:100", 2000.0), ("iso8608:C", 1e5)] {
        let mut p = Parameters::thesis();
        apply(spec, &mut p.terrain).unwrap();
        p.terrain.length_m = length_m;
        p.validate().unwrap();
    }
}
