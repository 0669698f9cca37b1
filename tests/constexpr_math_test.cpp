// Accuracy of gyro's constexpr math (detail/constexpr_math.hpp), the path scalar.hpp's wrappers
// take during constant evaluation. Each table below is computed by the compiler — the values
// are constexpr variables, evaluated in a constant expression — and compared at run time with
// <cmath> on the same inputs, in units of the ulp of the <cmath> result:
//   float and double: ≤ 1 ulp from <cmath> (the constexpr path works in long double and rounds
//   once; both are then within about ½ ulp of the exact value); long double: ≤ 4 ulp (sin/cos/atan2/
//   exp/log/sqrt); pow's error grows with |y·log x| (≤ 64 ulp on this table for long double).
// In C++20 the same comparison is made one level up: quaternions built by gyro in a constant
// expression (from_axis_angle, from_rotation_vector, to_rotation_vector, to_quat, exp, log, pow,
// the Lie Jacobians) against the same calls at run time, within a few ε.
#include <gyro/detail/constexpr_math.hpp>
#include <gyro/lie.hpp>
#include <gyro/quat.hpp>

#include "support/nan_max.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace {

namespace cx = gyro::detail::cx;

constexpr std::size_t table_size = 200;

// A constexpr linear congruential generator: the inputs are the same at compile and at run time.
struct lcg {
    std::uint64_t s;
    constexpr long double next01() noexcept { // [0, 1)
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<long double>(s >> 11) * 0x1p-53L;
    }
    constexpr long double uniform(long double lo, long double hi) noexcept {
        return lo + (hi - lo) * next01();
    }
};

enum class fn { sqrt, sin, cos, atan2, exp, log, pow };

template <class T> struct sample { T x, y, value; };

template <class T> constexpr T input_x(fn f, lcg& g, std::size_t i) noexcept {
    const long double u = g.next01();
    switch (f) {
    case fn::sqrt:
    case fn::log: {
        const long double e = -30.0L + 60.0L * u; // 10^[-30, 30]
        long double x = 1.0L;
        for (int k = 0; k < 60 && k < static_cast<int>(e + 30.0L); ++k)
            x *= 10.0L;
        x *= 1e-30L * (1.0L + 9.0L * g.next01());
        return i == 0 ? std::numeric_limits<T>::denorm_min() * T(5) : static_cast<T>(x);
    }
    case fn::sin:
    case fn::cos:
        return static_cast<T>(i < 20 ? g.uniform(-1e6L, 1e6L) : g.uniform(-12.0L, 12.0L));
    case fn::atan2:
        return static_cast<T>(i < 8 ? 0.0L : g.uniform(-2.0L, 2.0L));
    case fn::exp:
        return static_cast<T>(std::numeric_limits<T>::max_exponent < 200
                                  ? g.uniform(-80.0L, 80.0L)
                                  : g.uniform(-700.0L, 700.0L));
    case fn::pow:
        return static_cast<T>(g.uniform(0.1L, 10.0L));
    }
    return T(0);
}
template <class T> constexpr T input_y(fn f, lcg& g, std::size_t i) noexcept {
    if (f == fn::atan2)
        return static_cast<T>(i % 3 == 0 ? -g.uniform(0.0L, 2.0L) : g.uniform(-2.0L, 2.0L));
    if (f == fn::pow)
        return static_cast<T>(std::numeric_limits<T>::max_exponent < 200
                                  ? g.uniform(-10.0L, 10.0L)
                                  : g.uniform(-20.0L, 20.0L));
    return T(0);
}
template <class T> constexpr T eval(fn f, T x, T y) noexcept {
    switch (f) {
    case fn::sqrt:
        return cx::sqrt(x);
    case fn::sin:
        return cx::sin(x);
    case fn::cos:
        return cx::cos(x);
    case fn::atan2:
        return cx::atan2(y, x);
    case fn::exp:
        return cx::exp(x);
    case fn::log:
        return cx::log(x);
    case fn::pow:
        return cx::pow(x, y);
    }
    return T(0);
}
template <class T> T eval_std(fn f, T x, T y) {
    switch (f) {
    case fn::sqrt:
        return std::sqrt(x);
    case fn::sin:
        return std::sin(x);
    case fn::cos:
        return std::cos(x);
    case fn::atan2:
        return std::atan2(y, x);
    case fn::exp:
        return std::exp(x);
    case fn::log:
        return std::log(x);
    case fn::pow:
        return std::pow(x, y);
    }
    return T(0);
}
template <class T, fn F> constexpr std::array<sample<T>, table_size> make_table() noexcept {
    std::array<sample<T>, table_size> t{};
    lcg g{0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(F)};
    for (std::size_t i = 0; i < table_size; ++i) {
        const T x = input_x<T>(F, g, i), y = input_y<T>(F, g, i);
        t[i] = {x, y, eval(F, x, y)};
    }
    return t;
}

