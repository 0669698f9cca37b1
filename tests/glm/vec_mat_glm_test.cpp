// gyro's vectors and matrices value for value against GLM 0.9.9.8 (float and double): dot, cross,
// length, normalize, the angle between vectors, mat * vec, mat * mat, transpose, determinant, and
// the memory layout the two share (column-major). Where gyro deliberately differs (length without
// overflow, Kahan's angle instead of acos) both are measured against the reference and gyro must be
// at least as accurate; the GLM defect is named in a comment.
#include <gyro/mat.hpp>
#include <gyro/vec.hpp>

#include "support/compare.hpp"
#include "support/contraction.hpp"
#include "support/glm_compat.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/vector_angle.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::mat2;
using gyro::mat3;
using gyro::vec2;
using gyro::vec3;

template <class T> class VecMatGlm : public ::testing::Test {};
using glm_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(VecMatGlm, glm_types, );

constexpr std::size_t cases = 10000;

template <class T> mat3<T> random_matrix(const std::vector<T>& xs, std::size_t n) {
    mat3<T> m;
    for (int k = 0; k < 9; ++k)
        m.e[k] = xs[9 * n + static_cast<std::size_t>(k)];
    return m;
}

TYPED_TEST(VecMatGlm, matrices_share_glm_s_column_major_memory_layout) {
    using T = TypeParam;
    const mat3<T> m = mat3<T>::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 9);
    const glm_mat3<T> g = to_glm(m);
    EXPECT_EQ(std::memcmp(m.data(), glm::value_ptr(g), sizeof(T) * 9), 0);
    const mat2<T> n = mat2<T>::from_rows(1, 2, 3, 4);
    EXPECT_EQ(std::memcmp(n.data(), glm::value_ptr(to_glm(n)), sizeof(T) * 4), 0);
    const vec3<T> v{1, 2, 3};
    EXPECT_EQ(std::memcmp(&v.x, glm::value_ptr(to_glm(v)), sizeof(T) * 3), 0);
}

TYPED_TEST(VecMatGlm, dot_cross_and_arithmetic_match_glm_bit_for_bit) {
    using T = TypeParam;
    const auto as = random_vectors<T>(cases, 120), bs = random_vectors<T>(cases, 121);
    for (std::size_t i = 0; i < as.size(); ++i) {
        const vec3<T> a = as[i], b = bs[i];
        const glm_vec3<T> ga = to_glm(a), gb = to_glm(b);
        // Bit for bit; to an ulp of the products where the compiler fuses multiply-adds, in gyro
        // and GLM at its own places (support/contraction.hpp).
        const T ab = gyro::length(a) * gyro::length(b);
        EXPECT_TRUE(equal_up_to_contraction(gyro::dot(a, b), glm::dot(ga, gb), tol<T>(3) * ab));
        EXPECT_TRUE(equal_up_to_contraction(gyro::cross(a, b), from_glm(glm::cross(ga, gb)),
                                            tol<T>(2) * ab));
        EXPECT_EQ(a + b, from_glm(ga + gb));
        EXPECT_EQ(a - b, from_glm(ga - gb));
        EXPECT_EQ(T(3) * a, from_glm(T(3) * ga));
        const vec2<T> c{a.x, a.y}, d{b.x, b.y};
        EXPECT_TRUE(equal_up_to_contraction(gyro::dot(c, d), glm::dot(to_glm(c), to_glm(d)),
                                            tol<T>(2) * ab));
    }
}

