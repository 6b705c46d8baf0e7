//! The errors of bad input files: a thesis input, a TOML config, a data file.

/// A value in a thesis input file that could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}, field `{field}` ({meaning}): {reason}: {text:?}")]
pub struct ThesisInputError {
    /// 1-based line number in the file.
    pub line: usize,
    /// The thesis's name for the field (`ms`, `tw`, …); for a line after the last
    /// field, [`ThesisInputError::AFTER_LAST_FIELD`].
    pub field: &'static str,
    /// What the field means.
    pub meaning: &'static str,
    /// The text found on the line (or `""` past the end of the file).
    pub text: String,
    /// What is wrong with it.
    pub reason: ThesisInputProblem,
}

impl ThesisInputError {
    /// The `field` of a value line after the layout's last field.
    pub const AFTER_LAST_FIELD: &'static str = "(after the last field)";
}

/// What is wrong with a line of a thesis input file (one value a line, then
/// optional text).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ThesisInputProblem {
    /// The file has fewer lines than the layout.
    #[error("the file ends before this field")]
    MissingLine,
    /// A separator line that is not one.
    #[error("expected a line of asterisks between groups")]
    NotASeparator,
    /// A blank line where a value belongs.
    #[error("expected a number, found an empty line")]
    EmptyLine,
    /// The value is not a number.
    #[error("not a number")]
    NotANumber,
    /// The value is `NaN`.
    #[error("NaN is not a value")]
    NaN,
    /// The value is written as infinite (`inf`).
    #[error("an infinite value is not a value")]
    Infinite,
    /// The value's magnitude is beyond the largest double, about 1.8e308.
    #[error(
        "the number overflows: its magnitude is above the largest representable, about 1.8e308"
    )]
    Overflow,
    /// A non-zero value too small to represent: it would read as 0.
    #[error("the number underflows: a non-zero value below about 4.9e-324 would read as 0")]
    Underflow,
    /// A second number on the value's line.
    #[error("a second number, `{second}`, follows the value: the format is one value a line, then optional text")]
    SecondNumber {
        /// The second number as written.
        second: String,
    },
    /// A value line after the layout's last field: a duplicated or extra line
    /// would shift every later value.
    #[error(
        "a value line after the last field (g, gravity): the file has a duplicated or extra line"
    )]
    ExtraValue,
    /// `n` is not 5.
    #[error("the thesis model has 5 equations; n must be 5")]
    WrongEquationCount,
}

/// A TOML configuration that could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct ConfigError {
    /// The parser's message, with the key and the line where it knows them.
    pub message: String,
}

/// A data file (a bench recording, fit data) that could not be read. Every
/// variant names where the bad value is; the caller adds the file's name.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DataError {
    /// No header line at all.
    #[error("the file is empty: it needs a header line naming the columns {expected}")]
    Empty {
        /// The columns the reader needs.
        expected: String,
    },
    /// A header without rows.
    #[error("no data rows after the header")]
    NoRows,
    /// A required column is not in the header.
    #[error("missing column `{column}` (the header has: {found})")]
    MissingColumn {
        /// The column needed (with its accepted unit spellings).
        column: String,
        /// The header as found.
        found: String,
    },
    /// A column given twice (e.g. in metres and in inches).
    #[error("column `{column}` is given twice (as `{first}` and `{second}`)")]
    DuplicateColumn {
        /// The quantity.
        column: String,
        /// Its first header name.
        first: String,
        /// Its second header name.
        second: String,
    },
    /// A cell that is not a valid value.
    #[error("row {row} (line {line}), column `{column}`: {reason}: {text:?}")]
    BadCell {
        /// 1-based data row (the header is not a row).
        row: usize,
        /// 1-based line in the file.
        line: usize,
        /// The column's header name.
        column: String,
        /// The cell as found.
        text: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A line the CSV reader could not split (wrong number of fields, bad UTF-8).
    #[error("line {line}: {message}")]
    Malformed {
        /// 1-based line in the file.
        line: usize,
        /// The CSV reader's message.
        message: String,
    },
}
