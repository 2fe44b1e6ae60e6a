//! The side panel: the one rotation as Euler angles, a quaternion, a matrix, an axis and angle, a
//! rotation vector, plus a paste box and "copy as". Every view is editable.
//!
//! Views read a [`Snapshot`] derived from the state and push [`Edit`]s into the frame's queue;
//! they never change the state themselves. A change made by dragging or typing carries the
//! widget's [`Gesture`], so one drag or one typed entry is one undo entry. The Euler angles a user
//! sets are kept by the state itself; the other views being edited keep the user's own numbers
//! in [`PanelState`] for as long as the rotation is the one those numbers produced; any other
//! change (another view, undo, the URL, the JS API) drops them and the view follows the state.

mod axis_angle;
mod copy;
mod euler;
pub mod glossary;
mod matrix;
mod paste;
mod quaternion;
mod scene_edits;
mod worlds;

pub use copy::{CopyFormat, copy_formats};
pub use euler::convention_choice_label;
pub use scene_edits::{in_range, ring_turn_degrees, scene_edits};
pub use worlds::FRAME_NAME;

use egui::{Color32, RichText, TextStyle};
use rotlab_core::Rotation;

use crate::state::{
    AppState, Edit, Edits, EmbedMode, Gesture, Notation, PanelView, Snapshot, Target,
};

/// Transient state of the views: the numbers of the view being edited and the notices they show.
#[derive(Debug, Default)]
#[expect(
    clippy::struct_excessive_bools,
    reason = "independent switches and flags of the views, plain data"
)]
pub struct PanelState {
    matrix: Option<Held<[[f64; 3]; 3]>>,
    quaternion: Option<Held<[f64; 4]>>,
    axis_angle: Option<Held<([f64; 3], f64)>>,
    rotation_vector: Option<Held<[f64; 3]>>,
    /// Show angles in radians instead of degrees.
    radians: bool,
    /// The Euler view also shows the other triple of the same rotation.
    other_solution: bool,
    /// The notation of the last frame; a change of notation sets the unit (the notes: radians).
    notation: Notation,
    paste: paste::PasteState,
    /// Quaternions shown scalar last (x, y, z, w) in the quaternion and world views.
    scalar_last: bool,
    /// The "copy as" target copied last, and when (seconds of egui time): "Copied" beside it.
    copied: Option<(&'static str, f64)>,
    /// One notice per view, shown while the rotation is still the one it is about.
    notices: Vec<(View, Notice)>,
    /// The body is being turned by hand in the scene (the Euler view then says what happens to
    /// the angles near the lock).
    body_dragging: bool,
}

impl PanelState {
    /// Tells the panel whether the body is being turned by hand in the scene.
    pub fn set_body_dragging(&mut self, dragging: bool) {
        self.body_dragging = dragging;
    }

    fn notice(&self, view: View) -> Option<&Notice> {
        self.notices
            .iter()
            .find(|(v, _)| *v == view)
            .map(|(_, n)| n)
    }

    fn set_notice(&mut self, view: View, notice: Notice) {
        self.notices.retain(|(v, _)| *v != view);
        self.notices.push((view, notice));
    }

    /// Forgets every number and notice that is about another rotation than the current one.
    fn drop_stale(&mut self, snapshot: &Snapshot) {
        let q = snapshot.quaternion;
        drop_if_stale(&mut self.matrix, q);
        drop_if_stale(&mut self.quaternion, q);
        drop_if_stale(&mut self.axis_angle, q);
        drop_if_stale(&mut self.rotation_vector, q);
        self.notices.retain(|(_, n)| n.rotation == q);
    }
}

fn drop_if_stale<T>(held: &mut Option<Held<T>>, q: [f64; 4]) {
    if held.as_ref().is_some_and(|h| h.rotation != q) {
        *held = None;
    }
}

/// The user's own numbers in a view, and the rotation (stored quaternion) they were made for.
#[derive(Clone, Copy, Debug)]
struct Held<T> {
    values: T,
    rotation: [f64; 4],
}

/// The views that can show a notice.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum View {
    Matrix,
    Quaternion,
    AxisAngle,
    RotationVector,
    Paste,
    Copy,
}

/// A sentence shown at a view while the rotation is `rotation`.
#[derive(Clone, Debug)]
struct Notice {
    text: String,
    kind: NoticeKind,
    rotation: [f64; 4],
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum NoticeKind {
    Info,
    Error,
}

impl Notice {
    fn info(text: impl Into<String>, rotation: [f64; 4]) -> Self {
        Self {
            text: text.into(),
            kind: NoticeKind::Info,
            rotation,
        }
    }

