// Tests of gyro/batch.hpp: every path this build compiles (gyro::batch_isa() names it) against the
// scalar reference loops of detail/batch_scalar.hpp and against the higher-precision reference.
//
// tests/CMakeLists.txt builds this file several times — default flags (SSE2 on x86-64), with
// -march=native (AVX-512 or AVX2 wherever the build machine has them), -march=native with
// GYRO_BATCH_NO_AVX512 (AVX2), and with GYRO_BATCH_SCALAR — so that every SIMD path the machine
// can run is checked. A binary built for an instruction set the CPU lacks skips its tests.
#include <gyro/batch.hpp>

#include "support/contraction.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace {

using gyro::mat3;
using gyro::quat;
using gyro::vec3;
using namespace gyro_test;

// ---- the instruction set of this binary ----------------------------------------------------------
bool cpu_runs_this_binary() {
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#if defined(__AVX512F__)
    if (!__builtin_cpu_supports("avx512f")) return false;
#endif
#if defined(__AVX2__)
    if (!__builtin_cpu_supports("avx2")) return false;
#endif
#if defined(__FMA__)
    if (!__builtin_cpu_supports("fma")) return false;
#endif
#endif
    return true;
}

#define GYRO_SKIP_UNLESS_CPU_RUNS_THIS_BINARY()                                                    \
    if (!cpu_runs_this_binary())                                                                   \
    GTEST_SKIP() << "this CPU lacks the instruction set of this "                                  \
                    "build"

std::string expected_isa() {
#if defined(GYRO_BATCH_SCALAR)
    return "scalar";
#elif (defined(__x86_64__) || defined(__i386__)) && defined(__AVX512F__) &&                        \
    !defined(GYRO_BATCH_NO_AVX512)
    return "avx512";
#elif (defined(__x86_64__) || defined(__i386__)) && defined(__AVX2__)
    return "avx2";
#elif defined(__x86_64__) || defined(__SSE2__)
    return "sse2";
#elif defined(__ARM_NEON)
    return "neon";
#else
    return "scalar";
#endif
}

TEST(batch, isa_is_the_one_the_target_macros_select) {
    GYRO_SKIP_UNLESS_CPU_RUNS_THIS_BINARY();
    std::printf("[gyro-batch] batch_isa() = %s\n", gyro::batch_isa());
    ::testing::Test::RecordProperty("batch_isa", gyro::batch_isa());
    EXPECT_EQ(std::string(gyro::batch_isa()), expected_isa());
}

// ---- typed fixture ---------------------------------------------------------------------------------
template <class T> class batch_typed : public ::testing::Test {
protected:
    void SetUp() override { GYRO_SKIP_UNLESS_CPU_RUNS_THIS_BINARY(); }
};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(batch_typed, scalar_types, );

/// Lengths that hit every block size (16, 8, 4, 2 and the 5-vector blocks), every tail, the switch
/// between the in-L1 and the general AVX-512 float kernels (2048), and a few long ones.
std::vector<std::size_t> lengths() {
    std::vector<std::size_t> n;
    for (std::size_t k = 0; k <= 49; ++k)
        n.push_back(k);
    for (std::size_t k :
         {63u, 64u, 65u, 100u, 2047u, 2048u, 2049u, 2050u, 2063u, 2064u, 2065u, 5003u})
        n.push_back(k);
    return n;
}

/// ‖a − b‖ / ‖v‖ in ε (with reference.hpp's floor for tiny ‖v‖), evaluated in the reference type.
template <class T> double diff_in_eps(vec3<T> a, vec3<T> b, vec3<T> v) {
    const ref_t<T> d = norm(promote(a) - promote(b));
    if (d == 0) return 0.0;
    return static_cast<double>(
        d / (relative_floor<T>(norm(promote(v))) * static_cast<ref_t<T>>(gyro::epsilon<T>())));
}

/// The agreement asked of two paths that are each within the 3ε bound: 2 × 3ε.
template <class T> constexpr double agreement = 2 * targets<T>::rotate;

