// Tests of gyro/rotation_matrix.hpp: elementary rotations, degrees, Rodrigues, the matrix exp and
// log, is_rotation, nearest_rotation, and what to_quat() does with matrices that are only nearly
// orthonormal. Accuracy is measured against the reference precision of support/reference.hpp
// (long double for float, __float128 for double and long double) on the same binary inputs, and
// asserted against the targets of docs/targets.md.
#include <gyro/rotation_matrix.hpp>

#include "support/conversions_reference.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace {

using namespace gyro;
using namespace gyro_test;

template <class T> class RotationMatrix : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(RotationMatrix, Scalars, );

constexpr std::size_t unit_cases = 10000;

/// The bounds of the matrices built here from an axis and an angle or a rotation vector
/// (docs/targets.md: rotation_entries, rotation_orthonormality).
template <class T> constexpr double entries_target = targets<T>::rotation_entries;
template <class T> constexpr double orthonormality_target = targets<T>::rotation_orthonormality;

template <class T> mat3<T> nan_matrix() {
    const T n = std::numeric_limits<T>::quiet_NaN();
    return mat3<T>::from_rows(n, n, n, n, n, n, n, n, n);
}

/// cos and sin of d degrees in the reference precision (conversions_reference.hpp).
template <class T> rcomplex<ref_t<T>> ref_cis_degrees(T d) {
    return ref_cis_degrees_of<ref_t<T>>(static_cast<long double>(d));
}

// ---- elementary rotations ------------------------------------------------------------------------
TYPED_TEST(RotationMatrix, rotation_z_of_a_quarter_turn_maps_x_to_y) {
    using T = TypeParam;
    const T e = epsilon<T>();
    const vec3<T> x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    const vec3<T> zx = rotation_z(half_pi<T>) * x, xy = rotation_x(half_pi<T>) * y,
                  yz = rotation_y(half_pi<T>) * z;
    EXPECT_LE(length(zx - y), e);
    EXPECT_LE(length(xy - z), e);
    EXPECT_LE(length(yz - x), e);
    EXPECT_EQ(rotation_z_degrees(T(90)) * x, y);
    EXPECT_EQ(rotation_x_degrees(T(90)) * y, z);
    EXPECT_EQ(rotation_y_degrees(T(90)) * z, x);
    const vec2<T> r = rotation(half_pi<T>) * vec2<T>{1, 0};
    EXPECT_LE(length(r - vec2<T>{0, 1}), e);
    EXPECT_EQ((rotation_degrees(T(90)) * vec2<T>{1, 0}), (vec2<T>{0, 1}));
}

TYPED_TEST(RotationMatrix, elementary_rotations_have_cos_and_sin_within_target) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("rotation_x/y/z entries", "ulp");
    std::vector<T> angles = random_scalars<T>(unit_cases, -12.6L, 12.6L, 11);
    for (const T a : {T(0), T(1e-30), T(-1e-8), pi<T>, -pi<T>, two_pi<T>, T(1e8)})
        angles.push_back(a);
    for (const T a : angles) {
        const auto c = rm::cos(promote(a)), s = rm::sin(promote(a));
        const mat3<T> mx = rotation_x(a), my = rotation_y(a), mz = rotation_z(a);
        const mat2<T> m2 = rotation(a);
        const double err = gyro_test::nan_max(
            {ulp_error(mx(1, 1), c), ulp_error(mx(2, 1), s), ulp_error(mx(1, 2), -s),
             ulp_error(my(0, 0), c), ulp_error(my(0, 2), s), ulp_error(my(2, 0), -s),
             ulp_error(mz(0, 0), c), ulp_error(mz(1, 0), s), ulp_error(mz(0, 1), -s),
             ulp_error(m2(1, 0), s), ulp_error(m2(0, 0), c)});
        st.add(err, [&] { return describe(a); });
        EXPECT_EQ(mx(0, 0), T(1));
        EXPECT_EQ(my(1, 1), T(1));
        EXPECT_EQ(mz(2, 2), T(1));
    }
    st.print();
    EXPECT_TRUE(st.within(1.0)) << st.summary();
}

TYPED_TEST(RotationMatrix, elementary_rotations_agree_with_rodrigues_about_the_axes) {
    using T = TypeParam;
    const T tol = T(2) * epsilon<T>();
    for (const T a : random_scalars<T>(1000, -7, 7, 12)) {
        const mat3<T> m[3] = {rotation_x(a), rotation_y(a), rotation_z(a)};
        const mat3<T> r[3] = {rotation(vec3<T>{1, 0, 0}, a), rotation(vec3<T>{0, 2, 0}, a),
                              rotation(vec3<T>{0, 0, T(0.5)}, a)};
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < 9; ++i)
                ASSERT_LE(std::abs(m[k].e[i] - r[k].e[i]), tol) << a;
    }
}

