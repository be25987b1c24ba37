// Per-vertex diffuse transfer R_d (diffuse.glsl at the vertex normal and coefficients),
// captured by transform feedback once per light (GLRenderer diffuse="vertex").
in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;
//@COEFFICIENT_ATTRIBUTES

out vec3 out_transfer;

//@SSDF
//@DIFFUSE

void main() {
    out_transfer = diffuse_transfer(normalize(in_normal));
}
