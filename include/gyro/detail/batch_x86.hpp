// gyro/detail/batch_x86.hpp — the x86 SIMD paths of batch.hpp (internal): AVX-512F, AVX2 (+FMA
// when the target has it) or SSE2, chosen at compile time from the target macros. Define
// GYRO_BATCH_NO_AVX512 to stop at AVX2, GYRO_BATCH_SCALAR (before batch.hpp) to skip this header.
//
// One matrix M (the quaternion's, see batch_scalar.hpp), arrays of structures x y z x y z ...:
// - AVX-512, float, n ≤ 2048 (in L1): 5 vectors in 15 lanes of a register, masked loads and
//   stores, 2 one-source permutations + 3 multiply-adds per 5 vectors (aos5_f32).
// - AVX-512 otherwise: blocks of L vectors = 3 registers; each output register is computed
//   directly from two-source permutations of the input registers (direct3): 6 permutations + 9
//   multiply-adds per block, no de-interleave. (Masked stores to lines that are not in L1 are
//   slow, so aos5_f32 is used only for arrays that fit in L1 and stops at 2048.)
// - AVX2, SSE2: the 3 registers are split into x, y, z registers with blends and one permutation
//   per coordinate (SSE2: shuffles), multiplied, and merged back (blend3).
// - Outputs of GYRO_BATCH_STREAM_BYTES or more (out != in) use streaming stores, after a short
//   peel that aligns the output to 64 bytes; SoA likewise when the 3 outputs share an alignment.
// Many quaternions (AVX-512, and SSE2 float): 4×4 transposes of the quaternions, rotate(q, v)'s
// arithmetic on whole registers; AVX2: the compiler-vectorized scalar loop (faster there).
// Pairwise products: detail/batch_quat.hpp (quaternions side by side in a register); this
// header's multiply is the scalar loop, for double on SSE2. Tails: masked (AVX-512) or scalar.
// The benchmarks behind each choice: docs/performance.md.
//
// The AVX2 and AVX-512 operations come from x86_vec.hpp (no <immintrin.h> under GCC and clang).
//
// Includes: batch_scalar.hpp, x86_vec.hpp (and through it <emmintrin.h>), <cstddef>, <cstdint>,
// <utility>.
#pragma once

#include "batch_scalar.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>

#if defined(__AVX512F__) && !defined(GYRO_BATCH_NO_AVX512)
#define GYRO_BATCH_X86_LEVEL 3
#define GYRO_BATCH_SIMD_ISA "avx512"
#elif defined(__AVX2__)
#define GYRO_BATCH_X86_LEVEL 2
#define GYRO_BATCH_SIMD_ISA "avx2"
#elif defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#define GYRO_BATCH_X86_LEVEL 1
#define GYRO_BATCH_SIMD_ISA "sse2"
#endif

#if defined(GYRO_BATCH_X86_LEVEL)
#define GYRO_BATCH_HAVE_SIMD 1
#include "x86_vec.hpp"

