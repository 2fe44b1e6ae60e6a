//! The 3D scene: a wgpu renderer drawn through an `egui_wgpu` paint callback.
//!
//! Contract with the rest of the app (owned by the scene module):
//! - [`init`] creates the GPU resources once and stores them in `egui_wgpu`'s `CallbackResources`.
//! - [`SceneDesc`] is plain data derived from the app state each frame.
//! - [`show`] allocates the available rect, handles orbit input on it and adds the paint callback.
//!
//! World frame: right-handed, z up; the camera orbits the origin. The scene is rendered offscreen
//! with 4× MSAA (none on a software rasteriser, see [`Msaa::Auto`]) and depth, then copied into
//! egui's pass (see `gpu`); text labels are painted by egui on top, projected with the same
//! camera matrices.
//!
//! Layout: `content` (what is drawn, pure), `mesh` (shapes), `obj` (model reader), `camera`
//! (orbit maths), `label_placement` (where the labels go), `gpu` (wgpu only), `bridge` (the
//! `egui_wgpu` callback). Colours come from [`crate::palette`].

mod bridge;
mod camera;
mod content;
mod gpu;
mod grab;
mod handles;
pub mod label_placement;
mod mesh;
mod obj;

use std::sync::Arc;

use eframe::egui_wgpu;
use rotlab_core::conventions::Reading;
use rotlab_core::{DVec3, EulerConvention, Frame, Rotation};

use crate::palette;

/// The aircraft model (body frame: x forward, y left wing, z up), see `assets/aircraft.obj`.
const AIRCRAFT_OBJ: &str = include_str!("../../../../assets/aircraft.obj");
/// Its materials (sRGB `Kd` colours).
const AIRCRAFT_MTL: &str = include_str!("../../../../assets/aircraft.mtl");

pub use crate::palette::ANGLE_COLORS;

/// How the page looks, which the scene follows: the light or the dark theme, and the usual or the
/// colour-blind-safe colours ([`palette::is_safe`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Look {
    /// The light theme.
    pub light: bool,
    /// The colour-blind-safe colours.
    pub safe: bool,
}

impl Look {
    /// The look of the page `ui` is in.
    #[must_use]
    pub fn of(ui: &egui::Ui) -> Self {
        Self {
            light: !ui.visuals().dark_mode,
            safe: palette::is_safe(ui.ctx()),
        }
    }
}

/// Everything the scene needs to draw one frame. Plain data, derived from the app state.
#[derive(Clone, Debug)]
#[expect(
    clippy::struct_excessive_bools,
    reason = "independent switches of what is drawn and grabbed, plain data"
)]
pub struct SceneDesc {
    /// Orientation of the body (active rotation, body to world).
    pub world_from_body: Rotation,
    /// The Euler convention the gimbal rings are built for.
    pub convention: EulerConvention,
    /// The Euler angles shown in the panel (radians), possibly the user's own numbers mid-drag.
    pub euler_angles: [f64; 3],
    /// Radians from the nearest gimbal lock (from the core's gimbal report).
    pub gimbal_margin: f64,
    /// Draw the gimbal rings.
    pub show_gimbal: bool,
    /// Draw the rotation axis and the arc of the rotation angle.
    pub show_axis_angle: bool,
    /// Draw a faint ghost of the unrotated body.
    pub show_ghost: bool,
    /// An optional probe vector v (world coordinates); the scene draws v, T(v) and the arc between.
    pub probe: Option<DVec3>,
    /// Vector tips a lab lets the user drag over their spheres (handles `pair:0`, `pair:1`, …, in
    /// this order); the lab draws them, the scene only picks them.
    pub points: Vec<DVec3>,
    /// The body is a handle (the arcball); off where the body shows a result, not an input.
    pub grab_body: bool,
    /// Whose world axes are drawn and labelled (along that system's x, y, z; the body does not
    /// move).
    pub frame: Frame,
    /// Active: the body turns. Passive: the body (the vector) stays and the frame axes turn.
    pub reading: Reading,
    /// Label the rotation angle in the notes' notation: 2α in radians (the quaternion's
    /// half-angle is the notes' α), instead of rotlab's θ in degrees (`&notation=notes`).
    pub notes_notation: bool,
}

impl SceneDesc {
    /// A description with the default overlays (gimbal, axis-angle and ghost shown, no probe, the
    /// body a handle, no point handles);
    /// the Euler angles and the gimbal margin come from `world_from_body.to_euler(convention)`.
    #[must_use]
    pub fn new(world_from_body: Rotation, convention: EulerConvention) -> Self {
        let euler = world_from_body.to_euler(convention);
        Self {
            world_from_body,
            convention,
            euler_angles: euler.angles,
            gimbal_margin: euler.gimbal.margin,
            show_gimbal: true,
            show_axis_angle: true,
            show_ghost: true,
            probe: None,
            points: Vec::new(),
            grab_body: true,
            frame: Frame::Ros,
            reading: Reading::Active,
            notes_notation: false,
        }
    }
}