TYPED_TEST(RotationMatrix, rotation_2d_is_the_matrix_of_the_unit_complex_number) {
    using T = TypeParam;
    for (const T a : random_scalars<T>(1000, -7, 7, 13)) {
        EXPECT_EQ(rotation(a), to_matrix(from_angle(a)));
        EXPECT_TRUE(is_rotation(rotation(a)));
    }
    EXPECT_EQ(rotation(T(0)), mat2<T>::identity());
}

// ---- degrees ---------------------------------------------------------------------------------------
TYPED_TEST(RotationMatrix, degree_rotations_are_exact_at_every_quarter_turn) {
    using T = TypeParam;
    const T c4[4] = {1, 0, -1, 0}, s4[4] = {0, 1, 0, -1};
    std::vector<long double> turns;
    for (int k = -48; k <= 48; ++k)
        turns.push_back(k);
    // Large multiples of 90° that T represents exactly.
    for (const long double k : {1e5L, -1e5L - 1, 4096.0L * 4096.0L / 8 + 3, -7e6L})
        if (static_cast<long double>(static_cast<T>(90 * k)) == 90 * k) turns.push_back(k);
    for (const long double k : turns) {
        const T d = static_cast<T>(90 * k);
        const int i = static_cast<int>(((static_cast<long long>(k) % 4) + 4) % 4);
        const T c = c4[i], s = s4[i];
        const mat3<T> ex = mat3<T>::from_rows(1, 0, 0, 0, c, -s, 0, s, c);
        const mat3<T> ey = mat3<T>::from_rows(c, 0, s, 0, 1, 0, -s, 0, c);
        const mat3<T> ez = mat3<T>::from_rows(c, -s, 0, s, c, 0, 0, 0, 1);
        ASSERT_EQ(rotation_x_degrees(d), ex) << describe(d);
        ASSERT_EQ(rotation_y_degrees(d), ey) << describe(d);
        ASSERT_EQ(rotation_z_degrees(d), ez) << describe(d);
        ASSERT_EQ(rotation_degrees(d), (mat2<T>::from_rows(c, -s, s, c))) << describe(d);
        ASSERT_EQ(rotation_degrees(vec3<T>{3, 0, 0}, d), ex) << describe(d);
        ASSERT_EQ(rotation_degrees(vec3<T>{0, -1, 0}, d), transpose(ey)) << describe(d);
        ASSERT_EQ(rotation_degrees(vec3<T>{0, 0, T(1e-3)}, d), ez) << describe(d);
        for (const T x : rotation_z_degrees(d).e)
            ASSERT_FALSE(x == T(0) && std::signbit(x)) << d;
    }
}

TYPED_TEST(RotationMatrix, degree_rotations_give_rounded_sqrt_half_at_odd_multiples_of_45) {
    using T = TypeParam;
    const T h = static_cast<T>(std::sqrt(0.5L));
    for (int k = -9; k <= 9; k += 2) {
        const mat2<T> m = rotation_degrees(T(45 * k));
        for (const T x : m.e)
            EXPECT_EQ(std::abs(x), h) << k;
        EXPECT_TRUE(is_rotation(m));
    }
}

TYPED_TEST(RotationMatrix, degree_rotations_are_correctly_rounded_where_evaluated_wider) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("cis_degrees (cos, sin)", "ulp");
    std::vector<T> ds = random_scalars<T>(unit_cases, -1080, 1080, 14);
    for (const T d : random_scalars<T>(1000, -1e6L, 1e6L, 15))
        ds.push_back(d);
    for (const T d : {T(1e-30), T(-1e-5), T(30), T(60), T(44.999f), T(89.999f), T(180.001f)})
        ds.push_back(d);
    for (const T d : ds) {
        const auto r = ref_cis_degrees(d);
        const mat2<T> m = rotation_degrees(d);
        st.add(gyro_test::nan_max(ulp_error(m(0, 0), r.re), ulp_error(m(1, 0), r.im)),
               [&] { return describe(d); });
    }
    st.print();
    EXPECT_TRUE(st.within(degrees_ulp<T>())) << st.summary(); // tolerance.hpp says why per type
}

TYPED_TEST(RotationMatrix, degree_rotations_of_nan_and_infinity_are_nan) {
    using T = TypeParam;
    for (const T d : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                      -std::numeric_limits<T>::infinity()}) {
        EXPECT_TRUE(std::isnan(rotation_degrees(d)(0, 0)));
        EXPECT_TRUE(std::isnan(rotation_x_degrees(d)(2, 1)));
        EXPECT_TRUE(std::isnan(rotation_degrees(vec3<T>{1, 2, 3}, d)(0, 1)));
    }
}

