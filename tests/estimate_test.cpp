// Unit tests of gyro/estimate.hpp: align (noise-free recovery, noisy sets against a reference
// minimizer in long double / __float128, rssd, scipy's sensitivity against the Hessian of the cost
// by finite differences, weights, degenerate sets), align_rigid and align_similarity (noise-free
// recovery), geodesic_mean and geodesic_median (laws, the reference Karcher mean, robustness to
// outliers), the symmetry groups (order, closure, scipy's orientation and order) and reduce.
#include <gyro/estimate.hpp>
#include <gyro/interpolate.hpp>

#include "support/contraction.hpp"
#include "support/property.hpp"
#include "support/estimate_reference.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::quat;
using gyro::vec3;

template <class T> class Estimate : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Estimate, scalar_types, );

template <class T> bool bits_equal(T a, T b) { return !(a < b || b < a) && !(a != a) && !(b != b); }
template <class T> bool same_quat(quat<T> a, quat<T> b) {
    return bits_equal(a.w, b.w) && bits_equal(a.x, b.x) && bits_equal(a.y, b.y) &&
           bits_equal(a.z, b.z);
}
template <class T> bool canonical_q(quat<T> q) {
    return q.w > T(0) ||
           (!(q.w < T(0)) &&
            (q.x > T(0) || (!(q.x < T(0)) && (q.y > T(0) || (!(q.y < T(0)) && q.z > T(0))))));
}
template <class T> double distance_eps(quat<T> a, quat<T> b) {
    return in_eps<T>(rotation_distance(promote(a), promote(b)));
}

// ---- align --------------------------------------------------------------------------------------
TYPED_TEST(Estimate, align_recovers_noise_free_rotations_to_a_few_eps_times_the_condition) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        auto exact = make_stats<T>("align noise-free, error/condition (vs exact minimizer)");
        auto truth = make_stats<T>("align noise-free, error/condition (vs generating rotation)");
        auto well = make_stats<T>("align noise-free, condition <= 4 (vs exact minimizer)");
        std::uint64_t seed = 100;
        for (const quat<T>& q : test_rotations<T>(property_cases(60)))
            for (std::size_t n : {2u, 3u, 10u, 100u}) {
                const vector_set<T> s = make_set(q, n, 0, ++seed);
                const auto a = gyro::align(s.from.data(), s.to.data(), s.weights.data(), n);
                const auto ref = polish_top_eigenvector(reference_k(s.from, s.to, &s.weights),
                                                        promote(a.rotation));
                const double k = static_cast<double>(condition(s.from, s.to, &s.weights));
                const auto describe_q = [&] {
                    return describe(q) + " n=" + std::to_string(n) + " cond=" + std::to_string(k);
                };
                const double e = in_eps<T>(rotation_distance(a.rotation, ref));
                exact.add(e / k, describe_q);
                truth.add(distance_eps(a.rotation, q) / k, describe_q);
                if (k <= 4) well.add(e, describe_q);
                EXPECT_TRUE(canonical_q(a.rotation));
            }
        expect_within(exact, targets<T>::single ? 1 : 3);
        expect_within(truth, targets<T>::single ? 2 : 4);
        expect_within(well, targets<T>::single ? 2 : 8);
    }
}

