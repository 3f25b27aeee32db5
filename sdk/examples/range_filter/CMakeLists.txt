# An rslam plugin built out of tree, against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<rslam install prefix> && cmake --build build
#   RSLAM_PLUGIN_PATH=$PWD/build rslam plugins describe features.range_filter
cmake_minimum_required(VERSION 3.20)
project(rslam_range_filter VERSION 1.0.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rslam 0.1 REQUIRED)

# One plugin = one MODULE library; rslam_add_plugin sets hidden visibility, links rslam::sdk and
# installs the library into the rslam plugin folder of the prefix rslam was installed to.
rslam_add_plugin(rslam_range_filter SOURCES range_filter.cpp)
