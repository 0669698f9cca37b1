// Tests of gyro/io.hpp: the text format (names every component), shortest round-trip output,
// stream flags and widths, parse() of everything operator<< (and std::format) writes, and the
// inputs parse() must refuse. std::formatter cases run only where <format> exists
// (GYRO_ENABLE_STD_FORMAT; not with GCC 12's libstdc++).
#include <gyro/io.hpp>

#include "support/compare.hpp"
#include "support/dual.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace gyro;

template <class X> std::string text(const X& x) {
    std::ostringstream os;
    os << x;
    return os.str();
}
using gyro_test::same_bits;              // −0 ≠ +0, NaN = NaN
using gyro_test::same_bits_and_nan_sign; // and −NaN ≠ +NaN

template <class T> class Io : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(Io, Scalars, );

// ---- the format ------------------------------------------------------------------------------------
TEST(IoFormat, every_component_is_named_and_matrices_are_written_by_rows) {
    EXPECT_EQ(text(quat<double>::identity()), "quat(w=1, x=0, y=0, z=0)");
    EXPECT_EQ(text(quat<double>::from_wxyz(0.5, -0.5, 0.25, 2)),
              "quat(w=0.5, x=-0.5, y=0.25, z=2)");
    EXPECT_EQ(text(vec3<float>{1, 2, 3}), "vec3(x=1, y=2, z=3)");
    EXPECT_EQ(text(vec2<double>{0.1, -0.0}), "vec2(x=0.1, y=-0)");
    EXPECT_EQ(text(complex<double>{0.5, -1}), "complex(re=0.5, im=-1)");
    EXPECT_EQ(text(mat2<double>::from_rows(1, 2, 3, 4)), "mat2(row0=(1, 2), row1=(3, 4))");
    EXPECT_EQ(text(mat3<double>::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 9)),
              "mat3(row0=(1, 2, 3), row1=(4, 5, 6), row2=(7, 8, 9))");
    EXPECT_EQ(text(axis_angle<double>{{0, 0, 1}, 1.5}),
              "axis_angle(axis=vec3(x=0, y=0, z=1), angle=1.5)");
    EXPECT_EQ(text(euler_angles<float>{0.1f, -0.2f, 3}),
              "euler_angles(first=0.1, second=-0.2, third=3)");
}

TYPED_TEST(Io, axis_angle_and_euler_angles_read_back_bit_for_bit) {
    using T = TypeParam;
    for (const quat<T>& q : gyro_test::random_unit_quats<T>(100, 24)) {
        const axis_angle<T> a = to_axis_angle(q);
        const auto pa = parse<axis_angle<T>>(text(a));
        ASSERT_TRUE(pa.has_value()) << text(a);
        EXPECT_TRUE(same_bits(pa->axis, a.axis) && same_bits(pa->angle, a.angle)) << text(a);
        const euler_angles<T> e = to_euler<euler_convention::intrinsic_zyx>(q);
        const auto pe = parse<euler_angles<T>>(text(e));
        ASSERT_TRUE(pe.has_value()) << text(e);
        EXPECT_EQ(*pe, e) << text(e);
    }
    std::ostringstream os;
    os << std::setw(4) << axis_angle<T>{{T(1), T(0), T(0)}, T(2)};
    EXPECT_EQ(os.str(), "axis_angle(axis=vec3(x=   1, y=   0, z=   0), angle=   2)");
    EXPECT_FALSE(parse<axis_angle<T>>("axis_angle(angle=1, axis=vec3(x=1, y=0, z=0))").has_value());
    EXPECT_FALSE(parse<euler_angles<T>>("euler_angles(first=1, second=2)").has_value());
}

TEST(IoFormat, default_output_is_the_shortest_text_that_reads_back) {
    EXPECT_EQ(text(vec2<float>{0.1f, 1e-45f}), "vec2(x=0.1, y=1e-45)");
    EXPECT_EQ(text(vec2<double>{0.1, 1e300}), "vec2(x=0.1, y=1e+300)");
    EXPECT_EQ(text(vec3<double>{std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()}),
              "vec3(x=inf, y=-inf, z=nan)");
}

