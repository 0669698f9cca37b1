// gyro/interpolate.hpp — interpolation and motion of rotations: slerp (quaternions and unit complex
// numbers), nlerp, a fast polynomial slerp with a stated, tested error bound, squad keyframe splines,
// hemisphere continuity of keyframes, rotate_towards, angular velocity and its integration.
//
// Conventions that matter here (docs/interpolation.md has the contracts and the error tables):
// - slerp, nlerp, slerp_fast and rotate_towards take the *shortest arc*: when a·b < 0 they
//   interpolate towards −b (the same rotation as b). The results then lie in a's hemisphere, and
//   slerp(a, b, 1) is −b, not b, for such inputs. The spline functions (squad) interpolate the
//   keyframes as given once make_continuous() has put them in one hemisphere.
// - t = 0 gives a and t = 1 gives (±)b exactly; t outside [0, 1] extrapolates along the same great
//   circle (slerp, complex slerp) — slerp_fast and nlerp are for t in [0, 1] only.
// - Orientations map body coordinates to world coordinates: v_world = rotate(q, v_body). A world-
//   frame angular velocity ω_w moves q as q̇ = ½·ω_w·q, a body-frame one as q̇ = ½·q·ω_b, and
//   ω_w = rotate(q, ω_b). Both frames are spelled out in the function names.
// - Inputs documented "unit" are assumed to be unit quaternions; nothing here renormalizes silently
//   (the integrators' per-step rescaling toward norm 1 is documented with them).
//
// Includes: quat.hpp, complex.hpp, <cmath>, <cstddef>, <cstring>, <type_traits>, <utility> (C++20), detail/span.hpp.
#pragma once

#include "complex.hpp"
#include "quat.hpp"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <type_traits>
#include "detail/span.hpp"
#if GYRO_HAS_SPAN
#include <utility>
#endif

