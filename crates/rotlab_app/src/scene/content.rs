//! What the scene shows, as triangle meshes and text labels, derived from a [`SceneDesc`]. Pure
//! CPU code: no egui, no wgpu. Every rotation comes from `rotlab_core`; this module only converts
//! its results to f32 and lays out shapes.
//!
//! Each mesh is built in its own frame and placed in the world by a rotation (see [`Part`]): the
//! body in body coordinates, each gimbal ring in its ring frame. Turning the body then changes
//! only those rotations and the small world-space overlays (the rotation axis and its arc, the
//! probe), so the heavy meshes are neither rebuilt nor uploaded again.

use std::sync::{Arc, OnceLock};

use glam::{Mat3, Vec3};
use rotlab_core::{Axis, DVec3, EulerConvention, GimbalRing, Rotation};

use super::SceneDesc;
use super::mesh::Mesh;
use super::obj::{self, Model, linear_from_srgb};

/// Background colour of the viewport, sRGB (dark neutral, good on a projector).
pub const BACKGROUND_SRGB: [f32; 3] = [0.106, 0.114, 0.129];

/// Colours of the three Euler angles (sRGB hex), see [`super::ANGLE_COLORS`].
pub const ANGLE_HEX: [u32; 3] = [0xe8_575a, 0x5c_b85c, 0x4a_90d9];
/// Colours of the x, y, z body axes (sRGB hex): red, green, blue.
const AXIS_HEX: [u32; 3] = [0xf0_4a4a, 0x4c_c44c, 0x4a_86f0];
/// Paler versions for the fixed world axes.
const WORLD_AXIS_HEX: [u32; 3] = [0xb0_7878, 0x78_a878, 0x78_94c0];
/// The rotation axis and its angle arc.
const ROTATION_AXIS_HEX: u32 = 0xf2_d16b;
/// The probe vector v and its image T(v).
const PROBE_HEX: u32 = 0x6f_d6e8;
const IMAGE_HEX: u32 = 0xff_9a3d;
/// The lost axis near gimbal lock.
const LOST_AXIS_HEX: u32 = 0xff_5fd2;

/// Length of the body axis arrows (x, y, z), reaching just past the aircraft.
const BODY_AXIS_LENGTH: [f64; 3] = [1.75, 1.55, 1.3];
/// Radius of the body axis arrows.
const BODY_AXIS_RADIUS: f32 = 0.032;
/// Length and radius of the world axis arrows (beyond the outer ring).
const WORLD_AXIS_LENGTH: f32 = 3.0;
const WORLD_AXIS_RADIUS: f32 = 0.016;
/// Half extent and spacing of the ground grid in the world x-y plane.
const GRID_HALF: f32 = 4.0;
const GRID_STEP: f32 = 0.5;
/// Gimbal ring radii, outer ring first, and their tube radius.
const RING_RADII: [f64; 3] = [2.4, 2.1, 1.8];
const RING_TUBE: f32 = 0.035;
/// Where along each ring (radians from its bead) its angle label goes.
const RING_LABEL_PARAMETER: f64 = 0.45;
/// Below this margin (radians, 10°) the rings that are about to coincide are highlighted.
pub const LOCK_WARNING_MARGIN: f64 = 10.0 * std::f64::consts::PI / 180.0;
/// Half length of the drawn rotation axis, and where along it the angle arc sits.
const ROTATION_AXIS_HALF: f64 = 2.75;
const ARC_HEIGHT: f64 = 2.05;
const ARC_RADIUS: f64 = 0.7;
/// Ghost opacity.
const GHOST_ALPHA: f32 = 0.22;

/// The render pass a [`Part`] is drawn in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pass {
    /// Opaque, depth-tested and depth-writing.
    Opaque,
    /// Translucent overlays (angle sectors), drawn after the opaque pass without writing depth.
    Translucent,
    /// The ghost of the unrotated body: drawn last, as one translucent layer.
    Ghost,
}

/// What a [`Part`] is, so that the next build can reuse its mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PartKind {
    /// The fixed world: ground grid and world axes (built once).
    World,
    /// The aircraft and its body axes, in body coordinates (built once).
    Body,
    /// The unrotated body's ghost (built once).
    Ghost,
    /// A gimbal ring in its ring frame: the mesh depends only on its style.
    Ring(RingStyle),
    /// World-space overlays that depend on the rotation itself (rebuilt with it).
    Overlay,
}

