// Edge cases of construct.hpp: equal, opposite, zero, NaN, ±∞, denormal and huge vectors for
// rotation_between and look_rotation; degenerate random generators; half turns in swing–twist; empty,
// zero-weight, NaN and zero-quaternion means — one test per row of docs/edge_cases.md.
#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gyro/construct.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeConstruct : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeConstruct, Scalars, );

/// A generator that always returns the same value (its minimum or its maximum).
struct constant_generator {
    using result_type = std::uint32_t;
    std::uint32_t value;
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return 0xffffffffu; }
    result_type operator()() noexcept { return value; }
};

template <class T> bool maps(quat<T> q, vec3<T> from, vec3<T> to, T tol) {
    return max_diff(rotate(q, normalize(from)), normalize(to)) <= tol;
}

// ---- rotation_between -----------------------------------------------------------------------------
TYPED_TEST(EdgeConstruct, rotation_between_equal_directions_is_exactly_the_identity) {
    using T = TypeParam;
    for (const vec3<T> v : {vec3<T>{1, 2, 3}, vec3<T>{0, 0, -1}, vec3<T>{denorm_v<T>(), 0, 0}}) {
        EXPECT_TRUE(same_bits(rotation_between(v, v), quat<T>::identity())) << v.x;
        EXPECT_TRUE(same_bits(rotation_between(v, T(8) * v), quat<T>::identity())) << v.x;
    }
}
TYPED_TEST(EdgeConstruct, rotation_between_opposite_directions_is_the_documented_half_turn) {
    using T = TypeParam;
    // x̂ → −x̂: axis normalize(x̂ × ŷ) = ẑ (ŷ: the first of the smallest |components|).
    EXPECT_EQ(rotation_between(vec3<T>{1, 0, 0}, vec3<T>{-1, 0, 0}),
              Q<T>(0, 0, 0, 1)); // x may be −0
    const vec3<T> v{1, -2, 3};
    const quat<T> q = rotation_between(v, -v);
    EXPECT_TRUE(same_scalar(q.w, T(0)));
    EXPECT_LE(std::fabs(dot(q.vec(), v)), tol<T>(4)); // the axis is perpendicular to v
    EXPECT_TRUE(maps(q, v, -v, tol<T>(4)));
}
TYPED_TEST(EdgeConstruct, rotation_between_zero_nan_or_infinite_vectors_is_all_nan) {
    using T = TypeParam;
    const vec3<T> a{1, 2, 3};
    for (const vec3<T> bad : {vec3<T>{}, vec3<T>{nan_v<T>(), 0, 0}, vec3<T>{0, inf_v<T>(), 0}}) {
        EXPECT_TRUE(all_nan(rotation_between(a, bad)));
        EXPECT_TRUE(all_nan(rotation_between(bad, a)));
        EXPECT_FALSE(try_rotation_between(a, bad).has_value());
        EXPECT_FALSE(try_rotation_between(bad, a).has_value());
    }
}
TYPED_TEST(EdgeConstruct, rotation_between_denormal_and_huge_vectors_ignores_their_lengths) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    const quat<T> ref = rotation_between(vec3<T>{1, 0, 0}, vec3<T>{0, 1, 1});
    EXPECT_LE(max_diff(rotation_between(vec3<T>{d, 0, 0}, vec3<T>{0, m, m}), ref), tol<T>(2));
    EXPECT_LE(max_diff(rotation_between(vec3<T>{m, 0, 0}, vec3<T>{0, d, d}), ref), tol<T>(2));
    EXPECT_TRUE(try_rotation_between(vec3<T>{d, 0, 0}, vec3<T>{0, m, m}).has_value());
}

// ---- look_rotation / view_rotation ----------------------------------------------------------------
TYPED_TEST(EdgeConstruct, look_rotation_with_up_parallel_to_forward_or_zero_vectors_is_all_nan) {
    using T = TypeParam;
    const vec3<T> f{0, 0, -1}, up{0, 1, 0};
    for (const auto& fu : {std::pair{f, f}, std::pair{f, T(-3) * f}, std::pair{f, vec3<T>{}},
                           std::pair{vec3<T>{}, up}, std::pair{vec3<T>{nan_v<T>(), 0, 0}, up},
                           std::pair{f, vec3<T>{0, inf_v<T>(), 0}}}) {
        EXPECT_TRUE(all_nan(look_rotation(fu.first, fu.second)));
        EXPECT_TRUE(all_nan(view_rotation(fu.first, fu.second)));
        EXPECT_FALSE(try_look_rotation(fu.first, fu.second).has_value());
    }
    EXPECT_EQ(look_rotation(f, up), quat<T>::identity()); // −z forward, +y up (y may be −0)
}
TYPED_TEST(EdgeConstruct, look_rotation_of_denormal_and_huge_vectors_ignores_their_lengths) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    const quat<T> ref = look_rotation(vec3<T>{1, 0, 0}, vec3<T>{0, 0, 1});
    EXPECT_LE(max_diff(look_rotation(vec3<T>{d, 0, 0}, vec3<T>{0, 0, m}), ref), tol<T>(2));
    EXPECT_LE(max_diff(view_rotation(vec3<T>{m, 0, 0}, vec3<T>{0, 0, d}), conjugate(ref)),
              tol<T>(2));
}

// ---- random_rotation ------------------------------------------------------------------------------
TYPED_TEST(EdgeConstruct,
           random_rotation_from_a_constant_generator_is_still_a_unit_canonical_quaternion) {
    using T = TypeParam;
    for (const std::uint32_t v : {0u, 0xffffffffu, 0x80000000u}) {
        constant_generator g{v};
        const quat<T> q = random_rotation<T>(g);
        EXPECT_LE(unit_error(q), tol<T>(2)) << v;
        EXPECT_GE(q.w, T(0)) << v;
    }
}

