// construct.hpp against GLM 0.9.9.8: glm::rotation (gtx/quaternion) and glm::quatLookAt /
// glm::lookAtRH, value for value where GLM is accurate, and both against the higher-precision
// reference where it is not. The [gyro-accuracy] lines named "glm ..." are the GLM columns of
// docs/construction.md.
//
// What GLM does differently (measured here):
// - glm::rotation(orig, dest) needs unit vectors, returns the identity when cos θ ≥ 1 − ε and a half
//   turn about z × orig (or x × orig) when cos θ < −1 + ε, i.e. for π − θ < √(2ε) (4.9e-4 rad in
//   float, 2.1e-8 in double): that half turn maps orig to −orig, but about an arbitrary axis, so as a
//   rotation it is up to π away from the shortest arc (measured: 3.14 rad). Outside the snap,
//   s = √(2(1 + cos θ)) and the plain cross product lose digits as ε/(π − θ)² (measured: 1.7e3 ε at
//   π − 1e-3 in float, 1.6e6 ε at π − 1e-6 in double). gyro: within 2ε (float) / 3ε (double).
// - glm::quatLookAt(direction, up) needs a unit direction and, for up parallel to direction,
//   clamps |up × direction|² at 1e-5 and returns a plausible-looking rotation; gyro returns NaN
//   (try_look_rotation: std::nullopt).
#include <gyro/construct.hpp>
#include <gyro/interpolate.hpp>

#include "support/glm_compat.hpp"
#include "support/interpolate_reference.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/gtx/vector_angle.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::quat;
using gyro::vec3;

template <class T> class ConstructGlm : public ::testing::Test {};
using scalar_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(ConstructGlm, scalar_types, );

/// b at angle `angle` from unit a about a perpendicular axis, built in long double.
template <class T> vec3<T> at_angle(vec3<T> a_, vec3<T> other_, long double angle) {
    const detail::ld3 a = to_ld3(a_), other = to_ld3(other_);
    const long double ax = a.x, ay = a.y, az = a.z;
    long double px = other.y * az - other.z * ay, py = other.z * ax - other.x * az,
                pz = other.x * ay - other.y * ax;
    const long double pn = std::sqrt(px * px + py * py + pz * pz);
    px /= pn, py /= pn, pz /= pn;
    const long double cx = py * az - pz * ay, cy = pz * ax - px * az, cz = px * ay - py * ax;
    const long double c = std::cos(angle), s = std::sin(angle);
    const long double bx = ax * c + cx * s, by = ay * c + cy * s, bz = az * c + cz * s;
    const long double bn = std::sqrt(bx * bx + by * by + bz * bz);
    return {static_cast<T>(bx / bn), static_cast<T>(by / bn), static_cast<T>(bz / bn)};
}

TYPED_TEST(ConstructGlm, rotation_between_matches_glm_rotation_away_from_antiparallel) {
    using T = TypeParam;
    const auto a = random_unit_vectors<T>(3000, 81), b = random_unit_vectors<T>(3000, 82);
    for (std::size_t i = 0; i < a.size(); ++i) {
        const T th = gyro::angle(a[i], b[i]);
        // GLM's s = √(2(1 + cos θ)) loses digits as 1 + cos θ → 0: compare where it is ≥ 0.2
        if (th < T(0.05) || th > T(2.5)) continue;
        const quat<T> q = gyro::rotation_between(a[i], b[i]);
        const quat<T> g = from_glm(glm::rotation(to_glm(a[i]), to_glm(b[i])));
        EXPECT_LE(gyro::angle(q, g), tol<T>(16)) << describe(a[i]) << describe(b[i]);
        EXPECT_GE(gyro::dot(q, g), T(0)); // both w ≥ 0 here
    }
}

TYPED_TEST(ConstructGlm, rotation_between_near_antiparallel_where_glm_rotation_snaps) {
    using T = TypeParam;
    using R = ref_t<T>;
    const auto a = random_unit_vectors<T>(400, 83), o = random_unit_vectors<T>(400, 84);
    const long double pi = 3.141592653589793238462643383279502884L;
    for (const long double d :
         {1e-1L, 1e-2L, 1e-3L, 3e-4L, 1e-4L, 1e-5L, 1e-6L, 1e-8L, 1e-10L, 1e-12L, 1e-15L}) {
        auto ours = make_stats<T>("rotation_between at pi - " + describe(static_cast<double>(d)));
        auto theirs = make_stats<T>("glm rotation at pi - " + describe(static_cast<double>(d)));
        for (std::size_t i = 0; i < a.size(); ++i) {
            const vec3<T> b = at_angle(a[i], o[i], pi - d);
            const rvec3<R> ra = promote(a[i]), rb = promote(b);
            if (norm(cross(ra, rb)) == 0) continue;
            const rquat<R> ref = ref_rotation_between(ra, rb);
            ours.add(in_eps<T>(rotation_distance(promote(gyro::rotation_between(a[i], b)), ref)));
            theirs.add(in_eps<T>(rotation_distance(
                normalized(promote(from_glm(glm::rotation(to_glm(a[i]), to_glm(b))))), ref)));
        }
        if (ours.count() == 0) continue;
        theirs.print();
        expect_within(ours, targets<T>::two_vectors);
    }
    // inside GLM's snap region the error is the distance to π itself
    const vec3<T> x{1, 0, 0};
    const vec3<T> b = at_angle(x, vec3<T>{0, 1, 0}, pi - 1e-4L);
    const T glm_err =
        gyro::angle(from_glm(glm::rotation(to_glm(x), to_glm(b))), gyro::rotation_between(x, b));
    std::printf("[gyro-accuracy] glm rotation at pi - 1e-4 %s: %.3g rad off (gyro <= %g eps)\n",
                type_name<T>(), static_cast<double>(glm_err), targets<T>::two_vectors);
    if (std::numeric_limits<T>::digits <= 24) {
        GYRO_EXPECT_GLM_DEFECT(glm_err > T(5e-5));
    }
}

