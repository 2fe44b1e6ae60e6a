//! Snapshots of the 3D scene alone, rendered with wgpu (lavapipe in CI) through `egui_kittest`.
//!
//! Create or update the PNGs with `UPDATE_SNAPSHOTS=1 cargo test -p rotlab_app --test scene_snapshot`.

use egui_kittest::Harness;
use egui_kittest::wgpu::{WgpuTestRenderer, create_render_state, default_wgpu_setup};
use rotlab_app::scene::{self, OrbitCamera, SceneDesc};
use rotlab_core::{DVec3, EulerConvention, Rotation};

/// Renders `desc` in a 640×480 harness whose wgpu device is the one `scene::init` saw.
fn render(name: &str, desc: SceneDesc) {
    let render_state = create_render_state(
        default_wgpu_setup(),
        eframe::egui_wgpu::RendererOptions::PREDICTABLE,
    );
    scene::init(&render_state);
    let mut camera = OrbitCamera::default();
    let mut harness = Harness::builder()
        .with_size([640.0, 480.0])
        .renderer(WgpuTestRenderer::from_render_state(render_state))
        .build_ui(move |ui| {
            scene::show(ui, &mut camera, &desc);
        });
    harness.run();
    harness.snapshot(name);
}

fn notes_xyz(degrees: [f64; 3]) -> SceneDesc {
    let radians = degrees.map(f64::to_radians);
    let rotation =
        Rotation::from_euler(EulerConvention::NOTES_XYZ, radians).expect("finite angles");
    let mut desc = SceneDesc::new(rotation, EulerConvention::NOTES_XYZ);
    // The panel's own numbers: keep them, as the app does mid-drag.
    desc.euler_angles = radians;
    desc
}

#[test]
fn scene_identity() {
    render("scene_identity", notes_xyz([0.0, 0.0, 0.0]));
}

#[test]
fn scene_generic() {
    render("scene_generic", notes_xyz([30.0, -20.0, 50.0]));
}

#[test]
fn scene_locked() {
    // β = 90° in the notes' extrinsic x-y-z: the x (α) and z (γ) rings coincide.
    render("scene_locked", notes_xyz([25.0, 90.0, 0.0]));
}

#[test]
fn scene_probe() {
    let mut desc = notes_xyz([10.0, 35.0, 70.0]);
    desc.show_gimbal = false;
    desc.probe = Some(DVec3::new(1.6, 0.4, 0.9));
    render("scene_probe", desc);
}
