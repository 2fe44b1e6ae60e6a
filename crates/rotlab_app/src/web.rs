//! The web entry point and the JS API behind `window.rotlab` (see `web/rotlab.js` and the README):
//! the handle the loader holds. It sits above the app, as `main.rs` does natively.

use wasm_bindgen::prelude::*;

use crate::app::RotlabApp;

/// The handle the page's loader script holds: starts the app and answers the JS API.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
}

#[wasm_bindgen]
impl WebHandle {
    /// Installs the panic hook and the logger; call [`Self::start`] next.
    #[wasm_bindgen(constructor)]
    #[must_use]
    #[expect(
        clippy::new_without_default,
        reason = "wasm-bindgen constructors take no Default"
    )]
    pub fn new() -> Self {
        eframe::WebLogger::init(log::LevelFilter::Warn).ok();
        Self {
            runner: eframe::WebRunner::new(),
        }
    }

    /// Starts the app on `canvas`. `backend` is "webgpu", "webgl2" or anything else for automatic
    /// (WebGL2 only in a build with the `webgl` feature; the loader starts each build on its own
    /// backend); `fragment` is the initial URL fragment (without `#`).
    ///
    /// # Errors
    /// When no graphics backend can be created (the loader then shows a plain message).
    pub async fn start(
        &self,
        canvas: web_sys::HtmlCanvasElement,
        backend: String,
        fragment: String,
    ) -> Result<(), JsValue> {
        let mut options = eframe::WebOptions::default();
        if let eframe::egui_wgpu::WgpuSetup::CreateNew(setup) = &mut options.wgpu_options.wgpu_setup
        {
            use eframe::egui_wgpu::wgpu::Backends;
            setup.instance_descriptor.backends = match backend.as_str() {
                "webgpu" => Backends::BROWSER_WEBGPU,
                "webgl2" => Backends::GL,
                _ => Backends::BROWSER_WEBGPU | Backends::GL,
            };
        }
        self.runner
            .start(
                canvas,
                options,
                Box::new(move |cc| Ok(Box::new(RotlabApp::new(cc, Some(&fragment))))),
            )
            .await
    }

    /// Frames drawn so far (0 until the app runs).
    #[must_use]
    pub fn frames(&self) -> f64 {
        self.runner
            .app_mut::<RotlabApp>()
            .map_or(0.0, |app| app.frames as f64)
    }

    /// CPU milliseconds of the most recent frames (UI and painting), oldest first; for benchmarks.
    #[must_use]
    pub fn frame_times_ms(&self) -> Vec<f32> {
        self.runner
            .app_mut::<RotlabApp>()
            .map(|app| app.frame_ms.iter().copied().collect())
            .unwrap_or_default()
    }

    /// `rotlab.state()` as JSON, or `None` while the app is not running.
    #[must_use]
    pub fn state_json(&self) -> Option<String> {
        self.runner
            .app_mut::<RotlabApp>()
            .map(|app| app.state_json())
    }

    /// `rotlab.handles()` as JSON: `[{ "id": "ring:0", "x": …, "y": … }, …]` (CSS pixels).
    #[must_use]
    pub fn handles_json(&self) -> Option<String> {
        self.runner
            .app_mut::<RotlabApp>()
            .map(|app| app.handles_json())
    }

    /// `rotlab.project([x, y, z])`: CSS pixels of a world point, `None` behind the camera.
    #[must_use]
    pub fn project(&self, x: f64, y: f64, z: f64) -> Option<Vec<f32>> {
        self.runner
            .app_mut::<RotlabApp>()
            .and_then(|app| app.project([x, y, z]))
            .map(|p| p.to_vec())
    }

    /// `rotlab.identify(numbers, expected)` as JSON: `[{ "reading", "call", "error",
    /// "quaternion" }, …]` best first, or `{ "error": "…" }` when a text cannot be read.
    #[must_use]
    pub fn identify_json(&self, numbers: &str, expected: &str) -> String {
        crate::state::api::identify_json(numbers, expected)
    }

    /// `rotlab.set(fragment)`: `None` on success, else the error message (state unchanged).
    #[must_use]
    pub fn set(&self, fragment: &str) -> Option<String> {
        match self.runner.app_mut::<RotlabApp>() {
            Some(mut app) => app.set_fragment(fragment).err().map(|e| e.to_string()),
            None => Some("rotlab is not running yet (wait for rotlab.ready)".to_owned()),
        }
    }

    /// `rotlab.loadSeries(text, options)` begins: `options` is the JSON of the options object
    /// (empty: none). The loader then hands the text over in parts ([`Self::load_series_part`])
    /// and ends with [`Self::load_series_end`], so that the wasm memory never holds it whole.
    /// `total` is the text's length (UTF-16 units). `false` if the app is not running.
    #[must_use]
    pub fn load_series_begin(&self, options: &str, total: usize) -> bool {
        self.runner.app_mut::<RotlabApp>().is_some_and(|mut app| {
            app.load_series_begin(Some(options).filter(|o| !o.is_empty()), Some(total));
            true
        })
    }

    /// The next part of the text (`load_series_begin`).
    pub fn load_series_part(&self, part: &str) {
        if let Some(mut app) = self.runner.app_mut::<RotlabApp>() {
            app.load_series_part(part);
        }
    }

    /// The end of the text: `None` on success, else the error message (the loaded recording is
    /// unchanged).
    #[must_use]
    pub fn load_series_end(&self) -> Option<String> {
        match self.runner.app_mut::<RotlabApp>() {
            Some(mut app) => app.load_series_end().err(),
            None => Some("rotlab is not running yet (wait for rotlab.ready)".to_owned()),
        }
    }

    /// A `hashchange`: applies the fragment and shows any error in the panel.
    pub fn hash_changed(&self, fragment: &str) {
        if let Some(mut app) = self.runner.app_mut::<RotlabApp>() {
            app.hash_changed(fragment);
        }
    }

    /// The panic message, if the app has panicked (the loader shows it with a reload link).
    #[must_use]
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }
}
