// Tests of gyro/lie.hpp: hat/vee, and the left/right Jacobians of the SO(3) exponential map and their
// inverses.
//
// - Against finite differences of exp and log computed in the reference precision R of
//   support/reference.hpp (long double for float, __float128 for double and long double): Richardson-
//   extrapolated central differences (error O(h⁴)) with step h = 2^round(log2(ε_R)/5), so the
//   difference error (~ε_R^(4/5)) is far below ε_T. Derivative identities used:
//     ∂q/∂φᵢ · q̄ = ½(0, J_l eᵢ),  q̄ · ∂q/∂φᵢ = ½(0, J_r eᵢ)   for q = exp(φ),
//     ∂/∂t log(exp(t eᵢ)·exp(φ)) at t = 0 = J_l⁻¹ eᵢ,  ∂/∂t log(exp(φ)·exp(t eᵢ)) = J_r⁻¹ eᵢ.
// - Against the closed forms evaluated in R, at every angle (0, denormal, the series boundary θ = 1,
//   π, beyond π, 1e8).
// - The laws J_l(φ) = J_r(−φ) = J_r(φ)ᵀ (bit for bit), J·J⁻¹ = I, J_l = R·J_r.
// Errors are the largest entry error divided by ε_T (entries are O(1); for the inverses divided by
// max(1, largest entry)).
#include <gyro/lie.hpp>
#include <gyro/quat.hpp>

#include "support/property.hpp"
#include "support/reference.hpp"
#include "support/rigid_reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace {

using namespace gyro;
using namespace gyro_test;

template <class T> class Lie : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(Lie, Scalars, );

