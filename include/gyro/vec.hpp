// gyro/vec.hpp — vec2<T> and vec3<T>: the small vector algebra gyro needs, nothing more.
//
// Plain aggregates-with-constructors: `vec3<float>{1, 2, 3}`; the default is the zero vector.
// Memory layout is exactly x, y(, z) with no padding, so arrays can be shared with GLM/Eigen/C.
// length() never overflows or underflows for huge or tiny components; normalize() of the zero
// vector is NaN (try_normalize() gives std::nullopt instead).
//
// Includes: scalar.hpp, <optional>.
#pragma once

#include "scalar.hpp"

#include <optional>

namespace gyro {

template <class T> struct vec2 {
    T x{0}, y{0};

    constexpr vec2() noexcept = default; // defaulted: host and device alike under CUDA
    GYRO_HD constexpr vec2(T x_, T y_) noexcept : x(x_), y(y_) {}
    /// Loads p[0], p[1] as x, y. p must point to at least two T.
    [[nodiscard]] GYRO_HD static constexpr vec2 from_xy(const T* p) noexcept {
        return {p[0], p[1]};
    }

    [[nodiscard]] GYRO_HD constexpr T& operator[](int i) noexcept { return i == 0 ? x : y; }
    [[nodiscard]] GYRO_HD constexpr const T& operator[](int i) const noexcept {
        return i == 0 ? x : y;
    }
    /// The same value in another scalar type, each component converted with static_cast<U> (one
    /// rounding when U is narrower; exact when wider). gyro's only widen/narrow conversion.
    template <class U> [[nodiscard]] GYRO_HD constexpr vec2<U> cast() const noexcept {
        return {static_cast<U>(x), static_cast<U>(y)};
    }
};

template <class T> struct vec3 {
    T x{0}, y{0}, z{0};

    constexpr vec3() noexcept = default;
    GYRO_HD constexpr vec3(T x_, T y_, T z_) noexcept : x(x_), y(y_), z(z_) {}
    /// Loads p[0], p[1], p[2] as x, y, z. p must point to at least three T.
    [[nodiscard]] GYRO_HD static constexpr vec3 from_xyz(const T* p) noexcept {
        return {p[0], p[1], p[2]};
    }

    [[nodiscard]] GYRO_HD constexpr T& operator[](int i) noexcept {
        return i == 0 ? x : (i == 1 ? y : z);
    }
    [[nodiscard]] GYRO_HD constexpr const T& operator[](int i) const noexcept {
        return i == 0 ? x : (i == 1 ? y : z);
    }
    /// The same value in another scalar type, each component converted with static_cast<U> (one
    /// rounding when U is narrower; exact when wider). gyro's only widen/narrow conversion.
    template <class U> [[nodiscard]] GYRO_HD constexpr vec3<U> cast() const noexcept {
        return {static_cast<U>(x), static_cast<U>(y), static_cast<U>(z)};
    }
};

// ---- vec2 -------------------------------------------------------------------------------------
template <class T>
[[nodiscard]] GYRO_HD constexpr vec2<T> operator+(vec2<T> a, vec2<T> b) noexcept {
    return {a.x + b.x, a.y + b.y};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec2<T> operator-(vec2<T> a, vec2<T> b) noexcept {
    return {a.x - b.x, a.y - b.y};
}
template <class T> [[nodiscard]] GYRO_HD constexpr vec2<T> operator-(vec2<T> a) noexcept {
    return {-a.x, -a.y};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec2<T> operator*(detail::id_t<T> s, vec2<T> a) noexcept {
    return {s * a.x, s * a.y};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec2<T> operator*(vec2<T> a, detail::id_t<T> s) noexcept {
    return {a.x * s, a.y * s};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec2<T> operator/(vec2<T> a, detail::id_t<T> s) noexcept {
    return {a.x / s, a.y / s};
}
template <class T> GYRO_HD constexpr vec2<T>& operator+=(vec2<T>& a, vec2<T> b) noexcept {
    return a = a + b;
}
template <class T> GYRO_HD constexpr vec2<T>& operator-=(vec2<T>& a, vec2<T> b) noexcept {
    return a = a - b;
}
template <class T> GYRO_HD constexpr vec2<T>& operator*=(vec2<T>& a, detail::id_t<T> s) noexcept {
    return a = a * s;
}
template <class T> GYRO_HD constexpr vec2<T>& operator/=(vec2<T>& a, detail::id_t<T> s) noexcept {
    return a = a / s;
}
/// Exact componentwise equality (NaN ≠ NaN, +0 == −0).
template <class T> [[nodiscard]] GYRO_HD constexpr bool operator==(vec2<T> a, vec2<T> b) noexcept {
    return detail::exact_eq(a.x, b.x) && detail::exact_eq(a.y, b.y);
}
template <class T> [[nodiscard]] GYRO_HD constexpr bool operator!=(vec2<T> a, vec2<T> b) noexcept {
    return !(a == b);
}
template <class T> [[nodiscard]] GYRO_HD constexpr T dot(vec2<T> a, vec2<T> b) noexcept {
    return a.x * b.x + a.y * b.y;
}
/// The z component of the 3-D cross product: a.x·b.y − a.y·b.x (positive when b is
/// counter-clockwise from a).
template <class T> [[nodiscard]] GYRO_HD constexpr T cross(vec2<T> a, vec2<T> b) noexcept {
    return a.x * b.y - a.y * b.x;
}
template <class T> [[nodiscard]] GYRO_HD constexpr T length_squared(vec2<T> a) noexcept {
    return dot(a, a);
}
/// ‖a‖ without overflow or underflow (huge or denormal components give the right length).
template <class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE GYRO_CONSTEXPR_MATH T length(vec2<T> a) noexcept {
    const T s = dot(a, a);
    return detail::is_safe_square_sum(s) ? detail::sqrt(s) : detail::scaled_norm(a.x, a.y);
}
/// a/‖a‖. The zero vector gives NaN components; NaN or Inf components give NaN.
template <class T> [[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH vec2<T> normalize(vec2<T> a) noexcept {
    const vec2<T> b = detail::lift_if_tiny(a, dot(a, a)); // exact: keeps the digits of a tiny norm
    const T n = length(b);
    if (!(n <= detail::max_v<T>)) { // a NaN or infinite component: NaN in every component
        const T nan = detail::quiet_nan<T>();
        return {nan, nan};
    }
    return b / n;
}

// ---- vec3 -------------------------------------------------------------------------------------
template <class T>
[[nodiscard]] GYRO_HD constexpr vec3<T> operator+(vec3<T> a, vec3<T> b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec3<T> operator-(vec3<T> a, vec3<T> b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T> [[nodiscard]] GYRO_HD constexpr vec3<T> operator-(vec3<T> a) noexcept {
    return {-a.x, -a.y, -a.z};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec3<T> operator*(detail::id_t<T> s, vec3<T> a) noexcept {
    return {s * a.x, s * a.y, s * a.z};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec3<T> operator*(vec3<T> a, detail::id_t<T> s) noexcept {
    return {a.x * s, a.y * s, a.z * s};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec3<T> operator/(vec3<T> a, detail::id_t<T> s) noexcept {
    return {a.x / s, a.y / s, a.z / s};
}
template <class T> GYRO_HD constexpr vec3<T>& operator+=(vec3<T>& a, vec3<T> b) noexcept {
    return a = a + b;
}
template <class T> GYRO_HD constexpr vec3<T>& operator-=(vec3<T>& a, vec3<T> b) noexcept {
    return a = a - b;
}
template <class T> GYRO_HD constexpr vec3<T>& operator*=(vec3<T>& a, detail::id_t<T> s) noexcept {
    return a = a * s;
}
template <class T> GYRO_HD constexpr vec3<T>& operator/=(vec3<T>& a, detail::id_t<T> s) noexcept {
    return a = a / s;
}
/// Exact componentwise equality (NaN ≠ NaN, +0 == −0).
template <class T> [[nodiscard]] GYRO_HD constexpr bool operator==(vec3<T> a, vec3<T> b) noexcept {
    return detail::exact_eq(a.x, b.x) && detail::exact_eq(a.y, b.y) && detail::exact_eq(a.z, b.z);
}
template <class T> [[nodiscard]] GYRO_HD constexpr bool operator!=(vec3<T> a, vec3<T> b) noexcept {
    return !(a == b);
}
/// The linear interpolation a + t·(b − a), evaluated per component as a + t·(b − a) for t < ½ and
/// b − (1 − t)·(b − a) otherwise: exactly a at t = 0 and exactly b at t = 1 (for finite a, b; a −0
/// component may come back as +0), and
/// within 1 ulp of the exact value elsewhere in [0, 1] for a and b of the same sign. Any t is
/// allowed (extrapolation outside [0, 1]).
template <class T>
[[nodiscard]] GYRO_HD constexpr vec3<T> lerp(vec3<T> a, vec3<T> b, detail::id_t<T> t) noexcept {
    const vec3<T> d = b - a;
    return t < T(0.5) ? a + t * d : b - (T(1) - t) * d;
}
template <class T> [[nodiscard]] GYRO_HD constexpr T dot(vec3<T> a, vec3<T> b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
/// Right-handed cross product: cross(x̂, ŷ) = ẑ.
template <class T> [[nodiscard]] GYRO_HD constexpr vec3<T> cross(vec3<T> a, vec3<T> b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> [[nodiscard]] GYRO_HD constexpr T length_squared(vec3<T> a) noexcept {
    return dot(a, a);
}
/// ‖a‖ without overflow or underflow (huge or denormal components give the right length, to
/// about 1 ulp). NaN if a component is NaN, else +∞ if one is infinite.
// Not forced inline (unlike the vec2 one): left to the compiler, which keeps it out of line, so
// that every caller gets the same bits under FMA contraction too — a rotation vector's huge norm
// magnifies an ulp of it (rotation(v) and from_rotation_vector(v) agree because of it).
template <class T> [[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH T length(vec3<T> a) noexcept {
    const T s = dot(a, a);
    return detail::is_safe_square_sum(s) ? detail::sqrt(s) : detail::scaled_norm(a.x, a.y, a.z);
}
/// a/‖a‖. The zero vector gives NaN components; NaN or Inf components give NaN.
template <class T> [[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH vec3<T> normalize(vec3<T> a) noexcept {
    const vec3<T> b = detail::lift_if_tiny(a, dot(a, a)); // exact: keeps the digits of a tiny norm
    const T n = length(b);
    if (!(n <= detail::max_v<T>)) { // a NaN or infinite component: NaN in every component
        const T nan = detail::quiet_nan<T>();
        return {nan, nan, nan};
    }
    return b / n;
}

/// a/‖a‖, or std::nullopt when a is zero or not finite (the only inputs normalize() maps to NaN).
template <class T>
[[nodiscard]] GYRO_CONSTEXPR_MATH std::optional<vec2<T>> try_normalize(vec2<T> a) noexcept {
    const vec2<T> b = detail::lift_if_tiny(a, dot(a, a));
    const T n = length(b);
    if (!(n > T(0) && n <= std::numeric_limits<T>::max())) return std::nullopt;
    return b / n;
}
template <class T>
[[nodiscard]] GYRO_CONSTEXPR_MATH std::optional<vec3<T>> try_normalize(vec3<T> a) noexcept {
    const vec3<T> b = detail::lift_if_tiny(a, dot(a, a));
    const T n = length(b);
    if (!(n > T(0) && n <= std::numeric_limits<T>::max())) return std::nullopt;
    return b / n;
}

namespace detail {
// Kahan's angle: 2·atan2(‖|b|a − |a|b‖, ‖|b|a + |a|b‖), accurate at 0 and π. Rescales first when
// the products |b|·a could overflow or underflow.
template <class V, class T>
GYRO_HD GYRO_CONSTEXPR_MATH T kahan_angle(V a, V b, T la, T lb) noexcept {
    if (!(la > T(0) && lb > T(0))) return quiet_nan<T>(); // zero (or NaN) length: no angle
    const T p = la * lb;
    if (!is_safe_square_sum(p)) {
        a = a / la;
        b = b / lb;
        la = T(1);
        lb = T(1);
    }
    const V u = lb * a, v = la * b;
    return T(2) * atan2(length(u - v), length(u + v));
}
// For float: products of two floats are exact in double, so in double a × b and a · b carry one
// rounding of 2⁻⁵³ each and atan2(‖a × b‖, a · b) is correct to within 1 float ulp at every angle
// (and no float input can overflow or underflow it). W is double, T float.
template <class W, class T>
GYRO_HD GYRO_CONSTEXPR_MATH T wide_angle(W ax, W ay, W az, W bx, W by, W bz, W cross_len) noexcept {
    const W aa = ax * ax + ay * ay + az * az, bb = bx * bx + by * by + bz * bz;
    if (!(aa > W(0) && bb > W(0) && aa <= max_v<W> && bb <= max_v<W>)) return quiet_nan<T>();
    return static_cast<T>(atan2(cross_len, ax * bx + ay * by + az * bz));
}
} // namespace detail

/// The angle between two vectors, in [0, π], accurate at 0 and π (not acos of the dot product,
/// which is off by √ε there). NaN if either vector is zero or not finite.
/// float: atan2(‖a × b‖, a · b) evaluated in double, where the products are exact: ≤ 1 ulp at
/// every angle. double and long double: Kahan's 2·atan2(‖|b|a − |a|b‖, ‖|b|a + |a|b‖), within
/// 3 ulp for angles ≥ 1 and 3ε absolute below; for small angles between vectors of different
/// lengths the rounding of |b|·a and |a|·b (½ulp per component, in no fixed direction) limits the
/// relative accuracy to about ε/θ, as it does for any formula evaluated in T.
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH T angle(vec2<T> a, vec2<T> b) noexcept {
    using W = detail::wider_t<T>;
    if constexpr (!std::is_same_v<W, T>) {
        const W ax = W(a.x), ay = W(a.y), bx = W(b.x), by = W(b.y);
        return detail::wide_angle<W, T>(ax, ay, W(0), bx, by, W(0), detail::abs(ax * by - ay * bx));
    } else {
        // Exact power-of-two rescaling: a denormal ‖a‖ has lost digits, a huge one may overflow.
        const vec2<T> sa = detail::lift_if_tiny(a, dot(a, a));
        const vec2<T> sb = detail::lift_if_tiny(b, dot(b, b));
        return detail::kahan_angle(sa, sb, length(sa), length(sb));
    }
}
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH T angle(vec3<T> a, vec3<T> b) noexcept {
    using W = detail::wider_t<T>;
    if constexpr (!std::is_same_v<W, T>) {
        const vec3<W> wa{W(a.x), W(a.y), W(a.z)}, wb{W(b.x), W(b.y), W(b.z)};
        const vec3<W> c = cross(wa, wb);
        return detail::wide_angle<W, T>(wa.x, wa.y, wa.z, wb.x, wb.y, wb.z,
                                        detail::sqrt(dot(c, c)));
    } else {
        // Exact power-of-two rescaling: a denormal ‖a‖ has lost digits, a huge one may overflow.
        const vec3<T> sa = detail::lift_if_tiny(a, dot(a, a));
        const vec3<T> sb = detail::lift_if_tiny(b, dot(b, b));
        return detail::kahan_angle(sa, sb, length(sa), length(sb));
    }
}

} // namespace gyro
