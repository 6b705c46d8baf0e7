//! The real binary on a road whose synthesis would not fit: refused up front
//! (exit 2, the keys and the SPEC named, nothing written), as the fuzz target
//! `road_spec` found (it took 3 GB and 27 s before).

use predicates::prelude::*;

mod common;
use common::airspring;

#[test]
fn a_band_or_road_too_fine_to_synthesise_is_refused_naming_the_keys() {
    let dir = tempfile::tempdir().unwrap();
    for args in [
        &[
            "road",
            "iso8608:C,band=0.10:1183",
            "--speed",
            "20",
            "--interval",
            "1",
            "--out",
            "r.csv",
        ][..],
        &[
            "road",
            "iso8608:C",
            "--speed",
            "20",
            "--distance",
            "1e200",
            "--band",
            "0.011:1e200",
            "--out",
            "r.csv",
        ],
        &[
            "ride",
            "--road",
            "iso8608:C,band=0.10:1183",
            "--speed",
            "20",
            "--distance",
            "2000",
            "--out",
            "r.csv",
        ],
    ] {
        airspring()
            .current_dir(dir.path())
            .args(args)
            .assert()
            .code(2)
            .stderr(
                predicate::str::contains("terrain.length_m")
                    .and(predicate::str::contains("terrain.max_frequency_cycles_m"))
                    .and(predicate::str::contains("at most 8388608"))
                    .and(predicate::str::contains("iso8608:C")),
            );
        assert!(!dir.path().join("r.csv").exists(), "{args:?}");
    }
}
