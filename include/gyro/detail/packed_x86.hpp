// gyro/detail/packed_x86.hpp — the x86 SIMD kernels of packed.hpp's batch unpacking (internal):
// unpack_smallest_three<Bits, float> and unpack_half<float> over arrays, four codes per step with
// SSE2 (two doubles per register for the arithmetic in double, four floats for the placement, the
// canonical sign and 4×4 transposes between x, y, z, w order and lanes).
//
// Bit for bit the single-value unpack_smallest_three<Bits, float>: the same operations in the same
// order, in double, rounded once to float. It is compiled only where the compiler cannot contract
// the scalar decode's products and sums into fused multiply-adds (no __FMA__): there the scalar
// result is exactly the written arithmetic, which the kernel repeats lane by lane. Codes with a
// field of all ones (NaN), sums of squares above 1, and half codes with an infinite or NaN
// component or all four zero are handed to the scalar function.
// GYRO_BATCH_SCALAR (as for batch.hpp) turns the kernel off.
//
// Includes: batch_isa.hpp, <cstddef>, <cstdint>, <emmintrin.h> (when the kernel is compiled).
#pragma once

#include "batch_isa.hpp"

#include <cstddef>
#include <cstdint>

#if (defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)) &&          \
    !defined(__FMA__) && !defined(GYRO_BATCH_SCALAR)
#define GYRO_PACKED_X86_UNPACK 1
#include <emmintrin.h>
#else
#define GYRO_PACKED_X86_UNPACK 0
#endif

