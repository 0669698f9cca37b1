// gyro/skin.hpp — skinning of many vertices at once: linear blend skinning (LBS) with joint
// matrices and dual-quaternion skinning (DQS, Kavan et al. 2008) with unit dual quaternions.
//
// Layout (that of glTF's JOINTS_0/WEIGHTS_0 and of most engines): every vertex has exactly four
// influences, `joints4[4 v + k]` (any unsigned or signed integer type: uint8_t, uint16_t, …) and
// `weights4[4 v + k]`, k = 0…3. Weights are used as given (normally they sum to 1; LBS scales the
// result by their sum, DQS normalizes it away). Every index must be < joint_count, also where its
// weight is 0 (checked by GYRO_ASSERT in debug builds). Output arrays may not alias the inputs.
// Normals are optional: pass nullptr for both normal arrays to skip them.
//
// Paths: like batch.hpp, float and double take hand-written SIMD kernels on x86 (SSE2, AVX2 with
// FMA, AVX-512F, chosen at compile time from the target macros; GYRO_BATCH_SCALAR forces the scalar
// loops, GYRO_BATCH_NO_AVX512 caps at AVX2; batch_isa() in batch.hpp names the instruction set);
// long double, other scalars and other targets (NEON included) take the scalar loops, which stay
// callable as detail::skin_linear_scalar / detail::skin_dual_quat_scalar (also in device code: the
// public functions are host only). How the kernels work: detail/skin_x86.hpp. LBS blends each
// vertex's four matrices column by column in SIMD registers (with AVX-512 and float one register
// per matrix); DQS transposes blocks of vertices into lanes and does the rest lane-wise. The SIMD
// and scalar paths agree within the stated bounds, not bit for bit (fused multiply-adds and the
// order of the sums differ); every vertex gets the same arithmetic whatever its position in the
// array (tails run the same kernel on padded copies), any vertex_count works and nothing past the
// arrays is read or written. skin_linear may copy the joint matrices to a buffer of at most 16 KiB
// on the stack first (aligned, and packed to the rows it needs), when there are at least four
// vertices per joint. Like batch.hpp, the public functions live in the inline namespace of
// detail/batch_isa.hpp, so units built with different instruction sets can be linked together.
//
// Includes: mat4.hpp, dual_quat.hpp (and through it rigid.hpp, quat.hpp), <cstddef>, <type_traits>,
// detail/batch_isa.hpp, and on x86 detail/skin_x86.hpp (intrinsics headers).
#pragma once

#include "detail/batch_isa.hpp"
#include "dual_quat.hpp"
#include "mat4.hpp"

#include <cstddef>
#include <type_traits>

#if !defined(GYRO_BATCH_SCALAR)
#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__) || defined(_M_IX86)
#include "detail/skin_x86.hpp"
#endif
#endif

