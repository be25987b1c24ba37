// prtar.materials.BlinnPhong and BlinnPhongSVBRDF (eqs. 18–19 of the thesis): one warped SG,
// axis 2(o·n)n − o, sharpness n_exp/(4|n·o|), amplitude ks·M_o with M_o = (n+2)/(8π)
// ("energy") or (n+2)/(2π) ("thesis"). SVBRDF: n_exp = n_min (n_max/n_min)^lum(uv).
#define SPECULAR_LOBES 1
uniform vec3 m_kd;
uniform vec3 m_ks;
uniform float m_exponent;       // BlinnPhong
uniform float m_norm_divisor;   // 8π (energy) or 2π (thesis)
uniform float m_n_min;          // SVBRDF
uniform float m_n_max;
uniform int m_has_exponent_map;
uniform int m_has_kd_map;
uniform int m_has_ks_map;
uniform sampler2D m_exponent_map;   // linear luminance in r
uniform sampler2D m_kd_map;         // linear RGB
uniform sampler2D m_ks_map;
uniform vec2 m_exponent_mirror;     // mirror_uv's flags (MIRRORED_REPEAT axes)
uniform vec2 m_kd_mirror;
uniform vec2 m_ks_mirror;

float mat_exponent;
vec3 mat_kd;
vec3 mat_ks;

void material_setup(vec2 uv) {
    mat_exponent = m_exponent;
    if (m_has_exponent_map != 0) {
        float lum = clamp(texture(m_exponent_map, mirror_uv(uv, m_exponent_mirror)).r, 0.0, 1.0);
        mat_exponent = m_n_min * pow(m_n_max / m_n_min, lum);
    }
    mat_kd = m_has_kd_map != 0 ? m_kd * texture(m_kd_map, mirror_uv(uv, m_kd_mirror)).rgb : m_kd;
    mat_ks = m_has_ks_map != 0 ? m_ks * texture(m_ks_map, mirror_uv(uv, m_ks_mirror)).rgb : m_ks;
}

vec3 diffuse_albedo() { return mat_kd; }

void specular_lobe(int k, vec3 n, vec3 o, out vec3 axis, out float sharpness, out vec3 amplitude) {
    warp_lobe(o, n, mat_exponent, axis, sharpness);
    amplitude = mat_ks * ((mat_exponent + 2.0) / m_norm_divisor);
}
