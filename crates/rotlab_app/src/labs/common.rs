//! Pieces the labs share: rotation pickers, number displays, a play/pause clock, side-by-side
//! scene views with painter overlays, and a small line chart.

use egui::{Color32, Pos2, Rect, Stroke, Vec2};
use rotlab_core::{DMat3, DVec3, EulerConvention, Rotation};

use crate::scene::{self, OrbitCamera, SceneDesc};
use crate::ui::fixed;

/// Colours of the compared methods / paths (sRGB).
pub const COLORS: [Color32; 4] = [
    Color32::from_rgb(242, 209, 107),
    Color32::from_rgb(111, 214, 232),
    Color32::from_rgb(255, 120, 150),
    Color32::from_rgb(160, 230, 120),
];

/// The marked point whose path the labs draw: the aircraft's nose direction (body x) at radius 2.
pub const MARKED_POINT: DVec3 = DVec3::new(2.0, 0.0, 0.0);

/// The rotation with Euler angles `degrees` in `conv` (identity if an angle is not finite).
#[must_use]
pub fn from_degrees(conv: EulerConvention, degrees: [f64; 3]) -> Rotation {
    Rotation::from_euler(conv, degrees.map(f64::to_radians)).unwrap_or(Rotation::IDENTITY)
}

/// The Euler angles of `r` in `conv`, in degrees.
#[must_use]
pub fn to_degrees(r: &Rotation, conv: EulerConvention) -> [f64; 3] {
    r.to_euler(conv).angles.map(f64::to_degrees)
}

/// Three Euler-angle sliders (degrees, in `conv`) under a heading; true if one moved.
pub fn euler_sliders(
    ui: &mut egui::Ui,
    id_salt: &str,
    conv: EulerConvention,
    degrees: &mut [f64; 3],
) -> bool {
    let mut changed = false;
    ui.push_id(id_salt, |ui| {
        for (i, value) in degrees.iter_mut().enumerate() {
            let range = match (i, conv.is_proper()) {
                (1, false) => -90.0..=90.0,
                (1, true) => 0.0..=180.0,
                _ => -180.0..=180.0,
            };
            changed |= ui
                .add(
                    egui::Slider::new(value, range)
                        .text(format!("{id_salt} {}", EulerConvention::ANGLE_NAMES[i]))
                        .suffix("°")
                        .max_decimals(3)
                        // Edits only: `Always` re-rounds the shown value to 3 decimals every
                        // frame, which would quietly move a picked rotation ("A = current").
                        .clamping(egui::SliderClamping::Edits),
                )
                .changed();
        }
    });
    changed
}

/// A rotation picked by Euler sliders in the current convention, with "use current" and
/// "show in panel" buttons. Returns the edit for the main rotation, if asked.
pub fn rotation_picker(
    ui: &mut egui::Ui,
    name: &str,
    conv: EulerConvention,
    rotation: &mut Rotation,
    current: &Rotation,
) -> Option<rotlab_core::Rotation> {
    let mut degrees = to_degrees(rotation, conv);
    ui.strong(format!("{name} (Euler '{}', degrees)", conv.name()));
    if euler_sliders(ui, name, conv, &mut degrees) {
        *rotation = from_degrees(conv, degrees);
    }
    let mut shown = None;
    ui.horizontal(|ui| {
        if ui
            .button(format!("{name} = current"))
            .on_hover_text("take the rotation of the main panel")
            .clicked()
        {
            *rotation = *current;
        }
        if ui
            .button(format!("show {name}"))
            .on_hover_text("set the main rotation to this one")
            .clicked()
        {
            shown = Some(*rotation);
        }
    });
    shown
}

/// A 3×3 matrix, row by row.
pub fn matrix_grid(ui: &mut egui::Ui, id_salt: &str, m: DMat3) {
    egui::Grid::new(id_salt)
        .num_columns(3)
        .spacing([10.0, 2.0])
        .show(ui, |ui| {
            for row in 0..3 {
                for col in 0..3 {
                    ui.monospace(format!("{:>9}", fixed(m.col(col)[row], 5)));
                }
                ui.end_row();
            }
        });
}

/// `(w, x, y, z)` with `digits` decimals.
#[must_use]
pub fn quat_text(r: &Rotation, digits: usize) -> String {
    let [w, x, y, z] = r.wxyz().map(|c| fixed(c, digits));
    format!("({w}, {x}, {y}, {z})")
}