    fn error(text: impl Into<String>, rotation: [f64; 4]) -> Self {
        Self {
            text: text.into(),
            kind: NoticeKind::Error,
            rotation,
        }
    }

    fn show(&self, ui: &mut egui::Ui) {
        match self.kind {
            NoticeKind::Info => ui.label(RichText::new(&self.text).italics()),
            NoticeKind::Error => ui.colored_label(ui.visuals().error_fg_color, &self.text),
        };
    }
}

/// Shows the panel for `snapshot` and pushes the edits the user made this frame.
pub fn panel(
    ui: &mut egui::Ui,
    state: &AppState,
    snapshot: &Snapshot,
    panel: &mut PanelState,
    edits: &mut Edits,
) {
    panel.drop_stale(snapshot);
    if panel.notation != state.notation() {
        panel.notation = state.notation();
        panel.radians = panel.notation == Notation::Notes;
    }
    readable_text(ui);
    let rotation = state.world_from_body();

    let only = match state.embed() {
        Some(EmbedMode::Matrix) => Some(Section::Matrix),
        Some(EmbedMode::Euler) => Some(Section::Euler),
        Some(EmbedMode::Quaternion) => Some(Section::Quaternion),
        Some(EmbedMode::SceneOnly) | None => None,
    };
    if let Some(section) = only {
        section.show(ui, rotation, snapshot, panel, edits);
        return;
    }

    glossary::text(
        ui,
        "One rotation, every way. Active, right-handed, acting on column vectors: v' = R v. \
         Edit any view; the others follow.",
        glossary::plain,
    );
    for section in Section::ALL
        .into_iter()
        .filter(|s| state.views().contains(s.view()))
    {
        egui::CollapsingHeader::new(section.title())
            .default_open(true)
            .show(ui, |ui| {
                show_unless_hidden(ui, section, |ui| {
                    section.show(ui, rotation, snapshot, panel, edits);
                });
            });
    }
}

/// Shows a section's body, or, when it lies wholly outside the visible part of the scroll area
/// and no widget has keyboard focus, only reserves the height it had when last shown.
///
/// Laying out the views nobody can see is most of a frame's panel time (an orbit drag redraws
/// the panel every frame); a reserved height keeps the scroll bar and everything below in
/// place. The height is re-measured whenever the section is shown, i.e. as soon as it is
/// scrolled into view. With a focused widget everything is shown, so Tab can move focus into
/// any section (egui drops the focus of a widget it does not see).
fn show_unless_hidden(ui: &mut egui::Ui, section: Section, body: impl FnOnce(&mut egui::Ui)) {
    let id = ui.scope_id().with(("section height", section.title()));
    let width = ui.available_width();
    let known: Option<(f32, f32)> = ui.data(|d| d.get_temp(id));
    let top = ui.cursor().top();
    let visible = ui.clip_rect();
    if let Some((height, for_width)) = known
        && for_width == width
        && ui.memory(|m| m.focused().is_none())
        && (top > visible.bottom() || top + height < visible.top())
    {
        ui.allocate_space(egui::vec2(width, height));
        return;
    }
    body(ui);
    let height = ui.min_rect().bottom() - top;
    ui.data_mut(|d| d.insert_temp(id, (height, width)));
}

/// The panel's sections, top to bottom.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Section {
    World,
    Euler,
    Quaternion,
    Matrix,
    AxisAngle,
    RotationVector,
    Paste,
    Copy,
}

impl Section {
    const ALL: [Section; 8] = [
        Section::Euler,
        Section::Quaternion,
        Section::Matrix,
        Section::AxisAngle,
        Section::RotationVector,
        Section::Paste,
        Section::Copy,
        Section::World,
    ];

    /// The lecturer's switch for this section (`&views=…`).
    fn view(self) -> PanelView {
        match self {
            Section::World => PanelView::World,
            Section::Euler => PanelView::Euler,
            Section::Quaternion => PanelView::Quaternion,
            Section::Matrix => PanelView::Matrix,
            Section::AxisAngle => PanelView::AxisAngle,
            Section::RotationVector => PanelView::RotationVector,
            Section::Paste => PanelView::Paste,
            Section::Copy => PanelView::Copy,
        }
    }

