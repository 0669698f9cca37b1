// Property tests of interpolate.hpp and construct.hpp (label `property`; GYRO_PROPERTY_SCALE
// multiplies the case counts): slerp on many random pairs against the reference precision, the fast
// slerp's bound on a dense sweep of every angle and t (the table in docs/interpolation.md comes from
// these lines), rotation_between at every angle, and random_rotation's uniformity at a larger n.
#include <gyro/construct.hpp>
#include <gyro/interpolate.hpp>

#include "support/interpolate_reference.hpp"
#include "support/property.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::quat;
using gyro::vec3;

template <class T> class InterpolateProperty : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(InterpolateProperty, scalar_types, );

/// Fewer cases where the reference is __float128 (software arithmetic).
template <class T> std::size_t cases(std::size_t n_float) {
    return property_cases(std::is_same_v<T, float> ? n_float : n_float / 8);
}

TYPED_TEST(InterpolateProperty, slerp_norm_and_angle_on_random_pairs) {
    using T = TypeParam;
    using R = ref_t<T>;
    if (!have_reference<T>) GTEST_SKIP();
    const std::size_t n = cases<T>(200000);
    const auto qs = random_unit_quats<T>(2 * n, 1234);
    sampler s(4321);
    auto norm_err = make_stats<T>("slerp |norm - 1| (property)");
    auto angle_err = make_stats<T>("slerp |angle(a, q(t)) - t*theta| (property)");
    auto point_err = make_stats<T>("slerp distance to the reference point (property)");
    for (std::size_t i = 0; i < n; ++i) {
        const quat<T> a = qs[2 * i], b = qs[2 * i + 1];
        const T t = static_cast<T>(s.uniform01());
        const quat<T> q = gyro::slerp(a, b, t);
        const rquat<R> ra = promote(a), rb = shortest_end(a, b), rq = promote(q);
        const auto where = [&] { return describe(a) + " " + describe(b) + " t=" + describe(t); };
        norm_err.add(in_eps<T>(rm::abs(norm(rq) - 1)), where);
        const R theta = rotation_distance(ra, rb);
        angle_err.add(
            in_eps<T>(rm::abs(rotation_distance(ra, normalized(rq)) - promote(t) * theta)), where);
        point_err.add(in_eps<T>(rotation_distance(normalized(rq),
                                                  normalized(ref_great_arc(ra, rb, promote(t))))),
                      where);
    }
    expect_within(norm_err, targets<T>::slerp_norm);
    expect_within(angle_err, targets<T>::slerp_angle);
    expect_within(point_err, targets<T>::slerp_angle);
}

TYPED_TEST(InterpolateProperty, slerp_fast_bound_on_a_dense_sweep_of_angles_and_t) {
    using T = TypeParam;
    using R = ref_t<T>;
    const bool single = std::numeric_limits<T>::digits <= 24;
    const int n_angle = single ? 1000 : 250, n_t = single ? 200 : 100;
    const auto axes = random_unit_vectors<T>(property_cases(4), 5);
    const auto bases = random_unit_quats<T>(axes.size(), 6);
    // worst angle error per band of rotation angle, for the table in docs/interpolation.md
    const double bands[] = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.1416};
    double band_worst[7] = {}, worst = 0, worst_norm = 0;
    for (std::size_t k = 0; k < axes.size(); ++k) {
        const detail::ld3 ax = to_ld3(axes[k]);
        for (int ia = 0; ia <= n_angle; ++ia) {
            const long double ang = 3.141592653589793238462643383279502884L * ia / n_angle;
            const quat<T> a = bases[k], b = rotated_by(a, ax, ang);
            const rquat<R> ra = promote(a), rb = shortest_end(a, b);
            for (int it = 0; it <= n_t; ++it) {
                const T t = static_cast<T>(it) / static_cast<T>(n_t);
                const rquat<R> rf = promote(gyro::slerp_fast(a, b, t));
                const double d = static_cast<double>(rotation_distance(
                    normalized(rf), normalized(ref_great_arc(ra, rb, promote(t)))));
                worst = gyro_test::nan_max(worst, d);
                worst_norm =
                    gyro_test::nan_max(worst_norm, static_cast<double>(rm::abs(norm(rf) - 1)));
                for (int bnd = 0; bnd < 7; ++bnd)
                    if (static_cast<double>(ang) <= bands[bnd + 1]) {
                        band_worst[bnd] = gyro_test::nan_max(band_worst[bnd], d);
                        break;
                    }
            }
        }
    }
    std::printf(
        "[gyro-accuracy] slerp_fast dense sweep %s: worst angle error %.3g rad, worst |norm - "
        "1| %.3g (%d angles x %d t x %zu axes)\n",
        type_name<T>(), worst, worst_norm, n_angle + 1, n_t + 1, axes.size());
    for (int bnd = 0; bnd < 7; ++bnd)
        std::printf("[gyro-accuracy] slerp_fast %s: rotation angle in (%.1f, %.4g]: %.3g rad\n",
                    type_name<T>(), bands[bnd], bands[bnd + 1], band_worst[bnd]);
    EXPECT_LE(worst, single ? 3.0e-7 : 1.5e-9);
    EXPECT_LE(worst_norm, single ? 3.0 * 1.1920929e-7 : 16 * 2.220446e-16);
}

TYPED_TEST(InterpolateProperty, rotation_between_on_random_vectors_of_every_length) {
    using T = TypeParam;
    using R = ref_t<T>;
    if (!have_reference<T>) GTEST_SKIP();
    const std::size_t n = cases<T>(200000);
    const auto v = random_vectors<T>(2 * n, 91, -6, 6);
    auto err = make_stats<T>("rotation_between (property)");
    for (std::size_t i = 0; i < n; ++i) {
        const rvec3<R> ra = promote(v[2 * i]), rb = promote(v[2 * i + 1]);
        if (norm(cross(ra, rb)) == 0) continue;
        const quat<T> q = gyro::rotation_between(v[2 * i], v[2 * i + 1]);
        err.add(in_eps<T>(rotation_distance(promote(q), ref_rotation_between(ra, rb))),
                [&] { return describe(v[2 * i]) + " -> " + describe(v[2 * i + 1]); });
    }
    expect_within(err, targets<T>::two_vectors);
}

TYPED_TEST(InterpolateProperty, random_rotation_angle_distribution_at_a_larger_n) {
    using T = TypeParam;
    const std::size_t n = property_cases(200000);
    std::mt19937 g(777);
    std::vector<double> th;
    th.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        th.push_back(static_cast<double>(gyro::angle(gyro::random_rotation<T>(g))));
    std::sort(th.begin(), th.end());
    double d = 0;
    const double pi = 3.14159265358979323846, nn = static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double f = (th[i] - std::sin(th[i])) / pi;
        d = gyro_test::nan_max({d, std::fabs(f - static_cast<double>(i) / nn),
                                std::fabs(f - static_cast<double>(i + 1) / nn)});
    }
    const double crit = 1.95 / std::sqrt(nn);
    std::printf("[gyro-stat] random_rotation %s angle KS at n=%zu: %.5f (critical %.5f at 0.001)\n",
                type_name<T>(), n, d, crit);
    EXPECT_LT(d, crit);
}

} // namespace
