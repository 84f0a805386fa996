//! Far from the origin, where f32 runs out of digits: a sphere and a rotated box up to 1e6 of
//! their size away, and the whole of stage 4 moved off the axes or scaled down.

use crate::common::{gpu, stages};
use crate::oracle::oracle_hit;
use crate::shared::run;
use glam::{DVec3, Vec3, vec3};
use raystages::{Material, Method, Scene};
use raystages_lab::probe::{Layout, ProbeKind, ProbeRay, SweepPoint, f32_ulp, far_sphere_sweep};

/// A sphere of radius 1 at distance D from the rays' origin, for D from 2 to 1e6, in three
/// layouts (see [`far_sphere_sweep`]: the truth is exact, in f64, for the very f32 origin,
/// direction and centre the GPU has). The lecture's b^2 - 4ac loses the discriminant to
/// cancellation as D^2 grows; the perpendicular-distance form keeps it until f32 cannot place
/// the ray itself: in every layout it gets right every ray that passes the silhouette by more
/// than 8 ulps of |o - c|, and its 1%-break distance is at least 100 times the lecture's.
#[test]
fn far_spheres() {
    let modules = stages::stage4::STAGE.modules;
    let distances = [2.0, 10.0, 100.0, 1e3, 3e3, 1e4, 3e4, 1e5, 3e5, 1e6];
    let (t_bound, wrong_bound) = match raystages::tolerance::Adapter::of(gpu()) {
        raystages::tolerance::Adapter::LlvmpipeGl => (9e-8, 0.38),
        _ => (7e-8, 0.36),
    };
    for layout in Layout::ALL {
        let sweep = |method| {
            far_sphere_sweep(gpu(), modules, &distances, 4000, method, layout).unwrap_or_else(|e| panic!("{e}"))
        };
        let (lecture, robust) = (sweep(Method::Lecture), sweep(Method::Robust));
        println!("sphere {}:", layout.name());
        println!(
            "{:>9} {:>10} {:>30} {:>30}",
            "D/r", "unresolved", "lecture: wrong (resolved), t err", "robust: wrong (resolved), t err"
        );
        for (l, r) in lecture.iter().zip(&robust) {
            println!(
                "{:>9.0e} {:>9.2}%   {:>8.3}% ({:>4}), {:>9.2e}   {:>8.3}% ({:>4}), {:>9.2e}",
                l.distance,
                100.0 * l.unresolved,
                100.0 * l.wrong,
                l.wrong_resolved,
                l.t_error,
                100.0 * r.wrong,
                r.wrong_resolved,
                r.t_error
            );
        }
        // Broken: over 1% of rays hit where they miss or the reverse, or t off by 1e-3.
        let breaks = |s: &[SweepPoint]| {
            s.iter()
                .find(|p| p.wrong > 0.01 || p.t_error > 1e-3)
                .map(|p| p.distance)
        };
        let (lb, rb) = (breaks(&lecture), breaks(&robust));
        println!("breaks at D/r = lecture {lb:?}, robust {rb:?}");
        let lb = lb.expect("the lecture's quadratic breaks somewhere in 2..1e6");
        assert!(
            (1e3..=3e3).contains(&lb),
            "{}: the lecture's discriminant breaks at D/r 1e3 to 3e3 (got {lb})",
            layout.name()
        );
        assert!(
            rb.is_none_or(|d| d >= 100.0 * lb),
            "{}: the robust form breaks 100 times later than the lecture's at least ({rb:?} against {lb})",
            layout.name()
        );
        for (l, r) in lecture.iter().zip(&robust) {
            let at = format!("{} at {:e}", layout.name(), r.distance);
            assert_eq!(r.wrong_resolved, 0, "{at}: the robust form gets a resolvable ray wrong");
            assert!(r.wrong <= l.wrong, "{at}: robust worse than the lecture's");
            // The rays f32 cannot resolve: those aimed within 8 ulps of D of the silhouette (of
            // radius 1), among rays aimed evenly at a disc of radius 1.2; to three standard
            // deviations of 4000 rays.
            let w = 8.0 * f32_ulp(r.distance);
            let band = ((1.0 + w).min(1.2).powi(2) - (1.0 - w).max(0.0).powi(2)) / 1.44;
            assert!(
                (r.unresolved - band).abs() <= 3.0 * (band * (1.0 - band) / 4000.0).sqrt() + 1e-3,
                "{at}: {:.3}% of rays unresolved, the band predicts {:.3}%",
                100.0 * r.unresolved,
                100.0 * band
            );
            // The robust roots' median relative error: measured 1.6e-8 to 5.5e-8 at every
            // distance on lavapipe, up to 8.2e-8 on llvmpipe's GL (off the axes at 2); the
            // lecture's grows with D until it breaks (1.6e-5 and more at 1e3).
            assert!(r.t_error < t_bound, "{at}: robust t error {}", r.t_error);
            if l.distance >= 1e3 && l.distance <= 1e4 {
                assert!(l.t_error > 1e-5, "{at}: lecture t error {}", l.t_error);
            }
            // Past its break, the lecture's misses about a third of the rays (measured 28.3% to
            // 32.9% on lavapipe, 28.0% to 36.5% on llvmpipe's GL).
            if l.distance >= 3e3 {
                assert!(
                    (0.25..wrong_bound).contains(&l.wrong),
                    "{at}: lecture wrong {}",
                    l.wrong
                );
            }
        }
    }
}

