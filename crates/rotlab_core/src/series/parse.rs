//! Reading a recorded series from text: CSV, TSV, `;`-separated (decimal commas allowed),
//! whitespace-separated columns, or JSON lines (`{"t": 0.1, "w": 1, …}` objects, nested ones
//! flattened to `q.w`, or `[0.1, 1, 0, 0, 0]` arrays), with or without a header line.
//!
//! Lines that are empty or start with `#`, `%` or `//` are comments. Rows are counted as the
//! lines of the text, from 1, the header and comments included: what an editor shows.

use std::fmt;

use glam::DQuat;

use super::{Kind, Mapping, Series, TimeColumn};
use crate::EulerConvention;
use crate::text::QuatOrder;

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

    /// Bytes fed so far.
    #[must_use]
    pub fn bytes(&self) -> usize {
        self.bytes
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
                self.series.time.push(t);
                self.series.quats.push(q);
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

/// A header name reduced to lowercase letters and digits: `"Q_W"` → `qw`, `"roll (deg)"` →
/// `rolldeg`.
fn squash(name: &str) -> String {
    name.chars()
        .filter(char::is_ascii_alphanumeric)
        .map(|c| c.to_ascii_lowercase())
        .collect()
}

/// What a header name says about its column.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Role {
    Time { millis: Option<bool> },
    Quat(usize),
    RotVec(usize),
    Angle { which: usize, degrees: Option<bool> },
    Matrix(usize),
}

fn role(name: &str) -> Option<Role> {
    let s = squash(name);
    for (unit, millis) in [
        ("milliseconds", true),
        ("millis", true),
        ("msec", true),
        ("ms", true),
        ("seconds", false),
        ("secs", false),
        ("sec", false),
        ("s", false),
        ("", false),
    ] {
        if let Some(base) = s.strip_suffix(unit)
            && ["t", "time", "timestamp", "stamp", "elapsed", "clock"].contains(&base)
        {
            return Some(Role::Time {
                millis: (!unit.is_empty()).then_some(millis),
            });
        }
    }
    if ["t", "time", "timestamp", "stamp"].contains(&s.as_str()) {
        return Some(Role::Time { millis: None });
    }
    let (base, degrees) = if let Some(b) = s.strip_suffix("deg") {
        (b, Some(true))
    } else if let Some(b) = s.strip_suffix("rad") {
        (b, Some(false))
    } else {
        (s.as_str(), None)
    };
    for (names, which) in [
        (["roll", "phi", "alpha", "bank"], 0),
        (["pitch", "theta", "beta", "elevation"], 1),
        (["yaw", "psi", "gamma", "heading"], 2),
    ] {
        if names.contains(&base) {
            return Some(Role::Angle { which, degrees });
        }
    }
    for prefix in ["rotvec", "rotationvector", "rv", "r"] {
        if let Some(rest) = s.strip_prefix(prefix)
            && let Some(i) = ["x", "y", "z"].iter().position(|c| *c == rest)
        {
            return Some(Role::RotVec(i));
        }
    }
    for prefix in [
        "quaternion",
        "quat",
        "orientation",
        "attitude",
        "rotation",
        "q",
        "",
    ] {
        if let Some(rest) = s.strip_prefix(prefix) {
            if let Some(i) = ["w", "x", "y", "z"].iter().position(|c| *c == rest) {
                return Some(Role::Quat(i));
            }
            if !prefix.is_empty()
                && let Some(i) = ["0", "1", "2", "3"].iter().position(|c| *c == rest)
            {
                return Some(Role::Quat(i));
            }
        }
    }
    for prefix in ["matrix", "dcm", "rot", "r", "m", "c"] {
        if let Some(rest) = s.strip_prefix(prefix)
            && rest.len() == 2
        {
            let d: Vec<u32> = rest.chars().filter_map(|c| c.to_digit(10)).collect();
            if let [r, c] = d[..] {
                if (1..=3).contains(&r) && (1..=3).contains(&c) {
                    return Some(Role::Matrix(((r - 1) * 3 + c - 1) as usize));
                }
                if r <= 2 && c <= 2 && (r == 0 || c == 0) {
                    return Some(Role::Matrix((r * 3 + c) as usize));
                }
            }
        }
    }
    None
}

