//! Orbit-camera maths: view and projection matrices, screen projection for labels.
//!
//! World frame: right-handed, z up. The camera looks at the origin from a point on a sphere.

use glam::{Mat4, Vec2, Vec3, Vec4Swizzles as _};

use super::OrbitCamera;

/// Vertical field of view (radians).
pub const FOV_Y: f32 = 0.75;
/// Pitch is kept inside ±`PITCH_LIMIT` so the view never flips over the pole.
pub const PITCH_LIMIT: f32 = 1.50;
/// Zoom range of the camera distance.
pub const DISTANCE_RANGE: (f32, f32) = (2.5, 30.0);

impl OrbitCamera {
    /// Camera position in world coordinates.
    #[must_use]
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.distance * Vec3::new(cp * cy, cp * sy, sp)
    }

    /// Orbits by a screen drag of (`dx`, `dy`) points, y down; `sensitivity` is radians per point.
    pub fn orbit(&mut self, dx: f32, dy: f32, sensitivity: f32) {
        self.yaw -= dx * sensitivity;
        self.pitch = (self.pitch + dy * sensitivity).clamp(-PITCH_LIMIT, PITCH_LIMIT);
        self.yaw = self.yaw.rem_euclid(std::f32::consts::TAU);
    }

    /// Zooms by a factor (>1 brings the camera closer), clamped to `DISTANCE_RANGE`.
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(DISTANCE_RANGE.0, DISTANCE_RANGE.1);
        }
    }

    /// View and projection for a viewport of the given aspect ratio (width / height).
    #[must_use]
    pub fn matrices(&self, aspect: f32) -> CameraMatrices {
        let eye = self.eye();
        let view = glam::camera::rh::view::look_at_mat4(eye, Vec3::ZERO, Vec3::Z);
        let aspect = if aspect.is_finite() && aspect > 1e-3 {
            aspect
        } else {
            1.0
        };
        let far = self.distance + 20.0;
        let proj = glam::camera::rh::proj::directx::perspective(FOV_Y, aspect, 0.05, far);
        let view_proj = proj * view;
        CameraMatrices {
            view_proj,
            clip_to_world: view_proj.inverse(),
            eye,
        }
    }
}

/// The matrices of one frame, shared by the GPU and the label projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraMatrices {
    /// Clip from world (wgpu clip space: z in 0..1).
    pub view_proj: Mat4,
    /// World from clip: the inverse of [`Self::view_proj`] (for pointer rays).
    pub clip_to_world: Mat4,
    /// Camera position in world coordinates.
    pub eye: Vec3,
}

impl CameraMatrices {
    /// Projects a world point to normalised viewport coordinates (0..1, y down);
    /// `None` behind the camera.
    #[must_use]
    pub fn project(&self, world: Vec3) -> Option<Vec2> {
        let clip = self.view_proj * world.extend(1.0);
        if clip.w <= 1e-4 {
            return None;
        }
        let ndc = clip.xy() / clip.w;
        Some(Vec2::new(0.5 + 0.5 * ndc.x, 0.5 - 0.5 * ndc.y))
    }

    /// The ray from the eye through normalised viewport coordinates `uv` (0..1, y down), as the
    /// inverse of [`Self::project`]: its origin and unit direction.
    #[must_use]
    pub fn ray(&self, uv: Vec2) -> (Vec3, Vec3) {
        let ndc = Vec2::new(2.0 * uv.x - 1.0, 1.0 - 2.0 * uv.y);
        let far = self.clip_to_world * ndc.extend(1.0).extend(1.0);
        let far = far.xyz() / far.w;
        (self.eye, (far - self.eye).normalize_or_zero())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn origin_projects_to_the_centre_and_up_is_up() {
        let m = OrbitCamera::default().matrices(4.0 / 3.0);
        let c = m.project(Vec3::ZERO).expect("in front");
        assert!((c - Vec2::splat(0.5)).length() < 1e-5);
        let up = m.project(Vec3::Z).expect("in front");
        assert!(up.y < 0.5, "world z points up on screen");
        assert!(m.project(m.eye * 2.0).is_none());
    }

    #[test]
    fn a_ray_passes_through_the_point_it_was_cast_at() {
        let m = OrbitCamera::default().matrices(16.0 / 9.0);
        for world in [
            Vec3::ZERO,
            Vec3::new(1.0, -0.5, 0.8),
            Vec3::new(-2.0, 1.0, -1.0),
        ] {
            let uv = m.project(world).expect("in front");
            let (origin, dir) = m.ray(uv);
            let to = world - origin;
            let off_ray = (to - dir * to.dot(dir)).length();
            assert!(off_ray < 1e-4, "{world}: {off_ray}");
        }
    }

    #[test]
    fn pitch_is_clamped_and_zoom_bounded() {
        let mut cam = OrbitCamera::default();
        cam.orbit(0.0, 1e6, 0.01);
        assert!((cam.pitch - PITCH_LIMIT).abs() < 1e-6);
        cam.zoom(1e9);
        assert!((cam.distance - DISTANCE_RANGE.0).abs() < 1e-6);
        cam.zoom(f32::NAN);
        assert!((cam.distance - DISTANCE_RANGE.0).abs() < 1e-6);
    }
}
