# An rslam plugin built out of tree, against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<rslam install prefix> && cmake --build build
#   ctest --test-dir build                       # its unit test, with the SDK's <rslam/testing.hpp>
#   RSLAM_PLUGIN_PATH=$PWD/build rslam plugins describe features.range_filter
#   cmake --install build --prefix <prefix>      # → <prefix>/lib/rslam/plugins
cmake_minimum_required(VERSION 3.20)
project(rslam_range_filter VERSION 1.0.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rslam 0.1 REQUIRED)

# One plugin = one MODULE library; rslam_add_plugin sets hidden visibility, links rslam::sdk and
# installs the library into <install prefix>/lib/rslam/plugins.
rslam_add_plugin(rslam_range_filter SOURCES range_filter.cpp)

# The unit test: the plugin class driven directly with the SDK's test kit (GoogleTest: libgtest-dev).
find_package(GTest QUIET)
if(GTest_FOUND)
  enable_testing()
  add_executable(test_range_filter test_range_filter.cpp range_filter.cpp)
  target_link_libraries(test_range_filter PRIVATE rslam::sdk GTest::gtest_main)
  add_test(NAME test_range_filter COMMAND test_range_filter)
endif()
