// Adaptive supersampling (refine.py): the pixels one shading cannot stand for, shaded again
// on an f × f grid. Five stages of full-screen passes (STAGE), run 1, 5, 2, 3, 4:
//   1 stats   (blocks): the sums of |c|² and of the covered pixels over each STATS_BLOCK ×
//                       STATS_BLOCK block of the object's box
//   5 total   (one texel): those sums summed — (Σ|c|², N covered), exact: the object's mean
//                       |c|² is their ratio
//   2 mask    (pixels): r = 1 where the resolved colour differs from a neighbour's by more
//                       than threshold × that RMS (a highlight, an occlusion edge, the rim),
//                       or where a neighbour's centre lies on another surface (its depth off
//                       the pixel's plane by more than same_surface × the slope: an
//                       occlusion edge, however alike the two surfaces' colours)
//   3 depth   (texels of the fine tile): window depth 1 where the pixel is refined, 0 where
//                       not, so that the object's fine draw is depth-rejected there; colour 0
//   4 resolve (pixels): refined: the mean of its f × f fine texels (premultiplied, α = the
//                       covered share); else the first resolve's colour
out vec4 frag_color;

#if STAGE == 1
uniform sampler2D color;   // the first resolve: premultiplied rgb, α
uniform ivec4 box;         // the object's box: x, y, w, h (pixels)
void main() {
    ivec2 first = ivec2(gl_FragCoord.xy) * STATS_BLOCK;
    vec2 sum = vec2(0.0);
    for (int j = 0; j < STATS_BLOCK; ++j)
        for (int i = 0; i < STATS_BLOCK; ++i) {
            ivec2 o = first + ivec2(i, j);
            if (o.x >= box.z || o.y >= box.w) continue;
            vec4 c = texelFetch(color, box.xy + o, 0);
            sum += vec2(dot(c.rgb, c.rgb), c.a > 0.0 ? 1.0 : 0.0);
        }
    frag_color = vec4(sum, 0.0, 0.0);
}
#elif STAGE == 5
uniform sampler2D stats;   // STAGE 1's block sums
uniform ivec2 count;       // how many blocks a side hold them
void main() {
    vec2 sum = vec2(0.0);
    for (int j = 0; j < count.y; ++j)
        for (int i = 0; i < count.x; ++i) sum += texelFetch(stats, ivec2(i, j), 0).rg;
    frag_color = vec4(sum, 0.0, 0.0);
}
#elif STAGE == 2
uniform sampler2D color;
uniform sampler2D total;   // STAGE 5's one texel
uniform float threshold;   // refine.THRESHOLD
uniform sampler2D depth;   // window depth at the pixel centres (1 = the centre missed)
uniform float same_surface;   // refine.SAME_SURFACE (0: no depth test)

float depth_at(ivec2 q, ivec2 last) {
    return texelFetch(depth, clamp(q, ivec2(0), last), 0).r;
}

// whether a neighbour's centre is on another surface than p's, p's centre being on the
// object (a neighbour that missed it is left to the contrast test and the coverage samples:
// the silhouette): the pair's depth difference against the surface's depth change over one
// pixel, from the nearer neighbour on each axis, the smaller of the two pixels' (so the test
// is symmetric: the pixels on both sides of an edge are marked)
bool edge_at(ivec2 p, ivec2 last) {
    float z[25];   // the 5 × 5 neighbourhood's depths, row-major around p
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) z[5 * j + i] = depth_at(p + ivec2(i - 2, j - 2), last);
    vec2 slope[9];   // (sx, sy) of the 3 × 3 pixels
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            int c = 5 * (j + 1) + (i + 1);
            slope[3 * j + i] = vec2(min(abs(z[c] - z[c - 1]), abs(z[c + 1] - z[c])),
                                    min(abs(z[c] - z[c - 5]), abs(z[c + 5] - z[c])));
        }
    float zp = z[12];
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            float q = z[5 * (j + 1) + (i + 1)];
            if (q >= 1.0) continue;
            vec2 s = min(slope[4], slope[3 * j + i]);
            float tolerance = same_surface * (float(abs(i - 1)) * s.x + float(abs(j - 1)) * s.y);
            if (abs(q - zp) > tolerance + 1e-6) return true;
        }
    return false;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(color, 0) - 1;
    vec2 sums = texelFetch(total, ivec2(0), 0).rg;   // (Σ|c|², N covered)
    float limit = sums.y > 0.0 ? threshold * threshold * sums.x / sums.y : 0.0;
    vec3 c = texelFetch(color, p, 0).rgb;
    float most = 0.0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            vec3 d = texelFetch(color, clamp(p + ivec2(dx, dy), ivec2(0), last), 0).rgb - c;
            most = max(most, dot(d, d));
        }
    // the depth test only where the contrast test has not decided and the centre is on
    // the object (most of the box is neither: it is the costlier test, 25 fetches)
    bool refine = most > limit;
    if (!refine && same_surface > 0.0 && depth_at(p, last) < 1.0) refine = edge_at(p, last);
    frag_color = vec4(refine ? 1.0 : 0.0);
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
