// Tests of gyro/euler.hpp: the 24 Euler-angle conventions, their metadata, the conversions to and
// from quaternions and matrices against a higher-precision reference (10⁴ random rotations per
// convention here, 10⁵ in euler_property_test.cpp), gimbal lock at every distance, the laws
// (intrinsic ABC = extrinsic CBA, q ≡ −q, the lecture's example), compile-time = run-time
// conventions, failure policy, gimbal_lock_distance and nearest_euler.
#include "support/compare.hpp"
#include "support/contraction.hpp"
#include "support/euler_reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gyro/euler.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

using gyro::euler_angles;
using gyro::euler_convention;
using gyro::mat3;
using gyro::quat;
using namespace gyro_test;

// Random cases per convention: 10⁴ for the main accuracy check of float and double (the property test
// runs 10⁵), fewer where the reference (__float128 arithmetic is software) would make the Debug
// run slow and the check is secondary.
template <class T> constexpr std::size_t main_cases() {
    return std::is_same_v<T, long double> ? 1000 : 10000;
}
constexpr std::size_t side_cases = 1000;

// Calls f(std::integral_constant<euler_convention, C>{}) for each of the 24 conventions.
template <class F, std::size_t... I> void for_each_convention_ct(F&& f, std::index_sequence<I...>) {
    (f(std::integral_constant<euler_convention, gyro::all_euler_conventions[I]>{}), ...);
}
template <class F> void for_each_convention_ct(F&& f) {
    for_each_convention_ct(f, std::make_index_sequence<24>{});
}

std::string conv_name(euler_convention c) { return std::string(gyro::name(c)); }

// |a − b| as a long double (gtest's EXPECT_NEAR takes doubles, which would round long double).
template <class T> long double abs_diff(T a, T b) {
    return std::fabs(static_cast<long double>(a) - static_cast<long double>(b));
}
#define EXPECT_CLOSE(a, b, tolerance)                                                              \
    EXPECT_LE(abs_diff(a, b), static_cast<long double>(tolerance)) << #a " vs " #b << ": "

// Rotation distance, in ε, between q/‖q‖ and the exact rotation of the triple e.
template <class T> double reconstruction_error(euler_convention c, quat<T> q, euler_angles<T> e) {
    return in_eps<T>(distance_to(q, ref_euler_quat(c, e)));
}
// The same for a matrix: its rotation is the polar factor, in the reference precision.
template <class T>
double reconstruction_error(euler_convention c, const mat3<T>& m, euler_angles<T> e) {
    using R = ref_t<T>;
    const rquat<R> r = ref_rotation_of(promote(m));
    return in_eps<T>(rotation_distance(r, unit_of(ref_euler_quat(c, e))));
}

// ---- metadata (no scalar type) ---------------------------------------------------------------------
TEST(EulerConvention, names_parse_back_to_the_same_convention_for_all_24) {
    for (const euler_convention c : gyro::all_euler_conventions) {
        const std::string_view n = gyro::name(c);
        ASSERT_EQ(n.size(), 13u) << n;
        EXPECT_EQ(gyro::parse_euler_convention(n), c) << n;
        EXPECT_EQ(n.substr(0, 10), gyro::is_intrinsic(c) ? "intrinsic_" : "extrinsic_");
    }
    static_assert(gyro::parse_euler_convention("extrinsic_zxz") == euler_convention::extrinsic_zxz);
    static_assert(gyro::name(euler_convention::intrinsic_zyx) == "intrinsic_zyx");
}

TEST(EulerConvention, parse_rejects_anything_but_the_exact_names) {
    for (const char* bad : {"", "xyz", "ZYX", "Intrinsic_zyx", "intrinsic_zyx ", " intrinsic_zyx",
                            "intrinsic-zyx", "intrinsic_zyy", "intrinsic_xxy", "extrinsic_",
                            "intrinsic_zyxz", "yaw_pitch", "roll_pitch_yaw"})
        EXPECT_FALSE(gyro::parse_euler_convention(bad).has_value()) << '"' << bad << '"';
    EXPECT_EQ(gyro::name(static_cast<euler_convention>(200)), "");
}

TEST(EulerConvention, yaw_pitch_roll_is_intrinsic_zyx) {
    static_assert(euler_convention::yaw_pitch_roll == euler_convention::intrinsic_zyx);
    EXPECT_EQ(gyro::parse_euler_convention("yaw_pitch_roll"), euler_convention::intrinsic_zyx);
    EXPECT_EQ(gyro::name(euler_convention::yaw_pitch_roll), "intrinsic_zyx");
    // Yaw ψ about z, then pitch θ about the new y, then roll φ about the newest x: Rz(ψ)Ry(θ)Rx(φ).
    const double yaw = 0.4, pitch = -0.3, roll = 1.2;
    const long double y = static_cast<long double>(yaw), p = static_cast<long double>(pitch),
                      r0 = static_cast<long double>(roll);
    const auto r = ref_euler_matrix<long double>(euler_convention::intrinsic_zyx, y, p, r0);
    const auto expected = ref_axis_matrix<long double>(2, y) * ref_axis_matrix<long double>(1, p) *
                          ref_axis_matrix<long double>(0, r0);
    const mat3<double> m =
        gyro::to_matrix<euler_convention::yaw_pitch_roll>(euler_angles<double>{yaw, pitch, roll});
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            EXPECT_CLOSE(r.m[i][j], expected.m[i][j], 1e-18L);
            EXPECT_CLOSE(m(i, j), static_cast<double>(expected.m[i][j]), tol<double>(2));
        }
}