namespace gyro::detail::simd {
inline namespace GYRO_BATCH_ISA_NS { // see batch_isa.hpp

// ---- lane bookkeeping for three interleaved registers ----------------------------------------
// Lane j of register r (r = 0, 1, 2) of a block holds position p = r·L + j of the x y z x y z ...
// stream: coordinate p mod 3 of vector p div 3. Because L is a power of two, r ↦ r·L mod 3 is a
// bijection, so each lane j has exactly one register holding coordinate c there.

/// The lanes j of register r that hold coordinate c, as a bit mask.
constexpr unsigned lane_mask(int lanes, int reg, int coord) noexcept {
    unsigned m = 0;
    for (int j = 0; j < lanes; ++j)
        if ((reg * lanes + j) % 3 == coord) m |= 1u << j;
    return m;
}
/// After the blends, coordinate c of vector i sits in lane (3i + c) mod L.
constexpr int gather_lane(int lanes, int coord, int i) noexcept { return (3 * i + coord) % lanes; }
/// The inverse permutation: lane j of the blended register takes vector scatter_lane(L, c, j).
constexpr int scatter_lane(int lanes, int coord, int j) noexcept {
    for (int k = 0; k < lanes; ++k)
        if ((3 * k + coord) % lanes == j) return k;
    return 0;
}

// Gathers x, y, z of L vectors from three registers (K provides blend<mask> and
// permute<coord, scatter>).
template <class K, class R>
inline void split_by_blend(R r0, R r1, R r2, R& x, R& y, R& z) noexcept {
    constexpr int L = K::lanes;
    x = K::template permute<0, false>(
        K::template blend<lane_mask(L, 2, 0)>(K::template blend<lane_mask(L, 1, 0)>(r0, r1), r2));
    y = K::template permute<1, false>(
        K::template blend<lane_mask(L, 2, 1)>(K::template blend<lane_mask(L, 1, 1)>(r0, r1), r2));
    z = K::template permute<2, false>(
        K::template blend<lane_mask(L, 2, 2)>(K::template blend<lane_mask(L, 1, 2)>(r0, r1), r2));
}
// The inverse of split_by_blend.
template <class K, class R>
inline void merge_by_blend(R x, R y, R z, R& r0, R& r1, R& r2) noexcept {
    constexpr int L = K::lanes;
    const R s0 = K::template permute<0, true>(x);
    const R s1 = K::template permute<1, true>(y);
    const R s2 = K::template permute<2, true>(z);
    r0 = K::template blend<lane_mask(L, 0, 2)>(K::template blend<lane_mask(L, 0, 1)>(s0, s1), s2);
    r1 = K::template blend<lane_mask(L, 1, 2)>(K::template blend<lane_mask(L, 1, 1)>(s0, s1), s2);
    r2 = K::template blend<lane_mask(L, 2, 2)>(K::template blend<lane_mask(L, 2, 1)>(s0, s1), s2);
}

// ---- one kernel description per instruction set and scalar ------------------------------------
// Each K has: scalar, reg, lanes, load, store, stream (64-byte-aligned address), set1, mul,
// fmadd(a, b, c) = a·b + c, split (3 interleaved registers → x, y, z), merge (the inverse).

#if GYRO_BATCH_X86_LEVEL >= 3
struct avx512_f32 {
    using scalar = float;
    using reg = x86v::f32x16;
    using mask = x86v::mask16;
    static constexpr int lanes = 16;
    static reg load(const float* p) noexcept { return x86v::load512(p); }
    static void store(float* p, reg v) noexcept { x86v::store(p, v); }
    static void stream(float* p, reg v) noexcept { x86v::stream(p, v); }
    static reg set1(float s) noexcept { return x86v::set1_16f(s); }
    static reg mul(reg a, reg b) noexcept { return x86v::mul(a, b); }
    static reg fmadd(reg a, reg b, reg c) noexcept { return x86v::fmadd(a, b, c); }
    static reg add(reg a, reg b) noexcept { return x86v::add(a, b); }
    static reg sub(reg a, reg b) noexcept { return x86v::sub(a, b); }
    template <int Imm> static reg lanes128(reg a, reg b) noexcept {
        return x86v::mask_shuffle128<Imm>(a, mask(0xFFFF), a, b); // masked: see permute
    }
    static mask first(std::size_t count) noexcept {
        return count >= 16 ? mask(0xFFFF) : static_cast<mask>((1u << count) - 1u);
    }
    static reg load(const float* p, std::size_t count) noexcept {
        return x86v::maskz_load(first(count), p);
    }
    static void store(float* p, reg v, std::size_t count) noexcept {
        x86v::store(p, first(count), v);
    }
    template <unsigned M> static reg blend(reg a, reg b) noexcept {
        return x86v::mask_blend(static_cast<mask>(M), a, b);
    }
    template <int C, bool Scatter, int... I>
    static x86v::i32x16 index(std::integer_sequence<int, I...>) noexcept {
        const int v[16] = {(Scatter ? scatter_lane(16, C, I) : gather_lane(16, C, I))...};
        return x86v::load512(v);
    }
    template <int C, bool Scatter> static reg permute(reg a) noexcept {
        // The masked form with an explicit source, as with the intrinsics (GCC warns,
        // -Wmaybe-uninitialized, about the undefined source of plain _mm512_permutexvar_ps).
        return x86v::mask_permutexvar(a, mask(0xFFFF),
                                      index<C, Scatter>(std::make_integer_sequence<int, 16>{}), a);
    }
    template <class Idx, int... I>
    static x86v::i32x16 index_of(std::integer_sequence<int, I...>) noexcept {
        constexpr int v[16] = {Idx::at(I)...};
        return x86v::load512(v);
    }
    template <class Idx> static reg permute2(reg a, reg b) noexcept {
        return x86v::permutex2var(a, index_of<Idx>(std::make_integer_sequence<int, 16>{}), b);
    }
    template <unsigned M, class Idx> static reg permute_masked(reg t, reg c) noexcept {
        return x86v::mask_permutexvar(t, static_cast<mask>(M),
                                      index_of<Idx>(std::make_integer_sequence<int, 16>{}), c);
    }
    static void split(reg a, reg b, reg c, reg& x, reg& y, reg& z) noexcept {
        split_by_blend<avx512_f32>(a, b, c, x, y, z);
    }
    static void merge(reg x, reg y, reg z, reg& a, reg& b, reg& c) noexcept {
        merge_by_blend<avx512_f32>(x, y, z, a, b, c);
    }
};

struct avx512_f64 {
    using scalar = double;
    using reg = x86v::f64x8;
    using mask = x86v::mask8;
    static constexpr int lanes = 8;
    static reg load(const double* p) noexcept { return x86v::load512(p); }
    static void store(double* p, reg v) noexcept { x86v::store(p, v); }
    static void stream(double* p, reg v) noexcept { x86v::stream(p, v); }
    static reg set1(double s) noexcept { return x86v::set1_8d(s); }
    static reg mul(reg a, reg b) noexcept { return x86v::mul(a, b); }
    static reg fmadd(reg a, reg b, reg c) noexcept { return x86v::fmadd(a, b, c); }
    static reg add(reg a, reg b) noexcept { return x86v::add(a, b); }
    static reg sub(reg a, reg b) noexcept { return x86v::sub(a, b); }
    template <int Imm> static reg lanes128(reg a, reg b) noexcept {
        return x86v::mask_shuffle128<Imm>(a, mask(0xFF), a, b); // masked: see permute
    }
    static mask first(std::size_t count) noexcept {
        return count >= 8 ? mask(0xFF) : static_cast<mask>((1u << count) - 1u);
    }
    static reg load(const double* p, std::size_t count) noexcept {
        return x86v::maskz_load(first(count), p);
    }
    static void store(double* p, reg v, std::size_t count) noexcept {
        x86v::store(p, first(count), v);
    }
    template <unsigned M> static reg blend(reg a, reg b) noexcept {
        return x86v::mask_blend(static_cast<mask>(M), a, b);
    }
    template <int C, bool Scatter, int... I>
    static x86v::i64x8 index(std::integer_sequence<int, I...>) noexcept {
        const long long v[8] = {(Scatter ? scatter_lane(8, C, I) : gather_lane(8, C, I))...};
        return x86v::load512(v);
    }
    template <int C, bool Scatter> static reg permute(reg a) noexcept {
        return x86v::mask_permutexvar(a, mask(0xFF),
                                      index<C, Scatter>(std::make_integer_sequence<int, 8>{}), a);
    }
    template <class Idx, int... I>
    static x86v::i64x8 index_of(std::integer_sequence<int, I...>) noexcept {
        constexpr long long v[8] = {Idx::at(I)...};
        return x86v::load512(v);
    }
    template <class Idx> static reg permute2(reg a, reg b) noexcept {
        return x86v::permutex2var(a, index_of<Idx>(std::make_integer_sequence<int, 8>{}), b);
    }
    template <unsigned M, class Idx> static reg permute_masked(reg t, reg c) noexcept {
        return x86v::mask_permutexvar(t, static_cast<mask>(M),
                                      index_of<Idx>(std::make_integer_sequence<int, 8>{}), c);
    }
    static void split(reg a, reg b, reg c, reg& x, reg& y, reg& z) noexcept {
        split_by_blend<avx512_f64>(a, b, c, x, y, z);
    }
    static void merge(reg x, reg y, reg z, reg& a, reg& b, reg& c) noexcept {
        merge_by_blend<avx512_f64>(x, y, z, a, b, c);
    }
};
#endif

#if GYRO_BATCH_X86_LEVEL >= 2
struct avx2_f32 {
    using scalar = float;
    using reg = x86v::f32x8;
    static constexpr int lanes = 8;
    static reg load(const float* p) noexcept { return x86v::load256(p); }
    static void store(float* p, reg v) noexcept { x86v::store(p, v); }
    static void stream(float* p, reg v) noexcept { x86v::stream(p, v); }
    static reg set1(float s) noexcept { return x86v::set1_8f(s); }
    static reg mul(reg a, reg b) noexcept { return x86v::mul(a, b); }
#if defined(__FMA__)
    static reg fmadd(reg a, reg b, reg c) noexcept { return x86v::fmadd(a, b, c); }
#else
    static reg fmadd(reg a, reg b, reg c) noexcept { return x86v::add(x86v::mul(a, b), c); }
#endif
    template <unsigned M> static reg blend(reg a, reg b) noexcept {
        return x86v::blend<static_cast<int>(M)>(a, b);
    }
    template <int C, bool Scatter, int... I>
    static x86v::i32x8 index(std::integer_sequence<int, I...>) noexcept {
        const int v[8] = {(Scatter ? scatter_lane(8, C, I) : gather_lane(8, C, I))...};
        return x86v::load256(v);
    }
    template <int C, bool Scatter> static reg permute(reg a) noexcept {
        return x86v::permutevar(a, index<C, Scatter>(std::make_integer_sequence<int, 8>{}));
    }
    static void split(reg a, reg b, reg c, reg& x, reg& y, reg& z) noexcept {
        split_by_blend<avx2_f32>(a, b, c, x, y, z);
    }
    static void merge(reg x, reg y, reg z, reg& a, reg& b, reg& c) noexcept {
        merge_by_blend<avx2_f32>(x, y, z, a, b, c);
    }
};

struct avx2_f64 {
    using scalar = double;
    using reg = x86v::f64x4;
    static constexpr int lanes = 4;
    static reg load(const double* p) noexcept { return x86v::load256(p); }
    static void store(double* p, reg v) noexcept { x86v::store(p, v); }
    static void stream(double* p, reg v) noexcept { x86v::stream(p, v); }
    static reg set1(double s) noexcept { return x86v::set1_4d(s); }
    static reg mul(reg a, reg b) noexcept { return x86v::mul(a, b); }
#if defined(__FMA__)
    static reg fmadd(reg a, reg b, reg c) noexcept { return x86v::fmadd(a, b, c); }
#else
    static reg fmadd(reg a, reg b, reg c) noexcept { return x86v::add(x86v::mul(a, b), c); }
#endif
    template <unsigned M> static reg blend(reg a, reg b) noexcept {
        return x86v::blend<static_cast<int>(M)>(a, b);
    }
    template <int C, bool Scatter> static constexpr int imm() noexcept {
        int r = 0;
        for (int i = 0; i < 4; ++i)
            r |= (Scatter ? scatter_lane(4, C, i) : gather_lane(4, C, i)) << (2 * i);
        return r;
    }
    template <int C, bool Scatter> static reg permute(reg a) noexcept {
        return x86v::permute4x64<imm<C, Scatter>()>(a);
    }
    static void split(reg a, reg b, reg c, reg& x, reg& y, reg& z) noexcept {
        split_by_blend<avx2_f64>(a, b, c, x, y, z);
    }
    static void merge(reg x, reg y, reg z, reg& a, reg& b, reg& c) noexcept {
        merge_by_blend<avx2_f64>(x, y, z, a, b, c);
    }
};
#endif

// SSE2 has neither blends nor lane permutations with an index: hand-made shuffles instead.
struct sse2_f32 {
    using scalar = float;
    using reg = __m128;
    static constexpr int lanes = 4;
    static reg load(const float* p) noexcept { return _mm_loadu_ps(p); }
    static void store(float* p, reg v) noexcept { _mm_storeu_ps(p, v); }
    static void stream(float* p, reg v) noexcept { _mm_stream_ps(p, v); }
    static reg set1(float s) noexcept { return _mm_set1_ps(s); }
    static reg mul(reg a, reg b) noexcept { return _mm_mul_ps(a, b); }
    static reg fmadd(reg a, reg b, reg c) noexcept { return _mm_add_ps(_mm_mul_ps(a, b), c); }
    // a = x0 y0 z0 x1, b = y1 z1 x2 y2, c = z2 x3 y3 z3 (7 shuffles each way).
    static void split(reg a, reg b, reg c, reg& x, reg& y, reg& z) noexcept {
        const reg x23 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2)); // x2 x2 x3 x3
        x = _mm_shuffle_ps(a, x23, _MM_SHUFFLE(2, 0, 3, 0));           // x0 x1 x2 x3
        const reg y01 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1)); // y0 y0 y1 y1
        const reg y23 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3)); // y2 y2 y3 y3
        y = _mm_shuffle_ps(y01, y23, _MM_SHUFFLE(2, 0, 2, 0));
        const reg z01 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2)); // z0 z0 z1 z1
        z = _mm_shuffle_ps(z01, c, _MM_SHUFFLE(3, 0, 2, 0));           // z0 z1 z2 z3
    }
    static void merge(reg x, reg y, reg z, reg& a, reg& b, reg& c) noexcept {
        const reg xy_lo = _mm_unpacklo_ps(x, y);                      // x0 y0 x1 y1
        const reg xy_hi = _mm_unpackhi_ps(x, y);                      // x2 y2 x3 y3
        const reg zx = _mm_shuffle_ps(z, x, _MM_SHUFFLE(3, 1, 2, 0)); // z0 z2 x1 x3
        const reg yz = _mm_shuffle_ps(y, z, _MM_SHUFFLE(3, 1, 3, 1)); // y1 y3 z1 z3
        a = _mm_shuffle_ps(xy_lo, zx, _MM_SHUFFLE(2, 0, 1, 0));       // x0 y0 z0 x1
        b = _mm_shuffle_ps(yz, xy_hi, _MM_SHUFFLE(1, 0, 2, 0));       // y1 z1 x2 y2
        c = _mm_shuffle_ps(zx, yz, _MM_SHUFFLE(3, 1, 3, 1));          // z2 x3 y3 z3
    }
};

