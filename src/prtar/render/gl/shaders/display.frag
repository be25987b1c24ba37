// Display pass: composite in linear light, expose, tone-map, then encode sRGB
// (prtar.render.composite, prtar.render.tone):
//   out = background × floor_ratio × (1 − α) + color   (color is premultiplied by α).
// The render targets hold image row 0 at texture row 0 (see GLRenderer).
uniform sampler2D color_alpha;     // resolved object colour (premultiplied, linear) and α
uniform sampler2D floor_ratio;     // resolved RGB floor shadow ratio
uniform vec3 background;           // linear RGB behind everything
#ifdef BACKGROUND_MAP
// a photo instead (the web viewer's composite): linear RGB (an sRGB texture decodes on
// sampling), its top row at t = 0 like the targets' image rows
uniform sampler2D background_map;
#endif
uniform float exposure;            // linear scale before the tone mapping
uniform int tone_operator;         // prtar.render.tone.GLSL_INDEX: 0 clip, 1 reinhard, 2 neutral,
                                   // 3 agx

in vec2 v_uv;
out vec4 frag_color;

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

void main() {
    vec2 st = v_uv;   // fullscreen.vert already puts v = 0 at the window's top
    vec4 object = texture(color_alpha, st);
    vec3 ratio = texture(floor_ratio, st).rgb;
#ifdef BACKGROUND_MAP
    vec3 back = texture(background_map, st).rgb;
#else
    vec3 back = background;
#endif
    vec3 linear = back * ratio * (1.0 - object.a) + object.rgb;
#ifdef PASSTHROUGH
    // the background is seen through instead (a WebXR passthrough layer, premultiplied):
    // the object's colour, α = 1 − ratio (1 − α_object), so the feed comes out as
    // colour + (1 − α_object) · ratio · feed, the composite above — with one α for the three
    // channels, the ratio's Rec. 709 luminance (a coloured shadow cannot tint the feed)
    float grey = dot(ratio, vec3(0.2126, 0.7152, 0.0722));
    frag_color = vec4(linear_to_srgb(tone_map(exposure * object.rgb)), 1.0 - grey * (1.0 - object.a));
#else
    frag_color = vec4(linear_to_srgb(tone_map(exposure * linear)), 1.0);
#endif
}