// ---- reference Jacobians (R precision) -----------------------------------------------------------
template <class R> rmat3<R> ridentity() {
    rmat3<R> m{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m.m[i][j] = i == j ? R(1) : R(0);
    return m;
}
template <class R> rmat3<R> rhat(rvec3<R> v) {
    rmat3<R> m{};
    m.m[0][0] = R(0), m.m[0][1] = -v.z, m.m[0][2] = v.y;
    m.m[1][0] = v.z, m.m[1][1] = R(0), m.m[1][2] = -v.x;
    m.m[2][0] = -v.y, m.m[2][1] = v.x, m.m[2][2] = R(0);
    return m;
}
template <class R> rmat3<R> rcombine(const rmat3<R>& a, R s, const rmat3<R>& b) { // a + s·b
    rmat3<R> m{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            m.m[i][j] = a.m[i][j] + s * b.m[i][j];
    return m;
}
/// I + A·Φ + B·Φ² with the closed-form coefficients (short series below θ = 1e-6, where R's
/// cancellation would show).
template <class R> rmat3<R> ref_left_jacobian(rvec3<R> v) {
    const R t = norm(v), t2 = t * t;
    const rmat3<R> P = rhat(v);
    R A, B;
    if (t < R(1e-6)) {
        A = R(1) / R(2) - t2 / R(24) + t2 * t2 / R(720);
        B = R(1) / R(6) - t2 / R(120) + t2 * t2 / R(5040);
    } else {
        A = (R(1) - rm::cos(t)) / t2;
        B = (t - rm::sin(t)) / (t2 * t);
    }
    return rcombine(rcombine(ridentity<R>(), A, P), B, P * P);
}
/// I − ½Φ + C·Φ², C = (1/θ²)(1 − (θ/2)·cot(θ/2)).
template <class R> rmat3<R> ref_left_jacobian_inverse(rvec3<R> v) {
    const R t = norm(v), t2 = t * t, h = t / R(2);
    const rmat3<R> P = rhat(v);
    R C;
    if (t < R(1e-6)) {
        C = R(1) / R(12) + t2 / R(720) + t2 * t2 / R(30240);
    } else {
        C = (R(1) - h * rm::cos(h) / rm::sin(h)) / t2;
    }
    return rcombine(rcombine(ridentity<R>(), R(-1) / R(2), P), C, P * P);
}

// ---- finite differences in R ---------------------------------------------------------------------
template <class R> R fd_step() { // ε_R = 2^(1 − digits); numeric_limits may not know __float128
    const int e = static_cast<int>(std::lround((1.0 - ref_digits<R>()) / 5.0));
    return static_cast<R>(std::ldexp(1.0, e));
}
template <class R> rvec3<R> moved(rvec3<R> v, int axis, R t) {
    (axis == 0 ? v.x : axis == 1 ? v.y : v.z) += t;
    return v;
}
template <class R> rvec3<R> unit_axis(int axis, R t) {
    return moved(rvec3<R>{R(0), R(0), R(0)}, axis, t);
}
/// Richardson-extrapolated central difference of f at t = 0: (4·D(h/2) − D(h))/3.
template <class R, class F> auto richardson(F f) {
    const R h = fd_step<R>();
    auto central = [&](R s) { return (R(1) / (R(2) * s)) * (f(s) - f(-s)); };
    return (R(1) / R(3)) * (R(4) * central(h / R(2)) - central(h));
}
template <class R> rmat3<R> from_columns(rvec3<R> c0, rvec3<R> c1, rvec3<R> c2) {
    rmat3<R> m{};
    const rvec3<R> c[3] = {c0, c1, c2};
    for (int j = 0; j < 3; ++j)
        m.m[0][j] = c[j].x, m.m[1][j] = c[j].y, m.m[2][j] = c[j].z;
    return m;
}
/// J_l (left = true) or J_r from derivatives of exp.
template <class R> rmat3<R> fd_jacobian(rvec3<R> phi, bool left) {
    const rquat<R> q = from_rotation_vector(phi);
    rvec3<R> col[3];
    for (int i = 0; i < 3; ++i) {
        const rquat<R> d =
            richardson<R>([&](R t) { return from_rotation_vector(moved(phi, i, t)); });
        const rquat<R> w = left ? d * conj(q) : conj(q) * d;
        col[i] = {R(2) * w.x, R(2) * w.y, R(2) * w.z};
    }
    return from_columns(col[0], col[1], col[2]);
}
/// J_l⁻¹ (left = true) or J_r⁻¹ from derivatives of log; needs θ < π (log is continuous there).
template <class R> rmat3<R> fd_jacobian_inverse(rvec3<R> phi, bool left) {
    const rquat<R> q = from_rotation_vector(phi);
    rvec3<R> col[3];
    for (int i = 0; i < 3; ++i) {
        col[i] = richardson<R>([&](R t) {
            const rquat<R> e = from_rotation_vector(unit_axis(i, t));
            return to_rotation_vector(left ? e * q : q * e);
        });
    }
    return from_columns(col[0], col[1], col[2]);
}

/// The bound for a comparison with finite differences in R: 3ε_T plus the difference's own error,
/// about ε_R^(4/5) (negligible with __float128; large for double against a long double reference,
/// where __float128 is missing).
template <class T> double fd_bound() {
    const double eps_r = std::ldexp(1.0, 1 - ref_digits<ref_t<T>>());
    return 3.0 + 64.0 * std::pow(eps_r, 0.8) / static_cast<double>(epsilon<T>());
}

// ---- error measure ---------------------------------------------------------------------------------
/// max |a − b| / (ε_T · max(1, max|b|)).
template <class T, class R> double matrix_error(const mat3<T>& a, const rmat3<R>& b) {
    R worst = R(0), scale = R(1);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            worst = rm::max_of(worst, rm::abs(static_cast<R>(a(i, j)) - b.m[i][j]));
            scale = rm::max_of(scale, rm::abs(b.m[i][j]));
        }
    if (rm::is_nan(worst)) return std::numeric_limits<double>::quiet_NaN();
    return static_cast<double>(worst / (scale * static_cast<R>(epsilon<T>())));
}
template <class T> T max_entry(const mat3<T>& m) {
    T big = T(0);
    for (int i = 0; i < 9; ++i)
        big = gyro_test::nan_max(big, std::abs(m.e[i]));
    return big;
}
/// max |a − b| / (ε_T · max(1, max|b|, max|size|)): `size` is a factor of a product whose size sets
/// the scale of its rounding errors.
template <class T>
double matrix_error(const mat3<T>& a, const mat3<T>& b, const mat3<T>& size = mat3<T>::zero()) {
    T worst = T(0);
    for (int i = 0; i < 9; ++i)
        worst = gyro_test::nan_max(worst, std::abs(a.e[i] - b.e[i]));
    const T scale = gyro_test::nan_max({T(1), max_entry(b), max_entry(size)});
    return static_cast<double>(worst / (scale * epsilon<T>()));
}

template <class T> std::vector<vec3<T>> mixed_directions() {
    return {vec3<T>{T(1), T(0), T(0)}, vec3<T>{T(0), T(-1), T(0)}, vec3<T>{T(0), T(0), T(1)},
            normalize(vec3<T>{T(1), T(-2), T(3)}), normalize(vec3<T>{T(-0.3), T(0.5), T(-0.8)})};
}
/// Rotation vectors at the angles that matter: 0, denormal, tiny, around the series boundary θ = 1,
/// π/2, π, 3, beyond π, near and beyond 2π (only for J, not J⁻¹), 1e8.
template <class T> std::vector<vec3<T>> angle_samples(bool with_inverse_singularities) {
    std::vector<long double> angles = {0.0L,   1e-300L, 1e-30L,
                                       1e-20L, 1e-8L,   1e-3L,
                                       0.1L,   0.5L,    0.999L,
                                       1.0L,   1.001L,  1.5707963267948966L,
                                       2.0L,   3.0L,    3.1415926535897932385L,
                                       3.5L,   5.0L};
    if (with_inverse_singularities)
        angles.insert(angles.end(), {6.2831853071795864769L, 7.0L, 12.566370614359172954L, 1e8L});
    angles.push_back(1.0L - static_cast<long double>(epsilon<T>()));
    angles.push_back(1.0L + static_cast<long double>(epsilon<T>()));
    angles.push_back(static_cast<long double>(std::numeric_limits<T>::denorm_min()) * 7);
    std::vector<vec3<T>> out;
    for (const long double a : angles) {
        if (a != 0 && static_cast<T>(a) == T(0)) continue;
        for (const vec3<T>& d : mixed_directions<T>())
            out.push_back(static_cast<T>(a) * d);
    }
    for (const vec3<T>& v : random_rotation_vectors<T>(400, 31, 3.1415926535897932385L))
        out.push_back(v);
    return out;
}

// ---- hat and vee ------------------------------------------------------------------------------------
TYPED_TEST(Lie, hat_times_a_vector_is_the_cross_product) {
    using T = TypeParam;
    const vec3<T> a{T(1), T(-2), T(3)}, b{T(4), T(5), T(-6)};
    EXPECT_EQ(hat(a) * b, cross(a, b)); // small integers: exact
    for (const vec3<T>& u : random_vectors<T>(200, 5, -2, 2)) {
        const vec3<T> w{u.z, u.x, -u.y};
        EXPECT_LE(length(hat(u) * w - cross(u, w)), tol<T>(2) * length(u) * length(w));
    }
    EXPECT_EQ(hat(a) + transpose(hat(a)), mat3<T>::zero()); // skew-symmetric
}

TYPED_TEST(Lie, vee_inverts_hat_exactly_and_takes_the_skew_part_of_other_matrices) {
    using T = TypeParam;
    for (const vec3<T>& v : random_vectors<T>(200, 6, -30, 30))
        EXPECT_EQ(vee(hat(v)), v);
    for (const vec3<T>& v : edge_vectors<T>())
        EXPECT_EQ(vee(hat(v)), v);
    // A symmetric part is ignored: vee(hat(v) + S) == v for symmetric S.
    const vec3<T> v{T(0.25), T(-0.5), T(2)};
    const mat3<T> s = mat3<T>::from_rows(T(1), T(2), T(3), T(2), T(5), T(6), T(3), T(6), T(9));
    EXPECT_EQ(vee(hat(v) + s), v);
}

// ---- the laws -----------------------------------------------------------------------------------------
TYPED_TEST(Lie, jacobians_are_exactly_the_identity_at_zero) {
    using T = TypeParam;
    const vec3<T> zero{};
    EXPECT_EQ(left_jacobian(zero), mat3<T>::identity());
    EXPECT_EQ(right_jacobian(zero), mat3<T>::identity());
    EXPECT_EQ(left_jacobian_inverse(zero), mat3<T>::identity());
    EXPECT_EQ(right_jacobian_inverse(zero), mat3<T>::identity());
}

TYPED_TEST(Lie, right_jacobian_is_left_jacobian_of_minus_phi_and_its_transpose_bit_for_bit) {
    using T = TypeParam;
    for (const vec3<T>& v : angle_samples<T>(true)) {
        EXPECT_EQ(right_jacobian(v), left_jacobian(-v));
        EXPECT_EQ(right_jacobian(v), transpose(left_jacobian(v)));
        EXPECT_EQ(right_jacobian_inverse(v), left_jacobian_inverse(-v));
        EXPECT_EQ(right_jacobian_inverse(v), transpose(left_jacobian_inverse(v)));
    }
}

// Measured relative to the size of J⁻¹ (which grows beyond π): the product's rounding scales with it.
TYPED_TEST(Lie, jacobian_times_its_inverse_is_the_identity_to_target) {
    using T = TypeParam;
    auto left = make_stats<T>("J_l·J_l⁻¹ − I"), right = make_stats<T>("J_r⁻¹·J_r − I");
    for (const vec3<T>& v : angle_samples<T>(false)) {
        const mat3<T> li = left_jacobian_inverse(v), ri = right_jacobian_inverse(v);
        const double el = matrix_error(left_jacobian(v) * li, mat3<T>::identity(), li);
        const double er = matrix_error(ri * right_jacobian(v), mat3<T>::identity(), ri);
        left.add(el, [&] { return describe(v); });
        right.add(er, [&] { return describe(v); });
    }
    expect_within(left, 4);
    expect_within(right, 4);
}

TYPED_TEST(Lie, left_jacobian_is_the_rotation_times_the_right_jacobian_to_target) {
    using T = TypeParam;
    auto s = make_stats<T>("J_l − R·J_r");
    for (const vec3<T>& v : angle_samples<T>(true)) {
        const mat3<T> r = to_matrix(quat<T>::from_rotation_vector(v));
        s.add(matrix_error(r * right_jacobian(v), left_jacobian(v)), [&] { return describe(v); });
    }
    expect_within(s, 6); // R (2ε per entry) times J_r (2ε), summed over three terms
}

// ---- accuracy against the reference ----------------------------------------------------------------
TYPED_TEST(Lie, jacobians_match_the_closed_forms_at_every_angle_to_target) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision beyond long double here";
    auto j = make_stats<T>("left_jacobian vs closed form"),
         ji = make_stats<T>("left_jacobian_inverse vs closed form");
    for (const vec3<T>& v : angle_samples<T>(true)) {
        j.add(matrix_error(left_jacobian(v), ref_left_jacobian(promote(v))),
              [&] { return describe(v); });
    }
    for (const vec3<T>& v : angle_samples<T>(false)) {
        ji.add(matrix_error(left_jacobian_inverse(v), ref_left_jacobian_inverse(promote(v))),
               [&] { return describe(v); });
    }
    expect_within(j, 3);
    expect_within(ji, 3);
}

