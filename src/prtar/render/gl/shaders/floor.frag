// Floor pass: the cast-shadow ratio (prtar.render.shading): the receivers' exact RGB ratio for
// the current light, interpolated bilinearly over the grid, faded to 1 at its edge.
uniform sampler2D floor_ratio_grid;   // (gx, gy) RGB, texel centres on the grid points
uniform vec2 floor_count;             // (gx, gy)
in vec2 v_grid;
out vec4 frag_ratio;

void main() {
    vec3 ratio = texture(floor_ratio_grid, v_grid).rgb;
    vec2 u = (v_grid * floor_count - 0.5) / max(floor_count - 1.0, vec2(1.0));
    frag_ratio = vec4(floor_faded(ratio, u, FLOOR_FADE), 1.0);
}
