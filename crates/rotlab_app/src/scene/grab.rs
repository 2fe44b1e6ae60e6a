//! Grabbing the scene's handles: a gimbal ring turns its own angle, the body turns with
//! Shoemake's arcball, the tip of u turns the axis and the end of the angle arc the angle; a drag
//! elsewhere orbits the camera. The geometry of the rings on screen is in `handles`; the
//! rotations are made by the core.

use rotlab_core::{DVec3, EulerConvention, Rotation};

use super::content::{AxisArc, axis_arc};
use super::{ORBIT_SENSITIVITY, OrbitCamera, SceneDesc, handles, paint};
use crate::palette;

/// Radius (world units) of the arcball around the body: a press inside its circle on screen,
/// and on no ring, grabs the body.
const BALL_RADIUS: f32 = 1.3;

/// A gimbal ring being turned by the pointer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RingTurn {
    /// The Euler angle the ring turns (0, 1, 2: the convention's first, second, third).
    pub angle_index: usize,
    /// The angle (radians) the drag asks for: the angle when the drag began plus all it swept,
    /// right-handed about the ring's spin axis (not wrapped: the caller wraps or clamps).
    pub to_radians: f64,
    /// Snap to whole steps (Ctrl held).
    pub snap: bool,
    /// The egui pass in which the drag began (with the angle index, it names the gesture).
    pub started: u64,
}

/// A handle that sets the whole rotation being dragged: the rotation the drag asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyTurn {
    /// Which handle: `body` (the arcball), `axis` (the tip of u: a new axis, θ kept) or `angle`
    /// (the end of the angle arc: a new θ, u kept).
    pub handle: &'static str,
    /// The new `world_from_body`.
    pub rotation: Rotation,
    /// The egui pass in which the drag began (it names the gesture).
    pub started: u64,
}

/// What the user did in the scene this frame, and where its handles are.
#[derive(Clone, Debug)]
pub struct SceneOutput {
    /// The scene widget's response.
    pub response: egui::Response,
    /// A ring being dragged.
    pub turn: Option<RingTurn>,
    /// The body being dragged.
    pub body: Option<BodyTurn>,
    /// The body is held (the button is down on it), whether or not it moved this frame.
    pub body_held: bool,
    /// The probe v dragged to here (world coordinates; its length kept).
    pub probe: Option<DVec3>,
    /// Every handle shown: its id (`ring:0`…`ring:2` by angle index, `body`) and a point
    /// (points) where a press grabs it.
    pub handles: Vec<(String, egui::Pos2)>,
}

/// The grab in progress in a scene widget (kept in egui's memory while the button is down).
#[derive(Clone, Copy, Debug)]
enum Grab {
    Ring(RingGrab),
    Body(BodyGrab),
    Axis(AxisGrab),
    /// The tip of the probe v, on its sphere (of this radius).
    Probe(f64),
}

/// The tip of the axis u (`angle` false: u follows the pointer over its sphere, θ kept) or the
/// end of the angle arc (`angle` true: θ follows the pointer around u, u kept).
#[derive(Clone, Copy, Debug)]
struct AxisGrab {
    angle: bool,
    /// The overlay when the drag began.
    arc: AxisArc,
    /// The angle swept about u so far, and where the pointer was (angle arc only).
    swept: f64,
    last: egui::Pos2,
    started: u64,
}

/// The body held by the arcball.
#[derive(Clone, Copy, Debug)]
struct BodyGrab {
    /// The rotation when the drag began.
    start: Rotation,
    /// The ball point (world direction) first pressed.
    from: DVec3,
    started: u64,
}

/// A ring held by the pointer.
#[derive(Clone, Copy, Debug)]
struct RingGrab {
    position: usize,
    angle_index: usize,
    /// The angle ([`handles::angle_of`]) of the ring point the pointer holds.
    held: f32,
    /// The ring's angle (radians) when the drag began, and all it has swept since.
    start: f64,
    swept: f64,
    /// Where the pointer was when the ring last turned (the press itself, at first: egui
    /// reports a drag only once the pointer has moved a few points, and that move counts too).
    last: egui::Pos2,
    started: u64,
}

