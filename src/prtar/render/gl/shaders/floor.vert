// Floor pass: a quad on z = 0 over the floor receiver grid.
uniform mat4 world_to_clip;
uniform vec2 floor_origin;   // world xy of grid point [0, 0] (metres)
uniform vec2 floor_step;     // spacing of the grid along x (columns) and y (rows), metres
uniform vec2 floor_count;    // (gx, gy)

in vec2 in_corner;           // (0..1, 0..1) over the grid's extent
out vec2 v_grid;             // texture coordinate with texel centres on grid points

void main() {
    vec2 index = in_corner * (floor_count - 1.0);
    vec2 xy = floor_origin + index * floor_step;
    v_grid = (index + 0.5) / floor_count;
    gl_Position = world_to_clip * vec4(xy, 0.0, 1.0);
}
