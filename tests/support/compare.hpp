// tests/support/compare.hpp — the one definition of the comparisons the tests share: the components
// of every gyro value as an array, "all NaN" / "any NaN" / "all finite" over them, exact comparison
// that tells −0 from +0, and the largest componentwise difference.
//
// - parts(x): the components of a scalar, vec2, vec3, complex, quat (w, x, y, z), mat2, mat3
//   (storage order), euler_angles or axis_angle (axis, then angle), as a std::array.
// - all_nan(x), any_nan(x), all_finite(x); for a std::optional, an empty one counts as NaN (the
//   refusal of a try_ function).
// - same_scalar(a, b): equal with the same sign of zero, or both NaN (any sign, any payload): what
//   "exactly" means in docs/edge_cases.md. same_bits(a, b): same_scalar in every component.
// - same_bits_and_nan_sign(a, b): same_bits, and a NaN's sign bit must match too (what a text round
//   trip of "-nan" must keep). identical_bits(a, b): the same object representation (memcmp) in
//   every component, NaN payloads included; float and double only (x87 long double has padding).
// - max_abs_diff(a, b): the largest |a_i − b_i| as the scalar type, NaN if any difference is NaN.
//
// Includes: gyro/vec.hpp, gyro/mat.hpp, gyro/complex.hpp, gyro/quat.hpp, gyro/euler.hpp,
// gyro/axis_angle.hpp, <array>, <cmath>, <cstring>, <optional>, <type_traits>.
#pragma once

#include <gyro/axis_angle.hpp>
#include <gyro/complex.hpp>
#include <gyro/euler.hpp>
#include <gyro/mat.hpp>
#include <gyro/quat.hpp>
#include <gyro/vec.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

namespace gyro_test {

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

// ---- NaN and infinity ---------------------------------------------------------------------------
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

// ---- exact comparison ----------------------------------------------------------------------------
/// Equal, with the same sign of zero, or both NaN: what "exactly" means in docs/edge_cases.md.
template <class T> bool same_scalar(T a, T b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return gyro::detail::exact_eq(a, b) && std::signbit(a) == std::signbit(b);
}
/// same_scalar in every component.
template <class X> bool same_bits(const X& a, const X& b) {
    const auto pa = parts(a), pb = parts(b);
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (!same_scalar(pa[i], pb[i])) return false;
    return true;
}
/// same_bits, and where both are NaN their sign bits agree too (no memcmp: long double has padding
/// bytes; NaN payloads are not compared).
template <class X> bool same_bits_and_nan_sign(const X& a, const X& b) {
    const auto pa = parts(a), pb = parts(b);
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (!same_scalar(pa[i], pb[i]) || std::signbit(pa[i]) != std::signbit(pb[i])) return false;
    return true;
}
/// The same object representation in every component (memcmp): NaN payloads and signs included.
template <class X> bool identical_bits(const X& a, const X& b) {
    const auto pa = parts(a), pb = parts(b);
    using T = typename decltype(pa)::value_type;
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                  "identical_bits compares bytes: float or double only (long double has padding)");
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (std::memcmp(&pa[i], &pb[i], sizeof(T)) != 0) return false;
    return true;
}

// ---- differences ---------------------------------------------------------------------------------
/// Largest |a_i − b_i| over the components, as a T (NaN if any component difference is NaN).
template <class X> auto max_abs_diff(const X& a, const X& b) {
    const auto pa = parts(a), pb = parts(b);
    using T = typename decltype(pa)::value_type;
    T worst = T(0);
    for (std::size_t i = 0; i < pa.size(); ++i) {
        const T d = std::fabs(pa[i] - pb[i]);
        if (std::isnan(d)) return std::numeric_limits<T>::quiet_NaN();
        if (d > worst) worst = d;
    }
    return worst;
}

} // namespace gyro_test
