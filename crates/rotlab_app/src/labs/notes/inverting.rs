//! The notes' three inverses side by side (M⁻¹ = Mᵀ, §3; q⁻¹ = a − b⃗, §7; −α about u or α
//! about −u, §7–§8) and the invert control, which turns the body back (one edit, one undo
//! entry).

use egui::RichText;
use rotlab_core::Rotation;
use rotlab_core::notes::inverse::Inverses;

use super::{body, common};
use crate::scene::SceneDesc;
use crate::state::{AppState, Edit};
use crate::ui::fixed;

fn quat(q: [f64; 4]) -> String {
    let [w, x, y, z] = q.map(|c| fixed(c, 5));
    format!("({w}, {x}, {y}, {z})")
}

pub fn controls(ui: &mut egui::Ui, state: &AppState) -> Option<Edit> {
    let r = state.world_from_body();
    let inv = Inverses::of(&r);
    let want = r.inverse();
    ui.label("T⁻¹ undoes T: T∘T⁻¹ = T⁻¹∘T = I (§2).");
    let invert = ui
        .button(RichText::new("invert: turn the body back").strong())
        .on_hover_text(
            "set the main rotation to its inverse T⁻¹ (one undo entry; press again to return)",
        );
    let edit = invert.clicked().then_some(Edit::Rotation(want));
    let from = |r: Result<Rotation, _>| r.map_or(f64::NAN, |r: Rotation| r.max_abs_diff(&want));
    common::number(ui, "‖Mᵀ − T⁻¹‖", from(Rotation::from_matrix(inv.transpose)));
    common::number(
        ui,
        "‖(a − b) − T⁻¹‖",
        from(Rotation::from_quat_wxyz(inv.conjugate)),
    );
    let [by_angle, by_axis] = inv.polar_forms();
    common::number(
        ui,
        "‖e^(u(−α)) − T⁻¹‖",
        from(Rotation::from_quat_wxyz(by_angle)),
    );
    common::number(
        ui,
        "‖e^((−u)α) − T⁻¹‖",
        from(Rotation::from_quat_wxyz(by_axis)),
    );
    common::number(ui, "‖M·Mᵀ − I‖", {
        let p = r.to_matrix() * inv.transpose;
        (p - rotlab_core::DMat3::IDENTITY)
            .to_cols_array()
            .iter()
            .fold(0.0_f64, |a, e| a.max(e.abs()))
    });
    edit
}

pub fn page(ui: &mut egui::Ui, state: &AppState) {
    let r = state.world_from_body();
    let inv = Inverses::of(&r);
    let m = r.to_matrix();
    // Three columns where they fit, else one under another: squeezed columns print a matrix
    // grid over the next column.
    let part = |ui: &mut egui::Ui, k: usize| match k {
        0 => {
            ui.label(RichText::new("Matrix: M⁻¹ = Mᵀ").strong());
            common::matrix_grid(ui, "notes inv m", m);
            ui.label("transposed:");
            common::matrix_grid(ui, "notes inv mt", inv.transpose);
        }
        1 => {
            ui.label(RichText::new("Quaternion: q⁻¹ = a − b").strong());
            ui.monospace(format!("q   = {}", quat(r.wxyz())));
            ui.monospace(format!("q⁻¹ = {}", quat(inv.conjugate)));
            ui.label("the real part kept, the vector part negated (unit q: q·(a − b) = 1)");
        }
        _ => {
            ui.label(RichText::new("Polar: −α about u = α about −u").strong());
            let u = inv.axis.to_array().map(|c| fixed(c, 4));
            ui.monospace(format!("u = ({}, {}, {})", u[0], u[1], u[2]));
            ui.monospace(format!(
                "half-angle α = {}°",
                fixed(inv.half_angle.to_degrees(), 3)
            ));
            let [by_angle, _] = inv.polar_forms();
            ui.monospace(format!("e^(u(−α)) = {}", quat(by_angle)));
            ui.label(format!(
                "turns by −2α = {}° about u, the same as 2α = {}° about −u",
                fixed(-2.0 * inv.half_angle.to_degrees(), 3),
                fixed(2.0 * inv.half_angle.to_degrees(), 3)
            ));
        }
    };
    if ui.available_width() >= 3.0 * COLUMN_W {
        ui.columns(3, |cols| {
            for (k, col) in cols.iter_mut().enumerate() {
                part(col, k);
            }
        });
    } else {
        for k in 0..3 {
            part(ui, k);
            ui.separator();
        }
    }
}

/// The width a column needs for a 3×3 matrix grid or a quaternion in monospace (points).
const COLUMN_W: f32 = 330.0;

pub fn views(state: &AppState) -> Vec<(String, SceneDesc)> {
    let r = state.world_from_body();
    vec![
        ("T (the main rotation)".to_owned(), body(r)),
        ("T⁻¹ = Mᵀ = a − b".to_owned(), body(r.inverse())),
    ]
}
