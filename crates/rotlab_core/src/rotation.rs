//! [`Rotation`]: a unit quaternion standing for an element of SO(3).

use std::ops::Mul;

use glam::{DMat3, DQuat, DVec3};

use crate::RotationError;
use crate::axis::{Axis, elementary_quat};

/// A rotation of ℝ³, stored as a unit quaternion `q = w + xi + yj + zk`.
///
/// Active, right-handed: `apply` turns vectors, never frames. `q` and `−q`
/// are the same rotation; the stored sign is kept (see [`Rotation::quat`]) so
/// that round trips through text reproduce the exact bits, and equality
/// (`==`) ignores it.
///
/// Every constructor normalises, so the quaternion is always unit to within
/// a few ulp.
#[derive(Clone, Copy, Debug)]
pub struct Rotation(DQuat);

/// The quaternion `q = cos α + u sin α` in the notes' polar form.
///
/// It rotates about `axis` through `2α`: the half angle is what appears in
/// the quaternion, the full angle is what the body turns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polar {
    /// The unit vector `u`; `DVec3::X` when the imaginary part is zero.
    pub axis: DVec3,
    /// `α ∈ [0, π]`; the rotation angle is `2α`.
    pub half_angle: f64,
}

/// A norm² within this of 1 is left alone, so normalising is idempotent
/// (parse → format → parse reproduces the bits).
const UNIT_TOLERANCE: f64 = 8.0 * f64::EPSILON;

/// `q` scaled to unit length (unchanged if it already is, to within
/// [`UNIT_TOLERANCE`]).
fn normalised(q: DQuat) -> Result<DQuat, RotationError> {
    if !q.is_finite() {
        return Err(RotationError::value(format!(
            "quaternion components must be finite numbers, got ({}, {}, {}, {})",
            q.w, q.x, q.y, q.z
        )));
    }
    let n2 = q.length_squared();
    if (n2 - 1.0).abs() <= UNIT_TOLERANCE {
        return Ok(q);
    }
    let largest = q.x.abs().max(q.y.abs()).max(q.z.abs()).max(q.w.abs());
    if largest == 0.0 {
        return Err(RotationError::value("zero quaternion has no direction"));
    }
    // Rescale first so that the squared norm neither overflows nor underflows.
    let q = if n2.is_finite() && n2 > 1e-200 {
        q
    } else {
        q / largest
    };
    Ok(q * (1.0 / q.length()))
}

/// A product of unit quaternions, renormalised against drift.
fn renormalised(q: DQuat) -> DQuat {
    let n2 = q.length_squared();
    if (n2 - 1.0).abs() <= UNIT_TOLERANCE {
        q
    } else {
        q * (1.0 / n2.sqrt())
    }
}

/// `‖v‖` without underflow for tiny vectors (a rotation by 1e-300 rad has a
/// vector part whose squared length is 0 in f64).
pub(crate) fn robust_length(v: DVec3) -> f64 {
    let d = v.length_squared();
    if d >= 1e-200 || d.is_nan() {
        return d.sqrt();
    }
    let largest = v.abs().max_element();
    if largest == 0.0 {
        0.0
    } else {
        largest * (v / largest).length()
    }
}

/// `sin(x)/x`, by its Taylor series near 0 so that tiny angles lose nothing.
pub(crate) fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-2 {
        let x2 = x * x;
        1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0)))
    } else {
        x.sin() / x
    }
}

impl Default for Rotation {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Rotation {
    /// The rotation that does nothing, `q = 1`.
    pub const IDENTITY: Rotation = Rotation(DQuat::IDENTITY);

    /// From quaternion components in the order `[w, x, y, z]` (scalar first),
    /// normalised.
    ///
    /// # Errors
    ///
    /// If all components are zero (`zero quaternion has no direction`) or any
    /// is not finite.
    ///
    /// ```
    /// use rotlab_core::Rotation;
    /// let r = Rotation::from_quat_wxyz([2.0, 0.0, 0.0, 0.0])?;
    /// assert_eq!(r.wxyz(), [1.0, 0.0, 0.0, 0.0]);
    /// let err = Rotation::from_quat_wxyz([0.0; 4]).unwrap_err();
    /// assert_eq!(err.to_string(), "zero quaternion has no direction");
    /// # Ok::<(), rotlab_core::RotationError>(())
    /// ```
    pub fn from_quat_wxyz(q: [f64; 4]) -> Result<Rotation, RotationError> {
        Self::from_dquat(DQuat::from_xyzw(q[1], q[2], q[3], q[0]))
    }

