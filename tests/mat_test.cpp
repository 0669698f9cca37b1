// Unit tests of gyro/mat.hpp: column-major storage indexed m(row, col), the named constructors,
// rows and columns, transpose, determinant, trace, the products (exact on small integers, within
// the classic γ₃ bound on random input), and the elementwise operations.
#include <gyro/mat.hpp>

#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <type_traits>

namespace {

using namespace gyro_test;
using gyro::mat2;
using gyro::mat3;
using gyro::vec2;
using gyro::vec3;

template <class T> class Mat : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Mat, scalar_types, );

template <class T> mat3<T> sample() { return mat3<T>::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 10); }

TYPED_TEST(Mat, default_is_the_identity_and_zero_is_zero) {
    using T = TypeParam;
    const mat3<T> i;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(i(r, c), T(r == c ? 1 : 0));
    EXPECT_EQ(mat3<T>::identity(), i);
    for (int k = 0; k < 9; ++k)
        EXPECT_EQ(mat3<T>::zero().e[k], T(0));
    const mat2<T> j;
    EXPECT_EQ(j, mat2<T>::from_rows(1, 0, 0, 1));
    EXPECT_EQ(mat2<T>::identity(), j);
    EXPECT_EQ(mat2<T>::zero(), mat2<T>::from_rows(0, 0, 0, 0));
}

TYPED_TEST(Mat, storage_is_column_major_and_from_rows_reads_as_written) {
    using T = TypeParam;
    const mat3<T> m = sample<T>();
    EXPECT_EQ(m(0, 1), T(2)); // row 0, column 1
    EXPECT_EQ(m(1, 0), T(4));
    EXPECT_EQ(m(2, 2), T(10));
    const T expected[9] = {1, 4, 7, 2, 5, 8, 3, 6, 10}; // e[c * 3 + r]
    for (int k = 0; k < 9; ++k)
        EXPECT_EQ(m.data()[k], expected[k]) << k;
    EXPECT_EQ(m.row(1), (vec3<T>{4, 5, 6}));
    EXPECT_EQ(m.column(1), (vec3<T>{2, 5, 8}));
    EXPECT_EQ(mat3<T>::from_rows(m.row(0), m.row(1), m.row(2)), m);
    EXPECT_EQ(mat3<T>::from_columns(m.column(0), m.column(1), m.column(2)), m);
    mat3<T> w = m;
    w(2, 0) = T(-1);
    EXPECT_EQ(w.e[2], T(-1));
    const mat2<T> n = mat2<T>::from_rows(1, 2, 3, 4);
    EXPECT_EQ(n(0, 1), T(2));
    EXPECT_EQ(n.data()[1], T(3)); // column-major: e[1] is (1, 0)
    EXPECT_EQ(n.row(0), (vec2<T>{1, 2}));
    EXPECT_EQ(n.column(0), (vec2<T>{1, 3}));
    EXPECT_EQ(mat2<T>::from_rows(n.row(0), n.row(1)), n);
    EXPECT_EQ(mat2<T>::from_columns(n.column(0), n.column(1)), n);
}

TYPED_TEST(Mat, matrix_times_vector_multiplies_a_column_vector) {
    using T = TypeParam;
    EXPECT_EQ(sample<T>() * (vec3<T>{1, -1, 2}), (vec3<T>{1 - 2 + 6, 4 - 5 + 12, 7 - 8 + 20}));
    EXPECT_EQ(mat2<T>::from_rows(1, 2, 3, 4) * (vec2<T>{5, 6}), (vec2<T>{17, 39}));
    EXPECT_EQ(mat3<T>::identity() * (vec3<T>{T(0.1), T(0.2), T(0.3)}),
              (vec3<T>{T(0.1), T(0.2), T(0.3)}));
}

