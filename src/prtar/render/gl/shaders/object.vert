// Object pass: world-space vertices (metres, +Z up), per-vertex PCA coefficients of the SSDF
// and (DIFFUSE_PER_VERTEX) the per-vertex diffuse transfer R_d from transfer.vert; the hybrid
// diffuse term t · R_lm per vertex (objects.py), interpolated like the SH transfer vectors t.
uniform mat4 world_to_clip;

in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;
in vec3 in_transfer;
in vec3 in_residual;
//@COEFFICIENT_INPUTS

out vec3 v_position;
out vec3 v_normal;
out vec2 v_uv;
out vec3 v_transfer;
out vec3 v_residual;

void main() {
    v_position = in_position;
    v_normal = in_normal;
    v_uv = in_uv;
    v_residual = in_residual;
#if DIFFUSE_PER_VERTEX
    v_transfer = in_transfer;
#else
    v_transfer = vec3(0.0);
#endif
    //@COEFFICIENT_COPY
    gl_Position = world_to_clip * vec4(in_position, 1.0);
}
