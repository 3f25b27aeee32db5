# CFEAR surface-point registration: the algorithm as a static library (tests, benchmarks and the
# CFEAR odometry use it directly) and the thin component plugin registration.cfear.
if(NOT TARGET rslam_ceres)
  message(WARNING "Ceres not found: registration.cfear is not built")
  return()
endif()
add_library(rslam_cfear_registration STATIC src/cfear_registration.cpp src/registration_params.cpp)
target_include_directories(rslam_cfear_registration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# nanoflann is header-only (libnanoflann-dev); used inside the .cpp only.
target_link_libraries(rslam_cfear_registration PUBLIC rslam_sdk PRIVATE rslam_ceres)
set_target_properties(rslam_cfear_registration PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_cfear_registration)

rslam_add_plugin(registration_cfear SOURCES src/plugin.cpp LINK rslam_cfear_registration rslam_ceres)
