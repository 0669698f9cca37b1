// gyro/packed.hpp — compressed storage of unit quaternions with a stated worst-case angle error:
// smallest-three in 32, 48 and 64 bits, "drop w" in three 16-bit snorms, and IEEE binary16 (half)
// components with gyro's own float ↔ half conversion.
//
// Conventions that matter here (docs/packed.md has the error table and the reasons):
// - Every format stores the ROTATION, not the four numbers: q and −q give the same code, and a
//   non-unit q is stored as q/‖q‖. unpack_* returns a unit, canonical quaternion (w ≥ 0; w = +0
//   with the first non-zero of x, y, z positive for a half turn).
// - Errors are rotation distances (the angle of unpack(pack(q))⁻¹·q) in radians; each function's
//   comment states the bound its tests assert over exhaustive or large random sweeps.
// - Codes are stable: pack(unpack(b)) == b for every code b that pack produces. The packers choose
//   their code deliberately for that (and for accuracy): among the codes next to q they take the
//   one whose decoded rotation is nearest to q, and only codes that decode back into their own
//   cell (for smallest-three: whose dropped component is still the largest).
// - NaN, ±∞ and zero input give the format's NaN code, which unpacks to NaN in every component.
// - Packing is fast in the common case and gives, bit for bit, the code of that careful search
//   (kept as detail::pack_*_reference): where the candidates can be told apart cheaply (for
//   smallest-three, every other component more than 16Δ below the largest) they are ranked inline
//   with the search's own arithmetic, skipping only candidates that provably lose; near ties take
//   the search itself, out of line. Each packer's comment states its test.
//
// Batch forms (pointer + count; std::span overloads where GYRO_HAS_SPAN) pack or unpack arrays:
// out[i] is the single-value result bit for bit. They are scalar loops over the single-value
// functions, except the float unpacks of smallest-three and half and the float pack of 64-bit
// smallest-three on x86 targets without fused multiply-adds (SSE2 kernels with the scalar code's
// exact operations, detail/packed_x86.hpp), all in the inline namespace GYRO_BATCH_ISA_NS (detail/batch_isa.hpp) so that translation units
// built for different instruction sets link safely.
//
// Includes: quat.hpp, detail/batch_isa.hpp, detail/packed_x86.hpp, detail/span.hpp (<span> in C++20), <array>, <cstddef>, <cstdint>, <cstring>, <limits>, <type_traits>.
#pragma once

#include "detail/batch_isa.hpp"
#include "detail/packed_x86.hpp"
#include "detail/span.hpp"
#include "quat.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace gyro {

// ---- IEEE binary16 ------------------------------------------------------------------------------
namespace detail {
/// Rounds the magnitude bits `a` of an IEEE binary format (M mantissa bits, exponent bias B) to
/// binary16 with round-to-nearest-even; `sign` is 0 or 0x8000.
template <class U, int M, int B>
GYRO_HD constexpr std::uint16_t round_to_half(U a, std::uint16_t sign) noexcept {
    constexpr U one = 1;
    constexpr U inf = ((one << (sizeof(U) * 8 - 1 - static_cast<unsigned>(M))) - 1) << M;
    // 65520 = 2¹⁵·(1 + 1023/1024 + 1/2048): the tie between 65504 (the largest half) and 2¹⁶.
    constexpr U overflow = (U(15 + B) << M) | (U(0x3ff) << (M - 10)) | (one << (M - 11));
    constexpr U smallest_normal = U(B - 14) << M; // 2⁻¹⁴
    if (a > inf) // NaN: keep the top payload bits, set the quiet bit.
        return static_cast<std::uint16_t>(sign | 0x7e00u |
                                          static_cast<unsigned>((a >> (M - 10)) & 0x3ffu));
    if (a >= overflow) return static_cast<std::uint16_t>(sign | 0x7c00u);
    if (a >= smallest_normal) {
        U base = (a - (U(B - 15) << M)) >> (M - 10);
        const U rem = a & ((one << (M - 10)) - 1), tie = one << (M - 11);
        if (rem > tie || (rem == tie && (base & 1) != 0)) ++base; // a carry moves the exponent up
        return static_cast<std::uint16_t>(sign | static_cast<unsigned>(base));
    }
    // Subnormal half: m·2⁻²⁴. value·2²⁴ = mant·2^(e − B − M + 24).
    const int e = static_cast<int>(a >> M);
    if (e == 0) return sign; // zero or a subnormal of the wide format: far below 2⁻²⁵
    const U mant = (a & ((one << M) - 1)) | (one << M);
    const int shift = B + M - 24 - e; // ≥ M − 9 here
    if (shift > M + 1) return sign;   // below half of the smallest subnormal
    U m = mant >> shift;
    const U rem = mant & ((one << shift) - 1), tie = one << (shift - 1);
    if (rem > tie || (rem == tie && (m & 1) != 0)) ++m; // 1024 becomes the smallest normal
    return static_cast<std::uint16_t>(sign | static_cast<unsigned>(m));
}
} // namespace detail

