// Unit tests of gyro/mat4.hpp and its GLM conversions (interop/glm.hpp): column-major storage
// indexed m(row, col), the named constructors, rows/columns, transpose, M·v and A·B — exact on small
// integers, bit for bit with GLM's mat4 * vec4 (same summation order; up to contraction where the
// compiler fuses), and within the γ₄ bound of GLM's mat4 * mat4 and of the long double/__float128
// product on random input.
#include <gyro/interop/glm.hpp>
#include <gyro/mat4.hpp>

#include "support/contraction.hpp"
#include "support/property.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

namespace {

using namespace gyro_test;
using gyro::mat4;
using gyro::vec3;
using gyro::vec4;

template <class T> class Mat4 : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Mat4, scalar_types, );
template <class T> class Mat4Glm : public ::testing::Test {};
using glm_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(Mat4Glm, glm_types, );

template <class T> bool same(T a, T b) {
    return !(a < b) && !(b < a);
} // exact, -Wfloat-equal clean

template <class T> mat4<T> sample() {
    return mat4<T>::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 17);
}
template <class T> mat4<T> random_mat4(sampler& s) {
    mat4<T> m;
    for (int i = 0; i < 16; ++i)
        m.e[i] = static_cast<T>(s.uniform(-2, 2));
    return m;
}

TYPED_TEST(Mat4, default_is_the_identity_and_vec4_default_is_zero) {
    using T = TypeParam;
    const mat4<T> i;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            EXPECT_TRUE(same(i(r, c), T(r == c ? 1 : 0)));
    EXPECT_EQ(mat4<T>::identity(), i);
    for (int k = 0; k < 16; ++k)
        EXPECT_TRUE(same(mat4<T>::zero().e[k], T(0)));
    EXPECT_EQ(vec4<T>{}, (vec4<T>{0, 0, 0, 0}));
    EXPECT_EQ((vec4<T>{vec3<T>{1, 2, 3}, 1}), (vec4<T>{1, 2, 3, 1}));
    EXPECT_EQ((vec4<T>{1, 2, 3, 4}.xyz()), (vec3<T>{1, 2, 3}));
}

TYPED_TEST(Mat4, storage_is_column_major_and_indexing_is_row_column) {
    using T = TypeParam;
    const mat4<T> m = sample<T>();
    EXPECT_TRUE(same(m(0, 1), T(2)));
    EXPECT_TRUE(same(m(1, 0), T(5)));
    EXPECT_TRUE(same(m(3, 3), T(17)));
    EXPECT_TRUE(same(m.data()[1], T(5))); // data()[c * 4 + r]
    EXPECT_TRUE(same(m.data()[4], T(2)));
    EXPECT_TRUE(same(m.data()[12], T(4)));
    EXPECT_EQ(m.row(1), (vec4<T>{5, 6, 7, 8}));
    EXPECT_EQ(m.column(3), (vec4<T>{4, 8, 12, 17}));
    EXPECT_EQ(mat4<T>::from_columns(m.column(0), m.column(1), m.column(2), m.column(3)), m);
    EXPECT_EQ(mat4<T>::from_rows(m.row(0), m.row(1), m.row(2), m.row(3)), m);
    EXPECT_EQ(transpose(m).row(1), m.column(1));
    EXPECT_EQ(transpose(transpose(m)), m);
    mat4<T> n = m;
    n(2, 3) = T(-1);
    EXPECT_NE(n, m);
    EXPECT_TRUE(same(n.e[14], T(-1)));
}

TYPED_TEST(Mat4, products_are_exact_on_small_integers_and_apply_the_right_operand_first) {
    using T = TypeParam;
    const mat4<T> a = sample<T>();
    const mat4<T> b = mat4<T>::from_rows(0, 1, 0, 2, -1, 0, 0, 3, 0, 0, 1, 4, 0, 0, 0, 1);
    const vec4<T> v{1, -2, 3, 1};
    EXPECT_EQ(a * v,
              (vec4<T>{1 - 4 + 9 + 4, 5 - 12 + 21 + 8, 9 - 20 + 33 + 12, 13 - 28 + 45 + 17}));
    EXPECT_EQ((a * b) * v, a * (b * v));
    EXPECT_EQ(a * mat4<T>::identity(), a);
    EXPECT_EQ(mat4<T>::identity() * a, a);
    EXPECT_EQ(transpose(a * b), transpose(b) * transpose(a));
    mat4<T> c = a;
    c *= b;
    EXPECT_EQ(c, a * b);
    EXPECT_TRUE(same(dot(v, v), T(15)));
    EXPECT_EQ(v + v, T(2) * v);
    EXPECT_EQ(v - v, vec4<T>{});
    EXPECT_EQ(-v, v * T(-1));
}

