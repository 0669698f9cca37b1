// gyro with a user-defined scalar: tests/support/dual.hpp's forward-mode dual numbers.
//
// 1. The algebra and the conversions instantiate and run with dual<float>, dual<double> and
//    dual<long double>, and their values equal the plain-scalar results bit for bit (a dual number
//    carries its value through the same operations).
// 2. Derivatives, all in long double: the ε part of rotate(), quat::from_rotation_vector() (exp),
//    to_rotation_vector() (log), to_matrix() and the Lie Jacobians is checked against
//      - central finite differences (f(x + h) − f(x − h))/2h in long double, step h = ε^(1/3)
//        (rounded to a power of two), whose error is O(ε^(2/3)) ≈ 2e-13; tolerance 32·ε^(2/3)
//        relative to the size of the derivative, and
//      - closed-form derivatives where they exist (d/dθ of a rotation about a unit axis n is n × Rv;
//        ∂exp(φ)/∂φᵢ · exp(φ)⁻¹ = ½ J_l(φ) eᵢ), to a few ε.
#include <gyro/gyro.hpp>

#include "support/contraction.hpp"
#include "support/dual.hpp"
#include "support/nan_max.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

using namespace gyro;
using gyro_test::dual;
using L = long double;
using D = dual<L>;

// ---- helpers -------------------------------------------------------------------------------------
template <class T> vec3<dual<T>> constant(vec3<T> v) {
    return {dual<T>(v.x), dual<T>(v.y), dual<T>(v.z)};
}
template <class T> quat<dual<T>> constant(quat<T> q) {
    return quat<dual<T>>::from_wxyz(dual<T>(q.w), dual<T>(q.x), dual<T>(q.y), dual<T>(q.z));
}
/// v with component i the independent variable.
template <class T> vec3<dual<T>> seeded(vec3<T> v, int i) {
    vec3<dual<T>> d = constant(v);
    d[i].du = T(1);
    return d;
}
template <class T> vec3<T> value(vec3<dual<T>> v) { return {v.x.re, v.y.re, v.z.re}; }
template <class T> vec3<T> derivative(vec3<dual<T>> v) { return {v.x.du, v.y.du, v.z.du}; }
template <class T> quat<T> value(quat<dual<T>> q) {
    return quat<T>::from_wxyz(q.w.re, q.x.re, q.y.re, q.z.re);
}
template <class T> quat<T> derivative(quat<dual<T>> q) {
    return quat<T>::from_wxyz(q.w.du, q.x.du, q.y.du, q.z.du);
}
template <class T> mat3<T> derivative(const mat3<dual<T>>& m) {
    mat3<T> r;
    for (int i = 0; i < 9; ++i)
        r.e[i] = m.e[i].du;
    return r;
}
template <class T> mat3<T> value(const mat3<dual<T>>& m) {
    mat3<T> r;
    for (int i = 0; i < 9; ++i)
        r.e[i] = m.e[i].re;
    return r;
}

L norm4(quat<L> q) { return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z); }
L max_abs(const mat3<L>& m) {
    L b = 0;
    for (int i = 0; i < 9; ++i)
        b = gyro_test::nan_max(b, std::abs(m.e[i]));
    return b;
}

/// Central-difference step and tolerance for long double (see the header comment).
L fd_step() { return std::ldexp(1.0L, static_cast<int>(std::lround(std::log2(epsilon<L>()) / 3))); }
L fd_tolerance() { return 32 * std::cbrt(epsilon<L>() * epsilon<L>()); }

template <class F> auto central_difference(F f, L h) { return (L(1) / (2 * h)) * (f(h) - f(-h)); }

std::vector<vec3<L>> test_rotation_vectors() {
    std::vector<vec3<L>> out = {{0.3L, -0.2L, 0.1L},    {1.0L, 2.0L, -0.5L}, {-2.5L, 0.4L, 1.2L},
                                {1e-3L, 2e-3L, -1e-3L}, {0.0L, 0.0L, 3.1L},  {4.0L, -3.0L, 2.0L}};
    return out;
}

// ---- 1. everything instantiates, and the values are those of the plain scalar ----------------------
template <class T> class DualAlgebra : public ::testing::Test {};
using Bases = gyro_test::scalar_types;
TYPED_TEST_SUITE(DualAlgebra, Bases, );

