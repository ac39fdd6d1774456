//! The one shape of GPU drawing the app does inside egui's render pass: a
//! WGSL program with one vertex-stage uniform at binding 0, one growable
//! vertex (or instance) buffer of a `Pod` item, premultiplied-alpha
//! blending into egui's target, no depth. The mechanism (instanced rounded
//! boxes) and the 3-D phase view (line segments) are both one of these,
//! created once per device; each frame writes the uniform and the items
//! with `queue.write_buffer` (the buffer only grows, to the next power of
//! two), and draws them in one call.

use bytemuck::Pod;
use egui_wgpu::{CallbackResources, CallbackTrait, ScreenDescriptor};
use wgpu::util::DeviceExt;

/// What differs between the overlays.
pub struct OverlaySpec<'a> {
    /// Names the shader, buffers and pipeline in GPU tooling.
    pub label: &'a str,
    pub wgsl: &'a str,
    /// Bytes of the uniform (its size fixes the buffer).
    pub uniform: &'a [u8],
    /// The item's attributes, in WGSL location order.
    pub attributes: &'a [wgpu::VertexAttribute],
    /// Per instance (each item drawn `vertices_per_item` times) or per
    /// vertex (the items are the vertices).
    pub step_mode: wgpu::VertexStepMode,
    pub topology: wgpu::PrimitiveTopology,
    pub initial_capacity: usize,
}

/// GPU resources of one overlay, items of type `T`.
pub struct Overlay<T: Pod> {
    label: String,
    pipeline: wgpu::RenderPipeline,
    uniform: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    items: wgpu::Buffer,
    step_mode: wgpu::VertexStepMode,
    capacity: usize,
    count: u32,
    _item: std::marker::PhantomData<T>,
}

impl<T: Pod> Overlay<T> {
    /// Builds the pipeline for egui's render pass (its target `format`,
    /// `samples` MSAA).
    pub fn new(
        device: &wgpu::Device,
        spec: &OverlaySpec,
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> Self {
        let label = spec.label;
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(label),
            source: wgpu::ShaderSource::Wgsl(spec.wgsl.into()),
        });
        let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: spec.uniform,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(label),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform.as_entire_binding(),
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(label),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(label),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<T>() as u64,
                    step_mode: spec.step_mode,
                    attributes: spec.attributes,
                })],
            },
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    blend: Some(wgpu::BlendState::PREMULTIPLIED_ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            primitive: wgpu::PrimitiveState {
                topology: spec.topology,
                ..Default::default()
            },
            depth_stencil: None,
            multisample: wgpu::MultisampleState {
                count: samples,
                ..Default::default()
            },
            multiview_mask: None,
            cache: None,
        });
        let capacity = spec.initial_capacity.max(1);
        Self {
            items: item_buffer::<T>(device, label, capacity),
            label: label.to_string(),
            pipeline,
            uniform,
            bind_group,
            step_mode: spec.step_mode,
            capacity,
            count: 0,
            _item: std::marker::PhantomData,
        }
    }

    /// Uploads this frame's uniform and items.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        uniform: &[u8],
        items: &[T],
    ) {
        queue.write_buffer(&self.uniform, 0, uniform);
        if items.len() > self.capacity {
            self.capacity = items.len().next_power_of_two();
            self.items = item_buffer::<T>(device, &self.label, self.capacity);
        }
        queue.write_buffer(&self.items, 0, bytemuck::cast_slice(items));
        self.count = items.len() as u32;
    }

    /// One draw call of the uploaded items: `vertices_per_item` vertices
    /// for each instance, or the items themselves as vertices.
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'static>, vertices_per_item: u32) {
        if self.count == 0 {
            return;
        }
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.set_vertex_buffer(0, self.items.slice(..));
        match self.step_mode {
            wgpu::VertexStepMode::Instance => pass.draw(0..vertices_per_item, 0..self.count),
            wgpu::VertexStepMode::Vertex => pass.draw(0..self.count, 0..1),
        }
    }
}

fn item_buffer<T>(device: &wgpu::Device, label: &str, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: (capacity * std::mem::size_of::<T>()) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Puts a pipeline into a renderer's callback resources, once.
pub fn install<P: Send + Sync + 'static>(
    state: &egui_wgpu::RenderState,
    make: impl FnOnce(&wgpu::Device, wgpu::TextureFormat) -> P,
) {
    let mut renderer = state.renderer.write();
    let resources: &mut CallbackResources = &mut renderer.callback_resources;
    if resources.get::<P>().is_none() {
        let p = make(&state.device, state.target_format);
        resources.insert(p);
    }
}

/// One frame's copy of what an overlay draws (the mechanism's shapes, the
/// 3-D view's segments): how it uploads itself into its pipeline and
/// draws. [`OverlayFrame::paint_callback`] hands it to egui_wgpu; without
/// an installed pipeline (a UI test without a GPU) it draws nothing.
pub trait OverlayFrame: Send + Sync + Sized + 'static {
    /// The pipeline in egui_wgpu's callback resources ([`install`]).
    type Pipeline: Send + Sync + 'static;

    fn prepare(
        &self,
        pipeline: &mut Self::Pipeline,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        pixels_per_point: f32,
    );

    fn paint(pipeline: &Self::Pipeline, pass: &mut wgpu::RenderPass<'static>);

    /// The egui paint callback drawing this frame in `rect`.
    fn paint_callback(self, rect: egui::Rect) -> egui::PaintCallback {
        egui_wgpu::Callback::new_paint_callback(rect, OverlayCallback(self))
    }
}

/// The egui_wgpu callback of an [`OverlayFrame`].
struct OverlayCallback<F>(F);

impl<F: OverlayFrame> CallbackTrait for OverlayCallback<F> {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        screen: &ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(p) = resources.get_mut::<F::Pipeline>() {
            self.0.prepare(p, device, queue, screen.pixels_per_point);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        if let Some(p) = resources.get::<F::Pipeline>() {
            F::paint(p, pass);
        }
    }
}