TYPED_TEST(Estimate, align_of_noisy_sets_matches_the_reference_minimizer) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        auto st = make_stats<T>("align noisy 1e-2, error/condition (vs reference minimizer)");
        auto rs = make_stats<T>("align rssd (per sqrt(sum w |to|^2), vs reference)");
        std::uint64_t seed = 900;
        for (const quat<T>& q : test_rotations<T>(property_cases(60)))
            for (std::size_t n : {3u, 10u, 100u}) {
                const vector_set<T> s = make_set(q, n, 1e-2L, ++seed);
                const auto a = gyro::align(s.from.data(), s.to.data(), s.weights.data(), n);
                using R = ref_t<T>;
                const auto ref = polish_top_eigenvector(reference_k(s.from, s.to, &s.weights),
                                                        promote(a.rotation));
                const double k = static_cast<double>(condition(s.from, s.to, &s.weights));
                st.add(in_eps<T>(rotation_distance(a.rotation, ref)) / k,
                       [&] { return describe(q) + " cond=" + std::to_string(k); });
                R sum = 0, size = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    const rvec3<R> d =
                        promote(s.to[i]) - rotate_normalized(ref, promote(s.from[i]));
                    sum += promote(s.weights[i]) * dot(d, d);
                    size += promote(s.weights[i]) * dot(promote(s.to[i]), promote(s.to[i]));
                }
                rs.add(in_eps<T>(rm::abs(promote(a.rssd) - rm::sqrt(sum)), rm::sqrt(size)));
            }
        expect_within(st, targets<T>::single ? 1 : 3);
        expect_within(rs, targets<T>::single ? 1 : 4);
    }
}

/// The inverse of a 3×3 matrix by cofactors.
template <class R> void invert3(const R (&h)[3][3], R (&out)[3][3]) {
    const R det = h[0][0] * (h[1][1] * h[2][2] - h[1][2] * h[2][1]) -
                  h[0][1] * (h[1][0] * h[2][2] - h[1][2] * h[2][0]) +
                  h[0][2] * (h[1][0] * h[2][1] - h[1][1] * h[2][0]);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
            out[i][j] = (h[r0][c0] * h[r1][c1] - h[r0][c1] * h[r1][c0]) / det;
        }
}

TYPED_TEST(Estimate, align_sensitivity_is_mean_weight_times_the_inverse_hessian_of_the_cost) {
    using T = TypeParam;
    GYRO_SKIP_UNDER_FP_CONTRACTION("bounds calibrated for IEEE arithmetic, missed with fused "
                                   "multiply-adds (measured, open)");
    using R = ref_t<T>;
    if constexpr (have_reference<T>) {
        auto st = make_stats<T>("align sensitivity, error/condition^2 (relative to its norm)");
        std::uint64_t seed = 2000;
        for (const quat<T>& q : random_unit_quats<T>(property_cases(40), 7))
            for (std::size_t n : {2u, 3u, 20u}) {
                const vector_set<T> s = make_set(q, n, 1e-2L, ++seed);
                const auto a = gyro::align(s.from.data(), s.to.data(), s.weights.data(), n);
                const rquat<R> ref = polish_top_eigenvector(reference_k(s.from, s.to, &s.weights),
                                                            promote(a.rotation));
                R mw = 0;
                for (T w : s.weights)
                    mw += promote(w);
                mw /= R(n);
                // The cost ½Σwᵢ‖tᵢ − exp(φ)·R·fᵢ‖², R perturbed in the frame of `to`.
                const auto cost = [&](rvec3<R> phi) {
                    const rquat<R> p = from_rotation_vector(phi) * ref;
                    R c = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                        const rvec3<R> d =
                            promote(s.to[i]) - rotate_normalized(p, promote(s.from[i]));
                        c += promote(s.weights[i]) * dot(d, d) / 2;
                    }
                    return c;
                };
                // Its Hessian analytically, tr(M)·I − (M + Mᵀ)/2 with M = Σwᵢ tᵢ (R fᵢ)ᵀ, and by
                // central differences of the cost.
                R m[3][3]{};
                for (std::size_t i = 0; i < n; ++i) {
                    const rvec3<R> t = promote(s.to[i]),
                                   rf = rotate_normalized(ref, promote(s.from[i]));
                    const R tv[3] = {t.x, t.y, t.z}, fv[3] = {rf.x, rf.y, rf.z};
                    for (int r = 0; r < 3; ++r)
                        for (int c = 0; c < 3; ++c)
                            m[r][c] += promote(s.weights[i]) * tv[r] * fv[c];
                }
                const R tr = m[0][0] + m[1][1] + m[2][2];
                R h[3][3], hfd[3][3];
                const R step = R(1e-4L);
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) {
                        h[i][j] = (i == j ? tr : R(0)) - (m[i][j] + m[j][i]) / 2;
                        rvec3<R> ei, ej;
                        (i == 0 ? ei.x : i == 1 ? ei.y : ei.z) = step;
                        (j == 0 ? ej.x : j == 1 ? ej.y : ej.z) = step;
                        hfd[i][j] = (cost(ei + ej) - cost(ei - ej) - cost(ej - ei) +
                                     cost(R(-1) * (ei + ej))) /
                                    (4 * step * step);
                    }
                R sens[3][3], sens_fd[3][3];
                invert3(h, sens);
                invert3(hfd, sens_fd);
                R worst = 0, worst_fd = 0, size = 0;
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) {
                        sens[i][j] *= mw;
                        sens_fd[i][j] *= mw;
                        worst =
                            rm::max_of(worst, rm::abs(promote(a.sensitivity(i, j)) - sens[i][j]));
                        worst_fd = rm::max_of(worst_fd, rm::abs(sens_fd[i][j] - sens[i][j]));
                        size = rm::max_of(size, rm::abs(sens[i][j]));
                    }
                // The finite differences carry a truncation error of order step²: 1e-5 pins the
                // definition (a wrong frame, sign or factor is off by O(1)).
                EXPECT_LE(static_cast<double>(worst_fd / size), 1e-5) << describe(q) << " n=" << n;
                const double k = static_cast<double>(condition(s.from, s.to, &s.weights));
                st.add(in_eps<T>(worst, size) / (k * k),
                       [&] { return describe(q) + " cond=" + std::to_string(k); });
            }
        expect_within(st, targets<T>::single ? 2 : 8);
    }
}

