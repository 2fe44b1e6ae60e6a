//! The cleaned recording and what is derived from it, **row by row, without a copy**.
//!
//! A 10⁶-row recording is 40 MB of `f64`; a cleaned copy, the Euler angles, the gimbal margins
//! and |ω| as vectors beside it would add 80 MB more (the series lab measured 135 MiB of wasm
//! memory that way). [`Cleaning`] keeps what the passes decided (one bit a row for the sign) and
//! applies it to a row when asked, and [`Rows`] walks the rows once, giving each row's cleaned
//! quaternion, Euler angles (unwrapped if asked), gimbal margin and |ω|. Every value is the one
//! the whole-series functions of [`super::clean`] give, bit for bit (they are built on the same
//! steps; `tests.rs` compares them).

use glam::DQuat;

use super::Series;
use super::clean::{Passes, Report, SignFix, Unwrap, time_gaps, unit};
use crate::space::AngularVelocity;
use crate::{EulerConvention, Rotation};

/// What the cleaning passes decided for a series, applied to a row when asked
/// ([`Self::quat`]): renormalisation (no state), then sign continuity (a bit a row).
///
/// ```
/// use rotlab_core::series::{clean, rows::Cleaning, Series};
/// use rotlab_core::DQuat;
/// let s = Series {
///     time: vec![0.0, 1.0],
///     quats: vec![DQuat::from_xyzw(0.0, 0.0, 0.0, 2.0), DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0)],
/// };
/// let (cleaning, report) = Cleaning::new(&s, clean::Passes::default());
/// assert_eq!(report.flips, Some(1));
/// assert_eq!(cleaning.quat(&s, 1), DQuat::IDENTITY);
/// assert_eq!(cleaning.apply(&s), clean::clean(&s, clean::Passes::default()).0);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Cleaning {
    renormalise: bool,
    /// Bit `i % 64` of word `i / 64`: row `i` is flipped (empty when the sign pass is off).
    flipped: Vec<u64>,
}

impl Cleaning {
    /// Runs the chosen passes over `series` once (keeping only their decisions) and reports.
    #[must_use]
    pub fn new(series: &Series, passes: Passes) -> (Self, Report) {
        let mut flipped = Vec::new();
        if passes.sign {
            flipped.resize(series.len().div_ceil(64), 0);
        }
        let (mut worst, mut switches, mut flips) = (0.0_f64, 0, 0);
        let mut fix = SignFix::default();
        let mut before: Option<DQuat> = None;
        for (i, &raw) in series.quats.iter().enumerate() {
            let (normalised, n) = unit(raw);
            worst = worst.max((n - 1.0).abs());
            let q = if passes.renormalise { normalised } else { raw };
            if before.is_some_and(|p| q.dot(p) < 0.0) {
                switches += 1;
            }
            before = Some(q);
            if passes.sign && fix.next(q).1 {
                flipped[i / 64] |= 1 << (i % 64);
                flips += 1;
            }
        }
        let report = Report {
            worst_norm_error: worst,
            renormalised: passes.renormalise,
            flips: passes.sign.then_some(flips),
            switches,
            gaps: time_gaps(&series.time),
        };
        (
            Self {
                renormalise: passes.renormalise,
                flipped,
            },
            report,
        )
    }

    /// Row `i` of `series` as cleaned (`series` must be the one this was made from).
    ///
    /// # Panics
    /// If `i` is not a row of `series`.
    #[must_use]
    pub fn quat(&self, series: &Series, i: usize) -> DQuat {
        let raw = series.quats[i];
        let q = if self.renormalise { unit(raw).0 } else { raw };
        let flip = self
            .flipped
            .get(i / 64)
            .is_some_and(|word| word >> (i % 64) & 1 == 1);
        if flip { -q } else { q }
    }

    /// The cleaned series as a copy (what the export writes).
    #[must_use]
    pub fn apply(&self, series: &Series) -> Series {
        Series {
            time: series.time.clone(),
            quats: (0..series.len()).map(|i| self.quat(series, i)).collect(),
        }
    }
}

/// The moments near gimbal lock, fed row by row: time spans (first and last row's time) in which
/// the margin stays below `within` radians ([`super::clean::lock_spans`]).
#[derive(Clone, Debug, Default)]
pub struct LockSpans {
    within: f64,
    open: bool,
    /// The spans so far.
    pub spans: Vec<(f64, f64)>,
}

impl LockSpans {
    /// Spans of margins below `within` radians.
    #[must_use]
    pub fn new(within: f64) -> Self {
        Self {
            within,
            ..Self::default()
        }
    }

