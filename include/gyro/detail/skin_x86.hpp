// gyro/detail/skin_x86.hpp — the x86 SIMD paths of skin.hpp (internal): SSE2, AVX2 (+FMA when the
// target has it) or AVX-512F, chosen at compile time from the target macros like batch.hpp's
// (GYRO_BATCH_SCALAR skips this header, GYRO_BATCH_NO_AVX512 stops at AVX2).
//
// Linear blend skinning, four vertices per block:
// - AVX-512, float: a whole mat4 is one register, so the blend Σ wₖ·Mₖ is one multiply and three
//   multiply-adds; A·(p, 1) is one multiply by (px px px px py … 1 1 1 1) and a sum of the four
//   128-bit lanes (each lane one column). Four vertices per step share the lane sums (a 4×4
//   transpose of 128-bit lanes) and the stores. Normals: the three cofactor columns are cross
//   products of lane-rotated copies of the blended matrix, in the same registers.
// - Otherwise: one matrix column per register (float: 4 lanes of 128 bits; double: 256 bits, or
//   two 128-bit halves with SSE2), multiply-adds for the blend and three for the position; the
//   normals of the four vertices lane-wise (their columns transposed into x, y, z registers, the
//   cofactor and the division by the length as plain arithmetic, one square root for four).
//   With enough vertices per joint (four) the joints are first copied, packed to 12 scalars
//   (c0.xyz t.x, c1.xyz t.y, c2.xyz t.z): three loads and multiply-adds per joint and column
//   position instead of four, the translation gathered from the fourth lanes once per vertex.
// Dual-quaternion skinning, W vertices at a time (structure of arrays: W = the register's lanes,
// with AVX-512 the AVX2 registers): each joint slot's W dual quaternions and the W weight
// quadruples are transposed into 8 + 4 registers (4×4 transposes), then the hemisphere signs,
// the blend, the rotation matrix, the translation and both transforms are plain lane-wise
// arithmetic; positions and normals go through batch_x86.hpp's split/merge of interleaved x y z.
// The AVX-512 float kernel reads the joint matrices from a 64-byte-aligned copy on the stack when
// they are not so aligned, fit in skin_copy_bytes and there are four vertices per joint (a matrix
// that straddles two cache lines loads at half speed).
// Tails (fewer than W vertices left) run the same block on local copies padded with the last
// vertex, so nothing beyond the arrays is read or written and every vertex gets the same
// arithmetic wherever it sits.
//
// Includes: batch_x86.hpp (and through it x86_vec.hpp and <emmintrin.h>), ../dual_quat.hpp,
// ../mat4.hpp, <cstddef>, <type_traits>.
#pragma once

#include "../dual_quat.hpp"
#include "../mat4.hpp"
#include "batch_x86.hpp"

#include <cstddef>
#include <type_traits>

#if defined(GYRO_BATCH_X86_LEVEL)
#define GYRO_SKIN_HAVE_SIMD 1

