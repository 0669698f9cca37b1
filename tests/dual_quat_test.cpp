// Unit tests of gyro/dual_quat.hpp: the product (b first), inverse, normalize, the conversions to
// and from rigid motions and screws, sclerp and dual-quaternion linear blending.
// - Value for value against GLM's gtx/dual_quaternion: glm::dualquat(q, t) (bit for bit without
//   contraction), operator*, inverse, normalize, lerp (DLB of two), mat3x4_cast, dualquat_cast.
// - Against the long double/__float128 reference (support/rigid_reference.hpp): the round trip
//   through a dual quaternion, the blend of several poses.
// - Laws: from_rigid/to_rigid round trip, the product is rigid composition, (r, d) ≡ (−r, −d),
//   blend of one pose is that pose, sclerp exact at 0 and 1, to_screw/from_screw round trip.
#include <gyro/dual_quat.hpp>
#include <gyro/interop/glm.hpp>

#include "support/contraction.hpp"
#include "support/property.hpp"
#include "support/reference.hpp"
#include "support/rigid_reference.hpp"
#include "support/rigid_samples.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <glm/glm.hpp>
#include <glm/gtx/norm.hpp> // before dual_quaternion.hpp: its mat3x4_cast calls length2 unqualified
#include <glm/gtx/dual_quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::dual_quat;
using gyro::quat;
using gyro::rigid;
using gyro::screw;
using gyro::vec3;

template <class T> class DualQuat : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(DualQuat, scalar_types, );
template <class T> class DualQuatGlm : public ::testing::Test {};
using glm_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(DualQuatGlm, glm_types, );

template <class T> T vec_error(vec3<T> a, vec3<T> b) { return gyro::length(a - b); }
template <class T> T quat_error(quat<T> a, quat<T> b) { return gyro::norm(a - b); }
template <class T> T dq_error(const dual_quat<T>& a, const dual_quat<T>& b) {
    return std::fmax(quat_error(a.real, b.real), quat_error(a.dual, b.dual));
}
template <class T> glm::tdualquat<T, glm::defaultp> to_glm_dq(const dual_quat<T>& q) {
    return glm::tdualquat<T, glm::defaultp>(gyro::to_glm(q.real), gyro::to_glm(q.dual));
}
template <class T> dual_quat<T> from_glm_dq(const glm::tdualquat<T, glm::defaultp>& g) {
    return dual_quat<T>::from_real_dual(gyro::from_glm(g.real), gyro::from_glm(g.dual));
}
template <class T> T scale_of(const rigid<T>& r) { return T(1) + gyro::length(r.translation); }

TYPED_TEST(DualQuat, identity_and_construction) {
    using T = TypeParam;
    const dual_quat<T> i = dual_quat<T>::identity();
    EXPECT_EQ(i, dual_quat<T>{});
    EXPECT_EQ(i.real, quat<T>::identity());
    EXPECT_EQ(i.dual, (quat<T>::from_wxyz(0, 0, 0, 0)));
    EXPECT_EQ(to_rigid(i), rigid<T>::identity());
    // A pure translation (1, ½(0, t)).
    const dual_quat<T> t = from_rigid(rigid<T>::from_rotation_translation({}, {2, 4, 6}));
    EXPECT_EQ(t.dual, (quat<T>::from_wxyz(0, 1, 2, 3)));
    EXPECT_EQ(transform_point(t, vec3<T>{1, 1, 1}), (vec3<T>{3, 5, 7}));
}