/// A vector with `digits` decimals.
#[must_use]
pub fn vec_text(v: DVec3, digits: usize) -> String {
    let [x, y, z] = v.to_array().map(|c| fixed(c, digits));
    format!("({x}, {y}, {z})")
}

/// The largest componentwise difference of two rotations' quaternions, after matching signs.
#[must_use]
pub fn quat_distance(a: &Rotation, b: &Rotation) -> f64 {
    let (p, q) = (a.quat(), b.quat());
    let d = |q: rotlab_core::DQuat| {
        let e = p - q;
        e.x.abs().max(e.y.abs()).max(e.z.abs()).max(e.w.abs())
    };
    d(q).min(d(-q))
}

/// A play clock over `0..=end` (in the lab's own time unit, `speed` units per second).
#[derive(Debug, Clone)]
pub struct Player {
    /// The current time.
    pub t: f64,
    /// Whether it advances by itself.
    pub playing: bool,
    /// Time units per second.
    pub speed: f64,
    /// The end of the range (the start is 0).
    pub end: f64,
    /// Start again from 0 at the end (otherwise stop there).
    pub looping: bool,
}

impl Player {
    /// A paused clock at 0.
    #[must_use]
    pub fn new(end: f64, speed: f64) -> Self {
        Self {
            t: 0.0,
            playing: false,
            speed,
            end,
            looping: false,
        }
    }

    /// Play/pause, the time slider and the speed; `label` names the time.
    pub fn controls(&mut self, ui: &mut egui::Ui, label: &str) {
        ui.horizontal(|ui| {
            let text = if self.playing { "Pause" } else { "Play" };
            if ui.button(text).on_hover_text("Space").clicked() {
                self.toggle();
            }
            if ui
                .button("Restart")
                .on_hover_text("back to the start")
                .clicked()
            {
                self.t = 0.0;
            }
            ui.checkbox(&mut self.looping, "loop");
        });
        let slider = ui.add(egui::Slider::new(&mut self.t, 0.0..=self.end).text(label));
        if slider.dragged() {
            self.playing = false;
        }
        ui.add(
            egui::Slider::new(&mut self.speed, 0.05..=2.0)
                .text("speed (per s)")
                .logarithmic(true),
        );
    }

    /// Play or pause; playing from the end starts again from 0.
    pub fn toggle(&mut self) {
        if !self.playing && self.t >= self.end {
            self.t = 0.0;
        }
        self.playing = !self.playing;
    }

    /// Pauses and jumps to the next (or previous) whole time unit: the next step or keyframe.
    pub fn step(&mut self, forward: bool) {
        self.playing = false;
        let t = if forward {
            (self.t + 1e-9).floor() + 1.0
        } else {
            (self.t - 1e-9).ceil() - 1.0
        };
        self.t = t.clamp(0.0, self.end);
    }

    /// Advances by this frame's time step while playing.
    pub fn advance(&mut self, ui: &egui::Ui) {
        if !self.playing {
            return;
        }
        let dt = f64::from(ui.input(|i| i.stable_dt)).min(0.1);
        self.t += dt * self.speed;
        if self.t >= self.end {
            if self.looping {
                self.t = 0.0;
            } else {
                self.t = self.end;
                self.playing = false;
            }
        }
    }
}

/// `n` equal columns of `rect` with a gap.
#[must_use]
pub fn columns(rect: Rect, n: usize) -> Vec<Rect> {
    let gap = 4.0;
    let n = n.max(1);
    let w = (rect.width() - gap * (n - 1) as f32) / n as f32;
    (0..n)
        .map(|i| {
            let x = rect.min.x + i as f32 * (w + gap);
            Rect::from_min_size(Pos2::new(x, rect.min.y), Vec2::new(w, rect.height()))
        })
        .collect()
}

/// `n` equal parts of `rect` side by side: columns if it is wider than tall, else rows.
#[must_use]
pub fn side_by_side(rect: Rect, n: usize) -> Vec<Rect> {
    if rect.width() >= rect.height() {
        return columns(rect, n);
    }
    let n = n.max(1);
    let gap = 4.0;
    let h = (rect.height() - gap * (n - 1) as f32) / n as f32;
    (0..n)
        .map(|i| {
            let y = rect.min.y + i as f32 * (h + gap);
            Rect::from_min_size(Pos2::new(rect.min.x, y), Vec2::new(rect.width(), h))
        })
        .collect()
}

