// Edge cases of the rigid-motion headers — mat4.hpp, rigid.hpp, dual_quat.hpp, the SE(3) part of
// lie.hpp and skin.hpp: zero rotation with translation (screw angle 0), half turns, NaN and ±∞,
// non-unit input, 4×4 matrices with scale, shear or a projection row — one test per row of
// docs/edge_cases.md, checking exactly the documented answer.
#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gyro/dual_quat.hpp>
#include <gyro/lie.hpp>
#include <gyro/mat4.hpp>
#include <gyro/rigid.hpp>
#include <gyro/skin.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeMat4 : public ::testing::Test {};
template <class T> class EdgeRigid : public ::testing::Test {};
template <class T> class EdgeDualQuat : public ::testing::Test {};
template <class T> class EdgeSE3 : public ::testing::Test {};
template <class T> class EdgeSkin : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeMat4, Scalars, );
TYPED_TEST_SUITE(EdgeRigid, Scalars, );
TYPED_TEST_SUITE(EdgeDualQuat, Scalars, );
TYPED_TEST_SUITE(EdgeSE3, Scalars, );
TYPED_TEST_SUITE(EdgeSkin, Scalars, );

template <class T> bool is(T a, T b) { return same_scalar(a, b); } // same value and sign of zero
template <class T> bool is(vec3<T> a, vec3<T> b) { return same_bits(a, b); }
template <class T> bool is(quat<T> a, quat<T> b) { return same_bits(a, b); }
template <class T> bool all_nan_rigid(const rigid<T>& r) {
    return all_nan(r.rotation) && all_nan(r.translation);
}
template <class T> bool any_nan_rigid(const rigid<T>& r) {
    return any_nan(r.rotation) || any_nan(r.translation);
}
template <class T> rigid<T> pose() {
    return rigid<T>::from_rotation_translation(normalize(Q<T>(1, 2, -3, 4)), {T(1), T(-2), T(3)});
}
template <class T> T len(vec3<T> v) { return length(v); }

// ---- mat4.hpp -----------------------------------------------------------------------------------
TYPED_TEST(EdgeMat4, identity_zero_and_the_defaults_are_exact) {
    using T = TypeParam;
    const mat4<T> i, z = mat4<T>::zero();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            EXPECT_TRUE(is(i(r, c), r == c ? T(1) : T(0)));
            EXPECT_TRUE(is(z(r, c), T(0)));
        }
    const vec4<T> v;
    EXPECT_TRUE(is(v.x, T(0)) && is(v.y, T(0)) && is(v.z, T(0)) && is(v.w, T(0)));
}
TYPED_TEST(EdgeMat4, products_propagate_nan_and_infinity) {
    using T = TypeParam;
    mat4<T> m;
    m(1, 2) = nan_v<T>();
    const vec4<T> r = m * vec4<T>{1, 1, 1, 1};
    EXPECT_TRUE(std::isnan(r.y));
    EXPECT_TRUE(is(r.x, T(1)));
    EXPECT_TRUE(std::isnan((m * mat4<T>{})(1, 2)));
    EXPECT_TRUE(std::isnan(transpose(m)(2, 1)));
    EXPECT_FALSE(m == m); // NaN ≠ NaN
    mat4<T> h;
    h(0, 3) = inf_v<T>();
    EXPECT_TRUE(is((h * vec4<T>{0, 0, 0, 1}).x, inf_v<T>()));
    EXPECT_TRUE(std::isnan((h * vec4<T>{0, 0, 0, 0}).x)); // ∞·0
}

