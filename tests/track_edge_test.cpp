// Edge cases of gyro/track.hpp (docs/edge_cases.md § track.hpp): invalid data, no key and one key,
// NaN and infinite times, keys that flip sign, half-turn steps, repeated keys, the B-spline's
// invalid inputs. float and double.
#include "support/scalar_types.hpp"

#include <gyro/track.hpp>

#include "support/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using gyro::interpolation;
using gyro::quat;
using gyro::vec3;

template <class T> class EdgeTrack : public ::testing::Test {};
using scalar_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(EdgeTrack, scalar_types, );

using gyro_test::all_nan;
using gyro_test::identical_bits; // memcmp: NaN payloads too
/// Equal as values (a zero may differ in sign), without == on floating point.
template <class T> bool same_value(T a, T b) { return !(a < b) && !(b < a) && !std::isnan(a); }
template <class T> bool same_value(quat<T> a, quat<T> b) {
    return same_value(a.w, b.w) && same_value(a.x, b.x) && same_value(a.y, b.y) &&
           same_value(a.z, b.z);
}
template <class T> bool is_zero(vec3<T> v) {
    return !(v.x < T(0) || v.x > T(0) || v.y < T(0) || v.y > T(0) || v.z < T(0) || v.z > T(0));
}
template <class T> quat<T> rv(T x, T y, T z) { return quat<T>::from_rotation_vector({x, y, z}); }

TYPED_TEST(EdgeTrack, invalid_data_give_nullopt_from_try_and_nan_samples_from_the_plain_factories) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const quat<T> q[3] = {quat<T>::identity(), rv(T(0.1), T(0), T(0)), rv(T(0.2), T(0), T(0))};
    const T good[3] = {0, 1, 2}, equal[3] = {0, 1, 1}, down[3] = {0, 2, 1},
            with_nan[3] = {0, nan, 2}, with_inf[3] = {0, 1, inf};
    for (const T* t : {equal, down, with_nan, with_inf}) {
        for (interpolation m : {interpolation::step, interpolation::linear}) {
            EXPECT_FALSE(gyro::rotation_track<T>::try_make(t, q, 3, m).has_value());
            const auto tr = gyro::rotation_track<T>::make(t, q, 3, m);
            EXPECT_TRUE(tr.empty());
            EXPECT_TRUE(all_nan(sample(tr, T(0.5))));
            EXPECT_FALSE((gyro::rotation_track_view<T>{t, q, 3, m}.is_valid()));
        }
        EXPECT_FALSE(gyro::rotation_spline<T>::try_fit(t, q, 3).has_value());
        const auto sp = gyro::rotation_spline<T>::fit(t, q, 3);
        EXPECT_TRUE(sp.empty());
        EXPECT_FALSE(sp.converged());
        EXPECT_TRUE(all_nan(sample(sp, T(0.5))));
        EXPECT_TRUE(all_nan(angular_velocity_body(sp, T(0.5))));
        EXPECT_TRUE(all_nan(angular_acceleration_body(sp, T(0.5))));
    }
    // no keys, null pointers, a NaN or zero key
    EXPECT_FALSE(gyro::rotation_track<T>::try_make(good, q, 0, interpolation::linear).has_value());
    EXPECT_FALSE(
        gyro::rotation_track<T>::try_make(nullptr, q, 3, interpolation::linear).has_value());
    EXPECT_TRUE(all_nan(sample(gyro::rotation_track_view<T>{}, T(0))));
    EXPECT_TRUE(all_nan(
        sample(gyro::rotation_track_view<T>{nullptr, q, 3, interpolation::linear}, T(0.5))));
    EXPECT_TRUE(all_nan(
        sample(gyro::rotation_track_view<T>{good, nullptr, 3, interpolation::linear}, T(0.5))));
    const gyro::rotation_track_view<T> null_views[2] = {{nullptr, q, 3, interpolation::linear},
                                                        {good, nullptr, 3, interpolation::linear}};
    quat<T> outs[2];
    gyro::sample_tracks(null_views, 2, T(0.5), outs);
    EXPECT_TRUE(all_nan(outs[0]) && all_nan(outs[1]));
    const quat<T> bad[3] = {q[0], quat<T>::from_wxyz(nan, 0, 0, 0), q[2]};
    const quat<T> zero[3] = {q[0], quat<T>::from_wxyz(0, 0, 0, 0), q[2]};
    EXPECT_FALSE(gyro::rotation_track<T>::try_make(good, bad, 3, interpolation::step).has_value());
    EXPECT_FALSE(gyro::rotation_spline<T>::try_fit(good, zero, 3).has_value());
    EXPECT_FALSE(gyro::rotation_spline<T>::try_fit(good, q, 0).has_value());
    // a turn over a segment of near-zero duration: rates beyond the range of T
    const T tiny[3] = {0, std::numeric_limits<T>::denorm_min(), 1};
    EXPECT_FALSE(gyro::rotation_spline<T>::try_fit(tiny, q, 3).has_value());
    EXPECT_TRUE(all_nan(sample(gyro::rotation_spline<T>::fit(tiny, q, 3), T(0.5))));
    // cubic_spline needs 3 values per key: a 3-key track reads 9 (here all valid)
    const quat<T> nine[9] = {q[0], q[0], q[0], q[1], q[1], q[1], q[2], q[2], q[2]};
    EXPECT_TRUE(
        gyro::rotation_track<T>::try_make(good, nine, 3, interpolation::cubic_spline).has_value());
    EXPECT_EQ(
        gyro::rotation_track<T>::make(good, nine, 3, interpolation::cubic_spline).values().size(),
        9u);
}

