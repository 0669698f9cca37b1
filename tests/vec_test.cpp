// Unit tests of gyro/vec.hpp: construction, layout, arithmetic, dot and the right-handed cross
// product, length without overflow or underflow, normalize / try_normalize and their failure
// policy, the angle between vectors, and (10⁴ random + edge inputs) the accuracy checks of
// support/vec_checks.hpp, which vec_property_test runs on 10⁵.
#include <gyro/complex.hpp>
#include <gyro/mat.hpp>
#include <gyro/quat.hpp>
#include <gyro/vec.hpp>

#include "support/compare.hpp"
#include "support/contraction.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"
#include "support/vec_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

namespace {

using namespace gyro_test;
using gyro::vec2;
using gyro::vec3;

template <class T> class Vec : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Vec, scalar_types, );

TYPED_TEST(Vec, default_vectors_are_zero_and_components_are_in_order) {
    using T = TypeParam;
    EXPECT_EQ(vec3<T>{}, (vec3<T>{0, 0, 0}));
    EXPECT_EQ(vec2<T>{}, (vec2<T>{0, 0}));
    vec3<T> v{1, 2, 3};
    EXPECT_EQ(v.x, T(1));
    EXPECT_EQ(v.y, T(2));
    EXPECT_EQ(v.z, T(3));
    EXPECT_EQ(v[0], T(1));
    EXPECT_EQ(v[1], T(2));
    EXPECT_EQ(v[2], T(3));
    v[1] = T(7);
    EXPECT_EQ(v.y, T(7));
    const T* p = &v.x;
    EXPECT_EQ(p[2], T(3)); // x, y, z contiguous
    vec2<T> w{4, 5};
    w[0] = T(6);
    EXPECT_EQ(w, (vec2<T>{6, 5}));
    EXPECT_EQ(w[1], T(5));
}

TYPED_TEST(Vec, cast_converts_every_component_of_every_value_type_once) {
    using T = TypeParam;
    using W = long double; // wider than or as wide as every T: exact
    const T third = T(1) / T(3);
    const gyro::vec3<T> v{third, -T(2), T(0.1)};
    const gyro::vec3<W> vw = v.template cast<W>();
    EXPECT_EQ(vw.x, static_cast<W>(v.x));
    EXPECT_EQ(vw.y, static_cast<W>(v.y));
    EXPECT_EQ(vw.z, static_cast<W>(v.z));
    EXPECT_EQ(vw.template cast<T>(), v); // widening then narrowing is the identity
    const gyro::vec3<float> vf = gyro::vec3<W>{1.0L / 3, 0.1L, -0.0L}.template cast<float>();
    EXPECT_EQ(vf.x, 1.0f / 3.0f); // one rounding, to nearest
    EXPECT_EQ(vf.y, 0.1f);
    EXPECT_TRUE(std::signbit(vf.z));
    const auto q = gyro::quat<T>::from_wxyz(third, T(0.5), -third, T(0.25));
    const gyro::quat<W> qw = q.template cast<W>();
    EXPECT_EQ(qw.w, static_cast<W>(q.w)); // the order of the components is kept
    EXPECT_EQ(qw.x, static_cast<W>(q.x));
    EXPECT_EQ(qw.y, static_cast<W>(q.y));
    EXPECT_EQ(qw.z, static_cast<W>(q.z));
    EXPECT_EQ(qw.template cast<T>(), q);
    const auto m = gyro::mat3<T>::from_rows(third, 1, 2, 3, 4, 5, 6, 7, -third);
    const gyro::mat3<W> mw = m.template cast<W>();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(mw(r, c), static_cast<W>(m(r, c)));
    EXPECT_EQ(mw.template cast<T>(), m);
    const auto m2 = gyro::mat2<T>::from_rows(third, 1, -2, 3);
    EXPECT_EQ(m2.template cast<W>().template cast<T>(), m2);
    const gyro::vec2<T> v2{third, T(7)};
    EXPECT_EQ(v2.template cast<W>().template cast<T>(), v2);
    const gyro::complex<T> z{third, -third};
    EXPECT_EQ(z.template cast<W>().re, static_cast<W>(z.re));
    EXPECT_EQ(z.template cast<W>().template cast<T>(), z);
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_TRUE(std::isnan(gyro::vec3<T>{nan, 0, 0}.template cast<W>().x)); // NaN stays NaN
}