struct sse2_f64 {
    using scalar = double;
    using reg = __m128d;
    static constexpr int lanes = 2;
    static reg load(const double* p) noexcept { return _mm_loadu_pd(p); }
    static void store(double* p, reg v) noexcept { _mm_storeu_pd(p, v); }
    static void stream(double* p, reg v) noexcept { _mm_stream_pd(p, v); }
    static reg set1(double s) noexcept { return _mm_set1_pd(s); }
    static reg mul(reg a, reg b) noexcept { return _mm_mul_pd(a, b); }
    static reg fmadd(reg a, reg b, reg c) noexcept { return _mm_add_pd(_mm_mul_pd(a, b), c); }
    // a = x0 y0, b = z0 x1, c = y1 z1 (one shuffle per register each way).
    static void split(reg a, reg b, reg c, reg& x, reg& y, reg& z) noexcept {
        x = _mm_shuffle_pd(a, b, 2); // a0 b1
        y = _mm_shuffle_pd(a, c, 1); // a1 c0
        z = _mm_shuffle_pd(b, c, 2); // b0 c1
    }
    static void merge(reg x, reg y, reg z, reg& a, reg& b, reg& c) noexcept {
        a = _mm_shuffle_pd(x, y, 0); // x0 y0
        b = _mm_shuffle_pd(z, x, 2); // z0 x1
        c = _mm_shuffle_pd(y, z, 3); // y1 z1
    }
};

