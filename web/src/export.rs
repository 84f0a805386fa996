//! What the browser pages (`web/pages/`) need from the framework, computed here and nowhere else: for
//! each stage and scene, the shader's modules and prelude exactly as [`generated::shader_source`]
//! composes them, the pipeline constants, the scene uniform's bytes, the texture layers, and
//! where in the uniform the fields that the controls change lie (from naga's layouter, as the
//! layout test reads them). The page only puts these together, as the binary does; Rust does not
//! run in the browser here.

use serde_json::{Value, json};

use raystages::controls::{self, Action, Orbit, Step};
use raystages::error::{Error, Result};
use raystages::scene::Scene;
use raystages::settings::{MAX_DEPTH, Method, RenderOptions};
use raystages::shader::{self, Module};
use raystages::sky::{LABELLED_FACES, Sky};
use raystages::stage::{SceneChoice, Stage};
use raystages::tolerance::Adapter;
use raystages::tracer::{self, Tuning};
use raystages::{add, png};
use raystages::{check, exercise, generated};

mod exercises;
mod placed;

pub use exercises::{course_files, exercise_entry, exercise_files, judge_of};
use placed::{about_centre, placed_objects, placement_of};

/// The uniform's fields that the page's controls write: the camera (drag, scroll, R), the
/// light (the arrow keys), the depth (`[`, `]`) and the threshold.
pub const CONTROLLED: [&str; 4] = [
    "camera.world_from_camera",
    "light.position",
    "params.max_depth",
    "params.threshold",
];

/// One field of the scene uniform: where it is and its WGSL type.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Field {
    pub path: &'static str,
    pub offset: u32,
    pub ty: String,
}

/// The [`CONTROLLED`] fields, laid out by naga from `scene.wgsl`.
pub fn uniform_fields() -> Result<Vec<Field>> {
    let composed = shader::compose(&raystages::generated::wgsl_constants(), &[shader::SCENE]);
    let (module, _) = composed.validate()?;
    let mut layouter = naga::proc::Layouter::default();
    layouter
        .update(module.to_ctx())
        .map_err(|e| Error::runtime(format!("naga could not lay out scene.wgsl: {e}")))?;
    let named = |name: &str| {
        module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some(name))
            .map(|(handle, _)| handle)
            .ok_or_else(|| Error::runtime(format!("scene.wgsl has no struct {name}")))
    };
    let root = named("Scene")?;
    CONTROLLED
        .iter()
        .map(|&path| {
            let (mut ty, mut offset) = (root, 0);
            for part in path.split('.') {
                let naga::TypeInner::Struct { members, .. } = &module.types[ty].inner else {
                    return Err(Error::runtime(format!("{path}: {part} is inside no struct")));
                };
                let member = members
                    .iter()
                    .find(|m| m.name.as_deref() == Some(part))
                    .ok_or_else(|| Error::runtime(format!("{path}: scene.wgsl has no field {part}")))?;
                offset += member.offset;
                ty = member.ty;
            }
            Ok(Field {
                path,
                offset,
                ty: naga::common::wgsl::TypeContext::type_to_string(&module.to_ctx(), ty),
            })
        })
        .collect()
}

/// One file of the site: its path under the site's root, and its bytes.
pub type File = (String, Vec<u8>);

/// The render the page starts with: the lecture's 512 x 512, at the scene's depth, counting rays
/// (the page shows the rays per pixel), on the default workgroups, as the binary renders it.
pub fn page_options(choice: &SceneChoice) -> RenderOptions {
    RenderOptions {
        max_depth: choice.depth,
        ..RenderOptions::default()
    }
}

/// The modules a stage adds to the one before, and those it drops, by name.
pub fn module_change(stage: &[Module], previous: &[Module]) -> (Vec<&'static str>, Vec<&'static str>) {
    let names =
        |list: &[Module], other: &[Module]| list.iter().filter(|m| !other.contains(m)).map(|m| m.name).collect();
    (names(stage, previous), names(previous, stage))
}

