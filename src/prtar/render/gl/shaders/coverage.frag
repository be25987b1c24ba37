// Coverage anti-aliasing (antialias="coverage"): the object shaded once per pixel centre
// (shade, α ∈ {0, 1}) and its multisampled coverage (cover) are combined as an MSAA resolve
// with one shading per pixel would give: colour = shading × coverage, premultiplied. A pixel
// whose centre missed the object but whose samples did not takes the mean shading of its
// shaded 8-neighbours (MSAA would have shaded it at a sample inside the object).
uniform sampler2D shade;   // rgb linear, a = 1 where the centre hit the object
uniform sampler2D cover;   // r = coverage in [0, 1]
out vec4 frag_color;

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
