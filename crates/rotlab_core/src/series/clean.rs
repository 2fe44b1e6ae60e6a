//! Cleaning a recorded series: separate passes, each reporting what it did. None of them is
//! needed for the rotations themselves (q and −q are one rotation, a quaternion off the unit
//! sphere is normalised before use); they make the recorded *numbers* continuous and unit, so
//! plots stop jumping.
//!
//! Every pass works on a copy: [`clean`] takes the series as recorded and returns a cleaned one,
//! so turning a pass off is cleaning the recording again without it. For a long recording,
//! [`super::rows`] gives the same values row by row without the copy.

use glam::DQuat;

use super::Series;
use super::rows::{Cleaning, LockSpans, step_speed};
use crate::{EulerAngles, EulerConvention, Rotation};

/// A step in time this many times the median step or more is flagged as a gap.
pub const GAP_FACTOR: f64 = 3.0;

/// Flips the sign of every quaternion whose dot product with the (already fixed) previous one is
/// negative: q and −q are the same rotation, and a recorder (or a conversion that keeps w ≥ 0)
/// may switch between them from one row to the next. Returns how many were flipped.
///
/// ```
/// use rotlab_core::series::clean::sign_continuity;
/// use rotlab_core::{Axis, Rotation};
/// // A turn about z through 180°, recorded with w ≥ 0: the sign switches after 180°.
/// let mut q: Vec<_> = (0..8)
///     .map(|k| Rotation::elementary(Axis::Z, 0.5 * f64::from(k)).canonical().quat())
///     .collect();
/// // Row 7 (3.5 rad, past π) was stored as −q to keep w ≥ 0:
/// assert!(q[7].dot(q[6]) < 0.0);
/// assert_eq!(sign_continuity(&mut q), 1);
/// assert!(q.windows(2).all(|w| w[1].dot(w[0]) >= 0.0));
/// ```
#[must_use = "the count of flips is the pass's report"]
pub fn sign_continuity(quats: &mut [DQuat]) -> usize {
    let mut fix = SignFix::default();
    let mut flips = 0;
    for q in quats.iter_mut() {
        let flipped;
        (*q, flipped) = fix.next(*q);
        flips += usize::from(flipped);
    }
    flips
}

/// [`sign_continuity`] row by row: fed the quaternions in order, says which to flip.
#[derive(Clone, Copy, Debug, Default)]
pub struct SignFix {
    /// The previous row, as fixed.
    prev: Option<DQuat>,
}

impl SignFix {
    /// The next row as fixed (−q if its dot product with the fixed previous row is negative), and
    /// whether it was flipped.
    #[must_use]
    pub fn next(&mut self, q: DQuat) -> (DQuat, bool) {
        let flip = self.prev.is_some_and(|p| q.dot(p) < 0.0);
        let q = if flip { -q } else { q };
        self.prev = Some(q);
        (q, flip)
    }
}

/// `q` scaled to unit length (unchanged if it is zero), and its norm: the step of [`renormalise`].
#[must_use]
pub fn unit(q: DQuat) -> (DQuat, f64) {
    let n = q.length();
    (if n > 0.0 { q / n } else { q }, n)
}

/// Scales every quaternion to unit length. Returns the worst norm error `|‖q‖ − 1|` found.
///
/// ```
/// use rotlab_core::series::clean::renormalise;
/// use rotlab_core::DQuat;
/// let mut q = vec![DQuat::from_xyzw(0.0, 0.0, 0.0, 1.002), DQuat::from_xyzw(0.6, 0.0, 0.0, 0.8)];
/// let worst = renormalise(&mut q);
/// assert!((worst - 0.002).abs() < 1e-12);
/// assert!(q.iter().all(|q| (q.length() - 1.0).abs() < 1e-15));
/// ```
#[must_use = "the worst norm error is the pass's report"]
pub fn renormalise(quats: &mut [DQuat]) -> f64 {
    let mut worst = 0.0_f64;
    for q in quats.iter_mut() {
        let n;
        (*q, n) = unit(*q);
        worst = worst.max((n - 1.0).abs());
    }
    worst
}

/// The worst norm error `|‖q‖ − 1|` of the quaternions, changing nothing.
///
/// ```
/// use rotlab_core::series::clean::worst_norm_error;
/// use rotlab_core::DQuat;
/// assert_eq!(worst_norm_error(&[DQuat::from_xyzw(0.0, 0.0, 0.0, 0.5)]), 0.5);
/// ```
#[must_use]
pub fn worst_norm_error(quats: &[DQuat]) -> f64 {
    quats
        .iter()
        .fold(0.0_f64, |w, q| w.max((q.length() - 1.0).abs()))
}

