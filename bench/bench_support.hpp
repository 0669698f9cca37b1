// bench/bench_support.hpp — what every gyro benchmark shares: aligned buffers, seeded random
// rotations and vectors, a cycle calibration, and a main() that prints a summary table of
// gyro time / GLM time per operation after the ordinary Google Benchmark output.
//
// Naming scheme (the summary depends on it): "<operation>/<scalar>[/<size>]/<implementation>",
// e.g. "rotate_one_many_aos/f32/1024/gyro". Implementations: gyro (the library), glm (GLM 0.9.9.8,
// default configuration), loop (a plain hand-written scalar loop: the control), memcpy (the same
// bytes copied: the bandwidth roof), and variants spelled gyro_<what> (e.g. gyro_scalar: the
// batch API with its SIMD paths off). Every benchmark sets items_per_second, one item being one
// element (a vector rotated, a quaternion converted, ...).
#pragma once

#include <benchmark/benchmark.h>

#include <gyro/interop/glm.hpp>
#include <gyro/quat.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <new>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace bench {

// ---- memory ---------------------------------------------------------------------------------

/// An array of n T, 64-byte aligned, placed `slot` × 704 bytes (mod 4 KiB) after a page boundary,
/// so that two buffers with different slots never share their address bits 6..11: loads from one
/// and stores to the other do not alias in the 4 KiB sense. Contents start zeroed (pages touched).
template <class T> class buffer {
public:
    buffer() = default;
    buffer(std::size_t n, int slot) : n_(n) {
        const std::size_t offset = (std::size_t(slot) * 704u) % 4096u; // multiple of 64
        const std::size_t bytes = n * sizeof(T) + offset + 4096u;
        raw_ =
            static_cast<unsigned char*>(std::aligned_alloc(4096, (bytes + 4095u) / 4096u * 4096u));
        if (raw_ == nullptr) throw std::bad_alloc();
        std::memset(raw_, 0, bytes);
        data_ = reinterpret_cast<T*>(raw_ + offset);
#if defined(__clang__)
        // The address escapes: otherwise clang treats the fresh allocation as unobservable and
        // drops a timing loop's stores into it, ClobberMemory() notwithstanding. (Not for g++,
        // which keeps the stores: its loops stay as the earlier releases measured them.)
        benchmark::DoNotOptimize(data_);
#endif
    }
    buffer(const buffer&) = delete;
    buffer& operator=(const buffer&) = delete;
    buffer(buffer&& o) noexcept { swap(o); }
    buffer& operator=(buffer&& o) noexcept {
        swap(o);
        return *this;
    }
    ~buffer() { std::free(raw_); }

    T* data() noexcept { return data_; }
    const T* data() const noexcept { return data_; }
    std::size_t size() const noexcept { return n_; }
    T& operator[](std::size_t i) noexcept { return data_[i]; }
    const T& operator[](std::size_t i) const noexcept { return data_[i]; }
    std::size_t bytes() const noexcept { return n_ * sizeof(T); }

private:
    void swap(buffer& o) noexcept {
        std::swap(raw_, o.raw_);
        std::swap(data_, o.data_);
        std::swap(n_, o.n_);
    }
    unsigned char* raw_ = nullptr;
    T* data_ = nullptr;
    std::size_t n_ = 0;
};

// ---- seeded random data ---------------------------------------------------------------------
inline constexpr std::uint64_t seed = 20240607;