/// Everything a gimbal ring's mesh (in its own frame) depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RingStyle {
    /// Nesting position, outer ring first (gives the radius).
    pub position: usize,
    /// The spin axis, in the ring's own frame.
    pub axis: Axis,
    /// Linear RGBA (the angle's colour, brighter near lock).
    pub color: [f32; 4],
    /// Tube radius (thicker near lock).
    pub tube: f32,
}

/// One mesh in its own frame, and the rotation that places it in the world.
#[derive(Clone, Debug)]
pub struct Part {
    /// What it is.
    pub kind: PartKind,
    /// The pass it is drawn in.
    pub pass: Pass,
    /// The triangles, in the part's own frame; shared between builds while it does not change.
    pub mesh: Arc<Mesh>,
    /// World from the part's frame: a rotation (so it turns the normals too).
    pub world_from_local: Mat3,
}

/// The meshes of one frame, in drawing order within each pass.
#[derive(Clone, Debug, Default)]
pub struct SceneGeometry {
    /// The parts; empty meshes are left out.
    pub parts: Vec<Part>,
}

impl SceneGeometry {
    /// The parts drawn in `pass`.
    #[cfg(test)]
    pub fn in_pass(&self, pass: Pass) -> impl Iterator<Item = &Part> {
        self.parts.iter().filter(move |p| p.pass == pass)
    }

    /// The triangles of `pass` moved into world coordinates, as one mesh (the GPU applies each
    /// part's rotation itself).
    #[cfg(test)]
    #[must_use]
    pub fn world_mesh(&self, pass: Pass) -> Mesh {
        let mut out = Mesh::default();
        for part in self.in_pass(pass) {
            out.append_rotated(&part.mesh, part.world_from_local);
        }
        out
    }

    fn push(&mut self, kind: PartKind, pass: Pass, mesh: Arc<Mesh>, world_from_local: Mat3) {
        if !mesh.is_empty() {
            self.parts.push(Part {
                kind,
                pass,
                mesh,
                world_from_local,
            });
        }
    }
}

/// A text label at a world position.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Where the label's centre goes (world coordinates).
    pub world: Vec3,
    /// The text.
    pub text: String,
    /// sRGB colour `0xRRGGBB`.
    pub color: u32,
}

/// Linear RGBA from an sRGB hex colour and an alpha.
#[must_use]
pub fn rgba(hex: u32, alpha: f32) -> [f32; 4] {
    let [r, g, b] = srgb_from_hex(hex).map(linear_from_srgb);
    [r, g, b, alpha]
}

/// sRGB components (0..1) of a hex colour `0xRRGGBB`.
#[must_use]
pub fn srgb_from_hex(hex: u32) -> [f32; 3] {
    [(hex >> 16) & 0xff, (hex >> 8) & 0xff, hex & 0xff].map(|c| c as f32 / 255.0)
}

/// Mixes two linear colours: `t = 0` gives `a`.
fn mix(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
    std::array::from_fn(|i| a[i] + (b[i] - a[i]) * t)
}

fn f32v(v: DVec3) -> Vec3 {
    v.as_vec3()
}

/// The aircraft model, parsed once from `assets/aircraft.obj` (a box if that fails).
pub fn aircraft() -> &'static Model {
    static MODEL: OnceLock<Model> = OnceLock::new();
    MODEL.get_or_init(|| {
        obj::load_or_fallback("aircraft.obj", super::AIRCRAFT_OBJ, super::AIRCRAFT_MTL)
    })
}

/// Appends `model` (body coordinates) in its colours with `alpha`.
fn push_model(mesh: &mut Mesh, model: &Model, alpha: f32) {
    for t in &model.triangles {
        let [r, g, b] = t.color;
        mesh.triangle(t.corners.map(f32v), [r, g, b, alpha]);
    }
}

/// The rotation as the GPU applies it (f32).
fn mat3(rotation: &Rotation) -> Mat3 {
    rotation.to_matrix().as_mat3()
}

