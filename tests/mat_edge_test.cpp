// Edge cases of mat.hpp: identity, zero and the default; NaN and ±∞ in products, determinant and
// trace; singular and reflecting matrices; scalar products and raw-array loads — one test per row
// of docs/edge_cases.md, checking exactly the documented answer.
#include <gyro/mat.hpp>

#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeMat : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeMat, Scalars, );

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

// ---- porting helpers: matrix scalar products, raw-array loads -----------------------------------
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
