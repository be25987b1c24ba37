// Object pass: per-pixel PRT shading, mirroring prtar.render.shading line by line.
//   colour = a/π · (R_d + t · R_lm) + R_s,   R_d: diffuse.glsl; t · R_lm: the hybrid term,
//   per vertex (objects.py), interpolated in v_transfer
//   R_s = Σ_k μ_k F(V^d(q_k), λ_k) Γ_L(q_k, λ_k),  (q_k, λ_k, μ_k) = cos ⊗ ρ*_k
// with F the visible fraction (the f_h table) and Γ_L = prefiltered mean × ∫G.
// DIFFUSE_PER_VERTEX: R_d comes interpolated from the vertices (computed once per light by
// transfer.vert) instead of being evaluated here — the fast path, not the reference's.

uniform vec3 eye;                         // camera centre, world (metres)

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_transfer;
//@COEFFICIENT_VARYINGS

out vec4 frag_color;

//@SSDF
//@DIFFUSE
//@PREFILTERED
//@MATERIAL

void main() {
    vec3 n = normalize(v_normal);
    vec3 o = normalize(eye - v_position);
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
        vec3 axis; float sharpness; float scale;
        sg_product(n, COSINE_SHARPNESS, lobe_axis, lobe_sharpness, axis, sharpness, scale);
        float fraction = fh_fraction(ssdf_at(axis), sharpness);
        vec3 gamma = prefiltered_mean(axis, sharpness) * sg_integral(sharpness);
        specular += lobe_amplitude * (COSINE_AMPLITUDE * scale * fraction) * gamma;
    }
    frag_color = vec4(diffuse_albedo() / PI * diffuse + front * specular, 1.0);
}
