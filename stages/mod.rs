//! Every stage, in the lecture's order: the one list, compiled into the library as
//! `raystages::stages`, that the tests, the benchmarks and the browser course read. Each stage
//! file is also its own binary, named in `Cargo.toml`; a test checks that `Cargo.toml`, the
//! README's stage table and the guide's pages follow this list.
#![allow(
    dead_code,
    reason = "a stage file's main is its binary's; the library takes its STAGE"
)]

#[path = "stage1.rs"]
pub mod stage1;
#[path = "stage10.rs"]
pub mod stage10;
#[path = "stage2.rs"]
pub mod stage2;
#[path = "stage3.rs"]
pub mod stage3;
#[path = "stage4.rs"]
pub mod stage4;
#[path = "stage5.rs"]
pub mod stage5;
#[path = "stage6.rs"]
pub mod stage6;
#[path = "stage7.rs"]
pub mod stage7;
#[path = "stage8.rs"]
pub mod stage8;
#[path = "stage9.rs"]
pub mod stage9;

use raystages::Stage;

/// Stage 1, which adds two arrays: it has no scene, so it is no [`Stage`].
pub const STAGE1: &str = "stage1";

/// Every ray stage, in order.
pub const RAY_STAGES: [&Stage; 9] = [
    &stage2::STAGE,
    &stage3::STAGE,
    &stage4::STAGE,
    &stage5::STAGE,
    &stage6::STAGE,
    &stage7::STAGE,
    &stage8::STAGE,
    &stage9::STAGE,
    &stage10::STAGE,
];

/// Every stage's binary, stage 1 first.
pub fn names() -> Vec<&'static str> {
    std::iter::once(STAGE1)
        .chain(RAY_STAGES.iter().map(|s| s.name))
        .collect()
}

/// The ray stage called `name`.
pub fn by_name(name: &str) -> Option<&'static Stage> {
    RAY_STAGES.iter().copied().find(|s| s.name == name)
}
