//! Reading a recorded series from text: CSV, TSV, `;`-separated (decimal commas allowed),
//! whitespace-separated columns, or JSON lines (`{"t": 0.1, "w": 1, …}` objects, nested ones
//! flattened to `q.w`, or `[0.1, 1, 0, 0, 0]` arrays), with or without a header line.
//!
//! Lines that are empty or start with `#`, `%` or `//` are comments. Rows are counted as the
//! lines of the text, from 1, the header and comments included: what an editor shows.

use std::fmt;

use glam::DQuat;

mod detect;
mod json;

pub use detect::detect;

use super::{Mapping, Series, TimeColumn};

/// How many data rows [`detect`] looks at (the first ones).
const DETECT_ROWS: usize = 20;
/// How many row errors are kept (the count goes on).
const MAX_ERRORS: usize = 200;
/// How many rows the preview keeps.
const PREVIEW_ROWS: usize = 8;

/// How the columns of a line are separated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// One character between fields: `,` (CSV), tab (TSV) or `;` (then `,` is a decimal comma).
    Delimited(char),
    /// Runs of spaces or tabs.
    Whitespace,
    /// One JSON object or array per line.
    JsonLines,
}

impl Format {
    /// In words: "CSV", "TSV", "semicolon-separated", "whitespace columns", "JSON lines".
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Format::Delimited(',') => "CSV",
            Format::Delimited('\t') => "TSV",
            Format::Delimited(_) => "semicolon-separated",
            Format::Whitespace => "whitespace columns",
            Format::JsonLines => "JSON lines",
        }
    }
}

/// A row that could not be read: which row, which column (0-based, if one is to blame) and the
/// whole sentence ("row 7, column 3 'qx': expected a number, got 'abc'").
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RowError {
    /// The line of the text, from 1.
    pub row: usize,
    /// The first column to blame (0-based), if any.
    pub column: Option<usize>,
    /// The sentence, row and column included.
    pub message: String,
}

impl fmt::Display for RowError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for RowError {}

/// What a parse read: the series of the rows that parsed, the mapping used, and what went wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct Import {
    /// The rows that parsed.
    pub series: Series,
    /// The mapping used (detected, or the one given).
    pub mapping: Mapping,
    /// How the columns were separated.
    pub format: Format,
    /// The header's column names, if the text had a header.
    pub header: Option<Vec<String>>,
    /// The first data rows' fields as written (for a preview).
    pub preview: Vec<Vec<String>>,
    /// The number of columns of the first data row.
    pub columns: usize,
    /// The first 200 row errors.
    pub errors: Vec<RowError>,
    /// How many rows had an error (all of them, not only the ones kept).
    pub error_count: usize,
    /// What detection had to guess ("degrees guessed from values beyond 2π").
    pub notes: Vec<String>,
}

/// A parser fed text in chunks of any size (split anywhere, even inside a line), so that a
/// million rows can be read a slice per frame.
///
/// ```
/// use rotlab_core::series::SeriesParser;
/// let mut p = SeriesParser::new(None);
/// p.feed("t,w,x,y,z\n0,1,0,0,0\n0.1,0.9");
/// p.feed("99,0.1411,0,0\n");
/// let import = p.finish()?;
/// assert_eq!(import.series.len(), 2);
/// assert_eq!(import.series.time, vec![0.0, 0.1]);
/// # Ok::<(), String>(())
/// ```
#[derive(Debug)]
pub struct SeriesParser {
    given: Option<Mapping>,
    mapping: Option<Mapping>,
    format: Option<Format>,
    header: Option<Vec<String>>,
    /// The part of a line not yet ended by a newline.
    carry: String,
    line: usize,
    /// Data rows seen (parsed or not): the time of a row-index series.
    data_rows: usize,
    /// Data rows held until the mapping is detected: (line, fields, data row index).
    pending: Vec<(usize, Vec<String>, usize)>,
    series: Series,
    preview: Vec<Vec<String>>,
    columns: usize,
    errors: Vec<RowError>,
    error_count: usize,
    notes: Vec<String>,
    bytes: usize,
}

