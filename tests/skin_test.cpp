// Unit tests of gyro/skin.hpp: linear blend and dual-quaternion skinning of many vertices.
// - Against the same loops written with GLM (weighted sums of glm::mat4; glm::dualquat blend with
//   GLM's hemisphere rule, normalize and dq * v).
// - Against the long double/__float128 reference (support/rigid_reference.hpp), in ε.
// - Laws: one joint with weight 1 is that joint's motion; identity joints leave the mesh alone;
//   DQS keeps every blended transform rigid (distances to the joint axis are kept under a twist),
//   where LBS collapses (the candy wrapper); normals come out unit.
// - The SIMD paths (float, double) against the scalar loops detail::skin_*_scalar: every vertex
//   count from 0 to 40 and a few larger (tails of every length), normals on and off, joint indices
//   of type uint8_t, uint16_t and int, a vertex with vanishing weights among the others, joint
//   matrices 64-byte aligned and not (the LBS kernels read them in place or from an aligned copy).
#include <gyro/interop/glm.hpp>
#include <gyro/skin.hpp>

#include "support/property.hpp"
#include "support/reference.hpp"
#include "support/rigid_reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <glm/glm.hpp>
#include <glm/gtx/norm.hpp> // before dual_quaternion.hpp: it calls length2 unqualified
#include <glm/gtx/dual_quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace {

using namespace gyro_test;
using gyro::dual_quat;
using gyro::mat4;
using gyro::quat;
using gyro::rigid;
using gyro::vec3;

template <class T> class Skin : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(Skin, scalar_types, );
template <class T> class SkinGlm : public ::testing::Test {};
using glm_types = gyro_test::float_and_double;
TYPED_TEST_SUITE(SkinGlm, glm_types, );

template <class T> struct mesh {
    std::vector<rigid<T>> poses;
    std::vector<mat4<T>> matrices;
    std::vector<dual_quat<T>> dqs;
    std::vector<std::uint16_t> joints;
    std::vector<T> weights;
    std::vector<vec3<T>> positions, normals;
};
/// n vertices, 6 joints of random pose, 4 random influences per vertex (weights summing to 1
/// to rounding, one of them sometimes 0), unit normals.
template <class T> mesh<T> random_mesh(std::size_t n, std::uint64_t seed) {
    mesh<T> m;
    const auto qs = random_unit_quats<T>(6, seed);
    const auto ts = random_vectors<T>(6, seed + 1, -1, 1);
    for (std::size_t i = 0; i < 6; ++i) {
        m.poses.push_back(rigid<T>::from_rotation_translation(qs[i], ts[i]));
        m.matrices.push_back(to_matrix4(m.poses.back()));
        m.dqs.push_back(from_rigid(m.poses.back()));
    }
    sampler s(seed + 2);
    m.positions = random_vectors<T>(n, seed + 3, -1, 0.5L);
    m.normals = random_unit_vectors<T>(n, seed + 4);
    for (std::size_t v = 0; v < n; ++v) {
        T w[4], sum = 0;
        for (int k = 0; k < 4; ++k) {
            m.joints.push_back(static_cast<std::uint16_t>(s.bits() % 6));
            w[k] = (k == 3 && v % 3 == 0) ? T(0) : static_cast<T>(s.uniform(0.05L, 1));
            sum += w[k];
        }
        for (int k = 0; k < 4; ++k)
            m.weights.push_back(w[k] / sum);
    }
    return m;
}
template <class T> T vec_error(vec3<T> a, vec3<T> b) { return gyro::length(a - b); }

TYPED_TEST(Skin, one_joint_with_full_weight_moves_the_vertex_by_that_joint) {
    using T = TypeParam;
    mesh<T> m = random_mesh<T>(50, 71);
    for (std::size_t v = 0; v < 50; ++v)
        for (int k = 0; k < 4; ++k) {
            m.joints[4 * v + std::size_t(k)] = std::uint16_t(v % 6);
            m.weights[4 * v + std::size_t(k)] = k == 0 ? T(1) : T(0);
        }
    std::vector<vec3<T>> pl(50), nl(50), pd(50), nd(50);
    gyro::skin_linear(m.matrices.data(), 6, m.joints.data(), m.weights.data(), 50,
                      m.positions.data(), pl.data(), m.normals.data(), nl.data());
    gyro::skin_dual_quat(m.dqs.data(), 6, m.joints.data(), m.weights.data(), 50, m.positions.data(),
                         pd.data(), m.normals.data(), nd.data());
    for (std::size_t v = 0; v < 50; ++v) {
        const rigid<T>& r = m.poses[v % 6];
        const T scale = T(1) + gyro::length(r.translation) + gyro::length(m.positions[v]);
        EXPECT_LE(vec_error(pl[v], transform_point(r, m.positions[v])), tol<T>(8) * scale);
        EXPECT_LE(vec_error(pd[v], transform_point(r, m.positions[v])), tol<T>(16) * scale);
        EXPECT_LE(vec_error(nl[v], transform_vector(r, m.normals[v])), tol<T>(8));
        EXPECT_LE(vec_error(nd[v], transform_vector(r, m.normals[v])), tol<T>(8));
    }
}

