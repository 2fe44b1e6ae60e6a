//! Helpers shared by the core's tests, so each exists once: the integration
//! tests use it as `mod support;`, the unit tests (`src/tests/`) and the
//! accuracy example through `#[path]`. Quaternions are compared with
//! [`Rotation::max_abs_diff`](rotlab_core::Rotation::max_abs_diff).

#![allow(dead_code, reason = "each test crate uses the helpers it needs")]

use glam::DMat3;

/// f64's machine epsilon: accuracy is measured in multiples of it.
pub const EPS: f64 = f64::EPSILON;

/// The largest absolute difference of the entries of `a` and `b`.
pub fn matrix_error(a: DMat3, b: DMat3) -> f64 {
    (a - b)
        .to_cols_array()
        .iter()
        .fold(0.0, |m, x| m.max(x.abs()))
}
