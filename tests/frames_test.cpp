// Unit tests of gyro/frames.hpp: the axes and handedness of every named coordinate system, the
// change of basis of quaternions, matrices, rotation vectors and vectors (hand-written matrices
// from the engines' and tools' documentation, round trips and composition over every pair, the
// physical law rotate' = change of rotate), the two-frame change of a pose (ENU/FLU → NED/FRD),
// and the engine Euler angles (Unity, Unreal, three.js, Godot) against each engine's documented
// formula and example values, round trips in degrees and gimbal lock; the edge cases named in
// docs/edge_cases.md (NaN, invalid systems, the deleted vec3 overload).
#include <gyro/construct.hpp>
#include <gyro/frames.hpp>
#include <gyro/rigid.hpp>
#include <gyro/rotation_matrix.hpp>

#include "support/contraction.hpp"
#include "support/compare.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <type_traits>
#include <utility>

namespace {

using namespace gyro_test;
using gyro::coordinate_system;
using gyro::mat3;
using gyro::quat;
using gyro::vec3;
namespace cs = gyro::coordinate_systems;

template <class T> class Frames : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Frames, scalar_types, );

constexpr std::array<coordinate_system, 11> all_systems = {
    cs::gltf, cs::opengl_camera, cs::unity, cs::unreal,        cs::blender, cs::ros_body,
    cs::enu,  cs::ned,           cs::frd,   cs::opencv_camera, cs::godot};

template <class T> T distance(quat<T> a, quat<T> b) { return gyro::angle(a, b); }

template <class T> quat<T> random_unit(std::mt19937_64& g) {
    std::normal_distribution<double> n;
    const double w = n(g), x = n(g), y = n(g), z = n(g),
                 s = std::sqrt(w * w + x * x + y * y + z * z);
    return gyro::normalize(quat<T>::from_wxyz(T(w / s), T(x / s), T(y / s), T(z / s)));
}
template <class T> vec3<T> random_vec(std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-2, 2);
    return {T(u(g)), T(u(g)), T(u(g))};
}

// ---- the systems ------------------------------------------------------------------------------
TEST(FramesSystems, every_system_has_the_documented_handedness) {
    static_assert(gyro::is_left_handed(cs::unity) && gyro::is_left_handed(cs::unreal));
    static_assert(gyro::is_left_handed(cs::directx_lh));
    for (coordinate_system s : {cs::gltf, cs::opengl_camera, cs::blender, cs::ros_body, cs::enu,
                                cs::ned, cs::frd, cs::opencv_camera, cs::godot, cs::threejs})
        EXPECT_TRUE(gyro::is_right_handed(s));
    static_assert(cs::threejs == cs::gltf && cs::vulkan_camera == cs::opengl_camera);
    static_assert(cs::flu == cs::ros_body && cs::rdf == cs::opencv_camera);
}

TEST(FramesSystems, the_change_of_basis_is_the_signed_permutation_of_the_documented_axes) {
    // Hand-written from each tool's documentation (docs/frames.md cites them), v_to = P v_from.
    const auto p = [](coordinate_system a, coordinate_system b) {
        return gyro::basis_matrix<double>(a, b);
    };
    // UnityGLTF / Khronos: glTF → Unity negates x.
    EXPECT_EQ(p(cs::gltf, cs::unity), mat3<double>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1));
    // Blender's glTF add-on: Blender (x, y, z) = glTF (x, −z, y).
    EXPECT_EQ(p(cs::gltf, cs::blender), mat3<double>::from_rows(1, 0, 0, 0, 0, -1, 0, 1, 0));
    // ENU → NED: swap x and y, negate z (REP-103, every autopilot bridge).
    EXPECT_EQ(p(cs::enu, cs::ned), mat3<double>::from_rows(0, 1, 0, 1, 0, 0, 0, 0, -1));
    // FLU → FRD: negate y and z (a half turn about x).
    EXPECT_EQ(p(cs::flu, cs::frd), mat3<double>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1));
    // OpenGL camera → OpenCV camera: negate y and z.
    EXPECT_EQ(p(cs::opengl_camera, cs::opencv_camera),
              mat3<double>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1));
    // Unity → Unreal: Unreal (x, y, z) = Unity (z, x, y).
    EXPECT_EQ(p(cs::unity, cs::unreal), mat3<double>::from_rows(0, 0, 1, 1, 0, 0, 0, 1, 0));
    // ROS body FLU → ROS optical RDF: x_opt = −y, y_opt = −z, z_opt = x.
    EXPECT_EQ(p(cs::ros_body, cs::opencv_camera),
              mat3<double>::from_rows(0, -1, 0, 0, 0, -1, 1, 0, 0));
    for (coordinate_system a : all_systems)
        for (coordinate_system b : all_systems) {
            const mat3<double> m = p(a, b);
            EXPECT_EQ(gyro::determinant(m), double(gyro::handedness(a) * gyro::handedness(b)));
            EXPECT_EQ(m * transpose(m), mat3<double>::identity());
        }
}

