//! Probes: a stage's own WGSL functions run on rays a test chooses, for the stability tests and
//! the accuracy charts. `shaders/probe.wgsl` is composed with the stage's modules (less the
//! pixel entry point), so a probe measures exactly the code that renders.

use wgpu::util::DeviceExt;

use raystages::error::{Error, Result};
use raystages::gpu::Gpu;
use raystages::scene::{RenderParams, Scene};
use raystages::settings::Method;
use raystages::shader::{self, Module};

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

/// The adapter's float behaviour, from `probe_float.wgsl`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FloatBehaviour {
    pub one_over_zero_is_inf: bool,
    pub zero_times_inf_is_nan: bool,
    pub nan_ne_nan: bool,
    pub nan_bit_test: bool,
    pub min_nan_one_is_one: bool,
    pub max_nan_one_is_one: bool,
    pub inf_minus_inf_is_zero: bool,
    pub sqrt_minus_one_is_nan: bool,
    pub clamp_nan_is_zero: bool,
    /// Adding |x| 2^-23 to x gives the next float up, and 1e-30 is a number, not flushed to
    /// zero (the robust ray offsets' last step and their floor).
    pub ulp_steps: bool,
    /// `abs(0) < 1e-30` and `abs(1e-20) >= 1e-30` (the robust slab and plane tests).
    pub tiny_compares: bool,
}

/// Words that `probe_float.wgsl` writes (a unit test counts its `results[N]`).
const FLOAT_WORDS: usize = 13;

pub fn float_behaviour(gpu: &Gpu) -> Result<FloatBehaviour> {
    let source = shader::compose("", &[shader::PROBE_FLOAT]);
    let inputs = [0.0f32, 1.0];
    let r: Vec<u32> = bytemuck::pod_collect_to_vec(&run(
        gpu,
        &source,
        &[],
        bytemuck::cast_slice(&inputs),
        FLOAT_WORDS * std::mem::size_of::<u32>(),
        1,
        None,
    )?);
    let f = |i: usize| f32::from_bits(r[i]);
    Ok(FloatBehaviour {
        one_over_zero_is_inf: f(0) == f32::INFINITY,
        zero_times_inf_is_nan: f(1).is_nan(),
        nan_ne_nan: r[2] == 1,
        nan_bit_test: r[3] == 1,
        min_nan_one_is_one: f(4) == 1.0,
        max_nan_one_is_one: f(5) == 1.0,
        inf_minus_inf_is_zero: f(6) == 0.0,
        sqrt_minus_one_is_nan: f(7).is_nan(),
        clamp_nan_is_zero: f(8) == 0.0,
        ulp_steps: f(9) == f32::from_bits(1.0f32.to_bits() + 1) && f(12) == 1.0e-30,
        tiny_compares: r[10] == 1 && r[11] == 0,
    })
}

/// What the host needs of a probe shader, read from the shader itself rather than typed again:
/// where its input and output buffers are bound, and its workgroup's width.
struct Bindings {
    input: u32,
    output: u32,
    workgroup: u32,
}

impl Bindings {
    fn of(module: &naga::Module) -> Result<Bindings> {
        let entry = module
            .entry_points
            .iter()
            .find(|e| e.name == "probe_main")
            .ok_or_else(|| Error::runtime("a probe shader has no probe_main"))?;
        // The storage buffers: the read-only one is the input, the one written the output (the
        // scene uniform, binding 1, is the tracer's).
        let storage = |written: bool| {
            module
                .global_variables
                .iter()
                .find_map(|(_, v)| match v.space {
                    naga::AddressSpace::Storage { access }
                        if access.contains(naga::StorageAccess::STORE) == written =>
                    {
                        v.binding.as_ref().map(|b| b.binding)
                    }
                    _ => None,
                })
                .ok_or_else(|| Error::runtime("a probe shader needs a read-only and a written storage buffer"))
        };
        Ok(Bindings {
            input: storage(false)?,
            output: storage(true)?,
            workgroup: entry.workgroup_size[0],
        })
    }
}

