if(NOT TARGET rslam_ceres)
  message(WARNING "Ceres not found: optimizer.ceres_pose_graph is not built")
  return()
endif()
# The solver, reusable without the runtime (tests, tools); Ceres stays inside this library.
add_library(rslam_pose_graph STATIC src/ceres_pose_graph.cpp)
target_include_directories(rslam_pose_graph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rslam_pose_graph PUBLIC rslam_sdk PRIVATE rslam_ceres)
rslam_warnings(rslam_pose_graph)

rslam_add_plugin(optimizer_ceres_pose_graph SOURCES src/plugin.cpp LINK rslam_pose_graph)
