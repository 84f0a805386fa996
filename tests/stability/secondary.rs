//! Reflected and refracted rays, checked as shadow rays are: where a robust secondary ray starts,
//! and what it hits first, against the independent oracle.

use crate::oracle::oracle_hit;
use crate::shadows::{SHADOW_SCALES, ShadowLayout, ShadowStudy};
use crate::shared::{dvec3, run, unit};
use glam::Vec3;
use raystages::Method;
use raystages_lab::probe::{ProbeKind, ProbeRay, f32_ulp};

/// Every hit of the shadow studies' primary rays, in every layout (off the axes, moved, a box
/// rotated about no axis) at every scale from 1e-4 to 1e7, sends a mirror ray out and a glass
/// ray in (bent by 1/1.5, as stage 9's). Each starts past its hit point's error bound, on the side
/// it goes to. No mirror ray's first hit is the surface it left; every glass ray's first hit is
/// its own object's far side, where the oracle says so too, and at the oracle's distance.
#[test]
fn robust_secondary_rays_leave_their_surface() {
    println!(
        "{:>12} {:>7} {:>6} {:>24} {:>26}",
        "layout", "scale", "hits", "mirror: own surface hit", "glass: first hit off truth"
    );
    for layout in ShadowLayout::ALL {
        for scale in SHADOW_SCALES {
            let study = ShadowStudy::new(layout, scale);
            let at = format!("{} at {scale:e}", layout.name());
            let probe = |kind, rays: &[ProbeRay]| run(study.modules, &study.scene, Method::Robust, kind, rays);
            let (out, inward) = (
                probe(ProbeKind::Hit, &study.rays),
                probe(ProbeKind::Inward, &study.rays),
            );
            let (mut sources, mut mirror, mut glass) = (Vec::new(), Vec::new(), Vec::new());
            for (i, (h, g)) in out.iter().zip(&inward).enumerate() {
                // Points on a box's edge, or whose shadow ray grazes one, which f32 cannot settle,
                // are left out, as the shadow studies leave them.
                let Some((id, Some(_))) = study.truth[i] else { continue };
                if h.object != id {
                    continue;
                }
                let (p, n) = (dvec3(h.p), dvec3(h.n));
                let bound = n.abs().dot(dvec3(h.err));
                let (up, down) = ((dvec3(h.spawn) - p).dot(n), (p - dvec3(g.spawn)).dot(n));
                assert!(
                    up >= bound && down >= bound,
                    "{at}, ray {i}: the mirror ray starts {up:e} off and the glass ray {down:e}, against the bound {bound:e}"
                );
                let d = Vec3::from_slice(&study.rays[i].dir[..3]);
                let nf = Vec3::from_slice(&h.n[..3]);
                sources.push(id);
                // Stage 9's `bend` going in, which never reflects at 1/1.5: WGSL's refract, as glam's.
                mirror.push(ProbeRay::new(xyz(h.spawn), d.reflect(nf).to_array()));
                glass.push(ProbeRay::new(
                    xyz(g.spawn),
                    d.refract(nf, 1.0 / 1.5).normalize().to_array(),
                ));
            }
            let (mirror_hits, glass_hits) = (probe(ProbeKind::Hit, &mirror), probe(ProbeKind::Hit, &glass));
            let (mut own, mut off, mut first_off) = (0, 0, None);
            for (k, &id) in sources.iter().enumerate() {
                let m = &mirror_hits[k];
                let truth = oracle_hit(&study.scene, dvec3(mirror[k].origin), dvec3(mirror[k].dir));
                if m.object == id && truth.is_none_or(|t| t.3 != id) {
                    own += 1;
                }
                let g = &glass_hits[k];
                let truth = oracle_hit(&study.scene, dvec3(glass[k].origin), unit(dvec3(glass[k].dir)));
                // Its distance to within a thousandth and 8 ulps of where it starts: a chord across
                // the rotated box's corner at 1e-2 is off by 5 of them on llvmpipe's GL.
                let slack = 8.0 * f32_ulp(dvec3(glass[k].origin).abs().max_element());
                let agrees = truth
                    .is_some_and(|t| t.3 == id && g.object == id && (f64::from(g.t) - t.0).abs() <= 1e-3 * t.0 + slack);
                if !agrees {
                    off += 1;
                    first_off.get_or_insert(format!(
                        "object {} at t {} from {:?}, where the oracle has {:?}",
                        g.object,
                        g.t,
                        glass[k].origin,
                        truth.map(|t| (t.3, t.0))
                    ));
                }
            }
            println!(
                "{:>12} {scale:>7.0e} {:>6} {own:>24} {off:>26}",
                layout.name(),
                sources.len()
            );
            assert!(sources.len() > 1000, "{at}: {} hits", sources.len());
            assert_eq!(own, 0, "{at}: mirror rays hit the surface they left");
            assert_eq!(
                off, 0,
                "{at}: glass rays whose first hit is not their object's far side, the first {first_off:?}"
            );
        }
    }
}

/// A probe's f32 point as a ray's origin.
fn xyz(v: [f32; 4]) -> [f32; 3] {
    [v[0], v[1], v[2]]
}
