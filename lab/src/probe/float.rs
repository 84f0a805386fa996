//! The adapter's float behaviour, which the robust methods rely on, from `probe_float.wgsl`.

use raystages::error::Result;
use raystages::gpu::Gpu;
use raystages::shader;

use super::dispatch::run;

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

#[cfg(test)]
mod tests {
    /// `FLOAT_WORDS` is the number of words `probe_float.wgsl` writes, `results[0]` on.
    #[test]
    fn float_words_is_what_the_shader_writes() {
        let source = raystages::shader::PROBE_FLOAT.source;
        let written = (0..64).filter(|i| source.contains(&format!("results[{i}] ="))).count();
        assert_eq!(written, super::FLOAT_WORDS);
        assert!(source.contains(&format!("results[{}] =", super::FLOAT_WORDS - 1)));
    }
}
