// tests/support/edge_cases.hpp — helpers of the edge-case tests (tests/<header>_edge_test.cpp) and
// of the NaN/Inf sweep (tests/gyro_edge_test.cpp): the components of every gyro value as an array,
// "all NaN" / "any NaN" / "all finite" over them, bit-exact comparison that tells −0 from +0, and
// the hostile scalar values (NaN, ±∞, ±0, denormals, the smallest normal, huge, the largest finite)
// the sweep combines.
//
// docs/edge_cases.md lists every documented answer and the test that checks it.
//
// Includes: gyro/gyro.hpp, gyro/interpolate.hpp, <array>, <cmath>, <limits>, <optional>, <vector>.
#pragma once

#include <gyro/gyro.hpp>
#include "support/nan_max.hpp"
#include <gyro/interpolate.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace gyro_test::edge {

template <class T> using lim = std::numeric_limits<T>;

template <class T> T nan_v() { return lim<T>::quiet_NaN(); }
template <class T> T inf_v() { return lim<T>::infinity(); }
template <class T> T max_v() { return lim<T>::max(); }
template <class T> T min_v() { return lim<T>::min(); }
template <class T> T denorm_v() { return lim<T>::denorm_min(); }
/// 2^e as a T (exact).
template <class T> T pow2(int e) { return std::ldexp(T(1), e); }

// ---- the components of a value, as an array ---------------------------------------------------
template <class T> std::array<T, 1> parts(T x) { return {x}; }
template <class T> std::array<T, 2> parts(gyro::vec2<T> v) { return {v.x, v.y}; }
template <class T> std::array<T, 3> parts(gyro::vec3<T> v) { return {v.x, v.y, v.z}; }
template <class T> std::array<T, 2> parts(gyro::complex<T> c) { return {c.re, c.im}; }
template <class T> std::array<T, 4> parts(gyro::quat<T> q) { return {q.w, q.x, q.y, q.z}; }
template <class T> std::array<T, 4> parts(const gyro::mat2<T>& m) {
    return {m.e[0], m.e[1], m.e[2], m.e[3]};
}
template <class T> std::array<T, 9> parts(const gyro::mat3<T>& m) {
    std::array<T, 9> a{};
    for (std::size_t i = 0; i < 9; ++i)
        a[i] = m.e[i];
    return a;
}
template <class T> std::array<T, 3> parts(gyro::euler_angles<T> e) {
    return {e.first, e.second, e.third};
}
template <class T> std::array<T, 4> parts(const gyro::axis_angle<T>& a) {
    return {a.axis.x, a.axis.y, a.axis.z, a.angle};
}

template <class X> bool all_nan(const X& x) {
    for (const auto v : parts(x))
        if (!std::isnan(v)) return false;
    return true;
}
template <class X> bool any_nan(const X& x) {
    for (const auto v : parts(x))
        if (std::isnan(v)) return true;
    return false;
}
template <class X> bool all_finite(const X& x) {
    for (const auto v : parts(x))
        if (!std::isfinite(v)) return false;
    return true;
}
/// An empty optional counts as "NaN" (the refusal of a try_ function).
template <class X> bool any_nan(const std::optional<X>& x) { return !x || any_nan(*x); }
template <class X> bool all_finite(const std::optional<X>& x) { return x && all_finite(*x); }

/// Equal, with the same sign of zero, or both NaN: what "exactly" means in docs/edge_cases.md.
template <class T> bool same_scalar(T a, T b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return gyro::detail::exact_eq(a, b) && std::signbit(a) == std::signbit(b);
}
template <class X> bool same_bits(const X& a, const X& b) {
    const auto pa = parts(a), pb = parts(b);
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (!same_scalar(pa[i], pb[i])) return false;
    return true;
}
/// The 3×3 identity bit for bit (+0 off the diagonal, not −0).
template <class T> inline bool is_identity_exactly(const gyro::mat3<T>& m) {
    return same_bits(m, gyro::mat3<T>::identity());
}
/// Largest |a_i − b_i| over the components, as a T (NaN if any component is NaN).
template <class X> auto max_diff(const X& a, const X& b) {
    const auto pa = parts(a), pb = parts(b);
    using T = typename decltype(pa)::value_type;
    T worst = T(0);
    for (std::size_t i = 0; i < pa.size(); ++i) {
        const T d = std::fabs(pa[i] - pb[i]);
        if (std::isnan(d)) return lim<T>::quiet_NaN();
        if (d > worst) worst = d;
    }
    return worst;
}
/// k machine epsilons.
template <class T> T eps(double k) { return static_cast<T>(k) * lim<T>::epsilon(); }

template <class T> gyro::quat<T> Q(T w, T x, T y, T z) {
    return gyro::quat<T>::from_wxyz(w, x, y, z);
}

/// |‖q‖ − 1|.
template <class T> T unit_error(gyro::quat<T> q) { return std::fabs(gyro::norm(q) - T(1)); }
/// max |RᵀR − I| (entrywise).
template <class T> T orthonormality_error(const gyro::mat3<T>& m) {
    const gyro::mat3<T> g = gyro::transpose(m) * m;
    T worst = T(0);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            worst = gyro_test::nan_max(worst, std::fabs(g(r, c) - (r == c ? T(1) : T(0))));
    return worst;
}

// ---- hostile values ----------------------------------------------------------------------------
/// The scalars the sweep combines: NaN, ±∞, ±0, the smallest denormal, the smallest normal, a
/// tiny normal, ±1, ½, π, 1e8 (an angle far beyond 2π), a huge value and the largest finite one.
template <class T> std::vector<T> hostile_scalars() {
    return {nan_v<T>(), inf_v<T>(),        -inf_v<T>(), T(0),  -T(0),  denorm_v<T>(),
            min_v<T>(), pow2<T>(-60),      T(1),        T(-1), T(0.5), gyro::pi<T>,
            T(1e8),     max_v<T>() / T(4), -max_v<T>()};
}
/// A shorter list for the four components of a quaternion (15⁴ would be slow in a debug build).
template <class T> std::vector<T> hostile_components() {
    return {nan_v<T>(), inf_v<T>(), T(0), -T(0), denorm_v<T>(), T(1), T(-0.5), max_v<T>()};
}

} // namespace gyro_test::edge