/// The mesh `build` makes, made once into `cell` and shared from then on.
fn built_once(cell: &'static OnceLock<Arc<Mesh>>, build: fn(&mut Mesh)) -> Arc<Mesh> {
    Arc::clone(cell.get_or_init(|| {
        let mut mesh = Mesh::default();
        build(&mut mesh);
        Arc::new(mesh)
    }))
}

/// The fixed world: ground grid and world axes.
fn world_mesh() -> Arc<Mesh> {
    static MESH: OnceLock<Arc<Mesh>> = OnceLock::new();
    built_once(&MESH, |mesh| {
        push_grid(mesh);
        for (axis, hex) in Axis::ALL.into_iter().zip(WORLD_AXIS_HEX) {
            let tip = WORLD_AXIS_LENGTH * f32v(axis.unit());
            mesh.arrow(Vec3::ZERO, tip, WORLD_AXIS_RADIUS, rgba(hex, 1.0));
        }
    })
}

/// The aircraft and its body axes, in body coordinates.
fn body_mesh() -> Arc<Mesh> {
    static MESH: OnceLock<Arc<Mesh>> = OnceLock::new();
    built_once(&MESH, |mesh| {
        push_model(mesh, aircraft(), 1.0);
        for ((axis, hex), length) in Axis::ALL.into_iter().zip(AXIS_HEX).zip(BODY_AXIS_LENGTH) {
            let tip = f32v(axis.unit() * length);
            mesh.arrow(Vec3::ZERO, tip, BODY_AXIS_RADIUS, rgba(hex, 1.0));
        }
    })
}

/// The translucent ghost of the aircraft.
fn ghost_mesh() -> Arc<Mesh> {
    static MESH: OnceLock<Arc<Mesh>> = OnceLock::new();
    built_once(&MESH, |mesh| push_model(mesh, aircraft(), GHOST_ALPHA))
}

fn push_grid(mesh: &mut Mesh) {
    let minor = rgba(0x30_353d, 1.0);
    let major = rgba(0x42_4953, 1.0);
    let n = (GRID_HALF / GRID_STEP).round() as i32;
    for i in -n..=n {
        let t = i as f32 * GRID_STEP;
        let (color, width) = if i % 2 == 0 {
            (major, 0.018)
        } else {
            (minor, 0.011)
        };
        mesh.flat_line(
            Vec3::new(t, -GRID_HALF, 0.0),
            Vec3::new(t, GRID_HALF, 0.0),
            width,
            Vec3::Z,
            color,
        );
        mesh.flat_line(
            Vec3::new(-GRID_HALF, t, 0.0),
            Vec3::new(GRID_HALF, t, 0.0),
            width,
            Vec3::Z,
            color,
        );
    }
}

/// The two unit axes spanning the plane perpendicular to `axis`, in cyclic order.
fn plane_of(axis: Axis) -> (DVec3, DVec3) {
    match axis {
        Axis::X => (DVec3::Y, DVec3::Z),
        Axis::Y => (DVec3::Z, DVec3::X),
        Axis::Z => (DVec3::X, DVec3::Y),
    }
}

/// The ring's spin axis in world coordinates. Turning about its own axis leaves it fixed, so it
/// is the ring frame applied to the axis (the same as the parent frame applied to it).
fn spin_axis_world(ring: &GimbalRing) -> DVec3 {
    ring.frame.apply(ring.axis.unit())
}

/// How close to gimbal lock: 0 at or beyond [`LOCK_WARNING_MARGIN`], 1 at lock.
#[must_use]
pub fn lock_closeness(margin: f64) -> f64 {
    if margin.is_finite() {
        (1.0 - margin / LOCK_WARNING_MARGIN).clamp(0.0, 1.0)
    } else {
        0.0
    }
}

/// The direction no ring can turn the body about at lock: perpendicular to the outer and the
/// middle spin axes (the middle axis is always perpendicular to the outer one). At lock the inner
/// spin axis is parallel to the outer one, so all three spin axes lie in the plane normal to it.
#[must_use]
pub fn lost_axis(chain: &[GimbalRing; 3]) -> DVec3 {
    spin_axis_world(&chain[0])
        .cross(spin_axis_world(&chain[1]))
        .normalize_or_zero()
}

