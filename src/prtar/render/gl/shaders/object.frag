// Object pass: per-pixel PRT shading, mirroring prtar.render.shading line by line.
//   colour = a/π · (R_d + t · R_lm) + R_s,   R_d: diffuse.glsl; t · R_lm: the hybrid term,
//   per vertex (objects.py), interpolated in v_transfer
//   R_s = Σ_k μ_k F(V^d(q_k), λ_k) Γ_L(q'_k, λ_k),  (q_k, λ_k, μ_k) = cos ⊗ ρ*_k
// with F the visible fraction (the f_h table), Γ_L = prefiltered mean × ∫G and q'_k the axis
// of the lobe's visible part (lobe_visibility).
// DIFFUSE_PER_VERTEX: R_d comes interpolated from the vertices (computed once per light by
// transfer.vert) instead of being evaluated here — the fast path, not the reference's.
// SPECULAR_AA: the specular term averaged over four normals across the pixel, each BRDF lobe
// widened by the normal's spread over a quarter pixel (geometric specular anti-aliasing,
// prtar.render.shading.normal_variance / specular_aa_taps / widen_lobes).
// SAMPLE_SHADING: inputs interpolated, and the shader run, per sample (desktop GL with
// GL_ARB_gpu_shader5; the exact anti-aliasing where the budget allows).

