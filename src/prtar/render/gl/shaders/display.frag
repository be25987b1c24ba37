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
// tone_operator, tone_map: tone.glsl

in vec2 v_uv;
out vec4 frag_color;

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