// ---- rigid.hpp ----------------------------------------------------------------------------------
TYPED_TEST(EdgeRigid, sclerp_and_interpolate_end_points_are_exact) {
    using T = TypeParam;
    const rigid<T> a = pose<T>(), b = inverse(pose<T>());
    EXPECT_TRUE(is(sclerp(a, b, T(0)).rotation, a.rotation));
    EXPECT_TRUE(is(sclerp(a, b, T(0)).translation, a.translation));
    EXPECT_TRUE(is(sclerp(a, b, T(1)).rotation, b.rotation));
    EXPECT_TRUE(is(sclerp(a, b, T(1)).translation, b.translation));
    EXPECT_TRUE(is(interpolate(a, b, T(0)).translation, a.translation));
    EXPECT_TRUE(is(interpolate(a, b, T(1)).translation, b.translation));
}
TYPED_TEST(EdgeRigid, sclerp_with_zero_rotation_is_the_straight_line) {
    using T = TypeParam;
    const rigid<T> a = rigid<T>::from_rotation_translation({}, {T(1), T(2), T(3)});
    const rigid<T> b = rigid<T>::from_rotation_translation({}, {T(5), T(-2), T(3)});
    for (const T t : {T(0.25), T(0.5), T(0.75), T(2), T(-1)}) {
        const rigid<T> s = sclerp(a, b, t);
        EXPECT_TRUE(is(s.rotation, quat<T>::identity()));
        EXPECT_LE(len(s.translation - (a.translation + t * (b.translation - a.translation))),
                  tol<T>(8));
    }
}
TYPED_TEST(EdgeRigid, sclerp_and_log_of_a_relative_half_turn_are_finite) {
    using T = TypeParam;
    // Half a turn about z (w = +0 exactly) through (1, 0, 0): the midpoint is a quarter turn.
    const rigid<T> b = rigid<T>::from_rotation_translation(Q<T>(0, 0, 0, 1), {T(2), T(0), T(0)});
    const rigid<T> m = sclerp(rigid<T>::identity(), b, T(0.5));
    EXPECT_TRUE(all_finite(m.rotation) && all_finite(m.translation));
    EXPECT_LE(len(m.translation - vec3<T>{T(1), T(-1), T(0)}), tol<T>(8));
    const twist<T> l = log(b);
    EXPECT_TRUE(all_finite(l.angular) && all_finite(l.linear));
    EXPECT_LE(len(l.angular - vec3<T>{T(0), T(0), pi<T>}), tol<T>(4));
}
TYPED_TEST(EdgeRigid, nan_in_any_member_gives_nan_and_same_rigid_false) {
    using T = TypeParam;
    const rigid<T> a = pose<T>();
    rigid<T> n = a;
    n.translation.y = nan_v<T>();
    rigid<T> nq = a;
    nq.rotation.x = nan_v<T>();
    for (const rigid<T>& x : {n, nq}) {
        EXPECT_TRUE(any_nan(transform_point(x, vec3<T>{1, 1, 1})));
        EXPECT_TRUE(any_nan_rigid(x * a));
        EXPECT_TRUE(any_nan_rigid(a * x));
        EXPECT_TRUE(any_nan_rigid(inverse(x)));
        EXPECT_TRUE(any_nan_rigid(sclerp(a, x, T(0.5))));
        EXPECT_TRUE(any_nan_rigid(interpolate(a, x, T(0.5))));
        EXPECT_FALSE(same_rigid(x, x));
        EXPECT_FALSE(try_to_rigid(to_matrix4(x)).has_value());
    }
    EXPECT_TRUE(any_nan_rigid(sclerp(a, inverse(a), nan_v<T>())));
    EXPECT_FALSE(all_finite(transform_point(a, vec3<T>{inf_v<T>(), 0, 0}))); // ±∞ or NaN
}
TYPED_TEST(EdgeRigid, non_unit_rotation_scales_points_by_the_squared_norm) {
    using T = TypeParam;
    rigid<T> r = pose<T>();
    const vec3<T> p{T(1), T(0.5), T(-2)};
    const vec3<T> unit = transform_vector(r, p);
    r.rotation = T(2) * r.rotation; // bypasses from_rotation_translation's debug check
    EXPECT_LE(len(transform_vector(r, p) - T(4) * unit), tol<T>(16));
    EXPECT_LE(len(transform_point(r, p) - (T(4) * unit + r.translation)), tol<T>(32));
}
TYPED_TEST(EdgeRigid, to_rigid_of_a_projective_matrix_is_nan_and_try_to_rigid_refuses_it) {
    using T = TypeParam;
    for (int c = 0; c < 4; ++c) {
        mat4<T> m = to_matrix4(pose<T>());
        m(3, c) = c == 3 ? T(2) : T(0.5);
        EXPECT_TRUE(all_nan_rigid(to_rigid(m)));
        EXPECT_FALSE(try_to_rigid(m).has_value());
    }
}
TYPED_TEST(EdgeRigid,
           to_rigid_of_a_scaled_or_sheared_matrix_is_the_shepperd_estimate_and_try_refuses_it) {
    using T = TypeParam;
    const rigid<T> r = pose<T>();
    mat4<T> scaled = to_matrix4(r), sheared = to_matrix4(r);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            scaled(i, j) *= T(3);
    sheared(0, 1) += T(0.25);
    // to_quat's normalized Shepperd estimate: a unit quaternion (not in general R's rotation, even
    // for a uniform scale: Shepperd's 1 + trace does not scale), the translation column as it is.
    for (const mat4<T>& m : {scaled, sheared}) {
        const rigid<T> s = to_rigid(m);
        EXPECT_LE(std::fabs(norm(s.rotation) - T(1)), tol<T>(4));
        EXPECT_FALSE(s.rotation.w < T(0));
        EXPECT_TRUE(is(s.translation, r.translation));
    }
    EXPECT_FALSE(try_to_rigid(scaled).has_value());
    EXPECT_FALSE(try_to_rigid(sheared).has_value());
}
TYPED_TEST(EdgeRigid, try_to_rigid_refuses_nan_and_infinity) {
    using T = TypeParam;
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()})
        for (const int e : {0, 5, 12, 15}) {
            mat4<T> m = to_matrix4(pose<T>());
            m.e[e] = bad;
            EXPECT_FALSE(try_to_rigid(m).has_value());
        }
}

