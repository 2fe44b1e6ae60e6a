//! The side panel: the same rotation as a matrix, Euler angles and a quaternion.
//!
//! Views read a [`Snapshot`] derived from the state and return an [`Edit`]; they never change the
//! state themselves.

use egui::RichText;
use rotlab_core::{EulerConvention, Rotation};

use crate::state::{AppState, Edit, Snapshot};

/// Transient state of the views: the numbers of the view being edited, kept while the edit lasts
/// so a slider never jumps under the mouse (e.g. at gimbal lock, where the angles are not unique).
#[derive(Debug, Default)]
pub struct PanelState {
    /// Euler angles in degrees while an Euler slider is being dragged or typed into.
    euler_edit: Option<[f64; 3]>,
}

impl PanelState {
    /// The Euler angles (degrees) the panel shows: the user's own numbers mid-edit, else derived.
    #[must_use]
    pub fn shown_euler_degrees(&self, snapshot: &Snapshot) -> [f64; 3] {
        self.euler_edit.unwrap_or(snapshot.euler_degrees)
    }
}

/// Greek names of the three Euler angles; angle i belongs to the i-th letter of the convention.
pub const ANGLE_NAMES: [&str; 3] = ["α", "β", "γ"];

/// Shows the panel for `snapshot` and returns the edit the user made this frame, if any.
pub fn panel(
    ui: &mut egui::Ui,
    state: &AppState,
    snapshot: &Snapshot,
    panel: &mut PanelState,
) -> Option<Edit> {
    let _ = state;
    let mut edit = None;
    ui.heading("rotlab");
    ui.label("One rotation, three ways. Active rotation, right-handed, column vectors.");
    ui.separator();

    edit = edit.or(euler_view(ui, snapshot, panel));
    ui.separator();
    matrix_view(ui, snapshot);
    ui.separator();
    quaternion_view(ui, snapshot);
    edit
}

fn euler_view(ui: &mut egui::Ui, snapshot: &Snapshot, panel: &mut PanelState) -> Option<Edit> {
    let conv = snapshot.convention;
    ui.strong(format!(
        "Euler angles '{}' ({})",
        conv.name(),
        if conv.intrinsic {
            "intrinsic"
        } else {
            "extrinsic"
        }
    ));
    ui.label(conv.formula());

    let mut degrees = panel.shown_euler_degrees(snapshot);
    let mut changed = false;
    let mut active = false;
    for (i, value) in degrees.iter_mut().enumerate() {
        let range = angle_range(conv, i);
        let letter = conv.axes[i].letter();
        let response = ui
            .add(
                egui::Slider::new(value, range)
                    .text(ANGLE_NAMES[i])
                    .suffix("°")
                    .max_decimals(6)
                    .clamping(egui::SliderClamping::Always),
            )
            .on_hover_text(format!("angle {} about {letter}", ANGLE_NAMES[i]));
        changed |= response.changed();
        active |= response.dragged() || response.has_focus();
    }

    if snapshot.near_gimbal_lock() {
        let warning = format!(
            "⚠ Gimbal lock: {} = {:.3}°, {}",
            ANGLE_NAMES[1],
            degrees[1],
            snapshot.gimbal.survives.describe(conv)
        );
        ui.colored_label(ui.visuals().warn_fg_color, RichText::new(warning).strong());
    } else {
        ui.label(format!(
            "Gimbal lock is {:.2}° away.",
            snapshot.gimbal.margin.to_degrees()
        ));
    }

    if changed {
        panel.euler_edit = Some(degrees);
        return Rotation::from_euler(conv, degrees.map(f64::to_radians))
            .ok()
            .map(Edit::Rotation);
    }
    if !active {
        panel.euler_edit = None;
    }
    None
}

/// Slider range in degrees of angle `i` in `conv`, as the core returns them.
fn angle_range(conv: EulerConvention, i: usize) -> std::ops::RangeInclusive<f64> {
    match (i, conv.is_proper()) {
        (1, false) => -90.0..=90.0,
        (1, true) => 0.0..=180.0,
        _ => -180.0..=180.0,
    }
}

fn matrix_view(ui: &mut egui::Ui, snapshot: &Snapshot) {
    ui.strong("Rotation matrix R (rows; R acts on column vectors)");
    egui::Grid::new("matrix")
        .num_columns(3)
        .spacing([12.0, 4.0])
        .show(ui, |ui| {
            for row in &snapshot.matrix {
                for v in row {
                    ui.monospace(format!("{v:>9.6}"));
                }
                ui.end_row();
            }
        });
}

fn quaternion_view(ui: &mut egui::Ui, snapshot: &Snapshot) {
    ui.strong("Unit quaternion q = w + xi + yj + zk (w, x, y, z)");
    let [w, x, y, z] = snapshot.quaternion;
    ui.monospace(format!("w = {w:.9}\nx = {x:.9}\ny = {y:.9}\nz = {z:.9}"));
    let [ax, ay, az] = snapshot.axis;
    ui.label(format!(
        "axis ({ax:.4}, {ay:.4}, {az:.4}), angle {:.4}°",
        snapshot.angle_degrees
    ));
}
