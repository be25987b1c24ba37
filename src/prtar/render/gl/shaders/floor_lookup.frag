// Floor pass in map mode: the shadow ratio, precomputed per light on a map finer than the
// receiver grid, looked up bilinearly.
uniform sampler2D floor_ratio_map;
in vec2 v_map;
out vec4 frag_ratio;
void main() {
    frag_ratio = vec4(texture(floor_ratio_map, v_map).r, 0.0, 0.0, 1.0);
}
