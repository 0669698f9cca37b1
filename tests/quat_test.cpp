// Unit tests of gyro/quat.hpp: construction and layout, the algebra's laws, the conversions to and
// from matrices, exp/log/pow, the failure policy (zero, NaN, Inf, huge and tiny input), bit-exact
// identities, the lecture's bottle experiment, and (on 10⁴ random inputs plus the edge cases) the
// accuracy checks of support/quat_checks.hpp, which quat_property_test runs on 10⁵.
#include <gyro/complex.hpp>
#include <gyro/quat.hpp>

#include "support/compare.hpp"
#include "support/contraction.hpp"
#include "support/quat_checks.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::mat3;
using gyro::quat;
using gyro::vec3;

template <class T> class Quat : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Quat, scalar_types, );

constexpr std::size_t unit_cases = 10000;

// ---- helpers -----------------------------------------------------------------------------------
template <class T> quat<T> Q(T w, T x, T y, T z) { return quat<T>::from_wxyz(w, x, y, z); }

/// 10⁴ random unit quaternions and the edge cases.
template <class T> std::vector<quat<T>> inputs(std::uint64_t seed = default_seed) {
    auto qs = random_unit_quats<T>(unit_cases, seed);
    for (const auto& q : edge_unit_quats<T>())
        qs.push_back(q);
    return qs;
}

// ---- construction and layout -------------------------------------------------------------------
TYPED_TEST(Quat, default_constructed_quat_is_the_identity) {
    using T = TypeParam;
    const quat<T> q;
    EXPECT_TRUE(same_bits(q, Q<T>(1, 0, 0, 0)));
    EXPECT_TRUE(same_bits(quat<T>::identity(), q));
}

TYPED_TEST(Quat, named_constructors_put_each_argument_where_their_names_say) {
    using T = TypeParam;
    const quat<T> a = quat<T>::from_wxyz(1, 2, 3, 4);
    EXPECT_EQ(a.w, T(1));
    EXPECT_EQ(a.x, T(2));
    EXPECT_EQ(a.y, T(3));
    EXPECT_EQ(a.z, T(4));
    const quat<T> b = quat<T>::from_xyzw(1, 2, 3, 4);
    EXPECT_EQ(b.x, T(1));
    EXPECT_EQ(b.y, T(2));
    EXPECT_EQ(b.z, T(3));
    EXPECT_EQ(b.w, T(4));
    const quat<T> c = quat<T>::from_scalar_vector(T(5), vec3<T>{6, 7, 8});
    EXPECT_EQ(c, quat<T>::from_wxyz(5, 6, 7, 8));
    EXPECT_EQ(c.scalar(), T(5));
    EXPECT_EQ(c.vec(), (vec3<T>{6, 7, 8}));
}

TYPED_TEST(Quat, memory_holds_x_y_z_w_in_that_order) {
    using T = TypeParam;
    const quat<T> q = quat<T>::from_wxyz(4, 1, 2, 3);
    const T* p = &q.x;
    EXPECT_EQ(p[0], T(1));
    EXPECT_EQ(p[1], T(2));
    EXPECT_EQ(p[2], T(3));
    EXPECT_EQ(p[3], T(4));
}

TYPED_TEST(Quat, equality_is_componentwise_and_q_differs_from_minus_q) {
    using T = TypeParam;
    const quat<T> q = Q<T>(T(0.5), T(-0.5), T(0.5), T(0.5));
    EXPECT_TRUE(q == q);
    EXPECT_FALSE(q != q);
    EXPECT_FALSE(q == -q);
    EXPECT_TRUE(gyro::same_rotation(q, -q));
    EXPECT_TRUE(Q<T>(T(0), 1, 0, 0) == Q<T>(T(-0.0), 1, 0, 0)); // +0 == −0
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_FALSE(Q<T>(nan, 0, 0, 0) == Q<T>(nan, 0, 0, 0));
}

// ---- the algebra -------------------------------------------------------------------------------
TYPED_TEST(Quat, i_squared_j_squared_k_squared_and_ijk_are_minus_one) {
    using T = TypeParam;
    const quat<T> one = Q<T>(1, 0, 0, 0), i = Q<T>(0, 1, 0, 0), j = Q<T>(0, 0, 1, 0),
                  k = Q<T>(0, 0, 0, 1);
    EXPECT_EQ(i * i, -one);
    EXPECT_EQ(j * j, -one);
    EXPECT_EQ(k * k, -one);
    EXPECT_EQ(i * j * k, -one);
    EXPECT_EQ(i * j, k); // Hamilton, not JPL
    EXPECT_EQ(j * k, i);
    EXPECT_EQ(k * i, j);
    EXPECT_EQ(j * i, -k);
}

TYPED_TEST(Quat, the_identity_is_neutral_for_the_product_bit_for_bit) {
    using T = TypeParam;
    for (const auto& q : inputs<T>()) {
        EXPECT_TRUE(same_bits(quat<T>::identity() * q, q) ||
                    (q.w == 0 || q.x == 0 || q.y == 0 || q.z == 0))
            << describe(q);
        EXPECT_EQ(quat<T>::identity() * q, q) << describe(q);
        EXPECT_EQ(q * quat<T>::identity(), q) << describe(q);
    }
}

TYPED_TEST(Quat, product_equals_the_scalar_vector_form) {
    using T = TypeParam;
    // (a, u)(b, v) = (ab − u·v, a v + b u + u × v), evaluated in T: the two orders of rounding
    // agree to a few ε of ‖p‖‖q‖.
    const auto ps = inputs<T>(1), qs = random_unit_quats<T>(ps.size(), 2);
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const quat<T> p = ps[i], q = qs[i];
        const vec3<T> u = p.vec(), v = q.vec();
        const quat<T> form = quat<T>::from_scalar_vector(p.w * q.w - gyro::dot(u, v),
                                                         p.w * v + q.w * u + gyro::cross(u, v));
        EXPECT_LE(max_abs_diff(p * q, form), tol<T>(4)) << describe(p) << " " << describe(q);
    }
}

