//! Where a stage finds the checkout's folders, from any working directory: the one place that
//! knows them. Each can be moved with an environment variable.

use std::path::{Path, PathBuf};

/// The checkout this binary was built from: where `shaders/`, `assets/`, `snapshots/` and
/// `docs/` are.
pub fn checkout() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The textures: `RAYSTAGES_ASSETS`, or this checkout's `assets/`.
pub fn assets() -> PathBuf {
    from_env("RAYSTAGES_ASSETS", "assets")
}

/// Where `--watch` reads the modules: `RAYSTAGES_SHADERS`, or this checkout's `shaders/`.
pub fn shaders() -> PathBuf {
    from_env("RAYSTAGES_SHADERS", "shaders")
}

/// The images the tests lock: this checkout's `snapshots/`.
pub fn snapshots() -> PathBuf {
    checkout().join("snapshots")
}

/// The guide's pages: this checkout's `docs/`.
pub fn docs() -> PathBuf {
    checkout().join("docs")
}

fn from_env(variable: &str, folder: &str) -> PathBuf {
    std::env::var_os(variable)
        .map(PathBuf::from)
        .unwrap_or_else(|| checkout().join(folder))
}
