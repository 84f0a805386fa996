//! The `web` binary's bad input: one clear line on stderr, exit code 2, and nothing written.

use std::process::Command;

#[test]
fn bad_input_is_one_clear_line() {
    let dir = std::env::temp_dir().join(format!("raystages-web-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("make the test folder");
    std::fs::write(dir.join("readonly.png"), b"keep me").expect("write");
    let d = dir.to_string_lossy();
    let cases = [
        (
            vec!["build".to_string(), d.to_string()],
            "is not empty and no earlier `web build` wrote it; give a new or empty folder",
        ),
        (
            vec!["build".to_string(), format!("{d}/readonly.png")],
            "readonly.png is a file; give a new or empty folder",
        ),
        (
            vec!["--port".to_string(), "70000".to_string()],
            "70000 is not in 0..=65535",
        ),
    ];
    for (args, says) in cases {
        let out = Command::new(env!("CARGO_BIN_EXE_web"))
            .args(&args)
            .output()
            .expect("run web");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "web {args:?}: {stderr}");
        assert!(
            stderr.contains(says),
            "web {args:?} should say {says:?}, said {stderr:?}"
        );
        assert_eq!(
            stderr.trim_end().lines().count(),
            1,
            "web {args:?}: one line, not {stderr:?}"
        );
    }
    let left: Vec<_> = std::fs::read_dir(&dir).expect("readable").collect();
    assert_eq!(left.len(), 1, "web wrote into {d}");
    assert_eq!(std::fs::read(dir.join("readonly.png")).expect("read"), b"keep me");
    let _ = std::fs::remove_dir_all(&dir);
}
