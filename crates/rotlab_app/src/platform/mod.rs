//! What differs between the browser and a native window: saving a picture, fullscreen, the share
//! link, and keeping the address bar's fragment in step with the state. One interface, one
//! implementation per platform; the app calls these, and nothing here reaches up to the app.

#[cfg(not(target_arch = "wasm32"))]
mod native;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(not(target_arch = "wasm32"))]
use native as imp;
#[cfg(target_arch = "wasm32")]
use web as imp;

pub use imp::AddressBar;

/// Which build this is, as `rotlab.state().build` says: "webgpu" (the web build with wgpu's WebGPU
/// backend only), "webgl2" (the web build that can also draw with WebGL2) or "native".
pub const BUILD: &str = imp::BUILD;

/// Saves `rgba` (`width` × `height`, row-major) as the PNG file `name`: in the working directory
/// (native) or as a browser download (web).
pub fn save_png(width: u32, height: u32, rgba: &[u8], name: &str) {
    imp::save_png(width, height, rgba, name);
}

/// Fullscreen on or off (a browser may refuse without a recent user gesture).
pub fn toggle_fullscreen(ctx: &egui::Context) {
    imp::toggle_fullscreen(ctx);
}

/// Whether this is the first visit (web: nothing in `localStorage` says otherwise; native: never).
#[must_use]
pub fn first_visit() -> bool {
    imp::first_visit()
}

/// Remembers that the first visit's card was answered.
pub fn remember_visit() {
    imp::remember_visit();
}

/// The link that reproduces the state: the page URL with `#fragment` (web), or `#fragment`.
#[must_use]
pub fn share_link(fragment: &str) -> String {
    imp::share_link(fragment)
}

/// Saves `text` as the file `name`: in the working directory (native) or as a browser download.
pub fn save_text(text: &str, name: &str) {
    imp::save_text(text, name);
}

/// Whether the browser offers `DeviceOrientationEvent` (native: never).
#[must_use]
pub fn device_available() -> bool {
    imp::device_available()
}

/// Starts listening to the device's orientation; on iOS first asks for permission (call it from
/// a click: Safari asks only then).
pub fn device_start() {
    imp::device_start();
}

/// Stops listening to the device's orientation.
pub fn device_stop() {
    imp::device_stop();
}

/// The newest `deviceorientation` reading (alpha, beta, gamma in degrees) not yet taken.
#[must_use]
pub fn device_take() -> Option<[f64; 3]> {
    imp::device_take()
}

/// Why the device's orientation is not coming (permission refused, no sensor), if known.
#[must_use]
pub fn device_error() -> Option<String> {
    imp::device_error()
}

/// Reads up to `len` bytes from byte `start` of a file dropped on the window and calls `done`
/// with them and the file's size: at once natively, once the browser has read that slice of the
/// file on the web (`Blob.slice`, so a long file is never read whole into the wasm memory).
pub fn read_dropped_part(
    file: &egui::DroppedFileHandle,
    start: u64,
    len: u64,
    done: impl FnOnce(Result<(Vec<u8>, u64), String>) + 'static,
) {
    imp::read_dropped_part(file, start, len, done);
}