/// Samples around a gimbal ring.
const RING_SAMPLES: usize = 120;

/// A ring's mesh in its own frame: a circle in the plane perpendicular to its spin axis, with a
/// bead marking the ring's own zero direction so that its turn is visible.
fn ring_mesh(style: &RingStyle) -> Mesh {
    let radius = RING_RADII[style.position];
    let (u, v) = plane_of(style.axis);
    let points: Vec<Vec3> = (0..RING_SAMPLES)
        .map(|i| {
            let t = i as f64 / RING_SAMPLES as f64 * std::f64::consts::TAU;
            f32v(radius * (t.cos() * u + t.sin() * v))
        })
        .collect();
    let mut mesh = Mesh::default();
    mesh.tube(&points, style.tube, style.color, true);
    mesh.sphere(f32v(radius * u), 2.6 * style.tube, style.color);
    mesh
}

/// Three nested rings, outer first, each placed by its ring frame (see [`ring_mesh`]); a ring
/// whose style is that of a ring in `previous` reuses its mesh. Near lock the outer and inner
/// rings (about to become coplanar) are highlighted, and the lost axis is drawn into `overlay`.
fn push_gimbal(
    geometry: &mut SceneGeometry,
    overlay: &mut Mesh,
    labels: &mut Vec<Label>,
    desc: &SceneDesc,
    previous: Option<&SceneGeometry>,
) {
    let chain = desc.convention.gimbal_chain(desc.euler_angles);
    let closeness = lock_closeness(desc.gimbal_margin) as f32;
    for (k, ring) in chain.iter().enumerate() {
        let radius = RING_RADII[k];
        let (u, v) = plane_of(ring.axis);
        let base = rgba(ANGLE_HEX[ring.angle_index], 1.0);
        let coinciding = k != 1;
        let (color, tube) = if coinciding && closeness > 0.0 {
            // Brighter and thicker, but still in the angle's own hue.
            (
                mix(base, [1.0; 4], 0.3 * closeness),
                RING_TUBE * (1.0 + 0.9 * closeness),
            )
        } else {
            (base, RING_TUBE)
        };
        let style = RingStyle {
            position: k,
            axis: ring.axis,
            color,
            tube,
        };
        let kind = PartKind::Ring(style);
        let mesh = previous
            .and_then(|g| g.parts.iter().find(|p| p.kind == kind))
            .map_or_else(|| Arc::new(ring_mesh(&style)), |p| Arc::clone(&p.mesh));
        geometry.push(kind, Pass::Opaque, mesh, mat3(&ring.frame));
        // The label sits a little along the ring from its bead, so that beads meeting at a lock
        // do not stack their labels.
        let (s, c) = RING_LABEL_PARAMETER.sin_cos();
        let label_at = ring.frame.apply((radius + 0.25) * (c * u + s * v));
        labels.push(Label {
            world: f32v(label_at),
            // With its value: a bare "γ" reads like "y" in egui's default font.
            text: format!(
                "{} = {:.0}°",
                EulerConvention::ANGLE_NAMES[ring.angle_index],
                desc.euler_angles[ring.angle_index].to_degrees()
            ),
            color: ANGLE_HEX[ring.angle_index],
        });
    }
    if closeness > 0.0 {
        let lost = lost_axis(&chain);
        if lost != DVec3::ZERO {
            push_dashed(
                overlay,
                -2.9 * lost,
                2.9 * lost,
                0.012 + 0.022 * closeness,
                rgba(LOST_AXIS_HEX, 1.0),
            );
            labels.push(Label {
                world: f32v(3.15 * lost),
                text: "lost axis".to_owned(),
                color: LOST_AXIS_HEX,
            });
        }
    }
}

/// A dashed tube from `a` to `b`.
fn push_dashed(mesh: &mut Mesh, a: DVec3, b: DVec3, radius: f32, color: [f32; 4]) {
    const DASHES: usize = 17;
    for i in (0..DASHES).step_by(2) {
        let t0 = i as f64 / DASHES as f64;
        let t1 = (i + 1) as f64 / DASHES as f64;
        mesh.tube(
            &[f32v(a.lerp(b, t0)), f32v(a.lerp(b, t1))],
            radius,
            color,
            false,
        );
    }
}

