if(TARGET rslam_pcl_gicp)
  rslam_add_test(test_pcl_gicp SOURCES test_pcl_gicp.cpp LINK rslam_pcl_gicp)
endif()
