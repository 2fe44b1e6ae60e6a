//! The scene's handles: the gimbal rings a pointer can grab, where they are on screen, and how far
//! a drag turns the grabbed ring.
//!
//! Screen geometry only: which ring is under the pointer, and the angle the pointer swept about
//! the ring's spin axis. The rotation itself is made by the core from the Euler angles the app
//! sends (the ring's angle plus the swept angle, the other two kept).

use glam::{Vec2, Vec3};
use rotlab_core::DVec3;

use super::OrbitCamera;
use super::SceneDesc;
use super::camera::CameraMatrices;
use super::content::{RING_RADII, plane_of, spin_axis_world};

/// Points along a ring used to find it under the pointer.
const SAMPLES: usize = 96;
/// How far (points) from a ring a mouse press still grabs it.
pub const PICK_MOUSE: f32 = 9.0;
/// The same for a touch, whose point is a fingertip wide.
pub const PICK_TOUCH: f32 = 22.0;
/// Below this |cos| between the ring's spin axis and the view ray the ring is seen nearly edge-on:
/// the pointer's intersection with its plane jumps, so the drag along the ring's screen tangent
/// is used instead.
const EDGE_ON: f32 = 0.2;

/// One gimbal ring as seen now: which angle it turns, its spin axis, and its outline on screen.
#[derive(Clone, Debug)]
pub struct RingOnScreen {
    /// Which Euler angle (0, 1, 2: the convention's first, second, third) the ring turns.
    pub angle_index: usize,
    /// The spin axis in world coordinates (unit).
    pub axis: Vec3,
    /// Points of the ring in world coordinates.
    pub world: Vec<Vec3>,
    /// The same points on screen (points), `None` where behind the camera.
    pub screen: Vec<Option<egui::Pos2>>,
}

/// The three rings of `desc` as seen by `camera` in `rect`.
#[must_use]
pub fn rings(desc: &SceneDesc, camera: &OrbitCamera, rect: egui::Rect) -> Vec<RingOnScreen> {
    let matrices = camera.matrices(rect.aspect_ratio());
    let chain = desc.convention.gimbal_chain(desc.euler_angles);
    chain
        .iter()
        .enumerate()
        .map(|(position, ring)| {
            // Outer ring first, as the gimbal draws them.
            let radius = RING_RADII[position];
            let (u, v) = plane_of(ring.axis);
            let world: Vec<Vec3> = (0..SAMPLES)
                .map(|j| {
                    let t = j as f64 / SAMPLES as f64 * std::f64::consts::TAU;
                    f32v(ring.frame.apply(radius * (t.cos() * u + t.sin() * v)))
                })
                .collect();
            let screen = world
                .iter()
                .map(|&p| to_screen(&matrices, rect, p))
                .collect();
            RingOnScreen {
                angle_index: ring.angle_index,
                axis: f32v(spin_axis_world(ring)),
                world,
                screen,
            }
        })
        .collect()
}

fn f32v(v: DVec3) -> Vec3 {
    v.as_vec3()
}

fn to_screen(m: &CameraMatrices, rect: egui::Rect, world: Vec3) -> Option<egui::Pos2> {
    m.project(world)
        .map(|uv| rect.min + egui::vec2(uv.x * rect.width(), uv.y * rect.height()))
}

fn to_uv(rect: egui::Rect, p: egui::Pos2) -> Vec2 {
    Vec2::new(
        (p.x - rect.min.x) / rect.width(),
        (p.y - rect.min.y) / rect.height(),
    )
}

