// gyro/detail/packed_x86.hpp — the x86 SIMD kernels of packed.hpp's batch forms (internal):
// unpack_smallest_three<Bits, float> and unpack_half<float> over arrays, four codes per step with
// SSE2 (two doubles per register for the arithmetic in double, four floats for the placement, the
// canonical sign and 4×4 transposes between x, y, z, w order and lanes), and the fast path of
// pack_smallest_three<Bits>(quat<float>), two rotations per step.
//
// Bit for bit the single-value functions: the same operations in the same order, in double,
// rounded to float where they round. They are compiled only where the compiler cannot contract
// the scalar code's products and sums into fused multiply-adds (no __FMA__): there the scalar
// result is exactly the written arithmetic, which the kernels repeat lane by lane. Codes with a
// field of all ones (NaN), sums of squares above 1, half codes with an infinite or NaN component
// or all four zero, and the rotations that the scalar packer sends to its reference search are
// handed to the scalar functions. GYRO_BATCH_SCALAR (as for batch.hpp) turns the kernels off.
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

/// pack_smallest_three<Bits>(quat<float>)'s fast path for in[0..1], two lanes of double: the
/// same operations as the scalar fast path, every corner evaluated (the scalar one skips only
/// corners that provably lose, so the first minimum in its order is its code). Lanes that the
/// scalar fast path would hand to the reference search (a norm outside the safe range, a near
/// tie, a corner off the grid, a sum above 1) are flagged in the returned mask (bit per lane);
/// out[lane] is written for the others.
template <int Bits, class Code>
inline int pack_smallest_three_2(const float* in, Code* out, std::uint32_t max_level, double step,
                                 double safe_min, double safe_max) noexcept {
    constexpr int bits = Bits == 32 ? 10 : Bits == 48 ? 15 : 20;
    const __m128 q0 = _mm_loadu_ps(in), q1 = _mm_loadu_ps(in + 4);           // x, y, z, w each
    const __m128 xy = _mm_unpacklo_ps(q0, q1), zw = _mm_unpackhi_ps(q0, q1); // x0 x1 y0 y1 ...
    const __m128d qx = _mm_cvtps_pd(xy), qy = _mm_cvtps_pd(_mm_movehl_ps(xy, xy)),
                  qz = _mm_cvtps_pd(zw), qw = _mm_cvtps_pd(_mm_movehl_ps(zw, zw));
    const __m128d s2 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(qw, qw), _mm_mul_pd(qx, qx)),
                                  _mm_add_pd(_mm_mul_pd(qy, qy), _mm_mul_pd(qz, qz)));
    __m128d rare = _mm_or_pd(_mm_cmpnge_pd(s2, _mm_set1_pd(safe_min)),
                             _mm_cmpnle_pd(s2, _mm_set1_pd(safe_max)));
    const __m128d norm = _mm_sqrt_pd(s2);
    const __m128d ux = _mm_div_pd(qx, norm), uy = _mm_div_pd(qy, norm), uz = _mm_div_pd(qz, norm),
                  uw = _mm_div_pd(qw, norm);
    const __m128d sign_bit = _mm_set1_pd(-0.0);
    const __m128d a0 = _mm_andnot_pd(sign_bit, ux), a1 = _mm_andnot_pd(sign_bit, uy),
                  a2 = _mm_andnot_pd(sign_bit, uz), a3 = _mm_andnot_pd(sign_bit, uw);
    const auto sel = [](__m128d mk, __m128d yes, __m128d no) {
        return _mm_or_pd(_mm_and_pd(mk, yes), _mm_andnot_pd(mk, no));
    };
    const __m128d up1 = _mm_cmpgt_pd(a1, a0), up3 = _mm_cmpgt_pd(a3, a2);
    const __m128d m01 = sel(up1, a1, a0), l01 = sel(up1, a0, a1), m23 = sel(up3, a3, a2),
                  l23 = sel(up3, a2, a3);
    const __m128d hi = _mm_cmpgt_pd(m23, m01);
    const __m128d top_abs = sel(hi, m23, m01), other_max = sel(hi, m01, m23),
                  other_low = sel(hi, l23, l01);
    const __m128d second = sel(_mm_cmpgt_pd(other_max, other_low), other_max, other_low);
    const __m128d sv = _mm_set1_pd(step);
    rare = _mm_or_pd(rare,
                     _mm_cmpnlt_pd(second, _mm_sub_pd(top_abs, _mm_mul_pd(_mm_set1_pd(16.0), sv))));
    // top == 0, 1, 2, 3 and the ranges top ≤ 1, top ≤ 2, as masks
    const __m128d is3 = _mm_and_pd(hi, up3), is2 = _mm_andnot_pd(up3, hi),
                  is1 = _mm_andnot_pd(hi, up1),
                  is0 = _mm_andnot_pd(hi, _mm_andnot_pd(up1, _mm_castsi128_pd(_mm_set1_epi32(-1))));
    const __m128d le1 = _mm_andnot_pd(hi, _mm_castsi128_pd(_mm_set1_epi32(-1))),
                  le2 = _mm_andnot_pd(is3, _mm_castsi128_pd(_mm_set1_epi32(-1)));
    const __m128d top_value = sel(hi, sel(up3, uw, uz), sel(up1, uy, ux));
    const __m128d flip = _mm_and_pd(_mm_cmplt_pd(top_value, _mm_setzero_pd()), sign_bit);
    const __m128d tx = _mm_xor_pd(ux, flip), ty = _mm_xor_pd(uy, flip), tz = _mm_xor_pd(uz, flip),
                  tw = _mm_xor_pd(uw, flip), tt = _mm_xor_pd(top_value, flip);
    const __m128d t[3] = {sel(is0, ty, tx), sel(le1, tz, ty), sel(le2, tw, tz)};
    const __m128d mv = _mm_set1_pd(static_cast<double>(max_level)), one = _mm_set1_pd(1.0),
                  half = _mm_set1_pd(0.5), zero = _mm_setzero_pd();
    __m128d val[3][2], sd[3][2], fl[3];
    int nearest[2] = {0, 0};
    for (int k = 0; k < 3; ++k) {
        const __m128d qk = _mm_div_pd(t[k], sv);
        const __m128d fi = _mm_cvtepi32_pd(_mm_cvttpd_epi32(qk)); // truncation, |qk| < 2³¹
        const __m128d f = sel(_mm_cmpgt_pd(fi, qk), _mm_sub_pd(fi, one), fi);
        fl[k] = f;
        const int ge = _mm_movemask_pd(_mm_cmpge_pd(_mm_sub_pd(qk, f), half));
        nearest[0] |= (ge & 1) << k;
        nearest[1] |= ((ge >> 1) & 1) << k;
        // lo = f + M in [0, 2M − 1]
        const __m128d lo = _mm_add_pd(f, mv);
        rare = _mm_or_pd(rare, _mm_or_pd(_mm_cmplt_pd(lo, zero),
                                         _mm_cmpgt_pd(_mm_add_pd(lo, one), _mm_add_pd(mv, mv))));
        for (int b = 0; b < 2; ++b) {
            const __m128d v = _mm_mul_pd(b == 0 ? f : _mm_add_pd(f, one), sv); // (n − M)·Δ
            val[k][b] = v;
            sd[k][b] = _mm_sub_pd(t[k], _mm_cvtps_pd(_mm_cvtpd_ps(v)));
        }
    }
    alignas(16) double e[8][2];
    for (int corner = 0; corner < 8; ++corner) {
        const int b0 = corner & 1, b1 = (corner >> 1) & 1, b2 = corner >> 2;
        const __m128d a = val[0][b0], b = val[1][b1], c = val[2][b2];
        const __m128d sum =
            _mm_add_pd(_mm_add_pd(_mm_mul_pd(a, a), _mm_mul_pd(b, b)), _mm_mul_pd(c, c));
        const __m128d rest = _mm_sub_pd(one, sum);
        rare = _mm_or_pd(rare, _mm_cmplt_pd(rest, zero));
        const __m128d rd = _mm_cvtps_pd(_mm_cvtpd_ps(_mm_sqrt_pd(_mm_max_pd(rest, zero))));
        const __m128d dt = _mm_sub_pd(tt, rd), f0 = sd[0][b0], f1 = sd[1][b1], f2 = sd[2][b2];
        const __m128d dx = sel(is0, dt, f0), dy = sel(is1, dt, sel(is0, f0, f1)),
                      dz = sel(is2, dt, sel(le1, f1, f2)), dw = sel(is3, dt, f2);
        const __m128d ev = _mm_add_pd(
            _mm_add_pd(_mm_add_pd(_mm_mul_pd(dw, dw), _mm_mul_pd(dx, dx)), _mm_mul_pd(dy, dy)),
            _mm_mul_pd(dz, dz));
        _mm_store_pd(e[corner], ev);
    }
    const int rare_mask = _mm_movemask_pd(rare);
    alignas(16) double top_d[2], lo_d[3][2];
    _mm_store_pd(top_d, sel(hi, sel(up3, _mm_set1_pd(3.0), _mm_set1_pd(2.0)), sel(up1, one, zero)));
    for (int k = 0; k < 3; ++k)
        _mm_store_pd(lo_d[k], _mm_add_pd(fl[k], mv));
    for (int lane = 0; lane < 2; ++lane) {
        if (((rare_mask >> lane) & 1) != 0) continue;
        const int nr = nearest[lane];
        int pick = nr;
        double best = e[nr][lane];
        for (int step_no = 1; step_no < 8; ++step_no) {
            const int corner = step_no ^ nr;
            const bool better = e[corner][lane] < best;
            best = better ? e[corner][lane] : best;
            pick = better ? corner : pick;
        }
        const auto field = [&](int k, int bit) {
            return Code(static_cast<std::uint32_t>(static_cast<std::int32_t>(lo_d[k][lane]) + bit));
        };
        out[lane] =
            (Code(static_cast<std::uint32_t>(static_cast<int>(top_d[lane]))) << (3 * bits)) |
            (field(0, pick & 1) << (2 * bits)) | (field(1, (pick >> 1) & 1) << bits) |
            field(2, pick >> 2);
    }
    return rare_mask;
}

} // namespace GYRO_BATCH_ISA_NS
} // namespace gyro::detail::packed_simd
#endif