TYPED_TEST(RotationMatrix, degree_rodrigues_matches_the_radian_one) {
    using T = TypeParam;
    const auto axes = random_unit_vectors<T>(1000, 16);
    const auto ds = random_scalars<T>(1000, -720, 720, 17);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const mat3<T> a = rotation_degrees(axes[i], ds[i]);
        const mat3<T> b = rotation(axes[i], radians(ds[i]));
        for (int k = 0; k < 9; ++k)
            ASSERT_LE(std::abs(a.e[k] - b.e[k]), T(8) * epsilon<T>());
    }
}

// ---- Rodrigues -------------------------------------------------------------------------------------
TYPED_TEST(RotationMatrix, axis_angle_matrix_matches_the_reference_to_target) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto entries = make_stats<T>("rotation(axis, angle) entries");
    auto ortho = make_stats<T>("rotation(axis, angle) max|RtR-I|");
    sampler s(18);
    const auto axes = random_vectors<T>(unit_cases, 19, -3, 3); // non-unit axes
    const auto angles = random_scalars<T>(unit_cases, -12.6L, 12.6L, 20);
    std::vector<std::pair<vec3<T>, T>> cases;
    for (std::size_t i = 0; i < axes.size(); ++i)
        cases.push_back({axes[i], angles[i]});
    for (const auto& a : mixed_axes())
        for (const long double t : {3.14159265358979323846L, 3.1415L, 1e-8L, 1e-20L, 1e8L})
            cases.push_back({gyro_test::detail::vec_from_ld<T>(a.x, a.y, a.z), static_cast<T>(t)});
    for (const auto& c : cases) {
        const vec3<T> axis = c.first;
        const T angle = c.second;
        const mat3<T> m = rotation(axis, angle);
        const auto r = ref_axis_angle_matrix(promote(axis), promote(angle));
        entries.add(max_entry_error_in_eps(m, r),
                    [&] { return describe(axis) + " " + describe(angle); });
        ortho.add(in_eps<T>(orthonormality_defect(promote(m))),
                  [&] { return describe(axis) + " " + describe(angle); });
    }
    entries.print();
    ortho.print();
    EXPECT_TRUE(entries.within(2.0)) << entries.summary();
    EXPECT_TRUE(ortho.within(orthonormality_target<T>)) << ortho.summary();
}

TYPED_TEST(RotationMatrix,
           axis_angle_matrix_of_angle_zero_is_exactly_the_identity_for_any_finite_axis) {
    using T = TypeParam;
    const T big = std::numeric_limits<T>::max();
    for (const vec3<T> axis : {vec3<T>{0, 0, 0}, vec3<T>{1, 2, 3}, vec3<T>{big, big, 0},
                               vec3<T>{std::numeric_limits<T>::denorm_min(), 0, 0}}) {
        EXPECT_EQ(rotation(axis, T(0)), mat3<T>::identity());
        EXPECT_EQ(rotation(axis, T(-0.0)), mat3<T>::identity());
        EXPECT_EQ(rotation_degrees(axis, T(0)), mat3<T>::identity());
    }
    // A NaN or infinite axis is not "nothing turns": NaN, as quat::from_axis_angle gives.
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    EXPECT_TRUE(all_nan(rotation(vec3<T>{nan, 0, 0}, T(0))));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, -inf, 0}, T(0))));
    EXPECT_TRUE(all_nan(rotation_degrees(vec3<T>{0, 0, inf}, T(0))));
}

TYPED_TEST(RotationMatrix, axis_angle_matrix_of_a_zero_axis_or_nan_is_nan) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, 0, 0}, T(1))));
    EXPECT_TRUE(all_nan(rotation_degrees(vec3<T>{0, 0, 0}, T(90))));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{nan, 0, 1}, T(1))));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, 0, 1}, nan)));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, std::numeric_limits<T>::infinity(), 1}, T(1))));
}

TYPED_TEST(RotationMatrix, axis_angle_matrix_normalizes_the_axis) {
    using T = TypeParam;
    const auto axes = random_unit_vectors<T>(1000, 21);
    const auto angles = random_scalars<T>(1000, -7, 7, 22);
    const T dmin = std::numeric_limits<T>::denorm_min();
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const mat3<T> ref = rotation(axes[i], angles[i]);
        for (const T k : {T(2), T(0.5), std::ldexp(T(1), -100), std::ldexp(T(1), 100),
                          std::numeric_limits<T>::max() / T(4)}) {
            const mat3<T> m = rotation(k * axes[i], angles[i]);
            for (int j = 0; j < 9; ++j)
                ASSERT_LE(std::abs(m.e[j] - ref.e[j]), T(3) * epsilon<T>());
        }
    }
    // A denormal axis still has a direction.
    EXPECT_EQ(rotation(vec3<T>{0, 0, dmin}, T(1)), rotation(vec3<T>{0, 0, 1}, T(1)));
}