/// The distance (points) from `p` to the ring's outline, and the nearest point of the ring in
/// world coordinates.
fn distance(ring: &RingOnScreen, p: egui::Pos2) -> Option<(f32, Vec3)> {
    let n = ring.screen.len();
    let mut best: Option<(f32, Vec3)> = None;
    for j in 0..n {
        let (Some(a), Some(b)) = (ring.screen[j], ring.screen[(j + 1) % n]) else {
            continue;
        };
        let ab = b - a;
        let t = if ab.length_sq() > 0.0 {
            ((p - a).dot(ab) / ab.length_sq()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let d = (a + t * ab).distance(p);
        if best.is_none_or(|(bd, _)| d < bd) {
            let world = ring.world[j].lerp(ring.world[(j + 1) % n], t);
            best = Some((d, world));
        }
    }
    best
}

/// The ring under `p` within `tolerance` points: the nearest outline; of two about as near
/// (2 points), the one nearer the camera. Its position in `rings`, and the grabbed world point.
#[must_use]
pub fn pick(
    rings: &[RingOnScreen],
    camera: &OrbitCamera,
    p: egui::Pos2,
    tolerance: f32,
) -> Option<(usize, Vec3)> {
    let eye = camera.eye();
    let mut hits: Vec<(usize, f32, Vec3)> = rings
        .iter()
        .enumerate()
        .filter_map(|(k, ring)| distance(ring, p).map(|(d, w)| (k, d, w)))
        .filter(|&(_, d, _)| d <= tolerance)
        .collect();
    let nearest = hits.iter().map(|h| h.1).fold(f32::INFINITY, f32::min);
    hits.retain(|h| h.1 <= nearest + 2.0);
    hits.into_iter()
        .min_by(|a, b| a.2.distance(eye).total_cmp(&b.2.distance(eye)))
        .map(|(k, _, w)| (k, w))
}

/// The angle (radians) of a world point of the ring about its spin axis, from a reference
/// direction fixed in the world (the same for every frame of a drag).
#[must_use]
pub fn angle_of(ring: &RingOnScreen, world: Vec3) -> f32 {
    let (r0, r1) = ring.axis.any_orthonormal_pair();
    world.dot(r1).atan2(world.dot(r0))
}

/// The angle of the ring's outline point nearest `p` on screen; where the outline passes `p`
/// twice about as near (3 points: a ring seen edge-on), the pass nearest `prefer`.
fn outline_angle(ring: &RingOnScreen, p: egui::Pos2, prefer: f32) -> Option<f32> {
    let n = ring.screen.len();
    let candidates: Vec<(f32, f32)> = (0..n)
        .filter_map(|j| {
            let (a, b) = (ring.screen[j]?, ring.screen[(j + 1) % n]?);
            let ab = b - a;
            let t = if ab.length_sq() > 0.0 {
                ((p - a).dot(ab) / ab.length_sq()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let world = ring.world[j].lerp(ring.world[(j + 1) % n], t);
            Some(((a + t * ab).distance(p), angle_of(ring, world)))
        })
        .collect();
    let nearest = candidates.iter().map(|c| c.0).fold(f32::INFINITY, f32::min);
    // Each pass of the outline near `p` is one local minimum of the distance; of those, the
    // one on the side held (a wider band would lag behind where the outline is foreshortened).
    let m = candidates.len();
    (0..m)
        .filter(|&j| {
            let d = candidates[j].0;
            d <= candidates[(j + m - 1) % m].0 && d <= candidates[(j + 1) % m].0
        })
        .map(|j| candidates[j])
        .filter(|c| c.0 <= nearest + 3.0)
        .min_by(|a, b| {
            wrap(a.1 - prefer)
                .abs()
                .total_cmp(&wrap(b.1 - prefer).abs())
        })
        .map(|c| c.1)
}

/// An angle difference wrapped into (−π, π].
fn wrap(a: f32) -> f32 {
    let w = (a + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI;
    if w <= -std::f32::consts::PI {
        w + std::f32::consts::TAU
    } else {
        w
    }
}

/// The angle (radians) a pointer move from `from` to `to` turns `ring` about its spin axis,
/// right-handed: a move counter-clockwise as seen from the tip of the axis is positive. `grabbed`
/// is the angle ([`angle_of`]) of the ring's point held by the pointer.
///
/// The pointer ray is intersected with the ring's plane. Where the ring is seen nearly edge-on,
/// that intersection jumps about, so the angle of the outline point nearest the pointer is used
/// instead (of the two a thin ellipse offers, the one on the side being held).
#[must_use]
pub fn turn(
    camera: &OrbitCamera,
    rect: egui::Rect,
    ring: &RingOnScreen,
    grabbed: f32,
    from: egui::Pos2,
    to: egui::Pos2,
) -> f32 {
    let m = camera.matrices(rect.aspect_ratio());
    let axis = ring.axis;
    let on_plane = |p: egui::Pos2| {
        let (origin, dir) = m.ray(to_uv(rect, p));
        let facing = axis.dot(dir);
        if facing.abs() < EDGE_ON {
            return None;
        }
        let t = -axis.dot(origin) / facing;
        (t > 0.0).then(|| origin + t * dir)
    };
    if let (Some(a), Some(b)) = (on_plane(from), on_plane(to))
        && a.length() > 1e-3
        && b.length() > 1e-3
    {
        return axis.dot(a.cross(b)).atan2(a.dot(b));
    }
    let Some(a) = outline_angle(ring, from, grabbed) else {
        return 0.0;
    };
    outline_angle(ring, to, a).map_or(0.0, |b| wrap(b - a))
}

/// How far (points) `p` is from the nearest ring's outline (infinite without rings).
#[must_use]
pub fn clearance(rings: &[RingOnScreen], p: egui::Pos2) -> f32 {
    rings
        .iter()
        .filter_map(|ring| distance(ring, p).map(|(d, _)| d))
        .fold(f32::INFINITY, f32::min)
}

/// For each ring, a point on its outline where a press grabs that ring and no other (the point
/// farthest from the other rings, inside `rect`), with the ring's angle index.
#[must_use]
pub fn grab_points(
    rings: &[RingOnScreen],
    camera: &OrbitCamera,
    rect: egui::Rect,
) -> Vec<(usize, egui::Pos2)> {
    let inside = rect.shrink(12.0);
    rings
        .iter()
        .enumerate()
        .filter_map(|(k, ring)| {
            let best = ring
                .screen
                .iter()
                .flatten()
                .filter(|p| inside.contains(**p))
                .map(|&p| {
                    let clearance = rings
                        .iter()
                        .enumerate()
                        .filter(|&(o, _)| o != k)
                        .filter_map(|(_, other)| distance(other, p).map(|(d, _)| d))
                        .fold(f32::INFINITY, f32::min);
                    (p, clearance)
                })
                .max_by(|a, b| a.1.total_cmp(&b.1))?;
            (pick(rings, camera, best.0, PICK_MOUSE).map(|(hit, _)| hit) == Some(k))
                .then_some((ring.angle_index, best.0))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotlab_core::{EulerConvention, Rotation};

    fn rect() -> egui::Rect {
        egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(900.0, 700.0))
    }

    fn desc(degrees: [f64; 3]) -> SceneDesc {
        let conv = EulerConvention::NOTES_XYZ;
        let r = Rotation::from_euler(conv, degrees.map(f64::to_radians)).expect("finite");
        SceneDesc {
            euler_angles: degrees.map(f64::to_radians),
            ..SceneDesc::new(r, conv)
        }
    }

    /// `cargo xtask bench` runs this in release and prints its figure (a measurement, so no
    /// timing is asserted): finding the rings on screen and the one under the pointer, as every
    /// pointer move over the scene does.
    #[test]
    #[ignore = "a measurement: run by `cargo xtask bench`"]
    fn picking_cost_per_pointer_move() {
        let camera = OrbitCamera::default();
        let scene = egui::Rect::from_min_size(egui::pos2(340.0, 30.0), egui::vec2(940.0, 690.0));
        let desc = desc([30.0, 20.0, 40.0]);
        let moves = 2000;
        let started = std::time::Instant::now();
        let mut hits = 0;
        for k in 0..moves {
            let t = k as f32 / moves as f32;
            let p = scene.min
                + egui::vec2(
                    t * scene.width(),
                    (0.5 + 0.4 * (9.0 * t).sin()) * scene.height(),
                );
            let rings = rings(&desc, &camera, scene);
            hits += usize::from(pick(&rings, &camera, p, PICK_MOUSE).is_some());
        }
        let us = started.elapsed().as_secs_f64() * 1e6 / f64::from(moves);
        println!("pick_us_per_move={us:.2} (hits {hits} of {moves})");
        assert!(hits > 0, "the path crosses the rings");
    }

    #[test]
    fn every_ring_has_a_grab_point_that_picks_it() {
        let camera = OrbitCamera::default();
        let rings = rings(&desc([30.0, 20.0, 40.0]), &camera, rect());
        let points = grab_points(&rings, &camera, rect());
        let mut angles: Vec<usize> = points.iter().map(|p| p.0).collect();
        angles.sort_unstable();
        assert_eq!(angles, [0, 1, 2]);
        for (angle, p) in points {
            let (k, _) = pick(&rings, &camera, p, PICK_MOUSE).expect("a ring");
            assert_eq!(rings[k].angle_index, angle);
        }
        assert!(pick(&rings, &camera, egui::pos2(5.0, 5.0), PICK_MOUSE).is_none());
    }

    #[test]
    fn a_quarter_drag_around_a_ring_turns_it_a_quarter_right_handed() {
        // Seen from above (the default camera looks down at 26°), the z ring (γ, outer for xyz)
        // is an ellipse; a pointer sweep counter-clockwise seen from +z turns it positively.
        let camera = OrbitCamera::default();
        let rings = rings(&desc([0.0, 0.0, 0.0]), &camera, rect());
        let outer = &rings[0];
        assert_eq!(outer.angle_index, 2);
        let at = |deg: f64| {
            let t = deg.to_radians();
            let p = Vec3::new(2.4 * t.cos() as f32, 2.4 * t.sin() as f32, 0.0);
            to_screen(&camera.matrices(rect().aspect_ratio()), rect(), p).expect("in front")
        };
        let mut total = 0.0;
        for step in 0..9 {
            let (a, b) = (f64::from(step) * 10.0, f64::from(step + 1) * 10.0);
            total += turn(&camera, rect(), outer, 0.0, at(a), at(b));
        }
        assert!(
            (total.to_degrees() - 90.0).abs() < 0.5,
            "{}",
            total.to_degrees()
        );
    }

    #[test]
    fn an_edge_on_ring_follows_the_pointer_along_its_outline() {
        // From the side (pitch 0) the z ring is a line: the drag along it still turns it.
        let camera = OrbitCamera {
            yaw: 0.0,
            pitch: 0.0,
            distance: 7.5,
        };
        let rings = rings(&desc([0.0, 0.0, 0.0]), &camera, rect());
        let outer = &rings[0];
        // The point of the ring nearest the camera (+x), where the ring moves sideways on screen.
        let near = Vec3::new(2.4, 0.0, 0.0);
        let m = camera.matrices(rect().aspect_ratio());
        let p = to_screen(&m, rect(), near).expect("in front");
        let held = angle_of(outer, near);
        let right = turn(&camera, rect(), outer, held, p, p + egui::vec2(30.0, 0.0));
        // Moving right on screen at the near point is +y in the world: counter-clockwise about z.
        assert!(right > 0.05, "{right}");
        let left = turn(&camera, rect(), outer, held, p, p - egui::vec2(30.0, 0.0));
        assert!((left + right).abs() < 1e-3, "{left} {right}");
        // Along the line to the point 60° on (still on the near side of the ring, which an
        // edge-on ring shows twice): the ring turns by 60°.
        let sixty = 60f32.to_radians();
        let target = Vec3::new(2.4 * sixty.cos(), 2.4 * sixty.sin(), 0.0);
        let end = to_screen(&m, rect(), target).expect("in front");
        let mut total = 0.0;
        let mut held = held;
        let steps = 20;
        for k in 0..steps {
            let a = p + (end - p) * (k as f32 / steps as f32);
            let b = p + (end - p) * ((k + 1) as f32 / steps as f32);
            let d = turn(&camera, rect(), outer, held, a, b);
            held += d;
            total += d;
        }
        assert!(
            (total.to_degrees() - 60.0).abs() < 1.0,
            "{}",
            total.to_degrees()
        );
    }
}
