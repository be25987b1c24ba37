// Spherical Gaussian helpers shared by the object and floor passes (prtar.sg).
// G(v; p, λ, μ) = μ exp(λ (v·p − 1)); every exponent is kept ≤ 0, as in prtar.sg.core.

const float PI = 3.14159265358979;
const float TWO_PI = 6.28318530717959;
const float COSINE_SHARPNESS = 2.133;   // max(0, cos) ≈ G(·; n, 2.133, 1.170)
const float COSINE_AMPLITUDE = 1.170;

// Product of two SGs (prtar.sg.core): u = λ1 p1 + λ2 p2, λm = |u|, μ scale exp(λm − λ1 − λ2).
void sg_product(vec3 p1, float s1, vec3 p2, float s2,
                out vec3 axis, out float sharpness, out float scale) {
    vec3 u = s1 * p1 + s2 * p2;
    sharpness = length(u);
    axis = sharpness > 1e-6 * max(1.0, s1 + s2) ? u / sharpness : p1;
    scale = exp(sharpness - s1 - s2);
}

// ∫_S² G(·; p, λ, 1) = 2π (1 − e^(−2λ)) / λ.
float sg_integral(float sharpness) {
    return sharpness < 1e-6 ? 4.0 * PI : TWO_PI * (1.0 - exp(-2.0 * sharpness)) / sharpness;
}

// Lobe tables (prtar.sg.table.LobeTable): values over (warped angle θ, ln λ), uploaded with
// width = n_λ and height = n_θ and sampled at texel centres, so GL_LINEAR reproduces the
// table's bilinear lookup. Warp w(θ) = asinh(θ / ε) + θ / δ.
//   range = (w(θ_lo), w(θ_hi), ln λ_lo, ln λ_hi);  shape = (n_θ, n_λ, ε, 1/δ)
float table_lookup(sampler2D table, vec4 range, vec4 shape, float theta, float sharpness) {
    float w = asinh(theta / shape.z) + theta * shape.w;
    float x = clamp((w - range.x) / (range.y - range.x), 0.0, 1.0) * (shape.x - 1.0);
    float y = clamp((log(sharpness) - range.z) / (range.w - range.z), 0.0, 1.0)
              * (shape.y - 1.0);
    return textureLod(table, vec2((y + 0.5) / shape.y, (x + 0.5) / shape.x), 0.0).r;
}

// The f_h table (prtar.sg.visibility.FhTable): visible fraction F = f_h(θd, λ) / ∫G.
uniform sampler2D fh_table;
uniform vec4 fh_range;
uniform vec4 fh_shape;

float fh_fraction(float theta_d, float sharpness) {
    return table_lookup(fh_table, fh_range, fh_shape, theta_d, sharpness);
}
