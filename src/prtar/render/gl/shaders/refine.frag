// Adaptive supersampling (refine.py): the pixels one shading cannot stand for, shaded again
// on an f × f grid. Four stages of full-screen passes (STAGE):
//   1 stats   (pixels): r = |c|², g = 1 where covered — mipmapped to the object's RMS colour
//   2 mask    (pixels): r = 1 where the resolved colour differs from a neighbour's by more
//                       than threshold × that RMS (a highlight, an occlusion edge, the rim)
//   3 depth   (texels of the fine tile): window depth 1 where the pixel is refined, 0 where
//                       not, so that the object's fine draw is depth-rejected there; colour 0
//   4 resolve (pixels): refined: the mean of its f × f fine texels (premultiplied, α = the
//                       covered share); else the first resolve's colour
out vec4 frag_color;

#if STAGE == 1
uniform sampler2D color;   // the first resolve: premultiplied rgb, α
void main() {
    vec4 c = texelFetch(color, ivec2(gl_FragCoord.xy), 0);
    frag_color = vec4(dot(c.rgb, c.rgb), c.a > 0.0 ? 1.0 : 0.0, 0.0, 0.0);
}
#elif STAGE == 2
uniform sampler2D color;
uniform sampler2D stats;   // STAGE 1's output, mipmapped
uniform float top_level;   // its 1 × 1 level
uniform float threshold;   // refine.THRESHOLD
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(color, 0) - 1;
    vec2 mean = textureLod(stats, vec2(0.5), top_level).rg;   // (Σ|c|², Σ covered) / N
    float limit = mean.y > 0.0 ? threshold * threshold * mean.x / mean.y : 0.0;
    vec3 c = texelFetch(color, p, 0).rgb;
    float most = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            vec3 d = texelFetch(color, clamp(p + ivec2(dx, dy), ivec2(0), last), 0).rgb - c;
            most = max(most, dot(d, d));
        }
    frag_color = vec4(most > limit ? 1.0 : 0.0);
}
#elif STAGE == 3
uniform sampler2D mask;    // STAGE 2's output
uniform ivec2 origin;      // the tile's first pixel
void main() {
    ivec2 p = origin + ivec2(gl_FragCoord.xy) / FACTOR;
    gl_FragDepth = texelFetch(mask, p, 0).r > 0.5 ? 1.0 : 0.0;
    frag_color = vec4(0.0);
}
#else
uniform sampler2D color;
uniform sampler2D mask;
uniform sampler2D fine;    // the tile's texels: rgb, a = 1 where the object was hit
uniform ivec2 origin;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    if (texelFetch(mask, p, 0).r < 0.5) {
        frag_color = texelFetch(color, p, 0);
        return;
    }
    ivec2 q = (p - origin) * FACTOR;
    vec4 sum = vec4(0.0);
    for (int j = 0; j < FACTOR; ++j)
        for (int i = 0; i < FACTOR; ++i)
            sum += texelFetch(fine, q + ivec2(i, j), 0);
    frag_color = sum / float(FACTOR * FACTOR);
}
#endif
