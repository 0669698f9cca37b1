// Edge cases of estimate.hpp and mrp.hpp: empty, zero-weight, NaN and infinite data; one pair,
// collinear, antiparallel and cancelling sets; single points; identical and NaN rotations for the
// averages; empty groups; identity, half turns, zero and non-finite input for MRPs and Gibbs
// vectors — one test per row of docs/edge_cases.md.
#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gyro/construct.hpp>
#include <gyro/estimate.hpp>
#include <gyro/mrp.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeEstimate : public ::testing::Test {};
template <class T> class EdgeMrp : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeEstimate, Scalars, );
TYPED_TEST_SUITE(EdgeMrp, Scalars, );

template <class T> bool all_nan_alignment(const alignment<T>& a) {
    return all_nan(a.rotation) && std::isnan(a.rssd) && all_nan(a.sensitivity);
}
template <class T> T distance(quat<T> a, quat<T> b) { return angle(normalize(a), normalize(b)); }

// ---- align --------------------------------------------------------------------------------------
TYPED_TEST(EdgeEstimate, align_of_nothing_zero_weights_or_nan_is_all_nan) {
    using T = TypeParam;
    const vec3<T> f[2] = {{1, 0, 0}, {0, 1, 0}}, t[2] = {{0, 1, 0}, {-1, 0, 0}};
    EXPECT_TRUE(all_nan_alignment(align<T>(nullptr, nullptr, 0)));
    const T zero[2] = {T(0), T(0)};
    EXPECT_TRUE(all_nan_alignment(align(f, t, zero, 2)));
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
        vec3<T> fb[2] = {f[0], f[1]};
        fb[1].y = bad;
        EXPECT_TRUE(all_nan_alignment(align(fb, t, 2)));
        EXPECT_TRUE(all_nan_alignment(align(t, fb, 2)));
    }
    // A NaN weight; two infinite weights (one is scipy's primary pair: EdgeEstimate below).
    const T wn[2] = {T(1), nan_v<T>()}, wi[2] = {inf_v<T>(), inf_v<T>()};
    EXPECT_TRUE(all_nan_alignment(align(f, t, wn, 2)));
    EXPECT_TRUE(all_nan_alignment(align(f, t, wi, 2)));
    EXPECT_TRUE(all_nan(align_rigid(f, t, wi, 2).rotation));
    EXPECT_TRUE(all_nan(align_rigid<T>(nullptr, nullptr, 0).translation));
    EXPECT_TRUE(all_nan(align_similarity<T>(nullptr, nullptr, 0).rotation));
    EXPECT_TRUE(std::isnan(align_similarity(f, t, zero, 2).scale));
}

TYPED_TEST(EdgeEstimate, align_with_one_infinite_weight_aligns_that_pair_exactly) {
    using T = TypeParam;
    // scipy's primary vector: from₀ goes exactly to to₀, the others are aligned as well as that
    // allows (the limit of a growing finite weight).
    const quat<T> q = normalize(Q<T>(T(0.2), T(0.7), T(-0.4), T(0.5)));
    const vec3<T> f[3] = {{1, 2, 3}, {-1, 0, 2}, {0, 3, -1}};
    vec3<T> t[3];
    for (int i = 0; i < 3; ++i)
        t[i] = rotate(q, f[i]);
    t[1] = t[1] + vec3<T>{T(0.1), T(-0.2), T(0.05)}; // noise on a secondary pair
    const T w[3] = {inf_v<T>(), T(1), T(2)};
    const alignment<T> a = align(f, t, w, 3);
    EXPECT_LE(max_diff(rotate(a.rotation, normalize(f[0])), normalize(t[0])), tol<T>(8));
    EXPECT_TRUE(all_nan(a.sensitivity));
    EXPECT_TRUE(std::isfinite(a.rssd));
    // The limit: a large finite weight gives nearly the same rotation.
    const T big[3] = {T(1) / std::sqrt(tol<T>(1)), T(1), T(2)};
    EXPECT_LE(distance(align(f, t, big, 3).rotation, a.rotation), T(64) * std::sqrt(tol<T>(1)));
    // Noise-free data: the rotation itself.
    const vec3<T> clean[3] = {rotate(q, f[0]), rotate(q, f[1]), rotate(q, f[2])};
    EXPECT_LE(distance(align(f, clean, w, 3).rotation, q), tol<T>(16));
    // A zero primary vector: NaN.
    const vec3<T> f0[2] = {{0, 0, 0}, {1, 0, 0}};
    EXPECT_TRUE(all_nan_alignment(align(f0, t, w, 2)));
}