/// Orbit camera around the origin. Angles in radians.
#[derive(Clone, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Rotation about the world z axis (z is up).
    pub yaw: f32,
    /// Elevation above the x-y plane.
    pub pitch: f32,
    /// Distance from the origin.
    pub distance: f32,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            yaw: 0.6,
            pitch: 0.45,
            distance: 7.5,
        }
    }
}

pub use gpu::{Msaa, is_software};
pub use grab::{BodyTurn, RingTurn, SceneOutput, show_with_handles};

/// Creates the GPU resources once (a second call does nothing) with [`Msaa::Auto`]; returns the
/// scene's samples per pixel.
#[must_use = "the sample count is reported in rotlab.state()"]
pub fn init(render_state: &egui_wgpu::RenderState) -> u32 {
    bridge::init(render_state, Msaa::Auto)
}

/// [`init`] with an explicit sample count.
#[must_use = "the sample count is reported in rotlab.state()"]
pub fn init_with(render_state: &egui_wgpu::RenderState, msaa: Msaa) -> u32 {
    bridge::init(render_state, msaa)
}

/// How many times the scene was drawn into its offscreen picture so far. A frame whose camera,
/// geometry and size are those of the picture already there (a hover or an edit elsewhere in the
/// panel) reuses it and does not count.
#[must_use]
pub fn passes_drawn(render_state: &egui_wgpu::RenderState) -> u64 {
    bridge::passes_drawn(render_state)
}

/// Fills the whole window with `color` (opaque), behind everything egui paints this frame; call
/// it first in a frame, and give the panels frames without a fill ([`unfilled`]).
///
/// The fill is drawn by the scene renderer's flat pipeline instead of egui's: the same pixels,
/// but on a software rasteriser egui's shader makes a full-window fill some 40× dearer (see
/// `Backdrop` in `gpu/backdrop.rs`). Needs [`init`]; without a renderer nothing is drawn.
pub fn paint_backdrop(ctx: &egui::Context, color: egui::Color32) {
    let srgb = color.to_opaque().to_array().map(|c| f32::from(c) / 255.0);
    let rect = ctx.content_rect();
    ctx.layer_painter(egui::LayerId::background())
        .add(egui_wgpu::Callback::new_paint_callback(
            rect,
            bridge::BackdropCallback {
                srgb: [srgb[0], srgb[1], srgb[2]],
            },
        ));
}

/// `frame` without its fill (margins and stroke kept): for panels over [`paint_backdrop`].
pub fn unfilled(frame: egui::Frame) -> egui::Frame {
    frame.fill(egui::Color32::TRANSPARENT)
}

/// Runs `add_contents` in a scope that tells egui its background is the backdrop (the panel
/// fill) without painting it. egui's scroll areas fade their edges into the background colour of
/// the frames around them; in an [`unfilled`] panel they would otherwise find none and not fade.
pub fn over_backdrop<R>(ui: &mut egui::Ui, add_contents: impl FnOnce(&mut egui::Ui) -> R) -> R {
    let backdrop = egui::Frame::NONE.fill(ui.visuals().panel_fill);
    let info = egui::UiStackInfo::new(egui::UiKind::Frame).with_frame(backdrop);
    ui.scope_builder(egui::UiBuilder::new().ui_stack_info(info), add_contents)
        .inner
}

/// Radians of orbit per point of drag.
pub(super) const ORBIT_SENSITIVITY: f32 = 0.008;
/// Zoom factor per point of (smooth) scroll.
const SCROLL_ZOOM: f32 = 0.0015;
/// Size of the axis labels (points).
const LABEL_SIZE: f32 = 20.0;

/// Shows the scene in the remaining space of `ui`, with orbit input, and returns the response.
///
/// Drag orbits, the wheel or a pinch zooms, a double-click resets the camera. Nothing here asks
/// for a repaint: egui repaints on input, and an idle scene is not redrawn.
pub fn show(ui: &mut egui::Ui, camera: &mut OrbitCamera, desc: &SceneDesc) -> egui::Response {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
    if response.double_clicked() {
        *camera = OrbitCamera::default();
    } else if response.dragged() {
        let drag = response.drag_delta();
        camera.orbit(drag.x, drag.y, ORBIT_SENSITIVITY);
    }
    paint(ui, &response, camera, desc);
    if response.hovered() {
        ui.ctx().set_cursor_icon(if response.dragged() {
            egui::CursorIcon::Grabbing
        } else {
            egui::CursorIcon::Grab
        });
    }
    response
}

