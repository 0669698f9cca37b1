// gyro/detail/x86_vec.hpp — the 128-bit FMA, 256-bit (AVX2) and 512-bit (AVX-512F) operations of
// the x86 batch and skinning kernels (internal), without the intrinsics headers.
//
// Why: <immintrin.h> declares every x86 intrinsic, thousands of them, and every translation unit
// that includes gyro with AVX2 or AVX-512 enabled would parse it; the kernels use a few dozen.
// Under GCC and clang this header provides exactly those, as small always-inline functions on the
// compilers' vector types (`float __attribute__((vector_size(32)))` ...): arithmetic through the
// vector operators (which is what the intrinsics headers of both compilers do for add, sub, mul
// and div), the rest through the compilers' __builtin_ia32_* builtins, which exist without any
// header once the target feature is enabled. Each function expands to the same builtin (or
// operator) as the intrinsic named in its comment, so the generated instructions and results are
// those of the intrinsics. Other compilers (MSVC) get the same functions implemented with the real
// intrinsics from <immintrin.h> (so do nvcc's and the classic Intel compiler's front ends, which
// parse the host code themselves); defining GYRO_DETAIL_X86_VEC_INTRINSICS forces that branch
// under GCC and clang too (a test build does).
//
// Contract:
// - Only what the target enables is declared: the 256-bit part with __AVX2__, the 512-bit part
//   with __AVX512F__, the 128-bit and 256-bit fused multiply-adds with __FMA__ (vectors of those
//   widths are never passed by value where the ABI lacks them).
// - The names are not the intrinsics' (GCC defines some intrinsics as macros at -O0); operations
//   that take an immediate take it as a template argument (a function parameter is not a
//   constant expression at -O0).
// - Types: f32x4 / f64x2 are __m128 / __m128d (from <emmintrin.h>, always included: cheap);
//   f32x8, f64x4, i32x8, f32x16, f64x8, i32x16, i64x8 are vector-extension types (or __m256,
//   __m256d, __m256i, __m512, __m512d, __m512i in the intrinsics branch: use only these functions
//   on them, no operators); mask8 / mask16 are AVX-512 lane masks.
// - Loads and stores are unaligned (no alignment requirement); stream needs a 32-byte (256-bit)
//   or 64-byte (512-bit) aligned address.
//
// Includes: batch_isa.hpp, <emmintrin.h>, and <immintrin.h> only in the intrinsics branch.
#pragma once

#include "../config.hpp"
#include "batch_isa.hpp"

#include <emmintrin.h>

// (nvcc's and the classic Intel compiler's front ends parse host code themselves: intrinsics.)
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__CUDACC__) &&                           \
    !defined(__INTEL_COMPILER) && !defined(GYRO_DETAIL_X86_VEC_INTRINSICS)
#define GYRO_DETAIL_X86_VEC_BUILTINS 1
#else
#include <immintrin.h>
#endif