TYPED_TEST(Vec, arithmetic_is_componentwise) {
    using T = TypeParam;
    const vec3<T> a{1, 2, 3}, b{4, -5, 6};
    EXPECT_EQ(a + b, (vec3<T>{5, -3, 9}));
    EXPECT_EQ(a - b, (vec3<T>{-3, 7, -3}));
    EXPECT_EQ(-a, (vec3<T>{-1, -2, -3}));
    EXPECT_EQ(T(2) * a, (vec3<T>{2, 4, 6}));
    EXPECT_EQ(a * T(2), (vec3<T>{2, 4, 6}));
    EXPECT_EQ(a / T(2), (vec3<T>{T(0.5), 1, T(1.5)}));
    vec3<T> c = a;
    c += b;
    EXPECT_EQ(c, a + b);
    c -= b;
    EXPECT_EQ(c, a);
    c *= T(4);
    EXPECT_EQ(c, T(4) * a);
    c /= T(4);
    EXPECT_EQ(c, a);
    const vec2<T> d{1, 2}, e{3, -4};
    EXPECT_EQ(d + e, (vec2<T>{4, -2}));
    EXPECT_EQ(d - e, (vec2<T>{-2, 6}));
    EXPECT_EQ(-d, (vec2<T>{-1, -2}));
    EXPECT_EQ(T(3) * d, (vec2<T>{3, 6}));
    EXPECT_EQ(d * T(3), (vec2<T>{3, 6}));
    EXPECT_EQ(e / T(2), (vec2<T>{T(1.5), -2}));
    vec2<T> f = d;
    f += e;
    f -= e;
    f *= T(2);
    f /= T(2);
    EXPECT_EQ(f, d);
}

TYPED_TEST(Vec, equality_is_exact_nan_is_unequal_and_signed_zeros_are_equal) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_TRUE((vec3<T>{0, 0, 0}) == (vec3<T>{T(-0.0), 0, T(-0.0)}));
    EXPECT_FALSE((vec3<T>{nan, 0, 0}) == (vec3<T>{nan, 0, 0}));
    EXPECT_TRUE((vec3<T>{nan, 0, 0}) != (vec3<T>{nan, 0, 0}));
    EXPECT_FALSE((vec2<T>{1, nan}) == (vec2<T>{1, nan}));
    EXPECT_TRUE((vec2<T>{1, 2}) != (vec2<T>{1, 3}));
}

TYPED_TEST(Vec, dot_and_cross_follow_the_right_hand_rule) {
    using T = TypeParam;
    const vec3<T> x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    EXPECT_EQ(gyro::cross(x, y), z);
    EXPECT_EQ(gyro::cross(y, z), x);
    EXPECT_EQ(gyro::cross(z, x), y);
    EXPECT_EQ(gyro::cross(y, x), -z);
    EXPECT_EQ(gyro::dot(vec3<T>{1, 2, 3}, vec3<T>{4, -5, 6}), T(12));
    EXPECT_EQ(gyro::length_squared(vec3<T>{1, 2, 3}), T(14));
    EXPECT_EQ(gyro::cross(vec2<T>{1, 0}, vec2<T>{0, 1}), T(1)); // b counter-clockwise from a: +
    EXPECT_EQ(gyro::cross(vec2<T>{0, 1}, vec2<T>{1, 0}), T(-1));
    EXPECT_EQ(gyro::dot(vec2<T>{1, 2}, vec2<T>{3, 4}), T(11));
    EXPECT_EQ(gyro::length_squared(vec2<T>{3, 4}), T(25));
    for (const auto& a : random_vectors<T>(1000, 50)) {
        // The seed from |a.x|: converting a negative float to an unsigned integer is UB.
        const vec3<T> b =
            random_vectors<T>(1, static_cast<std::uint64_t>(std::fabs(a.x) * T(1e6)))[0];
        const vec3<T> c = gyro::cross(a, b);
        // Anti-commutative, bit for bit (to an ulp of the products where the compiler fuses
        // multiply-adds: support/contraction.hpp).
        EXPECT_TRUE(equal_up_to_contraction(c, -gyro::cross(b, a),
                                            tol<T>(2) * gyro::length(a) * gyro::length(b)));
        EXPECT_TRUE(equal_up_to_contraction(gyro::cross(a, a), vec3<T>{0, 0, 0},
                                            tol<T>(1) * gyro::length_squared(a)));
        EXPECT_LE(std::fabs(gyro::dot(c, a)),
                  tol<T>(4) * gyro::length(a) * gyro::length(a) * gyro::length(b));
    }
}

