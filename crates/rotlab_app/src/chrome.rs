//! Everything around the panel and the scene: the top bar, the "?" overlay of the shortcuts,
//! lecture mode and themes. These produce [`Command`]s; the app carries them out.

use crate::command::{Command, SHORTCUTS};
use crate::state::{AppState, Colors, Edit, LabKind, Notation, PanelView, Part};

/// The top bar's switch to the notes' notation and back (`&notation=notes`).
fn notation_switch(ui: &mut egui::Ui, state: &AppState) -> Option<Command> {
    let notes = state.notation() == Notation::Notes;
    let clicked = ui
        .selectable_label(notes, "notes' notation")
        .on_hover_text(
            "the notes' own symbols: X_α for Rx(α), the half-angle α and 2α for θ, q⁻¹ for q*, \
             radians (&notation=notes)",
        )
        .clicked();
    let next = if notes {
        Notation::Rotlab
    } else {
        Notation::Notes
    };
    clicked.then_some(Command::Edit(Edit::Notation(next)))
}

/// The menu bar: labs, undo/redo/reset, lecture mode, export, help, version.
pub fn top_bar(ui: &mut egui::Ui, state: &AppState) -> Vec<Command> {
    let mut out = Vec::new();
    ui.horizontal_wrapped(|ui| {
        ui.strong("rotlab");
        lab_menu(ui, state, &mut out);
        views_menu(ui, state, &mut out);
        let panel = if state.shows(Part::Panel) {
            "Hide panel"
        } else {
            "Show panel"
        };
        if ui
            .button(panel)
            .on_hover_text("more room for the scene (H; &panel=0 in a link)")
            .clicked()
        {
            out.push(Command::TogglePart(Part::Panel));
        }
        out.extend(notation_switch(ui, state));
        let mut button =
            |ui: &mut egui::Ui, enabled: bool, label: &str, hint: &str, command: Command| {
                if ui
                    .add_enabled(enabled, egui::Button::new(label))
                    .on_hover_text(hint)
                    .clicked()
                {
                    out.push(command);
                }
            };
        button(
            ui,
            state.can_undo(),
            "Undo",
            "Ctrl+Z",
            Command::Edit(Edit::Undo),
        );
        button(
            ui,
            state.can_redo(),
            "Redo",
            "Ctrl+Shift+Z",
            Command::Edit(Edit::Redo),
        );
        button(
            ui,
            true,
            "Reset",
            "back to the identity rotation (R)",
            Command::Edit(Edit::Reset),
        );
        let lecture = if state.lecture() {
            "Lecture: on"
        } else {
            "Lecture: off"
        };
        button(
            ui,
            true,
            lecture,
            "large type and high contrast for a projector (L)",
            Command::ToggleLecture,
        );
        button(ui, true, "Theme", "light/dark (T)", Command::ToggleTheme);
        button(
            ui,
            true,
            "Save PNG",
            "save the scene as a PNG image (S)",
            Command::SavePng,
        );
        button(
            ui,
            true,
            "Copy link",
            "copy a link that reproduces this rotation exactly (C)",
            Command::CopyLink,
        );
        button(ui, true, "?", "keyboard shortcuts (?)", Command::ToggleHelp);
        ui.weak(version());
    });
    out
}

/// The Lab menu: every lab by a name in words (the tour first, then "no lab").
fn lab_menu(ui: &mut egui::Ui, state: &AppState, out: &mut Vec<Command>) {
    let current = state.lab().map_or("Labs and tour", LabKind::title);
    // from_label gives the menu its accessible name ("Lab", shown beside it). The tour comes
    // first: it is where a newcomer starts.
    egui::ComboBox::from_label("Lab")
        .selected_text(current)
        .width(190.0)
        .show_ui(ui, |ui| {
            let tour_first = std::iter::once(LabKind::Tour)
                .chain(LabKind::ALL.into_iter().filter(|&l| l != LabKind::Tour));
            for lab in tour_first {
                if ui
                    .selectable_label(state.lab() == Some(lab), lab.title())
                    .on_hover_text(format!("&lab={}", lab.name()))
                    .clicked()
                {
                    out.push(Command::Edit(Edit::Lab(Some(lab))));
                }
            }
            ui.separator();
            if ui
                .selectable_label(state.lab().is_none(), "No lab: the rotation only")
                .clicked()
            {
                out.push(Command::Edit(Edit::Lab(None)));
            }
        });
}