TYPED_TEST(DualAlgebra, values_equal_the_plain_scalar_results_bit_for_bit) {
    using T = TypeParam;
    using DT = dual<T>;
    const vec3<T> v{T(0.3), T(-1.2), T(0.7)}, w{T(2), T(-1), T(0.5)};
    const quat<T> q = quat<T>::from_rotation_vector(v);
    const quat<DT> dq = quat<DT>::from_rotation_vector(constant(v));
    // Bit for bit, except where the compiler fuses multiply-adds (support/contraction.hpp), which
    // it does in the dual and the plain code at different places: then within a few ε (every
    // value here is of order 1).
    const auto same = [](const auto& a, const auto& b) {
        return gyro_test::equal_up_to_contraction(a, b, T(8) * epsilon<T>());
    };
    EXPECT_TRUE(same(value(dq), q));
    EXPECT_TRUE(same(value(rotate(dq, constant(w))), rotate(q, w)));
    EXPECT_TRUE(same(value(to_matrix(dq)), to_matrix(q)));
    { // to_quat(m) evaluates float in double (quat.hpp), which a dual<float> does not: an ulp or so.
        const quat<T> a = value(to_quat(to_matrix(dq))), b = to_quat(to_matrix(q));
        EXPECT_LE(std::abs(a.w - b.w) + std::abs(a.x - b.x) + std::abs(a.y - b.y) +
                      std::abs(a.z - b.z),
                  T(4) * epsilon<T>());
    }
    EXPECT_TRUE(same(value(to_rotation_vector(dq)), to_rotation_vector(q)));
    EXPECT_TRUE(same(value(normalize(dq * dq)), normalize(q * q)));
    EXPECT_TRUE(same(value(inverse(dq)), inverse(q)));
    EXPECT_TRUE(same(value(log(dq)), log(q)));
    EXPECT_TRUE(same(value(exp(log(dq))), exp(log(q))));
    EXPECT_TRUE(same(value(pow(dq, DT(T(0.25)))), pow(q, T(0.25))));
    EXPECT_TRUE(same(angle(dq).re, angle(q)));
    // angle(a, b) may evaluate float in double (quat.hpp), which a dual<float> does not: few ε.
    EXPECT_LE(std::abs(angle(dq, constant(q * q)).re - angle(q, q * q)), T(4) * epsilon<T>());
    EXPECT_TRUE(same(value(quat<DT>::from_axis_angle(constant(w), DT(T(0.4)))),
                     quat<T>::from_axis_angle(w, T(0.4))));
    EXPECT_TRUE(same(value(cross(constant(v), constant(w))), cross(v, w)));
    EXPECT_TRUE(same(length(constant(v)).re, length(v)));
    EXPECT_TRUE(same(angle(constant(v), constant(w)).re, angle(v, w)));
    EXPECT_TRUE(same(value(left_jacobian(constant(v))), left_jacobian(v)));
    EXPECT_TRUE(same(value(right_jacobian_inverse(constant(v))), right_jacobian_inverse(v)));
    EXPECT_TRUE(same(value(vee(hat(constant(v)))), v));
    EXPECT_TRUE(same(determinant(to_matrix(dq)).re, determinant(to_matrix(q))));
    // complex numbers
    const complex<T> c = from_angle(T(0.6));
    const complex<DT> dc = from_angle(DT(T(0.6)));
    EXPECT_TRUE(same(dc.re.re, c.re));
    EXPECT_TRUE(same(log(dc).im.re, log(c).im));
    EXPECT_TRUE(same(pow(dc, DT(T(3))).re.re, pow(c, T(3)).re));
    EXPECT_TRUE(
        same((dc / complex<DT>(DT(T(2)), DT(T(1)))).im.re, (c / complex<T>(T(2), T(1))).im));
    EXPECT_TRUE(
        same(rotate(dc, vec2<DT>{DT(T(1)), DT(T(0))}).y.re, rotate(c, vec2<T>{T(1), T(0)}).y));
    // optional-returning variants
    ASSERT_TRUE(try_normalize(dq).has_value());
    EXPECT_FALSE(try_normalize(quat<DT>::from_wxyz(DT(0), DT(0), DT(0), DT(0))).has_value());
    EXPECT_TRUE(same_rotation(dq, -dq));
}