TYPED_TEST(DualQuat, round_trip_product_and_inverse_follow_the_rigid_motions) {
    using T = TypeParam;
    const auto rs = random_rigids<T>(300, 41);
    for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
        const rigid<T>&a = rs[i], &b = rs[i + 1];
        const dual_quat<T> da = from_rigid(a), db = from_rigid(b);
        const rigid<T> back = to_rigid(da);
        EXPECT_EQ(back.rotation, a.rotation); // the sign is kept
        EXPECT_LE(vec_error(back.translation, a.translation), tol<T>(4) * scale_of(a));
        EXPECT_TRUE(same_rigid(to_rigid(da * db), a * b, tol<T>(16)));
        const vec3<T> p{T(0.25), T(1), T(-0.5)};
        EXPECT_LE(vec_error(transform_point(da, p), transform_point(a, p)),
                  tol<T>(8) * (scale_of(a) + T(2)));
        const dual_quat<T> e = da * inverse(da);
        EXPECT_LE(dq_error(e, dual_quat<T>::identity()), tol<T>(8) * scale_of(a));
        EXPECT_TRUE(same_rigid(to_rigid(inverse(da)), inverse(a), tol<T>(16)));
        dual_quat<T> m = da;
        m *= db;
        EXPECT_EQ(m, da * db);
        // (r, d) ≡ (−r, −d): the same motion.
        EXPECT_LE(vec_error(transform_point(-da, p), transform_point(da, p)),
                  tol<T>(4) * (scale_of(a) + T(2)));
        EXPECT_TRUE(same_rigid(to_rigid(-da), a, tol<T>(8)));
    }
}

TYPED_TEST(DualQuat, normalize_gives_a_unit_real_part_and_an_orthogonal_dual_part) {
    using T = TypeParam;
    for (const rigid<T>& r : random_rigids<T>(200, 42)) {
        const dual_quat<T> d = from_rigid(r);
        dual_quat<T> bent = T(2.5) * d;
        bent.dual = bent.dual + T(0.01) * bent.real; // not orthogonal any more
        const dual_quat<T> n = normalize(bent);
        EXPECT_LE(std::fabs(gyro::norm(n.real) - T(1)), tol<T>(2));
        EXPECT_LE(std::fabs(dot(n.real, n.dual)), tol<T>(4) * scale_of(r));
        EXPECT_LE(dq_error(n, d), tol<T>(8) * scale_of(r));
    }
}

TYPED_TEST(DualQuat, blend_of_one_pose_is_that_pose_and_ignores_the_sign) {
    using T = TypeParam;
    const auto rs = random_rigids<T>(100, 43);
    for (std::size_t i = 0; i + 2 < rs.size(); ++i) {
        const dual_quat<T> d[3] = {from_rigid(rs[i]), from_rigid(rs[i + 1]), from_rigid(rs[i + 2])};
        const T one[1] = {T(1)};
        EXPECT_LE(dq_error(blend(d, one, 1), d[0]), tol<T>(4) * scale_of(rs[i]));
        const T w3[3] = {T(0.5), T(0.375), T(0.125)};
        const dual_quat<T> b = blend(d, w3, 3);
        const dual_quat<T> flipped[3] = {d[0], -d[1], d[2]};
        EXPECT_LE(dq_error(blend(flipped, w3, 3), b), tol<T>(4) * T(10));
        EXPECT_LE(std::fabs(gyro::norm(b.real) - T(1)), tol<T>(2));
        // Only the ratios of the weights matter.
        const T w3x[3] = {T(4), T(3), T(1)};
        EXPECT_LE(dq_error(blend(d, w3x, 3), b), tol<T>(8) * T(10));
        // Two equal poses blend to that pose.
        const dual_quat<T> same2[2] = {d[1], -d[1]};
        const T w2[2] = {T(0.25), T(0.75)};
        EXPECT_LE(dq_error(blend(same2, w2, 2), d[1]), tol<T>(4) * scale_of(rs[i + 1]));
    }
}

