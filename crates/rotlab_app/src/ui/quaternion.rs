//! The unit quaternion: w, x, y, z editable (normalised, with a notice), the polar form, and the
//! −q button that shows the double cover.

use egui::RichText;
use rotlab_core::{DQuat, Rotation};

use super::{
    FieldName, Held, Notice, PanelState, View, caption, fixed, in_gesture, label_cell,
    number_field, rows, triple,
};
use crate::state::{Edit, Notation, Snapshot};

/// The accessible names of the four fields, scalar first.
pub(super) const FIELD_NAMES: [&str; 4] = ["w", "x", "y", "z"];

/// How far from 1 the norm of typed numbers may be before the panel says it normalised them.
const NORM_NOTICE: f64 = 1e-9;

pub(super) fn show(
    ui: &mut egui::Ui,
    rotation: Rotation,
    snapshot: &Snapshot,
    panel: &mut PanelState,
) -> Option<Edit> {
    // One line: what q is, and the order it is shown in (scalar last as ROS messages, Unity,
    // SciPy's as_quat() and Eigen's coeffs() store it).
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("q = w + xi + yj + zk, shown").weak());
        ui.selectable_value(&mut panel.scalar_last, false, "w x y z")
            .on_hover_text(
                "scalar first: Eigen's constructor, MATLAB, Blender, the notes. Any nonzero \
                 numbers typed are normalised to |q| = 1.",
            );
        ui.selectable_value(&mut panel.scalar_last, true, "x y z w")
            .on_hover_text(
                "scalar last: ROS messages, Unity, SciPy's as_quat(), Eigen's coeffs(). Any \
                 nonzero numbers typed are normalised to |q| = 1.",
            );
    });
    // The rows in the order chosen; each row edits its own component (w is index 0).
    let order: [usize; 4] = if panel.scalar_last {
        [1, 2, 3, 0]
    } else {
        [0, 1, 2, 3]
    };
    let shown = panel.quaternion.map_or(snapshot.quaternion, |h| h.values);
    let mut typed = None;
    let mut active = false;
    let mut changed_by = None;
    rows(ui, 4, egui::vec2(8.0, 4.0), |ui, row| {
        let i = order[row];
        let label = label_cell(ui, RichText::new(FIELD_NAMES[i]).monospace().strong());
        let mut v = shown[i];
        ui.spacing_mut().interact_size.x = 130.0;
        let (changed, editing, gesture) =
            number_field(ui, &mut v, FieldName::LabelledBy(label.id), 9, 0.002, "");
        active |= editing;
        if changed {
            changed_by = changed_by.or(gesture);
            let mut q = shown;
            q[i] = v;
            typed = Some(q);
        }
    });

    let mut edit = None;
    if let Some(q) = typed {
        edit = typed_quaternion(q, snapshot, panel);
    } else if !active {
        panel.quaternion = None;
    }
    if let Some(notice) = panel.notice(View::Quaternion) {
        notice.show(ui);
    }

    let names = Names::of(panel);
    polar_form(ui, rotation, &names);

    ui.horizontal_wrapped(|ui| {
        let half = rotation.polar().half_angle.to_degrees();
        let h = names.half;
        let minus = if names.radians {
            "π − "
        } else {
            "180° − "
        };
        // The notes' reading keeps u and adds π; the polar form after the flip shows the other.
        let readings = format!(
            "half-angle {h} + π = {} about u (the notes' −q = cos(α + π) + u sin(α + π)), or \
             {minus}{h} = {} about −u",
            names.angle(half + 180.0),
            names.angle(180.0 - half)
        );
        let flip = ui.button("−q").on_hover_text(format!(
            "store −q instead of q: the same rotation (q and −q rotate every vector alike), \
             read two ways: {readings}"
        ));
        ui.label("flips the sign of all four numbers");
        if flip.clicked() {
            let negated = rotation.negated();
            panel.quaternion = None;
            panel.set_notice(
                View::Quaternion,
                Notice::info(
                    format!(
                        "Now storing −q, read two ways: {readings}, as the polar form now shows. \
                         The matrix, the Euler angles and the body did not move: q and −q are \
                         the same rotation (the double cover), since v -> q v {} is unchanged \
                         when q changes sign.",
                        names.inverse
                    ),
                    negated.wxyz(),
                ),
            );
            edit = Some(Edit::Rotation(negated));
        }
    });
    edit.map(|e| in_gesture(e, changed_by))
}