/// Proposes a mapping from the header (if any) and the first data rows (fields that are not
/// numbers as NaN), with notes on what it had to guess.
///
/// Header names are matched without case and separators: time (`t`, `time`, `timestamp`, with a
/// unit `_s` or `_ms`), quaternion components (`w x y z`, `qw …`, `q_x`, `orientation.x`,
/// `q0 … q3` scalar first), roll/pitch/yaw (or φ θ ψ spelled `phi theta psi`; `_deg`, `_rad`)
/// as extrinsic `xyz` = aerospace yaw-pitch-roll `Rz(yaw)·Ry(pitch)·Rx(roll)`, matrix entries
/// (`r11 … r33`, `m00 … m22`), rotation vectors (`rx ry rz`, `rotvec_x`). Without a header (or
/// with names it does not know) the column count decides: 3 angles, 4 a quaternion (or a time
/// and 3 angles if the rows are not unit), 5 time and quaternion, 9 a matrix, 10 time and
/// matrix. Angles without a unit are degrees if any exceeds 2π; a time without a unit is
/// milliseconds if its steps are 1 or more.
///
/// # Errors
/// When the rows have fewer than 3 columns.
///
/// ```
/// use rotlab_core::series::{detect, Kind, TimeColumn};
/// use rotlab_core::text::QuatOrder;
/// let header = ["time_ms", "qx", "qy", "qz", "qw"].map(String::from);
/// let (m, _) = detect(Some(&header), &[vec![0.0, 0.0, 0.0, 0.0, 1.0]])?;
/// assert_eq!(m.time, TimeColumn::Millis(0));
/// assert_eq!(m.kind, Kind::Quaternion(QuatOrder::Wxyz));
/// assert_eq!(m.columns, vec![4, 1, 2, 3]); // w, x, y, z
/// # Ok::<(), String>(())
/// ```
pub fn detect(
    header: Option<&[String]>,
    rows: &[Vec<f64>],
) -> Result<(Mapping, Vec<String>), String> {
    let n = rows.iter().map(Vec::len).max().unwrap_or(0);
    let mut notes = Vec::new();
    if let Some(h) = header {
        if let Some(m) = from_header(h, rows, &mut notes) {
            return Ok((m, notes));
        }
        if n >= 3 {
            notes.push("the header names were not recognised: read by the column count".to_owned());
        }
    }
    let unit = |r: &Vec<f64>, from: usize| {
        r.len() >= from + 4
            && (r[from..from + 4].iter().map(|x| x * x).sum::<f64>().sqrt() - 1.0).abs() < 0.01
    };
    let quat = Kind::Quaternion(QuatOrder::Wxyz);
    let mapping = match n {
        0..=2 => {
            return Err(format!(
                "each row needs at least 3 numbers (angles, a quaternion, a matrix…); got {n}"
            ));
        }
        3 => {
            let degrees = angle_unit(rows, &[0, 1, 2], None, &mut notes);
            let kind = Kind::Euler {
                convention: EulerConvention::NOTES_XYZ,
                degrees,
            };
            Mapping::consecutive(TimeColumn::RowIndex, kind, 0)
        }
        4 if rows.iter().all(|r| unit(r, 0)) => Mapping::consecutive(TimeColumn::RowIndex, quat, 0),
        4 => {
            let degrees = angle_unit(rows, &[1, 2, 3], None, &mut notes);
            let kind = Kind::Euler {
                convention: EulerConvention::NOTES_XYZ,
                degrees,
            };
            Mapping::consecutive(time_unit(rows, 0, None, &mut notes), kind, 1)
        }
        9 => Mapping::consecutive(TimeColumn::RowIndex, Kind::Matrix { row_major: true }, 0),
        10 => Mapping::consecutive(
            time_unit(rows, 0, None, &mut notes),
            Kind::Matrix { row_major: true },
            1,
        ),
        _ => {
            if n == 5 {
                notes.push("quaternion order guessed: w, x, y, z (scalar first)".to_owned());
            } else {
                notes.push(format!(
                    "{n} columns: read as a time and a quaternion w, x, y, z in columns 1–5"
                ));
            }
            Mapping::consecutive(time_unit(rows, 0, None, &mut notes), quat, 1)
        }
    };
    Ok((mapping, notes))
}

fn column(rows: &[Vec<f64>], c: usize) -> impl Iterator<Item = f64> + '_ {
    rows.iter().filter_map(move |r| r.get(c).copied())
}

