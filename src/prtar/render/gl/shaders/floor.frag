// Floor pass: the cast-shadow ratio (prtar.render.shading): lighting of the floor point with the
// object's occlusion over lighting without it, by the same SG ⊗ SSDF machinery.
uniform vec4 light_lobes[MAX_LOBES];
uniform vec3 light_amplitude[MAX_LOBES];
uniform int light_count;
uniform sampler2DArray floor_coefficients;   // layer i = coefficients 4i..4i+3 over the grid

uniform vec2 floor_count;    // (gx, gy)
uniform vec2 map_size;       // (M, N): ratio-map mode renders texel (j, i) at grid index
                             // (j (gx − 1)/(M − 1), i (gy − 1)/(N − 1))
in vec2 v_grid;
out vec4 frag_ratio;

//@FLOOR_SSDF

void main() {
#if FLOOR_MAP
    vec2 grid = ((gl_FragCoord.xy - 0.5) * (floor_count - 1.0) / (map_size - 1.0) + 0.5)
                / floor_count;
#else
    vec2 grid = v_grid;
#endif
    //@FLOOR_COEFFICIENTS
    vec3 up = vec3(0.0, 0.0, 1.0);
    float shadowed = 0.0;
    float open = 0.0;
    for (int j = 0; j < light_count; ++j) {
        vec3 axis; float sharpness; float scale;
        sg_product(up, COSINE_SHARPNESS, light_lobes[j].xyz, light_lobes[j].w,
                   axis, sharpness, scale);
        // Rec. 709 luminance of the lobe's RGB amplitude (shading.LUMINANCE)
        float weight = dot(light_amplitude[j], vec3(0.2126, 0.7152, 0.0722)) * COSINE_AMPLITUDE
                       * scale * sg_integral(sharpness);
        // Without the object the floor point sees its upper hemisphere: θ = asin(p·ẑ).
        float theta_open = asin(clamp(axis.z, -1.0, 1.0));
        shadowed += weight * fh_fraction(floor_ssdf_at(axis), sharpness);
        open += weight * fh_fraction(theta_open, sharpness);
    }
    float ratio = open > 0.0 ? shadowed / open : 1.0;
    // Fade to 1 over the grid's outer FLOOR_FADE on each side (shading.floor_edge_weight).
    vec2 u = (grid * floor_count - 0.5) / max(floor_count - 1.0, vec2(1.0));
    vec2 e2 = min(u, 1.0 - u);
    float keep = smoothstep(0.0, FLOOR_FADE, min(e2.x, e2.y));
    frag_ratio = vec4(1.0 - keep * (1.0 - ratio), 0.0, 0.0, 1.0);
}