    fn title(self) -> &'static str {
        match self {
            Section::World => "World: frame, reading, quaternion",
            Section::Euler => "Euler angles",
            Section::Quaternion => "Quaternion",
            Section::Matrix => "Rotation matrix",
            Section::AxisAngle => "Axis and angle",
            Section::RotationVector => "Rotation vector",
            Section::Paste => "Paste",
            Section::Copy => "Copy as",
        }
    }

    fn show(
        self,
        ui: &mut egui::Ui,
        rotation: Rotation,
        snapshot: &Snapshot,
        panel: &mut PanelState,
        edits: &mut Edits,
    ) {
        match self {
            Section::World => {
                edits.extend(worlds::show_worlds(ui, rotation, snapshot.worlds, panel));
            }
            Section::Euler => euler::show(ui, snapshot, panel, edits),
            Section::Quaternion => edits.extend(quaternion::show(ui, rotation, snapshot, panel)),
            Section::Matrix => edits.extend(matrix::show(ui, snapshot, panel)),
            Section::AxisAngle => edits.extend(axis_angle::show_axis_angle(ui, snapshot, panel)),
            Section::RotationVector => {
                edits.extend(axis_angle::show_rotation_vector(ui, rotation, panel));
            }
            Section::Paste => edits.extend(paste::show(ui, snapshot, panel)),
            Section::Copy => copy::show(ui, rotation, snapshot, panel),
        }
    }
}

/// Text large enough for a projector and a phone, wrapped rather than clipped. Only raises sizes,
/// so lecture mode's zoom still adds to it.
fn readable_text(ui: &mut egui::Ui) {
    let style = ui.style_mut();
    for (text_style, size) in [
        (TextStyle::Body, 15.0),
        (TextStyle::Button, 15.0),
        (TextStyle::Monospace, 14.0),
        (TextStyle::Small, 12.0),
        (TextStyle::Heading, 19.0),
    ] {
        if let Some(font) = style.text_styles.get_mut(&text_style) {
            font.size = font.size.max(size);
        }
    }
    style.wrap_mode = Some(egui::TextWrapMode::Wrap);
    style.spacing.item_spacing.y = style.spacing.item_spacing.y.max(5.0);
}

/// A number with `decimals` decimals, without a sign on zero (`-0.000000` reads as a bug).
#[must_use]
pub fn fixed(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    if text.starts_with('-') && text[1..].chars().all(|c| c == '0' || c == '.') {
        text[1..].to_owned()
    } else {
        text
    }
}

/// How a numeric field is named for assistive technology (and the tests).
#[derive(Clone, Copy)]
enum FieldName<'a> {
    /// By the visible label with this id, next to the field.
    LabelledBy(egui::Id),
    /// By this name; `prefix` is shown inside the field.
    Named { name: &'a str, prefix: &'a str },
}

/// The gesture a change of the widget behind `response` belongs to: one press-and-drag, or one
/// stretch of keyboard focus (typing until Enter or blur, arrow keys), however many frames it
/// lasts. `None` when the widget is neither pressed nor focused (a change from assistive
/// technology): that change is an undo entry of its own.
///
/// Call it every frame the widget is shown: a gesture not seen in the previous pass has ended.
fn gesture(ui: &egui::Ui, response: &egui::Response) -> Option<Gesture> {
    let pressed = response.is_pointer_button_down_on() || response.dragged();
    let kind: u8 = if pressed {
        1
    } else if response.has_focus() {
        2
    } else {
        return None;
    };
    let pass = ui.ctx().cumulative_pass_nr();
    let key = response.id.with("rotlab gesture");
    ui.data_mut(|d| {
        let gesture = match d.get_temp::<(u8, Gesture, u64)>(key) {
            Some((k, g, last)) if k == kind && last + 1 >= pass => g,
            _ => Gesture::new(response.id, pass),
        };
        d.insert_temp(key, (kind, gesture, pass));
        Some(gesture)
    })
}

/// `edit` as a step of `gesture`, when it sets the rotation and was made during one.
fn in_gesture(edit: Edit, gesture: Option<Gesture>) -> Edit {
    match (edit, gesture) {
        (Edit::Rotation(r), Some(g)) => Edit::Gesture(g, Target::Rotation(r)),
        (Edit::Euler(given), Some(g)) => Edit::Gesture(g, Target::Euler(given)),
        (edit, _) => edit,
    }
}

/// The edit that sets `target`: a step of `gesture`, or an edit of its own.
fn edit_to(target: Target, gesture: Option<Gesture>) -> Edit {
    match (gesture, target) {
        (Some(g), target) => Edit::Gesture(g, target),
        (None, Target::Rotation(r)) => Edit::Rotation(r),
        (None, Target::Euler(given)) => Edit::Euler(given),
    }
}