TEST(EulerConvention, metadata_classifies_the_24_conventions) {
    int intrinsic = 0, proper = 0;
    for (std::size_t n = 0; n < 24; ++n) {
        const euler_convention c = gyro::all_euler_conventions[n];
        EXPECT_EQ(static_cast<std::size_t>(c), n); // the values are stable (stored in files)
        EXPECT_NE(gyro::is_intrinsic(c), gyro::is_extrinsic(c));
        EXPECT_NE(gyro::is_proper_euler(c), gyro::is_tait_bryan(c));
        intrinsic += gyro::is_intrinsic(c);
        proper += gyro::is_proper_euler(c);
        const gyro::euler_axes a = gyro::axes(c);
        const std::string_view n3 = gyro::name(c).substr(10);
        EXPECT_EQ(a.first, n3[0] - 'x');
        EXPECT_EQ(a.second, n3[1] - 'x');
        EXPECT_EQ(a.third, n3[2] - 'x');
        EXPECT_NE(a.first, a.second);
        EXPECT_NE(a.second, a.third);
        EXPECT_EQ(gyro::is_proper_euler(c), a.first == a.third);
    }
    EXPECT_EQ(intrinsic, 12);
    EXPECT_EQ(proper, 12);
    static_assert(gyro::axes(euler_convention::extrinsic_zxz).first == 2);
    static_assert(gyro::axes(euler_convention::intrinsic_yzx).third == 0);
}

#if GYRO_HAS_CONSTEXPR_MATH
// C++20: the conversions are constant expressions.
constexpr quat<double> cx_q =
    gyro::to_quat<euler_convention::intrinsic_zyx>(euler_angles<double>{0.3, -0.2, 1.1});
constexpr euler_angles<double> cx_e = gyro::to_euler<euler_convention::intrinsic_zyx>(cx_q);
static_assert(cx_e.first > 0.2999999 && cx_e.first < 0.3000001);
static_assert(cx_e.third > 1.0999999 && cx_e.third < 1.1000001);
constexpr mat3<float> cx_m =
    gyro::to_matrix(euler_angles<float>{0.1f, 2.0f, -0.5f}, euler_convention::extrinsic_zxz);
static_assert(gyro::to_euler<euler_convention::extrinsic_zxz>(cx_m).second > 1.99f);
static_assert(gyro::gimbal_lock_distance<euler_convention::intrinsic_zxz>(quat<double>{}) == 0);
static_assert(gyro::nearest_euler<euler_convention::intrinsic_zyx>(cx_e,
                                                                   euler_angles<double>{7, 0, 0})
                  .first > 6.5);
#endif

// ---- typed tests -----------------------------------------------------------------------------------
template <class T> class Euler : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(Euler, Scalars, );

TYPED_TEST(Euler, identity_converts_exactly_in_every_convention) {
    using T = TypeParam;
    for (const euler_convention c : gyro::all_euler_conventions) {
        const quat<T> q = gyro::to_quat(euler_angles<T>{}, c);
        EXPECT_TRUE(same_bits(q, quat<T>::identity())) << conv_name(c);
        EXPECT_TRUE(same_bits(gyro::to_matrix(euler_angles<T>{}, c), mat3<T>::identity()));
        EXPECT_TRUE(same_bits(gyro::to_euler(quat<T>::identity(), c), euler_angles<T>{}))
            << conv_name(c);
        EXPECT_TRUE(same_bits(gyro::to_euler(mat3<T>::identity(), c), euler_angles<T>{}));
    }
}

TYPED_TEST(Euler, to_quat_and_to_matrix_follow_the_definition_of_each_convention) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        auto sq = make_stats<T>("to_quat(euler) rotation distance");
        auto sm = make_stats<T>("to_matrix(euler) max entry error");
        for (const euler_convention c : gyro::all_euler_conventions) {
            for (const auto& e :
                 random_euler_angles<T>(c, side_cases, static_cast<std::uint64_t>(c) + 1)) {
                const auto describe_input = [&] { return conv_name(c) + " " + describe(e); };
                const quat<T> q = gyro::to_quat(e, c);
                sq.add(in_eps<T>(distance_to(q, ref_euler_quat(c, e))), describe_input);
                EXPECT_GE(q.w, T(0));
                sm.add(max_entry_error_in_eps(gyro::to_matrix(e, c), ref_euler_matrix(c, e)),
                       describe_input);
            }
        }
        // No target of their own: held to the matrix → quaternion and quaternion → matrix
        // rows (measured: float 0.8ε / 0.9ε, double 2.5ε / 2ε).
        expect_within(sq, targets<T>::to_quat);
        expect_within(sm, targets<T>::matrix_entries + (targets<T>::single ? 0 : 0.5));
    }
}

TYPED_TEST(Euler, to_euler_of_a_quaternion_reproduces_it_with_an_unbiased_middle_angle) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        using R = ref_t<T>;
        auto rec = make_stats<T>("to_euler(quat) reconstruction distance");
        auto mid = make_stats<T>("to_euler(quat) middle angle |error|");
        double signed_sum = 0;
        std::size_t n = 0;
        for (const euler_convention c : gyro::all_euler_conventions) {
            for (const quat<T>& q :
                 random_unit_quats<T>(main_cases<T>(), 100 + static_cast<std::uint64_t>(c))) {
                const euler_angles<T> e = gyro::to_euler(q, c);
                const auto describe_input = [&] { return conv_name(c) + " " + describe(q); };
                rec.add(reconstruction_error(c, q, e), describe_input);
                const double d = in_eps<T>(promote(e.second) - ref_middle_angle<R>(c, promote(q)));
                mid.add(std::fabs(d), describe_input);
                signed_sum += d;
                ++n;
            }
        }
        expect_within(rec, targets<T>::euler_round_trip);
        expect_within(mid, targets<T>::euler_middle_angle);
        const double bias = signed_sum / static_cast<double>(n);
        std::printf("[gyro-accuracy] to_euler(quat) middle angle mean signed error %s: %.3g eps\n",
                    type_name<T>(), bias);
        EXPECT_LT(std::fabs(bias), 0.02);
    }
}

