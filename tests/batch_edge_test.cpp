// Edge cases of batch.hpp: empty arrays (null pointers), NaN in one vector or in the quaternion,
// in-place use, non-unit quaternions — one test per row of docs/edge_cases.md.
#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gyro/batch.hpp>

#include <gtest/gtest.h>

#include <cstddef>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeBatch : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeBatch, Scalars, );

template <class T> quat<T> qa() { return normalize(Q<T>(1, 2, -3, 4)); }

TYPED_TEST(EdgeBatch, zero_count_does_nothing_even_with_null_pointers) {
    using T = TypeParam;
    rotate(qa<T>(), static_cast<const vec3<T>*>(nullptr), static_cast<vec3<T>*>(nullptr), 0);
    rotate(qa<T>(), static_cast<const T*>(nullptr), static_cast<const T*>(nullptr),
           static_cast<const T*>(nullptr), static_cast<T*>(nullptr), static_cast<T*>(nullptr),
           static_cast<T*>(nullptr), 0);
    rotate(static_cast<const quat<T>*>(nullptr), static_cast<const vec3<T>*>(nullptr),
           static_cast<vec3<T>*>(nullptr), 0);
    multiply(static_cast<const quat<T>*>(nullptr), static_cast<const quat<T>*>(nullptr),
             static_cast<quat<T>*>(nullptr), 0);
    SUCCEED();
}
TYPED_TEST(EdgeBatch, nan_in_one_vector_gives_nan_in_that_output_only) {
    using T = TypeParam;
    constexpr std::size_t n = 37; // past every SIMD width, with a tail
    vec3<T> in[n], out[n];
    for (std::size_t i = 0; i < n; ++i)
        in[i] = vec3<T>{T(i), T(1), T(-2)};
    in[17].y = nan_v<T>();
    rotate(qa<T>(), in, out, n);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(any_nan(out[i]), i == 17) << i;
    quat<T> qs[n];
    for (std::size_t i = 0; i < n; ++i)
        qs[i] = qa<T>();
    rotate(qs, in, out, n);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(any_nan(out[i]), i == 17) << i;
}
TYPED_TEST(EdgeBatch, nan_in_the_quaternion_gives_nan_in_every_output) {
    using T = TypeParam;
    constexpr std::size_t n = 19;
    vec3<T> in[n], out[n];
    for (std::size_t i = 0; i < n; ++i)
        in[i] = vec3<T>{T(1), T(i), T(0)};
    rotate(Q<T>(nan_v<T>(), 0, 0, 0), in, out, n); // NaN passes the unit check
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_TRUE(all_nan(out[i])) << i;
    quat<T> a[n], b[n], c[n];
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = qa<T>();
        b[i] = i == 5 ? Q<T>(0, nan_v<T>(), 0, 0) : qa<T>();
    }
    multiply(a, b, c, n);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(all_nan(c[i]), i == 5) << i;
}
TYPED_TEST(EdgeBatch, in_place_rotation_equals_out_of_place) {
    using T = TypeParam;
    constexpr std::size_t n = 21;
    vec3<T> a[n], b[n];
    for (std::size_t i = 0; i < n; ++i)
        a[i] = vec3<T>{T(i), T(2) - T(i), T(0.5)};
    rotate(qa<T>(), a, b, n);
    rotate(qa<T>(), a, a, n);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_TRUE(same_bits(a[i], b[i])) << i;
}
TYPED_TEST(EdgeBatch, a_non_unit_or_zero_quaternion_fails_the_precondition_check) {
    using T = TypeParam;
    vec3<T> in[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, out[3];
#if defined(NDEBUG)
    // Release: the one-quaternion forms rotate by q/‖q‖ (their matrix is divided by ‖q‖²); the
    // zero quaternion gives NaN everywhere (0/0).
    rotate(T(2) * qa<T>(), in, out, 3);
    for (int i = 0; i < 3; ++i)
        EXPECT_LE(max_diff(out[i], rotate(qa<T>(), in[i])), tol<T>(4));
    rotate(Q<T>(0, 0, 0, 0), in, out, 3);
    for (int i = 0; i < 3; ++i)
        EXPECT_TRUE(all_nan(out[i]));
#else
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(rotate(T(2) * qa<T>(), in, out, 3), "unit quaternion");
    EXPECT_DEATH(rotate(Q<T>(0, 0, 0, 0), in, out, 3), "unit quaternion");
#endif
}

} // namespace
