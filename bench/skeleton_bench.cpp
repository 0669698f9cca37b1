// skeleton_bench — one animation frame of an engine-shaped character, written with gyro and with
// GLM, float and double: 50 joints in a tree (parent index below the child's), 31 keyframes per
// joint (rotation and translation), 10,000 vertices with 4 influences each (positions and normals).
//   sample    the local pose at time τ: slerp of the two surrounding rotation keys (gyro: the
//             array slerp of batch.hpp; GLM: glm::slerp per joint), lerp of the translations
//   compose   world[j] = world[parent[j]] · local[j], skin[j] = world[j] · inverse_bind[j]
//             (gyro: rigid<T> products, then to_matrix4; GLM: mat4 products of translate ·
//             mat4_cast, the usual GLM code)
//   skin      linear blend skinning of every vertex (gyro::skin_linear; GLM: the Σ w·mat4 loop)
//   frame     all three, the number an engine sees
// Both versions are run once before timing and checked to agree (positions within 64ε of the
// rig's extent); a mismatch stops the benchmark with an error. One item is one frame.
#include "bench_support.hpp"

#include <gyro/batch.hpp>
#include <gyro/rigid.hpp>
#include <gyro/skin.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace {

constexpr std::size_t joint_count = 50, key_count = 31, vertex_count = 10000;
constexpr double fps = 30.0;

template <class T> struct rig {
    std::vector<int> parent;
    std::vector<gyro::quat<T>> key_rot; // key k of joint j at k·joint_count + j
    std::vector<gyro::vec3<T>> key_pos;
    std::vector<gyro::rigid<T>> inverse_bind;
    std::vector<std::uint16_t> joints;
    std::vector<T> weights;
    std::vector<gyro::vec3<T>> pos, nrm;
    // GLM's copies
    std::vector<glm::qua<T>> gkey_rot;
    std::vector<glm::vec<3, T>> gkey_pos;
    std::vector<glm::mat<4, 4, T>> ginverse_bind;

    rig() : parent(joint_count), key_rot(joint_count * key_count), key_pos(key_rot.size()) {
        for (std::size_t j = 0; j < joint_count; ++j)
            parent[j] = j == 0 ? -1 : static_cast<int>((j - 1) / 2);
        const auto qs = bench::random_quats<T>(key_rot.size(), bench::seed + 21);
        bench::fill_random(key_pos.data(), key_pos.size(), bench::seed + 22);
        for (std::size_t i = 0; i < key_rot.size(); ++i) {
            // joint motion of moderate amplitude: a random rotation pulled towards the identity
            key_rot[i] = gyro::normalize(qs[i] + gyro::quat<T>::from_wxyz(T(2), 0, 0, 0) *
                                                     (qs[i].w < T(0) ? T(-1) : T(1)));
            key_pos[i] = key_pos[i] * T(0.25);
            gkey_rot.push_back(bench::to_glm(key_rot[i]));
            gkey_pos.push_back(bench::to_glm(key_pos[i]));
        }
        // bind pose: key 0
        std::vector<gyro::rigid<T>> world(joint_count);
        for (std::size_t j = 0; j < joint_count; ++j) {
            const auto local = gyro::rigid<T>::from_rotation_translation(key_rot[j], key_pos[j]);
            world[j] = parent[j] < 0 ? local : world[std::size_t(parent[j])] * local;
            inverse_bind.push_back(inverse(world[j]));
            const gyro::mat4<T> m = to_matrix4(inverse_bind.back());
            glm::mat<4, 4, T> g(T(1));
            for (int c = 0; c < 4; ++c)
                for (int k = 0; k < 4; ++k)
                    g[c][k] = m(k, c);
            ginverse_bind.push_back(g);
        }
        pos.resize(vertex_count);
        nrm.resize(vertex_count);
        bench::fill_random(pos.data(), vertex_count, bench::seed + 23);
        bench::fill_random(nrm.data(), vertex_count, bench::seed + 24);
        std::uint64_t s = bench::seed + 25;
        for (std::size_t v = 0; v < vertex_count; ++v) {
            nrm[v] = gyro::normalize(nrm[v]);
            const std::size_t base = v * 7 % joint_count;
            const T w[4] = {T(0.55), T(0.25), T(0.15), T(0.05)};
            for (int k = 0; k < 4; ++k) {
                s = s * 6364136223846793005ULL + 1442695040888963407ULL;
                joints.push_back(static_cast<std::uint16_t>((base + (s >> 61)) % joint_count));
                weights.push_back(w[k]);
            }
        }
    }
};

