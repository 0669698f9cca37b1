// batch_bench — the batch API of gyro/batch.hpp against GLM's per-vector loops, float and double:
//   rotate_one_many_aos   one quaternion, n vec3 (n = 1024: L1; 1M: L3; 32M: DRAM, float only)
//   rotate_one_many_soa   the same with x[], y[], z[] arrays (GLM has no SoA form: its loop
//                         over vec3 is the comparison)
//   rotate_pairwise       out[i] = rotate(q[i], v[i]), n = 1024
//   multiply_pairwise     out[i] = a[i] * b[i], n = 1024
//   normalize, conjugate, to_matrix, nlerp, slerp (n = 1024): the element-wise array forms against
//                         GLM's loops (glm::normalize, glm::conjugate, glm::mat3_cast,
//                         glm::slerp; GLM has no nlerp: its loop is normalize(mix(a, ±b, t)), the
//                         line an engine writes); "_t" rows take an array of t, the others one t
// Controls: "loop" — the matrix product written by hand over plain arrays (what the compiler makes
// of the simplest code); "gyro_percall" — a loop of single gyro calls; "gyro_scalar" — the batch
// API's scalar reference path; "memcpy" — a copy of the same number of bytes (the bandwidth roof).
#include "bench_support.hpp"

#include <gyro/batch.hpp>