TYPED_TEST(EdgeTrack, one_key_gives_that_key_at_every_time_and_zero_rates) {
    using T = TypeParam;
    const T t[1] = {T(3)};
    // three elements, one key: GCC -O3 cannot see that the mode loop below never reads 3·count
    // values (cubic_spline) and warns of the bounds of a one-element array
    const quat<T> key = rv(T(0.3), T(-0.2), T(0.1));
    const quat<T> q[3] = {key, key, key};
    const quat<T> g[3] = {q[0] * T(2), q[0], q[0] * T(-1)};
    for (interpolation m : {interpolation::step, interpolation::linear}) {
        const auto tr = gyro::rotation_track<T>::make(t, q, 1, m);
        for (T x : {T(-1e30), T(0), T(3), T(4), T(1e30)})
            EXPECT_TRUE(identical_bits(sample(tr, x), q[0]));
    }
    const gyro::rotation_track_view<T> cv{t, g, 1, interpolation::cubic_spline};
    EXPECT_TRUE(identical_bits(sample(cv, T(7)), q[0]));
    const auto sp = gyro::rotation_spline<T>::fit(t, q, 1);
    ASSERT_EQ(sp.size(), 1u);
    for (T x : {T(-1), T(3), T(5)}) {
        EXPECT_TRUE(identical_bits(sample(sp, x), q[0]));
        EXPECT_TRUE(is_zero(angular_velocity_body(sp, x)));
        EXPECT_TRUE(is_zero(angular_acceleration_body(sp, x)));
    }
}