namespace gyro::detail::x86v {
inline namespace GYRO_BATCH_ISA_NS { // see batch_isa.hpp

using f32x4 = __m128;
using f64x2 = __m128d;

// ---- 128-bit fused multiply-add -----------------------------------------------------------------
#if defined(__FMA__)
#if defined(GYRO_DETAIL_X86_VEC_BUILTINS)
/// a·b + c, one rounding (_mm_fmadd_ps).
GYRO_FORCEINLINE f32x4 fmadd(f32x4 a, f32x4 b, f32x4 c) noexcept {
    return __builtin_ia32_vfmaddps(a, b, c);
}
/// a·b − c, one rounding (_mm_fmsub_ps).
GYRO_FORCEINLINE f32x4 fmsub(f32x4 a, f32x4 b, f32x4 c) noexcept {
#if defined(__clang__)
    return __builtin_ia32_vfmaddps(a, b, -c);
#else
    return __builtin_ia32_vfmsubps(a, b, c);
#endif
}
#else
GYRO_FORCEINLINE f32x4 fmadd(f32x4 a, f32x4 b, f32x4 c) noexcept { return _mm_fmadd_ps(a, b, c); }
GYRO_FORCEINLINE f32x4 fmsub(f32x4 a, f32x4 b, f32x4 c) noexcept { return _mm_fmsub_ps(a, b, c); }
#endif
#endif

// ---- 256-bit: AVX2 ------------------------------------------------------------------------------
#if defined(__AVX2__)
#if defined(GYRO_DETAIL_X86_VEC_BUILTINS)
using f32x8 = float __attribute__((vector_size(32)));
using f64x4 = double __attribute__((vector_size(32)));
using i32x8 = int __attribute__((vector_size(32)));
// Unaligned, aliasing views for loads and stores (the attributes on the alias itself: clang does
// not lower the alignment when aligned(1) comes with vector_size on the element type).
using f32x8_u __attribute__((aligned(1), may_alias)) = f32x8;
using f64x4_u __attribute__((aligned(1), may_alias)) = f64x4;
using i32x8_u __attribute__((aligned(1), may_alias)) = i32x8;

// Unaligned loads and stores (_mm256_loadu_ps, _mm256_storeu_ps, _mm256_loadu_si256, ...).
GYRO_FORCEINLINE f32x8 load256(const float* p) noexcept {
    return *reinterpret_cast<const f32x8_u*>(p);
}
GYRO_FORCEINLINE f64x4 load256(const double* p) noexcept {
    return *reinterpret_cast<const f64x4_u*>(p);
}
GYRO_FORCEINLINE i32x8 load256(const int* p) noexcept {
    return *reinterpret_cast<const i32x8_u*>(p);
}
GYRO_FORCEINLINE void store(float* p, f32x8 v) noexcept { *reinterpret_cast<f32x8_u*>(p) = v; }
GYRO_FORCEINLINE void store(double* p, f64x4 v) noexcept { *reinterpret_cast<f64x4_u*>(p) = v; }
/// Non-temporal store to a 32-byte-aligned address (_mm256_stream_ps, _mm256_stream_pd).
GYRO_FORCEINLINE void stream(float* p, f32x8 v) noexcept {
#if defined(__clang__)
    __builtin_nontemporal_store(v, reinterpret_cast<f32x8*>(p));
#else
    __builtin_ia32_movntps256(p, v);
#endif
}
GYRO_FORCEINLINE void stream(double* p, f64x4 v) noexcept {
#if defined(__clang__)
    __builtin_nontemporal_store(v, reinterpret_cast<f64x4*>(p));
#else
    __builtin_ia32_movntpd256(p, v);
#endif
}
/// Every lane s (_mm256_set1_ps, _mm256_set1_pd); all zero (_mm256_setzero_ps, ..._pd).
GYRO_FORCEINLINE f32x8 set1_8f(float s) noexcept { return f32x8{s, s, s, s, s, s, s, s}; }
GYRO_FORCEINLINE f64x4 set1_4d(double s) noexcept { return f64x4{s, s, s, s}; }
GYRO_FORCEINLINE f32x8 zero_8f() noexcept { return f32x8{}; }
GYRO_FORCEINLINE f64x4 zero_4d() noexcept { return f64x4{}; }
/// The integer lanes in order (_mm256_setr_epi32).
GYRO_FORCEINLINE i32x8 setr_i32x8(int a0, int a1, int a2, int a3, int a4, int a5, int a6,
                                  int a7) noexcept {
    return i32x8{a0, a1, a2, a3, a4, a5, a6, a7};
}

// Lane-wise arithmetic, one rounding each (_mm256_add_ps, _sub_, _mul_, _div_, _sqrt_; _pd).
GYRO_FORCEINLINE f32x8 add(f32x8 a, f32x8 b) noexcept { return a + b; }
GYRO_FORCEINLINE f64x4 add(f64x4 a, f64x4 b) noexcept { return a + b; }
GYRO_FORCEINLINE f32x8 sub(f32x8 a, f32x8 b) noexcept { return a - b; }
GYRO_FORCEINLINE f64x4 sub(f64x4 a, f64x4 b) noexcept { return a - b; }
GYRO_FORCEINLINE f32x8 mul(f32x8 a, f32x8 b) noexcept { return a * b; }
GYRO_FORCEINLINE f64x4 mul(f64x4 a, f64x4 b) noexcept { return a * b; }
GYRO_FORCEINLINE f32x8 div(f32x8 a, f32x8 b) noexcept { return a / b; }
GYRO_FORCEINLINE f64x4 div(f64x4 a, f64x4 b) noexcept { return a / b; }
GYRO_FORCEINLINE f32x8 sqrt(f32x8 a) noexcept { return __builtin_ia32_sqrtps256(a); }
GYRO_FORCEINLINE f64x4 sqrt(f64x4 a) noexcept { return __builtin_ia32_sqrtpd256(a); }
#if defined(__FMA__)
/// a·b + c and a·b − c with one rounding (_mm256_fmadd_ps, _mm256_fmsub_ps; _pd).
GYRO_FORCEINLINE f32x8 fmadd(f32x8 a, f32x8 b, f32x8 c) noexcept {
    return __builtin_ia32_vfmaddps256(a, b, c);
}
GYRO_FORCEINLINE f64x4 fmadd(f64x4 a, f64x4 b, f64x4 c) noexcept {
    return __builtin_ia32_vfmaddpd256(a, b, c);
}
#if defined(__clang__)
GYRO_FORCEINLINE f32x8 fmsub(f32x8 a, f32x8 b, f32x8 c) noexcept {
    return __builtin_ia32_vfmaddps256(a, b, -c);
}
GYRO_FORCEINLINE f64x4 fmsub(f64x4 a, f64x4 b, f64x4 c) noexcept {
    return __builtin_ia32_vfmaddpd256(a, b, -c);
}
#else
GYRO_FORCEINLINE f32x8 fmsub(f32x8 a, f32x8 b, f32x8 c) noexcept {
    return __builtin_ia32_vfmsubps256(a, b, c);
}
GYRO_FORCEINLINE f64x4 fmsub(f64x4 a, f64x4 b, f64x4 c) noexcept {
    return __builtin_ia32_vfmsubpd256(a, b, c);
}
#endif
#endif

/// Lane-wise a < b (ordered, quiet) as all-ones / all-zero lanes (_mm256_cmp_ps(a, b, _CMP_LT_OQ),
/// _pd); bitwise and, xor of the lanes (_mm256_and_ps, _mm256_xor_ps, _pd).
GYRO_FORCEINLINE f32x8 cmplt(f32x8 a, f32x8 b) noexcept {
    return __builtin_ia32_cmpps256(a, b, 0x11);
}
GYRO_FORCEINLINE f64x4 cmplt(f64x4 a, f64x4 b) noexcept {
    return __builtin_ia32_cmppd256(a, b, 0x11);
}
#if defined(__clang__)
using u32x8 = unsigned __attribute__((vector_size(32)));
using u64x4 = unsigned long long __attribute__((vector_size(32)));
GYRO_FORCEINLINE f32x8 bit_and(f32x8 a, f32x8 b) noexcept {
    return reinterpret_cast<f32x8>(reinterpret_cast<u32x8>(a) & reinterpret_cast<u32x8>(b));
}
GYRO_FORCEINLINE f64x4 bit_and(f64x4 a, f64x4 b) noexcept {
    return reinterpret_cast<f64x4>(reinterpret_cast<u64x4>(a) & reinterpret_cast<u64x4>(b));
}
GYRO_FORCEINLINE f32x8 bit_xor(f32x8 a, f32x8 b) noexcept {
    return reinterpret_cast<f32x8>(reinterpret_cast<u32x8>(a) ^ reinterpret_cast<u32x8>(b));
}
GYRO_FORCEINLINE f64x4 bit_xor(f64x4 a, f64x4 b) noexcept {
    return reinterpret_cast<f64x4>(reinterpret_cast<u64x4>(a) ^ reinterpret_cast<u64x4>(b));
}
#else
GYRO_FORCEINLINE f32x8 bit_and(f32x8 a, f32x8 b) noexcept { return __builtin_ia32_andps256(a, b); }
GYRO_FORCEINLINE f64x4 bit_and(f64x4 a, f64x4 b) noexcept { return __builtin_ia32_andpd256(a, b); }
GYRO_FORCEINLINE f32x8 bit_xor(f32x8 a, f32x8 b) noexcept { return __builtin_ia32_xorps256(a, b); }
GYRO_FORCEINLINE f64x4 bit_xor(f64x4 a, f64x4 b) noexcept { return __builtin_ia32_xorpd256(a, b); }
#endif
/// The sign bits of the lanes (_mm256_movemask_ps).
GYRO_FORCEINLINE int movemask(f32x8 a) noexcept { return __builtin_ia32_movmskps256(a); }

/// Lane i from b where bit i of M is set, else from a (_mm256_blend_ps, _mm256_blend_pd).
template <int M> GYRO_FORCEINLINE f32x8 blend(f32x8 a, f32x8 b) noexcept {
    return __builtin_ia32_blendps256(a, b, M);
}
template <int M> GYRO_FORCEINLINE f64x4 blend(f64x4 a, f64x4 b) noexcept {
    return __builtin_ia32_blendpd256(a, b, M);
}
/// Lane i = a[idx[i] mod 8], across the 128-bit halves (_mm256_permutevar8x32_ps).
GYRO_FORCEINLINE f32x8 permutevar(f32x8 a, i32x8 idx) noexcept {
    return __builtin_ia32_permvarsf256(a, idx);
}
/// Lane i = a[(Imm >> 2i) & 3] (_mm256_permute4x64_pd).
template <int Imm> GYRO_FORCEINLINE f64x4 permute4x64(f64x4 a) noexcept {
    return __builtin_ia32_permdf256(a, Imm);
}
/// 128-bit halves chosen from a and b by Imm (_mm256_permute2f128_pd).
template <int Imm> GYRO_FORCEINLINE f64x4 permute2f128(f64x4 a, f64x4 b) noexcept {
    return __builtin_ia32_vperm2f128_pd256(a, b, Imm);
}
/// _mm256_shuffle_ps(a, b, Imm): per 128-bit half, two lanes of a then two of b.
template <int Imm> GYRO_FORCEINLINE f32x8 shuffle(f32x8 a, f32x8 b) noexcept {
    return __builtin_ia32_shufps256(a, b, Imm);
}
// Interleave the low / high lanes of each 128-bit half (_mm256_unpacklo_ps, ..._pd, unpackhi).
#if defined(__clang__)
GYRO_FORCEINLINE f32x8 unpacklo(f32x8 a, f32x8 b) noexcept {
    return __builtin_shufflevector(a, b, 0, 8, 1, 9, 4, 12, 5, 13);
}
GYRO_FORCEINLINE f32x8 unpackhi(f32x8 a, f32x8 b) noexcept {
    return __builtin_shufflevector(a, b, 2, 10, 3, 11, 6, 14, 7, 15);
}
GYRO_FORCEINLINE f64x4 unpacklo(f64x4 a, f64x4 b) noexcept {
    return __builtin_shufflevector(a, b, 0, 4, 2, 6);
}
GYRO_FORCEINLINE f64x4 unpackhi(f64x4 a, f64x4 b) noexcept {
    return __builtin_shufflevector(a, b, 1, 5, 3, 7);
}
#else
GYRO_FORCEINLINE f32x8 unpacklo(f32x8 a, f32x8 b) noexcept {
    return __builtin_ia32_unpcklps256(a, b);
}
GYRO_FORCEINLINE f32x8 unpackhi(f32x8 a, f32x8 b) noexcept {
    return __builtin_ia32_unpckhps256(a, b);
}
GYRO_FORCEINLINE f64x4 unpacklo(f64x4 a, f64x4 b) noexcept {
    return __builtin_ia32_unpcklpd256(a, b);
}
GYRO_FORCEINLINE f64x4 unpackhi(f64x4 a, f64x4 b) noexcept {
    return __builtin_ia32_unpckhpd256(a, b);
}
#endif
/// The low 128 bits (_mm256_castpd256_pd128); the 128-bit half I (_mm256_extractf128_pd).
GYRO_FORCEINLINE f64x2 low128(f64x4 a) noexcept {
#if defined(__clang__)
    return __builtin_shufflevector(a, a, 0, 1);
#else
    return __builtin_ia32_pd_pd256(a);
#endif
}
template <int I> GYRO_FORCEINLINE f64x2 extract128(f64x4 a) noexcept {
    return __builtin_ia32_vextractf128_pd256(a, I);
}
/// a in the low 128 bits, the high ones unspecified (_mm256_castps128_ps256).
GYRO_FORCEINLINE f32x8 widen128(f32x4 a) noexcept {
#if defined(__clang__)
    return __builtin_shufflevector(a, a, 0, 1, 2, 3, -1, -1, -1, -1);
#else
    return __builtin_ia32_ps256_ps(a);
#endif
}
GYRO_FORCEINLINE f64x4 widen128(f64x2 a) noexcept {
#if defined(__clang__)
    return __builtin_shufflevector(a, a, 0, 1, -1, -1);
#else
    return __builtin_ia32_pd256_pd(a);
#endif
}
/// lo in the low half, hi in the high half:
/// _mm256_insertf128_ps(_mm256_castps128_ps256(lo), hi, 1); _pd.
GYRO_FORCEINLINE f32x8 combine(f32x4 lo, f32x4 hi) noexcept {
    return __builtin_ia32_vinsertf128_ps256(widen128(lo), hi, 1);
}
GYRO_FORCEINLINE f64x4 combine(f64x2 lo, f64x2 hi) noexcept {
    return __builtin_ia32_vinsertf128_pd256(widen128(lo), hi, 1);
}

#else // intrinsics
using f32x8 = __m256;
using f64x4 = __m256d;
using i32x8 = __m256i;

GYRO_FORCEINLINE f32x8 load256(const float* p) noexcept { return _mm256_loadu_ps(p); }
GYRO_FORCEINLINE f64x4 load256(const double* p) noexcept { return _mm256_loadu_pd(p); }
GYRO_FORCEINLINE i32x8 load256(const int* p) noexcept {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}
GYRO_FORCEINLINE void store(float* p, f32x8 v) noexcept { _mm256_storeu_ps(p, v); }
GYRO_FORCEINLINE void store(double* p, f64x4 v) noexcept { _mm256_storeu_pd(p, v); }
GYRO_FORCEINLINE void stream(float* p, f32x8 v) noexcept { _mm256_stream_ps(p, v); }
GYRO_FORCEINLINE void stream(double* p, f64x4 v) noexcept { _mm256_stream_pd(p, v); }
GYRO_FORCEINLINE f32x8 set1_8f(float s) noexcept { return _mm256_set1_ps(s); }
GYRO_FORCEINLINE f64x4 set1_4d(double s) noexcept { return _mm256_set1_pd(s); }
GYRO_FORCEINLINE f32x8 zero_8f() noexcept { return _mm256_setzero_ps(); }
GYRO_FORCEINLINE f64x4 zero_4d() noexcept { return _mm256_setzero_pd(); }
GYRO_FORCEINLINE i32x8 setr_i32x8(int a0, int a1, int a2, int a3, int a4, int a5, int a6,
                                  int a7) noexcept {
    return _mm256_setr_epi32(a0, a1, a2, a3, a4, a5, a6, a7);
}
GYRO_FORCEINLINE f32x8 add(f32x8 a, f32x8 b) noexcept { return _mm256_add_ps(a, b); }
GYRO_FORCEINLINE f64x4 add(f64x4 a, f64x4 b) noexcept { return _mm256_add_pd(a, b); }
GYRO_FORCEINLINE f32x8 sub(f32x8 a, f32x8 b) noexcept { return _mm256_sub_ps(a, b); }
GYRO_FORCEINLINE f64x4 sub(f64x4 a, f64x4 b) noexcept { return _mm256_sub_pd(a, b); }
GYRO_FORCEINLINE f32x8 mul(f32x8 a, f32x8 b) noexcept { return _mm256_mul_ps(a, b); }
GYRO_FORCEINLINE f64x4 mul(f64x4 a, f64x4 b) noexcept { return _mm256_mul_pd(a, b); }
GYRO_FORCEINLINE f32x8 div(f32x8 a, f32x8 b) noexcept { return _mm256_div_ps(a, b); }
GYRO_FORCEINLINE f64x4 div(f64x4 a, f64x4 b) noexcept { return _mm256_div_pd(a, b); }
GYRO_FORCEINLINE f32x8 sqrt(f32x8 a) noexcept { return _mm256_sqrt_ps(a); }
GYRO_FORCEINLINE f64x4 sqrt(f64x4 a) noexcept { return _mm256_sqrt_pd(a); }
#if defined(__FMA__)
GYRO_FORCEINLINE f32x8 fmadd(f32x8 a, f32x8 b, f32x8 c) noexcept {
    return _mm256_fmadd_ps(a, b, c);
}
GYRO_FORCEINLINE f64x4 fmadd(f64x4 a, f64x4 b, f64x4 c) noexcept {
    return _mm256_fmadd_pd(a, b, c);
}
GYRO_FORCEINLINE f32x8 fmsub(f32x8 a, f32x8 b, f32x8 c) noexcept {
    return _mm256_fmsub_ps(a, b, c);
}
GYRO_FORCEINLINE f64x4 fmsub(f64x4 a, f64x4 b, f64x4 c) noexcept {
    return _mm256_fmsub_pd(a, b, c);
}
#endif
GYRO_FORCEINLINE f32x8 cmplt(f32x8 a, f32x8 b) noexcept { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
GYRO_FORCEINLINE f64x4 cmplt(f64x4 a, f64x4 b) noexcept { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
GYRO_FORCEINLINE f32x8 bit_and(f32x8 a, f32x8 b) noexcept { return _mm256_and_ps(a, b); }
GYRO_FORCEINLINE f64x4 bit_and(f64x4 a, f64x4 b) noexcept { return _mm256_and_pd(a, b); }
GYRO_FORCEINLINE f32x8 bit_xor(f32x8 a, f32x8 b) noexcept { return _mm256_xor_ps(a, b); }
GYRO_FORCEINLINE f64x4 bit_xor(f64x4 a, f64x4 b) noexcept { return _mm256_xor_pd(a, b); }
GYRO_FORCEINLINE int movemask(f32x8 a) noexcept { return _mm256_movemask_ps(a); }
template <int M> GYRO_FORCEINLINE f32x8 blend(f32x8 a, f32x8 b) noexcept {
    return _mm256_blend_ps(a, b, M);
}
template <int M> GYRO_FORCEINLINE f64x4 blend(f64x4 a, f64x4 b) noexcept {
    return _mm256_blend_pd(a, b, M);
}
GYRO_FORCEINLINE f32x8 permutevar(f32x8 a, i32x8 idx) noexcept {
    return _mm256_permutevar8x32_ps(a, idx);
}
template <int Imm> GYRO_FORCEINLINE f64x4 permute4x64(f64x4 a) noexcept {
    return _mm256_permute4x64_pd(a, Imm);
}
template <int Imm> GYRO_FORCEINLINE f64x4 permute2f128(f64x4 a, f64x4 b) noexcept {
    return _mm256_permute2f128_pd(a, b, Imm);
}
template <int Imm> GYRO_FORCEINLINE f32x8 shuffle(f32x8 a, f32x8 b) noexcept {
    return _mm256_shuffle_ps(a, b, Imm);
}
GYRO_FORCEINLINE f32x8 unpacklo(f32x8 a, f32x8 b) noexcept { return _mm256_unpacklo_ps(a, b); }
GYRO_FORCEINLINE f32x8 unpackhi(f32x8 a, f32x8 b) noexcept { return _mm256_unpackhi_ps(a, b); }
GYRO_FORCEINLINE f64x4 unpacklo(f64x4 a, f64x4 b) noexcept { return _mm256_unpacklo_pd(a, b); }
GYRO_FORCEINLINE f64x4 unpackhi(f64x4 a, f64x4 b) noexcept { return _mm256_unpackhi_pd(a, b); }
GYRO_FORCEINLINE f64x2 low128(f64x4 a) noexcept { return _mm256_castpd256_pd128(a); }
template <int I> GYRO_FORCEINLINE f64x2 extract128(f64x4 a) noexcept {
    return _mm256_extractf128_pd(a, I);
}
GYRO_FORCEINLINE f32x8 widen128(f32x4 a) noexcept { return _mm256_castps128_ps256(a); }
GYRO_FORCEINLINE f64x4 widen128(f64x2 a) noexcept { return _mm256_castpd128_pd256(a); }
GYRO_FORCEINLINE f32x8 combine(f32x4 lo, f32x4 hi) noexcept {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(lo), hi, 1);
}
GYRO_FORCEINLINE f64x4 combine(f64x2 lo, f64x2 hi) noexcept {
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(lo), hi, 1);
}
#endif
#endif // __AVX2__

// ---- 512-bit: AVX-512F --------------------------------------------------------------------------
#if defined(__AVX512F__)
using mask16 = unsigned short;
using mask8 = unsigned char;
#if defined(GYRO_DETAIL_X86_VEC_BUILTINS)
using f32x16 = float __attribute__((vector_size(64)));
using f64x8 = double __attribute__((vector_size(64)));
using i32x16 = int __attribute__((vector_size(64)));
using i64x8 = long long __attribute__((vector_size(64)));
using f32x16_u __attribute__((aligned(1), may_alias)) = f32x16;
using f64x8_u __attribute__((aligned(1), may_alias)) = f64x8;
using i32x16_u __attribute__((aligned(1), may_alias)) = i32x16;
using i64x8_u __attribute__((aligned(1), may_alias)) = i64x8;
/// The rounding argument of the builtins that take one: the current mode
/// (_MM_FROUND_CUR_DIRECTION).
/// GCC declares the masks of those builtins as signed, clang as unsigned.
inline constexpr int round_current = 4;
#if defined(__clang__)
using rmask16 = unsigned short;
using rmask8 = unsigned char;
#else
using rmask16 = short;
using rmask8 = char;
#endif

// Unaligned loads and stores (_mm512_loadu_ps, _mm512_storeu_ps, _mm512_loadu_si512, ...).
GYRO_FORCEINLINE f32x16 load512(const float* p) noexcept {
    return *reinterpret_cast<const f32x16_u*>(p);
}
GYRO_FORCEINLINE f64x8 load512(const double* p) noexcept {
    return *reinterpret_cast<const f64x8_u*>(p);
}
GYRO_FORCEINLINE i32x16 load512(const int* p) noexcept {
    return *reinterpret_cast<const i32x16_u*>(p);
}
GYRO_FORCEINLINE i64x8 load512(const long long* p) noexcept {
    return *reinterpret_cast<const i64x8_u*>(p);
}
GYRO_FORCEINLINE void store(float* p, f32x16 v) noexcept { *reinterpret_cast<f32x16_u*>(p) = v; }
GYRO_FORCEINLINE void store(double* p, f64x8 v) noexcept { *reinterpret_cast<f64x8_u*>(p) = v; }
/// The lanes whose bit of k is set; the others read as zero and are not accessed
/// (_mm512_maskz_loadu_ps, ..._pd).
GYRO_FORCEINLINE f32x16 maskz_load(mask16 k, const float* p) noexcept {
    return __builtin_ia32_loadups512_mask(p, f32x16{}, k);
}
GYRO_FORCEINLINE f64x8 maskz_load(mask8 k, const double* p) noexcept {
    return __builtin_ia32_loadupd512_mask(p, f64x8{}, k);
}
/// Stores the lanes whose bit of k is set; nothing else is accessed (_mm512_mask_storeu_ps, _pd).
GYRO_FORCEINLINE void store(float* p, mask16 k, f32x16 v) noexcept {
    __builtin_ia32_storeups512_mask(p, v, k);
}
GYRO_FORCEINLINE void store(double* p, mask8 k, f64x8 v) noexcept {
    __builtin_ia32_storeupd512_mask(p, v, k);
}
/// Non-temporal store to a 64-byte-aligned address (_mm512_stream_ps, _mm512_stream_pd).
GYRO_FORCEINLINE void stream(float* p, f32x16 v) noexcept {
#if defined(__clang__)
    __builtin_nontemporal_store(v, reinterpret_cast<f32x16*>(p));
#else
    __builtin_ia32_movntps512(p, v);
#endif
}
GYRO_FORCEINLINE void stream(double* p, f64x8 v) noexcept {
#if defined(__clang__)
    __builtin_nontemporal_store(v, reinterpret_cast<f64x8*>(p));
#else
    __builtin_ia32_movntpd512(p, v);
#endif
}
/// Every lane s (_mm512_set1_ps, _pd); zero (_mm512_setzero_ps, _pd).
GYRO_FORCEINLINE f32x16 set1_16f(float s) noexcept {
    return f32x16{s, s, s, s, s, s, s, s, s, s, s, s, s, s, s, s};
}
GYRO_FORCEINLINE f64x8 set1_8d(double s) noexcept { return f64x8{s, s, s, s, s, s, s, s}; }
GYRO_FORCEINLINE f32x16 zero_16f() noexcept { return f32x16{}; }
/// The integer lanes in order (_mm512_setr_epi32, _mm512_setr_epi64).
GYRO_FORCEINLINE i32x16 setr_i32x16(int a0, int a1, int a2, int a3, int a4, int a5, int a6, int a7,
                                    int a8, int a9, int a10, int a11, int a12, int a13, int a14,
                                    int a15) noexcept {
    return i32x16{a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15};
}
GYRO_FORCEINLINE i64x8 setr_i64x8(long long a0, long long a1, long long a2, long long a3,
                                  long long a4, long long a5, long long a6, long long a7) noexcept {
    return i64x8{a0, a1, a2, a3, a4, a5, a6, a7};
}

// Lane-wise arithmetic, one rounding each (_mm512_add_ps, _sub_, _mul_, _div_; _pd).
GYRO_FORCEINLINE f32x16 add(f32x16 a, f32x16 b) noexcept { return a + b; }
GYRO_FORCEINLINE f64x8 add(f64x8 a, f64x8 b) noexcept { return a + b; }
GYRO_FORCEINLINE f32x16 sub(f32x16 a, f32x16 b) noexcept { return a - b; }
GYRO_FORCEINLINE f64x8 sub(f64x8 a, f64x8 b) noexcept { return a - b; }
GYRO_FORCEINLINE f32x16 mul(f32x16 a, f32x16 b) noexcept { return a * b; }
GYRO_FORCEINLINE f64x8 mul(f64x8 a, f64x8 b) noexcept { return a * b; }
GYRO_FORCEINLINE f32x16 div(f32x16 a, f32x16 b) noexcept { return a / b; }
GYRO_FORCEINLINE f64x8 div(f64x8 a, f64x8 b) noexcept { return a / b; }
/// a·b + c, a·b − c with one rounding (_mm512_fmadd_ps, _mm512_fmsub_ps; _pd).
GYRO_FORCEINLINE f32x16 fmadd(f32x16 a, f32x16 b, f32x16 c) noexcept {
    return __builtin_ia32_vfmaddps512_mask(a, b, c, static_cast<rmask16>(-1), round_current);
}
GYRO_FORCEINLINE f64x8 fmadd(f64x8 a, f64x8 b, f64x8 c) noexcept {
    return __builtin_ia32_vfmaddpd512_mask(a, b, c, mask8(0xFF), round_current);
}
#if defined(__clang__)
GYRO_FORCEINLINE f32x16 fmsub(f32x16 a, f32x16 b, f32x16 c) noexcept {
    return __builtin_ia32_vfmaddps512_mask(a, b, -c, mask16(0xFFFF), round_current);
}
#else
GYRO_FORCEINLINE f32x16 fmsub(f32x16 a, f32x16 b, f32x16 c) noexcept {
    return __builtin_ia32_vfmsubps512_mask(a, b, c, static_cast<rmask16>(-1), round_current);
}
#endif
/// Lane i: a·b where bit i of k is set, else 0 (_mm512_maskz_mul_ps).
GYRO_FORCEINLINE f32x16 maskz_mul(mask16 k, f32x16 a, f32x16 b) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectps_512(k, a * b, f32x16{});
#else
    return __builtin_ia32_mulps512_mask(a, b, f32x16{}, static_cast<rmask16>(k), round_current);
#endif
}
/// Lane i: √a where bit i of k is set, else src (_mm512_mask_sqrt_ps, _pd).
GYRO_FORCEINLINE f32x16 mask_sqrt(f32x16 src, mask16 k, f32x16 a) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectps_512(k, __builtin_ia32_sqrtps512(a, round_current), src);
#else
    return __builtin_ia32_sqrtps512_mask(a, src, static_cast<rmask16>(k), round_current);
#endif
}
GYRO_FORCEINLINE f64x8 mask_sqrt(f64x8 src, mask8 k, f64x8 a) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectpd_512(k, __builtin_ia32_sqrtpd512(a, round_current), src);
#else
    return __builtin_ia32_sqrtpd512_mask(a, src, static_cast<rmask8>(k), round_current);
