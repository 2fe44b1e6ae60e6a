//! The paste box: numbers from anywhere (a Python list, a numpy array, a MATLAB row) or a rotlab
//! URL fragment, read by the core's parsers; errors are shown at the field.

use egui::RichText;
use rotlab_core::text::{self, QuatOrder};
use rotlab_core::{DVec3, EulerConvention, Rotation};

use super::{Notice, PanelState, View, caption, matrix};
use crate::state::{Edit, GivenEuler, Preset, Snapshot, Target};

/// Accessible name of the paste field.
pub const PASTE_NAME: &str = "paste box";

/// What the user is pasting and how four numbers are ordered.
#[derive(Debug)]
pub(super) struct PasteState {
    text: String,
    order: QuatOrder,
}

impl Default for PasteState {
    fn default() -> Self {
        Self {
            text: String::new(),
            order: QuatOrder::Wxyz,
        }
    }
}

/// How the pasted text was read.
#[derive(Debug)]
enum Reading {
    /// A rotation (and maybe a convention), with a sentence saying how the text was read.
    Rotation {
        rotation: Option<Target>,
        convention: Option<EulerConvention>,
        how: String,
    },
    /// Nine numbers that are not a rotation: they can go to the matrix editor.
    NotARotation { rows: [[f64; 3]; 3], error: String },
    /// What is wrong with the text.
    Error(String),
}

/// Reads `s`: a fragment (`key=value&…`), or 3, 4 or 9 numbers.
fn read(s: &str, order: QuatOrder) -> Option<Reading> {
    let s = s.trim();
    if s.is_empty() {
        return None;
    }
    if s.contains('=') {
        return Some(match text::parse_fragment(s) {
            Ok(spec) if spec.rotation.is_none() && spec.convention.is_none() => Reading::Error(
                "no rotation in this fragment (use q=, m=, euler=, axis=…&angle= or conv=)"
                    .to_owned(),
            ),
            Ok(spec) => Reading::Rotation {
                rotation: match spec.euler {
                    Some((convention, degrees)) => Some(Target::Euler(GivenEuler {
                        convention,
                        degrees,
                    })),
                    None => spec.rotation.map(Target::Rotation),
                },
                convention: spec.convention,
                how: "a rotlab URL fragment".to_owned(),
            },
            Err(e) => Reading::Error(e.to_string()),
        });
    }
    let numbers = match text::parse_numbers(s) {
        Ok(n) => n,
        Err(e) => return Some(Reading::Error(e.to_string())),
    };
    Some(match numbers.len() {
        3 => match Rotation::from_rotation_vector(DVec3::new(numbers[0], numbers[1], numbers[2])) {
            Ok(r) => Reading::Rotation {
                rotation: Some(Target::Rotation(r)),
                convention: None,
                how: "3 numbers: read as a rotation vector θ·u (radians)".to_owned(),
            },
            Err(e) => Reading::Error(e.to_string()),
        },
        4 => match text::parse_quaternion(s, order) {
            Ok(r) => Reading::Rotation {
                rotation: Some(Target::Rotation(r)),
                convention: None,
                how: match order {
                    QuatOrder::Wxyz => "4 numbers: a quaternion (w, x, y, z), normalised",
                    QuatOrder::Xyzw => "4 numbers: a quaternion (x, y, z, w), normalised",
                }
                .to_owned(),
            },
            Err(e) => Reading::Error(e.to_string()),
        },
        9 => match text::parse_matrix(s) {
            Ok(r) => Reading::Rotation {
                rotation: Some(Target::Rotation(r)),
                convention: None,
                how: "9 numbers: a rotation matrix, row by row".to_owned(),
            },
            Err(e) => Reading::NotARotation {
                rows: [0, 1, 2].map(|i| [0, 1, 2].map(|j| numbers[3 * i + j])),
                error: format!("9 numbers, row by row: {e}"),
            },
        },
        n => Reading::Error(format!(
            "expected 3 numbers (rotation vector), 4 (quaternion) or 9 (matrix, row by row), got {n}"
        )),
    })
}