// ---- change_basis laws ------------------------------------------------------------------------
TYPED_TEST(Frames, change_basis_round_trips_exactly_and_composes_over_every_pair) {
    using T = TypeParam;
    std::mt19937_64 g(17);
    const T bound = tol<T>(targets<T>::rotate * 2);
    for (int n = 0; n < 40; ++n) {
        const quat<T> a = random_unit<T>(g), b = random_unit<T>(g);
        const vec3<T> v = random_vec<T>(g), r = random_vec<T>(g);
        const mat3<T> m = to_matrix(a);
        for (coordinate_system f : all_systems)
            for (coordinate_system t : all_systems) {
                EXPECT_TRUE(same_bits(gyro::change_basis(gyro::change_basis(a, f, t), t, f), a));
                EXPECT_EQ(gyro::change_basis(gyro::change_basis(m, f, t), t, f), m);
                EXPECT_EQ(gyro::change_basis_vector(gyro::change_basis_vector(v, f, t), t, f), v);
                EXPECT_EQ(gyro::change_basis_rotation_vector(
                              gyro::change_basis_rotation_vector(r, f, t), t, f),
                          r);
                const quat<T> ab = gyro::change_basis(a * b, f, t);
                const quat<T> a_b = gyro::change_basis(a, f, t) * gyro::change_basis(b, f, t);
                EXPECT_LE(distance(ab, a_b), tol<T>(4));
                // The same physical rotation: rotating the moved vector = moving the rotated one.
                const quat<T> q = gyro::change_basis(a, f, t);
                EXPECT_LE(max_abs_diff(rotate(q, gyro::change_basis_vector(v, f, t)),
                                       gyro::change_basis_vector(rotate(a, v), f, t)),
                          bound * T(2));
                // Matrix and quaternion agree, and stay proper rotations (det +1).
                const mat3<T> mq = gyro::change_basis(m, f, t);
                EXPECT_LE(max_abs_diff(to_matrix(q), mq), tol<T>(4));
                EXPECT_NEAR(double(gyro::determinant(mq)), 1.0, double(tol<T>(8)));
                // exp of the moved rotation vector is the moved exp.
                EXPECT_LE(distance(quat<T>::from_rotation_vector(
                                       gyro::change_basis_rotation_vector(r, f, t)),
                                   gyro::change_basis(quat<T>::from_rotation_vector(r), f, t)),
                          tol<T>(4));
            }
    }
}

TYPED_TEST(Frames, a_rigid_motion_changes_basis_as_the_same_physical_motion_exactly) {
    using T = TypeParam;
    std::mt19937_64 g(23);
    for (int n = 0; n < 20; ++n) {
        const gyro::rigid<T> r =
            gyro::rigid<T>::from_rotation_translation(random_unit<T>(g), random_vec<T>(g));
        const vec3<T> p = random_vec<T>(g);
        for (coordinate_system f : all_systems)
            for (coordinate_system t : all_systems) {
                const gyro::rigid<T> moved = gyro::change_basis(r, f, t);
                EXPECT_TRUE(same_bits(moved.rotation, gyro::change_basis(r.rotation, f, t)));
                EXPECT_EQ(moved.translation, gyro::change_basis_vector(r.translation, f, t));
                // P·(R·p + t) = R'·(P·p) + t'
                EXPECT_LE(max_abs_diff(transform_point(moved, gyro::change_basis_vector(p, f, t)),
                                       gyro::change_basis_vector(transform_point(r, p), f, t)),
                          tol<T>(16));
                const gyro::rigid<T> back = gyro::change_basis(moved, t, f);
                EXPECT_TRUE(same_bits(back.rotation, r.rotation));
                EXPECT_EQ(back.translation, r.translation);
            }
    }
}

