// Edge cases of interpolate.hpp: end points, q versus −q, NaN and ±∞ in the ends or in t, zero
// quaternions, t outside [0, 1], dt = 0, empty keyframe arrays — one test per row of
// docs/edge_cases.md, checking exactly the documented answer.
#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gyro/interpolate.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeInterpolate : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeInterpolate, Scalars, );

template <class T> quat<T> qa() { return normalize(Q<T>(1, 2, -3, 4)); }
template <class T> quat<T> qb() { return normalize(Q<T>(-2, 1, 1, 3)); }
template <class T> quat<T> nanq() { return Q<T>(nan_v<T>(), 0, 0, 0); }

// ---- slerp ----------------------------------------------------------------------------------------
TYPED_TEST(EdgeInterpolate, slerp_at_t_zero_and_one_gives_the_end_points_exactly) {
    using T = TypeParam;
    const quat<T> a = qa<T>(), b = qb<T>();
    ASSERT_GT(dot(a, b), T(0));
    EXPECT_TRUE(same_bits(slerp(a, b, T(0)), a));
    EXPECT_TRUE(same_bits(slerp(a, b, T(1)), b));
    // Other hemisphere: the shortest arc ends at −b.
    EXPECT_TRUE(same_bits(slerp(a, -b, T(0)), a));
    EXPECT_TRUE(same_bits(slerp(a, -b, T(1)), b));
}
TYPED_TEST(EdgeInterpolate, slerp_of_q_and_q_or_minus_q_stays_at_q) {
    using T = TypeParam;
    const quat<T> a = qa<T>();
    for (const T t : {T(0), T(0.25), T(0.5), T(1), T(2), T(-1)}) {
        EXPECT_LE(max_diff(slerp(a, a, t), a), tol<T>(2)) << t;
        EXPECT_LE(max_diff(slerp(a, -a, t), a), tol<T>(2)) << t; // −a is a: nothing to turn
    }
}
TYPED_TEST(EdgeInterpolate, slerp_with_nan_in_either_end_or_in_t_is_all_nan) {
    using T = TypeParam;
    const quat<T> a = qa<T>(), b = qb<T>();
    for (const T t : {T(0), T(0.5), T(1)}) {
        EXPECT_TRUE(all_nan(slerp(nanq<T>(), b, t))) << t;
        EXPECT_TRUE(all_nan(slerp(a, nanq<T>(), t))) << t;
    }
    EXPECT_TRUE(all_nan(slerp(a, b, nan_v<T>())));
}
TYPED_TEST(EdgeInterpolate, slerp_with_infinite_t_or_an_infinite_end_is_nan) {
    using T = TypeParam;
    const quat<T> a = qa<T>(), b = qb<T>();
    EXPECT_TRUE(any_nan(slerp(a, b, inf_v<T>())));
    EXPECT_TRUE(any_nan(slerp(a, b, -inf_v<T>())));
    EXPECT_TRUE(any_nan(slerp(a, Q<T>(inf_v<T>(), 0, 0, 0), T(0.5))));
}
TYPED_TEST(EdgeInterpolate, slerp_with_a_zero_end_is_all_nan) {
    using T = TypeParam;
    const quat<T> z = Q<T>(0, 0, 0, 0);
    for (const T t : {T(0.25), T(0.5), T(0.75)}) {
        EXPECT_TRUE(all_nan(slerp(z, qb<T>(), t))) << t;
        EXPECT_TRUE(all_nan(slerp(qa<T>(), z, t))) << t;
        EXPECT_TRUE(all_nan(slerp(z, z, t))) << t;
    }
}
TYPED_TEST(EdgeInterpolate, slerp_outside_zero_to_one_extrapolates_along_the_great_circle) {
    using T = TypeParam;
    const quat<T> a = quat<T>::identity(), b = quat<T>::from_axis_angle(vec3<T>{0, 0, 1}, T(0.5));
    EXPECT_LE(max_diff(slerp(a, b, T(2)), quat<T>::from_axis_angle(vec3<T>{0, 0, 1}, T(1))),
              tol<T>(4));
    EXPECT_LE(max_diff(slerp(a, b, T(-1)), quat<T>::from_axis_angle(vec3<T>{0, 0, 1}, T(-0.5))),
              tol<T>(4));
}

