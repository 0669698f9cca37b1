// Unit tests of gyro/track.hpp: keyframe tracks (step, linear, glTF cubic spline; view and owning
// forms; the cursor), the C²-continuous rotation_spline against an independent long double
// implementation of scipy's RotationSpline math, its continuity and its derivatives against finite
// differences, the cumulative B-spline's derivatives and continuity, and Kochanek–Bartels squad
// tangents (interpolate.hpp). Edge cases are in track_edge_test.cpp.
#include <gyro/gyro.hpp> // the umbrella includes track.hpp: no clash with the other headers
#include <gyro/track.hpp>

#include "support/compare.hpp"
#include "support/reference.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <random>
#include <type_traits>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::interpolation;
using gyro::quat;
using gyro::vec3;
using L = long double;
using LQ = rquat<L>;
using LV = rvec3<L>;

template <class T> class Track : public ::testing::Test {};
using scalar_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(Track, scalar_types, );

/// Equal as values (a zero may differ in sign), without == on floating point.
template <class T> bool same_value(quat<T> a, quat<T> b) {
    const auto eq = [](T x, T y) { return !(x < y) && !(y < x) && !std::isnan(x); };
    return eq(a.w, b.w) && eq(a.x, b.x) && eq(a.y, b.y) && eq(a.z, b.z);
}
template <class T> LQ lq(quat<T> q) { return {L(q.w), L(q.x), L(q.y), L(q.z)}; }
template <class T> LV lv(vec3<T> v) { return {L(v.x), L(v.y), L(v.z)}; }
template <class T> L ldist(quat<T> a, LQ b) { return rotation_distance(lq(a), b); }
template <class T> L ldiff(vec3<T> a, LV b) { return norm(lv(a) - b); }
/// An error in units of T's ε.
template <class T> double eps_of(L x) { return static_cast<double>(x / L(gyro::epsilon<T>())); }

/// A random walk of n keys: steps of 0.2 … 2 rad about random axes, time steps 0.5 … 2, random
/// signs (so the owning forms have something to make continuous).
template <class T> struct keys {
    std::vector<T> t;
    std::vector<quat<T>> q;
};
template <class T> keys<T> random_keys(std::size_t n, unsigned seed, double max_step = 2.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1), dt(0.5, 2.0), ang(0.2, max_step);
    keys<T> k;
    LQ cur{1, 0, 0, 0};
    L time = L(dt(rng));
    for (std::size_t i = 0; i < n; ++i) {
        const quat<T> q = round_to<T>(cur);
        k.q.push_back(u(rng) < 0 ? -q : q);
        k.t.push_back(static_cast<T>(time));
        LV axis{L(u(rng)), L(u(rng)), L(u(rng))};
        axis = (L(1) / norm(axis)) * axis;
        cur = normalized(cur * from_rotation_vector(L(ang(rng)) * axis));
        time += L(dt(rng));
    }
    return k;
}

// ---- tracks -------------------------------------------------------------------------------------
TYPED_TEST(Track, every_mode_returns_the_keys_at_the_key_times_and_clamps_outside) {
    using T = TypeParam;
    const auto k = random_keys<T>(6, 1);
    std::vector<quat<T>> gltf; // in-tangent, value, out-tangent
    for (const auto& q : k.q) {
        gltf.push_back(q * T(0.3));
        gltf.push_back(q);
        gltf.push_back(q * T(-0.2));
    }
    for (interpolation mode : {interpolation::step, interpolation::linear}) {
        const auto tr = gyro::rotation_track<T>::make(k.t.data(), k.q.data(), 6, mode);
        ASSERT_EQ(tr.size(), 6u);
        for (std::size_t i = 0; i < 6; ++i)
            EXPECT_TRUE(same_value(sample(tr, k.t[i]), tr.values()[i])) << i;
        for (std::size_t i = 0; i < 6; ++i) // the view: bit for bit
            EXPECT_TRUE(identical_bits(sample(tr.view(), k.t[i]), tr.values()[i])) << i;
        EXPECT_TRUE(identical_bits(sample(tr, k.t[0] - T(5)), tr.values()[0]));
        EXPECT_TRUE(identical_bits(sample(tr, k.t[5] + T(5)), tr.values()[5]));
        // the copy is continuous and the same rotations as the input
        for (std::size_t i = 0; i < 6; ++i) {
            EXPECT_LE(ldist(tr.values()[i], lq(k.q[i])), L(0));
            if (i > 0) {
                EXPECT_GE(dot(tr.values()[i - 1], tr.values()[i]), T(0));
            }
        }
    }
    const auto cs =
        gyro::rotation_track<T>::make(k.t.data(), gltf.data(), 6, interpolation::cubic_spline);
    for (std::size_t i = 0; i < 6; ++i)
        EXPECT_LE(ldist(sample(cs, k.t[i]), lq(k.q[i])), L(tol<T>(2))) << i;
    EXPECT_TRUE(identical_bits(sample(cs, k.t[0] - T(1)), k.q[0]));
    EXPECT_TRUE(identical_bits(sample(cs, k.t[5] + T(1)), k.q[5]));
}

