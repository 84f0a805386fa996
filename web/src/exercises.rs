//! What the page's check of an exercise needs (`raystages::exercise`): each exercise of a stage,
//! and for each of its setups everything to trace it as the judge does, the learner's module and
//! the course's side by side: the stage whose modules it traces, the prelude for the setup's
//! scene and depth, the uniform's bytes, the texture layers (the scenes' own files where they
//! are the same images), the pipeline constants, the size, the loop guard's limit and the names
//! of the objects the object-id image tells apart. `data/course.json` lists every exercise of
//! the course in order, for the index and the link to the next.

use serde_json::{Value, json};

use raystages::error::{Error, Result};
use raystages::exercise::judge::{CLOSENESS, Outcome, Verdict};
use raystages::exercise::runner::Progress;
use raystages::exercise::{self, Checked, Exercise, Setup, guard, where_line};
use raystages::scene::{OBJECT_ROOM, Scene};
use raystages::sky::LABELLED_FACES;
use raystages::stage::Stage;
use raystages::tracer;
use raystages::{assets, generated, png, shader};

use super::{File, LABELLED_DIR, pretty};

/// Where an exercise's setups are: `data/<stage>/exercises/<name>.json`.
fn setups_path(stage: &str, exercise: &Exercise) -> String {
    format!("data/{stage}/exercises/{}.json", exercise.name)
}

/// An exercise as `stage.json` lists it: what the page shows, and where its setups are.
pub fn exercise_entry(stage: &str, e: &Exercise) -> Value {
    let (checked, setups, sums) = match e.checked {
        Checked::Images(setups) => ("images", setups.iter().map(|s| s.name).collect::<Vec<_>>(), Value::Null),
        Checked::Sums(sums) => (
            "sums",
            sums.iter().map(|s| s.name).collect(),
            sums.iter().map(|s| json!({"name": s.name, "len": s.len})).collect(),
        ),
    };
    json!({
        "name": e.name,
        "title": e.title,
        "module": e.module,
        "functions": e.functions(),
        "start": e.starting_point(),
        "hints": e.hints(),
        "checked": checked,
        "setup_names": setups,
        "setups": matches!(e.checked, Checked::Images(_)).then(|| setups_path(stage, e)),
        "sums": sums,
    })
}

/// What every check holds to, from the judge: its closeness, the ray count that says a loop ran
/// past the guard, the loop guard's text (for the page's port to be tested against), and the
/// words of the learner's progress.
pub fn judge_of() -> Value {
    let verdict = Verdict {
        exercise: "",
        outcome: Outcome::Passed,
        matched: Vec::new(),
        first: None,
    };
    json!({
        "closeness": {"channel": CLOSENESS.channel, "pixels": CLOSENESS.pixels},
        "overrun": guard::OVERRUN,
        "progress": {
            "not_started": Progress::NotStarted.word(),
            "not_yet": Progress::NotYet(Box::new(verdict)).word(),
            "passed": Progress::Passed.word(),
        },
    })
}

/// The files of a stage's exercises: one `<name>.json` each (its setups), and any texture layer
/// no scene's files hold.
pub fn exercise_files(stage: &'static Stage) -> Result<Vec<File>> {
    let mut files = Vec::new();
    for e in stage.exercises {
        let Checked::Images(setups) = e.checked else {
            continue;
        };
        let mut entries = Vec::new();
        for (index, setup) in setups.iter().enumerate() {
            let (entry, layers) = setup_entry(stage, e, index, setup)?;
            entries.push(entry);
            files.extend(layers);
        }
        let manifest = json!({"name": e.name, "module": e.module, "setups": entries});
        files.push((setups_path(stage.name, e), pretty(&manifest)));
    }
    Ok(files)
}