// ---- dual_quat.hpp ------------------------------------------------------------------------------
TYPED_TEST(EdgeDualQuat, to_screw_of_a_pure_translation_and_of_the_identity) {
    using T = TypeParam;
    const screw<T> s = to_screw(from_rigid(rigid<T>::from_rotation_translation({}, {0, 0, -2})));
    EXPECT_TRUE(is(s.angle, T(0)));
    EXPECT_TRUE(is(s.pitch, T(2)));
    EXPECT_TRUE(is(s.axis, vec3<T>{T(0), T(0), T(-1)}));
    EXPECT_TRUE(is(s.point, vec3<T>{}));
    const screw<T> i = to_screw(dual_quat<T>::identity());
    EXPECT_TRUE(is(i.angle, T(0)));
    EXPECT_TRUE(is(i.pitch, T(0)));
    EXPECT_TRUE(is(i.axis, vec3<T>{T(1), T(0), T(0)}));
    EXPECT_TRUE(is(i.point, vec3<T>{}));
}
TYPED_TEST(EdgeDualQuat, to_screw_of_a_half_turn_has_the_canonical_axis) {
    using T = TypeParam;
    // Half a turn about −y (stored as −q) through (1, 0, 0), advancing 3 along the axis.
    const quat<T> q = Q<T>(0, 0, -1, 0);
    const vec3<T> t = vec3<T>{T(2), T(-3), T(0)}; // (I − R)(1, 0, 0) = (2, 0, 0), plus −3·ŷ·(−1)
    const screw<T> s = to_screw(from_rigid(rigid<T>::from_rotation_translation(q, t)));
    EXPECT_TRUE(is(s.angle, pi<T>));
    EXPECT_TRUE(is(s.axis, vec3<T>{T(0), T(1), T(0)}));
    EXPECT_TRUE(is(s.pitch, T(-3)));
    EXPECT_LE(len(s.point - vec3<T>{T(1), T(0), T(0)}), tol<T>(4));
}
TYPED_TEST(EdgeDualQuat, from_screw_at_angle_zero_is_the_pure_translation) {
    using T = TypeParam;
    screw<T> s;
    s.axis = {T(0), T(3), T(4)}; // not unit: normalized
    s.angle = T(0);
    s.pitch = T(10);
    s.point = {T(7), T(-1), T(2)}; // plays no part
    const rigid<T> r = to_rigid(from_screw(s));
    EXPECT_TRUE(is(r.rotation, quat<T>::identity()));
    EXPECT_LE(len(r.translation - vec3<T>{T(0), T(6), T(8)}), tol<T>(16));
}
TYPED_TEST(EdgeDualQuat, normalize_of_a_zero_or_non_finite_real_part_is_nan) {
    using T = TypeParam;
    const quat<T> zero = Q<T>(0, 0, 0, 0);
    for (const quat<T>& r : {zero, Q<T>(nan_v<T>(), 0, 0, 0), Q<T>(inf_v<T>(), 0, 0, 0)}) {
        const dual_quat<T> n = normalize(dual_quat<T>::from_real_dual(r, Q<T>(0, 1, 0, 0)));
        EXPECT_TRUE(all_nan(n.real) && all_nan(n.dual));
    }
    // A tiny but non-zero real part normalizes.
    const dual_quat<T> t = normalize(
        dual_quat<T>::from_real_dual(Q<T>(denorm_v<T>(), 0, 0, 0), Q<T>(0, denorm_v<T>(), 0, 0)));
    EXPECT_TRUE(is(t.real, quat<T>::identity()));
}
TYPED_TEST(EdgeDualQuat, blend_of_nothing_is_nan_and_of_q_and_minus_q_is_q) {
    using T = TypeParam;
    const dual_quat<T> d = from_rigid(pose<T>());
    const T w0[1] = {T(0)};
    EXPECT_TRUE(all_nan(blend(&d, w0, 1).real));
    EXPECT_TRUE(all_nan(blend(&d, w0, 0).real));
    const dual_quat<T> pair[2] = {d, -d};
    const T w[2] = {T(0.5), T(0.5)};
    const dual_quat<T> b = blend(pair, w, 2);
    EXPECT_LE(norm(b.real - d.real), tol<T>(4));
    EXPECT_LE(norm(b.dual - d.dual), tol<T>(16));
}
TYPED_TEST(EdgeDualQuat,
           to_rigid_of_a_scaled_dual_quaternion_scales_the_translation_by_the_square) {
    using T = TypeParam;
    const rigid<T> r = pose<T>();
    const rigid<T> s = to_rigid(T(2) * from_rigid(r));
    EXPECT_LE(len(s.translation - T(4) * r.translation), tol<T>(64));
    EXPECT_TRUE(same_rigid(to_rigid(normalize(T(2) * from_rigid(r))), r, tol<T>(16)));
}
TYPED_TEST(EdgeDualQuat, nan_in_gives_nan_out) {
    using T = TypeParam;
    dual_quat<T> d = from_rigid(pose<T>());
    d.dual.y = nan_v<T>();
    EXPECT_TRUE(any_nan(to_rigid(d).translation));
    EXPECT_TRUE(any_nan(transform_point(d, vec3<T>{1, 0, 0})));
    const screw<T> s = to_screw(d);
    EXPECT_TRUE(std::isnan(s.pitch));
    EXPECT_TRUE(any_nan_rigid(to_rigid(sclerp(from_rigid(pose<T>()), d, T(0.5)))));
    screw<T> bad;
    bad.angle = nan_v<T>();
    EXPECT_TRUE(any_nan(from_screw(bad).real));
    dual_quat<T> r = from_rigid(pose<T>());
    r.real.w = nan_v<T>();
    const screw<T> sr = to_screw(r);
    EXPECT_TRUE(std::isnan(sr.angle));
}