TYPED_TEST(Skin, identity_joints_leave_the_mesh_alone_and_normals_stay_unit) {
    using T = TypeParam;
    mesh<T> m = random_mesh<T>(100, 72);
    std::vector<mat4<T>> id(6);
    std::vector<dual_quat<T>> idq(6);
    std::vector<vec3<T>> p(100), n(100);
    gyro::skin_linear(id.data(), 6, m.joints.data(), m.weights.data(), 100, m.positions.data(),
                      p.data(), m.normals.data(), n.data());
    for (std::size_t v = 0; v < 100; ++v) {
        EXPECT_LE(vec_error(p[v], m.positions[v]), tol<T>(4) * gyro::length(m.positions[v]));
        EXPECT_LE(vec_error(n[v], m.normals[v]), tol<T>(4));
    }
    gyro::skin_dual_quat(idq.data(), 6, m.joints.data(), m.weights.data(), 100, m.positions.data(),
                         p.data(), m.normals.data(), n.data());
    for (std::size_t v = 0; v < 100; ++v) {
        EXPECT_LE(vec_error(p[v], m.positions[v]), tol<T>(4) * gyro::length(m.positions[v]));
        EXPECT_LE(vec_error(n[v], m.normals[v]), tol<T>(4));
    }
    // Random joints: unit normals from both, and positions only without normals too.
    std::vector<vec3<T>> q(100);
    gyro::skin_linear(m.matrices.data(), 6, m.joints.data(), m.weights.data(), 100,
                      m.positions.data(), p.data(), m.normals.data(), n.data());
    gyro::skin_linear(m.matrices.data(), 6, m.joints.data(), m.weights.data(), 100,
                      m.positions.data(), q.data());
    for (std::size_t v = 0; v < 100; ++v) {
        EXPECT_EQ(p[v], q[v]);
        EXPECT_LE(std::fabs(gyro::length(n[v]) - T(1)), tol<T>(2));
    }
    gyro::skin_dual_quat(m.dqs.data(), 6, m.joints.data(), m.weights.data(), 100,
                         m.positions.data(), p.data(), m.normals.data(), n.data());
    for (std::size_t v = 0; v < 100; ++v)
        EXPECT_LE(std::fabs(gyro::length(n[v]) - T(1)), tol<T>(4));
}

TYPED_TEST(Skin, twisting_half_way_collapses_lbs_but_not_dqs) {
    using T = TypeParam;
    // Two joints at the origin, the second twisted by a half turn about x; a vertex at distance 1
    // from the axis with half its weight on each.
    std::vector<mat4<T>> mats = {mat4<T>::identity(),
                                 to_matrix4(rigid<T>::from_rotation_translation(
                                     quat<T>::from_wxyz(T(0), T(1), T(0), T(0)), {}))};
    std::vector<dual_quat<T>> dqs = {dual_quat<T>::identity(),
                                     from_rigid(rigid<T>::from_rotation_translation(
                                         quat<T>::from_axis_angle({1, 0, 0}, T(3)), {}))};
    mats[1] = to_matrix4(to_rigid(dqs[1]));
    const std::uint8_t joints[4] = {0, 1, 0, 0};
    const T weights[4] = {T(0.5), T(0.5), T(0), T(0)};
    const vec3<T> p{T(0.25), T(0), T(1)};
    vec3<T> lbs, dqs_out;
    gyro::skin_linear(mats.data(), 2, joints, weights, 1, &p, &lbs);
    gyro::skin_dual_quat(dqs.data(), 2, joints, weights, 1, &p, &dqs_out);
    const T radius_lbs = std::hypot(lbs.y, lbs.z), radius_dqs = std::hypot(dqs_out.y, dqs_out.z);
    EXPECT_LT(radius_lbs, T(0.1));                        // cos(1.5) ≈ 0.07: collapsed
    EXPECT_LE(std::fabs(radius_dqs - T(1)), tol<T>(8));   // kept
    EXPECT_LE(std::fabs(dqs_out.x - T(0.25)), tol<T>(8)); // and no slide along the axis
}

