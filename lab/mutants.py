#!/usr/bin/env python3
"""Mutation check of the numerical methods: each change below breaks one step that a test must
guard. The script copies the checkout's tracked files to a scratch folder, applies the changes
one at a time, runs the tests named for each, and prints which changes the tests caught.

    python3 lab/mutants.py            # every change
    python3 lab/mutants.py stack tir  # the changes whose name contains one of these words

The scratch copy builds into a target folder of its own, target/mutants/ (cargo would otherwise
take the copy's build for the checkout's, whose packages have the same names): the first run
builds everything once, about as long as a first `cargo test`. A change is caught when it builds and its
tests fail (one that does not build is shown as BUILD, not caught); the script exits 1 if any
change survives.
"""

import os
import shutil
import subprocess
import sys
import time

# (name, file, the text to change, what it becomes, the tests that must catch it: see test_args)
MUTANTS = [
    # The exercises' check (issue 29): each promise broken at its edge.
    (
        "exercise check: a channel 2/255 off still counts as the same answer",
        "src/exercise/judge.rs",
        "pub const CLOSENESS: Closeness = Closeness { channel: 1, pixels: 0 };",
        "pub const CLOSENESS: Closeness = Closeness { channel: 2, pixels: 0 };",
        ["framework:where_line"],
    ),
    (
        "exercise check: a pixel may differ",
        "src/exercise/judge.rs",
        "pub const CLOSENESS: Closeness = Closeness { channel: 1, pixels: 0 };",
        "pub const CLOSENESS: Closeness = Closeness { channel: 1, pixels: 1 };",
        ["framework:where_line"],
    ),
    (
        "exercise check: the difference view marks pixels at the closeness, not past it",
        "src/tolerance.rs",
        "a.0.iter().zip(b.0).any(|(&x, y)| x.abs_diff(y) > limit)",
        "a.0.iter().zip(b.0).any(|(&x, y)| x.abs_diff(y) >= limit)",
        ["framework:where_line", "framework:tolerance"],
    ),
    # The house (issue 30): one tolerance table, read by the tests; the house's shape, tested.
    (
        "tolerance table: stage 7's pixels on GL held under what llvmpipe measures",
        "src/tolerance.rs",
        '("stage7", (0.0011, 90, 255), Some((0.0098, 90, 255)), Some(0.0125)),',
        '("stage7", (0.0011, 30, 255), Some((0.0098, 90, 255)), Some(0.0125)),',
        ["snapshots:opengl"],
    ),
    (
        "tolerance table: stage 7's FLIP against the f64 tracer under what lavapipe measures",
        "src/tolerance.rs",
        '("stage7", (0.0011, 90, 255), Some((0.0098, 90, 255)), Some(0.0125)),',
        '("stage7", (0.0011, 90, 255), Some((0.0098, 90, 255)), Some(0.0050)),',
        ["reference:the_gpu_matches"],
    ),
    (
        "house shape: an exercise's setup reaches back to the stage that holds it",
        "src/exercise/setup.rs",
        "use crate::placement::Placement;",
        "use crate::placement::Placement;\n#[allow(unused_imports, reason = \"a mutant\")]\nuse crate::stage::Stage;",
        ["structure:no_import_circle"],
    ),
    (
        "house shape: a stage's title differs from its page's",
        "stages/stage7.rs",
        'title: "a sky box and a checkerboard floor",',
        'title: "a skybox",',
        ["structure:one_title"],
    ),
    (
        "where-line: the room's faces named one off",
        "src/exercise/where_line.rs",
        'ROOM_FACES.get(face as usize).unwrap_or(&"face ?")',
        'ROOM_FACES.get(face as usize + 1).unwrap_or(&"face ?")',
        ["course:says_where"],
    ),
    (
        "loop guard: half the turns a right answer's tree may take",
        "src/exercise/guard.rs",
        "(2 * nodes.min(1 << 16) + 16) as u32",
        "(nodes.min(1 << 16) / 2 + 1) as u32",
        ["framework:guard", "course:fresh_clone"],
    ),
    (
        "loop guard: a `loop` body left unguarded",
        "src/exercise/guard.rs",
        '["loop", "for", "while"]',
        '["for", "while"]',
        ["framework:guard", "course:never_ends"],
    ),
    (
        "reset: the old file kept under a number already taken",
        "src/exercise/mod.rs",
        '.find(|p| !p.exists())\n            .expect("a free number");',
        '.next()\n            .expect("a free number");',
        ["course:never_overwritten"],
    ),
    (
        "a second start writes the starting point over a right answer",
        "src/exercise/mod.rs",
        "        if path.exists() {\n            // Around the learner's functions",
        "        if path.exists() && false {\n            // Around the learner's functions",
        ["course:never_overwritten"],
    ),
    (
        "hints: the count not remembered",
        "src/exercise/mod.rs",
        'std::fs::write(&seen_path, format!("{shown}\\n"))',
        'std::fs::write(&seen_path, "0\\n")',
        ["course:hints"],
    ),
    (
        "the check stops at the lecture's view",
        "src/exercise/judge.rs",
        "                for (index, setup) in setups.iter().enumerate() {",
        "                for (index, setup) in setups.iter().enumerate().take(1) {",
        ["course:says_where"],
    ),
    (
        "not yet said as an error",
        "src/app.rs",
        "        Err(Error::NotYet) => std::process::exit(1),\n",
        "",
        ["course:says_where"],
    ),
    (
        "headless renders ignore RAYSTAGES_SHADERS",
        "src/app.rs",
        '    if std::env::var_os("RAYSTAGES_SHADERS").is_none() {',
        '    if std::env::var_os("RAYSTAGES_SHADERS").is_some() {',
        ["course:edited_modules"],
    ),
    (
        "setups: the labelled sky looking back turned to the lecture's view, where face 5 is not seen",
        "src/exercise/setup.rs",
        "    yaw: 2.6,",
        "    yaw: 0.0,",
        ["course:says_where"],
    ),
    (
        "the check takes the same image from another ray tree for the answer",
        "src/exercise/judge.rs",
        "None if rendered.rays.total != course.rays.total => Outcome::RaysDiffer {",
        "None if false => Outcome::RaysDiffer {",
        ["course:ray_tree"],
    ),
    (
        "the object-id image loses the face, so the where-line names the wrong one",
        "shaders/object_id.wgsl",
        "f32(h.face) / 255.0",
        "0.0",
        ["course:says_where"],
    ),
    (
        "a guide page shows an answer's line before its exercise",
        "docs/stage4.md",
        "## The image\n",
        "## The image\n\n    let shadow_ray = Ray(offset_origin(h, h.n, 0.01), normalize(to_light));\n",
        ["structure:spoiler"],
    ),
    (
        "a starting point's words spell out the answer's line",
        "shaders/exercises/shadow.wgsl",
        "fn light_visible(h: Hit) -> bool {",
        "// let shadow_ray = Ray(offset_origin(h, h.n, 0.01), normalize(to_light));\nfn light_visible(h: Hit) -> bool {",
        ["exercises:every_starting_point"],
    ),
    (
        "the window's Y shows the learner's image where it promises the course's",
        "src/window/exercise.rs",
        'Shown::Course => (&w.course, "the course\'s image"),',
        'Shown::Course => (&w.yours, "the course\'s image"),',
        ["window:exercise"],
    ),
    (
        "robust sphere roots: the discriminant from b^2 - c, as the lecture's cancels",
        "shaders/sphere.wgsl",
        "let disc = s.radius * s.radius - dot(perp, perp);",
        "let disc = b * b - c;",
        ["stability"],
    ),
    (
        "robust sphere: the hit point not put back on the sphere",
        "shaders/sphere.wgsl",
        "p = s.center + on_sphere;",
        "p = r.origin + t * r.dir;",
        ["stability"],
    ),
    (
        "robust sphere: its error bound leaves out the rounding where the centre is added",
        "shaders/sphere.wgsl",
        "err = gamma(6.0) * abs(on_sphere) + gamma(1.0) * abs(p);",
        "err = gamma(6.0) * abs(on_sphere);",
        ["stability"],
    ),
    (
        "robust slabs: the hit point's coordinate not put on the face",
        "shaders/box.wgsl",
        "p[s.axis] = select(mins, maxs, (r.dir > vec3f(0.0)) == vec3<bool>(s.inside))[s.axis];",
        "p[s.axis] = p[s.axis];",
        ["stability"],
    ),
    (
        "reference: the two transforms' f32 disagreement left out of its bound",
        "lab/src/reference/port/ray.rs",
        "            + own * data_gamma::<T>(8.0),",
        "            + own * c::<T>(0.0),",
        ["reference"],
    ),
    (
        "robust offset: half the error bound",
        "shaders/ray.wgsl",
        "let moved = h.p + max(dot(abs(side), h.err), MIN_STEP) * side;",
        "let moved = h.p + max(0.5 * dot(abs(side), h.err), MIN_STEP) * side;",
        ["stability"],
    ),
    (
        "robust offset: no last step of one float outward",
        "shaders/ray.wgsl",
        "return moved + sign(side) * max(abs(moved) * 1.1920929e-7, vec3f(MIN_STEP));",
        "return moved;",
        ["stability"],
    ),
    (
        "reference: its robust offset ignores the error bound",
        "lab/src/reference/port/ray.rs",
        "let moved = h.p + side * side.abs().dot(h.err).max(c(MIN_STEP));",
        "let moved = h.p + side * c::<T>(MIN_STEP);",
        ["reference"],
    ),
    (
        "robust slabs: a ray parallel to a slab no longer handled apart",
        "shaders/box.wgsl",
        "let parallel = abs(r.dir) < vec3f(1.0e-30);",
        "let parallel = abs(r.dir) < vec3f(0.0);",
        ["stability"],
    ),
    (
        "stage 9 TIR: the ray passes straight on",
        "shaders/refract.wgsl",
        "        return reflect(d, n);",
        "        return d;",
        ["stability"],
    ),
    (
        "stage 9 TIR: a zero direction",
        "shaders/refract.wgsl",
        "        return reflect(d, n);",
        "        return t;",
        ["stability"],
    ),
    (
        "stage 10 TIR: the refracted share is dropped, not given to the mirror ray",
        "shaders/stack.wgsl",
        "w * m.reflect + w * m.refract, refracts && total",
        "w * m.reflect, refracts && total",
        ["stability"],
    ),
    (
        "stack: one entry fewer than (D - 1)(B - 1)",
        "src/generated.rs",
        "max_depth.saturating_sub(1) * scene.branching().saturating_sub(1)",
        "(max_depth.saturating_sub(1) * scene.branching().saturating_sub(1)).saturating_sub(1)",
        ["stability"],
    ),
    (
        "reference: its robust sphere takes the lecture's discriminant",
        "lab/src/reference/port/sphere.rs",
        "let disc = s.radius * s.radius - g.dot(g);",
        "let disc = b * b - cc;",
        ["stability", "reference"],
    ),
    (
        "reference: its bend passes a ray straight on past the critical angle",
        "lab/src/reference/port/refract.rs",
        "    if t.dot(t) == c(0.0) {\n        return reflect(d, n);",
        "    if t.dot(t) == c(0.0) {\n        return d;",
        ["stability", "lib"],
    ),
    # Robust in every stage (issue 31): the scene about its centre, the truth placed in f64, and
    # GL's own figures.
    (
        "about its centre: the robust method traces the scene where it is",
        "src/tracer/tuning.rs",
        "Method::Robust if self.about_centre => Cow::Owned(scene.about_centre()),",
        "Method::Robust if false => Cow::Owned(scene.about_centre()),",
        ["stability:every_stage_against_the_truth", "stability:far_scene_shares"],
    ),
    (
        "the page's exercise check: robust setups traced where they are, not about the centre",
        "web/src/exercises.rs",
        "let scene = tuning.scene_for(&placed, options.method).into_owned();",
        "let scene = placed;",
        ["web/export:the_exercises_export"],
    ),
    (
        "where it is: the offset's far setup traced about its centre",
        "src/exercise/judge.rs",
        "about_centre: !setup.where_it_is,",
        "about_centre: true,",
        ["exercises:every_case_on_lavapipe"],
    ),
    (
        "the truth: the f64 tracer given the scene as f32 places it",
        "lab/src/far.rs",
        "reference::render::<f64>(self.composition, &self.home, &self.layers, &options).image",
        "reference::render::<f64>(self.composition, &self.home.placed(placement), &self.layers, &reference::Options { placement: Placement::HOME, ..options }).image",
        ["stability:every_stage_against_the_truth"],
    ),
    (
        "secondary rays: the robust step half the bound",
        "shaders/ray.wgsl",
        "let moved = h.p + max(dot(abs(side), h.err), MIN_STEP) * side;",
        "let moved = h.p + 0.5 * max(dot(abs(side), h.err), MIN_STEP) * side;",
        ["stability:robust_secondary_rays_leave_their_surface"],
    ),
    (
        "no acne far away: the robust offset without its last one-float step",
        "shaders/ray.wgsl",
        "    return moved + sign(side) * max(abs(moved) * 1.1920929e-7, vec3f(MIN_STEP));",
        "    return moved;",
        ["stability:every_stage_against_the_truth"],
    ),
    (
        "no acne far away: the robust mirror ray starts on its surface",
        "shaders/reflect.wgsl",
        "let mirror_ray = Ray(offset_origin(h, h.n, 0.001), reflect(r.dir, h.n));",
        "let mirror_ray = Ray(select(offset_origin(h, h.n, 0.001), h.p, ROBUST), reflect(r.dir, h.n));",
        ["stability:every_stage_against_the_truth"],
    ),
    (
        "on screen: the robust line's lecture count is the robust one again",
        "src/window/home.rs",
        "                placement::moved_pixels(&lecture_home, &lecture_here),",
        "                placement::moved_pixels(&at_home, &image),",
        ["window:f_moves"],
    ),
    (
        "on screen: the headless robust line's lecture count is the robust one again",
        "src/app.rs",
        "                placement::moved_pixels(&lecture_home, &lecture_here),",
        "                placement::moved_pixels(&at_home, &rendered.image),",
        ["cli:far_writes"],
    ),
    (
        "on screen: the page's lecture count traced by the robust method",
        "web/pages/main.js",
        "      const lecture = { ...now, method: 0 };",
        "      const lecture = { ...now };",
        ["web/browser:far_puts"],
    ),
    (
        "gl screenshot: where the surface can't be read, the traced image in place of the one drawn",
        "src/window/state.rs",
        "(None, Some(texture)) => self.gpu.read_texture(texture)?,",
        "(None, Some(_)) => self.tracer.read_back(&self.gpu)?,",
        ["window@gl:the_exercise_window"],
    ),
    (
        "gl figures: the lecture's acne on GL held to lavapipe's",
        "tests/stability/shadows.rs",
        "raystages::tolerance::Adapter::LlvmpipeGl => &LECTURE_SHADOWS_GL,",
        "raystages::tolerance::Adapter::LlvmpipeGl => &LECTURE_SHADOWS,",
        ["stability@gl:shadow_acne"],
    ),
]