/// Splits `rect` at `fraction` of its height: (top, bottom).
#[must_use]
pub fn split_rows(rect: Rect, fraction: f32) -> (Rect, Rect) {
    let y = rect.min.y + rect.height() * fraction;
    (
        Rect::from_min_max(rect.min, Pos2::new(rect.max.x, y - 2.0)),
        Rect::from_min_max(Pos2::new(rect.min.x, y + 2.0), rect.max),
    )
}

/// One 3D view in `rect`, with a title, and a projector for painting over it.
pub fn view(
    ui: &mut egui::Ui,
    id_salt: &str,
    rect: Rect,
    camera: &mut OrbitCamera,
    desc: &SceneDesc,
    title: &str,
    title_color: Color32,
) -> Overlay {
    let mut child = ui.new_child(
        egui::UiBuilder::new()
            .id_salt(id_salt)
            .max_rect(rect)
            .layout(egui::Layout::top_down(egui::Align::Min)),
    );
    // A view narrower than tall sees the body through the same vertical field of view, so it
    // would be cropped at the sides: move the eye back for it, and keep the shared camera's own
    // distance (orbiting in any view still turns them all).
    let fit = (1.0 / rect.aspect_ratio().max(0.1)).max(1.0);
    let mut view_camera = camera.clone();
    view_camera.distance *= fit;
    scene::show(&mut child, &mut view_camera, desc);
    let overlay = Overlay::new(ui, rect, &view_camera);
    camera.yaw = view_camera.yaw;
    camera.pitch = view_camera.pitch;
    camera.distance = view_camera.distance / fit;
    overlay.painter.text(
        rect.left_top() + Vec2::new(8.0, 6.0),
        egui::Align2::LEFT_TOP,
        title,
        egui::FontId::monospace(14.0),
        title_color,
    );
    overlay
}

/// Paints over a 3D view with the view's own camera projection.
pub struct Overlay {
    /// A painter clipped to the view.
    pub painter: egui::Painter,
    rect: Rect,
    /// The view's camera (its matrices are recomputed per point: the type is the scene's own).
    camera: OrbitCamera,
}

impl Overlay {
    /// An overlay of `rect` seen by `camera`.
    #[must_use]
    pub fn new(ui: &egui::Ui, rect: Rect, camera: &OrbitCamera) -> Self {
        Self {
            painter: ui.painter_at(rect),
            rect,
            camera: camera.clone(),
        }
    }

    /// The screen position of a world point (`None` behind the camera).
    #[must_use]
    pub fn project(&self, p: DVec3) -> Option<Pos2> {
        let uv = self
            .camera
            .matrices(self.rect.aspect_ratio())
            .project(p.as_vec3())?;
        Some(self.rect.min + Vec2::new(uv.x * self.rect.width(), uv.y * self.rect.height()))
    }

    /// Whether a point on a sphere about the origin faces the camera.
    fn front(&self, p: DVec3) -> bool {
        p.dot(self.camera.eye().as_dvec3()) >= 0.0
    }

    /// A polyline through world points; the parts on the far side of the origin are fainter.
    pub fn path(&self, points: &[DVec3], color: Color32, width: f32) {
        for pair in points.windows(2) {
            let (Some(a), Some(b)) = (self.project(pair[0]), self.project(pair[1])) else {
                continue;
            };
            let c = if self.front(pair[0]) {
                color
            } else {
                color.gamma_multiply(0.4)
            };
            self.painter.line_segment([a, b], Stroke::new(width, c));
        }
    }

    /// A dot at a world point.
    pub fn dot(&self, p: DVec3, radius: f32, color: Color32) {
        if let Some(s) = self.project(p) {
            self.painter.circle_filled(s, radius, color);
            self.painter
                .circle_stroke(s, radius, Stroke::new(1.0, Color32::BLACK));
        }
    }

    /// An arrow from the origin to `p`, with a text at its tip.
    pub fn arrow(&self, from: DVec3, to: DVec3, color: Color32, width: f32, text: &str) {
        let (Some(a), Some(b)) = (self.project(from), self.project(to)) else {
            return;
        };
        self.painter.arrow(a, b - a, Stroke::new(width, color));
        if !text.is_empty() {
            self.painter.text(
                b + Vec2::new(6.0, -6.0),
                egui::Align2::LEFT_BOTTOM,
                text,
                egui::FontId::proportional(14.0),
                color,
            );
        }
    }