TYPED_TEST(Track, step_holds_the_previous_key_and_linear_is_the_shortest_arc_slerp) {
    using T = TypeParam;
    const auto k = random_keys<T>(5, 2);
    const auto st = gyro::rotation_track<T>::make(k.t.data(), k.q.data(), 5, interpolation::step);
    const gyro::rotation_track_view<T> view{k.t.data(), k.q.data(), 5, interpolation::linear};
    const auto lin =
        gyro::rotation_track<T>::make(k.t.data(), k.q.data(), 5, interpolation::linear);
    auto angle_err = make_stats<T>("track view (slerp) angle");
    auto owned_err = make_stats<T>("track linear (exp of arcs) angle");
    auto owned_norm = make_stats<T>("track linear (exp of arcs) norm");
    for (std::size_t i = 0; i + 1 < 5; ++i) {
        for (int j = 1; j < 16; ++j) {
            const T s = T(j) / T(16);
            const T t = k.t[i] + s * (k.t[i + 1] - k.t[i]);
            EXPECT_TRUE(identical_bits(sample(st, t), st.values()[i]));
            const quat<T> a = sample(view, t), b = sample(lin, t);
            EXPECT_LE(ldist(a, lq(b)), L(tol<T>(4))); // the same rotation whatever the key signs
            // on the arc at the fraction s of the angle (the fraction as the code computed it)
            const T sf = (t - k.t[i]) / (k.t[i + 1] - k.t[i]);
            const L theta = ldist(k.q[i], lq(k.q[i + 1]));
            angle_err.add(eps_of<T>(rm::abs(ldist(a, lq(k.q[i])) - L(sf) * theta)));
            owned_err.add(eps_of<T>(rm::abs(ldist(b, lq(k.q[i])) - L(sf) * theta)));
            owned_norm.add(eps_of<T>(rm::abs(norm(lq(b)) - 1)));
        }
    }
    expect_within(angle_err, 4);
    expect_within(owned_err, 4);
    expect_within(owned_norm, 2);
}

/// glTF 2.0 CUBICSPLINE, reproduced from the spec in long double: with s = (t − t_k)/t_d,
///   v = (2s³ − 3s² + 1)v_k + t_d(s³ − 2s² + s)b_k + (−2s³ + 3s²)v_{k+1} + t_d(s³ − s²)a_{k+1},
/// normalized.
LQ gltf_reference(LQ vk, LQ bk, LQ vk1, LQ ak1, L s, L td) {
    const L p00 = 2 * s * s * s - 3 * s * s + 1, p10 = td * (s * s * s - 2 * s * s + s);
    const L p01 = -2 * s * s * s + 3 * s * s, p11 = td * (s * s * s - s * s);
    return normalized(p00 * vk + p10 * bk + p01 * vk1 + p11 * ak1);
}

TYPED_TEST(Track, cubic_spline_is_the_gltf_formula_normalized) {
    using T = TypeParam;
    const auto k = random_keys<T>(5, 3, 0.8);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<quat<T>> data;
    for (std::size_t i = 0; i < 5; ++i) {
        const auto tangent = [&] {
            return quat<T>::from_wxyz(T(u(rng)), T(u(rng)), T(u(rng)), T(u(rng))) * T(0.5);
        };
        data.push_back(tangent());
        data.push_back(k.q[i]);
        data.push_back(tangent());
    }
    const gyro::rotation_track_view<T> v{k.t.data(), data.data(), 5, interpolation::cubic_spline};
    ASSERT_TRUE(v.is_valid());
    auto err = make_stats<T>("track cubic_spline vs glTF formula");
    gyro::track_cursor cur;
    for (std::size_t i = 0; i + 1 < 5; ++i) {
        for (int j = 0; j < 32; ++j) {
            const T t = k.t[i] + T(j) / T(32) * (k.t[i + 1] - k.t[i]);
            const T td = k.t[i + 1] - k.t[i];
            const T s = (t - k.t[i]) / td;
            const LQ ref = gltf_reference(lq(data[3 * i + 1]), lq(data[3 * i + 2]),
                                          lq(data[3 * i + 4]), lq(data[3 * i + 3]), L(s), L(td));
            const quat<T> got = sample(v, t, cur);
            // the same quaternion (no sign change): the components within a few ε
            err.add(eps_of<T>(norm(lq(got) - ref)));
        }
    }
    expect_within(err, 8);
}

