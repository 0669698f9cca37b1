// Edge cases of quat.hpp: what each public function returns for the zero quaternion, NaN, ±∞,
// denormal and huge components, non-unit input, q versus −q, half turns, and matrices that are not
// rotations — one test per row of docs/edge_cases.md, checking exactly the documented answer.
#include <gyro/quat.hpp>

#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <type_traits>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeQuat : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeQuat, Scalars, );

// ---- named constructors ---------------------------------------------------------------------------
TYPED_TEST(EdgeQuat, from_axis_angle_at_angle_zero_is_exactly_the_identity_for_every_finite_axis) {
    using T = TypeParam;
    const T m = max_v<T>(), d = denorm_v<T>();
    for (const vec3<T> axis : {vec3<T>{}, vec3<T>{1, 2, 3}, vec3<T>{d, 0, 0}, vec3<T>{m, m, -m}})
        for (const T zero : {T(0), -T(0)})
            EXPECT_TRUE(same_bits(quat<T>::from_axis_angle(axis, zero), quat<T>::identity()))
                << axis.x;
}
TYPED_TEST(EdgeQuat, from_axis_angle_of_a_zero_axis_with_a_nonzero_angle_is_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle(vec3<T>{}, T(1))));
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle(vec3<T>{-T(0), 0, 0}, -pi<T>)));
}
TYPED_TEST(EdgeQuat, from_axis_angle_of_a_nan_or_infinite_axis_or_angle_is_all_nan) {
    using T = TypeParam;
    const T n = nan_v<T>(), i = inf_v<T>();
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle(vec3<T>{n, 0, 1}, T(0)))); // at angle 0 too
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle(vec3<T>{0, i, 0}, T(0))));
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle(vec3<T>{0, 0, 1}, n)));
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle(vec3<T>{0, 0, 1}, i)));
    EXPECT_TRUE(all_nan(quat<T>::from_axis_angle(vec3<T>{}, n)));
}
TYPED_TEST(EdgeQuat, from_axis_angle_of_a_denormal_or_huge_axis_turns_about_its_direction) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    const quat<T> about_x = quat<T>::from_axis_angle(vec3<T>{1, 0, 0}, T(1));
    EXPECT_LE(max_diff(quat<T>::from_axis_angle(vec3<T>{d, 0, 0}, T(1)), about_x), tol<T>(1));
    EXPECT_LE(max_diff(quat<T>::from_axis_angle(vec3<T>{m, 0, 0}, T(1)), about_x), tol<T>(1));
    const quat<T> diagonal = quat<T>::from_axis_angle(vec3<T>{1, 1, 0}, T(1));
    EXPECT_LE(max_diff(quat<T>::from_axis_angle(vec3<T>{d, d, 0}, T(1)), diagonal), tol<T>(2));
    EXPECT_LE(max_diff(quat<T>::from_axis_angle(vec3<T>{m, m, 0}, T(1)), diagonal), tol<T>(2));
}
TYPED_TEST(EdgeQuat, from_axis_angle_beyond_pi_keeps_the_sign_of_the_half_angle_cosine) {
    using T = TypeParam;
    const quat<T> q = quat<T>::from_axis_angle(vec3<T>{0, 0, 1}, T(3) * half_pi<T>);
    EXPECT_LT(q.w, T(0)); // (cos 3π/4, sin 3π/4 ẑ): not canonicalized (to_quat(axis_angle) is)
    EXPECT_LE(unit_error(quat<T>::from_axis_angle(vec3<T>{1, 2, 3}, T(1e8))), tol<T>(2));
}
TYPED_TEST(EdgeQuat, from_rotation_vector_of_zero_is_exactly_the_identity) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(quat<T>::from_rotation_vector(vec3<T>{}), quat<T>::identity()));
    const quat<T> m0 = quat<T>::from_rotation_vector(vec3<T>{-T(0), -T(0), -T(0)});
    EXPECT_EQ(m0, quat<T>::identity()); // components ±0: the sign of a zero input is kept
}
TYPED_TEST(EdgeQuat, from_rotation_vector_of_a_denormal_vector_is_exact) {
    using T = TypeParam;
    const T d = denorm_v<T>();
    EXPECT_TRUE(
        same_bits(quat<T>::from_rotation_vector(vec3<T>{2 * d, 0, -4 * d}), Q<T>(1, d, 0, -2 * d)));
}
TYPED_TEST(EdgeQuat, from_rotation_vector_of_nan_or_infinity_is_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(quat<T>::from_rotation_vector(vec3<T>{nan_v<T>(), 0, 0})));
    EXPECT_TRUE(all_nan(quat<T>::from_rotation_vector(vec3<T>{0, -inf_v<T>(), 0})));
}
TYPED_TEST(EdgeQuat,
           from_rotation_vector_whose_angle_overflows_is_all_nan_and_huge_angles_are_unit) {
    using T = TypeParam;
    const T m = max_v<T>();
    EXPECT_TRUE(all_nan(quat<T>::from_rotation_vector(vec3<T>{m, m, 0}))); // ‖v‖ > max
    EXPECT_LE(unit_error(quat<T>::from_rotation_vector(vec3<T>{m, 0, 0})), tol<T>(2));
    EXPECT_LE(unit_error(quat<T>::from_rotation_vector(vec3<T>{T(1e8), T(-3), 0})), tol<T>(2));
}

