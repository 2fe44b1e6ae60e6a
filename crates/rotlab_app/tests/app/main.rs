//! The app's integration tests, in one test binary: each module drives the whole app (or the scene
//! alone) through AccessKit and simulated input, many render with wgpu (lavapipe in CI).
//!
//! One binary instead of one per file: each would link wgpu, egui and kittest again, which was most
//! of a cold CI run. Run one module with `cargo test -p rotlab_app --test app scene_handles`.

mod common;

mod edit_stream;
mod labs_app;
mod labs_notes;
mod labs_space;
mod labs_spline_tour;
mod layout;
mod panel_edit;
mod panel_snapshot;
mod scene_handles;
mod scene_input;
mod scene_snapshot;
mod series;
mod views;
mod worlds;
