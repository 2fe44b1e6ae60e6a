//! Pieces the labs share: rotation pickers and number displays ([`widgets`]), a play/pause clock
//! ([`player`]), side-by-side scene views with painter overlays ([`views`]), and a small line
//! chart ([`chart`]), and a drawn ball for the space labs ([`ball`]). This module keeps the few helpers about rotations they all use.

mod ball;
mod chart;
pub mod math;
mod player;
mod views;
mod widgets;

pub use ball::{BallView, ball_view};
pub use chart::{Series, chart};
pub use player::Player;
pub use views::{columns, side_by_side, split_rows, turnable_view, view, view_with_handles};
pub use widgets::{
    euler_sliders, matrix_grid, number, quat_text, rotation_picker, rotation_pickers, vec_text,
};

use egui::Color32;
use rotlab_core::{DVec3, EulerConvention, Rotation};

/// Colours of the compared methods / paths (sRGB).
pub const COLORS: [Color32; 4] = crate::palette::LAB_PATHS;

/// The marked point whose path the labs draw: the aircraft's nose direction (body x) at radius 2.
pub const MARKED_POINT: DVec3 = DVec3::new(2.0, 0.0, 0.0);

/// The rotation with Euler angles `degrees` in `conv` (identity if an angle is not finite).
#[must_use]
pub fn from_degrees(conv: EulerConvention, degrees: [f64; 3]) -> Rotation {
    Rotation::from_euler(conv, degrees.map(f64::to_radians)).unwrap_or(Rotation::IDENTITY)
}

/// The Euler angles of `r` in `conv`, in degrees.
#[must_use]
pub fn to_degrees(r: &Rotation, conv: EulerConvention) -> [f64; 3] {
    r.to_euler(conv).angles.map(f64::to_degrees)
}