TYPED_TEST(Mat, product_applies_the_right_factor_first_and_is_associative_on_integers) {
    using T = TypeParam;
    const mat3<T> a = sample<T>(), b = mat3<T>::from_rows(2, 0, 1, -1, 3, 0, 0, 1, 1),
                  c = mat3<T>::from_rows(0, 1, 0, 0, 0, 1, 1, 0, 0);
    const vec3<T> v{1, 2, 3};
    EXPECT_EQ((a * b) * v, a * (b * v));
    EXPECT_EQ((a * b) * c, a * (b * c));
    EXPECT_EQ(a * mat3<T>::identity(), a);
    EXPECT_EQ(mat3<T>::identity() * a, a);
    EXPECT_EQ(a * b, mat3<T>::from_rows(0, 9, 4, 3, 21, 10, 6, 34, 17));
    mat3<T> d = a;
    d *= b;
    EXPECT_EQ(d, a * b);
    const mat2<T> p = mat2<T>::from_rows(1, 2, 3, 4), q = mat2<T>::from_rows(0, 1, -1, 0);
    EXPECT_EQ(p * q, mat2<T>::from_rows(-2, 1, -4, 3));
    EXPECT_EQ((p * q) * (vec2<T>{1, 1}), p * (q * vec2<T>{1, 1}));
    mat2<T> r = p;
    r *= q;
    EXPECT_EQ(r, p * q);
}

TYPED_TEST(Mat, transpose_determinant_and_trace_are_the_textbook_ones) {
    using T = TypeParam;
    const mat3<T> a = sample<T>(), b = mat3<T>::from_rows(2, 0, 1, -1, 3, 0, 0, 1, 1);
    EXPECT_EQ(gyro::transpose(a), mat3<T>::from_rows(1, 4, 7, 2, 5, 8, 3, 6, 10));
    EXPECT_EQ(gyro::transpose(gyro::transpose(a)), a);
    EXPECT_EQ(gyro::transpose(a * b), gyro::transpose(b) * gyro::transpose(a));
    EXPECT_EQ(gyro::determinant(a), T(-3));
    EXPECT_EQ(gyro::determinant(b), T(5));
    EXPECT_EQ(gyro::determinant(a * b), gyro::determinant(a) * gyro::determinant(b));
    EXPECT_EQ(gyro::determinant(mat3<T>::identity()), T(1));
    EXPECT_EQ(gyro::determinant(mat3<T>::from_rows(0, 1, 0, 1, 0, 0, 0, 0, 1)), T(-1)); // a swap
    EXPECT_EQ(gyro::determinant(gyro::transpose(a)), gyro::determinant(a));
    EXPECT_EQ(gyro::trace(a), T(16));
    const mat2<T> p = mat2<T>::from_rows(1, 2, 3, 4);
    EXPECT_EQ(gyro::transpose(p), mat2<T>::from_rows(1, 3, 2, 4));
    EXPECT_EQ(gyro::determinant(p), T(-2));
}

TYPED_TEST(Mat, elementwise_sum_difference_scaling_and_equality) {
    using T = TypeParam;
    const mat3<T> a = sample<T>(), i = mat3<T>::identity();
    EXPECT_EQ(a + i, mat3<T>::from_rows(2, 2, 3, 4, 6, 6, 7, 8, 11));
    EXPECT_EQ((a + i) - i, a);
    EXPECT_EQ(T(2) * a, a + a);
    EXPECT_TRUE(a == a);
    EXPECT_TRUE(a != i);
    mat3<T> n = a;
    n(1, 1) = std::numeric_limits<T>::quiet_NaN();
    EXPECT_FALSE(n == n);
    const mat2<T> p = mat2<T>::from_rows(1, 2, 3, 4), q = mat2<T>::identity();
    EXPECT_EQ(p + q, mat2<T>::from_rows(2, 2, 3, 5));
    EXPECT_EQ((p + q) - q, p);
    EXPECT_EQ(T(3) * p, mat2<T>::from_rows(3, 6, 9, 12));
    EXPECT_TRUE(p != q);
}

