// Unit tests of gyro/mrp.hpp: modified Rodrigues parameters and Gibbs vectors against the
// long double / __float128 reference on random rotations, small angles and angles next to π; round
// trips; the shadow-set switch at ‖p‖ = 1.
#include <gyro/mrp.hpp>

#include "support/property.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::quat;
using gyro::vec3;

template <class T> class Mrp : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Mrp, scalar_types, );

/// Random rotations, the edge set (half turns, π − δ, tiny angles) and small rotation vectors.
template <class T> std::vector<quat<T>> mrp_quats() {
    std::vector<quat<T>> qs = random_unit_quats<T>(property_cases(2000), 81);
    const auto edge = edge_unit_quats<T>();
    qs.insert(qs.end(), edge.begin(), edge.end());
    for (const vec3<T>& v : random_rotation_vectors<T>(200, 82, 1e-6L))
        qs.push_back(quat<T>::from_rotation_vector(v));
    return qs;
}
template <class R> rquat<R> canonical_ref(rquat<R> q) { return canonical(normalized(q)); }
/// The largest component error of a against ±r (the sign of r that fits: near a half turn the two
/// canonical choices differ by the rounding of w).
template <class T> double max_component_eps(quat<T> a, rquat<ref_t<T>> r) {
    using R = ref_t<T>;
    const auto worst = [](rquat<R> d) {
        return rm::max_of(rm::max_of(rm::abs(d.w), rm::abs(d.x)),
                          rm::max_of(rm::abs(d.y), rm::abs(d.z)));
    };
    return in_eps<T>(std::min(worst(promote(a) - r), worst(promote(a) + r)));
}

TYPED_TEST(Mrp, to_mrp_matches_the_reference_to_two_ulp_at_every_angle) {
    using T = TypeParam;
    using R = ref_t<T>;
    if constexpr (have_reference<T>) {
        auto st = make_stats<T>("to_mrp (relative)");
        for (const quat<T>& q : mrp_quats<T>()) {
            const rquat<R> c = canonical_ref(promote(q));
            const rvec3<R> ref = (R(1) / (R(1) + c.w)) * vec_part(c);
            const vec3<T> p = gyro::to_mrp(q);
            st.add(relative_error_in_eps(p, ref), [&] { return describe(q); });
            EXPECT_LE(gyro::length(p), T(1) + tol<T>(2)) << describe(q);
            EXPECT_TRUE(gyro::to_mrp(-q) == p) << describe(q); // q ≡ −q, bit for bit
        }
        expect_within(st, 2);
    }
}

TYPED_TEST(Mrp, from_mrp_matches_the_reference_and_is_canonical_for_shortest_and_shadow_sets) {
    using T = TypeParam;
    using R = ref_t<T>;
    if constexpr (have_reference<T>) {
        auto st = make_stats<T>("from_mrp (max component error)");
        auto rt = make_stats<T>("from_mrp(to_mrp(q)) round trip (rotation distance)");
        for (const quat<T>& q : mrp_quats<T>()) {
            const vec3<T> p = gyro::to_mrp(q);
            const rvec3<R> rp = promote(p);
            const R s = dot(rp, rp);
            const rquat<R> ref =
                canonical_ref(rquat<R>{(R(1) - s) / (R(1) + s), R(2) * rp.x / (R(1) + s),
                                       R(2) * rp.y / (R(1) + s), R(2) * rp.z / (R(1) + s)});
            const quat<T> back = gyro::from_mrp(p);
            st.add(max_component_eps(back, ref), [&] { return describe(p); });
            rt.add(in_eps<T>(rotation_distance(back, canonical_ref(promote(q)))),
                   [&] { return describe(q); });
            EXPECT_FALSE(back.w < T(0)) << describe(p);
            EXPECT_LE(std::fabs(gyro::norm(back) - T(1)), tol<T>(3)) << describe(p);
            // The shadow set −p/‖p‖² is the same rotation, and also comes back canonical.
            const T n2 = gyro::dot(p, p);
            if (n2 > T(1e-4)) {
                const quat<T> shadow = gyro::from_mrp(-(p / n2));
                EXPECT_FALSE(shadow.w < T(0)) << describe(p);
                EXPECT_LE(in_eps<T>(rotation_distance(shadow, ref)), 8) << describe(p);
            }
        }
        expect_within(st, 3);
        expect_within(rt, 4);
    }
}

