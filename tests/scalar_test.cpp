// Unit tests of gyro/scalar.hpp: the constants, epsilon, degree/radian conversion, and the helpers in
// gyro::detail (the math wrappers, max/min/clamp/square, NaN and sign tests, the safe-sum-of-squares
// test, scaled_norm, sinc, the exact subnormal lift and the wider evaluation type).
#include <gyro/scalar.hpp>

#include "support/reference.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>

namespace {

using namespace gyro_test;
namespace d = gyro::detail;

template <class T> class Scalar : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Scalar, scalar_types, );

TYPED_TEST(Scalar, pi_constants_are_the_nearest_values_of_T) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    using R = ref_t<T>;
    const R pi = rm::pi<R>();
    EXPECT_LE(ulp_error(gyro::pi<T>, pi), 0.5);
    EXPECT_LE(ulp_error(gyro::two_pi<T>, 2 * pi), 0.5);
    EXPECT_LE(ulp_error(gyro::half_pi<T>, pi / 2), 0.5);
    EXPECT_EQ(gyro::two_pi<T>, T(2) * gyro::pi<T>); // scaling by 2 is exact
    EXPECT_EQ(gyro::half_pi<T>, gyro::pi<T> / T(2));
}

TYPED_TEST(Scalar, epsilon_is_the_machine_epsilon) {
    using T = TypeParam;
    EXPECT_EQ(gyro::epsilon<T>(), std::numeric_limits<T>::epsilon());
    EXPECT_EQ(gyro::epsilon<T>(), std::ldexp(T(1), 1 - std::numeric_limits<T>::digits));
    EXPECT_EQ(T(1) + gyro::epsilon<T>() / T(2), T(1)); // ties to even: 1 + ε/2 rounds to 1
    EXPECT_GT(T(1) + gyro::epsilon<T>(), T(1));
}

TYPED_TEST(Scalar, radians_and_degrees_convert_with_one_rounding) {
    using T = TypeParam;
    EXPECT_EQ(gyro::radians(T(180)), gyro::pi<T>);
    GYRO_EXPECT_NEAR(gyro::radians(T(90)), gyro::half_pi<T>, tol<T>(1) * gyro::half_pi<T>);
    GYRO_EXPECT_NEAR(gyro::degrees(gyro::pi<T>), T(180), tol<T>(1) * T(180));
    EXPECT_EQ(gyro::radians(T(0)), T(0));
    EXPECT_EQ(gyro::degrees(T(0)), T(0));
    for (int deg = -720; deg <= 720; deg += 15) {
        const T x = static_cast<T>(deg);
        GYRO_EXPECT_NEAR(gyro::degrees(gyro::radians(x)), x, tol<T>(2) * std::fabs(x));
    }
}

TYPED_TEST(Scalar, math_wrappers_give_the_standard_results) {
    using T = TypeParam;
    for (const T x : {T(0.25), T(0.5), T(1), T(2), T(3), T(10)}) {
        EXPECT_EQ(d::sqrt(x), std::sqrt(x));
        EXPECT_EQ(d::abs(-x), x);
        EXPECT_EQ(d::sin(x), std::sin(x));
        EXPECT_EQ(d::cos(x), std::cos(x));
        EXPECT_EQ(d::atan2(x, T(1)), std::atan2(x, T(1)));
        EXPECT_EQ(d::exp(x), std::exp(x));
        EXPECT_EQ(d::log(x), std::log(x));
        EXPECT_EQ(d::pow(x, T(1.5)), std::pow(x, T(1.5)));
    }
    EXPECT_TRUE(d::signbit(T(-0.0)));
    EXPECT_FALSE(d::signbit(T(0)));
}

