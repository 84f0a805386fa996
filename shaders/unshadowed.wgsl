// Program 16.3 has no shadow test: every point sees the light.

fn light_visible(h: Hit) -> bool {
    return true;
}