/// The scene's paint callback and labels, and its accessible name and cursor.
/// (Zooms on the wheel or a pinch first.)
pub(super) fn paint(
    ui: &egui::Ui,
    response: &egui::Response,
    camera: &mut OrbitCamera,
    desc: &SceneDesc,
) {
    let rect = response.rect;
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, "3D scene"));
    if response.hovered() {
        let (pinch, scroll) = ui.input(|i| (i.zoom_delta(), i.smooth_scroll_delta.y));
        if (pinch - 1.0).abs() > f32::EPSILON || scroll.abs() > f32::EPSILON {
            camera.zoom(pinch * (scroll * SCROLL_ZOOM).exp());
        }
    }

    // The theme of the page reaches the scene: its background, grid, world axes, label halos.
    let look = Look::of(ui);
    let built = built_for(ui.ctx(), response.id, desc, look);
    let painter = ui.painter_at(rect);
    painter.add(egui_wgpu::Callback::new_paint_callback(
        rect,
        bridge::SceneCallback {
            rect,
            geometry: Arc::clone(&built.geometry),
            camera: camera.clone(),
            view_id: response.id.value(),
            pass_nr: ui.ctx().cumulative_pass_nr(),
        },
    ));
    paint_labels(&painter, rect, camera, &built.labels, look.light);
}

/// The meshes and labels of one [`SceneDesc`], kept (per scene widget) while the description
/// stays the same: orbiting or zooming only changes the camera, so it neither rebuilds the meshes
/// nor uploads them again (the renderer skips the upload for the same `Arc`). A new description
/// builds from the last one, reusing every mesh it does not change (see `content::build`).
#[derive(Clone)]
struct Built {
    /// The description they were built for, bit for bit (see [`same_desc`]), and the look.
    desc: SceneDesc,
    look: Look,
    geometry: Arc<content::SceneGeometry>,
    labels: Arc<Vec<content::Label>>,
}

/// The cached build for `desc` in widget `id`'s memory, rebuilt when `desc` changed.
fn built_for(ctx: &egui::Context, id: egui::Id, desc: &SceneDesc, look: Look) -> Built {
    let previous = ctx.data(|d| d.get_temp::<Built>(id));
    if let Some(built) = previous.as_ref()
        && built.look == look
        && same_desc(&built.desc, desc)
    {
        return built.clone();
    }
    let (geometry, labels) = content::build(desc, previous.as_ref().map(|b| &*b.geometry), look);
    let built = Built {
        desc: desc.clone(),
        look,
        geometry: Arc::new(geometry),
        labels: Arc::new(labels),
    };
    ctx.data_mut(|d| d.insert_temp(id, built.clone()));
    built
}

/// Bit-for-bit equality of two descriptions (the quaternion's sign included, unlike
/// `Rotation`'s `==`, which calls q and −q equal). Destructured, so a new field cannot be missed.
fn same_desc(a: &SceneDesc, b: &SceneDesc) -> bool {
    let key = |d: &SceneDesc| {
        let SceneDesc {
            world_from_body,
            convention,
            euler_angles: [a0, a1, a2],
            gimbal_margin,
            show_gimbal,
            show_axis_angle,
            show_ghost,
            probe,
            // Handles only: the scene does not draw them.
            points: _,
            grab_body: _,
            frame,
            reading,
            notes_notation,
        } = d;
        let q = world_from_body.quat();
        (
            [q.w, q.x, q.y, q.z, *a0, *a1, *a2, *gimbal_margin].map(f64::to_bits),
            probe.map(|v| v.to_array().map(f64::to_bits)),
            *convention,
            [*show_gimbal, *show_axis_angle, *show_ghost, *notes_notation],
            (*frame, *reading),
        )
    };
    key(a) == key(b)
}