/// One dispatch of `probe_main` over `input`, `invocations` of it, with `output_len` bytes of results.
fn run(
    gpu: &Gpu,
    composed: &raystages::shader::Composed,
    constants: &[(&str, f64)],
    input: &[u8],
    output_len: usize,
    invocations: usize,
    scene: Option<&wgpu::Buffer>,
) -> Result<Vec<u8>> {
    let device = &gpu.device;
    let (module, ir) = gpu.shader_and_ir("probe", composed)?;
    let layout = Bindings::of(&ir)?;
    let groups = invocations.div_ceil(layout.workgroup as usize) as u32;
    if groups > device.limits().max_compute_workgroups_per_dimension {
        return Err(Error::usage(format!(
            "{invocations} probe rays are more than one dispatch takes"
        )));
    }
    let pipeline = gpu.compute_pipeline("probe", &module, None, "probe_main", constants)?;
    let input = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("probe input"),
        contents: input,
        usage: wgpu::BufferUsages::STORAGE,
    });
    let size = output_len.max(4) as u64;
    let output = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("probe output"),
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("probe readback"),
        size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut entries = vec![
        wgpu::BindGroupEntry {
            binding: layout.input,
            resource: input.as_entire_binding(),
        },
        wgpu::BindGroupEntry {
            binding: layout.output,
            resource: output.as_entire_binding(),
        },
    ];
    if let Some(scene) = scene {
        entries.push(wgpu::BindGroupEntry {
            binding: raystages::tracer::binding::SCENE,
            resource: scene.as_entire_binding(),
        });
    }
    let bind_group = gpu.scoped("the probe's buffers could not be bound", |d| {
        d.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("probe"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        })
    })?;
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.dispatch_workgroups(groups, 1, 1);
    }
    encoder.copy_buffer_to_buffer(&output, 0, &readback, 0, size);
    gpu.queue.submit([encoder.finish()]);
    gpu.read_buffer(&readback, |bytes| bytes.to_vec())
}

/// One distance of [`far_sphere_sweep`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepPoint {
    /// Distance of the sphere's centre from the ray origins, in radii.
    pub distance: f64,
    /// Rays whose hit or miss disagrees with the exact answer, a share of all rays.
    pub wrong: f64,
    /// Rays that pass the silhouette by no more than 8 ulps of |o - c| (as f32 has it), which
    /// f32 inputs cannot resolve: a share of all rays.
    pub unresolved: f64,
    /// Wrong rays among the others, which a method must get right: a count.
    pub wrong_resolved: usize,
    /// The median relative error in t over the rays that rightly hit.
    pub t_error: f64,
}

/// Where [`far_sphere_sweep`] puts the rays' origin and the sphere.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// Rays from the world origin, the sphere on the -z axis: the easy case, where `o - c` and
    /// most of the direction are exact.
    OnAxis,
    /// Rays from the world origin, the sphere along (0.48, -0.6, -0.64), off every axis.
    OffAxis,
    /// As `OffAxis`, with the rays' origin at (3.7, -1.3, 2.1), away from the world origin.
    Translated,
}

impl Layout {
    pub const ALL: [Layout; 3] = [Layout::OnAxis, Layout::OffAxis, Layout::Translated];

