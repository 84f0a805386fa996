//! Properties of every render that do not depend on the exact image.

mod common;

use common::{RAY_STAGES, clearing, gpu, pink_pixels, render, stages, tracer, tuned_tracer};
use raystages::tracer::Tuning;
use raystages::{Method, RenderOptions, shader};

/// 301 x 203 is a multiple of neither workgroup side: the partial workgroups at the right and
/// bottom edges must still write their pixels, and no more. Both methods, and antialiasing.
/// With the pink clear, which the shipped `main.wgsl` skips, so that a pixel left out shows.
#[test]
fn odd_sizes_leave_no_pixel_unwritten() {
    for stage in RAY_STAGES {
        for scene in stage.scenes {
            let mut t = tuned_tracer(stage, scene.name, clearing());
            for (method, samples) in [(Method::Lecture, 1), (Method::Robust, 1), (Method::Lecture, 4)] {
                let options = RenderOptions {
                    width: 301,
                    height: 203,
                    max_depth: scene.depth,
                    method,
                    samples,
                    ..Default::default()
                };
                let rendered = t.render(gpu(), &options).unwrap_or_else(|e| panic!("{e}"));
                let what = format!("{} {} {} x{samples}", stage.name, scene.name, method.name());
                assert_eq!(rendered.image.dimensions(), (301, 203), "{what}");
                assert_eq!(pink_pixels(&rendered.image), 0, "{what}: unwritten pixels");
                assert!(rendered.image.pixels().all(|p| p[3] == 255), "{what}: alpha must be 1");
                assert_eq!(rendered.rays.pixels, 301 * 203, "{what}");
                assert!(
                    rendered.rays.total >= u64::from(samples) * 301 * 203,
                    "{what}: a ray per sample at least"
                );
            }
        }
    }
}

/// The clear is really pink and really overwritten: a 1 x 1 image is the first pixel of the
/// first invocation of a 64 x 4 workgroup, the other pixels it covers skipped by the bounds check.
#[test]
fn a_single_pixel_renders() {
    let mut t = tuned_tracer(&stages::stage2::STAGE, "lecture", clearing());
    let options = RenderOptions {
        width: 1,
        height: 1,
        ..RenderOptions::default()
    };
    let rendered = t.render(gpu(), &options).expect("renders");
    assert_eq!(pink_pixels(&rendered.image), 0);
    assert_eq!(rendered.rays.total, 1);
}

/// The pink clear is skipped only where it cannot show: with the shipped `main.wgsl` a render
/// that clears first is byte for byte the one that does not, for every stage and scene (at a
/// size that leaves partial tiles, with antialiasing too), the same shipped text under
/// `--watch` skips it as well; and a `main` that leaves a pixel out gets the clear, and that one
/// pixel shows pink.
#[test]
fn the_clear_is_skipped_only_where_it_cannot_show() {
    for stage in RAY_STAGES {
        for scene in stage.scenes {
            for samples in [1, 4] {
                // A tracer of its own for each, so that the render without the clear is the
                // first into its image and cannot show an earlier render's pixels.
                let mut t = tracer(stage, scene.name);
                assert!(
                    !t.clears_to_pink(),
                    "{}: the shipped main stores every pixel",
                    stage.name
                );
                let options = RenderOptions {
                    width: 67,
                    height: 45,
                    max_depth: scene.depth,
                    samples,
                    ..Default::default()
                };
                let skipped = t.render(gpu(), &options).expect("renders").image;
                let mut t = tuned_tracer(stage, scene.name, clearing());
                let cleared = t.render(gpu(), &options).expect("renders").image;
                assert!(skipped == cleared, "{} {} x{samples}", stage.name, scene.name);
            }
        }
    }
    let stage = &stages::stage4::STAGE;
    let mut t = tracer(stage, "lecture");
    let texts = stage.modules.iter().map(|m| m.source.to_string()).collect();
    t.set_texts(texts, &RenderOptions::default())
        .expect("the same texts compile");
    assert!(!t.clears_to_pink(), "the shipped main.wgsl read as a text");
    let store = "if all(pixel < size) {";
    assert!(shader::MAIN.source.contains(store));
    let leaky = shader::Module {
        source: Box::leak(
            shader::MAIN
                .source
                .replace(store, "if all(pixel < size) && any(pixel != vec2u(3u, 2u)) {")
                .into_boxed_str(),
        ),
        ..shader::MAIN
    };
    let modules: Vec<shader::Module> = stage
        .modules
        .iter()
        .map(|&m| if m == shader::MAIN { leaky } else { m })
        .collect();
    let (scene, layers) = stage.scenes[0].load(None).expect("loads");
    let mut t = raystages::Tracer::new(gpu(), Box::leak(modules.into_boxed_slice()), scene, &layers).expect("a tracer");
    assert!(t.clears_to_pink());
    let image = t.render(gpu(), &RenderOptions::default()).expect("renders").image;
    assert_eq!(pink_pixels(&image), 1);
    assert_eq!(image.get_pixel(3, 2).0, raystages::tracer::PINK);
}