TYPED_TEST(Io, shortest_output_reads_back_bit_for_bit) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    std::vector<quat<T>> qs = gyro_test::random_unit_quats<T>(300, 21);
    for (const quat<T>& q : gyro_test::edge_nonunit_quats<T>())
        qs.push_back(q);
    for (const quat<T>& q : gyro_test::nonfinite_quats<T>())
        qs.push_back(q);
    qs.push_back(quat<T>::from_wxyz(L::denorm_min(), -L::min(), L::max(), L::lowest()));
    qs.push_back(quat<T>::from_wxyz(T(-0.0), T(0), -L::denorm_min() * T(3), L::epsilon()));
    for (const quat<T>& q : qs) {
        const std::optional<quat<T>> p = parse<quat<T>>(text(q));
        ASSERT_TRUE(p.has_value()) << text(q);
        EXPECT_TRUE(same_bits_and_nan_sign(*p, q)) << text(q); // NaN's sign too
    }
    for (const vec3<T>& v : gyro_test::edge_vectors<T>()) {
        const std::optional<vec3<T>> p = parse<vec3<T>>(text(v));
        ASSERT_TRUE(p.has_value()) << text(v);
        EXPECT_TRUE(same_bits(*p, v)) << text(v);
    }
    for (const quat<T>& q : gyro_test::random_unit_quats<T>(50, 22)) {
        const mat3<T> m = to_matrix(q);
        const std::optional<mat3<T>> p = parse<mat3<T>>(text(m));
        ASSERT_TRUE(p.has_value()) << text(m);
        EXPECT_TRUE(same_bits(*p, m)) << text(m);
        const mat2<T> m2 = mat2<T>::from_rows(q.w, q.x, q.y, q.z);
        EXPECT_EQ(parse<mat2<T>>(text(m2)), m2);
        const complex<T> c{q.w, q.x};
        EXPECT_EQ(parse<complex<T>>(text(c)), c);
        const vec2<T> v2{q.y, q.z};
        EXPECT_EQ(parse<vec2<T>>(text(v2)), v2);
    }
}

// ---- stream flags -------------------------------------------------------------------------------------
TEST(IoStream, width_fill_and_adjustment_apply_to_each_number_then_reset) {
    std::ostringstream os;
    os << std::setw(5) << std::setfill('*') << vec2<double>{1, -2} << '|' << 7;
    EXPECT_EQ(os.str(), "vec2(x=****1, y=***-2)|7");
    std::ostringstream left;
    left << std::left << std::setw(4) << complex<float>{1, 2};
    EXPECT_EQ(left.str(), "complex(re=1   , im=2   )");
}

TEST(IoStream, user_set_flags_format_each_component) {
    const quat<double> q = quat<double>::from_wxyz(1, 0.5, -0.25, 1e-20);
    std::ostringstream fixed;
    fixed << std::fixed << std::setprecision(2) << q;
    EXPECT_EQ(fixed.str(), "quat(w=1.00, x=0.50, y=-0.25, z=0.00)");
    std::ostringstream sci;
    sci << std::scientific << std::setprecision(1) << std::uppercase << q;
    EXPECT_EQ(sci.str(), "quat(w=1.0E+00, x=5.0E-01, y=-2.5E-01, z=1.0E-20)");
    std::ostringstream prec;
    prec << std::setprecision(3) << quat<double>::from_wxyz(1.0 / 3, 0, 0, 0);
    EXPECT_EQ(prec.str(), "quat(w=0.333, x=0, y=0, z=0)");
    std::ostringstream plus;
    plus << std::showpos << vec2<double>{1, -1};
    EXPECT_EQ(plus.str(), "vec2(x=+1, y=-1)");
}

TYPED_TEST(Io, text_written_with_any_flags_parses_and_hexfloat_is_exact) {
    using T = TypeParam;
    for (const quat<T>& q : gyro_test::random_unit_quats<T>(50, 23)) {
        std::ostringstream hex, sci, fix, pos;
        hex << std::hexfloat << q;
        sci << std::scientific << std::uppercase
            << std::setprecision(std::numeric_limits<T>::max_digits10) << q;
        fix << std::fixed << std::setprecision(3) << std::setw(9) << q;
        pos << std::showpos << q;
        const auto h = parse<quat<T>>(hex.str());
        ASSERT_TRUE(h.has_value()) << hex.str();
        EXPECT_TRUE(same_bits(*h, q)) << hex.str();
        const auto s = parse<quat<T>>(sci.str());
        ASSERT_TRUE(s.has_value()) << sci.str();
        EXPECT_TRUE(same_bits(*s, q)) << sci.str(); // max_digits10 significant digits are exact too
        const auto f = parse<quat<T>>(fix.str());
        ASSERT_TRUE(f.has_value()) << fix.str();
        EXPECT_LE(std::abs(f->w - q.w), T(0.0005)) << fix.str();
        EXPECT_EQ(parse<quat<T>>(pos.str()), q) << pos.str();
    }
}

