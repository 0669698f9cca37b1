// Tests of gyro/axis_angle.hpp (axis_angle<T> and its conversions) and of the rotation-vector maps
// of quat.hpp (quat::from_rotation_vector, to_rotation_vector(q)) that axis_angle.hpp documents as
// the Lie-algebra view. Accuracy against the reference precision of support/reference.hpp on the
// same binary inputs; targets from docs/targets.md (exp/log ≤ 4 ulp relative, matrix → quaternion and
// back ≤ 3ε/4ε).
#include <gyro/axis_angle.hpp>

#include "support/conversions_reference.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

using namespace gyro;
using namespace gyro_test;

template <class T> class AxisAngle : public ::testing::Test {};
template <class T> class RotationVector : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(AxisAngle, Scalars, );
TYPED_TEST_SUITE(RotationVector, Scalars, );

constexpr std::size_t unit_cases = 10000;

/// The canonical reference quaternion of a rotation by `angle` about axis/‖axis‖.
template <class R> rquat<R> ref_axis_angle_quat(rvec3<R> axis, R angle) {
    const R s = rm::sin(angle / 2) / norm(axis);
    return canonical(rquat<R>{rm::cos(angle / 2), s * axis.x, s * axis.y, s * axis.z});
}
/// The largest component error of a quaternion, in ε.
template <class T, class R> double component_error(quat<T> q, rquat<R> r) {
    const R d[4] = {promote(q.w) - r.w, promote(q.x) - r.x, promote(q.y) - r.y, promote(q.z) - r.z};
    R worst = 0;
    for (const R x : d)
        worst = rm::max_of(worst, rm::abs(x));
    return in_eps<T>(worst);
}
template <class T> vec3<T> rotation_vector_of(const axis_angle<T>& a) { return a.angle * a.axis; }
template <class T> bool is_nan(const axis_angle<T>& a) {
    return std::isnan(a.angle) && all_nan(a.axis);
}
template <class T> bool same_bits(const axis_angle<T>& a, const axis_angle<T>& b) {
    return a.axis == b.axis && a.angle == b.angle;
}

/// Random unit quaternions (both signs of w) and the hard cases of docs/targets.md.
template <class T> std::vector<quat<T>> test_quats(std::size_t n, std::uint64_t seed) {
    std::vector<quat<T>> qs = random_unit_quats<T>(n, seed);
    for (const auto& q : edge_unit_quats<T>())
        qs.push_back(q);
    return qs;
}

// ---- axis_angle<T> -------------------------------------------------------------------------------
TYPED_TEST(AxisAngle, default_value_is_the_identity_about_x) {
    using T = TypeParam;
    const axis_angle<T> a{};
    EXPECT_EQ(a.axis, (vec3<T>{1, 0, 0}));
    EXPECT_EQ(a.angle, T(0));
    EXPECT_EQ(to_quat(a), quat<T>::identity());
    EXPECT_EQ(to_matrix(a), mat3<T>::identity());
    const axis_angle<T> b{{0, 0, 1}, T(0.5)}; // an aggregate: axis, then angle
    EXPECT_EQ(b.axis.z, T(1));
    EXPECT_EQ(b.angle, T(0.5));
}

// ---- to_quat(axis_angle) ---------------------------------------------------------------------------
TYPED_TEST(AxisAngle, to_quat_is_canonical_and_within_target_per_component) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("to_quat(axis_angle) components");
    const auto axes = random_vectors<T>(unit_cases, 101, -3, 3);
    const auto angles = random_scalars<T>(unit_cases, -12.6L, 12.6L, 102);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const axis_angle<T> a{axes[i], angles[i]};
        const quat<T> q = to_quat(a);
        ASSERT_GE(q.w, T(0));
        st.add(component_error(q, ref_axis_angle_quat(promote(a.axis), promote(a.angle))),
               [&] { return describe(a.axis) + " " + describe(a.angle); });
    }
    st.print();
    EXPECT_TRUE(st.within(1.5)) << st.summary();
}

