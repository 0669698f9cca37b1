// Edge cases of io.hpp: text with NaN, ±∞, −0, out-of-range numbers, garbage and trailing
// characters — one test per row of docs/edge_cases.md.
#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gyro/io.hpp>

#include <gtest/gtest.h>

#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

template <class T> class EdgeIo : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeIo, Scalars, );

template <class X> std::string text(const X& x) {
    std::ostringstream os;
    os << x;
    return os.str();
}

TYPED_TEST(EdgeIo, nan_infinity_and_signed_zero_survive_a_round_trip_through_text) {
    using T = TypeParam;
    const quat<T> q = Q<T>(nan_v<T>(), -inf_v<T>(), -T(0), denorm_v<T>());
    const std::optional<quat<T>> back = parse<quat<T>>(text(q));
    ASSERT_TRUE(back.has_value()) << text(q);
    EXPECT_TRUE(same_bits(*back, q)) << text(q);
    const vec3<T> v{max_v<T>(), -max_v<T>(), min_v<T>()};
    ASSERT_TRUE(parse<vec3<T>>(text(v)).has_value()) << text(v);
    EXPECT_TRUE(same_bits(*parse<vec3<T>>(text(v)), v));
}
TYPED_TEST(EdgeIo, parse_refuses_garbage_empty_text_trailing_text_and_out_of_range_numbers) {
    using T = TypeParam;
    using sv = std::string_view;
    const sv bads[] = {"",
                       "quat",
                       "quat(",
                       "quat(w=1, x=0, y=0)",
                       "quat(w=1, x=0, y=0, z=0) x",
                       "quat(x=0, w=1, y=0, z=0)",
                       "vec3(x=1, y=2, z=3)",
                       "quat(w=1e99999, x=0, y=0, z=0)",
                       "quat(w=--1, x=0, y=0, z=0)",
                       "quat(w=1,, x=0, y=0, z=0)",
                       "quat(w=0x, x=0, y=0, z=0)",
                       "quat(w=nan(, x=0, y=0, z=0)",
                       sv("quat(w=1\0, x=0, y=0, z=0)", 26)};
    for (const sv bad : bads)
        EXPECT_FALSE(parse<quat<T>>(bad).has_value()) << bad;
    EXPECT_TRUE(parse<quat<T>>("  quat( w = 1 , x=0, y=0, z=0 )  ").has_value());
}

} // namespace
