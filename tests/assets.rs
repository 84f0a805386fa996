//! The committed images in `assets/` are exactly what the generator makes, so anyone can
//! rebuild them (`cargo run --bin make-assets`) and nothing in the repository is hand-made.

#[test]
fn committed_assets_match_the_generator() {
    let dir = raystages::assets::dir();
    let mut names = Vec::new();
    for (name, generated) in raystages_lab::asset_gen::generate() {
        let committed = image::open(dir.join(name))
            .unwrap_or_else(|e| panic!("assets/{name}: {e}"))
            .into_rgba8();
        assert!(
            committed == generated,
            "assets/{name} differs from the generator's; run cargo run --bin make-assets"
        );
        names.push(name.to_string());
    }
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .expect("assets/")
        .map(|e| e.expect("an entry").file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    names.sort();
    assert_eq!(files, names, "assets/ holds only the generated images");
}
