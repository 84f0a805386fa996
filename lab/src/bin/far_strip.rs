//! Writes the README's strip, `docs/far-strip.png` (or the file given): stages 4 and 9 at 1, 1e3,
//! 1e4, 1e5 and 1e6 scene sizes from home, each stage's lecture method above its robust one.

fn main() {
    let path = std::env::args_os()
        .nth(1)
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| raystages::paths::docs().join("far-strip.png"));
    let result = (|| {
        let gpu = raystages::Gpu::headless()?;
        let strip = raystages_lab::far::strip(
            &gpu,
            &[&raystages::stages::stage4::STAGE, &raystages::stages::stage9::STAGE],
            256,
        )?;
        raystages::png::save(&strip, &path)?;
        println!("far-strip: wrote {} on {}", path.display(), gpu.describe());
        Ok(())
    })();
    raystages::exit_on_error("far-strip", result)
}