TYPED_TEST(Euler, to_euler_of_a_matrix_reproduces_its_rotation) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        auto rec = make_stats<T>("to_euler(mat3) reconstruction distance");
        auto trip = make_stats<T>("mat3 -> euler -> mat3 max entry error");
        for (const euler_convention c : gyro::all_euler_conventions) {
            for (const quat<T>& q :
                 random_unit_quats<T>(side_cases, 200 + static_cast<std::uint64_t>(c))) {
                const mat3<T> m = gyro::to_matrix(q);
                const euler_angles<T> e = gyro::to_euler(m, c);
                const auto describe_input = [&] { return conv_name(c) + " " + describe(m); };
                rec.add(reconstruction_error(c, m, e), describe_input);
                trip.add(max_entry_error_in_eps(gyro::to_matrix(e, c), promote(m)), describe_input);
            }
        }
        expect_within(rec, targets<T>::euler_round_trip);
        // The matrix round trip includes the rounding of the input matrix itself (entries within
        // 2ε of a rotation) and of the output: held to the quaternion → matrix → quaternion row.
        expect_within(trip, targets<T>::to_quat);
    }
}

TYPED_TEST(Euler, quat_euler_quat_round_trip_is_within_target) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        auto trip = make_stats<T>("quat -> euler -> quat rotation distance");
        for (const euler_convention c : gyro::all_euler_conventions)
            for (const quat<T>& q :
                 random_unit_quats<T>(side_cases, 300 + static_cast<std::uint64_t>(c))) {
                const quat<T> back = gyro::to_quat(gyro::to_euler(q, c), c);
                trip.add(in_eps<T>(distance_to(back, promote(q))),
                         [&] { return conv_name(c) + " " + describe(q); });
            }
        expect_within(trip, targets<T>::euler_round_trip);
    }
}

TYPED_TEST(Euler, angles_lie_in_their_canonical_ranges) {
    using T = TypeParam;
    const T pi = gyro::pi<T>, half = gyro::half_pi<T>;
    std::vector<quat<T>> qs = random_unit_quats<T>(2000, 400);
    for (const quat<T>& q : edge_unit_quats<T>())
        qs.push_back(q);
    for (const euler_convention c : gyro::all_euler_conventions)
        for (const quat<T>& q : qs) {
            for (const euler_angles<T> e :
                 {gyro::to_euler(q, c), gyro::to_euler(gyro::to_matrix(q), c)}) {
                EXPECT_TRUE(-pi <= e.first && e.first <= pi) << conv_name(c) << describe(q);
                EXPECT_TRUE(-pi <= e.third && e.third <= pi) << conv_name(c) << describe(q);
                if (gyro::is_proper_euler(c))
                    EXPECT_TRUE(T(0) <= e.second && e.second <= pi) << conv_name(c) << describe(q);
                else
                    EXPECT_TRUE(-half <= e.second && e.second <= half)
                        << conv_name(c) << describe(q);
            }
        }
    // An exact half-turn of an outer angle is +π, never −π: R_left(π) is the quaternion e_left, its
    // angle about the leftmost factor's axis is π (the user's first for intrinsic, third for
    // extrinsic conventions).
    for (const euler_convention c : gyro::all_euler_conventions)
        for (const T sign : {T(1), T(-1)}) {
            T v[3] = {T(0), T(0), T(0)};
            v[factors_of(c).left] = sign;
            const quat<T> q = quat<T>::from_wxyz(sign * T(0), v[0], v[1], v[2]);
            const euler_angles<T> e = gyro::to_euler(q, c);
            const euler_angles<T> em = gyro::to_euler(gyro::to_matrix(q), c);
            for (const euler_angles<T>& a : {e, em}) {
                EXPECT_TRUE(a.first == pi || a.third == pi) << conv_name(c) << describe(a);
                EXPECT_TRUE(a.first != -pi && a.third != -pi) << conv_name(c) << describe(a);
            }
        }
}

TYPED_TEST(Euler, gimbal_lock_at_every_distance_reproduces_the_rotation) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        using R = ref_t<T>;
        auto rec = make_stats<T>("to_euler(quat) near gimbal lock, reconstruction");
        auto recm = make_stats<T>("to_euler(mat3) near gimbal lock, reconstruction");
        auto mid = make_stats<T>("to_euler(quat) near gimbal lock, middle angle");
        sampler s(500);
        for (const euler_convention c : gyro::all_euler_conventions)
            for (int which = 0; which < 2; ++which)
                for (const long double delta : {0.0L, 1e-15L, 1e-12L, 1e-9L, 1e-7L, 1e-5L})
                    for (int i = 0; i < 40; ++i) {
                        long double a = s.uniform(-3.14L, 3.14L), c3 = s.uniform(-3.14L, 3.14L);
                        if (i % 4 == 0) c3 = 0;
                        if (i % 4 == 1) a = 0;
                        const quat<T> q = near_gimbal_quat<T>(c, which, delta, a, c3);
                        const euler_angles<T> e = gyro::to_euler(q, c);
                        const auto describe_input = [&] {
                            return conv_name(c) + " delta=" + describe(delta) + " " + describe(q);
                        };
                        rec.add(reconstruction_error(c, q, e), describe_input);
                        mid.add(std::fabs(in_eps<T>(promote(e.second) -
                                                    ref_middle_angle<R>(c, promote(q)))),
                                describe_input);
                        const mat3<T> m = gyro::to_matrix(q);
                        recm.add(reconstruction_error(c, m, gyro::to_euler(m, c)), describe_input);
                    }
        expect_within(rec, targets<T>::euler_round_trip);
        expect_within(recm, targets<T>::euler_round_trip);
        expect_within(mid, targets<T>::euler_middle_angle);
    }
}

