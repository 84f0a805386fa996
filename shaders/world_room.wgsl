// The closest hit among the spheres, boxes, planes and the room around them.

fn closest_hit(r: Ray) -> Hit {
    var best = no_hit();
    hit_spheres(r, &best);
    hit_boxes(r, &best);
    hit_planes(r, &best);
    hit_room(r, &best);
    return best;
}
