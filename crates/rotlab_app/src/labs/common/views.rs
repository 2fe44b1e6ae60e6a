//! Layout of the central area (columns, side by side, rows), one scene view per rect, and painter
//! overlays drawn on top of a view (paths, points, labels).

use egui::{Color32, Pos2, Rect, Stroke, Vec2};
use rotlab_core::DVec3;

use crate::palette;
use crate::scene::{self, OrbitCamera, SceneDesc};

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
    view_of(ui, id_salt, rect, camera, desc, (title, title_color), false).0
}

/// [`view`] with the scene's handles (the body, the axis and angle, the probe, the rings when
/// shown): what the user dragged this frame is in the [`scene::SceneOutput`].
pub fn view_with_handles(
    ui: &mut egui::Ui,
    id_salt: &str,
    rect: Rect,
    camera: &mut OrbitCamera,
    desc: &SceneDesc,
    title: &str,
    title_color: Color32,
) -> (Overlay, Option<scene::SceneOutput>) {
    view_of(ui, id_salt, rect, camera, desc, (title, title_color), true)
}

/// A view of a lab's own rotation that the user turns in place: its gimbal rings (in `conv`) and
/// the arcball are handles. A ring drag sets that ring's angle (the other two of the rotation's
/// Euler angles kept, Ctrl snaps to 5°) and a body drag turns the whole rotation. `handles` gets
/// the view's handles with `prefix` before each id (`A:ring:0`, `A:body`, …). Returns whether the
/// rotation changed.
#[expect(
    clippy::too_many_arguments,
    reason = "a view, its rotation and where its handles go"
)]
pub fn turnable_view(
    ui: &mut egui::Ui,
    prefix: &str,
    rect: Rect,
    camera: &mut OrbitCamera,
    rotation: &mut rotlab_core::Rotation,
    conv: rotlab_core::EulerConvention,
    title: (&str, Color32),
    handles: &mut Vec<(String, Pos2)>,
) -> bool {
    let desc = SceneDesc {
        show_axis_angle: false,
        show_ghost: false,
        ..SceneDesc::new(*rotation, conv)
    };
    let (_, output) = view_of(ui, prefix, rect, camera, &desc, title, true);
    let Some(output) = output else {
        return false;
    };
    handles.extend(
        output
            .handles
            .into_iter()
            .map(|(id, p)| (format!("{prefix}:{id}"), p)),
    );
    let before = *rotation;
    if let Some(turn) = output.turn {
        let shown = desc.euler_angles.map(f64::to_degrees);
        *rotation = super::from_degrees(conv, crate::ui::ring_turn_degrees(conv, shown, turn));
    }
    if let Some(body) = output.body {
        *rotation = body.rotation;
    }
    rotation.wxyz() != before.wxyz()
}

fn view_of(
    ui: &mut egui::Ui,
    id_salt: &str,
    rect: Rect,
    camera: &mut OrbitCamera,
    desc: &SceneDesc,
    (title, title_color): (&str, Color32),
    handles: bool,
) -> (Overlay, Option<scene::SceneOutput>) {
    let mut child = ui.new_child(
        egui::UiBuilder::new()
            .id_salt(id_salt)
            .max_rect(rect)
            .layout(egui::Layout::top_down(egui::Align::Min)),
    );
    // A view narrower than tall sees the body through the same vertical field of view, so it
    // would be cropped at the sides: move the eye back for it, and keep the shared camera's own
    // distance (orbiting in any view still turns them all).
    // The title, wrapped to the view's width, is reserved before the scene places its labels.
    let title = ui.painter().layout(
        title.to_owned(),
        egui::FontId::monospace(14.0),
        palette::on_theme(title_color, !ui.visuals().dark_mode),
        (rect.width() - 16.0).max(8.0),
    );
    let title_at = rect.left_top() + Vec2::new(8.0, 6.0);
    let title_rect = Rect::from_min_size(title_at, title.size());
    // And the bottom line, where a lab writes its first caption.
    let caption_line = Rect::from_min_max(
        rect.left_bottom() + Vec2::new(0.0, -6.0 - CAPTION_SIZE * 1.3),
        rect.right_bottom(),
    );
    scene::note_texts(ui.ctx(), rect, vec![title_rect, caption_line]);
    let fit = (1.0 / rect.aspect_ratio().max(0.1)).max(1.0);
    let mut view_camera = camera.clone();
    view_camera.distance *= fit;
    let output = if handles {
        Some(scene::show_with_handles(
            &mut child,
            &mut view_camera,
            desc,
            None,
        ))
    } else {
        scene::show(&mut child, &mut view_camera, desc);
        None
    };
    let overlay = Overlay::new(ui, rect, &view_camera);
    camera.yaw = view_camera.yaw;
    camera.pitch = view_camera.pitch;
    camera.distance = view_camera.distance / fit;
    overlay
        .painter
        .galley(title_at, title, Color32::PLACEHOLDER);
    (overlay, output)
}

/// The size of a caption's letters (points), and the smallest it is set to fit a narrow view.
const CAPTION_SIZE: f32 = 13.0;
const MIN_CAPTION_SIZE: f32 = 9.0;

