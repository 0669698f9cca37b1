// Unit tests of gyro/rigid.hpp: composition (b first), inverse, the action on points and vectors,
// the 4×4 matrix both ways, interpolate (slerp + lerp) and sclerp (constant twist).
// - Value for value against GLM: to_matrix4 against glm::translate · glm::mat4_cast, the action on
//   points against GLM's mat4 * vec4, interpolate against glm::slerp + glm::mix.
// - Against the long double/__float128 reference of support/rigid_reference.hpp (errors in ε:
//   rotation distance, and translation error over max(1, ‖t‖)).
// - Laws: associativity, r·r⁻¹ = identity, to_rigid(to_matrix4(r)) = r, q ≡ −q, sclerp exact at 0
//   and 1 and at constant twist in between.
#include <gyro/interop/glm.hpp>
#include <gyro/rigid.hpp>

#include "support/contraction.hpp"
#include "support/property.hpp"
#include "support/reference.hpp"
#include "support/rigid_reference.hpp"
#include "support/rigid_samples.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::mat4;
using gyro::quat;
using gyro::rigid;
using gyro::vec3;
using gyro::vec4;

template <class T> class Rigid : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Rigid, scalar_types, );
template <class T> class RigidGlm : public ::testing::Test {};
using glm_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(RigidGlm, glm_types, );

template <class T> T vec_error(vec3<T> a, vec3<T> b) { return gyro::length(a - b); }

TYPED_TEST(Rigid, identity_and_construction) {
    using T = TypeParam;
    const rigid<T> i = rigid<T>::identity();
    EXPECT_EQ(i, rigid<T>{});
    EXPECT_EQ(i.rotation, quat<T>::identity());
    EXPECT_EQ(i.translation, vec3<T>{});
    const quat<T> q = quat<T>::from_axis_angle({0, 0, 1}, gyro::pi<T> / 2);
    const rigid<T> r = rigid<T>::from_rotation_translation(q, {1, 2, 3});
    EXPECT_EQ(r.rotation, q);
    EXPECT_EQ(r.translation, (vec3<T>{1, 2, 3}));
    // Rotate first, then translate: x̂ → ŷ → ŷ + t.
    EXPECT_LE(vec_error(transform_point(r, {1, 0, 0}), vec3<T>{1, 3, 3}), tol<T>(4));
    EXPECT_LE(vec_error(transform_vector(r, {1, 0, 0}), vec3<T>{0, 1, 0}), tol<T>(2));
    EXPECT_EQ(transform_point(i, vec3<T>{1, 2, 3}), (vec3<T>{1, 2, 3}));
}

TYPED_TEST(Rigid, composition_applies_the_right_operand_first_and_is_associative) {
    using T = TypeParam;
    const auto rs = random_rigids<T>(300, 21);
    const auto ps = random_vectors<T>(300, 22, -1, 1);
    T worst_apply = 0, worst_assoc = 0;
    for (std::size_t i = 0; i + 2 < rs.size(); ++i) {
        const rigid<T>&a = rs[i], &b = rs[i + 1], &c = rs[i + 2];
        const vec3<T> p = ps[i];
        const T scale = T(1) + gyro::length(p) + gyro::length(a.translation) +
                        gyro::length(b.translation) + gyro::length(c.translation);
        worst_apply = std::fmax(worst_apply, vec_error(transform_point(a * b, p),
                                                       transform_point(a, transform_point(b, p))) /
                                                 scale);
        const rigid<T> l = (a * b) * c, r = a * (b * c);
        worst_assoc = std::fmax(worst_assoc, vec_error(l.translation, r.translation) / scale);
        EXPECT_TRUE(gyro::same_rotation(l.rotation, r.rotation, tol<T>(16)));
        rigid<T> m = a;
        m *= b;
        // The same operations; where the compiler fuses multiply-adds it may fuse the two
        // spellings differently, so there they agree to an ulp of the translation's scale.
        const rigid<T> ab = a * b;
        EXPECT_TRUE(equal_up_to_contraction(m.rotation, ab.rotation, tol<T>(1)));
        EXPECT_TRUE(equal_up_to_contraction(m.translation, ab.translation, tol<T>(2) * scale));
    }
    EXPECT_LE(worst_apply, tol<T>(8));
    EXPECT_LE(worst_assoc, tol<T>(8));
}