TYPED_TEST(Skin, skinning_is_accurate_against_the_reference) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        using R = ref_t<T>;
        const std::size_t n = property_cases(500);
        const mesh<T> m = random_mesh<T>(n, 73);
        std::vector<vec3<T>> pl(n), pd(n);
        gyro::skin_linear(m.matrices.data(), 6, m.joints.data(), m.weights.data(), n,
                          m.positions.data(), pl.data());
        gyro::skin_dual_quat(m.dqs.data(), 6, m.joints.data(), m.weights.data(), n,
                             m.positions.data(), pd.data());
        auto sl = make_stats<T>("skin_linear position / (|p| + max |t|)");
        auto sd = make_stats<T>("skin_dual_quat position / (|p| + max |t|)");
        R tmax = 0;
        for (const rigid<T>& r : m.poses)
            tmax = rm::max_of(tmax, norm(promote(r.translation)));
        for (std::size_t v = 0; v < n; ++v) {
            const rvec3<R> p = promote(m.positions[v]);
            rvec3<R> lin{};
            rquat<R> br{0, 0, 0, 0}, bd{0, 0, 0, 0};
            const rquat<R> first = promote(m.dqs[m.joints[4 * v]].real);
            for (std::size_t k = 0; k < 4; ++k) {
                const std::size_t j = m.joints[4 * v + k];
                const R w = R(m.weights[4 * v + k]);
                // The matrix as given (rounded entries), applied in R.
                rvec3<R> mp{};
                const mat4<T>& a = m.matrices[j];
                mp.x = R(a(0, 0)) * p.x + R(a(0, 1)) * p.y + R(a(0, 2)) * p.z + R(a(0, 3));
                mp.y = R(a(1, 0)) * p.x + R(a(1, 1)) * p.y + R(a(1, 2)) * p.z + R(a(1, 3));
                mp.z = R(a(2, 0)) * p.x + R(a(2, 1)) * p.y + R(a(2, 2)) * p.z + R(a(2, 3));
                lin = lin + w * mp;
                const rquat<R> r = promote(m.dqs[j].real), d = promote(m.dqs[j].dual);
                const R s = dot(first, r) < 0 ? -w : w;
                br = br + s * r;
                bd = bd + s * d;
            }
            const R nr = norm(br);
            br = (R(1) / nr) * br;
            bd = (R(1) / nr) * bd;
            const rquat<R> tq = bd * conj(br);
            const rvec3<R> dq = rotate_normalized(br, p) + rvec3<R>{2 * tq.x, 2 * tq.y, 2 * tq.z};
            const R scale = (norm(p) + tmax) * R(gyro::epsilon<T>());
            sl.add(static_cast<double>(norm(promote(pl[v]) - lin) / scale));
            sd.add(static_cast<double>(norm(promote(pd[v]) - dq) / scale));
        }
        expect_within(sl, 8.0);
        expect_within(sd, 16.0);
    }
}

// The public (SIMD for float and double) functions against the scalar loops, vertex for vertex:
// both are within the reference bounds (8ε LBS, 16ε DQS, scaled as in the accuracy test), so they
// agree to twice that; normals to 32ε (unit vectors). Counts 0…40 and 61, 128, 257: every tail
// length of every kernel width. Vertex 5 (where present) has all four weights 0: position 0 and NaN
// normal for LBS, NaN everything for DQS, on both paths; its neighbours are unaffected.
/// The six joint matrices of a mesh, placed `offset` bytes past a 64-byte boundary: 0 (aligned:
/// the SIMD LBS reads them in place) and 16 (not: it copies them to an aligned buffer first when
/// there are at least four vertices per joint) — both paths run.
template <class T> struct placed_matrices {
    alignas(64) unsigned char bytes[6 * sizeof(mat4<T>) + 64];
    mat4<T>* at = nullptr;
    placed_matrices(const std::vector<mat4<T>>& m, std::size_t offset) {
        at = reinterpret_cast<mat4<T>*>(bytes + offset);
        for (std::size_t j = 0; j < 6; ++j)
            new (bytes + offset + j * sizeof(mat4<T>)) mat4<T>(m[j]);
    }
};