TYPED_TEST(Estimate, align_reproduces_the_example_of_scipys_documentation) {
    using T = TypeParam;
    // scipy: a = [[0, 1, 0], [0, 1, 1], [0, 1, 1]], b = [[1, 0, 0], [1, 1.1, 0], [1, 0.9, 0]];
    // R.align_vectors(a, b, return_sensitivity=True) gives the matrix [[0, 0, 1], [1, 0, 0],
    // [0, 1, 0]], rssd 0.1414… (√0.02) and the sensitivity [[0.2, 0, 0], [0, 1.5, 1], [0, 1, 1]].
    const vec3<T> to[3] = {{0, 1, 0}, {0, 1, 1}, {0, 1, 1}};
    const vec3<T> from[3] = {{1, 0, 0}, {1, T(1.1L), 0}, {1, T(0.9L), 0}};
    const auto a = gyro::align(from, to, 3);
    const gyro::mat3<T> m = gyro::to_matrix(a.rotation);
    const gyro::mat3<T> expect = gyro::mat3<T>::from_rows(0, 0, 1, 1, 0, 0, 0, 1, 0);
    const T s[3][3] = {{T(0.2L), 0, 0}, {0, T(1.5L), 1}, {0, 1, 1}};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            GYRO_EXPECT_NEAR(m(r, c), expect(r, c), tol<T>(8));
            GYRO_EXPECT_NEAR(a.sensitivity(r, c), s[r][c], tol<T>(32));
        }
    GYRO_EXPECT_NEAR(a.rssd, std::sqrt(T(0.02L)), tol<T>(8));
}