TYPED_TEST(DualQuat, blend_is_accurate_against_the_reference) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        using R = ref_t<T>;
        const auto rs = random_rigids<T>(property_cases(1000), 44);
        auto st = make_stats<T>("dual_quat blend of 4, max component error / max(1, |t|)");
        for (std::size_t i = 0; i + 3 < rs.size(); i += 4) {
            dual_quat<T> d[4];
            rquat<R> rr{0, 0, 0, 0}, rd{0, 0, 0, 0};
            const T w[4] = {T(0.4), T(0.3), T(0.2), T(0.1)};
            R scale = 1;
            for (int k = 0; k < 4; ++k) {
                d[k] = from_rigid(rs[i + std::size_t(k)]);
                const rquat<R> pr = promote(d[k].real), pd = promote(d[k].dual);
                const R s = dot(promote(d[0].real), pr) < 0 ? R(-1) : R(1);
                rr = rr + (s * R(w[k])) * pr;
                rd = rd + (s * R(w[k])) * pd;
                scale = rm::max_of(scale, norm(promote(rs[i + std::size_t(k)].translation)));
            }
            const R n = norm(rr);
            rr = (R(1) / n) * rr;
            rd = (R(1) / n) * rd;
            rd = rd - dot(rr, rd) * rr;
            const dual_quat<T> b = blend(d, w, 4);
            const R e = rm::max_of(norm(promote(b.real) - rr), norm(promote(b.dual) - rd));
            st.add(static_cast<double>(e / (scale * R(gyro::epsilon<T>()))));
        }
        expect_within(st, 4.0);
    }
}

TYPED_TEST(DualQuat, sclerp_is_exact_at_the_ends_and_is_the_rigid_screw) {
    using T = TypeParam;
    const auto rs = random_rigids<T>(100, 45);
    for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
        const dual_quat<T> a = from_rigid(rs[i]), b = from_rigid(rs[i + 1]);
        EXPECT_EQ(sclerp(a, b, T(0)), a);
        EXPECT_EQ(sclerp(a, b, T(1)), b);
        const dual_quat<T> m = sclerp(a, b, T(0.4));
        EXPECT_TRUE(same_rigid(to_rigid(m), sclerp(rs[i], rs[i + 1], T(0.4)), tol<T>(16)));
        EXPECT_TRUE(same_rigid(to_rigid(sclerp(a, -b, T(0.4))), to_rigid(m), tol<T>(16)));
    }
}

TYPED_TEST(DualQuat, screw_round_trip_and_the_screws_of_simple_motions) {
    using T = TypeParam;
    for (const rigid<T>& r : random_rigids<T>(200, 46)) {
        const dual_quat<T> d = from_rigid(r);
        const screw<T> s = to_screw(d);
        EXPECT_GE(s.angle, T(0));
        EXPECT_LE(s.angle, gyro::pi<T>);
        EXPECT_LE(std::fabs(gyro::length(s.axis) - T(1)), tol<T>(2));
        EXPECT_LE(std::fabs(dot(s.point, s.axis)), tol<T>(64) * (T(1) + gyro::length(s.point)));
        // Near-zero random angles make the point far away: scale by it.
        const T scale = scale_of(r) + gyro::length(s.point);
        EXPECT_TRUE(same_rigid(to_rigid(from_screw(s)), r, tol<T>(64) * scale));
        const screw<T> sn = to_screw(-d);
        EXPECT_EQ(sn.angle, s.angle);
        EXPECT_EQ(sn.axis, s.axis);
    }
    // Pure translation: angle 0, axis along t, pitch ‖t‖, point 0.
    const screw<T> p = to_screw(from_rigid(rigid<T>::from_rotation_translation({}, {0, 3, 4})));
    EXPECT_EQ(p.angle, T(0));
    EXPECT_EQ(p.pitch, T(5));
    EXPECT_EQ(p.axis, (vec3<T>{0, T(3) / T(5), T(4) / T(5)}));
    EXPECT_EQ(p.point, vec3<T>{});
    EXPECT_EQ(to_rigid(from_screw(p)).translation, (vec3<T>{0, 3, 4}));
    // A quarter turn about the z axis through (1, 0, 0), advancing 2 along it.
    screw<T> q;
    q.axis = {0, 0, 1};
    q.angle = gyro::pi<T> / 2;
    q.pitch = 2;
    q.point = {1, 0, 0};
    const rigid<T> m = to_rigid(from_screw(q));
    EXPECT_LE(vec_error(transform_point(m, vec3<T>{1, 0, 0}), vec3<T>{1, 0, 2}), tol<T>(8));
    EXPECT_LE(vec_error(transform_point(m, vec3<T>{2, 0, 0}), vec3<T>{1, 1, 2}), tol<T>(8));
    const screw<T> back = to_screw(from_screw(q));
    EXPECT_LE(std::fabs(back.angle - q.angle), tol<T>(4));
    EXPECT_LE(std::fabs(back.pitch - q.pitch), tol<T>(8));
    EXPECT_LE(vec_error(back.point, q.point), tol<T>(8));
}