/// [`super::show`] with handles: hovering a ring highlights it and shows its angle; dragging it
/// turns that angle ([`SceneOutput::turn`]); dragging the body turns it with the arcball
/// ([`SceneOutput::body`]); the caller makes the edits. A drag on empty space, with the secondary
/// button, or with Shift held orbits.
pub fn show_with_handles(
    ui: &mut egui::Ui,
    camera: &mut OrbitCamera,
    desc: &SceneDesc,
    selected: Option<usize>,
) -> SceneOutput {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
    let id = response.id.with("grab");
    let rings = if desc.show_gimbal {
        handles::rings(desc, camera, rect)
    } else {
        Vec::new()
    };
    let (pointer, touch) = ui.input(|i| (i.pointer.interact_pos(), i.any_touches()));
    let tolerance = if touch {
        handles::PICK_TOUCH
    } else {
        handles::PICK_MOUSE
    };
    let ball = Ball::of(camera, rect);
    let mut grab: Option<Grab> = ui.data(|d| d.get_temp(id));
    if response.drag_started() {
        grab = start_grab(ui, rect, desc, &rings, camera, &ball, tolerance);
    }
    let (mut turn, mut body, mut probe) = (None, None, None);
    if response.double_clicked() {
        *camera = OrbitCamera::default();
    } else if response.dragged() {
        match (grab.as_mut(), pointer) {
            (Some(Grab::Ring(g)), Some(now)) => turn = drag_ring(ui, camera, rect, &rings, g, now),
            // Only when the pointer moved: the same rotation again would be a no-op edit.
            (Some(Grab::Body(g)), Some(now)) if response.drag_delta() != egui::Vec2::ZERO => {
                body = Rotation::arcball(g.from, ball.point(now))
                    .ok()
                    .map(|r| BodyTurn {
                        handle: "body",
                        rotation: r * g.start,
                        started: g.started,
                    });
            }
            (Some(Grab::Axis(g)), Some(now)) if response.drag_delta() != egui::Vec2::ZERO => {
                body = drag_axis(camera, rect, g, now);
            }
            (Some(Grab::Probe(radius)), Some(now)) => {
                let (origin, dir) = ray(camera, rect, now);
                probe = Some(sphere_point(origin, dir, *radius));
            }
            (Some(Grab::Body(_) | Grab::Axis(_) | Grab::Probe(_)), _) => {}
            _ => {
                let drag = response.drag_delta();
                camera.orbit(drag.x, drag.y, ORBIT_SENSITIVITY);
            }
        }
    }
    if !response.dragged() && !response.drag_started() {
        grab = None;
    }
    ui.data_mut(|d| {
        if let Some(g) = grab {
            d.insert_temp(id, g);
        } else {
            d.remove::<Grab>(id);
        }
    });

    paint(ui, &response, camera, desc);
    feedback(ui, &response, desc, &rings, camera, &ball, grab, tolerance);
    // The ring the arrow keys turn (1, 2, 3) stays outlined, its angle named beside it.
    if let Some(k) = selected.and_then(|i| rings.iter().position(|r| r.angle_index == i)) {
        let at = handles::grab_points(&rings, camera, rect)
            .into_iter()
            .find(|(i, _)| *i == rings[k].angle_index)
            .map(|(_, p)| p);
        highlight(ui, rect, &rings[k], desc, at, "← → to turn");
    }
    SceneOutput {
        response,
        turn,
        body,
        body_held: matches!(grab, Some(Grab::Body(_))),
        probe,
        handles: handle_points(&rings, camera, &ball, rect)
            .into_iter()
            .chain(axis_points(desc, camera, rect))
            .chain(probe_point(desc, camera, rect))
            .collect(),
    }
}

/// A point on every handle where a press grabs it and nothing else: each ring's
/// [`handles::grab_points`], and the point of the body's ball farthest from every ring.
fn handle_points(
    rings: &[handles::RingOnScreen],
    camera: &OrbitCamera,
    ball: &Ball,
    rect: egui::Rect,
) -> Vec<(String, egui::Pos2)> {
    let mut out: Vec<(String, egui::Pos2)> = handles::grab_points(rings, camera, rect)
        .into_iter()
        .map(|(i, p)| (format!("ring:{i}"), p))
        .collect();
    let steps = 8;
    let body = (-steps..=steps)
        .flat_map(|i| (-steps..=steps).map(move |j| (i, j)))
        .map(|(i, j)| {
            let f = 0.8 / steps as f32;
            ball.centre + ball.radius * f * egui::vec2(i as f32, j as f32)
        })
        .filter(|&p| ball.contains(p) && rect.contains(p))
        .map(|p| (p, handles::clearance(rings, p)))
        .filter(|&(_, c)| c > handles::PICK_MOUSE)
        .max_by(|a, b| a.1.total_cmp(&b.1));
    if let Some((p, _)) = body {
        out.push(("body".to_owned(), p));
    }
    out
}