// from_axis_angle takes ‖axis‖² within 8ε of 1 without a square root (1/‖axis‖ = 1 − d/2): axes
// scaled by 1 + jε/4 put ‖axis‖² on both sides of that switch, and both paths keep the bound.
TYPED_TEST(AxisAngle, from_axis_angle_of_nearly_unit_axes_is_within_target_on_both_paths) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("from_axis_angle(nearly unit axis) components");
    const auto axes = random_unit_vectors<T>(200, 111);
    const auto angles = random_scalars<T>(200, -12.6L, 12.6L, 112);
    for (std::size_t i = 0; i < axes.size(); ++i)
        for (int j = -48; j <= 48; ++j) {
            const T k = T(1) + T(j) * (epsilon<T>() / T(4));
            const vec3<T> a = k * axes[i];
            // (canonical: the reference takes w ≥ 0; from_axis_angle keeps cos(θ/2)'s sign)
            const quat<T> q = gyro::detail::canonical(quat<T>::from_axis_angle(a, angles[i]));
            st.add(component_error(q, ref_axis_angle_quat(promote(a), promote(angles[i]))),
                   [&] { return describe(a) + " " + describe(angles[i]); });
        }
    st.print();
    EXPECT_TRUE(st.within(1.5)) << st.summary();
}

TYPED_TEST(AxisAngle, to_quat_is_from_axis_angle_up_to_the_sign) {
    using T = TypeParam;
    const auto axes = random_unit_vectors<T>(1000, 103);
    const auto angles = random_scalars<T>(1000, -12.6L, 12.6L, 104);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const quat<T> a = to_quat(axis_angle<T>{axes[i], angles[i]});
        const quat<T> b = quat<T>::from_axis_angle(axes[i], angles[i]);
        EXPECT_TRUE(a == b || a == -b);
        EXPECT_EQ(a, gyro::detail::canonical(b));
    }
    // Beyond π the named constructor keeps w < 0; the conversion flips to w ≥ 0.
    const vec3<T> z{0, 0, 1};
    EXPECT_LT(quat<T>::from_axis_angle(z, T(4)).w, T(0));
    EXPECT_GT(to_quat(axis_angle<T>{z, T(4)}).w, T(0));
}

TYPED_TEST(AxisAngle, to_quat_of_angle_zero_is_exactly_the_identity_for_any_finite_axis) {
    using T = TypeParam;
    for (const vec3<T> axis : {vec3<T>{0, 0, 0}, vec3<T>{1, 2, 3}, vec3<T>{T(-0.0), 0, 0},
                               vec3<T>{std::numeric_limits<T>::max(), 0, 0}}) {
        EXPECT_EQ(to_quat(axis_angle<T>{axis, T(0)}), quat<T>::identity());
        EXPECT_EQ(to_quat(axis_angle<T>{axis, T(-0.0)}), quat<T>::identity());
        EXPECT_EQ(to_matrix(axis_angle<T>{axis, T(0)}), mat3<T>::identity());
    }
    const T inf = std::numeric_limits<T>::infinity();
    EXPECT_TRUE(all_nan(to_quat(axis_angle<T>{{inf, 0, 0}, T(0)})));
    EXPECT_TRUE(all_nan(to_matrix(axis_angle<T>{{0, inf, 0}, T(0)})));
}

TYPED_TEST(AxisAngle, to_quat_of_a_zero_axis_with_a_nonzero_angle_is_nan) {
    using T = TypeParam;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    EXPECT_TRUE(all_nan(to_quat(axis_angle<T>{{0, 0, 0}, T(1)})));
    EXPECT_TRUE(all_nan(to_quat(axis_angle<T>{{0, 0, 0}, T(-3)})));
    EXPECT_TRUE(all_nan(to_matrix(axis_angle<T>{{0, 0, 0}, T(1)})));
    EXPECT_TRUE(all_nan(to_quat(axis_angle<T>{{nan, nan, nan}, T(1)})));
    EXPECT_TRUE(all_nan(to_quat(axis_angle<T>{{0, 0, 1}, nan}).vec()));
}

