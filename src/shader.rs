//! WGSL composition and validation.
//!
//! A stage names its modules in order, one file per concept; [`compose`] joins them (WGSL lets
//! declarations come in any order, so joining is all it takes), and [`validate`] checks the
//! result with naga, naming the module and line of any mistake. The sources are built into the
//! binary with `include_str!`, so a stage needs no shader files at run time.

use crate::error::{Error, Result};

/// One WGSL file from `shaders/`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Module {
    pub name: &'static str,
    pub source: &'static str,
}

macro_rules! modules {
    ($($(#[$doc:meta])* $konst:ident = $file:literal;)*) => {
        $( $(#[$doc])* pub const $konst: Module = Module {
            name: $file,
            source: include_str!(concat!("../shaders/", $file, ".wgsl")),
        }; )*
        /// Every module in `shaders/`.
        pub const ALL: &[Module] = &[$($konst),*];
    };
}

modules! {
    /// Stage 1's whole shader: adding two arrays.
    ADD = "add";
    /// The scene uniform, mirrored by `scene.rs`.
    SCENE = "scene";
    /// Rays, hits and the ray counter.
    RAY = "ray";
    /// The lecture's pinhole camera.
    CAMERA = "camera";
    /// Ray/sphere.
    SPHERE = "sphere";
    /// The slab test, in the box's own space.
    BOX = "box";
    /// Boxes aligned with the world axes.
    ALIGNED = "aligned";
    /// Rotated and translated boxes.
    ORIENTED = "oriented";
    /// The bounded floor plane.
    PLANE = "plane";
    /// The sky box, seen from inside.
    ROOM = "room";
    /// The closest of the spheres and boxes.
    WORLD = "world";
    /// The closest of the spheres, boxes, planes and room.
    WORLD_ROOM = "world_room";
    /// Flat colours.
    COLOR = "color";
    /// Colours from textures and the checkerboard.
    TEXTURE = "texture";
    /// Unlit shading.
    FLAT = "flat";
    /// ADS (Phong) lighting.
    PHONG = "phong";
    /// Every point sees the light.
    UNSHADOWED = "unshadowed";
    /// The shadow ray.
    SHADOW = "shadow";
    /// One ray per pixel.
    TRACE = "trace";
    /// One mirror bounce.
    REFLECT = "reflect";
    /// Two refractions, in and out.
    REFRACT = "refract";
    /// The explicit ray stack.
    STACK = "stack";
    /// The compute entry point of the ray stages.
    MAIN = "main";
    /// The window's full-screen quad.
    DISPLAY = "display";
    /// The stability tests' ray probe.
    PROBE = "probe";
    /// The stability tests' probe of the adapter's float behaviour.
    PROBE_FLOAT = "probe_float";
}

/// A composed shader: the modules' text joined, after a prelude of constants.
#[derive(Debug, Clone)]
pub struct Composed {
    pub source: String,
    /// (first line, module name) for each part, to name where an error is.
    parts: Vec<(u32, &'static str)>,
}

/// Joins `modules`, after `prelude` (constants the framework computes, such as STACK_SIZE).
pub fn compose(prelude: &str, modules: &[Module]) -> Composed {
    let mut source = String::new();
    let mut parts = Vec::new();
    let mut line = 1;
    for (name, text) in std::iter::once(("prelude", prelude)).chain(modules.iter().map(|m| (m.name, m.source))) {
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
    Composed { source, parts }
}

impl Composed {
    /// "stack.wgsl line 12" for a line of the composed source.
    pub fn locate(&self, line: u32) -> String {
        match self.parts.iter().rev().find(|(first, _)| *first <= line) {
            Some((first, name)) => format!("{name}.wgsl line {}", line - first + 1),
            None => format!("line {line}"),
        }
    }

    /// Parses and validates the shader with naga; no device is needed.
    pub fn validate(&self) -> Result<(naga::Module, naga::valid::ModuleInfo)> {
        let module = naga::front::wgsl::parse_str(&self.source)
            .map_err(|e| self.error("parse", e.location(&self.source), e.emit_to_string(&self.source)))?;
        let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
            .validate(&module)
            .map_err(|e| self.error("validation", e.location(&self.source), e.emit_to_string(&self.source)))?;
        Ok((module, info))
    }

    /// naga's report, headed by where in which module it is.
    fn error(&self, kind: &str, at: Option<naga::SourceLocation>, report: String) -> Error {
        let at = at.map(|l| self.locate(l.line_number)).unwrap_or_default();
        Error::runtime(format!("WGSL {kind} error at {at}: {report}"))
    }
}

/// Whether `modules` walk a ray tree with the stack (stage 10), and so take a depth and a
/// threshold. By name, so that a changed copy of the module (the `ab` bench) counts too.
pub fn uses_stack(modules: &[Module]) -> bool {
    modules.iter().any(|m| m.name == STACK.name)
}
