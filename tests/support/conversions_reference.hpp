// tests/support/conversions_reference.hpp — reference values and sample matrices for the tests of
// rotation_matrix.hpp and axis_angle.hpp (the conversion graph), on top of reference.hpp.
//
// - ref_axis_angle_matrix / ref_rotation_vector_matrix: Rodrigues and exp([v]×) in the reference
//   precision (through the exact quaternion polynomial).
// - ref_nearest_rotation: the polar factor of any matrix with det > 0 by *scaled* Newton iteration,
//   run to convergence in the reference precision (reference.hpp's polar_factor is unscaled and
//   meant for nearly orthogonal input only).
// - ref_log: the canonical rotation vector of the polar factor (so a binary matrix that is a rotation
//   only to within ε has a well-defined exact logarithm), ref_quat_of_matrix likewise.
// - vec_ulp_error: ‖computed − r‖ / ulp_T(‖r‖), the "ulp relative" error of docs/targets.md for vectors.
// - random_rotation_matrices (to_matrix of random unit quaternions, rounded to T: the binary matrix
//   is the input), perturbed(m, δ): m·(I + δN) with N standard normal, general_matrix(κ): R·H with
//   H symmetric positive definite of condition number κ.
//
// all_nan and the other comparisons: support/compare.hpp.
//
// Includes: support/compare.hpp, support/reference.hpp, support/samples.hpp, gyro/rotation_matrix.hpp.
#pragma once

#include "support/compare.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"

#include <gyro/rotation_matrix.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace gyro_test {

// ---- reference conversions ---------------------------------------------------------------------
/// The rotation matrix by `angle` about axis/‖axis‖, in R.
template <class R> rmat3<R> ref_axis_angle_matrix(rvec3<R> axis, R angle) {
    const R n = norm(axis);
    const R s = rm::sin(angle / 2) / n;
    return to_matrix(rquat<R>{rm::cos(angle / 2), s * axis.x, s * axis.y, s * axis.z});
}
/// exp([v]×) in R.
template <class R> rmat3<R> ref_rotation_vector_matrix(rvec3<R> v) {
    return to_matrix(from_rotation_vector(v));
}
/// The skew part (m − mᵀ)/2 as a vector: (m21 − m12, m02 − m20, m10 − m01)/2 = sin θ · axis.
template <class R> rvec3<R> skew_vee(const rmat3<R>& a) {
    const auto& m = a.m;
    return {(m[2][1] - m[1][2]) / 2, (m[0][2] - m[2][0]) / 2, (m[1][0] - m[0][1]) / 2};
}

template <class R> R frobenius(const rmat3<R>& a) {
    R c[9];
    for (int i = 0; i < 9; ++i)
        c[i] = a.m[i / 3][i % 3];
    return norm_of(c, 9);
}

/// The polar factor of a matrix with det > 0, by Newton's iteration with Frobenius scaling while
/// far from convergence: converges for every non-singular input. `ok` is false for det ≤ 0.
template <class R> rmat3<R> ref_nearest_rotation(rmat3<R> x, bool* ok = nullptr) {
    if (ok) *ok = determinant(x) > 0;
    // Nearly orthogonal input (the common case in the tests) needs neither the normalization nor
    // the scaled steps; skipping them makes the reference several times cheaper.
    bool scaled = !(orthonormality_defect(x) < R(1e-3));
    if (scaled) {
        const R scale = frobenius(x);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                x.m[i][j] /= scale;
    }
    // Quadratic convergence: once a step is below √ε_R, one more step reaches ε_R.
    const R root_eps = rm::pow(R(2), -R(ref_digits<R>() - 1) / 2);
    bool last = false;
    for (int it = 0; it < 100; ++it) {
        const auto& m = x.m;
        rmat3<R> cof = cofactor(x); // reference.hpp
        const R det = m[0][0] * cof.m[0][0] + m[0][1] * cof.m[0][1] + m[0][2] * cof.m[0][2];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                cof.m[i][j] /= det;
        const R g = scaled ? rm::sqrt(rm::sqrt(frobenius(cof) / frobenius(x))) : R(1);
        rmat3<R> next;
        R step = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                next.m[i][j] = (g * m[i][j] + cof.m[i][j] / g) / 2;
                step = rm::max_of(step, rm::abs(next.m[i][j] - m[i][j]));
            }
        x = next;
        if (last) break;
        if (step < R(1e-3)) scaled = false;
        if (!scaled && step < root_eps) last = true;
    }
    return x;
}

