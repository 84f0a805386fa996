//! Shader checks that need no device: every stage's composed shader validates with naga, the
//! Rust mirror of the scene uniform has exactly WGSL's layout, the bindings and workgroup sizes
//! that Rust names are the WGSL's, and each module fills the slot it declares.

mod common;

use common::{RAY_STAGES, stages};
use naga::proc::Layouter;
use raystages::scene::{Camera, Light, Material, OrientedBox, Plane, RenderParams, Room, SceneUniform, Sphere};
use raystages::shader;

#[test]
fn every_stage_validates() {
    for stage in RAY_STAGES {
        for choice in stage.scenes {
            let scene = (choice.build)();
            for depth in [1, 4, 14, 64] {
                let stack = raystages::generated::stack_size(stage.features(), &scene, depth);
                let composed = raystages::generated::shader_source(stage.modules, &scene, stack);
                if let Err(e) = composed.validate() {
                    panic!("{} {} (stack {stack}): {e}", stage.name, choice.name);
                }
            }
        }
    }
    raystages::add::shader_source(&[shader::ADD])
        .validate()
        .expect("stage 1's shader");
    shader::compose("", &[shader::DISPLAY])
        .validate()
        .expect("the window's shader");
}

#[test]
fn every_module_is_used() {
    let mut used: Vec<&str> = RAY_STAGES
        .iter()
        .flat_map(|s| s.modules.iter().map(|m| m.name))
        .collect();
    used.extend(["add", "display", "probe", "probe_float", "object_id"]);
    for module in shader::ALL {
        assert!(used.contains(&module.name), "{}.wgsl is in no stage", module.name);
    }
    let files = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/shaders")).expect("shaders/");
    // shaders/exercises/ holds the exercises' starting points (`raystages::exercise`).
    for file in files
        .map(|f| f.expect("a file"))
        .filter(|f| f.file_name() != "exercises")
    {
        let name = file.file_name().to_string_lossy().trim_end_matches(".wgsl").to_string();
        assert!(
            shader::ALL.iter().any(|m| m.name == name),
            "shaders/{name}.wgsl is not in shader::ALL"
        );
    }
}

/// A mistake is reported at its module and line, not at a line of the joined text.
#[test]
fn errors_name_the_module_and_line() {
    const BROKEN: shader::Module = shader::Module {
        name: "broken",
        source: "fn f() -> f32 {\n    return undefined_thing;\n}\n",
        role: shader::Role::Entry,
    };
    let err = shader::compose(&raystages::generated::wgsl_constants(), &[shader::SCENE, BROKEN])
        .validate()
        .unwrap_err()
        .to_string();
    assert!(err.contains("broken.wgsl line 2"), "{err}");
}

/// Each stage is the one before it with one module added or replaced (stage 3 also adds the
/// light test and the shade that multiplies by its lighting; stage 7 the two new shapes, and the
/// shade that leaves the sky box unlit in place of the lit one).
#[test]
fn each_stage_changes_little() {
    for pair in RAY_STAGES.windows(2) {
        let (before, after) = (pair[0].modules, pair[1].modules);
        let added = after.iter().filter(|m| !before.contains(m)).count();
        let removed = before.iter().filter(|m| !after.contains(m)).count();
        let (allowed, allowed_removed) = match pair[1].name {
            "stage7" => (4, 2),
            "stage3" => (3, 1),
            _ => (1, 1),
        };
        assert!(
            added <= allowed && removed <= allowed_removed,
            "{} -> {}: +{added} -{removed}",
            pair[0].name,
            pair[1].name
        );
    }
}

/// (name, offset) of each field as Rust lays it out.
macro_rules! rust_layout {
    ($ty:ty { $($field:ident),* $(,)? }) => {
        (stringify!($ty), std::mem::size_of::<$ty>(), vec![$((stringify!($field), std::mem::offset_of!($ty, $field))),*])
    };
}

