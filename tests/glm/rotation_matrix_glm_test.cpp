// rotation_matrix.hpp against GLM 0.9.9.8: glm::rotate(mat4, angle, axis) (its upper 3×3),
// glm::toMat3(glm::angleAxis(...)), glm::quat_cast(mat3), gtx/rotate_vector's 2-D rotate, and the
// GLM way to a matrix logarithm (axis and angle of quat_cast). Value for value where GLM is
// accurate; both against the higher-precision reference everywhere. The [gyro-accuracy] lines
// named "glm ..." are the GLM columns of the table in docs/conversions.md.
//
// What GLM does differently:
// - rotate(m, angle, axis) evaluates Rodrigues with (1 − cos θ) and normalizes the axis; a zero axis
//   gives NaN even at angle 0 (gyro: the identity, since nothing turns).
// - toMat3 uses the reduced diagonal 1 − 2(y² + z²), and quat_cast neither normalizes nor fixes the
//   sign of w.
// - There are no degree constructors: rotate(m, radians(90.f), z) has cos(π/2) = −4.4e-8 where
//   gyro's rotation_z_degrees(90) has an exact 0.
// - There is no matrix logarithm: axis(quat_cast(m)) inherits axis()'s cancellation for small
//   angles (see axis_angle_glm_test.cpp).
// - orthonormalize(m) is Gram–Schmidt on the columns: orthonormal, but not the nearest rotation
//   (it keeps the first column's direction), and a reflection stays a reflection.
#include <gyro/axis_angle.hpp>
#include <gyro/rotation_matrix.hpp>

#include "support/conversions_reference.hpp"
#include "support/glm_compat.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/orthonormalize.hpp>
#include <glm/gtx/quaternion.hpp>
#include <glm/gtx/rotate_vector.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace gyro;
using namespace gyro_test;

template <class T> class RotationMatrixGlm : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(RotationMatrixGlm, Scalars, );

constexpr std::size_t cases = 20000;

template <class T> mat3<T> glm_rotate3(T angle, vec3<T> axis) {
    const glm::mat<4, 4, T, glm::defaultp> m =
        glm::rotate(glm::mat<4, 4, T, glm::defaultp>(T(1)), angle, to_glm(axis));
    return from_glm(glm_mat3<T>(m));
}
template <class T> T max_entry_difference(const mat3<T>& a, const mat3<T>& b) {
    T worst = 0;
    for (int i = 0; i < 9; ++i)
        worst = gyro_test::nan_max(worst, std::abs(a.e[i] - b.e[i]));
    return worst;
}

TYPED_TEST(RotationMatrixGlm, glm_rotate_matches_rotation_axis_angle) {
    using T = TypeParam;
    const auto axes = random_vectors<T>(cases, 401, -2, 2);
    const auto angles = random_scalars<T>(cases, -12.6L, 12.6L, 402);
    auto gyro_err = make_stats<T>("gyro rotation(axis, angle) entries");
    auto glm_err = make_stats<T>("glm rotate(mat4, angle, axis) entries");
    auto gyro_ortho = make_stats<T>("gyro rotation(axis, angle) max|RtR-I|");
    auto glm_ortho = make_stats<T>("glm rotate(mat4, angle, axis) max|RtR-I|");
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const mat3<T> ours = rotation(axes[i], angles[i]);
        const mat3<T> g = glm_rotate3(angles[i], axes[i]);
        ASSERT_LE(max_entry_difference(ours, g), T(8) * epsilon<T>())
            << describe(axes[i]) << describe(angles[i]);
        if constexpr (have_reference<T>) {
            const auto r = ref_axis_angle_matrix(promote(axes[i]), promote(angles[i]));
            gyro_err.add(max_entry_error_in_eps(ours, r));
            glm_err.add(max_entry_error_in_eps(g, r));
            gyro_ortho.add(in_eps<T>(orthonormality_defect(promote(ours))));
            glm_ortho.add(in_eps<T>(orthonormality_defect(promote(g))));
        }
    }
    if constexpr (have_reference<T>) {
        gyro_err.print();
        glm_err.print();
        gyro_ortho.print();
        glm_ortho.print();
        EXPECT_TRUE(gyro_err.within(2.5)) << gyro_err.summary();
        EXPECT_TRUE(gyro_ortho.within(4.0)) << gyro_ortho.summary();
    }
}

TYPED_TEST(RotationMatrixGlm, glm_rotate_of_a_zero_axis_is_nan_even_at_angle_zero) {
    using T = TypeParam;
    const mat3<T> g = glm_rotate3(T(0), vec3<T>{0, 0, 0});
    GYRO_EXPECT_GLM_DEFECT(std::isnan(g(0, 1)));
    EXPECT_EQ(rotation(vec3<T>{0, 0, 0}, T(0)), mat3<T>::identity());
    EXPECT_TRUE(all_nan(rotation(vec3<T>{0, 0, 0}, T(1))));
}

