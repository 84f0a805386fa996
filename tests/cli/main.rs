//! Bad input, table-driven: each case must end with one clear line on stderr and the right exit
//! code (2 for usage, 1 for runtime errors), with no panic or backtrace, and leave no file.

mod cases;

use std::path::Path;
use std::process::Command;

use cases::CASES;

fn bin(name: &str) -> &'static str {
    match name {
        "stage1" => env!("CARGO_BIN_EXE_stage1"),
        "stage2" => env!("CARGO_BIN_EXE_stage2"),
        "stage4" => env!("CARGO_BIN_EXE_stage4"),
        "stage6" => env!("CARGO_BIN_EXE_stage6"),
        "stage7" => env!("CARGO_BIN_EXE_stage7"),
        "stage10" => env!("CARGO_BIN_EXE_stage10"),
        other => panic!("no binary {other}"),
    }
}

/// A stage run with no display and a private runtime folder (Mesa's Vulkan driver complains on
/// stderr when XDG_RUNTIME_DIR is unset, which would hide whether our own error is one line).
fn stage(name: &str, dir: &Path) -> Command {
    let mut cmd = Command::new(bin(name));
    cmd.current_dir(dir)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env("XDG_RUNTIME_DIR", dir);
    cmd
}

/// A PNG that says it is `width` x `height` and holds almost nothing: enough for a reader of the
/// header, which is all a size check before decoding may read.
fn png_header(width: u32, height: u32) -> Vec<u8> {
    fn crc32(bytes: &[u8]) -> u32 {
        let mut crc = !0u32;
        for &b in bytes {
            crc ^= u32::from(b);
            for _ in 0..8 {
                crc = if crc & 1 == 1 {
                    0xedb8_8320 ^ (crc >> 1)
                } else {
                    crc >> 1
                };
            }
        }
        !crc
    }
    let chunk = |kind: &[u8], data: &[u8]| {
        let mut c = (data.len() as u32).to_be_bytes().to_vec();
        let body: Vec<u8> = kind.iter().chain(data).copied().collect();
        c.extend(&body);
        c.extend(crc32(&body).to_be_bytes());
        c
    };
    let mut ihdr = width.to_be_bytes().to_vec();
    ihdr.extend(height.to_be_bytes());
    ihdr.extend([8, 6, 0, 0, 0]); // 8-bit RGBA, no interlace
    let mut png = b"\x89PNG\r\n\x1a\n".to_vec();
    png.extend(chunk(b"IHDR", &ihdr));
    png.extend(chunk(b"IDAT", &[0x78, 0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01]));
    png.extend(chunk(b"IEND", &[]));
    png
}

fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("readable")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn bad_input_is_one_clear_line() {
    let dir = std::env::temp_dir().join(format!("raystages-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("folder.png")).expect("make the test folder");
    std::fs::write(dir.join("corrupt.png"), b"\x89PNG\r\n\x1a\nthis is not a PNG").expect("write");
    std::fs::write(dir.join("readonly.png"), b"keep me").expect("write");
    std::fs::write(dir.join("huge.png"), png_header(20_000, 20_000)).expect("write");
    let mut perms = std::fs::metadata(dir.join("readonly.png")).expect("stat").permissions();
    perms.set_readonly(true);
    std::fs::set_permissions(dir.join("readonly.png"), perms).expect("chmod");
    let before = listing(&dir);
    let d = dir.to_string_lossy();
    let mut failures = Vec::new();
    for case in CASES {
        let mut cmd = stage(case.bin, &dir);
        cmd.args(case.args.iter().map(|a| a.replace("{dir}", &d)));
        // --screenshot and --watch are for the window, so their cases run without --headless
        // (and without a display, as every case does).
        if case.bin.starts_with("stage")
            && case.bin != "stage1"
            && !case.args.contains(&"--screenshot")
            && !case.args.contains(&"--watch")
        {
            cmd.arg("--headless");
        }
        for (k, v) in case.env {
            cmd.env(k, v.replace("{dir}", &d));
        }
        let out = cmd.output().expect("runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        let lines: Vec<&str> = stderr.lines().collect();
        println!("{:32} exit {:?}: {}", case.what, out.status.code(), stderr.trim());
        let ok = out.status.code() == Some(case.code)
            && lines.len() == 1
            && lines[0].contains(&case.says.replace("{dir}", &d))
            && !stderr.contains("panicked")
            && !stderr.contains("backtrace");
        if !ok {
            failures.push(format!(
                "{}: exit {:?}, stderr {stderr:?}",
                case.what,
                out.status.code()
            ));
        }
    }
    assert_eq!(listing(&dir), before, "a failed run left a file behind");
    assert_eq!(
        std::fs::read(dir.join("readonly.png")).expect("still there"),
        b"keep me"
    );
    let _ = std::fs::remove_dir_all(&dir);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Without a display, a stage still writes its image and says so.
#[test]
fn no_display_falls_back_to_a_png() {
    let dir = std::env::temp_dir().join(format!("raystages-nodisplay-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("make the test folder");
    let out = stage("stage4", &dir)
        .args(["--width", "64", "--height", "48"])
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains("no display") && stderr.contains("writing a PNG instead"),
        "{stderr}"
    );
    let image = image::open(dir.join("stage4.png"))
        .expect("stage4.png written")
        .into_rgba8();
    assert_eq!(image.dimensions(), (64, 48));
    assert_eq!(listing(&dir), ["stage4.png"], "no temporary file is left");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--far` writes the image far away, by either method, and says how much moving it changed;
/// under the robust method, by the lecture's too.
#[test]
fn far_writes_the_image_and_says_what_changed() {
    let dir = std::env::temp_dir().join(format!("raystages-far-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("make the test folder");
    // The pixels that differ from home, measured on lavapipe: 35,402 by the lecture's method
    // (its acne), 0 by the robust one, which traces about its centre; the library's renders give
    // the same (tests/stability/far.rs counts from far 1).
    for (method, measured) in [("lecture", 31_000..=40_000), ("robust", 0..=30)] {
        let out = stage("stage4", &dir)
            .args(["--headless", "--far", "100000", "--method", method, "-o"])
            .arg(dir.join(format!("{method}.png")))
            .output()
            .expect("runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let moved: usize = stdout
            .split("at far 1e5, scale 1, ")
            .nth(1)
            .and_then(|rest| rest.split(' ').next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("no count of what moving changed: {stdout}"));
        assert!(
            stdout.contains("differ from far 0, scale 1 by more than 2/255"),
            "{stdout}"
        );
        assert!(
            measured.contains(&moved),
            "{method}: {moved} pixels moved, not in {measured:?}"
        );
        // Under the robust method the line says what the lecture's moved at the same place too.
        let lecture: Option<usize> = stdout
            .split(&format!("; robust: {moved} pixels moved, lecture: "))
            .nth(1)
            .and_then(|rest| rest.trim().parse().ok());
        match method {
            "robust" => assert!(lecture.is_some_and(|n| (31_000..=40_000).contains(&n)), "{stdout}"),
            _ => assert!(!stdout.contains("robust: "), "{stdout}"),
        }
        assert_eq!(
            image::open(dir.join(format!("{method}.png"))).expect("written").width(),
            512
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--sky labelled` writes the image with the labelled faces, as the library traces them.
#[test]
fn sky_labelled_writes_the_labelled_faces() {
    let dir = std::env::temp_dir().join(format!("raystages-sky-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("make the test folder");
    let out = stage("stage7", &dir)
        .args([
            "--headless",
            "--sky",
            "labelled",
            "--width",
            "128",
            "--height",
            "128",
            "-o",
        ])
        .arg(dir.join("labelled.png"))
        .output()
        .expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let written = image::open(dir.join("labelled.png")).expect("written").into_rgba8();
    let stage7 = &raystages::stages::stage7::STAGE;
    let (scene, layers) = stage7.scenes[0]
        .load_with(None, raystages::sky::Sky::Labelled)
        .expect("loads");
    let gpu = raystages_lab::testing::gpu();
    let options = raystages::RenderOptions {
        width: 128,
        height: 128,
        ..raystages::RenderOptions::default()
    };
    let traced = raystages_lab::testing::render_scene(stage7, scene, &layers, &options);
    // And not the sea's: the switch changed the faces.
    let (sea, layers) = stage7.scenes[0].load(None).expect("loads");
    let sea = raystages_lab::testing::render_scene(stage7, sea, &layers, &options);
    let changed = sea.pixels().zip(written.pixels()).filter(|(a, b)| a != b).count();
    assert!(
        changed > 8_000,
        "--sky labelled: only {changed} of 16,384 pixels differ from the sea"
    );
    let d = raystages_lab::compare::compare(&traced, &written).flip_mean;
    assert!(
        d == 0.0 || !gpu.is_reference() && d < 0.01,
        "--sky labelled: FLIP {d} from the labelled render"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn help_explains_the_knobs() {
    let out = Command::new(bin("stage10")).arg("--help").output().expect("runs");
    assert!(out.status.success());
    let help = String::from_utf8_lossy(&out.stdout);
    for words in [
        "--depth",
        "--threshold",
        "--scene",
        "mirrors",
        "--headless",
        "--width",
        "--far <D>",
        "--scale <S>",
        "F / N        the whole scene ten times farther / nearer",
        "+ / -        the whole scene ten times bigger / smaller",
        "L            the sky box's labelled faces",
        "--sky <FACES>",
        "--converge <N>",
        "Esc          quit",
        "[ / ]        one level shallower / deeper",
    ] {
        assert!(help.contains(words), "--help lacks {words}:\n{help}");
    }
    let stage4 =
        String::from_utf8_lossy(&Command::new(bin("stage4")).arg("--help").output().expect("runs").stdout).into_owned();
    assert!(!stage4.contains("--depth"), "stage 4 has no ray stack, so no --depth");
    assert!(!stage4.contains("[ / ]"), "nor the window's depth keys");
    assert!(stage4.contains("M            switch between"), "{stage4}");
}

/// `--print-shader` prints the shader the stage traces with: the generated prelude (with the
/// entry point), then every module, and it validates.
#[test]
fn print_shader_prints_the_composed_shader() {
    let out = Command::new(bin("stage4"))
        .arg("--print-shader")
        .output()
        .expect("runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let printed = String::from_utf8(out.stdout).expect("UTF-8");
    let stage = &raystages::stages::stage4::STAGE;
    for m in stage.modules {
        assert!(
            printed.contains(&format!("// ---- {}.wgsl ----\n{}", m.name, m.source)),
            "{}",
            m.name
        );
    }
    let prelude = printed.split("// ---- scene.wgsl ----").next().expect("a prelude");
    for generated in ["fn main(", "fn material(", "fn hit_spheres(", "fn hit_boxes("] {
        assert!(prelude.contains(generated), "the prelude lacks {generated}");
    }
    let module = naga::front::wgsl::parse_str(&printed).expect("parses");
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
        .validate(&module)
        .expect("validates");
}
