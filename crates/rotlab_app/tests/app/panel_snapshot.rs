//! The whole app with the panel, rendered with wgpu (lavapipe in CI), on a projector and a phone.
//!
//! Create or update the PNGs with `UPDATE_SNAPSHOTS=1 cargo test -p rotlab_app --test app panel_snapshot`.

use egui_kittest::Harness;
use rotlab_app::RotlabApp;

fn render(name: &str, size: [f32; 2], fragment: &'static str) {
    let mut harness = Harness::builder()
        .with_size(size)
        // The top bar's lab menu has no accessible name yet; panel_edit checks the panel's.
        .with_accessibility_check(false)
        .wgpu()
        .build_eframe(move |cc| RotlabApp::new(cc, Some(fragment)));
    harness.run();
    harness.snapshot(name);
}

#[test]
fn panel_projector_1280x720() {
    render("panel_1280x720", [1280.0, 720.0], "euler=xyz,30,20,10");
}

#[test]
fn panel_phone_390x844() {
    render("panel_390x844", [390.0, 844.0], "euler=xyz,30,20,10");
}

/// The World view alone, in Unreal's world with JPL's product, passive: the frame's matrix,
/// quaternion and own angles, and the composition line.
#[test]
fn world_view_1280x720() {
    render(
        "world_view_1280x720",
        [1280.0, 720.0],
        "euler=xyz,30,20,10&views=world&frame=unreal&quat=jpl&reading=passive",
    );
}

#[test]
fn panel_near_lock_1280x720() {
    render(
        "panel_near_lock_1280x720",
        [1280.0, 720.0],
        "euler=xyz,20,89.5,10",
    );
}

/// The light theme reaches the scene (background, grid, world axes, label halos) and a lab's
/// views and chart; the panel's widgets stay visible.
#[test]
fn light_theme_1280x720() {
    let mut results = egui_kittest::SnapshotResults::new();
    for (name, fragment) in [
        ("light_1280x720", "euler=xyz,30,20,10"),
        ("light_interp_1280x720", "lab=interp"),
    ] {
        let mut harness = Harness::builder()
            .with_size([1280.0, 720.0])
            .with_accessibility_check(false)
            .wgpu()
            .build_eframe(move |cc| RotlabApp::new(cc, Some(fragment)));
        harness.key_press(egui::Key::T);
        harness.run();
        assert!(!harness.state().dark, "T switched to the light theme");
        harness.snapshot(name);
        results.extend(harness.take_snapshot_results());
    }
}

/// The colour-blind-safe colours: Okabe–Ito orange, bluish green, sky blue; the second and third
/// rings dashed.
#[test]
fn safe_colours_1280x720() {
    render(
        "safe_colours_1280x720",
        [1280.0, 720.0],
        "euler=xyz,30,20,10&colors=safe",
    );
}