TYPED_TEST(Rigid, inverse_undoes_the_motion) {
    using T = TypeParam;
    for (const rigid<T>& r : random_rigids<T>(300, 23)) {
        const T scale = T(1) + gyro::length(r.translation);
        const rigid<T> a = r * inverse(r), b = inverse(r) * r;
        EXPECT_TRUE(gyro::same_rotation(a.rotation, quat<T>::identity(), tol<T>(8)));
        EXPECT_TRUE(gyro::same_rotation(b.rotation, quat<T>::identity(), tol<T>(8)));
        EXPECT_LE(gyro::length(b.translation), tol<T>(8) * scale);
        EXPECT_LE(gyro::length(a.translation), tol<T>(8) * scale);
        const vec3<T> p{T(0.5), T(-1), T(2)};
        EXPECT_LE(vec_error(transform_point(inverse(r), transform_point(r, p)), p),
                  tol<T>(8) * (scale + T(3)));
    }
}

TYPED_TEST(Rigid, q_and_minus_q_give_the_same_motion) {
    using T = TypeParam;
    for (const rigid<T>& r : random_rigids<T>(100, 24)) {
        const rigid<T> n = rigid<T>::from_rotation_translation(-r.rotation, r.translation);
        const vec3<T> p{T(1), T(-2), T(0.25)};
        EXPECT_EQ(transform_point(n, p), transform_point(r, p)); // the matrix is quadratic in q
        EXPECT_EQ(to_matrix4(n), to_matrix4(r));
        EXPECT_TRUE(same_rigid(n, r));
        EXPECT_EQ(to_rigid(to_matrix4(n)), to_rigid(to_matrix4(r)));
        EXPECT_TRUE(same_rigid(sclerp(n, r, T(0.3)), sclerp(r, r, T(0.3)), tol<T>(16)));
        const rigid<T> other = random_rigids<T>(1, 99)[0];
        EXPECT_TRUE(same_rigid(sclerp(other, n, T(0.4)), sclerp(other, r, T(0.4)), tol<T>(16)));
        EXPECT_TRUE(
            same_rigid(interpolate(other, n, T(0.4)), interpolate(other, r, T(0.4)), tol<T>(16)));
    }
}

TYPED_TEST(Rigid, matrix_round_trip_gives_the_canonical_motion) {
    using T = TypeParam;
    for (const rigid<T>& r : random_rigids<T>(300, 25)) {
        const mat4<T> m = to_matrix4(r);
        EXPECT_EQ(m.row(3), (vec4<T>{0, 0, 0, 1}));
        EXPECT_EQ(m.column(3).xyz(), r.translation);
        const rigid<T> back = to_rigid(m);
        EXPECT_FALSE(back.rotation.w < T(0));
        EXPECT_EQ(back.translation, r.translation);
        EXPECT_TRUE(gyro::same_rotation(back.rotation, r.rotation, tol<T>(targets<T>::to_quat)));
        const auto t = try_to_rigid(m);
        ASSERT_TRUE(t.has_value());
        EXPECT_EQ(*t, back);
        // to_matrix4 is a homomorphism: to_matrix4(a·b) = to_matrix4(a)·to_matrix4(b) up to rounding.
        const rigid<T> s = random_rigids<T>(1, 7)[0];
        const mat4<T> p = to_matrix4(r * s), q = to_matrix4(r) * to_matrix4(s);
        for (int i = 0; i < 16; ++i)
            EXPECT_LE(std::fabs(p.e[i] - q.e[i]), tol<T>(16) * (T(1) + gyro::length(r.translation) +
                                                                gyro::length(s.translation)));
    }
}

