//! Euler angles: the convention picker (all 24), three sliders with numeric entry, degrees or
//! radians, and the gimbal-lock meter with its warning.

use egui::RichText;
use rotlab_core::{EulerConvention, Rotation};

use super::{PanelState, angle_text, caption, edit_to, fixed, gesture};
use crate::state::{Edit, Edits, GivenEuler, Notation, Snapshot, Target};

/// Below this distance (degrees) from a lock the meter turns amber and explains what is coming.
const GIMBAL_GRADING_DEGREES: f64 = 15.0;

/// The text of `conv`'s entry in the convention picker, e.g. `xyz   R = Rz(γ)·Ry(β)·Rx(α)`.
#[must_use]
pub fn convention_choice_label(conv: EulerConvention) -> String {
    format!("{}   {}", conv.name(), conv.formula())
}

pub(super) fn show(
    ui: &mut egui::Ui,
    snapshot: &Snapshot,
    panel: &mut PanelState,
    edits: &mut Edits,
) {
    let conv = snapshot.convention;
    edits.extend(convention_picker(
        ui,
        conv,
        panel.notation,
        &mut panel.other_solution,
    ));

    ui.horizontal_wrapped(|ui| {
        ui.label("Angles in");
        ui.selectable_value(&mut panel.radians, false, "degrees");
        ui.selectable_value(&mut panel.radians, true, "radians");
    });

    // The state keeps the angles the user set, at the lock too, so the sliders never jump.
    let mut degrees = snapshot.euler_degrees;
    let mut changed = None;
    let radians = panel.radians;
    let slider_width = (ui.available_width() - 180.0).clamp(100.0, 320.0);
    ui.spacing_mut().slider_width = slider_width;
    for (i, value) in degrees.iter_mut().enumerate() {
        let (lo, hi) = conv.angle_range_degrees(i);
        let (mut shown, range, suffix, decimals) = if radians {
            (
                value.to_radians(),
                lo.to_radians()..=hi.to_radians(),
                " rad",
                5,
            )
        } else {
            (*value, lo..=hi, "°", 3)
        };
        let before = shown;
        let axis = conv.axes[i].letter();
        let frame = if conv.intrinsic { "body" } else { "world" };
        let response = ui
            .horizontal(|ui| {
                let response = ui.add(
                    egui::Slider::new(&mut shown, range)
                        .text(EulerConvention::ANGLE_NAMES[i])
                        .suffix(suffix)
                        // Display only: a rounding or clamping slider would rewrite the
                        // derived angles every frame and so nudge the rotation.
                        .custom_formatter(move |v, _| fixed(v, decimals))
                        .clamping(egui::SliderClamping::Edits),
                );
                ui.label(RichText::new(format!("about {axis}")).weak());
                response
            })
            .inner
            .on_hover_text(format!(
                "{}: the turn about the {frame} {axis} axis; drag, or click the number to type",
                EulerConvention::ANGLE_NAMES[i]
            ));
        let gesture = gesture(ui, &response);
        if response.changed() && shown != before {
            *value = if radians { shown.to_degrees() } else { shown };
            changed = Some(gesture);
        }
    }

    other_solution(
        ui,
        conv,
        snapshot.euler_degrees,
        radians,
        panel.other_solution,
    );
    gimbal_meter(ui, snapshot, degrees[1], radians);
    if panel.body_dragging && snapshot.gimbal.margin.to_degrees() < GIMBAL_GRADING_DEGREES {
        ui.colored_label(
            crate::palette::GIMBAL_NEAR,
            "Turning the body by hand near the lock: the body turns smoothly, but α and γ race. \
             The coordinates are nearly degenerate here, not the body.",
        );
    }

    if let Some(gesture) = changed {
        match Rotation::from_euler(conv, degrees.map(f64::to_radians)) {
            Ok(_) => {
                let given = GivenEuler {
                    convention: conv,
                    degrees,
                };
                edits.push(edit_to(Target::Euler(given), gesture));
            }
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
        }
    }
}