TYPED_TEST(Estimate, align_is_invariant_to_scaling_the_weights_and_power_of_two_scaling_is_exact) {
    using T = TypeParam;
    for (const quat<T>& q : random_unit_quats<T>(20, 5)) {
        vector_set<T> s = make_set(q, 12, 1e-2L, 77);
        const auto a = gyro::align(s.from.data(), s.to.data(), s.weights.data(), 12);
        std::vector<T> w2 = s.weights, w3 = s.weights;
        for (std::size_t i = 0; i < w2.size(); ++i) {
            w2[i] *= T(1024);
            w3[i] *= T(3);
        }
        const auto a2 = gyro::align(s.from.data(), s.to.data(), w2.data(), 12);
        const auto a3 = gyro::align(s.from.data(), s.to.data(), w3.data(), 12);
        EXPECT_TRUE(same_quat(a.rotation, a2.rotation)) << describe(q);
        EXPECT_LE(distance_eps(a.rotation, a3.rotation), 4 * condition(s.from, s.to, &s.weights))
            << describe(q);
        GYRO_EXPECT_NEAR(a2.rssd, T(32) * a.rssd, tol<T>(64) * a.rssd);
        // Unit weights and no weights are the same thing.
        const std::vector<T> ones(12, T(1));
        EXPECT_TRUE(same_quat(gyro::align(s.from.data(), s.to.data(), ones.data(), 12).rotation,
                              gyro::align(s.from.data(), s.to.data(), 12).rotation));
    }
}

TYPED_TEST(Estimate, align_of_one_pair_and_of_collinear_sets_is_the_shortest_arc) {
    using T = TypeParam;
    const auto dirs = random_vectors<T>(40, 9, -1, 1);
    for (std::size_t i = 0; i + 1 < dirs.size(); i += 2) {
        const vec3<T> f = dirs[i], t = dirs[i + 1];
        const quat<T> expect = gyro::rotation_between(f, t);
        const auto one = gyro::align(&f, &t, 1);
        EXPECT_LE(distance_eps(one.rotation, expect), 4) << describe(f) << describe(t);
        EXPECT_TRUE(std::isnan(one.sensitivity(0, 0)));
        // Collinear: the same directions with lengths 1, 2, −3 on both sides (exact multiples).
        const vec3<T> fs[3] = {f, T(2) * f, T(-3) * f}, ts[3] = {t, T(2) * t, T(-3) * t};
        const T w[3] = {T(1), T(0.5), T(2)};
        const auto col = gyro::align(fs, ts, w, 3);
        EXPECT_LE(distance_eps(col.rotation, expect), 4) << describe(f) << describe(t);
        // Only `from` collinear: the to vectors rotated about the from line still give one arc.
        const vec3<T> ts2[2] = {t, T(4) * t};
        EXPECT_LE(distance_eps(gyro::align(fs, ts2, 2).rotation, expect), 4);
    }
}

TYPED_TEST(Estimate, align_of_two_vectors_at_their_true_angle_is_exact) {
    using T = TypeParam;
    for (const quat<T>& q : test_rotations<T>(40)) {
        const vector_set<T> s = make_set(q, 2, 0, 11);
        EXPECT_LE(distance_eps(gyro::align(s.from.data(), s.to.data(), 2).rotation, q),
                  targets<T>::single ? 8 : 64)
            << describe(q);
    }
}

