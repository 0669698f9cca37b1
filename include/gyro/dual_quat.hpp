// gyro/dual_quat.hpp — dual_quat<T>: unit dual quaternions r + εd as rigid motions, their screw
// parameters, screw interpolation and dual-quaternion linear blending (skinning).
//
// Conventions (docs/rigid.md states them in full):
// - The motion "rotate by the unit quaternion r, then translate by t" is the dual quaternion
//   (r, d) with d = ½·(0, t)·r — the convention of Kavan et al. and of GLM's gtx/dual_quaternion
//   (glm::dualquat(q, t)). Unit: ‖r‖ = 1 and r·d = 0 (the 4-D dot product).
// - `a * b` applies b first, then a (the dual-quaternion product (r_a r_b, r_a d_b + d_a r_b)), as
//   for rigid<T>, quaternions and matrices.
// - (r, d) and (−r, −d) are the same motion. from_rigid keeps the sign of the rigid motion's
//   quaternion, to_rigid keeps the sign of r: the round trip loses nothing. blend() and sclerp()
//   bring the terms into one hemisphere themselves.
//
// Includes: rigid.hpp (and through it quat.hpp, mat4.hpp, interpolate.hpp), <cstddef>.
#pragma once

#include "rigid.hpp"

#include <cstddef>

