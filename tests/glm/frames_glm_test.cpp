// frames.hpp and the left-handed look-at of construct.hpp against GLM 0.9.9.8: look_rotation_lh
// against glm::quatLookAtLH, view_rotation_lh against glm::lookAtLH, and the engine Euler orders of
// three.js and Godot against glm::eulerAngleXYZ … eulerAngleZYX (GLM's R_A·R_B·R_C matrices).
#include <gyro/construct.hpp>
#include <gyro/frames.hpp>
#include <gyro/rotation_matrix.hpp>

#include "support/glm_compat.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace {

using namespace gyro_test;
using gyro::quat;
using gyro::vec3;

template <class T> class FramesGlm : public ::testing::Test {};
using scalar_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(FramesGlm, scalar_types, );

TYPED_TEST(FramesGlm,
           look_rotation_lh_matches_glm_quat_look_at_lh_and_view_rotation_lh_look_at_lh) {
    using T = TypeParam;
    const auto fs = random_unit_vectors<T>(1000, 95), us = random_unit_vectors<T>(1000, 96);
    for (std::size_t i = 0; i < fs.size(); ++i) {
        if (gyro::length(gyro::cross(fs[i], us[i])) < T(0.1))
            continue; // GLM clamps near-parallel up
        const quat<T> q = gyro::look_rotation_lh(fs[i], us[i]);
        EXPECT_GE(q.w, T(0));
        EXPECT_LE(gyro::angle(q, from_glm(glm::quatLookAtLH(to_glm(fs[i]), to_glm(us[i])))),
                  tol<T>(16));
        // local +z is forward (Unity's transform.forward)
        const vec3<T> f = rotate(q, vec3<T>{0, 0, 1});
        EXPECT_LE(gyro::length(f - fs[i]), tol<T>(8));
        const glm_vec3<T> eye(T(1), T(2), T(3));
        const auto view = glm::lookAtLH(eye, eye + to_glm(fs[i]), to_glm(us[i]));
        const quat<T> gv = from_glm(glm::quat_cast(glm_mat3<T>(view)));
        EXPECT_LE(gyro::angle(gyro::view_rotation_lh(fs[i], us[i]), gv), tol<T>(16));
    }
    EXPECT_TRUE(std::isnan(gyro::look_rotation_lh(vec3<T>{0, 0, 1}, vec3<T>{0, 0, 2}).w));
}

TYPED_TEST(FramesGlm, threejs_and_godot_orders_match_glm_euler_angle_matrices) {
    using T = TypeParam;
    using gyro::euler_order;
    const auto axes = random_unit_vectors<T>(300, 97);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const vec3<T> e = T(3) * axes[i];
        const T x = e.x, y = e.y, z = e.z;
        const std::pair<euler_order, glm_mat3<T>> cases[] = {
            {euler_order::xyz, glm_mat3<T>(glm::eulerAngleXYZ(x, y, z))},
            {euler_order::xzy, glm_mat3<T>(glm::eulerAngleXZY(x, z, y))},
            {euler_order::yxz, glm_mat3<T>(glm::eulerAngleYXZ(y, x, z))},
            {euler_order::yzx, glm_mat3<T>(glm::eulerAngleYZX(y, z, x))},
            {euler_order::zxy, glm_mat3<T>(glm::eulerAngleZXY(z, x, y))},
            {euler_order::zyx, glm_mat3<T>(glm::eulerAngleZYX(z, y, x))}};
        for (const auto& [o, g] : cases) {
            const gyro::mat3<T> m = to_matrix(gyro::threejs_euler_to_quat(e, o));
            T worst = 0;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::fabs(m(r, c) - g[c][r]));
            EXPECT_LE(worst, tol<T>(16)) << static_cast<int>(o);
            EXPECT_LE(
                gyro::angle(gyro::godot_euler_to_quat(e, o), gyro::threejs_euler_to_quat(e, o)),
                T(0));
        }
    }
}

} // namespace