/// Uniformly distributed unit quaternions (normalized 4-D Gaussians), canonical sign not forced.
template <class T> std::vector<gyro::quat<T>> random_quats(std::size_t n, std::uint64_t s = seed) {
    std::mt19937_64 g(s);
    std::normal_distribution<double> d;
    std::vector<gyro::quat<T>> q(n);
    for (auto& e : q) {
        const double w = d(g), x = d(g), y = d(g), z = d(g);
        const double r = std::sqrt(w * w + x * x + y * y + z * z);
        e = gyro::quat<T>::from_wxyz(T(w / r), T(x / r), T(y / r), T(z / r));
    }
    return q;
}
/// A fast seeded generator for the big arrays (32M vectors): splitmix64, uniform in [-1, 1).
class uniform_pm1 {
public:
    explicit uniform_pm1(std::uint64_t s) : state_(s) {}
    double operator()() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        z ^= z >> 31;
        return static_cast<double>(z >> 11) * 0x1p-52 - 1.0;
    }

private:
    std::uint64_t state_;
};
/// Vectors with coordinates uniform in [-1, 1).
template <class T> void fill_random(gyro::vec3<T>* v, std::size_t n, std::uint64_t s = seed + 1) {
    uniform_pm1 d(s);
    for (std::size_t i = 0; i < n; ++i) {
        const double x = d(), y = d(), z = d();
        v[i] = {T(x), T(y), T(z)};
    }
}
template <class T> void fill_random(T* a, std::size_t n, std::uint64_t s) {
    uniform_pm1 d(s);
    for (std::size_t i = 0; i < n; ++i)
        a[i] = T(d());
}

// ---- gyro <-> glm values: the one conversion, interop/glm.hpp (by component name, never through a
// w-first constructor) ------------------------------------------------------------------------------
using gyro::to_glm;

template <class T> constexpr const char* type_name() { return sizeof(T) == 4 ? "f32" : "f64"; }

/// Sets the items_per_second counter for `items_per_iteration` elements per loop iteration.
inline void set_items(benchmark::State& state, std::size_t items_per_iteration) {
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(items_per_iteration));
}
inline void set_bytes(benchmark::State& state, std::size_t bytes_per_iteration) {
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(bytes_per_iteration));
}

// ---- cycle calibration ------------------------------------------------------------------------
// No PMU here: a chain of dependent integer additions runs at one per cycle on every x86-64 core,
// so its time per addition is the cycle time. The summary divides ns/element by it.
inline void calibrate_cycle(benchmark::State& state) {
    constexpr std::size_t adds = 4096;
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
    for (auto _ : state) {
        std::uint64_t x = 0;
        for (std::size_t i = 0; i < adds / 16; ++i) {
            asm volatile("add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                         "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                         "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                         "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"
                         : "+r"(x));
        }
        benchmark::DoNotOptimize(x);
    }
    set_items(state, adds);
#else
    state.SkipWithError("no calibration loop for this target");
#endif
}

// ---- the summary ------------------------------------------------------------------------------
struct parsed_name {
    std::string op;   // everything before the last '/'
    std::string impl; // the last component
};
inline parsed_name parse(const std::string& name) {
    // Strip Google Benchmark's decorations ("/repeats:3", "/min_time:..." ...) first.
    std::string n = name;
    for (const char* deco :
         {"/repeats:", "/min_time:", "/iterations:", "/real_time", "/threads:"}) {
        const auto p = n.find(deco);
        if (p != std::string::npos) n = n.substr(0, p);
    }
    const auto slash = n.rfind('/');
    if (slash == std::string::npos) return {n, ""};
    return {n.substr(0, slash), n.substr(slash + 1)};
}

/// Console output as usual, plus a record of ns/element per benchmark for the summary.
class summary_reporter : public benchmark::ConsoleReporter {
public:
    summary_reporter() : benchmark::ConsoleReporter(OO_Tabular) {}

    void ReportRuns(const std::vector<Run>& runs) override {
        benchmark::ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs) {
            if (r.error_occurred || r.run_type != Run::RT_Iteration) continue;
            const auto it = r.counters.find("items_per_second");
            if (it == r.counters.end() || !(it->second.value > 0)) continue;
            samples_[r.benchmark_name()].push_back(1e9 / it->second.value);
        }
    }

    /// Minimum over repetitions of ns per element, by benchmark name (on a shared, noisy machine
    /// the least disturbed run is the best estimate of the code's own time).
    std::map<std::string, double> minima() const {
        std::map<std::string, double> m;
        for (const auto& [name, v] : samples_)
            m[parse(name).op + "/" + parse(name).impl] = *std::min_element(v.begin(), v.end());
        return m;
    }

