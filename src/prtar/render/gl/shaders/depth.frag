// Depth pre-pass (colour masked) and coverage (α = 1 per covered sample).
out vec4 frag_color;
void main() { frag_color = vec4(1.0); }
