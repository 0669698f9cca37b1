// tests/support/edge_cases.hpp — helpers of the edge-case tests (tests/<header>_edge_test.cpp) and
// of the NaN/Inf sweep (tests/gyro_edge_test.cpp): the comparisons of support/compare.hpp (the
// components of every gyro value as an array, "all NaN" / "any NaN" / "all finite" over them,
// bit-exact comparison that tells −0 from +0) named in gyro_test::edge too, and the hostile scalar
// values (NaN, ±∞, ±0, denormals, the smallest normal, huge, the largest finite) the sweep combines.
//
// docs/edge_cases.md lists every documented answer and the test that checks it.
//
// Includes: support/compare.hpp (vec, mat, complex, quat, euler, axis_angle), support/nan_max.hpp,
// support/tol.hpp, <array>,
// <cmath>, <limits>, <optional>, <vector>.
#pragma once

#include "support/compare.hpp"
#include "support/nan_max.hpp"
#include "support/tol.hpp"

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

// The components as an array, NaN / finiteness tests and exact comparison: support/compare.hpp
// (one definition for every test), named here too for the `using namespace gyro_test::edge` users.
using gyro_test::all_finite;
using gyro_test::all_nan;
using gyro_test::any_nan;
using gyro_test::max_abs_diff;
using gyro_test::parts;
using gyro_test::same_bits;
using gyro_test::same_scalar;

/// The 3×3 identity bit for bit (+0 off the diagonal, not −0).
template <class T> inline bool is_identity_exactly(const gyro::mat3<T>& m) {
    return same_bits(m, gyro::mat3<T>::identity());
}
/// Largest |a_i − b_i| over the components, as a T (NaN if any component is NaN): max_abs_diff.
template <class X> auto max_diff(const X& a, const X& b) { return max_abs_diff(a, b); }
using gyro_test::tol; // k machine epsilons (support/tol.hpp)

/// The diagonal matrix diag(a, b, c).
template <class T> gyro::mat3<T> diag(T a, T b, T c) {
    return gyro::mat3<T>::from_rows(a, 0, 0, 0, b, 0, 0, 0, c);
}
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