// ---- norm, normalize, inverse ---------------------------------------------------------------------
TYPED_TEST(EdgeQuat, normalize_of_zero_nan_or_infinity_is_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(normalize(Q<T>(0, 0, 0, 0))));
    EXPECT_TRUE(all_nan(normalize(Q<T>(-T(0), 0, -T(0), 0))));
    EXPECT_TRUE(all_nan(normalize(Q<T>(1, nan_v<T>(), 0, 0))));
    EXPECT_TRUE(all_nan(normalize(Q<T>(0, 0, inf_v<T>(), 0))));
}
TYPED_TEST(EdgeQuat, normalize_of_denormal_and_huge_quaternions_is_unit) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    EXPECT_TRUE(same_bits(normalize(Q<T>(d, -d, d, d)), Q<T>(T(0.5), T(-0.5), T(0.5), T(0.5))));
    EXPECT_TRUE(same_bits(normalize(Q<T>(0, 0, 0, -d)), Q<T>(0, 0, 0, -1)));
    EXPECT_TRUE(same_bits(normalize(Q<T>(m, m, -m, m)), Q<T>(T(0.5), T(0.5), T(-0.5), T(0.5))));
}
TYPED_TEST(EdgeQuat, try_normalize_refuses_zero_nan_and_infinity_and_accepts_denormal_and_huge) {
    using T = TypeParam;
    EXPECT_FALSE(try_normalize(Q<T>(0, 0, 0, 0)).has_value());
    EXPECT_FALSE(try_normalize(Q<T>(nan_v<T>(), 0, 0, 0)).has_value());
    EXPECT_FALSE(try_normalize(Q<T>(0, -inf_v<T>(), 0, 0)).has_value());
    EXPECT_TRUE(try_normalize(Q<T>(0, denorm_v<T>(), 0, 0)).has_value());
    EXPECT_TRUE(try_normalize(Q<T>(max_v<T>(), max_v<T>(), 0, 0)).has_value());
}
TYPED_TEST(EdgeQuat, norm_is_exact_at_denormal_and_huge_scales_nan_beats_infinity) {
    using T = TypeParam;
    const T d = denorm_v<T>(), a = pow2<T>(lim<T>::max_exponent - 3);
    EXPECT_TRUE(same_scalar(norm(Q<T>(0, 0, 0, 0)), T(0)));
    EXPECT_EQ(norm(Q<T>(d, d, d, d)), 2 * d);
    EXPECT_EQ(norm(Q<T>(a, a, a, a)), 2 * a);
    EXPECT_EQ(norm(Q<T>(max_v<T>(), max_v<T>(), 0, 0)), inf_v<T>()); // the true norm overflows
    EXPECT_TRUE(std::isnan(norm(Q<T>(inf_v<T>(), 0, nan_v<T>(), 0))));
    EXPECT_EQ(norm(Q<T>(0, -inf_v<T>(), 0, 1)), inf_v<T>());
}
TYPED_TEST(EdgeQuat, inverse_of_zero_is_all_nan_and_of_tiny_or_huge_quaternions_is_in_range) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(inverse(Q<T>(0, 0, 0, 0))));
    EXPECT_TRUE(all_nan(inverse(Q<T>(nan_v<T>(), 1, 0, 0))));
    const T a = pow2<T>(lim<T>::max_exponent - 2), t = pow2<T>(lim<T>::min_exponent - 8);
    EXPECT_TRUE(same_bits(inverse(Q<T>(a, 0, 0, 0)), Q<T>(T(1) / a, -T(0), -T(0), -T(0))));
    EXPECT_TRUE(same_bits(inverse(Q<T>(0, t, 0, 0)), Q<T>(0, -(T(1) / t), -T(0), -T(0))));
    EXPECT_EQ(inverse(Q<T>(denorm_v<T>(), 0, 0, 0)).w, inf_v<T>()); // 1/denorm_min > max
}
TYPED_TEST(EdgeQuat, conjugate_and_the_product_follow_ieee_and_the_identity_is_neutral_exactly) {
    using T = TypeParam;
    const quat<T> q = Q<T>(T(0.5), T(-0.5), T(0.5), T(-0.5));
    EXPECT_TRUE(same_bits(quat<T>::identity() * q, q));
    EXPECT_TRUE(same_bits(q * quat<T>::identity(), q));
    // With zero components only `==` holds: w = 1·(−0) − 0·x − ... is +0 for x < 0.
    const quat<T> z = Q<T>(-T(0), T(-0.6), T(0), T(0.8));
    EXPECT_TRUE(quat<T>::identity() * z == z);
    EXPECT_FALSE(same_bits(quat<T>::identity() * z, z));
    EXPECT_TRUE(all_nan(q * Q<T>(nan_v<T>(), 0, 0, 0)));
    EXPECT_TRUE(std::isnan(conjugate(Q<T>(nan_v<T>(), 0, 0, 0)).w));
    EXPECT_FALSE(q == -q); // exact equality; same_rotation(q, −q) is true
}

