// gyro/rigid.hpp — rigid<T>: a rigid motion (proper rigid transformation, an element of SE(3)) as a
// unit quaternion and a translation; composition, inverse, the action on points and vectors, the
// 4×4 homogeneous matrix both ways, and interpolation (slerp + lerp, and the screw motion sclerp).
//
// Conventions (docs/rigid.md states them in full):
// - rigid<T>{rotation, translation} maps a point p to R·p + t: rotate first, then translate.
//   A pose "body in world" maps body coordinates to world coordinates.
// - `a * b` applies b first, then a, as for quaternions and matrices:
//   transform_point(a * b, p) == transform_point(a, transform_point(b, p)) and
//   to_matrix4(a * b) == to_matrix4(a) * to_matrix4(b).
// - The rotation is a unit quaternion; q and −q give the same motion. Conversions *to* a rigid
//   motion (to_rigid) return the canonical quaternion (w ≥ 0); the algebra never flips signs.
// - The matrix is the column-major 4×4 [R t; 0 0 0 1] acting on the column (p, 1).
//
// Includes: quat.hpp, rotation_matrix.hpp (is_rotation), mat4.hpp, interpolate.hpp, <optional>.
#pragma once

#include "interpolate.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "rotation_matrix.hpp"

#include <optional>

namespace gyro {

template <class T> struct rigid {
    /// The rotation, applied first. A unit quaternion (the functions below assume it).
    quat<T> rotation{};
    /// The translation, applied after the rotation.
    vec3<T> translation{};

    /// The identity motion: rotation identity, translation 0 (also what rigid<T>{} gives).
    [[nodiscard]] GYRO_HD static constexpr rigid identity() noexcept { return rigid{}; }
    /// The motion p ↦ R(unit_rotation)·p + translation. Precondition: ‖unit_rotation‖ = 1
    /// (checked loosely by GYRO_ASSERT: |‖q‖² − 1| ≤ 1/64); nothing is normalized.
    [[nodiscard]] GYRO_HD static constexpr rigid
    from_rotation_translation(quat<T> unit_rotation, vec3<T> translation_) noexcept {
        GYRO_ASSERT(detail::loosely_unit(unit_rotation),
                    "rigid::from_rotation_translation needs a unit quaternion");
        rigid r;
        r.rotation = unit_rotation;
        r.translation = translation_;
        return r;
    }
};

/// Exact componentwise equality of both members (q and −q differ here: use same_rigid()).
template <class T>
[[nodiscard]] GYRO_HD constexpr bool operator==(const rigid<T>& a, const rigid<T>& b) noexcept {
    return a.rotation == b.rotation && a.translation == b.translation;
}
template <class T>
[[nodiscard]] GYRO_HD constexpr bool operator!=(const rigid<T>& a, const rigid<T>& b) noexcept {
    return !(a == b);
}

/// R·p + t: the image of the point p. Error ≤ 2ε·‖p‖ + ½ulp(‖R·p + t‖) per component (rotate()'s bound
/// plus one addition).
template <class T>
[[nodiscard]] GYRO_HD constexpr vec3<T> transform_point(const rigid<T>& r, vec3<T> p) noexcept {
    return rotate(r.rotation, p) + r.translation;
}
/// R·v: the image of a direction (a difference of points), which no translation moves.
template <class T>
[[nodiscard]] GYRO_HD constexpr vec3<T> transform_vector(const rigid<T>& r, vec3<T> v) noexcept {
    return rotate(r.rotation, v);
}

/// The composition: b first, then a — (q_a·q_b, t_a + R_a·t_b). Associative up to rounding
/// (the tests bound |((a·b)·c) − (a·(b·c))| by a few ε of the operands' scale).
template <class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE constexpr rigid<T> operator*(const rigid<T>& a,
                                                                    const rigid<T>& b) noexcept {
    rigid<T> r;
    r.rotation = a.rotation * b.rotation;
    r.translation = transform_point(a, b.translation);
    return r;
}
template <class T> GYRO_HD constexpr rigid<T>& operator*=(rigid<T>& a, const rigid<T>& b) noexcept {
    return a = a * b;
}

/// The inverse motion (q̄, −R̄·t): r * inverse(r) and inverse(r) * r are the identity up to rounding
/// (rotation exactly q·q̄, translation within a few ε of ‖t‖). Unit rotation assumed.
template <class T> [[nodiscard]] GYRO_HD constexpr rigid<T> inverse(const rigid<T>& r) noexcept {
    rigid<T> i;
    i.rotation = conjugate(r.rotation);
    i.translation = -rotate(i.rotation, r.translation);
    return i;
}

/// The homogeneous 4×4 matrix [R t; 0 0 0 1] (column-major; R = to_matrix(rotation), entries
/// within 2ε; the translation column and the bottom row (0, 0, 0, 1) exact).
template <class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE constexpr mat4<T> to_matrix4(const rigid<T>& r) noexcept {
    const mat3<T> m = to_matrix(r.rotation);
    return mat4<T>::from_columns(vec4<T>{m.column(0), T(0)}, vec4<T>{m.column(1), T(0)},
                                 vec4<T>{m.column(2), T(0)}, vec4<T>{r.translation, T(1)});
}

namespace detail {
template <class T> GYRO_HD constexpr mat3<T> upper_left(const mat4<T>& m) noexcept {
    return mat3<T>::from_columns(m.column(0).xyz(), m.column(1).xyz(), m.column(2).xyz());
}
// |x| ≤ tolerance, false for NaN.
template <class T> GYRO_HD constexpr bool within(T x, T tolerance) noexcept {
    return x <= tolerance && -x <= tolerance;
}
template <class T>
GYRO_HD constexpr bool affine_bottom_row(const mat4<T>& m, T tolerance) noexcept {
    return within(m(3, 0), tolerance) && within(m(3, 1), tolerance) && within(m(3, 2), tolerance) &&
           within(m(3, 3) - T(1), tolerance);
}
template <class T> GYRO_HD constexpr rigid<T> nan_rigid() noexcept {
    const T nan = quiet_nan<T>();
    rigid<T> r;
    r.rotation = quat<T>::from_wxyz(nan, nan, nan, nan);
    r.translation = vec3<T>{nan, nan, nan};
    return r;
}
} // namespace detail

/// The rigid motion of a 4×4 matrix [R t; 0 0 0 1]: rotation to_quat(R) (canonical, w ≥ 0; within
/// 3ε/4ε as to_quat()), translation the last column exactly. Precondition: m is such a matrix.
/// The bottom row is checked: unless it is (0, 0, 0, 1) to within 64ε per entry, the matrix is
/// projective (not a motion) and the result is NaN in every component. The upper-left block is not
/// checked beyond to_quat()'s debug assertion (det > 0): a scaled or sheared block gives to_quat()'s
/// normalized Shepperd estimate, not a nearest motion — use try_to_rigid() to reject such input.
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH rigid<T> to_rigid(const mat4<T>& m) noexcept {
    if (!detail::affine_bottom_row(m, T(64) * epsilon<T>())) return detail::nan_rigid<T>();
    rigid<T> r;
    r.rotation = to_quat(detail::upper_left(m));
    r.translation = m.column(3).xyz();
    return r;
}

/// to_rigid(m) when m is a rigid-motion matrix to within `tolerance`, else std::nullopt: every
/// entry finite, the bottom row (0, 0, 0, 1) within `tolerance` per entry, and the upper-left block
/// a rotation by is_rotation(R, tolerance) (every entry of RᵀR − I within `tolerance`, det R > 0).
/// The default 64ε accepts every matrix gyro builds (to_matrix4: ≤ 6ε) and products of many of
/// them; it rejects scale, shear, reflections and projections.
template <class T>
[[nodiscard]] GYRO_CONSTEXPR_MATH std::optional<rigid<T>>
try_to_rigid(const mat4<T>& m, detail::id_t<T> tolerance = T(64) * epsilon<T>()) noexcept {
    for (int i = 0; i < 16; ++i)
        if (!(detail::abs(m.e[i]) <= detail::max_v<T>)) return std::nullopt;
    if (!detail::affine_bottom_row(m, tolerance)) return std::nullopt;
    const mat3<T> r3 = detail::upper_left(m);
    if (!is_rotation(r3, tolerance)) return std::nullopt;
    rigid<T> r;
    r.rotation = to_quat(r3);
    r.translation = m.column(3).xyz();
    return r;
}

/// True when a and b are the same motion within `tolerance`: the rotations within `tolerance`
/// radians (same_rotation(): q ≡ −q) and ‖t_a − t_b‖ ≤ tolerance·max(1, ‖t_a‖, ‖t_b‖) (relative
/// to the translations' size, absolute below 1). Unit rotations. False for NaN.
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH bool
same_rigid(const rigid<T>& a, const rigid<T>& b,
           detail::id_t<T> tolerance = T(64) * epsilon<T>()) noexcept {
    const T la = length(a.translation), lb = length(b.translation);
    const T scale = la > lb ? (la > T(1) ? la : T(1)) : (lb > T(1) ? lb : T(1));
    return same_rotation(a.rotation, b.rotation, tolerance) &&
           length(a.translation - b.translation) <= tolerance * scale;
}

/// The motion a fraction t from a to b with the rotation and the translation interpolated apart:
/// rotation slerp(a.rotation, b.rotation, t) (shortest arc, constant angular speed), translation
/// (1 − t)·t_a + t·t_b (constant speed in a straight line) — what glTF animation players do. The
/// path of a point is not a screw: use sclerp() for that. t = 0 gives a exactly; t = 1 gives
/// b's translation exactly and slerp's ±b rotation (the same motion). Unit rotations; t outside
/// [0, 1] extrapolates both parts. Accuracy: that of slerp (|‖q‖ − 1| ≤ 2ε, angle within 3ε) and of
/// the lerp (½ulp per operation).
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH rigid<T> interpolate(const rigid<T>& a, const rigid<T>& b,
                                                               detail::id_t<T> t) noexcept {
    rigid<T> r;
    r.rotation = slerp(a.rotation, b.rotation, t);
    r.translation = (T(1) - t) * a.translation + t * b.translation;
    return r;
}

namespace detail {
// ½·(m·sin φ − sin(mφ))/sin³φ for the half angle φ ∈ [0, π/2] of a screw: the coefficient of the
// along-axis part in sclerp. Below φ = ½ from the series ½·Σₙ≥₁ (−1)ⁿ(m − m²ⁿ⁺¹)φ²ⁿ⁻²/(2n+1)! over
// sinc³φ (the closed form cancels there); (m³ − m)/12 at φ = 0.
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH T screw_axial_coefficient(T m, T phi) noexcept {
    if (phi < T(0.5)) {
        const T p2 = phi * phi, m2 = m * m;
        T mpow = m * m2, fact = T(6), ppow = T(1), sum = T(0);
        for (int n = 1; n < 40; ++n) {
            const T term = (n % 2 == 1 ? (mpow - m) : (m - mpow)) * ppow / fact;
            const T next = sum + term;
            if (exact_eq(next, sum) && n > 1) break;
            sum = next;
            mpow = mpow * m2;
            ppow = ppow * p2;
            fact = fact * T(2 * n + 2) * T(2 * n + 3);
        }
        const T s = sinc(phi);
        return sum / (T(2) * s * s * s);
    }
    const T s = sin(phi);
    return (m * s - sin(m * phi)) / (T(2) * s * s * s);
}
} // namespace detail

/// Screw linear interpolation: the motion a fraction t along the screw from a to b —
/// a · exp(t · log(a⁻¹·b)) in SE(3), a constant twist (constant angular and linear velocity in a's
/// body frame): every point moves along a helix about one fixed axis. The relative rotation takes
/// the shortest arc (q ≡ −q give the same path), as slerp does.
///   - t = 0 gives a and t = 1 gives b exactly (both members, bit for bit).
///   - Equal rotations (screw angle 0) give the straight line t_a + t·(t_b − t_a) up to rounding;
///     a relative half turn takes the sign of the relative quaternion's vector part as rounded
///     (both ways round are shortest).
///   - t outside [0, 1] continues along the same screw.
///   - Accuracy (unit rotations, t in [0, 1]): the rotation within a few ε of the reference screw,
///     the translation within a few ε of max(1, ‖t_a‖, ‖t_b‖) (the tests assert 8ε for both).
/// Algorithm: relative rotation q = q̄_a·q_b with w ≥ 0, half angle φ = atan2(‖v‖, w), relative
/// translation d = R̄_a(t_b − t_a); with k(x) = sin(xφ)/sin φ (in sinc form, exact at φ = 0) the
/// screw's translation at t is k(t)cos((1−t)φ)·d − k(t)k(1−t)·(v × d) + C(v·d)·v, where
/// C = ½(m sin φ − sin mφ)/sin³φ, m = 2t − 1 (a series below φ = ½). Rotation q_a·(cos tφ, k(t)·v).
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH rigid<T> sclerp(const rigid<T>& a, const rigid<T>& b,
                                                          detail::id_t<T> t) noexcept {
    if (detail::exact_eq(t, T(0))) return a;
    if (detail::exact_eq(t, T(1))) return b;
    quat<T> q = conjugate(a.rotation) * b.rotation;
    if (q.w < T(0)) q = -q;
    const vec3<T> d = rotate(conjugate(a.rotation), b.translation - a.translation);
    const vec3<T> v = q.vec();
    const T phi = detail::atan2(length(v), q.w);
    const T sp = detail::sinc(phi);
    const T kt = t * detail::sinc(t * phi) / sp;
    const T u = T(1) - t;
    const T ku = u * detail::sinc(u * phi) / sp;
    const T c = detail::screw_axial_coefficient(T(2) * t - T(1), phi);
    const vec3<T> dt =
        (kt * detail::cos(u * phi)) * d - (kt * ku) * cross(v, d) + (c * dot(v, d)) * v;
    rigid<T> r;
    r.rotation = a.rotation * quat<T>::from_scalar_vector(detail::cos(t * phi), kt * v);
    r.translation = a.translation + rotate(a.rotation, dt);
    return r;
}

} // namespace gyro
