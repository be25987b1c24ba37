// Coverage anti-aliasing (antialias="coverage"): the object shaded once per pixel centre
// (shade) combined with its multisampled coverage as an MSAA resolve with one shading per
// pixel *and surface* would give: colour = Σ over covered samples of a shading / samples,
// premultiplied; α = covered / samples.
// OCCLUSION_EDGES (desktop GL: needs sampler2DMS, which GLSL ES 3.00 lacks): the coverage is
// the per-sample depth (cover_depth < 1 where covered), and a covered sample whose depth is
// off its centre's surface (beyond same_surface × the depth slope over a pixel: an occlusion
// edge inside the object, where a leg passes in front of the body) or whose centre missed the
// object (the silhouette) takes the shading of the pixel centre, among its own and its
// 8 neighbours', nearest to it in depth — the surface it is on. Without it (the web page):
// α = the resolved coverage (cover), the centre's shading for every sample, and a pixel whose
// centre missed takes the mean shading of its shaded 8-neighbours.
#ifndef OCCLUSION_EDGES
#define OCCLUSION_EDGES 0
#endif
uniform sampler2D shade;   // rgb linear, a = 1 where the centre hit the object
out vec4 frag_color;

#if OCCLUSION_EDGES
uniform sampler2D shade_depth;     // window depth of the shading (1 = the centre missed)
uniform sampler2DMS cover_depth;   // window depth per sample (1 = not covered)
uniform float same_surface;        // targets.SAME_SURFACE

float centre_depth(ivec2 q, ivec2 last) {
    return texelFetch(shade_depth, clamp(q, ivec2(0), last), 0).r;
}

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float z[COVER_SAMPLES];
    int covered = 0;
    for (int i = 0; i < COVER_SAMPLES; ++i) {
        z[i] = texelFetch(cover_depth, p, i).r;
        covered += z[i] < 1.0 ? 1 : 0;
    }
    if (covered == 0) {   // most of the object's box: nothing to resolve
        frag_color = vec4(0.0);
        return;
    }
    ivec2 last = textureSize(shade, 0) - 1;
    float zc = centre_depth(p, last);
    float tolerance = -1.0;   // the centre missed: every covered sample looks for its surface
    if (zc < 1.0) {
        // the surface's depth change over one pixel, from the nearer neighbour on each axis
        // (an edge on one side does not count; both sides off the surface: every sample is
        // its own)
        float sx = min(abs(zc - centre_depth(p - ivec2(1, 0), last)),
                       abs(centre_depth(p + ivec2(1, 0), last) - zc));
        float sy = min(abs(zc - centre_depth(p - ivec2(0, 1), last)),
                       abs(centre_depth(p + ivec2(0, 1), last) - zc));
        tolerance = same_surface * (sx + sy) + 1e-6;
    }
    vec3 own = texelFetch(shade, p, 0).rgb;
    vec3 sum = vec3(0.0);
    for (int i = 0; i < COVER_SAMPLES; ++i) {
        if (z[i] >= 1.0) continue;
        if (abs(z[i] - zc) <= tolerance) {
            sum += own;
            continue;
        }
        float best = 2.0;
        vec3 colour = vec3(0.0);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                ivec2 q = clamp(p + ivec2(dx, dy), ivec2(0), last);
                float zq = texelFetch(shade_depth, q, 0).r;
                if (zq < 1.0 && abs(zq - z[i]) < best) {
                    best = abs(zq - z[i]);
                    colour = texelFetch(shade, q, 0).rgb;
                }
            }
        sum += colour;
    }
    float a = float(covered) / float(COVER_SAMPLES);
    frag_color = vec4(sum / float(COVER_SAMPLES), a);
}
#else
uniform sampler2D cover;   // r = coverage in [0, 1]

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float a = texelFetch(cover, p, 0).r;
    vec4 c = texelFetch(shade, p, 0);
    if (c.a == 0.0 && a > 0.0) {
        vec4 sum = vec4(0.0);
        ivec2 last = textureSize(shade, 0) - 1;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                sum += texelFetch(shade, clamp(p + ivec2(dx, dy), ivec2(0), last), 0);
        c = sum.a > 0.0 ? sum / sum.a : vec4(0.0);
    }
    frag_color = vec4(c.rgb * a, a);
}
#endif
