// The normalised prefiltered radiance Γ̄(p, λ) (prtar.lighting.prefilter.lookup): bilinear in
// direction (seam-padded faces, like envmap.sample_cube), linear in ln λ, clamped to the
// levels' range. All levels sit in one 2-D array texture (layout.level_layers): level i (in
// ascending λ) face f is layer 6i + f, its padded (R_i + 2)² texels at the layer's corner.
// One array lets the shader pick the two bracketing levels arithmetically: 2 fetches, no
// branches over samplers (a software rasteriser would run every branch's fetches).
uniform sampler2DArray prefiltered_levels;
uniform float level_log_sharpness[LEVELS];   // ascending ln λ
uniform float level_resolution[LEVELS];      // R per level, same order
uniform float level_padded_size;             // P, the layers' edge in texels

// prtar.sg.grids.cube_face_coords: face and (s, t) ∈ [0, 1] of a direction
void cube_face(vec3 d, out int face, out vec2 st) {
    vec3 a = abs(d);
    float sc; float tc; float ma;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x >= 0.0 ? 0 : 1; sc = d.x >= 0.0 ? -d.z : d.z; tc = -d.y; ma = a.x;
    } else if (a.y >= a.z) {
        face = d.y >= 0.0 ? 2 : 3; sc = d.x; tc = d.y >= 0.0 ? d.z : -d.z; ma = a.y;
    } else {
        face = d.z >= 0.0 ? 4 : 5; sc = d.z >= 0.0 ? d.x : -d.x; tc = -d.y; ma = a.z;
    }
    st = 0.5 * (vec2(sc, tc) / max(ma, 1e-30) + 1.0);
}

vec3 level_sample(int level, int face, vec2 st) {
    // padded texel j + 1 holds face texel j: centre of face texel j at s·R = j + ½
    vec2 uv = (st * level_resolution[level] + 1.0) / level_padded_size;
    return textureLod(prefiltered_levels, vec3(uv, float(6 * level + face)), 0.0).rgb;
}

vec3 prefiltered_mean(vec3 d, float sharpness) {
    float t = clamp(log(sharpness), level_log_sharpness[0], level_log_sharpness[LEVELS - 1]);
    int upper = 0;
    for (int i = 0; i < LEVELS; ++i) upper += level_log_sharpness[i] <= t ? 1 : 0;
    upper = clamp(upper, 1, LEVELS - 1);
    int lower = upper - 1;
    float frac = (t - level_log_sharpness[lower])
                 / (level_log_sharpness[upper] - level_log_sharpness[lower]);
    int face; vec2 st;
    cube_face(d, face, st);
    return mix(level_sample(lower, face, st), level_sample(upper, face, st), frac);
}