// ---- angles ---------------------------------------------------------------------------------------
TYPED_TEST(EdgeQuat, angle_of_the_zero_quaternion_is_zero_and_of_nan_is_nan) {
    using T = TypeParam;
    EXPECT_TRUE(same_scalar(angle(Q<T>(0, 0, 0, 0)), T(0)));
    EXPECT_TRUE(std::isnan(angle(Q<T>(nan_v<T>(), 0, 0, 0))));
    EXPECT_TRUE(std::isnan(angle(Q<T>(1, 0, nan_v<T>(), 0))));
}
TYPED_TEST(EdgeQuat, angle_of_an_infinite_quaternion_is_the_angle_of_its_direction) {
    using T = TypeParam;
    EXPECT_TRUE(same_scalar(angle(Q<T>(inf_v<T>(), 0, 0, 0)), T(0)));
    EXPECT_EQ(angle(Q<T>(0, inf_v<T>(), 0, 0)), pi<T>);
    EXPECT_EQ(angle(Q<T>(inf_v<T>(), inf_v<T>(), 0, 0)), half_pi<T>);
}
TYPED_TEST(EdgeQuat, angle_of_q_and_minus_q_agree_and_of_a_non_unit_q_is_that_of_its_direction) {
    using T = TypeParam;
    const quat<T> q = quat<T>::from_axis_angle(vec3<T>{1, 2, 3}, T(2.5));
    EXPECT_TRUE(same_scalar(angle(q), angle(-q)));
    EXPECT_TRUE(same_scalar(angle(T(1e30) * q), angle(q)) ||
                std::fabs(angle(T(1e30) * q) - angle(q)) <= tol<T>(2));
    const T d = denorm_v<T>();
    EXPECT_EQ(angle(Q<T>(d, d, 0, 0)), half_pi<T>);
}
TYPED_TEST(EdgeQuat, angle_between_q_and_minus_q_is_exactly_zero_and_nan_gives_nan) {
    using T = TypeParam;
    const quat<T> q = normalize(Q<T>(1, 2, 3, 4));
    EXPECT_TRUE(same_scalar(angle(q, -q), T(0)));
    EXPECT_TRUE(same_scalar(angle(q, q), T(0)));
    EXPECT_TRUE(std::isnan(angle(q, Q<T>(nan_v<T>(), 0, 0, 0))));
    EXPECT_TRUE(same_rotation(q, -q, T(0)));
    EXPECT_FALSE(same_rotation(q, Q<T>(nan_v<T>(), 0, 0, 0)));
    EXPECT_EQ(angle(quat<T>::identity(), Q<T>(0, 1, 0, 0)), pi<T>);
}

