// axis_angle.hpp and the rotation-vector maps against GLM 0.9.9.8: glm::angleAxis, glm::angle,
// glm::axis and gtx/rotate_vector's glm::rotate(v, angle, normal), value for value where GLM is
// accurate, and both against the higher-precision reference where it is not. The [gyro-accuracy]
// lines named "glm ..." are the GLM columns of the table in docs/conversions.md.
//
// What GLM does differently (and where it is wrong):
// - angleAxis(angle, axis) assumes a unit axis (no normalization) and never flips the sign: it is
//   gyro's quat::from_axis_angle, not to_quat(axis_angle) (which returns w ≥ 0).
// - angle(q) is 2·acos(w) in [0, 2π] for |w| ≤ cos(½), but 2·asin(‖u‖) (ignoring the sign of w)
//   above: q and −q can get different angles. gyro: [0, π], q and −q alike.
// - axis(q) = u/√(1 − w²): for small angles 1 − w² cancels and the axis is wrong — not unit, or
//   (0, 0, 1) once w rounds to 1 (double: below ~2e-8 rad; float: below ~5e-4 rad). gyro divides by
//   ‖u‖ and is right to 1ε at every angle.
#include <gyro/axis_angle.hpp>

#include "support/conversions_reference.hpp"
#include "support/glm_compat.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/rotate_vector.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace gyro;
using namespace gyro_test;

template <class T> class AxisAngleGlm : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(AxisAngleGlm, Scalars, );

constexpr std::size_t cases = 20000;

