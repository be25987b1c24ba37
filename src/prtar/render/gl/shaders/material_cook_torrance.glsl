// prtar.materials.CookTorrance (eqs. 6–8): D ≈ G(h; n, 2/m², c), one warped lobe,
// amplitude ks · c · F(o·n) S(n, i = p_W, o) / (d (n·p_W)(n·o)), d = 4 (energy) or π (thesis).
#define SPECULAR_LOBES 1
uniform vec3 m_kd;
uniform vec3 m_ks;
uniform vec3 m_f0;
uniform float m_m;
uniform float m_ndf_scale;
uniform float m_denominator;

void material_setup(vec2 uv) {}

vec3 diffuse_albedo() { return m_kd; }

// lobes.vcavity_over_cosines: S / ((n·i)(n·o)), finite at grazing angles
float vcavity_over_cosines(float cos_h, float cos_i, float cos_o, float o_dot_h) {
    float ci = max(cos_i, 1e-6);
    float co = max(cos_o, GRAZING_COS);
    float oh = max(o_dot_h, 1e-6);
    float nh = max(cos_h, 0.0);
    return min(1.0 / (ci * co), min(2.0 * nh / (oh * ci), 2.0 * nh / (oh * co)));
}

void specular_lobe(int k, vec3 n, vec3 o, out vec3 axis, out float sharpness, out vec3 amplitude) {
    warp_lobe(o, n, 2.0 / (m_m * m_m), axis, sharpness);
    float oh = dot(n, o);
    float s = vcavity_over_cosines(1.0, dot(n, axis), oh, oh) / m_denominator;
    amplitude = m_ks * m_ndf_scale * schlick_fresnel(m_f0, oh) * s;
}
