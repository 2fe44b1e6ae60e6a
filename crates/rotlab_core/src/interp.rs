//! Paths between rotations: slerp, nlerp, a C¹ keyframe spline, and the
//! mean of a set of rotations.

use glam::DQuat;

use crate::eigen::top_eigenvector;
use crate::rotation::sinc;
use crate::{Rotation, RotationError};

/// Which way round to go between two rotations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Arc {
    /// The shorter great arc (rotation angle of the step ≤ π).
    Short,
    /// The longer one: the same axis, the other way round (angle ≥ π).
    Long,
}

impl Arc {
    /// The arc from `a` to `b` when both quaternions are taken with the sign
    /// they are stored with: [`Arc::Short`] when `q_a·q_b ≥ 0`, else
    /// [`Arc::Long`]. So the short arc goes to `q_b` when `q_a·q_b ≥ 0` and
    /// to `−q_b` when it is negative.
    ///
    /// ```
    /// use rotlab_core::interp::Arc;
    /// use rotlab_core::{Axis, Rotation};
    /// let a = Rotation::IDENTITY;
    /// let b = Rotation::elementary(Axis::Z, 0.5); // w = cos 0.25 > 0
    /// assert_eq!(Arc::of_stored_signs(&a, &b), Arc::Short);
    /// assert_eq!(Arc::of_stored_signs(&a, &b.negated()), Arc::Long);
    /// ```
    #[must_use]
    pub fn of_stored_signs(a: &Rotation, b: &Rotation) -> Arc {
        if a.quat().dot(b.quat()) >= 0.0 {
            Arc::Short
        } else {
            Arc::Long
        }
    }
}

/// `b`'s quaternion with the sign that puts it on the requested arc from `a`.
fn signed_for(a: &Rotation, b: &Rotation, arc: Arc) -> DQuat {
    let q = b.quat();
    if Arc::of_stored_signs(a, b) == arc {
        q
    } else {
        -q
    }
}

/// Spherical linear interpolation along the shorter arc: `a` at `t = 0`, `b`
/// at `t = 1`, constant angular speed, extrapolating outside `[0, 1]`.
///
/// ```
/// use rotlab_core::interp::slerp;
/// use rotlab_core::{Axis, Rotation};
/// let a = Rotation::elementary(Axis::Z, 0.2);
/// let b = Rotation::elementary(Axis::Z, 1.0);
/// assert!(slerp(&a, &b, 0.25).approx_eq(&Rotation::elementary(Axis::Z, 0.4), 1e-15));
/// ```
#[must_use]
pub fn slerp(a: &Rotation, b: &Rotation, t: f64) -> Rotation {
    slerp_with(a, b, t, Arc::Short)
}

/// Spherical linear interpolation along the longer arc.
#[must_use]
pub fn slerp_long(a: &Rotation, b: &Rotation, t: f64) -> Rotation {
    slerp_with(a, b, t, Arc::Long)
}

/// Spherical linear interpolation along the chosen arc.
///
/// The quaternion angle `φ` between `a` and `b` is computed as
/// `2·atan2(‖p − q‖, ‖p + q‖)`, and the weights `sin((1−t)φ)/sin φ`,
/// `sin(tφ)/sin φ` through `sinc`, so nearly equal rotations interpolate
/// accurately. The long arc between two *equal* rotations is a full turn
/// about an undefined axis; then `a` is returned.
#[must_use]
pub fn slerp_with(a: &Rotation, b: &Rotation, t: f64, arc: Arc) -> Rotation {
    let p = a.quat();
    let q = signed_for(a, b, arc);
    let phi = 2.0 * (p - q).length().atan2((p + q).length());
    let sin_phi = phi.sin();
    let (wa, wb) = if phi < 0.5 {
        let denom = sinc(phi);
        (
            (1.0 - t) * sinc((1.0 - t) * phi) / denom,
            t * sinc(t * phi) / denom,
        )
    } else if sin_phi > 1e-300 {
        (((1.0 - t) * phi).sin() / sin_phi, (t * phi).sin() / sin_phi)
    } else {
        return *a;
    };
    Rotation::from_dquat(p * wa + q * wb).unwrap_or(*a)
}

/// Normalised linear interpolation (shorter arc): cheap, the same path as
/// slerp but not at constant speed.
#[must_use]
pub fn nlerp(a: &Rotation, b: &Rotation, t: f64) -> Rotation {
    let q = signed_for(a, b, Arc::Short);
    Rotation::from_dquat(a.quat() * (1.0 - t) + q * t).unwrap_or(*a)
}