TYPED_TEST(AxisAngle, to_quat_normalizes_the_axis) {
    using T = TypeParam;
    const auto axes = random_unit_vectors<T>(1000, 105);
    const auto angles = random_scalars<T>(1000, -7, 7, 106);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const quat<T> ref = to_quat(axis_angle<T>{axes[i], angles[i]});
        for (const T k : {T(2), T(0.5), std::ldexp(T(1), -100), std::ldexp(T(1), 100),
                          std::numeric_limits<T>::max() / T(4)}) {
            const quat<T> q = to_quat(axis_angle<T>{k * axes[i], angles[i]});
            EXPECT_LE(angle(q, ref), T(4) * epsilon<T>());
        }
    }
}

TYPED_TEST(AxisAngle, to_matrix_is_the_rodrigues_matrix) {
    using T = TypeParam;
    const auto axes = random_vectors<T>(1000, 107, -2, 2);
    const auto angles = random_scalars<T>(1000, -12.6L, 12.6L, 108);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const axis_angle<T> a{axes[i], angles[i]};
        EXPECT_EQ(to_matrix(a), rotation(a.axis, a.angle));
        EXPECT_TRUE(is_rotation(to_matrix(a), T(4) * epsilon<T>()));
    }
}

// ---- to_axis_angle(quat) ---------------------------------------------------------------------------
TYPED_TEST(AxisAngle, to_axis_angle_of_a_quaternion_is_canonical_and_within_target) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto vec = make_stats<T>("to_axis_angle(q) as axis*angle", "ulp");
    auto ang = make_stats<T>("to_axis_angle(q) angle", "ulp");
    auto ax = make_stats<T>("to_axis_angle(q) axis");
    for (const auto& q : test_quats<T>(unit_cases, 109)) {
        const axis_angle<T> a = to_axis_angle(q);
        const auto rv = to_rotation_vector(promote(q)); // canonical, angle in [0, π]
        const auto ra = norm(rv);
        ASSERT_GE(a.angle, T(0));
        ASSERT_LE(a.angle, pi<T>);
        vec.add(vec_ulp_error(rotation_vector_of(a), rv), [&] { return describe(q); });
        ang.add(ulp_error(a.angle, ra), [&] { return describe(q); });
        if (ra > 0)
            ax.add(in_eps<T>(norm(promote(a.axis) - (1 / ra) * rv)), [&] { return describe(q); });
        ASSERT_LE(std::abs(length(a.axis) - T(1)), T(2) * epsilon<T>());
    }
    vec.print();
    ang.print();
    ax.print();
    EXPECT_TRUE(vec.within(4.0)) << vec.summary();
    EXPECT_TRUE(ang.within(3.0)) << ang.summary();
    EXPECT_TRUE(ax.within(2.0)) << ax.summary();
}

TYPED_TEST(AxisAngle, to_axis_angle_gives_the_same_answer_for_q_and_minus_q) {
    using T = TypeParam;
    for (const auto& q : test_quats<T>(2000, 110))
        EXPECT_TRUE(same_bits(to_axis_angle(q), to_axis_angle(-q))) << describe(q);
    // w = +0 and −0 (exact half turns) included.
    const quat<T> h = quat<T>::from_wxyz(T(-0.0), T(0.6L), T(-0.8L), T(0));
    EXPECT_TRUE(same_bits(to_axis_angle(h), to_axis_angle(-h)));
    EXPECT_LE(length(to_axis_angle(h).axis - vec3<T>{T(0.6L), T(-0.8L), T(0)}), 2 * epsilon<T>());
    EXPECT_EQ(to_axis_angle(h).angle, pi<T>);
    const quat<T> y = quat<T>::from_wxyz(T(-0.0), T(0), T(-1), T(0)); // π about −ŷ ≡ π about +ŷ
    EXPECT_EQ(to_axis_angle(y).axis, (vec3<T>{0, 1, 0}));
    EXPECT_EQ(to_axis_angle(-y).axis, (vec3<T>{0, 1, 0}));
}

TYPED_TEST(AxisAngle, to_axis_angle_of_the_identity_is_angle_zero_about_x) {
    using T = TypeParam;
    for (const quat<T> q :
         {quat<T>::identity(), -quat<T>::identity(), quat<T>::from_wxyz(T(2), 0, 0, 0),
          quat<T>::from_wxyz(std::numeric_limits<T>::denorm_min(), 0, 0, 0),
          quat<T>::from_wxyz(T(1), T(-0.0), T(-0.0), T(0))}) {
        const axis_angle<T> a = to_axis_angle(q);
        EXPECT_EQ(a.axis, (vec3<T>{1, 0, 0})) << describe(q);
        EXPECT_EQ(a.angle, T(0)) << describe(q);
        EXPECT_FALSE(std::signbit(a.angle));
    }
    EXPECT_TRUE(same_bits(to_axis_angle(mat3<T>::identity()), axis_angle<T>{}));
}

