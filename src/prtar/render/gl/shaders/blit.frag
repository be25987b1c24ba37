// The rectangle's texture (texel row 0 = the image's top row) at an opacity.
uniform sampler2D image;
uniform float opacity;
in vec2 uv;
out vec4 color;
void main() { vec4 c = texture(image, uv); color = vec4(c.rgb, c.a * opacity); }