#endif
}
/// Lane i from b where bit i of k is set, else from a (_mm512_mask_blend_ps, _pd).
GYRO_FORCEINLINE f32x16 mask_blend(mask16 k, f32x16 a, f32x16 b) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectps_512(k, b, a);
#else
    return __builtin_ia32_blendmps_512_mask(a, b, k);
#endif
}
GYRO_FORCEINLINE f64x8 mask_blend(mask8 k, f64x8 a, f64x8 b) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectpd_512(k, b, a);
#else
    return __builtin_ia32_blendmpd_512_mask(a, b, k);
#endif
}
/// Lane i: a[idx[i] mod L] where bit i of k is set, else src (_mm512_mask_permutexvar_ps, _pd).
GYRO_FORCEINLINE f32x16 mask_permutexvar(f32x16 src, mask16 k, i32x16 idx, f32x16 a) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectps_512(k, __builtin_ia32_permvarsf512(a, idx), src);
#else
    return __builtin_ia32_permvarsf512_mask(a, idx, src, k);
#endif
}
GYRO_FORCEINLINE f64x8 mask_permutexvar(f64x8 src, mask8 k, i64x8 idx, f64x8 a) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectpd_512(k, __builtin_ia32_permvardf512(a, idx), src);
#else
    return __builtin_ia32_permvardf512_mask(a, idx, src, k);
