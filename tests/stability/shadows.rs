//! Shadow rays against the oracle, in five layouts at scales from 1e-4 to 1e7: acne, lost
//! shadows, and where a robust ray leaves its surface.

use crate::common::stages;
use crate::oracle::{oracle_hit, oracle_lit, surface_distance};
use crate::shared::{dvec3, run};
use glam::{Vec3, vec3};
use raystages::{Method, Scene};
use raystages_lab::probe::{ProbeKind, ProbeRay, f32_ulp};
use raystages_lab::reference;

/// Shadow rays, both ways, against the independent oracle above: acne (a lit point shown in
/// shadow, the shadow ray hitting the surface it leaves) and lost shadows (a shadowed point shown
/// lit, the shadow ray starting past what shadows it), in stage 4's scene (stage 5's for the
/// rotated box) in five layouts, scaled from 1e-4 to 1e7. Points where the GPU and the oracle see
/// different objects (silhouettes), and points on a box's edge or whose shadow ray grazes one
/// (which f32 inputs cannot settle), are left out and counted. The lecture's fixed step of 0.01
/// is too short far from the origin and too long at small scales. The robust step, past each hit
/// point's own error bound, has neither acne nor lost shadows at any scale in any layout.
#[test]
fn shadow_acne() {
    println!(
        "{:>12} {:>7} {:>6} {:>8} {:>22} {:>22}",
        "layout", "scale", "lit", "shadowed", "lecture: acne, lost", "robust: acne, lost"
    );
    let mut rows = Vec::new();
    for layout in ShadowLayout::ALL {
        for scale in SHADOW_SCALES {
            let study = ShadowStudy::new(layout, scale);
            let (lecture, robust) = (study.errors(Method::Lecture), study.errors(Method::Robust));
            println!(
                "{:>12} {scale:>7.0e} {:>6} {:>8} {:>10.2}%, {:>8.2}% {:>10.2}%, {:>8.2}%   (on an edge or grazing: {}; other object: {}, {})",
                layout.name(),
                study.lit,
                study.shadowed,
                100.0 * lecture.acne,
                100.0 * lecture.lost,
                100.0 * robust.acne,
                100.0 * robust.lost,
                study.unsettled,
                lecture.other,
                robust.other,
            );
            assert!(
                study.lit > 600 && study.shadowed > 200,
                "{} at {scale:e}: both kinds of point are there ({}, {})",
                layout.name(),
                study.lit,
                study.shadowed
            );
            assert!(
                lecture.other < 150 && robust.other < 150,
                "{} at {scale:e}: the GPU and the oracle see the same objects ({}, {})",
                layout.name(),
                lecture.other,
                robust.other
            );
            rows.push((layout, scale, lecture, robust));
        }
    }
    let lecture_shadows = match raystages::tolerance::Adapter::of(crate::common::gpu()) {
        raystages::tolerance::Adapter::LlvmpipeGl => &LECTURE_SHADOWS_GL,
        _ => &LECTURE_SHADOWS,
    };
    for &(layout, scale, lecture, robust) in &rows {
        let at = format!("{} at scale {scale:e}", layout.name());
        // The target is no acne and no lost shadow from 1e-3 to 1e6; measured, none at all, so
        // the robust method is never worse than the lecture's in any cell.
        assert_eq!(
            (robust.acne, robust.lost),
            (0.0, 0.0),
            "{at}: the robust method has acne or loses shadows"
        );
        let (_, figures) = lecture_shadows.iter().find(|f| f.0 == layout).expect("every layout");
        let want = figures[SHADOW_SCALES
            .iter()
            .position(|&s| s == scale)
            .expect("a scale of the list")];
        for (what, got, want) in [("acne", lecture.acne, want.0), ("lost", lecture.lost, want.1)] {
            // Each share within a fifth of what was measured, and a quarter of a percentage
            // point (a few of the thousand or so lit points, one or two of the shadowed ones).
            assert!(
                (got - want).abs() <= 0.0025 + 0.2 * want,
                "{at}: the lecture's {what} is {:.2}%, measured {:.2}%",
                100.0 * got,
                100.0 * want
            );
        }
    }
}

