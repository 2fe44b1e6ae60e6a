//! `lab=notes`: the notes' hand computations made live, one section per point of the notes
//! that the panel alone does not show, each on the current rotation. Every number comes from
//! `rotlab_core::notes`; this module only lays them out.
//!
//! The right-hand panel picks the section and holds its controls and short read-outs; the
//! central area shows the section's page (the wide matrices and tables) above its 3D views.

mod algebra;
mod arithmetic;
mod inverting;
mod orthogonal;
mod recipe;
mod symbolic;

use egui::{Rect, RichText};
use rotlab_core::{EulerConvention, Rotation};

use super::common;
use crate::scene::{OrbitCamera, SceneDesc};
use crate::state::{AppState, Edit};

/// A section of the notes lab, named after the notes' section it follows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Section {
    /// §3: columns and rows orthonormal, entries in [−1, 1].
    #[default]
    Orthogonal,
    /// §3, §7, §8: the three inverses, and the invert control.
    Inverting,
    /// §5: `X_α`, `Y_β`, `Z_γ` and their product written out.
    Symbolic,
    /// §5: composing is not adding; inverting is not negating.
    Arithmetic,
    /// §5: the notes' extraction recipe and the second solution.
    Recipe,
    /// §7: the i, j, k table and the product formula.
    Algebra,
}

impl Section {
    const ALL: [Section; 6] = [
        Section::Orthogonal,
        Section::Inverting,
        Section::Symbolic,
        Section::Arithmetic,
        Section::Recipe,
        Section::Algebra,
    ];

    /// The title in the section list (tests click it by this name).
    pub fn title(self) -> &'static str {
        match self {
            Section::Orthogonal => "§3 Orthogonal matrices",
            Section::Inverting => "§3 §7 §8 Inverting",
            Section::Symbolic => "§5 X_α, Y_β, Z_γ written out",
            Section::Arithmetic => "§5 Euler angles do not add",
            Section::Recipe => "§5 Extracting the angles",
            Section::Algebra => "§7 Quaternion algebra",
        }
    }
}

/// The notes lab's state.
#[derive(Debug, Default)]
pub struct NotesLab {
    /// The section shown.
    pub section: Section,
    arithmetic: arithmetic::Arithmetic,
    algebra: algebra::Algebra,
}

/// The notes' x-y-z angles (radians) of the main rotation: the panel's own numbers when it
/// shows x-y-z, else derived.
fn xyz_angles(state: &AppState) -> [f64; 3] {
    if state.convention() == EulerConvention::NOTES_XYZ {
        state.euler_degrees().map(f64::to_radians)
    } else {
        state
            .world_from_body()
            .to_euler(EulerConvention::NOTES_XYZ)
            .angles
    }
}

/// [`xyz_angles`] in degrees: the panel's own numbers, exactly, when it shows x-y-z.
fn xyz_degrees(state: &AppState) -> [f64; 3] {
    if state.convention() == EulerConvention::NOTES_XYZ {
        state.euler_degrees()
    } else {
        xyz_angles(state).map(f64::to_degrees)
    }
}

/// Degrees with `digits` decimals and a degree sign.
fn deg(radians: f64, digits: usize) -> String {
    format!("{}°", crate::ui::fixed(radians.to_degrees(), digits))
}

/// An x-y-z triple in degrees.
fn triple_deg(a: [f64; 3]) -> String {
    format!("({}, {}, {})", deg(a[0], 3), deg(a[1], 3), deg(a[2], 3))
}

impl NotesLab {
    pub fn controls(&mut self, ui: &mut egui::Ui, state: &AppState) -> Option<Edit> {
        ui.heading("The notes, live");
        ui.label("Each section works one point of the notes on the current rotation.");
        for s in Section::ALL {
            if ui.selectable_label(self.section == s, s.title()).clicked() {
                self.section = s;
            }
        }
        ui.separator();
        self.section_controls(ui, state)
    }

