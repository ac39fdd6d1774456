// Instanced anti-aliased shapes for the mechanism view: every instance is a
// rotated rounded box (a capsule when the corner radius equals the half
// height, a disc when both halves equal the radius), filled and outlined,
// with the edge smoothed over one pixel by its signed distance.

struct View {
    // world -> clip
    clip_from_world: mat4x4<f32>,
    // world units per pixel (for the anti-aliasing margin)
    world_per_pixel: f32,
    _pad0: f32,
    _pad1: f32,
    _pad2: f32,
};

@group(0) @binding(0) var<uniform> view: View;

struct Instance {
    @location(0) center: vec2<f32>,
    @location(1) half_size: vec2<f32>,
    @location(2) axis: vec2<f32>,
    @location(3) radius_outline: vec2<f32>,
    @location(4) fill: vec4<f32>,
    @location(5) line: vec4<f32>,
};

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) local: vec2<f32>,
    @location(1) half_size: vec2<f32>,
    @location(2) radius_outline: vec2<f32>,
    @location(3) fill: vec4<f32>,
    @location(4) line: vec4<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) vi: u32, inst: Instance) -> VsOut {
    let corner = vec2<f32>(f32(vi & 1u) * 2.0 - 1.0, f32((vi >> 1u) & 1u) * 2.0 - 1.0);
    let pad = 2.0 * view.world_per_pixel;
    let local = corner * (inst.half_size + vec2<f32>(pad, pad));
    let rotated = vec2<f32>(
        inst.axis.x * local.x - inst.axis.y * local.y,
        inst.axis.y * local.x + inst.axis.x * local.y,
    );
    var out: VsOut;
    out.position = view.clip_from_world * vec4<f32>(inst.center + rotated, 0.0, 1.0);
    out.local = local;
    out.half_size = inst.half_size;
    out.radius_outline = inst.radius_outline;
    out.fill = inst.fill;
    out.line = inst.line;
    return out;
}

fn rounded_box(p: vec2<f32>, half_size: vec2<f32>, r: f32) -> f32 {
    let q = abs(p) - (half_size - vec2<f32>(r, r));
    return length(max(q, vec2<f32>(0.0, 0.0))) + min(max(q.x, q.y), 0.0) - r;
}

@fragment
fn fs_main(in: VsOut) -> @location(0) vec4<f32> {
    let d = rounded_box(in.local, in.half_size, in.radius_outline.x);
    let aa = max(fwidth(d), 1e-6);
    let coverage = clamp(0.5 - d / aa, 0.0, 1.0);
    // Inside the outline band the line colour, deeper the fill.
    let inner = clamp(0.5 - (d + in.radius_outline.y) / aa, 0.0, 1.0);
    let colour = mix(in.line, in.fill, inner);
    // Premultiplied alpha, as egui's render pass blends.
    let a = colour.a * coverage;
    return vec4<f32>(colour.rgb * a, a);
}