/// Paints the axis letters and angle labels over the scene, at their projected points. In a
/// small scene (a phone) they are drawn smaller, and a label that would cover one already drawn
/// (or the view's title) moves beside it, or is left out where there is no room (see [`label_placement::place_labels_among`]), so near gimbal lock, where rings and axes crowd
/// together, every label stays readable.
fn paint_labels(
    painter: &egui::Painter,
    rect: egui::Rect,
    camera: &OrbitCamera,
    labels: &[content::Label],
    light: bool,
) {
    let shadow = palette::SceneTheme::of(light).label_shadow;
    let matrices = camera.matrices(rect.aspect_ratio());
    let size = LABEL_SIZE * (rect.size().min_elem() / LABEL_FULL_SIZE_SCENE).clamp(0.7, 1.0);
    let font = egui::FontId::proportional(size);
    let mut shown = Vec::new();
    let mut anchors = Vec::new();
    for label in labels {
        let Some(uv) = matrices.project(label.world) else {
            continue;
        };
        // Darker on the light theme's pale ground, the same hue.
        let color = palette::on_theme(palette::color32_from_hex(label.color), light);
        let galley = painter.layout_no_wrap(label.text.clone(), font.clone(), color);
        anchors.push((
            rect.min + egui::vec2(uv.x * rect.width(), uv.y * rect.height()),
            galley.size(),
        ));
        shown.push((galley, color));
    }
    // Around what the view reserved (its title), and left for what it paints over the scene.
    let ctx = painter.ctx();
    let mut placed = take_texts(ctx, rect);
    // Inside what is seen of the scene: a central panel clips its margin off the scene's rect.
    let seen = rect.intersect(painter.clip_rect());
    let centres = label_placement::place_labels_among(&anchors, seen, &mut placed);
    note_texts(ctx, rect, placed);
    // A label with no free spot (a crowded small view: a phone's interp views) is left out
    // rather than printed over another; the panel shows every angle.
    for ((galley, color), (centre, free)) in shown.into_iter().zip(centres) {
        if !free {
            continue;
        }
        let min = centre - galley.size() / 2.0;
        painter.galley_with_override_text_color(min + egui::vec2(1.0, 1.0), galley.clone(), shadow);
        painter.galley(min, galley, color);
    }
}

/// Where the texts of a scene drawn in `rect` are noted for one frame: what the view reserves
/// before the scene's labels are placed (a title), then the labels' own rectangles, for the
/// view's overlay texts to keep clear of (see [`label_placement::place_labels_among`]).
fn texts_id(rect: egui::Rect) -> egui::Id {
    // In whole points: egui rounds a child's rectangle to the pixel grid.
    let r = rect.round();
    egui::Id::unique("scene texts").with([r.min.x, r.min.y, r.max.x, r.max.y].map(f32::to_bits))
}

/// Notes `texts` (rectangles) as on the scene in `rect` in this pass, for one frame.
pub fn note_texts(ctx: &egui::Context, rect: egui::Rect, texts: Vec<egui::Rect>) {
    let pass = ctx.cumulative_pass_nr();
    ctx.data_mut(|d| d.insert_temp(texts_id(rect), (pass, texts)));
}

/// The texts noted on the scene in `rect` in this pass, taken (an earlier pass's are stale).
#[must_use]
pub fn take_texts(ctx: &egui::Context, rect: egui::Rect) -> Vec<egui::Rect> {
    let pass = ctx.cumulative_pass_nr();
    ctx.data_mut(|d| d.remove_temp::<(u64, Vec<egui::Rect>)>(texts_id(rect)))
        .filter(|(noted, _)| *noted == pass)
        .map(|(_, texts)| texts)
        .unwrap_or_default()
}

/// The side of a scene (points) from which labels are drawn at full size.
const LABEL_FULL_SIZE_SCENE: f32 = 420.0;

#[cfg(test)]
mod tests {
    use super::*;
    use rotlab_core::Axis;

    #[test]
    fn an_unchanged_description_reuses_its_meshes_and_any_change_rebuilds_them() {
        let ctx = egui::Context::default();
        let id = egui::Id::unique("scene");
        let desc = SceneDesc::new(
            Rotation::elementary(Axis::Z, 0.7),
            EulerConvention::NOTES_XYZ,
        );
        let first = built_for(&ctx, id, &desc, Look::default());
        let again = built_for(&ctx, id, &desc.clone(), Look::default());
        assert!(Arc::ptr_eq(&first.geometry, &again.geometry));
        assert!(Arc::ptr_eq(&first.labels, &again.labels));

        let mut no_ghost = desc.clone();
        no_ghost.show_ghost = false;
        let rebuilt = built_for(&ctx, id, &no_ghost, Look::default());
        assert!(!Arc::ptr_eq(&first.geometry, &rebuilt.geometry));
        assert!(
            rebuilt
                .geometry
                .in_pass(content::Pass::Ghost)
                .next()
                .is_none()
        );

        // −q is the same rotation, but not the same bits: the cache does not guess.
        let mut flipped = no_ghost.clone();
        flipped.world_from_body = no_ghost.world_from_body.negated();
        let flipped_built = built_for(&ctx, id, &flipped, Look::default());
        assert!(!Arc::ptr_eq(&rebuilt.geometry, &flipped_built.geometry));

        // Another scene widget has its own entry.
        let other = built_for(
            &ctx,
            egui::Id::unique("other scene"),
            &flipped,
            Look::default(),
        );
        assert!(!Arc::ptr_eq(&other.geometry, &flipped_built.geometry));
    }
}
