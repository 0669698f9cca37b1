// gyro/euler.hpp value for value against GLM 0.9.9.8 (glm/gtx/euler_angles.hpp, glm/gtc/quaternion.hpp),
// and — where GLM is inaccurate — both against the higher-precision reference on the same inputs.
//
// Which of gyro's 24 conventions each GLM function is (found by experiment, see docs/euler.md):
//   eulerAngleXYZ(t1, t2, t3) … eulerAngleZYZ: intrinsic_<abc>(t1, t2, t3) for all 12 sequences
//     (= extrinsic_<cba>(t3, t2, t1)); extractEulerAngle<ABC>(M) is its inverse.
//   yawPitchRoll(yaw, pitch, roll) = intrinsic_yxz(yaw, pitch, roll) (y up: yaw about y, pitch about
//     the new x, roll about the newest z).
//   orientate3(vec3 v), orientate4(v) = intrinsic_yxz(v.z, v.x, v.y) (= yawPitchRoll(v.z, v.x, v.y)).
//   quat(vec3 e) = extrinsic_xyz(e.x, e.y, e.z) = Rz(e.z)·Ry(e.y)·Rx(e.x); eulerAngles(q) is its
//     inverse: (pitch(q), yaw(q), roll(q)) = extrinsic_xyz (first, second, third).
#include "support/euler_reference.hpp"
#include "support/glm_compat.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gyro/euler.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using gyro::euler_angles;
using gyro::euler_convention;
using gyro::mat3;
using gyro::quat;
using namespace gyro_test;
using ec = euler_convention;

template <class T> using glm_mat4 = glm::mat<4, 4, T, glm::defaultp>;

// One of GLM's 12 three-angle builders with its extractor and the gyro convention it is.
template <class T> struct glm_sequence {
    const char* name;
    euler_convention convention;
    glm_mat4<T> (*build)(T const&, T const&, T const&);
    void (*extract)(glm_mat4<T> const&, T&, T&, T&);
};
template <class T> std::vector<glm_sequence<T>> glm_sequences() {
    return {
        {"XYZ", ec::intrinsic_xyz, glm::eulerAngleXYZ<T>, glm::extractEulerAngleXYZ<T>},
        {"YXZ", ec::intrinsic_yxz, glm::eulerAngleYXZ<T>, glm::extractEulerAngleYXZ<T>},
        {"XZX", ec::intrinsic_xzx, glm::eulerAngleXZX<T>, glm::extractEulerAngleXZX<T>},
        {"XYX", ec::intrinsic_xyx, glm::eulerAngleXYX<T>, glm::extractEulerAngleXYX<T>},
        {"YXY", ec::intrinsic_yxy, glm::eulerAngleYXY<T>, glm::extractEulerAngleYXY<T>},
        {"YZY", ec::intrinsic_yzy, glm::eulerAngleYZY<T>, glm::extractEulerAngleYZY<T>},
        {"ZYZ", ec::intrinsic_zyz, glm::eulerAngleZYZ<T>, glm::extractEulerAngleZYZ<T>},
        {"ZXZ", ec::intrinsic_zxz, glm::eulerAngleZXZ<T>, glm::extractEulerAngleZXZ<T>},
        {"XZY", ec::intrinsic_xzy, glm::eulerAngleXZY<T>, glm::extractEulerAngleXZY<T>},
        {"YZX", ec::intrinsic_yzx, glm::eulerAngleYZX<T>, glm::extractEulerAngleYZX<T>},
        {"ZYX", ec::intrinsic_zyx, glm::eulerAngleZYX<T>, glm::extractEulerAngleZYX<T>},
        {"ZXY", ec::intrinsic_zxy, glm::eulerAngleZXY<T>, glm::extractEulerAngleZXY<T>},
    };
}

template <class T> mat3<T> upper3(const glm_mat4<T>& g) { return from_glm(glm_mat3<T>(g)); }
template <class T> glm_mat4<T> to_glm4(const mat3<T>& m) { return glm_mat4<T>(to_glm(m)); }
template <class T> T max_entry_difference(const mat3<T>& a, const mat3<T>& b) {
    T d = 0;
    for (int i = 0; i < 9; ++i)
        d = gyro_test::nan_max(d, std::fabs(a.e[i] - b.e[i]));
    return d;
}
template <class T> T turn_difference(T a, T b) {
    return std::fabs(std::remainder(a - b, gyro::two_pi<T>));
}