/// |a − b| in ulps of b (the spacing of T at |b|); 0 when equal, a large number for NaN mismatch.
template <class T> double ulps(T a, T b) {
    if (a == b) return 0;
    if (std::isnan(a) || std::isnan(b)) return 1e30;
    const T spacing = std::nextafter(std::abs(b), std::numeric_limits<T>::infinity()) - std::abs(b);
    return static_cast<double>(std::abs(a - b) / spacing);
}

template <class T, fn F> double worst_ulps(const char* name) {
    static constexpr std::array<sample<T>, table_size> table =
        make_table<T, F>(); // constant evaluation
    double worst = 0;
    for (const sample<T>& s : table)
        worst = gyro_test::nan_max(worst, ulps(s.value, eval_std(F, s.x, s.y)));
    std::printf("[gyro-accuracy] constexpr %s (%zu-byte float): worst %.3g ulp vs <cmath>\n", name,
                sizeof(T), worst);
    return worst;
}

template <class T> class ConstexprMath : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(ConstexprMath, Scalars, );

template <class T> double bound(double for_float_double, double for_long_double) {
    return std::numeric_limits<T>::digits > 53 ? for_long_double : for_float_double;
}

TYPED_TEST(ConstexprMath, constant_evaluated_functions_are_within_an_ulp_of_cmath) {
    using T = TypeParam;
    EXPECT_LE((worst_ulps<T, fn::sqrt>("sqrt")), bound<T>(1, 2));
    EXPECT_LE((worst_ulps<T, fn::sin>("sin")), bound<T>(1, 4));
    EXPECT_LE((worst_ulps<T, fn::cos>("cos")), bound<T>(1, 4));
    EXPECT_LE((worst_ulps<T, fn::atan2>("atan2")), bound<T>(1, 4));
    EXPECT_LE((worst_ulps<T, fn::exp>("exp")), bound<T>(1, 4));
    EXPECT_LE((worst_ulps<T, fn::log>("log")), bound<T>(1, 4));
    // pow = exp(y·log x) in W: for long double (W = T) the error is about |y·ln x| ulp; the table has
    // |y·ln x| up to 46. gyro itself calls pow with x = a norm near 1, where ln x ≈ 0.
    EXPECT_LE((worst_ulps<T, fn::pow>("pow")), bound<T>(1, 64));
}

TYPED_TEST(ConstexprMath, special_values_follow_annex_f) {
    using T = TypeParam;
    constexpr T inf = std::numeric_limits<T>::infinity();
    constexpr T pi = gyro::pi<T>;
    static_assert(cx::sqrt(T(0)) == T(0) && cx::signbit(cx::sqrt(-T(0))));
    static_assert(cx::sqrt(inf) == inf && cx::sqrt(T(4)) == T(2));
    static_assert(cx::sin(-T(0)) == T(0) && cx::signbit(cx::sin(-T(0))) && cx::cos(T(0)) == T(1));
    static_assert(cx::atan2(T(0), T(1)) == T(0) && cx::atan2(T(0), -T(0)) == pi &&
                  cx::atan2(-T(0), -T(1)) == -pi);
    static_assert(cx::atan2(T(1), T(0)) == gyro::half_pi<T> && cx::atan2(-inf, inf) == -pi / T(4));
    static_assert(cx::exp(T(0)) == T(1) && cx::exp(-inf) == T(0) && cx::exp(T(1e5)) == inf);
    static_assert(cx::log(T(1)) == T(0) && cx::log(T(0)) == -inf && cx::log(inf) == inf);
    static_assert(cx::pow(T(2), T(10)) == T(1024) && cx::pow(T(-2), T(3)) == T(-8) &&
                  cx::pow(T(0), T(-1)) == inf);
    static_assert(cx::pow(T(7), T(0)) == T(1) && cx::pow(T(1), inf) == T(1));
    static_assert(cx::abs(-T(0)) == T(0) && !cx::signbit(cx::abs(-T(0))));
    EXPECT_TRUE(std::isnan(cx::sqrt(T(-1))));
    EXPECT_TRUE(std::isnan(cx::log(T(-1))));
    EXPECT_TRUE(std::isnan(cx::pow(T(-2), T(0.5))));
}

