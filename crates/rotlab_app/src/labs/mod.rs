//! The experiments, one per [`LabKind`], opened from the Labs menu or `&lab=NAME`. `compose`,
//! `apply`, `2d` and the extrinsic half of `euler` work through the notes; `interp`, `spline` and
//! `infer` answer questions the notes only pose (§1) or name (the abstract, §9 "Missing stuff"),
//! with methods rotlab adds, and so does the intrinsic half of `euler`.
//!
//! Contract with the app: [`Labs::controls`] draws the open lab's controls (in a side panel) and
//! may return an [`Edit`] to the main rotation; [`Labs::scene`] draws the open lab's 3D/2D view in
//! the central area (returning `false` lets the app draw its ordinary scene); [`Labs::animating`]
//! tells the app to keep requesting frames while something plays.
//!
//! Every rotation here comes from `rotlab_core`; the labs only do the arithmetic that *is* the
//! experiment (interpolating Euler angles or matrix entries as plain numbers).

mod apply;
mod ball;
mod belt;
mod common;
mod compare;
mod compose;
mod euler;
mod infer;
mod interp;
mod notes;
mod plane;
mod series;
mod sphere;
mod spin;
mod spline;
mod tour;

use crate::command::Command;
use crate::scene::OrbitCamera;
use crate::state::api::SeriesSummary;
use crate::state::{AppState, Edit, Edits, LabKind};

/// The transient state of every lab (sliders, keyframes, play position). Not persisted.
#[derive(Debug, Default)]
pub struct Labs {
    interp: interp::InterpLab,
    compose: compose::ComposeLab,
    apply: apply::ApplyLab,
    infer: infer::InferLab,
    euler: euler::EulerLab,
    plane: plane::PlaneLab,
    spline: spline::SplineLab,
    tour: tour::TourLab,
    sphere: sphere::SphereLab,
    ball: ball::BallLab,
    compare: compare::CompareLab,
    spin: spin::SpinLab,
    belt: belt::BeltLab,
    notes: notes::NotesLab,
    series: series::SeriesLab,
    /// The lab whose controls were drawn last, the context, and that pass's number: a lab that
    /// is closed (or was switched away from) stops animating without being told.
    shown: Option<(LabKind, egui::Context, u64)>,
}

impl Labs {
    /// Draws the controls of `lab`. Returns an edit of the main rotation, if the lab makes one.
    pub fn controls(&mut self, ui: &mut egui::Ui, lab: LabKind, state: &AppState) -> Option<Edit> {
        self.shown = Some((lab, ui.ctx().clone(), ui.ctx().cumulative_pass_nr()));
        match lab {
            LabKind::Interp => self.interp.controls(ui, state),
            LabKind::Compose => self.compose.controls(ui, state),
            LabKind::Apply => self.apply.controls(ui, state),
            LabKind::Infer => self.infer.controls(ui, state),
            LabKind::Euler => self.euler.controls(ui, state),
            LabKind::TwoD => self.plane.controls(ui),
            LabKind::Spline => self.spline.controls(ui, state),
            LabKind::Sphere => self.sphere.controls(ui, state),
            LabKind::Ball => self.ball.controls(ui, state),
            LabKind::Compare => self.compare.controls(ui, state),
            LabKind::Spin => self.spin.controls(ui, state),
            LabKind::Belt => self.belt.controls(ui),
            LabKind::Notes => self.notes.controls(ui, state),
            LabKind::Series => self.series.controls(ui, state),
            LabKind::Tour => {
                let mut edit = self.tour.controls(ui);
                self.sync_tour();
                // The step's lab view plays with its own clock: its controls are here (the
                // belt's with its own, below).
                if let tour::TourView::Lab(inner) = self.tour.view()
                    && inner != LabKind::Belt
                    && let Some(player) = self.player_mut(inner)
                {
                    ui.separator();
                    player.controls(ui, "t");
                }
                // The read-outs and controls of a notes section (invert, the second triple, …)
                // and of the apply lab (v and T(v)) are the point of their steps: shown too.
                match self.tour.view() {
                    tour::TourView::Lab(LabKind::Notes) => {
                        ui.separator();
                        edit = edit.or(self.notes.section_controls(ui, state));
                    }
                    tour::TourView::Lab(LabKind::Apply) => {
                        ui.separator();
                        edit = edit.or(self.apply.controls(ui, state));
                    }
                    // The belt's 360°/720° choice and the compare lab's examples and distances
                    // are their steps' point too.
                    tour::TourView::Lab(LabKind::Belt) => {
                        ui.separator();
                        edit = edit.or(self.belt.controls(ui));
                    }
                    tour::TourView::Lab(LabKind::Compare) => {
                        ui.separator();
                        edit = edit.or(self.compare.controls(ui, state));
                    }
                    _ => {}
                }
                edit
            }
        }
    }