TYPED_TEST(VecMatGlm, length_and_normalize_match_glm_in_range_and_survive_where_glm_overflows) {
    using T = TypeParam;
    auto st = make_stats<T>("gyro length(vec3)", "ulp"),
         st_glm = make_stats<T>("GLM length(vec3)", "ulp");
    for (const auto& v : random_vectors<T>(cases, 122, -3, 3)) {
        const glm_vec3<T> g = to_glm(v);
        // Both sqrt(x² + y² + z²) in range: the same bits, or an ulp apart where the compiler
        // fuses multiply-adds.
        EXPECT_TRUE(
            equal_up_to_contraction(gyro::length(v), glm::length(g), tol<T>(2) * glm::length(g)));
        EXPECT_LE(max_abs_diff(gyro::normalize(v), from_glm(glm::normalize(g))), tol<T>(2));
        st.add(ulp_error(gyro::length(v), norm(promote(v))));
        st_glm.add(ulp_error(glm::length(g), norm(promote(v))));
    }
    st.print();
    st_glm.print();
    // The same formula: no worse than GLM's, bit for bit. Where the two are contracted at other
    // places, both are within the 1.5 ulp of a rounded sum of squares and its square root.
    if constexpr (fp_contraction)
        EXPECT_LE(st.max(), 1.5);
    else
        EXPECT_LE(st.max(), st_glm.max());
    // GLM squares the components: 1e30 in float (1e200 in double) overflows to ∞, and 1e-30
    // (1e-200) underflows to 0 and normalize divides by it. gyro rescales.
    const T big = static_cast<T>(huge_scale<T>()), small = static_cast<T>(tiny_scale<T>());
    EXPECT_TRUE(std::isinf(glm::length(to_glm(vec3<T>{big, big, 0}))));
    EXPECT_EQ(glm::length(to_glm(vec3<T>{small, small, 0})), T(0));
    EXPECT_TRUE(std::isfinite(gyro::length(vec3<T>{big, big, 0})));
    EXPECT_GT(gyro::length(vec3<T>{small, small, 0}), T(0));
    EXPECT_LE(max_abs_diff(gyro::normalize(vec3<T>{small, -small, 0}),
                           vec3<T>{std::sqrt(T(0.5)), -std::sqrt(T(0.5)), 0}),
              tol<T>(1));
}

TYPED_TEST(VecMatGlm, the_angle_between_unit_vectors_is_at_least_as_accurate_as_glm_s_acos) {
    using T = TypeParam;
    // GLM's angle(x, y) = acos(clamp(dot(x, y))) for unit vectors: acos' slope is infinite at ±1,
    // so near 0 and π it is off by up to √(2ε) (for parallel vectors it gives √ε-sized angles or
    // exactly 0 where the true angle is not). gyro: Kahan / exact-product atan2 (vec.hpp).
    auto us = random_unit_vectors<T>(cases, 123), vs = random_unit_vectors<T>(cases, 124);
    const auto small = random_vectors<T>(cases, 125, -7, -2);
    for (std::size_t i = 0; i + 1 < us.size(); i += 4) {
        vs[i] = gyro::normalize(us[i] + small[i]);             // nearly parallel
        vs[i + 1] = gyro::normalize(small[i + 1] - us[i + 1]); // nearly antiparallel
    }
    auto st = make_stats<T>("gyro angle(unit vectors), ulp of max(θ,1)", "ulp");
    auto st_glm = make_stats<T>("GLM angle(unit vectors), ulp of max(θ,1)", "ulp");
    using R = ref_t<T>;
    auto err = [](T got, R ref) {
        const R unit = rm::max_of(ulp_of<T>(ref), static_cast<R>(gyro::epsilon<T>()));
        return static_cast<double>(rm::abs(static_cast<R>(got) - ref) / unit);
    };
    for (std::size_t i = 0; i < us.size(); ++i) {
        const auto ref = angle_between(promote(us[i]), promote(vs[i]));
        const T mine = gyro::angle(us[i], vs[i]), theirs = glm::angle(to_glm(us[i]), to_glm(vs[i]));
        EXPECT_LE(std::fabs(mine - theirs), std::sqrt(tol<T>(8)))
            << describe(us[i]) << " " << describe(vs[i]);
        st.add(err(mine, ref), [&] { return describe(us[i]) + " " + describe(vs[i]); });
        st_glm.add(err(theirs, ref), [&] { return describe(us[i]) + " " + describe(vs[i]); });
    }
    st.print();
    st_glm.print();
    EXPECT_TRUE(st.within(targets<T>::angle_ulp)) << st.summary();
    EXPECT_LE(st.max(), st_glm.max());
}

