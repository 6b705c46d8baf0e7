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
//! `height_mm` instead of `height_m` works too; distances must increase. The
//! road written by [`write_road`] has the columns
//! `time_s,distance_m,height_m,velocity_m_s` (velocity: the road's vertical rate
//! under the tire, `ż = v dz/dx`).

use std::path::Path;

use crate::error::{DataError, Error};
use crate::excitation::bounds::{MAX_ROAD_HEIGHT_M, MAX_ROAD_SLOPE};
use crate::excitation::{AnyTerrain, Profile, Terrain};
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

/// The columns a profile needs, for messages.
pub const PROFILE_COLUMNS: &str = "distance_m, height_m|height_mm";

/// The columns of a written road.
pub const ROAD_COLUMNS: [&str; 4] = ["time_s", "distance_m", "height_m", "velocity_m_s"];

/// Parses a profile CSV (see the module documentation).
pub fn parse_profile(text: &str) -> Result<Profile, DataError> {
    let table = Table::parse(text, PROFILE_COLUMNS)?;
    let x_col = table.column(&DISTANCE)?;
    let z_col = table.column(&HEIGHT)?;
    let (mut x, mut z) = (Vec::new(), Vec::new());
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
        let h = number(row, *line, cells, &z_col)?;
        if h.abs() > MAX_ROAD_HEIGHT_M {
            return Err(bad_cell(
                row,
                *line,
                &z_col,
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
                    &z_col,
                    cells[z_col.index].as_str(),
                    &format!("rises {slope:.3e} m per m from the row before ({z0} m at {x0} m); at most {MAX_ROAD_SLOPE:e} (1 m over 1 mm; steeper is a step: use the step road)"),
                ));
            }
        }
        x.push(d);
        z.push(h);
    }
    Profile::new(x, z).map_err(|e| DataError::Malformed {
        line: 0,
        message: e.to_string(),
    })
}

/// The terrain of `params`, reading its profile file if it names one (relative
/// paths from the working directory).
pub fn load_terrain(params: &Parameters) -> Result<AnyTerrain, Error> {
    let profile = match params.terrain.kind {
        TerrainKind::Profile => Some(read_profile(Path::new(
            params.terrain.profile_file.as_str(),
        ))?),
        _ => None,
    };
    Ok(AnyTerrain::with_profile(params, profile.as_ref())?)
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
}