TYPED_TEST(EdgeEstimate, align_of_one_pair_is_rotation_between_and_antiparallel_is_its_half_turn) {
    using T = TypeParam;
    const vec3<T> f{T(1), T(2), T(3)}, t{T(-2), T(0.5), T(1)};
    const alignment<T> a = align(&f, &t, 1);
    EXPECT_LE(distance(a.rotation, rotation_between(f, t)), tol<T>(4));
    EXPECT_TRUE(all_nan(a.sensitivity));
    EXPECT_LE(std::fabs(a.rssd - length(t - rotate(a.rotation, f))), tol<T>(16) * length(t));
    // x̂ → −x̂: rotation_between's documented half turn about z, exactly.
    const vec3<T> x{T(1), T(0), T(0)}, mx{T(-1), T(0), T(0)};
    const alignment<T> h = align(&x, &mx, 1);
    EXPECT_TRUE(h.rotation == Q<T>(0, 0, 0, 1));
    EXPECT_TRUE(same_bits(h.rssd, T(0)));
}

TYPED_TEST(EdgeEstimate, align_of_collinear_sets_is_the_shortest_arc_between_the_directions) {
    using T = TypeParam;
    const vec3<T> d{T(1), T(-2), T(2)}, e{T(0), T(3), T(4)};
    const vec3<T> f[3] = {d, T(2) * d, T(-1) * d}, t[3] = {e, T(2) * e, T(-1) * e};
    const alignment<T> a = align(f, t, 3);
    EXPECT_LE(distance(a.rotation, rotation_between(d, e)), tol<T>(4));
    EXPECT_TRUE(all_nan(a.sensitivity));
    // Antiparallel collinear sets: the same half turn as for one pair.
    const vec3<T> mf[2] = {d, T(4) * d}, mt[2] = {T(-1) * d, T(-4) * d};
    EXPECT_LE(distance(align(mf, mt, 2).rotation, rotation_between(d, T(-1) * d)), tol<T>(4));
}