namespace gyro {

template <class T> struct dual_quat {
    /// The rotation part r (a unit quaternion for a motion).
    quat<T> real{};
    /// The dual part d = ½·(0, t)·r.
    quat<T> dual = quat<T>::from_wxyz(T(0), T(0), T(0), T(0));

    /// The identity motion (1, 0) (also what dual_quat<T>{} gives).
    [[nodiscard]] GYRO_HD static constexpr dual_quat identity() noexcept { return dual_quat{}; }
    /// r + εd from its two parts, as given (nothing is normalized).
    [[nodiscard]] GYRO_HD static constexpr dual_quat from_real_dual(quat<T> r, quat<T> d) noexcept {
        dual_quat q;
        q.real = r;
        q.dual = d;
        return q;
    }
};

/// The parameters of a screw motion: rotation by `angle` radians about the line through `point`
/// with direction `axis` (right-hand rule), together with the translation `pitch` along `axis`.
/// `pitch` is the distance travelled along the axis (Kavan's d), not a distance per radian: it is
/// finite for a pure translation (angle 0), whose classical pitch pitch/angle is infinite.
template <class T> struct screw {
    vec3<T> axis{T(1), T(0), T(0)}; ///< unit direction of the screw axis
    T angle{0};                     ///< rotation about the axis, radians
    T pitch{0};                     ///< translation along the axis
    vec3<T> point{};                ///< a point on the axis (to_screw: the one nearest the origin)
};

// ---- algebra ---------------------------------------------------------------------------------
template <class T>
[[nodiscard]] GYRO_HD constexpr dual_quat<T> operator+(const dual_quat<T>& a,
                                                       const dual_quat<T>& b) noexcept {
    return dual_quat<T>::from_real_dual(a.real + b.real, a.dual + b.dual);
}
template <class T>
[[nodiscard]] GYRO_HD constexpr dual_quat<T> operator-(const dual_quat<T>& a) noexcept {
    return dual_quat<T>::from_real_dual(-a.real, -a.dual);
}
template <class T>
[[nodiscard]] GYRO_HD constexpr dual_quat<T> operator*(detail::id_t<T> s,
                                                       const dual_quat<T>& a) noexcept {
    return dual_quat<T>::from_real_dual(s * a.real, s * a.dual);
}
/// The dual-quaternion product (r_a r_b, r_a d_b + d_a r_b): as motions, b first, then a.
template <class T>
[[nodiscard]] GYRO_HD constexpr dual_quat<T> operator*(const dual_quat<T>& a,
                                                       const dual_quat<T>& b) noexcept {
    return dual_quat<T>::from_real_dual(a.real * b.real, a.real * b.dual + a.dual * b.real);
}
template <class T>
GYRO_HD constexpr dual_quat<T>& operator*=(dual_quat<T>& a, const dual_quat<T>& b) noexcept {
    return a = a * b;
}
/// Exact componentwise equality of both parts ((r, d) and (−r, −d) differ here).
template <class T>
[[nodiscard]] GYRO_HD constexpr bool operator==(const dual_quat<T>& a,
                                                const dual_quat<T>& b) noexcept {
    return a.real == b.real && a.dual == b.dual;
}
template <class T>
[[nodiscard]] GYRO_HD constexpr bool operator!=(const dual_quat<T>& a,
                                                const dual_quat<T>& b) noexcept {
    return !(a == b);
}

/// The inverse of a unit dual quaternion, (r̄, d̄): q·inverse(q) is the identity up to rounding.
/// Precondition: unit (‖r‖ = 1, r·d = 0; GLM's inverse adds −2(r·d)·r̄ to the dual part, which is
/// zero then).
template <class T>
[[nodiscard]] GYRO_HD constexpr dual_quat<T> inverse(const dual_quat<T>& q) noexcept {
    return dual_quat<T>::from_real_dual(conjugate(q.real), conjugate(q.dual));
}

/// The unit dual quaternion nearest in the sense of Kavan et al.: r/‖r‖ and d/‖r‖ with its
/// component along r removed, d' = d/‖r‖ − ((r/‖r‖)·(d/‖r‖))·r/‖r‖ — unit real part, dual part
/// orthogonal to it (|r'·d'| within a few ε of ‖d'‖). A zero or non-finite real part gives NaN in
/// every component. GLM's normalize divides by ‖r‖ only (no orthogonalization).
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH dual_quat<T> normalize(const dual_quat<T>& q) noexcept {
    const T n = norm(q.real);
    if (!(n > T(0) && n <= detail::max_v<T>)) {
        const T nan = detail::quiet_nan<T>();
        const quat<T> qn = quat<T>::from_wxyz(nan, nan, nan, nan);
        return dual_quat<T>::from_real_dual(qn, qn);
    }
    const quat<T> r = q.real / n, d = q.dual / n;
    return dual_quat<T>::from_real_dual(r, d - dot(r, d) * r);
}

// ---- conversions -----------------------------------------------------------------------------
/// The dual quaternion of a rigid motion: (q, ½·(0, t)·q), with the sign of q as given. Exact
/// up to the rounding of the product (each dual component within 2ε of ‖t‖/2).
template <class T>
[[nodiscard]] GYRO_HD constexpr dual_quat<T> from_rigid(const rigid<T>& r) noexcept {
    const quat<T> t = quat<T>::from_scalar_vector(T(0), r.translation);
    return dual_quat<T>::from_real_dual(r.rotation, (t * r.rotation) * (T(1) / T(2)));
}
/// The rigid motion of a unit dual quaternion: rotation r (sign kept), translation the vector part
/// of 2·d·r̄. Precondition: unit (normalize() first otherwise).
template <class T>
[[nodiscard]] GYRO_HD constexpr rigid<T> to_rigid(const dual_quat<T>& q) noexcept {
    rigid<T> r;
    r.rotation = q.real;
    r.translation = T(2) * (q.dual * conjugate(q.real)).vec();
    return r;
}
/// R·p + t for the unit dual quaternion q (as to_rigid(q), then transform_point).
template <class T>
[[nodiscard]] GYRO_HD constexpr vec3<T> transform_point(const dual_quat<T>& q, vec3<T> p) noexcept {
    return transform_point(to_rigid(q), p);
}

/// Screw linear interpolation of unit dual quaternions, a·(a⁻¹b)^t: the constant-twist path of
/// sclerp(to_rigid(a), to_rigid(b), t) (rigid.hpp), shortest way round (b ≡ −b). t = 0 gives a and
/// t = 1 gives b exactly; in between the result has a's hemisphere. Same accuracy as rigid's.
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH dual_quat<T>
sclerp(const dual_quat<T>& a, const dual_quat<T>& b, detail::id_t<T> t) noexcept {
    if (detail::exact_eq(t, T(0))) return a;
    if (detail::exact_eq(t, T(1))) return b;
    return from_rigid(sclerp(to_rigid(a), to_rigid(b), t));
}

/// The screw parameters of a unit dual quaternion. The rotation is taken canonical (w ≥ 0), so
/// angle ∈ [0, π] and (r, d), (−r, −d) give the same screw; a half turn has the canonical axis
/// (first non-zero component positive). pitch = axis·t (may be negative); point is the point of
/// the axis nearest the origin, ½(t⊥ + cot(angle/2)·axis × t⊥) with t⊥ = t − pitch·axis.
/// Angle 0 (no rotation, exactly): a pure translation — axis t/‖t‖, pitch ‖t‖, point 0; for the
/// identity, axis +x, pitch 0. As the angle tends to 0 with t⊥ ≠ 0 the axis moves away (‖point‖
/// grows like ‖t⊥‖/angle), as it must. NaN in, NaN out.
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH screw<T> to_screw(const dual_quat<T>& q) noexcept {
    const rigid<T> r = to_rigid(q);
    const quat<T> c = detail::canonical(r.rotation);
    const vec3<T> v = c.vec();
    const T s = length(v);
    const vec3<T> t = r.translation;
    screw<T> out;
    if (detail::exact_eq(s, T(0))) {
        const T len = length(t);
        out.angle = T(0) * (c.w + len); // NaN if w or t is NaN
        if (len > T(0)) {
            out.axis = t / len;
            out.pitch = len;
        } else {
            out.pitch = len; // 0, or NaN
        }
        return out;
    }
    const vec3<T> u = v / s + vec3<T>{}; // + 0: a half turn's zero components come out +0
    const T half = detail::atan2(s, c.w);
    out.axis = u;
    out.angle = T(2) * half;
    out.pitch = dot(u, t);
    const vec3<T> tp = t - out.pitch * u;
    out.point = (T(1) / T(2)) * (tp + (detail::cos(half) / detail::sin(half)) * cross(u, tp));
    return out;
}

/// The unit dual quaternion of a screw: rotation from_axis_angle(axis, angle) (the axis is
/// normalized), translation pitch·axis + (I − R)·point. Angle 0 is the pure translation
/// pitch·axis (the point plays no part). NaN in, NaN out (a zero axis with a non-zero angle too).
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH dual_quat<T> from_screw(const screw<T>& s) noexcept {
    const quat<T> q = quat<T>::from_axis_angle(s.axis, s.angle);
    const vec3<T> u = normalize(s.axis);
    const vec3<T> t = s.pitch * u + (s.point - rotate(q, s.point));
    return from_rigid(rigid<T>::from_rotation_translation(q, t));
}

/// Dual-quaternion linear blending (DLB, Kavan, Collins, Žára and O'Sullivan 2008): the unit dual
/// quaternion normalize(Σᵢ wᵢ·sᵢ·qᵢ), where sᵢ = −1 when qᵢ's real part lies in the other hemisphere
/// from q₀'s (r₀·rᵢ < 0), else +1 — so q and −q blend to the same motion. The blend of one pose is
/// that pose (up to normalize()'s rounding). normalize() also removes the dual part's component
/// along the real part, which the weighted sum has in general: that component moves no point
/// (it only enters the scalar part of d·r̄), so the motion is Kavan's and GLM's
/// normalize(lerp(a, b, t)) — only the representation is made unit. Weights need not sum to 1 (only their ratios matter),
/// but must not cancel: a blend whose real part is zero (n = 0, all weights 0) gives NaN.
/// Unit qᵢ; n entries of dqs and weights are read.
template <class T>
[[nodiscard]] GYRO_HD GYRO_CONSTEXPR_MATH dual_quat<T>
blend(const dual_quat<T>* dqs, const T* weights, std::size_t n) noexcept {
    dual_quat<T> sum = dual_quat<T>::from_real_dual(quat<T>::from_wxyz(T(0), T(0), T(0), T(0)),
                                                    quat<T>::from_wxyz(T(0), T(0), T(0), T(0)));
    for (std::size_t i = 0; i < n; ++i) {
        const T w = dot(dqs[0].real, dqs[i].real) < T(0) ? -weights[i] : weights[i];
        sum = sum + w * dqs[i];
    }
    return normalize(sum);
}

} // namespace gyro