/// The axis tip and the angle arc's end as handles (`axis`, `angle`), where they are on screen.
fn axis_points(
    desc: &SceneDesc,
    camera: &OrbitCamera,
    rect: egui::Rect,
) -> Vec<(String, egui::Pos2)> {
    let Some(arc) = axis_arc(&desc.world_from_body).filter(|_| desc.show_axis_angle) else {
        return Vec::new();
    };
    [("axis", arc.tip), ("angle", arc.end)]
        .into_iter()
        .filter_map(|(id, w)| on_screen(camera, rect, w).map(|p| (id.to_owned(), p)))
        .filter(|(_, p)| rect.contains(*p))
        .collect()
}

/// What a press at the start of a drag grabs: a ring, else the body inside the ball's circle;
/// nothing (the drag orbits) with Shift, the secondary button, two fingers, or on empty space.
fn start_grab(
    ui: &egui::Ui,
    rect: egui::Rect,
    desc: &SceneDesc,
    rings: &[handles::RingOnScreen],
    camera: &OrbitCamera,
    ball: &Ball,
    tolerance: f32,
) -> Option<Grab> {
    let (origin, shift, secondary, pinch) = ui.input(|i| {
        (
            i.pointer.press_origin().or(i.pointer.interact_pos()),
            i.modifiers.shift,
            i.pointer.secondary_down(),
            i.multi_touch().is_some(),
        )
    });
    let p = origin.filter(|_| !shift && !secondary && !pinch)?;
    let started = ui.ctx().cumulative_pass_nr();
    if let Some(v) = desc.probe
        && on_screen(camera, rect, v).is_some_and(|s| s.distance(p) <= tolerance + 4.0)
    {
        return Some(Grab::Probe(v.length()));
    }
    if let Some((angle, arc)) = axis_pick(desc, camera, rect, p, tolerance) {
        return Some(Grab::Axis(AxisGrab {
            angle,
            arc,
            swept: 0.0,
            last: p,
            started,
        }));
    }
    if let Some((k, grabbed)) = handles::pick(rings, camera, p, tolerance) {
        return Some(Grab::Ring(RingGrab {
            position: k,
            angle_index: rings[k].angle_index,
            held: handles::angle_of(&rings[k], grabbed),
            start: desc.euler_angles[rings[k].angle_index],
            swept: 0.0,
            last: p,
            started,
        }));
    }
    ball.contains(p).then(|| {
        Grab::Body(BodyGrab {
            start: desc.world_from_body,
            from: ball.point(p),
            started,
        })
    })
}

/// The screen point (points) of a world point.
fn on_screen(camera: &OrbitCamera, rect: egui::Rect, world: DVec3) -> Option<egui::Pos2> {
    camera
        .matrices(rect.aspect_ratio())
        .project(world.as_vec3())
        .map(|uv| rect.min + egui::vec2(uv.x * rect.width(), uv.y * rect.height()))
}

/// The pointer ray through `p` (world origin and unit direction).
fn ray(camera: &OrbitCamera, rect: egui::Rect, p: egui::Pos2) -> (DVec3, DVec3) {
    let uv = glam::Vec2::new(
        (p.x - rect.min.x) / rect.width(),
        (p.y - rect.min.y) / rect.height(),
    );
    let (origin, dir) = camera.matrices(rect.aspect_ratio()).ray(uv);
    (origin.as_dvec3(), dir.as_dvec3())
}

/// Where a ray first meets the sphere of `radius` about the origin, or, when it misses, the point
/// of the sphere nearest to it (on the outline as seen from the eye).
fn sphere_point(origin: DVec3, dir: DVec3, radius: f64) -> DVec3 {
    let nearest = origin - origin.dot(dir) * dir;
    let inside = radius * radius - nearest.length_squared();
    if inside > 0.0 {
        nearest - inside.sqrt() * dir
    } else {
        radius * nearest.normalize_or(DVec3::X)
    }
}

