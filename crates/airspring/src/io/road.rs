//! Roads at the edges: a measured profile read from CSV, the terrain a parameter
//! set names with its profile loaded, and a road written as the tire sees it.
//!
//! A profile CSV has a header naming its columns with units:
//!
//! ```text
//! distance_m,height_m
//! 0.00,0.0000
//! 0.25,0.0012
//! ```
//!
//! `height_mm` instead of `height_m` works too; distances must increase. A profile
//! of two tracks has `left_height_m,right_height_m` (or `_mm`) in place of
//! `height_m`. The road written by [`write_road`] has the columns
//! `time_s,distance_m,height_m,velocity_m_s` (velocity: the road's vertical rate
//! under the tire, `ż = v dz/dx`); [`write_two_track_road`] writes those when both
//! tracks are one road, else a height and a velocity for each track.

use std::path::Path;

use crate::error::{DataError, Error};
use crate::excitation::bounds::{MAX_ROAD_HEIGHT_M, MAX_ROAD_SLOPE};
use crate::excitation::{
    AnyTerrain, AnyTwoTrack, Profile, RoadInput, Terrain, Track, TwoTrackTerrain,
};
use crate::io::table::{bad_cell, number, ColumnSpec, Table};
use crate::params::{Parameters, TerrainKind};

const DISTANCE: ColumnSpec = ColumnSpec {
    quantity: "distance along the road",
    names: &[("distance_m", 1.0)],
};
const HEIGHT: ColumnSpec = ColumnSpec {
    quantity: "road height",
    names: &[("height_m", 1.0), ("height_mm", 1e-3)],
};
const LEFT_HEIGHT: ColumnSpec = ColumnSpec {
    quantity: "left track's height",
    names: &[("left_height_m", 1.0), ("left_height_mm", 1e-3)],
};
const RIGHT_HEIGHT: ColumnSpec = ColumnSpec {
    quantity: "right track's height",
    names: &[("right_height_m", 1.0), ("right_height_mm", 1e-3)],
};

/// The columns a profile needs, for messages.
pub const PROFILE_COLUMNS: &str =
    "distance_m, height_m|height_mm (or left_height_m and right_height_m for two tracks)";

/// The columns of a written road.
pub const ROAD_COLUMNS: [&str; 4] = ["time_s", "distance_m", "height_m", "velocity_m_s"];

/// The columns of a written road of two tracks.
pub const TWO_TRACK_ROAD_COLUMNS: [&str; 6] = [
    "time_s",
    "distance_m",
    "left_height_m",
    "right_height_m",
    "left_velocity_m_s",
    "right_velocity_m_s",
];

