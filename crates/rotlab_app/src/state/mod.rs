//! The one source of truth: the rotation being studied and the convention it is shown in.
//!
//! Every view is derived from [`AppState`] each frame. Views push [`Edit`]s into one ordered
//! queue per frame ([`Edits`]); the app applies all of them, in order, in one place
//! ([`AppState::apply`]), so undo, the URL fragment and the JS API all see the same changes.
//!
//! Undo works per gesture: edits that carry the same [`Gesture`], one after another, are one undo
//! entry (a slider drag, a typed field until Enter or blur). A [`Preset`] sets the rotation, the
//! convention and the lab at once: one edit, one undo entry.

pub mod api;
mod edit;
mod history;
mod options;
mod snapshot;

pub use edit::{Edit, Edits, FragmentError, GivenEuler, Preset, Target, Worlds};
pub use history::Gesture;
pub use options::{Colors, EmbedMode, LabKind, Notation, PanelView, PanelViews, Part};
pub use snapshot::Snapshot;

use rotlab_core::text::{self, FragmentSpec};
use rotlab_core::{EulerConvention, Rotation};

use history::{Entry, History};

/// How close (radians) the middle Euler angle may come to gimbal lock before the UI warns.
pub const GIMBAL_WARNING: f64 = 1.0_f64.to_radians();

/// The application state that is persisted, shared in the URL and exposed to JS. Its fields are
/// private: everything changes through [`AppState::apply`].
#[derive(Clone, Debug)]
pub struct AppState {
    /// The body's orientation: an active rotation taking body coordinates to world coordinates.
    world_from_body: Rotation,
    /// The Euler convention the panel and the gimbal use.
    convention: EulerConvention,
    /// The Euler angles that made `world_from_body`, when a user gave them (cleared by any other
    /// change of the rotation).
    given: Option<GivenEuler>,
    lab: Option<LabKind>,
    lecture: bool,
    embed: Option<EmbedMode>,
    views: PanelViews,
    /// The [`Part`]s hidden (bits of [`Part::bit`]; none by default).
    hidden: u8,
    /// The colours chosen (`&colors=…`), if any.
    colors: Option<Colors>,
    notation: Notation,
    worlds: Worlds,
    history: History,
}

impl Default for AppState {
    fn default() -> Self {
        Self {
            world_from_body: Rotation::IDENTITY,
            convention: EulerConvention::NOTES_XYZ,
            given: None,
            lab: None,
            lecture: false,
            embed: None,
            views: PanelViews::ALL,
            hidden: 0,
            colors: None,
            notation: Notation::Rotlab,
            worlds: Worlds::default(),
            history: History::default(),
        }
    }
}

impl AppState {
    /// The body's orientation: an active rotation taking body coordinates to world coordinates.
    #[must_use]
    pub fn world_from_body(&self) -> Rotation {
        self.world_from_body
    }

    /// The Euler convention the panel and the gimbal use.
    #[must_use]
    pub fn convention(&self) -> EulerConvention {
        self.convention
    }

    /// The open experiment, if any (`&lab=NAME`).
    #[must_use]
    pub fn lab(&self) -> Option<LabKind> {
        self.lab
    }

    /// Lecture mode (`&lecture=1`).
    #[must_use]
    pub fn lecture(&self) -> bool {
        self.lecture
    }

    /// Embedded in another page (`&embed=…`): scene only, or scene and one view.
    #[must_use]
    pub fn embed(&self) -> Option<EmbedMode> {
        self.embed
    }

    /// The views the panel shows (`&views=…`; all by default).
    #[must_use]
    pub fn views(&self) -> PanelViews {
        self.views
    }

    /// The colours of the axes and the angles: the ones chosen (`&colors=…`), else the
    /// colour-blind-safe ones in lecture mode (a projector's audience) and the usual ones
    /// otherwise.
    #[must_use]
    pub fn colors(&self) -> Colors {
        self.colors.unwrap_or(if self.lecture {
            Colors::Safe
        } else {
            Colors::Usual
        })
    }

    /// Whether `part` of the page is shown (`&panel=0`, `&axisangle=0`, `&ghost=0` hide them).
    #[must_use]
    pub fn shows(&self, part: Part) -> bool {
        self.hidden & part.bit() == 0
    }

    /// The panel's notation (`&notation=notes`: the notes' own).
    #[must_use]
    pub fn notation(&self) -> Notation {
        self.notation
    }

    /// Whose world the numbers are shown in (`&frame=`, `&reading=`, `&quat=`).
    #[must_use]
    pub fn worlds(&self) -> Worlds {
        self.worlds
    }

