//! Column detection: what a header's names, or the columns' count and values, say each column
//! holds.

use super::super::{Kind, Mapping, TimeColumn};
use crate::EulerConvention;
use crate::text::QuatOrder;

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
