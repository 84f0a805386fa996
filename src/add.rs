//! Stage 1: compute basics. The lecture's first compute shader adds two arrays; here it runs on
//! the same framework device as the ray stages, with the readback the lecture does with
//! `glGetBufferSubData`.

use std::time::Instant;

use clap::{Arg, Command};
use wgpu::util::DeviceExt;

use crate::error::{Error, Result};
use crate::gpu::Gpu;
use crate::shader::{self, Module};

/// What stage 1 is, and the book program it follows.
pub const TITLE: &str = "compute basics: adding two arrays";
pub const PROGRAM: &str = "16.1";

/// The lecture's two input arrays.
pub const LECTURE_LHS: [i32; 6] = [10, 12, 16, 18, 50, 17];
pub const LECTURE_RHS: [i32; 6] = [30, 14, 80, 20, 51, 12];

/// Invocations per workgroup, `WORKGROUP` in `add.wgsl`: 64 rather than the lecture's 1, since a
/// workgroup of one wastes most of a SIMD lane set.
pub const WORKGROUP: u32 = 64;

/// What Rust prepends to `add.wgsl`.
fn prelude() -> String {
    format!("const WORKGROUP: u32 = {WORKGROUP}u;\n")
}

/// Stage 1's whole shader: `WORKGROUP` from Rust, then `modules`.
pub fn shader_source(modules: &[Module]) -> shader::Composed {
    shader::compose(&prelude(), modules)
}

/// The shader, validated and compiled once.
pub struct Adder {
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
}

impl Adder {
    pub fn new(gpu: &Gpu, modules: &[Module]) -> Result<Adder> {
        Adder::compiled(gpu, &shader_source(modules))
    }

    /// The shader with `text` as `add.wgsl` (a learner's, for the exercises): checked with naga
    /// first, a mistake said in one line with its line.
    pub fn from_text(gpu: &Gpu, text: &str) -> Result<Adder> {
        let composed = shader::compose_texts(&prelude(), [("add", text)]);
        composed.check_one_line()?;
        Adder::compiled(gpu, &composed)
    }

    /// The pipeline, with the three buffers' layout given rather than taken from the shader, so
    /// that a shader that reads only some of them (a learner's `lhs[i] + lhs[i]`) still binds.
    fn compiled(gpu: &Gpu, composed: &shader::Composed) -> Result<Adder> {
        let module = gpu.shader("add", composed)?;
        let entry = |binding, read_only| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let layout = gpu.device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("add"),
            entries: &[entry(0, true), entry(1, true), entry(2, false)],
        });
        let pipeline_layout = gpu.device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("add"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = gpu.compute_pipeline("add", &module, Some(&pipeline_layout), "main", &[])?;
        Ok(Adder { pipeline, layout })
    }

    /// `lhs[i] + rhs[i]` for every i, on the GPU.
    pub fn add(&self, gpu: &Gpu, lhs: &[i32], rhs: &[i32]) -> Result<Vec<i32>> {
        if lhs.len() != rhs.len() || lhs.is_empty() {
            return Err(Error::usage("the arrays must have the same, non-zero length"));
        }
        check_len(gpu, lhs.len())?;
        let bytes = (lhs.len() * 4) as u64;
        let limits = gpu.device.limits();
        let device = &gpu.device;
        let input = |label, data: &[i32]| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytemuck::cast_slice(data),
                usage: wgpu::BufferUsages::STORAGE,
            })
        };
        let (a, b) = (input("lhs", lhs), input("rhs", rhs));
        let sum = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sum"),
            size: bytes,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sum readback"),
            size: bytes,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = gpu.scoped("the buffers could not be bound", |d| {
            d.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("add"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: a.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: b.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: sum.as_entire_binding(),
                    },
                ],
            })
        })?;
        let (x, y) = grid(lhs.len() as u64, WORKGROUP, limits.max_compute_workgroups_per_dimension);
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &bind_group, &[]);
            pass.dispatch_workgroups(x, y, 1);
        }
        encoder.copy_buffer_to_buffer(&sum, 0, &readback, 0, bytes);
        gpu.queue.submit([encoder.finish()]);
        let out = gpu.read_buffer(&readback, bytemuck::pod_collect_to_vec::<u8, i32>)?;
        gpu.check()?;
        Ok(out)
    }
}

/// Refuses `len` elements if one array of them would not fit in one of the device's buffers:
/// checked before any array is made.
pub fn check_len(gpu: &Gpu, len: usize) -> Result<()> {
    let bytes = len as u64 * 4;
    let limits = gpu.device.limits();
    let max = limits.max_storage_buffer_binding_size.min(limits.max_buffer_size);
    if bytes > max {
        return Err(Error::usage(format!(
            "--len {len} needs {} MiB per array, above this device's {} MiB per buffer; use --len up to {}",
            bytes >> 20,
            max >> 20,
            max / 4
        )));
    }
    Ok(())
}