TYPED_TEST(Lie, jacobians_match_finite_differences_of_exp_to_target) {
    using T = TypeParam;
    using R = ref_t<T>;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision beyond long double here";
    auto l = make_stats<T>("left_jacobian vs d exp"), r = make_stats<T>("right_jacobian vs d exp");
    std::vector<vec3<T>> vs = random_rotation_vectors<T>(150, 41, 6.0L);
    for (const long double a : {1e-3L, 0.5L, 1.0L, 3.1415926535897932385L})
        for (const vec3<T>& d : mixed_directions<T>())
            vs.push_back(static_cast<T>(a) * d);
    for (const vec3<T>& v : vs) {
        const rvec3<R> p = promote(v);
        l.add(matrix_error(left_jacobian(v), fd_jacobian(p, true)), [&] { return describe(v); });
        r.add(matrix_error(right_jacobian(v), fd_jacobian(p, false)), [&] { return describe(v); });
    }
    expect_within(l, fd_bound<T>());
    expect_within(r, fd_bound<T>());
}

TYPED_TEST(Lie, jacobian_inverses_match_finite_differences_of_log_below_pi_to_target) {
    using T = TypeParam;
    using R = ref_t<T>;
    if (!have_reference<T>) GTEST_SKIP() << "no reference precision beyond long double here";
    auto l = make_stats<T>("left_jacobian_inverse vs d log"),
         r = make_stats<T>("right_jacobian_inverse vs d log");
    std::vector<vec3<T>> vs = random_rotation_vectors<T>(150, 43, 3.1L);
    for (const long double a : {1e-3L, 0.5L, 1.0L, 3.0L, 3.14L})
        for (const vec3<T>& d : mixed_directions<T>())
            vs.push_back(static_cast<T>(a) * d);
    for (const vec3<T>& v : vs) {
        const rvec3<R> p = promote(v);
        l.add(matrix_error(left_jacobian_inverse(v), fd_jacobian_inverse(p, true)),
              [&] { return describe(v); });
        r.add(matrix_error(right_jacobian_inverse(v), fd_jacobian_inverse(p, false)),
              [&] { return describe(v); });
    }
    expect_within(l, fd_bound<T>());
    expect_within(r, fd_bound<T>());
}

