# CFEAR spinning-radar odometry: the node as a static library (tests drive the real class) and the
# thin plugin module. Needs the CFEAR registration (Ceres), the k-strongest filter and the 2D
# surface points of plugins/features/surface_points.
if(NOT TARGET rslam_ceres)
  message(WARNING "Ceres not found: odometry.cfear is not built")
  return()
endif()
if(NOT TARGET rslam_surface_points OR NOT TARGET rslam_kstrongest)
  message(WARNING "rslam_surface_points or rslam_kstrongest missing: odometry.cfear is not built")
  return()
endif()
add_library(rslam_cfear_odometry STATIC src/cfear_odometry.cpp)
target_include_directories(rslam_cfear_odometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# rslam_cfear_registration is defined later (plugins/registration sorts after plugins/odometry);
# CMake resolves target names at generate time, so linking it by name is fine.
target_link_libraries(rslam_cfear_odometry PUBLIC rslam_cfear_registration rslam_kstrongest rslam_surface_points)
set_target_properties(rslam_cfear_odometry PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_cfear_odometry)

rslam_add_plugin(odometry_cfear SOURCES src/plugin.cpp LINK rslam_cfear_odometry)