def tracked_files(root):
    out = subprocess.run(["git", "ls-files"], cwd=root, check=True, capture_output=True, text=True)
    return out.stdout.splitlines()


def copy_checkout(root, scratch):
    shutil.rmtree(scratch, ignore_errors=True)
    for path in tracked_files(root):
        dest = os.path.join(scratch, path)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        shutil.copy2(os.path.join(root, path), dest)


def test_args(test):
    """cargo test's arguments for one entry: a test binary of the root package, "lib" (the lab's
    unit tests), "framework" (the root package's), "web/binary" (a test binary of the page's
    package), or "binary:filter" for the tests of that binary
    whose names contain the filter; "binary@gl:filter" runs them with no Vulkan driver, on
    llvmpipe's GL."""
    name, _, only = test.partition(":")
    name = name.removesuffix("@gl")
    if name == "lib":
        args = ["-p", "raystages-lab", "--lib"]
    elif name == "framework":
        args = ["-p", "raystages", "--lib"]
    elif name.startswith("web/"):
        args = ["-p", "raystages-web", "--test", name.removeprefix("web/")]
    else:
        args = ["-p", "raystages", "--test", name]
    return args, ([only] if only else [])


def run_tests(scratch, target, tests):
    """'passes', 'fails', or 'does not build' (which would say nothing about the tests)."""
    env = dict(os.environ, CARGO_TARGET_DIR=target)
    env.pop("CI", None)
    failed = False
    for test in tests:
        args, only = test_args(test)
        args = ["cargo", "test", "--release", "--quiet"] + args
        if subprocess.run(args + ["--no-run"], cwd=scratch, env=env, capture_output=True).returncode:
            return "does not build"
        backend = dict(env, WGPU_BACKEND="gl", VK_ICD_FILENAMES="/nonexistent") if "@gl" in test else env
        result = subprocess.run(args + ["--"] + only, cwd=scratch, env=backend, capture_output=True, text=True)
        failed |= result.returncode != 0
    return "fails" if failed else "passes"


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    words = sys.argv[1:]
    chosen = [m for m in MUTANTS if not words or any(w in m[0] for w in words)]
    scratch = os.path.join(root, "target", "mutants", "checkout")
    target = os.path.join(root, "target", "mutants")
    copy_checkout(root, scratch)
    # Every change must apply to exactly one place, or the list has gone stale.
    for name, path, old, _, _ in chosen:
        text = open(os.path.join(scratch, path)).read()
        if text.count(old) != 1:
            sys.exit(f"mutants.py: {name!r}: {path} has {text.count(old)} copies of the text to change")
    print(f"{'change':78} {'tests':22} {'caught':>6} {'s':>5}")
    # The unchanged copy must pass, or "caught" means nothing: first, so that a broken
    # checkout is found before the whole list has run.
    every = sorted({t for m in chosen for t in m[4]})
    start = time.time()
    outcome = run_tests(scratch, target, every)
    print(f"{'(no change)':78} {','.join(every):22} {outcome:>6} {time.time() - start:5.0f}", flush=True)
    if outcome != "passes":
        sys.exit(f"mutants.py: without any change the tests {outcome}")
    survived = 0
    for name, path, old, new, tests in chosen:
        file = os.path.join(scratch, path)
        original = open(file).read()
        open(file, "w").write(original.replace(old, new))
        start = time.time()
        outcome = run_tests(scratch, target, tests)
        open(file, "w").write(original)
        caught = outcome == "fails"
        survived += not caught
        said = {"fails": "yes", "passes": "NO", "does not build": "BUILD"}[outcome]
        print(f"{name:78} {','.join(tests):22} {said:>6} {time.time() - start:5.0f}", flush=True)
    print(f"{len(chosen) - survived} of {len(chosen)} changes caught")
    sys.exit(1 if survived else 0)


if __name__ == "__main__":
    main()
