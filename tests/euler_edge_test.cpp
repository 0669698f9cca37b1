// Edge cases of euler.hpp in all 24 conventions: zero, NaN and ±∞ angles, huge angles, the zero
// quaternion, q versus −q, exact gimbal lock and its neighbourhood, half turns, tiny and huge
// quaternions, non-rotation matrices, invalid convention values and names — one test per row of
// docs/edge_cases.md, checking exactly the documented answer.
#include <gyro/euler.hpp>

#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string_view>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeEuler : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeEuler, Scalars, );

template <class T> euler_angles<T> E(T a, T b, T c) { return {a, b, c}; }
template <class T> bool is_zero_exactly(euler_angles<T> e) { return same_bits(e, E<T>(0, 0, 0)); }

TYPED_TEST(EdgeEuler, zero_angles_give_exactly_the_identity_in_every_convention) {
    using T = TypeParam;
    for (const euler_convention c : all_euler_conventions) {
        EXPECT_TRUE(same_bits(to_quat(E<T>(0, 0, 0), c), quat<T>::identity())) << name(c);
        EXPECT_TRUE(same_bits(to_matrix(E<T>(0, 0, 0), c), mat3<T>::identity())) << name(c);
    }
    EXPECT_TRUE(same_bits(to_quat<euler_convention::yaw_pitch_roll>(E<T>(-T(0), -T(0), -T(0))),
                          quat<T>::identity()));
}
TYPED_TEST(EdgeEuler, nan_or_infinite_angles_give_nan_in_every_convention) {
    using T = TypeParam;
    for (const euler_convention c : all_euler_conventions)
        for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()})
            for (int i = 0; i < 3; ++i) {
                T a[3] = {T(0.1), T(0.2), T(0.3)};
                a[i] = bad;
                const euler_angles<T> e = E<T>(a[0], a[1], a[2]);
                EXPECT_TRUE(all_nan(to_quat(e, c))) << name(c) << " " << i;
                EXPECT_TRUE(any_nan(to_matrix(e, c))) << name(c) << " " << i;
            }
}
TYPED_TEST(EdgeEuler, huge_angles_give_unit_quaternions_and_orthonormal_matrices) {
    using T = TypeParam;
    for (const euler_convention c : all_euler_conventions) {
        const euler_angles<T> e = E<T>(T(1e8), T(-3e7), max_v<T>());
        EXPECT_LE(unit_error(to_quat(e, c)), tol<T>(2)) << name(c);
        EXPECT_LE(orthonormality_error(to_matrix(e, c)), tol<T>(4)) << name(c);
    }
}
TYPED_TEST(EdgeEuler, to_euler_of_the_identity_is_exactly_zero_in_every_convention) {
    using T = TypeParam;
    for (const euler_convention c : all_euler_conventions) {
        EXPECT_TRUE(is_zero_exactly(to_euler(quat<T>::identity(), c))) << name(c);
        EXPECT_TRUE(is_zero_exactly(to_euler(-quat<T>::identity(), c))) << name(c);
        EXPECT_TRUE(is_zero_exactly(to_euler(mat3<T>::identity(), c))) << name(c);
    }
}
TYPED_TEST(EdgeEuler, to_euler_of_zero_nan_or_infinity_is_all_nan_in_every_convention) {
    using T = TypeParam;
    for (const euler_convention c : all_euler_conventions) {
        for (const quat<T> q :
             {Q<T>(0, 0, 0, 0), Q<T>(nan_v<T>(), 0, 0, 0), Q<T>(T(0.5), T(0.5), inf_v<T>(), T(0.5)),
              Q<T>(0, 0, 0, -inf_v<T>())})
            EXPECT_TRUE(all_nan(to_euler(q, c))) << name(c);
        mat3<T> m = mat3<T>::identity();
        m(1, 2) = nan_v<T>();
        EXPECT_TRUE(all_nan(to_euler(m, c))) << name(c);
        m(1, 2) = inf_v<T>();
        EXPECT_TRUE(all_nan(to_euler(m, c))) << name(c);
    }
}
TYPED_TEST(EdgeEuler, to_euler_of_q_and_minus_q_is_bit_identical_in_every_convention) {
    using T = TypeParam;
    const T s = std::sqrt(T(0.5));
    for (const euler_convention c : all_euler_conventions)
        for (const quat<T> q : {normalize(Q<T>(1, -2, 3, -4)), Q<T>(s, 0, s, 0), Q<T>(0, 0, 0, 1),
                                Q<T>(T(1e-20), 1, 0, 0)})
            EXPECT_TRUE(same_bits(to_euler(q, c), to_euler(-q, c))) << name(c);
}
TYPED_TEST(EdgeEuler,
           exact_gimbal_lock_sets_the_third_angle_to_zero_and_the_middle_to_the_singular_value) {
    using T = TypeParam;
    const T s = std::sqrt(T(0.5));
    // Pitch +90° (about y) in yaw-pitch-roll: a quaternion whose lost half-angle pair is exactly 0.
    const euler_angles<T> e = to_euler<euler_convention::yaw_pitch_roll>(Q<T>(s, 0, s, 0));
    EXPECT_TRUE(same_bits(e, E<T>(0, half_pi<T>, 0)));
    EXPECT_EQ(gimbal_lock_distance<euler_convention::yaw_pitch_roll>(Q<T>(s, 0, s, 0)), T(0));
    // Exact matrix entries: rotation_z(30°)·rotation_y(90°) locks every z-y-x reading.
    const mat3<T> m = rotation_z_degrees(T(30)) * rotation_y_degrees(T(90));
    const euler_angles<T> f = to_euler<euler_convention::intrinsic_zyx>(m);
    EXPECT_EQ(f.second, half_pi<T>);
    EXPECT_TRUE(same_scalar(f.third, T(0)));
    EXPECT_LE(std::fabs(f.first - pi<T> / T(6)), tol<T>(2));
    // Proper Euler at the identity: middle angle 0 is the singular value.
    EXPECT_EQ(gimbal_lock_distance<euler_convention::intrinsic_zxz>(quat<T>::identity()), T(0));
}
TYPED_TEST(EdgeEuler, near_gimbal_lock_the_angles_still_reproduce_the_rotation) {
    using T = TypeParam;
    for (const euler_convention c : all_euler_conventions) {
        const T sing = is_tait_bryan(c) ? half_pi<T> : T(0);
        for (const T away : {T(1e-15), T(1e-9), T(1e-5)}) {
            const euler_angles<T> e = E<T>(T(0.7), sing - away, T(-1.9));
            if (!is_tait_bryan(c) && e.second < T(0)) continue;
            const quat<T> q = to_quat(e, c);
            const quat<T> back = to_quat(to_euler(q, c), c);
            EXPECT_LE(angle(q, back), tol<T>(8)) << name(c) << " " << away;
        }
    }
}
TYPED_TEST(EdgeEuler, half_turns_give_plus_pi_never_minus_pi) {
    using T = TypeParam;
    const euler_angles<T> z = to_euler<euler_convention::intrinsic_zyx>(Q<T>(0, 0, 0, 1));
    EXPECT_TRUE(same_bits(z, E<T>(pi<T>, 0, 0)));
    const euler_angles<T> x = to_euler<euler_convention::intrinsic_zyx>(Q<T>(0, -1, 0, 0));
    EXPECT_EQ(x.third, pi<T>);
    EXPECT_TRUE(same_bits(to_euler<euler_convention::extrinsic_xyz>(diag(T(-1), T(-1), T(1))),
                          E<T>(0, 0, pi<T>)));
}
TYPED_TEST(EdgeEuler, to_euler_of_a_tiny_or_huge_quaternion_is_that_of_its_direction) {
    using T = TypeParam;
    const quat<T> q = normalize(Q<T>(1, -2, 3, -4));
    const T d = denorm_v<T>(), m = max_v<T>();
    for (const euler_convention c : all_euler_conventions) {
        const euler_angles<T> ref = to_euler(q, c);
        EXPECT_LE(max_diff(to_euler(Q<T>(d, -2 * d, 3 * d, -4 * d), c), ref), tol<T>(64))
            << name(c);
        EXPECT_LE(max_diff(to_euler(Q<T>(m, -m, m, -m), c),
                           to_euler(Q<T>(T(0.5), T(-0.5), T(0.5), T(-0.5)), c)),
                  tol<T>(2))
            << name(c);
        EXPECT_LE(max_diff(to_euler(T(1e3) * q, c), ref), tol<T>(2)) << name(c);
    }
}
TYPED_TEST(EdgeEuler, to_euler_of_a_singular_or_reflecting_matrix_fails_the_precondition_check) {
    using T = TypeParam;
#if defined(NDEBUG)
    // Release: the angles read off the entries; the zero matrix reads as the identity.
    EXPECT_TRUE(is_zero_exactly(to_euler<euler_convention::intrinsic_zyx>(mat3<T>::zero())));
#else
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH((void)to_euler<euler_convention::intrinsic_zyx>(mat3<T>::zero()),
                 "rotation matrix");
    EXPECT_DEATH((void)to_euler(diag(T(1), T(1), T(-1)), euler_convention::extrinsic_zxz),
                 "rotation matrix");
    EXPECT_DEATH((void)gimbal_lock_distance<euler_convention::intrinsic_xyz>(mat3<T>::zero()),
                 "rotation matrix");
#endif
}
TYPED_TEST(EdgeEuler,
           gimbal_lock_distance_is_nan_for_zero_or_nan_and_a_right_angle_at_the_identity) {
    using T = TypeParam;
    for (const euler_convention c : all_euler_conventions) {
        EXPECT_TRUE(std::isnan(gimbal_lock_distance(Q<T>(0, 0, 0, 0), c))) << name(c);
        EXPECT_TRUE(std::isnan(gimbal_lock_distance(Q<T>(1, nan_v<T>(), 0, 0), c))) << name(c);
        const T at_identity = gimbal_lock_distance(quat<T>::identity(), c);
        EXPECT_EQ(at_identity, is_tait_bryan(c) ? half_pi<T> : T(0)) << name(c);
        mat3<T> m = mat3<T>::identity();
        m(0, 0) = nan_v<T>();
        m(1, 1) = nan_v<T>();
        m(2, 2) = nan_v<T>();
        EXPECT_TRUE(std::isnan(gimbal_lock_distance(m, c))) << name(c);
    }
}
TYPED_TEST(EdgeEuler, nearest_euler_passes_nan_through_and_keeps_a_locked_triple_on_its_line) {
    using T = TypeParam;
    const euler_angles<T> prev{T(0.1), T(0.2), T(0.3)};
    for (const euler_convention c : all_euler_conventions) {
        const euler_angles<T> n = nearest_euler(E<T>(T(1), nan_v<T>(), T(3)), prev, c);
        EXPECT_TRUE(std::isnan(n.second)) << name(c);
        EXPECT_TRUE(any_nan(nearest_euler(E<T>(nan_v<T>(), 0, 0), prev, c))) << name(c);
    }
    // Locked (second exactly π/2): the point of the line first + third = const nearest to prev.
    const euler_angles<T> locked{T(1), half_pi<T>, T(0)};
    const euler_angles<T> n = nearest_euler<euler_convention::yaw_pitch_roll>(locked, prev);
    const quat<T> q0 = to_quat<euler_convention::yaw_pitch_roll>(locked);
    EXPECT_LE(angle(q0, to_quat<euler_convention::yaw_pitch_roll>(n)), tol<T>(8));
    EXPECT_EQ(n.second, half_pi<T>);
}
TYPED_TEST(EdgeEuler, nearest_euler_toward_a_huge_previous_triple_cannot_keep_the_rotation) {
    using T = TypeParam;
    // |previous| beyond 2⁶² has no representable 2πk steps (documented precondition: moderate
    // angles); the result lands on previous's scale, a finite triple, not NaN.
    const euler_angles<T> n = nearest_euler<euler_convention::intrinsic_zyx>(
        E<T>(T(1), T(0.5), T(0.25)), E<T>(T(1e30), 0, 0));
    EXPECT_TRUE(all_finite(n));
    EXPECT_GT(n.first, T(1e29));
}
TYPED_TEST(EdgeEuler, invalid_convention_values_give_some_convention_without_undefined_behaviour) {
    using T = TypeParam;
    const euler_convention bad = static_cast<euler_convention>(200);
    EXPECT_TRUE(name(bad).empty());
    EXPECT_EQ(is_intrinsic(bad), !is_extrinsic(bad));
    EXPECT_EQ(is_proper_euler(bad), !is_tait_bryan(bad));
    const euler_axes ax = axes(bad);
    EXPECT_TRUE(ax.first >= 0 && ax.first < 3 && ax.second >= 0 && ax.second < 3 && ax.third >= 0 &&
                ax.third < 3);
    const euler_angles<T> e = to_euler(normalize(Q<T>(1, 2, 3, 4)), bad);
    EXPECT_TRUE(all_finite(e));
    EXPECT_TRUE(all_finite(to_quat(e, bad)));
}

TEST(EdgeEulerNames, parse_accepts_exactly_the_24_names_and_yaw_pitch_roll) {
    EXPECT_EQ(parse_euler_convention("yaw_pitch_roll"), euler_convention::intrinsic_zyx);
    EXPECT_EQ(parse_euler_convention("extrinsic_zxz"), euler_convention::extrinsic_zxz);
    for (const std::string_view bad : {"", "xyz", "ZYX", "Intrinsic_zyx", " intrinsic_zyx",
                                       "intrinsic_zyx ", "intrinsic_zy", "intrinsic_zyxx"})
        EXPECT_FALSE(parse_euler_convention(bad).has_value()) << bad;
    for (const euler_convention c : all_euler_conventions)
        EXPECT_EQ(parse_euler_convention(name(c)), c);
}

} // namespace