/// The axis tip (`false`) or the angle arc's end (`true`) under `p`, with the overlay.
fn axis_pick(
    desc: &SceneDesc,
    camera: &OrbitCamera,
    rect: egui::Rect,
    p: egui::Pos2,
    tolerance: f32,
) -> Option<(bool, AxisArc)> {
    let arc = axis_arc(&desc.world_from_body).filter(|_| desc.show_axis_angle)?;
    [(false, arc.tip), (true, arc.end)]
        .into_iter()
        .filter_map(|(angle, w)| on_screen(camera, rect, w).map(|s| (angle, s.distance(p))))
        .filter(|&(_, d)| d <= tolerance + 4.0)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(angle, _)| (angle, arc))
}

/// One frame of an axis or angle drag: the rotation it asks for.
fn drag_axis(
    camera: &OrbitCamera,
    rect: egui::Rect,
    g: &mut AxisGrab,
    now: egui::Pos2,
) -> Option<BodyTurn> {
    let m = camera.matrices(rect.aspect_ratio());
    let to_uv = |p: egui::Pos2| {
        glam::Vec2::new(
            (p.x - rect.min.x) / rect.width(),
            (p.y - rect.min.y) / rect.height(),
        )
    };
    let (origin, dir) = m.ray(to_uv(now));
    let (origin, dir) = (origin.as_dvec3(), dir.as_dvec3());
    let (handle, rotation) = if g.angle {
        // θ: the pointer's angle about u on the plane of the arc, from where it was.
        let axis = g.arc.axis;
        let on_plane = |o: DVec3, d: DVec3| {
            let facing = axis.dot(d);
            (facing.abs() > 0.15).then(|| o + (axis.dot(g.arc.centre - o) / facing) * d)
        };
        let (lo, ld) = m.ray(to_uv(g.last));
        let a = on_plane(lo.as_dvec3(), ld.as_dvec3())? - g.arc.centre;
        let b = on_plane(origin, dir)? - g.arc.centre;
        g.swept += axis.dot(a.cross(b)).atan2(a.dot(b));
        g.last = now;
        (
            "angle",
            Rotation::from_axis_angle(axis, g.arc.angle + g.swept).ok()?,
        )
    } else {
        // u: where the pointer ray meets the sphere of the tip.
        let hit = sphere_point(origin, dir, g.arc.tip.length());
        ("axis", Rotation::from_axis_angle(hit, g.arc.angle).ok()?)
    };
    Some(BodyTurn {
        handle,
        rotation,
        started: g.started,
    })
}

/// The tip of the probe v as a handle (`probe`), where it is on screen.
fn probe_point(
    desc: &SceneDesc,
    camera: &OrbitCamera,
    rect: egui::Rect,
) -> Option<(String, egui::Pos2)> {
    let p = on_screen(camera, rect, desc.probe?)?;
    rect.contains(p).then(|| ("probe".to_owned(), p))
}

/// One frame of a ring drag: the angle the ring now asks for, if the pointer turned it.
fn drag_ring(
    ui: &egui::Ui,
    camera: &OrbitCamera,
    rect: egui::Rect,
    rings: &[handles::RingOnScreen],
    g: &mut RingGrab,
    now: egui::Pos2,
) -> Option<RingTurn> {
    let radians = handles::turn(camera, rect, &rings[g.position], g.held, g.last, now);
    g.held += radians;
    g.swept += f64::from(radians);
    g.last = now;
    (radians != 0.0).then(|| RingTurn {
        angle_index: g.angle_index,
        to_radians: g.start + g.swept,
        snap: ui.input(|i| i.modifiers.command),
        started: g.started,
    })
}

/// The ball of the arcball on screen: its centre (the origin's projection) and radius (points),
/// and the camera's axes to turn screen points into world directions.
struct Ball {
    centre: egui::Pos2,
    radius: f32,
    right: glam::Vec3,
    up: glam::Vec3,
    toward_eye: glam::Vec3,
}

impl Ball {
    fn of(camera: &OrbitCamera, rect: egui::Rect) -> Self {
        let m = camera.matrices(rect.aspect_ratio());
        let toward_eye = camera.eye().normalize_or_zero();
        let right = glam::Vec3::Z.cross(toward_eye).normalize_or(glam::Vec3::X);
        let up = toward_eye.cross(right);
        let screen = |w: glam::Vec3| {
            m.project(w)
                .map(|uv| rect.min + egui::vec2(uv.x * rect.width(), uv.y * rect.height()))
        };
        let centre = screen(glam::Vec3::ZERO).unwrap_or(rect.center());
        let radius = screen(BALL_RADIUS * right).map_or(100.0, |p| p.distance(centre));
        Self {
            centre,
            radius,
            right,
            up,
            toward_eye,
        }
    }

