//! Rotations of the plane: an angle, a 2×2 special orthogonal matrix, or a
//! unit complex number — the notes' §4 and §6, where all three agree.

use std::ops::Mul;

use glam::{DMat2, DVec2};

use crate::error::format_significant;
use crate::{MATRIX_TOLERANCE, RotationError};

/// A rotation of ℝ², counterclockwise (right-handed about the axis pointing
/// out of the plane), stored as the unit complex number `re + i·im =
/// cos θ + i sin θ`.
///
/// Composing rotations adds their angles and multiplies their complex
/// numbers:
///
/// ```
/// use rotlab_core::Rotation2;
/// let (phi, theta) = (0.4, 1.9);
/// let both = Rotation2::from_angle(phi) * Rotation2::from_angle(theta);
/// assert!((both.angle() - (phi + theta)).abs() < 1e-15);
/// let (re, im) = both.complex();
/// assert!((re - (phi + theta).cos()).abs() < 1e-15 && (im - (phi + theta).sin()).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotation2 {
    re: f64,
    im: f64,
}

impl Default for Rotation2 {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Rotation2 {
    /// No rotation: `1 + 0i`.
    pub const IDENTITY: Rotation2 = Rotation2 { re: 1.0, im: 0.0 };

    /// The rotation through `angle` radians counterclockwise, `e^{iθ}`.
    ///
    /// A non-finite angle gives non-finite components.
    #[must_use]
    pub fn from_angle(angle: f64) -> Rotation2 {
        let (im, re) = angle.sin_cos();
        Rotation2 { re, im }
    }

    /// The angle in `(−π, π]`, as `atan2(im, re)`.
    ///
    /// The notes' rule reads it off the matrix: `θ = arccos m11` if
    /// `m21 ≥ 0`, else `−arccos m11`; `atan2` gives the same angle without
    /// losing accuracy near 0 and π.
    ///
    /// ```
    /// use rotlab_core::Rotation2;
    /// for theta in [-3.0, -1.0, 0.0, 0.5, 2.5] {
    ///     let m = Rotation2::from_angle(theta).to_matrix();
    ///     let (m11, m21) = (m.col(0).x, m.col(0).y);
    ///     let notes = if m21 >= 0.0 { m11.acos() } else { -m11.acos() };
    ///     assert!((Rotation2::from_angle(theta).angle() - notes).abs() < 1e-7);
    /// }
    /// ```
    #[must_use]
    pub fn angle(&self) -> f64 {
        let a = self.im.atan2(self.re);
        if a <= -std::f64::consts::PI {
            std::f64::consts::PI
        } else {
            a
        }
    }

    /// From a complex number `re + i·im`, normalised.
    ///
    /// # Errors
    ///
    /// If it is zero (`zero complex number has no direction`) or not finite.
    pub fn from_complex(re: f64, im: f64) -> Result<Rotation2, RotationError> {
        if !(re.is_finite() && im.is_finite()) {
            return Err(RotationError::value(
                "complex number components must be finite numbers",
            ));
        }
        let n = re.hypot(im);
        if n == 0.0 {
            return Err(RotationError::value("zero complex number has no direction"));
        }
        if (n - 1.0).abs() <= 2.0 * f64::EPSILON {
            return Ok(Rotation2 { re, im });
        }
        Ok(Rotation2 {
            re: re / n,
            im: im / n,
        })
    }

    /// The unit complex number `(re, im) = (cos θ, sin θ)`.
    #[must_use]
    pub fn complex(&self) -> (f64, f64) {
        (self.re, self.im)
    }

    /// The matrix `M_θ = [[cos θ, −sin θ], [sin θ, cos θ]]` (acting on column
    /// vectors), which is `[[a, −b], [b, a]]` for `a + ib`.
    ///
    /// The notes' example: `M_{π/6}` takes `(1, 0)` to `(√3/2, 1/2)`.
    ///
    /// ```
    /// use rotlab_core::{DVec2, Rotation2};
    /// use std::f64::consts::FRAC_PI_6;
    /// let m = Rotation2::from_angle(FRAC_PI_6).to_matrix();
    /// let v = m * DVec2::X;
    /// assert!((v - DVec2::new(3f64.sqrt() / 2.0, 0.5)).length() < 1e-15);
    /// // M_{−θ} = Mᵀ = M⁻¹
    /// let back = Rotation2::from_angle(-FRAC_PI_6).to_matrix();
    /// assert!(back.abs_diff_eq(m.transpose(), 1e-16));
    /// ```
    #[must_use]
    pub fn to_matrix(&self) -> DMat2 {
        DMat2::from_cols(DVec2::new(self.re, self.im), DVec2::new(-self.im, self.re))
    }

