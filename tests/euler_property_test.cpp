// Accuracy of gyro/euler.hpp against the higher-precision reference (tests/support/
// euler_reference.hpp) on random rotations, all 24 conventions, float, double and long double (the
// counts per convention are at cases_per_convention below): Euler → quaternion and
// matrix, quaternion and matrix → Euler, the round trips quat → euler → quat and
// matrix → euler → matrix, the middle angle (worst, mean |error|, rms, and the mean *signed* error:
// no bias), gimbal lock at 0, 1e-15 … 1e-5 from the singular values, gimbal_lock_distance. Each
// measure prints one "[gyro-accuracy]" line and is asserted against docs/targets.md.
// GYRO_PROPERTY_SCALE=k runs k times as many cases.
#include "support/euler_reference.hpp"
#include "support/property.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gyro/euler.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <type_traits>

namespace {

using gyro::euler_angles;
using gyro::euler_convention;
using gyro::mat3;
using gyro::quat;
using namespace gyro_test;

/// Random cases per convention and scale unit: 5·10^4 for float (long double reference), 10^4
/// for double and long double (their __float128 reference is software floating point: this one
/// suite took most of the property run's time). At CI's total scale of 5 that is 6·10^6 float and
/// 1.2·10^6 double conversions per direction over the 24 conventions.
template <class T> std::size_t cases_per_convention() {
    return property_cases(std::is_same_v<T, float> ? 50000 : 10000);
}
std::string conv_name(euler_convention c) { return std::string(gyro::name(c)); }
std::uint64_t seed_of(euler_convention c, std::uint64_t k) {
    return 0x65756c6572ULL * (k + 1) + static_cast<std::uint64_t>(c);
}

// A signed error accumulator beside error_stats (which keeps |error|): mean and rms of the signed
// values, so a bias shows even when the worst case is small.
struct signed_mean {
    double sum = 0, sum_sq = 0;
    std::size_t n = 0;
    void add(double e) {
        sum += e;
        sum_sq += e * e;
        ++n;
    }
    double mean() const { return n ? sum / static_cast<double>(n) : 0.0; }
};

// The largest acceptable mean signed error of the middle angle, in ε: 0.01 — except for long double,
// where glibc's atan2l is itself biased by −0.019ε (measured against atan2q on 10⁶ random
// arguments) and the proper-Euler middle angle inherits −0.02ε of it.
template <class T> constexpr double bias_bound() {
    return std::is_same_v<T, long double> ? 0.05 : 0.01;
}

template <class T> class euler_accuracy : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(euler_accuracy, scalar_types, );

TYPED_TEST(euler_accuracy, to_quat_and_to_matrix_of_random_triples_match_the_definition) {
    using T = TypeParam;
    if constexpr (!have_reference<T>) {
        GTEST_SKIP() << "no reference precision above long double";
    } else {
        auto sq = make_stats<T>("to_quat(euler) rotation distance [24 conventions]");
        auto sm = make_stats<T>("to_matrix(euler) max entry error [24 conventions]");
        for (const euler_convention c : gyro::all_euler_conventions)
            for (const auto& e :
                 random_euler_angles<T>(c, cases_per_convention<T>(), seed_of(c, 0))) {
                const auto describe_input = [&] { return conv_name(c) + " " + describe(e); };
                const rquat<ref_t<T>> r = ref_euler_quat(c, e);
                sq.add(in_eps<T>(distance_to(gyro::to_quat(e, c), r)), describe_input);
                // The matrix of the exact rotation (the quaternion polynomial of the unit reference).
                sm.add(max_entry_error_in_eps(gyro::to_matrix(e, c), to_matrix(unit_of(r))),
                       describe_input);
            }
        expect_within(sq, targets<T>::to_quat);
        expect_within(sm, targets<T>::matrix_entries + (targets<T>::single ? 0 : 0.5));
    }
}

TYPED_TEST(euler_accuracy, to_euler_of_random_quaternions_reproduces_them_without_bias) {
    using T = TypeParam;
    if constexpr (!have_reference<T>) {
        GTEST_SKIP() << "no reference precision above long double";
    } else {
        using R = ref_t<T>;
        auto rec = make_stats<T>("to_euler(quat) reconstruction distance [24 conventions]");
        auto mid = make_stats<T>("to_euler(quat) middle angle |error| [24 conventions]");
        auto trip = make_stats<T>("quat -> euler -> quat rotation distance [24 conventions]");
        signed_mean bias;
        for (const euler_convention c : gyro::all_euler_conventions)
            for (const quat<T>& q :
                 random_unit_quats<T>(cases_per_convention<T>(), seed_of(c, 1))) {
                const auto describe_input = [&] { return conv_name(c) + " " + describe(q); };
                const euler_angles<T> e = gyro::to_euler(q, c);
                const rquat<R> pq = promote(q);
                rec.add(in_eps<T>(distance_to(q, ref_euler_quat(c, e))), describe_input);
                const double d = in_eps<T>(promote(e.second) - ref_middle_angle<R>(c, pq));
                mid.add(std::fabs(d), describe_input);
                bias.add(d);
                trip.add(in_eps<T>(distance_to(gyro::to_quat(e, c), pq)), describe_input);
            }
        expect_within(rec, targets<T>::euler_round_trip);
        expect_within(mid, targets<T>::euler_middle_angle);
        expect_within(trip, targets<T>::euler_round_trip);
        std::printf("[gyro-accuracy] to_euler(quat) middle angle signed error %s: mean=%.3g eps "
                    "(n=%zu)\n",
                    type_name<T>(), bias.mean(), bias.n);
        EXPECT_LT(std::fabs(bias.mean()), bias_bound<T>());
    }
}

TYPED_TEST(euler_accuracy, to_euler_of_random_matrices_reproduces_them) {
    using T = TypeParam;
    if constexpr (!have_reference<T>) {
        GTEST_SKIP() << "no reference precision above long double";
    } else {
        using R = ref_t<T>;
        auto rec = make_stats<T>("to_euler(mat3) reconstruction distance [24 conventions]");
        auto mid = make_stats<T>("to_euler(mat3) middle angle |error| [24 conventions]");
        auto trip = make_stats<T>("mat3 -> euler -> mat3 max entry error [24 conventions]");
        signed_mean bias;
        for (const euler_convention c : gyro::all_euler_conventions)
            for (const quat<T>& q :
                 random_unit_quats<T>(cases_per_convention<T>(), seed_of(c, 2))) {
                const mat3<T> m = gyro::to_matrix(q); // the binary matrix is the input
                const auto describe_input = [&] { return conv_name(c) + " " + describe(m); };
                const euler_angles<T> e = gyro::to_euler(m, c);
                const rquat<R> r = ref_rotation_of(promote(m));
                rec.add(in_eps<T>(rotation_distance(r, unit_of(ref_euler_quat(c, e)))),
                        describe_input);
                const double d = in_eps<T>(promote(e.second) - ref_middle_angle<R>(c, r));
                mid.add(std::fabs(d), describe_input);
                bias.add(d);
                trip.add(max_entry_error_in_eps(gyro::to_matrix(e, c), promote(m)), describe_input);
            }
        expect_within(rec, targets<T>::euler_round_trip);
        expect_within(mid, targets<T>::euler_middle_angle);
        // Includes the input's own distance from a rotation (its entries are rounded).
        expect_within(trip, targets<T>::to_quat);
        std::printf("[gyro-accuracy] to_euler(mat3) middle angle signed error %s: mean=%.3g eps\n",
                    type_name<T>(), bias.mean());
        EXPECT_LT(std::fabs(bias.mean()), bias_bound<T>());
    }
}

TYPED_TEST(euler_accuracy, gimbal_lock_at_every_distance_reproduces_the_rotation) {
    using T = TypeParam;
    if constexpr (!have_reference<T>) {
        GTEST_SKIP() << "no reference precision above long double";
    } else {
        using R = ref_t<T>;
        const std::size_t per_case = cases_per_convention<T>() / 100; // per distance and side
        for (const long double delta : {0.0L, 1e-15L, 1e-12L, 1e-9L, 1e-7L, 1e-5L}) {
            const std::string at = " at " + describe(delta);
            auto rec = make_stats<T>("to_euler(quat) near gimbal lock" + at);
            auto recm = make_stats<T>("to_euler(mat3) near gimbal lock" + at);
            auto mid = make_stats<T>("to_euler(quat) middle angle near gimbal lock" + at);
            auto dist = make_stats<T>("gimbal_lock_distance(quat) relative error" + at);
            sampler s(seed_of(euler_convention::intrinsic_xyz, 3) +
                      static_cast<std::uint64_t>(delta * 1e15L));
            for (const euler_convention c : gyro::all_euler_conventions)
                for (int which = 0; which < 2; ++which)
                    for (std::size_t i = 0; i < per_case; ++i) {
                        long double a = s.uniform(-3.1415926L, 3.1415926L);
                        long double c3 = s.uniform(-3.1415926L, 3.1415926L);
                        if (i % 8 == 0) c3 = 0;
                        if (i % 8 == 1) a = 0;
                        // delta = 0: every 2nd case exactly locked in T, the others rounded from
                        // an exactly singular rotation (a few ulp away).
                        const quat<T> q = (delta == 0 && i % 2 == 0)
                                              ? exactly_locked_quat<T>(c, which, a)
                                              : near_gimbal_quat<T>(c, which, delta, a, c3);
                        const auto describe_input = [&] {
                            return conv_name(c) + " " + describe(q);
                        };
                        const euler_angles<T> e = gyro::to_euler(q, c);
                        const rquat<R> pq = promote(q);
                        rec.add(in_eps<T>(distance_to(q, ref_euler_quat(c, e))), describe_input);
                        mid.add(
                            std::fabs(in_eps<T>(promote(e.second) - ref_middle_angle<R>(c, pq))),
                            describe_input);
                        if (delta > 0)
                            dist.add(relative_error_in_eps(gyro::gimbal_lock_distance(q, c),
                                                           ref_gimbal_distance<R>(c, pq)),
                                     describe_input);
                        const mat3<T> m = gyro::to_matrix(q);
                        recm.add(in_eps<T>(rotation_distance(
                                     ref_rotation_of(promote(m)),
                                     unit_of(ref_euler_quat(c, gyro::to_euler(m, c))))),
                                 describe_input);
                    }
            expect_within(rec, targets<T>::euler_round_trip);
            expect_within(recm, targets<T>::euler_round_trip);
            expect_within(mid, targets<T>::euler_middle_angle);
            if (delta > 0) expect_within(dist, 2);
        }
    }
}

} // namespace
