// skin_bench — gyro/skin.hpp against the same loops written with GLM, float and double, 4096
// vertices (L1/L2), 64 joints, 4 influences per vertex, positions and normals:
//   skin_linear     gyro::skin_linear vs a GLM loop (Σ w·mat4, then M·(p, 1); normals by the
//                   blended 3×3, renormalized — GLM code rarely computes the inverse transpose)
//   skin_dual_quat  gyro::skin_dual_quat vs a GLM loop (Σ ±w·dualquat, normalize, dq * p; normals
//                   by the blended real part)
// Each with normals (skin_linear, skin_dual_quat) and positions only (…_positions: no normal
// arrays passed, the GLM loop computes no normals). One item is one vertex.
#include "bench_support.hpp"

#include <gyro/skin.hpp>

#include <glm/gtx/norm.hpp> // before dual_quaternion.hpp: it calls length2 unqualified
#include <glm/gtx/dual_quaternion.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

constexpr std::size_t joint_count = 64;

template <class T> struct skin_case {
    std::vector<gyro::mat4<T>> mats;
    std::vector<gyro::dual_quat<T>> dqs;
    std::vector<glm::mat<4, 4, T>> gmats;
    std::vector<glm::tdualquat<T, glm::defaultp>> gdqs;
    std::vector<std::uint16_t> joints;
    std::vector<T> weights;
    bench::buffer<gyro::vec3<T>> pos, nrm, out_pos, out_nrm;
    explicit skin_case(std::size_t n) : pos(n, 0), nrm(n, 1), out_pos(n, 2), out_nrm(n, 3) {
        const auto qs = bench::random_quats<T>(joint_count);
        std::vector<gyro::vec3<T>> ts(joint_count);
        bench::fill_random(ts.data(), joint_count, bench::seed + 7);
        for (std::size_t j = 0; j < joint_count; ++j) {
            const auto r = gyro::rigid<T>::from_rotation_translation(qs[j], ts[j]);
            mats.push_back(to_matrix4(r));
            dqs.push_back(from_rigid(r));
            glm::mat<4, 4, T> g(T(1));
            for (int c = 0; c < 4; ++c)
                for (int k = 0; k < 4; ++k)
                    g[c][k] = mats.back()(k, c);
            gmats.push_back(g);
            const auto& d = dqs.back();
            gdqs.emplace_back(bench::to_glm(d.real), bench::to_glm(d.dual));
        }
        bench::fill_random(pos.data(), n);
        bench::fill_random(nrm.data(), n, bench::seed + 3);
        std::uint64_t s = bench::seed + 11;
        for (std::size_t v = 0; v < n; ++v) {
            nrm[v] = gyro::normalize(nrm[v]);
            const std::uint16_t base = static_cast<std::uint16_t>(v * 7 % joint_count);
            const T w[4] = {T(0.55), T(0.25), T(0.15), T(0.05)};
            for (int k = 0; k < 4; ++k) {
                s = s * 6364136223846793005ULL + 1442695040888963407ULL;
                joints.push_back(static_cast<std::uint16_t>((base + (s >> 60)) % joint_count));
                weights.push_back(w[k]);
            }
        }
    }
};

// The GLM loops (one pass over the mesh).
template <class T, bool Normals> void linear_glm_pass(skin_case<T>& c, std::size_t n) {
    for (std::size_t v = 0; v < n; ++v) {
        const std::uint16_t* j = &c.joints[4 * v];
        const T* w = &c.weights[4 * v];
        const glm::mat<4, 4, T> m = c.gmats[j[0]] * w[0] + c.gmats[j[1]] * w[1] +
                                    c.gmats[j[2]] * w[2] + c.gmats[j[3]] * w[3];
        const glm::vec<3, T> p(c.pos[v].x, c.pos[v].y, c.pos[v].z);
        const glm::vec<3, T> nn(c.nrm[v].x, c.nrm[v].y, c.nrm[v].z);
        const glm::vec<4, T> q = m * glm::vec<4, T>(p, T(1));
        c.out_pos[v] = {q.x, q.y, q.z};
        if constexpr (Normals) {
            const glm::vec<3, T> r = glm::normalize(glm::mat<3, 3, T>(m) * nn);
            c.out_nrm[v] = {r.x, r.y, r.z};
        }
    }
}
template <class T, bool Normals> void dq_glm_pass(skin_case<T>& c, std::size_t n) {
    for (std::size_t v = 0; v < n; ++v) {
        const std::uint16_t* j = &c.joints[4 * v];
        const T* w = &c.weights[4 * v];
        const auto& d0 = c.gdqs[j[0]];
        glm::tdualquat<T, glm::defaultp> b = d0 * w[0];
        for (int k = 1; k < 4; ++k) {
            const auto& d = c.gdqs[j[k]];
            b = b + d * (glm::dot(d0.real, d.real) < T(0) ? -w[k] : w[k]);
        }
        b = glm::normalize(b);
        const glm::vec<3, T> p(c.pos[v].x, c.pos[v].y, c.pos[v].z);
        const glm::vec<3, T> nn(c.nrm[v].x, c.nrm[v].y, c.nrm[v].z);
        const glm::vec<3, T> q = b * p;
        c.out_pos[v] = {q.x, q.y, q.z};
        if constexpr (Normals) {
            const glm::vec<3, T> r = b.real * nn;
            c.out_nrm[v] = {r.x, r.y, r.z};
        }
    }
}

