// The scalar types a typed test suite runs over: one list for the whole suite.
//
//   gyro_test::scalar_types  float, double and long double
//   gyro_test::float_and_double  float and double (the GLM comparisons: GLM has no long double)
//
// A build configured with GYRO_TEST_LONG_DOUBLE=0 drops long double from scalar_types. The
// optimized gates (release-native, portable-o2) do so: on x86-64, long double is x87 arithmetic,
// which neither -march nor the optimization level changes (no contraction, no vectorization), so
// its cases there repeat the Debug and sanitizer gates' results while costing a third of the build.
#pragma once

#include <gtest/gtest.h>

#ifndef GYRO_TEST_LONG_DOUBLE
#define GYRO_TEST_LONG_DOUBLE 1
#endif

namespace gyro_test {

#if GYRO_TEST_LONG_DOUBLE
using scalar_types = ::testing::Types<float, double, long double>;
#else
using scalar_types = ::testing::Types<float, double>;
#endif
using float_and_double = ::testing::Types<float, double>;

} // namespace gyro_test