#endif
}
/// Lane i: lane idx[i] mod L of a, or of b when idx[i] has bit L set (_mm512_permutex2var_ps, _pd).
GYRO_FORCEINLINE f32x16 permutex2var(f32x16 a, i32x16 idx, f32x16 b) noexcept {
#if defined(__clang__)
    return __builtin_ia32_vpermi2varps512(a, idx, b);
#else
    return __builtin_ia32_vpermt2varps512_mask(idx, a, b, mask16(0xFFFF));
#endif
}
GYRO_FORCEINLINE f64x8 permutex2var(f64x8 a, i64x8 idx, f64x8 b) noexcept {
#if defined(__clang__)
    return __builtin_ia32_vpermi2varpd512(a, idx, b);
#else
    return __builtin_ia32_vpermt2varpd512_mask(idx, a, b, mask8(0xFF));
#endif
}
/// Where bit i of k is set, lane i of _mm512_shuffle_f32x4(a, b, Imm) (128-bit lanes: two of a
/// then two of b), else src (_mm512_mask_shuffle_f32x4, _f64x2).
template <int Imm>
GYRO_FORCEINLINE f32x16 mask_shuffle128(f32x16 src, mask16 k, f32x16 a, f32x16 b) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectps_512(k, __builtin_ia32_shuf_f32x4(a, b, Imm), src);
#else
    return __builtin_ia32_shuf_f32x4_mask(a, b, Imm, src, k);