TYPED_TEST(Rigid, try_to_rigid_rejects_scale_shear_reflection_projection_and_nan) {
    using T = TypeParam;
    const mat4<T> good = to_matrix4(random_rigids<T>(1, 26)[0]);
    ASSERT_TRUE(try_to_rigid(good).has_value());
    mat4<T> scaled = good, sheared = good, reflected = good, projective = good, nan = good;
    for (int r = 0; r < 3; ++r)
        scaled(r, 0) *= T(1.001);
    sheared(0, 1) += T(0.01);
    for (int r = 0; r < 3; ++r)
        reflected(r, 2) = -reflected(r, 2);
    projective(3, 2) = T(-1);
    nan(1, 3) = std::numeric_limits<T>::quiet_NaN();
    EXPECT_FALSE(try_to_rigid(scaled).has_value());
    EXPECT_FALSE(try_to_rigid(sheared).has_value());
    EXPECT_FALSE(try_to_rigid(reflected).has_value());
    EXPECT_FALSE(try_to_rigid(projective).has_value());
    EXPECT_FALSE(try_to_rigid(nan).has_value());
    EXPECT_TRUE(try_to_rigid(scaled, T(0.01)).has_value()); // the tolerance is the caller's
    const rigid<T> p = to_rigid(projective);
    EXPECT_TRUE(std::isnan(p.rotation.w) && std::isnan(p.translation.x));
}

TYPED_TEST(Rigid, transform_point_composition_and_inverse_are_accurate) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        using R = ref_t<T>;
        const auto rs = random_rigids<T>(property_cases(2000), 27);
        const auto ps = random_vectors<T>(rs.size(), 28, -1, 1);
        auto sp = make_stats<T>("rigid transform_point, error / (|p| + |t|)");
        auto sc = make_stats<T>("rigid compose, translation / max(1, |t|)");
        auto si = make_stats<T>("rigid inverse, translation / max(1, |t|)");
        for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
            const rrigid<R> ra = promote(rs[i]), rb = promote(rs[i + 1]);
            const rvec3<R> rp = promote(ps[i]);
            const R scale = norm(rp) + norm(ra.t);
            sp.add(
                static_cast<double>(norm(promote(transform_point(rs[i], ps[i])) - apply(ra, rp)) /
                                    (scale * R(gyro::epsilon<T>()))));
            const auto ec = rigid_error(rs[i] * rs[i + 1], ra * rb);
            EXPECT_LE(ec.first, 6.0);
            sc.add(ec.second);
            const auto ei = rigid_error(inverse(rs[i]), inverse(ra));
            EXPECT_LE(ei.first, 1.0);
            si.add(ei.second);
        }
        expect_within(sp, 3.0);
        expect_within(sc, 6.0);
        expect_within(si, 3.0);
    }
}

TYPED_TEST(Rigid, sclerp_is_exact_at_the_ends_and_follows_the_reference_screw) {
    using T = TypeParam;
    const auto rs = random_rigids<T>(property_cases(400), 29);
    auto st = make_stats<T>("rigid sclerp translation / max(1, |t_a|, |t_b|)");
    auto sr = make_stats<T>("rigid sclerp rotation distance");
    const T ts[] = {T(0.125), T(0.3), T(0.5), T(0.7), T(0.96875)};
    for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
        const rigid<T>&a = rs[i], &b = rs[i + 1];
        EXPECT_EQ(sclerp(a, b, T(0)), a);
        EXPECT_EQ(sclerp(a, b, T(1)), b);
        if constexpr (have_reference<T>) {
            using R = ref_t<T>;
            for (const T t : ts) {
                const R scale =
                    rm::max_of(norm(promote(a.translation)), norm(promote(b.translation)));
                const auto e =
                    rigid_error(sclerp(a, b, t), rsclerp(promote(a), promote(b), R(t)), scale);
                sr.add(e.first);
                st.add(e.second);
            }
        }
    }
    if constexpr (have_reference<T>) {
        expect_within(sr, 8.0);
        expect_within(st, 8.0);
    }
}

