# The SDK: headers only (plain Eigen/std types, role interfaces, parameter schema, registration
# macro), the small exported library rslam_io beneath it (io/), and the CMake package that gives
# third-party authors find_package(rslam) with rslam::sdk and rslam::io.
add_library(rslam_sdk INTERFACE)
add_library(rslam::sdk ALIAS rslam_sdk)
target_include_directories(rslam_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rslam_sdk INTERFACE Eigen3::Eigen Boost::headers)
target_compile_features(rslam_sdk INTERFACE cxx_std_17)
set_target_properties(rslam_sdk PROPERTIES EXPORT_NAME sdk)

install(DIRECTORY include/rslam DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rslam_sdk EXPORT rslamTargets)
add_subdirectory(io)

install(EXPORT rslamTargets NAMESPACE rslam:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rslam)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/rslamConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rslamConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rslam)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rslamConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rslamConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rslamConfigVersion.cmake
  cmake/rslamPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rslam)