namespace gyro::detail::simd {
inline namespace GYRO_BATCH_ISA_NS { // see batch_isa.hpp

// ---- one 4-vector (a matrix column) per register -----------------------------------------------
// Each C has: scalar, reg, load (4 scalars), set1, mul, add, fmadd(a, b, c) = a·b + c,
// fmsub(a, b, c) = a·b − c, fourths(a, b, c) (a.w b.w c.w c.w), transpose3 (lanes x y z of four
// registers into three), load_soa3 / store_soa3 (four interleaved vectors ↔ x, y, z registers),
// sqrt, div, store3 (x y z; `four`: may write a fourth scalar, which belongs to the next vertex).

struct col_f32 {
    using scalar = float;
    using reg = __m128;
    static reg load(const float* p) noexcept { return _mm_loadu_ps(p); }
    static reg set1(float s) noexcept { return _mm_set1_ps(s); }
    static reg mul(reg a, reg b) noexcept { return _mm_mul_ps(a, b); }
    static reg add(reg a, reg b) noexcept { return _mm_add_ps(a, b); }
#if defined(__FMA__)
    static reg fmadd(reg a, reg b, reg c) noexcept { return x86v::fmadd(a, b, c); }
    static reg fmsub(reg a, reg b, reg c) noexcept { return x86v::fmsub(a, b, c); }
#else
    static reg fmadd(reg a, reg b, reg c) noexcept { return _mm_add_ps(_mm_mul_ps(a, b), c); }
    static reg fmsub(reg a, reg b, reg c) noexcept { return _mm_sub_ps(_mm_mul_ps(a, b), c); }
#endif
    // (a.w, b.w, c.w, c.w)
    static reg fourths(reg a, reg b, reg c) noexcept {
        return _mm_shuffle_ps(_mm_unpackhi_ps(a, b), _mm_unpackhi_ps(c, c),
                              _MM_SHUFFLE(3, 2, 3, 2));
    }
    // Lanes x, y, z of four registers (one per vertex) as three registers (one lane per vertex).
    static void transpose3(reg a, reg b, reg c, reg d, reg& x, reg& y, reg& z) noexcept {
        const reg ab = _mm_unpacklo_ps(a, b), cd = _mm_unpacklo_ps(c, d);
        x = _mm_movelh_ps(ab, cd);
        y = _mm_movehl_ps(cd, ab);
        z = _mm_movelh_ps(_mm_unpackhi_ps(a, b), _mm_unpackhi_ps(c, d));
    }
    // Four interleaved vectors (12 scalars) to and from x, y, z registers.
    static void load_soa3(const float* p, reg& x, reg& y, reg& z) noexcept {
        sse2_f32::split(_mm_loadu_ps(p), _mm_loadu_ps(p + 4), _mm_loadu_ps(p + 8), x, y, z);
    }
    static void store_soa3(float* p, reg x, reg y, reg z) noexcept {
        reg a, b, c;
        sse2_f32::merge(x, y, z, a, b, c);
        _mm_storeu_ps(p, a);
        _mm_storeu_ps(p + 4, b);
        _mm_storeu_ps(p + 8, c);
    }
    static reg sqrt(reg a) noexcept { return _mm_sqrt_ps(a); }
    static reg div(reg a, reg b) noexcept { return _mm_div_ps(a, b); }
    static void store3(float* p, reg v, bool four) noexcept {
        if (four) {
            _mm_storeu_ps(p, v);
        } else {
            _mm_storel_pi(reinterpret_cast<__m64*>(p), v);
            _mm_store_ss(p + 2, _mm_movehl_ps(v, v));
        }
    }
};

#if GYRO_BATCH_X86_LEVEL >= 2
struct col_f64 {
    using scalar = double;
    using reg = x86v::f64x4;
    static reg load(const double* p) noexcept { return x86v::load256(p); }
    static reg set1(double s) noexcept { return x86v::set1_4d(s); }
    static reg mul(reg a, reg b) noexcept { return x86v::mul(a, b); }
    static reg add(reg a, reg b) noexcept { return x86v::add(a, b); }
#if defined(__FMA__)
    static reg fmadd(reg a, reg b, reg c) noexcept { return x86v::fmadd(a, b, c); }
    static reg fmsub(reg a, reg b, reg c) noexcept { return x86v::fmsub(a, b, c); }
#else
    static reg fmadd(reg a, reg b, reg c) noexcept { return x86v::add(x86v::mul(a, b), c); }
    static reg fmsub(reg a, reg b, reg c) noexcept { return x86v::sub(x86v::mul(a, b), c); }
#endif
    static reg fourths(reg a, reg b, reg c) noexcept {
        return x86v::permute2f128<0x31>(x86v::unpackhi(a, b), x86v::unpackhi(c, c));
    }
    static void transpose3(reg a, reg b, reg c, reg d, reg& x, reg& y, reg& z) noexcept {
        const reg lab = x86v::unpacklo(a, b), lcd = x86v::unpacklo(c, d);
        const reg hab = x86v::unpackhi(a, b), hcd = x86v::unpackhi(c, d);
        x = x86v::permute2f128<0x20>(lab, lcd);
        y = x86v::permute2f128<0x20>(hab, hcd);
        z = x86v::permute2f128<0x31>(lab, lcd);
    }
    static void load_soa3(const double* p, reg& x, reg& y, reg& z) noexcept {
        avx2_f64::split(x86v::load256(p), x86v::load256(p + 4), x86v::load256(p + 8), x, y, z);
    }
    static void store_soa3(double* p, reg x, reg y, reg z) noexcept {
        reg a, b, c;
        avx2_f64::merge(x, y, z, a, b, c);
        x86v::store(p, a);
        x86v::store(p + 4, b);
        x86v::store(p + 8, c);
    }
    static reg sqrt(reg a) noexcept { return x86v::sqrt(a); }
    static reg div(reg a, reg b) noexcept { return x86v::div(a, b); }
    static void store3(double* p, reg v, bool) noexcept {
        _mm_storeu_pd(p, x86v::low128(v));
        _mm_store_sd(p + 2, x86v::extract128<1>(v));
    }
};
#else
struct col_f64 {
    using scalar = double;
    struct reg {
        __m128d xy, zw;
    };
    static reg load(const double* p) noexcept { return {_mm_loadu_pd(p), _mm_loadu_pd(p + 2)}; }
    static reg set1(double s) noexcept { return {_mm_set1_pd(s), _mm_set1_pd(s)}; }
    static reg mul(reg a, reg b) noexcept {
        return {_mm_mul_pd(a.xy, b.xy), _mm_mul_pd(a.zw, b.zw)};
    }
    static reg add(reg a, reg b) noexcept {
        return {_mm_add_pd(a.xy, b.xy), _mm_add_pd(a.zw, b.zw)};
    }
    static reg fmadd(reg a, reg b, reg c) noexcept { return add(mul(a, b), c); }
    static reg fmsub(reg a, reg b, reg c) noexcept {
        const reg m = mul(a, b);
        return {_mm_sub_pd(m.xy, c.xy), _mm_sub_pd(m.zw, c.zw)};
    }
    static reg fourths(reg a, reg b, reg c) noexcept {
        return {_mm_unpackhi_pd(a.zw, b.zw), _mm_unpackhi_pd(c.zw, c.zw)};
    }
    static void transpose3(reg a, reg b, reg c, reg d, reg& x, reg& y, reg& z) noexcept {
        x = {_mm_unpacklo_pd(a.xy, b.xy), _mm_unpacklo_pd(c.xy, d.xy)};
        y = {_mm_unpackhi_pd(a.xy, b.xy), _mm_unpackhi_pd(c.xy, d.xy)};
        z = {_mm_unpacklo_pd(a.zw, b.zw), _mm_unpacklo_pd(c.zw, d.zw)};
    }
    static void load_soa3(const double* p, reg& x, reg& y, reg& z) noexcept {
        sse2_f64::split(_mm_loadu_pd(p), _mm_loadu_pd(p + 2), _mm_loadu_pd(p + 4), x.xy, y.xy,
                        z.xy);
        sse2_f64::split(_mm_loadu_pd(p + 6), _mm_loadu_pd(p + 8), _mm_loadu_pd(p + 10), x.zw, y.zw,
                        z.zw);
    }
    static void store_soa3(double* p, reg x, reg y, reg z) noexcept {
        __m128d a, b, c;
        sse2_f64::merge(x.xy, y.xy, z.xy, a, b, c);
        _mm_storeu_pd(p, a);
        _mm_storeu_pd(p + 2, b);
        _mm_storeu_pd(p + 4, c);
        sse2_f64::merge(x.zw, y.zw, z.zw, a, b, c);
        _mm_storeu_pd(p + 6, a);
        _mm_storeu_pd(p + 8, b);
        _mm_storeu_pd(p + 10, c);
    }
    static reg sqrt(reg a) noexcept { return {_mm_sqrt_pd(a.xy), _mm_sqrt_pd(a.zw)}; }
    static reg div(reg a, reg b) noexcept {
        return {_mm_div_pd(a.xy, b.xy), _mm_div_pd(a.zw, b.zw)};
    }
    static void store3(double* p, reg v, bool) noexcept {
        _mm_storeu_pd(p, v.xy);
        _mm_store_sd(p + 2, v.zw);
    }
};
#endif

template <class T> struct col_of;
template <> struct col_of<float> { using type = col_f32; };
template <> struct col_of<double> { using type = col_f64; };

// Four vertices per block: the blends and positions one by one, then the four normals' lengths
// in one register (one square root and one division for four vertices: both are slow).
// Packed = false: mats holds 16 scalars per joint (a mat4's elements, columns c0 … c3); true: 12,
// the packed copy (c0.xyz t.x, c1.xyz t.y, c2.xyz t.z): three loads and multiply-adds per joint
// and column instead of four, the translation gathered from the fourth lanes once per vertex.
template <class C, bool Normals, class Index, bool Packed> struct lbs_columns {
    using T = typename C::scalar;
    using reg = typename C::reg;
    static constexpr std::size_t stride = Packed ? 12 : 16;
    const T* mats;

    // Column i of Σ wₖ·Mₖ (m0…m3 point to the column in each matrix).
    GYRO_FORCEINLINE static reg column(reg w0, reg w1, reg w2, reg w3, const T* m0, const T* m1,
                                       const T* m2, const T* m3) noexcept {
        return C::fmadd(
            w3, C::load(m3),
            C::fmadd(w2, C::load(m2), C::fmadd(w1, C::load(m1), C::mul(w0, C::load(m0)))));
    }

    // Vertex v of the block: its position stored, its blended columns c0, c1, c2 returned.
    GYRO_FORCEINLINE void vertex(std::size_t v, const Index* joints4, const T* weights4,
                                 const T* pos, T* out, reg& c0, reg& c1, reg& c2) const noexcept {
        const Index* j = joints4 + 4 * v;
        const T* w = weights4 + 4 * v;
        const T* m0 = mats + stride * static_cast<std::size_t>(j[0]);
        const T* m1 = mats + stride * static_cast<std::size_t>(j[1]);
        const T* m2 = mats + stride * static_cast<std::size_t>(j[2]);
        const T* m3 = mats + stride * static_cast<std::size_t>(j[3]);
        const reg w0 = C::set1(w[0]), w1 = C::set1(w[1]), w2 = C::set1(w[2]);
        const reg w3 = C::set1(w[3]);
        c0 = column(w0, w1, w2, w3, m0, m1, m2, m3);
        c1 = column(w0, w1, w2, w3, m0 + 4, m1 + 4, m2 + 4, m3 + 4);
        c2 = column(w0, w1, w2, w3, m0 + 8, m1 + 8, m2 + 8, m3 + 8);
        reg c3;
        if constexpr (Packed)
            c3 = C::fourths(c0, c1, c2);
        else
            c3 = column(w0, w1, w2, w3, m0 + 12, m1 + 12, m2 + 12, m3 + 12);
        const T* p = pos + 3 * v;
        const reg r = C::fmadd(c2, C::set1(p[2]),
                               C::fmadd(c1, C::set1(p[1]), C::fmadd(c0, C::set1(p[0]), c3)));
        C::store3(out + 3 * v, r, v < 3); // the fourth scalar: the next vertex's, stored later
    }

    GYRO_FORCEINLINE void operator()(const Index* joints4, const T* weights4, const T* pos, T* out,
                                     const T* nrm, T* out_nrm) const noexcept {
        // Written out (four calls, not a loop over register arrays: GCC -O2 keeps such loops,
        // with the registers in memory).
        reg a0, a1, a2, b0, b1, b2, c0, c1, c2, d0, d1, d2;
        vertex(0, joints4, weights4, pos, out, a0, a1, a2);
        vertex(1, joints4, weights4, pos, out, b0, b1, b2);
        vertex(2, joints4, weights4, pos, out, c0, c1, c2);
        vertex(3, joints4, weights4, pos, out, d0, d1, d2);
        if constexpr (Normals) {
            // The four vertices' columns in lanes (X0 = x of column 0 of each vertex, …), then
            // cof(A)·n = n.x·(c1 × c2) + n.y·(c2 × c0) + n.z·(c0 × c1) lane-wise.
            reg x0, y0, z0, x1, y1, z1, x2, y2, z2, nx, ny, nz;
            C::transpose3(a0, b0, c0, d0, x0, y0, z0);
            C::transpose3(a1, b1, c1, d1, x1, y1, z1);
            C::transpose3(a2, b2, c2, d2, x2, y2, z2);
            C::load_soa3(nrm, nx, ny, nz);
            const reg mx = C::fmadd(nz, C::fmsub(y0, z1, C::mul(z0, y1)),
                                    C::fmadd(ny, C::fmsub(y2, z0, C::mul(z2, y0)),
                                             C::mul(nx, C::fmsub(y1, z2, C::mul(z1, y2)))));
            const reg my = C::fmadd(nz, C::fmsub(z0, x1, C::mul(x0, z1)),
                                    C::fmadd(ny, C::fmsub(z2, x0, C::mul(x2, z0)),
                                             C::mul(nx, C::fmsub(z1, x2, C::mul(x1, z2)))));
            const reg mz = C::fmadd(nz, C::fmsub(x0, y1, C::mul(y0, x1)),
                                    C::fmadd(ny, C::fmsub(x2, y0, C::mul(y2, x0)),
                                             C::mul(nx, C::fmsub(x1, y2, C::mul(y1, x2)))));
            const reg inv =
                C::div(C::set1(T(1)), C::sqrt(C::fmadd(mz, mz, C::fmadd(my, my, C::mul(mx, mx)))));
            C::store_soa3(out_nrm, C::mul(mx, inv), C::mul(my, inv), C::mul(mz, inv));
        }
    }
};

#if GYRO_BATCH_X86_LEVEL >= 3
// AVX-512, float: one register per matrix (see the header comment), four vertices per step.
struct lbs_avx512_f32 {
    using reg = x86v::f32x16;
    using mask = x86v::mask16;
    // The masked forms with an explicit source: GCC warns (-Wmaybe-uninitialized) about the
    // undefined source of the plain intrinsics. Same instructions.
    template <int Imm> static reg lanes(reg a, reg b) noexcept {
        return x86v::mask_shuffle128<Imm>(a, mask(0xFFFF), a, b);
    }
    static reg yzx(reg a) noexcept {
        return x86v::mask_permute<_MM_SHUFFLE(3, 0, 2, 1)>(a, mask(0xFFFF), a);
    }
    static reg perm(x86v::i32x16 i, reg a) noexcept {
        return x86v::mask_permutexvar(a, mask(0xFFFF), i, a);
    }
    // (px px px px py py py py pz pz pz pz 1 1 1 1) of vertex k of a block: lanes 3k, 3k+1, 3k+2
    // of the loaded positions, 16 (the first lane of `ones`) for the 1s.
    static x86v::i32x16 spread_index(int k) noexcept {
        const int a = 3 * k;
        return x86v::setr_i32x16(a, a, a, a, a + 1, a + 1, a + 1, a + 1, a + 2, a + 2, a + 2, a + 2,
                                 16, 16, 16, 16);
    }
    // Sums the four 128-bit lanes of each of a, b, c, d: lane k of the result is d's, c's, ...
    static reg lane_sums(reg a, reg b, reg c, reg d) noexcept {
        const reg ab =
            x86v::add(lanes<_MM_SHUFFLE(2, 0, 2, 0)>(a, b), lanes<_MM_SHUFFLE(3, 1, 3, 1)>(a, b));
        const reg cd =
            x86v::add(lanes<_MM_SHUFFLE(2, 0, 2, 0)>(c, d), lanes<_MM_SHUFFLE(3, 1, 3, 1)>(c, d));
        // ab = a01 a23 b01 b23, cd likewise: lane sums a b c d.
        return x86v::add(lanes<_MM_SHUFFLE(2, 0, 2, 0)>(ab, cd),
                         lanes<_MM_SHUFFLE(3, 1, 3, 1)>(ab, cd));
    }
    // Lanes x y z of the four 128-bit lanes packed into the first 12 lanes (Rot: the source lanes
    // are y z x of a not yet rotated cross-product sum).
    template <bool Rot> static reg pack3(reg v) noexcept {
        const x86v::i32x16 i =
            Rot ? x86v::setr_i32x16(1, 2, 0, 5, 6, 4, 9, 10, 8, 13, 14, 12, 0, 0, 0, 0)
                : x86v::setr_i32x16(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 0, 0, 0, 0);
        return perm(i, v);
    }
    template <bool Normals, class Index>
    static void block(const float* mats, const Index* j, const float* w, const float* p, float* out,
                      const float* nrm, float* out_nrm) noexcept {
        using x86v::set1_16f;
        using x86v::setr_i32x16;
        const reg ones = set1_16f(1.0f);
        const reg pp = x86v::maskz_load(mask(0x0FFF), p);
        reg nn = x86v::zero_16f();
        if constexpr (Normals) nn = x86v::maskz_load(mask(0x0FFF), nrm);
        reg pr[4], nr[4];
        for (int k = 0; k < 4; ++k) {
            const Index* jk = j + 4 * k;
            const float* wk = w + 4 * k;
            reg a = x86v::mul(set1_16f(wk[0]),
                              x86v::load512(mats + 16 * static_cast<std::size_t>(jk[0])));
            a = x86v::fmadd(set1_16f(wk[1]),
                            x86v::load512(mats + 16 * static_cast<std::size_t>(jk[1])), a);
            a = x86v::fmadd(set1_16f(wk[2]),
                            x86v::load512(mats + 16 * static_cast<std::size_t>(jk[2])), a);
            a = x86v::fmadd(set1_16f(wk[3]),
                            x86v::load512(mats + 16 * static_cast<std::size_t>(jk[3])), a);
            pr[k] = x86v::mul(a, x86v::permutex2var(pp, spread_index(k), ones));
            if constexpr (Normals) {
                // b = c1 c2 c0 ·, c = c2 c0 c1 ·: b × c lane-wise = c1×c2, c2×c0, c0×c1.
                const reg b = lanes<_MM_SHUFFLE(3, 0, 2, 1)>(a, a);
                const reg c = lanes<_MM_SHUFFLE(3, 1, 0, 2)>(a, a);
                const reg by = yzx(b);
                const reg cy = yzx(c);
                const reg u = x86v::fmsub(b, cy, x86v::mul(by, c));
                // × (nx×4, ny×4, nz×4); the fourth lane (c3 × c3) zeroed, whatever c3 holds.
                nr[k] = x86v::maskz_mul(mask(0x0FFF), u, perm(spread_index(k), nn));
            }
        }
        x86v::store(out, mask(0x0FFF), pack3<false>(lane_sums(pr[0], pr[1], pr[2], pr[3])));
        if constexpr (Normals) {
            const reg m = pack3<true>(lane_sums(nr[0], nr[1], nr[2], nr[3])); // x y z x y z …
            const reg s = x86v::mul(m, m);
            // x² + y² + z² of each vertex, in its three lanes.
            const x86v::i32x16 i0 = setr_i32x16(0, 0, 0, 3, 3, 3, 6, 6, 6, 9, 9, 9, 0, 0, 0, 0);
            const x86v::i32x16 i1 = setr_i32x16(1, 1, 1, 4, 4, 4, 7, 7, 7, 10, 10, 10, 0, 0, 0, 0);
            const x86v::i32x16 i2 = setr_i32x16(2, 2, 2, 5, 5, 5, 8, 8, 8, 11, 11, 11, 0, 0, 0, 0);
            const reg len2 = x86v::add(x86v::add(perm(i0, s), perm(i1, s)), perm(i2, s));
            const reg inv = x86v::div(set1_16f(1.0f), x86v::mask_sqrt(len2, mask(0xFFFF), len2));
            x86v::store(out_nrm, mask(0x0FFF), x86v::mul(m, inv));
        }
    }
};
#endif

// Runs Block::block over W vertices at a time; the last partial block on padded local copies.
template <std::size_t W, class T, class Index, class Block>
inline void blocks_padded(const Index* joints4, const T* weights4, std::size_t n, const T* pos,
                          T* out, const T* nrm, T* out_nrm, Block block) noexcept {
    const std::size_t full = n - n % W;
    for (std::size_t v = 0; v < full; v += W)
        block(joints4 + 4 * v, weights4 + 4 * v, pos + 3 * v, out + 3 * v,
              nrm ? nrm + 3 * v : nullptr, out_nrm ? out_nrm + 3 * v : nullptr);
    const std::size_t rest = n - full;
    if (rest == 0) return;
    Index j[4 * W]{};
    T w[4 * W]{}, p[3 * W]{}, o[3 * W]{}, pn[3 * W]{},
        on[3 * W]{}; // (zeroed: GCC cannot see that o, on are written)
    for (std::size_t i = 0; i < W; ++i) {
        const std::size_t s = full + (i < rest ? i : rest - 1); // pad with the last vertex
        for (std::size_t k = 0; k < 4; ++k) {
            j[4 * i + k] = joints4[4 * s + k];
            w[4 * i + k] = weights4[4 * s + k];
        }
        for (std::size_t k = 0; k < 3; ++k) {
            p[3 * i + k] = pos[3 * s + k];
            pn[3 * i + k] = nrm ? nrm[3 * s + k] : T(0);
        }
    }
    block(j, w, p, o, nrm ? pn : nullptr, out_nrm ? on : nullptr);
    for (std::size_t k = 0; k < 3 * rest; ++k) {
        out[3 * full + k] = o[k];
        if (out_nrm) out_nrm[3 * full + k] = on[k];
    }
}

// mats: 16 scalars per joint, or 12 (Packed, see lbs_columns; not for the AVX-512 float kernel).
template <bool Packed, class T, class Index>
inline void skin_linear_kernels(const T* mats, const Index* joints4, const T* weights4,
                                std::size_t n, const T* pos, T* out, const T* nrm,
                                T* out_nrm) noexcept {
#if GYRO_BATCH_X86_LEVEL >= 3
    if constexpr (std::is_same_v<T, float> && !Packed) {
        if (nrm) {
            blocks_padded<4>(
                joints4, weights4, n, pos, out, nrm, out_nrm,
                [mats](const Index* j, const T* w, const T* p, T* o, const T* pn, T* on) {
                    lbs_avx512_f32::block<true>(mats, j, w, p, o, pn, on);
                });
        } else {
            blocks_padded<4>(
                joints4, weights4, n, pos, out, nrm, out_nrm,
                [mats](const Index* j, const T* w, const T* p, T* o, const T* pn, T* on) {
                    lbs_avx512_f32::block<false>(mats, j, w, p, o, pn, on);
                });
        }
        return;
    }
#endif
    using C = typename col_of<T>::type;
    if (nrm)
        blocks_padded<4>(joints4, weights4, n, pos, out, nrm, out_nrm,
                         lbs_columns<C, true, Index, Packed>{mats});
    else
        blocks_padded<4>(joints4, weights4, n, pos, out, nrm, out_nrm,
                         lbs_columns<C, false, Index, Packed>{mats});
}

/// Joint matrices up to this many bytes in all are copied to a 64-byte-aligned buffer on the
/// stack first when there are enough vertices (four per joint) to repay the copy: with AVX-512 and
/// float when they are not so aligned (a matrix that straddles two cache lines loads at half
/// speed); for the column kernels always, packed to 12 scalars per joint (rows 0–2).
inline constexpr std::size_t skin_copy_bytes = 16384;

/// True when the kernels of this translation unit for T read a whole mat4 per register (AVX-512
/// float) rather than columns.
template <class T> constexpr bool skin_whole_matrix() noexcept {
#if GYRO_BATCH_X86_LEVEL >= 3
    return std::is_same_v<T, float>;
#else
    return false;
#endif
}

template <class T, class Index>
inline void skin_linear(const mat4<T>* joint_mats, std::size_t joint_count, const Index* joints4,
                        const T* weights4, std::size_t n, const vec3<T>* vpos, vec3<T>* vout,
                        const vec3<T>* vnrm, vec3<T>* vout_nrm) noexcept {
    static_assert(sizeof(vec3<T>) == 3 * sizeof(T), "vec3<T> must be three packed scalars");
    static_assert(sizeof(mat4<T>) == 16 * sizeof(T), "mat4<T> must be 16 packed scalars");
    const T* mats = reinterpret_cast<const T*>(joint_mats); // not &joint_mats->e[0]: may be null
    const T* pos = reinterpret_cast<const T*>(vpos);
    T* out = reinterpret_cast<T*>(vout);
    const T* nrm = reinterpret_cast<const T*>(vnrm);
    T* out_nrm = reinterpret_cast<T*>(vout_nrm);
    constexpr std::size_t per_joint = skin_whole_matrix<T>() ? 16 : 12;
    const bool copy = joint_count <= skin_copy_bytes / (per_joint * sizeof(T)) &&
                      n >= 4 * joint_count &&
                      (per_joint == 12 || reinterpret_cast<std::uintptr_t>(mats) % 64 != 0);
    if (!copy) {
        skin_linear_kernels<false>(mats, joints4, weights4, n, pos, out, nrm, out_nrm);
        return;
    }
    alignas(64) T local[skin_copy_bytes / sizeof(T)];
    if constexpr (per_joint == 16) {
        for (std::size_t i = 0; i < 16 * joint_count; ++i)
            local[i] = mats[i];
        skin_linear_kernels<false>(static_cast<const T*>(local), joints4, weights4, n, pos, out,
                                   nrm, out_nrm);
    } else {
        for (std::size_t j = 0; j < joint_count; ++j)
            for (std::size_t c = 0; c < 3; ++c) {
                for (std::size_t r = 0; r < 3; ++r)
                    local[12 * j + 4 * c + r] = mats[16 * j + 4 * c + r];
                local[12 * j + 4 * c + 3] = mats[16 * j + 12 + c]; // translation component c
            }
        skin_linear_kernels<true>(static_cast<const T*>(local), joints4, weights4, n, pos, out, nrm,
                                  out_nrm);
    }
}

// ---- dual-quaternion skinning: W vertices per block, lane-wise -----------------------------------
// Each S extends a batch_x86.hpp kernel description K (load, store, set1, mul, fmadd, split,
// merge, lanes) with add, sub, div, flip_if_negative(w, d) = d < 0 ? −w : w, and soa4: the 4×4
// transposes that turn W rows of four scalars (at W addresses) into four registers.

#if GYRO_BATCH_X86_LEVEL >= 2
struct dqs_avx2_f32 : avx2_f32 {
    static reg add(reg a, reg b) noexcept { return x86v::add(a, b); }
    static reg sub(reg a, reg b) noexcept { return x86v::sub(a, b); }
    static reg div(reg a, reg b) noexcept { return x86v::div(a, b); }
    static reg flip_if_negative(reg w, reg d) noexcept {
        const reg neg = x86v::cmplt(d, x86v::zero_8f());
        return x86v::bit_xor(w, x86v::bit_and(neg, x86v::set1_8f(-0.0f)));
    }
    template <class Row> GYRO_FORCEINLINE static void soa4(Row r, reg (&o)[4]) noexcept {
        reg a[4];
        for (std::size_t i = 0; i < 4; ++i)
            a[i] = x86v::combine(_mm_loadu_ps(r(i)), _mm_loadu_ps(r(i + 4)));
        const reg t0 = x86v::unpacklo(a[0], a[1]), t1 = x86v::unpacklo(a[2], a[3]);
        const reg t2 = x86v::unpackhi(a[0], a[1]), t3 = x86v::unpackhi(a[2], a[3]);
        o[0] = x86v::shuffle<_MM_SHUFFLE(1, 0, 1, 0)>(t0, t1);
        o[1] = x86v::shuffle<_MM_SHUFFLE(3, 2, 3, 2)>(t0, t1);
        o[2] = x86v::shuffle<_MM_SHUFFLE(1, 0, 1, 0)>(t2, t3);
        o[3] = x86v::shuffle<_MM_SHUFFLE(3, 2, 3, 2)>(t2, t3);
    }
};
struct dqs_avx2_f64 : avx2_f64 {
    static reg add(reg a, reg b) noexcept { return x86v::add(a, b); }
    static reg sub(reg a, reg b) noexcept { return x86v::sub(a, b); }
    static reg div(reg a, reg b) noexcept { return x86v::div(a, b); }
    static reg flip_if_negative(reg w, reg d) noexcept {
        const reg neg = x86v::cmplt(d, x86v::zero_4d());
        return x86v::bit_xor(w, x86v::bit_and(neg, x86v::set1_4d(-0.0)));
    }
    static reg pair(const double* lo, const double* hi) noexcept {
        return x86v::combine(_mm_loadu_pd(lo), _mm_loadu_pd(hi));
    }
    template <class Row> GYRO_FORCEINLINE static void soa4(Row r, reg (&o)[4]) noexcept {
        const reg a = pair(r(0), r(2)), b = pair(r(1), r(3));                 // xy of 0 2, of 1 3
        const reg c = pair(r(0) + 2, r(2) + 2), d = pair(r(1) + 2, r(3) + 2); // zw
        o[0] = x86v::unpacklo(a, b);
        o[1] = x86v::unpackhi(a, b);
        o[2] = x86v::unpacklo(c, d);
        o[3] = x86v::unpackhi(c, d);
    }
};
#endif

struct dqs_sse2_f32 : sse2_f32 {
    static reg add(reg a, reg b) noexcept { return _mm_add_ps(a, b); }
    static reg sub(reg a, reg b) noexcept { return _mm_sub_ps(a, b); }
    static reg div(reg a, reg b) noexcept { return _mm_div_ps(a, b); }
    static reg flip_if_negative(reg w, reg d) noexcept {
        return _mm_xor_ps(w, _mm_and_ps(_mm_cmplt_ps(d, _mm_setzero_ps()), _mm_set1_ps(-0.0f)));
    }
    template <class Row> GYRO_FORCEINLINE static void soa4(Row r, reg (&o)[4]) noexcept {
        const reg a0 = _mm_loadu_ps(r(0)), a1 = _mm_loadu_ps(r(1));
        const reg a2 = _mm_loadu_ps(r(2)), a3 = _mm_loadu_ps(r(3));
        const reg t0 = _mm_unpacklo_ps(a0, a1), t1 = _mm_unpacklo_ps(a2, a3);
        const reg t2 = _mm_unpackhi_ps(a0, a1), t3 = _mm_unpackhi_ps(a2, a3);
        o[0] = _mm_movelh_ps(t0, t1);
        o[1] = _mm_movehl_ps(t1, t0);
        o[2] = _mm_movelh_ps(t2, t3);
        o[3] = _mm_movehl_ps(t3, t2);
    }
};
struct dqs_sse2_f64 : sse2_f64 {
    static reg add(reg a, reg b) noexcept { return _mm_add_pd(a, b); }
    static reg sub(reg a, reg b) noexcept { return _mm_sub_pd(a, b); }
    static reg div(reg a, reg b) noexcept { return _mm_div_pd(a, b); }
    static reg flip_if_negative(reg w, reg d) noexcept {
        return _mm_xor_pd(w, _mm_and_pd(_mm_cmplt_pd(d, _mm_setzero_pd()), _mm_set1_pd(-0.0)));
    }
    template <class Row> GYRO_FORCEINLINE static void soa4(Row r, reg (&o)[4]) noexcept {
        const reg a = _mm_loadu_pd(r(0)), b = _mm_loadu_pd(r(1));
        const reg c = _mm_loadu_pd(r(0) + 2), d = _mm_loadu_pd(r(1) + 2);
        o[0] = _mm_unpacklo_pd(a, b);
        o[1] = _mm_unpackhi_pd(a, b);
        o[2] = _mm_unpacklo_pd(c, d);
        o[3] = _mm_unpackhi_pd(c, d);
    }
};

#if GYRO_BATCH_X86_LEVEL >= 2
template <class T>
using dqs_kernel = std::conditional_t<std::is_same_v<T, float>, dqs_avx2_f32, dqs_avx2_f64>;
#else
template <class T>
using dqs_kernel = std::conditional_t<std::is_same_v<T, float>, dqs_sse2_f32, dqs_sse2_f64>;
#endif

template <class S> struct dqs_block {
    using T = typename S::scalar;
    using reg = typename S::reg;
    static constexpr std::size_t W = std::size_t(S::lanes);
    const dual_quat<T>* dqs;

    // x y z of W interleaved vectors.
    GYRO_FORCEINLINE static void load3(const T* p, reg& x, reg& y, reg& z) noexcept {
        S::split(S::load(p), S::load(p + W), S::load(p + 2 * W), x, y, z);
    }
    GYRO_FORCEINLINE static void store3(T* p, reg x, reg y, reg z) noexcept {
        reg a, b, c;
        S::merge(x, y, z, a, b, c);
        S::store(p, a);
        S::store(p + W, b);
        S::store(p + 2 * W, c);
    }
    GYRO_FORCEINLINE static reg dot4(const reg (&a)[4], const reg (&b)[4]) noexcept {
        return S::add(S::fmadd(a[3], b[3], S::mul(a[0], b[0])),
                      S::fmadd(a[1], b[1], S::mul(a[2], b[2])));
    }

    // The slot-k dual quaternions of the W vertices, transposed. Forced inline, like add_slot: GCC
    // -O2 would keep them as calls, with the register arrays in memory.
    template <class Index>
    GYRO_FORCEINLINE void slot(const Index* j, std::size_t k, reg (&rk)[4],
                               reg (&dk)[4]) const noexcept {
        // The addresses computed where they are used (an array of them, GCC -O2 builds with
        // vector integer instructions and moves to general registers one by one: slow).
        const dual_quat<T>* q = dqs;
        S::soa4(
            [q, j, k](std::size_t i) noexcept {
                return reinterpret_cast<const T*>(q + static_cast<std::size_t>(j[4 * i + k]));
            },
            rk);
        S::soa4(
            [q, j, k](std::size_t i) noexcept {
                return reinterpret_cast<const T*>(q + static_cast<std::size_t>(j[4 * i + k])) + 4;
            },
            dk); // the dual parts
    }
    // r += s·rₖ, d += s·dₖ with s = ±wₖ, the sign that brings slot k into slot 0's hemisphere.
    template <class Index>
    GYRO_FORCEINLINE void add_slot(const Index* j, std::size_t k, reg wk, const reg (&r0)[4],
                                   reg (&r)[4], reg (&d)[4]) const noexcept {
        reg rk[4], dk[4];
        slot(j, k, rk, dk);
        const reg s = S::flip_if_negative(wk, dot4(r0, rk));
        r[0] = S::fmadd(s, rk[0], r[0]);
        r[1] = S::fmadd(s, rk[1], r[1]);
        r[2] = S::fmadd(s, rk[2], r[2]);
        r[3] = S::fmadd(s, rk[3], r[3]);
        d[0] = S::fmadd(s, dk[0], d[0]);
        d[1] = S::fmadd(s, dk[1], d[1]);
        d[2] = S::fmadd(s, dk[2], d[2]);
        d[3] = S::fmadd(s, dk[3], d[3]);
    }

    template <class Index>
    void operator()(const Index* j, const T* w, const T* p, T* o, const T* pn,
                    T* on) const noexcept {
        reg wt[4], r0[4], r[4], d[4];
        S::soa4([w](std::size_t i) noexcept { return w + 4 * i; }, wt);
        reg d0[4];
        slot(j, 0, r0, d0);
        r[0] = S::mul(wt[0], r0[0]);
        r[1] = S::mul(wt[0], r0[1]);
        r[2] = S::mul(wt[0], r0[2]);
        r[3] = S::mul(wt[0], r0[3]);
        d[0] = S::mul(wt[0], d0[0]);
        d[1] = S::mul(wt[0], d0[1]);
        d[2] = S::mul(wt[0], d0[2]);
        d[3] = S::mul(wt[0], d0[3]);
        add_slot(j, 1, wt[1], r0, r, d);
        add_slot(j, 2, wt[2], r0, r, d);
        add_slot(j, 3, wt[3], r0, r, d);
        // r, d: x y z w. ‖r‖², to_matrix(r) = ‖r‖²·R, t = 2·vec(d·r̄).
        const reg x = r[0], y = r[1], z = r[2], rw = r[3];
        const reg inv = S::div(S::set1(T(1)), dot4(r, r));
        const reg ww = S::mul(rw, rw), xx = S::mul(x, x), yy = S::mul(y, y), zz = S::mul(z, z);
        const reg xy = S::mul(x, y), xz = S::mul(x, z), yz = S::mul(y, z);
        const reg wx = S::mul(rw, x), wy = S::mul(rw, y), wz = S::mul(rw, z);
        const reg two = S::set1(T(2));
        const reg m00 = S::sub(S::add(ww, xx), S::add(yy, zz));
        const reg m11 = S::add(S::sub(ww, xx), S::sub(yy, zz));
        const reg m22 = S::sub(S::sub(ww, xx), S::sub(yy, zz));
        const reg m01 = S::mul(two, S::sub(xy, wz)), m10 = S::mul(two, S::add(xy, wz));
        const reg m02 = S::mul(two, S::add(xz, wy)), m20 = S::mul(two, S::sub(xz, wy));
        const reg m12 = S::mul(two, S::sub(yz, wx)), m21 = S::mul(two, S::add(yz, wx));
        // vec(d·r̄) = r.w·d.v − d.w·r.v + r.v × d.v
        const reg tx = S::mul(two, S::add(S::sub(S::mul(rw, d[0]), S::mul(d[3], x)),
                                          S::sub(S::mul(y, d[2]), S::mul(z, d[1]))));
        const reg ty = S::mul(two, S::add(S::sub(S::mul(rw, d[1]), S::mul(d[3], y)),
                                          S::sub(S::mul(z, d[0]), S::mul(x, d[2]))));
        const reg tz = S::mul(two, S::add(S::sub(S::mul(rw, d[2]), S::mul(d[3], z)),
                                          S::sub(S::mul(x, d[1]), S::mul(y, d[0]))));
        reg px, py, pz;
        load3(p, px, py, pz);
        store3(o, S::mul(inv, S::fmadd(m02, pz, S::fmadd(m01, py, S::fmadd(m00, px, tx)))),
               S::mul(inv, S::fmadd(m12, pz, S::fmadd(m11, py, S::fmadd(m10, px, ty)))),
               S::mul(inv, S::fmadd(m22, pz, S::fmadd(m21, py, S::fmadd(m20, px, tz)))));
        if (pn) {
            load3(pn, px, py, pz);
            store3(on, S::mul(inv, S::fmadd(m02, pz, S::fmadd(m01, py, S::mul(m00, px)))),
                   S::mul(inv, S::fmadd(m12, pz, S::fmadd(m11, py, S::mul(m10, px)))),
                   S::mul(inv, S::fmadd(m22, pz, S::fmadd(m21, py, S::mul(m20, px)))));
        }
    }
};

template <class T, class Index>
inline void skin_dual_quat(const dual_quat<T>* dqs, const Index* joints4, const T* weights4,
                           std::size_t n, const vec3<T>* vpos, vec3<T>* vout, const vec3<T>* vnrm,
                           vec3<T>* vout_nrm) noexcept {
    static_assert(sizeof(vec3<T>) == 3 * sizeof(T), "vec3<T> must be three packed scalars");
    static_assert(sizeof(dual_quat<T>) == 8 * sizeof(T), "dual_quat<T> must be 8 packed scalars");
    using S = dqs_kernel<T>;
    blocks_padded<std::size_t(S::lanes)>(
        joints4, weights4, n, reinterpret_cast<const T*>(vpos), reinterpret_cast<T*>(vout),
        reinterpret_cast<const T*>(vnrm), reinterpret_cast<T*>(vout_nrm), dqs_block<S>{dqs});
}

} // namespace GYRO_BATCH_ISA_NS
} // namespace gyro::detail::simd

#endif // GYRO_BATCH_X86_LEVEL
