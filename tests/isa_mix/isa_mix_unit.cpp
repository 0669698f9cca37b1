// One translation unit of tests/isa_mix, compiled once per flag set with -DISA_MIX_UNIT=<name>
// (default flags; GYRO_BATCH_SCALAR; -mavx2 -mfma; -march=native). It reports the addresses of
// its gyro::rotate<float> and gyro::batch_isa: taking an address emits the function under its
// mangled name, so if two units shared names for different bodies, the linker would keep one
// and the addresses would be equal (and a unit could run another unit's instructions). The same
// for gyro::skin_linear<float, std::uint16_t> (skin.hpp: in the same inline namespace), whose
// results and skin_dual_quat's are compared with the scalar loops of the same unit.
#include <gyro/batch.hpp>
#include <gyro/skin.hpp>

#include "isa_mix.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#define ISA_MIX_STR2(x) #x
#define ISA_MIX_STR(x) ISA_MIX_STR2(x)
#define ISA_MIX_CAT2(a, b) a##b
#define ISA_MIX_CAT(a, b) ISA_MIX_CAT2(a, b)

namespace {

const char* expected_isa() {
#if defined(GYRO_BATCH_SCALAR)
    return "scalar";
#elif (defined(__x86_64__) || defined(__i386__)) && defined(__AVX512F__) &&                        \
    !defined(GYRO_BATCH_NO_AVX512)
    return "avx512";
#elif (defined(__x86_64__) || defined(__i386__)) && defined(__AVX2__)
    return "avx2";
#elif defined(__x86_64__) || defined(__SSE2__)
    return "sse2";
#elif defined(__ARM_NEON)
    return "neon";
#else
    return "scalar";
#endif
}

// The unit's own double-precision reference (internal linkage: nothing here is shared between the
// units, unlike gyro's inline functions).
struct mat_d {
    double m[3][3];
};
mat_d matrix_of(const double q[4]) { // q = (w, x, y, z), unit
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    return mat_d{{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                  {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                  {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}
/// ‖a − M v‖ / ‖v‖ in float ε.
double error_eps(gyro::vec3<float> a, const mat_d& m, gyro::vec3<float> v) {
    const double vd[3] = {double(v.x), double(v.y), double(v.z)};
    const double ad[3] = {double(a.x), double(a.y), double(a.z)};
    double d2 = 0, v2 = 0;
    for (int r = 0; r < 3; ++r) {
        const double e = m.m[r][0] * vd[0] + m.m[r][1] * vd[1] + m.m[r][2] * vd[2];
        d2 += (ad[r] - e) * (ad[r] - e);
        v2 += vd[r] * vd[r];
    }
    return std::sqrt(d2 / v2) / double(std::numeric_limits<float>::epsilon());
}
/// A unit quaternion (w, x, y, z) in double and its float rounding.
void unit_quat(double w, double x, double y, double z, double out[4], gyro::quat<float>& f) {
    const double s = 1 / std::sqrt(w * w + x * x + y * y + z * z);
    out[0] = w * s;
    out[1] = x * s;
    out[2] = y * s;
    out[3] = z * s;
    f = gyro::quat<float>::from_wxyz(float(out[0]), float(out[1]), float(out[2]), float(out[3]));
    for (int k = 0; k < 4; ++k) // the reference rotates by exactly the float quaternion
        out[k] = k == 0 ? double(f.w) : k == 1 ? double(f.x) : k == 2 ? double(f.y) : double(f.z);
}

/// skin_linear and skin_dual_quat (the unit's paths) against the scalar loops on a small rig:
/// the worst distance in float ε of ‖p‖ + max ‖t‖ (positions; normals in ε).
double skin_error_eps() {
    using gyro::vec3;
    constexpr std::size_t n = 45, joints = 3;
    gyro::mat4<float> mats[joints];
    gyro::dual_quat<float> dqs[joints];
    for (std::size_t j = 0; j < joints; ++j) {
        const float t = static_cast<float>(j);
        const auto q =
            gyro::normalize(gyro::quat<float>::from_wxyz(1.0f, 0.2f * t, -0.3f, 0.1f * t));
        const auto r = gyro::rigid<float>::from_rotation_translation(q, {0.5f * t, -0.25f, 0.125f});
        mats[j] = to_matrix4(r);
        dqs[j] = from_rigid(r);
    }
    std::uint16_t idx[4 * n];
    float w[4 * n];
    vec3<float> p[n], nrm[n], o[4][n], on[4][n];
    for (std::size_t v = 0; v < n; ++v) {
        const double t = static_cast<double>(v);
        p[v] = vec3<float>{float(1.5 - 0.05 * t), float(0.125 * std::cos(t)), float(std::sin(t))};
        nrm[v] = gyro::normalize(vec3<float>{float(std::cos(t)), 0.5f, float(std::sin(t))});
        const float wv[4] = {0.4f, 0.3f, 0.2f, 0.1f};
        for (std::size_t k = 0; k < 4; ++k) {
            idx[4 * v + k] = static_cast<std::uint16_t>((v + k) % joints);
            w[4 * v + k] = wv[k];
        }
    }
    gyro::skin_linear(mats, joints, idx, w, n, p, o[0], nrm, on[0]);
    gyro::detail::skin_linear_scalar(mats, joints, idx, w, n, p, o[1], nrm, on[1]);
    gyro::skin_dual_quat(dqs, joints, idx, w, n, p, o[2], nrm, on[2]);
    gyro::detail::skin_dual_quat_scalar(dqs, joints, idx, w, n, p, o[3], nrm, on[3]);
    double worst = 0;
    const double eps = double(std::numeric_limits<float>::epsilon());
    for (std::size_t v = 0; v < n; ++v) {
        const double scale = double(gyro::length(p[v])) + 1.2; // max ‖t‖ < 1.2
        for (int m = 0; m < 4; m += 2) {
            worst = std::fmax(worst, double(gyro::length(o[m][v] - o[m + 1][v])) / (scale * eps));
            worst = std::fmax(worst, double(gyro::length(on[m][v] - on[m + 1][v])) / eps);
        }
    }
    return worst;
}

} // namespace

namespace isa_mix {

unsigned ISA_MIX_CAT(needs_, ISA_MIX_UNIT)() {
    unsigned r = 0;
#if defined(__AVX2__)
    r |= needs_avx2;
#endif
#if defined(__FMA__)
    r |= needs_fma;
#endif
#if defined(__AVX512F__)
    r |= needs_avx512f;
#endif
    return r;
}

report ISA_MIX_CAT(report_, ISA_MIX_UNIT)() {
    using gyro::quat;
    using gyro::vec3;
    constexpr std::size_t n = 45; // blocks of every width and a tail
    vec3<float> in[n], out[n], pairwise[n];
    quat<float> q, qs[n], prod[n];
    double qd[4], qsd[n][4];
    unit_quat(0.8, -0.3, 0.5, 0.1, qd, q);
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i);
        in[i] = vec3<float>{float(1.5 - 0.25 * t), float(0.125 * t), float(2.0 + std::sin(t))};
        unit_quat(1.0, 0.1 * t, -0.05 * t, 0.3, qsd[i], qs[i]);
    }
    gyro::rotate(q, in, out, n);
    gyro::rotate(qs, in, pairwise, n);
    gyro::multiply(qs, qs, prod, n);
    quat<float> unit[n], halfway[n];
    gyro::normalize(prod, unit, n);
    gyro::slerp(qs, unit, 0.5f, halfway, n);

    double worst = 0;
    const mat_d m = matrix_of(qd);
    for (std::size_t i = 0; i < n; ++i) {
        worst = std::fmax(worst, error_eps(out[i], m, in[i]));
        worst = std::fmax(worst, error_eps(pairwise[i], matrix_of(qsd[i]), in[i]));
        // q·q for q = (w, u): (w² − u·u, 2wu), compared with the float product
        const double* a = qsd[i];
        const double u2 = a[1] * a[1] + a[2] * a[2] + a[3] * a[3];
        const double e[4] = {a[0] * a[0] - u2, 2 * a[0] * a[1], 2 * a[0] * a[2], 2 * a[0] * a[3]};
        const double d[4] = {double(prod[i].w) - e[0], double(prod[i].x) - e[1],
                             double(prod[i].y) - e[2], double(prod[i].z) - e[3]};
        const double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
        worst = std::fmax(worst, dn / double(std::numeric_limits<float>::epsilon()));
        // the element-wise forms against the single-value functions (within a few ε of them)
        const quat<float> nu = gyro::normalize(prod[i]), h = gyro::slerp(qs[i], nu, 0.5f);
        const quat<float> du = unit[i] - nu, dh = halfway[i] - h;
        worst = std::fmax(worst,
                          double(gyro::norm(du)) / double(std::numeric_limits<float>::epsilon()));
        worst = std::fmax(worst,
                          double(gyro::norm(dh)) / double(std::numeric_limits<float>::epsilon()));
    }
    return report{ISA_MIX_STR(ISA_MIX_UNIT),
                  ISA_MIX_STR(GYRO_BATCH_ISA_NS),
                  gyro::batch_isa(),
                  expected_isa(),
                  static_cast<rotate_fn>(&gyro::rotate<float>),
                  static_cast<isa_fn>(&gyro::batch_isa),
                  worst,
                  static_cast<skin_fn>(&gyro::skin_linear<float, std::uint16_t>),
                  skin_error_eps()};
}

} // namespace isa_mix
