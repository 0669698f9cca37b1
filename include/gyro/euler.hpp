// gyro/euler.hpp — Euler angles in all 24 conventions: the 12 axis sequences (6 Tait–Bryan such as
// zyx, 6 proper Euler such as zxz), each intrinsic or extrinsic, to and from quaternions and
// rotation matrices.
//
// Conventions (docs/euler.md has the table of all 24, docs/conventions.md §7 the reasons):
// - The convention is always explicit: a template argument, `to_euler<euler_convention::
//   intrinsic_zyx>(q)`, or a run-time value, `to_euler(q, c)` (read from a file with
//   parse_euler_convention()). Both give bit-identical results (within a rounding where the
//   compiler fuses multiply-adds: docs/accuracy.md).
// - euler_angles<T>{first, second, third}, radians: `first` is the angle of the rotation applied
//   first, about the first axis of the name. Intrinsic xyz (a, b, c) is R = Rx(a)·Ry(b)·Rz(c) (about
//   x, then the new y, then the newest z); extrinsic xyz (a, b, c) is R = Rz(c)·Ry(b)·Rx(a) (about
//   the fixed x, then the fixed y, then the fixed z). Intrinsic ABC (a, b, c) == extrinsic CBA (c, b, a).
//   yaw_pitch_roll is intrinsic_zyx (aerospace: yaw about z, pitch about the new y, roll about x).
// - to_euler() ranges: first and third in (−π, π] (a half-turn is returned as +pi<T>, never
//   −pi<T>); second in [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler). q and −q give the same
//   angles, bit for bit.
// - Gimbal lock (second = ±π/2 Tait–Bryan, 0 or π proper): only a sum or difference of first and
//   third is defined. gyro then sets third = 0 and puts the whole rotation in first — and takes
//   that branch only when the lost half-angle pair is at underflow level (below ~1e-292 relative in
//   double), so the triple reproduces the rotation to a few ε at EVERY distance from the
//   singularity. gimbal_lock_distance() says how close a rotation is; nearest_euler() gives the
//   equivalent triple nearest to a previous one (animation curves without ±2π jumps or flips).
// - Conversions to a quaternion return the canonical one (w ≥ 0).
//
// Algorithm: one routine for all 12 sequences, on the quaternion directly (after Bernardes and
// Viollet, PLOS ONE 17(11):e0276302, 2022): the axes are relabelled (i, j, k) with a parity sign;
// a Tait–Bryan sequence i-j-k becomes the proper sequence i-j-i of q·(1 + e_j) (middle angle
// shifted by π/2); the middle angle comes from atan2 of two hypotenuses, the outer angles from
// atan2 of complex products of the half-angle pairs, so every angle is within a few ε, near gimbal
// lock included. No acos or asin anywhere. float is evaluated in double (detail::wider_t) and
// rounded once, in both directions: evaluated in float, the round trips quat → angles → quat and
// mat3 → angles → mat3 reach or pass their 4ε / 3ε targets; only with both directions widened do
// they keep a margin below them (docs/euler.md has the figures). The price is the double-precision
// sin/cos, which cost more than their float versions (docs/euler.md); the atan2 of the float
// conversions to angles is a branch-free polynomial in double (detail::atan2_for_float: within a
// few double ulps, invisible after the rounding to float) instead of libm's. Double keeps libm's
// atan2: the polynomial's extra ulp would use up the 2ε middle-angle target.
// Matrix → angles reads the entries directly (atan2 of entries and of row/column hypotenuses, the
// last angle from a 2×2 block rotated by the first): fewer roundings than going through Shepperd's
// quaternion, so a wider margin below the round-trip target (docs/euler.md).
//
// Includes: quat.hpp (and through it mat.hpp, vec.hpp, scalar.hpp, config.hpp), <array>,
// <optional>, <string_view>.
#pragma once

#include "quat.hpp"

#include <array>
#include <optional>
#include <string_view>

