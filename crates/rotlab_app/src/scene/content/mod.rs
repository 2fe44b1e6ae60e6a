//! What the scene shows, as triangle meshes and text labels, derived from a [`SceneDesc`]. Pure
//! CPU code: no egui, no wgpu. Every rotation comes from `rotlab_core`; this module only converts
//! its results to f32 and lays out shapes.
//!
//! Each mesh is built in its own frame and placed in the world by a rotation (see [`Part`]): the
//! body in body coordinates, each gimbal ring in its ring frame. Turning the body then changes
//! only those rotations and the small world-space overlays (the rotation axis and its arc, the
//! probe), so the heavy meshes are neither rebuilt nor uploaded again.
//!
//! Layout: this file is [`build`] and the meshes built once (world, body, ghost); `gimbal` (the
//! rings and the lost axis) and `overlays` (the rotation axis and its arc, the probe) sit below
//! it, and `parts` (the types and f32 helpers all of them use) below those.

mod gimbal;
mod overlays;
mod parts;

use std::sync::{Arc, OnceLock};

use glam::{Mat3, Vec3};
use rotlab_core::conventions::Reading;
use rotlab_core::{Axis, Frame};

use super::SceneDesc;
use super::mesh::Mesh;
use super::obj::{self, Model};
use crate::palette::{SceneTheme, rgba};
use crate::scene::Look;
use gimbal::push_gimbal;
pub(super) use gimbal::{RING_RADII, plane_of, spin_axis_world};
pub(super) use overlays::{AxisArc, axis_arc};
use overlays::{push_axis_angle, push_probe};
pub use parts::{Label, Pass, SceneGeometry};
use parts::{PartKind, f32v, mat3};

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
/// Ghost opacity.
const GHOST_ALPHA: f32 = 0.22;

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

/// The mesh `build` makes, made once into `cell` and shared from then on.
fn built_once(cell: &'static OnceLock<Arc<Mesh>>, build: fn(&mut Mesh)) -> Arc<Mesh> {
    Arc::clone(cell.get_or_init(|| {
        let mut mesh = Mesh::default();
        build(&mut mesh);
        Arc::new(mesh)
    }))
}

/// The ground grid alone, in the look's theme (another frame preset's world axes are drawn as
/// overlays).
fn grid_mesh(light: bool) -> Arc<Mesh> {
    static DARK: OnceLock<Arc<Mesh>> = OnceLock::new();
    static LIGHT: OnceLock<Arc<Mesh>> = OnceLock::new();
    if light {
        built_once(&LIGHT, |mesh| push_grid(mesh, &SceneTheme::LIGHT))
    } else {
        built_once(&DARK, |mesh| push_grid(mesh, &SceneTheme::DARK))
    }
}

/// The aircraft alone, opaque (the passive reading draws the frame axes apart from it).
fn aircraft_mesh() -> Arc<Mesh> {
    static MESH: OnceLock<Arc<Mesh>> = OnceLock::new();
    built_once(&MESH, |mesh| push_model(mesh, aircraft(), 1.0))
}

/// The fixed world: ground grid and world axes, in the look's theme and colours (one mesh per
/// look, built once).
fn world_mesh(look: Look) -> Arc<Mesh> {
    static MESHES: [OnceLock<Arc<Mesh>>; 4] = [const { OnceLock::new() }; 4];
    let cell = &MESHES[usize::from(look.light) * 2 + usize::from(look.safe)];
    Arc::clone(cell.get_or_init(|| {
        let theme = SceneTheme::of(look.light);
        let mut mesh = Mesh::default();
        push_grid(&mut mesh, theme);
        for (axis, hex) in Axis::ALL.into_iter().zip(theme.world_axis_hex(look.safe)) {
            let tip = WORLD_AXIS_LENGTH * f32v(axis.unit());
            mesh.arrow(Vec3::ZERO, tip, WORLD_AXIS_RADIUS, rgba(hex, 1.0));
        }
        Arc::new(mesh)
    }))
}

/// The aircraft and its body axes (in the usual or the colour-blind-safe colours), in body
/// coordinates.
fn body_mesh(safe: bool) -> Arc<Mesh> {
    fn push_body(mesh: &mut Mesh, safe: bool) {
        push_model(mesh, aircraft(), 1.0);
        let colours = crate::palette::axis_hex(safe);
        for ((axis, hex), length) in Axis::ALL.into_iter().zip(colours).zip(BODY_AXIS_LENGTH) {
            let tip = f32v(axis.unit() * length);
            mesh.arrow(Vec3::ZERO, tip, BODY_AXIS_RADIUS, rgba(hex, 1.0));
        }
    }
    static USUAL: OnceLock<Arc<Mesh>> = OnceLock::new();
    static SAFE: OnceLock<Arc<Mesh>> = OnceLock::new();
    if safe {
        built_once(&SAFE, |mesh| push_body(mesh, true))
    } else {
        built_once(&USUAL, |mesh| push_body(mesh, false))
    }
}

