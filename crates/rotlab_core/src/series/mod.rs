//! Recorded orientation time series: reading them from text, cleaning them, writing them back.
//!
//! A [`Series`] is a list of times (seconds) and quaternions (w, x, y, z, **as recorded**: not
//! normalised, signs as given), whatever the columns held: quaternions, Euler angles, 3×3
//! matrices or rotation vectors are turned into quaternions by the core's own conversions
//! ([`Rotation::from_euler`], [`crate::nearest_rotation`], [`Rotation::from_rotation_vector`]).
//!
//! - [`parse()`]: CSV, TSV, whitespace columns or JSON lines, with or without a header, fed in
//!   chunks ([`SeriesParser`]); the columns are detected ([`detect`]) into a [`Mapping`] that a
//!   user can change. A bad row gives a [`RowError`] naming its row (the line of the text,
//!   counted from 1, the header included) and its column; the rows that parsed are kept.
//! - [`clean`]: separate passes, each reporting what it did: quaternion sign continuity,
//!   renormalisation, Euler unwrapping, gaps in time.
//! - [`rows`]: the cleaned rows and what is derived from them (angles, margins, |ω|) one at a
//!   time, without a copy of a long recording.
//! - [`export`]: CSV that reads back to the same series bit for bit.
//! - [`device`]: the W3C `DeviceOrientationEvent` angles as a rotation.

pub mod clean;
pub mod device;
pub mod export;
pub mod parse;
pub mod rows;

#[cfg(test)]
mod tests;

use glam::DQuat;

use crate::text::QuatOrder;
use crate::{EulerConvention, Rotation};

pub use parse::{Import, RowError, SeriesParser, detect, parse};

/// An orientation time series: `time[i]` (seconds) and the quaternion `quats[i]` recorded then.
///
/// The quaternions are `world_from_body` rotations (active, rotlab's convention) kept as they
/// were read: a recorded quaternion may be off the unit sphere by its rounding, and may change
/// sign from one row to the next ([`clean`] fixes both, and says how much).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// Seconds, in the order of the rows (not checked to increase: [`clean::time_gaps`] says).
    pub time: Vec<f64>,
    /// The quaternions as recorded (nonzero and finite; unit only up to the input's rounding).
    pub quats: Vec<DQuat>,
}

impl Series {
    /// The number of rows.
    #[must_use]
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether there are no rows.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Seconds from the first row to the last (0 for fewer than two rows).
    ///
    /// ```
    /// use rotlab_core::series::Series;
    /// use rotlab_core::DQuat;
    /// let s = Series { time: vec![1.5, 2.0, 4.0], quats: vec![DQuat::IDENTITY; 3] };
    /// assert_eq!(s.duration(), 2.5);
    /// ```
    #[must_use]
    pub fn duration(&self) -> f64 {
        match (self.time.first(), self.time.last()) {
            (Some(a), Some(b)) => b - a,
            _ => 0.0,
        }
    }

    /// The row shown at time `t`: the last row whose time is at most `t` (the first row before
    /// the start). Times that do not increase are searched as if sorted up to there.
    ///
    /// ```
    /// use rotlab_core::series::Series;
    /// use rotlab_core::DQuat;
    /// let s = Series { time: vec![0.0, 0.1, 0.2], quats: vec![DQuat::IDENTITY; 3] };
    /// assert_eq!(s.row_at(0.15), Some(1));
    /// assert_eq!(s.row_at(-1.0), Some(0));
    /// assert_eq!(s.row_at(9.0), Some(2));
    /// ```
    #[must_use]
    pub fn row_at(&self, t: f64) -> Option<usize> {
        if self.is_empty() {
            return None;
        }
        Some(self.time.partition_point(|&x| x <= t).saturating_sub(1))
    }