// ---- documented behaviour at the edges ---------------------------------------------------------------
TYPED_TEST(Lie, jacobians_stay_bounded_for_huge_rotation_vectors) {
    using T = TypeParam;
    for (const long double a : {1e8L, 1e20L, 1e30L}) {
        for (const vec3<T>& d : mixed_directions<T>()) {
            const mat3<T> j = left_jacobian(static_cast<T>(a) * d);
            for (int i = 0; i < 9; ++i)
                EXPECT_LT(std::abs(j.e[i]), T(3)) << describe(d) << " angle " << double(a);
        }
    }
}

TYPED_TEST(Lie, jacobian_inverse_is_finite_at_pi_and_grows_near_two_pi) {
    using T = TypeParam;
    const vec3<T> axis = normalize(vec3<T>{T(1), T(-2), T(3)});
    // At π the Φ² coefficient is 1/π²: J_l⁻¹(π·n) = I − (π/2)[n]× + (nnᵀ − I).
    const vec3<T> v = pi<T> * axis;
    const mat3<T> expected =
        mat3<T>::identity() - T(0.5) * hat(v) + (T(1) / (pi<T> * pi<T>)) * (hat(v) * hat(v));
    EXPECT_LE(matrix_error(left_jacobian_inverse(v), expected), 4.0);
    // Near 2π it grows like 2π/δ, and J·J⁻¹ stays I relative to the size of J⁻¹.
    for (const long double delta : {1e-2L, 1e-4L}) {
        const vec3<T> w = static_cast<T>(6.2831853071795864769L - delta) * axis;
        const mat3<T> inv = left_jacobian_inverse(w);
        T biggest = T(0);
        for (int i = 0; i < 9; ++i)
            biggest = gyro_test::nan_max(biggest, std::abs(inv.e[i]));
        EXPECT_GT(biggest, static_cast<T>(1.0L / delta));
        EXPECT_LE(matrix_error(left_jacobian(w) * inv, mat3<T>::identity(), inv), 8.0);
    }
}