TYPED_TEST(DualAlgebra, degenerate_inputs_keep_their_documented_answers) {
    using T = TypeParam;
    using DT = dual<T>;
    EXPECT_EQ(value(quat<DT>::from_rotation_vector(vec3<DT>{})), quat<T>::identity());
    EXPECT_EQ(value(to_rotation_vector(quat<DT>::identity())), vec3<T>{});
    EXPECT_TRUE(std::isnan(normalize(quat<DT>::from_wxyz(DT(0), DT(0), DT(0), DT(0))).w.re));
    const DT n = std::numeric_limits<DT>::quiet_NaN();
    EXPECT_TRUE(std::isnan(
        rotate(quat<DT>::from_wxyz(n, DT(0), DT(0), DT(0)), vec3<DT>{DT(1), DT(0), DT(0)}).x.re));
    // A huge vector still has the right length (scaled_norm path).
    const T big = std::numeric_limits<T>::max() / T(4);
    EXPECT_EQ(length(vec3<DT>{DT(big), DT(0), DT(0)}).re, big);
}

// ---- 2. derivatives (long double) --------------------------------------------------------------------
TEST(DualDerivatives, rotate_about_a_unit_axis_has_derivative_axis_cross_rotated_vector) {
    const vec3<L> n = normalize(vec3<L>{1, -2, 0.5L});
    const vec3<L> v{0.3L, 1.1L, -0.7L};
    for (const L theta : {0.0L, 0.4L, 1.5L, 3.0L, -2.2L}) {
        const quat<D> q = quat<D>::from_axis_angle(constant(n), D::variable(theta));
        const vec3<D> r = rotate(q, constant(v));
        const vec3<L> expected = cross(n, value(r)); // d/dθ R(θ)v = n × R(θ)v
        EXPECT_LE(length(derivative(r) - expected), 8 * epsilon<L>() * length(v)) << theta;
        const vec3<L> fd = central_difference(
            [&](L h) { return rotate(quat<L>::from_axis_angle(n, theta + h), v); }, fd_step());
        EXPECT_LE(length(derivative(r) - fd), fd_tolerance() * length(v)) << theta;
    }
}

TEST(DualDerivatives, rotate_is_differentiated_in_the_vector_and_the_quaternion) {
    const quat<L> q = quat<L>::from_rotation_vector({0.4L, -0.9L, 1.3L});
    const vec3<L> v{2.0L, -1.0L, 0.25L};
    const mat3<L> m = to_matrix(q);
    for (int i = 0; i < 3; ++i) { // ∂(R v)/∂vᵢ = column i of R, exactly as rotate computes it
        const vec3<D> r = rotate(constant(q), seeded(v, i));
        EXPECT_LE(length(derivative(r) - m.column(i)), 4 * epsilon<L>());
    }
    for (int c = 0; c < 4;
         ++c) { // each quaternion component, off the unit sphere too (a polynomial)
        quat<D> dq = constant(q);
        L* comp[4] = {&dq.w.du, &dq.x.du, &dq.y.du, &dq.z.du};
        *comp[c] = 1;
        const vec3<L> fd = central_difference(
            [&](L h) {
                quat<L> p = q;
                L* pc[4] = {&p.w, &p.x, &p.y, &p.z};
                *pc[c] += h;
                return rotate(p, v);
            },
            fd_step());
        EXPECT_LE(length(derivative(rotate(dq, constant(v))) - fd), fd_tolerance() * length(v))
            << c;
    }
}

