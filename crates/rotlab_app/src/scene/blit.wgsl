// Copies the resolved scene texture into egui's render pass. egui has already set the viewport
// to the callback rect, so one oversized triangle covers exactly that rect.

@group(0) @binding(0) var scene_color: texture_2d<f32>;
@group(0) @binding(1) var scene_sampler: sampler;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_blit(@builtin(vertex_index) index: u32) -> VertexOut {
    let x = f32((index << 1u) & 2u);
    let y = f32(index & 2u);
    var out: VertexOut;
    out.clip = vec4<f32>(2.0 * x - 1.0, 1.0 - 2.0 * y, 0.0, 1.0);
    out.uv = vec2<f32>(x, y);
    return out;
}

fn gamma_from_linear(rgb: vec3<f32>) -> vec3<f32> {
    let cutoff = rgb < vec3<f32>(0.0031308);
    let lower = rgb * vec3<f32>(12.92);
    let higher = vec3<f32>(1.055) * pow(rgb, vec3<f32>(1.0 / 2.4)) - vec3<f32>(0.055);
    return select(higher, lower, cutoff);
}

// For an sRGB target (the hardware encodes): write linear.
@fragment
fn fs_blit_linear(in: VertexOut) -> @location(0) vec4<f32> {
    let c = textureSampleLevel(scene_color, scene_sampler, in.uv, 0.0);
    return vec4<f32>(c.rgb, 1.0);
}

// For a non-sRGB target (egui's preference, and always on the web): encode to sRGB ourselves.
@fragment
fn fs_blit_gamma(in: VertexOut) -> @location(0) vec4<f32> {
    let c = textureSampleLevel(scene_color, scene_sampler, in.uv, 0.0);
    return vec4<f32>(gamma_from_linear(c.rgb), 1.0);
}

// The app's backdrop: one flat colour, already in the target's encoding (see `Backdrop` in
// gpu.rs). egui's viewport is the callback rect, which the same oversized triangle covers.
@group(0) @binding(2) var<uniform> backdrop_color: vec4<f32>;

@fragment
fn fs_backdrop() -> @location(0) vec4<f32> {
    return backdrop_color;
}