// ---- the drivers --------------------------------------------------------------------------------

/// How many leading elements of `size` bytes to skip so that p becomes 64-byte aligned, or
/// `limit` when no such count below 64 exists (p not aligned to the scalar).
template <class T>
inline std::size_t peel_to_64(const T* p, std::size_t element_bytes, std::size_t limit) noexcept {
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    for (std::size_t k = 0; k < 64 && k < limit; ++k)
        if ((a + k * element_bytes) % 64 == 0) return k;
    return limit;
}

template <class K, bool Stream>
inline void aos_blocks(const matrix_regs<K>& m, const typename K::scalar* in,
                       typename K::scalar* out, std::size_t blocks) noexcept {
    constexpr int L = K::lanes;
    for (std::size_t b = 0; b < blocks; ++b, in += 3 * L, out += 3 * L) {
        typename K::reg x, y, z, ox, oy, oz, w0, w1, w2;
        K::split(K::load(in), K::load(in + L), K::load(in + 2 * L), x, y, z);
        m.apply(x, y, z, ox, oy, oz);
        K::merge(ox, oy, oz, w0, w1, w2);
        if constexpr (Stream) {
            K::stream(out, w0);
            K::stream(out + L, w1);
            K::stream(out + 2 * L, w2);
        } else {
            K::store(out, w0);
            K::store(out + L, w1);
            K::store(out + 2 * L, w2);
        }
    }
}

#if GYRO_BATCH_X86_LEVEL >= 3
// ---- AVX-512: each output register straight from the input registers --------------------------
// Output lane j of register r (coordinate c of some vector) needs three inputs of that vector:
// its own coordinate (the same lane: no shuffle), the next one (c + 1 mod 3) and the previous one
// (c + 2 mod 3). term 1 and term 2 gather those with a two-source permutation (vpermt2ps) of the
// input registers r and r ± 1; where a term needs three registers (double, the middle register),
// a masked one-source permutation adds the third. Per block: 3 loads, 6-7 permutations, 9
// multiply-adds, 3 stores — no de-interleave and no re-interleave.

/// Position in the block's x y z stream of the input that output position p needs for `term`.
constexpr int source_position(int p, int term) noexcept {
    const int c = p % 3;
    return p - c + (c + term) % 3;
}
/// The lowest and highest input register that (output register r, term) reads.
constexpr int source_reg_lo(int lanes, int r, int term) noexcept {
    int lo = 2;
    for (int j = 0; j < lanes; ++j) {
        const int s = source_position(r * lanes + j, term) / lanes;
        lo = s < lo ? s : lo;
    }
    return lo;
}
constexpr int source_reg_hi(int lanes, int r, int term) noexcept {
    int hi = 0;
    for (int j = 0; j < lanes; ++j) {
        const int s = source_position(r * lanes + j, term) / lanes;
        hi = s > hi ? s : hi;
    }
    return hi;
}
/// Index for vpermt2: lane of the source, + lanes when it comes from register lo + 1. Lanes that
/// come from register lo + 2 get their lane in that register (used by the masked second step).
constexpr int permute_index(int lanes, int r, int term, int j) noexcept {
    const int s = source_position(r * lanes + j, term);
    const int reg = s / lanes - source_reg_lo(lanes, r, term);
    return s % lanes + (reg == 1 ? lanes : 0);
}
constexpr unsigned third_register_lanes(int lanes, int r, int term) noexcept {
    unsigned m = 0;
    for (int j = 0; j < lanes; ++j)
        if (source_position(r * lanes + j, term) / lanes - source_reg_lo(lanes, r, term) == 2)
            m |= 1u << j;
    return m;
}