    /// Draws the central view of `lab`; `false` means "draw the ordinary scene instead".
    pub fn scene(
        &mut self,
        ui: &mut egui::Ui,
        lab: LabKind,
        camera: &mut OrbitCamera,
        state: &AppState,
        edits: &mut Edits,
        handles: &mut Vec<(String, egui::Pos2)>,
    ) -> bool {
        match lab {
            LabKind::Interp => self.interp.scene(ui, camera, state, handles),
            LabKind::Compose => self.compose.scene(ui, camera, state),
            LabKind::Apply => self.apply.scene(ui, camera, state, edits, handles),
            LabKind::Infer => self.infer.scene(ui, camera, state, handles),
            LabKind::Euler => self.euler.scene(ui, camera, state),
            LabKind::TwoD => self.plane.scene(ui),
            LabKind::Spline => self.spline.scene(ui, camera, state),
            LabKind::Sphere => self.sphere.scene(ui, state, &self.interp, &self.spline),
            LabKind::Ball => self.ball.scene(ui, state),
            LabKind::Compare => self.compare.scene(ui, camera, state),
            LabKind::Spin => self.spin.scene(ui, camera, state),
            LabKind::Belt => self.belt.scene(ui),
            LabKind::Notes => self.notes.scene(ui, camera, state),
            LabKind::Series => self.series.scene(ui, camera, state),
            LabKind::Tour => {
                self.sync_tour();
                return match self.tour.view() {
                    tour::TourView::Lab(inner) if inner != LabKind::Tour => {
                        self.scene(ui, inner, camera, state, edits, handles)
                    }
                    _ => false,
                };
            }
        }
        true
    }

    /// The edit a lab makes when it is opened: the tour sets its current step.
    #[must_use]
    pub fn opened(&self, lab: LabKind) -> Option<Edit> {
        (lab == LabKind::Tour).then(|| self.tour.preset())
    }

    /// Carries out a lab key (N, P, Space) in the open `lab`: next/previous step or keyframe,
    /// play/pause. Returns an edit of the main rotation, if the command makes one.
    pub fn command(&mut self, lab: LabKind, command: Command) -> Option<Edit> {
        match command {
            Command::Next | Command::Previous => {
                let forward = command == Command::Next;
                match lab {
                    LabKind::Tour => return Some(self.tour.next(forward)),
                    LabKind::Spline => self.spline.step(forward),
                    LabKind::Compose => self.compose.player.step(forward),
                    LabKind::Euler => self.euler.player.step(forward),
                    _ => {}
                }
            }
            Command::PlayPause => {
                if let Some(player) = self.player_mut(lab) {
                    player.toggle();
                }
            }
            _ => {}
        }
        None
    }

