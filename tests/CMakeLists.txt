# gyro's tests. Add a file and it is picked up at the next build (globs use CONFIGURE_DEPENDS):
#
#   tests/<name>_test.cpp                executable <name>_test             LABELS unit
#   tests/<name>_property_test.cpp       executable <name>_property_test    LABELS property
#   tests/glm/<name>_test.cpp            executable glm_<name>_test         LABELS unit
#   tests/glm/<name>_property_test.cpp   executable glm_<name>_property_test LABELS property
#       GoogleTest; link gtest_main (define your own main() only if you need one). Each test case is
#       its own CTest test, named "<executable>.<Suite>.<Case>" (discovered when ctest runs), so
#       `ctest -R '^glm_'` runs the GLM cross-checks and `ctest -L unit` skips the long property runs.
#   tests/static/<name>_static_test.cpp  executable <name>_static_test      LABELS static
#       static_assert-only checks; the build is the test. Do not define main(): it is generated.
#   tests/support/*.hpp                  header-only helpers: #include "support/reference.hpp"
#   tests/package/                       install + consumer tests           LABELS package
#
# Every test target gets: gyro::gyro, gyro_dev_flags (warnings as errors, sanitizers), glm::glm,
# the include directory tests/, GLM_ENABLE_EXPERIMENTAL, and GYRO_TEST_HAVE_FLOAT128=0|1 (1: __float128,
# <quadmath.h> and libquadmath are available and linked). The build also compiles every public header
# on its own (target gyro_header_check), so a header that misses an include fails the build.
include(GoogleTest)
include(gyroFloat128)

set(GYRO_UNIT_TEST_TIMEOUT 300 CACHE STRING "CTest timeout (s) of one unit test case")
set(GYRO_PROPERTY_TEST_TIMEOUT 1800 CACHE STRING "CTest timeout (s) of one property test case")