/// Points of the rotation about `axis` by `t·angle` applied to `p`, for t in 0..=1.
fn rotation_path(axis: DVec3, angle: f64, p: DVec3, samples: usize) -> Vec<DVec3> {
    (0..=samples)
        .filter_map(|i| {
            let t = i as f64 / samples as f64;
            Rotation::from_axis_angle(axis, t * angle)
                .ok()
                .map(|r| r.apply(p))
        })
        .collect()
}

/// Samples per radian for arcs, and the minimum.
#[expect(clippy::cast_sign_loss, reason = "the operand is non-negative")]
fn arc_samples(angle: f64) -> usize {
    ((angle.abs() * 24.0).ceil() as usize).max(4)
}

/// The rotation axis u through the origin and, around it, an arc of the rotation angle swept by a
/// body-fixed reference point (from where it starts, unrotated, to where the body takes it).
fn push_axis_angle(
    mesh: &mut Mesh,
    translucent: &mut Mesh,
    labels: &mut Vec<Label>,
    desc: &SceneDesc,
) {
    let (axis, angle) = desc.world_from_body.to_axis_angle();
    if angle < 1e-4 {
        return;
    }
    let color = rgba(ROTATION_AXIS_HEX, 1.0);
    let tip = ROTATION_AXIS_HALF * axis;
    mesh.arrow(f32v(-tip), f32v(tip), 0.02, color);
    labels.push(Label {
        world: f32v(tip * 1.08),
        text: "u".to_owned(),
        color: ROTATION_AXIS_HEX,
    });

    // Reference direction: body x made perpendicular to u (body y if x is along u).
    let reference = [DVec3::X, DVec3::Y]
        .into_iter()
        .map(|d| d - d.dot(axis) * axis)
        .find(|d| d.length() > 0.3)
        .unwrap_or(DVec3::Y)
        .normalize();
    let centre = ARC_HEIGHT * axis;
    let start = centre + ARC_RADIUS * reference;
    let path = rotation_path(axis, angle, start, arc_samples(angle));
    let points: Vec<Vec3> = path.iter().copied().map(f32v).collect();
    let (Some(&first), Some(&last)) = (points.first(), points.last()) else {
        return;
    };
    let c = f32v(centre);
    let head = 0.16_f32.min(0.45 * (ARC_RADIUS * angle) as f32);
    // End the tube where the arrow head begins, so the head points along the arc.
    let tangent = (last - points[points.len().saturating_sub(2)]).normalize_or_zero();
    let keep: Vec<Vec3> = points
        .iter()
        .copied()
        .filter(|p| p.distance(last) > head * 0.9)
        .collect();
    mesh.tube(&keep, 0.018, color, false);
    if let Some(&neck) = keep.last() {
        let dir = (last - neck).normalize_or(tangent);
        mesh.cone(neck, neck + dir * head, 0.05, color);
    }
    mesh.tube(&[c, first], 0.01, color, false);
    mesh.tube(&[c, last], 0.01, color, false);
    translucent.fan(c, &points, rgba(ROTATION_AXIS_HEX, 0.22));
    let middle = points[points.len() / 2];
    labels.push(Label {
        world: c + (middle - c) * 1.45,
        text: format!("θ = {:.0}°", angle.to_degrees()),
        color: ROTATION_AXIS_HEX,
    });
}

/// The probe v, its image T(v), and the path of v under the rotation (an arc about u).
fn push_probe(mesh: &mut Mesh, labels: &mut Vec<Label>, desc: &SceneDesc, v: DVec3) {
    if !v.is_finite() || v.length() < 1e-6 {
        return;
    }
    let image = desc.world_from_body.apply(v);
    let (vv, tv) = (f32v(v), f32v(image));
    mesh.arrow(Vec3::ZERO, vv, 0.026, rgba(PROBE_HEX, 1.0));
    mesh.arrow(Vec3::ZERO, tv, 0.026, rgba(IMAGE_HEX, 1.0));
    let (axis, angle) = desc.world_from_body.to_axis_angle();
    if angle > 1e-4 {
        let path: Vec<Vec3> = rotation_path(axis, angle, v, arc_samples(angle))
            .into_iter()
            .map(f32v)
            .collect();
        push_dotted(mesh, &path, 0.014, rgba(IMAGE_HEX, 1.0));
    }
    let offset = |p: Vec3| p * (1.0 + 0.25 / p.length().max(0.25));
    labels.push(Label {
        world: offset(vv),
        text: "v".to_owned(),
        color: PROBE_HEX,
    });
    labels.push(Label {
        world: offset(tv),
        text: "T(v)".to_owned(),
        color: IMAGE_HEX,
    });
}