/// The IEEE binary16 nearest to f (round to nearest, ties to even): subnormal halves below 2⁻¹⁴,
/// ±∞ from 65520 up (the tie above the largest half, 65504), ±0 below 2⁻²⁵, NaN stays NaN (quiet,
/// top payload bits kept), signs kept. Exact for every value a half can hold (tested against a
/// reference on all 2³² floats' classes: every half, every midpoint and its neighbours, random).
[[nodiscard]] inline std::uint16_t float_to_half(float f) noexcept {
    static_assert(std::numeric_limits<float>::is_iec559, "float_to_half needs IEEE float");
    std::uint32_t u = 0;
    std::memcpy(&u, &f, sizeof u);
    return detail::round_to_half<std::uint32_t, 23, 127>(
        u & 0x7fffffffu, static_cast<std::uint16_t>((u >> 16) & 0x8000u));
}
/// float_to_half() for a double, rounded once (no double rounding through float).
[[nodiscard]] inline std::uint16_t double_to_half(double d) noexcept {
    static_assert(std::numeric_limits<double>::is_iec559, "double_to_half needs IEEE double");
    std::uint64_t u = 0;
    std::memcpy(&u, &d, sizeof u);
    return detail::round_to_half<std::uint64_t, 52, 1023>(
        u & 0x7fffffffffffffffu, static_cast<std::uint16_t>((u >> 48) & 0x8000u));
}
/// The value of the binary16 h as a float: exact for all 65536 codes (subnormals, ±0, ±∞; a NaN
/// keeps its payload, quiet).
[[nodiscard]] inline float half_to_float(std::uint16_t h) noexcept {
    const std::uint32_t sign = std::uint32_t(h & 0x8000u) << 16, e = (h >> 10) & 0x1fu,
                        m = h & 0x3ffu;
    std::uint32_t u = 0;
    if (e == 31) {
        u = sign | 0x7f800000u | (m << 13) | (m != 0 ? 0x00400000u : 0u);
    } else if (e != 0) {
        u = sign | ((e + 112) << 23) | (m << 13);
    } else {
        const float v = static_cast<float>(m) * 0x1p-24f; // exact: m < 2¹⁰
        std::memcpy(&u, &v, sizeof u);
        u |= sign;
    }
    float f = 0;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

namespace detail {
template <class T> inline std::uint16_t packed_to_half(T x) noexcept {
    if constexpr (std::is_same_v<T, float>)
        return float_to_half(x);
    else
        return double_to_half(static_cast<double>(x)); // long double: through double
}
template <class T> GYRO_HD constexpr T packed_component_of(quat<T> q, int i) noexcept {
    return i == 0 ? q.x : i == 1 ? q.y : i == 2 ? q.z : q.w;
}
template <class T> GYRO_HD constexpr quat<T> packed_nan_quat() noexcept {
    const T n = std::numeric_limits<T>::quiet_NaN();
    return quat<T>::from_wxyz(n, n, n, n);
}
/// q/‖q‖ in the working type W, or NaN for zero, NaN and ±∞ (normalize's contract).
template <class W, class T>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH quat<W> packed_unit_in(quat<T> q) noexcept {
    return normalize(cast_to<W>(q));
}
template <class W> GYRO_HD constexpr bool packed_finite_unit(quat<W> u) noexcept {
    return !is_nan(u.w) && !is_nan(u.x) && !is_nan(u.y) && !is_nan(u.z);
}
template <class W> GYRO_HD constexpr W packed_squared_distance(quat<W> a, quat<W> b) noexcept {
    const W dw = a.w - b.w, dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
    return dw * dw + dx * dx + dy * dy + dz * dz;
}
/// True when (w, x, y, z) is stored canonically: w > 0, or w = 0 with the first non-zero of x, y, z
/// positive (so that unpack, which returns the canonical sign, does not flip it).
template <class T> GYRO_HD constexpr bool packed_stored_canonical(T w, T x, T y, T z) noexcept {
    if (w > T(0)) return true;
    if (w < T(0)) return false;
    // (x == 0 written as !(x < 0) after x > 0 failed: exact comparisons without ==)
    return x > T(0) || (!(x < T(0)) && (y > T(0) || (!(y < T(0)) && z >= T(0))));
}
template <class T> GYRO_HD constexpr T packed_floor_of(T x) noexcept { // |x| < 2³¹ here
    const auto i = static_cast<long long>(x);
    return static_cast<T>(static_cast<T>(i) > x ? i - 1 : i);
}
} // namespace detail

// ---- smallest three -----------------------------------------------------------------------------
/// The unsigned integer type of a smallest-three code: uint32_t for 32 bits, uint64_t for 48 and 64.
template <int Bits>
using smallest_three_code = std::conditional_t<(Bits <= 32), std::uint32_t, std::uint64_t>;

/// The layout of a smallest-three code: 2 bits for the index of the dropped (largest) component
/// (0 = x, 1 = y, 2 = z, 3 = w), then the other three components in x, y, z, w order, each as an
/// unsigned integer of `bits_per_component` bits: n ∈ [0, 2M] stands for (n − M)·Δ with
/// M = 2^(bits−1) − 1 and Δ = 1/(√2·M), an odd number of levels so that 0 and ±1/√2 are exact;
/// n = 2^bits − 1 in every field is the NaN code. Spare bits (48: 1, 64: 2) are 0.
template <int Bits> struct smallest_three_layout {
    static_assert(Bits == 32 || Bits == 48 || Bits == 64, "smallest-three is 32, 48 or 64 bits");
    static constexpr int bits_per_component = Bits == 32 ? 10 : Bits == 48 ? 15 : 20;
    static constexpr std::uint32_t max_level = (1u << (bits_per_component - 1)) - 1; // M
    static constexpr std::uint32_t field_mask = (1u << bits_per_component) - 1;
    static constexpr smallest_three_code<Bits> nan_code =
        (smallest_three_code<Bits>(field_mask) << (2 * bits_per_component)) |
        (smallest_three_code<Bits>(field_mask) << bits_per_component) | field_mask;
    /// The worst rotation distance (radians) its tests assert: 2Δ, Δ = 1/(√2·M) — the ideal bound
    /// of this grid: where the reconstruction of the dropped component stretches the grid most
    /// (a component at ±1/√2, or all four at ½) its covering radius is Δ in ‖q − q'‖, 2Δ in angle
    /// (docs/packed.md). A float result adds its own rounding (a few ε) on top.
    static constexpr double asserted_bound = 2.0 * 0.70710678118654752440 / double(max_level);
};

namespace detail {
template <int Bits, class W> GYRO_HD constexpr W smallest_three_step() noexcept { // Δ
    return W(0.707106781186547524400844362104849039L) / W(smallest_three_layout<Bits>::max_level);
}
/// The decoded rotation of a code, the dropped component ≥ 0 (not yet canonical), in T.
template <int Bits, class T>
GYRO_HD GYRO_CONSTEXPR_MATH quat<T> decode_smallest_three(smallest_three_code<Bits> code) noexcept {
    using L = smallest_three_layout<Bits>;
    using W = wider_t<T>;
    const int index = static_cast<int>((code >> (3 * L::bits_per_component)) & 3u);
    const auto field = [code](int f) {
        return static_cast<std::uint32_t>((code >> (f * L::bits_per_component)) & L::field_mask);
    };
    const std::uint32_t na = field(2), nb = field(1), nc = field(0);
    if (na == L::field_mask || nb == L::field_mask || nc == L::field_mask)
        return packed_nan_quat<T>();
    const W step = smallest_three_step<Bits, W>(), m = W(L::max_level);
    W a = (W(na) - m) * step, b = (W(nb) - m) * step, c = (W(nc) - m) * step;
    const W sum = a * a + b * b + c * c, rest = W(1) - sum;
    if (rest < W(0)) { // a code no packer produces (Σ > 1): the nearest unit quaternion
        const W inv = W(1) / detail::sqrt(sum);
        a *= inv, b *= inv, c *= inv;
    }
    const W d = detail::sqrt(rest > W(0) ? rest : W(0));
    // The stored fields are the other components in x, y, z, w order: place d at `index`.
    const W x = index == 0 ? d : a,
            y = index == 0   ? a
                : index == 1 ? d
                             : b,
            z = index <= 1   ? b
                : index == 2 ? d
                             : c,
            w = index == 3 ? d : c;
    return quat<T>::from_wxyz(static_cast<T>(w), static_cast<T>(x), static_cast<T>(y),
                              static_cast<T>(z));
}
/// False when the code (fields lo + corner bits, dropped component `chart`) decodes to a point whose
/// dropped component is itself a grid value — the point then has one code in several cells
/// (a² + b² + c² + d² = 2M², e.g. 510² + 30² + 11² = 511²), and only the cell of its largest
/// component (first of x, y, z, w on ties) is used, so that codes stay stable. Exact, in integers.
template <int Bits>
GYRO_HD constexpr bool preferred_cell_of_grid_point(const long lo[3], int corner,
                                                    int chart) noexcept {
    using L = smallest_three_layout<Bits>;
    const long long m = static_cast<long long>(L::max_level);
    long long n[4] = {0, 0, 0, 0}, sum = 0;
    int f = 0;
    for (int i = 0; i < 4; ++i) {
        if (i == chart) continue;
        n[i] = lo[f] + ((corner >> f) & 1) - m;
        sum += n[i] * n[i];
        ++f;
    }
    const long long rest = 2 * m * m - sum;
    if (rest < 0) return true;
    long long r = static_cast<long long>(detail::sqrt(static_cast<double>(rest)));
    while (r > 0 && r * r > rest)
        --r;
    while ((r + 1) * (r + 1) <= rest)
        ++r;
    if (r * r != rest) return true; // not a grid point: one code only
    n[chart] = r;
    int best = 0;
    for (int i = 1; i < 4; ++i)
        if ((n[i] < 0 ? -n[i] : n[i]) > (n[best] < 0 ? -n[best] : n[best])) best = i;
    return best == chart;
}

/// The index of the largest |component| (first of x, y, z, w on ties).
template <class T> GYRO_HD constexpr int packed_largest_component(quat<T> q) noexcept {
    int best = 0;
    T m = q.x < T(0) ? -q.x : q.x;
    for (int i = 1; i < 4; ++i) {
        const T c = packed_component_of(q, i), a = c < T(0) ? -c : c;
        if (a > m) {
            m = a;
            best = i;
        }
    }
    return best;
}
} // namespace detail

namespace detail {
/// The careful search that pack_smallest_three() falls back to (and that its tests compare the
/// fast path with): in the cell of the largest component and of every component within 16Δ of it,
/// the 2³ grid neighbours of q; the one whose decoded rotation is nearest to q among those that
/// decode into their own cell (the decoded dropped component within 8Δ of the decoded largest, and
/// a grid point with codes in two cells coded only in the cell of its largest component). Nearest
/// corner first; a corner whose three stored components alone are already farther than the best
/// so far (by more than the rounding of a decode) is skipped.
template <int Bits, class T>
GYRO_HD GYRO_CONSTEXPR_MATH smallest_three_code<Bits>
pack_smallest_three_reference(quat<T> q) noexcept {
    using L = smallest_three_layout<Bits>;
    using C = smallest_three_code<Bits>;
    using W = detail::wider_t<T>;
    const quat<W> u = detail::packed_unit_in<W>(q);
    if (!detail::packed_finite_unit(u)) return L::nan_code;
    const W step = detail::smallest_three_step<Bits, W>();
    const int top = detail::packed_largest_component(u);
    const W top_abs = detail::abs(detail::packed_component_of(u, top));
    C best_code = L::nan_code;
    W best = std::numeric_limits<W>::infinity(), best_root = best;
    for (int chart = 0; chart < 4; ++chart) {
        // Near a tie the nearest code may sit in the cell of another component: search every
        // component within 16Δ of the largest.
        const W v = detail::packed_component_of(u, chart);
        if (chart != top && detail::abs(v) < top_abs - W(16) * step) continue;
        const W s = v < W(0) ? W(-1) : W(1);
        const quat<W> target = quat<W>::from_wxyz(s * u.w, s * u.x, s * u.y, s * u.z);
        long lo[3] = {0, 0, 0};
        W t[3] = {W(0), W(0), W(0)};
        int k = 0, nearest = 0;
        for (int i = 0; i < 4; ++i) {
            if (i == chart) continue;
            t[k] = detail::packed_component_of(target, i);
            const W f = detail::packed_floor_of(t[k] / step);
            if (t[k] / step - f >= W(0.5)) nearest |= 1 << k;
            lo[k++] = static_cast<long>(f) + static_cast<long>(L::max_level);
        }
        // The nearest corner first; a corner whose three stored components alone are already
        // farther than the best so far (by more than the rounding of a decode) cannot win.
        for (int step_no = 0; step_no < 8; ++step_no) {
            const int corner = step_no ^ nearest;
            C code = C(chart) << (3 * L::bits_per_component);
            bool inside = true;
            W partial = 0;
            for (int f = 0; f < 3; ++f) {
                const long n = lo[f] + ((corner >> f) & 1);
                if (n < 0 || n > 2 * static_cast<long>(L::max_level)) inside = false;
                code |= C(static_cast<std::uint32_t>(n < 0 ? 0 : n) & L::field_mask)
                        << ((2 - f) * L::bits_per_component);
                const W e = t[f] - W(n - static_cast<long>(L::max_level)) * step;
                partial += e * e;
            }
            if (!inside) continue;
            if (best_root < std::numeric_limits<W>::infinity()) {
                const W reach = best_root + W(4) * W(epsilon<T>());
                if (partial > reach * reach) continue;
            }
            const quat<W> d = detail::cast_to<W>(detail::decode_smallest_three<Bits, T>(code));
            const W dropped = detail::abs(detail::packed_component_of(d, chart));
            const W largest =
                detail::abs(detail::packed_component_of(d, detail::packed_largest_component(d)));
            // Admissible: the dropped component of the decoded rotation is within 8Δ of its
            // largest, so that packing the decoded rotation searches this cell again.
            if (dropped < largest - W(8) * step) continue;
            // A point with codes in two cells (tested exactly, in integers, only where the dropped
            // component is not clearly the largest) is coded in one of them.
            if (!(dropped > largest * (W(1) + W(0x1p-30))) &&
                !detail::preferred_cell_of_grid_point<Bits>(lo, corner, chart))
                continue;
            const W e = detail::packed_squared_distance(target, d);
            if (e < best) {
                best = e;
                best_root = detail::sqrt(e);
                best_code = code;
            }
        }
    }
    return best_code;
}

/// pack_smallest_three()'s rare case, out of line: the reference search.
template <int Bits, class T>
GYRO_HD GYRO_COLD GYRO_CONSTEXPR_MATH smallest_three_code<Bits>
pack_smallest_three_rare(quat<T> q) noexcept {
    return pack_smallest_three_reference<Bits>(q);
}
} // namespace detail

/// The smallest-three code of the rotation q (Bits = 32, 48 or 64; layout in
/// smallest_three_layout). q and −q give the same code; a non-unit q codes q/‖q‖; NaN, ±∞ or zero
/// give smallest_three_layout<Bits>::nan_code. The code is chosen among the 2³ grid neighbours of
/// q in the cell of its largest component (and of any component within 16Δ of it): the one whose
/// decoded rotation is nearest to q, among those that decode into their own cell. So
/// pack(unpack(b)) == b for every code pack produces, and the worst rotation distance of
/// unpack(pack(q)) from q is within asserted_bound = 2Δ (tested over random sweeps and
/// the hard cases: all components equal, two equal, near ties, half turns).
///
/// Algorithm: when every other component is more than 16Δ below the largest (almost every
/// rotation), only the largest component's cell is searched, and every one of its corners is in
/// range and decodes into its own cell (the stored components move by at most Δ each and the
/// rebuilt one by at most about 3Δ, far less than the 16Δ gap), so the rules that keep codes stable
/// hold by themselves. The corners of that one cell are ranked inline with the reference's own
/// arithmetic and order, the candidate values of each field computed once; a corner is skipped
/// only where it provably loses (a test without a square root, no looser than the reference's),
/// so the code is bit for bit that of detail::pack_smallest_three_reference. Only a near tie
/// between the largest components (rare) takes the out-of-line reference search of every
/// candidate cell.
template <int Bits, class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH smallest_three_code<Bits>
pack_smallest_three(quat<T> q) noexcept {
    using L = smallest_three_layout<Bits>;
    using C = smallest_three_code<Bits>;
    using W = detail::wider_t<T>;
    // u = normalize(q) in W, its usual branch spelled out on scalars (the same operations: the
    // same bits); a norm outside normalize's safe range (zero, NaN, ±∞, tiny, huge) takes the
    // reference, which normalizes with rescaling or gives the NaN code.
    const W qw = W(q.w), qx = W(q.x), qy = W(q.y), qz = W(q.z);
    const W s2 = (qw * qw + qx * qx) + (qy * qy + qz * qz); // as dot()
    if (!detail::is_safe_square_sum(s2)) return detail::pack_smallest_three_rare<Bits>(q);
    const W norm = detail::sqrt(s2);
    // (scalars throughout, no array of the four components: a compiler packed such arrays into
    // wide vectors through memory, a stall longer than the work; docs/packed.md)
    const W ux = qx / norm, uy = qy / norm, uz = qz / norm, uw = qw / norm;
    const W step = detail::smallest_three_step<Bits, W>();
    // The largest |component| (first of x, y, z, w on ties) and the second largest, no branches.
    const W a0 = detail::abs(ux), a1 = detail::abs(uy), a2 = detail::abs(uz), a3 = detail::abs(uw);
    const bool up1 = a1 > a0, up3 = a3 > a2;
    const W m01 = up1 ? a1 : a0, l01 = up1 ? a0 : a1, m23 = up3 ? a3 : a2, l23 = up3 ? a2 : a3;
    const bool hi = m23 > m01;
    const int top = hi ? (up3 ? 3 : 2) : (up1 ? 1 : 0);
    const W top_abs = hi ? m23 : m01, other_max = hi ? m01 : m23, other_low = hi ? l23 : l01;
    const W second = other_max > other_low ? other_max : other_low;
    // The rare case: another component within 16Δ of the largest (the reference searches its cell).
    if (!(second < top_abs - W(16) * step)) return detail::pack_smallest_three_rare<Bits>(q);
    const W top_value = hi ? (up3 ? uw : uz) : (up1 ? uy : ux);
    const W s = top_value < W(0) ? W(-1) : W(1);
    const W tx = s * ux, ty = s * uy, tz = s * uz, tw = s * uw; // the target
    const W tt = s * top_value;
    const long m = static_cast<long>(L::max_level);
    // The stored components: the other three in x, y, z, w order.
    const W t[3] = {top == 0 ? ty : tx, top <= 1 ? tz : ty, top <= 2 ? tw : tz};
    W err[3][2] = {}, val[3][2] = {}, sd[3][2] = {};
    long lo[3] = {0, 0, 0};
    int nearest = 0;
    for (int k = 0; k < 3; ++k) {
        const W f = detail::packed_floor_of(t[k] / step);
        if (t[k] / step - f >= W(0.5)) nearest |= 1 << k;
        lo[k] = static_cast<long>(f) + m;
        for (int b = 0; b < 2; ++b) {
            const long n = lo[k] + b;
            err[k][b] = t[k] - W(n - m) * step;          // as the reference's partial distance
            val[k][b] = (W(n) - W(L::max_level)) * step; // as decode_smallest_three
            // target − decoded, rounded to T as decode rounds it. (+ 0: one compiler vectorized
            // such a pair of roundings to T and the widenings back to W, then dropped both — a
            // code other than the reference's; the exact addition keeps the rounding, see
            // docs/packed.md)
            const T r = static_cast<T>(val[k][b]) + T(0);
            sd[k][b] = t[k] - W(r);
        }
    }
    // (in range by the 16Δ gap: |t| < 1/√2 − 8Δ; checked anyway, it costs nothing)
    for (int k = 0; k < 3; ++k)
        if (lo[k] < 0 || lo[k] + 1 > 2 * m) return detail::pack_smallest_three_rare<Bits>(q);
    const C base = (C(top) << (3 * L::bits_per_component)) |
                   (C(static_cast<std::uint32_t>(lo[0])) << (2 * L::bits_per_component)) |
                   (C(static_cast<std::uint32_t>(lo[1])) << L::bits_per_component) |
                   C(static_cast<std::uint32_t>(lo[2]));
    // Corners nearest first, as the reference. A corner is skipped where its stored components
    // alone are already farther than the best so far by more than the rounding to T can undo:
    // √partial > √best + ε_T, tested without a square root as partial > best + 2ε_T·4Δ + ε_T²
    // (√best ≤ 4Δ for the nearest corner). That skips no corner the reference would take, so the
    // first nearest corner is the reference's.
    const W slack = W(8) * W(epsilon<T>()) * step + W(epsilon<T>()) * W(epsilon<T>());
    C best_code = L::nan_code;
    W best = std::numeric_limits<W>::infinity();
    for (int step_no = 0; step_no < 8; ++step_no) {
        const int corner = step_no ^ nearest;
        const int b0 = corner & 1, b1 = (corner >> 1) & 1, b2 = (corner >> 2) & 1;
        W partial = 0;
        partial += err[0][b0] * err[0][b0];
        partial += err[1][b1] * err[1][b1];
        partial += err[2][b2] * err[2][b2];
        if (partial > best + slack) continue;
        const W a = val[0][b0], b = val[1][b1], cc = val[2][b2];
        const W sum = a * a + b * b + cc * cc, rest = W(1) - sum;
        if (rest < W(0)) return detail::pack_smallest_three_rare<Bits>(q); // (Σ ≤ 3/4 here)
        const T rd = static_cast<T>(detail::sqrt(rest > W(0) ? rest : W(0)));
        // target − decoded in x, y, z, w, as scalars (no array: a vector load of scalar stores
        // stalls)
        const W dt = tt - W(rd), f0 = sd[0][b0], f1 = sd[1][b1], f2 = sd[2][b2];
        const W dx = top == 0 ? dt : f0,
                dy = top == 1   ? dt
                     : top == 0 ? f0
                                : f1,
                dz = top == 2  ? dt
                     : top < 2 ? f1
                               : f2,
                dw = top == 3 ? dt : f2;
        const W e = dw * dw + dx * dx + dy * dy + dz * dz; // as packed_squared_distance
        if (e < best) {
            best = e;
            best_code = base + ((C(b0) << (2 * L::bits_per_component)) |
                                (C(b1) << L::bits_per_component) | C(b2));
        }
    }
    return best_code;
}

/// The canonical unit quaternion of a smallest-three code (w ≥ 0): the three stored components and
/// the dropped one as √(1 − Σ), evaluated in the wider type and rounded once (unit within 1ε).
/// The NaN code, and any code with a field of all ones, gives NaN in every component; spare bits
/// are ignored.
template <int Bits, class T = float>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH quat<T>
unpack_smallest_three(smallest_three_code<Bits> bits) noexcept {
    return detail::canonical(detail::decode_smallest_three<Bits, T>(bits));
}

// ---- drop w: three 16-bit snorms ------------------------------------------------------------------
/// The worst rotation distance (radians) that the tests of pack_drop_w assert. The error grows as
/// w → 0, where √(1 − x² − y² − z²) amplifies the rounding of x, y, z (docs/packed.md).
inline constexpr double drop_w_asserted_bound = 1.6e-2;

namespace detail {
template <class T>
GYRO_HD GYRO_CONSTEXPR_MATH quat<T> decode_drop_w(const std::array<std::int16_t, 3>& s) noexcept {
    using W = wider_t<T>;
    if (s[0] == -32768 || s[1] == -32768 || s[2] == -32768) return packed_nan_quat<T>();
    const W x = W(s[0]) / W(32767), y = W(s[1]) / W(32767), z = W(s[2]) / W(32767);
    const W rest = W(1) - (x * x + y * y + z * z);
    const W w = detail::sqrt(rest > W(0) ? rest : W(0));
    return quat<T>::from_wxyz(static_cast<T>(w), static_cast<T>(x), static_cast<T>(y),
                              static_cast<T>(z));
}
} // namespace detail

namespace detail {
/// pack_drop_w()'s former search, kept as the reference its tests compare with: the 8 grid
/// neighbours of (x, y, z), nearest corner first, each decoded and compared with q.
template <class T>
GYRO_HD GYRO_CONSTEXPR_MATH std::array<std::int16_t, 3> pack_drop_w_reference(quat<T> q) noexcept {
    using W = detail::wider_t<T>;
    quat<W> u = detail::packed_unit_in<W>(q);
    if (!detail::packed_finite_unit(u)) return {-32768, -32768, -32768};
    u = detail::canonical(u);
    const W v[3] = {u.x, u.y, u.z};
    long lo[3] = {0, 0, 0};
    int nearest = 0;
    for (int i = 0; i < 3; ++i) {
        const W f = detail::packed_floor_of(v[i] * W(32767));
        if (v[i] * W(32767) - f >= W(0.5)) nearest |= 1 << i;
        lo[i] = static_cast<long>(f);
    }
    std::array<std::int16_t, 3> best_code{0, 0, 0};
    W best = std::numeric_limits<W>::infinity(), best_root = best;
    // The nearest corner first; one whose x, y, z alone are farther than the best so far (by more
    // than the rounding of a decode) cannot win.
    for (int step_no = 0; step_no < 8; ++step_no) {
        const int corner = step_no ^ nearest;
        long n[3];
        long long sum = 0;
        bool inside = true;
        W partial = 0;
        for (int i = 0; i < 3; ++i) {
            n[i] = lo[i] + ((corner >> i) & 1);
            if (n[i] < -32767 || n[i] > 32767) inside = false;
            sum += static_cast<long long>(n[i]) * n[i];
            const W e = v[i] - W(n[i]) / W(32767);
            partial += e * e;
        }
        if (!inside || sum > 32767LL * 32767LL) continue;
        if (best_root < std::numeric_limits<W>::infinity()) {
            const W reach = best_root + W(4) * W(epsilon<T>());
            if (partial > reach * reach) continue;
        }
        if (sum == 32767LL * 32767LL && !detail::packed_stored_canonical(0L, n[0], n[1], n[2]))
            continue;
        const std::array<std::int16_t, 3> code{static_cast<std::int16_t>(n[0]),
                                               static_cast<std::int16_t>(n[1]),
                                               static_cast<std::int16_t>(n[2])};
        const W e =
            detail::packed_squared_distance(u, detail::cast_to<W>(detail::decode_drop_w<T>(code)));
        if (e < best) {
            best = e;
            best_root = detail::sqrt(e);
            best_code = code;
        }
    }
    return best_code;
}

} // namespace detail

/// "Drop w": the canonical q (w ≥ 0) as x, y, z in 16-bit snorm (n/32767, n ∈ [−32767, 32767]);
/// w is rebuilt as √(1 − x² − y² − z²). q and −q give the same code, a non-unit q codes q/‖q‖;
/// NaN, ±∞ or zero give {−32768, −32768, −32768}. The code is the grid neighbour of (x, y, z)
/// whose decoded rotation is nearest to q among those with x² + y² + z² ≤ 1 in the code's own
/// integers (so pack(unpack(b)) == b). Worst rotation distance: drop_w_asserted_bound, reached near
/// half turns (w ≈ 0); far better elsewhere (docs/packed.md has the error by angle).
///
/// Algorithm: the two candidate values n/32767 of each component are computed once, and the 8
/// corners are ranked with exactly the reference's arithmetic (same decoded values, same distance,
/// same order); a corner is skipped only where it provably loses (a test without a square root, no
/// looser than the reference's), so the code is bit for bit that of
/// detail::pack_drop_w_reference.
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH std::array<std::int16_t, 3>
pack_drop_w(quat<T> q) noexcept {
    using W = detail::wider_t<T>;
    quat<W> u = detail::packed_unit_in<W>(q);
    if (!detail::packed_finite_unit(u)) return {-32768, -32768, -32768};
    u = detail::canonical(u);
    const W v[3] = {u.x, u.y, u.z};
    long lo[3] = {0, 0, 0};
    W err[3][2] = {}, val[3][2] = {}; // per component: v − n/32767 and n/32767 (rounded to T)
    int nearest = 0;
    for (int i = 0; i < 3; ++i) {
        const W f = detail::packed_floor_of(v[i] * W(32767));
        if (v[i] * W(32767) - f >= W(0.5)) nearest |= 1 << i;
        lo[i] = static_cast<long>(f);
        for (int b = 0; b < 2; ++b) {
            const W x = W(lo[i] + b) / W(32767);
            err[i][b] = v[i] - x;
            val[i][b] = x;
        }
    }
    // Corners nearest first, as the reference. A corner is skipped where its x, y, z alone are
    // already farther than the best so far by more than the rounding to T can undo (δ = ε_T):
    // √partial > √best + δ, tested without a square root as partial > best + δ·(s·best + 1/s)
    // + δ² with s = 32767 (2√best ≤ s·best + 1/s for every best). That skips no corner the
    // reference would take, so the first nearest corner is the reference's.
    const W delta = W(epsilon<T>());
    std::array<std::int16_t, 3> best_code{0, 0, 0};
    W best = std::numeric_limits<W>::infinity();
    for (int step_no = 0; step_no < 8; ++step_no) {
        const int corner = step_no ^ nearest;
        const int b0 = corner & 1, b1 = (corner >> 1) & 1, b2 = (corner >> 2) & 1;
        const long n0 = lo[0] + b0, n1 = lo[1] + b1, n2 = lo[2] + b2;
        if (n0 < -32767 || n0 > 32767 || n1 < -32767 || n1 > 32767 || n2 < -32767 || n2 > 32767)
            continue;
        const long long sum = static_cast<long long>(n0) * n0 + static_cast<long long>(n1) * n1 +
                              static_cast<long long>(n2) * n2;
        if (sum > 32767LL * 32767LL) continue;
        W partial = 0;
        partial += err[0][b0] * err[0][b0];
        partial += err[1][b1] * err[1][b1];
        partial += err[2][b2] * err[2][b2];
        if (partial > best + delta * (W(32767) * best + W(1) / W(32767)) + delta * delta) continue;
        if (sum == 32767LL * 32767LL && !detail::packed_stored_canonical(0L, n0, n1, n2)) continue;
        const W x = val[0][b0], y = val[1][b1], z = val[2][b2];
        const W rest = W(1) - (x * x + y * y + z * z);
        const W w = detail::sqrt(rest > W(0) ? rest : W(0));
        // (+ T(0): keeps each rounding to T, see smallest-three)
        const T tw = static_cast<T>(w) + T(0), tx = static_cast<T>(x) + T(0),
                ty = static_cast<T>(y) + T(0), tz = static_cast<T>(z) + T(0);
        const W e =
            detail::packed_squared_distance(u, quat<W>::from_wxyz(W(tw), W(tx), W(ty), W(tz)));
        if (e < best) {
            best = e;
            best_code = {static_cast<std::int16_t>(n0), static_cast<std::int16_t>(n1),
                         static_cast<std::int16_t>(n2)};
        }
    }
    return best_code;
}

/// The canonical unit quaternion of a drop-w code: w = √(1 − x² − y² − z²) ≥ 0 in the wider type,
/// rounded once (canonical also at w = 0). −32768 in any component gives NaN in every component.
template <class T = float>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH quat<T>
unpack_drop_w(const std::array<std::int16_t, 3>& bits) noexcept {
    return detail::canonical(detail::decode_drop_w<T>(bits));
}

// ---- half-precision components ------------------------------------------------------------------
/// The worst rotation distance (radians) that the tests of pack_half assert: 2⁻¹⁰
/// (binary16 keeps 11 significant bits; docs/packed.md).
inline constexpr double half_asserted_bound = 0x1p-10;

namespace detail {
template <class T> inline quat<T> decode_half(const std::array<std::uint16_t, 4>& h) noexcept {
    using W = wider_t<T>;
    const quat<W> r = quat<W>::from_xyzw(W(half_to_float(h[0])), W(half_to_float(h[1])),
                                         W(half_to_float(h[2])), W(half_to_float(h[3])));
    const quat<W> u = normalize(r);
    return quat<T>::from_wxyz(static_cast<T>(u.w), static_cast<T>(u.x), static_cast<T>(u.y),
                              static_cast<T>(u.z));
}
/// The binary16 neighbours of x: the rounded value and the next half toward x's other side.
template <class W> inline void packed_half_neighbours(W x, std::uint16_t out[2]) noexcept {
    const std::uint16_t r = packed_to_half(x);
    const W rv = W(half_to_float(r));
    // Step one code away from zero or toward it (sign-magnitude order), to the other side of x.
    const bool up_in_magnitude = (x < W(0) ? -x : x) > (rv < W(0) ? -rv : rv);
    const unsigned mag = r & 0x7fffu, sign = r & 0x8000u;
    unsigned other = mag;
    if (up_in_magnitude && mag < 0x7bffu) other = mag + 1;
    if (!up_in_magnitude && mag > 0) other = mag - 1;
    out[0] = r;
    out[1] = static_cast<std::uint16_t>(sign | other);
}
} // namespace detail

namespace detail {
/// pack_half()'s careful search, its fallback and the reference its tests compare with: all 16
/// combinations of the two binary16 neighbours of each component, each normalized and compared
/// with q, in corner order, a near tie (distances within 2⁻⁶⁰) decided by the norm nearer to 1.
template <class T> inline std::array<std::uint16_t, 4> pack_half_reference(quat<T> q) noexcept {
    using W = detail::wider_t<T>;
    quat<W> u = detail::packed_unit_in<W>(q);
    if (!detail::packed_finite_unit(u)) return {0x7e00, 0x7e00, 0x7e00, 0x7e00};
    u = detail::canonical(u);
    const W v[4] = {u.x, u.y, u.z, u.w};
    std::uint16_t nb[4][2];
    for (int i = 0; i < 4; ++i)
        detail::packed_half_neighbours(v[i], nb[i]);
    std::array<std::uint16_t, 4> best_code{nb[0][0], nb[1][0], nb[2][0], nb[3][0]};
    W best = std::numeric_limits<W>::infinity(), best_off = best;
    for (int corner = 0; corner < 16; ++corner) {
        const std::array<std::uint16_t, 4> code{nb[0][corner & 1], nb[1][(corner >> 1) & 1],
                                                nb[2][(corner >> 2) & 1], nb[3][(corner >> 3) & 1]};
        W h[4], n2 = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            h[i] = W(half_to_float(code[i]));
            n2 += h[i] * h[i];
        }
        if (!(n2 > W(0)) || !detail::packed_stored_canonical(h[3], h[0], h[1], h[2])) continue;
        const W inv = W(1) / detail::sqrt(n2);
        // Admissible: normalizing moves every component by less than 3/4 of its ulp, so the
        // rounded neighbours of unpack(code) include code itself.
        bool stable = true;
        for (std::size_t i = 0; i < 4 && stable; ++i) {
            const W a = h[i] < W(0) ? -h[i] : h[i];
            if (!(a > W(0))) continue; // a zero component does not move
            const unsigned m = code[i] & 0x7fffu;
            const W moved = a * inv - a;
            // The ulp on the side it moves to (below a power of two it is half as large).
            const W ulp = moved >= W(0) ? W(half_to_float(static_cast<std::uint16_t>(m + 1))) - a
                                        : a - W(half_to_float(static_cast<std::uint16_t>(m - 1)));
            stable = (moved < W(0) ? -moved : moved) < W(0.75) * ulp;
        }
        if (!stable) continue;
        const quat<W> d = quat<W>::from_xyzw(h[0] * inv, h[1] * inv, h[2] * inv, h[3] * inv);
        const W e = detail::packed_squared_distance(u, d);
        // Two codes can be exactly proportional (all four mantissas equal, one step apart): the same
        // rotation. Their distances then differ only by rounding, so a near tie is decided by a
        // property of the code alone, the norm nearer to 1, which packing unpack(code) repeats.
        const W far = W(0x1p-60), off = detail::abs(n2 - W(1));
        if (e < best - far || (e <= best + far && off < best_off)) {
            best = e;
            best_off = off;
            best_code = code;
        }
    }
    return best_code;
}

/// pack_half()'s rare case, out of line.
template <class T> GYRO_COLD std::array<std::uint16_t, 4> pack_half_rare(quat<T> q) noexcept {
    return pack_half_reference(q);
}
} // namespace detail