TYPED_TEST(Mat, products_of_random_matrices_are_within_the_gamma3_bound) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    // |fl(Σ aᵢₖ bₖⱼ) − Σ aᵢₖ bₖⱼ| ≤ γ₃ Σ |aᵢₖ||bₖⱼ|, γ₃ ≈ 3ε: measured per entry relative to Σ|a||b|.
    const auto xs = random_scalars<T>(9 * 2000, -1, 1, 60),
               ys = random_scalars<T>(9 * 2000, -1, 1, 61);
    auto st = make_stats<T>("mat3 * mat3, per entry / Σ|a||b|");
    auto st_v = make_stats<T>("mat3 * vec3, per entry / Σ|a||v|");
    for (std::size_t n = 0; n < 2000; ++n) {
        mat3<T> a, b;
        for (int k = 0; k < 9; ++k) {
            a.e[k] = xs[9 * n + static_cast<std::size_t>(k)];
            b.e[k] = ys[9 * n + static_cast<std::size_t>(k)];
        }
        const mat3<T> c = a * b;
        const vec3<T> v = b.column(0), av = a * v;
        const auto ra = promote(a), rb = promote(b);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                ref_t<T> exact = 0, size = 0;
                for (int k = 0; k < 3; ++k) {
                    exact += ra.m[i][k] * rb.m[k][j];
                    size += rm::abs(ra.m[i][k] * rb.m[k][j]);
                }
                st.add(in_eps<T>(rm::abs(promote(c(i, j)) - exact), size));
            }
        for (int i = 0; i < 3; ++i) {
            ref_t<T> exact = 0, size = 0;
            for (int k = 0; k < 3; ++k) {
                exact += ra.m[i][k] * rb.m[k][0];
                size += rm::abs(ra.m[i][k] * rb.m[k][0]);
            }
            st_v.add(in_eps<T>(rm::abs(promote(av[i]) - exact), size));
        }
    }
    expect_within(st, 3);
    expect_within(st_v, 3);
}

// ---- scalar products, compound assignment and loading from arrays (ported from GLM) -------------
TYPED_TEST(Mat, scalar_products_and_compound_assignment_are_elementwise) {
    using T = TypeParam;
    const mat3<T> a = sample<T>();
    const mat3<T> b = mat3<T>::from_rows(9, 8, 7, 6, 5, 4, 3, 2, 1);
    EXPECT_EQ(a * T(2), T(2) * a);
    EXPECT_EQ(a * T(2), a + a);
    EXPECT_EQ((a * T(4)) / T(4), a);
    mat3<T> c = a;
    c += b;
    EXPECT_EQ(c, a + b);
    c -= b;
    EXPECT_EQ(c, a);
    c *= T(3);
    EXPECT_EQ(c, a * T(3));
    c /= T(3);
    EXPECT_EQ(c, a);
    if constexpr (std::is_same_v<T, float>) {
        EXPECT_EQ(2.0 * a, a * 2.0); // a double literal scales a float matrix too (id_t)
    }
    const mat2<T> m = mat2<T>::from_rows(1, 2, 3, 4), n = mat2<T>::from_rows(4, 3, 2, 1);
    mat2<T> k = m;
    k += n;
    EXPECT_EQ(k, mat2<T>::from_rows(5, 5, 5, 5));
    k -= n;
    EXPECT_EQ(k, m);
    k *= T(2);
    EXPECT_EQ(k, m * T(2));
    EXPECT_EQ(k, T(2) * m);
    k /= T(2);
    EXPECT_EQ(k, m);
    EXPECT_EQ(m / T(2), mat2<T>::from_rows(T(0.5), 1, T(1.5), 2));
}

TYPED_TEST(Mat, from_column_major_and_from_row_major_load_raw_arrays) {
    using T = TypeParam;
    const T cm[9] = {1, 4, 7, 2, 5, 8, 3, 6, 10}; // the columns of sample()
    const T rm[9] = {1, 2, 3, 4, 5, 6, 7, 8, 10}; // its rows
    EXPECT_EQ(mat3<T>::from_column_major(cm), sample<T>());
    EXPECT_EQ(mat3<T>::from_row_major(rm), sample<T>());
    EXPECT_EQ(mat3<T>::from_column_major(sample<T>().data()), sample<T>()); // round trip
    const T c2[4] = {1, 3, 2, 4}, r2[4] = {1, 2, 3, 4};
    EXPECT_EQ(mat2<T>::from_column_major(c2), mat2<T>::from_rows(1, 2, 3, 4));
    EXPECT_EQ(mat2<T>::from_row_major(r2), mat2<T>::from_rows(1, 2, 3, 4));
}

} // namespace