/// The translucent ghost of the aircraft.
fn ghost_mesh() -> Arc<Mesh> {
    static MESH: OnceLock<Arc<Mesh>> = OnceLock::new();
    built_once(&MESH, |mesh| push_model(mesh, aircraft(), GHOST_ALPHA))
}

fn push_grid(mesh: &mut Mesh, theme: &SceneTheme) {
    let minor = rgba(theme.grid_minor_hex, 1.0);
    let major = rgba(theme.grid_major_hex, 1.0);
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

/// Builds the meshes for `desc` in `look` (the page's theme and colours), and the labels painted
/// over them.
/// Meshes that do not depend on the rotation are built once; a gimbal ring reuses the mesh of a
/// ring of the same style in `previous` (the last build), so turning the body rebuilds only the
/// world-space overlays.
#[must_use]
pub fn build(
    desc: &SceneDesc,
    previous: Option<&SceneGeometry>,
    look: Look,
) -> (SceneGeometry, Vec<Label>) {
    let theme = SceneTheme::of(look.light);
    let mut geometry = SceneGeometry {
        background_srgb: theme.background_srgb,
        ..SceneGeometry::default()
    };
    let mut labels = Vec::new();
    let mut overlay = Mesh::default();
    let mut translucent = Mesh::default();

    push_world_axes(&mut geometry, &mut overlay, &mut labels, desc.frame, look);

    // Active: the body turns with its axes. Passive: the body (the vector) stays, and only the
    // frame axes x′ y′ z′ turn: the same numbers read as a change of coordinates.
    let passive = desc.reading == Reading::Passive;
    if passive {
        geometry.push(
            PartKind::Body,
            Pass::Opaque,
            aircraft_mesh(),
            Mat3::IDENTITY,
        );
        let colours = crate::palette::axis_hex(look.safe);
        for ((axis, hex), length) in Axis::ALL.into_iter().zip(colours).zip(BODY_AXIS_LENGTH) {
            let tip = f32v(desc.world_from_body.apply(axis.unit() * length));
            overlay.arrow(Vec3::ZERO, tip, BODY_AXIS_RADIUS, rgba(hex, 1.0));
        }
    } else {
        geometry.push(
            PartKind::Body,
            Pass::Opaque,
            body_mesh(look.safe),
            mat3(&desc.world_from_body),
        );
    }
    for ((axis, hex), (length, name)) in Axis::ALL
        .into_iter()
        .zip(crate::palette::axis_hex(look.safe))
        .zip(BODY_AXIS_LENGTH.into_iter().zip(["x'", "y'", "z'"]))
    {
        let tip = desc.world_from_body.apply(axis.unit() * length);
        labels.push(Label {
            world: f32v(tip * (1.0 + 0.2 / length)),
            text: if passive {
                format!("{name} frame")
            } else {
                name.to_owned()
            },
            color: hex,
        });
    }

    if desc.show_gimbal {
        push_gimbal(
            &mut geometry,
            &mut overlay,
            &mut labels,
            desc,
            previous,
            look.safe,
        );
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
    if desc.show_ghost && !passive {
        geometry.push(PartKind::Ghost, Pass::Ghost, ghost_mesh(), Mat3::IDENTITY);
    }
    (geometry, labels)
}

/// The world axes of `frame`, along that system's x, y and z (drawn where they point in the one
/// physical world, so Unity's y is up and its z forward), labelled with the system's letters, in
/// the look's theme and colours.
fn push_world_axes(
    geometry: &mut SceneGeometry,
    overlay: &mut Mesh,
    labels: &mut Vec<Label>,
    frame: Frame,
    look: Look,
) {
    let mesh = if frame == Frame::Ros {
        world_mesh(look)
    } else {
        grid_mesh(look.light)
    };
    geometry.push(PartKind::World, Pass::Opaque, mesh, Mat3::IDENTITY);
    let theme = SceneTheme::of(look.light);
    for ((axis, hex), name) in Axis::ALL
        .into_iter()
        .zip(theme.world_axis_hex(look.safe))
        .zip(["x", "y", "z"])
    {
        let direction = frame.vector_from(axis.unit());
        if frame != Frame::Ros {
            let tip = WORLD_AXIS_LENGTH * f32v(direction);
            overlay.arrow(Vec3::ZERO, tip, WORLD_AXIS_RADIUS, rgba(hex, 1.0));
        }
        labels.push(Label {
            world: WORLD_AXIS_LENGTH * f32v(direction) * 1.07,
            text: if frame == Frame::Ros {
                name.to_owned()
            } else {
                format!("{name} {}", frame.name())
            },
            color: hex,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::gimbal::{RING_RADII, RING_TUBE, spin_axis_world};
    use super::parts::Part;
    use super::*;
    use rotlab_core::{DVec3, EulerConvention, Rotation};

    /// The scene of the Euler angles `angles_deg` (degrees) in the notes' xyz convention.
    pub(super) fn desc(angles_deg: [f64; 3]) -> SceneDesc {
        let angles = angles_deg.map(f64::to_radians);
        let r = Rotation::from_euler(EulerConvention::NOTES_XYZ, angles).expect("finite angles");
        let mut d = SceneDesc::new(r, EulerConvention::NOTES_XYZ);
        d.euler_angles = angles;
        d
    }

    #[test]
    fn world_axes_follow_the_frame_and_the_body_stays() {
        let mut d = desc([20.0, 30.0, 40.0]);
        let ros = build(&d, None, Look::default());
        d.frame = Frame::Unity;
        let unity = build(&d, None, Look::default());
        let label = |labels: &[Label], text: &str| {
            labels
                .iter()
                .find(|l| l.text == text)
                .map(|l| l.world.normalize())
        };
        // Unity's y is drawn up and its z forward (rotlab's z and x).
        assert!(label(&unity.1, "y Unity").is_some_and(|y| y.distance(Vec3::Z) < 1e-6));
        assert!(label(&unity.1, "z Unity").is_some_and(|z| z.distance(Vec3::X) < 1e-6));
        assert!(label(&ros.1, "x").is_some_and(|x| x.distance(Vec3::X) < 1e-6));
        // The body does not move: its part's transform is the same in both worlds.
        let body = |g: &SceneGeometry| {
            g.parts
                .iter()
                .find(|p| p.kind == PartKind::Body)
                .map(|p| p.world_from_local)
        };
        assert_eq!(body(&ros.0), body(&unity.0));
        // Passive: the body stays at the identity, the frame axes turn with the rotation.
        d.reading = Reading::Passive;
        let passive = build(&d, None, Look::default());
        assert_eq!(body(&passive.0), Some(Mat3::IDENTITY));
        let turned = f32v(d.world_from_body.apply(DVec3::X)).normalize();
        assert!(label(&passive.1, "x' frame").is_some_and(|x| x.distance(turned) < 1e-5));
        // The angle's label says that it is the frame that turns by θ.
        let theta = d.world_from_body.to_axis_angle().1;
        let frame_label = format!("θ = {:.0}° (frame)", theta.to_degrees());
        assert!(label(&passive.1, &frame_label).is_some());
    }

    #[test]
    fn the_angle_label_follows_the_notation() {
        let mut d = desc([20.0, 30.0, 40.0]);
        let theta = d.world_from_body.to_axis_angle().1;
        let has = |labels: &[Label], text: &str| labels.iter().any(|l| l.text == text);
        let rotlab = build(&d, None, Look::default()).1;
        assert!(has(&rotlab, &format!("θ = {:.0}°", theta.to_degrees())));
        // The notes' notation (notes §quaternions: q = cos α + u sin α turns by 2α), in radians.
        d.notes_notation = true;
        let notes = build(&d, None, Look::default()).1;
        assert!(has(&notes, &format!("2α = {theta:.3}")));
        assert!(!notes.iter().any(|l| l.text.starts_with('θ')));
    }

    #[test]
    fn overlays_follow_the_flags() {
        let mut d = desc([20.0, 30.0, 40.0]);
        let all = build(&d, None, Look::default()).0;
        d.show_gimbal = false;
        d.show_axis_angle = false;
        d.show_ghost = false;
        let bare = build(&d, None, Look::default()).0;
        let count = |g: &SceneGeometry, pass| g.world_mesh(pass).indices.len();
        assert!(count(&bare, Pass::Opaque) < count(&all, Pass::Opaque));
        assert!(count(&bare, Pass::Translucent) == 0 && count(&bare, Pass::Ghost) == 0);
        assert!(count(&all, Pass::Translucent) > 0 && count(&all, Pass::Ghost) > 0);
        d.probe = Some(DVec3::new(1.0, 1.0, 0.5));
        let labels = build(&d, None, Look::default()).1;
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
        let first = build(&first_desc, None, Look::default()).0;
        let turned = build(&desc([65.0, -20.0, 170.0]), Some(&first), Look::default()).0;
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
        let near_lock = build(&desc([65.0, 87.0, 170.0]), Some(&turned), Look::default()).0;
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
            let (geometry, _) = build(&d, None, Look::default());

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
        let labels = build(&d, None, Look::default()).1;
        assert!(
            !labels
                .iter()
                .any(|l| l.text == "u" || l.text == "lost axis")
        );
        assert!(labels.iter().any(|l| l.text == "x'"));
    }
}
