// gyro/scalar.hpp — constants and the scalar helpers the rest of gyro is built on.
//
// Every gyro template works for float, double, long double and for a user-defined scalar that
// provides +, -, *, /, comparisons, a specialization of std::numeric_limits, and the functions
// sqrt, abs, sin, cos, atan2, exp, log, pow, signbit found by argument-dependent lookup (a dual number for
// automatic differentiation, say). gyro never calls std:: math directly outside this header: the
// wrappers in gyro::detail are the one place that decides how a function is evaluated.
//
// Angles are in radians everywhere in gyro.
//
// Includes: config.hpp, detail/constexpr_math.hpp, <cmath>, <limits>, <type_traits>.
#pragma once

#include "config.hpp"
#include "detail/constexpr_math.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

namespace gyro {

/// π, rounded to the nearest value of T.
template <class T> inline constexpr T pi = static_cast<T>(3.141592653589793238462643383279502884L);
/// 2π and π/2, rounded to the nearest value of T.
template <class T>
inline constexpr T two_pi = static_cast<T>(6.283185307179586476925286766559005768L);
template <class T>
inline constexpr T half_pi = static_cast<T>(1.570796326794896619231321691639751442L);

/// The machine epsilon of T (2⁻²³ for float, 2⁻⁵² for double): the unit gyro states accuracy in.
template <class T> [[nodiscard]] GYRO_HD constexpr T epsilon() noexcept;

namespace detail {
/// The scalar an angle argument of type T is computed in: double for an integer type (so that
/// radians(90) is radians(90.0), not 90 · int(π/180) = 0), T itself otherwise.
template <class T> using angle_scalar_t = std::conditional_t<std::is_integral_v<T>, double, T>;
} // namespace detail

/// Degrees to radians and back (one rounding each; for angles whose 90° multiples must be exact,
/// use the degree-based constructors of the higher layers). An integer argument is converted to
/// double first: radians(90) == radians(90.0), a double.
template <class T>
[[nodiscard]] GYRO_HD constexpr detail::angle_scalar_t<T> radians(T degrees) noexcept {
    using F = detail::angle_scalar_t<T>;
    return F(degrees) * (pi<F> / F(180));
}
template <class T>
[[nodiscard]] GYRO_HD constexpr detail::angle_scalar_t<T> degrees(T radians) noexcept {
    using F = detail::angle_scalar_t<T>;
    return F(radians) * (F(180) / pi<F>);
}

namespace detail {

// A non-deduced context: `operator*(id_t<T> s, vec3<T> v)` deduces T from v alone, so `2.0 * v`
// works for vec3<float> too.
template <class T> struct type_identity { using type = T; };
template <class T> using id_t = typename type_identity<T>::type;

// ---- math wrappers: unqualified calls so that ADL finds a user scalar's functions -------------
// During constant evaluation (C++20, GYRO_HAS_CONSTEXPR_MATH) float, double and long double go to
// gyro's constexpr math instead; at run time nothing changes.
GYRO_HD constexpr bool in_constant_evaluation() noexcept {
#if GYRO_HAS_CONSTEXPR_MATH
    return __builtin_is_constant_evaluated(); // std::is_constant_evaluated(), callable from device code
#else
    return false;
#endif
}
template <class T>
inline constexpr bool use_constexpr_math_v = GYRO_HAS_CONSTEXPR_MATH&& std::is_floating_point_v<T>;

template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T sqrt(T x) noexcept {
    if constexpr (use_constexpr_math_v<T>)
        if (in_constant_evaluation()) return cx::sqrt(x);
    using std::sqrt;
    return sqrt(x);
}
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T abs(T x) noexcept {
    if constexpr (use_constexpr_math_v<T>)
        if (in_constant_evaluation()) return cx::abs(x);
    using std::abs;
    return abs(x);
}
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T sin(T x) noexcept {
    if constexpr (use_constexpr_math_v<T>)
        if (in_constant_evaluation()) return cx::sin(x);
    using std::sin;
    return sin(x);
}
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T cos(T x) noexcept {
    if constexpr (use_constexpr_math_v<T>)
        if (in_constant_evaluation()) return cx::cos(x);
    using std::cos;
    return cos(x);
}
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T atan2(T y, T x) noexcept {
    if constexpr (use_constexpr_math_v<T>)
        if (in_constant_evaluation()) return cx::atan2(y, x);
    using std::atan2;
    return atan2(y, x);
}
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T exp(T x) noexcept {
    if constexpr (use_constexpr_math_v<T>)
        if (in_constant_evaluation()) return cx::exp(x);
    using std::exp;
    return exp(x);
}
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T log(T x) noexcept {
    if constexpr (use_constexpr_math_v<T>)
        if (in_constant_evaluation()) return cx::log(x);
    using std::log;
    return log(x);
}
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T pow(T x, T y) noexcept {
    if constexpr (use_constexpr_math_v<T>)
        if (in_constant_evaluation()) return cx::pow(x, y);
    using std::pow;
    return pow(x, y);
}
/// True for negative x, −0 and −∞ (std::signbit, found by ADL for a user scalar).
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH bool signbit(T x) noexcept {
    if constexpr (use_constexpr_math_v<T>)
        if (in_constant_evaluation()) return cx::signbit(x);
    using std::signbit;
    return signbit(x);
}

// ---- polynomial atan for float results ----------------------------------------------------------
// The minimax polynomials were fitted for gyro (Lawson's iteration for the weighted minimax
// problem, 50 digits); the "short" set is accurate to 2^-30 (enough for a float result), the "long"
// set to 2^-59. slerp (interpolate.hpp) and the float Euler conversions (euler.hpp) use them.
/// atan(z) for |z| ≤ tan(π/8) ≈ 0.4142: z + z·u·P(u), u = z², P in Estrin's form (shorter
/// dependency chains than Horner's). Relative error 2^-30.5 (short set) and 2^-59.4 (long) before
/// rounding.
/// D is double or a SIMD vector of doubles (the batch slerp of batch.hpp evaluates the same
/// polynomials on whole registers). Always inlined: an out-of-line copy for a vector type could be
/// shared between translation units built for different instruction sets.
template <class D> GYRO_HD GYRO_FORCEINLINE constexpr D atan_kernel(D z, bool long_set) noexcept {
    const D u = z * z, u2 = u * u, u4 = u2 * u2;
    if (long_set) {
        const D c01 = -0.3333333333333319616 + 0.1999999999995324621 * u;
        const D c23 = -0.1428571428016645725 + 0.1111111078215027582 * u;
        const D c45 = -0.09090897725126517094 + 0.07692059715358614473 * u;
        const D c67 = -0.06663099181698070538 + 0.05847859121883165957 * u;
        const D c89 = -0.05039189779502351841 + 0.03806212427824549331 * u;
        const double c10 = -0.01790502318549713579;
        const D lo = c01 + c23 * u2, mid = c45 + c67 * u2, hi = c89 + c10 * u2;
        const D p = (lo + mid * u4) + hi * (u4 * u4);
        return z + z * (u * p);
    }
    const D c01 = -0.3333331518799089477 + 0.1999847148390087870 * u;
    const D c23 = -0.1424353282426969199 + 0.1059381027571204904 * u;
    const D p = (c01 + c23 * u2) - 0.06078213407247004140 * u4;
    return z + z * (u * p);
}
/// atan2(y, x) in double for a result that is rounded to float afterwards (the float Euler
/// conversions, which work in double): the octant by comparisons, then π/4 + atan((n − d)/(n + d))
/// or atan(n/d) (n ≤ d the smaller and larger of |x|, |y|) by atan_kernel's long set, without a
/// branch. Within a few double ulps of atan2 — far below half a float ulp, so the float result is
/// the one libm's atan2 would give, up to the rare double rounding — at a fraction of its cost.
/// The signs of zero as atan2: (±0, +0) → ±0, (±0, −0) → ±π; NaN gives NaN. For finite
/// arguments (two infinities give NaN, not ±π/4).
GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH double atan2_for_float(double y, double x) noexcept {
    const double ax = abs(x), ay = abs(y);
    const bool swap = ay > ax;
    const double n = swap ? ax : ay, d = swap ? ay : ax;
    const bool big = n > 0.414213562373095048801688724209698079 * d; // tan(π/8)
    const double z_small = d > 0.0 ? n / d : n * d; // 0 for (0, 0), NaN for a NaN d
    const double z_big = (n - d) / (n + d);
    double a = (big ? 0.785398163397448309615660845819875721 : 0.0) +
               atan_kernel(big ? z_big : z_small, true);
    a = swap ? 1.57079632679489661923132169163975144 - a : a;
    a = signbit(x) ? 3.14159265358979323846264338327950288 - a : a;
    return signbit(y) ? -a : a;
}

// numeric_limits values as variables: CUDA device code may read a constexpr variable, but calling
// numeric_limits' (host) member functions from it needs --expt-relaxed-constexpr.
template <class T> inline constexpr T epsilon_v = std::numeric_limits<T>::epsilon();
template <class T> inline constexpr T max_v = std::numeric_limits<T>::max();
template <class T> inline constexpr T min_normal_v = std::numeric_limits<T>::min();
template <class T> inline constexpr T quiet_nan_v = std::numeric_limits<T>::quiet_NaN();
template <class T> inline constexpr T infinity_v = std::numeric_limits<T>::infinity();
/// The largest finite T.
template <class T> GYRO_HD constexpr T max_finite() noexcept { return max_v<T>; }

// ---- small exact helpers ---------------------------------------------------------------------
// Exact comparisons where gyro means them (a zero, an exact identity, an exact round trip): == in
// the one place where -Wfloat-equal is silenced, so that users' builds with it stay clean.
#if defined(__GNUC__) || defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wfloat-equal"
#endif
/// a == b exactly (IEEE: +0 == −0, NaN equals nothing).
template <class T> GYRO_HD constexpr bool exact_eq(const T& a, const T& b) noexcept {
    return a == b;
}
/// x == 0 exactly (+0 or −0).
template <class T> GYRO_HD constexpr bool is_zero(const T& x) noexcept { return x == T(0); }
#if defined(__GNUC__) || defined(__clang__)
#pragma GCC diagnostic pop
#endif
/// x.cast<U>() for any gyro value type: the internal spelling of the one widen/narrow conversion.
template <class U, class X> GYRO_HD constexpr auto cast_to(const X& x) noexcept {
    return x.template cast<U>();
}
template <class T> GYRO_HD constexpr T max_of(T a, T b) noexcept { return a < b ? b : a; }
template <class T> GYRO_HD constexpr T min_of(T a, T b) noexcept { return b < a ? b : a; }
template <class T> GYRO_HD constexpr T clamp(T x, T lo, T hi) noexcept {
    return x < lo ? lo : (hi < x ? hi : x);
}
template <class T> GYRO_HD constexpr T square(T x) noexcept { return x * x; }
template <class T> GYRO_HD constexpr bool is_nan(T x) noexcept { return !exact_eq(x, x); }
template <class T> GYRO_HD constexpr T quiet_nan() noexcept { return quiet_nan_v<T>; }
template <class T> GYRO_HD constexpr T infinity() noexcept { return infinity_v<T>; }
/// +1 for x ≥ +0, −1 for x < 0 or x = −0 (only the sign matters, so −0 counts as negative).
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T sign_of(T x) noexcept {
    return detail::signbit(x) ? T(-1) : T(1);
}

// A sum of squares s is "safe" when computing it lost nothing to underflow or overflow:
// s ≥ min/ε (squares that underflowed weigh less than ε·s) and s finite.
template <class T> GYRO_HD constexpr T safe_square_sum_min() noexcept {
    return min_normal_v<T> / epsilon_v<T>;
}
template <class T> GYRO_HD constexpr bool is_safe_square_sum(T s) noexcept {
    return s >= safe_square_sum_min<T>() && s <= max_v<T>;
}

/// 1/ε², a power of two for binary floating point (2⁴⁶ for float): multiplying by it is exact and
/// lifts every subnormal number far into the normal range.
template <class T> GYRO_HD constexpr T subnormal_lift() noexcept {
    return T(1) / (epsilon_v<T> * epsilon_v<T>);
}
/// v·(1/ε²) when its sum of squares s is below the safe range (zero included), else v. The norm of
/// tiny or subnormal components is itself subnormal and has lost digits (‖(14, 30, 42, 36)·2⁻¹⁴⁹‖
/// rounds to 64·2⁻¹⁴⁹, 0.7% off); after the exact lift it is a normal number with all of them, so
/// v/‖v‖ is accurate at every scale. V is anything with V * T (vec2, vec3, quat, complex).
/// The other way round, when s overflowed (s = +∞) v is multiplied by the power of two min_normal
/// (2⁻¹²⁶ for float): finite components as large as max then have a finite norm (≤ 4·√n), so a
/// finite v of huge norm still normalizes; infinite components stay infinite.
template <class V, class T> GYRO_HD constexpr V lift_if_tiny(V v, T s) noexcept {
    return s < safe_square_sum_min<T>() ? v * subnormal_lift<T>()
                                        : (s > max_v<T> ? v * min_normal_v<T> : v);
}

/// The scalar in which a few accuracy-critical formulas are evaluated: double for float, T itself
/// otherwise. angle(a, b) of two float quaternions, evaluated in float, loses several ulp to the
/// roundings of a ± b and of two norms; evaluated in double, what remains is essentially the final
/// rounding to float (docs/accuracy.md).
template <class T> struct wider { using type = T; };
template <> struct wider<float> { using type = double; };
template <class T> using wider_t = typename wider<T>::type;

/// 2^e for an int e, by exact repeated squaring (for the constants below; evaluated at compile time).
template <class T> GYRO_HD constexpr T exp2_int(int e) noexcept {
    T r(1), b = e < 0 ? T(0.5) : T(2);
    for (int n = e < 0 ? -e : e; n > 0; n /= 2) {
        if (n % 2 == 1) r = r * b;
        if (n > 1) b = b * b;
    }
    return r;
}
// The powers of two scaled_norm() multiplies by. Up: the smallest subnormal times it squares to at
// least min/ε, while everything below the safe range stays finite when squared (2⁹⁸ for float).
// Down: the largest finite value times it squares to less than max/4 (2⁻⁶⁶ for float).
template <class T>
inline constexpr T norm_scale_up_v = exp2_int<T>(
    (3 * std::numeric_limits<T>::digits - std::numeric_limits<T>::min_exponent - 1) / 2);
template <class T>
inline constexpr T norm_scale_down_v = exp2_int<T>(-(std::numeric_limits<T>::max_exponent / 2 + 2));

/// The Euclidean norm of n numbers without spurious overflow or underflow: the arguments are
/// multiplied by an exact power of two that brings their sum of squares into the safe range, and
/// the root divided by it — the same roundings as the fast path, so the same accuracy at every
/// scale (dividing by the largest magnitude instead costs one more rounding per term).
/// NaN if any argument is NaN, otherwise +∞ if any is infinite (or the norm exceeds max). This is
/// the slow path of length()/norm(); the fast path is sqrt of the plain sum of squares when that
/// sum is safe.
template <class T, class... Ts>
GYRO_HD GYRO_CONSTEXPR_MATH T scaled_norm(T first, Ts... rest) noexcept {
    T s = square(first);
    ((s = s + square(rest)), ...);
    // All zero: return the (zero) sum of squares itself rather than sqrt(0), so a derivative-carrying
    // scalar gets the one-sided limit 0 instead of ∞·0 = NaN. (s can also be 0 for tiny non-zero
    // arguments whose squares underflow: those are rescaled below.)
    if (is_zero(first) && (is_zero(rest) && ...)) return s;
    const T k = s < safe_square_sum_min<T>() ? norm_scale_up_v<T>
                : s > max_v<T>               ? norm_scale_down_v<T>
                                             : T(1); // already safe (or NaN)
    T t = square(first * k);
    ((t = t + square(rest * k)), ...);
    return sqrt(t) / k;
}

/// sin(x)/x, exact 1 at x = 0 (for |x| < ε^(1/2)·… the quotient rounds to 1 anyway).
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T sinc(T x) noexcept {
    return is_zero(x) ? T(1) : sin(x) / x;
}

} // namespace detail

template <class T> [[nodiscard]] GYRO_HD constexpr T epsilon() noexcept {
    return detail::epsilon_v<T>;
}

} // namespace gyro