#if GYRO_PACKED_X86_UNPACK
namespace gyro::detail::packed_simd {
inline namespace GYRO_BATCH_ISA_NS { // see batch_isa.hpp

/// canonical() of four quaternions (lanes of x, y, z, w), stored to out[0..15] as x, y, z, w each.
inline void store_canonical_4(__m128 x, __m128 y, __m128 z, __m128 w, float* out) noexcept {
    // canonical(): flip where w < 0, or w = 0 and the first non-zero of x, y, z is negative;
    // then a zero w is +0.
    const __m128 z0 = _mm_setzero_ps();
    const __m128 flip =
        _mm_or_ps(_mm_cmplt_ps(w, z0),
                  _mm_and_ps(_mm_cmpeq_ps(w, z0),
                             _mm_or_ps(_mm_cmplt_ps(x, z0),
                                       _mm_and_ps(_mm_cmpeq_ps(x, z0),
                                                  _mm_or_ps(_mm_cmplt_ps(y, z0),
                                                            _mm_and_ps(_mm_cmpeq_ps(y, z0),
                                                                       _mm_cmplt_ps(z, z0)))))));
    const __m128 sign = _mm_and_ps(flip, _mm_set1_ps(-0.0f));
    x = _mm_xor_ps(x, sign);
    y = _mm_xor_ps(y, sign);
    z = _mm_xor_ps(z, sign);
    w = _mm_xor_ps(w, sign);
    w = _mm_andnot_ps(_mm_and_ps(_mm_cmpeq_ps(w, z0), _mm_set1_ps(-0.0f)), w);
    _MM_TRANSPOSE4_PS(x, y, z, w); // now quaternion 0 … 3, each x, y, z, w
    _mm_storeu_ps(out, x);
    _mm_storeu_ps(out + 4, y);
    _mm_storeu_ps(out + 8, z);
    _mm_storeu_ps(out + 12, w);
}

/// Decodes codes in[0..3] into out[0..3] (float). False, writing nothing, when one of them needs
/// the scalar path (a NaN field, or a sum of squares above 1).
template <int Bits, class Code>
inline bool unpack_smallest_three_4(const Code* in, float* out, std::uint32_t max_level,
                                    double step) noexcept {
    constexpr int bits = Bits == 32 ? 10 : Bits == 48 ? 15 : 20;
    constexpr std::uint32_t mask = (1u << bits) - 1;
    const __m128i fm = _mm_set1_epi32(static_cast<int>(mask));
    __m128i ia, ib, ic, idx;
    if constexpr (Bits == 32) { // four codes in one register
        const __m128i codes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in));
        idx = _mm_srli_epi32(codes, 30);
        ia = _mm_and_si128(_mm_srli_epi32(codes, 2 * bits), fm);
        ib = _mm_and_si128(_mm_srli_epi32(codes, bits), fm);
        ic = _mm_and_si128(codes, fm);
    } else { // fields taken apart in scalar registers, then gathered (no trip through memory)
        const auto field = [](Code c, int f) {
            return static_cast<int>(static_cast<std::uint32_t>((c >> (f * bits)) & mask));
        };
        idx = _mm_set_epi32(field(in[3], 3) & 3, field(in[2], 3) & 3, field(in[1], 3) & 3,
                            field(in[0], 3) & 3);
        ia = _mm_set_epi32(field(in[3], 2), field(in[2], 2), field(in[1], 2), field(in[0], 2));
        ib = _mm_set_epi32(field(in[3], 1), field(in[2], 1), field(in[1], 1), field(in[0], 1));
        ic = _mm_set_epi32(field(in[3], 0), field(in[2], 0), field(in[1], 0), field(in[0], 0));
    }
    const __m128i nan_field = _mm_or_si128(
        _mm_or_si128(_mm_cmpeq_epi32(ia, fm), _mm_cmpeq_epi32(ib, fm)), _mm_cmpeq_epi32(ic, fm));
    if (_mm_movemask_epi8(nan_field) != 0) return false;
    const __m128d m = _mm_set1_pd(static_cast<double>(max_level)), s = _mm_set1_pd(step),
                  one = _mm_set1_pd(1.0), zero = _mm_setzero_pd();
    __m128 lo_hi[2][4];
    for (int h = 0; h < 2; ++h) {
        const __m128i sa = h == 0 ? ia : _mm_srli_si128(ia, 8),
                      sb = h == 0 ? ib : _mm_srli_si128(ib, 8),
                      sc = h == 0 ? ic : _mm_srli_si128(ic, 8);
        // (W(n) − M)·Δ, then a·a + b·b + c·c, 1 − Σ, √max(rest, 0): decode_smallest_three's order
        const __m128d a = _mm_mul_pd(_mm_sub_pd(_mm_cvtepi32_pd(sa), m), s),
                      b = _mm_mul_pd(_mm_sub_pd(_mm_cvtepi32_pd(sb), m), s),
                      c = _mm_mul_pd(_mm_sub_pd(_mm_cvtepi32_pd(sc), m), s);
        const __m128d sum =
            _mm_add_pd(_mm_add_pd(_mm_mul_pd(a, a), _mm_mul_pd(b, b)), _mm_mul_pd(c, c));
        const __m128d rest = _mm_sub_pd(one, sum);
        if (_mm_movemask_pd(_mm_cmplt_pd(rest, zero)) != 0) return false;
        const __m128d d =
            _mm_sqrt_pd(_mm_max_pd(rest, zero)); // max(±0, +0) = +0, as rest > 0 ? rest : 0
        lo_hi[h][0] = _mm_cvtpd_ps(a);
        lo_hi[h][1] = _mm_cvtpd_ps(b);
        lo_hi[h][2] = _mm_cvtpd_ps(c);
        lo_hi[h][3] = _mm_cvtpd_ps(d);
    }
    __m128 f[4]; // a, b, c, d as floats, 4 lanes
    for (int k = 0; k < 4; ++k)
        f[k] = _mm_movelh_ps(lo_hi[0][k], lo_hi[1][k]);
    const __m128 i0 = _mm_castsi128_ps(_mm_cmpeq_epi32(idx, _mm_set1_epi32(0))),
                 i1 = _mm_castsi128_ps(_mm_cmpeq_epi32(idx, _mm_set1_epi32(1))),
                 i2 = _mm_castsi128_ps(_mm_cmpeq_epi32(idx, _mm_set1_epi32(2))),
                 i3 = _mm_castsi128_ps(_mm_cmpeq_epi32(idx, _mm_set1_epi32(3)));
    const auto sel = [](__m128 mk, __m128 yes, __m128 no) {
        return _mm_or_ps(_mm_and_ps(mk, yes), _mm_andnot_ps(mk, no));
    };
    // The dropped component at its index, the stored ones in x, y, z, w order.
    __m128 x = sel(i0, f[3], f[0]);
    __m128 y = sel(i0, f[0], sel(i1, f[3], f[1]));
    __m128 z = sel(_mm_or_ps(i0, i1), f[1], sel(i2, f[3], f[2]));
    __m128 w = sel(i3, f[3], f[2]);
    store_canonical_4(x, y, z, w, out);
    return true;
}