namespace gyro {

namespace detail {
template <class Index>
GYRO_HD constexpr bool valid_joints(const Index* j, std::size_t joint_count) noexcept {
    for (int k = 0; k < 4; ++k) {
        if constexpr (std::is_signed_v<Index>) {
            if (j[k] < Index(0)) return false;
        }
        if (!(static_cast<std::size_t>(j[k]) < joint_count)) return false;
    }
    return true;
}
} // namespace detail

namespace detail {
// 1/‖v‖ · v for the normals (no rescaling: normals of moderate length); zero or NaN give NaN.
template <class T> GYRO_HD GYRO_CONSTEXPR_MATH vec3<T> unit_normal(vec3<T> v) noexcept {
    return v * (T(1) / sqrt(dot(v, v)));
}
} // namespace detail

namespace detail {
/// The scalar loop of skin_linear (the reference its SIMD paths are tested against; also the
/// path of long double and other scalars). Callable in device code.
template <class T, class Index>
GYRO_HD GYRO_CONSTEXPR_MATH void
skin_linear_scalar(const mat4<T>* joint_matrices, std::size_t joint_count, const Index* joints4,
                   const T* weights4, std::size_t vertex_count, const vec3<T>* positions,
                   vec3<T>* out_positions, const vec3<T>* normals = nullptr,
                   vec3<T>* out_normals = nullptr) noexcept {
    const bool with_normals = normals != nullptr && out_normals != nullptr;
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const Index* j = joints4 + 4 * v;
        const T* w = weights4 + 4 * v;
        GYRO_ASSERT(detail::valid_joints(j, joint_count), "skin_linear: joint index out of range");
        static_cast<void>(joint_count);
        const T* m0 = joint_matrices[static_cast<std::size_t>(j[0])].e;
        const T* m1 = joint_matrices[static_cast<std::size_t>(j[1])].e;
        const T* m2 = joint_matrices[static_cast<std::size_t>(j[2])].e;
        const T* m3 = joint_matrices[static_cast<std::size_t>(j[3])].e;
        const T w0 = w[0], w1 = w[1], w2 = w[2], w3 = w[3];
        // All 16 entries, four columns of four (the rows the result does not need included):
        // four-wide column sums vectorize better than 12 entries in 3-wide columns
        // (docs/performance.md; bench/skin_bench.cpp).
        T a[16];
        for (int i = 0; i < 16; ++i)
            a[i] = (w0 * m0[i] + w1 * m1[i]) + (w2 * m2[i] + w3 * m3[i]);
        const vec3<T> c0{a[0], a[1], a[2]}, c1{a[4], a[5], a[6]}, c2{a[8], a[9], a[10]};
        const vec3<T> t{a[12], a[13], a[14]};
        const vec3<T> p = positions[v];
        out_positions[v] = (c0 * p.x + c1 * p.y) + (c2 * p.z + t);
        if (with_normals) {
            const vec3<T> n = normals[v];
            out_normals[v] = detail::unit_normal((cross(c1, c2) * n.x + cross(c2, c0) * n.y) +
                                                 cross(c0, c1) * n.z);
        }
    }
}
} // namespace detail

// The public functions: in the instruction set's inline namespace (see detail/batch_isa.hpp).
inline namespace GYRO_BATCH_ISA_NS {

/// Linear blend skinning: for every vertex v, the blended matrix A = Σₖ wₖ·M[jₖ] (upper 3×4; the
/// joint matrices' bottom rows are ignored — affine joints assumed), then
///   out_positions[v] = A·(p, 1),   out_normals[v] = cof(A)·n / ‖cof(A)·n‖,
/// where cof(A) = (c₁ × c₂, c₂ × c₀, c₀ × c₁) of A's 3×3 columns cᵢ is its inverse transpose
/// times det A — the right normal transform also for the scaled and sheared matrices a blend of
/// rotations gives. Where a blend turns the surface inside out (det A < 0, possible when joints
/// are far apart) it is −A⁻ᵀn: the normal that the transformed triangles' winding gives (the cross
/// product of transformed edges). A blend that collapses (det A = 0) gives NaN normals. The normal
/// is divided by its length without rescaling (joint matrices of moderate scale, not near the
/// overflow threshold). Error per position within a few ε of Σₖ |wₖ|·(‖M[jₖ]‖·‖p‖ + ‖t[jₖ]‖) (the
/// tests assert 8ε against the long double/__float128 reference). Joint matrices typically come
/// from to_matrix4(world_pose * inverse_bind_pose).
/// Host code (not GYRO_HD): in device code call detail::skin_linear_scalar.
template <class T, class Index>
inline void skin_linear(const mat4<T>* joint_matrices, std::size_t joint_count,
                        const Index* joints4, const T* weights4, std::size_t vertex_count,
                        const vec3<T>* positions, vec3<T>* out_positions,
                        const vec3<T>* normals = nullptr, vec3<T>* out_normals = nullptr) noexcept {
#if defined(GYRO_SKIN_HAVE_SIMD)
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        const bool with_normals = normals != nullptr && out_normals != nullptr;
        for (std::size_t v = 0; v < vertex_count; ++v)
            GYRO_ASSERT(detail::valid_joints(joints4 + 4 * v, joint_count),
                        "skin_linear: joint index out of range");
        detail::simd::skin_linear(joint_matrices, joint_count, joints4, weights4, vertex_count,
                                  positions, out_positions, with_normals ? normals : nullptr,
                                  with_normals ? out_normals : nullptr);
        return;
    }
#endif
    detail::skin_linear_scalar(joint_matrices, joint_count, joints4, weights4, vertex_count,
                               positions, out_positions, normals, out_normals);
}
} // namespace GYRO_BATCH_ISA_NS

