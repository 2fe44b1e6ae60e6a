//! Maths in the labs' text with real superscripts and subscripts. The source strings keep a
//! plain markup, `e^(iθ)`, `X_(−α)`, `M_θ`, `q_A`, `M_{π/6}`, and [`job`] lays the raised or
//! lowered part in a smaller font (Unicode has no superscript θ or subscript θ, and the fonts no
//! superscript i). `^T` and `^-1` become the characters `ᵀ` and `⁻¹`, which the fonts have.

use egui::text::{LayoutJob, TextFormat};
use egui::{Align, Color32, FontId};

/// The size of a raised or lowered part, as a share of the text's.
const SCRIPT_SIZE: f32 = 0.7;

/// One piece of the text: plain, raised or lowered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Place {
    Base,
    Sup,
    Sub,
}

/// Splits `text` at its `^…` and `_…` markup: `^(…)`, `_(…)`, `_{…}` (balanced brackets, which
/// are dropped) or one character after `^` or `_`.
fn pieces(text: &str) -> Vec<(Place, String)> {
    let mut out: Vec<(Place, String)> = Vec::new();
    let mut push = |place: Place, s: &str| match out.last_mut() {
        Some((p, t)) if *p == place => t.push_str(s),
        _ => out.push((place, s.to_owned())),
    };
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let place = match c {
            '^' => Place::Sup,
            '_' => Place::Sub,
            _ => Place::Base,
        };
        if place == Place::Base || i + 1 == chars.len() {
            push(Place::Base, &c.to_string());
            i += 1;
            continue;
        }
        let open = chars[i + 1];
        let close = match open {
            '(' => Some(')'),
            '{' => Some('}'),
            _ => None,
        };
        if let Some(close) = close {
            let mut depth = 0;
            let mut end = None;
            for (k, &d) in chars.iter().enumerate().skip(i + 1) {
                if d == open {
                    depth += 1;
                } else if d == close {
                    depth -= 1;
                    if depth == 0 {
                        end = Some(k);
                        break;
                    }
                }
            }
            if let Some(end) = end {
                let inner: String = chars[i + 2..end].iter().collect();
                push_script(&mut push, place, &inner);
                i = end + 1;
                continue;
            }
            push(Place::Base, &c.to_string());
            i += 1;
            continue;
        }
        // One character; `^-1` and `^−1` as a whole.
        let minus_one =
            place == Place::Sup && matches!(open, '-' | '−') && chars.get(i + 2) == Some(&'1');
        if minus_one {
            push(Place::Base, "⁻¹");
            i += 3;
        } else {
            push_script(&mut push, place, &open.to_string());
            i += 2;
        }
    }
    out
}

/// A raised or lowered `inner`, as the Unicode character where there is one (`ᵀ`, `⁻¹`).
fn push_script(push: &mut impl FnMut(Place, &str), place: Place, inner: &str) {
    match (place, inner) {
        (Place::Sup, "T") => push(Place::Base, "ᵀ"),
        (Place::Sup, "-1" | "−1") => push(Place::Base, "⁻¹"),
        _ => push(place, inner),
    }
}

/// `text` with its markup laid out as superscripts and subscripts, in `font` and `color`, wrapped
/// at `wrap_width` (`f32::INFINITY` for none).
#[must_use]
pub fn job(text: &str, font: &FontId, color: Color32, wrap_width: f32) -> LayoutJob {
    let mut job = LayoutJob::default();
    job.wrap.max_width = wrap_width;
    let small = FontId::new(font.size * SCRIPT_SIZE, font.family.clone());
    for (place, piece) in pieces(text) {
        let format = match place {
            Place::Base => TextFormat::simple(font.clone(), color),
            Place::Sup => TextFormat {
                valign: Align::TOP,
                ..TextFormat::simple(small.clone(), color)
            },
            Place::Sub => TextFormat {
                valign: Align::BOTTOM,
                ..TextFormat::simple(small.clone(), color)
            },
        };
        job.append(&piece, 0.0, format);
    }
    job
}

/// A label of `text` in the body font (or monospace), its markup laid out, wrapped to the width.
pub fn label(ui: &mut egui::Ui, text: &str, monospace: bool) -> egui::Response {
    let style = if monospace {
        egui::TextStyle::Monospace
    } else {
        egui::TextStyle::Body
    };
    let font = style.resolve(ui.style());
    let color = ui.visuals().text_color();
    ui.label(job(text, &font, color, ui.available_width()))
}

/// A label of `text` in the body font and the strong colour, its markup laid out.
pub fn strong(ui: &mut egui::Ui, text: &str) -> egui::Response {
    let font = egui::TextStyle::Body.resolve(ui.style());
    let color = ui.visuals().strong_text_color();
    ui.label(job(text, &font, color, ui.available_width()))
}

/// A label of `text` in the body font and `color`, its markup laid out.
pub fn colored(ui: &mut egui::Ui, color: Color32, text: &str) -> egui::Response {
    let font = egui::TextStyle::Body.resolve(ui.style());
    ui.label(job(text, &font, color, ui.available_width()))
}

/// A heading of `text`, its markup laid out.
pub fn heading(ui: &mut egui::Ui, text: &str) -> egui::Response {
    let font = egui::TextStyle::Heading.resolve(ui.style());
    let color = ui.visuals().strong_text_color();
    ui.label(job(text, &font, color, ui.available_width()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The text `text` reads as with its markup laid out (what a screen reader gets).
    fn plain(text: &str) -> String {
        pieces(text).into_iter().map(|(_, s)| s).collect()
    }

    #[test]
    fn markup_becomes_raised_and_lowered_pieces() {
        assert_eq!(
            pieces("e^(i(φ+θ)) and M_θ v"),
            vec![
                (Place::Base, "e".to_owned()),
                (Place::Sup, "i(φ+θ)".to_owned()),
                (Place::Base, " and M".to_owned()),
                (Place::Sub, "θ".to_owned()),
                (Place::Base, " v".to_owned()),
            ]
        );
        assert_eq!(plain("R^T R = I, R^-1 = R^T"), "Rᵀ R = I, R⁻¹ = Rᵀ");
        assert_eq!(plain("X_(−α)Y_(−β)"), "X−αY−β");
        assert_eq!(plain("M_{π/6}(1, 0)"), "Mπ/6(1, 0)");
        assert_eq!(plain("q_A·q_B"), "qA·qB");
        // Nothing to lay out, or a lone caret: the text as it is.
        assert_eq!(plain("a − b, 2^"), "a − b, 2^");
        assert_eq!(pieces("x^(open").len(), 1);
    }
}