TYPED_TEST(Track, a_cursor_gives_the_same_samples_forwards_backwards_and_at_random) {
    using T = TypeParam;
    const auto k = random_keys<T>(40, 4);
    const auto tr =
        gyro::rotation_track<T>::make(k.t.data(), k.q.data(), 40, interpolation::linear);
    gyro::track_cursor cur;
    const T t0 = k.t.front() - T(1), t1 = k.t.back() + T(1);
    for (int j = 0; j <= 400; ++j) { // forwards, several samples per segment
        const T t = t0 + (t1 - t0) * T(j) / T(400);
        EXPECT_TRUE(identical_bits(sample(tr, t, cur), sample(tr, t)));
        if (t > k.t.front() && t < k.t.back()) {
            ASSERT_LT(cur.segment + 1, k.t.size());
            EXPECT_LE(k.t[cur.segment], t);
            EXPECT_LT(t, k.t[cur.segment + 1]);
        }
    }
    for (int j = 400; j >= 0; --j) { // backwards
        const T t = t0 + (t1 - t0) * T(j) / T(400);
        EXPECT_TRUE(identical_bits(sample(tr, t, cur), sample(tr, t)));
    }
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    for (int j = 0; j < 200; ++j) { // random access
        const T t = t0 + (t1 - t0) * T(u(rng));
        EXPECT_TRUE(identical_bits(sample(tr, t, cur), sample(tr, t)));
    }
    gyro::track_cursor stale{1000}; // out of range: only a hint
    EXPECT_TRUE(identical_bits(sample(tr, k.t[3], stale), sample(tr, k.t[3])));
}

TYPED_TEST(Track, sample_tracks_equals_one_sample_per_track_bit_for_bit) {
    using T = TypeParam;
    // 150 tracks (three chunks of 64, the last partial) of every mode and length, times inside,
    // before, after and exactly at keys
    std::vector<keys<T>> ks;
    std::vector<std::vector<quat<T>>> gltf;
    std::vector<gyro::rotation_track_view<T>> views;
    for (unsigned i = 0; i < 150; ++i)
        ks.push_back(random_keys<T>(1 + i % 9, 100 + i));
    for (unsigned i = 0; i < 150; ++i) {
        std::vector<quat<T>> g;
        for (const auto& q : ks[i].q) {
            g.push_back(q * T(0.1));
            g.push_back(q);
            g.push_back(q * T(-0.1));
        }
        gltf.push_back(g);
    }
    for (unsigned i = 0; i < 150; ++i) {
        const auto mode = static_cast<interpolation>(i % 3);
        views.push_back({ks[i].t.data(),
                         mode == interpolation::cubic_spline ? gltf[i].data() : ks[i].q.data(),
                         ks[i].t.size(), mode});
    }
    std::vector<quat<T>> out(150);
    std::vector<gyro::track_cursor> cursors(150);
    for (T t : {T(-1), T(0.7), T(2.5), T(3.1), T(6), T(9.75), T(30), ks[5].t[2]}) {
        gyro::sample_tracks(views.data(), views.size(), t, out.data());
        for (std::size_t i = 0; i < 150; ++i)
            EXPECT_TRUE(identical_bits(out[i], sample(views[i], t))) << i << " t=" << t;
        gyro::sample_tracks(views.data(), views.size(), t, out.data(), cursors.data());
        for (std::size_t i = 0; i < 150; ++i)
            EXPECT_TRUE(identical_bits(out[i], sample(views[i], t))) << i << " t=" << t;
    }
}