    /// From a glam quaternion, normalised.
    ///
    /// # Errors
    ///
    /// As [`Rotation::from_quat_wxyz`].
    pub fn from_dquat(q: DQuat) -> Result<Rotation, RotationError> {
        normalised(q).map(Rotation)
    }

    /// A quaternion known to be unit up to rounding (internal products).
    pub(crate) fn from_unit(q: DQuat) -> Rotation {
        Rotation(renormalised(q))
    }

    /// The stored unit quaternion, with its stored sign (not canonicalised).
    #[inline]
    #[must_use]
    pub fn quat(&self) -> DQuat {
        self.0
    }

    /// The stored quaternion as `[w, x, y, z]`, with its stored sign.
    #[inline]
    #[must_use]
    pub fn wxyz(&self) -> [f64; 4] {
        [self.0.w, self.0.x, self.0.y, self.0.z]
    }

    /// The same rotation with the sign chosen so that `w ≥ 0`; when `w = 0`
    /// the first nonzero of `x, y, z` is made positive.
    #[must_use]
    pub fn canonical(&self) -> Rotation {
        let q = self.0;
        let first_nonzero = [q.w, q.x, q.y, q.z]
            .into_iter()
            .find(|c| *c != 0.0)
            .unwrap_or(1.0);
        if first_nonzero < 0.0 {
            self.negated()
        } else {
            *self
        }
    }

    /// The same rotation stored as `−q`.
    #[must_use]
    pub fn negated(&self) -> Rotation {
        Rotation(-self.0)
    }

    /// The rotation matrix (acts on column vectors: `v' = M v`).
    ///
    /// Uses `2/‖q‖²` rather than 2 so the matrix is orthogonal to rounding
    /// even though the norm may be a few ulp off; as `‖q‖² = 1 + δ` with
    /// `|δ| ≤ 8 eps`, `2(2 − ‖q‖²)` equals it to `O(δ²)` without a division.
    #[inline]
    #[must_use]
    pub fn to_matrix(&self) -> DMat3 {
        let DQuat { x, y, z, w } = self.0;
        let s = 2.0 * (2.0 - (x * x + y * y + z * z + w * w));
        let (xs, ys, zs) = (x * s, y * s, z * s);
        let (wx, wy, wz) = (w * xs, w * ys, w * zs);
        let (xx, xy, xz) = (x * xs, x * ys, x * zs);
        let (yy, yz, zz) = (y * ys, y * zs, z * zs);
        DMat3::from_cols(
            DVec3::new(1.0 - (yy + zz), xy + wz, xz - wy),
            DVec3::new(xy - wz, 1.0 - (xx + zz), yz + wx),
            DVec3::new(xz + wy, yz - wx, 1.0 - (xx + yy)),
        )
    }

    /// The rotation about `axis` (normalised here) through `angle` radians,
    /// right-handed.
    ///
    /// # Errors
    ///
    /// If `axis` is zero or not finite, or `angle` is not finite.
    pub fn from_axis_angle(axis: DVec3, angle: f64) -> Result<Rotation, RotationError> {
        if !axis.is_finite() {
            return Err(RotationError::value(
                "axis components must be finite numbers",
            ));
        }
        if !angle.is_finite() {
            return Err(RotationError::value("angle must be a finite number"));
        }
        let largest = axis.abs().max_element();
        if largest == 0.0 {
            return Err(RotationError::value("zero axis has no direction"));
        }
        let unit = (axis / largest).normalize();
        let (s, c) = (0.5 * angle).sin_cos();
        Ok(Self::from_unit(DQuat::from_xyzw(
            unit.x * s,
            unit.y * s,
            unit.z * s,
            c,
        )))
    }

    /// The unit axis and the angle in `[0, π]` (from the canonical sign).
    ///
    /// The identity gives `(DVec3::X, 0.0)`. The angle is
    /// `2·atan2(‖v‖, |w|)`, accurate for tiny angles too.
    #[must_use]
    pub fn to_axis_angle(&self) -> (DVec3, f64) {
        let q = self.canonical().0;
        let v = DVec3::new(q.x, q.y, q.z);
        let n = robust_length(v);
        if n == 0.0 {
            return (DVec3::X, 0.0);
        }
        (v / n, 2.0 * n.atan2(q.w))
    }