/// The canonical q (w ≥ 0) as four IEEE binary16 values in storage order x, y, z, w. q and −q give
/// the same code, a non-unit q codes q/‖q‖, NaN, ±∞ or zero give four quiet NaNs (0x7e00). The
/// code is the pair of binary16 neighbours per component (16 candidates) whose normalized rotation
/// is nearest to q, among those whose own normalization moves no component by an ulp or more (so
/// pack(unpack(b)) == b). Worst rotation distance: half_asserted_bound.
///
/// Algorithm: of two unit candidates d = h/‖h‖, the nearer to u has the larger h·u/‖h‖, so the
/// 16 combinations are ranked by (h·u)²/‖h‖² without a square root or a normalization, and the
/// best and the runner-up are found without branches. The best is the code when the reference
/// would admit it (canonical, and the stability test on its own norm, the reference's
/// arithmetic) and the runner-up scores more than 2⁻⁴⁰ below it (far beyond the rounding of
/// either ranking); otherwise (rare) the out-of-line search decides. So the code is bit for bit
/// that of detail::pack_half_reference.
template <class T> [[nodiscard]] inline std::array<std::uint16_t, 4> pack_half(quat<T> q) noexcept {
    using W = detail::wider_t<T>;
    quat<W> u = detail::packed_unit_in<W>(q);
    if (!detail::packed_finite_unit(u)) return {0x7e00, 0x7e00, 0x7e00, 0x7e00};
    u = detail::canonical(u);
    const W v[4] = {u.x, u.y, u.z, u.w};
    std::uint16_t nb[4][2];
    W hv[4][2];
    for (int i = 0; i < 4; ++i) {
        detail::packed_half_neighbours(v[i], nb[i]);
        hv[i][0] = W(half_to_float(nb[i][0]));
        hv[i][1] = W(half_to_float(nb[i][1]));
    }
    // Rank: g = h·u and n2 = ‖h‖² (summed as the reference sums it) per corner.
    W g[16], n2[16];
    for (int corner = 0; corner < 16; ++corner) {
        const W h[4] = {hv[0][corner & 1], hv[1][(corner >> 1) & 1], hv[2][(corner >> 2) & 1],
                        hv[3][(corner >> 3) & 1]};
        W n = 0;
        for (int i = 0; i < 4; ++i)
            n += h[i] * h[i];
        g[corner] = h[0] * v[0] + h[1] * v[1] + h[2] * v[2] + h[3] * v[3];
        n2[corner] = n;
    }
    W score[16];
    for (int corner = 0; corner < 16; ++corner)
        score[corner] = g[corner] * g[corner] / n2[corner]; // n2 > 0: the rounded code is non-zero
    // Walk the ranking from the top (the maximum of what is left, first on ties, found without
    // branches): a candidate the reference would not admit (not canonical, or not stable under
    // its own normalization: the reference's test and arithmetic) is skipped, as the reference
    // skips it; the first admitted one is the code if the next in the ranking scores more than
    // 2⁻⁴⁰ below it. A near tie, or more than four skips (rare), goes to the reference search.
    unsigned left = 0xffffu;
    const auto take_best = [&score, &left]() {
        int pick = 0;
        W top = -std::numeric_limits<W>::infinity();
        for (int corner = 0; corner < 16; ++corner) {
            const bool better = ((left >> corner) & 1u) != 0 && score[corner] > top;
            top = better ? score[corner] : top;
            pick = better ? corner : pick;
        }
        left &= ~(1u << pick);
        return pick;
    };
    // The usual case: the best and the runner-up, by two maximum trees over the scores (first on
    // ties). In double the last 4 bits of each (positive) score carry 15 − corner, so the maximum
    // carries its own index: a change of 16 ulp at most, far inside the 2⁻⁴⁰ that is required
    // between the two (the exact scores are compared for that).
    int first = 0, second = 0;
    if constexpr (std::is_same_v<W, double>) {
        double key[16];
        for (int corner = 0; corner < 16; ++corner) {
            std::uint64_t bits = 0;
            std::memcpy(&bits, &score[corner], sizeof bits);
            bits = (bits & ~std::uint64_t(15)) | static_cast<std::uint64_t>(15 - corner);
            std::memcpy(&key[corner], &bits, sizeof bits);
        }
        const auto top_of = [](const double(&k)[16]) {
            double m8[8], m4[4];
            for (int i = 0; i < 8; ++i)
                m8[i] = k[i] > k[i + 8] ? k[i] : k[i + 8];
            for (int i = 0; i < 4; ++i)
                m4[i] = m8[i] > m8[i + 4] ? m8[i] : m8[i + 4];
            const double m2a = m4[0] > m4[2] ? m4[0] : m4[2], m2b = m4[1] > m4[3] ? m4[1] : m4[3];
            const double m = m2a > m2b ? m2a : m2b;
            std::uint64_t bits = 0;
            std::memcpy(&bits, &m, sizeof bits);
            return 15 - static_cast<int>(bits & 15u);
        };
        first = top_of(key);
        key[first] = -1.0;
        second = top_of(key);
    } else {
        first = 0;
        second = 1;
        if (score[1] > score[0]) {
            first = 1;
            second = 0;
        }
        for (int corner = 2; corner < 16; ++corner) {
            const W sc = score[corner];
            if (sc > score[first]) {
                second = first;
                first = corner;
            } else if (sc > score[second]) {
                second = corner;
            }
        }
    }
    for (int tries = 0; tries < 4; ++tries) {
        int c = first;
        if (tries == 0) {
            left &= ~(1u << first);
        } else {
            c = take_best();
        }
        if (!(g[c] > W(0))) break;
        const std::array<std::uint16_t, 4> code{nb[0][c & 1], nb[1][(c >> 1) & 1],
                                                nb[2][(c >> 2) & 1], nb[3][(c >> 3) & 1]};
        const W h[4] = {hv[0][c & 1], hv[1][(c >> 1) & 1], hv[2][(c >> 2) & 1],
                        hv[3][(c >> 3) & 1]};
        if (!detail::packed_stored_canonical(h[3], h[0], h[1], h[2])) continue;
        const W inv = W(1) / detail::sqrt(n2[c]);
        bool stable = true;
        for (std::size_t i = 0; i < 4; ++i) {
            const W a = h[i] < W(0) ? -h[i] : h[i];
            const unsigned mag = code[i] & 0x7fffu;
            const W moved = a * inv - a;
            const W ulp = moved >= W(0) ? W(half_to_float(static_cast<std::uint16_t>(mag + 1))) - a
                                        : a - W(half_to_float(static_cast<std::uint16_t>(mag - 1)));
            stable &= !(a > W(0)) || (moved < W(0) ? -moved : moved) < W(0.75) * ulp;
        }
        if (!stable) continue;
        const int next = tries == 0 ? second : take_best();
        if (!(score[c] - score[next] > W(0x1p-40))) break;
        return code;
    }
    return detail::pack_half_rare(q);
}