    /// The Euler angles (degrees, in [`Self::convention`]) the panel shows and `rotlab.state()`
    /// reports: the ones a user gave, while they still make the rotation and lie in the
    /// convention's ranges; else the ones derived from the rotation.
    #[must_use]
    pub fn euler_degrees(&self) -> [f64; 3] {
        self.given_in_convention().map_or_else(
            || {
                self.world_from_body
                    .to_euler(self.convention)
                    .angles
                    .map(f64::to_degrees)
            },
            |g| g.degrees,
        )
    }

    fn given_in_convention(&self) -> Option<GivenEuler> {
        self.given
            .filter(|g| g.convention == self.convention && g.in_range())
    }

    /// Applies one edit.
    pub fn apply(&mut self, edit: Edit) {
        if !matches!(edit, Edit::Gesture(..)) {
            self.history.close();
        }
        match edit {
            Edit::Rotation(r) => self.set(Target::Rotation(r), None, None),
            Edit::Euler(given) => self.set(Target::Euler(given), None, None),
            Edit::Gesture(gesture, target) => self.set(target, None, Some(gesture)),
            Edit::Preset(preset) => {
                if let Some(target) = preset.rotation {
                    self.set(target, preset.convention, None);
                } else if let Some(c) = preset.convention {
                    self.convention = c;
                }
                if let Some(lab) = preset.lab {
                    self.lab = lab;
                }
            }
            Edit::Convention(c) => self.convention = c,
            Edit::Reset => self.set(Target::Rotation(Rotation::IDENTITY), None, None),
            Edit::Undo => {
                let now = (self.world_from_body, self.given, self.convention);
                if let Some(back) = self.history.undo(|back| entry(now, back)) {
                    self.restore(back);
                }
            }
            Edit::Redo => {
                let now = (self.world_from_body, self.given, self.convention);
                if let Some(forward) = self.history.redo(|forward| entry(now, forward)) {
                    self.restore(forward);
                }
            }
            Edit::Lab(lab) => self.lab = lab,
            Edit::Lecture(on) => self.lecture = on,
            Edit::Views(views) => self.views = views,
            Edit::Embed(embed) => self.embed = embed,
            Edit::Show(part, true) => self.hidden &= !part.bit(),
            Edit::Show(part, false) => self.hidden |= part.bit(),
            Edit::Colors(colors) => self.colors = colors,
            Edit::Notation(notation) => self.notation = notation,
            Edit::Frame(frame) => self.worlds.frame = frame,
            Edit::Reading(reading) => self.worlds.reading = reading,
            Edit::QuatConvention(quat) => self.worlds.quat = quat,
            // The series lab's clock, not the state's (the app gives it to the lab).
            Edit::SeriesTime(_) => {}
        }
    }

    /// Sets the rotation (and the convention), recording the state before for undo. Angles that
    /// are not finite change nothing (views check them before they push).
    fn set(
        &mut self,
        target: Target,
        convention: Option<EulerConvention>,
        gesture: Option<Gesture>,
    ) {
        let (rotation, given) = match target {
            Target::Rotation(r) => (r, None),
            Target::Euler(g) => match g.rotation() {
                Some(r) => (r, Some(g)),
                None => return,
            },
        };
        let convention = convention.filter(|&c| c != self.convention);
        if rotation.wxyz() == self.world_from_body.wxyz()
            && given == self.given
            && convention.is_none()
        {
            return;
        }
        self.history.record(
            Entry {
                rotation: self.world_from_body,
                given: self.given,
                convention: convention.map(|_| self.convention),
            },
            gesture,
        );
        self.world_from_body = rotation;
        self.given = given;
        if let Some(c) = convention {
            self.convention = c;
        }
    }

    fn restore(&mut self, entry: Entry) {
        self.world_from_body = entry.rotation;
        self.given = entry.given;
        if let Some(c) = entry.convention {
            self.convention = c;
        }
    }

    /// Whether [`Edit::Undo`] would change anything.
    #[must_use]
    pub fn can_undo(&self) -> bool {
        self.history.can_undo()
    }

    /// Whether [`Edit::Redo`] would change anything.
    #[must_use]
    pub fn can_redo(&self) -> bool {
        self.history.can_redo()
    }