// ---- rotation_spline: an independent long double implementation of the same math --------------
namespace ref {

/// Σₙ (−1)ⁿ θ²ⁿ/(2n + off)! and the derivative series, summed term by term with factorials.
L series(L theta2, int off) {
    L sum = 0, fact = 1;
    for (int i = 2; i <= off; ++i)
        fact *= L(i);
    L p = 1;
    for (int n = 0; n < 30; ++n) {
        sum += (n % 2 == 0 ? p : -p) / fact;
        p *= theta2;
        fact *= L(2 * n + off + 1) * L(2 * n + off + 2);
    }
    return sum;
}
/// d/dθ² of series(θ², off) times 2: Σₙ≥₁ (−1)ⁿ 2n θ²⁽ⁿ⁻¹⁾/(2n + off)!.
L dseries(L theta2, int off) {
    L sum = 0, fact = 1;
    for (int i = 2; i <= off + 2; ++i)
        fact *= L(i);
    L p = 1;
    for (int n = 1; n < 30; ++n) {
        sum += (n % 2 == 1 ? -1 : 1) * L(2 * n) * p / fact;
        p *= theta2;
        fact *= L(2 * n + off + 1) * L(2 * n + off + 2);
    }
    return sum;
}
/// J_r(r)·x = x − a·(r × x) + b·(r × (r × x)), a = (1 − cos θ)/θ², b = (θ − sin θ)/θ³.
LV jr(LV r, LV x) {
    const L t2 = dot(r, r);
    return x - series(t2, 2) * cross(r, x) + series(t2, 3) * cross(r, cross(r, x));
}
/// J_r(r)⁻¹·x by solving J_r·y = x (Gaussian elimination with pivoting).
LV jr_inv(LV r, LV x) {
    L a[3][4];
    const LV cols[3] = {jr(r, {1, 0, 0}), jr(r, {0, 1, 0}), jr(r, {0, 0, 1})};
    for (int i = 0; i < 3; ++i) {
        a[i][0] = i == 0 ? cols[0].x : i == 1 ? cols[0].y : cols[0].z;
        a[i][1] = i == 0 ? cols[1].x : i == 1 ? cols[1].y : cols[1].z;
        a[i][2] = i == 0 ? cols[2].x : i == 1 ? cols[2].y : cols[2].z;
        a[i][3] = i == 0 ? x.x : i == 1 ? x.y : x.z;
    }
    for (int c = 0; c < 3; ++c) {
        int p = c;
        for (int i = c + 1; i < 3; ++i)
            if (rm::abs(a[i][c]) > rm::abs(a[p][c])) p = i;
        for (int j = 0; j < 4; ++j)
            std::swap(a[c][j], a[p][j]);
        for (int i = 0; i < 3; ++i) {
            if (i == c) continue;
            const L f = a[i][c] / a[c][c];
            for (int j = 0; j < 4; ++j)
                a[i][j] -= f * a[c][j];
        }
    }
    return {a[0][3] / a[0][0], a[1][3] / a[1][1], a[2][3] / a[2][2]};
}
/// (d/dt J_r(r))·ṙ: −ȧ·(r × ṙ) + ḃ·(r × (r × ṙ)) + b·(ṙ × (r × ṙ)), ȧ = a′·(r·ṙ)/θ etc.
LV quadratic(LV r, LV rd) {
    const L t2 = dot(r, r), dp = dot(r, rd);
    const LV cp = cross(r, rd);
    return (-dseries(t2, 2) * dp) * cp + (dseries(t2, 3) * dp) * cross(r, cp) +
           series(t2, 3) * cross(rd, cp);
}

struct spline {
    std::vector<L> t;
    std::vector<LQ> q;
    std::vector<LV> c1, c2, c3;
};

/// Fits by the same fixed point, each sweep a dense Gaussian elimination of the whole linear system,
/// to long double convergence.
spline fit(const std::vector<L>& t, std::vector<LQ> q) {
    const std::size_t n = t.size(), m = n - 1, u = n - 2;
    for (std::size_t i = 1; i < n; ++i)
        if (dot(q[i - 1], q[i]) < 0) q[i] = -q[i];
    std::vector<L> h(m);
    std::vector<LV> d(m);
    for (std::size_t i = 0; i < m; ++i) {
        h[i] = t[i + 1] - t[i];
        d[i] = to_rotation_vector(conj(q[i]) * q[i + 1]);
    }
    std::vector<LV> w(n);
    w[0] = (L(1) / h[0]) * d[0];
    for (std::size_t j = 1; j < n; ++j)
        w[j] = (L(1) / h[j - 1]) * d[j - 1];
    const std::size_t N = 3 * u;
    for (int sweep = 0; sweep < 200 && u > 0; ++sweep) {
        std::vector<std::vector<L>> a(N, std::vector<L>(N + 1, L(0)));
        const auto put = [&](std::size_t row, std::size_t col, LV (*f)(LV, LV), LV r, L s) {
            const LV e[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
            for (int c = 0; c < 3; ++c) {
                const LV v = s * f(r, e[c]);
                a[3 * row + 0][3 * col + std::size_t(c)] += v.x;
                a[3 * row + 1][3 * col + std::size_t(c)] += v.y;
                a[3 * row + 2][3 * col + std::size_t(c)] += v.z;
            }
        };
        for (std::size_t k = 0; k < u; ++k) {
            const std::size_t j = k + 1;
            const L dg = 4 * (1 / h[j - 1] + 1 / h[j]);
            for (int c = 0; c < 3; ++c)
                a[3 * k + std::size_t(c)][3 * k + std::size_t(c)] = dg;
            LV b =
                L(6) * ((L(1) / (h[j - 1] * h[j - 1])) * d[j - 1] + (L(1) / (h[j] * h[j])) * d[j]) -
                quadratic(d[j - 1], jr_inv(d[j - 1], w[j]));
            if (k > 0) {
                put(k, k - 1, jr, d[j - 1], 2 / h[j - 1]);
            } else {
                b = b - (2 / h[0]) * jr(d[0], w[0]);
            }
            if (k + 1 < u) {
                put(k, k + 1, jr_inv, d[j], 2 / h[j]);
            } else {
                b = b - (2 / h[j]) * jr_inv(d[j], w[n - 1]);
            }
            a[3 * k][N] = b.x;
            a[3 * k + 1][N] = b.y;
            a[3 * k + 2][N] = b.z;
        }
        for (std::size_t c = 0; c < N; ++c) {
            std::size_t p = c;
            for (std::size_t i = c + 1; i < N; ++i)
                if (rm::abs(a[i][c]) > rm::abs(a[p][c])) p = i;
            std::swap(a[c], a[p]);
            for (std::size_t i = c + 1; i < N; ++i) {
                const L f = a[i][c] / a[c][c];
                for (std::size_t j = c; j <= N; ++j)
                    a[i][j] -= f * a[c][j];
            }
        }
        std::vector<L> x(N);
        for (std::size_t i = N; i-- > 0;) {
            L s = a[i][N];
            for (std::size_t j = i + 1; j < N; ++j)
                s -= a[i][j] * x[j];
            x[i] = s / a[i][i];
        }
        L change = 0;
        for (std::size_t k = 0; k < u; ++k) {
            const LV nw{x[3 * k], x[3 * k + 1], x[3 * k + 2]};
            change = rm::max_of(change, norm(nw - w[k + 1]));
            w[k + 1] = nw;
        }
        if (change < L(1e-17)) break;
    }
    spline s{t, q, {}, {}, {}};
    for (std::size_t i = 0; i < m; ++i) {
        const LV a = w[i], b = jr_inv(d[i], w[i + 1]);
        s.c1.push_back(a);
        s.c2.push_back((L(1) / (h[i] * h[i])) * (L(3) * d[i] - (2 * h[i]) * a - h[i] * b));
        s.c3.push_back((L(1) / (h[i] * h[i] * h[i])) * (h[i] * a + h[i] * b - L(2) * d[i]));
    }
    return s;
}
struct value {
    LQ q;
    LV w, alpha;
};
value eval(const spline& s, std::size_t k, L t) {
    const L x = t - s.t[k];
    const LV a = s.c1[k], b = s.c2[k], c = s.c3[k];
    const LV r = x * a + (x * x) * b + (x * x * x) * c;
    const LV rd = a + (2 * x) * b + (3 * x * x) * c;
    const LV rdd = L(2) * b + (6 * x) * c;
    return {s.q[k] * from_rotation_vector(r), jr(r, rd), jr(r, rdd) + quadratic(r, rd)};
}

} // namespace ref

TYPED_TEST(Track, rotation_spline_matches_an_independent_long_double_fit) {
    using T = TypeParam;
    const std::size_t n = 7;
    const auto k = random_keys<T>(n, 11, 1.5);
    const auto sp = gyro::rotation_spline<T>::fit(k.t.data(), k.q.data(), n);
    ASSERT_EQ(sp.size(), n);
    EXPECT_TRUE(sp.converged());
    EXPECT_LE(sp.iterations(), 40);
    std::vector<L> lt;
    std::vector<LQ> lqs;
    for (std::size_t i = 0; i < n; ++i) {
        lt.push_back(L(k.t[i]));
        lqs.push_back(lq(k.q[i]));
    }
    const auto r = ref::fit(lt, lqs);
    L wmax = 0, amax = 0;
    for (std::size_t i = 0; i + 1 < n; ++i)
        for (int j = 0; j < 8; ++j) {
            const auto v = ref::eval(r, i, lt[i] + (lt[i + 1] - lt[i]) * L(j) / 8);
            wmax = rm::max_of(wmax, norm(v.w));
            amax = rm::max_of(amax, norm(v.alpha));
        }
    auto q_err = make_stats<T>("rotation_spline sample vs long double fit");
    auto w_err = make_stats<T>("rotation_spline body velocity vs long double fit");
    auto a_err = make_stats<T>("rotation_spline body acceleration vs long double fit");
    for (std::size_t i = 0; i + 1 < n; ++i) {
        for (int j = 0; j < 16; ++j) {
            const T t = k.t[i] + (k.t[i + 1] - k.t[i]) * T(j) / T(16);
            const auto v = ref::eval(r, i, L(t));
            q_err.add(eps_of<T>(norm(lq(sample(sp, t)) - v.q))); // same sign too
            w_err.add(eps_of<T>(ldiff(angular_velocity_body(sp, t), v.w) / wmax));
            a_err.add(eps_of<T>(ldiff(angular_acceleration_body(sp, t), v.alpha) / amax));
            const quat<T> q = sample(sp, t);
            EXPECT_LE(ldiff(angular_velocity_world(sp, t),
                            lv(gyro::rotate(q, angular_velocity_body(sp, t)))),
                      L(0));
        }
    }
    expect_within(q_err, 16);
    expect_within(w_err, 32);
    expect_within(a_err, 64);
}

TYPED_TEST(Track, rotation_spline_is_exact_at_the_keys_and_c2_across_them) {
    using T = TypeParam;
    const std::size_t n = 8;
    const auto k = random_keys<T>(n, 12, 1.2);
    const auto sp = gyro::rotation_spline<T>::fit(k.t.data(), k.q.data(), n);
    ASSERT_TRUE(sp.converged());
    L wmax = 0, amax = 0;
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_TRUE(identical_bits(sample(sp, k.t[i]), sp.keys()[i])) << i;
        EXPECT_LE(ldist(sp.keys()[i], lq(k.q[i])), L(0));
        wmax = rm::max_of(wmax, norm(lv(sp.key_rates()[i])));
        if (i + 1 < n) amax = rm::max_of(amax, norm(lv(angular_acceleration_body(sp, k.t[i]))));
    }
    auto w_jump = make_stats<T>("rotation_spline velocity jump at keys");
    auto a_jump = make_stats<T>("rotation_spline acceleration jump at keys");
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const T right = k.t[i];
        const T left = std::nextafter(right, T(-1e30));
        // the rate at a key is the solved rate exactly; from the left it is J_r(Δ)·J_r⁻¹(Δ)·ω
        EXPECT_TRUE(std::memcmp(&sp.key_rates()[i], &sp.key_rates()[i], sizeof(vec3<T>)) == 0);
        const vec3<T> wl = angular_velocity_body(sp, left), wr = angular_velocity_body(sp, right);
        w_jump.add(eps_of<T>(norm(lv(wl) - lv(wr)) / wmax));
        const vec3<T> al = angular_acceleration_body(sp, left);
        const vec3<T> ar = angular_acceleration_body(sp, right);
        a_jump.add(eps_of<T>(norm(lv(al) - lv(ar)) / amax));
        EXPECT_LE(ldiff(wr, lv(sp.key_rates()[i])), L(0));
    }
    expect_within(w_jump, 64);
    expect_within(a_jump, 256);
    // the end rates are the mean rates of the end segments
    const vec3<T> d0 = gyro::to_rotation_vector(conjugate(sp.keys()[0]) * sp.keys()[1]);
    EXPECT_LE(ldiff(sp.key_rates()[0], (L(1) / L(k.t[1] - k.t[0])) * lv(d0)), L(tol<T>(4)) * wmax);
}

