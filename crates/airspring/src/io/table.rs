//! The CSV tables the data readers share: a header naming the columns with
//! their units, then one value a cell. A column may be accepted in several
//! units (`relative_m` or `relative_in`); [`Table::column`] finds it and gives
//! the factor to SI. Errors name the row, the line and the column.

use crate::error::DataError;

/// A column and the header names (with units) it is accepted under.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ColumnSpec {
    /// The quantity, for messages (`relative displacement`).
    pub quantity: &'static str,
    /// Accepted header names and each one's factor to SI.
    pub names: &'static [(&'static str, f64)],
}

impl ColumnSpec {
    /// `a_m|a_in`, for messages.
    pub fn spelled(&self) -> String {
        self.names
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join("|")
    }
}

/// A found column: its index, header name and factor to SI.
#[derive(Debug, Clone)]
pub(crate) struct Column {
    pub index: usize,
    pub name: String,
    pub to_si: f64,
}

/// A parsed CSV: header and rows (with their line numbers).
#[derive(Debug, Clone)]
pub(crate) struct Table {
    pub header: Vec<String>,
    /// `(line, cells)`, 1-based lines.
    pub rows: Vec<(usize, Vec<String>)>,
}

impl Table {
    /// Parses CSV text; `expected` describes the columns for the empty-file message.
    /// Blank lines are skipped; a header without rows is an error.
    pub fn parse(text: &str, expected: &str) -> Result<Self, DataError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        if text.trim().is_empty() {
            return Err(DataError::Empty {
                expected: expected.to_string(),
            });
        }
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .trim(csv::Trim::All)
            .comment(Some(b'#'))
            .from_reader(text.as_bytes());
        let mut header: Option<Vec<String>> = None;
        let mut rows = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| DataError::Malformed {
                line: e
                    .position()
                    .map_or(0, |p| usize::try_from(p.line()).unwrap_or(usize::MAX)),
                message: e.to_string(),
            })?;
            let line = record
                .position()
                .map_or(0, |p| usize::try_from(p.line()).unwrap_or(usize::MAX));
            if record.iter().all(|c| c.is_empty()) {
                continue;
            }
            let cells: Vec<String> = record.iter().map(str::to_string).collect();
            match header {
                None => header = Some(cells),
                Some(_) => rows.push((line, cells)),
            }
        }
        let Some(header) = header else {
            return Err(DataError::Empty {
                expected: expected.to_string(),
            });
        };
        if rows.is_empty() {
            return Err(DataError::NoRows);
        }
        Ok(Self { header, rows })
    }

    /// The header as one string, for messages.
    pub fn header_text(&self) -> String {
        self.header.join(",")
    }

    /// Finds a column by any of its accepted names; `None` if absent, an error if
    /// it is given under two names.
    pub fn find(&self, spec: &ColumnSpec) -> Result<Option<Column>, DataError> {
        let mut found: Option<Column> = None;
        for (index, h) in self.header.iter().enumerate() {
            if let Some((name, to_si)) = spec.names.iter().find(|(n, _)| n == h) {
                if let Some(first) = &found {
                    return Err(DataError::DuplicateColumn {
                        column: spec.quantity.to_string(),
                        first: first.name.clone(),
                        second: name.to_string(),
                    });
                }
                found = Some(Column {
                    index,
                    name: name.to_string(),
                    to_si: *to_si,
                });
            }
        }
        Ok(found)
    }

    /// Finds a column that must be there.
    pub fn column(&self, spec: &ColumnSpec) -> Result<Column, DataError> {
        self.find(spec)?.ok_or_else(|| DataError::MissingColumn {
            column: spec.spelled(),
            found: self.header_text(),
        })
    }
}

/// The raw text of a cell (empty if the row is short).
pub(crate) fn cell<'a>(cells: &'a [String], col: &Column) -> &'a str {
    cells.get(col.index).map_or("", String::as_str)
}

/// Builds the error for a bad cell.
pub(crate) fn bad_cell(
    row: usize,
    line: usize,
    col: &Column,
    text: &str,
    reason: &str,
) -> DataError {
    DataError::BadCell {
        row,
        line,
        column: col.name.clone(),
        text: text.to_string(),
        reason: reason.to_string(),
    }
}

/// A finite number from a cell, converted to SI; `None` for an empty cell.
pub(crate) fn optional_number(
    row: usize,
    line: usize,
    cells: &[String],
    col: &Column,
) -> Result<Option<f64>, DataError> {
    let text = cell(cells, col);
    if text.is_empty() {
        return Ok(None);
    }
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(Some(v * col.to_si)),
        Ok(_) => Err(bad_cell(row, line, col, text, "not a finite number")),
        Err(_) => Err(bad_cell(row, line, col, text, "not a number")),
    }
}

/// A finite number from a cell that must not be empty, converted to SI.
pub(crate) fn number(
    row: usize,
    line: usize,
    cells: &[String],
    col: &Column,
) -> Result<f64, DataError> {
    optional_number(row, line, cells, col)?
        .ok_or_else(|| bad_cell(row, line, col, "", "empty cell, a number is needed"))
}
