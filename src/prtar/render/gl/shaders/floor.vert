// Floor pass: the floor receivers' grid as a mesh on z = 0, each vertex with its grid index.
uniform mat4 world_to_clip;
uniform vec2 floor_count;    // (gx, gy)

in vec2 in_position;         // world xy of the receiver (metres)
in vec2 in_index;            // its (column, row) on the grid
out vec2 v_grid;             // texture coordinate with texel centres on grid points

void main() {
    v_grid = (in_index + 0.5) / floor_count;
    gl_Position = world_to_clip * vec4(in_position, 0.0, 1.0);
}