TYPED_TEST(RotationMatrixGlm, glm_has_no_exact_quarter_turns_and_gyro_degrees_do) {
    using T = TypeParam;
    const mat3<T> g = glm_rotate3(glm::radians(T(90)), vec3<T>{0, 0, 1});
    GYRO_EXPECT_GLM_DEFECT(std::fabs(g(0, 0)) > T(0)); // cos(radians(90)) = cos of π/2 rounded
    EXPECT_EQ(rotation_z_degrees(T(90)), mat3<T>::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1));
    EXPECT_EQ(rotation_degrees(vec3<T>{0, 0, 1}, T(90)),
              mat3<T>::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1));
    // (GLM's radians() multiplies by a double-precision π/180, so in long double its cos(π/2) is
    // 2.7e-17 rather than the 1e-19 of a long double π/2.)
    EXPECT_LE(max_entry_difference(g, rotation_z_degrees(T(90))),
              gyro_test::nan_max(epsilon<T>(), T(1e-16)));
}

TYPED_TEST(RotationMatrixGlm, glm_to_mat3_of_angle_axis_vs_to_matrix_of_axis_angle) {
    using T = TypeParam;
    const auto axes = random_unit_vectors<T>(cases, 403);
    const auto angles = random_scalars<T>(cases, -12.6L, 12.6L, 404);
    auto gyro_err = make_stats<T>("gyro to_matrix(axis_angle) entries (unit axes)");
    auto glm_err = make_stats<T>("glm toMat3(angleAxis(angle, axis)) entries (unit axes)");
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const mat3<T> ours = to_matrix(axis_angle<T>{axes[i], angles[i]});
        const mat3<T> g = from_glm(glm::toMat3(glm::angleAxis(angles[i], to_glm(axes[i]))));
        ASSERT_LE(max_entry_difference(ours, g), T(8) * epsilon<T>());
        if constexpr (have_reference<T>) {
            const auto r = ref_axis_angle_matrix(promote(axes[i]), promote(angles[i]));
            gyro_err.add(max_entry_error_in_eps(ours, r));
            glm_err.add(max_entry_error_in_eps(g, r));
        }
    }
    if constexpr (have_reference<T>) {
        gyro_err.print();
        glm_err.print();
        EXPECT_TRUE(gyro_err.within(2.5)) << gyro_err.summary();
    }
}

TYPED_TEST(RotationMatrixGlm, glm_quat_cast_agrees_with_to_quat_up_to_sign) {
    using T = TypeParam;
    std::vector<mat3<T>> ms = random_rotation_matrices<T>(cases, 405);
    for (const auto& m : edge_rotation_matrices<T>())
        ms.push_back(m);
    auto gyro_err = make_stats<T>("gyro to_quat(m) rotation distance");
    auto glm_err = make_stats<T>("glm quat_cast(m) rotation distance");
    int glm_negative_w = 0;
    for (const auto& m : ms) {
        const quat<T> ours = to_quat(m);
        const quat<T> g = from_glm(glm::quat_cast(to_glm(m)));
        glm_negative_w += g.w < T(0) ? 1 : 0;
        ASSERT_LE(angle(ours, normalize(g)), T(8) * epsilon<T>()) << describe(m);
        if constexpr (have_reference<T>) {
            const auto r = ref_quat_of_matrix(promote(m));
            gyro_err.add(in_eps<T>(rotation_distance(ours, r)), [&] { return describe(m); });
            glm_err.add(in_eps<T>(rotation_distance(normalize(g), r)), [&] { return describe(m); });
        }
    }
    if constexpr (have_reference<T>) {
        gyro_err.print();
        glm_err.print();
        EXPECT_TRUE(gyro_err.within(std::is_same_v<T, float> ? 3.0 : 4.0)) << gyro_err.summary();
    }
    GYRO_EXPECT_GLM_DEFECT(glm_negative_w >
                           0); // quat_cast is not canonical; to_quat always has w ≥ 0
}