TYPED_TEST(Lie, nan_in_gives_nan_out) {
    using T = TypeParam;
    const T n = std::numeric_limits<T>::quiet_NaN();
    for (const vec3<T>& v : {vec3<T>{n, T(0), T(0)}, vec3<T>{T(0.5), T(0), n}}) {
        EXPECT_TRUE(std::isnan(left_jacobian(v)(1, 1)));
        EXPECT_TRUE(std::isnan(right_jacobian(v)(2, 2)));
        EXPECT_TRUE(std::isnan(left_jacobian_inverse(v)(0, 0)));
        EXPECT_TRUE(std::isnan(right_jacobian_inverse(v)(1, 1)));
    }
}

// ---- SE(3) ---------------------------------------------------------------------------------------
// exp/log against the reference (support/rigid_reference.hpp), the laws exp∘log = id up to π,
// adjoint conjugation and sclerp = constant twist, and the 6×6 Jacobians against Richardson
// differences of the reference exp/log. Errors in ε of max(1, ‖v‖) (translations) or radians.

template <class T> class LieSE3 : public ::testing::Test {};
TYPED_TEST_SUITE(LieSE3, Scalars, );

template <class T> std::vector<twist<T>> se3_samples() {
    std::vector<twist<T>> out;
    const auto lin = random_vectors<T>(64, 61, -1, 1);
    std::size_t k = 0;
    for (const vec3<T>& w : angle_samples<T>(false)) {
        if (!(length(w) <= pi<T>)) continue;
        out.push_back({w, lin[k++ % lin.size()]});
    }
    for (const vec3<T>& w : random_rotation_vectors<T>(property_cases(200), 62))
        out.push_back({w, lin[k++ % lin.size()]});
    return out;
}
template <class R> R component(rvec3<R> v, int i) { return i == 0 ? v.x : i == 1 ? v.y : v.z; }
template <class R> struct rtwist { rvec3<R> w, v; };
template <class R> rtwist<R> moved6(rtwist<R> x, int i, R t) {
    if (i < 3)
        x.w = moved(x.w, i, t);
    else
        x.v = moved(x.v, i - 3, t);
    return x;
}
template <class R> rtwist<R> rlog6(const rrigid<R>& r) {
    const auto p = rse3_log(r);
    return {p.first, p.second};
}
template <class R> rtwist<R> operator-(rtwist<R> a, rtwist<R> b) { return {a.w - b.w, a.v - b.v}; }
template <class R> rtwist<R> operator*(R s, rtwist<R> a) { return {s * a.w, s * a.v}; }
template <class T> rtwist<ref_t<T>> promote6(const twist<T>& x) {
    return {promote(x.angular), promote(x.linear)};
}
/// Column i of the SE(3) left (or right) Jacobian: d/dt log(exp(ξ + t·eᵢ)·exp(ξ)⁻¹) (or
/// exp(ξ)⁻¹·exp(ξ + t·eᵢ)), and of the inverses: d/dt log(exp(t·eᵢ)·exp(ξ)) (or exp(ξ)·exp(t·eᵢ)).
template <class R> rtwist<R> fd_se3_column(rtwist<R> x, int i, bool left, bool inverse_jac) {
    const rrigid<R> e = rse3_exp(x.w, x.v);
    return richardson<R>([&](R t) {
        if (inverse_jac) {
            const rtwist<R> d = moved6(rtwist<R>{{}, {}}, i, t);
            const rrigid<R> s = rse3_exp(d.w, d.v);
            return rlog6(left ? s * e : e * s);
        }
        const rtwist<R> m = moved6(x, i, t);
        const rrigid<R> s = rse3_exp(m.w, m.v);
        return rlog6(left ? s * inverse(e) : inverse(e) * s);
    });
}
template <class T>
double jacobian_error(const se3_jacobian<T>& j, const twist<T>& x, bool left, bool inverse_jac) {
    using R = ref_t<T>;
    const rtwist<R> rx = promote6(x);
    const R scale = rm::max_of(R(1), norm(rx.v));
    R worst = 0;
    for (int c = 0; c < 6; ++c) {
        const rtwist<R> col = fd_se3_column(rx, c, left, inverse_jac);
        for (int r = 0; r < 6; ++r) {
            const R ref = r < 3 ? component(col.w, r) : component(col.v, r - 3);
            worst = rm::max_of(worst, rm::abs(R(j(r, c)) - ref));
        }
    }
    return static_cast<double>(worst / (scale * R(epsilon<T>())));
}

