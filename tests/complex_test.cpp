// Unit tests of gyro/complex.hpp: complex numbers as 2-D rotations (angles add, lengths multiply),
// the arithmetic, abs/arg/polar/from_angle, exp/log/pow, inverse and division, normalize, rotate and
// to_matrix / to_complex, std::complex conversion, the failure policy, and (10⁴ random + edge
// inputs) the accuracy checks of support/complex_checks.hpp, which complex_property_test runs on 10⁵.
#include <gyro/complex.hpp>

#include "support/compare.hpp"
#include "support/complex_checks.hpp"
#include "support/contraction.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>

namespace {

using namespace gyro_test;
using gyro::complex;
using gyro::mat2;
using gyro::vec2;

template <class T> class Complex : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Complex, scalar_types, );

TYPED_TEST(Complex, construction_keeps_re_then_im_and_the_default_is_zero) {
    using T = TypeParam;
    const complex<T> c{3, 4};
    EXPECT_EQ(c.re, T(3));
    EXPECT_EQ(c.im, T(4));
    EXPECT_EQ(complex<T>{}, (complex<T>{0, 0}));
    EXPECT_EQ(complex<T>(T(5)), (complex<T>{5, 0}));
    EXPECT_EQ(complex<T>::identity(), (complex<T>{1, 0}));
    const T* p = &c.re;
    EXPECT_EQ(p[1], T(4)); // re, im contiguous, as std::complex
}

TYPED_TEST(Complex, i_squared_is_minus_one_and_the_arithmetic_is_the_usual_one) {
    using T = TypeParam;
    const complex<T> i{0, 1}, a{1, 2}, b{3, -4};
    EXPECT_EQ(i * i, (complex<T>{-1, 0}));
    EXPECT_EQ(a + b, (complex<T>{4, -2}));
    EXPECT_EQ(a - b, (complex<T>{-2, 6}));
    EXPECT_EQ(-a, (complex<T>{-1, -2}));
    EXPECT_EQ(a * b, (complex<T>{11, 2}));
    EXPECT_EQ(T(2) * a, (complex<T>{2, 4}));
    EXPECT_EQ(a * T(2), (complex<T>{2, 4}));
    EXPECT_EQ(a / T(2), (complex<T>{T(0.5), 1}));
    EXPECT_EQ((a * b) / b, a);
    EXPECT_EQ(gyro::conjugate(a), (complex<T>{1, -2}));
    EXPECT_EQ(gyro::norm_squared(b), T(25));
    EXPECT_EQ(gyro::abs(b), T(5));
    complex<T> c = a;
    c += b;
    EXPECT_EQ(c, a + b);
    c -= b;
    EXPECT_EQ(c, a);
    c *= b;
    EXPECT_EQ(c, a * b);
    c *= T(2);
    EXPECT_EQ(c, T(2) * (a * b));
    EXPECT_TRUE(a != b);
}

TYPED_TEST(Complex, multiplying_adds_angles_and_multiplies_lengths) {
    using T = TypeParam;
    const auto as = random_complex<T>(10000, 81, -2, 2), bs = random_complex<T>(10000, 82, -2, 2);
    for (std::size_t i = 0; i < as.size(); ++i) {
        const complex<T> a = as[i], b = bs[i], p = a * b;
        GYRO_EXPECT_NEAR(gyro::abs(p), gyro::abs(a) * gyro::abs(b),
                         tol<T>(4) * gyro::abs(a) * gyro::abs(b));
        T d = gyro::arg(p) - (gyro::arg(a) + gyro::arg(b)); // equal modulo 2π
        d -= gyro::two_pi<T> * std::round(d / gyro::two_pi<T>);
        EXPECT_LE(std::fabs(d), tol<T>(16)) << describe(a) << " " << describe(b);
    }
    // A quarter turn four times is the identity, exactly.
    const complex<T> i{0, 1};
    EXPECT_EQ(i * i * i * i, complex<T>::identity());
}

TYPED_TEST(Complex, two_dimensional_rotations_commute_bit_for_bit) {
    using T = TypeParam;
    const auto as = random_unit_complex<T>(10000, 83), bs = random_unit_complex<T>(10000, 84);
    for (std::size_t i = 0; i < as.size(); ++i) {
        EXPECT_EQ(as[i] * bs[i], bs[i] * as[i]);
        EXPECT_EQ(gyro::to_matrix(as[i]) * gyro::to_matrix(bs[i]),
                  gyro::to_matrix(bs[i]) * gyro::to_matrix(as[i]));
    }
}