TYPED_TEST(RotationMatrix, axis_angle_matrix_agrees_with_the_quaternion_matrix) {
    using T = TypeParam;
    const auto axes = random_unit_vectors<T>(unit_cases, 23);
    const auto angles = random_scalars<T>(unit_cases, -12.6L, 12.6L, 24);
    T worst = 0;
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const mat3<T> a = rotation(axes[i], angles[i]);
        const mat3<T> b = to_matrix(quat<T>::from_axis_angle(axes[i], angles[i]));
        for (int j = 0; j < 9; ++j)
            worst = gyro_test::nan_max(worst, std::abs(a.e[j] - b.e[j]));
    }
    EXPECT_LE(worst, T(4) * epsilon<T>());
}

// ---- exponential map -----------------------------------------------------------------------------
TYPED_TEST(RotationMatrix, rotation_vector_matrix_matches_the_reference) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto entries = make_stats<T>("rotation(v) entries");
    auto skew = make_stats<T>("rotation(v) skew part, |v|<=1", "ulp");
    auto ortho = make_stats<T>("rotation(v) max|RtR-I|");
    std::vector<vec3<T>> vs = random_rotation_vectors<T>(unit_cases, 25);
    for (const auto& v : random_vectors<T>(2000, 26, -12, 0))
        vs.push_back(v);
    for (const auto& v : edge_rotation_vectors<T>())
        vs.push_back(v);
    for (const auto& v : random_rotation_vectors<T>(1000, 44, 1e4L))
        vs.push_back(v);
    for (const auto& v : vs) {
        const mat3<T> m = rotation(v);
        // Beyond 4π the rounding of ‖v‖ (ulp(‖v‖)/2, up to 4 rad at 1e8 in float) dominates any
        // method: there the reference is exp of the same direction with the norm gyro computed.
        auto pv = promote(v);
        const auto exact_norm = norm(pv);
        if (exact_norm > 4 * rm::pi<ref_t<T>>()) pv = (promote(length(v)) / exact_norm) * pv;
        const auto r = ref_rotation_vector_matrix(pv);
        entries.add(max_entry_error_in_eps(m, r), [&] { return describe(v); });
        ortho.add(in_eps<T>(orthonormality_defect(promote(m))), [&] { return describe(v); });
        if (norm(promote(v)) <= 1) skew.add(skew_ulp_error(m, r), [&] { return describe(v); });
    }
    entries.print();
    skew.print();
    ortho.print();
    EXPECT_TRUE(entries.within(entries_target<T>)) << entries.summary();
    EXPECT_TRUE(skew.within(4.0)) << skew.summary();
    EXPECT_TRUE(ortho.within(orthonormality_target<T>)) << ortho.summary();
}

TYPED_TEST(RotationMatrix, rotation_vector_matrix_of_zero_is_exactly_the_identity) {
    using T = TypeParam;
    EXPECT_EQ(rotation(vec3<T>{0, 0, 0}), mat3<T>::identity());
    EXPECT_EQ(rotation(vec3<T>{T(-0.0), 0, T(-0.0)}), mat3<T>::identity());
    const T d = std::numeric_limits<T>::denorm_min();
    const mat3<T> m = rotation(vec3<T>{d, 0, 0});
    EXPECT_EQ(m(0, 0), T(1));
    EXPECT_EQ(m(1, 1), T(1));
    EXPECT_EQ(m(2, 1), d); // the skew part keeps the denormal exactly
    EXPECT_EQ(m(1, 2), -d);
}

TYPED_TEST(RotationMatrix, rotation_vector_matrix_agrees_with_the_quaternion_exponential) {
    using T = TypeParam;
    std::vector<vec3<T>> vs = random_rotation_vectors<T>(unit_cases, 27, 12.6L);
    for (const auto& v : edge_rotation_vectors<T>())
        vs.push_back(v);
    T worst = 0;
    for (const auto& v : vs) {
        const mat3<T> a = rotation(v), b = to_matrix(quat<T>::from_rotation_vector(v));
        for (int j = 0; j < 9; ++j)
            worst = gyro_test::nan_max(worst, std::abs(a.e[j] - b.e[j]));
    }
    EXPECT_LE(worst, T(4) * epsilon<T>());
}

TYPED_TEST(RotationMatrix, rotation_vector_matrix_of_nan_or_infinity_is_nan) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    EXPECT_TRUE(all_nan(rotation(vec3<T>{nan, 0, 0})));
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, inf, 0})));
}

