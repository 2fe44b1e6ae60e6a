//! What a user can ask for outside the panel, and the one table of keyboard shortcuts that both
//! binds the keys and lists them in the "?" overlay.

use egui::{Key, Modifiers};

use crate::state::Edit;

/// Something the user asked for with a key, the top bar or a lab's button.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// A change to the state.
    Edit(Edit),
    /// Lecture mode on or off.
    ToggleLecture,
    /// Show or hide the shortcut overlay.
    ToggleHelp,
    /// Close the shortcut overlay.
    CloseHelp,
    /// Switch between the light and the dark theme.
    ToggleTheme,
    /// Fullscreen on/off.
    ToggleFullscreen,
    /// Save the scene as a PNG file.
    SavePng,
    /// Copy the share link (the page URL with the state's fragment).
    CopyLink,
    /// Next step of the open lab.
    Next,
    /// Previous step of the open lab.
    Previous,
    /// Play or pause the open lab.
    PlayPause,
}

/// One keyboard shortcut: the key with its modifiers, how the overlay writes it, what it does.
#[derive(Clone, Copy, Debug)]
pub struct Shortcut {
    /// The modifiers that must be held (exactly these).
    pub modifiers: Modifiers,
    /// The key.
    pub key: Key,
    /// The key as the overlay writes it, e.g. `Ctrl+Z`.
    pub keys: &'static str,
    /// What it does, in words.
    pub what: &'static str,
    /// What it asks for.
    pub command: Command,
}

const fn plain(key: Key, keys: &'static str, what: &'static str, command: Command) -> Shortcut {
    Shortcut {
        modifiers: Modifiers::NONE,
        key,
        keys,
        what,
        command,
    }
}

/// Every keyboard shortcut, in the overlay's order. Redo comes before undo: Ctrl+Shift+Z must be
/// matched before Ctrl+Z (egui matches Ctrl+Z while Shift is held too).
pub const SHORTCUTS: [Shortcut; 13] = [
    Shortcut {
        modifiers: Modifiers::COMMAND.plus(Modifiers::SHIFT),
        key: Key::Z,
        keys: "Ctrl+Shift+Z",
        what: "redo",
        command: Command::Edit(Edit::Redo),
    },
    Shortcut {
        modifiers: Modifiers::COMMAND,
        key: Key::Z,
        keys: "Ctrl+Z",
        what: "undo the last rotation edit (a whole drag or typed entry)",
        command: Command::Edit(Edit::Undo),
    },
    plain(
        Key::R,
        "R",
        "reset to the identity rotation",
        Command::Edit(Edit::Reset),
    ),
    plain(
        Key::L,
        "L",
        "lecture mode on/off (large type, high contrast)",
        Command::ToggleLecture,
    ),
    plain(Key::T, "T", "light/dark theme", Command::ToggleTheme),
    plain(Key::F, "F", "fullscreen on/off", Command::ToggleFullscreen),
    plain(Key::S, "S", "save the scene as PNG", Command::SavePng),
    plain(Key::C, "C", "copy the share link", Command::CopyLink),
    plain(Key::N, "N", "next step (labs and tour)", Command::Next),
    plain(
        Key::P,
        "P",
        "previous step (labs and tour)",
        Command::Previous,
    ),
    plain(
        Key::Space,
        "Space",
        "play / pause (labs)",
        Command::PlayPause,
    ),
    Shortcut {
        modifiers: Modifiers::SHIFT,
        key: Key::Questionmark,
        keys: "?",
        what: "show this list",
        command: Command::ToggleHelp,
    },
    plain(Key::Escape, "Esc", "close this list", Command::CloseHelp),
];

/// Reads this frame's keyboard shortcuts, in the order of [`SHORTCUTS`] (none while a text field
/// has the keyboard).
#[must_use]
pub fn pressed(ui: &egui::Ui) -> Vec<Command> {
    if ui.ctx().egui_wants_keyboard_input() {
        return Vec::new();
    }
    ui.input_mut(|i| {
        let mut out = Vec::new();
        for shortcut in SHORTCUTS {
            let hit = if shortcut.modifiers == Modifiers::NONE {
                i.consume_key(Modifiers::NONE, shortcut.key)
            } else {
                i.consume_shortcut(&egui::KeyboardShortcut::new(
                    shortcut.modifiers,
                    shortcut.key,
                ))
            };
            // "?" arrives as text on keyboards where it needs no Shift.
            let typed = shortcut.key == Key::Questionmark
                && i.events
                    .iter()
                    .any(|e| matches!(e, egui::Event::Text(t) if t == "?"));
            if hit || typed {
                out.push(shortcut.command);
            }
        }
        out
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_is_bound_once() {
        let mut seen = std::collections::HashSet::new();
        for s in SHORTCUTS {
            assert!(
                seen.insert((s.modifiers.shift, s.modifiers.command, s.key)),
                "{} bound twice",
                s.keys
            );
        }
    }

    #[test]
    fn redo_is_matched_before_undo() {
        let redo = SHORTCUTS.iter().position(|s| s.keys == "Ctrl+Shift+Z");
        let undo = SHORTCUTS.iter().position(|s| s.keys == "Ctrl+Z");
        assert!(redo < undo, "Ctrl+Shift+Z would also match Ctrl+Z");
    }
}
