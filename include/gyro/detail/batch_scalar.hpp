// gyro/detail/batch_scalar.hpp — the scalar reference loops of batch.hpp (internal).
//
// These loops define what the batch functions compute; the SIMD paths (batch_x86.hpp,
// batch_neon.hpp) use them for short tails and are tested against them. See batch.hpp for the
// conventions. Also here, being free of intrinsics: matrix_regs, the broadcast matrix both SIMD
// paths multiply with.
//
// Includes: ../quat.hpp, batch_isa.hpp, <cstddef>, <type_traits>.
#pragma once

#include "../quat.hpp"
#include "batch_isa.hpp"

#include <cstddef>
#include <type_traits>

#ifndef GYRO_BATCH_STREAM_BYTES
/// Outputs of at least this many bytes (and not in place) are written with streaming stores.
#define GYRO_BATCH_STREAM_BYTES (std::size_t(64) << 20)
#endif

namespace gyro {
namespace detail {
inline namespace GYRO_BATCH_ISA_NS { // see batch_isa.hpp

/// The streaming-store threshold the batch functions use (bytes of output; see batch.hpp):
/// GYRO_BATCH_STREAM_BYTES unless changed. A test hook, not an interface: the tests lower it to
/// reach the streaming paths with small arrays. Not thread-safe to change while batch calls run.
inline std::size_t batch_stream_bytes = GYRO_BATCH_STREAM_BYTES;

// ---- the scalar reference loops ---------------------------------------------------------------

/// The matrix the batch paths multiply by: the rotation matrix of q/‖q‖, so that the rounding of
/// a "unit" quaternion (‖q‖² = 1 ± 2ε) does not scale every output. For float it is evaluated in
/// double and rounded once per entry. Outputs are within 3ε·‖v‖ of the exact rotation by q/‖q‖
/// (the bound the batch tests assert); without the normalization the norm error of q would add to
/// every output (docs/accuracy.md). Evaluating the double matrix in x87 long double would gain a
/// little accuracy at a cost per call; not done: the same results on every platform matter more.
template <class T> struct batch_wide { using type = T; };
template <> struct batch_wide<float> { using type = double; };

template <class T> [[nodiscard]] inline mat3<T> batch_matrix(quat<T> unit_q) noexcept {
    using W = typename batch_wide<T>::type;
    const quat<W> qw = quat<W>::from_xyzw(W(unit_q.x), W(unit_q.y), W(unit_q.z), W(unit_q.w));
    const mat3<W> mw = to_matrix(qw);
    const W s = W(1) / norm_squared(qw);
    mat3<T> m;
    for (int i = 0; i < 9; ++i)
        m.e[i] = static_cast<T>(mw.e[i] * s);
    return m;
}

/// A loose check of the unit-quaternion precondition (NaN passes: NaN in gives NaN out).
template <class T> [[nodiscard]] inline bool roughly_unit(quat<T> q) noexcept {
    return !(abs(norm_squared(q) - T(1)) > T(1) / T(256));
}

// In place gives the bits of out of place. A plain loop `out[i] = f(in[i])` is compiled with a
// run-time overlap check that chooses between a vectorized loop and a scalar fallback (and the
// compiler may specialize it further for arrays it can see); where it may contract a·b + c to a
// fused multiply-add, those versions round differently, so an in-place call could differ from an
// out-of-place one by an ulp. On such targets the loops below therefore copy each chunk of
// batch_chunk inputs into local arrays, always, and compute from there into the output: one loop,
// reached the same way whatever the caller's pointers are. Where no contraction is possible (x86
// without FMA) every version rounds alike, and the inputs are read in place.
#if (defined(__x86_64__) || defined(_M_X64) || defined(__i386__) || defined(_M_IX86)) &&           \
    !defined(__FMA__) && !defined(__AVX2__) && !defined(__AVX512F__)
#define GYRO_DETAIL_BATCH_COPY_INPUTS 0
#else
#define GYRO_DETAIL_BATCH_COPY_INPUTS 1
#endif
// The chunked loops are also kept out of line (and, with GCC, out of interprocedural analysis):
// inlined into a caller that passes in == out, the compiler could see through the copy and
// compile that call's loop differently again.
#if GYRO_DETAIL_BATCH_COPY_INPUTS && defined(__clang__)
#define GYRO_DETAIL_BATCH_OPAQUE __attribute__((noinline))
#elif GYRO_DETAIL_BATCH_COPY_INPUTS && defined(__GNUC__)
#define GYRO_DETAIL_BATCH_OPAQUE __attribute__((noipa))
#elif GYRO_DETAIL_BATCH_COPY_INPUTS && defined(_MSC_VER)
#define GYRO_DETAIL_BATCH_OPAQUE __declspec(noinline)
#else
#define GYRO_DETAIL_BATCH_OPAQUE
#endif
inline constexpr std::size_t batch_chunk = 64;

[[nodiscard]] constexpr std::size_t batch_chunk_at(std::size_t i, std::size_t n) noexcept {
    return n - i < batch_chunk ? n - i : batch_chunk;
}

/// The chunk's inputs in + i .. in + i + c: copied into `local` (see above), or in place.
template <class V>
[[nodiscard]] inline const V* batch_source(const V* in, std::size_t i, std::size_t c,
                                           V (&local)[batch_chunk]) noexcept {
#if GYRO_DETAIL_BATCH_COPY_INPUTS
    for (std::size_t j = 0; j < c; ++j)
        local[j] = in[i + j];
    return local;
#else
    (void)c;
    (void)local;
    return in + i;
#endif
}

/// out[i] = M·in[i] for i < n, M = batch_matrix(unit_q). In place allowed.
template <class T>
GYRO_DETAIL_BATCH_OPAQUE inline void rotate_scalar(quat<T> unit_q, const vec3<T>* in, vec3<T>* out,
                                                   std::size_t n) noexcept {
    const mat3<T> m = batch_matrix(unit_q);
    vec3<T> local[batch_chunk];
    for (std::size_t i = 0; i < n; i += batch_chunk) {
        const std::size_t c = batch_chunk_at(i, n);
        const vec3<T>* v = batch_source(in, i, c, local);
        for (std::size_t j = 0; j < c; ++j)
            out[i + j] = m * v[j];
    }
}

/// The SoA form of rotate_scalar. Outputs may be the inputs.
template <class T>
GYRO_DETAIL_BATCH_OPAQUE inline void rotate_scalar(quat<T> unit_q, const T* x, const T* y,
                                                   const T* z, T* out_x, T* out_y, T* out_z,
                                                   std::size_t n) noexcept {
    const mat3<T> m = batch_matrix(unit_q);
    T lx[batch_chunk], ly[batch_chunk], lz[batch_chunk];
    for (std::size_t i = 0; i < n; i += batch_chunk) {
        const std::size_t c = batch_chunk_at(i, n);
        const T* vx = batch_source(x, i, c, lx);
        const T* vy = batch_source(y, i, c, ly);
        const T* vz = batch_source(z, i, c, lz);
        for (std::size_t j = 0; j < c; ++j) {
            const vec3<T> r = m * vec3<T>{vx[j], vy[j], vz[j]};
            out_x[i + j] = r.x;
            out_y[i + j] = r.y;
            out_z[i + j] = r.z;
        }
    }
}

/// out[i] = rotate(unit_qs[i], in[i]) for i < n. In place allowed.
template <class T>
GYRO_DETAIL_BATCH_OPAQUE inline void rotate_pairwise_scalar(const quat<T>* unit_qs,
                                                            const vec3<T>* in, vec3<T>* out,
                                                            std::size_t n) noexcept {
    vec3<T> local[batch_chunk];
    for (std::size_t i = 0; i < n; i += batch_chunk) {
        const std::size_t c = batch_chunk_at(i, n);
        const vec3<T>* v = batch_source(in, i, c, local);
        for (std::size_t j = 0; j < c; ++j)
            out[i + j] = rotate(unit_qs[i + j], v[j]);
    }
}

/// out[i] = a[i] * b[i] for i < n. out may be a or b (or both).
template <class T>
GYRO_DETAIL_BATCH_OPAQUE inline void multiply_scalar(const quat<T>* a, const quat<T>* b,
                                                     quat<T>* out, std::size_t n) noexcept {
    quat<T> la[batch_chunk], lb[batch_chunk];
    for (std::size_t i = 0; i < n; i += batch_chunk) {
        const std::size_t c = batch_chunk_at(i, n);
        const quat<T>* p = batch_source(a, i, c, la);
        const quat<T>* r = batch_source(b, i, c, lb);
        for (std::size_t j = 0; j < c; ++j)
            out[i + j] = p[j] * r[j];
    }
}

} // namespace GYRO_BATCH_ISA_NS
} // namespace detail
} // namespace gyro