TYPED_TEST(VecMatGlm, matrix_products_transpose_and_determinant_match_glm) {
    using T = TypeParam;
    const auto xs = random_scalars<T>(9 * cases, -1, 1, 126),
               ys = random_scalars<T>(9 * cases, -1, 1, 127);
    for (std::size_t n = 0; n < cases; ++n) {
        const mat3<T> a = random_matrix(xs, n), b = random_matrix(ys, n);
        const glm_mat3<T> ga = to_glm(a), gb = to_glm(b);
        const vec3<T> v = b.column(1);
        // Same summation order ((a₀v₀ + a₁v₁) + a₂v₂): bit-identical (entries in [−1, 1]: within
        // 2ε of the sum of three products where the compiler fuses multiply-adds).
        EXPECT_TRUE(equal_up_to_contraction(a * v, from_glm(ga * to_glm(v)), tol<T>(6)));
        EXPECT_TRUE(equal_up_to_contraction(a * b, from_glm(ga * gb), tol<T>(6)));
        EXPECT_EQ(gyro::transpose(a), from_glm(glm::transpose(ga)));
        // det: gyro c₀ · (c₁ × c₂), GLM the cofactor expansion along the first column: same terms,
        // other grouping.
        EXPECT_LE(std::fabs(gyro::determinant(a) - glm::determinant(ga)), tol<T>(8));
        const mat2<T> p = mat2<T>::from_rows(a.e[0], a.e[3], a.e[1], a.e[4]);
        const vec2<T> w{v.x, v.y};
        EXPECT_TRUE(equal_up_to_contraction(p * w, from_glm(to_glm(p) * to_glm(w)), tol<T>(4)));
        EXPECT_TRUE(
            equal_up_to_contraction(gyro::determinant(p), glm::determinant(to_glm(p)), tol<T>(4)));
        EXPECT_EQ(gyro::transpose(p), from_glm(glm::transpose(to_glm(p))));
    }
}

TYPED_TEST(VecMatGlm, lerp_scalar_products_and_raw_array_loads_match_glm) {
    using T = TypeParam;
    const auto as = random_vectors<T>(1000, 122), bs = random_vectors<T>(1000, 123);
    for (std::size_t i = 0; i < as.size(); ++i) {
        const vec3<T> a = as[i], b = bs[i];
        const T t = T(i % 17) / T(16);
        // glm::mix is (1 − t)·a + t·b: both formulas are exact at t = 0 and 1 and within a few
        // roundings of each other (relative to ‖a‖ + ‖b‖) in between.
        const vec3<T> g = from_glm(glm::mix(to_glm(a), to_glm(b), t));
        EXPECT_LE(max_abs_diff(gyro::lerp(a, b, t), g),
                  tol<T>(4) * (gyro::length(a) + gyro::length(b)));
        if (i % 17 == 0 || i % 17 == 16) {
            EXPECT_EQ(gyro::lerp(a, b, t), g);
        }
    }
    const mat3<T> m = mat3<T>::from_rows(1, 2, 3, 4, 5, 6, 7, 8, T(9.5));
    EXPECT_EQ(m * T(0.25), from_glm(to_glm(m) * T(0.25)));
    EXPECT_EQ(T(3) * m, from_glm(T(3) * to_glm(m)));
    mat3<T> s = m;
    s += m;
    glm_mat3<T> gs = to_glm(m);
    gs += to_glm(m);
    EXPECT_EQ(s, from_glm(gs));
    const T raw[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
    EXPECT_EQ(mat3<T>::from_column_major(raw), from_glm(glm::make_mat3(raw)));
    EXPECT_EQ(vec3<T>::from_xyz(raw + 3), from_glm(glm::make_vec3(raw + 3)));
}

} // namespace