#[test]
fn the_uniform_matches_wgsl_layout() {
    let composed = shader::compose(&raystages::generated::wgsl_constants(), &[shader::SCENE]);
    let (module, _) = composed.validate().expect("scene.wgsl validates");
    let mut layouter = Layouter::default();
    layouter.update(module.to_ctx()).expect("layouts");
    let rust = [
        rust_layout!(Camera { world_from_camera }),
        rust_layout!(Light {
            position,
            ambient,
            diffuse,
            specular,
            global_ambient,
            _pad
        }),
        rust_layout!(Material {
            color,
            texture,
            ambient,
            diffuse,
            specular,
            shininess,
            base,
            reflect,
            refract,
            ior_ratio,
            pattern,
            unlit,
            _pad
        }),
        rust_layout!(Sphere {
            center,
            radius,
            material,
            _pad
        }),
        rust_layout!(OrientedBox {
            world_from_box,
            box_from_world,
            mins,
            material,
            maxs,
            _pad
        }),
        rust_layout!(Plane {
            world_from_plane,
            plane_from_world,
            width,
            depth,
            material,
            _pad
        }),
        rust_layout!(Room {
            mins,
            material,
            maxs,
            _pad
        }),
        rust_layout!(RenderParams {
            max_depth,
            threshold,
            seed,
            first_row
        }),
        rust_layout!(SceneUniform { camera, light, params }),
    ];
    for (name, size, fields) in rust {
        let wgsl_name = if name == "SceneUniform" { "Scene" } else { name };
        let (handle, ty) = module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some(wgsl_name))
            .unwrap_or_else(|| panic!("scene.wgsl has no struct {wgsl_name}"));
        let naga::TypeInner::Struct { members, span } = &ty.inner else {
            panic!("{wgsl_name} is not a struct")
        };
        assert_eq!(size as u32, *span, "{name}: size");
        assert_eq!(layouter[handle].size, *span, "{name}: naga's size");
        // Rust pads with arrays where WGSL has several scalar fields: match offsets in order,
        // a Rust `_pad` array standing for the WGSL `_pad*` fields it covers.
        let wgsl: Vec<(&str, u32)> = members
            .iter()
            .map(|m| (m.name.as_deref().unwrap_or(""), m.offset))
            .filter(|(n, _)| !n.starts_with("_pad") || n.len() == 4 || n.ends_with('0'))
            .collect();
        let rust: Vec<(&str, u32)> = fields.iter().map(|(n, o)| (*n, *o as u32)).collect();
        let names = |v: &[(&str, u32)]| {
            v.iter()
                .map(|(n, o)| (n.trim_end_matches('0').to_string(), *o))
                .collect::<Vec<_>>()
        };
        assert_eq!(names(&rust), names(&wgsl), "{name}: fields and offsets");
    }
}

/// The objects in the prelude are the scene's bit for bit: naga reads each constant back from the
/// composed shader, and every word of it (floats as their bits, the padding too) equals the
/// Rust struct's, for every stage and scene. So the literals round-trip exactly, and the
/// constructors' arguments come in the structs' field order.
#[test]
fn the_prelude_holds_the_scene_exactly() {
    fn words(module: &naga::Module, e: naga::Handle<naga::Expression>, out: &mut Vec<u32>) {
        match &module.global_expressions[e] {
            naga::Expression::Compose { components, .. } => {
                for &c in components {
                    words(module, c, out);
                }
            }
            naga::Expression::Literal(naga::Literal::F32(x)) => out.push(x.to_bits()),
            naga::Expression::Literal(naga::Literal::U32(x)) => out.push(*x),
            naga::Expression::Literal(naga::Literal::I32(x)) => out.push(*x as u32),
            naga::Expression::Literal(naga::Literal::Bool(x)) => out.push(u32::from(*x)),
            other => panic!("a constant that is not a literal: {other:?}"),
        }
    }
    for stage in RAY_STAGES {
        for choice in stage.scenes {
            let scene = (choice.build)();
            let (module, _) = raystages::generated::shader_source(stage.modules, &scene, 1)
                .validate()
                .unwrap_or_else(|e| panic!("{}: {e}", stage.name));
            let constant = |name: &str| {
                let (_, c) = module
                    .constants
                    .iter()
                    .find(|(_, c)| c.name.as_deref() == Some(name))
                    .unwrap_or_else(|| panic!("{}: no constant {name}", stage.name));
                let mut out = Vec::new();
                words(&module, c.init, &mut out);
                out
            };
            let rust = |bytes: &[u8]| bytemuck::cast_slice::<u8, u32>(bytes).to_vec();
            let what = format!("{} {}", stage.name, choice.name);
            let counts = scene.counts();
            assert_eq!(constant("SPHERES"), [counts.spheres], "{what}");
            assert_eq!(constant("BOXES"), [counts.boxes], "{what}");
            assert_eq!(constant("PLANES"), [counts.planes], "{what}");
            assert_eq!(constant("ROOM"), [u32::from(counts.room)], "{what}");
            if !scene.spheres.is_empty() {
                assert_eq!(
                    constant("spheres"),
                    rust(bytemuck::cast_slice(&scene.spheres)),
                    "{what}"
                );
            }
            if !scene.boxes.is_empty() {
                assert_eq!(constant("boxes"), rust(bytemuck::cast_slice(&scene.boxes)), "{what}");
            }
            if !scene.planes.is_empty() {
                assert_eq!(constant("planes"), rust(bytemuck::cast_slice(&scene.planes)), "{what}");
            }
            if let Some(room) = &scene.room {
                assert_eq!(constant("room"), rust(bytemuck::bytes_of(room)), "{what}");
            }
            // Every capacity's entry, the scene's materials and zeros past them.
            let mut materials = [<Material as bytemuck::Zeroable>::zeroed(); raystages::scene::MAX_MATERIALS];
            materials[..scene.materials.len()].copy_from_slice(&scene.materials);
            assert_eq!(constant("MATERIALS"), [scene.materials.len() as u32], "{what}");
            assert_eq!(constant("materials"), rust(bytemuck::cast_slice(&materials)), "{what}");
        }
    }
}