TYPED_TEST(Quat, product_is_associative_to_a_few_eps) {
    using T = TypeParam;
    const auto as = random_unit_quats<T>(unit_cases, 3), bs = random_unit_quats<T>(unit_cases, 4),
               cs = random_unit_quats<T>(unit_cases, 5);
    T worst = 0;
    for (std::size_t i = 0; i < as.size(); ++i)
        worst = gyro_test::nan_max(worst,
                                   max_abs_diff((as[i] * bs[i]) * cs[i], as[i] * (bs[i] * cs[i])));
    EXPECT_LE(worst, tol<T>(6));
}

TYPED_TEST(Quat, product_is_not_commutative) {
    using T = TypeParam;
    const quat<T> i = Q<T>(0, 1, 0, 0), j = Q<T>(0, 0, 1, 0);
    EXPECT_NE(i * j, j * i);
}

TYPED_TEST(Quat, sum_difference_negation_and_scalar_products_are_componentwise) {
    using T = TypeParam;
    const quat<T> a = Q<T>(1, 2, 3, 4), b = Q<T>(8, 7, 6, 5);
    EXPECT_EQ(a + b, Q<T>(9, 9, 9, 9));
    EXPECT_EQ(b - a, Q<T>(7, 5, 3, 1));
    EXPECT_EQ(-a, Q<T>(-1, -2, -3, -4));
    EXPECT_EQ(T(2) * a, Q<T>(2, 4, 6, 8));
    EXPECT_EQ(a * T(2), Q<T>(2, 4, 6, 8));
    EXPECT_EQ(a / T(2), Q<T>(T(0.5), 1, T(1.5), 2));
    quat<T> c = a;
    c += b;
    EXPECT_EQ(c, a + b);
    c -= b;
    EXPECT_EQ(c, a);
    c *= T(3);
    EXPECT_EQ(c, T(3) * a);
    c /= T(3);
    EXPECT_EQ(c, a);
    c *= b;
    EXPECT_EQ(c, a * b);
}

TYPED_TEST(Quat, dot_norm_and_norm_squared_are_the_euclidean_ones) {
    using T = TypeParam;
    const quat<T> a = Q<T>(1, 2, 3, 4), b = Q<T>(-1, 1, 2, -3);
    EXPECT_EQ(gyro::dot(a, b), T(-1 + 2 + 6 - 12));
    EXPECT_EQ(gyro::norm_squared(a), T(30));
    EXPECT_EQ(gyro::norm(Q<T>(1, 1, 1, 1)), T(2));
    EXPECT_EQ(gyro::norm(Q<T>(0, 0, 0, 0)), T(0));
}

TYPED_TEST(Quat, conjugate_laws_hold) {
    using T = TypeParam;
    const auto as = inputs<T>(6), bs = random_unit_quats<T>(as.size(), 7);
    for (std::size_t i = 0; i < as.size(); ++i) {
        const quat<T> a = as[i], b = bs[i];
        EXPECT_EQ(gyro::conjugate(gyro::conjugate(a)), a);
        EXPECT_LE(max_abs_diff(gyro::conjugate(a * b), gyro::conjugate(b) * gyro::conjugate(a)),
                  tol<T>(2));
        const quat<T> n = a * gyro::conjugate(a); // (‖a‖², 0, 0, 0)
        EXPECT_LE(max_abs_diff(n, Q<T>(gyro::norm_squared(a), 0, 0, 0)), tol<T>(2)) << describe(a);
    }
    EXPECT_EQ(gyro::conjugate(Q<T>(1, 2, 3, 4)), Q<T>(1, -2, -3, -4));
}

TYPED_TEST(Quat, inverse_laws_hold_and_conjugate_is_the_inverse_of_a_unit_q) {
    using T = TypeParam;
    const auto qs = inputs<T>(8);
    const auto ss = random_scalars<T>(qs.size(), -3, 3, 9);
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const quat<T> u = qs[i];
        EXPECT_LE(max_abs_diff(gyro::inverse(u), gyro::conjugate(u)), tol<T>(2)) << describe(u);
        const quat<T> q =
            u * static_cast<T>(std::pow(10.0L, static_cast<long double>(ss[i]))); // norms 1e±3
        EXPECT_LE(max_abs_diff(gyro::inverse(q) * q, quat<T>::identity()), tol<T>(4))
            << describe(q);
        EXPECT_LE(max_abs_diff(q * gyro::inverse(q), quat<T>::identity()), tol<T>(4))
            << describe(q);
        const quat<T> back = gyro::inverse(gyro::inverse(q));
        EXPECT_LE(max_abs_diff(back, q) / gyro::norm(q), tol<T>(4)) << describe(q);
    }
}

TYPED_TEST(Quat, norm_of_a_product_is_the_product_of_norms) {
    using T = TypeParam;
    const auto as = random_unit_quats<T>(unit_cases, 10), bs = random_unit_quats<T>(unit_cases, 11);
    for (std::size_t i = 0; i < as.size(); ++i) {
        const quat<T> a = T(3) * as[i], b = T(0.25) * bs[i];
        GYRO_EXPECT_NEAR(gyro::norm(a * b), gyro::norm(a) * gyro::norm(b), tol<T>(3));
    }
}