TYPED_TEST(EdgeEstimate, align_of_zero_or_cancelling_vectors_is_the_identity) {
    using T = TypeParam;
    const vec3<T> z[2] = {{0, 0, 0}, {0, 0, 0}}, t[2] = {{1, 2, 3}, {0, 1, 0}};
    const alignment<T> a = align(z, t, 2);
    EXPECT_TRUE(same_bits(a.rotation, quat<T>::identity()));
    EXPECT_TRUE(all_nan(a.sensitivity));
    EXPECT_LE(std::fabs(a.rssd - std::sqrt(T(15))), tol<T>(4));
    // x̂ → ŷ and x̂ → −ŷ cancel: B = 0.
    const vec3<T> f2[2] = {{1, 0, 0}, {1, 0, 0}}, t2[2] = {{0, 1, 0}, {0, -1, 0}};
    EXPECT_TRUE(same_bits(align(f2, t2, 2).rotation, quat<T>::identity()));
    // A reflection-like set (z flipped): the minimizer nearest the identity is the identity.
    const vec3<T> f3[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                  t3[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
    EXPECT_LE(angle(align(f3, t3, 3).rotation), tol<T>(4));
}

TYPED_TEST(EdgeEstimate, align_ignores_zero_weight_pairs_and_denormal_or_huge_scales) {
    using T = TypeParam;
    const quat<T> q = normalize(Q<T>(T(0.3), T(-0.5), T(0.7), T(0.1)));
    vec3<T> f[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {5, -7, 1}}, t[4];
    for (int i = 0; i < 4; ++i)
        t[i] = rotate(q, f[i]);
    t[3] = vec3<T>{T(100), T(0), T(0)}; // a wild pair with weight 0
    const T w[4] = {T(1), T(1), T(1), T(0)};
    EXPECT_LE(distance(align(f, t, w, 4).rotation, q), tol<T>(8));
    // Scaling every vector by 2^±(max_exp/4) changes nothing but rssd's scale.
    const T k = pow2<T>(std::numeric_limits<T>::max_exponent / 4);
    for (const T s : {k, T(1) / k}) {
        vec3<T> fs[3], ts[3];
        for (int i = 0; i < 3; ++i) {
            fs[i] = s * f[i];
            ts[i] = s * t[i];
        }
        EXPECT_LE(distance(align(fs, ts, 3).rotation, q), tol<T>(8));
    }
}

TYPED_TEST(EdgeEstimate, align_rigid_and_similarity_of_one_point_are_a_pure_translation) {
    using T = TypeParam;
    const vec3<T> p{T(1), T(2), T(3)}, r{T(-4), T(0), T(0.5)};
    const rigid_alignment<T> a = align_rigid(&p, &r, 1);
    EXPECT_TRUE(same_bits(a.rotation, quat<T>::identity()));
    EXPECT_LE(max_diff(a.translation, r - p), tol<T>(8));
    const similarity_alignment<T> s = align_similarity(&p, &r, 1);
    EXPECT_TRUE(same_bits(s.rotation, quat<T>::identity()));
    EXPECT_TRUE(same_bits(s.scale, T(1)));
    EXPECT_LE(max_diff(s.translation, r - p), tol<T>(8));
    // Coincident to points: scale 0, the translation is that point.
    const vec3<T> f[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, t[3] = {r, r, r};
    const similarity_alignment<T> c = align_similarity(f, t, 3);
    EXPECT_TRUE(same_bits(c.scale, T(0)));
    EXPECT_LE(max_diff(c.translation, r), tol<T>(8));
}

// ---- averages -----------------------------------------------------------------------------------
TYPED_TEST(EdgeEstimate, geodesic_mean_and_median_of_nothing_zero_weights_or_nan_are_all_nan) {
    using T = TypeParam;
    EXPECT_TRUE(all_nan(geodesic_mean<T>(nullptr, 0)));
    EXPECT_TRUE(all_nan(geodesic_median<T>(nullptr, 0)));
    const quat<T> qs[3] = {quat<T>::identity(), normalize(Q<T>(1, 1, 0, 0)), Q<T>(0, 0, 1, 0)};
    const T zero[3] = {T(0), T(0), T(0)};
    EXPECT_TRUE(all_nan(geodesic_mean(qs, zero, 3)));
    EXPECT_TRUE(all_nan(geodesic_median(qs, zero, 3)));
    for (const T bad : {nan_v<T>(), inf_v<T>()}) {
        quat<T> b[3] = {qs[0], qs[1], qs[2]};
        b[1].y = bad;
        EXPECT_TRUE(all_nan(geodesic_mean(b, 3)));
        EXPECT_TRUE(all_nan(geodesic_median(b, 3)));
        const T w[3] = {T(1), bad, T(1)};
        EXPECT_TRUE(all_nan(geodesic_mean(qs, w, 3)));
        EXPECT_TRUE(all_nan(geodesic_median(qs, w, 3)));
    }
    // A zero quaternion among rotations is no rotation.
    const quat<T> z[2] = {Q<T>(0, 0, 0, 0), qs[1]};
    EXPECT_TRUE(all_nan(geodesic_mean(z, 2)));
    EXPECT_TRUE(all_nan(geodesic_median(z, 2)));
}

TYPED_TEST(EdgeEstimate, geodesic_mean_and_median_of_copies_are_the_canonical_copy_exactly) {
    using T = TypeParam;
    const quat<T> q = normalize(Q<T>(T(-0.2), T(0.4), T(-0.8), T(0.1)));
    const quat<T> qs[4] = {q, -q, q, -q};
    EXPECT_TRUE(same_bits(geodesic_mean(qs, 4), detail::canonical(q)));
    EXPECT_TRUE(same_bits(geodesic_median(qs, 4), detail::canonical(q)));
    // One input with weight, the others without: that input.
    const quat<T> mixed[3] = {q, Q<T>(0, 1, 0, 0), quat<T>::identity()};
    const T w[3] = {T(2), T(0), T(0)};
    EXPECT_TRUE(same_bits(geodesic_mean(mixed, w, 3), detail::canonical(q)));
    EXPECT_TRUE(same_bits(geodesic_median(mixed, w, 3), detail::canonical(q)));
}

TYPED_TEST(EdgeEstimate, geodesic_mean_of_rotations_spread_over_the_sphere_is_a_unit_quaternion) {
    using T = TypeParam;
    // Half turns about x, y, z and the identity (the tetrahedral group's first four): every point
    // is as good as any; the result is a defined unit quaternion, reached within the cap.
    const rotation_group<T> g = symmetry_group<T>(symmetry::tetrahedral);
    quat<T> qs[12];
    for (std::size_t i = 0; i < 12; ++i)
        qs[i] = g[i];
    for (const std::size_t n : {std::size_t(4), std::size_t(12)}) {
        const quat<T> m = geodesic_mean(qs, n), md = geodesic_median(qs, n);
        EXPECT_LE(unit_error(m), tol<T>(4));
        EXPECT_LE(unit_error(md), tol<T>(4));
        EXPECT_FALSE(m.w < T(0) || md.w < T(0));
    }
    // Two rotations a half turn apart (the identity and a half turn): a point of the geodesic
    // between them, a quarter turn from each.
    const quat<T> two[2] = {quat<T>::identity(), Q<T>(0, 0, 0, 1)};
    EXPECT_LE(std::fabs(angle(geodesic_mean(two, 2)) - half_pi<T>), tol<T>(16));
}

// ---- groups -------------------------------------------------------------------------------------
TYPED_TEST(EdgeEstimate, symmetry_group_of_order_zero_is_empty_and_reduce_by_it_is_nan) {
    using T = TypeParam;
    const rotation_group<T> e(symmetry::cyclic, 0);
    EXPECT_EQ(e.size(), 0u);
    EXPECT_TRUE(all_nan(e[0]));
    const quat<T> q = normalize(Q<T>(1, 2, 3, 4));
    EXPECT_TRUE(all_nan(reduce(q, e)));
    EXPECT_TRUE(all_nan(reduce(e, q)));
    EXPECT_TRUE(all_nan(reduce(e, q, e)));
    const rotation_group<T> c1 = symmetry_group<T>(symmetry::cyclic, 1);
    EXPECT_TRUE(same_bits(reduce(q, c1), detail::canonical(q)));
    EXPECT_TRUE(same_bits(c1[5], quat<T>::identity())); // index beyond the group: the last element
}

TYPED_TEST(EdgeEstimate, reduce_of_nan_is_nan_and_of_a_group_element_is_the_identity) {
    using T = TypeParam;
    const rotation_group<T> o = symmetry_group<T>(symmetry::octahedral);
    EXPECT_TRUE(all_nan(reduce(Q<T>(nan_v<T>(), 0, 0, 0), o)));
    EXPECT_TRUE(all_nan(reduce(o, Q<T>(1, nan_v<T>(), 0, 0))));
    for (std::size_t i = 0; i < o.size(); ++i) {
        EXPECT_LE(angle(reduce(o[i], o)), tol<T>(4)) << i;
        EXPECT_LE(angle(reduce(o, -o[i])), tol<T>(4)) << i;
    }
}

// ---- MRPs and Gibbs vectors ---------------------------------------------------------------------
TYPED_TEST(EdgeMrp, mrp_of_the_identity_is_exactly_zero_and_of_zero_nan_or_infinity_is_nan) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(to_mrp(quat<T>::identity()), vec3<T>{0, 0, 0}));
    EXPECT_TRUE(same_bits(to_mrp(Q<T>(-7, 0, 0, 0)), vec3<T>{0, 0, 0}));
    EXPECT_TRUE(same_bits(from_mrp(vec3<T>{0, 0, 0}), quat<T>::identity()));
    EXPECT_TRUE(all_nan(to_mrp(Q<T>(0, 0, 0, 0))));
    for (const T bad : {nan_v<T>(), inf_v<T>(), -inf_v<T>()}) {
        EXPECT_TRUE(all_nan(to_mrp(Q<T>(1, bad, 0, 0))));
        EXPECT_TRUE(all_nan(to_mrp(Q<T>(bad, 0, 0, 0))));
        EXPECT_TRUE(all_nan(from_mrp(vec3<T>{0, bad, 0})));
    }
}

TYPED_TEST(EdgeMrp, mrp_of_a_half_turn_is_its_canonical_axis_and_shadow_sets_come_back_canonical) {
    using T = TypeParam;
    // w = ±0: p = the canonical axis (first non-zero component positive), ‖p‖ = 1.
    EXPECT_TRUE(same_bits(to_mrp(Q<T>(T(-0.0), T(-1), T(0), T(0))), vec3<T>{1, 0, 0}));
    EXPECT_TRUE(same_bits(to_mrp(Q<T>(T(0), T(0), T(-1), T(0))), vec3<T>{0, 1, 0}));
    EXPECT_TRUE(from_mrp(vec3<T>{0, 0, -1}) == Q<T>(0, 0, 0, 1));
    // A shadow set far out (‖p‖ = 1e30, max) is the rotation of −p/‖p‖²: nearly the identity.
    for (const T big : {T(1e30), max_v<T>()}) {
        const quat<T> q = from_mrp(vec3<T>{big, T(0), T(0)});
        EXPECT_FALSE(q.w < T(0));
        EXPECT_LE(unit_error(q), tol<T>(2));
        EXPECT_LE(angle(q), T(1e-20) + tol<T>(2));
    }
    // Denormal p: the exact small rotation (1, 2p).
    const quat<T> d = from_mrp(vec3<T>{denorm_v<T>(), T(0), T(0)});
    EXPECT_TRUE(same_bits(d, Q<T>(1, T(2) * denorm_v<T>(), 0, 0)));
}

TYPED_TEST(EdgeMrp, gibbs_of_a_half_turn_is_infinite_along_the_axis_and_from_gibbs_inverts_it) {
    using T = TypeParam;
    const T inf = inf_v<T>();
    EXPECT_TRUE(same_bits(to_gibbs(Q<T>(T(-0.0), T(0), T(-1), T(0))), vec3<T>{0, inf, 0}));
    EXPECT_TRUE(same_bits(to_gibbs(Q<T>(T(0), T(0.6), T(-0.8), T(0))), vec3<T>{inf, -inf, 0}));
    EXPECT_TRUE(from_gibbs(vec3<T>{0, inf, 0}) == Q<T>(0, 0, 1, 0));
    EXPECT_TRUE(from_gibbs(vec3<T>{0, 0, -inf}) == Q<T>(0, 0, 0, 1));
    EXPECT_LE(max_diff(from_gibbs(vec3<T>{inf, T(5), -inf}),
                       Q<T>(0, T(0.707106781186547524400844362104849039L), 0,
                            T(-0.707106781186547524400844362104849039L))),
              tol<T>(1));
    // Huge finite g: the half turn's neighbour, not NaN.
    const quat<T> h = from_gibbs(vec3<T>{max_v<T>(), T(0), T(0)});
    EXPECT_LE(max_diff(h, Q<T>(0, 1, 0, 0)), tol<T>(1));
}

TYPED_TEST(EdgeMrp, gibbs_of_the_identity_is_zero_and_of_zero_nan_or_infinity_is_nan) {
    using T = TypeParam;
    EXPECT_TRUE(same_bits(to_gibbs(quat<T>::identity()), vec3<T>{0, 0, 0}));
    EXPECT_TRUE(same_bits(from_gibbs(vec3<T>{0, 0, 0}), quat<T>::identity()));
    EXPECT_TRUE(all_nan(to_gibbs(Q<T>(0, 0, 0, 0))));
    for (const T bad : {nan_v<T>(), inf_v<T>()}) {
        EXPECT_TRUE(all_nan(to_gibbs(Q<T>(1, 0, bad, 0))));
        EXPECT_TRUE(all_nan(to_gibbs(Q<T>(bad, 0, 0, 0))));
    }
    EXPECT_TRUE(all_nan(from_gibbs(vec3<T>{nan_v<T>(), inf_v<T>(), 0})));
    // Denormal q: the Gibbs vector of its direction.
    const T d = denorm_v<T>();
    EXPECT_LE(max_diff(to_gibbs(Q<T>(T(4) * d, T(2) * d, 0, 0)), vec3<T>{T(0.5), 0, 0}), tol<T>(1));
}

} // namespace