namespace gyro::detail::simd {
inline namespace GYRO_BATCH_ISA_NS { // see batch_isa.hpp

/// A 3×3 matrix broadcast for a SIMD kernel K (batch_x86.hpp, batch_neon.hpp): every entry in a
/// register of its own, row-major (m[3r + c] = M(r, c)), and the product with the x, y, z registers
/// of K::lanes vectors: each output row is M(r,0)·x + M(r,1)·y + M(r,2)·z, left to right.
template <class K> struct matrix_regs {
    typename K::reg m[9];
    explicit matrix_regs(const mat3<typename K::scalar>& a) noexcept {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                m[3 * r + c] = K::set1(a(r, c));
    }
    void apply(typename K::reg x, typename K::reg y, typename K::reg z, typename K::reg& ox,
               typename K::reg& oy, typename K::reg& oz) const noexcept {
        ox = K::fmadd(m[2], z, K::fmadd(m[1], y, K::mul(m[0], x)));
        oy = K::fmadd(m[5], z, K::fmadd(m[4], y, K::mul(m[3], x)));
        oz = K::fmadd(m[8], z, K::fmadd(m[7], y, K::mul(m[6], x)));
    }
};

} // namespace GYRO_BATCH_ISA_NS
} // namespace gyro::detail::simd
