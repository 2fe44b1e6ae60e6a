//! Rotation mathematics for rotlab: SO(3) as unit quaternions, rotation
//! matrices, axis-angle, rotation vectors, Euler angles in all 24 `SciPy`
//! conventions (with gimbal-lock reports), and text parsing.
//!
//! f64 throughout; no graphics. The mathematics follows Davis, *Rotations*.
//!
//! # Conventions
//!
//! Each statement below is checked by the doc test after it.
//!
//! * **Active, right-handed rotations; matrices act on column vectors**
//!   (`v' = M v`, printed row-major). A quarter turn about z takes y to −x:
//!
//! ```
//! use rotlab_core::{Axis, DVec3, Rotation};
//! use std::f64::consts::FRAC_PI_2;
//! let r = Rotation::elementary(Axis::Z, FRAC_PI_2);
//! assert!((r.apply(DVec3::Y) - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-15);
//! assert!((r.to_matrix() * DVec3::Y - r.apply(DVec3::Y)).length() < 1e-15);
//! // Row-major: the (row 0, column 1) entry of Z(π/2) is −sin(π/2) = −1.
//! assert!((r.to_matrix().col(1).x + 1.0).abs() < 1e-15);
//! ```
//!
//! * **Quaternions are written `(w, x, y, z)`, scalar first**, and `q`
//!   rotates about its axis through *twice* its polar angle: a quarter turn
//!   about x is `cos π/4 + i sin π/4`.
//!
//! ```
//! use rotlab_core::{DVec3, Rotation};
//! use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
//! let q = Rotation::from_axis_angle(DVec3::X, FRAC_PI_2)?.wxyz();
//! let want = [FRAC_PI_4.cos(), FRAC_PI_4.sin(), 0.0, 0.0];
//! assert!(q.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-15));
//! # Ok::<(), rotlab_core::RotationError>(())
//! ```
//!
//! * **Composition**: `s * t == s.after(&t)` is "`t` first, then `s`", the
//!   notes' `S ∘ T`, with matrix `N·M`:
//!
//! ```
//! use rotlab_core::{Axis, DVec3, Rotation};
//! let t = Rotation::elementary(Axis::X, 0.3);
//! let s = Rotation::elementary(Axis::Z, 1.1);
//! let v = DVec3::new(0.2, -0.5, 0.9);
//! assert!(((s * t).apply(v) - s.apply(t.apply(v))).length() < 1e-15);
//! assert!((s * t).to_matrix().abs_diff_eq(s.to_matrix() * t.to_matrix(), 1e-15));
//! ```
//!
//! * **Euler angles** use `SciPy`'s names: lowercase = extrinsic (fixed
//!   world axes, applied in the written order), uppercase = intrinsic (body
//!   axes); angle `i` belongs to letter `i`. The notes' x-y-z rotation is
//!   extrinsic `"xyz"`, `R = Z(γ)·Y(β)·X(α)`; intrinsic `"XYZ"` is
//!   `R = X(α)·Y(β)·Z(γ)`:
//!
//! ```
//! use rotlab_core::{Axis, EulerConvention, Rotation};
//! let [a, b, c] = [0.1, -0.7, 2.3];
//! let (x, y, z) = (
//!     Rotation::elementary(Axis::X, a),
//!     Rotation::elementary(Axis::Y, b),
//!     Rotation::elementary(Axis::Z, c),
//! );
//! let extrinsic = Rotation::from_euler(EulerConvention::NOTES_XYZ, [a, b, c])?;
//! assert!(extrinsic.approx_eq(&(z * y * x), 1e-15));
//! let intrinsic = Rotation::from_euler(EulerConvention::parse("XYZ")?, [a, b, c])?;
//! assert!(intrinsic.approx_eq(&(x * y * z), 1e-15));
//! # Ok::<(), rotlab_core::RotationError>(())
//! ```
//!
//! * **Ranges** (as `SciPy`): first and third angle in `(−π, π]`, middle in
//!   `[−π/2, π/2]` (Tait-Bryan) or `[0, π]` (proper). Gimbal lock is
//!   *reported*, never hidden; at exact lock the third angle is 0.
//!
//! ```
//! use rotlab_core::{EulerConvention, Rotation, Surviving};
//! use std::f64::consts::FRAC_1_SQRT_2;
//! // A quarter turn about y: the notes' x-y-z angles lock at β = π/2.
//! let r = Rotation::from_quat_wxyz([FRAC_1_SQRT_2, 0.0, FRAC_1_SQRT_2, 0.0])?;
//! let e = r.to_euler(EulerConvention::NOTES_XYZ);
//! assert!(e.gimbal.locked);
//! assert_eq!(e.gimbal.survives, Surviving::Difference); // only γ − α
//! assert!((e.angles[1] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
//! assert_eq!(e.angles[2], 0.0);
//! # Ok::<(), rotlab_core::RotationError>(())
//! ```
//!
//! * **The plane**: [`Rotation2`] is an angle, a 2×2 matrix and a unit
//!   complex number at once; composing adds angles.
//!
//! ```
//! use rotlab_core::{DVec2, Rotation2};
//! use std::f64::consts::FRAC_PI_6;
//! let v = Rotation2::from_angle(FRAC_PI_6).apply(DVec2::X);
//! assert!((v - DVec2::new(3f64.sqrt() / 2.0, 0.5)).length() < 1e-15);
//! ```
//!
//! Angles are radians everywhere in code; only [`text`] speaks degrees.
//!
//! # Contents
//!
//! * [`Rotation`]: construction from and conversion to quaternions,
//!   matrices ([`nearest_rotation`] for matrices that are not quite
//!   rotations), axis-angle, rotation vectors, Euler angles
//!   ([`EulerConvention`], [`EulerAngles`], [`GimbalReport`]), the polar
//!   form, `exp`/`log`/`powf`/`sqrt`.
//! * [`interp`]: slerp, nlerp, a C¹ keyframe [`interp::Spline`], the mean.
//! * [`align`]: the rotation that best maps one set of vectors to another.
//! * [`space`]: SO(3) as a space: the quaternion hemisphere and the
//!   rotation-vector ball, stereographic projection, distances, angular
//!   velocity, the belt trick.
//! * [`text`]: the URL fragment and pasted numbers; never panics.
//! * [`Frame`]: the frame presets (ROS, NED, glTF, Unity, Unreal, Blender) as a change of
//!   basis, with each system's own Euler angles.
//! * [`conventions`]: active/passive, Hamilton/JPL, scalar first/last, row/column vectors and
//!   storage.
//! * [`detective`]: which reading of pasted numbers reproduces what was expected.
//! * [`notes`]: the notes' own hand computations step by step (the inverses, the complex
//!   numbers off the unit circle, the quaternion algebra, the symbolic Euler matrices, the
//!   extraction recipe), each checked against rotlab's methods.
//! * [`SplitMix64`] and [`random_rotation`]: seeded, uniform on SO(3).

#![warn(missing_docs)]

pub mod align;
mod axis;
mod conjugation;
pub mod conventions;
pub mod detective;
mod eigen;
mod error;
mod euler;
mod euler_conversion;
mod frames;
pub mod interp;
mod matrix;
pub mod notes;
mod random;
mod rotation;
mod rotation2;
pub mod series;
pub mod space;
pub mod text;

pub use axis::Axis;
pub use conjugation::Conjugation;
pub use error::{ErrorKind, RotationError};
pub use euler::{EulerAngles, EulerConvention, GimbalReport, GimbalRing, Surviving};
pub use frames::{Frame, FrameEuler};
pub use glam::{DMat2, DMat3, DQuat, DVec2, DVec3};
pub use matrix::{MATRIX_TOLERANCE, MatrixCheck, matrix_check, nearest_rotation};
pub use random::{SplitMix64, random_rotation};
pub use rotation::{Polar, Rotation};
pub use rotation2::Rotation2;

#[cfg(test)]
mod tests;