    /// The orientation at time `t`: slerp between the rows either side (the core's
    /// [`Rotation::powf`] of the step), the shorter way round whatever the recorded signs.
    ///
    /// ```
    /// use rotlab_core::series::Series;
    /// use rotlab_core::{Axis, Rotation};
    /// let a = Rotation::IDENTITY;
    /// let b = Rotation::elementary(Axis::Z, 1.0);
    /// let s = Series { time: vec![0.0, 2.0], quats: vec![a.quat(), -b.quat()] };
    /// let half = s.rotation_at(1.0).unwrap();
    /// assert!(half.approx_eq(&Rotation::elementary(Axis::Z, 0.5), 1e-14));
    /// ```
    #[must_use]
    pub fn rotation_at(&self, t: f64) -> Option<Rotation> {
        let i = self.row_at(t)?;
        let a = Rotation::from_dquat(self.quats[i]).ok()?;
        let Some((&t1, &q1)) = self.time.get(i + 1).zip(self.quats.get(i + 1)) else {
            return Some(a);
        };
        let t0 = self.time[i];
        if t <= t0 || t1 <= t0 {
            return Some(a);
        }
        let b = Rotation::from_dquat(q1).ok()?;
        let f = ((t - t0) / (t1 - t0)).min(1.0);
        Some((b * a.inverse()).canonical().powf(f) * a)
    }
}

/// Where the time of a row comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TimeColumn {
    /// No time column: the row index is the time (row 0 at 0 s, 1 s apart).
    RowIndex,
    /// Seconds in the given column (0-based).
    Seconds(usize),
    /// Milliseconds in the given column (0-based).
    Millis(usize),
}

/// What the orientation columns hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A quaternion; the columns are in the order given (w first, or w last).
    Quaternion(QuatOrder),
    /// Three Euler angles: angle i belongs to letter i of the convention.
    Euler {
        /// The convention (any of the 24).
        convention: EulerConvention,
        /// Degrees (else radians).
        degrees: bool,
    },
    /// A 3×3 matrix, `row_major`: m11, m12, m13, m21, …; else column by column.
    Matrix {
        /// The entries are written row by row.
        row_major: bool,
    },
    /// A rotation vector θ·u (radians).
    RotationVector,
}

impl Kind {
    /// How many columns it takes.
    #[must_use]
    pub fn width(self) -> usize {
        match self {
            Kind::Quaternion(_) => 4,
            Kind::Euler { .. } | Kind::RotationVector => 3,
            Kind::Matrix { .. } => 9,
        }
    }

    /// The names of its components in column order (`w, x, y, z`, `α, β, γ`, `m11 …`).
    #[must_use]
    pub fn component_names(self) -> Vec<String> {
        match self {
            Kind::Quaternion(QuatOrder::Wxyz) => ["w", "x", "y", "z"].map(String::from).to_vec(),
            Kind::Quaternion(QuatOrder::Xyzw) => ["x", "y", "z", "w"].map(String::from).to_vec(),
            Kind::Euler { .. } => EulerConvention::ANGLE_NAMES.map(String::from).to_vec(),
            Kind::RotationVector => ["θux", "θuy", "θuz"].map(String::from).to_vec(),
            Kind::Matrix { row_major } => (0..9)
                .map(|k| {
                    let (r, c) = if row_major {
                        (k / 3, k % 3)
                    } else {
                        (k % 3, k / 3)
                    };
                    format!("m{}{}", r + 1, c + 1)
                })
                .collect(),
        }
    }

