//! The web entry point and the JS API behind `window.rotlab` (see `web/rotlab.js` and the README).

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

    /// Starts the app on `canvas`. `backend` is "webgpu", "webgl2" or anything else for automatic;
    /// `fragment` is the initial URL fragment (without `#`).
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

    /// `rotlab.set(fragment)`: `None` on success, else the error message (state unchanged).
    #[must_use]
    pub fn set(&self, fragment: &str) -> Option<String> {
        match self.runner.app_mut::<RotlabApp>() {
            Some(mut app) => app.set_fragment(fragment).err(),
            None => Some("rotlab is not running yet (wait for rotlab.ready)".to_owned()),
        }
    }

    /// A `hashchange`: applies the fragment and shows any error in the panel.
    pub fn hash_changed(&self, fragment: &str) {
        // The address bar now says something else: the next frame writes the state's fragment.
        SYNCED_FRAGMENT.with_borrow_mut(String::clear);
        if let Some(mut app) = self.runner.app_mut::<RotlabApp>() {
            app.message = app
                .set_fragment(fragment)
                .err()
                .map(|e| format!("URL fragment ignored: {e}"));
        }
    }

    /// The panic message, if the app has panicked (the loader shows it with a reload link).
    #[must_use]
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }
}

/// Small browser helpers that are simpler in JS: a PNG download of RGBA pixels, and the change
/// notification behind `rotlab.on("change", …)` and the postMessage events.
#[wasm_bindgen(inline_js = r#"
export function rotlab_download_png(width, height, rgba, name) {
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const context = canvas.getContext('2d');
  context.putImageData(new ImageData(new Uint8ClampedArray(rgba), width, height), 0, 0);
  canvas.toBlob((blob) => {
    if (!blob) return;
    const link = document.createElement('a');
    link.href = URL.createObjectURL(blob);
    link.download = name;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 10000);
  }, 'image/png');
}
export function rotlab_notify_change() {
  const hook = window.__rotlab_changed;
  if (typeof hook === 'function') hook();
}
export function rotlab_toggle_fullscreen() {
  if (document.fullscreenElement) {
    document.exitFullscreen().catch(() => {});
  } else {
    document.documentElement.requestFullscreen().catch(() => {});
  }
}
"#)]
extern "C" {
    fn rotlab_download_png(width: u32, height: u32, rgba: &[u8], name: &str);
    fn rotlab_notify_change();
    fn rotlab_toggle_fullscreen();
}

/// Offers `rgba` (width × height, row-major) as a PNG download called `name`.
pub fn download_png(width: u32, height: u32, rgba: &[u8], name: &str) {
    rotlab_download_png(width, height, rgba, name);
}

/// Fullscreen on or off (the browser may refuse without a recent user gesture).
pub fn toggle_fullscreen() {
    rotlab_toggle_fullscreen();
}

/// The page URL with `fragment` (the share link).
#[must_use]
pub fn page_url_with_fragment(fragment: &str) -> String {
    let base = web_sys::window()
        .and_then(|w| w.location().href().ok())
        .unwrap_or_default();
    let base = base.split('#').next().unwrap_or_default();
    format!("{base}#{fragment}")
}

std::thread_local! {
    /// The fragment [`sync_fragment`] last handled (empty: unknown).
    static SYNCED_FRAGMENT: std::cell::RefCell<String> = const { std::cell::RefCell::new(String::new()) };
    /// The `#fragment` the address bar should show but does not yet, and the egui time (seconds)
    /// of the last write.
    static ADDRESS_BAR: std::cell::RefCell<(Option<String>, f64)> =
        const { std::cell::RefCell::new((None, f64::NEG_INFINITY)) };
}

/// The least time between two writes of the address bar. Dragging a slider changes the fragment
/// every frame, and `history.replaceState` is slow (about 3 ms a call in Chromium without a GPU)
/// and limited by browsers (Safari throws after 100 calls in 30 s, Chromium throttles and logs an
/// error after 200 in 10 s).
const ADDRESS_BAR_INTERVAL_S: f64 = 0.35;

/// Keeps the address bar's fragment equal to the state's, without a new history entry or a
/// `hashchange`, and tells JS listeners when it changed.
///
/// Called every frame: a fragment already handled (and not changed since by a `hashchange`) is
/// not compared with the address bar again, which would cost a call into the browser per frame.
/// JS listeners hear of every change at once; the address bar is written at most every
/// [`ADDRESS_BAR_INTERVAL_S`], and the last fragment of a burst is always written (a repaint is
/// asked for when it is due).
pub fn sync_fragment(ctx: &egui::Context, fragment: &str) {
    if SYNCED_FRAGMENT.with_borrow(|synced| synced != fragment) {
        let Some(window) = web_sys::window() else {
            return;
        };
        let wanted = format!("#{fragment}");
        SYNCED_FRAGMENT.with_borrow_mut(|synced| fragment.clone_into(synced));
        let in_address_bar = window.location().hash().ok().as_deref() == Some(wanted.as_str());
        // What the address bar shows, or will once the pending write is done: listeners hear
        // of every fragment that differs from it (also of a return to the one it still shows).
        let news = ADDRESS_BAR.with_borrow_mut(|(pending, _)| {
            let news = pending.as_ref().map_or(!in_address_bar, |p| *p != wanted);
            *pending = (!in_address_bar).then_some(wanted);
            news
        });
        if news {
            rotlab_notify_change();
        }
    }
    write_address_bar(ctx);
}

/// Writes the pending fragment into the address bar if the last write was long enough ago, or
/// asks for a repaint when it will be.
fn write_address_bar(ctx: &egui::Context) {
    let now = ctx.input(|i| i.time);
    let Some(wanted) = ADDRESS_BAR.with_borrow_mut(|(pending, last)| {
        let wait = *last + ADDRESS_BAR_INTERVAL_S - now;
        if pending.is_some() && wait > 0.0 {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait));
            return None;
        }
        let wanted = pending.take()?;
        *last = now;
        Some(wanted)
    }) else {
        return;
    };
    if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
        history
            .replace_state_with_url(&JsValue::NULL, "", Some(&wanted))
            .ok();
    }
}
