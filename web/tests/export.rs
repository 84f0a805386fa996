//! What `web` exports for the browser is what the binaries trace: for every stage and scene, the
//! prelude and modules compose the binary's WGSL at every depth, the uniform's bytes are those
//! the GPU held for the binary's render, the texture layers are the scene's, and the fields the
//! controls write lie where Rust puts them.

mod common;

use common::RAY_STAGES;
use raystages::scene::{Camera, Light, RenderParams, SceneUniform};
use raystages::{generated, shader, tracer};
use raystages_web as export;

/// A file of `files` by path.
fn file<'a>(files: &'a [export::File], path: &str) -> &'a [u8] {
    &files
        .iter()
        .find(|(p, _)| p == path)
        .unwrap_or_else(|| panic!("no {path} in the export"))
        .1
}

fn json(files: &[export::File], path: &str) -> serde_json::Value {
    serde_json::from_slice(file(files, path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn the_export_is_what_the_binaries_trace() {
    let gpu = common::gpu();
    let mut previous: &[shader::Module] = &[];
    for stage in RAY_STAGES {
        let files = export::stage_files(stage, previous).unwrap_or_else(|e| panic!("{e}"));
        let manifest = json(&files, &format!("data/{}/stage.json", stage.name));
        let modules: Vec<&str> = stage.modules.iter().map(|m| m.name).collect();
        assert_eq!(manifest["modules"], serde_json::json!(modules), "{}", stage.name);
        for choice in stage.scenes {
            let dir = format!("data/{}/{}", stage.name, choice.name);
            let scene_manifest = json(&files, &format!("{dir}/scene.json"));
            let mut tracer = common::tracer(stage, choice.name);
            let options = export::page_options(choice);
            tracer.render(gpu, &options).unwrap_or_else(|e| panic!("{e}"));
            let traced = tracer.uniform_bytes(gpu).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(
                file(&files, &format!("{dir}/uniform.bin")),
                traced.as_slice(),
                "{dir}: the uniform"
            );

            // The prelude and the modules, at every depth the page can ask for.
            let prelude = scene_manifest["prelude"].as_str().expect("a prelude");
            let sizes = scene_manifest["stack_sizes"].as_array().expect("stack sizes");
            for (depth, size) in sizes.iter().enumerate().skip(1) {
                let deep = raystages::RenderOptions {
                    max_depth: depth as u32,
                    ..options
                };
                let stack = generated::stack_size(tracer.features(), tracer.scene(), deep.max_depth);
                assert_eq!(size.as_u64(), Some(u64::from(stack)), "{dir} depth {depth}");
                // The page's composition, as app.js makes it, is the tracer's shader.
                let stack_part = scene_manifest["stacks"][stack.to_string()]
                    .as_str()
                    .expect("a stack part");
                let whole = format!("{prelude}{stack_part}");
                let composed = shader::compose_texts(&whole, stage.modules.iter().map(|m| (m.name, m.source)));
                assert_eq!(
                    composed.source,
                    generated::shader_source(stage.modules, tracer.scene(), stack).source,
                    "{dir} depth {depth}: the WGSL"
                );
            }

            // The layers, as the scene's images padded for the tracer.
            let (_, layers) = choice.load(None).unwrap_or_else(|e| panic!("{e}"));
            let padded = tracer::padded_layers(&layers);
            assert_eq!(padded.len(), tracer::texture_layers(layers.len()));
            for (i, layer) in padded.iter().enumerate() {
                let png = image::load_from_memory(file(&files, &format!("{dir}/layer{i}.png")))
                    .expect("a PNG")
                    .into_rgba8();
                assert!(png == *layer, "{dir}: layer {i}");
            }
        }
        previous = stage.modules;
    }
}

#[test]
fn the_fields_lie_where_rust_puts_them() {
    let fields = export::uniform_fields().unwrap_or_else(|e| panic!("{e}"));
    let at = |path: &str| {
        fields
            .iter()
            .find(|f| f.path == path)
            .unwrap_or_else(|| panic!("no field {path}"))
            .offset as usize
    };
    use std::mem::offset_of;
    assert_eq!(
        at("camera.world_from_camera"),
        offset_of!(SceneUniform, camera) + offset_of!(Camera, world_from_camera)
    );
    assert_eq!(
        at("light.position"),
        offset_of!(SceneUniform, light) + offset_of!(Light, position)
    );
    assert_eq!(
        at("params.max_depth"),
        offset_of!(SceneUniform, params) + offset_of!(RenderParams, max_depth)
    );
    assert_eq!(
        at("params.threshold"),
        offset_of!(SceneUniform, params) + offset_of!(RenderParams, threshold)
    );
    let types: Vec<&str> = fields.iter().map(|f| f.ty.as_str()).collect();
    assert_eq!(types, ["mat4x4<f32>", "vec3<f32>", "u32", "f32"]);
}

/// The site's stage 1 data is the binary's shader and the lecture's arrays.
#[test]
fn stage1_export_is_the_binary_s() {
    let files = export::add_files(common::stages::stage1::MODULES).unwrap_or_else(|e| panic!("{e}"));
    let manifest = json(&files, "data/stage1/stage.json");
    let prelude = manifest["prelude"].as_str().expect("a prelude");
    let composed = shader::compose_texts(
        prelude,
        common::stages::stage1::MODULES.iter().map(|m| (m.name, m.source)),
    );
    assert_eq!(
        composed.source,
        raystages::add::shader_source(common::stages::stage1::MODULES).source
    );
    assert_eq!(manifest["lhs"], serde_json::json!(raystages::add::LECTURE_LHS));
    assert_eq!(manifest["rhs"], serde_json::json!(raystages::add::LECTURE_RHS));
}