    /// The next row: its time (seconds) and gimbal margin (radians).
    pub fn push(&mut self, t: f64, margin: f64) {
        if margin < self.within {
            match (self.open, self.spans.last_mut()) {
                (true, Some(last)) => last.1 = t,
                _ => self.spans.push((t, t)),
            }
            self.open = true;
        } else {
            self.open = false;
        }
    }
}

/// |ω| (radians per second) of the step from `q0` to `q1` taking `dt` seconds: the mean angular
/// velocity ([`AngularVelocity::between`]); 0 for a step that does not go forward in time.
#[must_use]
pub fn step_speed(q0: DQuat, q1: DQuat, dt: f64) -> f64 {
    if dt > 0.0 {
        let rotation = |q: DQuat| Rotation::from_dquat(q).unwrap_or_default();
        AngularVelocity::between(&rotation(q0), &rotation(q1), dt)
            .world
            .length()
    } else {
        0.0
    }
}

/// One row of a recording as cleaned, with what is derived from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Row {
    /// Seconds, as recorded.
    pub t: f64,
    /// The quaternion as cleaned ([`Cleaning::quat`]).
    pub quat: DQuat,
    /// Its Euler angles (radians) in the convention asked for, unwrapped if asked.
    pub angles: [f64; 3],
    /// Its distance to gimbal lock (radians).
    pub margin: f64,
    /// |ω| (radians per second) of the step to the next row; the last row repeats the one
    /// before it (0 for a single row).
    pub speed: f64,
}

/// The rows of a recording as cleaned, one at a time ([`Row`]).
///
/// ```
/// use rotlab_core::series::{clean, rows::{Cleaning, Rows}, Series};
/// use rotlab_core::{Axis, EulerConvention, Rotation};
/// let quats = [3.0, -3.0].iter().map(|&a| Rotation::elementary(Axis::Z, a).quat()).collect();
/// let s = Series { time: vec![0.0, 1.0], quats };
/// let (cleaning, _) = Cleaning::new(&s, clean::Passes::default());
/// let mut rows = Rows::new(&s, &cleaning, EulerConvention::NOTES_XYZ, true);
/// let angles: Vec<[f64; 3]> = rows.by_ref().map(|r| r.angles).collect();
/// assert_eq!(rows.jumps(), 1); // −3 rad went on as 2π − 3
/// assert!((angles[1][2] - (std::f64::consts::TAU - 3.0)).abs() < 1e-12);
/// ```
#[derive(Debug)]
pub struct Rows<'a> {
    series: &'a Series,
    cleaning: &'a Cleaning,
    convention: EulerConvention,
    unwrap: Option<Unwrap>,
    i: usize,
    /// Row `i`'s cleaned quaternion (read ahead for the step to it).
    next: Option<DQuat>,
    /// The speed of the step before row `i` (what the last row repeats).
    last_speed: f64,
}

impl<'a> Rows<'a> {
    /// The rows of `series` cleaned by `cleaning`, their angles in `convention`, unwrapped if
    /// `unwrap`.
    #[must_use]
    pub fn new(
        series: &'a Series,
        cleaning: &'a Cleaning,
        convention: EulerConvention,
        unwrap: bool,
    ) -> Self {
        Self {
            series,
            cleaning,
            convention,
            unwrap: unwrap.then(Unwrap::default),
            i: 0,
            next: None,
            last_speed: 0.0,
        }
    }

    /// How many angle jumps unwrapping has removed so far (0 when not unwrapping).
    #[must_use]
    pub fn jumps(&self) -> usize {
        self.unwrap.map_or(0, |u| u.jumps)
    }
}

impl Iterator for Rows<'_> {
    type Item = Row;

    fn next(&mut self) -> Option<Row> {
        let (s, i) = (self.series, self.i);
        if i >= s.len() {
            return None;
        }
        let quat = self.next.take().unwrap_or_else(|| self.cleaning.quat(s, i));
        let speed = if i + 1 < s.len() {
            let after = self.cleaning.quat(s, i + 1);
            self.next = Some(after);
            self.last_speed = step_speed(quat, after, s.time[i + 1] - s.time[i]);
            self.last_speed
        } else {
            self.last_speed
        };
        let e = super::clean::euler_of(quat, self.convention);
        let angles = match &mut self.unwrap {
            Some(u) => u.next(e.angles),
            None => e.angles,
        };
        self.i += 1;
        Some(Row {
            t: s.time[i],
            quat,
            angles,
            margin: e.gimbal.margin,
            speed,
        })
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.series.len() - self.i;
        (left, Some(left))
    }
}