/// A rotated box (half-sizes 1, 0.6 and 0.8, turned by (10, 70, 55) degrees) at distance D from
/// the rays' origin, in the far-sphere sweep's three layouts: 2000 seeded rays aimed at a disc of
/// 1.5 around its centre, against the independent oracle. A ray whose answer changes when its
/// direction turns by 8 ulps of D over D, in any of four ways, is one f32 cannot resolve; every
/// other ray must be right. Slabs do not cancel as b^2 - 4ac does, so both methods hold.
#[test]
fn far_boxes() {
    let modules = stages::stage5::STAGE.modules;
    println!(
        "{:>20} {:>7} {:>11} {:>22} {:>22}",
        "layout", "D", "unresolved", "lecture: wrong (resolved)", "robust: wrong (resolved)"
    );
    for layout in Layout::ALL {
        for distance in [10.0, 1e3, 1e5, 1e6] {
            let o = DVec3::from_array(layout.origin()).as_vec3();
            let axis = DVec3::from_array(layout.axis());
            let c = (o.as_dvec3() + axis * distance).as_vec3();
            let mut scene = Scene::lecture();
            let m = scene.material(Material::lecture(Vec3::ONE));
            scene.oriented_box(
                vec3(-1.0, -0.6, -0.8),
                vec3(1.0, 0.6, 0.8),
                c,
                vec3(10.0, 70.0, 55.0),
                m,
            );
            let (u, v) = axis.any_orthonormal_pair();
            let mut rng = raystages::rng::SplitMix64(11);
            let turn = 8.0 * f32_ulp(distance) / distance;
            let (mut rays, mut truth) = (Vec::new(), Vec::new());
            for _ in 0..2000 {
                let (a, rho) = (rng.next_f64() * std::f64::consts::TAU, 1.5 * rng.next_f64().sqrt());
                let aim = c.as_dvec3() + (u * a.cos() + v * a.sin()) * rho - o.as_dvec3();
                let dir = aim.normalize().as_vec3();
                let (o64, d64) = (o.as_dvec3(), dir.as_dvec3());
                let hits = |d: DVec3| oracle_hit(&scene, o64, d).is_some();
                let answer = hits(d64);
                let unresolved = [u, -u, v, -v].iter().any(|&w| hits(d64 + w * turn) != answer);
                truth.push((answer, unresolved));
                rays.push(ProbeRay::new(o.to_array(), dir.to_array()));
            }
            let unresolved = truth.iter().filter(|t| t.1).count();
            let wrong = |method| {
                let hits = run(modules, &scene, method, ProbeKind::Hit, &rays);
                let all = hits.iter().zip(&truth).filter(|(h, t)| (h.object >= 0) != t.0).count();
                let resolved = hits
                    .iter()
                    .zip(&truth)
                    .filter(|(h, t)| !t.1 && (h.object >= 0) != t.0)
                    .count();
                (all, resolved)
            };
            let (lecture, robust) = (wrong(Method::Lecture), wrong(Method::Robust));
            let share = |n: usize| 100.0 * n as f64 / 2000.0;
            println!(
                "{:>20} {distance:>7.0e} {:>10.2}% {:>15.2}% ({:>3}) {:>15.2}% ({:>3})",
                layout.name(),
                share(unresolved),
                share(lecture.0),
                lecture.1,
                share(robust.0),
                robust.1
            );
            let at = format!("{} at {distance:e}", layout.name());
            assert!(truth.iter().filter(|t| t.0).count() > 500, "{at}: too few rays hit");
            assert_eq!((lecture.1, robust.1), (0, 0), "{at}: a resolvable ray is wrong");
            // Both methods miss the same rays (measured), all in the band of 8 ulps of D about
            // the outline: none at 10, 0.1-0.15% at 1e3, 12.7-14.1% at 1e5, 79-85% at 1e6.
            assert_eq!(lecture.0, robust.0, "{at}: the methods differ");
            let band = match distance {
                10.0 => 0.0..=0.0,
                1e3 => 0.05..=0.25,
                1e5 => 11.0..=16.0,
                _ => 76.0..=88.0,
            };
            assert!(
                band.contains(&share(unresolved)),
                "{at}: {}% unresolved",
                share(unresolved)
            );
        }
    }
}