TYPED_TEST(Euler, exact_gimbal_lock_sets_the_third_angle_to_zero) {
    using T = TypeParam;
    for (const euler_convention c : gyro::all_euler_conventions)
        for (int which = 0; which < 2; ++which)
            for (const long double phi : {0.0L, 0.3L, -1.7L, 3.0L, 3.14159265358979323846L}) {
                const quat<T> q = exactly_locked_quat<T>(c, which, phi);
                const euler_angles<T> e = gyro::to_euler(q, c);
                EXPECT_TRUE(same_bits(e.third, T(0))) << conv_name(c) << " " << describe(q);
                EXPECT_EQ(gyro::gimbal_lock_distance(q, c), T(0)) << conv_name(c);
                const T singular = static_cast<T>(singular_middle<long double>(c, which));
                EXPECT_EQ(e.second, singular) << conv_name(c) << " " << describe(q);
                // The locked matrix, rounded once from long double: its zero entries are exactly
                // zero. (to_matrix(q) in T need not be: with fused multiply-adds, y·z − w·x of equal
                // products is the rounding error of one of them, and the matrix is ε off lock.)
                using L = long double;
                const mat3<L> ml =
                    gyro::to_matrix(quat<L>::from_wxyz(L(q.w), L(q.x), L(q.y), L(q.z)));
                mat3<T> m{};
                for (int i = 0; i < 9; ++i)
                    m.e[i] = static_cast<T>(ml.e[i]);
                const euler_angles<T> em = gyro::to_euler(m, c);
                EXPECT_TRUE(same_bits(em.third, T(0))) << conv_name(c) << " " << describe(q);
                if constexpr (have_reference<T>) {
                    EXPECT_LE(reconstruction_error(c, q, e), targets<T>::euler_round_trip)
                        << conv_name(c) << " " << describe(q) << " -> " << describe(e);
                    EXPECT_LE(reconstruction_error(c, gyro::to_matrix(q), em),
                              targets<T>::euler_round_trip)
                        << conv_name(c) << " " << describe(q) << " -> " << describe(em);
                }
            }
}

TYPED_TEST(Euler, q_and_minus_q_give_identical_angles) {
    using T = TypeParam;
    std::vector<quat<T>> qs = random_unit_quats<T>(500, 600);
    for (const quat<T>& q : edge_unit_quats<T>())
        qs.push_back(q);
    for (const euler_convention c : gyro::all_euler_conventions) {
        for (int which = 0; which < 2; ++which)
            qs.push_back(exactly_locked_quat<T>(c, which, 0.7L));
        for (const quat<T>& q : qs) {
            EXPECT_TRUE(same_bits(gyro::to_euler(q, c), gyro::to_euler(-q, c)))
                << conv_name(c) << " " << describe(q);
            EXPECT_EQ(gyro::gimbal_lock_distance(q, c), gyro::gimbal_lock_distance(-q, c));
        }
    }
}

TYPED_TEST(Euler, intrinsic_abc_equals_extrinsic_cba_with_the_angles_reversed) {
    using T = TypeParam;
    for (std::size_t n = 0; n < 12; ++n) {
        const euler_convention in = gyro::all_euler_conventions[n];
        const gyro::euler_axes a = gyro::axes(in);
        // extrinsic CBA: the same letters read backwards.
        std::string rev = "extrinsic_";
        rev += static_cast<char>('x' + a.third);
        rev += static_cast<char>('x' + a.second);
        rev += static_cast<char>('x' + a.first);
        const euler_convention ex = *gyro::parse_euler_convention(rev);
        for (const auto& e : random_euler_angles<T>(in, 200, 700 + n)) {
            const euler_angles<T> r{e.third, e.second, e.first};
            EXPECT_TRUE(same_bits(gyro::to_quat(e, in), gyro::to_quat(r, ex))) << rev;
            EXPECT_TRUE(same_bits(gyro::to_matrix(e, in), gyro::to_matrix(r, ex))) << rev;
        }
        // And back: away from exact gimbal lock the angles are the same numbers, bit for bit.
        for (const quat<T>& q : random_unit_quats<T>(200, 800 + n)) {
            const euler_angles<T> ei = gyro::to_euler(q, in), ee = gyro::to_euler(q, ex);
            EXPECT_TRUE(same_bits(ei, euler_angles<T>{ee.third, ee.second, ee.first})) << rev;
            const euler_angles<T> mi = gyro::to_euler(gyro::to_matrix(q), in);
            const euler_angles<T> me = gyro::to_euler(gyro::to_matrix(q), ex);
            EXPECT_TRUE(same_bits(mi, euler_angles<T>{me.third, me.second, me.first})) << rev;
        }
    }
}

