// R_d, the visibility-masked cosine-weighted irradiance (prtar.render.shading.diffuse_transfer),
// at a point with unit normal n; needs ssdf_at() and the light uniforms.
//   cosine "sg":       R_d = Σ_j μ_j f_h(V^d(p_j), λ_j),   (p_j, λ_j, μ_j) = cos ⊗ L*_j
//   cosine "accurate": R_d = Σ_j E_j(n) F(V^d(p_j), λ_j) / F(asin(p_j·n), λ_j) · μ*_j
uniform vec4 light_lobes[MAX_LOBES];      // axis xyz, sharpness w
uniform vec3 light_amplitude[MAX_LOBES];  // RGB
uniform int light_count;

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

vec3 diffuse_transfer(vec3 n) {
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
    return diffuse;
}
