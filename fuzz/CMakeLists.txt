# libFuzzer targets (issue #13, "make it stay fixed"): one per decoder that reads untrusted files.
# Built only with -DRSLAM_FUZZ=ON and clang (top-level CMakeLists.txt), which also compiles every
# library with -fsanitize=fuzzer-no-link,address,undefined so coverage and the sanitizers reach
# into the decoders. `make fuzz` configures build-fuzz, builds `fuzz_all` and runs
# scripts/run-fuzz.sh; the seed corpora are written into the build folder by `fuzz_seeds`.

set(RSLAM_FUZZ_TARGETS)
# rslam_fuzz_target(<name> SOURCES <src>... LINK <lib>...)
function(rslam_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  rslam_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  set(RSLAM_FUZZ_TARGETS ${RSLAM_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

# The config half of the runtime only, compiled here rather than linking rslam_framework: the
# fuzzer needs no executor or commands, and clang-14 rejects executor.cpp (a lambda capturing a
# structured binding, a C++20 feature g++ accepts in C++17 mode).
add_library(rslam_fuzz_config_lib STATIC
  ${PROJECT_SOURCE_DIR}/framework/src/config.cpp
  ${PROJECT_SOURCE_DIR}/framework/src/pipeline.cpp
  ${PROJECT_SOURCE_DIR}/framework/src/registry.cpp
  ${PROJECT_SOURCE_DIR}/framework/src/text.cpp)
target_include_directories(rslam_fuzz_config_lib PUBLIC ${PROJECT_SOURCE_DIR}/framework/include)
target_link_libraries(rslam_fuzz_config_lib PUBLIC rslam_sdk PRIVATE yaml-cpp Boost::filesystem ${CMAKE_DL_LIBS})
if(TARGET rslam_eval)
  target_link_libraries(rslam_fuzz_config_lib PUBLIC rslam_eval)
endif()
rslam_warnings(rslam_fuzz_config_lib)
rslam_fuzz_target(fuzz_config SOURCES fuzz_config.cpp LINK rslam_fuzz_config_lib)
rslam_fuzz_target(fuzz_trajectory SOURCES fuzz_trajectory.cpp LINK rslam_io)
set(_seed_links rslam_io)
if(TARGET rslam_rosbag_io)
  rslam_fuzz_target(fuzz_cloud_codec SOURCES fuzz_cloud_codec.cpp LINK rslam_rosbag_io)
  rslam_fuzz_target(fuzz_bag_reader SOURCES fuzz_bag_reader.cpp LINK rslam_rosbag_io)
  list(APPEND _seed_links rslam_rosbag_io)
endif()
if(TARGET rslam_polar_png)
  rslam_fuzz_target(fuzz_polar_png SOURCES fuzz_polar_png.cpp LINK rslam_polar_png)
  rslam_fuzz_target(fuzz_oxford_text SOURCES fuzz_oxford_text.cpp LINK rslam_polar_png)
  list(APPEND _seed_links rslam_polar_png)
endif()
if(NOT TARGET rslam_rosbag_io OR NOT TARGET rslam_polar_png)
  message(FATAL_ERROR "fuzz: the seed writer needs rslam_rosbag_io and rslam_polar_png (install-deps.sh)")
endif()

# Seeds: the repository's writers (make_seeds) and the first scans of the shared
# real bag when it is present (a small indexed copy: a byte prefix would have no index).
# fuzz_config reads configs/ and tests/framework/configs/ in place (scripts/run-fuzz.sh).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE ${_seed_links})
rslam_warnings(fuzz_make_seeds)
set_target_properties(fuzz_make_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)

set(RSLAM_FUZZ_SEEDS ${PROJECT_BINARY_DIR}/fuzz/seeds)
# RSLAM_SHARED_DIR: found by the top-level CMakeLists.txt (as for the tests).
set(_real_bag "")
if(EXISTS "${RSLAM_SHARED_DIR}/data/real/ti_mmwave_rospkg_demo.bag")
  set(_real_bag "${RSLAM_SHARED_DIR}/data/real/ti_mmwave_rospkg_demo.bag")
endif()
# Debian's python3-rosbag lives in the system interpreter, not in a pyenv/venv one earlier on PATH.
find_program(RSLAM_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(_bag_seed_cmd)
if(_real_bag AND RSLAM_SYSTEM_PYTHON3)
  set(_bag_seed_cmd COMMAND ${RSLAM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/make_bag_seed.py ${_real_bag}
                            ${RSLAM_FUZZ_SEEDS}/fuzz_bag_reader/ti_real_prefix.bag 3)
else()
  message(STATUS "fuzz: no real bag or /usr/bin/python3; bag seeds come from the bag writer only")
endif()
add_custom_target(fuzz_seeds
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${RSLAM_FUZZ_SEEDS}
  COMMAND $<TARGET_FILE:fuzz_make_seeds> ${RSLAM_FUZZ_SEEDS}
  ${_bag_seed_cmd}
  DEPENDS fuzz_make_seeds
  COMMENT "Writing fuzz seed corpora into ${RSLAM_FUZZ_SEEDS}"
  VERBATIM)
add_custom_target(fuzz_all DEPENDS ${RSLAM_FUZZ_TARGETS} fuzz_seeds)