TYPED_TEST(Vec, length_is_exact_where_it_can_be_and_never_overflows_or_underflows) {
    using T = TypeParam;
    EXPECT_EQ(gyro::length(vec3<T>{3, 4, 12}), T(13));
    EXPECT_EQ(gyro::length(vec2<T>{3, 4}), T(5));
    EXPECT_EQ(gyro::length(vec3<T>{}), T(0));
    // Powers of two beyond the range of T's squares, so that 3·big, 13·big are exact.
    const int e = std::numeric_limits<T>::max_exponent * 5 / 8;
    const T big = std::ldexp(T(1), e), small = std::ldexp(T(1), -e);
    EXPECT_EQ(gyro::length(vec3<T>{3 * big, 4 * big, 12 * big}), T(13) * big);
    EXPECT_EQ(gyro::length(vec3<T>{3 * small, 4 * small, 12 * small}), T(13) * small);
    const T dmin = std::numeric_limits<T>::denorm_min();
    EXPECT_EQ(gyro::length(vec2<T>{3 * dmin, 4 * dmin}), T(5) * dmin);
    const T top = std::numeric_limits<T>::max();
    EXPECT_EQ(gyro::length(vec3<T>{top, 0, 0}), top);
    EXPECT_TRUE(std::isinf(gyro::length(vec3<T>{top, top, 0}))); // √2·max is beyond T: +∞
}

TYPED_TEST(Vec, length_of_nan_is_nan_and_of_infinity_is_infinity) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    EXPECT_TRUE(std::isnan(gyro::length(vec3<T>{nan, 1, 1})));
    EXPECT_TRUE(std::isnan(gyro::length(vec3<T>{0, 0, nan})));
    EXPECT_TRUE(std::isnan(gyro::length(vec3<T>{inf, nan, 0})));
    EXPECT_TRUE(std::isnan(gyro::length(vec3<T>{nan, inf, 0})));
    EXPECT_EQ(gyro::length(vec3<T>{-inf, 1, 0}), inf);
    EXPECT_EQ(gyro::length(vec2<T>{0, inf}), inf);
    EXPECT_TRUE(std::isnan(gyro::length(vec2<T>{nan, 0})));
}

TYPED_TEST(Vec, normalize_of_zero_nan_or_inf_is_nan_and_try_normalize_refuses_them) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    for (const vec3<T> v : {vec3<T>{}, vec3<T>{T(-0.0), 0, 0}, vec3<T>{nan, 1, 2},
                            vec3<T>{1, inf, 2}, vec3<T>{-inf, 0, 0}}) {
        EXPECT_TRUE(all_nan(gyro::normalize(v)));
        EXPECT_EQ(gyro::try_normalize(v), std::nullopt);
    }
    for (const vec2<T> v : {vec2<T>{}, vec2<T>{nan, 1}, vec2<T>{inf, 0}}) {
        EXPECT_TRUE(all_nan(gyro::normalize(v)));
        EXPECT_EQ(gyro::try_normalize(v), std::nullopt);
    }
    for (const auto& v : edge_vectors<T>()) {
        const auto t = gyro::try_normalize(v);
        ASSERT_TRUE(t.has_value()) << describe(v);
        EXPECT_EQ(*t, gyro::normalize(v));
        GYRO_EXPECT_NEAR(gyro::length(*t), T(1), tol<T>(2)) << describe(v);
    }
    EXPECT_EQ(gyro::normalize(vec3<T>{0, 0, -5}), (vec3<T>{0, 0, -1}));
    EXPECT_EQ(gyro::normalize(vec2<T>{3, 4}), (vec2<T>{T(3) / T(5), T(4) / T(5)}));
    // A subnormal vector keeps its direction to the last digit: (3, 4)·denorm_min → (0.6, 0.8).
    const T dmin = std::numeric_limits<T>::denorm_min();
    EXPECT_EQ(gyro::normalize(vec2<T>{3 * dmin, 4 * dmin}), (vec2<T>{T(3) / T(5), T(4) / T(5)}));
    EXPECT_EQ(gyro::normalize(vec3<T>{0, 3 * dmin, -4 * dmin}),
              (vec3<T>{0, T(3) / T(5), T(-4) / T(5)}));
}

