// gyro's quaternions value for value against GLM 0.9.9.8 (float and double, 10⁴ random unit
// quaternions plus the hard cases of docs/targets.md). The conversions (support/glm_compat.hpp) assign
// components by name: GLM's constructor takes (w, x, y, z), its storage is x, y, z, w.
//
// Where both compute the same formula the results must agree to a few ε. Where gyro deliberately
// differs (docs/targets.md) both are measured against the higher-precision reference, the two summaries
// are printed side by side, and the test asserts that gyro is at least as accurate as GLM and meets
// the docs/targets.md target. Each such test names GLM's defect in a comment.
#include <gyro/batch.hpp>
#include <gyro/quat.hpp>

#include "support/compare.hpp"
#include "support/contraction.hpp"
#include "support/glm_compat.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::mat3;
using gyro::quat;
using gyro::vec3;

template <class T> class QuatGlm : public ::testing::Test {};
using glm_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(QuatGlm, glm_types, );

constexpr std::size_t cases = 10000;

template <class T> std::vector<quat<T>> inputs(std::uint64_t seed) {
    auto qs = random_unit_quats<T>(cases, seed);
    for (const auto& q : edge_unit_quats<T>())
        qs.push_back(q);
    return qs;
}
/// max(|Δw|, ‖Δu‖/‖u_ref‖) in ε (see quat_checks.hpp): relative for the vector part.
template <class T, class R> double unit_quat_error(quat<T> q, rquat<R> r) {
    const rquat<R> p = promote(q);
    const R du = norm(vec_part(p) - vec_part(r));
    const R rel = du == 0 ? R(0) : du / relative_floor<T>(norm(vec_part(r)));
    return in_eps<T>(rm::max_of(rm::abs(p.w - r.w), rel));
}
/// Prints both summaries; gyro must meet `target` and be no worse than GLM.
inline void expect_gyro_at_least_as_accurate(const error_stats& gyro_st, const error_stats& glm_st,
                                             double target) {
    gyro_st.print();
    glm_st.print();
    EXPECT_TRUE(gyro_st.within(target)) << gyro_st.summary() << "\n  target " << target;
    EXPECT_LE(gyro_st.max(), glm_st.max()) << gyro_st.summary() << "\n  " << glm_st.summary();
}

TYPED_TEST(QuatGlm, the_conversion_helpers_put_w_where_glm_expects_it) {
    using T = TypeParam;
    const glm_quat<T> g(T(4), T(1), T(2), T(3)); // GLM: (w, x, y, z)
    EXPECT_EQ(g.w, T(4));
    EXPECT_EQ(g.x, T(1));
    const quat<T> q = from_glm(g);
    EXPECT_EQ(q, quat<T>::from_wxyz(4, 1, 2, 3));
    EXPECT_EQ(from_glm(to_glm(q)), q);
    // Same memory layout: x, y, z, w.
    EXPECT_EQ(&g.w - &g.x, 3);
    EXPECT_EQ(&q.w - &q.x, 3);
    const mat3<T> m = mat3<T>::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 9);
    const glm_mat3<T> gm = to_glm(m);
    EXPECT_EQ(gm[0][1], T(4)); // GLM: [column][row]
    EXPECT_EQ(from_glm(gm), m);
}

TYPED_TEST(QuatGlm, product_matches_glm_to_target) {
    using T = TypeParam;
    const auto as = inputs<T>(101), bs = random_unit_quats<T>(as.size(), 102);
    std::size_t identical = 0;
    for (std::size_t i = 0; i < as.size(); ++i) {
        const quat<T> mine = as[i] * bs[i], theirs = from_glm(to_glm(as[i]) * to_glm(bs[i]));
        // w and x are summed in the same order (bit-identical); y and z in another.
        // (To an ulp where the compiler fuses multiply-adds: support/contraction.hpp.)
        EXPECT_TRUE(equal_up_to_contraction(mine.w, theirs.w, tol<T>(2)));
        EXPECT_TRUE(equal_up_to_contraction(mine.x, theirs.x, tol<T>(2)));
        EXPECT_LE(max_abs_diff(mine, theirs), tol<T>(2))
            << describe(as[i]) << " " << describe(bs[i]);
        identical += mine == theirs;
    }
    std::printf("[gyro-glm] product %s: %zu of %zu bit-identical\n", type_name<T>(), identical,
                as.size());
}

