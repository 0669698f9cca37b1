// gyro/detail/batch_neon.hpp — the ARM NEON paths of batch.hpp (internal): float on every NEON
// target, double on AArch64. vld3q/vst3q de-interleave and interleave x, y, z in the load and
// the store themselves, so one matrix and 4 (float) or 2 (double) vectors cost 3 multiplies and
// 6 multiply-adds per register; tails and the pairwise forms use the scalar loops. No streaming
// stores (the intrinsics have none). Verified: tests/batch_test.cpp passes under qemu-aarch64
// (C++17 and C++20; docs/performance.md names the compilers); clang compiles it for AArch64 and
// ARMv7; not timed on ARM hardware.
//
// Includes: batch_scalar.hpp, <arm_neon.h>, <cstddef>.
#pragma once

#include "batch_scalar.hpp"

#include <cstddef>

#if defined(__ARM_NEON) || defined(__ARM_NEON__)
#include <arm_neon.h>

#define GYRO_BATCH_SIMD_ISA "neon"
#define GYRO_BATCH_HAVE_SIMD 1

namespace gyro::detail::simd {
inline namespace GYRO_BATCH_ISA_NS { // see batch_isa.hpp

struct neon_f32 {
    using scalar = float;
    using reg = float32x4_t;
    using reg3 = float32x4x3_t;
    static constexpr std::size_t lanes = 4;
    static reg3 load3(const float* p) noexcept { return vld3q_f32(p); }
    static void store3(float* p, reg3 v) noexcept { vst3q_f32(p, v); }
    static reg load(const float* p) noexcept { return vld1q_f32(p); }
    static void store(float* p, reg v) noexcept { vst1q_f32(p, v); }
    static reg set1(float s) noexcept { return vdupq_n_f32(s); }
    static reg mul(reg a, reg b) noexcept { return vmulq_f32(a, b); }
#if defined(__ARM_FEATURE_FMA)
    static reg fmadd(reg a, reg b, reg c) noexcept { return vfmaq_f32(c, a, b); }
#else
    static reg fmadd(reg a, reg b, reg c) noexcept { return vmlaq_f32(c, a, b); }
#endif
};

#if defined(__aarch64__) || defined(_M_ARM64)
struct neon_f64 {
    using scalar = double;
    using reg = float64x2_t;
    using reg3 = float64x2x3_t;
    static constexpr std::size_t lanes = 2;
    static reg3 load3(const double* p) noexcept { return vld3q_f64(p); }
    static void store3(double* p, reg3 v) noexcept { vst3q_f64(p, v); }
    static reg load(const double* p) noexcept { return vld1q_f64(p); }
    static void store(double* p, reg v) noexcept { vst1q_f64(p, v); }
    static reg set1(double s) noexcept { return vdupq_n_f64(s); }
    static reg mul(reg a, reg b) noexcept { return vmulq_f64(a, b); }
    static reg fmadd(reg a, reg b, reg c) noexcept { return vfmaq_f64(c, a, b); }
};
#endif

template <class K>
inline void neon_rotate_aos(const mat3<typename K::scalar>& m, const vec3<typename K::scalar>* in,
                            vec3<typename K::scalar>* out, std::size_t n) noexcept {
    using T = typename K::scalar;
    static_assert(sizeof(vec3<T>) == 3 * sizeof(T), "vec3<T> must be three packed scalars");
    const matrix_regs<K> mr(m);
    const T* src = reinterpret_cast<const T*>(in);
    T* dst = reinterpret_cast<T*>(out);
    std::size_t i = 0;
    for (; i + K::lanes <= n; i += K::lanes) {
        const typename K::reg3 v = K::load3(src + 3 * i);
        typename K::reg3 o;
        mr.apply(v.val[0], v.val[1], v.val[2], o.val[0], o.val[1], o.val[2]);
        K::store3(dst + 3 * i, o);
    }
    for (; i < n; ++i)
        out[i] = m * in[i];
}

template <class K>
inline void neon_rotate_soa(const mat3<typename K::scalar>& m, const typename K::scalar* x,
                            const typename K::scalar* y, const typename K::scalar* z,
                            typename K::scalar* ox, typename K::scalar* oy, typename K::scalar* oz,
                            std::size_t n) noexcept {
    using T = typename K::scalar;
    const matrix_regs<K> mr(m);
    std::size_t i = 0;
    for (; i + K::lanes <= n; i += K::lanes) {
        typename K::reg rx, ry, rz;
        mr.apply(K::load(x + i), K::load(y + i), K::load(z + i), rx, ry, rz);
        K::store(ox + i, rx);
        K::store(oy + i, ry);
        K::store(oz + i, rz);
    }
    for (; i < n; ++i) {
        const vec3<T> r = m * vec3<T>{x[i], y[i], z[i]};
        ox[i] = r.x;
        oy[i] = r.y;
        oz[i] = r.z;
    }
}

// ---- the entry points batch.hpp calls (the same signatures as batch_x86.hpp) -----------------
template <class T>
inline void rotate_aos(const mat3<T>& m, const vec3<T>* in, vec3<T>* out, std::size_t n,
                       std::size_t = GYRO_BATCH_STREAM_BYTES) noexcept {
    if constexpr (std::is_same_v<T, float>) {
        neon_rotate_aos<neon_f32>(m, in, out, n);
    } else {
#if defined(__aarch64__) || defined(_M_ARM64)
        neon_rotate_aos<neon_f64>(m, in, out, n);
#else
        for (std::size_t i = 0; i < n; ++i)
            out[i] = m * in[i];
#endif
    }
}
template <class T>
inline void rotate_soa(const mat3<T>& m, const T* x, const T* y, const T* z, T* ox, T* oy, T* oz,
                       std::size_t n, std::size_t = GYRO_BATCH_STREAM_BYTES) noexcept {
    if constexpr (std::is_same_v<T, float>) {
        neon_rotate_soa<neon_f32>(m, x, y, z, ox, oy, oz, n);
    } else {
#if defined(__aarch64__) || defined(_M_ARM64)
        neon_rotate_soa<neon_f64>(m, x, y, z, ox, oy, oz, n);
#else
        for (std::size_t i = 0; i < n; ++i) {
            const vec3<T> r = m * vec3<T>{x[i], y[i], z[i]};
            ox[i] = r.x;
            oy[i] = r.y;
            oz[i] = r.z;
        }
#endif
    }
}
template <class T>
inline void rotate_pairwise(const quat<T>* qs, const vec3<T>* in, vec3<T>* out,
                            std::size_t n) noexcept {
    rotate_pairwise_scalar(qs, in, out, n);
}
template <class T>
inline void multiply(const quat<T>* a, const quat<T>* b, quat<T>* out, std::size_t n) noexcept {
    multiply_scalar(a, b, out, n);
}

} // namespace GYRO_BATCH_ISA_NS
} // namespace gyro::detail::simd

#endif // __ARM_NEON