/// A stage's data, `data/<stage>/…`: `stage.json` and, for each scene, `<scene>/scene.json`,
/// `<scene>/uniform.bin`, `<scene>/placed.json` ([`placed_objects`]), `<scene>/about_centre.json`
/// ([`about_centre`]) and the layers
/// `<scene>/layer<N>.png` (the labelled sky faces are [`sky_files`]'). `previous` is the stage before
/// (for the module-list change).
pub fn stage_files(stage: &'static Stage, previous: &[Module]) -> Result<Vec<File>> {
    let dir = format!("data/{}", stage.name);
    let (added, removed) = module_change(stage.modules, previous);
    let fields: serde_json::Map<String, Value> = uniform_fields()?
        .into_iter()
        .map(|f| (f.path.to_string(), json!({"offset": f.offset, "type": f.ty})))
        .collect();
    let features = stage.features();
    let keys: Vec<Value> = controls::keys_of(stage).map(|b| json!([b.keys, b.does])).collect();
    let manifest = json!({
        "name": stage.name,
        "title": stage.title,
        "program": stage.program,
        "guide": format!("guide/{}.html", stage.name),
        "modules": stage.modules.iter().map(|m| m.name).collect::<Vec<_>>(),
        "added": added,
        "exercises": stage.exercises.iter().map(|e| exercise_entry(stage.name, e)).collect::<Vec<_>>(),
        "judge": judge_of(),
        "actions": actions_of(stage),
        "removed": removed,
        "has_stack": features.stack,
        "scenes": stage.scenes.iter().map(|s| json!({"name": s.name, "about": s.about})).collect::<Vec<_>>(),
        "fields": fields,
        "uniform_size": std::mem::size_of::<raystages::scene::SceneUniform>(),
        "constants": {"method": Method::Robust.constant().0, "samples": "SAMPLE_GRID", "count_rays": "COUNT_RAYS"},
        "methods": Method::ALL.map(|m| json!({"name": m.name(), "value": m.constant().1})),
        "max_depth": MAX_DEPTH,
        "samples": (0..raystages::settings::MAX_SAMPLES).map(raystages::progressive::offset).map(|(x, y)| [x, y]).collect::<Vec<_>>(),
        "orbit": {
            "near": Orbit::NEAR,
            "radians_per_pixel": controls::RADIANS_PER_PIXEL,
            "pitch_limit": controls::PITCH_LIMIT,
            "zoom_per_line": controls::ZOOM_PER_LINE,
            "pixels_per_line": controls::PIXELS_PER_LINE,
        },
        "keys": keys,
        "pink": tracer::PINK,
        "tile": Tuning::default().tile(),
        "bindings": {
            "output": tracer::binding::OUTPUT,
            "scene": tracer::binding::SCENE,
            "textures": tracer::binding::TEXTURES,
            "sampler": tracer::binding::SAMPLER,
            "ray_counts": tracer::binding::RAY_COUNTS,
        },
    });
    let mut files = vec![(format!("{dir}/stage.json"), pretty(&manifest))];
    for choice in stage.scenes {
        files.extend(scene_files(stage, choice, &format!("{dir}/{}", choice.name))?);
    }
    files.extend(exercise_files(stage)?);
    Ok(files)
}

/// The page's key map, the window's (`controls::action`): by the key's name as the browser gives
/// it ("y", "ArrowLeft"), for the keys `controls::action` knows on this stage, the action's name
/// and what it moves by.
pub fn actions_of(stage: &Stage) -> Value {
    actions(stage.features().stack, stage.has_sky())
}

/// [`actions_of`] for a stage with a stack or not, and a sky or not.
fn actions(stack: bool, sky: bool) -> Value {
    let named = ["Escape", "ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown"].map(String::from);
    let printable = (0x21u8..0x7f).map(|c| (c as char).to_string());
    let actions: serde_json::Map<String, Value> = named
        .into_iter()
        .chain(printable)
        .filter_map(|key| {
            let action = action_json(controls::action(&key, stack, sky)?);
            Some((key, action))
        })
        .collect();
    Value::Object(actions)
}