    /// The controls of the section shown (also under a tour step that shows it).
    pub fn section_controls(&mut self, ui: &mut egui::Ui, state: &AppState) -> Option<Edit> {
        match self.section {
            Section::Orthogonal => orthogonal::controls(ui, state),
            Section::Inverting => inverting::controls(ui, state),
            Section::Symbolic => symbolic::controls(ui, state),
            Section::Arithmetic => self.arithmetic.controls(ui, state),
            Section::Recipe => recipe::controls(ui, state),
            Section::Algebra => self.algebra.controls(ui, state),
        }
    }

    pub fn scene(&mut self, ui: &mut egui::Ui, camera: &mut OrbitCamera, state: &AppState) {
        let rect = ui.available_rect_before_wrap();
        let (top, bottom) = common::split_rows(rect, 0.56);
        page(ui, top, self.section, |ui| match self.section {
            Section::Orthogonal => orthogonal::page(ui, state),
            Section::Inverting => inverting::page(ui, state),
            Section::Symbolic => symbolic::page(ui, state),
            Section::Arithmetic => self.arithmetic.page(ui, state),
            Section::Recipe => recipe::page(ui, state),
            Section::Algebra => self.algebra.page(ui, state),
        });
        let views = match self.section {
            Section::Orthogonal | Section::Symbolic => vec![(
                "the main rotation".to_owned(),
                SceneDesc::new(state.world_from_body(), EulerConvention::NOTES_XYZ),
            )],
            Section::Inverting => inverting::views(state),
            Section::Arithmetic => self.arithmetic.views(state),
            Section::Recipe => recipe::views(state),
            Section::Algebra => self.algebra.views(state),
        };
        let rects = common::side_by_side(bottom, views.len());
        for ((title, desc), r) in views.into_iter().zip(rects) {
            common::view(
                ui,
                &title,
                r,
                camera,
                &desc,
                &title,
                crate::palette::LAB_TITLE,
            );
        }
    }
}

/// The section's page: a scrolled area of text and grids over the panels' own background.
fn page(ui: &mut egui::Ui, rect: Rect, section: Section, body: impl FnOnce(&mut egui::Ui)) {
    ui.painter()
        .rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);
    let mut child = ui.new_child(
        egui::UiBuilder::new()
            .id_salt(("notes page", section.title()))
            .max_rect(rect.shrink(8.0))
            .layout(egui::Layout::top_down(egui::Align::Min)),
    );
    let out = egui::ScrollArea::both()
        .id_salt(("notes page scroll", section.title()))
        .auto_shrink([false, false])
        .show(&mut child, |ui| {
            ui.label(RichText::new(section.title()).heading().strong());
            body(ui);
        });
    crate::layout_probe::scrolled(ui.ctx(), out.inner_rect, true);
}

/// A body in a view with no gimbal, for side-by-side comparisons.
fn body(rotation: Rotation) -> SceneDesc {
    SceneDesc {
        show_gimbal: false,
        ..SceneDesc::new(rotation, EulerConvention::NOTES_XYZ)
    }
}

/// A symbolic matrix as a grid: every entry written out, its value under it.
fn symbolic_grid(ui: &mut egui::Ui, id: &str, s: &rotlab_core::notes::euler::Symbolic) {
    ui.scope(|ui| {
        // An entry is one formula: never broken over lines (the page scrolls sideways instead).
        ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
        egui::Grid::new(id)
            .num_columns(3)
            .spacing([14.0, 6.0])
            .striped(true)
            .show(ui, |ui| {
                for row in 0..3 {
                    for col in 0..3 {
                        ui.vertical(|ui| {
                            ui.label(RichText::new(s.entries[row][col]).strong());
                            ui.label(
                                RichText::new(crate::ui::fixed(s.values[row][col], 4))
                                    .monospace()
                                    .weak(),
                            );
                        });
                    }
                    ui.end_row();
                }
            });
    });
}