// ---- rotation of vectors -----------------------------------------------------------------------
TYPED_TEST(Quat, rotate_equals_q_times_v_times_conjugate_computed_with_the_product) {
    using T = TypeParam;
    const auto qs = inputs<T>(12);
    const auto vs = random_vectors<T>(qs.size(), 13, -2, 2);
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const quat<T> q = qs[i];
        const vec3<T> v = vs[i];
        const vec3<T> by_product =
            (q * quat<T>::from_scalar_vector(T(0), v) * gyro::conjugate(q)).vec();
        EXPECT_LE(max_abs_diff(gyro::rotate(q, v), by_product), tol<T>(6) * gyro::length(v))
            << describe(q) << " " << describe(v);
    }
}

TYPED_TEST(Quat, to_matrix_times_v_is_rotate_bit_for_bit) {
    using T = TypeParam;
    const auto qs = inputs<T>(14);
    const auto vs = random_vectors<T>(qs.size(), 15);
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const vec3<T> r = gyro::rotate(qs[i], vs[i]);
        EXPECT_TRUE(all_finite(r) && same_bits(gyro::to_matrix(qs[i]) * vs[i], r))
            << describe(qs[i]);
    }
}

TYPED_TEST(Quat, rotation_preserves_length_orientation_and_the_origin) {
    using T = TypeParam;
    const auto qs = inputs<T>(16);
    const auto as = random_vectors<T>(qs.size(), 17, -1, 1),
               bs = random_vectors<T>(qs.size(), 18, -1, 1);
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const quat<T> q = qs[i];
        const vec3<T> a = as[i], b = bs[i];
        const vec3<T> ra = gyro::rotate(q, a), rb = gyro::rotate(q, b);
        GYRO_EXPECT_NEAR(gyro::length(ra), gyro::length(a), tol<T>(4) * gyro::length(a))
            << describe(q);
        GYRO_EXPECT_NEAR(gyro::dot(ra, rb), gyro::dot(a, b),
                         tol<T>(8) * gyro::length(a) * gyro::length(b));
        // Orientation: rotate(a × b) = rotate(a) × rotate(b), and det R = +1.
        EXPECT_LE(max_abs_diff(gyro::rotate(q, gyro::cross(a, b)), gyro::cross(ra, rb)),
                  tol<T>(12) * gyro::length(a) * gyro::length(b))
            << describe(q);
        GYRO_EXPECT_NEAR(gyro::determinant(gyro::to_matrix(q)), T(1), tol<T>(8)) << describe(q);
        EXPECT_TRUE(same_bits(gyro::rotate(q, vec3<T>{}), vec3<T>{}) ||
                    gyro::rotate(q, vec3<T>{}) == vec3<T>{});
        EXPECT_EQ(gyro::rotate(q, vec3<T>{}), vec3<T>{}) << describe(q);
    }
}

TYPED_TEST(Quat, conjugate_rotates_back) {
    using T = TypeParam;
    const auto qs = inputs<T>(19);
    const auto vs = random_unit_vectors<T>(qs.size(), 20);
    for (std::size_t i = 0; i < qs.size(); ++i)
        EXPECT_LE(
            max_abs_diff(gyro::rotate(gyro::conjugate(qs[i]), gyro::rotate(qs[i], vs[i])), vs[i]),
            tol<T>(6))
            << describe(qs[i]);
}

TYPED_TEST(Quat, composition_applies_the_right_operand_first) {
    using T = TypeParam;
    // 90° about z takes x̂ to ŷ; 90° about x takes ŷ to ẑ. (about_x * about_z) applies z first.
    const quat<T> about_z = quat<T>::from_axis_angle({0, 0, 1}, gyro::half_pi<T>);
    const quat<T> about_x = quat<T>::from_axis_angle({1, 0, 0}, gyro::half_pi<T>);
    const vec3<T> r = gyro::rotate(about_x * about_z, vec3<T>{1, 0, 0});
    EXPECT_LE(max_abs_diff(r, vec3<T>{0, 0, 1}), tol<T>(4));
    const auto as = inputs<T>(21), bs = random_unit_quats<T>(as.size(), 22);
    const auto vs = random_unit_vectors<T>(as.size(), 23);
    for (std::size_t i = 0; i < as.size(); ++i)
        EXPECT_LE(max_abs_diff(gyro::rotate(as[i] * bs[i], vs[i]),
                               gyro::rotate(as[i], gyro::rotate(bs[i], vs[i]))),
                  tol<T>(8))
            << describe(as[i]) << " " << describe(bs[i]);
}

TYPED_TEST(Quat, the_bottle_experiment_gives_different_rotations_in_3d_but_2d_rotations_commute) {
    using T = TypeParam;
    // The lecture: turn a bottle 90° about Y, then Z, then X; start again and turn it about Z, then
    // Y, then X. With `*` applying the right operand first, "Y then Z then X" is X * Z * Y.
    const T q90 = gyro::half_pi<T>;
    const quat<T> X = quat<T>::from_axis_angle({1, 0, 0}, q90),
                  Y = quat<T>::from_axis_angle({0, 1, 0}, q90),
                  Z = quat<T>::from_axis_angle({0, 0, 1}, q90);
    const quat<T> yzx = X * Z * Y, zyx = X * Y * Z;
    EXPECT_FALSE(gyro::same_rotation(yzx, zyx));
    EXPECT_GT(gyro::angle(yzx, zyx), T(1)); // far apart: 2π/3 here
    GYRO_EXPECT_NEAR(gyro::angle(yzx, zyx), T(2) * gyro::pi<T> / T(3), tol<T>(8));
    // The bottle's neck (+z) ends up in different places.
    const vec3<T> neck{0, 0, 1};
    EXPECT_GT(gyro::length(gyro::rotate(yzx, neck) - gyro::rotate(zyx, neck)), T(1));
    // Y then Z then X: neck z → (Y) x → (Z) y → (X) z.  Z then Y then X: z → z → x → x.
    EXPECT_LE(max_abs_diff(gyro::rotate(yzx, neck), vec3<T>{0, 0, 1}), tol<T>(8));
    EXPECT_LE(max_abs_diff(gyro::rotate(zyx, neck), vec3<T>{1, 0, 0}), tol<T>(8));
    // The same with matrices.
    const mat3<T> mx = gyro::to_matrix(X), my = gyro::to_matrix(Y), mz = gyro::to_matrix(Z);
    EXPECT_GT(max_abs_diff(mx * mz * my, mx * my * mz), T(0.5));
    // 2-D rotations commute: complex numbers and their 2×2 matrices, bit for bit (to an ulp where
    // the compiler fuses multiply-adds: support/contraction.hpp).
    for (const auto& a : random_unit_complex<T>(1000, 24)) {
        const gyro::complex<T> b = gyro::from_angle(T(0.7));
        EXPECT_TRUE(equal_up_to_contraction(a * b, b * a, tol<T>(2)));
        EXPECT_TRUE(equal_up_to_contraction(gyro::to_matrix(a) * gyro::to_matrix(b),
                                            gyro::to_matrix(b) * gyro::to_matrix(a), tol<T>(2)));
    }
}