template <class K> struct direct3 {
    using T = typename K::scalar;
    using reg = typename K::reg;
    static constexpr int L = K::lanes;
    reg coef[3][3]; // [output register][term]: lane j holds M(c, (c + term) mod 3)

    /// Element of the column-major matrix that coefficient (r, term) needs in lane j.
    struct coef_index {
        template <int R, int Term> struct list {
            static constexpr int at(int j) noexcept {
                const int c = (R * L + j) % 3;
                return ((c + Term) % 3) * 3 + c; // e[col * 3 + row] of M(c, (c + term) mod 3)
            }
        };
    };
    // Built by permuting the 9 matrix entries in registers: no stores, so no store-forwarding
    // stall (building them through memory costs a large fixed amount per call).
    template <int R, int Term> static reg coefficient(reg lo, reg hi) noexcept {
        return K::template permute2<typename coef_index::template list<R, Term>>(lo, hi);
    }
    explicit direct3(const mat3<T>& m) noexcept {
        // lo = e[0 .. L), hi = e[L .. 9) (float: hi is zero, all 9 fit in lo).
        const reg lo = K::load(m.e, 9);
        const reg hi = 9 > L ? K::load(m.e + L, 9 - std::size_t(L)) : K::set1(T(0));
        coef[0][0] = coefficient<0, 0>(lo, hi);
        coef[0][1] = coefficient<0, 1>(lo, hi);
        coef[0][2] = coefficient<0, 2>(lo, hi);
        coef[1][0] = coefficient<1, 0>(lo, hi);
        coef[1][1] = coefficient<1, 1>(lo, hi);
        coef[1][2] = coefficient<1, 2>(lo, hi);
        coef[2][0] = coefficient<2, 0>(lo, hi);
        coef[2][1] = coefficient<2, 1>(lo, hi);
        coef[2][2] = coefficient<2, 2>(lo, hi);
    }
    template <int R, int Term> static reg gather(const reg (&in)[3]) noexcept {
        constexpr int lo = source_reg_lo(L, R, Term), hi = source_reg_hi(L, R, Term);
        const reg t = K::template permute2<permute_index_list<R, Term>>(in[lo], in[lo + (hi > lo)]);
        if constexpr (hi - lo == 2)
            return K::template permute_masked<third_register_lanes(L, R, Term),
                                              permute_index_list<R, Term>>(t, in[lo + 2]);
        else
            return t;
    }
    template <int R, int Term> struct permute_index_list {
        static constexpr int at(int j) noexcept { return permute_index(L, R, Term, j); }
    };
    template <int R> reg out(const reg (&in)[3]) const noexcept {
        return K::fmadd(coef[R][2], gather<R, 2>(in),
                        K::fmadd(coef[R][1], gather<R, 1>(in), K::mul(coef[R][0], in[R])));
    }
    template <bool Stream> void blocks(const T* src, T* dst, std::size_t count) const noexcept {
        for (std::size_t b = 0; b < count; ++b, src += 3 * L, dst += 3 * L) {
            const reg in[3] = {K::load(src), K::load(src + L), K::load(src + 2 * L)};
            const reg o0 = out<0>(in), o1 = out<1>(in), o2 = out<2>(in);
            if constexpr (Stream) {
                K::stream(dst, o0);
                K::stream(dst + L, o1);
                K::stream(dst + 2 * L, o2);
            } else {
                K::store(dst, o0);
                K::store(dst + L, o1);
                K::store(dst + 2 * L, o2);
            }
        }
    }
    /// The last n < L vectors: masked loads and stores (lanes past the end are neither read nor
    /// written, and read as zero).
    void tail(const T* src, T* dst, std::size_t n) const noexcept {
        if (n == 0) return;
        const std::size_t c = 3 * n, c1 = c > L ? c - L : 0, c2 = c > 2 * L ? c - 2 * L : 0;
        // A register with no lanes in the array gets the array's own first address: src + 2L past
        // the end of a short array is undefined pointer arithmetic even if nothing is read (GCC
        // -O3 reports it as -Warray-bounds for arrays of known size).
        const T* s1 = c1 != 0 ? src + L : src;
        const T* s2 = c2 != 0 ? src + 2 * L : src;
        T* d1 = c1 != 0 ? dst + L : dst;
        T* d2 = c2 != 0 ? dst + 2 * L : dst;
        const reg in[3] = {K::load(src, c), K::load(s1, c1), K::load(s2, c2)};
        K::store(dst, out<0>(in), c);
        K::store(d1, out<1>(in), c1);
        K::store(d2, out<2>(in), c2);
    }
};
#endif

#if GYRO_BATCH_X86_LEVEL >= 3
/// The in-L1 AVX-512 float kernel: 5 vectors in lanes 0..14 of one register, loaded and stored
/// with 15-lane masks. Lane j holds coordinate c = j mod 3; `next` brings coordinate c + 1 (mod 3)
/// of the same vector into it and `prev` coordinate c + 2, so out = D∘v + U∘next(v) + W∘prev(v)
/// with D the diagonal of M and U, W the entries M(c, c + 1), M(c, c + 2) repeated along the
/// lanes: 2 one-source permutations and 3 multiply-adds per 5 vectors, fewer instructions per
/// vector than direct3; but masked stores to lines that are not in L1 are slow, so it is used for
/// n ≤ 2048 only (docs/performance.md).
struct aos5_f32 {
    static constexpr std::size_t max_n = 2048;
    x86v::f32x16 d{}, u{}, w{};
    x86v::i32x16 next{}, prev{};
    explicit aos5_f32(const mat3<float>& a) noexcept {
        using x86v::setr_i32x16;
        // Lanes repeat with period 3: build one period by permuting the 9 entries in a register.
        const x86v::f32x16 e = x86v::maskz_load(x86v::mask16(0x1FF), a.e);
        // e[col * 3 + row]: D = M(c, c), U = M(c, c + 1), W = M(c, c + 2); lane 15 reads e[9] = 0.
        const x86v::mask16 all = 0xFFFF; // masked forms: see avx512_f32::permute
        d = x86v::mask_permutexvar(e, all,
                                   setr_i32x16(0, 4, 8, 0, 4, 8, 0, 4, 8, 0, 4, 8, 0, 4, 8, 9), e);
        u = x86v::mask_permutexvar(e, all,
                                   setr_i32x16(3, 7, 2, 3, 7, 2, 3, 7, 2, 3, 7, 2, 3, 7, 2, 9), e);
        w = x86v::mask_permutexvar(e, all,
                                   setr_i32x16(6, 1, 5, 6, 1, 5, 6, 1, 5, 6, 1, 5, 6, 1, 5, 9), e);
        next = setr_i32x16(1, 2, 0, 4, 5, 3, 7, 8, 6, 10, 11, 9, 13, 14, 12, 15);
        prev = setr_i32x16(2, 0, 1, 5, 3, 4, 8, 6, 7, 11, 9, 10, 14, 12, 13, 15);
    }
    x86v::f32x16 apply(x86v::f32x16 v) const noexcept {
        const x86v::mask16 all = 0xFFFF; // masked forms: see avx512_f32::permute
        return x86v::fmadd(
            w, x86v::mask_permutexvar(v, all, prev, v),
            x86v::fmadd(u, x86v::mask_permutexvar(v, all, next, v), x86v::mul(d, v)));
    }
    /// Rotates n vectors. Each block is read before it is written, and nothing outside the n
    /// vectors is read or written, so in == out works.
    void run(const float* in, float* out, std::size_t n) const noexcept {
        constexpr x86v::mask16 k15 = 0x7FFF;
        std::size_t i = 0;
        for (; i + 5 <= n; i += 5, in += 15, out += 15)
            x86v::store(out, k15, apply(x86v::maskz_load(k15, in)));
        if (i < n) {
            const auto k = static_cast<x86v::mask16>((1u << (3 * (n - i))) - 1u);
            x86v::store(out, k, apply(x86v::maskz_load(k, in)));
        }
    }
};
#endif