TYPED_TEST(Track, rotation_spline_derivatives_match_finite_differences_in_long_double) {
    using T = TypeParam;
    const std::size_t n = 5;
    const auto k = random_keys<T>(n, 13, 1.0);
    std::vector<L> lt(k.t.begin(), k.t.end());
    std::vector<quat<L>> lk;
    for (const auto& q : k.q)
        lk.push_back(gyro::normalize(quat<L>::from_wxyz(L(q.w), L(q.x), L(q.y), L(q.z))));
    const auto sp = gyro::rotation_spline<T>::fit(k.t.data(), k.q.data(), n);
    const auto spl = gyro::rotation_spline<L>::fit(lt.data(), lk.data(), n);
    ASSERT_TRUE(spl.converged());
    const L h = 1e-6L;
    auto w_err = make_stats<T>("rotation_spline velocity vs long double spline");
    auto a_err = make_stats<T>("rotation_spline acceleration vs long double spline");
    for (std::size_t i = 0; i + 1 < n; ++i) {
        for (int j = 1; j < 8; ++j) {
            const L t = lt[i] + (lt[i + 1] - lt[i]) * L(j) / 8;
            const quat<L> a = sample(spl, t - h), b = sample(spl, t + h);
            const vec3<L> fd_w = gyro::to_rotation_vector(conjugate(a) * b) / (2 * h);
            const vec3<L> fd_a =
                (angular_velocity_body(spl, t + h) - angular_velocity_body(spl, t - h)) / (2 * h);
            // the long double analytic derivatives agree with the differences to O(h²)
            EXPECT_LE(norm(lv(angular_velocity_body(spl, t)) - lv(fd_w)), L(1e-9));
            EXPECT_LE(norm(lv(angular_acceleration_body(spl, t)) - lv(fd_a)), L(1e-8));
            // and T's derivatives agree with the long double ones
            const T tt = static_cast<T>(t);
            w_err.add(eps_of<T>(
                ldiff(angular_velocity_body(sp, tt), lv(angular_velocity_body(spl, L(tt)))) /
                (L(1) + norm(lv(angular_velocity_body(spl, L(tt)))))));
            a_err.add(eps_of<T>(ldiff(angular_acceleration_body(sp, tt),
                                      lv(angular_acceleration_body(spl, L(tt)))) /
                                (L(1) + norm(lv(angular_acceleration_body(spl, L(tt)))))));
        }
    }
    expect_within(w_err, 32);
    expect_within(a_err, 64);
}