TYPED_TEST(RotationMatrixGlm, matrix_log_gyro_vs_glm_axis_and_angle_of_quat_cast) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    std::vector<mat3<T>> ms = random_rotation_matrices<T>(cases, 406);
    for (const auto& v : random_vectors<T>(cases / 4, 407, -8, 0)) // small angles, 1e-8 .. 1 rad
        ms.push_back(rotation(v));
    auto gyro_err = make_stats<T>("gyro to_rotation_vector(m)", "ulp");
    auto glm_err = make_stats<T>("glm angle(q)*axis(q), q = quat_cast(m) made w >= 0", "ulp");
    for (const auto& m : ms) {
        const auto r = ref_log(promote(m));
        gyro_err.add(vec_ulp_error(to_rotation_vector(m), r), [&] { return describe(m); });
        const auto q = to_glm(gyro::detail::canonical(from_glm(glm::quat_cast(to_glm(m)))));
        glm_err.add(vec_ulp_error(glm::angle(q) * from_glm(glm::axis(q)), r),
                    [&] { return describe(m); });
    }
    gyro_err.print();
    glm_err.print();
    EXPECT_TRUE(gyro_err.within(4.0)) << gyro_err.summary();
    GYRO_EXPECT_GLM_DEFECT(glm_err.max() > 1000.0); // GLM's axis() cancels for small angles
}

TYPED_TEST(RotationMatrixGlm, glm_orthonormalize_is_not_the_nearest_rotation_and_gyro_is) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    sampler s(410);
    auto gyro_err =
        make_stats<T>("gyro nearest_rotation(drifted m) entries vs polar factor, d=1e-4");
    auto glm_err = make_stats<T>("glm orthonormalize(drifted m) entries vs polar factor, d=1e-4");
    for (const auto& r : random_rotation_matrices<T>(cases / 10, 411)) {
        const mat3<T> m = perturbed(r, 1e-4L, s);
        const auto u = ref_nearest_rotation(promote(m));
        gyro_err.add(max_entry_error_in_eps(nearest_rotation(m), u));
        glm_err.add(max_entry_error_in_eps(from_glm(glm::orthonormalize(to_glm(m))), u));
    }
    gyro_err.print();
    glm_err.print();
    EXPECT_TRUE(gyro_err.within(2.0)) << gyro_err.summary();
    GYRO_EXPECT_GLM_DEFECT(glm_err.max() >
                           1e-5 / static_cast<double>(epsilon<T>())); // off by about the drift
    // A reflection: GLM returns an orthonormal matrix with det −1; gyro refuses (NaN / nullopt).
    const mat3<T> reflect = mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1);
    EXPECT_LT(determinant(from_glm(glm::orthonormalize(to_glm(reflect)))), T(0));
    EXPECT_FALSE(try_nearest_rotation(reflect).has_value());
}

TYPED_TEST(RotationMatrixGlm, glm_radians_then_cos_vs_gyro_degree_rotations) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision above long double";
    auto gyro_err = make_stats<T>("gyro rotation_z_degrees(d) (cos, sin), d in [-720, 720]", "ulp");
    auto glm_err =
        make_stats<T>("glm rotate(mat4, radians(d), z) (cos, sin), d in [-720, 720]", "ulp");
    std::vector<T> ds = random_scalars<T>(cases, -720, 720, 412);
    for (int k = -8; k <= 8; ++k)
        ds.push_back(static_cast<T>(90 * k + 1)); // 1° past each quarter turn: sin or cos is small
    for (const T d : ds) {
        using R = ref_t<T>;
        const R a =
            static_cast<R>(std::fmod(static_cast<long double>(d), 360.0L)) * rm::pi<R>() / 180;
        const mat3<T> ours = rotation_z_degrees(d);
        const mat3<T> g = glm_rotate3(glm::radians(d), vec3<T>{0, 0, 1});
        gyro_err.add(gyro_test::nan_max(ulp_error(ours(0, 0), rm::cos(a)),
                                        ulp_error(ours(1, 0), rm::sin(a))),
                     [&] { return describe(d); });
        glm_err.add(
            gyro_test::nan_max(ulp_error(g(0, 0), rm::cos(a)), ulp_error(g(1, 0), rm::sin(a))),
            [&] { return describe(d); });
    }
    gyro_err.print();
    glm_err.print();
    EXPECT_TRUE(gyro_err.within(std::is_same_v<T, float> ? 0.6 : 2.0)) << gyro_err.summary();
}

TYPED_TEST(RotationMatrixGlm, glm_rotate_2d_equals_rotation_times_v) {
    using T = TypeParam;
    const auto angles = random_scalars<T>(cases, -7, 7, 408);
    const auto vs = random_vectors<T>(cases, 409, -2, 2);
    for (std::size_t i = 0; i < angles.size(); ++i) {
        const vec2<T> v{vs[i].x, vs[i].y};
        const vec2<T> g = from_glm(glm::rotate(to_glm(v), angles[i]));
        const vec2<T> ours = rotation(angles[i]) * v;
        EXPECT_LE(length(g - ours), T(2) * epsilon<T>() * length(v));
    }
}

} // namespace