TYPED_TEST(AxisAngle, to_axis_angle_of_a_nonunit_quaternion_is_that_of_the_normalized_one) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    // Norms 2, 1e±30, the huge and tiny scales of T, max/4 and denormal: the answer for the
    // quaternion as given (no normalization is needed: atan2 and u/‖u‖ do not care about scale).
    auto st = make_stats<T>("to_axis_angle(non-unit q) as axis*angle", "ulp");
    for (const auto& q : edge_nonunit_quats<T>()) {
        const axis_angle<T> a = to_axis_angle(q);
        // normalized first in R: the reference's own arithmetic would underflow for denormal q.
        st.add(vec_ulp_error(rotation_vector_of(a), to_rotation_vector(normalized(promote(q)))),
               [&] { return describe(q); });
    }
    st.print();
    EXPECT_TRUE(st.within(4.0)) << st.summary();
}

TYPED_TEST(AxisAngle, to_axis_angle_of_zero_nan_or_infinity_is_nan) {
    using T = TypeParam;
    EXPECT_TRUE(is_nan(to_axis_angle(quat<T>::from_wxyz(0, 0, 0, 0))));
    EXPECT_TRUE(is_nan(to_axis_angle(quat<T>::from_wxyz(T(-0.0), 0, T(-0.0), 0))));
    for (const auto& q : nonfinite_quats<T>())
        EXPECT_TRUE(is_nan(to_axis_angle(q))) << describe(q);
}

// ---- to_axis_angle(matrix) ---------------------------------------------------------------------------
TYPED_TEST(AxisAngle, to_axis_angle_of_a_matrix_is_within_target_of_the_exact_log) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("to_axis_angle(m) as axis*angle", "ulp");
    std::vector<mat3<T>> ms = random_rotation_matrices<T>(unit_cases, 111);
    for (const auto& m : edge_rotation_matrices<T>())
        ms.push_back(m);
    for (const auto& m : ms) {
        const axis_angle<T> a = to_axis_angle(m);
        ASSERT_GE(a.angle, T(0));
        ASSERT_LE(a.angle, pi<T>);
        st.add(vec_ulp_error(rotation_vector_of(a), ref_log(promote(m))),
               [&] { return describe(m); });
    }
    st.print();
    EXPECT_TRUE(st.within(4.0)) << st.summary();
}

TYPED_TEST(AxisAngle,
           to_axis_angle_of_a_matrix_near_a_half_turn_takes_the_sign_from_the_skew_part) {
    using T = TypeParam;
    for (const auto& a : mixed_axes())
        for (const long double d : {1e-4L, 1e-8L, 1e-12L}) {
            if (!(d > 64 * static_cast<long double>(epsilon<T>())))
                continue; // the skew part 2 sin(d)·a is below the rounding of the entries
            for (const long double sign : {1.0L, -1.0L}) {
                const long double c = std::cos(d / 2), s = std::sin(d / 2);
                const mat3<T> m = matrix_of<T>(s, sign * c * a.x, sign * c * a.y, sign * c * a.z);
                const axis_angle<T> r = to_axis_angle(m);
                const long double along = static_cast<long double>(r.axis.x) * a.x +
                                          static_cast<long double>(r.axis.y) * a.y +
                                          static_cast<long double>(r.axis.z) * a.z;
                EXPECT_GT(sign * along, 0.999L) << describe(m);
                EXPECT_NEAR(static_cast<double>(r.angle),
                            static_cast<double>(3.14159265358979323846L - d),
                            8 * static_cast<double>(epsilon<T>()));
            }
        }
    // An exact half turn: the axis whose first non-zero component is positive.
    const axis_angle<T> h = to_axis_angle(mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, -1));
    EXPECT_EQ(h.axis, (vec3<T>{0, 1, 0}));
    EXPECT_EQ(h.angle, pi<T>);
}

