//! The flat fill behind every panel (see [`Backdrop`]).

use eframe::egui_wgpu::wgpu;

use super::pipelines::{egui_pass_pipeline, uniform_buffer_layout};
use crate::palette::linear_from_srgb;

/// The app's backdrop: one flat colour behind every panel, drawn by the cheapest pipeline there is
/// (one triangle, no texture, no blending), so that egui does not have to fill the panels.
///
/// Why: egui's own shader fills a pixel at the cost of its general path (texture filtering
/// choices, wrap modes, dithering). On a software rasteriser (`SwiftShader`, the WebGPU of a
/// machine without a usable GPU) that made the panel and scene backgrounds alone cost about
/// 110 ms of rendering per 1280×720 frame, measured against about 3 ms for this flat fill.
pub(super) struct Backdrop {
    pipeline: wgpu::RenderPipeline,
    /// One `vec4<f32>`: the colour as the target stores it.
    buffer: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    /// egui's non-sRGB target takes gamma-encoded values as they are; an sRGB one wants linear.
    target_is_srgb: bool,
    /// The sRGB colour last written, so an unchanged colour costs no upload.
    srgb: Option<[f32; 3]>,
}

impl Backdrop {
    pub(super) fn new(
        device: &wgpu::Device,
        shader: &wgpu::ShaderModule,
        target_format: wgpu::TextureFormat,
    ) -> Self {
        let layout = uniform_buffer_layout(
            device,
            "rotlab backdrop",
            2,
            wgpu::ShaderStages::FRAGMENT,
            16,
        );
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("rotlab backdrop"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = egui_pass_pipeline(
            device,
            "rotlab backdrop",
            &pipeline_layout,
            shader,
            "fs_backdrop",
            target_format,
        );
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("rotlab backdrop"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("rotlab backdrop"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 2,
                resource: buffer.as_entire_binding(),
            }],
        });
        Self {
            pipeline,
            buffer,
            bind_group,
            target_is_srgb: target_format.is_srgb(),
            srgb: None,
        }
    }

    pub(super) fn set_color(&mut self, queue: &wgpu::Queue, srgb: [f32; 3]) {
        if self.srgb == Some(srgb) {
            return;
        }
        let rgba = backdrop_rgba(srgb, self.target_is_srgb);
        queue.write_buffer(&self.buffer, 0, bytemuck::cast_slice(&rgba));
        self.srgb = Some(srgb);
    }

    /// Fills the pass's viewport with the colour last set.
    pub(super) fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// What the backdrop shader writes for the sRGB colour `srgb`: the same numbers into a non-sRGB
/// target (egui's, which holds gamma-encoded values), linear ones into an sRGB target (the
/// hardware encodes them on write). Opaque.
fn backdrop_rgba(srgb: [f32; 3], target_is_srgb: bool) -> [f32; 4] {
    let [r, g, b] = if target_is_srgb {
        srgb.map(linear_from_srgb)
    } else {
        srgb
    };
    [r, g, b, 1.0]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_backdrop_is_written_in_the_targets_encoding() {
        let panel = [27.0 / 255.0; 3];
        // A non-sRGB target stores what it is given: egui's gamma-encoded numbers.
        assert_eq!(
            backdrop_rgba(panel, false),
            [27.0 / 255.0, 27.0 / 255.0, 27.0 / 255.0, 1.0]
        );
        // An sRGB target encodes on write, so it is given linear values; sRGB 27 is linear
        // ((27/255 + 0.055) / 1.055)^2.4 ≈ 0.01096.
        let [r, g, b, a] = backdrop_rgba(panel, true);
        assert!((r - 0.010_96).abs() < 1e-5, "{r}");
        assert_eq!([r, r, 1.0], [g, b, a]);
        // White and black are the same in both encodings.
        assert_eq!(backdrop_rgba([1.0; 3], true), [1.0; 4]);
        assert_eq!(backdrop_rgba([0.0; 3], true), [0.0, 0.0, 0.0, 1.0]);
    }
}