template <class T, class Index>
void check_simd_against_scalar(std::uint64_t seed, std::size_t matrix_offset) {
    std::vector<std::size_t> counts;
    for (std::size_t n = 0; n <= 40; ++n)
        counts.push_back(n);
    for (std::size_t n : {std::size_t(61), std::size_t(128), std::size_t(257)})
        counts.push_back(n);
    for (std::size_t n : counts) {
        mesh<T> m = random_mesh<T>(n, seed + n);
        std::vector<Index> joints(m.joints.begin(), m.joints.end());
        if (n > 5)
            for (int k = 0; k < 4; ++k)
                m.weights[20 + std::size_t(k)] = T(0);
        T tmax = 0;
        for (const rigid<T>& r : m.poses)
            tmax = std::fmax(tmax, gyro::length(r.translation));
        // Exact-size outputs (ASan sees any write past them); nullptr data for n = 0 is allowed.
        std::vector<vec3<T>> p1(n), n1(n), p2(n), n2(n), p3(n), p4(n), n4(n), p5(n);
        const vec3<T>* pos = m.positions.data();
        const vec3<T>* nrm = m.normals.data();
        const placed_matrices<T> mats(m.matrices, matrix_offset);
        gyro::skin_linear(mats.at, 6, joints.data(), m.weights.data(), n, pos, p1.data(), nrm,
                          n1.data());
        gyro::detail::skin_linear_scalar(m.matrices.data(), 6, joints.data(), m.weights.data(), n,
                                         pos, p2.data(), nrm, n2.data());
        gyro::skin_linear(mats.at, 6, joints.data(), m.weights.data(), n, pos, p3.data());
        gyro::skin_dual_quat(m.dqs.data(), 6, joints.data(), m.weights.data(), n, pos, p4.data(),
                             nrm, n4.data());
        gyro::skin_dual_quat(m.dqs.data(), 6, joints.data(), m.weights.data(), n, pos, p5.data());
        // The first 8 vertices alone (fewer than four per joint: the matrices read in place, not
        // from the aligned or packed copy that the whole call may use): bit for bit the same.
        if (n >= 8) {
            std::vector<vec3<T>> q(8), qn(8);
            gyro::skin_linear(mats.at, 6, joints.data(), m.weights.data(), 8, pos, q.data(), nrm,
                              qn.data());
            for (std::size_t v = 0; v < 8; ++v)
                if (v != 5) {
                    EXPECT_EQ(q[v], p1[v]) << "n = " << n << ", vertex " << v;
                    EXPECT_EQ(qn[v], n1[v]) << "n = " << n << ", vertex " << v;
                }
        }
        std::vector<vec3<T>> p6(n), n6(n);
        gyro::detail::skin_dual_quat_scalar(m.dqs.data(), 6, joints.data(), m.weights.data(), n,
                                            pos, p6.data(), nrm, n6.data());
        for (std::size_t v = 0; v < n; ++v) {
            SCOPED_TRACE(::testing::Message() << "n = " << n << ", vertex " << v);
            if (n > 5 && v == 5) {
                EXPECT_EQ(p1[v], (vec3<T>{0, 0, 0}));
                EXPECT_TRUE(std::isnan(n1[v].x) && std::isnan(n1[v].y) && std::isnan(n1[v].z));
                EXPECT_TRUE(std::isnan(p4[v].x) && std::isnan(p4[v].y) && std::isnan(p4[v].z));
                EXPECT_TRUE(std::isnan(n4[v].x) && std::isnan(n4[v].y) && std::isnan(n4[v].z));
                EXPECT_TRUE(std::isnan(p6[v].x) && std::isnan(n2[v].x));
                continue;
            }
            EXPECT_EQ(p1[v], p3[v]); // positions do not depend on whether normals are asked for
            EXPECT_EQ(p4[v], p5[v]);
            const T scale = gyro::length(m.positions[v]) + tmax;
            EXPECT_LE(vec_error(p1[v], p2[v]), tol<T>(16) * scale);
            EXPECT_LE(vec_error(n1[v], n2[v]), tol<T>(32));
            EXPECT_LE(vec_error(p4[v], p6[v]), tol<T>(32) * scale);
            EXPECT_LE(vec_error(n4[v], n6[v]), tol<T>(32));
        }
    }
}

TYPED_TEST(Skin, simd_paths_agree_with_the_scalar_loops_for_every_count_and_index_type) {
    using T = TypeParam;
    for (std::size_t offset : {std::size_t(0), std::size_t(16)}) {
        check_simd_against_scalar<T, std::uint8_t>(80, offset);
        check_simd_against_scalar<T, std::uint16_t>(81, offset);
        check_simd_against_scalar<T, int>(82, offset);
    }
}

