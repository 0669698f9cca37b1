// Edge cases of lie.hpp (SO(3); the SE(3) part is in rigid_edge_test.cpp): hat and vee, the
// Jacobians at zero, of NaN, ±∞, huge and denormal rotation vectors — one test per row of
// docs/edge_cases.md, checking exactly the documented answer.
#include <gyro/lie.hpp>

#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeLie : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeLie, Scalars, );

TYPED_TEST(EdgeLie, hat_and_vee_are_exact_inverses_and_pass_nan_and_infinity_through) {
    using T = TypeParam;
    const T m = max_v<T>(), d = denorm_v<T>();
    for (const vec3<T> v : {vec3<T>{m, -m, d}, vec3<T>{-T(0), 0, 1}, vec3<T>{inf_v<T>(), 0, 0}})
        EXPECT_TRUE(same_bits(vee(hat(v)), v));
    EXPECT_TRUE(std::isnan(vee(hat(vec3<T>{nan_v<T>(), 0, 0})).x));
    EXPECT_TRUE(std::isnan(hat(vec3<T>{0, nan_v<T>(), 0})(0, 2)));
}
TYPED_TEST(EdgeLie, vee_of_a_matrix_with_huge_entries_does_not_overflow) {
    using T = TypeParam;
    mat3<T> a = mat3<T>::zero();
    a(2, 1) = max_v<T>();
    a(1, 2) = -max_v<T>(); // (a − aᵀ)/2 = max: a − b alone would overflow
    EXPECT_EQ(vee(a).x, max_v<T>());
    a(1, 2) = max_v<T>(); // symmetric part only
    EXPECT_TRUE(same_scalar(vee(a).x, T(0)));
}
TYPED_TEST(EdgeLie, jacobians_at_zero_are_exactly_the_identity) {
    using T = TypeParam;
    const vec3<T> z{};
    EXPECT_TRUE(is_identity_exactly(left_jacobian(z)));
    EXPECT_TRUE(is_identity_exactly(right_jacobian(z)));
    EXPECT_EQ(left_jacobian_inverse(z), mat3<T>::identity());
    EXPECT_EQ(right_jacobian_inverse(z), mat3<T>::identity());
}
TYPED_TEST(EdgeLie, jacobians_of_nan_or_infinity_are_all_nan) {
    using T = TypeParam;
    for (const vec3<T> v : {vec3<T>{nan_v<T>(), 0, 0}, vec3<T>{0, 0, -inf_v<T>()}}) {
        EXPECT_TRUE(all_nan(left_jacobian(v)));
        EXPECT_TRUE(all_nan(right_jacobian(v)));
        EXPECT_TRUE(all_nan(left_jacobian_inverse(v)));
        EXPECT_TRUE(all_nan(right_jacobian_inverse(v)));
    }
}
TYPED_TEST(EdgeLie, jacobians_of_huge_and_denormal_rotation_vectors_are_finite) {
    using T = TypeParam;
    const vec3<T> huge{T(1e30), T(-2e30), 0}, tiny{denorm_v<T>(), 0, 0};
    EXPECT_TRUE(all_finite(left_jacobian(huge)));
    EXPECT_TRUE(all_finite(right_jacobian(huge)));
    EXPECT_TRUE(all_finite(left_jacobian_inverse(huge))); // entries grow like θ/2
    EXPECT_EQ(left_jacobian(tiny), mat3<T>::identity());
    EXPECT_EQ(left_jacobian_inverse(tiny), mat3<T>::identity());
    EXPECT_TRUE(all_finite(left_jacobian_inverse(vec3<T>{two_pi<T>, 0, 0}))); // nearest T to 2π
}

} // namespace
