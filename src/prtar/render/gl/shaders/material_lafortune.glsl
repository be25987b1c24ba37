// prtar.materials.Lafortune: each cosine lobe (Cx, Cy, Cz, n) is one SG over incident
// directions, no warp (lobes.lafortune_lobes): w = Cx o_x t + Cy o_y b + Cz o_z n in the
// frame (t, b, n) of lobes.tangent_frame; axis ŵ, sharpness max(n, 1e-3), amplitude |w|^n ks.
uniform vec3 m_kd;
uniform vec3 m_ks;
uniform vec4 m_lobes[SPECULAR_LOBES];

void material_setup(vec2 uv) {}

vec3 diffuse_albedo() { return m_kd; }

void specular_lobe(int k, vec3 n, vec3 o, out vec3 axis, out float sharpness, out vec3 amplitude) {
    vec3 t; vec3 b;
    tangent_frame(n, t, b);
    vec4 lobe = m_lobes[k];
    vec3 local = vec3(dot(o, t), dot(o, b), dot(o, n)) * lobe.xyz;
    vec3 w = local.x * t + local.y * b + local.z * n;
    float norm = length(w);
    axis = w / max(norm, 1e-30);
    sharpness = max(lobe.w, 1e-3);
    amplitude = m_ks * pow(norm, lobe.w);
}
