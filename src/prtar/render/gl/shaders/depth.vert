// Depth pre-pass and multisampled coverage: positions only.
uniform mat4 world_to_clip;
in vec3 in_position;
void main() { gl_Position = world_to_clip * vec4(in_position, 1.0); }
