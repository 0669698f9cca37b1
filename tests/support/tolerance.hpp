// tests/support/tolerance.hpp — tolerances in units of ε, the docs/targets.md targets, and the GoogleTest
// helper that prints an accuracy summary and asserts it against a target.
//
// - tol<T>(k) = k·ε_T (support/tol.hpp), the only way a gyro test writes a tolerance.
// - targets<T>: the docs/targets.md table (float column for float, double column for double and long
//   double), so every test asserts the same agreed numbers.
// - GYRO_EXPECT_NEAR(a, b, tol): EXPECT_NEAR that keeps long double.
// - expect_within(stats, bound): prints stats.summary() and EXPECTs that no error was NaN and the
//   worst is ≤ bound.
//
// Includes: support/reference.hpp, support/tol.hpp, <gtest/gtest.h>.
#pragma once

#include "support/reference.hpp"
#include "support/tol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <type_traits>

namespace gyro_test {

/// The docs/targets.md targets, in ε (or ulp where the name says so).
template <class T> struct targets {
    static constexpr bool single = std::numeric_limits<T>::digits <= 24;
    static constexpr double rotate = 3;                      // error / ‖v‖
    static constexpr double matrix_entries = 2;              // quat → matrix, each entry
    static constexpr double orthonormality = single ? 3 : 6; // max |RᵀR − I|
    static constexpr double to_quat = single ? 3 : 4; // matrix → quat, quat → mat → quat
    static constexpr double euler_round_trip = single ? 4 : 5; // rotation distance
    static constexpr double euler_middle_angle = 2;            // absolute
    static constexpr double exp_log_ulp = 4;                   // relative, rotation vectors
    static constexpr double two_vectors = single ? 2 : 3;
    static constexpr double slerp_norm = 2;
    static constexpr double slerp_angle = 3;
    static constexpr double angle_ulp = 3; // angle between vectors / rotations
    static constexpr double unit_norm = 2; // |‖normalize(q)‖ − 1|
    // From an axis and angle or a rotation vector (rotation(), to_matrix(axis_angle)): the
    // half-angle sine and cosine and the axis normalization round too (docs/targets.md note 1).
    static constexpr double rotation_entries = 3;
    static constexpr double rotation_orthonormality = 4;
};

/// The bound of the *_degrees rotations (rotation_matrix.hpp): a type evaluated in a wider one (float
/// in double; double in long double where that has more digits, as on x86) is correctly rounded in
/// practice, ≤ 0.6 ulp; double in double and long double in long double round twice, ≤ 1.5 ulp
/// (x87 long double's sin and cos are a little less accurate: 2 ulp).
template <class T> constexpr double degrees_ulp() {
    if (std::is_same_v<T, float>) return 0.6;
    if (std::is_same_v<T, double>)
        return std::numeric_limits<long double>::digits > std::numeric_limits<double>::digits ? 0.6
                                                                                              : 1.5;
    return 2.0;
}

/// EXPECT_NEAR for any floating type (GoogleTest's converts to double, which loses long double
/// digits and trips -Wfloat-conversion): |a − b| ≤ tolerance, evaluated in the operands' type.
#define GYRO_EXPECT_NEAR(a, b, tolerance)                                                          \
    EXPECT_LE(std::fabs((a) - (b)), (tolerance)) << #a " = " << (a) << ", " #b " = " << (b)

/// Prints the one-line summary and checks: no NaN, worst ≤ bound.
inline void expect_within(const error_stats& s, double bound) {
    s.print();
    EXPECT_TRUE(s.within(bound)) << s.summary() << "\n  bound: " << bound;
}

} // namespace gyro_test
