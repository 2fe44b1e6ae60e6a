//! The conversions between rotations and Euler angles: composing the three elementary turns, and
//! taking a rotation apart again (with the gimbal report), for every one of the 24 conventions.

use std::f64::consts::{FRAC_PI_2, PI};

use glam::DQuat;

use crate::axis::elementary_quat;
use crate::euler::{EulerAngles, EulerConvention, GimbalReport, Surviving};
use crate::{Rotation, RotationError};

/// Conversions between rotations and Euler angles.
impl Rotation {
    /// From Euler angles (radians) in the given convention.
    ///
    /// # Errors
    ///
    /// If an angle is not finite.
    ///
    /// ```
    /// use rotlab_core::{EulerConvention, Rotation};
    /// let r = Rotation::from_euler(EulerConvention::NOTES_XYZ, [30f64.to_radians(), 0.0, 0.0])?;
    /// let h = 15f64.to_radians();
    /// let want = [h.cos(), h.sin(), 0.0, 0.0];
    /// assert!(r.wxyz().iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-12));
    /// # Ok::<(), rotlab_core::RotationError>(())
    /// ```
    pub fn from_euler(conv: EulerConvention, angles: [f64; 3]) -> Result<Rotation, RotationError> {
        if angles.iter().any(|a| !a.is_finite()) {
            return Err(RotationError::value(format!(
                "Euler angles must be finite numbers, got ({}, {}, {})",
                angles[0], angles[1], angles[2]
            )));
        }
        Ok(compose(conv, angles))
    }

    /// The Euler angles in the given convention, with a gimbal-lock report.
    /// See [`EulerConvention`] for ranges.
    #[inline]
    #[must_use]
    pub fn to_euler(&self, conv: EulerConvention) -> EulerAngles {
        decompose(self.quat(), conv)
    }
}

/// `from_euler` without the finiteness check.
fn compose(conv: EulerConvention, angles: [f64; 3]) -> Rotation {
    let q = |i: usize| elementary_quat(conv.axes[i], angles[i]);
    let product = if conv.intrinsic {
        q(0) * q(1) * q(2)
    } else {
        q(2) * q(1) * q(0)
    };
    Rotation::from_unit(product)
}

/// The sign of the permutation `(i, j, k)` of `(0, 1, 2)`: +1 even, −1 odd.
fn parity(i: usize, j: usize, k: usize) -> f64 {
    if (i + 1) % 3 == j && (j + 1) % 3 == k {
        1.0
    } else {
        -1.0
    }
}

/// Wraps an angle from `[−2π, 2π]` into `(−π, π]`.
fn wrap(a: f64) -> f64 {
    if a <= -PI {
        a + 2.0 * PI
    } else if a > PI {
        a - 2.0 * PI
    } else {
        a
    }
}

/// Bernardes & Viollet (2022), as in `SciPy`'s `_compute_euler_from_quat`,
/// without a threshold: the half sum and half difference are used whenever
/// both are defined, and the lock branch is taken only when one is not.
fn decompose(q: DQuat, conv: EulerConvention) -> EulerAngles {
    let seq = conv.extrinsic_sequence();
    let (i, j) = (seq[0].index(), seq[1].index());
    let proper = seq[0] == seq[2];
    let k = if proper { 3 - i - j } else { seq[2].index() };
    let sign = parity(i, j, k);
    let v = [q.x, q.y, q.z];
    // Permute (and for Tait-Bryan, rotate by π/4) into the proper-Euler form
    // a + b·e_i + c·e_j + d·e_k with a = cos(β/2)cos((θ1+θ3)/2) etc.
    let (a, b, c, d) = if proper {
        (q.w, v[i], v[j], v[k] * sign)
    } else {
        (
            q.w - v[j],
            v[i] + v[k] * sign,
            v[j] + q.w,
            v[k] * sign - v[i],
        )
    };
    // |a|, |b|, |c|, |d| ≤ √2, so the plain square root neither overflows
    // nor underflows where it matters, and is much faster than `hypot`.
    let n_ab = (a * a + b * b).sqrt();
    let n_cd = (c * c + d * d).sqrt();
    // margin = min(β', π − β') for the proper-form middle angle β' ∈ [0, π],
    // each computed from its own atan2 so that both ends are accurate.
    let near_zero = n_cd <= n_ab;
    let margin = 2.0
        * if near_zero {
            n_cd.atan2(n_ab)
        } else {
            n_ab.atan2(n_cd)
        };
    let middle_proper = if near_zero { margin } else { PI - margin };
    let middle = if proper {
        middle_proper
    } else {
        middle_proper - FRAC_PI_2
    };

    let half_sum = b.atan2(a);
    let half_diff = d.atan2(c);
    let tb_sign = if proper { 1.0 } else { sign };
    let sum_undefined = a == 0.0 && b == 0.0;
    let diff_undefined = c == 0.0 && d == 0.0;
    let locked = sum_undefined || diff_undefined;
    // Final angles: at a lock the third is 0 and the surviving combination
    // goes into the first.
    let (first, third) = if diff_undefined {
        (
            if conv.intrinsic {
                tb_sign * 2.0 * half_sum
            } else {
                2.0 * half_sum
            },
            0.0,
        )
    } else if sum_undefined {
        (
            if conv.intrinsic {
                tb_sign * 2.0 * half_diff
            } else {
                -2.0 * half_diff
            },
            0.0,
        )
    } else {
        let t1 = half_sum - half_diff;
        let t3 = tb_sign * (half_sum + half_diff);
        if conv.intrinsic { (t3, t1) } else { (t1, t3) }
    };
    // At β' = 0 only θ1 + θ3' survives, at β' = π only θ3' − θ1, where
    // θ3' = tb_sign·θ3; Sum/Difference are symmetric in θ1 ↔ θ3.
    let sum_at_zero = tb_sign > 0.0;
    let survives = if near_zero == sum_at_zero {
        Surviving::Sum
    } else {
        Surviving::Difference
    };
    EulerAngles {
        angles: [wrap(first), middle, wrap(third)],
        gimbal: GimbalReport {
            locked,
            margin,
            survives,
        },
    }
}