// ---- swing–twist ----------------------------------------------------------------------------------
TYPED_TEST(EdgeConstruct, swing_twist_of_a_perpendicular_half_turn_is_the_identity_twist) {
    using T = TypeParam;
    const quat<T> q = Q<T>(0, 1, 0, 0); // half turn about x, twist axis z
    const swing_twist_decomposition<T> st = swing_twist(q, vec3<T>{0, 0, 1});
    EXPECT_TRUE(same_bits(st.twist, quat<T>::identity()));
    EXPECT_TRUE(same_bits(st.swing, q));
    EXPECT_TRUE(same_scalar(twist_angle(q, vec3<T>{0, 0, 1}), T(0)));
}
TYPED_TEST(EdgeConstruct, swing_twist_and_twist_angle_of_nan_are_nan) {
    using T = TypeParam;
    const quat<T> n = Q<T>(nan_v<T>(), 0, 0, 0);
    const swing_twist_decomposition<T> st = swing_twist(n, vec3<T>{0, 0, 1});
    EXPECT_TRUE(all_nan(st.twist));
    EXPECT_TRUE(all_nan(st.swing));
    EXPECT_TRUE(std::isnan(twist_angle(n, vec3<T>{0, 0, 1})));
    EXPECT_TRUE(std::isnan(twist_angle(quat<T>::identity(), vec3<T>{nan_v<T>(), 0, 0})));
}
TYPED_TEST(EdgeConstruct, twist_angle_of_q_and_minus_q_agree_and_a_half_turn_about_the_axis_is_pi) {
    using T = TypeParam;
    const quat<T> q = normalize(Q<T>(1, 2, 3, 4));
    EXPECT_TRUE(same_scalar(twist_angle(q, vec3<T>{0, 1, 0}), twist_angle(-q, vec3<T>{0, 1, 0})));
    EXPECT_EQ(twist_angle(Q<T>(0, 0, 0, 1), vec3<T>{0, 0, 1}), pi<T>);
    EXPECT_EQ(twist_angle(Q<T>(-T(0), 0, 0, -1), vec3<T>{0, 0, 1}), pi<T>);
    // The half turn about −axis is the same rotation: +π too (2·atan2(−1, +0) would be −π).
    EXPECT_EQ(twist_angle(Q<T>(0, 0, 0, -1), vec3<T>{0, 0, 1}), pi<T>);
    EXPECT_EQ(twist_angle(Q<T>(-T(0), 0, 0, 1), vec3<T>{0, 0, 1}), pi<T>);
    EXPECT_EQ(twist_angle(Q<T>(0, T(-0.6), 0, T(0.8)), vec3<T>{T(-0.6), 0, T(0.8)}), pi<T>);
    EXPECT_TRUE(std::isnan(twist_angle(Q<T>(0, nan_v<T>(), 0, 0), vec3<T>{1, 0, 0})));
}
TYPED_TEST(EdgeConstruct, swing_twist_with_a_non_unit_axis_fails_the_precondition_check) {
    using T = TypeParam;
#if defined(NDEBUG)
    EXPECT_TRUE(all_finite(swing_twist(quat<T>::identity(), vec3<T>{0, 0, 2}).twist));
#else
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH((void)swing_twist(quat<T>::identity(), vec3<T>{0, 0, 2}), "unit vector");
    EXPECT_DEATH((void)swing_twist(quat<T>::identity(), vec3<T>{}), "unit vector");
#endif
}

// ---- mean -----------------------------------------------------------------------------------------
TYPED_TEST(EdgeConstruct, mean_of_nothing_zero_weights_or_nan_is_all_nan) {
    using T = TypeParam;
    const quat<T> q[2] = {normalize(Q<T>(1, 2, 3, 4)), quat<T>::identity()};
    const T zero_w[2] = {0, 0}, nan_w[2] = {1, nan_v<T>()}, inf_w[2] = {1, inf_v<T>()};
    EXPECT_TRUE(all_nan(mean(q, std::size_t(0))));
    EXPECT_TRUE(all_nan(mean(static_cast<const quat<T>*>(nullptr), std::size_t(0))));
    EXPECT_TRUE(all_nan(mean(q, zero_w, 2)));
    EXPECT_TRUE(all_nan(mean(q, nan_w, 2)));
    EXPECT_TRUE(all_nan(mean(q, inf_w, 2)));
    const quat<T> with_nan[2] = {q[0], Q<T>(nan_v<T>(), 0, 0, 0)};
    EXPECT_TRUE(all_nan(mean(with_nan, 2)));
}
TYPED_TEST(EdgeConstruct, mean_of_q_and_minus_q_is_canonical_q) {
    using T = TypeParam;
    const quat<T> a = normalize(Q<T>(1, 2, 3, 4));
    const quat<T> q[3] = {a, -a, a};
    EXPECT_LE(max_diff(mean(q, 3), a), tol<T>(4));
}
TYPED_TEST(EdgeConstruct, mean_of_zero_quaternions_only_is_all_nan) {
    using T = TypeParam;
    const quat<T> zeros[2] = {Q<T>(0, 0, 0, 0), Q<T>(0, 0, 0, 0)};
    EXPECT_TRUE(all_nan(mean(zeros, 2))); // M = 0: every direction is an eigenvector, no mean
}

} // namespace