    pub fn name(self) -> &'static str {
        match self {
            Layout::OnAxis => "on the axis",
            Layout::OffAxis => "off the axes",
            Layout::Translated => "off the axes, moved",
        }
    }

    pub fn origin(self) -> [f64; 3] {
        match self {
            Layout::Translated => [3.7, -1.3, 2.1],
            _ => [0.0; 3],
        }
    }

    /// The unit direction from the origin to the sphere's centre.
    pub fn axis(self) -> [f64; 3] {
        match self {
            Layout::OnAxis => [0.0, 0.0, -1.0],
            _ => [0.48, -0.6, -0.64],
        }
    }
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The exact answer for a ray and a sphere, in f64, for f32 inputs: (the ray's signed distance
/// from the silhouette, |oc x d| / |d| - r, which is negative for a hit; the near root in front
/// of the origin, for a hit). The direction is renormalised in f64 and the centre's distance
/// from the ray is taken from the cross product, which does not cancel.
pub fn sphere_truth(o: [f64; 3], d: [f64; 3], c: [f64; 3], r: f64) -> (f64, Option<f64>) {
    let oc = [0, 1, 2].map(|k| o[k] - c[k]);
    let len = dot(d, d).sqrt();
    let d = d.map(|x| x / len);
    let perp = cross(oc, d);
    let perp = dot(perp, perp).sqrt();
    let b = dot(oc, d);
    let root = (perp < r && b < 0.0).then(|| -b - ((r - perp) * (r + perp)).sqrt());
    (perp - r, root.filter(|&t| t > 0.0))
}

/// A sphere of radius 1 at each distance from the rays' origin, in `layout`, against `rays`
/// seeded rays aimed at a disc of 1.2 radii around its centre. The truth is [`sphere_truth`],
/// for the very f32 origin, direction and centre the GPU has.
pub fn far_sphere_sweep(
    gpu: &Gpu,
    modules: &[Module],
    distances: &[f64],
    rays: usize,
    method: Method,
    layout: Layout,
) -> Result<Vec<SweepPoint>> {
    let (origin, axis) = (layout.origin(), layout.axis());
    // Two unit vectors across the axis, for the disc the rays aim at.
    let u = {
        let c = cross(
            axis,
            if axis[2].abs() < 0.9 {
                [0.0, 0.0, 1.0]
            } else {
                [1.0, 0.0, 0.0]
            },
        );
        let l = dot(c, c).sqrt();
        c.map(|x| x / l)
    };
    let v = cross(axis, u);
    let o32 = origin.map(|x| x as f32);
    let o = o32.map(f64::from);
    let mut points = Vec::new();
    for &d in distances {
        let c32 = [0, 1, 2].map(|k| (origin[k] + d * axis[k]) as f32);
        let c = c32.map(f64::from);
        let mut scene = Scene::lecture();
        let m = scene.material(raystages::Material::lecture(glam::Vec3::ONE));
        scene.sphere(glam::Vec3::from_array(c32), 1.0, m);
        let mut rng = raystages::rng::SplitMix64(42);
        let mut next = || rng.next_f64();
        let distance = dot([0, 1, 2].map(|k| o[k] - c[k]), [0, 1, 2].map(|k| o[k] - c[k])).sqrt();
        let resolution = 8.0 * f32_ulp(distance);
        let (mut probes, mut truth) = (Vec::new(), Vec::new());
        while probes.len() < rays {
            let (a, rho) = (next() * std::f64::consts::TAU, 1.2 * next().sqrt());
            let aim = [0, 1, 2].map(|k| c[k] + rho * (a.cos() * u[k] + a.sin() * v[k]) - o[k]);
            let len = dot(aim, aim).sqrt();
            let dir32 = aim.map(|x| (x / len) as f32);
            let (margin, t) = sphere_truth(o, dir32.map(f64::from), c, 1.0);
            truth.push((margin.abs() <= resolution, t));
            probes.push(ProbeRay::new(o32, dir32));
        }
        let hits = probe(gpu, modules, &scene, method, ProbeKind::Hit, &probes)?;
        let wrong = |h: &ProbeHit, t: &Option<f64>| (h.object >= 0) != t.is_some();
        let all_wrong = hits.iter().zip(&truth).filter(|(h, (_, t))| wrong(h, t)).count();
        let wrong_resolved = hits
            .iter()
            .zip(&truth)
            .filter(|(h, (unresolved, t))| !unresolved && wrong(h, t))
            .count();
        let unresolved = truth.iter().filter(|(u, _)| *u).count();
        let mut errors: Vec<f64> = hits
            .iter()
            .zip(&truth)
            .filter_map(|(h, (_, t))| t.filter(|_| h.object >= 0).map(|t| ((f64::from(h.t) - t) / t).abs()))
            .collect();
        errors.sort_by(f64::total_cmp);
        points.push(SweepPoint {
            distance: d,
            wrong: all_wrong as f64 / probes.len() as f64,
            unresolved: unresolved as f64 / probes.len() as f64,
            wrong_resolved,
            t_error: errors.get(errors.len() / 2).copied().unwrap_or(0.0),
        });
    }
    Ok(points)
}

/// The gap between |x|, rounded to f32, and the next f32 up: what f32 inputs cannot resolve.
pub fn f32_ulp(x: f64) -> f64 {
    let x = x.abs() as f32;
    f64::from(f32::from_bits(x.to_bits() + 1) - x)
}

#[cfg(test)]
mod tests {
    use super::sphere_truth;

    /// The oracle against closed forms, far from the origin and off the axes: a ray through the
    /// centre hits at |o - c| - r, and a ray tangent to the sphere passes it at r exactly.
    #[test]
    fn sphere_truth_meets_closed_forms() {
        let o = [3.7, -1.3, 2.1];
        let axis = [0.48, -0.6, -0.64];
        for d in [2.0, 1e3, 1e6] {
            let c = [0, 1, 2].map(|k| o[k] + d * axis[k]);
            let (margin, t) = sphere_truth(o, axis.map(|x| 3.0 * x), c, 1.0);
            assert!((margin + 1.0).abs() < 1e-14 * d, "through the centre at {d}: {margin}");
            let t = t.expect("the ray through the centre hits");
            assert!((t - (d - 1.0)).abs() < 1e-14 * d, "through the centre at {d}: t {t}");
            // Tangent: aimed at the point where the tangent from o touches the sphere.
            let across = [0.8, 0.64, 0.0].map(|x| x / (0.8f64 * 0.8 + 0.64 * 0.64).sqrt());
            let k = super::dot(across, axis);
            let across = [0, 1, 2].map(|i| across[i] - k * axis[i]);
            let l = super::dot(across, across).sqrt();
            let (cos, sin) = ((d * d - 1.0f64).sqrt() / d, 1.0 / d);
            let dir = [0, 1, 2].map(|i| cos * axis[i] + sin * across[i] / l);
            let (margin, _) = sphere_truth(o, dir, c, 1.0);
            assert!(margin.abs() < 1e-14 * d, "tangent at {d}: {margin}");
        }
    }

    /// `FLOAT_WORDS` is the number of words `probe_float.wgsl` writes, `results[0]` on.
    #[test]
    fn float_words_is_what_the_shader_writes() {
        let source = raystages::shader::PROBE_FLOAT.source;
        let written = (0..64).filter(|i| source.contains(&format!("results[{i}] ="))).count();
        assert_eq!(written, super::FLOAT_WORDS);
        assert!(source.contains(&format!("results[{}] =", super::FLOAT_WORDS - 1)));
    }
}