TYPED_TEST(DualQuatGlm, construction_product_inverse_and_normalize_agree_with_glm) {
    using T = TypeParam;
    const auto rs = random_rigids<T>(300, 47);
    for (std::size_t i = 0; i + 1 < rs.size(); ++i) {
        const rigid<T>&a = rs[i], &b = rs[i + 1];
        const dual_quat<T> da = from_rigid(a), db = from_rigid(b);
        const glm::tdualquat<T, glm::defaultp> ga(gyro::to_glm(a.rotation),
                                                  gyro::to_glm(a.translation));
        const dual_quat<T> g = from_glm_dq(ga);
        EXPECT_EQ(g.real, da.real);
        EXPECT_TRUE(equal_up_to_contraction(g.dual, da.dual, tol<T>(4) * scale_of(a)));
        const dual_quat<T> gp = from_glm_dq(to_glm_dq(da) * to_glm_dq(db));
        // GLM's quaternion product sums in another order (its cross-product form).
        EXPECT_LE(quat_error(gp.real, (da * db).real), tol<T>(4));
        EXPECT_LE(quat_error(gp.dual, (da * db).dual), tol<T>(8) * (scale_of(a) + scale_of(b)));
        EXPECT_LE(dq_error(from_glm_dq(glm::inverse(to_glm_dq(da))), inverse(da)),
                  tol<T>(4) * scale_of(a));
        const dual_quat<T> big = T(3) * da;
        EXPECT_LE(dq_error(from_glm_dq(glm::normalize(to_glm_dq(big))), normalize(big)),
                  tol<T>(4) * scale_of(a));
        // DLB of two poses is GLM's lerp, normalized: the same real part and the same motion (GLM
        // leaves the dual part's component along the real part, which moves nothing).
        const T w[2] = {T(0.75), T(0.25)};
        const dual_quat<T> pair[2] = {da, db};
        const dual_quat<T> gl =
            from_glm_dq(glm::normalize(glm::lerp(to_glm_dq(da), to_glm_dq(db), T(0.25))));
        const dual_quat<T> mine = blend(pair, w, 2);
        EXPECT_LE(quat_error(mine.real, gl.real), tol<T>(4));
        EXPECT_LE(vec_error(to_rigid(mine).translation, to_rigid(gl).translation),
                  tol<T>(8) * (scale_of(a) + scale_of(b)));
    }
}

TYPED_TEST(DualQuatGlm, matrix_casts_agree_with_glm) {
    using T = TypeParam;
    for (const rigid<T>& r : random_rigids<T>(300, 48)) {
        const dual_quat<T> d = from_rigid(r);
        const glm::mat<3, 4, T> g = glm::mat3x4_cast(to_glm_dq(d)); // rows of [R t]
        const gyro::mat4<T> m = to_matrix4(to_rigid(d));
        for (int row = 0; row < 3; ++row)
            for (int c = 0; c < 4; ++c)
                EXPECT_LE(std::fabs(g[row][c] - m(row, c)), tol<T>(8) * scale_of(r));
        const dual_quat<T> back = from_glm_dq(glm::dualquat_cast(g));
        EXPECT_TRUE(same_rigid(to_rigid(back), r, tol<T>(16)));
    }
}

} // namespace