// Rotation distance, in ε, between a matrix's rotation (polar factor, in the reference precision)
// and the exact rotation of the triple e in convention c.
template <class T>
double matrix_reconstruction(euler_convention c, const mat3<T>& m, euler_angles<T> e) {
    return in_eps<T>(rotation_distance(ref_rotation_of(promote(m)), unit_of(ref_euler_quat(c, e))));
}

template <class T> class EulerGlm : public ::testing::Test {};
using Scalars = gyro_test::float_and_double;
TYPED_TEST_SUITE(EulerGlm, Scalars, );

TYPED_TEST(EulerGlm, the_12_euler_angle_builders_are_the_intrinsic_conventions) {
    using T = TypeParam;
    for (const glm_sequence<T>& s : glm_sequences<T>()) {
        T worst = 0;
        for (const auto& e : random_euler_angles<T>(s.convention, 2000, 10)) {
            const mat3<T> g = upper3(s.build(e.first, e.second, e.third));
            worst = gyro_test::nan_max(worst,
                                       max_entry_difference(gyro::to_matrix(e, s.convention), g));
            // The same matrix is the extrinsic convention of the reversed name, angles reversed.
            const gyro::euler_axes a = gyro::axes(s.convention);
            std::string rev = "extrinsic_";
            rev += static_cast<char>('x' + a.third);
            rev += static_cast<char>('x' + a.second);
            rev += static_cast<char>('x' + a.first);
            const euler_convention ex = *gyro::parse_euler_convention(rev);
            worst = gyro_test::nan_max(
                worst, max_entry_difference(
                           gyro::to_matrix(euler_angles<T>{e.third, e.second, e.first}, ex), g));
        }
        EXPECT_LE(worst, tol<T>(4)) << "eulerAngle" << s.name;
    }
}

TYPED_TEST(EulerGlm, two_angle_and_single_axis_builders_are_tait_bryan_with_the_rest_zero) {
    using T = TypeParam;
    for (const auto& e : random_euler_angles<T>(ec::intrinsic_xyz, 500, 17)) {
        const T a = e.first, b = e.second;
        const auto m = [&](euler_convention c, T t1, T t2) {
            return gyro::to_matrix(euler_angles<T>{t1, t2, T(0)}, c);
        };
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_xyz, a, b), upper3(glm::eulerAngleXY(a, b))),
                  tol<T>(4));
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_yxz, a, b), upper3(glm::eulerAngleYX(a, b))),
                  tol<T>(4));
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_xzy, a, b), upper3(glm::eulerAngleXZ(a, b))),
                  tol<T>(4));
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_zxy, a, b), upper3(glm::eulerAngleZX(a, b))),
                  tol<T>(4));
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_yzx, a, b), upper3(glm::eulerAngleYZ(a, b))),
                  tol<T>(4));
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_zyx, a, b), upper3(glm::eulerAngleZY(a, b))),
                  tol<T>(4));
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_xyz, a, T(0)), upper3(glm::eulerAngleX(a))),
                  tol<T>(2));
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_yxz, a, T(0)), upper3(glm::eulerAngleY(a))),
                  tol<T>(2));
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_zyx, a, T(0)), upper3(glm::eulerAngleZ(a))),
                  tol<T>(2));
        EXPECT_LE(max_entry_difference(m(ec::intrinsic_zyx, a, T(0)), from_glm(glm::orientate3(a))),
                  tol<T>(2));
    }
}

TYPED_TEST(EulerGlm, yaw_pitch_roll_and_orientate_are_intrinsic_yxz) {
    using T = TypeParam;
    for (const auto& e : random_euler_angles<T>(ec::intrinsic_yxz, 2000, 11)) {
        const mat3<T> m = gyro::to_matrix<ec::intrinsic_yxz>(e);
        EXPECT_LE(max_entry_difference(m, upper3(glm::yawPitchRoll(e.first, e.second, e.third))),
                  tol<T>(4));
        // orientate3(v) = yawPitchRoll(v.z, v.x, v.y).
        const glm_vec3<T> v(e.second, e.third, e.first);
        EXPECT_LE(max_entry_difference(m, from_glm(glm::orientate3(v))), tol<T>(4));
        EXPECT_LE(max_entry_difference(m, upper3(glm::orientate4(v))), tol<T>(4));
    }
}

