//! "Save PNG": writes an RGBA image as a PNG file (native) or offers it as a download (web).

/// The part of a screenshot inside `rect` (points), or all of it if `rect` is off the image.
#[must_use]
pub fn crop(image: &egui::ColorImage, rect: egui::Rect, pixels_per_point: f32) -> egui::ColorImage {
    let [w, h] = image.size;
    let whole = egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(w as f32, h as f32) / pixels_per_point,
    );
    let rect = rect.intersect(whole);
    if rect.is_positive() {
        image.region(&rect, Some(pixels_per_point))
    } else {
        image.clone()
    }
}

/// Saves `image` as `name` (native: in the working directory; web: a browser download).
pub fn save_png(image: &egui::ColorImage, name: &str) {
    let [w, h] = image.size;
    let rgba: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(egui::Color32::to_array)
        .collect();
    crate::platform::save_png(w as u32, h as u32, &rgba, name);
}
