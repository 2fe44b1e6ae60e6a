//! rotlab: an interactive rotation laboratory. The rotation mathematics lives in `rotlab_core`;
//! this crate holds the state, the panel, the wgpu scene and the native and web entry points.

pub mod app;
pub mod chrome;
pub mod command;
pub mod export;
pub mod fonts;
pub mod labs;
pub mod layout_probe;
pub mod palette;
pub mod platform;
pub mod scene;
pub mod state;
pub mod ui;
#[cfg(target_arch = "wasm32")]
pub mod web;

pub use app::RotlabApp;
