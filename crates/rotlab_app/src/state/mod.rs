//! The one source of truth: the rotation being studied and the convention it is shown in.
//!
//! Every view is derived from [`AppState`] each frame. Panels return an [`Edit`]; the app applies
//! edits in one place ([`AppState::apply`]), so undo, the URL fragment and the JS API all see the
//! same changes.

mod options;
mod snapshot;

pub use options::{EmbedMode, LabKind, PanelView, PanelViews};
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
    /// Which views the panel shows (a lecturer's minimal panel).
    Views(PanelViews),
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
    /// The views the panel shows (`&views=…`; all by default).
    pub views: PanelViews,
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
            views: PanelViews::ALL,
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
            Edit::Views(views) => self.views = views,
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
        if let Some(views) = options.views {
            self.apply(Edit::Views(views));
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
        if self.views != PanelViews::ALL {
            f.push_str("&views=");
            let names = self.views.names();
            f.push_str(if names.is_empty() { "none" } else { "" });
            f.push_str(&names.join(","));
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
            "views=euler,nope",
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
        s.apply_fragment(
            "euler=ZYX,12.5,-33,71&lab=interp&lecture=1&embed=euler&views=quaternion,matrix",
        )
        .expect("valid");
        let mut t = AppState::default();
        t.apply_fragment(&s.fragment())
            .expect("own fragment parses");
        assert_eq!(t.world_from_body.wxyz(), s.world_from_body.wxyz());
        assert_eq!(t.convention, s.convention);
        assert_eq!(t.lab, Some(LabKind::Interp));
        assert!(t.lecture);
        assert_eq!(t.embed, Some(EmbedMode::Euler));
        assert_eq!(t.views.names(), ["quaternion", "matrix"]);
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

/// Arbitrary fragments never panic, and a rejected one never changes the state.
#[cfg(test)]
mod fuzz {
    use super::AppState;
    use rotlab_core::SplitMix64;

    const PIECES: [&str; 41] = [
        "q=", "m=", "euler=", "axis=", "angle=", "conv=", "lab=", "lecture=", "embed=", "views=",
        "&", "#", ",", "=", "%2C", "%", "%zz", "1", "-0", "0", "1e308", "1e309", "nan", "inf",
        "-inf", "0.5", "xyz", "ZYX", "zxz", "xyq", "interp", "2d", "tour", "none", "matrix",
        "1,0,0,0", " ", "γ", "\u{0}", "👍", "[1, 2]",
    ];

    fn arbitrary(rng: &mut SplitMix64) -> String {
        let n = (rng.next_u64() % 12) as usize;
        (0..n)
            .map(|_| PIECES[(rng.next_u64() % PIECES.len() as u64) as usize])
            .collect()
    }

    /// Everything a fragment can change.
    fn everything(state: &AppState) -> impl PartialEq + std::fmt::Debug + use<> {
        (
            state.world_from_body.wxyz(),
            state.convention,
            state.lab,
            state.lecture,
            state.embed,
            state.views,
        )
    }

    fn run(cases: u64, seed: u64) {
        let mut rng = SplitMix64::new(seed);
        let mut state = AppState::default();
        state
            .apply_fragment("euler=xyz,10,20,30&lab=interp")
            .expect("valid");
        for _ in 0..cases {
            let s = arbitrary(&mut rng);
            let before = everything(&state);
            match state.apply_fragment(&s) {
                Ok(()) => {}
                Err(message) => {
                    assert!(!message.is_empty(), "empty message for {s:?}");
                    let after = everything(&state);
                    assert_eq!(
                        after, before,
                        "{s:?} was rejected ({message}) but changed the state"
                    );
                }
            }
        }
    }

    #[test]
    fn ten_thousand_arbitrary_fragments() {
        run(10_000, 1);
    }

    /// The long run of `cargo xtask fuzz` (10⁶ fragments).
    #[test]
    #[ignore = "long: run by `cargo xtask fuzz`"]
    fn a_million_arbitrary_fragments() {
        run(1_000_000, 2);
    }
}