TYPED_TEST(AxisAngle, to_axis_angle_of_a_nan_matrix_is_nan) {
    using T = TypeParam;
    mat3<T> m = rotation_y(T(0.3));
    m(0, 2) = std::numeric_limits<T>::quiet_NaN();
    EXPECT_TRUE(is_nan(to_axis_angle(m)));
}

// ---- round trips -------------------------------------------------------------------------------------
TYPED_TEST(AxisAngle, quaternion_to_axis_angle_and_back_is_within_target) {
    using T = TypeParam;
    auto st = make_stats<T>("q -> axis_angle -> q (rotation distance)");
    for (const auto& q : test_quats<T>(unit_cases, 112)) {
        const quat<T> r = to_quat(to_axis_angle(q));
        EXPECT_GE(r.w, T(0));
        st.add(static_cast<double>(angle(q, r) / epsilon<T>()), [&] { return describe(q); });
    }
    st.print();
    EXPECT_TRUE(st.within(4.0)) << st.summary();
    EXPECT_EQ(to_quat(to_axis_angle(quat<T>::identity())), quat<T>::identity());
}

TYPED_TEST(AxisAngle, matrix_to_axis_angle_and_back_is_within_target) {
    using T = TypeParam;
    auto st = make_stats<T>("m -> axis_angle -> m (entries)");
    std::vector<mat3<T>> ms = random_rotation_matrices<T>(unit_cases, 113);
    for (const auto& m : edge_rotation_matrices<T>())
        ms.push_back(m);
    for (const auto& m : ms) {
        const mat3<T> r = to_matrix(to_axis_angle(m));
        T worst = 0;
        for (int i = 0; i < 9; ++i)
            worst = gyro_test::nan_max(worst, std::abs(r.e[i] - m.e[i]));
        st.add(static_cast<double>(worst / epsilon<T>()), [&] { return describe(m); });
    }
    st.print();
    EXPECT_TRUE(st.within(4.0)) << st.summary();
    EXPECT_EQ(to_matrix(to_axis_angle(mat3<T>::identity())), mat3<T>::identity());
}

// ---- rotation vectors: quat::from_rotation_vector and to_rotation_vector(q) ----------------------------
/// Rotation vectors with ‖v‖ ≤ π (random, tiny, and the edge cases along coordinate axes or of
/// norm ≤ π): where exp is well conditioned and log(exp(v)) = v.
template <class T> std::vector<vec3<T>> principal_rotation_vectors(std::uint64_t seed) {
    std::vector<vec3<T>> vs = random_rotation_vectors<T>(unit_cases, seed);
    for (const auto& v : random_vectors<T>(3000, seed + 1, -300, 0))
        vs.push_back(v);
    for (const auto& v : edge_rotation_vectors<T>())
        if (length(v) <= pi<T>) vs.push_back(v);
    return vs;
}

TYPED_TEST(RotationVector, exp_is_within_target_for_norms_from_denormal_to_pi) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto vecp = make_stats<T>("from_rotation_vector vector part", "ulp");
    auto w = make_stats<T>("from_rotation_vector w");
    for (const auto& v : principal_rotation_vectors<T>(114)) {
        const quat<T> q = quat<T>::from_rotation_vector(v);
        const auto r = from_rotation_vector(promote(v));
        vecp.add(vec_ulp_error(q.vec(), vec_part(r)), [&] { return describe(v); });
        w.add(in_eps<T>(rm::abs(promote(q.w) - r.w)), [&] { return describe(v); });
    }
    vecp.print();
    w.print();
    EXPECT_TRUE(vecp.within(4.0)) << vecp.summary();
    EXPECT_TRUE(w.within(1.5)) << w.summary();
}

TYPED_TEST(RotationVector, exp_of_zero_is_exactly_the_identity) {
    using T = TypeParam;
    EXPECT_EQ(quat<T>::from_rotation_vector({0, 0, 0}), quat<T>::identity());
    EXPECT_EQ(quat<T>::from_rotation_vector({T(-0.0), T(-0.0), 0}), quat<T>::identity());
}