    fn contains(&self, p: egui::Pos2) -> bool {
        p.distance(self.centre) <= self.radius
    }

    /// The ball point under `p` as a world direction (Shoemake: inside the circle on the front
    /// half of the sphere, outside it on the rim).
    fn point(&self, p: egui::Pos2) -> DVec3 {
        let x = (p.x - self.centre.x) / self.radius;
        let y = (self.centre.y - p.y) / self.radius;
        let r2 = x * x + y * y;
        let (x, y, z) = if r2 <= 1.0 {
            (x, y, (1.0 - r2).sqrt())
        } else {
            let r = r2.sqrt();
            (x / r, y / r, 0.0)
        };
        (x * self.right + y * self.up + z * self.toward_eye).as_dvec3()
    }
}

/// The hover outline and angle name of a ring, the ball's circle while the body is held, and
/// the cursor: a grab hand over a handle, a closed one while turning it.
#[expect(
    clippy::too_many_arguments,
    reason = "one frame's view of the grab, passed down once"
)]
fn feedback(
    ui: &egui::Ui,
    response: &egui::Response,
    desc: &SceneDesc,
    rings: &[handles::RingOnScreen],
    camera: &OrbitCamera,
    ball: &Ball,
    grab: Option<Grab>,
    tolerance: f32,
) {
    let rect = response.rect;
    let pointer = ui.input(|i| i.pointer.interact_pos());
    if let Some(Grab::Body(_)) = grab {
        ui.painter_at(rect).circle_stroke(
            ball.centre,
            ball.radius,
            egui::Stroke::new(2.0, egui::Color32::from_white_alpha(120)),
        );
        ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
        return;
    }
    if let Some(Grab::Axis(_)) = grab {
        ui.ctx().set_cursor_icon(egui::CursorIcon::Grabbing);
        return;
    }
    let held_ring = match grab {
        Some(Grab::Ring(g)) => Some(g.position),
        _ => None,
    };
    let hovered = held_ring.or_else(|| {
        response
            .hover_pos()
            .filter(|_| !response.dragged())
            .and_then(|p| handles::pick(rings, camera, p, tolerance))
            .map(|(k, _)| k)
    });
    if let Some(k) = hovered {
        highlight(ui, rect, &rings[k], desc, pointer, "drag to turn");
        ui.ctx().set_cursor_icon(if held_ring.is_some() {
            egui::CursorIcon::Grabbing
        } else {
            egui::CursorIcon::Grab
        });
    } else if response.hovered() {
        let over_body = response.hover_pos().is_some_and(|p| ball.contains(p));
        ui.ctx().set_cursor_icon(if response.dragged() {
            egui::CursorIcon::AllScroll
        } else if over_body {
            egui::CursorIcon::Grab
        } else {
            egui::CursorIcon::Default
        });
    }
}

/// Outlines the hovered or grabbed ring over the scene and names its angle beside the pointer.
fn highlight(
    ui: &egui::Ui,
    rect: egui::Rect,
    ring: &handles::RingOnScreen,
    desc: &SceneDesc,
    pointer: Option<egui::Pos2>,
    hint: &str,
) {
    let painter = ui.painter_at(rect);
    let color = palette::color32_from_hex(palette::ANGLE_HEX[ring.angle_index]);
    let points: Vec<egui::Pos2> = ring.screen.iter().flatten().copied().collect();
    painter.add(egui::Shape::closed_line(
        points,
        egui::Stroke::new(3.0, egui::Color32::from_white_alpha(150)),
    ));
    if let Some(p) = pointer {
        let text = format!(
            "{} = {:.1}° ({hint})",
            EulerConvention::ANGLE_NAMES[ring.angle_index],
            desc.euler_angles[ring.angle_index].to_degrees()
        );
        let font = egui::FontId::proportional(16.0);
        let at = p + egui::vec2(16.0, -22.0);
        painter.text(
            at + egui::vec2(1.0, 1.0),
            egui::Align2::LEFT_BOTTOM,
            &text,
            font.clone(),
            palette::LABEL_SHADOW,
        );
        painter.text(at, egui::Align2::LEFT_BOTTOM, text, font, color);
    }
}
