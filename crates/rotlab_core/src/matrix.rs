//! Rotation matrices: validation, Shepperd's conversion to a quaternion, and
//! the nearest rotation to an arbitrary 3×3 matrix.

use glam::{DMat3, DQuat};

use crate::eigen::top_eigenvector;
use crate::error::format_significant;
use crate::{Rotation, RotationError};

/// The conversion from a matrix lives here, beside the checks and Shepperd's method it uses, so
/// that `rotation.rs` does not import this module (which builds on [`Rotation`]).
impl Rotation {
    /// From a rotation matrix (Shepperd's method, then normalised).
    ///
    /// # Errors
    ///
    /// If an entry is not finite, if `det M < 0` (`not a rotation: det = -1
    /// (a reflection)`), or if `‖MᵀM − I‖ > MATRIX_TOLERANCE` (the message
    /// states the orthogonality error and the determinant).
    ///
    /// ```
    /// use rotlab_core::{DMat3, Rotation};
    /// let flip = DMat3::from_diagonal([1.0, 1.0, -1.0].into());
    /// let err = Rotation::from_matrix(flip).unwrap_err();
    /// assert_eq!(err.to_string(), "not a rotation: det = -1 (a reflection)");
    /// ```
    pub fn from_matrix(m: DMat3) -> Result<Rotation, RotationError> {
        validate(m)?;
        Self::from_dquat(shepperd(m))
    }
}

/// How far `MᵀM` may be from `I` (Frobenius norm) for
/// [`Rotation::from_matrix`] to accept `M` as a rotation.
pub const MATRIX_TOLERANCE: f64 = 1e-6;

/// The measurements [`Rotation::from_matrix`] validates a matrix with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatrixCheck {
    /// `‖MᵀM − I‖` (Frobenius norm); 0 for an orthogonal matrix.
    pub orthogonality_error: f64,
    /// `det M`; +1 for a rotation, −1 for a reflection.
    pub det: f64,
    /// Whether all nine entries are finite.
    pub finite: bool,
}

impl MatrixCheck {
    /// Whether `M` passes as a rotation: finite, `det > 0`, and orthogonal
    /// within [`MATRIX_TOLERANCE`].
    #[must_use]
    pub fn is_rotation(&self) -> bool {
        self.finite && self.det > 0.0 && self.orthogonality_error <= MATRIX_TOLERANCE
    }
}

/// Measures how close `m` is to a rotation matrix.
///
/// ```
/// use rotlab_core::{matrix_check, DMat3};
/// let check = matrix_check(DMat3::from_diagonal([1.0, 1.0, -1.0].into()));
/// assert_eq!(check.det, -1.0);
/// assert_eq!(check.orthogonality_error, 0.0);
/// assert!(!check.is_rotation());
/// ```
#[must_use]
pub fn matrix_check(m: DMat3) -> MatrixCheck {
    // MᵀM − I is symmetric; its entries are dot products of the columns.
    let (a, b, c) = (m.x_axis, m.y_axis, m.z_axis);
    let diagonal = [a.dot(a) - 1.0, b.dot(b) - 1.0, c.dot(c) - 1.0];
    let off = [a.dot(b), a.dot(c), b.dot(c)];
    let sum_sq =
        diagonal.iter().map(|x| x * x).sum::<f64>() + 2.0 * off.iter().map(|x| x * x).sum::<f64>();
    let orthogonality_error = sum_sq.sqrt();
    MatrixCheck {
        orthogonality_error,
        det: m.determinant(),
        finite: m.is_finite(),
    }
}

/// The error [`Rotation::from_matrix`] reports for `m`, if any.
pub(crate) fn validate(m: DMat3) -> Result<(), RotationError> {
    let check = matrix_check(m);
    if check.is_rotation() {
        return Ok(());
    }
    if !check.finite {
        return Err(RotationError::value(
            "matrix entries must be finite numbers",
        ));
    }
    let det = format_significant(check.det, 3);
    let orth = format_significant(check.orthogonality_error, 3);
    let orthogonal = check.orthogonality_error <= MATRIX_TOLERANCE;
    Err(RotationError::value(if check.det < 0.0 && orthogonal {
        format!("not a rotation: det = {det} (a reflection)")
    } else if check.det < 0.0 {
        format!(
            "not a rotation: det = {det} (a reflection), and the columns are not orthonormal (‖MᵀM − I‖ = {orth})"
        )
    } else {
        format!(
            "not a rotation: the columns are not orthonormal (‖MᵀM − I‖ = {orth}, tolerance {MATRIX_TOLERANCE:e}), det = {det}"
        )
    }))
}

