// Options of the object program that default to off (object.vert and object.frag).
// SAMPLE_SHADING: varyings qualified `sample` (GL_ARB_gpu_shader5): interpolated at, and the
// fragment shader run for, every sample.
#ifndef SAMPLE_SHADING
#define SAMPLE_SHADING 0
#endif
#ifndef SPECULAR_AA
#define SPECULAR_AA 0
#endif
// SPECULAR_AA_SHARED: the specular AA taps share the centre lobes' SSDF lookup (1, the
// default) or each looks its own up (0: specular_aa="full")
#ifndef SPECULAR_AA_SHARED
#define SPECULAR_AA_SHARED 1
#endif
// SPECULAR_AA_TAP_COUNT: 4 taps across the pixel, or 1 (specular_aa="lobe": one lobe widened
// by the whole pixel's spread, the cheapest)
#ifndef SPECULAR_AA_TAP_COUNT
#define SPECULAR_AA_TAP_COUNT 4
#endif
#if SAMPLE_SHADING
#define PER_SAMPLE sample
#else
#define PER_SAMPLE
#endif