/// Workgroups for `n` items: as many as one row of the grid allows, then more rows.
pub fn grid(n: u64, per_group: u32, max_per_dimension: u32) -> (u32, u32) {
    let groups = n.div_ceil(u64::from(per_group));
    let x = groups.min(u64::from(max_per_dimension)).max(1);
    (x as u32, groups.div_ceil(x) as u32)
}

/// Two arrays of `len` values in -1 000 000..1 000 000 from a fixed seed (splitmix64).
pub fn seeded_arrays(len: usize, seed: u64) -> (Vec<i32>, Vec<i32>) {
    let mut rng = crate::rng::SplitMix64(seed);
    let mut next = || (rng.next_u64() % 2_000_000) as i32 - 1_000_000;
    let lhs = (0..len).map(|_| next()).collect();
    let rhs = (0..len).map(|_| next()).collect();
    (lhs, rhs)
}

/// How many of `sum` differ from the CPU's wrapping `lhs + rhs` (WGSL's i32 addition wraps).
pub fn mismatches(lhs: &[i32], rhs: &[i32], sum: &[i32]) -> usize {
    lhs.iter()
        .zip(rhs)
        .zip(sum)
        .filter(|((a, b), s)| a.wrapping_add(**b) != **s)
        .count()
}

/// What stage 1 prints: the lecture's arrays and their sum, or for `len`, a check of that many
/// seeded pairs against the CPU.
pub fn report(gpu: &Gpu, adder: &Adder, len: Option<usize>, seed: u64) -> Result<String> {
    let Some(len) = len else {
        let sum = adder.add(gpu, &LECTURE_LHS, &LECTURE_RHS)?;
        return Ok(format!("  {LECTURE_LHS:?}\n+ {LECTURE_RHS:?}\n= {sum:?}\n"));
    };
    check_len(gpu, len)?;
    let (lhs, rhs) = seeded_arrays(len, seed);
    let start = Instant::now();
    let sum = adder.add(gpu, &lhs, &rhs)?;
    let ms = start.elapsed().as_secs_f64() * 1e3;
    let wrong = mismatches(&lhs, &rhs, &sum);
    if wrong > 0 {
        return Err(Error::runtime(format!("{wrong} of {len} sums differ from the CPU's")));
    }
    let (x, y) = grid(
        len as u64,
        WORKGROUP,
        gpu.device.limits().max_compute_workgroups_per_dimension,
    );
    Ok(format!(
        "added {len} seeded pairs (seed {seed}) in {x}x{y} workgroups of {WORKGROUP} on {}: all match the CPU ({ms:.1} ms with upload and readback)\n",
        gpu.describe()
    ))
}

/// The largest `--len`.
pub const MAX_LEN: u64 = 1 << 30;

/// A whole number from `min` to `max`, or a message that says which numbers are.
fn whole(s: &str, min: u64, max: u64) -> std::result::Result<u64, String> {
    match s.parse::<i128>() {
        Ok(n) if (i128::from(min)..=i128::from(max)).contains(&n) => Ok(n as u64),
        Ok(n) => Err(format!("{n} is not in {min}..={max}")),
        Err(_) => Err(format!("{s:?} is not a whole number")),
    }
}

/// Stage 1's `main`.
pub fn run(name: &'static str, modules: &[Module]) -> ! {
    crate::exit_on_error(name, run_with_args(name, modules, std::env::args_os()))
}

pub fn run_with_args<I, T>(name: &'static str, modules: &[Module], args: I) -> Result<()>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cmd = Command::new(name)
        .about("raystages stage1: compute basics, adding two arrays on the GPU (the book's Program 16.1)")
        .arg(
            Arg::new("len")
                .long("len")
                .value_name("N")
                .help("Add two seeded random arrays of N elements and check the sum against the CPU")
                .allow_negative_numbers(true)
                .value_parser(|s: &str| whole(s, 1, MAX_LEN)),
        )
        .arg(
            Arg::new("seed")
                .long("seed")
                .value_name("SEED")
                .help("Seed for --len's arrays")
                .allow_negative_numbers(true)
                .value_parser(|s: &str| whole(s, 0, u64::MAX))
                .default_value("1"),
        );
    let cmd = crate::cli::explain_exercises(cmd, name, "checks it against the course's,").mut_args(|a| {
        if a.get_id() == "exercise" {
            a.conflicts_with("len")
        } else {
            a
        }
    });
    let Some(matches) = crate::cli::matches(cmd, args)? else {
        return Ok(());
    };
    let exercise = matches.get_one::<String>("exercise");
    if exercise.is_some() || matches.get_flag("hint") {
        let lesson = crate::app::lesson_of(name, exercise.map_or("", String::as_str))?;
        if matches.get_flag("hint") {
            println!("{}", lesson.exercise.next_hint()?);
            return Ok(());
        }
        println!("{}", lesson.exercise.prepare()?);
        return crate::app::headless_check(&lesson, None);
    }
    let len = matches.get_one::<u64>("len").map(|n| *n as usize);
    let seed = *matches.get_one::<u64>("seed").expect("has a default");
    let gpu = Gpu::headless()?;
    let adder = Adder::new(&gpu, modules)?;
    print!("{}", report(&gpu, &adder, len, seed)?);
    Ok(())
}