// ---- quaternion ↔ matrix -------------------------------------------------------------------------
TYPED_TEST(Quat, to_matrix_of_q_and_minus_q_are_bit_identical) {
    using T = TypeParam;
    for (const auto& q : inputs<T>(25)) {
        const mat3<T> a = gyro::to_matrix(q), b = gyro::to_matrix(-q);
        for (int i = 0; i < 9; ++i)
            EXPECT_TRUE(same_bits(a.e[i], b.e[i])) << describe(q); // signed zeros included
        EXPECT_EQ(a, b);
    }
}

TYPED_TEST(Quat, to_matrix_of_a_product_is_the_product_of_the_matrices) {
    using T = TypeParam;
    const auto as = inputs<T>(26), bs = random_unit_quats<T>(as.size(), 27);
    for (std::size_t i = 0; i < as.size(); ++i)
        EXPECT_LE(max_abs_diff(gyro::to_matrix(as[i] * bs[i]),
                               gyro::to_matrix(as[i]) * gyro::to_matrix(bs[i])),
                  tol<T>(8))
            << describe(as[i]) << " " << describe(bs[i]);
}

TYPED_TEST(Quat, to_matrix_columns_are_the_images_of_the_axes) {
    using T = TypeParam;
    for (const auto& q : random_unit_quats<T>(1000, 28)) {
        const mat3<T> m = gyro::to_matrix(q);
        EXPECT_LE(max_abs_diff(m.column(0), gyro::rotate(q, vec3<T>{1, 0, 0})), tol<T>(2));
        EXPECT_LE(max_abs_diff(m.column(1), gyro::rotate(q, vec3<T>{0, 1, 0})), tol<T>(2));
        EXPECT_LE(max_abs_diff(m.column(2), gyro::rotate(q, vec3<T>{0, 0, 1})), tol<T>(2));
    }
}

TYPED_TEST(Quat, to_quat_returns_w_nonnegative_and_the_same_rotation) {
    using T = TypeParam;
    for (const auto& q : inputs<T>(29)) {
        const quat<T> r = gyro::to_quat(gyro::to_matrix(q));
        EXPECT_GE(r.w, T(0)) << describe(q);
        EXPECT_FALSE(std::signbit(r.w)) << describe(q);
        EXPECT_TRUE(gyro::same_rotation(r, q, tol<T>(8))) << describe(q) << " → " << describe(r);
        GYRO_EXPECT_NEAR(gyro::norm(r), T(1), tol<T>(2));
        if (r.w == T(0)) { // a half turn: the first non-zero of x, y, z is positive
            const T first = r.x != 0 ? r.x : (r.y != 0 ? r.y : r.z);
            EXPECT_GT(first, T(0)) << describe(q);
        }
    }
}

TYPED_TEST(Quat, to_quat_of_the_identity_is_exactly_0_0_0_1) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(gyro::to_quat(mat3<T>::identity()), quat<T>::from_xyzw(0, 0, 0, 1)));
    EXPECT_TRUE(
        same_bits(gyro::to_quat(gyro::to_matrix(quat<T>::identity())), quat<T>::identity()));
    EXPECT_TRUE(
        same_bits(gyro::to_quat(gyro::to_matrix(-quat<T>::identity())), quat<T>::identity()));
}

TYPED_TEST(Quat, half_turns_about_the_axes_convert_exactly) {
    using T = TypeParam;
    // diag(1, −1, −1) is the half turn about x: (0, 1, 0, 0), and so on.
    EXPECT_TRUE(same_bits(gyro::to_quat(mat3<T>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1)),
                          Q<T>(0, 1, 0, 0)));
    EXPECT_TRUE(same_bits(gyro::to_quat(mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, -1)),
                          Q<T>(0, 0, 1, 0)));
    EXPECT_TRUE(same_bits(gyro::to_quat(mat3<T>::from_rows(-1, 0, 0, 0, -1, 0, 0, 0, 1)),
                          Q<T>(0, 0, 0, 1)));
    for (const auto& q :
         {Q<T>(0, 1, 0, 0), Q<T>(0, 0, 1, 0), Q<T>(0, 0, 0, 1), Q<T>(0, -1, 0, 0)}) {
        EXPECT_EQ(gyro::to_quat(gyro::to_matrix(q)), gyro::detail::canonical(q));
    }
    // 90° about z: rows (0 −1 0), (1 0 0), (0 0 1).
    const quat<T> r = gyro::to_quat(mat3<T>::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1));
    EXPECT_LE(max_abs_diff(r, Q<T>(std::sqrt(T(0.5)), 0, 0, std::sqrt(T(0.5)))), tol<T>(1));
}

