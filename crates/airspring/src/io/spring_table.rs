//! A spring-characteristics CSV (MODEL.md "Spring characteristics"): a header
//! `height_m,volume_m3,effective_area_m2`, then one height a row.

use crate::error::DataError;
use crate::io::table::{number, ColumnSpec, Table};
use crate::physics::spring_table::{SpringTable, SpringTableRows, MAX_ROWS};

const HEIGHT: ColumnSpec = ColumnSpec {
    quantity: "height",
    names: &[("height_m", 1.0)],
};
const VOLUME: ColumnSpec = ColumnSpec {
    quantity: "volume",
    names: &[("volume_m3", 1.0)],
};
const AREA: ColumnSpec = ColumnSpec {
    quantity: "effective area",
    names: &[("effective_area_m2", 1.0)],
};

/// Parses the CSV text into a table (checks its shape; [`SpringTable::problem`]
/// tells what the physics needs of it).
pub fn parse(text: &str) -> Result<SpringTable, DataError> {
    let table = Table::parse(text, "height_m,volume_m3,effective_area_m2")?;
    let (h, v, a) = (
        table.column(&HEIGHT)?,
        table.column(&VOLUME)?,
        table.column(&AREA)?,
    );
    let mut rows = SpringTableRows::default();
    for (i, (line, cells)) in table.rows.iter().enumerate() {
        rows.height_m.push(number(i + 1, *line, cells, &h)?);
        rows.volume_m3.push(number(i + 1, *line, cells, &v)?);
        rows.effective_area_m2
            .push(number(i + 1, *line, cells, &a)?);
    }
    if rows.height_m.len() > MAX_ROWS {
        return Err(DataError::Malformed {
            line: table.rows[MAX_ROWS].0,
            message: format!(
                "{} rows; a spring table holds at most {MAX_ROWS}",
                rows.height_m.len()
            ),
        });
    }
    SpringTable::try_from(rows).map_err(|message| DataError::Malformed { line: 1, message })
}
