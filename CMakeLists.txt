cmake_minimum_required(VERSION 3.22)
project(riskplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(RISKPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RISKPLAN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RISKPLAN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets (fuzz/, scripts/fuzz.sh): only clang has libFuzzer.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  option(RISKPLAN_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/" ON)
else()
  set(RISKPLAN_BUILD_FUZZERS OFF CACHE BOOL "Build the libFuzzer targets in fuzz/ (needs clang)")
endif()

# The sanitizer flags, also handed to the install test's consumer (tests/install/tests.cmake).
# UBSan's null, alignment and vptr checks are left out: they instrument every pointer access and
# virtual call and made sanitized compiles 1.7x slower (sim/controller.cc at -O1: 14.2 s with
# them, 8.3 s without; AddressSanitizer alone 8.4 s), while ASan already reports a null
# dereference as a SEGV with its stack, and the code has no misaligned or type-punned access to
# find (the one cast of a byte buffer, in core/io/temporaries.cc, is aligned by alignas). Every
# other UBSan check stays on (overflow, shifts, bounds, float casts, enums, ...).
set(RISKPLAN_SANITIZER_COMPILE_FLAGS
    -fsanitize=address,undefined -fno-sanitize=null,alignment,vptr -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
set(RISKPLAN_SANITIZER_LINK_FLAGS -fsanitize=address,undefined)
if(RISKPLAN_SANITIZE)
  add_compile_options(${RISKPLAN_SANITIZER_COMPILE_FLAGS})
  add_link_options(${RISKPLAN_SANITIZER_LINK_FLAGS})
endif()
add_compile_options(-Wall -Wextra)

include(cmake/RiskplanDependencies.cmake)
include(cmake/RiskplanRevision.cmake)
include(cmake/RiskplanIncludes.cmake)

# Modules, in dependency order (each uses only modules before it): core (shared vocabulary, file
# I/O), flightlog (the log format), planners, maps, sim, navigation, calibration, framework (of
# the experiments), experiments, and cli (the riskplan executable; no library).
set(RISKPLAN_MODULES core flightlog planners maps sim navigation calibration framework experiments)
foreach(module ${RISKPLAN_MODULES} cli)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The Python module `riskplan` (python/README.md); RISKPLAN_BUILD_PYTHON is decided there.
add_subdirectory(python)
if(RISKPLAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RISKPLAN_BUILD_FUZZERS needs clang (libFuzzer); use scripts/fuzz.sh")
  endif()
  add_subdirectory(fuzz)
endif()

if(RISKPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install rules and the riskplan CMake package (find_package(riskplan)); needs every target above.
include(cmake/RiskplanInstall.cmake)
