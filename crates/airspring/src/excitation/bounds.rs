//! The physical range of every road input's settings, checked with the rest of a
//! parameter set ([`crate::Parameters::validate`]) so that no road writes or feeds
//! the model an infinite height or rate: every bound is far beyond a road a
//! quarter car rides and far inside what f64 carries through the model.

use crate::limits::MAX_TIME_S;
use crate::params::TerrainParams;

/// The largest road height (m): a sine's or a chirp's amplitude, a bump's or a
/// step's height, a profile's points, an ISO 8608 road's rms. An air spring's
/// stroke is some 0.1–0.3 m and a tire deflects centimetres; a road higher than
/// a few metres is no road a suspension rides (the model has no grade or hill).
pub const MAX_ROAD_HEIGHT_M: f64 = 10.0;

/// The steepest road slope |dz/dx|: a bump's steepest flank (π h/ℓ) and a
/// profile's segments. 1000 is a 1 m rise over 1 mm; steeper is a step, which the
/// `step` road models as one (a point tire meets it as a jump in height).
pub const MAX_ROAD_SLOPE: f64 = 1e3;

/// The fastest vehicle speed (m/s): 540 km/h, above any road vehicle's top speed.
pub const MAX_SPEED_M_S: f64 = 150.0;

/// The largest Gd(n0) (m³): the upper limit of ISO 8608's roughest class H (its
/// centre 262144e-6 m³ × 2; docs/STANDARDS.md: the class limits are the centres
/// ×/÷ 2). Any Gd(n0) > 0 below it is a smoother road, so there is no lower bound.
pub const MAX_GD_N0_M3: f64 = 2.0 * 262_144e-6;

/// The range of the waviness w: ISO 8608 classifies with w = 2, and measured roads
/// lie between about 1.5 and 3.5 (Andrén 2006, Int. J. Vehicle Design 40);
/// w < 0 would make a road rougher at shorter wavelengths without end.
pub const WAVINESS_RANGE: (f64, f64) = (0.0, 5.0);

/// The top of a random road's band (cycles/m): a 1 cm wavelength. Shorter ones are
/// the surface's texture, which a tire's contact patch (~0.1 m) filters out
/// (ISO 13473-1: megatexture ends at 50 mm).
pub const MAX_BAND_CYCLES_M: f64 = 100.0;

/// The lowest chirp frequency (Hz): one period over the longest run
/// ([`MAX_TIME_S`]).
pub const MIN_CHIRP_HZ: f64 = 1.0 / MAX_TIME_S;

/// The highest chirp frequency (Hz): ten times the top of ISO 2631-1's Wk band
/// (100 Hz) and a hundred times a quarter car's fastest mode (tire hop, ~10 Hz).
pub const MAX_CHIRP_HZ: f64 = 1e3;

