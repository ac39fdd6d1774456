//! The 3-D time-contained phase view (x1, x1', t) with wgpu: the curve of
//! the trace window as line segments in the unit box (x1 across, x1' up,
//! t along the third axis, newest at +1, so the curve scrolls along t as
//! the simulation runs), the box's axes, and the pipeline and paint
//! callback that draw them through an [`OrbitCamera`]'s matrix. The
//! pipeline is installed with the mechanism's in the one render state, so
//! the window and the headless path draw it alike.

use bytemuck::{Pod, Zeroable};
use glam::Mat4;

use super::overlay::{Overlay, OverlayFrame, OverlaySpec};

/// One vertex: a point in the unit box and its shade (see `phase3d.wgsl`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Vertex {
    pub pos: [f32; 3],
    /// Age along the window (0 oldest, 1 newest); negative for the axes.
    pub shade: f32,
}

// WGSL: vec3<f32> + f32 = 16 bytes per vertex; the uniform is one mat4x4.
const _: () = assert!(std::mem::size_of::<Vertex>() == 16);
const _: () = assert!(std::mem::size_of::<[f32; 16]>() == 64);

/// One point of the motion: (t, x1, x1').
pub type PhasePoint = (f64, f64, f64);

/// Half-ranges below this are not stretched (a body at rest stays flat).
const MIN_HALF: [f64; 2] = [1e-6, 1e-4];

/// The box's three axes from the corner (-1, -1, -1), and the curve of
/// `points` (sorted in t) within `[t_now - window, t_now]` as segments:
/// x1 and x1' scaled to [-1, 1] over their range, t to [-1, 1] over the
/// window. Returns the vertices and the ranges used (for axis labels).
pub fn vertices(points: &[PhasePoint], t_now: f64, window: f64) -> (Vec<Vertex>, Ranges) {
    let t0 = t_now - window;
    let inside: Vec<&PhasePoint> = points
        .iter()
        .filter(|p| p.0 >= t0 && p.0 <= t_now)
        .collect();
    let range = |f: fn(&PhasePoint) -> f64, min_half: f64| {
        let (lo, hi) = inside
            .iter()
            .map(|p| f(p))
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        if lo.is_finite() {
            (0.5 * (lo + hi), (0.5 * (hi - lo)).max(min_half))
        } else {
            (0.0, min_half)
        }
    };
    let ranges = Ranges {
        x1: range(|p| p.1, MIN_HALF[0]),
        v1: range(|p| p.2, MIN_HALF[1]),
        t: (t0, t_now),
    };
    let w = window.max(1e-9);
    let at = |p: &PhasePoint| Vertex {
        pos: [
            ((p.1 - ranges.x1.0) / ranges.x1.1) as f32,
            ((p.2 - ranges.v1.0) / ranges.v1.1) as f32,
            (2.0 * (p.0 - t0) / w - 1.0) as f32,
        ],
        shade: ((p.0 - t0) / w) as f32,
    };
    let axis = |to: [f32; 3]| {
        [
            Vertex {
                pos: [-1.0; 3],
                shade: -1.0,
            },
            Vertex {
                pos: to,
                shade: -1.0,
            },
        ]
    };
    let mut out: Vec<Vertex> = [
        axis([1.0, -1.0, -1.0]),
        axis([-1.0, 1.0, -1.0]),
        axis([-1.0, -1.0, 1.0]),
    ]
    .concat();
    out.reserve(2 * inside.len());
    for pair in inside.windows(2) {
        let (a, b) = (at(pair[0]), at(pair[1]));
        if a.pos.iter().chain(&b.pos).all(|v| v.is_finite()) {
            out.push(a);
            out.push(b);
        }
    }
    (out, ranges)
}

/// The data ranges behind the unit box: (centre, half-range) of x1 and
/// x1', and the window's (start, end) in t.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ranges {
    pub x1: (f64, f64),
    pub v1: (f64, f64),
    pub t: (f64, f64),
}

const INITIAL_CAPACITY: usize = 8192;

/// GPU resources of the 3-D view; lives in egui_wgpu's callback resources.
pub struct Phase3dPipeline {
    overlay: Overlay<Vertex>,
}