namespace detail {
/// The scalar loop of skin_dual_quat (the reference of its SIMD paths; long double and other
/// scalars). Callable in device code.
template <class T, class Index>
GYRO_HD GYRO_CONSTEXPR_MATH void
skin_dual_quat_scalar(const dual_quat<T>* joint_dqs, std::size_t joint_count, const Index* joints4,
                      const T* weights4, std::size_t vertex_count, const vec3<T>* positions,
                      vec3<T>* out_positions, const vec3<T>* normals = nullptr,
                      vec3<T>* out_normals = nullptr) noexcept {
    const bool with_normals = normals != nullptr && out_normals != nullptr;
    for (std::size_t v = 0; v < vertex_count; ++v) {
        const Index* j = joints4 + 4 * v;
        const T* w = weights4 + 4 * v;
        GYRO_ASSERT(detail::valid_joints(j, joint_count),
                    "skin_dual_quat: joint index out of range");
        static_cast<void>(joint_count);
        const dual_quat<T>& d0 = joint_dqs[static_cast<std::size_t>(j[0])];
        quat<T> r = w[0] * d0.real, d = w[0] * d0.dual;
        for (int k = 1; k < 4; ++k) {
            const dual_quat<T>& dk = joint_dqs[static_cast<std::size_t>(j[k])];
            const T wk = dot(d0.real, dk.real) < T(0) ? -w[k] : w[k];
            r += wk * dk.real;
            d += wk * dk.dual;
        }
        const T inv = T(1) / dot(r, r); // 1/‖r‖²: ∞ for a vanishing blend, then NaN below
        const mat3<T> m = to_matrix(r); // ‖r‖²·R
        const vec3<T> t = T(2) * (d * conjugate(r)).vec();
        out_positions[v] = inv * (m * positions[v] + t);
        if (with_normals) out_normals[v] = inv * (m * normals[v]);
    }
}
} // namespace detail

inline namespace GYRO_BATCH_ISA_NS {

/// Dual-quaternion skinning: for every vertex, the DLB blend of its four joints' unit dual
/// quaternions — b = Σₖ ±wₖ·qₖ, each term in the hemisphere of the vertex's first influence — and
/// the rigid motion of b/‖b.real‖: out_positions[v] = R·p + t and out_normals[v] = R·n, the same
/// motion as transform_point(blend(...), p). Evaluated without a square root: R·p + t =
/// (M(r)·p + 2·vec(d·r̄))/‖r‖², M(r) = to_matrix(r) = ‖r‖²·R. Unlike LBS the blended transform is
/// always rigid: no volume loss, no "candy-wrapper" collapse under twist, unit normals. Error per
/// position within a few ε of ‖p‖ + max ‖tₖ‖ (the tests assert 16ε against the reference). A
/// vertex whose blended real part vanishes (weights that cancel, or all zero) gives NaN. Joint
/// dual quaternions typically come from from_rigid(world_pose * inverse_bind_pose).
/// Host code (not GYRO_HD): in device code call detail::skin_dual_quat_scalar.
template <class T, class Index>
inline void skin_dual_quat(const dual_quat<T>* joint_dqs, std::size_t joint_count,
                           const Index* joints4, const T* weights4, std::size_t vertex_count,
                           const vec3<T>* positions, vec3<T>* out_positions,
                           const vec3<T>* normals = nullptr,
                           vec3<T>* out_normals = nullptr) noexcept {
#if defined(GYRO_SKIN_HAVE_SIMD)
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        const bool with_normals = normals != nullptr && out_normals != nullptr;
        for (std::size_t v = 0; v < vertex_count; ++v)
            GYRO_ASSERT(detail::valid_joints(joints4 + 4 * v, joint_count),
                        "skin_dual_quat: joint index out of range");
        detail::simd::skin_dual_quat(joint_dqs, joints4, weights4, vertex_count, positions,
                                     out_positions, with_normals ? normals : nullptr,
                                     with_normals ? out_normals : nullptr);
        return;
    }
#endif
    detail::skin_dual_quat_scalar(joint_dqs, joint_count, joints4, weights4, vertex_count,
                                  positions, out_positions, normals, out_normals);
}

} // namespace GYRO_BATCH_ISA_NS
} // namespace gyro