TYPED_TEST(Euler, lecture_gimbal_lock_example_depends_only_on_a_plus_c) {
    using T = TypeParam;
    // R_x(a)·R_y(π/2)·R_z(c) is intrinsic_xyz (a, π/2, c): it depends on a + c only.
    constexpr euler_convention C = euler_convention::intrinsic_xyz;
    const T half = gyro::half_pi<T>;
    for (const T sum : {T(0), T(0.5), T(-2), T(3)}) {
        const quat<T> ref = gyro::to_quat<C>(euler_angles<T>{sum, half, T(0)});
        for (const T a : {T(-1.5), T(0.25), T(1), T(2.5)}) {
            const quat<T> q = gyro::to_quat<C>(euler_angles<T>{a, half, sum - a});
            EXPECT_LE(gyro::angle(q, ref), tol<T>(8)) << describe(a) << " " << describe(sum);
            const mat3<T> m = gyro::to_matrix<C>(euler_angles<T>{a, half, sum - a});
            const mat3<T> mr = gyro::to_matrix<C>(euler_angles<T>{sum, half, T(0)});
            for (int i = 0; i < 9; ++i)
                EXPECT_CLOSE(m.e[i], mr.e[i], tol<T>(8));
        }
        // to_euler sees the lock (the middle is π/2 within rounding) and returns a triple with
        // the same sum.
        const euler_angles<T> e = gyro::to_euler<C>(ref);
        EXPECT_CLOSE(e.second, half, tol<T>(2));
        EXPECT_LE(gyro::angle(gyro::to_quat<C>(e), ref), tol<T>(8));
    }
    // At −π/2 it depends on a − c.
    const quat<T> r2 = gyro::to_quat<C>(euler_angles<T>{T(0.75), -half, T(0)});
    const quat<T> q2 = gyro::to_quat<C>(euler_angles<T>{T(1.75), -half, T(1)});
    EXPECT_LE(gyro::angle(q2, r2), tol<T>(8));
}

TYPED_TEST(Euler, at_gimbal_lock_the_rotation_depends_on_the_documented_sum_or_difference) {
    using T = TypeParam;
    // docs/euler.md: proper Euler b = 0 → a + c, b = π → a − c; Tait–Bryan b = +π/2 → a + c for
    // these six (cyclic intrinsic names, anticyclic extrinsic names) and a − c for the other six,
    // the other way round at b = −π/2.
    const euler_convention plus_at_half_pi[] = {
        euler_convention::intrinsic_xyz, euler_convention::intrinsic_yzx,
        euler_convention::intrinsic_zxy, euler_convention::extrinsic_xzy,
        euler_convention::extrinsic_yxz, euler_convention::extrinsic_zyx};
    for (const euler_convention c : gyro::all_euler_conventions)
        for (int which = 0; which < 2; ++which) {
            bool plus = which == 0;
            if (gyro::is_tait_bryan(c)) {
                bool listed = false;
                for (const euler_convention p : plus_at_half_pi)
                    listed = listed || p == c;
                plus = (which == 1) == listed;
            }
            const T b = static_cast<T>(singular_middle<long double>(c, which));
            const T s = plus ? T(1) : T(-1);
            const quat<T> ref = gyro::to_quat(euler_angles<T>{T(0.8), b, T(0)}, c);
            for (const T a : {T(-2), T(0.3), T(1.1)}) {
                // first + s·third = 0.8 throughout.
                const quat<T> q = gyro::to_quat(euler_angles<T>{a, b, s * (T(0.8) - a)}, c);
                EXPECT_LE(gyro::angle(q, ref), tol<T>(16)) << conv_name(c) << " b=" << describe(b);
                const quat<T> wrong = gyro::to_quat(euler_angles<T>{a, b, -s * (T(0.8) - a)}, c);
                EXPECT_GT(gyro::angle(wrong, ref), T(0.1)) << conv_name(c) << " b=" << describe(b);
            }
        }
}

// The run-time forms switch over the compile-time ones (the same inlined code), so they agree bit for
// bit; where the compiler contracts multiply-adds it may fuse a product in one inlined copy and
// not in the other (a product shared with the caller's own code stays unfused), so there the two
// agree to a rounding: 4ε of a unit quaternion's and a matrix's entries, 16ε·π of an angle.
TYPED_TEST(Euler, compile_time_and_run_time_conventions_agree_bit_for_bit) {
    using T = TypeParam;
    const T tq = tol<T>(4), ta = tol<T>(16) * gyro::pi<T>;
    const std::vector<quat<T>> qs = random_unit_quats<T>(50, 900);
    for_each_convention_ct([&](auto cc) {
        constexpr euler_convention C = decltype(cc)::value;
        for (const auto& e : random_euler_angles<T>(C, 50, 901)) {
            EXPECT_TRUE(same_bits_up_to_contraction(gyro::to_quat<C>(e), gyro::to_quat(e, C), tq));
            EXPECT_TRUE(
                same_bits_up_to_contraction(gyro::to_matrix<C>(e), gyro::to_matrix(e, C), tq));
            const euler_angles<T> prev{e.first + T(6), -e.second, e.third - T(3)};
            EXPECT_TRUE(same_bits_up_to_contraction(gyro::nearest_euler<C>(e, prev),
                                                    gyro::nearest_euler(e, prev, C), ta));
        }
        for (const quat<T>& q : qs) {
            const mat3<T> m = gyro::to_matrix(q);
            EXPECT_TRUE(
                same_bits_up_to_contraction(gyro::to_euler<C>(q), gyro::to_euler(q, C), ta));
            EXPECT_TRUE(
                same_bits_up_to_contraction(gyro::to_euler<C>(m), gyro::to_euler(m, C), ta));
            EXPECT_TRUE(same_bits_up_to_contraction(gyro::gimbal_lock_distance<C>(q),
                                                    gyro::gimbal_lock_distance(q, C), ta));
            EXPECT_TRUE(same_bits_up_to_contraction(gyro::gimbal_lock_distance<C>(m),
                                                    gyro::gimbal_lock_distance(m, C), ta));
            const euler_angles<T> prev{T(1), T(2), T(3)};
            EXPECT_TRUE(same_bits_up_to_contraction(gyro::nearest_euler<C>(q, prev),
                                                    gyro::nearest_euler(q, prev, C), ta));
            EXPECT_TRUE(same_bits_up_to_contraction(gyro::nearest_euler<C>(m, prev),
                                                    gyro::nearest_euler(m, prev, C), ta));
        }
    });
}

