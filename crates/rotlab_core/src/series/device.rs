//! The orientation a browser reports for the device it runs on: the W3C `DeviceOrientationEvent`
//! ([Device Orientation and Motion](https://www.w3.org/TR/orientation-event/), §4.1 and its
//! worked "Conversion to rotation matrix" example).
//!
//! W3C's convention: the Earth frame is East, North, Up (x, y, z); the device frame is x to the
//! right of the screen, y to its top, z out of the screen. `alpha` turns about z, then `beta`
//! about the new x′, then `gamma` about the newest y″: **intrinsic Z-X′-Y″**, degrees, alpha in
//! [0°, 360°), beta in [−180°, 180°), gamma in [−90°, 90°). In rotlab's terms that is the intrinsic
//! convention `ZXY`, `R = Rz(alpha)·Rx(beta)·Ry(gamma)`, an active rotation taking device
//! coordinates to Earth coordinates; rotlab's world x, y, z are read as East, North, Up and the
//! body's x, y, z as the device's.
//!
//! `ZXY`'s middle angle is beta, and its lock is at beta = ±90°: the phone held upright, where
//! alpha and gamma turn about the same (vertical) axis.

use crate::{EulerConvention, Rotation, RotationError};

/// The convention of the W3C angles: intrinsic Z-X′-Y″ (rotlab's `ZXY`).
pub const W3C_CONVENTION: EulerConvention = EulerConvention {
    axes: [crate::Axis::Z, crate::Axis::X, crate::Axis::Y],
    intrinsic: true,
};

/// `world_from_device` for a `deviceorientation` event's `alpha`, `beta`, `gamma` (degrees).
///
/// # Errors
/// If an angle is not finite (a browser sends `null` when it has no sensor).
///
/// ```
/// use rotlab_core::series::device::{world_from_device, W3C_CONVENTION};
/// use rotlab_core::DVec3;
/// // Flat on a table, top to the north: the identity.
/// assert!(world_from_device(0.0, 0.0, 0.0)?.approx_eq(&rotlab_core::Rotation::IDENTITY, 0.0));
/// // alpha = 90°: turned counter-clockwise seen from above; the top now points west.
/// let r = world_from_device(90.0, 0.0, 0.0)?;
/// assert!((r.apply(DVec3::Y) - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-15);
/// // beta = 90°: held upright, the top points up and the screen faces south (−y)...
/// let up = world_from_device(0.0, 90.0, 0.0)?;
/// assert!((up.apply(DVec3::Y) - DVec3::Z).length() < 1e-15);
/// assert!((up.apply(DVec3::Z) - DVec3::new(0.0, -1.0, 0.0)).length() < 1e-15);
/// // ...which is the gimbal lock of Z-X′-Y″.
/// assert!(up.to_euler(W3C_CONVENTION).gimbal.margin < 1e-7);
/// # Ok::<(), rotlab_core::RotationError>(())
/// ```
pub fn world_from_device(alpha: f64, beta: f64, gamma: f64) -> Result<Rotation, RotationError> {
    Rotation::from_euler(
        W3C_CONVENTION,
        [alpha.to_radians(), beta.to_radians(), gamma.to_radians()],
    )
}
