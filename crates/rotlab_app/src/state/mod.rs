//! The one source of truth: the rotation being studied and the convention it is shown in.
//!
//! Every view is derived from [`AppState`] each frame. Panels return an [`Edit`]; the app applies
//! edits in one place ([`AppState::apply`]), so undo, the URL fragment and the JS API all see the
//! same changes.

mod options;
mod snapshot;

pub use options::{EmbedMode, LabKind};
pub use snapshot::Snapshot;

use rotlab_core::text::{self, FragmentSpec};
use rotlab_core::{EulerConvention, Rotation};

/// How close (radians) the middle Euler angle may come to gimbal lock before the UI warns.
pub const GIMBAL_WARNING: f64 = 1.0_f64.to_radians();

/// How many rotation edits undo remembers.
const UNDO_DEPTH: usize = 256;

/// A change to the state, produced by a view or the JS API and applied by [`AppState::apply`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Edit {
    /// Replace the rotation (undoable).
    Rotation(Rotation),
    /// Show the rotation in another Euler convention (the rotation itself does not change).
    Convention(EulerConvention),
    /// Back to the identity rotation (undoable).
    Reset,
    /// Undo the last rotation edit.
    Undo,
    /// Redo the last undone rotation edit.
    Redo,
    /// Open an experiment (or close it with `None`).
    Lab(Option<LabKind>),
    /// Lecture mode on or off (large type, thick lines, high contrast).
    Lecture(bool),
}

/// The application state that is persisted, shared in the URL and exposed to JS.
#[derive(Clone, Debug)]
pub struct AppState {
    /// The body's orientation: an active rotation taking body coordinates to world coordinates.
    pub world_from_body: Rotation,
    /// The Euler convention the panel and the gimbal use.
    pub convention: EulerConvention,
    /// The open experiment, if any (`&lab=NAME`).
    pub lab: Option<LabKind>,
    /// Lecture mode (`&lecture=1`).
    pub lecture: bool,
    /// Embedded in another page (`&embed=…`): scene only, or scene and one view.
    pub embed: Option<EmbedMode>,
    undo: Vec<Rotation>,
    redo: Vec<Rotation>,
}

impl Default for AppState {
    fn default() -> Self {
        Self {
            world_from_body: Rotation::IDENTITY,
            convention: EulerConvention::NOTES_XYZ,
            lab: None,
            lecture: false,
            embed: None,
            undo: Vec::new(),
            redo: Vec::new(),
        }
    }
}

impl AppState {
    /// Applies one edit.
    pub fn apply(&mut self, edit: Edit) {
        match edit {
            Edit::Rotation(r) => self.set_rotation(r),
            Edit::Convention(c) => self.convention = c,
            Edit::Reset => self.set_rotation(Rotation::IDENTITY),
            Edit::Undo => {
                if let Some(previous) = self.undo.pop() {
                    self.redo.push(self.world_from_body);
                    self.world_from_body = previous;
                }
            }
            Edit::Redo => {
                if let Some(next) = self.redo.pop() {
                    self.undo.push(self.world_from_body);
                    self.world_from_body = next;
                }
            }
            Edit::Lab(lab) => self.lab = lab,
            Edit::Lecture(on) => self.lecture = on,
        }
    }

    fn set_rotation(&mut self, r: Rotation) {
        if r.wxyz() == self.world_from_body.wxyz() {
            return;
        }
        if self.undo.len() == UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.undo.push(self.world_from_body);
        self.redo.clear();
        self.world_from_body = r;
    }

