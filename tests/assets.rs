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

/// The sky over the sea has no seam. Traced from the room's centre through the shader's face
/// coordinates (`room.wgsl`) and the bilinear filter, each pixel is the colour of its own ray's
/// direction, the generator's sky evaluated there directly (no face, no texel), within the
/// filter's error, in six views across the room's corners and edges. A face whose coordinates
/// ran the wrong way would show the sky of another direction there.
#[test]
fn the_sky_has_no_seam() {
    use glam::{EulerRot, Mat4};
    use raystages::scenes::ROOM_HALF;
    use raystages::sky::SKY_FACES;
    use raystages::{Material, RenderOptions, Scene, Tracer};
    let mut scene = Scene::lecture();
    let first = scene.texture(SKY_FACES[0]);
    for face in &SKY_FACES[1..] {
        scene.texture(face);
    }
    let sky = scene.material(Material::sky(first));
    scene.room(ROOM_HALF, sky);
    let layers = raystages::assets::load_layers(&scene.textures, None).expect("the sky's faces");
    let size = 128;
    let options = RenderOptions {
        width: size,
        height: size,
        ..RenderOptions::default()
    };
    // (yaw, pitch, roll) in degrees: each view takes in a corner of the room or an edge, and
    // with it two or three faces and the horizon.
    let views = [
        (45.0, 35.0, 10.0),
        (135.0, -35.0, 0.0),
        (-45.0, 30.0, -5.0),
        (-135.0, -40.0, 5.0),
        (200.0, 70.0, 0.0),
        (30.0, -75.0, 0.0),
    ];
    let mut tracer = Tracer::new(
        raystages_lab::testing::gpu(),
        raystages::stages::stage7::STAGE.modules,
        scene.clone(),
        &layers,
    )
    .expect("a tracer");
    for (yaw, pitch, roll) in views {
        let r = |d: f32| d.to_radians();
        scene.camera.world_from_camera = Mat4::from_euler(EulerRot::YXZ, r(yaw), r(pitch), r(roll));
        tracer.set_scene(scene.clone()).expect("the view");
        let image = tracer
            .render(raystages_lab::testing::gpu(), &options)
            .expect("renders")
            .image;
        let (mut total, mut far_off, mut worst) = (0u64, 0usize, 0u8);
        for y in 0..size {
            for x in 0..size {
                let (_, d) = raystages_lab::reference::primary_ray(&scene, x, y, size, size);
                let want = raystages_lab::asset_gen::sky_texel(d.map(|c| c as f32));
                let got = image.get_pixel(x, y).0;
                let most = (0..3).map(|c| want[c].abs_diff(got[c])).max().unwrap_or(0);
                total += u64::from(most);
                far_off += usize::from(most > 12);
                worst = worst.max(most);
            }
        }
        let mean = total as f64 / f64::from(size * size);
        println!(
            "view ({yaw}, {pitch}, {roll}): mean {mean:.3}/255, {far_off} pixels more than 12/255 off, worst {worst}"
        );
        // Measured: means of 0.03-0.54/255, at most 8 pixels (of 16,384) more than 12/255 off,
        // at the sun's rim and the clouds' edges, which the filter blurs; the worst 22/255.
        assert!(
            mean < 0.8 && far_off <= 16 && worst <= 40,
            "view ({yaw}, {pitch}, {roll}): mean {mean:.3}/255, {far_off} pixels more than 12/255 off (worst {worst}): a seam"
        );
    }
}
