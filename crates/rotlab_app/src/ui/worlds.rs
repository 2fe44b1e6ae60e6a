//! "Whose world are you in?": the frame preset, the active/passive reading and the quaternion
//! convention (`&frame=`, `&reading=`, `&quat=`), and the one rotation's numbers as that world
//! writes them: its matrix, its quaternion in its order and product, and its own Euler angles
//! with their names. Every number comes from the core (`Frame`, `conventions`); the body does not
//! move when the world changes.

use egui::RichText;
use rotlab_core::conventions::{MatrixLayout, QuatLayout, QuatProduct, Reading};
use rotlab_core::text::QuatOrder;
use rotlab_core::{Axis, Frame, Rotation};

use super::{PanelState, caption};
use crate::state::{Edit, Worlds};

/// Accessible name of the frame preset picker.
pub const FRAME_NAME: &str = "frame preset";

/// Shortest text for a shown number (4 decimals, no "-0").
fn show(x: f64) -> String {
    let s = format!("{:.4}", x + 0.0);
    if s == "-0.0000" {
        "0.0000".to_owned()
    } else {
        s
    }
}

pub(super) fn show_worlds(
    ui: &mut egui::Ui,
    rotation: Rotation,
    worlds: Worlds,
    panel: &mut PanelState,
) -> Option<Edit> {
    let mut edit = None;
    let mut frame = worlds.frame;
    ui.horizontal_wrapped(|ui| {
        ui.label("Frame");
        egui::ComboBox::from_id_salt(FRAME_NAME)
            .selected_text(frame.name())
            .show_ui(ui, |ui| {
                for f in Frame::ALL {
                    ui.selectable_value(&mut frame, f, f.name())
                        .on_hover_text(f.describe());
                }
            })
            .response
            .on_hover_text("whose axes the numbers below are written in");
    });
    if frame != worlds.frame {
        edit = Some(Edit::Frame(frame));
    }
    caption(ui, &frame.describe());
    let mut reading = worlds.reading;
    let mut product = worlds.quat;
    ui.horizontal_wrapped(|ui| {
        ui.label("Reading");
        ui.selectable_value(&mut reading, Reading::Active, "active")
            .on_hover_text("the numbers turn vectors: the body moves, the frame stays");
        ui.selectable_value(&mut reading, Reading::Passive, "passive")
            .on_hover_text(
                "the numbers change coordinates: the frame turns, the vector stays (the \
                 transpose; aerospace's DCM, MATLAB's angle2dcm)",
            );
        ui.label("  q");
        ui.selectable_value(&mut product, QuatProduct::Hamilton, "Hamilton")
            .on_hover_text(QuatProduct::Hamilton.describe());
        ui.selectable_value(&mut product, QuatProduct::Jpl, "JPL")
            .on_hover_text(QuatProduct::Jpl.describe());
        ui.selectable_value(&mut panel.scalar_last, false, "scalar first");
        ui.selectable_value(&mut panel.scalar_last, true, "scalar last");
    });
    if reading != worlds.reading {
        edit = Some(Edit::Reading(reading));
    }
    if product != worlds.quat {
        edit = Some(Edit::QuatConvention(product));
    }
    caption(
        ui,
        match reading {
            Reading::Active => {
                "Active: v′ = M·v turns vectors; in the scene the body moves and the frame stays."
            }
            Reading::Passive => {
                "Passive: the same rotation as a change of coordinates: the matrix shown is the \
                 transpose, taking world coordinates to the turned frame's; in the scene the \
                 body stays and the frame axes turn."
            }
        },
    );

    show_numbers(ui, rotation, frame, reading, product, panel.scalar_last);
    show_composition(ui, rotation, product);
    edit
}

/// The product's effect on composition, on the numbers: the current rotation S after a quarter
/// turn T about z, in rotlab's axes (w, x, y, z). In either convention `q_S ⊗ q_T` of that
/// convention's numbers gives the numbers of S∘T ("T first"); multiplying the same numbers with
/// the other product gives the numbers of T∘S.
fn show_composition(ui: &mut egui::Ui, s: Rotation, product: QuatProduct) {
    let t = Rotation::elementary(Axis::Z, std::f64::consts::FRAC_PI_2);
    let (text, hover) = composition_lines(s, t, product);
    ui.label(RichText::new(text).monospace())
        .on_hover_text(hover);
}