pub(super) fn show(ui: &mut egui::Ui, snapshot: &Snapshot, panel: &mut PanelState) -> Option<Edit> {
    caption(
        ui,
        "Paste 4 numbers (quaternion), 9 (matrix, row by row), 3 (rotation vector, radians), \
         or a fragment such as euler=ZYX,30,20,10. Brackets, commas, numpy's array(…) are fine.",
    );
    ui.horizontal_wrapped(|ui| {
        ui.label("4 numbers are");
        ui.selectable_value(&mut panel.paste.order, QuatOrder::Wxyz, "w x y z")
            .on_hover_text("scalar first: rotlab, the notes, MATLAB, Eigen's constructor");
        ui.selectable_value(&mut panel.paste.order, QuatOrder::Xyzw, "x y z w")
            .on_hover_text("scalar last: SciPy, glam, three.js, Unity, ROS");
    });
    ui.add(
        egui::TextEdit::multiline(&mut panel.paste.text)
            .desired_rows(2)
            .desired_width(f32::INFINITY)
            .font(egui::TextStyle::Monospace)
            .hint_text("e.g. [0.7071068, 0, 0, 0.7071068]"),
    )
    .accessible_name(PASTE_NAME);

    let mut edit = None;
    match read(&panel.paste.text, panel.paste.order) {
        None => {}
        Some(Reading::Error(e)) => {
            ui.colored_label(ui.visuals().error_fg_color, e);
        }
        Some(Reading::NotARotation { rows, error }) => {
            ui.colored_label(ui.visuals().error_fg_color, error);
            if ui.button("Open in the matrix editor").clicked() {
                matrix::hold(panel, rows, snapshot);
                ui.ctx().request_repaint();
            }
        }
        Some(Reading::Rotation {
            rotation,
            convention,
            how,
        }) => {
            ui.label(RichText::new(how).italics());
            if ui.button("Apply pasted").clicked() {
                // Rotation and convention at once: one edit, one undo entry.
                edit = match (rotation, convention) {
                    (Some(target), Some(c)) => Some(Edit::Preset(Preset {
                        rotation: Some(target),
                        convention: Some(c),
                        lab: None,
                    })),
                    (Some(Target::Rotation(r)), None) => Some(Edit::Rotation(r)),
                    (Some(Target::Euler(given)), None) => Some(Edit::Euler(given)),
                    (None, Some(c)) => Some(Edit::Convention(c)),
                    (None, None) => None,
                };
                if let Some(r) = rotation.as_ref().and_then(target_rotation) {
                    panel.set_notice(View::Paste, Notice::info("Applied.", r.wxyz()));
                }
            }
        }
    }
    if let Some(notice) = panel.notice(View::Paste) {
        notice.show(ui);
    }
    edit
}

/// The rotation a pasted target makes.
fn target_rotation(target: &Target) -> Option<Rotation> {
    match target {
        Target::Rotation(r) => Some(*r),
        Target::Euler(given) => given.rotation(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rotation(s: &str, order: QuatOrder) -> Rotation {
        match read(s, order) {
            Some(Reading::Rotation {
                rotation: Some(Target::Rotation(r)),
                ..
            }) => r,
            other => panic!("{s}: {other:?}"),
        }
    }

    #[test]
    fn four_numbers_follow_the_order() {
        let wxyz = rotation("0, 1, 0, 0", QuatOrder::Wxyz);
        assert_eq!(wxyz.wxyz(), [0.0, 1.0, 0.0, 0.0]);
        let xyzw = rotation("[0, 1, 0, 0]", QuatOrder::Xyzw);
        assert_eq!(xyzw.wxyz(), [0.0, 0.0, 1.0, 0.0]);
    }

    #[test]
    fn three_nine_and_fragments() {
        let r = rotation("[0, 0, 3.141592653589793]", QuatOrder::Wxyz);
        assert!(r.approx_eq(
            &Rotation::from_quat_wxyz([0.0, 0.0, 0.0, 1.0]).expect("unit"),
            1e-12
        ));
        let r = rotation("np.array([[1,0,0],[0,1,0],[0,0,1]])", QuatOrder::Wxyz);
        assert!(r.approx_eq(&Rotation::IDENTITY, 0.0));
        assert!(matches!(
            read("euler=ZYX,30,0,0", QuatOrder::Wxyz),
            Some(Reading::Rotation {
                rotation: Some(_),
                convention: Some(_),
                ..
            })
        ));
        assert!(matches!(
            read("1,0,0, 0,1,0, 0,0,-1", QuatOrder::Wxyz),
            Some(Reading::NotARotation { .. })
        ));
        assert!(matches!(
            read("1, 2", QuatOrder::Wxyz),
            Some(Reading::Error(_))
        ));
        assert!(matches!(
            read("1, x, 2", QuatOrder::Wxyz),
            Some(Reading::Error(_))
        ));
        assert!(read("   ", QuatOrder::Wxyz).is_none());
    }
}