// ---- logarithm -------------------------------------------------------------------------------------
TYPED_TEST(RotationMatrix, matrix_log_is_within_target_of_the_exact_log) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("to_rotation_vector(m)", "ulp");
    std::vector<mat3<T>> ms = random_rotation_matrices<T>(unit_cases, 28);
    for (const auto& m : edge_rotation_matrices<T>())
        ms.push_back(m);
    for (const auto& v : edge_rotation_vectors<T>())
        ms.push_back(rotation(v));
    for (const auto& v : random_vectors<T>(2000, 29, -30, 0))
        ms.push_back(rotation(v));
    for (const auto& m : ms) {
        const vec3<T> v = to_rotation_vector(m);
        st.add(vec_ulp_error(v, ref_log(promote(m))), [&] { return describe(m); });
        ASSERT_LE(length(v), pi<T> * (1 + 2 * epsilon<T>()));
    }
    st.print();
    EXPECT_TRUE(st.within(4.0)) << st.summary();
}

TYPED_TEST(RotationMatrix, matrix_log_of_the_exponential_of_tiny_vectors_is_exact) {
    using T = TypeParam;
    // Exact while halving v (to_quat's u = v/2) is exact, i.e. above the denormal range; a denormal
    // comes back within one unit of its last place.
    const T dmin = std::numeric_limits<T>::denorm_min(), nmin = std::numeric_limits<T>::min();
    for (const auto& v : edge_rotation_vectors<T>()) {
        if (!(length(v) * length(v) <= epsilon<T>() / 16))
            continue; // beyond that the (1 − cos θ) v vᵀ term is visible in the entries
        const vec3<T> r = to_rotation_vector(rotation(v));
        const auto normal = [&](T x) { return x == T(0) || std::abs(x) >= 2 * nmin; };
        if (normal(v.x) && normal(v.y) && normal(v.z)) {
            EXPECT_EQ(r, v) << describe(v);
        } else {
            EXPECT_LE(length(r - v), dmin * T(2)) << describe(v);
        }
    }
}

TYPED_TEST(RotationMatrix, matrix_log_of_the_identity_is_exactly_zero) {
    using T = TypeParam;
    const vec3<T> v = to_rotation_vector(mat3<T>::identity());
    EXPECT_EQ(v, (vec3<T>{0, 0, 0}));
    EXPECT_FALSE(std::signbit(v.x) || std::signbit(v.y) || std::signbit(v.z));
}

TYPED_TEST(RotationMatrix, matrix_log_of_an_exact_half_turn_takes_the_canonical_axis) {
    using T = TypeParam;
    const T p = pi<T>;
    EXPECT_EQ(to_rotation_vector(mat3<T>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1)),
              (vec3<T>{p, 0, 0}));
    EXPECT_EQ(to_rotation_vector(mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, -1)),
              (vec3<T>{0, p, 0}));
    EXPECT_EQ(to_rotation_vector(mat3<T>::from_rows(-1, 0, 0, 0, -1, 0, 0, 0, 1)),
              (vec3<T>{0, 0, p}));
    // π about (1, −1, 0)/√2: the first non-zero component comes out positive.
    const vec3<T> v = to_rotation_vector(mat3<T>::from_rows(0, -1, 0, -1, 0, 0, 0, 0, -1));
    EXPECT_GT(v.x, T(0));
    EXPECT_NEAR(double(v.x), double(p / std::sqrt(T(2))), 4 * double(epsilon<T>()));
    EXPECT_NEAR(double(v.y), -double(p / std::sqrt(T(2))), 4 * double(epsilon<T>()));
}

TYPED_TEST(RotationMatrix, matrix_log_near_a_half_turn_takes_the_sign_from_the_skew_part) {
    using T = TypeParam;
    for (const auto& a : mixed_axes())
        for (const long double d : {1e-4L, 1e-8L, 1e-12L})
            for (const long double sign : {1.0L, -1.0L}) {
                // Rotation by π − d about sign·a: q = (sin(d/2), sign·cos(d/2)·a).
                const long double c = std::cos(d / 2), s = std::sin(d / 2);
                const mat3<T> m = matrix_of<T>(s, sign * c * a.x, sign * c * a.y, sign * c * a.z);
                const vec3<T> v = to_rotation_vector(m);
                const long double along = static_cast<long double>(v.x) * a.x +
                                          static_cast<long double>(v.y) * a.y +
                                          static_cast<long double>(v.z) * a.z;
                // The skew part is 2 sin(d)·a: resolvable in T only when d is well above ε (in
                // float 1e-8 is below the rounding of the entries, and the binary matrix itself
                // decides: then only the comparison with the exact logarithm applies).
                if (d > 64 * static_cast<long double>(epsilon<T>())) {
                    EXPECT_GT(sign * along, 3.0L) << describe(m);
                }
                if constexpr (have_reference<T>) {
                    EXPECT_LE(vec_ulp_error(v, ref_log(promote(m))), 4.0) << describe(m);
                }
            }
}