/// The resources' `@binding`s in the tracer's shader are `tracer::binding`'s, and stage 1's
/// workgroup is `add::WORKGROUP`: both sides of each pair are read, not typed twice.
#[test]
fn bindings_and_workgroups_match_rust() {
    use raystages::tracer::binding;
    let stage = &stages::stage10::STAGE;
    let (module, _) = raystages::generated::shader_source(stage.modules, &(stage.scenes[0].build)(), 1)
        .validate()
        .expect("stage 10 validates");
    let bound = |name: &str| {
        module
            .global_variables
            .iter()
            .find(|(_, v)| v.name.as_deref() == Some(name))
            .and_then(|(_, v)| v.binding.as_ref())
            .map(|b| (b.group, b.binding))
            .unwrap_or_else(|| panic!("stage 10's shader binds no {name}"))
    };
    for (name, expected) in [
        ("output", binding::OUTPUT),
        ("scene", binding::SCENE),
        ("textures", binding::TEXTURES),
        ("linear_repeat", binding::SAMPLER),
        ("ray_counts", binding::RAY_COUNTS),
    ] {
        assert_eq!(bound(name), (0, expected), "{name}");
    }
    let (add, _) = raystages::add::shader_source(&[shader::ADD])
        .validate()
        .expect("stage 1 validates");
    let main = add
        .entry_points
        .iter()
        .find(|e| e.name == "main")
        .expect("add.wgsl has main");
    assert_eq!(main.workgroup_size, [raystages::add::WORKGROUP, 1, 1]);
}

/// A module that declares a slot defines that slot's function, and no stage fills a slot twice.
#[test]
fn modules_fill_the_slots_they_declare() {
    for module in shader::ALL {
        if let Some(slot) = module.role.slot() {
            assert!(
                module.source.contains(&format!("fn {slot}(")),
                "{}.wgsl declares it fills `{slot}` but does not define it",
                module.name
            );
        }
    }
    for stage in RAY_STAGES {
        let slots: Vec<&str> = stage.modules.iter().filter_map(|m| m.role.slot()).collect();
        for slot in &slots {
            assert_eq!(
                slots.iter().filter(|s| *s == slot).count(),
                1,
                "{} fills `{slot}` twice",
                stage.name
            );
        }
        // The knobs follow from the roles: a stack brings a depth, textures bring --texture.
        let features = stage.features();
        assert_eq!(features.stack, stage.modules.contains(&shader::STACK), "{}", stage.name);
        assert_eq!(
            features.textures,
            stage.modules.contains(&shader::TEXTURE),
            "{}",
            stage.name
        );
    }
}