// ---- exp, log, pow --------------------------------------------------------------------------------
TYPED_TEST(EdgeQuat, exp_of_zero_is_exactly_the_identity_and_of_nan_is_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(exp(Q<T>(0, 0, 0, 0)), quat<T>::identity()));
    EXPECT_TRUE(all_nan(exp(Q<T>(nan_v<T>(), 0, 0, 0))));
    EXPECT_TRUE(all_nan(exp(Q<T>(0, 0, nan_v<T>(), 0))));
    EXPECT_TRUE(all_nan(exp(Q<T>(0, inf_v<T>(), 0, 0)))); // cos ∞
}
TYPED_TEST(EdgeQuat, exp_of_minus_infinity_is_the_zero_quaternion_and_overflow_gives_infinity) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(exp(Q<T>(-inf_v<T>(), 0, 0, 0)), Q<T>(0, 0, 0, 0)));
    EXPECT_TRUE(same_bits(exp(Q<T>(-inf_v<T>(), 1, 0, 0)), Q<T>(0, 0, 0, 0)));
    // A negative vector part (or cos‖u‖ < 0) gives signed zeros: `==` 0, not bit for bit.
    EXPECT_TRUE(exp(Q<T>(-inf_v<T>(), -1, 0, -3)) == Q<T>(0, 0, 0, 0));
    EXPECT_TRUE(exp(Q<T>(-inf_v<T>(), 0, -2, 0)) == Q<T>(0, 0, 0, 0));
    // e^w overflows: w = +∞, and ∞·0 = NaN in the vector part (no finite answer exists).
    const quat<T> big = exp(Q<T>(inf_v<T>(), 0, 0, 0));
    EXPECT_EQ(big.w, inf_v<T>());
    EXPECT_TRUE(all_nan(big.vec()));
    EXPECT_EQ(exp(Q<T>(T(1e5), 0, 0, 0)).w, inf_v<T>());
}
TYPED_TEST(EdgeQuat, log_of_zero_is_minus_infinity_and_of_negative_reals_turns_about_x) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(log(Q<T>(0, 0, 0, 0)), Q<T>(-inf_v<T>(), 0, 0, 0)));
    EXPECT_TRUE(same_bits(log(Q<T>(-T(0), 0, 0, 0)), Q<T>(-inf_v<T>(), pi<T>, 0, 0)));
    EXPECT_TRUE(same_bits(log(Q<T>(-1, 0, 0, 0)), Q<T>(0, pi<T>, 0, 0)));
    EXPECT_TRUE(same_bits(log(quat<T>::identity()), Q<T>(0, 0, 0, 0)));
}
TYPED_TEST(EdgeQuat, log_of_nan_is_nan_of_infinity_is_infinite_and_of_denormals_is_finite) {
    using T = TypeParam;
    const quat<T> ln = log(Q<T>(nan_v<T>(), 0, 0, 0)); // a "real" NaN: ln‖q‖ and the angle NaN
    EXPECT_TRUE(std::isnan(ln.w) && std::isnan(ln.x));
    EXPECT_TRUE(all_nan(log(Q<T>(1, nan_v<T>(), 0, 0))));
    EXPECT_EQ(log(Q<T>(inf_v<T>(), 0, 0, 0)).w, inf_v<T>());
    const quat<T> l = log(Q<T>(denorm_v<T>(), 0, 0, 0));
    EXPECT_LE(std::fabs(l.w - std::log(denorm_v<T>())), tol<T>(2) * std::fabs(l.w));
    EXPECT_TRUE(same_bits(l.vec(), vec3<T>{}));
}
TYPED_TEST(EdgeQuat, pow_zero_is_exactly_the_identity_for_every_non_nan_q) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    for (const quat<T> q : {Q<T>(0, 0, 0, 0), Q<T>(-1, 0, 0, 0), Q<T>(T(0.5), 1, 2, 3),
                            Q<T>(d, 0, d, 0), Q<T>(m, m, 0, 0), Q<T>(0, -1, 0, 0)})
        EXPECT_EQ(pow(q, T(0)), quat<T>::identity()) << q.w << " " << q.x; // a zero may be −0
    EXPECT_TRUE(any_nan(pow(Q<T>(nan_v<T>(), 0, 0, 0), T(0))));
    EXPECT_TRUE(all_nan(pow(Q<T>(T(0.6), T(0.8), 0, 0), nan_v<T>())));
}
TYPED_TEST(EdgeQuat, pow_of_a_negative_real_turns_about_x_and_pow_of_zero_is_zero_or_infinite) {
    using T = TypeParam;
    const quat<T> r = pow(Q<T>(-1, 0, 0, 0), T(0.5)); // (cos π/2, sin π/2, 0, 0)
    EXPECT_LE(std::fabs(r.w), tol<T>(1));
    EXPECT_EQ(r.x, T(1));
    EXPECT_TRUE(same_bits(r.vec(), vec3<T>{1, 0, 0}));
    EXPECT_TRUE(same_bits(pow(Q<T>(0, 0, 0, 0), T(2)), Q<T>(0, 0, 0, 0)));
    const quat<T> p = pow(Q<T>(0, 0, 0, 0), T(-1));
    EXPECT_EQ(p.w, inf_v<T>());
}