/// The quaternion of a (validated) rotation matrix by Shepperd's method: the
/// largest of `w², x², y², z²` is found from the diagonal and the others
/// follow by division, so no square root of a small number is taken.
pub(crate) fn shepperd(m: DMat3) -> DQuat {
    let e = |r: usize, c: usize| m.col(c)[r];
    let (m00, m11, m22) = (e(0, 0), e(1, 1), e(2, 2));
    let trace = m00 + m11 + m22;
    let (w, x, y, z);
    if trace >= m00 && trace >= m11 && trace >= m22 {
        let r = (1.0 + trace).sqrt();
        let s = 0.5 / r;
        w = 0.5 * r;
        x = (e(2, 1) - e(1, 2)) * s;
        y = (e(0, 2) - e(2, 0)) * s;
        z = (e(1, 0) - e(0, 1)) * s;
    } else if m00 >= m11 && m00 >= m22 {
        let r = (1.0 + m00 - m11 - m22).sqrt();
        let s = 0.5 / r;
        x = 0.5 * r;
        w = (e(2, 1) - e(1, 2)) * s;
        y = (e(0, 1) + e(1, 0)) * s;
        z = (e(0, 2) + e(2, 0)) * s;
    } else if m11 >= m22 {
        let r = (1.0 - m00 + m11 - m22).sqrt();
        let s = 0.5 / r;
        y = 0.5 * r;
        w = (e(0, 2) - e(2, 0)) * s;
        x = (e(0, 1) + e(1, 0)) * s;
        z = (e(1, 2) + e(2, 1)) * s;
    } else {
        let r = (1.0 - m00 - m11 + m22).sqrt();
        let s = 0.5 / r;
        z = 0.5 * r;
        w = (e(1, 0) - e(0, 1)) * s;
        x = (e(0, 2) + e(2, 0)) * s;
        y = (e(1, 2) + e(2, 1)) * s;
    }
    DQuat::from_xyzw(x, y, z, w)
}

/// The 4×4 symmetric matrix `K` (order w, x, y, z) with
/// `qᵀ K q = tr(R(q)ᵀ M)` for unit `q`: the rotation maximising that trace is
/// both the nearest rotation to `M` and the Wahba/Davenport solution.
pub(crate) fn davenport_k(m: DMat3) -> [[f64; 4]; 4] {
    let e = |r: usize, c: usize| m.col(c)[r];
    let t = e(0, 0) + e(1, 1) + e(2, 2);
    let k = [e(2, 1) - e(1, 2), e(0, 2) - e(2, 0), e(1, 0) - e(0, 1)];
    let mut out = [[0.0; 4]; 4];
    out[0][0] = t;
    for i in 0..3 {
        out[0][i + 1] = k[i];
        out[i + 1][0] = k[i];
        for j in 0..3 {
            out[i + 1][j + 1] = e(i, j) + e(j, i) - if i == j { t } else { 0.0 };
        }
    }
    out
}

/// The rotation maximising `tr(Rᵀ M)`, that is minimising `‖M − R‖` over
/// SO(3).
pub(crate) fn maximise_trace(m: DMat3) -> Rotation {
    let (q, _) = top_eigenvector(davenport_k(m));
    Rotation::from_quat_wxyz(q).unwrap_or(Rotation::IDENTITY)
}

/// The rotation nearest to `m` in the Frobenius norm, and that distance
/// `‖M − R‖`.
///
/// This is the orthogonal polar factor of `M` with the determinant
/// correction (`R = U·diag(1, 1, det UVᵀ)·Vᵀ` for `M = UΣVᵀ`), so a reflection
/// is mapped to the nearest *rotation*, never to itself. It is computed as
/// the dominant eigenvector of the 4×4 Davenport matrix of `M` (Bar-Itzhack's
/// method), which equals the SVD answer and needs only a small symmetric
/// Jacobi solver. When the answer is not unique (e.g. `M = 0`) one of the
/// nearest rotations is returned.
///
/// # Errors
///
/// Only if an entry of `m` is not finite.
///
/// ```
/// use rotlab_core::{nearest_rotation, DMat3, Rotation};
/// let (r, distance) = nearest_rotation(DMat3::from_diagonal([2.0, 2.0, 2.0].into()))?;
/// assert!(r.approx_eq(&Rotation::IDENTITY, 1e-15));
/// assert!((distance - 3f64.sqrt()).abs() < 1e-14);
/// # Ok::<(), rotlab_core::RotationError>(())
/// ```
pub fn nearest_rotation(m: DMat3) -> Result<(Rotation, f64), RotationError> {
    if !m.is_finite() {
        return Err(RotationError::value(
            "matrix entries must be finite numbers",
        ));
    }
    let scale = m
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |acc, x| acc.max(x.abs()));
    // Scaling does not change the maximiser and keeps the eigen-solve in range.
    let scaled = if scale > 0.0 { m * (1.0 / scale) } else { m };
    let r = maximise_trace(scaled);
    let diff = m - r.to_matrix();
    let distance = diff
        .to_cols_array()
        .iter()
        .map(|x| x * x)
        .sum::<f64>()
        .sqrt();
    Ok((r, distance))
}
