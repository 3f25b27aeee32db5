if(TARGET rslam_pose_graph)
  rslam_add_test(test_pose_graph SOURCES test_pose_graph.cpp LINK rslam_pose_graph)
  # The plugin itself through dlopen: rescale_odometry (Keyframe::velocity_scale).
  rslam_add_test(test_rescale_odometry SOURCES test_rescale_odometry.cpp LINK rslam_sdk ${CMAKE_DL_LIBS})
  add_dependencies(test_rescale_odometry optimizer_ceres_pose_graph)
  # loop_information: how loop edges are weighted (along a tunnel's axis in particular).
  rslam_add_test(test_loop_information SOURCES test_loop_information.cpp LINK rslam_sdk ${CMAKE_DL_LIBS})
  add_dependencies(test_loop_information optimizer_ceres_pose_graph)
endif()
