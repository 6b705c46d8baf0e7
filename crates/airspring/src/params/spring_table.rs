//! Spring characteristics as data (MODEL.md "Spring characteristics"): volume
//! V(h) and effective area A_eff(h) against height, as manufacturers publish
//! them; [`crate::physics::spring_table`] interpolates them.

use serde::{Deserialize, Serialize};

/// The most rows a table holds (the parameters stay a plain `Copy` struct).
pub const MAX_ROWS: usize = 64;

/// A height table of V and A_eff, fixed capacity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SpringTableRows", into = "SpringTableRows")]
pub struct SpringTable {
    len: usize,
    height_m: [f64; MAX_ROWS],
    volume_m3: [f64; MAX_ROWS],
    area_m2: [f64; MAX_ROWS],
}

/// The table as TOML and CSV spell it: three columns of equal length.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct SpringTableRows {
    /// Spring heights (m), increasing.
    pub height_m: Vec<f64>,
    /// Volume at each height (m³).
    pub volume_m3: Vec<f64>,
    /// Effective area at each height (m²): force = gauge pressure × A_eff.
    pub effective_area_m2: Vec<f64>,
}

impl Default for SpringTable {
    fn default() -> Self {
        Self {
            len: 0,
            height_m: [0.0; MAX_ROWS],
            volume_m3: [0.0; MAX_ROWS],
            area_m2: [0.0; MAX_ROWS],
        }
    }
}

impl TryFrom<SpringTableRows> for SpringTable {
    type Error = String;

    fn try_from(r: SpringTableRows) -> Result<Self, String> {
        let n = r.height_m.len();
        if r.volume_m3.len() != n || r.effective_area_m2.len() != n {
            return Err(format!(
                "spring_table: height_m, volume_m3 and effective_area_m2 must have as many values ({}, {}, {})",
                n,
                r.volume_m3.len(),
                r.effective_area_m2.len()
            ));
        }
        if n > MAX_ROWS {
            return Err(format!("spring_table: {n} rows; at most {MAX_ROWS}"));
        }
        let mut t = SpringTable {
            len: n,
            ..SpringTable::default()
        };
        t.height_m[..n].copy_from_slice(&r.height_m);
        t.volume_m3[..n].copy_from_slice(&r.volume_m3);
        t.area_m2[..n].copy_from_slice(&r.effective_area_m2);
        Ok(t)
    }
}

impl From<SpringTable> for SpringTableRows {
    fn from(t: SpringTable) -> Self {
        Self {
            height_m: t.heights().to_vec(),
            volume_m3: t.volumes().to_vec(),
            effective_area_m2: t.areas().to_vec(),
        }
    }
}

impl SpringTable {
    /// Rows in use (0: no table, the linear volume law).
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is no table.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The heights (m).
    pub fn heights(&self) -> &[f64] {
        &self.height_m[..self.len]
    }

    /// The volumes (m³).
    pub fn volumes(&self) -> &[f64] {
        &self.volume_m3[..self.len]
    }

    /// The effective areas (m²).
    pub fn areas(&self) -> &[f64] {
        &self.area_m2[..self.len]
    }

    /// What is wrong with the table, if anything: `(column, row, value, requirement)`.
    pub fn problem(&self) -> Option<(&'static str, usize, f64, String)> {
        if self.len < 3 {
            return Some((
                "height_m",
                self.len,
                self.len as f64,
                format!("the table has {} rows; it needs at least 3", self.len),
            ));
        }
        for (col, vals) in [
            ("height_m", self.heights()),
            ("volume_m3", self.volumes()),
            ("effective_area_m2", self.areas()),
        ] {
            if let Some(i) = vals.iter().position(|v| !v.is_finite()) {
                return Some((col, i, vals[i], "must be a finite number".into()));
            }
        }
        for (col, vals) in [("height_m", self.heights()), ("volume_m3", self.volumes())] {
            if let Some(i) = (1..self.len).find(|&i| vals[i] <= vals[i - 1]) {
                return Some((
                    col,
                    i,
                    vals[i],
                    format!(
                        "must increase with height (row {i}: {} after {}); the table must be monotone",
                        vals[i],
                        vals[i - 1]
                    ),
                ));
            }
        }
        if let Some(i) = self.volumes().iter().position(|v| *v <= 0.0) {
            return Some(("volume_m3", i, self.volume_m3[i], "must be > 0".into()));
        }
        if let Some(i) = self.areas().iter().position(|v| *v <= 0.0) {
            return Some((
                "effective_area_m2",
                i,
                self.area_m2[i],
                "must be > 0 (a negative or zero area)".into(),
            ));
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_names_what_is_wrong() {
        let t = |h: Vec<f64>, v: Vec<f64>, a: Vec<f64>| {
            SpringTable::try_from(SpringTableRows {
                height_m: h,
                volume_m3: v,
                effective_area_m2: a,
            })
            .unwrap()
        };
        assert!(
            t(vec![0.1, 0.2, 0.3], vec![1e-3, 2e-3, 3e-3], vec![0.01; 3])
                .problem()
                .is_none()
        );
        assert_eq!(
            t(vec![0.1, 0.2], vec![1e-3, 2e-3], vec![0.01; 2])
                .problem()
                .unwrap()
                .0,
            "height_m"
        );
        assert_eq!(
            t(vec![0.1, 0.2, 0.3], vec![1e-3, 3e-3, 2e-3], vec![0.01; 3])
                .problem()
                .unwrap()
                .0,
            "volume_m3"
        );
        assert_eq!(
            t(
                vec![0.1, 0.2, 0.3],
                vec![1e-3, 2e-3, 3e-3],
                vec![0.01, -0.01, 0.01]
            )
            .problem()
            .unwrap()
            .0,
            "effective_area_m2"
        );
        assert!(SpringTable::try_from(SpringTableRows {
            height_m: vec![0.1],
            volume_m3: vec![],
            effective_area_m2: vec![]
        })
        .is_err());
    }
}