// ---- SE(3) (lie.hpp) ----------------------------------------------------------------------------
TYPED_TEST(EdgeSE3, exp_and_log_at_zero_rotation_are_the_translation_exactly) {
    using T = TypeParam;
    const vec3<T> v{T(-3), T(0.5), denorm_v<T>()};
    const rigid<T> e = exp(twist<T>{{}, v});
    EXPECT_TRUE(is(e.rotation, quat<T>::identity()));
    EXPECT_TRUE(is(e.translation, v));
    const twist<T> l = log(rigid<T>::from_rotation_translation({}, v));
    EXPECT_TRUE(is(l.angular, vec3<T>{}));
    EXPECT_TRUE(is(l.linear, v));
}
TYPED_TEST(EdgeSE3, log_of_a_half_turn_is_finite_and_canonical) {
    using T = TypeParam;
    const vec3<T> t{T(1), T(2), T(3)};
    const twist<T> a = log(rigid<T>::from_rotation_translation(Q<T>(0, -1, 0, 0), t));
    const twist<T> b = log(rigid<T>::from_rotation_translation(Q<T>(0, 1, 0, 0), t));
    // As values (to_rotation_vector may give −0 for the zero components of a negated half turn).
    EXPECT_EQ(a.angular, (vec3<T>{pi<T>, T(0), T(0)}));
    EXPECT_EQ(a.angular, b.angular);
    EXPECT_EQ(a.linear, b.linear);
    EXPECT_TRUE(all_finite(a.linear));
    EXPECT_TRUE(
        same_rigid(exp(a), rigid<T>::from_rotation_translation(Q<T>(0, 1, 0, 0), t), tol<T>(16)));
}
TYPED_TEST(EdgeSE3, nan_in_gives_nan_out) {
    using T = TypeParam;
    const twist<T> x{{T(0), nan_v<T>(), T(0)}, {T(1), T(0), T(0)}};
    EXPECT_TRUE(any_nan_rigid(exp(x)));
    EXPECT_TRUE(std::isnan(left_jacobian(x)(3, 0)));
    EXPECT_TRUE(std::isnan(right_jacobian_inverse(x)(3, 0)));
    EXPECT_TRUE(any_nan(adjoint(pose<T>(), x).angular));
    rigid<T> r = pose<T>();
    r.rotation.z = nan_v<T>();
    EXPECT_TRUE(any_nan(log(r).angular));
    EXPECT_TRUE(any_nan(log(r).linear));
}