TYPED_TEST(Complex, arg_is_in_minus_pi_to_pi_and_keeps_the_sign_of_zero) {
    using T = TypeParam;
    EXPECT_EQ(gyro::arg(complex<T>{1, 0}), T(0));
    EXPECT_EQ(gyro::arg(complex<T>{0, 0}), T(0));
    EXPECT_EQ(gyro::arg(complex<T>{-1, 0}), gyro::pi<T>);
    EXPECT_EQ(gyro::arg(complex<T>{-1, T(-0.0)}), -gyro::pi<T>); // as std::arg
    EXPECT_EQ(gyro::arg(complex<T>{0, 2}), gyro::half_pi<T>);
    EXPECT_EQ(gyro::arg(complex<T>{0, -2}), -gyro::half_pi<T>);
    for (const auto& c : random_complex<T>(10000, 85)) {
        EXPECT_GE(gyro::arg(c), -gyro::pi<T>);
        EXPECT_LE(gyro::arg(c), gyro::pi<T>);
    }
}

TYPED_TEST(Complex, polar_and_from_angle_are_euler_s_formula) {
    using T = TypeParam;
    for (const T t : {T(0), T(0.5), T(-2), T(3)}) {
        EXPECT_EQ(gyro::from_angle(t), (complex<T>{std::cos(t), std::sin(t)}));
        EXPECT_EQ(gyro::polar(T(2), t), (complex<T>{T(2) * std::cos(t), T(2) * std::sin(t)}));
        EXPECT_EQ(gyro::exp(complex<T>{0, t}), gyro::from_angle(t));
    }
    EXPECT_EQ(gyro::from_angle(T(0)), complex<T>::identity());
}

TYPED_TEST(Complex, exp_and_log_are_inverse_on_the_principal_branch) {
    using T = TypeParam;
    const auto res = random_scalars<T>(10000, -5, 5, 86),
               ims = random_scalars<T>(10000, -3.1L, 3.1L, 87);
    for (std::size_t i = 0; i < res.size(); ++i) {
        const complex<T> c{res[i], ims[i]};
        EXPECT_LE(max_abs_diff(gyro::log(gyro::exp(c)), c), tol<T>(8)) << describe(c);
        const complex<T> e = gyro::exp(c);
        EXPECT_LE(max_abs_diff(gyro::exp(gyro::log(e)), e), tol<T>(8) * gyro::abs(e))
            << describe(c);
    }
    const T inf = std::numeric_limits<T>::infinity();
    EXPECT_EQ(gyro::log(complex<T>{0, 0}), (complex<T>{-inf, 0}));
    EXPECT_EQ(gyro::log(complex<T>{-2, 0}), (complex<T>{std::log(T(2)), gyro::pi<T>}));
    EXPECT_EQ(gyro::log(complex<T>{1, 0}), (complex<T>{0, 0}));
    EXPECT_EQ(gyro::exp(complex<T>{0, 0}), complex<T>::identity());
}

TYPED_TEST(Complex, pow_0_is_one_pow_1_is_c_and_pow_half_squared_is_c) {
    using T = TypeParam;
    for (const auto& c : random_complex<T>(10000, 88, -1, 1)) {
        EXPECT_EQ(gyro::pow(c, T(0)), complex<T>::identity()) << describe(c);
        EXPECT_LE(max_abs_diff(gyro::pow(c, T(1)), c), tol<T>(4) * gyro::abs(c)) << describe(c);
        const complex<T> h = gyro::pow(c, T(0.5));
        EXPECT_LE(max_abs_diff(h * h, c), tol<T>(8) * gyro::abs(c)) << describe(c);
        EXPECT_LE(max_abs_diff(gyro::pow(c, T(2)), c * c), tol<T>(8) * gyro::abs(c) * gyro::abs(c))
            << describe(c);
    }
    // For a unit c, pow(c, t) is the rotation by t·arg(c).
    const complex<T> r = gyro::from_angle(T(1.2));
    EXPECT_LE(max_abs_diff(gyro::pow(r, T(0.25)), gyro::from_angle(T(0.3))), tol<T>(2));
    EXPECT_EQ(gyro::pow(complex<T>{0, 0}, T(0)), complex<T>::identity());
}

TYPED_TEST(Complex, inverse_and_division_undo_the_product_and_zero_gives_nan) {
    using T = TypeParam;
    for (const auto& c : random_complex<T>(10000, 89)) {
        EXPECT_LE(max_abs_diff(c * gyro::inverse(c), complex<T>::identity()), tol<T>(4))
            << describe(c);
        EXPECT_LE(max_abs_diff((c / c), complex<T>::identity()), tol<T>(4)) << describe(c);
    }
    EXPECT_TRUE(all_nan(gyro::inverse(complex<T>{0, 0})));
    EXPECT_TRUE(std::isnan((complex<T>{1, 1} / complex<T>{0, 0}).re));
    // Huge and tiny numbers: no overflow or underflow in the intermediate |c|².
    const T big = static_cast<T>(huge_scale<T>()), small = static_cast<T>(tiny_scale<T>());
    EXPECT_LE(
        max_abs_diff(big * gyro::inverse(complex<T>{big, big}), (complex<T>{T(0.5), T(-0.5)})),
        tol<T>(2));
    EXPECT_LE(max_abs_diff(small * gyro::inverse(complex<T>{small, -small}),
                           (complex<T>{T(0.5), T(0.5)})),
              tol<T>(2));
    EXPECT_LE(max_abs_diff(complex<T>{big, 0} / complex<T>{0, big}, (complex<T>{0, -1})),
              tol<T>(2));
    EXPECT_LE(max_abs_diff(complex<T>{small, 0} / complex<T>{small, small},
                           (complex<T>{T(0.5), T(-0.5)})),
              tol<T>(2));
}