/// Parses a profile CSV (see the module documentation): one `height_m` column
/// gives both tracks, `left_height_m` and `right_height_m` one each.
pub fn parse_profile(text: &str) -> Result<Profile, DataError> {
    let table = Table::parse(text, PROFILE_COLUMNS)?;
    let x_col = table.column(&DISTANCE)?;
    let (left, right) = (table.find(&LEFT_HEIGHT)?, table.find(&RIGHT_HEIGHT)?);
    let z_cols = match (left, right, table.find(&HEIGHT)?) {
        (None, None, _) => vec![table.column(&HEIGHT)?],
        (Some(l), Some(r), None) => vec![l, r],
        (Some(_), Some(_), Some(h)) => {
            return Err(DataError::Malformed {
                line: 1,
                message: format!(
                    "column {}: a profile has one height column for both tracks or left_height_m and right_height_m, not both (header: {})",
                    h.name,
                    table.header_text()
                ),
            })
        }
        (Some(_), None, _) => return Err(table.column(&RIGHT_HEIGHT).unwrap_err()),
        (None, Some(_), _) => return Err(table.column(&LEFT_HEIGHT).unwrap_err()),
    };
    let mut x = Vec::new();
    let mut z: Vec<Vec<f64>> = vec![Vec::new(); z_cols.len()];
    for (i, (line, cells)) in table.rows.iter().enumerate() {
        let row = i + 1;
        let d = number(row, *line, cells, &x_col)?;
        if let Some(&prev) = x.last() {
            if d <= prev {
                return Err(bad_cell(
                    row,
                    *line,
                    &x_col,
                    cells[x_col.index].as_str(),
                    &format!("distance must increase (the row before has {prev} m)"),
                ));
            }
        }
        for (z_col, z) in z_cols.iter().zip(z.iter_mut()) {
            let h = number(row, *line, cells, z_col)?;
            if h.abs() > MAX_ROAD_HEIGHT_M {
                return Err(bad_cell(
                    row,
                    *line,
                    z_col,
                    cells[z_col.index].as_str(),
                    &format!("a road height must lie within ±{MAX_ROAD_HEIGHT_M} m (a road higher than a few metres is no road a suspension rides)"),
                ));
            }
            if let (Some(&x0), Some(&z0)) = (x.last(), z.last()) {
                let slope: f64 = (h - z0) / (d - x0);
                if slope.is_nan() || slope.abs() > MAX_ROAD_SLOPE {
                    return Err(bad_cell(
                        row,
                        *line,
                        z_col,
                        cells[z_col.index].as_str(),
                        &format!("rises {slope:.3e} m per m from the row before ({z0} m at {x0} m); at most {MAX_ROAD_SLOPE:e} (1 m over 1 mm; steeper is a step: use the step road)"),
                    ));
                }
            }
            z.push(h);
        }
        x.push(d);
    }
    let malformed = |e: crate::error::TerrainError| DataError::Malformed {
        line: 0,
        message: e.to_string(),
    };
    let mut z = z.into_iter();
    let left = z.next().unwrap_or_default();
    match z.next() {
        Some(right) => Profile::two_track(x, left, right).map_err(malformed),
        None => Profile::new(x, left).map_err(malformed),
    }
}

/// The terrain of `params`, reading its profile file if it names one (relative
/// paths from the working directory).
pub fn load_terrain(params: &Parameters) -> Result<AnyTerrain, Error> {
    let profile = named_profile(params)?;
    Ok(AnyTerrain::with_profile(params, profile.as_ref())?)
}

/// The profile `params` names, read, if its road is one.
fn named_profile(params: &Parameters) -> Result<Option<Profile>, Error> {
    Ok(match params.terrain.kind {
        TerrainKind::Profile => Some(read_profile(Path::new(
            params.terrain.profile_file.as_str(),
        ))?),
        _ => None,
    })
}

/// The two-track road of `params`, its tracks `track_m` apart, reading its
/// profile file if it names one.
pub fn load_two_track(params: &Parameters, track_m: f64) -> Result<AnyTwoTrack, Error> {
    let profile = named_profile(params)?;
    Ok(AnyTwoTrack::with_profile(
        params,
        profile.as_ref(),
        track_m,
    )?)
}

/// Reads a profile file.
pub fn read_profile(path: &Path) -> Result<Profile, Error> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_profile(&text).map_err(|e| Error::Data(format!("profile {}: {e}", path.display())))
}

/// Writes the road as the tire sees it, every `interval_s` from 0 to `duration_s`:
/// `time_s,distance_m,height_m,velocity_m_s` (distance `v t`; 0 for inputs in time).
pub fn write_road(
    terrain: &AnyTerrain,
    duration_s: f64,
    interval_s: f64,
    out: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(ROAD_COLUMNS)?;
    let v = terrain.speed_m_s().unwrap_or(0.0);
    let n = (duration_s / interval_s).round() as u64;
    for k in 0..=n {
        let t = k as f64 * interval_s;
        let r = terrain.road(t);
        w.write_record([
            t.to_string(),
            (v * t).to_string(),
            r.z_m.to_string(),
            r.zdot_m_s.to_string(),
        ])?;
    }
    w.flush()
}

