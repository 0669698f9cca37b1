// tests/fuzz/fuzz_support.hpp — what gyro's libFuzzer targets share: turning the fuzzer's bytes into
// scalars (raw bit patterns, so NaN, ±∞, denormals and huge values come up, and "shaped" values:
// small ratios that hit exact zeros, ±1, half turns and gimbal lock), the invariant checks (which
// abort with a message, so libFuzzer records the input as a crash), and the tolerances, in ε, of
// docs/edge_cases.md § "Fuzzing" (the docs/targets.md targets with a margin for the rounding of the
// normalized input and for measuring in the working type).
//
// Build: clang++ -fsanitize=fuzzer,address,undefined (tests/fuzz/CMakeLists.txt, preset `fuzz`).
#pragma once

#include <gyro/gyro.hpp>

#include "../support/compare.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace gyro_fuzz {

/// Aborts (a libFuzzer "crash") when an invariant does not hold.
#define GYRO_FUZZ_CHECK(cond, ...)                                                                 \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            std::fprintf(stderr, "gyro fuzz invariant failed: %s\n  ", #cond);                     \
            std::fprintf(stderr, __VA_ARGS__);                                                     \
            std::fprintf(stderr, "\n");                                                            \
            std::abort();                                                                          \
        }                                                                                          \
    } while (false)

/// Reads the fuzzer's bytes front to back; past the end every read gives zeros.
class bytes {
public:
    bytes(const std::uint8_t* data, std::size_t size) noexcept : p_(data), n_(size) {}
    std::uint8_t byte() noexcept {
        if (n_ == 0) return 0;
        --n_;
        return *p_++;
    }
    template <class U> U raw() noexcept {
        unsigned char b[sizeof(U)] = {};
        for (unsigned char& c : b)
            c = byte();
        U u;
        std::memcpy(&u, b, sizeof(U));
        return u;
    }
    std::size_t left() const noexcept { return n_; }

private:
    const std::uint8_t* p_;
    std::size_t n_;
};

/// How the bytes become scalars (chosen by one byte per input).
enum class shape : std::uint8_t {
    raw,   // the bytes are the bit pattern: any value, NaN and ±∞ included
    ratio, // a/256 with a in [−32768, 32767]: exact 0, ±1, ½ … (exact half turns, gimbal lock)
    angle, // k·π/8 + tiny: multiples of quarter turns and their neighbours
    scaled, // a mantissa in [−1, 1] times 2^e, |e| < 1100: huge, tiny, and beyond the type (±∞, 0)
};

template <class T> T read_scalar(bytes& in, shape s) noexcept {
    switch (s) {
    case shape::raw:
        if constexpr (sizeof(T) == sizeof(float)) {
            return static_cast<T>(in.raw<float>());
        } else if constexpr (sizeof(T) == sizeof(double)) {
            return static_cast<T>(in.raw<double>());
        } else {
            // long double: a double's bit pattern widened (x87 padding bytes are not values).
            return static_cast<T>(in.raw<double>());
        }
    case shape::ratio:
        return static_cast<T>(in.raw<std::int16_t>()) / T(256);
    case shape::angle: {
        const int k = static_cast<std::int8_t>(in.byte());
        const int tiny = static_cast<std::int8_t>(in.byte());
        return static_cast<T>(k) * (gyro::pi<T> / T(8)) +
               std::ldexp(static_cast<T>(tiny), -60 + (tiny & 31));
    }
    case shape::scaled: {
        const T m = static_cast<T>(in.raw<std::int16_t>()) / T(32768);
        const int e = static_cast<std::int16_t>(in.raw<std::int16_t>()) % 1100;
        return std::ldexp(m, e);
    }
    }
    return T(0);
}

template <class T> shape read_shape(bytes& in) noexcept {
    return static_cast<shape>(in.byte() % 4);
}

