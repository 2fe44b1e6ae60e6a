//! The rotation that best takes one set of vectors to another (Wahba's
//! problem), as `SciPy`'s `Rotation.align_vectors(a=after, b=before)`.

use glam::{DMat3, DQuat, DVec3};

use crate::matrix::maximise_trace;
use crate::rotation::robust_length;
use crate::{Rotation, RotationError};

/// Directions closer than this (sine of the angle between them) count as
/// lying on one line.
const COLLINEAR_SINE: f64 = 1e-10;

/// A vector before and after the unknown rotation, with a weight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VectorPair {
    /// The vector before rotating (`SciPy`'s `b`).
    pub before: DVec3,
    /// The vector after rotating (`SciPy`'s `a`).
    pub after: DVec3,
    /// How much this pair counts (≥ 0).
    pub weight: f64,
}

impl VectorPair {
    /// A pair with weight 1.
    #[must_use]
    pub fn new(before: DVec3, after: DVec3) -> Self {
        Self {
            before,
            after,
            weight: 1.0,
        }
    }
}

/// The best rotation and how well it fits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment {
    /// `R` minimising `Σ wᵢ‖afterᵢ − R·beforeᵢ‖²`.
    pub rotation: Rotation,
    /// The weighted root-mean-square residual `√(Σ wᵢ‖aᵢ − R bᵢ‖² / Σ wᵢ)`.
    pub rms: f64,
    /// `SciPy`'s `rssd`: `√(Σ wᵢ‖aᵢ − R bᵢ‖²)`.
    pub rssd: f64,
}

/// The rotation `R` minimising `Σ wᵢ‖afterᵢ − R·beforeᵢ‖²` (vectors are not
/// normalised, so longer vectors count more, as in `SciPy`).
///
/// With one pair (of nonzero weight) the answer is the smallest rotation
/// taking `before`'s direction to `after`'s (a half turn for opposite
/// directions). With more it is Davenport's q-method: the dominant
/// eigenvector of the 4×4 matrix built from `B = Σ wᵢ aᵢ bᵢᵀ`.
///
/// # Errors
///
/// If there are no pairs, a vector or weight is not finite, a weight is
/// negative, a vector is zero, every weight is zero, or (with two or more
/// pairs) all `before` or all `after` vectors lie on one line, which leaves
/// the rotation about that line undetermined.
///
/// ```
/// use rotlab_core::align::{align_vectors, VectorPair};
/// use rotlab_core::{Axis, DVec3, Rotation};
/// let r = Rotation::elementary(Axis::Z, 0.5) * Rotation::elementary(Axis::X, -1.0);
/// let pairs: Vec<VectorPair> = [DVec3::X, DVec3::Y, DVec3::new(1.0, 1.0, 1.0)]
///     .map(|b| VectorPair::new(b, r.apply(b)))
///     .to_vec();
/// let found = align_vectors(&pairs)?;
/// assert!(found.rotation.approx_eq(&r, 1e-14) && found.rms < 1e-14);
/// # Ok::<(), rotlab_core::RotationError>(())
/// ```
pub fn align_vectors(pairs: &[VectorPair]) -> Result<Alignment, RotationError> {
    if pairs.is_empty() {
        return Err(RotationError::alignment("no vector pairs given"));
    }
    for (i, p) in pairs.iter().enumerate() {
        check_pair(i + 1, p)?;
    }
    let used: Vec<VectorPair> = pairs.iter().copied().filter(|p| p.weight > 0.0).collect();
    let rotation = match used.as_slice() {
        [] => return Err(RotationError::alignment("all weights are zero")),
        [one] => shortest_arc(one.before, one.after),
        _ => {
            check_spread(used.iter().map(|p| p.before), "before")?;
            check_spread(used.iter().map(|p| p.after), "after")?;
            davenport(&used)
        }
    };
    let total: f64 = pairs.iter().map(|p| p.weight).sum();
    let sq: f64 = pairs
        .iter()
        .map(|p| p.weight * (p.after - rotation.apply(p.before)).length_squared())
        .sum();
    Ok(Alignment {
        rotation,
        rms: (sq / total).sqrt(),
        rssd: sq.sqrt(),
    })
}

fn check_pair(n: usize, p: &VectorPair) -> Result<(), RotationError> {
    if !(p.before.is_finite() && p.after.is_finite() && p.weight.is_finite()) {
        return Err(RotationError::alignment(format!(
            "pair {n}: vectors and weight must be finite numbers"
        )));
    }
    if p.weight < 0.0 {
        return Err(RotationError::alignment(format!(
            "pair {n}: weight must be ≥ 0, got {}",
            p.weight
        )));
    }
    for (name, v) in [("before", p.before), ("after", p.after)] {
        if v == DVec3::ZERO {
            return Err(RotationError::alignment(format!(
                "pair {n}: the {name} vector is zero and has no direction"
            )));
        }
    }
    Ok(())
}

/// Errors if all the vectors are parallel or antiparallel.
fn check_spread(vectors: impl Iterator<Item = DVec3>, name: &str) -> Result<(), RotationError> {
    let units: Vec<DVec3> = vectors.map(unit).collect();
    let reference = units[0];
    if units
        .iter()
        .all(|u| robust_length(u.cross(reference)) <= COLLINEAR_SINE)
    {
        return Err(RotationError::alignment(format!(
            "all {name} vectors lie on one line, so the rotation about that line is undetermined"
        )));
    }
    Ok(())
}

fn unit(v: DVec3) -> DVec3 {
    let scaled = v / v.abs().max_element();
    scaled / scaled.length()
}

fn davenport(pairs: &[VectorPair]) -> Rotation {
    let mut b = DMat3::ZERO;
    for p in pairs {
        let (a, v) = (p.after, p.before);
        b += DMat3::from_cols(a * v.x, a * v.y, a * v.z) * p.weight;
    }
    let scale = b
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    maximise_trace(if scale > 0.0 { b * (1.0 / scale) } else { b })
}

/// The smallest rotation taking the direction of `from` to that of `to`:
/// `q ∝ (1 + f·t, f × t)` with `1 + f·t` computed as `‖f + t‖²/2`, and a
/// half turn about a perpendicular axis when they are exactly opposite.
fn shortest_arc(from: DVec3, to: DVec3) -> Rotation {
    let (f, t) = (unit(from), unit(to));
    let v = f.cross(t);
    let w = 0.5 * (f + t).length_squared();
    if v == DVec3::ZERO && w < 1.0 {
        let least = [DVec3::X, DVec3::Y, DVec3::Z]
            .into_iter()
            .min_by(|a, b| f.dot(*a).abs().total_cmp(&f.dot(*b).abs()))
            .unwrap_or(DVec3::X);
        let p = unit(f.cross(least));
        return Rotation::from_dquat(DQuat::from_xyzw(p.x, p.y, p.z, 0.0)).unwrap_or_default();
    }
    Rotation::from_dquat(DQuat::from_xyzw(v.x, v.y, v.z, w)).unwrap_or_default()
}