/// An invocation traces `rows_per_invocation` pixels, one under the other: every count the
/// shader takes gives the lecture's image of one pixel per invocation, byte for byte, with rays
/// counted, at a height (203) that no workgroup's rows (4 times the count) divide, so that the
/// last rows of some invocations fall past the edge; and a count past what `main.wgsl` writes out is refused before any work.
#[test]
fn every_rows_per_invocation_traces_the_same_image() {
    use raystages::tracer::MAX_ROWS_PER_INVOCATION;
    for (stage, scene) in [
        (&stages::stage4::STAGE, "lecture"),
        (&stages::stage10::STAGE, "combined"),
    ] {
        let options = RenderOptions {
            width: 67,
            height: 203,
            max_depth: stage.scene(scene).map_or(1, |s| s.depth),
            ..RenderOptions::default()
        };
        let rows = |rows_per_invocation| Tuning {
            rows_per_invocation,
            ..clearing()
        };
        let one = tuned_tracer(stage, scene, rows(1))
            .render(gpu(), &options)
            .expect("renders");
        assert_eq!(pink_pixels(&one.image), 0, "{}: unwritten pixels", stage.name);
        for rows in (2..=MAX_ROWS_PER_INVOCATION).map(rows) {
            let r = tuned_tracer(stage, scene, rows)
                .render(gpu(), &options)
                .expect("renders");
            let rows = rows.rows_per_invocation;
            assert!(
                r.image == one.image,
                "{} {scene}: {rows} rows per invocation",
                stage.name
            );
            assert_eq!(r.rays, one.rays, "{} {scene}: {rows} rows per invocation", stage.name);
        }
        let (built, layers) = stage.scene(scene).expect("a scene").load(None).expect("loads");
        let too_many = rows(MAX_ROWS_PER_INVOCATION + 1);
        let e = raystages::Tracer::with_tuning(gpu(), stage.modules, built, &layers, too_many)
            .err()
            .expect("too many rows per invocation")
            .to_string();
        assert!(e.contains("rows_per_invocation"), "{e}");
    }
}

/// The framework makes the shaders of the modules it is built with without wgpu's loop counters
/// (`Composed::loops_end`), and an edited text with them: with the counters
/// (`Tuning::loop_counters`, as an edited text gets them), each of stage 10's scenes, whose ray
/// stack is a loop, traces byte for byte as without, with the same rays. `--watch`'s texts are
/// made without the counters while they are the modules' own, and with them once edited.
#[test]
fn loops_without_their_counters_trace_the_same_image() {
    let stage = &stages::stage10::STAGE;
    for choice in stage.scenes {
        let options = RenderOptions {
            width: 96,
            height: 80,
            max_depth: choice.depth,
            ..RenderOptions::default()
        };
        let mut plain = tracer(stage, choice.name);
        assert!(raystages::generated::shader_source(stage.modules, plain.scene(), 1).loops_end());
        let built_in = plain.render(gpu(), &options).expect("renders");
        let counters = Tuning {
            loop_counters: true,
            ..Tuning::default()
        };
        let mut counting = tuned_tracer(stage, choice.name, counters);
        assert!(counting.loop_counters(), "the knob puts the counters in");
        let counted = counting.render(gpu(), &options).expect("renders");
        assert!(counted.image == built_in.image, "{}: the images differ", choice.name);
        assert_eq!(counted.rays, built_in.rays, "{}", choice.name);
    }
    let mut watched = tracer(stage, "combined");
    let mut texts: Vec<String> = stage.modules.iter().map(|m| m.source.to_string()).collect();
    let options = RenderOptions::default();
    watched
        .set_texts(texts.clone(), &options)
        .expect("the same texts compile");
    assert!(!watched.loop_counters(), "the modules' own texts");
    texts[0].push_str("// an edit\n");
    watched.set_texts(texts, &options).expect("the edited texts compile");
    assert!(watched.loop_counters(), "an edited text");
}