TYPED_TEST(LieSE3, exp_and_log_are_exact_at_zero_rotation) {
    using T = TypeParam;
    const vec3<T> v{T(1), T(-2), T(0.5)};
    const gyro::rigid<T> e = exp(twist<T>{{}, v});
    EXPECT_EQ(e.rotation, quat<T>::identity());
    EXPECT_EQ(e.translation, v);
    EXPECT_EQ(exp(twist<T>{}), gyro::rigid<T>::identity());
    const twist<T> l = log(gyro::rigid<T>::from_rotation_translation({}, v));
    EXPECT_EQ(l.angular, vec3<T>{});
    EXPECT_EQ(l.linear, v);
    const se3_jacobian<T> j = left_jacobian(twist<T>{{}, v});
    EXPECT_EQ(j.diagonal, mat3<T>::identity());
    EXPECT_EQ(j.lower, T(0.5) * hat(v));
    EXPECT_EQ(left_jacobian_inverse(twist<T>{{}, v}).lower, T(-0.5) * hat(v));
}

TYPED_TEST(LieSE3, exp_and_log_match_the_reference_and_invert_each_other_up_to_pi) {
    using T = TypeParam;
    auto se = make_stats<T>("SE(3) exp translation / max(1, |v|)");
    auto sl = make_stats<T>("SE(3) log linear / max(1, |t|)");
    for (const twist<T>& x : se3_samples<T>()) {
        const gyro::rigid<T> e = exp(x);
        const twist<T> l = log(e);
        const T scale = std::max(T(1), length(x.linear));
        EXPECT_TRUE(same_rigid(exp(l), e, tol<T>(16)));
        if (length(x.angular) < pi<T> - T(1e-3)) {
            EXPECT_LE(length(l.angular - x.angular), tol<T>(8) * std::max(T(1), length(x.angular)));
            EXPECT_LE(length(l.linear - x.linear), tol<T>(32) * scale);
        }
        if constexpr (have_reference<T>) {
            using R = ref_t<T>;
            const rrigid<R> re = rse3_exp(promote(x.angular), promote(x.linear));
            const auto err = rigid_error(e, re, R(scale));
            EXPECT_LE(err.first, 4.0);
            se.add(err.second);
            const auto rl = rse3_log(promote(e));
            const R ls = rm::max_of(R(1), norm(promote(e.translation)));
            sl.add(
                static_cast<double>(norm(promote(l.linear) - rl.second) / (ls * R(epsilon<T>()))));
        }
    }
    if constexpr (have_reference<T>) {
        expect_within(se, 4.0);
        expect_within(sl, 8.0);
    }
}

