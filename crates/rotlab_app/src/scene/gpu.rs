//! The wgpu side of the scene: pipelines (created once), the offscreen MSAA + depth targets
//! (recreated on resize), per-frame buffers, and the blit into egui's render pass.
//!
//! Only wgpu here (through eframe's re-export); egui types stay in the bridge.
//!
//! Why offscreen: egui's own render pass has no MSAA on the web and no depth attachment (the app
//! uses `depth_buffer: 0`, kittest has none), so the 3D scene is drawn into our own MSAA
//! ([`Msaa`]) colour and depth textures, resolved, and then copied into egui's pass by a tiny blit
//! pipeline.

use std::collections::HashMap;
use std::sync::Arc;

use eframe::egui_wgpu::wgpu;
use glam::{Mat3, Mat4, Vec3};

use super::content::{BACKGROUND_SRGB, Pass, SceneGeometry};
use super::mesh::{Mesh, Vertex};
use super::obj::linear_from_srgb;

/// Colour format of the offscreen scene: sRGB, so shading happens in linear space and the
/// hardware encodes on write and decodes on read.
const SCENE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Depth format of the offscreen scene (guaranteed to support 4× MSAA everywhere, WebGL2 too).
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
/// MSAA sample count on a GPU (falls back to 1 if the adapter cannot do it).
const MSAA_SAMPLES: u32 = 4;

/// How many samples per pixel the scene is rendered with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Msaa {
    /// 4× on a GPU; 1 on a software rasteriser (`SwiftShader`, llvmpipe, lavapipe), where 4× MSAA
    /// halves the frame rate and doubles the time to the first frame.
    Auto,
    /// Exactly this many samples (if the adapter supports it; else 1).
    Samples(u32),
}

/// A CPU adapter: reported as one, or named like a known software rasteriser (a browser's WebGPU
/// does not always say).
#[must_use]
pub fn is_software(name: &str, device_type: wgpu::DeviceType) -> bool {
    let name = name.to_lowercase();
    device_type == wgpu::DeviceType::Cpu
        || ["swiftshader", "llvmpipe", "lavapipe", "softpipe"]
            .iter()
            .any(|s| name.contains(s))
}

/// Per-frame uniforms; layout matches `Uniforms` in `scene.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct Uniforms {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    light_dir: [f32; 4],
}

/// A part's world-from-local rotation as the vertex shader reads it: one per-instance vertex
/// attribute per column; layout matches locations 3–5 in `scene.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
struct Placement {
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
const PLACEMENT_BYTES: u64 = size_of::<Placement>() as u64;

/// Everything one frame needs from the CPU side: plain data.
#[derive(Clone, Copy, Debug)]
pub struct FrameInput<'a> {
    /// Clip from world.
    pub view_proj: Mat4,
    /// Camera position (world).
    pub eye: Vec3,
    /// Meshes to draw; a part's mesh is uploaded only when it is not the `Arc` the view's buffers
    /// already hold (turning the body only moves the parts).
    pub geometry: &'a Arc<SceneGeometry>,
}

/// A vertex + index buffer pair that grows when a frame needs more room.
struct MeshBuffers {
    label: &'static str,
    vertices: Option<wgpu::Buffer>,
    indices: Option<wgpu::Buffer>,
    index_count: u32,
}

impl MeshBuffers {
    const fn new(label: &'static str) -> Self {
        Self {
            label,
            vertices: None,
            indices: None,
            index_count: 0,
        }
    }

    fn ensure(
        device: &wgpu::Device,
        slot: &mut Option<wgpu::Buffer>,
        label: &str,
        bytes: u64,
        usage: wgpu::BufferUsages,
    ) {
        if slot.as_ref().is_none_or(|b| b.size() < bytes) {
            *slot = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: bytes.next_power_of_two().max(4096),
                usage: usage | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
        }
    }

    fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, mesh: &Mesh) {
        self.index_count = 0;
        if mesh.is_empty() {
            return;
        }
        let vertex_bytes: &[u8] = bytemuck::cast_slice(&mesh.vertices);
        let index_bytes: &[u8] = bytemuck::cast_slice(&mesh.indices);
        Self::ensure(
            device,
            &mut self.vertices,
            self.label,
            vertex_bytes.len() as u64,
            wgpu::BufferUsages::VERTEX,
        );
        Self::ensure(
            device,
            &mut self.indices,
            self.label,
            index_bytes.len() as u64,
            wgpu::BufferUsages::INDEX,
        );
        if let (Some(vb), Some(ib)) = (&self.vertices, &self.indices) {
            queue.write_buffer(vb, 0, vertex_bytes);
            queue.write_buffer(ib, 0, index_bytes);
            self.index_count = mesh.indices.len() as u32;
        }
    }

    fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        if let (Some(vb), Some(ib), true) = (&self.vertices, &self.indices, self.index_count > 0) {
            pass.set_vertex_buffer(0, vb.slice(..));
            pass.set_index_buffer(ib.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..self.index_count, 0, 0..1);
        }
    }
}

/// The size-dependent offscreen textures.
struct Targets {
    size: [u32; 2],
    /// Multisampled colour, `None` when rendering single-sampled straight into `resolved`.
    msaa_view: Option<wgpu::TextureView>,
    resolved_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    blit_bind_group: wgpu::BindGroup,
}

/// The per-view state: one per scene shown, so two scenes in one frame do not overwrite each
/// other's buffers between `prepare` and `paint`.
struct View {
    uniform_buffer: wgpu::Buffer,
    uniform_bind_group: wgpu::BindGroup,
    /// The buffers of `uploaded`'s parts, in its order.
    parts: Vec<MeshBuffers>,
    /// Their placements, one [`Placement`] per part (an instance buffer).
    placements: Option<wgpu::Buffer>,
    targets: Option<Targets>,
    /// The geometry in the buffers: each part's pass and mesh (a mesh `Arc` already held is not
    /// uploaded again).
    uploaded: Option<Arc<SceneGeometry>>,
    /// egui pass number of the last `prepare`, to drop views that are no longer shown.
    last_pass: u64,
    /// The uniforms the picture in `targets` was drawn with (`None`: not drawn yet, or the
    /// geometry or targets changed since). A frame that only changes the panel (a hover, a
    /// typed digit that does not move the body) then reuses the picture instead of redrawing it.
    drawn: Option<Uniforms>,
}

impl View {
    /// Uploads the meshes of `geometry` that its buffers do not hold yet, and the placements.
    fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        geometry: &Arc<SceneGeometry>,
    ) {
        let previous = self.uploaded.take();
        self.parts.truncate(geometry.parts.len());
        for (i, part) in geometry.parts.iter().enumerate() {
            let held = i < self.parts.len()
                && previous
                    .as_ref()
                    .and_then(|g| g.parts.get(i))
                    .is_some_and(|p| Arc::ptr_eq(&p.mesh, &part.mesh));
            if i == self.parts.len() {
                self.parts.push(MeshBuffers::new("rotlab scene part"));
            }
            if !held {
                self.parts[i].upload(device, queue, &part.mesh);
            }
        }
        let placements: Vec<Placement> = geometry
            .parts
            .iter()
            .map(|p| Placement::from(p.world_from_local))
            .collect();
        let bytes: &[u8] = bytemuck::cast_slice(&placements);
        MeshBuffers::ensure(
            device,
            &mut self.placements,
            "rotlab scene placements",
            bytes.len() as u64,
            wgpu::BufferUsages::VERTEX,
        );
        if let Some(buffer) = &self.placements
            && !bytes.is_empty()
        {
            queue.write_buffer(buffer, 0, bytes);
        }
        self.uploaded = Some(Arc::clone(geometry));
        self.drawn = None;
    }

    /// Draws the parts of `pass`, each with its placement.
    fn draw(&self, render_pass: &mut wgpu::RenderPass<'_>, pass: Pass) {
        let (Some(placements), Some(geometry)) = (&self.placements, &self.uploaded) else {
            return;
        };
        for ((i, part), buffers) in (0_u64..).zip(&geometry.parts).zip(&self.parts) {
            if part.pass == pass {
                let at = i * PLACEMENT_BYTES;
                render_pass.set_vertex_buffer(1, placements.slice(at..at + PLACEMENT_BYTES));
                buffers.draw(render_pass);
            }
        }
    }
}