// ---- point sets ---------------------------------------------------------------------------------
TYPED_TEST(Estimate, align_rigid_and_align_similarity_recover_noise_free_motions) {
    using T = TypeParam;
    GYRO_SKIP_UNDER_FP_CONTRACTION("bounds calibrated for IEEE arithmetic, missed with fused "
                                   "multiply-adds (measured, open)");
    using R = ref_t<T>;
    if constexpr (have_reference<T>) {
        auto rot = make_stats<T>("align_rigid rotation");
        auto tra = make_stats<T>("align_rigid translation (relative to the cloud size)");
        auto sca = make_stats<T>("align_similarity scale (relative)");
        const auto qs = test_rotations<T>(property_cases(40));
        const auto ts = random_vectors<T>(qs.size(), 31, -1, 2);
        const auto scales = random_scalars<T>(qs.size(), 0.1L, 10, 32);
        for (std::size_t k = 0; k < qs.size(); ++k) {
            const std::size_t n = 4 + k % 30;
            const auto from = random_vectors<T>(n, 1000 + k, -1, 1);
            std::vector<vec3<T>> to_r, to_s;
            for (const vec3<T>& f : from) {
                const rvec3<R> rf = rotate_normalized(promote(qs[k]), promote(f));
                to_r.push_back(round_to<T>(rf + promote(ts[k])));
                to_s.push_back(round_to<T>(promote(scales[k]) * rf + promote(ts[k])));
            }
            const auto r = gyro::align_rigid(from.data(), to_r.data(), n);
            const auto s = gyro::align_similarity(from.data(), to_s.data(), n);
            rot.add(distance_eps(r.rotation, qs[k]), [&] { return describe(qs[k]); });
            rot.add(distance_eps(s.rotation, qs[k]), [&] { return describe(qs[k]); });
            const R size = R(10) + norm(promote(ts[k]));
            tra.add(in_eps<T>(norm(promote(r.translation) - promote(ts[k])), size));
            tra.add(in_eps<T>(norm(promote(s.translation) - promote(ts[k])),
                              size * promote(scales[k])));
            sca.add(in_eps<T>(rm::abs(promote(s.scale) - promote(scales[k])), promote(scales[k])));
            EXPECT_LE(static_cast<double>(r.rssd), 1e3 * static_cast<double>(tol<T>(1)) *
                                                       static_cast<double>(size) *
                                                       std::sqrt(static_cast<double>(n)));
        }
        expect_within(rot, targets<T>::single ? 8 : 64);
        expect_within(tra, targets<T>::single ? 8 : 64);
        expect_within(sca, targets<T>::single ? 8 : 64);
    }
}

// ---- geodesic mean and median -------------------------------------------------------------------
/// n rotations within `radius` rad of q (uniform axis, uniform angle), built in long double.
template <class T>
std::vector<quat<T>> cluster(quat<T> q, std::size_t n, long double radius, std::uint64_t seed) {
    std::vector<quat<T>> out;
    sampler s(seed);
    for (std::size_t i = 0; i < n; ++i) {
        const detail::ld3 d = detail::random_direction(s);
        const quat<long double> e = quat<long double>::from_axis_angle(
            vec3<long double>{d.x, d.y, d.z}, s.uniform(0, radius));
        const quat<long double> p = quat<long double>::from_wxyz(static_cast<long double>(q.w),
                                                                 static_cast<long double>(q.x),
                                                                 static_cast<long double>(q.y),
                                                                 static_cast<long double>(q.z)) *
                                    e;
        // Random signs: the averages must not care.
        const long double sign = (s.bits() & 1) ? -1.0L : 1.0L;
        out.push_back(
            quat<T>::from_wxyz(T(sign * p.w), T(sign * p.x), T(sign * p.y), T(sign * p.z)));
    }
    return out;
}

TYPED_TEST(Estimate, geodesic_mean_matches_the_reference_karcher_mean_and_ignores_signs) {
    using T = TypeParam;
    using R = ref_t<T>;
    if constexpr (have_reference<T>) {
        auto st = make_stats<T>("geodesic_mean (vs reference Karcher mean)");
        std::uint64_t seed = 5000;
        for (const quat<T>& q : random_unit_quats<T>(property_cases(40), 17))
            for (long double radius : {1e-3L, 0.5L, 1.4L}) {
                const auto qs = cluster(q, 25, radius, ++seed);
                const std::vector<T> w = random_scalars<T>(qs.size(), 0.1L, 3, seed);
                const quat<T> m = gyro::geodesic_mean(qs.data(), w.data(), qs.size());
                // Reference: Karcher iteration in the reference precision from m.
                rquat<R> r = normalized(promote(m));
                for (int it = 0; it < 6; ++it) {
                    rvec3<R> g;
                    R tw = 0;
                    for (std::size_t i = 0; i < qs.size(); ++i) {
                        g = g + promote(w[i]) * to_rotation_vector(conj(r) * promote(qs[i]));
                        tw += promote(w[i]);
                    }
                    r = normalized(r * from_rotation_vector((R(1) / tw) * g));
                }
                st.add(in_eps<T>(rotation_distance(m, r)), [&] { return describe(q); });
                EXPECT_TRUE(canonical_q(m));
                // Flipping the signs of the inputs changes nothing, bit for bit.
                std::vector<quat<T>> flipped = qs;
                for (std::size_t i = 0; i < flipped.size(); i += 3)
                    flipped[i] = -flipped[i];
                EXPECT_TRUE(same_quat(m, gyro::geodesic_mean(flipped.data(), w.data(), qs.size())));
            }
        expect_within(st, targets<T>::single ? 4 : 16);
    }
}