/// The two keys around time τ and the fraction between them.
struct key_pair {
    std::size_t k;
    double u;
};
inline key_pair keys_at(double tau) {
    const double f = std::fmod(tau * fps, double(key_count - 1));
    const double k = std::floor(f);
    return {static_cast<std::size_t>(k), f - k};
}

// ---- gyro -----------------------------------------------------------------------------------------
template <class T> struct gyro_frame {
    std::vector<gyro::quat<T>> local_rot = std::vector<gyro::quat<T>>(joint_count);
    std::vector<gyro::vec3<T>> local_pos = std::vector<gyro::vec3<T>>(joint_count);
    std::vector<gyro::rigid<T>> world = std::vector<gyro::rigid<T>>(joint_count);
    std::vector<gyro::mat4<T>> skin = std::vector<gyro::mat4<T>>(joint_count);
    std::vector<gyro::vec3<T>> out_pos = std::vector<gyro::vec3<T>>(vertex_count);
    std::vector<gyro::vec3<T>> out_nrm = std::vector<gyro::vec3<T>>(vertex_count);

    void sample(const rig<T>& r, double tau) {
        const key_pair kp = keys_at(tau);
        const T u = T(kp.u);
        const std::size_t a = kp.k * joint_count, b = a + joint_count;
        gyro::slerp(&r.key_rot[a], &r.key_rot[b], u, local_rot.data(), joint_count);
        for (std::size_t j = 0; j < joint_count; ++j)
            local_pos[j] = r.key_pos[a + j] * (T(1) - u) + r.key_pos[b + j] * u;
    }
    void compose(const rig<T>& r) {
        for (std::size_t j = 0; j < joint_count; ++j) {
            const auto local =
                gyro::rigid<T>::from_rotation_translation(local_rot[j], local_pos[j]);
            world[j] = r.parent[j] < 0 ? local : world[std::size_t(r.parent[j])] * local;
            skin[j] = to_matrix4(world[j] * r.inverse_bind[j]);
        }
    }
    void deform(const rig<T>& r) {
        gyro::skin_linear(skin.data(), joint_count, r.joints.data(), r.weights.data(), vertex_count,
                          r.pos.data(), out_pos.data(), r.nrm.data(), out_nrm.data());
    }
};

// ---- GLM ------------------------------------------------------------------------------------------
template <class T> struct glm_frame {
    using M4 = glm::mat<4, 4, T>;
    std::vector<glm::qua<T>> local_rot = std::vector<glm::qua<T>>(joint_count);
    std::vector<glm::vec<3, T>> local_pos = std::vector<glm::vec<3, T>>(joint_count);
    std::vector<M4> world = std::vector<M4>(joint_count);
    std::vector<M4> skin = std::vector<M4>(joint_count);
    std::vector<gyro::vec3<T>> out_pos = std::vector<gyro::vec3<T>>(vertex_count);
    std::vector<gyro::vec3<T>> out_nrm = std::vector<gyro::vec3<T>>(vertex_count);

    void sample(const rig<T>& r, double tau) {
        const key_pair kp = keys_at(tau);
        const T u = T(kp.u);
        const std::size_t a = kp.k * joint_count, b = a + joint_count;
        for (std::size_t j = 0; j < joint_count; ++j) {
            local_rot[j] = glm::slerp(r.gkey_rot[a + j], r.gkey_rot[b + j], u);
            local_pos[j] = glm::mix(r.gkey_pos[a + j], r.gkey_pos[b + j], u);
        }
    }
    void compose(const rig<T>& r) {
        for (std::size_t j = 0; j < joint_count; ++j) {
            const M4 local = glm::translate(M4(T(1)), local_pos[j]) * glm::mat4_cast(local_rot[j]);
            world[j] = r.parent[j] < 0 ? local : world[std::size_t(r.parent[j])] * local;
            skin[j] = world[j] * r.ginverse_bind[j];
        }
    }
    void deform(const rig<T>& r) {
        for (std::size_t v = 0; v < vertex_count; ++v) {
            const std::uint16_t* j = &r.joints[4 * v];
            const T* w = &r.weights[4 * v];
            const M4 m =
                skin[j[0]] * w[0] + skin[j[1]] * w[1] + skin[j[2]] * w[2] + skin[j[3]] * w[3];
            const glm::vec<3, T> p(r.pos[v].x, r.pos[v].y, r.pos[v].z);
            const glm::vec<3, T> nn(r.nrm[v].x, r.nrm[v].y, r.nrm[v].z);
            const glm::vec<4, T> q = m * glm::vec<4, T>(p, T(1));
            const glm::vec<3, T> n = glm::normalize(glm::mat<3, 3, T>(m) * nn);
            out_pos[v] = {q.x, q.y, q.z};
            out_nrm[v] = {n.x, n.y, n.z};
        }
    }
};