TYPED_TEST(Vec, angle_is_exact_for_axes_and_nan_for_zero_or_nonfinite_vectors) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    EXPECT_EQ(gyro::angle(vec3<T>{1, 0, 0}, vec3<T>{1, 0, 0}), T(0));
    EXPECT_EQ(gyro::angle(vec3<T>{2, 0, 0}, vec3<T>{5, 0, 0}), T(0));
    EXPECT_EQ(gyro::angle(vec3<T>{1, 0, 0}, vec3<T>{0, 7, 0}), gyro::half_pi<T>);
    EXPECT_EQ(gyro::angle(vec3<T>{1, 0, 0}, vec3<T>{-3, 0, 0}), gyro::pi<T>);
    EXPECT_EQ(gyro::angle(vec2<T>{0, 1}, vec2<T>{0, -1}), gyro::pi<T>);
    EXPECT_EQ(gyro::angle(vec2<T>{1, 1}, vec2<T>{1, 1}), T(0));
    EXPECT_TRUE(std::isnan(gyro::angle(vec3<T>{}, vec3<T>{1, 0, 0})));
    EXPECT_TRUE(std::isnan(gyro::angle(vec3<T>{1, 0, 0}, vec3<T>{})));
    EXPECT_TRUE(std::isnan(gyro::angle(vec3<T>{nan, 0, 0}, vec3<T>{1, 0, 0})));
    EXPECT_TRUE(std::isnan(gyro::angle(vec3<T>{inf, 0, 0}, vec3<T>{1, 0, 0})));
    EXPECT_TRUE(std::isnan(gyro::angle(vec2<T>{}, vec2<T>{1, 0})));
    // Symmetric, scale-invariant, in [0, π].
    const auto as = random_vectors<T>(1000, 51), bs = random_vectors<T>(1000, 52);
    for (std::size_t i = 0; i < as.size(); ++i) {
        const T a = gyro::angle(as[i], bs[i]);
        EXPECT_EQ(a, gyro::angle(bs[i], as[i]));
        EXPECT_EQ(a, gyro::angle(T(4) * as[i], T(0.25) * bs[i])); // powers of two: exact scaling
        EXPECT_GE(a, T(0));
        EXPECT_LE(a, gyro::pi<T>);
        GYRO_EXPECT_NEAR(gyro::angle(as[i], -bs[i]), gyro::pi<T> - a, tol<T>(8));
    }
}

TYPED_TEST(Vec, accuracy_checks_pass_on_ten_thousand_random_inputs_and_the_edge_cases) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    vec_checks::all_checks<T>(10000);
}

// ---- lerp and loading from arrays ---------------------------------------------------------------
TYPED_TEST(Vec, lerp_is_exact_at_both_ends_and_within_an_ulp_between) {
    using T = TypeParam;
    const vec3<T> a{T(0.1), T(-3), T(1e-3)}, b{T(0.7), T(5), T(7e5)};
    EXPECT_EQ(gyro::lerp(a, b, T(0)), a);
    EXPECT_EQ(gyro::lerp(a, b, T(1)), b); // a + 1·(b − a) would not be exact: 0.1 + (0.7 − 0.1)
    EXPECT_EQ(gyro::lerp(a, a, T(0.3)), a);
    using R = long double;
    for (int i = 0; i <= 16; ++i) {
        const T t = T(i) / T(16);
        const vec3<T> r = gyro::lerp(a, b, t);
        for (int k = 0; k < 3; ++k) {
            const R exact = R(a[k]) + R(t) * (R(b[k]) - R(a[k]));
            EXPECT_LE(std::abs(R(r[k]) - exact),
                      R(2) * R(std::numeric_limits<T>::epsilon()) * std::abs(exact) +
                          R(std::numeric_limits<T>::denorm_min()))
                << "t=" << t << " k=" << k;
        }
    }
    EXPECT_EQ(gyro::lerp(vec3<T>{0, 0, 0}, vec3<T>{2, 4, 8}, T(2)),
              (vec3<T>{4, 8, 16})); // extrapolates
}

TYPED_TEST(Vec, from_xyz_and_from_xy_load_raw_arrays) {
    using T = TypeParam;
    const T p[3] = {T(1), T(2), T(3)};
    EXPECT_EQ(vec3<T>::from_xyz(p), (vec3<T>{1, 2, 3}));
    EXPECT_EQ(gyro::vec2<T>::from_xy(p + 1), (gyro::vec2<T>{2, 3}));
}

} // namespace