TYPED_TEST(QuatGlm, batch_multiply_matches_glm_products_to_target) {
    using T = TypeParam;
    for (const std::size_t n :
         {std::size_t(1), std::size_t(7), std::size_t(64), std::size_t(1001)}) {
        const auto as = random_unit_quats<T>(n, 103 + n), bs = random_unit_quats<T>(n, 104 + n);
        std::vector<quat<T>> out(n);
        gyro::multiply(as.data(), bs.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            const quat<T> theirs = from_glm(to_glm(as[i]) * to_glm(bs[i]));
            EXPECT_LE(max_abs_diff(out[i], theirs), tol<T>(2))
                << "n=" << n << " i=" << i << " " << describe(as[i]) << " " << describe(bs[i]);
        }
    }
}

TYPED_TEST(QuatGlm, batch_elementwise_forms_match_glm_loops_to_the_single_call_bounds) {
    // The array forms against GLM's per-element calls, with the bounds of the single-value GLM
    // tests above and in interpolate_glm_test.cpp: normalize 2ε (q/n vs q·(1/n)), to_matrix 3ε
    // (mat3_cast's reduced diagonal), conjugate exactly, slerp within 8ε in angle away from
    // a·b ≈ 0 (where both arcs are shortest), nlerp within 4ε of normalize(lerp(a, ±b, t)) (the
    // lerp in the same order, then q/n vs q·(1/n)).
    using T = TypeParam;
    for (const std::size_t n :
         {std::size_t(1), std::size_t(7), std::size_t(64), std::size_t(1001)}) {
        const auto as = random_unit_quats<T>(n, 111 + n), bs = random_unit_quats<T>(n, 112 + n);
        std::vector<quat<T>> out(n), drifted(n);
        std::vector<mat3<T>> ms(n);
        std::vector<T> ts(n);
        for (std::size_t i = 0; i < n; ++i) {
            drifted[i] = as[i] * T(1.0625);
            ts[i] = T(i % 11) / T(10);
        }
        gyro::normalize(drifted.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_LE(max_abs_diff(out[i], from_glm(glm::normalize(to_glm(drifted[i])))), tol<T>(2))
                << "normalize n=" << n << " i=" << i;
        gyro::conjugate(as.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_EQ(out[i], from_glm(glm::conjugate(to_glm(as[i])))) << "n=" << n << " i=" << i;
        gyro::to_matrix(as.data(), ms.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_LE(max_abs_diff(ms[i], from_glm(glm::mat3_cast(to_glm(as[i])))), tol<T>(3))
                << "to_matrix n=" << n << " i=" << i;
        gyro::slerp(as.data(), bs.data(), ts.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            if (std::fabs(gyro::dot(as[i], bs[i])) <= tol<T>(4)) continue;
            const quat<T> g = from_glm(glm::slerp(to_glm(as[i]), to_glm(bs[i]), ts[i]));
            EXPECT_LE(gyro::angle(out[i], g), tol<T>(8)) << "slerp n=" << n << " i=" << i;
        }
        gyro::nlerp(as.data(), bs.data(), ts.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            const glm_quat<T> a = to_glm(as[i]), b = to_glm(bs[i]);
            const glm_quat<T> g =
                glm::normalize(glm::lerp(a, glm::dot(a, b) < T(0) ? -b : b, ts[i]));
            EXPECT_LE(max_abs_diff(out[i], from_glm(g)), tol<T>(4))
                << "nlerp n=" << n << " i=" << i;
        }
    }
}

TYPED_TEST(QuatGlm, conjugate_dot_length_and_inverse_match_glm) {
    using T = TypeParam;
    for (const auto& q : inputs<T>(103)) {
        const glm_quat<T> g = to_glm(q);
        EXPECT_EQ(gyro::conjugate(q), from_glm(glm::conjugate(g)));
        // Same pairing, (ww + xx) + (yy + zz), and q̄ / ‖q‖² in both: the same bits, or a rounding
        // or two apart where the compiler fuses multiply-adds (support/contraction.hpp).
        const T n2 = glm::dot(g, g);
        EXPECT_TRUE(equal_up_to_contraction(gyro::dot(q, q), n2, tol<T>(3) * n2));
        EXPECT_TRUE(
            equal_up_to_contraction(gyro::norm(q), glm::length(g), tol<T>(2) * glm::length(g)));
        EXPECT_TRUE(equal_up_to_contraction(gyro::inverse(q), from_glm(glm::inverse(g)),
                                            tol<T>(4) / glm::length(g)));
    }
}

TYPED_TEST(QuatGlm, inverse_and_length_of_huge_quaternions_do_not_overflow_unlike_glm) {
    using T = TypeParam;
    // GLM's length and inverse square the components: 1e30 in float (1e200 in double) overflows to
    // a length of ∞ and an inverse of 0. gyro rescales.
    const T big = static_cast<T>(huge_scale<T>());
    const quat<T> q = quat<T>::from_wxyz(big, -big, big, big);
    EXPECT_TRUE(std::isinf(glm::length(to_glm(q))));
    EXPECT_EQ(from_glm(glm::inverse(to_glm(q))).w, T(0));
    EXPECT_EQ(gyro::norm(q), T(2) * big);
    GYRO_EXPECT_NEAR(gyro::inverse(q).w * big, T(0.25), tol<T>(1));
}

TYPED_TEST(QuatGlm, normalize_matches_glm_and_zero_gives_nan_where_glm_gives_the_identity) {
    using T = TypeParam;
    auto qs = random_unit_quats<T>(cases, 104);
    const auto ss = random_scalars<T>(qs.size(), -3, 3, 105);
    auto st = make_stats<T>("gyro normalize |‖n‖−1|"),
         st_glm = make_stats<T>("GLM normalize |‖n‖−1|");
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const quat<T> q = qs[i] * static_cast<T>(std::pow(10.0L, static_cast<long double>(ss[i])));
        const quat<T> mine = gyro::normalize(q), theirs = from_glm(glm::normalize(to_glm(q)));
        EXPECT_LE(max_abs_diff(mine, theirs), tol<T>(2)) << describe(q); // q/n vs q·(1/n)
        st.add(in_eps<T>(rm::abs(norm(promote(mine)) - 1)));
        st_glm.add(in_eps<T>(rm::abs(norm(promote(theirs)) - 1)));
    }
    expect_gyro_at_least_as_accurate(st, st_glm, targets<T>::unit_norm);
    // GLM defect: normalize(0) returns the identity, a silent plausible rotation; gyro's is NaN.
    EXPECT_EQ(from_glm(glm::normalize(to_glm(quat<T>::from_wxyz(0, 0, 0, 0)))),
              quat<T>::identity());
    EXPECT_TRUE(std::isnan(gyro::normalize(quat<T>::from_wxyz(0, 0, 0, 0)).w));
}

TYPED_TEST(QuatGlm, rotate_matches_glm_q_times_v_and_is_at_least_as_accurate) {
    using T = TypeParam;
    // GLM's q * v is the two-cross-product form v + 2(w (u×v) + u×(u×v)); gyro evaluates the
    // matrix rows (quat.hpp explains why: the two-cross form reaches 3.6ε near half turns).
    const auto qs = inputs<T>(106);
    const auto vs = random_vectors<T>(qs.size(), 107, -2, 2);
    auto st = make_stats<T>("gyro rotate vs q(0,v)q̄ /‖v‖"),
         st_glm = make_stats<T>("GLM q*v vs q(0,v)q̄ /‖v‖");
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const vec3<T> mine = gyro::rotate(qs[i], vs[i]),
                      theirs = from_glm(to_glm(qs[i]) * to_glm(vs[i]));
        EXPECT_LE(max_abs_diff(mine, theirs), tol<T>(6) * gyro::length(vs[i])) << describe(qs[i]);
        const auto ref = rotate_by_product(promote(qs[i]), promote(vs[i]));
        const auto nv = norm(promote(vs[i]));
        st.add(in_eps<T>(norm(promote(mine) - ref), nv));
        st_glm.add(in_eps<T>(norm(promote(theirs) - ref), nv));
    }
    expect_gyro_at_least_as_accurate(st, st_glm, targets<T>::rotate);
}

TYPED_TEST(QuatGlm, to_matrix_matches_mat3_cast_and_is_at_least_as_orthonormal) {
    using T = TypeParam;
    // GLM's mat3_cast uses the reduced diagonal 1 − 2(y² + z²), which is the rotation matrix only
    // for an exactly unit q; gyro's non-reduced w² + x² − y² − z² is exact for any q (‖q‖² R) and
    // rounds its entries more finely near ±1.
    auto st_ortho = make_stats<T>("gyro to_matrix max|RᵀR−I|"),
         glm_ortho = make_stats<T>("GLM mat3_cast max|RᵀR−I|");
    auto st_rot = make_stats<T>("gyro to_matrix entries vs R(q/‖q‖)"),
         glm_rot = make_stats<T>("GLM mat3_cast entries vs R(q/‖q‖)");
    for (const auto& q : inputs<T>(108)) {
        const mat3<T> mine = gyro::to_matrix(q), theirs = from_glm(glm::mat3_cast(to_glm(q)));
        EXPECT_LE(max_abs_diff(mine, theirs), tol<T>(3)) << describe(q);
        st_ortho.add(in_eps<T>(orthonormality_defect(promote(mine))));
        glm_ortho.add(in_eps<T>(orthonormality_defect(promote(theirs))));
        const auto r = to_rotation_matrix(promote(q));
        st_rot.add(max_entry_error_in_eps(mine, r));
        glm_rot.add(max_entry_error_in_eps(theirs, r));
    }
    expect_gyro_at_least_as_accurate(st_ortho, glm_ortho, targets<T>::orthonormality);
    expect_gyro_at_least_as_accurate(st_rot, glm_rot, targets<T>::matrix_entries);
}

TYPED_TEST(QuatGlm, to_quat_matches_quat_cast_up_to_sign_and_is_at_least_as_accurate) {
    using T = TypeParam;
    // GLM's quat_cast picks the largest of 4w², 4x², 4y², 4z² too, but does not renormalize and
    // returns either sign; gyro returns the canonical w ≥ 0.
    auto st = make_stats<T>("gyro to_quat vs polar(R)"),
         st_glm = make_stats<T>("GLM quat_cast vs polar(R)");
    for (const auto& q : inputs<T>(109)) {
        const mat3<T> m = round_to<T>(to_rotation_matrix(promote(q)));
        const quat<T> mine = gyro::to_quat(m), theirs = from_glm(glm::quat_cast(to_glm(m)));
        EXPECT_GE(mine.w, T(0));
        EXPECT_TRUE(gyro::same_rotation(mine, gyro::normalize(theirs), tol<T>(8))) << describe(m);
        const auto ref = to_quat(promote(m));
        st.add(in_eps<T>(rotation_distance(mine, ref)));
        st_glm.add(in_eps<T>(rotation_distance(promote(theirs), ref)));
    }
    st.print();
    st_glm.print();
    EXPECT_TRUE(st.within(targets<T>::to_quat)) << st.summary();
    // Not asserted ≤ GLM: without the final normalize GLM's norm drifts but its direction is as good.
}

TYPED_TEST(QuatGlm, angle_is_at_least_as_accurate_as_glm_whose_acos_quantizes_small_angles) {
    using T = TypeParam;
    // GLM: asin(‖u‖)·2 for |w| > cos ½, else acos(w)·2 — acos loses half the digits near w = ±1
    // and returns angles in [0, 2π) (the long way round for w < 0). gyro: 2·atan2(‖u‖, |w|) in [0, π].
    auto qs = inputs<T>(110);
    for (const long double t : {1e-2L, 1e-4L, 1e-6L, 1e-9L})
        for (const auto& a : mixed_axes())
            qs.push_back(detail::half_angle_quat<T>(a, std::cos(t / 2), std::sin(t / 2)));
    auto st = make_stats<T>("gyro angle(q)", "ulp"), st_glm = make_stats<T>("GLM angle(q)", "ulp");
    for (const auto& q : qs) {
        const quat<T> c = gyro::detail::canonical(q); // GLM's angle is the rotation angle for w ≥ 0
        const auto ref = angle(promote(c));
        const T mine = gyro::angle(c), theirs = glm::angle(to_glm(c));
        EXPECT_LE(std::fabs(mine - theirs), tol<T>(3) * gyro_test::nan_max(T(1), mine))
            << describe(q);
        st.add(ulp_error(mine, ref), [&] { return describe(q); });
        st_glm.add(ulp_error(theirs, ref), [&] { return describe(q); });
    }
    expect_gyro_at_least_as_accurate(st, st_glm, targets<T>::angle_ulp);
}

TYPED_TEST(QuatGlm, the_axis_is_at_least_as_accurate_as_glm_axis) {
    using T = TypeParam;
    // GLM's axis(q) = u/√(1 − w²): 1 − w² cancels for small angles (w ≈ 1), so the axis of a tiny
    // rotation comes out with few correct digits (or as (0, 0, 1) once w rounds to 1). gyro's axis
    // is normalize(u) (what to_axis_angle returns, up to the sign convention).
    auto qs = inputs<T>(111);
    for (const long double t : {1e-2L, 1e-3L, 1e-4L, 1e-5L})
        for (const auto& a : mixed_axes())
            qs.push_back(detail::half_angle_quat<T>(a, std::cos(t / 2), std::sin(t / 2)));
    auto st = make_stats<T>("gyro normalize(u) as axis"), st_glm = make_stats<T>("GLM axis(q)");
    for (const auto& q : qs) {
        if (q.x == 0 && q.y == 0 && q.z == 0) continue; // no axis
        const auto u = vec_part(promote(q));
        const auto ref = (1 / norm(u)) * u;
        st.add(in_eps<T>(norm(promote(gyro::normalize(q.vec())) - ref)),
               [&] { return describe(q); });
        st_glm.add(in_eps<T>(norm(promote(from_glm(glm::axis(to_glm(q)))) - ref)),
                   [&] { return describe(q); });
    }
    expect_gyro_at_least_as_accurate(st, st_glm, 2);
}

TYPED_TEST(QuatGlm, exp_of_pure_quaternions_matches_glm_except_below_its_cutoff) {
    using T = TypeParam;
    // GLM's exp ignores w (it is exp of the pure part only) and returns the identity for ‖u‖ < ε,
    // dropping the whole vector part of a tiny rotation. gyro: e^w (cos‖u‖, sinc‖u‖ · u).
    auto vs = random_rotation_vectors<T>(cases, 112, 1.5L);
    for (const long double n : {1e-6L, 1e-7L, 1e-8L, 1e-12L, 1e-20L})
        for (const auto& a : mixed_axes())
            vs.push_back(
                {static_cast<T>(n * a.x), static_cast<T>(n * a.y), static_cast<T>(n * a.z)});
    auto st = make_stats<T>("gyro exp((0,u))", "ulp"),
         st_glm = make_stats<T>("GLM exp((0,u))", "ulp");
    for (const auto& v : vs) {
        const quat<T> p = quat<T>::from_scalar_vector(T(0), v);
        const quat<T> mine = gyro::exp(p), theirs = from_glm(glm::exp(to_glm(p)));
        if (gyro::length(v) >= gyro::epsilon<T>()) {
            EXPECT_LE(max_abs_diff(mine, theirs), tol<T>(4)) << describe(v);
        }
        const auto ref = exp(promote(p));
        st.add(unit_quat_error(mine, ref), [&] { return describe(v); });
        st_glm.add(unit_quat_error(theirs, ref), [&] { return describe(v); });
    }
    expect_gyro_at_least_as_accurate(st, st_glm, targets<T>::exp_log_ulp);
}

TYPED_TEST(QuatGlm, log_of_unit_quaternions_matches_glm_except_below_its_cutoff) {
    using T = TypeParam;
    // GLM's log returns (ln w, 0, 0, 0) for ‖u‖ < ε: the vector part (half the rotation vector) of a
    // tiny rotation is lost. gyro: (ln‖q‖, atan2(‖u‖, w)/‖u‖ · u) for every size.
    auto qs = inputs<T>(113);
    for (const long double t : {1e-6L, 1e-7L, 1e-8L, 1e-12L})
        for (const auto& a : mixed_axes())
            qs.push_back(detail::half_angle_quat<T>(a, std::cos(t / 2), std::sin(t / 2)));
    auto st = make_stats<T>("gyro log(q) vector part", "ulp"),
         st_glm = make_stats<T>("GLM log(q) vector part", "ulp");
    for (const auto& q : qs) {
        if (q.w <= T(0) && q.x == 0 && q.y == 0 && q.z == 0)
            continue; // GLM: ∞ for w = 0, π axis for w < 0
        const quat<T> mine = gyro::log(q), theirs = from_glm(glm::log(to_glm(q)));
        if (gyro::length(q.vec()) >= gyro::epsilon<T>()) {
            EXPECT_LE(max_abs_diff(mine, theirs), tol<T>(8)) << describe(q);
        }
        const auto ref = log(promote(q));
        st.add(relative_error_in_eps(mine.vec(), vec_part(ref)), [&] { return describe(q); });
        st_glm.add(relative_error_in_eps(theirs.vec(), vec_part(ref)), [&] { return describe(q); });
    }
    expect_gyro_at_least_as_accurate(st, st_glm, targets<T>::exp_log_ulp);
}

TYPED_TEST(QuatGlm, pow_matches_glm_except_where_its_cutoffs_drop_the_rotation) {
    using T = TypeParam;
    // GLM's pow returns the identity for |t| < ε and, for ‖u‖² < ε (‖u‖ < 3.5e-4 in float,
    // 1.5e-8 in double), (w^t, 0, 0, 0): the rotation of a small q disappears. gyro: ‖q‖^t (cos tφ,
    // sin tφ · u/‖u‖) for every size.
    auto qs = inputs<T>(114);
    for (const long double t : {1e-3L, 1e-4L, 1e-6L, 1e-9L})
        for (const auto& a : mixed_axes())
            qs.push_back(detail::half_angle_quat<T>(a, std::cos(t / 2), std::sin(t / 2)));
    const auto ts = random_scalars<T>(qs.size(), 0.1L, 1, 115);
    auto st = make_stats<T>("gyro pow(q,t), w>0, 0.1≤t≤1"),
         st_glm = make_stats<T>("GLM pow(q,t), w>0, 0.1≤t≤1");
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const quat<T> q = gyro::detail::canonical(qs[i]);
        const quat<T> mine = gyro::pow(q, ts[i]), theirs = from_glm(glm::pow(to_glm(q), ts[i]));
        if (q.x * q.x + q.y * q.y + q.z * q.z >= gyro::epsilon<T>()) {
            EXPECT_LE(max_abs_diff(mine, theirs), tol<T>(16)) << describe(q) << " t=" << ts[i];
        }
        const auto ref = pow(promote(q), promote(ts[i]));
        st.add(unit_quat_error(mine, ref), [&] { return describe(q); });
        st_glm.add(unit_quat_error(theirs, ref), [&] { return describe(q); });
    }
    expect_gyro_at_least_as_accurate(st, st_glm, 4);
}

} // namespace