/// The Views menu: the panel's views and the page's parts, ticked on and off; it stays open while
/// boxes are ticked (a click outside closes it).
fn views_menu(ui: &mut egui::Ui, state: &AppState, out: &mut Vec<Command>) {
    // The menu stays open while boxes are ticked; a click outside closes it.
    let stays_open = egui::containers::menu::MenuConfig::new()
        .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside);
    egui::containers::menu::MenuButton::new("Views")
        .config(stays_open)
        .ui(ui, |ui| {
            ui.label("Show in the panel:");
            for view in PanelView::ALL {
                let mut on = state.views().contains(view);
                if ui.checkbox(&mut on, view.name()).changed() {
                    out.push(Command::Edit(Edit::Views(state.views().with(view, on))));
                }
            }
            ui.separator();
            ui.label("Show:");
            for part in Part::ALL {
                let mut on = state.shows(part);
                if ui.checkbox(&mut on, part.what()).changed() {
                    out.push(Command::Edit(Edit::Show(part, on)));
                }
            }
            let mut safe = state.colors() == Colors::Safe;
            if ui
                .checkbox(&mut safe, "colour-blind-safe colours")
                .on_hover_text(
                    "Okabe–Ito orange, bluish green and sky blue, dashed rings (&colors=safe; on by default in lecture mode)",
                )
                .changed()
            {
                let colors = if safe { Colors::Safe } else { Colors::Usual };
                out.push(Command::Edit(Edit::Colors(Some(colors))));
            }
        })
        .0
        .on_hover_text(
            "choose the views of the panel and the scene's overlays: a minimal page for a lecture (&views=…, &panel=0, &axisangle=0, &ghost=0)",
        );
}

/// "rotlab 0.1.0 (build …)", shown in the UI so a bug report can name the build.
#[must_use]
pub fn version() -> String {
    format!(
        "rotlab {} ({})",
        env!("CARGO_PKG_VERSION"),
        option_env!("ROTLAB_BUILD").unwrap_or("dev build")
    )
}

/// The card of a first visit: what rotlab is and where to start. `Some(true)` when the tour is
/// chosen, `Some(false)` when the card is dismissed, `None` while it waits.
#[must_use]
pub fn welcome_card(ctx: &egui::Context) -> Option<bool> {
    let mut answer = None;
    let mut open = true;
    egui::Window::new("Welcome to rotlab")
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            ui.set_max_width(360.0);
            ui.label(
                "One rotation, shown every way at once: a matrix, Euler angles, a quaternion \
                 and the body in 3D. Change any of them and the others follow.",
            );
            ui.label("New to rotations? The tour goes step by step, from matrices to gimbal lock.");
            ui.horizontal(|ui| {
                if ui.button("Start the tour").clicked() {
                    answer = Some(true);
                }
                if ui.button("Explore on my own").clicked() {
                    answer = Some(false);
                }
            });
            ui.weak("Drag a ring or the aircraft to turn it; ? lists the keys.");
        });
    if open { answer } else { Some(false) }
}

/// The "?" overlay listing the keyboard shortcuts.
pub fn help_window(ctx: &egui::Context, open: &mut bool) {
    egui::Window::new("Keyboard shortcuts")
        .open(open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            egui::Grid::new("shortcuts")
                .num_columns(2)
                .striped(true)
                .show(ui, |ui| {
                    for shortcut in SHORTCUTS {
                        ui.monospace(shortcut.keys);
                        ui.label(shortcut.what);
                        ui.end_row();
                    }
                });
            ui.label(
                "Mouse: drag a ring to turn its angle (hold Ctrl for 5° steps), the body to turn \
                 it (arcball), the tip of u to move the axis, the end of the θ arc to change the \
                 angle; drag empty space, or anything with Shift held, to orbit.",
            );
            ui.label(
                "Touch: one finger on a handle turns it, elsewhere it orbits the scene; two \
                 fingers pinch to zoom; double-tap resets the view.",
            );
            ui.label(
                "Keyboard: Tab and Shift+Tab move between every control (the focused one is \
                 outlined); Enter or Space presses a button; the arrow keys move a focused \
                 slider. Nothing plays by itself: every animation waits for Play or Space.",
            );
        });
}

