//! Writes the committed textures into `assets/` (or the folder given), from the deterministic
//! generator in `raystages_lab::asset_gen`. Run it after changing the generator; a test checks that
//! the committed files match what it makes.

use std::path::PathBuf;

fn main() {
    let dir = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(raystages::assets::dir);
    let result = (|| {
        std::fs::create_dir_all(&dir)
            .map_err(|e| raystages::Error::runtime(format!("cannot create {}: {e}", dir.display())))?;
        for (name, image) in raystages_lab::asset_gen::generate() {
            let path = dir.join(name);
            raystages::png::save(&image, &path)?;
            println!("wrote {}", path.display());
        }
        Ok(())
    })();
    raystages::exit_on_error("make-assets", result)
}
