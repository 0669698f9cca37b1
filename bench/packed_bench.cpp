// packed_bench — gyro/packed.hpp: time per rotation of each format's pack and unpack, one call per
// element over 1024 rotations in L1 (the loop a user writes) and the batch form over the same
// array, float input. Baselines: the former careful searches (detail::*_reference, the packers'
// fallback) and the plainest smallest-three packer an engine would write (largest component,
// sign flip, scale, round each field; not stable at near ties, up to √3× the error).
#include "bench_support.hpp"

#include <gyro/packed.hpp>

#include <cmath>
#include <cstdint>

namespace {

constexpr std::size_t n = 1024;

// The hand-written baseline: 32 bits, the same layout as gyro's (2 + 3 × 10, M = 511).
std::uint32_t naive_pack32(gyro::quat<float> q) {
    const float c[4] = {q.x, q.y, q.z, q.w};
    int top = 0;
    for (int i = 1; i < 4; ++i)
        if (std::fabs(c[i]) > std::fabs(c[top])) top = i;
    const float s = c[top] < 0 ? -1.0f : 1.0f, scale = 511.0f * 1.41421356f;
    std::uint32_t code = static_cast<std::uint32_t>(top) << 30;
    int shift = 20;
    for (int i = 0; i < 4; ++i) {
        if (i == top) continue;
        const long v = std::lround(s * c[i] * scale) + 511;
        code |= static_cast<std::uint32_t>(v) << shift;
        shift -= 10;
    }
    return code;
}

template <class Code, class F> void pack_each(benchmark::State& state, F pack) {
    const auto q = bench::random_quats<float>(n);
    bench::buffer<Code> out(n, 1);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = pack(q[i]);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}
template <class Code, class P, class F>
void unpack_each(benchmark::State& state, P pack, F unpack) {
    const auto q = bench::random_quats<float>(n);
    bench::buffer<Code> in(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        in[i] = pack(q[i]);
    bench::buffer<gyro::quat<float>> out(n, 2);
    for (auto _ : state) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = unpack(in[i]);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}
template <class Code, class F> void pack_batch(benchmark::State& state, F batch) {
    const auto q = bench::random_quats<float>(n);
    bench::buffer<Code> out(n, 1);
    for (auto _ : state) {
        batch(q.data(), out.data(), n);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}
template <class Code, class P, class F>
void unpack_batch(benchmark::State& state, P pack, F batch) {
    const auto q = bench::random_quats<float>(n);
    bench::buffer<Code> in(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        in[i] = pack(q[i]);
    bench::buffer<gyro::quat<float>> out(n, 2);
    for (auto _ : state) {
        batch(in.data(), out.data(), n);
        benchmark::ClobberMemory();
    }
    bench::set_items(state, n);
}

using gyro::quat;
using half4 = std::array<std::uint16_t, 4>;
using snorm3 = std::array<std::int16_t, 3>;

template <int Bits> void register_smallest_three(const std::string& b) {
    using C = gyro::smallest_three_code<Bits>;
    const auto pack = [](quat<float> q) { return gyro::pack_smallest_three<Bits>(q); };
    bench::add("pack/smallest_three_" + b + "/gyro",
               [=](benchmark::State& s) { pack_each<C>(s, pack); });
    bench::add("pack/smallest_three_" + b + "/reference", [](benchmark::State& s) {
        pack_each<C>(
            s, [](quat<float> q) { return gyro::detail::pack_smallest_three_reference<Bits>(q); });
    });
    bench::add("pack_batch/smallest_three_" + b + "/gyro", [](benchmark::State& s) {
        pack_batch<C>(s, [](const quat<float>* i, C* o, std::size_t m) {
            gyro::pack_smallest_three<Bits>(i, o, m);
        });
    });
    bench::add("unpack/smallest_three_" + b + "/gyro", [=](benchmark::State& s) {
        unpack_each<C>(s, pack, [](C c) { return gyro::unpack_smallest_three<Bits, float>(c); });
    });
    bench::add("unpack_batch/smallest_three_" + b + "/gyro", [=](benchmark::State& s) {
        unpack_batch<C>(s, pack, [](const C* i, quat<float>* o, std::size_t m) {
            gyro::unpack_smallest_three<Bits>(i, o, m);
        });
    });
}

void register_all() {
    bench::add("pack/smallest_three_32/naive",
               [](benchmark::State& s) { pack_each<std::uint32_t>(s, naive_pack32); });
    register_smallest_three<32>("32");
    register_smallest_three<48>("48");
    register_smallest_three<64>("64");
    const auto dw = [](quat<float> q) { return gyro::pack_drop_w(q); };
    bench::add("pack/drop_w/gyro", [=](benchmark::State& s) { pack_each<snorm3>(s, dw); });
    bench::add("pack/drop_w/reference", [](benchmark::State& s) {
        pack_each<snorm3>(s, [](quat<float> q) { return gyro::detail::pack_drop_w_reference(q); });
    });
    bench::add("pack_batch/drop_w/gyro", [](benchmark::State& s) {
        pack_batch<snorm3>(
            s, [](const quat<float>* i, snorm3* o, std::size_t m) { gyro::pack_drop_w(i, o, m); });
    });
    bench::add("unpack/drop_w/gyro", [=](benchmark::State& s) {
        unpack_each<snorm3>(s, dw, [](const snorm3& c) { return gyro::unpack_drop_w<float>(c); });
    });
    bench::add("unpack_batch/drop_w/gyro", [=](benchmark::State& s) {
        unpack_batch<snorm3>(s, dw, [](const snorm3* i, quat<float>* o, std::size_t m) {
            gyro::unpack_drop_w(i, o, m);
        });
    });
    const auto hp = [](quat<float> q) { return gyro::pack_half(q); };
    bench::add("pack/half/gyro", [=](benchmark::State& s) { pack_each<half4>(s, hp); });
    bench::add("pack/half/reference", [](benchmark::State& s) {
        pack_each<half4>(s, [](quat<float> q) { return gyro::detail::pack_half_reference(q); });
    });
    bench::add("pack_batch/half/gyro", [](benchmark::State& s) {
        pack_batch<half4>(
            s, [](const quat<float>* i, half4* o, std::size_t m) { gyro::pack_half(i, o, m); });
    });
    bench::add("unpack/half/gyro", [=](benchmark::State& s) {
        unpack_each<half4>(s, hp, [](const half4& c) { return gyro::unpack_half<float>(c); });
    });
    bench::add("unpack_batch/half/gyro", [=](benchmark::State& s) {
        unpack_batch<half4>(s, hp, [](const half4* i, quat<float>* o, std::size_t m) {
            gyro::unpack_half(i, o, m);
        });
    });
}

} // namespace

int main(int argc, char** argv) {
    register_all();
    return bench::run_main(argc, argv);
}