TYPED_TEST(EdgeTrack, nan_time_gives_nan_and_infinite_times_clamp_with_zero_rates) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    const T t[4] = {0, 1, 2, 3};
    const quat<T> q[4] = {quat<T>::identity(), rv(T(0.4), T(0), T(0)), rv(T(0.4), T(0.5), T(0)),
                          rv(T(0), T(0.5), T(0.3))};
    quat<T> g[12];
    for (int i = 0; i < 4; ++i)
        g[3 * i] = g[3 * i + 2] = quat<T>::from_wxyz(0, 0, 0, 0), g[3 * i + 1] = q[i];
    for (interpolation m :
         {interpolation::step, interpolation::linear, interpolation::cubic_spline}) {
        const gyro::rotation_track_view<T> v{t, m == interpolation::cubic_spline ? g : q, 4, m};
        gyro::track_cursor c;
        EXPECT_TRUE(all_nan(sample(v, nan)));
        EXPECT_TRUE(all_nan(sample(v, nan, c)));
        EXPECT_TRUE(identical_bits(sample(v, -inf), q[0]));
        EXPECT_TRUE(identical_bits(sample(v, inf, c), q[3]));
    }
    const auto sp = gyro::rotation_spline<T>::fit(t, q, 4);
    EXPECT_TRUE(all_nan(sample(sp, nan)));
    EXPECT_TRUE(all_nan(angular_velocity_body(sp, nan)));
    EXPECT_TRUE(all_nan(angular_velocity_world(sp, nan)));
    EXPECT_TRUE(all_nan(angular_acceleration_body(sp, nan)));
    EXPECT_TRUE(identical_bits(sample(sp, -inf), sp.keys()[0]));
    EXPECT_TRUE(identical_bits(sample(sp, inf), sp.keys()[3]));
    EXPECT_TRUE(is_zero(angular_velocity_body(sp, inf)));
    EXPECT_TRUE(is_zero(angular_acceleration_body(sp, -inf)));
    const auto bs = gyro::rotation_bspline<T>::make(T(0), T(1), q, 4);
    EXPECT_TRUE(all_nan(sample(bs, nan)));
    EXPECT_TRUE(all_nan(angular_velocity_body(bs, nan)));
    EXPECT_TRUE(all_nan(angular_acceleration_body(bs, nan)));
    EXPECT_TRUE(is_zero(angular_velocity_body(bs, inf)));
    EXPECT_TRUE(is_zero(angular_acceleration_body(bs, -inf)));
    // at the ends of the range themselves the rates are one-sided, not zero
    EXPECT_GT(gyro::length(angular_velocity_body(bs, T(0))), T(0));
    EXPECT_GT(gyro::length(angular_velocity_body(bs, T(1))), T(0));
    EXPECT_GT(gyro::length(angular_velocity_body(sp, T(0))), T(0));
    EXPECT_GT(gyro::length(angular_velocity_body(sp, T(3))), T(0));
    EXPECT_LE(gyro::angle(sample(bs, -inf), sample(bs, T(0))), T(0));
    EXPECT_LE(gyro::angle(sample(bs, inf), sample(bs, T(1))), T(0));
}

TYPED_TEST(EdgeTrack, keys_that_flip_sign_are_the_same_rotations_and_the_copies_are_continuous) {
    using T = TypeParam;
    const T t[3] = {0, 1, 2};
    const quat<T> a = rv(T(0.3), T(0.2), T(-0.1));
    const quat<T> q[3] = {a, -a, a};
    const auto tr = gyro::rotation_track<T>::make(t, q, 3, interpolation::linear);
    const gyro::rotation_track_view<T> view{t, q, 3, interpolation::linear};
    const auto sp = gyro::rotation_spline<T>::fit(t, q, 3);
    for (T x : {T(0.25), T(1), T(1.5), T(2)}) {
        EXPECT_TRUE(identical_bits(tr.values()[1], a)); // the copy is (a, a, a)
        EXPECT_LE(gyro::angle(sample(tr, x), a), 4 * gyro::epsilon<T>());
        EXPECT_LE(gyro::angle(sample(view, x), a), T(0));
        EXPECT_LE(gyro::angle(sample(sp, x), a), 4 * gyro::epsilon<T>());
        EXPECT_LE(gyro::length(angular_velocity_body(sp, x)),
                  4 * gyro::epsilon<T>()); // a⁻¹·a to rounding
    }
}

