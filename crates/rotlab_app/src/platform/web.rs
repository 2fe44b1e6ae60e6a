//! The browser: small helpers that are simpler in JS, and the address bar.

use wasm_bindgen::prelude::*;

/// See [`super::BUILD`]: the `webgl` feature adds wgpu's WebGL2 backend to the web build.
pub const BUILD: &str = if cfg!(feature = "webgl") {
    "webgl2"
} else {
    "webgpu"
};

/// A PNG download of RGBA pixels, the change notification behind `rotlab.on("change", …)` and the
/// postMessage events, and fullscreen.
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
export function rotlab_first_visit() {
  try { return window.localStorage.getItem('rotlab.visited') === null; } catch (e) { return false; }
}
export function rotlab_remember_visit() {
  try { window.localStorage.setItem('rotlab.visited', '1'); } catch (e) { /* private mode */ }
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
    fn rotlab_first_visit() -> bool;
    fn rotlab_remember_visit();
}

/// A text download and the device's orientation (`deviceorientation` events, with iOS's
/// permission request; <https://www.w3.org/TR/orientation-event/>). The latest reading waits in
/// `window.__rotlab_device` until the app takes it.
#[wasm_bindgen(inline_js = r#"
export function rotlab_download_text(text, name, mime) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(new Blob([text], { type: mime }));
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
}
function device() {
  if (!window.__rotlab_device) {
    window.__rotlab_device = { latest: null, fresh: false, error: null, listener: null };
  }
  return window.__rotlab_device;
}
export function rotlab_device_available() {
  return typeof window.DeviceOrientationEvent !== 'undefined';
}
export function rotlab_device_start() {
  const state = device();
  state.error = null;
  const listen = () => {
    if (state.listener) return;
    state.listener = (event) => {
      if (event.alpha === null && event.beta === null && event.gamma === null) {
        state.error = 'this device sends no orientation (no sensor)';
        return;
      }
      state.latest = [event.alpha || 0, event.beta || 0, event.gamma || 0];
      state.fresh = true;
    };
    window.addEventListener('deviceorientation', state.listener);
  };
  const E = window.DeviceOrientationEvent;
  if (E && typeof E.requestPermission === 'function') {
    E.requestPermission()
      .then((answer) => {
        if (answer === 'granted') listen();
        else state.error = 'the browser did not allow motion and orientation access (' + answer + ')';
      })
      .catch((e) => { state.error = String((e && e.message) || e); });
  } else {
    listen();
  }
}
export function rotlab_device_stop() {
  const state = device();
  if (state.listener) window.removeEventListener('deviceorientation', state.listener);
  state.listener = null;
  state.latest = null;
  state.fresh = false;
}
export function rotlab_device_take() {
  const state = device();
  if (!state.fresh || !state.latest) return new Float64Array(0);
  state.fresh = false;
  return new Float64Array(state.latest);
}
export function rotlab_device_error() {
  return device().error;
}
"#)]
extern "C" {
    fn rotlab_download_text(text: &str, name: &str, mime: &str);
    fn rotlab_device_available() -> bool;
    fn rotlab_device_start();
    fn rotlab_device_stop();
    fn rotlab_device_take() -> Vec<f64>;
    fn rotlab_device_error() -> Option<String>;
}

pub fn read_dropped_part(
    file: &egui::DroppedFileHandle,
    start: u64,
    len: u64,
    done: impl FnOnce(Result<(Vec<u8>, u64), String>) + 'static,
) {
    let file = std::sync::Arc::clone(file);
    wasm_bindgen_futures::spawn_local(async move {
        let Some(web) = file.web_file() else {
            // Not a browser file (never on the web): read it whole, as one part.
            done(file.bytes_async().await.map(|b| {
                let total = b.len() as u64;
                (b, total)
            }));
            return;
        };
        let total = web.size();
        #[expect(clippy::cast_precision_loss, reason = "file offsets far below 2^53")]
        let (a, b) = (start as f64, (start.saturating_add(len) as f64).min(total));
        let part = async {
            let blob = web.slice_with_f64_and_f64(a, b)?;
            let buffer = wasm_bindgen_futures::JsFuture::from(blob.array_buffer()).await?;
            Ok::<_, wasm_bindgen::JsValue>(js_sys::Uint8Array::new(&buffer).to_vec())
        };
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "a file size is a whole number of bytes below 2^53"
        )]
        let total = total as u64;
        done(
            part.await
                .map(|bytes| (bytes, total))
                .map_err(|e| format!("{e:?}")),
        );
    });
}