/// Paints over a 3D view with the view's own camera projection, in colours made readable on the
/// page's theme ([`palette::on_theme`]).
pub struct Overlay {
    /// A painter clipped to the view.
    pub painter: egui::Painter,
    rect: Rect,
    /// The page (and so the scene) is in the light theme.
    light: bool,
    /// The view's camera (its matrices are recomputed per point: the type is the scene's own).
    camera: OrbitCamera,
    /// The rectangles of the texts already on the view (the scene's labels, the title, texts
    /// painted here): a new label moves beside them.
    texts: std::cell::RefCell<Vec<Rect>>,
}

impl Overlay {
    /// An overlay of `rect` seen by `camera`.
    #[must_use]
    pub fn new(ui: &egui::Ui, rect: Rect, camera: &OrbitCamera) -> Self {
        let texts = scene::take_texts(ui.ctx(), rect);
        Self {
            painter: ui.painter_at(rect),
            rect,
            light: !ui.visuals().dark_mode,
            camera: camera.clone(),
            texts: std::cell::RefCell::new(texts),
        }
    }

    /// A title at the top left, wrapped to the view's width; later texts keep clear of it.
    pub fn title(&self, text: &str, font: egui::FontId, color: Color32) {
        let color = self.ink(color);
        let galley = self.painter.layout(
            text.to_owned(),
            font,
            color,
            (self.rect.width() - 16.0).max(8.0),
        );
        let rect = Rect::from_min_size(self.rect.left_top() + Vec2::new(8.0, 6.0), galley.size());
        self.texts.borrow_mut().push(rect);
        self.painter.galley(rect.min, galley, color);
    }

    /// Paints `text` near the box `at` (where it would go) but clear of the texts already on the
    /// view and inside it.
    pub fn place_text(&self, at: Rect, text: &str, font: egui::FontId, color: Color32) {
        let galley = self.painter.layout_no_wrap(text.to_owned(), font, color);
        let size = galley.size();
        // Kept clear with a margin: brackets and descenders fill the whole line.
        let clear = size + Vec2::new(2.0, 4.0);
        let centre = {
            let mut texts = self.texts.borrow_mut();
            scene::label_placement::place_labels_among(
                &[(at.center(), clear)],
                self.rect,
                &mut texts,
            )[0]
            .0
        };
        self.painter.galley(centre - size / 2.0, galley, color);
    }

    /// `color` as it is drawn on this view's theme.
    #[must_use]
    pub fn ink(&self, color: Color32) -> Color32 {
        palette::on_theme(color, self.light)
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
        let color = self.ink(color);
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
            self.painter.circle_filled(s, radius, self.ink(color));
            self.painter.circle_stroke(
                s,
                radius,
                Stroke::new(1.0, self.ink(palette::LAB_MARK_OUTLINE)),
            );
        }
    }

    /// A ring around a world point: a handle the user can drag.
    pub fn handle_mark(&self, p: DVec3, color: Color32) {
        if let Some(s) = self.project(p) {
            self.painter
                .circle_stroke(s, 6.0, Stroke::new(1.5, self.ink(color)));
        }
    }

    /// An arrow from the origin to `p`, with a text at its tip.
    pub fn arrow(&self, from: DVec3, to: DVec3, color: Color32, width: f32, text: &str) {
        let color = self.ink(color);
        let (Some(a), Some(b)) = (self.project(from), self.project(to)) else {
            return;
        };
        self.painter.arrow(a, b - a, Stroke::new(width, color));
        if !text.is_empty() {
            let font = egui::FontId::proportional(14.0);
            let at = self.text_box(b + Vec2::new(6.0, -6.0), text, &font);
            self.place_text(at, text, font, color);
        }
    }

    /// A text beside a world point.
    pub fn label(&self, p: DVec3, text: &str, color: Color32) {
        let color = self.ink(color);
        if let Some(s) = self.project(p) {
            let font = egui::FontId::monospace(13.0);
            let at = self.text_box(s + Vec2::new(7.0, -7.0), text, &font);
            self.place_text(at, text, font, color);
        }
    }

    /// The box of `text` in `font` whose bottom left corner is `corner`.
    fn text_box(&self, corner: Pos2, text: &str, font: &egui::FontId) -> Rect {
        let size = self
            .painter
            .layout_no_wrap(text.to_owned(), font.clone(), Color32::PLACEHOLDER)
            .size();
        Rect::from_min_size(corner - Vec2::new(0.0, size.y), size)
    }

    /// A text line at the bottom left of the view (`line` 0 is the lowest).
    /// A caption wider than the view is set smaller (down to [`MIN_CAPTION_SIZE`]) and then wrapped.
    pub fn caption(&self, line: usize, text: &str, color: Color32) {
        let color = self.ink(color);
        let room = (self.rect.width() - 16.0).max(8.0);
        let full = self
            .painter
            .layout_no_wrap(
                text.to_owned(),
                egui::FontId::monospace(CAPTION_SIZE),
                color,
            )
            .size()
            .x;
        let size = (CAPTION_SIZE * room / full.max(1.0)).clamp(MIN_CAPTION_SIZE, CAPTION_SIZE);
        let galley =
            self.painter
                .layout(text.to_owned(), egui::FontId::monospace(size), color, room);
        let corner = self.rect.left_bottom() + Vec2::new(8.0, -6.0 - 18.0 * line as f32);
        let rect = Rect::from_min_size(corner - Vec2::new(0.0, galley.size().y), galley.size());
        self.texts.borrow_mut().push(rect);
        self.painter.galley(rect.min, galley, color);
    }
}