    /// From a 2×2 rotation matrix, read from its first column.
    ///
    /// # Errors
    ///
    /// If an entry is not finite, `det M < 0` (a reflection), or
    /// `‖MᵀM − I‖ > MATRIX_TOLERANCE`.
    pub fn from_matrix(m: DMat2) -> Result<Rotation2, RotationError> {
        if !m.is_finite() {
            return Err(RotationError::value(
                "matrix entries must be finite numbers",
            ));
        }
        let det = m.determinant();
        let gram = m.transpose() * m - DMat2::IDENTITY;
        let orth = gram
            .to_cols_array()
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        if det < 0.0 {
            return Err(RotationError::value(format!(
                "not a rotation: det = {} (a reflection)",
                format_significant(det, 3)
            )));
        }
        if orth > MATRIX_TOLERANCE {
            return Err(RotationError::value(format!(
                "not a rotation: the columns are not orthonormal (‖MᵀM − I‖ = {}, tolerance {MATRIX_TOLERANCE:e}), det = {}",
                format_significant(orth, 3),
                format_significant(det, 3)
            )));
        }
        // Average the two copies of cos and sin the matrix holds.
        Self::from_complex(
            0.5 * (m.col(0).x + m.col(1).y),
            0.5 * (m.col(0).y - m.col(1).x),
        )
    }

    /// Rotates `v` by complex multiplication.
    #[must_use]
    pub fn apply(&self, v: DVec2) -> DVec2 {
        DVec2::new(self.re * v.x - self.im * v.y, self.im * v.x + self.re * v.y)
    }

    /// `self ∘ first`: the angles add (`M_φ M_θ = M_{φ+θ}`); in the plane the
    /// order does not matter.
    #[must_use]
    pub fn after(&self, first: &Rotation2) -> Rotation2 {
        let re = self.re * first.re - self.im * first.im;
        let im = self.re * first.im + self.im * first.re;
        Self::from_complex(re, im).unwrap_or(Self::IDENTITY)
    }

    /// The rotation through `−θ`, the complex conjugate.
    #[must_use]
    pub fn inverse(&self) -> Rotation2 {
        Rotation2 {
            re: self.re,
            im: -self.im,
        }
    }
}

impl Mul for Rotation2 {
    type Output = Rotation2;

    /// `s * t` is `s.after(&t)`.
    fn mul(self, rhs: Rotation2) -> Rotation2 {
        self.after(&rhs)
    }
}

impl Mul<DVec2> for Rotation2 {
    type Output = DVec2;

    /// `r * v` is `r.apply(v)`.
    fn mul(self, rhs: DVec2) -> DVec2 {
        self.apply(rhs)
    }
}

#[cfg(test)]
mod tests {
    #![allow(
        clippy::unwrap_used,
        clippy::float_cmp,
        reason = "tests: a panic is the failure report, exact results are the point"
    )]
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn matrix_round_trip_and_validation() {
        for theta in [-PI, -2.0, -1e-9, 0.0, 1e-12, 1.0, 3.0, PI] {
            let r = Rotation2::from_angle(theta);
            let back = Rotation2::from_matrix(r.to_matrix()).unwrap();
            assert!(
                (back.re - r.re).abs() <= f64::EPSILON && (back.im - r.im).abs() <= f64::EPSILON
            );
        }
        assert_eq!(Rotation2::from_angle(-PI).angle(), PI);
        let flip = DMat2::from_diagonal(DVec2::new(1.0, -1.0));
        assert_eq!(
            Rotation2::from_matrix(flip).unwrap_err().to_string(),
            "not a rotation: det = -1 (a reflection)"
        );
        let stretched = DMat2::from_diagonal(DVec2::new(2.0, 2.0));
        assert!(
            Rotation2::from_matrix(stretched)
                .unwrap_err()
                .to_string()
                .contains("orthonormal")
        );
    }

    #[test]
    fn complex_numbers_and_inverse() {
        assert!(
            Rotation2::from_complex(0.0, 0.0)
                .unwrap_err()
                .to_string()
                .contains("zero")
        );
        assert!(Rotation2::from_complex(f64::NAN, 1.0).is_err());
        let r = Rotation2::from_complex(3.0, 4.0).unwrap();
        assert_eq!(r.complex(), (0.6, 0.8));
        let id = r * r.inverse();
        assert!((id.angle()).abs() < 1e-16);
        let v = DVec2::new(2.0, -1.0);
        assert!(((r * v) - r.to_matrix() * v).length() < 1e-15);
        assert!((Rotation2::from_angle(0.3).apply(DVec2::X).y - 0.3f64.sin()).abs() < 1e-16);
    }
}