TYPED_TEST(Euler, nan_in_gives_nan_out_and_the_zero_quaternion_has_no_angles) {
    using T = TypeParam;
    const auto all_nan = [](euler_angles<T> e) {
        return std::isnan(e.first) && std::isnan(e.second) && std::isnan(e.third);
    };
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (const euler_convention c : gyro::all_euler_conventions) {
        EXPECT_TRUE(all_nan(gyro::to_euler(quat<T>::from_wxyz(0, 0, 0, 0), c))) << conv_name(c);
        for (const quat<T>& q : nonfinite_quats<T>()) {
            const euler_angles<T> e = gyro::to_euler(q, c);
            EXPECT_TRUE(all_nan(e)) << conv_name(c) << " " << describe(q) << " -> " << describe(e);
            EXPECT_TRUE(std::isnan(gyro::gimbal_lock_distance(q, c))) << describe(q);
        }
        const quat<T> qn = gyro::to_quat(euler_angles<T>{nan, T(0), T(0)}, c);
        EXPECT_TRUE(std::isnan(qn.w) || std::isnan(qn.x)) << conv_name(c);
        const mat3<T> mn = gyro::to_matrix(euler_angles<T>{T(0), nan, T(0)}, c);
        EXPECT_TRUE(std::isnan(mn.e[0]) || std::isnan(mn.e[4]) || std::isnan(mn.e[8]));
        mat3<T> bad = mat3<T>::identity();
        bad(1, 2) = nan;
        const euler_angles<T> eb = gyro::to_euler(bad, c);
        EXPECT_TRUE(std::isnan(eb.first) || std::isnan(eb.second) || std::isnan(eb.third))
            << conv_name(c);
    }
}

TYPED_TEST(Euler, non_unit_quaternions_give_the_angles_of_the_normalized_one) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        auto rec = make_stats<T>("to_euler(non-unit quat) reconstruction distance");
        const std::vector<quat<T>> qs = random_unit_quats<T>(20, 1000);
        for (const euler_convention c : gyro::all_euler_conventions)
            for (const quat<T>& u : qs)
                for (const quat<T>& s : edge_nonunit_quats<T>()) {
                    // Scale u by the norm of an edge case: 2, 1e±30, the huge/tiny scales of T.
                    const T k = gyro::norm(s);
                    if (!(k > T(0) && k < std::numeric_limits<T>::infinity())) continue;
                    const quat<T> q = u * k;
                    if (!(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) &&
                          std::isfinite(q.z)))
                        continue;
                    rec.add(reconstruction_error(c, q, gyro::to_euler(q, c)),
                            [&] { return conv_name(c) + " " + describe(q); });
                }
        // One more rounding than for unit input where q is rescaled first.
        expect_within(rec, targets<T>::euler_round_trip + 1);
    }
}

TYPED_TEST(Euler, edge_case_rotations_reproduce_within_target) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        auto rec = make_stats<T>("to_euler(edge quats) reconstruction distance");
        auto recm = make_stats<T>("to_euler(mat3 of edge quats) reconstruction distance");
        for (const euler_convention c : gyro::all_euler_conventions)
            for (const quat<T>& q : edge_unit_quats<T>()) {
                const auto describe_input = [&] { return conv_name(c) + " " + describe(q); };
                rec.add(reconstruction_error(c, q, gyro::to_euler(q, c)), describe_input);
                const mat3<T> m = gyro::to_matrix(q);
                recm.add(reconstruction_error(c, m, gyro::to_euler(m, c)), describe_input);
            }
        expect_within(rec, targets<T>::euler_round_trip);
        expect_within(recm, targets<T>::euler_round_trip);
    }
}

TYPED_TEST(Euler, to_euler_inverts_to_quat_away_from_gimbal_lock) {
    using T = TypeParam;
    for (const euler_convention c : gyro::all_euler_conventions)
        for (const auto& e : random_euler_angles<T>(c, 300, 1100)) {
            if (gyro::is_proper_euler(c) ? (e.second < T(0.1) || e.second > T(3.04))
                                         : std::fabs(e.second) > T(1.47))
                continue; // near gimbal lock the outer angles are ill-conditioned
            const euler_angles<T> back = gyro::to_euler(gyro::to_quat(e, c), c);
            const euler_angles<T> backm = gyro::to_euler(gyro::to_matrix(e, c), c);
            for (const euler_angles<T>& b : {back, backm}) {
                // Outer angles at ±π may come back as ∓π.
                EXPECT_CLOSE(std::remainder(b.first - e.first, gyro::two_pi<T>), T(0), tol<T>(64))
                    << conv_name(c) << describe(e) << describe(b);
                EXPECT_CLOSE(b.second, e.second, tol<T>(16)) << conv_name(c) << describe(e);
                EXPECT_CLOSE(std::remainder(b.third - e.third, gyro::two_pi<T>), T(0), tol<T>(64))
                    << conv_name(c) << describe(e) << describe(b);
            }
        }
}