TYPED_TEST(SkinGlm, skinning_agrees_with_the_same_loops_written_with_glm) {
    using T = TypeParam;
    using gm4 = glm::mat<4, 4, T>;
    using gdq = glm::tdualquat<T, glm::defaultp>;
    const std::size_t n = 300;
    const mesh<T> m = random_mesh<T>(n, 74);
    std::vector<vec3<T>> pl(n), pd(n), nl(n), nd(n);
    gyro::skin_linear(m.matrices.data(), 6, m.joints.data(), m.weights.data(), n,
                      m.positions.data(), pl.data(), m.normals.data(), nl.data());
    gyro::skin_dual_quat(m.dqs.data(), 6, m.joints.data(), m.weights.data(), n, m.positions.data(),
                         pd.data(), m.normals.data(), nd.data());
    for (std::size_t v = 0; v < n; ++v) {
        gm4 a(T(0));
        gdq b(glm::qua<T>(T(0), T(0), T(0), T(0)), glm::qua<T>(T(0), T(0), T(0), T(0)));
        const gdq first(gyro::to_glm(m.dqs[m.joints[4 * v]].real),
                        gyro::to_glm(m.dqs[m.joints[4 * v]].dual));
        for (std::size_t k = 0; k < 4; ++k) {
            const std::size_t j = m.joints[4 * v + k];
            const T w = m.weights[4 * v + k];
            a += gyro::to_glm(m.matrices[j]) * w;
            const gdq d(gyro::to_glm(m.dqs[j].real), gyro::to_glm(m.dqs[j].dual));
            b = b + d * (glm::dot(first.real, d.real) < T(0) ? -w : w);
        }
        b = glm::normalize(b);
        const glm::vec<3, T> p = gyro::to_glm(m.positions[v]);
        const vec3<T> gl = gyro::from_glm(glm::vec<3, T>(a * glm::vec<4, T>(p, T(1))));
        const vec3<T> gd = gyro::from_glm(b * p);
        const T scale = T(4) + gyro::length(m.positions[v]);
        EXPECT_LE(vec_error(pl[v], gl), tol<T>(16) * scale);
        EXPECT_LE(vec_error(pd[v], gd), tol<T>(32) * scale);
        // GLM's inverse transpose, turned round where the blend reverses orientation (det < 0):
        // gyro's cofactor normal is the one the transformed triangles' winding gives.
        const glm::mat<3, 3, T> a3(a);
        const T sign = glm::determinant(a3) < T(0) ? T(-1) : T(1);
        const vec3<T> gn = sign * gyro::from_glm(glm::normalize(glm::transpose(glm::inverse(a3)) *
                                                                gyro::to_glm(m.normals[v])));
        EXPECT_LE(vec_error(nl[v], gn), tol<T>(64));
        const vec3<T> gdn = gyro::from_glm(b.real * gyro::to_glm(m.normals[v]));
        EXPECT_LE(vec_error(nd[v], gdn), tol<T>(16));
    }
}

// GLM's dual-quaternion point transform (dq * v, the two-cross-product form) on the same poses, for
// docs/rigid.md's accuracy table (a loose bound: GLM is the cross-check here, not under test).
TYPED_TEST(SkinGlm, glm_dual_quaternion_point_errors_are_measured_for_the_docs) {
    using T = TypeParam;
    using R = ref_t<T>;
    using gdq = glm::tdualquat<T, glm::defaultp>;
    const auto qs = random_unit_quats<T>(property_cases(2000), 75);
    const auto ts = random_vectors<T>(qs.size(), 76, -1, 1);
    const auto ps = random_vectors<T>(qs.size(), 77, -1, 1);
    auto sg = make_stats<T>("GLM dualquat * p, error / (|p| + |t|)");
    auto sy = make_stats<T>("gyro transform_point(dq, p), error / (|p| + |t|)");
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const rigid<T> r = rigid<T>::from_rotation_translation(qs[i], ts[i]);
        const dual_quat<T> d = from_rigid(r);
        const gdq g(gyro::to_glm(d.real), gyro::to_glm(d.dual));
        const rrigid<R> rr = promote(r);
        const rvec3<R> rp = promote(ps[i]);
        const R scale = (norm(rp) + norm(rr.t)) * R(gyro::epsilon<T>());
        sg.add(static_cast<double>(
            norm(promote(gyro::from_glm(g * gyro::to_glm(ps[i]))) - apply(rr, rp)) / scale));
        sy.add(
            static_cast<double>(norm(promote(transform_point(d, ps[i])) - apply(rr, rp)) / scale));
    }
    expect_within(sg, 64.0);
    expect_within(sy, 8.0);
}

} // namespace