/// The objects are constants of the shader, so a scene with other objects is another shader:
/// after `set_scene` the tracer renders the moved sphere, byte for byte as a tracer made for
/// that scene does, not the shader it had compiled.
#[test]
fn set_scene_with_other_objects_recompiles() {
    let stage = &stages::stage4::STAGE;
    let (scene, layers) = stage.scenes[0].load(None).expect("loads");
    let options = RenderOptions {
        width: 64,
        height: 64,
        ..RenderOptions::default()
    };
    let mut t = raystages::Tracer::new(gpu(), stage.modules, scene.clone(), &layers).expect("a tracer");
    let before = t.render(gpu(), &options).expect("renders").image;
    let mut moved = scene;
    moved.spheres[0].center.x += 0.5;
    t.set_scene(moved.clone()).expect("the scene fits");
    let after = t.render(gpu(), &options).expect("renders").image;
    let fresh = raystages::Tracer::new(gpu(), stage.modules, moved, &layers)
        .and_then(|mut f| f.render(gpu(), &options))
        .expect("renders")
        .image;
    assert!(after != before, "the sphere moved");
    assert!(after == fresh, "the moved sphere, as a new tracer renders it");
}

/// The book's stack loop miscompiles on Mesa 22.3.6 and turns every mirror black. The hall of
/// mirrors is all mirrors and cyan walls: a black pixel there means a lost ray.
#[test]
fn mirrors_are_not_black() {
    let mut t = tracer(&stages::stage10::STAGE, "mirrors");
    let mut image = |size, max_depth| {
        let options = RenderOptions {
            width: size,
            height: size,
            max_depth,
            ..RenderOptions::default()
        };
        t.render(gpu(), &options).expect("renders").image
    };
    let black = common::black_pixels(&image(256, 14));
    assert_eq!(black, 0, "{black} black pixels in the hall of mirrors");
    // And the mirrors show more than their own colour: the small front mirror fills about a
    // third of the view, and at depth 14 its pixels differ from depth 1's flat base term.
    let (deep, shallow) = (image(64, 14), image(64, 1));
    let changed = deep.pixels().zip(shallow.pixels()).filter(|(a, b)| a != b).count();
    assert!(
        changed > 64 * 64 / 4,
        "depth 14 should change most pixels against depth 1, changed {changed}"
    );
}

/// Rays per pixel: stages without secondary rays trace exactly one ray per pixel; the
/// lecture's two-cube figure needs exactly 5 where a star is seen through both cubes.
#[test]
fn ray_counts() {
    for stage in &RAY_STAGES[..6] {
        let rays = render(stage, "lecture", 64, 64).rays;
        assert_eq!((rays.total, rays.max), (64 * 64, 1), "{}", stage.name);
    }
    let cubes = render(&stages::stage10::STAGE, "cubes", 128, 128).rays;
    assert_eq!(cubes.max, 5, "through both cubes a ray is bent 4 times: 5 rays");
    let mirror = render(&stages::stage8::STAGE, "lecture", 64, 64).rays;
    assert_eq!(mirror.max, 2, "stage 8 traces at most one reflected ray");
    let glass = render(&stages::stage9::STAGE, "lecture", 64, 64).rays;
    assert_eq!(glass.max, 3, "stage 9 traces in and out: 3 rays");
}

/// Depth bounds the tree, and the cut-off only ever removes rays.
#[test]
fn depth_and_threshold_bound_the_rays() {
    let mut t = tracer(&stages::stage10::STAGE, "combined");
    let mut rays = |max_depth, threshold| {
        let options = RenderOptions {
            width: 96,
            height: 96,
            max_depth,
            threshold,
            ..RenderOptions::default()
        };
        t.render(gpu(), &options).expect("renders").rays
    };
    let mut last = 0;
    for depth in 1..=8 {
        let r = rays(depth, 0.0);
        assert!(
            u64::from(r.max) < 1u64 << depth,
            "depth {depth}: at most 2^depth - 1 rays, got {}",
            r.max
        );
        assert!(r.total >= last, "a deeper tree never traces fewer rays");
        last = r.total;
        assert!(rays(depth, 0.05).total <= r.total, "the cut-off only removes rays");
    }
    assert_eq!(rays(1, 0.0).max, 1);
}