TYPED_TEST(RotationMatrix, matrix_log_of_nan_is_nan) {
    using T = TypeParam;
    for (int i = 0; i < 9; ++i) {
        mat3<T> m = rotation(vec3<T>{1, 2, 3}, T(0.5));
        m.e[i] = std::numeric_limits<T>::quiet_NaN();
        EXPECT_TRUE(all_nan(to_rotation_vector(m))) << i;
    }
    EXPECT_TRUE(all_nan(to_rotation_vector(nan_matrix<T>())));
#if defined(NDEBUG) || defined(GYRO_DISABLE_ASSERTS)
    // ±∞ is not a rotation matrix: with assertions on, to_quat's precondition check (det m > 0)
    // stops there; without them the answer is NaN too.
    for (const T inf : {std::numeric_limits<T>::infinity(), -std::numeric_limits<T>::infinity()})
        for (int i = 0; i < 9; ++i) {
            mat3<T> m = rotation(vec3<T>{1, 2, 3}, T(0.5));
            m.e[i] = inf;
            EXPECT_TRUE(all_nan(to_rotation_vector(m))) << i;
        }
#endif
}

// ---- is_rotation ----------------------------------------------------------------------------------
TYPED_TEST(RotationMatrix, is_rotation_accepts_every_conversion_output) {
    using T = TypeParam;
    for (const auto& m : random_rotation_matrices<T>(1000, 30))
        EXPECT_TRUE(is_rotation(m));
    for (const auto& q : edge_unit_quats<T>())
        EXPECT_TRUE(is_rotation(to_matrix(q)));
    for (const auto& v : random_rotation_vectors<T>(1000, 31, 20))
        EXPECT_TRUE(is_rotation(rotation(v)));
    EXPECT_TRUE(is_rotation(mat3<T>::identity(), T(0)));
    EXPECT_TRUE(is_rotation(rotation_z_degrees(T(90)), T(0)));
}

TYPED_TEST(RotationMatrix, is_rotation_rejects_scaled_reflected_singular_and_nan_matrices) {
    using T = TypeParam;
    const mat3<T> r = rotation(vec3<T>{1, 2, 3}, T(1));
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    EXPECT_FALSE(is_rotation((T(1) + T(1e-3)) * r));
    EXPECT_FALSE(is_rotation((T(1) + T(256) * epsilon<T>()) * r));
    EXPECT_TRUE(is_rotation((T(1) + T(8) * epsilon<T>()) * r));
    EXPECT_FALSE(is_rotation(T(-1) * r)); // det −1
    EXPECT_FALSE(is_rotation(mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1)));
    EXPECT_FALSE(is_rotation(mat3<T>::zero()));
    EXPECT_FALSE(is_rotation(mat3<T>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, 0)));
    EXPECT_FALSE(is_rotation(nan_matrix<T>()));
    mat3<T> m = r;
    m(2, 0) = nan;
    EXPECT_FALSE(is_rotation(m, inf));
    m(2, 0) = inf;
    EXPECT_FALSE(is_rotation(m));
    // The tolerance is a parameter.
    EXPECT_TRUE(is_rotation((T(1) + T(1e-3)) * r, T(3e-3)));
    // 2-D
    EXPECT_TRUE(is_rotation(rotation(T(2))));
    EXPECT_FALSE(is_rotation(mat2<T>::from_rows(1, 0, 0, -1)));
    EXPECT_FALSE(is_rotation(T(2) * rotation(T(2))));
}

// ---- nearest_rotation ----------------------------------------------------------------------------
TYPED_TEST(RotationMatrix, nearest_rotation_returns_exact_rotations_unchanged) {
    using T = TypeParam;
    EXPECT_EQ(nearest_rotation(mat3<T>::identity()), mat3<T>::identity());
    // All 24 rotations of the cube (as the 64 products of quarter turns about x, y and z).
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
            for (int c = 0; c < 4; ++c) {
                const mat3<T> m = rotation_x_degrees(T(90 * a)) * rotation_y_degrees(T(90 * b)) *
                                  rotation_z_degrees(T(90 * c));
                EXPECT_EQ(nearest_rotation(m), m) << a << b << c;
            }
}

TYPED_TEST(RotationMatrix, nearest_rotation_of_a_rotation_is_within_target_of_the_polar_factor) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("nearest_rotation(rotation) entries");
    auto ortho = make_stats<T>("nearest_rotation(rotation) max|RtR-I|");
    std::vector<mat3<T>> ms = random_rotation_matrices<T>(unit_cases, 32);
    for (const auto& m : edge_rotation_matrices<T>())
        ms.push_back(m);
    for (const auto& m : ms) {
        const mat3<T> n = nearest_rotation(m);
        st.add(max_entry_error_in_eps(n, ref_nearest_rotation(promote(m))),
               [&] { return describe(m); });
        ortho.add(in_eps<T>(orthonormality_defect(promote(n))), [&] { return describe(m); });
    }
    st.print();
    ortho.print();
    EXPECT_TRUE(st.within(2.0)) << st.summary();
    EXPECT_TRUE(ortho.within(orthonormality_target<T>)) << ortho.summary();
}

