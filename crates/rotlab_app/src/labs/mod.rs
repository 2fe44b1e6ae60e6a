//! The experiments from the notes, one per [`LabKind`], opened from the Labs menu or `&lab=NAME`.
//!
//! Contract with the app: [`Labs::controls`] draws the open lab's controls (in a side panel) and
//! may return an [`Edit`] to the main rotation; [`Labs::scene`] draws the open lab's 3D/2D view in
//! the central area (returning `false` lets the app draw its ordinary scene); [`Labs::animating`]
//! tells the app to keep requesting frames while something plays.

use crate::scene::OrbitCamera;
use crate::state::{AppState, Edit, LabKind};

/// The transient state of every lab (sliders, keyframes, play position). Not persisted.
#[derive(Debug, Default)]
pub struct Labs {}

impl Labs {
    /// Draws the controls of `lab`. Returns an edit of the main rotation, if the lab makes one.
    pub fn controls(&mut self, ui: &mut egui::Ui, lab: LabKind, state: &AppState) -> Option<Edit> {
        let _ = state;
        ui.heading(lab.name());
        None
    }

    /// Draws the central view of `lab`; `false` means "draw the ordinary scene instead".
    pub fn scene(
        &mut self,
        ui: &mut egui::Ui,
        lab: LabKind,
        camera: &mut OrbitCamera,
        state: &AppState,
    ) -> bool {
        let _ = (ui, lab, camera, state);
        false
    }

    /// True while an animation plays (the app then requests the next frame).
    #[must_use]
    pub fn animating(&self) -> bool {
        false
    }
}
