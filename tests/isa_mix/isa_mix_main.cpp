// tests/isa_mix: translation units built with different instruction sets, linked into one program,
// each run their own batch code (gyro/batch.hpp puts it in an ISA-named inline namespace, see
// gyro/detail/batch_isa.hpp). Exit 0: pass; 1: fail; 77: skipped (nothing but one namespace ran).
#include "isa_mix.hpp"

#include <cstdio>
#include <cstring>
#include <vector>

namespace {

struct unit {
    const char* name;
    isa_mix::report (*report)();
    unsigned (*needs)();
};

bool cpu_has(unsigned needs) {
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
    if ((needs & isa_mix::needs_avx2) && !__builtin_cpu_supports("avx2")) return false;
    if ((needs & isa_mix::needs_fma) && !__builtin_cpu_supports("fma")) return false;
    if ((needs & isa_mix::needs_avx512f) && !__builtin_cpu_supports("avx512f")) return false;
#endif
    (void)needs;
    return true;
}

bool same(const char* a, const char* b) { return std::strcmp(a, b) == 0; }

} // namespace

int main() {
    std::vector<unit> units = {{"default", &isa_mix::report_default, &isa_mix::needs_default},
                               {"scalar", &isa_mix::report_scalar, &isa_mix::needs_scalar}};
#if defined(ISA_MIX_HAVE_AVX2_FMA)
    units.push_back({"avx2_fma", &isa_mix::report_avx2_fma, &isa_mix::needs_avx2_fma});
#endif
#if defined(ISA_MIX_HAVE_NATIVE)
    units.push_back({"native", &isa_mix::report_native, &isa_mix::needs_native});
#endif
    int failures = 0;
    std::vector<isa_mix::report> ran;
    for (const unit& u : units) {
        if (!cpu_has(u.needs())) {
            std::printf("SKIP unit %s: this CPU lacks its instruction set\n", u.name);
            continue;
        }
        const isa_mix::report r = u.report();
        std::printf("unit %-8s namespace gyro::%-20s batch_isa() = %-7s (expected %s), worst "
                    "error %.2f eps, skinning %.2f eps from the scalar loops\n",
                    r.unit, r.ns, r.isa, r.expected, r.worst_eps, r.skin_eps);
        if (!same(r.isa, r.expected)) {
            std::printf("FAIL unit %s runs the %s path, its flags select %s\n", r.unit, r.isa,
                        r.expected);
            ++failures;
        }
        if (!(r.worst_eps <= 3.0)) { // the batch functions' bound (3ε of ‖v‖)
            std::printf("FAIL unit %s: error %.2f eps > 3 eps\n", r.unit, r.worst_eps);
            ++failures;
        }
        if (!(r.skin_eps <= 32.0)) { // twice the skinning bounds: both within 16ε of the exact
            std::printf("FAIL unit %s: skinning %.2f eps from the scalar loops > 32 eps\n", r.unit,
                        r.skin_eps);
            ++failures;
        }
        ran.push_back(r);
    }
    std::size_t namespaces = 0;
    for (std::size_t i = 0; i < ran.size(); ++i) {
        bool first = true;
        for (std::size_t j = 0; j < ran.size(); ++j) {
            if (j < i && same(ran[i].ns, ran[j].ns)) first = false;
            if (j <= i) continue;
            // units whose flags select different paths must not share the batch code's names
            if (same(ran[i].expected, ran[j].expected)) continue;
            if (same(ran[i].ns, ran[j].ns)) {
                std::printf("FAIL units %s and %s got the same namespace %s\n", ran[i].unit,
                            ran[j].unit, ran[i].ns);
                ++failures;
            }
            if (ran[i].rotate == ran[j].rotate || ran[i].batch_isa == ran[j].batch_isa ||
                ran[i].skin_linear == ran[j].skin_linear) {
                std::printf("FAIL units %s and %s share the batch code (one address)\n",
                            ran[i].unit, ran[j].unit);
                ++failures;
            }
        }
        if (first) ++namespaces;
    }
    if (failures != 0) return 1;
    if (namespaces < 2) {
        std::printf("SKIP: fewer than two instruction sets could run here\n");
        return 77;
    }
    std::printf("PASS: %zu units, %zu namespaces, each ran its own batch code\n", ran.size(),
                namespaces);
    return 0;
}
