# descriptor.polar_fourier: a rotation-invariant polar descriptor from the Fourier magnitudes of
# each ring (after DiSCO / FreSCo), yaw from the cross-power spectrum. It uses the SDK only, so
# this folder also builds on its own against an installed rslam (the out-of-tree test does):
#   cmake -S plugins/descriptors/polar_fourier -B build-pf -DCMAKE_PREFIX_PATH=<rslam prefix>
#   cmake --build build-pf && cmake --install build-pf --prefix <your prefix>
if(NOT TARGET rslam_sdk)
  cmake_minimum_required(VERSION 3.16)
  project(rslam_polar_fourier VERSION 1.0.0 LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(rslam REQUIRED)
endif()
rslam_add_plugin(descriptor_polar_fourier SOURCES src/plugin.cpp)