/// Unwraps each of the three angle columns (radians): adds the multiple of 2π that brings every
/// angle within π of the one before it, so a turn past ±180° goes on to 181° instead of jumping
/// to −179°. Returns how many jumps were removed (each angle of each row counts once).
///
/// ```
/// use rotlab_core::series::clean::unwrap_angles;
/// use std::f64::consts::PI;
/// let mut a = vec![[0.0, 0.0, PI - 0.1], [0.0, 0.0, -PI + 0.1], [0.0, 0.0, -PI + 0.3]];
/// assert_eq!(unwrap_angles(&mut a), 1);
/// assert!((a[1][2] - (PI + 0.1)).abs() < 1e-12);
/// assert!((a[2][2] - (PI + 0.3)).abs() < 1e-12);
/// ```
#[must_use = "the count of jumps removed is the pass's report"]
pub fn unwrap_angles(angles: &mut [[f64; 3]]) -> usize {
    let mut unwrap = Unwrap::default();
    for a in angles.iter_mut() {
        *a = unwrap.next(*a);
    }
    unwrap.jumps
}

/// [`unwrap_angles`] row by row: fed the angles in order, returns them unwrapped.
#[derive(Clone, Copy, Debug, Default)]
pub struct Unwrap {
    /// The multiple of 2π added to each column from now on.
    offset: [f64; 3],
    /// The previous row, unwrapped.
    prev: Option<[f64; 3]>,
    /// Jumps removed so far (each angle of each row counts once).
    pub jumps: usize,
}

impl Unwrap {
    /// The next row's angles (radians), unwrapped against the previous row.
    #[must_use]
    pub fn next(&mut self, mut angles: [f64; 3]) -> [f64; 3] {
        use std::f64::consts::{PI, TAU};
        if let Some(prev) = self.prev {
            for k in 0..3 {
                let raw = angles[k] + self.offset[k];
                let step = raw - prev[k];
                if step.abs() > PI {
                    let turns = (step / TAU).round();
                    self.offset[k] -= turns * TAU;
                    self.jumps += 1;
                }
                angles[k] += self.offset[k];
            }
        }
        self.prev = Some(angles);
        angles
    }
}

/// A step in time much longer than the others (or one that does not go forward).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gap {
    /// The row after the gap (0-based).
    pub row: usize,
    /// The time of the row before it (seconds).
    pub start: f64,
    /// The step (seconds; ≤ 0 if time went backwards or stood still).
    pub length: f64,
}

/// The gaps in time of a series.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Gaps {
    /// The median step (seconds).
    pub median_step: f64,
    /// Steps of [`GAP_FACTOR`] × the median or more, and steps ≤ 0, in row order.
    pub gaps: Vec<Gap>,
}

/// Flags the steps in `time` that are [`GAP_FACTOR`] times the median step or longer, and those
/// that do not go forward.
///
/// ```
/// use rotlab_core::series::clean::time_gaps;
/// let g = time_gaps(&[0.0, 0.01, 0.02, 0.5, 0.51, 0.50]);
/// assert_eq!(g.median_step, 0.01);
/// assert_eq!(g.gaps.len(), 2);
/// assert_eq!(g.gaps[0].row, 3);
/// assert!((g.gaps[0].length - 0.48).abs() < 1e-12);
/// assert!(g.gaps[1].length < 0.0);
/// ```
#[must_use]
pub fn time_gaps(time: &[f64]) -> Gaps {
    let mut steps: Vec<f64> = time.windows(2).map(|w| w[1] - w[0]).collect();
    if steps.is_empty() {
        return Gaps::default();
    }
    let gaps = |median: f64| {
        time.windows(2)
            .enumerate()
            .filter_map(|(i, w)| {
                let length = w[1] - w[0];
                (length <= 0.0 || length >= GAP_FACTOR * median).then_some(Gap {
                    row: i + 1,
                    start: w[0],
                    length,
                })
            })
            .collect()
    };
    let k = steps.len() / 2;
    let median = *steps.select_nth_unstable_by(k, f64::total_cmp).1;
    Gaps {
        median_step: median,
        gaps: gaps(median),
    }
}

/// Which passes [`clean`] runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Passes {
    /// [`renormalise`].
    pub renormalise: bool,
    /// [`sign_continuity`].
    pub sign: bool,
}

impl Default for Passes {
    fn default() -> Self {
        Self {
            renormalise: true,
            sign: true,
        }
    }
}

/// What [`clean`] found and did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    /// The worst norm error of the recording (measured whether or not it was fixed).
    pub worst_norm_error: f64,
    /// Whether the quaternions were renormalised.
    pub renormalised: bool,
    /// Rows whose sign was flipped (`None`: the pass was off).
    pub flips: Option<usize>,
    /// Sign switches in the recording: adjacent rows with a negative dot product (counted
    /// whether or not they were fixed).
    pub switches: usize,
    /// The gaps in time (flagged, never changed).
    pub gaps: Gaps,
}