TYPED_TEST(Quat, to_quat_of_nan_is_nan) {
    using T = TypeParam;
    for (int i = 0; i < 9; ++i) {
        mat3<T> m = gyro::to_matrix(Q<T>(T(0.5), T(0.5), T(-0.5), T(0.5)));
        m.e[i] = std::numeric_limits<T>::quiet_NaN();
        EXPECT_TRUE(all_nan(gyro::to_quat(m))) << i;
    }
}

// ---- angle, exp, log, pow --------------------------------------------------------------------------
TYPED_TEST(Quat, angle_is_in_0_pi_and_the_same_for_q_and_minus_q) {
    using T = TypeParam;
    for (const auto& q : inputs<T>(30)) {
        const T a = gyro::angle(q);
        EXPECT_GE(a, T(0));
        EXPECT_LE(a, gyro::pi<T>);
        EXPECT_EQ(a, gyro::angle(-q));
    }
    EXPECT_TRUE(same_bits(gyro::angle(quat<T>::identity()), T(0)));
    EXPECT_EQ(gyro::angle(Q<T>(0, 1, 0, 0)), gyro::pi<T>);
    EXPECT_EQ(gyro::angle(Q<T>(T(-0.0), 0, 1, 0)), gyro::pi<T>);
    EXPECT_EQ(gyro::angle(Q<T>(0, 0, 0, 0)), T(0)); // documented: the zero quaternion gives 0
    EXPECT_EQ(gyro::angle(Q<T>(5, 0, 0, 0)), T(0)); // non-unit q: the angle of q/‖q‖
}

TYPED_TEST(Quat, angle_between_rotations_is_symmetric_and_zero_for_q_and_minus_q) {
    using T = TypeParam;
    const auto as = inputs<T>(31), bs = random_unit_quats<T>(as.size(), 32);
    for (std::size_t i = 0; i < as.size(); ++i) {
        EXPECT_EQ(gyro::angle(as[i], as[i]), T(0));
        EXPECT_EQ(gyro::angle(as[i], -as[i]), T(0));
        GYRO_EXPECT_NEAR(gyro::angle(as[i], bs[i]), gyro::angle(bs[i], as[i]), tol<T>(4));
        GYRO_EXPECT_NEAR(gyro::angle(as[i], bs[i]), gyro::angle(gyro::conjugate(as[i]) * bs[i]),
                         tol<T>(16));
    }
}

TYPED_TEST(Quat, exp_of_log_is_q_and_log_of_a_unit_q_is_half_the_rotation_vector) {
    using T = TypeParam;
    for (const auto& q : inputs<T>(33)) {
        EXPECT_LE(max_abs_diff(gyro::exp(gyro::log(q)), q), tol<T>(8)) << describe(q);
        const quat<T> l = gyro::log(q);
        EXPECT_LE(std::fabs(l.w), tol<T>(1)) << describe(q);
        if (q.w > T(0)) { // rotation vector = 2 · vector part of log (for the canonical sign)
            EXPECT_LE(max_abs_diff(T(2) * l.vec(), gyro::to_rotation_vector(q)), tol<T>(16))
                << describe(q);
        }
    }
    // exp of a pure quaternion (0, θ/2 · axis) is the rotation by θ about the axis.
    const quat<T> e = gyro::exp(Q<T>(0, 0, 0, gyro::half_pi<T> / T(2)));
    EXPECT_LE(max_abs_diff(e, quat<T>::from_axis_angle({0, 0, 1}, gyro::half_pi<T>)), tol<T>(2));
    // exp(w) of a real quaternion is e^w exactly as the scalar function gives it.
    EXPECT_EQ(gyro::exp(Q<T>(T(1.5), 0, 0, 0)), Q<T>(std::exp(T(1.5)), 0, 0, 0));
}

TYPED_TEST(Quat, pow_0_is_the_identity_pow_1_is_q_and_the_square_of_pow_half_is_q) {
    using T = TypeParam;
    for (const auto& q : inputs<T>(34)) {
        EXPECT_EQ(gyro::pow(q, T(0)), quat<T>::identity()) << describe(q);
        EXPECT_LE(max_abs_diff(gyro::pow(q, T(1)), q), tol<T>(4)) << describe(q);
        const quat<T> h = gyro::pow(q, T(0.5));
        EXPECT_LE(max_abs_diff(h * h, q), tol<T>(8)) << describe(q);
        EXPECT_LE(max_abs_diff(gyro::pow(q, T(2)), q * q), tol<T>(8)) << describe(q);
        EXPECT_LE(max_abs_diff(gyro::pow(q, T(-1)), gyro::inverse(q)), tol<T>(8)) << describe(q);
    }
    // For a unit q of angle θ ≤ π/2 about an axis, pow(q, t) is the rotation by tθ (t ∈ [0, 1]).
    const quat<T> r = quat<T>::from_axis_angle({1, 2, 2}, T(1.2));
    EXPECT_LE(max_abs_diff(gyro::pow(r, T(0.25)), quat<T>::from_axis_angle({1, 2, 2}, T(0.3))),
              tol<T>(4));
    // pow is algebra, not rotation: pow(−q, ½) goes the long way round.
    EXPECT_FALSE(gyro::same_rotation(gyro::pow(-r, T(0.5)), gyro::pow(r, T(0.5))));
    EXPECT_EQ(gyro::pow(quat<T>::identity(), T(0.3)), quat<T>::identity());
}