/// The whole of stage 4 moved `--far` D scene sizes off the axes, or scaled: how many of its
/// 512 x 512 pixels differ by more than 2/255 from the same stage at one scene size (at home, for
/// the scale), by each method. Measured on lavapipe (llvmpipe GL within 4):
/// - far: the lecture's 17, 24 and 35,419 (13.5%) at 1e3, 1e4 and 1e5, where its acne covers the
///   sphere and the box falls in its own shadow; the robust 17 at each (on llvmpipe GL too):
///   traced about its centre, the scene keeps its digits however far it is;
/// - scaled by 1e-3: the lecture's 0.01 offset is past the whole scene, and its shadow is lost
///   (11,197 pixels); the robust method's 0.
#[test]
fn far_scene_shares() {
    use raystages::Placement;
    use raystages::placement::moved_pixels;
    let stage = &stages::stage4::STAGE;
    let mut traced = raystages_lab::far::Far::new(gpu(), stage).unwrap_or_else(|e| panic!("{e}"));
    let mut at = |far, scale, method| {
        traced
            .render(gpu(), Placement { far, scale }, method, 512)
            .unwrap_or_else(|e| panic!("{e}"))
    };
    // (far, scale, method, the pixels measured, the range a run may give), against far 1 or home
    let expected = [
        (1e3, 1.0, Method::Lecture, 17, 0..=35),
        (1e4, 1.0, Method::Lecture, 24, 0..=50),
        (1e5, 1.0, Method::Lecture, 35_419, 31_000..=40_000),
        (0.0, 1e-3, Method::Lecture, 11_197, 10_000..=12_500),
        (1e3, 1.0, Method::Robust, 17, 0..=35),
        (1e4, 1.0, Method::Robust, 17, 0..=35),
        (1e5, 1.0, Method::Robust, 17, 0..=35),
        (0.0, 1e-3, Method::Robust, 0, 0..=30),
    ];
    for method in Method::ALL {
        let (one, home) = (at(1.0, 1.0, method), at(0.0, 1.0, method));
        for (far, scale, _, measured, range) in expected.iter().filter(|e| e.2 == method) {
            let from = if *far == 0.0 { &home } else { &one };
            let moved = moved_pixels(from, &at(*far, *scale, method));
            let what = format!("{} at far {far:e}, scale {scale:e}", method.name());
            println!("{what}: {moved} pixels differ");
            assert!(
                range.contains(&moved),
                "{what}: {moved} pixels differ, measured {measured} ({range:?} allowed)"
            );
        }
    }
}