#endif
}
template <int Imm>
GYRO_FORCEINLINE f64x8 mask_shuffle128(f64x8 src, mask8 k, f64x8 a, f64x8 b) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectpd_512(k, __builtin_ia32_shuf_f64x2(a, b, Imm), src);
#else
    return __builtin_ia32_shuf_f64x2_mask(a, b, Imm, src, k);
#endif
}
/// Where bit i of k is set, lane i of _mm512_permute_ps(a, Imm) (within each 128-bit lane), else
/// src (_mm512_mask_permute_ps).
template <int Imm> GYRO_FORCEINLINE f32x16 mask_permute(f32x16 src, mask16 k, f32x16 a) noexcept {
#if defined(__clang__)
    return __builtin_ia32_selectps_512(k, __builtin_ia32_vpermilps512(a, Imm), src);
#else
    return __builtin_ia32_vpermilps512_mask(a, Imm, src, k);
#endif
}
/// Bit i set where lane i of a & b is not zero (_mm512_test_epi32_mask).
GYRO_FORCEINLINE mask16 test_mask(i32x16 a, i32x16 b) noexcept {
#if defined(__clang__)
    return __builtin_ia32_cmpd512_mask(a & b, i32x16{}, 4, mask16(0xFFFF));
#else
    return __builtin_ia32_ptestmd512(a, b, mask16(0xFFFF));
#endif
}
/// a in the low 128 bits, zeros above (_mm512_zextps128_ps512, _mm512_zextpd128_pd512).
GYRO_FORCEINLINE f32x16 zext128(f32x4 a) noexcept {
#if defined(__clang__)
    return __builtin_shufflevector(a, f32x4{}, 0, 1, 2, 3, 4, 5, 6, 7, 4, 5, 6, 7, 4, 5, 6, 7);
#else
    return __builtin_ia32_insertf32x4_mask(f32x16{}, a, 0, f32x16{}, mask16(0xFFFF));
#endif
}
GYRO_FORCEINLINE f64x8 zext128(f64x2 a) noexcept {
#if defined(__clang__)
    return __builtin_shufflevector(a, f64x2{}, 0, 1, 2, 3, 2, 3, 2, 3);
#else
    return reinterpret_cast<f64x8>(__builtin_ia32_insertf32x4_mask(
        f32x16{}, reinterpret_cast<f32x4>(a), 0, f32x16{}, mask16(0xFFFF)));
#endif
}

