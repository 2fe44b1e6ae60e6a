//! Every view of one rotation, derived at once: what the panel shows and `rotlab.state()` returns.

use std::fmt::Write as _;

use rotlab_core::{EulerConvention, GimbalReport, Rotation};

use super::{GIMBAL_WARNING, LabKind};

/// The derived views of a rotation. Angles in degrees, as the UI and the JS API show them.
#[derive(Clone, Debug)]
pub struct Snapshot {
    /// Scalar first: (w, x, y, z), the stored sign.
    pub quaternion: [f64; 4],
    /// Rows of the rotation matrix (it acts on column vectors).
    pub matrix: [[f64; 3]; 3],
    /// The convention of [`Self::euler_degrees`].
    pub convention: EulerConvention,
    /// Euler angles in degrees; angle i belongs to the i-th letter of the convention.
    pub euler_degrees: [f64; 3],
    /// The core's gimbal report for these angles.
    pub gimbal: GimbalReport,
    /// Unit rotation axis.
    pub axis: [f64; 3],
    /// Rotation angle about [`Self::axis`] in degrees, in [0, 180].
    pub angle_degrees: f64,
}

impl Snapshot {
    /// Derives every view of `r`, with Euler angles in `convention`.
    #[must_use]
    pub fn of(r: Rotation, convention: EulerConvention) -> Self {
        let m = r.to_matrix();
        let euler = r.to_euler(convention);
        let (axis, angle) = r.to_axis_angle();
        Self {
            quaternion: r.wxyz(),
            matrix: [0, 1, 2].map(|i| m.row(i).to_array()),
            convention,
            euler_degrees: euler.angles.map(f64::to_degrees),
            gimbal: euler.gimbal,
            axis: axis.to_array(),
            angle_degrees: angle.to_degrees(),
        }
    }

    /// True when the UI warns about gimbal lock: exactly locked, or within [`GIMBAL_WARNING`].
    #[must_use]
    pub fn near_gimbal_lock(&self) -> bool {
        self.gimbal.locked || self.gimbal.margin < GIMBAL_WARNING
    }

    /// The `rotlab.state()` object as JSON, with `backend` ("webgpu", "webgl2", …) and the open
    /// lab (`null` when none) added.
    #[must_use]
    pub fn to_json(&self, backend: &str, lab: Option<LabKind>) -> String {
        let mut s = String::with_capacity(512);
        s.push_str("{\"quaternion\":");
        push_array(&mut s, &self.quaternion);
        s.push_str(",\"matrix\":[");
        for (i, row) in self.matrix.iter().enumerate() {
            if i > 0 {
                s.push(',');
            }
            push_array(&mut s, row);
        }
        let _ = write!(
            s,
            "],\"euler\":{{\"seq\":\"{}\",\"degrees\":",
            self.convention.name()
        );
        push_array(&mut s, &self.euler_degrees);
        s.push_str("},\"axis_angle\":{\"axis\":");
        push_array(&mut s, &self.axis);
        let _ = write!(
            s,
            ",\"degrees\":{}}},\"gimbal_lock\":{{\"locked\":{},\"margin_degrees\":{}}},\"backend\":\"{}\",\"lab\":{}}}",
            json_number(self.angle_degrees),
            self.near_gimbal_lock(),
            json_number(self.gimbal.margin.to_degrees()),
            backend.escape_default(),
            lab.map_or_else(|| "null".to_owned(), |l| format!("\"{}\"", l.name())),
        );
        s
    }
}

fn push_array(s: &mut String, values: &[f64]) {
    s.push('[');
    for (i, v) in values.iter().enumerate() {
        if i > 0 {
            s.push(',');
        }
        s.push_str(&json_number(*v));
    }
    s.push(']');
}

/// Shortest round-trip decimal; JSON has no NaN or infinity, so those become `null`.
fn json_number(v: f64) -> String {
    if v.is_finite() {
        format!("{v:?}")
    } else {
        "null".to_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_has_every_field_and_exact_numbers() {
        let r = Rotation::from_euler(EulerConvention::NOTES_XYZ, [30f64.to_radians(), 0.0, 0.0])
            .expect("finite");
        let json =
            Snapshot::of(r, EulerConvention::NOTES_XYZ).to_json("webgl2", Some(LabKind::TwoD));
        for key in [
            "\"quaternion\":[",
            "\"matrix\":[[",
            "\"seq\":\"xyz\"",
            "\"axis_angle\"",
            "\"locked\":false",
            "\"backend\":\"webgl2\"",
        ] {
            assert!(json.contains(key), "{key} missing in {json}");
        }
        let w = format!("{:?}", r.wxyz()[0]);
        assert!(
            json.contains(&w),
            "w must be written with every digit: {json}"
        );
    }

    #[test]
    fn near_lock_is_reported() {
        let r = Rotation::from_euler(EulerConvention::NOTES_XYZ, [0.3, 89.5f64.to_radians(), 0.2])
            .expect("finite");
        assert!(Snapshot::of(r, EulerConvention::NOTES_XYZ).near_gimbal_lock());
        let r = Rotation::from_euler(EulerConvention::NOTES_XYZ, [0.3, 88f64.to_radians(), 0.2])
            .expect("finite");
        assert!(!Snapshot::of(r, EulerConvention::NOTES_XYZ).near_gimbal_lock());
    }
}
