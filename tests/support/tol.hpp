// tests/support/tol.hpp — tol<T>(k) = k·ε_T, the one way a gyro test writes a tolerance (never a
// bare 1e-3). On its own, so that the edge-case tests, which need no reference precision, have it
// without tolerance.hpp's reference.
//
// Includes: <gyro/scalar.hpp>.
#pragma once

#include <gyro/scalar.hpp>

namespace gyro_test {

/// k machine epsilons of T.
template <class T> constexpr T tol(double k) noexcept {
    return static_cast<T>(k) * gyro::epsilon<T>();
}

} // namespace gyro_test
