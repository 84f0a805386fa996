//! The images in `assets/`, loaded at run time as texture layers.
//!
//! They are made by `cargo run --bin make-assets` from `raystages_lab::asset_gen` (in `lab/`), deterministic code
//! (nothing can be downloaded), and committed. The folder is found from any working directory:
//! `RAYSTAGES_ASSETS` if set, else the checkout's `assets/` ([`crate::paths`]).

use std::path::{Path, PathBuf};

use image::RgbaImage;

use crate::error::{Error, Result};

/// Every layer of a texture array has this size; other images are resized to it.
pub const LAYER_SIZE: u32 = 512;

/// The most memory a texture may take to decode (RGBA8): the image crate's default limit.
pub const MAX_DECODE_BYTES: u64 = 512 << 20;

/// The folder of the textures ([`crate::paths::assets`]).
pub fn dir() -> PathBuf {
    crate::paths::assets()
}

/// Loads any image file as RGBA at the layer size.
pub fn load_image(path: &Path) -> Result<RgbaImage> {
    let shown = path.display();
    let reader = image::ImageReader::open(path)
        .map_err(|e| Error::runtime(format!("cannot open texture {shown}: {e}")))?
        .with_guessed_format()
        .map_err(|e| Error::runtime(format!("cannot read texture {shown}: {e}")))?;
    let unreadable = |e: image::ImageError| Error::runtime(format!("texture {shown} is not a readable image: {e}"));
    // The size first, from the header, so that a huge image is refused before it is decoded.
    let decoder = reader.into_decoder().map_err(unreadable)?;
    let (w, h) = image::ImageDecoder::dimensions(&decoder);
    let bytes = u64::from(w) * u64::from(h) * 4;
    if bytes > MAX_DECODE_BYTES {
        // The largest square that fits, to say what size works.
        let side = ((MAX_DECODE_BYTES / 4) as f64).sqrt() as u64;
        return Err(Error::runtime(format!(
            "texture {shown} is {w}x{h}, which needs {} MiB to decode, above the {} MiB limit; use an image of at most {side}x{side} pixels (it is resized to {LAYER_SIZE}x{LAYER_SIZE} anyway)",
            bytes >> 20,
            MAX_DECODE_BYTES >> 20
        )));
    }
    let image = image::DynamicImage::from_decoder(decoder)
        .map_err(unreadable)?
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
    // Where the folder came from, so that a wrong RAYSTAGES_ASSETS is named.
    let from_env = std::env::var_os("RAYSTAGES_ASSETS").is_some();
    files
        .iter()
        .enumerate()
        .map(|(i, file)| match (i, first_override) {
            (0, Some(path)) => load_image(path),
            _ => load_image(&dir.join(file)).map_err(|e| {
                if from_env {
                    Error::runtime(format!(
                        "{e} (RAYSTAGES_ASSETS={} names the textures' folder; unset it to use this checkout's assets/)",
                        dir.display()
                    ))
                } else {
                    e
                }
            }),
        })
        .collect()
}
