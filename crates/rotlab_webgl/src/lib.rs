//! rotlab's WebGL2-capable web build (the fallback for browsers without WebGPU).
//!
//! The app and its JS API are `rotlab_app` (its `web` module) built with the `webgl` feature;
//! this crate only links it, so that `cargo xtask build` gets this build's wasm as an artifact of
//! its own (`rotlab_webgl.wasm`) beside the WebGPU-only `rotlab_app.wasm`. Cargo names a
//! workspace cdylib without a hash, so two feature sets of one crate would overwrite each
//! other's wasm while cargo still thought the first one fresh.

// Links the app: its `#[wasm_bindgen]` exports (`WebHandle`) become this wasm's exports.
use rotlab_app as _;
