// Object pass: per-pixel PRT shading (SPEC §5), mirroring prtar.render.shading line by line.
//   colour = a/π · R_d + R_s
//   R_d (cosine "sg")       = Σ_j μ_j f_h(V^d(p_j), λ_j),   (p_j, λ_j, μ_j) = cos ⊗ L*_j
//   R_d (cosine "accurate") = Σ_j E_j(n) F(V^d(p_j), λ_j) / F(asin(p_j·n), λ_j) · μ*_j
//   R_s                     = Σ_k μ_k F(V^d(q_k), λ_k) Γ_L(q_k, λ_k),  (q_k, λ_k, μ_k) = cos ⊗ ρ*_k
// with F the visible fraction (the f_h table) and Γ_L = prefiltered mean × ∫G.

uniform vec3 eye;                         // camera centre, world (metres)
uniform vec4 light_lobes[MAX_LOBES];      // axis xyz, sharpness w
uniform vec3 light_amplitude[MAX_LOBES];  // RGB
uniform int light_count;

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
//@COEFFICIENT_VARYINGS

out vec4 frag_color;

//@SSDF

#if COSINE_ACCURATE
// E(n) = ∫ G(v; p, λ, 1) max(0, n·v) dv: prtar.sg.cosine's table of E / ∫G over the axis'
// elevation β = asin(n·p) and ln λ (what prtar.lighting's lobe_irradiance looks up).
uniform sampler2D cosine_table;
uniform vec4 cosine_range;
uniform vec4 cosine_shape;

float lobe_irradiance(vec3 n, vec3 p, float sharpness) {
    float beta = asin(clamp(dot(n, p), -1.0, 1.0));
    return table_lookup(cosine_table, cosine_range, cosine_shape, beta, sharpness)
           * sg_integral(sharpness);
}
#endif
//@PREFILTERED
//@MATERIAL

void main() {
    vec3 n = normalize(v_normal);
    vec3 o = normalize(eye - v_position);
    material_setup(v_uv);

    vec3 diffuse = vec3(0.0);
    for (int j = 0; j < light_count; ++j) {
        vec3 axis; float sharpness; float scale;
        sg_product(n, COSINE_SHARPNESS, light_lobes[j].xyz, light_lobes[j].w,
                   axis, sharpness, scale);
        float occluded = fh_fraction(ssdf_at(axis), sharpness);
#if COSINE_ACCURATE
        float open = fh_fraction(asin(clamp(dot(axis, n), -1.0, 1.0)), sharpness);
        float ratio = open > 0.0 ? occluded / open : 0.0;
        diffuse += light_amplitude[j] * (ratio * lobe_irradiance(n, light_lobes[j].xyz,
                                                                 light_lobes[j].w));
#else
        diffuse += light_amplitude[j] * (COSINE_AMPLITUDE * scale * occluded
                                         * sg_integral(sharpness));
#endif
    }

    vec3 specular = vec3(0.0);
    for (int k = 0; k < SPECULAR_LOBES; ++k) {
        vec3 lobe_axis; float lobe_sharpness; vec3 lobe_amplitude;
        specular_lobe(k, n, o, lobe_axis, lobe_sharpness, lobe_amplitude);
        vec3 axis; float sharpness; float scale;
        sg_product(n, COSINE_SHARPNESS, lobe_axis, lobe_sharpness, axis, sharpness, scale);
        float fraction = fh_fraction(ssdf_at(axis), sharpness);
        vec3 gamma = prefiltered_mean(axis, sharpness) * sg_integral(sharpness);
        specular += lobe_amplitude * (COSINE_AMPLITUDE * scale * fraction) * gamma;
    }
    frag_color = vec4(diffuse_albedo() / PI * diffuse + specular, 1.0);
}