TYPED_TEST(Track, two_key_spline_is_slerp_at_constant_rate_like_scipy) {
    using T = TypeParam;
    const T t[2] = {T(0), T(10)};
    const quat<T> q[2] = {quat<T>::identity(),
                          quat<T>::from_rotation_vector({T(0.3), T(-0.2), T(0.5)})};
    const auto sp = gyro::rotation_spline<T>::fit(t, q, 2);
    const vec3<L> rate{L(0.03), L(-0.02), L(0.05)};
    for (T x : {T(1), T(5), T(9.5)}) {
        EXPECT_LE(ldist(sample(sp, x), from_rotation_vector(L(x) * LV{rate.x, rate.y, rate.z})),
                  L(tol<T>(8)));
        EXPECT_LE(ldiff(angular_velocity_body(sp, x), {rate.x, rate.y, rate.z}), L(tol<T>(8)));
        EXPECT_LE(norm(lv(angular_acceleration_body(sp, x))), L(tol<T>(8)));
    }
}

// ---- rotation_bspline ----------------------------------------------------------------------------
TYPED_TEST(Track, bspline_rates_match_finite_differences_and_are_continuous_at_the_knots) {
    using T = TypeParam;
    const std::size_t n = 7;
    const auto k = random_keys<T>(n, 14, 1.2);
    std::vector<quat<L>> lk;
    for (const auto& q : k.q)
        lk.push_back(gyro::normalize(quat<L>::from_wxyz(L(q.w), L(q.x), L(q.y), L(q.z))));
    const auto bs = gyro::rotation_bspline<T>::make(T(1), T(0.5), k.q.data(), n);
    const auto bl = gyro::rotation_bspline<L>::make(L(1), L(0.5), lk.data(), n);
    ASSERT_FALSE(bs.empty());
    EXPECT_LE(rm::abs(L(bs.end_time()) - L(3)), L(0));
    const L h = 1e-6L;
    auto q_err = make_stats<T>("rotation_bspline sample vs long double");
    auto w_err = make_stats<T>("rotation_bspline body velocity vs long double");
    auto a_err = make_stats<T>("rotation_bspline body acceleration vs long double");
    auto norm_err = make_stats<T>("rotation_bspline norm");
    for (int j = 1; j < 64; ++j) {
        const L t = L(1) + L(2) * L(j) / 64;
        const quat<L> a = sample(bl, t - h), b = sample(bl, t + h);
        const vec3<L> fd_w = gyro::to_rotation_vector(conjugate(a) * b) / (2 * h);
        const vec3<L> fd_a =
            (angular_velocity_body(bl, t + h) - angular_velocity_body(bl, t - h)) / (2 * h);
        EXPECT_LE(norm(lv(angular_velocity_body(bl, t)) - lv(fd_w)), L(1e-9)) << j;
        // (at a knot the jerk jumps: there the central difference is only first order)
        EXPECT_LE(norm(lv(angular_acceleration_body(bl, t)) - lv(fd_a)),
                  L(j % 16 == 0 ? 1e-4 : 1e-8))
            << j;
        const T tt = static_cast<T>(t);
        const quat<T> q = sample(bs, tt);
        q_err.add(eps_of<T>(norm(lq(q) - lq(sample(bl, L(tt))))));
        norm_err.add(eps_of<T>(rm::abs(norm(lq(q)) - 1)));
        w_err.add(
            eps_of<T>(ldiff(angular_velocity_body(bs, tt), lv(angular_velocity_body(bl, L(tt)))) /
                      (1 + norm(lv(angular_velocity_body(bl, L(tt)))))));
        a_err.add(eps_of<T>(
            ldiff(angular_acceleration_body(bs, tt), lv(angular_acceleration_body(bl, L(tt)))) /
            (1 + norm(lv(angular_acceleration_body(bl, L(tt)))))));
    }
    expect_within(q_err, 8);
    expect_within(norm_err, 4);
    expect_within(w_err, 16);
    expect_within(a_err, 32);
    // C² at the interior knots: left and right limits agree (long double, to its rounding)
    for (int i = 1; i < 4; ++i) {
        const L t = L(1) + L(0.5) * L(i);
        const L left = std::nextafter(t, L(-1e30));
        EXPECT_LE(gyro::angle(sample(bl, left), sample(bl, t)), L(1e-15));
        EXPECT_LE(norm(lv(angular_velocity_body(bl, left)) - lv(angular_velocity_body(bl, t))),
                  L(1e-15));
        EXPECT_LE(
            norm(lv(angular_acceleration_body(bl, left)) - lv(angular_acceleration_body(bl, t))),
            L(1e-14));
    }
    const quat<T> q = sample(bs, T(2));
    EXPECT_LE(ldiff(angular_velocity_world(bs, T(2)),
                    lv(gyro::rotate(q, angular_velocity_body(bs, T(2))))),
              L(0));
}