/// One action for the page: `{"name": "Place", "slider": "far", "by": 1}` and the like. A step
/// of F, N, + or - is one stop of a slider (a test holds it to `Step::apply`).
fn action_json(action: Action) -> Value {
    let name = format!("{action:?}");
    let name = name.split('(').next().unwrap_or_default();
    match action {
        Action::MoveLight(by) => json!({"name": name, "by": by.to_array()}),
        Action::Depth(by) => json!({"name": name, "by": by}),
        Action::Place(step) => {
            let (slider, by) = match step {
                Step::Farther => ("far", 1),
                Step::Nearer => ("far", -1),
                Step::Bigger => ("scale", 1),
                Step::Smaller => ("scale", -1),
            };
            json!({"name": name, "slider": slider, "by": by})
        }
        _ => json!({"name": name}),
    }
}

/// One scene's files, under `dir`.
fn scene_files(stage: &Stage, choice: &SceneChoice, dir: &str) -> Result<Vec<File>> {
    let (scene, layers) = choice.load(None)?;
    let options = page_options(choice);
    let features = stage.features();
    let layers = tracer::padded_layers(&layers);
    let constants: serde_json::Map<String, Value> =
        tracer::pipeline_constants(stage.modules, &scene, Tuning::default(), &options)
            .into_iter()
            .map(|(name, value)| (name.to_string(), json!(value)))
            .collect();
    let stack_sizes: Vec<u32> = (0..=MAX_DEPTH)
        .map(|depth| generated::stack_size(features, &scene, depth))
        .collect();
    let stacks: serde_json::Map<String, Value> = stack_sizes
        .iter()
        .map(|&size| (size.to_string(), json!(generated::stack_prelude(stage.modules, size))))
        .collect();
    let uniform = tracer::uniform(&scene, &options, 0);
    let manifest = json!({
        "name": choice.name,
        "about": choice.about,
        "width": options.width,
        "height": options.height,
        "depth": options.max_depth,
        "threshold": options.threshold,
        "prelude": generated::scene_prelude(stage.modules, &scene, Tuning::default().rows_per_invocation),
        "stack_sizes": stack_sizes,
        "guard_limits": (0..=MAX_DEPTH).map(|depth| exercise::guard::limit(scene.branching(), depth)).collect::<Vec<_>>(),
        "stacks": stacks,
        "constants": constants,
        "uniform": "uniform.bin",
        "layers": (0..layers.len()).map(|i| format!("layer{i}.png")).collect::<Vec<_>>(),
        "layer_size": layers[0].dimensions(),
        "orbit": orbit_of(&scene),
        "check": check_of(stage, choice.name),
        "placement": placement_of(&scene),
        "sky": sky_of(&scene),
    });
    let mut files = vec![
        (format!("{dir}/scene.json"), pretty(&manifest)),
        (format!("{dir}/uniform.bin"), bytemuck::bytes_of(&uniform).to_vec()),
        (format!("{dir}/placed.json"), pretty(&placed_objects(&scene))),
        (format!("{dir}/about_centre.json"), pretty(&about_centre(&scene))),
    ];
    for (i, layer) in layers.iter().enumerate() {
        files.push((format!("{dir}/layer{i}.png"), png::encode(layer)));
    }
    Ok(files)
}

