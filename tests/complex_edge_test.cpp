// Edge cases of complex.hpp: zero, NaN, ±∞, denormal and huge input to abs, arg, division,
// inverse, normalize, exp, log, pow and the conversions — one test per row of docs/edge_cases.md,
// checking exactly the documented answer.
#include <gyro/complex.hpp>

#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeComplex : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeComplex, Scalars, );

TYPED_TEST(EdgeComplex, abs_is_exact_for_denormal_and_huge_parts_and_nan_wins_over_infinity) {
    using T = TypeParam;
    const T d = denorm_v<T>(), a = pow2<T>(lim<T>::max_exponent - 3);
    EXPECT_EQ(abs(complex<T>{3 * d, 4 * d}), 5 * d);
    EXPECT_EQ(abs(complex<T>{3 * a, -4 * a}), 5 * a);
    EXPECT_TRUE(same_scalar(abs(complex<T>{}), T(0)));
    EXPECT_TRUE(std::isnan(abs(complex<T>{inf_v<T>(), nan_v<T>()})));
    EXPECT_EQ(abs(complex<T>{-inf_v<T>(), 1}), inf_v<T>());
}
TYPED_TEST(EdgeComplex,
           arg_of_zero_is_zero_and_a_signed_zero_imaginary_part_picks_plus_or_minus_pi) {
    using T = TypeParam;
    EXPECT_TRUE(same_scalar(arg(complex<T>{}), T(0)));
    EXPECT_TRUE(same_scalar(arg(complex<T>{T(1), -T(0)}), -T(0)));
    EXPECT_EQ(arg(complex<T>{T(-1), T(0)}), pi<T>);
    EXPECT_EQ(arg(complex<T>{T(-1), -T(0)}), -pi<T>);
    EXPECT_EQ(arg(complex<T>{T(-1), -T(0)}),
              std::arg(std::complex<T>(T(-1), -T(0)))); // as std::arg
    EXPECT_TRUE(std::isnan(arg(complex<T>{nan_v<T>(), 1})));
}
TYPED_TEST(EdgeComplex, division_by_zero_is_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(complex<T>{1, 1} / complex<T>{}));
    EXPECT_TRUE(all_nan(complex<T>{} / complex<T>{}));
}
TYPED_TEST(EdgeComplex, division_by_a_denormal_or_huge_divisor_neither_underflows_nor_overflows) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    EXPECT_TRUE(same_bits(complex<T>{d, 0} / complex<T>{d, 0}, complex<T>{1, 0}));
    EXPECT_LE(max_diff(complex<T>{0, 2 * d} / complex<T>{d, d}, complex<T>{1, 1}), tol<T>(2));
    EXPECT_LE(max_diff(complex<T>{m, 0} / complex<T>{m, m}, complex<T>{T(0.5), T(-0.5)}),
              tol<T>(2));
}
TYPED_TEST(EdgeComplex, inverse_of_zero_is_nan_and_of_the_smallest_denormal_overflows_to_infinity) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(inverse(complex<T>{})));
    const complex<T> i = inverse(complex<T>{denorm_v<T>(), 0});
    EXPECT_EQ(i.re, inf_v<T>()); // 1/denorm_min is beyond the largest finite T
    EXPECT_TRUE(same_scalar(i.im, -T(0)));
    EXPECT_TRUE(all_nan(inverse(complex<T>{nan_v<T>(), 0})));
}
TYPED_TEST(EdgeComplex, normalize_of_zero_nan_or_infinity_is_nan_and_of_denormal_or_huge_is_unit) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(normalize(complex<T>{})));
    EXPECT_TRUE(all_nan(normalize(complex<T>{nan_v<T>(), 0})));
    EXPECT_TRUE(all_nan(normalize(complex<T>{0, inf_v<T>()})));
    EXPECT_TRUE(same_bits(normalize(complex<T>{-denorm_v<T>(), 0}), complex<T>{-1, 0}));
    const complex<T> h = normalize(complex<T>{max_v<T>(), max_v<T>()});
    EXPECT_LE(max_diff(h, complex<T>{std::sqrt(T(0.5)), std::sqrt(T(0.5))}), tol<T>(1));
}
TYPED_TEST(EdgeComplex, from_angle_and_polar_of_nan_or_infinity_are_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(from_angle(nan_v<T>())));
    EXPECT_TRUE(all_nan(from_angle(inf_v<T>())));
    EXPECT_TRUE(all_nan(polar(T(1), -inf_v<T>())));
    EXPECT_TRUE(all_nan(polar(nan_v<T>(), T(1))));
    const complex<T> far = from_angle(T(1e8)); // huge but finite: a unit number
    EXPECT_LE(std::fabs(abs(far) - T(1)), tol<T>(2));
}
TYPED_TEST(EdgeComplex, exp_of_minus_infinity_is_zero_and_of_nan_is_nan) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(exp(complex<T>{-inf_v<T>(), 0}), complex<T>{0, 0}));
    EXPECT_TRUE(all_nan(exp(complex<T>{nan_v<T>(), 0})));
    EXPECT_TRUE(all_nan(exp(complex<T>{-inf_v<T>(), inf_v<T>()}))); // 0 · NaN
    EXPECT_EQ(exp(complex<T>{inf_v<T>(), 0}).re, inf_v<T>());
}
TYPED_TEST(EdgeComplex, log_of_zero_is_minus_infinity_with_the_angle_of_the_signed_zero) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(log(complex<T>{}), complex<T>{-inf_v<T>(), 0}));
    EXPECT_TRUE(same_bits(log(complex<T>{-T(0), -T(0)}), complex<T>{-inf_v<T>(), -pi<T>}));
    EXPECT_TRUE(same_bits(log(complex<T>{-T(0), T(0)}), complex<T>{-inf_v<T>(), pi<T>}));
    EXPECT_TRUE(all_nan(log(complex<T>{nan_v<T>(), 0})));
}
TYPED_TEST(EdgeComplex, pow_zero_is_exactly_one_for_every_non_nan_base_and_nan_for_nan) {
    using T = TypeParam;
    for (const complex<T> c : {complex<T>{}, complex<T>{3, 4}, complex<T>{-1, 0},
                               complex<T>{denorm_v<T>(), 0}, complex<T>{max_v<T>(), max_v<T>()}})
        EXPECT_TRUE(same_bits(pow(c, T(0)), complex<T>{1, 0})) << c.re << " " << c.im;
    EXPECT_TRUE(all_nan(pow(complex<T>{nan_v<T>(), 0}, T(0))));
    EXPECT_TRUE(all_nan(pow(complex<T>{0, 1}, nan_v<T>())));
}
TYPED_TEST(EdgeComplex, pow_of_zero_is_zero_for_positive_and_infinite_for_negative_exponents) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(pow(complex<T>{}, T(2)), complex<T>{0, 0}));
    const complex<T> p = pow(complex<T>{}, T(-1));
    EXPECT_EQ(p.re, inf_v<T>()); // polar(∞, 0): ∞·cos 0, ∞·sin 0 = NaN
    EXPECT_TRUE(std::isnan(p.im));
}
TYPED_TEST(EdgeComplex, to_complex_of_a_reflection_is_zero_so_normalizing_it_gives_nan) {
    using T = TypeParam;
    const complex<T> c = to_complex(mat2<T>::from_rows(1, 0, 0, -1));
    EXPECT_TRUE(same_bits(c, complex<T>{0, 0}));
    EXPECT_TRUE(all_nan(normalize(c)));
    EXPECT_TRUE(same_bits(to_complex(mat2<T>::from_rows(0, 1, 1, 0)), complex<T>{0, 0}));
}
TYPED_TEST(EdgeComplex, rotate_and_to_matrix_of_a_nan_complex_are_all_nan) {
    using T = TypeParam;
    const complex<T> n{nan_v<T>(), 0};
    EXPECT_TRUE(all_nan(rotate(n, vec2<T>{1, 1})));
    EXPECT_TRUE(any_nan(to_matrix(n)));
    EXPECT_TRUE(all_nan(rotate(complex<T>{1, 0}, vec2<T>{nan_v<T>(), 0})));
}

} // namespace