// ---- complex slerp --------------------------------------------------------------------------------
TYPED_TEST(EdgeInterpolate,
           complex_slerp_end_points_are_exact_and_a_half_turn_goes_counter_clockwise) {
    using T = TypeParam;
    const complex<T> a{T(0.6), T(0.8)}, b{T(-0.8), T(0.6)};
    EXPECT_TRUE(same_bits(slerp(a, b, T(0)), a));
    EXPECT_TRUE(same_bits(slerp(a, b, T(1)), b));
    const complex<T> h = slerp(complex<T>{1, 0}, complex<T>{-1, 0}, T(0.5));
    EXPECT_LE(max_diff(h, complex<T>{0, 1}), tol<T>(1)); // +π: through +i
}
TYPED_TEST(EdgeInterpolate, complex_slerp_of_nan_is_nan_even_at_t_one) {
    using T = TypeParam;
    const complex<T> a{T(0.6), T(0.8)}, n{nan_v<T>(), 0};
    for (const T t : {T(0), T(0.5), T(1)}) {
        EXPECT_TRUE(any_nan(slerp(n, a, t))) << t;
        EXPECT_TRUE(any_nan(slerp(a, n, t))) << t;
    }
    EXPECT_TRUE(any_nan(slerp(a, a, nan_v<T>())));
}

// ---- nlerp and slerp_fast -------------------------------------------------------------------------
TYPED_TEST(EdgeInterpolate, nlerp_at_t_zero_is_a_normalized_and_zero_or_nan_inputs_give_nan) {
    using T = TypeParam;
    const quat<T> a = qa<T>(), b = qb<T>();
    EXPECT_TRUE(same_bits(nlerp(T(2) * a, b, T(0)), normalize(T(2) * a)));
    EXPECT_TRUE(all_nan(nlerp(Q<T>(0, 0, 0, 0), Q<T>(0, 0, 0, 0), T(0.5))));
    EXPECT_TRUE(all_nan(nlerp(Q<T>(0, 0, 0, 0), b, T(0))));
    EXPECT_TRUE(all_nan(nlerp(a, nanq<T>(), T(0.5))));
    EXPECT_TRUE(all_nan(nlerp(a, b, nan_v<T>())));
}
// Regression (float took a t = 0 shortcut to normalize(a) and dropped the NaN of b).
TYPED_TEST(EdgeInterpolate, nlerp_with_a_nan_end_at_t_zero_is_nan) {
    using T = TypeParam;
    const quat<T> a = qa<T>();
    EXPECT_TRUE(all_nan(nlerp(a, nanq<T>(), T(0))));
    EXPECT_TRUE(all_nan(nlerp(a, Q<T>(0, 0, nan_v<T>(), 0), T(0))));
    EXPECT_TRUE(all_nan(nlerp(nanq<T>(), a, T(1))));
}
TYPED_TEST(EdgeInterpolate, slerp_fast_end_points_are_exact_and_nan_gives_nan) {
    using T = TypeParam;
    const quat<T> a = qa<T>(), b = qb<T>();
    EXPECT_TRUE(same_bits(slerp_fast(a, b, T(0)), a));
    EXPECT_TRUE(same_bits(slerp_fast(a, b, T(1)), b));
    EXPECT_TRUE(same_bits(slerp_fast(a, -b, T(1)), b));
    EXPECT_TRUE(all_nan(slerp_fast(a, nanq<T>(), T(0.5))));
    EXPECT_TRUE(all_nan(slerp_fast(nanq<T>(), b, T(0.5))));
    EXPECT_TRUE(all_nan(slerp_fast(a, b, nan_v<T>()))); // NaN passes the [0, 1] check
}
TYPED_TEST(EdgeInterpolate, slerp_fast_outside_zero_to_one_fails_the_precondition_check) {
    using T = TypeParam;
#if defined(NDEBUG)
    EXPECT_TRUE(all_finite(slerp_fast(qa<T>(), qb<T>(), T(2)))); // finite, but off the arc
#else
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH((void)slerp_fast(qa<T>(), qb<T>(), T(1.5)), "t must be in");
    EXPECT_DEATH((void)slerp_fast(qa<T>(), qb<T>(), -inf_v<T>()), "t must be in");
#endif
}

// ---- squad ----------------------------------------------------------------------------------------
TYPED_TEST(EdgeInterpolate, squad_tangent_of_equal_keyframes_is_the_keyframe_and_nan_gives_nan) {
    using T = TypeParam;
    const quat<T> a = qa<T>();
    EXPECT_LE(max_diff(squad_tangent(a, a, a), a), tol<T>(2));
    EXPECT_LE(max_diff(squad_tangent(-a, a, -a), a), tol<T>(2)); // neighbours' signs do not matter
    EXPECT_TRUE(all_nan(squad_tangent(a, nanq<T>(), a)));
    EXPECT_TRUE(any_nan(squad_tangent(nanq<T>(), a, a)));
}
TYPED_TEST(EdgeInterpolate, squad_at_t_zero_and_one_gives_the_keyframes_and_nan_gives_nan) {
    using T = TypeParam;
    const quat<T> a = qa<T>(), b = qb<T>();
    const quat<T> s0 = squad_tangent(a, a, b), s1 = squad_tangent(a, b, b);
    EXPECT_LE(max_diff(squad(a, b, s0, s1, T(0)), a), tol<T>(2));
    EXPECT_LE(max_diff(squad(a, b, s0, s1, T(1)), b), tol<T>(2));
    EXPECT_LE(max_diff(squad(a, -b, s0, -s1, T(1)), b), tol<T>(2)); // short way: q1 and s1 negated
    EXPECT_TRUE(all_nan(squad(a, b, s0, s1, nan_v<T>())));
    EXPECT_TRUE(any_nan(squad(a, b, nanq<T>(), s1, T(0.5))));
}