TYPED_TEST(Euler, gimbal_lock_distance_keeps_its_relative_precision_when_tiny) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        using R = ref_t<T>;
        auto rel = make_stats<T>("gimbal_lock_distance(quat) relative error");
        auto relm = make_stats<T>("gimbal_lock_distance(mat3) vs middle angle, absolute");
        sampler s(1200);
        for (const euler_convention c : gyro::all_euler_conventions)
            for (int which = 0; which < 2; ++which)
                for (const long double delta :
                     {1e-30L, 1e-15L, 1e-12L, 1e-9L, 1e-7L, 1e-5L, 0.1L, 0.7L})
                    for (int i = 0; i < 10; ++i) {
                        const quat<T> q = near_gimbal_quat<T>(c, which, delta, s.uniform(-3, 3),
                                                              s.uniform(-3, 3));
                        const T d = gyro::gimbal_lock_distance(q, c);
                        const R ref = ref_gimbal_distance<R>(c, promote(q));
                        rel.add(relative_error_in_eps(d, ref),
                                [&] { return conv_name(c) + " " + describe(q); });
                        const mat3<T> m = gyro::to_matrix(q);
                        relm.add(
                            in_eps<T>(rm::abs(promote(gyro::gimbal_lock_distance(m, c)) - ref)));
                    }
        expect_within(rel, 2);
        expect_within(relm, targets<T>::euler_middle_angle + 2); // includes the matrix's rounding
    }
    // The identity is 0 away from lock for proper conventions (middle 0) and π/2 for Tait–Bryan.
    EXPECT_EQ(gyro::gimbal_lock_distance(quat<T>::identity(), euler_convention::intrinsic_zxz),
              T(0));
    EXPECT_EQ(gyro::gimbal_lock_distance(quat<T>::identity(), euler_convention::intrinsic_zyx),
              gyro::half_pi<T>);
}

// ---- nearest_euler ---------------------------------------------------------------------------------
// The rounding allowance, in ε, of a triple of large angles: one ulp of each (|x|·ε at most) — the
// turns nearest_euler adds cost up to two roundings.
template <class T> double size_in_eps(euler_angles<T> e) {
    return static_cast<double>(std::fabs(e.first) + std::fabs(e.second) + std::fabs(e.third));
}

TYPED_TEST(Euler, nearest_euler_undoes_whole_turns_and_picks_the_nearer_twin) {
    using T = TypeParam;
    const T pi = gyro::pi<T>;
    for (const euler_convention c : gyro::all_euler_conventions)
        for (const quat<T>& q : random_unit_quats<T>(100, 1300)) {
            const euler_angles<T> e = gyro::to_euler(q, c);
            if (gyro::gimbal_lock_distance(q, c) < T(1e-3)) continue;
            // Previous = e moved by whole turns and a little noise: nearest_euler returns e moved by
            // exactly those turns.
            const euler_angles<T> prev{e.first + 2 * gyro::two_pi<T> + T(0.01),
                                       e.second - gyro::two_pi<T> - T(0.02),
                                       e.third - 3 * gyro::two_pi<T> + T(0.03)};
            const euler_angles<T> n = gyro::nearest_euler(q, prev, c);
            EXPECT_CLOSE(n.first, e.first + 2 * gyro::two_pi<T>, tol<T>(64)) << conv_name(c);
            EXPECT_CLOSE(n.second, e.second - gyro::two_pi<T>, tol<T>(64)) << conv_name(c);
            EXPECT_CLOSE(n.third, e.third - 3 * gyro::two_pi<T>, tol<T>(64)) << conv_name(c);
            // Previous = the twin (plus noise): the twin comes back.
            const euler_angles<T> twin{
                e.first + pi, gyro::is_proper_euler(c) ? -e.second : pi - e.second, e.third + pi};
            const euler_angles<T> near_twin{twin.first - T(0.01), twin.second + T(0.01),
                                            twin.third + T(0.02)};
            const euler_angles<T> t = gyro::nearest_euler(e, near_twin, c);
            EXPECT_CLOSE(t.first, twin.first, tol<T>(16)) << conv_name(c) << describe(e);
            EXPECT_CLOSE(t.second, twin.second, tol<T>(16)) << conv_name(c) << describe(e);
            EXPECT_CLOSE(t.third, twin.third, tol<T>(16)) << conv_name(c) << describe(e);
            // Both are the rotation q, up to the rounding of angles of that size (half an ulp of
            // each, |x|·ε/2 at most).
            if constexpr (have_reference<T>) {
                EXPECT_LE(reconstruction_error(c, q, n),
                          targets<T>::euler_round_trip + size_in_eps(n))
                    << conv_name(c) << describe(n);
                EXPECT_LE(reconstruction_error(c, q, t),
                          targets<T>::euler_round_trip + size_in_eps(t))
                    << conv_name(c) << describe(t);
            }
        }
}

TYPED_TEST(Euler, nearest_euler_keeps_an_animation_curve_continuous) {
    using T = TypeParam;
    // A rotation that tumbles about a fixed axis through many turns, sampled finely: the canonical
    // angles jump by 2π (and flip to the twin), the nearest_euler chain never jumps.
    const gyro::vec3<T> axis = gyro::normalize(gyro::vec3<T>{T(0.3), T(-0.5), T(0.8)});
    const quat<T> base = gyro::normalize(quat<T>::from_wxyz(T(0.9), T(0.1), T(-0.3), T(0.2)));
    for (const euler_convention c : gyro::all_euler_conventions) {
        euler_angles<T> prev = gyro::to_euler(base, c);
        T biggest_step = 0;
        int canonical_jumps = 0;
        euler_angles<T> prev_canonical = prev;
        for (int k = 1; k <= 2000; ++k) {
            const quat<T> q = quat<T>::from_axis_angle(axis, T(k) * T(0.01)) * base;
            const euler_angles<T> n = gyro::nearest_euler(q, prev, c);
            const euler_angles<T> e = gyro::to_euler(q, c);
            biggest_step = gyro_test::nan_max({biggest_step, std::fabs(n.first - prev.first),
                                               std::fabs(n.second - prev.second),
                                               std::fabs(n.third - prev.third)});
            canonical_jumps += std::fabs(e.first - prev_canonical.first) > T(1) ||
                               std::fabs(e.third - prev_canonical.third) > T(1);
            if constexpr (have_reference<T>) {
                EXPECT_LE(reconstruction_error(c, q, n),
                          targets<T>::euler_round_trip + size_in_eps(n))
                    << conv_name(c) << " k=" << k << " " << describe(n);
            }
            prev = n;
            prev_canonical = e;
        }
        // 0.01 rad per frame moves the angles by a few hundredths unless the path passes close to
        // gimbal lock, where the outer angles must turn fast; it never jumps by turns.
        EXPECT_LT(biggest_step, T(1)) << conv_name(c);
        EXPECT_GT(canonical_jumps, 0) << conv_name(c); // the test path does wrap
    }
}