TYPED_TEST(Rigid, sclerp_moves_at_constant_twist_and_is_a_line_at_screw_angle_zero) {
    using T = TypeParam;
    for (const rigid<T>& b : random_rigids<T>(50, 30)) {
        const rigid<T> a = random_rigids<T>(1, 31)[0];
        // Equal steps: the motion from t_k to t_k+1 is the same for every k.
        const int n = 8;
        const rigid<T> step0 = inverse(sclerp(a, b, T(0))) * sclerp(a, b, T(1) / T(n));
        for (int k = 1; k < n; ++k) {
            const rigid<T> step =
                inverse(sclerp(a, b, T(k) / T(n))) * sclerp(a, b, T(k + 1) / T(n));
            EXPECT_TRUE(same_rigid(step, step0, tol<T>(64)));
        }
        // Same rotation: the straight line.
        const rigid<T> c = rigid<T>::from_rotation_translation(a.rotation, b.translation);
        const rigid<T> h = sclerp(a, c, T(0.25));
        EXPECT_EQ(h.rotation, a.rotation);
        const vec3<T> line = a.translation + T(0.25) * (b.translation - a.translation);
        EXPECT_LE(vec_error(h.translation, line),
                  tol<T>(8) * (T(1) + gyro::length(a.translation) + gyro::length(b.translation)));
    }
    // A half turn about z through the point (1, 0, 0), with a pitch: the midpoint is the quarter turn.
    const quat<T> half = quat<T>::from_wxyz(T(0), T(0), T(0), T(1));
    const rigid<T> b = rigid<T>::from_rotation_translation(half, {T(2), T(0), T(4)});
    const rigid<T> mid = sclerp(rigid<T>::identity(), b, T(0.5));
    EXPECT_TRUE(gyro::same_rotation(
        mid.rotation, quat<T>::from_axis_angle({0, 0, 1}, gyro::pi<T> / 2), tol<T>(4)));
    EXPECT_LE(vec_error(mid.translation, vec3<T>{T(1), T(-1), T(2)}), tol<T>(8));
}

TYPED_TEST(Rigid, interpolate_is_slerp_and_lerp) {
    using T = TypeParam;
    const auto rs = random_rigids<T>(100, 32);
    for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
        const rigid<T>&a = rs[i], &b = rs[i + 1];
        EXPECT_EQ(interpolate(a, b, T(0)), a);
        EXPECT_EQ(interpolate(a, b, T(1)).translation, b.translation);
        EXPECT_TRUE(same_rigid(interpolate(a, b, T(1)), b));
        const rigid<T> m = interpolate(a, b, T(0.375));
        // Within a rounding (FMA contraction may fuse the two inlined copies differently).
        EXPECT_LE(gyro::norm(m.rotation - gyro::slerp(a.rotation, b.rotation, T(0.375))),
                  tol<T>(2));
        EXPECT_LE(vec_error(m.translation, T(0.625) * a.translation + T(0.375) * b.translation),
                  tol<T>(2) * (gyro::length(a.translation) + gyro::length(b.translation)));
    }
}

TYPED_TEST(RigidGlm, matrix_and_points_agree_with_glm) {
    using T = TypeParam;
    using gm4 = glm::mat<4, 4, T>;
    for (const rigid<T>& r : random_rigids<T>(300, 33)) {
        const gm4 g = glm::translate(gm4(T(1)), gyro::to_glm(r.translation)) *
                      glm::mat4_cast(gyro::to_glm(r.rotation));
        const mat4<T> m = to_matrix4(r);
        const T scale = T(1) + gyro::length(r.translation);
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k)
                EXPECT_LE(std::fabs(m(k, c) - g[c][k]), tol<T>(4) * scale); // GLM: 1 − 2(y² + z²)
        const vec3<T> p{T(0.5), T(-2), T(1.5)};
        const vec4<T> gp = gyro::from_glm(g * gyro::to_glm(vec4<T>{p, T(1)}));
        EXPECT_LE(vec_error(gp.xyz(), transform_point(r, p)), tol<T>(16) * scale);
        const rigid<T> back = to_rigid(gyro::from_glm(g));
        EXPECT_TRUE(same_rigid(back, r, tol<T>(8)));
    }
}