TEST(IoStream, default_output_ignores_the_locale_and_flagged_output_uses_it) {
    struct comma : std::numpunct<char> {
        char do_decimal_point() const override { return ','; }
    };
    std::ostringstream os;
    os.imbue(std::locale(std::locale::classic(), new comma));
    os << vec2<double>{0.5, 1.25};
    EXPECT_EQ(os.str(), "vec2(x=0.5, y=1.25)");
    std::ostringstream flagged;
    flagged.imbue(std::locale(std::locale::classic(), new comma));
    flagged << std::fixed << std::setprecision(1) << vec2<double>{0.5, 1.25};
    EXPECT_EQ(flagged.str(), "vec2(x=0,5, y=1,2)");
}

TEST(IoStream, a_user_scalar_prints_with_its_own_operator) {
    using D = gyro_test::dual<double>;
    const std::string s = text(vec2<D>{D(1.5, 2), D(0.25, -1)});
    EXPECT_EQ(s, "vec2(x=1.5 + 2ε, y=0.25 - 1ε)");
}

// ---- parse ----------------------------------------------------------------------------------------------
TEST(IoParse, whitespace_around_tokens_is_accepted) {
    EXPECT_EQ(parse<quat<double>>("  quat ( w = 1 ,x=2,  y =3 , z= 4 )\n"),
              quat<double>::from_wxyz(1, 2, 3, 4));
    EXPECT_EQ(parse<mat2<float>>("mat2( row0 = ( 1 , 2 ) , row1=(3,4) )"),
              mat2<float>::from_rows(1, 2, 3, 4));
    EXPECT_EQ(parse<vec3<double>>("vec3(x=+1e3, y=-0x1.8p+1, z=INF)"),
              (vec3<double>{1000, -3, std::numeric_limits<double>::infinity()}));
}

TEST(IoParse, anything_else_is_refused) {
    const char* bad[] = {
        "",
        "quat",
        "quat()",
        "quat(w=1, x=0, y=0)",               // missing z
        "quat(w=1, x=0, y=0, z=0, t=0)",     // extra component
        "quat(x=0, y=0, z=0, w=1)",          // labels out of order: the order is part of the format
        "quat(1, 0, 0, 0)",                  // labels required
        "quat(w=1, x=0, y=0, z=0) trailing", // trailing text
        "quat(w=1, x=0, y=0, z=0",           // unclosed
        "quat(w=--1, x=0, y=0, z=0)",        // double sign
        "quat(w=1., x=, y=0, z=0)",          // empty number
        "vec4(x=1, y=0, z=0, w=0)",          // another type
        "quat(w=1e400, x=0, y=0, z=0)",      // out of double's range
        "quat(w=one, x=0, y=0, z=0)",
    };
    for (const char* s : bad)
        EXPECT_FALSE(parse<quat<double>>(s).has_value()) << s;
    EXPECT_FALSE(parse<vec3<float>>("vec3(x=1e39, y=0, z=0)").has_value()); // out of float's range
    EXPECT_FALSE(parse<vec3<float>>("vec2(x=1, y=0)").has_value());
    EXPECT_FALSE(parse<mat2<double>>("mat2(row1=(1, 0), row0=(0, 1))").has_value());
    EXPECT_FALSE(parse<mat3<double>>("mat3(row0=(1, 0, 0), row1=(0, 1, 0))").has_value());
    EXPECT_FALSE(parse<complex<double>>("complex(im=1, re=0)").has_value());
}

// ---- parse: the grammar is strict (issue: decimals followed by garbage were read as hex) ---------------
TEST(IoParse, decimals_followed_by_letters_are_refused_not_read_as_prefixless_hex) {
    for (const char* bad :
         {"1e", "0.1f", "12abc", "1E", "1e+", "3.5d", "ff", "abc", "1.8q+1", "12a"}) {
        const std::string s = std::string("vec2(x=") + bad + ", y=0)";
        EXPECT_FALSE(parse<vec2<double>>(s).has_value()) << s;
        EXPECT_FALSE(parse<vec2<float>>(s).has_value()) << s;
        EXPECT_FALSE(parse<vec2<long double>>(s).has_value()) << s;
    }
    // what std::format's {:a} writes (hex without "0x", always with a binary exponent) still reads
    EXPECT_EQ(parse<vec2<double>>("vec2(x=1.8p+1, y=-1p-2)"), (vec2<double>{3, -0.25}));
    EXPECT_EQ(parse<vec2<float>>("vec2(x=1.ep+1, y=0p+0)"), (vec2<float>{3.75f, 0}));
}