/// ‖m − U‖_F for the polar factor U of m (given, or computed): how far m is from the rotation
/// nearest to it.
template <class R> R ref_distance_to_rotation(const rmat3<R>& m, const rmat3<R>& u) {
    R c[9];
    for (int i = 0; i < 9; ++i)
        c[i] = m.m[i / 3][i % 3] - u.m[i / 3][i % 3];
    return norm_of(c, 9);
}
template <class R> R ref_distance_to_rotation(const rmat3<R>& m) {
    return ref_distance_to_rotation(m, ref_nearest_rotation(m));
}
/// The canonical quaternion of the polar factor of m.
template <class R> rquat<R> ref_quat_of_matrix(const rmat3<R>& m) {
    return shepperd(ref_nearest_rotation(m));
}
/// The canonical rotation vector (matrix logarithm) of the polar factor of m.
template <class R> rvec3<R> ref_log(const rmat3<R>& m) {
    return to_rotation_vector(ref_quat_of_matrix(m));
}
/// The rotation angle between two rotation matrices (given as exactly orthogonal reference
/// matrices, or as the polar factors of nearly orthogonal ones).
template <class R> R ref_matrix_distance(const rmat3<R>& a, const rmat3<R>& b) {
    return rotation_distance(ref_quat_of_matrix(a), ref_quat_of_matrix(b));
}

// ---- error measures ----------------------------------------------------------------------------
/// ‖computed − r‖ / ulp_T(‖r‖): the normwise error of a vector in ulps of its length (0 when equal,
/// ∞ when exactly one side has a NaN).
template <class T, class R> double vec_ulp_error(gyro::vec3<T> computed, rvec3<R> r) {
    const rvec3<R> c = promote(computed);
    const bool cn = rm::is_nan(c.x) || rm::is_nan(c.y) || rm::is_nan(c.z);
    const bool rn = rm::is_nan(r.x) || rm::is_nan(r.y) || rm::is_nan(r.z);
    if (cn || rn) return cn && rn ? 0.0 : std::numeric_limits<double>::infinity();
    const R d = norm(c - r);
    if (d == 0) return 0.0;
    return static_cast<double>(d / ulp_of<T>(norm(r)));
}
/// The largest |entry error| of the skew part relative to ‖skew part‖, in ulps: the relative
/// accuracy of the sin θ·axis information of a rotation matrix (what the logarithm reads).
template <class T, class R> double skew_ulp_error(const gyro::mat3<T>& a, const rmat3<R>& r) {
    const rvec3<R> s = skew_vee(r);
    const R n = norm(s);
    if (n == 0) return static_cast<double>(norm(skew_vee(promote(a))) / ulp_of<T>(R(1)));
    return static_cast<double>(norm(skew_vee(promote(a)) - s) / ulp_of<T>(n));
}

