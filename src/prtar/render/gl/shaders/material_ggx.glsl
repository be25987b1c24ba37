// prtar.materials.MetallicRoughness (glTF 2.0): GGX NDF as SPECULAR_LOBES SGs from the table
// lobes.ggx_table (linear in roughness between rows, then λ = s/α², c = a/(πα²), α = r²),
// warped, times F(o·n) · V_Smith(n·p_W, n·o, α) at each axis. Albedo = base (1 − metallic).
uniform vec4 m_base_color;
uniform float m_metallic;
uniform float m_roughness;
uniform float m_dielectric_f0;
uniform vec3 m_ggx_sharpness[GGX_ROWS];   // scaled sharpness s per row (lobes sharpest first)
uniform vec3 m_ggx_amplitude[GGX_ROWS];   // scaled amplitude a per row
uniform vec2 m_ggx_range;                 // roughness of the first and last rows
uniform int m_has_base_color;
uniform int m_has_metallic_roughness;
uniform sampler2D m_base_color_map;           // linear RGBA
uniform sampler2D m_metallic_roughness_map;   // linear RGB (G roughness, B metallic)
uniform vec2 m_base_color_mirror;             // mirror_uv's flags (MIRRORED_REPEAT axes)
uniform vec2 m_metallic_roughness_mirror;

vec3 mat_base;
float mat_metal;
float mat_rough;
vec3 mat_s;
vec3 mat_a;

void material_setup(vec2 uv) {
    mat_base = m_base_color.rgb;
    mat_metal = m_metallic;
    mat_rough = m_roughness;
    if (m_has_base_color != 0) {
        mat_base *= texture(m_base_color_map, mirror_uv(uv, m_base_color_mirror)).rgb;
    }
    if (m_has_metallic_roughness != 0) {
        vec3 mr = texture(m_metallic_roughness_map, mirror_uv(uv, m_metallic_roughness_mirror)).rgb;
        mat_metal *= mr.b;
        mat_rough *= mr.g;
    }
    mat_rough = clamp(mat_rough, m_ggx_range.x, m_ggx_range.y);
    float x = (mat_rough - m_ggx_range.x) / (m_ggx_range.y - m_ggx_range.x) * float(GGX_ROWS - 1);
    int i = min(int(floor(x)), GGX_ROWS - 2);
    float f = x - float(i);
    mat_s = mix(m_ggx_sharpness[i], m_ggx_sharpness[i + 1], f);
    mat_a = mix(m_ggx_amplitude[i], m_ggx_amplitude[i + 1], f);
}

vec3 diffuse_albedo() { return mat_base * (1.0 - mat_metal); }

// lobes.smith_ggx_visibility (height-correlated Smith G2 / (4 (n·i)(n·o)))
float smith_ggx_visibility(float cos_i, float cos_o, float alpha) {
    float ci = max(cos_i, 0.0);
    float co = max(cos_o, GRAZING_COS);
    float a2 = alpha * alpha;
    float li = co * sqrt(ci * ci * (1.0 - a2) + a2);
    float lo = ci * sqrt(co * co * (1.0 - a2) + a2);
    return 0.5 / max(li + lo, 1e-30);
}

void specular_lobe(int k, vec3 n, vec3 o, out vec3 axis, out float sharpness, out vec3 amplitude) {
    float alpha = mat_rough * mat_rough;
    float alpha2 = alpha * alpha;
    warp_lobe(o, n, mat_s[k] / alpha2, axis, sharpness);
    float co = dot(o, n);
    float vis = smith_ggx_visibility(dot(axis, n), co, alpha);
    vec3 f0 = mix(vec3(m_dielectric_f0), mat_base, mat_metal);
    amplitude = schlick_fresnel(f0, co) * (mat_a[k] / (PI * alpha2) * vis);
}
