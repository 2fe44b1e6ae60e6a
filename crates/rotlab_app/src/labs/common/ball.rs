//! A ball drawn with egui's painter, seen by its own orbit camera: the stage of the space labs
//! (the quaternion hemisphere, the stereographic picture, the rotation-vector ball). Points are
//! given in the ball's own coordinates and scaled so that the ball fills the view.

use egui::{Color32, Pos2, Rect, Sense, Stroke};
use rotlab_core::DVec3;
use rotlab_core::space::PathPiece;

use super::views::Overlay;
use crate::palette;
use crate::scene::OrbitCamera;

/// Radius the ball is drawn with, in the camera's world units (the default camera sees ±2.9).
const DRAWN_RADIUS: f64 = 2.1;
/// Orbit speed of a drag, radians per point (as the main scene).
const ORBIT_SENSITIVITY: f32 = 0.008;

/// A drawn ball: paint paths and points on it in ball coordinates.
pub struct BallView {
    overlay: Overlay,
    scale: f64,
    eye: DVec3,
}

/// Draws the ball of `radius` (in ball units) in `rect`: the background, its outline, three faint
/// great circles and the x, y, z axes; a drag orbits `camera`, a double-click resets it.
/// `extent` is the radius in ball units that fills the view (at least `radius`).
pub fn ball_view(
    ui: &mut egui::Ui,
    id_salt: &str,
    rect: Rect,
    camera: &mut OrbitCamera,
    (radius, extent): (f64, f64),
    title: &str,
) -> BallView {
    let response = ui.interact(
        rect,
        ui.make_persistent_id(id_salt),
        Sense::click_and_drag(),
    );
    if response.dragged() {
        let d = response.drag_delta();
        camera.orbit(d.x, d.y, ORBIT_SENSITIVITY);
    }
    if response.double_clicked() {
        *camera = OrbitCamera::default();
    }
    // A view narrower than tall needs the eye further back, as the scene views do.
    let mut seen = camera.clone();
    seen.distance *= (1.0 / rect.aspect_ratio().max(0.1)).max(1.0);
    let view = BallView {
        overlay: Overlay::new(ui, rect, &seen),
        scale: DRAWN_RADIUS / extent.max(radius),
        eye: seen.eye().as_dvec3(),
    };
    view.overlay
        .painter
        .rect_filled(rect, 0.0, palette::BACKGROUND);
    let circle = |a: DVec3, b: DVec3| -> Vec<DVec3> {
        (0..=96)
            .map(|k| {
                let t = std::f64::consts::TAU * f64::from(k) / 96.0;
                (a * t.cos() + b * t.sin()) * radius
            })
            .collect()
    };
    for (a, b) in [
        (DVec3::X, DVec3::Y),
        (DVec3::Y, DVec3::Z),
        (DVec3::Z, DVec3::X),
    ] {
        view.path(&circle(a, b), palette::SPACE_BALL_CIRCLE, 1.0);
    }
    // The outline: the circle seen edge-on from the eye (the silhouette, for a distant eye).
    let toward = view.eye.normalize();
    let side = toward.cross(DVec3::Z).try_normalize().unwrap_or(DVec3::X);
    let up = side.cross(toward);
    let outline: Vec<Pos2> = circle(side, up)
        .into_iter()
        .filter_map(|p| view.project(p))
        .collect();
    view.overlay.painter.add(egui::Shape::line(
        outline,
        Stroke::new(1.5, palette::SPACE_BALL_OUTLINE),
    ));
    view.overlay
        .title(title, egui::FontId::proportional(15.0), palette::LAB_TITLE);
    for (i, name) in ["x", "y", "z"].into_iter().enumerate() {
        let tip = DVec3::from_array(std::array::from_fn(|k| if k == i { 1.0 } else { 0.0 }));
        let color = palette::AXIS[i].gamma_multiply(0.7);
        view.line(-tip * radius, tip * radius * 1.12, color, 1.0);
        view.text(tip * radius * 1.16, name, color);
    }
    view
}

