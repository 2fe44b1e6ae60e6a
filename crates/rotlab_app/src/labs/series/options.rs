//! The options of `rotlab.loadSeries(text, options)`: changes to the detected mapping.

use rotlab_core::EulerConvention;
use rotlab_core::series::{Kind, Mapping, TimeColumn};
use rotlab_core::text::QuatOrder;

/// The mapping `rotlab.loadSeries(text, options)` asks for: the detected one with the options'
/// changes. Options (all optional): `quaternion: "wxyz" | "xyzw"`, `euler: "SEQ"` (with
/// `degrees: true | false`, default true), `matrix: "rows" | "columns"`, `rotvec: true`,
/// `first_column: n` (1-based, the orientation's first column), `time: "s" | "ms" | "none"`,
/// `time_column: n` (1-based).
///
/// # Errors
/// A sentence naming the option that is wrong.
pub fn mapping_from_options(detected: &Mapping, json: &str) -> Result<Mapping, String> {
    let value: serde_json::Value = serde_json::from_str(json)
        .map_err(|e| format!("loadSeries: the options are not a JSON object ({e})"))?;
    let Some(options) = value.as_object() else {
        return Err(
            "loadSeries: the options must be an object, e.g. { quaternion: 'xyzw' }".to_owned(),
        );
    };
    let text = |key: &str| options.get(key).and_then(serde_json::Value::as_str);
    let column = |key: &str| -> Result<Option<usize>, String> {
        match options.get(key) {
            None => Ok(None),
            Some(v) => v
                .as_u64()
                .filter(|&n| n >= 1)
                .and_then(|n| usize::try_from(n - 1).ok())
                .map(Some)
                .ok_or_else(|| {
                    format!("loadSeries: {key} must be a column number from 1, got {v}")
                }),
        }
    };
    for key in options.keys() {
        if ![
            "quaternion",
            "euler",
            "degrees",
            "matrix",
            "rotvec",
            "first_column",
            "time",
            "time_column",
        ]
        .contains(&key.as_str())
        {
            return Err(format!(
                "loadSeries: unknown option '{key}' (expected quaternion, euler, degrees, matrix, rotvec, first_column, time or time_column)"
            ));
        }
    }
    let kind = kind_from_options(options)?;
    let changed = kind.is_some();
    let kind = kind.unwrap_or(detected.kind);
    let first = column("first_column")?;
    let mut mapping = if changed || first.is_some() {
        let from = first.unwrap_or_else(|| detected.columns.iter().copied().min().unwrap_or(0));
        Mapping::consecutive(detected.time, kind, from)
    } else {
        detected.clone()
    };
    let time_column = column("time_column")?;
    let detected_time_column = match detected.time {
        TimeColumn::RowIndex => 0,
        TimeColumn::Seconds(c) | TimeColumn::Millis(c) => c,
    };
    let c = time_column.unwrap_or(detected_time_column);
    mapping.time = match text("time") {
        None if options.get("time").is_some() => {
            return Err("loadSeries: time must be 's', 'ms' or 'none'".to_owned());
        }
        None => match (mapping.time, time_column) {
            (TimeColumn::Millis(_), Some(c)) => TimeColumn::Millis(c),
            (_, Some(c)) => TimeColumn::Seconds(c),
            (t, None) => t,
        },
        Some("s") => TimeColumn::Seconds(c),
        Some("ms") => TimeColumn::Millis(c),
        Some("none") => TimeColumn::RowIndex,
        Some(other) => {
            return Err(format!(
                "loadSeries: time must be 's', 'ms' or 'none', got '{other}'"
            ));
        }
    };
    Ok(mapping)
}

/// The orientation kind the options name, if they name one.
fn kind_from_options(
    options: &serde_json::Map<String, serde_json::Value>,
) -> Result<Option<Kind>, String> {
    let mut kind = None;
    if let Some(q) = options.get("quaternion") {
        kind = Some(Kind::Quaternion(match q.as_str() {
            Some("wxyz") => QuatOrder::Wxyz,
            Some("xyzw") => QuatOrder::Xyzw,
            _ => {
                return Err(format!(
                    "loadSeries: quaternion must be 'wxyz' or 'xyzw', got {q}"
                ));
            }
        }));
    }
    if let Some(seq) = options.get("euler") {
        let convention = seq
            .as_str()
            .ok_or_else(|| {
                format!("loadSeries: euler must be a convention such as 'xyz', got {seq}")
            })
            .and_then(|s| {
                EulerConvention::parse(s).map_err(|e| format!("loadSeries: euler: {e}"))
            })?;
        let degrees = match options.get("degrees") {
            None => true,
            Some(d) => d
                .as_bool()
                .ok_or_else(|| format!("loadSeries: degrees must be true or false, got {d}"))?,
        };
        kind = Some(Kind::Euler {
            convention,
            degrees,
        });
    }
    if let Some(m) = options.get("matrix") {
        kind = Some(Kind::Matrix {
            row_major: match m.as_str() {
                Some("rows") => true,
                Some("columns") => false,
                _ => {
                    return Err(format!(
                        "loadSeries: matrix must be 'rows' or 'columns', got {m}"
                    ));
                }
            },
        });
    }
    if let Some(r) = options.get("rotvec") {
        if r.as_bool() != Some(true) {
            return Err(format!("loadSeries: rotvec must be true, got {r}"));
        }
        kind = Some(Kind::RotationVector);
    }
    Ok(kind)
}
