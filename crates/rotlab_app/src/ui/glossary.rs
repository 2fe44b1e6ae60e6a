//! The terms the panel and the tour use before explaining them, each with a one-line
//! definition. [`text`] underlines a term where it first appears in a text; hovering it shows the
//! definition, and a tap (touch screens have no hover) or a click opens it in a small popup.

use egui::{Color32, RichText, Ui};

/// Each term as it is written (matched regardless of ASCII case) and its definition.
pub const TERMS: [(&str, &str); 10] = [
    (
        "active",
        "Active: the rotation moves the body and its vectors; the axes stay put (passive would \
         turn the axes instead).",
    ),
    (
        "column vectors",
        "Column vectors: a vector is a 3×1 column, so R acts from the left, v′ = R v (with row \
         vectors it would be v′ = v Rᵀ).",
    ),
    (
        "right-handed",
        "Right-handed: x × y = z, and a positive angle turns counter-clockwise seen from the \
         axis's tip.",
    ),
    (
        "Tait-Bryan",
        "Tait-Bryan angles: three turns about three different axes (x-y-z, z-y-x, …), like roll, \
         pitch and yaw.",
    ),
    (
        "Proper Euler",
        "Proper Euler angles: the first and the third turn are about the same axis (z-x-z, …).",
    ),
    (
        "extrinsic",
        "Extrinsic: each turn is about an axis of the fixed world frame (lowercase names, xyz).",
    ),
    (
        "intrinsic",
        "Intrinsic: each turn is about an axis of the body, which the turns before have moved \
         (uppercase names, XYZ).",
    ),
    (
        "polar form",
        "Polar form: a unit quaternion written as cos(θ/2) + u sin(θ/2), a half-angle θ/2 and a \
         unit axis u.",
    ),
    (
        "gimbal lock",
        "Gimbal lock: at the middle angle's limit the first and third axes line up, so only their \
         sum (or difference) is determined: one degree of freedom is lost.",
    ),
    (
        "quaternion",
        "Quaternion: four numbers w + xi + yj + zk; a unit one (w² + x² + y² + z² = 1) is a \
         rotation, q and −q the same one.",
    ),
];

/// The definition of `term` (any ASCII case), if the glossary has it.
#[must_use]
pub fn definition(term: &str) -> Option<&'static str> {
    TERMS
        .iter()
        .find(|(t, _)| t.eq_ignore_ascii_case(term))
        .map(|&(_, d)| d)
}

/// The pieces of `text`: (piece, definition) where a piece is the first occurrence of a term.
fn pieces(text: &str) -> Vec<(&str, Option<&'static str>)> {
    // ASCII lowercasing keeps every byte offset, so offsets in `lower` are offsets in `text`.
    let lower = text.to_ascii_lowercase();
    let mut found: Vec<(usize, usize, &'static str)> = TERMS
        .iter()
        .filter_map(|(term, def)| {
            let at = lower.find(&term.to_ascii_lowercase())?;
            // A whole word only ("active" not in "interactive").
            let before = text[..at].chars().next_back();
            let after = text[at + term.len()..].chars().next();
            let word = |c: Option<char>| c.is_some_and(char::is_alphanumeric);
            (!word(before) && !word(after)).then_some((at, at + term.len(), *def))
        })
        .collect();
    found.sort_by_key(|&(at, _, _)| at);
    let mut out = Vec::new();
    let mut from = 0;
    for (at, end, def) in found {
        if at < from {
            continue; // inside a longer term found first
        }
        if at > from {
            out.push((&text[from..at], None));
        }
        out.push((&text[at..end], Some(def)));
        from = end;
    }
    if from < text.len() {
        out.push((&text[from..], None));
    }
    out
}

/// `text` with its glossary terms explained; `style` gives a piece its look (the caller's own:
/// weak for a caption, strong for a heading).
pub fn text(ui: &mut Ui, text: &str, style: impl Fn(RichText) -> RichText) {
    let pieces = pieces(text);
    if pieces.iter().all(|(_, d)| d.is_none()) {
        ui.label(style(RichText::new(text)));
        return;
    }
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 0.0;
        for (piece, def) in pieces {
            let Some(def) = def else {
                ui.label(style(RichText::new(piece)));
                continue;
            };
            let term = ui
                .add(
                    egui::Label::new(style(RichText::new(piece)).underline())
                        .sense(egui::Sense::click()),
                )
                .on_hover_text(def);
            egui::Popup::menu(&term).show(|ui| {
                ui.set_max_width(280.0);
                ui.label(def);
            });
        }
    });
}

/// A term's look in a caption: the weak text colour.
#[must_use]
pub fn weak(text: RichText) -> RichText {
    text.weak()
}

/// No change of look.
#[must_use]
pub fn plain(text: RichText) -> RichText {
    text
}

/// `text` coloured `color`.
pub fn colored(color: Color32) -> impl Fn(RichText) -> RichText {
    move |t| t.color(color)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_term_is_marked_where_it_first_appears_as_a_whole_word() {
        let p = pieces("Active, right-handed, acting on column vectors; interactive, active.");
        let marked: Vec<&str> = p
            .iter()
            .filter(|(_, d)| d.is_some())
            .map(|(s, _)| *s)
            .collect();
        assert_eq!(marked, ["Active", "right-handed", "column vectors"]);
        assert_eq!(p.iter().map(|(s, _)| *s).collect::<String>().len(), 68);
        assert!(
            pieces("nothing to explain")
                .iter()
                .all(|(_, d)| d.is_none())
        );
        assert!(definition("Gimbal Lock").is_some_and(|d| d.starts_with("Gimbal lock:")));
    }
}
