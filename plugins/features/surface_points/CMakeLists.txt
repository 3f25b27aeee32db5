# CFEAR oriented surface points (3D and 2D) as a static library, and the keyframe node plugin.
add_library(rslam_surface_points STATIC src/surface_points.cpp)
target_include_directories(rslam_surface_points PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_surface_points PUBLIC rslam_sdk)
set_target_properties(rslam_surface_points PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_surface_points)

rslam_add_plugin(features_surface_points_3d SOURCES src/plugin.cpp LINK rslam_surface_points)
