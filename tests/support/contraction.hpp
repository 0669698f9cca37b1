// tests/support/contraction.hpp — identities that are exact in IEEE arithmetic, checked in builds
// where the compiler may fuse a·b + c into one fused multiply-add (floating-point contraction).
//
// GCC contracts across statements by default (-ffp-contract=fast, even with -std=c++17) and Clang
// within one expression (-ffp-contract=on) wherever the target has an FMA instruction: x86-64 with
// -mfma or -march=native on an FMA machine, and every AArch64. A fused a·b − c·d rounds once where
// the plain one rounds three times, and which product is fused is the compiler's choice, so two
// formulas that give the same bits in IEEE arithmetic (cross(a, b) and −cross(b, a), a·b and b·a for
// rotations about one axis, gyro and GLM summing in the same order) then differ by a rounding of
// the operands' scale. docs/accuracy.md states it for users.
//
// - fp_contraction: true where contraction may happen (the target macros above; GYRO_TEST_FP_CONTRACTION
//   = 0 or 1 overrides). Builds without it, such as the portable-o2 and test presets on x86-64,
//   keep every identity bit for bit.
// - equal_up_to_contraction(a, b, tolerance): an AssertionResult — a == b component by component
//   (operator==, so −0 equals +0) without contraction; with it, every |a_i − b_i| ≤ tolerance,
//   where the test states tolerance in ε of the operands' scale.
// - same_bits_up_to_contraction(a, b, tolerance): the same with same_scalar's "exactly" (sign of
//   zero, NaN matches NaN) without contraction, and non-finite components compared exactly with it.
//
// Includes: support/edge_cases.hpp, support/reference.hpp, <gtest/gtest.h>, <cmath>, <string>.
#pragma once

#include "support/edge_cases.hpp"
#include "support/reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace gyro_test {

#if defined(GYRO_TEST_FP_CONTRACTION)
inline constexpr bool fp_contraction = GYRO_TEST_FP_CONTRACTION != 0;
#elif defined(__FMA__) || defined(__ARM_FEATURE_FMA) || defined(__FP_FAST_FMA) ||                  \
    defined(__FP_FAST_FMAF)
inline constexpr bool fp_contraction = true;
#else
inline constexpr bool fp_contraction = false;
#endif

/// Skips the current GoogleTest case where the build fuses multiply-adds, for checks whose bounds
/// are calibrated for plain IEEE arithmetic (the message says why).
#define GYRO_SKIP_UNDER_FP_CONTRACTION(why)                                                        \
    do {                                                                                           \
        if (::gyro_test::fp_contraction) GTEST_SKIP() << "FMA contraction: " << (why);             \
    } while (false)

/// a == b in every component; where fp_contraction, |a_i − b_i| ≤ tolerance instead.
template <class X, class T>
::testing::AssertionResult equal_up_to_contraction(const X& a, const X& b, T tolerance) {
    const auto pa = edge::parts(a), pb = edge::parts(b);
    for (std::size_t i = 0; i < pa.size(); ++i) {
        const bool ok = fp_contraction ? std::fabs(pa[i] - pb[i]) <= tolerance : pa[i] == pb[i];
        if (!ok)
            return ::testing::AssertionFailure()
                   << describe(a) << " vs " << describe(b) << " differ in component " << i
                   << (fp_contraction ? " by more than " + describe(tolerance)
                                      : std::string(" (no contraction: must be equal)"));
    }
    return ::testing::AssertionSuccess();
}

/// same_scalar in every component (the same value and sign of zero, or both NaN); where
/// fp_contraction, components finite in both within tolerance instead, the others still
/// same_scalar (the same infinity, NaN where the other is NaN).
template <class X, class T>
::testing::AssertionResult same_bits_up_to_contraction(const X& a, const X& b, T tolerance) {
    const auto pa = parts(a), pb = parts(b);
    for (std::size_t i = 0; i < pa.size(); ++i) {
        const bool finite = std::isfinite(pa[i]) && std::isfinite(pb[i]);
        const bool ok = fp_contraction && finite ? std::fabs(pa[i] - pb[i]) <= tolerance
                                                 : same_scalar(pa[i], pb[i]);
        if (!ok) {
            // Component by component, so that any type with parts() can be described.
            ::testing::AssertionResult r = ::testing::AssertionFailure();
            r << "component " << i << " differs:";
            for (std::size_t j = 0; j < pa.size(); ++j)
                r << (j == 0 ? " (" : ", ") << describe(pa[j]) << " vs " << describe(pb[j]);
            return r << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

} // namespace gyro_test