/// Every ray stage's scenes (stage 10 each of its four) far away and scaled, each method's
/// image against the truth: the f64 tracer's image of the same scene placed in f64
/// (`docs/accuracy.md` has the table). Where f32 resolves the placement ([`Far::resolvable`]),
/// the robust image is at least as close to the truth as the lecture's (its error summed over
/// the image is no larger), and far away it has no acne: its surfaces are those of the f64 image
/// of the scene it was given ([`Far::truth_as_given`]); everywhere, the pixels off are as
/// measured.
#[test]
fn every_stage_against_the_truth() {
    use raystages::Placement;
    use raystages_lab::far::{Far, OffTruth};
    const SIZE: u32 = 256;
    let placements = [
        Placement { far: 1e3, scale: 1.0 },
        Placement { far: 1e4, scale: 1.0 },
        Placement { far: 1e5, scale: 1.0 },
        Placement { far: 0.0, scale: 1e-3 },
        Placement { far: 0.0, scale: 1e3 },
    ];
    let measured = match raystages::tolerance::Adapter::of(gpu()) {
        raystages::tolerance::Adapter::LlvmpipeGl => &AGAINST_TRUTH_GL[..],
        _ => &AGAINST_TRUTH[..],
    };
    println!("| stage | scene | placement | resolved | lecture: off (surfaces) | robust: off (surfaces) |");
    println!("|---|---|---|---|---|---|");
    let mut found = Vec::new();
    let (mut acne_found, mut failures) = (Vec::new(), Vec::new());
    for stage in stages::RAY_STAGES {
        for choice in stage.scenes {
            let mut far = Far::of(gpu(), stage, choice).unwrap_or_else(|e| panic!("{e}"));
            let want = measured
                .iter()
                .find(|m| m.0 == stage.name && m.1 == choice.name)
                .map(|m| m.2);
            let mut row = Vec::new();
            for (k, placement) in placements.into_iter().enumerate() {
                let truth = far.truth(placement, SIZE);
                let mut traced = |method| {
                    far.render(gpu(), placement, method, SIZE)
                        .unwrap_or_else(|e| panic!("{e}"))
                };
                let (lecture_image, robust_image) = (traced(Method::Lecture), traced(Method::Robust));
                let (lecture, robust) = (
                    OffTruth::of(&truth, &lecture_image),
                    OffTruth::of(&truth, &robust_image),
                );
                let resolvable = far.resolvable(placement, SIZE);
                let at = format!("{} {} at {}", stage.name, choice.name, placement.describe());
                // Acne: surfaces off the exact image of the very scene the robust method was
                // given, which shares its rounded placement (measured: 5 at most, stage 8's).
                if placement.scale == 1.0 && resolvable {
                    let acne = OffTruth::of(&far.truth_as_given(placement, SIZE), &robust_image).surfaces();
                    acne_found.push(format!("{at}: {acne}"));
                    if acne > ACNE_MOST {
                        failures.push(format!(
                            "{at}: robust acne, {acne} surface pixels off its own scene's truth"
                        ));
                    }
                }
                let share = |n: usize| 100.0 * n as f64 / f64::from(SIZE * SIZE);
                println!(
                    "| {} | {} | {} | {} | {:.2}% ({:.2}%) | {:.2}% ({:.2}%) |",
                    stage.name,
                    choice.name,
                    placement.describe(),
                    if resolvable { "yes" } else { "no" },
                    share(lecture.off),
                    share(lecture.surfaces()),
                    share(robust.off),
                    share(robust.surfaces()),
                );
                // Up to 8/255 summed over the image, where both are the truth to a rounding
                // (measured: 1/255 more, at scales 1e-3 and 1e3, on both backends).
                if resolvable && robust.error > lecture.error + 8 {
                    failures.push(format!(
                        "{at}: robust error {} past the lecture's {}",
                        robust.error, lecture.error
                    ));
                }
                // Within a fifth of what was measured, and 20 pixels (0.03%).
                for (what, got, want) in [
                    ("lecture", lecture.off, want.map(|w| w[k][0])),
                    ("robust", robust.off, want.map(|w| w[k][1])),
                ] {
                    match want {
                        Some(w) if got.abs_diff(w) <= 20 + w / 5 => {}
                        _ => failures.push(format!("{at}: {what} {got} pixels off the truth, measured {want:?}")),
                    }
                }
                row.push([lecture.off, robust.off]);
            }
            found.push(format!("(\"{}\", \"{}\", {:?}),", stage.name, choice.name, row));
        }
    }
    println!("measured here:\n{}", found.join("\n"));
    println!(
        "robust surfaces off the truth of the scene it was given:\n{}",
        acne_found.join("\n")
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The most surface pixels of 256 x 256 by which a resolved far robust image may differ from
/// the f64 image of the scene it was given: 5 measured on lavapipe and llvmpipe's GL, where the
/// lecture's acne at far 1e4 is 5 742 in stage 8 and 10 227 in stage 9.
const ACNE_MOST: usize = 8;

/// Pixels of 256 x 256 off the truth by more than 2/255, [lecture, robust], at far 1e3, 1e4 and
/// 1e5 and at scale 1e-3 and 1e3, measured on lavapipe.
const AGAINST_TRUTH: [(&str, &str, [[usize; 2]; 5]); 12] = [
    ("stage2", "lecture", [[0, 0], [0, 0], [0, 0], [18, 18], [0, 0]]),
    ("stage3", "lecture", [[0, 0], [0, 0], [91, 0], [18, 18], [0, 0]]),
    ("stage4", "lecture", [[0, 0], [1, 0], [8858, 0], [2806, 18], [0, 0]]),
    ("stage5", "lecture", [[13, 0], [26, 0], [3299, 0], [408, 0], [0, 0]]),
    ("stage6", "lecture", [[119, 3], [290, 3], [3953, 3], [439, 3], [3, 3]]),
    (
        "stage7",
        "lecture",
        [[126, 33], [529, 65], [5442, 307], [1757, 68], [88, 88]],
    ),
    (
        "stage8",
        "lecture",
        [[130, 84], [6179, 764], [11040, 8145], [6914, 1037], [98, 79]],
    ),
    (
        "stage9",
        "lecture",
        [[585, 155], [10880, 2903], [14998, 8673], [14880, 953], [621, 621]],
    ),
    (
        "stage10",
        "combined",
        [[1208, 532], [18027, 3460], [21988, 17330], [23040, 29], [24, 23]],
    ),
    (
        "stage10",
        "mirrors",
        [[10, 9], [248, 115], [24813, 5481], [22430, 22], [0, 0]],
    ),
    (
        "stage10",
        "spheres",
        [[247, 114], [5049, 977], [6599, 3733], [6763, 11], [417, 45]],
    ),
    (
        "stage10",
        "cubes",
        [[8, 11], [8358, 202], [8722, 1471], [5295, 19], [1, 0]],
    ),
];

/// The same on llvmpipe's GL.
const AGAINST_TRUTH_GL: [(&str, &str, [[usize; 2]; 5]); 12] = [
    ("stage2", "lecture", [[0, 0], [0, 0], [0, 0], [18, 18], [0, 0]]),
    ("stage3", "lecture", [[0, 0], [0, 0], [92, 0], [18, 18], [0, 0]]),
    ("stage4", "lecture", [[0, 0], [1, 0], [8858, 0], [2806, 18], [0, 0]]),
    ("stage5", "lecture", [[13, 0], [25, 0], [3590, 0], [408, 0], [0, 0]]),
    ("stage6", "lecture", [[120, 3], [341, 3], [4160, 3], [401, 3], [3, 3]]),
    (
        "stage7",
        "lecture",
        [[152, 48], [553, 80], [5299, 322], [1754, 60], [92, 92]],
    ),
    (
        "stage8",
        "lecture",
        [[972, 97], [6248, 776], [12828, 8155], [6914, 1037], [98, 76]],
    ),
    (
        "stage9",
        "lecture",
        [[600, 168], [10894, 2915], [14947, 8685], [14880, 953], [617, 617]],
    ),
    (
        "stage10",
        "combined",
        [[1103, 539], [15834, 3467], [21822, 17336], [23038, 29], [32, 27]],
    ),
    (
        "stage10",
        "mirrors",
        [[14, 9], [297, 115], [7472, 5481], [22430, 22], [0, 0]],
    ),
    (
        "stage10",
        "spheres",
        [[251, 116], [5052, 983], [6610, 3740], [6763, 11], [416, 38]],
    ),
    (
        "stage10",
        "cubes",
        [[75, 11], [8986, 202], [9160, 1471], [5294, 19], [0, 0]],
    ),
];