/// Turns four typed numbers into an edit, with a notice if they were not unit (or were zero).
fn typed_quaternion(q: [f64; 4], snapshot: &Snapshot, panel: &mut PanelState) -> Option<Edit> {
    let norm = DQuat::from_xyzw(q[1], q[2], q[3], q[0]).length();
    match Rotation::from_quat_wxyz(q) {
        Ok(r) => {
            panel.quaternion = Some(Held {
                values: q,
                rotation: r.wxyz(),
            });
            if (norm - 1.0).abs() > NORM_NOTICE {
                let [w, x, y, z] = r.wxyz();
                panel.set_notice(
                    View::Quaternion,
                    Notice::info(
                        format!(
                            "The numbers typed have |q| = {}, not 1: normalised to q/|q| = \
                             ({}, {}, {}, {}).",
                            fixed(norm, 6),
                            fixed(w, 6),
                            fixed(x, 6),
                            fixed(y, 6),
                            fixed(z, 6)
                        ),
                        r.wxyz(),
                    ),
                );
            } else {
                panel.notices.retain(|(v, _)| *v != View::Quaternion);
            }
            Some(Edit::Rotation(r))
        }
        Err(e) => {
            panel.quaternion = Some(Held {
                values: q,
                rotation: snapshot.quaternion,
            });
            panel.set_notice(
                View::Quaternion,
                Notice::error(
                    format!("{e}: the rotation is unchanged."),
                    snapshot.quaternion,
                ),
            );
            None
        }
    }
}

/// The names the quaternion view uses: rotlab's (θ/2 for the half-angle, so that it is never
/// read as the Euler α; θ for the rotation angle; q*) or the notes' (α, 2α, q⁻¹, radians).
struct Names {
    half: &'static str,
    full: &'static str,
    inverse: &'static str,
    radians: bool,
}

impl Names {
    fn of(panel: &PanelState) -> Names {
        let (half, full, inverse) = match panel.notation {
            Notation::Rotlab => ("θ/2", "θ", "q*"),
            Notation::Notes => ("α", "2α", "q⁻¹"),
        };
        Names {
            half,
            full,
            inverse,
            radians: panel.radians,
        }
    }

    /// A half turn and a whole turn in the panel's unit.
    fn turns(&self) -> (&'static str, &'static str) {
        if self.radians {
            ("π", "2π")
        } else {
            ("180°", "360°")
        }
    }

    /// An angle given in degrees, in the panel's unit.
    fn angle(&self, degrees: f64) -> String {
        super::angle_text(degrees, self.radians, if self.radians { 6 } else { 4 })
    }
}

/// The notes' polar form q = cos α + u sin α, which turns by 2α about u (in rotlab's notation
/// q = cos(θ/2) + u sin(θ/2), turning by θ).
fn polar_form(ui: &mut egui::Ui, rotation: Rotation, names: &Names) {
    let polar = rotation.polar();
    let half = polar.half_angle.to_degrees();
    let (h, f) = (names.half, names.full);
    let form = match h {
        "α" => "q = cos α + u sin α".to_owned(),
        _ => format!("q = cos({h}) + u sin({h})"),
    };
    let heading = ui.label(RichText::new(format!("Polar form: {form}")).strong());
    if h != "α" {
        heading.on_hover_text(
            "The notes call this half-angle α; rotlab writes θ/2, since α is also the first Euler \
             angle (the notes' own notation: the top bar's \"notes' notation\").",
        );
    }
    ui.label(
        RichText::new(format!(
            "u = {}\n{h} = {} (half-angle)\n{f} = {} (rotation angle)",
            triple(polar.axis.to_array(), 6),
            names.angle(half),
            names.angle(2.0 * half)
        ))
        .monospace(),
    );
    let [w, x, y, z] = rotation.wxyz();
    if [x, y, z] == [0.0; 3] && w < 0.0 {
        // The notes' rule "|b| = 0 ⇒ α = 0" covers q = 1 only: for q = −1, α = arccos(−1) = π.
        caption(
            ui,
            &format!(
                "q = −1: |b| = 0, yet {h} = {}, not 0 as the notes' rule \"|b| = 0 ⇒ α = 0\" \
                 says (that rule holds for q = 1 only): −1 = cos π + u sin π for every u. It is \
                 the identity rotation ({f} = {}), and u, shown as x, could be any unit vector.",
                names.angle(180.0),
                names.turns().1
            ),
        );
    } else if half > 90.0 {
        caption(
            ui,
            &format!(
                "{f} > {}: the same as turning {} − {f} the other way about u; −q is half-angle \
                 {h} + π about u (the notes' form) or π − {h} about −u.",
                names.turns().0,
                names.turns().1
            ),
        );
    }
}
