//! The terms the panel and the tour use before explaining them, each with a one-line
//! definition. [`text`] underlines a term where it first appears in a text; hovering it shows the
//! definition, and a tap (touch screens have no hover) or a click opens it in a small popup.

use egui::{RichText, Ui};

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
///
/// The text is one wrapped label (so it lays out, reads and is found like any other label); a term's
/// part of it is underlined, hovering it shows the definition, and a tap or a click on it pins the
/// definition under it until the next click elsewhere.
pub fn text(ui: &mut Ui, text: &str, style: impl Fn(RichText) -> RichText) {
    let pieces = pieces(text);
    if pieces.iter().all(|(_, d)| d.is_none()) {
        ui.label(style(RichText::new(text)));
        return;
    }
    let mut job = egui::text::LayoutJob::default();
    // The terms as ranges of characters (the galley's cursors count characters).
    let mut terms = Vec::new();
    let mut chars = 0;
    for (piece, def) in &pieces {
        let n = piece.chars().count();
        let rich = style(RichText::new(*piece));
        let rich = if let Some(def) = def {
            terms.push((chars, chars + n, *def));
            rich.underline()
        } else {
            rich
        };
        rich.append_to(
            &mut job,
            ui.style(),
            egui::FontSelection::Default,
            egui::Align::Center,
        );
        chars += n;
    }
    // Laid out here rather than added, to know where each term landed in the galley.
    let (at, galley, response) = egui::Label::new(job)
        .sense(egui::Sense::click())
        .selectable(false)
        .layout_in_ui(ui);
    response.widget_info(|| {
        egui::WidgetInfo::labeled(egui::Role::Label, ui.is_enabled(), galley.text())
    });
    if ui.is_rect_visible(response.rect) {
        ui.painter().add(egui::epaint::TextShape::new(
            at,
            galley.clone(),
            ui.visuals().text_color(),
        ));
    }
    let origin = at.to_vec2();
    let rects: Vec<(Vec<egui::Rect>, &str)> = terms
        .iter()
        .map(|&(from, to, def)| (term_rects(&galley, from, to, origin), def))
        .collect();
    let pinned_id = response.id.with("glossary pinned");
    // Stored as an Option (None: nothing pinned), so read back as one.
    let mut pinned: Option<usize> = ui
        .data(|d| d.get_temp::<Option<usize>>(pinned_id))
        .flatten();
    let pointer = ui.input(|i| i.pointer.interact_pos());
    let over = |p: egui::Pos2| {
        rects
            .iter()
            .position(|(r, _)| r.iter().any(|r| r.contains(p)))
    };
    if let Some(k) = response.hover_pos().and_then(over) {
        ui.ctx().set_cursor_icon(egui::CursorIcon::Help);
        if pinned != Some(k) {
            response.clone().on_hover_text(rects[k].1);
        }
    }
    if ui.input(|i| i.pointer.any_click()) {
        pinned = if response.clicked() {
            pointer.and_then(over)
        } else {
            None
        };
    }
    ui.data_mut(|d| d.insert_temp(pinned_id, pinned));
    if let Some((rs, def)) = pinned.and_then(|k| rects.get(k)) {
        let below = rs
            .last()
            .map_or(response.rect.left_bottom(), egui::Rect::left_bottom);
        egui::Area::new(pinned_id.with("area"))
            .order(egui::Order::Tooltip)
            .fixed_pos(below + egui::vec2(0.0, 2.0))
            .constrain(true)
            .show(ui.ctx(), |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.set_max_width(280.0);
                    ui.label(*def);
                });
            });
    }
}

/// Where the characters `from..to` of `galley` lie (one rectangle per row), offset by `origin`.
fn term_rects(
    galley: &egui::Galley,
    from: usize,
    to: usize,
    origin: egui::Vec2,
) -> Vec<egui::Rect> {
    use egui::text::CCursor;
    let start = galley.pos_from_cursor(CCursor::new(from));
    let end = galley.pos_from_cursor(CCursor::new(to));
    let rects = if (start.center().y - end.center().y).abs() < 1.0 {
        vec![egui::Rect::from_min_max(start.min, end.max)]
    } else {
        // The term wraps: the end of the first row and the start of the next.
        vec![
            egui::Rect::from_min_max(start.min, egui::pos2(galley.rect.right(), start.max.y)),
            egui::Rect::from_min_max(egui::pos2(galley.rect.left(), end.min.y), end.max),
        ]
    };
    rects.into_iter().map(|r| r.translate(origin)).collect()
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

    /// The texts painted in a frame's output.
    fn painted(out: &egui::FullOutput) -> Vec<String> {
        fn walk(shape: &egui::Shape, out: &mut Vec<String>) {
            match shape {
                egui::Shape::Vec(v) => v.iter().for_each(|s| walk(s, out)),
                egui::Shape::Text(t) => out.push(t.galley.text().to_owned()),
                _ => {}
            }
        }
        let mut texts = Vec::new();
        for c in &out.shapes {
            walk(&c.shape, &mut texts);
        }
        texts
    }

    #[test]
    fn hovering_a_term_shows_its_definition_and_a_click_pins_it() {
        let ctx = egui::Context::default();
        ctx.global_style_mut(|s| s.interaction.tooltip_delay = 0.0);
        let line = "Rotations here are active.";
        let def = definition("active").expect("in the glossary");
        let label = std::cell::Cell::new(egui::Rect::NOTHING);
        let frame = |events: Vec<egui::Event>, t: f64| {
            let input = egui::RawInput {
                events,
                time: Some(t),
                screen_rect: Some(egui::Rect::from_min_size(
                    egui::Pos2::ZERO,
                    egui::vec2(800.0, 600.0),
                )),
                ..Default::default()
            };
            let mut out = ctx.run_ui(input, |ui| {
                label.set(ui.scope(|ui| text(ui, line, plain)).response.rect);
            });
            out.textures_delta.clear(); // no renderer here
            out
        };
        let out = frame(vec![], 0.0);
        assert!(!painted(&out).iter().any(|t| t == def), "nothing shown yet");
        // "active" ends the line, before the full stop: just left of the label's right end.
        let label = label.get();
        let on_term = egui::pos2(label.right() - 12.0, label.center().y);
        let off_term = egui::pos2(label.left() + 4.0, label.center().y);
        let hover = |p| vec![egui::Event::PointerMoved(p)];
        frame(hover(on_term), 0.1);
        let out = frame(hover(on_term), 0.2);
        assert!(painted(&out).iter().any(|t| t == def), "hover shows it");
        frame(hover(off_term), 0.3);
        let out = frame(hover(off_term), 0.4);
        assert!(
            !painted(&out).iter().any(|t| t == def),
            "not over the plain words"
        );
        let click = |p, pressed| egui::Event::PointerButton {
            pos: p,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        };
        frame(
            vec![egui::Event::PointerMoved(on_term), click(on_term, true)],
            0.5,
        );
        frame(vec![click(on_term, false)], 0.55);
        frame(hover(egui::pos2(700.0, 500.0)), 0.6);
        let out = frame(hover(egui::pos2(700.0, 500.0)), 0.7);
        assert!(painted(&out).iter().any(|t| t == def), "a tap pins it");
        frame(vec![click(egui::pos2(700.0, 500.0), true)], 0.8);
        frame(vec![click(egui::pos2(700.0, 500.0), false)], 0.85);
        let out = frame(vec![], 0.9);
        assert!(
            !painted(&out).iter().any(|t| t == def),
            "a click elsewhere unpins it"
        );
    }
}
