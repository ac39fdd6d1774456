// The 3-D time-contained phase view (x1, x1', t): line segments in the
// unit box, projected by the orbit camera. `shade` in 0..1 is the age of a
// curve vertex (0 oldest, 1 newest: blue to orange); a negative shade
// marks the box's axes (grey).

struct View {
    clip_from_world: mat4x4<f32>,
};

@group(0) @binding(0) var<uniform> view: View;

struct VsIn {
    @location(0) pos: vec3<f32>,
    @location(1) shade: f32,
};

struct VsOut {
    @builtin(position) position: vec4<f32>,
    @location(0) colour: vec4<f32>,
};

@vertex
fn vs_main(v: VsIn) -> VsOut {
    var out: VsOut;
    out.position = view.clip_from_world * vec4<f32>(v.pos, 1.0);
    if (v.shade < 0.0) {
        out.colour = vec4<f32>(0.55, 0.55, 0.55, 1.0);
    } else {
        let old = vec3<f32>(0.24, 0.47, 0.86);
        let young = vec3<f32>(0.92, 0.59, 0.16);
        out.colour = vec4<f32>(mix(old, young, clamp(v.shade, 0.0, 1.0)), 1.0);
    }
    return out;
}

@fragment
fn fs_main(frag: VsOut) -> @location(0) vec4<f32> {
    return frag.colour;
}
