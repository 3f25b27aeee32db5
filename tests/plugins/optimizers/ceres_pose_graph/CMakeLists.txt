if(TARGET rslam_pose_graph)
  rslam_add_test(test_pose_graph SOURCES test_pose_graph.cpp LINK rslam_pose_graph)
endif()
