//! Where a learner's image differs from the course's: the setup, the box around the differing
//! pixels, the objects (or the sky box's faces) they lie on, taken from the course's object-id
//! image (`shaders/object_id.wgsl`), and the channel.

use image::RgbaImage;

use crate::scene::{OBJECT_BOX, OBJECT_PLANE, OBJECT_ROOM, OBJECT_SPHERE, Scene};
use crate::tolerance::pixel_differs;

/// The sky box's faces, by the index `room.wgsl` gives them.
pub const ROOM_FACES: [&str; 6] = [
    "face 0 (the -x wall, on the left)",
    "face 1 (the +x wall, on the right)",
    "face 2 (the floor)",
    "face 3 (the ceiling)",
    "face 4 (the far wall, in front of the lecture's camera)",
    "face 5 (behind the lecture's camera)",
];

/// Where two images differ, and the images.
#[derive(Clone, Debug)]
pub struct Where {
    pub setup: &'static str,
    pub pixels: usize,
    pub of: usize,
    /// The differing pixels' box: first and last column, first and last row.
    pub columns: (u32, u32),
    pub rows: (u32, u32),
    /// What the differing pixels show in the course's image, the most first, with their counts.
    pub objects: Vec<(String, usize)>,
    /// "red", "red and green", "every channel".
    pub channel: String,
    pub largest: u8,
    /// Whether the learner's differing pixels are brighter than the course's, on the whole.
    pub brighter: bool,
    pub yours: RgbaImage,
    pub course: RgbaImage,
    pub difference: RgbaImage,
}

impl std::fmt::Display for Where {
    /// "in the light moved, 1234 of 65536 pixels differ (x 120-300, y 40-210), on the sphere
    /// (980) and the box (254), in red (yours darker, by up to 168/255)".
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let on: Vec<String> = self.objects.iter().map(|(name, n)| format!("{name} ({n})")).collect();
        let on = match on.len() {
            0 => String::new(),
            1 => on[0].clone(),
            n => format!("{} and {}", on[..n - 1].join(", "), on[n - 1]),
        };
        write!(
            f,
            "in {}, {} of {} pixels differ (x {}-{}, y {}-{}), on {on}, {} (yours {}, by up to {}/255)",
            self.setup,
            self.pixels,
            self.of,
            self.columns.0,
            self.columns.1,
            self.rows.0,
            self.rows.1,
            self.channel,
            if self.brighter { "brighter" } else { "darker" },
            self.largest
        )
    }
}

/// How far the learner's image may be from the course's and still be the same answer: the
/// smallest that answers written another way need (a `select` for an `if`, `x / length(x)`
/// for `normalize(x)`, terms in another order), measured in `tests/exercises/`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Closeness {
    /// A pixel differs when a channel is more than this many 255ths off.
    pub channel: u8,
    /// At most this many pixels may differ.
    pub pixels: usize,
}

/// Where `yours` differs from `course` past `closeness`, or None where it is the same answer.
/// `objects` is the course's object-id image of the same view, `scene` its scene.
pub fn compare(
    setup: &'static str,
    scene: &Scene,
    course: &RgbaImage,
    yours: &RgbaImage,
    objects: &RgbaImage,
    closeness: Closeness,
) -> Option<Where> {
    let mut pixels = 0;
    let (mut columns, mut rows) = ((u32::MAX, 0), (u32::MAX, 0));
    let mut on: Vec<(String, usize)> = Vec::new();
    let mut sums = [0u64; 3];
    let mut signed = 0i64;
    let mut largest = 0;
    for (x, y, c) in course.enumerate_pixels() {
        let mine = yours.get_pixel(x, y);
        if !pixel_differs(c, mine, closeness.channel) {
            continue;
        }
        pixels += 1;
        columns = (columns.0.min(x), columns.1.max(x));
        rows = (rows.0.min(y), rows.1.max(y));
        for k in 0..3 {
            sums[k] += u64::from(c[k].abs_diff(mine[k]));
            signed += i64::from(mine[k]) - i64::from(c[k]);
            largest = largest.max(c[k].abs_diff(mine[k]));
        }
        let id = objects.get_pixel(x, y);
        let name = object_name(scene, i32::from(id[0]) - 1, u32::from(id[1]));
        match on.iter_mut().find(|(n, _)| *n == name) {
            Some((_, count)) => *count += 1,
            None => on.push((name, 1)),
        }
    }
    if pixels <= closeness.pixels {
        return None;
    }
    on.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
    on.truncate(3);
    Some(Where {
        setup,
        pixels,
        of: (course.width() * course.height()) as usize,
        columns,
        rows,
        objects: on,
        channel: channels(sums),
        largest,
        brighter: signed > 0,
        yours: yours.clone(),
        course: course.clone(),
        difference: difference_view(course, yours, closeness.channel),
    })
}

/// The channels that carry a quarter or more of the difference.
fn channels(sums: [u64; 3]) -> String {
    let total: u64 = sums.iter().sum();
    let names = ["red", "green", "blue"];
    let big: Vec<&str> = (0..3).filter(|&k| sums[k] * 4 >= total).map(|k| names[k]).collect();
    match big.len() {
        3 => "in every channel".to_string(),
        1 => format!("in {}", big[0]),
        _ => format!("in {}", big.join(" and ")),
    }
}