TYPED_TEST(RigidGlm, interpolate_agrees_with_glm_slerp_and_mix) {
    using T = TypeParam;
    const auto rs = random_rigids<T>(200, 34);
    for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
        const rigid<T>&a = rs[i], &b = rs[i + 1];
        const T t = T(0.3);
        const rigid<T> m = interpolate(a, b, t);
        const quat<T> gq =
            gyro::from_glm(glm::slerp(gyro::to_glm(a.rotation), gyro::to_glm(b.rotation), t));
        const vec3<T> gt =
            gyro::from_glm(glm::mix(gyro::to_glm(a.translation), gyro::to_glm(b.translation), t));
        EXPECT_TRUE(gyro::same_rotation(m.rotation, gq, tol<T>(8)));
        EXPECT_LE(vec_error(m.translation, gt),
                  tol<T>(4) * (T(1) + gyro::length(a.translation) + gyro::length(b.translation)));
    }
}

// GLM's errors on the same inputs, for docs/rigid.md's accuracy table (loose bounds: GLM is the
// cross-check here, not under test).
TYPED_TEST(RigidGlm, glm_errors_on_the_same_inputs_are_measured_for_the_docs) {
    using T = TypeParam;
    using R = ref_t<T>;
    using gm4 = glm::mat<4, 4, T>;
    const auto rs = random_rigids<T>(property_cases(2000), 27);
    const auto ps = random_vectors<T>(rs.size(), 28, -1, 1);
    auto sm = make_stats<T>("GLM translate*mat4_cast*p, error / (|p| + |t|)");
    auto sc = make_stats<T>("GLM mat4 compose then to_rigid, translation / max(1, |t|)");
    auto si = make_stats<T>("GLM inverse(mat4) translation / max(1, |t|)");
    for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
        const rrigid<R> ra = promote(rs[i]), rb = promote(rs[i + 1]);
        const gm4 ga = glm::translate(gm4(T(1)), gyro::to_glm(rs[i].translation)) *
                       glm::mat4_cast(gyro::to_glm(rs[i].rotation));
        const gm4 gb = glm::translate(gm4(T(1)), gyro::to_glm(rs[i + 1].translation)) *
                       glm::mat4_cast(gyro::to_glm(rs[i + 1].rotation));
        const vec4<T> gp = gyro::from_glm(ga * gyro::to_glm(vec4<T>{ps[i], T(1)}));
        const rvec3<R> rp = promote(ps[i]);
        sm.add(static_cast<double>(norm(promote(gp.xyz()) - apply(ra, rp)) /
                                   ((norm(rp) + norm(ra.t)) * R(gyro::epsilon<T>()))));
        const vec4<T> gt = gyro::from_glm((ga * gb)[3]);
        const rrigid<R> rab = ra * rb;
        sc.add(static_cast<double>(norm(promote(gt.xyz()) - rab.t) /
                                   (rm::max_of(R(1), norm(rab.t)) * R(gyro::epsilon<T>()))));
        const vec4<T> gi = gyro::from_glm(glm::inverse(ga)[3]);
        const rrigid<R> ri = inverse(ra);
        si.add(static_cast<double>(norm(promote(gi.xyz()) - ri.t) /
                                   (rm::max_of(R(1), norm(ri.t)) * R(gyro::epsilon<T>()))));
    }
    expect_within(sm, 64.0);
    expect_within(sc, 64.0);
    expect_within(si, 1024.0);
}

} // namespace
