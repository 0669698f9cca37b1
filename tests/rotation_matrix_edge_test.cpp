// Edge cases of rotation_matrix.hpp: NaN, ±∞, zero, denormal and huge angles, axes and rotation
// vectors; reflections, singular, scaled and rank-deficient matrices — one test per row of
// docs/edge_cases.md, checking exactly the documented answer.
#include <gyro/rotation_matrix.hpp>

#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeRotationMatrix : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeRotationMatrix, Scalars, );

/// A quarter turn about z with exact entries, times s.
template <class T> mat3<T> quarter_z(T s) { return mat3<T>::from_rows(0, -s, 0, s, 0, 0, 0, 0, s); }

// ---- elementary rotations -------------------------------------------------------------------------
TYPED_TEST(EdgeRotationMatrix,
           elementary_rotations_of_nan_or_infinite_angles_are_nan_where_they_turn) {
    using T = TypeParam;
    for (const T a : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
        EXPECT_TRUE(all_nan(rotation(a)));
        const mat3<T> x = rotation_x(a), y = rotation_y(a), z = rotation_z(a);
        EXPECT_TRUE(std::isnan(x(1, 1)) && std::isnan(x(1, 2)) && std::isnan(x(2, 1)) &&
                    std::isnan(x(2, 2)));
        EXPECT_TRUE(same_scalar(x(0, 0), T(1)) && same_scalar(x(0, 1), T(0))); // the axis stays
        EXPECT_TRUE(std::isnan(y(0, 0)) && std::isnan(y(2, 0)) && same_scalar(y(1, 1), T(1)));
        EXPECT_TRUE(std::isnan(z(0, 1)) && std::isnan(z(1, 1)) && same_scalar(z(2, 2), T(1)));
    }
}
TYPED_TEST(EdgeRotationMatrix, elementary_rotations_of_huge_angles_are_orthonormal) {
    using T = TypeParam;
    EXPECT_LE(orthonormality_error(rotation_x(T(1e8))), tol<T>(3));
    EXPECT_LE(orthonormality_error(rotation_z(max_v<T>())), tol<T>(3));
    EXPECT_EQ(rotation_y(T(0)), mat3<T>::identity()); // == (the −sin entry is −0)
}
TYPED_TEST(EdgeRotationMatrix,
           axis_angle_matrix_at_angle_zero_is_exactly_the_identity_for_finite_axes) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    for (const vec3<T> axis : {vec3<T>{}, vec3<T>{1, 2, 3}, vec3<T>{0, d, 0}, vec3<T>{m, -m, m}}) {
        EXPECT_TRUE(is_identity_exactly(rotation(axis, T(0))));
        EXPECT_TRUE(is_identity_exactly(rotation(axis, -T(0))));
    }
}
TYPED_TEST(EdgeRotationMatrix, axis_angle_matrix_of_a_zero_axis_with_a_nonzero_angle_is_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(rotation(vec3<T>{}, T(1))));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{-T(0), 0, 0}, pi<T>)));
}
TYPED_TEST(EdgeRotationMatrix, axis_angle_matrix_of_nan_or_infinity_anywhere_is_all_nan) {
    using T = TypeParam;
    const T n = nan_v<T>(), i = inf_v<T>();
    EXPECT_TRUE(all_nan(rotation(vec3<T>{n, 0, 1}, T(0)))); // NaN axis at angle 0: not the identity
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, -i, 0}, T(0))));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{n, 0, 1}, T(1))));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, 0, 1}, n)));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, 0, 1}, i)));
}
TYPED_TEST(EdgeRotationMatrix,
           axis_angle_matrix_of_denormal_and_huge_axes_turns_about_their_direction) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    const mat3<T> ref = rotation(vec3<T>{1, 1, 0}, T(2));
    EXPECT_LE(max_diff(rotation(vec3<T>{d, d, 0}, T(2)), ref), tol<T>(2));
    EXPECT_LE(max_diff(rotation(vec3<T>{m, m, 0}, T(2)), ref), tol<T>(2));
}
TYPED_TEST(EdgeRotationMatrix, rotation_vector_matrix_of_zero_is_exactly_the_identity) {
    using T = TypeParam;
    EXPECT_TRUE(is_identity_exactly(rotation(vec3<T>{})));
    EXPECT_EQ(rotation(vec3<T>{-T(0), T(0), -T(0)}), mat3<T>::identity());
}
TYPED_TEST(EdgeRotationMatrix,
           rotation_vector_matrix_of_a_denormal_vector_has_the_exact_skew_part) {
    using T = TypeParam;
    const T d = denorm_v<T>();
    const mat3<T> r = rotation(vec3<T>{2 * d, 0, 0});
    EXPECT_EQ(r(2, 1), 2 * d);
    EXPECT_EQ(r(1, 2), -2 * d);
    EXPECT_EQ(r(0, 0), T(1));
    EXPECT_EQ(r(1, 1), T(1));
}
TYPED_TEST(EdgeRotationMatrix,
           rotation_vector_matrix_of_nan_infinity_or_an_overflowing_norm_is_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(rotation(vec3<T>{nan_v<T>(), 0, 0})));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, inf_v<T>(), 0})));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{max_v<T>(), max_v<T>(), 0}))); // ‖v‖ > max: no angle
    EXPECT_LE(orthonormality_error(rotation(vec3<T>{max_v<T>(), 0, 0})), tol<T>(4));
}
TYPED_TEST(EdgeRotationMatrix,
           degree_rotations_are_exact_at_multiples_of_90_and_nan_for_nan_or_infinity) {
    using T = TypeParam;
    EXPECT_TRUE(
        same_bits(rotation_z_degrees(T(-90)), mat3<T>::from_rows(0, 1, 0, -1, 0, 0, 0, 0, 1)));
    EXPECT_TRUE(same_bits(rotation_x_degrees(T(180)), diag(T(1), T(-1), T(-1))));
    EXPECT_TRUE(same_bits(rotation_degrees(T(90) * T(1e6)), mat2<T>::identity())); // 250000 turns
    EXPECT_TRUE(same_bits(rotation_y_degrees(max_v<T>()),
                          rotation_y_degrees(std::fmod(max_v<T>(), T(360)))));
    // An integer angle is 90°, not 0 (it is promoted to double, as radians(90) is).
    EXPECT_TRUE(same_bits(rotation_z_degrees(90), rotation_z_degrees(90.0)));
    EXPECT_TRUE(same_bits(rotation_degrees(vec3<T>{0, 0, 1}, 90), rotation_z_degrees(T(90))));
    EXPECT_FALSE(quat<double>::from_axis_angle({0, 0, 1}, radians(90)) == quat<double>::identity());
    // max is a multiple of 90° only in float ((2²⁴ − 1)·2¹⁰⁴, and 2²⁴ − 1 = 45·372827): there
    // its entries are exact 0 and ±1; in double it is 128° mod 360, in long double not a multiple
    // of 9 either, so only the reduction is exact.
    if constexpr (std::is_same_v<T, float>) {
        EXPECT_EQ(std::fmod(max_v<T>(), T(90)), T(0));
        EXPECT_TRUE(same_bits(rotation_y_degrees(max_v<T>()), rotation_y_degrees(T(0))));
    } else {
        EXPECT_NE(std::fmod(max_v<T>(), T(90)), T(0));
    }
    if constexpr (std::is_same_v<T, double>) {
        EXPECT_EQ(std::fmod(max_v<T>(), T(360)), T(128));
    }
    for (const T a : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
        EXPECT_TRUE(all_nan(rotation_degrees(a)));
        EXPECT_TRUE(std::isnan(rotation_x_degrees(a)(1, 1)));
        EXPECT_TRUE(all_nan(rotation_degrees(vec3<T>{0, 0, 1}, a)));
    }
}
TYPED_TEST(EdgeRotationMatrix, degree_axis_rotation_at_zero_is_the_identity_for_finite_axes_only) {
    using T = TypeParam;
    EXPECT_TRUE(is_identity_exactly(rotation_degrees(vec3<T>{}, T(0))));
    EXPECT_TRUE(is_identity_exactly(rotation_degrees(vec3<T>{1, 2, 3}, T(0))));
    EXPECT_TRUE(all_nan(rotation_degrees(vec3<T>{nan_v<T>(), 0, 0}, T(0))));
    EXPECT_TRUE(all_nan(rotation_degrees(vec3<T>{}, T(90))));
}
TYPED_TEST(EdgeRotationMatrix,
           is_rotation_rejects_nan_infinity_zero_reflections_and_scaled_matrices) {
    using T = TypeParam;
    EXPECT_TRUE(is_rotation(mat3<T>::identity()));
    EXPECT_TRUE(is_rotation(quarter_z(T(1))));
    mat3<T> n = mat3<T>::identity();
    n(0, 2) = nan_v<T>();
    EXPECT_FALSE(is_rotation(n));
    n(0, 2) = inf_v<T>();
    EXPECT_FALSE(is_rotation(n));
    EXPECT_FALSE(is_rotation(mat3<T>::zero()));
    EXPECT_FALSE(is_rotation(diag(T(1), T(1), T(-1)))); // orthonormal, det −1
    EXPECT_FALSE(is_rotation(quarter_z(T(2))));
    EXPECT_FALSE(is_rotation(mat2<T>::from_rows(1, 0, 0, -1)));
    EXPECT_FALSE(is_rotation(mat2<T>::from_rows(nan_v<T>(), 0, 0, 1)));
    EXPECT_FALSE(is_rotation(mat3<T>::identity(), nan_v<T>())); // a NaN tolerance accepts nothing
}
TYPED_TEST(EdgeRotationMatrix,
           nearest_rotation_of_reflections_singular_and_zero_matrices_is_all_nan) {
    using T = TypeParam;
    for (const mat3<T>& m :
         {mat3<T>::zero(), diag(T(1), T(1), T(-1)), diag(T(-2), T(-3), T(-4)),
          diag(T(1), T(1), T(0)), mat3<T>::from_rows(1, 2, 3, 2, 4, 6, 1, 0, 1)}) { // rank 2
        EXPECT_TRUE(all_nan(nearest_rotation(m)));
        EXPECT_FALSE(try_nearest_rotation(m).has_value());
    }
}
TYPED_TEST(EdgeRotationMatrix, nearest_rotation_of_nan_or_infinity_is_all_nan) {
    using T = TypeParam;
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()})
        for (int i = 0; i < 9; i += 4) {
            mat3<T> m = mat3<T>::identity();
            m.e[i] = bad;
            EXPECT_TRUE(all_nan(nearest_rotation(m))) << i;
            EXPECT_FALSE(try_nearest_rotation(m).has_value());
        }
}
TYPED_TEST(EdgeRotationMatrix,
           nearest_rotation_of_a_scaled_rotation_is_the_rotation_at_every_scale) {
    using T = TypeParam;
    const mat3<T> r = quarter_z(T(1));
    for (const T s : {T(2), T(1e-30), denorm_v<T>(), min_v<T>(), T(1e30), max_v<T>() / T(2)}) {
        EXPECT_LE(max_diff(nearest_rotation(quarter_z(s)), r), tol<T>(2)) << s;
        ASSERT_TRUE(try_nearest_rotation(quarter_z(s)).has_value()) << s;
    }
}
TYPED_TEST(EdgeRotationMatrix, matrix_log_of_the_identity_is_exactly_zero_and_of_nan_is_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(to_rotation_vector(mat3<T>::identity()), vec3<T>{}));
    mat3<T> m = mat3<T>::identity();
    m(2, 0) = nan_v<T>();
    EXPECT_TRUE(all_nan(to_rotation_vector(m)));
    EXPECT_EQ(to_rotation_vector(diag(T(1), T(-1), T(-1))), (vec3<T>{pi<T>, 0, 0}));
}
TYPED_TEST(EdgeRotationMatrix,
           matrix_log_of_a_singular_or_reflecting_matrix_fails_the_precondition_check) {
    using T = TypeParam;
#if defined(NDEBUG)
    // Release: to_rotation_vector(to_quat(m)) of the Shepperd estimate: 0 for the zero matrix.
    EXPECT_TRUE(same_bits(to_rotation_vector(mat3<T>::zero()), vec3<T>{}));
#else
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH((void)to_rotation_vector(mat3<T>::zero()), "rotation matrix");
    EXPECT_DEATH((void)to_rotation_vector(diag(T(1), T(-1), T(1))), "rotation matrix");
#endif
}

} // namespace