/// The robust claim at 16 times the rays: 384 x 384 primary rays, each jittered (seeded) inside
/// its pixel, in every layout at every scale, and in eight seeded random rotations of stage 5's
/// scene (moved off the axes) about a general axis: the robust method has no acne and loses no
/// shadow. Through pixel corners, 96 x 96 or 384 x 384, it lost 6-9 shadows at every scale of
/// the rotated box before light_visible took a face turned away from the light as shadowed: its
/// shadow ray, started off the face within a few ulps of an edge, passed the edge to the light.
#[test]
fn robust_shadows_hold_at_384_rays_jittered() {
    let mut rng = raystages::rng::SplitMix64(384);
    let mut cases: Vec<(ShadowLayout, Option<(Vec3, f32)>)> = ShadowLayout::ALL.iter().map(|&l| (l, None)).collect();
    for _ in 0..8 {
        let axis = vec3(rng.next_f64() as f32, rng.next_f64() as f32, rng.next_f64() as f32) * 2.0 - Vec3::ONE;
        let angle = (rng.next_f64() * std::f64::consts::TAU) as f32;
        cases.push((ShadowLayout::RotatedMoved, Some((axis.normalize(), angle))));
    }
    let (mut points, mut shadowed) = (0, 0);
    let (mut fewest_lit, mut most_other, mut most_unsettled) = (usize::MAX, 0, 0);
    for (i, &(layout, rotation)) in cases.iter().enumerate() {
        for (k, &scale) in SHADOW_SCALES.iter().enumerate() {
            let sampling = Sampling {
                n: 384,
                jitter: Some((i * SHADOW_SCALES.len() + k) as u64),
                rotation,
            };
            let study = ShadowStudy::sampled(layout, scale, sampling);
            let robust = study.errors(Method::Robust);
            let at = format!("{} rotated {rotation:?} at scale {scale:e}", layout.name());
            // Enough lit and shadowed points to count (at least 13,470 lit in a case, measured),
            // almost none the GPU and the oracle see on other objects (a ray the GPU missed
            // would otherwise count as no error; measured 1 at most), and few left unsettled at
            // edges (83 at most).
            assert!(
                study.lit > 9_600 && study.shadowed > 2_000,
                "{at}: {} lit and {} shadowed points",
                study.lit,
                study.shadowed
            );
            assert!(robust.other <= 10, "{at}: {} points on other objects", robust.other);
            assert!(study.unsettled < 200, "{at}: {} points left unsettled", study.unsettled);
            assert_eq!((robust.acne, robust.lost), (0.0, 0.0), "{at}: acne or lost shadows");
            points += study.lit + study.shadowed;
            shadowed += study.shadowed;
            fewest_lit = fewest_lit.min(study.lit);
            most_other = most_other.max(robust.other);
            most_unsettled = most_unsettled.max(study.unsettled);
        }
    }
    println!(
        "{} cases, {points} settled points ({shadowed} shadowed): no acne, no lost shadow; at least \
         {fewest_lit} lit points a case, at most {most_other} on other objects and {most_unsettled} unsettled",
        cases.len() * SHADOW_SCALES.len()
    );
}

/// Where a robust ray leaves a surface: the hit point's error bound holds (the exact distance of
/// the GPU's point from the surface it hit is within it), and the next ray's origin is at least
/// that bound off the point along the normal, on the side the normal faces. Every hit of the
/// acne study's primary rays, in every layout and at every scale.
#[test]
fn robust_rays_leave_past_the_error_bound() {
    println!(
        "{:>12} {:>7} {:>6} {:>22}",
        "layout", "scale", "hits", "worst error / bound"
    );
    for layout in ShadowLayout::ALL {
        for scale in SHADOW_SCALES {
            let study = ShadowStudy::new(layout, scale);
            let hits = run(study.modules, &study.scene, Method::Robust, ProbeKind::Hit, &study.rays);
            let (mut checked, mut worst) = (0, 0.0f64);
            for (i, h) in hits.iter().enumerate() {
                let Some((id, _)) = study.truth[i] else { continue };
                if h.object != id {
                    continue;
                }
                checked += 1;
                let (p, n) = (dvec3(h.p), dvec3(h.n));
                let bound = n.abs().dot(dvec3(h.err));
                let off = surface_distance(&study.scene, id, p);
                worst = worst.max(off / bound.max(1e-30));
                assert!(
                    off <= bound,
                    "{} at {scale:e}, ray {i}: the point is {off:e} off its surface, beyond its bound {bound:e}",
                    layout.name()
                );
                let step = (dvec3(h.spawn) - p).dot(n);
                assert!(
                    step >= bound,
                    "{} at {scale:e}, ray {i}: the next ray starts {step:e} off, short of the bound {bound:e}",
                    layout.name()
                );
            }
            println!("{:>12} {scale:>7.0e} {checked:>6} {worst:>22.3}", layout.name());
            assert!(checked > 1000, "{} at {scale:e}: {checked} hits", layout.name());
            // Conservative (above), but not loose: measured 0.23 to 0.81 of the bound.
            assert!(
                worst >= 0.2,
                "{} at {scale:e}: the worst error is only {worst} of the bound",
                layout.name()
            );
        }
    }
}