TYPED_TEST(Quat, exp_log_and_rotation_vectors_are_exact_at_the_identity) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(gyro::exp(Q<T>(0, 0, 0, 0)), quat<T>::identity()));
    EXPECT_TRUE(same_bits(gyro::log(quat<T>::identity()), Q<T>(0, 0, 0, 0)));
    EXPECT_TRUE(same_bits(quat<T>::from_rotation_vector({0, 0, 0}), quat<T>::identity()));
    EXPECT_TRUE(same_bits(gyro::to_rotation_vector(quat<T>::identity()), vec3<T>{}));
    EXPECT_TRUE(same_bits(gyro::to_rotation_vector(-quat<T>::identity()), vec3<T>{}));
    EXPECT_TRUE(same_bits(quat<T>::from_axis_angle({0, 0, 1}, T(0)), quat<T>::identity()));
    EXPECT_TRUE(same_bits(quat<T>::from_axis_angle({3, -4, 12}, T(0)), quat<T>::identity()));
    EXPECT_TRUE(same_bits(quat<T>::identity() * quat<T>::identity(), quat<T>::identity()));
    EXPECT_TRUE(
        same_bits(gyro::to_matrix(quat<T>::identity()) * vec3<T>{1, 2, 3}, vec3<T>{1, 2, 3}));
    EXPECT_EQ(gyro::to_matrix(quat<T>::identity()), mat3<T>::identity());
    const vec3<T> v{T(0.1), T(-2), T(30)};
    EXPECT_TRUE(same_bits(gyro::rotate(quat<T>::identity(), v), v));
    EXPECT_TRUE(same_bits(gyro::normalize(quat<T>::identity()), quat<T>::identity()));
    EXPECT_TRUE(same_bits(gyro::inverse(quat<T>::identity()), Q<T>(1, T(-0.0), T(-0.0), T(-0.0))));
}

TYPED_TEST(Quat, to_rotation_vector_of_q_and_minus_q_agree_and_half_turns_pick_the_positive_axis) {
    using T = TypeParam;
    for (const auto& q : inputs<T>(35))
        EXPECT_EQ(gyro::to_rotation_vector(q), gyro::to_rotation_vector(-q)) << describe(q);
    const vec3<T> r = gyro::to_rotation_vector(Q<T>(T(-0.0), T(-1), T(0), T(0)));
    EXPECT_EQ(r, (vec3<T>{gyro::pi<T>, 0, 0}));
    const vec3<T> s = gyro::to_rotation_vector(Q<T>(T(0), T(0), T(-1), T(0)));
    EXPECT_EQ(s, (vec3<T>{0, gyro::pi<T>, 0}));
    // Big angles wrap: 2π about x is −identity, whose rotation vector is 0; 4π is +identity.
    EXPECT_LE(gyro::length(gyro::to_rotation_vector(
                  quat<T>::from_rotation_vector({T(2) * gyro::two_pi<T>, 0, 0}))),
              tol<T>(32));
    EXPECT_LE(gyro::length(
                  gyro::to_rotation_vector(quat<T>::from_rotation_vector({0, gyro::two_pi<T>, 0}))),
              tol<T>(16));
}

// ---- failure policy ----------------------------------------------------------------------------------
TYPED_TEST(Quat, normalize_of_zero_is_nan_and_try_normalize_refuses_zero_nan_and_inf) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(gyro::normalize(Q<T>(0, 0, 0, 0))));
    EXPECT_TRUE(all_nan(gyro::normalize(Q<T>(T(-0.0), 0, T(-0.0), 0))));
    EXPECT_EQ(gyro::try_normalize(Q<T>(0, 0, 0, 0)), std::nullopt);
    for (const auto& q : nonfinite_quats<T>()) {
        EXPECT_EQ(gyro::try_normalize(q), std::nullopt) << describe(q);
        EXPECT_TRUE(all_nan(gyro::normalize(q))) << describe(q);
    }
    for (const auto& q : edge_nonunit_quats<T>()) {
        const auto t = gyro::try_normalize(q);
        ASSERT_TRUE(t.has_value()) << describe(q);
        EXPECT_EQ(*t, gyro::normalize(q)) << describe(q);
    }
}

TYPED_TEST(Quat, huge_and_tiny_quaternions_normalize_and_invert_without_overflow) {
    using T = TypeParam;
    for (const auto& q : edge_nonunit_quats<T>()) {
        const quat<T> n = gyro::normalize(q);
        ASSERT_TRUE(all_finite(n)) << describe(q);
        GYRO_EXPECT_NEAR(gyro::norm(n), T(1), tol<T>(2)) << describe(q);
        EXPECT_TRUE(std::isfinite(gyro::norm(q))) << describe(q);
        // q⁻¹ is representable when 1/‖q‖ is: check q · q⁻¹ = 1 where it is not subnormal.
        const long double inv_norm = 1.0L / static_cast<long double>(gyro::norm(q));
        if (inv_norm < static_cast<long double>(std::numeric_limits<T>::max()) &&
            inv_norm > static_cast<long double>(gyro::detail::safe_square_sum_min<T>())) {
            const quat<T> i = gyro::inverse(q);
            ASSERT_TRUE(all_finite(i)) << describe(q);
            EXPECT_LE(max_abs_diff(gyro::normalize(q) * (gyro::norm(q) * i), quat<T>::identity()),
                      tol<T>(6))
                << describe(q);
        }
    }
    // The named scales of the issue: 1e±30 in float, 1e±300 in double.
    const T big = static_cast<T>(huge_scale<T>()), small = static_cast<T>(tiny_scale<T>());
    for (const T s : {big, small}) {
        const quat<T> q = Q<T>(s, -s, s, s); // norm 2s
        EXPECT_EQ(gyro::normalize(q), Q<T>(T(0.5), T(-0.5), T(0.5), T(0.5)));
        EXPECT_LE(max_abs_diff(T(2) * s * gyro::inverse(q), Q<T>(T(0.5), T(0.5), T(-0.5), T(-0.5))),
                  tol<T>(2));
    }
}

