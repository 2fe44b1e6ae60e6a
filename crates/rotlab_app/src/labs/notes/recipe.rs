//! §5: the notes' recipe for the x-y-z angles of a matrix, step by step on the current matrix
//! (β = −arcsin m31 or π + arcsin m31, α from m33 and m32, γ from m11 and m21, the check), the
//! second solution (π − β, α + π, γ + π), and the robust method rotlab uses beside it.

use egui::RichText;
use rotlab_core::EulerConvention;
use rotlab_core::notes::euler::{RecipeTry, other_solution, recipe};

use super::{common, deg, triple_deg};
use crate::scene::SceneDesc;
use crate::state::{AppState, Edit};
use crate::ui::fixed;

pub fn controls(ui: &mut egui::Ui, state: &AppState) -> Option<Edit> {
    let r = state.world_from_body();
    let steps = recipe(r.to_matrix());
    let robust = r.to_euler(EulerConvention::NOTES_XYZ).angles;
    ui.label(
        "The notes' recipe divides by cos β; rotlab decomposes the quaternion instead \
         (Bernardes and Viollet, as SciPy), which never divides and is exact at the lock.",
    );
    if let Some([first, second]) = steps.tries {
        common::number(ui, "recipe check, first β", first.check);
        common::number(ui, "recipe check, second β", second.check);
        let gap = [first.alpha, first.beta, first.gamma]
            .iter()
            .zip(robust)
            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
        common::number(ui, "recipe vs robust (rad)", gap);
    } else {
        ui.label("m31 = ±1: the recipe cannot divide by cos β = 0.");
    }
    ui.label(
        "The Euler view's \"other solution\" switch shows the second triple of every convention.",
    );
    None
}

fn one_try(ui: &mut egui::Ui, m: rotlab_core::DMat3, k: usize, t: &RecipeTry) {
    let e = |row: usize, col: usize| fixed(m.col(col)[row], 5);
    let beta = if k == 0 {
        "β = −arcsin m31"
    } else {
        "β = π + arcsin m31"
    };
    ui.label(RichText::new(format!("Try {}: {beta} = {}", k + 1, deg(t.beta, 4))).strong());
    ui.monospace(format!("cos β = {}", fixed(t.cos_beta, 6)));
    ui.monospace(format!(
        "cos α = m33/cos β = {}/{} = {},  sin α = m32/cos β = {}",
        e(2, 2),
        fixed(t.cos_beta, 5),
        fixed(t.cos_sin_alpha[0], 6),
        fixed(t.cos_sin_alpha[1], 6)
    ));
    ui.monospace(format!(
        "α = {}arccos(cos α) = {}",
        if t.cos_sin_alpha[1] >= 0.0 { "" } else { "−" },
        deg(t.alpha, 4)
    ));
    ui.monospace(format!(
        "cos γ = m11/cos β = {},  sin γ = m21/cos β = {}",
        fixed(t.cos_sin_gamma[0], 6),
        fixed(t.cos_sin_gamma[1], 6)
    ));
    ui.monospace(format!("γ = {}", deg(t.gamma, 4)));
    ui.monospace(format!(
        "check: the nine entries recomputed from (α, β, γ) differ from M by at most {:.1e}",
        t.check
    ));
}

pub fn page(ui: &mut egui::Ui, state: &AppState) {
    let r = state.world_from_body();
    let m = r.to_matrix();
    let steps = recipe(m);
    ui.monospace(format!("m31 = −sin β = {}", fixed(steps.m31, 6)));
    if let Some(tries) = steps.tries {
        // Side by side where they fit, else one under the other.
        if ui.available_width() >= 2.0 * TRY_W {
            ui.columns(2, |cols| {
                for (k, t) in tries.iter().enumerate() {
                    one_try(&mut cols[k], m, k, t);
                }
            });
        } else {
            for (k, t) in tries.iter().enumerate() {
                one_try(ui, m, k, t);
            }
        }
        let [a, b] = tries;
        ui.label(format!(
            "Both tries pass the check: they are the two solutions. The second is \
             (π − β, α + π, γ + π) of the first, up to 360°: β {} = 180° − {}.",
            deg(b.beta, 3),
            deg(a.beta, 3)
        ));
    } else if let Some((beta, combo)) = steps.locked {
        ui.label(format!(
            "m31 = {}: β = {}, cos β = 0, and the recipe breaks down (it divides by cos β). \
             Only {} = {} is determined (from m22 = cos and m12 = −sin of it).",
            fixed(steps.m31, 3),
            deg(beta, 0),
            if beta < 0.0 { "γ + α" } else { "γ − α" },
            deg(combo, 4)
        ));
    }
    let robust = r.to_euler(EulerConvention::NOTES_XYZ);
    ui.add_space(4.0);
    ui.label(RichText::new("rotlab's robust method (Rotation::to_euler)").strong());
    ui.monospace(format!("(α, β, γ) = {}", triple_deg(robust.angles)));
    ui.monospace(format!(
        "other solution (α + π, π − β, γ + π) = {}",
        triple_deg(other_solution(EulerConvention::NOTES_XYZ, robust.angles))
    ));
}

pub fn views(state: &AppState) -> Vec<(String, SceneDesc)> {
    let r = state.world_from_body();
    let xyz = EulerConvention::NOTES_XYZ;
    let angles = r.to_euler(xyz).angles;
    let other = other_solution(xyz, angles);
    [
        (angles, "solution 1: the rings at (α, β, γ)"),
        (other, "solution 2: (α + π, π − β, γ + π)"),
    ]
    .into_iter()
    .map(|(a, title)| {
        (
            title.to_owned(),
            SceneDesc {
                euler_angles: a,
                show_axis_angle: false,
                ..SceneDesc::new(r, xyz)
            },
        )
    })
    .collect()
}

/// The width one try's lines need in monospace (points).
const TRY_W: f32 = 300.0;