    /// Whether [`Edit::Undo`] would change anything.
    #[must_use]
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether [`Edit::Redo`] would change anything.
    #[must_use]
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// Applies a URL fragment (`q=…`, `m=…`, `euler=SEQ,a,b,c`, `axis=…&angle=…`, `conv=SEQ`,
    /// `lab=NAME`, `lecture=0|1`, `embed=…`; a leading `#` is allowed). Everything is checked
    /// before anything is applied, so the state is unchanged if any part is wrong.
    ///
    /// # Errors
    /// A human-readable message saying what is wrong with the fragment.
    pub fn apply_fragment(&mut self, fragment: &str) -> Result<(), String> {
        let FragmentSpec {
            rotation,
            convention,
            other,
        } = text::parse_fragment(fragment).map_err(|e| e.to_string())?;
        let options = options::FragmentOptions::parse(&other)?;
        if let Some(lab) = options.lab {
            self.apply(Edit::Lab(lab.0));
        }
        if let Some(on) = options.lecture {
            self.apply(Edit::Lecture(on));
        }
        if let Some(embed) = options.embed {
            self.embed = embed.0;
        }
        if let Some(c) = convention {
            self.apply(Edit::Convention(c));
        }
        if let Some(r) = rotation {
            self.apply(Edit::Rotation(r));
        }
        Ok(())
    }

    /// The URL fragment (without `#`) that reproduces this state exactly.
    #[must_use]
    pub fn fragment(&self) -> String {
        let mut f = text::format_fragment(&self.world_from_body, self.convention);
        if let Some(lab) = self.lab {
            f.push_str("&lab=");
            f.push_str(lab.name());
        }
        if self.lecture {
            f.push_str("&lecture=1");
        }
        if let Some(embed) = self.embed {
            f.push_str("&embed=");
            f.push_str(embed.name());
        }
        f
    }

    /// Every view of the rotation, derived now.
    #[must_use]
    pub fn snapshot(&self) -> Snapshot {
        Snapshot::of(self.world_from_body, self.convention)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_fragment_keeps_state() {
        let mut s = AppState::default();
        s.apply_fragment("euler=xyz,30,0,0").expect("valid");
        let before = s.world_from_body.wxyz();
        for bad in [
            "lab=nope",
            "lecture=maybe",
            "embed=sideways",
            "q=1,0,0,0&lab=nope",
            "q=1,2,3",
            "q=0,0,0,0",
            "m=1,0,0,0,1,0,0,0,-1",
            "euler=xyq,1,2,3",
            "foo=1",
            "q=1,0,0,0&m=1",
        ] {
            assert!(s.apply_fragment(bad).is_err(), "{bad} should be rejected");
            assert_eq!(s.world_from_body.wxyz(), before, "{bad} changed the state");
        }
    }

    #[test]
    fn fragment_round_trips_exactly() {
        let mut s = AppState::default();
        s.apply_fragment("euler=ZYX,12.5,-33,71&lab=interp&lecture=1&embed=euler")
            .expect("valid");
        let mut t = AppState::default();
        t.apply_fragment(&s.fragment())
            .expect("own fragment parses");
        assert_eq!(t.world_from_body.wxyz(), s.world_from_body.wxyz());
        assert_eq!(t.convention, s.convention);
        assert_eq!(t.lab, Some(LabKind::Interp));
        assert!(t.lecture);
        assert_eq!(t.embed, Some(EmbedMode::Euler));
    }

    #[test]
    fn undo_redo_walks_history() {
        let mut s = AppState::default();
        let a = Rotation::from_quat_wxyz([1.0, 1.0, 0.0, 0.0]).expect("valid");
        let b = Rotation::from_quat_wxyz([1.0, 0.0, 1.0, 0.0]).expect("valid");
        s.apply(Edit::Rotation(a));
        s.apply(Edit::Rotation(b));
        s.apply(Edit::Undo);
        assert_eq!(s.world_from_body.wxyz(), a.wxyz());
        s.apply(Edit::Undo);
        assert_eq!(s.world_from_body.wxyz(), Rotation::IDENTITY.wxyz());
        assert!(!s.can_undo());
        s.apply(Edit::Redo);
        assert_eq!(s.world_from_body.wxyz(), a.wxyz());
        s.apply(Edit::Reset);
        assert!(!s.can_redo());
    }
}