/// Alternating pieces of a polyline, so the path reads as "travel", not as another vector.
#[expect(clippy::cast_sign_loss, reason = "lengths are non-negative")]
fn push_dotted(mesh: &mut Mesh, path: &[Vec3], radius: f32, color: [f32; 4]) {
    let total: f32 = path.windows(2).map(|w| w[0].distance(w[1])).sum();
    let pieces = ((total / 0.12).round() as usize).max(1) | 1;
    let piece = total / pieces as f32;
    let mut run: Vec<Vec3> = Vec::new();
    let mut travelled = 0.0;
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        let on = |d: f32| ((d / piece) as usize).is_multiple_of(2);
        if on(travelled) {
            if run.is_empty() {
                run.push(a);
            }
            run.push(b);
        } else if !run.is_empty() {
            mesh.tube(&run, radius, color, false);
            run.clear();
        }
        travelled += a.distance(b);
    }
    if run.len() > 1 {
        mesh.tube(&run, radius, color, false);
    }
}

/// Builds the meshes for `desc`, and the labels painted over them. Meshes that do not depend on
/// the rotation are built once; a gimbal ring reuses the mesh of a ring of the same style in
/// `previous` (the last build), so turning the body rebuilds only the world-space overlays.
#[must_use]
pub fn build(desc: &SceneDesc, previous: Option<&SceneGeometry>) -> (SceneGeometry, Vec<Label>) {
    let mut geometry = SceneGeometry::default();
    let mut labels = Vec::new();
    let mut overlay = Mesh::default();
    let mut translucent = Mesh::default();

    geometry.push(PartKind::World, Pass::Opaque, world_mesh(), Mat3::IDENTITY);
    for ((axis, hex), name) in Axis::ALL
        .into_iter()
        .zip(WORLD_AXIS_HEX)
        .zip(["x", "y", "z"])
    {
        labels.push(Label {
            world: WORLD_AXIS_LENGTH * f32v(axis.unit()) * 1.07,
            text: name.to_owned(),
            color: hex,
        });
    }

    geometry.push(
        PartKind::Body,
        Pass::Opaque,
        body_mesh(),
        mat3(&desc.world_from_body),
    );
    for ((axis, hex), (length, name)) in Axis::ALL
        .into_iter()
        .zip(AXIS_HEX)
        .zip(BODY_AXIS_LENGTH.into_iter().zip(["x'", "y'", "z'"]))
    {
        let tip = desc.world_from_body.apply(axis.unit() * length);
        labels.push(Label {
            world: f32v(tip * (1.0 + 0.2 / length)),
            text: name.to_owned(),
            color: hex,
        });
    }

    if desc.show_gimbal {
        push_gimbal(&mut geometry, &mut overlay, &mut labels, desc, previous);
    }
    if desc.show_axis_angle {
        push_axis_angle(&mut overlay, &mut translucent, &mut labels, desc);
    }
    if let Some(v) = desc.probe {
        push_probe(&mut overlay, &mut labels, desc, v);
    }
    geometry.push(
        PartKind::Overlay,
        Pass::Opaque,
        Arc::new(overlay),
        Mat3::IDENTITY,
    );
    geometry.push(
        PartKind::Overlay,
        Pass::Translucent,
        Arc::new(translucent),
        Mat3::IDENTITY,
    );
    if desc.show_ghost {
        geometry.push(PartKind::Ghost, Pass::Ghost, ghost_mesh(), Mat3::IDENTITY);
    }
    (geometry, labels)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn desc(angles_deg: [f64; 3]) -> SceneDesc {
        let angles = angles_deg.map(f64::to_radians);
        let r = Rotation::from_euler(EulerConvention::NOTES_XYZ, angles).expect("finite angles");
        let mut d = SceneDesc::new(r, EulerConvention::NOTES_XYZ);
        d.euler_angles = angles;
        d
    }

    #[test]
    fn angle_colours_agree() {
        for (hex, floats) in ANGLE_HEX.into_iter().zip(super::super::ANGLE_COLORS) {
            let expected = srgb_from_hex(hex);
            assert!(
                floats
                    .iter()
                    .zip(expected)
                    .all(|(a, b)| (a - b).abs() < 1e-6)
            );
        }
    }

    #[test]
    fn lost_axis_is_perpendicular_to_all_spin_axes_at_lock() {
        let d = desc([30.0, 90.0, 0.0]);
        let chain = d.convention.gimbal_chain(d.euler_angles);
        let lost = lost_axis(&chain);
        assert!((lost.length() - 1.0).abs() < 1e-12);
        for ring in &chain {
            assert!(lost.dot(spin_axis_world(ring)).abs() < 1e-12);
        }
        assert!(lock_closeness(d.gimbal_margin) > 0.999);
        assert!(lock_closeness(0.5).abs() < 1e-12);
    }

    #[test]
    fn at_lock_the_outer_and_inner_rings_are_coplanar_for_every_convention() {
        for convention in EulerConvention::ALL {
            // The middle angle at its lock: ±90° (Tait-Bryan) or 0 (proper Euler).
            let beta = if convention.is_proper() {
                0.0
            } else {
                std::f64::consts::FRAC_PI_2
            };
            let chain = convention.gimbal_chain([0.4, beta, -0.7]);
            let (outer, inner) = (spin_axis_world(&chain[0]), spin_axis_world(&chain[2]));
            assert!(
                outer.cross(inner).length() < 1e-12,
                "{convention}: rings not coplanar"
            );
            assert!(lost_axis(&chain).dot(outer).abs() < 1e-12);
            // Away from lock the inner spin axis is not parallel to the outer one.
            let chain = convention.gimbal_chain([0.4, beta + 0.5, -0.7]);
            assert!(
                spin_axis_world(&chain[0])
                    .cross(spin_axis_world(&chain[2]))
                    .length()
                    > 0.4
            );
        }
    }

    #[test]
    fn overlays_follow_the_flags() {
        let mut d = desc([20.0, 30.0, 40.0]);
        let all = build(&d, None).0;
        d.show_gimbal = false;
        d.show_axis_angle = false;
        d.show_ghost = false;
        let bare = build(&d, None).0;
        let count = |g: &SceneGeometry, pass| g.world_mesh(pass).indices.len();
        assert!(count(&bare, Pass::Opaque) < count(&all, Pass::Opaque));
        assert!(count(&bare, Pass::Translucent) == 0 && count(&bare, Pass::Ghost) == 0);
        assert!(count(&all, Pass::Translucent) > 0 && count(&all, Pass::Ghost) > 0);
        d.probe = Some(DVec3::new(1.0, 1.0, 0.5));
        let labels = build(&d, None).1;
        assert!(labels.iter().any(|l| l.text == "T(v)"));
        let tv = labels
            .iter()
            .find(|l| l.text == "T(v)")
            .map(|l| l.world.normalize());
        let expected = f32v(
            d.world_from_body
                .apply(DVec3::new(1.0, 1.0, 0.5))
                .normalize(),
        );
        assert!(tv.is_some_and(|t| t.distance(expected) < 1e-5));
    }

    /// The mesh of the first part of `kind`.
    fn mesh_of(g: &SceneGeometry, kind: PartKind) -> Option<&Arc<Mesh>> {
        g.parts.iter().find(|p| p.kind == kind).map(|p| &p.mesh)
    }

    fn ring_meshes(g: &SceneGeometry) -> Vec<&Arc<Mesh>> {
        g.parts
            .iter()
            .filter(|p| matches!(p.kind, PartKind::Ring(_)))
            .map(|p| &p.mesh)
            .collect()
    }

    #[test]
    fn turning_the_body_moves_its_meshes_and_rebuilds_only_the_overlays() {
        let first_desc = desc([20.0, 30.0, 40.0]);
        let first = build(&first_desc, None).0;
        let turned = build(&desc([65.0, -20.0, 170.0]), Some(&first)).0;
        for kind in [PartKind::World, PartKind::Body, PartKind::Ghost] {
            let (a, b) = (mesh_of(&first, kind), mesh_of(&turned, kind));
            assert!(a.zip(b).is_some_and(|(a, b)| Arc::ptr_eq(a, b)), "{kind:?}");
        }
        let (rings, turned_rings) = (ring_meshes(&first), ring_meshes(&turned));
        assert_eq!(turned_rings.len(), 3);
        assert!(
            rings
                .iter()
                .zip(&turned_rings)
                .all(|(a, b)| Arc::ptr_eq(a, b))
        );
        let overlay = |g: &SceneGeometry| mesh_of(g, PartKind::Overlay).cloned();
        assert!(
            overlay(&first)
                .zip(overlay(&turned))
                .is_some_and(|(a, b)| !Arc::ptr_eq(&a, &b))
        );
        assert!(
            !mat3(&first_desc.world_from_body).abs_diff_eq(
                turned
                    .parts
                    .iter()
                    .find(|p| p.kind == PartKind::Body)
                    .map_or(Mat3::ZERO, |p| p.world_from_local),
                1e-3
            )
        );

        // Near lock the outer and inner rings change style (brighter, thicker): those two are
        // rebuilt, the middle one is still reused.
        let near_lock = build(&desc([65.0, 87.0, 170.0]), Some(&turned)).0;
        let near_rings = ring_meshes(&near_lock);
        let reused: Vec<bool> = turned_rings
            .iter()
            .zip(&near_rings)
            .map(|(a, b)| Arc::ptr_eq(a, b))
            .collect();
        assert_eq!(reused, [false, true, false]);
    }

    #[test]
    fn placed_parts_are_where_the_core_puts_the_body_and_the_rings() {
        for convention in EulerConvention::ALL {
            let angles = [0.5, -0.9, 2.2];
            let r = Rotation::from_euler(convention, angles).expect("finite angles");
            let mut d = SceneDesc::new(r, convention);
            d.euler_angles = angles;
            let (geometry, _) = build(&d, None);

            // The body's x' arrow tip is the farthest body vertex along the rotated x axis.
            let body = geometry
                .parts
                .iter()
                .find(|p| p.kind == PartKind::Body)
                .expect("a body part");
            let x_world = f32v(r.apply(DVec3::X));
            let reach = body
                .mesh
                .vertices
                .iter()
                .map(|v| (body.world_from_local * Vec3::from(v.position)).dot(x_world))
                .fold(f32::MIN, f32::max);
            assert!(
                (reach - BODY_AXIS_LENGTH[0] as f32).abs() < 1e-4,
                "{convention}: {reach}"
            );

            // Every ring vertex lies on its ring: in the plane normal to the core's spin axis, at
            // the ring's radius (within the tube, or the bead).
            let chain = convention.gimbal_chain(angles);
            let rings: Vec<&Part> = geometry
                .parts
                .iter()
                .filter(|p| matches!(p.kind, PartKind::Ring(_)))
                .collect();
            assert_eq!(rings.len(), 3);
            for (k, (part, ring)) in rings.iter().zip(&chain).enumerate() {
                let axis = f32v(spin_axis_world(ring));
                let slack = 2.6 * RING_TUBE + 1e-4;
                for v in &part.mesh.vertices {
                    let p = part.world_from_local * Vec3::from(v.position);
                    let height = p.dot(axis);
                    let radial = (p - height * axis).length();
                    assert!(
                        height.abs() <= slack,
                        "{convention} ring {k}: off its plane"
                    );
                    assert!(
                        (radial - RING_RADII[k] as f32).abs() <= slack,
                        "{convention} ring {k}: off its radius"
                    );
                }
            }
        }
    }

    #[test]
    fn identity_draws_no_axis_and_no_lost_axis() {
        let d = desc([0.0, 0.0, 0.0]);
        let labels = build(&d, None).1;
        assert!(
            !labels
                .iter()
                .any(|l| l.text == "u" || l.text == "lost axis")
        );
        assert!(labels.iter().any(|l| l.text == "x'"));
    }
}