/// The blend-based AoS kernel (AVX2, SSE2): split, 9 multiply-adds, merge; padded tail.
template <class K> struct blend3 {
    using T = typename K::scalar;
    static constexpr int L = K::lanes;
    matrix_regs<K> mr;
    explicit blend3(const mat3<T>& a) noexcept : mr(a) {}
    template <bool Stream> void blocks(const T* src, T* dst, std::size_t count) const noexcept {
        aos_blocks<K, Stream>(mr, src, dst, count);
    }
    /// The last n < L vectors: through one block of the same kernel, zero-padded in a local
    /// buffer, so a tail element gets the bits it would get inside a block.
    void tail(const T* src, T* dst, std::size_t n) const noexcept {
        if (n == 0) return;
        T buf[3 * std::size_t(L)] = {};
        for (std::size_t k = 0; k < 3 * n; ++k)
            buf[k] = src[k];
        aos_blocks<K, false>(mr, buf, buf, 1);
        for (std::size_t k = 0; k < 3 * n; ++k)
            dst[k] = buf[k];
    }
};

/// One matrix, n AoS vectors, with kernel object Kn (blocks of Kn::L vectors + tail).
template <class Kn, class T>
inline void rotate_aos_with(const Kn& k, const vec3<T>* vin, vec3<T>* vout, std::size_t n,
                            std::size_t stream_bytes) noexcept {
    static_assert(sizeof(vec3<T>) == 3 * sizeof(T), "vec3<T> must be three packed scalars");
    constexpr std::size_t L = Kn::L;
    const T* in = reinterpret_cast<const T*>(vin); // not &vin->x: vin may be null when n = 0
    T* out = reinterpret_cast<T*>(vout);
    if (n * sizeof(vec3<T>) >= stream_bytes && vin != vout) {
        const std::size_t peel = peel_to_64(out, sizeof(vec3<T>), n);
        if (peel < 64) { // out + peel is 64-byte aligned: whole cache lines per streaming store
            // the peel through the same kernel (ordinary stores): the bits of the in-place call
            k.template blocks<false>(in, out, peel / L);
            k.tail(in + 3 * L * (peel / L), out + 3 * L * (peel / L), peel % L);
            in += 3 * peel;
            out += 3 * peel;
            n -= peel;
            const std::size_t blocks = n / L;
            k.template blocks<true>(in, out, blocks);
            _mm_sfence(); // order the streaming stores before anything that follows
            k.tail(in + 3 * L * blocks, out + 3 * L * blocks, n - L * blocks);
            return;
        }
    }
    const std::size_t blocks = n / L;
    k.template blocks<false>(in, out, blocks);
    k.tail(in + 3 * L * blocks, out + 3 * L * blocks, n - L * blocks);
}

template <class K, bool Stream>
inline void soa_blocks(const matrix_regs<K>& m, const typename K::scalar* x,
                       const typename K::scalar* y, const typename K::scalar* z,
                       typename K::scalar* ox, typename K::scalar* oy, typename K::scalar* oz,
                       std::size_t begin, std::size_t end) noexcept {
    constexpr std::size_t L = K::lanes;
    for (std::size_t i = begin; i + L <= end; i += L) {
        typename K::reg rx, ry, rz;
        m.apply(K::load(x + i), K::load(y + i), K::load(z + i), rx, ry, rz);
        if constexpr (Stream) {
            K::stream(ox + i, rx);
            K::stream(oy + i, ry);
            K::stream(oz + i, rz);
        } else {
            K::store(ox + i, rx);
            K::store(oy + i, ry);
            K::store(oz + i, rz);
        }
    }
}

/// Vectors [begin, end) of an SoA call through the SIMD kernel with ordinary stores: whole blocks,
/// then the rest masked (AVX-512) or zero-padded in local registers' worth of memory, so every
/// element gets the bits of the block kernel wherever it sits.
template <class K>
inline void soa_range(const matrix_regs<K>& m, const typename K::scalar* x,
                      const typename K::scalar* y, const typename K::scalar* z,
                      typename K::scalar* ox, typename K::scalar* oy, typename K::scalar* oz,
                      std::size_t begin, std::size_t end) noexcept {
    using T = typename K::scalar;
    constexpr std::size_t L = K::lanes;
    soa_blocks<K, false>(m, x, y, z, ox, oy, oz, begin, end);
    const std::size_t i = begin + (end - begin) / L * L, c = end - i;
    if (c == 0) return;
    typename K::reg rx, ry, rz;
#if GYRO_BATCH_X86_LEVEL >= 3
    if constexpr (std::is_same_v<K, avx512_f32> || std::is_same_v<K, avx512_f64>) {
        m.apply(K::load(x + i, c), K::load(y + i, c), K::load(z + i, c), rx, ry, rz);
        K::store(ox + i, rx, c);
        K::store(oy + i, ry, c);
        K::store(oz + i, rz, c);
        return;
    }
#endif
    T bx[L] = {}, by[L] = {}, bz[L] = {};
    for (std::size_t k = 0; k < c; ++k) {
        bx[k] = x[i + k];
        by[k] = y[i + k];
        bz[k] = z[i + k];
    }
    m.apply(K::load(bx), K::load(by), K::load(bz), rx, ry, rz);
    K::store(bx, rx);
    K::store(by, ry);
    K::store(bz, rz);
    for (std::size_t k = 0; k < c; ++k) {
        ox[i + k] = bx[k];
        oy[i + k] = by[k];
        oz[i + k] = bz[k];
    }
}

template <class K>
inline void rotate_soa_with(const mat3<typename K::scalar>& m, const typename K::scalar* x,
                            const typename K::scalar* y, const typename K::scalar* z,
                            typename K::scalar* ox, typename K::scalar* oy, typename K::scalar* oz,
                            std::size_t n, std::size_t stream_bytes) noexcept {
    using T = typename K::scalar;
    constexpr std::size_t L = K::lanes;
    const matrix_regs<K> mr(m);
    const bool in_place = ox == x || oy == y || oz == z;
    if (3 * n * sizeof(T) >= stream_bytes && !in_place) {
        const std::size_t peel = peel_to_64(ox, sizeof(T), n);
        if (peel < 64 && peel_to_64(oy, sizeof(T), n) == peel &&
            peel_to_64(oz, sizeof(T), n) == peel) {
            soa_range<K>(mr, x, y, z, ox, oy, oz, 0, peel);
            soa_blocks<K, true>(mr, x, y, z, ox, oy, oz, peel, n);
            _mm_sfence();
            soa_range<K>(mr, x, y, z, ox, oy, oz, peel + (n - peel) / L * L, n);
            return;
        }
    }
    soa_range<K>(mr, x, y, z, ox, oy, oz, 0, n);
}