uniform vec3 eye;                         // camera centre, world (metres)
// the floor's radiance that each lobe's part below the horizon reflects (prtar.render.indirect:
// the floor as the object sees it; 0: a black floor, closed as the SSDF closes it)
uniform vec3 floor_radiance;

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
float normal_variance(vec3 dx, vec3 dy) {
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

// shading.lobe_visibility: V^d at a lobe's axis and the offset to the axis of the lobe's
// visible part, tan(s) g, s = min(σ φ(θ/σ) / F(θ, λ), VISIBLE_SHIFT_MAX), σ = 1/√λ — the
// mean of the lobe cut by a straight boundary at V^d — where |θ| < VISIBLE_SHIFT_RANGE σ.
// g, the unit gradient of V^d in the tangent plane, is taken once per point (`gradient`:
// 0 not yet, 1 taken) at its first lobe within range, by forward differences of the SSDF's
// leading components (ssdf_at_coarse); 0 where |∇V^d| ≤ ½. VISIBLE_PART 0: no offset (the
// lobe's own axis, shading's visible_part=False).
void lobe_visibility(vec3 axis, float sharpness, inout int gradient, inout vec3 g,
                     out float theta, out vec3 offset) {
    theta = ssdf_at(axis);
    offset = vec3(0.0);
    float sigma = 1.0 / sqrt(sharpness);
    if (VISIBLE_PART == 0 || !(abs(theta) < VISIBLE_SHIFT_RANGE * sigma)) return;
    if (gradient == 0) {
        vec3 ref = abs(axis.z) < 0.9 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
        vec3 t1 = normalize(cross(ref, axis));
        vec3 t2 = cross(axis, t1);
        float h = SSDF_GRADIENT_STEP;
        float at = ssdf_at_coarse(axis);   // the leading components only (a direction)
        float d1 = (ssdf_at_coarse(normalize(axis + h * t1)) - at) / h;
        float d2 = (ssdf_at_coarse(normalize(axis + h * t2)) - at) / h;
        g = d1 * t1 + d2 * t2;
        float len = length(g);
        g = len > 0.5 ? g / len : vec3(0.0);
        gradient = 1;
    }
    float a = theta / sigma;
    float mills = exp(-0.5 * a * a) * 0.3989422804014327;   // φ(a) = e^(−a²/2)/√(2π)
    float s = min(sigma * mills / max(fh_fraction(theta, sharpness), 1e-6), VISIBLE_SHIFT_MAX);
    offset = tan(s) * g;
}

// ---- the lobe loop --------------------------------------------------------------------------
// One loop (specular_at) calls one evaluation per lobe; what the modes change sits in the two
// small functions it calls, chosen by the defines (Filament's brdf.fs dispatch):
//   cosine_lobe: lobe k ⊗ cos, each lobe widened under SPECULAR_AA (widen_lobe)
//   lobe_light:  V^d and the visible part's offset, looked up (lobe_visibility), or under
//                SPECULAR_AA_SHARED the centre normal's, looked up once per pixel
// `pass` is a constant at each call, so each call compiles to its own part of the loop:
const int EVALUATE = 0;   // R_s at the normal
const int LOOK_UP = 1;    // SPECULAR_AA_SHARED's centre pass: the lookups only, kept for the taps

#if SPECULAR_AA && SPECULAR_AA_SHARED
// V^d and the visible part of each lobe looked up once, at the centre normal's lobes
// (shading.shade: the taps share them; a lookup is most of a lobe's texture fetches)
float centre_theta[SPECULAR_LOBES];
vec3 centre_offset[SPECULAR_LOBES];
#endif

// The product of the BRDF's lobe k at n (amplitude: its μ) with the cosine: axis, sharpness
// and scale (sg_product); under SPECULAR_AA the lobe widened by `variance` first, except in
// the LOOK_UP pass (the centre's own lobes).
void cosine_lobe(int k, vec3 n, vec3 o, float variance, int pass, out vec3 axis,
                 out float sharpness, out vec3 amplitude, out float scale) {
    vec3 lobe_axis; float lobe_sharpness;
    specular_lobe(k, n, o, lobe_axis, lobe_sharpness, amplitude);
#if SPECULAR_AA
    if (pass == EVALUATE) widen_lobe(o, lobe_axis, variance, lobe_sharpness, amplitude);
#endif
    sg_product(n, COSINE_SHARPNESS, lobe_axis, lobe_sharpness, axis, sharpness, scale);
}

// V^d at lobe k's axis and the offset to its visible part (lobe_visibility); under
// SPECULAR_AA_SHARED the centre's, which the LOOK_UP pass looks up and keeps.
void lobe_light(int k, vec3 axis, float sharpness, int pass, inout int gradient, inout vec3 g,
                out float theta, out vec3 offset) {
#if SPECULAR_AA && SPECULAR_AA_SHARED
    if (pass == LOOK_UP) {
        lobe_visibility(axis, sharpness, gradient, g, centre_theta[k], centre_offset[k]);
    }
    theta = centre_theta[k];
    offset = centre_offset[k];
#else
    lobe_visibility(axis, sharpness, gradient, g, theta, offset);
#endif
}

// R_s at shading normal n (shading.specular_radiance), each lobe widened by `variance` under
// SPECULAR_AA; none where the view is behind n (materials' _front: n·o > 0). The LOOK_UP pass
// returns nothing of use: it only fills centre_theta / centre_offset.
vec3 specular_at(vec3 n, vec3 o, float variance, int pass) {
    vec3 specular = vec3(0.0);
    int gradient = 0;   // lobe_visibility's gradient of V^d: taken once per point
    vec3 g = vec3(0.0);
    for (int k = 0; k < SPECULAR_LOBES; ++k) {
        vec3 axis; float sharpness; vec3 amplitude; float scale;
        cosine_lobe(k, n, o, variance, pass, axis, sharpness, amplitude, scale);
        float theta; vec3 offset;
        lobe_light(k, axis, sharpness, pass, gradient, g, theta, offset);
        if (pass == EVALUATE) {
            float fraction = fh_fraction(theta, sharpness);
            vec3 gamma = prefiltered_mean(normalize(axis + offset), sharpness)
                         * sg_integral(sharpness);
            specular += amplitude * (COSINE_AMPLITUDE * scale * fraction) * gamma;
            // shading.floor_reflection: the lobe's part below the horizon sees the floor
            float below = 1.0 - fh_fraction(asin(clamp(axis.z, -1.0, 1.0)), sharpness);
            specular += amplitude * (COSINE_AMPLITUDE * scale * below * sg_integral(sharpness))
                        * floor_radiance;
        }
    }
    return dot(n, o) > 0.0 ? specular : vec3(0.0);
}

void main() {
    vec3 n = normalize(v_normal);
#if NORMAL_MAP
    n = perturb_normal(n, v_tangent, v_uv);   // the reference's material.shading_normals
#endif
    vec3 o = normalize(eye - v_position);
#if SPECULAR_AA
    vec3 dndx = dFdx(n);   // derivatives in uniform control flow
    vec3 dndy = dFdy(n);
#endif
    material_setup(v_uv);

#if DIFFUSE_PER_VERTEX
    vec3 diffuse = max(v_transfer, 0.0);  // R_d + t · R_lm at the vertices; irradiance ≥ 0
#else
    // v_transfer = t · R_lm; irradiance ≥ 0 (shading.diffuse_transfer says why)
    vec3 diffuse = max(diffuse_transfer(n) + v_transfer, 0.0);
#endif

#if SPECULAR_AA
    // shading.specular_aa_taps: the mean over the centres of the pixel's four quarters
    // (offsets ±¼ pixel, shading.SPECULAR_AA_TAPS), each lobe widened by its quarter's σ²/4
    float variance = normal_variance(dndx, dndy) / float(SPECULAR_AA_TAP_COUNT);
#if SPECULAR_AA_SHARED
    specular_at(n, o, 0.0, LOOK_UP);   // the centre's lookups, shared by the taps
#endif
    vec3 specular = vec3(0.0);
    for (int t = 0; t < SPECULAR_AA_TAP_COUNT; ++t) {
        // 4 taps: (∓¼, −¼), (∓¼, +¼); 1 tap ("lobe"): the centre itself
        float a = SPECULAR_AA_TAP_COUNT == 1 ? 0.0 : ((t == 0 || t == 2) ? -0.25 : 0.25);
        float b = SPECULAR_AA_TAP_COUNT == 1 ? 0.0 : (t < 2 ? -0.25 : 0.25);
        vec3 tap = normalize(n + a * dndx + b * dndy);
        specular += specular_at(tap, o, variance, EVALUATE) / float(SPECULAR_AA_TAP_COUNT);
    }
#else
    vec3 specular = specular_at(n, o, 0.0, EVALUATE);
#endif
    vec3 colour = diffuse_albedo() / PI * diffuse + specular;
#if EMISSIVE
    colour += material_emission(v_uv);   // the reference's material.emission
#endif
    frag_color = vec4(colour, 1.0);
}