#else // intrinsics
using f32x16 = __m512;
using f64x8 = __m512d;
using i32x16 = __m512i;
using i64x8 = __m512i;

GYRO_FORCEINLINE f32x16 load512(const float* p) noexcept { return _mm512_loadu_ps(p); }
GYRO_FORCEINLINE f64x8 load512(const double* p) noexcept { return _mm512_loadu_pd(p); }
GYRO_FORCEINLINE __m512i load512(const int* p) noexcept { return _mm512_loadu_si512(p); }
GYRO_FORCEINLINE __m512i load512(const long long* p) noexcept { return _mm512_loadu_si512(p); }
GYRO_FORCEINLINE void store(float* p, f32x16 v) noexcept { _mm512_storeu_ps(p, v); }
GYRO_FORCEINLINE void store(double* p, f64x8 v) noexcept { _mm512_storeu_pd(p, v); }
GYRO_FORCEINLINE f32x16 maskz_load(mask16 k, const float* p) noexcept {
    return _mm512_maskz_loadu_ps(k, p);
}
GYRO_FORCEINLINE f64x8 maskz_load(mask8 k, const double* p) noexcept {
    return _mm512_maskz_loadu_pd(k, p);
}
GYRO_FORCEINLINE void store(float* p, mask16 k, f32x16 v) noexcept {
    _mm512_mask_storeu_ps(p, k, v);
}
GYRO_FORCEINLINE void store(double* p, mask8 k, f64x8 v) noexcept {
    _mm512_mask_storeu_pd(p, k, v);
}
GYRO_FORCEINLINE void stream(float* p, f32x16 v) noexcept { _mm512_stream_ps(p, v); }
GYRO_FORCEINLINE void stream(double* p, f64x8 v) noexcept { _mm512_stream_pd(p, v); }
GYRO_FORCEINLINE f32x16 set1_16f(float s) noexcept { return _mm512_set1_ps(s); }
GYRO_FORCEINLINE f64x8 set1_8d(double s) noexcept { return _mm512_set1_pd(s); }
GYRO_FORCEINLINE f32x16 zero_16f() noexcept { return _mm512_setzero_ps(); }
GYRO_FORCEINLINE i32x16 setr_i32x16(int a0, int a1, int a2, int a3, int a4, int a5, int a6, int a7,
                                    int a8, int a9, int a10, int a11, int a12, int a13, int a14,
                                    int a15) noexcept {
    return _mm512_setr_epi32(a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15);
}
GYRO_FORCEINLINE i64x8 setr_i64x8(long long a0, long long a1, long long a2, long long a3,
                                  long long a4, long long a5, long long a6, long long a7) noexcept {
    return _mm512_setr_epi64(a0, a1, a2, a3, a4, a5, a6, a7);
}
GYRO_FORCEINLINE f32x16 add(f32x16 a, f32x16 b) noexcept { return _mm512_add_ps(a, b); }
GYRO_FORCEINLINE f64x8 add(f64x8 a, f64x8 b) noexcept { return _mm512_add_pd(a, b); }
GYRO_FORCEINLINE f32x16 sub(f32x16 a, f32x16 b) noexcept { return _mm512_sub_ps(a, b); }
GYRO_FORCEINLINE f64x8 sub(f64x8 a, f64x8 b) noexcept { return _mm512_sub_pd(a, b); }
GYRO_FORCEINLINE f32x16 mul(f32x16 a, f32x16 b) noexcept { return _mm512_mul_ps(a, b); }
GYRO_FORCEINLINE f64x8 mul(f64x8 a, f64x8 b) noexcept { return _mm512_mul_pd(a, b); }
GYRO_FORCEINLINE f32x16 div(f32x16 a, f32x16 b) noexcept { return _mm512_div_ps(a, b); }
GYRO_FORCEINLINE f64x8 div(f64x8 a, f64x8 b) noexcept { return _mm512_div_pd(a, b); }
GYRO_FORCEINLINE f32x16 fmadd(f32x16 a, f32x16 b, f32x16 c) noexcept {
    return _mm512_fmadd_ps(a, b, c);
}
GYRO_FORCEINLINE f64x8 fmadd(f64x8 a, f64x8 b, f64x8 c) noexcept {
    return _mm512_fmadd_pd(a, b, c);
}
GYRO_FORCEINLINE f32x16 fmsub(f32x16 a, f32x16 b, f32x16 c) noexcept {
    return _mm512_fmsub_ps(a, b, c);
}
GYRO_FORCEINLINE f32x16 maskz_mul(mask16 k, f32x16 a, f32x16 b) noexcept {
    return _mm512_maskz_mul_ps(k, a, b);
}
GYRO_FORCEINLINE f32x16 mask_sqrt(f32x16 src, mask16 k, f32x16 a) noexcept {
    return _mm512_mask_sqrt_ps(src, k, a);
}
GYRO_FORCEINLINE f64x8 mask_sqrt(f64x8 src, mask8 k, f64x8 a) noexcept {
    return _mm512_mask_sqrt_pd(src, k, a);
}
GYRO_FORCEINLINE f32x16 mask_blend(mask16 k, f32x16 a, f32x16 b) noexcept {
    return _mm512_mask_blend_ps(k, a, b);
}
GYRO_FORCEINLINE f64x8 mask_blend(mask8 k, f64x8 a, f64x8 b) noexcept {
    return _mm512_mask_blend_pd(k, a, b);
}
GYRO_FORCEINLINE f32x16 mask_permutexvar(f32x16 src, mask16 k, i32x16 idx, f32x16 a) noexcept {
    return _mm512_mask_permutexvar_ps(src, k, idx, a);
}
GYRO_FORCEINLINE f64x8 mask_permutexvar(f64x8 src, mask8 k, i64x8 idx, f64x8 a) noexcept {
    return _mm512_mask_permutexvar_pd(src, k, idx, a);
}
GYRO_FORCEINLINE f32x16 permutex2var(f32x16 a, i32x16 idx, f32x16 b) noexcept {
    return _mm512_permutex2var_ps(a, idx, b);
}
GYRO_FORCEINLINE f64x8 permutex2var(f64x8 a, i64x8 idx, f64x8 b) noexcept {
    return _mm512_permutex2var_pd(a, idx, b);
}
template <int Imm>
GYRO_FORCEINLINE f32x16 mask_shuffle128(f32x16 src, mask16 k, f32x16 a, f32x16 b) noexcept {
    return _mm512_mask_shuffle_f32x4(src, k, a, b, Imm);
}
template <int Imm>
GYRO_FORCEINLINE f64x8 mask_shuffle128(f64x8 src, mask8 k, f64x8 a, f64x8 b) noexcept {
    return _mm512_mask_shuffle_f64x2(src, k, a, b, Imm);
}
template <int Imm> GYRO_FORCEINLINE f32x16 mask_permute(f32x16 src, mask16 k, f32x16 a) noexcept {
    return _mm512_mask_permute_ps(src, k, a, Imm);
}
GYRO_FORCEINLINE mask16 test_mask(i32x16 a, i32x16 b) noexcept {
    return _mm512_test_epi32_mask(a, b);
}
GYRO_FORCEINLINE f32x16 zext128(f32x4 a) noexcept { return _mm512_zextps128_ps512(a); }
GYRO_FORCEINLINE f64x8 zext128(f64x2 a) noexcept { return _mm512_zextpd128_pd512(a); }
#endif
#endif // __AVX512F__

} // namespace GYRO_BATCH_ISA_NS
} // namespace gyro::detail::x86v
