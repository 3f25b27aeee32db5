# CFEAR k-strongest filter: library (used by odometry.cfear and tests) and the features node.
add_library(rslam_kstrongest STATIC src/kstrongest.cpp)
target_include_directories(rslam_kstrongest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_kstrongest PUBLIC rslam_sdk)
set_target_properties(rslam_kstrongest PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rslam_warnings(rslam_kstrongest)

rslam_add_plugin(features_kstrongest SOURCES src/plugin.cpp LINK rslam_kstrongest)