// ---- rotation vector ------------------------------------------------------------------------------
TYPED_TEST(EdgeQuat, to_rotation_vector_of_the_identity_is_exactly_zero) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(to_rotation_vector(quat<T>::identity()), vec3<T>{}));
    EXPECT_TRUE(same_bits(to_rotation_vector(-quat<T>::identity()), vec3<T>{}));
    EXPECT_TRUE(same_bits(to_rotation_vector(Q<T>(T(7), 0, 0, 0)), vec3<T>{}));
}
TYPED_TEST(EdgeQuat, to_rotation_vector_of_zero_nan_or_infinity_is_all_nan) {
    using T = TypeParam;
    const T n = nan_v<T>(), i = inf_v<T>();
    for (const quat<T> q :
         {Q<T>(0, 0, 0, 0), Q<T>(-T(0), 0, 0, 0), Q<T>(n, 0, 0, 0), Q<T>(i, 0, 0, 0),
          Q<T>(-i, 0, 0, 0), Q<T>(1, n, 0, 0), Q<T>(1, 0, 0, i), Q<T>(i, i, 0, 0)})
        EXPECT_TRUE(all_nan(to_rotation_vector(q))) << q.w << " " << q.x << " " << q.z;
}
TYPED_TEST(EdgeQuat, to_rotation_vector_of_q_and_minus_q_agree_and_half_turns_are_canonical) {
    using T = TypeParam;
    const quat<T> q = normalize(Q<T>(-1, 2, -3, 4));
    EXPECT_TRUE(same_bits(to_rotation_vector(q), to_rotation_vector(-q)));
    // w = ±0: the axis whose first non-zero component is positive.
    const T s = std::sqrt(T(0.5));
    for (const T w : {T(0), -T(0)}) {
        const vec3<T> v = to_rotation_vector(Q<T>(w, -s, s, 0));
        EXPECT_GT(v.x, T(0)) << w;
        EXPECT_LE(max_diff(v, vec3<T>{pi<T> * s, -(pi<T> * s), 0}), tol<T>(2)) << w;
        EXPECT_EQ(to_rotation_vector(Q<T>(w, 0, -1, 0)), (vec3<T>{0, pi<T>, 0}));
    }
    // w = −1e-20: the same rotation as w = +1e-20 about the opposite axis; angle π − 2e-20 ≈ π.
    const vec3<T> n = to_rotation_vector(Q<T>(T(-1e-20), 1, 0, 0));
    EXPECT_LT(n.x, T(0));
    EXPECT_LE(std::fabs(n.x + pi<T>), tol<T>(4));
}
TYPED_TEST(EdgeQuat,
           to_rotation_vector_of_denormal_and_huge_quaternions_is_that_of_their_direction) {
    using T = TypeParam;
    const T d = denorm_v<T>(), m = max_v<T>();
    const vec3<T> quarter{half_pi<T>, 0, 0}; // (1, 1, 0, 0)/√2: a quarter turn about x
    EXPECT_LE(max_diff(to_rotation_vector(Q<T>(d, d, 0, 0)), quarter), tol<T>(2));
    EXPECT_LE(max_diff(to_rotation_vector(Q<T>(m, m, 0, 0)), quarter), tol<T>(2));
}

