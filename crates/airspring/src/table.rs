//! Result tables: named columns, each with its unit, and rows of cells. A result
//! that is a table (a ride's metrics, one row per configuration and speed) is
//! declared once as one, and every front end writes it from there: the CSV
//! ([`ResultTable::write_csv`]), a JSON object a row ([`Cell`] serialises as its
//! number or text), text tables and Python's DataFrames (by column name).

use serde::Serialize;

/// A column: its name (units in the name, as the CSV's header has it), its unit
/// apart, and what it holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Column {
    /// The header name (`body_accel_wk_rms_m_s2`).
    pub name: &'static str,
    /// The unit (`m/s²`; empty for a name or a ratio).
    pub unit: &'static str,
    /// One line on what it is.
    pub doc: &'static str,
}

/// A column (for declaring a table as a `const`).
pub const fn col(name: &'static str, unit: &'static str, doc: &'static str) -> Column {
    Column { name, unit, doc }
}

/// One value of a row.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Cell {
    /// A name or label.
    Text(String),
    /// A number (SI).
    Real(f64),
    /// A count.
    Count(u64),
    /// A yes or no (`true`/`false`).
    Flag(bool),
    /// A number that does not exist (no zero crossing, no spectrum): an empty CSV
    /// cell, JSON's null, NaN in a DataFrame; never NaN in a file.
    Empty,
}

impl Cell {
    /// The cell as the CSV writes it: the number's shortest round-trip text.
    pub fn csv(&self) -> String {
        match self {
            Cell::Text(s) => s.clone(),
            Cell::Real(v) => v.to_string(),
            Cell::Count(n) => n.to_string(),
            Cell::Flag(b) => b.to_string(),
            Cell::Empty => String::new(),
        }
    }

    /// The number in the cell (a count as a number); `None` for text, a flag or
    /// none.
    pub fn number(&self) -> Option<f64> {
        match self {
            Cell::Text(_) | Cell::Flag(_) | Cell::Empty => None,
            Cell::Real(v) => Some(*v),
            Cell::Count(n) => Some(*n as f64),
        }
    }

    /// A number that may not exist: [`Cell::Empty`] for none or a non-finite one.
    pub fn real_or_empty(v: Option<f64>) -> Cell {
        match v {
            Some(v) if v.is_finite() => Cell::Real(v),
            _ => Cell::Empty,
        }
    }
}

/// A column of a table of results of type `R` (one row each) and its cell of one.
pub type ColumnOf<R> = (Column, fn(&R) -> Cell);

/// The names of a table's declared columns, in order.
pub fn names_of<F>(columns: &[(Column, F)]) -> Vec<&'static str> {
    columns.iter().map(|(c, _)| c.name).collect()
}

/// A table of results: columns and rows, every row a cell a column.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultTable {
    /// The columns, in order.
    pub columns: Vec<Column>,
    /// The rows, each as long as `columns`.
    pub rows: Vec<Vec<Cell>>,
}

impl ResultTable {
    /// The table of `rows` in `columns` (each column's cell of each row).
    pub fn of<'a, R: 'a>(columns: &[ColumnOf<R>], rows: impl IntoIterator<Item = &'a R>) -> Self {
        ResultTable {
            columns: columns.iter().map(|(c, _)| *c).collect(),
            rows: rows
                .into_iter()
                .map(|r| columns.iter().map(|(_, f)| f(r)).collect())
                .collect(),
        }
    }

    /// The column names, in order.
    pub fn names(&self) -> Vec<&'static str> {
        self.columns.iter().map(|c| c.name).collect()
    }

    /// The index of the column named `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c.name == name)
    }

    /// Row `row`'s cell in the column named `name`.
    pub fn get(&self, row: usize, name: &str) -> Option<&Cell> {
        self.rows.get(row)?.get(self.index(name)?)
    }

    /// Row `row`'s number in the column named `name` (`None` for text or no such
    /// column).
    pub fn number(&self, row: usize, name: &str) -> Option<f64> {
        self.get(row, name)?.number()
    }

    /// The cells of the column named `name`, top to bottom.
    pub fn column(&self, name: &str) -> Option<Vec<&Cell>> {
        let j = self.index(name)?;
        Some(self.rows.iter().map(|r| &r[j]).collect())
    }

    /// The table as CSV: the names as the header, then a line a row.
    pub fn write_csv(&self, w: &mut dyn std::io::Write) -> std::io::Result<()> {
        let mut out = csv::Writer::from_writer(w);
        out.write_record(self.names())?;
        for row in &self.rows {
            out.write_record(row.iter().map(Cell::csv))?;
        }
        out.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_found_by_name_and_written_as_the_csv_has_them() {
        let t = ResultTable {
            columns: vec![
                Column {
                    name: "label",
                    unit: "",
                    doc: "",
                },
                Column {
                    name: "x_m",
                    unit: "m",
                    doc: "",
                },
                Column {
                    name: "n",
                    unit: "",
                    doc: "",
                },
            ],
            rows: vec![vec![
                Cell::Text("a".into()),
                Cell::Real(0.5),
                Cell::Count(3),
            ]],
        };
        assert_eq!(t.number(0, "x_m"), Some(0.5));
        assert_eq!(t.number(0, "n"), Some(3.0));
        assert_eq!(t.number(0, "label"), None);
        let mut out = Vec::new();
        t.write_csv(&mut out).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), "label,x_m,n\na,0.5,3\n");
        assert_eq!(serde_json::to_string(&t.rows[0]).unwrap(), r#"["a",0.5,3]"#);
    }

    #[test]
    fn a_missing_number_is_an_empty_cell_and_null_never_nan() {
        let cells = [
            Cell::real_or_empty(None),
            Cell::real_or_empty(Some(f64::NAN)),
            Cell::real_or_empty(Some(2.0)),
            Cell::Flag(true),
        ];
        let csv: Vec<String> = cells.iter().map(Cell::csv).collect();
        assert_eq!(csv, ["", "", "2", "true"]);
        assert_eq!(
            cells.iter().map(Cell::number).collect::<Vec<_>>(),
            [None, None, Some(2.0), None]
        );
        assert_eq!(
            serde_json::to_string(&cells).unwrap(),
            "[null,null,2.0,true]"
        );
    }
}