template <class T, class R> double component_error(quat<T> q, rquat<R> r) {
    const R d[4] = {promote(q.w) - r.w, promote(q.x) - r.x, promote(q.y) - r.y, promote(q.z) - r.z};
    R worst = 0;
    for (const R x : d)
        worst = rm::max_of(worst, rm::abs(x));
    return in_eps<T>(worst);
}
template <class T> T max_component_difference(quat<T> a, quat<T> b) {
    return gyro_test::nan_max(
        {std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

TYPED_TEST(AxisAngleGlm, angle_axis_is_from_axis_angle_value_for_value) {
    using T = TypeParam;
    const auto axes = random_unit_vectors<T>(cases, 301);
    const auto angles = random_scalars<T>(cases, -12.6L, 12.6L, 302);
    auto gyro_err = make_stats<T>("gyro to_quat(axis_angle) components (unit axes)");
    auto glm_err = make_stats<T>("glm angleAxis components (unit axes, canonicalized)");
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const quat<T> g = from_glm(glm::angleAxis(angles[i], to_glm(axes[i])));
        const quat<T> ours = quat<T>::from_axis_angle(axes[i], angles[i]);
        // Same half-angle formula; gyro also normalizes the axis (one more rounding, ≤ 1ε).
        ASSERT_LE(max_component_difference(g, ours), T(2) * epsilon<T>()) << describe(axes[i]);
        EXPECT_EQ(to_quat(axis_angle<T>{axes[i], angles[i]}), gyro::detail::canonical(ours));
        if constexpr (have_reference<T>) {
            const auto pa = promote(axes[i]);
            const auto pt = promote(angles[i]);
            const auto s = rm::sin(pt / 2) / norm(pa);
            const auto r =
                canonical(rquat<ref_t<T>>{rm::cos(pt / 2), s * pa.x, s * pa.y, s * pa.z});
            gyro_err.add(component_error(to_quat(axis_angle<T>{axes[i], angles[i]}), r));
            glm_err.add(component_error(gyro::detail::canonical(g), r));
        }
    }
    if constexpr (have_reference<T>) {
        gyro_err.print();
        glm_err.print();
        EXPECT_TRUE(gyro_err.within(1.5)) << gyro_err.summary();
    }
}

TYPED_TEST(AxisAngleGlm, angle_axis_needs_a_unit_axis_and_gyro_does_not) {
    using T = TypeParam;
    const vec3<T> axis{0, 0, 2};
    const quat<T> g = from_glm(glm::angleAxis(T(1), to_glm(axis)));
    GYRO_EXPECT_GLM_DEFECT(norm(g) >
                           T(1.2)); // GLM: √(cos²½ + 4 sin²½) = 1.30, not a unit quaternion
    EXPECT_LE(std::abs(norm(to_quat(axis_angle<T>{axis, T(1)})) - T(1)), T(2) * epsilon<T>());
}

TYPED_TEST(AxisAngleGlm, glm_angle_agrees_on_canonical_quaternions_and_gyro_is_within_target) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto gyro_err = make_stats<T>("gyro to_axis_angle(q).angle", "ulp");
    auto glm_err = make_stats<T>("glm angle(q), w >= 0", "ulp");
    std::vector<quat<T>> qs = random_unit_quats<T>(cases, 303);
    for (const auto& q : edge_unit_quats<T>())
        qs.push_back(q);
    for (const auto& q0 : qs) {
        const quat<T> q = gyro::detail::canonical(q0); // GLM's angle is in [0, 2π]: compare w ≥ 0
        const auto r = angle(promote(q));
        gyro_err.add(ulp_error(to_axis_angle(q).angle, r), [&] { return describe(q); });
        glm_err.add(ulp_error(glm::angle(to_glm(q)), r), [&] { return describe(q); });
    }
    gyro_err.print();
    glm_err.print();
    EXPECT_TRUE(gyro_err.within(3.0)) << gyro_err.summary();
    // GLM's 2·acos(w) for w < 0 is the long way round (> π): gyro returns the canonical angle.
    const quat<T> q = quat<T>::from_axis_angle({0, 0, 1}, T(4)); // w = cos 2 < 0
    GYRO_EXPECT_GLM_DEFECT(glm::angle(to_glm(q)) > pi<T>);
    EXPECT_NEAR(static_cast<double>(to_axis_angle(q).angle), static_cast<double>(two_pi<T> - T(4)),
                4 * static_cast<double>(epsilon<T>()));
}

TYPED_TEST(AxisAngleGlm, glm_axis_is_wrong_for_small_angles_and_gyro_is_right) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto gyro_err = make_stats<T>("gyro to_axis_angle(q).axis, angles 1e-12..1");
    auto glm_err = make_stats<T>("glm axis(q), angles 1e-12..1");
    const auto axes = random_unit_vectors<T>(cases, 304);
    const auto exps = random_scalars<long double>(cases, -12, 0, 305);
    double glm_worst_small = 0;
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const T theta = static_cast<T>(std::pow(10.0L, exps[i]));
        const quat<T> q = quat<T>::from_axis_angle(axes[i], theta);
        const auto pq = promote(q);
        const auto u = vec_part(pq);
        const auto ref_axis = (1 / norm(u)) * u;
        const auto where = [&] { return describe(q); };
        gyro_err.add(in_eps<T>(norm(promote(to_axis_angle(q).axis) - ref_axis)), where);
        const double e = in_eps<T>(norm(promote(from_glm(glm::axis(to_glm(q)))) - ref_axis));
        glm_err.add(e, where);
        if (theta < T(1e-4)) glm_worst_small = gyro_test::nan_max(glm_worst_small, e);
    }
    gyro_err.print();
    glm_err.print();
    EXPECT_TRUE(gyro_err.within(1.5)) << gyro_err.summary();
    // The cancellation in 1 − w²: GLM's axis is off by far more than an ε below 1e-4 rad.
    GYRO_EXPECT_GLM_DEFECT(glm_worst_small > 1000.0);
    // Once w rounds to 1, GLM gives up and returns +z; gyro keeps the axis.
    const vec3<T> x{1, 0, 0};
    const quat<T> tiny = quat<T>::from_axis_angle(x, T(1e-11));
    EXPECT_EQ(tiny.w, T(1));
    EXPECT_EQ(from_glm(glm::axis(to_glm(tiny))), (vec3<T>{0, 0, 1}));
    EXPECT_EQ(to_axis_angle(tiny).axis, x);
}