impl Phase3dPipeline {
    /// A line-list pipeline for egui's render pass (its format, no depth).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, samples: u32) -> Self {
        let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32];
        let spec = OverlaySpec {
            label: "phase3d",
            wgsl: include_str!("../../shaders/phase3d.wgsl"),
            uniform: bytemuck::bytes_of(&[0.0f32; 16]),
            attributes: &attributes,
            step_mode: wgpu::VertexStepMode::Vertex,
            topology: wgpu::PrimitiveTopology::LineList,
            initial_capacity: INITIAL_CAPACITY,
        };
        Self {
            overlay: Overlay::new(device, &spec, format, samples),
        }
    }

    /// Uploads this frame's matrix and vertices.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        clip: &Mat4,
        vertices: &[Vertex],
    ) {
        let m = clip.to_cols_array();
        self.overlay
            .prepare(device, queue, bytemuck::bytes_of(&m), vertices);
    }

    /// One draw call of the uploaded segments.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'static>) {
        self.overlay.paint(pass, 2);
    }
}

/// One frame of the 3-D view, handed to egui_wgpu; does nothing without
/// an installed [`Phase3dPipeline`] (a UI test without a GPU).
pub struct Phase3dCallback {
    pub clip: Mat4,
    pub vertices: Vec<Vertex>,
}

impl Phase3dCallback {
    /// Installs the pipeline in a renderer's callback resources (once).
    pub fn install(state: &egui_wgpu::RenderState) {
        super::overlay::install(state, |device, format| {
            Phase3dPipeline::new(device, format, 1)
        });
    }
}

impl OverlayFrame for Phase3dCallback {
    type Pipeline = Phase3dPipeline;

    fn prepare(
        &self,
        pipeline: &mut Phase3dPipeline,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _pixels_per_point: f32,
    ) {
        pipeline.prepare(device, queue, &self.clip, &self.vertices);
    }

    fn paint(pipeline: &Phase3dPipeline, pass: &mut wgpu::RenderPass<'static>) {
        pipeline.paint(pass);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle(t_end: f64) -> Vec<PhasePoint> {
        (0..=400)
            .map(|i| {
                let t = t_end - 4.0 + 0.01 * i as f64;
                (t, 0.01 * (7.0 * t).sin(), 0.07 * (7.0 * t).cos())
            })
            .collect()
    }

    /// The curve fills the unit box (x1 and x1' reach +-1), its newest
    /// point sits at t = +1 with shade 1, and the three axes come first.
    #[test]
    fn curve_in_the_unit_box() {
        let (v, r) = vertices(&circle(10.0), 10.0, 2.0);
        assert_eq!(v.len(), 6 + 2 * 200, "{}", v.len());
        assert!(v[..6].iter().all(|q| q.shade < 0.0));
        let curve = &v[6..];
        for q in curve {
            assert!(q.pos.iter().all(|c| c.abs() <= 1.0 + 1e-5), "{q:?}");
        }
        let max = |k: usize| curve.iter().map(|q| q.pos[k].abs()).fold(0.0, f32::max);
        assert!(max(0) > 0.99 && max(1) > 0.99);
        let last = curve.last().unwrap();
        assert!((last.pos[2] - 1.0).abs() < 1e-6 && (last.shade - 1.0).abs() < 1e-6);
        assert!((r.t.0 - 8.0).abs() < 1e-12 && (r.x1.1 - 0.01).abs() < 1e-4);
    }

    /// Scrolling: as the simulation advances by dt, a given sample moves
    /// back along t by 2 dt / window in the box.
    #[test]
    fn curve_scrolls_along_t() {
        let pts = circle(10.0);
        let find = |v: &[Vertex], t: f64, t_now: f64| {
            v.iter()
                .find(|q| ((q.shade as f64) * 2.0 + t_now - 2.0 - t).abs() < 1e-4)
                .map(|q| q.pos[2])
        };
        let (a, _) = vertices(&pts, 9.5, 2.0);
        let (b, _) = vertices(&pts, 10.0, 2.0);
        let (za, zb) = (find(&a, 9.0, 9.5).unwrap(), find(&b, 9.0, 10.0).unwrap());
        assert!(((za - zb) - 0.5).abs() < 1e-4, "{za} -> {zb}");
    }

    /// No points, NaN or a motionless body: only the axes, or a flat curve,
    /// never a non-finite vertex.
    #[test]
    fn degenerate_input() {
        let (v, _) = vertices(&[], 1.0, 2.0);
        assert_eq!(v.len(), 6);
        let still: Vec<PhasePoint> = (0..10).map(|i| (0.1 * i as f64, 0.0, 0.0)).collect();
        let (v, _) = vertices(&still, 1.0, 2.0);
        assert!(v.iter().all(|q| q.pos.iter().all(|c| c.is_finite())));
        let bad = vec![(0.5, f64::NAN, 0.0), (0.6, 0.0, 0.0)];
        let (v, _) = vertices(&bad, 1.0, 2.0);
        assert!(v.iter().all(|q| q.pos.iter().all(|c| c.is_finite())));
    }
}
