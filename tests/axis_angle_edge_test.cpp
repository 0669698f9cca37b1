// Edge cases of axis_angle.hpp: angle zero, zero axes, NaN and ±∞, half turns, q versus −q,
// denormal and huge quaternions, singular matrices — one test per row of docs/edge_cases.md,
// checking exactly the documented answer.
#include <gyro/axis_angle.hpp>

#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeAxisAngle : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeAxisAngle, Scalars, );

TYPED_TEST(EdgeAxisAngle, to_quat_at_angle_zero_is_exactly_the_identity_for_every_finite_axis) {
    using T = TypeParam;
    for (const vec3<T> axis : {vec3<T>{}, vec3<T>{0, -1, 0}, vec3<T>{max_v<T>(), 0, max_v<T>()}})
        EXPECT_TRUE(same_bits(to_quat(axis_angle<T>{axis, T(0)}), quat<T>::identity()));
    EXPECT_TRUE(is_identity_exactly(to_matrix(axis_angle<T>{vec3<T>{}, T(0)})));
}
TYPED_TEST(EdgeAxisAngle, to_quat_and_to_matrix_of_a_zero_axis_turning_or_of_nan_are_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(to_quat(axis_angle<T>{vec3<T>{}, T(1)})));
    EXPECT_TRUE(all_nan(to_matrix(axis_angle<T>{vec3<T>{}, T(1)})));
    EXPECT_TRUE(all_nan(to_quat(axis_angle<T>{vec3<T>{nan_v<T>(), 0, 0}, T(0)})));
    EXPECT_TRUE(all_nan(to_matrix(axis_angle<T>{vec3<T>{nan_v<T>(), 0, 0}, T(0)})));
    EXPECT_TRUE(all_nan(to_quat(axis_angle<T>{vec3<T>{1, 0, 0}, inf_v<T>()})));
}
TYPED_TEST(EdgeAxisAngle, to_quat_is_canonical_for_angles_beyond_pi) {
    using T = TypeParam;
    const quat<T> q = to_quat(axis_angle<T>{vec3<T>{0, 0, 1}, T(3) * half_pi<T>});
    EXPECT_GE(q.w, T(0));
    EXPECT_LT(q.z, T(0)); // −(cos 3π/4, sin 3π/4 ẑ): a quarter turn about −z
}
TYPED_TEST(EdgeAxisAngle, to_axis_angle_of_the_identity_is_angle_zero_about_x_exactly) {
    using T = TypeParam;
    const axis_angle<T> id{};
    for (const quat<T> q : {quat<T>::identity(), -quat<T>::identity(), Q<T>(T(7), 0, 0, 0),
                            Q<T>(denorm_v<T>(), 0, 0, 0)})
        EXPECT_TRUE(same_bits(to_axis_angle(q), id)) << q.w;
    EXPECT_TRUE(same_bits(to_axis_angle(mat3<T>::identity()), id));
}
TYPED_TEST(EdgeAxisAngle, to_axis_angle_of_zero_nan_or_infinity_is_all_nan) {
    using T = TypeParam;
    for (const quat<T> q : {Q<T>(0, 0, 0, 0), Q<T>(-T(0), 0, -T(0), 0), Q<T>(nan_v<T>(), 0, 0, 0),
                            Q<T>(1, 0, inf_v<T>(), 0), Q<T>(-inf_v<T>(), 0, 0, 0)})
        EXPECT_TRUE(all_nan(to_axis_angle(q)));
    mat3<T> m = mat3<T>::identity();
    m(1, 0) = nan_v<T>();
    EXPECT_TRUE(all_nan(to_axis_angle(m)));
}
TYPED_TEST(EdgeAxisAngle, to_axis_angle_of_half_turns_and_of_q_and_minus_q_is_canonical) {
    using T = TypeParam;
    for (const T w : {T(0), -T(0)}) {
        const axis_angle<T> a = to_axis_angle(Q<T>(w, 0, -1, 0));
        EXPECT_EQ(a.angle, pi<T>);
        EXPECT_EQ(a.axis, (vec3<T>{0, 1, 0}));
    }
    const quat<T> q = normalize(Q<T>(1, -2, 3, -4));
    EXPECT_TRUE(same_bits(to_axis_angle(q), to_axis_angle(-q)));
}
TYPED_TEST(EdgeAxisAngle,
           to_axis_angle_of_denormal_and_huge_quaternions_is_that_of_their_direction) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    for (const quat<T> q : {Q<T>(d, d, 0, 0), Q<T>(m, m, 0, 0), Q<T>(m, m, m, m)}) {
        const axis_angle<T> a = to_axis_angle(q);
        const axis_angle<T> r = to_axis_angle(normalize(q));
        EXPECT_LE(max_diff(a, r), tol<T>(2)) << q.w;
    }
}
TYPED_TEST(EdgeAxisAngle, to_axis_angle_of_a_singular_matrix_fails_the_precondition_check) {
    using T = TypeParam;
#if defined(NDEBUG)
    EXPECT_TRUE(same_bits(to_axis_angle(mat3<T>::zero()), axis_angle<T>{})); // the identity
#else
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH((void)to_axis_angle(mat3<T>::zero()), "rotation matrix");
#endif
}

} // namespace