namespace gyro {

/// The 24 Euler-angle conventions. Tait–Bryan sequences use three different axes, proper Euler
/// sequences repeat the first axis. Intrinsic: about the axes of the moving frame; extrinsic: about
/// the fixed axes. The underlying values 0…23 are stable (safe to store in files).
enum class euler_convention : unsigned char {
    intrinsic_xyz = 0, // Tait–Bryan, intrinsic
    intrinsic_xzy,
    intrinsic_yxz,
    intrinsic_yzx,
    intrinsic_zxy,
    intrinsic_zyx,
    intrinsic_xyx = 6, // proper Euler, intrinsic
    intrinsic_xzx,
    intrinsic_yxy,
    intrinsic_yzy,
    intrinsic_zxz,
    intrinsic_zyz,
    extrinsic_xyz = 12, // Tait–Bryan, extrinsic
    extrinsic_xzy,
    extrinsic_yxz,
    extrinsic_yzx,
    extrinsic_zxy,
    extrinsic_zyx,
    extrinsic_xyx = 18, // proper Euler, extrinsic
    extrinsic_xzx,
    extrinsic_yxy,
    extrinsic_yzy,
    extrinsic_zxz,
    extrinsic_zyz,
    /// Aerospace yaw (about z), pitch (about the new y), roll (about the newest x).
    yaw_pitch_roll = intrinsic_zyx
};

/// All 24 conventions in the order of their values.
inline constexpr std::array<euler_convention, 24> all_euler_conventions = {
    euler_convention::intrinsic_xyz, euler_convention::intrinsic_xzy,
    euler_convention::intrinsic_yxz, euler_convention::intrinsic_yzx,
    euler_convention::intrinsic_zxy, euler_convention::intrinsic_zyx,
    euler_convention::intrinsic_xyx, euler_convention::intrinsic_xzx,
    euler_convention::intrinsic_yxy, euler_convention::intrinsic_yzy,
    euler_convention::intrinsic_zxz, euler_convention::intrinsic_zyz,
    euler_convention::extrinsic_xyz, euler_convention::extrinsic_xzy,
    euler_convention::extrinsic_yxz, euler_convention::extrinsic_yzx,
    euler_convention::extrinsic_zxy, euler_convention::extrinsic_zyx,
    euler_convention::extrinsic_xyx, euler_convention::extrinsic_xzx,
    euler_convention::extrinsic_yxy, euler_convention::extrinsic_yzy,
    euler_convention::extrinsic_zxz, euler_convention::extrinsic_zyz};

/// Three angles in radians. `first` is the angle of the rotation applied first, about the first
/// axis of the convention's name; `second` about the second; `third` about the third. The default
/// value is (0, 0, 0), the identity.
template <class T> struct euler_angles { T first{0}, second{0}, third{0}; };
/// Exact componentwise equality (two different triples can be the same rotation: compare
/// to_quat() results with same_rotation() for that).
template <class T>
[[nodiscard]] GYRO_HD constexpr bool operator==(euler_angles<T> a, euler_angles<T> b) noexcept {
    return detail::exact_eq(a.first, b.first) && detail::exact_eq(a.second, b.second) &&
           detail::exact_eq(a.third, b.third);
}
template <class T>
[[nodiscard]] GYRO_HD constexpr bool operator!=(euler_angles<T> a, euler_angles<T> b) noexcept {
    return !(a == b);
}

// ---- what a convention is ---------------------------------------------------------------------
/// The axes of a convention in the order of its name: 0 = x, 1 = y, 2 = z.
/// axes(intrinsic_zyx) = {2, 1, 0}; axes(extrinsic_zxz) = {2, 0, 2}.
struct euler_axes {
    int first, second, third;
};

/// True for the 12 intrinsic conventions (rotations about the axes of the moving frame).
[[nodiscard]] GYRO_HD constexpr bool is_intrinsic(euler_convention c) noexcept {
    return static_cast<unsigned>(c) < 12u;
}
/// True for the 12 extrinsic conventions (rotations about the fixed axes).
[[nodiscard]] GYRO_HD constexpr bool is_extrinsic(euler_convention c) noexcept {
    return !is_intrinsic(c);
}
/// True for the 12 proper Euler conventions (first axis = third axis: xyx, zxz, ...); their second
/// angle lies in [0, π] and gimbal lock is at 0 and π.
[[nodiscard]] GYRO_HD constexpr bool is_proper_euler(euler_convention c) noexcept {
    return static_cast<unsigned>(c) % 12u >= 6u;
}
/// True for the 12 Tait–Bryan conventions (three different axes: xyz, zyx, ...); their second angle
/// lies in [−π/2, π/2] and gimbal lock is at ±π/2.
[[nodiscard]] GYRO_HD constexpr bool is_tait_bryan(euler_convention c) noexcept {
    return !is_proper_euler(c);
}
[[nodiscard]] GYRO_HD constexpr euler_axes axes(euler_convention c) noexcept {
    const unsigned n = static_cast<unsigned>(c) % 6u; // xy?, xz?, yx?, yz?, zx?, zy?
    const int first = static_cast<int>(n / 2u);
    const int second = (n == 2u || n == 4u) ? 0 : ((n == 0u || n == 5u) ? 1 : 2);
    return {first, second, is_proper_euler(c) ? first : 3 - first - second};
}

/// The name of a convention as written in the enum: "intrinsic_zyx", "extrinsic_zxz", ...
/// (yaw_pitch_roll is intrinsic_zyx and has that name). An invalid value gives "".
[[nodiscard]] constexpr std::string_view name(euler_convention c) noexcept {
    constexpr std::string_view names[24] = {
        "intrinsic_xyz", "intrinsic_xzy", "intrinsic_yxz", "intrinsic_yzx", "intrinsic_zxy",
        "intrinsic_zyx", "intrinsic_xyx", "intrinsic_xzx", "intrinsic_yxy", "intrinsic_yzy",
        "intrinsic_zxz", "intrinsic_zyz", "extrinsic_xyz", "extrinsic_xzy", "extrinsic_yxz",
        "extrinsic_yzx", "extrinsic_zxy", "extrinsic_zyx", "extrinsic_xyx", "extrinsic_xzx",
        "extrinsic_yxy", "extrinsic_yzy", "extrinsic_zxz", "extrinsic_zyz"};
    const unsigned n = static_cast<unsigned>(c);
    return n < 24u ? names[n] : std::string_view{};
}
/// The convention with the given name: exactly one of the 24 names name() returns, or
/// "yaw_pitch_roll". Anything else (other case, spaces, "xyz" alone) gives std::nullopt: the
/// intrinsic/extrinsic choice must be in the text.
[[nodiscard]] constexpr std::optional<euler_convention>
parse_euler_convention(std::string_view s) noexcept {
    if (s == "yaw_pitch_roll") return euler_convention::yaw_pitch_roll;
    for (const euler_convention c : all_euler_conventions)
        if (name(c) == s) return c;
    return std::nullopt;
}

namespace detail {

// A convention as the product of three elementary rotations written left to right,
//   R = R_i(p0) · R_j(p1) · R_m(p2),   m = i (proper Euler) or k (Tait–Bryan),
// where (i, j, k) are the axis indices relabelled so that k is the axis not in {i, j}, and parity is
// +1 when (i, j, k) is a cyclic permutation of (x, y, z) (e_i × e_j = parity·e_k), else −1.
// Intrinsic ABC: (i, j) = (A, B), (p0, p1, p2) = (first, second, third). Extrinsic ABC is intrinsic
// CBA with the angles reversed: (i, j) = (C, B), (p0, p1, p2) = (third, second, first).
struct euler_layout {
    int i, j, k;
    bool proper;
    bool reversed; // extrinsic: the user's (first, second, third) is (p2, p1, p0)
    bool odd;      // parity −1
};
[[nodiscard]] GYRO_HD constexpr euler_layout layout_of(euler_convention c) noexcept {
    const euler_axes ax = axes(c);
    const bool rev = is_extrinsic(c);
    const int i = rev ? ax.third : ax.first;
    const int j = ax.second;
    const int k = 3 - i - j;
    return {i, j, k, is_proper_euler(c), rev, (j - i + 3) % 3 != 1};
}

// π − pi<T>: the part of π that pi<T> rounds away, so that π − x can be formed to within one
// rounding. Zero for types without a wider literal.
template <class T>
inline constexpr T pi_tail = static_cast<T>(3.14159265358979323846264338327950288L -
                                            static_cast<long double>(pi<T>));
template <>
inline constexpr long double pi_tail<long double> =
    std::numeric_limits<long double>::digits == 64   ? -5.01655761266834069537e-20L
    : std::numeric_limits<long double>::digits == 53 ? 1.2246467991473531772e-16L
                                                     : 0.0L;

template <class T> GYRO_HD constexpr T negate_if(bool odd, T x) noexcept { return odd ? -x : x; }
// The argument of re + i·im in [−π, π], with im = −0 read as +0: an exact half-turn (im = ±0,
// re < 0) is +pi<T>, and no result is −0. Only an angle within half an ulp above −π rounds to −pi<T>.
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T arg_of(T re, T im) noexcept {
    return detail::atan2(im + T(0), re);
}
// atan2 in the working precision W; Narrow: W is double for a float result, and the polynomial
// atan2_for_float (scalar.hpp) replaces libm's, at a fraction of its cost and without a visible
// difference after the rounding to float.
template <bool Narrow, class W>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH W atan2_w(W y, W x) noexcept {
    if constexpr (Narrow)
        return atan2_for_float(y, x);
    else
        return detail::atan2(y, x);
}
template <bool Narrow, class W>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH W arg_of_w(W re, W im) noexcept {
    return atan2_w<Narrow>(im + W(0), re);
}
// hypot without spurious overflow or underflow.
template <class T> GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH T hypot2(T a, T b) noexcept {
    return length(vec2<T>{a, b});
}

template <class T> struct euler_result {
    T p0, p1, p2; // in the layout's left-to-right order
};

// The unit quaternion of R_i(p0)·R_j(p1)·R_m(p2) (either sign), from the cosines and sines of the
// half angles.
template <class T>
GYRO_HD GYRO_FORCEINLINE constexpr quat<T> euler_to_quat_sc(euler_layout L, T c0, T s0, T c1, T s1,
                                                            T c2, T s2) noexcept {
    T w{0}, vi{0}, vj{0}, vk{0};
    if (L.proper) {
        // (c0, s0 e_i)(c1, s1 e_j)(c2, s2 e_i): the outer pair only enters through its half-angle
        // sum (with the kept factor c1) and difference (with the lost factor s1).
        w = c1 * (c0 * c2 - s0 * s2);
        vi = c1 * (s0 * c2 + c0 * s2);
        vj = s1 * (c0 * c2 + s0 * s2);
        vk = negate_if(L.odd, s1 * (s0 * c2 - c0 * s2));
    } else {
        // (c0, s0 e_i)(c1, s1 e_j)(c2, s2 e_k), e_i × e_j = ±e_k.
        const T c0c1 = c0 * c1, s0s1 = s0 * s1, c0s1 = c0 * s1, s0c1 = s0 * c1;
        w = c0c1 * c2 - negate_if(L.odd, s0s1 * s2);
        vi = s0c1 * c2 + negate_if(L.odd, c0s1 * s2);
        vj = c0s1 * c2 - negate_if(L.odd, s0c1 * s2);
        vk = c0c1 * s2 + negate_if(L.odd, s0s1 * c2);
    }
    T v[3] = {T(0), T(0), T(0)};
    v[L.i] = vi;
    v[L.j] = vj;
    v[L.k] = vk;
    return quat<T>::from_wxyz(w, v[0], v[1], v[2]);
}
// The unit quaternion of R_i(p0)·R_j(p1)·R_m(p2) (either sign): the half angles' cosines and sines
// in S, the products in W.
template <class W, class S>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH quat<W> euler_to_quat(euler_layout L, S p0, S p1,
                                                                   S p2) noexcept {
    const S h0 = p0 / S(2), h1 = p1 / S(2), h2 = p2 / S(2);
    return euler_to_quat_sc(L, W(detail::cos(h0)), W(detail::sin(h0)), W(detail::cos(h1)),
                            W(detail::sin(h1)), W(detail::cos(h2)), W(detail::sin(h2)));
}

// The relabelled frame of a layout: u0 = e_i, u1 = e_j, u2 = parity·e_k is right-handed, so in it
// R_i and R_j are R_x and R_y with the same angles and R_k(p2) is R_z(parity·p2):
//   n(r, s) = σ_r σ_s R(idx_r, idx_s),  idx = (i, j, k),  σ = (1, 1, parity),
// with n the x-y-x (proper) or x-y-z (Tait–Bryan) matrix. One closed form serves all 12 sequences.
template <class T> GYRO_HD constexpr T relabel_sign(euler_layout L, int r) noexcept {
    return (r == 2 && L.odd) ? T(-1) : T(1);
}

// The rotation matrix of R_i(p0)·R_j(p1)·R_m(p2).
template <class T>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH mat3<T> euler_to_matrix(euler_layout L, T p0, T p1,
                                                                     T p2) noexcept {
    const T c0 = detail::cos(p0), s0 = detail::sin(p0);
    const T c1 = detail::cos(p1), s1 = detail::sin(p1);
    const T c2 = detail::cos(p2), s2 = negate_if(!L.proper && L.odd, detail::sin(p2));
    T n[3][3]{};
    if (L.proper) { // R_x(p0)·R_y(p1)·R_x(p2)
        n[0][0] = c1;
        n[0][1] = s1 * s2;
        n[0][2] = s1 * c2;
        n[1][0] = s0 * s1;
        n[1][1] = c0 * c2 - s0 * (c1 * s2);
        n[1][2] = -(c0 * s2 + s0 * (c1 * c2));
        n[2][0] = -(c0 * s1);
        n[2][1] = s0 * c2 + c0 * (c1 * s2);
        n[2][2] = c0 * (c1 * c2) - s0 * s2;
    } else { // R_x(p0)·R_y(p1)·R_z(±p2)
        n[0][0] = c1 * c2;
        n[0][1] = -(c1 * s2);
        n[0][2] = s1;
        n[1][0] = c0 * s2 + s0 * (s1 * c2);
        n[1][1] = c0 * c2 - s0 * (s1 * s2);
        n[1][2] = -(s0 * c1);
        n[2][0] = s0 * s2 - c0 * (s1 * c2);
        n[2][1] = s0 * c2 + c0 * (s1 * s2);
        n[2][2] = c0 * c1;
    }
    const int idx[3] = {L.i, L.j, L.k};
    mat3<T> m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m(idx[r], idx[c]) = (relabel_sign<T>(L, r) * relabel_sign<T>(L, c)) * n[r][c] + T(0);
    return m;
}

// Below this ratio of the lost to the kept half-angle pair (or the other way round) the smaller
// pair has lost its direction to underflow: min_normal/ε, about 1e-292 in double, 1e-31 in float.
// Anything above keeps full relative precision in the products below, so the branch changes the
// rotation by less than 2π times this ratio — far below one ulp.
template <class T> GYRO_HD constexpr T gimbal_lock_ratio() noexcept {
    return detail::min_normal_v<T> / detail::epsilon_v<T>; // variables: usable in CUDA device code
}

// The half-angle pairs of q for layout L, each scaled by the same positive factor:
//   (w, a) = |q|·cos(β'/2)·(cos θ+, sin θ+),  (b, c) = |q|·sin(β'/2)·(cos θ−, parity·sin θ−),
// with β' the middle angle of the proper sequence i-j-i (Tait–Bryan: β' = β + π/2), θ± = (p0 ± p2')/2.
template <class T> struct half_angle_pairs { T w, a, b, c; };
template <class T>
GYRO_HD constexpr half_angle_pairs<T> pairs_of(euler_layout L, quat<T> q) noexcept {
    const T v[3] = {q.x, q.y, q.z};
    const T a = v[L.i], b = v[L.j], c = v[L.k];
    if (L.proper) return {q.w, a, b, c};
    // Tait–Bryan i-j-k: R·R_j(π/2) = R_i(p0)·R_j(p1 + π/2)·R_i(−parity·p2), so take the proper
    // pairs of q·(1 + e_j) = √2·q·q_j(π/2). One rounding per component, so each pair keeps its
    // direction to ~ε however small it is.
    return {q.w - b, a - negate_if(L.odd, c), b + q.w, c + negate_if(L.odd, a)};
}

// Euler angles in layout order for q (any non-zero scale, for the scale-invariant formulas below).
// Narrow: the result is rounded to float afterwards (T is double, the float path's working
// precision): the polynomial atan2.
template <class T, bool Narrow = false>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH euler_result<T> quat_to_euler(euler_layout L,
                                                                           quat<T> q) noexcept {
    const half_angle_pairs<T> h = pairs_of(L, q);
    const T kept = hypot2(h.w, h.a), lost = hypot2(h.b, h.c);
    const T ec = negate_if(L.odd, h.c); // so that θ− = arg(b + i·ec)
    // kept·lost = s·|q|²·sin β'/2 (s = 1 proper, 2 Tait–Bryan), as √(kept²·lost²) where that neither
    // under- nor overflows: one rounding less than the product of two hypotenuses, for a wider
    // margin below the 2ε middle-angle target.
    const T kk = h.w * h.w + h.a * h.a, ll = h.b * h.b + h.c * h.c;
    const T kl = is_safe_square_sum(kk * ll) ? detail::sqrt(kk * ll) : kept * lost;
    T p1{0};
    if (L.proper) {
        p1 = atan2_w<Narrow>(T(2) * kl, kk - ll); // sin β = 2·kept·lost, cos β = kept² − lost²
    } else {
        // sin β = 2(w q_j + parity·q_i q_k), cos β = sin β' = kept·lost (both times |q|²): no π/2
        // offset to round (2·atan2(lost, kept) − π/2 is biased upwards on average, docs/euler.md).
        const T v[3] = {q.x, q.y, q.z};
        const T sin_p1 = T(2) * (q.w * v[L.j] + negate_if(L.odd, v[L.i] * v[L.k]));
        p1 = arg_of_w<Narrow>(kl, sin_p1);
    }
    const T tiny = gimbal_lock_ratio<T>();
    T p0{0}, p2{0};
    const bool lost_gone = lost <= kept * tiny;
    const bool kept_gone = kept <= lost * tiny;
    if (lost_gone && kept_gone) { // the zero quaternion: no rotation
        const T nan = quiet_nan<T>();
        return {nan, nan, nan};
    }
    // Tait–Bryan: p2 = −parity·p2'. The sign goes into the imaginary part (atan2 is odd in y), so
    // a half-turn stays +pi<T>.
    const bool flip2 = !L.proper && !L.odd;
    if (lost_gone || kept_gone) {
        // Only θ+ (lost_gone) or θ− (kept_gone) is defined. The user's third angle is 0 and the
        // user's first takes 2θ± — in layout order p2 for intrinsic, p0 for extrinsic conventions:
        // p0 + p2' = 2θ+ and p0 − p2' = 2θ−.
        const T x = lost_gone ? h.w : h.b, y = lost_gone ? h.a : ec;
        const T re = (x - y) * (x + y), im = T(2) * x * y; // (x + i y)², argument 2θ±
        const bool negate = lost_gone == flip2;            // p2 = ±2θ± when p0 = 0
        p0 = L.reversed ? T(0) : arg_of_w<Narrow>(re, im);
        p2 = L.reversed ? arg_of_w<Narrow>(re, negate ? -im : im) : T(0);
    } else {
        // p0 = θ+ + θ− and p2' = θ+ − θ− as the arguments of (w + i a)(b ± i ec): one atan2 each,
        // no sum of two rounded angles, no 2π wrap.
        p0 = arg_of_w<Narrow>(h.w * h.b - h.a * ec, h.w * ec + h.a * h.b);
        const T im2 = h.a * h.b - h.w * ec;
        p2 = arg_of_w<Narrow>(h.w * h.b + h.a * ec, flip2 ? -im2 : im2);
    }
    return {p0, p1, p2};
}

// Euler angles in layout order read off a rotation matrix, in the relabelled frame (see
// relabel_sign): p0 from the column that holds it alone, p1 from atan2 of the entry that is its
// sine or cosine and of the mean of the two hypotenuses (a row and a column) that both equal the
// other, and p2 from the 2×2 block of R_x(−p0)·n, which stays well conditioned at every distance
// from gimbal lock (the error of p0 there is compensated, not amplified).
template <class T, bool Narrow = false>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH euler_result<T>
matrix_to_euler(euler_layout L, const mat3<T>& m) noexcept {
    const int idx[3] = {L.i, L.j, L.k};
    T n[3][3]{};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            n[r][c] = (relabel_sign<T>(L, r) * relabel_sign<T>(L, c)) * m(idx[r], idx[c]);
    T sum = T(0); // NaN or ±∞ in any entry gives NaN angles, whichever entries the formulas read
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            sum = sum + n[r][c];
    if (!(detail::abs(sum) <= max_v<T>)) return {quiet_nan_v<T>, quiet_nan_v<T>, quiet_nan_v<T>};
    const T tiny = gimbal_lock_ratio<T>();
    T p0{0}, p1{0}, p2{0};
    if (L.proper) {
        // x-y-x: n00 = c1, (n10, n20) = s1·(s0, −c0), (n01, n02) = s1·(s2, c2).
        const T col = hypot2(n[1][0], n[2][0]), row = hypot2(n[0][1], n[0][2]);
        p1 = atan2_w<Narrow>((col + row) / T(2), n[0][0]);
        if (col <= detail::abs(n[0][0]) * tiny) {
            // Gimbal lock: n = R_x(p0 ± p2)·R_y(0 or π), so (n11, n21) = (cos, sin)(p0 ± p2) and
            // (n11, −n12) = (cos, sin)(p2) when p0 = 0.
            p0 = L.reversed ? T(0) : arg_of_w<Narrow>(n[1][1], n[2][1]);
            p2 = L.reversed ? arg_of_w<Narrow>(n[1][1], -n[1][2]) : T(0);
        } else {
            p0 = arg_of_w<Narrow>(-n[2][0], n[1][0]);
            const T c0 = detail::cos(p0), s0 = detail::sin(p0);
            // R_x(−p0)·n = R_y(p1)·R_x(p2), whose row 1 is (0, c2, −s2).
            p2 = arg_of_w<Narrow>(c0 * n[1][1] + s0 * n[2][1], -(c0 * n[1][2] + s0 * n[2][2]));
        }
    } else {
        // x-y-z (third angle q2 = parity·p2): n02 = s1, (n12, n22) = c1·(−s0, c0),
        // (n00, n01) = c1·(c2, −s2).
        const bool odd = L.odd;
        const T col = hypot2(n[1][2], n[2][2]), row = hypot2(n[0][0], n[0][1]);
        p1 = arg_of_w<Narrow>((col + row) / T(2), n[0][2]);
        if (col <= detail::abs(n[0][2]) * tiny) {
            // Gimbal lock: n = R_x(p0 ± q2)·R_y(±π/2), so (n11, n21) = (cos, sin)(p0 ± q2) and
            // (n11, n10) = (cos, sin)(q2) when p0 = 0.
            p0 = L.reversed ? T(0) : arg_of_w<Narrow>(n[1][1], n[2][1]);
            p2 = L.reversed ? arg_of_w<Narrow>(n[1][1], negate_if(odd, n[1][0])) : T(0);
        } else {
            p0 = arg_of_w<Narrow>(n[2][2], -n[1][2]);
            const T c0 = detail::cos(p0), s0 = detail::sin(p0);
            // R_x(−p0)·n = R_y(p1)·R_z(q2), whose row 1 is (s2, c2, 0).
            p2 = arg_of_w<Narrow>(c0 * n[1][1] + s0 * n[2][1],
                                  negate_if(odd, c0 * n[1][0] + s0 * n[2][0]));
        }
    }
    return {p0, p1, p2};
}

template <class T>
GYRO_HD constexpr euler_angles<T> from_layout(euler_layout L, euler_result<T> r) noexcept {
    return L.reversed ? euler_angles<T>{r.p2, r.p1, r.p0} : euler_angles<T>{r.p0, r.p1, r.p2};
}
template <class T>
GYRO_HD constexpr euler_result<T> to_layout(euler_layout L, euler_angles<T> e) noexcept {
    return L.reversed ? euler_result<T>{e.third, e.second, e.first}
                      : euler_result<T>{e.first, e.second, e.third};
}

// The public conversions, for a layout known at compile time or at run time: widen to the working
// precision, convert, round once to T. Always inlined, so that a layout known at compile time
// folds away (g++ -O2 left these out of line, taking the layout at run time); the run-time
// conventions below switch over the compile-time ones.
// Euler → quaternion for float: the cosines and sines in float (each within half an ulp of the
// float half angle, which is exact), every product and sum in double, one rounding at the end —
// as accurate as the whole evaluation in double, which keeps the quat → angles → quat round trip
// a margin below its 4ε target (in float the products' roundings use most of it), at float's
// cost of the trig calls. Other scalars evaluate everything in their working precision.
template <class T>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH quat<T> to_quat_in(euler_layout L,
                                                                euler_angles<T> e) noexcept {
    using W = wider_t<T>;
    const euler_result<T> p = to_layout(L, e);
    using S = std::conditional_t<std::is_same_v<T, float>, T, W>;
    const quat<W> r =
        euler_to_quat<W>(L, static_cast<S>(p.p0), static_cast<S>(p.p1), static_cast<S>(p.p2));
    // canonical() after rounding (a tiny w could round to 0); + 0 turns −0 into +0.
    const quat<T> q = canonical(quat<T>::from_wxyz(static_cast<T>(r.w), static_cast<T>(r.x),
                                                   static_cast<T>(r.y), static_cast<T>(r.z)));
    return quat<T>::from_wxyz(q.w + T(0), q.x + T(0), q.y + T(0), q.z + T(0));
}
template <class T>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH mat3<T> to_matrix_in(euler_layout L,
                                                                  euler_angles<T> e) noexcept {
    using W = wider_t<T>;
    const euler_result<T> p = to_layout(L, e);
    const mat3<W> r =
        euler_to_matrix(L, static_cast<W>(p.p0), static_cast<W>(p.p1), static_cast<W>(p.p2));
    mat3<T> m;
    for (int n = 0; n < 9; ++n)
        m.e[n] = static_cast<T>(r.e[n]);
    return m;
}
// q in the working precision W, divided by its norm only where its squares would under- or
// overflow (the formulas are scale-invariant; a unit q is used exactly as it is).
template <class W, class T>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH quat<W> working_quat(quat<T> q) noexcept {
    const quat<W> r = quat<W>::from_wxyz(static_cast<W>(q.w), static_cast<W>(q.x),
                                         static_cast<W>(q.y), static_cast<W>(q.z));
    // normalize(): 0, Inf, NaN give NaN components; a finite q whose norm overflows is scaled first.
    return is_safe_square_sum(dot(r, r)) ? r : normalize(r);
}
template <class T>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH euler_angles<T> to_euler_in(euler_layout L,
                                                                         quat<T> q) noexcept {
    using W = wider_t<T>;
    const euler_result<W> r = quat_to_euler<W, !std::is_same_v<W, T>>(L, working_quat<W>(q));
    return from_layout(
        L, euler_result<T>{static_cast<T>(r.p0), static_cast<T>(r.p1), static_cast<T>(r.p2)});
}
template <class T>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH euler_angles<T>
to_euler_in(euler_layout L, const mat3<T>& m) noexcept {
    GYRO_ASSERT(!(determinant(m) <= T(0)),
                "to_euler(m) needs a rotation matrix (det m > 0); repair with nearest_rotation()");
    using W = wider_t<T>;
    mat3<W> w;
    for (int n = 0; n < 9; ++n)
        w.e[n] = static_cast<W>(m.e[n]);
    const euler_result<W> r = matrix_to_euler<W, !std::is_same_v<W, T>>(L, w);
    return from_layout(
        L, euler_result<T>{static_cast<T>(r.p0), static_cast<T>(r.p1), static_cast<T>(r.p2)});
}

} // namespace detail

// The run-time-convention functions switch over the 24 compile-time ones, so that both run the
// same inlined code, with the layout folded: the same bits without FMA contraction (with it, within
// a rounding: the compiler may fuse a product in one inlined copy and not in another). The list
// of cases, one line per convention:
#define GYRO_DETAIL_EULER_SWITCH(call)                                                             \
    case euler_convention::intrinsic_xyz:                                                          \
        return call(euler_convention::intrinsic_xyz);                                              \
    case euler_convention::intrinsic_xzy:                                                          \
        return call(euler_convention::intrinsic_xzy);                                              \
    case euler_convention::intrinsic_yxz:                                                          \
        return call(euler_convention::intrinsic_yxz);                                              \
    case euler_convention::intrinsic_yzx:                                                          \
        return call(euler_convention::intrinsic_yzx);                                              \
    case euler_convention::intrinsic_zxy:                                                          \
        return call(euler_convention::intrinsic_zxy);                                              \
    case euler_convention::intrinsic_zyx:                                                          \
        return call(euler_convention::intrinsic_zyx);                                              \
    case euler_convention::intrinsic_xyx:                                                          \
        return call(euler_convention::intrinsic_xyx);                                              \
    case euler_convention::intrinsic_xzx:                                                          \
        return call(euler_convention::intrinsic_xzx);                                              \
    case euler_convention::intrinsic_yxy:                                                          \
        return call(euler_convention::intrinsic_yxy);                                              \
    case euler_convention::intrinsic_yzy:                                                          \
        return call(euler_convention::intrinsic_yzy);                                              \
    case euler_convention::intrinsic_zxz:                                                          \
        return call(euler_convention::intrinsic_zxz);                                              \
    case euler_convention::intrinsic_zyz:                                                          \
        return call(euler_convention::intrinsic_zyz);                                              \
    case euler_convention::extrinsic_xyz:                                                          \
        return call(euler_convention::extrinsic_xyz);                                              \
    case euler_convention::extrinsic_xzy:                                                          \
        return call(euler_convention::extrinsic_xzy);                                              \
    case euler_convention::extrinsic_yxz:                                                          \
        return call(euler_convention::extrinsic_yxz);                                              \
    case euler_convention::extrinsic_yzx:                                                          \
        return call(euler_convention::extrinsic_yzx);                                              \
    case euler_convention::extrinsic_zxy:                                                          \
        return call(euler_convention::extrinsic_zxy);                                              \
    case euler_convention::extrinsic_zyx:                                                          \
        return call(euler_convention::extrinsic_zyx);                                              \
    case euler_convention::extrinsic_xyx:                                                          \
        return call(euler_convention::extrinsic_xyx);                                              \
    case euler_convention::extrinsic_xzx:                                                          \
        return call(euler_convention::extrinsic_xzx);                                              \
    case euler_convention::extrinsic_yxy:                                                          \
        return call(euler_convention::extrinsic_yxy);                                              \
    case euler_convention::extrinsic_yzy:                                                          \
        return call(euler_convention::extrinsic_yzy);                                              \
    case euler_convention::extrinsic_zxz:                                                          \
        return call(euler_convention::extrinsic_zxz);                                              \
    case euler_convention::extrinsic_zyz:                                                          \
        return call(euler_convention::extrinsic_zyz);

// ---- Euler angles → quaternion, matrix ------------------------------------------------------------
/// The canonical unit quaternion (w ≥ 0) of the Euler angles e in convention C: the product of the
/// three elementary half-angle quaternions in closed form. Within 3ε (float) / 4ε (double) rotation
/// distance (the `to_quat` target, tested in all 24 conventions); exactly the identity for
/// (0, 0, 0). Any finite angles (2π, 1e8 rad wrap round); NaN in, NaN out.
template <euler_convention C, class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH quat<T>
to_quat(euler_angles<T> e) noexcept {
    constexpr detail::euler_layout L = detail::layout_of(C);
    return detail::to_quat_in(L, e);
}
/// to_quat<C>(e) with the convention chosen at run time (bit-identical results).
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH quat<T> to_quat(euler_angles<T> e,
                                                          euler_convention c) noexcept {
#define GYRO_DETAIL_CALL(C) to_quat<C>(e)
    switch (c) { GYRO_DETAIL_EULER_SWITCH(GYRO_DETAIL_CALL) }
#undef GYRO_DETAIL_CALL
    return detail::to_quat_in(detail::layout_of(c), e); // not one of the 24 values
}

/// The rotation matrix of the Euler angles e in convention C (R·v rotates v), in closed form from
/// the sines and cosines of the three angles: entries within 2ε (float) / within 2.5ε (double) of
/// the exact matrix (tested in all 24 conventions); exactly the identity for (0, 0, 0). NaN in, NaN
/// out.
template <euler_convention C, class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH mat3<T>
to_matrix(euler_angles<T> e) noexcept {
    constexpr detail::euler_layout L = detail::layout_of(C);
    return detail::to_matrix_in(L, e);
}
/// to_matrix<C>(e) with the convention chosen at run time (bit-identical results).
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH mat3<T> to_matrix(euler_angles<T> e,
                                                            euler_convention c) noexcept {
#define GYRO_DETAIL_CALL(C) to_matrix<C>(e)
    switch (c) { GYRO_DETAIL_EULER_SWITCH(GYRO_DETAIL_CALL) }
#undef GYRO_DETAIL_CALL
    return detail::to_matrix_in(detail::layout_of(c), e); // not one of the 24 values
}

// ---- quaternion, matrix → Euler angles ----------------------------------------------------------
/// The Euler angles of the rotation q in convention C.
/// Ranges: first and third in [−π, π] — (−π, π] up to rounding: an exact half-turn is +pi<T>,
/// only an angle within half an ulp of −π is −pi<T>; second in [−π/2, π/2] (Tait–Bryan) or [0, π]
/// (proper Euler). At gimbal lock, and only when the lost half-angle pair is at underflow level,
/// third = 0 and first carries the whole sum or difference. q and −q give identical angles.
/// Accuracy (vs. a higher-precision reference): the angles reproduce q to ≤ 4ε (float) / 5ε
/// (double) rotation distance at every distance from gimbal lock; the second angle is within 2ε.
/// Precondition: q ≠ 0. The formulas are scale-invariant: a non-unit q of moderate norm gives the
/// angles of q/‖q‖. The zero quaternion gives NaN angles; NaN in, NaN out.
template <euler_convention C, class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH euler_angles<T>
to_euler(quat<T> q) noexcept {
    constexpr detail::euler_layout L = detail::layout_of(C);
    return detail::to_euler_in(L, q);
}
/// to_euler<C>(q) with the convention chosen at run time (bit-identical results).
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T> to_euler(quat<T> q,
                                                                   euler_convention c) noexcept {
#define GYRO_DETAIL_CALL(C) to_euler<C>(q)
    switch (c) { GYRO_DETAIL_EULER_SWITCH(GYRO_DETAIL_CALL) }
#undef GYRO_DETAIL_CALL
    return detail::to_euler_in(detail::layout_of(c), q); // not one of the 24 values
}

/// The Euler angles of the rotation matrix m in convention C, read off its entries: the first angle
/// from the column that holds it alone, the second from atan2 of an entry and the mean of two
/// hypotenuses, the third from the 2×2 block rotated by the first (fewer roundings than going
/// through Shepperd's quaternion; docs/euler.md). Same ranges, gimbal-lock rule and accuracy as for
/// quaternions: the angles reproduce m within 4ε (float) / 5ε (double) rotation distance, the
/// middle angle within 2ε; NaN or ±∞ in any entry gives NaN angles.
/// Precondition: m is a rotation matrix (use nearest_rotation() first for drifted ones); det m ≤ 0
/// (zero, singular, a reflection) fails GYRO_ASSERT in debug builds.
template <euler_convention C, class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH euler_angles<T>
to_euler(const mat3<T>& m) noexcept {
    constexpr detail::euler_layout L = detail::layout_of(C);
    return detail::to_euler_in(L, m);
}
/// to_euler<C>(m) with the convention chosen at run time (bit-identical results).
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T> to_euler(const mat3<T>& m,
                                                                   euler_convention c) noexcept {
#define GYRO_DETAIL_CALL(C) to_euler<C>(m)
    switch (c) { GYRO_DETAIL_EULER_SWITCH(GYRO_DETAIL_CALL) }
#undef GYRO_DETAIL_CALL
    return detail::to_euler_in(detail::layout_of(c), m); // not one of the 24 values
}

// ---- how close to gimbal lock ---------------------------------------------------------------------
namespace detail {
template <class T>
GYRO_HD GYRO_CONSTEXPR_MATH T gimbal_distance_in(euler_layout L, quat<T> q) noexcept {
    using W = wider_t<T>;
    const half_angle_pairs<W> h = pairs_of(L, working_quat<W>(q));
    const W kept = hypot2(h.w, h.a), lost = hypot2(h.b, h.c);
    // β' = 2·atan2(lost, kept) ∈ [0, π] is singular at 0 and π: the distance is 2·atan2(min, max).
    // Written so that a NaN in either gives NaN (min_of/max_of would drop it).
    const W lo = kept < lost ? kept : lost, hi = kept < lost ? lost : kept;
    return static_cast<T>(W(2) * detail::atan2(lo, hi));
}
template <class T>
GYRO_HD GYRO_CONSTEXPR_MATH T gimbal_distance_in(euler_layout L, const mat3<T>& m) noexcept {
    GYRO_ASSERT(!(determinant(m) <= T(0)),
                "gimbal_lock_distance(m) needs a rotation matrix (det m > 0)");
    using W = wider_t<T>;
    const int i = L.i, j = L.j, k = L.k;
    // The entries matrix_to_euler reads the middle angle from (signs do not matter here): proper,
    // cos β = R_ii and sin β = |(R_ji, R_ki)| = |(R_ij, R_ik)|; Tait–Bryan, |sin β| = |R_ik| and
    // cos β = |(R_jk, R_kk)| = |(R_ii, R_ij)|. The distance is atan2(|that sin|, |that cos|).
    const W axial = static_cast<W>(L.proper ? m(i, i) : m(i, k));
    const W col = L.proper ? hypot2(static_cast<W>(m(j, i)), static_cast<W>(m(k, i)))
                           : hypot2(static_cast<W>(m(j, k)), static_cast<W>(m(k, k)));
    const W row = L.proper ? hypot2(static_cast<W>(m(i, j)), static_cast<W>(m(i, k)))
                           : hypot2(static_cast<W>(m(i, i)), static_cast<W>(m(i, j)));
    // NaN or ±∞ in any entry gives NaN, as for to_euler(m), whichever entries are read.
    T poison = T(0);
    for (const T e : m.e)
        poison = poison + e * T(0);
    return static_cast<T>(detail::atan2((col + row) / W(2), detail::abs(axial))) + poison;
}
} // namespace detail

/// How far the rotation q is from gimbal lock in convention C: the angle, in [0, π/2], between
/// its middle Euler angle and the nearest singular value (±π/2 for Tait–Bryan, 0 or π for proper
/// Euler): π/2 − |second| or min(second, π − second). Computed from the half-angle pairs, not by
/// subtracting angles, so it keeps full relative precision when tiny (1e-300 is not rounded to 0):
/// within 2 ulp relative. 0 exactly when to_euler() takes the gimbal-lock branch. Unit q (any
/// non-zero scale).
template <euler_convention C, class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH T gimbal_lock_distance(quat<T> q) noexcept {
    constexpr detail::euler_layout L = detail::layout_of(C);
    return detail::gimbal_distance_in(L, q);
}
/// gimbal_lock_distance<C>(q) with the convention chosen at run time.
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH T gimbal_lock_distance(quat<T> q,
                                                                 euler_convention c) noexcept {
    return detail::gimbal_distance_in(detail::layout_of(c), q);
}
/// The same for a rotation matrix, from the entries to_euler(m) reads the middle angle from:
/// atan2 of the row/column hypotenuse and the matrix entry that is the sine (Tait–Bryan) or
/// cosine (proper) of the middle angle.
template <euler_convention C, class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH T gimbal_lock_distance(const mat3<T>& m) noexcept {
    constexpr detail::euler_layout L = detail::layout_of(C);
    return detail::gimbal_distance_in(L, m);
}
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH T gimbal_lock_distance(const mat3<T>& m,
                                                                 euler_convention c) noexcept {
    return detail::gimbal_distance_in(detail::layout_of(c), m);
}

// ---- continuity: the equivalent triple nearest to a previous one --------------------------------
namespace detail {
// The integer nearest to x (halves away from zero), as a T; |x| ≥ 2⁶² (already an integer in
// float and double) and NaN are returned as they are.
template <class T> GYRO_HD constexpr T nearest_integer(T x) noexcept {
    constexpr T big = T(4611686018427387904.0L); // 2⁶²
    if (!(x < big && -big < x)) return x;
    return T(static_cast<long long>(x < T(0) ? x - T(0.5) : x + T(0.5)));
}
// x + 2πk with the integer k that brings it nearest to `target` (2π as two parts, so a few turns
// cost one rounding).
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T shift_toward(T x, T target) noexcept {
    const T k = nearest_integer((target - x) / two_pi<T>);
    if (detail::is_zero(k)) return x;
    return (x + k * two_pi<T>)+k * (T(2) * pi_tail<T>);
}
template <class T>
GYRO_HD GYRO_CONSTEXPR_MATH T squared_distance(euler_angles<T> a, euler_angles<T> b) noexcept {
    return square(a.first - b.first) + square(a.second - b.second) + square(a.third - b.third);
}
// The distance δ ≥ 0 of a second angle b (any number of turns) from the nearest gimbal-lock value
// of layout L, and the sign s of the combination first + s·third that lock leaves defined there
// (the rule of the exact-lock branch of nearest_in). π/2 and π are taken exactly (pi<T> plus its
// rounding error), so δ is not limited by the rounding of half_pi<T>. NaN b gives NaN δ.
template <class T> struct near_lock { T delta, s; };
template <class T>
GYRO_HD GYRO_CONSTEXPR_MATH near_lock<T> near_lock_of(euler_layout L, T b) noexcept {
    const T r = detail::abs(b) <= pi<T> ? b : shift_toward(b, T(0)), ar = detail::abs(r);
    if (L.proper) {
        if (ar < half_pi<T>) return {ar, T(1)};
        return {detail::abs((pi<T> - ar) + pi_tail<T>), T(-1)};
    }
    const T d = (half_pi<T> - ar) + pi_tail<T> / T(2);
    return {detail::abs(d), (r < T(0)) == L.odd ? T(1) : T(-1)};
}
// a moved along its near-lock line (first + t, second, third − s·t) toward `previous`, with
// |t| ≤ t_max; first is shifted by a whole turn first where that brings the defined combination
// nearer to the previous one.
template <class T>
GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T> resplit(euler_angles<T> a, euler_angles<T> previous,
                                                    T s, T t_max) noexcept {
    const T m = (previous.first - a.first) + s * (previous.third - a.third);
    if (m > pi<T>) a.first = (a.first + two_pi<T>)+T(2) * pi_tail<T>;
    if (m < -pi<T>) a.first = (a.first - two_pi<T>)-T(2) * pi_tail<T>;
    const T t =
        clamp(((previous.first - a.first) - s * (previous.third - a.third)) / T(2), -t_max, t_max);
    return {a.first + t, a.second, a.third - s * t};
}
template <class T>
GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T> nearest_in(euler_layout L, euler_angles<T> e,
                                                       euler_angles<T> previous) noexcept {
    const T b = e.second;
    const bool locked = L.proper ? (detail::is_zero(b) || detail::exact_eq(detail::abs(b), pi<T>))
                                 : detail::exact_eq(detail::abs(b), half_pi<T>);
    if (locked) {
        // Only first + s·third is defined (mod 2π): s = +1 / −1 at proper 0 / π; Tait–Bryan:
        // ∓parity at ∓π/2. Put the change of that combination half into each angle: the point of
        // the line nearest to previous.
        const bool plus = L.proper ? detail::is_zero(b) : ((b < T(0)) == L.odd);
        const T s = plus ? T(1) : T(-1);
        const T k = e.first + s * e.third, pk = previous.first + s * previous.third;
        const T r = shift_toward(k, pk) - pk; // in [−π, π]
        return {previous.first + r / T(2), shift_toward(b, previous.second),
                previous.third + s * (r / T(2))};
    }
    // Each angle may move by whole turns; besides, (first + π, π − second, third + π) (Tait–Bryan)
    // or (first + π, −second, third + π) (proper) is the same rotation.
    const euler_angles<T> twin{e.first + pi<T>, L.proper ? -b : pi<T> - b, e.third + pi<T>};
    euler_angles<T> a1{shift_toward(e.first, previous.first), shift_toward(b, previous.second),
                       shift_toward(e.third, previous.third)};
    euler_angles<T> a2{shift_toward(twin.first, previous.first),
                       shift_toward(twin.second, previous.second),
                       shift_toward(twin.third, previous.third)};
    // Next to lock, at distance δ from it, the split of the combination between first and third is
    // ill-conditioned (to_euler() of a rounded q may split it anywhere): moving first by t and
    // third by −s·t changes the rotation by 4·|sin(t/2)|·sin(δ/2) ≤ |t|·δ only. Re-split toward
    // `previous` by at most |t| ≤ 4ε/δ, so the rotation moves by at most 4ε.
    const near_lock<T> n = near_lock_of(L, b);
    if (n.delta < T(1) / T(1024)) {
        const T t_max = T(4) * epsilon_v<T> / n.delta;
        a1 = resplit(a1, previous, n.s, t_max);
        a2 = resplit(a2, previous, n.s, t_max);
    }
    return squared_distance(a2, previous) < squared_distance(a1, previous) ? a2 : a1;
}
} // namespace detail

/// Among all triples that give the same rotation as e in convention C — each angle shifted by
/// whole turns, and the twin (first + π, π − second, third + π) (Tait–Bryan) or
/// (first + π, −second, third + π) (proper Euler) — the one nearest to `previous` (least sum of
/// squared differences). For animation curves: feed each frame's result back as `previous` and
/// the angles never jump by 2π or flip to the twin. At gimbal lock (second exactly at a singular
/// value, as to_euler() returns it there) the triples form a line (only first ± third is defined);
/// the point of that line nearest to `previous` is returned. Next to lock (second a distance δ
/// from it) the split of first ± third barely changes the rotation (by ≤ |t|·δ for a shift t), so it
/// is moved toward `previous` by up to 4ε/δ: a rotation that passes near lock keeps the previous
/// split instead of the arbitrary one to_euler() of a rounded q gives. The result may lie outside
/// the canonical ranges; it reproduces the rotation of e to to_euler()'s bound plus 4ε (plus the
/// rounding of each angle). Finite `previous`.
template <euler_convention C, class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T>
nearest_euler(euler_angles<T> e, euler_angles<T> previous) noexcept {
    constexpr detail::euler_layout L = detail::layout_of(C);
    return detail::nearest_in(L, e, previous);
}
/// nearest_euler<C>(to_euler<C>(q), previous): the angles of q nearest to `previous`.
template <euler_convention C, class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T>
nearest_euler(quat<T> q, euler_angles<T> previous) noexcept {
    return nearest_euler<C>(to_euler<C>(q), previous);
}
/// nearest_euler<C>(to_euler<C>(m), previous): the angles of m nearest to `previous`.
template <euler_convention C, class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T>
nearest_euler(const mat3<T>& m, euler_angles<T> previous) noexcept {
    return nearest_euler<C>(to_euler<C>(m), previous);
}
/// The run-time-convention forms of nearest_euler (bit-identical results).
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T>
nearest_euler(euler_angles<T> e, euler_angles<T> previous, euler_convention c) noexcept {
    return detail::nearest_in(detail::layout_of(c), e, previous);
}
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T>
nearest_euler(quat<T> q, euler_angles<T> previous, euler_convention c) noexcept {
    return nearest_euler(to_euler(q, c), previous, c);
}
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH euler_angles<T>
nearest_euler(const mat3<T>& m, euler_angles<T> previous, euler_convention c) noexcept {
    return nearest_euler(to_euler(m, c), previous, c);
}

} // namespace gyro

#undef GYRO_DETAIL_EULER_SWITCH
