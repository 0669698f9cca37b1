// gyro/batch.hpp — many rotations at once: one quaternion applied to an array of vectors (AoS
// `vec3<T>[]` or SoA `x[], y[], z[]`), arrays of quaternions applied pairwise to arrays of vectors,
// and pairwise products of quaternion arrays. SIMD where the target has it, plain loops otherwise.
//
// Names: these are the same operations as the single-value functions of quat.hpp, so they have the
// same names — `rotate` and `multiply` (the array form of `a * b`) — overloaded on pointer + count
// (always) and on std::span (C++20, when the standard library has it):
//
//   rotate(unit_q, in, out, n)                        out[i] = rotate(unit_q, in[i])       AoS
//   rotate(unit_q, x, y, z, out_x, out_y, out_z, n)   the same for SoA arrays
//   rotate(unit_qs, in, out, n)                       out[i] = rotate(unit_qs[i], in[i])
//   multiply(a, b, out, n)                            out[i] = a[i] * b[i]
//   normalize(in, out, n), conjugate(in, out, n)      out[i] = normalize(in[i]), conjugate(in[i])
//   to_matrix(in, out_matrices, n)                    out[i] = to_matrix(in[i])
//   nlerp(a, b, t, out, n), slerp(a, b, t, out, n)    out[i] = nlerp(a[i], b[i], t) — t one
//                                                     value, or an array: t[i]
//
// Conventions: those of quat.hpp (Hamilton, active rotation of column vectors, a * b applies b
// first). Outputs may be the inputs (in == out works: every element is read before it is written,
// and the results are bit for bit those of the out-of-place call: tails and the streaming peel go
// through the same SIMD kernel on padded or masked registers, and the compiler-vectorized loops
// read local copies of their inputs where FMA contraction is possible, so neither aliasing nor the
// streaming path changes an element's arithmetic);
// otherwise outputs must not overlap inputs. n = 0 does nothing; pointers need only the alignment
// of T, and any n works (the SIMD loops finish with masked or scalar tails).
//
// How (each choice was made by benchmarking; docs/performance.md has the numbers and the machine):
// - One quaternion, many vectors: the quaternion is turned into the 3×3 matrix of q/‖q‖ once (for
//   float computed in double and rounded once per entry), then every vector costs 9 multiply-adds,
//   in SIMD registers; the kernels are chosen per instruction set and size by measurement.
// - The instruction set is chosen at compile time from the target macros: AVX-512F, AVX2 (+FMA),
//   SSE2 on x86, NEON on ARM; long double and user scalars always take the scalar loops. Define
//   GYRO_BATCH_SCALAR to force the scalar loops everywhere, GYRO_BATCH_NO_AVX512 to cap x86 at AVX2.
//   batch_isa() names the path in use. The scalar loops are also callable as detail::*_scalar: they
//   are the reference that the SIMD paths are tested against.
// - Mixing instruction sets: all of this header's code is in an inline namespace named after the
//   translation unit's instruction set and path (gyro::isa_sse2, gyro::isa_avx512_fma, ...; see
//   detail/batch_isa.hpp), so a unit built with -march=native and one built without can be linked
//   into one program and each runs its own kernels (tests/isa_mix). Write gyro::rotate as usual.
// - Arrays far beyond the caches (output of GYRO_BATCH_STREAM_BYTES bytes or more, default 64 MiB,
//   and out != in) are written with non-temporal (streaming) stores: ordinary stores first read
//   every output line (read-for-ownership), one and a half times the memory traffic. They win only
//   for arrays well beyond the last-level cache and lose on arrays that still partly fit in L3,
//   hence the large default (docs/performance.md). Define it to tune
//   (the same in every translation unit; tests lower it at run time via detail::batch_stream_bytes).
// - Accuracy: every output is within 3ε·‖v‖ of the exact rotation of the given vector by the given
//   unit quaternion (the same bound as rotate(q, v)); the SIMD and scalar paths agree to that bound
//   but not bit for bit (FMA contraction and summation order differ).
// - Precondition: unit quaternions (checked loosely, once per call, for the one-quaternion forms).
//   A non-unit q scales every output by ‖q‖² (the matrix of a non-unit q is ‖q‖² times a rotation).
//   NaN in a vector gives NaN in that output only; NaN in q gives NaN everywhere.
// - Host only: these functions are not GYRO_HD.
//
// Includes: quat.hpp, interpolate.hpp (through detail/batch_quat.hpp), <cstddef>, <type_traits>,
// <span> (C++20), detail/batch_x86.hpp or detail/batch_neon.hpp (intrinsics headers) for the SIMD
// paths.
#pragma once

