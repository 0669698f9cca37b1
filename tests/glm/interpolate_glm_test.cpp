// interpolate.hpp against GLM 0.9.9.8: glm::slerp, glm::mix, glm::lerp, glm::squad and
// glm::intermediate, value for value where GLM is accurate, and both against the higher-precision
// reference. The [gyro-accuracy] lines named "glm ..." are the GLM columns of docs/interpolation.md.
//
// What GLM does differently (measured here):
// - glm::slerp(a, b, t) is gyro::slerp: shortest arc, and on unit inputs it is accurate too (its
//   lerp fallback for a·b > 1 − ε and its acos cost no measurable angle: at those angles the weights
//   do not depend on the angle to first order). gyro's is more accurate (float evaluated in double)
//   and several times faster; the numbers are printed side by side.
// - glm::mix(a, b, t) is slerp without the hemisphere flip (the long way round when a·b < 0).
// - glm::lerp(a, b, t) does not normalize: its norm drops to cos(φ/2) between far-apart rotations
//   (0.29 below 1 for a half turn at t = ½). gyro::nlerp = normalize(glm::lerp(a, ±b, t)).
// - glm::squad/glm::intermediate are gyro::squad/gyro::squad_tangent for hemisphere-continuous
//   keyframes; glm::exp returns the identity below |u| < ε, so glm::intermediate snaps tiny tangent
//   corrections to zero (gyro keeps them).
#include <gyro/interpolate.hpp>

#include "support/glm_compat.hpp"
#include "support/interpolate_reference.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::quat;
using gyro::vec3;

template <class T> class InterpolateGlm : public ::testing::Test {};
using scalar_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(InterpolateGlm, scalar_types, );

template <class T> quat<T> flip_to(quat<T> a, quat<T> b) { return gyro::dot(a, b) < T(0) ? -b : b; }

TYPED_TEST(InterpolateGlm, slerp_matches_glm_slerp_and_both_are_measured_against_the_reference) {
    using T = TypeParam;
    using R = ref_t<T>;
    const auto pairs = slerp_pairs<T>(3000);
    const auto ts = slerp_params<T>(4);
    auto ours = make_stats<T>("slerp distance to reference");
    auto theirs = make_stats<T>("glm slerp distance to reference");
    auto ours_n = make_stats<T>("slerp |norm - 1|");
    auto theirs_n = make_stats<T>("glm slerp |norm - 1|");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const quat<T> a = pairs.a[i], b = pairs.b[i];
        const rquat<R> ra = promote(a), rb = shortest_end(a, b);
        for (const T t : ts) {
            const quat<T> q = gyro::slerp(a, b, t);
            const quat<T> g = from_glm(glm::slerp(to_glm(a), to_glm(b), t));
            const rquat<R> ref = normalized(ref_great_arc(ra, rb, promote(t)));
            const auto where = [&] {
                return describe(a) + " " + describe(b) + " t=" + describe(t);
            };
            // the angle criterion: the normalized point against the reference point; the norm apart
            ours.add(in_eps<T>(rotation_distance(normalized(promote(q)), ref)), where);
            // a·b within rounding of 0: both arcs are shortest; GLM is measured against the one it took
            const bool tie = std::fabs(gyro::dot(a, b)) <= tol<T>(4);
            const R dg = rotation_distance(normalized(promote(g)), ref);
            const R dg_other =
                tie ? rotation_distance(normalized(promote(g)),
                                        normalized(ref_great_arc(ra, -rb, promote(t))))
                    : dg;
            theirs.add(in_eps<T>(dg < dg_other ? dg : dg_other), where);
            ours_n.add(in_eps<T>(rm::abs(norm(promote(q)) - 1)), where);
            theirs_n.add(in_eps<T>(rm::abs(norm(promote(g)) - 1)), where);
            // value for value: the same point — unless a·b is within rounding of 0, where both arcs
            // are shortest and GLM's dot (summed in another order, or contracted) may pick the other
            if (std::fabs(gyro::dot(a, b)) > tol<T>(4)) {
                EXPECT_LE(gyro::angle(q, g), tol<T>(8)) << where();
                EXPECT_GE(gyro::dot(q, g), T(0)) << where();
            }
        }
    }
    theirs.print();
    theirs_n.print();
    expect_within(ours, targets<T>::slerp_angle);
    expect_within(ours_n, targets<T>::slerp_norm);
    EXPECT_LE(ours.max(), theirs.max());
}