TYPED_TEST(EulerGlm, quat_from_euler_vector_is_extrinsic_xyz_and_euler_angles_inverts_it) {
    using T = TypeParam;
    for (const auto& e : random_euler_angles<T>(ec::extrinsic_xyz, 2000, 12)) {
        const glm_quat<T> g(glm_vec3<T>(e.first, e.second, e.third));
        const quat<T> q = gyro::to_quat<ec::extrinsic_xyz>(e);
        EXPECT_LE(gyro::angle(q, from_glm(g)), tol<T>(8)) << describe(e);
        EXPECT_LE(gyro::angle(
                      gyro::to_quat<ec::intrinsic_zyx>(euler_angles<T>{e.third, e.second, e.first}),
                      from_glm(g)),
                  tol<T>(8));
        // Away from gimbal lock (|yaw| < 1.4) eulerAngles, pitch, yaw and roll are
        // to_euler<extrinsic_xyz>: first = pitch (x), second = yaw (y), third = roll (z).
        if (std::fabs(e.second) > T(1.4)) continue;
        const euler_angles<T> back = gyro::to_euler<ec::extrinsic_xyz>(q);
        const glm_vec3<T> ga = glm::eulerAngles(to_glm(q));
        // asin loses half the digits as yaw → ±π/2: GLM's yaw error grows like ε/cos(yaw).
        const T yaw_tol = tol<T>(16) / std::cos(e.second);
        EXPECT_LE(turn_difference(back.first, ga.x), yaw_tol) << describe(e);
        EXPECT_LE(std::fabs(back.second - ga.y), yaw_tol) << describe(e);
        EXPECT_LE(turn_difference(back.third, ga.z), yaw_tol) << describe(e);
        EXPECT_EQ(glm::pitch(to_glm(q)), ga.x);
        EXPECT_EQ(glm::yaw(to_glm(q)), ga.y);
        EXPECT_EQ(glm::roll(to_glm(q)), ga.z);
    }
}

TYPED_TEST(EulerGlm, extract_euler_angle_agrees_with_to_euler_away_from_gimbal_lock) {
    using T = TypeParam;
    for (const glm_sequence<T>& s : glm_sequences<T>()) {
        const bool proper = gyro::is_proper_euler(s.convention);
        for (const auto& e : random_euler_angles<T>(s.convention, 2000, 13)) {
            if (proper ? (e.second < T(0.2) || e.second > T(2.9)) : std::fabs(e.second) > T(1.37))
                continue;
            const mat3<T> m = gyro::to_matrix(e, s.convention);
            T t1, t2, t3;
            s.extract(to_glm4(m), t1, t2, t3);
            const euler_angles<T> g = gyro::to_euler(m, s.convention);
            EXPECT_LE(turn_difference(g.first, t1), tol<T>(16)) << s.name << describe(e);
            EXPECT_LE(std::fabs(g.second - t2), tol<T>(16)) << s.name << describe(e);
            EXPECT_LE(turn_difference(g.third, t3), tol<T>(16)) << s.name << describe(e);
        }
    }
}

// ---- accuracy next to GLM, on the same inputs, against the reference --------------------------------
TYPED_TEST(EulerGlm, accuracy_of_gyro_and_glm_builders_on_the_same_triples) {
    using T = TypeParam;
    auto gy = make_stats<T>("gyro to_matrix(euler) max entry error [GLM's 12 sequences]");
    auto gl = make_stats<T>("GLM eulerAngleABC max entry error [12 sequences]");
    auto gyq = make_stats<T>("gyro to_quat<extrinsic_xyz> rotation distance");
    auto glq = make_stats<T>("GLM quat(vec3 euler) rotation distance");
    for (const glm_sequence<T>& s : glm_sequences<T>())
        for (const auto& e : random_euler_angles<T>(s.convention, 10000, 14)) {
            const auto describe_input = [&] { return std::string(s.name) + " " + describe(e); };
            const rmat3<ref_t<T>> r = ref_euler_matrix(s.convention, e);
            gy.add(max_entry_error_in_eps(gyro::to_matrix(e, s.convention), r), describe_input);
            gl.add(max_entry_error_in_eps(upper3(s.build(e.first, e.second, e.third)), r),
                   describe_input);
        }
    for (const auto& e : random_euler_angles<T>(ec::extrinsic_xyz, 50000, 15)) {
        const auto r = ref_euler_quat(ec::extrinsic_xyz, e);
        gyq.add(in_eps<T>(distance_to(gyro::to_quat<ec::extrinsic_xyz>(e), r)));
        glq.add(in_eps<T>(
            distance_to(from_glm(glm_quat<T>(glm_vec3<T>(e.first, e.second, e.third))), r)));
    }
    expect_within(gy, targets<T>::matrix_entries);
    gl.print();
    expect_within(gyq, targets<T>::to_quat);
    glq.print();
}