    /// Carries a tour step's setup into the lab it shows (θ and v of the plane, v of apply, the
    /// notes section), once, when the step is chosen.
    fn sync_tour(&mut self) {
        match self.tour.take_setup() {
            Some(tour::Setup::Plane { theta_degrees, v }) => {
                self.plane.set_example(theta_degrees, v.into());
            }
            Some(tour::Setup::Apply { v }) => self.apply.set_v(v.into()),
            Some(tour::Setup::Notes(section)) => self.notes.section = section,
            Some(tour::Setup::None) | None => {}
        }
    }

    /// The play clock of `lab`, if it has one.
    fn player_mut(&mut self, lab: LabKind) -> Option<&mut common::Player> {
        match lab {
            LabKind::Interp => Some(&mut self.interp.player),
            LabKind::Compose => Some(&mut self.compose.player),
            LabKind::Euler => Some(&mut self.euler.player),
            LabKind::TwoD => Some(&mut self.plane.player),
            LabKind::Spline => Some(&mut self.spline.player),
            LabKind::Sphere => Some(&mut self.sphere.player),
            LabKind::Ball => Some(&mut self.ball.player),
            LabKind::Spin => Some(&mut self.spin.player),
            LabKind::Belt => Some(&mut self.belt.player),
            LabKind::Series => Some(&mut self.series.player),
            LabKind::Tour => match self.tour.view() {
                tour::TourView::Lab(inner) if inner != LabKind::Tour => self.player_mut(inner),
                _ => None,
            },
            _ => None,
        }
    }

    /// True while an animation plays (the app then requests the next frame).
    #[must_use]
    pub fn animating(&self) -> bool {
        let Some((lab, ctx, pass)) = &self.shown else {
            return false;
        };
        if ctx.cumulative_pass_nr() != *pass {
            return false;
        }
        self.playing(*lab)
    }

    /// Whether `lab`'s clock runs (in the tour: the step's lab's).
    fn playing(&self, lab: LabKind) -> bool {
        match lab {
            LabKind::Interp => self.interp.player.playing,
            LabKind::Compose => self.compose.player.playing,
            LabKind::Euler => self.euler.player.playing,
            LabKind::TwoD => self.plane.player.playing,
            LabKind::Spline => self.spline.player.playing,
            LabKind::Sphere => self.sphere.player.playing,
            LabKind::Ball => self.ball.player.playing,
            LabKind::Spin => self.spin.player.playing,
            LabKind::Belt => self.belt.player.playing,
            LabKind::Series => self.series.busy(),
            LabKind::Tour => matches!(self.tour.view(),
                tour::TourView::Lab(inner) if inner != LabKind::Tour && self.playing(inner)),
            LabKind::Apply | LabKind::Infer | LabKind::Compare | LabKind::Notes => false,
        }
    }
}

/// The series lab's recording, reached from the app (the JS API, `&t=`, a dropped file).
impl Labs {
    /// `rotlab.state().series`: rows, duration and scrubber, if a recording is loaded.
    #[must_use]
    pub fn series_info(&self) -> Option<SeriesSummary> {
        self.series.info()
    }

    /// `rotlab.loadSeries(text, options)`, its text handed over in parts: the first.
    pub fn load_series_begin(&mut self, options: Option<&str>, total: Option<usize>) {
        self.series.stream_begin(options, total);
    }

    /// The next part of the text (cut anywhere).
    pub fn load_series_part(&mut self, part: &str) {
        self.series.stream_part(part);
    }

    /// The end of the text: the recording is read.
    ///
    /// # Errors
    /// What could not be read, in words (the loaded recording is unchanged).
    pub fn load_series_end(&mut self) -> Result<(), String> {
        self.series.stream_end()
    }

    /// `&t=`: moves the series lab's scrubber (seconds from the first row).
    pub fn set_series_time(&mut self, t: f64) {
        self.series.set_time(t);
    }

    /// Takes a file dropped on the page this frame into the series lab; whether there was one.
    pub fn take_dropped(&mut self, ctx: &egui::Context) -> bool {
        self.series.take_dropped(ctx)
    }
}
