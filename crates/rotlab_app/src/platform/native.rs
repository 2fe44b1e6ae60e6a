//! The native window (eframe on winit).

/// See [`super::BUILD`].
pub const BUILD: &str = "native";

/// A native window starts without the welcome card (it is for a link opened in a browser).
pub fn first_visit() -> bool {
    false
}

/// Nothing to remember natively.
pub fn remember_visit() {}

/// A native window has no address bar: nothing to keep in step.
#[derive(Debug, Default)]
pub struct AddressBar;

impl AddressBar {
    /// Nothing to keep in step.
    #[must_use]
    pub fn new() -> Self {
        Self
    }

    /// Nothing to do natively.
    pub fn sync(&mut self, _ctx: &egui::Context, _fragment: &str) {}

    /// Nothing to forget natively.
    pub fn forget(&mut self) {}
}

pub fn save_png(width: u32, height: u32, rgba: &[u8], name: &str) {
    match write_png(std::path::Path::new(name), width, height, rgba) {
        Ok(()) => log::info!("saved the scene as {name}"),
        Err(e) => log::error!("could not save {name}: {e}"),
    }
}

fn write_png(path: &std::path::Path, w: u32, h: u32, rgba: &[u8]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), w, h);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(rgba).map_err(|e| e.to_string())
}

pub fn toggle_fullscreen(ctx: &egui::Context) {
    let on = ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
    ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(!on));
}

pub fn share_link(fragment: &str) -> String {
    format!("#{fragment}")
}

pub fn save_text(text: &str, name: &str) {
    if let Err(e) = std::fs::write(name, text) {
        log::warn!("could not write {name}: {e}");
    }
}

/// A native window has no `DeviceOrientationEvent`.
pub fn device_available() -> bool {
    false
}

pub fn device_start() {}

pub fn device_stop() {}

pub fn device_take() -> Option<[f64; 3]> {
    None
}

pub fn device_error() -> Option<String> {
    None
}

pub fn read_dropped_part(
    file: &egui::DroppedFileHandle,
    start: u64,
    len: u64,
    done: impl FnOnce(Result<(Vec<u8>, u64), String>) + 'static,
) {
    use std::io::{Read as _, Seek as _};
    let part = || -> std::io::Result<(Vec<u8>, u64)> {
        let mut f = std::fs::File::open(file.path())?;
        let total = f.metadata()?.len();
        f.seek(std::io::SeekFrom::Start(start))?;
        let mut bytes = Vec::new();
        f.take(len).read_to_end(&mut bytes)?;
        Ok((bytes, total))
    };
    done(part().map_err(|e| e.to_string()));
}