/// A view not prepared for this many egui passes is dropped with its textures.
const STALE_PASSES: u64 = 120;

/// The scene renderer, stored once in `egui_wgpu`'s `CallbackResources`.
pub struct SceneRenderer {
    sample_count: u32,
    opaque_pipeline: wgpu::RenderPipeline,
    translucent_pipeline: wgpu::RenderPipeline,
    ghost_depth_pipeline: wgpu::RenderPipeline,
    blit_pipeline: wgpu::RenderPipeline,
    backdrop: Backdrop,
    /// egui's output format, the format of the pass the blit and the backdrop draw into.
    target_format: wgpu::TextureFormat,
    uniform_layout: wgpu::BindGroupLayout,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    views: HashMap<u64, View>,
    /// Scene render passes recorded so far (frames that reused a picture do not count).
    passes_drawn: u64,
}

fn supports_msaa(adapter: &wgpu::Adapter, format: wgpu::TextureFormat, samples: u32) -> bool {
    adapter
        .get_texture_format_features(format)
        .flags
        .sample_count_supported(samples)
}

/// The sample count for `msaa` on `adapter`: what it asks for, if the formats support it.
fn choose_samples(adapter: &wgpu::Adapter, msaa: Msaa) -> u32 {
    let info = adapter.get_info();
    let wanted = match msaa {
        Msaa::Auto if is_software(&info.name, info.device_type) => 1,
        Msaa::Auto => MSAA_SAMPLES,
        Msaa::Samples(n) => n.max(1),
    };
    if wanted == 1
        || (supports_msaa(adapter, SCENE_FORMAT, wanted)
            && supports_msaa(adapter, DEPTH_FORMAT, wanted))
    {
        wanted
    } else {
        log::warn!(
            "scene: no {wanted}x MSAA for {SCENE_FORMAT:?}/{DEPTH_FORMAT:?}; rendering without"
        );
        1
    }
}

struct ScenePipelineDesc<'a> {
    label: &'a str,
    blend: Option<wgpu::BlendState>,
    write_mask: wgpu::ColorWrites,
    depth_write: bool,
    depth_compare: wgpu::CompareFunction,
}