namespace {

// ---- one quaternion, many vectors, AoS ------------------------------------------------------
template <class T> struct aos_case {
    gyro::quat<T> q = bench::random_quats<T>(1)[0];
    bench::buffer<gyro::vec3<T>> in, out;
    explicit aos_case(std::size_t n) : in(n, 0), out(n, 3) { bench::fill_random(in.data(), n); }
};

template <class T> void aos_gyro(benchmark::State& state, std::size_t n) {
    aos_case<T> c(n);
    for (auto _ : state) {
        gyro::rotate(c.q, c.in.data(), c.out.data(), n);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}

template <class T> void aos_gyro_scalar(benchmark::State& state, std::size_t n) {
    aos_case<T> c(n);
    for (auto _ : state) {
        gyro::detail::rotate_scalar(c.q, c.in.data(), c.out.data(), n);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}

template <class T> void aos_gyro_percall(benchmark::State& state, std::size_t n) {
    aos_case<T> c(n);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i)
            c.out[i] = gyro::rotate(c.q, c.in[i]);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}

template <class T> void aos_loop(benchmark::State& state, std::size_t n) {
    aos_case<T> c(n);
    const gyro::mat3<T> m = gyro::to_matrix(c.q);
    const T a = m(0, 0), b = m(0, 1), d = m(0, 2), e = m(1, 0), f = m(1, 1), g = m(1, 2),
            h = m(2, 0), k = m(2, 1), l = m(2, 2);
    const T* in = &c.in.data()->x;
    T* out = &c.out.data()->x;
    for (auto _ : state) {
        for (std::size_t i = 0; i < 3 * n; i += 3) {
            const T x = in[i], y = in[i + 1], z = in[i + 2];
            out[i] = a * x + b * y + d * z;
            out[i + 1] = e * x + f * y + g * z;
            out[i + 2] = h * x + k * y + l * z;
        }
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}

template <class T> void aos_glm(benchmark::State& state, std::size_t n) {
    const glm::qua<T> q = bench::to_glm(bench::random_quats<T>(1)[0]);
    bench::buffer<glm::vec<3, T>> in(n, 0), out(n, 3);
    {
        std::vector<gyro::vec3<T>> src(n);
        bench::fill_random(src.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            in[i] = bench::to_glm(src[i]);
    }
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = q * in[i];
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}

void copy_roof(benchmark::State& state, std::size_t bytes, std::size_t items) {
    bench::buffer<unsigned char> in(bytes, 0), out(bytes, 3);
    std::memset(in.data(), 1, bytes);
    for (auto _ : state) {
        std::memcpy(out.data(), in.data(), bytes);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, items);
    bench::set_bytes(state, bytes);
}

// ---- SoA -----------------------------------------------------------------------------------
template <class T> struct soa_case {
    gyro::quat<T> q = bench::random_quats<T>(1)[0];
    bench::buffer<T> x, y, z, ox, oy, oz;
    explicit soa_case(std::size_t n) : x(n, 0), y(n, 1), z(n, 2), ox(n, 3), oy(n, 4), oz(n, 5) {
        bench::fill_random(x.data(), n, bench::seed + 2);
        bench::fill_random(y.data(), n, bench::seed + 3);
        bench::fill_random(z.data(), n, bench::seed + 4);
    }
};

template <class T> void soa_gyro(benchmark::State& state, std::size_t n) {
    soa_case<T> c(n);
    for (auto _ : state) {
        gyro::rotate(c.q, c.x.data(), c.y.data(), c.z.data(), c.ox.data(), c.oy.data(), c.oz.data(),
                     n);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}

template <class T> void soa_loop(benchmark::State& state, std::size_t n) {
    soa_case<T> c(n);
    const gyro::mat3<T> m = gyro::to_matrix(c.q);
    const T a = m(0, 0), b = m(0, 1), d = m(0, 2), e = m(1, 0), f = m(1, 1), g = m(1, 2),
            h = m(2, 0), k = m(2, 1), l = m(2, 2);
    const T *x = c.x.data(), *y = c.y.data(), *z = c.z.data();
    T *ox = c.ox.data(), *oy = c.oy.data(), *oz = c.oz.data();
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i) {
            const T vx = x[i], vy = y[i], vz = z[i];
            ox[i] = a * vx + b * vy + d * vz;
            oy[i] = e * vx + f * vy + g * vz;
            oz[i] = h * vx + k * vy + l * vz;
        }
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}

// ---- many quaternions, many vectors ------------------------------------------------------------
constexpr std::size_t pair_n = 1024;

template <class T> struct pair_case {
    bench::buffer<gyro::quat<T>> q;
    bench::buffer<gyro::vec3<T>> in, out;
    pair_case() : q(pair_n, 1), in(pair_n, 0), out(pair_n, 3) {
        const auto r = bench::random_quats<T>(pair_n);
        std::copy(r.begin(), r.end(), q.data());
        bench::fill_random(in.data(), pair_n);
    }
};

template <class T> void pairwise_gyro(benchmark::State& state) {
    pair_case<T> c;
    for (auto _ : state) {
        gyro::rotate(c.q.data(), c.in.data(), c.out.data(), pair_n);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, pair_n);
}

template <class T> void pairwise_gyro_percall(benchmark::State& state) {
    pair_case<T> c;
    for (auto _ : state) {
        for (std::size_t i = 0; i < pair_n; ++i)
            c.out[i] = gyro::rotate(c.q[i], c.in[i]);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, pair_n);
}

template <class T> void pairwise_glm(benchmark::State& state) {
    pair_case<T> c;
    bench::buffer<glm::qua<T>> q(pair_n, 1);
    bench::buffer<glm::vec<3, T>> in(pair_n, 0), out(pair_n, 3);
    for (std::size_t i = 0; i < pair_n; ++i) {
        q[i] = bench::to_glm(c.q[i]);
        in[i] = bench::to_glm(c.in[i]);
    }
    for (auto _ : state) {
        for (std::size_t i = 0; i < pair_n; ++i)
            out[i] = q[i] * in[i];
        benchmark::ClobberMemory();
    }
    bench::set_items(state, pair_n);
}

// ---- quaternion products -------------------------------------------------------------------------
template <class T> struct mul_case {
    bench::buffer<gyro::quat<T>> a, b, out;
    mul_case() : a(pair_n, 0), b(pair_n, 1), out(pair_n, 3) {
        const auto ra = bench::random_quats<T>(pair_n, bench::seed + 5);
        const auto rb = bench::random_quats<T>(pair_n, bench::seed + 6);
        std::copy(ra.begin(), ra.end(), a.data());
        std::copy(rb.begin(), rb.end(), b.data());
    }
};

template <class T> void multiply_gyro(benchmark::State& state) {
    mul_case<T> c;
    for (auto _ : state) {
        gyro::multiply(c.a.data(), c.b.data(), c.out.data(), pair_n);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, pair_n);
}

template <class T> void multiply_gyro_percall(benchmark::State& state) {
    mul_case<T> c;
    for (auto _ : state) {
        for (std::size_t i = 0; i < pair_n; ++i)
            c.out[i] = c.a[i] * c.b[i];
        benchmark::ClobberMemory();
    }
    bench::set_items(state, pair_n);
}

template <class T> void multiply_glm(benchmark::State& state) {
    mul_case<T> c;
    bench::buffer<glm::qua<T>> a(pair_n, 0), b(pair_n, 1), out(pair_n, 3);
    for (std::size_t i = 0; i < pair_n; ++i) {
        a[i] = bench::to_glm(c.a[i]);
        b[i] = bench::to_glm(c.b[i]);
    }
    for (auto _ : state) {
        for (std::size_t i = 0; i < pair_n; ++i)
            out[i] = a[i] * b[i];
        benchmark::ClobberMemory();
    }
    bench::set_items(state, pair_n);
}

// ---- element-wise quaternion operations ----------------------------------------------------------
template <class T> struct elem_case {
    bench::buffer<gyro::quat<T>> a, b, out;
    bench::buffer<gyro::mat3<T>> m;
    bench::buffer<T> t;
    bench::buffer<glm::qua<T>> ga, gb, gout;
    bench::buffer<glm::mat<3, 3, T>> gm;
    elem_case()
        : a(pair_n, 0), b(pair_n, 1), out(pair_n, 3), m(pair_n, 4), t(pair_n, 2), ga(pair_n, 0),
          gb(pair_n, 1), gout(pair_n, 3), gm(pair_n, 4) {
        const auto ra = bench::random_quats<T>(pair_n, bench::seed + 7);
        const auto rb = bench::random_quats<T>(pair_n, bench::seed + 8);
        for (std::size_t i = 0; i < pair_n; ++i) {
            // slightly non-unit inputs for normalize (what drift after many products looks like)
            a[i] = ra[i] * T(1.001);
            b[i] = rb[i];
            t[i] = T(i % 17) / T(16);
            ga[i] = bench::to_glm(a[i]);
            gb[i] = bench::to_glm(b[i]);
        }
    }
};

template <class T, class F> void elem_run(benchmark::State& state, F f) {
    elem_case<T> c;
    for (auto _ : state) {
        f(c);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, pair_n);
}

template <class T> void register_elementwise(const std::string& t) {
    using C = elem_case<T>;
    const std::string n = "/" + t + "/" + std::to_string(pair_n) + "/";
    const T t0 = T(0.3);
    bench::add("normalize" + n + "gyro", [](benchmark::State& s) {
        elem_run<T>(s, [](C& c) { gyro::normalize(c.a.data(), c.out.data(), pair_n); });
    });
    bench::add("normalize" + n + "glm", [](benchmark::State& s) {
        elem_run<T>(s, [](C& c) {
            for (std::size_t i = 0; i < pair_n; ++i)
                c.gout[i] = glm::normalize(c.ga[i]);
        });
    });
    bench::add("conjugate" + n + "gyro", [](benchmark::State& s) {
        elem_run<T>(s, [](C& c) { gyro::conjugate(c.a.data(), c.out.data(), pair_n); });
    });
    bench::add("conjugate" + n + "glm", [](benchmark::State& s) {
        elem_run<T>(s, [](C& c) {
            for (std::size_t i = 0; i < pair_n; ++i)
                c.gout[i] = glm::conjugate(c.ga[i]);
        });
    });
    bench::add("to_matrix" + n + "gyro", [](benchmark::State& s) {
        elem_run<T>(s, [](C& c) { gyro::to_matrix(c.b.data(), c.m.data(), pair_n); });
    });
    bench::add("to_matrix" + n + "glm", [](benchmark::State& s) {
        elem_run<T>(s, [](C& c) {
            for (std::size_t i = 0; i < pair_n; ++i)
                c.gm[i] = glm::mat3_cast(c.gb[i]);
        });
    });
    bench::add("nlerp" + n + "gyro", [t0](benchmark::State& s) {
        elem_run<T>(s,
                    [t0](C& c) { gyro::nlerp(c.a.data(), c.b.data(), t0, c.out.data(), pair_n); });
    });
    bench::add("nlerp" + n + "glm", [t0](benchmark::State& s) {
        elem_run<T>(s, [t0](C& c) {
            for (std::size_t i = 0; i < pair_n; ++i) {
                const glm::qua<T> b = glm::dot(c.ga[i], c.gb[i]) < T(0) ? -c.gb[i] : c.gb[i];
                c.gout[i] = glm::normalize(glm::lerp(c.ga[i], b, t0));
            }
        });
    });
    bench::add("nlerp_t" + n + "gyro", [](benchmark::State& s) {
        elem_run<T>(
            s, [](C& c) { gyro::nlerp(c.a.data(), c.b.data(), c.t.data(), c.out.data(), pair_n); });
    });
    bench::add("nlerp_t" + n + "glm", [](benchmark::State& s) {
        elem_run<T>(s, [](C& c) {
            for (std::size_t i = 0; i < pair_n; ++i) {
                const glm::qua<T> b = glm::dot(c.ga[i], c.gb[i]) < T(0) ? -c.gb[i] : c.gb[i];
                c.gout[i] = glm::normalize(glm::lerp(c.ga[i], b, c.t[i]));
            }
        });
    });
    bench::add("slerp" + n + "gyro", [t0](benchmark::State& s) {
        elem_run<T>(s,
                    [t0](C& c) { gyro::slerp(c.b.data(), c.a.data(), t0, c.out.data(), pair_n); });
    });
    bench::add("slerp" + n + "glm", [t0](benchmark::State& s) {
        elem_run<T>(s, [t0](C& c) {
            for (std::size_t i = 0; i < pair_n; ++i)
                c.gout[i] = glm::slerp(c.gb[i], c.ga[i], t0);
        });
    });
    bench::add("slerp_t" + n + "gyro", [](benchmark::State& s) {
        elem_run<T>(
            s, [](C& c) { gyro::slerp(c.b.data(), c.a.data(), c.t.data(), c.out.data(), pair_n); });
    });
    bench::add("slerp_t" + n + "glm", [](benchmark::State& s) {
        elem_run<T>(s, [](C& c) {
            for (std::size_t i = 0; i < pair_n; ++i)
                c.gout[i] = glm::slerp(c.gb[i], c.ga[i], c.t[i]);
        });
    });
}

template <class T> void register_all() {
    const std::string t = bench::type_name<T>();
    std::vector<std::size_t> sizes{1024, std::size_t(1) << 20};
    if (sizeof(T) == 4) sizes.push_back(std::size_t(32) << 20); // 32M float: 384 MB in + 384 out
    for (const std::size_t n : sizes) {
        const std::string aos = "rotate_one_many_aos/" + t + "/" + std::to_string(n) + "/";
        const std::string soa = "rotate_one_many_soa/" + t + "/" + std::to_string(n) + "/";
        bench::add(aos + "gyro", [n](benchmark::State& s) { aos_gyro<T>(s, n); });
        bench::add(aos + "gyro_scalar", [n](benchmark::State& s) { aos_gyro_scalar<T>(s, n); });
        bench::add(aos + "gyro_percall", [n](benchmark::State& s) { aos_gyro_percall<T>(s, n); });
        bench::add(aos + "glm", [n](benchmark::State& s) { aos_glm<T>(s, n); });
        bench::add(aos + "loop", [n](benchmark::State& s) { aos_loop<T>(s, n); });
        bench::add(soa + "gyro", [n](benchmark::State& s) { soa_gyro<T>(s, n); });
        bench::add(soa + "glm", [n](benchmark::State& s) { aos_glm<T>(s, n); });
        bench::add(soa + "loop", [n](benchmark::State& s) { soa_loop<T>(s, n); });
        if (n > 1024) {
            const std::size_t bytes = n * sizeof(gyro::vec3<T>);
            bench::add(aos + "memcpy", [n, bytes](benchmark::State& s) { copy_roof(s, bytes, n); });
            bench::add(soa + "memcpy", [n, bytes](benchmark::State& s) { copy_roof(s, bytes, n); });
        }
    }
    const std::string n = std::to_string(pair_n);
    bench::add("rotate_pairwise/" + t + "/" + n + "/gyro", pairwise_gyro<T>);
    bench::add("rotate_pairwise/" + t + "/" + n + "/gyro_percall", pairwise_gyro_percall<T>);
    bench::add("rotate_pairwise/" + t + "/" + n + "/glm", pairwise_glm<T>);
    bench::add("multiply_pairwise/" + t + "/" + n + "/gyro", multiply_gyro<T>);
    bench::add("multiply_pairwise/" + t + "/" + n + "/gyro_percall", multiply_gyro_percall<T>);
    bench::add("multiply_pairwise/" + t + "/" + n + "/glm", multiply_glm<T>);
    register_elementwise<T>(t);
}

} // namespace

int main(int argc, char** argv) {
    register_all<float>();
    register_all<double>();
    return bench::run_main(argc, argv);
}