    /// From a rotation vector `θ·u` (axis times angle in radians).
    ///
    /// # Errors
    ///
    /// If a component is not finite or the length overflows.
    pub fn from_rotation_vector(v: DVec3) -> Result<Rotation, RotationError> {
        let theta = robust_length(v);
        if !theta.is_finite() {
            return Err(RotationError::value("rotation vector must be finite"));
        }
        let half = 0.5 * theta;
        let s = 0.5 * sinc(half);
        Ok(Self::from_unit(DQuat::from_xyzw(
            v.x * s,
            v.y * s,
            v.z * s,
            half.cos(),
        )))
    }

    /// The rotation vector `θ·u` with `θ ∈ [0, π]`.
    #[must_use]
    pub fn to_rotation_vector(&self) -> DVec3 {
        let q = self.canonical().0;
        let v = DVec3::new(q.x, q.y, q.z);
        let n = robust_length(v);
        if n == 0.0 {
            return DVec3::ZERO;
        }
        v * (2.0 * n.atan2(q.w) / n)
    }

    /// The rotation about a coordinate axis through `angle` radians
    /// (the notes' `X_α`, `Y_β`, `Z_γ`).
    ///
    /// A non-finite angle gives a non-finite rotation; use
    /// [`Rotation::from_axis_angle`] for checked input.
    ///
    /// The notes' right-hand example, `Z(π/2)` takes `(0, 1, 0)` to `(−1, 0, 0)`:
    ///
    /// ```
    /// use rotlab_core::{Axis, DVec3, Rotation};
    /// use std::f64::consts::FRAC_PI_2;
    /// let v = Rotation::elementary(Axis::Z, FRAC_PI_2).apply(DVec3::Y);
    /// assert!((v - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn elementary(axis: Axis, angle: f64) -> Rotation {
        Rotation(elementary_quat(axis, angle))
    }

    /// Rotates `v`: `v' = q v q⁻¹ = v + 2w(b×v) + 2b×(b×v)`.
    #[inline]
    #[must_use]
    pub fn apply(&self, v: DVec3) -> DVec3 {
        let b = DVec3::new(self.0.x, self.0.y, self.0.z);
        let t = 2.0 * b.cross(v);
        v + self.0.w * t + b.cross(t)
    }

    /// `self ∘ first`: first `first`, then `self`. The matrix is
    /// `self.to_matrix() * first.to_matrix()`; `s * t == s.after(&t)`.
    #[inline]
    #[must_use]
    pub fn after(&self, first: &Rotation) -> Rotation {
        Self::from_unit(self.0 * first.0)
    }

    /// The rotation undoing this one (`q⁻¹ = w − v`).
    #[inline]
    #[must_use]
    pub fn inverse(&self) -> Rotation {
        Rotation(self.0.conjugate())
    }

    /// Shoemake's arcball: the rotation a drag from `from` to `to` on a ball makes, the unit
    /// quaternion `q = p₁ p₀*` of the two points as pure quaternions, i.e. `(p₀·p₁, p₀ × p₁)`.
    /// It turns about `p₀ × p₁` by **twice** the angle between them, so a drag across the ball's
    /// whole visible half turns a full 360°, and the result depends only on the two end points
    /// (the same drag back undoes it). Both are normalised here.
    ///
    /// (K. Shoemake, "ARCBALL: A User Interface for Specifying Three-Dimensional Orientation
    /// Using a Mouse", Graphics Interface 1992.)
    ///
    /// ```
    /// use rotlab_core::{Axis, DVec3, Rotation};
    /// // From the centre of the ball (towards the viewer, +z) a quarter of the way round to +x:
    /// // a half turn about y.
    /// let r = Rotation::arcball(DVec3::Z, DVec3::X)?;
    /// assert!(r.approx_eq(&Rotation::elementary(Axis::Y, std::f64::consts::PI), 1e-15));
    /// // 30° apart on the ball: 60° about their cross product.
    /// let (s, c) = 30f64.to_radians().sin_cos();
    /// let r = Rotation::arcball(DVec3::X, DVec3::new(c, s, 0.0))?;
    /// assert!(r.approx_eq(&Rotation::elementary(Axis::Z, 60f64.to_radians()), 1e-15));
    /// # Ok::<(), rotlab_core::RotationError>(())
    /// ```
    ///
    /// # Errors
    /// If either point is zero or not finite.
    pub fn arcball(from: DVec3, to: DVec3) -> Result<Rotation, RotationError> {
        let (Some(p), Some(q)) = (from.try_normalize(), to.try_normalize()) else {
            return Err(RotationError::value(
                "arcball points must be nonzero finite vectors",
            ));
        };
        let v = p.cross(q);
        Self::from_dquat(DQuat::from_xyzw(v.x, v.y, v.z, p.dot(q)))
    }