TYPED_TEST(Quat, inverse_of_zero_is_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(gyro::inverse(Q<T>(0, 0, 0, 0))));
}

TYPED_TEST(Quat, nan_in_any_component_gives_nan_out) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (int i = 0; i < 4; ++i) {
        T c[4] = {T(0.5), T(-0.5), T(0.5), T(0.5)};
        c[i] = nan;
        const quat<T> q = Q<T>(c[0], c[1], c[2], c[3]);
        EXPECT_TRUE(all_nan(gyro::rotate(q, vec3<T>{1, 2, 3}))) << i;
        EXPECT_TRUE(all_nan(gyro::to_matrix(q))) << i;
        EXPECT_TRUE(all_nan(gyro::normalize(q))) << i;
        EXPECT_TRUE(all_nan(gyro::exp(q))) << i;
        EXPECT_TRUE(all_nan(gyro::log(q))) << i;
        EXPECT_TRUE(all_nan(gyro::inverse(q))) << i;
        EXPECT_TRUE(all_nan(gyro::to_rotation_vector(q))) << i;
        EXPECT_TRUE(all_nan(gyro::pow(q, T(0.5)))) << i;
        EXPECT_TRUE(std::isnan(gyro::angle(q))) << i;
        EXPECT_TRUE(std::isnan(gyro::norm(q))) << i;
    }
    for (int i = 0; i < 3; ++i) {
        vec3<T> v{1, 2, 3};
        v[i] = nan;
        EXPECT_TRUE(all_nan(gyro::rotate(Q<T>(T(0.5), T(-0.5), T(0.5), T(0.5)), v))) << i;
        EXPECT_TRUE(all_nan(quat<T>::from_rotation_vector(v))) << i;
        EXPECT_TRUE(all_nan(quat<T>::from_axis_angle(v, T(1)))) << i;
        EXPECT_TRUE(all_nan(quat<T>::from_axis_angle(v, T(0)))) << i;
    }
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle({1, 0, 0}, nan)));
}

TYPED_TEST(Quat, log_of_a_real_quaternion_is_as_documented) {
    using T = TypeParam;
    const T inf = std::numeric_limits<T>::infinity();
    // Positive real: (ln w, +0, +0, +0).
    EXPECT_TRUE(same_bits(gyro::log(Q<T>(2, 0, 0, 0)), Q<T>(std::log(T(2)), 0, 0, 0)));
    // Negative real: (ln|w|, π, 0, 0): the x axis is the documented choice.
    EXPECT_EQ(gyro::log(Q<T>(-2, 0, 0, 0)), Q<T>(std::log(T(2)), gyro::pi<T>, 0, 0));
    EXPECT_EQ(gyro::log(Q<T>(-1, 0, 0, 0)), Q<T>(0, gyro::pi<T>, 0, 0));
    // Zero: (−∞, 0, 0, 0); −0 counts as negative: (−∞, π, 0, 0).
    EXPECT_EQ(gyro::log(Q<T>(0, 0, 0, 0)), Q<T>(-inf, 0, 0, 0));
    EXPECT_EQ(gyro::log(Q<T>(T(-0.0), 0, 0, 0)), Q<T>(-inf, gyro::pi<T>, 0, 0));
    // exp brings the negative real back (up to the rounding of sin π).
    EXPECT_LE(max_abs_diff(gyro::exp(gyro::log(Q<T>(-2, 0, 0, 0))), Q<T>(-2, 0, 0, 0)), tol<T>(4));
    // pow of a negative real uses the same axis.
    EXPECT_LE(max_abs_diff(gyro::pow(Q<T>(-1, 0, 0, 0), T(0.5)), Q<T>(0, 1, 0, 0)), tol<T>(1));
}

TYPED_TEST(Quat, log_of_a_huge_tiny_or_subnormal_quaternion_shifts_only_the_scalar_part) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    for (const auto& q : edge_nonunit_quats<T>()) {
        const quat<T> l = gyro::log(q);
        const auto r = log(promote(q));
        EXPECT_LE(relative_error_in_eps(l.vec(), vec_part(r)), 4) << describe(q);
        EXPECT_LE(in_eps<T>(rm::abs(promote(l.w) - r.w), rm::max_of(ref_t<T>(1), rm::abs(r.w))), 2)
            << describe(q);
    }
}

TYPED_TEST(Quat, from_axis_angle_normalizes_the_axis_and_a_zero_axis_is_identity_only_at_angle_0) {
    using T = TypeParam;
    const quat<T> a = quat<T>::from_axis_angle({0, 0, 5}, gyro::half_pi<T>);
    EXPECT_LE(max_abs_diff(a, Q<T>(std::sqrt(T(0.5)), 0, 0, std::sqrt(T(0.5)))), tol<T>(1));
    EXPECT_TRUE(same_bits(quat<T>::from_axis_angle({0, 0, 0}, T(0)), quat<T>::identity()));
    EXPECT_TRUE(same_bits(quat<T>::from_axis_angle({0, 0, 0}, T(-0.0)), quat<T>::identity()));
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle({0, 0, 0}, T(1))));
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle({T(-0.0), 0, 0}, gyro::pi<T>)));
    const T inf = std::numeric_limits<T>::infinity();
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle({inf, 0, 0}, T(1))));
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle({1, 0, 0}, inf)));
    // A huge or tiny axis is normalized without overflow.
    const T big = static_cast<T>(huge_scale<T>()), small = static_cast<T>(tiny_scale<T>());
    EXPECT_LE(max_abs_diff(quat<T>::from_axis_angle({big, 0, 0}, T(1)),
                           quat<T>::from_axis_angle({1, 0, 0}, T(1))),
              tol<T>(1));
    EXPECT_LE(max_abs_diff(quat<T>::from_axis_angle({0, small, 0}, T(1)),
                           quat<T>::from_axis_angle({0, 1, 0}, T(1))),
              tol<T>(1));
    // from_axis_angle(axis, θ) equals from_rotation_vector(θ · unit axis).
    for (const auto& v : random_unit_vectors<T>(1000, 36))
        EXPECT_LE(max_abs_diff(quat<T>::from_axis_angle(v, T(2)),
                               quat<T>::from_rotation_vector(T(2) * v)),
                  tol<T>(4));
}

