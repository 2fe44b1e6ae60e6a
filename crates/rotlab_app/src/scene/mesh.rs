//! CPU-side triangle meshes (f32, ready for the GPU), each in its part's own frame, and the shapes
//! the scene is made of: tubes, arrows, cones, spheres, flat grid lines and translucent fans.
//!
//! Lines are real geometry (tubes of a given world radius), so they stay readable on a projector.

use bytemuck::{Pod, Zeroable};
#[cfg(test)]
use glam::Mat3;
use glam::Vec3;

/// One vertex as the GPU reads it. A zero normal means "unlit" (drawn in its plain colour).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    /// Position in the mesh's frame.
    pub position: [f32; 3],
    /// Normal (unit) in the mesh's frame, or zero for unlit geometry.
    pub normal: [f32; 3],
    /// Linear RGB and alpha (alpha is used only by translucent passes).
    pub color: [f32; 4],
}

/// An indexed triangle list.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertices.
    pub vertices: Vec<Vertex>,
    /// Triangle indices into `vertices`.
    pub indices: Vec<u32>,
}

/// Facets around a tube; enough to look round at the sizes the scene uses.
const TUBE_SIDES: usize = 14;

impl Mesh {
    /// True when there is nothing to draw.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.indices.is_empty()
    }

    fn next_index(&self) -> u32 {
        self.vertices.len() as u32
    }

    fn push(&mut self, position: Vec3, normal: Vec3, color: [f32; 4]) {
        self.vertices.push(Vertex {
            position: position.to_array(),
            normal: normal.to_array(),
            color,
        });
    }

    /// Appends `other` with its positions and normals turned by `rotation`.
    #[cfg(test)]
    pub fn append_rotated(&mut self, other: &Self, rotation: Mat3) {
        let base = self.next_index();
        self.vertices.extend(other.vertices.iter().map(|v| Vertex {
            position: (rotation * Vec3::from(v.position)).to_array(),
            normal: (rotation * Vec3::from(v.normal)).to_array(),
            color: v.color,
        }));
        self.indices.extend(other.indices.iter().map(|i| base + i));
    }

    /// Appends a flat-shaded triangle (normal from the winding; lighting is two-sided).
    pub fn triangle(&mut self, corners: [Vec3; 3], color: [f32; 4]) {
        let [a, b, c] = corners;
        let normal = (b - a).cross(c - a).normalize_or_zero();
        if normal == Vec3::ZERO {
            return;
        }
        let base = self.next_index();
        for p in corners {
            self.push(p, normal, color);
        }
        self.indices.extend_from_slice(&[base, base + 1, base + 2]);
    }

    /// Appends a disc of `radius` at `center` facing `normal` (used to cap tubes and cones).
    fn disc(&mut self, center: Vec3, normal: Vec3, radius: f32, color: [f32; 4]) {
        let (u, v) = normal.any_orthonormal_pair();
        let base = self.next_index();
        self.push(center, normal, color);
        for k in 0..TUBE_SIDES {
            let a = k as f32 / TUBE_SIDES as f32 * std::f32::consts::TAU;
            self.push(center + radius * (a.cos() * u + a.sin() * v), normal, color);
        }
        for k in 0..TUBE_SIDES as u32 {
            let next = (k + 1) % TUBE_SIDES as u32;
            self.indices
                .extend_from_slice(&[base, base + 1 + k, base + 1 + next]);
        }
    }

    /// Appends a tube of `radius` along the polyline `points` (closed: the last point joins the
    /// first). Open tubes get flat end caps. Frames are parallel-transported so the tube never twists.
    pub fn tube(&mut self, points: &[Vec3], radius: f32, color: [f32; 4], closed: bool) {
        let points: Vec<Vec3> = dedup(points);
        let n = points.len();
        if n < 2 || radius <= 0.0 {
            return;
        }
        let tangent = |i: usize| -> Vec3 {
            let (prev, next) = if closed {
                (points[(i + n - 1) % n], points[(i + 1) % n])
            } else {
                (points[i.saturating_sub(1)], points[(i + 1).min(n - 1)])
            };
            (next - prev).normalize_or(Vec3::X)
        };
        let base = self.next_index();
        let mut normal = tangent(0).any_orthonormal_vector();
        for (i, &p) in points.iter().enumerate() {
            let t = tangent(i);
            normal = (normal - normal.dot(t) * t).normalize_or(t.any_orthonormal_vector());
            let binormal = t.cross(normal);
            for k in 0..TUBE_SIDES {
                let a = k as f32 / TUBE_SIDES as f32 * std::f32::consts::TAU;
                let dir = a.cos() * normal + a.sin() * binormal;
                self.push(p + radius * dir, dir, color);
            }
        }
        let sides = TUBE_SIDES as u32;
        let segments = if closed { n } else { n - 1 };
        for i in 0..segments as u32 {
            let ring = base + i * sides;
            let next_ring = base + ((i + 1) % n as u32) * sides;
            for k in 0..sides {
                let k2 = (k + 1) % sides;
                let (a, b, c, d) = (ring + k, ring + k2, next_ring + k2, next_ring + k);
                self.indices.extend_from_slice(&[a, b, c, a, c, d]);
            }
        }
        if !closed {
            self.disc(points[0], -tangent(0), radius, color);
            self.disc(points[n - 1], tangent(n - 1), radius, color);
        }
    }

    /// Appends a cone from a base disc at `base` to the point `tip`.
    pub fn cone(&mut self, base: Vec3, tip: Vec3, radius: f32, color: [f32; 4]) {
        let axis = tip - base;
        let length = axis.length();
        if length <= 0.0 || radius <= 0.0 {
            return;
        }
        let dir = axis / length;
        let (u, v) = dir.any_orthonormal_pair();
        let first = self.next_index();
        for k in 0..=TUBE_SIDES {
            let a = k as f32 / TUBE_SIDES as f32 * std::f32::consts::TAU;
            let radial = a.cos() * u + a.sin() * v;
            // Slanted normal of a cone surface.
            let normal = (radial * length + dir * radius).normalize();
            self.push(base + radius * radial, normal, color);
            self.push(tip, normal, color);
        }
        for k in 0..TUBE_SIDES as u32 {
            let (rim, apex, next_rim) = (first + 2 * k, first + 2 * k + 1, first + 2 * k + 2);
            self.indices.extend_from_slice(&[rim, next_rim, apex]);
        }
        self.disc(base, -dir, radius, color);
    }

    /// Appends an arrow from `from` to `to`: a tube of `radius` and a cone head.
    pub fn arrow(&mut self, from: Vec3, to: Vec3, radius: f32, color: [f32; 4]) {
        let length = from.distance(to);
        if length <= 1e-6 {
            return;
        }
        let dir = (to - from) / length;
        let head = (radius * 7.0).min(length * 0.45);
        let neck = to - dir * head;
        self.tube(&[from, neck], radius, color, false);
        self.cone(neck, to, radius * 2.6, color);
    }

    /// Appends a low-polygon sphere.
    pub fn sphere(&mut self, center: Vec3, radius: f32, color: [f32; 4]) {
        const RINGS: u32 = 8;
        const SEGMENTS: u32 = 14;
        let base = self.next_index();
        for i in 0..=RINGS {
            let theta = i as f32 / RINGS as f32 * std::f32::consts::PI;
            for j in 0..=SEGMENTS {
                let phi = j as f32 / SEGMENTS as f32 * std::f32::consts::TAU;
                let n = Vec3::new(
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    theta.cos(),
                );
                self.push(center + radius * n, n, color);
            }
        }
        for i in 0..RINGS {
            for j in 0..SEGMENTS {
                let a = base + i * (SEGMENTS + 1) + j;
                let b = a + SEGMENTS + 1;
                self.indices
                    .extend_from_slice(&[a, b, a + 1, a + 1, b, b + 1]);
            }
        }
    }

    /// Appends an unlit flat strip of `width` from `a` to `b`, lying in the plane with `plane_normal`.
    pub fn flat_line(&mut self, a: Vec3, b: Vec3, width: f32, plane_normal: Vec3, color: [f32; 4]) {
        let side = (b - a).cross(plane_normal).normalize_or_zero() * (0.5 * width);
        if side == Vec3::ZERO {
            return;
        }
        let base = self.next_index();
        for p in [a - side, a + side, b + side, b - side] {
            self.push(p, Vec3::ZERO, color);
        }
        self.indices
            .extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
    }

    /// Appends an unlit triangle fan from `center` over the polyline `rim` (a filled sector).
    pub fn fan(&mut self, center: Vec3, rim: &[Vec3], color: [f32; 4]) {
        if rim.len() < 2 {
            return;
        }
        let base = self.next_index();
        self.push(center, Vec3::ZERO, color);
        for &p in rim {
            self.push(p, Vec3::ZERO, color);
        }
        for k in 0..rim.len() as u32 - 1 {
            self.indices
                .extend_from_slice(&[base, base + 1 + k, base + 2 + k]);
        }
    }
}