/// Applies the theme and, in lecture mode, large type and high contrast. Cheap; runs every frame.
pub fn apply_style(ctx: &egui::Context, lecture: bool, dark: bool) {
    let zoom = if lecture { LECTURE_ZOOM } else { 1.0 };
    if (ctx.zoom_factor() - zoom).abs() > f32::EPSILON {
        ctx.set_zoom_factor(zoom);
    }
    let theme = if dark {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    };
    if ctx.theme() != theme {
        ctx.set_theme(theme);
    }
    // Text and secondary text readable in both themes (palette: at least 4.5:1).
    // The warnings' red too: egui's pure red is 4.3:1 on the dark panel and 3.8:1 on the light one.
    for (theme, text, weak, error) in [
        (
            egui::Theme::Dark,
            crate::palette::TEXT_ON_DARK,
            crate::palette::WEAK_TEXT_ON_DARK,
            crate::palette::ERROR_ON_DARK,
        ),
        (
            egui::Theme::Light,
            crate::palette::TEXT_ON_LIGHT,
            crate::palette::WEAK_TEXT_ON_LIGHT,
            crate::palette::ERROR_ON_LIGHT,
        ),
    ] {
        if ctx.style_of(theme).visuals.weak_text_color != Some(weak) {
            ctx.style_mut_of(theme, |style| {
                style.visuals.widgets.noninteractive.fg_stroke.color = text;
                style.visuals.weak_text_color = Some(weak);
                style.visuals.error_fg_color = error;
                // A visible focus ring for keyboard users: egui draws a focused widget with
                // its `active` look; a 2-point outline in the selection colour.
                let ring = style.visuals.selection.stroke.color;
                style.visuals.widgets.active.bg_stroke = egui::Stroke::new(2.0, ring);
            });
        }
    }
    let contrast = if lecture {
        Some(if dark {
            crate::palette::LECTURE_TEXT_ON_DARK
        } else {
            crate::palette::LECTURE_TEXT_ON_LIGHT
        })
    } else {
        None
    };
    if ctx.global_style().visuals.override_text_color != contrast {
        ctx.all_styles_mut(|style| {
            style.visuals.override_text_color = contrast;
            let stroke = if lecture { 2.0 } else { 1.0 };
            style.visuals.widgets.inactive.fg_stroke.width = stroke;
            style.visuals.widgets.hovered.fg_stroke.width = stroke;
            style.visuals.widgets.active.fg_stroke.width = stroke;
            style.visuals.selection.stroke.width = stroke;
        });
    }
}

/// How much larger everything is drawn in lecture mode.
pub const LECTURE_ZOOM: f32 = 1.4;

#[cfg(test)]
mod tests {
    use crate::palette::contrast_ratio;

    /// Text and secondary text (the convention's description, the angle ranges, the hints) against
    /// the panel's background: at least 4.5:1 in both themes, as egui will draw them.
    #[test]
    fn text_contrast_is_at_least_4_5_to_1_in_both_themes() {
        let ctx = egui::Context::default();
        for dark in [true, false] {
            super::apply_style(&ctx, false, dark);
            let style = ctx.global_style();
            let v = &style.visuals;
            assert_eq!(v.dark_mode, dark);
            for (what, color) in [
                ("text", v.text_color()),
                ("weak", v.weak_text_color()),
                ("error", v.error_fg_color),
            ] {
                let ratio = contrast_ratio(color, v.panel_fill);
                assert!(
                    ratio >= 4.5,
                    "{what} text on the {} panel: {ratio:.2}:1",
                    if dark { "dark" } else { "light" }
                );
            }
            // The secondary text stays secondary.
            assert!(
                contrast_ratio(v.weak_text_color(), v.panel_fill)
                    < contrast_ratio(v.text_color(), v.panel_fill)
            );
        }
    }

    #[test]
    fn contrast_ratio_matches_wcag_examples() {
        let ratio = contrast_ratio(egui::Color32::BLACK, egui::Color32::WHITE);
        assert!((ratio - 21.0).abs() < 0.01, "{ratio}");
        // #777 on white: 4.48:1 (the classic just-failing grey).
        let ratio = contrast_ratio(egui::Color32::from_gray(0x77), egui::Color32::WHITE);
        assert!((ratio - 4.48).abs() < 0.01, "{ratio}");
    }
}
