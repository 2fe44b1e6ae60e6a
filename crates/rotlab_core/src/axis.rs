//! [`Axis`]: the three coordinate axes, and the elementary rotations about them.

use glam::{DQuat, DVec3};

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis, `(1, 0, 0)`.
    X,
    /// The y axis, `(0, 1, 0)`.
    Y,
    /// The z axis, `(0, 0, 1)`.
    Z,
}

impl Axis {
    /// The three axes in order x, y, z.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The unit vector along the axis.
    #[must_use]
    pub fn unit(self) -> DVec3 {
        match self {
            Axis::X => DVec3::X,
            Axis::Y => DVec3::Y,
            Axis::Z => DVec3::Z,
        }
    }

    /// `'x'`, `'y'` or `'z'`.
    #[must_use]
    pub fn letter(self) -> char {
        match self {
            Axis::X => 'x',
            Axis::Y => 'y',
            Axis::Z => 'z',
        }
    }

    /// 0, 1 or 2.
    #[must_use]
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// The axis named by `c` (either case).
    pub(crate) fn from_letter(c: char) -> Option<Axis> {
        match c.to_ascii_lowercase() {
            'x' => Some(Axis::X),
            'y' => Some(Axis::Y),
            'z' => Some(Axis::Z),
            _ => None,
        }
    }
}

/// `cos(θ/2) + e sin(θ/2)` for the coordinate axis `e`.
pub(crate) fn elementary_quat(axis: Axis, angle: f64) -> DQuat {
    let (s, c) = (0.5 * angle).sin_cos();
    match axis {
        Axis::X => DQuat::from_xyzw(s, 0.0, 0.0, c),
        Axis::Y => DQuat::from_xyzw(0.0, s, 0.0, c),
        Axis::Z => DQuat::from_xyzw(0.0, 0.0, s, c),
    }
}
