//! Undo and redo by gesture: what the state was before each undoable edit.

use rotlab_core::{EulerConvention, Rotation};

use super::GivenEuler;

/// How many undo entries are remembered.
const UNDO_DEPTH: usize = 256;

/// Names one gesture: a drag of one widget, or one typed entry, from its start to its end. Edits
/// that carry the same gesture one after another are one undo entry; any other edit in between
/// ends it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Gesture(u64);

impl Gesture {
    /// The gesture of `source` (e.g. a widget id) that began at `start` (e.g. the egui pass
    /// number). Two gestures of the same widget begun at different times differ.
    #[must_use]
    pub fn new(source: impl std::hash::Hash, start: u64) -> Self {
        use std::hash::{BuildHasher as _, BuildHasherDefault, DefaultHasher};
        Self(BuildHasherDefault::<DefaultHasher>::default().hash_one((source, start)))
    }
}

/// What an undo step restores.
#[derive(Clone, Copy, Debug)]
pub(super) struct Entry {
    pub(super) rotation: Rotation,
    pub(super) given: Option<GivenEuler>,
    /// The convention before, when the edit changed it too (a preset).
    pub(super) convention: Option<EulerConvention>,
}

/// The undo and redo stacks and the gesture still collecting into the newest entry.
#[derive(Clone, Debug, Default)]
pub(super) struct History {
    undo: Vec<Entry>,
    redo: Vec<Entry>,
    open: Option<Gesture>,
}

impl History {
    /// Records `before` as the state an undo returns to, unless `gesture` continues the gesture
    /// that made the newest entry.
    pub(super) fn record(&mut self, before: Entry, gesture: Option<Gesture>) {
        if gesture.is_some() && gesture == self.open {
            return;
        }
        self.open = gesture;
        if self.undo.len() == UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.undo.push(before);
        self.redo.clear();
    }

    /// Ends the open gesture: the next edit starts a new entry.
    pub(super) fn close(&mut self) {
        self.open = None;
    }

    /// The entry to go back to; `now` goes on the redo stack.
    pub(super) fn undo(&mut self, now: impl FnOnce(&Entry) -> Entry) -> Option<Entry> {
        self.open = None;
        let back = self.undo.pop()?;
        self.redo.push(now(&back));
        Some(back)
    }

    /// The entry to go forward to; `now` goes on the undo stack.
    pub(super) fn redo(&mut self, now: impl FnOnce(&Entry) -> Entry) -> Option<Entry> {
        self.open = None;
        let forward = self.redo.pop()?;
        self.undo.push(now(&forward));
        Some(forward)
    }

    pub(super) fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    pub(super) fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }
}