TYPED_TEST(Euler, nearest_euler_at_gimbal_lock_moves_along_the_free_line) {
    using T = TypeParam;
    for (const euler_convention c : gyro::all_euler_conventions)
        for (int which = 0; which < 2; ++which) {
            const quat<T> q = exactly_locked_quat<T>(c, which, 0.9L);
            const euler_angles<T> e = gyro::to_euler(q, c); // third = 0
            const euler_angles<T> prev{T(0.2), e.second + T(0.001), T(-1.1)};
            const euler_angles<T> n = gyro::nearest_euler(q, prev, c);
            // The change is split evenly: first − prev.first = ±(third − prev.third).
            EXPECT_CLOSE(std::fabs(n.first - prev.first), std::fabs(n.third - prev.third),
                         tol<T>(8))
                << conv_name(c);
            EXPECT_EQ(n.second, e.second) << conv_name(c);
            // It is nearer to prev than the canonical triple and than any turn-shift of it.
            const auto dist2 = [&](euler_angles<T> a) {
                return (a.first - prev.first) * (a.first - prev.first) +
                       (a.second - prev.second) * (a.second - prev.second) +
                       (a.third - prev.third) * (a.third - prev.third);
            };
            EXPECT_LE(dist2(n), dist2(e) + tol<T>(8)) << conv_name(c);
            if constexpr (have_reference<T>) {
                EXPECT_LE(reconstruction_error(c, q, n), targets<T>::euler_round_trip)
                    << conv_name(c) << describe(n);
            }
        }
}

// Next to gimbal lock only first ± third is determined: to_euler() of a rounded q may split it
// anywhere (float yaw_pitch_roll (45°, 90°, 30°) came back as (97.5°, 90°, 82.5°), 52° from the
// input). nearest_euler re-splits it toward `previous` within a 4ε change of the rotation.
TYPED_TEST(Euler, nearest_euler_next_to_gimbal_lock_returns_the_previous_split) {
    using T = TypeParam;
    constexpr euler_convention ypr = euler_convention::yaw_pitch_roll;
    const euler_angles<T> in{gyro::radians(T(45)), gyro::radians(T(90)), gyro::radians(T(30))};
    const quat<T> q = gyro::to_quat<ypr>(in);
    const euler_angles<T> n = gyro::nearest_euler<ypr>(q, in);
    EXPECT_CLOSE(n.first, in.first, tol<T>(64)) << describe(n);
    EXPECT_CLOSE(n.second, in.second, tol<T>(64)) << describe(n);
    EXPECT_CLOSE(n.third, in.third, tol<T>(64)) << describe(n);
    // Every convention, both locks, at and next to them (δ from 0 to 1e-2), outer angles of every
    // size: the result stays on the input (within the ε/δ conditioning of the second angle there)
    // and reproduces q to the to_euler target plus the 4ε allowed for the re-split.
    const T eps = gyro::epsilon<T>();
    const T deltas[] = {T(0), eps, T(3) * eps, T(30) * eps, T(1e-6), T(1e-4), T(1e-2)};
    const T outer[][2] = {
        {T(0.785), T(0.524)}, {T(-2.5), T(1.9)}, {T(3), T(-3)}, {T(-0.7), T(2.2)}};
    double worst_rotation = 0;
    T worst_distance = 0;
    for (const euler_convention c : gyro::all_euler_conventions) {
        const bool proper = gyro::is_proper_euler(c);
        const T lock[2] = {proper ? T(0) : gyro::half_pi<T>,
                           proper ? gyro::pi<T> : -gyro::half_pi<T>};
        for (const T l : lock)
            for (const T d : deltas)
                for (const auto& o : outer) {
                    // toward the inside of the second angle's range
                    const T b = l > T(0) ? l - d : l + d;
                    const euler_angles<T> e{o[0], b, o[1]};
                    const quat<T> qe = gyro::to_quat(e, c);
                    const euler_angles<T> r = gyro::nearest_euler(qe, e, c);
                    worst_distance =
                        std::max({worst_distance, std::fabs(r.first - e.first),
                                  std::fabs(r.second - e.second), std::fabs(r.third - e.third)});
                    EXPECT_LE(std::fabs(r.first - e.first) + std::fabs(r.third - e.third),
                              tol<T>(1024))
                        << conv_name(c) << " delta=" << d << describe(r);
                    if constexpr (have_reference<T>) {
                        const double err = reconstruction_error(c, qe, r);
                        worst_rotation = std::max(worst_rotation, err);
                        EXPECT_LE(err, targets<T>::euler_round_trip + 4 + size_in_eps(r))
                            << conv_name(c) << " delta=" << d << describe(r);
                    }
                }
    }
    std::printf("[gyro-accuracy] nearest_euler next to lock: worst distance from the input %.3g, "
                "worst rotation error %.2f eps\n",
                static_cast<double>(worst_distance), worst_rotation);
}

} // namespace
