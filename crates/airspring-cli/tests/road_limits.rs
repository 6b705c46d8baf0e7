//! The real binary on a road whose synthesis would not fit: refused up front
//! (exit 2, the keys and the SPEC named, nothing written), as the fuzz target
//! `road_spec` found (a band to 1183 cycles/m took 3 GB and 27 s before; such a
//! band is now beyond the road's physical band, and a grid too large is refused
//! by its node count).

use predicates::prelude::*;

mod common;
use common::airspring;

#[test]
fn a_band_or_road_too_fine_to_synthesise_is_refused_naming_the_keys() {
    let dir = tempfile::tempdir().unwrap();
    let grid = || {
        predicate::str::contains("terrain.length_m")
            .and(predicate::str::contains("at most 8388608"))
            .and(predicate::str::contains("iso8608:C"))
    };
    let cases: [(&[&str], bool); 3] = [
        (
            &[
                "road",
                "iso8608:C,band=0.10:1183",
                "--speed",
                "20",
                "--interval",
                "1",
                "--out",
                "r.csv",
            ],
            false,
        ),
        (
            &[
                "road",
                "iso8608:C,band=0.1:100",
                "--speed",
                "20",
                "--distance",
                "100000",
                "--out",
                "r.csv",
            ],
            true,
        ),
        (
            &[
                "ride",
                "--road",
                "iso8608:C,band=0.1:100",
                "--speed",
                "20",
                "--distance",
                "100000",
                "--out",
                "r.csv",
            ],
            true,
        ),
    ];
    for (args, too_many_nodes) in cases {
        let a = airspring()
            .current_dir(dir.path())
            .args(args)
            .assert()
            .code(2)
            .stderr(predicate::str::contains("terrain.max_frequency_cycles_m"));
        if too_many_nodes {
            a.stderr(grid());
        }
        assert!(!dir.path().join("r.csv").exists(), "{args:?}");
    }
}