TYPED_TEST(Quat, canonical_picks_w_positive_or_the_first_nonzero_component_positive) {
    using T = TypeParam;
    using gyro::detail::canonical;
    EXPECT_EQ(canonical(Q<T>(-1, 0, 0, 0)), Q<T>(1, 0, 0, 0));
    EXPECT_EQ(canonical(Q<T>(T(0.5), T(-0.5), T(-0.5), T(-0.5))),
              Q<T>(T(0.5), T(-0.5), T(-0.5), T(-0.5)));
    EXPECT_EQ(canonical(Q<T>(0, -1, 0, 0)), Q<T>(0, 1, 0, 0));
    EXPECT_EQ(canonical(Q<T>(0, 0, -1, 0)), Q<T>(0, 0, 1, 0));
    EXPECT_EQ(canonical(Q<T>(0, 0, 0, -1)), Q<T>(0, 0, 0, 1));
    EXPECT_EQ(canonical(Q<T>(0, 0, T(0.6), T(-0.8))), Q<T>(0, 0, T(0.6), T(-0.8)));
    // w = −0 (a fused multiply-add can round a half turn's w to it) comes back as +0, flipped or
    // not: the sign bit of w is clear.
    for (const quat<T> q : {Q<T>(-T(0), 0, T(0.6), T(-0.8)), Q<T>(-T(0), 0, T(-0.6), T(0.8)),
                            Q<T>(-T(0), -1, 0, 0), Q<T>(T(0), 0, 0, -1)}) {
        const quat<T> c = canonical(q);
        EXPECT_FALSE(std::signbit(c.w)) << describe(q);
        EXPECT_TRUE(gyro::same_rotation(c, q)) << describe(q);
    }
}

#ifndef NDEBUG
TYPED_TEST(Quat, angle_between_a_non_unit_quaternion_and_another_fails_the_precondition_check) {
    using T = TypeParam;
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH((void)gyro::angle(Q<T>(2, 0, 0, 0), quat<T>::identity()), "unit quaternions");
    EXPECT_DEATH((void)gyro::same_rotation(quat<T>::identity(), Q<T>(0, 0, 0, 0)),
                 "unit quaternions");
    // NaN passes the check (and gives NaN), drift far beyond rounding still passes.
    EXPECT_TRUE(std::isnan(
        gyro::angle(Q<T>(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0), quat<T>::identity())));
    EXPECT_TRUE(std::isfinite(gyro::angle(Q<T>(T(1.001), 0, 0, 0), quat<T>::identity())));
}
#endif

// ---- accuracy on 10⁴ random inputs + edge cases (10⁵ in quat_property_test) ------------------------
TYPED_TEST(Quat, every_accuracy_check_passes_on_ten_thousand_random_inputs_and_the_edge_cases) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    quat_checks::all_checks<T>(unit_cases);
}

// ---- canonical(q) and loading from arrays --------------------------------------------------------
TYPED_TEST(Quat, canonical_picks_w_positive_and_clears_the_sign_of_a_zero_w) {
    using T = TypeParam;
    const quat<T> q = quat<T>::from_wxyz(T(-0.5), T(0.5), T(-0.5), T(0.5));
    EXPECT_EQ(gyro::canonical(q), -q);
    EXPECT_EQ(gyro::canonical(-q), -q);
    // A half turn: w = ±0, the first non-zero of x, y, z made positive, w = +0 (sign bit clear).
    const quat<T> h = gyro::canonical(quat<T>::from_wxyz(T(-0.0), T(0), T(-1), T(0)));
    EXPECT_EQ(h, quat<T>::from_wxyz(0, 0, 1, 0));
    EXPECT_FALSE(std::signbit(h.w));
    const quat<T> h2 = gyro::canonical(quat<T>::from_wxyz(T(-0.0), T(0.6), T(0), T(0.8)));
    EXPECT_FALSE(std::signbit(h2.w));
    EXPECT_EQ(h2.x, T(0.6));
    EXPECT_EQ(gyro::canonical(quat<T>::identity()), quat<T>::identity());
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_TRUE(std::isnan(gyro::canonical(quat<T>::from_wxyz(nan, 1, 0, 0)).w));
}

TYPED_TEST(Quat, from_xyzw_and_from_wxyz_load_raw_arrays_in_the_order_of_their_name) {
    using T = TypeParam;
    const T p[4] = {T(1), T(2), T(3), T(4)};
    EXPECT_EQ(quat<T>::from_xyzw(p), quat<T>::from_xyzw(1, 2, 3, 4));
    EXPECT_EQ(quat<T>::from_wxyz(p), quat<T>::from_wxyz(1, 2, 3, 4));
    const quat<T> q = quat<T>::from_wxyz(T(0.5), T(-0.5), T(0.5), T(0.5));
    EXPECT_EQ(quat<T>::from_xyzw(&q.x), q); // the memory order is x, y, z, w
}

} // namespace