TEST(DualDerivatives, exp_matches_finite_differences_and_the_left_jacobian) {
    for (const vec3<L>& phi : test_rotation_vectors()) {
        const quat<L> q = quat<L>::from_rotation_vector(phi);
        const mat3<L> jl = left_jacobian(phi);
        for (int i = 0; i < 3; ++i) {
            const quat<D> dq = quat<D>::from_rotation_vector(seeded(phi, i));
            const quat<L> d = derivative(dq);
            const quat<L> fd = central_difference(
                [&](L h) {
                    vec3<L> p = phi;
                    p[i] += h;
                    return quat<L>::from_rotation_vector(p);
                },
                fd_step());
            EXPECT_LE(norm4(d - fd), fd_tolerance())
                << "phi " << phi.x << " " << phi.y << " " << phi.z << " i " << i;
            // ∂q/∂φᵢ · q̄ = ½ (0, J_l eᵢ)
            const quat<L> w = d * conjugate(q);
            EXPECT_LE(std::abs(w.w), 4 * epsilon<L>());
            EXPECT_LE(length(L(2) * w.vec() - jl.column(i)), 8 * epsilon<L>()) << i;
        }
    }
}

TEST(DualDerivatives, exp_at_zero_has_derivative_one_half_along_each_axis) {
    for (int i = 0; i < 3; ++i) {
        const quat<D> dq = quat<D>::from_rotation_vector(seeded(vec3<L>{}, i));
        const quat<L> d = derivative(dq);
        EXPECT_EQ(d.w, 0.0L);
        EXPECT_EQ(d.vec()[i], 0.5L);
        EXPECT_EQ(d.vec()[(i + 1) % 3], 0.0L);
        EXPECT_EQ(value(dq), quat<L>::identity());
    }
}

TEST(DualDerivatives, log_matches_finite_differences_and_the_left_jacobian_inverse) {
    // d/dt log(exp(t eᵢ)·q) at t = 0 is J_l⁻¹(log q) eᵢ (rotation angles below π, where log is smooth).
    for (const vec3<L>& phi : test_rotation_vectors()) {
        if (length(phi) >= 3.1L) continue;
        const quat<L> q = quat<L>::from_rotation_vector(phi);
        const mat3<L> ji = left_jacobian_inverse(phi);
        for (int i = 0; i < 3; ++i) {
            const quat<D> e = quat<D>::from_rotation_vector(seeded(vec3<L>{}, i));
            const vec3<L> d = derivative(to_rotation_vector(e * constant(q)));
            EXPECT_LE(length(d - ji.column(i)), 16 * epsilon<L>() * max_abs(ji)) << i;
            const vec3<L> fd = central_difference(
                [&](L h) {
                    vec3<L> t{};
                    t[i] = h;
                    return to_rotation_vector(quat<L>::from_rotation_vector(t) * q);
                },
                fd_step());
            EXPECT_LE(length(d - fd), fd_tolerance() * max_abs(ji)) << i;
        }
    }
}

TEST(DualDerivatives, matrix_of_a_rotation_about_z_has_the_derivative_of_its_entries) {
    for (const L theta : {0.0L, 0.7L, 2.0L}) {
        const mat3<D> m =
            to_matrix(quat<D>::from_axis_angle(vec3<D>{D(0), D(0), D(1)}, D::variable(theta)));
        const mat3<L> d = derivative(m);
        const mat3<L> expected = mat3<L>::from_rows(-std::sin(theta), -std::cos(theta), 0,
                                                    std::cos(theta), -std::sin(theta), 0, 0, 0, 0);
        for (int k = 0; k < 9; ++k)
            EXPECT_LE(std::abs(d.e[k] - expected.e[k]), 8 * epsilon<L>()) << k;
    }
}

TEST(DualDerivatives, left_jacobian_is_differentiable_across_its_series_boundary) {
    // d/dθ J_l(θ n) from the dual number equals the finite difference on both sides of θ = 1, where
    // lie.hpp switches from the series to the closed form.
    const vec3<L> n = normalize(vec3<L>{2, -1, 3});
    for (const L theta : {0.999L, 1.0L, 1.001L}) {
        const mat3<L> d = derivative(
            left_jacobian(vec3<D>{D(n.x) * D::variable(theta), D(n.y) * D::variable(theta),
                                  D(n.z) * D::variable(theta)}));
        const mat3<L> fd =
            central_difference([&](L h) { return left_jacobian((theta + h) * n); }, fd_step());
        for (int k = 0; k < 9; ++k)
            EXPECT_LE(std::abs(d.e[k] - fd.e[k]), fd_tolerance()) << theta << " " << k;
    }
}

} // namespace
