//! `airspring optimize` on the knife edge of issue 19: law 2 with the orifice varied
//! over 0.1–0.95 in. The search's best, 0.695015 in, is a sliver on the low side of
//! a jump: at 46.85 rad/s law 2 has two responses (a periodic one, T 0.070, and one
//! where the body drifts, T 1.23), and which one a run from rest lands on flips with
//! the orifice 1e-7 in away. The study must say so: the jump located, a robust best
//! away from it, a warning, and the ambiguous frequency named.

use serde_json::Value;

mod common;
use common::airspring;

/// The command, as it writes it.
const KNIFE_EDGE: [&str; 8] = [
    "optimize",
    "--law",
    "approach",
    "--vary",
    "orifice_in=0.1:0.95",
    "--objective",
    "mean-transmissibility",
    "--json",
];

#[test]
fn the_knife_edge_is_located_and_the_robust_best_steps_off_it() {
    let out = airspring().args(KNIFE_EDGE).assert().success();
    let out = out.get_output();
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    let range = 0.95 - 0.1;
    let best = v["best"]["orifice_in"].as_f64().unwrap();
    assert!((best - 0.695).abs() < 1e-3, "the issue's best: {v}");

    // A jump of more than 1% localised below 1e-3 of the range, at the best.
    let jumps = v["discontinuities"].as_array().unwrap();
    let at_best: Vec<&Value> = jumps
        .iter()
        .filter(|d| {
            d["variable"] == "orifice_in" && (d["at"].as_f64().unwrap() - best).abs() < 1e-3 * range
        })
        .collect();
    assert!(!at_best.is_empty(), "no jump at the best {best}: {jumps:?}");
    let objective = v["objective"].as_f64().unwrap();
    assert!(
        at_best
            .iter()
            .any(|d| d["jump"].as_f64().unwrap().abs() > 0.01 * objective),
        "{at_best:?}"
    );

    // The robust best lies off the edge (farther than the radius), and its worst
    // case within ±2% is below the knife edge's.
    let radius = v["robust_radius"].as_f64().unwrap();
    assert_eq!(radius, 0.02);
    let rb = &v["robust_best"];
    let x = rb["at"]["orifice_in"].as_f64().unwrap();
    assert!((x - best).abs() > radius * range, "robust best {x}");
    let worst_rb = rb["worst_objective"].as_f64().unwrap();
    let worst_best = v["worst_objective"].as_f64().unwrap();
    assert!(
        worst_rb < worst_best,
        "{rb} against the best's {worst_best}"
    );
    assert!(rb["objective"].as_f64().unwrap() <= worst_rb);

    // The designer is told, on stderr.
    assert!(
        stderr.contains("warning: the best design sits next to") && stderr.contains("jump"),
        "{stderr}"
    );

    // Responses that are not unique: at the best (the low band does not settle),
    // and 46.85 rad/s (the band's grid point 46.852) among those within the radius.
    assert!(v["ambiguous_frequencies"].as_u64().unwrap() >= 1, "{v}");
    let near = v["ambiguous_near_best"]["omegas_rad_s"].as_array().unwrap();
    assert!(
        near.iter()
            .any(|w| (w.as_f64().unwrap() - 46.85).abs() < 0.01),
        "{near:?}"
    );
    assert!(stderr.contains("46.8521"), "{stderr}");
    assert!(
        v["ambiguous_near_best"]["frequencies"].as_u64().unwrap()
            >= v["ambiguous_frequencies"].as_u64().unwrap()
    );
}
