//! Rotation by conjugation, step by step, as the notes derive it: `v ↦ q·(0, v)·q⁻¹`, and the
//! closed form `v + 2a(b×v) − 2(b×v)×b` for `q = a + b` (scalar `a`, vector `b`).

use glam::{DQuat, DVec3};

use crate::Rotation;

/// Every intermediate value of rotating `v` by conjugation with the stored sign of `q`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conjugation {
    /// `q = a + b`, as stored.
    pub q: DQuat,
    /// The pure quaternion `p = 0 + v`.
    pub p: DQuat,
    /// `q·p = (−b·v) + (a v + b×v)`.
    pub qp: DQuat,
    /// `q⁻¹ = a − b` (unit `q`).
    pub q_inverse: DQuat,
    /// `q·p·q⁻¹`: a pure quaternion whose vector part is the image of `v`.
    pub qpq: DQuat,
    /// `b×v`.
    pub b_cross_v: DVec3,
    /// `(b×v)×b`.
    pub b_cross_v_cross_b: DVec3,
    /// The notes' closed form `v + 2a(b×v) − 2(b×v)×b`.
    pub by_formula: DVec3,
}

impl Rotation {
    /// Rotates `v` by conjugation and returns every step (the `apply` lab shows them).
    ///
    /// ```
    /// use rotlab_core::{DVec3, Rotation};
    /// let r = Rotation::from_axis_angle(DVec3::new(1.0, -2.0, 0.5), 1.3).unwrap();
    /// let v = DVec3::new(0.3, 0.7, -1.1);
    /// let c = r.conjugation(v);
    /// assert!((c.by_formula - r.apply(v)).length() < 1e-15);
    /// assert!(c.qpq.w.abs() < 1e-15);
    /// assert!((DVec3::new(c.qpq.x, c.qpq.y, c.qpq.z) - r.apply(v)).length() < 1e-15);
    /// ```
    #[must_use]
    pub fn conjugation(&self, v: DVec3) -> Conjugation {
        let q = self.quat();
        let (a, b) = (q.w, DVec3::new(q.x, q.y, q.z));
        let p = DQuat::from_xyzw(v.x, v.y, v.z, 0.0);
        let qp = q * p;
        let q_inverse = self.inverse().quat();
        let b_cross_v = b.cross(v);
        let b_cross_v_cross_b = b_cross_v.cross(b);
        Conjugation {
            q,
            p,
            qp,
            q_inverse,
            qpq: qp * q_inverse,
            b_cross_v,
            b_cross_v_cross_b,
            by_formula: v + 2.0 * a * b_cross_v - 2.0 * b_cross_v_cross_b,
        }
    }
}
