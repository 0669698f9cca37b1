// Accuracy of gyro/vec.hpp (length, normalize, angle) against the higher-precision reference on
// 10⁵ random inputs plus the edge cases: the checks of tests/support/vec_checks.hpp at full size
// (vec_test runs them on 10⁴). Set GYRO_PROPERTY_SCALE=k for k times as many.
#include "support/property.hpp"
#include "support/scalar_types.hpp"
#include "support/vec_checks.hpp"

#include <gtest/gtest.h>

#include <cstddef>

namespace {

using namespace gyro_test;

template <class T> class vec_accuracy : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(vec_accuracy, scalar_types, );

constexpr std::size_t base_cases = 100000;

TYPED_TEST(vec_accuracy, length_is_within_target_at_every_scale) {
    if (!have_reference<TypeParam>) GTEST_SKIP() << "no reference precision above long double";
    vec_checks::length_is_within_2ulp_at_every_scale<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(vec_accuracy, normalize_is_unit_to_target_at_every_scale) {
    if (!have_reference<TypeParam>) GTEST_SKIP() << "no reference precision above long double";
    vec_checks::normalize_is_unit_to_2eps_at_every_scale<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(vec_accuracy, angle_between_vectors_is_within_target) {
    if (!have_reference<TypeParam>) GTEST_SKIP() << "no reference precision above long double";
    vec_checks::angle_between_vectors_is_within_target<TypeParam>(property_cases(base_cases));
}

} // namespace