/// Names every road setting outside its physical range through
/// `bad(key, value, requirement)` (non-finite values are named by the caller).
pub(crate) fn check(t: &TerrainParams, bad: &mut impl FnMut(&'static str, f64, &str)) {
    let height = format!(
        "must lie within ±{MAX_ROAD_HEIGHT_M} m: a road higher than a few metres is no road a suspension rides"
    );
    for (key, value) in [
        ("terrain.amplitude_m", t.amplitude_m),
        ("terrain.height_m", t.height_m),
    ] {
        if value.is_finite() && value.abs() > MAX_ROAD_HEIGHT_M {
            bad(key, value, &height);
        }
    }
    let v = t.speed_m_s;
    if v.is_finite() && v > MAX_SPEED_M_S {
        bad(
            "terrain.speed_m_s",
            v,
            &format!(
                "must be ≤ {MAX_SPEED_M_S} m/s (540 km/h, above any road vehicle's top speed)"
            ),
        );
    }
    let (h, l) = (t.height_m, t.bump_length_m);
    let steepest = std::f64::consts::PI * h.abs() / l;
    if h.abs() <= MAX_ROAD_HEIGHT_M && l > 0.0 && (steepest.is_nan() || steepest > MAX_ROAD_SLOPE) {
        bad(
            "terrain.bump_length_m",
            l,
            &format!(
                "gives a bump of height {h} m a flank of slope π h/ℓ = {steepest:.3e}; at most {MAX_ROAD_SLOPE:e} (a rise of 1 m over 1 mm; steeper is a step: use the step road)"
            ),
        );
    }
    let g = t.gd_n0_m3;
    if g.is_finite() && g > MAX_GD_N0_M3 {
        bad(
            "terrain.gd_n0_m3",
            g,
            &format!("must be ≤ {MAX_GD_N0_M3} m³, the upper limit of ISO 8608's roughest class H"),
        );
    }
    let w = t.waviness;
    let (w_lo, w_hi) = WAVINESS_RANGE;
    if w.is_finite() && !(w_lo..=w_hi).contains(&w) {
        bad(
            "terrain.waviness",
            w,
            &format!("must lie within [{w_lo}, {w_hi}] (ISO 8608 classifies with w = 2; measured roads lie within 1.5–3.5)"),
        );
    }
    let n2 = t.max_frequency_cycles_m;
    if n2.is_finite() && n2 > MAX_BAND_CYCLES_M {
        bad(
            "terrain.max_frequency_cycles_m",
            n2,
            &format!("must be ≤ {MAX_BAND_CYCLES_M} cycles/m (a 1 cm wavelength; shorter ones are texture, which the tire's contact patch filters out)"),
        );
    }
    let n1 = t.min_frequency_cycles_m;
    let in_range = g.is_finite()
        && g <= MAX_GD_N0_M3
        && (w_lo..=w_hi).contains(&w)
        && n1 > 0.0
        && n2 > n1
        && n2 <= MAX_BAND_CYCLES_M;
    if in_range {
        let spec = super::Iso8608Spec {
            gd_n0_m3: t.gd_n0_used_m3(),
            waviness: w,
            band_cycles_m: (n1, n2),
            length_m: t.length_m,
            seed: t.seed,
        };
        let rms = spec.band_variance_m2(n1, n2).sqrt();
        if rms.is_nan() || rms > MAX_ROAD_HEIGHT_M {
            // The setting that strays from the standard's road makes it high.
            let (key, value) = if t.gd_n0_m3 > 0.0 {
                ("terrain.gd_n0_m3", g)
            } else if w != 2.0 {
                ("terrain.waviness", w)
            } else {
                ("terrain.min_frequency_cycles_m", n1)
            };
            bad(
                key,
                value,
                &format!(
                    "gives a random road of rms height sqrt(∫ Gd dn) = {rms:.3e} m over the band {n1}–{n2} cycles/m (Gd(n0) = {:e} m³, w = {w}); at most {MAX_ROAD_HEIGHT_M} m",
                    spec.gd_n0_m3
                ),
            );
        }
    }
    for (key, value) in [
        ("terrain.start_frequency_hz", t.start_frequency_hz),
        ("terrain.end_frequency_hz", t.end_frequency_hz),
    ] {
        if value.is_finite() && value > 0.0 && !(MIN_CHIRP_HZ..=MAX_CHIRP_HZ).contains(&value) {
            bad(
                key,
                value,
                &format!(
                    "must lie within [{MIN_CHIRP_HZ:e}, {MAX_CHIRP_HZ}] Hz: one period over the longest run ({MAX_TIME_S:e} s) up to ten times the top of Wk's band (100 Hz)"
                ),
            );
        }
    }
    let d = t.sweep_duration_s;
    if d.is_finite() && d > MAX_TIME_S {
        bad(
            "terrain.sweep_duration_s",
            d,
            &format!("must be ≤ {MAX_TIME_S:e} s, the latest time a run may reach"),
        );
    }
    grid_check(t, bad);
}

/// The shortest wavelength is resolved along the whole road, on one grid allocated
/// at once: bounded before it is (a band to 1183 cycles/m on 2 km took 3 GB and
/// 27 s), with the node count the synthesis uses ([`super::iso8608::grid_nodes`]).
fn grid_check(t: &TerrainParams, bad: &mut impl FnMut(&'static str, f64, &str)) {
    if t.kind != crate::params::TerrainKind::Iso8608 {
        return;
    }
    let (l, n2) = (t.length_m, t.max_frequency_cycles_m);
    let nodes = super::iso8608::grid_nodes(l, n2);
    let max = crate::limits::MAX_ROAD_GRID_NODES;
    // Finite values whose product overflows to inf are too many as well.
    if l.is_finite() && n2.is_finite() && nodes > max {
        bad(
            "terrain.length_m",
            l,
            &format!(
                "with terrain.max_frequency_cycles_m = {} cycles/m the road's grid needs {nodes:.2e} nodes (16 a wavelength of the band's top); at most {max} (shorten the road or lower the band's top)",
                crate::error::Shown(n2)
            ),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problems(t: &TerrainParams) -> Vec<&'static str> {
        let mut keys = Vec::new();
        check(t, &mut |key, _, _| keys.push(key));
        keys
    }

    #[test]
    fn defaults_and_every_iso_class_are_in_range() {
        assert!(problems(&TerrainParams::default()).is_empty());
        for &class in crate::params::RoadClass::ALL {
            let t = TerrainParams {
                road_class: class,
                ..Default::default()
            };
            assert!(problems(&t).is_empty(), "{class:?}");
        }
    }

    #[test]
    fn the_issues_values_are_named() {
        let d = TerrainParams::default();
        for (t, key) in [
            (
                TerrainParams {
                    amplitude_m: 1e308,
                    ..d
                },
                "terrain.amplitude_m",
            ),
            (
                TerrainParams {
                    end_frequency_hz: 1e308,
                    ..d
                },
                "terrain.end_frequency_hz",
            ),
            (
                TerrainParams {
                    bump_length_m: 0.001,
                    height_m: 1.0,
                    ..d
                },
                "terrain.bump_length_m",
            ),
            (
                TerrainParams {
                    gd_n0_m3: 1e300,
                    ..d
                },
                "terrain.gd_n0_m3",
            ),
            (
                TerrainParams {
                    min_frequency_cycles_m: 1e-9,
                    waviness: 4.0,
                    ..d
                },
                "terrain.waviness",
            ),
            (
                TerrainParams {
                    sweep_duration_s: 1e12,
                    ..d
                },
                "terrain.sweep_duration_s",
            ),
        ] {
            assert_eq!(problems(&t), [key], "{t:?}");
        }
    }
}