    /// A text beside a world point.
    pub fn label(&self, p: DVec3, text: &str, color: Color32) {
        if let Some(s) = self.project(p) {
            self.painter.text(
                s + Vec2::new(7.0, -7.0),
                egui::Align2::LEFT_BOTTOM,
                text,
                egui::FontId::monospace(13.0),
                color,
            );
        }
    }

    /// A text line at the bottom left of the view (`line` 0 is the lowest).
    pub fn caption(&self, line: usize, text: &str, color: Color32) {
        self.painter.text(
            self.rect.left_bottom() + Vec2::new(8.0, -6.0 - 18.0 * line as f32),
            egui::Align2::LEFT_BOTTOM,
            text,
            egui::FontId::monospace(13.0),
            color,
        );
    }
}

/// One curve of a chart: name, colour, points (x, y).
pub type Series<'a> = (&'a str, Color32, Vec<(f64, f64)>);

/// A small line chart of `series` (name, colour, points (x, y)) over x ∈ `x_range`, with a
/// vertical cursor at `cursor`.
pub fn chart(
    ui: &egui::Ui,
    rect: Rect,
    title: &str,
    x_range: (f64, f64),
    series: &[Series<'_>],
    cursor: f64,
) {
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 4.0, Color32::from_gray(22));
    let plot = Rect::from_min_max(
        rect.min + Vec2::new(48.0, 24.0),
        rect.max - Vec2::new(12.0, 22.0),
    );
    let y_max = series
        .iter()
        .flat_map(|(_, _, pts)| pts.iter().map(|p| p.1))
        .filter(|y| y.is_finite())
        .fold(0.0_f64, f64::max)
        .max(1e-9)
        * 1.1;
    let (x0, x1) = x_range;
    let to_screen = |x: f64, y: f64| {
        let u = ((x - x0) / (x1 - x0)) as f32;
        let v = (y / y_max) as f32;
        Pos2::new(
            plot.min.x + u * plot.width(),
            plot.max.y - v.clamp(0.0, 1.0) * plot.height(),
        )
    };
    let axis = Stroke::new(1.0, Color32::from_gray(110));
    painter.line_segment([plot.left_bottom(), plot.right_bottom()], axis);
    painter.line_segment([plot.left_bottom(), plot.left_top()], axis);
    let small = egui::FontId::proportional(12.0);
    let grey = Color32::from_gray(170);
    painter.text(
        rect.min + Vec2::new(8.0, 4.0),
        egui::Align2::LEFT_TOP,
        title,
        egui::FontId::proportional(13.0),
        Color32::from_gray(220),
    );
    for k in 0..=2 {
        let y = y_max * f64::from(k) / 2.0;
        let p = to_screen(x0, y);
        painter.text(
            p - Vec2::new(4.0, 0.0),
            egui::Align2::RIGHT_CENTER,
            format!("{y:.0}"),
            small.clone(),
            grey,
        );
    }
    for k in 0..=4 {
        let x = x0 + (x1 - x0) * f64::from(k) / 4.0;
        painter.text(
            to_screen(x, 0.0) + Vec2::new(0.0, 3.0),
            egui::Align2::CENTER_TOP,
            format!("{x:.2}"),
            small.clone(),
            grey,
        );
    }
    let mut legend_x = rect.max.x - 12.0;
    for (name, color, points) in series.iter().rev() {
        let line: Vec<Pos2> = points
            .iter()
            .filter(|p| p.1.is_finite())
            .map(|&(x, y)| to_screen(x, y))
            .collect();
        painter.add(egui::Shape::line(line, Stroke::new(2.0, *color)));
        let galley = painter.layout_no_wrap((*name).to_owned(), small.clone(), *color);
        legend_x -= galley.size().x;
        painter.galley(Pos2::new(legend_x, rect.min.y + 6.0), galley, *color);
        legend_x -= 14.0;
    }
    let c = to_screen(cursor, 0.0).x;
    painter.line_segment(
        [Pos2::new(c, plot.min.y), Pos2::new(c, plot.max.y)],
        Stroke::new(1.0, Color32::from_gray(200)),
    );
}

/// A labelled number that tests can read: `"{name} = {value:.3e}"`.
pub fn number(ui: &mut egui::Ui, name: &str, value: f64) {
    ui.monospace(format!("{name} = {value:.3e}"));
}
