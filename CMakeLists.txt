cmake_minimum_required(VERSION 3.20)
project(rslam VERSION 0.1.0 LANGUAGES CXX)

# Release unless asked otherwise: every figure the project reports is measured on an optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(RSLAM_BUILD_TESTS "Build the tests" ON)
option(RSLAM_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(RSLAM_SANITIZE "Instrument everything (libraries, plugins, executables, tests) with ASan + UBSan" OFF)
option(RSLAM_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

# ASan + UBSan on the whole tree (make test-sanitize, build-asan/). Global flags rather than per
# target: the plugins Boost.DLL loads are separate .so files, and ASan needs every one of them and
# every executable instrumented and linked against the same runtime. No recover: a UBSan finding
# fails the test instead of scrolling past in its log.
if(RSLAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
# The fuzz build instruments every library for libFuzzer's coverage and for ASan + UBSan; only the
# fuzz targets themselves link the fuzzer's main (fuzz/CMakeLists.txt). Clang only, so the normal
# g++ build never sees any of it.
if(RSLAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RSLAM_FUZZ=ON needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layout of the build tree mirrors the install tree, so the CLI finds its plugins the same way in
# both: <prefix>/bin/rslam and <prefix>/lib/rslam/plugins/*.so.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(RSLAM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/rslam/plugins)
include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Threads REQUIRED)

# Ceres: Debian's Ceres::ceres target points at the static libceres.a (10 MB), which every
# plugin linking it would embed. rslam links the shared libceres.so instead, through one
# interface target used by every Ceres-based plugin.
find_package(Ceres 2.1 QUIET)
find_library(RSLAM_CERES_SHARED NAMES libceres.so.3 libceres.so PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(NOT RSLAM_CERES_SHARED)
  find_library(RSLAM_CERES_SHARED NAMES libceres.so.3 libceres.so)
endif()
if(Ceres_FOUND AND RSLAM_CERES_SHARED)
  add_library(rslam_ceres INTERFACE)
  target_link_libraries(rslam_ceres INTERFACE ${RSLAM_CERES_SHARED} glog::glog Eigen3::Eigen Threads::Threads)
endif()

# Warnings are errors on our own code only (never on third-party headers, included as SYSTEM).
function(rslam_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-unused-parameter)
endfunction()

# The real data (shared/data/real) is found at configure time: -DRSLAM_SHARED_DIR=..., the
# environment's RSLAM_SHARED_DIR, ../shared beside the repository, or the workplace's /work/shared
# (a CI clone may live elsewhere). Tests and fuzz seeds that need it skip it, with a message, when absent.
if(NOT RSLAM_SHARED_DIR)
  set(_rslam_shared_candidates "$ENV{RSLAM_SHARED_DIR}" "${PROJECT_SOURCE_DIR}/../shared" "/work/shared")
  foreach(candidate ${_rslam_shared_candidates})
    if(candidate AND EXISTS "${candidate}/data/real/ti_mmwave_rospkg_demo.bag")
      get_filename_component(RSLAM_SHARED_DIR "${candidate}" ABSOLUTE)
      break()
    endif()
  endforeach()
  if(NOT RSLAM_SHARED_DIR)
    get_filename_component(RSLAM_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
  endif()
endif()
if(EXISTS "${RSLAM_SHARED_DIR}/data/real/ti_mmwave_rospkg_demo.bag")
  message(STATUS "rslam: real data in ${RSLAM_SHARED_DIR}")
else()
  message(STATUS "rslam: no real data found (tried ${_rslam_shared_candidates}); real-bag tests will skip")
endif()

add_subdirectory(sdk)
include(${CMAKE_CURRENT_SOURCE_DIR}/sdk/cmake/rslamPlugin.cmake)
add_subdirectory(framework)
add_subdirectory(plugins)

if(RSLAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RSLAM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# libFuzzer targets (make fuzz, build-fuzz/).
if(RSLAM_FUZZ)
  add_subdirectory(fuzz)
endif()