// ---- the entry points batch.hpp calls -----------------------------------------------------------
#if GYRO_BATCH_X86_LEVEL >= 3
using kernel_f32 = avx512_f32;
using kernel_f64 = avx512_f64;
#elif GYRO_BATCH_X86_LEVEL >= 2
using kernel_f32 = avx2_f32;
using kernel_f64 = avx2_f64;
#else
using kernel_f32 = sse2_f32;
using kernel_f64 = sse2_f64;
#endif
template <class T>
using kernel_for = std::conditional_t<std::is_same_v<T, float>, kernel_f32, kernel_f64>;

/// out[i] = M·in[i]. `stream_bytes`: outputs at least this large (and out != in) use streaming
/// stores (a parameter so that tests reach that path with small arrays).
template <class T>
inline void rotate_aos(const mat3<T>& m, const vec3<T>* in, vec3<T>* out, std::size_t n,
                       std::size_t stream_bytes = GYRO_BATCH_STREAM_BYTES) noexcept {
#if GYRO_BATCH_X86_LEVEL >= 3
    if constexpr (std::is_same_v<T, float>) {
        if (n <= aos5_f32::max_n) {
            aos5_f32(m).run(reinterpret_cast<const float*>(in), reinterpret_cast<float*>(out), n);
            return;
        }
    }
    rotate_aos_with(direct3<kernel_for<T>>(m), in, out, n, stream_bytes);
#else
    rotate_aos_with(blend3<kernel_for<T>>(m), in, out, n, stream_bytes);
#endif
}
template <class T>
inline void rotate_soa(const mat3<T>& m, const T* x, const T* y, const T* z, T* ox, T* oy, T* oz,
                       std::size_t n, std::size_t stream_bytes = GYRO_BATCH_STREAM_BYTES) noexcept {
    rotate_soa_with<kernel_for<T>>(m, x, y, z, ox, oy, oz, n, stream_bytes);
}
// ---- many quaternions ----------------------------------------------------------------------------
/// Blocks of L through Block(q, src, dst); the last n mod L pairs through one more block on a
/// padded local copy (identity quaternions, zero vectors), so a tail element gets the bits it
/// would get inside a block and in place gives the bits of out of place.
template <std::size_t L, class T, class Block>
inline void pairwise_blocks(const quat<T>* qs, const vec3<T>* in, vec3<T>* out, std::size_t n,
                            Block block) noexcept {
    const T* q = reinterpret_cast<const T*>(qs);
    const T* src = reinterpret_cast<const T*>(in);
    T* dst = reinterpret_cast<T*>(out);
    std::size_t i = 0;
    for (; i + L <= n; i += L)
        block(q + 4 * i, src + 3 * i, dst + 3 * i);
    if (i == n) return;
    const std::size_t c = n - i;
    T qb[4 * L] = {}, vb[3 * L] = {};
    for (std::size_t k = 0; k < 4 * L; ++k)
        qb[k] = k < 4 * c ? q[4 * i + k] : (k % 4 == 3 ? T(1) : T(0)); // x y z w
    for (std::size_t k = 0; k < 3 * c; ++k)
        vb[k] = src[3 * i + k];
    block(qb, vb, vb);
    for (std::size_t k = 0; k < 3 * c; ++k)
        dst[3 * i + k] = vb[k];
}

#if GYRO_BATCH_X86_LEVEL >= 3
// ---- AVX-512: many quaternions ------------------------------------------------------------------
// A block of L quaternions (4 registers of x y z w x y z w ...) is transposed to one register per
// component with 4 two-source permutations and 4 128-bit shuffles, the vectors are split as in the
// AoS kernels, and rotate(q, v)'s arithmetic (to_matrix(q)·v) runs on whole registers.
template <class K> struct quat_block {
    using reg = typename K::reg;
    static constexpr int L = K::lanes;
    struct gather_xy {
        static constexpr int at(int j) noexcept { return j < L / 2 ? 4 * j : 4 * (j - L / 2) + 1; }
    };
    struct gather_zw {
        static constexpr int at(int j) noexcept { return gather_xy::at(j) + 2; }
    };
    reg x, y, z, w;

    static quat_block load(const typename K::scalar* p) noexcept {
        const reg q0 = K::load(p), q1 = K::load(p + L), q2 = K::load(p + 2 * L),
                  q3 = K::load(p + 3 * L);
        const reg xy01 = K::template permute2<gather_xy>(q0, q1),
                  zw01 = K::template permute2<gather_zw>(q0, q1);
        const reg xy23 = K::template permute2<gather_xy>(q2, q3),
                  zw23 = K::template permute2<gather_zw>(q2, q3);
        return {K::template lanes128<0x44>(xy01, xy23), K::template lanes128<0xEE>(xy01, xy23),
                K::template lanes128<0x44>(zw01, zw23), K::template lanes128<0xEE>(zw01, zw23)};
    }
};