// ---- measurements (in long double, so that measuring adds no error of T's size) ------------------
using L = long double;
template <class T> L eps_of() { return static_cast<L>(std::numeric_limits<T>::epsilon()); }
template <class T> bool finite(T x) { return std::isfinite(x); }
template <class T> bool finite(gyro::quat<T> q) {
    return finite(q.w) && finite(q.x) && finite(q.y) && finite(q.z);
}
template <class T> bool finite(gyro::vec3<T> v) {
    return finite(v.x) && finite(v.y) && finite(v.z);
}
template <class T> bool finite(const gyro::mat3<T>& m) {
    for (const T e : m.e)
        if (!finite(e)) return false;
    return true;
}
template <class T> bool finite(gyro::euler_angles<T> e) {
    return finite(e.first) && finite(e.second) && finite(e.third);
}
using gyro_test::all_nan; // tests/support/compare.hpp, as in the unit tests
using gyro_test::any_nan;
template <class T> gyro::quat<L> wide(gyro::quat<T> q) {
    return gyro::quat<L>::from_wxyz(L(q.w), L(q.x), L(q.y), L(q.z));
}
/// |‖q‖ − 1| in ε of T.
template <class T> L unit_error(gyro::quat<T> q) {
    const gyro::quat<L> w = wide(q);
    return std::fabs(std::sqrt(gyro::dot(w, w)) - L(1)) / eps_of<T>();
}
/// max |RᵀR − I| in ε of T, and det R.
template <class T> L orthonormality_error(const gyro::mat3<T>& m) {
    L worst = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            L s = 0;
            for (int k = 0; k < 3; ++k)
                s += L(m(k, r)) * L(m(k, c));
            worst = std::fmax(worst, std::fabs(s - (r == c ? L(1) : L(0))));
        }
    return worst / eps_of<T>();
}
template <class T> L det(const gyro::mat3<T>& m) {
    gyro::mat3<L> w;
    for (int i = 0; i < 9; ++i)
        w.e[i] = L(m.e[i]);
    return gyro::determinant(w);
}
/// q/‖q‖ in long double: the rotation of q, without its norm error.
inline gyro::quat<L> direction(gyro::quat<L> q) { return q / std::sqrt(gyro::dot(q, q)); }
/// The rotation distance 4·atan2(‖a − s b‖, ‖a + s b‖) of the rotations of a and b (each divided by
/// its norm first, so a norm error is not counted as a rotation: unit_error() checks that), in ε of T.
template <class T> L distance(gyro::quat<T> a, gyro::quat<T> b) {
    const gyro::quat<L> wa = direction(wide(a)), wb0 = direction(wide(b));
    const gyro::quat<L> wb = gyro::dot(wa, wb0) < L(0) ? -wb0 : wb0;
    const gyro::quat<L> d = wa - wb, s = wa + wb;
    return L(4) * std::atan2(std::sqrt(gyro::dot(d, d)), std::sqrt(gyro::dot(s, s))) / eps_of<T>();
}
/// Largest |entry difference| of two matrices, in ε of T.
template <class T> L matrix_distance(const gyro::mat3<T>& a, const gyro::mat3<T>& b) {
    L worst = 0;
    for (int i = 0; i < 9; ++i)
        worst = std::fmax(worst, std::fabs(L(a.e[i]) - L(b.e[i])));
    return worst / eps_of<T>();
}

/// The tolerances the fuzzers assert, in ε of T (docs/targets.md targets with a margin: the fuzzers
/// must never report rounding as a bug; the property tests assert the tight targets).
template <class T> struct tol {
    static constexpr bool single = std::numeric_limits<T>::digits <= 24;
    static constexpr L unit = 4; // |‖q‖ − 1| of every quaternion returned
    static constexpr L orthonormal = single ? 6 : 10; // max |RᵀR − I| of every matrix returned
    static constexpr L quat_matrix_quat = single ? 8 : 10;  // rotation distance, q → R → q
    static constexpr L rotvec_round_trip = 16;              // q → rotation vector → q
    static constexpr L euler_round_trip = single ? 10 : 12; // q → angles → q, every convention
    static constexpr L slerp_angle = 8; // |angle(a, q(t)) − tθ| (t in [0, 1])
};

/// The larger of a and b, NaN when either is NaN (std::fmax(err, NaN) keeps err, so a check built
/// on it would let a NaN result through).
inline L nan_max(L a, L b) { return std::isnan(a) || std::isnan(b) ? a + b : (a < b ? b : a); }

/// The common entry of the typed fuzzers: the first byte picks the scalar type (byte % 3: float,
/// double, long double) and one of `modes` cases ((byte >> 2) % modes); run(T{}, in, mode) is then
/// called with the rest of the input. Returns 0, as LLVMFuzzerTestOneInput must.
template <class Run>
int dispatch(const std::uint8_t* data, std::size_t size, int modes, Run&& run) {
    bytes in(data, size);
    const int b = in.byte();
    const int mode = (b >> 2) % modes;
    switch (b % 3) {
    case 0:
        run(float{}, in, mode);
        break;
    case 1:
        run(double{}, in, mode);
        break;
    default:
        run(static_cast<long double>(0), in, mode);
        break;
    }
    return 0;
}

} // namespace gyro_fuzz
