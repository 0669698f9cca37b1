# gyro_dev_flags: the private INTERFACE target that gyro's own tests, benchmarks and examples link.
# It carries warnings, -Werror and sanitizers. It is never linked into gyro and never installed, so
# consumers of gyro::gyro get none of it.
#
# Cache variables (set them in a preset or with -D):
#   GYRO_WERROR            ON: warnings are errors (default ON).
#   GYRO_SANITIZE          comma-separated -fsanitize= list, e.g. "address,undefined" (default empty).
#                          Adds -fsanitize=<list> -fno-sanitize-recover=all -fno-omit-frame-pointer to
#                          compiling and linking.
#   GYRO_EXTRA_DEV_FLAGS   extra compile flags, separated by spaces (e.g. "-D_GLIBCXX_ASSERTIONS").
#   GYRO_EXTRA_DEV_LINK_FLAGS  extra link flags, separated by spaces.
include_guard(GLOBAL)

option(GYRO_WERROR "Treat warnings as errors in gyro's tests, benchmarks and examples" ON)
set(GYRO_SANITIZE
    ""
    CACHE STRING "Sanitizers for gyro's tests/benchmarks/examples, e.g. address,undefined")
set(GYRO_EXTRA_DEV_FLAGS
    ""
    CACHE STRING "Extra compile flags (space-separated) for gyro's tests/benchmarks/examples")
set(GYRO_EXTRA_DEV_LINK_FLAGS
    ""
    CACHE STRING "Extra link flags (space-separated) for gyro's tests/benchmarks/examples")

add_library(gyro_dev_flags INTERFACE)

# gyro_strict_warnings: warnings that gyro's *headers* must not raise in users' builds, although
# gyro's own test code may (tests compare floating-point values exactly on purpose, thousands of
# times): -Wfloat-equal, and Clang's -Wcomma. tests/CMakeLists.txt links it to gyro_header_check
# (every public header on its own) and to the edge-case tests (tests/*_edge_test.cpp, which
# instantiate every public function for float, double and long double), so a new `x == y` on
# floating-point values in the library fails the build. Intended exact comparisons in the library
# go through gyro::detail::exact_eq / is_zero (scalar.hpp).
add_library(gyro_strict_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(gyro_strict_warnings INTERFACE -Wfloat-equal
                                                          $<$<CXX_COMPILER_ID:Clang,AppleClang>:-Wcomma>)
endif()

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang") # Clang includes AppleClang
    target_compile_options(
        gyro_dev_flags
        INTERFACE -Wall
                  -Wextra
                  -Wpedantic
                  -Wconversion
                  -Wsign-conversion
                  -Wshadow
                  -Wdouble-promotion
                  $<$<BOOL:${GYRO_WERROR}>:-Werror>)
elseif(MSVC)
    target_compile_options(gyro_dev_flags INTERFACE /W4 /permissive- $<$<BOOL:${GYRO_WERROR}>:/WX>)
endif()

if(GYRO_SANITIZE)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        message(FATAL_ERROR "gyro: GYRO_SANITIZE is supported with GCC and Clang only")
    endif()
    string(REPLACE ";" "," _gyro_sanitize "${GYRO_SANITIZE}")
    target_compile_options(gyro_dev_flags INTERFACE -fsanitize=${_gyro_sanitize}
                                                    -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(gyro_dev_flags INTERFACE -fsanitize=${_gyro_sanitize})
    unset(_gyro_sanitize)
endif()

if(GYRO_EXTRA_DEV_FLAGS)
    separate_arguments(_gyro_extra UNIX_COMMAND "${GYRO_EXTRA_DEV_FLAGS}")
    target_compile_options(gyro_dev_flags INTERFACE ${_gyro_extra})
    unset(_gyro_extra)
endif()
if(GYRO_EXTRA_DEV_LINK_FLAGS)
    separate_arguments(_gyro_extra UNIX_COMMAND "${GYRO_EXTRA_DEV_LINK_FLAGS}")
    target_link_options(gyro_dev_flags INTERFACE ${_gyro_extra})
    unset(_gyro_extra)
endif()