pub(crate) const SHADOW_SCALES: [f32; 10] = [1e-4, 1e-3, 1e-2, 1.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7];

/// One layout and scale of the shadow studies: the scene, stage 4's or 5's modules, 96 x 96
/// primary rays, and the oracle's answer for each: (object, lit or not or unsettled), None for a
/// miss.
pub(crate) struct ShadowStudy {
    pub(crate) modules: &'static [raystages::shader::Module],
    pub(crate) scene: Scene,
    pub(crate) rays: Vec<ProbeRay>,
    pub(crate) truth: Vec<Option<(i32, Option<bool>)>>,
    lit: usize,
    shadowed: usize,
    unsettled: usize,
}

/// How one method fared in a [`ShadowStudy`].
#[derive(Clone, Copy, Debug)]
struct ShadowErrors {
    /// Lit points shown in shadow, a share of the lit points.
    acne: f64,
    /// Shadowed points shown lit, a share of the shadowed points.
    lost: f64,
    /// Points where the GPU saw another object than the oracle (or none).
    other: usize,
}

/// How a [`ShadowStudy`] samples its scene: n x n primary rays, through the pixels' corners or
/// jittered inside them (seeded), with the whole scene rotated about its centre or not.
#[derive(Clone, Copy, Debug)]
struct Sampling {
    n: u32,
    jitter: Option<u64>,
    /// A unit axis and an angle in radians.
    rotation: Option<(Vec3, f32)>,
}

impl Sampling {
    /// The lecture's rays: 96 x 96 pixel corners.
    const CORNERS: Sampling = Sampling {
        n: 96,
        jitter: None,
        rotation: None,
    };
}

impl ShadowStudy {
    pub(crate) fn new(layout: ShadowLayout, scale: f32) -> ShadowStudy {
        ShadowStudy::sampled(layout, scale, Sampling::CORNERS)
    }

    fn sampled(layout: ShadowLayout, scale: f32, sampling: Sampling) -> ShadowStudy {
        let shift = layout.shift() * scale;
        let rotated = layout == ShadowLayout::RotatedMoved;
        let lecture = if rotated {
            raystages::scenes::program_16_5()
        } else {
            raystages::scenes::program_16_2()
        };
        let mut scene = Scene::lecture();
        scene.materials = lecture.materials.clone();
        scene.camera.world_from_camera = glam::Mat4::from_translation(vec3(0.0, 0.0, 5.0 * scale) + shift);
        scene.light.position = lecture.light.position * scale + shift;
        for s in &lecture.spheres {
            scene.sphere(s.center * scale + shift, s.radius * scale, s.material);
        }
        if layout == ShadowLayout::Ground {
            // A ground 100 times the scene's size, under the box, with its top at y = 0.
            let r = 100.0 * scale;
            scene.sphere(vec3(0.0, -r, 0.0), r, lecture.boxes[0].material);
        }
        for b in &lecture.boxes {
            if rotated {
                // Program 16.5's box, scaled about its own centre and moved with the scene.
                let (mins, maxs) = (b.mins * scale, b.maxs * scale);
                scene.oriented_box(
                    mins,
                    maxs,
                    vec3(-1.0, -0.5, 1.0) * scale + shift,
                    vec3(10.0, 70.0, 55.0),
                    b.material,
                );
            } else {
                scene.aabb(b.mins * scale + shift, b.maxs * scale + shift, b.material);
            }
        }
        if let Some((axis, angle)) = sampling.rotation {
            rotate_about(&mut scene, shift, glam::Mat4::from_axis_angle(axis, angle));
        }
        let n = sampling.n;
        let mut jitter = sampling.jitter.map(raystages::rng::SplitMix64);
        let rays: Vec<ProbeRay> = (0..n * n)
            .map(|i| {
                let offset = jitter.as_mut().map_or((0.0, 0.0), |j| (j.next_f64(), j.next_f64()));
                let (o, d) = reference::primary_ray_at(&scene, i % n, i / n, n, n, offset);
                ProbeRay::new(o.map(|c| c as f32), d.map(|c| c as f32))
            })
            .collect();
        let truth: Vec<Option<(i32, Option<bool>)>> = rays
            .iter()
            .map(|r| {
                let (_, p, n, id) = oracle_hit(&scene, dvec3(r.origin), dvec3(r.dir))?;
                // On a box's edge the point belongs to two faces, lit and unlit alike: within a
                // millionth of the scene's size, or within a few ulps of the point's coordinates,
                // where f32 cannot settle which face the GPU hits.
                let ulps = 8.0 * f32_ulp(p.abs().max_element());
                let on_edge = scene.boxes.iter().any(|b| {
                    let q = b.box_from_world.as_dmat4().transform_point3(p);
                    let (lo, hi) = (b.mins.as_dvec3(), b.maxs.as_dvec3());
                    let near = |a: f64, b: f64| (a - b).abs() <= (1e-6 * f64::from(scale)).max(ulps);
                    (0..3).filter(|&k| near(q[k], lo[k]) || near(q[k], hi[k])).count() >= 2
                });
                Some((id, if on_edge { None } else { oracle_lit(&scene, p, n) }))
            })
            .collect();
        let count = |want: Option<bool>| truth.iter().flatten().filter(|t| t.1 == want).count();
        ShadowStudy {
            modules: if rotated || sampling.rotation.is_some() {
                stages::stage5::STAGE.modules
            } else {
                stages::stage4::STAGE.modules
            },
            lit: count(Some(true)),
            shadowed: count(Some(false)),
            unsettled: count(None),
            scene,
            rays,
            truth,
        }
    }

