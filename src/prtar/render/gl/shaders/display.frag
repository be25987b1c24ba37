// Display pass: composite in linear light, then encode sRGB (prtar.render.composite):
//   out = background × floor_ratio × (1 − α) + color   (color is premultiplied by α).
// The render targets hold image row 0 at texture row 0 (see GLRenderer).
uniform sampler2D color_alpha;     // resolved object colour (premultiplied, linear) and α
uniform sampler2D floor_ratio;     // resolved floor shadow ratio
uniform vec3 background;           // linear RGB behind everything
uniform float exposure;            // linear scale before encoding

in vec2 v_uv;
out vec4 frag_color;

vec3 linear_to_srgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
    vec2 st = v_uv;   // fullscreen.vert already puts v = 0 at the window's top
    vec4 object = texture(color_alpha, st);
    float ratio = texture(floor_ratio, st).r;
    vec3 linear = background * ratio * (1.0 - object.a) + object.rgb;
    frag_color = vec4(linear_to_srgb(exposure * linear), 1.0);
}