/// The same value, bit for bit for float and double (sign of zero included; any NaN equals any
/// NaN), without == on floating point.
template <class T> bool identical(T a, T b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return !(a < b) && !(b < a) && std::signbit(a) == std::signbit(b);
}
template <class T> bool identical(vec3<T> a, vec3<T> b) {
    return identical(a.x, b.x) && identical(a.y, b.y) && identical(a.z, b.z);
}
template <class T> bool identical(quat<T> a, quat<T> b) {
    return identical(a.x, b.x) && identical(a.y, b.y) && identical(a.z, b.z) && identical(a.w, b.w);
}

/// Sets the streaming-store threshold of the batch functions (detail::batch_stream_bytes) for
/// the lifetime of the object, so small arrays reach the streaming paths.
struct stream_threshold {
    std::size_t saved = gyro::detail::batch_stream_bytes;
    explicit stream_threshold(std::size_t bytes) { gyro::detail::batch_stream_bytes = bytes; }
    ~stream_threshold() { gyro::detail::batch_stream_bytes = saved; }
    stream_threshold(const stream_threshold&) = delete;
    stream_threshold& operator=(const stream_threshold&) = delete;
};

// (snprintf, not reference.hpp's describe(): GCC 12 at -O3 -std=c++20 warns -Wrestrict, falsely,
// inside the std::string concatenations of that one.)
template <class T> std::string describe(quat<T> q, vec3<T> v) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "wxyz(%.17g, %.17g, %.17g, %.17g) v=(%.17g, %.17g, %.17g)",
                  static_cast<double>(q.w), static_cast<double>(q.x), static_cast<double>(q.y),
                  static_cast<double>(q.z), static_cast<double>(v.x), static_cast<double>(v.y),
                  static_cast<double>(v.z));
    return buf;
}

// ---- one quaternion, AoS ------------------------------------------------------------------------------
TYPED_TEST(batch_typed, rotate_aos_agrees_with_the_scalar_reference_for_every_length_and_offset) {
    using T = TypeParam;
    const auto qs = random_unit_quats<T>(4, 11);
    const auto vs = random_vectors<T>(5003 + 3, 12);
    auto st = make_stats<T>("batch rotate AoS vs detail::rotate_scalar, /‖v‖");
    for (const std::size_t n : lengths())
        for (std::size_t offset = 0; offset < 3; ++offset) { // misaligns the arrays by 12·offset B
            const quat<T> q = qs[(n + offset) % qs.size()];
            std::vector<vec3<T>> out(n + 3), ref(n + 3);
            gyro::rotate(q, vs.data() + offset, out.data() + offset, n);
            gyro::detail::rotate_scalar(q, vs.data() + offset, ref.data() + offset, n);
            for (std::size_t i = 0; i < n; ++i)
                st.add(diff_in_eps(out[offset + i], ref[offset + i], vs[offset + i]),
                       [&] { return describe(q, vs[offset + i]); });
            // nothing outside [offset, offset + n) is written
            for (std::size_t i = 0; i < offset; ++i)
                EXPECT_EQ(out[i], vec3<T>{}) << "n=" << n;
            for (std::size_t i = offset + n; i < out.size(); ++i)
                EXPECT_EQ(out[i], vec3<T>{}) << "n=" << n;
        }
    expect_within(st, agreement<T>);
}

TYPED_TEST(batch_typed, rotate_aos_is_within_target_of_the_exact_rotation) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no wider reference type";
    std::vector<quat<T>> qs = random_unit_quats<T>(100, 21);
    for (const quat<T>& e : edge_unit_quats<T>())
        qs.push_back(e);
    const auto vs = random_vectors<T>(2100, 22); // > 2048: both AVX-512 float kernels
    auto st = make_stats<T>("batch rotate(q, in, out, n) vs R(q/‖q‖)v, /‖v‖");
    std::vector<vec3<T>> out(vs.size());
    for (const quat<T>& q : qs) {
        const std::size_t n = (&q - qs.data()) % 16 == 0 ? vs.size() : 37;
        gyro::rotate(q, vs.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            st.add(relative_error_in_eps(out[i], rotate_normalized(promote(q), promote(vs[i]))),
                   [&] { return describe(q, vs[i]); });
    }
    expect_within(st, targets<T>::rotate);
}

