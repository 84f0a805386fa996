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

# (name, file, the text to change, what it becomes, the test binaries that must catch it)
MUTANTS = [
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
        "lab/src/reference/port.rs",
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
        "lab/src/reference/port.rs",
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
        "lab/src/reference/port.rs",
        "let disc = s.radius * s.radius - g.dot(g);",
        "let disc = b * b - cc;",
        ["stability", "reference"],
    ),
    (
        "reference: its bend passes a ray straight on past the critical angle",
        "lab/src/reference/port.rs",
        "    if t.dot(t) == c(0.0) {\n        return reflect(d, n);",
        "    if t.dot(t) == c(0.0) {\n        return d;",
        ["stability", "lib"],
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


def run_tests(scratch, target, tests):
    """'passes', 'fails', or 'does not build' (which would say nothing about the tests)."""
    args = ["cargo", "test", "--quiet"]
    for t in tests:
        if t == "lib":
            args += ["-p", "raystages-lab", "--lib"]
        else:
            args += ["-p", "raystages", "--test", t]
    env = dict(os.environ, CARGO_TARGET_DIR=target)
    env.pop("CI", None)
    if subprocess.run(args + ["--no-run"], cwd=scratch, env=env, capture_output=True).returncode:
        return "does not build"
    result = subprocess.run(args, cwd=scratch, env=env, capture_output=True, text=True)
    return "fails" if result.returncode else "passes"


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
