// Object pass: per-pixel PRT shading (SPEC §5), mirroring prtar.render.shading.
//   R(o) = a/π Σ_j (cos ⊗ L*_j) · V^d  +  Σ_k μ_k · f_h(V^d(p_k), λ_k)/f_h(π/2, λ_k) · Γ_L(p_k, λ_k)
// where (p_k, λ_k, μ_k) = cos ⊗ ρ*_k (the warped specular lobes, ks and M_o included).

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
//@PREFILTERED
//@MATERIAL

// f_h(θd, λ) / f_h(π/2, λ): eq. 30's amplitude factor of SG ⊗ SSDF.
float visibility_factor(float theta_d, float sharpness) {
    return fh_fraction(theta_d, sharpness) / max(fh_fraction(0.5 * PI, sharpness), 1e-30);
}

void main() {
    vec3 n = normalize(v_normal);
    vec3 o = normalize(eye - v_position);
    vec3 albedo = diffuse_albedo(v_uv, n);
    n = shading_normal(v_uv, n);

    // Diffuse (eq. 12): product of the cosine lobe with each light lobe, then the SG–SSDF
    // inner product μ f_h(V^d(p), λ) (eq. 26).
    vec3 diffuse = vec3(0.0);
    for (int j = 0; j < light_count; ++j) {
        vec3 axis; float sharpness; float scale;
        sg_product(n, COSINE_SHARPNESS, light_lobes[j].xyz, light_lobes[j].w,
                   axis, sharpness, scale);
        float fh = fh_fraction(ssdf_at(axis), sharpness) * sg_integral(sharpness);
        diffuse += light_amplitude[j] * (COSINE_AMPLITUDE * scale * fh);
    }

    // Specular (eq. 13): cos ⊗ warped lobe ⊗ V^d, integrated against the environment.
    vec3 specular = vec3(0.0);
    for (int k = 0; k < SPECULAR_LOBES; ++k) {
        vec3 lobe_axis; float lobe_sharpness; vec3 lobe_amplitude;
        specular_lobe(k, n, o, v_uv, lobe_axis, lobe_sharpness, lobe_amplitude);
        vec3 axis; float sharpness; float scale;
        sg_product(n, COSINE_SHARPNESS, lobe_axis, lobe_sharpness, axis, sharpness, scale);
        float vis = visibility_factor(ssdf_at(axis), sharpness);
        vec3 gamma = prefiltered_mean(axis, sharpness) * sg_integral(sharpness);
        specular += lobe_amplitude * (COSINE_AMPLITUDE * scale * vis) * gamma;
    }
    frag_color = vec4(albedo / PI * diffuse + specular, 1.0);
}
