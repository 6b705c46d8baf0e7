//! The road profile CSV reader (`profile:road.csv`, `[terrain] profile_file`): any
//! text parses or is refused with a typed error; a parsed profile has at least two
//! points, finite, distance strictly increasing, and the road built from it (both
//! interpolations, as the parameters would drive it) has a finite height and rate.
#![no_main]

use airspring::excitation::{AnyTerrain, Terrain};
use airspring::io::road::parse_profile;
use airspring::params::{Interpolation, TerrainKind};
use airspring::Parameters;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let profile = match parse_profile(text) {
        Ok(p) => p,
        Err(e) => {
            let _ = e.to_string();
            return;
        }
    };
    let (x, z) = (profile.distance_m(), profile.height_m());
    assert!(x.len() >= 2);
    assert_eq!(x.len(), z.len());
    assert!(x.iter().chain(z).all(|v| v.is_finite()));
    assert!(x.windows(2).all(|w| w[1] > w[0]));
    for interpolation in [Interpolation::Linear, Interpolation::MonotoneCubic] {
        let mut p = Parameters::thesis();
        p.terrain.kind = TerrainKind::Profile;
        p.terrain.interpolation = interpolation;
        p.terrain.profile_file = airspring::params::FilePath::new("fuzz.csv");
        if p.validate().is_err() {
            return;
        }
        let terrain = match AnyTerrain::with_profile(&p, Some(&profile)) {
            Ok(t) => t,
            Err(e) => {
                let _ = e.to_string();
                continue;
            }
        };
        let v = p.terrain.speed_m_s;
        // At every point (both sides) and between neighbours, bounded work per input.
        let mut times: Vec<f64> = Vec::new();
        for (i, w) in x.windows(2).enumerate().take(256) {
            times.extend([w[0] / v, (0.5 * w[0] + 0.5 * w[1]) / v]);
            if i == 0 {
                times.push(w[0] / v - 1.0);
            }
        }
        times.push(x[x.len() - 1] / v);
        times.push(x[x.len() - 1] / v + 1.0);
        for &t in &times {
            for r in [terrain.road(t), terrain.road_left(t)] {
                assert!(
                    r.z_m.is_finite() && r.zdot_m_s.is_finite(),
                    "{interpolation:?} at t = {t} s: z = {} m, ż = {} m/s",
                    r.z_m,
                    r.zdot_m_s
                );
            }
        }
    }
});