/// The difference view: `yours` dimmed to a third, each pixel that differs past `channel` from
/// `course` in bright magenta.
pub fn difference_view(course: &RgbaImage, yours: &RgbaImage, channel: u8) -> RgbaImage {
    let mut view = yours.clone();
    for (x, y, p) in view.enumerate_pixels_mut() {
        p.0 = if pixel_differs(course.get_pixel(x, y), p, channel) {
            [255, 0, 255, 255]
        } else {
            [p[0] / 3, p[1] / 3, p[2] / 3, 255]
        };
    }
    view
}

/// What the object-id image's `object` (-1 for none) and `face` name in `scene`: "the sphere",
/// "the glass sphere", "box 2", "the sky box's face 5 (behind the lecture's camera)".
pub fn object_name(scene: &Scene, object: i32, face: u32) -> String {
    let named = |kind: &str, index: i32, count: usize, material: Option<u32>| {
        let adjective = material.and_then(|m| scene.materials.get(m as usize)).map_or("", |m| {
            if m.refract != 0.0 {
                "glass "
            } else if m.reflect != 0.0 {
                "reflective "
            } else {
                ""
            }
        });
        if count <= 1 {
            format!("the {adjective}{kind}")
        } else if adjective.is_empty() {
            format!("{kind} {}", index + 1)
        } else {
            format!("{kind} {} ({})", index + 1, adjective.trim_end())
        }
    };
    if object < 0 {
        return "the background".to_string();
    }
    if object >= OBJECT_ROOM {
        let room = if scene.has_sky() { "the sky box's" } else { "the room's" };
        return format!("{room} {}", ROOM_FACES.get(face as usize).unwrap_or(&"face ?"));
    }
    if object >= OBJECT_PLANE {
        let i = object - OBJECT_PLANE;
        let plane = scene.planes.get(i as usize).map(|p| p.material);
        return if scene.planes.len() <= 1 {
            "the floor".to_string()
        } else {
            named("plane", i, scene.planes.len(), plane)
        };
    }
    if object >= OBJECT_BOX {
        let i = object - OBJECT_BOX;
        let material = scene.boxes.get(i as usize).map(|b| b.material);
        return named("box", i, scene.boxes.len(), material);
    }
    let i = object - OBJECT_SPHERE;
    let material = scene.spheres.get(i as usize).map(|s| s.material);
    named("sphere", i, scene.spheres.len(), material)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::judge::CLOSENESS;
    use image::Rgba;

    /// A 4 x 4 image of grey, the course's, with the object ids of a sphere on the left half
    /// and the room's face 5 on the right.
    fn course() -> (RgbaImage, RgbaImage, Scene) {
        let image = RgbaImage::from_pixel(4, 4, Rgba([100, 100, 100, 255]));
        let ids = RgbaImage::from_fn(4, 4, |x, _| {
            if x < 2 {
                Rgba([(OBJECT_SPHERE + 1) as u8, 0, 0, 255])
            } else {
                Rgba([(OBJECT_ROOM + 1) as u8, 5, 0, 255])
            }
        });
        let mut scene = Scene::lecture();
        scene.sphere(glam::Vec3::ZERO, 1.0, 0);
        (image, ids, scene)
    }

    #[test]
    fn a_step_within_the_closeness_is_the_same_and_one_past_it_is_not() {
        let (c, ids, scene) = course();
        let mut yours = c.clone();
        yours.put_pixel(3, 2, Rgba([100 + CLOSENESS.channel, 100, 100, 255]));
        assert!(compare("a view", &scene, &c, &yours, &ids, CLOSENESS).is_none());
        yours.put_pixel(3, 2, Rgba([100, 100 - CLOSENESS.channel - 1, 100, 255]));
        let w = compare("a view", &scene, &c, &yours, &ids, CLOSENESS).expect("differs");
        assert_eq!((w.pixels, w.columns, w.rows), (1, (3, 3), (2, 2)));
        assert_eq!(
            w.objects,
            vec![("the room's face 5 (behind the lecture's camera)".to_string(), 1)]
        );
        assert_eq!(w.channel, "in green");
        assert!(!w.brighter);
        assert_eq!(
            w.to_string(),
            "in a view, 1 of 16 pixels differ (x 3-3, y 2-2), on the room's face 5 (behind the lecture's camera) (1), in green (yours darker, by up to 2/255)"
        );
        // The difference view shows that pixel, and only that one, whatever the closeness.
        assert_eq!(w.difference.get_pixel(3, 2).0, [255, 0, 255, 255]);
        assert_eq!(w.difference.get_pixel(3, 1).0, [33, 33, 33, 255]);
        // At its edge: one step off is marked under the exact check, not under the closeness.
        yours.put_pixel(3, 2, Rgba([100, 100, 101, 255]));
        let magenta = |view: &RgbaImage| view.pixels().filter(|p| p.0 == [255, 0, 255, 255]).count();
        assert_eq!(magenta(&difference_view(&c, &yours, 0)), 1);
        assert_eq!(magenta(&difference_view(&c, &yours, CLOSENESS.channel)), 0);
    }

    #[test]
    fn the_objects_come_most_first() {
        let (c, ids, scene) = course();
        let mut yours = c.clone();
        for (x, y) in [(0, 0), (1, 0), (0, 1), (3, 3)] {
            yours.put_pixel(x, y, Rgba([200, 200, 100, 255]));
        }
        let w = compare("a view", &scene, &c, &yours, &ids, CLOSENESS).expect("differs");
        assert_eq!(w.objects[0], ("the sphere".to_string(), 3));
        assert_eq!(w.channel, "in red and green");
        assert!(w.brighter);
    }
}