TEST(IoParse, a_sign_or_a_word_after_0x_is_refused) {
    for (const char* bad :
         {"0x-1", "0x+1", "-0x-1", "0X-1p+0", "0xinf", "0xnan", "0x", "0xp+1", "0x 1"}) {
        const std::string s = std::string("vec2(x=") + bad + ", y=0)";
        EXPECT_FALSE(parse<vec2<double>>(s).has_value()) << s;
        EXPECT_FALSE(parse<vec2<long double>>(s).has_value()) << s;
    }
    EXPECT_EQ(parse<vec2<double>>("vec2(x=-0x1p+0, y=+0x.8p+1)"), (vec2<double>{-1, 1}));
}

TYPED_TEST(Io, underflow_to_zero_is_refused_like_overflow_and_subnormals_are_kept) {
    using T = TypeParam;
    using L = std::numeric_limits<T>;
    const auto x_of = [](const std::string& number) {
        return parse<vec2<T>>("vec2(x=" + number + ", y=0)");
    };
    // a nonzero number that rounds to zero in T: refused, as an overflow is
    for (const char* tiny : {"1e-99999", "-1e-99999", "1e-6000", "0x1p-99999"})
        EXPECT_FALSE(x_of(tiny).has_value()) << tiny;
    EXPECT_FALSE(x_of("1e99999").has_value());
    // half of the smallest subnormal rounds to zero; the smallest itself and 3× it are kept
    const char* below_half = L::digits == 24   ? "6e-46"     // denorm_min 1.4e-45
                             : L::digits == 53 ? "2e-324"    // 4.9e-324
                             : L::digits == 64 ? "1.5e-4951" // x87: 3.6e-4951
                                               : "3e-4966";  // binary128: 6.5e-4966
    EXPECT_FALSE(x_of(below_half).has_value()) << below_half;
    for (const T sub : {L::denorm_min(), T(3) * L::denorm_min(), L::min() / T(1024)}) {
        const std::optional<vec2<T>> back = parse<vec2<T>>(text(vec2<T>{sub, -sub}));
        ASSERT_TRUE(back.has_value()) << text(vec2<T>{sub, -sub});
        EXPECT_TRUE(same_bits(back->x, sub) && same_bits(back->y, -sub));
    }
    // zero written with any exponent is zero, not an underflow
    const auto z = x_of("0e-99999");
    ASSERT_TRUE(z.has_value());
    EXPECT_TRUE(same_bits(z->x, T(0)));
    const auto mz = x_of("-0.000e-400");
    ASSERT_TRUE(mz.has_value());
    EXPECT_TRUE(same_bits(mz->x, -T(0)));
}

/// Sets the global C locale's LC_NUMERIC to one whose decimal point is ',' for the lifetime of the
/// object, when one is installed (or named by the environment variable GYRO_TEST_COMMA_LOCALE).
class comma_c_locale {
public:
    comma_c_locale() {
        const char* saved = std::setlocale(LC_NUMERIC, nullptr);
        saved_ = saved ? saved : "C";
        std::vector<std::string> names;
        if (const char* env = std::getenv("GYRO_TEST_COMMA_LOCALE")) names.emplace_back(env);
        for (const char* n : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8",
                              "ru_RU.UTF-8", "ru_RU.utf8", "es_ES.UTF-8", "it_IT.UTF-8",
                              "nl_NL.UTF-8", "pt_BR.UTF-8", "de_DE", "fr_FR", "German_Germany"})
            names.emplace_back(n);
        for (const std::string& n : names)
            if (std::setlocale(LC_NUMERIC, n.c_str()) != nullptr) {
                if (std::strcmp(std::localeconv()->decimal_point, ",") == 0) {
                    active_ = true;
                    return;
                }
                std::setlocale(LC_NUMERIC, saved_.c_str());
            }
    }
    ~comma_c_locale() { std::setlocale(LC_NUMERIC, saved_.c_str()); }
    comma_c_locale(const comma_c_locale&) = delete;
    comma_c_locale& operator=(const comma_c_locale&) = delete;
    bool active() const { return active_; }

private:
    std::string saved_;
    bool active_ = false;
};

