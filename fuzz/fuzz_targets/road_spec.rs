//! The road SPEC grammar (`--road SPEC`, `airspring road SPEC`): any text applies to
//! the thesis's terrain or is refused with a typed error; an applied SPEC validates
//! or is refused, and a valid one builds a terrain whose height and rate are finite
//! over the road (NaN or inf would reach the CSV and the model).
#![no_main]

use airspring::excitation::{AnyTerrain, Profile, Terrain};
use airspring::io::road_spec::apply;
use airspring::params::TerrainKind;
use airspring::Parameters;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(spec) = std::str::from_utf8(data) else {
        return;
    };
    let mut p = Parameters::thesis();
    if let Err(e) = apply(spec, &mut p.terrain) {
        let _ = e.to_string();
        return;
    }
    if let Err(e) = p.validate() {
        let _ = e.to_string();
        return;
    }
    // The SPEC only names a profile's file: a small one stands in for it, so the
    // interpolation the SPEC chose is what gets evaluated.
    let profile =
        Profile::new(vec![0.0, 1.0, 3.0], vec![0.0, 0.01, -0.02]).expect("a valid profile");
    let terrain = match AnyTerrain::with_profile(&p, Some(&profile)) {
        Ok(t) => t,
        Err(e) => {
            let _ = e.to_string();
            return;
        }
    };
    let t = &p.terrain;
    // The run lengths `airspring road` chooses, so the samples cover the road written.
    let duration_s = match t.kind {
        TerrainKind::Chirp => t.sweep_duration_s,
        TerrainKind::Bump => (t.start_distance_m + t.bump_length_m) * 2.0 / t.speed_m_s,
        TerrainKind::Step => t.start_distance_m * 2.0 / t.speed_m_s,
        _ => t.length_m / t.speed_m_s,
    };
    let mut times: Vec<f64> = (0..=64).map(|k| duration_s * k as f64 / 64.0).collect();
    times.extend([1e-3, 0.5, 1.0, 3.7]);
    if t.kind == TerrainKind::Bump {
        // The crest of the bump.
        times.push((t.start_distance_m + 0.5 * t.bump_length_m) / t.speed_m_s);
    }
    for &time in times.iter().filter(|x| x.is_finite() && **x >= 0.0) {
        for r in [terrain.road(time), terrain.road_left(time)] {
            assert!(
                r.z_m.is_finite() && r.zdot_m_s.is_finite(),
                "{spec:?} at t = {time} s: z = {} m, ż = {} m/s",
                r.z_m,
                r.zdot_m_s
            );
        }
    }
});
