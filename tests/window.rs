//! The window, under Xvfb: a stage shows frames through the test hook through a storm of resizes
//! (1 x 1 and 0 x 0 included), and its last presented frame must equal the headless render at
//! that size.

mod common;

use std::process::Command;

#[test]
fn window_frames_match_the_headless_render() {
    if !common::has_xvfb() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("raystages-window-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("make the test folder");
    let shot = dir.join("shot.png");
    let out = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1024x768x24"])
        .arg(env!("CARGO_BIN_EXE_stage4"))
        .args(["--frames", "20"])
        // A storm of resizes, a frame apart: tiny, empty (minimised), odd and large, then the last.
        .args(
            [
                "300x200", "1x1", "0x0", "640x480", "7x3", "1x1", "513x257", "0x0", "1024x16", "16x1024", "301x203",
                "320x240",
            ]
            .iter()
            .flat_map(|size| ["--resize", size]),
        )
        .arg("--screenshot")
        .arg(&shot)
        .env("XDG_RUNTIME_DIR", &dir)
        .output()
        .expect("xvfb-run runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "the window run failed: {stderr}");
    let shown = image::open(&shot).expect("a screenshot").into_rgba8();
    let (w, h) = shown.dimensions();
    assert_eq!((w, h), (320, 240), "the last resize took effect");
    let headless = common::render(&common::stages::stage4::STAGE, "lecture", w, h).image;
    if common::gpu().is_reference() {
        assert!(
            shown == headless,
            "the window shows something other than the headless render"
        );
    } else {
        let d = raystages_lab::compare::compare(&headless, &shown);
        assert!(d.flip_mean < 0.01, "window against headless: FLIP {}", d.flip_mean);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