impl SeriesParser {
    /// A parser that detects the columns (`None`) or uses the given mapping.
    #[must_use]
    pub fn new(mapping: Option<Mapping>) -> Self {
        Self {
            given: mapping,
            mapping: None,
            format: None,
            header: None,
            carry: String::new(),
            line: 0,
            data_rows: 0,
            pending: Vec::new(),
            series: Series::default(),
            preview: Vec::new(),
            columns: 0,
            errors: Vec::new(),
            error_count: 0,
            notes: Vec::new(),
            bytes: 0,
        }
    }

    /// Reads the complete lines of `chunk` (with what was left of the last chunk); the rest
    /// waits for the next chunk or [`Self::finish`].
    pub fn feed(&mut self, chunk: &str) {
        self.bytes += chunk.len();
        let mut rest = chunk;
        while let Some(end) = rest.find('\n') {
            let (line, after) = rest.split_at(end);
            rest = &after[1..];
            if self.carry.is_empty() {
                self.line_in(line);
            } else {
                let mut whole = std::mem::take(&mut self.carry);
                whole.push_str(line);
                self.line_in(&whole);
            }
        }
        self.carry.push_str(rest);
    }

    /// Makes room for `rows` more rows at once (an estimate from the text's length: a long
    /// recording then never grows its vectors by copying them).
    pub fn reserve(&mut self, rows: usize) {
        self.series.time.reserve_exact(rows);
        self.series.quats.reserve_exact(rows);
    }

    /// Bytes fed so far.
    #[must_use]
    pub fn bytes(&self) -> usize {
        self.bytes
    }

    /// The columns' mapping, once known: the one given, or the one detected from the first data
    /// rows (as many as detection needs, 20, or all of a shorter text once [`Self::finish`]ed).
    #[must_use]
    pub fn mapping(&self) -> Option<&Mapping> {
        self.mapping.as_ref()
    }

    /// Rows read so far (parsed without error).
    #[must_use]
    pub fn rows(&self) -> usize {
        self.series.len()
    }

    /// Reads the last line and returns what was read.
    ///
    /// # Errors
    /// When the text has no data row, or its rows have fewer than 3 columns (nothing a rotation
    /// can be read from); rows with errors do not make this fail.
    pub fn finish(mut self) -> Result<Import, String> {
        let last = std::mem::take(&mut self.carry);
        self.line_in(&last);
        if self.mapping.is_none() {
            self.settle()?;
        }
        let Some(mapping) = self.mapping else {
            return Err("no data rows: paste or drop lines of numbers".to_owned());
        };
        Ok(Import {
            series: self.series,
            mapping,
            format: self.format.unwrap_or(Format::Whitespace),
            header: self.header,
            preview: self.preview,
            columns: self.columns,
            errors: self.errors,
            error_count: self.error_count,
            notes: self.notes,
        })
    }

    fn line_in(&mut self, line: &str) {
        self.line += 1;
        let line = line.trim_end_matches('\r').trim();
        if line.is_empty()
            || line.starts_with('#')
            || line.starts_with('%')
            || line.starts_with("//")
        {
            return;
        }
        let format = *self.format.get_or_insert_with(|| sniff(line));
        let fields = match split(format, line, self.header.as_deref()) {
            Ok(Split::Fields(f)) => f,
            Ok(Split::Keys(keys, values)) => {
                if self.header.is_none() && self.data_rows == 0 {
                    self.header = Some(keys);
                }
                values
            }
            Err(message) => {
                let line_no = self.line;
                self.data_rows += 1;
                self.error(RowError {
                    row: line_no,
                    column: None,
                    message: format!("row {line_no}: {message}"),
                });
                return;
            }
        };
        if self.header.is_none()
            && self.data_rows == 0
            && self.mapping.is_none()
            && self.pending.is_empty()
            && format != Format::JsonLines
            && fields.iter().any(|f| number(f).is_err())
        {
            self.header = Some(fields.iter().map(|f| unquote(f).to_owned()).collect());
            return;
        }
        self.data_rows += 1;
        if self.preview.len() < PREVIEW_ROWS {
            self.preview.push(fields.clone());
        }
        if self.columns == 0 {
            self.columns = fields.len();
        }
        if self.mapping.is_some() {
            self.row(self.line, &fields, self.data_rows - 1);
        } else {
            self.pending.push((self.line, fields, self.data_rows - 1));
            if self.pending.len() >= DETECT_ROWS {
                // A mapping that cannot be detected is reported by `finish`.
                self.settle().ok();
            }
        }
    }

