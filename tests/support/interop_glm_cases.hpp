// tests/support/interop_glm_cases.hpp — the test body of gyro/interop/glm.hpp, compiled by three
// translation units: tests/interop_glm_test.cpp (GLM's default configuration),
// tests/interop_glm_wxyz_test.cpp (GLM_FORCE_QUAT_DATA_WXYZ: storage w, x, y, z) and
// tests/interop_glm_xyzw_test.cpp (GLM_FORCE_QUAT_DATA_XYZW: GLM 1.0's x, y, z, w constructor order;
// ignored by GLM 0.9.9). Each TU defines its macro before including this file, and the cases must
// pass unchanged in all three: the conversions go by member name, never by memory or argument order.
//
// Includes: gyro/interop/glm.hpp, gyro/rotation_matrix.hpp, support/compare.hpp,
// support/samples.hpp, GLM's gtc/gtx quaternion and matrix headers, <gtest/gtest.h>.
#pragma once

#include <gyro/interop/glm.hpp>
#include <gyro/quat.hpp>

#include "support/compare.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace gyro_interop_test {

using namespace gyro;

template <class T> class InteropGlm : public ::testing::Test {};
using Scalars = gyro_test::float_and_double;
TYPED_TEST_SUITE(InteropGlm, Scalars, );

using gyro_test::identical_bits; // memcmp: NaN payloads too
template <class T> T max_entry_difference(const mat3<T>& a, const mat3<T>& b) {
    T d = T(0);
    for (int i = 0; i < 9; ++i)
        d = gyro_test::nan_max(d, std::abs(a.e[i] - b.e[i]));
    return d;
}
template <class T> T tol(double k) { return static_cast<T>(k) * epsilon<T>(); }

TYPED_TEST(InteropGlm, quaternion_components_are_converted_by_name) {
    using T = TypeParam;
    const quat<T> q = quat<T>::from_wxyz(T(1), T(2), T(3), T(4));
    const glm::qua<T, glm::defaultp> g = to_glm(q);
    EXPECT_EQ(g.w, T(1));
    EXPECT_EQ(g.x, T(2));
    EXPECT_EQ(g.y, T(3));
    EXPECT_EQ(g.z, T(4));
    // Whatever the storage order, the pointer GLM hands out and the names agree with each other.
#ifdef GLM_FORCE_QUAT_DATA_WXYZ
    EXPECT_EQ(glm::value_ptr(g)[0], T(1)); // w first in memory
#else
    EXPECT_EQ(glm::value_ptr(g)[3], T(1)); // w last in memory, like gyro
#endif
    const glm::qua<T, glm::defaultp> h =
        glm::angleAxis(T(0.5), glm::vec<3, T, glm::defaultp>(T(0), T(0), T(1)));
    const quat<T> back = from_glm(h);
    EXPECT_EQ(back.w, h.w);
    EXPECT_EQ(back.z, h.z);
    EXPECT_GT(back.w, T(0.9)); // cos(0.25): w really is the scalar part
}

TYPED_TEST(InteropGlm, round_trips_are_bit_exact) {
    using T = TypeParam;
    for (const quat<T>& q : gyro_test::random_unit_quats<T>(200, 3)) {
        EXPECT_TRUE(identical_bits(from_glm(to_glm(q)), q));
        EXPECT_EQ(from_glm(to_glm(q.vec())), q.vec());
        const mat3<T> m = to_matrix(q);
        EXPECT_EQ(from_glm(to_glm(m)), m);
        EXPECT_EQ(from_glm_upper_left(to_glm_mat4(m)), m);
        const mat2<T> m2 = mat2<T>::from_rows(q.w, q.x, q.y, q.z);
        EXPECT_EQ(from_glm(to_glm(m2)), m2);
        const vec2<T> v2{q.x, q.y};
        EXPECT_EQ(from_glm(to_glm(v2)), v2);
    }
    // Signed zeros and NaN survive.
    const T n = std::numeric_limits<T>::quiet_NaN();
    const quat<T> odd = quat<T>::from_wxyz(T(-0.0), n, T(0), -std::numeric_limits<T>::infinity());
    EXPECT_TRUE(identical_bits(from_glm(to_glm(odd)), odd));
}