// ---- sample matrices ---------------------------------------------------------------------------
template <class T> gyro::mat3<T> mat_from_ld(const long double (&a)[3][3]) {
    return gyro::mat3<T>::from_rows(
        static_cast<T>(a[0][0]), static_cast<T>(a[0][1]), static_cast<T>(a[0][2]),
        static_cast<T>(a[1][0]), static_cast<T>(a[1][1]), static_cast<T>(a[1][2]),
        static_cast<T>(a[2][0]), static_cast<T>(a[2][1]), static_cast<T>(a[2][2]));
}
/// The exact rotation matrix of a long double unit quaternion, rounded once to T.
template <class T>
gyro::mat3<T> matrix_of(long double w, long double x, long double y, long double z) {
    const long double n = std::sqrt(w * w + x * x + y * y + z * z);
    w /= n, x /= n, y /= n, z /= n;
    const long double a[3][3] = {
        {w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
        {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
        {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
    return mat_from_ld<T>(a);
}
/// n rotation matrices: the exact matrices of uniform random unit quaternions, rounded to T.
template <class T>
std::vector<gyro::mat3<T>> random_rotation_matrices(std::size_t n,
                                                    std::uint64_t seed = default_seed) {
    const auto qs = random_unit_quats<long double>(n, seed);
    std::vector<gyro::mat3<T>> out;
    out.reserve(n);
    for (const auto& q : qs)
        out.push_back(matrix_of<T>(q.w, q.x, q.y, q.z));
    return out;
}
/// The rotation matrices of the edge-case quaternions of samples.hpp (computed in long double,
/// rounded once to T), plus exact half-turn matrices with entries 0, ±1.
template <class T> std::vector<gyro::mat3<T>> edge_rotation_matrices() {
    std::vector<gyro::mat3<T>> out;
    for (const auto& q : edge_unit_quats<long double>())
        out.push_back(matrix_of<T>(q.w, q.x, q.y, q.z));
    const long double half_turns[][3][3] = {
        {{1, 0, 0}, {0, -1, 0}, {0, 0, -1}},  {{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}},
        {{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}},  {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {-1, 0, 0}, {0, 0, -1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{-1, 0, 0}, {0, 0, -1}, {0, -1, 0}}};
    for (const auto& a : half_turns)
        out.push_back(mat_from_ld<T>(a));
    return out;
}
/// m·(I + δ·N), N with standard normal entries: a rotation that drifted by about δ.
template <class T> gyro::mat3<T> perturbed(const gyro::mat3<T>& m, long double delta, sampler& s) {
    long double a[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            long double sum = 0;
            for (int k = 0; k < 3; ++k)
                sum += static_cast<long double>(m(i, k)) *
                       ((k == j ? 1.0L : 0.0L) + delta * s.normal());
            a[i][j] = sum;
        }
    return mat_from_ld<T>(a);
}
/// R·H: R a random rotation, H = Q·diag(σ)·Qᵀ with Q a random rotation and σ = (1, κ, κ^u), u
/// uniform in [0, 1]: det > 0, condition number κ, polar factor R. Computed in long double.
template <class T> gyro::mat3<T> general_matrix(long double kappa, sampler& s) {
    const auto rq = random_unit_quats<long double>(1, s.bits())[0];
    const auto hq = random_unit_quats<long double>(1, s.bits())[0];
    const gyro::mat3<long double> r = matrix_of<long double>(rq.w, rq.x, rq.y, rq.z);
    const gyro::mat3<long double> q = matrix_of<long double>(hq.w, hq.x, hq.y, hq.z);
    gyro::mat3<long double> d;
    d(1, 1) = kappa;
    d(2, 2) = std::pow(kappa, s.uniform01());
    const gyro::mat3<long double> a = r * (q * d * transpose(q));
    long double out[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out[i][j] = a(i, j);
    return mat_from_ld<T>(out);
}

/// cos and sin of d degrees in the reference precision R: d reduced mod 360 exactly (fmod), then to
/// [−45°, 45°] by exact quarter turns, so a multiple of 90° gives exactly 0 and ±1 (π/180 rounded
/// in R would leave cos(90°) ≈ 1e-20 instead of 0, which is infinitely many ulp from gyro's exact 0).
template <class R> rcomplex<R> ref_cis_degrees_of(long double d) {
    const long double r = std::fmod(d, 360.0L);
    const long double n = std::nearbyint(r / 90.0L);
    const R x = static_cast<R>(r - 90.0L * n) * rm::pi<R>() / 180; // r − 90n exact (Sterbenz)
    R c = rm::cos(x), s = rm::sin(x);
    for (int k = 0; k < ((static_cast<int>(n) % 4) + 4) % 4; ++k) {
        const R t = c;
        c = -s;
        s = t;
    }
    return {c, s};
}

} // namespace gyro_test