pub fn save_text(text: &str, name: &str) {
    rotlab_download_text(text, name, "text/csv");
}

pub fn device_available() -> bool {
    rotlab_device_available()
}

pub fn device_start() {
    rotlab_device_start();
}

pub fn device_stop() {
    rotlab_device_stop();
}

pub fn device_take() -> Option<[f64; 3]> {
    match rotlab_device_take()[..] {
        [a, b, g] => Some([a, b, g]),
        _ => None,
    }
}

pub fn device_error() -> Option<String> {
    rotlab_device_error()
}

/// Whether this browser has not opened rotlab before (no `rotlab.visited` in `localStorage`; a
/// browser that refuses storage counts as a return visit, so the card never nags).
pub fn first_visit() -> bool {
    rotlab_first_visit()
}

/// Remembers the visit (the welcome card was answered).
pub fn remember_visit() {
    rotlab_remember_visit();
}

pub fn save_png(width: u32, height: u32, rgba: &[u8], name: &str) {
    rotlab_download_png(width, height, rgba, name);
}

pub fn toggle_fullscreen(_ctx: &egui::Context) {
    rotlab_toggle_fullscreen();
}

pub fn share_link(fragment: &str) -> String {
    let base = web_sys::window()
        .and_then(|w| w.location().href().ok())
        .unwrap_or_default();
    let base = base.split('#').next().unwrap_or_default();
    format!("{base}#{fragment}")
}

/// The least time between two writes of the address bar. Dragging a slider changes the fragment
/// every frame, and `history.replaceState` is slow (about 3 ms a call in Chromium without a GPU)
/// and limited by browsers (Safari throws after 100 calls in 30 s, Chromium throttles and logs an
/// error after 200 in 10 s).
const ADDRESS_BAR_INTERVAL_S: f64 = 0.35;

/// Keeps the address bar's fragment equal to the state's, without a new history entry or a
/// `hashchange`, and tells JS listeners when it changed.
#[derive(Debug)]
pub struct AddressBar {
    /// The fragment [`Self::sync`] last handled (empty: unknown).
    synced: String,
    /// The `#fragment` the address bar should show but does not yet.
    pending: Option<String>,
    /// The egui time (seconds) of the last write.
    last_write: f64,
}

impl Default for AddressBar {
    fn default() -> Self {
        Self {
            synced: String::new(),
            pending: None,
            last_write: f64::NEG_INFINITY,
        }
    }
}

impl AddressBar {
    /// An address bar not yet compared with the state.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Called every frame with the state's fragment: a fragment already handled (and not changed
    /// since by a `hashchange`) is not compared with the address bar again, which would cost a
    /// call into the browser per frame. JS listeners hear of every change at once; the address
    /// bar is written at most every `ADDRESS_BAR_INTERVAL_S`, and the last fragment of a burst
    /// is always written (a repaint is asked for when it is due).
    pub fn sync(&mut self, ctx: &egui::Context, fragment: &str) {
        if self.synced != fragment {
            let Some(window) = web_sys::window() else {
                return;
            };
            let wanted = format!("#{fragment}");
            fragment.clone_into(&mut self.synced);
            let in_address_bar = window.location().hash().ok().as_deref() == Some(wanted.as_str());
            // What the address bar shows, or will once the pending write is done: listeners
            // hear of every fragment that differs from it (also of a return to the one it still
            // shows).
            let news = self
                .pending
                .as_ref()
                .map_or(!in_address_bar, |p| *p != wanted);
            self.pending = (!in_address_bar).then_some(wanted);
            if news {
                rotlab_notify_change();
            }
        }
        self.write(ctx);
    }

    /// The address bar now says something else (a `hashchange`): the next frame writes the
    /// state's fragment.
    pub fn forget(&mut self) {
        self.synced.clear();
    }

    /// Writes the pending fragment into the address bar if the last write was long enough ago,
    /// or asks for a repaint when it will be.
    fn write(&mut self, ctx: &egui::Context) {
        let now = ctx.input(|i| i.time);
        let wait = self.last_write + ADDRESS_BAR_INTERVAL_S - now;
        if self.pending.is_some() && wait > 0.0 {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait));
            return;
        }
        let Some(wanted) = self.pending.take() else {
            return;
        };
        self.last_write = now;
        if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
            history
                .replace_state_with_url(&JsValue::NULL, "", Some(&wanted))
                .ok();
        }
    }
}
