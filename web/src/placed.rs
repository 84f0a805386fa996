//! What the page's far and scale sliders need, exported: the stops, and the objects' text at each
//! pair of them, by each method.

use serde_json::{Value, json};

use raystages::generated;
use raystages::placement::{self, Placement};
use raystages::scene::Scene;

/// What the page's far and scale sliders need (`raystages::placement`): their stops, each far
/// stop's move and the centre that scaling keeps, as [`Scene::placed`] computes them in f64, and
/// the objects' text at home, which `placed.json` replaces.
pub(crate) fn placement_of(scene: &Scene) -> Value {
    let (centre, _) = Placement::HOME.centre_and_offset(scene);
    let far: Vec<Value> = placement::far_stops()
        .into_iter()
        .map(|far| {
            let (_, offset) = Placement { far, scale: 1.0 }.centre_and_offset(scene);
            json!({"value": far, "label": placement::as_written(far), "offset": offset.to_array()})
        })
        .collect();
    let scale: Vec<Value> = placement::scale_stops()
        .into_iter()
        .map(|scale| json!({"value": scale, "label": placement::as_written(scale)}))
        .collect();
    json!({
        "centre": centre.to_array(),
        "far": far,
        "scale": scale,
        "home": [0, placement::scale_stops().iter().position(|&s| s == 1.0)],
        "objects": generated::geometry(scene),
        "channel": placement::MOVED_CHANNEL,
    })
}

/// `placed.json`: the objects' geometry at every pair of stops but home, by "far,scale" (the stops'
/// indices), fetched when a slider first moves.
pub(crate) fn placed_objects(scene: &Scene) -> Value {
    let mut placed = serde_json::Map::new();
    for (i, &far) in placement::far_stops().iter().enumerate() {
        for (j, &scale) in placement::scale_stops().iter().enumerate() {
            let at = Placement { far, scale };
            if !at.is_home() {
                placed.insert(format!("{i},{j}"), json!(generated::geometry(&scene.placed(at))));
            }
        }
    }
    Value::Object(placed)
}

/// `about_centre.json`: what the robust method traces at every pair of stops, home too, by
/// "far,scale": the objects' text of the placed scene about its centre
/// ([`Scene::about_centre`]), and that centre, which the page takes from the camera and the light.
pub(crate) fn about_centre(scene: &Scene) -> Value {
    let mut out = serde_json::Map::new();
    for (i, &far) in placement::far_stops().iter().enumerate() {
        for (j, &scale) in placement::scale_stops().iter().enumerate() {
            let placed = scene.placed(Placement { far, scale });
            let (anchor, _) = placement::extent(&placed);
            out.insert(
                format!("{i},{j}"),
                json!({"objects": generated::geometry(&placed.about_centre()), "anchor": anchor.to_array()}),
            );
        }
    }
    Value::Object(out)
}