TYPED_TEST(ConstructGlm, look_rotation_matches_glm_quat_look_at_and_view_rotation_look_at_rh) {
    using T = TypeParam;
    const auto fs = random_unit_vectors<T>(2000, 85), us = random_unit_vectors<T>(2000, 86);
    for (std::size_t i = 0; i < fs.size(); ++i) {
        const T s = gyro::length(gyro::cross(fs[i], us[i]));
        if (s < T(0.1)) continue; // GLM clamps nearly parallel up
        const quat<T> q = gyro::look_rotation(fs[i], us[i]);
        const quat<T> g = from_glm(glm::quatLookAt(to_glm(fs[i]), to_glm(us[i])));
        EXPECT_LE(gyro::angle(q, g), tol<T>(16)) << describe(fs[i]) << describe(us[i]);
        // the view rotation: the upper-left 3×3 of glm::lookAtRH(eye, eye + forward, up)
        const glm_vec3<T> eye(T(1), T(2), T(3));
        const auto view = glm::lookAtRH(eye, eye + to_glm(fs[i]), to_glm(us[i]));
        const quat<T> gv = from_glm(glm::quat_cast(glm_mat3<T>(view)));
        EXPECT_LE(gyro::angle(gyro::view_rotation(fs[i], us[i]), gv), tol<T>(16));
    }
    // degenerate up: GLM answers something finite, gyro says NaN
    const vec3<T> f{0, 0, -1};
    const quat<T> g = from_glm(glm::quatLookAt(to_glm(f), to_glm(f)));
    GYRO_EXPECT_GLM_DEFECT(!(std::isnan(g.w)));
    EXPECT_TRUE(std::isnan(gyro::look_rotation(f, f).w));
}

TYPED_TEST(ConstructGlm, angle_between_rotations_and_vectors_against_glm_and_the_reference) {
    using T = TypeParam;
    using R = ref_t<T>;
    const auto qs = random_unit_quats<T>(2000, 87);
    const auto axes = mixed_axes();
    // far apart: value for value with GLM's angle of the relative rotation (folded into [0, π])
    for (std::size_t i = 0; i + 1 < qs.size(); i += 2) {
        const T ours = gyro::angle(qs[i], qs[i + 1]);
        T g = glm::angle(glm::conjugate(to_glm(qs[i])) * to_glm(qs[i + 1]));
        if (g > gyro::pi<T>) g = gyro::two_pi<T> - g;
        if (ours > T(0.1) && ours < T(3)) {
            GYRO_EXPECT_NEAR(ours, g, tol<T>(16));
        }
    }
    // close together: GLM's product loses the small angle's digits, gyro's 4·atan2 form keeps them
    for (const long double d : {1e-2L, 1e-4L, 1e-6L}) {
        auto ours = make_stats<T>("angle(a, b) at " + describe(static_cast<double>(d)), "ulp");
        auto theirs =
            make_stats<T>("glm angle(conj(a) * b) at " + describe(static_cast<double>(d)), "ulp");
        auto vours = make_stats<T>("angle(u, v) at " + describe(static_cast<double>(d)));
        auto vtheirs =
            make_stats<T>("glm angle(u, v) at " + describe(static_cast<double>(d)), "ulp");
        const auto us = random_unit_vectors<T>(500, 88), os = random_unit_vectors<T>(500, 89);
        for (std::size_t i = 0; i < 500; ++i) {
            const quat<T> a = qs[i], b = rotated_by(a, axes[i % axes.size()], d);
            const R exact = rotation_distance(promote(a), promote(b));
            ours.add(ulp_error(gyro::angle(a, b), exact));
            theirs.add(ulp_error(glm::angle(glm::conjugate(to_glm(a)) * to_glm(b)), exact));
            const vec3<T> v = at_angle(us[i], os[i], d);
            const R vexact = angle_between(promote(us[i]), promote(v));
            vours.add(in_eps<T>(rm::abs(promote(gyro::angle(us[i], v)) - vexact)));
            vtheirs.add(ulp_error(glm::angle(to_glm(us[i]), to_glm(v)), vexact));
        }
        theirs.print();
        vtheirs.print();
        expect_within(ours, targets<T>::angle_ulp);
        // vec.hpp's contract: ≤ 1 ulp in float; in double 3ε absolute below 1 rad (relative ε/θ)
        expect_within(vours, 3);
    }
}

} // namespace