    fn errors(&self, method: Method) -> ShadowErrors {
        let hits = run(self.modules, &self.scene, method, ProbeKind::Shadow, &self.rays);
        let (mut acne, mut lost, mut other) = (0, 0, 0);
        for (h, t) in hits.iter().zip(&self.truth) {
            match t {
                Some((id, _)) if *id != h.object => other += 1,
                None if h.object >= 0 => other += 1,
                Some((_, Some(true))) if h.lit == 0 => acne += 1,
                Some((_, Some(false))) if h.lit == 1 => lost += 1,
                _ => {}
            }
        }
        ShadowErrors {
            acne: acne as f64 / self.lit.max(1) as f64,
            lost: lost as f64 / self.shadowed.max(1) as f64,
            other,
        }
    }
}

/// The whole scene, camera and light too, turned by `rotation` about `centre`; its boxes become
/// oriented ones (stage 5's modules trace them).
fn rotate_about(scene: &mut Scene, centre: Vec3, rotation: glam::Mat4) {
    let about = glam::Mat4::from_translation(centre) * rotation * glam::Mat4::from_translation(-centre);
    scene.camera.world_from_camera = about * scene.camera.world_from_camera;
    scene.light.position = about.transform_point3(scene.light.position);
    for s in &mut scene.spheres {
        s.center = about.transform_point3(s.center);
    }
    for b in &mut scene.boxes {
        b.world_from_box = about * b.world_from_box;
        // The inverse from the inverse factors, as `scene::placement` builds it.
        let back = glam::Mat4::from_translation(centre) * rotation.transpose() * glam::Mat4::from_translation(-centre);
        b.box_from_world *= back;
    }
}

/// The shares of lit points shown in shadow (acne) and of shadowed points shown lit (lost).
type Shares = (f64, f64);

/// Where the shadow studies put the lecture's scene, all of it scaled by the study's scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum ShadowLayout {
    /// As the lecture has it, around the world origin, the box's faces on the axes' planes.
    AsIs,
    /// Moved off the axes by a hundred times its size.
    Moved,
    /// Moved down so that the box's top face is the plane y = 0.
    TopAtZero,
    /// On a ground sphere of 100 times its size whose top is at y = 0.
    Ground,
    /// Stage 5's rotated box beside the sphere, moved off the axes.
    RotatedMoved,
}

impl ShadowLayout {
    pub(crate) const ALL: [ShadowLayout; 5] = [
        ShadowLayout::AsIs,
        ShadowLayout::Moved,
        ShadowLayout::TopAtZero,
        ShadowLayout::Ground,
        ShadowLayout::RotatedMoved,
    ];

    pub(crate) fn name(self) -> &'static str {
        match self {
            ShadowLayout::AsIs => "as is",
            ShadowLayout::Moved => "moved",
            ShadowLayout::TopAtZero => "top at y=0",
            ShadowLayout::Ground => "ground",
            ShadowLayout::RotatedMoved => "rotated box",
        }
    }

    /// The scene's move, in units of the scale.
    fn shift(self) -> Vec3 {
        match self {
            ShadowLayout::AsIs => Vec3::ZERO,
            ShadowLayout::Moved | ShadowLayout::RotatedMoved => vec3(370.0, -130.0, 210.0),
            ShadowLayout::TopAtZero => vec3(0.0, -1.0, 0.0),
            ShadowLayout::Ground => vec3(0.0, 2.0, 0.0),
        }
    }
}