/// The second triple of the same rotation (the notes' §5: (π − β, α + π, γ + π) for x-y-z), when
/// the "other solution" switch is on.
fn other_solution(
    ui: &mut egui::Ui,
    conv: EulerConvention,
    degrees: [f64; 3],
    radians: bool,
    on: bool,
) {
    if !on {
        return;
    }
    let other = rotlab_core::notes::euler::other_solution(conv, degrees.map(f64::to_radians))
        .map(f64::to_degrees);
    let form = if conv.is_proper() {
        "(α + π, −β, γ + π)"
    } else {
        "(α + π, π − β, γ + π)"
    };
    let digits = if radians { 5 } else { 3 };
    ui.label(
        RichText::new(format!(
            "other solution {form} = ({}, {}, {})",
            angle_text(other[0], radians, digits),
            angle_text(other[1], radians, digits),
            angle_text(other[2], radians, digits)
        ))
        .monospace(),
    );
    caption(
        ui,
        "The same rotation, with β outside its range: the range picks one of the two. At the \
         lock there are infinitely many.",
    );
}

/// The 24 conventions in a drop-down, an extrinsic/intrinsic switch, and what the choice means.
/// Also the switch for the other solution, in the row of the extrinsic/intrinsic switch.
fn convention_picker(
    ui: &mut egui::Ui,
    conv: EulerConvention,
    notation: Notation,
    other_solution: &mut bool,
) -> Option<Edit> {
    let mut edit = None;
    ui.horizontal_wrapped(|ui| {
        egui::ComboBox::from_label("Euler convention")
            .selected_text(RichText::new(conv.name()).monospace().strong())
            .height(600.0)
            .show_ui(ui, |ui| {
                for (intrinsic, heading) in [
                    (false, "extrinsic (lowercase): about the fixed world axes"),
                    (true, "intrinsic (uppercase): about the moving body axes"),
                ] {
                    ui.label(RichText::new(heading).strong());
                    for c in EulerConvention::ALL
                        .into_iter()
                        .filter(|c| c.intrinsic == intrinsic)
                    {
                        let text = RichText::new(convention_choice_label(c)).monospace();
                        if ui
                            .selectable_label(c == conv, text)
                            .on_hover_text(c.describe())
                            .clicked()
                            && c != conv
                        {
                            edit = Some(Edit::Convention(c));
                        }
                    }
                }
            });
    });
    ui.horizontal_wrapped(|ui| {
        for (intrinsic, text, hint) in [
            (
                false,
                "extrinsic",
                "about the fixed world axes (lowercase name)",
            ),
            (
                true,
                "intrinsic",
                "about the moving body axes (uppercase name)",
            ),
        ] {
            let button = ui
                .selectable_label(conv.intrinsic == intrinsic, text)
                .on_hover_text(hint);
            if button.clicked() && conv.intrinsic != intrinsic {
                edit = Some(Edit::Convention(EulerConvention {
                    axes: conv.axes,
                    intrinsic,
                }));
            }
        }
        ui.checkbox(other_solution, "other solution")
            .on_hover_text("every Euler triple has a second one that gives the same rotation");
    });
    let formula = match notation {
        Notation::Rotlab => conv.formula(),
        Notation::Notes => conv.formula_notes(),
    };
    ui.label(RichText::new(formula).monospace().strong());
    caption(ui, &conv.describe());
    let kind = if conv.is_proper() {
        "Proper Euler angles (first axis = third): α, γ in (−180°, 180°], β in [0°, 180°]."
    } else {
        "Tait-Bryan angles (three different axes): α, γ in (−180°, 180°], β in [−90°, 90°]."
    };
    caption(ui, kind);
    edit
}

