// Edge cases of scalar.hpp: radians and degrees of NaN, ±∞, ±0 and the largest value; the
// constants — one test per row of docs/edge_cases.md, checking exactly the documented answer.
#include <gyro/scalar.hpp>

#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeScalar : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeScalar, Scalars, );

TYPED_TEST(EdgeScalar, radians_and_degrees_pass_nan_and_infinity_through) {
    using T = TypeParam;
    EXPECT_TRUE(std::isnan(radians(nan_v<T>())));
    EXPECT_TRUE(std::isnan(degrees(nan_v<T>())));
    EXPECT_EQ(radians(inf_v<T>()), inf_v<T>());
    EXPECT_EQ(degrees(-inf_v<T>()), -inf_v<T>());
}
TYPED_TEST(EdgeScalar, radians_and_degrees_keep_the_sign_of_zero) {
    using T = TypeParam;
    EXPECT_TRUE(same_scalar(radians(-T(0)), -T(0)));
    EXPECT_TRUE(same_scalar(degrees(T(0)), T(0)));
}
TYPED_TEST(EdgeScalar, degrees_of_the_largest_value_overflows_to_infinity_and_radians_does_not) {
    using T = TypeParam;
    EXPECT_EQ(degrees(max_v<T>()), inf_v<T>());
    EXPECT_TRUE(std::isfinite(radians(max_v<T>())));
}
TYPED_TEST(EdgeScalar, epsilon_is_the_machine_epsilon_and_pi_the_nearest_value) {
    using T = TypeParam;
    EXPECT_EQ(epsilon<T>(), lim<T>::epsilon());
    EXPECT_EQ(pi<T>, static_cast<T>(3.141592653589793238462643383279502884L));
    EXPECT_EQ(two_pi<T>, T(2) * pi<T>);
    EXPECT_EQ(half_pi<T>, pi<T> / T(2));
}

} // namespace