TYPED_TEST(Estimate, geodesic_mean_of_two_rotations_is_their_midpoint_and_of_copies_the_copy) {
    using T = TypeParam;
    const auto qs = random_unit_quats<T>(40, 23);
    for (std::size_t i = 0; i + 1 < qs.size(); i += 2) {
        const quat<T> two[2] = {qs[i], qs[i + 1]};
        const quat<T> mid = gyro::slerp(qs[i], qs[i + 1], T(0.5));
        EXPECT_LE(distance_eps(gyro::geodesic_mean(two, 2), mid), 16) << describe(qs[i]);
        const quat<T> copies[3] = {qs[i], -qs[i], qs[i]};
        EXPECT_TRUE(same_quat(gyro::geodesic_mean(copies, 3), gyro::detail::canonical(qs[i])));
        EXPECT_TRUE(same_quat(gyro::geodesic_median(copies, 3), gyro::detail::canonical(qs[i])));
    }
}

TYPED_TEST(Estimate, geodesic_median_ignores_forty_percent_outliers_where_the_mean_does_not) {
    using T = TypeParam;
    const long double noise = 0.01L;
    for (const quat<T>& q : random_unit_quats<T>(10, 29)) {
        // 60 inliers within 0.01 rad of q, 40 outliers clustered 2 rad away from q.
        std::vector<quat<T>> qs = cluster(q, 60, noise, 3);
        const quat<T> away =
            q * quat<T>::from_axis_angle(gyro::normalize(vec3<T>{T(1), T(2), T(-2)}), T(2));
        const auto out = cluster(away, 40, 0.3L, 4);
        qs.insert(qs.end(), out.begin(), out.end());
        const quat<T> med = gyro::geodesic_median(qs.data(), qs.size());
        const quat<T> mean = gyro::geodesic_mean(qs.data(), qs.size());
        EXPECT_LE(gyro::angle(med, q), T(noise)) << describe(q);
        EXPECT_GE(gyro::angle(mean, q), T(0.5)) << describe(q);
        // The same with uniformly random outliers.
        std::vector<quat<T>> qu = cluster(q, 60, noise, 5);
        const auto rnd = random_unit_quats<T>(40, 6);
        qu.insert(qu.end(), rnd.begin(), rnd.end());
        EXPECT_LE(gyro::angle(gyro::geodesic_median(qu.data(), qu.size()), q), T(noise));
    }
}

TYPED_TEST(Estimate, geodesic_median_of_a_weighted_majority_point_is_that_point) {
    using T = TypeParam;
    for (const quat<T>& q : random_unit_quats<T>(10, 37)) {
        std::vector<quat<T>> qs = cluster(q, 9, 1.0L, 8);
        qs.push_back(q);
        std::vector<T> w(qs.size(), T(1));
        w.back() = T(10); // more than half the total weight
        EXPECT_LE(distance_eps(gyro::geodesic_median(qs.data(), w.data(), qs.size()), q), 8)
            << describe(q);
    }
}

