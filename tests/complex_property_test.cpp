// Accuracy of gyro/complex.hpp (abs, arg, inverse, division, exp, log, pow, normalize) against the
// higher-precision reference on 10⁵ random inputs plus the edge cases: the checks of
// tests/support/complex_checks.hpp at full size (complex_test runs them on 10⁴). Set
// GYRO_PROPERTY_SCALE=k for k times as many.
#include "support/complex_checks.hpp"
#include "support/property.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cstddef>

namespace {

using namespace gyro_test;

template <class T> class complex_accuracy : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(complex_accuracy, scalar_types, );

constexpr std::size_t base_cases = 100000;

TYPED_TEST(complex_accuracy, abs_and_arg_are_within_target) {
    if (!have_reference<TypeParam>) GTEST_SKIP() << "no reference precision above long double";
    complex_checks::abs_and_arg_are_within_2ulp<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(complex_accuracy, inverse_and_division_are_accurate_at_every_scale) {
    if (!have_reference<TypeParam>) GTEST_SKIP() << "no reference precision above long double";
    complex_checks::inverse_and_division_are_accurate_at_every_scale<TypeParam>(
        property_cases(base_cases));
}
TYPED_TEST(complex_accuracy, exp_log_and_pow_are_within_their_bounds) {
    if (!have_reference<TypeParam>) GTEST_SKIP() << "no reference precision above long double";
    complex_checks::exp_log_and_pow_are_within_their_bounds<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(complex_accuracy, normalize_is_unit_to_target_at_every_scale) {
    if (!have_reference<TypeParam>) GTEST_SKIP() << "no reference precision above long double";
    complex_checks::normalize_is_unit_to_2eps_at_every_scale<TypeParam>(property_cases(base_cases));
}

} // namespace
