# gyro's libFuzzer targets (Clang only; preset `fuzz`, option GYRO_BUILD_FUZZERS):
#
#   fuzz_conversions   quaternion ↔ matrix, rotation vector, axis-angle, Euler (24), nearest_rotation
#   fuzz_euler         Euler angles in all 24 conventions, gimbal lock, nearest_euler
#   fuzz_interpolate   slerp (quaternion, complex), nlerp, slerp_fast, rotate_towards, rotation_between
#   fuzz_parse         io.hpp's parse<X>() on arbitrary text, and the text round trip
#
# Each is built with -fsanitize=fuzzer,address,undefined and registered as a CTest test (label
# `fuzz`) that runs it for GYRO_FUZZ_SECONDS seconds, starting from the committed seeds in
# tests/fuzz/corpus/<target>/ (read only) and writing what it finds to <build>/fuzz-corpus/<target>/.
# A failed invariant aborts; libFuzzer then writes the input to <build>/fuzz-artifacts/ and the test
# fails. Reproduce with `<build>/tests/fuzz/fuzz_<target> <artifact>`; new seeds come from
# tests/fuzz/make_corpus.py.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(STATUS "gyro: fuzzers need Clang (libFuzzer); skipped with ${CMAKE_CXX_COMPILER_ID}")
    return()
endif()

set(GYRO_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under CTest (label fuzz)")

set(_gyro_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                     -fno-omit-frame-pointer)
set(_gyro_fuzz_artifacts "${CMAKE_BINARY_DIR}/fuzz-artifacts/")
file(MAKE_DIRECTORY "${_gyro_fuzz_artifacts}")

add_custom_target(gyro_fuzzers)
foreach(target conversions euler interpolate parse)
    set(exe fuzz_${target})
    add_executable(${exe} "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp")
    target_link_libraries(${exe} PRIVATE gyro::gyro gyro_dev_flags)
    target_compile_options(${exe} PRIVATE ${_gyro_fuzz_flags})
    target_link_options(${exe} PRIVATE ${_gyro_fuzz_flags})
    add_dependencies(gyro_fuzzers ${exe})

    set(corpus "${CMAKE_BINARY_DIR}/fuzz-corpus/${target}")
    file(MAKE_DIRECTORY "${corpus}")
    add_test(NAME fuzz.${target}
             COMMAND ${exe} -max_total_time=${GYRO_FUZZ_SECONDS} -print_final_stats=1
                     -artifact_prefix=${_gyro_fuzz_artifacts}${target}- -timeout=10 -rss_limit_mb=2048
                     "${corpus}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
    set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz
                         TIMEOUT 300 ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()

# The NaN/Inf sweep (tests/gyro_edge_test.cpp) again under Clang's UndefinedBehaviorSanitizer,
# which, unlike GCC's, also checks float→int conversions: part of the fuzz label.
if(TARGET gyro_edge_test)
    add_dependencies(gyro_fuzzers gyro_edge_test)
    add_test(NAME fuzz.sweep_under_clang_sanitizers COMMAND gyro_edge_test --gtest_brief=1)
    set_tests_properties(fuzz.sweep_under_clang_sanitizers PROPERTIES LABELS fuzz TIMEOUT 300)
endif()