/// unpack_half<float> of in[0..3] into out[0..3]. False, writing nothing, when one of them needs the
/// scalar path (an infinite or NaN component, or all four zero).
inline bool unpack_half_4(const std::uint16_t* in, float* out) noexcept {
    const __m128i zero = _mm_setzero_si128(), mag_mask = _mm_set1_epi32(0x7fff),
                  e_mask = _mm_set1_epi32(0x7c00);
    const __m128i raw01 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in)),
                  raw23 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + 8));
    const __m128i h[4] = {_mm_unpacklo_epi16(raw01, zero), _mm_unpackhi_epi16(raw01, zero),
                          _mm_unpacklo_epi16(raw23, zero), _mm_unpackhi_epi16(raw23, zero)};
    __m128 q[4]; // quaternion k's x, y, z, w as floats, exactly half_to_float
    for (int k = 0; k < 4; ++k) {
        const __m128i mag = _mm_and_si128(h[k], mag_mask);
        const __m128i e = _mm_and_si128(h[k], e_mask);
        // ±∞, NaN, or a zero quaternion: the scalar path (normalize's NaN answer)
        if (_mm_movemask_epi8(_mm_cmpeq_epi32(e, e_mask)) != 0 ||
            _mm_movemask_epi8(_mm_cmpeq_epi32(mag, zero)) == 0xffff)
            return false;
        const __m128i sign = _mm_slli_epi32(_mm_andnot_si128(mag_mask, h[k]), 16);
        const __m128 normal =
            _mm_castsi128_ps(_mm_add_epi32(_mm_slli_epi32(mag, 13), _mm_set1_epi32(112 << 23)));
        const __m128 sub =
            _mm_mul_ps(_mm_cvtepi32_ps(mag), _mm_set1_ps(0x1p-24f)); // m < 2¹⁰: exact
        const __m128 is_sub = _mm_castsi128_ps(_mm_cmpeq_epi32(e, zero));
        q[k] = _mm_or_ps(_mm_or_ps(_mm_and_ps(is_sub, sub), _mm_andnot_ps(is_sub, normal)),
                         _mm_castsi128_ps(sign));
    }
    __m128 x = q[0], y = q[1], z = q[2], w = q[3];
    _MM_TRANSPOSE4_PS(x, y, z, w); // lanes: the four quaternions
    __m128 r[2][4];
    for (int hh = 0; hh < 2; ++hh) {
        const __m128 sx = hh == 0 ? x : _mm_movehl_ps(x, x), sy = hh == 0 ? y : _mm_movehl_ps(y, y),
                     sz = hh == 0 ? z : _mm_movehl_ps(z, z), sw = hh == 0 ? w : _mm_movehl_ps(w, w);
        const __m128d dx = _mm_cvtps_pd(sx), dy = _mm_cvtps_pd(sy), dz = _mm_cvtps_pd(sz),
                      dw = _mm_cvtps_pd(sw);
        // normalize(): dot = (w·w + x·x) + (y·y + z·z), then each component / √dot
        const __m128d dot = _mm_add_pd(_mm_add_pd(_mm_mul_pd(dw, dw), _mm_mul_pd(dx, dx)),
                                       _mm_add_pd(_mm_mul_pd(dy, dy), _mm_mul_pd(dz, dz)));
        const __m128d n = _mm_sqrt_pd(dot);
        r[hh][0] = _mm_cvtpd_ps(_mm_div_pd(dx, n));
        r[hh][1] = _mm_cvtpd_ps(_mm_div_pd(dy, n));
        r[hh][2] = _mm_cvtpd_ps(_mm_div_pd(dz, n));
        r[hh][3] = _mm_cvtpd_ps(_mm_div_pd(dw, n));
    }
    store_canonical_4(_mm_movelh_ps(r[0][0], r[1][0]), _mm_movelh_ps(r[0][1], r[1][1]),
                      _mm_movelh_ps(r[0][2], r[1][2]), _mm_movelh_ps(r[0][3], r[1][3]), out);
    return true;
}

} // namespace GYRO_BATCH_ISA_NS
} // namespace gyro::detail::packed_simd
#endif