    /// Chooses the mapping (given or detected) and reads the rows held for detection.
    fn settle(&mut self) -> Result<(), String> {
        if self.pending.is_empty() && self.given.is_none() {
            return Ok(());
        }
        let mapping = if let Some(m) = self.given.clone() {
            m
        } else {
            let rows: Vec<Vec<f64>> = self
                .pending
                .iter()
                .map(|(_, f, _)| f.iter().map(|s| number(s).unwrap_or(f64::NAN)).collect())
                .collect();
            let (m, notes) = detect(self.header.as_deref(), &rows)?;
            self.notes = notes;
            m
        };
        self.mapping = Some(mapping);
        for (line, fields, index) in std::mem::take(&mut self.pending) {
            self.row(line, &fields, index);
        }
        Ok(())
    }

    fn error(&mut self, e: RowError) {
        self.error_count += 1;
        if self.errors.len() < MAX_ERRORS {
            self.errors.push(e);
        }
    }

    /// Reads one data row (`index`: its place among the data rows, the time of a row-index
    /// series).
    fn row(&mut self, line: usize, fields: &[String], index: usize) {
        match self.read_row(line, fields, index) {
            Ok((t, q)) => {
                let s = &mut self.series;
                if s.time.len() == s.time.capacity() {
                    // Grown by a quarter, not doubled: a long recording's vectors are most of the
                    // memory, and a doubling holds three times a vector's size while it copies.
                    let more = (s.time.len() / 4).max(1024);
                    s.time.reserve_exact(more);
                    s.quats.reserve_exact(more);
                }
                s.time.push(t);
                s.quats.push(q);
            }
            Err(e) => self.error(e),
        }
    }

    fn read_row(
        &self,
        line: usize,
        fields: &[String],
        index: usize,
    ) -> Result<(f64, DQuat), RowError> {
        let Some(m) = &self.mapping else {
            return Err(RowError {
                row: line,
                column: None,
                message: format!("row {line}: no mapping"),
            });
        };
        let name = |c: usize| -> String {
            match self.header.as_ref().and_then(|h| h.get(c)) {
                Some(n) if !n.is_empty() => format!("column {} '{n}'", c + 1),
                _ => format!("column {}", c + 1),
            }
        };
        let need = m
            .columns
            .iter()
            .copied()
            .chain(match m.time {
                TimeColumn::RowIndex => None,
                TimeColumn::Seconds(c) | TimeColumn::Millis(c) => Some(c),
            })
            .max()
            .map_or(0, |c| c + 1);
        if fields.len() < need {
            return Err(RowError {
                row: line,
                column: Some(fields.len()),
                message: format!(
                    "row {line}: expected at least {need} columns, got {}",
                    fields.len()
                ),
            });
        }
        let value = |c: usize| -> Result<f64, RowError> {
            number(&fields[c]).map_err(|what| RowError {
                row: line,
                column: Some(c),
                message: format!("row {line}, {}: {what}", name(c)),
            })
        };
        #[expect(
            clippy::cast_precision_loss,
            reason = "a row index past 2^53 is not a text anyone pastes"
        )]
        let t = match m.time {
            TimeColumn::RowIndex => index as f64,
            TimeColumn::Seconds(c) => value(c)?,
            TimeColumn::Millis(c) => value(c)? / 1000.0,
        };
        let mut v = [0.0; 9];
        for (slot, &c) in v.iter_mut().zip(&m.columns) {
            *slot = value(c)?;
        }
        let q = m.kind.quat_of(&v[..m.kind.width()]).map_err(|e| {
            let first = m.columns.first().copied().unwrap_or(0);
            let last = m.columns.last().copied().unwrap_or(0);
            RowError {
                row: line,
                column: Some(first),
                message: format!(
                    "row {line}, columns {}–{} ({}): {e}",
                    first + 1,
                    last + 1,
                    m.kind.component_names().join(", ")
                ),
            }
        })?;
        Ok((t, q))
    }
}