TYPED_TEST(Scalar, small_exact_helpers_do_what_their_names_say) {
    using T = TypeParam;
    EXPECT_EQ(d::max_of(T(1), T(2)), T(2));
    EXPECT_EQ(d::min_of(T(1), T(2)), T(1));
    EXPECT_EQ(d::clamp(T(5), T(0), T(1)), T(1));
    EXPECT_EQ(d::clamp(T(-5), T(0), T(1)), T(0));
    EXPECT_EQ(d::clamp(T(0.5), T(0), T(1)), T(0.5));
    EXPECT_EQ(d::square(T(-3)), T(9));
    EXPECT_TRUE(d::is_nan(d::quiet_nan<T>()));
    EXPECT_FALSE(d::is_nan(T(1)));
    EXPECT_FALSE(d::is_nan(d::infinity<T>()));
    EXPECT_GT(d::infinity<T>(), std::numeric_limits<T>::max());
    EXPECT_EQ(d::max_finite<T>(), std::numeric_limits<T>::max());
}

TYPED_TEST(Scalar, sign_of_counts_minus_zero_as_negative) {
    using T = TypeParam;
    EXPECT_EQ(d::sign_of(T(2)), T(1));
    EXPECT_EQ(d::sign_of(T(0)), T(1));
    EXPECT_EQ(d::sign_of(T(-0.0)), T(-1));
    EXPECT_EQ(d::sign_of(T(-3)), T(-1));
    EXPECT_EQ(d::sign_of(-d::infinity<T>()), T(-1));
}

TYPED_TEST(Scalar, a_sum_of_squares_is_safe_only_between_min_over_eps_and_max) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    EXPECT_EQ(d::safe_square_sum_min<T>(), L::min() / L::epsilon());
    EXPECT_TRUE(d::is_safe_square_sum(T(1)));
    EXPECT_TRUE(d::is_safe_square_sum(L::max()));
    EXPECT_TRUE(d::is_safe_square_sum(d::safe_square_sum_min<T>()));
    EXPECT_FALSE(d::is_safe_square_sum(d::safe_square_sum_min<T>() / T(2)));
    EXPECT_FALSE(d::is_safe_square_sum(T(0)));
    EXPECT_FALSE(d::is_safe_square_sum(L::infinity()));
    EXPECT_FALSE(d::is_safe_square_sum(L::quiet_NaN()));
}

TYPED_TEST(Scalar, scaled_norm_never_overflows_or_underflows_and_propagates_nan) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    EXPECT_EQ(d::scaled_norm(T(3), T(4)), T(5));
    EXPECT_EQ(d::scaled_norm(T(-3), T(0), T(4)), T(5));
    const int e = L::max_exponent * 5 / 8; // 2^e squared overflows
    const T big = std::ldexp(T(1), e), small = std::ldexp(T(1), -e);
    EXPECT_EQ(d::scaled_norm(3 * big, 4 * big), 5 * big);
    EXPECT_EQ(d::scaled_norm(3 * small, -4 * small), 5 * small);
    EXPECT_EQ(d::scaled_norm(3 * L::denorm_min(), 4 * L::denorm_min()), 5 * L::denorm_min());
    EXPECT_EQ(d::scaled_norm(L::max(), T(0)), L::max());
    EXPECT_EQ(d::scaled_norm(T(0), T(0), T(0)), T(0));
    EXPECT_TRUE(std::isnan(d::scaled_norm(L::quiet_NaN(), T(1))));
    EXPECT_TRUE(std::isnan(d::scaled_norm(T(1), L::quiet_NaN())));
    EXPECT_TRUE(std::isnan(d::scaled_norm(T(0), L::quiet_NaN()))); // the zero-maximum path
    EXPECT_TRUE(std::isnan(d::scaled_norm(L::infinity(), L::quiet_NaN())));
    EXPECT_TRUE(std::isnan(d::scaled_norm(L::quiet_NaN(), L::infinity())));
    EXPECT_EQ(d::scaled_norm(-L::infinity(), T(1)), L::infinity());
}

TYPED_TEST(Scalar, sinc_is_exactly_one_at_zero_and_sin_x_over_x_elsewhere) {
    using T = TypeParam;
    EXPECT_EQ(d::sinc(T(0)), T(1));
    EXPECT_EQ(d::sinc(T(-0.0)), T(1));
    EXPECT_EQ(d::sinc(std::numeric_limits<T>::min()), T(1));
    EXPECT_EQ(d::sinc(std::sqrt(gyro::epsilon<T>()) / T(4)), T(1)); // sin x rounds to x
    for (const T x : {T(0.1), T(1), T(3), T(-2)})
        EXPECT_EQ(d::sinc(x), std::sin(x) / x);
}

