//! Native entry point: `cargo run -p rotlab_app [-- FRAGMENT]`, e.g. `-- euler=xyz,30,0,0`.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    env_logger::init();
    let fragment = std::env::args().nth(1);
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("rotlab")
            .with_inner_size([1280.0, 720.0]),
        ..Default::default()
    };
    eframe::run_native(
        "rotlab",
        options,
        Box::new(move |cc| {
            Ok(Box::new(rotlab_app::RotlabApp::new(
                cc,
                fragment.as_deref(),
            )))
        }),
    )
}

/// The web build starts from `rotlab_app::web::WebHandle`, called by the loader script.
#[cfg(target_arch = "wasm32")]
fn main() {}