TYPED_TEST(RotationMatrix, nearest_rotation_repairs_drift_to_a_few_eps) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    sampler s(33);
    const auto rs = random_rotation_matrices<T>(500, 34);
    for (const long double delta : {1e-12L, 1e-9L, 1e-6L, 1e-4L, 1e-2L, 0.1L, 0.5L}) {
        if (delta < 4 * static_cast<long double>(epsilon<T>())) continue;
        auto st =
            make_stats<T>("nearest_rotation(R(I+dN)) d=" + describe(static_cast<double>(delta)));
        auto ortho = make_stats<T>("nearest_rotation(R(I+dN)) max|RtR-I| d=" +
                                   describe(static_cast<double>(delta)));
        for (const auto& r : rs) {
            const mat3<T> m = perturbed(r, delta, s);
            bool ok = false;
            const auto ref = ref_nearest_rotation(promote(m), &ok);
            if (!ok) continue; // a perturbation of 0.5 can flip the determinant
            const mat3<T> n = nearest_rotation(m);
            st.add(max_entry_error_in_eps(n, ref), [&] { return describe(m); });
            ortho.add(in_eps<T>(orthonormality_defect(promote(n))), [&] { return describe(m); });
        }
        st.print();
        ortho.print();
        EXPECT_TRUE(st.within(4.0)) << st.summary();
        EXPECT_TRUE(ortho.within(orthonormality_target<T>)) << ortho.summary();
    }
}

TYPED_TEST(RotationMatrix, nearest_rotation_of_general_matrices_is_accurate_to_kappa_eps) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    sampler s(35);
    for (const long double kappa : {2.0L, 10.0L, 1e3L, 1e6L}) {
        if (kappa * static_cast<long double>(epsilon<T>()) > 1e-3L) continue;
        auto st = make_stats<T>("nearest_rotation(R H) entries / kappa, kappa=" +
                                describe(static_cast<double>(kappa)));
        auto ortho = make_stats<T>("nearest_rotation(R H) max|RtR-I|, kappa=" +
                                   describe(static_cast<double>(kappa)));
        for (int i = 0; i < 500; ++i) {
            const mat3<T> m = general_matrix<T>(kappa, s);
            const mat3<T> n = nearest_rotation(m);
            st.add(max_entry_error_in_eps(n, ref_nearest_rotation(promote(m))) /
                       static_cast<double>(kappa),
                   [&] { return describe(m); });
            ortho.add(in_eps<T>(orthonormality_defect(promote(n))), [&] { return describe(m); });
        }
        st.print();
        ortho.print();
        EXPECT_TRUE(st.within(4.0)) << st.summary();
        EXPECT_TRUE(ortho.within(orthonormality_target<T>)) << ortho.summary();
    }
}

TYPED_TEST(RotationMatrix, nearest_rotation_does_not_depend_on_the_scale) {
    using T = TypeParam;
    const T top = std::numeric_limits<T>::max() / T(8);
    for (const auto& r : random_rotation_matrices<T>(200, 36)) {
        const mat3<T> n = nearest_rotation(r);
        for (const T k : {T(2), T(0.5), T(1e-30), T(1e30), top, std::numeric_limits<T>::min()}) {
            const mat3<T> m = nearest_rotation(k * r);
            for (int j = 0; j < 9; ++j)
                ASSERT_LE(std::abs(m.e[j] - n.e[j]), T(3) * epsilon<T>()) << k;
        }
    }
}

TYPED_TEST(RotationMatrix, nearest_rotation_of_a_reflection_is_nan) {
    using T = TypeParam;
    sampler s(37);
    std::vector<mat3<T>> ms = {mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1),
                               T(-1) * mat3<T>::identity()};
    for (const auto& r : random_rotation_matrices<T>(100, 38)) {
        ms.push_back(T(-1) * r);
        ms.push_back(r * mat3<T>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, -1));
        ms.push_back(T(-1) * perturbed(r, 1e-3L, s));
    }
    for (const auto& m : ms) {
        EXPECT_TRUE(all_nan(nearest_rotation(m))) << describe(m);
        EXPECT_FALSE(try_nearest_rotation(m).has_value());
    }
}