/// The canonical unit quaternion of four binary16 components (storage order x, y, z, w): converted
/// exactly, normalized in the wider type, rounded once. Any NaN or ±∞ component, or all zero,
/// gives NaN in every component.
template <class T = float>
[[nodiscard]] inline quat<T> unpack_half(const std::array<std::uint16_t, 4>& bits) noexcept {
    return detail::canonical(detail::decode_half<T>(bits));
}

// ---- batch forms --------------------------------------------------------------------------------
// out[i] = the single-value function of in[i], bit for bit, for i < n (in and out must not
// overlap: a code and a quaternion are different types). Scalar loops: the packers branch on
// each rotation's cell and near ties, and their results must match the single-value ones exactly.
#if GYRO_HAS_SPAN
namespace detail {
[[nodiscard]] constexpr std::size_t packed_common_size(std::size_t a, std::size_t b) noexcept {
    return a < b ? a : b;
}
} // namespace detail
#endif

inline namespace GYRO_BATCH_ISA_NS { // see detail/batch_isa.hpp

/// pack_smallest_three<Bits>(in[i]) for i < n.
/// (64 bits, float, x86 without fused multiply-adds: the fast path two rotations per step in
/// SSE2, detail/packed_x86.hpp, the rare cases through the single-value function. At 32 and 48
/// bits the kernel did not beat this loop, docs/packed.md.)
template <int Bits, class T>
inline void pack_smallest_three(const quat<T>* in, smallest_three_code<Bits>* out,
                                std::size_t n) noexcept {
    std::size_t i = 0;
#if GYRO_PACKED_X86_UNPACK
    if constexpr (Bits == 64 && std::is_same_v<T, float> &&
                  sizeof(quat<float>) == 4 * sizeof(float)) {
        const double step = detail::smallest_three_step<Bits, double>();
        const std::size_t whole = n - n % 2;
        for (; i < whole; i += 2) {
            const int rare = detail::packed_simd::pack_smallest_three_2<Bits>(
                reinterpret_cast<const float*>(in + i), out + i,
                smallest_three_layout<Bits>::max_level, step, detail::safe_square_sum_min<double>(),
                detail::max_v<double>);
            if ((rare & 1) != 0) out[i] = gyro::pack_smallest_three<Bits>(in[i]);
            if ((rare & 2) != 0) out[i + 1] = gyro::pack_smallest_three<Bits>(in[i + 1]);
        }
    }
#endif
    for (; i < n; ++i)
        out[i] = gyro::pack_smallest_three<Bits>(in[i]);
}
/// unpack_smallest_three<Bits, T>(in[i]) for i < n.
/// (float, x86 without fused multiply-adds: four codes per step in SSE2, detail/packed_x86.hpp)
template <int Bits, class T>
inline void unpack_smallest_three(const smallest_three_code<Bits>* in, quat<T>* out,
                                  std::size_t n) noexcept {
    std::size_t i = 0;
#if GYRO_PACKED_X86_UNPACK
    if constexpr (std::is_same_v<T, float> && sizeof(quat<float>) == 4 * sizeof(float)) {
        const double step = detail::smallest_three_step<Bits, double>();
        const std::size_t whole = n - n % 4;
        for (; i < whole; i += 4)
            if (!detail::packed_simd::unpack_smallest_three_4<Bits>(
                    in + i, reinterpret_cast<float*>(out + i),
                    smallest_three_layout<Bits>::max_level, step))
                for (std::size_t k = i; k < i + 4; ++k) // a NaN code or a sum above 1
                    out[k] = gyro::unpack_smallest_three<Bits, T>(in[k]);
    }
#endif
    for (; i < n; ++i)
        out[i] = gyro::unpack_smallest_three<Bits, T>(in[i]);
}
/// pack_drop_w(in[i]) for i < n.
template <class T>
inline void pack_drop_w(const quat<T>* in, std::array<std::int16_t, 3>* out,
                        std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i)
        out[i] = gyro::pack_drop_w(in[i]);
}
/// unpack_drop_w<T>(in[i]) for i < n.
template <class T>
inline void unpack_drop_w(const std::array<std::int16_t, 3>* in, quat<T>* out,
                          std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i)
        out[i] = gyro::unpack_drop_w<T>(in[i]);
}
/// pack_half(in[i]) for i < n.
template <class T>
inline void pack_half(const quat<T>* in, std::array<std::uint16_t, 4>* out,
                      std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i)
        out[i] = gyro::pack_half(in[i]);
}
/// unpack_half<T>(in[i]) for i < n.
/// (float, x86 without fused multiply-adds: four codes per step in SSE2, detail/packed_x86.hpp)
template <class T>
inline void unpack_half(const std::array<std::uint16_t, 4>* in, quat<T>* out,
                        std::size_t n) noexcept {
    std::size_t i = 0;
#if GYRO_PACKED_X86_UNPACK
    if constexpr (std::is_same_v<T, float> && sizeof(quat<float>) == 4 * sizeof(float) &&
                  sizeof(std::array<std::uint16_t, 4>) == 8) {
        const std::size_t whole = n - n % 4;
        for (; i < whole; i += 4)
            if (!detail::packed_simd::unpack_half_4(reinterpret_cast<const std::uint16_t*>(in + i),
                                                    reinterpret_cast<float*>(out + i)))
                for (std::size_t k = i; k < i + 4; ++k) // ±∞, NaN or zero
                    out[k] = gyro::unpack_half<T>(in[k]);
    }
#endif
    for (; i < n; ++i)
        out[i] = gyro::unpack_half<T>(in[i]);
}