    /// The rotation of one row's components (in column order).
    ///
    /// # Errors
    /// A zero quaternion, a matrix further than 0.01 (Frobenius) from every rotation, a value that
    /// is not finite.
    ///
    /// ```
    /// use rotlab_core::series::Kind;
    /// use rotlab_core::text::QuatOrder;
    /// use rotlab_core::EulerConvention;
    /// let q = Kind::Quaternion(QuatOrder::Xyzw).quat_of(&[0.0, 0.0, 0.6, 0.8])?;
    /// assert_eq!((q.w, q.z), (0.8, 0.6));
    /// let e = Kind::Euler { convention: EulerConvention::NOTES_XYZ, degrees: true };
    /// let q = e.quat_of(&[0.0, 0.0, 90.0])?;
    /// assert!((q.z - 0.5f64.sqrt()).abs() < 1e-15);
    /// # Ok::<(), rotlab_core::RotationError>(())
    /// ```
    pub fn quat_of(self, v: &[f64]) -> Result<DQuat, crate::RotationError> {
        match self {
            Kind::Quaternion(order) => {
                let [w, x, y, z] = match order {
                    QuatOrder::Wxyz => [v[0], v[1], v[2], v[3]],
                    QuatOrder::Xyzw => [v[3], v[0], v[1], v[2]],
                };
                // Checked for zero and finiteness by the core; kept as recorded.
                Rotation::from_quat_wxyz([w, x, y, z])?;
                Ok(DQuat::from_xyzw(x, y, z, w))
            }
            Kind::Euler {
                convention,
                degrees,
            } => {
                let a = [v[0], v[1], v[2]];
                let a = if degrees { a.map(f64::to_radians) } else { a };
                Ok(Rotation::from_euler(convention, a)?.quat())
            }
            Kind::RotationVector => {
                Ok(Rotation::from_rotation_vector(glam::DVec3::new(v[0], v[1], v[2]))?.quat())
            }
            Kind::Matrix { row_major } => {
                let mut cols = [0.0; 9];
                cols.copy_from_slice(&v[..9]);
                let m = glam::DMat3::from_cols_array(&cols);
                // Column-major entries are the columns already; row-major ones are the rows.
                let m = if row_major { m.transpose() } else { m };
                let (r, distance) = crate::nearest_rotation(m)?;
                if distance > MATRIX_SNAP {
                    return Err(crate::RotationError::value(format!(
                        "not a rotation matrix: {distance:.3} from the nearest rotation (at most {MATRIX_SNAP} is snapped)"
                    )));
                }
                Ok(r.quat())
            }
        }
    }
}

/// How far (Frobenius norm) a recorded matrix may be from a rotation and still be read as the
/// nearest one: recorders print 4 to 6 decimals, which puts a rotation up to ~1e-4 off.
pub const MATRIX_SNAP: f64 = 0.01;

/// Which columns hold what. [`detect`] proposes one; the user may change it and parse again.
#[derive(Clone, Debug, PartialEq)]
pub struct Mapping {
    /// Where each row's time comes from.
    pub time: TimeColumn,
    /// What the orientation columns hold.
    pub kind: Kind,
    /// The 0-based columns of the components, in the order of [`Kind::component_names`]
    /// (`kind.width()` of them).
    pub columns: Vec<usize>,
}

impl Mapping {
    /// A mapping whose components sit in consecutive columns from `first`.
    ///
    /// ```
    /// use rotlab_core::series::{Kind, Mapping, TimeColumn};
    /// use rotlab_core::text::QuatOrder;
    /// let m = Mapping::consecutive(TimeColumn::Seconds(0), Kind::Quaternion(QuatOrder::Wxyz), 1);
    /// assert_eq!(m.columns, vec![1, 2, 3, 4]);
    /// ```
    #[must_use]
    pub fn consecutive(time: TimeColumn, kind: Kind, first: usize) -> Self {
        Self {
            time,
            kind,
            columns: (first..first + kind.width()).collect(),
        }
    }

    /// In words: "time in s (column 1); quaternion w, x, y, z (columns 2–5)".
    #[must_use]
    pub fn describe(&self) -> String {
        let time = match self.time {
            TimeColumn::RowIndex => "no time column (row index, 1 s apart)".to_owned(),
            TimeColumn::Seconds(c) => format!("time in s (column {})", c + 1),
            TimeColumn::Millis(c) => format!("time in ms (column {})", c + 1),
        };
        let what = match self.kind {
            Kind::Quaternion(QuatOrder::Wxyz) => "quaternion w, x, y, z".to_owned(),
            Kind::Quaternion(QuatOrder::Xyzw) => "quaternion x, y, z, w".to_owned(),
            Kind::Euler {
                convention,
                degrees,
            } => format!(
                "Euler angles {} in {}",
                convention.name(),
                if degrees { "degrees" } else { "radians" }
            ),
            Kind::Matrix { row_major: true } => "matrix row by row".to_owned(),
            Kind::Matrix { row_major: false } => "matrix column by column".to_owned(),
            Kind::RotationVector => "rotation vector (radians)".to_owned(),
        };
        let cols: Vec<String> = self.columns.iter().map(|c| (c + 1).to_string()).collect();
        format!("{time}; {what} (columns {})", cols.join(", "))
    }
}
