//! Stage 1: adding two arrays on the GPU.

mod common;

use raystages::add::{Adder, grid, mismatches, report, seeded_arrays};
use raystages::shader::ADD;

#[test]
fn the_lecture_arrays() {
    let gpu = common::gpu();
    let adder = Adder::new(gpu, &[ADD]).expect("the shader compiles");
    insta::with_settings!({ snapshot_path => "../snapshots", prepend_module_to_snapshot => false, omit_expression => true }, {
        insta::assert_snapshot!("stage1", report(gpu, &adder, None, 1).expect("adds"));
    });
}

/// More elements than one row of 65 535 workgroups holds, and not a multiple of 64: the 2D
/// grid and the bounds check both matter, and every sum is checked.
#[test]
fn millions_of_elements() {
    let gpu = common::gpu();
    let adder = Adder::new(gpu, &[ADD]).expect("the shader compiles");
    let len = 65_535 * 64 + 1_000_003;
    let (x, y) = grid(len as u64, 64, gpu.device.limits().max_compute_workgroups_per_dimension);
    assert!(y > 1, "needs a second row of workgroups");
    assert!(u64::from(x) * u64::from(y) * 64 >= len as u64);
    let (lhs, rhs) = seeded_arrays(len, 7);
    let sum = adder.add(gpu, &lhs, &rhs).expect("adds");
    assert_eq!(sum.len(), len);
    assert_eq!(mismatches(&lhs, &rhs, &sum), 0);
}

#[test]
fn seeded_arrays_are_fixed() {
    let (a, b) = seeded_arrays(4, 1);
    assert_eq!(seeded_arrays(4, 1), (a.clone(), b));
    assert_ne!(seeded_arrays(4, 2).0, a);
    assert!(a.iter().all(|v| (-1_000_000..1_000_000).contains(v)));
}
