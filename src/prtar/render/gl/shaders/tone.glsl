// Tone mapping (prtar.render.tone): the operators of prtar.render.tone.OPERATORS, picked by
// tone_operator (prtar.render.tone.GLSL_INDEX); display.frag and composite.frag use them.
uniform int tone_operator;         // prtar.render.tone.GLSL_INDEX: 0 clip, 1 reinhard, 2 neutral,
                                   // 3 agx

// Khronos PBR Neutral (its reference implementation; prtar.render.tone.neutral)
vec3 tone_neutral(vec3 color) {
    const float start_compression = 0.8 - 0.04;
    const float desaturation = 0.15;
    color = max(color, 0.0);
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < start_compression) return color;
    const float d = 1.0 - start_compression;
    float new_peak = 1.0 - d * d / (peak + d - start_compression);
    color *= new_peak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    return mix(color, vec3(new_peak), g);
}

// AgX, minimal form (B. Wrensch 2023; prtar.render.tone.agx): inset, log2 over the EV range,
// the contrast curve's 6th-order fit, outset, a 2.2 power back to linear
vec3 tone_agx(vec3 color) {
    const mat3 inset = mat3(
        0.842479062253094, 0.0423282422610123, 0.0423756549057051,
        0.0784335999999992, 0.878468636469772, 0.0784336,
        0.0792237451477643, 0.0791661274605434, 0.879142973793104);
    const mat3 outset = mat3(
        1.19687900512017, -0.0528968517574562, -0.0529716355144438,
        -0.0980208811401368, 1.15190312990417, -0.0980434501171241,
        -0.0990297440797205, -0.0989611768448433, 1.15107367264116);
    const float min_ev = -12.47393;
    const float max_ev = 4.026069;
    vec3 c = inset * max(color, 0.0);
    vec3 t = (clamp(log2(max(c, 1e-10)), min_ev, max_ev) - min_ev) / (max_ev - min_ev);
    vec3 t2 = t * t;
    vec3 t4 = t2 * t2;
    vec3 x = 15.5 * t4 * t2 - 40.14 * t4 * t + 31.96 * t4 - 6.868 * t2 * t + 0.4298 * t2
             + 0.1191 * t - 0.00232;
    return clamp(pow(max(outset * x, 0.0), vec3(2.2)), 0.0, 1.0);
}

vec3 tone_map(vec3 linear) {
    if (tone_operator == 3) return tone_agx(linear);
    if (tone_operator == 2) return tone_neutral(linear);
    if (tone_operator == 1) {
        vec3 x = max(linear, 0.0);
        return x / (1.0 + x);
    }
    return clamp(linear, 0.0, 1.0);
}