private:
    std::map<std::string, std::vector<double>> samples_;
};

inline void print_summary(const std::map<std::string, double>& ns) {
    double cycle_ns = 0;
    for (const auto& [name, t] : ns)
        if (parse(name).op == "calibrate/add_chain") cycle_ns = t;

    struct row {
        std::map<std::string, double> impl;
    };
    std::vector<std::pair<std::string, row>> rows; // in first-seen (sorted by name) order
    for (const auto& [name, t] : ns) {
        const parsed_name p = parse(name);
        if (p.op == "calibrate/add_chain") continue;
        auto it =
            std::find_if(rows.begin(), rows.end(), [&](const auto& r) { return r.first == p.op; });
        if (it == rows.end()) {
            rows.push_back({p.op, row{}});
            it = rows.end() - 1;
        }
        it->second.impl[p.impl] = t;
    }

    std::printf("\nSUMMARY (minimum ns per element over repetitions; ratio < 1: gyro is faster)\n");
    if (cycle_ns > 0)
        std::printf("calibration: %.3f ns per cycle (%.2f GHz, dependent integer adds)\n", cycle_ns,
                    1.0 / cycle_ns);
    std::printf("%-36s %9s %9s %8s %8s %9s  %s\n", "operation", "gyro ns", "GLM ns", "gyro/GLM",
                "cyc/elem", "gyro/roof", "others (ns)");
    for (const auto& entry : rows) { // (no structured binding: clang 14 cannot capture one)
        const std::string& op = entry.first;
        const row& r = entry.second;
        const auto find = [&](const char* k) {
            const auto it = r.impl.find(k);
            return it == r.impl.end() ? -1.0 : it->second;
        };
        const double g = find("gyro"), l = find("glm"), roof = find("memcpy");
        char gs[32] = "-", ls[32] = "-", ratio[32] = "-", cyc[32] = "-", rr[32] = "-";
        if (g > 0) std::snprintf(gs, sizeof gs, "%.3f", g);
        if (l > 0) std::snprintf(ls, sizeof ls, "%.3f", l);
        if (g > 0 && l > 0) std::snprintf(ratio, sizeof ratio, "%.2f", g / l);
        if (g > 0 && cycle_ns > 0) std::snprintf(cyc, sizeof cyc, "%.2f", g / cycle_ns);
        if (g > 0 && roof > 0) std::snprintf(rr, sizeof rr, "%.2f", g / roof);
        std::string others;
        for (const auto& [impl, t] : r.impl) {
            if (impl == "gyro" || impl == "glm") continue;
            char b[64];
            std::snprintf(b, sizeof b, "%s%s %.3f", others.empty() ? "" : ", ", impl.c_str(), t);
            others += b;
        }
        std::printf("%-36s %9s %9s %8s %8s %9s  %s\n", op.c_str(), gs, ls, ratio, cyc, rr,
                    others.c_str());
    }
    std::fflush(stdout);
}

/// The main() of every gyro benchmark: registers the calibration, runs the benchmarks selected by
/// the usual flags (JSON with --benchmark_out=file), then prints the summary.
inline int run_main(int argc, char** argv) {
    benchmark::RegisterBenchmark("calibrate/add_chain/cycle", calibrate_cycle);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    summary_reporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    print_summary(reporter.minima());
    benchmark::Shutdown();
    return 0;
}

/// Registers fn(state, args...) under `name`.
template <class F> void add(const std::string& name, F fn) {
    benchmark::RegisterBenchmark(name.c_str(), fn);
}

} // namespace bench