TYPED_TEST(batch_typed, rotate_aos_keeps_huge_tiny_and_denormal_vectors_accurate) {
    using T = TypeParam;
    if (!have_reference<T>) GTEST_SKIP() << "no wider reference type";
    const auto vs = edge_vectors<T>();
    const auto qs = random_unit_quats<T>(16, 23);
    auto st = make_stats<T>("batch rotate of edge vectors vs R(q/‖q‖)v, /‖v‖");
    std::vector<vec3<T>> out(vs.size());
    for (const quat<T>& q : qs) {
        gyro::rotate(q, vs.data(), out.data(), vs.size());
        for (std::size_t i = 0; i < vs.size(); ++i)
            st.add(relative_error_in_eps(out[i], rotate_normalized(promote(q), promote(vs[i]))),
                   [&] { return describe(q, vs[i]); });
    }
    expect_within(st, targets<T>::rotate);
}

TYPED_TEST(batch_typed, rotate_aos_in_place_gives_the_out_of_place_result_bit_for_bit) {
    using T = TypeParam;
    const quat<T> q = random_unit_quats<T>(1, 31)[0];
    for (const std::size_t n : lengths()) {
        const auto vs = random_vectors<T>(n, 32);
        std::vector<vec3<T>> out(n), inplace = vs;
        gyro::rotate(q, vs.data(), out.data(), n);
        gyro::rotate(q, inplace.data(), inplace.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_TRUE(identical(inplace[i], out[i])) << "n=" << n << " i=" << i;
    }
}

TYPED_TEST(batch_typed, rotate_aos_of_nothing_touches_nothing) {
    using T = TypeParam;
    const quat<T> q = random_unit_quats<T>(1, 33)[0];
    const vec3<T>* vin = nullptr;
    vec3<T>* vout = nullptr;
    const T* sin = nullptr;
    T* sout = nullptr;
    const quat<T>* qin = nullptr;
    quat<T>* qout = nullptr;
    gyro::rotate(q, vin, vout, 0);
    gyro::rotate(q, sin, sin, sin, sout, sout, sout, 0);
    gyro::rotate(qin, vin, vout, 0);
    gyro::multiply(qin, qin, qout, 0);
    SUCCEED();
}

TYPED_TEST(batch_typed, nan_in_one_vector_gives_nan_in_that_output_only) {
    using T = TypeParam;
    const quat<T> q = random_unit_quats<T>(1, 34)[0];
    for (const std::size_t n : {std::size_t(7), std::size_t(40), std::size_t(3000)}) {
        auto vs = random_vectors<T>(n, 35);
        const std::size_t bad = n / 2;
        vs[bad].y = gyro::detail::quiet_nan<T>();
        std::vector<vec3<T>> out(n);
        gyro::rotate(q, vs.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            const bool any_nan =
                std::isnan(out[i].x) || std::isnan(out[i].y) || std::isnan(out[i].z);
            EXPECT_EQ(any_nan, i == bad) << "n=" << n << " i=" << i;
        }
    }
}

TYPED_TEST(batch_typed, nan_in_the_quaternion_gives_nan_everywhere) {
    using T = TypeParam;
    const T nan = gyro::detail::quiet_nan<T>();
    const auto vs = random_vectors<T>(33, 36);
    std::vector<vec3<T>> out(vs.size());
    gyro::rotate(quat<T>::from_wxyz(nan, T(0), T(0), T(0)), vs.data(), out.data(), vs.size());
    for (const vec3<T>& o : out)
        EXPECT_TRUE(std::isnan(o.x) && std::isnan(o.y) && std::isnan(o.z));
}

TYPED_TEST(batch_typed, identity_leaves_vectors_bit_exact) {
    using T = TypeParam;
    const auto vs = random_vectors<T>(2100, 37);
    std::vector<vec3<T>> out(vs.size());
    for (const std::size_t n : {std::size_t(1), std::size_t(29), vs.size()}) {
        gyro::rotate(quat<T>::identity(), vs.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_EQ(out[i], vs[i]) << "n=" << n << " i=" << i;
    }
}

// ---- one quaternion, SoA --------------------------------------------------------------------------
template <class T> struct soa {
    std::vector<T> x, y, z;
    explicit soa(const std::vector<vec3<T>>& v) : x(v.size()), y(v.size()), z(v.size()) {
        for (std::size_t i = 0; i < v.size(); ++i) {
            x[i] = v[i].x;
            y[i] = v[i].y;
            z[i] = v[i].z;
        }
    }
    vec3<T> operator[](std::size_t i) const { return {x[i], y[i], z[i]}; }
};

TYPED_TEST(batch_typed, rotate_soa_agrees_with_the_scalar_reference_and_is_within_target) {
    using T = TypeParam;
    const auto qs = random_unit_quats<T>(8, 41);
    auto st = make_stats<T>("batch rotate SoA vs detail::rotate_scalar, /‖v‖");
    auto acc = make_stats<T>("batch rotate SoA vs R(q/‖q‖)v, /‖v‖");
    for (const std::size_t n : lengths())
        for (std::size_t offset = 0; offset < 2; ++offset) {
            const quat<T> q = qs[n % qs.size()];
            const auto vs = random_vectors<T>(n + offset, 42 + n);
            const soa<T> in(vs);
            soa<T> out{std::vector<vec3<T>>(n + offset)}, ref{std::vector<vec3<T>>(n + offset)};
            const std::size_t o = offset;
            gyro::rotate(q, in.x.data() + o, in.y.data() + o, in.z.data() + o, out.x.data() + o,
                         out.y.data() + o, out.z.data() + o, n);
            gyro::detail::rotate_scalar(q, in.x.data() + o, in.y.data() + o, in.z.data() + o,
                                        ref.x.data() + o, ref.y.data() + o, ref.z.data() + o, n);
            for (std::size_t i = o; i < o + n; ++i) {
                st.add(diff_in_eps(out[i], ref[i], vs[i]), [&] { return describe(q, vs[i]); });
                if constexpr (have_reference<T>)
                    acc.add(relative_error_in_eps(out[i],
                                                  rotate_normalized(promote(q), promote(vs[i]))),
                            [&] { return describe(q, vs[i]); });
            }
        }
    expect_within(st, agreement<T>);
    if constexpr (have_reference<T>) expect_within(acc, targets<T>::rotate);
}

TYPED_TEST(batch_typed, rotate_soa_in_place_gives_the_out_of_place_result_bit_for_bit) {
    using T = TypeParam;
    const quat<T> q = random_unit_quats<T>(1, 43)[0];
    for (const std::size_t n : lengths()) {
        const soa<T> in(random_vectors<T>(n, 44));
        soa<T> out = in, io = in;
        gyro::rotate(q, in.x.data(), in.y.data(), in.z.data(), out.x.data(), out.y.data(),
                     out.z.data(), n);
        gyro::rotate(q, io.x.data(), io.y.data(), io.z.data(), io.x.data(), io.y.data(),
                     io.z.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_TRUE(identical(io[i], out[i])) << "n=" << n << " i=" << i;
    }
}

// Out of place with the streaming threshold at 0 (every output streams, after a peel that
// aligns it to 64 bytes) against in place (never streams): the same bits, for every length and
// output alignment. The default threshold is 64 MiB: detail::batch_stream_bytes lowers it here.
TYPED_TEST(batch_typed, in_place_equals_out_of_place_bit_for_bit_on_the_streaming_paths) {
    using T = TypeParam;
    const stream_threshold streaming_always(0);
    const quat<T> q = random_unit_quats<T>(1, 45)[0];
    for (const std::size_t n : {std::size_t(1), std::size_t(7), std::size_t(17), std::size_t(40),
                                std::size_t(300), std::size_t(2049), std::size_t(3001)})
        for (std::size_t shift = 0; shift < 4; ++shift) { // output 0..3 scalars past 64 bytes
            const auto vs = random_vectors<T>(n, 46 + n);
            std::vector<vec3<T>> raw(n + 8), inplace = vs;
            const auto base = reinterpret_cast<std::uintptr_t>(raw.data());
            const std::size_t skip = ((64 - base % 64) % 64) / sizeof(T) + shift; // in scalars
            vec3<T>* out = reinterpret_cast<vec3<T>*>(reinterpret_cast<T*>(raw.data()) + skip);
            gyro::rotate(q, vs.data(), out, n);
            gyro::rotate(q, inplace.data(), inplace.data(), n);
            for (std::size_t i = 0; i < n; ++i)
                ASSERT_TRUE(identical(inplace[i], out[i]))
                    << "AoS n=" << n << " shift=" << shift << " i=" << i;

            // SoA: three outputs with the same alignment (the streaming path needs that)
            const soa<T> in(vs);
            soa<T> io = in;
            const std::size_t stride = (n + 8 + 64) / 64 * 64; // scalars, a multiple of 64 bytes
            std::vector<T> sraw(3 * stride + 64);
            const auto sbase = reinterpret_cast<std::uintptr_t>(sraw.data());
            T* ox = sraw.data() + ((64 - sbase % 64) % 64) / sizeof(T) + shift;
            gyro::rotate(q, in.x.data(), in.y.data(), in.z.data(), ox, ox + stride, ox + 2 * stride,
                         n);
            gyro::rotate(q, io.x.data(), io.y.data(), io.z.data(), io.x.data(), io.y.data(),
                         io.z.data(), n);
            for (std::size_t i = 0; i < n; ++i)
                ASSERT_TRUE(identical(io[i], vec3<T>{ox[i], ox[stride + i], ox[2 * stride + i]}))
                    << "SoA n=" << n << " shift=" << shift << " i=" << i;
        }
}

// ---- the streaming-store paths (reached with a small threshold) -----------------------------------
#if defined(GYRO_BATCH_HAVE_SIMD)
template <class T> void check_streaming(std::size_t misalign_bytes) {
    const quat<T> q = random_unit_quats<T>(1, 51)[0];
    const gyro::mat3<T> m = gyro::detail::batch_matrix(q);
    for (const std::size_t n :
         {std::size_t(1), std::size_t(17), std::size_t(300), std::size_t(3001)}) {
        const auto vs = random_vectors<T>(n, 52);
        // An output array starting misalign_bytes past a 64-byte boundary (multiples of sizeof(T)).
        std::vector<unsigned char> raw((n + 32) * sizeof(vec3<T>) + 128);
        const auto base = reinterpret_cast<std::uintptr_t>(raw.data());
        const std::uintptr_t start = (base + 63) / 64 * 64 + misalign_bytes;
        auto* out = reinterpret_cast<vec3<T>*>(start);
        std::vector<vec3<T>> ref(n);
        gyro::detail::simd::rotate_aos(m, vs.data(), out, n, 0); // threshold 0: always stream
        gyro::detail::rotate_scalar(q, vs.data(), ref.data(), n);
        auto st = make_stats<T>("streaming AoS vs scalar reference, /‖v‖");
        for (std::size_t i = 0; i < n; ++i)
            st.add(diff_in_eps(out[i], ref[i], vs[i]), [&] { return describe(q, vs[i]); });
        EXPECT_TRUE(st.within(agreement<T>)) << st.summary() << " n=" << n;

        const soa<T> in(vs);
        soa<T> o{std::vector<vec3<T>>(n)}, sref{std::vector<vec3<T>>(n)};
        gyro::detail::simd::rotate_soa(m, in.x.data(), in.y.data(), in.z.data(), o.x.data(),
                                       o.y.data(), o.z.data(), n, 0);
        gyro::detail::rotate_scalar(q, in.x.data(), in.y.data(), in.z.data(), sref.x.data(),
                                    sref.y.data(), sref.z.data(), n);
        double worst = 0;
        for (std::size_t i = 0; i < n; ++i)
            worst = gyro_test::nan_max(worst, diff_in_eps(o[i], sref[i], vs[i]));
        EXPECT_LE(worst, agreement<T>) << "SoA n=" << n;
    }
}

TEST(batch_streaming, aos_and_soa_streaming_paths_agree_with_the_scalar_reference) {
    GYRO_SKIP_UNLESS_CPU_RUNS_THIS_BINARY();
    for (const std::size_t misalign : {0u, 4u, 8u, 12u, 36u, 60u})
        check_streaming<float>(misalign);
    for (const std::size_t misalign : {0u, 8u, 16u, 24u, 56u})
        check_streaming<double>(misalign);
}
#endif

// ---- many quaternions ------------------------------------------------------------------------------
TYPED_TEST(batch_typed, rotate_pairwise_matches_rotate_per_element_and_in_place_bit_for_bit) {
    using T = TypeParam;
    auto st = make_stats<T>("batch rotate(qs, in, out, n) vs rotate(q, v), /‖v‖");
    auto acc = make_stats<T>("batch rotate(qs, in, out, n) vs q(0,v)q̄, /‖v‖");
    for (const std::size_t n : lengths()) {
        auto qs = random_unit_quats<T>(n, 61 + n);
        const auto vs = random_vectors<T>(n, 62 + n);
        std::vector<vec3<T>> out(n), inplace = vs;
        gyro::rotate(qs.data(), vs.data(), out.data(), n);
        gyro::rotate(qs.data(), inplace.data(), inplace.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            // In place gives the out-of-place bits (the loops never see whether out aliases in)
            EXPECT_TRUE(identical(inplace[i], out[i])) << "n=" << n << " i=" << i;
            st.add(diff_in_eps(out[i], gyro::rotate(qs[i], vs[i]), vs[i]),
                   [&] { return describe(qs[i], vs[i]); });
            if constexpr (have_reference<T>)
                acc.add(relative_error_in_eps(out[i],
                                              rotate_by_product(promote(qs[i]), promote(vs[i]))),
                        [&] { return describe(qs[i], vs[i]); });
        }
    }
    expect_within(st, agreement<T>); // the same formula, rounded differently (SIMD FMAs)
    if constexpr (have_reference<T>) expect_within(acc, targets<T>::rotate);
}

TYPED_TEST(batch_typed, multiply_pairwise_matches_the_product_and_in_place_bit_for_bit) {
    using T = TypeParam;
    auto st = make_stats<T>("batch multiply(a, b, out, n) vs a * b, /(‖a‖‖b‖)", "eps");
    auto acc = make_stats<T>("batch multiply(a, b, out, n) vs the exact product, /(‖a‖‖b‖)");
    for (const std::size_t n : lengths()) {
        const auto a = random_unit_quats<T>(n, 71 + n), b = random_unit_quats<T>(n, 72 + n);
        std::vector<quat<T>> out(n), in_a = a, in_b = b;
        gyro::multiply(a.data(), b.data(), out.data(), n);
        gyro::multiply(in_a.data(), b.data(), in_a.data(), n); // out == a
        gyro::multiply(a.data(), in_b.data(), in_b.data(), n); // out == b
        const auto in_eps = [](quat<T> d) {
            return static_cast<double>(gyro::norm(d) / gyro::epsilon<T>());
        };
        for (std::size_t i = 0; i < n; ++i) { // in place: the same bits
            EXPECT_TRUE(identical(in_a[i], out[i])) << "n=" << n << " i=" << i;
            EXPECT_TRUE(identical(in_b[i], out[i])) << "n=" << n << " i=" << i;
            st.add(in_eps(out[i] - a[i] * b[i]));
            if constexpr (have_reference<T>) {
                const auto ra = promote(a[i]), rb = promote(b[i]);
                acc.add(gyro_test::in_eps<T>(norm(promote(out[i]) - ra * rb), norm(ra) * norm(rb)));
            }
        }
    }
    expect_within(st, agreement<T>); // SIMD and scalar sums round differently
    if constexpr (have_reference<T>) expect_within(acc, 2); // the scalar product's bound
}

// ---- element-wise operations: normalize, conjugate, to_matrix, nlerp, slerp -----------------------
/// Inputs for the element-wise forms: random unit and non-unit quaternions, with every kind of
/// bad input of the single-value functions' contracts planted at a few positions (zero, NaN, ∞,
/// tiny, huge, subnormal, a near-antipodal pair), so that SIMD blocks meet them at every lane.
template <class T> struct elementwise_inputs {
    std::vector<quat<T>> a, b;
    std::vector<T> t;
    explicit elementwise_inputs(std::size_t n, std::uint32_t seed) : a(n), b(n), t(n) {
        auto ra = random_unit_quats<T>(n, seed), rb = random_unit_quats<T>(n, seed + 1);
        const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
        const T tiny = std::numeric_limits<T>::min() * T(4);
        const T sub = std::numeric_limits<T>::denorm_min() * T(3);
        for (std::size_t i = 0; i < n; ++i) {
            a[i] = ra[i] * (i % 3 == 0 ? T(1) : T(1.25));
            b[i] = i % 5 == 0 ? -rb[i] : rb[i];
            t[i] = i % 11 == 0 ? T(-0.5) : (i % 13 == 0 ? T(1.75) : T(i % 9) / T(8));
            switch (i % 23) {
            case 3:
                a[i] = quat<T>::from_wxyz(0, 0, 0, 0);
                break;
            case 7:
                a[i] = quat<T>::from_wxyz(nan, 0, 0, 1);
                break;
            case 9:
                b[i] = quat<T>::from_wxyz(1, inf, 0, 0);
                break;
            case 12:
                a[i] = a[i] * tiny;
                break;
            case 14:
                a[i] = quat<T>::from_wxyz(sub, 0, sub, 0);
                break;
            case 17:
                a[i] = a[i] * (std::numeric_limits<T>::max() / T(4));
                break;
            case 19:
                b[i] = -a[i] * T(1 - gyro::epsilon<T>());
                break; // antipodes
            case 21:
                t[i] = nan;
                break;
            default:
                break;
            }
        }
    }
};

/// The batch result against the single-value one: the same bits without contraction; with it,
/// every finite component within `k` ε of the result's scale (support/contraction.hpp).
template <class X>::testing::AssertionResult same_result(const X& got, const X& want, double k) {
    using T = std::decay_t<decltype(parts(want)[0])>;
    T scale = 1;
    for (const T c : parts(want))
        if (std::isfinite(c)) scale = std::max(scale, std::abs(c));
    return same_bits_up_to_contraction(got, want, static_cast<T>(k) * gyro::epsilon<T>() * scale);
}

TYPED_TEST(batch_typed, elementwise_forms_equal_the_single_value_functions_at_every_length) {
    using T = TypeParam;
    const double k = 8; // two roundings apart at most, where contraction fuses differently
    for (const std::size_t n : lengths()) {
        if (n > 100 && n != 2049) continue;
        const elementwise_inputs<T> in(n, 40 + static_cast<std::uint32_t>(n));
        std::vector<quat<T>> out(n + 1), two(n);
        std::vector<mat3<T>> m(n);
        const quat<T> guard = quat<T>::from_wxyz(T(7), T(7), T(7), T(7));
        out[n] = guard; // nothing written past n
        gyro::normalize(in.a.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(same_result(out[i], gyro::normalize(in.a[i]), k))
                << "normalize n=" << n << " i=" << i;
        gyro::conjugate(in.a.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(identical(out[i], gyro::conjugate(in.a[i])))
                << "conjugate n=" << n << " i=" << i;
        gyro::to_matrix(in.b.data(), m.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_TRUE(same_result(m[i], gyro::to_matrix(in.b[i]), k))
                << "to_matrix n=" << n << " i=" << i;
        }
        gyro::nlerp(in.a.data(), in.b.data(), T(0.375), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(same_result(out[i], gyro::nlerp(in.a[i], in.b[i], T(0.375)), k))
                << "nlerp n=" << n << " i=" << i;
        gyro::nlerp(in.a.data(), in.b.data(), in.t.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(same_result(out[i], gyro::nlerp(in.a[i], in.b[i], in.t[i]), k))
                << "nlerp t[] n=" << n << " i=" << i;
        // slerp: unit inputs (its contract); one t inside [0, 1], one outside, and t[]
        std::vector<quat<T>> ua(n), ub(n);
        for (std::size_t i = 0; i < n; ++i) {
            ua[i] = gyro::normalize(in.a[i]);
            ub[i] = gyro::normalize(in.b[i]);
        }
        for (const T t : {T(0), T(0.375), T(1), T(-0.5), T(2.5)}) {
            gyro::slerp(ua.data(), ub.data(), t, out.data(), n);
            for (std::size_t i = 0; i < n; ++i)
                ASSERT_TRUE(same_result(out[i], gyro::slerp(ua[i], ub[i], t), k))
                    << "slerp t=" << t << " n=" << n << " i=" << i;
        }
        gyro::slerp(ua.data(), ub.data(), in.t.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(same_result(out[i], gyro::slerp(ua[i], ub[i], in.t[i]), k))
                << "slerp t[] n=" << n << " i=" << i;
        ASSERT_TRUE(identical(out[n], guard)) << n;
        // in place (out = a) gives the out-of-place bits
        gyro::slerp(ua.data(), ub.data(), in.t.data(), two.data(), n);
        gyro::slerp(ua.data(), ub.data(), in.t.data(), ua.data(), n);
        gyro::nlerp(in.a.data(), in.b.data(), T(0.25), out.data(), n);
        std::vector<quat<T>> a2 = in.a;
        gyro::nlerp(a2.data(), in.b.data(), T(0.25), a2.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_TRUE(identical(ua[i], two[i])) << "slerp in place n=" << n << " i=" << i;
            ASSERT_TRUE(identical(a2[i], out[i])) << "nlerp in place n=" << n << " i=" << i;
        }
        a2 = in.a;
        gyro::normalize(a2.data(), a2.data(), n);
        gyro::normalize(in.a.data(), out.data(), n);
        for (std::size_t i = 0; i < n; ++i)
            ASSERT_TRUE(identical(a2[i], out[i])) << "normalize in place n=" << n << " i=" << i;
    }
}

#if defined(__cpp_lib_span)
TEST(batch_span, span_overloads_take_vectors_and_arrays) {
    GYRO_SKIP_UNLESS_CPU_RUNS_THIS_BINARY();
    const quat<float> q = random_unit_quats<float>(1, 81)[0];
    const std::vector<vec3<float>> in = random_vectors<float>(19, 82);
    std::vector<vec3<float>> out(in.size()), ref(in.size());
    gyro::rotate(q, in, out);
    gyro::rotate(q, in.data(), ref.data(), in.size());
    EXPECT_EQ(out, ref);

    const soa<float> s(in);
    soa<float> o(in), sref(in);
    gyro::rotate(q, s.x, s.y, s.z, o.x, o.y, o.z);
    gyro::rotate(q, s.x.data(), s.y.data(), s.z.data(), sref.x.data(), sref.y.data(), sref.z.data(),
                 in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
        EXPECT_EQ(o[i], sref[i]);

    const std::vector<quat<float>> qs(in.size(), q);
    std::vector<vec3<float>> pout(in.size());
    std::vector<vec3<float>> pref(in.size());
    gyro::rotate(std::span<const quat<float>>(qs), in, pout);
    gyro::rotate(qs.data(), in.data(), pref.data(), in.size());
    EXPECT_EQ(pout, pref);

    std::vector<quat<float>> prod(in.size()), prod_ref(in.size());
    gyro::multiply(std::span<const quat<float>>(qs), qs, prod);
    gyro::multiply(qs.data(), qs.data(), prod_ref.data(), in.size());
    EXPECT_EQ(prod, prod_ref);

    // the element-wise forms
    const std::vector<quat<float>> a = random_unit_quats<float>(19, 83);
    const std::vector<float> t(a.size(), 0.25f);
    const std::span<const quat<float>> sa(a);
    std::vector<quat<float>> e(a.size()), e_ref(a.size());
    std::vector<gyro::mat3<float>> m(a.size()), m_ref(a.size());
    gyro::normalize(sa, e);
    gyro::normalize(a.data(), e_ref.data(), a.size());
    EXPECT_EQ(e, e_ref);
    gyro::conjugate(sa, e);
    gyro::conjugate(a.data(), e_ref.data(), a.size());
    EXPECT_EQ(e, e_ref);
    gyro::to_matrix(sa, m);
    gyro::to_matrix(a.data(), m_ref.data(), a.size());
    EXPECT_EQ(m, m_ref);
    gyro::nlerp(sa, qs, 0.25f, e);
    gyro::nlerp(a.data(), qs.data(), 0.25f, e_ref.data(), a.size());
    EXPECT_EQ(e, e_ref);
    gyro::nlerp(sa, qs, t, e);
    EXPECT_EQ(e, e_ref);
    gyro::slerp(sa, qs, 0.25f, e);
    gyro::slerp(a.data(), qs.data(), 0.25f, e_ref.data(), a.size());
    EXPECT_EQ(e, e_ref);
    gyro::slerp(sa, qs, t, e);
    EXPECT_EQ(e, e_ref);
}
#endif

} // namespace
