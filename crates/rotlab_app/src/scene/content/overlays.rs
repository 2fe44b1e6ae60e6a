//! The overlays that follow the rotation itself, in world space: the rotation axis u with the arc
//! of its angle, and the probe v with its image T(v).

use glam::Vec3;
use rotlab_core::conventions::Reading;
use rotlab_core::{DVec3, Rotation};

use super::parts::{Label, f32v};
use crate::palette::{IMAGE_HEX, PROBE_HEX, ROTATION_AXIS_HEX, rgba};
use crate::scene::SceneDesc;
use crate::scene::mesh::Mesh;

/// Half length of the drawn rotation axis, and where along it the angle arc sits.
const ROTATION_AXIS_HALF: f64 = 2.75;
const ARC_HEIGHT: f64 = 2.05;
const ARC_RADIUS: f64 = 0.7;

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

/// Where the axis-and-angle overlay of a rotation is (world coordinates): the tip of u, the arc's
/// centre on u, and its start (unrotated) and end (where the body takes it).
#[derive(Clone, Copy, Debug)]
pub(in crate::scene) struct AxisArc {
    pub(in crate::scene) axis: DVec3,
    pub(in crate::scene) angle: f64,
    pub(in crate::scene) tip: DVec3,
    pub(in crate::scene) centre: DVec3,
    pub(in crate::scene) start: DVec3,
    pub(in crate::scene) end: DVec3,
}

/// The overlay's geometry for `r`, `None` for (nearly) the identity, where there is no axis.
pub(in crate::scene) fn axis_arc(r: &Rotation) -> Option<AxisArc> {
    let (axis, angle) = r.to_axis_angle();
    if angle < 1e-4 {
        return None;
    }
    // Reference direction: body x made perpendicular to u (body y if x is along u).
    let reference = [DVec3::X, DVec3::Y]
        .into_iter()
        .map(|d| d - d.dot(axis) * axis)
        .find(|d| d.length() > 0.3)
        .unwrap_or(DVec3::Y)
        .normalize();
    let centre = ARC_HEIGHT * axis;
    let start = centre + ARC_RADIUS * reference;
    let end = Rotation::from_axis_angle(axis, angle).map_or(start, |q| q.apply(start));
    Some(AxisArc {
        axis,
        angle,
        tip: ROTATION_AXIS_HALF * axis,
        centre,
        start,
        end,
    })
}

/// The rotation axis u through the origin and, around it, an arc of the rotation angle swept by a
/// body-fixed reference point (from where it starts, unrotated, to where the body takes it).
pub(super) fn push_axis_angle(
    mesh: &mut Mesh,
    translucent: &mut Mesh,
    labels: &mut Vec<Label>,
    desc: &SceneDesc,
) {
    let Some(AxisArc {
        axis,
        angle,
        tip,
        centre,
        start,
        ..
    }) = axis_arc(&desc.world_from_body)
    else {
        return;
    };
    let color = rgba(ROTATION_AXIS_HEX, 1.0);
    mesh.arrow(f32v(-tip), f32v(tip), 0.02, color);
    labels.push(Label {
        world: f32v(tip * 1.08),
        text: "u".to_owned(),
        color: ROTATION_AXIS_HEX,
    });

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
        text: angle_label(angle, desc.notes_notation, desc.reading == Reading::Passive),
        color: ROTATION_AXIS_HEX,
    });
}

/// The probe v, its image T(v), and the path of v under the rotation (an arc about u).
pub(super) fn push_probe(mesh: &mut Mesh, labels: &mut Vec<Label>, desc: &SceneDesc, v: DVec3) {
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

/// The label of the rotation angle's arc: rotlab's θ in degrees, or the notes' 2α in radians;
/// in the passive reading it is the frame that turns by it.
fn angle_label(angle: f64, notes: bool, passive: bool) -> String {
    let value = if notes {
        format!("2α = {angle:.3}")
    } else {
        format!("θ = {:.0}°", angle.to_degrees())
    };
    if passive {
        format!("{value} (frame)")
    } else {
        value
    }
}