template <class T, bool Normals> void linear_gyro(benchmark::State& state, std::size_t n) {
    skin_case<T> c(n);
    for (auto _ : state) {
        gyro::skin_linear(c.mats.data(), joint_count, c.joints.data(), c.weights.data(), n,
                          c.pos.data(), c.out_pos.data(), Normals ? c.nrm.data() : nullptr,
                          Normals ? c.out_nrm.data() : nullptr);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}
template <class T, bool Normals> void linear_glm(benchmark::State& state, std::size_t n) {
    skin_case<T> c(n);
    for (auto _ : state) {
        linear_glm_pass<T, Normals>(c, n);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}
template <class T, bool Normals> void dq_gyro(benchmark::State& state, std::size_t n) {
    skin_case<T> c(n);
    for (auto _ : state) {
        gyro::skin_dual_quat(c.dqs.data(), joint_count, c.joints.data(), c.weights.data(), n,
                             c.pos.data(), c.out_pos.data(), Normals ? c.nrm.data() : nullptr,
                             Normals ? c.out_nrm.data() : nullptr);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}
template <class T, bool Normals> void dq_glm(benchmark::State& state, std::size_t n) {
    skin_case<T> c(n);
    for (auto _ : state) {
        dq_glm_pass<T, Normals>(c, n);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}

// Before timing: gyro's and the GLM loops' positions agree (to 1e-4 of the mesh's scale, float),
// and so do the DQS normals (LBS normals differ by design: GLM's use the blended 3×3 itself,
// gyro's its cofactor matrix). A mismatch aborts the run.
template <class T> void check_agreement() {
    const std::size_t n = 4096;
    skin_case<T> a(n), b(n);
    const auto max_diff = [n](const skin_case<T>& x, const skin_case<T>& y, bool normals) {
        double d = 0;
        for (std::size_t v = 0; v < n; ++v) {
            const auto e = normals ? x.out_nrm[v] - y.out_nrm[v] : x.out_pos[v] - y.out_pos[v];
            d = std::max(d, static_cast<double>(gyro::length(e)));
        }
        return d;
    };
    gyro::skin_linear(a.mats.data(), joint_count, a.joints.data(), a.weights.data(), n,
                      a.pos.data(), a.out_pos.data(), a.nrm.data(), a.out_nrm.data());
    linear_glm_pass<T, true>(b, n);
    const double lin = max_diff(a, b, false);
    gyro::skin_dual_quat(a.dqs.data(), joint_count, a.joints.data(), a.weights.data(), n,
                         a.pos.data(), a.out_pos.data(), a.nrm.data(), a.out_nrm.data());
    dq_glm_pass<T, true>(b, n);
    const double dq = max_diff(a, b, false), dqn = max_diff(a, b, true);
    if (!(lin < 1e-4 && dq < 1e-4 && dqn < 1e-4)) {
        std::fprintf(stderr, "skin_bench: gyro and GLM disagree (%g %g %g)\n", lin, dq, dqn);
        std::abort();
    }
}

template <class T, bool Normals> void register_one(const std::string& tail) {
    const std::size_t n = 4096;
    const std::string t = bench::type_name<T>(), s = "/" + std::to_string(n) + "/";
    bench::add("skin_linear" + tail + "/" + t + s + "gyro",
               [n](benchmark::State& st) { linear_gyro<T, Normals>(st, n); });
    bench::add("skin_linear" + tail + "/" + t + s + "glm",
               [n](benchmark::State& st) { linear_glm<T, Normals>(st, n); });
    bench::add("skin_dual_quat" + tail + "/" + t + s + "gyro",
               [n](benchmark::State& st) { dq_gyro<T, Normals>(st, n); });
    bench::add("skin_dual_quat" + tail + "/" + t + s + "glm",
               [n](benchmark::State& st) { dq_glm<T, Normals>(st, n); });
}
template <class T> void register_all() {
    check_agreement<T>();
    register_one<T, true>("");            // positions and normals
    register_one<T, false>("_positions"); // positions only
}

} // namespace

int main(int argc, char** argv) {
    register_all<float>();
    register_all<double>();
    return bench::run_main(argc, argv);
}
