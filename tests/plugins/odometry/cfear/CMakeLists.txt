if(TARGET rslam_cfear_odometry)
  rslam_add_test(test_cfear_odometry SOURCES test_cfear_odometry.cpp LINK rslam_cfear_odometry rslam_framework)
  add_dependencies(test_cfear_odometry odometry_cfear)
endif()
