// Edge cases of the umbrella header gyro.hpp: the NaN/Inf sweep, every public function of gyro.hpp
// run on combinations of hostile values — NaN, ±∞, ±0, the smallest denormal and normal, tiny, huge
// and the largest finite numbers, 1e8 rad — checking the rules of docs/edge_cases.md § "Rules":
//   1. NaN in ⇒ NaN out: a NaN in any input the function reads gives NaN in at least one output
//      component (or std::nullopt / false): never a plausible value, never the identity.
//   2. ±∞ in ⇒ no finite output, for the functions documented "NaN or ±∞ give NaN".
//   3. Finite, valid input ⇒ a unit quaternion / orthonormal matrix, for the conversions.
//   4. No undefined behaviour on any input: the asan preset (GCC UBSan) and the fuzz preset (Clang
//      UBSan, which also checks float→int conversions) run this test.
// With assertions active (debug builds), inputs that violate a GYRO_ASSERT precondition are left out
// (assert_test checks that they fire); without assertions every input is used.
// Prints one "[gyro-sweep]" line per function: the number of hostile inputs it was given.
#include "support/edge_cases.hpp"
#include "support/scalar_types.hpp"

#include <gyro/gyro.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace gyro;
using namespace gyro_test::edge;

#if defined(GYRO_DISABLE_ASSERTS) || (defined(NDEBUG) && !defined(GYRO_ENABLE_ASSERTS))
constexpr bool asserts_on = false;
#else
constexpr bool asserts_on = true;
#endif

template <class X> bool nan_in(const X& x) { return any_nan(x); }
template <class X> bool inf_in(const X& x) {
    for (const auto v : parts(x))
        if (std::isinf(v)) return true;
    return false;
}

/// Counts calls per function and collects the first failures of each rule.
struct recorder {
    std::map<std::string, long> calls;
    std::map<std::string, long> failures; // message → how often
    void fail(const std::string& what) { ++failures[what]; }
    void report(const char* type) const {
        long total = 0;
        for (const auto& [name, n] : calls) {
            std::printf("[gyro-sweep] %s %s: %ld inputs\n", type, name.c_str(), n);
            total += n;
        }
        std::printf("[gyro-sweep] %s: %zu functions, %ld calls\n", type, calls.size(), total);
    }
};