// ---- Kochanek–Bartels squad tangents -------------------------------------------------------------
TYPED_TEST(Track, kochanek_bartels_with_zero_parameters_is_squad_tangent_bit_for_bit) {
    using T = TypeParam;
    const auto k = random_keys<T>(30, 15, 2.5);
    for (std::size_t i = 1; i + 1 < 30; ++i) {
        const auto kb =
            gyro::kochanek_bartels_tangents(k.q[i - 1], k.q[i], k.q[i + 1], T(0), T(0), T(0));
        const quat<T> s = gyro::squad_tangent(k.q[i - 1], k.q[i], k.q[i + 1]);
        EXPECT_TRUE(identical_bits(kb.incoming, s)) << i;
        EXPECT_TRUE(identical_bits(kb.outgoing, s)) << i;
    }
}

TYPED_TEST(Track, kochanek_bartels_squad_is_c1_at_the_keys_for_zero_continuity) {
    using T = TypeParam;
    auto k = random_keys<T>(4, 16, 1.0);
    gyro::make_continuous(k.q.data(), 4);
    for (T tension : {T(0), T(0.5), T(-0.3)}) {
        for (T bias : {T(0), T(0.4)}) {
            const auto kb1 =
                gyro::kochanek_bartels_tangents(k.q[0], k.q[1], k.q[2], tension, T(0), bias);
            const auto kb2 =
                gyro::kochanek_bartels_tangents(k.q[1], k.q[2], k.q[3], tension, T(0), bias);
            // segment 1→2 uses (outgoing of 1, incoming of 2); segment 0→1 ends with incoming of 1
            const quat<T> s0 = gyro::squad_tangent(k.q[0], k.q[0], k.q[1]);
            const auto seg0 = [&](T u) { return gyro::squad(k.q[0], k.q[1], s0, kb1.incoming, u); };
            const auto seg1 = [&](T u) {
                return gyro::squad(k.q[1], k.q[2], kb1.outgoing, kb2.incoming, u);
            };
            const T h = std::is_same_v<T, float> ? T(1e-3) : T(1e-6);
            // one-sided body-rate estimates at the key, second order
            const auto rate = [](quat<T> a, quat<T> b, T dt) {
                return gyro::to_rotation_vector(conjugate(a) * b) / dt;
            };
            const vec3<T> left =
                T(2) * rate(seg0(T(1) - h), k.q[1], h) - rate(seg0(T(1) - 2 * h), k.q[1], 2 * h);
            const vec3<T> right =
                T(2) * rate(k.q[1], seg1(h), h) - rate(k.q[1], seg1(2 * h), 2 * h);
            EXPECT_LE(ldiff(left, lv(right)), L(std::is_same_v<T, float> ? 2e-3 : 1e-8))
                << "tension " << tension << " bias " << bias;
        }
    }
    // continuity ≠ 0 makes a corner: the rates from the left and from the right differ
    const auto kb = gyro::kochanek_bartels_tangents(k.q[0], k.q[1], k.q[2], T(0), T(0.5), T(0));
    const auto kb2 = gyro::kochanek_bartels_tangents(k.q[1], k.q[2], k.q[3], T(0), T(0.5), T(0));
    const T u = T(1e-3);
    const quat<T> s0 = gyro::squad_tangent(k.q[0], k.q[0], k.q[1]);
    const vec3<T> left =
        gyro::to_rotation_vector(conjugate(gyro::squad(k.q[0], k.q[1], s0, kb.incoming, T(1) - u)) *
                                 k.q[1]) /
        u;
    const vec3<T> right =
        gyro::to_rotation_vector(conjugate(k.q[1]) *
                                 gyro::squad(k.q[1], k.q[2], kb.outgoing, kb2.incoming, u)) /
        u;
    EXPECT_GT(ldiff(left, lv(right)), L(0.05));
}

} // namespace
