//! The smallest eframe + wgpu web app: one egui label, nothing else.
//!
//! `cargo xtask bench` builds it for wasm32 in the same run as rotlab and times its load the same
//! way, so the ratio of the two load times shows what rotlab itself costs over bare eframe + wgpu.
//! Its loader (`web/hello.js`) gives the page the same `window.rotlab.ready` / `frames()` contract.

/// The app: counts the frames it has drawn (the loader's "ready" is the first one on screen).
#[derive(Default)]
pub struct HelloApp {
    /// Frames drawn so far.
    pub frames: u64,
}

impl eframe::App for HelloApp {
    fn ui(&mut self, ui: &mut eframe::egui::Ui, _frame: &mut eframe::Frame) {
        eframe::egui::CentralPanel::default().show(ui, |ui| {
            ui.label("Hello from eframe + wgpu");
        });
        self.frames += 1;
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(self)
    }
}

#[cfg(target_arch = "wasm32")]
mod web {
    use wasm_bindgen::prelude::*;

    use crate::HelloApp;

    /// The handle the loader holds.
    #[wasm_bindgen]
    pub struct HelloHandle {
        runner: eframe::WebRunner,
    }

    #[wasm_bindgen]
    impl HelloHandle {
        /// A runner that has not started yet.
        #[wasm_bindgen(constructor)]
        #[must_use]
        pub fn new() -> Self {
            Self {
                runner: eframe::WebRunner::new(),
            }
        }

        /// Starts the app on `canvas`; `backend` is "webgpu", "webgl2" or anything else for
        /// automatic, as in rotlab.
        ///
        /// # Errors
        /// When no graphics backend can be created.
        pub async fn start(
            &self,
            canvas: web_sys::HtmlCanvasElement,
            backend: String,
        ) -> Result<(), JsValue> {
            let mut options = eframe::WebOptions::default();
            if let eframe::egui_wgpu::WgpuSetup::CreateNew(setup) =
                &mut options.wgpu_options.wgpu_setup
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
                    Box::new(|_cc| Ok(Box::new(HelloApp::default()))),
                )
                .await
        }

        /// Frames drawn so far (0 until the app runs).
        #[must_use]
        pub fn frames(&self) -> f64 {
            self.runner
                .app_mut::<HelloApp>()
                .map_or(0.0, |app| app.frames as f64)
        }
    }
}