template <class T> struct sweep {
    recorder& rec;
    std::vector<T> s = hostile_scalars<T>();
    std::vector<quat<T>> qs;
    std::vector<vec3<T>> vs;
    std::vector<mat3<T>> ms;
    std::vector<euler_angles<T>> es;

    explicit sweep(recorder& out) : rec(out) {
        const std::vector<T> c = hostile_components<T>();
        for (const T w : c)
            for (const T x : c)
                for (const T y : c)
                    for (const T z : c)
                        qs.push_back(Q<T>(w, x, y, z));
        for (const quat<T>& q :
             {normalize(Q<T>(1, 2, 3, 4)), quat<T>::identity(), Q<T>(0, 1, 0, 0)})
            qs.push_back(q);
        for (const T x : s)
            for (const T y : s)
                for (const T z : {s[0], s[3], s[5], s[8], s[13], s[14], T(-2)})
                    vs.push_back(vec3<T>{x, y, z});
        const mat3<T> r = to_matrix(normalize(Q<T>(1, -2, 3, 4)));
        const mat3<T> specials[] = {mat3<T>::identity(), r, mat3<T>::zero(),
                                    mat3<T>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, -1),
                                    mat3<T>::from_rows(1, 2, 3, 2, 4, 6, 1, 0, 1)};
        for (const mat3<T>& m : specials) {
            ms.push_back(m);
            for (const T x : s) {
                ms.push_back(x * m);
                for (int i = 0; i < 9; ++i) {
                    mat3<T> n = m;
                    n.e[i] = x;
                    ms.push_back(n);
                }
            }
        }
        for (const T a : s)
            for (const T b : s)
                for (const T cc : {s[0], s[1], s[3], s[8], s[11], s[12]})
                    es.push_back(euler_angles<T>{a, b, cc});
    }

    /// Rule 1 (and 2 when `inf_poisons`): out must carry NaN (or be non-finite) when the input does.
    template <class Out>
    void check(const char* fn, bool nan_input, bool inf_input, const Out& out, bool inf_poisons) {
        ++rec.calls[fn];
        if (nan_input && !nan_in(out)) rec.fail(std::string(fn) + ": NaN in, no NaN out");
        if (inf_poisons && inf_input && !nan_input && all_finite(out))
            rec.fail(std::string(fn) + ": ±inf in, finite out");
    }
    void check_unit(const char* fn, quat<T> q, T tol) {
        if (!(unit_error(q) <= tol)) rec.fail(std::string(fn) + ": finite valid input, not unit");
    }
    void check_rotation(const char* fn, const mat3<T>& m, T tol) {
        if (!(orthonormality_error(m) <= tol && determinant(m) > T(0)))
            rec.fail(std::string(fn) + ": finite valid input, not a rotation");
    }

    static bool unit_ok(quat<T> q) { return !asserts_on || detail::loosely_unit(q); }
    static bool batch_ok(quat<T> q) { return !asserts_on || detail::roughly_unit(q); }
    static bool det_ok(const mat3<T>& m) { return !asserts_on || !(determinant(m) <= T(0)); }

    void scalars() {
        for (const T x : s) {
            const bool n = nan_in(x), i = inf_in(x);
            check("radians", n, i, radians(x), false);
            check("degrees", n, i, degrees(x), false);
            check("from_angle", n, i, from_angle(x), true);
            check("polar", n, i, polar(T(2), x), true);
            check("rotation(angle)", n, i, rotation(x), true);
            check("rotation_x", n, i, rotation_x(x), true);
            check("rotation_y", n, i, rotation_y(x), true);
            check("rotation_z", n, i, rotation_z(x), true);
            check("rotation_degrees", n, i, rotation_degrees(x), true);
            check("rotation_x_degrees", n, i, rotation_x_degrees(x), true);
            check("rotation_y_degrees", n, i, rotation_y_degrees(x), true);
            check("rotation_z_degrees", n, i, rotation_z_degrees(x), true);
            if (!n && !i) check_rotation("rotation_z", rotation_z(x), tol<T>(4));
        }
    }

    void vectors() {
        const vec3<T> good{T(0.3), T(-0.4), T(1.2)};
        for (const vec3<T>& v : vs) {
            const bool n = nan_in(v), i = inf_in(v);
            const vec2<T> v2{v.x, v.y};
            const bool n2 = nan_in(v2), i2 = inf_in(v2);
            check("length(vec3)", n, i, length(v), false);
            check("normalize(vec3)", n, i, normalize(v), true);
            check("try_normalize(vec3)", n, i, try_normalize(v), false);
            check("length(vec2)", n2, i2, length(v2), false);
            check("normalize(vec2)", n2, i2, normalize(v2), true);
            check("angle(vec3, vec3)", n, i, angle(v, good), true);
            check("angle(vec2, vec2)", n2, i2, angle(v2, vec2<T>{1, 2}), true);
            check("cross", n, i, cross(v, good), false);
            check("from_rotation_vector", n, i, quat<T>::from_rotation_vector(v), true);
            check("rotation(rotation_vector)", n, i, rotation(v), true);
            check("rotate(quat, v)", n, i, rotate(normalize(Q<T>(1, 2, 3, 4)), v), false);
            check("hat", n, i, hat(v), false);
            check("left_jacobian", n, i, left_jacobian(v), true);
            check("right_jacobian", n, i, right_jacobian(v), true);
            check("left_jacobian_inverse", n, i, left_jacobian_inverse(v), true);
            check("right_jacobian_inverse", n, i, right_jacobian_inverse(v), true);
            check("rotation_between(v, b)", n, i, rotation_between(v, good), true);
            check("rotation_between(a, v)", n, i, rotation_between(good, v), true);
            check("look_rotation", n, i, look_rotation(v, vec3<T>{0, 1, 0}), true);
            check("view_rotation", n, i, view_rotation(vec3<T>{0, 0, -1}, v), true);
            check("integrate_world", n, i, integrate_world(quat<T>::identity(), v, T(0.5)), true);
            check("integrate_body", n, i, integrate_body(quat<T>::identity(), v, T(0.5)), true);
            for (const T a : {s[0], s[1], s[3], s[8], s[11], s[12], s[13]}) {
                const bool na = n || nan_in(a), ia = i || inf_in(a);
                check("from_axis_angle", na, ia, quat<T>::from_axis_angle(v, a), true);
                check("rotation(axis, angle)", na, ia, rotation(v, a), true);
                check("rotation_degrees(axis, angle)", na, ia, rotation_degrees(v, a), true);
                check("to_quat(axis_angle)", na, ia, to_quat(axis_angle<T>{v, a}), true);
                check("to_matrix(axis_angle)", na, ia, to_matrix(axis_angle<T>{v, a}), true);
                const bool valid =
                    !na && !ia && (gyro::detail::is_zero(a) || length_squared(v) > T(0));
                if (valid && std::fabs(a) < T(1e6)) {
                    check_unit("from_axis_angle", quat<T>::from_axis_angle(v, a), tol<T>(3));
                    check_rotation("rotation(axis, angle)", rotation(v, a), tol<T>(6));
                }
            }
            if (!n && !i && length(v) <= max_v<T>()) {
                check_unit("from_rotation_vector", quat<T>::from_rotation_vector(v), tol<T>(3));
                check_rotation("rotation(rotation_vector)", rotation(v), tol<T>(6));
            }
            if (!n && !i && length_squared(v) > T(0) && std::isfinite(length(v))) {
                check_unit("rotation_between", rotation_between(v, good), tol<T>(3));
                check_unit("normalize(vec3)", quat<T>::from_scalar_vector(0, normalize(v)),
                           tol<T>(2));
            }
        }
    }

    void quaternions() {
        const quat<T> good = normalize(Q<T>(-1, 2, 1, 3));
        for (const quat<T>& q : qs) {
            const bool n = nan_in(q), i = inf_in(q);
            check("norm", n, i, norm(q), false);
            check("normalize(quat)", n, i, normalize(q), true);
            check("try_normalize(quat)", n, i, try_normalize(q), false);
            check("inverse(quat)", n, i, inverse(q), false);
            check("conjugate", n, i, conjugate(q), false);
            check("quat * quat", n, i, q * good, false);
            check("dot(quat, quat)", n, i, dot(q, good), false);
            check("angle(quat)", n, i, angle(q), false);
            check("exp(quat)", n, i, exp(q), false);
            check("log(quat)", n, i, log(q), false);
            check("pow(quat, t)", n, i, pow(q, T(0.5)), false);
            check("pow(quat, 0)", n, i, pow(q, T(0)), false);
            check("to_rotation_vector(quat)", n, i, to_rotation_vector(q), true);
            check("to_matrix(quat)", n, i, to_matrix(q), false);
            check("rotate(q, vec3)", n, i, rotate(q, vec3<T>{1, 2, 3}), false);
            check("to_axis_angle(quat)", n, i, to_axis_angle(q), true);
            check("slerp(q, b)", n, i, slerp(q, good, T(0.3)), true);
            check("slerp(a, q)", n, i, slerp(good, q, T(0.7)), true);
            check("nlerp", n, i, nlerp(q, good, T(0.3)), true);
            check("slerp_fast", n, i, slerp_fast(good, q, T(0.6)), false);
            check("squad_tangent", n, i, squad_tangent(good, q, good), false);
            check("squad", n, i, squad(good, q, good, q, T(0.4)), false);
            check("angular_velocity_world", n, i, angular_velocity_world(good, q, T(0.1)), false);
            check("angular_velocity_body", n, i, angular_velocity_body(q, good, T(0.1)), false);
            check("twist_angle", n, i, twist_angle(q, vec3<T>{0, 0, 1}), false);
            check("swing_twist", n, i, swing_twist(q, vec3<T>{0, 1, 0}).twist, false);
            const quat<T> pair[2] = {q, good};
            check("mean", n, i, mean(pair, 2), false);
            for (const euler_convention c :
                 {euler_convention::intrinsic_zyx, euler_convention::extrinsic_zxz,
                  euler_convention::intrinsic_yxy}) {
                check("to_euler(quat)", n, i, to_euler(q, c), true);
                check("gimbal_lock_distance(quat)", n, i, gimbal_lock_distance(q, c), false);
                check("nearest_euler(quat)", n, i, nearest_euler(q, euler_angles<T>{}, c), true);
            }
            if (unit_ok(q)) {
                check("angle(quat, quat)", n, i, angle(q, good), false);
                check("same_rotation", n, i, same_rotation(q, good) ? T(0) : nan_v<T>(),
                      false); // false counts as the refusal
                check("rotate_towards", n, i, rotate_towards(good, q, T(0.1)), false);
            }
            if (batch_ok(q)) {
                vec3<T> in[5] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, 3}, {-1, 0, 2}}, out[5];
                rotate(q, in, out, 5);
                check("rotate(q, in, out, n)", n, i, out[3], false);
            }
            if (!n && !i && norm_squared(q) > T(0) && std::isfinite(norm(q))) {
                check_unit("normalize(quat)", normalize(q), tol<T>(2));
                check_rotation("to_matrix(normalize(q))", to_matrix(normalize(q)), tol<T>(6));
            }
        }
        for (const T t : s) { // hostile interpolation parameters
            const bool n = nan_in(t), i = inf_in(t);
            check("slerp(t)", n, i, slerp(good, quat<T>::identity(), t), true);
            check("slerp(complex, t)", n, i, slerp(complex<T>{0, 1}, complex<T>{1, 0}, t), true);
            check("nlerp(t)", n, i, nlerp(good, quat<T>::identity(), t), false);
            check("pow(q, t)", n, i, pow(good, t), true);
            check("rotate_towards(max_angle)", n, false, rotate_towards(good, Q<T>(0, 1, 0, 0), t),
                  false);
            check("angular_velocity_world(dt)", n, false,
                  angular_velocity_world(good, quat<T>::identity(), t), false);
            if (!asserts_on || n || (t >= T(0) && t <= T(1)))
                check("slerp_fast(t)", n, i, slerp_fast(good, quat<T>::identity(), t), false);
        }
    }

    void matrices() {
        for (const mat3<T>& m : ms) {
            const bool n = nan_in(m), i = inf_in(m);
            check("determinant", n, i, determinant(m), false);
            check("transpose", n, i, transpose(m), false);
            check("is_rotation", n, i, is_rotation(m) ? T(0) : nan_v<T>(), false);
            check("nearest_rotation", n, i, nearest_rotation(m), true);
            check("try_nearest_rotation", n, i, try_nearest_rotation(m), true);
            // vee reads only the off-diagonal pairs (the skew part): NaN on the diagonal is ignored.
            const vec3<T> off[2] = {{m(2, 1), m(0, 2), m(1, 0)}, {m(1, 2), m(2, 0), m(0, 1)}};
            check("vee", nan_in(off[0]) || nan_in(off[1]), false, vee(m), false);
            if (det_ok(m)) {
                check("to_quat(mat3)", n, i, to_quat(m), false);
                check("to_rotation_vector(mat3)", n, i, to_rotation_vector(m), false);
                check("to_axis_angle(mat3)", n, i, to_axis_angle(m), false);
                for (const euler_convention c : all_euler_conventions) {
                    check("to_euler(mat3)", n, i, to_euler(m, c), true);
                    check("gimbal_lock_distance(mat3)", n, i, gimbal_lock_distance(m, c), false);
                }
            }
            if (const auto r = try_nearest_rotation(m)) {
                check_rotation("nearest_rotation", *r, tol<T>(8));
                check_unit("to_quat(nearest_rotation)", to_quat(*r), tol<T>(2));
            }
            const mat2<T> m2 = mat2<T>::from_rows(m(0, 0), m(0, 1), m(1, 0), m(1, 1));
            check("to_complex", nan_in(m2), inf_in(m2), to_complex(m2), false);
            check("is_rotation(mat2)", nan_in(m2), inf_in(m2), is_rotation(m2) ? T(0) : nan_v<T>(),
                  false);
        }
    }

    void complexes() {
        for (const T re : s)
            for (const T im : s) {
                const complex<T> c{re, im};
                const bool n = nan_in(c), i = inf_in(c);
                check("abs(complex)", n, i, abs(c), false);
                check("arg", n, i, arg(c), false);
                check("normalize(complex)", n, i, normalize(c), true);
                check("inverse(complex)", n, i, inverse(c), false);
                check("complex / complex", n, i, complex<T>{1, 2} / c, false);
                check("complex / complex (numerator)", n, i, c / complex<T>{1, 2}, false);
                check("exp(complex)", n, i, exp(c), false);
                check("log(complex)", n, i, log(c), false);
                check("pow(complex, t)", n, i, pow(c, T(0.5)), false);
                check("rotate(complex, vec2)", n, i, rotate(c, vec2<T>{1, 2}), false);
                check("to_matrix(complex)", n, i, to_matrix(c), false);
                check("slerp(complex)", n, i, slerp(c, complex<T>{0, 1}, T(0.5)), false);
                check("slerp(complex) at t = 1", n, i, slerp(c, complex<T>{0, 1}, T(1)), false);
            }
    }

    void euler() {
        for (const euler_angles<T>& e : es) {
            const bool n = nan_in(e), i = inf_in(e);
            for (const euler_convention c : all_euler_conventions) {
                const quat<T> q = to_quat(e, c);
                check("to_quat(euler)", n, i, q, true);
                check("to_matrix(euler)", n, i, to_matrix(e, c), true);
                check("nearest_euler(e, previous)", n, i, nearest_euler(e, euler_angles<T>{}, c),
                      false);
                if (!n && !i) check_unit("to_quat(euler)", q, tol<T>(3));
            }
            check("nearest_euler(previous)", n, i,
                  nearest_euler(euler_angles<T>{T(1), T(0.5), T(-1)}, e,
                                euler_convention::intrinsic_xyz),
                  false);
        }
    }

    void run() {
        scalars();
        vectors();
        quaternions();
        matrices();
        complexes();
        euler();
    }
};

template <class T> class EdgeSweep : public ::testing::Test {};
using Scalars = gyro_test::scalar_types;
TYPED_TEST_SUITE(EdgeSweep, Scalars, );

TYPED_TEST(EdgeSweep, every_public_function_gives_nan_for_nan_and_no_plausible_value_for_garbage) {
    using T = TypeParam;
    recorder rec;
    sweep<T>(rec).run();
    rec.report(sizeof(T) == sizeof(float)    ? "float"
               : sizeof(T) == sizeof(double) ? "double"
                                             : "long double");
    for (const auto& [what, n] : rec.failures)
        ADD_FAILURE() << what << " (" << n << " inputs)";
    EXPECT_TRUE(rec.failures.empty());
}

} // namespace