/// One of the scene's pipelines: `scene.wgsl` on the [`Vertex`] + [`Placement`] layout into the
/// offscreen targets; `d` says how it blends, writes and tests depth.
fn scene_pipeline(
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

impl SceneRenderer {
    /// Creates the pipelines and fixed resources. `target_format` is egui's output format.
    #[must_use]
    pub fn new(
        device: &wgpu::Device,
        adapter: &wgpu::Adapter,
        target_format: wgpu::TextureFormat,
        msaa: Msaa,
    ) -> Self {
        let sample_count = choose_samples(adapter, msaa);

        let scene_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("rotlab scene"),
            source: wgpu::ShaderSource::Wgsl(include_str!("scene.wgsl").into()),
        });
        let uniform_layout = create_uniform_layout(device);
        let scene_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("rotlab scene"),
            bind_group_layouts: &[Some(&uniform_layout)],
            immediate_size: 0,
        });

        let make_scene_pipeline = |d: &ScenePipelineDesc<'_>| {
            scene_pipeline(device, &scene_layout, &scene_shader, sample_count, d)
        };
        let opaque_pipeline = make_scene_pipeline(&ScenePipelineDesc {
            label: "rotlab scene opaque",
            blend: None,
            write_mask: wgpu::ColorWrites::ALL,
            depth_write: true,
            depth_compare: wgpu::CompareFunction::Less,
        });
        let translucent_pipeline = make_scene_pipeline(&ScenePipelineDesc {
            label: "rotlab scene translucent",
            blend: Some(wgpu::BlendState::ALPHA_BLENDING),
            write_mask: wgpu::ColorWrites::ALL,
            depth_write: false,
            depth_compare: wgpu::CompareFunction::LessEqual,
        });
        // The ghost first writes only depth, so its colour pass blends just its front layer.
        let ghost_depth_pipeline = make_scene_pipeline(&ScenePipelineDesc {
            label: "rotlab scene ghost depth",
            blend: None,
            write_mask: wgpu::ColorWrites::empty(),
            depth_write: true,
            depth_compare: wgpu::CompareFunction::Less,
        });

        let blit_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("rotlab scene blit"),
            source: wgpu::ShaderSource::Wgsl(include_str!("blit.wgsl").into()),
        });
        let (blit_pipeline, blit_layout, sampler) =
            create_blit(device, &blit_shader, target_format);
        let backdrop = Backdrop::new(device, &blit_shader, target_format);

        Self {
            sample_count,
            opaque_pipeline,
            translucent_pipeline,
            ghost_depth_pipeline,
            blit_pipeline,
            backdrop,
            target_format,
            uniform_layout,
            blit_layout,
            sampler,
            views: HashMap::new(),
            passes_drawn: 0,
        }
    }

    /// Samples per pixel of the scene (1 = no MSAA).
    #[must_use]
    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    /// How many times a view's picture was drawn (not reused) so far.
    #[must_use]
    pub fn passes_drawn(&self) -> u64 {
        self.passes_drawn
    }

    /// Draws one empty triangle with every pipeline, into 1×1 targets of the real formats, and
    /// submits it. A driver that compiles on first use does that now, while the app lays out
    /// its first frame, instead of when that frame is presented: `SwiftShader` (Chromium's
    /// software GPU) JIT-compiles each pipeline's draw routines at its first draw. The submit
    /// also hands the pipelines to a browser's GPU process now (WebGPU batches commands until
    /// a submit), so it builds them in parallel with the first frame. Nothing here is visible.
    pub fn warm_up(&self, device: &wgpu::Device, queue: &wgpu::Queue) {
        let targets = self.create_targets(device, [1, 1]);
        let view = self.create_view(device);
        let zeroed = |label: &str, size: u64, usage: wgpu::BufferUsages| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage,
                mapped_at_creation: false,
            })
        };
        let vertices = zeroed(
            "rotlab warm-up vertices",
            3 * size_of::<Vertex>() as u64,
            wgpu::BufferUsages::VERTEX,
        );
        let placement = zeroed(
            "rotlab warm-up placement",
            PLACEMENT_BYTES,
            wgpu::BufferUsages::VERTEX,
        );
        let indices = zeroed(
            "rotlab warm-up indices",
            3 * size_of::<u32>() as u64,
            wgpu::BufferUsages::INDEX,
        );
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("rotlab warm-up"),
        });
        {
            let mut pass = begin_scene_pass(&mut encoder, &targets);
            pass.set_bind_group(0, &view.uniform_bind_group, &[]);
            pass.set_vertex_buffer(0, vertices.slice(..));
            pass.set_vertex_buffer(1, placement.slice(..));
            pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
            for pipeline in [
                &self.opaque_pipeline,
                &self.translucent_pipeline,
                &self.ghost_depth_pipeline,
            ] {
                pass.set_pipeline(pipeline);
                pass.draw_indexed(0..3, 0, 0..1);
            }
        }
        self.warm_up_egui_pass(device, &mut encoder, &targets);
        queue.submit([encoder.finish()]);
    }

    /// The backdrop and the blit, drawn once into a 1×1 texture of egui's format (see
    /// [`Self::warm_up`]).
    fn warm_up_egui_pass(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        targets: &Targets,
    ) {
        let target = device
            .create_texture(&wgpu::TextureDescriptor {
                label: Some("rotlab warm-up target"),
                size: wgpu::Extent3d {
                    width: 1,
                    height: 1,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: self.target_format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            })
            .create_view(&wgpu::TextureViewDescriptor::default());
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("rotlab warm-up egui pass"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &target,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.backdrop.pipeline);
        pass.set_bind_group(0, &self.backdrop.bind_group, &[]);
        pass.draw(0..3, 0..1);
        pass.set_pipeline(&self.blit_pipeline);
        pass.set_bind_group(0, &targets.blit_bind_group, &[]);
        pass.draw(0..3, 0..1);
    }

    fn create_targets(&self, device: &wgpu::Device, size: [u32; 2]) -> Targets {
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let texture = |label: &str, format, samples, usage| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let attachment = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let msaa_view = (self.sample_count > 1).then(|| {
            texture(
                "rotlab scene msaa colour",
                SCENE_FORMAT,
                self.sample_count,
                attachment,
            )
        });
        let resolved_view = texture(
            "rotlab scene colour",
            SCENE_FORMAT,
            1,
            attachment | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let depth_view = texture(
            "rotlab scene depth",
            DEPTH_FORMAT,
            self.sample_count,
            attachment,
        );
        let blit_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("rotlab scene blit"),
            layout: &self.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&resolved_view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        Targets {
            size,
            msaa_view,
            resolved_view,
            depth_view,
            blit_bind_group,
        }
    }

    fn create_view(&self, device: &wgpu::Device) -> View {
        let uniform_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("rotlab scene uniforms"),
            size: size_of::<Uniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let uniform_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("rotlab scene uniforms"),
            layout: &self.uniform_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform_buffer.as_entire_binding(),
            }],
        });
        View {
            uniform_buffer,
            uniform_bind_group,
            parts: Vec::new(),
            placements: None,
            targets: None,
            uploaded: None,
            last_pass: 0,
            drawn: None,
        }
    }

    /// Renders view `view_id` (egui pass `pass_nr`) into its offscreen targets of `size_px`,
    /// recording into `encoder`.
    #[expect(
        clippy::too_many_arguments,
        reason = "the parts of one prepare call, all needed"
    )]
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        view_id: u64,
        pass_nr: u64,
        size_px: [u32; 2],
        frame: &FrameInput<'_>,
    ) {
        self.views
            .retain(|_, v| pass_nr.saturating_sub(v.last_pass) < STALE_PASSES);
        if !self.views.contains_key(&view_id) {
            let view = self.create_view(device);
            self.views.insert(view_id, view);
        }
        let max = device.limits().max_texture_dimension_2d;
        let size = size_px.map(|s| s.min(max));
        let needs_targets = !size.contains(&0)
            && self
                .views
                .get(&view_id)
                .is_some_and(|v| v.targets.as_ref().is_none_or(|t| t.size != size));
        let new_targets = needs_targets.then(|| self.create_targets(device, size));
        let Some(view) = self.views.get_mut(&view_id) else {
            return;
        };
        view.last_pass = pass_nr;
        if size.contains(&0) {
            view.targets = None;
            return;
        }
        if let Some(targets) = new_targets {
            view.targets = Some(targets);
            view.drawn = None;
        }

        // Key light from above-right of the viewer, so faces turned to the class are lit.
        let to_eye = frame.eye.normalize_or(Vec3::Z);
        let right = Vec3::Z.cross(to_eye).normalize_or(Vec3::X);
        let light = (to_eye + 0.6 * Vec3::Z + 0.35 * right).normalize();
        let uniforms = Uniforms {
            view_proj: frame.view_proj.to_cols_array_2d(),
            eye: frame.eye.extend(1.0).to_array(),
            light_dir: light.extend(0.0).to_array(),
        };
        if !view
            .uploaded
            .as_ref()
            .is_some_and(|g| Arc::ptr_eq(g, frame.geometry))
        {
            view.upload(device, queue, frame.geometry);
        }
        // The same camera and geometry into the same targets: the picture there is this frame's.
        if view.drawn == Some(uniforms) {
            return;
        }
        let Some(targets) = &view.targets else { return };
        queue.write_buffer(&view.uniform_buffer, 0, bytemuck::bytes_of(&uniforms));
        view.drawn = Some(uniforms);
        self.passes_drawn += 1;
        let mut pass = begin_scene_pass(encoder, targets);
        pass.set_bind_group(0, &view.uniform_bind_group, &[]);
        // Opaque parts, translucent sectors, then the ghost: depth only, then its front layer
        // blended.
        for (pipeline, parts) in [
            (&self.opaque_pipeline, Pass::Opaque),
            (&self.translucent_pipeline, Pass::Translucent),
            (&self.ghost_depth_pipeline, Pass::Ghost),
            (&self.translucent_pipeline, Pass::Ghost),
        ] {
            pass.set_pipeline(pipeline);
            view.draw(&mut pass, parts);
        }
    }

    /// Sets the backdrop's colour (sRGB-encoded components in 0..1, as egui's `Color32`).
    pub fn prepare_backdrop(&mut self, queue: &wgpu::Queue, srgb: [f32; 3]) {
        self.backdrop.set_color(queue, srgb);
    }

    /// Fills egui's viewport (the backdrop callback's rect) with the backdrop colour.
    pub fn paint_backdrop(&self, pass: &mut wgpu::RenderPass<'static>) {
        pass.set_pipeline(&self.backdrop.pipeline);
        pass.set_bind_group(0, &self.backdrop.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }

    /// Copies view `view_id`'s resolved scene into egui's pass (whose viewport egui has set to
    /// the callback rect). Nothing is drawn for an unknown or empty view.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'static>, view_id: u64) {
        let Some(targets) = self.views.get(&view_id).and_then(|v| v.targets.as_ref()) else {
            return;
        };
        pass.set_pipeline(&self.blit_pipeline);
        pass.set_bind_group(0, &targets.blit_bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// Begins the scene's render pass into `targets`: colour cleared to the scene background (and
/// resolved when multisampled), depth cleared and discarded afterwards.
fn begin_scene_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    targets: &Targets,
) -> wgpu::RenderPass<'e> {
    let [r, g, b] = BACKGROUND_SRGB.map(|c| f64::from(linear_from_srgb(c)));
    let (color_view, resolve_target, store) = match &targets.msaa_view {
        Some(msaa) => (msaa, Some(&targets.resolved_view), wgpu::StoreOp::Discard),
        None => (&targets.resolved_view, None, wgpu::StoreOp::Store),
    };
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        // No label: this descriptor is built every frame, and on WebGPU a label is one more
        // string handed to the browser.
        label: None,
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: color_view,
            depth_slice: None,
            resolve_target,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a: 1.0 }),
                store,
            },
        })],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view: &targets.depth_view,
            depth_ops: Some(wgpu::Operations {
                load: wgpu::LoadOp::Clear(1.0),
                store: wgpu::StoreOp::Discard,
            }),
            stencil_ops: None,
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// A pipeline that draws into egui's render pass: `vs_blit`'s one oversized triangle covering
/// the callback's viewport, then `fragment_entry` of `shader`, unblended.
fn egui_pass_pipeline(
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
fn create_blit(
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

/// The app's backdrop: one flat colour behind every panel, drawn by the cheapest pipeline there is
/// (one triangle, no texture, no blending), so that egui does not have to fill the panels.
///
/// Why: egui's own shader fills a pixel at the cost of its general path (texture filtering
/// choices, wrap modes, dithering). On a software rasteriser (`SwiftShader`, the WebGPU of a
/// machine without a usable GPU) that made the panel and scene backgrounds alone cost about
/// 110 ms of rendering per 1280×720 frame, measured against about 3 ms for this flat fill.
struct Backdrop {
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
    fn new(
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

    fn set_color(&mut self, queue: &wgpu::Queue, srgb: [f32; 3]) {
        if self.srgb == Some(srgb) {
            return;
        }
        let rgba = backdrop_rgba(srgb, self.target_is_srgb);
        queue.write_buffer(&self.buffer, 0, bytemuck::cast_slice(&rgba));
        self.srgb = Some(srgb);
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

/// The bind group layout of the [`Uniforms`] buffer.
fn create_uniform_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {
    uniform_buffer_layout(
        device,
        "rotlab scene uniforms",
        0,
        wgpu::ShaderStages::VERTEX_FRAGMENT,
        size_of::<Uniforms>() as u64,
    )
}

/// A bind group layout of one uniform buffer of `size` bytes at `binding`, seen by `visibility`.
fn uniform_buffer_layout(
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

    #[test]
    fn software_rasterisers_are_recognised_by_type_or_name() {
        use wgpu::DeviceType::{Cpu, DiscreteGpu, IntegratedGpu, Other};
        assert!(is_software("", Cpu));
        assert!(is_software("SwiftShader Device (Subzero)", Other));
        assert!(is_software(
            "llvmpipe (LLVM 19.1.7, 256 bits)",
            IntegratedGpu
        ));
        assert!(!is_software("NVIDIA GeForce RTX 3060", DiscreteGpu));
        assert!(
            !is_software("", Other),
            "an unnamed browser adapter gets MSAA"
        );
    }
}