TYPED_TEST(RotationMatrix, nearest_rotation_of_a_singular_matrix_is_nan) {
    using T = TypeParam;
    const std::vector<mat3<T>> ms = {mat3<T>::zero(), mat3<T>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, 0),
                                     mat3<T>::from_rows(1, 2, 3, 2, 4, 6, 0, 0, 1),
                                     mat3<T>::from_rows(1, 1, 1, 1, 1, 1, 1, 1, 1),
                                     mat3<T>::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 0)};
    for (const auto& m : ms) {
        EXPECT_TRUE(all_nan(nearest_rotation(m))) << describe(m);
        EXPECT_FALSE(try_nearest_rotation(m).has_value());
    }
}

TYPED_TEST(RotationMatrix, nearest_rotation_of_nan_or_infinity_is_nan) {
    using T = TypeParam;
    for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                        -std::numeric_limits<T>::infinity()})
        for (int i = 0; i < 9; ++i) {
            mat3<T> m = rotation(vec3<T>{1, 2, 3}, T(0.5));
            m.e[i] = bad;
            EXPECT_TRUE(all_nan(nearest_rotation(m)));
            EXPECT_FALSE(try_nearest_rotation(m).has_value());
        }
}

TYPED_TEST(RotationMatrix, try_nearest_rotation_gives_the_same_matrix_where_it_exists) {
    using T = TypeParam;
    sampler s(39);
    for (const auto& r : random_rotation_matrices<T>(500, 40)) {
        const mat3<T> m = perturbed(r, 1e-2L, s);
        const std::optional<mat3<T>> t = try_nearest_rotation(m);
        ASSERT_TRUE(t.has_value());
        EXPECT_EQ(*t, nearest_rotation(m));
        EXPECT_TRUE(is_rotation(*t, T(8) * epsilon<T>()));
    }
}

// ---- to_quat of matrices that are only nearly orthonormal -----------------------------------------
// quat.hpp's to_quat(m) applies Shepperd's method to the raw matrix. For a rotation that drifted by
// δ its answer is off by about δ (not more: the branch chosen by the largest diagonal combination
// keeps the quotients well conditioned), so drift from rounding is harmless; for strongly
// non-orthogonal input it can be off by tens of degrees (scipy once returned 22.6°). The fix is
// to_quat(nearest_rotation(m)), accurate to a few ε at every δ.
TYPED_TEST(RotationMatrix, to_quat_of_a_drifted_matrix_is_off_by_at_most_the_drift) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    sampler s(41);
    const auto rs = random_rotation_matrices<T>(500, 42);
    for (const long double delta : {1e-9L, 1e-6L, 1e-4L, 1e-2L, 0.1L}) {
        if (delta < 4 * static_cast<long double>(epsilon<T>())) continue;
        auto raw = make_stats<T>("to_quat(drifted m) rotation error / |m - U|_F, d=" +
                                     describe(static_cast<double>(delta)),
                                 "rad");
        auto fixed = make_stats<T>("to_quat(nearest_rotation(drifted m)) d=" +
                                   describe(static_cast<double>(delta)));
        for (const auto& r : rs) {
            const mat3<T> m = perturbed(r, delta, s);
            const auto pm = promote(m);
            const auto u = ref_nearest_rotation(pm);
            const auto ref = shepperd(u);
            raw.add(static_cast<double>(rotation_distance(to_quat(m), ref) /
                                        ref_distance_to_rotation(pm, u)),
                    [&] { return describe(m); });
            fixed.add(in_eps<T>(rotation_distance(to_quat(nearest_rotation(m)), ref)),
                      [&] { return describe(m); });
        }
        raw.print();
        fixed.print();
        EXPECT_TRUE(raw.within(2.0)) << raw.summary();
        EXPECT_TRUE(fixed.within(4.0)) << fixed.summary();
    }
}

TYPED_TEST(RotationMatrix, to_quat_of_a_strongly_non_orthogonal_matrix_needs_nearest_rotation) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    sampler s(43);
    auto raw = make_stats<T>("to_quat(R H), kappa=3: rotation error (degrees)", "deg");
    auto fixed = make_stats<T>("to_quat(nearest_rotation(R H)), kappa=3");
    for (int i = 0; i < 500; ++i) {
        const mat3<T> m = general_matrix<T>(3, s);
        const auto ref = ref_quat_of_matrix(promote(m));
        raw.add(static_cast<double>(rotation_distance(to_quat(m), ref)) * 57.29577951308232,
                [&] { return describe(m); });
        fixed.add(in_eps<T>(rotation_distance(to_quat(nearest_rotation(m)), ref)),
                  [&] { return describe(m); });
    }
    raw.print();
    fixed.print();
    EXPECT_GT(raw.max(), 5.0); // Shepperd on raw input: degrees off — the documented trap
    EXPECT_TRUE(fixed.within(4.0)) << fixed.summary();
}

} // namespace
