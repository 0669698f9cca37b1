// gyro/mat4.hpp — vec4<T> and mat4<T>: the 4-vector and the 4×4 matrix of homogeneous
// coordinates, for handing rigid motions to shaders and to other libraries.
//
// Same conventions as mat.hpp: storage is column-major (element (r, c) at data()[c * 4 + r], the
// layout of GLM, Eigen's default and OpenGL/Vulkan uniforms), elements are read as m(row, col),
// matrices are built by name (`from_rows`, `from_columns`), the default constructor gives the
// identity, `M * v` multiplies a column vector and `A * B` applies B first, then A.
// A point p is the column (p, 1), a direction v the column (v, 0). There are no projections,
// inverses of general matrices or look-at helpers here: that is a graphics library's job (GLM's);
// the rigid motions of rigid.hpp convert to and from mat4 exactly where that is possible.
//
// Includes: vec.hpp.
#pragma once

#include "vec.hpp"

namespace gyro {

template <class T> struct vec4 {
    T x{0}, y{0}, z{0}, w{0};

    constexpr vec4() noexcept = default; // the zero vector
    GYRO_HD constexpr vec4(T x_, T y_, T z_, T w_) noexcept : x(x_), y(y_), z(z_), w(w_) {}
    /// (v, w): a point with w = 1, a direction with w = 0.
    GYRO_HD constexpr vec4(vec3<T> v, T w_) noexcept : x(v.x), y(v.y), z(v.z), w(w_) {}

    [[nodiscard]] GYRO_HD constexpr T& operator[](int i) noexcept {
        return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
    }
    [[nodiscard]] GYRO_HD constexpr const T& operator[](int i) const noexcept {
        return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
    }
    /// (x, y, z): the first three components (no division by w).
    [[nodiscard]] GYRO_HD constexpr vec3<T> xyz() const noexcept { return {x, y, z}; }
    /// The same value in another scalar type, each component converted with static_cast<U> (one
    /// rounding when U is narrower; exact when wider). gyro's only widen/narrow conversion.
    template <class U> [[nodiscard]] GYRO_HD constexpr vec4<U> cast() const noexcept {
        return {static_cast<U>(x), static_cast<U>(y), static_cast<U>(z), static_cast<U>(w)};
    }
};

template <class T>
[[nodiscard]] GYRO_HD constexpr vec4<T> operator+(vec4<T> a, vec4<T> b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec4<T> operator-(vec4<T> a, vec4<T> b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w};
}
template <class T> [[nodiscard]] GYRO_HD constexpr vec4<T> operator-(vec4<T> a) noexcept {
    return {-a.x, -a.y, -a.z, -a.w};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec4<T> operator*(detail::id_t<T> s, vec4<T> a) noexcept {
    return {s * a.x, s * a.y, s * a.z, s * a.w};
}
template <class T>
[[nodiscard]] GYRO_HD constexpr vec4<T> operator*(vec4<T> a, detail::id_t<T> s) noexcept {
    return {a.x * s, a.y * s, a.z * s, a.w * s};
}
/// Exact componentwise equality (NaN ≠ NaN, +0 == −0).
template <class T> [[nodiscard]] GYRO_HD constexpr bool operator==(vec4<T> a, vec4<T> b) noexcept {
    return detail::exact_eq(a.x, b.x) && detail::exact_eq(a.y, b.y) && detail::exact_eq(a.z, b.z) &&
           detail::exact_eq(a.w, b.w);
}
template <class T> [[nodiscard]] GYRO_HD constexpr bool operator!=(vec4<T> a, vec4<T> b) noexcept {
    return !(a == b);
}
/// (a.x·b.x + a.y·b.y) + (a.z·b.z + a.w·b.w).
template <class T> [[nodiscard]] GYRO_HD constexpr T dot(vec4<T> a, vec4<T> b) noexcept {
    return (a.x * b.x + a.y * b.y) + (a.z * b.z + a.w * b.w);
}

template <class T> struct mat4 {
    /// Column-major elements: e[c * 4 + r] is row r, column c.
    T e[16]{T(1), T(0), T(0), T(0), T(0), T(1), T(0), T(0),
            T(0), T(0), T(1), T(0), T(0), T(0), T(0), T(1)};

    constexpr mat4() noexcept = default; // the identity

    [[nodiscard]] GYRO_HD static constexpr mat4 identity() noexcept { return mat4{}; }
    [[nodiscard]] GYRO_HD static constexpr mat4 zero() noexcept {
        mat4 m;
        for (int i = 0; i < 16; ++i)
            m.e[i] = T(0);
        return m;
    }
    /// The matrix whose rows are (m00 m01 m02 m03), …, (m30 m31 m32 m33), written as it is read.
    [[nodiscard]] GYRO_HD static constexpr mat4 from_rows(T m00, T m01, T m02, T m03, //
                                                          T m10, T m11, T m12, T m13, //
                                                          T m20, T m21, T m22, T m23, //
                                                          T m30, T m31, T m32, T m33) noexcept {
        return from_rows(vec4<T>{m00, m01, m02, m03}, vec4<T>{m10, m11, m12, m13},
                         vec4<T>{m20, m21, m22, m23}, vec4<T>{m30, m31, m32, m33});
    }
    [[nodiscard]] GYRO_HD static constexpr mat4 from_rows(vec4<T> r0, vec4<T> r1, vec4<T> r2,
                                                          vec4<T> r3) noexcept {
        mat4 m;
        const vec4<T> rows[4] = {r0, r1, r2, r3};
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                m.e[c * 4 + r] = rows[r][c];
        return m;
    }
    [[nodiscard]] GYRO_HD static constexpr mat4 from_columns(vec4<T> c0, vec4<T> c1, vec4<T> c2,
                                                             vec4<T> c3) noexcept {
        mat4 m;
        const vec4<T> cols[4] = {c0, c1, c2, c3};
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                m.e[c * 4 + r] = cols[c][r];
        return m;
    }

    [[nodiscard]] GYRO_HD constexpr T& operator()(int r, int c) noexcept { return e[c * 4 + r]; }
    [[nodiscard]] GYRO_HD constexpr const T& operator()(int r, int c) const noexcept {
        return e[c * 4 + r];
    }
    [[nodiscard]] GYRO_HD constexpr vec4<T> column(int c) const noexcept {
        return {e[c * 4], e[c * 4 + 1], e[c * 4 + 2], e[c * 4 + 3]};
    }
    [[nodiscard]] GYRO_HD constexpr vec4<T> row(int r) const noexcept {
        return {e[r], e[4 + r], e[8 + r], e[12 + r]};
    }
    /// The 16 elements column by column, ready for a GPU upload (glUniformMatrix4fv with
    /// transpose = GL_FALSE, a std140 mat4).
    [[nodiscard]] GYRO_HD constexpr T* data() noexcept { return e; }
    [[nodiscard]] GYRO_HD constexpr const T* data() const noexcept { return e; }
    /// The same value in another scalar type, each component converted with static_cast<U> (one
    /// rounding when U is narrower; exact when wider). gyro's only widen/narrow conversion.
    template <class U> [[nodiscard]] GYRO_HD constexpr mat4<U> cast() const noexcept {
        mat4<U> r;
        for (int i = 0; i < 16; ++i)
            r.e[i] = static_cast<U>(e[i]);
        return r;
    }
};

/// Exact elementwise equality (NaN ≠ NaN, +0 == −0).
template <class T>
[[nodiscard]] GYRO_HD constexpr bool operator==(const mat4<T>& a, const mat4<T>& b) noexcept {
    for (int i = 0; i < 16; ++i)
        if (!detail::exact_eq(a.e[i], b.e[i])) return false;
    return true;
}
template <class T>
[[nodiscard]] GYRO_HD constexpr bool operator!=(const mat4<T>& a, const mat4<T>& b) noexcept {
    return !(a == b);
}

/// M·v for a column vector v, summed as (c0·x + c1·y) + (c2·z + c3·w) over the columns cᵢ — the
/// order of GLM's mat4 * vec4, so the two agree bit for bit where the compiler fuses nothing.
/// 16 multiplications, 12 additions.
template <class T>
[[nodiscard]] GYRO_HD constexpr vec4<T> operator*(const mat4<T>& m, vec4<T> v) noexcept {
    const T* e = m.e;
    return {(e[0] * v.x + e[4] * v.y) + (e[8] * v.z + e[12] * v.w),
            (e[1] * v.x + e[5] * v.y) + (e[9] * v.z + e[13] * v.w),
            (e[2] * v.x + e[6] * v.y) + (e[10] * v.z + e[14] * v.w),
            (e[3] * v.x + e[7] * v.y) + (e[11] * v.z + e[15] * v.w)};
}
/// A·B: applies B first, then A (column j of the product is A times column j of B, summed as in
/// M·v; GLM sums the four terms left to right, so the two differ by a rounding at most per entry).
template <class T>
[[nodiscard]] GYRO_HD GYRO_FORCEINLINE constexpr mat4<T> operator*(const mat4<T>& a,
                                                                   const mat4<T>& b) noexcept {
    return mat4<T>::from_columns(a * b.column(0), a * b.column(1), a * b.column(2),
                                 a * b.column(3));
}
template <class T> GYRO_HD constexpr mat4<T>& operator*=(mat4<T>& a, const mat4<T>& b) noexcept {
    return a = a * b;
}
template <class T> [[nodiscard]] GYRO_HD constexpr mat4<T> transpose(const mat4<T>& m) noexcept {
    return mat4<T>::from_rows(m.column(0), m.column(1), m.column(2), m.column(3));
}

} // namespace gyro