// ---- skin.hpp -----------------------------------------------------------------------------------
TYPED_TEST(EdgeSkin, all_zero_weights_give_zero_for_lbs_and_nan_for_dqs) {
    using T = TypeParam;
    const mat4<T> m = to_matrix4(pose<T>());
    const dual_quat<T> d = from_rigid(pose<T>());
    const std::uint8_t j[4] = {0, 0, 0, 0};
    const T w[4] = {T(0), T(0), T(0), T(0)};
    const vec3<T> p{T(1), T(2), T(3)}, n{T(0), T(0), T(1)};
    vec3<T> op, on;
    skin_linear(&m, 1, j, w, 1, &p, &op, &n, &on);
    EXPECT_EQ(op, vec3<T>{}); // as values: 0·(negative entry) is −0
    EXPECT_TRUE(all_nan(on));
    skin_dual_quat(&d, 1, j, w, 1, &p, &op, &n, &on);
    EXPECT_TRUE(all_nan(op));
    EXPECT_TRUE(all_nan(on));
}
TYPED_TEST(EdgeSkin, zero_vertices_write_nothing) {
    using T = TypeParam;
    const mat4<T> m;
    const dual_quat<T> d;
    vec3<T> out{T(7), T(7), T(7)};
    skin_linear<T, std::uint16_t>(&m, 1, nullptr, nullptr, 0, nullptr, &out);
    skin_dual_quat<T, std::uint16_t>(&d, 1, nullptr, nullptr, 0, nullptr, &out);
    EXPECT_TRUE(is(out, vec3<T>{T(7), T(7), T(7)}));
}

} // namespace