/// The two lines [`show_composition`] shows: the product of the numbers and what it is.
fn composition_lines(s: Rotation, t: Rotation, product: QuatProduct) -> (String, String) {
    let (qs, qt) = (product.numbers(&s), product.numbers(&t));
    let composed = product.multiply(qs, qt);
    let other = match product {
        QuatProduct::Hamilton => QuatProduct::Jpl,
        QuatProduct::Jpl => QuatProduct::Hamilton,
    };
    let swapped = other.multiply(qs, qt);
    let list = |q: [f64; 4]| q.map(show).join(", ");
    let name = match product {
        QuatProduct::Hamilton => "Hamilton",
        QuatProduct::Jpl => "JPL",
    };
    (
        format!(
            "S∘T, T = 90° about z (rotlab's axes): q_S ⊗ q_T = ({})",
            list(composed)
        ),
        format!(
            "With {name} numbers (rotlab's axes, w x y z), {name}'s product q_S ⊗ q_T gives the \
             numbers of S∘T: T first, then S. The other product of the same numbers gives ({}), \
             the numbers of T∘S: mixing the conventions silently swaps the order. {}",
            list(swapped),
            product.describe()
        ),
    )
}

/// The rotation's matrix, quaternion and own Euler angles as `frame` writes them.
fn show_numbers(
    ui: &mut egui::Ui,
    rotation: Rotation,
    frame: Frame,
    reading: Reading,
    product: QuatProduct,
    scalar_last: bool,
) {
    let in_frame = frame.rotation_in(&rotation);
    let layout = MatrixLayout {
        reading,
        ..MatrixLayout::ROTLAB
    };
    let m = layout.write(&in_frame);
    // Monospace rows rather than a Grid: a new Grid costs the first frame a second layout pass.
    let rows: Vec<String> = m
        .chunks(3)
        .map(|row| {
            row.iter()
                .map(|x| format!("{:>8}", show(*x)))
                .collect::<Vec<_>>()
                .concat()
        })
        .collect();
    ui.label(RichText::new(rows.join("\n")).monospace());
    let order = if scalar_last {
        QuatOrder::Xyzw
    } else {
        QuatOrder::Wxyz
    };
    let q = QuatLayout {
        reading,
        product,
        order,
    }
    .write(&in_frame);
    let names = match order {
        QuatOrder::Wxyz => "(w, x, y, z)",
        QuatOrder::Xyzw => "(x, y, z, w)",
    };
    ui.label(RichText::new(format!("q {names} = ({})", q.map(show).join(", "))).monospace());
    let e = frame.euler();
    let angles = frame.to_euler(&rotation).angles;
    let text: Vec<String> = e
        .names
        .iter()
        .zip(angles)
        .map(|(n, a)| format!("{n} {}°", show(a.to_degrees())))
        .collect();
    ui.label(RichText::new(text.join(", ")).monospace())
        .on_hover_text(format!(
            "{}: in {}'s axes, {} ({} in its own coordinates)",
            e.call,
            frame.name(),
            e.convention.describe(),
            e.convention
        ));
    caption(ui, &format!("as {}", e.call));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 20 item 3: what each product does to composition order, on the numbers.
    #[test]
    fn each_product_composes_its_own_numbers_in_the_matrix_order() {
        let s = Rotation::elementary(Axis::X, 0.7);
        let t = Rotation::elementary(Axis::Z, std::f64::consts::FRAC_PI_2);
        for product in [QuatProduct::Hamilton, QuatProduct::Jpl] {
            let (line, hover) = composition_lines(s, t, product);
            let st = product.numbers(&(s * t)).map(show).join(", ");
            let ts = product.numbers(&(t * s)).map(show).join(", ");
            assert_ne!(st, ts);
            assert!(line.contains(&format!("({st})")), "{line} vs {st}");
            assert!(hover.contains(&format!("({ts})")), "{hover} vs {ts}");
        }
    }
}