/// A numeric field showing `decimals` decimals; returns whether the user changed `value`,
/// whether it is being edited, and the gesture of the change.
fn number_field(
    ui: &mut egui::Ui,
    value: &mut f64,
    name: FieldName<'_>,
    decimals: usize,
    speed: f64,
    suffix: &str,
) -> (bool, bool, Option<Gesture>) {
    let before = *value;
    let mut drag = egui::DragValue::new(value)
        .speed(speed)
        .custom_formatter(move |v, _| fixed(v, decimals))
        .suffix(suffix.to_owned());
    if let FieldName::Named { prefix, .. } = name {
        drag = drag.prefix(prefix.to_owned());
    }
    let response = ui.add(drag);
    let response = match name {
        FieldName::LabelledBy(id) => response.labelled_by(id),
        FieldName::Named { name, .. } => response.accessible_name(name),
    };
    let gesture = gesture(ui, &response);
    (
        response.changed() && *value != before,
        response.dragged() || response.has_focus(),
        gesture,
    )
}

/// Rows of cells `spacing` apart, laid out as an `egui::Grid` of equal-width cells lays them out,
/// but in one pass: a new `Grid` spends its first frame invisible, measuring, and makes egui lay
/// out the whole frame twice (for the page's first frame, that is tens of milliseconds more
/// before anything appears). `add_row` is called once per row, inside a horizontal layout.
fn rows(
    ui: &mut egui::Ui,
    count: usize,
    spacing: egui::Vec2,
    mut add_row: impl FnMut(&mut egui::Ui, usize),
) {
    ui.scope(|ui| {
        ui.spacing_mut().item_spacing = spacing;
        for i in 0..count {
            ui.horizontal(|ui| add_row(ui, i));
        }
    });
}

/// A label in a cell at least as wide as egui's interactive widgets (a grid's narrowest column),
/// so the fields after it line up from row to row.
fn label_cell(ui: &mut egui::Ui, text: RichText) -> egui::Response {
    let width = ui.spacing().interact_size.x;
    ui.allocate_ui_with_layout(
        egui::vec2(width, ui.spacing().interact_size.y),
        egui::Layout::left_to_right(egui::Align::Center),
        |ui| {
            ui.set_min_width(width);
            ui.label(text)
        },
    )
    .inner
}

/// Colours of the body axes x, y, z as the scene draws them, darker on a light background.
fn axis_colour(ui: &egui::Ui, i: usize) -> Color32 {
    let dark = ui.visuals().dark_mode;
    if crate::palette::is_safe(ui.ctx()) {
        let c = crate::palette::color32_from_hex(crate::palette::SAFE_HEX[i.min(2)]);
        return crate::palette::on_theme(c, !dark);
    }
    let colours = if dark {
        crate::palette::AXIS
    } else {
        crate::palette::AXIS_ON_LIGHT
    };
    colours[i.min(2)]
}

/// Three numbers as `(a, b, c)` with `decimals` decimals.
fn triple(v: [f64; 3], decimals: usize) -> String {
    format!(
        "({}, {}, {})",
        fixed(v[0], decimals),
        fixed(v[1], decimals),
        fixed(v[2], decimals)
    )
}

/// An angle given in degrees, written in the unit the user chose.
fn angle_text(degrees: f64, radians: bool, decimals: usize) -> String {
    if radians {
        format!("{} rad", fixed(degrees.to_radians(), decimals))
    } else {
        format!("{}°", fixed(degrees, decimals))
    }
}

/// The line under a view's heading that says how to read it.
fn caption(ui: &mut egui::Ui, text: &str) {
    glossary::text(ui, text, glossary::weak);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Egui passes of the page's first frame showing the panel for `fragment` in a tall window
    /// (every view on screen).
    fn first_frame_passes(fragment: &str) -> usize {
        let mut state = AppState::default();
        state.apply_fragment(fragment).expect("a valid fragment");
        let snapshot = state.snapshot();
        let mut panel_state = PanelState::default();
        let ctx = egui::Context::default();
        crate::fonts::install(&ctx);
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::vec2(400.0, 3000.0),
            )),
            ..egui::RawInput::default()
        };
        let mut output = ctx.run_ui(input, |ui| {
            panel(
                ui,
                &state,
                &snapshot,
                &mut panel_state,
                &mut Edits::default(),
            );
        });
        output.textures_delta.clear(); // nothing paints them here
        output.platform_output.num_completed_passes
    }

    #[test]
    fn the_first_frame_of_every_view_is_laid_out_once() {
        // A view that needs egui to measure it first (a new `Grid`) makes egui lay out the whole
        // page twice before the first frame appears.
        for fragment in [
            "",
            "euler=xyz,20,89.5,10",
            "embed=matrix",
            "embed=euler",
            "embed=quaternion",
        ] {
            assert_eq!(first_frame_passes(fragment), 1, "#{fragment}");
        }
    }

    #[test]
    fn fixed_has_no_negative_zero() {
        assert_eq!(fixed(-1e-17, 6), "0.000000");
        assert_eq!(fixed(-0.5, 2), "-0.50");
        assert_eq!(fixed(0.26, 1), "0.3");
    }
}
