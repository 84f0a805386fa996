//! The images in `assets/`, loaded at run time as texture layers.
//!
//! They are made by `cargo run --bin make-assets` from `raystages_lab::asset_gen` (in `lab/`), deterministic code
//! (nothing can be downloaded), and committed. The folder is found from any working directory:
//! `RAYSTAGES_ASSETS` if set, else the `assets/` beside this crate's `Cargo.toml`.

use std::path::{Path, PathBuf};

use image::RgbaImage;

use crate::error::{Error, Result};

/// Every layer of a texture array has this size; other images are resized to it.
pub const LAYER_SIZE: u32 = 512;

pub fn dir() -> PathBuf {
    std::env::var_os("RAYSTAGES_ASSETS")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("assets"))
}

/// Loads any image file as RGBA at the layer size.
pub fn load_image(path: &Path) -> Result<RgbaImage> {
    let shown = path.display();
    let reader = image::ImageReader::open(path)
        .map_err(|e| Error::runtime(format!("cannot open texture {shown}: {e}")))?
        .with_guessed_format()
        .map_err(|e| Error::runtime(format!("cannot read texture {shown}: {e}")))?;
    let image = reader
        .decode()
        .map_err(|e| Error::runtime(format!("texture {shown} is not a readable image: {e}")))?
        .into_rgba8();
    Ok(if image.dimensions() == (LAYER_SIZE, LAYER_SIZE) {
        image
    } else {
        image::imageops::resize(&image, LAYER_SIZE, LAYER_SIZE, image::imageops::FilterType::Triangle)
    })
}

/// The layers a scene names, from the assets folder; `first_override` replaces layer 0 (the
/// stage's `--texture`).
pub fn load_layers(files: &[&str], first_override: Option<&Path>) -> Result<Vec<RgbaImage>> {
    let dir = dir();
    files
        .iter()
        .enumerate()
        .map(|(i, file)| match (i, first_override) {
            (0, Some(path)) => load_image(path),
            _ => load_image(&dir.join(file)),
        })
        .collect()
}