/// Runs the chosen passes on a copy of `series` (renormalisation, then sign continuity), and
/// reports; the gaps are only flagged.
///
/// ```
/// use rotlab_core::series::{clean, Series};
/// use rotlab_core::DQuat;
/// let s = Series {
///     time: vec![0.0, 1.0],
///     quats: vec![DQuat::from_xyzw(0.0, 0.0, 0.0, 2.0), DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0)],
/// };
/// let (c, report) = clean::clean(&s, clean::Passes::default());
/// assert_eq!(report.flips, Some(1));
/// assert_eq!(report.worst_norm_error, 1.0);
/// assert_eq!(c.quats, vec![DQuat::IDENTITY; 2]);
/// let (raw, _) = clean::clean(&s, clean::Passes { renormalise: false, sign: false });
/// assert_eq!(raw, s); // every pass off: the recording as it was
/// ```
#[must_use]
pub fn clean(series: &Series, passes: Passes) -> (Series, Report) {
    let (cleaning, report) = Cleaning::new(series, passes);
    (cleaning.apply(series), report)
}

/// The Euler angles (radians) of every row in `convention` (the core's [`Rotation::to_euler`]),
/// unwrapped if asked ([`unwrap_angles`]; the count of jumps removed is returned), and each row's
/// distance to gimbal lock (radians).
///
/// ```
/// use rotlab_core::series::clean::euler_angles;
/// use rotlab_core::{Axis, EulerConvention, Rotation};
/// let q: Vec<_> = [3.0, -3.0].iter().map(|&a| Rotation::elementary(Axis::Z, a).quat()).collect();
/// let (angles, margins, jumps) = euler_angles(&q, EulerConvention::NOTES_XYZ, true);
/// assert_eq!(jumps, 1);
/// assert!((angles[1][2] - (std::f64::consts::TAU - 3.0)).abs() < 1e-12);
/// assert!((margins[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
#[must_use]
pub fn euler_angles(
    quats: &[DQuat],
    convention: EulerConvention,
    unwrap: bool,
) -> (Vec<[f64; 3]>, Vec<f64>, usize) {
    let mut angles = Vec::with_capacity(quats.len());
    let mut margins = Vec::with_capacity(quats.len());
    let mut unwrapping = unwrap.then(Unwrap::default);
    for &q in quats {
        let e = euler_of(q, convention);
        angles.push(match &mut unwrapping {
            Some(u) => u.next(e.angles),
            None => e.angles,
        });
        margins.push(e.gimbal.margin);
    }
    (angles, margins, unwrapping.map_or(0, |u| u.jumps))
}

/// The Euler angles of one recorded quaternion in `convention` (normalised first; a zero
/// quaternion reads as the identity).
#[must_use]
pub fn euler_of(q: DQuat, convention: EulerConvention) -> EulerAngles {
    Rotation::from_dquat(q)
        .unwrap_or_default()
        .to_euler(convention)
}

/// The time spans (seconds, first and last row's time) in which the gimbal margin is below
/// `within` radians: the moments near gimbal lock.
///
/// ```
/// use rotlab_core::series::clean::lock_spans;
/// let t = [0.0, 1.0, 2.0, 3.0, 4.0];
/// let margins = [1.0, 0.01, 0.0, 0.5, 0.02];
/// assert_eq!(lock_spans(&t, &margins, 0.05), vec![(1.0, 2.0), (4.0, 4.0)]);
/// ```
#[must_use]
pub fn lock_spans(time: &[f64], margins: &[f64], within: f64) -> Vec<(f64, f64)> {
    let mut spans = LockSpans::new(within);
    for (&t, &m) in time.iter().zip(margins) {
        spans.push(t, m);
    }
    spans.spans
}

/// |ω| (radians per second) of every row: the mean angular velocity of the step to the next row
/// ([`crate::space::AngularVelocity::between`]); the last row repeats the one before, and a step that does not
/// go forward in time gives 0.
///
/// ```
/// use rotlab_core::series::{clean::angular_speed, Series};
/// use rotlab_core::{Axis, Rotation};
/// let quats = (0..3).map(|k| Rotation::elementary(Axis::X, 0.1 * f64::from(k)).quat()).collect();
/// let s = Series { time: vec![0.0, 0.5, 1.0], quats };
/// let w = angular_speed(&s);
/// assert!(w.iter().all(|w| (w - 0.2).abs() < 1e-12));
/// ```
#[must_use]
pub fn angular_speed(series: &Series) -> Vec<f64> {
    let mut out: Vec<f64> = series
        .quats
        .windows(2)
        .zip(series.time.windows(2))
        .map(|(q, t)| step_speed(q[0], q[1], t[1] - t[0]))
        .collect();
    if let Some(&last) = out.last() {
        out.push(last);
    } else if !series.quats.is_empty() {
        out.push(0.0);
    }
    out
}