// ---- symmetry groups ----------------------------------------------------------------------------
template <class T> void expect_group(const gyro::rotation_group<T>& g, std::size_t order) {
    ASSERT_EQ(g.size(), order);
    bool identity = false;
    for (std::size_t i = 0; i < order; ++i) {
        const quat<T> a = g[i];
        EXPECT_TRUE(canonical_q(a)) << i;
        EXPECT_LE(std::fabs(gyro::norm(a) - T(1)), tol<T>(2)) << i;
        identity = identity || gyro::angle(a) < tol<T>(4);
        for (std::size_t j = 0; j < order; ++j) {
            if (j != i) {
                EXPECT_GT(gyro::angle(a, g[j]), T(0.1)) << i << " " << j; // no duplicates
            }
            // Closure: a·b is an element.
            const quat<T> ab = a * g[j];
            T nearest = T(10);
            for (std::size_t k = 0; k < order; ++k)
                nearest = std::fmin(nearest, gyro::angle(ab, g[k]));
            EXPECT_LE(nearest, tol<T>(8)) << i << " " << j;
        }
    }
    EXPECT_TRUE(identity);
}

TYPED_TEST(Estimate, symmetry_groups_have_their_order_are_closed_and_have_no_duplicates) {
    using T = TypeParam;
    using gyro::symmetry;
    for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 12u}) {
        expect_group(gyro::symmetry_group<T>(symmetry::cyclic, n), n);
        expect_group(gyro::symmetry_group<T>(symmetry::dihedral, n), 2 * n);
    }
    expect_group(gyro::symmetry_group<T>(symmetry::tetrahedral), 12);
    expect_group(gyro::symmetry_group<T>(symmetry::octahedral), 24);
    expect_group(gyro::symmetry_group<T>(symmetry::icosahedral), 60);
}

TYPED_TEST(Estimate, symmetry_groups_follow_scipys_orientation_and_element_order) {
    using T = TypeParam;
    using gyro::symmetry;
    const T h = T(0.5L), r = T(0.707106781186547524400844362104849039L);
    const auto Q = [](T w, T x, T y, T z) { return quat<T>::from_wxyz(w, x, y, z); };
    // Cyclic: turns by 2πk/n about z; dihedral: then half turns about (cos πk/n, sin πk/n, 0).
    const auto c4 = gyro::symmetry_group<T>(symmetry::cyclic, 4);
    EXPECT_TRUE(same_quat(c4[0], Q(1, 0, 0, 0)));
    EXPECT_LE(distance_eps(c4[1], Q(r, 0, 0, r)), 2);
    EXPECT_TRUE(same_quat(c4[2], Q(0, 0, 0, 1)));
    EXPECT_LE(distance_eps(c4[3], Q(r, 0, 0, -r)), 2);
    const auto d4 = gyro::symmetry_group<T>(symmetry::dihedral, 4);
    EXPECT_TRUE(same_quat(d4[4], Q(0, 1, 0, 0)));
    EXPECT_LE(distance_eps(d4[5], Q(0, r, r, 0)), 2);
    EXPECT_TRUE(same_quat(d4[6], Q(0, 0, 1, 0)));
    EXPECT_LE(distance_eps(d4[7], Q(0, r, -r, 0)), 2); // about (−1, 1, 0)/√2, canonical sign
    // Tetrahedral: half turns about x, y, z, the identity, then (½)(±1, ±1, ±1, ±1) in scipy's
    // order.
    const auto t = gyro::symmetry_group<T>(symmetry::tetrahedral);
    EXPECT_TRUE(same_quat(t[0], Q(0, 1, 0, 0)));
    EXPECT_TRUE(same_quat(t[1], Q(0, 0, 1, 0)));
    EXPECT_TRUE(same_quat(t[2], Q(0, 0, 0, 1)));
    EXPECT_TRUE(same_quat(t[3], Q(1, 0, 0, 0)));
    EXPECT_TRUE(same_quat(t[4], Q(h, h, -h, -h)));
    EXPECT_TRUE(same_quat(t[8], Q(h, -h, h, h))); // scipy's (½, −½, −½, −½) xyzw, negated
    const auto o = gyro::symmetry_group<T>(symmetry::octahedral);
    EXPECT_TRUE(same_quat(o[12], Q(r, r, 0, 0)));
    EXPECT_TRUE(same_quat(o[19], Q(0, 0, r, -r))); // scipy's (0, −c, c, 0) xyzw, negated
    const auto ico = gyro::symmetry_group<T>(symmetry::icosahedral);
    const T b = T(0.309016994374947424102293417182819059L),
            c = T(0.809016994374947424102293417182819059L);
    EXPECT_TRUE(same_quat(ico[12], Q(0, h, b, c)));
    EXPECT_TRUE(same_quat(ico[14], Q(b, h, c, 0)));
    EXPECT_TRUE(same_quat(ico[15], Q(b, -h, -c, 0))); // scipy: (½, φ/2, 0, −1/(2φ)) xyzw, negated
}

