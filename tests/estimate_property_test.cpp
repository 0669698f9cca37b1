// Property tests of gyro/estimate.hpp (label `property`): align on property_cases(20000) random
// vector sets per scalar type — random rotations (half turns and angles next to π included), 2 to
// 50 vectors of lengths 0.1 … 10, weights 0.5 … 2, noise-free and with noise 1e-3 — against the
// exact minimizer in long double / __float128, the error per condition number of the set.
#include <gyro/estimate.hpp>

#include "support/estimate_reference.hpp"
#include "support/property.hpp"
#include "support/reference.hpp"
#include "support/samples.hpp"
#include "support/scalar_types.hpp"
#include "support/tolerance.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>

namespace {

using namespace gyro_test;

template <class T> class EstimateProperty : public ::testing::Test {};
using scalar_types = gyro_test::scalar_types;
TYPED_TEST_SUITE(EstimateProperty, scalar_types, );

TYPED_TEST(EstimateProperty, align_matches_the_exact_minimizer_to_a_few_eps_times_the_condition) {
    using T = TypeParam;
    if constexpr (have_reference<T>) {
        auto st = make_stats<T>("align property, error/condition (vs exact minimizer)");
        const auto qs = test_rotations<T>(property_cases(20000));
        for (std::size_t k = 0; k < qs.size(); ++k) {
            const std::size_t n = 2 + k % 49;
            const vector_set<T> s = make_set(qs[k], n, k % 2 ? 1e-3L : 0.0L, 7000 + k);
            const auto a = gyro::align(s.from.data(), s.to.data(), s.weights.data(), n);
            const auto ref =
                polish_top_eigenvector(reference_k(s.from, s.to, &s.weights), promote(a.rotation));
            const double cond = static_cast<double>(condition(s.from, s.to, &s.weights));
            st.add(in_eps<T>(rotation_distance(a.rotation, ref)) / cond, [&] {
                return describe(qs[k]) + " n=" + std::to_string(n) +
                       " cond=" + std::to_string(cond);
            });
        }
        expect_within(st, targets<T>::single ? 1 : 4);
    }
}

} // namespace
