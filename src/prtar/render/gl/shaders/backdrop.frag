// The backdrop: the light's own map behind the object (the web page's ?background=hdri), each
// pixel's ray direction read from the prefiltered levels (prefiltered_mean), from the
// sharpest level (blur 0) to the broadest (blur 1), linear in ln λ between.
in vec2 v_uv;
out vec4 frag_color;
uniform mat4 clip_to_world;   // the inverse of the frame's world → clip (rows in image order)
uniform vec3 eye_position;
uniform float blur;

void main() {
    vec2 ndc = vec2(v_uv.x, 1.0 - v_uv.y) * 2.0 - 1.0;   // fullscreen.vert's clip position
    vec4 far = clip_to_world * vec4(ndc, 1.0, 1.0);
    vec3 d = normalize(far.xyz / far.w - eye_position);
    float t = mix(level_log_sharpness[LEVELS - 1], level_log_sharpness[0], clamp(blur, 0.0, 1.0));
    frag_color = vec4(prefiltered_mean(d, exp(t)), 1.0);
}
