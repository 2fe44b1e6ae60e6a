//! The bridge between egui and the scene renderer: the paint callback and its resource lookup.
//! The only place where `egui_wgpu`'s callback types meet the wgpu renderer.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use eframe::egui_wgpu::{self, wgpu};

use super::OrbitCamera;
use super::content::SceneGeometry;
use super::gpu::{FrameInput, Msaa, SceneRenderer};

/// How many scene pictures were drawn so far (see [`SceneRenderer::passes_drawn`]); 0 before
/// [`init`].
pub fn passes_drawn(render_state: &egui_wgpu::RenderState) -> u64 {
    let renderer = render_state.renderer.read();
    renderer
        .callback_resources
        .get::<SceneRenderer>()
        .map_or(0, SceneRenderer::passes_drawn)
}

/// Creates the renderer once and stores it in `egui_wgpu`'s callback resources; returns its
/// samples per pixel.
pub fn init(render_state: &egui_wgpu::RenderState, msaa: Msaa) -> u32 {
    let mut renderer = render_state.renderer.write();
    if let Some(scene) = renderer.callback_resources.get::<SceneRenderer>() {
        return scene.sample_count();
    }
    let scene = SceneRenderer::new(
        &render_state.device,
        &render_state.adapter,
        render_state.target_format,
        msaa,
    );
    scene.warm_up(&render_state.device, &render_state.queue);
    let samples = scene.sample_count();
    renderer.callback_resources.insert(scene);
    samples
}

/// Logs a missing renderer once instead of every frame.
fn warn_missing() {
    static WARNED: AtomicBool = AtomicBool::new(false);
    if !WARNED.swap(true, Ordering::Relaxed) {
        log::error!("scene: renderer missing; call scene::init with the wgpu render state first");
    }
}

/// One frame of the scene: plain data (the meshes, the camera, the rect in points).
pub struct SceneCallback {
    /// The callback rect in points (the same as the paint callback's rect).
    pub rect: egui::Rect,
    /// What to draw, in world coordinates.
    pub geometry: Arc<SceneGeometry>,
    /// From where.
    pub camera: OrbitCamera,
    /// Which scene this is (the widget id), when several are shown.
    pub view_id: u64,
    /// egui's cumulative pass number, to drop resources of scenes no longer shown.
    pub pass_nr: u64,
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen_descriptor: &egui_wgpu::ScreenDescriptor,
        egui_encoder: &mut wgpu::CommandEncoder,
        callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(renderer) = callback_resources.get_mut::<SceneRenderer>() else {
            warn_missing();
            return Vec::new();
        };
        // The same rounding egui uses for the viewport it sets before `paint`, so the offscreen
        // texture matches the viewport pixel for pixel (high-DPI included).
        let viewport = egui::epaint::ViewportInPixels::from_points(
            &self.rect,
            screen_descriptor.pixels_per_point,
            screen_descriptor.size_in_pixels,
        );
        let size = [viewport.width_px, viewport.height_px].map(|px| u32::try_from(px).unwrap_or(0));
        let aspect = size[0] as f32 / size[1].max(1) as f32;
        let matrices = self.camera.matrices(aspect);
        let frame = FrameInput {
            view_proj: matrices.view_proj,
            eye: matrices.eye,
            geometry: &self.geometry,
        };
        renderer.prepare(
            device,
            queue,
            egui_encoder,
            self.view_id,
            self.pass_nr,
            size,
            &frame,
        );
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        callback_resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(renderer) = callback_resources.get::<SceneRenderer>() else {
            warn_missing();
            return;
        };
        renderer.paint(render_pass, self.view_id);
    }
}

/// The app's backdrop for one frame: the colour behind every panel (see [`super::paint_backdrop`]).
pub struct BackdropCallback {
    /// sRGB-encoded components in 0..1 (egui's `Color32`, opaque).
    pub srgb: [f32; 3],
}

impl egui_wgpu::CallbackTrait for BackdropCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen_descriptor: &egui_wgpu::ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        match callback_resources.get_mut::<SceneRenderer>() {
            Some(renderer) => renderer.prepare_backdrop(queue, self.srgb),
            None => warn_missing(),
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        callback_resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(renderer) = callback_resources.get::<SceneRenderer>() {
            renderer.paint_backdrop(render_pass);
        }
    }
}
