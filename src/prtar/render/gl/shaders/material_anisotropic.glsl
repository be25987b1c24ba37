// prtar.materials.Ward and AshikhminShirley: the NDF fitted once as SPECULAR_LOBES isotropic
// SGs in the local frame (t, b, n) (lobes.fit_anisotropic_ndf); per point each lobe is
// rotated into the frame, warped about its own axis (lobes.warp) and multiplied by M_o at the
// warped axis (lobes.anisotropic_lobes). Without tangents t = normalize(ẑ × n)
// (x̂ × n within ~8° of ±ẑ), b = n × t (lobes.tangent_frame).
uniform vec3 m_kd;
uniform vec3 m_ks;
uniform vec3 m_local_axes[SPECULAR_LOBES];
uniform float m_local_sharpness[SPECULAR_LOBES];
uniform float m_local_amplitude[SPECULAR_LOBES];
uniform int m_ashikhmin;        // 0: Ward, 1: Ashikhmin-Shirley
uniform float m_alpha_x;        // Ward
uniform float m_alpha_y;
uniform float m_nu;             // Ashikhmin-Shirley
uniform float m_nv;
uniform vec3 m_f0;

void material_setup(vec2 uv) {}

vec3 diffuse_albedo() { return m_kd; }

void specular_lobe(int k, vec3 n, vec3 o, out vec3 axis, out float sharpness, out vec3 amplitude) {
    vec3 t; vec3 b;
    tangent_frame(n, t, b);
    vec3 local = m_local_axes[k];
    vec3 axis_d = local.x * t + local.y * b + local.z * n;
    warp_lobe(o, axis_d, m_local_sharpness[k], axis, sharpness);
    float ci = max(dot(axis, n), GRAZING_COS);
    float co = max(dot(o, n), GRAZING_COS);
    vec3 mo;
    if (m_ashikhmin == 0) {
        mo = vec3(1.0 / (4.0 * PI * m_alpha_x * m_alpha_y * sqrt(ci * co)));
    } else {
        float hi = max(dot(axis_d, o), GRAZING_COS);
        mo = schlick_fresnel(m_f0, hi)
             * (sqrt((m_nu + 1.0) * (m_nv + 1.0)) / (8.0 * PI * hi * max(ci, co)));
    }
    amplitude = m_ks * m_local_amplitude[k] * mo;
}
