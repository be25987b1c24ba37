// Shared BRDF pieces, mirroring prtar.materials.lobes.
const float GRAZING_COS = 1e-2;   // lobes.GRAZING_COS

// glTF MIRRORED_REPEAT on the axes whose flag is 1 (prtar.render.gl.materials.gl_wrap): the
// coordinate reflected into [0, 1] (period 2), then a GL_CLAMP_TO_EDGE lookup — GL's
// MIRRORED_REPEAT texel for texel (prtar.materials.texture.wrap_texels).
vec2 mirror_uv(vec2 uv, vec2 mirror) {
    return mix(uv, 1.0 - abs(mod(uv, 2.0) - 1.0), mirror);
}

// Half-vector lobe about n warped to incident directions (eqs. 34–39), lobes.warp.
void warp_lobe(vec3 o, vec3 p, float sharpness_d, out vec3 axis, out float sharpness) {
    float c = dot(o, p);
    axis = normalize(2.0 * c * p - o);
    sharpness = sharpness_d / (4.0 * max(abs(c), GRAZING_COS));
}

vec3 schlick_fresnel(vec3 f0, float c) {
    float x = 1.0 - clamp(c, 0.0, 1.0);
    float x2 = x * x;
    return f0 + (1.0 - f0) * (x2 * x2 * x);
}

// The tangent frame of prtar.materials.lobes.tangent_frame (anisotropic and Lafortune lobes).
void tangent_frame(vec3 n, out vec3 t, out vec3 b) {
    vec3 ref = abs(n.z) < 0.99 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    t = normalize(cross(ref, n));
    b = cross(n, t);
}

#if NORMAL_MAP
// prtar.materials.texture.perturb_normals: tangent-space normal map (glTF normalTexture),
// c = 2·texel − 1, x and y times the scale; t re-orthogonalised against n, b = w · n × t.
uniform sampler2D m_normal_map;   // linear RGB in [0, 1]
uniform vec2 m_normal_mirror;
uniform float m_normal_scale;

vec3 perturb_normal(vec3 n, vec4 tangent, vec2 uv) {
    vec3 c = 2.0 * texture(m_normal_map, mirror_uv(uv, m_normal_mirror)).rgb - 1.0;
    vec3 t = normalize(tangent.xyz - n * dot(tangent.xyz, n));
    float w = tangent.w < 0.0 ? -1.0 : 1.0;
    vec3 b = w * cross(n, t);
    return normalize(t * (m_normal_scale * c.x) + b * (m_normal_scale * c.y) + n * c.z);
}
#endif

#if EMISSIVE
// prtar.materials.MetallicRoughness.emission: emissiveFactor × the sRGB-decoded texture.
uniform vec3 m_emissive_factor;
uniform int m_has_emissive;
uniform sampler2D m_emissive_map;   // linear RGB
uniform vec2 m_emissive_mirror;

vec3 material_emission(vec2 uv) {
    vec3 e = m_emissive_factor;
    if (m_has_emissive != 0) e *= texture(m_emissive_map, mirror_uv(uv, m_emissive_mirror)).rgb;
    return e;
}
#endif