    /// The geodesic angle in `[0, π]` between the two rotations: the angle of
    /// `other ∘ self⁻¹`.
    ///
    /// Computed as `4·atan2(‖p − q‖, ‖p + q‖)` with the sign of `q` chosen
    /// nearest to `p`, which is accurate for tiny and near-π angles.
    #[must_use]
    pub fn angle_to(&self, other: &Rotation) -> f64 {
        let p = self.0;
        let q = if p.dot(other.0) < 0.0 {
            -other.0
        } else {
            other.0
        };
        4.0 * (p - q).length().atan2((p + q).length())
    }

    /// Whether the two are the same rotation up to `tol` in every quaternion
    /// component, after choosing the nearer sign of `other`
    /// (`self.max_abs_diff(other) <= tol`).
    #[must_use]
    pub fn approx_eq(&self, other: &Rotation, tol: f64) -> bool {
        self.max_abs_diff(other) <= tol
    }

    /// The largest absolute difference of the quaternion components
    /// `(w, x, y, z)`, with the sign of `other` chosen nearer to `self` (as
    /// `q` and `−q` are the same rotation): 0 for the same rotation, either
    /// sign. Tests measure accuracy with it in multiples of `f64::EPSILON`.
    ///
    /// ```
    /// use rotlab_core::{Axis, Rotation};
    /// let r = Rotation::elementary(Axis::X, 0.5);
    /// assert_eq!(r.max_abs_diff(&r.negated()), 0.0);
    /// // A turn 1e-9 rad further changes x = sin(θ/2) by about cos(0.25)·0.5e-9:
    /// let d = r.max_abs_diff(&Rotation::elementary(Axis::X, 0.5 + 1e-9));
    /// assert!((d - 0.25f64.cos() * 0.5e-9).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn max_abs_diff(&self, other: &Rotation) -> f64 {
        let largest = |q: DQuat| {
            let d = self.0 - q;
            d.x.abs().max(d.y.abs()).max(d.z.abs()).max(d.w.abs())
        };
        largest(other.0).min(largest(-other.0))
    }

    /// The notes' polar form `q = cos α + u sin α` of the stored quaternion
    /// (α ∈ [0, π], computed as `atan2(‖v‖, w)`). The rotation angle is `2α`.
    ///
    /// ```
    /// use rotlab_core::{DVec3, Rotation};
    /// use std::f64::consts::FRAC_PI_2;
    /// // The notes: u = (1, 0, 0), α = π/4 is the quarter turn about x.
    /// let r = Rotation::from_axis_angle(DVec3::X, FRAC_PI_2)?;
    /// let p = r.polar();
    /// assert!((p.half_angle - FRAC_PI_2 / 2.0).abs() < 1e-15);
    /// assert_eq!(p.axis, DVec3::X);
    /// # Ok::<(), rotlab_core::RotationError>(())
    /// ```
    #[must_use]
    pub fn polar(&self) -> Polar {
        let v = DVec3::new(self.0.x, self.0.y, self.0.z);
        let n = robust_length(v);
        let axis = if n == 0.0 { DVec3::X } else { v / n };
        Polar {
            axis,
            half_angle: n.atan2(self.0.w),
        }
    }
}