// ---- quaternion ↔ matrix --------------------------------------------------------------------------
TYPED_TEST(EdgeQuat, to_matrix_of_nan_in_any_component_is_all_nan) {
    using T = TypeParam;
    for (int i = 0; i < 4; ++i) {
        T c[4] = {0, 0, 0, 0};
        c[i] = nan_v<T>();
        EXPECT_TRUE(all_nan(to_matrix(Q<T>(c[0], c[1], c[2], c[3])))) << i;
    }
}
TYPED_TEST(EdgeQuat, to_matrix_of_zero_is_the_zero_matrix_and_of_a_non_unit_q_is_scaled) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(to_matrix(Q<T>(0, 0, 0, 0)), mat3<T>::zero()));
    EXPECT_TRUE(same_bits(to_matrix(Q<T>(2, 0, 0, 0)), diag(T(4), T(4), T(4))));
    EXPECT_FALSE(is_rotation(to_matrix(Q<T>(0, 0, 0, 0))));
}
TYPED_TEST(EdgeQuat, rotate_by_nan_or_of_nan_is_all_nan_and_by_zero_is_zero) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(rotate(Q<T>(1, 0, nan_v<T>(), 0), vec3<T>{1, 2, 3})));
    EXPECT_TRUE(all_nan(rotate(quat<T>::identity(), vec3<T>{0, nan_v<T>(), 0})));
    EXPECT_TRUE(same_bits(rotate(Q<T>(0, 0, 0, 0), vec3<T>{1, 2, 3}), vec3<T>{}));
    EXPECT_TRUE(same_bits(rotate(quat<T>::identity(), vec3<T>{1, -2, 3}), vec3<T>{1, -2, 3}));
    // A zero component: `==` only (1·(−0) + 0·(−2) + 0·3 is +0).
    EXPECT_TRUE(rotate(quat<T>::identity(), vec3<T>{-T(0), -2, 3}) == (vec3<T>{-T(0), -2, 3}));
}
TYPED_TEST(EdgeQuat, to_quat_of_nan_in_any_entry_is_all_nan) {
    using T = TypeParam;
    for (int i = 0; i < 9; ++i) {
        mat3<T> m = mat3<T>::identity();
        m.e[i] = nan_v<T>();
        EXPECT_TRUE(all_nan(to_quat(m))) << i;
    }
}
TYPED_TEST(EdgeQuat, to_quat_of_half_turns_about_the_axes_is_exact) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(to_quat(diag(T(1), T(-1), T(-1))), Q<T>(0, 1, 0, 0)));
    EXPECT_TRUE(same_bits(to_quat(diag(T(-1), T(1), T(-1))), Q<T>(0, 0, 1, 0)));
    EXPECT_TRUE(same_bits(to_quat(diag(T(-1), T(-1), T(1))), Q<T>(0, 0, 0, 1)));
    EXPECT_TRUE(same_bits(to_quat(mat3<T>::identity()), quat<T>::identity()));
}
TYPED_TEST(EdgeQuat, to_quat_of_a_scaled_rotation_is_unit_but_not_its_rotation_until_it_overflows) {
    using T = TypeParam;
    // Shepperd's 1 + trace is not scale-invariant: k·R (k ≠ 1) violates the precondition and gives
    // a unit quaternion that is not R's. nearest_rotation() first gives R's to a few ε.
    const quat<T> q = normalize(Q<T>(1, -2, 3, 4));
    const quat<T> raw = to_quat(T(3) * to_matrix(q));
    EXPECT_LE(unit_error(raw), tol<T>(2));
    EXPECT_GT(angle(raw, q), T(0.01));
    EXPECT_LE(max_diff(to_quat(nearest_rotation(T(3) * to_matrix(q))), q), tol<T>(8));
    EXPECT_TRUE(same_bits(to_quat(diag(T(2), T(2), T(2))), quat<T>::identity()));
    // 1 + trace overflows the working precision: NaN (float works in double, where it does not).
    if (!std::is_same_v<T, float>) {
        EXPECT_TRUE(all_nan(to_quat(diag(max_v<T>(), max_v<T>(), max_v<T>()))));
        // Only ‖q‖² overflows (an off-diagonal entry of 1e200; det = 1): normalize()'s exact
        // rescaling, a finite unit quaternion — the rotation about z that the skew part points to.
        mat3<T> m = mat3<T>::identity();
        m(0, 1) = static_cast<T>(1e200L);
        const quat<T> u = to_quat(m);
        EXPECT_TRUE(all_finite(u));
        EXPECT_LE(unit_error(u), tol<T>(2));
        EXPECT_FALSE(std::signbit(u.w));
    }
}
TYPED_TEST(EdgeQuat, to_quat_of_a_singular_or_reflecting_matrix_fails_the_precondition_check) {
    using T = TypeParam;
#if defined(NDEBUG)
    // Release: the normalized Shepperd estimate (a rotation, but not of this matrix: the
    // precondition was violated). Use try_nearest_rotation() to reject such matrices.
    EXPECT_TRUE(same_bits(to_quat(mat3<T>::zero()), quat<T>::identity()));
    EXPECT_TRUE(same_bits(to_quat(diag(T(-1), T(-1), T(-1))), Q<T>(0, 1, 0, 0)));
#else
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH((void)to_quat(mat3<T>::zero()), "rotation matrix");
    EXPECT_DEATH((void)to_quat(diag(T(-1), T(-1), T(-1))), "rotation matrix");
    EXPECT_DEATH((void)to_quat(diag(T(1), T(1), T(-1))), "rotation matrix");
#endif
}

