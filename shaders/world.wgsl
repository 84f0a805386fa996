// The closest hit among the scene's spheres and boxes.

fn closest_hit(r: Ray) -> Hit {
    var best = no_hit();
    hit_spheres(r, &best);
    hit_boxes(r, &best);
    return best;
}