add_library(gyro_test_common INTERFACE)
target_link_libraries(gyro_test_common INTERFACE gyro::gyro gyro_dev_flags glm::glm)
target_include_directories(gyro_test_common INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(gyro_test_common INTERFACE GLM_ENABLE_EXPERIMENTAL)
gyro_detect_float128(gyro_test_common)

# long double in the typed suites (support/scalar_types.hpp). The optimized gates turn it off: x87
# long double arithmetic is the same at every -O level and -march, so its cases there repeat the
# Debug gates' results.
option(GYRO_TEST_LONG_DOUBLE "Run the typed test suites for long double too" ON)
if(GYRO_TEST_LONG_DOUBLE)
    target_compile_definitions(gyro_test_common INTERFACE GYRO_TEST_LONG_DOUBLE=1)
else()
    target_compile_definitions(gyro_test_common INTERFACE GYRO_TEST_LONG_DOUBLE=0)
endif()

# Debug builds compile the unit tests at the Debug flags (-O0: half the compile time of -O1, and
# the sanitizers see every load) but the property suites, which run 10^5..10^6 cases each, at
# GYRO_PROPERTY_DEBUG_FLAGS, so the README's test command does not spend its time there.
set(GYRO_PROPERTY_DEBUG_FLAGS "-O1" CACHE STRING "Extra flags of the property tests in Debug builds")

# Precompiled header: GoogleTest and the standard headers the tests use. gtest.h is the most
# expensive header of every test file (more than all of gyro's); compiled once per build here, each
# test target reuses it. Only gtest and the standard library are in it, never gyro or GLM, so a test
# that configures either with a macro before including it still gets what it asked for. Targets
# with flags of their own (the -march variants of batch_test) cannot reuse it and compile without.
option(GYRO_TEST_PCH "Precompile GoogleTest and the standard headers for the tests" ON)
if(GYRO_TEST_PCH)
    set(_pch_source "${CMAKE_CURRENT_BINARY_DIR}/gyro_test_pch.cpp")
    file(CONFIGURE OUTPUT "${_pch_source}" CONTENT "// Generated: the target that owns the tests' PCH.\n")
    add_library(gyro_test_pch OBJECT "${_pch_source}")
    target_link_libraries(gyro_test_pch PRIVATE gyro_test_common GTest::gtest)
    target_precompile_headers(
        gyro_test_pch
        PRIVATE
        <gtest/gtest.h>
        <algorithm>
        <array>
        <cmath>
        <cstddef>
        <cstdint>
        <cstdio>
        <cstring>
        <limits>
        <optional>
        <random>
        <sstream>
        <string>
        <type_traits>
        <utility>
        <vector>)
endif()

# ON: every GoogleTest case is a CTest test of its own ("<executable>.<Suite>.<Case>", found when
# ctest runs), so `ctest -R` picks single cases. OFF: one CTest test per executable, running all its
# cases in one process. The CI gates other than `test` use OFF: a process per case costs more than
# most cases (under ASan, a third of the gate's test time was process start-up).
option(GYRO_TEST_EACH_CASE "One CTest test per GoogleTest case (OFF: one per executable)" ON)

option(GYRO_BUILD_PROPERTY_TESTS "Build the *_property_test executables (label property)" ON)

# gyro_add_gtest(<source> <target> [NO_PCH])
# One label per test: gtest_discover_tests does not pass a list-valued LABELS through intact.
function(gyro_add_gtest source target)
    if(target MATCHES "_property_test$" AND NOT GYRO_BUILD_PROPERTY_TESTS)
        return()
    endif()
    if(target MATCHES "_property_test$")
        set(label property)
        set(timeout ${GYRO_PROPERTY_TEST_TIMEOUT})
    else()
        set(label unit)
        set(timeout ${GYRO_UNIT_TEST_TIMEOUT})
    endif()

    add_executable(${target} "${source}")
    target_link_libraries(${target} PRIVATE gyro_test_common GTest::gtest_main)
    set(_use_pch ${GYRO_TEST_PCH})
    if("NO_PCH" IN_LIST ARGN)
        set(_use_pch OFF)
    endif()
    if(label STREQUAL "property" AND GYRO_PROPERTY_DEBUG_FLAGS AND CMAKE_BUILD_TYPE STREQUAL "Debug")
        separate_arguments(_property_flags UNIX_COMMAND "${GYRO_PROPERTY_DEBUG_FLAGS}")
        target_compile_options(${target} PRIVATE ${_property_flags})
        set(_use_pch OFF) # the PCH was built at the Debug -O level (GCC rejects it at another)
    endif()
    if(_use_pch)
        target_precompile_headers(${target} REUSE_FROM gyro_test_pch)
    endif()
    # Only the property runs take CI's slice of the random streams (support/property.hpp): a unit
    # test keeps its committed seeds in every gate.
    if(label STREQUAL "property")
        set(_slice_env)
    else()
        set(_slice_env ENVIRONMENT GYRO_PROPERTY_SLICE=0)
    endif()
    if(GYRO_TEST_EACH_CASE)
        gtest_discover_tests(
            ${target}
            TEST_PREFIX "${target}."
            DISCOVERY_MODE PRE_TEST
            DISCOVERY_TIMEOUT 120
            PROPERTIES LABELS ${label} TIMEOUT ${timeout} ${_slice_env})
    else()
        add_test(NAME ${target} COMMAND ${target})
        set_tests_properties(${target} PROPERTIES LABELS ${label} TIMEOUT ${timeout} ${_slice_env})
    endif()
endfunction()

file(GLOB _gyro_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(source IN LISTS _gyro_tests)
    get_filename_component(name "${source}" NAME_WE)
    gyro_add_gtest("${source}" ${name})
    # The edge-case tests (tests/<header>_edge_test.cpp, one per public header) instantiate every
    # public function: the library must be clean there under the strict warnings of
    # cmake/gyroDevFlags.cmake (-Wfloat-equal, Clang's -Wcomma).
    if(name MATCHES "_edge_test$")
        target_link_libraries(${name} PRIVATE gyro_strict_warnings)
    endif()
endforeach()

# batch_test.cpp once more per SIMD path of gyro/batch.hpp that this machine can run (the default
# build above takes the baseline path, SSE2 on x86-64): scalar forced, -march=native (AVX-512 or
# AVX2 here, NEON on ARM), -march=native capped at AVX2, and (x86) -march=native through the
# intrinsics branch of detail/x86_vec.hpp. A binary whose instruction set the CPU lacks skips its
# tests.
if(TARGET batch_test)
    gyro_add_gtest(batch_test.cpp batch_scalar_test NO_PCH)
    target_compile_definitions(batch_scalar_test PRIVATE GYRO_BATCH_SCALAR)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        include(CheckCXXCompilerFlag)
        check_cxx_compiler_flag(-march=native GYRO_HAVE_MARCH_NATIVE)
        string(TOUPPER "${CMAKE_BUILD_TYPE}" _config)
        if(GYRO_HAVE_MARCH_NATIVE)
            if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_config}}" MATCHES "-march=native")
                # The whole build is -march=native: batch_test is the native path already.
                message(STATUS "gyro: batch_test takes the -march=native path; no batch_native_test")
            else()
                gyro_add_gtest(batch_test.cpp batch_native_test NO_PCH)
                target_compile_options(batch_native_test PRIVATE -march=native)
            endif()
            if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64|i.86")
                gyro_add_gtest(batch_test.cpp batch_native_avx2_test NO_PCH)
                target_compile_options(batch_native_avx2_test PRIVATE -march=native)
                target_compile_definitions(batch_native_avx2_test PRIVATE GYRO_BATCH_NO_AVX512)
                # The intrinsics branch of detail/x86_vec.hpp (other compilers' path), forced.
                gyro_add_gtest(batch_test.cpp batch_native_intrinsics_test NO_PCH)
                target_compile_options(batch_native_intrinsics_test PRIVATE -march=native)
                target_compile_definitions(batch_native_intrinsics_test
                                           PRIVATE GYRO_DETAIL_X86_VEC_INTRINSICS)
            endif()
        endif()
    endif()
