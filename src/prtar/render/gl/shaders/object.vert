// Object pass: world-space vertices (metres, +Z up), per-vertex PCA coefficients of the SSDF
// and (DIFFUSE_PER_VERTEX) the per-vertex diffuse transfer R_d from transfer.vert.
uniform mat4 world_to_clip;

in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;
in vec4 in_tangent;   // glTF tangent (xyz, handedness w); zeros without a normal map
in vec3 in_transfer;
//@COEFFICIENT_INPUTS

PER_SAMPLE out vec3 v_position;
PER_SAMPLE out vec3 v_normal;
PER_SAMPLE out vec2 v_uv;
PER_SAMPLE out vec4 v_tangent;
PER_SAMPLE out vec3 v_transfer;

void main() {
    v_position = in_position;
    v_normal = in_normal;
    v_uv = in_uv;
    v_tangent = in_tangent;
#if DIFFUSE_PER_VERTEX
    v_transfer = in_transfer;
#else
    v_transfer = vec3(0.0);
#endif
    //@COEFFICIENT_COPY
    gl_Position = world_to_clip * vec4(in_position, 1.0);
}
