//! PNG output: fixed encoder settings, so the bytes depend only on the pixels, and an atomic
//! write, so that a failed or interrupted save never leaves half a file behind.

use std::path::Path;

use image::codecs::png::{CompressionType, FilterType, PngEncoder};
use image::{ExtendedColorType, ImageEncoder, RgbaImage};

use crate::error::{Error, Result};

/// The image as PNG bytes.
pub fn encode(image: &RgbaImage) -> Vec<u8> {
    let mut bytes = Vec::new();
    PngEncoder::new_with_quality(&mut bytes, CompressionType::Default, FilterType::Adaptive)
        .write_image(image.as_raw(), image.width(), image.height(), ExtendedColorType::Rgba8)
        .expect("encoding RGBA8 into memory cannot fail");
    bytes
}

/// Writes `image` to `path`: to a temporary file beside it first, then renamed into place.
pub fn save(image: &RgbaImage, path: &Path) -> Result<()> {
    check_writable(path)?;
    let bytes = encode(image);
    let tmp = path.with_file_name(format!(
        ".{}.{}.tmp",
        path.file_name().map(|n| n.to_string_lossy()).unwrap_or_default(),
        std::process::id()
    ));
    let fail = |e: std::io::Error| Error::runtime(format!("cannot write {}: {e}", path.display()));
    if let Err(e) = std::fs::write(&tmp, &bytes).and_then(|()| std::fs::rename(&tmp, path)) {
        // Best effort: the temporary file is ours, and a failed write must leave nothing.
        let _ = std::fs::remove_file(&tmp);
        return Err(fail(e));
    }
    Ok(())
}

/// The checks that a rename would otherwise skip or turn into a less helpful message.
pub fn check_writable(path: &Path) -> Result<()> {
    let shown = path.display();
    if path.extension().is_none_or(|e| !e.eq_ignore_ascii_case("png")) {
        return Err(Error::usage(format!(
            "--output {shown}: the file name must end in .png"
        )));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if let Some(file) = parent.ancestors().find(|a| a.is_file()) {
        return Err(Error::usage(format!(
            "--output {shown}: {} is a file, not a folder; give a path inside a folder",
            file.display()
        )));
    }
    if !parent.is_dir() {
        return Err(Error::usage(format!(
            "--output {shown}: the folder {} does not exist; create it first",
            parent.display()
        )));
    }
    if let Ok(meta) = std::fs::metadata(path) {
        if meta.is_dir() {
            return Err(Error::usage(format!(
                "--output {shown} is a folder; give a file name ending in .png"
            )));
        }
        if meta.permissions().readonly() {
            return Err(Error::usage(format!(
                "--output {shown} is read-only; choose another name or make it writable"
            )));
        }
    }
    Ok(())
}
