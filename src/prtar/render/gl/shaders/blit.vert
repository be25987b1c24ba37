// A textured rectangle (the live window's frame, composite and overlay): a 4-vertex strip.
uniform vec4 rect;      // x0, y0, x1, y1 in clip space
uniform vec4 uv_rect;   // u0, v0, u1, v1 of the texture shown there (v0: the top)
out vec2 uv;
void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    uv = mix(uv_rect.xy, uv_rect.zw, vec2(corner.x, 1.0 - corner.y));
    gl_Position = vec4(mix(rect.xy, rect.zw, corner), 0.0, 1.0);
}