TYPED_TEST(InteropGlm, matrices_map_row_and_column_to_glms_column_then_row) {
    using T = TypeParam;
    const mat3<T> m = mat3<T>::from_rows(T(1), T(2), T(3), T(4), T(5), T(6), T(7), T(8), T(9));
    const glm::mat<3, 3, T, glm::defaultp> g = to_glm(m);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(g[c][r], m(r, c)) << r << c;
    // The same matrix times the same vector gives the same result in both libraries.
    const vec3<T> v{T(0.5), T(-1.25), T(2)};
    const glm::vec<3, T, glm::defaultp> gv = g * to_glm(v);
    EXPECT_EQ(from_glm(gv), m * v);
    // mat4: the rotation block, zeros around it, 1 in the corner; a translation is dropped again.
    const glm::mat<4, 4, T, glm::defaultp> g4 = to_glm_mat4(m);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(g4[3][i], T(0));
        EXPECT_EQ(g4[i][3], T(0));
    }
    EXPECT_EQ(g4[3][3], T(1));
    const glm::mat<4, 4, T, glm::defaultp> moved =
        glm::translate(g4, glm::vec<3, T, glm::defaultp>(T(5), T(6), T(7)));
    EXPECT_EQ(from_glm_upper_left(moved), m);
}

TYPED_TEST(InteropGlm, glm_rotating_converted_values_agrees_with_gyro) {
    using T = TypeParam;
    const auto qs = gyro_test::random_unit_quats<T>(500, 11);
    const auto vs = gyro_test::random_unit_vectors<T>(500, 12);
    T worst_rotate = T(0), worst_matrix = T(0), worst_product = T(0), worst_axis_angle = T(0);
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const quat<T> q = qs[i];
        const vec3<T> v = vs[i];
        // q * v in GLM is the active rotation q v q̄ (each within 3ε of exact, so ≤ 6ε apart).
        worst_rotate = gyro_test::nan_max(worst_rotate,
                                          length(from_glm(to_glm(q) * to_glm(v)) - rotate(q, v)));
        // mat3_cast and to_matrix: the same matrix (GLM's reduced diagonal formula costs an ε or two).
        worst_matrix = gyro_test::nan_max(
            worst_matrix, max_entry_difference(from_glm(glm::mat3_cast(to_glm(q))), to_matrix(q)));
        // The Hamilton product, the same formula in both.
        const quat<T> r = qs[(i + 1) % qs.size()];
        worst_product = gyro_test::nan_max(
            worst_product, std::sqrt(norm_squared(from_glm(to_glm(q) * to_glm(r)) - q * r)));
        // angleAxis(angle, unit axis) and from_axis_angle.
        const T a = T(0.01) + T(3) * static_cast<T>(i) / static_cast<T>(qs.size());
        const quat<T> ga = from_glm(glm::angleAxis(a, to_glm(v)));
        worst_axis_angle = gyro_test::nan_max(
            worst_axis_angle, std::sqrt(norm_squared(ga - quat<T>::from_axis_angle(v, a))));
        // GLM's inverse of a unit quaternion is the conjugate.
        EXPECT_LE(std::sqrt(norm_squared(from_glm(glm::inverse(to_glm(q))) - conjugate(q))),
                  tol<T>(2));
    }
    EXPECT_LE(worst_rotate, tol<T>(6));
    EXPECT_LE(worst_matrix, tol<T>(6));
    EXPECT_LE(worst_product, tol<T>(4));
    EXPECT_LE(worst_axis_angle, tol<T>(4));
}

TYPED_TEST(InteropGlm, glm_quat_cast_of_a_converted_matrix_is_the_same_rotation) {
    using T = TypeParam;
    for (const quat<T>& q : gyro_test::random_unit_quats<T>(300, 13)) {
        const mat3<T> m = to_matrix(q);
        const quat<T> g = from_glm(glm::quat_cast(to_glm(m)));
        EXPECT_TRUE(same_rotation(g, to_quat(m), tol<T>(32))) << angle(g, to_quat(m));
    }
}

TYPED_TEST(InteropGlm, other_glm_qualifiers_convert_too) {
    using T = TypeParam;
    const quat<T> q = quat<T>::from_rotation_vector(vec3<T>{T(0.1), T(0.2), T(0.3)});
    const glm::qua<T, glm::packed_lowp> p = to_glm<glm::packed_lowp>(q);
    EXPECT_TRUE(identical_bits(from_glm(p), q));
    const glm::vec<3, T, glm::packed_mediump> v = to_glm<glm::packed_mediump>(q.vec());
    EXPECT_EQ(from_glm(v), q.vec());
    const glm::mat<3, 3, T, glm::packed_highp> m = to_glm<glm::packed_highp>(to_matrix(q));
    EXPECT_EQ(from_glm(m), to_matrix(q));
}

} // namespace gyro_interop_test
