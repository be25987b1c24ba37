// Object pass: per-pixel PRT shading, mirroring prtar.render.shading line by line.
//   colour = a/π · (R_d + t · R_lm) + R_s,   R_d: diffuse.glsl; t · R_lm: the hybrid term,
//   per vertex (objects.py), interpolated in v_transfer
//   R_s = Σ_k μ_k F(V^d(q_k), λ_k) Γ_L(q_k, λ_k),  (q_k, λ_k, μ_k) = cos ⊗ ρ*_k
// with F the visible fraction (the f_h table) and Γ_L = prefiltered mean × ∫G.
// DIFFUSE_PER_VERTEX: R_d comes interpolated from the vertices (computed once per light by
// transfer.vert) instead of being evaluated here — the fast path, not the reference's.
// SPECULAR_AA: each BRDF lobe widened by the normal's spread over the pixel (geometric
// specular anti-aliasing, prtar.render.shading.normal_variance / widen_lobes).
// SAMPLE_SHADING: inputs interpolated, and the shader run, per sample (desktop GL with
// GL_ARB_gpu_shader5; the exact anti-aliasing where the budget allows).

uniform vec3 eye;                         // camera centre, world (metres)

PER_SAMPLE in vec3 v_position;
PER_SAMPLE in vec3 v_normal;
PER_SAMPLE in vec2 v_uv;
#if NORMAL_MAP
PER_SAMPLE in vec4 v_tangent;
#endif
PER_SAMPLE in vec3 v_transfer;
//@COEFFICIENT_VARYINGS

out vec4 frag_color;

//@SSDF
//@DIFFUSE
//@PREFILTERED
//@MATERIAL

#if SPECULAR_AA
uniform float specular_aa_variance;    // shading.SPECULAR_AA_VARIANCE
uniform float specular_aa_threshold;   // shading.SPECULAR_AA_THRESHOLD

// shading.normal_variance: σ² (rad², per axis) of the normal over the pixel
float normal_variance(vec3 n) {
    vec3 dx = dFdx(n);
    vec3 dy = dFdy(n);
    return min(specular_aa_variance * (dot(dx, dx) + dot(dy, dy)), specular_aa_threshold);
}

// shading.widen_lobes: 1/λ' = 1/λ + 4|c|σ², μ' = μ λ'/λ, |c| from the warped axis
void widen_lobe(vec3 o, vec3 axis, float variance, inout float sharpness, inout vec3 amplitude) {
    float c = max(sqrt(clamp(0.5 * (1.0 + dot(o, axis)), 0.0, 1.0)), GRAZING_COS);
    float widened = sharpness / (1.0 + sharpness * 4.0 * c * variance);
    amplitude *= sharpness > 0.0 ? widened / sharpness : 1.0;
    sharpness = widened;
}
#endif

void main() {
    vec3 n = normalize(v_normal);
#if NORMAL_MAP
    n = perturb_normal(n, v_tangent, v_uv);   // the reference's material.shading_normals
#endif
    vec3 o = normalize(eye - v_position);
#if SPECULAR_AA
    float variance = normal_variance(n);   // derivatives in uniform control flow
#endif
    material_setup(v_uv);

#if DIFFUSE_PER_VERTEX
    vec3 diffuse = v_transfer;  // R_d + t · R_lm at the vertices
#else
    vec3 diffuse = diffuse_transfer(n) + v_transfer;  // v_transfer = t · R_lm
#endif

    // no specular where the view is behind the shading normal (materials' _front: n·o > 0)
    float front = dot(n, o) > 0.0 ? 1.0 : 0.0;
    vec3 specular = vec3(0.0);
    for (int k = 0; k < SPECULAR_LOBES; ++k) {
        vec3 lobe_axis; float lobe_sharpness; vec3 lobe_amplitude;
        specular_lobe(k, n, o, lobe_axis, lobe_sharpness, lobe_amplitude);
#if SPECULAR_AA
        widen_lobe(o, lobe_axis, variance, lobe_sharpness, lobe_amplitude);
#endif
        vec3 axis; float sharpness; float scale;
        sg_product(n, COSINE_SHARPNESS, lobe_axis, lobe_sharpness, axis, sharpness, scale);
        float fraction = fh_fraction(ssdf_at(axis), sharpness);
        vec3 gamma = prefiltered_mean(axis, sharpness) * sg_integral(sharpness);
        specular += lobe_amplitude * (COSINE_AMPLITUDE * scale * fraction) * gamma;
    }
    vec3 colour = diffuse_albedo() / PI * diffuse + front * specular;
#if EMISSIVE
    colour += material_emission(v_uv);   // the reference's material.emission
#endif
    frag_color = vec4(colour, 1.0);
}