/// L quaternions (4L scalars at q) applied to L vectors (3L scalars at src), written to dst.
template <class K>
inline void pairwise_block(const typename K::scalar* q, const typename K::scalar* src,
                           typename K::scalar* dst) noexcept {
    using R = typename K::reg;
    constexpr std::size_t L = K::lanes;
    const quat_block<K> b = quat_block<K>::load(q);
    R x, y, z;
    K::split(K::load(src), K::load(src + L), K::load(src + 2 * L), x, y, z);
    // rotate(q, v) of quat.hpp: to_matrix(q)·v, the entries in to_matrix's order. The
    // off-diagonal entries are 2h; h·(2v) is bit-identical to (2h)·v (doubling is exact).
    const R ww = K::mul(b.w, b.w), xx = K::mul(b.x, b.x), yy = K::mul(b.y, b.y),
            zz = K::mul(b.z, b.z);
    const R xy = K::mul(b.x, b.y), xz = K::mul(b.x, b.z), yz = K::mul(b.y, b.z);
    const R wx = K::mul(b.w, b.x), wy = K::mul(b.w, b.y), wz = K::mul(b.w, b.z);
    const R s1 = K::add(ww, xx), d1 = K::sub(ww, xx), s2 = K::add(yy, zz), d2 = K::sub(yy, zz);
    const R m00 = K::sub(s1, s2), m11 = K::add(d1, d2), m22 = K::sub(d1, d2);
    const R h01 = K::sub(xy, wz), h02 = K::add(xz, wy), h10 = K::add(xy, wz);
    const R h12 = K::sub(yz, wx), h20 = K::sub(xz, wy), h21 = K::add(yz, wx);
    const R x2 = K::add(x, x), y2 = K::add(y, y), z2 = K::add(z, z);
    const R ox = K::fmadd(h02, z2, K::fmadd(h01, y2, K::mul(m00, x)));
    const R oy = K::fmadd(h12, z2, K::fmadd(m11, y, K::mul(h10, x2)));
    const R oz = K::fmadd(m22, z, K::fmadd(h21, y2, K::mul(h20, x2)));
    R w0, w1, w2;
    K::merge(ox, oy, oz, w0, w1, w2);
    K::store(dst, w0);
    K::store(dst + L, w1);
    K::store(dst + 2 * L, w2);
}

template <class T>
inline void rotate_pairwise(const quat<T>* qs, const vec3<T>* in, vec3<T>* out,
                            std::size_t n) noexcept {
    using K = kernel_for<T>;
    pairwise_blocks<std::size_t(K::lanes)>(
        qs, in, out, n, [](const T* q, const T* s, T* d) noexcept { pairwise_block<K>(q, s, d); });
}

#else
// SSE2 float: 4 quaternions → x, y, z, w registers by one 4×4 transpose; the vectors
// split with sse2_f32's shuffles; rotate(q, v)'s to_matrix(q)·v on whole registers.
inline void sse_transpose4(__m128& a, __m128& b, __m128& c, __m128& d) noexcept {
    const __m128 t0 = _mm_unpacklo_ps(a, b), t1 = _mm_unpackhi_ps(a, b);
    const __m128 t2 = _mm_unpacklo_ps(c, d), t3 = _mm_unpackhi_ps(c, d);
    a = _mm_movelh_ps(t0, t2);
    b = _mm_movehl_ps(t2, t0);
    c = _mm_movelh_ps(t1, t3);
    d = _mm_movehl_ps(t3, t1);
}

template <class T>
inline void rotate_pairwise(const quat<T>* qs, const vec3<T>* in, vec3<T>* out,
                            std::size_t n) noexcept {
    // With SSE2 only (-O2, no -march) the compiler does not vectorize the scalar loop, so this
    // 4-lane kernel is used; with AVX2 at -O3 the compiler's 8-lane vectorization of the scalar
    // loop beats this kernel, so AVX2 does not use it (docs/performance.md).
    if constexpr (std::is_same_v<T, float> && GYRO_BATCH_X86_LEVEL == 1) {
        using K = sse2_f32;
        using R = __m128;
        pairwise_blocks<4>(qs, in, out, n, [](const float* q, const float* src, float* dst) {
            R qx = _mm_loadu_ps(q), qy = _mm_loadu_ps(q + 4);
            R qz = _mm_loadu_ps(q + 8), qw = _mm_loadu_ps(q + 12);
            sse_transpose4(qx, qy, qz, qw);
            R x, y, z;
            K::split(K::load(src), K::load(src + 4), K::load(src + 8), x, y, z);
            const R ww = _mm_mul_ps(qw, qw), xx = _mm_mul_ps(qx, qx), yy = _mm_mul_ps(qy, qy),
                    zz = _mm_mul_ps(qz, qz);
            const R xy = _mm_mul_ps(qx, qy), xz = _mm_mul_ps(qx, qz), yz = _mm_mul_ps(qy, qz);
            const R wx = _mm_mul_ps(qw, qx), wy = _mm_mul_ps(qw, qy), wz = _mm_mul_ps(qw, qz);
            const R s1 = _mm_add_ps(ww, xx), d1 = _mm_sub_ps(ww, xx), s2 = _mm_add_ps(yy, zz),
                    d2 = _mm_sub_ps(yy, zz);
            const R m00 = _mm_sub_ps(s1, s2), m11 = _mm_add_ps(d1, d2), m22 = _mm_sub_ps(d1, d2);
            const R h01 = _mm_sub_ps(xy, wz), h02 = _mm_add_ps(xz, wy), h10 = _mm_add_ps(xy, wz);
            const R h12 = _mm_sub_ps(yz, wx), h20 = _mm_sub_ps(xz, wy), h21 = _mm_add_ps(yz, wx);
            const R x2 = _mm_add_ps(x, x), y2 = _mm_add_ps(y, y), z2 = _mm_add_ps(z, z);
            const R ox = K::fmadd(h02, z2, K::fmadd(h01, y2, _mm_mul_ps(m00, x)));
            const R oy = K::fmadd(h12, z2, K::fmadd(m11, y, _mm_mul_ps(h10, x2)));
            const R oz = K::fmadd(m22, z, K::fmadd(h21, y2, _mm_mul_ps(h20, x2)));
            R w0, w1, w2;
            K::merge(ox, oy, oz, w0, w1, w2);
            K::store(dst, w0);
            K::store(dst + 4, w1);
            K::store(dst + 8, w2);
        });
    } else {
        rotate_pairwise_scalar(qs, in, out, n); // the compiler vectorizes its inner loop (-O3)
    }
}
#endif

/// Pairwise products of double on SSE2: the scalar loop (bit-identical to operator*); float, and
/// double from AVX2 on, take detail/batch_quat.hpp's kernel (quaternions side by side, operator*'s
/// operations in its order). A transposed AVX-512 kernel (4×4 transposes in and out around 16
/// multiply-adds) was slower than both (docs/performance.md).
template <class T>
inline void multiply(const quat<T>* a, const quat<T>* b, quat<T>* out, std::size_t n) noexcept {
    multiply_scalar(a, b, out, n);
}

} // namespace GYRO_BATCH_ISA_NS
} // namespace gyro::detail::simd

#endif // GYRO_BATCH_X86_LEVEL