namespace gyro {

namespace detail {

// ---- polynomial kernels: float and double -----------------------------------------------------
// The exact slerp of float and double evaluates its transcendental functions with minimax
// polynomials instead of calling libm: branch-free, with two hardware square roots as the only
// other long operations, and as accurate as libm. Both are evaluated in double: float slerp works in double throughout and rounds once at the
// end (in float, the roundings of the weights alone would use up most of the 3ε angle target and
// exceed the 2ε norm target; in double they are invisible after the final rounding). The coefficients were fitted for gyro (Lawson's
// iteration for the weighted minimax problem, 50 digits); the "short" set is accurate to 2^-30
// (enough for a float result), the "long" set to 2^-59.
template <class T>
inline constexpr bool has_slerp_kernel_v = std::is_same_v<T, float> || std::is_same_v<T, double>;

/// atan_kernel(z, long_set): scalar.hpp (shared with the Euler conversions).
/// sin(x)/x for |x| ≤ π/2, as a function of u = x²: 1 + u·Q(u), Q in Estrin's form. Relative error
/// 2^-35.3 (short set) and 2^-61.6 (long) before rounding.
/// D as for atan_kernel.
template <class D> GYRO_HD GYRO_FORCEINLINE constexpr D sinc_kernel(D u, bool long_set) noexcept {
    const D u2 = u * u, u4 = u2 * u2;
    if (long_set) {
        const D c01 = -0.1666666666666666557 + 0.008333333333333194304 * u;
        const D c23 = -0.0001984126984120921856 + 0.000002755731921113718232 * u;
        const D c45 = -2.505210687279480750e-8 + 1.605893970556207108e-10 * u;
        const D c67 = -7.642991481405585698e-13 + 2.721174886198007942e-15 * u;
        const D p = (c01 + c23 * u2) + (c45 + c67 * u2) * u4;
        return 1.0 + u * p;
    }
    const D c01 = -0.1666666662614851401 + 0.008333331108565331932 * u;
    const D c23 = -0.0001984086820570749976 + 0.000002752538423494691152 * u;
    const D p = (c01 + c23 * u2) - 2.388890625682002243e-8 * u4;
    return 1.0 + u * p;
}

/// x rounded to the nearest integer (halves away from zero), for |x| ≤ 2^27, the same in every
/// rounding mode: x ± ½ is exact there and truncation ignores the mode (std::nearbyint follows the
/// thread's mode: rounding upward made k one too large and the reduced angle left the range of the
/// polynomials). std::trunc at run time (one instruction where SSE4.1/AVX or NEON has it, and
/// vectorizable — unlike a conversion to int after a select, which GCC will not if-convert); an
/// integer conversion during constant evaluation.
GYRO_HD inline GYRO_CONSTEXPR_MATH double round_bounded(double x) noexcept {
    const double h = x < 0.0 ? x - 0.5 : x + 0.5;
    if (in_constant_evaluation()) return static_cast<double>(static_cast<long long>(h));
    return std::trunc(h);
}

/// sin(τφ)/sin(φ) for φ in [0, π/2], given sinc(φ) and 1/φ: τ·sinc(τφ)/sinc(φ) when |τφ| < π/2
/// — exact at τ = 0 and τ = 1, and τ itself at φ = 0 — else (−1)^k·sin(r)/sin(φ) with τφ = kπ + r,
/// |r| ≤ π/2 (extrapolation; Cody–Waite reduction with π in three parts, k·p1 and k·p2 exact for
/// |k| < 2^27). Branch-free; the usual case does not wait for the reduction.
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH double
sin_ratio_kernel(double tau, double phi, double sinc_phi, double inv_phi, bool long_set) noexcept {
    constexpr double p1 = 3.14159262180328369140625;  // 26 bits of π
    constexpr double p2 = 3.17865094245917134685e-8;  // the next 26
    constexpr double p3 = 1.22464679914735317723e-16; // the rest
    constexpr double max_k = 134217728.0;             // 2^27
    const double x = tau * phi;
    const double near = tau * sinc_kernel(x * x, long_set); // k = 0: r = x
    // k = round(x/π), clamped (far beyond any meaningful extrapolation: there τφ itself has no
    // correct digits left).
    double kf = x * 0.318309886183790671537767526745028724;
    kf = kf < -max_k ? -max_k : kf;
    kf = kf > max_k ? max_k : kf;
    const double k = round_bounded(kf);
    const bool odd = !exact_eq(round_bounded(k * 0.5) * 2.0, k);
    const double r = ((x - k * p1) - k * p2) - k * p3;
    const double far = r * inv_phi * sinc_kernel(r * r, long_set);
    const double f = is_zero(k) ? near : (odd ? -far : far);
    return f / sinc_phi; // a quotient, not f·(1/sinc φ): exactly 1 at τ = 1
}

/// Weights (w0, w1) of a and b for the point a fraction t along the arc of angle φ, scaled so that
/// w0² + w1² + 2·w0·w1·cos φ = 1 to within an ε² (one Newton step). The scaling changes no direction,
/// only removes the norm error of the weights (without it slerp's norm misses the 2ε `slerp_norm`
/// target in double and long double; docs/interpolation.md), and is exactly 1 at t = 0 and t = 1.
template <class W> struct arc_weights { W w0, w1; };
template <class W>
GYRO_HD constexpr arc_weights<W> normalized_weights(W w0, W w1, W cos_phi) noexcept {
    const W g = (w0 * w0 + w1 * w1) + W(2) * (w0 * w1) * cos_phi;
    const W f = (W(3) - g) / W(2);
    return {w0 * f, w1 * f};
}

/// The shortest-arc slerp of unit float/double quaternions with the polynomial kernels, in double.
/// Every select picks between values computed unconditionally, so that loops if-convert.
template <class T>
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH quat<T> slerp_kernel(quat<T> a_, quat<T> b_,
                                                                  T t_) noexcept {
    const bool long_set = std::is_same_v<T, double>;
    using D = double;
    const auto a = quat<D>::from_wxyz(D(a_.w), D(a_.x), D(a_.y), D(a_.z));
    const auto b = quat<D>::from_wxyz(D(b_.w), D(b_.x), D(b_.y), D(b_.z));
    const D t = D(t_);
    // the hemisphere test in T, as everywhere in gyro (nlerp, slerp_fast, rotate_towards)
    const double sign = dot(a_, b_) < T(0) ? -1.0 : 1.0;
    const quat<double> c = b * sign;
    const quat<double> dm = a - c, dp = a + c;
    // tan(φ/2) = ‖a − c‖/‖a + c‖, φ ∈ [0, π/2] the angle between a and c on the 3-sphere;
    // atan by π/4 + atan((m − p)/(m + p)) above tan(π/8)
    const double nm = dot(dm, dm), np = dot(dp, dp);
    const double m = detail::sqrt(nm), p = detail::sqrt(np);
    const double z_small = m / p, z_big = (m - p) / (m + p);
    const bool big = m > 0.414213562373095048801688724209698079 * p; // tan(π/8)
    const double z = big ? z_big : z_small;
    const double off = big ? 0.785398163397448309615660845819875721 : 0.0;
    const double half = off + atan_kernel(z, long_set);
    // A zero end has no direction: NaN (selected, not branched), not a plausible non-unit blend.
    const double no_end = dot(a, a) > 0.0 && dot(b, b) > 0.0 ? 0.0 : quiet_nan<double>();
    const double phi = (half + half) + no_end;
    const double cos_phi = (np - nm) / (np + nm);
    const double sinc_phi = sinc_kernel(phi * phi, long_set);
    const double inv_phi = 1.0 / phi;
    const arc_weights<double> w =
        normalized_weights(sin_ratio_kernel(1.0 - t, phi, sinc_phi, inv_phi, long_set),
                           sin_ratio_kernel(t, phi, sinc_phi, inv_phi, long_set), cos_phi);
    return quat<T>::from_wxyz(
        static_cast<T>(w.w0 * a.w + w.w1 * c.w), static_cast<T>(w.w0 * a.x + w.w1 * c.x),
        static_cast<T>(w.w0 * a.y + w.w1 * c.y), static_cast<T>(w.w0 * a.z + w.w1 * c.z));
}

/// The great-circle interpolation from a to b as given (no hemisphere flip), for any scalar: the
/// angle φ ∈ [0, π] between a and b on the 3-sphere by 2·atan2(‖a − b‖, ‖a + b‖), the weights in
/// the sinc-ratio form τ·sinc(τφ)/sinc(φ). Undefined (huge weights) for antipodal a = −b.
template <class T>
GYRO_HD inline GYRO_CONSTEXPR_MATH quat<T> great_arc(quat<T> a, quat<T> b, T t) noexcept {
    const T m = norm(a - b), p = norm(a + b);
    const T no_end = dot(a, a) > T(0) && dot(b, b) > T(0) ? T(0) : quiet_nan<T>(); // a zero end
    const T phi = T(2) * detail::atan2(m, p) + no_end;
    const T y2 = detail::square(m / p); // tan²(φ/2)
    const T s = detail::sinc(phi);
    const T u = T(1) - t;
    const arc_weights<T> w = normalized_weights(
        u * detail::sinc(u * phi) / s, t * detail::sinc(t * phi) / s, (T(1) - y2) / (T(1) + y2));
    return quat<T>::from_wxyz(w.w0 * a.w + w.w1 * b.w, w.w0 * a.x + w.w1 * b.x,
                              w.w0 * a.y + w.w1 * b.y, w.w0 * a.z + w.w1 * b.z);
}

/// a.re·b.im − a.im·b.re, the sine part of b/a for complex slerp. For b = −a it is +0 exactly (the
/// two products are equal), so a half turn goes counter-clockwise (+π) — provided the compiler does
/// not contract one product into an fma, which ISO C++ mode (gyro's tests) does not do across the
/// parentheses below.
template <class T> GYRO_HD constexpr T cross_2d(complex<T> a, complex<T> b) noexcept {
    const T p = a.re * b.im, q = a.im * b.re;
    return p - q;
}

} // namespace detail

// ---- slerp --------------------------------------------------------------------------------------
/// Spherical linear interpolation of unit quaternions along the shortest arc: the rotation that
/// turns a fraction t of the way from a to b at constant angular speed, q(t) = a·(a⁻¹·b')^t with
/// b' = b, or −b when a·b < 0 (the same rotation, the other hemisphere).
///   - t = 0 gives a exactly; t = 1 gives b' exactly (b, or −b when a·b < 0).
///   - t outside [0, 1] extrapolates along the same great circle (t = 2 turns twice as far, t = −1
///     turns the other way); the error grows as |t|·θ·ε, the rounding of the angle tθ itself.
///   - Accuracy (unit inputs, tested against a reference in higher precision, docs/interpolation.md):
///     |‖q(t)‖ − 1| ≤ 2ε and |angle(a, q(t)) − t·angle(a, b)| ≤ 3ε for t in [0, 1], at every angle,
///     b = ±a, angles of 1e-8 rad and nearly opposite rotations included.
///   - Not renormalized: the result is as unit as the inputs are (the norm bound above holds
///     without it); NaN in any input gives NaN; zero inputs give NaN.
/// Algorithm: φ = 2·atan2(‖a − b'‖, ‖a + b'‖) (never acos of the dot product), weights
/// sin((1−t)φ)/sin φ and sin(tφ)/sin φ in the form t·sinc(tφ)/sinc(φ), exact at φ = 0. For float and
/// double atan and sinc are minimax polynomials, selected without branches (float is evaluated in
/// double; timings against glm::slerp in docs/interpolation.md). The result for a·b within rounding
/// of 0 depends on the sign of the rounded dot product: both arcs are then shortest.
/// GLM: glm::slerp(a, b, t) — equally accurate on unit inputs (docs/accuracy.md has both errors),
/// acos and three sin from libm, with an unnormalized lerp for a·b > 1 − ε.
template <class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH quat<T>
slerp(quat<T> a, quat<T> b, detail::id_t<T> t) noexcept {
    if constexpr (detail::has_slerp_kernel_v<T>) {
        return detail::slerp_kernel(a, b, t);
    } else {
        return detail::great_arc(a, dot(a, b) < T(0) ? -b : b, t);
    }
}

/// Slerp of unit complex numbers (2-D rotations) along the shorter way round: a·e^{itθ} with θ =
/// arg(b/a) ∈ (−π, π] (for b = −a, exactly half a turn, θ = +π: counter-clockwise). t = 0 gives a
/// and t = 1 gives b exactly; t outside [0, 1] extrapolates (t = 2: twice the turn). Unlike
/// quaternions, c and −c are different 2-D rotations, so nothing is flipped. Accuracy (unit inputs,
/// t in [0, 1]): |‖c(t)‖ − 1| ≤ 2ε and angle error ≤ 3ε, as asserted by the tests (float is
/// evaluated in double).
template <class T>
[[nodiscard]] GYRO_HD inline GYRO_CONSTEXPR_MATH complex<T> slerp(complex<T> a, complex<T> b,
                                                                  detail::id_t<T> t) noexcept {
    using W = detail::wider_t<T>;
    // t = 1 gives b exactly — for a finite a (x − x = 0); a NaN or infinite a takes the formula: NaN.
    if (detail::exact_eq(t, T(1)) && detail::is_zero((a.re - a.re) + (a.im - a.im))) return b;
    const complex<W> wa{W(a.re), W(a.im)}, wb{W(b.re), W(b.im)};
    const W theta = detail::atan2(detail::cross_2d(wa, wb), wa.re * wb.re + wa.im * wb.im);
    const W s = W(t) * theta;
    const complex<W> r = wa * complex<W>{detail::cos(s), detail::sin(s)};
    return {static_cast<T>(r.re), static_cast<T>(r.im)};
}

/// Normalized linear interpolation along the shortest arc: normalize((1 − t)·a + t·b'), b' = ±b as
/// in slerp. Cheaper than slerp, the same path, but not at constant speed: the angle from a is off
/// by up to 0.142 rad (8.1°) for t in [0, 1] over all pairs (0.016 rad up to 90° apart), and
/// nlerp(a, b, 0) is normalize(a) (for finite b; a −0 component of a may come out +0). For t in
/// [0, 1]. Unit or non-unit inputs; zero gives NaN, and so does NaN in a, b or t (t = 0 included).
/// Evaluated in T with normalize()'s one square root and reciprocal (|‖result‖ − 1| ≤ 2ε).
/// GLM has no nlerp (glm::lerp does not normalize).
template <class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH quat<T>
nlerp(quat<T> a, quat<T> b, detail::id_t<T> t) noexcept {
    // t·b is formed while the dot product is still being computed, and negated afterwards (exact):
    // a select of t itself would put the select, and a broadcast, on the critical path.
    const T u = T(1) - t;
    const quat<T> tb = quat<T>::from_wxyz(t * b.w, t * b.x, t * b.y, t * b.z);
    const quat<T> r = dot(a, b) < T(0) ? -tb : tb;
    return normalize(
        quat<T>::from_wxyz(u * a.w + r.w, u * a.x + r.x, u * a.y + r.y, u * a.z + r.z));
}

namespace detail {
/// sin(τφ')/sin(φ') for the half-interval angle φ' ≤ π/4, as a polynomial in x − 1 = cos φ' − 1 and
/// τ² with the structure of Eberly's series (2011): the exact expansion is Σ cᵢ(τ)(x − 1)ⁱ with
/// c₀ = τ, cᵢ = cᵢ₋₁·(τ² − i²)/(i(2i + 1)), i.e. nested factors (uᵢτ² − vᵢ) with uᵢ = 1/(i(2i + 1)),
/// vᵢ = i/(2i + 1). gyro keeps six terms and refits the ten coefficients uᵢ, vᵢ (Nelder–Mead on the
/// worst angle error over φ' ∈ [0, π/4] × τ ∈ [0, 1], the factor u₁(τ² − 1) kept so that τ = 1 gives
/// exactly 1): truncation error 1.3e-9 rad, against 3.2e-8 for the series with Eberly's single
/// correction of the last term and 1.2e-8 for the plain series.
template <class T> GYRO_HD constexpr T slerp_series(T tau, T xm1) noexcept {
    const T tt = tau * tau;
    T acc = T(1) + xm1 * (tt * T(-0.011413204292399547) - T(0.65058476156038347));
    acc = T(1) + xm1 * (tt * T(0.038598937853850906) - T(0.4291432362855031)) * acc;
    acc = T(1) + xm1 * (tt * T(0.046169191095801913) - T(0.42841934093761302)) * acc;
    acc = T(1) + xm1 * (tt * T(0.1000602100205738) - T(0.4000562823135192)) * acc;
    acc = T(1) + xm1 * ((tt - T(1)) * T(0.33333195026262274)) * acc;
    return tau * acc;
}
} // namespace detail

/// A fast approximation of slerp for t in [0, 1]: only multiplications, additions and selects (no
/// division, sqrt or libm call), so loops over arrays vectorize. Shortest arc like slerp.
/// The arc is split at its midpoint m = (a + b')/‖a + b'‖ (1/‖a + b'‖ from a quadratic guess and
/// two Newton steps, three for double) and the half of the arc that contains t is interpolated with
/// a six-term polynomial in cos φ' − 1 and t² for the exact weights sin(tφ')/sin φ' (Eberly's series
/// structure, coefficients refitted for the halved angle φ' ≤ π/4); the weights' norm error is then
/// removed as in slerp. Tested over a dense sweep of every angle 0…π and t in [0, 1]
/// (tests/interpolate_property_test.cpp; the error table is in docs/interpolation.md): angle error
/// ≤ 3e-7 rad (float, where the roundings of float arithmetic dominate the polynomial's error) and
/// ≤ 1.5e-9 rad (double); |‖q‖ − 1| ≤ 3ε (float), ≤ 16ε (double). t = 0 gives a, t = 1 gives b', and t = ½ the midpoint, exactly, as in slerp. Unit inputs;
/// t outside [0, 1] is a precondition violation (the error grows quickly). Much faster than GLM's
/// slerp in loops, being branch-free (timings in docs/interpolation.md). GLM has no equivalent (glm::fastMix is an
/// unnormalized lerp).
template <class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE constexpr quat<T> slerp_fast(quat<T> a, quat<T> b,
                                                                    detail::id_t<T> t) noexcept {
    GYRO_ASSERT(!(t < T(0) || t > T(1)), "slerp_fast: t must be in [0, 1]");
    // Component-wise selects of values computed unconditionally: loops if-convert and vectorize.
    const T d = dot(a, b);
    const T sign = d < T(0) ? T(-1) : T(1);
    const quat<T> c = b * sign;
    const T x = d * sign;
    // r = 1/‖a + c‖ = 1/sqrt(2 + 2x), s in [2, 4]: minimax quadratic guess, Newton steps.
    const T s = T(2) + (x + x);
    T r = T(1.11697201495344310) + s * (T(-0.258274760474349700) + s * T(0.0261075477574827227));
    r = r * (T(1.5) - (T(0.5) * s) * (r * r));
    r = r * (T(1.5) - (T(0.5) * s) * (r * r));
    if constexpr (std::numeric_limits<T>::digits > 24) r = r * (T(1.5) - (T(0.5) * s) * (r * r));
    const quat<T> m = (a + c) * r;
    const T xm1 = (T(1) + x) * r - T(1); // cos(φ/2) − 1, φ/2 the half-interval angle
    const bool lower = t < T(0.5);
    const T tau = lower ? t + t : (t + t) - T(1);
    // the weights' norm error removed as in slerp (cos φ' = xm1 + 1): exact at τ = 0 and 1
    const T w0 = detail::slerp_series(T(1) - tau, xm1), w1 = detail::slerp_series(tau, xm1);
    const T g = (w0 * w0 + w1 * w1) + T(2) * (w0 * w1) * (xm1 + T(1));
    const T f = (T(3) - g) * T(0.5);
    const T v0 = w0 * f, v1 = w1 * f;
    // lower half: v0·a + v1·m; upper half: v0·m + v1·c
    const T ka = lower ? v0 : T(0), km = lower ? v1 : v0, kc = lower ? T(0) : v1;
    return quat<T>::from_wxyz(ka * a.w + km * m.w + kc * c.w, ka * a.x + km * m.x + kc * c.x,
                              ka * a.y + km * m.y + kc * c.y, ka * a.z + km * m.z + kc * c.z);
}

// ---- keyframe splines ---------------------------------------------------------------------------
/// Flips the sign of keyframes so that consecutive ones are in the same hemisphere: afterwards
/// dot(q[i−1], q[i]) ≥ 0 for every i (q[0] is kept). Each q[i] stays the same rotation; only the
/// representative changes. Run this before building a squad spline or interpolating keyframes with
/// functions that do not flip themselves. count = 0 or 1 does nothing.
template <class T> GYRO_HD constexpr void make_continuous(quat<T>* q, std::size_t count) noexcept {
    for (std::size_t i = 1; i < count; ++i)
        if (dot(q[i - 1], q[i]) < T(0)) q[i] = -q[i];
}
#if GYRO_HAS_SPAN
template <class T> GYRO_HD constexpr void make_continuous(std::span<quat<T>> q) noexcept {
    make_continuous(q.data(), q.size());
}
/// make_continuous(v) for any contiguous range of (non-const) quat<T>: std::vector, std::array, a C
/// array.
template <class R,
          class T = typename detail::quat_pointee<decltype(std::data(std::declval<R&>()))>::type,
          class = std::enable_if_t<
              !std::is_const_v<std::remove_pointer_t<decltype(std::data(std::declval<R&>()))>>>>
constexpr void make_continuous(R& q) noexcept {
    make_continuous(std::span<quat<T>>(q));
}
#endif

/// The inner control point ("tangent") of keyframe `cur` for squad, from its neighbours:
///   s = cur·exp(−(log(cur⁻¹·next) + log(cur⁻¹·prev))/4),
/// with each relative rotation taken the short way (so the result does not depend on the signs of
/// prev and next, and lies in cur's hemisphere). Unit inputs. Squad through keyframes qᵢ with these
/// tangents sᵢ is C¹ at the keyframes. At the ends of an open sequence use prev = cur (or next =
/// cur). GLM: glm::intermediate(prev, cur, next) (equal for hemisphere-continuous keyframes).
template <class T>
[[nodiscard]] GYRO_HD inline GYRO_CONSTEXPR_MATH quat<T> squad_tangent(quat<T> prev, quat<T> cur,
                                                                       quat<T> next) noexcept {
    const quat<T> inv = conjugate(cur);
    quat<T> rn = inv * next, rp = inv * prev;
    if (rn.w < T(0)) rn = -rn;
    if (rp.w < T(0)) rp = -rp;
    const quat<T> l = (log(rn) + log(rp)) * T(-0.25);
    return cur * exp(quat<T>::from_scalar_vector(T(0), l.vec()));
}

/// Spherical cubic ("squad") interpolation between keyframes q0 and q1 with their squad_tangent()
/// control points s0 and s1: slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t)), where the three
/// inner interpolations follow the great circles of the points as given (no hemisphere flips:
/// a flip inside would break the curve). If dot(q0, q1) < 0, q1 and s1 are negated first (the same
/// rotations), so the segment takes the short way like slerp; for continuity across segments,
/// still make the whole sequence continuous first. t = 0 gives q0, t = 1 gives (±)q1 (to rounding).
/// For t in [0, 1]. GLM: glm::squad(q0, q1, s0, s1, t) (equal for continuous keyframes).
template <class T>
[[nodiscard]] GYRO_HD inline GYRO_CONSTEXPR_MATH quat<T>
squad(quat<T> q0, quat<T> q1, quat<T> s0, quat<T> s1, detail::id_t<T> t) noexcept {
    if (dot(q0, q1) < T(0)) {
        q1 = -q1;
        s1 = -s1;
    }
    const quat<T> p = detail::great_arc(q0, q1, t);
    const quat<T> s = detail::great_arc(s0, s1, t);
    return detail::great_arc(p, s, T(2) * t * (T(1) - t));
}

/// The two squad control points of a keyframe: `incoming` for the segment that ends at the key
/// (squad's s1 there), `outgoing` for the segment that starts at it (squad's s0).
template <class T> struct squad_tangents { quat<T> incoming, outgoing; };

/// Kochanek–Bartels control points of keyframe `cur` for squad: tension τ (1: tight, −1: round),
/// continuity c (0: C¹ at the key; ≠ 0: a corner, incoming ≠ outgoing) and bias b (+1: the tangent
/// follows the previous segment, −1: the next). In the tangent space at cur, with
/// L_n = log(cur⁻¹·next), L_p = log(cur⁻¹·prev) (quaternion logs, each the short way) and the
/// chords d_prev = −L_p, d_next = L_n, the tangents are
///   T_out = (1−τ)(1+b)(1−c)/2 · d_prev + (1−τ)(1−b)(1+c)/2 · d_next,
///   T_in  = (1−τ)(1+b)(1+c)/2 · d_prev + (1−τ)(1−b)(1−c)/2 · d_next,
/// and squad's derivative at the key (q′ = q·(L + 2·log(q⁻¹·s)) per unit segment parameter) equals
/// them for outgoing = cur·exp((T_out − L_n)/2), incoming = cur·exp(−(T_in + L_p)/2). With
/// (0, 0, 0) both are the Catmull–Rom tangent and equal squad_tangent(prev, cur, next) bit for bit
/// (the weights are ½ exactly). Each segment is parameterized on [0, 1] as squad is (uniform key
/// spacing); unit inputs.
template <class T>
[[nodiscard]] GYRO_HD inline GYRO_CONSTEXPR_MATH squad_tangents<T>
kochanek_bartels_tangents(quat<T> prev, quat<T> cur, quat<T> next, detail::id_t<T> tension,
                          detail::id_t<T> continuity, detail::id_t<T> bias) noexcept {
    const quat<T> inv = conjugate(cur);
    quat<T> rn = inv * next, rp = inv * prev;
    if (rn.w < T(0)) rn = -rn;
    if (rp.w < T(0)) rp = -rp;
    const quat<T> ln = log(rn), lp = log(rp);
    const T k = (T(1) - tension) / T(2);
    // weights of L_p and L_n in −(T − L_n)/2 … written as −(wp·L_p + wn·L_n)/2
    const T p_out = k * (T(1) + bias) * (T(1) - continuity);
    const T n_out = T(1) - k * (T(1) - bias) * (T(1) + continuity);
    const T p_in = T(1) - k * (T(1) + bias) * (T(1) + continuity);
    const T n_in = k * (T(1) - bias) * (T(1) - continuity);
    const quat<T> lo = (ln * n_out + lp * p_out) * T(-0.5);
    const quat<T> li = (ln * n_in + lp * p_in) * T(-0.5);
    return {cur * exp(quat<T>::from_scalar_vector(T(0), li.vec())),
            cur * exp(quat<T>::from_scalar_vector(T(0), lo.vec()))};
}

// ---- motion -------------------------------------------------------------------------------------
/// Turns `from` towards `to` by at most max_angle radians of rotation (shortest arc): returns `to`
/// itself when angle(from, to) ≤ max_angle, else slerp(from, to, max_angle/angle(from, to)), which
/// is exactly max_angle away from `from` (within 3ε). It neither overshoots nor snaps: the angle is
/// 4·atan2(‖a − b‖, ‖a + b‖), accurate for tiny angles (acos-based versions stop short or jump for
/// angles below ~1e-3 rad in float). max_angle ≤ 0 returns `from`. NaN in, NaN out. Unit inputs.
template <class T>
[[nodiscard]] GYRO_HD inline GYRO_CONSTEXPR_MATH quat<T>
rotate_towards(quat<T> from, quat<T> to, detail::id_t<T> max_angle) noexcept {
    const T theta = angle(from, to);
    if (detail::is_nan(theta) || detail::is_nan(max_angle)) {
        const T nan = detail::quiet_nan<T>();
        return quat<T>::from_wxyz(nan, nan, nan, nan);
    }
    if (theta <= max_angle) return to;
    if (!(max_angle > T(0))) return from;
    return slerp(from, to, max_angle / theta);
}

/// The constant world-frame angular velocity ω_w (radians per unit time, in world coordinates)
/// that turns orientation q0 into q1 in time dt, along the shortest arc: the rotation vector of
/// q1·q0⁻¹, divided by dt. |ω_w|·dt is in [0, π]. Inverse of integrate_world(). Unit q0, q1;
/// dt ≠ 0 (dt = 0 gives ±∞ or NaN). The absolute error of ω_w·dt is a few ε (so its relative error
/// grows as ε/(|ω|dt) for tiny steps: the relative rotation of two rounded orientations).
template <class T>
[[nodiscard]] GYRO_HD inline GYRO_CONSTEXPR_MATH vec3<T>
angular_velocity_world(quat<T> q0, quat<T> q1, detail::id_t<T> dt) noexcept {
    return to_rotation_vector(q1 * conjugate(q0)) / dt;
}
/// The constant body-frame angular velocity ω_b (in the coordinates of the moving body) that turns
/// q0 into q1 in time dt: the rotation vector of q0⁻¹·q1, divided by dt; ω_w = rotate(q0, ω_b).
/// Inverse of integrate_body(). Same contract as angular_velocity_world().
template <class T>
[[nodiscard]] GYRO_HD inline GYRO_CONSTEXPR_MATH vec3<T>
angular_velocity_body(quat<T> q0, quat<T> q1, detail::id_t<T> dt) noexcept {
    return to_rotation_vector(conjugate(q0) * q1) / dt;
}
namespace detail {
/// One Newton step towards norm 1 of a nearly unit p: p·(1 − d/2) = p·(3 − ‖p‖²)/2 with
/// d = ‖p‖² − 1 (an exact subtraction). For ‖p‖² = 1 + d the result's norm is 1 − 3d²/8 + O(d³)
/// plus one rounding, so errors of a few ε are removed instead of accumulating. Only for
/// |d| ≤ 1/64: a quaternion far from unit (a caller's non-unit q, NaN) is returned unchanged.
template <class T> GYRO_HD constexpr quat<T> renormalize_step(quat<T> p) noexcept {
    const T d = dot(p, p) - T(1);
    if (!(d <= T(1) / T(64) && d >= -T(1) / T(64))) return p;
    return p * (T(1) - d / T(2));
}
template <class T> GYRO_HD constexpr bool is_zero_vector(vec3<T> v) noexcept {
    return is_zero(v.x) && is_zero(v.y) && is_zero(v.z);
}
} // namespace detail

/// The orientation after turning q for time dt at the constant world-frame angular velocity ω_w:
/// exp(ω_w·dt/2)·q, exact for constant ω (no first-order drift as with q + ½ω q dt). Keeps q's
/// hemisphere for |ω|dt < π. Unit q. Renormalized at every step by one Newton step
/// p·(3 − ‖p‖²)/2 (4 multiplications and 4 additions, no square root): without it the product's
/// rounding makes ‖q‖ drift linearly with the number of steps; with it |‖q‖ − 1| stays within 2ε
/// however many steps are taken (tested over 10⁵ steps). The correction only rescales, so the
/// rotation is unchanged by it. ω·dt = 0 (ω = 0 or dt = 0) returns q exactly, signed zeros
/// included; a non-unit q (|‖q‖² − 1| > 1/64) is not rescaled.
template <class T>
[[nodiscard]] GYRO_HD inline GYRO_CONSTEXPR_MATH quat<T>
integrate_world(quat<T> q, vec3<T> omega_world, detail::id_t<T> dt) noexcept {
    const vec3<T> v = omega_world * dt;
    if (detail::is_zero_vector(v)) return q;
    return detail::renormalize_step(quat<T>::from_rotation_vector(v) * q);
}
/// The orientation after turning q for time dt at the constant body-frame angular velocity ω_b:
/// q·exp(ω_b·dt/2). Same contract as integrate_world(), the renormalization included.
template <class T>
[[nodiscard]] GYRO_HD inline GYRO_CONSTEXPR_MATH quat<T>
integrate_body(quat<T> q, vec3<T> omega_body, detail::id_t<T> dt) noexcept {
    const vec3<T> v = omega_body * dt;
    if (detail::is_zero_vector(v)) return q;
    return detail::renormalize_step(q * quat<T>::from_rotation_vector(v));
}

} // namespace gyro