impl Rotation {
    /// The notes' exponential `e^{uα} = cos α + u sin α` of the pure
    /// quaternion `v = uα` (α = ‖v‖): the rotation about `u` through `2α`.
    /// So `exp(v) == from_rotation_vector(2v)`.
    ///
    /// # Errors
    ///
    /// If a component of `v` is not finite or its length overflows.
    ///
    /// ```
    /// use rotlab_core::{DVec3, Rotation};
    /// use std::f64::consts::FRAC_PI_4;
    /// // e^{iπ/4}: a quarter turn about x.
    /// let r = Rotation::exp(DVec3::X * FRAC_PI_4)?;
    /// let (axis, angle) = r.to_axis_angle();
    /// assert!((angle - 2.0 * FRAC_PI_4).abs() < 1e-15 && axis == DVec3::X);
    /// assert!((r.log() - DVec3::X * FRAC_PI_4).length() < 1e-15);
    /// # Ok::<(), rotlab_core::RotationError>(())
    /// ```
    pub fn exp(v: DVec3) -> Result<Rotation, RotationError> {
        let alpha = robust_length(v);
        if !alpha.is_finite() {
            return Err(RotationError::value("exponent must be a finite vector"));
        }
        let s = sinc(alpha);
        Ok(Self::from_unit(DQuat::from_xyzw(
            v.x * s,
            v.y * s,
            v.z * s,
            alpha.cos(),
        )))
    }

    /// The logarithm of the stored quaternion: the pure quaternion `uα` with
    /// `q = e^{uα}` and `α ∈ [0, π]` (the stored sign is respected, so
    /// `exp(log q) = q` exactly up to rounding, not just up to sign). For the
    /// canonical sign, `α ≤ π/2` and `2·log` is the rotation vector.
    #[must_use]
    pub fn log(&self) -> DVec3 {
        let v = DVec3::new(self.0.x, self.0.y, self.0.z);
        let n = robust_length(v);
        if n == 0.0 {
            // q = ±1: log(1) = 0; −1 = e^{uπ} for any u, so pick x.
            return if self.0.w < 0.0 {
                DVec3::X * std::f64::consts::PI
            } else {
                DVec3::ZERO
            };
        }
        v * (n.atan2(self.0.w) / n)
    }

    /// `T^t`: the rotation about the same axis through `t` times the angle,
    /// with the angle in `[0, π]` (the canonical sign, so the path from the
    /// identity is the short one). `powf(0.5)` is the halfway rotation;
    /// `t` should be finite.
    ///
    /// ```
    /// use rotlab_core::{DVec3, Rotation};
    /// let t = Rotation::from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 1.2)?;
    /// let third = t.powf(1.0 / 3.0);
    /// assert!((third * third * third).approx_eq(&t, 1e-15));
    /// # Ok::<(), rotlab_core::RotationError>(())
    /// ```
    #[must_use]
    pub fn powf(&self, t: f64) -> Rotation {
        let q = self.canonical().0;
        let v = DVec3::new(q.x, q.y, q.z);
        let n = robust_length(v);
        if n == 0.0 {
            return Rotation::IDENTITY;
        }
        let alpha = n.atan2(q.w);
        let (s, c) = (t * alpha).sin_cos();
        Self::from_unit(DQuat::from_xyzw(
            v.x * (s / n),
            v.y * (s / n),
            v.z * (s / n),
            c,
        ))
    }

    /// The halfway rotation `S` from the identity to `T` (the short way):
    /// `S ∘ S = T`. Computed as `(1 + q)/‖1 + q‖` for the canonical `q`,
    /// which is exact to rounding.
    ///
    /// ```
    /// use rotlab_core::{Axis, Rotation};
    /// let t = Rotation::elementary(Axis::Y, 2.0);
    /// let s = t.sqrt();
    /// assert!((s * s).approx_eq(&t, 1e-15));
    /// assert!((s.to_axis_angle().1 - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn sqrt(&self) -> Rotation {
        let q = self.canonical().0;
        let half = DQuat::from_xyzw(q.x, q.y, q.z, 1.0 + q.w);
        Rotation(half * (1.0 / half.length()))
    }
}

impl PartialEq for Rotation {
    /// Exact equality of `q` or of `−q`: the same rotation, either sign.
    fn eq(&self, other: &Self) -> bool {
        self.0 == other.0 || self.0 == -other.0
    }
}

impl Mul for Rotation {
    type Output = Rotation;

    /// `s * t` is `s.after(&t)`: `t` first, like the matrix product.
    fn mul(self, rhs: Rotation) -> Rotation {
        self.after(&rhs)
    }
}

impl Mul<DVec3> for Rotation {
    type Output = DVec3;

    /// `r * v` is `r.apply(v)`.
    fn mul(self, rhs: DVec3) -> DVec3 {
        self.apply(rhs)
    }
}