TYPED_TEST(Frames, a_left_handed_change_keeps_the_angle_and_flips_the_sense_of_the_axis) {
    using T = TypeParam;
    // +90° about glTF +Y (turns the asset's front +Z toward its left +X) is, in Unity's axes
    // (x negated), the rotation that turns +Z toward −X: Unity's quaternion about y by −90°.
    const quat<T> q = quat<T>::from_axis_angle({0, 1, 0}, gyro::pi<T> / 2);
    const quat<T> u = gyro::change_basis(q, cs::gltf, cs::unity);
    EXPECT_TRUE(same_bits(u, quat<T>::from_wxyz(q.w, T(0) * q.x, -q.y, -q.z)) ||
                same_bits(u, quat<T>::from_wxyz(q.w, -q.x, -q.y, -q.z)));
    EXPECT_LE(max_abs_diff(rotate(u, vec3<T>{0, 0, 1}), vec3<T>{-1, 0, 0}), tol<T>(2));
    EXPECT_EQ(gyro::angle(u), gyro::angle(q));
}

TYPED_TEST(Frames, a_pose_changes_both_frames_enu_flu_to_ned_frd) {
    using T = TypeParam;
    // A ROS robot at yaw 0 faces east. In NED/FRD its nose (FRD +x) points east: heading 90°.
    const quat<T> q = gyro::change_basis(quat<T>::identity(), cs::enu, cs::ned, cs::flu, cs::frd);
    EXPECT_LE(max_abs_diff(rotate(q, vec3<T>{1, 0, 0}), vec3<T>{0, 1, 0}), tol<T>(2));
    EXPECT_LE(max_abs_diff(rotate(q, vec3<T>{0, 0, 1}), vec3<T>{0, 0, 1}), tol<T>(2));
    // The general law: R' = P_parent R P_localᵀ on random poses.
    std::mt19937_64 g(5);
    for (int n = 0; n < 50; ++n) {
        const quat<T> a = random_unit<T>(g);
        const mat3<T> expect = gyro::basis_matrix<T>(cs::enu, cs::ned) * to_matrix(a) *
                               transpose(gyro::basis_matrix<T>(cs::flu, cs::frd));
        EXPECT_LE(max_abs_diff(to_matrix(gyro::change_basis(a, cs::enu, cs::ned, cs::flu, cs::frd)),
                               expect),
                  tol<T>(6));
        // Same systems on both sides: the one-system change_basis.
        EXPECT_LE(distance(gyro::change_basis(a, cs::gltf, cs::unity, cs::gltf, cs::unity),
                           gyro::change_basis(a, cs::gltf, cs::unity)),
                  tol<T>(2));
    }
}

// ---- edge cases -------------------------------------------------------------------------------
template <class T, class = void> struct has_vec3_change_basis : std::false_type {};
template <class T>
struct has_vec3_change_basis<
    T, std::void_t<decltype(gyro::change_basis(std::declval<vec3<T>>(), cs::gltf, cs::unity))>>
    : std::true_type {};

TYPED_TEST(Frames, edge_nan_stays_nan_invalid_systems_give_nan_and_vec3_must_say_what_it_is) {
    using T = TypeParam;
    static_assert(!has_vec3_change_basis<T>::value, "a vec3 must say vector or rotation vector");
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const quat<T> qn = gyro::change_basis(quat<T>::from_wxyz(nan, 0, 0, 0), cs::gltf, cs::unreal);
    EXPECT_TRUE(std::isnan(qn.w));
    EXPECT_TRUE(std::isnan(gyro::change_basis_vector(vec3<T>{0, nan, 0}, cs::gltf, cs::unreal).z));
    const coordinate_system bad{gyro::direction::up, gyro::direction::down, gyro::direction::left};
    EXPECT_FALSE(gyro::is_valid(bad));
    EXPECT_EQ(gyro::handedness(bad), 0);
    const quat<T> qb = gyro::change_basis(quat<T>::identity(), bad, cs::gltf);
    EXPECT_TRUE(std::isnan(qb.x) && std::isnan(qb.y) && std::isnan(qb.z));
    EXPECT_TRUE(std::isnan(gyro::change_basis(mat3<T>{}, cs::gltf, bad)(0, 0)));
    // Mixed handedness on the two sides of a pose would be a reflection: NaN.
    const quat<T> mixed =
        gyro::change_basis(quat<T>::identity(), cs::gltf, cs::unity, cs::gltf, cs::blender);
    EXPECT_TRUE(std::isnan(mixed.w) && std::isnan(mixed.x));
    // Non-unit q: the change is linear, the norm is kept exactly.
    const quat<T> two = quat<T>::from_wxyz(2, 0, 0, 0);
    EXPECT_EQ(gyro::change_basis(two, cs::unity, cs::ned), two);
}

