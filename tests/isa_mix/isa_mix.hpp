// tests/isa_mix: one program linking several translation units that include gyro/batch.hpp with
// different instruction-set flags (isa_mix_unit.cpp compiled once per flag set, see CMakeLists.txt).
// Each unit reports what its own calls to the batch functions did.
#pragma once

#include <gyro/mat4.hpp>
#include <gyro/quat.hpp>

#include <cstddef>
#include <cstdint>

namespace isa_mix {

using rotate_fn = void (*)(gyro::quat<float>, const gyro::vec3<float>*, gyro::vec3<float>*,
                           std::size_t) noexcept;
using isa_fn = const char* (*)() noexcept;
using skin_fn = void (*)(const gyro::mat4<float>*, std::size_t, const std::uint16_t*, const float*,
                         std::size_t, const gyro::vec3<float>*, gyro::vec3<float>*,
                         const gyro::vec3<float>*, gyro::vec3<float>*) noexcept;

struct report {
    const char* unit;     // which flag set: "default", "scalar", "avx2_fma", "native"
    const char* ns;       // the inline namespace batch.hpp used in that unit (GYRO_BATCH_ISA_NS)
    const char* isa;      // gyro::batch_isa() called in that unit
    const char* expected; // the path the unit's own target macros select
    rotate_fn rotate;     // &gyro::rotate<float> (one quaternion, AoS) taken in that unit
    isa_fn batch_isa;     // &gyro::batch_isa taken in that unit
    double worst_eps;     // worst error of the unit's batch results, in float ε of ‖v‖
    skin_fn skin_linear;  // &gyro::skin_linear<float, std::uint16_t> taken in that unit
    double skin_eps;      // worst distance of the unit's skin_linear / skin_dual_quat positions
        // and normals from the scalar loops', in float ε of ‖p‖ + max ‖t‖
};

/// Bits: what the unit's code needs from the CPU (1 AVX2, 2 FMA, 4 AVX-512F). Trivial functions,
/// safe to call on any x86 CPU before that unit's real code runs.
enum : unsigned { needs_avx2 = 1, needs_fma = 2, needs_avx512f = 4 };

} // namespace isa_mix

#define ISA_MIX_DECLARE(name)                                                                      \
    namespace isa_mix {                                                                            \
    report report_##name();                                                                        \
    unsigned needs_##name();                                                                       \
    }
ISA_MIX_DECLARE(default)
ISA_MIX_DECLARE(scalar)
ISA_MIX_DECLARE(avx2_fma)
ISA_MIX_DECLARE(native)
