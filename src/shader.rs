//! WGSL composition and validation.
//!
//! A stage names its modules in order, one file per concept; [`compose`] joins them (WGSL lets
//! declarations come in any order, so joining is all it takes), and [`validate`] checks the
//! result with naga, naming the module and line of any mistake. The sources are built into the
//! binary with `include_str!`, so a stage needs no shader files at run time.

use crate::error::{Error, Result};

/// One WGSL file from `shaders/`, and what it provides.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Module {
    pub name: &'static str,
    pub source: &'static str,
    pub role: Role,
}

/// What a module provides to the shader it is composed into.
///
/// A ray stage's shader calls a few functions, the *slots*, that have more than one
/// implementation: `hit_box`, `closest_hit`, `albedo`, `shade`, `light_visible` and
/// `raytrace`. Each module that defines one says so here, with which implementation it is, so
/// that a stage's list says what the stage computes (the reference tracer reads it, and the
/// command line offers the knobs it brings). A stage composes at most one module per slot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Declarations that every ray stage composes as they are (the scene, rays, the camera, the
    /// sphere and slab tests, the pixel's trace); no alternative exists.
    Common,
    /// `hit_box`: a box, aligned with the world's axes or placed anywhere.
    HitBoxes(Boxes),
    /// `closest_hit`: the nearest of the objects.
    ClosestHit(Closest),
    /// `albedo`: a surface's own colour.
    Albedo(Albedo),
    /// `shade`: a hit's colour.
    Shade(Shade),
    /// `light_visible`: whether the light reaches a point.
    LightVisible(Visibility),
    /// `raytrace`: a pixel's colour from its primary ray.
    Raytrace(Walk),
    /// A whole shader of its own (stage 1's, the window's, the probes').
    Entry,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Boxes {
    /// `aligned.wgsl`: box space is world space.
    Aligned,
    /// `oriented.wgsl`: the ray is taken into each box's own space.
    Oriented,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Closest {
    /// `world.wgsl`: the spheres and boxes.
    Objects,
    /// `world_room.wgsl`: the planes and the room too.
    WithRoom,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Albedo {
    /// `color.wgsl`: the material's colour.
    Color,
    /// `texture.wgsl`: texture layers and the checkerboard; brings `--texture`.
    Texture,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shade {
    /// `flat.wgsl`: the albedo, unlit.
    Flat,
    /// `lit.wgsl`: the albedo times `lighting`, the ADS lighting of `phong.wgsl`.
    Lit,
    /// `unlit.wgsl`: the same, but an unlit material (the sky box) shows its albedo as it is; it
    /// defines `lit`, the lighting factor that the stack multiplies by.
    Unlit,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Visibility {
    /// `unshadowed.wgsl`: every point sees the light.
    Unshadowed,
    /// `shadow.wgsl`: a shadow ray.
    Shadow,
}

/// How the ray tree is walked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Walk {
    /// `trace.wgsl`: one ray per pixel.
    Trace,
    /// `reflect.wgsl`: one mirror bounce.
    Reflect,
    /// `refract.wgsl`: in and out of a glass object.
    Refract,
    /// `stack.wgsl`: the whole weighted tree; brings `--depth` and `--threshold`.
    Stack,
}

impl Role {
    /// The slot's function, for a module that fills a slot.
    pub fn slot(self) -> Option<&'static str> {
        Some(match self {
            Role::HitBoxes(_) => "hit_box",
            Role::ClosestHit(_) => "closest_hit",
            Role::Albedo(_) => "albedo",
            Role::Shade(_) => "shade",
            Role::LightVisible(_) => "light_visible",
            Role::Raytrace(_) => "raytrace",
            Role::Common | Role::Entry => return None,
        })
    }
}

/// What a stage's modules bring to its command line, window and shader.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Features {
    /// A ray stack, and so a depth and a threshold.
    pub stack: bool,
    /// Texture layers, which `--texture` can replace.
    pub textures: bool,
}

impl Features {
    pub fn of(modules: &[Module]) -> Features {
        Features {
            stack: modules.iter().any(|m| m.role == Role::Raytrace(Walk::Stack)),
            textures: modules.iter().any(|m| m.role == Role::Albedo(Albedo::Texture)),
        }
    }
}

macro_rules! modules {
    ($($(#[$doc:meta])* $konst:ident = $file:literal, $role:expr;)*) => {
        $( $(#[$doc])* pub const $konst: Module = Module {
            name: $file,
            source: include_str!(concat!("../shaders/", $file, ".wgsl")),
            role: $role,
        }; )*
        /// Every module in `shaders/`.
        pub const ALL: &[Module] = &[$($konst),*];
    };
}

modules! {
    /// Stage 1's whole shader: adding two arrays.
    ADD = "add", Role::Entry;
    /// The scene uniform, mirrored by `scene.rs`.
    SCENE = "scene", Role::Common;
    /// Rays, hits and the ray counter.
    RAY = "ray", Role::Common;
    /// The lecture's pinhole camera.
    CAMERA = "camera", Role::Common;
    /// Ray/sphere.
    SPHERE = "sphere", Role::Common;
    /// The slab test, in the box's own space.
    BOX = "box", Role::Common;
    /// Boxes aligned with the world axes.
    ALIGNED = "aligned", Role::HitBoxes(Boxes::Aligned);
    /// Rotated and translated boxes.
    ORIENTED = "oriented", Role::HitBoxes(Boxes::Oriented);
    /// The bounded floor plane.
    PLANE = "plane", Role::Common;
    /// The sky box, seen from inside.
    ROOM = "room", Role::Common;
    /// The closest of the spheres and boxes.
    WORLD = "world", Role::ClosestHit(Closest::Objects);
    /// The closest of the spheres, boxes, planes and room.
    WORLD_ROOM = "world_room", Role::ClosestHit(Closest::WithRoom);
    /// Flat colours.
    COLOR = "color", Role::Albedo(Albedo::Color);
    /// Colours from textures and the checkerboard.
    TEXTURE = "texture", Role::Albedo(Albedo::Texture);
    /// Unlit shading.
    FLAT = "flat", Role::Shade(Shade::Flat);
    /// ADS (Phong) lighting, `lighting`.
    PHONG = "phong", Role::Common;
    /// Lit shading.
    LIT = "lit", Role::Shade(Shade::Lit);
    /// Lit shading, with unlit materials for the sky box.
    UNLIT = "unlit", Role::Shade(Shade::Unlit);
    /// Every point sees the light.
    UNSHADOWED = "unshadowed", Role::LightVisible(Visibility::Unshadowed);
    /// The shadow ray.
    SHADOW = "shadow", Role::LightVisible(Visibility::Shadow);
    /// One ray per pixel.
    TRACE = "trace", Role::Raytrace(Walk::Trace);
    /// One mirror bounce.
    REFLECT = "reflect", Role::Raytrace(Walk::Reflect);
    /// Two refractions, in and out.
    REFRACT = "refract", Role::Raytrace(Walk::Refract);
    /// The explicit ray stack.
    STACK = "stack", Role::Raytrace(Walk::Stack);
    /// One pixel's trace, `trace_pixel`, which the generated entry point calls.
    MAIN = "main", Role::Common;
    /// The exercises' check: which object each pixel shows, in place of `main`.
    OBJECT_ID = "object_id", Role::Common;
    /// The window's full-screen quad.
    DISPLAY = "display", Role::Entry;
    /// The stability tests' ray probe.
    PROBE = "probe", Role::Entry;
    /// The stability tests' probe of the adapter's float behaviour.
    PROBE_FLOAT = "probe_float", Role::Entry;
}

/// A composed shader: the modules' text joined, after a prelude of constants.
#[derive(Debug, Clone)]
pub struct Composed {
    pub source: String,
    /// (first line, module name) for each part, to name where an error is.
    parts: Vec<(u32, &'static str)>,
    /// Whether every loop in the shader is known to end, so that the driver's compiler need not
    /// be guarded against one that does not ([`crate::Gpu::shader`]): true for the modules a
    /// program is built with, false for texts read while a learner edits them (`--watch`) and
    /// after [`Composed::with_loop_counters`].
    loops_end: bool,
}

/// Joins `modules`, after `prelude` (constants the framework owns or computes, such as
/// `STACK_SIZE`).
pub fn compose(prelude: &str, modules: &[Module]) -> Composed {
    Composed {
        loops_end: true,
        ..compose_texts(prelude, modules.iter().map(|m| (m.name, m.source)))
    }
}

/// [`compose`], with each module's text given (`--watch` reads them from `shaders/`), and so
/// with every loop guarded.
pub fn compose_texts<'a>(prelude: &'a str, modules: impl IntoIterator<Item = (&'static str, &'a str)>) -> Composed {
    let mut source = String::new();
    let mut parts = Vec::new();
    let mut line = 1;
    for (name, text) in std::iter::once(("prelude", prelude)).chain(modules) {
        let header = format!("// ---- {name}.wgsl ----\n");
        line += 1;
        parts.push((line, name));
        source.push_str(&header);
        source.push_str(text);
        if !text.is_empty() && !text.ends_with('\n') {
            source.push('\n');
        }
        line += text.lines().count() as u32;
    }
    Composed {
        source,
        parts,
        loops_end: false,
    }
}

impl Composed {
    /// See the field: whether the shader is made without wgpu's loop counters.
    pub fn loops_end(&self) -> bool {
        self.loops_end
    }

    /// The same shader, with wgpu's counter in every loop: as `--watch` makes an edited one,
    /// for a comparison with one.
    pub fn with_loop_counters(self) -> Composed {
        Composed {
            loops_end: false,
            ..self
        }
    }

    /// "stack.wgsl line 12" for a line of the composed source.
    pub fn locate(&self, line: u32) -> String {
        match self.parts.iter().rev().find(|(first, _)| *first <= line) {
            Some((first, name)) => format!("{name}.wgsl line {}", line - first + 1),
            None => format!("line {line}"),
        }
    }

    /// Parses and validates the shader with naga; no device is needed.
    pub fn validate(&self) -> Result<(naga::Module, naga::valid::ModuleInfo)> {
        self.validate_telling(|kind, at, report| self.error(kind, at, report))
    }

    /// [`Composed::validate`], with `error` making the error of a failed step from its kind
    /// ("parse", "validation"), where it is and naga's report.
    fn validate_telling(
        &self,
        error: impl Fn(&str, Option<naga::SourceLocation>, String) -> Error,
    ) -> Result<(naga::Module, naga::valid::ModuleInfo)> {
        let module = naga::front::wgsl::parse_str(&self.source)
            .map_err(|e| error("parse", e.location(&self.source), e.emit_to_string(&self.source)))?;
        let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
            .validate(&module)
            .map_err(|e| {
                // The innermost span (the expression, not the whole function) is where it is.
                let innermost = e
                    .spans()
                    .filter_map(|(span, _)| span.to_range().map(|r| (r.len(), span.location(&self.source))))
                    .min_by_key(|(len, _)| *len)
                    .map(|(_, at)| at);
                error("validation", innermost, e.emit_to_string(&self.source))
            })?;
        Ok((module, info))
    }

    /// naga's report, headed by where in which module it is.
    fn error(&self, kind: &str, at: Option<naga::SourceLocation>, report: String) -> Error {
        let at = at.map(|l| self.locate(l.line_number)).unwrap_or_default();
        Error::runtime(format!("WGSL {kind} error at {at}: {report}"))
    }

    /// [`Composed::validate`]'s verdict in one line: where, naga's first line of it and, for
    /// a validation error, its reason (the report's last note), its types written as WGSL's.
    pub fn check_one_line(&self) -> Result<()> {
        self.validate_telling(|_, at, report| {
            let at = at
                .map(|l| self.locate(l.line_number))
                .unwrap_or_else(|| "the shader".into());
            let first = report.lines().next().unwrap_or_default().trim_start_matches("error: ");
            let reason = report
                .lines()
                .filter_map(|l| l.trim_start().strip_prefix("= "))
                .next_back()
                .map(|r| format!(": {}", wgsl_types(r)))
                .unwrap_or_default();
            Error::runtime(format!("{at}: {first}{reason}"))
        })
        .map(|_| ())
    }
}

/// naga's `[24] (of type Vector { size: Tri, scalar: Scalar { kind: Float, width: 4 } })` as
/// `a vec3<f32>`, for the common scalar and vector types.
fn wgsl_types(reason: &str) -> String {
    let scalar = |kind: &str| match kind {
        "Float" => "f32",
        "Uint" => "u32",
        "Sint" => "i32",
        "Bool" => "bool",
        _ => "?",
    };
    let mut out = reason.to_string();
    for kind in ["Float", "Uint", "Sint", "Bool"] {
        for (size, n) in [("Bi", 2), ("Tri", 3), ("Quad", 4)] {
            for width in [1, 4] {
                let naga = format!("Vector {{ size: {size}, scalar: Scalar {{ kind: {kind}, width: {width} }} }}");
                out = out.replace(&naga, &format!("vec{n}<{}>", scalar(kind)));
            }
        }
        for width in [1, 4] {
            let naga = format!("Scalar(Scalar {{ kind: {kind}, width: {width} }})");
            out = out.replace(&naga, scalar(kind));
        }
    }
    // "[24] (of type vec3<f32>)" reads as "a vec3<f32>".
    let mut readable = String::new();
    let mut rest = out.as_str();
    while let Some(open) = rest.find('[') {
        let tail = &rest[open..];
        match tail
            .find("] (of type ")
            .filter(|&close| tail[1..close].chars().all(|c| c.is_ascii_digit()))
        {
            Some(close) => {
                let after = &tail[close + "] (of type ".len()..];
                let end = after.find(')').unwrap_or(after.len());
                readable.push_str(&rest[..open]);
                readable.push_str("a ");
                readable.push_str(&after[..end]);
                rest = &after[(end + 1).min(after.len())..];
            }
            None => {
                readable.push_str(&rest[..=open]);
                rest = &rest[open + 1..];
            }
        }
    }
    readable.push_str(rest);
    readable
}