TYPED_TEST(EdgeTrack, half_turn_steps_and_repeated_keys_give_finite_curves) {
    using T = TypeParam;
    const T pi = T(3.14159265358979323846L);
    const T t[4] = {0, 1, 2, 3};
    // a half turn about z, then a repeated key, then a quarter turn about x
    const quat<T> q[4] = {quat<T>::identity(), rv(T(0), T(0), pi), rv(T(0), T(0), pi),
                          rv(T(0), T(0), pi) * rv(pi / 2, T(0), T(0))};
    const auto tr = gyro::rotation_track<T>::make(t, q, 4, interpolation::linear);
    EXPECT_LE(std::fabs(gyro::angle(sample(tr, T(0.5)), quat<T>::identity()) - pi / 2),
              8 * gyro::epsilon<T>());
    EXPECT_LE(gyro::angle(sample(tr, T(1.5)), q[1]), 4 * gyro::epsilon<T>()); // repeated key
    const auto sp = gyro::rotation_spline<T>::fit(t, q, 4);
    ASSERT_FALSE(sp.empty());
    for (int j = 0; j <= 30; ++j) {
        const T x = T(j) / T(10);
        const quat<T> s = sample(sp, x);
        const vec3<T> w = angular_velocity_body(sp, x), al = angular_acceleration_body(sp, x);
        EXPECT_TRUE(std::isfinite(s.w) && std::isfinite(w.x) && std::isfinite(al.y)) << x;
        EXPECT_LE(std::fabs(norm(s) - T(1)), 4 * gyro::epsilon<T>());
    }
    // exact at the keys as values (q·identity can turn a −0 component into +0)
    EXPECT_TRUE(same_value(sample(sp, T(1)), sp.keys()[1]));
    EXPECT_TRUE(same_value(sample(sp, T(2)), sp.keys()[2]));
}

TYPED_TEST(EdgeTrack, bspline_needs_four_controls_and_a_positive_finite_spacing) {
    using T = TypeParam;
    const quat<T> q[4] = {quat<T>::identity(), rv(T(0.1), T(0), T(0)), rv(T(0.2), T(0), T(0)),
                          rv(T(0.3), T(0), T(0))};
    EXPECT_FALSE(gyro::rotation_bspline<T>::try_make(T(0), T(1), q, 3).has_value());
    EXPECT_FALSE(gyro::rotation_bspline<T>::try_make(T(0), T(0), q, 4).has_value());
    EXPECT_FALSE(gyro::rotation_bspline<T>::try_make(T(0), T(-1), q, 4).has_value());
    EXPECT_FALSE(
        gyro::rotation_bspline<T>::try_make(T(0), std::numeric_limits<T>::denorm_min(), q, 4)
            .has_value());
    EXPECT_FALSE(gyro::rotation_bspline<T>::try_make(T(0), std::numeric_limits<T>::infinity(), q, 4)
                     .has_value());
    EXPECT_FALSE(
        gyro::rotation_bspline<T>::try_make(std::numeric_limits<T>::quiet_NaN(), T(1), q, 4)
            .has_value());
    const auto empty = gyro::rotation_bspline<T>::make(T(0), T(1), q, 3);
    EXPECT_TRUE(empty.empty());
    EXPECT_TRUE(all_nan(sample(empty, T(0.5))));
    EXPECT_TRUE(all_nan(angular_velocity_body(empty, T(0.5))));
    // four controls: one segment, [0, 1]
    const auto one = gyro::rotation_bspline<T>::make(T(0), T(1), q, 4);
    EXPECT_LE(std::fabs(one.end_time() - T(1)), T(0));
}

TYPED_TEST(EdgeTrack,
           kochanek_bartels_of_a_nan_key_or_parameter_is_nan_and_equal_keys_give_the_key) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const quat<T> a = rv(T(0.2), T(0.1), T(-0.3)), b = rv(T(0.5), T(0), T(0.1));
    const quat<T> bad = quat<T>::from_wxyz(nan, 0, 0, 0);
    const auto k1 = gyro::kochanek_bartels_tangents(bad, a, b, T(0), T(0), T(0));
    EXPECT_TRUE(all_nan(k1.incoming) && all_nan(k1.outgoing));
    const auto k2 = gyro::kochanek_bartels_tangents(a, a, b, nan, T(0), T(0));
    EXPECT_TRUE(all_nan(k2.incoming) && all_nan(k2.outgoing));
    const auto k3 = gyro::kochanek_bartels_tangents(a, a, -a, T(0.5), T(-0.5), T(0.3));
    EXPECT_LE(gyro::angle(k3.incoming, a), 4 * gyro::epsilon<T>());
    EXPECT_LE(gyro::angle(k3.outgoing, a), 4 * gyro::epsilon<T>());
}

} // namespace