TYPED_TEST(LieSE3, log_of_half_turns_and_tiny_rotations_round_trips) {
    using T = TypeParam;
    const vec3<T> t{T(0.5), T(2), T(-1)};
    for (const quat<T>& q : edge_unit_quats<T>()) {
        const gyro::rigid<T> r = gyro::rigid<T>::from_rotation_translation(q, t);
        const twist<T> l = log(r);
        EXPECT_LE(length(l.angular), pi<T> * (T(1) + tol<T>(2)));
        EXPECT_TRUE(same_rigid(exp(l), r, tol<T>(16)));
        // q and −q: the same twist.
        const twist<T> n = log(gyro::rigid<T>::from_rotation_translation(-q, t));
        EXPECT_EQ(n.angular, l.angular);
        EXPECT_EQ(n.linear, l.linear);
    }
}

TYPED_TEST(LieSE3, adjoint_conjugates_and_sclerp_is_a_constant_twist) {
    using T = TypeParam;
    const auto qs = random_unit_quats<T>(64, 63);
    const auto ts = random_vectors<T>(64, 64, -1, 1);
    const auto xs = se3_samples<T>();
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const gyro::rigid<T> m = gyro::rigid<T>::from_rotation_translation(qs[i], ts[i]);
        const twist<T>& x = xs[i % xs.size()];
        const T scale = T(1) + length(m.translation) + length(x.linear);
        EXPECT_TRUE(same_rigid(m * exp(x) * inverse(m), exp(adjoint(m, x)), tol<T>(32) * scale));
        const gyro::rigid<T> r = exp(x);
        for (const T s : {T(0.25), T(0.5), T(0.75)})
            EXPECT_TRUE(same_rigid(sclerp(gyro::rigid<T>::identity(), r, s), exp(s * log(r)),
                                   tol<T>(32) * scale));
    }
}