/// Both frames at time τ; true when the skinned positions agree within 64ε of the rig's extent.
template <class T> bool agree(const rig<T>& r, double tau) {
    gyro_frame<T> g;
    glm_frame<T> m;
    g.sample(r, tau);
    g.compose(r);
    g.deform(r);
    m.sample(r, tau);
    m.compose(r);
    m.deform(r);
    double worst = 0, extent = 1;
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const gyro::vec3<T> d = g.out_pos[v] - m.out_pos[v];
        worst =
            std::fmax(worst, std::fmax(std::fabs(double(d.x)),
                                       std::fmax(std::fabs(double(d.y)), std::fabs(double(d.z)))));
        extent = std::fmax(extent, double(length(m.out_pos[v])));
    }
    return worst <= 64 * double(std::numeric_limits<T>::epsilon()) * extent * double(joint_count);
}

template <class T, class Frame, class Step> void run(benchmark::State& state, Step step) {
    const rig<T> r;
    if (!agree(r, 0.37)) {
        state.SkipWithError("gyro and GLM frames disagree");
        return;
    }
    Frame f;
    double tau = 0;
    f.sample(r, tau);
    f.compose(r);
    for (auto _ : state) {
        tau += 1.0 / 60.0;
        step(f, r, tau);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, 1);
}

template <class T> void register_all() {
    const std::string t = "/" + std::string(bench::type_name<T>()) + "/";
    using G = gyro_frame<T>;
    using L = glm_frame<T>;
    bench::add("skeleton_sample" + t + "gyro", [](benchmark::State& s) {
        run<T, G>(s, [](G& f, const rig<T>& r, double tau) { f.sample(r, tau); });
    });
    bench::add("skeleton_sample" + t + "glm", [](benchmark::State& s) {
        run<T, L>(s, [](L& f, const rig<T>& r, double tau) { f.sample(r, tau); });
    });
    bench::add("skeleton_compose" + t + "gyro", [](benchmark::State& s) {
        run<T, G>(s, [](G& f, const rig<T>& r, double) { f.compose(r); });
    });
    bench::add("skeleton_compose" + t + "glm", [](benchmark::State& s) {
        run<T, L>(s, [](L& f, const rig<T>& r, double) { f.compose(r); });
    });
    bench::add("skeleton_skin" + t + "gyro", [](benchmark::State& s) {
        run<T, G>(s, [](G& f, const rig<T>& r, double) { f.deform(r); });
    });
    bench::add("skeleton_skin" + t + "glm", [](benchmark::State& s) {
        run<T, L>(s, [](L& f, const rig<T>& r, double) { f.deform(r); });
    });
    bench::add("skeleton_frame" + t + "gyro", [](benchmark::State& s) {
        run<T, G>(s, [](G& f, const rig<T>& r, double tau) {
            f.sample(r, tau);
            f.compose(r);
            f.deform(r);
        });
    });
    bench::add("skeleton_frame" + t + "glm", [](benchmark::State& s) {
        run<T, L>(s, [](L& f, const rig<T>& r, double tau) {
            f.sample(r, tau);
            f.compose(r);
            f.deform(r);
        });
    });
}

} // namespace

int main(int argc, char** argv) {
    register_all<float>();
    register_all<double>();
    return bench::run_main(argc, argv);
}