/// Removes consecutive duplicate points (they would give undefined tangents).
fn dedup(points: &[Vec3]) -> Vec<Vec3> {
    let mut out: Vec<Vec3> = Vec::with_capacity(points.len());
    for &p in points {
        if out.last().is_none_or(|q| q.distance_squared(p) > 1e-12) {
            out.push(p);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn indices_valid(mesh: &Mesh) -> bool {
        mesh.indices.len().is_multiple_of(3)
            && mesh
                .indices
                .iter()
                .all(|&i| (i as usize) < mesh.vertices.len())
    }

    #[test]
    fn shapes_have_valid_indices_and_unit_normals() {
        let mut mesh = Mesh::default();
        let white = [1.0; 4];
        mesh.arrow(Vec3::ZERO, Vec3::X, 0.02, white);
        mesh.tube(&[Vec3::X, Vec3::Y, -Vec3::X, -Vec3::Y], 0.03, white, true);
        mesh.sphere(Vec3::Z, 0.1, white);
        mesh.flat_line(Vec3::ZERO, Vec3::Y, 0.01, Vec3::Z, white);
        mesh.fan(Vec3::ZERO, &[Vec3::X, Vec3::Y, -Vec3::X], white);
        assert!(indices_valid(&mesh));
        assert!(mesh.vertices.iter().all(|v| {
            let n = Vec3::from(v.normal).length();
            n == 0.0 || (n - 1.0).abs() < 1e-4
        }));
    }

    #[test]
    fn degenerate_input_adds_nothing() {
        let mut mesh = Mesh::default();
        mesh.arrow(Vec3::X, Vec3::X, 0.02, [1.0; 4]);
        mesh.tube(&[Vec3::Y, Vec3::Y], 0.02, [1.0; 4], false);
        mesh.triangle([Vec3::ZERO, Vec3::X, Vec3::X * 2.0], [1.0; 4]);
        assert!(mesh.is_empty() && mesh.vertices.is_empty());
    }

    #[test]
    fn tube_stays_at_its_radius() {
        let mut mesh = Mesh::default();
        let circle: Vec<Vec3> = (0..64)
            .map(|k| {
                let a = k as f32 / 64.0 * std::f32::consts::TAU;
                2.0 * Vec3::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        mesh.tube(&circle, 0.05, [1.0; 4], true);
        for v in &mesh.vertices {
            let p = Vec3::from(v.position);
            let on_circle = 2.0 * Vec3::new(p.x, p.y, 0.0).normalize();
            assert!(((p - on_circle).length() - 0.05).abs() < 2e-3);
        }
    }
}