    /// Reads a URL fragment (`q=…`, `m=…`, `euler=SEQ,a,b,c`, `axis=…&angle=…`, `conv=SEQ`,
    /// `lab=NAME`, `lecture=0|1`, `views=…`, `embed=…`, `notation=…`, `frame=…`, `reading=…`,
    /// `quat=…`, `t=…`; a leading `#` is allowed) into the edits
    /// that carry it out: one [`Preset`] for the rotation, convention and lab, then the
    /// presentation keys. Everything is checked first, so a wrong fragment gives no edits.
    ///
    /// # Errors
    /// A human-readable message saying what is wrong with the fragment.
    pub fn fragment_edits(fragment: &str) -> Result<Vec<Edit>, FragmentError> {
        let FragmentSpec {
            rotation,
            convention,
            euler,
            other,
        } = text::parse_fragment(fragment).map_err(FragmentError::Rotation)?;
        let options = options::FragmentOptions::parse(&other).map_err(FragmentError::Option)?;
        let target = match (euler, rotation) {
            (Some((convention, degrees)), _) => Some(Target::Euler(GivenEuler {
                convention,
                degrees,
            })),
            (None, Some(r)) => Some(Target::Rotation(r)),
            (None, None) => None,
        };
        let mut edits = Vec::new();
        let preset = Preset {
            rotation: target,
            convention,
            lab: options.lab.map(|lab| lab.0),
        };
        if preset != Preset::default() {
            edits.push(Edit::Preset(preset));
        }
        edits.extend(options.lecture.map(Edit::Lecture));
        edits.extend(options.views.map(Edit::Views));
        edits.extend(options.embed.map(|e| Edit::Embed(e.0)));
        edits.extend(options.parts.into_iter().map(|(p, on)| Edit::Show(p, on)));
        edits.extend(options.colors.map(|c| Edit::Colors(c.0)));
        edits.extend(options.notation.map(Edit::Notation));
        edits.extend(options.frame.map(Edit::Frame));
        edits.extend(options.reading.map(Edit::Reading));
        edits.extend(options.quat.map(Edit::QuatConvention));
        edits.extend(options.t.map(Edit::SeriesTime));
        Ok(edits)
    }

    /// Applies a URL fragment (see [`Self::fragment_edits`]); the state is unchanged if any part
    /// of it is wrong.
    ///
    /// # Errors
    /// A human-readable message saying what is wrong with the fragment.
    pub fn apply_fragment(&mut self, fragment: &str) -> Result<(), FragmentError> {
        for edit in Self::fragment_edits(fragment)? {
            self.apply(edit);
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
        if let Some(colors) = self.colors {
            f.push_str("&colors=");
            f.push_str(colors.name());
        }
        for part in Part::ALL.into_iter().filter(|&p| !self.shows(p)) {
            f.push('&');
            f.push_str(part.key());
            f.push_str("=0");
        }
        if self.notation != Notation::Rotlab {
            f.push_str("&notation=");
            f.push_str(self.notation.name());
        }
        let Worlds {
            frame,
            reading,
            quat,
        } = self.worlds;
        if frame != rotlab_core::Frame::Ros {
            f.push_str("&frame=");
            f.push_str(frame.key());
        }
        if reading != rotlab_core::conventions::Reading::Active {
            f.push_str("&reading=");
            f.push_str(reading.key());
        }
        if quat != rotlab_core::conventions::QuatProduct::Hamilton {
            f.push_str("&quat=");
            f.push_str(quat.key());
        }
        f
    }

    /// Every view of the rotation, derived now.
    #[must_use]
    pub fn snapshot(&self) -> Snapshot {
        let mut snapshot = Snapshot::of(self.world_from_body, self.convention);
        snapshot.euler_degrees = self.euler_degrees();
        snapshot.worlds = self.worlds;
        snapshot
    }
}

/// The undo entry that takes the state back to `now` = (rotation, given angles, convention), the
/// convention included when `other` (the entry being restored) carries one.
fn entry(now: (Rotation, Option<GivenEuler>, EulerConvention), other: &Entry) -> Entry {
    Entry {
        rotation: now.0,
        given: now.1,
        convention: other.convention.map(|_| now.2),
    }
}

#[cfg(test)]
mod tests;

/// Arbitrary fragments never panic, and a rejected one never changes the state.
#[cfg(test)]
mod fuzz {
    use super::AppState;
    use rotlab_core::SplitMix64;

    const PIECES: [&str; 55] = [
        "q=",
        "m=",
        "euler=",
        "axis=",
        "angle=",
        "conv=",
        "lab=",
        "lecture=",
        "embed=",
        "views=",
        "panel=",
        "ghost=",
        "axisangle=",
        "colors=",
        "safe",
        "frame=",
        "reading=",
        "quat=",
        "unity",
        "passive",
        "jpl",
        "&",
        "#",
        ",",
        "=",
        "%2C",
        "%",
        "%zz",
        "1",
        "-0",
        "0",
        "1e308",
        "1e309",
        "nan",
        "inf",
        "-inf",
        "0.5",
        "xyz",
        "ZYX",
        "zxz",
        "xyq",
        "interp",
        "2d",
        "tour",
        "none",
        "matrix",
        "1,0,0,0",
        " ",
        "γ",
        "\u{0}",
        "👍",
        "[1, 2]",
        "notation=",
        "notes",
        "t=",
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
            state.world_from_body().wxyz(),
            state.convention(),
            state.lab(),
            state.lecture(),
            state.embed(),
            state.views(),
            super::Part::ALL.map(|p| state.shows(p)),
            state.colors(),
            state.notation(),
            state.worlds(),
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
                Err(error) => {
                    let message = error.to_string();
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