TYPED_TEST(Estimate, reduce_gives_an_angle_no_larger_than_any_alternative) {
    using T = TypeParam;
    using gyro::symmetry;
    const gyro::rotation_group<T> groups[] = {gyro::symmetry_group<T>(symmetry::cyclic, 6),
                                              gyro::symmetry_group<T>(symmetry::dihedral, 3),
                                              gyro::symmetry_group<T>(symmetry::tetrahedral),
                                              gyro::symmetry_group<T>(symmetry::octahedral),
                                              gyro::symmetry_group<T>(symmetry::icosahedral)};
    for (const quat<T>& q : random_unit_quats<T>(50, 43))
        for (const auto& g : groups) {
            const quat<T> right = gyro::reduce(q, g), left = gyro::reduce(g, q);
            const quat<T> both = gyro::reduce(g, q, g);
            EXPECT_TRUE(canonical_q(right) && canonical_q(left) && canonical_q(both));
            T in_group_r = T(10), in_group_l = T(10);
            for (std::size_t i = 0; i < g.size(); ++i) {
                EXPECT_LE(gyro::angle(right), gyro::angle(q * g[i]) + tol<T>(4));
                EXPECT_LE(gyro::angle(left), gyro::angle(g[i] * q) + tol<T>(4));
                for (std::size_t j = 0; j < g.size(); j += 3)
                    EXPECT_LE(gyro::angle(both), gyro::angle(g[i] * q * g[j]) + tol<T>(4));
                in_group_r = std::fmin(in_group_r, gyro::angle(gyro::conjugate(q) * right, g[i]));
                in_group_l = std::fmin(in_group_l, gyro::angle(left * gyro::conjugate(q), g[i]));
            }
            EXPECT_LE(in_group_r, tol<T>(8)); // right = q·g for a g of the group
            EXPECT_LE(in_group_l, tol<T>(8)); // left = g·q
        }
}

#if GYRO_HAS_CXX20 && defined(__cpp_lib_span)
TYPED_TEST(Estimate, span_overloads_equal_the_pointer_forms) {
    using T = TypeParam;
    const vector_set<T> s = make_set(random_unit_quats<T>(1, 3)[0], 10, 1e-2L, 55);
    const auto a = gyro::align<T>(std::span<const vec3<T>>(s.from), std::span<const vec3<T>>(s.to),
                                  std::span<const T>(s.weights));
    EXPECT_TRUE(same_quat(a.rotation,
                          gyro::align(s.from.data(), s.to.data(), s.weights.data(), 10).rotation));
    const auto qs = random_unit_quats<T>(10, 3);
    EXPECT_TRUE(same_quat(gyro::geodesic_mean<T>(std::span<const quat<T>>(qs)),
                          gyro::geodesic_mean(qs.data(), qs.size())));
}
#endif

} // namespace