/// The time column `c` in the unit its name says (`millis`), else guessed from its steps.
fn time_unit(
    rows: &[Vec<f64>],
    c: usize,
    millis: Option<bool>,
    notes: &mut Vec<String>,
) -> TimeColumn {
    let millis = millis.unwrap_or_else(|| {
        let v: Vec<f64> = column(rows, c).collect();
        let mut steps: Vec<f64> = v.windows(2).map(|w| w[1] - w[0]).collect();
        steps.sort_by(f64::total_cmp);
        let median = steps.get(steps.len() / 2).copied().unwrap_or(0.0);
        let ms = median >= 1.0;
        notes.push(format!(
            "time unit guessed: {} (steps of {median})",
            if ms { "ms" } else { "s" }
        ));
        ms
    });
    if millis {
        TimeColumn::Millis(c)
    } else {
        TimeColumn::Seconds(c)
    }
}

/// Degrees if the names say so, else if any value of the columns exceeds 2π.
fn angle_unit(
    rows: &[Vec<f64>],
    cols: &[usize],
    degrees: Option<bool>,
    notes: &mut Vec<String>,
) -> bool {
    degrees.unwrap_or_else(|| {
        let big = cols
            .iter()
            .any(|&c| column(rows, c).any(|x| x.abs() > std::f64::consts::TAU + 1e-9));
        notes.push(format!(
            "angle unit guessed: {}",
            if big {
                "degrees (values beyond 2π)"
            } else {
                "radians (no value beyond 2π)"
            }
        ));
        big
    })
}

/// The mapping the header's names give, if they name a whole quaternion, matrix, angle triple
/// or rotation vector.
fn from_header(h: &[String], rows: &[Vec<f64>], notes: &mut Vec<String>) -> Option<Mapping> {
    let roles: Vec<Option<Role>> = h.iter().map(|name| role(name)).collect();
    let time = roles.iter().enumerate().find_map(|(c, r)| match r {
        Some(Role::Time { millis }) => Some((c, *millis)),
        _ => None,
    });
    let time = match time {
        Some((c, millis)) => time_unit(rows, c, millis, notes),
        None => TimeColumn::RowIndex,
    };
    let find = |want: &dyn Fn(Role) -> Option<usize>, count: usize| -> Option<Vec<usize>> {
        let mut cols = vec![None; count];
        for (c, r) in roles.iter().enumerate() {
            if let Some(i) = r.and_then(want)
                && cols[i].is_none()
            {
                cols[i] = Some(c);
            }
        }
        cols.into_iter().collect()
    };
    if let Some(cols) = find(&|r| if let Role::Quat(i) = r { Some(i) } else { None }, 4) {
        return Some(Mapping {
            time,
            kind: Kind::Quaternion(QuatOrder::Wxyz),
            columns: cols,
        });
    }
    if let Some(cols) = find(
        &|r| {
            if let Role::Matrix(i) = r {
                Some(i)
            } else {
                None
            }
        },
        9,
    ) {
        return Some(Mapping {
            time,
            kind: Kind::Matrix { row_major: true },
            columns: cols,
        });
    }
    if let Some(cols) = find(
        &|r| {
            if let Role::Angle { which, .. } = r {
                Some(which)
            } else {
                None
            }
        },
        3,
    ) {
        let said = cols.iter().find_map(|&c| match roles[c] {
            Some(Role::Angle { degrees, .. }) => degrees,
            _ => None,
        });
        let degrees = angle_unit(rows, &cols, said, notes);
        return Some(Mapping {
            time,
            kind: Kind::Euler {
                convention: EulerConvention::NOTES_XYZ,
                degrees,
            },
            columns: cols,
        });
    }
    if let Some(cols) = find(
        &|r| {
            if let Role::RotVec(i) = r {
                Some(i)
            } else {
                None
            }
        },
        3,
    ) {
        return Some(Mapping {
            time,
            kind: Kind::RotationVector,
            columns: cols,
        });
    }
    None
}

/// Just enough JSON for one line of a JSON-lines file: objects, arrays, numbers, strings,
/// `true`, `false`, `null`. Numbers are kept as written.
mod json {
    #[derive(Debug)]
    pub enum Value {
        Object(Vec<(String, Value)>),
        Array(Vec<Value>),
        /// A number or string, as text.
        Text(String),
        Other(&'static str),
    }