/// What the page's check compares with (`raystages::check`): the snapshot, as the site serves
/// it, and the tolerance on SwiftShader and elsewhere, each with the channel difference past
/// which a pixel counts as differing.
fn check_of(stage: &Stage, scene: &str) -> Value {
    let name = check::snapshot_name(stage, scene);
    let tolerance = |t: Option<raystages::tolerance::Tolerance>| {
        t.map(|t| {
            let limit = raystages::tolerance::channel_limit(Some(t));
            json!({"pixels": t.pixels, "channel": t.channel, "limit": limit, "measured_on": t.measured_on})
        })
    };
    json!({
        "snapshot": format!("snapshots/{name}.snap.png"),
        "far_off": raystages::tolerance::FAR_OFF,
        "swiftshader": tolerance(raystages::tolerance::tolerance(Adapter::SwiftShader, &name)),
        "other": tolerance(raystages::tolerance::tolerance(Adapter::Other, &name)),
    })
}

/// Where the labelled sky faces lie in the site: one copy, which every page with a sky loads.
const LABELLED_DIR: &str = "data/sky";

/// The labelled sky faces, `data/sky/<face>.png`, for the page's L: one copy for every page.
pub fn sky_files() -> Result<Vec<File>> {
    let layers = raystages::assets::load_layers(&LABELLED_FACES, None)?;
    Ok(LABELLED_FACES
        .iter()
        .zip(&layers)
        .map(|(name, layer)| (format!("{LABELLED_DIR}/{name}"), png::encode(layer)))
        .collect())
}

/// What the page's L needs where the scene has a sky box's faces: the layers they fill, and
/// the files of each set of faces (the scene's own layers for the sea).
fn sky_of(scene: &Scene) -> Value {
    if !scene.has_sky() {
        return Value::Null;
    }
    let labelled = scene.clone().with_sky(Sky::Labelled);
    let layers: Vec<usize> = (0..scene.textures.len())
        .filter(|&i| scene.textures[i] != labelled.textures[i])
        .collect();
    json!({
        "layers": layers,
        "sea": layers.iter().map(|i| format!("layer{i}.png")).collect::<Vec<_>>(),
        "labelled": layers.iter().map(|&i| format!("{LABELLED_DIR}/{}", labelled.textures[i])).collect::<Vec<_>>(),
    })
}

/// The prelude of a composed shader: its text before the first module.
fn prelude(source: &str) -> &str {
    let body = source.strip_prefix("// ---- prelude.wgsl ----\n").unwrap_or(source);
    body.find("// ---- ").map_or(body, |end| &body[..end])
}

/// The window's orbit for `scene`: its distance, and how far out it may zoom.
pub fn orbit_of(scene: &Scene) -> Value {
    let orbit = Orbit::for_scene(scene);
    json!({"distance": orbit.distance, "far": orbit.far})
}

/// Stage 1's data, `data/stage1/stage.json`: its shader, the lecture's arrays and the grid.
pub fn add_files(modules: &[Module]) -> Result<Vec<File>> {
    let source = add::shader_source(modules);
    let n = add::LECTURE_LHS.len() as u64;
    let manifest = json!({
        "name": "stage1",
        "title": add::TITLE,
        "program": add::PROGRAM,
        "guide": "guide/stage1.html",
        "modules": modules.iter().map(|m| m.name).collect::<Vec<_>>(),
        "prelude": prelude(&source.source),
        "lhs": add::LECTURE_LHS,
        "rhs": add::LECTURE_RHS,
        "grid": add::grid(n, add::WORKGROUP, 65_535),
        "exercises": raystages::stages::stage1::EXERCISES.iter().map(|e| exercise_entry("stage1", e)).collect::<Vec<_>>(),
        "judge": judge_of(),
        "actions": actions(false, false),
        "workgroup": add::WORKGROUP,
    });
    Ok(vec![("data/stage1/stage.json".to_string(), pretty(&manifest))])
}

/// Every module's source, `shaders/<name>.wgsl`, as built into the binaries.
pub fn shader_files() -> Vec<File> {
    shader::ALL
        .iter()
        .map(|m| (format!("shaders/{}.wgsl", m.name), m.source.as_bytes().to_vec()))
        .collect()
}

fn pretty(value: &Value) -> Vec<u8> {
    let mut text = serde_json::to_vec_pretty(value).expect("JSON of plain values");
    text.push(b'\n');
    text
}