TYPED_TEST(InterpolateGlm, mix_is_slerp_without_the_flip) {
    using T = TypeParam;
    const auto pairs = slerp_pairs<T>(1000, 9);
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const quat<T> a = pairs.a[i], b = pairs.b[i];
        if (gyro::dot(a, b) < T(0.01) && gyro::dot(a, b) > T(-0.01)) continue;
        for (const T t : {T(0.2), T(0.5), T(0.9)}) {
            const quat<T> g = from_glm(glm::mix(to_glm(a), to_glm(b), t));
            if (gyro::dot(a, b) >= T(0)) {
                EXPECT_LE(gyro::angle(gyro::slerp(a, b, t), g), tol<T>(8));
                EXPECT_GE(gyro::dot(gyro::slerp(a, b, t), g), T(0));
            } else if (gyro::dot(a, b) > T(-0.9)) {
                // mix goes the long way: the 4-D angle from a grows as t·acos(a·b) > t·π/2
                const T along =
                    std::acos(gyro_test::nan_max(T(-1), std::min(T(1), gyro::dot(a, g))));
                GYRO_EXPECT_NEAR(along, t * std::acos(gyro::dot(a, b)), tol<T>(8));
            }
        }
    }
}

TYPED_TEST(InterpolateGlm, nlerp_is_normalized_glm_lerp_and_glm_lerp_loses_the_norm) {
    using T = TypeParam;
    const auto pairs = slerp_pairs<T>(1000, 9);
    T worst_lerp_norm = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const quat<T> a = pairs.a[i], b = flip_to(pairs.a[i], pairs.b[i]);
        for (const T t : {T(0), T(0.3), T(0.5), T(1)}) {
            const quat<T> l = from_glm(glm::lerp(to_glm(a), to_glm(b), t));
            worst_lerp_norm = gyro_test::nan_max(worst_lerp_norm, std::fabs(gyro::norm(l) - T(1)));
            EXPECT_LE(gyro::angle(gyro::nlerp(a, pairs.b[i], t), gyro::normalize(l)), tol<T>(4));
        }
    }
    std::printf("[gyro-accuracy] glm lerp %s: worst |norm - 1| = %.3g (gyro nlerp: <= 2 eps)\n",
                type_name<T>(), static_cast<double>(worst_lerp_norm));
    GYRO_EXPECT_GLM_DEFECT(worst_lerp_norm > T(0.25)); // GLM: not a rotation any more
}

TYPED_TEST(InterpolateGlm, squad_and_squad_tangent_match_glm_for_continuous_keyframes) {
    using T = TypeParam;
    auto keys = random_unit_quats<T>(40, 31);
    // a track of nearby keyframes (squad is for smooth tracks)
    for (std::size_t i = 1; i < keys.size(); ++i)
        keys[i] = gyro::normalize(gyro::slerp(keys[i - 1], keys[i], T(0.3)));
    gyro::make_continuous(keys.data(), keys.size());
    for (std::size_t i = 1; i + 2 < keys.size(); ++i) {
        const quat<T> s0 = gyro::squad_tangent(keys[i - 1], keys[i], keys[i + 1]);
        const quat<T> s1 = gyro::squad_tangent(keys[i], keys[i + 1], keys[i + 2]);
        const quat<T> g0 =
            from_glm(glm::intermediate(to_glm(keys[i - 1]), to_glm(keys[i]), to_glm(keys[i + 1])));
        EXPECT_LE(gyro::angle(s0, g0), tol<T>(16)) << i;
        EXPECT_GE(gyro::dot(s0, g0), T(0));
        for (const T t : {T(0), T(0.25), T(0.5), T(0.8), T(1)}) {
            const quat<T> q = gyro::squad(keys[i], keys[i + 1], s0, s1, t);
            const quat<T> g = from_glm(
                glm::squad(to_glm(keys[i]), to_glm(keys[i + 1]), to_glm(s0), to_glm(s1), t));
            EXPECT_LE(gyro::angle(q, g), tol<T>(16)) << i << " t=" << t;
        }
    }
}

TYPED_TEST(InterpolateGlm, glm_intermediate_snaps_tiny_tangent_corrections_gyro_keeps_them) {
    using T = TypeParam;
    // three keyframes on a circle with a tiny kink: the tangent correction is ~1e-8 (double) or
    // ~1e-5 rad (float)... below GLM's exp threshold |u| < ε only when it is below ε itself.
    const T kink = std::numeric_limits<T>::epsilon() / T(4);
    const quat<T> p = quat<T>::from_axis_angle({0, 0, 1}, T(-0.1));
    const quat<T> c = quat<T>::identity();
    const quat<T> n =
        quat<T>::from_axis_angle(gyro::normalize(vec3<T>{kink * T(64), 0, 1}), T(0.1));
    const quat<T> s = gyro::squad_tangent(p, c, n);
    const quat<T> g = from_glm(glm::intermediate(to_glm(p), to_glm(c), to_glm(n)));
    std::printf(
        "[gyro-accuracy] squad tangent of a %.3g-rad kink %s: gyro moves %.3g rad, glm %.3g "
        "rad\n",
        static_cast<double>(kink * T(64) * T(0.1)), type_name<T>(),
        static_cast<double>(gyro::angle(s)), static_cast<double>(gyro::angle(g)));
    EXPECT_GT(gyro::angle(s), T(0));
    EXPECT_EQ(gyro::angle(g), T(0)); // GLM: identity, the correction is lost
}

} // namespace