/// Parses a whole text at once (see [`SeriesParser`]).
///
/// # Errors
/// As [`SeriesParser::finish`].
///
/// ```
/// use rotlab_core::series::{parse, Kind};
/// let import = parse("0 1 0 0 0\n0.5 0 1 0 0\n", None)?;
/// assert_eq!(import.series.len(), 2);
/// assert!(matches!(import.mapping.kind, Kind::Quaternion(_)));
/// # Ok::<(), String>(())
/// ```
pub fn parse(text: &str, mapping: Option<Mapping>) -> Result<Import, String> {
    let mut p = SeriesParser::new(mapping);
    p.feed(text);
    p.finish()
}

/// Reads one field as a finite number (surrounding quotes and spaces allowed).
fn number(field: &str) -> Result<f64, String> {
    let s = unquote(field);
    if s.is_empty() {
        return Err("expected a number, the field is empty".to_owned());
    }
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        Ok(_) => Err(format!(
            "expected a finite number, got {}",
            crate::error::quoted(s)
        )),
        Err(_) => Err(format!(
            "expected a number, got {}",
            crate::error::quoted(s)
        )),
    }
}

fn unquote(field: &str) -> &str {
    let s = field.trim();
    s.strip_prefix('"')
        .and_then(|s| s.strip_suffix('"'))
        .unwrap_or(s)
        .trim()
}

/// The format of the first meaningful line.
fn sniff(line: &str) -> Format {
    if line.starts_with('{') || line.starts_with('[') {
        Format::JsonLines
    } else if line.contains('\t') {
        Format::Delimited('\t')
    } else if line.contains(';') {
        Format::Delimited(';')
    } else if line.contains(',') {
        Format::Delimited(',')
    } else {
        Format::Whitespace
    }
}

enum Split {
    Fields(Vec<String>),
    /// A JSON object: its keys in order, and its values in the header's order.
    Keys(Vec<String>, Vec<String>),
}

fn split(format: Format, line: &str, header: Option<&[String]>) -> Result<Split, String> {
    Ok(Split::Fields(match format {
        Format::Delimited(';') => line
            .split(';')
            .map(|f| f.trim().replace(',', "."))
            .collect(),
        Format::Delimited(c) => line.split(c).map(|f| f.trim().to_owned()).collect(),
        Format::Whitespace => line.split_whitespace().map(str::to_owned).collect(),
        Format::JsonLines => {
            let value = json::parse(line)?;
            let mut flat = Vec::new();
            json::flatten(&value, String::new(), &mut flat);
            match value {
                json::Value::Array(_) => flat.into_iter().map(|(_, v)| v).collect(),
                json::Value::Object(_) => {
                    let keys: Vec<String> = flat.iter().map(|(k, _)| k.clone()).collect();
                    let values = match header {
                        Some(h) => h
                            .iter()
                            .map(|k| {
                                flat.iter()
                                    .find(|(fk, _)| fk == k)
                                    .map(|(_, v)| v.clone())
                                    .unwrap_or_default()
                            })
                            .collect(),
                        None => flat.into_iter().map(|(_, v)| v).collect(),
                    };
                    return Ok(Split::Keys(keys, values));
                }
                _ => return Err("expected a JSON object or array".to_owned()),
            }
        }
    }))
}
