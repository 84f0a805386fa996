//! One dispatch of a probe shader: its buffers, read from the shader, bound and read back.

use wgpu::util::DeviceExt;

use raystages::error::{Error, Result};
use raystages::gpu::Gpu;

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
pub(super) fn run(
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