impl BallView {
    /// The screen position of a point in ball coordinates.
    #[must_use]
    pub fn project(&self, p: DVec3) -> Option<Pos2> {
        self.overlay.project(p * self.scale)
    }

    /// Whether a point is on the near half of the ball (towards the eye).
    fn near(&self, p: DVec3) -> bool {
        p.dot(self.eye) >= 0.0
    }

    /// A polyline; its far half (behind the centre) is drawn fainter.
    pub fn path(&self, points: &[DVec3], color: Color32, width: f32) {
        for pair in points.windows(2) {
            if let (Some(a), Some(b)) = (self.project(pair[0]), self.project(pair[1])) {
                let c = if self.near(pair[0]) {
                    color
                } else {
                    color.gamma_multiply(0.55)
                };
                self.overlay
                    .painter
                    .line_segment([a, b], Stroke::new(width, c));
            }
        }
    }

    /// A dashed polyline.
    pub fn dashed(&self, points: &[DVec3], color: Color32, width: f32) {
        let screen: Vec<Pos2> = points.iter().filter_map(|p| self.project(*p)).collect();
        self.overlay.painter.extend(egui::Shape::dashed_line(
            &screen,
            Stroke::new(width, color),
            7.0,
            5.0,
        ));
    }

    /// The pieces of a path cut at the boundary: solid where its lift is on the w ≥ 0 sheet,
    /// dashed on the w < 0 sheet; a small ring where a piece leaves and one where the next
    /// re-enters (at the antipode).
    pub fn pieces(&self, pieces: &[PathPiece], color: Color32, width: f32) {
        for (k, piece) in pieces.iter().enumerate() {
            if piece.upper {
                self.path(&piece.points, color, width);
            } else {
                self.dashed(&piece.points, color, width);
            }
            if k + 1 < pieces.len()
                && let Some(end) = piece.points.last()
            {
                self.ring(*end, 4.0, color);
            }
            if k > 0
                && let Some(start) = piece.points.first()
            {
                self.ring(*start, 4.0, color);
            }
        }
    }

    /// A straight segment.
    pub fn line(&self, a: DVec3, b: DVec3, color: Color32, width: f32) {
        if let (Some(a), Some(b)) = (self.project(a), self.project(b)) {
            self.overlay
                .painter
                .line_segment([a, b], Stroke::new(width, color));
        }
    }

    /// An arrow from `from` to `to` with a text at its tip.
    pub fn arrow(&self, from: DVec3, to: DVec3, color: Color32, text: &str) {
        self.overlay
            .arrow(from * self.scale, to * self.scale, color, 2.5, text);
    }

    /// A filled dot.
    pub fn dot(&self, p: DVec3, radius: f32, color: Color32) {
        self.overlay.dot(p * self.scale, radius, color);
    }

    /// A hollow ring.
    pub fn ring(&self, p: DVec3, radius: f32, color: Color32) {
        if let Some(s) = self.project(p) {
            self.overlay
                .painter
                .circle_stroke(s, radius, Stroke::new(2.0, color));
        }
    }

    /// A text beside a point.
    pub fn label(&self, p: DVec3, text: &str, color: Color32) {
        self.overlay.label(p * self.scale, text, color);
    }

    /// A text centred on a point.
    fn text(&self, p: DVec3, text: &str, color: Color32) {
        if let Some(s) = self.project(p) {
            self.overlay.place_text(
                Rect::from_center_size(s, egui::Vec2::ZERO),
                text,
                egui::FontId::proportional(14.0),
                color,
            );
        }
    }

    /// A text line at the bottom left of the view (`line` 0 is the lowest).
    pub fn caption(&self, line: usize, text: &str, color: Color32) {
        self.overlay.caption(line, text, color);
    }
}