    pub fn parse(line: &str) -> Result<Value, String> {
        let mut p = Parser {
            s: line.as_bytes(),
            i: 0,
            depth: 0,
        };
        let v = p.value()?;
        p.ws();
        if p.i != p.s.len() {
            return Err(format!(
                "unexpected text after the JSON value at character {}",
                p.i + 1
            ));
        }
        Ok(v)
    }

    /// `(key path, value text)` in order: nested keys joined with `.`, array items by index.
    pub fn flatten(v: &Value, prefix: String, out: &mut Vec<(String, String)>) {
        let join = |k: &str| {
            if prefix.is_empty() {
                k.to_owned()
            } else {
                format!("{prefix}.{k}")
            }
        };
        match v {
            Value::Object(items) => {
                for (k, v) in items {
                    flatten(v, join(k), out);
                }
            }
            Value::Array(items) => {
                for (i, v) in items.iter().enumerate() {
                    flatten(v, join(&i.to_string()), out);
                }
            }
            Value::Text(t) => out.push((prefix, t.clone())),
            Value::Other(t) => out.push((prefix, (*t).to_owned())),
        }
    }

    struct Parser<'a> {
        s: &'a [u8],
        i: usize,
        depth: usize,
    }

    impl Parser<'_> {
        fn ws(&mut self) {
            while self.s.get(self.i).is_some_and(u8::is_ascii_whitespace) {
                self.i += 1;
            }
        }

        fn expected(&self, what: &str) -> String {
            format!(
                "expected {what} at character {} of the JSON line",
                self.i + 1
            )
        }

        fn value(&mut self) -> Result<Value, String> {
            self.ws();
            self.depth += 1;
            if self.depth > 32 {
                return Err("JSON nested deeper than 32 levels".to_owned());
            }
            let v = match self.s.get(self.i) {
                Some(b'{') => {
                    self.i += 1;
                    let mut items = Vec::new();
                    self.ws();
                    if self.s.get(self.i) == Some(&b'}') {
                        self.i += 1;
                    } else {
                        loop {
                            self.ws();
                            let key = self.string()?;
                            self.ws();
                            if self.s.get(self.i) != Some(&b':') {
                                return Err(self.expected("':'"));
                            }
                            self.i += 1;
                            items.push((key, self.value()?));
                            self.ws();
                            match self.s.get(self.i) {
                                Some(b',') => self.i += 1,
                                Some(b'}') => {
                                    self.i += 1;
                                    break;
                                }
                                _ => return Err(self.expected("',' or '}'")),
                            }
                        }
                    }
                    Value::Object(items)
                }
                Some(b'[') => {
                    self.i += 1;
                    let mut items = Vec::new();
                    self.ws();
                    if self.s.get(self.i) == Some(&b']') {
                        self.i += 1;
                    } else {
                        loop {
                            items.push(self.value()?);
                            self.ws();
                            match self.s.get(self.i) {
                                Some(b',') => self.i += 1,
                                Some(b']') => {
                                    self.i += 1;
                                    break;
                                }
                                _ => return Err(self.expected("',' or ']'")),
                            }
                        }
                    }
                    Value::Array(items)
                }
                Some(b'"') => Value::Text(self.string()?),
                Some(_) => {
                    let start = self.i;
                    while self.s.get(self.i).is_some_and(|c| {
                        !matches!(c, b',' | b'}' | b']') && !c.is_ascii_whitespace()
                    }) {
                        self.i += 1;
                    }
                    let word = std::str::from_utf8(&self.s[start..self.i]).unwrap_or("");
                    match word {
                        "" => return Err(self.expected("a value")),
                        "null" => Value::Other("null"),
                        "true" => Value::Other("true"),
                        "false" => Value::Other("false"),
                        w => Value::Text(w.to_owned()),
                    }
                }
                None => return Err(self.expected("a value")),
            };
            self.depth -= 1;
            Ok(v)
        }

        fn string(&mut self) -> Result<String, String> {
            if self.s.get(self.i) != Some(&b'"') {
                return Err(self.expected("a string"));
            }
            self.i += 1;
            let start = self.i;
            while let Some(&c) = self.s.get(self.i) {
                match c {
                    b'"' => {
                        let text = String::from_utf8_lossy(&self.s[start..self.i]).into_owned();
                        self.i += 1;
                        return Ok(text);
                    }
                    b'\\' => self.i += 2,
                    _ => self.i += 1,
                }
            }
            Err("a JSON string is not closed".to_owned())
        }
    }
}