#if GYRO_HAS_CONSTEXPR_MATH
using namespace gyro;

template <class T> double quat_error(quat<T> a, quat<T> b) {
    return static_cast<double>(std::sqrt(norm_squared(a - b)) / epsilon<T>());
}
template <class T> double vec_error(vec3<T> a, vec3<T> b) {
    return static_cast<double>(length(a - b) /
                               (epsilon<T>() * gyro_test::nan_max(T(1), length(b))));
}
template <class T> double mat_error(const mat3<T>& a, const mat3<T>& b) {
    T worst = 0;
    for (int i = 0; i < 9; ++i)
        worst = gyro_test::nan_max(worst, std::abs(a.e[i] - b.e[i]));
    return static_cast<double>(worst / epsilon<T>());
}

template <class T> struct rotations {
    quat<T> axis_angle, rotvec, from_matrix, exp_q, log_q, pow_q, normalized;
    vec3<T> rotvec_back, rotated;
    mat3<T> jl, jri;
    T angle;
};
template <class T> constexpr rotations<T> build(vec3<T> axis, T a, vec3<T> v) noexcept {
    rotations<T> r{};
    r.axis_angle = quat<T>::from_axis_angle(axis, a);
    r.rotvec = quat<T>::from_rotation_vector(v);
    r.from_matrix = to_quat(to_matrix(r.rotvec));
    r.exp_q = exp(quat<T>::from_wxyz(T(0.1), v.x, v.y, v.z));
    r.log_q = log(r.axis_angle);
    r.pow_q = pow(r.rotvec, T(0.3));
    r.normalized = normalize(quat<T>::from_wxyz(T(1), T(2), T(3), T(4)));
    r.rotvec_back = to_rotation_vector(r.rotvec);
    r.rotated = rotate(r.axis_angle, v);
    r.jl = left_jacobian(v);
    r.jri = right_jacobian_inverse(v);
    r.angle = angle(r.axis_angle, r.rotvec);
    return r;
}

TYPED_TEST(ConstexprMath, rotations_built_at_compile_time_match_run_time_to_target) {
    using T = TypeParam;
    constexpr vec3<T> axis{T(1), T(-2), T(0.5)};
    constexpr vec3<T> v{T(0.3), T(-1.1), T(2.2)};
    constexpr T a = T(2.5);
    constexpr rotations<T> c = build(axis, a, v); // every call above, in a constant expression
    const rotations<T> r = build(axis, a, v);     // the same calls at run time (<cmath>)
    EXPECT_LE(quat_error(c.axis_angle, r.axis_angle), 4);
    EXPECT_LE(quat_error(c.rotvec, r.rotvec), 4);
    EXPECT_LE(quat_error(c.from_matrix, r.from_matrix), 4);
    EXPECT_LE(quat_error(c.exp_q, r.exp_q), 4);
    EXPECT_LE(quat_error(c.log_q, r.log_q), 4);
    EXPECT_LE(quat_error(c.pow_q, r.pow_q), 4);
    EXPECT_LE(quat_error(c.normalized, r.normalized), 4);
    EXPECT_LE(vec_error(c.rotvec_back, r.rotvec_back), 4);
    EXPECT_LE(vec_error(c.rotated, r.rotated), 4);
    EXPECT_LE(mat_error(c.jl, r.jl), 4);
    EXPECT_LE(mat_error(c.jri, r.jri), 4);
    EXPECT_LE(std::abs(c.angle - r.angle), T(8) * epsilon<T>() * r.angle);
}
#else
TEST(ConstexprMath, gyro_functions_are_constexpr_only_in_cxx20) {
    GTEST_SKIP()
        << "C++17 build: GYRO_CONSTEXPR_MATH is empty; the C++20 presets run this comparison";
}
#endif

} // namespace