endif()

file(GLOB _gyro_glm_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/glm/*_test.cpp")
foreach(source IN LISTS _gyro_glm_tests)
    get_filename_component(name "${source}" NAME_WE)
    gyro_add_gtest("${source}" glm_${name})
endforeach()

# ---- static tests: compiling them is the test -----------------------------------------------------
file(GLOB _gyro_static_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/static/*_static_test.cpp")
if(_gyro_static_tests)
    set(_main "${CMAKE_CURRENT_BINARY_DIR}/static_test_main.cpp")
    file(CONFIGURE OUTPUT "${_main}" CONTENT
         "// Generated by tests/CMakeLists.txt: static tests pass by compiling.\nint main() { return 0; }\n")
    foreach(source IN LISTS _gyro_static_tests)
        get_filename_component(name "${source}" NAME_WE)
        add_executable(${name} "${source}" "${_main}")
        target_link_libraries(${name} PRIVATE gyro_test_common)
        add_test(NAME static.${name} COMMAND ${name})
        set_tests_properties(static.${name} PROPERTIES LABELS static TIMEOUT 60)
    endforeach()
endif()

# ---- CUDA: the whole API in device code, compiled by nvcc when there is one (else skipped) -----------
add_subdirectory(cuda)
add_subdirectory(isa_mix) # units built for different instruction sets, linked together

# ---- reliability: libFuzzer targets (Clang), the -ffast-math test, the edge-case doc check ----------
option(GYRO_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (Clang only; label fuzz)" OFF)
option(GYRO_BUILD_FAST_MATH_TEST "Build tests/fast_math (GCC or Clang; label fast-math)" ON)
if(GYRO_BUILD_FUZZERS)
    add_subdirectory(fuzz) # skips itself, with a message, for compilers other than Clang
endif()
if(GYRO_BUILD_FAST_MATH_TEST AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    add_subdirectory(fast_math)
endif()
# docs/edge_cases.md names a test for every row; this fails when a name and the tests disagree.
add_test(NAME edge_cases.doc_names_every_test_and_every_test_is_named
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/edge_cases.md
                 -DTESTS=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/edge_cases_doc_check.cmake)
set_tests_properties(edge_cases.doc_names_every_test_and_every_test_is_named PROPERTIES LABELS unit
                     TIMEOUT 60)

# ---- one source for every number: docs/targets.md = tolerance.hpp, no document named that the
# repository lacks, no measured figure in a public header (tools/docs_check.py; each check also
# proves on planted violations that it can fail)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(check IN ITEMS targets links headers selftest)
    set(_name docs.${check})
    if(check STREQUAL "targets")
        set(_name docs.targets_table_matches_tolerance_hpp)
    elseif(check STREQUAL "links")
        set(_name docs.every_named_document_is_in_the_repository)
    elseif(check STREQUAL "headers")
        set(_name docs.headers_state_no_measured_figures)
    else()
        set(_name docs.checks_fail_on_planted_violations)
    endif()
    add_test(NAME ${_name} COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/docs_check.py
                                   ${check} ${PROJECT_SOURCE_DIR})
    set_tests_properties(${_name} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()

# `cmake --workflow --preset docs`: after the tests ran, the generated tables of docs/accuracy.md and
# README.md are rewritten from their [gyro-accuracy] lines (tools/gen_tables.py; CTest keeps every
# test's output in Testing/Temporary/LastTest.log).
add_custom_target(
    update_docs_tables
    COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tools/gen_tables.py" accuracy
            "${CMAKE_BINARY_DIR}/Testing/Temporary/LastTest.log" --doc
            "${PROJECT_SOURCE_DIR}/docs/accuracy.md"
    COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/tools/gen_tables.py" accuracy-readme
            "${CMAKE_BINARY_DIR}/Testing/Temporary/LastTest.log" --doc "${PROJECT_SOURCE_DIR}/README.md"
    COMMENT "Writing the measured tables of docs/accuracy.md and README.md from the last test run"
    VERBATIM)

# ---- every header compiles on its own (and twice: include guards) --------------------------------
set(_header_check_sources)
foreach(header IN LISTS GYRO_HEADERS)
    file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}/include" "${header}")
    string(MAKE_C_IDENTIFIER "${rel}" id)
    set(out "${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp")
    file(CONFIGURE OUTPUT "${out}"
         CONTENT "#include <${rel}>\n#include <${rel}> // NOLINT(readability-duplicate-include)\n")
    list(APPEND _header_check_sources "${out}")
endforeach()
if(_header_check_sources)
    add_library(gyro_header_check OBJECT ${_header_check_sources})
    target_link_libraries(gyro_header_check PRIVATE gyro_test_common gyro_strict_warnings)
endif()

# ---- packaging: install into a temporary prefix, build consumers --------------------------------
if(GYRO_INSTALL)
    add_subdirectory(package)
endif()