// ---- engine Euler angles ----------------------------------------------------------------------
template <class T, class D> quat<T> about(int axis, D degrees_) {
    const auto degrees = static_cast<long double>(degrees_);
    const long double h = degrees * 3.14159265358979323846264338327950288L / 360.0L;
    const T s = T(std::sin(h)), c = T(std::cos(h));
    return quat<T>::from_wxyz(c, axis == 0 ? s : T(0), axis == 1 ? s : T(0), axis == 2 ? s : T(0));
}

TYPED_TEST(Frames, unity_euler_matches_unitys_documented_order_and_examples) {
    using T = TypeParam;
    // Docs: "rotates z degrees around the z axis, x degrees around the x axis, and y degrees around
    // the y axis; applied in that order" (fixed axes): R = Ry·Rx·Rz.
    // Example of the docs: Quaternion.Euler(0, 30, 0) = (0, 0.258819, 0, 0.9659258).
    const quat<T> y30 = gyro::unity_euler_to_quat(vec3<T>{0, 30, 0});
    EXPECT_NEAR(double(y30.y), 0.25881904510252074, double(tol<T>(1)));
    EXPECT_NEAR(double(y30.w), 0.96592582628906831, double(tol<T>(1)));
    // transform.forward of Euler(0, 90, 0) is Vector3.right; of Euler(90, 0, 0) is Vector3.down.
    EXPECT_LE(max_abs_diff(rotate(gyro::unity_euler_to_quat(vec3<T>{0, 90, 0}), vec3<T>{0, 0, 1}),
                           vec3<T>{1, 0, 0}),
              tol<T>(2));
    EXPECT_LE(max_abs_diff(rotate(gyro::unity_euler_to_quat(vec3<T>{90, 0, 0}), vec3<T>{0, 0, 1}),
                           vec3<T>{0, -1, 0}),
              tol<T>(2));
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> deg(-360, 360);
    for (int n = 0; n < 300; ++n) {
        const double x = deg(g), y = deg(g), z = deg(g);
        const quat<T> q = gyro::unity_euler_to_quat(vec3<T>{T(x), T(y), T(z)});
        const quat<T> expect = about<T>(1, T(y)) * about<T>(0, T(x)) * about<T>(2, T(z));
        EXPECT_LE(distance(q, expect), tol<T>(8));
        EXPECT_GE(q.w, T(0));
        // Round trip through eulerAngles, each angle in [0, 360).
        const vec3<T> e = gyro::to_unity_euler(q);
        for (T a : {e.x, e.y, e.z}) {
            EXPECT_GE(a, T(0));
            EXPECT_LT(a, T(360));
        }
        EXPECT_LE(distance(gyro::unity_euler_to_quat(e), q), tol<T>(8) * T(180));
    }
    // Gimbal lock: x = 90 exactly (q = Rx(90°) with equal components), z = 0, y = 0.
    const T h = std::sqrt(T(0.5));
    EXPECT_EQ(gyro::to_unity_euler(quat<T>::from_wxyz(h, h, 0, 0)), (vec3<T>{90, 0, 0}));
    // Rx(−90°)·Rz(90°) locks at x = 270 (−90): z = 0 and y carries the turn.
    const quat<T> locked = quat<T>::from_wxyz(h, -h, 0, 0) * quat<T>::from_wxyz(h, 0, 0, h);
    const vec3<T> lock = gyro::to_unity_euler(locked);
    EXPECT_EQ(lock.x, T(270));
    EXPECT_EQ(lock.z, T(0));
    EXPECT_LE(distance(gyro::unity_euler_to_quat(lock), locked), tol<T>(8));
}