TYPED_TEST(EulerGlm, gyro_reproduces_the_rotation_where_glm_extract_and_euler_angles_do_not) {
    using T = TypeParam;
    using R = ref_t<T>;
    // Random rotations and rotations 0 … 1e-5 from gimbal lock: GLM's extractEulerAngle* and
    // eulerAngles against gyro's to_euler, each measured by how well its angles reproduce the input
    // rotation in the reference precision.
    for (const bool near : {false, true}) {
        const std::string where = near ? " near gimbal lock" : " random";
        auto gym = make_stats<T>("gyro to_euler(mat3) reconstruction [GLM's 12]" + where);
        auto glm_ = make_stats<T>("GLM extractEulerAngleABC reconstruction [12]" + where);
        auto gyq = make_stats<T>("gyro to_euler<extrinsic_xyz>(quat) reconstruction" + where);
        auto glq = make_stats<T>("GLM eulerAngles(quat) reconstruction" + where);
        auto gymid = make_stats<T>("gyro to_euler<extrinsic_xyz> middle angle error" + where);
        auto glmid = make_stats<T>("GLM yaw(quat) error" + where);
        sampler s(16);
        std::vector<std::pair<euler_convention, quat<T>>> inputs;
        for (const glm_sequence<T>& seq : glm_sequences<T>())
            for (int i = 0; i < 2000; ++i) {
                if (!near) {
                    inputs.push_back({seq.convention, random_unit_quats<T>(1, s.bits())[0]});
                    continue;
                }
                const long double d[] = {0.0L, 1e-15L, 1e-12L, 1e-9L, 1e-7L, 1e-5L};
                inputs.push_back(
                    {seq.convention, near_gimbal_quat<T>(seq.convention, i % 2, d[(i / 2) % 6],
                                                         s.uniform(-3, 3), s.uniform(-3, 3))});
            }
        const auto seqs = glm_sequences<T>();
        for (std::size_t k = 0; k < inputs.size(); ++k) {
            const euler_convention c = inputs[k].first;
            const quat<T> q = inputs[k].second;
            const glm_sequence<T>& seq = seqs[k / 2000];
            const mat3<T> m = gyro::to_matrix(q);
            const auto describe_input = [&] { return std::string(seq.name) + " " + describe(q); };
            gym.add(matrix_reconstruction(c, m, gyro::to_euler(m, c)), describe_input);
            T t1, t2, t3;
            seq.extract(to_glm4(m), t1, t2, t3);
            glm_.add(matrix_reconstruction(c, m, euler_angles<T>{t1, t2, t3}), describe_input);
        }
        // eulerAngles is extrinsic_xyz only: rotations near its own gimbal lock (yaw = ±π/2).
        for (int i = 0; i < 12000; ++i) {
            const long double d[] = {0.0L, 1e-15L, 1e-12L, 1e-9L, 1e-7L, 1e-5L};
            const quat<T> q = near ? near_gimbal_quat<T>(ec::extrinsic_xyz, i % 2, d[(i / 2) % 6],
                                                         s.uniform(-3, 3), s.uniform(-3, 3))
                                   : random_unit_quats<T>(1, s.bits())[0];
            const auto describe_input = [&] { return describe(q); };
            const euler_angles<T> e = gyro::to_euler<ec::extrinsic_xyz>(q);
            const glm_vec3<T> g = glm::eulerAngles(to_glm(q));
            gyq.add(in_eps<T>(distance_to(q, ref_euler_quat(ec::extrinsic_xyz, e))),
                    describe_input);
            glq.add(in_eps<T>(distance_to(
                        q, ref_euler_quat(ec::extrinsic_xyz, euler_angles<T>{g.x, g.y, g.z}))),
                    describe_input);
            const R mref = ref_middle_angle<R>(ec::extrinsic_xyz, promote(q));
            gymid.add(in_eps<T>(rm::abs(promote(e.second) - mref)), describe_input);
            glmid.add(in_eps<T>(rm::abs(promote(g.y) - mref)), describe_input);
        }
        expect_within(gym, targets<T>::euler_round_trip);
        glm_.print();
        expect_within(gyq, targets<T>::euler_round_trip);
        glq.print();
        expect_within(gymid, targets<T>::euler_middle_angle);
        glmid.print();
        if (near) {
            // Documents GLM 0.9.9.8: next to yaw = ±π/2, pitch and roll come from two independent
            // atan2 of entries that are rounding noise, so the triple misses the rotation by up to
            // π; yaw from asin loses half the digits. If these fire, GLM was fixed: update
            // docs/euler.md.
            GYRO_EXPECT_GLM_DEFECT(glq.max() > 1e3 * targets<T>::euler_round_trip);
            GYRO_EXPECT_GLM_DEFECT(glmid.max() > 1e3);
        }
    }
}

