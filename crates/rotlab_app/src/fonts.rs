//! The fonts rotlab draws with: subsets of egui's own Ubuntu Light (proportional) and Hack
//! (monospace), and `DejaVu Sans` for the symbols Ubuntu Light lacks (→ ∘ ‖ ᵀ ⚠ ✓ …). They are a
//! fifth of the size of egui's default fonts, and cover every character the panel writes, so no
//! text shows a missing-glyph box. How they were made: `assets/fonts/subset.py`.

use std::sync::Arc;

use egui::{FontData, FontDefinitions, FontFamily};

const PROPORTIONAL: &str = "Ubuntu Light derivative rotlab";
const MONOSPACE: &str = "Hack (rotlab subset)";
const SYMBOLS: &str = "DejaVu Sans (rotlab subset)";

/// rotlab's font definitions: proportional = Ubuntu Light then `DejaVu Sans`; monospace = Hack,
/// then the same two.
#[must_use]
pub fn definitions() -> FontDefinitions {
    let mut fonts = FontDefinitions::empty();
    for (name, data) in [
        (
            PROPORTIONAL,
            &include_bytes!("../../../assets/fonts/ubuntu-light-derivative-rotlab.ttf")[..],
        ),
        (
            MONOSPACE,
            &include_bytes!("../../../assets/fonts/hack-subset.ttf")[..],
        ),
        (
            SYMBOLS,
            &include_bytes!("../../../assets/fonts/dejavu-sans-subset.ttf")[..],
        ),
    ] {
        fonts
            .font_data
            .insert(name.to_owned(), Arc::new(FontData::from_static(data)));
    }
    let family = |names: &[&str]| names.iter().map(|&n| n.to_owned()).collect();
    fonts
        .families
        .insert(FontFamily::Proportional, family(&[PROPORTIONAL, SYMBOLS]));
    fonts.families.insert(
        FontFamily::Monospace,
        family(&[MONOSPACE, PROPORTIONAL, SYMBOLS]),
    );
    fonts
}

/// Installs [`definitions`] in `ctx` (from the next frame on).
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}