TYPED_TEST(Scalar, the_subnormal_lift_is_an_exact_power_of_two_that_makes_subnormals_normal) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    const T k = d::subnormal_lift<T>();
    EXPECT_EQ(k, std::ldexp(T(1), 2 * (L::digits - 1)));
    EXPECT_GE(L::denorm_min() * k, L::min()); // every subnormal lands in the normal range
    EXPECT_EQ((L::denorm_min() * T(3)) * k / k, L::denorm_min() * T(3));
    // lift_if_tiny: only sums of squares below min/ε are lifted.
    EXPECT_EQ(d::lift_if_tiny(T(3), T(9)), T(3));
    EXPECT_EQ(d::lift_if_tiny(L::denorm_min(), T(0)), L::denorm_min() * k);
}

TYPED_TEST(Scalar, the_wider_evaluation_type_is_double_for_float_only) {
    using T = TypeParam;
    if constexpr (std::is_same_v<T, float>)
        EXPECT_TRUE((std::is_same_v<d::wider_t<T>, double>));
    else
        EXPECT_TRUE((std::is_same_v<d::wider_t<T>, T>));
    EXPECT_TRUE((std::is_same_v<d::id_t<T>, T>));
}

} // namespace

// detail::atan2_for_float: the atan2 of the float Euler conversions (evaluated in double, then
// rounded to float). Within a few double ulps of std::atan2, atan2's signs of zero, NaN for NaN.
TEST(ScalarAtan2ForFloat, is_within_a_few_double_ulps_of_atan2_with_its_zeros_and_nan) {
    using gyro::detail::atan2_for_float;
    std::mt19937_64 g(2024);
    std::uniform_real_distribution<double> u(-1.0, 1.0), e(-30.0, 30.0);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        const double y = u(g) * std::exp2(e(g)), x = u(g) * std::exp2(e(g));
        const double want = std::atan2(y, x), got = atan2_for_float(y, x);
        const double ulps = std::fabs(got - want) / (std::numeric_limits<double>::epsilon() *
                                                     std::fmax(std::fabs(want), 1e-300));
        worst = std::fmax(worst, ulps);
        // rounded to float, the result is the float of glibc's atan2 or its neighbour (a double
        // rounding right at a float midpoint)
        EXPECT_LE(std::fabs(static_cast<float>(got) - static_cast<float>(want)),
                  std::numeric_limits<float>::epsilon() * static_cast<float>(std::fabs(want)))
            << y << " " << x;
    }
    EXPECT_LE(worst, 4.0);
    std::printf("[gyro] atan2_for_float vs atan2: worst %.2f double ulps over 2e5 pairs\n", worst);
    const double pi = 3.14159265358979323846, z = 0.0,
                 nan = std::numeric_limits<double>::quiet_NaN();
    const auto same = [](double a, double b) {
        return !(a < b) && !(b < a) && std::signbit(a) == std::signbit(b);
    };
    EXPECT_TRUE(same(atan2_for_float(z, z), 0.0));
    EXPECT_TRUE(same(atan2_for_float(-z, z), -0.0));
    EXPECT_TRUE(same(atan2_for_float(z, -z), pi));
    EXPECT_TRUE(same(atan2_for_float(-z, -z), -pi));
    EXPECT_TRUE(same(atan2_for_float(1.0, z), pi / 2));
    EXPECT_TRUE(same(atan2_for_float(-1.0, -z), -pi / 2));
    EXPECT_TRUE(same(atan2_for_float(z, -2.0), pi));
    EXPECT_TRUE(same(atan2_for_float(1.0, 1.0), pi / 4));
    EXPECT_TRUE(std::isnan(atan2_for_float(nan, 1.0)));
    EXPECT_TRUE(std::isnan(atan2_for_float(1.0, nan)));
    EXPECT_TRUE(std::isnan(atan2_for_float(nan, z)));
}
