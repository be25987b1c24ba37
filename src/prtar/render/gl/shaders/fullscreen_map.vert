// One triangle covering the viewport (for the floor ratio map pass).
out vec2 v_grid;
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_grid = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
