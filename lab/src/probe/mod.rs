//! Probes: a stage's own WGSL functions run on rays a test chooses, for the stability tests and
//! the accuracy charts. `shaders/probe.wgsl` is composed with the stage's modules (less the
//! pixel entry point), so a probe measures exactly the code that renders.

mod dispatch;
mod float;
mod sweep;

use wgpu::util::DeviceExt;

use raystages::error::{Error, Result};
use raystages::gpu::Gpu;
use raystages::scene::{RenderParams, Scene};
use raystages::settings::Method;
use raystages::shader::{self, Module};

use self::dispatch::run;

pub use self::float::{FloatBehaviour, float_behaviour};
pub use self::sweep::{Layout, SweepPoint, f32_ulp, far_sphere_sweep, sphere_truth};

/// A ray in, as `ProbeRay` in `probe.wgsl` (w unused).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ProbeRay {
    pub origin: [f32; 4],
    pub dir: [f32; 4],
}

impl ProbeRay {
    pub fn new(origin: [f32; 3], dir: [f32; 3]) -> ProbeRay {
        ProbeRay {
            origin: [origin[0], origin[1], origin[2], 0.0],
            dir: [dir[0], dir[1], dir[2], 0.0],
        }
    }
}

/// What came back, as `ProbeHit` in `probe.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ProbeHit {
    pub t: f32,
    /// -1 for a miss.
    pub object: i32,
    /// For [`ProbeKind::Shadow`]: 1 if the light reaches the hit point.
    pub lit: u32,
    pub _pad: u32,
    pub n: [f32; 4],
    /// The hit point, as the stage computes it (w unused).
    pub p: [f32; 4],
    /// The bound on `p`'s error, zero for the lecture's method (w unused).
    pub err: [f32; 4],
    /// Where the stage starts a ray leaving the hit on the side its normal faces, as its shadow
    /// ray does (w unused).
    pub spawn: [f32; 4],
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProbeKind {
    /// The closest hit.
    Hit = 0,
    /// The closest hit, and the stage's `light_visible` there.
    Shadow = 1,
    /// The closest hit, its `spawn` on the side away from its normal, where a refracted ray
    /// starts into the surface.
    Inward = 2,
}

/// Runs `rays` through the closest hit (and, for [`ProbeKind::Shadow`], the light test) of
/// `modules` over `scene`. The stage must light its hits (stage 3 on), since the probe calls
/// its `light_visible`.
pub fn probe(
    gpu: &Gpu,
    modules: &[Module],
    scene: &Scene,
    method: Method,
    kind: ProbeKind,
    rays: &[ProbeRay],
) -> Result<Vec<ProbeHit>> {
    scene.check().map_err(Error::runtime)?;
    let mut list: Vec<Module> = modules.iter().copied().filter(|m| *m != shader::MAIN).collect();
    list.push(shader::PROBE);
    let composed = raystages::generated::shader_source(&list, scene, 1);
    let uniform = scene.uniform(RenderParams::new(1, 0.0, 0));
    let constants = vec![method.constant(), ("PROBE_KIND", f64::from(kind as u32))];
    let device = &gpu.device;
    let scene_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("probe scene"),
        contents: bytemuck::bytes_of(&uniform),
        usage: wgpu::BufferUsages::UNIFORM,
    });
    let out = run(
        gpu,
        &composed,
        &constants,
        bytemuck::cast_slice(rays),
        rays.len() * std::mem::size_of::<ProbeHit>(),
        rays.len(),
        Some(&scene_buffer),
    )?;
    Ok(bytemuck::pod_collect_to_vec(&out))
}