#include "detail/batch_scalar.hpp"
#include "quat.hpp"

#include <cstddef>
#include <type_traits>

#include "detail/span.hpp"

// ---- SIMD paths, chosen at compile time -------------------------------------------------------
#if !defined(GYRO_BATCH_SCALAR)
#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__) || defined(_M_IX86)
#include "detail/batch_x86.hpp"
#elif defined(__ARM_NEON) || defined(__ARM_NEON__)
#include "detail/batch_neon.hpp"
#endif
#endif

#ifndef GYRO_BATCH_SIMD_ISA
#define GYRO_BATCH_SIMD_ISA "scalar"
#endif

#include "detail/batch_quat.hpp"

namespace gyro {

namespace detail {
inline namespace GYRO_BATCH_ISA_NS { // see detail/batch_isa.hpp
#if defined(GYRO_BATCH_HAVE_SIMD)
template <class T>
inline constexpr bool batch_simd_v = std::is_same_v<T, float> || std::is_same_v<T, double>;
#else
template <class T> inline constexpr bool batch_simd_v = false;
#endif
#if GYRO_HAS_SPAN
[[nodiscard]] constexpr std::size_t common_size(std::size_t a, std::size_t b) noexcept {
    return a < b ? a : b;
}
#endif
} // namespace GYRO_BATCH_ISA_NS
} // namespace detail

// Every batch function lives in an inline namespace named after this translation unit's
// instruction set (gyro::isa_sse2, gyro::isa_avx512_fma, ...: detail/batch_isa.hpp), so units
// compiled with different -march flags can be linked together: each calls its own code.
inline namespace GYRO_BATCH_ISA_NS {

/// The instruction set the batch functions use for float and double in this translation unit:
/// "avx512", "avx2", "sse2", "neon" or "scalar" (long double and other scalars: always scalar).
/// Each translation unit gets its own answer, also when units built with different instruction
/// sets are linked into one program.
[[nodiscard]] constexpr const char* batch_isa() noexcept { return GYRO_BATCH_SIMD_ISA; }

/// Rotates n vectors by one unit quaternion: out[i] = rotate(unit_q, in[i]), computed as
/// to_matrix(unit_q)·in[i] (within 3ε·‖in[i]‖ of the exact rotation). in == out is allowed;
/// otherwise the arrays must not overlap. Cost per vector: 9 multiply-adds in SIMD registers
/// (docs/performance.md has timings); beyond the caches, the cost of moving the bytes (see
/// GYRO_BATCH_STREAM_BYTES).
template <class T>
inline void rotate(quat<T> unit_q, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    GYRO_ASSERT(detail::roughly_unit(unit_q), "rotate(q, in, out, n) needs a unit quaternion");
#if defined(GYRO_BATCH_HAVE_SIMD)
    if constexpr (detail::batch_simd_v<T>) {
        detail::simd::rotate_aos(detail::batch_matrix(unit_q), in, out, n,
                                 detail::batch_stream_bytes);
        return;
    }
#endif
    detail::rotate_scalar(unit_q, in, out, n);
}

/// Rotates n vectors stored as separate coordinate arrays (SoA): for every i,
/// (out_x[i], out_y[i], out_z[i]) = rotate(unit_q, (x[i], y[i], z[i])). Each output array may be
/// the input array of the same coordinate (in place); otherwise the arrays must not overlap.
template <class T>
inline void rotate(quat<T> unit_q, const T* x, const T* y, const T* z, T* out_x, T* out_y, T* out_z,
                   std::size_t n) noexcept {
    GYRO_ASSERT(detail::roughly_unit(unit_q), "rotate(q, x, y, z, ...) needs a unit quaternion");
#if defined(GYRO_BATCH_HAVE_SIMD)
    if constexpr (detail::batch_simd_v<T>) {
        detail::simd::rotate_soa(detail::batch_matrix(unit_q), x, y, z, out_x, out_y, out_z, n,
                                 detail::batch_stream_bytes);
        return;
    }
#endif
    detail::rotate_scalar(unit_q, x, y, z, out_x, out_y, out_z, n);
}

/// Rotates each vector by its own unit quaternion: out[i] = rotate(unit_qs[i], in[i]), with the
/// arithmetic of rotate(q, v) (to_matrix(q)·v: 25 multiplications and 19 additions per vector;
/// within 3ε·‖v‖ of the exact rotation, the bound of the batch tests). in == out is allowed.
template <class T>
inline void rotate(const quat<T>* unit_qs, const vec3<T>* in, vec3<T>* out,
                   std::size_t n) noexcept {
#if defined(GYRO_BATCH_HAVE_SIMD)
    if constexpr (detail::batch_simd_v<T>) {
        detail::simd::rotate_pairwise(unit_qs, in, out, n);
        return;
    }
#endif
    detail::rotate_pairwise_scalar(unit_qs, in, out, n);
}

/// Pairwise Hamilton products: out[i] = a[i] * b[i] (b[i] applied first). out may be a or b.
template <class T>
inline void multiply(const quat<T>* a, const quat<T>* b, quat<T>* out, std::size_t n) noexcept {
#if defined(GYRO_DETAIL_BATCH_VEXT)
    if constexpr (detail::vext::aos_simd_v<T>) {
        detail::vext::multiply(a, b, out, n);
        return;
    }
#endif
#if defined(GYRO_BATCH_HAVE_SIMD)
    if constexpr (detail::batch_simd_v<T>) {
        detail::simd::multiply(a, b, out, n);
        return;
    }
#endif
    detail::multiply_scalar(a, b, out, n);
}

// ---- one operation per element: normalize, conjugate, to_matrix, nlerp, slerp -------------------
// out[i] is the single-value function of element i (quat.hpp, interpolate.hpp): the same
// contract, bounds and answers for bad input (zero, NaN, ∞), and the same arithmetic — bit for
// bit, except where the compiler contracts multiply-adds differently in the two (then within the
// single-value function's bound). out may be any of the inputs (in place); otherwise outputs must
// not overlap inputs. Float and double take SIMD paths on x86 with GCC and clang
// (detail/batch_quat.hpp), everything else the plain loops.

/// out[i] = normalize(in[i]): q/‖q‖, NaN for a zero or non-finite element.
template <class T> inline void normalize(const quat<T>* in, quat<T>* out, std::size_t n) noexcept {
#if defined(GYRO_DETAIL_BATCH_VEXT)
    if constexpr (detail::vext::aos_simd_v<T> || detail::vext::sse2_double_v<T>) {
        detail::vext::normalize(in, out, n);
        return;
    }
#endif
    detail::normalize_scalar(in, out, n);
}

/// out[i] = conjugate(in[i]) (x, y, z negated: the inverse of a unit quaternion).
template <class T> inline void conjugate(const quat<T>* in, quat<T>* out, std::size_t n) noexcept {
#if defined(GYRO_DETAIL_BATCH_VEXT)
    if constexpr (detail::vext::aos_simd_v<T>) {
        detail::vext::conjugate(in, out, n);
        return;
    }
#endif
    detail::conjugate_scalar(in, out, n);
}

/// out[i] = to_matrix(in[i]): the rotation matrix of each unit quaternion (‖q‖² times it for a
/// non-unit q).
template <class T> inline void to_matrix(const quat<T>* in, mat3<T>* out, std::size_t n) noexcept {
    detail::to_matrix_scalar(in, out, n);
}

/// out[i] = nlerp(a[i], b[i], t): one t for every pair. out may be a or b.
template <class T>
inline void nlerp(const quat<T>* a, const quat<T>* b, detail::id_t<T> t, quat<T>* out,
                  std::size_t n) noexcept {
#if defined(GYRO_DETAIL_BATCH_VEXT)
    if constexpr (detail::vext::aos_simd_v<T> || detail::vext::sse2_double_v<T>) {
        detail::vext::nlerp(a, b, t, out, n);
        return;
    }
#endif
    detail::nlerp_scalar(a, b, t, out, n);
}
/// out[i] = nlerp(a[i], b[i], t[i]): a t per pair. out may be a or b.
template <class T>
inline void nlerp(const quat<T>* a, const quat<T>* b, const detail::id_t<T>* t, quat<T>* out,
                  std::size_t n) noexcept {
#if defined(GYRO_DETAIL_BATCH_VEXT)
    if constexpr (detail::vext::aos_simd_v<T> || detail::vext::sse2_double_v<T>) {
        detail::vext::nlerp(a, b, t, out, n);
        return;
    }
#endif
    detail::nlerp_scalar(a, b, t, out, n);
}

/// out[i] = slerp(a[i], b[i], t): one t for every pair. out may be a or b.
template <class T>
inline void slerp(const quat<T>* a, const quat<T>* b, detail::id_t<T> t, quat<T>* out,
                  std::size_t n) noexcept {
#if defined(GYRO_DETAIL_BATCH_VEXT)
    if constexpr (detail::vext::soa_simd_v<T>) {
        detail::vext::slerp(a, b, t, out, n);
        return;
    }
#endif
    detail::slerp_scalar(a, b, t, out, n);
}
/// out[i] = slerp(a[i], b[i], t[i]): a t per pair. out may be a or b.
template <class T>
inline void slerp(const quat<T>* a, const quat<T>* b, const detail::id_t<T>* t, quat<T>* out,
                  std::size_t n) noexcept {
#if defined(GYRO_DETAIL_BATCH_VEXT)
    if constexpr (detail::vext::soa_simd_v<T>) {
        detail::vext::slerp(a, b, t, out, n);
        return;
    }
#endif
    detail::slerp_scalar(a, b, t, out, n);
}

#if GYRO_HAS_SPAN
// ---- std::span overloads (C++20). Every output span must be as long as the inputs (checked by
// GYRO_ASSERT; without assertions, only the common length is processed, so nothing is written out
// of bounds). The one-quaternion forms deduce T from the quaternion, so vectors and arrays convert
// to spans implicitly: rotate(q, in_vector, out_vector). The pairwise forms deduce T from the
// quaternion span: pass std::span<const quat<T>> (or write rotate<float>(...)).

template <class T>
inline void rotate(quat<T> unit_q, std::span<const vec3<detail::id_t<T>>> in,
                   std::span<vec3<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(), "rotate(q, in, out): spans of different sizes");
    rotate(unit_q, in.data(), out.data(), detail::common_size(in.size(), out.size()));
}

template <class T>
inline void rotate(quat<T> unit_q, std::span<const detail::id_t<T>> x,
                   std::span<const detail::id_t<T>> y, std::span<const detail::id_t<T>> z,
                   std::span<detail::id_t<T>> out_x, std::span<detail::id_t<T>> out_y,
                   std::span<detail::id_t<T>> out_z) noexcept {
    GYRO_ASSERT(x.size() == y.size() && x.size() == z.size() && x.size() == out_x.size() &&
                    x.size() == out_y.size() && x.size() == out_z.size(),
                "rotate(q, x, y, z, out_x, out_y, out_z): spans of different sizes");
    std::size_t n = detail::common_size(x.size(), y.size());
    n = detail::common_size(n, detail::common_size(z.size(), out_x.size()));
    n = detail::common_size(n, detail::common_size(out_y.size(), out_z.size()));
    rotate(unit_q, x.data(), y.data(), z.data(), out_x.data(), out_y.data(), out_z.data(), n);
}

template <class T>
inline void rotate(std::span<const quat<T>> unit_qs, std::span<const vec3<detail::id_t<T>>> in,
                   std::span<vec3<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(unit_qs.size() == in.size() && in.size() == out.size(),
                "rotate(qs, in, out): spans of different sizes");
    rotate(unit_qs.data(), in.data(), out.data(),
           detail::common_size(unit_qs.size(), detail::common_size(in.size(), out.size())));
}

template <class T>
inline void multiply(std::span<const quat<T>> a, std::span<const quat<detail::id_t<T>>> b,
                     std::span<quat<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(a.size() == b.size() && a.size() == out.size(),
                "multiply(a, b, out): spans of different sizes");
    multiply(a.data(), b.data(), out.data(),
             detail::common_size(a.size(), detail::common_size(b.size(), out.size())));
}
template <class T>
inline void normalize(std::span<const quat<T>> in, std::span<quat<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(), "normalize(in, out): spans of different sizes");
    normalize(in.data(), out.data(), detail::common_size(in.size(), out.size()));
}
template <class T>
inline void conjugate(std::span<const quat<T>> in, std::span<quat<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(), "conjugate(in, out): spans of different sizes");
    conjugate(in.data(), out.data(), detail::common_size(in.size(), out.size()));
}
template <class T>
inline void to_matrix(std::span<const quat<T>> in, std::span<mat3<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(), "to_matrix(in, out): spans of different sizes");
    to_matrix(in.data(), out.data(), detail::common_size(in.size(), out.size()));
}
template <class T>
inline void nlerp(std::span<const quat<T>> a, std::span<const quat<detail::id_t<T>>> b,
                  detail::id_t<T> t, std::span<quat<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(a.size() == b.size() && a.size() == out.size(),
                "nlerp(a, b, t, out): spans of different sizes");
    nlerp(a.data(), b.data(), t, out.data(),
          detail::common_size(a.size(), detail::common_size(b.size(), out.size())));
}
template <class T>
inline void nlerp(std::span<const quat<T>> a, std::span<const quat<detail::id_t<T>>> b,
                  std::span<const detail::id_t<T>> t,
                  std::span<quat<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(a.size() == b.size() && a.size() == t.size() && a.size() == out.size(),
                "nlerp(a, b, t, out): spans of different sizes");
    nlerp(a.data(), b.data(), t.data(), out.data(),
          detail::common_size(detail::common_size(a.size(), t.size()),
                              detail::common_size(b.size(), out.size())));
}
template <class T>
inline void slerp(std::span<const quat<T>> a, std::span<const quat<detail::id_t<T>>> b,
                  detail::id_t<T> t, std::span<quat<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(a.size() == b.size() && a.size() == out.size(),
                "slerp(a, b, t, out): spans of different sizes");
    slerp(a.data(), b.data(), t, out.data(),
          detail::common_size(a.size(), detail::common_size(b.size(), out.size())));
}
template <class T>
inline void slerp(std::span<const quat<T>> a, std::span<const quat<detail::id_t<T>>> b,
                  std::span<const detail::id_t<T>> t,
                  std::span<quat<detail::id_t<T>>> out) noexcept {
    GYRO_ASSERT(a.size() == b.size() && a.size() == t.size() && a.size() == out.size(),
                "slerp(a, b, t, out): spans of different sizes");
    slerp(a.data(), b.data(), t.data(), out.data(),
          detail::common_size(detail::common_size(a.size(), t.size()),
                              detail::common_size(b.size(), out.size())));
}
#endif

} // namespace GYRO_BATCH_ISA_NS
} // namespace gyro
