// Edge cases of scalar.hpp, vec.hpp, mat.hpp and complex.hpp: what each public function returns for
// zero, NaN, ±∞, denormal and huge input — one test per row of docs/edge_cases.md, checking exactly
// the documented answer (bit for bit where the doc says "exactly").
#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeScalar : public ::testing::Test {};
template <class T> class EdgeVec : public ::testing::Test {};
template <class T> class EdgeMat : public ::testing::Test {};
template <class T> class EdgeComplex : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeScalar, Scalars, );
TYPED_TEST_SUITE(EdgeVec, Scalars, );
TYPED_TEST_SUITE(EdgeMat, Scalars, );
TYPED_TEST_SUITE(EdgeComplex, Scalars, );

// ---- scalar.hpp -----------------------------------------------------------------------------------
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

// ---- vec.hpp --------------------------------------------------------------------------------------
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
    EXPECT_LE(max_diff(u, vec3<T>{T(3) / T(5), T(4) / T(5), 0}), eps<T>(1));
    // Components as large as max: ‖v‖ overflows, the direction does not.
    const T m = max_v<T>();
    const vec3<T> h = normalize(vec3<T>{m, m, -m});
    const T third = T(1) / std::sqrt(T(3));
    EXPECT_LE(max_diff(h, vec3<T>{third, third, -third}), eps<T>(1));
    const T half = std::sqrt(T(0.5));
    EXPECT_LE(max_diff(normalize(vec2<T>{m, m}), vec2<T>{half, half}), eps<T>(1));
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
    EXPECT_LE(std::fabs(got - pi<T> / T(4)), eps<T>(2));
    EXPECT_LE(std::fabs(angle(vec2<T>{0, max_v<T>()}, vec2<T>{d, 0}) - pi<T> / T(2)), eps<T>(2));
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

// ---- mat.hpp --------------------------------------------------------------------------------------
TYPED_TEST(EdgeMat, identity_zero_and_the_default_are_exact) {
    using T = TypeParam;
    const mat3<T> i = mat3<T>::identity();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(same_scalar(i(r, c), r == c ? T(1) : T(0)));
            EXPECT_TRUE(same_scalar(mat3<T>::zero()(r, c), T(0)));
        }
    EXPECT_TRUE(same_bits(mat3<T>{}, i));
    EXPECT_TRUE(same_bits(mat2<T>{}, mat2<T>::from_rows(1, 0, 0, 1)));
    EXPECT_TRUE(same_bits(mat2<T>::zero(), mat2<T>::from_rows(0, 0, 0, 0)));
}
TYPED_TEST(EdgeMat, products_determinant_and_trace_propagate_nan_and_infinity) {
    using T = TypeParam;
    mat3<T> m = mat3<T>::identity();
    m(1, 2) = nan_v<T>();
    EXPECT_TRUE(std::isnan(determinant(m)));
    EXPECT_TRUE(any_nan(m * vec3<T>{1, 1, 1}));
    EXPECT_TRUE(any_nan(m * mat3<T>::identity()));
    m(1, 2) = T(0);
    m(0, 0) = inf_v<T>();
    EXPECT_EQ(trace(m), inf_v<T>());
    EXPECT_TRUE(m == m); // equality is exact: ∞ == ∞
    mat2<T> n = mat2<T>::identity();
    n(0, 1) = nan_v<T>();
    EXPECT_TRUE(std::isnan(determinant(n)));
    EXPECT_FALSE(n == n); // NaN ≠ NaN
}
TYPED_TEST(EdgeMat, determinant_of_singular_and_reflecting_matrices_is_zero_and_minus_one) {
    using T = TypeParam;
    EXPECT_TRUE(same_scalar(determinant(mat3<T>::zero()), T(0)));
    EXPECT_EQ(determinant(mat3<T>::from_rows(1, 2, 3, 2, 4, 6, 0, 0, 1)), T(0));
    EXPECT_EQ(determinant(mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1)), T(-1));
    EXPECT_EQ(determinant(mat2<T>::from_rows(0, 1, 1, 0)), T(-1));
}

// ---- complex.hpp ----------------------------------------------------------------------------------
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
    EXPECT_LE(max_diff(complex<T>{0, 2 * d} / complex<T>{d, d}, complex<T>{1, 1}), eps<T>(2));
    EXPECT_LE(max_diff(complex<T>{m, 0} / complex<T>{m, m}, complex<T>{T(0.5), T(-0.5)}),
              eps<T>(2));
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
    EXPECT_LE(max_diff(h, complex<T>{std::sqrt(T(0.5)), std::sqrt(T(0.5))}), eps<T>(1));
}
TYPED_TEST(EdgeComplex, from_angle_and_polar_of_nan_or_infinity_are_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(from_angle(nan_v<T>())));
    EXPECT_TRUE(all_nan(from_angle(inf_v<T>())));
    EXPECT_TRUE(all_nan(polar(T(1), -inf_v<T>())));
    EXPECT_TRUE(all_nan(polar(nan_v<T>(), T(1))));
    const complex<T> far = from_angle(T(1e8)); // huge but finite: a unit number
    EXPECT_LE(std::fabs(abs(far) - T(1)), eps<T>(2));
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

// ---- porting helpers: lerp, matrix scalar products, raw-array loads -----------------------------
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
TYPED_TEST(EdgeMat, scalar_products_and_raw_loads_follow_ieee_and_keep_signed_zeros) {
    using T = TypeParam;
    const T raw[9] = {-T(0), 1, 2, 3, 4, 5, 6, 7, nan_v<T>()};
    const mat3<T> m = mat3<T>::from_column_major(raw);
    EXPECT_TRUE(std::signbit(m(0, 0)) && std::isnan(m(2, 2)));
    EXPECT_TRUE(std::isnan((m * T(2))(2, 2)) && std::signbit((m * T(2))(0, 0)));
    EXPECT_TRUE(std::isnan(mat3<T>::from_row_major(raw)(2, 2)));
    EXPECT_TRUE(std::isinf((m / T(0))(0, 1)));
    EXPECT_TRUE(same_bits(vec3<T>::from_xyz(raw), (vec3<T>{-T(0), 1, 2})));
}

} // namespace
