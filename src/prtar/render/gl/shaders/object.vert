// Object pass: world-space vertices (metres, +Z up), per-vertex PCA coefficients of the SSDF
// and per vertex in_transfer: the hybrid diffuse term t · R_lm (objects.py), plus
// (DIFFUSE_PER_VERTEX) the diffuse transfer R_d from transfer.vert. One attribute for both:
// with K = 48 the coefficients take 12 of the 16 vertex inputs GL 3.3 guarantees.
uniform mat4 world_to_clip;

in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;
#if NORMAL_MAP
in vec4 in_tangent;   // glTF tangent (xyz, handedness w)
#endif
in vec3 in_transfer;
//@COEFFICIENT_INPUTS

PER_SAMPLE out vec3 v_position;
PER_SAMPLE out vec3 v_normal;
PER_SAMPLE out vec2 v_uv;
#if NORMAL_MAP
PER_SAMPLE out vec4 v_tangent;
#endif
PER_SAMPLE out vec3 v_transfer;

void main() {
    v_position = in_position;
    v_normal = in_normal;
    v_uv = in_uv;
#if NORMAL_MAP
    v_tangent = in_tangent;
#endif
    v_transfer = in_transfer;
    //@COEFFICIENT_COPY
    gl_Position = world_to_clip * vec4(in_position, 1.0);
}
