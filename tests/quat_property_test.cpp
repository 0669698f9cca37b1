// Accuracy of gyro/quat.hpp against the higher-precision reference (tests/support/reference.hpp) on
// >= 10^5 random inputs per operation plus the hard cases of docs/targets.md: the checks of
// tests/support/quat_checks.hpp at full size (quat_test runs them on 10^4). Each prints one
// "[gyro-accuracy]" line per measure (worst, mean, rms in eps or ulp, and the worst input) and
// asserts the docs/targets.md target. Set GYRO_PROPERTY_SCALE=k to run k times as many random cases.
#include "support/property.hpp"
#include "support/quat_checks.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cstddef>

namespace {

using namespace gyro_test;

// Every case needs a reference precision above T's: skipped, once for the suite, where there is none.
template <class T> class quat_accuracy : public ::testing::Test {
protected:
    void SetUp() override {
        if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    }
};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(quat_accuracy, scalar_types, );

constexpr std::size_t base_cases = 100000;

TYPED_TEST(quat_accuracy, rotate_is_within_target_times_length_of_q_v_qbar) {
    quat_checks::rotate_is_within_3eps_times_length_of_q_v_qbar<TypeParam>(
        property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, to_matrix_entries_are_within_target) {
    quat_checks::to_matrix_entries_are_within_2eps<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, to_matrix_is_orthonormal_to_target) {
    quat_checks::to_matrix_is_orthonormal_to_target<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, to_quat_of_rounded_rotation_matrices_is_within_target) {
    quat_checks::to_quat_of_rounded_rotation_matrices_is_within_target<TypeParam>(
        property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, quat_to_matrix_to_quat_round_trip_is_within_target) {
    quat_checks::quat_to_matrix_to_quat_round_trip_is_within_target<TypeParam>(
        property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, from_rotation_vector_is_within_target_relative) {
    quat_checks::from_rotation_vector_is_within_4ulp_relative<TypeParam>(
        property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, to_rotation_vector_is_within_target_relative) {
    quat_checks::to_rotation_vector_is_within_4ulp_relative<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, exp_of_pure_quaternions_and_log_of_unit_quaternions_are_within_target) {
    quat_checks::exp_of_pure_quaternions_and_log_of_unit_quaternions_are_within_4ulp<TypeParam>(
        property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, exp_of_log_gives_back_q) {
    quat_checks::exp_of_log_gives_back_q<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, pow_of_unit_quaternions_is_within_target_times_max_1_t) {
    quat_checks::pow_of_unit_quaternions_is_within_4eps_times_max_1_t<TypeParam>(
        property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, angle_of_q_is_within_target) {
    quat_checks::angle_of_q_is_within_3ulp<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, angle_between_rotations_is_within_target) {
    quat_checks::angle_between_rotations_is_within_3ulp<TypeParam>(property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, normalize_gives_norm_within_target_of_1_at_every_scale) {
    quat_checks::normalize_gives_norm_within_2eps_of_1_at_every_scale<TypeParam>(
        property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, inverse_is_within_target_relative_at_every_scale) {
    quat_checks::inverse_is_within_3eps_relative_at_every_scale<TypeParam>(
        property_cases(base_cases));
}
TYPED_TEST(quat_accuracy, product_is_within_target_of_the_exact_product_normwise) {
    quat_checks::product_is_within_2eps_of_the_exact_product_normwise<TypeParam>(
        property_cases(base_cases));
}

} // namespace
