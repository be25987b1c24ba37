// The floor ratio faded to 1 over the grid's outer `fade` on each side
// (prtar.render.shading.floor_edge_weight): u is the position on the grid, 0..1 per axis
// from the first receiver to the last.
vec3 floor_faded(vec3 ratio, vec2 u, float fade) {
    vec2 e2 = min(u, 1.0 - u);
    float keep = smoothstep(0.0, fade, min(e2.x, e2.y));
    return vec3(1.0) - keep * (vec3(1.0) - ratio);
}
