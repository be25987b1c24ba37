// Blinn-Phong material (SPEC §4, eqs. 18–19): D(h) = exp(−n(1 − h·n)) is one SG in h with
// λ = n; M_o = (n + 2)/(2π); warped to incident directions (eqs. 34–39):
//   p_W = 2 (o·n) n − o,  λ_W = n / (4 |n·o|),  μ_W = ks (n + 2)/(2π).
#define SPECULAR_LOBES 1
uniform vec3 material_kd;          // diffuse albedo a (linear RGB)
uniform vec3 material_ks;          // specular weight
uniform float material_exponent;   // Blinn-Phong n
uniform int material_has_albedo_map;
uniform sampler2D material_albedo_map;     // linear RGB albedo
uniform int material_has_exponent_map;
uniform sampler2D material_exponent_map;   // r = n (the thesis's greyscale-driven exponent)

vec3 diffuse_albedo(vec2 uv, vec3 n) {
    return material_has_albedo_map != 0 ? texture(material_albedo_map, uv).rgb : material_kd;
}

vec3 shading_normal(vec2 uv, vec3 n) { return n; }

void specular_lobe(int k, vec3 n, vec3 o, vec2 uv,
                   out vec3 axis, out float sharpness, out vec3 amplitude) {
    float exponent = material_has_exponent_map != 0
        ? texture(material_exponent_map, uv).r : material_exponent;
    float no = dot(n, o);
    axis = normalize(2.0 * no * n - o);
    sharpness = exponent / (4.0 * max(abs(no), 1e-4));
    amplitude = material_ks * ((exponent + 2.0) / TWO_PI);
}