TYPED_TEST(LieSE3, jacobians_have_their_symmetries_and_invert_each_other) {
    using T = TypeParam;
    for (const twist<T>& x : se3_samples<T>()) {
        const se3_jacobian<T> jl = left_jacobian(x), jr = right_jacobian(x);
        const se3_jacobian<T> ml = left_jacobian(-x);
        EXPECT_EQ(jr.diagonal, ml.diagonal);
        EXPECT_EQ(jr.lower, ml.lower);
        EXPECT_EQ(right_jacobian_inverse(x).lower, left_jacobian_inverse(-x).lower);
        const T scale = std::max(T(1), length(x.linear));
        for (const se3_jacobian<T>& p :
             {jl * left_jacobian_inverse(x), jr * right_jacobian_inverse(x)})
            for (int r = 0; r < 6; ++r)
                for (int c = 0; c < 6; ++c)
                    EXPECT_LE(std::fabs(p(r, c) - (r == c ? T(1) : T(0))), tol<T>(32) * scale)
                        << r << "," << c;
        const twist<T> d = jl * x; // J_l(ξ)·ξ = ξ
        EXPECT_LE(length(d.angular - x.angular), tol<T>(8) * (T(1) + length(x.angular)));
        EXPECT_LE(length(d.linear - x.linear), tol<T>(16) * scale * (T(1) + length(x.angular)));
    }
}

TYPED_TEST(LieSE3, jacobians_match_finite_differences_of_the_reference) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        auto st = make_stats<T>("SE(3) Jacobians vs finite differences, entry / max(1, |v|)");
        const auto xs = se3_samples<T>();
        for (std::size_t i = 0; i < xs.size(); i += 8) {
            const twist<T>& x = xs[i];
            if (!(length(x.angular) < pi<T> - T(0.01))) continue; // log is continuous below π
            st.add(jacobian_error(left_jacobian(x), x, true, false));
            st.add(jacobian_error(right_jacobian(x), x, false, false));
            st.add(jacobian_error(left_jacobian_inverse(x), x, true, true));
            st.add(jacobian_error(right_jacobian_inverse(x), x, false, true));
        }
        expect_within(st, 16.0 * fd_bound<T>() / 3.0);
    }
}

TYPED_TEST(LieSE3, nan_in_gives_nan_out) {
    using T = TypeParam;
    const T n = std::numeric_limits<T>::quiet_NaN();
    const twist<T> x{{n, T(0), T(0)}, {T(1), T(0), T(0)}};
    EXPECT_TRUE(std::isnan(exp(x).rotation.w));
    EXPECT_TRUE(std::isnan(left_jacobian(x)(4, 0)));
    EXPECT_TRUE(std::isnan(left_jacobian_inverse(x)(4, 0)));
    const twist<T> y{{T(0), T(0), T(0)}, {n, T(0), T(0)}};
    EXPECT_TRUE(std::isnan(exp(y).translation.x));
    const gyro::rigid<T> r = gyro::rigid<T>::from_rotation_translation({}, {n, T(0), T(0)});
    EXPECT_TRUE(std::isnan(log(r).linear.x));
}

} // namespace