TEST(IoParse, long_double_subnormals_round_trip_under_a_global_locale_with_comma_decimals) {
    using T = long double;
    using L = std::numeric_limits<T>;
    const comma_c_locale comma;
    if (!comma.active())
        GTEST_SKIP() << "no C locale with ',' decimals installed (e.g. de_DE.UTF-8; or name one "
                        "in GYRO_TEST_COMMA_LOCALE)";
    for (const T sub :
         {L::denorm_min(), T(3) * L::denorm_min(), L::min() / T(3), -L::min() / T(7)}) {
        const vec3<T> v{sub, T(0.5), -T(1.25)};
        const std::optional<vec3<T>> p = parse<vec3<T>>(text(v)); // shortest: '.' always
        ASSERT_TRUE(p.has_value()) << text(v);
        EXPECT_TRUE(same_bits(*p, v)) << text(v);
        std::ostringstream hex; // the stream's locale is the classic one: '.' there too
        hex << std::hexfloat << v;
        const std::optional<vec3<T>> h = parse<vec3<T>>(hex.str());
        ASSERT_TRUE(h.has_value()) << hex.str();
        EXPECT_TRUE(same_bits(*h, v)) << hex.str();
    }
    EXPECT_FALSE(parse<vec3<T>>("vec3(x=1e-99999, y=0, z=0)").has_value());
}

TEST(IoParse, space_fill_round_trips_and_other_fill_or_comma_decimals_are_refused_not_misread) {
    const quat<double> q = quat<double>::from_wxyz(0.5, -0.25, 0.125, 1.5);
    for (const bool left : {false, true}) {
        std::ostringstream os;
        if (left) os << std::left;
        os << std::setw(12) << q; // the default fill ' ': reads back exactly
        EXPECT_EQ(parse<quat<double>>(os.str()), q) << os.str();
    }
    std::ostringstream star;
    star << std::setw(8) << std::setfill('*') << q; // quat(w=*****0.5, ...)
    EXPECT_FALSE(parse<quat<double>>(star.str()).has_value()) << star.str();

    // ',' decimals (no digit grouping): refused, or (no decimals written) the written values
    struct comma : std::numpunct<char> {
        char do_decimal_point() const override { return ','; }
    };
    for (const int precision : {1, 3}) {
        std::ostringstream os;
        os.imbue(std::locale(std::locale::classic(), new comma));
        os << std::fixed << std::setprecision(precision)
           << quat<double>::from_wxyz(1234.5, -0.25, 0.125, 2);
        const auto p = parse<quat<double>>(os.str());
        EXPECT_FALSE(p.has_value()) << os.str();
        const auto m = parse<mat3<double>>([&] {
            std::ostringstream o;
            o.imbue(std::locale(std::locale::classic(), new comma));
            o << std::fixed << std::setprecision(precision)
              << mat3<double>::from_rows(1234.5, 0.5, 2, 3, 4.25, 5, 6, 7, 8.5);
            return o.str();
        }());
        EXPECT_FALSE(m.has_value());
    }
}

// ---- std::format ------------------------------------------------------------------------------------------
#if GYRO_ENABLE_STD_FORMAT
TEST(IoFormatter, format_specs_are_passed_to_each_component) {
    const quat<double> q = quat<double>::from_wxyz(1, 0.5, -0.25, 0);
    EXPECT_EQ(std::format("{}", q), text(q));
    EXPECT_EQ(std::format("{:.3f}", q), "quat(w=1.000, x=0.500, y=-0.250, z=0.000)");
    EXPECT_EQ(std::format("{:>5}", vec2<float>{1, 2}), "vec2(x=    1, y=    2)");
    EXPECT_EQ(std::format("{:+.1e}", complex<double>{1, -2}), "complex(re=+1.0e+00, im=-2.0e+00)");
    EXPECT_EQ(std::format("{}", mat3<double>::identity()), text(mat3<double>::identity()));
    EXPECT_EQ(std::format("{:.0f}", mat2<double>::from_rows(1, 2, 3, 4)),
              "mat2(row0=(1, 2), row1=(3, 4))");
    EXPECT_EQ(parse<quat<double>>(std::format("{:a}", q)), q);
    EXPECT_EQ(std::format("{:.1f}", axis_angle<double>{{0, 0, 1}, 1.5}),
              "axis_angle(axis=vec3(x=0.0, y=0.0, z=1.0), angle=1.5)");
    EXPECT_EQ(std::format("{}", euler_angles<double>{0.1, 0.2, 0.3}),
              "euler_angles(first=0.1, second=0.2, third=0.3)");
}
#else
TEST(IoFormatter, std_format_is_not_available_with_this_standard_library) {
    GTEST_SKIP() << "no usable <format> (__cpp_lib_format undefined); GYRO_ENABLE_STD_FORMAT=0";
}
#endif

} // namespace
