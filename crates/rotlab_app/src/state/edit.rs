//! The edits views push and the app applies: what each one changes, and the frame's queue.

use rotlab_core::conventions::{QuatProduct, Reading};
use rotlab_core::{EulerConvention, Frame, Rotation, RotationError};

use super::{Colors, EmbedMode, Gesture, LabKind, Notation, PanelViews, Part};

/// Euler angles a user gave (degrees, angle i belongs to letter i of `convention`). The panel and
/// `rotlab.state()` show them, not freshly derived ones, for as long as the rotation is the one
/// they made: at gimbal lock many angle triples give one rotation, and the user's own stays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GivenEuler {
    /// The convention the angles are in.
    pub convention: EulerConvention,
    /// The angles in degrees, as given.
    pub degrees: [f64; 3],
}

impl GivenEuler {
    /// The rotation these angles make, if they are finite.
    #[must_use]
    pub fn rotation(&self) -> Option<Rotation> {
        Rotation::from_euler(self.convention, self.degrees.map(f64::to_radians)).ok()
    }

    /// Whether every angle lies in its convention's range (the ranges `to_euler` returns), so the
    /// sliders can show it as it is.
    pub(super) fn in_range(&self) -> bool {
        self.degrees.iter().enumerate().all(|(i, &d)| {
            let (lo, hi) = self.convention.angle_range_degrees(i);
            (lo..=hi).contains(&d)
        })
    }
}

/// Whose world the numbers are shown in (`&frame=`, `&reading=`, `&quat=`): the axes, the
/// active or passive reading, and the quaternion product. The rotation itself does not change.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Worlds {
    /// The frame preset whose axes and Euler angles the world view uses.
    pub frame: Frame,
    /// Active (the body moves) or passive (the frame moves).
    pub reading: Reading,
    /// Hamilton's or JPL's quaternion product.
    pub quat: QuatProduct,
}

/// Why a URL fragment (or `rotlab.set`) was refused. `Display` is the sentence the panel shows
/// and the JS API returns.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FragmentError {
    /// The rotation or the convention is wrong (the core says what).
    Rotation(RotationError),
    /// A key about the app (`lab`, `lecture`, `views`, `embed`) is wrong, or a key is unknown.
    Option(String),
}

impl std::fmt::Display for FragmentError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FragmentError::Rotation(e) => e.fmt(f),
            FragmentError::Option(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for FragmentError {}

/// Where a preset's rotation comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Target {
    /// A rotation (the shown Euler angles are derived from it).
    Rotation(Rotation),
    /// Euler angles a user gave: the rotation they make, shown with these angles.
    Euler(GivenEuler),
}

/// A whole setting at once — a tour step, a lab's "show …", a paste that carries a convention, a
/// URL fragment, `rotlab.set`: one edit, one undo entry, one change event.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Preset {
    /// The new rotation, if it changes.
    pub rotation: Option<Target>,
    /// The new convention, if it changes.
    pub convention: Option<EulerConvention>,
    /// The new lab (`Some(None)` closes it), if it changes.
    pub lab: Option<Option<LabKind>>,
}

/// A change to the state, produced by a view, a key, a lab or the JS API and applied by
/// [`AppState::apply`](super::AppState::apply).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Edit {
    /// Replace the rotation: one undo entry of its own.
    Rotation(Rotation),
    /// Set the rotation made by Euler angles the user gave, and show those angles: one undo entry.
    Euler(GivenEuler),
    /// One step of a gesture (a drag, a typed entry): the steps of one gesture, in a row, are one
    /// undo entry, while every step still changes the rotation at once.
    Gesture(Gesture, Target),
    /// Rotation, convention and lab at once (undoable as one).
    Preset(Preset),
    /// Show the rotation in another Euler convention (the rotation itself does not change).
    Convention(EulerConvention),
    /// Back to the identity rotation (undoable).
    Reset,
    /// Undo the last rotation edit or gesture.
    Undo,
    /// Redo the last undone rotation edit or gesture.
    Redo,
    /// Open an experiment (or close it with `None`).
    Lab(Option<LabKind>),
    /// Lecture mode on or off (large type, thick lines, high contrast).
    Lecture(bool),
    /// Which views the panel shows (a lecturer's minimal panel).
    Views(PanelViews),
    /// Embedded in another page (`&embed=…`), or not.
    Embed(Option<EmbedMode>),
    /// Show (`true`) or hide a part of the page (`&panel=…`, `&axisangle=…`, `&ghost=…`).
    Show(Part, bool),
    /// The colours of the axes and angles (`None`: the safe ones in lecture mode only).
    Colors(Option<Colors>),
    /// The panel's notation (`&notation=notes`).
    Notation(Notation),
    /// Show the numbers in another frame preset's axes (`&frame=`; the body does not move).
    Frame(Frame),
    /// Read the numbers actively or passively (`&reading=`).
    Reading(Reading),
    /// Write quaternions with Hamilton's or JPL's product (`&quat=`).
    QuatConvention(QuatProduct),
    /// Move the series lab's scrubber to this many seconds from the first row (`&t=`). Not a
    /// change of the state: the app hands it to the lab.
    SeriesTime(f64),
}

/// The edits of one frame, in the order they were made. Views push; the app applies them all.
#[derive(Clone, Debug, Default)]
pub struct Edits(Vec<Edit>);

impl Edits {
    /// Adds an edit after the ones already made this frame.
    pub fn push(&mut self, edit: Edit) {
        self.0.push(edit);
    }

    /// Adds edits (none, one or several: an `Option` or a `Vec`) after the ones already made.
    pub fn extend(&mut self, edit: impl IntoIterator<Item = Edit>) {
        self.0.extend(edit);
    }

    /// The edits in the order they were made, emptying the queue.
    pub fn take(&mut self) -> Vec<Edit> {
        std::mem::take(&mut self.0)
    }
}