TYPED_TEST(Complex, abs_never_overflows_or_underflows_and_normalize_of_zero_nan_or_inf_is_nan) {
    using T = TypeParam;
    const int e = std::numeric_limits<T>::max_exponent * 5 / 8;
    const T big = std::ldexp(T(1), e), small = std::ldexp(T(1), -e);
    EXPECT_EQ(gyro::abs(complex<T>{3 * big, 4 * big}), 5 * big);
    EXPECT_EQ(gyro::abs(complex<T>{3 * small, -4 * small}), 5 * small);
    const T dmin = std::numeric_limits<T>::denorm_min();
    EXPECT_EQ(gyro::normalize(complex<T>{3 * dmin, 4 * dmin}),
              (complex<T>{T(3) / T(5), T(4) / T(5)}));
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    EXPECT_TRUE(all_nan(gyro::normalize(complex<T>{0, 0})));
    EXPECT_TRUE(all_nan(gyro::normalize(complex<T>{nan, 1})));
    EXPECT_TRUE(all_nan(gyro::normalize(complex<T>{inf, 1})));
    EXPECT_TRUE(std::isnan(gyro::abs(complex<T>{nan, inf})));
    EXPECT_EQ(gyro::abs(complex<T>{-inf, 1}), inf);
    EXPECT_EQ(gyro::normalize(complex<T>{0, -7}), (complex<T>{0, -1}));
}

TYPED_TEST(Complex, rotate_equals_the_matrix_and_to_complex_inverts_to_matrix) {
    using T = TypeParam;
    const auto cs = random_complex<T>(10000, 90);
    const auto vs = random_complex<T>(10000, 91);
    for (std::size_t i = 0; i < cs.size(); ++i) {
        const complex<T> c = cs[i];
        const vec2<T> v{vs[i].re, vs[i].im};
        EXPECT_EQ(gyro::rotate(c, v), gyro::to_matrix(c) * v);
        const complex<T> p = c * vs[i]; // rotate is the product c·(x + iy)
        const T scale = (std::fabs(c.re) + std::fabs(c.im)) * (std::fabs(v.x) + std::fabs(v.y));
        EXPECT_TRUE(
            equal_up_to_contraction(gyro::rotate(c, v), vec2<T>{p.re, p.im}, tol<T>(2) * scale));
        EXPECT_EQ(gyro::to_complex(gyro::to_matrix(c)), c);
    }
    EXPECT_EQ(gyro::to_matrix(complex<T>{1, 2}), mat2<T>::from_rows(1, -2, 2, 1));
    // A matrix not of the form [[a, −b], [b, a]] gives the nearest such one.
    EXPECT_EQ(gyro::to_complex(mat2<T>::from_rows(1, -3, 1, 3)), (complex<T>{2, 2}));
    // A unit c rotates counter-clockwise by arg c and keeps lengths.
    EXPECT_LE(std::fabs(gyro::rotate(gyro::from_angle(gyro::half_pi<T>), vec2<T>{1, 0}).x),
              tol<T>(1));
    EXPECT_LE(std::fabs(gyro::rotate(gyro::from_angle(gyro::half_pi<T>), vec2<T>{1, 0}).y - T(1)),
              tol<T>(1));
    EXPECT_EQ(gyro::determinant(gyro::to_matrix(complex<T>{3, 4})), T(25));
}

TYPED_TEST(Complex, converts_to_and_from_std_complex_exactly) {
    using T = TypeParam;
    for (const auto& c : random_complex<T>(1000, 92)) {
        const std::complex<T> s = static_cast<std::complex<T>>(c);
        EXPECT_EQ(s.real(), c.re);
        EXPECT_EQ(s.imag(), c.im);
        EXPECT_EQ(complex<T>(s), c);
        // and the two libraries agree on the operations they share
        const complex<T> d = c * gyro::from_angle(T(0.3));
        const std::complex<T> sd = s * std::polar(T(1), T(0.3));
        EXPECT_LE(max_abs_diff(d, complex<T>(sd)), tol<T>(4) * gyro::abs(c));
        EXPECT_LE(std::fabs(gyro::abs(c) - std::abs(s)), tol<T>(2) * gyro::abs(c));
        EXPECT_EQ(gyro::arg(c), std::arg(s));
        EXPECT_EQ(gyro::norm_squared(c), std::norm(s));
        EXPECT_EQ(gyro::conjugate(c), complex<T>(std::conj(s)));
    }
}

TYPED_TEST(Complex, accuracy_checks_pass_on_ten_thousand_random_inputs_and_the_edge_cases) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    complex_checks::all_checks<T>(10000);
}

} // namespace