/// A C¹ interpolating spline through keyframes, parametrised over
/// `[0, n − 1]` (keyframe `i` at `t = i`): Shoemake's squad, with inner
/// control points `sᵢ = qᵢ·exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4)` so the
/// angular velocity is continuous at every keyframe.
///
/// ```
/// use rotlab_core::interp::Spline;
/// use rotlab_core::{Axis, Rotation};
/// let keys = [0.0, 0.5, 1.5].map(|a| Rotation::elementary(Axis::X, a));
/// let spline = Spline::new(&keys)?;
/// assert!(spline.sample(1.0).approx_eq(&keys[1], 1e-15));
/// assert!(spline.sample(2.0).approx_eq(&keys[2], 1e-15));
/// # Ok::<(), rotlab_core::RotationError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Spline {
    keys: Vec<Rotation>,
    controls: Vec<Rotation>,
}

impl Spline {
    /// A spline through `keys` (at least one). Keyframe signs are made
    /// consistent so that each step takes the shorter arc.
    ///
    /// # Errors
    ///
    /// If `keys` is empty.
    pub fn new(keys: &[Rotation]) -> Result<Spline, RotationError> {
        let Some(first) = keys.first() else {
            return Err(RotationError::value("a spline needs at least one keyframe"));
        };
        let mut signed = vec![*first];
        for k in &keys[1..] {
            let prev = signed[signed.len() - 1];
            signed.push(Rotation::from_unit(signed_for(&prev, k, Arc::Short)));
        }
        let n = signed.len();
        let controls = (0..n)
            .map(|i| {
                if i == 0 || i + 1 == n {
                    return signed[i];
                }
                let inv = signed[i].inverse();
                let next = (inv * signed[i + 1]).log();
                let prev = (inv * signed[i - 1]).log();
                let step = Rotation::exp(-(next + prev) * 0.25).unwrap_or(Rotation::IDENTITY);
                Rotation::from_unit(signed[i].quat() * step.quat())
            })
            .collect();
        Ok(Spline {
            keys: signed,
            controls,
        })
    }

    /// The number of keyframes.
    #[must_use]
    pub fn len(&self) -> usize {
        self.keys.len()
    }

    /// Always false: a spline has at least one keyframe.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.keys.is_empty()
    }

    /// The rotation at `t ∈ [0, n − 1]` (clamped; NaN counts as 0).
    #[must_use]
    pub fn sample(&self, t: f64) -> Rotation {
        let last = self.keys.len() - 1;
        if last == 0 {
            return self.keys[0];
        }
        let t = t.max(0.0).min(last as f64);
        #[allow(clippy::cast_sign_loss, reason = "t is clamped to [0, n − 1]")]
        let i = (t.floor() as usize).min(last - 1);
        let h = t - i as f64;
        let outer = slerp_raw(&self.keys[i], &self.keys[i + 1], h);
        let inner = slerp_raw(&self.controls[i], &self.controls[i + 1], h);
        slerp_raw(&outer, &inner, 2.0 * h * (1.0 - h))
    }
}

/// Slerp between the stored quaternions as they are (no sign flip): squad
/// needs its control points on their own side.
fn slerp_raw(a: &Rotation, b: &Rotation, t: f64) -> Rotation {
    slerp_with(a, b, t, Arc::of_stored_signs(a, b))
}

/// The chordal L2 mean: the rotation whose quaternion maximises
/// `Σ (q·qᵢ)²`, i.e. the dominant eigenvector of `Σ qᵢqᵢᵀ` (independent of
/// each `qᵢ`'s sign). For rotations clustered together this is the usual
/// average; for spread-out sets it is still well defined.
///
/// # Errors
///
/// If `rotations` is empty.
///
/// ```
/// use rotlab_core::interp::mean;
/// use rotlab_core::{Axis, Rotation};
/// let m = mean(&[Rotation::elementary(Axis::Y, 0.2), Rotation::elementary(Axis::Y, -0.2).negated()])?;
/// assert!(m.approx_eq(&Rotation::IDENTITY, 1e-15));
/// # Ok::<(), rotlab_core::RotationError>(())
/// ```
pub fn mean(rotations: &[Rotation]) -> Result<Rotation, RotationError> {
    if rotations.is_empty() {
        return Err(RotationError::value(
            "the mean of no rotations is undefined",
        ));
    }
    let mut m = [[0.0; 4]; 4];
    for r in rotations {
        let q = r.wxyz();
        for (i, row) in m.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x += q[i] * q[j];
            }
        }
    }
    let (q, _) = top_eigenvector(m);
    Rotation::from_quat_wxyz(q)
}