TYPED_TEST(Mrp, the_shadow_switch_at_norm_one_keeps_the_rotation_continuous) {
    using T = TypeParam;
    for (const vec3<T>& u : random_unit_vectors<T>(50, 83))
        for (T d : {T(0), tol<T>(1), tol<T>(8), T(1e-3)}) {
            const quat<T> inside = gyro::from_mrp((T(1) - d) * u);
            const quat<T> outside = gyro::from_mrp((T(1) + d) * u);
            EXPECT_FALSE(inside.w < T(0) || outside.w < T(0));
            // Both within 2d + a few ε of the half turn about u.
            const quat<T> half = quat<T>::from_wxyz(T(0), u.x, u.y, u.z);
            EXPECT_LE(gyro::angle(inside, half), T(4) * d + tol<T>(8)) << describe(u);
            EXPECT_LE(gyro::angle(outside, half), T(4) * d + tol<T>(8)) << describe(u);
            EXPECT_LE(gyro::length(gyro::to_mrp(outside)), T(1) + tol<T>(2));
        }
}

TYPED_TEST(Mrp, small_angles_are_exact_to_an_ulp) {
    using T = TypeParam;
    for (const vec3<T>& u : random_unit_vectors<T>(50, 84))
        for (T a : {T(1e-30), T(1e-20), T(1e-12)}) { // ‖p‖² below ε/4
            const vec3<T> p = a * u;
            const quat<T> q = gyro::from_mrp(p);
            EXPECT_TRUE(q.w == T(1)) << describe(p); // 1 − ‖p‖² rounds to 1
            const vec3<T> u2 = q.vec();
            for (int i = 0; i < 3; ++i)
                GYRO_EXPECT_NEAR(u2[i], T(2) * p[i], tol<T>(1) * T(2) * std::fabs(p[i]));
            const vec3<T> back = gyro::to_mrp(q);
            for (int i = 0; i < 3; ++i)
                GYRO_EXPECT_NEAR(back[i], p[i], tol<T>(2) * std::fabs(p[i]));
        }
}

TYPED_TEST(Mrp, mrps_reproduce_the_values_of_scipys_documentation) {
    using T = TypeParam;
    // scipy: R.from_rotvec([0, 0, π/2]).as_mrp() = [0, 0, tan(π/8)], R.from_rotvec([0, 0,
    // π]).as_mrp() = [0, 0, 1], R.from_mrp([0, 0, 1]) is the half turn about z.
    const T h = T(0.414213562373095048801688724209698079L); // tan(π/8) = √2 − 1
    const vec3<T> quarter =
        gyro::to_mrp(quat<T>::from_rotation_vector(vec3<T>{0, 0, gyro::half_pi<T>}));
    GYRO_EXPECT_NEAR(quarter.z, h, tol<T>(2) * h);
    EXPECT_TRUE(quarter.x == T(0) && quarter.y == T(0));
    const vec3<T> half = gyro::to_mrp(quat<T>::from_rotation_vector(vec3<T>{0, 0, gyro::pi<T>}));
    // pi<T> rounds below π in double (scipy's case: +ẑ) and above it in float and long double: the
    // turn just past π has the shortest set about −ẑ.
    GYRO_EXPECT_NEAR(std::fabs(half.z), T(1), tol<T>(1));
    if (std::is_same_v<T, double>) {
        EXPECT_GT(half.z, T(0));
    }
    EXPECT_TRUE(gyro::from_mrp(vec3<T>{0, 0, 1}) == quat<T>::from_wxyz(0, 0, 0, 1));
}

TYPED_TEST(Mrp, gibbs_vectors_match_the_reference_and_round_trip) {
    using T = TypeParam;
    using R = ref_t<T>;
    if constexpr (have_reference<T>) {
        auto st = make_stats<T>("to_gibbs (relative)");
        auto fr = make_stats<T>("from_gibbs (max component error)");
        for (const quat<T>& q : mrp_quats<T>()) {
            const rquat<R> c = canonical_ref(promote(q));
            if (!(c.w > R(0))) continue; // half turns: EdgeMrp
            const rvec3<R> ref = (R(1) / c.w) * vec_part(c);
            const vec3<T> g = gyro::to_gibbs(q);
            if (!std::isfinite(g.x) || !std::isfinite(g.y) || !std::isfinite(g.z)) continue;
            st.add(relative_error_in_eps(g, ref), [&] { return describe(q); });
            const rvec3<R> rg = promote(g);
            const rquat<R> rq = normalized(rquat<R>{R(1), rg.x, rg.y, rg.z});
            fr.add(max_component_eps(gyro::from_gibbs(g), rq), [&] { return describe(g); });
        }
        expect_within(st, 2);
        expect_within(fr, 2);
    }
}

} // namespace