TYPED_TEST(Frames, unreal_rotator_matches_unreals_formula_and_axes) {
    using T = TypeParam;
    std::mt19937_64 g(4);
    std::uniform_real_distribution<double> deg(-180, 180);
    for (int n = 0; n < 300; ++n) {
        const auto p = static_cast<long double>(T(deg(g) / 2)),
                   y = static_cast<long double>(T(deg(g))), r = static_cast<long double>(T(deg(g)));
        const quat<T> q = gyro::unreal_rotator_to_quat(gyro::rotator<T>{T(p), T(y), T(r)});
        // FRotator::Quaternion(): half-angle sines and cosines SP, CP, SY, CY, SR, CR.
        const long double k = 3.14159265358979323846264338327950288L / 360.0L;
        const long double SP = std::sin(p * k), CP = std::cos(p * k), SY = std::sin(y * k),
                          CY = std::cos(y * k), SR = std::sin(r * k), CR = std::cos(r * k);
        const quat<T> ue =
            quat<T>::from_xyzw(T(CR * SP * SY - SR * CP * CY), T(-CR * SP * CY - SR * CP * SY),
                               T(CR * CP * SY - SR * SP * CY), T(CR * CP * CY + SR * SP * SY));
        EXPECT_LE(distance(q, ue), tol<T>(4));
        EXPECT_GE(q.w, T(0));
        const gyro::rotator<T> back = gyro::to_unreal_rotator(q);
        // A few ε of rotation, in degrees, amplified by 1/cos(pitch) for yaw and roll.
        const double d = 57.3 * double(tol<T>(16)), lock = 1 / std::cos(double(p) * 2 * double(k));
        EXPECT_NEAR(double(back.pitch), double(p), d);
        EXPECT_NEAR(double(back.yaw), double(y), d * lock);
        EXPECT_NEAR(double(back.roll), double(r), d * lock);
    }
    // Axes: yaw 90 turns forward (+X) to right (+Y); pitch 30 lifts the nose; roll 90 lowers the
    // right wing.
    EXPECT_LE(max_abs_diff(rotate(gyro::unreal_rotator_to_quat(gyro::rotator<T>{0, 90, 0}),
                                  vec3<T>{1, 0, 0}),
                           vec3<T>{0, 1, 0}),
              tol<T>(2));
    EXPECT_LE(max_abs_diff(rotate(gyro::unreal_rotator_to_quat(gyro::rotator<T>{30, 0, 0}),
                                  vec3<T>{1, 0, 0}),
                           vec3<T>{T(0.866025403784438646763723170752936183L), 0, T(0.5)}),
              tol<T>(2));
    EXPECT_LE(max_abs_diff(rotate(gyro::unreal_rotator_to_quat(gyro::rotator<T>{0, 0, 90}),
                                  vec3<T>{0, 1, 0}),
                           vec3<T>{0, 0, -1}),
              tol<T>(2));
    // Ranges: roll and yaw of a half turn are +180, never −180; gimbal lock keeps roll = 0.
    EXPECT_EQ(
        gyro::to_unreal_rotator(gyro::unreal_rotator_to_quat(gyro::rotator<T>{0, 0, 180})).roll,
        T(180));
    const T h = std::sqrt(T(0.5));
    const gyro::rotator<T> lock = gyro::to_unreal_rotator(quat<T>::from_wxyz(h, 0, -h, 0));
    EXPECT_EQ(lock.pitch, T(90));
    EXPECT_EQ(lock.roll, T(0));
    EXPECT_EQ(lock.yaw, T(0));
}