// ---- motion ---------------------------------------------------------------------------------------
TYPED_TEST(EdgeInterpolate, rotate_towards_returns_from_for_no_turn_and_to_when_within_reach) {
    using T = TypeParam;
    const quat<T> a = qa<T>(), b = qb<T>();
    EXPECT_TRUE(same_bits(rotate_towards(a, b, T(0)), a));
    EXPECT_TRUE(same_bits(rotate_towards(a, b, T(-1)), a));
    EXPECT_TRUE(same_bits(rotate_towards(a, b, T(4)), b));
    EXPECT_TRUE(same_bits(rotate_towards(a, b, inf_v<T>()), b));
    EXPECT_TRUE(same_bits(rotate_towards(a, -a, T(0)), -a)); // angle 0 ≤ 0: `to` itself
}
TYPED_TEST(EdgeInterpolate, rotate_towards_with_nan_anywhere_is_all_nan) {
    using T = TypeParam;
    const quat<T> a = qa<T>(), b = qb<T>();
    EXPECT_TRUE(all_nan(rotate_towards(a, b, nan_v<T>())));
    EXPECT_TRUE(all_nan(rotate_towards(nanq<T>(), b, T(0.1))));
    EXPECT_TRUE(all_nan(rotate_towards(a, nanq<T>(), inf_v<T>())));
}
TYPED_TEST(EdgeInterpolate,
           angular_velocity_of_equal_orientations_is_zero_and_dt_zero_is_not_finite) {
    using T = TypeParam;
    const quat<T> a = qa<T>(), b = qb<T>();
    // a·ā rounds to (1 ± ε, ~ε): the velocity is zero to a few ε, not exactly.
    EXPECT_LE(length(angular_velocity_world(a, a, T(1))), tol<T>(4));
    EXPECT_LE(length(angular_velocity_body(a, -a, T(1))), tol<T>(4));
    EXPECT_TRUE(same_bits(angular_velocity_world(quat<T>::identity(), quat<T>::identity(), T(1)),
                          vec3<T>{}));
    EXPECT_FALSE(all_finite(angular_velocity_world(a, b, T(0))));
    EXPECT_FALSE(all_finite(angular_velocity_body(a, b, T(0))));
    EXPECT_TRUE(all_nan(angular_velocity_world(a, nanq<T>(), T(1))));
    EXPECT_TRUE(all_nan(angular_velocity_body(a, b, nan_v<T>())));
}
TYPED_TEST(EdgeInterpolate,
           integrate_with_zero_rate_or_zero_step_returns_q_exactly_and_nan_gives_nan) {
    using T = TypeParam;
    const quat<T> a = qa<T>();
    EXPECT_TRUE(same_bits(integrate_world(a, vec3<T>{}, T(1)), a));
    EXPECT_TRUE(same_bits(integrate_body(a, vec3<T>{1, 2, 3}, T(0)), a));
    // signed zeros survive too (identity · q alone would turn −0 − (−0·x) into +0)
    const quat<T> z = quat<T>::from_wxyz(T(-0.0), T(0.6), T(-0.0), T(-0.8));
    EXPECT_TRUE(same_bits(integrate_world(z, vec3<T>{T(-0.0), 0, 0}, T(1)), z));
    EXPECT_TRUE(same_bits(integrate_body(z, vec3<T>{}, T(2)), z));
    EXPECT_TRUE(same_bits(integrate_world(z, vec3<T>{1, 2, 3}, T(-0.0)), z));
    EXPECT_TRUE(all_nan(integrate_world(a, vec3<T>{nan_v<T>(), 0, 0}, T(1))));
    EXPECT_TRUE(all_nan(integrate_body(a, vec3<T>{1, 0, 0}, inf_v<T>())));
}
TYPED_TEST(EdgeInterpolate, make_continuous_with_zero_or_one_keyframes_does_nothing) {
    using T = TypeParam;
    make_continuous(static_cast<quat<T>*>(nullptr), 0);
    quat<T> one[1] = {-qa<T>()};
    make_continuous(one, 1);
    EXPECT_TRUE(same_bits(one[0], -qa<T>()));
    quat<T> two[2] = {qa<T>(), -qa<T>()};
    make_continuous(two, 2);
    EXPECT_TRUE(same_bits(two[1], qa<T>()));
    quat<T> with_nan[2] = {qa<T>(), nanq<T>()}; // NaN · q < 0 is false: left as it is
    make_continuous(with_nan, 2);
    EXPECT_TRUE(std::isnan(with_nan[1].w));
}

} // namespace