/// The distance to gimbal lock as a graded bar; in words, how ill-conditioned α and γ are near
/// the lock, and at the lock itself which combination of them is still determined.
fn gimbal_meter(ui: &mut egui::Ui, snapshot: &Snapshot, beta_degrees: f64, radians: bool) {
    let conv = snapshot.convention;
    let margin = snapshot.gimbal.margin.to_degrees();
    let warned = snapshot.near_gimbal_lock();
    let near = margin < GIMBAL_GRADING_DEGREES;
    let fill = if warned {
        ui.visuals().error_fg_color
    } else {
        crate::palette::gimbal_bar_fill(near, ui.visuals().dark_mode)
    };
    #[expect(
        clippy::cast_possible_truncation,
        reason = "a fraction in [0, 1] for the bar"
    )]
    let fraction = (margin / GIMBAL_GRADING_DEGREES).clamp(0.0, 1.0) as f32;
    let bar_text = format!(
        "gimbal lock {} away",
        angle_text(margin, radians, if radians { 4 } else { 2 })
    );
    ui.add(
        egui::ProgressBar::new(fraction)
            .fill(fill)
            .text(bar_text),
    )
    .on_hover_text(format!(
        "Distance of β from the nearest lock; the bar empties over the last {GIMBAL_GRADING_DEGREES}°"
    ));

    let lock = lock_value(conv, beta_degrees);
    // The user's own β may sit exactly on the lock while the rounded quaternion is a hair off it.
    let at_lock = snapshot.gimbal.locked || beta_degrees == lock;
    if at_lock {
        let warning = format!(
            "Gimbal lock: β = {}, the lock itself: {}.",
            angle_text(lock, radians, 0),
            snapshot.gimbal.survives.describe(conv)
        );
        ui.colored_label(ui.visuals().error_fg_color, RichText::new(warning).strong());
        ui.label(
            "Here the angles lose a degree of freedom, not the body: it can still turn every \
             way, but α and γ fix only one combination, so the angles shown are one of \
             infinitely many that give this rotation.",
        );
    } else if near {
        let moved = sensitivity_sentence(conv, beta_degrees);
        if warned {
            let warning = format!(
                "Near gimbal lock: β = {}, {} from the lock at β = {}. α and γ are still \
                 unique, but ill-conditioned: {moved}.",
                angle_text(beta_degrees, radians, 3),
                angle_text(margin, radians, 3),
                angle_text(lock, radians, 0),
            );
            ui.colored_label(ui.visuals().error_fg_color, RichText::new(warning).strong());
            ui.label(format!(
                "Only at β = {} itself do the angles (never the body) lose a degree of freedom.",
                angle_text(lock, radians, 0),
            ));
        } else {
            ui.colored_label(
                fill,
                format!(
                    "Approaching gimbal lock at β = {}: the {} turn (α) and the {} turn (γ) are \
                     about nearly the same line, so {moved}.",
                    angle_text(lock, radians, 0),
                    conv.axes[0].letter(),
                    conv.axes[2].letter()
                ),
            );
        }
    }
}

/// How far α and γ can move for 0.01° of body rotation at `beta_degrees`, from the core's
/// [`EulerConvention::angle_sensitivity`], e.g. "0.01° of body rotation can move α and γ by up
/// to 1.146° each (0.01°/|cos β|)".
fn sensitivity_sentence(conv: EulerConvention, beta_degrees: f64) -> String {
    const STEP_DEGREES: f64 = 0.01;
    let moved = STEP_DEGREES * conv.angle_sensitivity(beta_degrees.to_radians());
    // A β a rounding error off the lock gives astronomic numbers: keep them short.
    let moved = if moved < 1e4 {
        fixed(moved, 3)
    } else {
        format!("{moved:.2e}")
    };
    let det = if conv.is_proper() { "sin" } else { "cos" };
    format!("0.01° of body rotation can move α and γ by up to {moved}° each (0.01°/|{det} β|)")
}

/// The lock nearest to the middle angle: ±90° (Tait-Bryan) or 0°/180° (proper Euler).
fn lock_value(conv: EulerConvention, beta_degrees: f64) -> f64 {
    match (conv.is_proper(), beta_degrees >= 0.0, beta_degrees < 90.0) {
        (false, true, _) => 90.0,
        (false, false, _) => -90.0,
        (true, _, true) => 0.0,
        (true, _, false) => 180.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locks_are_at_the_ends_of_the_middle_range() {
        let zxz = EulerConvention::parse("zxz").expect("valid");
        assert_eq!(lock_value(EulerConvention::NOTES_XYZ, 89.0), 90.0);
        assert_eq!(lock_value(EulerConvention::NOTES_XYZ, -89.0), -90.0);
        assert_eq!(lock_value(zxz, 1.0), 0.0);
        assert_eq!(lock_value(zxz, 179.0), 180.0);
        for conv in EulerConvention::ALL {
            let (lo, hi) = conv.angle_range_degrees(1);
            assert_eq!(lock_value(conv, lo), lo);
            assert_eq!(lock_value(conv, hi), hi);
        }
    }

    #[test]
    fn every_convention_has_its_own_choice_label() {
        let labels: std::collections::HashSet<String> = EulerConvention::ALL
            .into_iter()
            .map(convention_choice_label)
            .collect();
        assert_eq!(labels.len(), 24);
    }
}