/// Writes a two-track road as the tires see it, every `interval_s` from 0 to
/// `duration_s`: the single-track columns ([`write_road`]) when both tracks are
/// the same road, else `time_s,distance_m,left_height_m,right_height_m,
/// left_velocity_m_s,right_velocity_m_s`.
pub fn write_two_track_road(
    road: &AnyTwoTrack,
    duration_s: f64,
    interval_s: f64,
    out: &mut dyn std::io::Write,
) -> std::io::Result<()> {
    if road.is_identical() {
        return write_road(road.road_of(Track::Left), duration_s, interval_s, out);
    }
    let mut w = csv::Writer::from_writer(out);
    w.write_record(TWO_TRACK_ROAD_COLUMNS)?;
    let v = road.speed_m_s().unwrap_or(0.0);
    let n = (duration_s / interval_s).round() as u64;
    for k in 0..=n {
        let t = k as f64 * interval_s;
        let (l, r) = (road.track(Track::Left, t), road.track(Track::Right, t));
        // + 0.0: a twist's right track at t = 0 is −0, written as 0.
        let (l, r) = (
            RoadInput {
                z_m: l.z_m + 0.0,
                zdot_m_s: l.zdot_m_s + 0.0,
            },
            RoadInput {
                z_m: r.z_m + 0.0,
                zdot_m_s: r.zdot_m_s + 0.0,
            },
        );
        w.write_record([
            t.to_string(),
            (v * t).to_string(),
            l.z_m.to_string(),
            r.z_m.to_string(),
            l.zdot_m_s.to_string(),
            r.zdot_m_s.to_string(),
        ])?;
    }
    w.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_profile_in_millimetres_is_read_and_bad_rows_are_named() {
        let p = parse_profile("distance_m,height_mm\n0,0\n1,5\n2,-5\n").unwrap();
        assert_eq!(p.height_m(), &[0.0, 0.005, -0.005]);
        let e = parse_profile("distance_m,height_m\n0,0\n1,0\n1,0\n").unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("row 3") && text.contains("distance must increase"),
            "{text}"
        );
        let e = parse_profile("distance_m,height_m\n0,0\n1,nan\n").unwrap_err();
        assert!(e.to_string().contains("not a finite number"), "{e}");
        let e = parse_profile("distance_m,height_m\n0,0\n1,1e308\n").unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("height_m") && text.contains("±10 m"),
            "{text}"
        );
        let e = parse_profile("distance_m,height_mm\n0,0\n1e-6,5\n").unwrap_err();
        let text = e.to_string();
        assert!(text.contains("row 2") && text.contains("5.000e3"), "{text}");
        let e = parse_profile("distance_m,z\n0,0\n").unwrap_err();
        assert!(e.to_string().contains("height_m|height_mm"), "{e}");
    }

    #[test]
    fn a_profile_of_two_tracks_is_read_and_its_bad_columns_are_named() {
        let p =
            parse_profile("distance_m,left_height_m,right_height_mm\n0,0,0\n1,0.01,-5\n").unwrap();
        assert!(p.has_two_tracks());
        assert_eq!(p.track_height_m(Track::Left), &[0.0, 0.01]);
        assert_eq!(p.track_height_m(Track::Right), &[0.0, -0.005]);
        let one = parse_profile("distance_m,height_m\n0,0\n1,0.01\n").unwrap();
        assert!(!one.has_two_tracks());
        assert_eq!(one.track_height_m(Track::Right), one.height_m());
        for (text, says) in [
            (
                "distance_m,left_height_m\n0,0\n1,0\n",
                "right_height_m|right_height_mm",
            ),
            (
                "distance_m,right_height_m\n0,0\n1,0\n",
                "left_height_m|left_height_mm",
            ),
            (
                "distance_m,height_m,left_height_m,right_height_m\n0,0,0,0\n1,0,0,0\n",
                "not both",
            ),
            (
                "distance_m,left_height_m,right_height_m\n0,0,0\n1,0,x\n",
                "right_height_m",
            ),
        ] {
            let e = parse_profile(text).unwrap_err().to_string();
            assert!(e.contains(says), "{text}: {e}");
        }
    }
}
