// Edge cases of vec.hpp: what each public function returns for zero, NaN, ±∞, denormal and huge
// input — one test per row of docs/edge_cases.md, checking exactly the documented answer (bit for
// bit where the doc says "exactly").
#include <gyro/vec.hpp>

#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeVec : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeVec, Scalars, );

TYPED_TEST(EdgeVec, length_of_zero_is_plus_zero) {
    using T = TypeParam;
    EXPECT_TRUE(same_scalar(length(vec3<T>{}), T(0)));
    EXPECT_TRUE(same_scalar(length(vec3<T>{-T(0), -T(0), -T(0)}), T(0)));
    EXPECT_TRUE(same_scalar(length(vec2<T>{}), T(0)));
}
TYPED_TEST(EdgeVec, length_of_denormal_components_is_exact) {
    using T = TypeParam;
    const T d = denorm_v<T>();
    EXPECT_EQ(length(vec3<T>{d, 0, 0}), d);
    EXPECT_EQ(length(vec3<T>{3 * d, 0, 4 * d}), 5 * d);
    EXPECT_EQ(length(vec2<T>{4 * d, 3 * d}), 5 * d);
}
TYPED_TEST(EdgeVec, length_of_huge_components_is_exact_below_overflow) {
    using T = TypeParam;
    const T a = pow2<T>(lim<T>::max_exponent - 3); // 4a = 2^(max_exponent − 1) is finite
    EXPECT_EQ(length(vec3<T>{3 * a, 4 * a, 0}), 5 * a);
    EXPECT_EQ(length(vec2<T>{-3 * a, 4 * a}), 5 * a);
}
TYPED_TEST(EdgeVec, length_overflows_to_infinity_only_when_the_true_length_does) {
    using T = TypeParam;
    EXPECT_EQ(length(vec3<T>{max_v<T>(), max_v<T>(), 0}), inf_v<T>());
    EXPECT_EQ(length(vec3<T>{max_v<T>(), 0, 0}), max_v<T>());
}
TYPED_TEST(EdgeVec, length_of_nan_is_nan_even_next_to_infinity_and_of_infinity_is_infinity) {
    using T = TypeParam;
    EXPECT_TRUE(std::isnan(length(vec3<T>{nan_v<T>(), 0, 0})));
    EXPECT_TRUE(std::isnan(length(vec3<T>{inf_v<T>(), nan_v<T>(), 0})));
    EXPECT_TRUE(std::isnan(length(vec3<T>{nan_v<T>(), 0, -inf_v<T>()})));
    EXPECT_TRUE(std::isnan(length(vec2<T>{0, nan_v<T>()})));
    EXPECT_EQ(length(vec3<T>{0, -inf_v<T>(), 1}), inf_v<T>());
    EXPECT_EQ(length(vec2<T>{inf_v<T>(), max_v<T>()}), inf_v<T>());
}
TYPED_TEST(EdgeVec, normalize_of_zero_is_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(normalize(vec3<T>{})));
    EXPECT_TRUE(all_nan(normalize(vec2<T>{-T(0), T(0)})));
}
TYPED_TEST(EdgeVec, normalize_of_nan_or_infinity_is_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(normalize(vec3<T>{1, nan_v<T>(), 0})));
    EXPECT_TRUE(all_nan(normalize(vec3<T>{inf_v<T>(), 0, 0})));
    EXPECT_TRUE(all_nan(normalize(vec2<T>{0, -inf_v<T>()})));
}
TYPED_TEST(EdgeVec, normalize_of_denormal_and_huge_vectors_is_unit) {
    using T = TypeParam;
    const T d = denorm_v<T>();
    EXPECT_TRUE(same_bits(normalize(vec3<T>{d, 0, 0}), vec3<T>{1, 0, 0}));
    EXPECT_TRUE(same_bits(normalize(vec2<T>{0, -d}), vec2<T>{0, -1}));
    const vec3<T> u = normalize(vec3<T>{3 * d, 4 * d, 0});
    EXPECT_LE(max_diff(u, vec3<T>{T(3) / T(5), T(4) / T(5), 0}), tol<T>(1));
    // Components as large as max: ‖v‖ overflows, the direction does not.
    const T m = max_v<T>();
    const vec3<T> h = normalize(vec3<T>{m, m, -m});
    const T third = T(1) / std::sqrt(T(3));
    EXPECT_LE(max_diff(h, vec3<T>{third, third, -third}), tol<T>(1));
    const T half = std::sqrt(T(0.5));
    EXPECT_LE(max_diff(normalize(vec2<T>{m, m}), vec2<T>{half, half}), tol<T>(1));
}
TYPED_TEST(EdgeVec, try_normalize_refuses_zero_nan_and_infinity_and_accepts_denormal_and_huge) {
    using T = TypeParam;
    EXPECT_FALSE(try_normalize(vec3<T>{}).has_value());
    EXPECT_FALSE(try_normalize(vec3<T>{nan_v<T>(), 1, 0}).has_value());
    EXPECT_FALSE(try_normalize(vec3<T>{0, 0, -inf_v<T>()}).has_value());
    EXPECT_FALSE(try_normalize(vec2<T>{}).has_value());
    EXPECT_FALSE(try_normalize(vec2<T>{inf_v<T>(), 0}).has_value());
    ASSERT_TRUE(try_normalize(vec3<T>{0, denorm_v<T>(), 0}).has_value());
    EXPECT_TRUE(same_bits(*try_normalize(vec3<T>{0, denorm_v<T>(), 0}), vec3<T>{0, 1, 0}));
    ASSERT_TRUE(try_normalize(vec3<T>{max_v<T>(), max_v<T>(), 0}).has_value());
    EXPECT_TRUE(try_normalize(vec2<T>{max_v<T>(), max_v<T>()}).has_value());
}
TYPED_TEST(EdgeVec, angle_between_vectors_of_zero_nan_or_infinity_is_nan) {
    using T = TypeParam;
    const vec3<T> a{1, 2, 3};
    EXPECT_TRUE(std::isnan(angle(a, vec3<T>{})));
    EXPECT_TRUE(std::isnan(angle(vec3<T>{}, vec3<T>{})));
    EXPECT_TRUE(std::isnan(angle(a, vec3<T>{nan_v<T>(), 0, 0})));
    EXPECT_TRUE(std::isnan(angle(vec3<T>{0, inf_v<T>(), 0}, a)));
    EXPECT_TRUE(std::isnan(angle(vec2<T>{1, 0}, vec2<T>{})));
    EXPECT_TRUE(std::isnan(angle(vec2<T>{1, 0}, vec2<T>{nan_v<T>(), 0})));
    EXPECT_TRUE(std::isnan(angle(vec2<T>{inf_v<T>(), 0}, vec2<T>{1, 0})));
}
TYPED_TEST(EdgeVec, angle_between_parallel_vectors_is_exactly_zero_and_antiparallel_exactly_pi) {
    using T = TypeParam;
    const vec3<T> a{1, 2, 3};
    EXPECT_TRUE(same_scalar(angle(a, T(2) * a), T(0)));
    EXPECT_EQ(angle(a, T(-2) * a), pi<T>);
    EXPECT_TRUE(same_scalar(angle(vec2<T>{3, 4}, vec2<T>{6, 8}), T(0)));
    EXPECT_EQ(angle(vec2<T>{3, 4}, vec2<T>{-6, -8}), pi<T>);
}
TYPED_TEST(EdgeVec, angle_between_a_huge_and_a_denormal_vector_is_accurate) {
    using T = TypeParam;
    const T d = denorm_v<T>();
    const T got = angle(vec3<T>{max_v<T>(), 0, 0}, vec3<T>{d, d, 0});
    EXPECT_LE(std::fabs(got - pi<T> / T(4)), tol<T>(2));
    EXPECT_LE(std::fabs(angle(vec2<T>{0, max_v<T>()}, vec2<T>{d, 0}) - pi<T> / T(2)), tol<T>(2));
}
TYPED_TEST(EdgeVec, component_index_outside_the_range_reads_the_last_component) {
    using T = TypeParam;
    const vec3<T> v{1, 2, 3};
    const vec2<T> w{4, 5};
    EXPECT_EQ(v[7], T(3)); // no out-of-bounds access: operator[] selects, it does not offset
    EXPECT_EQ(v[-1], T(3));
    EXPECT_EQ(w[2], T(5));
}
TYPED_TEST(EdgeVec, dot_cross_and_arithmetic_follow_ieee_without_special_cases) {
    using T = TypeParam;
    const vec3<T> n{nan_v<T>(), 0, 0};
    EXPECT_TRUE(std::isnan(dot(n, vec3<T>{1, 1, 1})));
    EXPECT_TRUE(any_nan(cross(n, vec3<T>{0, 1, 0})));
    EXPECT_EQ(dot(vec3<T>{max_v<T>(), 0, 0}, vec3<T>{max_v<T>(), 0, 0}), inf_v<T>());
    EXPECT_FALSE(n == n);                                       // NaN ≠ NaN
    EXPECT_TRUE((vec3<T>{T(0), 0, 0} == vec3<T>{-T(0), 0, 0})); // +0 == −0
}