TYPED_TEST(RotationVector, exp_wraps_round_at_2pi_4pi_and_1e8) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("from_rotation_vector, |v| = 2pi, 4pi, 1e8 (rotation distance)");
    for (const auto& v : edge_rotation_vectors<T>()) {
        if (!(length(v) > pi<T>)) continue;
        // The reference takes the norm gyro computed (its rounding, up to ulp(1e8)/2, is not an
        // error of the method) and the exact direction.
        const auto pv = promote(v);
        const auto r = from_rotation_vector((promote(length(v)) / norm(pv)) * pv);
        st.add(in_eps<T>(rotation_distance(quat<T>::from_rotation_vector(v), r)),
               [&] { return describe(v); });
    }
    st.print();
    EXPECT_TRUE(st.within(4.0)) << st.summary();
    // Along a coordinate axis the norm is exact: 2π and 4π give the identity to within ε.
    for (const T t : {two_pi<T>, T(2) * two_pi<T>})
        EXPECT_LE(angle(quat<T>::from_rotation_vector({0, t, 0})), T(8) * epsilon<T>());
}

TYPED_TEST(RotationVector, log_is_within_target_and_canonical) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("to_rotation_vector(q)", "ulp");
    for (const auto& q : test_quats<T>(unit_cases, 115)) {
        const vec3<T> v = to_rotation_vector(q);
        ASSERT_LE(length(v), pi<T> * (1 + 2 * epsilon<T>()));
        EXPECT_EQ(v, to_rotation_vector(-q)) << describe(q);
        st.add(vec_ulp_error(v, to_rotation_vector(promote(q))), [&] { return describe(q); });
    }
    st.print();
    EXPECT_TRUE(st.within(4.0)) << st.summary();
    EXPECT_EQ(to_rotation_vector(quat<T>::identity()), (vec3<T>{0, 0, 0}));
    EXPECT_EQ(to_rotation_vector(-quat<T>::identity()), (vec3<T>{0, 0, 0}));
}

TYPED_TEST(RotationVector, log_of_exp_gives_back_every_vector_of_norm_at_most_pi) {
    using T = TypeParam;
    auto st = make_stats<T>("to_rotation_vector(from_rotation_vector(v)) - v", "ulp");
    for (const auto& v : principal_rotation_vectors<T>(116)) {
        // At exactly ‖v‖ = π the two half turns ±v are the same rotation: compare up to sign.
        const vec3<T> r = to_rotation_vector(quat<T>::from_rotation_vector(v));
        const vec3<T> s = dot(r, v) < T(0) ? -r : r;
        st.add(vec_ulp_error(s, promote(v)), [&] { return describe(v); });
    }
    st.print();
    EXPECT_TRUE(st.within(4.0)) << st.summary();
}

TYPED_TEST(RotationVector, log_of_exp_of_a_vector_beyond_pi_is_the_canonical_vector) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto st = make_stats<T>("log(exp(v)), pi < |v| < 2pi, vs v - 2pi v/|v|", "ulp");
    for (const auto& v : random_vectors<T>(unit_cases, 117, 0.5L, 0.79L)) { // |v| in [3.2, 6.2]
        const vec3<T> r = to_rotation_vector(quat<T>::from_rotation_vector(v));
        const auto pv = promote(v);
        const auto n = norm(pv);
        const auto expected =
            ((n - 2 * rm::pi<ref_t<T>>()) / n) * pv; // the same rotation, norm < π
        ASSERT_LE(length(r), pi<T> * (1 + 2 * epsilon<T>()));
        // Relative to the result's norm, plus the conditioning of 2π − |v| (ε·|v| absolute).
        st.add(static_cast<double>(norm(promote(r) - expected) /
                                   (ulp_of<T>(norm(expected)) + promote(epsilon<T>()) * n)),
               [&] { return describe(v); });
    }
    st.print();
    EXPECT_TRUE(st.within(4.0)) << st.summary();
    // 2π and 4π about a coordinate axis come back as (nearly) zero vectors.
    for (const T t : {two_pi<T>, T(2) * two_pi<T>})
        EXPECT_LE(length(to_rotation_vector(quat<T>::from_rotation_vector({0, 0, t}))),
                  T(8) * epsilon<T>());
}

} // namespace