/// One setup of `exercise` (of `stage`), and the layer files of its own it needs.
fn setup_entry(stage: &'static Stage, e: &Exercise, index: usize, setup: &Setup) -> Result<(Value, Vec<File>)> {
    let traced = setup.stage(stage)?;
    if !traced.modules.iter().any(|m| m.name == e.module) {
        return Err(Error::runtime(format!(
            "{}: the setup {:?} traces {}, which has no module {}",
            e.name, setup.name, traced.name, e.module
        )));
    }
    let (placed, options) = setup.scene_and_options(traced)?;
    // As the judge's tracer traces it: the robust method's about its centre, unless where it is.
    let tuning = setup.tuning();
    let scene = tuning.scene_for(&placed, options.method).into_owned();
    let stack = generated::stack_size(traced.features(), &scene, options.max_depth);
    let constants: serde_json::Map<String, Value> =
        tracer::pipeline_constants(traced.modules, &scene, tuning, &options)
            .into_iter()
            .map(|(name, value)| (name.to_string(), json!(value)))
            .collect();
    let uniform = tracer::uniform(&scene, &options, 0);
    let (layers, own) = layer_files(stage, e, index, traced, setup, &scene)?;
    let entry = json!({
        "name": setup.name,
        "stage": traced.name,
        "modules": traced.modules.iter().map(|m| m.name).collect::<Vec<_>>(),
        "object_id": shader::OBJECT_ID.name,
        "prelude": generated::prelude(traced.modules, &scene, stack, tuning.rows_per_invocation),
        "uniform": bytemuck::bytes_of(&uniform),
        "constants": constants,
        "layers": layers,
        "layer_size": if scene.textures.is_empty() { 1 } else { assets::LAYER_SIZE },
        "size": options.width,
        "tile": tuning.tile(),
        "limit": guard::limit(scene.branching(), options.max_depth),
        "objects": object_names(&scene),
    });
    Ok((entry, own))
}

/// The names the where-line gives the object-id image's pixels ([`where_line::object_name`]):
/// `objects[red]` for the objects below the sky box (red is the object plus one, 0 a miss),
/// else `room[green]` for the sky box's faces, `room_other` for any other face.
fn object_names(scene: &Scene) -> Value {
    json!({
        "objects": (-1..OBJECT_ROOM).map(|o| where_line::object_name(scene, o, 0)).collect::<Vec<_>>(),
        "room": (0..where_line::ROOM_FACES.len() as u32).map(|f| where_line::object_name(scene, OBJECT_ROOM, f)).collect::<Vec<_>>(),
        "room_other": where_line::object_name(scene, OBJECT_ROOM, where_line::ROOM_FACES.len() as u32),
    })
}

/// The files of the setup's texture layers, as the tracer pads them: the traced scene's own
/// (`data/<stage>/<scene>/layer<N>.png`) where the setup's layer is the same image, the labelled
/// sky faces' (`data/sky/`), or else a file of the exercise's own.
fn layer_files(
    stage: &Stage,
    e: &Exercise,
    index: usize,
    traced: &Stage,
    setup: &Setup,
    scene: &Scene,
) -> Result<(Vec<String>, Vec<File>)> {
    let scene_name = setup.scene_name(traced);
    let home = traced
        .scene(scene_name)
        .map(|choice| (choice.build)())
        .ok_or_else(|| Error::runtime(format!("{}: no scene {scene_name}", traced.name)))?;
    let home_dir = format!("data/{}/{scene_name}", traced.name);
    let count = tracer::texture_layers(scene.textures.len());
    let mut paths = Vec::new();
    let mut own = Vec::new();
    let mut loaded = None;
    for i in 0..count {
        let name = scene.textures.get(i);
        // The white layers past the images are the home scene's where it pads as many.
        let same_as_home = match name {
            Some(name) => home.textures.get(i) == Some(name),
            None => home.textures.len() == scene.textures.len(),
        };
        if same_as_home {
            paths.push(format!("{home_dir}/layer{i}.png"));
        } else if let Some(face) = name.filter(|n| LABELLED_FACES.contains(n)) {
            paths.push(format!("{LABELLED_DIR}/{face}"));
        } else {
            if loaded.is_none() {
                loaded = Some(tracer::padded_layers(&assets::load_layers(&scene.textures, None)?));
            }
            let layer = &loaded.as_ref().expect("loaded above")[i];
            let path = format!("data/{}/exercises/{}/{index}-layer{i}.png", stage.name, e.name);
            own.push((path.clone(), png::encode(layer)));
            paths.push(path);
        }
    }
    Ok((paths, own))
}

/// `data/course.json`: every exercise of the course in order ([`exercise::all`]), each with its
/// stage's page (the index's progress and the link to the next exercise).
pub fn course_files() -> Result<Vec<File>> {
    let lessons: Vec<Value> = exercise::all()
        .iter()
        .map(|l| {
            json!({
                "stage": l.stage,
                "name": l.exercise.name,
                "title": l.exercise.title,
                "page": format!("{}.html?exercise={}", l.stage, l.exercise.name),
            })
        })
        .collect();
    let manifest = json!({"lessons": lessons, "judge": judge_of()});
    Ok(vec![("data/course.json".to_string(), pretty(&manifest))])
}