TYPED_TEST(AxisAngleGlm, glm_rotate_vector_about_an_axis_matches_rotation_axis_angle) {
    using T = TypeParam;
    const auto axes = random_unit_vectors<T>(cases, 306);
    const auto angles = random_scalars<T>(cases, -7, 7, 307);
    const auto vs = random_unit_vectors<T>(cases, 308);
    auto gyro_err = make_stats<T>("gyro rotation(axis, angle) * v, |error|/|v|");
    auto glm_err = make_stats<T>("glm rotate(v, angle, axis), |error|/|v|");
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const vec3<T> ours = rotation(axes[i], angles[i]) * vs[i];
        const vec3<T> g = from_glm(glm::rotate(to_glm(vs[i]), angles[i], to_glm(axes[i])));
        ASSERT_LE(length(ours - g), T(8) * epsilon<T>())
            << describe(axes[i]) << describe(angles[i]);
        if constexpr (have_reference<T>) {
            const auto r =
                ref_axis_angle_matrix(promote(axes[i]), promote(angles[i])) * promote(vs[i]);
            gyro_err.add(in_eps<T>(norm(promote(ours) - r)));
            glm_err.add(in_eps<T>(norm(promote(g) - r)));
        }
    }
    if constexpr (have_reference<T>) {
        gyro_err.print();
        glm_err.print();
        EXPECT_TRUE(gyro_err.within(4.0)) << gyro_err.summary();
    }
}

TYPED_TEST(AxisAngleGlm,
           glm_axis_angle_of_quat_cast_is_accurate_near_a_half_turn_but_not_canonical) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    // The GLM way to the axis-angle of a matrix: quat_cast, then axis() and angle(). Near π this is
    // as accurate as gyro (quat_cast is Shepperd's method), but quat_cast does not fix the sign of
    // w, so angle() returns the long way round (> π, axis reversed) for part of the inputs.
    // gyro's to_axis_angle(m) is canonical (angle ≤ π, sign from the skew part).
    auto gyro_err = make_stats<T>("gyro to_axis_angle(m) near pi as axis*angle", "ulp");
    auto glm_err =
        make_stats<T>("glm axis(quat_cast(m))*angle(quat_cast(m)) near pi, after w >= 0", "ulp");
    int glm_beyond_pi = 0, n = 0;
    for (const auto& a : mixed_axes())
        for (const long double d : {1e-1L, 1e-2L, 1e-4L, 1e-6L, 1e-8L, 1e-12L})
            for (const long double sign : {1.0L, -1.0L}) {
                const long double c = std::cos(d / 2), s = std::sin(d / 2);
                const mat3<T> m = matrix_of<T>(s, sign * c * a.x, sign * c * a.y, sign * c * a.z);
                const auto ref = ref_log(promote(m));
                const axis_angle<T> ours = to_axis_angle(m);
                EXPECT_LE(ours.angle, pi<T>);
                gyro_err.add(vec_ulp_error(ours.angle * ours.axis, ref),
                             [&] { return describe(m); });
                const auto raw = glm::quat_cast(to_glm(m));
                glm_beyond_pi += glm::angle(raw) > pi<T> ? 1 : 0;
                ++n;
                const auto gg = to_glm(gyro::detail::canonical(from_glm(raw)));
                const vec3<T> gv = glm::angle(gg) * from_glm(glm::axis(gg));
                glm_err.add(vec_ulp_error(gv, ref), [&] { return describe(m); });
            }
    gyro_err.print();
    glm_err.print();
    std::printf("[gyro-accuracy] glm angle(quat_cast(m)) > pi for %d of %d matrices near pi (%s)\n",
                glm_beyond_pi, n, type_name<T>());
    EXPECT_TRUE(gyro_err.within(4.0)) << gyro_err.summary();
    GYRO_EXPECT_GLM_DEFECT(glm_beyond_pi > 0);
}

} // namespace