#if GYRO_HAS_SPAN
// std::span overloads (C++20): out must be as long as in (GYRO_ASSERT; without assertions only
// the common length is processed). T is deduced from the quaternion span.
template <int Bits, class T>
inline void pack_smallest_three(std::span<const quat<T>> in,
                                std::span<smallest_three_code<Bits>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(), "pack_smallest_three(in, out): spans of different sizes");
    pack_smallest_three<Bits>(in.data(), out.data(),
                              detail::packed_common_size(in.size(), out.size()));
}
template <int Bits, class T>
inline void unpack_smallest_three(std::span<const smallest_three_code<Bits>> in,
                                  std::span<quat<T>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(),
                "unpack_smallest_three(in, out): spans of different sizes");
    unpack_smallest_three<Bits, T>(in.data(), out.data(),
                                   detail::packed_common_size(in.size(), out.size()));
}
template <class T>
inline void pack_drop_w(std::span<const quat<T>> in,
                        std::span<std::array<std::int16_t, 3>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(), "pack_drop_w(in, out): spans of different sizes");
    pack_drop_w(in.data(), out.data(), detail::packed_common_size(in.size(), out.size()));
}
template <class T>
inline void unpack_drop_w(std::span<const std::array<std::int16_t, 3>> in,
                          std::span<quat<T>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(), "unpack_drop_w(in, out): spans of different sizes");
    unpack_drop_w<T>(in.data(), out.data(), detail::packed_common_size(in.size(), out.size()));
}
template <class T>
inline void pack_half(std::span<const quat<T>> in,
                      std::span<std::array<std::uint16_t, 4>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(), "pack_half(in, out): spans of different sizes");
    pack_half(in.data(), out.data(), detail::packed_common_size(in.size(), out.size()));
}
template <class T>
inline void unpack_half(std::span<const std::array<std::uint16_t, 4>> in,
                        std::span<quat<T>> out) noexcept {
    GYRO_ASSERT(in.size() == out.size(), "unpack_half(in, out): spans of different sizes");
    unpack_half<T>(in.data(), out.data(), detail::packed_common_size(in.size(), out.size()));
}
#endif

} // namespace GYRO_BATCH_ISA_NS

} // namespace gyro