// ---- canonical(q) and raw loads -------------------------------------------------------------------
TYPED_TEST(EdgeQuat, canonical_of_a_half_turn_has_w_plus_zero_and_nan_is_left_as_it_is) {
    using T = TypeParam;
    // w = −0 with the first non-zero of x, y, z negative: flipped, and w's sign bit cleared.
    EXPECT_TRUE(same_bits(canonical(Q<T>(-T(0), 0, 0, -1)), Q<T>(0, -T(0), -T(0), 1)));
    EXPECT_TRUE(same_bits(canonical(Q<T>(-T(0), 0, 1, 0)), Q<T>(0, 0, 1, 0)));
    EXPECT_TRUE(same_bits(canonical(Q<T>(-T(0), 0, 0, 0)), Q<T>(0, 0, 0, 0))); // zero: +0 w
    const quat<T> n = canonical(Q<T>(nan_v<T>(), -1, 0, 0));
    EXPECT_TRUE(std::isnan(n.w)); // NaN w: not flipped
    EXPECT_EQ(n.x, T(-1));
    EXPECT_TRUE(std::isnan(canonical(Q<T>(T(0), nan_v<T>(), 1, 0)).x));
    const T raw[4] = {-T(0), inf_v<T>(), nan_v<T>(), T(1)};
    EXPECT_TRUE(same_bits(quat<T>::from_xyzw(raw), Q<T>(1, -T(0), inf_v<T>(), nan_v<T>())));
    EXPECT_TRUE(same_bits(quat<T>::from_wxyz(raw), Q<T>(-T(0), inf_v<T>(), nan_v<T>(), 1)));
}

} // namespace
