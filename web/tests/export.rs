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
            let limits = scene_manifest["guard_limits"].as_array().expect("the guard's limits");
            for (depth, limit) in limits.iter().enumerate() {
                let expected = raystages::exercise::guard::limit(tracer.scene().branching(), depth as u32);
                assert_eq!(
                    limit.as_u64(),
                    Some(u64::from(expected)),
                    "{dir} depth {depth}: the guard's limit"
                );
            }
            for (depth, size) in sizes.iter().enumerate().skip(1) {
                let deep = raystages::RenderOptions {
                    max_depth: depth as u32,
                    ..options
                };
                let stack = generated::stack_size(tracer.features(), tracer.scene(), deep.max_depth);
                assert_eq!(size.as_u64(), Some(u64::from(stack)), "{dir} depth {depth}");
                // The page's composition, as main.js makes it, is the tracer's shader.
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

/// Every file of the site's data, every stage's and the sky's, by path.
fn all_files() -> Vec<export::File> {
    let mut files = export::sky_files().unwrap_or_else(|e| panic!("{e}"));
    let mut previous: &[shader::Module] = &[];
    for stage in RAY_STAGES {
        files.extend(export::stage_files(stage, previous).unwrap_or_else(|e| panic!("{e}")));
        previous = stage.modules;
    }
    files.extend(export::course_files().unwrap_or_else(|e| panic!("{e}")));
    files
}

/// What the page's check traces is what the judge traces: for every exercise and setup, the
/// exported prelude and the traced stage's modules compose the tracer's WGSL for the setup's
/// scene and depth, the uniform's bytes, pipeline constants, size and loop guard's limit are
/// the tracer's and the guard's, the layer files are the setup's images as the tracer pads
/// them, and the object names are the where-line's.
#[test]
fn the_exercises_export_is_what_the_judge_traces() {
    use raystages::exercise::{Checked, guard, judge, where_line};
    use raystages::scene::OBJECT_ROOM;
    let files = all_files();
    let mut decoded = std::collections::HashMap::new();
    for stage in RAY_STAGES {
        let manifest = json(&files, &format!("data/{}/stage.json", stage.name));
        let listed = manifest["exercises"].as_array().expect("a list of exercises");
        assert_eq!(listed.len(), stage.exercises.len(), "{}", stage.name);
        assert_eq!(manifest["judge"]["closeness"]["channel"], judge::CLOSENESS.channel);
        assert_eq!(manifest["judge"]["closeness"]["pixels"], judge::CLOSENESS.pixels);
        assert_eq!(manifest["judge"]["overrun"], guard::OVERRUN);
        for (entry, exercise) in listed.iter().zip(stage.exercises) {
            let what = format!("{} {}", stage.name, exercise.name);
            assert_eq!(entry["name"], exercise.name, "{what}");
            assert_eq!(entry["module"], exercise.module, "{what}");
            assert_eq!(entry["start"], exercise.starting_point(), "{what}");
            assert_eq!(entry["functions"], serde_json::json!(exercise.functions()), "{what}");
            assert_eq!(entry["hints"], serde_json::json!(exercise.hints()), "{what}");
            let Checked::Images(setups) = exercise.checked else {
                panic!("{what}: a ray stage's exercise checks images")
            };
            let exported = json(&files, entry["setups"].as_str().expect("a path"));
            let exported = exported["setups"].as_array().expect("setups");
            assert_eq!(exported.len(), setups.len(), "{what}");
            for (e, setup) in exported.iter().zip(setups) {
                let what = format!("{what}, {}", setup.name);
                let traced = setup.stage(stage).unwrap_or_else(|err| panic!("{err}"));
                let (placed, layers, options) = setup.load(traced).unwrap_or_else(|err| panic!("{what}: {err}"));
                // The scene as the judge's tracer traces it (the robust method's about its centre).
                let scene = setup.tuning().scene_for(&placed, options.method).into_owned();
                assert_eq!(e["name"], setup.name);
                assert_eq!(e["stage"], traced.name, "{what}");
                let modules: Vec<&str> = traced.modules.iter().map(|m| m.name).collect();
                assert_eq!(e["modules"], serde_json::json!(modules), "{what}");
                let stack = generated::stack_size(traced.features(), &scene, options.max_depth);
                let prelude = e["prelude"].as_str().expect("a prelude");
                let composed = shader::compose_texts(prelude, traced.modules.iter().map(|m| (m.name, m.source)));
                assert_eq!(
                    composed.source,
                    generated::shader_source(traced.modules, &scene, stack).source,
                    "{what}: the WGSL"
                );
                // The object-id image's shader, as the judge makes it, is valid.
                let objects = shader::compose_texts(
                    prelude,
                    traced.modules.iter().map(|m| {
                        let text = if *m == shader::MAIN {
                            shader::OBJECT_ID.source
                        } else {
                            m.source
                        };
                        (m.name, text)
                    }),
                );
                objects
                    .check_one_line()
                    .unwrap_or_else(|err| panic!("{what}: the object ids: {err}"));
                let uniform: Vec<u8> = serde_json::from_value(e["uniform"].clone()).expect("bytes");
                assert_eq!(
                    uniform,
                    bytemuck::bytes_of(&tracer::uniform(&scene, &options, 0)),
                    "{what}: the uniform"
                );
                let constants: serde_json::Map<String, serde_json::Value> =
                    tracer::pipeline_constants(traced.modules, &scene, tracer::Tuning::default(), &options)
                        .into_iter()
                        .map(|(name, value)| (name.to_string(), serde_json::json!(value)))
                        .collect();
                assert_eq!(e["constants"], serde_json::Value::Object(constants), "{what}");
                assert_eq!(e["size"], options.width, "{what}");
                assert_eq!(e["tile"], serde_json::json!(tracer::Tuning::default().tile()), "{what}");
                assert_eq!(e["limit"], guard::limit(scene.branching(), options.max_depth), "{what}");
                let padded = tracer::padded_layers(&layers);
                let paths = e["layers"].as_array().expect("layers");
                assert_eq!(paths.len(), padded.len(), "{what}: the layers");
                assert_eq!(e["layer_size"], padded[0].width(), "{what}");
                for (path, layer) in paths.iter().zip(&padded) {
                    let path = path.as_str().expect("a path");
                    let png = decoded
                        .entry(path.to_string())
                        .or_insert_with(|| image::load_from_memory(file(&files, path)).expect("a PNG").into_rgba8());
                    assert!(*png == *layer, "{what}: {path}");
                }
                // The names: an object's whatever its face, the sky box's by its face.
                let names = &e["objects"];
                for object in -1..OBJECT_ROOM {
                    let name = where_line::object_name(&scene, object, 0);
                    assert_eq!(names["objects"][(object + 1) as usize], name, "{what}: object {object}");
                    assert_eq!(where_line::object_name(&scene, object, 3), name, "{what}: a face");
                }
                for face in 0..8 {
                    let name = where_line::object_name(&scene, OBJECT_ROOM, face);
                    let listed = names["room"].get(face as usize).unwrap_or(&names["room_other"]);
                    assert_eq!(*listed, name, "{what}: face {face}");
                    assert_eq!(where_line::object_name(&scene, OBJECT_ROOM + 3, face), name);
                }
            }
        }
    }
    // The course's order is exercise::all()'s, each with its stage's page.
    let course = json(&files, "data/course.json");
    let lessons: Vec<(String, String)> = raystages::exercise::all()
        .iter()
        .map(|l| (l.stage.to_string(), l.exercise.name.to_string()))
        .collect();
    let listed: Vec<(String, String)> = course["lessons"]
        .as_array()
        .expect("lessons")
        .iter()
        .map(|l| {
            (
                l["stage"].as_str().expect("a stage").into(),
                l["name"].as_str().expect("a name").into(),
            )
        })
        .collect();
    assert_eq!(listed, lessons);
    // Stage 1's exercises are its page's.
    let stage1 = export::add_files(common::stages::stage1::MODULES).unwrap_or_else(|e| panic!("{e}"));
    let manifest = json(&stage1, "data/stage1/stage.json");
    let names: Vec<&str> = common::stages::stage1::EXERCISES.iter().map(|e| e.name).collect();
    let listed: Vec<&str> = manifest["exercises"]
        .as_array()
        .expect("exercises")
        .iter()
        .map(|e| e["name"].as_str().expect("a name"))
        .collect();
    assert_eq!(listed, names);
}

/// The page's keys are the window's: each key the export maps asks for what
/// `controls::action` says, and moves by what it says; a step of F, N, + or - moves one slider
/// one stop, to where `Step::apply` puts the scene from every pair of stops.
#[test]
fn the_page_s_keys_are_the_window_s() {
    use raystages::controls::Action;
    use raystages::placement::{Placement, far_stops, scale_stops};
    let (far, scale) = (far_stops(), scale_stops());
    for stage in RAY_STAGES {
        let actions = export::actions_of(stage);
        let map = actions.as_object().expect("a map");
        assert!(!map.is_empty());
        let (stack, sky) = (stage.features().stack, stage.has_sky());
        for (key, exported) in map {
            let action = raystages::controls::action(key, stack, sky).expect("an action");
            let name = format!("{action:?}");
            assert_eq!(exported["name"], name.split('(').next().expect("a name"), "{key}");
            match action {
                Action::MoveLight(by) => assert_eq!(exported["by"], serde_json::json!(by.to_array()), "{key}"),
                Action::Depth(by) => assert_eq!(exported["by"], by, "{key}"),
                Action::Place(step) => {
                    let by = exported["by"].as_i64().expect("a step");
                    let moved =
                        |at: usize, stops: &[f64]| stops[(at as i64 + by).clamp(0, stops.len() as i64 - 1) as usize];
                    for (i, j) in (0..far.len()).flat_map(|i| (0..scale.len()).map(move |j| (i, j))) {
                        let to = match exported["slider"].as_str() {
                            Some("far") => Placement {
                                far: moved(i, &far),
                                scale: scale[j],
                            },
                            Some("scale") => Placement {
                                far: far[i],
                                scale: moved(j, &scale),
                            },
                            other => panic!("{key}: no slider {other:?}"),
                        };
                        let from = Placement {
                            far: far[i],
                            scale: scale[j],
                        };
                        assert_eq!(step.apply(from), to, "{key} from stops {i}, {j}");
                    }
                }
                _ => {}
            }
        }
        for key in ["y", "Y", "h", "H"] {
            if let Some(action) = raystages::controls::action(key, stack, sky) {
                let name = format!("{action:?}");
                assert_eq!(map[key]["name"], name.split('(').next().expect("a name"), "{key}");
            }
        }
    }
}

/// The page's check reads the tolerance table (`raystages::tolerance`): on SwiftShader its row,
/// elsewhere the rule for an adapter not measured, each counting a pixel past its channel limit.
#[test]
fn the_page_s_tolerances_are_the_table_s() {
    use raystages::tolerance::{Adapter, FAR_OFF, channel_limit, tolerance};
    for stage in RAY_STAGES {
        let files = export::stage_files(stage, &[]).unwrap_or_else(|e| panic!("{e}"));
        for choice in stage.scenes {
            let name = raystages::check::snapshot_name(stage, choice.name);
            let exported = &json(&files, &format!("data/{}/{}/scene.json", stage.name, choice.name))["check"];
            assert_eq!(exported["snapshot"], format!("snapshots/{name}.snap.png"));
            assert_eq!(exported["far_off"], FAR_OFF);
            let row = |adapter| tolerance(adapter, &name).unwrap_or_else(|| panic!("{name}: no tolerance"));
            for (t, exported) in [
                (row(Adapter::SwiftShader), &exported["swiftshader"]),
                (row(Adapter::Other), &exported["other"]),
            ] {
                assert_eq!(exported["pixels"], t.pixels, "{name}");
                assert_eq!(exported["channel"], t.channel, "{name}");
                assert_eq!(exported["limit"], channel_limit(Some(t)), "{name}");
                assert_eq!(exported["measured_on"], t.measured_on, "{name}");
            }
        }
    }
}