TYPED_TEST(Frames, threejs_and_godot_orders_are_products_of_the_named_axes_in_order) {
    using T = TypeParam;
    using gyro::euler_order;
    constexpr std::array<std::pair<euler_order, std::array<int, 3>>, 6> orders = {
        {{euler_order::xyz, {0, 1, 2}},
         {euler_order::xzy, {0, 2, 1}},
         {euler_order::yxz, {1, 0, 2}},
         {euler_order::yzx, {1, 2, 0}},
         {euler_order::zxy, {2, 0, 1}},
         {euler_order::zyx, {2, 1, 0}}}};
    std::mt19937_64 g(6);
    std::uniform_real_distribution<double> ang(-3.1, 3.1);
    for (int n = 0; n < 100; ++n) {
        const vec3<T> e{T(ang(g)), T(ang(g) / 2), T(ang(g))};
        const T v[3] = {e.x, e.y, e.z};
        for (const auto& [o, ax] : orders) {
            const long double deg = 180.0L / 3.14159265358979323846264338327950288L;
            const quat<T> expect = about<T>(ax[0], static_cast<long double>(v[ax[0]]) * deg) *
                                   about<T>(ax[1], static_cast<long double>(v[ax[1]]) * deg) *
                                   about<T>(ax[2], static_cast<long double>(v[ax[2]]) * deg);
            const quat<T> q = gyro::threejs_euler_to_quat(e, o);
            EXPECT_LE(distance(q, expect), tol<T>(6));
            EXPECT_TRUE(same_bits(gyro::godot_euler_to_quat(e, o), q));
            EXPECT_LE(distance(gyro::threejs_euler_to_quat(gyro::to_threejs_euler(q, o), o), q),
                      tol<T>(8));
        }
    }
    // three.js setFromEuler, order XYZ, written out (c1 = cos(x/2), ...).
    const vec3<T> e{T(0.3), T(-0.7), T(1.1)};
    const auto X = static_cast<long double>(e.x), Y = static_cast<long double>(e.y),
               Z = static_cast<long double>(e.z);
    const long double c1 = std::cos(X / 2), s1 = std::sin(X / 2), c2 = std::cos(Y / 2),
                      s2 = std::sin(Y / 2), c3 = std::cos(Z / 2), s3 = std::sin(Z / 2);
    const quat<T> three =
        quat<T>::from_xyzw(T(s1 * c2 * c3 + c1 * s2 * s3), T(c1 * s2 * c3 - s1 * c2 * s3),
                           T(c1 * c2 * s3 + s1 * s2 * c3), T(c1 * c2 * c3 - s1 * s2 * s3));
    EXPECT_LE(distance(gyro::threejs_euler_to_quat(e), three), tol<T>(6));
    // Godot's YXZ basis as its source documents it (cx = cos x, ...), the default order.
    const long double cx = std::cos(X), sx = std::sin(X), cy = std::cos(Y), sy = std::sin(Y),
                      cz = std::cos(Z), sz = std::sin(Z);
    const mat3<T> godot = mat3<T>::from_rows(
        T(cy * cz + sy * sx * sz), T(cz * sy * sx - cy * sz), T(cx * sy), T(cx * sz), T(cx * cz),
        T(-sx), T(cy * sx * sz - cz * sy), T(cy * cz * sx + sy * sz), T(cy * cx));
    EXPECT_LE(max_abs_diff(to_matrix(gyro::godot_euler_to_quat(e)), godot), tol<T>(6));
    // Gimbal lock (middle angle ±π/2): the last angle of the order is 0. The 120° turn about
    // (1, 1, 1) maps x → y → z → x; in XYZ its matrix has m13 = 1: (π/2, π/2, 0).
    const vec3<T> lock = gyro::to_threejs_euler(quat<T>::from_wxyz(T(0.5), T(0.5), T(0.5), T(0.5)));
    EXPECT_EQ(lock.z, T(0));
    EXPECT_NEAR(double(lock.x), double(gyro::pi<T> / 2), double(tol<T>(2)));
    EXPECT_NEAR(double(lock.y), double(gyro::pi<T> / 2), double(tol<T>(2)));
}

TYPED_TEST(Frames, look_rotation_lh_is_unitys_look_rotation) {
    using T = TypeParam;
    // Unity: Quaternion.LookRotation(Vector3.right) = (0, 0.7071068, 0, 0.7071068): +z turned to +x.
    const quat<T> q = gyro::look_rotation_lh(vec3<T>{1, 0, 0}, vec3<T>{0, 1, 0});
    EXPECT_LE(distance(q, quat<T>::from_wxyz(std::sqrt(T(0.5)), 0, std::sqrt(T(0.5)), 0)),
              tol<T>(2));
    // The identity looks along +z with +y up; view_rotation_lh maps forward to +z.
    EXPECT_LE(
        distance(gyro::look_rotation_lh(vec3<T>{0, 0, 5}, vec3<T>{0, 3, 0}), quat<T>::identity()),
        T(0));
    std::mt19937_64 g(9);
    for (int n = 0; n < 100; ++n) {
        const vec3<T> f = random_vec<T>(g), up = random_vec<T>(g);
        const quat<T> v = gyro::view_rotation_lh(f, up);
        EXPECT_LE(max_abs_diff(rotate(v, gyro::normalize(f)), vec3<T>{0, 0, 1}), tol<T>(8));
        // A left-handed look-at is the right-handed one turned half about its up axis: the same
        // bits, unless the compiler fuses multiply-adds differently in the two (then a rounding).
        EXPECT_LE(distance(gyro::look_rotation_lh(f, up),
                           gyro::look_rotation(f, up) * quat<T>::from_wxyz(0, 0, 1, 0)),
                  gyro_test::fp_contraction ? tol<T>(4) : T(0));
    }
}

} // namespace