// The "engines" table of docs/euler.md and docs/conventions.md, row by row against GLM.
TYPED_TEST(EulerGlm,
           engine_table_y_up_camera_is_intrinsic_yxz_and_aerospace_ros_is_yaw_pitch_roll) {
    using T = TypeParam;
    const glm_vec3<T> gx(1, 0, 0), gy(0, 1, 0), gz(0, 0, 1);
    for (const auto& e : random_euler_angles<T>(ec::intrinsic_yxz, 500, 13)) {
        const T yaw = e.first, pitch = e.second, roll = e.third;
        // Y-up camera: yaw about the world y, pitch about the camera's new x, roll about its newest
        // z — glm::rotate post-multiplies, so the chain below is Ry(yaw)·Rx(pitch)·Rz(roll).
        const glm_mat4<T> cam =
            glm::rotate(glm::rotate(glm::rotate(glm_mat4<T>(1), yaw, gy), pitch, gx), roll, gz);
        const mat3<T> m = gyro::to_matrix<ec::intrinsic_yxz>(e);
        EXPECT_LE(max_entry_difference(m, upper3(cam)), tol<T>(8)) << describe(e);
        EXPECT_LE(max_entry_difference(m, upper3(glm::eulerAngleYXZ(yaw, pitch, roll))), tol<T>(4));
        EXPECT_LE(max_entry_difference(m, upper3(glm::yawPitchRoll(yaw, pitch, roll))), tol<T>(4));
        // Aerospace (z down the yaw axis) and ROS (REP 103: setRPY(roll, pitch, yaw) about the fixed
        // x, y, z): Rz(yaw)·Ry(pitch)·Rx(roll) = yaw_pitch_roll(yaw, pitch, roll) = GLM's
        // quat(vec3(roll, pitch, yaw)) and eulerAngleZYX(yaw, pitch, roll).
        const euler_angles<T> ypr{yaw, pitch, roll};
        const glm_mat4<T> aero =
            glm::rotate(glm::rotate(glm::rotate(glm_mat4<T>(1), yaw, gz), pitch, gy), roll, gx);
        const mat3<T> a = gyro::to_matrix<ec::yaw_pitch_roll>(ypr);
        EXPECT_LE(max_entry_difference(a, upper3(aero)), tol<T>(8)) << describe(ypr);
        EXPECT_LE(max_entry_difference(a, upper3(glm::eulerAngleZYX(yaw, pitch, roll))), tol<T>(4));
        EXPECT_LE(gyro::angle(gyro::to_quat<ec::yaw_pitch_roll>(ypr),
                              from_glm(glm_quat<T>(glm_vec3<T>(roll, pitch, yaw)))),
                  tol<T>(8));
        EXPECT_LE(max_entry_difference(
                      a, gyro::to_matrix<ec::extrinsic_xyz>(euler_angles<T>{roll, pitch, yaw})),
                  tol<T>(4));
    }
    // What the rows mean for a camera looking down −z with y up: yaw +90° turns it to the left
    // (toward −x), pitch +30° lifts the view (y > 0). yaw_pitch_roll would turn about z instead.
    const gyro::vec3<T> fwd{0, 0, -1};
    const gyro::vec3<T> left =
        gyro::to_matrix<ec::intrinsic_yxz>(euler_angles<T>{gyro::half_pi<T>, T(0), T(0)}) * fwd;
    EXPECT_NEAR(left.x, T(-1), tol<T>(4));
    const gyro::vec3<T> up =
        gyro::to_matrix<ec::intrinsic_yxz>(euler_angles<T>{T(0), gyro::radians(T(30)), T(0)}) * fwd;
    EXPECT_NEAR(up.y, T(0.5), tol<T>(4));
    const gyro::vec3<T> wrong =
        gyro::to_matrix<ec::yaw_pitch_roll>(euler_angles<T>{gyro::half_pi<T>, T(0), T(0)}) * fwd;
    EXPECT_NEAR(wrong.z, T(-1), tol<T>(4)); // a turn about z leaves a −z view where it was
}

} // namespace
