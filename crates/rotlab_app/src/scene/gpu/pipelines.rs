//! What the GPU is told about the scene once: the formats of the offscreen targets, the layouts
//! of the uniforms and of the per-part placements, and the pipelines built on them.

use eframe::egui_wgpu::wgpu;
use glam::Mat3;

use crate::scene::mesh::Vertex;

/// Colour format of the offscreen scene: sRGB, so shading happens in linear space and the
/// hardware encodes on write and decodes on read.
pub(super) const SCENE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Depth format of the offscreen scene (guaranteed to support 4× MSAA everywhere, WebGL2 too).
pub(super) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;

/// Per-frame uniforms; layout matches `Uniforms` in `scene.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct Uniforms {
    pub(super) view_proj: [[f32; 4]; 4],
    pub(super) eye: [f32; 4],
    pub(super) light_dir: [f32; 4],
}

/// A part's world-from-local rotation as the vertex shader reads it: one per-instance vertex
/// attribute per column; layout matches locations 3–5 in `scene.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct Placement {
    columns: [[f32; 3]; 3],
}

impl From<Mat3> for Placement {
    fn from(m: Mat3) -> Self {
        Self {
            columns: m.to_cols_array_2d(),
        }
    }
}

/// Bytes of one [`Placement`] (the instance buffer's stride).
pub(super) const PLACEMENT_BYTES: u64 = size_of::<Placement>() as u64;

/// How one of the scene's pipelines blends, writes and tests depth.
pub(super) struct ScenePipelineDesc<'a> {
    pub(super) label: &'a str,
    pub(super) blend: Option<wgpu::BlendState>,
    pub(super) write_mask: wgpu::ColorWrites,
    pub(super) depth_write: bool,
    pub(super) depth_compare: wgpu::CompareFunction,
}

/// One of the scene's pipelines: `scene.wgsl` on the [`Vertex`] + [`Placement`] layout into the
/// offscreen targets; `d` says how it blends, writes and tests depth.
pub(super) fn scene_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    shader: &wgpu::ShaderModule,
    sample_count: u32,
    d: &ScenePipelineDesc<'_>,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(d.label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[
                Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4],
                }),
                Some(wgpu::VertexBufferLayout {
                    array_stride: PLACEMENT_BYTES,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: &wgpu::vertex_attr_array![3 => Float32x3, 4 => Float32x3, 5 => Float32x3],
                }),
            ],
        },
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::TriangleList,
            // Two-sided lighting in the shader; thin parts (wings, fin, grid) need both faces.
            cull_mode: None,
            ..wgpu::PrimitiveState::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(d.depth_write),
            depth_compare: Some(d.depth_compare),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState { count: sample_count, mask: !0, alpha_to_coverage_enabled: false },
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some("fs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: SCENE_FORMAT,
                blend: d.blend,
                write_mask: d.write_mask,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// A pipeline that draws into egui's render pass: `vs_blit`'s one oversized triangle covering
/// the callback's viewport, then `fragment_entry` of `shader`, unblended.
pub(super) fn egui_pass_pipeline(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::PipelineLayout,
    shader: &wgpu::ShaderModule,
    fragment_entry: &str,
    target_format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some("vs_blit"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        // Assumption: egui's render pass has no depth attachment (eframe `depth_buffer: 0`, the
        // app's setting on web and native; kittest has none). A depth buffer there would need a
        // matching `DepthStencilState` here.
        depth_stencil: None,
        // Assumption: egui's pass is single-sampled (eframe `multisampling: 0`, the default).
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some(fragment_entry),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: target_format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// The pipeline that copies the resolved scene into egui's pass, its bind group layout and sampler.
pub(super) fn create_blit(
    device: &wgpu::Device,
    blit_shader: &wgpu::ShaderModule,
    target_format: wgpu::TextureFormat,
) -> (wgpu::RenderPipeline, wgpu::BindGroupLayout, wgpu::Sampler) {
    let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("rotlab scene blit"),
        entries: &[
            wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: true },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                count: None,
            },
        ],
    });
    let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("rotlab scene blit"),
        bind_group_layouts: &[Some(&blit_layout)],
        immediate_size: 0,
    });
    // egui prefers (and on the web always gets) a non-sRGB target and then expects
    // gamma-encoded colours; an sRGB target expects linear ones.
    let fragment_entry = if target_format.is_srgb() {
        "fs_blit_linear"
    } else {
        "fs_blit_gamma"
    };
    let blit_pipeline = egui_pass_pipeline(
        device,
        "rotlab scene blit",
        &blit_pipeline_layout,
        blit_shader,
        fragment_entry,
        target_format,
    );
    // The resolved texture has exactly the viewport's pixel size, so nearest sampling at
    // pixel centres copies texels one to one.
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("rotlab scene blit"),
        mag_filter: wgpu::FilterMode::Nearest,
        min_filter: wgpu::FilterMode::Nearest,
        ..wgpu::SamplerDescriptor::default()
    });

    (blit_pipeline, blit_layout, sampler)
}

/// The bind group layout of the [`Uniforms`] buffer.
pub(super) fn create_uniform_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    uniform_buffer_layout(
        device,
        "rotlab scene uniforms",
        0,
        wgpu::ShaderStages::VERTEX_FRAGMENT,
        size_of::<Uniforms>() as u64,
    )
}

/// A bind group layout of one uniform buffer of `size` bytes at `binding`, seen by `visibility`.
pub(super) fn uniform_buffer_layout(
    device: &wgpu::Device,
    label: &str,
    binding: u32,
    visibility: wgpu::ShaderStages,
    size: u64,
) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some(label),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding,
            visibility,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: wgpu::BufferSize::new(size),
            },
            count: None,
        }],
    })
}