/// A long render is traced in bands of rows (`Tracer::dispatch_rows`); band by band, with bands
/// that end inside a workgroup and a band that leaves the pink clear in place, the image and the
/// ray counts are those of one dispatch, antialiased too.
#[test]
fn bands_trace_the_same_image() {
    for (stage, scene) in [
        (&stages::stage10::STAGE, "combined"),
        (&stages::stage7::STAGE, "lecture"),
    ] {
        let mut t = tracer(stage, scene);
        let options = RenderOptions {
            width: 96,
            height: 80,
            samples: 4,
            ..RenderOptions::default()
        };
        let whole = t.render(gpu(), &options).expect("renders");
        for band in [0..7, 7..40, 40..41, 41..80] {
            t.dispatch_rows(gpu(), &options, band).expect("renders");
        }
        let banded = t.read_render(gpu()).expect("reads back");
        assert!(
            banded.image == whole.image,
            "{} {scene}: the bands' image differs",
            stage.name
        );
        assert_eq!(banded.rays, whole.rays, "{} {scene}", stage.name);
        // The first band clears; a later band alone leaves the rows it does not trace pink.
        t.dispatch_rows(gpu(), &options, 0..16).expect("renders");
        t.dispatch_rows(gpu(), &options, 64..80).expect("renders");
        let partial = t.read_render(gpu()).expect("reads back").image;
        assert_eq!(
            pink_pixels(&partial),
            96 * 48,
            "{} {scene}: rows 16..64 untouched",
            stage.name
        );
    }
}

/// The converging window's samples (`raystages::progressive`): sample 0 is the lecture's ray
/// through the pixel's corner; the first 4 fall in the pixel's 4 quarters, the first 16 in its
/// 16 sixteenths and the 64 in the 64 cells of its 8 x 8 grid, one each; and the sheared camera
/// sends every pixel's ray where `camera.wgsl` sends it at that offset (the f64 port of the
/// shader's camera, through the unsheared camera, is the oracle), in a camera turned about no
/// axis and away from the origin, at a size that is not square.
#[test]
fn the_converging_samples_cover_the_pixel_and_shear_the_camera_right() {
    use raystages::progressive::{jittered, offset};
    assert_eq!(offset(0), (0.0, 0.0));
    for cells in [2u32, 4, 8] {
        let n = cells * cells;
        let mut seen: Vec<(u32, u32)> = (0..n)
            .map(|i| {
                let (x, y) = offset(i);
                assert!(
                    (0.0..1.0).contains(&x) && (0.0..1.0).contains(&y),
                    "sample {i}: ({x}, {y})"
                );
                ((x * cells as f32) as u32, (y * cells as f32) as u32)
            })
            .collect();
        seen.sort();
        seen.dedup();
        assert_eq!(
            seen.len() as u32,
            n,
            "the first {n} samples share a cell of the {cells} x {cells} grid"
        );
    }
    let mut scene = raystages::scenes::program_16_5();
    scene.camera.world_from_camera = glam::Mat4::from_translation(glam::vec3(3.7, -1.3, 25.0))
        * glam::Mat4::from_axis_angle(glam::vec3(0.3, 0.8, -0.52).normalize(), 0.7);
    let (w, h) = (200, 120);
    for n in [1, 5, 37, 63] {
        let mut sheared = scene.clone();
        sheared.camera.world_from_camera = jittered(scene.camera.world_from_camera, offset(n), h);
        let o = offset(n);
        for (px, py) in [(0, 0), (199, 0), (57, 93), (199, 119), (100, 60)] {
            let (_, want) =
                raystages_lab::reference::primary_ray_at(&scene, px, py, w, h, (f64::from(o.0), f64::from(o.1)));
            let (_, got) = raystages_lab::reference::primary_ray(&sheared, px, py, w, h);
            let off = (0..3).map(|k| (want[k] - got[k]).abs()).fold(0.0, f64::max);
            assert!(
                off < 1e-6,
                "sample {n}, pixel ({px}, {py}): direction {got:?} against {want:?}"
            );
        }
    }
}
