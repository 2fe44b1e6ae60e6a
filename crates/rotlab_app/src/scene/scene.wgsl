// Scene shading: Lambert key light + hemisphere ambient + a soft rim, two-sided.
// Outputs linear colour; the offscreen target is sRGB, so the hardware encodes it.

struct Uniforms {
    view_proj: mat4x4<f32>,
    // xyz: camera position (world).
    eye: vec4<f32>,
    // xyz: unit direction towards the key light (world).
    light_dir: vec4<f32>,
};

@group(0) @binding(0) var<uniform> u: Uniforms;

// Position and normal are in the part's own frame; `world_from_local` (per instance, one
// column per location) is a rotation that places the part in the world.
struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    @location(3) world_from_local_x: vec3<f32>,
    @location(4) world_from_local_y: vec3<f32>,
    @location(5) world_from_local_z: vec3<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    let world_from_local = mat3x3<f32>(v.world_from_local_x, v.world_from_local_y, v.world_from_local_z);
    let world = world_from_local * v.position;
    var out: VertexOut;
    out.clip = u.view_proj * vec4<f32>(world, 1.0);
    out.world = world;
    // A rotation turns normals as it turns positions (and keeps a zero normal zero).
    out.normal = world_from_local * v.normal;
    out.color = v.color;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let len = length(in.normal);
    // A zero normal marks unlit geometry (grid lines, sectors).
    if len < 0.5 {
        return in.color;
    }
    let view = normalize(u.eye.xyz - in.world);
    var n = in.normal / len;
    if dot(n, view) < 0.0 {
        n = -n;
    }
    let key = max(dot(n, u.light_dir.xyz), 0.0);
    let sky = vec3<f32>(0.30, 0.32, 0.36);
    let ground = vec3<f32>(0.10, 0.09, 0.085);
    let ambient = mix(ground, sky, 0.5 + 0.5 * n.z);
    let rim = pow(1.0 - max(dot(n, view), 0.0), 3.0) * 0.18;
    let rgb = in.color.rgb * (ambient + 0.85 * key) + vec3<f32>(rim);
    return vec4<f32>(rgb, in.color.a);
}