TYPED_TEST(Mat4, random_products_are_within_the_gamma4_bound_of_the_reference) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        using R = ref_t<T>;
        sampler s(11);
        error_stats st = make_stats<T>("mat4 product / (eps sum abs)");
        for (std::size_t k = 0; k < property_cases(2000); ++k) {
            const mat4<T> a = random_mat4<T>(s), b = random_mat4<T>(s);
            const mat4<T> p = a * b;
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) {
                    R exact = 0, scale = 0;
                    for (int i = 0; i < 4; ++i) {
                        exact += R(a(r, i)) * R(b(i, c));
                        scale += rm::abs(R(a(r, i)) * R(b(i, c)));
                    }
                    // |error| ≤ γ₃·Σ|aᵢbᵢ| for a pairwise sum of four products (depth 3).
                    st.add(static_cast<double>(rm::abs(R(p(r, c)) - exact) /
                                               (scale * R(gyro::epsilon<T>()))));
                }
        }
        expect_within(st, 3.0);
    }
}

TYPED_TEST(Mat4Glm, mat4_times_vec4_is_glm_bit_for_bit) {
    using T = TypeParam;
    sampler s(12);
    for (int k = 0; k < 500; ++k) {
        const mat4<T> m = random_mat4<T>(s);
        const vec4<T> v{static_cast<T>(s.uniform(-3, 3)), static_cast<T>(s.uniform(-3, 3)),
                        static_cast<T>(s.uniform(-3, 3)), static_cast<T>(s.uniform(-3, 3))};
        const vec4<T> g = gyro::from_glm(gyro::to_glm(m) * gyro::to_glm(v));
        const vec4<T> mine = m * v;
        for (int i = 0; i < 4; ++i)
            EXPECT_TRUE(equal_up_to_contraction(mine[i], g[i], tol<T>(16)));
    }
}

TYPED_TEST(Mat4Glm, mat4_product_agrees_with_glm_within_two_roundings_of_the_scale) {
    using T = TypeParam;
    sampler s(13);
    T worst = 0;
    for (int k = 0; k < 500; ++k) {
        const mat4<T> a = random_mat4<T>(s), b = random_mat4<T>(s);
        const mat4<T> g = gyro::from_glm(gyro::to_glm(a) * gyro::to_glm(b));
        const mat4<T> p = a * b;
        for (int i = 0; i < 16; ++i)
            worst = std::fmax(worst, std::fabs(p.e[i] - g.e[i]));
    }
    // Entries are sums of four products of magnitude ≤ 4: GLM sums left to right, gyro pairwise;
    // each is within γ₃·16 of the exact value.
    EXPECT_LE(worst, tol<T>(2 * 3 * 16));
}

TYPED_TEST(Mat4Glm, glm_conversions_keep_every_element_in_place) {
    using T = TypeParam;
    const mat4<T> m = sample<T>();
    const glm::mat<4, 4, T> g = gyro::to_glm(m);
    EXPECT_TRUE(same(g[3][0], m(0, 3))); // GLM: g[column][row]
    EXPECT_TRUE(same(g[0][3], m(3, 0)));
    EXPECT_EQ(gyro::from_glm(g), m);
    const vec4<T> v{1, 2, 3, 4};
    EXPECT_EQ(gyro::from_glm(gyro::to_glm(v)), v);
    const glm::vec<4, T> gv = gyro::to_glm(v);
    EXPECT_TRUE(same(gv.w, T(4)));
    // glm::value_ptr order is data() order.
    for (int i = 0; i < 16; ++i)
        EXPECT_TRUE(same((&g[0][0])[i], m.data()[i]));
}

} // namespace