// ---- porting helpers: lerp -----------------------------------------------------------------------
TYPED_TEST(EdgeVec, lerp_is_exact_at_the_ends_and_follows_ieee_for_nan_and_infinity) {
    using T = TypeParam;
    const vec3<T> a{T(0.1), T(1), denorm_v<T>()}, b{T(2), -max_v<T>(), T(0)};
    EXPECT_TRUE(same_bits(lerp(a, b, T(0)), a)); // the denormal kept
    EXPECT_TRUE(same_bits(lerp(a, b, T(1)), b));
    // A −0 end comes back as a value (==): −0 + 0·d is +0.
    const vec3<T> z{-T(0), T(3), -T(0)};
    EXPECT_TRUE(lerp(z, b, T(0)) == z);
    EXPECT_TRUE(lerp(a, z, T(1)) == z);
    EXPECT_TRUE(all_nan(lerp(a, b, nan_v<T>())));
    EXPECT_TRUE(std::isnan(lerp(vec3<T>{}, vec3<T>{inf_v<T>(), 0, 0}, T(0)).x)); // 0·∞
    // b − a overflows: IEEE arithmetic, no rescaling
    EXPECT_FALSE(all_finite(lerp(vec3<T>{max_v<T>(), 0, 0}, vec3<T>{-max_v<T>(), 0, 0}, T(0.5))));
}

} // namespace
