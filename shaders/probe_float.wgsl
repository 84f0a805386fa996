// What the adapter does with inf and NaN. The inputs come from a buffer, so nothing is folded
// at compile time (naga rejects a constant 1.0 / 0.0 outright).

@group(0) @binding(5) var<storage, read> inputs: array<f32>;
@group(0) @binding(6) var<storage, read_write> results: array<u32>;

fn is_nan_bits(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) > 0x7f800000u;
}

@compute @workgroup_size(1)
fn probe_main() {
    let zero = inputs[0];
    let one = inputs[1];
    let inf = one / zero;
    let nan = zero * inf;
    results[0] = bitcast<u32>(inf);
    results[1] = bitcast<u32>(nan);
    results[2] = u32(nan != nan);
    results[3] = u32(is_nan_bits(nan));
    results[4] = bitcast<u32>(min(nan, one));
    results[5] = bitcast<u32>(max(nan, one));
    results[6] = bitcast<u32>(inf - inf);
    results[7] = bitcast<u32>(sqrt(-one));
    results[8] = bitcast<u32>(clamp(nan, zero, one));
    // What the robust methods rely on: adding |x| 2^-23 to x reaches the next float up, 1e-30
    // is not flushed to zero, and a tiny threshold compares as a number.
    results[9] = bitcast<u32>(one + abs(one) * 1.1920929e-7);
    results[12] = bitcast<u32>(zero + one * 1.0e-30);
    results[10] = u32(abs(zero) < 1.0e-30);
    results[11] = u32(abs(one * 1.0e-20) < 1.0e-30);
}