/// What `shadow_acne` measured on lavapipe for the lecture's method: (acne, lost) at each of
/// [`SHADOW_SCALES`]. Its 0.01 loses every shadow at 1e-4 and 1e-3 and half of them at 1e-2, and
/// puts lit points in shadow from 1e4 on (from 1e3 when the scene is moved or the box rotated).
/// The robust offset, past each hit's error bound, has neither in any cell.
const LECTURE_SHADOWS: [(ShadowLayout, [Shares; SHADOW_SCALES.len()]); 5] = [
    (
        ShadowLayout::AsIs,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0, 0.5018),
            (0.0, 0.0162),
            (0.0, 0.0018),
            (0.0, 0.0018),
            (0.0089, 0.0),
            (0.1294, 0.0),
            (0.9323, 0.0),
            (0.8647, 0.0),
        ],
    ),
    (
        ShadowLayout::Moved,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0, 0.5),
            (0.0, 0.0126),
            (0.0, 0.0),
            (0.0126, 0.0),
            (0.8907, 0.0),
            (0.916, 0.0),
            (0.9071, 0.0),
            (0.8657, 0.0),
        ],
    ),
    (
        ShadowLayout::TopAtZero,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0, 0.5018),
            (0.0, 0.0162),
            (0.0, 0.0018),
            (0.0, 0.0018),
            (0.0082, 0.0),
            (0.1271, 0.0),
            (0.9323, 0.0),
            (0.8647, 0.0),
        ],
    ),
    (
        ShadowLayout::Ground,
        [
            (0.0, 0.9779),
            (0.0, 0.8605),
            (0.0, 0.3438),
            (0.0, 0.0105),
            (0.0, 0.001),
            (0.001, 0.001),
            (0.3938, 0.0),
            (0.3203, 0.0),
            (0.7631, 0.0),
            (0.9197, 0.0),
        ],
    ),
    (
        ShadowLayout::RotatedMoved,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0617, 0.8051),
            (0.0024, 0.1017),
            (0.0, 0.0),
            (0.0474, 0.0),
            (0.605, 0.0),
            (0.5338, 0.0),
            (0.5338, 0.0),
            (0.4614, 0.0),
        ],
    ),
];

/// The same on llvmpipe's GL, which rounds differently: from 1e3 on, more of the lecture's lit
/// points fall in shadow (6.10% against lavapipe's 0.89% as is at 1e4).
const LECTURE_SHADOWS_GL: [(ShadowLayout, [Shares; SHADOW_SCALES.len()]); 5] = [
    (
        ShadowLayout::AsIs,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0, 0.5018),
            (0.0, 0.0162),
            (0.0, 0.0018),
            (0.0, 0.0018),
            (0.061, 0.0),
            (0.1331, 0.0),
            (0.9323, 0.0),
            (0.8625, 0.0),
        ],
    ),
    (
        ShadowLayout::Moved,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0, 0.5),
            (0.0, 0.0126),
            (0.0, 0.0),
            (0.0119, 0.0),
            (0.9056, 0.0),
            (0.9152, 0.0),
            (0.9093, 0.0),
            (0.8952, 0.0),
        ],
    ),
    (
        ShadowLayout::TopAtZero,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0, 0.5018),
            (0.0, 0.0162),
            (0.0, 0.0018),
            (0.0, 0.0018),
            (0.061, 0.0),
            (0.1331, 0.0),
            (0.9323, 0.0),
            (0.8625, 0.0),
        ],
    ),
    (
        ShadowLayout::Ground,
        [
            (0.0, 0.9779),
            (0.0, 0.8605),
            (0.0, 0.3438),
            (0.0, 0.0105),
            (0.0, 0.001),
            (0.0023, 0.001),
            (0.4037, 0.0),
            (0.2962, 0.0),
            (0.7325, 0.0),
            (0.9103, 0.0),
        ],
    ),
    (
        ShadowLayout::RotatedMoved,
        [
            (0.0, 1.0),
            (0.0, 1.0),
            (0.0617, 0.8051),
            (0.0024, 0.1017),
            (0.0, 0.0),
            (0.2028, 0.0),
            (0.6928, 0.0),
            (0.6204, 0.0),
            (0.6738, 0.0),
            (0.4033, 0.0),
        ],
    ),
];
