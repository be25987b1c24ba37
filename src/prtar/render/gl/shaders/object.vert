// Object pass: world-space vertices (metres, +Z up), per-vertex PCA coefficients of the SSDF
// and per vertex in_transfer: the hybrid diffuse term t · R_lm (objects.py), plus
// (DIFFUSE_PER_VERTEX) the diffuse transfer R_d from transfer.vert. One attribute for both:
// with K = 48 the coefficients take 12 of the 16 vertex inputs GL 3.3 guarantees.
uniform mat4 world_to_clip;

in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;
in vec3 in_transfer;
//@COEFFICIENT_INPUTS

out vec3 v_position;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_transfer;

void main() {
    v_position = in_position;
    v_normal = in_normal;
    v_uv = in_uv;
    v_transfer = in_transfer;
    //@COEFFICIENT_COPY
    gl_Position = world_to_clip * vec4(in_position, 1.0);
}
