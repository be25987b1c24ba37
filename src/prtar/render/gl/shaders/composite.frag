// AR composite pass (prtar.ar.compose): the camera frame, the object and the floor's shadow
// ratio, each canvas pixel shown where the lens puts it (prtar.ar.lens), composited by the
// rule of prtar.render.composite with the exposure (and tone_operator, tone.glsl) on the
// object only, and sRGB-encoded.
// Output row 0 (GL's bottom row, the first row read back) is image row 0, as in the
// renderer's targets.
uniform sampler2D frame;        // camera frame, sRGB 8-bit, texel row 0 = image row 0
uniform sampler2D color_alpha;  // object: premultiplied linear colour, α (canvas size)
uniform sampler2D floor_ratio;  // floor shadow ratio (canvas size; not floor_in_pass)
uniform sampler2D lens;         // canvas pixel shown at each output pixel (use_lens)
uniform bool use_lens;
uniform vec2 canvas;            // canvas size, pixels
uniform vec4 object_rect;       // canvas pixels x0, y0, x1, y1 where color_alpha is valid
uniform vec3 exposure;          // radiance -> display-linear, per channel
uniform bool shadow;            // darken the background by the floor ratio
// floor_in_pass: the floor ratio looked up here (FloorLookup) instead of a floor pass
uniform bool floor_in_pass;
uniform mat3 pixel_to_floor;    // canvas pixel (OpenCV u, v, 1) -> world floor (x, y, 1) ~
uniform sampler2D floor_axis;   // (n, 1) RG: grid column of x, grid row of y (linear)
uniform vec4 floor_extent;      // x0, y0, x1, y1: the first and last receivers (metres)
uniform float floor_axis_size;  // n
uniform sampler2D floor_ratio_grid;  // (gx, gy) RGB, texel centres on the grid points
uniform vec2 floor_count;       // (gx, gy)
uniform float floor_fade;       // prtar.render.shading.FLOOR_FADE
out vec4 frag_color;

// The floor pass's ratio (floor.vert/floor.frag: the receivers' grid index, piecewise linear
// in position per axis as prtar.render.shading.floor_grid_coords, the grid's bilinear
// fetch, the fade to 1 at its edge) where the canvas pixel's ray meets z = 0; 1 off the grid.
// RGB: coloured light casts coloured shadows.
vec3 floor_ratio_at(vec2 p) {
    vec3 h = pixel_to_floor * vec3(p - 0.5, 1.0);
    if (h.z <= 0.0) return vec3(1.0);  // the ray meets the floor's plane behind the camera
    vec2 t = (h.xy / h.z - floor_extent.xy) / (floor_extent.zw - floor_extent.xy);
    if (any(lessThan(t, vec2(0.0))) || any(greaterThan(t, vec2(1.0)))) return vec3(1.0);
    vec2 s = (t * (floor_axis_size - 1.0) + 0.5) / floor_axis_size;
    vec2 index = vec2(texture(floor_axis, vec2(s.x, 0.5)).r,
                      texture(floor_axis, vec2(s.y, 0.5)).g);
    vec3 ratio = texture(floor_ratio_grid, (index + 0.5) / floor_count).rgb;
    return floor_faded(ratio, index / max(floor_count - 1.0, vec2(1.0)), floor_fade);
}
void main() {
    ivec2 ij = ivec2(gl_FragCoord.xy);
    vec3 background = srgb_to_linear(texelFetch(frame, ij, 0).rgb);
    // the canvas position shown here; without a lens the texel itself (no filtering)
    vec2 p = use_lens ? texelFetch(lens, ij, 0).xy + 0.5 : gl_FragCoord.xy;
    bool on_object = all(greaterThanEqual(p, object_rect.xy - 1.0))
                     && all(lessThanEqual(p, object_rect.zw + 1.0));
    vec4 object = vec4(0.0);
    vec3 ratio = vec3(1.0);
    if (use_lens) {
        if (on_object) object = texture(color_alpha, p / canvas);
        if (shadow && !floor_in_pass) ratio = texture(floor_ratio, p / canvas).rgb;
    } else {
        if (on_object) object = texelFetch(color_alpha, ij, 0);
        if (shadow && !floor_in_pass) ratio = texelFetch(floor_ratio, ij, 0).rgb;
    }
    // the floor's own ratio behind the object's silhouette too, as the floor pass draws it
    if (shadow && floor_in_pass) ratio = floor_ratio_at(p);
    // the object exposed to display-linear; a tone map other than clip (tone.glsl) on its
    // un-premultiplied colour only, so that the camera's own pixels stay as they are
    vec3 shown = exposure * object.rgb;
    if (tone_operator != 0) {
        shown = object.a > 0.0 ? object.a * tone_map(shown / object.a) : vec3(0.0);
    }
    vec3 linear = shown + (1.0 - object.a) * ratio * background;
    frag_color = vec4(linear_to_srgb(linear), 1.0);
}
